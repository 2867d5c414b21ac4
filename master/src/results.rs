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

/// How long rows may wait in the buffer: a background thread writes them out at this interval,
/// so an abrupt kill (SIGKILL, a second Ctrl-C) loses at most the rows of the last half second;
/// every other way out flushes them all.
pub const FLUSH_INTERVAL: std::time::Duration = std::time::Duration::from_millis(500);

struct Buffered {
    out: std::io::BufWriter<std::fs::File>,
    /// Rows written since the last flush.
    dirty: bool,
    /// A write error of the background flush, reported at the next row or at finish.
    error: Option<std::io::Error>,
}

fn lock(m: &std::sync::Mutex<Buffered>) -> std::sync::MutexGuard<'_, Buffered> {
    // A panic while holding the lock leaves the buffer consistent (rows are whole or absent).
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// Writes rows to a CSV file as they come, buffered: the buffer goes to the file when it is full,
/// every [`FLUSH_INTERVAL`] (a background thread, so rows computed before a long or stalled step
/// reach the file too), at [`Recorder::finish`] (normal end, an FMU's error status, an interrupt)
/// and when the writer is dropped (a panic unwinding through the run).
pub struct CsvWriter {
    buf: std::sync::Arc<std::sync::Mutex<Buffered>>,
    path: PathBuf,
    /// Dropping it stops the flusher thread.
    stop: Option<std::sync::mpsc::Sender<()>>,
    flusher: Option<std::thread::JoinHandle<()>>,
    /// Per column, the last value and its text: a value that repeats (parameters, discrete
    /// outputs, a state at rest) is copied instead of formatted again.
    last: Vec<CachedNumber>,
    /// One row's text, reused.
    line: Vec<u8>,
    /// Flush after every row instead (default false).
    pub flush_each_row: bool,
}

/// A number and its CSV text (the longest shortest-digits f64 is 24 bytes).
#[derive(Clone, Copy)]
struct CachedNumber {
    bits: u64,
    len: u8,
    text: [u8; 24],
}

impl CachedNumber {
    const EMPTY: CachedNumber = CachedNumber {
        bits: 0,
        len: 0,
        text: [0; 24],
    };

    /// Appends the text of `v` to `line`.
    #[inline]
    fn append(&mut self, v: f64, line: &mut Vec<u8>) {
        if self.len == 0 || self.bits != v.to_bits() {
            let mut cur = std::io::Cursor::new(&mut self.text[..]);
            write_number(&mut cur, v).expect("an f64 fits in 24 bytes");
            self.len = cur.position() as u8;
            self.bits = v.to_bits();
        }
        // A copy of constant length (inlined as a few moves, no memcpy call), then cut.
        let at = line.len();
        line.extend_from_slice(&self.text);
        line.truncate(at + self.len as usize);
    }
}

impl CsvWriter {
    /// Creates (truncates) the file.
    pub fn create(path: &Path) -> Result<CsvWriter> {
        let f = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
        let buf = std::sync::Arc::new(std::sync::Mutex::new(Buffered {
            out: std::io::BufWriter::with_capacity(1 << 16, f),
            dirty: false,
            error: None,
        }));
        let (stop, stopped) = std::sync::mpsc::channel::<()>();
        let shared = buf.clone();
        let flusher = std::thread::Builder::new()
            .name("csv-flush".into())
            .spawn(move || {
                while let Err(std::sync::mpsc::RecvTimeoutError::Timeout) =
                    stopped.recv_timeout(FLUSH_INTERVAL)
                {
                    let mut b = lock(&shared);
                    if b.dirty {
                        b.dirty = false;
                        if let Err(e) = b.out.flush() {
                            b.error.get_or_insert(e);
                        }
                    }
                }
            })
            .map_err(|e| Error::io(path, e))?;
        Ok(CsvWriter {
            buf,
            path: path.to_path_buf(),
            stop: Some(stop),
            flusher: Some(flusher),
            last: Vec::new(),
            line: Vec::with_capacity(1024),
            flush_each_row: false,
        })
    }

    fn io(&self, e: std::io::Error) -> Error {
        Error::io(&self.path, e)
    }
}

