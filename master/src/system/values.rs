//! Reading and setting a [`System`]'s variables between steps, and what it is made of.

use super::{Algorithm, System, VarRef};
use crate::error::{Error, Result};
use crate::import::model_description::{ScalarVariable, Value, VarType};

impl System {
    /// Names of the recorded columns (without `time`).
    pub fn columns(&self) -> &[String] {
        &self.columns
    }
    /// Current communication point.
    pub fn time(&self) -> f64 {
        self.time
    }
    /// Macro steps done since the start (restored with snapshots).
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// Start time.
    pub fn start_time(&self) -> f64 {
        self.start_time
    }
    /// Stop time used by [`System::simulate`].
    pub fn stop_time(&self) -> f64 {
        self.stop_time
    }
    /// Macro step size.
    pub fn step_size(&self) -> f64 {
        self.step_size
    }
    /// Sets (or replaces) the token that stops this system's runs (see
    /// [`crate::SystemBuilder::stop_token`]).
    pub fn set_stop_token(&mut self, token: crate::StopToken) {
        self.stop = Some(token);
    }
    /// True once a stop was requested on the system's token (false without a token): for
    /// callers that step the system themselves with [`System::step`].
    #[inline]
    pub fn stop_requested(&self) -> bool {
        self.stop
            .as_ref()
            .is_some_and(crate::StopToken::is_requested)
    }
    /// The algorithm.
    pub fn algorithm(&self) -> &Algorithm {
        &self.algorithm
    }
    /// Component names in declaration order.
    pub fn component_names(&self) -> Vec<&str> {
        self.comps.iter().map(|c| c.name.as_str()).collect()
    }
    /// The execution order (component names).
    pub fn order(&self) -> Vec<&str> {
        self.order
            .iter()
            .map(|&i| self.comps[i].name.as_str())
            .collect()
    }
    /// Resolves `component.variable` (or `variable` for a single FMU) once.
    pub fn var(&self, name: &str) -> Result<VarRef> {
        self.variable(name).map(|(r, _)| r)
    }

    /// Like [`System::var`], with the variable's model-description entry.
    pub fn variable(&self, name: &str) -> Result<(VarRef, &ScalarVariable)> {
        let (ci, v) = if self.single {
            let v = self.comps[0].inst.fmu().md.variable(name).ok_or_else(|| {
                Error::system(format!(
                    "FMU {} has no variable \"{name}\"",
                    self.comps[0].name
                ))
            })?;
            (0, v)
        } else {
            let mut found = None;
            for (i, c) in self.comps.iter().enumerate() {
                if let Some(var) = name
                    .strip_prefix(c.name.as_str())
                    .and_then(|r| r.strip_prefix('.'))
                {
                    let v = c.inst.fmu().md.variable(var).ok_or_else(|| {
                        Error::system(format!("component {} has no variable \"{var}\"", c.name))
                    })?;
                    found = Some((i, v));
                    break;
                }
            }
            found.ok_or_else(|| {
                Error::system(format!("\"{name}\" does not name a component's variable"))
            })?
        };
        let k = match v.ty {
            VarType::Real => Some(0),
            VarType::Integer => Some(1),
            VarType::Boolean => Some(2),
            VarType::String => None,
        };
        let c = &self.comps[ci];
        let slot = k.and_then(|k| {
            c.out_vrs[k]
                .iter()
                .position(|&x| x == v.value_reference)
                .map(|j| c.out[k].start + j)
        });
        Ok((
            VarRef {
                comp: ci,
                vr: v.value_reference,
                ty: v.ty,
                slot,
            },
            v,
        ))
    }

    /// True if a connection feeds this variable (it is one of its component's connected inputs).
    pub fn is_connected_input(&self, r: VarRef) -> bool {
        let k = match r.ty {
            VarType::Real => 0,
            VarType::Integer => 1,
            VarType::Boolean => 2,
            VarType::String => {
                return self.str_conns.iter().any(|c| c.to == (r.comp, r.vr));
            }
        };
        self.comps[r.comp].in_vrs[k].contains(&r.vr)
    }

