//! One FMU instance: the FMI 2.0 co-simulation state machine, the variable values, and the model.
//! Every method checks that its call is allowed in the current phase (FMI 2.0 section 4.2.4, the
//! table of allowed calls) and fails with a readable message otherwise; the ABI layer logs it.

use super::logger::{Category, Logger};
use super::model::{Context, Model, ModelError};
use super::variables::{Causality, Initial, SetPhase, ValueRef, VarType, Values, Variable};
use std::path::PathBuf;

/// The states of a co-simulation slave. Steps are synchronous, so stepInProgress and
/// stepCanceled never occur.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    Instantiated = 0,
    InitializationMode = 1,
    StepComplete = 2,
    StepFailed = 3,
    Terminated = 4,
    Error = 5,
    Fatal = 6,
}

impl Phase {
    fn from_u8(v: u8) -> Option<Phase> {
        use Phase::*;
        [Instantiated, InitializationMode, StepComplete, StepFailed, Terminated, Error, Fatal]
            .get(v as usize)
            .copied()
    }

    fn bit(self) -> u8 {
        1 << self as u8
    }
}

/// The functions whose allowed phases differ, each with the phases it may be called in.
#[derive(Clone, Copy, Debug)]
pub enum Call {
    SetDebugLogging,
    FreeOrReset,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Get,
    Set,
    FmuState,
    DirectionalDerivative,
    SetInputDerivatives,
    DoStep,
    CancelStep,
    Status,
}

impl Call {
    fn allowed(self) -> u8 {
        use Phase::*;
        let any = Instantiated.bit()
            | InitializationMode.bit()
            | StepComplete.bit()
            | StepFailed.bit()
            | Terminated.bit()
            | Error.bit();
        let after_init = InitializationMode.bit()
            | StepComplete.bit()
            | StepFailed.bit()
            | Terminated.bit()
            | Error.bit();
        match self {
            Call::SetDebugLogging | Call::FreeOrReset | Call::FmuState => any,
            Call::SetupExperiment | Call::EnterInitializationMode => Instantiated.bit(),
            Call::ExitInitializationMode => InitializationMode.bit(),
            Call::Terminate => StepComplete.bit() | StepFailed.bit(),
            Call::Get | Call::DirectionalDerivative => after_init,
            Call::Set | Call::SetInputDerivatives => {
                Instantiated.bit() | InitializationMode.bit() | StepComplete.bit()
            }
            Call::DoStep => StepComplete.bit(),
            Call::CancelStep => 0,
            Call::Status => StepComplete.bit() | StepFailed.bit() | Terminated.bit(),
        }
    }
}

/// What a successful call reports (errors travel as `Err(String)`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outcome {
    Ok,
    Warning,
    Discard,
}

pub type CallResult<T = Outcome> = Result<T, String>;

/// A copy of everything that determines the instance's future: fmi2GetFMUstate.
#[derive(Clone)]
pub struct Snapshot<M> {
    guid: std::sync::Arc<str>,
    phase: Phase,
    time: f64,
    start_time: f64,
    values: Values,
    model: Option<SavedModel<M>>,
    model_stale: bool,
    outputs_stale: bool,
}

/// The model in a snapshot. Taken from a live instance it is the model's state
/// ([`Model::state`]) and the build it came from: restored into that build while the
/// instance still has it, so a snapshot per macro step copies the state, not the model
/// with its work buffers (a skirt film's band matrices). Read from bytes, a model built and
/// checked there.
#[derive(Clone)]
enum SavedModel<M> {
    State { build: u64, state: Vec<f64> },
    Built(M),
}

const STATE_MAGIC: &[u8; 8] = b"TRIBODYN";
/// Format 3 ends with the FNV-1a checksum of the bytes before it.
const STATE_FORMAT: u32 = 3;

/// The 64-bit FNV-1a hash (offset basis 0xcbf29ce484222325, prime 0x100000001b3). As a
/// checksum it catches every change of one byte: each step is a bijection of the running hash.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| (h ^ b as u64).wrapping_mul(0x100_0000_01b3))
}

pub struct Instance<M: Model> {
    pub logger: Logger,
    /// The model's GUID, computed once (it formats the whole variable table).
    guid: std::sync::Arc<str>,
    resources: Option<PathBuf>,
    phase: Phase,
    time: f64,
    start_time: f64,
    values: Values,
    model: Option<M>,
    /// The present model's build: a number no other model built in this process has (a state
    /// taken from one instance may be restored into another of different parameters).
    build: u64,
    /// A parameter changed since the model was built.
    model_stale: bool,
    /// An input or parameter changed since the outputs were computed.
    outputs_stale: bool,
    /// Keeps the strings handed out by fmi2GetString alive until the next call.
    string_buffer: Vec<std::ffi::CString>,
    /// Per variable type, the table position of each value reference (u32::MAX: none), so a
    /// get or set finds its variables without searching the table.
    lookup: [Vec<u32>; 4],
}

fn type_index(t: VarType) -> usize {
    match t {
        VarType::Real => 0,
        VarType::Integer => 1,
        VarType::Boolean => 2,
        VarType::String => 3,
    }
}

fn lookup_table(variables: &[Variable]) -> [Vec<u32>; 4] {
    let mut lookup: [Vec<u32>; 4] = Default::default();
    for (position, v) in variables.iter().enumerate() {
        let column = &mut lookup[type_index(v.var_type)];
        let vr = v.vr as usize;
        if column.len() <= vr {
            column.resize(vr + 1, u32::MAX);
        }
        column[vr] = position as u32;
    }
    lookup
}

