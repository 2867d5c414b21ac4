//! [`StopToken`]: how the owner of a run asks it to stop. The library installs no signal
//! handler: a program decides what a signal, a timeout or a button does and requests a stop
//! through the token it gave the system.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// A shared stop request. Cheap to clone (an `Arc`); every clone sees the same request.
/// A system holding a token ([`crate::SystemBuilder::stop_token`],
/// [`crate::System::set_stop_token`]) checks it once per macro step in
/// [`crate::System::advance_to_with`] and then returns [`crate::Error::Interrupted`]; every
/// row recorded so far stays in the recorder.
#[derive(Clone, Debug, Default)]
pub struct StopToken(Arc<AtomicBool>);

impl StopToken {
    /// A token nobody has requested a stop on yet.
    pub fn new() -> StopToken {
        StopToken::default()
    }

    /// Requests a stop (from any thread, a signal handler included: one atomic store).
    pub fn request(&self) {
        self.0.store(true, Ordering::SeqCst);
    }

    /// True once a stop was requested on this token or any of its clones.
    #[inline]
    pub fn is_requested(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}

#[cfg(test)]
mod tests {
    use super::StopToken;

    #[test]
    fn clones_share_the_request() {
        let a = StopToken::new();
        let b = a.clone();
        assert!(!b.is_requested());
        a.request();
        assert!(b.is_requested());
        assert!(!StopToken::new().is_requested());
        fn send_sync<T: Send + Sync>() {}
        send_sync::<StopToken>();
    }
}
