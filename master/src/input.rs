//! `master simulate --input FILE.csv`: input signals in fmpy's format. The first column is
//! `time`, the others name inputs (`variable` of one FMU, `component.variable` of an unconnected
//! input in a system). Real inputs are interpolated linearly between rows, Integer and Boolean
//! inputs hold the value of the last row at or before the time; before the first row the first
//! row's values hold, after the last row the last one's. Rows may repeat a time (a jump); the
//! later row then counts from that time on.
//!
//! A cell is read once, by [`cell`], as a number and, where it is one, as an exact integer:
//! integer text as `i128` (so an Int64 or UInt64 input takes any value of its type, where f64
//! is exact only up to 2^53), an integral number up to 2^53 also (`2.0`, `1e3`). Real inputs
//! are set from the numbers, Integer and Boolean inputs from the integers.

use crate::error::{Error, Result};
use crate::import::model_description::{Causality, Value, VarType};
use crate::system::{Inputs, System, SystemBuilder, VarRef};
use std::path::{Path, PathBuf};

/// The table as read from the file, before its columns are bound to a system.
#[derive(Debug, Clone, PartialEq)]
pub struct InputFile {
    path: PathBuf,
    /// Column names after `time`.
    pub names: Vec<String>,
    times: Vec<f64>,
    /// One per name.
    columns: Vec<Column>,
}

/// One column of the table: its cells as numbers, and as exact integers where every cell is
/// one.
#[derive(Debug, Clone, PartialEq)]
struct Column {
    reals: Vec<f64>,
    /// The cells as integers, or the row index of the first cell that is not an integer.
    ints: std::result::Result<Vec<i128>, usize>,
}

/// The values of one column as a caller hands them over (e.g. a NumPy column: float or int).
#[derive(Debug, Clone, PartialEq)]
pub enum Cells {
    /// Numbers (an integral one up to 2^53 also counts as an integer).
    Reals(Vec<f64>),
    /// Exact integers (and Booleans as 0 and 1), e.g. an int64 or uint64 column.
    Integers(Vec<i128>),
}

/// An integral number as the integer it is, up to 2^53 (beyond it an f64 no longer tells
/// neighbouring integers apart: such a value must come as integer text or an integer column).
fn integral(x: f64) -> Option<i128> {
    (x == x.trunc() && x.abs() <= 2f64.powi(53)).then_some(x as i128)
}

/// The one parser of a cell: its number and, if it is an integer, its exact value.
fn cell(s: &str) -> Option<(f64, Option<i128>)> {
    match s.trim() {
        "true" | "True" | "TRUE" => Some((1.0, Some(1))),
        "false" | "False" | "FALSE" => Some((0.0, Some(0))),
        t => match t.parse::<i128>() {
            Ok(i) => Some((i as f64, Some(i))),
            Err(_) => t
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .map(|x| (x, integral(x))),
        },
    }
}

impl Column {
    fn push(&mut self, (x, int): (f64, Option<i128>)) {
        let row = self.reals.len();
        self.reals.push(x);
        match (&mut self.ints, int) {
            (Ok(ints), Some(i)) => ints.push(i),
            (Ok(_), None) => self.ints = Err(row),
            (Err(_), _) => {}
        }
    }

    fn new() -> Column {
        Column {
            reals: Vec::new(),
            ints: Ok(Vec::new()),
        }
    }

    fn from_cells(cells: Cells) -> Column {
        match cells {
            Cells::Reals(reals) => {
                let mut c = Column::new();
                for x in reals {
                    c.push((x, integral(x)));
                }
                c
            }
            Cells::Integers(ints) => Column {
                reals: ints.iter().map(|&i| i as f64).collect(),
                ints: Ok(ints),
            },
        }
    }
}

