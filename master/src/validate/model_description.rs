//! Model-description checks (FMI 2.0 section 2.2), each part of the description by its own
//! function: the root's attributes, units and types, the variables, aliases and the
//! ModelStructure. Problems come in document order, one line each.

use crate::xmltree::{self, Element};
use fmi2_abi::{Causality, Variability};
use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::Path;

/// One ScalarVariable as far as the checks need it.
struct Var {
    name: String,
    vr: Option<u32>,
    caus: Causality,
    /// The initial attribute as written, or the default of its (causality, variability) case.
    initial: Option<&'static str>,
    ty: String,
    has_start: bool,
    derivative: Option<usize>,
    line: usize,
}

/// FMI 2.0 section 2.2.7, the table of causality × variability: is the pair allowed?
fn legal_pair(c: Causality, v: Variability) -> bool {
    use {Causality::*, Variability::*};
    matches!(
        (c, v),
        (Parameter | CalculatedParameter, Fixed | Tunable)
            | (Input, Discrete | Continuous)
            | (Output, Constant | Discrete | Continuous)
            | (Local, _)
            | (Independent, Continuous)
    )
}

/// FMI 2.0 section 2.2.7, the table of initial: the allowed values and the default of the
/// (causality, variability) case (cases A to E of the standard); `None` allowed = must be absent.
fn initial_case(c: Causality, v: Variability) -> (&'static [&'static str], Option<&'static str>) {
    use {Causality::*, Variability::*};
    match (c, v) {
        (Output | Local, Constant) => (&["exact"], Some("exact")),
        (Parameter, Fixed | Tunable) => (&["exact"], Some("exact")),
        (CalculatedParameter | Local, Fixed | Tunable) => {
            (&["calculated", "approx"], Some("calculated"))
        }
        (Input, _) | (Independent, _) => (&[], None),
        _ => (&["exact", "approx", "calculated"], Some("calculated")),
    }
}

const TYPES: [&str; 5] = ["Real", "Integer", "Boolean", "String", "Enumeration"];

/// The type element (`<Real>`, `<Integer>`, ...) of a ScalarVariable, SimpleType or Connector.
pub(super) fn type_element(el: &Element) -> Option<&Element> {
    el.children
        .iter()
        .find(|c| TYPES.contains(&c.name.as_str()))
}

/// Where an element is, for a problem's line.
fn at(el: &Element) -> String {
    format!("modelDescription.xml:{}", el.line)
}

/// The problems of a model description's text (FMI 2.0 section 2.2), each with its line.
pub fn check_model_description(text: &str) -> Vec<String> {
    let mut p = Vec::new();
    let root = match xmltree::parse(text, Path::new("modelDescription.xml")) {
        Ok(r) => r,
        Err(e) => return vec![e.to_string()],
    };
    if root.name != "fmiModelDescription" {
        p.push(format!(
            "modelDescription.xml:{}: the root element is <{}>, not <fmiModelDescription>",
            root.line, root.name
        ));
        return p;
    }
    check_root(&root, &mut p);
    let units = unit_definitions(&root, &mut p);
    let simple_types = type_definitions(&root, &units, &mut p);
    check_log_categories(&root, &mut p);
    let vars = model_variables(&root, &units, &simple_types, &mut p);
    check_aliases(&vars, &mut p);
    check_model_structure(&root, &vars, &mut p);
    p
}

