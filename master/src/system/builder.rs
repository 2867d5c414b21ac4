//! [`SystemBuilder`]: what a system is made of (components, connections, settings, times,
//! algorithm, recording) and how names resolve against the components' model descriptions.

use super::{Algorithm, RecordSelection, Transform};
use crate::error::{Error, Result};
use crate::import::model_description::{ScalarVariable, Value};
use crate::import::{Fmu, LogLevel};
use std::sync::Arc;

/// A variable's value given as text (e.g. `--start-value`), parsed once its type is known.
#[derive(Clone, Debug)]
pub(super) enum Setting {
    Typed(Value),
    Text(String),
}

/// Describes a system and builds it.
#[derive(Clone, Debug)]
pub struct SystemBuilder {
    pub(super) components: Vec<(String, Arc<Fmu>)>,
    pub(super) connections: Vec<(String, String, String, String, Option<Transform>)>,
    pub(super) settings: Vec<(String, String, Setting)>,
    pub(super) start_time: Option<f64>,
    pub(super) stop_time: Option<f64>,
    pub(super) step_size: Option<f64>,
    pub(super) algorithm: Algorithm,
    pub(super) order: Option<Vec<String>>,
    pub(super) record: RecordSelection,
    pub(super) log_level: LogLevel,
    pub(super) single: bool,
    pub(super) define_stop_time: bool,
    pub(super) tolerance: Option<f64>,
    pub(super) stop: Option<crate::StopToken>,
    pub(super) isolate: crate::IsolateOptions,
    /// The interface every component uses (default: Co-Simulation if the FMU has it).
    pub(super) interface: Option<crate::InterfaceType>,
    /// Per component (SSP `implementation`): overrides `interface`.
    pub(super) interfaces: Vec<(String, crate::InterfaceType)>,
    /// How Model Exchange components are integrated.
    pub(super) me: crate::MeOptions,
}

impl Default for SystemBuilder {
    fn default() -> Self {
        SystemBuilder::new()
    }
}

impl SystemBuilder {
    /// An empty system.
    pub fn new() -> SystemBuilder {
        SystemBuilder {
            components: Vec::new(),
            connections: Vec::new(),
            settings: Vec::new(),
            start_time: None,
            stop_time: None,
            step_size: None,
            algorithm: Algorithm::Jacobi,
            order: None,
            record: RecordSelection::Outputs,
            log_level: LogLevel::Normal,
            single: false,
            define_stop_time: false,
            tolerance: None,
            stop: None,
            isolate: crate::IsolateOptions::default(),
            interface: None,
            interfaces: Vec::new(),
            me: crate::MeOptions::default(),
        }
    }

    /// A system of one FMU. Its variables are named without a component prefix, and the
    /// start, stop and step size default to the FMU's `DefaultExperiment`.
    pub fn single_fmu(fmu: Arc<Fmu>) -> SystemBuilder {
        let mut b = SystemBuilder::new();
        let d = fmu.md.default_experiment;
        b.start_time = d.start_time;
        b.stop_time = d.stop_time;
        b.step_size = d.step_size;
        b.single = true;
        b.components.push((fmu.md.model_name.clone(), fmu));
        b
    }

    /// Adds an instance of `fmu` named `name`.
    pub fn component(&mut self, name: &str, fmu: Arc<Fmu>) -> &mut Self {
        self.components.push((name.to_string(), fmu));
        self
    }

    /// Connects output `start_var` of `start` to input `end_var` of `end`.
    pub fn connect(&mut self, start: &str, start_var: &str, end: &str, end_var: &str) -> &mut Self {
        self.connections.push((
            start.into(),
            start_var.into(),
            end.into(),
            end_var.into(),
            None,
        ));
        self
    }

    /// Like [`SystemBuilder::connect`], with the input receiving `transform(output)`.
    pub fn connect_with(
        &mut self,
        start: &str,
        start_var: &str,
        end: &str,
        end_var: &str,
        transform: Transform,
    ) -> &mut Self {
        self.connections.push((
            start.into(),
            start_var.into(),
            end.into(),
            end_var.into(),
            Some(transform),
        ));
        self
    }

