//! `master validate FILE.fmu|.ssp|.ssd`: every problem of an FMU or a system, one line each.
//!
//! For an FMU it checks what a model-description validator checks (FMI 2.0 section 2.2: unique
//! names, causality / variability / initial combinations, start values, ModelStructure, types
//! and units) and what only running the binary shows (a binary for this platform named after
//! the modelIdentifier, every FMI 2.0 CS function exported, `fmi2GetVersion`,
//! `fmi2GetTypesPlatform`, instantiation with the GUID). For a system (SSP 1.0) it checks the
//! components' FMUs, connectors against the FMUs' variables, connections, parameter bindings
//! and the execution-order annotation, then loads it as `simulate` would.

use crate::import::{Fmu, LogLevel};
use crate::xmltree::{self, Element};
use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::ffi::{c_char, CStr};
use std::io::Read;
use std::path::{Path, PathBuf};

/// The largest modelDescription.xml read (a hostile archive may claim anything).
const MAX_XML_BYTES: u64 = 64 << 20;
/// The largest binary extracted for the function checks.
const MAX_BINARY_BYTES: u64 = 1 << 30;

/// Validates an FMU or a system; returns the problems, each a line without the file name.
pub fn validate(path: &Path) -> Vec<String> {
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    match ext.as_str() {
        "ssp" | "ssd" => validate_system(path),
        _ => validate_fmu(path),
    }
}

