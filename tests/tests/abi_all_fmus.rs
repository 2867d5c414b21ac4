//! Every shipped FMU in the FMU directory (`cargo xtask fmus`) through the real C ABI: the XML
//! of the zip equals the binary's, every variable reads back its start, the state machine,
//! FMU state round trip.

use system_tests::{checks, fmu_dir, Fmu};

fn shipped() -> Vec<String> {
    let dir = fmu_dir();
    let mut ids: Vec<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| {
            panic!(
                "{}: {e}: run `cargo xtask fmus` first (cargo xtask test does it)",
                dir.display()
            )
        })
        .filter_map(|e| {
            let p = e.ok()?.path();
            (p.extension()? == "fmu").then(|| p.file_stem()?.to_str().map(str::to_owned))?
        })
        .collect();
    ids.sort();
    assert!(
        !ids.is_empty(),
        "no FMU in {}: run `cargo xtask fmus` first (cargo xtask test does it)",
        dir.display()
    );
    ids
}

#[test]
fn every_shipped_fmu_passes_the_common_checks() {
    for id in shipped() {
        let f = Fmu::load(&id);
        checks::xml_matches_binary(&f);
        checks::all_variables_readable(&f);
        let states = [
            "instantiated",
            "initializationMode",
            "stepComplete",
            "terminated",
            "error",
        ];
        checks::state_machine_table(&f, &states, &|s| (checks::reach(&f, s), 0.0));
        let h = f
            .xml
            .split("stepSize=\"")
            .nth(1)
            .and_then(|r| r.split('"').next()?.parse().ok())
            .unwrap_or(0.1);
        checks::state_round_trip(&f, h);
        eprintln!("{id}: ok");
    }
}
