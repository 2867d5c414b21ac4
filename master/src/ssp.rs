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

use crate::error::{Error, Result};
use crate::import::model_description::{
    causality_name, parse_value, type_name, Causality, ScalarVariable, Value, VarType,
};
use crate::import::{unzip, Fmu};
use crate::system::{Algorithm, SystemBuilder, Transform};
use crate::xmltree::{self, Element};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Kind of a connector.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConnectorKind {
    Input,
    Output,
    Parameter,
    CalculatedParameter,
    InOut,
}

impl ConnectorKind {
    fn name(self) -> &'static str {
        match self {
            ConnectorKind::Input => "input",
            ConnectorKind::Output => "output",
            ConnectorKind::Parameter => "parameter",
            ConnectorKind::CalculatedParameter => "calculatedParameter",
            ConnectorKind::InOut => "inout",
        }
    }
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
    Integer(Vec<(i32, i32)>),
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
                    if e { "Enumeration" } else { type_name(v_ty(v)) },
                    v
                ))
            }
        })
    }
}

fn v_ty(v: &Value) -> VarType {
    match v {
        Value::Real(_) => VarType::Real,
        Value::Integer(_) => VarType::Integer,
        Value::Boolean(_) => VarType::Boolean,
        Value::String(_) => VarType::String,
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
}

struct P<'a> {
    path: &'a Path,
    /// Where `.ssv` and `.ssm` sources are resolved.
    base: &'a Path,
}

impl P<'_> {
    fn err(&self, line: usize, message: String) -> Error {
        Error::Xml {
            path: self.path.to_path_buf(),
            line: Some(line),
            message,
        }
    }

    fn req<'e>(&self, el: &'e Element, name: &str) -> Result<&'e str> {
        el.attr(name)
            .ok_or_else(|| self.err(el.line, format!("<{}> has no attribute {name}", el.name)))
    }

    fn f64_attr(&self, el: &Element, name: &str) -> Result<Option<f64>> {
        match el.attr(name) {
            None => Ok(None),
            Some(v) => v.trim().parse().map(Some).map_err(|_| {
                self.err(
                    el.line,
                    format!("<{}> {name}=\"{v}\" is not a number", el.name),
                )
            }),
        }
    }
}

fn type_of(el: &Element) -> Option<VarType> {
    el.children.iter().find_map(|c| match c.name.as_str() {
        "Real" => Some(VarType::Real),
        "Integer" | "Enumeration" => Some(VarType::Integer),
        "Boolean" => Some(VarType::Boolean),
        "String" => Some(VarType::String),
        _ => None,
    })
}

/// An end of a connection while flattening.
#[derive(Clone, Debug, PartialEq)]
enum End {
    /// (component index, connector).
    Comp(usize, String),
    /// A system's own connector, by its full name (`inner.port`, or `port` at the top).
    Port(String),
}

struct Edge {
    from: End,
    to: End,
    /// Transformation and the line of its element.
    xf: Option<(Transformation, usize)>,
    suppress_units: bool,
    line: usize,
}

/// Everything collected from the system and its nested systems.
#[derive(Default)]
struct Flat {
    components: Vec<SsdComponent>,
    edges: Vec<Edge>,
    /// Full name of every system connector → its line.
    ports: BTreeMap<String, usize>,
    /// Values bound to system connectors (later bindings win).
    port_values: BTreeMap<String, SsdParameter>,
}

impl Ssd {
    /// Parses SSD text. `path` names the file in errors; `base` is the folder `.ssv` and
    /// `.ssm` sources are resolved against.
    pub fn parse(text: &str, path: &Path, base: &Path) -> Result<Ssd> {
        let p = P { path, base };
        let root = xmltree::parse(text, path)?;
        if root.name != "SystemStructureDescription" {
            return Err(p.err(
                root.line,
                format!(
                    "root element is <{}>, expected <ssd:SystemStructureDescription>",
                    root.name
                ),
            ));
        }
        let system = root
            .child("System")
            .ok_or_else(|| p.err(root.line, "no <ssd:System> element".into()))?;
        let mut flat = Flat::default();
        p.system(system, "", &mut flat, 0)?;
        let connections = p.resolve(&mut flat)?;
        let de = root
            .child("DefaultExperiment")
            .or_else(|| system.child("DefaultExperiment"));
        let (start_time, stop_time) = match de {
            Some(d) => (p.f64_attr(d, "startTime")?, p.f64_attr(d, "stopTime")?),
            None => (None, None),
        };
        let mut execution = Execution::default();
        let anns = [root.child("Annotations"), system.child("Annotations")];
        for anns in anns.into_iter().flatten() {
            for a in anns.children_named("Annotation") {
                if a.attr("type") != Some("org.gos.execution") {
                    continue;
                }
                let ex = a.child("Execution").ok_or_else(|| {
                    p.err(
                        a.line,
                        "annotation org.gos.execution has no <gos:Execution>".into(),
                    )
                })?;
                if let Some(alg) = ex.attr("algorithm") {
                    execution.algorithm = Some(
                        alg.parse()
                            .map_err(|e: Error| p.err(ex.line, e.to_string()))?,
                    );
                }
                if let Some(order) = ex.attr("order") {
                    execution.order = Some(
                        order
                            .split(',')
                            .map(|s| s.trim().to_string())
                            .filter(|s| !s.is_empty())
                            .collect(),
                    );
                }
                execution.step_size = p.f64_attr(ex, "stepSize")?;
                if let Some(h) = execution.step_size {
                    if h.is_nan() || h <= 0.0 {
                        return Err(p.err(ex.line, format!("stepSize=\"{h}\" must be positive")));
                    }
                }
            }
        }
        Ok(Ssd {
            name: root.attr("name").unwrap_or("").to_string(),
            system_name: system.attr("name").unwrap_or("").to_string(),
            components: flat.components,
            connections,
            start_time,
            stop_time,
            execution,
        })
    }
}

