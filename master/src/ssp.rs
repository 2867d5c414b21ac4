//! SSP 1.0 system structure descriptions: `.ssp` archives with `SystemStructure.ssd`, or a
//! bare `.ssd` next to its FMUs.
//!
//! Supported: one `<System>` with `<Elements>` of `<Component>`s (FMUs), `<Connectors>`
//! (kind checked against the FMU variable's causality, type against its type),
//! `<Connections>` between components, inline `<ParameterBindings>` (and `.ssv` files named
//! by `source`), `<DefaultExperiment>`, and this project's execution annotation
//! (`org.gos.execution`: algorithm, order, step size). Unknown annotations are ignored.
//! Connections to the system's own connectors (empty `startElement`/`endElement`) and nested
//! systems are rejected with a clear message.

use crate::error::{Error, Result};
use crate::fmu::{unzip, Fmu};
use crate::md::{causality_name, parse_value, type_name, Causality, Value, VarType};
use crate::system::{Algorithm, SystemBuilder};
use crate::xmltree::{self, Element};
use std::collections::BTreeMap;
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
    /// The type element (`ssc:Real`...), if given.
    pub ty: Option<VarType>,
    pub line: usize,
}

/// One `<Component>`.
#[derive(Clone, Debug, PartialEq)]
pub struct SsdComponent {
    pub name: String,
    pub source: String,
    pub connectors: Vec<Connector>,
    /// Parameter values from its bindings: (variable name, value), in file order.
    pub parameters: Vec<(String, Value)>,
    pub line: usize,
}

/// One `<Connection>`.
#[derive(Clone, Debug, PartialEq)]
pub struct SsdConnection {
    pub start_element: String,
    pub start_connector: String,
    pub end_element: String,
    pub end_connector: String,
    pub line: usize,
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
    /// Where `.ssv` sources are resolved.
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

impl Ssd {
    /// Parses SSD text. `path` names the file in errors; `base` is the folder `.ssv` sources
    /// are resolved against.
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
        let mut components = Vec::new();
        if let Some(elements) = system.child("Elements") {
            for el in &elements.children {
                match el.name.as_str() {
                    "Component" => components.push(p.component(el)?),
                    "System" => {
                        return Err(p.err(
                            el.line,
                            format!(
                            "nested system \"{}\" is not supported (flatten it into one system)",
                            el.attr("name").unwrap_or("")
                        ),
                        ))
                    }
                    "SignalDictionaryReference" => {
                        return Err(p.err(el.line, "signal dictionaries are not supported".into()))
                    }
                    _ => {}
                }
            }
        }
        let mut connections = Vec::new();
        if let Some(cons) = system.child("Connections") {
            for c in cons.children_named("Connection") {
                let con = SsdConnection {
                    start_element: c.attr("startElement").unwrap_or("").to_string(),
                    start_connector: p.req(c, "startConnector")?.to_string(),
                    end_element: c.attr("endElement").unwrap_or("").to_string(),
                    end_connector: p.req(c, "endConnector")?.to_string(),
                    line: c.line,
                };
                if con.start_element.is_empty() || con.end_element.is_empty() {
                    return Err(p.err(
                        c.line,
                        format!(
                            "connection {}.{} -> {}.{}: connections to the system's own connectors (empty startElement/endElement) are not supported; connect the components directly",
                            con.start_element, con.start_connector, con.end_element, con.end_connector
                        ),
                    ));
                }
                connections.push(con);
            }
        }
        // System-level parameter bindings name `component.variable`.
        if let Some(pb) = system.child("ParameterBindings") {
            for (name, value, line) in p.bindings(pb)? {
                let comp = components
                    .iter_mut()
                    .find(|c| name.starts_with(&format!("{}.", c.name)))
                    .ok_or_else(|| {
                        p.err(
                            line,
                            format!("system parameter binding {name}: no component of that name"),
                        )
                    })?;
                let var = name[comp.name.len() + 1..].to_string();
                comp.parameters.push((var, value));
            }
        }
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
            components,
            connections,
            start_time,
            stop_time,
            execution,
        })
    }
}

