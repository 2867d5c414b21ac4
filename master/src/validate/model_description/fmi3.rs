//! FMI 3.0 model descriptions (FMI 3.0 section 2.4), walked over the same XML tree as FMI 2.0:
//! the root's attributes and `<CoSimulation>`, the typed type definitions, each variable's
//! schema-level attributes (FMI 3.0 section 2.4.7 and the standard's XSD), names and value
//! references unique, the causality / variability / initial tables, start values, `<Dimension>`
//! references and the ModelStructure ([`super::model_structure3`]). The units, log categories,
//! `<DefaultExperiment>` and the causality tables are FMI 2.0's, shared.

use super::at;
use super::definitions::{
    check_default_experiment, check_log_categories, check_unit, is_c_identifier, unit_definitions,
};
use super::model_structure3::check_model_structure3;
use super::variables::initial_case;
use crate::xmltree::Element;
use fmi2_abi::fmi3::Fmi3Type;
use fmi2_abi::{Causality, Variability};
use std::collections::{BTreeSet, HashMap};

/// One FMI 3.0 variable as far as the cross-references and the ModelStructure need it.
pub(super) struct Var3 {
    pub(super) name: String,
    pub(super) vr: Option<u32>,
    pub(super) ty: Fmi3Type,
    /// `structuralParameter` counts as `parameter` here: the tables treat them alike.
    pub(super) caus: Causality,
    pub(super) structural: bool,
    pub(super) vari: Variability,
    /// The initial attribute as written, or the default of its (causality, variability) case.
    pub(super) initial: Option<&'static str>,
    /// The `derivative` attribute: the value reference of the state.
    pub(super) derivative: Option<u32>,
    /// The `clocks` attribute is present.
    pub(super) clocked: bool,
    pub(super) line: usize,
}

/// A `<...Type>` of `<TypeDefinitions>`: its variable type and, for enumerations, the items'
/// values.
struct TypeDef {
    ty: Fmi3Type,
    items: BTreeSet<i64>,
}

/// The problems of an FMI 3.0 model description's root element and everything in it.
pub(super) fn check_model_description3(root: &Element, p: &mut Vec<String>) {
    check_root3(root, p);
    let units = unit_definitions(root, p);
    let types = type_definitions3(root, &units, p);
    check_log_categories(root, p);
    let vars = model_variables3(root, &units, &types, p);
    check_model_structure3(root, &vars, p);
}

const BOOLEAN_NAMES: [&str; 4] = ["true", "false", "1", "0"];

fn is_boolean(s: &str) -> bool {
    BOOLEAN_NAMES.contains(&s.trim())
}

/// The root's attributes, `<CoSimulation>` and `<ModelExchange>` (FMI 3.0 sections 2.4.1, 3.3
/// and 4.2.4).
fn check_root3(root: &Element, p: &mut Vec<String>) {
    match root.attr("fmiVersion").map(str::trim) {
        Some(v) if v == "3.0" || v.starts_with("3.0.") || v.starts_with("3.0-") => {}
        Some(v) => p.push(format!(
            "{}: fmiVersion=\"{v}\", expected \"3.0\"",
            at(root)
        )),
        None => p.push(format!("{}: no fmiVersion attribute", at(root))),
    }
    for a in ["modelName", "instantiationToken"] {
        if root.attr(a).is_none_or(|v| v.trim().is_empty()) {
            p.push(format!(
                "{}: no {a} attribute (required, FMI 3.0 section 2.4.1)",
                at(root)
            ));
        }
    }
    if let Some(c) = root.attr("variableNamingConvention") {
        if c != "flat" && c != "structured" {
            p.push(format!(
                "{}: variableNamingConvention=\"{c}\" is neither \"flat\" nor \"structured\"",
                at(root)
            ));
        }
    }
    // FMI 3.0 sections 3.3 and 4.2.4: the interface elements share modelIdentifier and the
    // capability flags; the master runs Co-Simulation and Model Exchange.
    let interfaces: Vec<&Element> = ["CoSimulation", "ModelExchange"]
        .iter()
        .filter_map(|n| root.child(n))
        .collect();
    if interfaces.is_empty() {
        p.push(format!(
            "{}: neither <CoSimulation> nor <ModelExchange>: not an FMU this master runs",
            at(root)
        ));
    }
    for el in interfaces {
        let name = &el.name;
        match el.attr("modelIdentifier") {
            None => p.push(format!("{}: <{name}> has no modelIdentifier", at(el))),
            Some(id) if !is_c_identifier(id) => p.push(format!(
                "{}: modelIdentifier \"{id}\" is not a valid C identifier (FMI 3.0 section 2.4.1)",
                at(el)
            )),
            Some(_) => {}
        }
        for (k, v) in &el.attrs {
            // The capability flags are the booleans.
            let flag = ["can", "provides", "needs", "has", "might"]
                .iter()
                .any(|pre| k.starts_with(pre));
            if flag && !is_boolean(v) {
                p.push(format!("{}: <{name}> {k}=\"{v}\" is not a boolean", at(el)));
            }
        }
    }
    check_default_experiment(root, p);
}

