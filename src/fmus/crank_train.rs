//! The CrankTrain parameters and the crank train they make, shared by the CrankTrain FMU and the
//! in-process engine reference (the ports stay in the FMU crate).

use crate::fmi2::{Context, Values, Variable};
use crate::physics::crank::kinematics::CrankGeometry;
use crate::physics::crank::train::{CrankState, CrankTrain, Crankshaft, SpeedMode};
use crate::physics::crank::cylinder_pressure::{CylinderPressure, SingleZone};
use std::sync::Arc;

/// Real value references in table order; Integer and String ones in their own modules.
pub mod vr {
    pub const BORE: u32 = 0;
    pub const CRANK_RADIUS: u32 = 1;
    pub const CONROD_LENGTH: u32 = 2;
    pub const PIN_OFFSET: u32 = 3;
    pub const CRANK_OFFSET: u32 = 4;
    pub const PISTON_MASS: u32 = 5;
    pub const PIN_MASS: u32 = 6;
    pub const CONROD_MASS: u32 = 7;
    pub const CONROD_INERTIA: u32 = 8;
    pub const CONROD_CG: u32 = 9;
    pub const CRANK_INERTIA: u32 = 10;
    pub const INITIAL_SPEED: u32 = 11;
    pub const INITIAL_CRANK_ANGLE: u32 = 12;
    pub const LOAD_TORQUE: u32 = 13;
    pub const LOAD_SPEED_COEFFICIENT: u32 = 14;
    pub const CRANKCASE_PRESSURE: u32 = 15;
    pub const GRAVITY: u32 = 16;
    pub const COMPRESSION_RATIO: u32 = 17;
    pub const GAMMA: u32 = 18;
    pub const INTAKE_PRESSURE: u32 = 19;
    pub const INTAKE_TEMPERATURE: u32 = 20;
    pub const FUEL_ENERGY: u32 = 21;
    pub const COMBUSTION_START: u32 = 22;
    pub const COMBUSTION_DURATION: u32 = 23;
    pub const WIEBE_A: u32 = 24;
    pub const WIEBE_M: u32 = 25;
    pub const WALL_TEMPERATURE: u32 = 26;
    pub const CRANKSHAFT_MASS: u32 = 27;
    pub const CRANKSHAFT_TRANSVERSE_INERTIA: u32 = 28;
    pub const CRANKSHAFT_CG_POSITION: u32 = 29;
    pub const MAIN_BEARING1_POSITION: u32 = 30;
    pub const MAIN_BEARING2_POSITION: u32 = 31;
    pub const CRANKPIN_POSITION: u32 = 32;
    pub const MAX_STEP_ANGLE: u32 = 33;
    /// The next free Real value reference.
    pub const NEXT: u32 = 34;
}

pub mod ivr {
    pub const SPEED_MODE: u32 = 0;
    pub const PRESSURE_MODEL: u32 = 1;
    pub const HEAT_TRANSFER: u32 = 2;
    pub const FLOATING_MAINS: u32 = 3;
    pub const BEARING_EVALUATION_POINT: u32 = 4;
}

pub mod svr {
    pub const PRESSURE_TABLE: u32 = 0;
}

