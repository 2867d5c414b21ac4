//! Checks that every FMU of the workspace must pass through the C ABI, whatever its model.
//! Each panics with a message on failure.

use crate::{Fmu, Instance, XmlVar};
use fmi2::abi::Fmi2Status;

/// The XML inside the zip is exactly what the binary exports for that model.
pub fn xml_matches_binary(fmu: &Fmu) {
    let xmls = fmu.binary_model_descriptions();
    assert!(
        !xmls.is_empty(),
        "{}: gosFmuModelDescription(0) is NULL",
        fmu.id
    );
    let needle = format!("modelIdentifier=\"{}\"", fmu.id);
    let mine: Vec<&String> = xmls.iter().filter(|x| x.contains(&needle)).collect();
    assert_eq!(
        mine.len(),
        1,
        "{}: binary exports {} descriptions of this model",
        fmu.id,
        mine.len()
    );
    assert_eq!(
        mine[0], &fmu.xml,
        "{}: modelDescription.xml of the zip differs from the binary's",
        fmu.id
    );
}

/// Parses an XML start value of `v` and compares it with what the instance returns.
fn read_matches_start(inst: &mut Instance, v: &XmlVar) {
    let what = format!("{}: {} '{}' (vr {})", inst.fmu.id, v.ty, v.name, v.vr);
    match v.ty.as_str() {
        "Real" => {
            let (s, x) = inst.get_real(&[v.vr]);
            assert_eq!(s, Fmi2Status::Ok, "{what}: {:?}", inst.log());
            if let Some(start) = &v.start {
                let want: f64 = start.parse().unwrap();
                assert_eq!(
                    x[0].to_bits(),
                    want.to_bits(),
                    "{what}: read {} but start is {start}",
                    x[0]
                );
            }
        }
        "Integer" => {
            let (s, x) = inst.get_integer(&[v.vr]);
            assert_eq!(s, Fmi2Status::Ok, "{what}: {:?}", inst.log());
            if let Some(start) = &v.start {
                assert_eq!(x[0], start.parse::<i32>().unwrap(), "{what}");
            }
        }
        "Boolean" => {
            let (s, x) = inst.get_boolean(&[v.vr]);
            assert_eq!(s, Fmi2Status::Ok, "{what}: {:?}", inst.log());
            if let Some(start) = &v.start {
                assert_eq!(x[0], start == "true" || start == "1", "{what}");
            }
        }
        "String" => {
            let (s, x) = inst.get_string(&[v.vr]);
            assert_eq!(s, Fmi2Status::Ok, "{what}: {:?}", inst.log());
            if let Some(start) = &v.start {
                assert_eq!(&x[0], start, "{what}");
            }
        }
        t => panic!("{what}: unexpected type {t}"),
    }
}

/// Every variable of the XML can be read with its type in initialization mode, and reads back
/// its start value; reading it with a type whose range does not contain the vr is an error.
pub fn all_variables_readable(fmu: &Fmu) {
    let mut inst = fmu.instantiate("readable");
    assert_eq!(inst.setup(0.0, None), Fmi2Status::Ok);
    assert_eq!(inst.enter_init(), Fmi2Status::Ok, "{:?}", inst.log());
    let md = fmu.md.clone();
    assert!(!md.vars.is_empty());
    for v in &md.vars {
        read_matches_start(&mut inst, v);
    }
    // One past the last vr of each type is unknown.
    for ty in ["Real", "Integer", "Boolean", "String"] {
        let n = md.vars.iter().filter(|v| v.ty == ty).count() as u32;
        let mut bad = fmu.instantiate("badvr");
        bad.setup(0.0, None);
        bad.enter_init();
        let s = match ty {
            "Real" => bad.get_real(&[n]).0,
            "Integer" => bad.get_integer(&[n]).0,
            "Boolean" => bad.get_boolean(&[n]).0,
            _ => bad.get_string(&[n]).0,
        };
        assert_eq!(
            s,
            Fmi2Status::Error,
            "{}: {ty} vr {n} should be unknown",
            fmu.id
        );
        assert!(
            bad.logged(Fmi2Status::Error, &format!("unknown value reference {n}")),
            "{:?}",
            bad.log()
        );
    }
}

