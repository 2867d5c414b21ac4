//! `modelDescription/` holds the XML of every shipped FMU, and it is exactly the XML that the
//! FMU's binary exports and that its zip ships: one file per FMU, none stale, none missing.

use std::path::PathBuf;
use system_tests::{fmu_dir, Fmu};

#[test]
fn committed_model_descriptions_equal_the_binaries() {
    let committed_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../modelDescription");
    let mut committed: Vec<String> = std::fs::read_dir(&committed_dir)
        .unwrap()
        .filter_map(|e| {
            let p = e.ok()?.path();
            (p.extension()? == "xml").then(|| p.file_stem()?.to_str().map(str::to_owned))?
        })
        .collect();
    committed.sort();
    let mut built: Vec<String> = std::fs::read_dir(fmu_dir())
        .unwrap_or_else(|e| panic!("{e}: run `cargo xtask fmus` first"))
        .filter_map(|e| {
            let p = e.ok()?.path();
            (p.extension()? == "fmu").then(|| p.file_stem()?.to_str().map(str::to_owned))?
        })
        .collect();
    built.sort();
    assert_eq!(
        committed, built,
        "modelDescription/ and the built FMUs list different models"
    );
    for id in &built {
        let fmu = Fmu::load(id);
        let file = std::fs::read_to_string(committed_dir.join(format!("{id}.xml"))).unwrap();
        assert!(
            file == fmu.xml,
            "modelDescription/{id}.xml differs from the FMU's: run `cargo xtask fmus` and commit"
        );
        let from_binary = fmu.binary_model_descriptions();
        assert!(
            from_binary.contains(&file),
            "modelDescription/{id}.xml is not what the binary exports"
        );
    }
}
