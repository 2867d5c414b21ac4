//! FMUs used only by tests and benchmarks.
