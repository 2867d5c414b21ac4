//! Systems (SSP 1.0): the components' FMUs, connectors against their variables, connections,
//! parameter bindings and the execution-order annotation, then loading as `simulate` would.

use super::binary::read_limited;
use super::model_description::type_element;
use super::*;
use crate::ssp::{ConnectorKind, ConnectorOwner};

/// Validates a `.ssp` archive or a bare `.ssd` (next to its FMUs). Parameters of a parameter
/// set that name nothing of the system are warnings, every one listed (SSP 1.0 section 5.3.5:
/// they are ignored).
pub fn validate_system(path: &Path) -> Findings {
    let problems = |p: Vec<String>| Findings {
        problems: p,
        warnings: Vec::new(),
    };
    let file = match crate::ssp::SsdFile::open(path, crate::import::DEFAULT_UNPACK_LIMIT) {
        Ok(f) => f,
        Err(e) => return problems(vec![e.to_string()]),
    };
    let (text, base) = (&file.text, file.base.clone());
    let root = match xmltree::parse(text, Path::new("SystemStructure.ssd")) {
        Ok(r) => r,
        Err(e) => return problems(vec![e.to_string()]),
    };
    let Some(system) = root.child("System") else {
        return problems(vec![format!(
            "SystemStructure.ssd:{}: no <System>",
            root.line
        )]);
    };
    let mut v = SystemCheck {
        base,
        problems: Vec::new(),
        warnings: Vec::new(),
        components: BTreeSet::new(),
    };
    v.system(system, "");
    if v.problems.is_empty() {
        // What the loader finds beyond these checks (values, .ssv and .ssm files, mappings);
        // its list of ignored parameters is complete, so it replaces the inline checks'.
        match crate::ssp::load(path) {
            Err(e) => v.problems.push(format!("loading as simulate would: {e}")),
            Ok(loaded) => {
                v.warnings = loaded
                    .ignored
                    .iter()
                    .flat_map(|g| {
                        g.names.iter().map(move |n| {
                            format!("{}: parameter {n} names no variable of the system: ignored (SSP 1.0 section 5.3.5)", g.set)
                        })
                    })
                    .collect();
            }
        }
    }
    Findings {
        problems: v.problems,
        warnings: v.warnings,
    }
}

/// A connector: its kind and type element ("" where the SSD gives none).
#[derive(Clone, Debug)]
struct Connector {
    kind: String,
    ty: String,
}

/// What a connection end can be inside one system: its own connector, a component's, or a
/// nested system's.
enum Elem {
    Component(HashMap<String, Connector>),
    System(HashMap<String, Connector>),
}

struct SystemCheck {
    base: PathBuf,
    problems: Vec<String>,
    warnings: Vec<String>,
    /// Flattened names (`inner.c`) of every component.
    components: BTreeSet<String>,
}

fn at(el: &Element) -> String {
    format!("SystemStructure.ssd:{}", el.line)
}

fn connectors_of(el: &Element) -> HashMap<String, Connector> {
    el.child("Connectors")
        .map(|cs| {
            cs.children_named("Connector")
                .map(|k| {
                    let ty = type_element(k).map(|t| t.name.clone()).unwrap_or_default();
                    (
                        k.attr("name").unwrap_or("").to_string(),
                        Connector {
                            kind: k.attr("kind").unwrap_or("").to_string(),
                            ty,
                        },
                    )
                })
                .collect()
        })
        .unwrap_or_default()
}

/// Names a ParameterBinding's inline ParameterSet gives values to (none for an external
/// `source` or with a ParameterMapping: the loader resolves those).
fn binding_names(el: &Element) -> Vec<(String, &Element)> {
    let mut out = Vec::new();
    for pb in el
        .child("ParameterBindings")
        .iter()
        .flat_map(|b| b.children_named("ParameterBinding"))
    {
        if pb.attr("source").is_some() || pb.child("ParameterMapping").is_some() {
            continue;
        }
        let params = pb
            .child("ParameterValues")
            .and_then(|pv| pv.child("ParameterSet"))
            .and_then(|ps| ps.child("Parameters"));
        for prm in params.iter().flat_map(|ps| ps.children_named("Parameter")) {
            let name = prm.attr("name").unwrap_or("");
            let name = pb
                .attr("prefix")
                .map(|pre| name.strip_prefix(pre).unwrap_or(name))
                .unwrap_or(name);
            out.push((name.to_string(), prm));
        }
    }
    out
}