/// The type definitions (FMI 3.0 section 2.4.3): `<Float64Type name=...>` and the like, each
/// name once, units defined, enumeration items with unique names and values.
fn type_definitions3(
    root: &Element,
    units: &HashMap<String, BTreeSet<String>>,
    p: &mut Vec<String>,
) -> HashMap<String, TypeDef> {
    let mut types = HashMap::new();
    let Some(td) = root.child("TypeDefinitions") else {
        return types;
    };
    for t in &td.children {
        let Some(ty) = t
            .name
            .strip_suffix("Type")
            .and_then(Fmi3Type::from_xml_name)
        else {
            p.push(format!(
                "{}: <{}> is not a type definition of FMI 3.0",
                at(t),
                t.name
            ));
            continue;
        };
        let Some(name) = t.attr("name") else {
            p.push(format!("{}: <{}> has no name", at(t), t.name));
            continue;
        };
        if is_float(ty) {
            check_unit(units, p, t, &format!("type \"{name}\""));
        }
        let mut items = BTreeSet::new();
        if ty == Fmi3Type::Enumeration {
            let mut item_names = BTreeSet::new();
            for it in t.children_named("Item") {
                let iname = it.attr("name").unwrap_or("");
                if !item_names.insert(iname) {
                    p.push(format!(
                        "{}: item \"{iname}\" of type \"{name}\" is defined twice",
                        at(it)
                    ));
                }
                match it.attr("value").map(|v| v.trim().parse::<i64>()) {
                    Some(Ok(v)) => {
                        if !items.insert(v) {
                            p.push(format!(
                                "{}: the value {v} of type \"{name}\" is used by two items",
                                at(it)
                            ));
                        }
                    }
                    _ => p.push(format!(
                        "{}: item \"{iname}\" of type \"{name}\" has no Int64 value",
                        at(it)
                    )),
                }
            }
            if items.is_empty() {
                p.push(format!("{}: type \"{name}\" has no <Item>", at(t)));
            }
        }
        if types
            .insert(name.to_string(), TypeDef { ty, items })
            .is_some()
        {
            p.push(format!("{}: type \"{name}\" is defined twice", at(t)));
        }
    }
    types
}

fn is_float(t: Fmi3Type) -> bool {
    matches!(t, Fmi3Type::Float32 | Fmi3Type::Float64)
}

/// The attributes every variable element may have (FMI 3.0 section 2.4.7.4).
const COMMON_ATTRS: &[&str] = &[
    "name",
    "valueReference",
    "description",
    "causality",
    "variability",
    "canHandleMultipleSetPerTimeInstant",
    "clocks",
    "intermediateUpdate",
    "previous",
    "initial",
    "declaredType",
];

