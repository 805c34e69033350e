//! The PistonSkirt FMU: the piston's secondary motion (src/physics/piston_dynamics.rs) on the
//! skirt–liner film (src/physics/skirt_film.rs), driven by the primary kinematics and the gas
//! pressure. Ports as in DESIGN.md; the defaults are the Honda CRF450R skirt (values the paper
//! does not give are assumed, see fmu/systems/*_piston_skirt.ssv).

use tribodyn::fmi2::variables::concat;
use tribodyn::fmi2::{Context, DefaultExperiment, Model, ModelError, ModelInfo, Values, Variable};
use tribodyn::physics::piston_dynamics::{Integration, Liner, Piston, Primary, SecondaryMotion, SecondaryOutputs, SecondaryState};
use tribodyn::physics::skirt::SkirtLoads;
use tribodyn::physics::skirt_film::SkirtFilm;

pub mod film;

/// Real value references: the piston and integration parameters, the film's, then the ports.
#[allow(dead_code)]
pub mod vr {
    pub const BORE: u32 = 0;
    pub const SKIRT_LENGTH: u32 = 1;
    pub const PIN_TO_SKIRT_TOP: u32 = 2;
    pub const PIN_OFFSET: u32 = 3;
    pub const COG_OFFSET: u32 = 4;
    pub const COG_ABOVE_PIN: u32 = 5;
    pub const PISTON_MASS: u32 = 6;
    pub const PIN_MASS: u32 = 7;
    pub const PISTON_INERTIA: u32 = 8;
    pub const GRAVITY: u32 = 9;
    pub const CRANKCASE_PRESSURE: u32 = 10;
    pub const LINER_TEMPERATURE: u32 = 11;
    pub const LINER_MASS: u32 = 12;
    pub const LINER_STIFFNESS: u32 = 13;
    pub const LINER_DAMPING: u32 = 14;
    pub const INITIAL_ECCENTRICITY_TOP: u32 = 15;
    pub const INITIAL_ECCENTRICITY_BOTTOM: u32 = 16;
    pub const TOLERANCE: u32 = 17;
    pub const MAX_STEP: u32 = 18;
    pub const MIN_STEP: u32 = 19;
    /// The film's Real parameters from here (film::vr), then the ports.
    pub const FILM: u32 = 20;
    pub const FIRST_PORT: u32 = FILM + super::film::N_REAL;
    // inputs
    pub const PISTON_POSITION: u32 = FIRST_PORT + 0;
    pub const PISTON_VELOCITY: u32 = FIRST_PORT + 1;
    pub const PISTON_ACCELERATION: u32 = FIRST_PORT + 2;
    pub const CONROD_ANGLE: u32 = FIRST_PORT + 3;
    pub const CYLINDER_PRESSURE: u32 = FIRST_PORT + 4;
    pub const LINER_DISPLACEMENT: u32 = FIRST_PORT + 5;
    pub const LINER_VELOCITY: u32 = FIRST_PORT + 6;
    // outputs
    pub const FRICTION_FORCE: u32 = FIRST_PORT + 7;
    pub const ECCENTRICITY_TOP: u32 = FIRST_PORT + 8;
    pub const ECCENTRICITY_BOTTOM: u32 = FIRST_PORT + 9;
    pub const TILT_ANGLE: u32 = FIRST_PORT + 10;
    pub const LATERAL_VELOCITY: u32 = FIRST_PORT + 11;
    pub const NORMAL_FORCE_THRUST: u32 = FIRST_PORT + 12;
    pub const NORMAL_FORCE_ANTITHRUST: u32 = FIRST_PORT + 13;
    pub const ASPERITY_FORCE: u32 = FIRST_PORT + 14;
    pub const MIN_FILM_THRUST: u32 = FIRST_PORT + 15;
    pub const MIN_FILM_ANTITHRUST: u32 = FIRST_PORT + 16;
    pub const MAX_PRESSURE: u32 = FIRST_PORT + 17;
    pub const POWER_LOSS: u32 = FIRST_PORT + 18;
    pub const SLAP_ENERGY: u32 = FIRST_PORT + 19;
    pub const LINER_FORCE: u32 = FIRST_PORT + 20;
    pub const SIDE_FORCE: u32 = FIRST_PORT + 21;
    pub const LINER_OWN_DISPLACEMENT: u32 = FIRST_PORT + 22;
}