    /// Reads a variable: from the value buffers if it is read after every step (connected
    /// sources and recorded variables; no FMI call), else with one `fmi2Get*` call.
    pub fn get(&mut self, r: VarRef) -> Result<Value> {
        if let Some(s) = r.slot {
            return Ok(match r.ty {
                VarType::Real => Value::Real(self.real.out_f[s]),
                VarType::Integer => Value::Integer(self.int.out_vals[s]),
                VarType::Boolean => Value::Boolean(self.boolean.out_vals[s] != 0),
                VarType::String => unreachable!(),
            });
        }
        let inst = &mut self.comps[r.comp].inst;
        Ok(match r.ty {
            VarType::Real => {
                let mut x = [0.0];
                inst.get_real(&[r.vr], &mut x)?;
                Value::Real(x[0])
            }
            VarType::Integer => {
                let mut x = [0];
                inst.get_integer(&[r.vr], &mut x)?;
                Value::Integer(x[0])
            }
            VarType::Boolean => {
                let mut x = [0];
                inst.get_boolean(&[r.vr], &mut x)?;
                Value::Boolean(x[0] != 0)
            }
            VarType::String => Value::String(inst.get_string(&[r.vr])?.remove(0)),
        })
    }

    /// The value of a buffered Real/Integer/Boolean variable as f64 without any FMI call
    /// (None if the variable is not read after every step; see [`System::get`]).
    #[inline]
    pub fn buffered(&self, r: VarRef) -> Option<f64> {
        let s = r.slot?;
        Some(match r.ty {
            VarType::Real => self.real.out_f[s],
            VarType::Integer => self.int.out_vals[s] as f64,
            VarType::Boolean => (self.boolean.out_vals[s] != 0) as i32 as f64,
            VarType::String => return None,
        })
    }

    /// Reads a variable by name (see [`System::get`]).
    pub fn value(&mut self, name: &str) -> Result<Value> {
        let r = self.var(name)?;
        self.get(r)
    }

    /// Reads a Real, Integer or Boolean variable by name as f64.
    pub fn real(&mut self, name: &str) -> Result<f64> {
        match self.value(name)? {
            Value::Real(x) => Ok(x),
            Value::Integer(x) => Ok(x as f64),
            Value::Boolean(x) => Ok(x as i32 as f64),
            Value::String(_) => Err(Error::system(format!("{name} is a String"))),
        }
    }

    /// Sets a variable between steps (tunable parameters, unconnected inputs). The value
    /// takes effect in the next step. A connected input cannot be set (the connection would
    /// overwrite it).
    pub fn set(&mut self, r: VarRef, value: &Value) -> Result<()> {
        let c = &self.comps[r.comp];
        if let Some(k) = match r.ty {
            VarType::Real => Some(0),
            VarType::Integer => Some(1),
            VarType::Boolean => Some(2),
            VarType::String => None,
        } {
            if c.in_vrs[k].contains(&r.vr) {
                return Err(Error::system(format!(
                    "{}: the variable with value reference {} is a connected input",
                    c.name, r.vr
                )));
            }
        }
        let inst = &mut self.comps[r.comp].inst;
        match (r.ty, value) {
            (VarType::Real, Value::Real(x)) => inst.set_real(&[r.vr], &[*x]),
            (VarType::Real, Value::Integer(x)) => inst.set_real(&[r.vr], &[*x as f64]),
            (VarType::Integer, Value::Integer(x)) => inst.set_integer(&[r.vr], &[*x]),
            (VarType::Boolean, Value::Boolean(x)) => inst.set_boolean(&[r.vr], &[*x as i32]),
            (VarType::String, Value::String(x)) => inst.set_string(&[r.vr], &[x.as_str()]),
            (ty, v) => Err(Error::system(format!(
                "value {v:?} does not fit a {} variable",
                ty.name()
            ))),
        }
    }

    /// Sets a variable by name (see [`System::set`]).
    pub fn set_value(&mut self, name: &str, value: Value) -> Result<()> {
        let r = self.var(name)?;
        self.set(r, &value).map_err(|e| match e {
            Error::System(m) => Error::system(format!("{name}: {m}")),
            e => e,
        })
    }
}
