//! The master's side of an isolated instance: starts the child, sends it batches of calls
//! and waits for the replies, watching the child all the while, so that a child that dies is
//! noticed within a few milliseconds and named with its signal, and one that stops answering
//! after a stop was requested is killed.

use super::channel::{Shm, CHILD, PARENT};
use super::proto::{Op, Reader, Writer};
use super::{child_executable, human_bytes, IsolateOptions, CHILD_ARG};
use crate::error::{Error, Result};
use crate::import::{Fmu, LogLevel};
use crate::StopToken;
use std::os::fd::AsRawFd;
use std::os::unix::process::{CommandExt, ExitStatusExt};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

/// How long a waiting side spins before it sleeps, while there are fewer isolated
/// instances than cores: a short call's reply comes back well within it, a long
/// `fmi2DoStep` is slept through. With more child processes than cores, spinning takes the
/// core from the process that computes (measured on two cores: the ring of six isolated FMUs
/// 100 µs per step without spinning, 350 to 460 µs with 3 to 30 µs of spinning), so then
/// nobody spins.
const SPIN: Duration = Duration::from_micros(20);

/// Isolated instances alive in this process.
static CHILDREN: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// The spin of `opts`, or [`SPIN`] while this process and its children fit the cores and
/// none beyond.
fn spin(fixed: Option<Duration>) -> Duration {
    if let Some(d) = fixed {
        return d;
    }
    static CORES: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    let cores = *CORES.get_or_init(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    if CHILDREN.load(Ordering::Relaxed) < cores {
        SPIN
    } else {
        Duration::ZERO
    }
}

/// How often a sleeping parent looks at its child and the stop token.
const SLICE: Duration = Duration::from_millis(5);
/// After a stop was requested, how long a call may still take before its child is killed (a
/// hanging FMU), below the `master` program's own grace before it exits.
const STOP_GRACE: Duration = Duration::from_millis(1000);
/// How long freeing an instance may take before its child is killed.
const FREE_GRACE: Duration = Duration::from_secs(5);

/// One isolated instance's child process and channel.
pub(crate) struct Remote {
    shm: Shm,
    child: Child,
    name: String,
    /// The calls not sent yet: a count (patched in when sent), then the calls.
    batch: Writer,
    calls: u32,
    stop: Option<StopToken>,
    memory_limit: Option<u64>,
    /// [`IsolateOptions::spin`].
    spin: Option<Duration>,
    /// Why the child is gone: every later call fails with this.
    ended: Option<String>,
    /// A batch was sent whose reply is not read yet (a step started with
    /// [`Remote::start_step`]).
    awaiting: bool,
    /// The gets the master made right after the last `fmi2DoStep`: sent with the next one,
    /// so that a step and its outputs cost one round (the same calls in the same order, only
    /// earlier: between a step and these gets the master calls nothing else on the instance).
    pattern: Vec<(Op, Vec<u32>)>,
    /// Gets seen since the last step (a prefix of `pattern`), while no other call came.
    seen: usize,
    collecting: bool,
    /// Values of the first `cached` entries of `pattern`, read with the step: (start, len)
    /// in `cache_f` (Reals) or `cache_i` (Integers, Booleans).
    cached: usize,
    cache_at: Vec<(usize, usize)>,
    cache_f: Vec<f64>,
    cache_i: Vec<i128>,
    /// The step [`Remote::start_step`] sent.
    started: Option<(f64, f64)>,
    /// A Model Exchange instance (the child integrates it).
    me: bool,
    /// It takes event rows ([`Remote::record_events`]).
    events: bool,
}

impl std::fmt::Debug for Remote {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Remote")
            .field("name", &self.name)
            .field("pid", &self.child.id())
            .finish()
    }
}

fn signal_name(sig: i32) -> String {
    let name = match sig {
        libc::SIGSEGV => "SIGSEGV",
        libc::SIGABRT => "SIGABRT",
        libc::SIGBUS => "SIGBUS",
        libc::SIGFPE => "SIGFPE",
        libc::SIGILL => "SIGILL",
        libc::SIGKILL => "SIGKILL",
        libc::SIGTERM => "SIGTERM",
        libc::SIGINT => "SIGINT",
        libc::SIGTRAP => "SIGTRAP",
        libc::SIGSYS => "SIGSYS",
        _ => return format!("signal {sig}"),
    };
    name.to_string()
}