/// Inputs the outputs follow directly (the film sees the sliding speed, the gas pressure and
/// the liner at once; the con-rod angle and the accelerations act through the motion only).
const DIRECT: &[u32] = &[vr::PISTON_VELOCITY, vr::CYLINDER_PRESSURE, vr::LINER_DISPLACEMENT, vr::LINER_VELOCITY];
/// The side force also follows the con-rod angle and the primary acceleration.
const SIDE: &[u32] = &[vr::PISTON_VELOCITY, vr::PISTON_ACCELERATION, vr::CONROD_ANGLE, vr::CYLINDER_PRESSURE, vr::LINER_DISPLACEMENT, vr::LINER_VELOCITY];

const N_OWN: usize = 20;

const OWN: [Variable; N_OWN] = [
    Variable::parameter(vr::BORE, "bore", 0.096).unit("m", "mm").min(0.0).describe("Cylinder bore (gas force area)"),
    Variable::parameter(vr::SKIRT_LENGTH, "skirt_length", 0.027).unit("m", "mm").min(0.0).describe("Axial length L of the skirt"),
    Variable::parameter(vr::PIN_TO_SKIRT_TOP, "pin_to_skirt_top", 0.013).unit("m", "mm").min(0.0).describe("Distance a from the skirt top down to the gudgeon-pin axis"),
    Variable::parameter(vr::PIN_OFFSET, "pin_offset", 0.0).unit("m", "mm").describe("Gudgeon-pin axis from the piston axis, positive towards the thrust side"),
    Variable::parameter(vr::COG_OFFSET, "cog_offset", 0.0).unit("m", "mm").describe("Piston centre of mass from the piston axis, positive towards the thrust side"),
    Variable::parameter(vr::COG_ABOVE_PIN, "cog_above_pin", 0.002).unit("m", "mm").describe("Height of the piston's centre of mass above the pin axis"),
    Variable::parameter(vr::PISTON_MASS, "piston_mass", 0.3).unit("kg", "g").min(0.0).describe("Piston mass without the pin (rings included)"),
    Variable::parameter(vr::PIN_MASS, "pin_mass", 0.08).unit("kg", "g").min(0.0).describe("Gudgeon-pin mass"),
    Variable::parameter(vr::PISTON_INERTIA, "piston_inertia", 2.4e-4).si("kg.m2").min(0.0).describe("Piston moment of inertia about its centre of mass, axis parallel to the pin"),
    Variable::parameter(vr::GRAVITY, "gravity", 9.81).si("m/s2").min(0.0).describe("Gravity along -z (cylinder vertical); 0 for none"),
    Variable::parameter(vr::CRANKCASE_PRESSURE, "crankcase_pressure", 101325.0).unit("Pa", "bar").min(0.0).describe("Pressure under the piston"),
    Variable::parameter(vr::LINER_TEMPERATURE, "liner_temperature", 383.15).unit("K", "degC").min(0.0).describe("Liner (and oil film) temperature"),
    Variable::parameter(vr::LINER_MASS, "liner_mass", 0.0).unit("kg", "g").min(0.0).describe("Mass of the built-in lateral liner oscillator; 0 for none (the liner moves by the inputs only)"),
    Variable::parameter(vr::LINER_STIFFNESS, "liner_stiffness", 8.0e7).unit("N/m", "kN/m").min(0.0).describe("Lateral stiffness of the built-in liner oscillator"),
    Variable::parameter(vr::LINER_DAMPING, "liner_damping", 100.0).si("N.s/m").min(0.0).describe("Lateral damping of the built-in liner oscillator"),
    Variable::parameter(vr::INITIAL_ECCENTRICITY_TOP, "initial_eccentricity_top", 0.0).unit("m", "um").describe("Skirt top edge from the liner axis at the start (at rest)"),
    Variable::parameter(vr::INITIAL_ECCENTRICITY_BOTTOM, "initial_eccentricity_bottom", 0.0).unit("m", "um").describe("Skirt bottom edge from the liner axis at the start (at rest)"),
    Variable::parameter(vr::TOLERANCE, "tolerance", 1e-8).unit("m", "um").min(0.0).describe("Local error allowed per internal step at the skirt edges (velocity: tolerance/max_step)"),
    Variable::parameter(vr::MAX_STEP, "max_step", 2e-5).si("s").min(0.0).describe("Largest internal step of the secondary motion"),
    Variable::parameter(vr::MIN_STEP, "min_step", 1e-10).si("s").min(0.0).describe("Smallest internal step before the motion is declared unresolvable"),
];

