//! One placement trial (settle, drops, the place window) and one transparency run (the
//! model entry around the moment the framework is switched on).

use super::options::{model_entry, HandOptions};
use super::records::{PlacementResult, TransparencyRecord, TransparencyResult};
use super::trace::{Trace, TRACE_EVERY};
use crate::experiment::report::Stat;
use crate::experiment::{parts, trial};
use crate::layout;
use master::{Recorder, Result, System, Value};

/// The plant's variables recorded in every step, read back by name.
pub(super) const DROPPED: &str = "plant.objects_dropped";
pub(super) const PLACED: &str = "plant.objects_placed";
pub(super) const PRESENT: &str = "plant.object_present";
pub(super) const RECORD: [&str; 3] = [DROPPED, PLACED, PRESENT];

/// The plant's variables of the hand's geometry (arrays as many as the plant has), carried
/// into the placement record for the replay.
const GEOMETRY: [&str; 13] = [
    "palm_size_x",
    "palm_size_y",
    "palm_size_z",
    "digit_base_x",
    "digit_base_y",
    "digit_base_z",
    "digit_axis_x",
    "digit_axis_y",
    "digit_axis_z",
    "segment_length",
    "segment_radius",
    "joint_range",
    "ball_radius",
];

/// The geometry of [`GEOMETRY`] from the plant of `sys`.
fn geometry(sys: &mut System) -> Result<std::collections::BTreeMap<String, f64>> {
    let mut out = std::collections::BTreeMap::new();
    for g in GEOMETRY {
        let scalar = format!("plant.{g}");
        let names: Vec<String> = if sys.var(&scalar).is_ok() {
            vec![scalar]
        } else {
            (1..)
                .map(|i| format!("plant.{g}[{i}]"))
                .take_while(|n| sys.var(n).is_ok())
                .collect()
        };
        for n in names {
            let v = sys.real(&n)?;
            out.insert(n["plant.".len()..].to_string(), v);
        }
    }
    Ok(out)
}

pub(super) fn seed_of(o: &HandOptions, trial: usize) -> Value {
    Value::Integer(trial::seed_of(o.common.seed, trial).into())
}

/// Settles, then drops the objects one after the other until the last one's place window is
/// over; the placement constants are the plant's own.
pub(super) fn placement(
    mut sys: System,
    setup: &str,
    trial: usize,
    o: &HandOptions,
) -> Result<PlacementResult> {
    let dropped = sys.var(DROPPED)?;
    let placed = sys.var(PLACED)?;
    let h = sys.step_size();
    let window = sys.real("plant.place_window")?;
    let hold = sys.real("plant.hold_time")?;
    let delay = sys.real("plant.drop_delay")?;
    // Upper bound: every ball held for the whole hold time; normally it ends much earlier.
    let t_max = o.settle + o.objects as f64 * (delay + hold + window + 1.0) + 10.0;
    let geometry = geometry(&mut sys)?;
    let mut trace = Trace::start(&sys, &o.common.out, setup, trial)?;
    trace.row(&mut sys, true)?;
    let mut last_drop_time = f64::NAN;
    let mut n_dropped = 0.0;
    let mut k: u64 = 0;
    while sys.time() < t_max {
        trial::step(&mut sys)?;
        k += 1;
        trace.row(&mut sys, k.is_multiple_of(TRACE_EVERY))?;
        let d = sys.buffered(dropped).unwrap_or(0.0);
        if d > n_dropped {
            n_dropped = d;
            last_drop_time = sys.time();
        }
        if n_dropped as usize >= o.objects && sys.time() > last_drop_time + window + h {
            break;
        }
    }
    trace.row(&mut sys, true)?;
    trace.csv.finish()?;
    trace.poses.finish()?;
    let p = PlacementResult {
        setup: setup.to_string(),
        trial,
        dropped: n_dropped,
        placed: sys.buffered(placed).unwrap_or(0.0),
        geometry,
    };
    parts::write_json(&layout::placement_record(&o.common.out, setup, trial), &p)?;
    Ok(p)
}

/// The controller's model entry through the settling time and the two windows around the
/// moment the framework is switched on.
pub(super) fn transparency(
    mut sys: System,
    trial: usize,
    o: &HandOptions,
) -> Result<TransparencyResult> {
    let on = o.settle + o.window;
    let a = sys.var(&model_entry(o))?;
    let h = sys.step_size();
    let settle_steps = (o.settle / h).round() as u64;
    let window_steps = (o.window / h).round() as u64;
    trial::steps(&mut sys, settle_steps)?;
    let mut series = Vec::with_capacity(2 * window_steps as usize);
    for _ in 0..2 * window_steps {
        trial::step(&mut sys)?;
        let v = match sys.get(a)? {
            Value::Real(x) => x,
            _ => f64::NAN,
        };
        series.push((sys.time(), v));
    }
    let (before, after): (Vec<f64>, Vec<f64>) = {
        let b: Vec<f64> = series
            .iter()
            .filter(|p| p.0 <= on + 1e-9)
            .map(|p| p.1)
            .collect();
        let a: Vec<f64> = series
            .iter()
            .filter(|p| p.0 > on + 1e-9)
            .map(|p| p.1)
            .collect();
        (b, a)
    };
    let sb = Stat::of(&before);
    let sa = Stat::of(&after);
    let t = TransparencyResult {
        trial,
        before: (sb.mean, sb.std),
        after: (sa.mean, sa.std),
        series,
    };
    let record = TransparencyRecord {
        trial,
        before: t.before,
        after: t.after,
    };
    parts::write_json(&layout::transparency_record(&o.common.out, trial), &record)?;
    Ok(t)
}