/// A deterministic input signal for Real input `i` at step `k`, inside the input's range.
pub fn signal(v: &XmlVar, i: usize, k: usize) -> f64 {
    // Around the start value, by half its size (or +-0.5 around 0): inputs such as gains
    // that must stay positive stay positive.
    let s: f64 = v.start.as_deref().map_or(0.0, |s| s.parse().unwrap());
    let scale = if s == 0.0 { 1.0 } else { s.abs() };
    let x = s + 0.5 * scale * (0.37 * k as f64 + 1.3 * i as f64).sin();
    let lo = v
        .min
        .as_deref()
        .map_or(f64::NEG_INFINITY, |m| m.parse().unwrap());
    let hi = v
        .max
        .as_deref()
        .map_or(f64::INFINITY, |m| m.parse().unwrap());
    x.clamp(lo, hi)
}

/// Real inputs and all outputs (any type as bits) of an FMU.
pub struct Io {
    pub real_inputs: Vec<XmlVar>,
    pub real_outputs: Vec<u32>,
    pub int_outputs: Vec<u32>,
    pub bool_outputs: Vec<u32>,
}

impl Io {
    pub fn of(fmu: &Fmu) -> Io {
        let by = |ty: &str, c: &str| {
            fmu.md
                .vars
                .iter()
                .filter(|v| v.ty == ty && v.causality == c)
                .cloned()
                .collect::<Vec<_>>()
        };
        Io {
            real_inputs: by("Real", "input"),
            real_outputs: by("Real", "output").iter().map(|v| v.vr).collect(),
            int_outputs: by("Integer", "output").iter().map(|v| v.vr).collect(),
            bool_outputs: by("Boolean", "output").iter().map(|v| v.vr).collect(),
        }
    }

    /// Steps `n` times from `t0` with step `h`, driving the Real inputs with [`signal`]
    /// (step index offset `k0`); returns every output after every step, as bits.
    pub fn run(&self, inst: &mut Instance, t0: f64, h: f64, k0: usize, n: usize) -> Vec<u64> {
        let mut out = Vec::new();
        let vrs: Vec<u32> = self.real_inputs.iter().map(|v| v.vr).collect();
        for k in k0..k0 + n {
            let u: Vec<f64> = self
                .real_inputs
                .iter()
                .enumerate()
                .map(|(i, v)| signal(v, i, k))
                .collect();
            assert_eq!(inst.set_real(&vrs, &u), Fmi2Status::Ok, "{:?}", inst.log());
            let t = t0 + (k - k0) as f64 * h;
            let s = inst.do_step(t, h);
            assert!(
                s <= Fmi2Status::Warning,
                "doStep at {t}: {s:?} {:?}",
                inst.log()
            );
            let (s, y) = inst.get_real(&self.real_outputs);
            assert_eq!(s, Fmi2Status::Ok);
            out.extend(y.iter().map(|y| y.to_bits()));
            let (_, yi) = inst.get_integer(&self.int_outputs);
            out.extend(yi.iter().map(|&y| y as u64));
            let (_, yb) = inst.get_boolean(&self.bool_outputs);
            out.extend(yb.iter().map(|&y| y as u64));
        }
        out
    }
}