impl Drop for CsvWriter {
    fn drop(&mut self) {
        drop(self.stop.take());
        if let Some(t) = self.flusher.take() {
            let _ = t.join();
        }
        let _ = lock(&self.buf).out.flush();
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
    let i = v as i64;
    if i as f64 == v && v.abs() < 1e15 && !(v == 0.0 && v.is_sign_negative()) {
        w.write_all(itoa::Buffer::new().format(i).as_bytes())
    } else if v.is_finite() {
        // Shortest round-trip digits (Żmij), several times faster than `{:?}`.
        w.write_all(zmij::Buffer::new().format_finite(v).as_bytes())
    } else {
        write!(w, "{v:?}")
    }
}

/// Significant digits of a finite, non-zero shortest-digits output ("1.2345e-7" → 5).
fn significant_digits(s: &str) -> usize {
    let mantissa = s.split(['e', 'E']).next().unwrap_or(s);
    let digits = mantissa.bytes().filter(u8::is_ascii_digit);
    let mut count = 0;
    let mut significant = 0;
    for d in digits.skip_while(|&d| d == b'0') {
        count += 1;
        if d != b'0' {
            significant = count;
        }
    }
    significant
}

/// The time rounded to 15 significant digits, as fmpy prints it: communication points
/// t0 + n*h carry rounding noise (3 * 0.1 = 0.30000000000000004) that is not information.
fn write_time(w: &mut impl Write, t: f64) -> std::io::Result<()> {
    if t.is_finite() {
        if t == t.trunc() && t.abs() < 1e15 {
            return write_number(w, t);
        }
        let mut b = zmij::Buffer::new();
        let s = b.format_finite(t);
        if significant_digits(s) <= 15 {
            return w.write_all(s.as_bytes());
        }
    }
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
        let mut b = lock(&self.buf);
        let r = b.out.write_all(line.as_bytes()).and_then(|_| b.out.flush());
        drop(b);
        r.map_err(|e| self.io(e))
    }

    fn row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        // The row's text is made before the lock is taken: the flusher never waits for it.
        let line = &mut self.line;
        line.clear();
        write_time(line, time).expect("writing to memory");
        if self.last.len() != values.len() {
            self.last = vec![CachedNumber::EMPTY; values.len()];
        }
        for (&v, c) in values.iter().zip(self.last.iter_mut()) {
            line.push(b',');
            c.append(v, line);
        }
        line.push(b'\n');
        let mut guard = lock(&self.buf);
        let b = &mut *guard;
        let r = (|| -> std::io::Result<()> {
            if let Some(e) = b.error.take() {
                return Err(e);
            }
            b.out.write_all(&self.line)?;
            if self.flush_each_row {
                b.out.flush()?;
            } else {
                b.dirty = true;
            }
            Ok(())
        })();
        drop(guard);
        r.map_err(|e| self.io(e))
    }

    fn finish(&mut self) -> Result<()> {
        let mut b = lock(&self.buf);
        b.dirty = false;
        let r = match b.error.take() {
            Some(e) => Err(e),
            None => b.out.flush(),
        };
        drop(b);
        r.map_err(|e| self.io(e))
    }
}

impl<R: Recorder + ?Sized> Recorder for Box<R> {
    fn start(&mut self, columns: &[String]) -> Result<()> {
        (**self).start(columns)
    }
    fn row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        (**self).row(time, values)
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
}

