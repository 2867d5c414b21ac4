//! Running a [`System`]: initialization, the macro step of each algorithm (inputs set from
//! the value buffers, outputs read into them, connection transformations), recording and
//! whole runs.

use super::{Algorithm, Inputs, StrConn, System, Transform, TypedBuffers};
use crate::error::{Error, Result};
use crate::import::model_description::Value;
use crate::results::Recorder;
use std::ops::Range;

impl System {
    pub(super) fn initialize(&mut self, settings: &[(usize, u32, Value)]) -> Result<()> {
        let (t0, t1) = (self.start_time, self.stop_time);
        let t1 = self.define_stop_time.then_some(t1);
        for c in &mut self.comps {
            c.inst.setup_experiment(t0, t1)?;
        }
        for c in &mut self.comps {
            c.inst.enter_initialization_mode()?;
        }
        for (c, vr, v) in settings {
            let inst = &mut self.comps[*c].inst;
            match v {
                Value::Real(x) => inst.set_real(&[*vr], &[*x])?,
                Value::Integer(x) => inst.set_integer(&[*vr], &[*x])?,
                Value::Boolean(x) => inst.set_boolean(&[*vr], &[*x as i32])?,
                Value::String(x) => inst.set_string(&[*vr], &[x.as_str()])?,
            }
        }
        // Connected inputs equal their sources from the start (SSP 1.0 section 5.3.5, FMI 2.0
        // section 4.4: inputs are set in Initialization Mode, where our FMUs compute their
        // outputs from them). At most one round per instance, as libcosim and ecos do, so that
        // a value crosses a chain of all instances; each round is one master step in the
        // system's algorithm after every output was read once: Jacobi sets every input, then
        // reads every output; Gauss-Seidel sets and reads instance by instance in its order.
        let n = self.comps.len();
        for i in 0..n {
            self.get_outputs(i)?;
        }
        // A round that changes no output reached a fixed point: further rounds would set the
        // same inputs again (String connections are not compared: then all rounds run).
        let outputs = |s: &System| {
            let mut v: Vec<u64> = s.real.out_f.iter().map(|x| x.to_bits()).collect();
            v.extend(
                s.int
                    .out_vals
                    .iter()
                    .flat_map(|&x| [x as u64, (x >> 64) as u64]),
            );
            v.extend(s.boolean.out_vals.iter().map(|&x| x as u64));
            v
        };
        let mut before = outputs(self);
        for _ in 0..n {
            match self.algorithm {
                Algorithm::Jacobi => {
                    for i in 0..n {
                        self.set_inputs(i)?;
                    }
                    for i in 0..n {
                        self.get_outputs(i)?;
                    }
                }
                Algorithm::GaussSeidel => {
                    for k in 0..n {
                        let i = self.order[k];
                        self.set_inputs(i)?;
                        self.get_outputs(i)?;
                    }
                }
            }
            let after = outputs(self);
            if after == before && self.str_conns.is_empty() {
                break;
            }
            before = after;
        }
        for c in &mut self.comps {
            c.inst.exit_initialization_mode()?;
        }
        // The values at the start time, as the exit computed them; handed over once more
        // (the first step sets them again, from these buffers).
        for i in 0..n {
            self.get_outputs(i)?;
        }
        for i in 0..n {
            self.set_inputs(i)?;
        }
        Ok(())
    }