/// Deepest nesting of `<ssd:System>`s accepted (the XML depth bound applies too).
const MAX_SYSTEM_DEPTH: usize = 32;

impl P<'_> {
    /// Collects one system (SSP 1.0 section 5.3.3, a System is an Element: it has
    /// Connectors, Elements, Connections and ParameterBindings) into `flat`, its elements
    /// named with `prefix`.
    fn system(&self, sys: &Element, prefix: &str, flat: &mut Flat, depth: usize) -> Result<()> {
        if depth > MAX_SYSTEM_DEPTH {
            return Err(self.err(
                sys.line,
                format!("systems nested deeper than {MAX_SYSTEM_DEPTH} levels"),
            ));
        }
        if let Some(cs) = sys.child("Connectors") {
            for c in cs.children_named("Connector") {
                let name = self.req(c, "name")?;
                self.kind(c, &format!("system {}", prefix_name(prefix)))?;
                flat.ports.insert(format!("{prefix}{name}"), c.line);
            }
        }
        // Elements of this level: name → component index, or a nested system.
        let mut comps: BTreeMap<String, usize> = BTreeMap::new();
        let mut systems: Vec<String> = Vec::new();
        if let Some(elements) = sys.child("Elements") {
            for el in &elements.children {
                let local = match el.name.as_str() {
                    "Component" | "System" => self.req(el, "name")?.to_string(),
                    "SignalDictionaryReference" => return Err(self.err(
                        el.line,
                        "<ssd:SignalDictionaryReference>: signal dictionaries are not supported"
                            .into(),
                    )),
                    _ => continue,
                };
                if comps.contains_key(&local) || systems.contains(&local) {
                    return Err(self.err(
                        el.line,
                        format!(
                            "element name \"{local}\" is used twice in system {}",
                            prefix_name(prefix)
                        ),
                    ));
                }
                if el.name == "Component" {
                    let mut c = self.component(el)?;
                    c.name = format!("{prefix}{}", c.name);
                    comps.insert(local, flat.components.len());
                    flat.components.push(c);
                } else {
                    self.system(el, &format!("{prefix}{local}."), flat, depth + 1)?;
                    systems.push(local);
                }
            }
        }
        let end = |elem: &str, conn: &str, c: &Element| -> Result<End> {
            let line = c.line;
            let label = format!(
                "connection {}.{} -> {}.{}",
                c.attr("startElement").unwrap_or(""),
                c.attr("startConnector").unwrap_or(""),
                c.attr("endElement").unwrap_or(""),
                c.attr("endConnector").unwrap_or("")
            );
            if elem.is_empty() {
                let full = format!("{prefix}{conn}");
                if !flat.ports.contains_key(&full) {
                    return Err(self.err(
                        line,
                        format!(
                            "{label}: system {} has no connector \"{conn}\" (an empty element names the system itself)",
                            prefix_name(prefix)
                        ),
                    ));
                }
                Ok(End::Port(full))
            } else if let Some(&i) = comps.get(elem) {
                Ok(End::Comp(i, conn.to_string()))
            } else if systems.iter().any(|s| s == elem) {
                let full = format!("{prefix}{elem}.{conn}");
                if !flat.ports.contains_key(&full) {
                    return Err(self.err(
                        line,
                        format!("{label}: system {prefix}{elem} has no connector \"{conn}\""),
                    ));
                }
                Ok(End::Port(full))
            } else {
                Err(self.err(
                    line,
                    format!(
                        "{label}: unknown element \"{elem}\" (no component or system of that name in system {})",
                        prefix_name(prefix)
                    ),
                ))
            }
        };
        if let Some(cons) = sys.child("Connections") {
            for c in cons.children_named("Connection") {
                let from = end(
                    c.attr("startElement").unwrap_or(""),
                    self.req(c, "startConnector")?,
                    c,
                )?;
                let to = end(
                    c.attr("endElement").unwrap_or(""),
                    self.req(c, "endConnector")?,
                    c,
                )?;
                let suppress_units = match c.attr("suppressUnitConversion") {
                    None => false,
                    Some(v) => {
                        crate::import::model_description::parse_bool(v).ok_or_else(|| {
                            self.err(
                                c.line,
                                format!("suppressUnitConversion=\"{v}\" is not a boolean"),
                            )
                        })?
                    }
                };
                flat.edges.push(Edge {
                    from,
                    to,
                    xf: self.transformation(c)?,
                    suppress_units,
                    line: c.line,
                });
            }
        }
        // Bindings of the system itself name its connectors, or `element.connector` of its
        // elements (SSP 1.0 section 5.3.5); they apply after the elements' own bindings.
        if let Some(pb) = sys.child("ParameterBindings") {
            for prm in self.bindings(pb)? {
                self.bind(prm, prefix, &comps, &systems, flat)?;
            }
        }
        Ok(())
    }

    /// Routes one system-level binding to a system connector or an element's variable.
    fn bind(
        &self,
        mut prm: SsdParameter,
        prefix: &str,
        comps: &BTreeMap<String, usize>,
        systems: &[String],
        flat: &mut Flat,
    ) -> Result<()> {
        let full = format!("{prefix}{}", prm.name);
        if flat.ports.contains_key(&full) {
            prm.name = full.clone();
            flat.port_values.insert(full, prm);
            return Ok(());
        }
        // The longest element name that prefixes the binding's name.
        let name = prm.name.clone();
        for (elem, &i) in comps.iter().rev() {
            if let Some(var) = name
                .strip_prefix(elem.as_str())
                .and_then(|r| r.strip_prefix('.'))
            {
                prm.name = var.to_string();
                flat.components[i].parameters.push(prm);
                return Ok(());
            }
        }
        for s in systems {
            if let Some(rest) = name
                .strip_prefix(s.as_str())
                .and_then(|r| r.strip_prefix('.'))
            {
                // A binding of the nested system's connector (or deeper).
                let inner = format!("{prefix}{s}.{rest}");
                if flat.ports.contains_key(&inner) {
                    prm.name = inner.clone();
                    flat.port_values.insert(inner, prm);
                    return Ok(());
                }
                // Deeper names: find the component whose full name prefixes it.
                for c in flat.components.iter_mut().rev() {
                    if let Some(var) = inner
                        .strip_prefix(c.name.as_str())
                        .and_then(|r| r.strip_prefix('.'))
                    {
                        prm.name = var.to_string();
                        c.parameters.push(prm);
                        return Ok(());
                    }
                }
            }
        }
        Err(Error::Xml {
            path: prm.path.clone(),
            line: Some(prm.line),
            message: format!(
                "parameter {name} of a binding of system {}: no connector or element of that name",
                prefix_name(prefix)
            ),
        })
    }

    /// Turns the collected edges into component-to-component connections and hands values
    /// bound to system connectors on to the component variables they are connected to.
    fn resolve(&self, flat: &mut Flat) -> Result<Vec<SsdConnection>> {
        let mut into_port: BTreeMap<&str, Vec<usize>> = BTreeMap::new();
        for (k, e) in flat.edges.iter().enumerate() {
            if let End::Port(p) = &e.to {
                into_port.entry(p.as_str()).or_default().push(k);
            }
        }
        for (p, ks) in &into_port {
            if ks.len() > 1 {
                return Err(self.err(
                    flat.edges[ks[1]].line,
                    format!(
                        "system connector {p} has two sources (connections in lines {} and {})",
                        flat.edges[ks[0]].line, flat.edges[ks[1]].line
                    ),
                ));
            }
        }
        let mut out = Vec::new();
        let mut handed = Vec::new();
        for e in &flat.edges {
            let End::Comp(ci, conn) = &e.to else {
                continue;
            };
            let mut xf = e.xf.clone();
            let mut suppress = e.suppress_units;
            let mut from = e.from.clone();
            let mut hops = 0;
            let source = loop {
                match from {
                    End::Comp(si, sc) => break Some(Ok((si, sc))),
                    End::Port(p) => {
                        hops += 1;
                        if hops > flat.edges.len() {
                            return Err(self.err(
                                e.line,
                                format!("connections through system connector {p} form a loop"),
                            ));
                        }
                        match into_port.get(p.as_str()) {
                            Some(ks) => {
                                let prev = &flat.edges[ks[0]];
                                xf = self.compose(prev.xf.as_ref(), xf.as_ref())?;
                                suppress |= prev.suppress_units;
                                from = prev.from.clone();
                            }
                            None => break flat.port_values.get(&p).cloned().map(Err),
                        }
                    }
                }
            };
            match source {
                Some(Ok((si, sc))) => out.push(SsdConnection {
                    start_element: flat.components[si].name.clone(),
                    start_connector: sc,
                    end_element: flat.components[*ci].name.clone(),
                    end_connector: conn.clone(),
                    line: e.line,
                    transformation: xf,
                    suppress_unit_conversion: suppress,
                }),
                // A value bound to a system connector, handed on through the connection.
                Some(Err(mut prm)) => {
                    if let Some((t, line)) = &xf {
                        prm.value = t
                            .apply(&prm.value)
                            .map_err(|m| self.err(*line, format!("parameter {}: {m}", prm.name)))?;
                    }
                    prm.name = conn.clone();
                    handed.push((*ci, prm));
                }
                // An unbound, unconnected system input: the component input keeps its start.
                None => {}
            }
        }
        for (ci, prm) in handed {
            flat.components[ci].parameters.push(prm);
        }
        Ok(out)
    }

    fn compose(
        &self,
        first: Option<&(Transformation, usize)>,
        then: Option<&(Transformation, usize)>,
    ) -> Result<Option<(Transformation, usize)>> {
        Ok(match (first, then) {
            (None, t) | (t, None) => t.cloned(),
            (Some((a, la)), Some((b, lb))) => {
                let c = b.after(a).ok_or_else(|| {
                    self.err(
                        *lb,
                        format!(
                            "{} follows {} (line {la}) through a system connector: different kinds of transformation cannot be chained",
                            b.element(),
                            a.element()
                        ),
                    )
                })?;
                Some((c, *lb))
            }
        })
    }

    /// The transformation child of a Connection or MappingEntry, if any.
    fn transformation(&self, el: &Element) -> Result<Option<(Transformation, usize)>> {
        let mut found = None;
        for t in &el.children {
            let x = match t.name.as_str() {
                "LinearTransformation" => Transformation::Linear {
                    factor: self.f64_attr(t, "factor")?.unwrap_or(1.0),
                    offset: self.f64_attr(t, "offset")?.unwrap_or(0.0),
                },
                "BooleanMappingTransformation" => {
                    Transformation::Boolean(self.map_entries(t, |s| {
                        crate::import::model_description::parse_bool(s).ok_or("not a Boolean")
                    })?)
                }
                "IntegerMappingTransformation" => {
                    Transformation::Integer(self.map_entries(t, |s| {
                        s.trim().parse::<i32>().map_err(|_| "not an Integer")
                    })?)
                }
                "EnumerationMappingTransformation" => {
                    Transformation::Enumeration(self.map_entries(t, |s| Ok(s.to_string()))?)
                }
                _ => continue,
            };
            if found.is_some() {
                return Err(self.err(
                    t.line,
                    format!("<{}> has more than one transformation", el.name),
                ));
            }
            if let Transformation::Linear { factor, offset } = x {
                if !(factor.is_finite() && offset.is_finite()) {
                    return Err(self.err(
                        t.line,
                        format!(
                            "LinearTransformation factor={factor} offset={offset} must be finite"
                        ),
                    ));
                }
            }
            found = Some((x, t.line));
        }
        Ok(found)
    }

    fn map_entries<T: PartialEq>(
        &self,
        t: &Element,
        parse: impl Fn(&str) -> std::result::Result<T, &'static str>,
    ) -> Result<Vec<(T, T)>> {
        let mut out: Vec<(T, T)> = Vec::new();
        for e in t.children_named("MapEntry") {
            let side = |name: &str| -> Result<T> {
                let text = self.req(e, name)?;
                parse(text).map_err(|m| {
                    self.err(
                        e.line,
                        format!("{}: MapEntry {name}=\"{text}\" is {m}", t.name),
                    )
                })
            };
            let (s, v) = (side("source")?, side("target")?);
            if out.iter().any(|(x, _)| *x == s) {
                return Err(self.err(
                    e.line,
                    format!("{}: two MapEntry elements for the same source", t.name),
                ));
            }
            out.push((s, v));
        }
        Ok(out)
    }

    fn kind(&self, c: &Element, owner: &str) -> Result<ConnectorKind> {
        Ok(match self.req(c, "kind")? {
            "input" => ConnectorKind::Input,
            "output" => ConnectorKind::Output,
            "parameter" => ConnectorKind::Parameter,
            "calculatedParameter" => ConnectorKind::CalculatedParameter,
            "inout" => ConnectorKind::InOut,
            k => {
                return Err(self.err(
                    c.line,
                    format!(
                        "{owner}: connector {}: unknown kind \"{k}\"",
                        c.attr("name").unwrap_or("")
                    ),
                ))
            }
        })
    }

    fn component(&self, el: &Element) -> Result<SsdComponent> {
        let name = self.req(el, "name")?.to_string();
        let source = self.req(el, "source")?.to_string();
        if let Some(t) = el.attr("type") {
            if t != "application/x-fmu-sharedlibrary" {
                return Err(self.err(
                    el.line,
                    format!("component {name}: type \"{t}\" is not supported (only application/x-fmu-sharedlibrary)"),
                ));
            }
        }
        // SSP 1.0 section 5.3.2: this master runs FMUs as Co-Simulation.
        if let Some(i) = el.attr("implementation") {
            if i != "any" && i != "CoSimulation" {
                return Err(self.err(
                    el.line,
                    format!("component {name}: implementation=\"{i}\" is not supported (only CoSimulation)"),
                ));
            }
        }
        let mut connectors = Vec::new();
        if let Some(cs) = el.child("Connectors") {
            for c in cs.children_named("Connector") {
                let cname = self.req(c, "name")?.to_string();
                let kind = self.kind(c, &format!("component {name}"))?;
                connectors.push(Connector {
                    name: cname,
                    kind,
                    ty: type_of(c),
                    line: c.line,
                });
            }
        }
        let parameters = match el.child("ParameterBindings") {
            Some(pb) => self.bindings(pb)?,
            None => Vec::new(),
        };
        Ok(SsdComponent {
            name,
            source,
            connectors,
            parameters,
            line: el.line,
        })
    }

    /// Every parameter of every binding, named with the binding's prefix and mapped by its
    /// ParameterMapping, in file order.
    fn bindings(&self, pb: &Element) -> Result<Vec<SsdParameter>> {
        let mut out = Vec::new();
        for b in pb.children_named("ParameterBinding") {
            let prefix = b.attr("prefix").unwrap_or("");
            // SSP 1.0 section 5.3.5: other formats, and sources inside the component's FMU,
            // would change what is applied.
            if let Some(t) = b.attr("type") {
                if t != "application/x-ssp-parameter-set" {
                    return Err(self.err(
                        b.line,
                        format!("<ssd:ParameterBinding> type=\"{t}\" is not supported (only application/x-ssp-parameter-set)"),
                    ));
                }
            }
            if let Some(sb) = b.attr("sourceBase") {
                if sb != "SSD" {
                    return Err(self.err(
                        b.line,
                        format!("<ssd:ParameterBinding> sourceBase=\"{sb}\" is not supported (only SSD)"),
                    ));
                }
            }
            let mapping = match b.child("ParameterMapping") {
                Some(m) => Some(self.mapping(m)?),
                None => None,
            };
            let mut params = Vec::new();
            if let Some(src) = b.attr("source").filter(|s| !s.is_empty()) {
                let file = self.base.join(src.strip_prefix("file:").unwrap_or(src));
                let text = std::fs::read_to_string(&file).map_err(|e| Error::io(&file, e))?;
                let set = xmltree::parse(&text, &file)?;
                let sub = P {
                    path: &file,
                    base: self.base,
                };
                sub.parameter_set(&set, &mut params)?;
            } else if let Some(set) = b
                .child("ParameterValues")
                .and_then(|v| v.child("ParameterSet"))
            {
                self.parameter_set(set, &mut params)?;
            }
            for mut prm in params {
                match &mapping {
                    // SSP 1.0 section 7: an entry maps a parameter of the source to a
                    // connector of the element (optionally transforming the value);
                    // parameters no entry names apply under their own names.
                    Some(m) if m.iter().any(|e| e.source == prm.name) => {
                        for e in m.iter().filter(|e| e.source == prm.name) {
                            let mut q = prm.clone();
                            if let Some((t, line)) = &e.xf {
                                q.value = t.apply(&prm.value).map_err(|msg| Error::Xml {
                                    path: e.path.clone(),
                                    line: Some(*line),
                                    message: format!(
                                        "MappingEntry {} -> {}: {msg}",
                                        e.source, e.target
                                    ),
                                })?;
                            }
                            q.name = format!("{prefix}{}", e.target);
                            out.push(q);
                        }
                    }
                    _ => {
                        prm.name = format!("{prefix}{}", prm.name);
                        out.push(prm);
                    }
                }
            }
        }
        Ok(out)
    }

    /// `<ssd:ParameterMapping>`: inline `<ssm:ParameterMapping>` or an `.ssm` file named by
    /// `source` (SSP 1.0 sections 5.3.6 and 7).
    fn mapping(&self, m: &Element) -> Result<Vec<MappingEntry>> {
        if let Some(t) = m.attr("type") {
            if t != "application/x-ssp-parameter-mapping" {
                return Err(self.err(
                    m.line,
                    format!("<ssd:ParameterMapping> type=\"{t}\" is not supported (only application/x-ssp-parameter-mapping)"),
                ));
            }
        }
        if let Some(sb) = m.attr("sourceBase") {
            if sb != "SSD" {
                return Err(self.err(
                    m.line,
                    format!(
                        "<ssd:ParameterMapping> sourceBase=\"{sb}\" is not supported (only SSD)"
                    ),
                ));
            }
        }
        let owned;
        let file;
        let (sub, pm) = if let Some(src) = m.attr("source").filter(|s| !s.is_empty()) {
            file = self.base.join(src.strip_prefix("file:").unwrap_or(src));
            let text = std::fs::read_to_string(&file).map_err(|e| Error::io(&file, e))?;
            owned = xmltree::parse(&text, &file)?;
            (
                P {
                    path: &file,
                    base: self.base,
                },
                &owned,
            )
        } else {
            let pm = m.child("ParameterMapping").ok_or_else(|| {
                self.err(
                    m.line,
                    "<ssd:ParameterMapping> has neither a source nor an inline <ssm:ParameterMapping>"
                        .into(),
                )
            })?;
            (
                P {
                    path: self.path,
                    base: self.base,
                },
                pm,
            )
        };
        if pm.name != "ParameterMapping" {
            return Err(sub.err(
                pm.line,
                format!("expected <ssm:ParameterMapping>, found <{}>", pm.name),
            ));
        }
        let mut out = Vec::new();
        for e in pm.children_named("MappingEntry") {
            out.push(MappingEntry {
                source: sub.req(e, "source")?.to_string(),
                target: sub.req(e, "target")?.to_string(),
                xf: sub.transformation(e)?,
                path: sub.path.to_path_buf(),
            });
        }
        Ok(out)
    }

    fn parameter_set(&self, set: &Element, out: &mut Vec<SsdParameter>) -> Result<()> {
        if set.name != "ParameterSet" {
            return Err(self.err(
                set.line,
                format!("expected <ssv:ParameterSet>, found <{}>", set.name),
            ));
        }
        let Some(params) = set.child("Parameters") else {
            return Ok(());
        };
        for p in params.children_named("Parameter") {
            let name = self.req(p, "name")?.to_string();
            let (ty, enumeration, el) = p
                .children
                .iter()
                .find_map(|c| {
                    let (ty, en) = match c.name.as_str() {
                        "Real" => (VarType::Real, false),
                        "Integer" => (VarType::Integer, false),
                        "Enumeration" => (VarType::String, true),
                        "Boolean" => (VarType::Boolean, false),
                        "String" => (VarType::String, false),
                        "Binary" => (VarType::String, false),
                        _ => return None,
                    };
                    Some((ty, en, c))
                })
                .ok_or_else(|| {
                    self.err(
                        p.line,
                        format!("parameter {name}: no value element (ssv:Real, ...)"),
                    )
                })?;
            if el.name == "Binary" {
                return Err(self.err(
                    el.line,
                    format!("parameter {name}: ssv:Binary values are not supported"),
                ));
            }
            let text = self.req(el, "value")?;
            let v = parse_value(ty, text)
                .map_err(|m| self.err(el.line, format!("parameter {name}: {m}")))?;
            out.push(SsdParameter {
                name,
                value: ParamValue {
                    value: v,
                    enumeration,
                },
                path: self.path.to_path_buf(),
                line: p.line,
            });
        }
        Ok(())
    }
}

