//! A co-simulation system as the master runs it: components (FMUs with parameter values),
//! connections between their variables, the default experiment, and the master's settings.
//! Read from SSP 1.0 (`System::read`, in `ssp.rs`) or built in code.

use super::ssv::ParameterValue;
use std::collections::BTreeMap;
use std::path::PathBuf;

#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    pub name: String,
    /// The .fmu file.
    pub source: PathBuf,
    /// Start values to set before initialization, in order (inline and .ssv bindings).
    pub parameters: Vec<(String, ParameterValue)>,
}

/// `to = factor · from + offset` (an SSP linear transformation and unit conversion folded).
#[derive(Clone, Debug, PartialEq)]
pub struct Connection {
    pub from_component: String,
    pub from_connector: String,
    pub to_component: String,
    pub to_connector: String,
    pub factor: f64,
    pub offset: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: f64,
}

/// A connector the SSD declares on a component: its name and kind (input, output,
/// parameter, calculatedParameter, inout), to be found in the component's FMU.
#[derive(Clone, Debug, PartialEq)]
pub struct Declared {
    pub component: String,
    pub connector: String,
    pub kind: String,
}

/// Not Clone: it owns the unpacked archive, removed when it is dropped.
#[derive(Debug, Default, PartialEq)]
pub struct System {
    pub name: String,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    /// Every connector the SSD declares (checked against the FMUs when they are loaded).
    pub connectors: Vec<Declared>,
    pub default_experiment: Option<Experiment>,
    /// The master's own settings from the SSD annotation (type "org.tribodyn.master"): key → value
    /// text, e.g. algorithm, step, extrapolation, tolerance.
    pub settings: BTreeMap<String, String>,
    /// Keeps an unpacked .ssp archive alive while the system is in use.
    pub unpacked: Option<PathBuf>,
}

impl Drop for System {
    fn drop(&mut self) {
        if let Some(dir) = &self.unpacked {
            let _ = std::fs::remove_dir_all(dir);
        }
    }
}