impl<M: Model> Instance<M> {
    pub fn new(logger: Logger, resources: Option<PathBuf>) -> Self {
        Instance {
            logger,
            guid: M::info().guid().into(),
            resources,
            phase: Phase::Instantiated,
            time: 0.0,
            start_time: 0.0,
            values: Values::from_table(M::info().variables),
            model: None,
            build: 0,
            model_stale: true,
            outputs_stale: true,
            string_buffer: Vec::new(),
            lookup: lookup_table(M::info().variables),
        }
    }

    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// After a call returned fmi2Error the instance only allows what the error state allows.
    pub fn fail(&mut self, fatal: bool) {
        self.phase = if fatal { Phase::Fatal } else { Phase::Error };
    }

    pub fn require(&self, call: Call, function: &str) -> CallResult<()> {
        if call.allowed() & self.phase.bit() != 0 {
            Ok(())
        } else {
            Err(format!("{function} is not allowed in state {:?}", self.phase))
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> CallResult {
        self.require(Call::SetDebugLogging, "fmi2SetDebugLogging")?;
        self.logger.set_debug_logging(on, categories)?;
        Ok(Outcome::Ok)
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> CallResult {
        self.require(Call::SetupExperiment, "fmi2SetupExperiment")?;
        if !start.is_finite() {
            return Err(format!("fmi2SetupExperiment: startTime = {start} is not finite"));
        }
        if let Some(stop) = stop {
            if !(stop >= start) {
                return Err(format!("fmi2SetupExperiment: stopTime {stop} is before startTime {start}"));
            }
        }
        self.start_time = start;
        self.time = start;
        Ok(Outcome::Ok)
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.require(Call::EnterInitializationMode, "fmi2EnterInitializationMode")?;
        self.phase = Phase::InitializationMode;
        Ok(Outcome::Ok)
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.require(Call::ExitInitializationMode, "fmi2ExitInitializationMode")?;
        self.refresh_outputs()?;
        self.phase = Phase::StepComplete;
        Ok(Outcome::Ok)
    }

    pub fn terminate(&mut self) -> CallResult {
        self.require(Call::Terminate, "fmi2Terminate")?;
        self.phase = Phase::Terminated;
        Ok(Outcome::Ok)
    }

    pub fn reset(&mut self) -> CallResult {
        self.require(Call::FreeOrReset, "fmi2Reset")?;
        self.phase = Phase::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.values = Values::from_table(M::info().variables);
        self.model = None;
        self.model_stale = true;
        self.outputs_stale = true;
        Ok(Outcome::Ok)
    }

    fn context(&self) -> Context<'_> {
        Context { resources: self.resources.as_deref() }
    }

    /// Builds (or rebuilds, keeping the internal state) the model from the current parameters.
    fn ensure_model(&mut self) -> CallResult<()> {
        if self.model.is_some() && !self.model_stale {
            return Ok(());
        }
        let mut model = M::new(&self.values, &self.context())
            .map_err(|e| format!("invalid parameters: {e}"))?;
        if let Some(old) = &self.model {
            model.set_state(&old.state())?;
        }
        self.install(model);
        self.model_stale = false;
        self.outputs_stale = true;
        Ok(())
    }

    /// A newly built model becomes the present one.
    fn install(&mut self, model: M) {
        static BUILDS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);
        self.model = Some(model);
        self.build = BUILDS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    }

    fn refresh_outputs(&mut self) -> CallResult<()> {
        self.ensure_model()?;
        if self.outputs_stale {
            let model = self.model.as_mut().expect("built above");
            model.evaluate(&mut self.values, self.time).map_err(|e| e.message().to_string())?;
            check_outputs::<M>(&self.values)?;
            self.outputs_stale = false;
        }
        Ok(())
    }

    fn variable(&self, var_type: VarType, vr: ValueRef, function: &str) -> CallResult<&'static Variable> {
        self.lookup[type_index(var_type)]
            .get(vr as usize)
            .filter(|&&position| position != u32::MAX)
            .map(|&position| &M::info().variables[position as usize])
            .ok_or_else(|| format!("{function}: unknown {var_type:?} value reference {vr}"))
    }

