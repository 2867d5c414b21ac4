//! Generates the list of exported models: `Preprocessing<K>` and `Postprocessing<K>` for the
//! shipped counts 4 and 15 and for every count in `GOS_FMU_CHANNELS` (set by
//! `cargo xtask fmus --channels 3,7`).

include!("../fmi2/build_support/exported_counts.rs");

fn main() {
    let counts = exported_counts(&[4, 15]);
    let pre = counts.iter().map(|k| format!("Preprocessing<{k}>"));
    let post = counts.iter().map(|k| format!("Postprocessing<{k}>"));
    write_exported_fmus(&pre.chain(post).collect::<Vec<_>>());
}
