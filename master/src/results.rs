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

/// How long rows may wait before they reach the file: a background thread formats and writes
/// them, so an abrupt kill (SIGKILL, a second Ctrl-C) loses at most the rows of the last half
/// second; every other way out writes them all.
pub const FLUSH_INTERVAL: std::time::Duration = std::time::Duration::from_millis(500);

/// The writer thread wakes at least this often, and flushes the file when the last flush is at
/// least this old: a row waits at most two of these plus one batch's formatting.
const WAKE_INTERVAL: std::time::Duration = std::time::Duration::from_millis(125);

/// Values handed over per wake of the writer thread (time and values, 64 KiB).
const BATCH_VALUES: usize = 1 << 13;

/// Values that may wait for the writer before `row` waits for it (2 MiB): a simulation that
/// runs faster than its rows are formatted is held back instead of filling the memory.
const MAX_PENDING_VALUES: usize = 1 << 18;

/// What the simulating thread and the writer thread share.
struct Pipe {
    state: std::sync::Mutex<Handover>,
    /// The writer waits on it: a batch is full, a request or the end.
    work: std::sync::Condvar,
    /// The simulating thread waits on it: a request done, or room in `pending`.
    done: std::sync::Condvar,
}

struct Handover {
    /// Rows not yet taken by the writer: time, then `width` values, row after row.
    pending: Vec<f64>,
    width: usize,
    /// A header to write before the pending rows.
    header: Option<Vec<u8>>,
    /// Flush requests made and answered (`start`, `finish`): the requester waits until its
    /// request is answered, which means every row handed over before it is in the file.
    requested: u64,
    answered: u64,
    /// The first write error: rows after it are dropped, and every later `row` and `finish`
    /// returns it.
    error: Option<std::io::Error>,
    /// Set when the [`CsvWriter`] is dropped: the writer thread writes what is left and ends.
    closing: bool,
    /// Set by the writer thread as it ends (also by a panic), so that nobody waits for it.
    writer_gone: bool,
}

impl Pipe {
    fn lock(&self) -> std::sync::MutexGuard<'_, Handover> {
        // A panic while holding the lock leaves the rows consistent (whole or absent).
        self.state
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }
}

/// Writes rows to a CSV file. `row` only copies the values: a background thread formats them
/// (shortest round-trip digits) and writes them out, so that the text costs the simulation no
/// time on a machine with a second core. Rows reach the file within [`FLUSH_INTERVAL`] (also
/// while a long or stalled step runs), at [`Recorder::finish`] (normal end, an FMU's error
/// status, an interrupt) and when the writer is dropped (a panic unwinding through the run).
pub struct CsvWriter {
    pipe: std::sync::Arc<Pipe>,
    path: PathBuf,
    writer: Option<std::thread::JoinHandle<()>>,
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

/// The writer thread's side: the file and the text of the rows.
struct RowFormatter {
    out: std::io::BufWriter<std::fs::File>,
    /// Per column, the last value and its text: a value that repeats (parameters, discrete
    /// outputs, a state at rest) is copied instead of formatted again.
    last: Vec<CachedNumber>,
    /// A batch's text, reused.
    text: Vec<u8>,
}

impl RowFormatter {
    fn write(
        &mut self,
        header: Option<Vec<u8>>,
        rows: &[f64],
        width: usize,
    ) -> std::io::Result<()> {
        if let Some(h) = header {
            self.out.write_all(&h)?;
        }
        if self.last.len() != width {
            self.last = vec![CachedNumber::EMPTY; width];
        }
        self.text.clear();
        for row in rows.chunks_exact(width + 1) {
            write_time(&mut self.text, row[0]).expect("writing to memory");
            for (&v, c) in row[1..].iter().zip(self.last.iter_mut()) {
                self.text.push(b',');
                c.append(v, &mut self.text);
            }
            self.text.push(b'\n');
        }
        self.out.write_all(&self.text)
    }

