//! The CrankTrain FMU: crank–slider kinematics and dynamics, cylinder gas pressure, the loads on
//! the crank pin and the main bearings, and optionally the crankshaft floating on its mains.
//! Ports as in DESIGN.md; the parameters (src/fmus/crank_train.rs) default to the Ricardo E6
//! (values the paper does not give are assumed, see fmu/systems/).

use tribodyn::fmi2::variables::concat;
use tribodyn::fmi2::{Context, DefaultExperiment, Model, ModelError, ModelInfo, Values, Variable};
use tribodyn::fmus::crank_train::{self as parameters, ivr, PARAMETERS};
use tribodyn::physics::crank::train::{CrankState, CrankTrain, Feedback, MAX_FILM_STEPS};

/// Real value references: the parameters' (shared), then the ports in table order.
pub mod vr {
    pub use tribodyn::fmus::crank_train::vr::*;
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
    /// `bearing<n>_stiffness_xx` … `_yy`, then `bearing<n>_damping_xx` … `_yy`, n = 1, 2: 81 … 96.
    pub const BEARING_LINEARISATION: u32 = 81;
    /// `bearing<n>_evaluated_x`, `_y`, `_vx`, `_vy`, n = 1, 2: 97 … 104.
    pub const BEARING_EVALUATED: u32 = 97;
    pub const CRANKPIN_LOAD_ROD_RATE_X: u32 = 105;
    pub const CRANKPIN_LOAD_ROD_RATE_Y: u32 = 106;
    pub const OUTPUT_TIME: u32 = 107;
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

/// A main bearing's film coefficient as an input: with them the crank train continues the
/// bearing force over a step by the film's linearisation instead of holding it.
const fn bearing_coefficient(k: u32, name: &'static str, unit: &'static str) -> Variable {
    Variable::input(vr::BEARING_LINEARISATION + k, name, 0.0)
        .si(unit)
        .describe("Main-bearing film coefficient (K = -dF/dx, C = -dF/dv, bearing frame) at the fed-back force; 0 holds the force over the step")
}

/// Where a main bearing's fed-back force and coefficients were evaluated (its `evaluated_*`).
const fn bearing_evaluated(k: u32, name: &'static str, unit: &'static str, display: &'static str) -> Variable {
    Variable::input(vr::BEARING_EVALUATED + k, name, 0.0)
        .unit(unit, display)
        .describe("Main-journal motion at which the bearing's fed-back force and coefficients hold, main-bearing frame (bearing_evaluation_point 1)")
}

const PORTS: [Variable; 74] = [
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
    bearing_coefficient(0, "bearing1_stiffness_xx", "N/m"),
    bearing_coefficient(1, "bearing1_stiffness_xy", "N/m"),
    bearing_coefficient(2, "bearing1_stiffness_yx", "N/m"),
    bearing_coefficient(3, "bearing1_stiffness_yy", "N/m"),
    bearing_coefficient(4, "bearing1_damping_xx", "N.s/m"),
    bearing_coefficient(5, "bearing1_damping_xy", "N.s/m"),
    bearing_coefficient(6, "bearing1_damping_yx", "N.s/m"),
    bearing_coefficient(7, "bearing1_damping_yy", "N.s/m"),
    bearing_coefficient(8, "bearing2_stiffness_xx", "N/m"),
    bearing_coefficient(9, "bearing2_stiffness_xy", "N/m"),
    bearing_coefficient(10, "bearing2_stiffness_yx", "N/m"),
    bearing_coefficient(11, "bearing2_stiffness_yy", "N/m"),
    bearing_coefficient(12, "bearing2_damping_xx", "N.s/m"),
    bearing_coefficient(13, "bearing2_damping_xy", "N.s/m"),
    bearing_coefficient(14, "bearing2_damping_yx", "N.s/m"),
    bearing_coefficient(15, "bearing2_damping_yy", "N.s/m"),
    Variable::output(vr::CRANKPIN_RELATIVE_SPEED, "crankpin_relative_speed").unit("rad/s", "rpm").depends_on(NONE).describe("Crank speed relative to the con-rod (the crank pin's journal speed in the con-rod frame)"),
    // From where the crank train continues the bearing forces by their K and C over a step.
    bearing_evaluated(0, "bearing1_evaluated_x", "m", "um"),
    bearing_evaluated(1, "bearing1_evaluated_y", "m", "um"),
    bearing_evaluated(2, "bearing1_evaluated_vx", "m/s", "mm/s"),
    bearing_evaluated(3, "bearing1_evaluated_vy", "m/s", "mm/s"),
    bearing_evaluated(4, "bearing2_evaluated_x", "m", "um"),
    bearing_evaluated(5, "bearing2_evaluated_y", "m", "um"),
    bearing_evaluated(6, "bearing2_evaluated_vx", "m/s", "mm/s"),
    bearing_evaluated(7, "bearing2_evaluated_vy", "m/s", "mm/s"),
    // With which a load-driven big end continues the crank-pin load over its step.
    Variable::output(vr::CRANKPIN_LOAD_ROD_RATE_X, "crankpin_load_rod_rate_x").si("N/s").depends_on(FRICTION).describe("d(crankpin_load_rod_x)/dt along the motion, the inputs held"),
    Variable::output(vr::CRANKPIN_LOAD_ROD_RATE_Y, "crankpin_load_rod_rate_y").si("N/s").depends_on(FRICTION).describe("d(crankpin_load_rod_y)/dt along the motion, the inputs held"),
    Variable::output(vr::OUTPUT_TIME, "output_time").si("s").depends_on(NONE).describe("The time at which the outputs hold, for a receiver that continues an output by its rate (connect to the big end's load_time)"),
];

static VARIABLES: [Variable; 114] = concat::<40, 74, 114>(PARAMETERS, PORTS);

static INFO: ModelInfo = ModelInfo {
    model_identifier: "CrankTrain",
    model_name: "CrankTrain",
    description: "Crank-slider kinematics and dynamics with cylinder gas pressure, bearing loads and floating main journals",
    version: "0.3.0",
    variables: &VARIABLES,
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
        bearing_stiffness: std::array::from_fn(|i| std::array::from_fn(|j| v.real(vr::BEARING_LINEARISATION + 8 * i as u32 + j as u32))),
        bearing_damping: std::array::from_fn(|i| std::array::from_fn(|j| v.real(vr::BEARING_LINEARISATION + 8 * i as u32 + 4 + j as u32))),
        bearing_reference: (v.integer(ivr::BEARING_EVALUATION_POINT) == 1).then(|| {
            let at = |i: u32| v.real(vr::BEARING_EVALUATED + i);
            [([at(0), at(1)], [at(2), at(3)]), ([at(4), at(5)], [at(6), at(7)])]
        }),
    }
}

