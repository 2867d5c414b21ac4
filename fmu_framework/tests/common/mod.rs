//! Drives a `fmi2::Model` through its hooks without the export layer.
#![allow(dead_code)]

use fmi2::{Context, Log, Model, ModelError, Value, Values, VarType};

/// A log that drops everything (the hooks under test do not log).
pub struct NullLog;
impl Log for NullLog {
    fn log(&self, _category: &str, _message: &str) {}
    fn warning(&self, _message: &str) {}
}
static LOG: NullLog = NullLog;

pub fn ctx() -> Context<'static> {
    Context {
        instance_name: "test",
        resource_dir: None,
        log: &LOG,
    }
}

/// One instance: the model, its value store and the current communication point.
#[derive(Clone)]
pub struct Sim<M: Model> {
    pub m: M,
    pub v: Values,
    pub t: f64,
    pub t0: f64,
    pub steps: u64,
}

fn vr<M: Model>(name: &str, ty: VarType) -> usize {
    let var = M::spec()
        .by_name(name)
        .unwrap_or_else(|| panic!("{} has no variable {name}", M::spec().model_identifier));
    assert_eq!(var.ty, ty, "{name} has type {:?}", var.ty);
    var.vr as usize
}

impl<M: Model> Sim<M> {
    pub fn new() -> Self {
        let v = Values::from_spec(M::spec());
        let m = M::instantiate(&v, &ctx()).expect("instantiate");
        Sim {
            m,
            v,
            t: 0.0,
            t0: 0.0,
            steps: 0,
        }
    }

    pub fn has(name: &str) -> bool {
        M::spec().by_name(name).is_some()
    }

    pub fn set(&mut self, name: &str, x: f64) -> &mut Self {
        let i = vr::<M>(name, VarType::Real);
        self.v.reals[i] = x;
        self
    }
    pub fn set_bool(&mut self, name: &str, x: bool) -> &mut Self {
        let i = vr::<M>(name, VarType::Boolean);
        self.v.booleans[i] = x;
        self
    }
    pub fn set_int(&mut self, name: &str, x: i32) -> &mut Self {
        let i = vr::<M>(name, VarType::Integer);
        self.v.integers[i] = x;
        self
    }
    pub fn set_str(&mut self, name: &str, x: &str) -> &mut Self {
        let i = vr::<M>(name, VarType::String);
        self.v.strings[i] = x.to_string();
        self
    }
    pub fn r(&self, name: &str) -> f64 {
        self.v.reals[vr::<M>(name, VarType::Real)]
    }
    pub fn i(&self, name: &str) -> i32 {
        self.v.integers[vr::<M>(name, VarType::Integer)]
    }
    pub fn b(&self, name: &str) -> bool {
        self.v.booleans[vr::<M>(name, VarType::Boolean)]
    }
    /// `base[1..=n]` as a vector.
    pub fn rs(&self, base: &str, n: usize) -> Vec<f64> {
        (1..=n).map(|i| self.r(&format!("{base}[{i}]"))).collect()
    }
    pub fn set_rs(&mut self, base: &str, xs: &[f64]) -> &mut Self {
        for (i, x) in xs.iter().enumerate() {
            self.set(&format!("{base}[{}]", i + 1), *x);
        }
        self
    }

    pub fn init(&mut self) -> Result<(), ModelError> {
        self.init_at(0.0)
    }
    pub fn init_at(&mut self, t0: f64) -> Result<(), ModelError> {
        self.t = t0;
        self.t0 = t0;
        self.m.initialize(t0, &mut self.v, &ctx())
    }

    /// One step of `h` from the current point; the point is `t0 + steps·h` (no drift).
    pub fn step(&mut self, h: f64) -> Result<(), ModelError> {
        self.m.do_step(self.t, h, &mut self.v, &ctx())?;
        self.steps += 1;
        self.t = self.t0 + self.steps as f64 * h;
        Ok(())
    }

    /// One step of `h`, the point accumulated as a master summing steps would (float drift).
    pub fn step_accumulating(&mut self, h: f64) -> Result<(), ModelError> {
        self.m.do_step(self.t, h, &mut self.v, &ctx())?;
        self.steps += 1;
        self.t += h;
        Ok(())
    }
}

/// Every value bit-identical (reals compared by bit pattern).
pub fn same_bits(a: &Values, b: &Values) -> bool {
    a.reals.len() == b.reals.len()
        && a.reals
            .iter()
            .zip(&b.reals)
            .all(|(x, y)| x.to_bits() == y.to_bits())
        && a.integers == b.integers
        && a.booleans == b.booleans
        && a.strings == b.strings
}

/// The start value of a variable (to check defaults).
pub fn start_of<M: Model>(name: &str) -> Option<Value> {
    M::spec().by_name(name).and_then(|v| v.start.clone())
}
