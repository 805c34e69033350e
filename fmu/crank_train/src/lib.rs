//! The CrankTrain FMU: crank–slider kinematics and dynamics, cylinder gas pressure, the loads on
//! the crank pin and the main bearings, and optionally the crankshaft floating on its mains.
//! Ports as in DESIGN.md; the defaults are the Ricardo E6 (values the paper does not give are
//! assumed, see fmu/systems/).

use std::sync::Arc;
use tribodyn::fmi2::{Context, DefaultExperiment, Model, ModelError, ModelInfo, Values, Variable};
use tribodyn::physics::crank::CrankGeometry;
use tribodyn::physics::crank_train::{CrankState, CrankTrain, Crankshaft, Feedback, SpeedMode};
use tribodyn::physics::cylinder_pressure::{CylinderPressure, SingleZone};

/// Real value references in table order; Integer and String ones in their own modules.
#[allow(dead_code)]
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
    // inputs
    pub const PISTON_FRICTION_FORCE: u32 = 34;
    pub const BEARING_FRICTION_TORQUE: u32 = 35;
    pub const BEARING1_FORCE_X: u32 = 36;
    pub const BEARING1_FORCE_Y: u32 = 37;
    pub const BEARING2_FORCE_X: u32 = 38;
    pub const BEARING2_FORCE_Y: u32 = 39;
    // outputs
    pub const CRANK_ANGLE: u32 = 40;
    pub const CYCLE_ANGLE: u32 = 41;
    pub const CRANK_SPEED: u32 = 42;
    pub const CRANK_ACCELERATION: u32 = 43;
    pub const PISTON_POSITION: u32 = 44;
    pub const PISTON_VELOCITY: u32 = 45;
    pub const PISTON_ACCELERATION: u32 = 46;
    pub const CONROD_ANGLE: u32 = 47;
    pub const CONROD_ANGULAR_VELOCITY: u32 = 48;
    pub const CYLINDER_PRESSURE: u32 = 49;
    pub const GAS_FORCE: u32 = 50;
    pub const SIDE_FORCE: u32 = 51;
    pub const CONROD_FORCE: u32 = 52;
    pub const CRANKPIN_LOAD_X: u32 = 53;
    pub const CRANKPIN_LOAD_Y: u32 = 54;
    pub const CRANKPIN_LOAD_ROD_X: u32 = 55;
    pub const CRANKPIN_LOAD_ROD_Y: u32 = 56;
    pub const MAIN_BEARING_LOAD_X: u32 = 57;
    pub const MAIN_BEARING_LOAD_Y: u32 = 58;
    pub const MAIN_BEARING1_LOAD_X: u32 = 59;
    pub const MAIN_BEARING1_LOAD_Y: u32 = 60;
    pub const MAIN_BEARING2_LOAD_X: u32 = 61;
    pub const MAIN_BEARING2_LOAD_Y: u32 = 62;
    pub const INDICATED_TORQUE: u32 = 63;
    pub const APPLIED_LOAD_TORQUE: u32 = 64;
    pub const JOURNAL1_X: u32 = 65;
    pub const JOURNAL1_Y: u32 = 66;
    pub const JOURNAL1_VX: u32 = 67;
    pub const JOURNAL1_VY: u32 = 68;
    pub const JOURNAL2_X: u32 = 69;
    pub const JOURNAL2_Y: u32 = 70;
    pub const JOURNAL2_VX: u32 = 71;
    pub const JOURNAL2_VY: u32 = 72;
    pub const KINETIC_ENERGY: u32 = 73;
    pub const POTENTIAL_ENERGY: u32 = 74;
    pub const EXTERNAL_WORK: u32 = 75;
    // Inputs and outputs added for the engine systems, after the first table so that the value
    // references above stay as they were.
    pub const RING_FRICTION_FORCE: u32 = 76;
    pub const BEARING1_FRICTION_TORQUE: u32 = 77;
    pub const BEARING2_FRICTION_TORQUE: u32 = 78;
    pub const CRANKPIN_FRICTION_TORQUE: u32 = 79;
    pub const CRANKPIN_RELATIVE_SPEED: u32 = 80;
}

