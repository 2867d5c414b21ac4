//! Regression tests for crashes/hangs found by `gos_fuzz run state:WheeledRobot` (seed 21) and
//! `state:Homeokinesis1` (seed 22): a serialized state whose payload was changed AND whose
//! header (payload length, FNV-1a checksum) was recomputed — a forged state, not accidental
//! corruption, which the checksum rejects. Before the fixes, restoring such a state and
//! stepping aborted the process (rapier: "memory allocation of 34359738368 bytes failed", in
//! the soft-body sync and in `ParallelInteractionGroups::group_interactions`, from forged
//! solver indices) or hung (forged WheeledRobot parameters; Homeokinesis1 looping `s4avg`
//! times per step on a forged `params.s4avg`).
//!
//! Fixes: the models check what they can (`check_restored`), and a state whose provenance tag
//! (keyed by this process, fmi2/src/export/state_provenance.rs) does not verify never reaches rapier's
//! internal bookkeeping: the plants rebuild their world from the checked poses and velocities
//! (`adopt_foreign`, fmi2Warning). Each case runs in a child process so an abort cannot take
//! the suite down.
//!
//! Inputs (inline): the state of a fresh instance after `steps` steps of 0.1 s (the fuzz
//! seeds), with the payload bytes at the given offsets (from the start of the payload)
//! replaced, then the header fixed up.

use fmi2::abi::Fmi2Status;
use std::process::Command;
use std::time::{Duration, Instant};
use system_tests::fuzz_state::{fix_header, payload_offset};
use system_tests::Fmu;

