//! Conformance checks of an FMI 2.0 co-simulation binary, driven through its raw C API exactly
//! as an importer calls it: illegal call sequences, NULL pointers, errors and recovery, FMU-state
//! round trips, leaks, threads. Each check returns a readable failure; the FMU crates' tests run
//! them on their own built libraries.

use super::import::Description;
use fmi_sys::fmi2::{self as sys, Fmi2Binding};
use std::ffi::CString;
use std::path::Path;
use std::sync::Mutex;

/// Messages the FMUs logged, by instance name (fmi-sys's logger formats them into `log`).
static MESSAGES: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        if let Ok(mut m) = MESSAGES.lock() {
            m.push((r.target().to_string(), r.args().to_string()));
        }
    }
    fn flush(&self) {}
}

/// Routes FMU log messages into the capture (once per process).
pub fn capture_logs() {
    static CAPTURE: Capture = Capture;
    let _ = log::set_logger(&CAPTURE).map(|()| log::set_max_level(log::LevelFilter::Trace));
}

/// What the instance of this name has logged so far.
pub fn messages(instance: &str) -> Vec<String> {
    MESSAGES.lock().map(|m| m.iter().filter(|(i, _)| i == instance).map(|(_, t)| t.clone()).collect()).unwrap_or_default()
}

pub const OK: sys::fmi2Status = sys::fmi2Status_fmi2OK;
pub const ERROR: sys::fmi2Status = sys::fmi2Status_fmi2Error;

/// A binary and its description.
pub struct Library {
    pub binding: Fmi2Binding,
    pub description: Description,
}

impl Library {
    pub fn load(binary: &Path, model_description: &str) -> Result<Library, String> {
        capture_logs();
        let description = Description::parse(model_description)?;
        let binding = unsafe { Fmi2Binding::new(binary) }.map_err(|e| format!("{}: {e}", binary.display()))?;
        Ok(Library { binding, description })
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.description.variable(name).map(|v| v.value_reference).unwrap_or_else(|e| panic!("{e}"))
    }
}

/// One instance, freed on drop. Calls return the raw fmi2Status.
pub struct Instance<'a> {
    pub lib: &'a Library,
    pub c: sys::fmi2Component,
    pub name: String,
    _callbacks: Box<sys::fmi2CallbackFunctions>,
}

