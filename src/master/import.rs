//! FMU import through the FMI 2.0 C ABI only: unpack the .fmu, read its modelDescription.xml,
//! load the linux64 binary, and call it through the fmi-sys function types. Our own FMUs are
//! loaded exactly like anybody else's.

use fmi_sys::fmi2::{self as sys, Fmi2Binding};
use quick_xml::events::Event;
use std::collections::HashMap;
use std::ffi::CString;
use std::path::{Path, PathBuf};

/// A variable of an imported model, as its modelDescription.xml declares it.
#[derive(Clone, Debug)]
pub struct ImportedVariable {
    pub name: String,
    pub value_reference: u32,
    pub type_name: String,
    pub causality: String,
    pub variability: String,
    /// The Real element's `nominal` attribute (the scale of its values), if given.
    pub nominal: Option<f64>,
}

/// What the master needs from modelDescription.xml.
#[derive(Clone, Debug, Default)]
pub struct Description {
    pub guid: String,
    pub model_identifier: String,
    pub variables: Vec<ImportedVariable>,
    /// ModelStructure/Outputs: each output's value reference and the value references it depends
    /// on directly (`None`: the dependencies attribute is absent, so it may depend on all).
    pub output_dependencies: Vec<(u32, Option<Vec<u32>>)>,
    /// CoSimulation canInterpolateInputs: the FMU follows input derivatives over a step.
    pub can_interpolate_inputs: bool,
    /// CoSimulation canGetAndSetFMUstate: the master can roll it back.
    pub can_get_and_set_state: bool,
    /// CoSimulation providesDirectionalDerivative.
    pub provides_directional_derivative: bool,
    /// LogCategories: the names of the categories the FMU declares.
    pub log_categories: Vec<String>,
}

