//! Drives a `fmi2::Model` through its hooks without the export layer.
#![allow(dead_code)]

use fmi2::{Context, Log, Model, Values};

/// A log that discards messages (the hooks under test do not log).
pub struct NoLog;
impl Log for NoLog {
    fn log(&self, _category: &str, _message: &str) {}
    fn warning(&self, _message: &str) {}
}

pub fn ctx() -> Context<'static> {
    Context {
        instance_name: "test",
        resource_dir: None,
        log: &NoLog,
    }
}

/// A model with its value store, as the export layer would hold them.
#[derive(Clone)]
pub struct Inst<M: Model> {
    pub model: M,
    pub values: Values,
    pub t: f64,
}

impl<M: Model> Inst<M> {
    /// Instantiates with the start values, lets `setup` change parameters, initializes.
    pub fn new(setup: impl FnOnce(&mut Values)) -> Result<Self, fmi2::ModelError> {
        let mut values = Values::from_spec(M::spec());
        let model = M::instantiate(&values, &ctx())?;
        setup(&mut values);
        let mut inst = Inst {
            model,
            values,
            t: 0.0,
        };
        inst.model.initialize(0.0, &mut inst.values, &ctx())?;
        Ok(inst)
    }

    pub fn step(&mut self, h: f64) {
        self.model
            .do_step(self.t, h, &mut self.values, &ctx())
            .expect("do_step");
        self.t += h;
    }
}

/// Value reference of a Real variable by name.
pub fn real_vr<M: Model>(name: &str) -> fmi2::RealVar {
    let v = M::spec()
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"));
    assert_eq!(v.ty, fmi2::VarType::Real);
    fmi2::RealVar(v.vr)
}
