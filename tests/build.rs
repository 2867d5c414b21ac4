//! Builds the master's C logger shim (one file for both hosts, `master/src/import/logger.c`)
//! with this host's symbol names, to hand to the FMUs under test.
fn main() {
    println!("cargo:rerun-if-changed=../master/src/import/logger.c");
    cc::Build::new()
        .file("../master/src/import/logger.c")
        .define("GOS_LOGGER", "gos_test_logger")
        .define("GOS_LOG_SINK", "gos_test_log_sink")
        .warnings(true)
        .compile("gos_test_logger");
}
