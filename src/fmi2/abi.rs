//! The C ABI: the 34 functions of the FMI 2.0 common and co-simulation API, generic over the
//! model. [`export_fmu!`](crate::export_fmu) instantiates them for one model type with the
//! exact C names and signatures. Every function checks its pointers, catches panics, logs why
//! it fails, and returns the status the standard asks for.

// The entry points' safety contract is the FMI 2.0 standard's (a component from instantiate,
// arrays of the lengths given), not one each function could restate.
#![allow(clippy::missing_safety_doc)]

use super::instance::{fnv1a, CallResult, Instance, Outcome, Snapshot};
use super::logger::{Category, Logger};
use super::model::Model;
use super::resource_uri::resource_path;
use super::variables::ValueRef;
use fmi_sys::fmi2::*;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

/// Tags a live instance so a stray pointer is recognised before it is used.
const INSTANCE_TAG: u64 = 0x7472_6962_6f64_796e; // "tribodyn"

#[repr(C)]
struct Tagged<M: Model> {
    tag: u64,
    instance: Instance<M>,
}

#[repr(C)]
struct TaggedState<M: Model> {
    tag: u64,
    snapshot: Snapshot<M>,
}

pub const TYPES_PLATFORM: &CStr = c"default";
pub const VERSION: &CStr = c"2.0";

fn status(outcome: Outcome) -> fmi2Status {
    match outcome {
        Outcome::Ok => fmi2Status_fmi2OK,
        Outcome::Warning => fmi2Status_fmi2Warning,
        Outcome::Discard => fmi2Status_fmi2Discard,
    }
}

/// Runs one call on an instance: checks the handle, catches a panic, and turns an error into a
/// log line, the error state and fmi2Error.
unsafe fn with_instance<M: Model>(
    c: fmi2Component,
    function: &str,
    body: impl FnOnce(&mut Instance<M>) -> CallResult,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Status_fmi2Error;
    }
    let tagged = &mut *(c as *mut Tagged<M>);
    if tagged.tag != INSTANCE_TAG {
        return fmi2Status_fmi2Error;
    }
    let instance = &mut tagged.instance;
    if instance.logger.calls_enabled() {
        instance.logger.log(Category::Calls, function);
    }
    match catch_unwind(AssertUnwindSafe(|| body(instance))) {
        Ok(Ok(outcome)) => status(outcome),
        Ok(Err(message)) => {
            instance.logger.log(Category::Error, &message);
            instance.fail(false);
            fmi2Status_fmi2Error
        }
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            instance.logger.log(Category::Error, &format!("{function}: internal error: {what}"));
            instance.fail(false);
            fmi2Status_fmi2Error
        }
    }
}

/// A slice from a C array; NULL is accepted only for an empty array.
unsafe fn slice<'a, T>(ptr: *const T, n: usize, what: &str) -> CallResult<&'a [T]> {
    if n == 0 {
        Ok(&[])
    } else if ptr.is_null() {
        Err(format!("{what} is NULL"))
    } else {
        Ok(std::slice::from_raw_parts(ptr, n))
    }
}

unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> CallResult<&'a mut [T]> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        Err(format!("{what} is NULL"))
    } else {
        Ok(std::slice::from_raw_parts_mut(ptr, n))
    }
}

unsafe fn string(ptr: fmi2String) -> Option<String> {
    (!ptr.is_null()).then(|| CStr::from_ptr(ptr).to_string_lossy().into_owned())
}

pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // Copied: the importer's struct need not outlive this call.
        let callbacks = *functions;
        let name = string(instance_name).unwrap_or_default();
        let logger = Logger::new(
            callbacks.logger,
            callbacks.componentEnvironment,
            CString::new(name.clone()).unwrap_or_default(),
            logging_on != 0,
        );
        let info = M::info();
        let refuse = |why: String| {
            logger.log(Category::Error, &format!("fmi2Instantiate: {why}"));
            std::ptr::null_mut()
        };
        if instance_name.is_null() || name.is_empty() {
            return refuse("instanceName is NULL or empty".into());
        }
        if fmu_type != fmi2Type_fmi2CoSimulation {
            return refuse(format!("{} supports Co-Simulation only", info.model_identifier));
        }
        let expected = info.guid();
        match string(guid) {
            Some(g) if g == expected => {}
            Some(g) => {
                return refuse(format!("GUID {g} does not match this binary's {expected}"))
            }
            None => return refuse("fmuGUID is NULL".into()),
        }
        // No location (NULL or empty) is allowed: the model then runs without resources and says
        // so if it needs them. A location that cannot be used is refused here, naming it, rather
        // than later as a missing file.
        let resources = if resource_location.is_null() {
            None
        } else {
            match CStr::from_ptr(resource_location).to_str() {
                Ok("") => {
                    logger.log(Category::Warning, "fmuResourceLocation is empty; no resources");
                    None
                }
                Ok(uri) => match resource_path(uri) {
                    Ok(path) => Some(path),
                    Err(why) => return refuse(why),
                },
                Err(_) => {
                    let uri = CStr::from_ptr(resource_location).to_string_lossy();
                    return refuse(format!("fmuResourceLocation '{uri}' cannot be used: it is not UTF-8 text, as FMI 2.0 strings are"));
                }
            }
        };
        let instance = Instance::<M>::new(logger, resources);
        Box::into_raw(Box::new(Tagged { tag: INSTANCE_TAG, instance })) as fmi2Component
    });
    result.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let tagged = c as *mut Tagged<M>;
    if (*tagged).tag != INSTANCE_TAG {
        return;
    }
    (*tagged).tag = 0;
    let _ = catch_unwind(AssertUnwindSafe(|| drop(Box::from_raw(tagged))));
}

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetDebugLogging", |inst| {
        let names = slice(categories, n, "categories")?;
        let names: Vec<String> = names
            .iter()
            .map(|&p| string(p).ok_or_else(|| "a category is NULL".to_string()))
            .collect::<CallResult<_>>()?;
        inst.set_debug_logging(on != 0, &names)
    })
}

pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment(start, (stop_defined != 0).then_some(stop))
    })
}

pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2EnterInitializationMode", |i| i.enter_initialization_mode())
}

pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2ExitInitializationMode", |i| i.exit_initialization_mode())
}

pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2Terminate", |i| i.terminate())
}

pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    with_instance::<M>(c, "fmi2Reset", |i| i.reset())
}

pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetReal", |inst| {
        let vrs: &[ValueRef] = slice(vr, n, "vr")?;
        inst.get_real(vrs, slice_mut(value, n, "value")?)
    })
}

pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetInteger", |inst| {
        inst.get_integer(slice(vr, n, "vr")?, slice_mut(value, n, "value")?)
    })
}

pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetBoolean", |inst| {
        let out = slice_mut(value, n, "value")?;
        let mut flags = vec![false; n];
        let outcome = inst.get_boolean(slice(vr, n, "vr")?, &mut flags)?;
        out.iter_mut().zip(flags).for_each(|(o, f)| *o = f as fmi2Boolean);
        Ok(outcome)
    })
}

pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetString", |inst| {
        let out = slice_mut(value, n, "value")?;
        let pointers = inst.get_string(slice(vr, n, "vr")?)?;
        out.copy_from_slice(&pointers);
        Ok(Outcome::Ok)
    })
}

pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetReal", |inst| {
        inst.set_real(slice(vr, n, "vr")?, slice(value, n, "value")?)
    })
}

pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetInteger", |inst| {
        inst.set_integer(slice(vr, n, "vr")?, slice(value, n, "value")?)
    })
}

pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetBoolean", |inst| {
        let flags: Vec<bool> = slice(value, n, "value")?.iter().map(|&b| b != 0).collect();
        inst.set_boolean(slice(vr, n, "vr")?, &flags)
    })
}

pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetString", |inst| {
        let texts: Vec<String> = slice(value, n, "value")?
            .iter()
            .map(|&p| string(p).ok_or_else(|| "a string value is NULL".to_string()))
            .collect::<CallResult<_>>()?;
        inst.set_string(slice(vr, n, "vr")?, &texts)
    })
}

/// The FMU state pointer, checked to be one of this model's states.
unsafe fn state_ref<'a, M: Model>(state: fmi2FMUstate) -> CallResult<&'a mut TaggedState<M>> {
    if state.is_null() {
        return Err("the FMU state is NULL".into());
    }
    let tagged = &mut *(state as *mut TaggedState<M>);
    if tagged.tag != state_tag::<M>() {
        return Err("the FMU state does not belong to this model".into());
    }
    Ok(tagged)
}

/// A per-model tag, so a state from another model's FMU is refused.
fn state_tag<M: Model>() -> u64 {
    fnv1a(M::info().model_identifier.as_bytes())
}

fn box_state<M: Model>(snapshot: Snapshot<M>) -> fmi2FMUstate {
    Box::into_raw(Box::new(TaggedState { tag: state_tag::<M>(), snapshot })) as fmi2FMUstate
}

pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetFMUstate", |inst| {
        if state.is_null() {
            return Err("fmi2GetFMUstate: FMUstate pointer is NULL".into());
        }
        let snapshot = inst.get_fmu_state()?;
        if (*state).is_null() {
            *state = box_state(snapshot);
        } else {
            state_ref::<M>(*state)?.snapshot = snapshot;
        }
        Ok(Outcome::Ok)
    })
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetFMUstate", |inst| {
        let tagged = state_ref::<M>(state)?;
        inst.set_fmu_state(&tagged.snapshot)
    })
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance::<M>(c, "fmi2FreeFMUstate", |_| {
        if state.is_null() || (*state).is_null() {
            return Ok(Outcome::Ok);
        }
        let tagged = state_ref::<M>(*state)?;
        tagged.tag = 0;
        drop(Box::from_raw(tagged as *mut TaggedState<M>));
        *state = std::ptr::null_mut();
        Ok(Outcome::Ok)
    })
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SerializedFMUstateSize", |inst| {
        if size.is_null() {
            return Err("fmi2SerializedFMUstateSize: size is NULL".into());
        }
        *size = inst.serialize(&state_ref::<M>(state)?.snapshot)?.len();
        Ok(Outcome::Ok)
    })
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SerializeFMUstate", |inst| {
        let data = inst.serialize(&state_ref::<M>(state)?.snapshot)?;
        if size < data.len() {
            return Err(format!("fmi2SerializeFMUstate: buffer of {size} bytes, {} needed", data.len()));
        }
        let out = slice_mut(bytes as *mut u8, data.len(), "serializedState")?;
        out.copy_from_slice(&data);
        Ok(Outcome::Ok)
    })
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2DeSerializeFMUstate", |inst| {
        if state.is_null() {
            return Err("fmi2DeSerializeFMUstate: FMUstate pointer is NULL".into());
        }
        let data = slice(bytes as *const u8, size, "serializedState")?;
        let snapshot = inst.deserialize(data)?;
        if (*state).is_null() {
            *state = box_state(snapshot);
        } else {
            state_ref::<M>(*state)?.snapshot = snapshot;
        }
        Ok(Outcome::Ok)
    })
}

pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    unknown: *const fmi2ValueReference,
    n_unknown: usize,
    known: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetDirectionalDerivative", |inst| {
        inst.directional_derivative(
            slice(unknown, n_unknown, "vUnknown_ref")?,
            slice(known, n_known, "vKnown_ref")?,
            slice(dv_known, n_known, "dvKnown")?,
            slice_mut(dv_unknown, n_unknown, "dvUnknown")?,
        )
    })
}