    /// Sets a variable before initialization ends (parameters, start values). Later settings
    /// of the same variable win.
    pub fn set(&mut self, component: &str, var: &str, value: Value) -> &mut Self {
        self.settings
            .push((component.into(), var.into(), Setting::Typed(value)));
        self
    }

    /// Like [`SystemBuilder::set`] with `NAME=VALUE` text (`component.variable` in a system,
    /// `variable` for a single FMU); the value is parsed by the variable's type.
    pub fn set_text(&mut self, assignment: &str) -> Result<&mut Self> {
        let (name, value) = assignment.split_once('=').ok_or_else(|| {
            Error::system(format!("start value \"{assignment}\" is not NAME=VALUE"))
        })?;
        self.settings.push((
            String::new(),
            name.trim().into(),
            Setting::Text(value.trim().into()),
        ));
        Ok(self)
    }

    /// Start time (default: DefaultExperiment, else 0).
    pub fn start_time(&mut self, t: f64) -> &mut Self {
        self.start_time = Some(t);
        self
    }
    /// Stop time (default: DefaultExperiment, else start + 1).
    pub fn stop_time(&mut self, t: f64) -> &mut Self {
        self.stop_time = Some(t);
        self
    }
    /// Macro step size (default: DefaultExperiment, else (stop - start) / 500).
    pub fn step_size(&mut self, h: f64) -> &mut Self {
        self.step_size = Some(h);
        self
    }
    /// The master algorithm.
    pub fn algorithm(&mut self, a: Algorithm) -> &mut Self {
        self.algorithm = a;
        self
    }
    /// The Gauss–Seidel order (component names, each exactly once).
    pub fn order(&mut self, order: Vec<String>) -> &mut Self {
        self.order = Some(order);
        self
    }
    /// Recorded variables: in a system in the selection's order, of a single FMU in fmpy's
    /// (grouped by [`crate::ScalarVariable::record_type`], each group in model-description order).
    pub fn record(&mut self, r: RecordSelection) -> &mut Self {
        self.record = r;
        self
    }
    /// Whether `fmi2SetupExperiment` announces the stop time (default false, so that a
    /// library user may run past it; FMUs may then reject steps beyond it).
    pub fn define_stop_time(&mut self, yes: bool) -> &mut Self {
        self.define_stop_time = yes;
        self
    }
    /// The relative tolerance every FMU gets in `fmi2SetupExperiment` (default: each FMU's
    /// DefaultExperiment tolerance, toleranceDefined false if it has none).
    pub fn tolerance(&mut self, tol: f64) -> &mut Self {
        self.tolerance = Some(tol);
        self
    }
    /// The token a caller stops the built system's runs with (see [`crate::StopToken`]);
    /// without one a run never stops early. Clones of the builder share it.
    pub fn stop_token(&mut self, token: crate::StopToken) -> &mut Self {
        self.stop = Some(token);
        self
    }

    /// Which instances run in child processes and how (see [`crate::isolate`]; default: only
    /// the automatic isolation of single-instance FMUs).
    pub fn isolate(&mut self, opts: crate::IsolateOptions) -> &mut Self {
        self.isolate = opts;
        self
    }

    /// The interface of every component (fmpy's `fmi_type`); default: Co-Simulation if the
    /// FMU has it, else Model Exchange.
    pub fn interface_type(&mut self, t: crate::InterfaceType) -> &mut Self {
        self.interface = Some(t);
        self
    }

    /// The interface of one component (SSP 1.0 `<Component implementation>`); wins over
    /// [`SystemBuilder::interface_type`].
    pub fn component_interface(&mut self, name: &str, t: crate::InterfaceType) -> &mut Self {
        self.interfaces.push((name.to_string(), t));
        self
    }

