//! The bundled engine parameter sets (fmu/systems/*.ssv): each loads into the CrankTrain table,
//! builds, and its cylinder pressure meets the target it was calibrated to; the shipped pressure
//! tables are the single-zone curves of their sets.

use crank_train::{vr, CrankTrainModel};
use tribodyn::fmus::crank_train::{geometry, ivr, pressure, single_zone};
use std::f64::consts::PI;
use std::path::PathBuf;
use tribodyn::fmi2::{Context, Model, Values};
use tribodyn::master::ssv::ParameterSet;
use tribodyn::physics::crank::cylinder_pressure::{calibrate, Cylinder, CylinderPressure};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn resources() -> PathBuf {
    root().join("fmu/crank_train/resources")
}

fn values(engine: &str) -> Values {
    let set = ParameterSet::read(&root().join(format!("fmu/systems/{engine}.ssv"))).unwrap();
    let info = CrankTrainModel::info();
    let mut v = Values::from_table(info.variables);
    set.apply(info, &mut v).unwrap();
    v
}

/// What each set's fuel energy and combustion start were fitted to.
enum Target {
    /// Peak pressure (Pa) and its crank angle (rad after firing TDC).
    Peak(f64, f64),
    /// Mean indicated torque (N·m) with the peak at a crank angle.
    Torque(f64, f64),
}

const ENGINES: [(&str, Target); 5] = [
    // 30 N·m load plus about 3 N·m of friction (assumed); the peak at 11° after firing TDC, where
    // the paper puts its peak combustion force (issue 22; 15°, assumed, before).
    ("ricardo_e6", Target::Torque(33.0, 11.0 * PI / 180.0)),
    // The paper: 80 bar at 23° (4250 rpm) and 92 bar at 15° (6250 rpm).
    ("honda_crf450r_4250", Target::Peak(80e5, 23.0 * PI / 180.0)),
    ("honda_crf450r_6250", Target::Peak(92e5, 15.0 * PI / 180.0)),
    // Assumed: the paper gives no pressure.
    ("liner_vibration_gasoline", Target::Peak(50e5, 12.0 * PI / 180.0)),
    ("research_diesel", Target::Peak(70e5, 8.0 * PI / 180.0)),
];

fn curve(v: &Values) -> CylinderPressure {
    pressure(v, &geometry(v), &Context { resources: Some(&resources()) }).unwrap()
}

fn mean_torque(v: &Values, p: &CylinderPressure) -> f64 {
    let cylinder = Cylinder::new(&geometry(v), v.real(vr::COMPRESSION_RATIO)).unwrap();
    p.indicated_work(&cylinder) / (4.0 * PI)
}

#[test]
fn every_engine_builds_and_meets_its_pressure_target() {
    for (engine, target) in ENGINES {
        let v = values(engine);
        CrankTrainModel::new(&v, &Context { resources: Some(&resources()) })
            .unwrap_or_else(|e| panic!("{engine}: {e}"));
        let p = curve(&v);
        let (angle, peak) = p.peak();
        match target {
            // 0.5 % in pressure and 0.1° in angle: the calibration converges far tighter, this
            // allows the rounding of the values written into the .ssv.
            Target::Peak(want, at) => {
                assert!((peak - want).abs() < 5e-3 * want, "{engine}: peak {peak} Pa, target {want}");
                assert!((angle - at).abs() < 0.1f64.to_radians(), "{engine}: peak at {}°", angle.to_degrees());
            }
            Target::Torque(want, at) => {
                let t = mean_torque(&v, &p);
                assert!((t - want).abs() < 5e-3 * want, "{engine}: mean indicated torque {t}, target {want}");
                assert!((angle - at).abs() < 0.1f64.to_radians(), "{engine}: peak at {}°", angle.to_degrees());
            }
        }
    }
}

#[test]
fn shipped_tables_are_the_curves_of_their_sets() {
    // pressure_model 0 with the shipped 1° table gives the single-zone curve to 0.5 % of the
    // peak (the table is a 1° sampling of it).
    for (engine, _) in ENGINES {
        let mut v = values(engine);
        let fired = curve(&v);
        v.integers[ivr::PRESSURE_MODEL as usize] = 0;
        let table = curve(&v);
        let peak = fired.peak().1;
        for i in 0..7200 {
            let a = i as f64 * 4.0 * PI / 7200.0;
            assert!((table.pressure(a) - fired.pressure(a)).abs() < 5e-3 * peak, "{engine} at {}°", a.to_degrees());
        }
    }
}

/// Prints calibrated fuel energies and combustion starts, and rewrites the pressure tables:
/// `cargo test -p crank_train --test engines -- --ignored --nocapture`.
#[test]
#[ignore]
fn calibrate_and_write_tables() {
    for (engine, target) in ENGINES {
        let v = values(engine);
        let g = geometry(&v);
        let speed = v.real(vr::INITIAL_SPEED);
        let base = single_zone(&v, v.real(vr::FUEL_ENERGY));
        let fit = |peak: f64, at: f64| calibrate(&g, &base, speed, peak, at).unwrap();
        let set = match target {
            Target::Peak(peak, at) => fit(peak, at),
            Target::Torque(torque, at) => {
                // Secant on the peak pressure until the mean indicated torque is the target.
                let torque_of = |peak: f64| {
                    let s = fit(peak, at);
                    let p = CylinderPressure::single_zone(&g, &s, speed).unwrap();
                    let cylinder = Cylinder::new(&g, s.compression_ratio).unwrap();
                    (p.indicated_work(&cylinder) / (4.0 * PI), s)
                };
                let (mut a, mut b) = (30e5, 50e5);
                let (mut ta, mut tb) = (torque_of(a).0, torque_of(b).0);
                for _ in 0..30 {
                    let c = b - (tb - torque) * (b - a) / (tb - ta);
                    (a, ta) = (b, tb);
                    b = c;
                    tb = torque_of(b).0;
                    if (tb - torque).abs() < 1e-6 * torque {
                        break;
                    }
                }
                torque_of(b).1
            }
        };
        println!("{engine}: fuel_energy = {:?} J, combustion_start = {:?} rad", set.fuel_energy, set.combustion_start);
        let p = CylinderPressure::single_zone(&g, &set, speed).unwrap();
        let mut csv = format!(
            "# {engine}: cylinder pressure of the single-zone Wiebe model with the parameters of\n\
             # fmu/systems/{engine}.ssv, sampled every degree (tribodyn, calibrate_and_write_tables)\n\
             crank_angle_deg,pressure_bar\n"
        );
        for d in 0..720 {
            csv.push_str(&format!("{d},{:.6}\n", p.pressure((d as f64).to_radians()) / 1e5));
        }
        std::fs::write(resources().join(format!("{engine}.csv")), csv).unwrap();
    }
}