/// The parameter rows, first in the CrankTrain table.
pub const PARAMETERS: [Variable; 40] = [
    Variable::parameter(vr::BORE, "bore", 0.0762).unit("m", "mm").min(0.0).describe("Cylinder bore"),
    Variable::parameter(vr::CRANK_RADIUS, "crank_radius", 0.05555).unit("m", "mm").min(0.0).describe("Crank radius (half the stroke without offsets)"),
    Variable::parameter(vr::CONROD_LENGTH, "conrod_length", 0.2413).unit("m", "mm").min(0.0).describe("Con-rod length, gudgeon pin to crank pin"),
    Variable::parameter(vr::PIN_OFFSET, "pin_offset", 0.0).unit("m", "mm").describe("Gudgeon-pin offset from the cylinder axis, positive towards the thrust side"),
    Variable::parameter(vr::CRANK_OFFSET, "crank_offset", 0.0).unit("m", "mm").describe("Crank-axis offset from the cylinder axis, positive towards the thrust side"),
    Variable::parameter(vr::PISTON_MASS, "piston_mass", 0.5).unit("kg", "g").min(0.0).describe("Piston mass (rings included)"),
    Variable::parameter(vr::PIN_MASS, "pin_mass", 0.1).unit("kg", "g").min(0.0).describe("Gudgeon-pin mass"),
    Variable::parameter(vr::CONROD_MASS, "conrod_mass", 2.0).unit("kg", "g").min(0.0).describe("Con-rod mass"),
    Variable::parameter(vr::CONROD_INERTIA, "conrod_inertia", 0.012).si("kg.m2").min(0.0).describe("Con-rod moment of inertia about its centre of mass"),
    Variable::parameter(vr::CONROD_CG, "conrod_cg", 0.06).unit("m", "mm").min(0.0).describe("Distance of the con-rod's centre of mass from the big end"),
    Variable::parameter(vr::CRANK_INERTIA, "crank_inertia", 2.47).si("kg.m2").min(0.0).describe("Polar moment of inertia of crank and flywheel"),
    Variable::parameter(vr::INITIAL_SPEED, "initial_speed", 188.49555921538757).unit("rad/s", "rpm").describe("Crank speed at the start (the prescribed speed in speed_mode 0)"),
    Variable::parameter(vr::INITIAL_CRANK_ANGLE, "initial_crank_angle", 0.0).unit("rad", "deg").describe("Crank angle at the start, 0 at firing TDC (crank up the cylinder axis)"),
    Variable::parameter(vr::LOAD_TORQUE, "load_torque", 30.0).si("N.m").describe("Load torque against the rotation (speed_mode 1)"),
    Variable::parameter(vr::LOAD_SPEED_COEFFICIENT, "load_speed_coefficient", 0.0).si("N.m.s/rad").min(0.0).describe("Load torque rise per rad/s above initial_speed (speed_mode 1)"),
    Variable::parameter(vr::CRANKCASE_PRESSURE, "crankcase_pressure", 101325.0).unit("Pa", "bar").min(0.0).describe("Pressure under the piston"),
    Variable::parameter(vr::GRAVITY, "gravity", 9.81).si("m/s2").min(0.0).describe("Gravity along -z (cylinder vertical); 0 for none"),
    Variable::parameter(vr::COMPRESSION_RATIO, "compression_ratio", 8.0).si("1").min(1.0).describe("Geometric compression ratio (pressure_model 1 and 2)"),
    Variable::parameter(vr::GAMMA, "gamma", 1.35).si("1").min(1.0).describe("Ratio of specific heats of the charge"),
    Variable::parameter(vr::INTAKE_PRESSURE, "intake_pressure", 1.0e5).unit("Pa", "bar").min(0.0).describe("Cylinder pressure at intake-valve closure and during gas exchange"),
    Variable::parameter(vr::INTAKE_TEMPERATURE, "intake_temperature", 320.0).unit("K", "degC").min(0.0).describe("Charge temperature at intake-valve closure"),
    Variable::parameter(vr::FUEL_ENERGY, "fuel_energy", 500.0).si("J").min(0.0).describe("Heat released per cycle by the Wiebe burn (pressure_model 1)"),
    Variable::parameter(vr::COMBUSTION_START, "combustion_start", -0.2617993877991494).unit("rad", "deg").describe("Start of combustion relative to firing TDC"),
    Variable::parameter(vr::COMBUSTION_DURATION, "combustion_duration", 1.0471975511965976).unit("rad", "deg").min(0.0).describe("Wiebe burn duration"),
    Variable::parameter(vr::WIEBE_A, "wiebe_a", 5.0).si("1").min(0.0).describe("Wiebe efficiency parameter a"),
    Variable::parameter(vr::WIEBE_M, "wiebe_m", 2.0).si("1").min(0.0).describe("Wiebe form factor m"),
    Variable::parameter(vr::WALL_TEMPERATURE, "wall_temperature", 420.0).unit("K", "degC").min(0.0).describe("Combustion-chamber wall temperature (Woschni heat loss)"),
    Variable::parameter(vr::CRANKSHAFT_MASS, "crankshaft_mass", 100.2).unit("kg", "g").min(0.0).describe("Crankshaft and flywheel mass (floating mains, main-bearing loads)"),
    Variable::parameter(vr::CRANKSHAFT_TRANSVERSE_INERTIA, "crankshaft_transverse_inertia", 1.5).si("kg.m2").min(0.0).describe("Crankshaft and flywheel inertia about a transverse axis through their centre of mass"),
    Variable::parameter(vr::CRANKSHAFT_CG_POSITION, "crankshaft_cg_position", 0.15).unit("m", "mm").describe("Axial position of the crankshaft and flywheel centre of mass"),
    Variable::parameter(vr::MAIN_BEARING1_POSITION, "main_bearing1_position", 0.0).unit("m", "mm").describe("Axial position of main bearing 1"),
    Variable::parameter(vr::MAIN_BEARING2_POSITION, "main_bearing2_position", 0.12).unit("m", "mm").describe("Axial position of main bearing 2"),
    Variable::parameter(vr::CRANKPIN_POSITION, "crankpin_position", 0.06).unit("m", "mm").describe("Axial position of the crank pin"),
    Variable::parameter(vr::MAX_STEP_ANGLE, "max_step_angle", 0.004363323129985824).unit("rad", "deg").min(1e-6).max(0.1).describe("Largest crank-angle increment of one internal integration step"),
    Variable::integer_parameter(ivr::SPEED_MODE, "speed_mode", 0).min(0.0).max(1.0).describe("0 prescribed constant speed, 1 speed from the torques"),
    Variable::integer_parameter(ivr::PRESSURE_MODEL, "pressure_model", 1).min(0.0).max(2.0).describe("0 table from resources, 1 single-zone Wiebe, 2 motored"),
    Variable::integer_parameter(ivr::HEAT_TRANSFER, "heat_transfer", 1).min(0.0).max(1.0).describe("1 Woschni heat loss to the walls, 0 adiabatic"),
    Variable::integer_parameter(ivr::FLOATING_MAINS, "floating_mains", 0).min(0.0).max(1.0).describe("1 the crankshaft floats on the bearing-force inputs, 0 rigid mains"),
    Variable::integer_parameter(ivr::BEARING_EVALUATION_POINT, "bearing_evaluation_point", 0)
        .min(0.0)
        .max(1.0)
        .describe("Where the main-bearing forces and coefficients hold over a step: 0 at the journal motion the step starts from (a master that exchanges the connected values to a consistent point first), 1 at the bearing<n>_evaluated_* inputs (any master: connect them to the bearings' evaluated_* outputs)"),
    Variable::string_parameter(svr::PRESSURE_TABLE, "pressure_table", "ricardo_e6.csv").describe("CSV in the FMU's resources (crank_angle_deg, pressure_bar) for pressure_model 0"),
];

