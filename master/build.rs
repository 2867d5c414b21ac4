//! Builds the C logger trampoline (stable Rust cannot define a C-variadic function) and links
//! libm so that FMUs which expect the master to provide it load.
fn main() {
    println!("cargo:rerun-if-changed=src/logger.c");
    cc::Build::new()
        .file("src/logger.c")
        .warnings(true)
        .compile("gos_master_logger");
    println!("cargo:rustc-link-lib=m");
}
