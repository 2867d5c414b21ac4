//! The ModelStructure (FMI 2.0 section 2.2.8).

use super::at;
use super::variables::Var;
use crate::xmltree::Element;
use fmi2_abi::Causality;
use std::collections::BTreeSet;

/// The ModelStructure (FMI 2.0 section 2.2.8): its lists' indices and dependencies, every
/// output in Outputs, Derivatives only of derivatives, and exactly the initial unknowns.
pub(super) fn check_model_structure(root: &Element, vars: &[Var], p: &mut Vec<String>) {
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