    /// Reads variables; outputs are brought up to date with the inputs first (direct feedthrough).
    fn get_values<T: Copy>(
        &mut self,
        var_type: VarType,
        function: &str,
        vrs: &[ValueRef],
        out: &mut [T],
        read: impl Fn(&Values, usize) -> T,
    ) -> CallResult {
        self.require(Call::Get, function)?;
        let mut needs_outputs = false;
        for &vr in vrs {
            let v = self.variable(var_type, vr, function)?;
            needs_outputs |= !matches!(v.causality, Causality::Parameter | Causality::Input);
        }
        if needs_outputs {
            self.refresh_outputs()?;
        }
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            *slot = read(&self.values, vr as usize);
        }
        Ok(Outcome::Ok)
    }

    pub fn get_real(&mut self, vrs: &[ValueRef], out: &mut [f64]) -> CallResult {
        self.get_values(VarType::Real, "fmi2GetReal", vrs, out, |v, i| v.reals[i])
    }

    pub fn get_integer(&mut self, vrs: &[ValueRef], out: &mut [i32]) -> CallResult {
        self.get_values(VarType::Integer, "fmi2GetInteger", vrs, out, |v, i| v.integers[i])
    }

    pub fn get_boolean(&mut self, vrs: &[ValueRef], out: &mut [bool]) -> CallResult {
        self.get_values(VarType::Boolean, "fmi2GetBoolean", vrs, out, |v, i| v.booleans[i])
    }

    /// The returned pointers stay valid until the next fmi2GetString call on this instance.
    pub fn get_string(&mut self, vrs: &[ValueRef]) -> CallResult<Vec<*const std::ffi::c_char>> {
        let mut indices = vec![0usize; vrs.len()];
        self.get_values(VarType::String, "fmi2GetString", vrs, &mut indices, |_, i| i)?;
        self.string_buffer = indices
            .iter()
            .map(|&i| std::ffi::CString::new(self.values.strings[i].clone()).unwrap_or_default())
            .collect();
        Ok(self.string_buffer.iter().map(|s| s.as_ptr()).collect())
    }

    fn set_phase(&self) -> SetPhase {
        match self.phase {
            Phase::Instantiated => SetPhase::Instantiated,
            Phase::InitializationMode => SetPhase::Initialization,
            _ => SetPhase::Stepping,
        }
    }

    /// Writes variables all or nothing: every value is checked (settable now, finite, within the
    /// table's min/max) before any is stored, so a rejected call changes nothing. `write` says
    /// whether it changed anything: a value set again unchanged leaves the outputs (and the
    /// model) as they are, so a master that writes every connection at every exchange costs
    /// no re-evaluation of the FMUs whose inputs did not move.
    fn set_values<T: Copy>(
        &mut self,
        var_type: VarType,
        function: &str,
        vrs: &[ValueRef],
        values: &[T],
        check: impl Fn(&Variable, T) -> CallResult<()>,
        write: impl Fn(&mut Values, usize, T) -> bool,
    ) -> CallResult {
        self.require(Call::Set, function)?;
        let phase = self.set_phase();
        for (&vr, &value) in vrs.iter().zip(values) {
            let v = self.variable(var_type, vr, function)?;
            if !v.settable_in(phase) {
                return Err(format!(
                    "{function}: '{}' ({:?}, {:?}) cannot be set in state {:?}",
                    v.name, v.causality, v.variability, self.phase
                ));
            }
            check(v, value).map_err(|e| format!("{function}: {e}"))?;
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            if write(&mut self.values, vr as usize, value) {
                self.model_stale |= self.variable(var_type, vr, function)?.causality == Causality::Parameter;
                self.outputs_stale = true;
            }
        }
        Ok(Outcome::Ok)
    }

    /// A new input value starts without derivatives (fmi2SetRealInputDerivatives sets them).
    pub fn set_real(&mut self, vrs: &[ValueRef], values: &[f64]) -> CallResult {
        let check = |v: &Variable, x: f64| check_range(v, x);
        self.set_values(VarType::Real, "fmi2SetReal", vrs, values, check, |s, i, x| {
            let changed = s.reals[i].to_bits() != x.to_bits() || s.input_derivatives[i] != [0.0; 2];
            s.reals[i] = x;
            s.input_derivatives[i] = [0.0; 2];
            changed
        })
    }

    /// fmi2SetRealInputDerivatives: orders 1 and 2 of Real inputs, for a model that interpolates
    /// its inputs over the next step.
    pub fn set_real_input_derivatives(&mut self, vrs: &[ValueRef], orders: &[i32], values: &[f64]) -> CallResult {
        let f = "fmi2SetRealInputDerivatives";
        self.require(Call::SetInputDerivatives, f)?;
        if !M::info().can_interpolate_inputs {
            return Err(format!("{f} is not supported: canInterpolateInputs is false"));
        }
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(values) {
            let v = self.variable(VarType::Real, vr, f)?;
            if v.causality != Causality::Input {
                return Err(format!("{f}: '{}' is not an input", v.name));
            }
            if !(order == 1 || order == 2) {
                return Err(format!("{f}: order {order} of '{}' is not 1 or 2", v.name));
            }
            if !x.is_finite() {
                return Err(format!("{f}: derivative of '{}' = {x} is not finite", v.name));
            }
        }
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(values) {
            self.values.input_derivatives[vr as usize][order as usize - 1] = x;
        }
        Ok(Outcome::Ok)
    }

    pub fn set_integer(&mut self, vrs: &[ValueRef], values: &[i32]) -> CallResult {
        let check = |v: &Variable, x: i32| check_range(v, x as f64);
        self.set_values(VarType::Integer, "fmi2SetInteger", vrs, values, check, |s, i, x| {
            std::mem::replace(&mut s.integers[i], x) != x
        })
    }

    pub fn set_boolean(&mut self, vrs: &[ValueRef], values: &[bool]) -> CallResult {
        let check = |_: &Variable, _: bool| Ok(());
        self.set_values(VarType::Boolean, "fmi2SetBoolean", vrs, values, check, |s, i, x| {
            std::mem::replace(&mut s.booleans[i], x) != x
        })
    }

    pub fn set_string(&mut self, vrs: &[ValueRef], values: &[String]) -> CallResult {
        let indices: Vec<usize> = (0..values.len()).collect();
        let check = |_: &Variable, _: usize| Ok(());
        self.set_values(VarType::String, "fmi2SetString", vrs, &indices, check, |s, i, k| {
            let changed = s.strings[i] != values[k];
            s.strings[i].clone_from(&values[k]);
            changed
        })
    }

    pub fn do_step(&mut self, time: f64, step: f64) -> CallResult {
        self.require(Call::DoStep, "fmi2DoStep")?;
        if !(step > 0.0) || !step.is_finite() {
            return Err(format!("fmi2DoStep: communicationStepSize = {step} must be positive and finite"));
        }
        // Masters compute the communication point their own way (n·h or a running sum); allow
        // the rounding of that, but not a gap or an overlap.
        let tolerance = 1e-3 * step + 1e-9 * self.time.abs();
        if !time.is_finite() || (time - self.time).abs() > tolerance {
            return Err(format!(
                "fmi2DoStep: currentCommunicationPoint = {time} differs from the end of the last step {}",
                self.time
            ));
        }
        self.ensure_model()?;
        let model = self.model.as_mut().expect("built above");
        match model.do_step(&mut self.values, time, step) {
            Ok(()) => {}
            Err(ModelError::Discard(m)) => {
                self.phase = Phase::StepFailed;
                self.logger.log(Category::Warning, &format!("fmi2DoStep discarded: {m}"));
                return Ok(Outcome::Discard);
            }
            Err(ModelError::Error(m)) => return Err(format!("fmi2DoStep: {m}")),
        }
        check_outputs::<M>(&self.values)?;
        self.time = time + step;
        self.outputs_stale = false;
        if let Some(why) = self.model.as_ref().and_then(|m| m.validity(&self.values)) {
            self.logger.log(Category::Warning, &format!("fmi2DoStep: at t = {}: {why}", self.time));
            return Ok(Outcome::Warning);
        }
        Ok(Outcome::Ok)
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn get_fmu_state(&mut self) -> CallResult<Snapshot<M>> {
        self.require(Call::FmuState, "fmi2GetFMUstate")?;
        Ok(Snapshot {
            guid: self.guid.clone(),
            phase: self.phase,
            time: self.time,
            start_time: self.start_time,
            values: self.values.clone(),
            model: self.model.as_ref().map(|m| SavedModel::State { build: self.build, state: m.state() }),
            model_stale: self.model_stale,
            outputs_stale: self.outputs_stale,
        })
    }

    pub fn set_fmu_state(&mut self, snapshot: &Snapshot<M>) -> CallResult {
        self.require(Call::FmuState, "fmi2SetFMUstate")?;
        if snapshot.guid != self.guid {
            return Err(format!("fmi2SetFMUstate: the state belongs to another model (GUID {})", snapshot.guid));
        }
        // The model first (it may fail), then the rest.
        match &snapshot.model {
            None => self.model = None,
            Some(SavedModel::Built(m)) => self.install(m.clone()),
            Some(SavedModel::State { build, state }) => {
                let present = if self.build == *build { self.model.take() } else { None };
                match present {
                    Some(mut m) => {
                        let restored = m.set_state(state);
                        self.model = Some(m);
                        restored.map_err(|e| format!("fmi2SetFMUstate: {e}"))?;
                    }
                    None => {
                        let mut m = M::new(&snapshot.values, &self.context()).map_err(|e| format!("fmi2SetFMUstate: {e}"))?;
                        m.set_state(state).map_err(|e| format!("fmi2SetFMUstate: {e}"))?;
                        self.install(m);
                    }
                }
            }
        }
        self.phase = snapshot.phase;
        self.time = snapshot.time;
        self.start_time = snapshot.start_time;
        self.values = snapshot.values.clone();
        self.model_stale = snapshot.model_stale;
        self.outputs_stale = snapshot.outputs_stale;
        Ok(Outcome::Ok)
    }

    pub fn serialize(&self, snapshot: &Snapshot<M>) -> CallResult<Vec<u8>> {
        self.require(Call::FmuState, "fmi2SerializeFMUstate")?;
        let mut w = Vec::new();
        w.extend_from_slice(STATE_MAGIC);
        w.extend_from_slice(&STATE_FORMAT.to_le_bytes());
        put_bytes(&mut w, snapshot.guid.as_bytes());
        w.push(snapshot.phase as u8);
        w.extend_from_slice(&snapshot.time.to_le_bytes());
        w.extend_from_slice(&snapshot.start_time.to_le_bytes());
        w.push(snapshot.model.is_some() as u8);
        w.push(snapshot.model_stale as u8);
        w.push(snapshot.outputs_stale as u8);
        let v = &snapshot.values;
        put_len(&mut w, v.reals.len());
        v.reals.iter().for_each(|x| w.extend_from_slice(&x.to_le_bytes()));
        put_len(&mut w, v.integers.len());
        v.integers.iter().for_each(|x| w.extend_from_slice(&x.to_le_bytes()));
        put_len(&mut w, v.booleans.len());
        v.booleans.iter().for_each(|&x| w.push(x as u8));
        put_len(&mut w, v.strings.len());
        v.strings.iter().for_each(|s| put_bytes(&mut w, s.as_bytes()));
        v.input_derivatives.iter().flatten().for_each(|x| w.extend_from_slice(&x.to_le_bytes()));
        let state = match &snapshot.model {
            None => Vec::new(),
            Some(SavedModel::State { state, .. }) => state.clone(),
            Some(SavedModel::Built(m)) => m.state(),
        };
        put_len(&mut w, state.len());
        state.iter().for_each(|x| w.extend_from_slice(&x.to_le_bytes()));
        let checksum = fnv1a(&w);
        w.extend_from_slice(&checksum.to_le_bytes());
        Ok(w)
    }

    pub fn deserialize(&self, bytes: &[u8]) -> CallResult<Snapshot<M>> {
        self.require(Call::FmuState, "fmi2DeSerializeFMUstate")?;
        let fail = |what: &str| format!("fmi2DeSerializeFMUstate: {what}");
        let mut r = Reader { bytes, at: 0 };
        if r.take(8)? != STATE_MAGIC {
            return Err(fail("not a tribodyn FMU state"));
        }
        let format = u32::from_le_bytes(r.array()?);
        if format != STATE_FORMAT {
            return Err(fail(&format!("state format {format}, this FMU reads format {STATE_FORMAT}")));
        }
        // The checksum first: a changed byte anywhere is refused before any of it is read.
        let Some(body) = bytes.len().checked_sub(8).filter(|&n| n >= r.at) else {
            return Err(fail("the state is truncated"));
        };
        let (bytes, sum) = bytes.split_at(body);
        if fnv1a(bytes) != u64::from_le_bytes(sum.try_into().expect("8 bytes")) {
            return Err(fail(&format!("the state's checksum does not match its {} bytes: it was changed or damaged", bytes.len())));
        }
        let mut r = Reader { bytes, at: r.at };
        let guid = String::from_utf8_lossy(r.bytes()?).into_owned();
        let info = M::info();
        if *guid != *self.guid {
            return Err(fail(&format!(
                "the state was saved by another model or version (GUID {guid}), this is {} {}",
                info.model_identifier,
                self.guid
            )));
        }
        let phase = Phase::from_u8(r.take(1)?[0]).ok_or_else(|| fail("bad phase"))?;
        let time = f64::from_le_bytes(r.array()?);
        let start_time = f64::from_le_bytes(r.array()?);
        let has_model = r.take(1)?[0] != 0;
        let model_stale = r.take(1)?[0] != 0;
        let outputs_stale = r.take(1)?[0] != 0;
        let mut values = Values::from_table(info.variables);
        r.expect_len(values.reals.len(), "Real values")?;
        for x in values.reals.iter_mut() {
            *x = f64::from_le_bytes(r.array()?);
        }
        r.expect_len(values.integers.len(), "Integer values")?;
        for x in values.integers.iter_mut() {
            *x = i32::from_le_bytes(r.array()?);
        }
        r.expect_len(values.booleans.len(), "Boolean values")?;
        for x in values.booleans.iter_mut() {
            *x = r.take(1)?[0] != 0;
        }
        r.expect_len(values.strings.len(), "String values")?;
        for x in values.strings.iter_mut() {
            *x = String::from_utf8_lossy(r.bytes()?).into_owned();
        }
        for x in values.input_derivatives.iter_mut().flatten() {
            *x = f64::from_le_bytes(r.array()?);
        }
        let n = r.len()?;
        let mut state = Vec::with_capacity(n.min(bytes.len() / 8));
        for _ in 0..n {
            state.push(f64::from_le_bytes(r.array()?));
        }
        if r.at != bytes.len() {
            return Err(fail("trailing bytes after the state"));
        }
        let model = if has_model {
            let mut m = M::new(&values, &self.context()).map_err(|e| fail(&e))?;
            m.set_state(&state).map_err(|e| fail(&e))?;
            Some(SavedModel::Built(m))
        } else {
            None
        };
        Ok(Snapshot { guid: guid.into(), phase, time, start_time, values, model, model_stale, outputs_stale })
    }

    /// fmi2GetDirectionalDerivative: dv_unknown = J · dv_known with J = ∂unknowns/∂knowns, exact
    /// where the model supplies the partial derivative, else a central difference on a copy.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[ValueRef],
        knowns: &[ValueRef],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> CallResult {
        self.require(Call::DirectionalDerivative, "fmi2GetDirectionalDerivative")?;
        let f = "fmi2GetDirectionalDerivative";
        for &u in unknowns {
            let v = self.variable(VarType::Real, u, f)?;
            if matches!(v.causality, Causality::Input | Causality::Parameter) {
                return Err(format!("{f}: '{}' is a {:?}, not an unknown", v.name, v.causality));
            }
        }
        for (&k, &dv) in knowns.iter().zip(dv_known) {
            let v = self.variable(VarType::Real, k, f)?;
            let known_ok = v.causality == Causality::Input
                || (self.phase == Phase::InitializationMode
                    && v.causality == Causality::Parameter
                    && v.initial == Some(Initial::Exact));
            if !known_ok {
                return Err(format!("{f}: '{}' cannot be a known in state {:?}", v.name, self.phase));
            }
            if !dv.is_finite() {
                return Err(format!("{f}: seed for '{}' is {dv}", v.name));
            }
        }
        self.refresh_outputs()?;
        dv_unknown.iter_mut().for_each(|d| *d = 0.0);
        for (&k, &dv) in knowns.iter().zip(dv_known) {
            let model = self.model.as_ref().expect("refreshed above");
            let exact: Option<Vec<f64>> = unknowns
                .iter()
                .map(|&u| model.partial_derivative(&self.values, u, k))
                .collect();
            let column = match exact {
                Some(column) => column,
                None => self.difference_column(unknowns, k)?,
            };
            for (d, j) in dv_unknown.iter_mut().zip(column) {
                *d += j * dv;
            }
        }
        Ok(Outcome::Ok)
    }

    /// Central difference of the unknowns with respect to one known, on copies of the model.
    fn difference_column(&self, unknowns: &[ValueRef], known: ValueRef) -> CallResult<Vec<f64>> {
        let info = M::info();
        let var = info.variable(VarType::Real, known).expect("checked by the caller");
        let x = self.values.real(known);
        let delta = 1e-6 * x.abs().max(var.nominal.unwrap_or(1.0));
        let evaluate_at = |value: f64| -> CallResult<Vec<f64>> {
            let mut values = self.values.clone();
            values.set_real(known, value);
            let mut model = if var.causality == Causality::Parameter {
                M::new(&values, &self.context())?
            } else {
                self.model.clone().expect("refreshed by the caller")
            };
            model.evaluate(&mut values, self.time).map_err(|e| e.message().to_string())?;
            Ok(unknowns.iter().map(|&u| values.real(u)).collect())
        };
        let (plus, minus) = (evaluate_at(x + delta)?, evaluate_at(x - delta)?);
        Ok(plus.iter().zip(&minus).map(|(p, m)| (p - m) / (2.0 * delta)).collect())
    }
}

