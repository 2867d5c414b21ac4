//! Builds the C logger shim (stable Rust cannot define a C-variadic function) with the
//! master's symbol names, and links libm so that FMUs which expect the master to provide it
//! load.
fn main() {
    println!("cargo:rerun-if-changed=src/import/logger.c");
    cc::Build::new()
        .file("src/import/logger.c")
        .define("GOS_LOGGER", "gos_master_logger")
        .define("GOS_LOG_SINK", "gos_master_log_sink")
        .define("GOS_MEMORY_CALLBACKS", None)
        .warnings(true)
        .compile("gos_master_logger");
    println!("cargo:rustc-link-lib=m");
}
