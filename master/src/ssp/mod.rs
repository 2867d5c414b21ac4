//! SSP 1.0 system structure descriptions: `.ssp` archives with `SystemStructure.ssd`, or a
//! bare `.ssd` next to its FMUs.
//!
//! Supported: a `<System>` with `<Elements>` of `<Component>`s (FMUs) and nested `<System>`s
//! (flattened: their components are named `system.component`), `<Connectors>` (a
//! component's kind checked against the FMU variable's causality, type against its type;
//! a system's own connectors route connections and hand on bound values),
//! `<Connections>` with their transformations (ssc Linear, Boolean, Integer and Enumeration
//! mapping), `<ParameterBindings>` inline or from `.ssv` files, with `<ParameterMapping>`s
//! inline or from `.ssm` files, `<DefaultExperiment>`, and this project's execution
//! annotation (`org.gos.execution`: algorithm, order, step size). Unknown annotations are
//! ignored; elements that would change the result but are not supported (signal
//! dictionaries, ssv:Binary) are errors naming the file and line.

mod context;
mod flatten;
mod load;
mod parameters;
mod parse;
mod transformation;

pub use load::{load, load_with, IgnoredParameters, LoadedSsp, Replacement, SsdFile};

use crate::import::model_description::{Value, VarType};
use crate::system::Algorithm;
use fmi2_abi::Causality;
use std::path::PathBuf;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConnectorKind {
    Input,
    Output,
    Parameter,
    CalculatedParameter,
    InOut,
}

impl ConnectorKind {
    const ALL: [ConnectorKind; 5] = [
        ConnectorKind::Input,
        ConnectorKind::Output,
        ConnectorKind::Parameter,
        ConnectorKind::CalculatedParameter,
        ConnectorKind::InOut,
    ];

    /// The `kind` attribute's value.
    pub fn name(self) -> &'static str {
        match self {
            ConnectorKind::Input => "input",
            ConnectorKind::Output => "output",
            ConnectorKind::Parameter => "parameter",
            ConnectorKind::CalculatedParameter => "calculatedParameter",
            ConnectorKind::InOut => "inout",
        }
    }

    /// The kind a `kind` attribute names.
    pub fn from_name(s: &str) -> Option<ConnectorKind> {
        Self::ALL.into_iter().find(|k| k.name() == s)
    }

    /// The causality of the FMU variables a component's connector of this kind stands for
    /// (SSP 1.0 section 5.3.4); no FMI 2.0 variable is an inout.
    fn causality(self) -> Option<Causality> {
        match self {
            ConnectorKind::Input => Some(Causality::Input),
            ConnectorKind::Output => Some(Causality::Output),
            ConnectorKind::Parameter => Some(Causality::Parameter),
            ConnectorKind::CalculatedParameter => Some(Causality::CalculatedParameter),
            ConnectorKind::InOut => None,
        }
    }

    /// Whether a component's connector of this kind may stand for an FMU variable of
    /// causality `c`.
    pub fn fits(self, c: Causality) -> bool {
        self.causality() == Some(c)
    }

    /// Whether a connection may start at a connector of this kind of `owner`: where it gives
    /// a value (SSP 1.0 section 5.3.5: a system's own inputs and parameters feed its inside;
    /// a subsystem's outputs its outside; a component's connectors by the engine's rule).
    pub fn gives_value(self, owner: ConnectorOwner) -> bool {
        use ConnectorKind::*;
        match owner {
            ConnectorOwner::System => matches!(self, Input | Parameter | InOut),
            ConnectorOwner::Subsystem => matches!(self, Output | CalculatedParameter | InOut),
            ConnectorOwner::Component => self
                .causality()
                .is_some_and(crate::system::connection_starts_at),
        }
    }

    /// Whether a connection from a connector of kind `from` of `from_owner` may end at a
    /// connector of this kind of `owner`: where it takes a value. A component's parameter
    /// takes one only from a system's parameter connector, whose bound value is handed on
    /// before initialization; at run time a connection ends at an input (the engine's rule).
    pub fn takes_value(
        self,
        owner: ConnectorOwner,
        from: ConnectorKind,
        from_owner: ConnectorOwner,
    ) -> bool {
        use ConnectorKind::*;
        match owner {
            ConnectorOwner::System => matches!(self, Output | CalculatedParameter | InOut),
            ConnectorOwner::Subsystem => matches!(self, Input | Parameter | InOut),
            ConnectorOwner::Component => match self.causality() {
                Some(Causality::Parameter) => {
                    from == Parameter && from_owner != ConnectorOwner::Component
                }
                Some(c) => crate::system::connection_ends_at(c),
                None => false,
            },
        }
    }
}

