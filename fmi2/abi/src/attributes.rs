//! The enumerated attributes of an FMI 2.0 `ScalarVariable` and their names in
//! modelDescription.xml (written by the exporter, read by the importer), and a typed value.

/// FMI 2.0 base type of a variable (the element inside `ScalarVariable`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

/// FMI 2.0 `causality`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 `variability`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// A typed value (start values, generic access).
///
/// `Integer` is wide enough for every integer type of FMI 2.0 and 3.0 (Int8 to UInt64, and
/// Enumeration): each face narrows it to its C type and refuses, never wraps, a value that
/// does not fit (an FMI 2.0 `fmi2Integer` is 32 bits).
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i128),
    Boolean(bool),
    String(String),
}

impl Value {
    /// The base type of the value.
    pub fn ty(&self) -> VarType {
        match self {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
            Value::String(_) => VarType::String,
        }
    }
}

impl Causality {
    /// FMI 2.0 section 2.2.7, the table of causality × variability: is the pair allowed?
    pub fn allows(self, v: Variability) -> bool {
        use {Causality::*, Variability::*};
        matches!(
            (self, v),
            (Parameter | CalculatedParameter, Fixed | Tunable)
                | (Input, Discrete | Continuous)
                | (Output, Constant | Discrete | Continuous)
                | (Local, _)
                | (Independent, Continuous)
        )
    }

    /// FMI 2.0 section 2.2.7, the table of `initial`: the values allowed with variability `v`
    /// and the default (cases A to E of the standard); none allowed: it must be absent.
    pub fn initial_case(self, v: Variability) -> (&'static [Initial], Option<Initial>) {
        use {Causality::*, Initial::*, Variability::*};
        match (self, v) {
            (Output | Local, Constant) => (&[Exact], Some(Exact)),
            (Parameter, Fixed | Tunable) => (&[Exact], Some(Exact)),
            (CalculatedParameter | Local, Fixed | Tunable) => {
                (&[Calculated, Approx], Some(Calculated))
            }
            (Input, _) | (Independent, _) => (&[], None),
            _ => (&[Exact, Approx, Calculated], Some(Calculated)),
        }
    }
}

/// Writes, for each listed enum, `name()` (the XML spelling) and `from_name()` (its inverse)
/// from one table, so that the two directions cannot disagree.
macro_rules! xml_names {
    ($($ty:ident { $($variant:ident = $name:literal),+ $(,)? })+) => {$(
        impl $ty {
            /// Every value, in the standard's order.
            pub const ALL: &'static [$ty] = &[$($ty::$variant),+];

            /// The name in modelDescription.xml.
            pub fn name(self) -> &'static str {
                match self {
                    $($ty::$variant => $name,)+
                }
            }

            /// The value of a name in modelDescription.xml (exact spelling).
            pub fn from_name(name: &str) -> Option<$ty> {
                match name {
                    $($name => Some($ty::$variant),)+
                    _ => None,
                }
            }
        }
    )+};
}

xml_names! {
    VarType {
        Real = "Real",
        Integer = "Integer",
        Boolean = "Boolean",
        String = "String",
    }
    Causality {
        Parameter = "parameter",
        CalculatedParameter = "calculatedParameter",
        Input = "input",
        Output = "output",
        Local = "local",
        Independent = "independent",
    }
    Variability {
        Constant = "constant",
        Fixed = "fixed",
        Tunable = "tunable",
        Discrete = "discrete",
        Continuous = "continuous",
    }
    Initial {
        Exact = "exact",
        Approx = "approx",
        Calculated = "calculated",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_reads_back() {
        for &t in VarType::ALL {
            assert_eq!(VarType::from_name(t.name()), Some(t));
        }
        for &c in Causality::ALL {
            assert_eq!(Causality::from_name(c.name()), Some(c));
        }
        for &v in Variability::ALL {
            assert_eq!(Variability::from_name(v.name()), Some(v));
        }
        for &i in Initial::ALL {
            assert_eq!(Initial::from_name(i.name()), Some(i));
        }
        assert_eq!(Causality::from_name("Input"), None);
    }
}