/// Get/set FMU state and serialize/deserialize (into another instance) continue bit-identically;
/// corrupted, truncated and foreign buffers are rejected with fmi2Error.
pub fn state_round_trip(fmu: &Fmu, h: f64) {
    let io = Io::of(fmu);
    let mut a = fmu.instantiate("a");
    a.init(0.0);
    io.run(&mut a, 0.0, h, 0, 20);
    let t1 = 20.0 * h;
    let mut s = a.get_state();
    let first = io.run(&mut a, t1, h, 20, 20);
    assert_eq!(a.set_state(s), Fmi2Status::Ok, "{:?}", a.log());
    let again = io.run(&mut a, t1, h, 20, 20);
    assert_eq!(
        first, again,
        "{}: continuation after fmi2SetFMUstate differs",
        fmu.id
    );

    let bytes = a.serialize_state(s);
    let mut b = fmu.instantiate("b");
    let (st, s2) = b.deserialize_state(&bytes);
    assert_eq!(st, Fmi2Status::Ok, "{:?}", b.log());
    assert_eq!(b.set_state(s2), Fmi2Status::Ok, "{:?}", b.log());
    let third = io.run(&mut b, t1, h, 20, 20);
    assert_eq!(
        first, third,
        "{}: continuation after deserialization differs",
        fmu.id
    );
    // Re-serializing the deserialized state gives the same bytes.
    assert_eq!(b.serialize_state(s2), bytes);

    // Single-byte corruptions (every byte of small states; the header and a spread sample
    // of large ones) and truncations are detected. One instance takes all the bad buffers:
    // fmi2DeSerializeFMUstate stays legal in state error.
    let mut c = fmu.instantiate("corrupt");
    let positions: Vec<usize> = if bytes.len() <= 4096 {
        (0..bytes.len()).collect()
    } else {
        (0..128)
            .chain((128..bytes.len()).step_by(bytes.len() / 1024))
            .collect()
    };
    // A flipped byte of the provenance tag leaves the checksummed payload intact: the state
    // is then one from elsewhere, accepted (plants: fmi2Warning, world rebuilt).
    let off = crate::fuzz_state::payload_offset(&bytes).unwrap();
    let tag = off - 32..off;
    let mut rejected = 0;
    for i in positions.iter().copied().chain(tag.clone()) {
        let mut bad = bytes.clone();
        bad[i] ^= 0x5a;
        let (st, mut p) = c.deserialize_state(&bad);
        if tag.contains(&i) {
            assert!(
                matches!(st, Fmi2Status::Ok | Fmi2Status::Warning) && !p.is_null(),
                "{}: state with a flipped tag byte {i} not adopted: {st:?} {:?}",
                fmu.id,
                c.log()
            );
            c.free_state(&mut p);
            continue;
        }
        assert_eq!(
            st,
            Fmi2Status::Error,
            "{}: byte {i} of {} flipped was accepted",
            fmu.id,
            bytes.len()
        );
        assert!(p.is_null());
        rejected += 1;
    }
    for n in [0, 1, 7, 8, 12, bytes.len() / 2, bytes.len() - 1] {
        let (st, _) = c.deserialize_state(&bytes[..n]);
        assert_eq!(
            st,
            Fmi2Status::Error,
            "{}: truncation to {n} bytes accepted",
            fmu.id
        );
    }
    let mut longer = bytes.clone();
    longer.push(0);
    assert_eq!(c.deserialize_state(&longer).0, Fmi2Status::Error);
    // Garbage of many lengths (deterministic LCG bytes).
    let mut x: u64 = 12345;
    for len in [16usize, 100, 1000, 100_000] {
        let g: Vec<u8> = (0..len)
            .map(|_| {
                x = x
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                (x >> 56) as u8
            })
            .collect();
        assert_eq!(c.deserialize_state(&g).0, Fmi2Status::Error);
    }
    assert!(rejected > 0);
    assert_eq!(a.free_state(&mut s), Fmi2Status::Ok);
    assert!(s.is_null(), "fmi2FreeFMUstate must set the pointer to NULL");
}

/// Four instances stepped on four threads give the same outputs as sequential runs.
pub fn threads_match_sequential(fmu: &Fmu, h: f64, steps: usize) {
    let io = Io::of(fmu);
    let run = |k0: usize| {
        let mut inst = fmu.instantiate(&format!("t{k0}"));
        inst.init(0.0);
        io.run(&mut inst, 0.0, h, k0, steps)
    };
    let seq: Vec<Vec<u64>> = (0..4).map(|i| run(i * 7)).collect();
    let par: Vec<Vec<u64>> = std::thread::scope(|sc| {
        let hs: Vec<_> = (0..4).map(|i| sc.spawn(move || run(i * 7))).collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(
        seq, par,
        "{}: threaded runs differ from sequential runs",
        fmu.id
    );
    // The four inputs differ, so the runs must too (else the check proves nothing).
    if !io.real_inputs.is_empty() {
        assert_ne!(seq[0], seq[1]);
    }
}

/// An instance in each reachable state without fault injection: instantiated,
/// initializationMode, stepComplete, terminated, error (via a bad step size).
pub fn reach<'a>(fmu: &'a Fmu, state: &str) -> Instance<'a> {
    let mut i = fmu.instantiate(state);
    match state {
        "instantiated" => {}
        "initializationMode" => {
            i.setup(0.0, None);
            assert_eq!(i.enter_init(), Fmi2Status::Ok);
        }
        "stepComplete" => i.init(0.0),
        "terminated" => {
            i.init(0.0);
            assert_eq!(i.terminate(), Fmi2Status::Ok);
        }
        "error" => {
            i.init(0.0);
            assert_eq!(i.do_step(0.0, -1.0), Fmi2Status::Error);
        }
        s => panic!("unknown state {s}"),
    }
    i.clear_log();
    i
}

