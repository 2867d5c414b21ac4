//! A result CSV read into columns: what the replays and the signal viewer embed.

use master::{Error, Result};
use std::path::Path;

/// A CSV with a header row: the column names and, per column, its values (NaN where a cell is
/// not a number).
#[derive(Clone, Debug, Default)]
pub struct CsvData {
    pub names: Vec<String>,
    pub columns: Vec<Vec<f64>>,
}

impl CsvData {
    /// Reads `path` (the master's CSVs: quoted header, numbers).
    pub fn read(path: &Path) -> Result<CsvData> {
        let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
        Self::parse(&bytes).map_err(|e| Error::system(format!("{}: {e}", path.display())))
    }

    /// Parses CSV text with a header row.
    pub fn parse(bytes: &[u8]) -> std::result::Result<CsvData, String> {
        let mut r = csv::ReaderBuilder::new()
            .has_headers(true)
            .from_reader(bytes);
        let names: Vec<String> = r
            .headers()
            .map_err(|e| e.to_string())?
            .iter()
            .map(str::to_string)
            .collect();
        let mut columns = vec![Vec::new(); names.len()];
        let mut rec = csv::ByteRecord::new();
        while r.read_byte_record(&mut rec).map_err(|e| e.to_string())? {
            for (j, col) in columns.iter_mut().enumerate() {
                let v = rec
                    .get(j)
                    .and_then(|c| std::str::from_utf8(c).ok())
                    .and_then(|c| c.trim().parse::<f64>().ok())
                    .unwrap_or(f64::NAN);
                col.push(v);
            }
        }
        Ok(CsvData { names, columns })
    }

    /// The column called `name`.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|j| self.columns[j].as_slice())
    }

    /// Rows in the file.
    pub fn rows(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }
}

/// The cells of a small table CSV as text (`goals.csv`, `placements.csv`, `sweep.csv`): the
/// header and the rows.
pub(super) fn read_table(path: &Path) -> Result<(Vec<String>, Vec<Vec<String>>)> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    let mut r = csv::ReaderBuilder::new()
        .has_headers(true)
        .from_reader(bytes.as_slice());
    let bad = |e: csv::Error| Error::system(format!("{}: {e}", path.display()));
    let header = r.headers().map_err(bad)?.iter().map(String::from).collect();
    let mut rows = Vec::new();
    for rec in r.records() {
        rows.push(rec.map_err(bad)?.iter().map(String::from).collect());
    }
    Ok((header, rows))
}