const N_PORTS: usize = 23;

const PORTS: [Variable; N_PORTS] = [
    Variable::input(vr::PISTON_POSITION, "piston_position", 0.1).unit("m", "mm").describe("Height of the gudgeon-pin axis above the crank axis (not used by the present film: it carries no axial liner profile)"),
    Variable::input(vr::PISTON_VELOCITY, "piston_velocity", 0.0).unit("m/s", "mm/s").describe("Piston velocity along the cylinder axis, positive moving up (the film's sliding speed)"),
    Variable::input(vr::PISTON_ACCELERATION, "piston_acceleration", 0.0).si("m/s2").describe("Piston acceleration along the cylinder axis (primary inertia)"),
    Variable::input(vr::CONROD_ANGLE, "conrod_angle", 0.0).unit("rad", "deg").describe("Con-rod angle from the cylinder axis, positive with the small end towards the thrust side"),
    Variable::input(vr::CYLINDER_PRESSURE, "cylinder_pressure", 101325.0).unit("Pa", "bar").describe("Cylinder gas pressure (absolute)"),
    Variable::input(vr::LINER_DISPLACEMENT, "liner_displacement", 0.0).unit("m", "um").describe("Lateral displacement of the liner at the skirt, positive towards the thrust side"),
    Variable::input(vr::LINER_VELOCITY, "liner_velocity", 0.0).unit("m/s", "mm/s").describe("Lateral velocity of the liner at the skirt"),
    Variable::output(vr::FRICTION_FORCE, "friction_force").si("N").depends_on(DIRECT).describe("Skirt friction force on the piston along z (viscous + boundary)"),
    Variable::output(vr::ECCENTRICITY_TOP, "eccentricity_top").unit("m", "um").depends_on(DIRECT).describe("Lateral position of the skirt's top edge relative to the liner axis, + thrust"),
    Variable::output(vr::ECCENTRICITY_BOTTOM, "eccentricity_bottom").unit("m", "um").depends_on(DIRECT).describe("Lateral position of the skirt's bottom edge relative to the liner axis, + thrust"),
    Variable::output(vr::TILT_ANGLE, "tilt_angle").unit("rad", "deg").depends_on(DIRECT).describe("Piston tilt (e_top - e_bottom)/skirt_length, positive with the top towards thrust"),
    Variable::output(vr::LATERAL_VELOCITY, "lateral_velocity").unit("m/s", "mm/s").depends_on(DIRECT).describe("Lateral velocity of the piston axis at the pin, relative to the liner"),
    Variable::output(vr::NORMAL_FORCE_THRUST, "normal_force_thrust").si("N").depends_on(DIRECT).describe("Normal (film + asperity) force on the thrust side, magnitude"),
    Variable::output(vr::NORMAL_FORCE_ANTITHRUST, "normal_force_antithrust").si("N").depends_on(DIRECT).describe("Normal (film + asperity) force on the anti-thrust side, magnitude"),
    Variable::output(vr::ASPERITY_FORCE, "asperity_force").si("N").depends_on(DIRECT).describe("Lateral asperity (Greenwood-Tripp) force on the piston, + thrust"),
    Variable::output(vr::MIN_FILM_THRUST, "min_film_thrust").unit("m", "um").depends_on(DIRECT).describe("Minimum film thickness on the thrust side"),
    Variable::output(vr::MIN_FILM_ANTITHRUST, "min_film_antithrust").unit("m", "um").depends_on(DIRECT).describe("Minimum film thickness on the anti-thrust side"),
    Variable::output(vr::MAX_PRESSURE, "max_pressure").unit("Pa", "MPa").depends_on(DIRECT).describe("Largest film pressure"),
    Variable::output(vr::POWER_LOSS, "power_loss").si("W").depends_on(DIRECT).describe("Power dissipated in the skirt conjunction"),
    Variable::output(vr::SLAP_ENERGY, "slap_energy").si("J").depends_on(DIRECT).describe("Kinetic energy of the secondary motion relative to the liner"),
    Variable::output(vr::LINER_FORCE, "liner_force").si("N").depends_on(DIRECT).describe("Lateral force of the skirt on the liner, + thrust"),
    Variable::output(vr::SIDE_FORCE, "side_force").si("N").depends_on(SIDE).describe("Lateral force of the con-rod on the pin (two-force member), + thrust"),
    Variable::output(vr::LINER_OWN_DISPLACEMENT, "liner_oscillator_displacement").unit("m", "um").depends_on(DIRECT).describe("Displacement of the built-in liner oscillator (liner_mass > 0), + thrust"),
];

