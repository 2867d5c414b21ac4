//! The transport between the master and an isolated instance's child process: one shared
//! memory region (a `memfd`, mapped by both) holding a small header and one message at a
//! time, and a futex word saying whose turn it is. A call is one message each way; the
//! waiting side spins briefly (a reply to a short call comes back within microseconds), then
//! sleeps on the futex, so an idle child costs no CPU.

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
    /// [`PARENT`] or [`CHILD`]: the futex word.
    pub turn: AtomicU32,
    /// The side that sleeps on the futex sets its flag, so that the other side makes the
    /// wake system call only then.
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
}

/// Offset of the message in the region (a cache line after the header).
const DATA: usize = 64;
const INITIAL: usize = 64 * 1024;

/// One side's mapping of the region.
pub(super) struct Shm {
    fd: OwnedFd,
    ptr: *mut u8,
    size: usize,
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
    /// A new region (close-on-exec: the child gets it through [`Shm::fd`] explicitly).
    pub fn create() -> io::Result<Shm> {
        // SAFETY: a NUL-terminated name.
        let fd = unsafe { libc::memfd_create(c"gos-fmi-instance".as_ptr(), libc::MFD_CLOEXEC) };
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
        let shm = Shm {
            fd,
            ptr,
            size: INITIAL,
        };
        shm.header().cap.store(INITIAL as u64, Ordering::SeqCst);
        Ok(shm)
    }

    /// The region the parent created, in the child (`fd` inherited).
    pub fn open(fd: RawFd) -> io::Result<Shm> {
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
        Ok(Shm { fd, ptr, size: cap })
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

    /// Passes the turn to `to` and wakes it if it sleeps.
    pub fn pass(&self, to: u32) {
        let h = self.header();
        h.turn.store(to, Ordering::SeqCst);
        let sleeps = if to == CHILD {
            &h.child_sleeps
        } else {
            &h.parent_sleeps
        };
        if sleeps.load(Ordering::SeqCst) != 0 {
            futex_wake(&h.turn);
        }
    }

    /// Waits until the turn is `me`: spins for `spin`, then sleeps on the futex in slices of
    /// `slice`, calling `idle` after each (false from it: give up, returns false).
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
        loop {
            for _ in 0..64 {
                std::hint::spin_loop();
            }
            if h.turn.load(Ordering::Acquire) == me {
                return true;
            }
            n += 1;
            if n % 16 == 0 && t0.elapsed() >= spin {
                break;
            }
        }
        let sleeps = if me == CHILD {
            &h.child_sleeps
        } else {
            &h.parent_sleeps
        };
        loop {
            sleeps.store(1, Ordering::SeqCst);
            let other = if me == CHILD { PARENT } else { CHILD };
            // Sleeps only while the turn is still the other's (no lost wake-up).
            futex_wait(&h.turn, other, slice);
            sleeps.store(0, Ordering::SeqCst);
            if h.turn.load(Ordering::SeqCst) == me {
                return true;
            }
            if !idle() {
                return false;
            }
        }
    }
}

fn futex_wait(word: &AtomicU32, expected: u32, timeout: Duration) {
    let ts = libc::timespec {
        tv_sec: timeout.as_secs() as libc::time_t,
        tv_nsec: timeout.subsec_nanos() as libc::c_long,
    };
    // SAFETY: a futex word in shared memory (no FUTEX_PRIVATE_FLAG: two processes use it).
    unsafe {
        libc::syscall(
            libc::SYS_futex,
            word.as_ptr(),
            libc::FUTEX_WAIT,
            expected,
            &ts as *const libc::timespec,
        )
    };
}

fn futex_wake(word: &AtomicU32) {
    // SAFETY: as in futex_wait.
    unsafe { libc::syscall(libc::SYS_futex, word.as_ptr(), libc::FUTEX_WAKE, 1) };
}