fn callbacks() -> Box<sys::fmi2CallbackFunctions> {
    Box::new(sys::fmi2CallbackFunctions {
        logger: Some(sys::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    })
}

impl<'a> Instance<'a> {
    /// fmi2Instantiate with the given GUID and type; `None` when it returns NULL.
    pub fn raw(lib: &'a Library, name: &str, guid: &str, kind: sys::fmi2Type) -> Option<Instance<'a>> {
        Self::instantiate(lib, name, guid, kind, "file:///tmp/")
    }

    /// fmi2Instantiate with the given fmuResourceLocation; `None` when it returns NULL.
    pub fn with_resources(lib: &'a Library, name: &str, resource_location: &str) -> Option<Instance<'a>> {
        Self::instantiate(lib, name, &lib.description.guid, sys::fmi2Type_fmi2CoSimulation, resource_location)
    }

    fn instantiate(lib: &'a Library, name: &str, guid: &str, kind: sys::fmi2Type, location: &str) -> Option<Instance<'a>> {
        let callbacks = callbacks();
        let (n, g, l) = (CString::new(name).ok()?, CString::new(guid).ok()?, CString::new(location).ok()?);
        let c = unsafe { lib.binding.fmi2Instantiate(n.as_ptr(), kind, g.as_ptr(), l.as_ptr(), &*callbacks, 0, 0) };
        (!c.is_null()).then(|| Instance { lib, c, name: name.to_string(), _callbacks: callbacks })
    }

    pub fn new(lib: &'a Library, name: &str) -> Instance<'a> {
        Self::raw(lib, name, &lib.description.guid, sys::fmi2Type_fmi2CoSimulation)
            .unwrap_or_else(|| panic!("fmi2Instantiate failed for {name}: {:?}", messages(name)))
    }

    /// Instantiated, set up at t = 0 and through initialization mode.
    pub fn initialized(lib: &'a Library, name: &str) -> Instance<'a> {
        let i = Self::new(lib, name);
        assert_eq!(i.setup(), OK);
        assert_eq!(i.enter(), OK);
        assert_eq!(i.exit(), OK, "{:?}", messages(name));
        i
    }

    pub fn setup(&self) -> sys::fmi2Status {
        unsafe { self.lib.binding.fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0) }
    }
    pub fn enter(&self) -> sys::fmi2Status {
        unsafe { self.lib.binding.fmi2EnterInitializationMode(self.c) }
    }
    pub fn exit(&self) -> sys::fmi2Status {
        unsafe { self.lib.binding.fmi2ExitInitializationMode(self.c) }
    }
    pub fn terminate(&self) -> sys::fmi2Status {
        unsafe { self.lib.binding.fmi2Terminate(self.c) }
    }
    pub fn reset(&self) -> sys::fmi2Status {
        unsafe { self.lib.binding.fmi2Reset(self.c) }
    }
    pub fn step(&self, t: f64, h: f64) -> sys::fmi2Status {
        unsafe { self.lib.binding.fmi2DoStep(self.c, t, h, 0) }
    }
    pub fn set(&self, vrs: &[u32], values: &[f64]) -> sys::fmi2Status {
        unsafe { self.lib.binding.fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    pub fn set_integer(&self, vr: u32, value: i32) -> sys::fmi2Status {
        unsafe { self.lib.binding.fmi2SetInteger(self.c, &vr, 1, &value) }
    }
    pub fn get(&self, vrs: &[u32]) -> (sys::fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        let s = unsafe { self.lib.binding.fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }
    pub fn get_state(&self, state: &mut sys::fmi2FMUstate) -> sys::fmi2Status {
        unsafe { self.lib.binding.fmi2GetFMUstate(self.c, state) }
    }
    // The FMU state is an opaque handle that only the FMU dereferences (and must check: the checks
    // below pass NULL and stale handles on purpose), so these wrappers stay safe to call.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn set_state(&self, state: sys::fmi2FMUstate) -> sys::fmi2Status {
        unsafe { self.lib.binding.fmi2SetFMUstate(self.c, state) }
    }
    pub fn free_state(&self, state: &mut sys::fmi2FMUstate) -> sys::fmi2Status {
        unsafe { self.lib.binding.fmi2FreeFMUstate(self.c, state) }
    }
    // The FMU state is an opaque handle that only the FMU dereferences (and must check: the checks
    // below pass NULL and stale handles on purpose), so these wrappers stay safe to call.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn serialize(&self, state: sys::fmi2FMUstate) -> Result<Vec<u8>, sys::fmi2Status> {
        let mut size = 0usize;
        let s = unsafe { self.lib.binding.fmi2SerializedFMUstateSize(self.c, state, &mut size) };
        if s != OK {
            return Err(s);
        }
        let mut bytes = vec![0u8; size];
        let s = unsafe {
            self.lib.binding.fmi2SerializeFMUstate(self.c, state, bytes.as_mut_ptr() as *mut sys::fmi2Byte, size)
        };
        if s == OK {
            Ok(bytes)
        } else {
            Err(s)
        }
    }
    pub fn deserialize(&self, bytes: &[u8], state: &mut sys::fmi2FMUstate) -> sys::fmi2Status {
        unsafe {
            self.lib.binding.fmi2DeSerializeFMUstate(self.c, bytes.as_ptr() as *const sys::fmi2Byte, bytes.len(), state)
        }
    }
    pub fn directional(&self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> (sys::fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; unknowns.len()];
        let s = unsafe {
            self.lib.binding.fmi2GetDirectionalDerivative(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        (s, out)
    }
    /// Messages this instance logged since it was created.
    pub fn log(&self) -> Vec<String> {
        messages(&self.name)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        unsafe { self.lib.binding.fmi2FreeInstance(self.c) }
    }
}

/// Bytes the C heap has handed out and not taken back (glibc's mallinfo2), for leak checks of
/// code inside a loaded library. None where the C library has no such count (Windows, musl).
#[cfg(all(target_os = "linux", target_env = "gnu"))]
pub fn heap_in_use() -> Option<usize> {
    Some(unsafe { libc::mallinfo2().uordblks })
}

#[cfg(not(all(target_os = "linux", target_env = "gnu")))]
pub fn heap_in_use() -> Option<usize> {
    None
}

/// Builds an FMU crate's cdylib in the dev profile (cargo builds only the rlib for its tests)
/// and loads it with the crate's generated model description.
pub fn build_and_load(manifest_dir: &Path, package: &str, model_description: &str) -> Library {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = std::process::Command::new(cargo)
        .args(["build", "--quiet", "-p", package, "--lib"])
        .current_dir(manifest_dir)
        .status()
        .expect("cargo runs");
    assert!(status.success(), "building the {package} cdylib failed");
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| manifest_dir.join("../../target"));
    Library::load(&target.join(format!("debug/lib{package}.so")), model_description).expect("loads")
}

/// Another FMU crate of the workspace, built and loaded beside the one under test, with its
/// committed modelDescription/<model_identifier>.xml; `manifest_dir` is the calling crate's.
pub fn build_and_load_sibling(manifest_dir: &Path, package: &str, model_identifier: &str) -> Library {
    let description = manifest_dir.join(format!("../../modelDescription/{model_identifier}.xml"));
    let xml = std::fs::read_to_string(&description).unwrap_or_else(|e| panic!("{} (scripts/build-fmus): {e}", description.display()));
    build_and_load(manifest_dir, package, &xml)
}

/// How a test drives an FMU: the inputs it sets, their values at step n, and the step size.
pub struct Drive {
    pub inputs: Vec<u32>,
    pub values: fn(usize) -> Vec<f64>,
    pub step: f64,
}

impl Library {
    fn first(&self, causality: &str, variability: Option<&str>) -> u32 {
        self.description
            .variables
            .iter()
            .find(|v| v.type_name == "Real" && v.causality == causality && variability.is_none_or(|x| v.variability == x))
            .unwrap_or_else(|| panic!("no Real {causality}"))
            .value_reference
    }

    pub fn outputs(&self) -> Vec<u32> {
        self.description
            .variables
            .iter()
            .filter(|v| v.causality == "output" && v.type_name == "Real")
            .map(|v| v.value_reference)
            .collect()
    }
}

/// Steps `steps` times from step `from`, setting the driven inputs first; all outputs after each.
pub fn run(i: &Instance, d: &Drive, from: usize, steps: usize) -> Vec<Vec<f64>> {
    let outs = i.lib.outputs();
    (from..from + steps)
        .map(|n| {
            assert_eq!(i.set(&d.inputs, &(d.values)(n)), OK, "{:?}", i.log());
            assert_eq!(i.step(n as f64 * d.step, d.step), OK, "{:?}", i.log());
            let (s, v) = i.get(&outs);
            assert_eq!(s, OK);
            v
        })
        .collect()
}

pub fn assert_logged(i: &Instance, what: &str) {
    let log = i.log();
    assert!(log.iter().any(|m| m.contains(what)), "expected a log line containing '{what}', got {log:?}");
}

/// The calls FMI 2.0 allows in every state succeed in `phase`: debug logging, and getting,
/// setting and freeing the FMU state.
pub fn assert_any_state_calls(lib: &Library, i: &Instance, phase: &str) {
    assert_eq!(unsafe { lib.binding.fmi2SetDebugLogging(i.c, 0, 0, std::ptr::null()) }, OK, "{phase}: {:?}", i.log());
    let mut state: sys::fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(i.get_state(&mut state), OK, "{phase}: {:?}", i.log());
    assert_eq!(i.set_state(state), OK, "{phase}: {:?}", i.log());
    assert_eq!(i.free_state(&mut state), OK, "{phase}: {:?}", i.log());
}

/// Every call the FMI 2.0 state machine forbids fails with fmi2Error and a reason.
pub fn check_illegal_call_sequences(lib: &Library, prefix: &str) {
    let input = lib.first("input", None);
    let fixed = lib.first("parameter", Some("fixed"));
    let output = lib.first("output", None);
    let name = |s: &str| format!("{prefix}_{s}");

    // What FMI 2.0 allows in every state (its state machine) works before and during
    // initialization and after termination too: debug logging, the FMU state, reset; and the
    // outputs can be read once initialization has begun, after termination as well.
    let i = Instance::new(lib, &name("any_state"));
    for phase in ["Instantiated", "InitializationMode", "Terminated"] {
        if phase == "InitializationMode" {
            assert_eq!(i.setup(), OK);
            assert_eq!(i.enter(), OK);
        } else if phase == "Terminated" {
            assert_eq!(i.exit(), OK);
            assert_eq!(i.terminate(), OK);
        }
        assert_any_state_calls(lib, &i, phase);
        if phase != "Instantiated" {
            assert_eq!(i.get(&[output]).0, OK, "{phase}: {:?}", i.log());
        }
    }
    assert_eq!(i.reset(), OK, "{:?}", i.log());

    // A stop time before the start time is refused; equal to it, accepted.
    let i = Instance::new(lib, &name("stop_before_start"));
    assert_eq!(unsafe { lib.binding.fmi2SetupExperiment(i.c, 0, 0.0, 1.0, 1, 0.5) }, ERROR);
    assert_logged(&i, "stopTime 0.5 is before startTime 1");
    let i = Instance::new(lib, &name("stop_at_start"));
    assert_eq!(unsafe { lib.binding.fmi2SetupExperiment(i.c, 0, 0.0, 1.0, 1, 1.0) }, OK, "{:?}", i.log());

    let i = Instance::new(lib, &name("step_before_init"));
    assert_eq!(i.step(0.0, 1e-3), ERROR);
    assert_logged(&i, "fmi2DoStep is not allowed in state Instantiated");

    let i = Instance::new(lib, &name("step_in_init"));
    assert_eq!(i.setup(), OK);
    assert_eq!(i.enter(), OK);
    assert_eq!(i.step(0.0, 1e-3), ERROR);
    assert_logged(&i, "not allowed in state InitializationMode");

    let i = Instance::new(lib, &name("exit_without_enter"));
    assert_eq!(i.exit(), ERROR);
    assert_logged(&i, "fmi2ExitInitializationMode is not allowed");

    let i = Instance::new(lib, &name("get_before_init"));
    assert_eq!(i.get(&[output]).0, ERROR);
    assert_logged(&i, "fmi2GetReal is not allowed in state Instantiated");

    let i = Instance::initialized(lib, &name("fixed_parameter_after_init"));
    let (_, value) = i.get(&[fixed]);
    assert_eq!(i.set(&[fixed], &value), ERROR);
    assert_logged(&i, "cannot be set in state StepComplete");

    let i = Instance::initialized(lib, &name("set_output"));
    assert_eq!(i.set(&[output], &[1.0]), ERROR);
    assert_logged(&i, "cannot be set");

    let i = Instance::initialized(lib, &name("setup_after_init"));
    assert_eq!(i.setup(), ERROR);
    assert_logged(&i, "fmi2SetupExperiment is not allowed");

    let i = Instance::initialized(lib, &name("wrong_time"));
    assert_eq!(i.step(0.0, 1e-3), OK);
    assert_eq!(i.step(0.0, 1e-3), ERROR, "the same step twice");
    assert_logged(&i, "differs from the end of the last step");
    let i = Instance::initialized(lib, &name("gap"));
    assert_eq!(i.step(0.5, 1e-3), ERROR, "a gap");

    for (n, h) in [0.0, -1e-3, f64::NAN, f64::INFINITY].into_iter().enumerate() {
        let i = Instance::initialized(lib, &name(&format!("bad_step_{n}")));
        assert_eq!(i.step(0.0, h), ERROR, "step size {h}");
        assert_logged(&i, "communicationStepSize");
    }

    let i = Instance::initialized(lib, &name("after_terminate"));
    assert_eq!(i.terminate(), OK);
    assert_eq!(i.step(0.0, 1e-3), ERROR);
    assert_eq!(i.set(&[input], &[0.0]), ERROR);
    assert_eq!(i.get(&[output]).0, OK, "outputs may be read after terminate");
}

/// NULL handles and arrays, unknown value references and categories fail without a crash.
pub fn check_null_pointers_and_unknown_references(lib: &Library, prefix: &str) {
    let b = &lib.binding;
    let output = lib.first("output", None);
    let name = |s: &str| format!("{prefix}_{s}");
    unsafe {
        assert_eq!(b.fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, 0), ERROR);
        assert_eq!(b.fmi2ExitInitializationMode(std::ptr::null_mut()), ERROR);
        b.fmi2FreeInstance(std::ptr::null_mut()); // a no-op
    }
    let i = Instance::initialized(lib, &name("null_vr"));
    let mut value = [0.0];
    assert_eq!(unsafe { b.fmi2GetReal(i.c, std::ptr::null(), 1, value.as_mut_ptr()) }, ERROR);
    assert_logged(&i, "vr is NULL");
    let i = Instance::initialized(lib, &name("null_value"));
    assert_eq!(unsafe { b.fmi2GetReal(i.c, &output, 1, std::ptr::null_mut()) }, ERROR);
    let i = Instance::initialized(lib, &name("null_state"));
    assert_eq!(unsafe { b.fmi2GetFMUstate(i.c, std::ptr::null_mut()) }, ERROR);
    let i = Instance::initialized(lib, &name("null_set_state"));
    assert_eq!(i.set_state(std::ptr::null_mut()), ERROR);
    let i = Instance::initialized(lib, &name("zero_length_null_ok"));
    assert_eq!(unsafe { b.fmi2GetReal(i.c, std::ptr::null(), 0, std::ptr::null_mut()) }, OK);
    let i = Instance::initialized(lib, &name("unknown_vr"));
    assert_eq!(i.get(&[99999]).0, ERROR);
    assert_logged(&i, "unknown Real value reference 99999");
    let i = Instance::initialized(lib, &name("unknown_vr_set"));
    assert_eq!(i.set(&[99999], &[0.0]), ERROR);
    let i = Instance::initialized(lib, &name("unknown_category"));
    let cat = [c"logNothing".as_ptr()];
    assert_eq!(unsafe { b.fmi2SetDebugLogging(i.c, 1, 1, cat.as_ptr()) }, ERROR);
    assert_logged(&i, "unknown log category 'logNothing'");
}

/// After fmi2Error only reading, restoring an earlier state, reset and free are allowed; a
/// restored state or a reset brings the instance back with nothing lost.
pub fn check_error_state_and_recovery(lib: &Library, prefix: &str) {
    let input = lib.first("input", None);
    let outputs = lib.outputs();
    let i = Instance::initialized(lib, &format!("{prefix}_after_error"));
    let (_, held) = i.get(&[input]);
    let mut saved: sys::fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(i.get_state(&mut saved), OK);
    let (_, before) = i.get(&outputs);
    assert_eq!(i.set(&[input], &[f64::NAN]), ERROR);
    assert_logged(&i, "is not a finite number");
    assert_eq!(i.get(&[input]), (OK, held.clone()), "the input keeps its last value");
    assert_eq!(i.step(0.0, 1e-3), ERROR);
    assert_logged(&i, "not allowed in state Error");
    assert_eq!(i.set_state(saved), OK);
    assert_eq!(i.get(&outputs), (OK, before), "restored");
    assert_eq!(i.step(0.0, 1e-3), OK, "{:?}", i.log());
    assert_eq!(i.free_state(&mut saved), OK);
    assert!(saved.is_null());
    assert_eq!(i.set(&[input], &[f64::INFINITY]), ERROR);
    assert_eq!(i.reset(), OK);
    assert_eq!(i.setup(), OK);
    assert_eq!(i.enter(), OK);
    assert_eq!(i.exit(), OK);
    assert_eq!(i.get(&[input]), (OK, held), "reset restores the start values");
}

/// fmi2Instantiate refuses a wrong GUID, Model Exchange and an empty name, with a reason.
pub fn check_instantiate(lib: &Library, prefix: &str) {
    let guid = lib.description.guid.clone();
    let wrong = format!("{prefix}_wrong_guid");
    assert!(Instance::raw(lib, &wrong, "{00000000-0000-0000-0000-000000000000}", sys::fmi2Type_fmi2CoSimulation).is_none());
    assert!(messages(&wrong).iter().any(|m| m.contains("does not match")));
    let me = format!("{prefix}_model_exchange");
    assert!(Instance::raw(lib, &me, &guid, sys::fmi2Type_fmi2ModelExchange).is_none());
    assert!(messages(&me).iter().any(|m| m.contains("Co-Simulation only")));
    assert!(Instance::raw(lib, "", &guid, sys::fmi2Type_fmi2CoSimulation).is_none());
    let a = Instance::new(lib, &format!("{prefix}_several_a"));
    let b = Instance::new(lib, &format!("{prefix}_several_b"));
    assert_ne!(a.c, b.c);
}

/// The functions the capability flags rule out log and fail; the status functions answer.
pub fn check_unsupported_functions(lib: &Library, prefix: &str) {
    let b = &lib.binding;
    let (output, input) = (lib.first("output", None), lib.first("input", None));
    let i = Instance::initialized(lib, &format!("{prefix}_cancel"));
    assert_eq!(unsafe { b.fmi2CancelStep(i.c) }, ERROR);
    assert_logged(&i, "fmi2CancelStep is not supported");
    let i = Instance::initialized(lib, &format!("{prefix}_output_derivatives"));
    let (order, mut value) = ([1], [0.0]);
    assert_eq!(unsafe { b.fmi2GetRealOutputDerivatives(i.c, &output, 1, order.as_ptr(), value.as_mut_ptr()) }, ERROR);
    assert_logged(&i, "maxOutputDerivativeOrder is 0");
    let i = Instance::initialized(lib, &format!("{prefix}_input_derivatives"));
    if lib.description.can_interpolate_inputs {
        // Orders 1 and 2 of an input are taken; an output or a third order is refused.
        let orders = [1, 2];
        assert_eq!(unsafe { b.fmi2SetRealInputDerivatives(i.c, [input, input].as_ptr(), 2, orders.as_ptr(), [0.5, -0.25].as_ptr()) }, OK);
        assert_eq!(unsafe { b.fmi2SetRealInputDerivatives(i.c, &input, 1, [3].as_ptr(), value.as_ptr()) }, ERROR);
        assert_logged(&i, "order 3");
        let j = Instance::initialized(lib, &format!("{prefix}_output_derivative"));
        assert_eq!(unsafe { b.fmi2SetRealInputDerivatives(j.c, &output, 1, order.as_ptr(), value.as_ptr()) }, ERROR);
        assert_logged(&j, "is not an input");
    } else {
        assert_eq!(unsafe { b.fmi2SetRealInputDerivatives(i.c, &input, 1, order.as_ptr(), value.as_ptr()) }, ERROR);
        assert_logged(&i, "canInterpolateInputs is false");
    }
    let i = Instance::initialized(lib, &format!("{prefix}_status"));
    let mut time = 0.0;
    assert_eq!(i.step(0.0, 0.25e-3), OK);
    assert_eq!(unsafe { b.fmi2GetRealStatus(i.c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut time) }, OK);
    assert_eq!(time, 0.25e-3);
    // After fmi2Terminate the status calls still answer (FMI 2.0 allows them there); before
    // initialization they are refused.
    assert_eq!(i.terminate(), OK);
    assert_status_calls(lib, &i, sys::fmi2Status_fmi2OK, 0.25e-3, "Terminated");
    let j = Instance::new(lib, &format!("{prefix}_status_early"));
    assert_eq!(unsafe { b.fmi2GetRealStatus(j.c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut time) }, ERROR);
}

/// fmi2GetStatus (the do-step status), fmi2GetRealStatus (the last successful time) and
/// fmi2GetBooleanStatus (terminated: never asked for) in `phase`.
pub fn assert_status_calls(lib: &Library, i: &Instance, do_step: sys::fmi2Status, last_time: f64, phase: &str) {
    let b = &lib.binding;
    let (mut status, mut time, mut terminated) = (99, f64::NAN, 1);
    assert_eq!(unsafe { b.fmi2GetStatus(i.c, sys::fmi2StatusKind_fmi2DoStepStatus, &mut status) }, OK, "{phase}: {:?}", i.log());
    assert_eq!(unsafe { b.fmi2GetRealStatus(i.c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut time) }, OK, "{phase}");
    assert_eq!(unsafe { b.fmi2GetBooleanStatus(i.c, sys::fmi2StatusKind_fmi2Terminated, &mut terminated) }, OK, "{phase}");
    assert_eq!((status, time, terminated), (do_step, last_time, 0), "{phase}");
}

/// Restoring a state (in memory, from bytes into another instance, or into a model built
/// since the state was taken) replays bit for bit.
pub fn check_state_round_trips(lib: &Library, d: &Drive, prefix: &str) {
    let i = Instance::initialized(lib, &format!("{prefix}_state_round_trip"));
    run(&i, d, 0, 7);
    let mut state: sys::fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(i.get_state(&mut state), OK);
    let first = run(&i, d, 7, 20);
    assert_eq!(i.set_state(state), OK);
    assert_eq!(run(&i, d, 7, 20), first, "restored in memory");
    let bytes = i.serialize(state).expect("serializes");
    let mut restored: sys::fmi2FMUstate = std::ptr::null_mut();
    let other = Instance::initialized(lib, &format!("{prefix}_state_other_instance"));
    assert_eq!(other.deserialize(&bytes, &mut restored), OK, "{:?}", other.log());
    assert_eq!(other.set_state(restored), OK);
    assert_eq!(run(&other, d, 7, 20), first, "restored from bytes in another instance");
    // In memory into another instance (whose model is another build).
    assert_eq!(other.set_state(state), OK, "{:?}", other.log());
    assert_eq!(run(&other, d, 7, 20), first, "restored in memory in another instance");
    // Into a model built since (the reset drops the one the state was taken from).
    assert_eq!(i.reset(), OK);
    assert_eq!(i.setup(), OK);
    assert_eq!(i.enter(), OK);
    assert_eq!(i.exit(), OK);
    assert_eq!(i.set_state(state), OK, "{:?}", i.log());
    assert_eq!(run(&i, d, 7, 20), first, "restored after a reset");
    assert_eq!(i.get_state(&mut state), OK, "overwriting a state in place");
    assert_eq!(i.free_state(&mut state), OK);
    assert_eq!(other.free_state(&mut restored), OK);
}

/// Garbage, truncated, damaged (issue 20: the checksum), other-format and other-model states
/// are refused with a reason.
pub fn check_corrupt_states(lib: &Library, prefix: &str) {
    let i = Instance::initialized(lib, &format!("{prefix}_corrupt_state"));
    let mut state: sys::fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(i.get_state(&mut state), OK);
    let bytes = i.serialize(state).expect("serializes");
    let mut out: sys::fmi2FMUstate = std::ptr::null_mut();
    let flip = |at: usize| {
        let mut b = bytes.clone();
        b[at] ^= 0x01;
        b
    };
    // Another model's state with a checksum that matches: the GUID is what refuses it.
    let resealed = |mut b: Vec<u8>| {
        let body = b.len() - 8;
        let sum = crate::fmi2::instance::fnv1a(&b[..body]);
        b[body..].copy_from_slice(&sum.to_le_bytes());
        b
    };
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("garbage", b"not a state at all".to_vec(), "not a tribodyn FMU state"),
        ("truncated", bytes[..10].to_vec(), "truncated"),
        ("halved", bytes[..bytes.len() / 2].to_vec(), "checksum does not match"),
        ("format", { let mut b = bytes.clone(); b[8] = 99; b }, "state format 99"),
        ("flipped", flip(bytes.len() / 2), "checksum does not match"),
        ("model", resealed(flip(20)), "another model or version"),
    ];
    for (name, data, why) in cases {
        let j = Instance::initialized(lib, &format!("{prefix}_corrupt_{name}"));
        assert_eq!(j.deserialize(&data, &mut out), ERROR, "{name}");
        assert_logged(&j, why);
        assert!(out.is_null());
    }
    assert_eq!(i.free_state(&mut state), OK);
}

/// Thousands of instantiate / initialize / step / state / free cycles leave the C heap as it was.
pub fn check_no_leaks(lib: &Library, d: &Drive, prefix: &str) {
    let name = format!("{prefix}_leak");
    let cycle = || {
        let i = Instance::initialized(lib, &name);
        run(&i, d, 0, 2);
        let mut s: sys::fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(i.get_state(&mut s), OK);
        let bytes = i.serialize(s).unwrap();
        assert_eq!(i.free_state(&mut s), OK);
        drop(bytes);
    };
    // glibc raises its mmap threshold each time it frees an mmapped chunk, so a model with large
    // buffers sees them move from mmap (not in uordblks) to the heap (counted) over the first
    // thousands of cycles without leaking anything; a fixed threshold keeps them where they are.
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 128 * 1024);
    }
    for _ in 0..50 {
        cycle(); // warm up lazily allocated buffers in the test process
    }
    let Some(mut before) = heap_in_use() else {
        eprintln!("{name}: heap-growth check skipped: this C library gives no count of the heap in use (glibc's mallinfo2); the 50 cycles above ran without error");
        return;
    };
    // glibc counts chunks parked in its per-thread caches as in use, so one reading can jump by a
    // few kB whatever the code does, and a model with large buffers settles its free lists over
    // the first windows; a leak grows the heap in every window. Three windows of 1000 cycles: a
    // leak of even one 16-byte block per cycle shows 16 000 bytes in each.
    let mut growth = [0i64; 3];
    for g in growth.iter_mut() {
        for _ in 0..1000 {
            cycle();
        }
        let after = heap_in_use().expect("the heap count was there before the windows");
        *g = after as i64 - before as i64;
        before = after;
    }
    // A leak of L bytes a cycle grows every window by 1000 L, so the cleanest window bounds it:
    // growth ≤ 8 kB there means L < 8.2 B, less than the smallest block malloc hands out (glibc's
    // 32-byte chunk for any request up to 24 bytes). The noise needs the allowance: a model
    // cycling large buffers (the skirt film: ~100 kB per cycle) moves glibc's free lists by
    // 4–8 kB in a window without leaking. Checked by leaking one 16-byte block per
    // instantiate: growth [32064, 32000, 32000] fails it.
    let cleanest = *growth.iter().min().expect("three windows");
    assert!(cleanest <= 8192, "the heap grew in every window of 1000 cycles (by {growth:?} bytes): at least {} bytes a cycle", cleanest / 1000);
}

/// Two instances stepped on two threads give exactly what one gives alone.
pub fn check_threads(lib: &Library, d: &Drive, prefix: &str) {
    let alone = run(&Instance::initialized(lib, &format!("{prefix}_thread_alone")), d, 0, 300);
    let results: Vec<Vec<Vec<f64>>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..2)
            .map(|k| s.spawn(move || run(&Instance::initialized(lib, &format!("{prefix}_thread_{k}")), d, 0, 300)))
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(results[0], alone);
    assert_eq!(results[1], alone);
}

/// logCalls logs every call only while it is on; errors are reported whatever the categories.
pub fn check_logging_categories(lib: &Library, prefix: &str) {
    let b = &lib.binding;
    let i = Instance::initialized(lib, &format!("{prefix}_categories"));
    assert_eq!(i.step(0.0, 1e-3), OK);
    assert!(!i.log().iter().any(|m| m == "fmi2DoStep"), "calls are not logged by default");
    let calls = [c"logCalls".as_ptr()];
    assert_eq!(unsafe { b.fmi2SetDebugLogging(i.c, 1, 1, calls.as_ptr()) }, OK);
    assert_eq!(i.step(1e-3, 1e-3), OK);
    assert_eq!(i.log().iter().filter(|m| *m == "fmi2DoStep").count(), 1);
    let warnings = [c"logStatusWarning".as_ptr()];
    assert_eq!(unsafe { b.fmi2SetDebugLogging(i.c, 1, 1, warnings.as_ptr()) }, OK);
    assert_eq!(i.step(2e-3, 1e-3), OK);
    assert_eq!(i.log().iter().filter(|m| *m == "fmi2DoStep").count(), 1, "logCalls now off");
    assert_eq!(unsafe { b.fmi2SetDebugLogging(i.c, 0, 0, std::ptr::null()) }, OK);
    assert_eq!(i.step(0.0, 1e-3), ERROR);
    assert_logged(&i, "differs from the end of the last step");
}

/// Runs the checks of one test binary one at a time: the leak check reads the process-wide heap,
/// which concurrent tests would disturb.
pub fn serial() -> std::sync::MutexGuard<'static, ()> {
    static SERIAL: Mutex<()> = Mutex::new(());
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}

/// Every generic check, as one call per FMU crate test.
#[macro_export]
macro_rules! conformance_tests {
    ($library:expr, $drive:expr) => {
        mod generic_conformance {
            use super::*;
            use $crate::master::conformance as c;
            #[test]
            fn illegal_call_sequences_fail_and_log() {
                let _serial = c::serial();
                c::check_illegal_call_sequences($library, "seq");
            }
            #[test]
            fn null_pointers_and_unknown_references_fail() {
                let _serial = c::serial();
                c::check_null_pointers_and_unknown_references($library, "null");
            }
            #[test]
            fn an_error_blocks_the_instance_until_reset_or_an_earlier_state() {
                let _serial = c::serial();
                c::check_error_state_and_recovery($library, "error");
            }
            #[test]
            fn instantiate_checks_guid_type_and_name() {
                let _serial = c::serial();
                c::check_instantiate($library, "instantiate");
            }
            #[test]
            fn unsupported_functions_log_and_fail() {
                let _serial = c::serial();
                c::check_unsupported_functions($library, "unsupported");
            }
            #[test]
            fn fmu_state_round_trips_are_bit_exact() {
                let _serial = c::serial();
                c::check_state_round_trips($library, &$drive, "state");
            }
            #[test]
            fn foreign_and_corrupt_states_are_rejected() {
                let _serial = c::serial();
                c::check_corrupt_states($library, "corrupt");
            }
            #[test]
            fn thousand_instantiate_free_cycles_leak_nothing() {
                let _serial = c::serial();
                c::check_no_leaks($library, &$drive, "leak");
            }
            #[test]
            fn two_threads_give_the_results_of_one() {
                let _serial = c::serial();
                c::check_threads($library, &$drive, "threads");
            }
            #[test]
            fn debug_logging_honours_its_categories() {
                let _serial = c::serial();
                c::check_logging_categories($library, "logging");
            }
        }
    };
}
