//! The OscillatorB binary through its raw FMI 2.0 C API: the generic conformance checks, driven
//! by an oscillating coupling force, the exactness of its step with the force held, and the
//! absence of direct feedthrough.

use std::path::Path;
use std::sync::OnceLock;
use tribodyn::master::verification::underdamped;
use tribodyn::master::conformance::{build_and_load, build_and_load_sibling, serial, Drive, Instance, Library, OK};

fn library() -> &'static Library {
    static LIB: OnceLock<Library> = OnceLock::new();
    LIB.get_or_init(|| build_and_load(Path::new(env!("CARGO_MANIFEST_DIR")), "oscillator_b", &oscillator_b::model_description_xml()))
}

/// A coupling force of 50 N turning at 10 rad/s, at step n of 1e-3 s.
fn force(n: usize) -> Vec<f64> {
    vec![50.0 * (10.0 * n as f64 * 1e-3).sin()]
}

fn drive() -> Drive {
    let lib = library();
    Drive { inputs: vec![lib.vr("coupling_force")], values: force, step: 1e-3 }
}

tribodyn::conformance_tests!(library(), drive());

/// An instance with these parameters and this force, through initialization.
fn instance<'a>(lib: &'a Library, name: &str, parameters: &[(&str, f64)], force: f64) -> Instance<'a> {
    let i = Instance::new(lib, name);
    for (p, value) in parameters {
        assert_eq!(i.set(&[lib.vr(p)], &[*value]), OK, "{p}");
    }
    assert_eq!(i.setup(), OK);
    assert_eq!(i.enter(), OK);
    assert_eq!(i.set(&[lib.vr("coupling_force")], &[force]), OK);
    assert_eq!(i.exit(), OK, "{:?}", i.log());
    i
}


#[test]
fn alone_with_the_force_held_it_follows_its_exact_single_mass_solution() {
    // The force held: m2 ẍ2 + c2 ẋ2 + k2 x2 = F, over 5000 steps of 1 ms.
    let _serial = serial();
    let lib = library();
    let outputs = [lib.vr("x2"), lib.vr("v2")];
    let cases: [(&str, [(&str, f64); 5]); 2] = [
        ("case1", [("m2", 1.0), ("k2", 1000.0), ("c2", 0.0), ("x2_start", 0.0), ("v2_start", -100.0)]),
        ("damped", [("m2", 0.8), ("k2", 300.0), ("c2", 2.1), ("x2_start", -0.1), ("v2_start", 4.0)]),
    ];
    let f = 35.0;
    for (name, p) in cases {
        let i = instance(lib, &format!("single_{name}"), &p, f);
        let (m, k, c, x0, v0) = (p[0].1, p[1].1, p[2].1, p[3].1, p[4].1);
        let mut worst: f64 = 0.0;
        for n in 0..5000 {
            assert_eq!(i.step(n as f64 * 1e-3, 1e-3), OK);
            let (x, v) = underdamped(m, k, c, f, x0, v0, (n + 1) as f64 * 1e-3);
            let (_, out) = i.get(&outputs);
            worst = worst.max((out[0] - x).abs().max((out[1] - v).abs()) / (1.0 + x0.abs() + v0.abs()));
        }
        eprintln!("{name}: largest departure from the exact solution over 5 s, {worst:e} of the start motion");
        assert!(worst < 1e-10, "{name}: the FMU leaves its exact solution by {worst:e} of the start motion");
    }
}

#[test]
fn one_step_of_a_second_is_a_thousand_steps_of_a_millisecond() {
    let _serial = serial();
    let lib = library();
    let outputs = [lib.vr("x2"), lib.vr("v2")];
    for (name, c) in [("undamped", 0.0), ("damped", 0.01)] {
        let one = instance(lib, &format!("one_{name}"), &[("c2", c)], -80.0);
        let many = instance(lib, &format!("many_{name}"), &[("c2", c)], -80.0);
        assert_eq!(one.step(0.0, 1.0), OK);
        for n in 0..1000 {
            assert_eq!(many.step(n as f64 * 1e-3, 1e-3), OK);
        }
        let ((_, a), (_, b)) = (one.get(&outputs), many.get(&outputs));
        eprintln!("{name}: one step of 1 s {a:?}, 1000 steps of 1 ms {b:?}");
        for k in 0..2 {
            assert!((a[k] - b[k]).abs() <= 1e-10 * a[k].abs().max(1.0), "{name}: {a:?} vs {b:?}");
        }
    }
}