/// The root's attributes, `<CoSimulation>` and `<DefaultExperiment>`.
fn check_root(root: &Element, p: &mut Vec<String>) {
    match root.attr("fmiVersion") {
        Some("2.0") => {}
        Some(v) => p.push(format!(
            "{}: fmiVersion=\"{v}\", expected \"2.0\"",
            at(root)
        )),
        None => p.push(format!("{}: no fmiVersion attribute", at(root))),
    }
    for a in ["modelName", "guid"] {
        if root.attr(a).is_none_or(|v| v.trim().is_empty()) {
            p.push(format!("{}: no {a} attribute", at(root)));
        }
    }
    match root.child("CoSimulation") {
        None => p.push(format!(
            "{}: no <CoSimulation> element: not a Co-Simulation FMU",
            at(root)
        )),
        Some(cs) => match cs.attr("modelIdentifier") {
            None => p.push(format!("{}: <CoSimulation> has no modelIdentifier", at(cs))),
            Some(id) if !is_c_identifier(id) => p.push(format!(
                "{}: modelIdentifier \"{id}\" is not a valid C identifier (FMI 2.0 2.2.1)",
                at(cs)
            )),
            Some(_) => {}
        },
    }
    if let Some(de) = root.child("DefaultExperiment") {
        let num = |a: &str| de.attr(a).map(|v| (v, v.trim().parse::<f64>()));
        let mut vals = BTreeMap::new();
        for a in ["startTime", "stopTime", "tolerance", "stepSize"] {
            match num(a) {
                Some((v, Err(_))) => p.push(format!(
                    "{}: DefaultExperiment {a}=\"{v}\" is not a number",
                    at(de)
                )),
                Some((_, Ok(x))) => {
                    vals.insert(a, x);
                }
                None => {}
            }
        }
        if let (Some(s), Some(e)) = (vals.get("startTime"), vals.get("stopTime")) {
            if e < s {
                p.push(format!(
                    "{}: DefaultExperiment stopTime {e} < startTime {s}",
                    at(de)
                ));
            }
        }
        for a in ["tolerance", "stepSize"] {
            if vals.get(a).is_some_and(|x| x.is_nan() || *x <= 0.0) {
                p.push(format!("{}: DefaultExperiment {a} must be > 0", at(de)));
            }
        }
    }
}

/// The units (FMI 2.0 section 2.2.2): each unit's display units.
fn unit_definitions(root: &Element, p: &mut Vec<String>) -> HashMap<String, BTreeSet<String>> {
    let mut units: HashMap<String, BTreeSet<String>> = HashMap::new();
    if let Some(ud) = root.child("UnitDefinitions") {
        for u in ud.children_named("Unit") {
            let Some(name) = u.attr("name") else {
                p.push(format!("{}: <Unit> has no name", at(u)));
                continue;
            };
            let displays = u
                .children_named("DisplayUnit")
                .filter_map(|d| d.attr("name").map(str::to_string))
                .collect();
            if units.insert(name.to_string(), displays).is_some() {
                p.push(format!("{}: unit \"{name}\" is defined twice", at(u)));
            }
        }
    }
    units
}

/// The unit and display unit of a type element exist.
fn check_unit(
    units: &HashMap<String, BTreeSet<String>>,
    p: &mut Vec<String>,
    el: &Element,
    what: &str,
) {
    if let Some(u) = el.attr("unit") {
        match units.get(u) {
            None => p.push(format!(
                "{}: the unit \"{u}\" of {what} is not defined in <UnitDefinitions>",
                at(el)
            )),
            Some(displays) => {
                if let Some(d) = el.attr("displayUnit") {
                    if !displays.contains(d) {
                        p.push(format!(
                                "{}: the display unit \"{d}\" of {what} is not a <DisplayUnit> of \"{u}\"",
                                at(el)
                            ));
                    }
                }
            }
        }
    } else if let Some(d) = el.attr("displayUnit") {
        p.push(format!(
            "{}: {what} has displayUnit \"{d}\" but no unit",
            at(el)
        ));
    }
}

/// The simple types (FMI 2.0 section 2.2.3): each type's base type element.
fn type_definitions(
    root: &Element,
    units: &HashMap<String, BTreeSet<String>>,
    p: &mut Vec<String>,
) -> HashMap<String, String> {
    let mut simple_types: HashMap<String, String> = HashMap::new();
    if let Some(td) = root.child("TypeDefinitions") {
        for st in td.children_named("SimpleType") {
            let Some(name) = st.attr("name") else {
                p.push(format!("{}: <SimpleType> has no name", at(st)));
                continue;
            };
            let Some(ty) = type_element(st) else {
                p.push(format!("{}: type \"{name}\" has no type element", at(st)));
                continue;
            };
            check_unit(units, p, ty, &format!("type \"{name}\""));
            if simple_types
                .insert(name.to_string(), ty.name.clone())
                .is_some()
            {
                p.push(format!("{}: type \"{name}\" is defined twice", at(st)));
            }
        }
    }
    simple_types
}

/// Log categories are declared once each.
fn check_log_categories(root: &Element, p: &mut Vec<String>) {
    let mut categories = BTreeSet::new();
    if let Some(lc) = root.child("LogCategories") {
        for c in lc.children_named("Category") {
            if let Some(n) = c.attr("name") {
                if !categories.insert(n) {
                    p.push(format!("{}: log category \"{n}\" is declared twice", at(c)));
                }
            }
        }
    }
}

