//! `cargo xtask fmus | ssp | venv | test | leaks | experiment`: the project's build automation.
//!
//! The XML of every FMU comes from its binary (the variable table compiled into it, exported as
//! `gosFmuModelDescription`), so a shipped XML can never disagree with the binary; the copies in
//! `modelDescription/` are checked against it on every build.

use anyhow::{bail, Context, Result};
use std::ffi::{c_char, CStr};
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

/// FMU crates whose models are shipped (→ `target/fmu`).
const SHIPPED: &[&str] = &["fmu_controller", "fmu_framework", "fmu_plant"];
/// FMU crates used only by tests and benchmarks (→ `target/fmu-test`).
const TEST_ONLY: &[&str] = &["test_fmu"];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"))
}

fn cargo() -> Command {
    Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()))
}

fn run(cmd: &mut Command) -> Result<()> {
    eprintln!("xtask: {cmd:?}");
    let status = cmd.status().with_context(|| format!("starting {cmd:?}"))?;
    if !status.success() {
        bail!("{cmd:?} failed with {status}");
    }
    Ok(())
}

/// The model descriptions a built FMU library exports, in its own order.
fn model_descriptions(lib_path: &Path) -> Result<Vec<String>> {
    type Describe = unsafe extern "C" fn(usize) -> *const c_char;
    // SAFETY: our own cdylib, built just now by this workspace; the symbol has this signature.
    unsafe {
        let lib = libloading::Library::new(lib_path)
            .with_context(|| format!("loading {}", lib_path.display()))?;
        let describe: libloading::Symbol<Describe> = lib
            .get(b"gosFmuModelDescription\0")
            .with_context(|| format!("{} exports no gosFmuModelDescription", lib_path.display()))?;
        let mut out = Vec::new();
        for i in 0.. {
            let p = describe(i);
            if p.is_null() {
                break;
            }
            out.push(CStr::from_ptr(p).to_str()?.to_owned());
        }
        Ok(out)
    }
}

fn attribute<'a>(xml: &'a str, name: &str) -> Result<&'a str> {
    let key = format!(" {name}=\"");
    let start = xml
        .find(&key)
        .with_context(|| format!("no {name} in model description"))?
        + key.len();
    let len = xml[start..].find('"').context("unterminated attribute")?;
    Ok(&xml[start..start + len])
}

