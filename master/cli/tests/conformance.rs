//! Where the FMI 2.0 standard decides what the master does at a call sequence point: the commit
//! flag of `fmi2DoStep`, the tolerance of `fmi2SetupExperiment`, Discard + Terminated, the
//! logger's environment pointer, missing functions, and what unpacking an archive may cost.
//! Each uses a test FMU (`tests/test_fmu`) that behaves the way a foreign exporter's does.

mod common;
use common::*;
use master::{Fmu, LogLevel, RecordSelection, SystemBuilder, Value};
use std::path::{Path, PathBuf};

fn csv_rows(path: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

fn simulate(fmu: &Path, args: &[&str], csv: &Path) -> (i32, String) {
    let mut all = vec![
        "simulate",
        fmu.to_str().unwrap(),
        "-o",
        csv.to_str().unwrap(),
    ];
    all.extend_from_slice(args);
    let (code, _, err) = run_master(&all);
    (code, err)
}

/// FMI 2.0, 4.2.2 (`fmi2DoStep`): `noSetFMUStatePriorToCurrentPoint = fmi2True` tells the FMU
/// that no earlier state will be restored, so it may commit the step. An FMU that keeps a
/// step provisional otherwise (`commit_when_told`) repeats its first step forever under a
/// master that always passes false.
#[test]
fn do_step_lets_the_fmu_commit_its_steps() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("r.csv");
    let (code, err) = simulate(
        &passthrough(),
        &[
            "--stop-time",
            "1",
            "--start-value",
            "commit_when_told=true",
            "--record",
            "steps,time",
            "-q",
        ],
        &csv,
    );
    assert_eq!(code, 0, "{err}");
    let rows = csv_rows(&csv);
    assert_eq!(rows.len(), 12, "{rows:?}");
    // Columns in fmpy's order (Real `time`, then Integer `steps`), not --record's.
    assert_eq!(
        rows[11],
        ["1", "1", "10"],
        "the 10th step was not committed"
    );
    assert_eq!(rows[6], ["0.5", "0.5", "5"]);
}

/// Once an FMU state was taken, an earlier state may be restored (the experiments branch
/// tasks from one saved state): then the flag must be false (FMI 2.0, 4.2.2), and an FMU
/// that commits only when told keeps its steps provisional.
#[test]
fn do_step_does_not_commit_once_a_state_may_be_restored() {
    let fmu = Fmu::load(&passthrough()).unwrap();
    let mut b = SystemBuilder::single_fmu(fmu);
    b.set_text("commit_when_told=true").unwrap();
    b.record(RecordSelection::None).log_level(LogLevel::Quiet);
    let mut sys = b.build().unwrap();
    sys.run_steps(3).unwrap();
    assert_eq!(sys.value("steps").unwrap(), Value::Integer(3));
    let snap = sys.save_state().unwrap();
    sys.run_steps(3).unwrap();
    // Provisional from the committed step 3: each step is redone from there.
    assert_eq!(sys.value("steps").unwrap(), Value::Integer(4));
    sys.restore_state(&snap).unwrap();
    sys.run_steps(1).unwrap();
    assert_eq!(sys.value("steps").unwrap(), Value::Integer(4));
}

