//! The OscillatorA binary through its raw FMI 2.0 C API: the generic conformance checks, driven
//! by a moving mass 2, the exactness of its step with the inputs held, its direct feedthrough,
//! and, coupled with the OscillatorB binary, convergence to the exact two-mass solution.

use std::path::Path;
use std::sync::OnceLock;
use tribodyn::master::conformance::{build_and_load, build_and_load_sibling, serial, Drive, Instance, Library, OK};
use tribodyn::master::verification::{underdamped, TwoMass};

fn library() -> &'static Library {
    static LIB: OnceLock<Library> = OnceLock::new();
    LIB.get_or_init(|| build_and_load(Path::new(env!("CARGO_MANIFEST_DIR")), "oscillator_a", &oscillator_a::model_description_xml()))
}

/// Mass 2 moving as 0.5 sin(20 t) m, at step n of 1e-3 s.
fn mass_2(n: usize) -> Vec<f64> {
    let t = n as f64 * 1e-3;
    vec![0.5 * (20.0 * t).sin(), 10.0 * (20.0 * t).cos()]
}

fn drive() -> Drive {
    let lib = library();
    Drive { inputs: vec![lib.vr("x2"), lib.vr("v2")], values: mass_2, step: 1e-3 }
}

tribodyn::conformance_tests!(library(), drive());

/// An instance with these parameters and inputs, through initialization.
fn instance<'a>(lib: &'a Library, name: &str, parameters: &[(&str, f64)], inputs: [f64; 2]) -> Instance<'a> {
    let i = Instance::new(lib, name);
    for (p, value) in parameters {
        assert_eq!(i.set(&[lib.vr(p)], &[*value]), OK, "{p}");
    }
    assert_eq!(i.setup(), OK);
    assert_eq!(i.enter(), OK);
    assert_eq!(i.set(&[lib.vr("x2"), lib.vr("v2")], &inputs), OK);
    assert_eq!(i.exit(), OK, "{:?}", i.log());
    i
}


#[test]
fn alone_with_mass_2_held_it_follows_its_exact_single_mass_solution() {
    // x2, v2 held: m1 ẍ1 + (c1 + cc) ẋ1 + (k1 + kc) x1 = kc x2 + cc v2, over 5000 steps of 1 ms.
    let _serial = serial();
    let lib = library();
    let outputs = [lib.vr("x1"), lib.vr("v1"), lib.vr("coupling_force")];
    let cases: [(&str, [(&str, f64); 7]); 2] = [
        ("case1", [("m1", 1.0), ("k1", 10.0), ("c1", 0.0), ("kc", 100.0), ("cc", 0.0), ("x1_start", 0.0), ("v1_start", 100.0)]),
        ("damped", [("m1", 2.5), ("k1", 40.0), ("c1", 0.7), ("kc", 100.0), ("cc", 1.3), ("x1_start", 0.2), ("v1_start", -3.0)]),
    ];
    let (x2, v2) = (0.4, -1.5);
    for (name, p) in cases {
        let i = instance(lib, &format!("single_{name}"), &p, [x2, v2]);
        let (m, k1, c1, kc, cc, x0, v0) = (p[0].1, p[1].1, p[2].1, p[3].1, p[4].1, p[5].1, p[6].1);
        let mut worst: f64 = 0.0;
        for n in 0..5000 {
            assert_eq!(i.step(n as f64 * 1e-3, 1e-3), OK);
            let t = (n + 1) as f64 * 1e-3;
            let (x, v) = underdamped(m, k1 + kc, c1 + cc, kc * x2 + cc * v2, x0, v0, t);
            let (_, out) = i.get(&outputs);
            let scale = 1.0 + x0.abs() + v0.abs();
            worst = worst.max((out[0] - x).abs().max((out[1] - v).abs()) / scale);
            let force = kc * (x - x2) + cc * (v - v2);
            assert!((out[2] - force).abs() < 1e-10 * kc * scale, "{name} at t = {t}: {} vs {force}", out[2]);
        }
        eprintln!("{name}: largest departure from the exact solution over 5 s, {worst:e} of the start motion");
        assert!(worst < 1e-10, "{name}: the FMU leaves its exact solution by {worst:e} of the start motion");
    }
}

#[test]
fn one_step_of_a_second_is_a_thousand_steps_of_a_millisecond() {
    let _serial = serial();
    let lib = library();
    let outputs = [lib.vr("x1"), lib.vr("v1"), lib.vr("coupling_force")];
    for (name, c) in [("undamped", 0.0), ("damped", 0.01)] {
        let p = [("c1", c), ("cc", c)];
        let one = instance(lib, &format!("one_{name}"), &p, [0.7, 20.0]);
        let many = instance(lib, &format!("many_{name}"), &p, [0.7, 20.0]);
        assert_eq!(one.step(0.0, 1.0), OK);
        for n in 0..1000 {
            assert_eq!(many.step(n as f64 * 1e-3, 1e-3), OK);
        }
        let ((_, a), (_, b)) = (one.get(&outputs), many.get(&outputs));
        eprintln!("{name}: one step of 1 s {a:?}, 1000 steps of 1 ms {b:?}");
        for k in 0..3 {
            assert!((a[k] - b[k]).abs() <= 1e-10 * a[k].abs().max(1.0), "{name}: {a:?} vs {b:?}");
        }
    }
}

