//! The research Diesel ring pack (the FMU's defaults) over firing cycles at 3500 rpm, driven
//! step by step by the CrankTrain model with the research Diesel set (fmu/systems/
//! research_diesel.ssv), through the physics the two FMUs call.

use ring_pack::ring_pack;
use std::path::Path;
use tribodyn::fmi2::{Context, Model, Values};
use tribodyn::master::ssv::ParameterSet;
use tribodyn::physics::ring::{PackInputs, PackOutputs};

fn defaults() -> Values {
    Values::from_table(<ring_pack::RingPackModel as Model>::info().variables)
}

/// (cycle angle, inputs) every 0.1° over `cycles` cycles of the CrankTrain research Diesel set.
fn crank_drive(cycles: usize) -> (Vec<f64>, Vec<PackInputs>, f64) {
    let info = <crank_train::CrankTrainModel as Model>::info();
    let mut v = Values::from_table(info.variables);
    let set = ParameterSet::read(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../systems/research_diesel.ssv")).unwrap();
    set.apply(info, &mut v).unwrap();
    let mut crank = crank_train::CrankTrainModel::new(&v, &Context { resources: None }).unwrap();
    crank.evaluate(&mut v, 0.0).unwrap();
    let omega = v.real(crank_train::vr::INITIAL_SPEED);
    let dt = 0.1f64.to_radians() / omega;
    let (mut angle, mut inputs) = (Vec::new(), Vec::new());
    for n in 0..cycles * 7200 {
        crank.do_step(&mut v, n as f64 * dt, dt).unwrap();
        angle.push(v.real(crank_train::vr::CYCLE_ANGLE).to_degrees());
        inputs.push(PackInputs {
            piston_position: v.real(crank_train::vr::PISTON_POSITION),
            piston_velocity: v.real(crank_train::vr::PISTON_VELOCITY),
            cylinder_pressure: v.real(crank_train::vr::CYLINDER_PRESSURE),
        });
    }
    (angle, inputs, dt)
}

/// Degrees from firing TDC (cycle angle 0 ≡ 720).
fn from_firing_tdc(deg: f64) -> f64 {
    if deg > 360.0 { deg - 720.0 } else { deg }
}

/// The acceptance run. Over the second of two cycles at 3500 rpm: the top ring's friction,
/// asperity load and thinnest film all fall within ±30° of firing TDC, where the firing pressure
/// behind the ring pushes it into the mixed regime; the film at the reversals is held by squeeze
/// (finite, above 0.05 µm, carrying the load); the mean friction power is positive. The
/// measured figures are printed (see the report) — the dissertation's top-ring friction peak
/// at firing TDC is what is checked, not its magnitude, which depends on the assumed profile and
/// roughness.
#[test]
fn research_diesel_cycle_has_its_top_ring_friction_peak_at_firing_tdc() {
    let (angle, inputs, dt) = crank_drive(2);
    let mut pack = ring_pack(&defaults()).unwrap();
    let mut out: Vec<PackOutputs> = Vec::new();
    for i in &inputs {
        out.push(pack.step(i, dt).unwrap());
    }
    let second = 7200..14400;
    let argmax = |f: &dyn Fn(&PackOutputs) -> f64| second.clone().max_by(|&a, &b| f(&out[a]).total_cmp(&f(&out[b]))).unwrap();
    let friction = argmax(&|o| o.rings[0].friction_force.abs());
    let asperity = argmax(&|o| o.rings[0].asperity_force);
    let thinnest = argmax(&|o| -o.rings[0].min_film);
    let mean_power: f64 = second.clone().map(|k| out[k].power_loss).sum::<f64>() / 7200.0;
    let films: Vec<f64> = second.clone().map(|k| out[k].rings[0].min_film).collect();
    println!(
        "top ring: |F| max {:.1} N at {:.1} deg, asperity max {:.1} N at {:.1} deg, min film {:.3} um at {:.1} deg, max film {:.3} um; pack mean power {:.1} W, peak |F| {:.1} N",
        out[friction].rings[0].friction_force.abs(), from_firing_tdc(angle[friction]),
        out[asperity].rings[0].asperity_force, from_firing_tdc(angle[asperity]),
        out[thinnest].rings[0].min_film * 1e6, from_firing_tdc(angle[thinnest]),
        films.iter().cloned().fold(0.0, f64::max) * 1e6, mean_power,
        second.clone().map(|k| out[k].friction_force.abs()).fold(0.0, f64::max)
    );
    for (what, k) in [("friction", friction), ("asperity load", asperity), ("thinnest film", thinnest)] {
        let at = from_firing_tdc(angle[k]);
        assert!(at.abs() <= 30.0, "the top ring's {what} peaks at {at:.1} deg from firing TDC");
    }
    assert!(mean_power > 0.0);
    // Reversals: where the piston velocity changes sign the film is finite and carries the load.
    for k in second.clone().skip(1) {
        if inputs[k - 1].piston_velocity.signum() != inputs[k].piston_velocity.signum() {
            let r = &out[k].rings[0];
            assert!(r.min_film > 0.05e-6 && r.film_force + r.asperity_force > 0.0, "reversal at {:.1} deg: {r:?}", angle[k]);
        }
    }
}
