//! The parameters and ports JournalBearing and JournalBearingOrbit share, and the film they make.

use crate::fmi2::{Values, Variable};
use crate::physics::bearing::frame::bush_reaction;
use crate::physics::bearing::BearingFilm;
use crate::physics::bearing::orbit::{Journal, Orbit};
use crate::physics::bearing::finite::{Cavitation, FiniteBearing, Supply, DEFAULT_N_AXIAL, DEFAULT_N_CIRCUMFERENTIAL};
use crate::physics::film::lubricant::Lubricant;
use crate::physics::bearing::short::{BearingState, ShortBearing};

/// Real value references of the shared parameters: the first ones of both bearing FMUs.
pub mod vr {
    pub const RADIUS: u32 = 0;
    pub const LENGTH: u32 = 1;
    pub const RADIAL_CLEARANCE: u32 = 2;
    pub const VISCOSITY: u32 = 3;
    pub const OIL_TEMPERATURE: u32 = 4;
    pub const VOGEL_MU0: u32 = 5;
    pub const VOGEL_TA: u32 = 6;
    pub const VOGEL_TB: u32 = 7;
    pub const CONTACT_STIFFNESS: u32 = 8;
    pub const FILM_ECCENTRICITY_LIMIT: u32 = 9;
    pub const SUPPLY_PRESSURE: u32 = 10;
    pub const GROOVE_ANGLE: u32 = 11;
    pub const GROOVE_WIDTH: u32 = 12;
    pub const GROOVE_AXIAL_FRACTION: u32 = 13;
    pub const FEED_HOLE_DIAMETER: u32 = 14;
    pub const MAX_FILM_STEP: u32 = 15;
    /// The next free Real value reference.
    pub const NEXT: u32 = 16;
}

/// Real value references of JournalBearingOrbit's own parameters, after the shared ones.
pub mod orbit_vr {
    use super::vr::NEXT;
    pub const JOURNAL_MASS: u32 = NEXT;
    pub const INITIAL_X: u32 = NEXT + 1;
    pub const INITIAL_Y: u32 = NEXT + 2;
    pub const MAX_STEP: u32 = NEXT + 3;
}

/// Integer value references of the shared parameters.
pub mod ivr {
    pub const MODEL: u32 = 0;
    pub const N_CIRCUMFERENTIAL: u32 = 1;
    pub const N_AXIAL: u32 = 2;
    pub const SUPPLY: u32 = 3;
    pub const RHEOLOGY: u32 = 4;
}

const SAE_20W50: Lubricant = Lubricant::sae_20w50();

pub const PARAMETERS: [Variable; 21] = [
    Variable::parameter(vr::RADIUS, "radius", 0.025).unit("m", "mm").min(0.0).describe("Journal radius R"),
    Variable::parameter(vr::LENGTH, "length", 0.02).unit("m", "mm").min(0.0).describe("Bearing length L (axial width)"),
    Variable::parameter(vr::RADIAL_CLEARANCE, "radial_clearance", 25e-6).unit("m", "um").min(0.0).describe("Radial clearance c"),
    Variable::parameter(vr::VISCOSITY, "viscosity", 0.01).unit("Pa.s", "mPa.s").min(0.0).describe("Dynamic viscosity of the oil at its temperature (rheology 0)"),
    Variable::parameter(vr::OIL_TEMPERATURE, "oil_temperature", 363.15).unit("K", "degC").min(0.0).describe("Oil temperature, for the viscosity of rheology 1 and 2"),
    Variable::parameter(vr::VOGEL_MU0, "vogel_mu0", SAE_20W50.vogel_mu0).unit("Pa.s", "mPa.s").min(0.0).describe("Vogel mu0 of mu = mu0 exp(Ta/(T[degC] + Tb)) (rheology 2)"),
    Variable::parameter(vr::VOGEL_TA, "vogel_ta", SAE_20W50.vogel_ta).si("K").min(0.0).describe("Vogel Ta (rheology 2)"),
    Variable::parameter(vr::VOGEL_TB, "vogel_tb", SAE_20W50.vogel_tb_celsius).si("K").describe("Vogel Tb, added to the temperature in degC (rheology 2)"),
    Variable::parameter(vr::CONTACT_STIFFNESS, "contact_stiffness", 1e9).unit("N/m", "kN/m").min(0.0).describe("Radial stiffness of journal-bush solid contact past eccentricity ratio 1"),
    Variable::parameter(vr::FILM_ECCENTRICITY_LIMIT, "film_eccentricity_limit", 0.999).si("1").min(0.0).max(1.0).describe("Eccentricity ratio beyond which the film force is held at its value there (0 < limit < 1)"),
    Variable::parameter(vr::SUPPLY_PRESSURE, "supply_pressure", 0.0).unit("Pa", "bar").min(0.0).describe("Gauge pressure of the oil feed (models 1 and 2, supply 1 or 2)"),
    Variable::parameter(vr::GROOVE_ANGLE, "groove_angle", std::f64::consts::PI).unit("rad", "deg").describe("Angle of the axial groove or feed hole in the bush frame, from x towards y"),
    Variable::parameter(vr::GROOVE_WIDTH, "groove_width", 0.0).unit("rad", "deg").min(0.0).describe("Angular width of the axial groove (0: one grid column)"),
    Variable::parameter(vr::GROOVE_AXIAL_FRACTION, "groove_axial_fraction", 1.0).si("1").min(0.0).max(1.0).describe("Share of the bearing length the axial groove spans, centred"),
    Variable::parameter(vr::FEED_HOLE_DIAMETER, "feed_hole_diameter", 0.004).unit("m", "mm").min(0.0).describe("Diameter of the feed hole (supply 2)"),
    Variable::parameter(vr::MAX_FILM_STEP, "max_film_step", 1e-4).si("s").min(1e-9).describe("Largest implicit step of the mass-conserving film content (model 2)"),
    Variable::integer_parameter(ivr::MODEL, "model", 0).min(0.0).max(2.0).describe("Film model: 0 short bearing (Ocvirk, pi-film), 1 finite-length Swift-Stieber, 2 finite-length mass-conserving (JFO)"),
    Variable::integer_parameter(ivr::N_CIRCUMFERENTIAL, "n_circumferential", DEFAULT_N_CIRCUMFERENTIAL as i32).min(8.0).describe("Circumferential grid intervals of the finite models"),
    Variable::integer_parameter(ivr::N_AXIAL, "n_axial", DEFAULT_N_AXIAL as i32).min(2.0).describe("Axial grid intervals of the finite models (even: the mid-plane symmetry is used)"),
    Variable::integer_parameter(ivr::SUPPLY, "supply", 0).min(0.0).max(2.0).describe("Oil feed of the finite models: 0 none (ambient ends only), 1 axial groove, 2 feed hole"),
    Variable::integer_parameter(ivr::RHEOLOGY, "rheology", 0).min(0.0).max(2.0).describe("Viscosity: 0 the viscosity parameter, 1 SAE 20W50 (Vogel) at oil_temperature, 2 Vogel with vogel_mu0/ta/tb"),
];

