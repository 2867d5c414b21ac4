//! Generates the list of exported models: `Homeokinesis<K>` for the shipped counts 1 and 15
//! and for every count in `GOS_FMU_CHANNELS` (set by `cargo xtask fmus --channels 3,7`), and
//! `Primitives4`, which exists for four wheels only.

include!("../fmi2/build_support/exported_counts.rs");

fn main() {
    let mut models: Vec<String> = exported_counts(&[1, 15])
        .iter()
        .map(|k| format!("Homeokinesis<{k}>"))
        .collect();
    models.push("Primitives4".into());
    write_exported_fmus(&models);
}
