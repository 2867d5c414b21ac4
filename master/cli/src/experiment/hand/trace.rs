//! A placement trial's trace CSV and, beside it, the segments' pose CSV: what the hand replay
//! draws.

use super::protocol::{DROPPED, PLACED, PRESENT};
use crate::layout;
use master::{CsvWriter, Recorder, Result, System, Value};
use std::path::Path;

/// A placement trial's trace: one row every this many steps, and one at every step where the
/// ball entered or left the hand, was dropped or was placed (so the replay's events are at the
/// steps they happened in).
pub(super) const TRACE_EVERY: u64 = 5;

/// The plant's pose outputs of the segments (`segment_x[1..15]`, ...), recorded at every
/// [`POSE_EVERY`]-th row of a placement trace into its pose CSV.
const POSE: [&str; 7] = [
    "segment_x",
    "segment_y",
    "segment_z",
    "segment_qw",
    "segment_qx",
    "segment_qy",
    "segment_qz",
];

/// Every how many rows of a placement trace the segments' poses are recorded (1: every row): at
/// every 2nd row (about 1 s) the two CSVs are within twice the trace's size without the poses
/// (at every row 2.7 times).
const POSE_EVERY: u64 = 2;

/// The plant's variables of the ball whose changes are events (a row at each step they change),
/// as many of them as the plant has.
const EVENTS: [&str; 5] = [
    PRESENT,
    DROPPED,
    PLACED,
    "plant.objects_lost",
    "plant.object_in_play",
];

/// The trace CSV of a placement trial (`trials/placement_<setup>_trial<NN>.csv`): the plant's
/// joint angles, `object_present`, `objects_dropped`, `objects_placed`, `objects_lost`,
/// `object_in_play`, the ball's centre `object_x/y/z`, and where the setup has the framework,
/// the schedule's p and q (`post.p[1]`, `post.q[1]`: the schedule gives every channel the same,
/// docs/design.md §4.6); and beside it the segments' poses at every [`POSE_EVERY`]-th row
/// ([`layout::placement_poses`]; to 1e-3, a thousandth of the palm's half width, below a pixel). What
/// the hand replay draws.
pub(super) struct Trace {
    pub(super) csv: CsvWriter,
    pub(super) poses: CsvWriter,
    refs: Vec<master::VarRef>,
    /// Indices in `refs` of the variables of [`EVENTS`] the plant has.
    events: Vec<usize>,
    last: Vec<f64>,
    last_time: f64,
    row: Vec<f64>,
    /// Index in `refs` of the first pose column.
    pose_start: usize,
    /// Rows written so far.
    rows: u64,
}

impl Trace {
    pub(super) fn start(sys: &System, out: &Path, setup: &str, trial: usize) -> Result<Trace> {
        let mut names: Vec<String> = (1..)
            .map(|i| format!("plant.angle[{i}]"))
            .take_while(|n| sys.var(n).is_ok())
            .collect();
        let mut events = Vec::new();
        for e in EVENTS {
            if sys.var(e).is_ok() {
                events.push(names.len());
                names.push(e.to_string());
            }
        }
        for c in ["plant.object_x", "plant.object_y", "plant.object_z"] {
            if sys.var(c).is_ok() {
                names.push(c.to_string());
            }
        }
        if sys.var("post.p[1]").is_ok() {
            names.extend(["post.p[1]".to_string(), "post.q[1]".to_string()]);
        }
        // The segments' poses last, as many as the plant has.
        let pose_start = names.len();
        for c in POSE {
            names.extend(
                (1..)
                    .map(|i| format!("plant.{c}[{i}]"))
                    .take_while(|n| sys.var(n).is_ok()),
            );
        }
        let refs = names
            .iter()
            .map(|n| sys.var(n))
            .collect::<Result<Vec<_>>>()?;
        let columns: Vec<String> = names
            .iter()
            .map(|n| match n.as_str() {
                "post.p[1]" => "p".to_string(),
                "post.q[1]" => "q".to_string(),
                n => n.split_once('.').map_or(n, |(_, v)| v).to_string(),
            })
            .collect();
        let path = layout::placement_trace(out, setup, trial);
        let mut csv = CsvWriter::create(&path)?;
        csv.start(&columns[..pose_start])?;
        let mut poses = CsvWriter::create(&layout::placement_poses(out, setup, trial))?;
        poses.start(&columns[pose_start..])?;
        Ok(Trace {
            csv,
            poses,
            row: Vec::with_capacity(refs.len()),
            refs,
            last: vec![f64::NAN; events.len()],
            events,
            pose_start,
            rows: 0,
            last_time: f64::NAN,
        })
    }

    /// Writes the row of now if `due` or if an event happened since the last row (never a
    /// time twice).
    pub(super) fn row(&mut self, sys: &mut System, due: bool) -> Result<()> {
        if sys.time() == self.last_time {
            return Ok(());
        }
        self.row.clear();
        for &r in &self.refs {
            self.row.push(match sys.get(r)? {
                Value::Real(x) => x,
                Value::Integer(x) => x as f64,
                Value::Boolean(b) => b as i32 as f64,
                Value::String(_) => f64::NAN,
            });
        }
        let changed = self
            .events
            .iter()
            .zip(&self.last)
            .any(|(&j, &was)| self.row[j] != was);
        if due || changed {
            for (last, &j) in self.last.iter_mut().zip(&self.events) {
                *last = self.row[j];
            }
            self.last_time = sys.time();
            let (trace, poses) = self.row.split_at_mut(self.pose_start);
            self.csv.row(sys.time(), trace)?;
            if self.rows.is_multiple_of(POSE_EVERY) {
                for x in poses.iter_mut() {
                    *x = (*x * 1e3).round() / 1e3;
                }
                self.poses.row(sys.time(), poses)?;
            }
            self.rows += 1;
        }
        Ok(())
    }
}
