//! How the `master` program shows what the library logs (the `log` facade): the engine's
//! warnings (target `"master"`) as `warning: <message>`, the lines FMUs log (target `"fmu"`)
//! as they come, both on stderr. What is forwarded at all is the library's [`master::LogLevel`]
//! (`-q`, `-v`), so nothing is filtered here; records of other targets are not shown.

use log::{Level, Log, Metadata, Record};

struct Stderr;

/// The line printed for a record, if any.
fn line(record: &Record) -> Option<String> {
    match record.target() {
        "fmu" => Some(record.args().to_string()),
        "master" => Some(match record.level() {
            Level::Error => format!("error: {}", record.args()),
            Level::Warn => format!("warning: {}", record.args()),
            _ => record.args().to_string(),
        }),
        _ => None,
    }
}

impl Log for Stderr {
    fn enabled(&self, metadata: &Metadata) -> bool {
        matches!(metadata.target(), "fmu" | "master")
    }
    fn log(&self, record: &Record) {
        if let Some(l) = line(record) {
            eprintln!("{l}");
        }
    }
    fn flush(&self) {}
}

/// Installs the stderr logger (once per process; later calls are no-ops).
pub fn install() {
    static LOGGER: Stderr = Stderr;
    if log::set_logger(&LOGGER).is_ok() {
        log::set_max_level(log::LevelFilter::Trace);
    }
}

#[cfg(test)]
mod tests {
    use super::line;

    #[test]
    fn engine_warnings_get_the_prefix_and_fmu_lines_stay_as_they_are() {
        let show = |target: &str, level, text: &str| {
            line(
                &log::Record::builder()
                    .target(target)
                    .level(level)
                    .args(format_args!("{text}"))
                    .build(),
            )
        };
        assert_eq!(
            show("master", log::Level::Warn, "a: b").as_deref(),
            Some("warning: a: b")
        );
        assert_eq!(
            show("fmu", log::Level::Warn, "[c] fmi2Warning x: y").as_deref(),
            Some("[c] fmi2Warning x: y")
        );
        assert_eq!(
            show("fmu", log::Level::Error, "[c] fmi2Error: y").as_deref(),
            Some("[c] fmi2Error: y")
        );
        assert_eq!(show("zip", log::Level::Warn, "z"), None);
    }
}