fn check_range(v: &Variable, x: f64) -> CallResult<()> {
    if !x.is_finite() {
        return Err(format!("'{}' = {x} is not a finite number; the value is kept at its last one", v.name));
    }
    if let Some(min) = v.min {
        if x < min {
            return Err(format!("'{}' = {x} is below its minimum {min}", v.name));
        }
    }
    if let Some(max) = v.max {
        if x > max {
            return Err(format!("'{}' = {x} is above its maximum {max}", v.name));
        }
    }
    Ok(())
}

/// A model must never hand out NaN or infinity; catch it here rather than in the master.
fn check_outputs<M: Model>(values: &Values) -> CallResult<()> {
    for v in M::info().variables {
        if v.var_type == VarType::Real && v.causality == Causality::Output {
            let x = values.real(v.vr);
            if !x.is_finite() {
                return Err(format!("the model computed '{}' = {x}", v.name));
            }
        }
    }
    Ok(())
}

fn put_len(w: &mut Vec<u8>, n: usize) {
    w.extend_from_slice(&(n as u32).to_le_bytes());
}

fn put_bytes(w: &mut Vec<u8>, b: &[u8]) {
    put_len(w, b.len());
    w.extend_from_slice(b);
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> CallResult<&'a [u8]> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len());
        let end = end.ok_or_else(|| "fmi2DeSerializeFMUstate: the state is truncated".to_string())?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }

    fn array<const N: usize>(&mut self) -> CallResult<[u8; N]> {
        Ok(self.take(N)?.try_into().expect("took N bytes"))
    }

    fn len(&mut self) -> CallResult<usize> {
        Ok(u32::from_le_bytes(self.array()?) as usize)
    }

    fn bytes(&mut self) -> CallResult<&'a [u8]> {
        let n = self.len()?;
        self.take(n)
    }

    fn expect_len(&mut self, expected: usize, what: &str) -> CallResult<()> {
        let n = self.len()?;
        if n == expected {
            Ok(())
        } else {
            Err(format!("fmi2DeSerializeFMUstate: {n} {what} in the state, the model has {expected}"))
        }
    }
}