/// The attributes of one type beside [`COMMON_ATTRS`] (FMI 3.0 section 2.4.7.5).
fn type_attrs(t: Fmi3Type) -> &'static [&'static str] {
    use Fmi3Type::*;
    match t {
        Float32 | Float64 => &[
            "quantity",
            "unit",
            "displayUnit",
            "relativeQuantity",
            "unbounded",
            "min",
            "max",
            "nominal",
            "start",
            "derivative",
            "reinit",
        ],
        Int8 | UInt8 | Int16 | UInt16 | Int32 | UInt32 | Int64 | UInt64 | Enumeration => {
            &["quantity", "min", "max", "start"]
        }
        Boolean => &["start"],
        String => &[],
        Binary => &["mimeType", "maxSize"],
        Clock => &[
            "canBeDeactivated",
            "priority",
            "intervalVariability",
            "intervalDecimal",
            "shiftDecimal",
            "supportsFraction",
            "resolution",
            "intervalCounter",
            "shiftCounter",
        ],
    }
}

/// Is `text` one value of type `t` in the model description's syntax? Else why not.
fn value_problem(t: Fmi3Type, text: &str) -> Option<String> {
    let s = text.trim();
    if let Some((lo, hi)) = t.integer_range() {
        return match s.parse::<i128>() {
            Ok(v) if (lo..=hi).contains(&v) => None,
            Ok(_) => Some(format!("out of the range of {}", t.xml_name())),
            Err(_) => Some("not an integer".into()),
        };
    }
    match t {
        Fmi3Type::Float32 | Fmi3Type::Float64 => {
            s.parse::<f64>().err().map(|_| "not a number".into())
        }
        Fmi3Type::Boolean => (!is_boolean(s)).then(|| "not a boolean".into()),
        Fmi3Type::Binary => (!s.len().is_multiple_of(2)
            || !s.bytes().all(|b| b.is_ascii_hexdigit()))
        .then(|| "not hexadecimal bytes".into()),
        _ => None,
    }
}

/// The variables (FMI 3.0 section 2.4.7), each checked on its own, then the references between
/// them (`<Dimension valueReference>`, `derivative`, `clocks`, `previous`).
fn model_variables3(
    root: &Element,
    units: &HashMap<String, BTreeSet<String>>,
    types: &HashMap<String, TypeDef>,
    p: &mut Vec<String>,
) -> Vec<Var3> {
    let Some(mv) = root.child("ModelVariables") else {
        p.push(format!("{}: no <ModelVariables>", at(root)));
        return Vec::new();
    };
    let mut names: HashMap<String, usize> = HashMap::new();
    let mut vrs: HashMap<u32, usize> = HashMap::new();
    let mut vars: Vec<(Var3, &Element)> = Vec::new();
    for el in &mv.children {
        let Some(ty) = Fmi3Type::from_xml_name(&el.name) else {
            if el.name != "Annotations" {
                p.push(format!(
                    "{}: <{}> is not a variable type of FMI 3.0 (Float64, Int32, ...)",
                    at(el),
                    el.name
                ));
            }
            continue;
        };
        let v = variable(el, ty, &mut names, &mut vrs, units, types, p);
        vars.push((v, el));
    }
    let independent = vars
        .iter()
        .filter(|(v, _)| v.caus == Causality::Independent)
        .count();
    if independent != 1 {
        p.push(format!(
            "{}: {independent} variables with causality=\"independent\", exactly one is required (FMI 3.0 section 2.4.7.4)",
            at(mv)
        ));
    }
    let by_vr: HashMap<u32, &Var3> = vars
        .iter()
        .filter_map(|(v, _)| v.vr.map(|r| (r, v)))
        .collect();
    for (v, el) in &vars {
        check_references(v, el, &by_vr, p);
    }
    vars.into_iter().map(|(v, _)| v).collect()
}

