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
    /// Called after `start` with the columns (indices into its list) that hold integers:
    /// their exact values then come with every row to [`Recorder::row_exact`].
    fn integer_columns(&mut self, columns: &[usize]) -> Result<()> {
        let _ = columns;
        Ok(())
    }
    /// A row whose integer columns also come exactly: `ints[k]` is the value of column
    /// `integer_columns[k]` (in `values` it is rounded to f64, inexact above 2^53). The default
    /// passes `values` on to [`Recorder::row`]: a recorder that writes or keeps integers
    /// overrides it (CSV files and [`Results`] do), one that reads f64 need not.
    fn row_exact(&mut self, time: f64, values: &[f64], ints: &[i128]) -> Result<()> {
        let _ = ints;
        self.row(time, values)
    }
    /// A row just before or just after an event of a Model Exchange FMU, between the rows
    /// of communication points ([`crate::MeOptions::record_events`]); by default a row.
    fn event_row(&mut self, time: f64, values: &[f64], ints: &[i128]) -> Result<()> {
        self.row_exact(time, values, ints)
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
    fn integer_columns(&mut self, columns: &[usize]) -> Result<()> {
        (**self).integer_columns(columns)
    }
    fn row_exact(&mut self, time: f64, values: &[f64], ints: &[i128]) -> Result<()> {
        (**self).row_exact(time, values, ints)
    }
    fn event_row(&mut self, time: f64, values: &[f64], ints: &[i128]) -> Result<()> {
        (**self).event_row(time, values, ints)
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
    fn integer_columns(&mut self, columns: &[usize]) -> Result<()> {
        (**self).integer_columns(columns)
    }
    fn row_exact(&mut self, time: f64, values: &[f64], ints: &[i128]) -> Result<()> {
        (**self).row_exact(time, values, ints)
    }
    fn event_row(&mut self, time: f64, values: &[f64], ints: &[i128]) -> Result<()> {
        (**self).event_row(time, values, ints)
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
    /// The last row and its integers, if it was not passed on (written at `finish`).
    held: Option<(f64, Vec<f64>, Vec<i128>)>,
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
    fn integer_columns(&mut self, columns: &[usize]) -> Result<()> {
        self.inner.integer_columns(columns)
    }
    fn row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        self.row_exact(time, values, &[])
    }
    fn row_exact(&mut self, time: f64, values: &[f64], ints: &[i128]) -> Result<()> {
        let after_event = self.event.take() == Some(time);
        let pass = self.seen.is_multiple_of(self.n) || after_event;
        self.seen += 1;
        if pass {
            self.held = None;
            self.inner.row_exact(time, values, ints)
        } else {
            match &mut self.held {
                Some((t, v, i)) => {
                    *t = time;
                    v.clear();
                    v.extend_from_slice(values);
                    i.clear();
                    i.extend_from_slice(ints);
                }
                None => self.held = Some((time, values.to_vec(), ints.to_vec())),
            }
            Ok(())
        }
    }
    fn event_row(&mut self, time: f64, values: &[f64], ints: &[i128]) -> Result<()> {
        self.event = Some(time);
        self.inner.event_row(time, values, ints)
    }
    fn finish(&mut self) -> Result<()> {
        if let Some((t, v, i)) = self.held.take() {
            self.inner.row_exact(t, &v, &i)?;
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
    fn integer_columns(&mut self, columns: &[usize]) -> Result<()> {
        self.0.integer_columns(columns)?;
        self.1.integer_columns(columns)
    }
    fn row_exact(&mut self, time: f64, values: &[f64], ints: &[i128]) -> Result<()> {
        self.0.row_exact(time, values, ints)?;
        self.1.row_exact(time, values, ints)
    }
    fn event_row(&mut self, time: f64, values: &[f64], ints: &[i128]) -> Result<()> {
        self.0.event_row(time, values, ints)?;
        self.1.event_row(time, values, ints)
    }
    fn finish(&mut self) -> Result<()> {
        let a = self.0.finish();
        let b = self.1.finish();
        a.and(b)
    }
}