#[cfg(test)]
mod tests {
    //! The state machine's bookkeeping on a small model whose outputs show every value it was
    //! built from: which change rebuilds or re-evaluates, what a state restores, which
    //! communication points and derivative seeds are accepted.
    use super::*;
    use crate::fmi2::variables::Start;
    use crate::fmi2::{DefaultExperiment, ModelInfo};
    use std::cell::Cell;
    use std::ffi::CString;

    thread_local! {
        static BUILDS: Cell<usize> = const { Cell::new(0) };
        static EVALUATIONS: Cell<usize> = const { Cell::new(0) };
    }

    fn counts() -> (usize, usize) {
        (BUILDS.get(), EVALUATIONS.get())
    }

    const P: u32 = 0;
    const U: u32 = 1;
    const Y: u32 = 2;
    const ROOT: u32 = 3;

    const fn boolean_parameter(vr: ValueRef, name: &'static str) -> Variable {
        let mut v = Variable::integer_parameter(vr, name, 0);
        v.var_type = VarType::Boolean;
        v.start = Start::Boolean(false);
        v
    }

    static VARIABLES: [Variable; 7] = [
        Variable::parameter(P, "p", 1.0),
        Variable::input(U, "u", 0.0),
        Variable::output(Y, "y"),
        Variable::output(ROOT, "root"),
        Variable::integer_parameter(0, "n", 0),
        boolean_parameter(0, "b"),
        Variable::string_parameter(0, "s", ""),
    ];