/// One variable element of type `ty`.
fn variable(
    el: &Element,
    ty: Fmi3Type,
    names: &mut HashMap<String, usize>,
    vrs: &mut HashMap<u32, usize>,
    units: &HashMap<String, BTreeSet<String>>,
    types: &HashMap<String, TypeDef>,
    p: &mut Vec<String>,
) -> Var3 {
    let name = el.attr("name").unwrap_or("").to_string();
    let what = format!("variable \"{name}\"");
    let tn = ty.xml_name();
    if name.is_empty() {
        p.push(format!("{}: a <{tn}> has no name", at(el)));
    } else if name.chars().any(|c| c.is_control()) {
        p.push(format!(
            "{}: the name of {what} contains a control character",
            at(el)
        ));
    }
    let mut unique_name = |n: &str, line: usize, p: &mut Vec<String>| {
        if let Some(first) = names.insert(n.to_string(), line) {
            if !n.is_empty() {
                p.push(format!(
                    "modelDescription.xml:{line}: the variable name \"{n}\" is not unique (also at line {first})"
                ));
            }
        }
    };
    unique_name(&name, el.line, p);
    for alias in el.children_named("Alias") {
        unique_name(alias.attr("name").unwrap_or(""), alias.line, p);
    }
    // The schema: only the attributes of this type.
    let allowed = type_attrs(ty);
    for (k, _) in &el.attrs {
        if !COMMON_ATTRS.contains(&k.as_str()) && !allowed.contains(&k.as_str()) {
            p.push(format!(
                "{}: {what}: attribute {k} is not allowed on <{tn}> (FMI 3.0 section 2.4.7.5)",
                at(el)
            ));
        }
    }
    let vr = match el.attr("valueReference").map(|v| v.trim().parse::<u32>()) {
        Some(Ok(v)) => {
            if let Some(first) = vrs.insert(v, el.line) {
                p.push(format!(
                    "{}: {what} has the value reference {v} of the variable at line {first} (value references are unique in FMI 3.0, section 2.4.7.4)",
                    at(el)
                ));
            }
            Some(v)
        }
        Some(Err(_)) => {
            p.push(format!(
                "{}: {what} has a valueReference that is not an unsigned 32-bit integer",
                at(el)
            ));
            None
        }
        None => {
            p.push(format!("{}: {what} has no valueReference", at(el)));
            None
        }
    };
    let caus_name = el.attr("causality").unwrap_or("local");
    let structural = caus_name == "structuralParameter";
    let caus = if structural {
        Causality::Parameter
    } else {
        Causality::from_name(caus_name).unwrap_or_else(|| {
            p.push(format!(
                "{}: {what} has an unknown causality \"{caus_name}\"",
                at(el)
            ));
            Causality::Local
        })
    };
    // The defaults as fmpy reads them: parameters fixed, Float variables continuous, the rest
    // discrete.
    let default_vari = if matches!(caus, Causality::Parameter | Causality::CalculatedParameter) {
        Variability::Fixed
    } else if is_float(ty) {
        Variability::Continuous
    } else {
        Variability::Discrete
    };
    let vari = match el.attr("variability") {
        None => default_vari,
        Some(s) => Variability::from_name(s).unwrap_or_else(|| {
            p.push(format!(
                "{}: {what} has an unknown variability \"{s}\"",
                at(el)
            ));
            default_vari
        }),
    };
    let vari_name = el.attr("variability").unwrap_or(default_vari.name());
    if vari == Variability::Continuous && !is_float(ty) {
        p.push(format!(
            "{}: {what} is of type {tn} and cannot be continuous (only Float32 and Float64 variables can)",
            at(el)
        ));
    }
    if !caus.allows(vari) {
        p.push(format!(
            "{}: {what}: causality=\"{caus_name}\" with variability=\"{vari_name}\" is not allowed (FMI 3.0 section 2.4.7.4)",
            at(el)
        ));
    }
    if ty == Fmi3Type::Clock
        && !matches!(
            caus,
            Causality::Input | Causality::Output | Causality::Local
        )
    {
        p.push(format!(
            "{}: {what} is a Clock with causality=\"{caus_name}\" (clocks are inputs, outputs or locals, FMI 3.0 section 2.4.7.5)",
            at(el)
        ));
    }
    // FMI 3.0 section 2.4.7.5, the table of initial: FMI 2.0's, except that an input's start
    // is its initial value ("exact", which may be written).
    let (allowed_initial, default_initial) = match caus {
        Causality::Input => (vec!["exact"], Some("exact")),
        _ => initial_case(caus, vari),
    };
    let initial = match el.attr("initial") {
        None => default_initial,
        Some(_) if allowed_initial.is_empty() => {
            p.push(format!(
                "{}: {what} must not have an initial attribute (causality {caus_name})",
                at(el)
            ));
            None
        }
        Some(i) => match allowed_initial.iter().find(|a| **a == i) {
            Some(a) => Some(*a),
            None => {
                p.push(format!(
                    "{}: {what}: initial=\"{i}\" is not allowed for causality=\"{caus_name}\" and variability=\"{vari_name}\" (allowed: {})",
                    at(el),
                    allowed_initial.join(", ")
                ));
                default_initial
            }
        },
    };
    let dims: Vec<&Element> = el.children_named("Dimension").collect();
    // Start values: an attribute, or <Start value> children for String and Binary.
    let starts: Vec<(String, usize)> = match ty {
        Fmi3Type::String | Fmi3Type::Binary => el
            .children_named("Start")
            .map(|s| (s.attr("value").unwrap_or("").to_string(), s.line))
            .collect(),
        _ => el
            .attr("start")
            .map(|s| {
                s.split_whitespace()
                    .map(|x| (x.to_string(), el.line))
                    .collect()
            })
            .unwrap_or_default(),
    };
    let has_start = match ty {
        Fmi3Type::String | Fmi3Type::Binary => !starts.is_empty(),
        _ => el.attr("start").is_some(),
    };
    for (s, line) in &starts {
        if let Some(why) = value_problem(ty, s) {
            p.push(format!(
                "modelDescription.xml:{line}: the start value \"{s}\" of {what} is {why}"
            ));
        }
    }
    if dims.is_empty() && starts.len() > 1 {
        p.push(format!(
            "{}: {what} is a scalar but has {} start values",
            at(el),
            starts.len()
        ));
    }
    let needs_start = ty != Fmi3Type::Clock
        && (matches!(initial, Some("exact" | "approx")) || caus == Causality::Input);
    if needs_start && !has_start {
        p.push(format!(
            "{}: {what} has no start value (required with initial=\"{}\", FMI 3.0 section 2.4.7.5)",
            at(el),
            initial.unwrap_or("exact")
        ));
    }
    if has_start && initial == Some("calculated") {
        p.push(format!(
            "{}: {what} has initial=\"calculated\" but a start value",
            at(el)
        ));
    }
    if has_start && caus == Causality::Independent {
        p.push(format!(
            "{}: {what} is independent but has a start value",
            at(el)
        ));
    }
    for a in ["min", "max", "nominal"] {
        if let Some(v) = el.attr(a) {
            if let Some(why) = value_problem(ty, v) {
                p.push(format!("{}: {what}: {a}=\"{v}\" is {why}", at(el)));
            }
        }
    }
    if let (Some(mn), Some(mx)) = (el.attr("min"), el.attr("max")) {
        if let (Ok(a), Ok(b)) = (mn.trim().parse::<f64>(), mx.trim().parse::<f64>()) {
            if a > b {
                p.push(format!("{}: {what} has min {mn} > max {mx}", at(el)));
            }
        }
    }
    for a in [
        "canHandleMultipleSetPerTimeInstant",
        "intermediateUpdate",
        "relativeQuantity",
        "unbounded",
        "reinit",
        "canBeDeactivated",
        "supportsFraction",
    ] {
        if let Some(v) = el.attr(a) {
            if !is_boolean(v) {
                p.push(format!("{}: {what}: {a}=\"{v}\" is not a boolean", at(el)));
            }
        }
    }
    match el.attr("declaredType") {
        Some(dt) => match types.get(dt) {
            None => p.push(format!(
                "{}: the declared type \"{dt}\" of {what} is not defined",
                at(el)
            )),
            Some(t) if t.ty != ty => p.push(format!(
                "{}: {what} is {tn} but its declared type \"{dt}\" is a {}Type",
                at(el),
                t.ty.xml_name()
            )),
            Some(t) if ty == Fmi3Type::Enumeration => {
                for (s, line) in &starts {
                    if let Ok(v) = s.parse::<i64>() {
                        if !t.items.contains(&v) {
                            p.push(format!(
                                "modelDescription.xml:{line}: the start value {v} of {what} is no item of \"{dt}\""
                            ));
                        }
                    }
                }
            }
            Some(_) => {}
        },
        None if ty == Fmi3Type::Enumeration => p.push(format!(
            "{}: {what} is an Enumeration without declaredType (required, FMI 3.0 section 2.4.7.5)",
            at(el)
        )),
        None => {}
    }
    if is_float(ty) {
        check_unit(units, p, el, &what);
    }
    for d in &dims {
        match (d.attr("start"), d.attr("valueReference")) {
            (Some(s), None) => {
                if s.trim().parse::<u64>().is_err() {
                    p.push(format!(
                        "{}: the <Dimension> of {what} has start=\"{s}\", not an unsigned integer",
                        at(d)
                    ));
                }
            }
            (None, Some(_)) => {}
            _ => p.push(format!(
                "{}: a <Dimension> of {what} needs either start or valueReference (FMI 3.0 section 2.4.7.2)",
                at(d)
            )),
        }
    }
    if ty == Fmi3Type::Clock && !dims.is_empty() {
        p.push(format!(
            "{}: {what} is a Clock and cannot be an array",
            at(el)
        ));
    }
    let derivative = el
        .attr("derivative")
        .and_then(|d| match d.trim().parse::<u32>() {
            Ok(v) => Some(v),
            Err(_) => {
                p.push(format!(
                    "{}: {what}: derivative=\"{d}\" is not a value reference",
                    at(el)
                ));
                None
            }
        });
    Var3 {
        name,
        vr,
        ty,
        caus,
        structural,
        vari,
        initial,
        derivative,
        clocked: el.attr("clocks").is_some(),
        line: el.line,
    }
}

