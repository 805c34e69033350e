//! The PistonSkirt binary through its raw FMI 2.0 C API: the generic conformance checks, driven
//! by the primary motion of a crank–slider without offsets (r = 31 mm, l = 107 mm, 4250 rpm) and
//! a firing pressure pulse.

use std::path::Path;
use std::sync::OnceLock;
use tribodyn::master::conformance::{build_and_load, Drive, Library};

fn library() -> &'static Library {
    static LIB: OnceLock<Library> = OnceLock::new();
    LIB.get_or_init(|| build_and_load(Path::new(env!("CARGO_MANIFEST_DIR")), "piston_skirt", &piston_skirt::model_description_xml()))
}

/// Piston velocity, acceleration, con-rod angle and cylinder pressure at step n of 1e-5 s,
/// starting 20° before firing TDC.
fn primary(n: usize) -> Vec<f64> {
    let (r, l, w) = (0.031, 0.107, 445.058959258554);
    let theta = -20f64.to_radians() + w * n as f64 * 1e-5;
    let lambda = r / l;
    let (s, c) = theta.sin_cos();
    let velocity = -w * r * (s + 0.5 * lambda * (2.0 * theta).sin());
    let acceleration = -w * w * r * (c + lambda * (2.0 * theta).cos());
    let pressure = 1e5 + 60e5 * (-((theta - 0.3) / 0.4).powi(2)).exp();
    vec![velocity, acceleration, (lambda * s).asin(), pressure]
}

fn drive() -> Drive {
    let lib = library();
    Drive {
        inputs: vec![lib.vr("piston_velocity"), lib.vr("piston_acceleration"), lib.vr("conrod_angle"), lib.vr("cylinder_pressure")],
        values: primary,
        step: 1e-5,
    }
}

tribodyn::conformance_tests!(library(), drive());
