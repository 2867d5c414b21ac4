//! The child's side: `<master> __isolated-instance FD BELL_IN BELL_OUT PARENT_PID COMPONENT`
//! loads the FMU from the
//! parent's unpacked folder with the same import code as the parent, instantiates it, and
//! answers batches of calls until it is freed or the parent is gone. What the child's calls
//! log goes back with each reply and is logged by the parent, so that the host's logger sees
//! it as from an in-process instance.

use super::channel::{Shm, CHILD, PARENT};
use super::proto::{Op, Reader, Writer};
use super::CHILD_ARG;
use crate::error::{Error, Result};
use crate::import::{Fmu, FmuState, Instance, LoadOptions, LogLevel};
use std::collections::HashMap;
use std::path::Path;
use std::sync::atomic::Ordering;
use std::sync::Mutex;
use std::time::Duration;

/// If this process was started to serve an isolated instance (its first argument is
/// [`CHILD_ARG`]), serves it and returns the exit status; else `None`. A host program that
/// isolates instances with itself as the child (the default executable) calls this first
/// thing in `main`.
pub fn serve_if_child() -> Option<u8> {
    let args: Vec<String> = std::env::args().collect();
    if args.get(1).map(String::as_str) != Some(CHILD_ARG) {
        return None;
    }
    let n: Vec<Option<i32>> = (2..6)
        .map(|i| args.get(i).and_then(|s| s.parse().ok()))
        .collect();
    let [Some(fd), Some(bell_in), Some(bell_out), Some(parent)] = n[..] else {
        eprintln!(
            "{CHILD_ARG}: expects FD BELL_IN BELL_OUT PARENT_PID (started by the master, not by hand)"
        );
        return Some(2);
    };
    Some(serve(fd, bell_in, bell_out, parent as u32))
}

/// Log records of the current call, sent with its reply.
static RECORDS: Mutex<Vec<(u8, String, String)>> = Mutex::new(Vec::new());

struct Collect;

impl log::Log for Collect {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        let mut v = RECORDS.lock().unwrap_or_else(|p| p.into_inner());
        v.push((
            r.level() as u8,
            r.target().to_string(),
            r.args().to_string(),
        ));
    }
    fn flush(&self) {}
}

fn level_filter(b: u8) -> log::LevelFilter {
    match b {
        0 => log::LevelFilter::Off,
        1 => log::LevelFilter::Error,
        2 => log::LevelFilter::Warn,
        3 => log::LevelFilter::Info,
        4 => log::LevelFilter::Debug,
        _ => log::LevelFilter::Trace,
    }
}

fn log_level(b: u8) -> LogLevel {
    match b {
        0 => LogLevel::Quiet,
        2 => LogLevel::Verbose,
        _ => LogLevel::Normal,
    }
}

/// Starts a reply: the log records so far.
fn reply_start(w: &mut Writer) {
    let recs = std::mem::take(&mut *RECORDS.lock().unwrap_or_else(|p| p.into_inner()));
    w.u32(recs.len() as u32);
    for (l, t, m) in recs {
        w.u8(l);
        w.str(&t);
        w.str(&m);
    }
}

fn parent_alive(parent: u32) -> bool {
    // SAFETY: no arguments.
    (unsafe { libc::getppid() }) as u32 == parent
}

