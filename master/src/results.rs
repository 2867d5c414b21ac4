//! Result recording: in memory ([`Results`]) and CSV ([`CsvWriter`]).
//!
//! The CSV has a quoted `"time"` column first and quoted variable names (the fmpy convention),
//! one row at the start time and one after every macro step.

use crate::error::{Error, Result};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Receives the recorded columns once and then one row per communication point.
pub trait Recorder {
    /// Called once before the first row with the names of the recorded variables (without
    /// the time column).
    fn start(&mut self, columns: &[String]) -> Result<()>;
    /// One row: the time and one value per column (Integer and Boolean values as f64).
    fn row(&mut self, time: f64, values: &[f64]) -> Result<()>;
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

/// Results in memory: column names and a row-major table whose first value per row is the time.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Results {
    /// Variable names, without `time`.
    pub columns: Vec<String>,
    /// `rows x (1 + columns)` values, row-major; element 0 of each row is the time.
    pub data: Vec<f64>,
}

impl Results {
    /// An empty table.
    pub fn new() -> Results {
        Results::default()
    }

    fn width(&self) -> usize {
        self.columns.len() + 1
    }

    /// Number of rows.
    pub fn len(&self) -> usize {
        self.data.len() / self.width()
    }

    /// True if there is no row.
    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }

    /// Row `i`: time followed by the column values.
    pub fn row(&self, i: usize) -> &[f64] {
        let w = self.width();
        &self.data[i * w..(i + 1) * w]
    }

    /// All rows.
    pub fn rows(&self) -> impl Iterator<Item = &[f64]> {
        self.data.chunks_exact(self.width())
    }

    /// The time column.
    pub fn times(&self) -> Vec<f64> {
        self.rows().map(|r| r[0]).collect()
    }

    /// One column by variable name.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let j = self.columns.iter().position(|c| c == name)? + 1;
        Some(self.rows().map(|r| r[j]).collect())
    }

    /// Writes the table as CSV.
    pub fn write_csv(&self, path: &Path) -> Result<()> {
        let mut w = CsvWriter::create(path)?;
        w.start(&self.columns)?;
        for r in self.rows() {
            w.row(r[0], &r[1..])?;
        }
        w.finish()
    }
}

impl Recorder for Results {
    fn start(&mut self, columns: &[String]) -> Result<()> {
        self.columns = columns.to_vec();
        self.data.clear();
        Ok(())
    }
    fn row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        self.data.push(time);
        self.data.extend_from_slice(values);
        Ok(())
    }
}

/// Writes rows to a CSV file as they come; each row is flushed to the file so that the rows
/// computed before an error (or a crash of an FMU) are kept.
pub struct CsvWriter {
    out: std::io::BufWriter<std::fs::File>,
    path: PathBuf,
    /// Flush after every row (default true).
    pub flush_each_row: bool,
}

impl CsvWriter {
    /// Creates (truncates) the file.
    pub fn create(path: &Path) -> Result<CsvWriter> {
        let f = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
        Ok(CsvWriter {
            out: std::io::BufWriter::new(f),
            path: path.to_path_buf(),
            flush_each_row: true,
        })
    }

    fn io(&self, e: std::io::Error) -> Error {
        Error::io(&self.path, e)
    }
}

/// A CSV field: quoted, with embedded quotes doubled.
pub fn quote(name: &str) -> String {
    format!("\"{}\"", name.replace('"', "\"\""))
}

/// Writes a number so that it reads back as the same f64 (integral values without ".0").
fn write_number(w: &mut impl Write, v: f64) -> std::io::Result<()> {
    // Whole numbers print without ".0" (integer and boolean columns), but -0.0 keeps its sign:
    // results must round-trip bit for bit.
    if v == v.trunc() && v.abs() < 1e15 && !(v == 0.0 && v.is_sign_negative()) {
        write!(w, "{}", v as i64)
    } else {
        write!(w, "{v:?}")
    }
}

/// The time rounded to 15 significant digits, as fmpy prints it: communication points
/// t0 + n*h carry rounding noise (3 * 0.1 = 0.30000000000000004) that is not information.
fn write_time(w: &mut impl Write, t: f64) -> std::io::Result<()> {
    let mut buf = [0u8; 48];
    let mut cur = std::io::Cursor::new(&mut buf[..]);
    write!(cur, "{t:.14e}")?;
    let n = cur.position() as usize;
    let rounded = std::str::from_utf8(&buf[..n])
        .ok()
        .and_then(|s| s.parse::<f64>().ok())
        .unwrap_or(t);
    write_number(w, rounded)
}

impl Recorder for CsvWriter {
    fn start(&mut self, columns: &[String]) -> Result<()> {
        let mut line = quote("time");
        for c in columns {
            line.push(',');
            line.push_str(&quote(c));
        }
        line.push('\n');
        self.out
            .write_all(line.as_bytes())
            .map_err(|e| self.io(e))?;
        self.out.flush().map_err(|e| self.io(e))
    }

    fn row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        let r = (|| -> std::io::Result<()> {
            write_time(&mut self.out, time)?;
            for &v in values {
                self.out.write_all(b",")?;
                write_number(&mut self.out, v)?;
            }
            self.out.write_all(b"\n")?;
            if self.flush_each_row {
                self.out.flush()?;
            }
            Ok(())
        })();
        r.map_err(|e| self.io(e))
    }

    fn finish(&mut self) -> Result<()> {
        self.out.flush().map_err(|e| self.io(e))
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
    fn finish(&mut self) -> Result<()> {
        let a = self.0.finish();
        let b = self.1.finish();
        a.and(b)
    }
}