fn write_fmu(out: &Path, id: &str, xml: &str, so: &Path) -> Result<()> {
    let file = fs::File::create(out).with_context(|| format!("creating {}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    zip.start_file("modelDescription.xml", opts)?;
    zip.write_all(xml.as_bytes())?;
    zip.add_directory("resources/", opts)?;
    zip.start_file(
        format!("binaries/linux64/{id}.so"),
        opts.unix_permissions(0o755),
    )?;
    zip.write_all(&fs::read(so)?)?;
    zip.finish()?;
    Ok(())
}

/// Builds every FMU crate in release mode and packages `target/fmu/<id>.fmu`.
/// With `check`, a stale `modelDescription/<id>.xml` is an error instead of being rewritten.
/// `channels` (e.g. `"3,7"`) adds the controller and framework models for those channel counts
/// (`Homeokinesis7`, `Preprocessing7`, `Postprocessing7`; the crates' build scripts read
/// `GOS_FMU_CHANNELS`); they are packaged but have no committed model description.
fn fmus(check: bool, channels: Option<&str>) -> Result<Vec<PathBuf>> {
    let mut build = cargo();
    build.args(["build", "--release"]);
    match channels {
        Some(list) => build.env("GOS_FMU_CHANNELS", list),
        None => build.env_remove("GOS_FMU_CHANNELS"),
    };
    // The master comes along: the main command and the Python cross-checks run its release build.
    for p in SHIPPED.iter().chain(TEST_ONLY).chain(&["master"]) {
        build.args(["-p", p]);
    }
    run(&mut build)?;
    let release = target_dir().join("release");
    let mut written = Vec::new();
    let mut stale = Vec::new();
    for (crates, dir, shipped) in [(SHIPPED, "fmu", true), (TEST_ONLY, "fmu-test", false)] {
        let out_dir = target_dir().join(dir);
        fs::create_dir_all(&out_dir)?;
        for krate in crates {
            let so = release.join(format!("lib{krate}.so"));
            for xml in model_descriptions(&so)? {
                let id = attribute(&xml, "modelIdentifier")?.to_owned();
                let committed = root().join("modelDescription").join(format!("{id}.xml"));
                let extra = channels.is_some() && !committed.exists();
                let stale_xml =
                    fs::read_to_string(&committed).ok().as_deref() != Some(xml.as_str());
                if shipped && !extra && stale_xml {
                    if check {
                        stale.push(committed.display().to_string());
                    } else {
                        fs::create_dir_all(committed.parent().unwrap())?;
                        fs::write(&committed, &xml)?;
                        eprintln!("xtask: updated {} (commit it)", committed.display());
                    }
                }
                let fmu = out_dir.join(format!("{id}.fmu"));
                write_fmu(&fmu, &id, &xml, &so)?;
                eprintln!("xtask: wrote {}", fmu.display());
                written.push(fmu);
            }
        }
        // The shipped folder holds what this build made: no FMU of an earlier `--channels`
        // stays (the tests compare it with modelDescription/).
        for entry in fs::read_dir(&out_dir)? {
            let path = entry?.path();
            if shipped && path.extension().is_some_and(|e| e == "fmu") && !written.contains(&path) {
                fs::remove_file(&path)?;
                eprintln!("xtask: removed {}", path.display());
            }
        }
    }
    if !stale.is_empty() {
        bail!(
            "these model descriptions differ from their binaries: {}; run `cargo xtask fmus` and commit them",
            stale.join(", ")
        );
    }
    ssp()?;
    Ok(written)
}

/// Packages each system of `master/systems/*.ssd` with the FMUs it names as `target/ssp/<name>.ssp`.
fn ssp() -> Result<()> {
    let systems = root().join("master").join("systems");
    let Ok(entries) = fs::read_dir(&systems) else {
        return Ok(());
    };
    let out_dir = target_dir().join("ssp");
    fs::create_dir_all(&out_dir)?;
    let fmu_dir = target_dir().join("fmu");
    let mut paths: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "ssd"))
        .collect();
    paths.sort();
    for ssd in paths {
        let text = fs::read_to_string(&ssd)?;
        let name = ssd.file_stem().unwrap().to_string_lossy().into_owned();
        let out = out_dir.join(format!("{name}.ssp"));
        let file = fs::File::create(&out)?;
        let mut zip = zip::ZipWriter::new(file);
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .last_modified_time(zip::DateTime::default());
        zip.start_file("SystemStructure.ssd", opts)?;
        zip.write_all(text.as_bytes())?;
        let mut sources: Vec<&str> = text
            .match_indices("source=\"")
            .map(|(i, m)| {
                let rest = &text[i + m.len()..];
                &rest[..rest.find('"').unwrap_or(0)]
            })
            .collect();
        sources.sort_unstable();
        sources.dedup();
        for source in sources {
            let Some(file_name) = source.strip_prefix("resources/") else {
                bail!(
                    "{}: component source {source} is not under resources/",
                    ssd.display()
                );
            };
            let fmu = fmu_dir.join(file_name);
            let bytes =
                fs::read(&fmu).with_context(|| format!("{}: {}", ssd.display(), fmu.display()))?;
            zip.start_file(source, opts)?;
            zip.write_all(&bytes)?;
        }
        zip.finish()?;
        eprintln!("xtask: wrote {}", out.display());
    }
    Ok(())
}