/// The 18 bearing output ports, consecutive from `base`, in `BearingState::PORTS` order.
pub const fn ports(base: u32) -> [Variable; 18] {
    const DESCRIPTIONS: [(&str, &str); 18] = [
        ("N", "Film (and contact) force on the journal, x"),
        ("N", "Film (and contact) force on the journal, y"),
        ("N.m", "Viscous torque on the journal about its axis"),
        ("1", "e/c"),
        ("rad", "Angle from the load line to the line of centres, in the direction of rotation"),
        ("m", "c - e, not below 0"),
        ("Pa", "Peak film pressure"),
        ("W", "Power dissipated in the film (shear of both surfaces and squeeze)"),
        ("1", "Friction torque / (R x film force)"),
        ("m3/s", "Oil flow out of both ends of the bearing"),
        ("N/m", "-dFx/dx"),
        ("N/m", "-dFx/dy"),
        ("N/m", "-dFy/dx"),
        ("N/m", "-dFy/dy"),
        ("N.s/m", "-dFx/dvx"),
        ("N.s/m", "-dFx/dvy"),
        ("N.s/m", "-dFy/dvx"),
        ("N.s/m", "-dFy/dvy"),
    ];
    let mut out = [Variable::output(0, ""); 18];
    let mut k = 0;
    while k < 18 {
        let (unit, description) = DESCRIPTIONS[k];
        let v = Variable::output(base + k as u32, BearingState::PORTS[k]).si(unit).describe(description);
        out[k] = match k {
            4 => v.unit("rad", "deg"),
            5 => v.unit("m", "um"),
            6 => v.unit("Pa", "MPa"),
            _ => v,
        };
        k += 1;
    }
    out
}

pub fn write_ports(values: &mut Values, base: u32, s: &BearingState) {
    for (k, x) in s.port_values().into_iter().enumerate() {
        values.set_real(base + k as u32, x);
    }
}

/// The 3 reactions on the bush, consecutive from `base`: `bush_force_x`, `bush_force_y`,
/// `bush_torque` (physics::bearing::frame, (3)).
pub const fn reactions(base: u32) -> [Variable; 3] {
    [
        Variable::output(base, "bush_force_x").si("N").describe("Film (and contact) force on the bush, x: -force_x (Newton's third law)"),
        Variable::output(base + 1, "bush_force_y").si("N").describe("Film (and contact) force on the bush, y: -force_y"),
        Variable::output(base + 2, "bush_torque").si("N.m").describe("Film torque on the bush about the bush centre: -(friction_torque + e x F), e the journal centre minus the bush centre, F = (force_x, force_y)"),
    ]
}

/// The reactions on the bush from the journal's force and torque in `s`, `e` = journal centre −
/// bush centre in the frame of the force; both bearing FMUs write them so.
pub fn write_reactions(values: &mut Values, base: u32, s: &BearingState, e: [f64; 2]) {
    let r = bush_reaction(s, e);
    for (k, x) in [r.force[0], r.force[1], r.torque].into_iter().enumerate() {
        values.set_real(base + k as u32, x);
    }
}