/// A function of the API this FMU does not support (its capability flag says so): it logs and
/// returns fmi2Error, after checking the call would otherwise be legal.
unsafe fn unsupported<M: Model>(c: fmi2Component, function: &str, why: &str) -> fmi2Status {
    with_instance::<M>(c, function, |_| Err(format!("{function} is not supported: {why}")))
}

pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2SetRealInputDerivatives", |inst| {
        inst.set_real_input_derivatives(slice(vr, n, "vr")?, slice(order, n, "order")?, slice(value, n, "value")?)
    })
}

pub unsafe fn get_real_output_derivatives<M: Model>(c: fmi2Component) -> fmi2Status {
    unsupported::<M>(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder is 0")
}

pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    unsupported::<M>(c, "fmi2CancelStep", "steps are synchronous (canRunAsynchronuously is false)")
}

pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    time: fmi2Real,
    step: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2DoStep", |inst| inst.do_step(time, step))
}

/// fmi2GetXXXStatus: steps are synchronous, so the do-step status is always known.
pub unsafe fn get_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetStatus", |inst| {
        inst.require(super::instance::Call::Status, "fmi2GetStatus")?;
        if value.is_null() {
            return Err("fmi2GetStatus: value is NULL".into());
        }
        if kind != fmi2StatusKind_fmi2DoStepStatus {
            return Err(format!("fmi2GetStatus: status kind {kind} has no fmi2Status value"));
        }
        *value = match inst.phase() {
            super::instance::Phase::StepFailed => fmi2Status_fmi2Discard,
            _ => fmi2Status_fmi2OK,
        };
        Ok(Outcome::Ok)
    })
}

pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetRealStatus", |inst| {
        inst.require(super::instance::Call::Status, "fmi2GetRealStatus")?;
        if value.is_null() {
            return Err("fmi2GetRealStatus: value is NULL".into());
        }
        if kind != fmi2StatusKind_fmi2LastSuccessfulTime {
            return Err(format!("fmi2GetRealStatus: status kind {kind} has no Real value"));
        }
        *value = inst.time();
        Ok(Outcome::Ok)
    })
}

pub unsafe fn get_integer_status<M: Model>(c: fmi2Component) -> fmi2Status {
    unsupported::<M>(c, "fmi2GetIntegerStatus", "no status kind has an Integer value")
}

pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance::<M>(c, "fmi2GetBooleanStatus", |inst| {
        inst.require(super::instance::Call::Status, "fmi2GetBooleanStatus")?;
        if value.is_null() {
            return Err("fmi2GetBooleanStatus: value is NULL".into());
        }
        if kind != fmi2StatusKind_fmi2Terminated {
            return Err(format!("fmi2GetBooleanStatus: status kind {kind} has no Boolean value"));
        }
        *value = 0; // the slave never asks to end the simulation
        Ok(Outcome::Ok)
    })
}

pub unsafe fn get_string_status<M: Model>(c: fmi2Component) -> fmi2Status {
    unsupported::<M>(c, "fmi2GetStringStatus", "no asynchronous step is ever pending")
}

/// For the tests `export_fmu!` adds to an FMU crate (fmu/<crate>): the file `path` of the
/// repository, two levels above the crate, must hold exactly `generated`.
#[doc(hidden)]
pub fn assert_committed_copy(crate_dir: &str, path: &str, generated: &str) {
    let path = std::path::Path::new(crate_dir).join("../..").join(path);
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(committed == generated, "{} is stale or missing: run scripts/build-fmus and commit it", path.display());
}

