//! The film's temperature from its own friction: the effective-temperature heat balance of a
//! journal bearing (the method of Raimondi and Boyd's charts, as Khonsari and Booser's Applied
//! Tribology sets it out), for every film model of [`BearingFilm`].
//!
//! The power the film dissipates, P, leaves partly by conduction into journal and bush (the
//! share α, 0 adiabatic) and the rest with the oil that flows through, which enters at the supply
//! temperature T_s and leaves at T_out:
//!   (1)  (1 − α) P = ρ c_p Q (T_out − T_s),   Q = max(Q_side, 0) + Q_supply,
//! Q_side the film's side flow (oil drawn in at the ends carries no heat out) and Q_supply the
//! supply's flow beside it. The film sits at the mean of inlet and outlet,
//!   (2)  T_f = (T_s + T_out) / 2,
//! and its viscosity is the rheology's there,
//!   (3)  µ = µ(T_f).
//! With (1) and (2), T_f is the root of
//!   (4)  g(T) = (1 − α) P(µ(T)) − 2 ρ c_p Q(µ(T)) (T − T_s).
//! g(T_s) = (1 − α) P ≥ 0; at the rise of the film at µ(T_s), T_1 = T_s + (1 − α) P_s / (2 ρ c_p Q_s),
//! g ≤ 0 because P falls as µ falls (and Q does not fall): the root is bracketed and, g falling,
//! unique. It is found by Illinois false position at every evaluation rather than carried as a
//! state, as the method is stated: for a steady load and speed this is its steady state. The
//! film's own heat capacity turns over in V/Q, its volume 2πRLc over its flow (66 ms for the
//! default bearing at ε = 0.5 and 1800 rpm; the oil's circumferential transit, 4π/ω, is as long)
//! — the length of a four-stroke cycle, not far below it. Under a cyclic load the temperature
//! here therefore follows the instantaneous power, and its swing over a cycle is an upper bound
//! of the film's; the walls' heat capacity, not modelled, damps it further.
//!
//! The stiffness and damping returned are the film's at the solved T_f held fixed (the film's
//! own Jacobian at µ(T_f)), not the total derivative through T_f: the force returned is exactly
//! the film's at µ(T_f), and its change with position at fixed temperature is what they describe.

use super::finite::Cavitation;
use super::short::{BearingState, JournalKinematics};
use super::BearingFilm;
use crate::physics::film::lubricant::Lubricant;

/// Oil density of the SAE 20W50 set (kg/m³, at 20 °C; DESIGN.md), the default of `oil_density`.
pub const DEFAULT_OIL_DENSITY: f64 = 860.0;
/// ASSUMED: specific heat of a mineral engine oil near 100 °C, J/(kg·K) (typical values are
/// 1.9–2.2 kJ/(kg·K); no bundled source gives one).
pub const DEFAULT_OIL_SPECIFIC_HEAT: f64 = 2000.0;

/// Bracket width (K) at which the root of (4) is taken.
const TOLERANCE: f64 = 1e-8;
/// Illinois iterations before the best point of the bracket is taken.
const MAX_ITERATIONS: usize = 100;

/// The effective-temperature heat balance (1)–(3).
#[derive(Clone, Debug, PartialEq)]
pub struct EffectiveTemperature {
    /// The viscosity–temperature law µ(T).
    pub lubricant: Lubricant,
    /// T_s (K).
    pub supply_temperature: f64,
    /// Q_supply (m³/s), beside the side flow.
    pub supply_flow: f64,
    /// α in [0, 1]: the share of P conducted into journal and bush (0 adiabatic).
    pub conduction_share: f64,
    /// ρ (kg/m³).
    pub density: f64,
    /// c_p (J/(kg·K)).
    pub specific_heat: f64,
}

/// The temperatures and heat of one evaluation (K, W).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FilmTemperatures {
    /// T_f, the mean (effective) film temperature.
    pub film_temperature: f64,
    /// The hottest film temperature: the outlet for the effective-temperature model.
    pub max_film_temperature: f64,
    pub outlet_temperature: f64,
    /// (1 − α) P, the heat the oil carries away.
    pub heat_to_oil: f64,
}

