//! [`SystemBuilder::build`] in three phases: resolve (check and type everything against the
//! model descriptions; nothing is instantiated before the whole description is known to be
//! right), layout (the flat per-type value buffers and each instance's slices of them), and
//! instantiate (the instances, then initialization).

use super::builder::Setting;
use super::{
    Comp, RecordSelection, RecordSources, StrConn, System, SystemBuilder, Transform, TypedBuffers,
    XfSlot,
};
use crate::error::{Error, Result};
use crate::import::model_description::{
    parse_value, Causality, ScalarVariable, Value, VarType, Variability,
};
use std::collections::BTreeMap;
use std::ops::Range;
use std::sync::atomic::{AtomicU64, Ordering};

/// Process-wide so that snapshots can tell the system they came from (ids never repeat).
static NEXT_SYSTEM_ID: AtomicU64 = AtomicU64::new(1);

/// A connection checked against both ends' model descriptions.
struct Conn {
    from: (usize, u32),
    to: (usize, u32),
    ty: VarType,
    /// The transformation and the connection's label (named in errors at run time).
    xf: Option<(Transform, String)>,
}

/// Everything the description says, checked and typed; nothing instantiated yet.
struct Resolved {
    start_time: f64,
    stop_time: f64,
    step_size: f64,
    conns: Vec<Conn>,
    recorded: Vec<(usize, ScalarVariable)>,
    order: Vec<usize>,
    /// (component, value reference, value) set in Initialization Mode.
    settings: Vec<(usize, u32, Value)>,
}

/// The connections of one base type per component, before slots are numbered.
#[derive(Default)]
struct PerType {
    out_vrs: Vec<Vec<u32>>,
    in_vrs: Vec<Vec<u32>>,
    in_src: Vec<Vec<(usize, u32)>>,
    in_xf: Vec<Vec<Option<(Transform, String)>>>,
}

/// The value buffers and where each instance's values sit in them.
struct Layout {
    lay: [PerType; 3],
    bufs: [TypedBuffers; 3],
    /// Per component and type: its output and input slot ranges.
    ranges: Vec<[(Range<usize>, Range<usize>); 3]>,
    /// Per component and type: its transformed inputs, a range of `bufs[k].xf`.
    xf_ranges: Vec<[Range<usize>; 3]>,
    str_conns: Vec<StrConn>,
    columns: Vec<String>,
    record_src: RecordSources,
}

/// The buffer index of a base type (Strings have no buffer).
fn slot(ty: VarType) -> Option<usize> {
    match ty {
        VarType::Real => Some(0),
        VarType::Integer => Some(1),
        VarType::Boolean => Some(2),
        VarType::String => None,
    }
}

impl SystemBuilder {
    /// Checks everything, instantiates and initializes all instances, and returns the system
    /// at its start time with outputs read and propagated once.
    pub fn build(&self) -> Result<System> {
        if let Some(b) = self.configured()? {
            return b.build();
        }
        let r = self.resolved()?;
        let l = self.layout(&r);
        self.instantiate(r, l)
    }

    /// Phase 0: the builder whose FMI 3.0 components are [`crate::Fmu::configured`] with the
    /// structural parameters among the settings (later ones win), so that every name, slot
    /// and column after this has the arrays' new sizes; `None` if no setting is one.
    /// Settings that do not resolve here are left to phase 1 (it names them).
    fn configured(&self) -> Result<Option<SystemBuilder>> {
        let mut values: Vec<Vec<(u32, i128)>> = vec![Vec::new(); self.components.len()];
        for (comp, var, s) in &self.settings {
            let found = if comp.is_empty() {
                self.resolve(var)
            } else {
                self.find(comp, var)
            };
            let Ok((c, v)) = found else { continue };
            let Some(e) = v.fmi3.as_ref().filter(|e| e.structural) else {
                continue;
            };
            let fmu = &self.components[c].1;
            let full = self.full_name(c, &v.name);
            let not_an_integer = |shown: String| {
                Error::system(format!(
                    "{}: structural parameter {full} = {shown}: not an integer",
                    fmu.path.display()
                ))
            };
            let value = match s {
                Setting::Typed(Value::Integer(x)) => *x,
                Setting::Typed(Value::Real(x)) if x.fract() == 0.0 && x.abs() < 1e30 => *x as i128,
                Setting::Typed(other) => return Err(not_an_integer(format!("{other:?}"))),
                Setting::Text(t) => match parse_value(v.ty, t) {
                    Ok(Value::Integer(x)) => x,
                    _ => return Err(not_an_integer(t.clone())),
                },
            };
            values[c].retain(|&(r, _)| r != e.vr);
            values[c].push((e.vr, value));
        }
        if values.iter().all(Vec::is_empty) {
            return Ok(None);
        }
        let mut b = self.clone();
        for (c, vals) in values.iter().enumerate() {
            if vals.is_empty() {
                continue;
            }
            let fmu = &self.components[c].1;
            let configured = fmu.configured(vals).map_err(|e| match self.single {
                true => e,
                false => Error::system(format!("component {}: {e}", self.components[c].0)),
            })?;
            b.components[c].1 = configured;
        }
        // The configured FMUs hold the values: no second round.
        let settings = std::mem::take(&mut b.settings);
        b.settings = settings
            .into_iter()
            .filter(|(comp, var, _)| {
                let found = if comp.is_empty() {
                    b.resolve(var)
                } else {
                    b.find(comp, var)
                };
                !found.is_ok_and(|(_, v)| v.fmi3.as_ref().is_some_and(|e| e.structural))
            })
            .collect();
        Ok(Some(b))
    }