impl Description {
    pub fn parse(xml: &str) -> Result<Description, String> {
        let mut d = Description::default();
        let mut reader = quick_xml::Reader::from_str(xml);
        let mut current: Option<ImportedVariable> = None;
        let mut in_outputs = false;
        let mut raw_dependencies: Vec<(usize, Option<Vec<usize>>)> = Vec::new();
        loop {
            let event = reader.read_event().map_err(|e| format!("modelDescription.xml: {e}"))?;
            let (e, is_empty) = match &event {
                Event::Start(e) => (e, false),
                Event::Empty(e) => (e, true),
                Event::End(e) if e.name().as_ref() == b"ScalarVariable" => {
                    d.variables.extend(current.take());
                    continue;
                }
                Event::End(e) if e.name().as_ref() == b"Outputs" => {
                    in_outputs = false;
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let attrs: HashMap<String, String> = e
                .attributes()
                .flatten()
                .map(|a| {
                    let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
                    let value = a.unescape_value().map(|v| v.into_owned()).unwrap_or_default();
                    (key, value)
                })
                .collect();
            let get = |k: &str| attrs.get(k).cloned().unwrap_or_default();
            match e.name().as_ref() {
                b"fmiModelDescription" => d.guid = get("guid"),
                b"CoSimulation" => {
                    d.model_identifier = get("modelIdentifier");
                    d.can_interpolate_inputs = get("canInterpolateInputs") == "true";
                    d.can_get_and_set_state = get("canGetAndSetFMUstate") == "true";
                    d.provides_directional_derivative = get("providesDirectionalDerivative") == "true";
                }
                b"ScalarVariable" => {
                    let value_reference = get("valueReference")
                        .parse()
                        .map_err(|_| format!("variable '{}' has a bad valueReference", get("name")))?;
                    let causality = attrs.get("causality").cloned().unwrap_or_else(|| "local".into());
                    let variability =
                        attrs.get("variability").cloned().unwrap_or_else(|| "continuous".into());
                    let v = ImportedVariable {
                        name: get("name"),
                        value_reference,
                        type_name: String::new(),
                        causality,
                        variability,
                        nominal: None,
                    };
                    if is_empty {
                        return Err(format!("variable '{}' has no type element", v.name));
                    }
                    current = Some(v);
                }
                b"Outputs" => in_outputs = !is_empty,
                b"Category" => d.log_categories.push(get("name")),
                b"Unknown" if in_outputs => {
                    let index: usize = get("index").parse().map_err(|_| "an output Unknown has a bad index".to_string())?;
                    let deps = match attrs.get("dependencies") {
                        None => None,
                        Some(text) => Some(
                            text.split_whitespace()
                                .map(|t| t.parse::<usize>().map_err(|_| format!("bad dependency index '{t}'")))
                                .collect::<Result<Vec<_>, _>>()?,
                        ),
                    };
                    raw_dependencies.push((index, deps));
                }
                name @ (b"Real" | b"Integer" | b"Boolean" | b"String" | b"Enumeration") => {
                    if let Some(v) = current.as_mut() {
                        v.type_name = String::from_utf8_lossy(name).into_owned();
                        if let Some(text) = attrs.get("nominal") {
                            let x: f64 = text.trim().parse().map_err(|_| format!("variable '{}' has a bad nominal '{text}'", v.name))?;
                            v.nominal = Some(x);
                        }
                    }
                }
                _ => {}
            }
        }
        if d.model_identifier.is_empty() {
            return Err("modelDescription.xml has no CoSimulation element".into());
        }
        let vr_of = |index: usize| -> Result<u32, String> {
            d.variables
                .get(index.wrapping_sub(1))
                .map(|v| v.value_reference)
                .ok_or_else(|| format!("ModelStructure refers to variable index {index}, which does not exist"))
        };
        let mut deps = Vec::new();
        for (index, list) in &raw_dependencies {
            let list = match list {
                None => None,
                Some(l) => Some(l.iter().map(|&i| vr_of(i)).collect::<Result<Vec<_>, _>>()?),
            };
            deps.push((vr_of(*index)?, list));
        }
        d.output_dependencies = deps;
        Ok(d)
    }

    pub fn variable(&self, name: &str) -> Result<&ImportedVariable, String> {
        self.variables
            .iter()
            .find(|v| v.name == name)
            .ok_or_else(|| format!("{} has no variable '{name}'", self.model_identifier))
    }
}

/// An unpacked, loaded FMU. The unpacked folder is removed when it is dropped.
pub struct Fmu {
    pub description: Description,
    pub directory: PathBuf,
    binding: Fmi2Binding,
}

impl Fmu {
    pub fn load(path: &Path) -> Result<Fmu, String> {
        let file = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut archive = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", path.display()))?;
        static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let n = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let directory = std::env::temp_dir().join(format!("tribodyn-fmu-{}-{n}", std::process::id()));
        let unpacked = archive.extract(&directory).map_err(|e| format!("{}: {e}", path.display()));
        // Errors name the .fmu, not the folder it was unpacked into.
        let loaded = unpacked.and_then(|()| Self::load_unpacked(&directory).map_err(|e| format!("{}: {}", path.display(), e.replace(&format!("{}/", directory.display()), ""))));
        match loaded {
            Ok((description, binding)) => Ok(Fmu { description, directory, binding }),
            Err(e) => {
                let _ = std::fs::remove_dir_all(&directory);
                Err(e)
            }
        }
    }

    fn load_unpacked(dir: &Path) -> Result<(Description, Fmi2Binding), String> {
        let xml_path = dir.join("modelDescription.xml");
        let xml = std::fs::read_to_string(&xml_path).map_err(|e| match e.kind() {
            std::io::ErrorKind::NotFound => "the archive has no modelDescription.xml".to_string(),
            _ => format!("{}: {e}", xml_path.display()),
        })?;
        let description = Description::parse(&xml)?;
        let lib = dir.join("binaries/linux64").join(format!("{}.so", description.model_identifier));
        check_shared_library(&lib)?;
        let binding = unsafe { Fmi2Binding::new(&lib) }.map_err(|e| format!("{}: {e}", lib.display()))?;
        // Calling a function the binary lacks would panic inside the binding: refuse it here.
        let b = &binding;
        let present = [
            ("fmi2GetTypesPlatform", b.fmi2GetTypesPlatform.is_ok()),
            ("fmi2GetVersion", b.fmi2GetVersion.is_ok()),
            ("fmi2SetDebugLogging", b.fmi2SetDebugLogging.is_ok()),
            ("fmi2Instantiate", b.fmi2Instantiate.is_ok()),
            ("fmi2FreeInstance", b.fmi2FreeInstance.is_ok()),
            ("fmi2SetupExperiment", b.fmi2SetupExperiment.is_ok()),
            ("fmi2EnterInitializationMode", b.fmi2EnterInitializationMode.is_ok()),
            ("fmi2ExitInitializationMode", b.fmi2ExitInitializationMode.is_ok()),
            ("fmi2Terminate", b.fmi2Terminate.is_ok()),
            ("fmi2Reset", b.fmi2Reset.is_ok()),
            ("fmi2GetReal", b.fmi2GetReal.is_ok()),
            ("fmi2GetInteger", b.fmi2GetInteger.is_ok()),
            ("fmi2GetBoolean", b.fmi2GetBoolean.is_ok()),
            ("fmi2GetString", b.fmi2GetString.is_ok()),
            ("fmi2SetReal", b.fmi2SetReal.is_ok()),
            ("fmi2SetInteger", b.fmi2SetInteger.is_ok()),
            ("fmi2SetBoolean", b.fmi2SetBoolean.is_ok()),
            ("fmi2SetString", b.fmi2SetString.is_ok()),
            ("fmi2GetFMUstate", b.fmi2GetFMUstate.is_ok()),
            ("fmi2SetFMUstate", b.fmi2SetFMUstate.is_ok()),
            ("fmi2FreeFMUstate", b.fmi2FreeFMUstate.is_ok()),
            ("fmi2SerializedFMUstateSize", b.fmi2SerializedFMUstateSize.is_ok()),
            ("fmi2SerializeFMUstate", b.fmi2SerializeFMUstate.is_ok()),
            ("fmi2DeSerializeFMUstate", b.fmi2DeSerializeFMUstate.is_ok()),
            ("fmi2GetDirectionalDerivative", b.fmi2GetDirectionalDerivative.is_ok()),
            ("fmi2SetRealInputDerivatives", b.fmi2SetRealInputDerivatives.is_ok()),
            ("fmi2GetRealOutputDerivatives", b.fmi2GetRealOutputDerivatives.is_ok()),
            ("fmi2DoStep", b.fmi2DoStep.is_ok()),
            ("fmi2CancelStep", b.fmi2CancelStep.is_ok()),
            ("fmi2GetStatus", b.fmi2GetStatus.is_ok()),
            ("fmi2GetRealStatus", b.fmi2GetRealStatus.is_ok()),
            ("fmi2GetIntegerStatus", b.fmi2GetIntegerStatus.is_ok()),
            ("fmi2GetBooleanStatus", b.fmi2GetBooleanStatus.is_ok()),
            ("fmi2GetStringStatus", b.fmi2GetStringStatus.is_ok()),
        ];
        let missing: Vec<&str> = present.iter().filter(|(_, ok)| !ok).map(|(n, _)| *n).collect();
        if !missing.is_empty() {
            return Err(format!("{} lacks FMI 2.0 functions: {}", lib.display(), missing.join(", ")));
        }
        Ok((description, binding))
    }

    pub fn binding(&self) -> &Fmi2Binding {
        &self.binding
    }

    /// file:// URI of the resources folder, as fmi2Instantiate takes it (percent-encoded, so
    /// that other tools' FMUs read a folder with spaces or non-ASCII names too).
    pub fn resource_uri(&self) -> String {
        format!("{}/", crate::fmi2::resource_uri::file_uri(&self.directory.join("resources")))
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.directory);
    }
}

/// A binary that cannot be a whole ELF64 shared library is refused by name before dlopen maps
/// it: a file cut short makes the loader touch pages past its end (SIGBUS, no message). The
/// header must be ELF64 little-endian x86-64 ET_DYN, and every program header's file range
/// and the section header table must lie within the file (ELF-64 Object File Format 1.5,
/// sections 2 and 3).
pub fn check_shared_library(path: &Path) -> Result<(), String> {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let bytes = std::fs::read(path).map_err(|e| format!("binaries/linux64/{name}: {e}"))?;
    let fail = |why: &str| Err(format!("binaries/linux64/{name} is not a loadable linux64 shared library: {why}"));
    let u16_at = |at: usize| bytes.get(at..at + 2).map(|b| u16::from_le_bytes([b[0], b[1]]) as u64);
    let u64_at = |at: usize| bytes.get(at..at + 8).map(|b| u64::from_le_bytes(b.try_into().expect("8 bytes")));
    if bytes.len() < 64 || &bytes[..4] != b"\x7fELF" {
        return fail("no ELF header");
    }
    if bytes[4] != 2 || bytes[5] != 1 || u16_at(16) != Some(3) || u16_at(18) != Some(62) {
        return fail("not a 64-bit little-endian x86-64 shared object");
    }
    let size = bytes.len() as u64;
    let (phoff, phentsize, phnum) = (u64_at(32).unwrap_or(0), u16_at(54).unwrap_or(0), u16_at(56).unwrap_or(0));
    let (shoff, shentsize, shnum) = (u64_at(40).unwrap_or(0), u16_at(58).unwrap_or(0), u16_at(60).unwrap_or(0));
    let within = |offset: u64, length: u64| offset.checked_add(length).is_some_and(|end| end <= size);
    if !within(phoff, phentsize * phnum) || !within(shoff, shentsize * shnum) {
        return fail(&format!("its headers reach past its {size} bytes (cut short?)"));
    }
    for k in 0..phnum {
        let at = (phoff + k * phentsize) as usize;
        let (offset, file_size) = (u64_at(at + 8).unwrap_or(u64::MAX), u64_at(at + 32).unwrap_or(u64::MAX));
        if !within(offset, file_size) {
            return fail(&format!("segment {k} ends at byte {} of {size} (cut short?)", offset.saturating_add(file_size)));
        }
    }
    Ok(())
}

/// One co-simulation instance of an imported FMU. FMU messages go to the `log` facade.
pub struct Slave<'a> {
    fmu: &'a Fmu,
    instance_name: String,
    component: sys::fmi2Component,
    _callbacks: Box<sys::fmi2CallbackFunctions>,
    /// Wall time spent inside this instance's Real set and get, doStep and FMU-state calls, when
    /// measured (directional and input derivatives and Integer or String sets are not counted).
    busy: std::time::Duration,
    timed: bool,
    /// Initialization has ended: the instance steps (or has stepped) and may be terminated.
    initialized: bool,
    /// A call returned fmi2Error or fmi2Fatal: the instance may only be freed (FMI 2.0
    /// section 4.2.4: no fmi2Terminate from the error states).
    failed: bool,
    /// Steps answered with fmi2Warning (a result outside the model's validity), and the end
    /// time of the first.
    pub warnings: usize,
    pub first_warning: Option<f64>,
    /// fmi2DoStep calls made (retries and trial steps included).
    pub steps: usize,
}