static VARIABLES: [Variable; N_OWN + film::N + N_PORTS] =
    concat::<{ N_OWN + film::N }, N_PORTS, { N_OWN + film::N + N_PORTS }>(concat::<N_OWN, { film::N }, { N_OWN + film::N }>(OWN, film::PARAMETERS), PORTS);

static INFO: ModelInfo = ModelInfo {
    model_identifier: "PistonSkirt",
    model_name: "PistonSkirt",
    description: "Piston secondary motion with skirt-liner lubrication: primary kinematics and gas pressure in, friction, side forces and films out",
    version: "0.1.0",
    variables: &VARIABLES,
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 0.02823529411764706, step_size: 2e-5 },
    documentation: include_str!("../documentation.html"),
    can_interpolate_inputs: false,
};

/// The secondary motion the parameters describe.
pub fn motion(v: &Values) -> Result<SecondaryMotion, String> {
    let m = SecondaryMotion {
        piston: Piston {
            skirt_length: v.real(vr::SKIRT_LENGTH),
            pin_to_skirt_top: v.real(vr::PIN_TO_SKIRT_TOP),
            pin_offset: v.real(vr::PIN_OFFSET),
            cog_offset: v.real(vr::COG_OFFSET),
            cog_above_pin: v.real(vr::COG_ABOVE_PIN),
            piston_mass: v.real(vr::PISTON_MASS),
            pin_mass: v.real(vr::PIN_MASS),
            piston_inertia: v.real(vr::PISTON_INERTIA),
            bore: v.real(vr::BORE),
            gravity: v.real(vr::GRAVITY),
        },
        liner: Liner { mass: v.real(vr::LINER_MASS), stiffness: v.real(vr::LINER_STIFFNESS), damping: v.real(vr::LINER_DAMPING) },
        integration: Integration {
            tolerance: v.real(vr::TOLERANCE),
            max_step: v.real(vr::MAX_STEP),
            min_step: v.real(vr::MIN_STEP),
            fixed: false,
        },
    };
    m.validate()?;
    Ok(m)
}

fn primary(v: &Values, crankcase_pressure: f64, liner_temperature: f64) -> Primary {
    Primary {
        piston_velocity: v.real(vr::PISTON_VELOCITY),
        piston_acceleration: v.real(vr::PISTON_ACCELERATION),
        conrod_angle: v.real(vr::CONROD_ANGLE),
        cylinder_pressure: v.real(vr::CYLINDER_PRESSURE),
        crankcase_pressure,
        liner_displacement: v.real(vr::LINER_DISPLACEMENT),
        liner_velocity: v.real(vr::LINER_VELOCITY),
        liner_temperature,
    }
}

#[derive(Clone)]
pub struct PistonSkirt {
    motion: SecondaryMotion,
    /// The film as built: every step starts from it, so that the film's warm start (its last
    /// pressures) carries nothing from one communication step to the next and a step depends
    /// on the FMU state and the inputs only (bit-exact FMU-state round trips).
    built: SkirtFilm,
    film: SkirtFilm,
    state: SecondaryState,
    crankcase_pressure: f64,
    liner_temperature: f64,
}

