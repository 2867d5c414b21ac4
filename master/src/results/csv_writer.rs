//! [`CsvWriter`]: rows to a CSV file, formatted and written by a background thread.

use super::format::{quote, write_time, CachedNumber};
use super::Recorder;
use crate::error::{Error, Result};
use std::io::Write;
use std::path::{Path, PathBuf};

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
    /// The exact integers of the pending rows, `int_cols.len()` per row.
    pending_ints: Vec<i128>,
    /// The integer columns (indices into the row's values): written from `pending_ints`.
    int_cols: Vec<usize>,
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
        ints: &[i128],
        width: usize,
        int_cols: &[usize],
    ) -> std::io::Result<()> {
        if let Some(h) = header {
            self.out.write_all(&h)?;
        }
        if self.last.len() != width {
            self.last = vec![CachedNumber::EMPTY; width];
        }
        self.text.clear();
        if int_cols.is_empty() {
            for row in rows.chunks_exact(width + 1) {
                write_time(&mut self.text, row[0]).expect("writing to memory");
                for (&v, c) in row[1..].iter().zip(self.last.iter_mut()) {
                    self.text.push(b',');
                    c.append(v, &mut self.text);
                }
                self.text.push(b'\n');
            }
        } else {
            // Integers are written from their exact values, never through f64.
            let mut at = vec![usize::MAX; width];
            for (k, &j) in int_cols.iter().enumerate() {
                if let Some(a) = at.get_mut(j) {
                    *a = k;
                }
            }
            let n = int_cols.len();
            for (row, ints) in rows.chunks_exact(width + 1).zip(ints.chunks_exact(n)) {
                write_time(&mut self.text, row[0]).expect("writing to memory");
                for ((&v, c), &k) in row[1..].iter().zip(self.last.iter_mut()).zip(&at) {
                    self.text.push(b',');
                    if k == usize::MAX {
                        c.append(v, &mut self.text);
                    } else {
                        self.text
                            .extend_from_slice(itoa::Buffer::new().format(ints[k]).as_bytes());
                    }
                }
                self.text.push(b'\n');
            }
        }
        self.out.write_all(&self.text)
    }

    /// The writer thread: takes the pending rows when a batch is full, a request comes or
    /// [`WAKE_INTERVAL`] passed, and writes them outside the lock.
    fn run(mut self, pipe: &Pipe) {
        let mut rows: Vec<f64> = Vec::new();
        let mut ints: Vec<i128> = Vec::new();
        let mut int_cols: Vec<usize> = Vec::new();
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
            std::mem::swap(&mut s.pending_ints, &mut ints);
            int_cols.clone_from(&s.int_cols);
            let header = s.header.take();
            let (width, requested, closing) = (s.width, s.requested, s.closing);
            let asked = s.requested > s.answered;
            let failed = s.error.is_some();
            drop(s);
            // Room in `pending` again for a simulation that waits for it.
            pipe.done.notify_all();
            let mut r = Ok(());
            if !failed && (header.is_some() || !rows.is_empty()) {
                r = self.write(header, &rows, &ints, width, &int_cols);
                dirty = true;
            }
            rows.clear();
            ints.clear();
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
                pending_ints: Vec::new(),
                int_cols: Vec::new(),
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
        self.pipe.lock().int_cols.clear();
        self.sync(Some(line.into_bytes()), Some(columns.len()))
    }

    fn integer_columns(&mut self, columns: &[usize]) -> Result<()> {
        // Rows handed over before (none since `start`, as a system records) keep their text.
        self.sync(None, None)?;
        self.pipe.lock().int_cols = columns.to_vec();
        Ok(())
    }

    #[inline]
    fn row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        self.row_exact(time, values, &[])
    }

    #[inline]
    fn row_exact(&mut self, time: f64, values: &[f64], ints: &[i128]) -> Result<()> {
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
        if !s.int_cols.is_empty() {
            if ints.len() == s.int_cols.len() {
                s.pending_ints.extend_from_slice(ints);
            } else {
                // A row handed over as f64 only: its integers as they came.
                let Handover {
                    pending_ints,
                    int_cols,
                    ..
                } = &mut *s;
                pending_ints.extend(int_cols.iter().map(|&j| values[j] as i128));
            }
        }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integer_columns_are_written_from_their_exact_values() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("i.csv");
        let mut w = CsvWriter::create(&path).unwrap();
        w.start(&["x".into(), "u".into(), "i".into()]).unwrap();
        w.integer_columns(&[1, 2]).unwrap();
        // As f64 both would be 2^64 and -2^63 + 1024: the text must not come from them.
        let (u, i) = (u64::MAX as i128, i64::MIN as i128 + 1000);
        w.row_exact(0.0, &[0.5, u as f64, i as f64], &[u, i])
            .unwrap();
        // A row without its integers writes them as the f64 values say.
        w.row(0.1, &[0.25, 3.0, -4.0]).unwrap();
        w.finish().unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(
            text,
            "\"time\",\"x\",\"u\",\"i\"\n0,0.5,18446744073709551615,-9223372036854774808\n0.1,0.25,3,-4\n"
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
