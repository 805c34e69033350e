//! What an FMU crate supplies: a model type and its variable table.

use super::variables::{ModelInfo, ValueRef, Values};
use std::path::Path;

/// How a model call failed: `Discard` asks the master to retry (a smaller step, another state);
/// `Error` means the instance cannot go on without a reset or an earlier FMU state.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    Discard(String),
    Error(String),
}

impl ModelError {
    pub fn message(&self) -> &str {
        match self {
            ModelError::Discard(m) | ModelError::Error(m) => m,
        }
    }
}

impl From<String> for ModelError {
    fn from(message: String) -> Self {
        ModelError::Error(message)
    }
}

/// Where the instance was started from: its resources folder, if the importer gave one.
pub struct Context<'a> {
    pub resources: Option<&'a Path>,
}

/// A co-simulation model. The export layer owns the values of all variables and calls these
/// methods in the order the FMI 2.0 state machine allows; the model never sees the C ABI.
pub trait Model: Clone + Send + Sized + 'static {
    /// The static description: identifier, variables, default experiment, documentation.
    fn info() -> &'static ModelInfo;

    /// Builds the model from the parameter values, checking them. Called when leaving
    /// initialization mode, and whenever a parameter changed before outputs are needed.
    fn new(values: &Values, context: &Context) -> Result<Self, String>;

    /// Writes the outputs for the current inputs and internal state at `time`.
    fn evaluate(&mut self, values: &mut Values, time: f64) -> Result<(), ModelError>;

    /// Advances the internal state from `time` over `step` with the inputs held, taking whatever
    /// internal sub-steps accuracy needs, and writes the outputs at the end of the step. A model
    /// without internal state only evaluates at the end time.
    fn do_step(&mut self, values: &mut Values, time: f64, step: f64) -> Result<(), ModelError> {
        self.evaluate(values, time + step)
    }

    /// The internal state beyond the variable values, for serialized FMU states.
    fn state(&self) -> Vec<f64> {
        Vec::new()
    }

    /// Restores what [`Model::state`] returned (on a model freshly built by [`Model::new`]).
    fn set_state(&mut self, state: &[f64]) -> Result<(), String> {
        if state.is_empty() {
            Ok(())
        } else {
            Err(format!("this model keeps no internal state, got {} values", state.len()))
        }
    }

    /// Where the outputs just computed leave the range in which the model holds: a message
    /// naming the quantity, its value and the limit. The layer then answers fmi2DoStep with
    /// fmi2Warning and logs it (issue 20: a result outside the model's validity is not OK).
    fn validity(&self, _values: &Values) -> Option<String> {
        None
    }

    /// Exact ∂output/∂input (Real value references) at the last evaluation, where the model
    /// knows it; `None` lets the layer take a finite difference.
    fn partial_derivative(&self, _values: &Values, _unknown: ValueRef, _known: ValueRef) -> Option<f64> {
        None
    }
}