/// FMI 2.0, 4.2.1 (`fmi2SetupExperiment`): the master passes a relative tolerance with
/// `toleranceDefined = fmi2True`; fmpy passes the DefaultExperiment's. `Decay` integrates
/// with substeps of sqrt(tolerance): without it its numbers are another solver's.
#[test]
fn setup_experiment_passes_the_tolerance() {
    let dir = tempfile::tempdir().unwrap();
    let decay = test_fmu("Decay");
    let run = |extra: &[&str]| {
        let csv = dir.path().join("d.csv");
        let mut args = vec!["--record", "x,tolerance", "-q"];
        args.extend_from_slice(extra);
        let (code, err) = simulate(&decay, &args, &csv);
        assert_eq!(code, 0, "{err}");
        let rows = csv_rows(&csv);
        let last = rows.last().unwrap().clone();
        (
            last[1].parse::<f64>().unwrap(),
            last[2].parse::<f64>().unwrap(),
        )
    };
    // Euler with ceil(h / sqrt(tol)) substeps in each of the 10 steps of the master's grid.
    let euler = |tol: f64| {
        let mut x = 1.0f64;
        for k in 0..10 {
            let h = (k + 1) as f64 * 0.1 - k as f64 * 0.1;
            let n = (h / tol.sqrt()).ceil().clamp(1.0, 1e6) as u32;
            let dt = h / n as f64;
            for _ in 0..n {
                x -= dt * x;
            }
        }
        x
    };
    let (x, tol) = run(&[]);
    assert_eq!(tol, 1e-6, "the DefaultExperiment tolerance was not passed");
    assert_eq!(x, euler(1e-6));
    let (x, tol) = run(&["--tolerance", "1e-4"]);
    assert_eq!(tol, 1e-4);
    assert_eq!(x, euler(1e-4));
    let (code, _, err) = run_master(&["simulate", decay.to_str().unwrap(), "--tolerance=-1"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("not a positive number"), "{err}");
}

/// FMI 2.0, 4.2.3: after `fmi2Discard`, `fmi2GetBooleanStatus(fmi2Terminated)` true means the
/// slave ends the simulation at `fmi2LastSuccessfulTime`. The run ends normally there (exit 0,
/// one line naming the instance and the time, the last row at that time), as fmpy does.
#[test]
fn discard_with_terminated_ends_the_run_normally() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("t.csv");
    let faults = [
        "--start-value",
        "fault_call=doStep",
        "--start-value",
        "fault_time=0.5",
        "--stop-time",
        "1",
        "--record",
        "steps,time",
    ];
    let mut args = faults.to_vec();
    args.extend(["--start-value", "fault_status=terminate"]);
    let (code, err) = simulate(&passthrough(), &args, &csv);
    assert_eq!(code, 0, "{err}");
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 1, "{err}");
    assert!(
        lines[0].contains("Passthrough ended the simulation at t = 0.5"),
        "{err}"
    );
    let rows = csv_rows(&csv);
    assert_eq!(rows.len(), 1 + 6 + 1, "{rows:?}");
    // The row at fmi2LastSuccessfulTime (fmpy records it too, after the row at 0.5).
    assert_eq!(rows.last().unwrap(), &["0.5", "0.5", "5"]);

    // A Discard without Terminated (retry with a smaller step) stays an error.
    let mut args = faults.to_vec();
    args.extend(["--start-value", "fault_status=discard"]);
    let (code, err) = simulate(&passthrough(), &args, &csv);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("error: Passthrough: fmi2DoStep returned fmi2Discard at t = 0.5"),
        "{err}"
    );
    assert_eq!(
        csv_rows(&csv).len(),
        1 + 6,
        "rows before the discard are kept"
    );
}

/// The same in a system: the terminating component ends the run for all.
#[test]
fn discard_with_terminated_ends_a_system_run() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy(passthrough(), dir.path().join("Passthrough.fmu")).unwrap();
    let ssd = dir.path().join("chain.ssd");
    std::fs::write(&ssd, ring_ssd(2, false, 1.0, "Passthrough.fmu", "")).unwrap();
    let csv = dir.path().join("r.csv");
    let (code, err) = simulate(
        &ssd,
        &[
            "--start-value",
            "p2.fault_call=doStep",
            "--start-value",
            "p2.fault_status=terminate",
            "--start-value",
            "p2.fault_time=0.3",
            "--record",
            "p1.steps,p2.steps",
        ],
        &csv,
    );
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("p2 ended the simulation at t = 0.3"), "{err}");
    let rows = csv_rows(&csv);
    assert_eq!(rows.last().unwrap()[0], "0.3", "{rows:?}");
    // Step 0.002 (the SSD's default): p2 did 150 steps.
    assert_eq!(rows.last().unwrap()[2], "150", "{rows:?}");
}

