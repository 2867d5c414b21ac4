//! `master simulate --input FILE.csv`: input signals in fmpy's format. The first column is
//! `time`, the others name inputs (`variable` of one FMU, `component.variable` of an unconnected
//! input in a system). Real inputs are interpolated linearly between rows, Integer and Boolean
//! inputs hold the value of the last row at or before the time; before the first row the first
//! row's values hold, after the last row the last one's. Rows may repeat a time (a jump); the
//! later row then counts from that time on.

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
    /// `values[row][column]`.
    values: Vec<Vec<f64>>,
}

fn cell(s: &str) -> Option<f64> {
    match s.trim() {
        "true" | "True" | "TRUE" => Some(1.0),
        "false" | "False" | "FALSE" => Some(0.0),
        t => t.parse::<f64>().ok().filter(|x| x.is_finite()),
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
        let (mut times, mut values) = (Vec::new(), Vec::new());
        for (i, rec) in rdr.records().enumerate() {
            let row = i + 2;
            let rec = rec.map_err(|e| err(format!("row {row}: {e}")))?;
            let mut nums = Vec::with_capacity(rec.len());
            for (j, s) in rec.iter().enumerate() {
                let col = if j == 0 {
                    "time"
                } else {
                    names[j - 1].as_str()
                };
                nums.push(cell(s).ok_or_else(|| {
                    err(format!(
                        "row {row}, column {} ({col}): {s:?} is not a number",
                        j + 1
                    ))
                })?);
            }
            let t = nums[0];
            if let Some(&prev) = times.last() {
                if t < prev {
                    return Err(err(format!(
                        "row {row}, column 1 (time): {t} is before the previous row's {prev}"
                    )));
                }
            }
            times.push(t);
            values.push(nums[1..].to_vec());
        }
        if times.is_empty() {
            return Err(err("no rows".into()));
        }
        Ok(InputFile {
            path: path.to_path_buf(),
            names,
            times,
            values,
        })
    }

    /// The table from memory, for callers with no CSV file: `names` of the inputs (as the
    /// file's header after `time`), the `times` of the rows and one column of values per
    /// name, each as long as `times`. Checked as [`InputFile::read`] checks a file: at least
    /// one row, finite numbers only (Booleans as 0 and 1), times not decreasing, names neither
    /// empty nor repeated. Errors (and later the binding's) call the table `<input>`.
    pub fn from_columns(
        names: Vec<String>,
        times: Vec<f64>,
        columns: Vec<Vec<f64>>,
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
        for (j, c) in columns.iter().enumerate() {
            if c.len() != times.len() {
                return Err(err(format!(
                    "column {} ({}): {} values for {} times",
                    j + 2,
                    names[j],
                    c.len(),
                    times.len()
                )));
            }
            if let Some(i) = c.iter().position(|v| !v.is_finite()) {
                return Err(err(format!(
                    "row {}, column {} ({}): {} is not a number",
                    i + 2,
                    j + 2,
                    names[j],
                    c[i]
                )));
            }
        }
        let values = (0..times.len())
            .map(|i| columns.iter().map(|c| c[i]).collect())
            .collect();
        Ok(InputFile {
            path: PathBuf::from("<input>"),
            names,
            times,
            values,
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

    fn value(&self, j: usize, ty: VarType, t: f64, k: usize) -> f64 {
        let v = self.values[k][j];
        if ty != VarType::Real || t <= self.times[0] || k + 1 >= self.times.len() {
            return v;
        }
        let (t0, t1) = (self.times[k], self.times[k + 1]);
        let w = (t - t0) / (t1 - t0);
        v + w * (self.values[k + 1][j] - v)
    }

    fn at(&self, j: usize, msg: impl std::fmt::Display) -> Error {
        Error::system(format!(
            "{}: row 1, column {} ({}): {msg}",
            self.path.display(),
            j + 2,
            self.names[j]
        ))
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
            let bad_row = |ok: &dyn Fn(f64) -> bool| {
                self.values
                    .iter()
                    .position(|row| !ok(row[j]))
                    .map(|i| i + 2)
            };
            match v.ty {
                VarType::String => {
                    return Err(self.at(j, "a String input cannot be given as a number"))
                }
                VarType::Boolean => {
                    if let Some(r) = bad_row(&|x| x == 0.0 || x == 1.0) {
                        return Err(
                            self.at(j, format!("row {r}: not a Boolean (0, 1, true, false)"))
                        );
                    }
                }
                VarType::Integer => {
                    // Integers up to 2^53 are exact in the file's f64 values; the variable's own range is
                    // checked when it is set.
                    if let Some(r) = bad_row(&|x| x == x.trunc() && x.abs() <= 2f64.powi(53)) {
                        return Err(self.at(j, format!("row {r}: not an Integer")));
                    }
                }
                VarType::Real => {}
            }
            let x = self.values[k][j];
            let value = match v.ty {
                VarType::Real => Value::Real(x),
                VarType::Integer => Value::Integer(x as i128),
                _ => Value::Boolean(x != 0.0),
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
            let x = self.file.value(j, ty, t, self.cursor);
            let v = match ty {
                VarType::Real => Value::Real(x),
                VarType::Integer => Value::Integer(x as i128),
                _ => Value::Boolean(x != 0.0),
            };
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
        assert_eq!(at(-1.0, VarType::Real), 0.0);
        assert_eq!(at(0.5, VarType::Real), 5.0);
        assert_eq!(at(0.5, VarType::Integer), 1.0);
        // A jump at t = 1: the later row counts from then on.
        assert_eq!(at(1.0, VarType::Real), 20.0);
        assert_eq!(at(1.0, VarType::Integer), 3.0);
        assert_eq!(at(2.0, VarType::Real), 10.0);
        assert_eq!(at(2.9, VarType::Integer), 3.0);
        assert_eq!(at(5.0, VarType::Real), 0.0);
        assert_eq!(at(5.0, VarType::Integer), 4.0);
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
            vec![vec![0.0, 10.0, 20.0, 0.0], vec![1.0, 2.0, 3.0, 4.0]],
        )
        .unwrap();
        let f = f.unwrap();
        assert_eq!(
            (&m.names, &m.times, &m.values),
            (&f.names, &f.times, &f.values)
        );
        let msg = |n: Vec<&str>, t: Vec<f64>, c: Vec<Vec<f64>>| {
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
}