impl FilmTemperatures {
    /// The output ports, in the order of [`FilmTemperatures::values`] (DESIGN.md).
    pub const PORTS: [&'static str; 4] = ["film_temperature", "max_film_temperature", "outlet_temperature", "heat_to_oil"];

    /// An isothermal film at `t`: no heat carried.
    pub fn isothermal(t: f64) -> Self {
        FilmTemperatures { film_temperature: t, max_film_temperature: t, outlet_temperature: t, heat_to_oil: 0.0 }
    }

    pub fn values(&self) -> [f64; 4] {
        [self.film_temperature, self.max_film_temperature, self.outlet_temperature, self.heat_to_oil]
    }
}

impl EffectiveTemperature {
    /// Validates: T_s finite, > 0 and in the lubricant's range; Q_supply finite and ≥ 0; α in
    /// [0, 1]; ρ, c_p finite and > 0.
    pub fn new(lubricant: Lubricant, supply_temperature: f64, supply_flow: f64, conduction_share: f64, density: f64, specific_heat: f64) -> Result<Self, String> {
        let t = EffectiveTemperature { lubricant, supply_temperature, supply_flow, conduction_share, density, specific_heat };
        lubricant.validate()?;
        if !(supply_temperature.is_finite() && supply_temperature > 0.0) {
            return Err(format!("supply_temperature must be finite and > 0 K, got {supply_temperature}"));
        }
        lubricant.check_temperature(supply_temperature).map_err(|e| format!("supply_temperature: {e}"))?;
        if !(supply_flow.is_finite() && supply_flow >= 0.0) {
            return Err(format!("supply_flow must be finite and >= 0 m3/s, got {supply_flow}"));
        }
        if !(conduction_share.is_finite() && (0.0..=1.0).contains(&conduction_share)) {
            return Err(format!("conduction_share must be in [0, 1] (0 adiabatic), got {conduction_share}"));
        }
        for (name, x) in [("oil_density", density), ("oil_specific_heat", specific_heat)] {
            if !(x.is_finite() && x > 0.0) {
                return Err(format!("{name} must be finite and > 0, got {x}"));
            }
        }
        Ok(t)
    }

    /// Q of (1): the side flow where it leaves the film, and the supply's flow.
    pub fn carrying_flow(&self, side_flow: f64) -> f64 {
        side_flow.max(0.0) + self.supply_flow
    }

    /// (1 − α) P of (1).
    pub fn heat_to_oil(&self, power_loss: f64) -> f64 {
        (1.0 - self.conduction_share) * power_loss
    }

    /// The temperatures of a film state evaluated at T_f: the outlet from (1) with its P and Q.
    pub fn temperatures(&self, film_temperature: f64, s: &BearingState) -> Result<FilmTemperatures, String> {
        let heat = self.heat_to_oil(s.power_loss);
        let outlet = self.supply_temperature + self.rise(heat, s.side_flow)?;
        Ok(FilmTemperatures { film_temperature, max_film_temperature: outlet, outlet_temperature: outlet, heat_to_oil: heat })
    }

    /// T_out − T_s of (1) for this heat and side flow.
    fn rise(&self, heat: f64, side_flow: f64) -> Result<f64, String> {
        if heat == 0.0 {
            return Ok(0.0);
        }
        let q = self.carrying_flow(side_flow);
        if !(q > 0.0) {
            return Err(format!(
                "thermal_model 1: no oil flow carries the film's heat {heat:.4e} W away (side_flow = {side_flow:.3e} m3/s, supply_flow = {} m3/s): give supply_flow > 0 or conduction_share = 1",
                self.supply_flow
            ));
        }
        Ok(heat / (self.density * self.specific_heat * q))
    }

    /// The viscosity at T, in the lubricant's range.
    pub fn viscosity(&self, t: f64) -> Result<f64, String> {
        self.lubricant.check_temperature(t).map_err(|e| format!("film temperature: {e}"))?;
        Ok(self.lubricant.viscosity_at_temperature(t))
    }