/// The variables (FMI 2.0 section 2.2.7), each checked on its own; names unique.
fn model_variables(
    root: &Element,
    units: &HashMap<String, BTreeSet<String>>,
    simple_types: &HashMap<String, String>,
    p: &mut Vec<String>,
) -> Vec<Var> {
    // Variables (FMI 2.0 section 2.2.7).
    let mut names: HashMap<String, usize> = HashMap::new();
    let scalars: Vec<&Element> = root
        .child("ModelVariables")
        .map(|mv| mv.children_named("ScalarVariable").collect())
        .unwrap_or_default();
    scalars
        .iter()
        .map(|sv| scalar_variable(sv, scalars.len(), &mut names, units, simple_types, p))
        .collect()
}

/// One `<ScalarVariable>` of `count`: name, value reference, type element, causality,
/// variability, initial, start value, declared type, unit, derivative, min and max.
fn scalar_variable(
    sv: &Element,
    count: usize,
    names: &mut HashMap<String, usize>,
    units: &HashMap<String, BTreeSet<String>>,
    simple_types: &HashMap<String, String>,
    p: &mut Vec<String>,
) -> Var {
    let name = sv.attr("name").unwrap_or("").to_string();
    let what = format!("variable \"{name}\"");
    if name.is_empty() {
        p.push(format!("{}: a <ScalarVariable> has no name", at(sv)));
    } else if name.chars().any(|c| c.is_control()) {
        p.push(format!(
            "{}: the name of {what} contains a control character",
            at(sv)
        ));
    }
    if let Some(first) = names.insert(name.clone(), sv.line) {
        if !name.is_empty() {
            p.push(format!(
                "{}: the variable name \"{name}\" is not unique (also at line {first})",
                at(sv)
            ));
        }
    }
    let vr = match sv.attr("valueReference").map(|v| v.trim().parse::<u32>()) {
        Some(Ok(v)) => Some(v),
        Some(Err(_)) => {
            p.push(format!(
                "{}: {what} has a valueReference that is not an unsigned integer",
                at(sv)
            ));
            None
        }
        None => {
            p.push(format!("{}: {what} has no valueReference", at(sv)));
            None
        }
    };
    let type_els: Vec<&Element> = sv
        .children
        .iter()
        .filter(|c| TYPES.contains(&c.name.as_str()))
        .collect();
    let ty_el = match type_els.as_slice() {
        [one] => Some(*one),
        [] => {
            p.push(format!(
                "{}: {what} has no type element (Real, Integer, ...)",
                at(sv)
            ));
            None
        }
        _ => {
            p.push(format!("{}: {what} has more than one type element", at(sv)));
            Some(type_els[0])
        }
    };
    let ty = ty_el.map(|e| e.name.clone()).unwrap_or_default();
    let caus = match sv.attr("causality") {
        None => Causality::Local,
        Some(s) => Causality::from_name(s).unwrap_or_else(|| {
            p.push(format!(
                "{}: {what} has an unknown causality \"{s}\"",
                at(sv)
            ));
            Causality::Local
        }),
    };
    let vari = match sv.attr("variability") {
        // The standard's default is continuous, which only Real variables can be.
        None if ty == "Real" || ty.is_empty() => Variability::Continuous,
        None => Variability::Discrete,
        Some(s) => Variability::from_name(s).unwrap_or_else(|| {
            p.push(format!(
                "{}: {what} has an unknown variability \"{s}\"",
                at(sv)
            ));
            Variability::Continuous
        }),
    };
    if vari == Variability::Continuous && !ty.is_empty() && ty != "Real" {
        p.push(format!(
            "{}: {what} is of type {ty} and cannot be continuous (only Real variables can)",
            at(sv)
        ));
    }
    if !legal_pair(caus, vari) {
        p.push(format!(
            "{}: {what}: causality=\"{}\" with variability=\"{}\" is not allowed (FMI 2.0 2.2.7)",
            at(sv),
            sv.attr("causality").unwrap_or("local"),
            sv.attr("variability").unwrap_or("continuous")
        ));
    }
    let (allowed, default) = initial_case(caus, vari);
    let initial = match sv.attr("initial") {
        None => default,
        Some(i) => {
            if allowed.is_empty() {
                p.push(format!(
                    "{}: {what} must not have an initial attribute (causality {:?})",
                    at(sv),
                    caus
                ));
                None
            } else if let Some(a) = allowed.iter().find(|a| **a == i) {
                Some(*a)
            } else {
                p.push(format!(
                    "{}: {what}: initial=\"{i}\" is not allowed for this causality and variability (allowed: {})",
                    at(sv),
                    allowed.join(", ")
                ));
                default
            }
        }
    };
    let has_start = ty_el.is_some_and(|e| e.attr("start").is_some());
    let needs_start = matches!(initial, Some("exact" | "approx")) || caus == Causality::Input;
    if needs_start && !has_start && ty_el.is_some() {
        p.push(format!("{}: {what} has no start value", at(sv)));
    }
    if has_start && initial == Some("calculated") {
        p.push(format!(
            "{}: {what} has initial=\"calculated\" but a start value",
            at(sv)
        ));
    }
    if has_start && caus == Causality::Independent {
        p.push(format!(
            "{}: {what} is independent but has a start value",
            at(sv)
        ));
    }
    let mut derivative = None;
    if let Some(e) = ty_el {
        if let Some(dt) = e.attr("declaredType") {
            match simple_types.get(dt) {
                None => p.push(format!(
                    "{}: the declared type \"{dt}\" of {what} is not defined",
                    at(e)
                )),
                Some(t) if *t != ty => p.push(format!(
                    "{}: {what} is {ty} but its declared type \"{dt}\" is {t}",
                    at(e)
                )),
                _ => {}
            }
        }
        if ty == "Real" {
            check_unit(units, p, e, &what);
        }
        if let Some(d) = e.attr("derivative") {
            match d.trim().parse::<usize>() {
                Ok(k) if (1..=count).contains(&k) => derivative = Some(k),
                _ => p.push(format!(
                    "{}: {what}: derivative=\"{d}\" is not the index of a variable",
                    at(e)
                )),
            }
        }
        if let (Some(mn), Some(mx)) = (e.attr("min"), e.attr("max")) {
            if let (Ok(a), Ok(b)) = (mn.trim().parse::<f64>(), mx.trim().parse::<f64>()) {
                if a > b {
                    p.push(format!("{}: {what} has min {a} > max {b}", at(e)));
                }
            }
        }
    }
    Var {
        name,
        vr,
        caus,
        initial,
        ty,
        has_start,
        derivative,
        line: sv.line,
    }
}

