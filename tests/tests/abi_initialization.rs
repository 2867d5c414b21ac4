//! What every FMU's outputs are in Initialization Mode, through the real C ABI, against what its
//! modelDescription.xml declares (FMI 2.0 sections 2.2.7 and 2.2.8):
//! - an output with `initial="exact"` is its start value in Initialization Mode and still after
//!   `fmi2ExitInitializationMode` (nothing at exit may change it);
//! - an output with `initial="calculated"` read in Initialization Mode (after parameters and
//!   inputs were set) equals what it is after the exit, i.e. what the first step sees;
//! - a calculated output's `InitialUnknowns` dependencies list every known it depends on: changing
//!   any other input or parameter in Initialization Mode leaves it unchanged (an exact output
//!   depends on none);
//! - no log category is declared twice (2.2.4).

use fmi2::abi::Fmi2Status;
use system_tests::{checks::signal, fmu_dir, fmu_exists, Fmu, Instance, XmlVar};

#[derive(Clone, Debug, PartialEq)]
enum Val {
    Real(u64),
    Int(i32),
    Bool(bool),
    Str(String),
}

fn read(inst: &mut Instance, v: &XmlVar) -> (Fmi2Status, Val) {
    match v.ty.as_str() {
        "Real" => {
            let (s, x) = inst.get_real(&[v.vr]);
            (s, Val::Real(x[0].to_bits()))
        }
        "Integer" => {
            let (s, x) = inst.get_integer(&[v.vr]);
            (s, Val::Int(x[0]))
        }
        "Boolean" => {
            let (s, x) = inst.get_boolean(&[v.vr]);
            (s, Val::Bool(x[0]))
        }
        _ => {
            let (s, x) = inst.get_string(&[v.vr]);
            (s, Val::Str(x[0].clone()))
        }
    }
}

fn start_of(v: &XmlVar) -> Option<Val> {
    let s = v.start.as_deref()?;
    Some(match v.ty.as_str() {
        "Real" => Val::Real(s.parse::<f64>().unwrap().to_bits()),
        "Integer" => Val::Int(s.parse().unwrap()),
        "Boolean" => Val::Bool(s == "true" || s == "1"),
        _ => Val::Str(s.to_string()),
    })
}

fn bound(s: &Option<String>, default: f64) -> f64 {
    s.as_deref().map_or(default, |m| m.parse().unwrap())
}

/// Another admissible value of a settable variable (None: none found).
fn other_value(v: &XmlVar, i: usize) -> Option<Val> {
    let (lo, hi) = (
        bound(&v.min, f64::NEG_INFINITY),
        bound(&v.max, f64::INFINITY),
    );
    match (v.ty.as_str(), start_of(v)?) {
        ("Real", Val::Real(bits)) => {
            let s = f64::from_bits(bits);
            let x = if v.causality == "input" {
                signal(v, i, 7)
            } else {
                (if s == 0.0 { 0.5 } else { 1.5 * s }).clamp(lo, hi)
            };
            (x != s).then_some(Val::Real(x.to_bits()))
        }
        ("Integer", Val::Int(s)) => {
            let x = if (s as f64 + 1.0) <= hi { s + 1 } else { s - 1 };
            (x as f64 >= lo && x != s).then_some(Val::Int(x))
        }
        ("Boolean", Val::Bool(b)) => Some(Val::Bool(!b)),
        _ => None,
    }
}

fn write(inst: &mut Instance, v: &XmlVar, x: &Val) -> Fmi2Status {
    match x {
        Val::Real(b) => inst.set_real(&[v.vr], &[f64::from_bits(*b)]),
        Val::Int(n) => inst.set_integer(&[v.vr], &[*n]),
        Val::Bool(b) => inst.set_boolean(&[v.vr], &[*b]),
        Val::Str(s) => inst.set_string(&[v.vr], &[s.as_str()]),
    }
}