impl InputFile {
    /// Reads and checks the CSV: a `time` column first, at least one row, numbers only,
    /// times not decreasing. Errors name the file, the row (line) and the column.
    pub fn read(path: &Path) -> Result<InputFile> {
        let err = |msg: String| Error::system(format!("{}: {msg}", path.display()));
        let mut rdr = csv::ReaderBuilder::new()
            .has_headers(true)
            .trim(csv::Trim::All)
            .from_path(path)
            .map_err(|e| err(e.to_string()))?;
        let header: Vec<String> = rdr
            .headers()
            .map_err(|e| err(e.to_string()))?
            .iter()
            .map(str::to_string)
            .collect();
        if header.first().map(String::as_str) != Some("time") {
            return Err(err(format!(
                "row 1, column 1: the first column must be \"time\", not {:?}",
                header.first().map(String::as_str).unwrap_or("")
            )));
        }
        let names: Vec<String> = header[1..].to_vec();
        for (j, n) in names.iter().enumerate() {
            if n.is_empty() {
                return Err(err(format!(
                    "row 1, column {}: an empty column name",
                    j + 2
                )));
            }
            if names[..j].contains(n) {
                return Err(err(format!(
                    "row 1, column {} ({n}): the name repeats",
                    j + 2
                )));
            }
        }
        let mut times = Vec::new();
        let mut columns = vec![Column::new(); names.len()];
        for (i, rec) in rdr.records().enumerate() {
            let row = i + 2;
            let rec = rec.map_err(|e| err(format!("row {row}: {e}")))?;
            for (j, s) in rec.iter().enumerate() {
                let col = if j == 0 {
                    "time"
                } else {
                    names[j - 1].as_str()
                };
                let c = cell(s).ok_or_else(|| {
                    err(format!(
                        "row {row}, column {} ({col}): {s:?} is not a number",
                        j + 1
                    ))
                })?;
                if j > 0 {
                    columns[j - 1].push(c);
                    continue;
                }
                let t = c.0;
                if let Some(&prev) = times.last() {
                    if t < prev {
                        return Err(err(format!(
                            "row {row}, column 1 (time): {t} is before the previous row's {prev}"
                        )));
                    }
                }
                times.push(t);
            }
        }
        if times.is_empty() {
            return Err(err("no rows".into()));
        }
        Ok(InputFile {
            path: path.to_path_buf(),
            names,
            times,
            columns,
        })
    }

    /// The table from memory, for callers with no CSV file: `names` of the inputs (as the
    /// file's header after `time`), the `times` of the rows and one column of values per
    /// name, each as long as `times` (integer columns exact, as integer text in a file).
    /// Checked as [`InputFile::read`] checks a file: at least one row, finite numbers only
    /// (Booleans as 0 and 1), times not decreasing, names neither empty nor repeated. Errors
    /// (and later the binding's) call the table `<input>`.
    pub fn from_columns(
        names: Vec<String>,
        times: Vec<f64>,
        columns: Vec<Cells>,
    ) -> Result<InputFile> {
        let err = |msg: String| Error::system(format!("<input>: {msg}"));
        if columns.len() != names.len() {
            return Err(err(format!(
                "{} names but {} columns of values",
                names.len(),
                columns.len()
            )));
        }
        for (j, n) in names.iter().enumerate() {
            if n.is_empty() {
                return Err(err(format!("column {}: an empty column name", j + 2)));
            }
            if names[..j].contains(n) {
                return Err(err(format!("column {} ({n}): the name repeats", j + 2)));
            }
        }
        if times.is_empty() {
            return Err(err("no rows".into()));
        }
        for (i, w) in times.windows(2).enumerate() {
            if w[1] < w[0] {
                return Err(err(format!(
                    "row {}, column 1 (time): {} is before the previous row's {}",
                    i + 3,
                    w[1],
                    w[0]
                )));
            }
        }
        if let Some(i) = times.iter().position(|t| !t.is_finite()) {
            return Err(err(format!(
                "row {}, column 1 (time): {} is not a number",
                i + 2,
                times[i]
            )));
        }
        let columns: Vec<Column> = columns.into_iter().map(Column::from_cells).collect();
        for (j, c) in columns.iter().enumerate() {
            if c.reals.len() != times.len() {
                return Err(err(format!(
                    "column {} ({}): {} values for {} times",
                    j + 2,
                    names[j],
                    c.reals.len(),
                    times.len()
                )));
            }
            if let Some(i) = c.reals.iter().position(|v| !v.is_finite()) {
                return Err(err(format!(
                    "row {}, column {} ({}): {} is not a number",
                    i + 2,
                    j + 2,
                    names[j],
                    c.reals[i]
                )));
            }
        }
        Ok(InputFile {
            path: PathBuf::from("<input>"),
            names,
            times,
            columns,
        })
    }

    /// Index of the last row whose time is at or before `t` (0 before the first row).
    fn row_at(&self, t: f64, from: usize) -> usize {
        let mut k = from.min(self.times.len() - 1);
        while k + 1 < self.times.len() && self.times[k + 1] <= t {
            k += 1;
        }
        k
    }

    /// The value of column `j` for an input of type `ty` at `t` (`k`: [`InputFile::row_at`]).
    fn value(&self, j: usize, ty: VarType, t: f64, k: usize) -> Value {
        let c = &self.columns[j];
        // [`InputFile::check`] made sure the integers are there; the fallback is never taken.
        let int = || c.ints.as_ref().map_or(c.reals[k] as i128, |ints| ints[k]);
        match ty {
            VarType::Integer => return Value::Integer(int()),
            VarType::Boolean | VarType::String => return Value::Boolean(int() != 0),
            VarType::Real => {}
        }
        let v = c.reals[k];
        if t <= self.times[0] || k + 1 >= self.times.len() {
            return Value::Real(v);
        }
        let (t0, t1) = (self.times[k], self.times[k + 1]);
        let w = (t - t0) / (t1 - t0);
        Value::Real(v + w * (c.reals[k + 1] - v))
    }

