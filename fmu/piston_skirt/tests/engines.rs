//! PistonSkirt on the bundled engines, driven by CrankTrain (both models in-process through the
//! same Model trait the FMUs export): the CrankTrain set fmu/systems/<engine>.ssv gives the primary
//! motion and the gas pressure, the PistonSkirt set fmu/systems/<engine>_skirt.ssv the skirt.
//! One way: the skirt friction is not fed back (the crank speed is hardly affected by it).

use crank_train::CrankTrainModel;
use piston_skirt::{vr, PistonSkirt};
use std::f64::consts::PI;
use std::path::PathBuf;
use tribodyn::fmi2::{Context, Model, Values};
use tribodyn::master::ssv::ParameterSet;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn values<M: Model>(set: &str) -> Values {
    let set = ParameterSet::read(&root().join(format!("fmu/systems/{set}.ssv"))).unwrap();
    let info = M::info();
    let mut v = Values::from_table(info.variables);
    set.apply(info, &mut v).unwrap();
    v
}

/// One sample per communication step of the last cycle.
#[derive(Clone, Copy, Debug, Default)]
pub struct Sample {
    /// Crank angle in the cycle, degrees from firing TDC (0..720).
    pub angle: f64,
    pub crank_side_force: f64,
    pub conrod_angle: f64,
    pub cylinder_pressure: f64,
    pub e_top: f64,
    pub e_bottom: f64,
    pub tilt: f64,
    pub min_film_thrust: f64,
    pub min_film_antithrust: f64,
    pub friction_force: f64,
    pub power_loss: f64,
    pub side_force: f64,
    pub liner_force: f64,
    pub liner_displacement: f64,
    pub asperity_force: f64,
}

/// Runs `cycles` four-stroke cycles with communication steps of `step_deg` crank degrees and
/// returns the samples of the last one. `skirt` edits the skirt's parameter values.
fn run(engine: &str, cycles: usize, step_deg: f64, skirt: impl Fn(&mut Values)) -> Vec<Sample> {
    let cv = values::<CrankTrainModel>(engine);
    let resources = root().join("fmu/crank_train/resources");
    let context = Context { resources: Some(&resources) };
    let mut crank = CrankTrainModel::new(&cv, &context).unwrap();
    let mut cvals = cv.clone();
    let mut sv = values::<PistonSkirt>(&format!("{engine}_skirt"));
    skirt(&mut sv);
    let omega = cv.real(crank_train::vr::INITIAL_SPEED);
    let h = step_deg.to_radians() / omega;
    let n_cycle = (720.0 / step_deg).round() as usize;
    crank.evaluate(&mut cvals, 0.0).unwrap();
    let feed = |s: &mut Values, c: &Values| {
        use crank_train::vr as c_vr;
        for (to, from) in [
            (vr::PISTON_POSITION, c_vr::PISTON_POSITION),
            (vr::PISTON_VELOCITY, c_vr::PISTON_VELOCITY),
            (vr::PISTON_ACCELERATION, c_vr::PISTON_ACCELERATION),
            (vr::CONROD_ANGLE, c_vr::CONROD_ANGLE),
            (vr::CYLINDER_PRESSURE, c_vr::CYLINDER_PRESSURE),
        ] {
            s.set_real(to, c.real(from));
        }
    };
    feed(&mut sv, &cvals);
    let mut model = PistonSkirt::new(&sv, &context).unwrap();
    model.evaluate(&mut sv, 0.0).unwrap();
    let mut samples = Vec::new();
    for n in 0..cycles * n_cycle {
        let t = n as f64 * h;
        // Jacobi: both models step from the values at t.
        feed(&mut sv, &cvals);
        model.do_step(&mut sv, t, h).unwrap_or_else(|e| panic!("{engine} at {:.2}°: {}", (t * omega).to_degrees(), e.message()));
        crank.do_step(&mut cvals, t, h).unwrap();
        if n >= (cycles - 1) * n_cycle {
            samples.push(Sample {
                angle: ((n + 1) as f64 * step_deg) % 720.0,
                crank_side_force: cvals.real(crank_train::vr::SIDE_FORCE),
                conrod_angle: sv.real(vr::CONROD_ANGLE),
                cylinder_pressure: sv.real(vr::CYLINDER_PRESSURE),
                e_top: sv.real(vr::ECCENTRICITY_TOP),
                e_bottom: sv.real(vr::ECCENTRICITY_BOTTOM),
                tilt: sv.real(vr::TILT_ANGLE),
                min_film_thrust: sv.real(vr::MIN_FILM_THRUST),
                min_film_antithrust: sv.real(vr::MIN_FILM_ANTITHRUST),
                friction_force: sv.real(vr::FRICTION_FORCE),
                power_loss: sv.real(vr::POWER_LOSS),
                side_force: sv.real(vr::SIDE_FORCE),
                liner_force: sv.real(vr::LINER_FORCE),
                liner_displacement: sv.real(vr::LINER_OWN_DISPLACEMENT),
                asperity_force: sv.real(vr::ASPERITY_FORCE),
            });
        }
    }
    samples
}

fn max_by(samples: &[Sample], f: impl Fn(&Sample) -> f64) -> (f64, f64) {
    samples.iter().map(|s| (f(s), s.angle)).fold((f64::NEG_INFINITY, 0.0), |a, b| if b.0 > a.0 { b } else { a })
}

fn min_by(samples: &[Sample], f: impl Fn(&Sample) -> f64) -> (f64, f64) {
    let (v, a) = max_by(samples, |s| -f(s));
    (-v, a)
}

fn mean(samples: &[Sample], f: impl Fn(&Sample) -> f64) -> f64 {
    samples.iter().map(f).sum::<f64>() / samples.len() as f64
}

#[test]
fn every_skirt_set_builds() {
    for engine in ["ricardo_e6", "honda_crf450r_4250", "honda_crf450r_6250", "liner_vibration_gasoline"] {
        let v = values::<PistonSkirt>(&format!("{engine}_skirt"));
        PistonSkirt::new(&v, &Context { resources: None }).unwrap_or_else(|e| panic!("{engine}: {e}"));
    }
    let _ = PI;
}