impl P<'_> {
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
        let mut connectors = Vec::new();
        if let Some(cs) = el.child("Connectors") {
            for c in cs.children_named("Connector") {
                let cname = self.req(c, "name")?.to_string();
                let kind = match self.req(c, "kind")? {
                    "input" => ConnectorKind::Input,
                    "output" => ConnectorKind::Output,
                    "parameter" => ConnectorKind::Parameter,
                    "calculatedParameter" => ConnectorKind::CalculatedParameter,
                    "inout" => ConnectorKind::InOut,
                    k => {
                        return Err(self.err(
                            c.line,
                            format!("component {name}: connector {cname}: unknown kind \"{k}\""),
                        ))
                    }
                };
                connectors.push(Connector {
                    name: cname,
                    kind,
                    ty: type_of(c),
                    line: c.line,
                });
            }
        }
        let parameters = match el.child("ParameterBindings") {
            Some(pb) => self
                .bindings(pb)?
                .into_iter()
                .map(|(n, v, _)| (n, v))
                .collect(),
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

    /// (name with prefix, value, line) of every parameter of every binding.
    fn bindings(&self, pb: &Element) -> Result<Vec<(String, Value, usize)>> {
        let mut out = Vec::new();
        for b in pb.children_named("ParameterBinding") {
            let prefix = b.attr("prefix").unwrap_or("");
            let set_owned;
            let set = if let Some(src) = b.attr("source").filter(|s| !s.is_empty()) {
                let file = self.base.join(src.strip_prefix("file:").unwrap_or(src));
                let text = std::fs::read_to_string(&file).map_err(|e| Error::io(&file, e))?;
                set_owned = xmltree::parse(&text, &file)?;
                let sub = P {
                    path: &file,
                    base: self.base,
                };
                sub.parameter_set(&set_owned, prefix, &mut out)?;
                continue;
            } else {
                b.child("ParameterValues")
                    .and_then(|v| v.child("ParameterSet"))
            };
            if let Some(set) = set {
                self.parameter_set(set, prefix, &mut out)?;
            }
        }
        Ok(out)
    }

    fn parameter_set(
        &self,
        set: &Element,
        prefix: &str,
        out: &mut Vec<(String, Value, usize)>,
    ) -> Result<()> {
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
            let name = format!("{prefix}{}", self.req(p, "name")?);
            let (ty, el) = p
                .children
                .iter()
                .find_map(|c| {
                    let ty = match c.name.as_str() {
                        "Real" => VarType::Real,
                        "Integer" | "Enumeration" => VarType::Integer,
                        "Boolean" => VarType::Boolean,
                        "String" => VarType::String,
                        _ => return None,
                    };
                    Some((ty, c))
                })
                .ok_or_else(|| {
                    self.err(
                        p.line,
                        format!("parameter {name}: no value element (ssv:Real, ...)"),
                    )
                })?;
            let text = self.req(el, "value")?;
            let v = parse_value(ty, text)
                .map_err(|m| self.err(el.line, format!("parameter {name}: {m}")))?;
            out.push((name, v, p.line));
        }
        Ok(())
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
    let mut fmus: BTreeMap<String, Arc<Fmu>> = BTreeMap::new();
    let mut builder = SystemBuilder::new();
    for c in &ssd.components {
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
        builder.component(&c.name, fmu);
        for (var, v) in &c.parameters {
            if fmus[&c.source].md.variable(var).is_none() {
                return Err(Error::system(format!(
                    "component {}: parameter binding names unknown variable \"{var}\"",
                    c.name
                )));
            }
            builder.set(&c.name, var, v.clone());
        }
    }
    for con in &ssd.connections {
        let label = format!(
            "connection {}.{} -> {}.{} (line {})",
            con.start_element, con.start_connector, con.end_element, con.end_connector, con.line
        );
        for (el, conn) in [
            (&con.start_element, &con.start_connector),
            (&con.end_element, &con.end_connector),
        ] {
            let comp = ssd
                .components
                .iter()
                .find(|c| &c.name == el)
                .ok_or_else(|| Error::system(format!("{label}: unknown component \"{el}\"")))?;
            let fmu = &fmus[&comp.source];
            if fmu.md.variable(conn).is_none() {
                return Err(Error::system(format!(
                    "{label}: component {el} has no variable \"{conn}\""
                )));
            }
        }
        builder.connect(
            &con.start_element,
            &con.start_connector,
            &con.end_element,
            &con.end_connector,
        );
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