/// Instantiated, in Initialization Mode, every Real input set to a value off its start (so
/// that an output computed from its inputs differs from its start).
fn in_init_mode<'a>(fmu: &'a Fmu, inputs: &[XmlVar]) -> Instance<'a> {
    let mut inst = fmu.instantiate("init");
    assert_eq!(inst.setup(0.0, None), Fmi2Status::Ok);
    assert_eq!(inst.enter_init(), Fmi2Status::Ok, "{:?}", inst.log());
    for (i, v) in inputs.iter().enumerate() {
        if v.ty == "Real" {
            let x = signal(v, i, 1);
            assert_eq!(
                inst.set_real(&[v.vr], &[x]),
                Fmi2Status::Ok,
                "{:?}",
                inst.log()
            );
        }
    }
    inst
}

/// `InitialUnknowns`: (index, dependencies) with None where the attribute is absent.
fn initial_unknowns(xml: &str) -> Vec<(usize, Option<Vec<usize>>)> {
    let Some(section) = xml
        .split("<InitialUnknowns>")
        .nth(1)
        .and_then(|s| s.split("</InitialUnknowns>").next())
    else {
        return Vec::new();
    };
    let attr = |line: &str, k: &str| {
        line.split(&format!("{k}=\""))
            .nth(1)
            .and_then(|r| r.split('"').next())
            .map(str::to_string)
    };
    section
        .lines()
        .filter(|l| l.contains("<Unknown"))
        .map(|l| {
            let i = attr(l, "index").unwrap().parse().unwrap();
            let deps = attr(l, "dependencies").map(|d| {
                d.split_whitespace()
                    .map(|x| x.parse().unwrap())
                    .collect::<Vec<usize>>()
            });
            (i, deps)
        })
        .collect()
}

fn check(id: &str) {
    let fmu = Fmu::load(id);
    let md = fmu.md.clone();
    let mut cats = md.log_categories.clone();
    cats.sort();
    cats.dedup();
    assert_eq!(
        cats.len(),
        md.log_categories.len(),
        "{id}: a log category is declared twice: {:?}",
        md.log_categories
    );
    let inputs: Vec<XmlVar> = md
        .vars
        .iter()
        .filter(|v| v.causality == "input")
        .cloned()
        .collect();
    let unknowns: Vec<(usize, XmlVar)> = md
        .vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == "output" || v.causality == "calculatedParameter")
        .map(|(i, v)| (i + 1, v.clone()))
        .collect();

    // In Initialization Mode, then after the exit.
    let mut inst = in_init_mode(&fmu, &inputs);
    let mut at_init = Vec::new();
    let mut wrong = Vec::new();
    for (_, v) in &unknowns {
        let (s, x) = read(&mut inst, v);
        assert_eq!(
            s,
            Fmi2Status::Ok,
            "{id}: reading {}: {:?}",
            v.name,
            inst.log()
        );
        if v.initial.as_deref().unwrap_or("exact") == "exact"
            && v.causality == "output"
            && Some(&x) != start_of(v).as_ref()
        {
            wrong.push(format!(
                "output {} is declared initial=\"exact\" with start {:?} but is {x:?} in \
                 Initialization Mode",
                v.name, v.start
            ));
        }
        at_init.push(x);
    }
    assert_eq!(inst.exit_init(), Fmi2Status::Ok, "{:?}", inst.log());
    for ((_, v), before) in unknowns.iter().zip(&at_init) {
        let (s, x) = read(&mut inst, v);
        assert_eq!(s, Fmi2Status::Ok);
        if &x != before {
            wrong.push(format!(
                "{} (initial={:?}) changes at fmi2ExitInitializationMode: {before:?} in \
                 Initialization Mode, {x:?} after",
                v.name, v.initial
            ));
        }
    }
    assert!(wrong.is_empty(), "{id}:\n{}", wrong.join("\n"));
    drop(inst);

    // Declared dependencies: every other known leaves the unknown alone.
    // An exact output depends on nothing.
    let mut declared: Vec<(usize, Vec<usize>)> = initial_unknowns(&fmu.xml)
        .into_iter()
        .filter_map(|(i, d)| d.map(|d| (i, d)))
        .collect();
    for (i, v) in &unknowns {
        if v.causality == "output" && v.initial.as_deref().unwrap_or("exact") == "exact" {
            declared.push((*i, Vec::new()));
        }
    }
    if declared.is_empty() {
        return;
    }
    let knowns: Vec<(usize, XmlVar)> = md
        .vars
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            v.causality == "input"
                || (v.causality == "parameter"
                    && v.initial.as_deref().unwrap_or("exact") == "exact")
        })
        .map(|(i, v)| (i + 1, v.clone()))
        .collect();
    let mut checked = 0;
    for (n, (ki, kv)) in knowns.iter().enumerate() {
        let Some(x) = other_value(kv, n) else {
            continue;
        };
        let mut inst = in_init_mode(&fmu, &inputs);
        if write(&mut inst, kv, &x) != Fmi2Status::Ok {
            continue;
        }
        for (ui, deps) in &declared {
            if deps.contains(ki) {
                continue;
            }
            let j = unknowns.iter().position(|(i, _)| i == ui).unwrap();
            let (s, got) = read(&mut inst, &unknowns[j].1);
            if s != Fmi2Status::Ok {
                break; // this value of the known is not admissible for the model
            }
            assert_eq!(
                got, at_init[j],
                "{id}: {} changes with {} = {x:?}, which its InitialUnknowns dependencies do not list",
                unknowns[j].1.name, kv.name
            );
            checked += 1;
        }
    }
    let pairs = knowns
        .iter()
        .map(|(k, _)| declared.iter().filter(|(_, d)| !d.contains(k)).count())
        .sum::<usize>();
    assert!(
        pairs == 0 || checked > 0,
        "{id}: no independence was checked"
    );
    eprintln!("{id}: {checked} of {pairs} (known, unknown) independences checked");
}