/// The references of one variable to others: the structural parameters of its dimensions
/// (FMI 3.0 section 2.4.7.2), its state (`derivative`), its clocks and its `previous`.
fn check_references(v: &Var3, el: &Element, by_vr: &HashMap<u32, &Var3>, p: &mut Vec<String>) {
    let what = format!("variable \"{}\"", v.name);
    for d in el.children_named("Dimension") {
        let Some(r) = d.attr("valueReference") else {
            continue;
        };
        match r.trim().parse::<u32>().ok().and_then(|r| by_vr.get(&r)) {
            None => p.push(format!(
                "{}: the <Dimension> of {what} references value reference {r}, which is no variable",
                at(d)
            )),
            Some(s) if !(s.structural || s.vari == Variability::Constant) => p.push(format!(
                "{}: the <Dimension> of {what} references \"{}\" (line {}), which is neither a structural parameter nor a constant (FMI 3.0 section 2.4.7.2)",
                at(d),
                s.name,
                s.line
            )),
            Some(s) if s.ty != Fmi3Type::UInt64 => p.push(format!(
                "{}: the <Dimension> of {what} references \"{}\" (line {}), a {}, not a UInt64 (FMI 3.0 section 2.4.7.2)",
                at(d),
                s.name,
                s.line,
                s.ty.xml_name()
            )),
            Some(_) => {}
        }
    }
    if let Some(d) = v.derivative {
        match by_vr.get(&d) {
            None => p.push(format!(
                "{}: {what}: derivative=\"{d}\" references no variable",
                at(el)
            )),
            Some(s) if !is_float(s.ty) => p.push(format!(
                "{}: {what}: derivative=\"{d}\" references \"{}\", which is not a Float variable",
                at(el),
                s.name
            )),
            Some(_) => {}
        }
    }
    if let Some(c) = el.attr("clocks") {
        for x in c.split_whitespace() {
            match x.parse::<u32>().ok().and_then(|r| by_vr.get(&r)) {
                Some(s) if s.ty == Fmi3Type::Clock => {}
                Some(s) => p.push(format!(
                    "{}: {what}: clocks names \"{}\", which is not a Clock",
                    at(el),
                    s.name
                )),
                None => p.push(format!(
                    "{}: {what}: clocks names value reference {x}, which is no variable",
                    at(el)
                )),
            }
        }
    }
    if let Some(x) = el.attr("previous") {
        if x.trim()
            .parse::<u32>()
            .ok()
            .and_then(|r| by_vr.get(&r))
            .is_none()
        {
            p.push(format!(
                "{}: {what}: previous=\"{x}\" references no variable",
                at(el)
            ));
        }
    }
}
