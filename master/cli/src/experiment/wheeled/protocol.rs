//! The trial protocol: adaptation and learning, a snapshot at the end of learning, then each
//! task restored from it, recorded into its trace CSV; and what a trial produces.

use super::arena::Arena;
use super::options::WheeledOptions;
use super::setups::Setup;
use crate::experiment::trial;
use crate::layout;
use master::{CsvWriter, Error, Recorder, Result, System, Value};

pub use crate::layout::TASKS;

/// What one task of one trial produced.
#[derive(Clone, Debug)]
pub struct TaskResult {
    pub goals: f64,
    /// Plant pose and time right after the snapshot was restored: identical for all tasks.
    pub start: [f64; 4],
    pub mean_speed: f64,
    pub trace: Vec<(f64, f64)>,
}

/// One trial of one setup.
#[derive(Clone, Debug)]
pub struct TrialResult {
    pub setup: String,
    pub trial: usize,
    pub seed: u64,
    /// The plant's number of wheels (`plant.wheels`).
    pub wheels: usize,
    pub defect_wheel: i32,
    /// The arena the trial ran in.
    pub arena: Arena,
    pub tasks: Vec<TaskResult>,
}

/// The plant's variables recorded in every step, read back by name (through [`Recorded`]).
const X: &str = "plant.x";
const Y: &str = "plant.y";
const HEADING: &str = "plant.heading";
const SPEED: &str = "plant.speed";
const GOAL_INDEX: &str = "plant.goal_index";
const GOALS_REACHED: &str = "plant.goals_reached";
const COLLISION: &str = "plant.collision";
pub(super) const RECORD: [&str; 7] = [X, Y, HEADING, SPEED, GOAL_INDEX, GOALS_REACHED, COLLISION];

/// The handles of the recorded variables, looked up once per trial by name.
struct Recorded {
    x: master::VarRef,
    y: master::VarRef,
    heading: master::VarRef,
    speed: master::VarRef,
    goal_index: master::VarRef,
    goals_reached: master::VarRef,
    collision: master::VarRef,
}

impl Recorded {
    fn of(sys: &System) -> Result<Recorded> {
        Ok(Recorded {
            x: sys.var(X)?,
            y: sys.var(Y)?,
            heading: sys.var(HEADING)?,
            speed: sys.var(SPEED)?,
            goal_index: sys.var(GOAL_INDEX)?,
            goals_reached: sys.var(GOALS_REACHED)?,
            collision: sys.var(COLLISION)?,
        })
    }
}

/// The first columns of a task's trace CSV: time since the task started, then the pose, the
/// goal and the goals reached in this task (the replay's columns follow: `replay_columns`).
const TRACE_COLUMNS: [&str; 7] = [
    "x",
    "y",
    "heading",
    "speed",
    "goal_index",
    "goals",
    "collision",
];

/// The columns a replay needs beyond the plant's planar pose (docs/design.md §4.4, §4.5: what
/// p, q and the Q-learner did): the signed speed along the heading (a reversal is its sign
/// change), the motor command of each wheel, the body's height and orientation quaternion and
/// each wheel's rotation (`z`, `orientation[1..4]`, `wheel_angle[i]`), and, where the setup has the framework's postprocessing
/// (`post.p[1]` exists), p and q per wheel and the learner's state and action. Read with
/// [`System::get`] between steps, so recording them changes no number of the run.
fn replay_columns(sys: &System, wheels: usize) -> Result<(Vec<String>, Vec<master::VarRef>)> {
    let mut names = vec!["plant.forward_speed".to_string()];
    names.extend((1..=wheels).map(|i| format!("plant.motor[{i}]")));
    // The body's pose beyond x, y, heading and each wheel's rotation, where the plant has them.
    let pose = std::iter::once("plant.z".to_string())
        .chain((1..=4).map(|i| format!("plant.orientation[{i}]")))
        .chain((1..=wheels).map(|i| format!("plant.wheel_angle[{i}]")));
    names.extend(pose.filter(|n| sys.var(n).is_ok()));
    if sys.var("post.p[1]").is_ok() && sys.var("post.state").is_ok() {
        names.extend((1..=wheels).map(|i| format!("post.p[{i}]")));
        names.extend((1..=wheels).map(|i| format!("post.q[{i}]")));
        names.push("post.state".into());
        names.push("post.action".into());
    }
    let refs = names.iter().map(|n| sys.var(n)).collect::<Result<_>>()?;
    // Column names without the component of the plant: `forward_speed`, `motor[1]`, `p[1]`.
    let columns = names
        .iter()
        .map(|n| n.split_once('.').map_or(n.as_str(), |(_, v)| v).to_string())
        .collect();
    Ok((columns, refs))
}

