//! The arena a trial ran in, read from the plant's variables (serde gives its form in the
//! trial records).

use master::{Error, Result, System, Value};

/// The arena a trial ran in, as the plant's own variables gave it after initialization (its
/// parameters as the start values, the system's bindings and `--set` made them, and the
/// calculated parameters it derives from them): what the trajectory figure draws.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Arena {
    /// Inner side of the square arena.
    pub arena_size: f64,
    /// Side of the centred square whose corners are the goals.
    pub goal_square: f64,
    pub goal_radius: f64,
    /// Side of the square obstacle boxes.
    pub obstacle_size: f64,
    /// Shift of the boxes from the goal square's side midpoints towards the centre.
    pub obstacle_offset: f64,
    /// The goal centres in the plant's order (`plant.goal_x[i]`, `plant.goal_y[i]`).
    pub goals: Vec<(f64, f64)>,
    /// The obstacle boxes (centre x, centre y, half x, half y) from `plant.obstacle_x[i]`,
    /// `obstacle_y[i]`, `obstacle_size_x[i]`, `obstacle_size_y[i]`.
    pub obstacle_boxes: Vec<(f64, f64, f64, f64)>,
    /// The robot's body: length, width, height (`plant.body_length`, `body_width`,
    /// `body_height`).
    pub body: (f64, f64, f64),
    /// `plant.wheel_radius`.
    pub wheel_radius: f64,
    /// The wheel centres in the body frame (forward, left, up) from `plant.wheel_x/y/z[i]`.
    pub wheel_offsets: Vec<(f64, f64, f64)>,
}

impl Arena {
    /// The plant's parameters of the arena, in the order of the fields.
    const VARIABLES: [&'static str; 5] = [
        "arena_size",
        "goal_square",
        "goal_radius",
        "obstacle_size",
        "obstacle_offset",
    ];

    /// Reads the arena from the plant of a built (initialized) system.
    pub fn read(sys: &mut System) -> Result<Arena> {
        let mut v = [0.0; 5];
        for (x, name) in v.iter_mut().zip(Self::VARIABLES) {
            *x = sys.real(&format!("plant.{name}"))?;
        }
        // As many goals and boxes as the plant declares (`goal_x[1]`, `goal_x[2]`, ...).
        let mut goals = Vec::new();
        for i in 1.. {
            let Ok(x) = sys.var(&format!("plant.goal_x[{i}]")) else {
                break;
            };
            let y = sys.var(&format!("plant.goal_y[{i}]"))?;
            goals.push((real(sys, x)?, real(sys, y)?));
        }
        let mut obstacle_boxes = Vec::new();
        for i in 1.. {
            let Ok(x) = sys.var(&format!("plant.obstacle_x[{i}]")) else {
                break;
            };
            let y = sys.var(&format!("plant.obstacle_y[{i}]"))?;
            let sx = sys.var(&format!("plant.obstacle_size_x[{i}]"))?;
            let sy = sys.var(&format!("plant.obstacle_size_y[{i}]"))?;
            obstacle_boxes.push((
                real(sys, x)?,
                real(sys, y)?,
                real(sys, sx)? / 2.0,
                real(sys, sy)? / 2.0,
            ));
        }
        let mut wheel_offsets = Vec::new();
        for i in 1.. {
            let Ok(x) = sys.var(&format!("plant.wheel_x[{i}]")) else {
                break;
            };
            let y = sys.var(&format!("plant.wheel_y[{i}]"))?;
            let z = sys.var(&format!("plant.wheel_z[{i}]"))?;
            wheel_offsets.push((real(sys, x)?, real(sys, y)?, real(sys, z)?));
        }
        let body = (
            sys.real("plant.body_length")?,
            sys.real("plant.body_width")?,
            sys.real("plant.body_height")?,
        );
        Ok(Arena {
            body,
            wheel_radius: sys.real("plant.wheel_radius")?,
            wheel_offsets,
            arena_size: v[0],
            goal_square: v[1],
            goal_radius: v[2],
            obstacle_size: v[3],
            obstacle_offset: v[4],
            goals,
            obstacle_boxes,
        })
    }
}

/// A Real (or Integer) variable's value as f64.
fn real(sys: &mut System, r: master::VarRef) -> Result<f64> {
    match sys.get(r)? {
        Value::Real(x) => Ok(x),
        Value::Integer(x) => Ok(x as f64),
        Value::Boolean(b) => Ok(b as i32 as f64),
        Value::String(_) => Err(Error::system("a String where a number was expected")),
    }
}