impl<R: Recorder> EveryNth<R> {
    /// Wraps `inner`; `n` is at least 1.
    pub fn new(inner: R, n: u64) -> Self {
        EveryNth {
            inner,
            n: n.max(1),
            seen: 0,
            held: None,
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
        let pass = self.seen.is_multiple_of(self.n);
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
    fn finish(&mut self) -> Result<()> {
        let a = self.0.finish();
        let b = self.1.finish();
        a.and(b)
    }
}

/// One cell of a [`write_table`] row.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Cell<'a> {
    /// Written as it is, quoted only where CSV needs it (a comma, a quote or a line break).
    Text(&'a str),
    /// Written between quotes whatever it holds: text that must not read as a number (a
    /// setting's value such as `1`) or that holds separators of its own.
    Quoted(&'a str),
    /// Written as [`CsvWriter`] writes values: shortest round-trip digits, whole numbers
    /// without ".0".
    Number(f64),
}

/// Writes a small table whose rows mix text and numbers (a per-run summary, where
/// [`CsvWriter`]'s time-series rows do not fit): a quoted header, then one line per row.
pub fn write_table(path: &Path, columns: &[&str], rows: &[Vec<Cell>]) -> Result<()> {
    let mut text: Vec<u8> = Vec::new();
    let header: Vec<String> = columns.iter().map(|c| quote(c)).collect();
    text.extend_from_slice(header.join(",").as_bytes());
    text.push(b'\n');
    for row in rows {
        for (j, cell) in row.iter().enumerate() {
            if j > 0 {
                text.push(b',');
            }
            match cell {
                Cell::Text(t) if t.contains([',', '"', '\n', '\r']) => {
                    text.extend_from_slice(quote(t).as_bytes())
                }
                Cell::Text(t) => text.extend_from_slice(t.as_bytes()),
                Cell::Quoted(t) => text.extend_from_slice(quote(t).as_bytes()),
                Cell::Number(v) => write_number(&mut text, *v).expect("writing to memory"),
            }
        }
        text.push(b'\n');
    }
    std::fs::write(path, text).map_err(|e| Error::io(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference_time(t: f64) -> f64 {
        format!("{t:.14e}").parse().unwrap()
    }

    fn text(f: impl Fn(&mut Vec<u8>)) -> String {
        let mut v = Vec::new();
        f(&mut v);
        String::from_utf8(v).unwrap()
    }

    #[test]
    fn numbers_round_trip_bit_for_bit() {
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut values = vec![
            0.0,
            -0.0,
            1.0,
            -3.0,
            0.1,
            1e-7,
            1e300,
            5e-324,
            f64::MAX,
            123456.5,
        ];
        for _ in 0..20_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let v = f64::from_bits(x);
            if v.is_finite() {
                values.push(v);
            }
        }
        for v in values {
            let s = text(|w| write_number(w, v).unwrap());
            let back: f64 = s.parse().unwrap();
            assert_eq!(back.to_bits(), v.to_bits(), "{v:?} written as {s}");
        }
        assert_eq!(text(|w| write_number(w, 3.0).unwrap()), "3");
        assert_eq!(text(|w| write_number(w, -0.0).unwrap()), "-0.0");
        assert_eq!(text(|w| write_number(w, f64::NAN).unwrap()), "NaN");
    }

    #[test]
    fn times_are_rounded_to_15_digits() {
        for h in [0.1, 0.01, 1e-3, 0.05, 1.0 / 3.0, 0.7] {
            for n in 0..3000u32 {
                let t = n as f64 * h;
                let s = text(|w| write_time(w, t).unwrap());
                let got: f64 = s.parse().unwrap();
                assert_eq!(got.to_bits(), reference_time(t).to_bits(), "t = {t:?}: {s}");
            }
        }
        assert_eq!(text(|w| write_time(w, 3.0 * 0.1).unwrap()), "0.3");
        assert_eq!(text(|w| write_time(w, 2.0).unwrap()), "2");
    }

    #[test]
    fn tables_quote_the_header_and_only_the_text_that_needs_it() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.csv");
        let rows = [
            vec![
                Cell::Text("framework"),
                Cell::Number(3.0),
                Cell::Number(0.5),
            ],
            vec![Cell::Text("a,b"), Cell::Number(-0.0), Cell::Quoted("1")],
        ];
        write_table(&path, &["setup", "n", "x"], &rows).unwrap();
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            "\"setup\",\"n\",\"x\"\nframework,3,0.5\n\"a,b\",-0.0,\"1\"\n"
        );
    }

    #[test]
    fn repeated_values_are_written_as_the_same_text() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("r.csv");
        let mut w = CsvWriter::create(&path).unwrap();
        w.start(&["a".into(), "b".into()]).unwrap();
        for (t, a, b) in [
            (0.0, 0.1, 0.0),
            (0.1, 0.1, -0.0),
            (0.2, 0.25, -0.0),
            (0.3, 0.1, f64::NAN),
        ] {
            w.row(t, &[a, b]).unwrap();
        }
        w.finish().unwrap();
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            "\"time\",\"a\",\"b\"\n0,0.1,0\n0.1,0.1,-0.0\n0.2,0.25,-0.0\n0.3,0.1,NaN\n"
        );
    }

    #[test]
    fn rows_reach_the_file_within_the_flush_interval_and_at_finish() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("r.csv");
        let mut w = CsvWriter::create(&path).unwrap();
        w.start(&["y".to_string()]).unwrap();
        w.row(0.0, &[1.5]).unwrap();
        w.row(0.1, &[2.5]).unwrap();
        // No further row comes (a stalled step): the flusher writes the buffered ones out.
        let t0 = std::time::Instant::now();
        while std::fs::read_to_string(&path).unwrap() != "\"time\",\"y\"\n0,1.5\n0.1,2.5\n" {
            assert!(t0.elapsed() < 10 * FLUSH_INTERVAL, "rows not flushed");
            std::thread::sleep(std::time::Duration::from_millis(10));
        }
        w.row(0.2, &[3.5]).unwrap();
        w.finish().unwrap();
        assert!(std::fs::read_to_string(&path)
            .unwrap()
            .ends_with("0.2,3.5\n"));
        // Dropping the writer (a panic unwinding through the run) flushes too.
        w.row(0.3, &[4.5]).unwrap();
        drop(w);
        assert!(std::fs::read_to_string(&path)
            .unwrap()
            .ends_with("0.3,4.5\n"));
    }
}
