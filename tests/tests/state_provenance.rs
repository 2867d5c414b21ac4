//! Serialized FMU states across processes (fmi2/src/export/state_provenance.rs).
//!
//! A state serialized by this process and deserialized in it (also by another copy of the FMU,
//! loaded from another folder, as fmpy does) restores bit-identically without a warning. A
//! state deserialized in another process is a state from elsewhere: plain-data models
//! (Homeokinesis1) restore it bit-identically; the plants rebuild their physics world from
//! the checked body motion, return fmi2Warning with a log line saying so, and continue the
//! same motion (not bit for bit).

use fmi2::abi::Fmi2Status;
use std::process::Command;
use system_tests::Fmu;

const H: f64 = 0.1;
const BEFORE: usize = 40;
const AFTER: usize = 30;

/// Inputs at step k: every Real input gets its own slow sine (drives the plants around).
fn drive(i: &mut system_tests::Instance, f: &Fmu, k: usize) {
    let inputs: Vec<u32> = real_vrs(f, "input");
    let t = k as f64 * H;
    let v: Vec<f64> = (0..inputs.len())
        .map(|j| 0.8 * (0.3 * t + j as f64).sin().signum() * (0.5 + 0.5 * (0.11 * t).cos()))
        .collect();
    assert_eq!(i.set_real(&inputs, &v), Fmi2Status::Ok);
}

fn real_vrs(f: &Fmu, causality: &str) -> Vec<u32> {
    f.md.vars
        .iter()
        .filter(|v| v.ty == "Real" && v.causality == causality)
        .map(|v| v.vr)
        .collect()
}

/// Steps `AFTER` times from step `BEFORE`; every Real output of every step.
fn continue_run(i: &mut system_tests::Instance, f: &Fmu) -> Vec<Vec<f64>> {
    let outs = real_vrs(f, "output");
    (BEFORE..BEFORE + AFTER)
        .map(|k| {
            drive(i, f, k);
            assert_eq!(i.do_step(k as f64 * H, H), Fmi2Status::Ok, "{:?}", i.log());
            i.get_real(&outs).1
        })
        .collect()
}

/// The serialized state after `BEFORE` steps and the original's continuation.
fn original(id: &str) -> (Vec<u8>, Vec<Vec<f64>>) {
    let f = Fmu::load(id);
    let mut i = f.instantiate("original");
    i.init(0.0);
    for k in 0..BEFORE {
        drive(&mut i, &f, k);
        assert_eq!(i.do_step(k as f64 * H, H), Fmi2Status::Ok, "{:?}", i.log());
    }
    let mut s = i.get_state();
    let bytes = i.serialize_state(s);
    i.free_state(&mut s);
    (bytes, continue_run(&mut i, &f))
}

/// Deserializes `bytes` into a fresh instance of a fresh copy of the FMU and continues.
fn restore(id: &str, bytes: &[u8]) -> (Fmi2Status, Vec<String>, Vec<Vec<f64>>) {
    let f = Fmu::load(id);
    let mut i = f.instantiate("restored");
    i.init(0.0);
    let (st, mut s) = i.deserialize_state(bytes);
    let log = i.log().iter().map(|m| m.message.clone()).collect();
    assert!(!s.is_null(), "{id}: state rejected: {log:?}");
    assert_eq!(i.set_state(s), Fmi2Status::Ok);
    i.free_state(&mut s);
    (st, log, continue_run(&mut i, &f))
}

#[test]
#[ignore = "run by the tests below in a child process"]
fn provenance_child() {
    let (Ok(id), Ok(path)) = (
        std::env::var("GOS_PROVENANCE_FMU"),
        std::env::var("GOS_PROVENANCE_STATE"),
    ) else {
        return;
    };
    let (st, log, rows) = restore(&id, &std::fs::read(path).unwrap());
    println!("STATUS {st:?}");
    for m in log {
        println!("LOG {m}");
    }
    for r in rows {
        let bits: Vec<String> = r.iter().map(|x| format!("{:016x}", x.to_bits())).collect();
        println!("ROW {}", bits.join(" "));
    }
}

