//! Helpers shared by the system tests: locating built FMUs, loading their binaries.