fn serve(fd: i32, bell_in: i32, bell_out: i32, parent: u32) -> u8 {
    let _ = log::set_logger(&Collect);
    let Ok(mut shm) = Shm::open(fd, bell_in, bell_out) else {
        return 2;
    };
    let wait = |shm: &Shm| {
        let spin = Duration::from_micros(shm.header().spin_us.load(Ordering::Relaxed) as u64);
        shm.wait(CHILD, spin, Duration::from_millis(100), || {
            parent_alive(parent)
        })
    };
    if !wait(&shm) {
        return 0;
    }
    let mut w = Writer::default();
    let init = match shm.read() {
        Ok(m) => m.to_vec(),
        Err(_) => return 2,
    };
    let mut inst = match start(&init) {
        Ok(i) => {
            reply_start(&mut w);
            w.u8(0);
            Some(i)
        }
        Err(e) => {
            reply_start(&mut w);
            w.u8(1);
            w.error(&e);
            None
        }
    };
    if shm.write(&w.buf).is_err() {
        return 2;
    }
    shm.pass(PARENT);
    if inst.is_none() {
        return 1;
    }
    let mut states: HashMap<u64, FmuState> = HashMap::new();
    let mut next_state = 1u64;
    loop {
        if !wait(&shm) {
            return 0;
        }
        w.buf.clear();
        let mut free = false;
        {
            let Some(inst) = inst.as_mut() else {
                return 1;
            };
            if shm.sync().is_err() {
                return 2;
            }
            let Ok(msg) = shm.message() else {
                return 2;
            };
            // The reply is built beside the request, then written over it.
            let mut out = Writer::default();
            let r = run_batch(
                &shm,
                inst,
                &mut Reader::new(msg),
                &mut out,
                &mut states,
                &mut next_state,
                &mut free,
            );
            reply_start(&mut w);
            match r {
                Ok(()) => {
                    w.u8(0);
                    w.buf.extend_from_slice(&out.buf);
                }
                Err(e) => {
                    w.u8(1);
                    w.error(&e);
                }
            }
        }
        if free {
            if let Some(mut i) = inst.take() {
                for (_, st) in states.drain() {
                    let _ = i.free_fmu_state(st);
                }
                // Terminated and freed before the reply, so that a crash in it is seen.
                drop(i);
            }
            if shm.write(&w.buf).is_err() {
                return 2;
            }
            shm.pass(PARENT);
            return 0;
        }
        if shm.write(&w.buf).is_err() {
            return 2;
        }
        shm.pass(PARENT);
    }
}

/// The first message: load, limit, instantiate.
fn start(init: &[u8]) -> Result<Instance> {
    let mut r = Reader::new(init);
    let root = r.str();
    let shown = r.str();
    let name = r.str();
    let guid = r.str();
    let level = log_level(r.u8());
    log::set_max_level(level_filter(r.u8()));
    let has_limit = r.u8() != 0;
    let limit = r.u64();
    let limit = has_limit.then_some(limit);
    let preloads = r.strs();
    let me = (r.u8() != 0).then(|| crate::MeOptions {
        solver: if r.u8() != 0 {
            crate::Solver::Euler
        } else {
            crate::Solver::Bdf
        },
        max_event_iterations: r.u64() as usize,
        ..Default::default()
    });
    let structural: Vec<(u32, i128)> = (0..r.u32()).map(|_| (r.u32(), r.u64() as i128)).collect();
    if !r.ok {
        return Err(Error::system("isolation: a malformed first message"));
    }
    for p in preloads {
        crate::preload_library(Path::new(&p))?;
    }
    if let Some(bytes) = limit {
        let lim = libc::rlimit {
            rlim_cur: bytes as libc::rlim_t,
            rlim_max: bytes as libc::rlim_t,
        };
        // SAFETY: a valid rlimit.
        if unsafe { libc::setrlimit(libc::RLIMIT_DATA, &lim) } != 0 {
            return Err(Error::system(format!(
                "isolation: cannot limit the memory: {}",
                std::io::Error::last_os_error()
            )));
        }
    }
    let mut fmu = Fmu::load_with(Path::new(&root), &LoadOptions::default())
        .map_err(|e| Error::system(format!("{shown}: in the isolated instance's process: {e}")))?;
    if !structural.is_empty() {
        fmu = fmu.configured(&structural).map_err(|e| {
            Error::system(format!("{shown}: in the isolated instance's process: {e}"))
        })?;
    }
    match me {
        Some(opts) => fmu.instantiate_me(&name, level, opts),
        None => fmu.instantiate_with_guid(&name, &guid, level),
    }
}