/// Aliases share a value reference and a base type; at most one of them has a start value
/// (FMI 2.0 section 2.2.7, attribute valueReference).
fn check_aliases(vars: &[Var], p: &mut Vec<String>) {
    let mut alias_start: HashMap<(u32, &str), &Var> = HashMap::new();
    for v in vars.iter().filter(|v| v.has_start) {
        if let Some(vr) = v.vr {
            let base = if v.ty == "Enumeration" {
                "Integer"
            } else {
                v.ty.as_str()
            };
            if let Some(first) = alias_start.insert((vr, base), v) {
                p.push(format!(
                    "modelDescription.xml:{}: \"{}\" and \"{}\" (line {}) are aliases (value reference {vr}) and both have a start value",
                    v.line, v.name, first.name, first.line
                ));
            }
        }
    }
}

/// The ModelStructure (FMI 2.0 section 2.2.8): its lists' indices and dependencies, every
/// output in Outputs, Derivatives only of derivatives, and exactly the initial unknowns.
fn check_model_structure(root: &Element, vars: &[Var], p: &mut Vec<String>) {
    // ModelStructure (FMI 2.0 section 2.2.8).
    let ms = root.child("ModelStructure");
    if ms.is_none() {
        p.push(format!("{}: no <ModelStructure>", at(root)));
    }
    let list = |name: &str| -> (Vec<(usize, &Element)>, Option<&Element>) {
        let Some(el) = ms.and_then(|m| m.child(name)) else {
            return (Vec::new(), None);
        };
        let mut out = Vec::new();
        for u in el.children_named("Unknown") {
            match u.attr("index").map(|s| s.trim().parse::<usize>()) {
                Some(Ok(k)) if (1..=vars.len()).contains(&k) => out.push((k, u)),
                _ => {}
            }
        }
        (out, Some(el))
    };
    for name in ["Outputs", "Derivatives", "InitialUnknowns"] {
        let Some(el) = ms.and_then(|m| m.child(name)) else {
            continue;
        };
        let mut last = 0;
        for u in el.children_named("Unknown") {
            let k = match u.attr("index").map(|s| s.trim().parse::<usize>()) {
                Some(Ok(k)) if (1..=vars.len()).contains(&k) => k,
                _ => {
                    p.push(format!(
                        "{}: <{name}><Unknown index=\"{}\"> is not the index of a variable",
                        at(u),
                        u.attr("index").unwrap_or("")
                    ));
                    continue;
                }
            };
            if k <= last {
                p.push(format!(
                    "{}: <{name}> is not ordered by index ({k} after {last})",
                    at(u)
                ));
            }
            last = k;
            let deps = u.attr("dependencies").map(|d| {
                d.split_whitespace()
                    .map(|x| {
                        x.parse::<usize>()
                            .ok()
                            .filter(|i| (1..=vars.len()).contains(i))
                    })
                    .collect::<Vec<_>>()
            });
            if deps.as_ref().is_some_and(|d| d.iter().any(Option::is_none)) {
                p.push(format!(
                    "{}: <{name}> dependencies of \"{}\" name a variable that does not exist",
                    at(u),
                    vars[k - 1].name
                ));
            }
            let kinds = u
                .attr("dependenciesKind")
                .map(|d| d.split_whitespace().count());
            match (deps.as_ref().map(Vec::len), kinds) {
                (None, Some(_)) => p.push(format!(
                    "{}: <{name}> of \"{}\" has dependenciesKind without dependencies",
                    at(u),
                    vars[k - 1].name
                )),
                (Some(a), Some(b)) if a != b => p.push(format!(
                    "{}: <{name}> of \"{}\": {a} dependencies but {b} dependenciesKind",
                    at(u),
                    vars[k - 1].name
                )),
                _ => {}
            }
        }
    }
    let (outputs, _) = list("Outputs");
    let listed: BTreeSet<usize> = outputs.iter().map(|(k, _)| *k).collect();
    for (i, v) in vars.iter().enumerate() {
        if v.caus == Causality::Output && !listed.contains(&(i + 1)) {
            p.push(format!(
                "modelDescription.xml:{}: output \"{}\" is missing from <ModelStructure><Outputs>",
                v.line, v.name
            ));
        }
    }
    for (k, u) in &outputs {
        if vars[k - 1].caus != Causality::Output {
            p.push(format!(
                "{}: <Outputs> lists \"{}\", which is not an output",
                at(u),
                vars[k - 1].name
            ));
        }
    }
    let (derivs, _) = list("Derivatives");
    for (k, u) in &derivs {
        if vars[k - 1].derivative.is_none() {
            p.push(format!(
                "{}: <Derivatives> lists \"{}\", which has no derivative attribute",
                at(u),
                vars[k - 1].name
            ));
        }
    }
    // InitialUnknowns: exactly the outputs with initial approx or calculated, the calculated
    // parameters, and the states and derivatives with initial approx or calculated.
    let approx_or_calc = |v: &Var| matches!(v.initial, Some("approx" | "calculated"));
    let mut expected = BTreeSet::new();
    for (i, v) in vars.iter().enumerate() {
        if (v.caus == Causality::Output && approx_or_calc(v))
            || v.caus == Causality::CalculatedParameter
        {
            expected.insert(i + 1);
        }
    }
    for (k, _) in &derivs {
        for j in [Some(*k), vars[k - 1].derivative].into_iter().flatten() {
            if approx_or_calc(&vars[j - 1]) {
                expected.insert(j);
            }
        }
    }
    let (initial, initial_el) = list("InitialUnknowns");
    let got: BTreeSet<usize> = initial.iter().map(|(k, _)| *k).collect();
    if let (None, Some(ms), false) = (initial_el, ms, expected.is_empty()) {
        let names: Vec<&str> = expected.iter().map(|k| vars[k - 1].name.as_str()).collect();
        p.push(format!(
            "{}: no <InitialUnknowns>, but these must be listed there: {}",
            at(ms),
            names.join(", ")
        ));
    } else {
        for k in expected.difference(&got) {
            p.push(format!(
                "modelDescription.xml:{}: \"{}\" (initial {}) is missing from <InitialUnknowns>",
                vars[k - 1].line,
                vars[k - 1].name,
                vars[k - 1].initial.unwrap_or("-")
            ));
        }
        for (k, u) in &initial {
            if !expected.contains(k) {
                p.push(format!(
                    "{}: <InitialUnknowns> lists \"{}\", which is not an initial unknown (initial {})",
                    at(u),
                    vars[k - 1].name,
                    vars[k - 1].initial.unwrap_or("-")
                ));
            }
        }
    }
}

fn is_c_identifier(s: &str) -> bool {
    let mut c = s.chars();
    c.next()
        .is_some_and(|f| f.is_ascii_alphabetic() || f == '_')
        && c.all(|x| x.is_ascii_alphanumeric() || x == '_')
}