    /// The root T_f of (4); `film(µ)` is the film's (P, Q_side) at viscosity µ. Illinois false
    /// position on the bracket [T_s, T_1] of the module notes (widened should g(T_1) > 0, which
    /// a Q that falls with temperature could make).
    pub fn solve(&self, film: &mut dyn FnMut(f64) -> Result<(f64, f64), String>) -> Result<f64, String> {
        let ts = self.supply_temperature;
        let rho_cp = self.density * self.specific_heat;
        let (p, side) = film(self.viscosity(ts)?)?;
        let heat = self.heat_to_oil(p);
        if !(heat > 0.0) {
            // No heat into the oil (no speed, or all of it conducted): the film is at T_s.
            return Ok(ts);
        }
        // g(T_s) = (1 − α) P_s; T_1 = T_s + (T_out − T_s)/2 at µ(T_s), by (1) and (2).
        let (mut lo, mut g_lo) = (ts, heat);
        let mut hi = ts + 0.5 * self.rise(heat, side)?;
        let mut g = |t: f64| -> Result<f64, String> {
            let (p, side) = film(self.viscosity(t)?)?;
            Ok(self.heat_to_oil(p) - 2.0 * rho_cp * self.carrying_flow(side) * (t - ts))
        };
        let mut g_hi = g(hi)?;
        for _ in 0..60 {
            if g_hi <= 0.0 {
                break;
            }
            (lo, g_lo) = (hi, g_hi);
            hi = ts + 2.0 * (hi - ts);
            g_hi = g(hi)?;
        }
        if g_hi > 0.0 {
            return Err(format!("thermal_model 1: no film temperature balances the heat (g = {g_hi:.3e} W at {hi:.2} K)"));
        }
        let mut side = 0;
        let mut best = if g_lo.abs() < g_hi.abs() { lo } else { hi };
        for _ in 0..MAX_ITERATIONS {
            if hi - lo <= TOLERANCE || g_hi == 0.0 {
                break;
            }
            let t = ((lo * g_hi - hi * g_lo) / (g_hi - g_lo)).clamp(lo, hi);
            let g_t = g(t)?;
            let moved = (t - best).abs();
            best = t;
            // g below the film solve's own noise, or the estimate settled.
            if g_t.abs() <= 1e-13 * heat || moved <= 0.1 * TOLERANCE {
                break;
            }
            // Illinois: halve the kept end's value when the same end is kept twice.
            if g_t < 0.0 {
                (hi, g_hi) = (t, g_t);
                if side == -1 {
                    g_lo *= 0.5;
                }
                side = -1;
            } else {
                (lo, g_lo) = (t, g_t);
                if side == 1 {
                    g_hi *= 0.5;
                }
                side = 1;
            }
            if (hi - lo) <= TOLERANCE {
                break;
            }
        }
        Ok(best)
    }
}

/// How one film evaluation is run.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Run {
    /// Quasi-static (Swift–Stieber, the short bearing, the steady mass-conserving film).
    Quasi,
    /// A transient step of the mass-conserving film content over dt, kept.
    Step(f64),
    /// The quasi-static film stored as the mass-conserving content.
    Initialise,
}

/// A bearing film with its heat balance: isothermal (`thermal` None, the film as it is) or at
/// the effective temperature of (1)–(3), solved at every evaluation.
#[derive(Clone, Debug)]
pub struct ThermalBearing {
    pub film: BearingFilm,
    pub thermal: Option<EffectiveTemperature>,
    /// The temperature an isothermal film reports (its oil temperature).
    pub isothermal_temperature: f64,
    last: FilmTemperatures,
}

impl ThermalBearing {
    pub fn new(film: BearingFilm, thermal: Option<EffectiveTemperature>, isothermal_temperature: f64) -> Self {
        ThermalBearing { film, thermal, isothermal_temperature, last: FilmTemperatures::isothermal(isothermal_temperature) }
    }

    /// The temperatures of the last film evaluation (the one whose state was returned last).
    pub fn temperatures(&self) -> FilmTemperatures {
        self.last
    }

    /// The film once, as `run` says; the stiffness and damping only when `linearise`.
    fn run_once(film: &mut BearingFilm, k: &JournalKinematics, run: Run, linearise: bool) -> Result<BearingState, String> {
        match film {
            BearingFilm::Short(b) => b.evaluate(k),
            BearingFilm::Finite(b) => {
                b.linearise = linearise;
                let s = match run {
                    Run::Quasi => b.evaluate(k),
                    Run::Step(dt) => b.step(k, dt),
                    Run::Initialise => b.initialise(k),
                };
                b.linearise = true;
                s
            }
        }
    }