    /// Phase 1: component names, times, connections, recorded variables, the execution order
    /// and the settings, each checked in this order (the first problem is the error).
    fn resolved(&self) -> Result<Resolved> {
        if self.components.is_empty() {
            return Err(Error::system("the system has no components"));
        }
        for (i, (a, _)) in self.components.iter().enumerate() {
            if a.is_empty() || self.components[..i].iter().any(|(b, _)| a == b) {
                return Err(Error::system(format!(
                    "component name \"{a}\" is empty or used twice"
                )));
            }
        }
        let start_time = self.start_time.unwrap_or(0.0);
        let stop_time = self.stop_time.unwrap_or(start_time + 1.0);
        let step_size = self.step_size.unwrap_or((stop_time - start_time) / 500.0);
        if !(step_size > 0.0 && step_size.is_finite()) {
            return Err(Error::system(format!(
                "step size {step_size} must be positive"
            )));
        }
        if stop_time.is_nan() || stop_time < start_time {
            return Err(Error::system(format!(
                "stop time {stop_time} is before start time {start_time}"
            )));
        }
        Ok(Resolved {
            start_time,
            stop_time,
            step_size,
            conns: self.connections()?,
            recorded: self.recorded()?,
            order: self.execution_order()?,
            settings: self.typed_settings()?,
        })
    }

    /// Every connection between an output and an input of the same type, each input with one
    /// source, each transformation of the connectors' type.
    fn connections(&self) -> Result<Vec<Conn>> {
        let mut conns = Vec::new();
        // Keyed by base type too: value references are only unique per type.
        let mut sources: BTreeMap<(usize, u8, u32), String> = BTreeMap::new();
        for (sc, sv, ec, ev, xf) in &self.connections {
            let label = format!("connection {sc}.{sv} -> {ec}.{ev}");
            let (si, svar) = self
                .find(sc, sv)
                .map_err(|e| Error::system(format!("{label}: {e}")))?;
            let (ei, evar) = self
                .find(ec, ev)
                .map_err(|e| Error::system(format!("{label}: {e}")))?;
            if !super::connection_starts_at(svar.causality) {
                return Err(Error::system(format!(
                    "{label}: {sc}.{sv} has causality {}, a connection must start at an output",
                    svar.causality.name()
                )));
            }
            if !super::connection_ends_at(evar.causality) {
                return Err(Error::system(format!(
                    "{label}: {ec}.{ev} has causality {}, a connection must end at an input",
                    evar.causality.name()
                )));
            }
            if svar.ty != evar.ty {
                return Err(Error::system(format!(
                    "{label}: type mismatch: {sc}.{sv} is {} but {ec}.{ev} is {}",
                    svar.ty.name(),
                    evar.ty.name()
                )));
            }
            let from_name = format!("{sc}.{sv}");
            if let Some(prev) = sources.get(&(ei, evar.ty as u8, evar.value_reference)) {
                return Err(Error::system(format!(
                    "input {ec}.{ev} has two sources: {prev} and {from_name}"
                )));
            }
            sources.insert((ei, evar.ty as u8, evar.value_reference), from_name);
            if let Some(t) = xf {
                if t.ty() != svar.ty {
                    return Err(Error::system(format!(
                        "{label}: a {} transformation cannot apply to {} connectors",
                        t.ty().name(),
                        svar.ty.name()
                    )));
                }
            }
            conns.push(Conn {
                from: (si, svar.value_reference),
                to: (ei, evar.value_reference),
                ty: svar.ty,
                xf: xf.clone().map(|t| (t, label)),
            });
        }
        Ok(conns)
    }