/// The name of an fmi2Status, for messages.
fn status_name(status: sys::fmi2Status) -> &'static str {
    ["fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"].get(status as usize).copied().unwrap_or("unknown")
}

impl<'a> Slave<'a> {
    /// A call's status as a result naming the component and the call; an error or fatal
    /// status is remembered (the instance is then only freed).
    fn check(&mut self, status: sys::fmi2Status, what: &str) -> Result<(), String> {
        match status {
            sys::fmi2Status_fmi2OK | sys::fmi2Status_fmi2Warning => Ok(()),
            s => {
                self.failed |= s == sys::fmi2Status_fmi2Error || s == sys::fmi2Status_fmi2Fatal;
                Err(format!("component '{}': {what} returned status {s} ({})", self.instance_name, status_name(s)))
            }
        }
    }

    pub fn instantiate(fmu: &'a Fmu, name: &str) -> Result<Slave<'a>, String> {
        let callbacks = Box::new(sys::fmi2CallbackFunctions {
            logger: Some(sys::logger::callback_logger_handler),
            allocateMemory: Some(libc_calloc),
            freeMemory: Some(libc_free),
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        });
        let c = |s: &str| CString::new(s).map_err(|e| e.to_string());
        let (name_c, guid, uri) = (c(name)?, c(&fmu.description.guid)?, c(&fmu.resource_uri())?);
        let component = unsafe {
            fmu.binding.fmi2Instantiate(
                name_c.as_ptr(),
                sys::fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                uri.as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        if component.is_null() {
            return Err(format!("{}: fmi2Instantiate failed", fmu.description.model_identifier));
        }
        let slave = Slave { fmu, instance_name: name.to_string(), component, _callbacks: callbacks, busy: std::time::Duration::ZERO, timed: false, initialized: false, failed: false, warnings: 0, first_warning: None, steps: 0 };
        slave.log_warnings();
        Ok(slave)
    }

    /// Asks the FMU to log why it answers fmi2Warning (and fmi2Error), where it declares the
    /// standard categories for them, and nothing else: the reason a step left its model's
    /// validity reaches the importer's logger. An FMU that declares neither logs as it was
    /// instantiated (debug logging off), and one that refuses keeps it off: the log is an aid,
    /// not a condition of the run.
    fn log_warnings(&self) {
        let wanted: Vec<CString> = ["logStatusWarning", "logStatusError"]
            .into_iter()
            .filter(|c| self.fmu.description.log_categories.iter().any(|d| d == c))
            .map(|c| CString::new(c).expect("no NUL"))
            .collect();
        if !wanted.is_empty() {
            let names: Vec<*const std::ffi::c_char> = wanted.iter().map(|c| c.as_ptr()).collect();
            let _ = unsafe { self.fmu.binding.fmi2SetDebugLogging(self.component, 1, names.len(), names.as_ptr()) };
        }
    }

    /// Set up at `start_time` and through initialization mode, with the start values.
    pub fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        self.setup(start_time)?;
        self.exit_initialization()
    }

    /// Sets up the experiment and enters initialization mode (to set start values before exit).
    pub fn setup(&mut self, start_time: f64) -> Result<(), String> {
        let status = unsafe { self.fmu.binding.fmi2SetupExperiment(self.component, 0, 0.0, start_time, 0, 0.0) };
        self.check(status, "fmi2SetupExperiment")?;
        let status = unsafe { self.fmu.binding.fmi2EnterInitializationMode(self.component) };
        self.check(status, "fmi2EnterInitializationMode")
    }

    pub fn exit_initialization(&mut self) -> Result<(), String> {
        let status = unsafe { self.fmu.binding.fmi2ExitInitializationMode(self.component) };
        self.check(status, "fmi2ExitInitializationMode")?;
        self.initialized = true;
        Ok(())
    }

    /// Wall time spent inside this instance's calls so far.
    pub fn busy_seconds(&self) -> f64 {
        self.busy.as_secs_f64()
    }

    /// Measure the time spent inside this instance's calls from now on (or stop).
    pub fn measure_time(&mut self, on: bool) {
        self.timed = on;
    }

    fn timed<T>(&mut self, call: impl FnOnce(&Fmi2Binding, sys::fmi2Component) -> T) -> T {
        if !self.timed {
            return call(&self.fmu.binding, self.component);
        }
        let start = std::time::Instant::now();
        let out = call(&self.fmu.binding, self.component);
        self.busy += start.elapsed();
        out
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        assert_eq!(vrs.len(), values.len());
        let status = self.timed(|b, c| unsafe { b.fmi2SetReal(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) });
        self.check(status, "fmi2SetReal")
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), String> {
        assert_eq!(vrs.len(), values.len());
        let status = unsafe { self.fmu.binding.fmi2SetInteger(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check(status, "fmi2SetInteger")
    }

    pub fn set_string(&mut self, vr: u32, value: &str) -> Result<(), String> {
        let text = CString::new(value).map_err(|e| e.to_string())?;
        let pointer = text.as_ptr();
        let status = unsafe { self.fmu.binding.fmi2SetString(self.component, &vr, 1, &pointer) };
        self.check(status, "fmi2SetString")
    }

    /// Sets every parameter of an SSP parameter set by name, with the type the FMU declares.
    pub fn apply(&mut self, set: &super::ssv::ParameterSet) -> Result<(), String> {
        let values: Vec<(String, super::ssv::ParameterValue)> =
            set.parameters.iter().map(|p| (p.name.clone(), p.value.clone())).collect();
        self.apply_values(&set.name, &values)
    }

    /// Sets named start values, with the type the FMU declares.
    pub fn apply_values(&mut self, origin: &str, values: &[(String, super::ssv::ParameterValue)]) -> Result<(), String> {
        use super::ssv::ParameterValue as P;
        for (name, value) in values {
            let v = self.fmu.description.variable(name)?;
            let vr = v.value_reference;
            let fail = |e: String| format!("{origin}: parameter '{name}': {e}");
            match (value, v.type_name.as_str()) {
                (P::Real(x), "Real") => self.set_real(&[vr], &[*x]),
                (P::Integer(x), "Real") => self.set_real(&[vr], &[*x as f64]),
                (P::Integer(x), "Integer") => self.set_integer(&[vr], &[*x]),
                (P::String(x), "String") => self.set_string(vr, x),
                (value, t) => Err(format!("the FMU declares {t}, the set gives {value:?}")),
            }
            .map_err(fail)?;
        }
        Ok(())
    }

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        assert_eq!(vrs.len(), values.len());
        let status = self.timed(|b, c| unsafe { b.fmi2GetReal(c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) });
        self.check(status, "fmi2GetReal")
    }

    pub fn do_step(&mut self, time: f64, step: f64) -> Result<(), String> {
        let status = self.timed(|b, c| unsafe { b.fmi2DoStep(c, time, step, 1) });
        self.record_step(status, time + step);
        self.check(status, "fmi2DoStep")
    }

    /// Counts an fmi2DoStep call ending at `end`: a warning (and the first one's time), and an
    /// error or fatal status, after which the instance is only freed.
    fn record_step(&mut self, status: sys::fmi2Status, end: f64) {
        self.steps += 1;
        self.failed |= status == sys::fmi2Status_fmi2Error || status == sys::fmi2Status_fmi2Fatal;
        if status == sys::fmi2Status_fmi2Warning {
            self.warnings += 1;
            self.first_warning.get_or_insert(end);
        }
    }

    /// fmi2GetDirectionalDerivative: ∂unknowns/∂knowns · seed.
    pub fn directional_derivative(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> Result<Vec<f64>, String> {
        assert_eq!(knowns.len(), seed.len());
        let mut out = vec![0.0; unknowns.len()];
        let status = unsafe {
            self.fmu.binding.fmi2GetDirectionalDerivative(
                self.component,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        self.check(status, "fmi2GetDirectionalDerivative")?;
        Ok(out)
    }

    /// fmi2SetRealInputDerivatives of one order for several inputs.
    pub fn set_input_derivatives(&mut self, vrs: &[u32], order: i32, values: &[f64]) -> Result<(), String> {
        assert_eq!(vrs.len(), values.len());
        let orders = vec![order; vrs.len()];
        let status = unsafe { self.fmu.binding.fmi2SetRealInputDerivatives(self.component, vrs.as_ptr(), vrs.len(), orders.as_ptr(), values.as_ptr()) };
        self.check(status, "fmi2SetRealInputDerivatives")
    }

    /// fmi2DoStep's raw status (the master tells Discard from Error).
    pub fn do_step_status(&mut self, time: f64, step: f64) -> sys::fmi2Status {
        let status = self.timed(|b, c| unsafe { b.fmi2DoStep(c, time, step, 0) });
        self.record_step(status, time + step);
        status
    }

    /// The instance (component) name.
    pub fn name(&self) -> &str {
        &self.instance_name
    }

    pub fn description(&self) -> &Description {
        &self.fmu.description
    }

    /// A snapshot of the instance (fmi2GetFMUstate), freed with the slave or by `free_state`.
    pub fn get_state(&mut self, state: &mut sys::fmi2FMUstate) -> Result<(), String> {
        let status = self.timed(|b, c| unsafe { b.fmi2GetFMUstate(c, state) });
        self.check(status, "fmi2GetFMUstate")
    }

    /// Restores a snapshot taken by `get_state` (fmi2SetFMUstate).
    // The FMU state is an opaque handle that only the FMU dereferences (FMI requires it to
    // reject bad ones), so the wrapper stays safe to call.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn set_state(&mut self, state: sys::fmi2FMUstate) -> Result<(), String> {
        let status = self.timed(|b, c| unsafe { b.fmi2SetFMUstate(c, state) });
        self.check(status, "fmi2SetFMUstate")
    }

    pub fn free_state(&mut self, state: &mut sys::fmi2FMUstate) {
        unsafe {
            let _ = self.fmu.binding.fmi2FreeFMUstate(self.component, state);
        }
    }
}

// An instance is used by one thread at a time (the master hands each slave to one worker per
// step), which FMI allows; the pointers it holds belong to that instance alone.
unsafe impl Send for Slave<'_> {}

impl Drop for Slave<'_> {
    fn drop(&mut self) {
        unsafe {
            // fmi2Terminate only where FMI 2.0 allows it: after initialization, not after an
            // error (stepComplete or stepFailed).
            if self.initialized && !self.failed {
                let _ = self.fmu.binding.fmi2Terminate(self.component);
            }
            self.fmu.binding.fmi2FreeInstance(self.component);
        }
    }
}

unsafe extern "C" fn libc_calloc(n: usize, size: usize) -> *mut std::ffi::c_void {
    libc::calloc(n, size)
}

unsafe extern "C" fn libc_free(p: *mut std::ffi::c_void) {
    libc::free(p)
}

#[cfg(test)]
mod tests {
    use super::check_shared_library;

    /// This test binary (a position-independent executable, ELF type ET_DYN like a shared
    /// library) passes; cut anywhere past its header, or not an ELF file, it is refused by name.
    #[test]
    fn a_cut_or_foreign_binary_is_refused_by_name() {
        let exe = std::env::current_exe().unwrap();
        let bytes = std::fs::read(&exe).unwrap();
        assert_eq!(u16::from_le_bytes([bytes[16], bytes[17]]), 3, "the test binary is not PIE");
        let dir = std::env::temp_dir().join(format!("tribodyn-elf-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let lib = dir.join("Model.so");
        std::fs::write(&lib, &bytes).unwrap();
        check_shared_library(&lib).unwrap();
        for keep in [bytes.len() / 2, bytes.len() - 1, 4096] {
            std::fs::write(&lib, &bytes[..keep]).unwrap();
            let refused = check_shared_library(&lib).unwrap_err();
            assert!(refused.starts_with("binaries/linux64/Model.so is not a loadable") && refused.contains("cut short"), "{keep}: {refused}");
        }
        for (what, data) in [("text", b"#!/bin/sh\nexit 0\n".repeat(8)), ("empty", Vec::new())] {
            std::fs::write(&lib, &data).unwrap();
            assert!(check_shared_library(&lib).unwrap_err().contains("no ELF header"), "{what}");
        }
        let mut other = bytes.clone();
        other[18] = 183; // e_machine AArch64
        std::fs::write(&lib, &other).unwrap();
        assert!(check_shared_library(&lib).unwrap_err().contains("x86-64"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