impl SystemCheck {
    /// Checks one system (SSP 1.0 section 5.3) and returns the names a binding of its parent
    /// may give values to: its connectors and, below them, `element.name` of its elements.
    fn system(&mut self, system: &Element, prefix: &str) -> BTreeSet<String> {
        let own = connectors_of(system);
        let mut addressable: BTreeSet<String> = own.keys().cloned().collect();
        let mut elems: HashMap<String, Elem> = HashMap::new();
        let children: Vec<&Element> = system
            .child("Elements")
            .map(|e| e.children.iter().collect())
            .unwrap_or_default();
        for c in children {
            let Some(name) = c.attr("name") else {
                self.problems
                    .push(format!("{}: a <{}> has no name", at(c), c.name));
                continue;
            };
            if elems.contains_key(name) {
                self.problems
                    .push(format!("{}: element name \"{name}\" is not unique", at(c)));
            }
            match c.name.as_str() {
                "Component" => {
                    let full = format!("{prefix}{name}");
                    let vars = self.component(c, &full);
                    let mut conns = connectors_of(c);
                    for (k, v) in vars.iter().flatten() {
                        addressable.insert(format!("{name}.{k}"));
                        conns.entry(k.clone()).or_insert(Connector {
                            kind: v.1.clone(),
                            ty: v.0.clone(),
                        });
                    }
                    self.components.insert(full);
                    elems.insert(name.to_string(), Elem::Component(conns));
                }
                "System" => {
                    let inner = self.system(c, &format!("{prefix}{name}."));
                    addressable.extend(inner.into_iter().map(|n| format!("{name}.{n}")));
                    elems.insert(name.to_string(), Elem::System(connectors_of(c)));
                }
                _ => {}
            }
        }
        self.connections(system, &own, &elems);
        for (name, prm) in binding_names(system) {
            if !addressable.contains(&name) {
                self.warnings.push(format!(
                    "{}: system parameter binding {name} names no connector of the system or variable of its elements: ignored (SSP 1.0 section 5.3.5)",
                    at(prm)
                ));
            }
        }
        self.execution_order(system);
        addressable
    }

    /// One component: its FMU, its connectors against the FMU's variables, its bindings.
    /// Returns the FMU's variables (None if the FMU cannot be read).
    fn component(&mut self, c: &Element, name: &str) -> Option<HashMap<String, (String, String)>> {
        let Some(src) = c.attr("source") else {
            self.problems
                .push(format!("{}: component {name} has no source", at(c)));
            return None;
        };
        let file = self.base.join(src.strip_prefix("file:").unwrap_or(src));
        if !file.is_file() {
            self.problems.push(format!(
                "{}: component {name}: source \"{src}\" not found",
                at(c)
            ));
            return None;
        }
        for prob in validate_fmu(&file) {
            self.problems
                .push(format!("component {name} ({src}): {prob}"));
        }
        let vars = fmu_variables(&file)?;
        for k in c
            .child("Connectors")
            .iter()
            .flat_map(|cs| cs.children_named("Connector"))
        {
            let cn = k.attr("name").unwrap_or("");
            let kind = k.attr("kind").unwrap_or("");
            let ty = type_element(k).map(|t| t.name.as_str()).unwrap_or("");
            match vars.get(cn) {
                None => self.problems.push(format!(
                    "{}: component {name}: connector {cn} is not a variable of its FMU",
                    at(k)
                )),
                Some((vty, vc)) => {
                    let enum_as_int = ty == "Enumeration" && vty == "Integer";
                    if !ty.is_empty() && ty != vty && !enum_as_int {
                        self.problems.push(format!(
                            "{}: component {name}: connector {cn} is {ty} but the FMU's variable is {vty}",
                            at(k)
                        ));
                    }
                    // The loader's rule: the kind is the causality's.
                    let fits = match (
                        ConnectorKind::from_name(kind),
                        fmi2_abi::Causality::from_name(vc),
                    ) {
                        (Some(k), Some(c)) => k.fits(c),
                        _ => false,
                    };
                    if !fits {
                        self.problems.push(format!(
                            "{}: component {name}: connector {cn} has kind {kind} but the FMU's variable has causality {vc}",
                            at(k)
                        ));
                    }
                }
            }
        }
        let mapped = c.child("ParameterBindings").is_some_and(|b| {
            b.children_named("ParameterBinding")
                .any(|pb| pb.child("ParameterMapping").is_some())
        });
        if !mapped {
            for (pn, prm) in binding_names(c) {
                if !vars.contains_key(&pn) {
                    self.warnings.push(format!(
                        "{}: component {name}: parameter binding {pn} is not a variable of its FMU: ignored (SSP 1.0 section 5.3.5)",
                        at(prm)
                    ));
                }
            }
        }
        Some(vars)
    }