    /// The film at its consistent temperature: trial runs without linearisation (a stepped
    /// film content restored after each) find T_f, then the run at µ(T_f) is the one kept.
    fn consistent(&mut self, k: &JournalKinematics, run: Run, linearise: bool) -> Result<BearingState, String> {
        let Some(thermal) = &self.thermal else {
            self.last = FilmTemperatures::isothermal(self.isothermal_temperature);
            return Self::run_once(&mut self.film, k, run, linearise);
        };
        let film = &mut self.film;
        let trial_run = if run == Run::Initialise { Run::Quasi } else { run };
        let keeps = matches!(trial_run, Run::Step(_)) && film.carries_state();
        let t_f = thermal.solve(&mut |mu| {
            let saved = if keeps { Some(film.state()) } else { None };
            film.set_viscosity(mu);
            let s = Self::run_once(film, k, trial_run, false);
            if let Some(saved) = saved {
                film.set_state(&saved)?;
            }
            let s = s?;
            Ok((s.power_loss, s.side_flow))
        })?;
        film.set_viscosity(thermal.viscosity(t_f)?);
        let s = Self::run_once(film, k, run, linearise)?;
        self.last = thermal.temperatures(t_f, &s)?;
        Ok(s)
    }

    /// As [`BearingFilm::evaluate`], at the film's temperature.
    pub fn evaluate(&mut self, k: &JournalKinematics) -> Result<BearingState, String> {
        if self.thermal.is_none() {
            self.last = FilmTemperatures::isothermal(self.isothermal_temperature);
            return self.film.evaluate(k);
        }
        self.consistent(k, Run::Quasi, true)
    }

    /// As [`BearingFilm::advance`]: each implicit step of the mass-conserving film content at
    /// its own temperature.
    pub fn advance(&mut self, k: &JournalKinematics, dt: f64, max_step: f64) -> Result<BearingState, String> {
        if self.thermal.is_none() {
            self.last = FilmTemperatures::isothermal(self.isothermal_temperature);
            return self.film.advance(k, dt, max_step);
        }
        if !self.film.carries_state() {
            return self.evaluate(k);
        }
        let n = BearingFilm::film_steps(dt, max_step)?;
        let h = dt / n as f64;
        let mut last = None;
        for step in 0..n {
            last = Some(self.consistent(k, Run::Step(h), step + 1 == n)?);
        }
        Ok(last.expect("n ≥ 1"))
    }

    /// As [`BearingFilm::initialise`]: the steady mass-conserving content at the film's
    /// temperature.
    pub fn initialise(&mut self, k: &JournalKinematics) -> Result<(), String> {
        if self.thermal.is_none() {
            return self.film.initialise(k);
        }
        if let BearingFilm::Finite(b) = &self.film {
            if b.model() == Cavitation::MassConserving {
                self.consistent(k, Run::Initialise, true)?;
            }
        }
        Ok(())
    }

    pub fn carries_state(&self) -> bool {
        self.film.carries_state()
    }

    pub fn state(&self) -> Vec<f64> {
        self.film.state()
    }

    pub fn set_state(&mut self, state: &[f64]) -> Result<(), String> {
        self.film.set_state(state)
    }
}

/// For the orbit, as [`BearingFilm`]'s: a trial step of the mass-conserving film (each trial of
/// the temperature's root too) leaves the committed content alone.
impl super::orbit::Film for ThermalBearing {
    fn film(&mut self, k: &JournalKinematics) -> Result<BearingState, String> {
        self.evaluate(k)
    }

    fn film_step(&mut self, k: &JournalKinematics, dt: f64) -> Result<BearingState, String> {
        if self.thermal.is_none() {
            self.last = FilmTemperatures::isothermal(self.isothermal_temperature);
            return self.film.film_step(k, dt);
        }
        if !self.film.has_history() {
            return self.evaluate(k);
        }
        let committed = self.film.state();
        let trial = self.consistent(k, Run::Step(dt), true);
        self.film.set_state(&committed)?;
        trial
    }

    fn has_history(&self) -> bool {
        self.film.has_history()
    }