/// Whose connector a connection's end names, seen from the system that holds the connection.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConnectorOwner {
    /// The system's own connector (no `startElement`/`endElement`).
    System,
    /// A component's (an FMU's variable).
    Component,
    /// A nested system's.
    Subsystem,
}

/// One `<Connector>`.
#[derive(Clone, Debug, PartialEq)]
pub struct Connector {
    pub name: String,
    pub kind: ConnectorKind,
    /// The type element (`ssc:Real`...), if given. `ssc:Enumeration` is an Integer.
    pub ty: Option<VarType>,
    pub line: usize,
}

/// A value transformation as written in the SSD (SSP 1.0 section 5.6.2, the transformation
/// choice of ssc: on a Connection it maps the start connector's value to the end
/// connector's; on a MappingEntry the parameter source's value to the element's).
#[derive(Clone, Debug, PartialEq)]
pub enum Transformation {
    /// `ssc:LinearTransformation`: `factor * x + offset` (defaults 1 and 0), Real only.
    Linear { factor: f64, offset: f64 },
    /// `ssc:BooleanMappingTransformation`: `ssc:MapEntry` source → target.
    Boolean(Vec<(bool, bool)>),
    /// `ssc:IntegerMappingTransformation`.
    Integer(Vec<(i128, i128)>),
    /// `ssc:EnumerationMappingTransformation`: item names of the start connector's
    /// enumeration → item names of the end connector's.
    Enumeration(Vec<(String, String)>),
}

impl Transformation {
    fn element(&self) -> &'static str {
        match self {
            Transformation::Linear { .. } => "LinearTransformation",
            Transformation::Boolean(_) => "BooleanMappingTransformation",
            Transformation::Integer(_) => "IntegerMappingTransformation",
            Transformation::Enumeration(_) => "EnumerationMappingTransformation",
        }
    }

    /// `self` after `first` as one transformation (connections chained through system
    /// connectors of flattened systems). None if the two are of different kinds.
    fn after(&self, first: &Transformation) -> Option<Transformation> {
        fn chain<T: PartialEq + Clone>(a: &[(T, T)], b: &[(T, T)]) -> Vec<(T, T)> {
            a.iter()
                .filter_map(|(s, t)| {
                    b.iter()
                        .find(|e| &e.0 == t)
                        .map(|e| (s.clone(), e.1.clone()))
                })
                .collect()
        }
        Some(match (first, self) {
            (
                Transformation::Linear {
                    factor: f1,
                    offset: o1,
                },
                Transformation::Linear {
                    factor: f2,
                    offset: o2,
                },
            ) => Transformation::Linear {
                factor: f2 * f1,
                offset: f2 * o1 + o2,
            },
            (Transformation::Boolean(a), Transformation::Boolean(b)) => {
                Transformation::Boolean(chain(a, b))
            }
            (Transformation::Integer(a), Transformation::Integer(b)) => {
                Transformation::Integer(chain(a, b))
            }
            (Transformation::Enumeration(a), Transformation::Enumeration(b)) => {
                Transformation::Enumeration(chain(a, b))
            }
            _ => return None,
        })
    }

    /// Applies it to a parameter value (an Enumeration value is its item name).
    fn apply(&self, v: &ParamValue) -> std::result::Result<ParamValue, String> {
        let none = |x: &dyn std::fmt::Display| {
            format!("{} has no MapEntry for the value {x}", self.element())
        };
        Ok(match (self, &v.value, v.enumeration) {
            (Transformation::Linear { factor, offset }, Value::Real(x), false) => ParamValue {
                value: Value::Real(factor * x + offset),
                enumeration: false,
            },
            (Transformation::Boolean(m), Value::Boolean(x), false) => ParamValue {
                value: Value::Boolean(m.iter().find(|e| e.0 == *x).ok_or_else(|| none(x))?.1),
                enumeration: false,
            },
            (Transformation::Integer(m), Value::Integer(x), false) => ParamValue {
                value: Value::Integer(m.iter().find(|e| e.0 == *x).ok_or_else(|| none(x))?.1),
                enumeration: false,
            },
            (Transformation::Enumeration(m), Value::String(x), true) => ParamValue {
                value: Value::String(
                    m.iter()
                        .find(|e| &e.0 == x)
                        .ok_or_else(|| none(x))?
                        .1
                        .clone(),
                ),
                enumeration: true,
            },
            (t, v, e) => {
                return Err(format!(
                    "{} cannot transform the {} value {:?}",
                    t.element(),
                    if e { "Enumeration" } else { v.ty().name() },
                    v
                ))
            }
        })
    }
}