    /// The recorded variables of [`SystemBuilder::record`].
    fn recorded(&self) -> Result<Vec<(usize, ScalarVariable)>> {
        let mut recorded: Vec<(usize, ScalarVariable)> = Vec::new();
        match &self.record {
            RecordSelection::None => {}
            RecordSelection::Outputs | RecordSelection::All => {
                for (c, (_, fmu)) in self.components.iter().enumerate() {
                    for v in &fmu.md.variables {
                        let take = v.ty != VarType::String
                            && (self.record == RecordSelection::All
                                || v.causality == Causality::Output);
                        if take {
                            recorded.push((c, v.clone()));
                        }
                    }
                }
            }
            RecordSelection::Names(names) => {
                for name in names {
                    let (c, v) = self
                        .resolve(name)
                        .map_err(|e| Error::system(format!("recorded variables: {e}")))?;
                    if v.ty == VarType::String {
                        return Err(Error::system(format!(
                            "cannot record String variable {name}"
                        )));
                    }
                    recorded.push((c, v));
                }
            }
        }
        if self.single {
            // fmpy's order (its `Recorder` groups by type, each group in model-description
            // order), so that the CSV and the Python result of one FMU are laid out alike.
            // Stable: the elements of an array (one line) keep their row-major order.
            recorded.sort_by_key(|(_, v)| (v.record_type() as u8, v.line));
        }
        Ok(recorded)
    }

    /// The components in the order the Gauss–Seidel step runs them (declaration order unless
    /// an order is given; Jacobi steps them in the same order).
    fn execution_order(&self) -> Result<Vec<usize>> {
        let n = self.components.len();
        let order = match &self.order {
            None => (0..n).collect(),
            Some(names) => {
                let mut order = Vec::new();
                for name in names {
                    let i = self
                        .components
                        .iter()
                        .position(|(c, _)| c == name)
                        .ok_or_else(|| {
                            Error::system(format!("execution order: unknown component \"{name}\""))
                        })?;
                    if order.contains(&i) {
                        return Err(Error::system(format!(
                            "execution order: component {name} appears twice"
                        )));
                    }
                    order.push(i);
                }
                if let Some((missing, _)) = self
                    .components
                    .iter()
                    .enumerate()
                    .find(|(i, _)| !order.contains(i))
                {
                    return Err(Error::system(format!(
                        "execution order: component {} is missing",
                        self.components[missing].0
                    )));
                }
                order
            }
        };
        Ok(order)
    }

    /// The settings as (component, value reference, typed value); later ones win in order.
    fn typed_settings(&self) -> Result<Vec<(usize, u32, Value)>> {
        let mut settings = Vec::new();
        for (comp, var, s) in &self.settings {
            let (c, v) = if comp.is_empty() {
                self.resolve(var)?
            } else {
                self.find(comp, var)?
            };
            let full = self.full_name(c, &v.name);
            if v.variability == Variability::Constant {
                return Err(Error::system(format!(
                    "{full} is a constant and cannot be set"
                )));
            }
            let value = match s {
                Setting::Typed(val) => {
                    let ok = matches!(
                        (v.ty, val),
                        (VarType::Real, Value::Real(_))
                            | (VarType::Integer, Value::Integer(_))
                            | (VarType::Boolean, Value::Boolean(_))
                            | (VarType::String, Value::String(_))
                    );
                    match (v.ty, val) {
                        _ if ok => val.clone(),
                        (VarType::Real, Value::Integer(i)) => Value::Real(*i as f64),
                        _ => {
                            return Err(Error::system(format!(
                                "{full} is {} but the value {val:?} is not",
                                v.ty.name()
                            )))
                        }
                    }
                }
                Setting::Text(t) => {
                    parse_value(v.ty, t).map_err(|m| Error::system(format!("{full}: {m}")))?
                }
            };
            settings.push((c, v.value_reference, value));
        }
        Ok(settings)
    }

