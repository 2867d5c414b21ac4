// Shared by the build scripts of the crates whose models are generic in their channel count
// (`include!`d, so that the parsing of `GOS_FMU_CHANNELS` exists once and needs no build
// dependency). Not a module of `fmi2`.

/// The channel counts to export: `shipped`, then every other count in `GOS_FMU_CHANNELS`
/// (`cargo xtask fmus --channels 3,7` sets it), in order and without repeats.
fn exported_counts(shipped: &[usize]) -> Vec<usize> {
    println!("cargo:rerun-if-env-changed=GOS_FMU_CHANNELS");
    let mut counts = shipped.to_vec();
    for c in std::env::var("GOS_FMU_CHANNELS").unwrap_or_default().split(',') {
        let c = c.trim();
        if c.is_empty() {
            continue;
        }
        match c.parse::<usize>() {
            Ok(k @ 1..=1000) if !counts.contains(&k) => counts.push(k),
            Ok(1..=1000) => {}
            _ => panic!("GOS_FMU_CHANNELS: {c:?} is not a channel count in 1..=1000"),
        }
    }
    counts
}

/// Writes `$OUT_DIR/exported_fmus.rs`: one `fmi2::export_fmus!` over `models`.
fn write_exported_fmus(models: &[String]) {
    let out = std::path::Path::new(&std::env::var("OUT_DIR").unwrap()).join("exported_fmus.rs");
    std::fs::write(out, format!("fmi2::export_fmus!({});\n", models.join(", "))).unwrap();
}