    /// The writer thread: takes the pending rows when a batch is full, a request comes or
    /// [`WAKE_INTERVAL`] passed, and writes them outside the lock.
    fn run(mut self, pipe: &Pipe) {
        let mut rows: Vec<f64> = Vec::new();
        let mut last_flush = std::time::Instant::now();
        let mut dirty = false;
        loop {
            let mut s = pipe.lock();
            let mut woke_by_time = false;
            while !(s.closing || s.requested > s.answered || s.pending.len() >= BATCH_VALUES) {
                let (g, t) = pipe
                    .work
                    .wait_timeout(s, WAKE_INTERVAL)
                    .unwrap_or_else(std::sync::PoisonError::into_inner);
                s = g;
                if t.timed_out() {
                    woke_by_time = true;
                    break;
                }
            }
            std::mem::swap(&mut s.pending, &mut rows);
            let header = s.header.take();
            let (width, requested, closing) = (s.width, s.requested, s.closing);
            let asked = s.requested > s.answered;
            let failed = s.error.is_some();
            drop(s);
            // Room in `pending` again for a simulation that waits for it.
            pipe.done.notify_all();
            let mut r = Ok(());
            if !failed && (header.is_some() || !rows.is_empty()) {
                r = self.write(header, &rows, width);
                dirty = true;
            }
            rows.clear();
            if r.is_ok()
                && dirty
                && (woke_by_time || closing || asked || last_flush.elapsed() >= WAKE_INTERVAL)
            {
                r = self.out.flush();
                dirty = false;
                last_flush = std::time::Instant::now();
            }
            let mut s = pipe.lock();
            if let Err(e) = r {
                s.error.get_or_insert(e);
            }
            if asked {
                s.answered = requested;
            }
            let end = closing && s.pending.is_empty();
            if end {
                s.writer_gone = true;
            }
            drop(s);
            pipe.done.notify_all();
            if end {
                return;
            }
        }
    }
}

impl CsvWriter {
    /// Creates (truncates) the file and starts its writer thread.
    pub fn create(path: &Path) -> Result<CsvWriter> {
        let f = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
        let pipe = std::sync::Arc::new(Pipe {
            state: std::sync::Mutex::new(Handover {
                pending: Vec::with_capacity(2 * BATCH_VALUES),
                width: 0,
                header: None,
                requested: 0,
                answered: 0,
                error: None,
                closing: false,
                writer_gone: false,
            }),
            work: std::sync::Condvar::new(),
            done: std::sync::Condvar::new(),
        });
        let formatter = RowFormatter {
            out: std::io::BufWriter::with_capacity(1 << 16, f),
            last: Vec::new(),
            text: Vec::with_capacity(1 << 17),
        };
        let shared = pipe.clone();
        let writer = std::thread::Builder::new()
            .name("csv-writer".into())
            .spawn(move || {
                // Should the thread end otherwise (a panic), a waiting `row` gets an error.
                struct Gone<'a>(&'a Pipe);
                impl Drop for Gone<'_> {
                    fn drop(&mut self) {
                        self.0.lock().writer_gone = true;
                        self.0.done.notify_all();
                    }
                }
                let _gone = Gone(&shared);
                formatter.run(&shared)
            })
            .map_err(|e| Error::io(path, e))?;
        Ok(CsvWriter {
            pipe,
            path: path.to_path_buf(),
            writer: Some(writer),
        })
    }

    fn io(&self, e: std::io::Error) -> Error {
        Error::io(&self.path, e)
    }

    /// The stored write error, naming the file.
    fn failure(&self, s: &Handover) -> Option<Error> {
        let e = s.error.as_ref()?;
        Some(self.io(std::io::Error::new(e.kind(), e.to_string())))
    }

    fn gone(&self) -> Error {
        self.io(std::io::Error::other("the CSV writer thread ended"))
    }

    /// Waits until every row handed over so far (and `header`) is in the file.
    fn sync(&mut self, header: Option<Vec<u8>>, width: Option<usize>) -> Result<()> {
        let mut s = self.pipe.lock();
        if header.is_some() {
            s.header = header;
        }
        if let Some(w) = width {
            s.width = w;
        }
        s.requested += 1;
        let ticket = s.requested;
        self.pipe.work.notify_one();
        while s.answered < ticket && s.error.is_none() && !s.writer_gone {
            s = self
                .pipe
                .done
                .wait(s)
                .unwrap_or_else(std::sync::PoisonError::into_inner);
        }
        if let Some(e) = self.failure(&s) {
            return Err(e);
        }
        if s.answered < ticket {
            drop(s);
            return Err(self.gone());
        }
        Ok(())
    }
}