/// Writes modelDescription.xml, documentation/index.html and `documentation/<modelIdentifier>.md`
/// into `dir`; 0 on success. The packager calls it on the built library, so the files come from
/// the table inside the binary.
pub unsafe fn write_fmu_files<M: Model>(dir: *const c_char) -> i32 {
    let result = catch_unwind(|| -> std::io::Result<()> {
        let dir = PathBuf::from(string(dir).unwrap_or_default());
        let info = M::info();
        std::fs::create_dir_all(dir.join("documentation"))?;
        std::fs::write(dir.join("modelDescription.xml"), super::xml::model_description(info))?;
        std::fs::write(dir.join("documentation/index.html"), super::documentation::documentation_html(info))?;
        std::fs::write(
            dir.join(format!("documentation/{}.md", info.model_identifier)),
            super::documentation::documentation_markdown(info),
        )
    });
    match result {
        Ok(Ok(())) => 0,
        _ => 1,
    }
}

/// Exports the FMI 2.0 co-simulation API for one model type, plus `model_description_xml()`
/// for tests and the `tribodynWriteFmuFiles` entry point for the packager.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use super::*;
            use $crate::fmi2::abi;
            use $crate::fmi2::sys::*;
            type M = $model;

            /// The modelDescription.xml generated from the table of this FMU.
            pub fn model_description_xml() -> String {
                $crate::fmi2::xml::model_description(<M as $crate::fmi2::Model>::info())
            }

            #[no_mangle]
            pub unsafe extern "C" fn tribodynWriteFmuFiles(dir: *const std::ffi::c_char) -> i32 {
                abi::write_fmu_files::<M>(dir)
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const fmi2Char {
                abi::TYPES_PLATFORM.as_ptr()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const fmi2Char {
                abi::VERSION.as_ptr()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component, on: fmi2Boolean, n: usize, categories: *const fmi2String,
            ) -> fmi2Status {
                abi::set_debug_logging::<M>(c, on, n, categories)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String, kind: fmi2Type, guid: fmi2String, resources: fmi2String,
                functions: *const fmi2CallbackFunctions, visible: fmi2Boolean, logging_on: fmi2Boolean,
            ) -> fmi2Component {
                abi::instantiate::<M>(name, kind, guid, resources, functions, visible, logging_on)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                abi::free_instance::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component, tolerance_defined: fmi2Boolean, tolerance: fmi2Real,
                start: fmi2Real, stop_defined: fmi2Boolean, stop: fmi2Real,
            ) -> fmi2Status {
                abi::setup_experiment::<M>(c, tolerance_defined, tolerance, start, stop_defined, stop)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                abi::enter_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                abi::exit_initialization_mode::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                abi::terminate::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                abi::reset::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Real,
            ) -> fmi2Status {
                abi::get_real::<M>(c, vr, n, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Integer,
            ) -> fmi2Status {
                abi::get_integer::<M>(c, vr, n, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Boolean,
            ) -> fmi2Status {
                abi::get_boolean::<M>(c, vr, n, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2String,
            ) -> fmi2Status {
                abi::get_string::<M>(c, vr, n, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2Real,
            ) -> fmi2Status {
                abi::set_real::<M>(c, vr, n, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2Integer,
            ) -> fmi2Status {
                abi::set_integer::<M>(c, vr, n, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2Boolean,
            ) -> fmi2Status {
                abi::set_boolean::<M>(c, vr, n, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2String,
            ) -> fmi2Status {
                abi::set_string::<M>(c, vr, n, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
                abi::get_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
                abi::set_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
                abi::free_fmu_state::<M>(c, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component, s: fmi2FMUstate, size: *mut usize,
            ) -> fmi2Status {
                abi::serialized_fmu_state_size::<M>(c, s, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component, s: fmi2FMUstate, bytes: *mut fmi2Byte, size: usize,
            ) -> fmi2Status {
                abi::serialize_fmu_state::<M>(c, s, bytes, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component, bytes: *const fmi2Byte, size: usize, s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                abi::deserialize_fmu_state::<M>(c, bytes, size, s)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component, unknown: *const fmi2ValueReference, n_unknown: usize,
                known: *const fmi2ValueReference, n_known: usize,
                dv_known: *const fmi2Real, dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                abi::get_directional_derivative::<M>(c, unknown, n_unknown, known, n_known, dv_known, dv_unknown)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component, vr: *const fmi2ValueReference, n: usize,
                order: *const fmi2Integer, value: *const fmi2Real,
            ) -> fmi2Status {
                abi::set_real_input_derivatives::<M>(c, vr, n, order, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component, _vr: *const fmi2ValueReference, _n: usize,
                _order: *const fmi2Integer, _value: *mut fmi2Real,
            ) -> fmi2Status {
                abi::get_real_output_derivatives::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component, time: fmi2Real, step: fmi2Real, no_set_prior: fmi2Boolean,
            ) -> fmi2Status {
                abi::do_step::<M>(c, time, step, no_set_prior)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                abi::cancel_step::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Status,
            ) -> fmi2Status {
                abi::get_status::<M>(c, kind, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Real,
            ) -> fmi2Status {
                abi::get_real_status::<M>(c, kind, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component, _kind: fmi2StatusKind, _value: *mut fmi2Integer,
            ) -> fmi2Status {
                abi::get_integer_status::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Boolean,
            ) -> fmi2Status {
                abi::get_boolean_status::<M>(c, kind, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component, _kind: fmi2StatusKind, _value: *mut fmi2String,
            ) -> fmi2Status {
                abi::get_string_status::<M>(c)
            }
        }
        pub use fmi2_exports::model_description_xml;

        #[cfg(test)]
        mod generated_files {
            use super::*;
            /// The committed modelDescription.xml must be what this table generates.
            #[test]
            fn committed_model_description_is_current() {
                let info = <$model as $crate::fmi2::Model>::info();
                info.validate().unwrap();
                $crate::fmi2::abi::assert_committed_copy(
                    env!("CARGO_MANIFEST_DIR"),
                    &format!("modelDescription/{}.xml", info.model_identifier),
                    &super::model_description_xml(),
                );
            }
            /// The committed docs/fmus/<modelIdentifier>.md must be what this table generates.
            #[test]
            fn committed_documentation_page_is_current() {
                let info = <$model as $crate::fmi2::Model>::info();
                $crate::fmi2::abi::assert_committed_copy(
                    env!("CARGO_MANIFEST_DIR"),
                    &format!("docs/fmus/{}.md", info.model_identifier),
                    &$crate::fmi2::documentation::documentation_markdown(info),
                );
            }
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::{Context, DefaultExperiment, ModelError, ModelInfo, Values, Variable};
    use crate::master::conformance::{capture_logs, messages};

    /// The state tags are FNV-1a (its published test values: "" and "a") and tell the seven
    /// models apart, OscillatorA from OscillatorB too (one bit apart in the last byte).
    #[test]
    fn state_tags_are_fnv1a_and_differ_between_models() {
        assert_eq!(fnv1a(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a(b"a"), 0xaf63_dc4c_8601_ec8c);
        let ids = ["JournalBearing", "JournalBearingOrbit", "CrankTrain", "PistonSkirt", "RingPack", "OscillatorA", "OscillatorB"];
        let tags: std::collections::BTreeSet<u64> = ids.iter().map(|id| fnv1a(id.as_bytes())).collect();
        assert_eq!(tags.len(), ids.len());
    }

    /// The committed-copy check of the generated files passes on the file as committed and fails
    /// on any other content, naming the file.
    #[test]
    fn a_stale_committed_copy_fails_naming_the_file() {
        let crate_dir = concat!(env!("CARGO_MANIFEST_DIR"), "/fmu/journal_bearing");
        let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
        assert_committed_copy(crate_dir, "README.md", &readme);
        let stale = std::panic::catch_unwind(|| assert_committed_copy(crate_dir, "README.md", "another text"));
        let message = *stale.expect_err("a stale copy must fail").downcast::<String>().unwrap();
        assert!(message.contains("README.md is stale or missing"), "{message}");
    }

    /// Callbacks with the fmi crate's logger and no allocator (the export layer allocates itself).
    fn logging_callbacks() -> fmi2CallbackFunctions {
        fmi2CallbackFunctions {
            logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        }
    }

    /// A model that panics when its input is positive.
    #[derive(Clone)]
    struct Panicky;
    static VARS: &[Variable] = &[Variable::input(0, "u", 0.0), Variable::output(1, "y")];
    static INFO: ModelInfo = ModelInfo {
        model_identifier: "Panicky",
        model_name: "Panicky",
        description: "",
        version: "1",
        variables: VARS,
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 0.1 },
        documentation: "",
        can_interpolate_inputs: false,
    };
    impl Model for Panicky {
        fn info() -> &'static ModelInfo {
            &INFO
        }
        fn new(_: &Values, _: &Context) -> Result<Self, String> {
            Ok(Panicky)
        }
        fn evaluate(&mut self, v: &mut Values, _: f64) -> Result<(), ModelError> {
            assert!(v.real(0) <= 0.0, "boom at u = {}", v.real(0));
            v.set_real(1, v.real(0));
            Ok(())
        }
    }

    #[test]
    fn a_panic_becomes_fmi2error_with_a_log_line() {
        capture_logs();
        let callbacks = logging_callbacks();
        let guid = CString::new(INFO.guid()).unwrap();
        unsafe {
            let c = instantiate::<Panicky>(
                c"panicky".as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                &callbacks,
                0,
                0,
            );
            assert!(!c.is_null());
            assert_eq!(setup_experiment::<Panicky>(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status_fmi2OK);
            assert_eq!(enter_initialization_mode::<Panicky>(c), fmi2Status_fmi2OK);
            assert_eq!(exit_initialization_mode::<Panicky>(c), fmi2Status_fmi2OK);
            let (vr_u, one) = ([0u32], [1.0]);
            assert_eq!(set_real::<Panicky>(c, vr_u.as_ptr(), 1, one.as_ptr()), fmi2Status_fmi2OK);
            let mut y = [0.0];
            assert_eq!(do_step::<Panicky>(c, 0.0, 0.1, 0), fmi2Status_fmi2Error);
            assert!(messages("panicky").iter().any(|m| m.contains("internal error: boom at u = 1")));
            // The instance survived and is in the error state: reads work, steps do not.
            assert_eq!(get_real::<Panicky>(c, vr_u.as_ptr(), 1, y.as_mut_ptr()), fmi2Status_fmi2OK);
            assert_eq!(y[0], 1.0);
            assert_eq!(do_step::<Panicky>(c, 0.0, 0.1, 0), fmi2Status_fmi2Error);
            assert_eq!(reset::<Panicky>(c), fmi2Status_fmi2OK);
            free_instance::<Panicky>(c);
        }
    }

    /// A model that counts its builds and evaluations: y = k u.
    #[derive(Clone)]
    struct Counting;
    static BUILDS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    static EVALUATIONS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    static COUNTING_VARS: &[Variable] = &[Variable::input(0, "u", 0.0), Variable::output(1, "y"), Variable::parameter(2, "k", 2.0)];
    static COUNTING: ModelInfo = ModelInfo { model_identifier: "Counting", model_name: "Counting", variables: COUNTING_VARS, ..INFO };
    impl Model for Counting {
        fn info() -> &'static ModelInfo {
            &COUNTING
        }
        fn new(_: &Values, _: &Context) -> Result<Self, String> {
            BUILDS.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
            Ok(Counting)
        }
        fn evaluate(&mut self, v: &mut Values, _: f64) -> Result<(), ModelError> {
            EVALUATIONS.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
            v.set_real(1, v.real(2) * v.real(0));
            Ok(())
        }
    }

    #[test]
    fn a_value_set_again_unchanged_costs_no_evaluation_and_no_rebuild() {
        use std::sync::atomic::Ordering::SeqCst;
        let callbacks = logging_callbacks();
        let guid = CString::new(COUNTING.guid()).unwrap();
        unsafe {
            let c = instantiate::<Counting>(c"counting".as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &callbacks, 0, 0);
            assert!(!c.is_null());
            assert_eq!(setup_experiment::<Counting>(c, 0, 0.0, 0.0, 0, 0.0), fmi2Status_fmi2OK);
            assert_eq!(enter_initialization_mode::<Counting>(c), fmi2Status_fmi2OK);
            let (u, y, k) = ([0u32], [1u32], [2u32]);
            let read = |c| {
                let mut out = [0.0];
                assert_eq!(get_real::<Counting>(c, y.as_ptr(), 1, out.as_mut_ptr()), fmi2Status_fmi2OK);
                out[0]
            };
            let set = |c, vr: &[u32; 1], x: f64| assert_eq!(set_real::<Counting>(c, vr.as_ptr(), 1, [x].as_ptr()), fmi2Status_fmi2OK);
            set(c, &u, 0.5);
            assert_eq!(read(c), 1.0);
            let (builds, evaluations) = (BUILDS.load(SeqCst), EVALUATIONS.load(SeqCst));
            set(c, &u, 0.5);
            set(c, &k, 2.0);
            assert_eq!(read(c), 1.0);
            assert_eq!((BUILDS.load(SeqCst), EVALUATIONS.load(SeqCst)), (builds, evaluations), "unchanged values re-evaluated or rebuilt the model");
            set(c, &u, 0.75);
            assert_eq!(read(c), 1.5);
            assert_eq!(EVALUATIONS.load(SeqCst), evaluations + 1, "a changed input is evaluated once");
            set(c, &k, 4.0);
            assert_eq!(read(c), 3.0);
            assert_eq!(BUILDS.load(SeqCst), builds + 1, "a changed parameter rebuilds the model");
            free_instance::<Counting>(c);
        }
    }

    #[test]
    fn an_unusable_resource_location_fails_instantiate_naming_it() {
        capture_logs();
        let callbacks = logging_callbacks();
        let guid = CString::new(INFO.guid()).unwrap();
        let start = |name: &CStr, location: *const c_char| unsafe {
            instantiate::<Panicky>(name.as_ptr(), fmi2Type_fmi2CoSimulation, guid.as_ptr(), location, &callbacks, 0, 0)
        };
        for (name, uri) in [
            (c"uri_http", c"http://example/resources"),
            (c"uri_escape", c"file:///tmp/bad%zz/resources"),
            (c"uri_relative", c"file:resources"),
        ] {
            assert!(start(name, uri.as_ptr()).is_null(), "{uri:?} accepted");
            let uri = uri.to_str().unwrap();
            let log = messages(name.to_str().unwrap());
            assert!(log.iter().any(|m| m.contains(&format!("fmuResourceLocation '{uri}' cannot be used"))), "{log:?}");
        }
        let not_utf8 = [b'f', b'i', b'l', b'e', b':', b'/', b'x', 0xE9, 0];
        assert!(start(c"uri_latin1", not_utf8.as_ptr() as *const c_char).is_null());
        assert!(messages("uri_latin1").iter().any(|m| m.contains("is not UTF-8 text")));
        // No location, an empty one and a usable one all instantiate.
        let native = if cfg!(windows) { c"file:///C:/fmu%20dir/resources/" } else { c"file:///tmp/fmu%20dir/resources/" };
        for (name, location) in [(c"uri_null", std::ptr::null()), (c"uri_empty", c"".as_ptr()), (c"uri_native", native.as_ptr())] {
            let c = start(name, location);
            assert!(!c.is_null(), "{name:?}");
            unsafe { free_instance::<Panicky>(c) };
        }
    }
}