/// The single-zone parameters of the table, with the given fuel energy.
pub fn single_zone(v: &Values, fuel_energy: f64) -> SingleZone {
    SingleZone {
        compression_ratio: v.real(vr::COMPRESSION_RATIO),
        gamma: v.real(vr::GAMMA),
        intake_pressure: v.real(vr::INTAKE_PRESSURE),
        intake_temperature: v.real(vr::INTAKE_TEMPERATURE),
        fuel_energy,
        combustion_start: v.real(vr::COMBUSTION_START),
        combustion_duration: v.real(vr::COMBUSTION_DURATION),
        wiebe_a: v.real(vr::WIEBE_A),
        wiebe_m: v.real(vr::WIEBE_M),
        heat_transfer: v.integer(ivr::HEAT_TRANSFER) == 1,
        wall_temperature: v.real(vr::WALL_TEMPERATURE),
        ..SingleZone::default()
    }
}

/// The crank geometry and masses of the table.
pub fn geometry(v: &Values) -> CrankGeometry {
    CrankGeometry {
        crank_radius: v.real(vr::CRANK_RADIUS),
        conrod_length: v.real(vr::CONROD_LENGTH),
        pin_offset: v.real(vr::PIN_OFFSET),
        crank_offset: v.real(vr::CRANK_OFFSET),
        bore: v.real(vr::BORE),
        reciprocating_mass: v.real(vr::PISTON_MASS) + v.real(vr::PIN_MASS),
        conrod_mass: v.real(vr::CONROD_MASS),
        conrod_inertia: v.real(vr::CONROD_INERTIA),
        conrod_cg: v.real(vr::CONROD_CG),
        crank_inertia: v.real(vr::CRANK_INERTIA),
        gravity: v.real(vr::GRAVITY),
    }
}