#[test]
fn outputs_do_not_follow_the_force_until_a_step() {
    let _serial = serial();
    let lib = library();
    let i = instance(lib, "no_feedthrough", &[], 0.0);
    let outputs = [lib.vr("x2"), lib.vr("v2")];
    let (_, before) = i.get(&outputs);
    assert_eq!(before, vec![0.0, -100.0]);
    assert_eq!(i.set(&[lib.vr("coupling_force")], &[1e4]), OK);
    assert_eq!(i.get(&outputs), (OK, before));
    let (status, d) = i.directional(&outputs, &[lib.vr("coupling_force")], &[1.0]);
    assert_eq!((status, d), (OK, vec![0.0, 0.0]));
    // A positive force accelerates mass 2 in +x.
    assert_eq!(i.step(0.0, 1e-3), OK);
    let free = instance(lib, "no_force", &[], 0.0);
    assert_eq!(free.step(0.0, 1e-3), OK);
    assert!(i.get(&outputs).1[1] > free.get(&outputs).1[1]);
}

/// A step longer than `max_step` returns fmi2Discard (not OK, not Error; its reason goes to the
/// log only with debug logging on, logStatusDiscard). The instance is then in stepFailed, where a
/// further step is refused; a state saved before the step restores it, and the step shortened
/// succeeds (how a master retries a discarded step).
#[test]
fn a_step_past_max_step_is_discarded_and_retried_from_a_saved_state() {
    let _serial = serial();
    let lib = library();
    let i = instance(lib, "discard", &[("max_step", 1e-3)], 10.0);
    let mut saved: fmi_sys::fmi2::fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(i.get_state(&mut saved), OK);
    assert_eq!(i.step(0.0, 2e-3), fmi_sys::fmi2::fmi2Status_fmi2Discard, "{:?}", i.log());
    // In stepFailed the outputs can be read, the do-step status is Discard, and logging and the
    // FMU state work as everywhere.
    assert_eq!(i.get(&[lib.vr("x2")]).0, OK, "{:?}", i.log());
    tribodyn::master::conformance::assert_status_calls(lib, &i, fmi_sys::fmi2::fmi2Status_fmi2Discard, 0.0, "StepFailed");
    tribodyn::master::conformance::assert_any_state_calls(lib, &i, "StepFailed");
    assert_ne!(i.step(0.0, 1e-3), OK, "a step after a discarded one, without restoring a state");
    assert_eq!(i.set_state(saved), OK, "{:?}", i.log());
    assert_eq!(i.step(0.0, 1e-3), OK, "{:?}", i.log());
    assert_eq!(i.free_state(&mut saved), OK);
}

/// An FMU state taken from another model's instance (OscillatorA's, loaded beside it) is refused
/// by fmi2SetFMUstate with a reason, and the instance goes on as it was: each model tags its
/// states with its own identifier.
#[test]
fn a_state_of_another_model_is_refused() {
    let _serial = serial();
    let lib = library();
    static OTHER: OnceLock<Library> = OnceLock::new();
    let other = OTHER.get_or_init(|| build_and_load_sibling(Path::new(env!("CARGO_MANIFEST_DIR")), "oscillator_a", "OscillatorA"));
    let a = Instance::initialized(other, "foreign_a");
    let mut state: fmi_sys::fmi2::fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(a.get_state(&mut state), OK);
    let b = instance(lib, "foreign_b", &[], 10.0);
    assert_eq!(b.set_state(state), tribodyn::master::conformance::ERROR);
    assert!(b.log().iter().any(|l| l.contains("does not belong to this model")), "{:?}", b.log());
    assert_eq!(a.free_state(&mut state), OK);
}
