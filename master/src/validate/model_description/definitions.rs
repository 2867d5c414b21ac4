//! The description's header: the root's attributes, `<CoSimulation>` and `<ModelExchange>`,
//! `<DefaultExperiment>`,
//! the units, the simple types and the log categories.

use super::{at, type_element};
use crate::xmltree::Element;
use std::collections::{BTreeMap, BTreeSet, HashMap};

/// The root's attributes, `<CoSimulation>` and `<ModelExchange>` (at least one, FMI 2.0
/// section 2.2.1) and `<DefaultExperiment>`.
pub(super) fn check_root(root: &Element, p: &mut Vec<String>) {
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
    let kinds: Vec<&Element> = ["CoSimulation", "ModelExchange"]
        .iter()
        .filter_map(|k| root.child(k))
        .collect();
    if kinds.is_empty() {
        p.push(format!(
            "{}: no <CoSimulation> element: not a Co-Simulation FMU (nor a Model Exchange one)",
            at(root)
        ));
    }
    for cs in kinds {
        match cs.attr("modelIdentifier") {
            None => p.push(format!("{}: <{}> has no modelIdentifier", at(cs), cs.name)),
            Some(id) if !is_c_identifier(id) => p.push(format!(
                "{}: modelIdentifier \"{id}\" is not a valid C identifier (FMI 2.0 2.2.1)",
                at(cs)
            )),
            Some(_) => {}
        }
    }
    check_default_experiment(root, p);
}

/// `<DefaultExperiment>`: numbers, stopTime >= startTime, a positive tolerance and step size
/// (the same element in FMI 2.0 section 2.2.5 and FMI 3.0 section 2.4.4).
pub(super) fn check_default_experiment(root: &Element, p: &mut Vec<String>) {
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
pub(super) fn unit_definitions(
    root: &Element,
    p: &mut Vec<String>,
) -> HashMap<String, BTreeSet<String>> {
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
pub(super) fn check_unit(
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
pub(super) fn type_definitions(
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
pub(super) fn check_log_categories(root: &Element, p: &mut Vec<String>) {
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

/// A C identifier: what a modelIdentifier must be (FMI 2.0 section 2.2.1, FMI 3.0 section 2.4.1).
pub(super) fn is_c_identifier(s: &str) -> bool {
    let mut c = s.chars();
    c.next()
        .is_some_and(|f| f.is_ascii_alphabetic() || f == '_')
        && c.all(|x| x.is_ascii_alphanumeric() || x == '_')
}
