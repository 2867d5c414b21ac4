//! Result recording: the [`Recorder`] trait, recorders that drop or pass on rows ([`NoRecorder`],
//! [`EveryNth`], [`Tee`]), in memory ([`Results`]) and CSV ([`CsvWriter`]).
//!
//! The CSV has a quoted `"time"` column first and quoted variable names (the fmpy convention),
//! one row at the start time and one after every macro step.

mod csv_writer;
mod format;
mod memory;

pub use csv_writer::{CsvWriter, FLUSH_INTERVAL};
pub use format::{quote, write_number};
pub use memory::Results;

use crate::error::Result;

/// Receives the recorded columns once and then one row per communication point.
pub trait Recorder {
    /// Called once before the first row with the names of the recorded variables (without
    /// the time column).
    fn start(&mut self, columns: &[String]) -> Result<()>;
    /// One row: the time and one value per column (Integer and Boolean values as f64).
    fn row(&mut self, time: f64, values: &[f64]) -> Result<()>;
    /// A row just before or just after an event of a Model Exchange FMU, between the rows
    /// of communication points ([`crate::MeOptions::record_events`]); by default a row.
    fn event_row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        self.row(time, values)
    }
    /// Called at the end of a run and after an error; flushes buffers.
    fn finish(&mut self) -> Result<()> {
        Ok(())
    }
}

/// A recorder that drops everything (benchmarks, phases that need no output).
#[derive(Debug, Default, Clone, Copy)]
pub struct NoRecorder;

impl Recorder for NoRecorder {
    fn start(&mut self, _: &[String]) -> Result<()> {
        Ok(())
    }
    fn row(&mut self, _: f64, _: &[f64]) -> Result<()> {
        Ok(())
    }
}

impl<R: Recorder + ?Sized> Recorder for Box<R> {
    fn start(&mut self, columns: &[String]) -> Result<()> {
        (**self).start(columns)
    }
    fn row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        (**self).row(time, values)
    }
    fn event_row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        (**self).event_row(time, values)
    }
    fn finish(&mut self) -> Result<()> {
        (**self).finish()
    }
}

/// A borrowed recorder is a recorder (e.g. inside [`EveryNth`] for a caller's `&mut dyn Recorder`).
impl<R: Recorder + ?Sized> Recorder for &mut R {
    fn start(&mut self, columns: &[String]) -> Result<()> {
        (**self).start(columns)
    }
    fn row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        (**self).row(time, values)
    }
    fn event_row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        (**self).event_row(time, values)
    }
    fn finish(&mut self) -> Result<()> {
        (**self).finish()
    }
}

/// Passes on every `n`-th row (the first one included) and the last row of the run, so that a
/// run records the communication points on multiples of `n` steps (`--output-interval`).
pub struct EveryNth<R: Recorder> {
    inner: R,
    n: u64,
    seen: u64,
    /// The last row, if it was not passed on (written at `finish`).
    held: Option<(f64, Vec<f64>)>,
    /// The time of the last event row: a row at that time is the one just after the event.
    event: Option<f64>,
}

impl<R: Recorder> EveryNth<R> {
    /// Wraps `inner`; `n` is at least 1.
    pub fn new(inner: R, n: u64) -> Self {
        EveryNth {
            inner,
            n: n.max(1),
            seen: 0,
            held: None,
            event: None,
        }
    }
}

impl<R: Recorder> Recorder for EveryNth<R> {
    fn start(&mut self, columns: &[String]) -> Result<()> {
        self.seen = 0;
        self.held = None;
        self.inner.start(columns)
    }
    fn row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        let after_event = self.event.take() == Some(time);
        let pass = self.seen.is_multiple_of(self.n) || after_event;
        self.seen += 1;
        if pass {
            self.held = None;
            self.inner.row(time, values)
        } else {
            match &mut self.held {
                Some((t, v)) => {
                    *t = time;
                    v.clear();
                    v.extend_from_slice(values);
                }
                None => self.held = Some((time, values.to_vec())),
            }
            Ok(())
        }
    }
    fn event_row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        self.event = Some(time);
        self.inner.event_row(time, values)
    }
    fn finish(&mut self) -> Result<()> {
        if let Some((t, v)) = self.held.take() {
            self.inner.row(t, &v)?;
        }
        self.inner.finish()
    }
}

/// Sends every row to two recorders (e.g. a CSV file and memory).
pub struct Tee<'a>(pub &'a mut dyn Recorder, pub &'a mut dyn Recorder);

impl Recorder for Tee<'_> {
    fn start(&mut self, columns: &[String]) -> Result<()> {
        self.0.start(columns)?;
        self.1.start(columns)
    }
    fn row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        self.0.row(time, values)?;
        self.1.row(time, values)
    }
    fn event_row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        self.0.event_row(time, values)?;
        self.1.event_row(time, values)
    }
    fn finish(&mut self) -> Result<()> {
        let a = self.0.finish();
        let b = self.1.finish();
        a.and(b)
    }
}
