//! Results in memory: a table of the recorded rows.

use super::csv_writer::CsvWriter;
use super::Recorder;
use crate::error::Result;
use std::path::Path;

/// Results in memory: column names and a row-major table whose first value per row is the time.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct Results {
    /// Variable names, without `time`.
    pub columns: Vec<String>,
    /// `rows x (1 + columns)` values, row-major; element 0 of each row is the time.
    pub data: Vec<f64>,
    /// The columns that hold integers (indices into `columns`).
    pub integer_columns: Vec<usize>,
    /// `rows x integer_columns` exact integer values, row-major (in `data` they are rounded
    /// to f64).
    pub ints: Vec<i128>,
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

    /// One integer column by variable name, exactly (None if it is no integer column).
    pub fn integer_column(&self, name: &str) -> Option<Vec<i128>> {
        let j = self.columns.iter().position(|c| c == name)?;
        let k = self.integer_columns.iter().position(|&c| c == j)?;
        let n = self.integer_columns.len();
        Some(self.ints.chunks_exact(n).map(|r| r[k]).collect())
    }

    /// The exact integers of row `i` (see `integer_columns`).
    pub fn row_ints(&self, i: usize) -> &[i128] {
        let n = self.integer_columns.len();
        &self.ints[i * n..(i + 1) * n]
    }

    /// Writes the table as CSV.
    pub fn write_csv(&self, path: &Path) -> Result<()> {
        let mut w = CsvWriter::create(path)?;
        w.start(&self.columns)?;
        w.integer_columns(&self.integer_columns)?;
        for (i, r) in self.rows().enumerate() {
            w.row_exact(r[0], &r[1..], self.row_ints(i))?;
        }
        w.finish()
    }
}

impl Recorder for Results {
    fn start(&mut self, columns: &[String]) -> Result<()> {
        self.columns = columns.to_vec();
        self.data.clear();
        self.integer_columns.clear();
        self.ints.clear();
        Ok(())
    }
    fn integer_columns(&mut self, columns: &[usize]) -> Result<()> {
        self.integer_columns = columns.to_vec();
        Ok(())
    }
    fn row(&mut self, time: f64, values: &[f64]) -> Result<()> {
        self.row_exact(time, values, &[])
    }
    fn row_exact(&mut self, time: f64, values: &[f64], ints: &[i128]) -> Result<()> {
        self.data.push(time);
        self.data.extend_from_slice(values);
        if ints.len() == self.integer_columns.len() {
            self.ints.extend_from_slice(ints);
        } else {
            // A row handed over as f64 only: its integers as they came.
            self.ints
                .extend(self.integer_columns.iter().map(|&j| values[j] as i128));
        }
        Ok(())
    }
}