impl Remote {
    /// Starts the child and has it load `fmu` (from the folder it is unpacked in) and
    /// instantiate it: as Model Exchange, integrated in the child, if `me` is given.
    pub fn spawn(
        fmu: &Fmu,
        name: &str,
        guid: &str,
        level: LogLevel,
        opts: &IsolateOptions,
        stop: Option<StopToken>,
        me: Option<crate::MeOptions>,
    ) -> Result<Remote> {
        let exe = child_executable(opts)?;
        let (shm, ends) = Shm::create()
            .map_err(|e| Error::system(format!("component {name}: isolation: {e}")))?;
        let fds = [
            shm.fd(),
            ends.bell_in.as_raw_fd(),
            ends.bell_out.as_raw_fd(),
        ];
        let mut cmd = Command::new(&exe);
        cmd.arg(CHILD_ARG);
        for fd in fds {
            cmd.arg(fd.to_string());
        }
        // The component's name last, for `ps` (the child does not read it).
        cmd.arg(std::process::id().to_string())
            .arg(name)
            .stdin(Stdio::null());
        // A process group of its own: Ctrl-C in a terminal (SIGINT to the foreground group)
        // reaches only the master, which stops the run after the step in progress and frees
        // the instance; the child ends when the master is gone.
        cmd.process_group(0);
        // SAFETY: only fcntl between fork and exec (async-signal-safe).
        unsafe {
            cmd.pre_exec(move || {
                // The region's and the doorbells' descriptors, close-on-exec in the parent,
                // stay open in this child.
                for fd in fds {
                    if libc::fcntl(fd, libc::F_SETFD, 0) != 0 {
                        return Err(std::io::Error::last_os_error());
                    }
                }
                Ok(())
            });
        }
        let child = cmd.spawn().map_err(|e| {
            Error::system(format!(
                "component {name}: cannot start {} for the isolated instance: {e}",
                exe.display()
            ))
        })?;
        // The child's ends are the child's: closed here, so that its death closes them.
        drop(ends);
        CHILDREN.fetch_add(1, Ordering::Relaxed);
        let mut r = Remote {
            shm,
            child,
            name: name.to_string(),
            batch: Writer::default(),
            calls: 0,
            stop,
            memory_limit: opts.memory_limit,
            spin: opts.spin,
            ended: None,
            awaiting: false,
            pattern: Vec::new(),
            seen: 0,
            collecting: false,
            cached: 0,
            cache_at: Vec::new(),
            cache_f: Vec::new(),
            cache_i: Vec::new(),
            started: None,
            me: me.is_some(),
            events: false,
        };
        r.batch.u32(0);
        // The first message: what to load and instantiate (not a batch).
        let mut w = Writer::default();
        w.str(&fmu.root().to_string_lossy());
        w.str(&fmu.path.to_string_lossy());
        w.str(name);
        w.str(guid);
        w.u8(level as u8);
        w.u8(log::max_level() as u8);
        w.u8(opts.memory_limit.is_some() as u8);
        w.u64(opts.memory_limit.unwrap_or(0));
        let pre: Vec<String> = crate::import::preloaded()
            .iter()
            .map(|p| p.to_string_lossy().into_owned())
            .collect();
        w.strs(&pre);
        w.u8(me.is_some() as u8);
        if let Some(m) = me {
            w.u8((m.solver == crate::Solver::Euler) as u8);
            w.u64(m.max_event_iterations as u64);
        }
        // The child's FMU gets the same scalar view, its instance the same Configuration Mode.
        let structural = fmu.structural_values();
        w.u32(structural.len() as u32);
        for &(vr, x) in structural {
            w.u32(vr);
            // Checked by Fmu::configured: 0..=1e6.
            w.u64(x as u64);
        }
        r.exchange(&w.buf, None, |_| ())?;
        Ok(r)
    }

    /// The child's pid.
    pub fn pid(&self) -> u32 {
        self.child.id()
    }

    /// Appends a call to the batch; any call but a get ends the gets after a step.
    fn push(&mut self, op: Op) -> &mut Writer {
        if self.collecting && !matches!(op, Op::GetReal | Op::GetInteger | Op::GetBoolean) {
            self.pattern.truncate(self.seen);
            self.collecting = false;
        }
        if op != Op::DoStep {
            self.cached = 0;
        }
        self.calls += 1;
        self.batch.u8(op as u8);
        &mut self.batch
    }

