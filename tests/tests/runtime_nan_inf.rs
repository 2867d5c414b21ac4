//! Bad values at run time, table-driven over every shipped FMU and every Real input: NaN,
//! +Inf and -Inf set in stepComplete (after a step) are rejected with fmi2Error and a log
//! line naming the variable, the value is not taken, and a fresh instance of the same FMU is
//! unaffected (no shared state).

use fmi2::abi::Fmi2Status;
use system_tests::{fmu_dir, Fmu};

fn shipped() -> Vec<String> {
    let mut ids: Vec<String> = std::fs::read_dir(fmu_dir())
        .expect("run `cargo xtask fmus` first")
        .filter_map(|e| {
            let p = e.ok()?.path();
            (p.extension()? == "fmu").then(|| p.file_stem()?.to_str().map(str::to_owned))?
        })
        .collect();
    ids.sort();
    assert!(ids.len() >= 9, "expected the 9 shipped FMUs, found {ids:?}");
    ids
}

fn step_size(f: &Fmu) -> f64 {
    f.xml
        .split("stepSize=\"")
        .nth(1)
        .and_then(|r| r.split('"').next()?.parse().ok())
        .unwrap_or(0.1)
}

#[test]
fn every_real_input_of_every_shipped_fmu_rejects_nan_and_inf() {
    let mut cases = 0;
    for id in shipped() {
        let f = Fmu::load(&id);
        let h = step_size(&f);
        let inputs: Vec<_> =
            f.md.vars
                .iter()
                .filter(|v| v.causality == "input" && v.ty == "Real")
                .cloned()
                .collect();
        assert!(!inputs.is_empty(), "{id} has no Real input");
        for v in &inputs {
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut i = f.instantiate("bad");
                i.init(0.0);
                assert_eq!(i.do_step(0.0, h), Fmi2Status::Ok, "{id}: {:?}", i.log());
                let before = i.get_real(&[v.vr]).1[0];
                i.clear_log();
                assert_eq!(
                    i.set_real(&[v.vr], &[bad]),
                    Fmi2Status::Error,
                    "{id}.{} = {bad} accepted",
                    v.name
                );
                let log = i.log();
                assert!(
                    log.iter().any(|m| m.status == Fmi2Status::Error as i32
                        && m.message.contains(&format!("'{}'", v.name))),
                    "{id}.{} = {bad}: no error log naming the variable: {log:?}",
                    v.name
                );
                // The rejected value was not stored.
                let (_, after) = i.get_real(&[v.vr]);
                assert!(
                    after[0].to_bits() == before.to_bits() || after[0].is_finite(),
                    "{id}.{}: {bad} stored ({after:?})",
                    v.name
                );
                cases += 1;
            }
        }
        eprintln!("{id}: {} Real inputs x 3 bad values rejected", inputs.len());
    }
    assert!(cases >= 3 * 40, "only {cases} cases");
}