impl Drop for CsvWriter {
    fn drop(&mut self) {
        self.pipe.lock().closing = true;
        self.pipe.work.notify_one();
        if let Some(t) = self.writer.take() {
            let _ = t.join();
        }
    }
}

/// A CSV field: quoted, with embedded quotes doubled.
pub fn quote(name: &str) -> String {
    format!("\"{}\"", name.replace('"', "\"\""))
}

/// Writes a number so that it reads back as the same f64 (integral values without ".0"):
/// how [`CsvWriter`] writes values (public so that other tables write numbers alike).
pub fn write_number(w: &mut impl Write, v: f64) -> std::io::Result<()> {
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
        // Rows of an earlier start go out with their own width first.
        self.sync(None, None)?;
        self.sync(Some(line.into_bytes()), Some(columns.len()))
    }

    #[inline]
    fn row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        let mut s = self.pipe.lock();
        if s.error.is_some() || s.writer_gone || values.len() != s.width {
            drop(s);
            return self.row_refused(values.len());
        }
        while s.pending.len() >= MAX_PENDING_VALUES && !s.writer_gone {
            self.pipe.work.notify_one();
            s = self
                .pipe
                .done
                .wait(s)
                .unwrap_or_else(std::sync::PoisonError::into_inner);
        }
        let before = s.pending.len();
        s.pending.push(time);
        s.pending.extend_from_slice(values);
        // One wake per batch: a notification is a system call.
        if before < BATCH_VALUES && s.pending.len() >= BATCH_VALUES {
            self.pipe.work.notify_one();
        }
        Ok(())
    }

    fn finish(&mut self) -> Result<()> {
        self.sync(None, None)
    }
}

impl CsvWriter {
    #[cold]
    fn row_refused(&mut self, n: usize) -> Result<()> {
        let s = self.pipe.lock();
        if let Some(e) = self.failure(&s) {
            return Err(e);
        }
        if s.writer_gone {
            drop(s);
            return Err(self.gone());
        }
        let width = s.width;
        drop(s);
        Err(self.io(std::io::Error::other(format!(
            "a row of {n} values for {width} columns"
        ))))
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
    fn rows_beyond_the_pending_limit_wait_for_the_writer_and_all_reach_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("many.csv");
        let mut w = CsvWriter::create(&path).unwrap();
        let names: Vec<String> = (0..7).map(|j| format!("v{j}")).collect();
        w.start(&names).unwrap();
        // 4 MAX_PENDING_VALUES of values: the simulating side must wait for the writer
        // several times, and no row may be lost or reordered.
        let rows = 4 * MAX_PENDING_VALUES / 8;
        for i in 0..rows {
            let x = i as f64;
            w.row(x * 0.5, &[x, -x, x * 1e-3, 1.0, 0.0, x * x, 0.25])
                .unwrap();
        }
        w.finish().unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), rows + 1);
        for (i, line) in lines[1..].iter().enumerate() {
            let v: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
            let x = i as f64;
            assert_eq!(
                v,
                [x * 0.5, x, -x, x * 1e-3, 1.0, 0.0, x * x, 0.25],
                "row {i}"
            );
        }
    }

    #[test]
    fn a_write_error_is_returned_naming_the_file_and_rows_after_it_are_refused() {
        let path = Path::new("/dev/full");
        if !path.exists() {
            return;
        }
        let mut w = CsvWriter::create(path).unwrap();
        let e = w.start(&["y".to_string()]).unwrap_err().to_string();
        assert!(e.contains("/dev/full"), "{e}");
        assert!(w.row(0.0, &[1.0]).is_err());
    }

    #[test]
    fn a_row_of_the_wrong_width_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("w.csv");
        let mut w = CsvWriter::create(&path).unwrap();
        w.start(&["a".to_string(), "b".to_string()]).unwrap();
        let e = w.row(0.0, &[1.0]).unwrap_err().to_string();
        assert!(e.contains("1 values for 2 columns"), "{e}");
        w.row(0.0, &[1.0, 2.0]).unwrap();
        w.finish().unwrap();
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            "\"time\",\"a\",\"b\"\n0,1,2\n"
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