impl Model for CrankTrainModel {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new(v: &Values, context: &Context) -> Result<Self, String> {
        let (train, state) = parameters::crank_train(v, context)?;
        Ok(CrankTrainModel { train, state })
    }

    fn evaluate(&mut self, v: &mut Values, time: f64) -> Result<(), ModelError> {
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
            (vr::CRANKPIN_LOAD_ROD_RATE_X, o.crankpin_load_rod_rate[0]),
            (vr::CRANKPIN_LOAD_ROD_RATE_Y, o.crankpin_load_rod_rate[1]),
            (vr::OUTPUT_TIME, time),
        ];
        for (r, x) in outputs {
            v.set_real(r, x);
        }
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, time: f64, step: f64) -> Result<(), ModelError> {
        let f = feedback(v);
        self.train.check_rotation_steps(&self.state, step).map_err(|e| ModelError::Discard(format!("at t = {time}: {e}")))?;
        if self.train.film_steps(&f, step) >= MAX_FILM_STEPS {
            return Err(ModelError::Discard(format!(
                "at t = {time}: the main-bearing coefficients (stiffness/damping inputs) need {MAX_FILM_STEPS} or more internal steps over a step of {step} s; take a shorter step"
            )));
        }
        self.train.advance(&mut self.state, &f, step);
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
