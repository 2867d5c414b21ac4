//! SIGINT / SIGTERM handling for long runs: the first signal asks the run to stop at its next
//! macro step (every row computed so far stays in the result file; a caller that runs many
//! systems keeps what finished), a second one exits at once.

use std::sync::atomic::{AtomicBool, Ordering};

static INTERRUPTED: AtomicBool = AtomicBool::new(false);
static TIMED_OUT: AtomicBool = AtomicBool::new(false);

/// Exit status after `--timeout` (the convention of coreutils' `timeout`).
pub const EXIT_TIMEOUT: u8 = 124;

/// How long a timed-out run may still wait for the step in progress before the process exits
/// anyway (an FMU that hangs inside doStep); the CSV writer's background flush has written
/// every completed row by then.
pub const TIMEOUT_GRACE: std::time::Duration = std::time::Duration::from_secs(2);

/// Exit status after an interrupt (128 + SIGINT, the shell's convention).
pub const EXIT_INTERRUPTED: u8 = 130;

/// Installs the handler (once per process; later calls are no-ops).
pub fn install() {
    let _ = ctrlc::set_handler(|| {
        if INTERRUPTED.swap(true, Ordering::SeqCst) {
            eprintln!("\nsecond interrupt: exiting now");
            crate::import::remove_unpacked();
            std::process::exit(EXIT_INTERRUPTED as i32);
        }
        eprintln!("\ninterrupt: stopping after the current step (again to exit at once)");
    });
}

/// True once an interrupt was requested.
#[inline]
pub fn interrupted() -> bool {
    INTERRUPTED.load(Ordering::Relaxed)
}

/// Requests a stop as a signal would (for library users and tests).
pub fn request() {
    INTERRUPTED.store(true, Ordering::SeqCst);
}

/// After `limit` of wall time, requests a stop as SIGINT does; if the run is still inside a step
/// [`TIMEOUT_GRACE`] later, exits the process with [`EXIT_TIMEOUT`].
pub fn start_timeout(limit: std::time::Duration) {
    std::thread::spawn(move || {
        std::thread::sleep(limit);
        TIMED_OUT.store(true, Ordering::SeqCst);
        INTERRUPTED.store(true, Ordering::SeqCst);
        std::thread::sleep(TIMEOUT_GRACE);
        eprintln!(
            "\ntimeout: {:.3} s of wall time passed and a step is still running: exiting now",
            limit.as_secs_f64()
        );
        crate::import::remove_unpacked();
        std::process::exit(EXIT_TIMEOUT as i32);
    });
}

/// True once the `--timeout` limit has passed.
pub fn timed_out() -> bool {
    TIMED_OUT.load(Ordering::SeqCst)
}