/// The cylinder pressure the parameters choose (table, single zone, motored).
pub fn pressure(v: &Values, geometry: &CrankGeometry, context: &Context) -> Result<CylinderPressure, String> {
    let speed = v.real(vr::INITIAL_SPEED);
    match v.integer(ivr::PRESSURE_MODEL) {
        0 => {
            let name = v.string(svr::PRESSURE_TABLE);
            let dir = context
                .resources
                .ok_or("pressure_model 0 needs the FMU's resources folder, and the importer gave none")?;
            let path = dir.join(name);
            let text = std::fs::read_to_string(&path)
                .map_err(|e| format!("pressure_table '{name}': {}: {e}", path.display()))?;
            let points = CylinderPressure::parse_csv(&text).map_err(|e| format!("pressure_table '{name}': {e}"))?;
            CylinderPressure::from_table(&points).map_err(|e| format!("pressure_table '{name}': {e}"))
        }
        1 => CylinderPressure::single_zone(geometry, &single_zone(v, v.real(vr::FUEL_ENERGY)), speed),
        _ => CylinderPressure::single_zone(geometry, &single_zone(v, 0.0), speed),
    }
}

/// The crank train and its initial state from the parameter values.
pub fn crank_train(v: &Values, context: &Context) -> Result<(CrankTrain, CrankState), String> {
    let geometry = geometry(v);
    geometry.validate()?;
    let train = CrankTrain {
        geometry,
        pressure: Arc::new(pressure(v, &geometry, context)?),
        crankcase_pressure: v.real(vr::CRANKCASE_PRESSURE),
        speed_mode: if v.integer(ivr::SPEED_MODE) == 1 { SpeedMode::Dynamic } else { SpeedMode::Prescribed },
        load_torque: v.real(vr::LOAD_TORQUE),
        load_speed_coefficient: v.real(vr::LOAD_SPEED_COEFFICIENT),
        reference_speed: v.real(vr::INITIAL_SPEED),
        crankshaft: Crankshaft {
            bearing1_position: v.real(vr::MAIN_BEARING1_POSITION),
            bearing2_position: v.real(vr::MAIN_BEARING2_POSITION),
            crankpin_position: v.real(vr::CRANKPIN_POSITION),
            cg_position: v.real(vr::CRANKSHAFT_CG_POSITION),
            mass: v.real(vr::CRANKSHAFT_MASS),
            transverse_inertia: v.real(vr::CRANKSHAFT_TRANSVERSE_INERTIA),
            floating: v.integer(ivr::FLOATING_MAINS) == 1,
        },
        max_step_angle: v.real(vr::MAX_STEP_ANGLE),
    };
    train.validate()?;
    let state = train.initial_state(v.real(vr::INITIAL_CRANK_ANGLE), v.real(vr::INITIAL_SPEED));
    Ok((train, state))
}