    /// Sends the batch and reads the reply of its calls with `f`.
    fn flush<T>(&mut self, f: impl FnOnce(&mut Reader) -> T) -> Result<T> {
        self.send()?;
        self.receive(None, f)
    }

    /// Sends the batch (after reading the reply of one still awaited).
    fn send(&mut self) -> Result<()> {
        if self.awaiting {
            // A step started but never finished (the system stopped at another
            // instance's error): its result no longer matters.
            let _ = self.receive(None, |_| ());
        }
        let n = std::mem::take(&mut self.calls);
        self.batch.buf[..4].copy_from_slice(&n.to_le_bytes());
        let msg = std::mem::take(&mut self.batch.buf);
        let r = self.post(&msg);
        self.batch.buf = msg;
        self.batch.buf.truncate(4);
        r
    }

    /// One round: the message out, the reply back (its log records re-logged here).
    fn exchange<T>(
        &mut self,
        msg: &[u8],
        deadline: Option<Duration>,
        f: impl FnOnce(&mut Reader) -> T,
    ) -> Result<T> {
        self.post(msg)?;
        self.receive(deadline, f)
    }

    fn post(&mut self, msg: &[u8]) -> Result<()> {
        if let Some(why) = &self.ended {
            return Err(Error::system(format!("component {}: {why}", self.name)));
        }
        self.shm
            .write(msg)
            .map_err(|e| Error::system(format!("component {}: isolation: {e}", self.name)))?;
        // The child spins as long as the parent would.
        self.shm
            .header()
            .spin_us
            .store(spin(self.spin).as_micros() as u32, Ordering::Relaxed);
        self.shm.pass(CHILD);
        self.awaiting = true;
        Ok(())
    }

    fn receive<T>(
        &mut self,
        deadline: Option<Duration>,
        f: impl FnOnce(&mut Reader) -> T,
    ) -> Result<T> {
        self.awaiting = false;
        let spin = spin(self.spin);
        let (child, stop) = (&mut self.child, &self.stop);
        let started = Instant::now();
        let mut stop_seen: Option<Instant> = None;
        let mut died: Option<ExitStatus> = None;
        let mut killed = false;
        let answered = self.shm.wait(PARENT, spin, SLICE, || {
            if let Ok(Some(st)) = child.try_wait() {
                died = Some(st);
                return false;
            }
            let requested = stop.as_ref().is_some_and(StopToken::is_requested);
            let late = match deadline {
                Some(d) => started.elapsed() >= d,
                None if requested => {
                    stop_seen.get_or_insert_with(Instant::now).elapsed() >= STOP_GRACE
                }
                None => false,
            };
            if late {
                let _ = child.kill();
                died = child.wait().ok();
                killed = true;
                return false;
            }
            true
        });
        if !answered {
            return Err(self.gone(died, killed));
        }
        let reply = self
            .shm
            .read()
            .map_err(|e| Error::system(format!("component {}: isolation: {e}", self.name)))?;
        let mut rd = Reader::new(reply);
        relog(&mut rd);
        let out = if rd.u8() == 0 {
            Ok(f(&mut rd))
        } else {
            Err(rd.error(&self.name))
        };
        if !rd.ok {
            return Err(Error::system(format!(
                "component {}: isolation: a malformed reply from the child",
                self.name
            )));
        }
        out
    }