/// One `<ssm:MappingEntry>`.
struct MappingEntry {
    source: String,
    target: String,
    xf: Option<(Transformation, usize)>,
    path: PathBuf,
}

fn prefix_name(prefix: &str) -> String {
    if prefix.is_empty() {
        "(top level)".to_string()
    } else {
        prefix.trim_end_matches('.').to_string()
    }
}

/// A loaded SSP: the description, its FMUs (one [`Fmu`] per distinct source, shared by the
/// components that use it) and a builder ready to build the system.
#[derive(Debug)]
pub struct LoadedSsp {
    pub ssd: Ssd,
    pub fmus: BTreeMap<String, Arc<Fmu>>,
    pub builder: SystemBuilder,
}

/// Loads a `.ssp` archive or a bare `.ssd` file, loads its FMUs, checks connectors and
/// connections, and returns a [`SystemBuilder`] configured from it (default experiment,
/// execution annotation, parameter bindings). Change the builder before building to override.
pub fn load(path: &Path) -> Result<LoadedSsp> {
    load_with(path, &[])
}

/// A component of a system run with another FMU than its SSD names (`--replace COMP=FILE.fmu`).
#[derive(Debug, Clone, PartialEq)]
pub struct Replacement {
    /// The component's (flattened) name.
    pub component: String,
    /// The FMU that takes its place.
    pub fmu: PathBuf,
}

