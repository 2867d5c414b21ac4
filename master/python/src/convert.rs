//! Python values ↔ FMI values, by the variable's type (as fmpy converts start values).

use master::{Fmi3Type, ScalarVariable, Value, VarType};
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
            // Any Python int: the variable's type checks its range when it is set.
            if let Ok(i) = value.extract::<i128>() {
                Value::Integer(i)
            } else {
                let x: f64 = value.extract().map_err(|_| wrong("an int"))?;
                if x.fract() != 0.0 || x.abs() > 2f64.powi(53) {
                    return Err(PyValueError::new_err(format!(
                        "{name}: {x} is not an integer value (a float is exact up to 2**53)"
                    )));
                }
                Value::Integer(x as i128)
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

/// The dtype code the Python side uses for a recorded column, numpy's name of the type of
/// [`ScalarVariable::record_type`] (fmpy's recorder's types): `f` float32, `d` float64, `i1`
/// `u1` `i2` `u2` `i` (int32) `u4` `i8` `u8`, `?` bool.
pub fn dtype_code(v: &ScalarVariable) -> &'static str {
    match v.record_type() {
        Fmi3Type::Float32 => "f",
        Fmi3Type::Int8 => "i1",
        Fmi3Type::UInt8 => "u1",
        Fmi3Type::Int16 => "i2",
        Fmi3Type::UInt16 => "u2",
        Fmi3Type::Int32 => "i",
        Fmi3Type::UInt32 => "u4",
        Fmi3Type::Int64 => "i8",
        Fmi3Type::UInt64 => "u8",
        Fmi3Type::Boolean => "?",
        // Strings and Binaries are not recorded.
        _ => "d",
    }
}

/// Appends a recorded value in the little-endian bytes of its dtype code (see [`dtype_code`]):
/// integers from their exact value (`int`), never through f64.
pub fn push_value(out: &mut Vec<u8>, code: &str, x: f64, int: Option<i128>) {
    let i = int.unwrap_or(x as i128);
    match code {
        "?" => out.push((x != 0.0) as u8),
        // A Float32 value held as f64 exactly: the narrowing gives its bits back.
        "f" => out.extend_from_slice(&(x as f32).to_le_bytes()),
        // The FMU gave a value of the variable's type: each narrowing is exact.
        "i1" => out.extend_from_slice(&(i as i8).to_le_bytes()),
        "u1" => out.extend_from_slice(&(i as u8).to_le_bytes()),
        "i2" => out.extend_from_slice(&(i as i16).to_le_bytes()),
        "u2" => out.extend_from_slice(&(i as u16).to_le_bytes()),
        "i" => out.extend_from_slice(&(i as i32).to_le_bytes()),
        "u4" => out.extend_from_slice(&(i as u32).to_le_bytes()),
        "i8" => out.extend_from_slice(&(i as i64).to_le_bytes()),
        "u8" => out.extend_from_slice(&(i as u64).to_le_bytes()),
        _ => out.extend_from_slice(&x.to_le_bytes()),
    }
}
