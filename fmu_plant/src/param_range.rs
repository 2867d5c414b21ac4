//! The range check both plants' parameter validation uses (ranges in `wheeled::limits` and
//! `hand::limits`).

/// `Ok` if `v` lies in `range` (both ends included, or the lower one excluded with
/// `open_low`; NaN never does), else a message naming the parameter, its value and the range
/// (`unit` appended, e.g. `" s"`).
pub(crate) fn check_range(
    name: &str,
    v: f64,
    range: (f64, f64),
    open_low: bool,
    unit: &str,
) -> Result<(), String> {
    let low_ok = if open_low { v > range.0 } else { v >= range.0 };
    if low_ok && v <= range.1 {
        Ok(())
    } else {
        let open = if open_low { "(" } else { "[" };
        Err(format!(
            "parameter {name} = {v} is invalid: must be in {open}{}, {}]{unit}",
            range.0, range.1
        ))
    }
}