/// A pose column's value rounded to what a replay can show (height and quaternion to 1e-5,
/// wheel angles to 0.01°), which keeps the trace within twice its size without them; other
/// columns as they are.
fn pose_rounded(column: &str, x: f64) -> f64 {
    let scale = if column == "z" || column.starts_with("orientation[") {
        1e5
    } else if column.starts_with("wheel_angle[") {
        1e2
    } else {
        return x;
    };
    (x * scale).round() / scale
}

/// A variable's value as f64 (NaN for a String).
fn number(sys: &mut System, r: master::VarRef) -> Result<f64> {
    Ok(match sys.get(r)? {
        Value::Real(x) => x,
        Value::Integer(x) => x as f64,
        Value::Boolean(b) => b as i32 as f64,
        Value::String(_) => f64::NAN,
    })
}

/// Adaptation and learning, a snapshot, then each task from it with its trace CSV.
pub(super) fn run_trial(
    mut sys: System,
    setup: &Setup,
    trial: usize,
    o: &WheeledOptions,
) -> Result<TrialResult> {
    // Every wheel is the defective one in as many trials as any other: 1 + trial % wheels,
    // with the plant's count of wheels.
    let wheels = sys.real("plant.wheels")? as usize;
    if wheels == 0 {
        return Err(Error::system("the plant has no wheels (plant.wheels = 0)"));
    }
    let defect_wheel = 1 + (trial % wheels) as i32;
    let arena = Arena::read(&mut sys)?;
    let h = sys.step_size();
    let r = Recorded::of(&sys)?;
    let value = |sys: &System, v: master::VarRef| sys.buffered(v).unwrap_or(f64::NAN);
    trial::steps(&mut sys, ((o.adapt + o.learn) / h).round() as u64)?;
    let snapshot = sys.save_state()?;
    let task_steps = (o.task / h).round() as u64;
    let (extra_columns, extra) = replay_columns(&sys, wheels)?;
    let mut columns: Vec<String> = TRACE_COLUMNS.iter().map(|c| c.to_string()).collect();
    columns.extend(extra_columns.iter().cloned());
    let mut row = Vec::with_capacity(columns.len());
    let mut tasks = Vec::with_capacity(TASKS.len());
    for task in TASKS {
        sys.restore_state(&snapshot)?;
        sys.set_value("plant.goal_timeout", Value::Real(0.0))?;
        sys.set_value("plant.obstacles", Value::Boolean(task == "obstacle"))?;
        sys.set_value(
            "plant.defect_wheel",
            Value::Integer(if task == "defective" {
                defect_wheel.into()
            } else {
                0
            }),
        )?;
        let start = [
            value(&sys, r.x),
            value(&sys, r.y),
            value(&sys, r.heading),
            sys.time(),
        ];
        let g0 = value(&sys, r.goals_reached);
        let path = layout::wheeled_trace(&o.common.out, &setup.name, trial, task);
        let mut csv = CsvWriter::create(&path)?;
        csv.start(&columns)?;
        let mut trace = Vec::with_capacity((task_steps / o.trace_every + 2) as usize);
        let mut speed_sum = 0.0;
        for k in 0..=task_steps {
            if k > 0 {
                trial::step(&mut sys)?;
                speed_sum += value(&sys, r.speed).abs();
            }
            if k % o.trace_every == 0 || k == task_steps {
                let (x, y) = (value(&sys, r.x), value(&sys, r.y));
                trace.push((x, y));
                // In the order of TRACE_COLUMNS, then the replay's columns.
                row.clear();
                row.extend([
                    x,
                    y,
                    value(&sys, r.heading),
                    value(&sys, r.speed),
                    value(&sys, r.goal_index),
                    value(&sys, r.goals_reached) - g0,
                    value(&sys, r.collision),
                ]);
                for (&v, name) in extra.iter().zip(&extra_columns) {
                    row.push(pose_rounded(name, number(&mut sys, v)?));
                }
                csv.row(sys.time() - start[3], &row)?;
            }
        }
        csv.finish()?;
        tasks.push(TaskResult {
            goals: value(&sys, r.goals_reached) - g0,
            start,
            mean_speed: speed_sum / task_steps.max(1) as f64,
            trace,
        });
    }
    Ok(TrialResult {
        setup: setup.name.clone(),
        trial,
        seed: o.common.seed + trial as u64,
        wheels,
        defect_wheel,
        arena,
        tasks,
    })
}