    fn commit(&mut self, k: &JournalKinematics, dt: f64) -> Result<(), String> {
        if self.thermal.is_none() || !self.film.has_history() {
            return self.film.commit(k, dt);
        }
        let shown = self.last;
        self.consistent(k, Run::Step(dt), false)?;
        // The outputs report the film of the last trial, not the committed step's.
        self.last = shown;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::bearing::finite::{FiniteBearing, Supply};
    use crate::physics::bearing::orbit::{Drive, Film, Journal, Orbit};
    use crate::physics::bearing::short::ShortBearing;
    use std::f64::consts::PI;

    const R: f64 = 0.025;
    const L: f64 = 0.02;
    const C: f64 = 25e-6;
    const TS: f64 = 353.15;
    const RHO: f64 = DEFAULT_OIL_DENSITY;
    const CP: f64 = DEFAULT_OIL_SPECIFIC_HEAT;

    fn oil() -> Lubricant {
        Lubricant::sae_20w50()
    }

    fn balance(supply_flow: f64, alpha: f64) -> EffectiveTemperature {
        EffectiveTemperature::new(oil(), TS, supply_flow, alpha, RHO, CP).unwrap()
    }

    /// The three film models at µ(T_s); the finite ones fed through an axial groove at 1 bar, so
    /// that their side flow has a pressure-driven part that depends on µ.
    fn films() -> Vec<(&'static str, BearingFilm)> {
        let mu = oil().viscosity_at_temperature(TS);
        let groove = Supply::AxialGroove { angle: PI, width: 0.2, axial_fraction: 0.8 };
        let finite = |model| BearingFilm::Finite(Box::new(FiniteBearing::new(R, L, C, mu, model, 72, 12, 1e5, groove, 1e9, 0.999).unwrap()));
        vec![
            ("short", BearingFilm::Short(ShortBearing::new(R, L, C, mu, 1e9, 0.999).unwrap())),
            ("Swift-Stieber", finite(Cavitation::SwiftStieber)),
            ("mass-conserving", finite(Cavitation::MassConserving)),
        ]
    }

    /// Two operating points: (speed, eccentricity ratio), the journal at rest in the bush frame.
    const POINTS: [(f64, f64); 2] = [(188.5, 0.5), (500.0, 0.8)];

    fn at(omega: f64, eps: f64) -> JournalKinematics {
        JournalKinematics { x: eps * C * 0.6, y: -eps * C * 0.8, journal_speed: omega, ..Default::default() }
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs().max(1e-300)
    }

    /// (1) at the returned state for every film model, two operating points, adiabatic and with a
    /// conduction share, and (2)–(3): T_f the mean of inlet and outlet, and the isothermal film
    /// evaluated at µ(T_f) the state returned. Tolerances: the balance 1e-6 relative (the outlet
    /// is computed from the returned P and Q, measured ≤ 1.5e-15); T_f against the mean 1e-6 of the
    /// rise (the root's bracket of 1e-8 K and the finite solves' own convergence, measured
    /// ≤ 1.5e-10); the isothermal re-evaluation 1e-6 relative in P, force, K and C (a finite
    /// solve could warm start from another active set; measured 0, the same film to the bit).
    /// The root takes 9–10 film solves without linearisation, then one with it.
    #[test]
    fn the_heat_balance_holds_at_the_returned_state_for_every_film_model() {
        let mut worst = [0.0f64; 3];
        for (name, film) in films() {
            for &(omega, eps) in &POINTS {
                for (supply_flow, alpha) in [(0.0, 0.0), (2e-6, 0.3)] {
                    let heat = balance(supply_flow, alpha);
                    let mut b = ThermalBearing::new(film.clone(), Some(heat.clone()), TS);
                    let k = at(omega, eps);
                    b.initialise(&k).unwrap();
                    let s = b.evaluate(&k).unwrap();
                    let t = b.temperatures();
                    let q = s.side_flow.max(0.0) + supply_flow;
                    let carried = RHO * CP * q * (t.outlet_temperature - TS);
                    let e1 = rel(carried, (1.0 - alpha) * s.power_loss);
                    assert!(e1 < 1e-6, "{name} {omega} {eps}: {carried} vs {}", (1.0 - alpha) * s.power_loss);
                    assert_eq!(t.heat_to_oil, (1.0 - alpha) * s.power_loss);
                    assert_eq!(t.max_film_temperature, t.outlet_temperature);
                    let rise = t.outlet_temperature - TS;
                    assert!(rise > 1.0, "{name}: a rise of {rise} K");
                    let e2 = (t.film_temperature - 0.5 * (TS + t.outlet_temperature)).abs() / rise;
                    assert!(e2 < 1e-6, "{name} {omega} {eps}: T_f {} vs mean {}", t.film_temperature, 0.5 * (TS + t.outlet_temperature));
                    let mut iso = film.clone();
                    iso.set_viscosity(oil().viscosity_at_temperature(t.film_temperature));
                    iso.initialise(&k).unwrap();
                    let si = iso.evaluate(&k).unwrap();
                    let e3 = rel(si.power_loss, s.power_loss).max(rel(si.force_x, s.force_x)).max(rel(si.force_y, s.force_y));
                    assert!(e3 < 1e-6, "{name} {omega} {eps}: isothermal at T_f {si:?} vs {s:?}");
                    // K and C are the film's at fixed T_f.
                    for i in 0..2 {
                        for j in 0..2 {
                            assert!(rel(si.stiffness[i][j], s.stiffness[i][j]) < 1e-6 || (si.stiffness[i][j] - s.stiffness[i][j]).abs() < 1e-6 * s.stiffness[0][0].abs());
                            assert!(rel(si.damping[i][j], s.damping[i][j]) < 1e-6 || (si.damping[i][j] - s.damping[i][j]).abs() < 1e-6 * s.damping[0][0].abs());
                        }
                    }
                    for (w, e) in worst.iter_mut().zip([e1, e2, e3]) {
                        *w = w.max(e);
                    }
                }
            }
        }
        println!("worst: balance {:.1e}, T_f vs mean {:.1e}, isothermal at T_f {:.1e}", worst[0], worst[1], worst[2]);
    }

    /// The short bearing's closed forms (Ocvirk, journal at rest, bush still): side flow
    /// Q = ωRLcε, load components W_r = µωRL³ε²/(c²(1−ε²)²), W_t = πµωRL³ε/(4c²(1−ε²)^{3/2}),
    /// friction torque T = 2πµR³Lω/(c√(1−ε²)) + eW_t/2 and P = Tω.
    fn short_closed_form(mu: f64, omega: f64, eps: f64) -> (f64, f64) {
        let s2 = 1.0 - eps * eps;
        let wt = PI * mu * omega * R * L.powi(3) * eps / (4.0 * C * C * s2.powf(1.5));
        let torque = 2.0 * PI * mu * R.powi(3) * L * omega / (C * s2.sqrt()) + 0.5 * eps * C * wt;
        (torque * omega, omega * R * L * C * eps)
    }

    /// Adiabatic limit, constant viscosity (a Vogel law with Ta = 0): the outlet rise is the
    /// closed form ΔT = P/(ρ c_p Q) at the isothermal P and Q, T_f = T_s + ΔT/2; to 1e-9
    /// relative (the short bearing's Booker integrals against these closed forms; ΔT of 8.7–41 K).
    #[test]
    fn the_adiabatic_rise_at_constant_viscosity_is_the_closed_form() {
        let mu = 0.01;
        let constant = Lubricant { vogel_mu0: mu, vogel_ta: 0.0, ..oil() };
        for &(omega, eps) in &POINTS {
            for supply_flow in [0.0, 1e-6] {
                let heat = EffectiveTemperature::new(constant, TS, supply_flow, 0.0, RHO, CP).unwrap();
                let mut b = ThermalBearing::new(BearingFilm::Short(ShortBearing::new(R, L, C, mu, 1e9, 0.999).unwrap()), Some(heat), TS);
                let s = b.evaluate(&at(omega, eps)).unwrap();
                let t = b.temperatures();
                let (p, q) = short_closed_form(mu, omega, eps);
                assert!(rel(s.power_loss, p) < 1e-9 && rel(s.side_flow, q) < 1e-9, "{s:?} vs P {p}, Q {q}");
                let rise = p / (RHO * CP * (q + supply_flow));
                assert!(rel(t.outlet_temperature - TS, rise) < 1e-9, "{t:?} vs ΔT {rise}");
                assert!(rel(t.film_temperature - TS, 0.5 * rise) < 1e-9, "{t:?} vs ΔT/2 {}", 0.5 * rise);
                println!("ω {omega}, ε {eps}, Q_supply {supply_flow}: ΔT {rise:.3} K");
            }
        }
    }

    /// Adiabatic limit with the SAE 20W50 law: for the short bearing at rest P = µ P̂(ε, ω) and Q
    /// does not depend on µ (closed forms above), so T_f is the root of the scalar
    /// µ(T) P̂ = 2ρc_pQ(T − T_s), found here by bisection to 1e-12 K independently of the
    /// module's Illinois root; T_f agrees to 1e-7 K (the module's bracket is 1e-8 K; measured
    /// ≤ 8.3e-11 K), and at the colder supply and the faster point the film runs hotter.
    #[test]
    fn the_adiabatic_short_bearing_settles_where_the_closed_form_balance_does() {
        let mut rises = Vec::new();
        for &(omega, eps) in &POINTS {
            let heat = balance(0.0, 0.0);
            let mu_s = oil().viscosity_at_temperature(TS);
            let mut b = ThermalBearing::new(BearingFilm::Short(ShortBearing::new(R, L, C, mu_s, 1e9, 0.999).unwrap()), Some(heat), TS);
            b.evaluate(&at(omega, eps)).unwrap();
            let t = b.temperatures();
            let (p_hat, q) = short_closed_form(1.0, omega, eps);
            let g = |t: f64| oil().viscosity_at_temperature(t) * p_hat - 2.0 * RHO * CP * q * (t - TS);
            let (mut lo, mut hi) = (TS, TS + 500.0);
            assert!(g(lo) > 0.0 && g(hi) < 0.0);
            while hi - lo > 1e-12 * TS {
                let mid = 0.5 * (lo + hi);
                if g(mid) > 0.0 {
                    lo = mid
                } else {
                    hi = mid
                }
            }
            let root = 0.5 * (lo + hi);
            assert!((t.film_temperature - root).abs() < 1e-7, "T_f {} vs {root}", t.film_temperature);
            println!("ω {omega}, ε {eps}: T_f {:.4} K, outlet {:.4} K, |T_f − bisection| {:.1e} K", t.film_temperature, t.outlet_temperature, (t.film_temperature - root).abs());
            rises.push(t.film_temperature - TS);
        }
        assert!(rises[1] > rises[0], "{rises:?}");
    }

    /// The hotter film is thinner: the friction torque falls below the isothermal film's at T_s,
    /// for every model, and a conduction share cools it (α = 1: the isothermal film at T_s).
    #[test]
    fn a_hotter_film_lowers_friction_and_conduction_cools_it() {
        for (name, film) in films() {
            let k = at(188.5, 0.6);
            let mut iso = film.clone();
            iso.initialise(&k).unwrap();
            let cold = iso.evaluate(&k).unwrap();
            let mut temps = Vec::new();
            for alpha in [0.0, 0.5, 1.0] {
                let mut b = ThermalBearing::new(film.clone(), Some(balance(0.0, alpha)), TS);
                b.initialise(&k).unwrap();
                let s = b.evaluate(&k).unwrap();
                temps.push(b.temperatures().film_temperature);
                if alpha < 1.0 {
                    assert!(s.friction_torque.abs() < cold.friction_torque.abs(), "{name}: {} vs {}", s.friction_torque, cold.friction_torque);
                } else {
                    assert_eq!(s.power_loss, cold.power_loss, "{name}: all heat conducted, the film at T_s");
                    assert_eq!(b.temperatures(), FilmTemperatures { heat_to_oil: 0.0, ..FilmTemperatures::isothermal(TS) });
                }
            }
            assert!(temps[0] > temps[1] && temps[1] > temps[2], "{name}: {temps:?}");
        }
    }

    /// Without a thermal model the wrapper is the film, bit for bit: evaluate, the stepped
    /// mass-conserving content, and an orbit.
    #[test]
    fn without_a_thermal_model_the_film_is_unchanged_to_the_bit() {
        for (name, film) in films() {
            let mut plain = film.clone();
            let mut wrapped = ThermalBearing::new(film, None, 363.15);
            let k = at(188.5, 0.5);
            plain.initialise(&k).unwrap();
            wrapped.initialise(&k).unwrap();
            assert_eq!(plain.evaluate(&k).unwrap(), wrapped.evaluate(&k).unwrap(), "{name}");
            let moved = JournalKinematics { vx: 1e-3, vy: -2e-3, ..at(188.5, 0.55) };
            assert_eq!(plain.advance(&moved, 3e-4, 1e-4).unwrap(), wrapped.advance(&moved, 3e-4, 1e-4).unwrap(), "{name}");
            assert_eq!(plain.state(), wrapped.state());
            assert_eq!(wrapped.temperatures(), FilmTemperatures::isothermal(363.15));
            let orbit = Orbit { mass: 0.0, clearance: C, max_step: 2e-5 };
            let drive = Drive { load: [800.0, -300.0], journal_speed: 188.5, ..Drive::default() };
            let (mut j1, mut j2) = (Journal::default(), Journal::default());
            let centre = JournalKinematics { journal_speed: 188.5, ..Default::default() };
            plain.initialise(&centre).unwrap();
            wrapped.initialise(&centre).unwrap();
            let s1 = orbit.advance(&mut plain, &mut j1, &drive, 1e-4).unwrap_or_else(|e| panic!("{name}: {e}"));
            let s2 = orbit.advance(&mut wrapped, &mut j2, &drive, 1e-4).unwrap();
            assert_eq!((s1, j1), (s2, j2), "{name}");
        }
    }

    /// The orbit with the thermal film: the trial steps of the mass-conserving film (and of the
    /// root) leave the committed content alone, and the state the orbit returns satisfies (1)
    /// and (2) (tolerances as in the first test).
    #[test]
    fn a_thermal_orbit_keeps_the_balance() {
        for (name, film) in films() {
            let mut b = ThermalBearing::new(film, Some(balance(1e-6, 0.2)), TS);
            let orbit = Orbit { mass: 0.0, clearance: C, max_step: 2e-5 };
            let drive = Drive { load: [800.0, -300.0], journal_speed: 188.5, ..Drive::default() };
            let mut j = Journal::default();
            b.initialise(&JournalKinematics { x: j.position[0], y: j.position[1], journal_speed: 188.5, ..Default::default() }).unwrap();
            orbit.advance(&mut b, &mut j, &drive, 1e-4).unwrap();
            let committed = b.state();
            let k = JournalKinematics { x: j.position[0], y: j.position[1], vx: j.velocity[0], vy: j.velocity[1], journal_speed: 188.5, bush_speed: 0.0 };
            let s = b.film_step(&k, 2e-5).unwrap();
            assert_eq!(b.state(), committed, "{name}: a trial step keeps the content");
            let t = b.temperatures();
            let q = s.side_flow.max(0.0) + 1e-6;
            assert!(rel(RHO * CP * q * (t.outlet_temperature - TS), 0.8 * s.power_loss) < 1e-6, "{name}");
            assert!((t.film_temperature - 0.5 * (TS + t.outlet_temperature)).abs() < 1e-6 * (t.outlet_temperature - TS), "{name}: {t:?}");
        }
    }

    /// Bad settings are refused with a message naming the setting; a film with no flow to carry
    /// its heat (centred journal of the short bearing, no supply flow) too.
    #[test]
    fn bad_settings_are_refused_with_a_reason() {
        let refused = |ts: f64, q: f64, a: f64, rho: f64, cp: f64| EffectiveTemperature::new(oil(), ts, q, a, rho, cp).unwrap_err();
        assert!(refused(TS, -1e-6, 0.0, RHO, CP).contains("supply_flow must be finite and >= 0"));
        assert!(refused(TS, 0.0, -0.1, RHO, CP).contains("conduction_share must be in [0, 1]"));
        assert!(refused(TS, 0.0, 1.5, RHO, CP).contains("conduction_share must be in [0, 1]"));
        assert!(refused(0.0, 0.0, 0.0, RHO, CP).contains("supply_temperature must be finite and > 0 K"));
        assert!(refused(-5.0, 0.0, 0.0, RHO, CP).contains("supply_temperature must be finite and > 0 K"));
        assert!(refused(100.0, 0.0, 0.0, RHO, CP).contains("Vogel singularity"));
        assert!(refused(TS, 0.0, 0.0, 0.0, CP).contains("oil_density must be finite and > 0"));
        assert!(refused(TS, 0.0, 0.0, RHO, f64::NAN).contains("oil_specific_heat must be finite and > 0"));
        let mu = oil().viscosity_at_temperature(TS);
        let mut b = ThermalBearing::new(BearingFilm::Short(ShortBearing::new(R, L, C, mu, 1e9, 0.999).unwrap()), Some(balance(0.0, 0.0)), TS);
        let e = b.evaluate(&JournalKinematics { journal_speed: 100.0, ..Default::default() }).unwrap_err();
        assert!(e.contains("no oil flow carries the film's heat"), "{e}");
        // With a supply flow it settles; at rest it stays at T_s.
        let mut b = ThermalBearing::new(BearingFilm::Short(ShortBearing::new(R, L, C, mu, 1e9, 0.999).unwrap()), Some(balance(1e-6, 0.0)), TS);
        b.evaluate(&JournalKinematics { journal_speed: 100.0, ..Default::default() }).unwrap();
        assert!(b.temperatures().film_temperature > TS);
        b.evaluate(&JournalKinematics::default()).unwrap();
        assert_eq!(b.temperatures().film_temperature, TS);
    }
}