/// (FMU, name, steps before the state was taken, (payload offset, new byte) edits).
type Case = (&'static str, &'static str, usize, &'static [(usize, u8)]);

// The plants' offsets past their `seed` are 4 less than where the fuzzer found them: the seed
// became an FMI Integer (i32) in the parameter struct the state holds, and the bytes after it
// moved down by 4 (the same bytes, compared with states of the older FMUs).
const CASES: &[Case] = &[
    ("WheeledRobot", "alloc-abort-1", 0, &[(11959, 1)]),
    ("WheeledRobot", "alloc-abort-2", 7, &[(9314, 255)]),
    ("WheeledRobot", "hang", 0, &[(711, 8), (3292, 77)]),
    // `gos_fuzz run state:WheeledRobot` (seed 36, iteration 1174594): arena_size forged to
    // 5.9e20 — finite and positive, so valid then; the rebuilt world's 1e20 m ground made
    // parry's EPA panic in the next step (fmi2Fatal). Now bounded (its declared range).
    ("WheeledRobot", "huge-arena", 7, &[(485, 68)]),
    // `gos_fuzz run state:Hand` (seed 32, iteration 165203): a joint velocity forged to
    // 1.7e38 — finite, so it passed, and the rebuilt world's solver overflowed and panicked
    // ("Matrix slicing out of bounds", fmi2Fatal). Now bounded (fmu_plant/src/world.rs).
    (
        "Hand",
        "huge-joint-velocity",
        0,
        &[(15431, 39), (21846, 127)],
    ),
    // `gos_fuzz run state:Postprocessing4` (seed 35, iteration 1233606): a channel buffer
    // forged to length 0 — index out of bounds in the next step (fmi2Fatal). Now rejected by
    // `Postprocessing::check_restored` (as are forged parameters, Q tables, clocks).
    (
        "Postprocessing4",
        "empty-buffer",
        1,
        &[(1509, 64), (1888, 12)],
    ),
    // The model's copy of s4avg (u32 at payload bytes 208..212; the variable itself is
    // range-checked to [1, 10000] on fmi2SetInteger) forged to ~4.3e9: Homeokinetic::step
    // averages over `s4avg` history columns, ~35 s per step (fuzz input: byte 211 = 91).
    (
        "Homeokinesis1",
        "slow-loop",
        0,
        &[(209, 255), (210, 255), (211, 255)],
    ),
];

fn forged(f: &Fmu, steps: usize, edits: &[(usize, u8)]) -> Vec<u8> {
    let mut i = f.instantiate("seed");
    i.init(0.0);
    for k in 0..steps {
        assert_eq!(i.do_step(k as f64 * 0.1, 0.1), Fmi2Status::Ok);
    }
    let mut s = i.get_state();
    let mut b = i.serialize_state(s);
    i.free_state(&mut s);
    let off = payload_offset(&b).unwrap();
    for &(at, v) in edits {
        b[off + at] = v;
    }
    fix_header(&mut b);
    b
}

#[test]
#[ignore = "run by forged_states_neither_abort_nor_hang in a child process"]
fn forged_state_child() {
    let Ok(name) = std::env::var("GOS_FORGED_CASE") else {
        return;
    };
    let &(id, _, steps, edits) = CASES
        .iter()
        .find(|c| format!("{}/{}", c.0, c.1) == name)
        .unwrap();
    let f = Fmu::load(id);
    let bytes = forged(&f, steps, edits);
    let mut i = f.instantiate("victim");
    i.init(0.0);
    let (st, mut s) = i.deserialize_state(&bytes);
    // A panic inside the FMU is contained as fmi2Fatal; for a forged input it is still a bug.
    assert_ne!(st, Fmi2Status::Fatal, "{:?}", i.log());
    if matches!(st, Fmi2Status::Ok | Fmi2Status::Warning) {
        let mut r = f.instantiate("restored");
        r.init(0.0);
        for t0 in [0.0, steps as f64 * 0.1] {
            assert_eq!(r.set_state(s), Fmi2Status::Ok, "{:?}", r.log());
            for k in 0..3 {
                let st = r.do_step(t0 + k as f64 * 0.1, 0.1);
                assert_ne!(st, Fmi2Status::Fatal, "{:?}", r.log());
                if st != Fmi2Status::Ok {
                    break;
                }
            }
        }
        i.free_state(&mut s);
    }
    eprintln!("CHILD DONE {name}: deserialized with {st:?}");
}

/// Forged Homeokinesis1 states (checksum recomputed) are rejected by the model's
/// `check_restored` (parameters and buffer sizes), so they never reach a step.
#[test]
fn forged_controller_states_neither_abort_nor_hang() {
    forged_cases_survive("Homeokinesis1");
}

/// Forged WheeledRobot states: rejected by `WheeledSim::check_restored` (parameters, handles,
/// counts, poses: the "hang" case), or adopted as states from elsewhere, whose rapier world is
/// rebuilt from the checked body motion, so a forged solver index ("alloc-abort-2") never
/// reaches rapier.
#[test]
fn forged_plant_states_neither_abort_nor_hang() {
    forged_cases_survive("WheeledRobot");
}

/// Forged framework states: rejected by the models' `check_restored`.
#[test]
fn forged_framework_states_neither_abort_nor_hang() {
    forged_cases_survive("Postprocessing4");
}

/// Forged Hand states: rejected by `HandSim::check_restored` and the plausibility bounds of the
/// rebuild, or adopted with a rebuilt world; none may abort, hang or panic in a later step.
#[test]
fn forged_hand_states_neither_abort_nor_hang() {
    forged_cases_survive("Hand");
}

fn forged_cases_survive(model: &str) {
    let mut bad = Vec::new();
    for (id, case, _, _) in CASES.iter().filter(|c| c.0 == model) {
        let name = format!("{id}/{case}");
        let mut child = Command::new(std::env::current_exe().unwrap())
            .args([
                "--exact",
                "forged_state_child",
                "--ignored",
                "--nocapture",
                "--test-threads=1",
            ])
            .env("GOS_FORGED_CASE", &name)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        // Read stderr while the child runs (a full pipe would stall it), then look for its marker.
        let mut pipe = child.stderr.take().unwrap();
        let reader = std::thread::spawn(move || {
            let mut text = String::new();
            let _ = std::io::Read::read_to_string(&mut pipe, &mut text);
            text
        });
        let t = Instant::now();
        let status = loop {
            if let Some(s) = child.try_wait().unwrap() {
                break Some(s);
            }
            if t.elapsed() > Duration::from_secs(60) {
                child.kill().unwrap();
                child.wait().unwrap();
                break None;
            }
            std::thread::sleep(Duration::from_millis(100));
        };
        let text = reader.join().unwrap_or_default();
        let marker = format!("CHILD DONE {name}:");
        match status {
            // A child that ran no test (renamed target, missing variable) also exits 0.
            Some(s) if s.success() && text.contains(&marker) => {}
            Some(s) if s.success() => bad.push(format!(
                "{name}: the child exited 0 without running its body (no '{marker}' line): {text}"
            )),
            Some(s) => bad.push(format!("{name}: child died ({s})")),
            None => bad.push(format!("{name}: hang (> 60 s)")),
        }
    }
    assert!(bad.is_empty(), "{bad:?}");
}

/// Export-layer bug found by `gos_fuzz run state:Postprocessing4` (seed 23, iterations 154530,
/// 290212, 468376, 1182537) and fixed in fmi2/src/export/state_codec.rs: the machine state and the times
/// of the clock are part of a serialized state and were restored unchecked, so a forged state
/// claiming "fatal" was accepted and fmi2SetFMUstate locked the instance in fatal forever
/// (every later call, SetFMUstate included, refused). Now such states, and states with a
/// non-finite time, are rejected by fmi2DeSerializeFMUstate with fmi2Error.
/// Payload layout (bincode, fixint, little endian): clock.state u32 variant (Fatal = 6), then
/// clock.time f64.
#[test]
fn forged_clock_in_a_state_is_rejected() {
    let f = Fmu::load("Passthrough");
    let mut i = f.instantiate("forge");
    i.init(0.0);
    assert_eq!(i.do_step(0.0, 0.1), Fmi2Status::Ok);
    let mut s = i.get_state();
    let genuine = i.serialize_state(s);
    i.free_state(&mut s);
    let payload = payload_offset(&genuine).unwrap();
    // The genuine state is in stepComplete (variant 2) at t = 0.1: the layout is as assumed.
    assert_eq!(genuine[payload..payload + 4], 2u32.to_le_bytes());
    assert_eq!(genuine[payload + 4..payload + 12], 0.1f64.to_le_bytes());
    let forge = |edit: &dyn Fn(&mut [u8])| {
        let mut b = genuine.clone();
        edit(&mut b[payload..]);
        fix_header(&mut b);
        b
    };
    let cases: [(&str, Vec<u8>); 3] = [
        (
            "fatal",
            forge(&|p| p[0..4].copy_from_slice(&6u32.to_le_bytes())),
        ),
        (
            "NaN time",
            forge(&|p| p[4..12].copy_from_slice(&f64::NAN.to_le_bytes())),
        ),
        (
            "infinite time",
            forge(&|p| p[4..12].copy_from_slice(&f64::INFINITY.to_le_bytes())),
        ),
    ];
    for (what, bytes) in &cases {
        i.clear_log();
        let (st, p) = i.deserialize_state(bytes);
        assert_eq!(st, Fmi2Status::Error, "forged state ({what}) accepted");
        assert!(p.is_null());
        assert!(
            i.logged(Fmi2Status::Error, "fmi2DeSerializeFMUstate"),
            "{what}: {:?}",
            i.log()
        );
    }
    // A genuine state still restores, also into a fresh instance.
    let mut j = f.instantiate("fresh");
    j.init(0.0);
    let (st, mut p) = j.deserialize_state(&genuine);
    assert_eq!(st, Fmi2Status::Ok, "{:?}", j.log());
    assert_eq!(j.set_state(p), Fmi2Status::Ok);
    assert_eq!(j.do_step(0.1, 0.1), Fmi2Status::Ok, "{:?}", j.log());
    j.free_state(&mut p);
}