    fn at(&self, j: usize, msg: impl std::fmt::Display) -> Error {
        Error::system(format!(
            "{}: row 1, column {} ({}): {msg}",
            self.path.display(),
            j + 2,
            self.names[j]
        ))
    }

    /// Column `j` holds values of type `ty`: integers for an Integer (the variable's own range
    /// is checked when it is set), 0 and 1 for a Boolean; never for a String.
    fn check(&self, j: usize, ty: VarType) -> Result<()> {
        let ints = &self.columns[j].ints;
        match ty {
            VarType::String => Err(self.at(j, "a String input cannot be given as a number")),
            VarType::Boolean => match ints {
                Ok(v) => match v.iter().position(|&i| i != 0 && i != 1) {
                    Some(r) => Err(self.at(
                        j,
                        format!("row {}: not a Boolean (0, 1, true, false)", r + 2),
                    )),
                    None => Ok(()),
                },
                Err(r) => Err(self.at(
                    j,
                    format!("row {}: not a Boolean (0, 1, true, false)", r + 2),
                )),
            },
            VarType::Integer => match ints {
                Ok(_) => Ok(()),
                Err(r) => Err(self.at(j, format!("row {}: not an Integer", r + 2))),
            },
            VarType::Real => Ok(()),
        }
    }

    /// Checks every column against the builder's variables (an unconnected input of type Real,
    /// Integer or Boolean, with values of its type) and gives the builder the values at `t` as
    /// start values, set in Initialization Mode.
    pub fn set_start_values(&self, b: &mut SystemBuilder, t: f64) -> Result<()> {
        let k = self.row_at(t, 0);
        for (j, name) in self.names.iter().enumerate() {
            let v = b.variable(name).map_err(|e| self.at(j, e))?;
            if v.causality != Causality::Input {
                return Err(self.at(j, "not an input"));
            }
            self.check(j, v.ty)?;
            // The row's own value (a Real is not interpolated here: the first row is the
            // start time's in fmpy's tables).
            let value = match self.value(j, v.ty, t, k) {
                Value::Real(_) => Value::Real(self.columns[j].reals[k]),
                exact => exact,
            };
            // An empty component: the builder resolves `component.variable` itself.
            b.set("", name, value);
        }
        Ok(())
    }

    /// Binds the columns to a built system's inputs; a connected one is an error.
    pub fn bind(self, sys: &System) -> Result<InputTable> {
        let mut cols = Vec::with_capacity(self.names.len());
        for (j, name) in self.names.iter().enumerate() {
            let (r, v) = sys.variable(name).map_err(|e| self.at(j, e))?;
            if sys.is_connected_input(r) {
                return Err(self.at(j, "a connected input (its value comes from the connection)"));
            }
            self.check(j, v.ty)?;
            cols.push((r, v.ty));
        }
        Ok(InputTable {
            file: self,
            cols,
            cursor: 0,
        })
    }
}

/// An input file bound to a system: sets every column's value before each step.
#[derive(Debug)]
pub struct InputTable {
    file: InputFile,
    cols: Vec<(VarRef, VarType)>,
    cursor: usize,
}