impl PistonSkirt {
    fn write(&self, v: &mut Values, o: &SecondaryOutputs) {
        let l: &SkirtLoads = &o.loads;
        let outputs = [
            (vr::FRICTION_FORCE, l.friction_force),
            (vr::ECCENTRICITY_TOP, o.eccentricity_top),
            (vr::ECCENTRICITY_BOTTOM, o.eccentricity_bottom),
            (vr::TILT_ANGLE, o.tilt),
            (vr::LATERAL_VELOCITY, o.lateral_velocity),
            (vr::NORMAL_FORCE_THRUST, l.normal_force_thrust),
            (vr::NORMAL_FORCE_ANTITHRUST, l.normal_force_antithrust),
            (vr::ASPERITY_FORCE, l.asperity_force),
            (vr::MIN_FILM_THRUST, l.min_film_thrust),
            (vr::MIN_FILM_ANTITHRUST, l.min_film_antithrust),
            (vr::MAX_PRESSURE, l.max_pressure),
            (vr::POWER_LOSS, l.power_loss),
            (vr::SLAP_ENERGY, o.slap_energy),
            (vr::LINER_FORCE, o.liner_force),
            (vr::SIDE_FORCE, o.side_force),
            (vr::LINER_OWN_DISPLACEMENT, o.liner_displacement),
        ];
        for (r, x) in outputs {
            v.set_real(r, x);
        }
    }

    fn primary(&self, v: &Values) -> Primary {
        primary(v, self.crankcase_pressure, self.liner_temperature)
    }
}

impl Model for PistonSkirt {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new(v: &Values, context: &Context) -> Result<Self, String> {
        let motion = motion(v)?;
        let film = film::build(v, context)?;
        let crankcase_pressure = v.real(vr::CRANKCASE_PRESSURE);
        let liner_temperature = v.real(vr::LINER_TEMPERATURE);
        if !(crankcase_pressure.is_finite() && crankcase_pressure >= 0.0) {
            return Err(format!("crankcase_pressure must be finite and >= 0, got {crankcase_pressure}"));
        }
        if !(liner_temperature.is_finite() && liner_temperature > 0.0) {
            return Err(format!("liner_temperature must be finite and > 0 K, got {liner_temperature}"));
        }
        let state = motion.state_at(v.real(vr::INITIAL_ECCENTRICITY_TOP), v.real(vr::INITIAL_ECCENTRICITY_BOTTOM));
        let mut model = PistonSkirt { motion, built: film.clone(), film, state, crankcase_pressure, liner_temperature };
        // The start position must be one the film accepts (inside the clearance).
        let p = model.primary(v);
        model.motion.outputs(&mut model.film, &model.state, &p, None).map_err(|e| format!("the initial skirt position: {e}"))?;
        Ok(model)
    }

    fn evaluate(&mut self, v: &mut Values, _time: f64) -> Result<(), ModelError> {
        self.film.clone_from(&self.built);
        let p = self.primary(v);
        let o = self.motion.outputs(&mut self.film, &self.state, &p, None)?;
        self.write(v, &o);
        Ok(())
    }

    fn do_step(&mut self, v: &mut Values, time: f64, step: f64) -> Result<(), ModelError> {
        self.film.clone_from(&self.built);
        let p = self.primary(v);
        // A motion the integrator cannot resolve is a step to retry (smaller, or from an
        // earlier state); the state is left where the step began.
        let mut state = self.state;
        let (loads, _) = self
            .motion
            .advance(&mut self.film, &mut state, &p, step)
            .map_err(|e| ModelError::Discard(format!("at t = {time}: {e}")))?;
        self.state = state;
        let o = self.motion.outputs(&mut self.film, &self.state, &p, Some(loads))?;
        self.write(v, &o);
        Ok(())
    }

    /// The piston and liner coordinates, their rates, the proposed next internal step, then
    /// (if the motion has taken a step) the Newton Jacobian's 18 film terms.
    fn state(&self) -> Vec<f64> {
        let s = &self.state;
        let mut x = s.position.to_vec();
        x.extend(s.velocity);
        x.push(s.next_step);
        if let Some(l) = s.linearisation {
            x.extend(l);
        }
        x
    }

    fn set_state(&mut self, x: &[f64]) -> Result<(), String> {
        if x.len() != 7 && x.len() != 25 {
            return Err(format!("a PistonSkirt state has 7 or 25 values, got {}", x.len()));
        }
        if !x.iter().all(|q| q.is_finite()) {
            return Err("a PistonSkirt state must be finite".into());
        }
        let linearisation = (x.len() == 25).then(|| std::array::from_fn(|k| x[7 + k]));
        self.state = SecondaryState { position: [x[0], x[1], x[2]], velocity: [x[3], x[4], x[5]], next_step: x[6], linearisation };
        Ok(())
    }
}

tribodyn::export_fmu!(PistonSkirt);