/// FMI 2.0, 2.1.5: the logger gets the `componentEnvironment` of `fmi2CallbackFunctions`. A
/// non-conforming FMU that passes another pointer must not crash the master (it did, with
/// SIGSEGV): the message is shown under the instance name the FMU gave.
#[test]
fn logger_with_a_foreign_environment_pointer() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("f.csv");
    let (code, err) = simulate(
        &passthrough(),
        &[
            "--start-value",
            "fault_call=doStep",
            "--start-value",
            "fault_status=foreign_env",
            "--start-value",
            "fault_time=0.5",
            "--stop-time",
            "1",
            "--record",
            "steps",
        ],
        &csv,
    );
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("componentEnvironment the master never gave"),
        "{err}"
    );
    assert!(
        err.contains("[Passthrough] fmi2Warning: injected fault in fmi2DoStep at t = 0.5"),
        "{err}"
    );
    assert_eq!(csv_rows(&csv).last().unwrap(), &["1", "10"]);
}

/// Renames one exported function of an ELF shared library (in `.dynstr`, same length, so the
/// file stays valid): `dlsym` of the old name then fails, as for a binary that lacks it.
fn hide_symbol(so: &[u8], name: &str) -> Vec<u8> {
    let u16_at = |o: usize| u16::from_le_bytes(so[o..o + 2].try_into().unwrap()) as usize;
    let u64_at = |o: usize| u64::from_le_bytes(so[o..o + 8].try_into().unwrap()) as usize;
    assert_eq!(&so[..5], b"\x7fELF\x02", "a 64-bit ELF file");
    let (shoff, shentsize, shnum, shstrndx) =
        (u64_at(0x28), u16_at(0x3a), u16_at(0x3c), u16_at(0x3e));
    let section = |i: usize| {
        let h = shoff + i * shentsize;
        let name = u32::from_le_bytes(so[h..h + 4].try_into().unwrap()) as usize;
        (name, u64_at(h + 0x18), u64_at(h + 0x20))
    };
    let (_, strtab, _) = section(shstrndx);
    let (_, off, size) = (0..shnum)
        .map(section)
        .find(|(n, _, _)| so[strtab + n..].starts_with(b".dynstr\0"))
        .expect("a .dynstr section");
    let needle = format!("\0{name}\0");
    let pos = so[off..off + size]
        .windows(needle.len())
        .position(|w| w == needle.as_bytes())
        .unwrap_or_else(|| panic!("{name} is not exported"));
    let mut out = so.to_vec();
    // The last letter becomes '_': another name of the same length.
    out[off + pos + needle.len() - 2] = b'_';
    out
}

/// Passthrough's XML and binary with `name` hidden, as a zip in `dir`.
fn passthrough_without(dir: &Path, name: &str) -> PathBuf {
    let (so, _) = test_fmu_lib();
    let bin = hide_symbol(&std::fs::read(so).unwrap(), name);
    let path = dir.join(format!("no_{name}.fmu"));
    write_zip(
        &path,
        &[
            ("modelDescription.xml", test_xml("Passthrough").as_bytes()),
            ("binaries/linux64/Passthrough.so", &bin),
        ],
    );
    path
}