#[allow(clippy::too_many_arguments)]
fn run_batch(
    shm: &Shm,
    inst: &mut Instance,
    r: &mut Reader,
    out: &mut Writer,
    states: &mut HashMap<u64, FmuState>,
    next_state: &mut u64,
    free: &mut bool,
) -> Result<()> {
    let n = r.u32();
    let h = shm.header();
    let mut ints: Vec<i128> = Vec::new();
    let mut bools: Vec<i32> = Vec::new();
    let mut reals: Vec<f64> = Vec::new();
    for _ in 0..n {
        let Some(op) = Op::from_u8(r.u8()) else {
            return Err(Error::system("isolation: unknown call"));
        };
        h.op.store(op as u32, Ordering::SeqCst);
        h.time.store(inst.time().to_bits(), Ordering::SeqCst);
        match op {
            Op::SetupExperiment => {
                let tol = r.opt_f64();
                let t0 = r.f64();
                let t1 = r.opt_f64();
                inst.set_tolerance(tol);
                inst.setup_experiment(t0, t1)?;
            }
            Op::EnterInit => inst.enter_initialization_mode()?,
            Op::ExitInit => inst.exit_initialization_mode()?,
            Op::GetReal => {
                let vrs = r.u32s();
                reals.resize(vrs.len(), 0.0);
                inst.get_real(&vrs, &mut reals)?;
                out.f64s(&reals);
            }
            Op::SetReal => {
                let vrs = r.u32s();
                let v = r.f64s();
                inst.set_real(&vrs, &v)?;
            }
            Op::GetInteger => {
                let vrs = r.u32s();
                ints.resize(vrs.len(), 0);
                inst.get_integer(&vrs, &mut ints)?;
                out.i128s(&ints);
            }
            Op::GetBoolean => {
                let vrs = r.u32s();
                bools.resize(vrs.len(), 0);
                inst.get_boolean(&vrs, &mut bools)?;
                out.i32s(&bools);
            }
            Op::SetInteger => {
                let vrs = r.u32s();
                let v = r.i128s();
                inst.set_integer(&vrs, &v)?;
            }
            Op::SetBoolean => {
                let vrs = r.u32s();
                let v = r.i32s();
                inst.set_boolean(&vrs, &v)?;
            }
            Op::GetString => {
                let vrs = r.u32s();
                out.strs(&inst.get_string(&vrs)?);
            }
            Op::SetString => {
                let vrs = r.u32s();
                let v = r.strs();
                let v: Vec<&str> = v.iter().map(String::as_str).collect();
                inst.set_string(&vrs, &v)?;
            }
            Op::DoStep => {
                let t = r.f64();
                let step = r.f64();
                h.time.store(t.to_bits(), Ordering::SeqCst);
                inst.do_step(t, step)?;
            }
            Op::Terminate => inst.terminate()?,
            Op::Reset => inst.reset()?,
            Op::GetState => {
                let st = inst.get_fmu_state()?;
                states.insert(*next_state, st);
                out.u64(*next_state);
                *next_state += 1;
            }
            Op::SetState => {
                let id = r.u64();
                let st = states.get(&id).ok_or_else(|| no_state(inst))?;
                inst.set_fmu_state(st)?;
            }
            Op::FreeState => {
                let id = r.u64();
                let st = states.remove(&id).ok_or_else(|| no_state(inst))?;
                inst.free_fmu_state(st)?;
            }
            Op::Serialize => {
                let id = r.u64();
                let st = states.get(&id).ok_or_else(|| no_state(inst))?;
                out.bytes(&inst.serialize_fmu_state(st)?);
            }
            Op::Deserialize => {
                let b = r.bytes();
                let st = inst.deserialize_fmu_state(b)?;
                states.insert(*next_state, st);
                out.u64(*next_state);
                *next_state += 1;
            }
            Op::SaveBytes => out.bytes(&inst.save_state_bytes()?),
            Op::RestoreBytes => inst.restore_state_bytes(r.bytes())?,
            Op::SetTime => inst.set_time(r.f64()),
            Op::Free => *free = true,
            Op::RecordEvents => inst.record_events([r.u32s(), r.u32s(), r.u32s()]),
            Op::TakeEventRows => {
                let rows = inst.take_event_rows()?;
                out.u64(rows.len() as u64);
                for e in rows {
                    out.f64(e.time);
                    out.f64s(&e.real);
                    out.i128s(&e.integer);
                    out.i32s(&e.boolean);
                }
            }
        }
        if !r.ok {
            return Err(Error::system("isolation: a malformed call"));
        }
    }
    Ok(())
}

#[cold]
fn no_state(inst: &Instance) -> Error {
    Error::system(format!(
        "{}: no such FMU state in the isolated instance",
        inst.name()
    ))
}
