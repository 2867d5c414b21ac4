//! Small CSV tables whose rows mix text and numbers (the experiments' per-run summaries:
//! `goals.csv`, `hand.csv`, `sweep.csv`), with numbers written as the master's
//! [`master::CsvWriter`] writes them.

use master::results::{quote, write_number};
use master::{Error, Result};
use std::path::Path;

/// One cell of a [`write_table`] row.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Cell<'a> {
    /// Written as it is, quoted only where CSV needs it (a comma, a quote or a line break).
    Text(&'a str),
    /// Written between quotes whatever it holds: text that must not read as a number (a
    /// setting's value such as `1`) or that holds separators of its own.
    Quoted(&'a str),
    /// Written as [`master::CsvWriter`] writes values: shortest round-trip digits, whole numbers
    /// without ".0".
    Number(f64),
}

/// Writes a small table whose rows mix text and numbers (a per-run summary, where
/// [`master::CsvWriter`]'s time-series rows do not fit): a quoted header, then one line per row.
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
}
