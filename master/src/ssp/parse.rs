//! Reading an SSD: `Ssd::parse`, its systems, components and connectors, collected into a
//! [`Flat`] for flattening.

use super::context::{prefix_name, P};
use super::flatten::{Edge, End, Flat};
use super::*;
use crate::error::{Error, Result};
use crate::import::model_description::VarType;
use crate::xmltree::{self, Element};
use std::collections::BTreeMap;
use std::path::Path;

pub(super) fn type_of(el: &Element) -> Option<VarType> {
    el.children.iter().find_map(|c| match c.name.as_str() {
        "Real" => Some(VarType::Real),
        "Integer" | "Enumeration" => Some(VarType::Integer),
        "Boolean" => Some(VarType::Boolean),
        "String" => Some(VarType::String),
        _ => None,
    })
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
            unresolved: flat.unresolved,
        })
    }
}

/// Deepest nesting of `<ssd:System>`s accepted (the XML depth bound applies too).
pub(super) const MAX_SYSTEM_DEPTH: usize = 32;

impl P<'_> {
    /// Collects one system (SSP 1.0 section 5.3.3, a System is an Element: it has
    /// Connectors, Elements, Connections and ParameterBindings) into `flat`, its elements
    /// named with `prefix`.
    pub(super) fn system(
        &self,
        sys: &Element,
        prefix: &str,
        flat: &mut Flat,
        depth: usize,
    ) -> Result<()> {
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
                self.bind(prm, prefix, &comps, &systems, flat);
            }
        }
        Ok(())
    }

    pub(super) fn kind(&self, c: &Element, owner: &str) -> Result<ConnectorKind> {
        let k = self.req(c, "kind")?;
        Ok(match ConnectorKind::from_name(k) {
            Some(kind) => kind,
            None => {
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

    pub(super) fn component(&self, el: &Element) -> Result<SsdComponent> {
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
        // SSP 1.0 section 5.3.2: CoSimulation, ModelExchange (integrated by the master between
        // communication points) or any; ScheduledExecution is FMI 3.0's.
        let implementation = match el.attr("implementation") {
            None | Some("any") => None,
            Some(i) => Some(crate::InterfaceType::from_name(i).ok_or_else(|| {
                self.err(
                    el.line,
                    format!("component {name}: implementation=\"{i}\" is not supported (only CoSimulation, ModelExchange or any)"),
                )
            })?),
        };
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
            implementation,
            line: el.line,
        })
    }
}