fn shipped() -> Vec<String> {
    let mut ids: Vec<String> = std::fs::read_dir(fmu_dir())
        .expect("run `cargo xtask fmus` first")
        .filter_map(|e| {
            let p = e.ok()?.path();
            (p.extension()? == "fmu").then(|| p.file_stem()?.to_str().map(str::to_owned))?
        })
        .collect();
    ids.sort();
    assert!(!ids.is_empty(), "no FMU: run `cargo xtask fmus` first");
    ids
}

#[test]
fn every_fmu_declares_what_it_computes_at_initialization() {
    let mut ids = shipped();
    for t in ["Passthrough", "Counter"] {
        if fmu_exists(t) {
            ids.push(t.to_string());
        }
    }
    for id in ids {
        check(&id);
        eprintln!("{id}: ok");
    }
}

/// The outputs follow every change of a parameter or input in Initialization Mode (they are
/// recomputed after each fmi2Set*, not once), and reading them changes nothing the exit sees.
#[test]
fn outputs_follow_inputs_within_initialization_mode() {
    let fmu = Fmu::load("Passthrough");
    let vr = |n: &str| fmu.md.vr(n);
    let (u, y, gain, offset) = (vr("u"), vr("y"), vr("gain"), vr("offset"));
    let mut inst = fmu.instantiate("follow");
    assert_eq!(inst.setup(0.0, None), Fmi2Status::Ok);
    assert_eq!(inst.enter_init(), Fmi2Status::Ok);
    assert_eq!(inst.get_real(&[y]).1, [0.0]);
    assert_eq!(inst.set_real(&[gain, u], &[2.0, 3.0]), Fmi2Status::Ok);
    assert_eq!(inst.get_real(&[y]).1, [6.0]);
    assert_eq!(inst.get_real(&[y]).1, [6.0]);
    assert_eq!(inst.set_real(&[u, offset], &[4.0, 0.5]), Fmi2Status::Ok);
    assert_eq!(inst.get_real(&[y]).1, [8.5]);
    // A state taken here and restored after another change: the outputs are the state's.
    let mut s = inst.get_state();
    assert_eq!(inst.set_real(&[u], &[-1.0]), Fmi2Status::Ok);
    assert_eq!(inst.get_real(&[y]).1, [-1.5]);
    assert_eq!(inst.set_state(s), Fmi2Status::Ok);
    assert_eq!(inst.get_real(&[y]).1, [8.5]);
    inst.free_state(&mut s);
    assert_eq!(inst.exit_init(), Fmi2Status::Ok);
    assert_eq!(inst.get_real(&[y]).1, [8.5]);
    assert_eq!(inst.get_integer(&[vr("steps")]).1, [0]);
}