    /// Copies an instance's connected inputs from their sources, applies the connections'
    /// transformations (SSP 1.0 5.6.2) if it has any, and sets them. Instances without a
    /// transformation pay one flag test per type.
    #[inline]
    fn set_inputs(&mut self, i: usize) -> Result<()> {
        let time = self.time;
        let c = &mut self.comps[i];
        let r = c.inp[0].clone();
        if !r.is_empty() {
            let b = &mut self.real;
            for k in r.clone() {
                b.in_f[k] = b.out_f[b.in_src[k]];
            }
            if c.has_xf {
                linear_inputs(b, c.xf[0].clone());
            }
            c.inst.set_reals(&c.real_in, &b.in_f[r])?;
        }
        let r = c.inp[1].clone();
        if !r.is_empty() {
            let b = &mut self.int;
            for k in r.clone() {
                b.in_vals[k] = b.out_vals[b.in_src[k]];
            }
            if c.has_xf {
                map_inputs(b, c.xf[1].clone(), time)?;
            }
            c.inst.set_integer(&c.in_vrs[1], &b.in_vals[r])?;
        }
        let r = c.inp[2].clone();
        if !r.is_empty() {
            let b = &mut self.boolean;
            for k in r.clone() {
                b.in_vals[k] = b.out_vals[b.in_src[k]];
            }
            if c.has_xf {
                map_inputs(b, c.xf[2].clone(), time)?;
            }
            c.inst.set_boolean(&c.in_vrs[2], &b.in_vals[r])?;
        }
        if !self.str_conns.is_empty() {
            self.set_string_inputs(i)?;
        }
        Ok(())
    }

    #[cold]
    fn set_string_inputs(&mut self, i: usize) -> Result<()> {
        for k in 0..self.str_conns.len() {
            let StrConn { from, to } = self.str_conns[k];
            if to.0 != i {
                continue;
            }
            let v = self.comps[from.0].inst.get_string(&[from.1])?;
            self.comps[i].inst.set_string(&[to.1], &[v[0].as_str()])?;
        }
        Ok(())
    }

    #[inline]
    fn get_outputs(&mut self, i: usize) -> Result<()> {
        let c = &mut self.comps[i];
        if !c.out[0].is_empty() {
            c.inst
                .get_reals(&c.real_out, &mut self.real.out_f[c.out[0].clone()])?;
        }
        if !c.out[1].is_empty() {
            c.inst
                .get_integer(&c.out_vrs[1], &mut self.int.out_vals[c.out[1].clone()])?;
        }
        if !c.out[2].is_empty() {
            c.inst
                .get_boolean(&c.out_vrs[2], &mut self.boolean.out_vals[c.out[2].clone()])?;
        }
        Ok(())
    }

    /// One macro step of size `h` from the current time (off the step-size grid: later
    /// [`System::step`]s count from the new time).
    pub fn step_by(&mut self, h: f64) -> Result<()> {
        let next = self.time + h;
        self.step_to(h, next)?;
        self.origin = (self.time, self.steps);
        Ok(())
    }

    /// One step to `next` (= t + h up to rounding). Communication points are computed on the
    /// grid t_n = origin + n*h, so that times do not drift (0.3, not 0.30000000000000004);
    /// h_n = t_(n+1) - t_n is exact and t_n + h_n = t_(n+1) for FMUs that check it exactly.
    #[inline]
    fn step_to(&mut self, h: f64, next: f64) -> Result<()> {
        let t = self.time;
        match self.algorithm {
            Algorithm::GaussSeidel => {
                for k in 0..self.order.len() {
                    let i = self.order[k];
                    self.set_inputs(i)?;
                    self.do_step(i, t, h)?;
                    self.get_outputs(i)?;
                }
            }
            Algorithm::Jacobi => {
                // The outputs at t are in the buffers (read after the previous step).
                for i in 0..self.comps.len() {
                    self.set_inputs(i)?;
                }
                if self.isolated {
                    for c in &mut self.comps {
                        c.inst.start_step(t, h)?;
                    }
                }
                for i in 0..self.comps.len() {
                    self.do_step(i, t, h)?;
                }
                for i in 0..self.comps.len() {
                    self.get_outputs(i)?;
                }
            }
        }
        self.time = next;
        self.steps += 1;
        Ok(())
    }

    /// `fmi2DoStep` of component `i`. When it ends the simulation ([`Error::Terminated`]),
    /// the system's time becomes the FMU's `fmi2LastSuccessfulTime` and its outputs are read
    /// there (the other components keep the values last exchanged), so that the caller can
    /// record that last row.
    #[inline]
    fn do_step(&mut self, i: usize, t: f64, h: f64) -> Result<()> {
        let r = self.comps[i].inst.do_step(t, h);
        if let Err(Error::Terminated { time, .. }) = &r {
            self.time = *time;
            self.get_outputs(i)?;
        }
        r
    }

