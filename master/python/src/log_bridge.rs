//! The master's warnings and the FMUs' log messages (the `log` facade) go to Python's `logging`:
//! logger `gos_fmi` for the master's own, `gos_fmi.fmu` for what FMUs log. With no logging
//! configured, Python prints warnings and errors to stderr (its last-resort handler), as the
//! command line does; `logging.getLogger("gos_fmi").setLevel(...)` chooses otherwise.

use pyo3::prelude::*;
use std::sync::Once;

struct PythonLogging;

impl log::Log for PythonLogging {
    fn enabled(&self, metadata: &log::Metadata<'_>) -> bool {
        matches!(metadata.target(), "master" | "fmu")
    }

    fn log(&self, record: &log::Record<'_>) {
        if !self.enabled(record.metadata()) {
            return;
        }
        let level = match record.level() {
            log::Level::Error => 40,
            log::Level::Warn => 30,
            log::Level::Info => 20,
            log::Level::Debug | log::Level::Trace => 10,
        };
        let name = if record.target() == "fmu" {
            "gos_fmi.fmu"
        } else {
            "gos_fmi"
        };
        let text = record.args().to_string();
        // Not `attach`, which panics while the interpreter shuts down: then an FMU freed at
        // exit logs into the void instead (the reason this is not pyo3-log, which attaches).
        Python::try_attach(|py| {
            let sent = py
                .import("logging")
                .and_then(|logging| logging.call_method1("getLogger", (name,)))
                .and_then(|logger| logger.call_method1("log", (level, text)));
            if let Err(e) = sent {
                e.write_unraisable(py, None);
            }
        });
    }

    fn flush(&self) {}
}

/// Installs the bridge once per process, unless another logger came first (the command line of
/// `gos-master`, which prints as `master` does).
pub fn install() {
    static ONCE: Once = Once::new();
    static LOGGER: PythonLogging = PythonLogging;
    ONCE.call_once(|| {
        if log::set_logger(&LOGGER).is_ok() {
            log::set_max_level(log::LevelFilter::Info);
        }
    });
}
