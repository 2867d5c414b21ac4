//! Type erasure of the model: the C functions are not generic, so an instance holds its model
//! as a `Box<dyn ErasedModel>`; only `fmi2Instantiate` picks the model type (by GUID) from the
//! binary's [`ModelEntry`] list.

use super::bincode_options::bincode_opts;
use crate::model::{Context, Model, ModelError, Values};
use crate::spec::ModelSpec;

/// What the export layer needs from a model, without its type. Implemented for every
/// [`Model`] by a private wrapper; not meant to be implemented by hand.
pub trait ErasedModel: Send {
    fn initialize(
        &mut self,
        start_time: f64,
        values: &mut Values,
        ctx: &Context,
    ) -> Result<(), ModelError>;
    fn do_step(
        &mut self,
        t: f64,
        h: f64,
        values: &mut Values,
        ctx: &Context,
    ) -> Result<(), ModelError>;
    fn on_call(
        &mut self,
        call: &str,
        time: f64,
        values: &Values,
        ctx: &Context,
    ) -> Result<(), ModelError>;
    fn setup_experiment(&mut self, tolerance: Option<f64>);
    fn step_commit(&mut self, no_set_prior: bool);
    fn clone_box(&self) -> Box<dyn ErasedModel>;
    fn serialize(&self) -> Result<Vec<u8>, String>;
    /// A model of the same type read from `bytes` (never panics on garbage).
    fn deserialize(&self, bytes: &[u8]) -> Result<Box<dyn ErasedModel>, String>;
    /// The model's own invariants of a decoded state ([`Model::check_restored`]).
    fn check_restored(&self, values: &Values) -> Result<(), String>;
    /// Rebuilds what a state from elsewhere cannot be trusted with ([`Model::adopt_foreign`]).
    fn adopt_foreign(&mut self, values: &Values) -> Result<Option<String>, String>;
}

struct ModelBox<T: Model>(T);

impl<T: Model> ErasedModel for ModelBox<T> {
    fn initialize(
        &mut self,
        start_time: f64,
        values: &mut Values,
        ctx: &Context,
    ) -> Result<(), ModelError> {
        self.0.initialize(start_time, values, ctx)
    }
    fn do_step(
        &mut self,
        t: f64,
        h: f64,
        values: &mut Values,
        ctx: &Context,
    ) -> Result<(), ModelError> {
        self.0.do_step(t, h, values, ctx)
    }
    fn on_call(
        &mut self,
        call: &str,
        time: f64,
        values: &Values,
        ctx: &Context,
    ) -> Result<(), ModelError> {
        self.0.on_call(call, time, values, ctx)
    }
    fn setup_experiment(&mut self, tolerance: Option<f64>) {
        self.0.setup_experiment(tolerance)
    }
    fn step_commit(&mut self, no_set_prior: bool) {
        self.0.step_commit(no_set_prior)
    }
    fn clone_box(&self) -> Box<dyn ErasedModel> {
        Box::new(ModelBox(self.0.clone()))
    }
    fn serialize(&self) -> Result<Vec<u8>, String> {
        use bincode::Options;
        bincode_opts(u64::MAX)
            .serialize(&self.0)
            .map_err(|e| e.to_string())
    }
    fn deserialize(&self, bytes: &[u8]) -> Result<Box<dyn ErasedModel>, String> {
        use bincode::Options;
        let m: T = bincode_opts(bytes.len() as u64)
            .deserialize(bytes)
            .map_err(|e| e.to_string())?;
        Ok(Box::new(ModelBox(m)))
    }
    fn check_restored(&self, values: &Values) -> Result<(), String> {
        self.0.check_restored(values)
    }
    fn adopt_foreign(&mut self, values: &Values) -> Result<Option<String>, String> {
        self.0.adopt_foreign(values)
    }
}

/// Creates the erased model of one type at `fmi2Instantiate`.
pub type CreateFn = fn(&Values, &Context) -> Result<Box<dyn ErasedModel>, ModelError>;

/// One model type of a binary: its spec and how to create it. Built by
/// [`export_fmus!`](crate::export_fmus).
#[derive(Clone, Copy)]
pub struct ModelEntry {
    pub spec: fn() -> &'static ModelSpec,
    pub create: CreateFn,
}

fn create_model<T: Model>(
    values: &Values,
    ctx: &Context,
) -> Result<Box<dyn ErasedModel>, ModelError> {
    Ok(Box::new(ModelBox(T::instantiate(values, ctx)?)))
}

impl ModelEntry {
    /// The entry of model type `T`.
    pub const fn of<T: Model>() -> ModelEntry {
        ModelEntry {
            spec: T::spec,
            create: create_model::<T>,
        }
    }
}