/// FMI 2.0, 2.1 (`fmi2Functions.h` declares the CS functions): a function the master never
/// calls may be missing (warned about, naming it); one it needs is refused at load, naming it.
#[test]
fn missing_functions_are_named_at_load() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("m.csv");
    let fmu = passthrough_without(dir.path(), "fmi2GetStringStatus");
    let (code, err) = simulate(&fmu, &["--stop-time", "0.2"], &csv);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("does not export fmi2GetStringStatus"),
        "no word about the missing function: {err}"
    );
    assert_eq!(
        Fmu::load(&fmu).unwrap().missing_functions,
        ["fmi2GetStringStatus"]
    );
    let (code, err) = simulate(&fmu, &["--stop-time", "0.2", "-q"], &csv);
    assert_eq!(
        (code, err.as_str()),
        (0, ""),
        "-q prints nothing but errors"
    );

    // canGetAndSetFMUstate is true: the state functions are needed.
    let fmu = passthrough_without(dir.path(), "fmi2GetFMUstate");
    let (code, err) = simulate(&fmu, &["--stop-time", "0.2"], &csv);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("no_fmi2GetFMUstate.fmu")
            && err.contains("does not export the function fmi2GetFMUstate")
            && err.contains("canGetAndSetFMUstate"),
        "{err}"
    );
    let fmu = passthrough_without(dir.path(), "fmi2DoStep");
    let (code, err) = simulate(&fmu, &["--stop-time", "0.2"], &csv);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("does not export the function fmi2DoStep"),
        "{err}"
    );
}

/// A Passthrough FMU with `extra` entries of `size` zero bytes each.
fn padded_passthrough(dir: &Path, file: &str, extra: &[&str], size: usize) -> PathBuf {
    let (so, _) = test_fmu_lib();
    let bin = std::fs::read(so).unwrap();
    let xml = test_xml("Passthrough");
    let zeros = vec![0u8; size];
    let mut files: Vec<(&str, &[u8])> = vec![
        ("modelDescription.xml", xml.as_bytes()),
        ("binaries/linux64/Passthrough.so", &bin),
    ];
    for e in extra {
        files.push((e, &zeros));
    }
    let path = dir.join(file);
    write_zip(&path, &files);
    path
}

/// An FMU archive is untrusted input (FMI 2.0, 2.3 defines its layout, not its size): what is
/// unpacked is bounded (`--unpack-limit`), and only what a run needs is unpacked.
#[test]
fn unpacking_is_bounded() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("u.csv");
    let big = padded_passthrough(dir.path(), "big.fmu", &["resources/zeros.bin"], 20 << 20);
    let (code, err) = simulate(&big, &["--stop-time", "0.1", "--unpack-limit", "4M"], &csv);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("big.fmu")
            && err.contains("\"resources/zeros.bin\"")
            && err.contains("unpack limit of 4.0 MiB")
            && err.contains("--unpack-limit"),
        "{err}"
    );
    let (code, err) = simulate(&big, &["--stop-time", "0.1", "--unpack-limit", "64M"], &csv);
    assert_eq!(code, 0, "{err}");
    let (code, err) = simulate(&big, &["--stop-time", "0.1", "--unpack-limit", "4X"], &csv);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("unknown unit"), "{err}");

    // Documentation and other platforms' binaries are not unpacked, so they do not count.
    let docs = padded_passthrough(
        dir.path(),
        "docs.fmu",
        &[
            "documentation/manual.bin",
            "binaries/win64/Passthrough.dll",
            "sources/big.c",
        ],
        20 << 20,
    );
    let (code, err) = simulate(&docs, &["--stop-time", "0.1", "--unpack-limit", "4M"], &csv);
    assert_eq!(code, 0, "{err}");
    let fmu = Fmu::load(&docs).unwrap();
    let mut files: Vec<String> = walk(fmu.root());
    files.sort();
    assert_eq!(
        files,
        ["binaries/linux64/Passthrough.so", "modelDescription.xml"]
    );

    // The SSP archive is bounded too.
    let (code, _, err) = run_master(&[
        "simulate",
        ssp_path("wheeled_direct").to_str().unwrap(),
        "--unpack-limit",
        "64k",
        "-o",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(
        err.contains("wheeled_direct.ssp") && err.contains("unpack limit of 64.0 KiB"),
        "{err}"
    );
}

fn walk(root: &Path) -> Vec<String> {
    let mut out = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push(p.strip_prefix(root).unwrap().to_string_lossy().into_owned());
            }
        }
    }
    out
}
