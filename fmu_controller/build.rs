//! Generates the list of exported models: `Homeokinesis<K>` for the shipped counts 1 and 15
//! and for every count in `GOS_FMU_CHANNELS` (set by `cargo xtask fmus --channels 3,7`), and
//! `Primitives4`, which exists for four wheels only.

use std::{env, fs, path::Path};

fn main() {
    println!("cargo:rerun-if-env-changed=GOS_FMU_CHANNELS");
    let mut counts = vec![1, 15];
    for c in env::var("GOS_FMU_CHANNELS").unwrap_or_default().split(',') {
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
    let mut models: Vec<String> = counts
        .iter()
        .map(|k| format!("Homeokinesis<{k}>"))
        .collect();
    models.push("Primitives4".into());
    let out = Path::new(&env::var("OUT_DIR").unwrap()).join("exported_fmus.rs");
    fs::write(out, format!("fmi2::export_fmus!({});\n", models.join(", "))).unwrap();
}
