//! Python values ↔ FMI values, by the variable's type (as fmpy converts start values).

use master::{Value, VarType};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyFloat, PyInt, PyString};
use pyo3::IntoPyObjectExt;

/// `value` as a value of type `ty` for the variable `name`: a Real takes any number, an Integer an
/// int (or a float with an integral value), a Boolean a bool (or 0 / 1), a String a str.
/// Anything else is a `TypeError` naming the variable.
pub fn to_value(name: &str, ty: VarType, value: &Bound<'_, PyAny>) -> PyResult<Value> {
    let wrong = |what: &str| {
        PyTypeError::new_err(format!(
            "{name} is a {} variable: expected {what}, got {}",
            ty.name(),
            value
                .get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_else(|_| "?".into())
        ))
    };
    let is_number = value.is_instance_of::<PyFloat>() || value.is_instance_of::<PyInt>();
    Ok(match ty {
        VarType::Real => {
            // numpy scalars convert through __float__; strings do not.
            if value.is_instance_of::<PyString>() {
                return Err(wrong("a number"));
            }
            Value::Real(value.extract::<f64>().map_err(|_| wrong("a number"))?)
        }
        VarType::Integer => {
            if value.is_instance_of::<PyBool>() || value.is_instance_of::<PyString>() {
                return Err(wrong("an int"));
            }
            if let Ok(i) = value.extract::<i64>() {
                let i = i32::try_from(i).map_err(|_| {
                    PyValueError::new_err(format!("{name}: {i} does not fit a 32-bit Integer"))
                })?;
                Value::Integer(i)
            } else {
                let x: f64 = value.extract().map_err(|_| wrong("an int"))?;
                if x.fract() != 0.0 || !(i32::MIN as f64..=i32::MAX as f64).contains(&x) {
                    return Err(PyValueError::new_err(format!(
                        "{name}: {x} is not a 32-bit integer value"
                    )));
                }
                Value::Integer(x as i32)
            }
        }
        VarType::Boolean => {
            if let Ok(b) = value.cast::<PyBool>() {
                Value::Boolean(b.is_true())
            } else if is_number || value.extract::<i64>().is_ok() {
                match value.extract::<f64>().map_err(|_| wrong("a bool"))? {
                    0.0 => Value::Boolean(false),
                    1.0 => Value::Boolean(true),
                    x => {
                        return Err(PyValueError::new_err(format!(
                            "{name}: {x} is not a Boolean value (use True, False, 0 or 1)"
                        )))
                    }
                }
            } else {
                return Err(wrong("a bool"));
            }
        }
        VarType::String => Value::String(value.extract::<String>().map_err(|_| wrong("a str"))?),
    })
}

/// An FMI value as the Python object fmpy would give: float, int, bool or str.
pub fn from_value(py: Python<'_>, v: Value) -> PyResult<Py<PyAny>> {
    match v {
        Value::Real(x) => x.into_py_any(py),
        Value::Integer(i) => i.into_py_any(py),
        Value::Boolean(b) => b.into_py_any(py),
        Value::String(s) => s.into_py_any(py),
    }
}

/// The dtype letter the Python side uses for a recorded column: `d` float64 (Real), `i` int32
/// (Integer, Enumeration), `?` bool (Boolean), as fmpy's recorder types them.
pub fn dtype_code(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "d",
        VarType::Integer => "i",
        VarType::Boolean => "?",
        VarType::String => "O",
    }
}
