//! Leaks under valgrind (memcheck): `cycle_driver` instantiates, initializes, steps, saves and
//! frees an FMU state (also restored as a state from elsewhere), terminates and frees an FMU
//! `GOS_CYCLE_COUNT` times (the FMU id in
//! `GOS_CYCLE_FMU`). `cargo xtask leaks [COUNT] [FMU...]` runs it under valgrind for every
//! shipped FMU (20 cycles by default; .ci/run runs it after the suite); definite leaks and memory
//! errors fail. The suite itself needs no valgrind: here it only checks that the driver runs.

use fmi2::abi::Fmi2Status;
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

/// The driver itself works outside valgrind (quick, so a broken driver is noticed).
#[test]
fn cycle_driver_runs_natively() {
    cycles("Passthrough", 50);
}