/// Creates or updates the Python venv under `target/venv` from the one pinned requirements file.
fn venv() -> Result<PathBuf> {
    let venv = target_dir().join("venv");
    let python = venv.join("bin").join("python");
    let requirements = root().join("tests").join("python").join("requirements.txt");
    let wanted = fs::read_to_string(&requirements)?;
    let stamp = venv.join("requirements.installed");
    if !python.exists() {
        let host = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
        run(Command::new(host).args(["-m", "venv"]).arg(&venv))?;
    }
    if fs::read_to_string(&stamp).ok().as_deref() != Some(wanted.as_str()) {
        run(Command::new(&python)
            .args([
                "-m",
                "pip",
                "install",
                "--quiet",
                "--disable-pip-version-check",
                "-r",
            ])
            .arg(&requirements))?;
        fs::write(&stamp, &wanted)?;
    }
    Ok(python)
}

/// The README's test command: FMUs, venv, `cargo test --workspace`, pytest.
fn test(extra: &[String]) -> Result<()> {
    let ci = std::env::var_os("CI").is_some();
    fmus(ci, None)?;
    let python = venv()?;
    let fmu_dir = target_dir().join("fmu");
    // --release: the tests share the FMUs' release build (rapier is compiled once, not twice),
    // and the physics tests run at the speed users see.
    let mut t = cargo();
    t.args(["test", "--workspace", "--release"]).args(extra);
    t.env("GOS_FMU_DIR", &fmu_dir).env("GOS_PYTHON", &python);
    run(&mut t)?;
    let mut py = Command::new(&python);
    // ecospy's engine links libtbb.so.12, which the pinned `tbb` wheel puts in the venv's lib/:
    // no system package needed (tests/python/test_fresh_machine.py checks which one was loaded).
    let venv_lib = target_dir().join("venv").join("lib");
    let ld_path = match std::env::var_os("LD_LIBRARY_PATH").filter(|p| !p.is_empty()) {
        Some(old) => {
            let mut paths = vec![venv_lib];
            paths.extend(std::env::split_paths(&old));
            std::env::join_paths(paths)?
        }
        None => venv_lib.into_os_string(),
    };
    py.env("LD_LIBRARY_PATH", ld_path);
    py.args(["-m", "pytest", "-q", "-p", "no:cacheprovider"])
        .arg(root().join("tests").join("python"))
        .env("GOS_FMU_DIR", &fmu_dir)
        .env("GOS_TARGET_DIR", target_dir())
        .env("GOS_MASTER", target_dir().join("release").join("master"));
    run(&mut py)?;
    Ok(())
}