    /// Phase 2: the flat per-type buffers: every connected or recorded output has one slot,
    /// every connected input one slot that copies its source's.
    fn layout(&self, r: &Resolved) -> Layout {
        let n = self.components.len();
        let mut lay: [PerType; 3] = Default::default();
        for l in lay.iter_mut() {
            l.out_vrs = vec![Vec::new(); n];
            l.in_vrs = vec![Vec::new(); n];
            l.in_src = vec![Vec::new(); n];
            l.in_xf = vec![Vec::new(); n];
        }
        let mut str_conns = Vec::new();
        for c in &r.conns {
            match slot(c.ty) {
                Some(k) => {
                    let l = &mut lay[k];
                    if !l.out_vrs[c.from.0].contains(&c.from.1) {
                        l.out_vrs[c.from.0].push(c.from.1);
                    }
                    l.in_vrs[c.to.0].push(c.to.1);
                    l.in_src[c.to.0].push(c.from);
                    l.in_xf[c.to.0].push(c.xf.clone());
                }
                None => str_conns.push(StrConn {
                    from: c.from,
                    to: c.to,
                }),
            }
        }
        for (c, v) in &r.recorded {
            let k = slot(v.ty).expect("strings are not recorded");
            if !lay[k].out_vrs[*c].contains(&v.value_reference) {
                lay[k].out_vrs[*c].push(v.value_reference);
            }
        }
        let mut bufs: [TypedBuffers; 3] = Default::default();
        let mut ranges: Vec<[(Range<usize>, Range<usize>); 3]> =
            (0..n).map(|_| Default::default()).collect();
        for k in 0..3 {
            let mut out_base = 0;
            let mut in_base = 0;
            #[allow(clippy::needless_range_loop)]
            for c in 0..n {
                let no = lay[k].out_vrs[c].len();
                let ni = lay[k].in_vrs[c].len();
                ranges[c][k] = (out_base..out_base + no, in_base..in_base + ni);
                out_base += no;
                in_base += ni;
            }
            bufs[k].out_vals = vec![0; out_base];
            bufs[k].in_vals = vec![0; in_base];
            bufs[k].out_f = vec![0.0; if k == 0 { out_base } else { 0 }];
            bufs[k].in_f = vec![0.0; if k == 0 { in_base } else { 0 }];
        }
        let out_index = |lay: &[PerType; 3],
                         ranges: &Vec<[(Range<usize>, Range<usize>); 3]>,
                         k: usize,
                         c: usize,
                         vr: u32| {
            let j = lay[k].out_vrs[c]
                .iter()
                .position(|&x| x == vr)
                .expect("source vr registered");
            ranges[c][k].0.start + j
        };
        // Transformed inputs, grouped by component: `xf_ranges[c][k]` indexes `bufs[k].xf`.
        let mut xf_ranges: Vec<[Range<usize>; 3]> = (0..n).map(|_| Default::default()).collect();
        for k in 0..3 {
            let mut src = Vec::new();
            for c in 0..n {
                for &(sc, svr) in &lay[k].in_src[c] {
                    src.push(out_index(&lay, &ranges, k, sc, svr));
                }
                let start = bufs[k].xf.len();
                for (j, xf) in lay[k].in_xf[c].iter().enumerate() {
                    if let Some((t, label)) = xf {
                        bufs[k].xf.push(XfSlot {
                            slot: ranges[c][k].1.start + j,
                            t: t.clone(),
                            label: label.clone(),
                        });
                    }
                }
                xf_ranges[c][k] = start..bufs[k].xf.len();
            }
            bufs[k].in_src = src;
        }
        let columns: Vec<String> = r
            .recorded
            .iter()
            .map(|(c, v)| self.full_name(*c, &v.name))
            .collect();
        let mut record_src = RecordSources::default();
        for (j, (c, v)) in r.recorded.iter().enumerate() {
            let k = slot(v.ty).unwrap();
            record_src[k].push((j, out_index(&lay, &ranges, k, *c, v.value_reference)));
        }
        Layout {
            lay,
            bufs,
            ranges,
            xf_ranges,
            str_conns,
            columns,
            record_src,
        }
    }