    /// How Model Exchange components are integrated (solver; their relative tolerance is
    /// [`SystemBuilder::tolerance`]).
    pub fn model_exchange(&mut self, opts: crate::MeOptions) -> &mut Self {
        self.me = opts;
        self
    }

    /// What FMU log messages are forwarded to the `log` facade (default [`LogLevel::Normal`]).
    pub fn log_level(&mut self, l: LogLevel) -> &mut Self {
        self.log_level = l;
        self
    }
    /// The configured start time, if any.
    pub fn get_start_time(&self) -> Option<f64> {
        self.start_time
    }
    /// Names of the components in declaration order.
    pub fn component_names(&self) -> Vec<String> {
        self.components.iter().map(|(n, _)| n.clone()).collect()
    }

    pub(super) fn find(&self, comp: &str, var: &str) -> Result<(usize, ScalarVariable)> {
        let c = self
            .components
            .iter()
            .position(|(n, _)| n == comp)
            .ok_or_else(|| {
                Error::system(format!("unknown component \"{comp}\" (in {comp}.{var})"))
            })?;
        let v = self.components[c]
            .1
            .md
            .variable(var)
            .cloned()
            .ok_or_else(|| {
                Error::system(format!(
                    "component {comp} (FMU {}) has no variable \"{var}\"{}",
                    self.components[c].1.md.model_name,
                    sized_by(&self.components[c].1, var)
                ))
            })?;
        Ok((c, v))
    }

    /// Splits `component.variable` (or takes `variable` of the single FMU).
    pub(super) fn resolve(&self, name: &str) -> Result<(usize, ScalarVariable)> {
        if self.single {
            let (comp, fmu) = &self.components[0];
            return fmu
                .md
                .variable(name)
                .cloned()
                .map(|v| (0, v))
                .ok_or_else(|| {
                    Error::system(format!(
                        "FMU {comp} has no variable \"{name}\"{}",
                        sized_by(fmu, name)
                    ))
                });
        }
        for (i, (comp, _)) in self.components.iter().enumerate() {
            if let Some(var) = name
                .strip_prefix(comp.as_str())
                .and_then(|r| r.strip_prefix('.'))
            {
                return self.find(comp, var).map(|(_, v)| (i, v));
            }
        }
        Err(Error::system(format!(
            "\"{name}\" does not name a component's variable (component.variable; components: {})",
            self.component_names().join(", ")
        )))
    }

    /// The model-description entry of `component.variable` (or `variable` of the single FMU).
    pub fn variable(&self, name: &str) -> Result<ScalarVariable> {
        self.resolve(name).map(|(_, v)| v)
    }

    pub(super) fn full_name(&self, c: usize, var: &str) -> String {
        if self.single {
            var.to_string()
        } else {
            format!("{}.{var}", self.components[c].0)
        }
    }
}

/// Why an element of an array sized by structural parameters (FMI 3.0 section 2.4.7.1) is
/// missing: the array's size in this run and the parameters' values; empty for other names.
fn sized_by(fmu: &Fmu, var: &str) -> String {
    let base = var.split('[').next().unwrap_or(var);
    let Some((_, params)) = fmu
        .md
        .fmi3
        .as_ref()
        .and_then(|f| f.sized_by.iter().find(|(n, _)| n == base))
    else {
        return String::new();
    };
    let prefix = format!("{base}[");
    let len = fmu
        .md
        .variables
        .iter()
        .filter(|v| v.name.starts_with(&prefix))
        .count();
    let values: Vec<String> = params
        .iter()
        .map(
            |p| match fmu.md.variable(p).and_then(|v| v.start.as_ref()) {
                Some(Value::Integer(n)) => format!("{p} = {n}"),
                _ => p.clone(),
            },
        )
        .collect();
    // The FMU is named by the caller; its path may be a folder unpacked from an .ssp.
    format!(
        " ({base} has {len} elements, sized by the structural parameter {})",
        values.join(", ")
    )
}
