//! The transport between the master and an isolated instance's child process: one shared
//! memory region (a `memfd`, mapped by both) holding a small header and one message at a
//! time, and a word saying whose turn it is. A call is one message each way; the waiting side
//! spins briefly (a reply to a short call comes back within microseconds), then sleeps on a
//! pipe (a doorbell: one byte, written only when the other side sleeps), so an idle child
//! costs no CPU. A pipe rather than a futex: the kernel wakes a pipe's reader as a
//! synchronous wake-up (it runs at once where the writer runs), a futex waiter waits for a
//! free core, measured 150 µs per call against 6 µs on two busy cores; and a pipe whose
//! other end closed (the other process died) wakes the sleeper at once.

use std::io;
use std::os::fd::{AsRawFd, FromRawFd, OwnedFd, RawFd};
use std::sync::atomic::{AtomicU32, AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// The parent wrote a request: the child's turn.
pub(super) const CHILD: u32 = 1;
/// The child wrote its reply (or nothing happened yet): the parent's turn.
pub(super) const PARENT: u32 = 0;

/// At the start of the region; the message follows at [`DATA`].
#[repr(C)]
pub(super) struct Header {
    /// [`PARENT`] or [`CHILD`].
    pub turn: AtomicU32,
    /// The side that sleeps on its bell sets its flag, so that the other side rings it
    /// only then.
    pub parent_sleeps: AtomicU32,
    pub child_sleeps: AtomicU32,
    /// The call the child is executing ([`super::proto::Op`]) and the instance time then,
    /// read by the parent when the child dies, to name the call and the time.
    pub op: AtomicU32,
    pub time: AtomicU64,
    /// Bytes of the message.
    pub len: AtomicU64,
    /// Size of the memfd: the writer of a larger message grows it, the reader maps it again.
    pub cap: AtomicU64,
    /// How long the child spins for the next call (set by the parent, which knows how many
    /// children share the cores), in microseconds.
    pub spin_us: AtomicU32,
}

/// Offset of the message in the region (a cache line after the header).
const DATA: usize = 64;
const INITIAL: usize = 64 * 1024;

/// One side's mapping of the region and its two doorbells.
pub(super) struct Shm {
    fd: OwnedFd,
    ptr: *mut u8,
    size: usize,
    /// The read end of our doorbell and the write end of the other side's.
    bell_in: OwnedFd,
    bell_out: OwnedFd,
    /// Waits left without spinning: after a spin that did not see the turn come (the other
    /// side had no core, or the call was long), spinning is wasted for a while.
    no_spin: std::cell::Cell<u32>,
}

/// Waits without spinning after a spin that failed (doubling up to [`MAX_BACKOFF`]).
const MIN_BACKOFF: u32 = 16;
const MAX_BACKOFF: u32 = 4096;

/// The child's ends of the doorbells, passed to it (then closed in the parent).
pub(super) struct ChildEnds {
    pub bell_in: OwnedFd,
    pub bell_out: OwnedFd,
}

fn pipe() -> io::Result<(OwnedFd, OwnedFd)> {
    let mut fds = [0; 2];
    // SAFETY: an array of two descriptors.
    if unsafe { libc::pipe2(fds.as_mut_ptr(), libc::O_CLOEXEC | libc::O_NONBLOCK) } != 0 {
        return Err(io::Error::last_os_error());
    }
    // SAFETY: two new descriptors we own.
    Ok(unsafe { (OwnedFd::from_raw_fd(fds[0]), OwnedFd::from_raw_fd(fds[1])) })
}

// SAFETY: the mapping is process memory like a Box; the protocol gives one side at a time
// the message (the header is atomics).
unsafe impl Send for Shm {}

impl Drop for Shm {
    fn drop(&mut self) {
        // SAFETY: our own mapping.
        unsafe { libc::munmap(self.ptr as *mut libc::c_void, self.size) };
    }
}

fn map(fd: RawFd, size: usize) -> io::Result<*mut u8> {
    // SAFETY: a shared mapping of a memfd of at least `size` bytes.
    let p = unsafe {
        libc::mmap(
            std::ptr::null_mut(),
            size,
            libc::PROT_READ | libc::PROT_WRITE,
            libc::MAP_SHARED,
            fd,
            0,
        )
    };
    if p == libc::MAP_FAILED {
        return Err(io::Error::last_os_error());
    }
    Ok(p as *mut u8)
}

impl Shm {
    /// A new region and doorbells (close-on-exec: the child gets its descriptors
    /// explicitly).
    pub fn create() -> io::Result<(Shm, ChildEnds)> {
        // The system call, not glibc's wrapper (2.27): the portable build links against 2.17.
        // SAFETY: a NUL-terminated name.
        let fd = unsafe {
            libc::syscall(
                libc::SYS_memfd_create,
                c"gos-fmi-instance".as_ptr(),
                libc::MFD_CLOEXEC,
            )
        } as i32;
        if fd < 0 {
            return Err(io::Error::last_os_error());
        }
        // SAFETY: a new descriptor we own.
        let fd = unsafe { OwnedFd::from_raw_fd(fd) };
        // SAFETY: our descriptor.
        if unsafe { libc::ftruncate(fd.as_raw_fd(), INITIAL as libc::off_t) } != 0 {
            return Err(io::Error::last_os_error());
        }
        let ptr = map(fd.as_raw_fd(), INITIAL)?;
        let (to_child_rx, to_child_tx) = pipe()?;
        let (to_parent_rx, to_parent_tx) = pipe()?;
        let shm = Shm {
            fd,
            ptr,
            size: INITIAL,
            bell_in: to_parent_rx,
            bell_out: to_child_tx,
            no_spin: std::cell::Cell::new(0),
        };
        shm.header().cap.store(INITIAL as u64, Ordering::SeqCst);
        Ok((
            shm,
            ChildEnds {
                bell_in: to_child_rx,
                bell_out: to_parent_tx,
            },
        ))
    }

    /// The region the parent created, in the child (descriptors inherited).
    pub fn open(fd: RawFd, bell_in: RawFd, bell_out: RawFd) -> io::Result<Shm> {
        // SAFETY: the descriptor the parent passed, owned by this process from now on.
        let fd = unsafe { OwnedFd::from_raw_fd(fd) };
        let first = map(fd.as_raw_fd(), DATA)?;
        // SAFETY: the header is at the start of the mapping.
        let cap = unsafe { &*(first as *const Header) }
            .cap
            .load(Ordering::SeqCst) as usize;
        // SAFETY: our mapping of DATA bytes.
        unsafe { libc::munmap(first as *mut libc::c_void, DATA) };
        let ptr = map(fd.as_raw_fd(), cap)?;
        // SAFETY: descriptors the parent passed, owned by this process from now on.
        let (bell_in, bell_out) = unsafe {
            (
                OwnedFd::from_raw_fd(bell_in),
                OwnedFd::from_raw_fd(bell_out),
            )
        };
        Ok(Shm {
            fd,
            ptr,
            size: cap,
            bell_in,
            bell_out,
            no_spin: std::cell::Cell::new(0),
        })
    }

    pub fn fd(&self) -> RawFd {
        self.fd.as_raw_fd()
    }

    pub fn header(&self) -> &Header {
        // SAFETY: the mapping starts with the header and lives as long as self.
        unsafe { &*(self.ptr as *const Header) }
    }

    /// Maps the region again if the other side grew it.
    fn follow(&mut self) -> io::Result<()> {
        let cap = self.header().cap.load(Ordering::SeqCst) as usize;
        if cap != self.size {
            let ptr = map(self.fd(), cap)?;
            // SAFETY: our old mapping, replaced.
            unsafe { libc::munmap(self.ptr as *mut libc::c_void, self.size) };
            self.ptr = ptr;
            self.size = cap;
        }
        Ok(())
    }

    /// Writes a message (our turn). Grows the region if it does not fit.
    pub fn write(&mut self, msg: &[u8]) -> io::Result<()> {
        self.follow()?;
        if DATA + msg.len() > self.size {
            let cap = (DATA + msg.len()).next_power_of_two();
            // SAFETY: our descriptor; growing keeps the contents.
            if unsafe { libc::ftruncate(self.fd(), cap as libc::off_t) } != 0 {
                return Err(io::Error::last_os_error());
            }
            self.header().cap.store(cap as u64, Ordering::SeqCst);
            self.follow()?;
        }
        // SAFETY: the message area has room; the other side does not read it until the turn
        // passes.
        unsafe { std::ptr::copy_nonoverlapping(msg.as_ptr(), self.ptr.add(DATA), msg.len()) };
        self.header().len.store(msg.len() as u64, Ordering::SeqCst);
        Ok(())
    }

    /// The message the other side wrote (our turn).
    pub fn read(&mut self) -> io::Result<&[u8]> {
        self.follow()?;
        self.message()
    }

    /// Maps the region again if the other side grew it (before [`Shm::message`]).
    pub fn sync(&mut self) -> io::Result<()> {
        self.follow()
    }

    /// The message the other side wrote, after [`Shm::sync`].
    pub fn message(&self) -> io::Result<&[u8]> {
        let len = self.header().len.load(Ordering::SeqCst) as usize;
        if DATA + len > self.size {
            return Err(io::Error::other("message longer than the shared region"));
        }
        // SAFETY: written by the other side before it passed the turn.
        Ok(unsafe { std::slice::from_raw_parts(self.ptr.add(DATA), len) })
    }

    /// Passes the turn to `to` and rings its bell if it sleeps.
    pub fn pass(&self, to: u32) {
        let h = self.header();
        h.turn.store(to, Ordering::SeqCst);
        let sleeps = if to == CHILD {
            &h.child_sleeps
        } else {
            &h.parent_sleeps
        };
        if sleeps.load(Ordering::SeqCst) != 0 {
            // SAFETY: one byte from a valid buffer; a full pipe already rings.
            unsafe { libc::write(self.bell_out.as_raw_fd(), [1u8].as_ptr().cast(), 1) };
        }
    }

    /// Waits until the turn is `me`: spins for `spin`, then sleeps on the bell in slices of
    /// `slice`, calling `idle` after each, and at once when the other side's end closed
    /// (false from it: give up, returns false).
    pub fn wait(
        &self,
        me: u32,
        spin: Duration,
        slice: Duration,
        mut idle: impl FnMut() -> bool,
    ) -> bool {
        let h = self.header();
        if h.turn.load(Ordering::Acquire) == me {
            return true;
        }
        let t0 = Instant::now();
        let mut n = 0u32;
        let backoff = self.no_spin.get();
        let spin = if backoff & 0xffff != 0 {
            self.no_spin.set(backoff - 1);
            Duration::ZERO
        } else {
            spin
        };
        while !spin.is_zero() {
            for _ in 0..64 {
                std::hint::spin_loop();
            }
            if h.turn.load(Ordering::Acquire) == me {
                // Spinning pays: the next backoff starts small again.
                self.no_spin.set(0);
                return true;
            }
            n += 1;
            if n & 15 == 0 && t0.elapsed() >= spin {
                // The high half remembers the last backoff, the low half counts it down.
                let last = (backoff >> 16).max(MIN_BACKOFF / 2);
                let next = (last * 2).min(MAX_BACKOFF);
                self.no_spin.set(next << 16 | next);
                break;
            }
        }
        let sleeps = if me == CHILD {
            &h.child_sleeps
        } else {
            &h.parent_sleeps
        };
        let ms = slice.as_millis().clamp(1, i32::MAX as u128) as i32;
        loop {
            sleeps.store(1, Ordering::SeqCst);
            // After the flag: a turn passed before it was set rang no bell.
            if h.turn.load(Ordering::SeqCst) == me {
                sleeps.store(0, Ordering::SeqCst);
                return true;
            }
            let mut p = libc::pollfd {
                fd: self.bell_in.as_raw_fd(),
                events: libc::POLLIN,
                revents: 0,
            };
            // SAFETY: one valid pollfd.
            let r = unsafe { libc::poll(&mut p, 1, ms) };
            let mut buf = [0u8; 64];
            // SAFETY: a non-blocking read into a valid buffer (empties the bell).
            let got = unsafe { libc::read(self.bell_in.as_raw_fd(), buf.as_mut_ptr().cast(), 64) };
            sleeps.store(0, Ordering::SeqCst);
            if h.turn.load(Ordering::SeqCst) == me {
                return true;
            }
            // Timed out, or the other end closed (readable with nothing to read).
            let hung_up = r > 0 && got == 0;
            if r == 0 || hung_up {
                if !idle() {
                    return false;
                }
                if hung_up {
                    std::thread::sleep(Duration::from_millis(1));
                }
            }
        }
    }
}
