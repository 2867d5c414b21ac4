//! What SIGINT, SIGTERM and `--timeout` do in the `master` program. The library installs no
//! handler: every system this program builds gets the one process-wide [`StopToken`]
//! ([`token`]), and the handlers here request a stop on it. The first signal asks the run to
//! stop at its next macro step (every row computed so far stays in the result file; an
//! experiment keeps the trials that finished), a second one exits at once.

use master::StopToken;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::OnceLock;

/// Exit status after `--timeout` (the convention of coreutils' `timeout`).
pub const EXIT_TIMEOUT: u8 = 124;

/// How long a timed-out run may still wait for the step in progress before the process exits
/// anyway (an FMU that hangs inside doStep); the CSV writer's background flush has written
/// every completed row by then.
pub const TIMEOUT_GRACE: std::time::Duration = std::time::Duration::from_secs(2);

/// Exit status after an interrupt (128 + SIGINT, the shell's convention).
pub const EXIT_INTERRUPTED: u8 = 130;

static TIMED_OUT: AtomicBool = AtomicBool::new(false);

/// The token of every system this process builds.
pub fn token() -> &'static StopToken {
    static TOKEN: OnceLock<StopToken> = OnceLock::new();
    TOKEN.get_or_init(StopToken::new)
}

/// True once a stop was requested (a signal or the timeout).
pub fn interrupted() -> bool {
    token().is_requested()
}

/// Installs the SIGINT/SIGTERM handler (once per process; later calls are no-ops).
pub fn install() {
    let stop = token().clone();
    // ctrlc runs the handler on one thread, one signal after the other. A stop already
    // requested (a signal, or the timeout) makes this signal the second one.
    let _ = ctrlc::set_handler(move || {
        if stop.is_requested() {
            eprintln!("\nsecond interrupt: exiting now");
            master::import::remove_unpacked();
            std::process::exit(EXIT_INTERRUPTED as i32);
        }
        stop.request();
        eprintln!("\ninterrupt: stopping after the current step (again to exit at once)");
    });
}

/// After `limit` of wall time, requests a stop as SIGINT does; if the run is still inside a step
/// [`TIMEOUT_GRACE`] later, exits the process with [`EXIT_TIMEOUT`].
pub fn start_timeout(limit: std::time::Duration) {
    std::thread::spawn(move || {
        std::thread::sleep(limit);
        TIMED_OUT.store(true, Ordering::SeqCst);
        token().request();
        std::thread::sleep(TIMEOUT_GRACE);
        eprintln!(
            "\ntimeout: {:.3} s of wall time passed and a step is still running: exiting now",
            limit.as_secs_f64()
        );
        master::import::remove_unpacked();
        std::process::exit(EXIT_TIMEOUT as i32);
    });
}

/// True once the `--timeout` limit has passed.
pub fn timed_out() -> bool {
    TIMED_OUT.load(Ordering::SeqCst)
}