/// The film's range of validity (issue 20): past `film_eccentricity_limit` the film force is
/// held and the contact spring carries the journal, which the film model does not describe.
/// `base` is the value reference of the FMU's first bearing port.
pub fn validity(values: &Values, base: u32) -> Option<String> {
    let port = BearingState::PORTS.iter().position(|&p| p == "eccentricity_ratio").expect("a bearing port") as u32;
    let eccentricity = values.real(base + port);
    let limit = values.real(vr::FILM_ECCENTRICITY_LIMIT);
    (eccentricity > limit).then(|| {
        format!("eccentricity_ratio = {eccentricity:.4} is past film_eccentricity_limit = {limit} (at or past contact: the contact spring carries the journal, not the film)")
    })
}

/// The oil viscosity the parameters choose.
pub fn viscosity(v: &Values) -> Result<f64, String> {
    let t = v.real(vr::OIL_TEMPERATURE);
    let oil = match v.integer(ivr::RHEOLOGY) {
        0 => return Ok(v.real(vr::VISCOSITY)),
        1 => Lubricant::sae_20w50(),
        _ => Lubricant { vogel_mu0: v.real(vr::VOGEL_MU0), vogel_ta: v.real(vr::VOGEL_TA), vogel_tb_celsius: v.real(vr::VOGEL_TB), ..Lubricant::sae_20w50() },
    };
    oil.validate()?;
    oil.check_temperature(t).map_err(|e| format!("oil_temperature: {e}"))?;
    Ok(oil.viscosity_at_temperature(t))
}

/// The film the parameters choose.
pub fn film(v: &Values) -> Result<BearingFilm, String> {
    let mu = viscosity(v)?;
    let (r, l, c) = (v.real(vr::RADIUS), v.real(vr::LENGTH), v.real(vr::RADIAL_CLEARANCE));
    let (kc, limit) = (v.real(vr::CONTACT_STIFFNESS), v.real(vr::FILM_ECCENTRICITY_LIMIT));
    let model = match v.integer(ivr::MODEL) {
        0 => return Ok(BearingFilm::Short(ShortBearing::new(r, l, c, mu, kc, limit)?)),
        1 => Cavitation::SwiftStieber,
        _ => Cavitation::MassConserving,
    };
    let angle = v.real(vr::GROOVE_ANGLE);
    let supply = match v.integer(ivr::SUPPLY) {
        0 => Supply::None,
        1 => Supply::AxialGroove { angle, width: v.real(vr::GROOVE_WIDTH), axial_fraction: v.real(vr::GROOVE_AXIAL_FRACTION) },
        _ => Supply::FeedHole { angle, diameter: v.real(vr::FEED_HOLE_DIAMETER) },
    };
    let grid = |ivr: u32, name: &str| -> Result<usize, String> {
        usize::try_from(v.integer(ivr)).map_err(|_| format!("{name} must be positive"))
    };
    let bearing = FiniteBearing::new(
        r,
        l,
        c,
        mu,
        model,
        grid(ivr::N_CIRCUMFERENTIAL, "n_circumferential")?,
        grid(ivr::N_AXIAL, "n_axial")?,
        v.real(vr::SUPPLY_PRESSURE),
        supply,
        kc,
        limit,
    )?;
    Ok(BearingFilm::Finite(Box::new(bearing)))
}

/// The largest implicit step of the mass-conserving film content.
pub fn max_film_step(v: &Values) -> Result<f64, String> {
    let h = v.real(vr::MAX_FILM_STEP);
    if h > 0.0 && h.is_finite() {
        Ok(h)
    } else {
        Err(format!("max_film_step must be positive, got {h}"))
    }
}

/// JournalBearingOrbit's own parameters, after `PARAMETERS`.
pub const ORBIT_PARAMETERS: [Variable; 4] = [
    Variable::parameter(orbit_vr::JOURNAL_MASS, "journal_mass", 0.0).unit("kg", "g").min(0.0).describe("Mass of the journal; 0 for the quasi-static (mobility) solution"),
    Variable::parameter(orbit_vr::INITIAL_X, "initial_x", 0.0).unit("m", "um").describe("Journal centre x at the start"),
    Variable::parameter(orbit_vr::INITIAL_Y, "initial_y", 0.0).unit("m", "um").describe("Journal centre y at the start"),
    Variable::parameter(orbit_vr::MAX_STEP, "max_step", 2e-5).si("s").min(1e-9).describe("Largest internal integration step of the orbit"),
];

/// The orbit integrator and the journal at rest at its initial position.
pub fn orbit(v: &Values) -> Result<(Orbit, Journal), String> {
    let orbit = Orbit { mass: v.real(orbit_vr::JOURNAL_MASS), clearance: v.real(vr::RADIAL_CLEARANCE), max_step: v.real(orbit_vr::MAX_STEP) };
    orbit.validate()?;
    Ok((orbit, Journal { position: [v.real(orbit_vr::INITIAL_X), v.real(orbit_vr::INITIAL_Y)], velocity: [0.0; 2] }))
}
