//! SIGINT / SIGTERM handling for long runs: the first signal asks the run to stop at its next
//! macro step (every row computed so far stays in the result file, finished trials of an
//! experiment are written), a second one exits at once.

use std::sync::atomic::{AtomicBool, Ordering};

static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// Exit status after an interrupt (128 + SIGINT, the shell's convention).
pub const EXIT_INTERRUPTED: u8 = 130;

/// Installs the handler (once per process; later calls are no-ops).
pub fn install() {
    let _ = ctrlc::set_handler(|| {
        if INTERRUPTED.swap(true, Ordering::SeqCst) {
            eprintln!("\nsecond interrupt: exiting now");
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