    /// One macro step of the system's step size.
    #[inline]
    pub fn step(&mut self) -> Result<()> {
        let next = self.origin.0 + (self.steps + 1 - self.origin.1) as f64 * self.step_size;
        self.step_to(next - self.time, next)
    }

    /// Hands `rec` the recorded columns and which of them hold integers: then [`System::record`]
    /// gives it every integer exactly (call it before the first row).
    pub fn start_recording(&self, rec: &mut dyn Recorder) -> Result<()> {
        rec.start(&self.columns)?;
        let ints: Vec<usize> = self.record_src[1].iter().map(|&(j, _)| j).collect();
        rec.integer_columns(&ints)
    }

    /// Fills the row buffer from the value buffers and hands it to `rec`, the integer columns
    /// also exactly (in the order [`System::start_recording`] announced them).
    pub fn record(&mut self, rec: &mut dyn Recorder) -> Result<()> {
        fill_row(
            &mut self.row,
            &mut self.row_ints,
            &self.record_src,
            |s| self.real.out_f[s],
            |s| self.int.out_vals[s],
            |s| self.boolean.out_vals[s],
        );
        rec.row_exact(self.time, &self.row, &self.row_ints)
    }

    /// Hands the event rows of the step just made to `rec` (a single FMU's: its columns are
    /// the row's); gives the time of the last one.
    #[cold]
    fn record_event_rows(&mut self, rec: &mut dyn Recorder) -> Result<Option<f64>> {
        let rows = self.comps[0].inst.take_event_rows()?;
        let out = &self.comps[0].out;
        for e in &rows {
            fill_row(
                &mut self.row,
                &mut self.row_ints,
                &self.record_src,
                |s| e.real[s - out[0].start],
                |s| e.integer[s - out[1].start],
                |s| e.boolean[s - out[2].start],
            );
            rec.event_row(e.time, &self.row, &self.row_ints)?;
        }
        Ok(rows.last().map(|e| e.time))
    }

    /// Steps until `t_end` (the last step is shortened if the FMUs allow variable steps and
    /// `t_end` is not on the grid), recording a row after every step. `progress` is called
    /// every 256 steps with the current time.
    pub fn advance_to(
        &mut self,
        t_end: f64,
        rec: &mut dyn Recorder,
        progress: Option<&mut dyn FnMut(f64)>,
    ) -> Result<()> {
        self.advance_to_with(t_end, rec, progress, None)
    }

    /// [`System::advance_to`], handing `inputs` their values before every step. Before every
    /// step, a stop requested on the system's [`crate::StopToken`] ends the run with
    /// [`Error::Interrupted`] (every row recorded so far stays in `rec`).
    pub fn advance_to_with(
        &mut self,
        t_end: f64,
        rec: &mut dyn Recorder,
        mut progress: Option<&mut dyn FnMut(f64)>,
        mut inputs: Option<&mut dyn Inputs>,
    ) -> Result<()> {
        let h = self.step_size;
        let eps = h * 1e-9;
        while self.time < t_end - eps {
            if self.stop_requested() {
                return Err(Error::Interrupted { time: self.time });
            }
            if let Some(i) = inputs.as_mut() {
                let t = self.time;
                i.apply(self, t)?;
            }
            let rest = t_end - self.time;
            let r = if rest < h - eps && self.variable_step {
                self.step_by(rest)
            } else {
                self.step()
            };
            let event = match self.events {
                false => None,
                // After an error, the rows before it if they can still be had.
                true => match self.record_event_rows(rec) {
                    Ok(t) => t,
                    Err(e) if r.is_ok() => return Err(e),
                    Err(_) => None,
                },
            };
            if let Err(e @ Error::Terminated { .. }) = r {
                // The row at fmi2LastSuccessfulTime, as fmpy records it; with event rows, as
                // fmpy, the row before the event that ended the run is the last one.
                if event != Some(self.time) {
                    self.record(rec)?;
                }
                return Err(e);
            }
            r?;
            self.record(rec)?;
            if self.steps & 255 == 0 {
                if let Some(p) = progress.as_mut() {
                    p(self.time);
                }
            }
        }
        Ok(())
    }