impl Inputs for InputTable {
    fn apply(&mut self, sys: &mut System, t: f64) -> Result<()> {
        // Times only move forward within a run: the cursor never goes back.
        self.cursor = self.file.row_at(t, self.cursor);
        for (j, &(r, ty)) in self.cols.iter().enumerate() {
            let v = self.file.value(j, ty, t, self.cursor);
            sys.set(r, &v)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(text: &str) -> (tempfile::TempDir, Result<InputFile>) {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("in.csv");
        std::fs::write(&p, text).unwrap();
        let r = InputFile::read(&p);
        (dir, r)
    }

    #[test]
    fn interpolates_reals_and_holds_the_rest() {
        let (_d, f) = file("time,u,k\n0,0,1\n1,10,2\n1,20,3\n3,0,4\n");
        let f = f.unwrap();
        let at = |t: f64, ty| {
            let k = f.row_at(t, 0);
            f.value(if ty == VarType::Real { 0 } else { 1 }, ty, t, k)
        };
        let (r, i) = (Value::Real, Value::Integer);
        assert_eq!(at(-1.0, VarType::Real), r(0.0));
        assert_eq!(at(0.5, VarType::Real), r(5.0));
        assert_eq!(at(0.5, VarType::Integer), i(1));
        // A jump at t = 1: the later row counts from then on.
        assert_eq!(at(1.0, VarType::Real), r(20.0));
        assert_eq!(at(1.0, VarType::Integer), i(3));
        assert_eq!(at(2.0, VarType::Real), r(10.0));
        assert_eq!(at(2.9, VarType::Integer), i(3));
        assert_eq!(at(5.0, VarType::Real), r(0.0));
        assert_eq!(at(5.0, VarType::Integer), i(4));
        assert_eq!(at(5.0, VarType::Boolean), Value::Boolean(true));
    }

    #[test]
    fn bad_files_name_row_and_column() {
        let msg = |text: &str| file(text).1.unwrap_err().to_string();
        assert!(msg("t,u\n0,1\n").contains("row 1, column 1: the first column must be \"time\""));
        assert!(msg("time,u\n0,1\n1,x\n").contains("row 3, column 2 (u): \"x\" is not a number"));
        assert!(msg("time,u\n0,1\n2,1\n1,1\n")
            .contains("row 4, column 1 (time): 1 is before the previous row's 2"));
        assert!(msg("time,u,u\n0,1,1\n").contains("row 1, column 3 (u): the name repeats"));
        assert!(msg("time,u\n").contains("no rows"));
        assert!(msg("time,u\n0,1,2\n").contains("row 2"));
    }

    #[test]
    fn columns_from_memory_are_the_table_of_the_same_file() {
        let (_d, f) = file("time,u,k\n0,0,1\n1,10,2\n1,20,3\n3,0,4\n");
        let m = InputFile::from_columns(
            vec!["u".into(), "k".into()],
            vec![0.0, 1.0, 1.0, 3.0],
            vec![
                Cells::Reals(vec![0.0, 10.0, 20.0, 0.0]),
                Cells::Integers(vec![1, 2, 3, 4]),
            ],
        )
        .unwrap();
        let f = f.unwrap();
        assert_eq!(
            (&m.names, &m.times, &m.columns),
            (&f.names, &f.times, &f.columns)
        );
        let msg = |n: Vec<&str>, t: Vec<f64>, c: Vec<Vec<f64>>| {
            let c = c.into_iter().map(Cells::Reals).collect();
            InputFile::from_columns(n.into_iter().map(String::from).collect(), t, c)
                .unwrap_err()
                .to_string()
        };
        assert!(msg(vec!["u"], vec![0.0, 2.0, 1.0], vec![vec![1.0; 3]])
            .contains("row 4, column 1 (time): 1 is before the previous row's 2"));
        assert!(msg(vec!["u", "u"], vec![0.0], vec![vec![1.0], vec![1.0]])
            .contains("column 3 (u): the name repeats"));
        assert!(msg(vec!["u"], vec![], vec![vec![]]).contains("no rows"));
        assert!(msg(vec!["u"], vec![0.0, 1.0], vec![vec![1.0]]).contains("1 values for 2 times"));
        assert!(msg(vec!["u"], vec![0.0], vec![vec![f64::NAN]])
            .contains("row 2, column 2 (u): NaN is not a number"));
        assert!(msg(vec!["u"], vec![0.0], vec![]).contains("1 names but 0 columns"));
    }

    #[test]
    fn integer_cells_are_exact_beyond_two_to_the_53() {
        // 2^62 + 1 and UInt64's largest: f64 would round both to an even neighbour.
        let (_d, f) = file("time,k,u\n0,4611686018427387905,18446744073709551615\n1,2.0,1e3\n");
        let f = f.unwrap();
        assert_eq!(
            f.value(0, VarType::Integer, 0.0, 0),
            Value::Integer((1 << 62) + 1)
        );
        assert_eq!(
            f.value(1, VarType::Integer, 0.0, 0),
            Value::Integer(u64::MAX as i128)
        );
        assert_eq!(f.value(0, VarType::Integer, 1.0, 1), Value::Integer(2));
        assert_eq!(f.value(1, VarType::Integer, 1.0, 1), Value::Integer(1000));
        // A Real input of the same column takes the number.
        assert_eq!(
            f.value(0, VarType::Real, 0.0, 0),
            Value::Real(2f64.powi(62))
        );
        // A fraction, or a float beyond 2^53 that is not integer text, is no Integer.
        let (_d, g) = file("time,k\n0,1\n1,1.5\n2,1e300\n");
        let g = g.unwrap();
        assert_eq!(g.columns[0].ints, Err(1));
        assert!(g
            .check(0, VarType::Integer)
            .unwrap_err()
            .to_string()
            .contains("row 3: not an Integer"));
        assert!(g.check(0, VarType::Real).is_ok());
        let (_d, b) = file("time,b\n0,true\n1,2\n");
        assert!(b
            .unwrap()
            .check(0, VarType::Boolean)
            .unwrap_err()
            .to_string()
            .contains("row 3: not a Boolean"));
    }
}