    /// One instance: isolated if chosen, or if it would be a second in-process instance of
    /// an FMU that declares `canBeInstantiatedOnlyOncePerProcess` (FMI 2.0, 4.3.1).
    fn instance(&self, name: &str, fmu: &std::sync::Arc<crate::Fmu>) -> Result<crate::Instance> {
        let o = &self.isolate;
        let chosen = self
            .interfaces
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .map(|(_, t)| *t)
            .or(self.interface);
        let me = match chosen {
            Some(t) => t == crate::InterfaceType::ModelExchange,
            None => !fmu.md.has_co_simulation,
        };
        if me {
            if o.chosen(name) {
                // The integrator lives in the child, next to the FMU.
                return fmu.instantiate_isolated_as(
                    name,
                    self.log_level,
                    o,
                    self.stop.clone(),
                    Some(self.me),
                );
            }
            return fmu.instantiate_me(name, self.log_level, self.me);
        }
        let once = fmu
            .md
            .co_simulation
            .can_be_instantiated_only_once_per_process
            && o.isolation != crate::Isolation::Off;
        let isolated = o.chosen(name) || (once && !crate::isolate::claim(&fmu.md.guid));
        if isolated {
            return fmu.instantiate_isolated(name, self.log_level, o, self.stop.clone());
        }
        match fmu.instantiate(name, self.log_level) {
            Ok(mut i) => {
                if once {
                    i.set_claimed(fmu.md.guid.clone());
                }
                Ok(i)
            }
            Err(e) => {
                if once {
                    crate::isolate::release(&fmu.md.guid);
                }
                Err(e)
            }
        }
    }

    /// Phase 3: one instance per component with its slices of the buffers, then
    /// initialization with the settings.
    fn instantiate(&self, r: Resolved, l: Layout) -> Result<System> {
        let Layout {
            lay,
            mut bufs,
            ranges,
            xf_ranges,
            str_conns,
            columns,
            record_src,
        } = l;
        let n = self.components.len();
        let mut comps: Vec<Comp> = Vec::with_capacity(n);
        for (c, (name, fmu)) in self.components.iter().enumerate() {
            let mut inst = self.instance(name, fmu)?;
            if self.tolerance.is_some() {
                inst.set_tolerance(self.tolerance);
            }
            let mut comp = Comp {
                name: name.clone(),
                inst,
                out_vrs: Default::default(),
                out: Default::default(),
                in_vrs: Default::default(),
                real_out: Default::default(),
                real_in: Default::default(),
                inp: Default::default(),
                xf: xf_ranges[c].clone(),
                has_xf: xf_ranges[c].iter().any(|r| !r.is_empty()),
            };
            for k in 0..3 {
                comp.out_vrs[k] = lay[k].out_vrs[c].clone();
                comp.in_vrs[k] = lay[k].in_vrs[c].clone();
                comp.out[k] = ranges[c][k].0.clone();
                comp.inp[k] = ranges[c][k].1.clone();
            }
            comp.real_out = comp.inst.prepare_reals(&comp.out_vrs[0]);
            comp.real_in = comp.inst.prepare_reals(&comp.in_vrs[0]);
            if self.single && self.me.record_events {
                comp.inst.record_events(comp.out_vrs.clone());
            }
            comps.push(comp);
        }
        let events = self.single
            && self.me.record_events
            && comps.first().is_some_and(|c| c.inst.is_model_exchange());
        let variable_step = self.components.iter().all(|(_, f)| {
            f.md.co_simulation
                .can_handle_variable_communication_step_size
        });
        let mut sys = System {
            id: NEXT_SYSTEM_ID.fetch_add(1, Ordering::Relaxed),
            single: self.single,
            comps,
            real: std::mem::take(&mut bufs[0]),
            int: std::mem::take(&mut bufs[1]).widened(),
            boolean: std::mem::take(&mut bufs[2]),
            str_conns,
            algorithm: self.algorithm.clone(),
            order: r.order,
            time: r.start_time,
            start_time: r.start_time,
            stop_time: r.stop_time,
            step_size: r.step_size,
            steps: 0,
            variable_step,
            columns,
            record_src,
            row: vec![0.0; r.recorded.len()],
            row_ints: Vec::new(),
            handles: Vec::new(),
            define_stop_time: self.define_stop_time,
            origin: (r.start_time, 0),
            stop: self.stop.clone(),
            isolated: false,
            events,
        };
        sys.isolated = sys.comps.iter().any(|c| c.inst.is_isolated());
        sys.initialize(&r.settings)?;
        Ok(sys)
    }
}