    /// The error of a child that ended (or was killed) during a call.
    #[cold]
    fn gone(&mut self, status: Option<ExitStatus>, killed: bool) -> Error {
        let h = self.shm.header();
        let function =
            Op::from_u8(h.op.load(Ordering::SeqCst) as u8).map_or("fmi2Instantiate", Op::function);
        let time = f64::from_bits(h.time.load(Ordering::SeqCst));
        if killed {
            self.ended = Some(format!("its process was killed in {function}"));
            return Error::Interrupted { time };
        }
        let cause = match status {
            Some(s) => match (s.signal(), s.code()) {
                (Some(sig), _) => signal_name(sig),
                (None, Some(code)) => format!("exit status {code}"),
                _ => "ended".to_string(),
            },
            None => "ended".to_string(),
        };
        self.ended = Some(format!("its process ended ({cause}) in {function}"));
        let note = self.memory_limit.map_or(String::new(), |m| {
            format!(
                "; its process may use at most {} (--isolate-memory): an allocation beyond it fails",
                human_bytes(m)
            )
        });
        Error::Crashed {
            instance: self.name.clone(),
            function,
            time,
            cause,
            note,
        }
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<()> {
        let w = self.push(Op::SetupExperiment);
        w.opt_f64(tolerance);
        w.f64(start);
        w.opt_f64(stop);
        self.flush(|_| ())
    }

    pub fn simple(&mut self, op: Op) -> Result<()> {
        self.push(op);
        self.flush(|_| ())
    }

    /// Counts a get made after a step into the pattern; true if its values are cached.
    fn after_step(&mut self, op: Op, vrs: &[u32]) -> bool {
        if !self.collecting {
            return false;
        }
        let k = self.seen;
        self.seen += 1;
        if k < self.pattern.len() && self.pattern[k].0 == op && self.pattern[k].1 == vrs {
            return k < self.cached;
        }
        self.pattern.truncate(k);
        self.pattern.push((op, vrs.to_vec()));
        self.cached = self.cached.min(k);
        false
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<()> {
        if self.after_step(Op::GetReal, vrs) {
            let (a, n) = self.cache_at[self.seen - 1];
            out.copy_from_slice(&self.cache_f[a..a + n]);
            return Ok(());
        }
        self.push(Op::GetReal).u32s(vrs);
        self.flush(|r| r.f64s_into(out))
    }

    /// Sent with the next call that returns something.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        let w = self.push(Op::SetReal);
        w.u32s(vrs);
        w.f64s(values);
        Ok(())
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i128]) -> Result<()> {
        if self.after_step(Op::GetInteger, vrs) {
            let (a, n) = self.cache_at[self.seen - 1];
            out.copy_from_slice(&self.cache_i[a..a + n]);
            return Ok(());
        }
        self.push(Op::GetInteger).u32s(vrs);
        self.flush(|r| r.i128s_into(out))
    }

    /// Sent with the next call that returns something.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i128]) -> Result<()> {
        let w = self.push(Op::SetInteger);
        w.u32s(vrs);
        w.i128s(values);
        Ok(())
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<()> {
        if self.after_step(Op::GetBoolean, vrs) {
            let (a, n) = self.cache_at[self.seen - 1];
            for (o, &x) in out.iter_mut().zip(&self.cache_i[a..a + n]) {
                *o = x as i32;
            }
            return Ok(());
        }
        self.push(Op::GetBoolean).u32s(vrs);
        self.flush(|r| r.i32s_into(out))
    }