pub mod ivr {
    pub const SPEED_MODE: u32 = 0;
    pub const PRESSURE_MODEL: u32 = 1;
    pub const HEAT_TRANSFER: u32 = 2;
    pub const FLOATING_MAINS: u32 = 3;
}

pub mod svr {
    pub const PRESSURE_TABLE: u32 = 0;
}

/// Outputs that depend directly on the friction inputs (through the crank acceleration and the
/// piston's force balance); the rest follow from the state only.
const FRICTION: &[u32] = &[
    vr::PISTON_FRICTION_FORCE,
    vr::BEARING_FRICTION_TORQUE,
    vr::RING_FRICTION_FORCE,
    vr::BEARING1_FRICTION_TORQUE,
    vr::BEARING2_FRICTION_TORQUE,
    vr::CRANKPIN_FRICTION_TORQUE,
];
const NONE: &[u32] = &[];

static VARIABLES: &[Variable] = &[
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
    Variable::parameter(vr::MAX_STEP_ANGLE, "max_step_angle", 0.004363323129985824).unit("rad", "deg").min(0.0).max(0.1).describe("Largest crank-angle increment of one internal integration step"),
    Variable::integer_parameter(ivr::SPEED_MODE, "speed_mode", 0).min(0.0).max(1.0).describe("0 prescribed constant speed, 1 speed from the torques"),
    Variable::integer_parameter(ivr::PRESSURE_MODEL, "pressure_model", 1).min(0.0).max(2.0).describe("0 table from resources, 1 single-zone Wiebe, 2 motored"),
    Variable::integer_parameter(ivr::HEAT_TRANSFER, "heat_transfer", 1).min(0.0).max(1.0).describe("1 Woschni heat loss to the walls, 0 adiabatic"),
    Variable::integer_parameter(ivr::FLOATING_MAINS, "floating_mains", 0).min(0.0).max(1.0).describe("1 the crankshaft floats on the bearing-force inputs, 0 rigid mains"),
    Variable::string_parameter(svr::PRESSURE_TABLE, "pressure_table", "ricardo_e6.csv").describe("CSV in the FMU's resources (crank_angle_deg, pressure_bar) for pressure_model 0"),
    Variable::input(vr::PISTON_FRICTION_FORCE, "piston_friction_force", 0.0).si("N").describe("Axial friction force on the piston (+z, towards the head)"),
    Variable::input(vr::BEARING_FRICTION_TORQUE, "bearing_friction_torque", 0.0).si("N.m").describe("Sum of the bearing friction torques on the crank, positive in the direction of rotation"),
    Variable::input(vr::BEARING1_FORCE_X, "bearing1_force_x", 0.0).si("N").describe("Film force on main journal 1, main-bearing frame x (floating mains)"),
    Variable::input(vr::BEARING1_FORCE_Y, "bearing1_force_y", 0.0).si("N").describe("Film force on main journal 1, main-bearing frame y"),
    Variable::input(vr::BEARING2_FORCE_X, "bearing2_force_x", 0.0).si("N").describe("Film force on main journal 2, main-bearing frame x"),
    Variable::input(vr::BEARING2_FORCE_Y, "bearing2_force_y", 0.0).si("N").describe("Film force on main journal 2, main-bearing frame y"),
    Variable::output(vr::CRANK_ANGLE, "crank_angle").unit("rad", "deg").depends_on(NONE).describe("Crank angle (unwrapped), 0 at firing TDC"),
    Variable::output(vr::CYCLE_ANGLE, "cycle_angle").unit("rad", "deg").depends_on(NONE).describe("crank_angle mod 4 pi"),
    Variable::output(vr::CRANK_SPEED, "crank_speed").unit("rad/s", "rpm").depends_on(NONE).describe("Crank angular speed"),
    Variable::output(vr::CRANK_ACCELERATION, "crank_acceleration").si("rad/s2").depends_on(FRICTION).describe("Crank angular acceleration"),
    Variable::output(vr::PISTON_POSITION, "piston_position").unit("m", "mm").depends_on(NONE).describe("Height of the gudgeon-pin axis above the crank axis"),
    Variable::output(vr::PISTON_VELOCITY, "piston_velocity").unit("m/s", "mm/s").depends_on(NONE).describe("d(piston_position)/dt, positive moving up"),
    Variable::output(vr::PISTON_ACCELERATION, "piston_acceleration").si("m/s2").depends_on(FRICTION).describe("d(piston_velocity)/dt"),
    Variable::output(vr::CONROD_ANGLE, "conrod_angle").unit("rad", "deg").depends_on(NONE).describe("Con-rod angle from the cylinder axis, positive with the small end towards the thrust side"),
    Variable::output(vr::CONROD_ANGULAR_VELOCITY, "conrod_angular_velocity").unit("rad/s", "rpm").depends_on(NONE).describe("Con-rod angular velocity in the crank's sense of rotation"),
    Variable::output(vr::CYLINDER_PRESSURE, "cylinder_pressure").unit("Pa", "bar").depends_on(NONE).describe("Cylinder gas pressure"),
    Variable::output(vr::GAS_FORCE, "gas_force").si("N").depends_on(NONE).describe("Gas force on the piston along z (negative: pushing down)"),
    Variable::output(vr::SIDE_FORCE, "side_force").si("N").depends_on(FRICTION).describe("Lateral force of the con-rod on the piston, positive towards the thrust side"),
    Variable::output(vr::CONROD_FORCE, "conrod_force").si("N").depends_on(FRICTION).describe("Force along the con-rod at the small end, positive in compression"),
    Variable::output(vr::CRANKPIN_LOAD_X, "crankpin_load_x").si("N").depends_on(FRICTION).describe("Con-rod force on the crank pin, crank frame, radial (axis to pin)"),
    Variable::output(vr::CRANKPIN_LOAD_Y, "crankpin_load_y").si("N").depends_on(FRICTION).describe("Con-rod force on the crank pin, crank frame, tangential (direction of rotation)"),
    Variable::output(vr::CRANKPIN_LOAD_ROD_X, "crankpin_load_rod_x").si("N").depends_on(FRICTION).describe("Con-rod force on the crank pin, con-rod frame, along the rod towards the small end"),
    Variable::output(vr::CRANKPIN_LOAD_ROD_Y, "crankpin_load_rod_y").si("N").depends_on(FRICTION).describe("Con-rod force on the crank pin, con-rod frame, across the rod"),
    Variable::output(vr::MAIN_BEARING_LOAD_X, "main_bearing_load_x").si("N").depends_on(FRICTION).describe("Load the crankshaft puts on both main bearings (rod force and weight), main-bearing frame x (up the cylinder axis)"),
    Variable::output(vr::MAIN_BEARING_LOAD_Y, "main_bearing_load_y").si("N").depends_on(FRICTION).describe("The same, main-bearing frame y (towards the anti-thrust side)"),
    Variable::output(vr::MAIN_BEARING1_LOAD_X, "main_bearing1_load_x").si("N").depends_on(FRICTION).describe("Share of main bearing 1 (lever rule), x"),
    Variable::output(vr::MAIN_BEARING1_LOAD_Y, "main_bearing1_load_y").si("N").depends_on(FRICTION).describe("Share of main bearing 1, y"),
    Variable::output(vr::MAIN_BEARING2_LOAD_X, "main_bearing2_load_x").si("N").depends_on(FRICTION).describe("Share of main bearing 2, x"),
    Variable::output(vr::MAIN_BEARING2_LOAD_Y, "main_bearing2_load_y").si("N").depends_on(FRICTION).describe("Share of main bearing 2, y"),
    Variable::output(vr::INDICATED_TORQUE, "indicated_torque").si("N.m").depends_on(NONE).describe("Torque of the gas force on the crank"),
    Variable::output(vr::APPLIED_LOAD_TORQUE, "applied_load_torque").si("N.m").depends_on(NONE).describe("Load torque acting (0 in speed_mode 0)"),
    Variable::output(vr::JOURNAL1_X, "journal1_x").unit("m", "um").depends_on(NONE).describe("Main journal 1 centre, main-bearing frame x"),
    Variable::output(vr::JOURNAL1_Y, "journal1_y").unit("m", "um").depends_on(NONE).describe("Main journal 1 centre, y"),
    Variable::output(vr::JOURNAL1_VX, "journal1_vx").unit("m/s", "mm/s").depends_on(NONE).describe("Main journal 1 velocity, x"),
    Variable::output(vr::JOURNAL1_VY, "journal1_vy").unit("m/s", "mm/s").depends_on(NONE).describe("Main journal 1 velocity, y"),
    Variable::output(vr::JOURNAL2_X, "journal2_x").unit("m", "um").depends_on(NONE).describe("Main journal 2 centre, x"),
    Variable::output(vr::JOURNAL2_Y, "journal2_y").unit("m", "um").depends_on(NONE).describe("Main journal 2 centre, y"),
    Variable::output(vr::JOURNAL2_VX, "journal2_vx").unit("m/s", "mm/s").depends_on(NONE).describe("Main journal 2 velocity, x"),
    Variable::output(vr::JOURNAL2_VY, "journal2_vy").unit("m/s", "mm/s").depends_on(NONE).describe("Main journal 2 velocity, y"),
    Variable::output(vr::KINETIC_ENERGY, "kinetic_energy").si("J").depends_on(NONE).describe("Kinetic energy of the crank train"),
    Variable::output(vr::POTENTIAL_ENERGY, "potential_energy").si("J").depends_on(NONE).describe("Potential energy of gravity"),
    Variable::output(vr::EXTERNAL_WORK, "external_work").si("J").depends_on(NONE).describe("Work done since the start by gas, friction, load and bearing forces"),
    // An SSP input takes one connection, so each conjunction of an engine system has its own
    // friction input; each is added to the sum inputs above.
    Variable::input(vr::RING_FRICTION_FORCE, "ring_friction_force", 0.0).si("N").describe("Axial friction force of the ring pack on the piston (+z), added to piston_friction_force"),
    Variable::input(vr::BEARING1_FRICTION_TORQUE, "bearing1_friction_torque", 0.0).si("N.m").describe("Friction torque of main bearing 1 on the crank, in the direction of rotation, added to bearing_friction_torque"),
    Variable::input(vr::BEARING2_FRICTION_TORQUE, "bearing2_friction_torque", 0.0).si("N.m").describe("Friction torque of main bearing 2 on the crank, added to bearing_friction_torque"),
    Variable::input(vr::CRANKPIN_FRICTION_TORQUE, "crankpin_friction_torque", 0.0).si("N.m").describe("Friction torque of the big-end bearing on the crank pin, added to bearing_friction_torque"),
    Variable::output(vr::CRANKPIN_RELATIVE_SPEED, "crankpin_relative_speed").unit("rad/s", "rpm").depends_on(NONE).describe("Crank speed relative to the con-rod (the crank pin's journal speed in the con-rod frame)"),
];