    /// Connections of one system: both ends exist, types match, values flow from a source
    /// (a component's output or parameter, the system's own input or parameter, a nested
    /// system's output) to a sink (an input or parameter of a component or nested system, the
    /// system's own output), and each sink is fed once.
    fn connections(
        &mut self,
        system: &Element,
        own: &HashMap<String, Connector>,
        elems: &HashMap<String, Elem>,
    ) {
        let mut fed: HashMap<(String, String), usize> = HashMap::new();
        let Some(cons) = system.child("Connections") else {
            return;
        };
        for con in cons.children_named("Connection") {
            let mut ends = Vec::new();
            for (what, e, c) in [
                ("start", "startElement", "startConnector"),
                ("end", "endElement", "endConnector"),
            ] {
                let el = con.attr(e).unwrap_or("").to_string();
                let cn = con.attr(c).unwrap_or("").to_string();
                let shown = if el.is_empty() {
                    cn.clone()
                } else {
                    format!("{el}.{cn}")
                };
                let found = if el.is_empty() {
                    own.get(&cn).map(|k| (k.clone(), "own"))
                } else {
                    match elems.get(&el) {
                        None => {
                            self.problems.push(format!(
                                "{}: connection {what} {shown}: no element {el}",
                                at(con)
                            ));
                            ends.push(None);
                            continue;
                        }
                        Some(Elem::Component(k)) => k.get(&cn).map(|k| (k.clone(), "component")),
                        Some(Elem::System(k)) => k.get(&cn).map(|k| (k.clone(), "system")),
                    }
                };
                if found.is_none() {
                    self.problems.push(format!(
                        "{}: connection {what} {shown}: {} has no connector {cn}",
                        at(con),
                        if el.is_empty() {
                            "the system".to_string()
                        } else {
                            el.clone()
                        }
                    ));
                }
                ends.push(found.map(|f| (f, el, cn, shown)));
            }
            let (Some(Some((s, _, _, sn))), Some(Some((d, de, dc, dn)))) =
                (ends.first().cloned(), ends.get(1).cloned())
            else {
                continue;
            };
            let ((sk, sw), (dk, dw)) = (s, d);
            if !sk.ty.is_empty() && !dk.ty.is_empty() && sk.ty != dk.ty {
                let ints = ["Integer", "Enumeration"];
                if !(ints.contains(&sk.ty.as_str()) && ints.contains(&dk.ty.as_str())) {
                    self.problems.push(format!(
                        "{}: connection {sn} → {dn}: {} cannot feed {}",
                        at(con),
                        sk.ty,
                        dk.ty
                    ));
                }
            }
            let owner = |w: &str| match w {
                "own" => ConnectorOwner::System,
                "system" => ConnectorOwner::Subsystem,
                _ => ConnectorOwner::Component,
            };
            let source_ok =
                ConnectorKind::from_name(&sk.kind).is_some_and(|k| k.gives_value(owner(sw)));
            if !source_ok {
                self.problems.push(format!(
                    "{}: connection {sn} → {dn} starts at a connector of kind {}, which gives no value here",
                    at(con),
                    if sk.kind.is_empty() { "(none)" } else { &sk.kind }
                ));
            }
            let sink_ok = match (
                ConnectorKind::from_name(&sk.kind),
                ConnectorKind::from_name(&dk.kind),
            ) {
                (Some(from), Some(to)) => to.takes_value(owner(dw), from, owner(sw)),
                // A source of no kind is reported above, once.
                (None, Some(_)) => true,
                (_, None) => false,
            };
            if !sink_ok {
                self.problems.push(format!(
                    "{}: connection {sn} → {dn} ends at a connector of kind {}, which takes no value here",
                    at(con),
                    if dk.kind.is_empty() { "(none)" } else { &dk.kind }
                ));
            }
            if let Some(first) = fed.insert((de, dc), con.line) {
                self.problems.push(format!(
                    "{}: {dn} is fed twice (also by the connection at line {first})",
                    at(con)
                ));
            }
        }
    }

    /// The execution-order annotation names existing (flattened) components.
    fn execution_order(&mut self, system: &Element) {
        let Some(anns) = system.child("Annotations") else {
            return;
        };
        for a in anns.children_named("Annotation") {
            for el in &a.children {
                let Some(order) = el.attr("order") else {
                    continue;
                };
                for name in order
                    .split([',', ' '])
                    .map(str::trim)
                    .filter(|n| !n.is_empty())
                {
                    if !self.components.contains(name) {
                        self.problems.push(format!(
                            "{}: the execution order names {name}, which is not a component",
                            at(el)
                        ));
                    }
                }
            }
        }
    }
}

/// name → (type element, causality) of an FMU's variables, from its model description.
fn fmu_variables(fmu: &Path) -> Option<HashMap<String, (String, String)>> {
    let xml = if fmu.is_dir() {
        std::fs::read_to_string(fmu.join("modelDescription.xml")).ok()?
    } else {
        let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).ok()?).ok()?;
        let f = zip.by_name("modelDescription.xml").ok()?;
        String::from_utf8(read_limited(f, MAX_XML_BYTES).ok()?).ok()?
    };
    let root = xmltree::parse(&xml, Path::new("modelDescription.xml")).ok()?;
    let mut out = HashMap::new();
    for sv in root
        .child("ModelVariables")?
        .children_named("ScalarVariable")
    {
        let ty = type_element(sv).map(|c| c.name.clone()).unwrap_or_default();
        out.insert(
            sv.attr("name")?.to_string(),
            (ty, sv.attr("causality").unwrap_or("local").to_string()),
        );
    }
    Some(out)
}
