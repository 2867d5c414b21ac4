//! The variables (FMI 2.0 section 2.2.7): each `<ScalarVariable>` on its own, and aliases.

use super::definitions::check_unit;
use super::{at, TYPES};
use crate::xmltree::Element;
use fmi2_abi::{Causality, Initial, Variability};
use std::collections::{BTreeSet, HashMap};

/// One ScalarVariable as far as the checks need it.
pub(super) struct Var {
    pub(super) name: String,
    pub(super) vr: Option<u32>,
    pub(super) caus: Causality,
    /// The initial attribute as written, or the default of its (causality, variability) case.
    pub(super) initial: Option<&'static str>,
    pub(super) ty: String,
    pub(super) has_start: bool,
    pub(super) derivative: Option<usize>,
    pub(super) line: usize,
}

/// The `initial` table (`fmi2_abi`'s) as the XML spells the values.
pub(super) fn initial_case(
    c: Causality,
    v: Variability,
) -> (Vec<&'static str>, Option<&'static str>) {
    let (allowed, default) = c.initial_case(v);
    (
        allowed.iter().map(|i| i.name()).collect(),
        default.map(Initial::name),
    )
}

/// The variables (FMI 2.0 section 2.2.7), each checked on its own; names unique.
pub(super) fn model_variables(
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
/// variability, initial, start value, and the type element's attributes.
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
    check_name(sv, &name, &what, names, p);
    let vr = value_reference(sv, &what, p);
    let ty_el = type_element(sv, &what, p);
    let ty = ty_el.map(|e| e.name.clone()).unwrap_or_default();
    let (caus, vari) = causality_and_variability(sv, &ty, &what, p);
    let initial = initial(sv, caus, vari, &what, p);
    let has_start = ty_el.is_some_and(|e| e.attr("start").is_some());
    check_start(sv, ty_el.is_some(), has_start, caus, initial, &what, p);
    let derivative =
        ty_el.and_then(|e| type_attributes(e, &ty, count, units, simple_types, &what, p));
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

/// The name: present, without control characters, unique.
fn check_name(
    sv: &Element,
    name: &str,
    what: &str,
    names: &mut HashMap<String, usize>,
    p: &mut Vec<String>,
) {
    if name.is_empty() {
        p.push(format!("{}: a <ScalarVariable> has no name", at(sv)));
    } else if name.chars().any(|c| c.is_control()) {
        p.push(format!(
            "{}: the name of {what} contains a control character",
            at(sv)
        ));
    }
    if let Some(first) = names.insert(name.to_string(), sv.line) {
        if !name.is_empty() {
            p.push(format!(
                "{}: the variable name \"{name}\" is not unique (also at line {first})",
                at(sv)
            ));
        }
    }
}

fn value_reference(sv: &Element, what: &str, p: &mut Vec<String>) -> Option<u32> {
    match sv.attr("valueReference").map(|v| v.trim().parse::<u32>()) {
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
    }
}

/// The one type element (`Real`, `Integer`, ...); the first if there are several.
fn type_element<'a>(sv: &'a Element, what: &str, p: &mut Vec<String>) -> Option<&'a Element> {
    let type_els: Vec<&Element> = sv
        .children
        .iter()
        .filter(|c| TYPES.contains(&c.name.as_str()))
        .collect();
    match type_els.as_slice() {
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
    }
}

/// Causality and variability, known names, and a combination the table allows.
fn causality_and_variability(
    sv: &Element,
    ty: &str,
    what: &str,
    p: &mut Vec<String>,
) -> (Causality, Variability) {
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
    if !caus.allows(vari) {
        p.push(format!(
            "{}: {what}: causality=\"{}\" with variability=\"{}\" is not allowed (FMI 2.0 2.2.7)",
            at(sv),
            sv.attr("causality").unwrap_or("local"),
            sv.attr("variability").unwrap_or("continuous")
        ));
    }
    (caus, vari)
}

/// The initial attribute as written if the table allows it, else its case's default.
fn initial(
    sv: &Element,
    caus: Causality,
    vari: Variability,
    what: &str,
    p: &mut Vec<String>,
) -> Option<&'static str> {
    let (allowed, default) = initial_case(caus, vari);
    let Some(i) = sv.attr("initial") else {
        return default;
    };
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

/// A start value where initial (or an input) requires one, none where it is calculated or
/// independent.
fn check_start(
    sv: &Element,
    typed: bool,
    has_start: bool,
    caus: Causality,
    initial: Option<&str>,
    what: &str,
    p: &mut Vec<String>,
) {
    let needs_start = matches!(initial, Some("exact" | "approx")) || caus == Causality::Input;
    if needs_start && !has_start && typed {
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
}

/// The type element's declared type, unit, min and max, and its derivative (the index of
/// the variable it is the derivative of, returned).
fn type_attributes(
    e: &Element,
    ty: &str,
    count: usize,
    units: &HashMap<String, BTreeSet<String>>,
    simple_types: &HashMap<String, String>,
    what: &str,
    p: &mut Vec<String>,
) -> Option<usize> {
    if let Some(dt) = e.attr("declaredType") {
        match simple_types.get(dt) {
            None => p.push(format!(
                "{}: the declared type \"{dt}\" of {what} is not defined",
                at(e)
            )),
            Some(t) if t != ty => p.push(format!(
                "{}: {what} is {ty} but its declared type \"{dt}\" is {t}",
                at(e)
            )),
            _ => {}
        }
    }
    if ty == "Real" {
        check_unit(units, p, e, what);
    }
    let mut derivative = None;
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
    derivative
}

/// Aliases share a value reference and a base type; at most one of them has a start value
/// (FMI 2.0 section 2.2.7, attribute valueReference).
pub(super) fn check_aliases(vars: &[Var], p: &mut Vec<String>) {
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