/// The calls of the state-machine table.
pub const CALLS: &[&str] = &[
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2DoStep",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2SetReal",
    "fmi2GetFMUstate",
    "fmi2SetDebugLogging",
    "fmi2GetRealStatus",
];

/// Whether `call` is legal in `state` (FMI 2.0 section 4.2.4, as the export layer documents).
pub fn legal(state: &str, call: &str) -> bool {
    let get = [
        "initializationMode",
        "stepComplete",
        "stepFailed",
        "terminated",
        "error",
    ];
    let not_fatal = state != "fatal";
    match call {
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => state == "instantiated",
        "fmi2ExitInitializationMode" => state == "initializationMode",
        "fmi2DoStep" => state == "stepComplete",
        "fmi2Terminate" => state == "stepComplete" || state == "stepFailed",
        "fmi2Reset" | "fmi2GetFMUstate" | "fmi2SetDebugLogging" => not_fatal,
        "fmi2GetReal" => get.contains(&state),
        "fmi2SetReal" => ["instantiated", "initializationMode", "stepComplete"].contains(&state),
        "fmi2GetRealStatus" => state == "stepComplete" || state == "stepFailed",
        c => panic!("unknown call {c}"),
    }
}

/// Performs `call` on `inst` (time 0 / the instance's last step end `t`), with a Real input
/// `input_vr` for `fmi2SetReal` and a Real `read_vr` for `fmi2GetReal`.
pub fn perform(inst: &mut Instance, call: &str, t: f64, input_vr: u32, read_vr: u32) -> Fmi2Status {
    use fmi2::abi::FMI2_LAST_SUCCESSFUL_TIME;
    match call {
        "fmi2SetupExperiment" => inst.setup(0.0, None),
        "fmi2EnterInitializationMode" => inst.enter_init(),
        "fmi2ExitInitializationMode" => inst.exit_init(),
        "fmi2DoStep" => inst.do_step(t, 0.1),
        "fmi2Terminate" => inst.terminate(),
        "fmi2Reset" => inst.reset(),
        "fmi2GetReal" => inst.get_real(&[read_vr]).0,
        "fmi2SetReal" => inst.set_real(&[input_vr], &[0.25]),
        "fmi2GetFMUstate" => {
            let mut s: fmi2::abi::Fmi2FmuState = std::ptr::null_mut();
            let st = crate::status(unsafe { (inst.fmu.f.get_fmu_state.unwrap())(inst.c, &mut s) });
            if !s.is_null() {
                inst.free_state(&mut s);
            }
            st
        }
        "fmi2SetDebugLogging" => inst.set_debug_logging(true, &[]),
        "fmi2GetRealStatus" => {
            let mut x = 0.0;
            crate::status(unsafe {
                (inst.fmu.f.get_real_status.unwrap())(inst.c, FMI2_LAST_SUCCESSFUL_TIME, &mut x)
            })
        }
        c => panic!("unknown call {c}"),
    }
}

/// Every call of [`CALLS`] in every state `reach` gives: illegal ones return fmi2Error and log
/// the call and the state, legal ones do not return fmi2Error. Returns the number of cases.
pub fn state_machine_table<'f>(
    fmu: &'f Fmu,
    states: &[&str],
    reach: &dyn Fn(&str) -> (Instance<'f>, f64),
) -> usize {
    let input = fmu
        .md
        .vars
        .iter()
        .find(|v| v.ty == "Real" && v.causality == "input")
        .map_or(0, |v| v.vr);
    let read = fmu
        .md
        .vars
        .iter()
        .find(|v| v.ty == "Real")
        .map_or(0, |v| v.vr);
    let mut n = 0;
    for &state in states {
        for &call in CALLS {
            let (mut inst, t) = reach(state);
            let s = perform(&mut inst, call, t, input, read);
            if legal(state, call) {
                assert_ne!(
                    s,
                    Fmi2Status::Error,
                    "{}: {call} in {state} is legal but returned fmi2Error: {:?}",
                    fmu.id,
                    inst.log()
                );
            } else {
                assert_eq!(
                    s,
                    Fmi2Status::Error,
                    "{}: {call} in {state} is illegal but returned {s:?}",
                    fmu.id
                );
                let needle = format!("{call} is not allowed in state {state}");
                assert!(
                    inst.logged(Fmi2Status::Error, &needle),
                    "{}: no log '{needle}': {:?}",
                    fmu.id,
                    inst.log()
                );
            }
            n += 1;
        }
    }
    n
}