/// Restores `bytes` of `id` in a child process: (status, log lines, rows).
fn restore_elsewhere(id: &str, bytes: &[u8]) -> (String, Vec<String>, Vec<Vec<f64>>) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("state.bin");
    std::fs::write(&path, bytes).unwrap();
    let out = system_tests::child::output(
        Command::new(std::env::current_exe().unwrap())
            .args(["--exact", "provenance_child", "--ignored", "--nocapture"])
            .args(["--test-threads=1"])
            .env("GOS_PROVENANCE_FMU", id)
            .env("GOS_PROVENANCE_STATE", &path),
    );
    assert!(
        out.status.success(),
        "child failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let mut status = String::new();
    let (mut log, mut rows) = (Vec::new(), Vec::new());
    for l in text.lines() {
        // libtest's "test provenance_child ... " may precede the first line.
        if let Some((_, s)) = l.split_once("STATUS ") {
            status = s.to_string();
        } else if let Some(m) = l.strip_prefix("LOG ") {
            log.push(m.to_string());
        } else if let Some(r) = l.strip_prefix("ROW ") {
            let row = r
                .split(' ')
                .filter(|w| !w.is_empty())
                .map(|w| f64::from_bits(u64::from_str_radix(w, 16).unwrap()))
                .collect();
            rows.push(row);
        }
    }
    assert_eq!(rows.len(), AFTER, "child output: {text}");
    (status, log, rows)
}

fn bits(rows: &[Vec<f64>]) -> Vec<u64> {
    rows.iter().flatten().map(|x| x.to_bits()).collect()
}

#[test]
fn same_process_other_copy_restores_bit_identically() {
    for id in ["Homeokinesis1", "WheeledRobot", "Hand"] {
        let (bytes, reference) = original(id);
        let (st, log, rows) = restore(id, &bytes);
        assert_eq!(st, Fmi2Status::Ok, "{id}: {log:?}");
        assert!(
            bits(&rows) == bits(&reference),
            "{id}: continuation differs"
        );
    }
}

#[test]
fn plain_data_state_from_another_process_restores_bit_identically() {
    let (bytes, reference) = original("Homeokinesis1");
    let (st, log, rows) = restore_elsewhere("Homeokinesis1", &bytes);
    assert_eq!(st, "Ok", "{log:?}");
    assert!(bits(&rows) == bits(&reference), "continuation differs");
}

#[test]
fn plant_state_from_another_process_is_rebuilt_and_continues_the_motion() {
    let (bytes, reference) = original("WheeledRobot");
    let (st, log, rows) = restore_elsewhere("WheeledRobot", &bytes);
    assert_eq!(st, "Warning", "{log:?}");
    assert!(
        log.iter().any(|m| m.contains("fmi2DeSerializeFMUstate")
            && m.contains("not serialized by this process")
            && m.contains("not bit-identical")),
        "{log:?}"
    );
    // Compare the pose outputs (x, y): the same motion within 5 mm over 3 s.
    let f = Fmu::load("WheeledRobot");
    let outs = real_vrs(&f, "output");
    let at = |name: &str| outs.iter().position(|&v| v == f.md.vr(name)).unwrap();
    let (x, y) = (at("x"), at("y"));
    let mut worst = 0.0f64;
    for (a, b) in reference.iter().zip(&rows) {
        worst = worst.max((a[x] - b[x]).hypot(a[y] - b[y]));
    }
    let moved = (reference[0][x] - reference[AFTER - 1][x])
        .hypot(reference[0][y] - reference[AFTER - 1][y]);
    eprintln!("WheeledRobot from another process: {worst:.2e} m off over {moved:.2} m travelled");
    assert!(moved > 0.3, "the robot hardly moved ({moved} m)");
    assert!(worst < 5e-3, "{worst} m");
    // Hand: rebuilt as well (its own test compares the motion, fmu_plant/tests/hand_state.rs).
    let (bytes, _) = original("Hand");
    let (st, log, _) = restore_elsewhere("Hand", &bytes);
    assert_eq!(st, "Warning", "{log:?}");
}
