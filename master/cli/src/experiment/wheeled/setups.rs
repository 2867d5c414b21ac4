//! The setups of the wheeled experiment: which packaged system each runs and what it sets.

use master::{Error, Result, Value};

/// Every setup this experiment knows; the first three are the default.
pub const SETUPS: [&str; 5] = [
    "framework",
    "direct",
    "primitives",
    "qlearning_primitives",
    "qlearning_motor",
];

pub(super) struct Setup {
    pub(super) name: String,
    pub(super) system: &'static str,
    pub(super) framework: bool,
    pub(super) settings: Vec<(&'static str, &'static str, Value)>,
}

pub(super) fn setup(name: &str) -> Result<Setup> {
    let s = |v: &str| Value::String(v.to_string());
    let (system, framework, settings) = match name {
        "framework" => ("wheeled_framework", true, vec![]),
        "direct" => ("wheeled_direct", false, vec![]),
        "primitives" => ("wheeled_primitives", true, vec![]),
        "qlearning_primitives" => (
            "wheeled_framework",
            true,
            vec![("post", "mode", s("qlearning_primitives"))],
        ),
        "qlearning_motor" => (
            "wheeled_framework",
            true,
            vec![("post", "mode", s("qlearning_motor"))],
        ),
        other => {
            return Err(Error::system(format!(
                "unknown setup \"{other}\" (one of {})",
                SETUPS.join(", ")
            )))
        }
    };
    Ok(Setup {
        name: name.to_string(),
        system,
        framework,
        settings,
    })
}

/// The packaged system a setup runs (`wheeled_framework`, ...).
pub fn system_of(name: &str) -> Result<&'static str> {
    setup(name).map(|s| s.system)
}

/// Parses the `--setups` list (`all` = every setup).
pub fn parse_setups(s: &str) -> Result<Vec<String>> {
    if s == "all" {
        return Ok(SETUPS.iter().map(|s| s.to_string()).collect());
    }
    let v: Vec<String> = s
        .split(',')
        .map(|x| x.trim().to_string())
        .filter(|x| !x.is_empty())
        .collect();
    for name in &v {
        setup(name)?;
    }
    Ok(v)
}