    /// Steps `n` macro steps without recording.
    pub fn run_steps(&mut self, n: u64) -> Result<()> {
        for _ in 0..n {
            self.step()?;
        }
        Ok(())
    }

    /// A whole run: header, the row at the current time, then steps to the stop time. On
    /// error the recorder is still finished (flushed) before the error is returned.
    pub fn simulate(
        &mut self,
        rec: &mut dyn Recorder,
        progress: Option<&mut dyn FnMut(f64)>,
    ) -> Result<()> {
        self.simulate_with(rec, progress, None)
    }

    /// [`System::simulate`], handing `inputs` their values before every step.
    pub fn simulate_with(
        &mut self,
        rec: &mut dyn Recorder,
        progress: Option<&mut dyn FnMut(f64)>,
        inputs: Option<&mut dyn Inputs>,
    ) -> Result<()> {
        self.start_recording(rec)?;
        let stop = self.stop_time;
        let r = self
            .record(rec)
            .and_then(|_| self.advance_to_with(stop, rec, progress, inputs));
        let f = rec.finish();
        r.and(f)
    }

    /// Calls `fmi2Terminate` on every instance (dropping the system also does).
    pub fn terminate(&mut self) -> Result<()> {
        for c in &mut self.comps {
            c.inst.terminate()?;
        }
        Ok(())
    }
}

/// Fills `row` with the recorded values (`real`, `int`, `boolean`: the value of an output
/// slot of each buffer), one loop per type.
#[inline(always)]
fn fill_row(
    row: &mut [f64],
    ints: &mut Vec<i128>,
    src: &super::RecordSources,
    real: impl Fn(usize) -> f64,
    int: impl Fn(usize) -> i128,
    boolean: impl Fn(usize) -> i32,
) {
    let [r, i, b] = src;
    for &(j, s) in r {
        row[j] = real(s);
    }
    ints.clear();
    for &(j, s) in i {
        let x = int(s);
        row[j] = x as f64;
        ints.push(x);
    }
    for &(j, s) in b {
        row[j] = (boolean(s) != 0) as i32 as f64;
    }
}

/// Applies the LinearTransformations of one instance's Real inputs in place.
#[cold]
#[inline(never)]
fn linear_inputs(b: &mut TypedBuffers, xf: Range<usize>) {
    for x in &b.xf[xf] {
        if let Transform::Linear { factor, offset } = x.t {
            b.in_f[x.slot] = factor * b.in_f[x.slot] + offset;
        }
    }
}

/// Applies the Integer or Boolean mappings of `xf` to the copied input values. A value
/// without a map entry stops the run with an error naming the connection.
#[cold]
#[inline(never)]
fn map_inputs<T>(b: &mut TypedBuffers<T>, xf: Range<usize>, time: f64) -> Result<()>
where
    T: Copy + Into<i128> + TryFrom<i128>,
{
    for x in &b.xf[xf] {
        let v: i128 = b.in_vals[x.slot].into();
        let mapped = match &x.t {
            Transform::IntegerMap(_) => x.t.map_int(v),
            Transform::BooleanMap(_) => x.t.map_bool(v != 0).map(i128::from),
            Transform::Linear { .. } => Some(v),
        };
        // Booleans map to 0 or 1, Integers to an i128: the conversion back always succeeds.
        b.in_vals[x.slot] = mapped.and_then(|m| T::try_from(m).ok()).ok_or_else(|| {
            Error::system(format!(
                "{}: at t = {time} the output value {} has no entry in the connection's mapping transformation",
                x.label,
                if matches!(x.t, Transform::BooleanMap(_)) {
                    (v != 0).to_string()
                } else {
                    v.to_string()
                }
            ))
        })?;
    }
    Ok(())
}
