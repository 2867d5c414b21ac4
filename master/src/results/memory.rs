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
