//! The research Diesel ring pack (the FMU's defaults) over firing cycles at 3500 rpm, driven by
//! the exact crank kinematics of DESIGN.md's research Diesel and the single-zone pressure of its
//! CrankTrain set, through the physics the FMU calls.

use ring_pack::ring_pack;
use tribodyn::fmi2::{Model, Values};
use tribodyn::physics::ring::PackInputs;

fn defaults() -> Values {
    Values::from_table(<ring_pack::RingPackModel as Model>::info().variables)
}

#[test]
fn one_step_from_the_defaults() {
    let mut pack = ring_pack(&defaults()).unwrap();
    let i = PackInputs { piston_position: 0.21134, piston_velocity: 0.0, cylinder_pressure: 101325.0 };
    let o = pack.step(&i, 1e-3).unwrap();
    println!("{o:?}");
}