static INFO: ModelInfo = ModelInfo {
    model_identifier: "CrankTrain",
    model_name: "CrankTrain",
    description: "Crank-slider kinematics and dynamics with cylinder gas pressure, bearing loads and floating main journals",
    version: "0.1.0",
    variables: VARIABLES,
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 0.13333333333333333, step_size: 1e-4 },
    documentation: include_str!("../documentation.html"),
    can_interpolate_inputs: false,
};

#[derive(Clone)]
pub struct CrankTrainModel {
    train: CrankTrain,
    state: CrankState,
}

fn feedback(v: &Values) -> Feedback {
    Feedback {
        piston_friction_force: v.real(vr::PISTON_FRICTION_FORCE) + v.real(vr::RING_FRICTION_FORCE),
        bearing_friction_torque: v.real(vr::BEARING_FRICTION_TORQUE)
            + v.real(vr::BEARING1_FRICTION_TORQUE)
            + v.real(vr::BEARING2_FRICTION_TORQUE)
            + v.real(vr::CRANKPIN_FRICTION_TORQUE),
        bearing_force: [
            [v.real(vr::BEARING1_FORCE_X), v.real(vr::BEARING1_FORCE_Y)],
            [v.real(vr::BEARING2_FORCE_X), v.real(vr::BEARING2_FORCE_Y)],
        ],
    }
}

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