    static INFO: ModelInfo = ModelInfo {
        model_identifier: "Probe",
        model_name: "Probe",
        description: "",
        version: "1",
        variables: &VARIABLES,
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 0.1 },
        documentation: "",
        can_interpolate_inputs: false,
    };

    /// y = p u + x u + n + b + len(s) with the parameters taken when built, and the state
    /// dx/dt = u; root = √u (NaN for a negative input).
    #[derive(Clone)]
    struct Probe {
        p: f64,
        offset: f64,
        x: f64,
    }

    impl Model for Probe {
        fn info() -> &'static ModelInfo {
            &INFO
        }
        fn new(v: &Values, _: &Context) -> Result<Self, String> {
            BUILDS.set(BUILDS.get() + 1);
            let offset = v.integer(0) as f64 + v.booleans[0] as u8 as f64 + v.string(0).len() as f64;
            Ok(Probe { p: v.real(P), offset, x: 0.0 })
        }
        fn evaluate(&mut self, v: &mut Values, _: f64) -> Result<(), ModelError> {
            EVALUATIONS.set(EVALUATIONS.get() + 1);
            let u = v.real(U);
            v.set_real(Y, self.p * u + self.x * u + self.offset);
            v.set_real(ROOT, u.sqrt());
            Ok(())
        }
        fn do_step(&mut self, v: &mut Values, time: f64, step: f64) -> Result<(), ModelError> {
            self.x += v.real(U) * step;
            self.evaluate(v, time + step)
        }
        fn validity(&self, v: &Values) -> Option<String> {
            (v.real(ROOT) > 100.0).then(|| format!("root = {} is past its limit 100", v.real(ROOT)))
        }
        fn state(&self) -> Vec<f64> {
            vec![self.x]
        }
        fn set_state(&mut self, state: &[f64]) -> Result<(), String> {
            self.x = state[0];
            Ok(())
        }
    }

    fn probe() -> Instance<Probe> {
        Instance::new(Logger::new(None, std::ptr::null_mut(), CString::new("probe").unwrap(), false), None)
    }

    fn y(instance: &mut Instance<Probe>) -> f64 {
        let mut out = [0.0];
        instance.get_real(&[Y], &mut out).unwrap();
        out[0]
    }

    /// An instance in initialization mode with the model built (its outputs read once).
    fn initializing() -> Instance<Probe> {
        let mut instance = probe();
        instance.setup_experiment(0.0, None).unwrap();
        instance.enter_initialization_mode().unwrap();
        instance.set_real(&[U], &[2.0]).unwrap();
        assert_eq!(y(&mut instance), 2.0);
        instance
    }

    #[test]
    fn a_changed_integer_boolean_or_string_parameter_rebuilds_the_model_and_an_unchanged_one_does_not() {
        let mut instance = initializing();
        let (builds, _) = counts();
        instance.set_integer(&[0], &[0]).unwrap();
        instance.set_boolean(&[0], &[false]).unwrap();
        instance.set_string(&[0], &[String::new()]).unwrap();
        assert_eq!(y(&mut instance), 2.0);
        assert_eq!(counts().0, builds, "values set again unchanged rebuilt the model");
        instance.set_integer(&[0], &[3]).unwrap();
        assert_eq!(y(&mut instance), 5.0);
        instance.set_boolean(&[0], &[true]).unwrap();
        assert_eq!(y(&mut instance), 6.0);
        instance.set_string(&[0], &["four".to_string()]).unwrap();
        assert_eq!(y(&mut instance), 10.0);
        assert_eq!(counts().0, builds + 3, "each changed parameter rebuilds once");
    }

    /// The communication point may differ from the instance's time by the rounding a master
    /// makes (1e-3 of the step plus 1e-9 of the time), inclusive, and by no more; at a large
    /// time the relative part is what admits the master's own point.
    #[test]
    fn a_communication_point_within_the_rounding_allowance_is_accepted_and_beyond_it_refused() {
        let mut instance = initializing();
        instance.exit_initialization_mode().unwrap();
        // At time 0 the allowance is 1e-3 step exactly (a power of two step keeps it exact).
        let step = 1.0 / 1024.0;
        let allowance = 1e-3 * step;
        assert!(instance.do_step(allowance * 1.5, step).is_err(), "a gap of 1.5 allowances was accepted");
        instance.do_step(allowance, step).unwrap();
        assert_eq!(instance.time(), allowance + step);
        for bad in [0.0, -step, f64::INFINITY, f64::NAN] {
            let refused = instance.do_step(instance.time(), bad).unwrap_err();
            assert!(refused.contains("must be positive and finite"), "step {bad}: {refused}");
        }
        assert!(instance.do_step(f64::NAN, step).is_err(), "a NaN communication point was accepted");
        let mut late = probe();
        late.setup_experiment(1e4, None).unwrap();
        late.enter_initialization_mode().unwrap();
        late.exit_initialization_mode().unwrap();
        // 1e-9 of the time (1e-5) is 10 allowances of 1e-3 step here.
        let step = 1e-3;
        late.do_step(1e4 + 5e-6, step).unwrap();
        assert!(late.do_step(late.time() + 2e-5, step).is_err(), "a gap of twice the allowance was accepted");
    }

    /// A state taken before a parameter changed is restored with the model it was taken from,
    /// not the model built since; one restored into the same build is not rebuilt.
    #[test]
    fn a_state_restores_its_own_parameters_and_the_same_build_is_not_rebuilt() {
        let mut instance = initializing();
        instance.exit_initialization_mode().unwrap();
        instance.do_step(0.0, 0.5).unwrap();
        let saved = instance.get_fmu_state().unwrap();
        instance.do_step(0.5, 0.5).unwrap();
        let continued = y(&mut instance);
        let (builds, _) = counts();
        instance.set_fmu_state(&saved).unwrap();
        assert_eq!(counts().0, builds, "a state restored into its own build rebuilt the model");
        instance.do_step(0.5, 0.5).unwrap();
        assert_eq!(y(&mut instance), continued);

        // Another instance of other parameters takes the state: its model is the saved one.
        let mut other = probe();
        other.setup_experiment(0.0, None).unwrap();
        other.set_real(&[P], &[7.0]).unwrap();
        other.enter_initialization_mode().unwrap();
        other.exit_initialization_mode().unwrap();
        other.set_fmu_state(&saved).unwrap();
        other.do_step(0.5, 0.5).unwrap();
        assert_eq!(y(&mut other), continued, "the restored state kept the other instance's model");
    }

    /// fmi2SerializeFMUstate and fmi2DeSerializeFMUstate carry the phase, the times and both
    /// flags: outputs pending after an input changed are computed after the restore, and up
    /// to date ones are not computed again.
    #[test]
    fn a_serialized_state_keeps_its_phase_times_and_pending_work() {
        let mut instance = initializing();
        instance.exit_initialization_mode().unwrap();
        instance.do_step(0.0, 0.25).unwrap();
        instance.set_real(&[U], &[4.0]).unwrap();
        let pending = instance.get_fmu_state().unwrap();
        assert!(pending.outputs_stale && !pending.model_stale);
        let expected = 4.0 + 0.5 * 4.0;
        let bytes = instance.serialize(&pending).unwrap();
        let restored = instance.deserialize(&bytes).unwrap();
        assert_eq!(
            (restored.phase, restored.time, restored.start_time, restored.model_stale, restored.outputs_stale),
            (pending.phase, pending.time, pending.start_time, pending.model_stale, pending.outputs_stale)
        );
        instance.set_fmu_state(&restored).unwrap();
        assert_eq!(y(&mut instance), expected, "outputs pending in the state were not computed after the restore");

        let current = instance.get_fmu_state().unwrap();
        assert!(!current.outputs_stale && !current.model_stale);
        let restored = instance.deserialize(&instance.serialize(&current).unwrap()).unwrap();
        assert!(!restored.outputs_stale && !restored.model_stale);
        instance.set_fmu_state(&restored).unwrap();
        let before = counts();
        assert_eq!(y(&mut instance), expected);
        assert_eq!(counts(), before, "up-to-date outputs restored from bytes were rebuilt or evaluated again");
    }

    /// dy/du = p + x and dy/dp = u, from central differences (the probe gives no exact partial
    /// derivatives): a parameter is a known only in initialization mode, an output never.
    #[test]
    fn directional_derivatives_take_inputs_always_and_parameters_only_in_initialization() {
        let mut instance = initializing();
        instance.set_real(&[P], &[3.0]).unwrap();
        let mut d = [0.0];
        instance.directional_derivative(&[Y], &[P], &[1.0], &mut d).unwrap();
        assert!((d[0] - 2.0).abs() < 1e-8, "dy/dp = {} (u = 2)", d[0]);
        assert!(instance.directional_derivative(&[Y], &[Y], &[1.0], &mut d).is_err(), "an output as a known");
        instance.exit_initialization_mode().unwrap();
        instance.do_step(0.0, 0.5).unwrap();
        instance.directional_derivative(&[Y], &[U], &[2.0], &mut d).unwrap();
        assert!((d[0] - 2.0 * (3.0 + 1.0)).abs() < 1e-7, "dy/du seeded 2 = {} (p = 3, x = 1)", d[0]);
        let refused = instance.directional_derivative(&[Y], &[P], &[1.0], &mut d);
        assert!(refused.unwrap_err().contains("cannot be a known in state StepComplete"));
        assert!(instance.directional_derivative(&[P], &[U], &[1.0], &mut d).is_err(), "a parameter as an unknown");
        // The difference step scales with the value (1e-6 of it): d√u/du to 1e-7 at u = 4 and
        // at 1e4, where a fixed or inverse step would lose it to truncation or rounding.
        for u in [4.0, 1e4] {
            instance.set_real(&[U], &[u]).unwrap();
            instance.directional_derivative(&[ROOT], &[U], &[1.0], &mut d).unwrap();
            let exact = 0.5 / f64::sqrt(u);
            assert!((d[0] / exact - 1.0).abs() < 1e-7, "d√u/du at u = {u}: {} against {exact}", d[0]);
        }
    }

    /// A non-finite Real output is an error at fmi2GetReal and at fmi2DoStep.
    #[test]
    fn a_non_finite_output_is_refused_naming_it() {
        let mut instance = initializing();
        instance.set_real(&[U], &[-1.0]).unwrap();
        let mut out = [0.0];
        let refused = instance.get_real(&[Y], &mut out).unwrap_err();
        assert!(refused.contains("'root' = NaN"), "{refused}");
        let mut stepping = initializing();
        stepping.exit_initialization_mode().unwrap();
        stepping.set_real(&[U], &[-1.0]).unwrap();
        assert!(stepping.do_step(0.0, 0.1).unwrap_err().contains("'root' = NaN"));
    }

    /// Issue 20: a flipped bit anywhere in a serialized state, or a state cut short at any
    /// length, is refused with the reason, and the instance keeps its own state.
    #[test]
    fn a_damaged_or_truncated_serialized_state_is_refused() {
        let mut instance = initializing();
        instance.exit_initialization_mode().unwrap();
        instance.do_step(0.0, 0.25).unwrap();
        let state = instance.get_fmu_state().unwrap();
        let bytes = instance.serialize(&state).unwrap();
        assert!(instance.deserialize(&bytes).is_ok());
        for bit in 0..8 * bytes.len() {
            let mut damaged = bytes.clone();
            damaged[bit / 8] ^= 1 << (bit % 8);
            let refused = instance.deserialize(&damaged).err().unwrap_or_else(|| panic!("bit {bit} flipped was accepted"));
            assert!(refused.starts_with("fmi2DeSerializeFMUstate: "), "{refused}");
        }
        let mut flipped = bytes.clone();
        flipped[40] ^= 4;
        assert!(instance.deserialize(&flipped).err().unwrap().contains("checksum does not match"));
        for length in 0..bytes.len() {
            let refused = instance.deserialize(&bytes[..length]).err();
            assert!(refused.is_some_and(|e| e.starts_with("fmi2DeSerializeFMUstate: ")), "cut to {length} bytes");
        }
        instance.do_step(0.25, 0.25).unwrap();
        assert_eq!(y(&mut instance), 2.0 + 1.0 * 2.0);
    }

    /// Issue 20: a step whose outputs leave the model's validity is answered with fmi2Warning
    /// (the outputs kept, the step taken); inside it, with fmi2OK.
    #[test]
    fn a_step_outside_the_models_validity_is_a_warning() {
        let mut instance = initializing();
        instance.exit_initialization_mode().unwrap();
        assert_eq!(instance.do_step(0.0, 0.5), Ok(Outcome::Ok));
        instance.set_real(&[U], &[1e4 + 1.0]).unwrap();
        assert_eq!(instance.do_step(0.5, 0.5), Ok(Outcome::Warning));
        assert_eq!(instance.time(), 1.0);
        instance.set_real(&[U], &[4.0]).unwrap();
        assert_eq!(instance.do_step(1.0, 0.5), Ok(Outcome::Ok));
    }

    #[test]
    fn the_probe_table_is_valid() {
        INFO.validate().unwrap();
    }
}