    /// Sent with the next call that returns something.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        let w = self.push(Op::SetBoolean);
        w.u32s(vrs);
        w.i32s(values);
        Ok(())
    }

    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>> {
        self.push(Op::GetString).u32s(vrs);
        self.flush(|r| r.strs())
    }

    /// Sent with the next call that returns something.
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<()> {
        let w = self.push(Op::SetString);
        w.u32s(vrs);
        w.strs(values);
        Ok(())
    }

    /// Sends `fmi2DoStep` (with the gets that followed the last one) without waiting:
    /// [`Remote::do_step`] then reads its reply, so that isolated instances step in parallel.
    pub fn start_step(&mut self, t: f64, h: f64) -> Result<()> {
        if self.collecting {
            self.pattern.truncate(self.seen);
        }
        let w = self.push(Op::DoStep);
        w.f64(t);
        w.f64(h);
        for (op, vrs) in &self.pattern {
            self.calls += 1;
            self.batch.u8(*op as u8);
            self.batch.u32s(vrs);
        }
        self.send()?;
        self.started = Some((t, h));
        Ok(())
    }

    /// `fmi2DoStep`, or the end of the step [`Remote::start_step`] started at `t`.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<()> {
        if self.started != Some((t, h)) || !self.awaiting {
            self.start_step(t, h)?;
        }
        self.started = None;
        let n = self.pattern.len();
        let pattern = std::mem::take(&mut self.pattern);
        let mut at = std::mem::take(&mut self.cache_at);
        let mut f = std::mem::take(&mut self.cache_f);
        let mut i = std::mem::take(&mut self.cache_i);
        at.clear();
        f.clear();
        i.clear();
        let r = self.receive(None, |r| {
            for (op, _) in &pattern {
                at.push(match op {
                    Op::GetReal => (f.len(), r.f64s_extend(&mut f)),
                    Op::GetInteger => (i.len(), r.i128s_extend(&mut i)),
                    _ => (i.len(), r.i32s_extend(&mut i)),
                });
            }
        });
        self.pattern = pattern;
        self.cache_at = at;
        self.cache_f = f;
        self.cache_i = i;
        self.seen = 0;
        self.collecting = true;
        self.cached = if r.is_ok() { n } else { 0 };
        r
    }

    /// A state kept in the child: its number there.
    pub fn state(&mut self, op: Op, id: Option<u64>, bytes: Option<&[u8]>) -> Result<u64> {
        let w = self.push(op);
        if let Some(id) = id {
            w.u64(id);
        }
        if let Some(b) = bytes {
            w.bytes(b);
        }
        self.flush(|r| r.u64())
    }

    /// A call on a state that returns nothing (set, free, restore).
    pub fn state_call(&mut self, op: Op, id: Option<u64>, bytes: Option<&[u8]>) -> Result<()> {
        let w = self.push(op);
        if let Some(id) = id {
            w.u64(id);
        }
        if let Some(b) = bytes {
            w.bytes(b);
        }
        self.flush(|_| ())
    }

    pub fn state_bytes(&mut self, op: Op, id: Option<u64>) -> Result<Vec<u8>> {
        let w = self.push(op);
        if let Some(id) = id {
            w.u64(id);
        }
        self.flush(|r| r.bytes().to_vec())
    }

    /// True for a Model Exchange instance.
    pub fn is_me(&self) -> bool {
        self.me
    }

    /// [`crate::Instance::record_events`] in the child; sent with the next call that
    /// returns something.
    pub fn record_events(&mut self, vrs: &[Vec<u32>; 3]) {
        self.events = true;
        let w = self.push(Op::RecordEvents);
        for v in vrs {
            w.u32s(v);
        }
    }

    /// [`crate::Instance::take_event_rows`] in the child (nothing to ask if it takes none).
    pub fn take_event_rows(&mut self) -> Result<Vec<crate::import::EventRow>> {
        if !self.events {
            return Ok(Vec::new());
        }
        self.push(Op::TakeEventRows);
        self.flush(|r| {
            let n = r.u64();
            let mut rows = Vec::new();
            // A short reply reads as zeros: no row beyond its end.
            while (rows.len() as u64) < n && r.ok {
                rows.push(crate::import::EventRow {
                    time: r.f64(),
                    real: r.f64s(),
                    integer: r.i128s(),
                    boolean: r.i32s(),
                });
            }
            rows
        })
    }

    /// Sent with the next call that returns something.
    pub fn set_time(&mut self, t: f64) {
        self.push(Op::SetTime).f64(t);
    }

    /// Frees the instance and waits for the child to exit (killing it if it does not).
    pub fn close(&mut self) {
        if self.ended.is_none() {
            self.push(Op::Free);
            let n = std::mem::take(&mut self.calls);
            self.batch.buf[..4].copy_from_slice(&n.to_le_bytes());
            let msg = std::mem::take(&mut self.batch.buf);
            if let Err(e) = self.exchange(&msg, Some(FREE_GRACE), |_| ()) {
                log::warn!(target: "master", "{e}");
            }
            self.ended = Some("the instance was freed".into());
        }
        if self.child.try_wait().ok().flatten().is_none() {
            let deadline = Instant::now() + FREE_GRACE;
            while Instant::now() < deadline {
                if self.child.try_wait().ok().flatten().is_some() {
                    return;
                }
                std::thread::sleep(Duration::from_micros(200));
            }
            let _ = self.child.kill();
            let _ = self.child.wait();
        }
    }
}

impl Drop for Remote {
    fn drop(&mut self) {
        self.close();
        CHILDREN.fetch_sub(1, Ordering::Relaxed);
    }
}

/// Logs the records a reply starts with, as the child logged them.
fn relog(r: &mut Reader) {
    let n = r.u32();
    for _ in 0..n {
        let level = r.u8();
        let target = r.str();
        let msg = r.str();
        let level = match level {
            1 => log::Level::Error,
            2 => log::Level::Warn,
            3 => log::Level::Info,
            4 => log::Level::Debug,
            _ => log::Level::Trace,
        };
        log::log!(target: &target, level, "{msg}");
    }
}