impl Model for CrankTrainModel {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new(v: &Values, context: &Context) -> Result<Self, String> {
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
        Ok(CrankTrainModel { train, state })
    }

    fn evaluate(&mut self, v: &mut Values, _time: f64) -> Result<(), ModelError> {
        let o = self.train.outputs(&self.state, &feedback(v));
        let outputs = [
            (vr::CRANK_ANGLE, o.crank_angle),
            (vr::CYCLE_ANGLE, o.cycle_angle),
            (vr::CRANK_SPEED, o.crank_speed),
            (vr::CRANK_ACCELERATION, o.crank_acceleration),
            (vr::PISTON_POSITION, o.piston_position),
            (vr::PISTON_VELOCITY, o.piston_velocity),
            (vr::PISTON_ACCELERATION, o.piston_acceleration),
            (vr::CONROD_ANGLE, o.conrod_angle),
            (vr::CONROD_ANGULAR_VELOCITY, o.conrod_angular_velocity),
            (vr::CYLINDER_PRESSURE, o.cylinder_pressure),
            (vr::GAS_FORCE, o.gas_force),
            (vr::SIDE_FORCE, o.side_force),
            (vr::CONROD_FORCE, o.conrod_force),
            (vr::CRANKPIN_LOAD_X, o.crankpin_load[0]),
            (vr::CRANKPIN_LOAD_Y, o.crankpin_load[1]),
            (vr::CRANKPIN_LOAD_ROD_X, o.crankpin_load_rod[0]),
            (vr::CRANKPIN_LOAD_ROD_Y, o.crankpin_load_rod[1]),
            (vr::MAIN_BEARING_LOAD_X, o.main_bearing_load[0]),
            (vr::MAIN_BEARING_LOAD_Y, o.main_bearing_load[1]),
            (vr::MAIN_BEARING1_LOAD_X, o.main_bearing1_load[0]),
            (vr::MAIN_BEARING1_LOAD_Y, o.main_bearing1_load[1]),
            (vr::MAIN_BEARING2_LOAD_X, o.main_bearing2_load[0]),
            (vr::MAIN_BEARING2_LOAD_Y, o.main_bearing2_load[1]),
            (vr::INDICATED_TORQUE, o.indicated_torque),
            (vr::APPLIED_LOAD_TORQUE, o.load_torque),
            (vr::JOURNAL1_X, o.journal[0][0]),
            (vr::JOURNAL1_Y, o.journal[0][1]),
            (vr::JOURNAL1_VX, o.journal_velocity[0][0]),
            (vr::JOURNAL1_VY, o.journal_velocity[0][1]),
            (vr::JOURNAL2_X, o.journal[1][0]),
            (vr::JOURNAL2_Y, o.journal[1][1]),
            (vr::JOURNAL2_VX, o.journal_velocity[1][0]),
            (vr::JOURNAL2_VY, o.journal_velocity[1][1]),
            (vr::KINETIC_ENERGY, o.kinetic_energy),
            (vr::POTENTIAL_ENERGY, o.potential_energy),
            (vr::EXTERNAL_WORK, o.work),
            (vr::CRANKPIN_RELATIVE_SPEED, o.crank_speed - o.conrod_angular_velocity),
        ];
        for (r, x) in outputs {
            v.set_real(r, x);
        }
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, time: f64, step: f64) -> Result<(), ModelError> {
        self.train.advance(&mut self.state, &feedback(v), step);
        if !self.state.speed.is_finite() || !self.state.angle.is_finite() {
            return Err(ModelError::Error(format!("the crank train diverged at t = {}", time + step)));
        }
        self.evaluate(v, time + step)
    }

    fn state(&self) -> Vec<f64> {
        let s = &self.state;
        let mut out = vec![s.angle, s.speed, s.work];
        out.extend(s.rotor);
        out.extend(s.rotor_rate);
        out
    }

    fn set_state(&mut self, x: &[f64]) -> Result<(), String> {
        if x.len() != 11 {
            return Err(format!("a CrankTrain state has 11 values, got {}", x.len()));
        }
        self.state = CrankState {
            angle: x[0],
            speed: x[1],
            work: x[2],
            rotor: [x[3], x[4], x[5], x[6]],
            rotor_rate: [x[7], x[8], x[9], x[10]],
        };
        Ok(())
    }
}

tribodyn::export_fmu!(CrankTrainModel);