// ---------------------------------------------------------------------------------------------
// Model descriptions

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Caus {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Vari {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// One ScalarVariable as far as the checks need it.
struct Var {
    name: String,
    vr: Option<u32>,
    caus: Caus,
    /// The initial attribute as written, or the default of its (causality, variability) case.
    initial: Option<&'static str>,
    ty: String,
    has_start: bool,
    derivative: Option<usize>,
    line: usize,
}

fn causality(s: &str) -> Option<Caus> {
    Some(match s {
        "parameter" => Caus::Parameter,
        "calculatedParameter" => Caus::CalculatedParameter,
        "input" => Caus::Input,
        "output" => Caus::Output,
        "local" => Caus::Local,
        "independent" => Caus::Independent,
        _ => return None,
    })
}

fn variability(s: &str) -> Option<Vari> {
    Some(match s {
        "constant" => Vari::Constant,
        "fixed" => Vari::Fixed,
        "tunable" => Vari::Tunable,
        "discrete" => Vari::Discrete,
        "continuous" => Vari::Continuous,
        _ => return None,
    })
}

/// FMI 2.0 section 2.2.7, the table of causality × variability: is the pair allowed?
fn legal_pair(c: Caus, v: Vari) -> bool {
    use {Caus::*, Vari::*};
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
fn initial_case(c: Caus, v: Vari) -> (&'static [&'static str], Option<&'static str>) {
    use {Caus::*, Vari::*};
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
fn type_element(el: &Element) -> Option<&Element> {
    el.children
        .iter()
        .find(|c| TYPES.contains(&c.name.as_str()))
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
    let at = |el: &Element| format!("modelDescription.xml:{}", el.line);
    match root.attr("fmiVersion") {
        Some("2.0") => {}
        Some(v) => p.push(format!(
            "{}: fmiVersion=\"{v}\", expected \"2.0\"",
            at(&root)
        )),
        None => p.push(format!("{}: no fmiVersion attribute", at(&root))),
    }
    for a in ["modelName", "guid"] {
        if root.attr(a).is_none_or(|v| v.trim().is_empty()) {
            p.push(format!("{}: no {a} attribute", at(&root)));
        }
    }
    match root.child("CoSimulation") {
        None => p.push(format!(
            "{}: no <CoSimulation> element: not a Co-Simulation FMU",
            at(&root)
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

    // Units and types (FMI 2.0 sections 2.2.2 and 2.2.3).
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
    let check_unit = |p: &mut Vec<String>, el: &Element, what: &str| {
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
    };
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
            check_unit(&mut p, ty, &format!("type \"{name}\""));
            if simple_types
                .insert(name.to_string(), ty.name.clone())
                .is_some()
            {
                p.push(format!("{}: type \"{name}\" is defined twice", at(st)));
            }
        }
    }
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

    // Variables (FMI 2.0 section 2.2.7).
    let mut vars: Vec<Var> = Vec::new();
    let mut names: HashMap<String, usize> = HashMap::new();
    let scalars: Vec<&Element> = root
        .child("ModelVariables")
        .map(|mv| mv.children_named("ScalarVariable").collect())
        .unwrap_or_default();
    for sv in &scalars {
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
            None => Caus::Local,
            Some(s) => causality(s).unwrap_or_else(|| {
                p.push(format!(
                    "{}: {what} has an unknown causality \"{s}\"",
                    at(sv)
                ));
                Caus::Local
            }),
        };
        let vari = match sv.attr("variability") {
            // The standard's default is continuous, which only Real variables can be.
            None if ty == "Real" || ty.is_empty() => Vari::Continuous,
            None => Vari::Discrete,
            Some(s) => variability(s).unwrap_or_else(|| {
                p.push(format!(
                    "{}: {what} has an unknown variability \"{s}\"",
                    at(sv)
                ));
                Vari::Continuous
            }),
        };
        if vari == Vari::Continuous && !ty.is_empty() && ty != "Real" {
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
        let needs_start = matches!(initial, Some("exact" | "approx")) || caus == Caus::Input;
        if needs_start && !has_start && ty_el.is_some() {
            p.push(format!("{}: {what} has no start value", at(sv)));
        }
        if has_start && initial == Some("calculated") {
            p.push(format!(
                "{}: {what} has initial=\"calculated\" but a start value",
                at(sv)
            ));
        }
        if has_start && caus == Caus::Independent {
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
                check_unit(&mut p, e, &what);
            }
            if let Some(d) = e.attr("derivative") {
                match d.trim().parse::<usize>() {
                    Ok(k) if (1..=scalars.len()).contains(&k) => derivative = Some(k),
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
        vars.push(Var {
            name,
            vr,
            caus,
            initial,
            ty,
            has_start,
            derivative,
            line: sv.line,
        });
    }

    // Aliases share a value reference and a base type; at most one of them has a start value
    // (FMI 2.0 section 2.2.7, attribute valueReference).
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

    // ModelStructure (FMI 2.0 section 2.2.8).
    let ms = root.child("ModelStructure");
    if ms.is_none() {
        p.push(format!("{}: no <ModelStructure>", at(&root)));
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
        if v.caus == Caus::Output && !listed.contains(&(i + 1)) {
            p.push(format!(
                "modelDescription.xml:{}: output \"{}\" is missing from <ModelStructure><Outputs>",
                v.line, v.name
            ));
        }
    }
    for (k, u) in &outputs {
        if vars[k - 1].caus != Caus::Output {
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
        if (v.caus == Caus::Output && approx_or_calc(v)) || v.caus == Caus::CalculatedParameter {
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
    p
}

fn is_c_identifier(s: &str) -> bool {
    let mut c = s.chars();
    c.next()
        .is_some_and(|f| f.is_ascii_alphabetic() || f == '_')
        && c.all(|x| x.is_ascii_alphanumeric() || x == '_')
}

// ---------------------------------------------------------------------------------------------
// FMU archives and binaries

fn read_limited(r: impl Read, limit: u64) -> std::io::Result<Vec<u8>> {
    let mut out = Vec::new();
    r.take(limit + 1).read_to_end(&mut out)?;
    if out.len() as u64 > limit {
        return Err(std::io::Error::other(format!("larger than {limit} bytes")));
    }
    Ok(out)
}

/// Validates a `.fmu` archive (or an unpacked FMU folder).
pub fn validate_fmu(path: &Path) -> Vec<String> {
    let mut p = Vec::new();
    let (xml, binary): (String, Option<PathBuf>);
    let tmp = match tempfile::Builder::new().prefix("gos-validate-").tempdir() {
        Ok(t) => t,
        Err(e) => return vec![format!("cannot create a temporary folder: {e}")],
    };
    let id_of = |xml: &str| {
        xmltree::parse(xml, Path::new("modelDescription.xml"))
            .ok()
            .and_then(|r| {
                r.child("CoSimulation")
                    .and_then(|c| c.attr("modelIdentifier").map(str::to_string))
            })
    };
    if path.is_dir() {
        match std::fs::read_to_string(path.join("modelDescription.xml")) {
            Ok(t) => xml = t,
            Err(e) => return vec![format!("modelDescription.xml: {e}")],
        }
        binary = id_of(&xml).map(|id| {
            path.join("binaries")
                .join("linux64")
                .join(format!("{id}.so"))
        });
    } else {
        let file = match std::fs::File::open(path) {
            Ok(f) => f,
            Err(e) => return vec![format!("cannot open: {e}")],
        };
        let mut zip = match zip::ZipArchive::new(file) {
            Ok(z) => z,
            Err(e) => return vec![format!("not a zip archive: {e}")],
        };
        let names: Vec<String> = zip.file_names().map(str::to_string).collect();
        for n in &names {
            if n.contains('\\') {
                p.push(format!("the archive path \"{n}\" contains a backslash"));
            }
        }
        xml = match zip.by_name("modelDescription.xml") {
            Ok(f) => match read_limited(f, MAX_XML_BYTES) {
                Ok(b) => match String::from_utf8(b) {
                    Ok(s) => s,
                    Err(_) => return vec!["modelDescription.xml is not UTF-8".into()],
                },
                Err(e) => return vec![format!("modelDescription.xml: {e}")],
            },
            Err(_) => return vec!["no modelDescription.xml at the root of the archive".into()],
        };
        binary = match id_of(&xml) {
            None => None,
            Some(id) => {
                let want = format!("binaries/linux64/{id}.so");
                if names.contains(&want) {
                    let out = tmp.path().join(format!("{id}.so"));
                    let r = zip
                        .by_name(&want)
                        .map_err(std::io::Error::other)
                        .and_then(|f| read_limited(f, MAX_BINARY_BYTES))
                        .and_then(|b| std::fs::write(&out, b));
                    match r {
                        Ok(()) => Some(out),
                        Err(e) => {
                            p.push(format!("{want}: {e}"));
                            None
                        }
                    }
                } else {
                    let found: Vec<&String> = names
                        .iter()
                        .filter(|n| n.starts_with("binaries/") && !n.ends_with('/'))
                        .collect();
                    p.push(format!(
                        "no binary {want} for modelIdentifier \"{id}\" ({})",
                        if found.is_empty() {
                            "the archive has no binaries".to_string()
                        } else {
                            format!(
                                "binaries found: {}",
                                found
                                    .iter()
                                    .map(|s| s.as_str())
                                    .collect::<Vec<_>>()
                                    .join(", ")
                            )
                        }
                    ));
                    None
                }
            }
        };
    }
    p.extend(check_model_description(&xml));
    let Some(so) = binary else {
        return p;
    };
    if !so.is_file() {
        p.push(format!("no binary {}", so.display()));
        return p;
    }
    let binary_ok = check_binary(&so, &mut p);
    let md_ok = p.is_empty();
    if binary_ok && md_ok {
        // The master's own loader: unpacks, loads, and instantiates with the GUID.
        match Fmu::load(path) {
            Err(e) => p.push(format!("loading as a master would: {e}")),
            Ok(fmu) => match fmu.instantiate("validate", LogLevel::Quiet) {
                Ok(inst) => drop(inst),
                Err(e) => p.push(format!(
                    "fmi2Instantiate with the model description's GUID failed: {e}"
                )),
            },
        }
    }
    p
}

/// The binary's exported functions and version strings; true if instantiation can be tried.
fn check_binary(so: &Path, p: &mut Vec<String>) -> bool {
    // SAFETY: loading an FMU binary runs its initialisers, as any master does.
    let lib = match unsafe { libloading::Library::new(so) } {
        Ok(l) => l,
        Err(e) => {
            let reason = std::error::Error::source(&e)
                .map(|s| format!(": {s}"))
                .unwrap_or_default();
            let hint = if reason.contains("undefined symbol: Py")
                || reason.contains("undefined symbol: _Py")
            {
                " (the FMU needs libpython: pass --preload with the path of libpython3.x.so)"
            } else {
                ""
            };
            p.push(format!("the binary cannot be loaded: {e}{reason}{hint}"));
            return false;
        }
    };
    // Every function must be exported, supported or not (FMI 2.0 sections 2.1 and 4.2).
    let missing = crate::import::missing_functions(&lib);
    if !missing.is_empty() {
        p.push(format!(
            "the binary does not export {} (FMI 2.0 requires every function, supported or not)",
            missing.join(", ")
        ));
    }
    type StrFn = unsafe extern "C" fn() -> *const c_char;
    for (f, want) in [
        ("fmi2GetVersion", "2.0"),
        ("fmi2GetTypesPlatform", "default"),
    ] {
        // SAFETY: both functions take nothing and return a static C string (FMI 2.0 2.1.4).
        let got = unsafe {
            lib.get::<StrFn>(format!("{f}\0").as_bytes())
                .ok()
                .map(|g| g())
                .filter(|s| !s.is_null())
                .map(|s| CStr::from_ptr(s).to_string_lossy().into_owned())
        };
        match got {
            Some(v) if v == want => {}
            Some(v) => p.push(format!("{f}() returns \"{v}\", expected \"{want}\"")),
            None if missing.contains(&f) => {}
            None => p.push(format!("{f}() returns NULL")),
        }
    }
    missing.is_empty()
}

// ---------------------------------------------------------------------------------------------
// Systems

/// Validates a `.ssp` archive or a bare `.ssd` (next to its FMUs).
pub fn validate_system(path: &Path) -> Vec<String> {
    let tmp;
    let (ssd_path, base) = if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("ssp"))
    {
        tmp = match tempfile::Builder::new().prefix("gos-validate-").tempdir() {
            Ok(t) => t,
            Err(e) => return vec![format!("cannot create a temporary folder: {e}")],
        };
        if let Err(e) = crate::import::unzip(path, tmp.path()) {
            return vec![e.to_string()];
        }
        (
            tmp.path().join("SystemStructure.ssd"),
            tmp.path().to_path_buf(),
        )
    } else {
        let base = path
            .parent()
            .filter(|b| !b.as_os_str().is_empty())
            .map(Path::to_path_buf)
            .unwrap_or_else(|| PathBuf::from("."));
        (path.to_path_buf(), base)
    };
    let text = match std::fs::read_to_string(&ssd_path) {
        Ok(t) => t,
        Err(e) => return vec![format!("SystemStructure.ssd: {e}")],
    };
    let root = match xmltree::parse(&text, Path::new("SystemStructure.ssd")) {
        Ok(r) => r,
        Err(e) => return vec![e.to_string()],
    };
    let Some(system) = root.child("System") else {
        return vec![format!("SystemStructure.ssd:{}: no <System>", root.line)];
    };
    let mut v = SystemCheck {
        base,
        problems: Vec::new(),
        components: BTreeSet::new(),
    };
    v.system(system, "");
    if v.problems.is_empty() {
        // What the loader finds beyond these checks (values, .ssv and .ssm files, mappings).
        if let Err(e) = crate::ssp::load(path) {
            v.problems.push(format!("loading as simulate would: {e}"));
        }
    }
    v.problems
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
                self.problems.push(format!(
                    "{}: system parameter binding {name} names no connector of the system or variable of its elements",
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
                    if kind != vc && !(kind == "parameter" && vc == "calculatedParameter") {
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
                    self.problems.push(format!(
                        "{}: component {name}: parameter binding {pn} is not a variable of its FMU",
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
            let source_ok = match sw {
                "own" => matches!(sk.kind.as_str(), "input" | "parameter" | "inout"),
                "system" => matches!(sk.kind.as_str(), "output" | "calculatedParameter" | "inout"),
                _ => matches!(
                    sk.kind.as_str(),
                    "output" | "parameter" | "calculatedParameter" | "inout"
                ),
            };
            if !source_ok {
                self.problems.push(format!(
                    "{}: connection {sn} → {dn} starts at a connector of kind {}, which gives no value here",
                    at(con),
                    if sk.kind.is_empty() { "(none)" } else { &sk.kind }
                ));
            }
            let sink_ok = match dw {
                "own" => matches!(dk.kind.as_str(), "output" | "calculatedParameter" | "inout"),
                _ => matches!(dk.kind.as_str(), "input" | "parameter" | "inout"),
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