/// `cargo xtask leaks [COUNT] [FMU...]`: valgrind memcheck over COUNT (default 20) life cycles of
/// each FMU (default: every shipped one): instantiate, initialize, step, get/serialize/restore
/// FMU states (also as states from elsewhere), terminate, free. The driver is the ignored test
/// `cycle_driver` of tests/tests/leak_valgrind.rs. Fails on any definite leak or memory error.
/// Not part of `test`: it needs valgrind, which the suite does not (its leak checks count RSS
/// and allocations in-process).
fn leaks(args: &[String]) -> Result<()> {
    let (count, ids) = match args.first().map(|a| a.parse::<usize>()) {
        Some(Ok(n)) => (n, &args[1..]),
        Some(Err(_)) if args[0].starts_with('-') => {
            bail!("usage: cargo xtask leaks [COUNT] [FMU...]")
        }
        _ => (20, args),
    };
    let valgrind_ok = Command::new("valgrind")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !valgrind_ok {
        bail!("valgrind is not installed (Debian: apt-get install valgrind); .ci/run installs it");
    }
    let shipped = fmus(false, None)?;
    let ids: Vec<String> = if ids.is_empty() {
        shipped
            .iter()
            .filter(|p| p.parent().is_some_and(|d| d.ends_with("fmu")))
            .filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
            .collect()
    } else {
        ids.to_vec()
    };
    let mut build = cargo();
    build.args([
        "test",
        "--release",
        "-p",
        "system_tests",
        "--test",
        "leak_valgrind",
        "--no-run",
        "--message-format=json",
    ]);
    eprintln!("xtask: {build:?}");
    let out = build.output().context("building the leak driver")?;
    if !out.status.success() {
        bail!(
            "building the leak driver failed:\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let driver = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| serde_json::from_str::<serde_json::Value>(l).ok())
        .filter(|m| m["reason"] == "compiler-artifact" && m["target"]["name"] == "leak_valgrind")
        .filter_map(|m| m["executable"].as_str().map(PathBuf::from))
        .next_back()
        .context("the leak driver's executable was not reported by cargo")?;
    let log_dir = target_dir().join("valgrind");
    fs::create_dir_all(&log_dir)?;
    let mut failed = Vec::new();
    for id in &ids {
        let log = log_dir.join(format!("{id}.log"));
        let started = std::time::Instant::now();
        let status = Command::new("valgrind")
            .args([
                "--tool=memcheck",
                "--leak-check=full",
                "--errors-for-leak-kinds=definite",
                "--error-exitcode=99",
            ])
            .arg(&driver)
            .args([
                "--exact",
                "cycle_driver",
                "--ignored",
                "--test-threads=1",
                "--nocapture",
            ])
            .env("GOS_CYCLE_FMU", id)
            .env("GOS_CYCLE_COUNT", count.to_string())
            .env("GOS_FMU_DIR", target_dir().join("fmu"))
            .stdout(fs::File::create(&log)?)
            .stderr(fs::OpenOptions::new().append(true).open(&log)?)
            .status()
            .context("starting valgrind")?;
        let text = fs::read_to_string(&log).unwrap_or_default();
        let last = |key: &str| {
            text.lines()
                .rev()
                .find_map(|l| l.split_once(key).map(|(_, r)| r.trim().to_string()))
                .unwrap_or_else(|| "?".into())
        };
        let ok = status.success() && text.contains(&format!("{id}: {count} cycles"));
        println!(
            "{id}: {}, {count} cycles in {:.0} s; definitely lost: {}; errors: {} (log {})",
            if ok { "ok" } else { "FAIL" },
            started.elapsed().as_secs_f64(),
            last("definitely lost:"),
            last("ERROR SUMMARY:"),
            log.display()
        );
        if !ok {
            failed.push(id.clone());
        }
    }
    if !failed.is_empty() {
        bail!("leaks or memory errors in {}", failed.join(", "));
    }
    println!("{} passed, 0 failed", ids.len());
    Ok(())
}

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("fmus") => {
            let mut check = false;
            let mut channels = None;
            let mut rest = args[1..].iter();
            while let Some(a) = rest.next() {
                match a.as_str() {
                    "--check" => check = true,
                    "--channels" => {
                        channels = Some(rest.next().context("--channels needs a list, e.g. 3,7")?)
                    }
                    _ => bail!(
                        "fmus: unknown argument {a} (usage: fmus [--check] [--channels K,...])"
                    ),
                }
            }
            fmus(check, channels.map(String::as_str)).map(|_| ())
        }
        Some("ssp") => ssp(),
        Some("venv") => venv().map(|p| println!("{}", p.display())),
        Some("test") => test(&args[1..]),
        Some("leaks") => leaks(&args[1..]),
        Some("experiment") => {
            fmus(false, None)?;
            let master = target_dir().join("release").join("master");
            run(Command::new(master)
                .arg("experiment")
                .args(&args[1..])
                .current_dir(root()))
        }
        _ => {
            eprintln!(
                "usage: cargo xtask <command>\n\
                 \n  fmus [--check] [--channels K,...]\n                  build every FMU (release) into target/fmu/<id>.fmu and the paper's\n                  systems into target/ssp/<name>.ssp; --check fails on a stale modelDescription/;\n                  --channels 3,7 also builds Homeokinesis3, Preprocessing3, Postprocessing3, ... 7\n  \
                 ssp             package master/systems/*.ssd with their FMUs\n  \
                 venv            create or update the pinned Python venv under target/venv\n  \
                 test [ARGS]     fmus + venv + cargo test --workspace --release [ARGS] + pytest tests/python\n  \
                 leaks [N] [FMU] valgrind memcheck over N (20) life cycles of each FMU (default: all shipped)\n  \
                 experiment ARGS fmus + `master experiment ARGS` (e.g. `wheeled`, `hand --trials 4`)"
            );
            std::process::exit(2);
        }
    }
}
