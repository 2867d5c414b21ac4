//! Builds the C-variadic logger shim (csrc/logger.c) the tests hand to the FMUs.
fn main() {
    println!("cargo:rerun-if-changed=csrc/logger.c");
    cc::Build::new()
        .file("csrc/logger.c")
        .warnings(true)
        .compile("gos_test_logger");
}