#[test]
fn coupling_force_follows_the_inputs_at_once_and_pulls_mass_2_towards_mass_1() {
    let _serial = serial();
    let lib = library();
    let p = [("cc", 0.5), ("x1_start", 1.0), ("v1_start", 2.0)];
    let i = instance(lib, "feedthrough", &p, [0.0, 0.0]);
    let (inputs, f) = ([lib.vr("x2"), lib.vr("v2")], lib.vr("coupling_force"));
    assert_eq!(i.get(&[f]), (OK, vec![100.0 * 1.0 + 0.5 * 2.0]), "x1 > x2: mass 2 is pulled in +x");
    assert_eq!(i.set(&inputs, &[3.0, -1.0]), OK);
    assert_eq!(i.get(&[f]), (OK, vec![100.0 * (1.0 - 3.0) + 0.5 * (2.0 + 1.0)]), "with no step between");
    let (status, d) = i.directional(&[f, lib.vr("x1"), lib.vr("v1")], &inputs, &[1.0, 2.0]);
    assert_eq!(status, OK);
    assert_eq!(d, vec![-100.0 - 2.0 * 0.5, 0.0, 0.0]);
}

#[test]
fn coupled_with_oscillator_b_it_converges_to_the_exact_two_mass_solution() {
    // A plain Gauss–Seidel loop (B steps first on the held force, then A with B's new outputs held)
    // at 1e-4 and 5e-5 s: the error against TwoMass::exact after 1 s is small and first order.
    let _serial = serial();
    let a = library();
    static B: OnceLock<Library> = OnceLock::new();
    let b = B.get_or_init(|| build_and_load_sibling(Path::new(env!("CARGO_MANIFEST_DIR")), "oscillator_b", "OscillatorB"));
    let exact = TwoMass::case(2).exact(TwoMass::START, 1.0);
    let error = |h: f64| -> f64 {
        let damped = [("c1", 0.01), ("cc", 0.01)];
        let ia = instance(a, &format!("coupled_a_{h}"), &damped, [0.0, -100.0]);
        let ib = Instance::new(b, &format!("coupled_b_{h}"));
        assert_eq!(ib.set(&[b.vr("c2")], &[0.01]), OK);
        assert_eq!((ib.setup(), ib.enter()), (OK, OK));
        let (_, f) = ia.get(&[a.vr("coupling_force")]);
        assert_eq!(ib.set(&[b.vr("coupling_force")], &f), OK);
        assert_eq!(ib.exit(), OK);
        let steps = (1.0 / h).round() as usize;
        for n in 0..steps {
            let t = n as f64 * h;
            let (_, f) = ia.get(&[a.vr("coupling_force")]);
            assert_eq!(ib.set(&[b.vr("coupling_force")], &f), OK);
            assert_eq!(ib.step(t, h), OK);
            let (_, m2) = ib.get(&[b.vr("x2"), b.vr("v2")]);
            assert_eq!(ia.set(&[a.vr("x2"), a.vr("v2")], &m2), OK);
            assert_eq!(ia.step(t, h), OK);
        }
        let (_, m1) = ia.get(&[a.vr("x1"), a.vr("v1")]);
        let (_, m2) = ib.get(&[b.vr("x2"), b.vr("v2")]);
        let z = [m1[0], m1[1], m2[0], m2[1]];
        let d: f64 = (0..4).map(|k| (z[k] - exact[k]).powi(2)).sum::<f64>().sqrt();
        d / exact.iter().map(|x| x * x).sum::<f64>().sqrt()
    };
    let (coarse, fine) = (error(1e-4), error(5e-5));
    eprintln!("Gauss-Seidel after 1 s: relative error {coarse:e} at h = 1e-4 s, {fine:e} at 5e-5 s");
    assert!(coarse < 1e-2, "{coarse:e}");
    assert!((1.7..2.3).contains(&(coarse / fine)), "first order: {coarse:e} / {fine:e}");
}

/// In initialization mode a fixed parameter can still be set (FMI 2.0: initial = exact), and the
/// outputs follow it even after they were read once: with x1 = 0 and x2 = 0.5 m the coupling
/// force is −kc · 0.5, −50 N at kc = 100 and −100 N at kc = 200.
#[test]
fn a_parameter_set_during_initialization_is_used() {
    let _serial = serial();
    let lib = library();
    let i = Instance::new(lib, "init_parameter");
    assert_eq!(i.setup(), OK);
    assert_eq!(i.enter(), OK);
    assert_eq!(i.set(&[lib.vr("x2")], &[0.5]), OK);
    let (kc, force) = (lib.vr("kc"), lib.vr("coupling_force"));
    for value in [100.0, 200.0] {
        assert_eq!(i.set(&[kc], &[value]), OK, "{:?}", i.log());
        assert_eq!(i.get(&[force]), (OK, vec![-0.5 * value]), "{:?}", i.log());
    }
    assert_eq!(i.exit(), OK);
    assert_eq!(i.get(&[force]), (OK, vec![-100.0]));
}