impl std::str::FromStr for Replacement {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s.split_once('=') {
            Some((c, f)) if !c.trim().is_empty() && !f.trim().is_empty() => Ok(Replacement {
                component: c.trim().to_string(),
                fmu: PathBuf::from(f.trim()),
            }),
            _ => Err(format!("{s}: expected COMPONENT=FILE.fmu")),
        }
    }
}

/// [`load`], with some components' FMUs replaced. A replacement keeps the component's
/// connections (each connected variable must exist in the replacement: a missing one is an
/// error naming it), its connectors that the replacement has, and the parameter bindings of
/// variables it has; a binding of a variable it lacks is dropped with a warning line.
pub fn load_with(path: &Path, replacements: &[Replacement]) -> Result<LoadedSsp> {
    let is_ssp = path
        .extension()
        .map(|e| e.eq_ignore_ascii_case("ssp"))
        .unwrap_or(false);
    let tmp;
    let (ssd_path, base, shown): (PathBuf, PathBuf, PathBuf) = if is_ssp {
        tmp = tempfile::Builder::new()
            .prefix("gos-ssp-")
            .tempdir()
            .map_err(|e| Error::io(std::env::temp_dir(), e))?;
        unzip(path, tmp.path())?;
        let ssd = tmp.path().join("SystemStructure.ssd");
        if !ssd.is_file() {
            return Err(Error::archive(
                path,
                "no SystemStructure.ssd in the SSP archive",
            ));
        }
        (
            ssd,
            tmp.path().to_path_buf(),
            path.join("SystemStructure.ssd"),
        )
    } else {
        let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
        let base = if base.as_os_str().is_empty() {
            PathBuf::from(".")
        } else {
            base
        };
        (path.to_path_buf(), base, path.to_path_buf())
    };
    let text = std::fs::read_to_string(&ssd_path).map_err(|e| Error::io(&shown, e))?;
    let ssd = Ssd::parse(&text, &shown, &base)?;
    for r in replacements {
        if !ssd.components.iter().any(|c| c.name == r.component) {
            return Err(Error::system(format!(
                "--replace {}={}: the system has no component {} (components: {})",
                r.component,
                r.fmu.display(),
                r.component,
                ssd.components
                    .iter()
                    .map(|c| c.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            )));
        }
    }
    let mut fmus: BTreeMap<String, Arc<Fmu>> = BTreeMap::new();
    // Each component's FMU (a replaced component no longer shares its source's).
    let mut comp_fmu: BTreeMap<String, Arc<Fmu>> = BTreeMap::new();
    let mut builder = SystemBuilder::new();
    for c in &ssd.components {
        if let Some(r) = replacements.iter().find(|r| r.component == c.name) {
            let label = format!("--replace {}={}", r.component, r.fmu.display());
            let fmu = Fmu::load(&r.fmu).map_err(|e| Error::system(format!("{label}: {e}")))?;
            // Every variable of this component that a connection names must exist in the
            // replacement (SSP connections name connectors, but the master accepts variables).
            let missing: Vec<&str> = ssd
                .connections
                .iter()
                .flat_map(|k| {
                    [
                        (k.start_element == c.name).then_some(k.start_connector.as_str()),
                        (k.end_element == c.name).then_some(k.end_connector.as_str()),
                    ]
                })
                .flatten()
                .filter(|v| fmu.md.variable(v).is_none())
                .collect::<BTreeSet<_>>()
                .into_iter()
                .collect();
            if !missing.is_empty() {
                return Err(Error::system(format!(
                    "{label}: FMU {} lacks the connected variables {} of component {}",
                    fmu.md.model_name,
                    missing.join(", "),
                    c.name
                )));
            }
            let mut kept = c.clone();
            kept.connectors
                .retain(|k| fmu.md.variable(&k.name).is_some());
            check_connectors(&kept, &fmu).map_err(|e| Error::system(format!("{label}: {e}")))?;
            kept.parameters.retain(|prm| {
                let has = fmu.md.variable(&prm.name).is_some();
                if !has {
                    eprintln!(
                        "warning: {label}: parameter binding {}.{} dropped: FMU {} has no variable {}",
                        c.name, prm.name, fmu.md.model_name, prm.name
                    );
                }
                has
            });
            fmus.insert(r.fmu.display().to_string(), fmu.clone());
            comp_fmu.insert(c.name.clone(), fmu.clone());
            builder.component(&c.name, fmu.clone());
            bind_parameters(&mut builder, &kept, &fmu)?;
            continue;
        }
        let fmu = match fmus.get(&c.source) {
            Some(f) => f.clone(),
            None => {
                let src = c.source.strip_prefix("file:").unwrap_or(&c.source);
                let file = base.join(src);
                if !file.exists() {
                    return Err(Error::system(format!(
                        "component {}: source \"{}\" not found ({})",
                        c.name,
                        c.source,
                        file.display()
                    )));
                }
                let f = Fmu::load(&file)
                    .map_err(|e| Error::system(format!("component {}: {e}", c.name)))?;
                fmus.insert(c.source.clone(), f.clone());
                f
            }
        };
        check_connectors(c, &fmu)?;
        comp_fmu.insert(c.name.clone(), fmu.clone());
        builder.component(&c.name, fmu.clone());
        bind_parameters(&mut builder, c, &fmu)?;
    }
    let fmu_of = |el: &str| comp_fmu.get(el);
    for con in &ssd.connections {
        let label = format!(
            "connection {}.{} -> {}.{} (line {})",
            con.start_element, con.start_connector, con.end_element, con.end_connector, con.line
        );
        for (el, conn) in [
            (&con.start_element, &con.start_connector),
            (&con.end_element, &con.end_connector),
        ] {
            let fmu = fmu_of(el)
                .ok_or_else(|| Error::system(format!("{label}: unknown component \"{el}\"")))?;
            if fmu.md.variable(conn).is_none() {
                return Err(Error::system(format!(
                    "{label}: component {el} has no variable \"{conn}\""
                )));
            }
        }
        // SSP 1.0 section 5.3.4: values between connectors of different units are converted
        // unless suppressUnitConversion; this master does not convert, so it refuses.
        {
            let unit = |el: &str, conn: &str| {
                fmu_of(el)
                    .unwrap()
                    .md
                    .variable(conn)
                    .and_then(|v| v.unit.clone())
            };
            let (su, eu) = (
                unit(&con.start_element, &con.start_connector),
                unit(&con.end_element, &con.end_connector),
            );
            if let (Some(a), Some(b)) = (&su, &eu) {
                if a != b && !con.suppress_unit_conversion {
                    return Err(Error::Xml {
                        path: shown.clone(),
                        line: Some(con.line),
                        message: format!(
                            "{label}: the units differ ({a} and {b}); unit conversion is not supported (with suppressUnitConversion=\"true\" the values pass unconverted, a LinearTransformation can convert them)"
                        ),
                    });
                }
            }
        }
        match &con.transformation {
            None => {
                builder.connect(
                    &con.start_element,
                    &con.start_connector,
                    &con.end_element,
                    &con.end_connector,
                );
            }
            Some((t, line)) => {
                let var = |el: &str, conn: &str| {
                    let fmu = fmu_of(el).unwrap();
                    (fmu.md.variable(conn).unwrap().clone(), fmu.clone())
                };
                let at = |m: String| Error::Xml {
                    path: shown.clone(),
                    line: Some(*line),
                    message: format!("{label}: {}: {m}", t.element()),
                };
                let (sv, sf) = var(&con.start_element, &con.start_connector);
                let (ev, ef) = var(&con.end_element, &con.end_connector);
                let resolved = resolve_transformation(t, (&sv, &sf), (&ev, &ef)).map_err(at)?;
                builder.connect_with(
                    &con.start_element,
                    &con.start_connector,
                    &con.end_element,
                    &con.end_connector,
                    resolved,
                );
            }
        }
    }
    if let Some(t) = ssd.start_time {
        builder.start_time(t);
    }
    if let Some(t) = ssd.stop_time {
        builder.stop_time(t);
    }
    if let Some(h) = ssd.execution.step_size {
        builder.step_size(h);
    }
    if let Some(a) = &ssd.execution.algorithm {
        builder.algorithm(a.clone());
    }
    if let Some(o) = &ssd.execution.order {
        builder.order(o.clone());
    }
    Ok(LoadedSsp { ssd, fmus, builder })
}

/// The engine's form of a connection's transformation, checked against the types of the
/// variables it connects (SSP 1.0 section 5.6.2: LinearTransformation for Real connectors,
/// each mapping for its own type; Enumeration items are looked up by name in each FMU's
/// enumeration type).
fn resolve_transformation(
    t: &Transformation,
    (sv, sf): (&ScalarVariable, &Fmu),
    (ev, ef): (&ScalarVariable, &Fmu),
) -> std::result::Result<Transform, String> {
    let need = |ty: VarType, enumeration: bool| -> std::result::Result<(), String> {
        for v in [sv, ev] {
            if v.ty != ty || v.is_enumeration != enumeration {
                return Err(format!(
                    "applies to {} connectors, but {} is {}",
                    if enumeration {
                        "Enumeration"
                    } else {
                        type_name(ty)
                    },
                    v.name,
                    if v.is_enumeration {
                        "Enumeration"
                    } else {
                        type_name(v.ty)
                    }
                ));
            }
        }
        Ok(())
    };
    Ok(match t {
        Transformation::Linear { factor, offset } => {
            need(VarType::Real, false)?;
            Transform::Linear {
                factor: *factor,
                offset: *offset,
            }
        }
        Transformation::Boolean(m) => {
            need(VarType::Boolean, false)?;
            Transform::BooleanMap(m.clone())
        }
        Transformation::Integer(m) => {
            need(VarType::Integer, false)?;
            Transform::IntegerMap(m.clone())
        }
        Transformation::Enumeration(m) => {
            need(VarType::Integer, true)?;
            let items = |v: &ScalarVariable, f: &Fmu| {
                f.md.enumeration_items(v).map(<[_]>::to_vec).ok_or_else(|| {
                    format!(
                        "{} has no enumeration type \"{}\" in its model description",
                        v.name,
                        v.declared_type.as_deref().unwrap_or("")
                    )
                })
            };
            let (si, ei) = (items(sv, sf)?, items(ev, ef)?);
            let value = |items: &[(String, i32)], v: &ScalarVariable, name: &str| {
                items
                    .iter()
                    .find(|(n, _)| n == name)
                    .map(|x| x.1)
                    .ok_or_else(|| {
                        format!(
                            "\"{name}\" is not an item of {}'s enumeration {}",
                            v.name,
                            v.declared_type.as_deref().unwrap_or("")
                        )
                    })
            };
            let mut out = Vec::new();
            for (a, b) in m {
                out.push((value(&si, sv, a)?, value(&ei, ev, b)?));
            }
            Transform::IntegerMap(out)
        }
    })
}

/// Sets a component's parameter bindings on the builder (enumeration items by name).
fn bind_parameters(builder: &mut SystemBuilder, c: &SsdComponent, fmu: &Fmu) -> Result<()> {
    for prm in &c.parameters {
        let at = |m: String| Error::Xml {
            path: prm.path.clone(),
            line: Some(prm.line),
            message: format!("component {}: parameter {}: {m}", c.name, prm.name),
        };
        let var = fmu
            .md
            .variable(&prm.name)
            .ok_or_else(|| at("the FMU has no variable of that name".into()))?;
        let value = if prm.value.enumeration {
            let Value::String(item) = &prm.value.value else {
                unreachable!("enumeration values are item names")
            };
            let items = fmu
                .md
                .enumeration_items(var)
                .filter(|_| var.is_enumeration)
                .ok_or_else(|| {
                    at("an ssv:Enumeration value needs an Enumeration variable".into())
                })?;
            Value::Integer(
                items
                    .iter()
                    .find(|(n, _)| n == item)
                    .ok_or_else(|| {
                        at(format!(
                            "\"{item}\" is not an item of enumeration {}",
                            var.declared_type.as_deref().unwrap_or("")
                        ))
                    })?
                    .1,
            )
        } else {
            prm.value.value.clone()
        };
        builder.set(&c.name, &prm.name, value);
    }
    Ok(())
}

fn check_connectors(c: &SsdComponent, fmu: &Fmu) -> Result<()> {
    for con in &c.connectors {
        let v = fmu.md.variable(&con.name).ok_or_else(|| {
            Error::system(format!(
                "component {}: connector {} is not a variable of FMU {}",
                c.name, con.name, fmu.md.model_name
            ))
        })?;
        let ok = matches!(
            (con.kind, v.causality),
            (ConnectorKind::Input, Causality::Input)
                | (ConnectorKind::Output, Causality::Output)
                | (ConnectorKind::Parameter, Causality::Parameter)
                | (
                    ConnectorKind::CalculatedParameter,
                    Causality::CalculatedParameter
                )
        );
        if !ok {
            return Err(Error::system(format!(
                "component {}: connector {} has kind {} but the FMU variable has causality {}",
                c.name,
                con.name,
                con.kind.name(),
                causality_name(v.causality)
            )));
        }
        if let Some(t) = con.ty {
            if t != v.ty {
                return Err(Error::system(format!(
                    "component {}: connector {} has type {} but the FMU variable is {}",
                    c.name,
                    con.name,
                    type_name(t),
                    type_name(v.ty)
                )));
            }
        }
    }
    Ok(())
}