/// A parameter value from a binding.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamValue {
    /// The value; for `ssv:Enumeration` a `Value::String` with the item name.
    pub value: Value,
    /// True for `ssv:Enumeration` (SSP 1.0 section 6.2: its value is an item name, resolved
    /// against the FMU variable's enumeration type when the system is loaded).
    pub enumeration: bool,
}

/// One parameter value for a component's variable, and where it was written.
#[derive(Clone, Debug, PartialEq)]
pub struct SsdParameter {
    pub name: String,
    pub value: ParamValue,
    /// File and line of the `<ssv:Parameter>` (or of the connection that handed it on).
    pub path: PathBuf,
    pub line: usize,
    /// The parameter set it comes from.
    pub set: ParameterSetOrigin,
}

/// Where a parameter set is bound: the `<ssd:ParameterBinding>` and the `.ssv` file it names,
/// if any. Parameters that resolve to nothing are reported per parameter set.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct ParameterSetOrigin {
    /// File and line of the `<ssd:ParameterBinding>`.
    pub path: PathBuf,
    pub line: usize,
    /// The `.ssv` file of `source`; None for inline `<ssd:ParameterValues>`.
    pub source: Option<PathBuf>,
}

impl std::fmt::Display for ParameterSetOrigin {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.source {
            Some(s) => write!(f, "parameter set {}", s.display())?,
            None => write!(f, "inline parameter set")?,
        }
        write!(
            f,
            " (ParameterBinding at {}:{})",
            self.path.display(),
            self.line
        )
    }
}

/// One `<Component>` (nested systems are flattened: their components are named
/// `system.component`).
#[derive(Clone, Debug, PartialEq)]
pub struct SsdComponent {
    pub name: String,
    pub source: String,
    pub connectors: Vec<Connector>,
    /// Parameter values from its bindings, the bindings of the systems around it and
    /// system parameter connectors connected to it, in the order they apply (later wins).
    pub parameters: Vec<SsdParameter>,
    /// `implementation` (SSP 1.0 section 5.3.2): `None` for "any" (or none given).
    pub implementation: Option<crate::InterfaceType>,
    pub line: usize,
}

/// One connection between two components, after flattening: a connection through system
/// connectors becomes one connection from the component output to the component input.
#[derive(Clone, Debug, PartialEq)]
pub struct SsdConnection {
    pub start_element: String,
    pub start_connector: String,
    pub end_element: String,
    pub end_connector: String,
    /// Line of the `<Connection>` that ends at the component.
    pub line: usize,
    /// The transformation (all transformations along the way, composed), and the line of
    /// its element.
    pub transformation: Option<(Transformation, usize)>,
    /// `suppressUnitConversion="true"` on the connection (any of them along the way).
    pub suppress_unit_conversion: bool,
}

/// The `org.gos.execution` annotation.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Execution {
    pub algorithm: Option<Algorithm>,
    pub order: Option<Vec<String>>,
    pub step_size: Option<f64>,
}

/// A parsed SSD.
#[derive(Clone, Debug, PartialEq)]
pub struct Ssd {
    pub name: String,
    pub system_name: String,
    pub components: Vec<SsdComponent>,
    pub connections: Vec<SsdConnection>,
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub execution: Execution,
    /// Parameters of the systems' own bindings that name no connector or element (SSP 1.0
    /// section 5.3.5: ignored), with their hierarchical names.
    pub unresolved: Vec<SsdParameter>,
}
