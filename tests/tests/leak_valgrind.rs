//! Leaks under valgrind (memcheck): `cycle_driver` instantiates, initializes, steps, saves and
//! frees an FMU state (also restored as a state from elsewhere), terminates and frees an FMU
//! `GOS_CYCLE_COUNT` times (the FMU id in
//! `GOS_CYCLE_FMU`). tests/valgrind/run.sh runs it for every shipped FMU x 1,000; the short
//! test here runs it for Homeokinesis1 and Passthrough x 20 (skipped if valgrind is absent).
//! Definite leaks and memory errors fail (`--errors-for-leak-kinds=definite --error-exitcode`).

use fmi2::abi::Fmi2Status;
use std::process::Command;
use system_tests::fuzz_state::payload_offset;
use system_tests::Fmu;

fn step_size(f: &Fmu) -> f64 {
    f.xml
        .split("stepSize=\"")
        .nth(1)
        .and_then(|r| r.split('"').next()?.parse().ok())
        .unwrap_or(0.1)
}

/// One instance life cycle, `n` times (the valgrind driver).
pub fn cycles(id: &str, n: usize) {
    let f = Fmu::load(id);
    let h = step_size(&f);
    for k in 0..n {
        let mut i = f.instantiate(&format!("cycle{k}"));
        i.init(0.0);
        for s in 0..3 {
            assert_eq!(
                i.do_step(s as f64 * h, h),
                Fmi2Status::Ok,
                "{id}: {:?}",
                i.log()
            );
        }
        let mut st = i.get_state();
        let bytes = i.serialize_state(st);
        let (ok, mut st2) = i.deserialize_state(&bytes);
        assert_eq!(ok, Fmi2Status::Ok);
        assert_eq!(i.set_state(st2), Fmi2Status::Ok);
        // The same bytes as a state from elsewhere (a tag byte changed): the plants rebuild
        // their world from the state's body motion.
        let mut foreign = bytes.clone();
        let off = payload_offset(&foreign).unwrap();
        foreign[off - 1] ^= 1;
        let (ok, mut st3) = i.deserialize_state(&foreign);
        assert!(
            matches!(ok, Fmi2Status::Ok | Fmi2Status::Warning),
            "{id}: {ok:?}"
        );
        assert_eq!(i.set_state(st3), Fmi2Status::Ok);
        assert_eq!(i.do_step(3.0 * h, h), Fmi2Status::Ok, "{id}: {:?}", i.log());
        i.free_state(&mut st);
        i.free_state(&mut st2);
        i.free_state(&mut st3);
        assert_eq!(i.terminate(), Fmi2Status::Ok);
        // An errored call on the way (logs, error state) must not leak either.
        let _ = i.do_step(0.0, -1.0);
    }
    // Keep the binary mapped until exit: its statics (the model spec built once in a
    // OnceLock) point to heap blocks on purpose, and unmapping them at dlclose would make
    // valgrind report those process-lifetime blocks as "definitely lost". A second handle
    // (refcounted by the loader) keeps the mapping after `f` is dropped.
    let so = f
        .dir
        .path()
        .join("binaries/linux64")
        .join(format!("{id}.so"));
    // SAFETY: the same, already loaded library.
    std::mem::forget(unsafe { libloading::Library::new(&so) }.unwrap());
}

#[test]
#[ignore = "the valgrind driver: GOS_CYCLE_FMU=<id> GOS_CYCLE_COUNT=<n>"]
fn cycle_driver() {
    let id = std::env::var("GOS_CYCLE_FMU").expect("GOS_CYCLE_FMU");
    let n: usize = std::env::var("GOS_CYCLE_COUNT").map_or(20, |s| s.parse().unwrap());
    cycles(&id, n);
    eprintln!("{id}: {n} cycles");
}

fn have_valgrind() -> bool {
    Command::new("valgrind")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Runs this test binary's `cycle_driver` under memcheck; (success, report tail).
pub fn under_valgrind(id: &str, n: usize) -> (bool, String) {
    let out = Command::new("valgrind")
        .args([
            "--tool=memcheck",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite",
            "--error-exitcode=99",
            "--quiet",
        ])
        .arg(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "cycle_driver",
            "--ignored",
            "--test-threads=1",
            "--nocapture",
        ])
        .env("GOS_CYCLE_FMU", id)
        .env("GOS_CYCLE_COUNT", n.to_string())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    (
        out.status.success() && err.contains(&format!("{id}: {n} cycles")),
        err,
    )
}

#[test]
fn short_valgrind_homeokinesis1_and_passthrough_20_cycles() {
    if !have_valgrind() {
        eprintln!("SKIPPED: valgrind not installed (.ci/run installs it)");
        return;
    }
    for id in ["Homeokinesis1", "Passthrough"] {
        let (ok, report) = under_valgrind(id, 20);
        assert!(ok, "{id} under valgrind:\n{report}");
    }
}

/// The driver itself works outside valgrind (quick, so a broken driver is noticed).
#[test]
fn cycle_driver_runs_natively() {
    cycles("Passthrough", 50);
}
