//! Cylinder gas pressure over the four-stroke cycle: a measured table, a fired single-zone
//! first-law model with a Wiebe burn law and optional Woschni heat transfer, or the motored
//! (no fuel) cycle. Every model ends as the same thing, a periodic curve p(φ) of the cycle angle
//! precomputed on nodes and evaluated by cubic Hermite interpolation, which is C¹, so the
//! crank-train FMU gets a gas force whose time derivative is continuous.
//!
//! # Angles and volume
//!
//! φ is the cycle angle, φ ∈ [0, 4π): 0 firing TDC (the crank up the cylinder axis), π end of the
//! expansion stroke, 2π gas-exchange TDC, 3π end of the intake stroke, 4π ≡ 0. An angle "about
//! firing TDC", θ, is φ mapped into (−2π, 2π] (`about_firing_tdc`); the combustion start, the
//! valve events and the peak are given that way. All of them are measured from φ = 0, the crank
//! on the cylinder axis. With pin or crank offsets the geometric TDC (smallest volume,
//! `CrankGeometry::top_dead_centre`) is a few degrees away (CRF450R, 7.5 mm crank offset: +3.1°).
//!
//! ```text
//!   V(φ) = V_c + A (z_max − z(φ)),   dV/dφ = −A z'(φ),   A = π B²/4
//!   V_d = A (z_max − z_min),         V_c = V_d / (CR − 1)
//! ```
//!
//! with z the exact pin height of `crank.rs` and z_max, z_min its values at the dead centres.
//!
//! # Closed part, IVC → EVO: single-zone first law (Heywood 1988)
//!
//! J. B. Heywood, *Internal Combustion Engine Fundamentals*, McGraw-Hill 1988: the charge is one
//! ideal gas of constant ratio of specific heats γ; the first law for the closed system, with
//! dU = m c_v dT = V dp/(γ−1) + p dV/(γ−1) (ideal gas, constant mass), is
//!
//! ```text
//!   dp/dφ = (γ−1)/V · (dQ_comb/dφ − dQ_wall/dφ) − γ p/V · dV/dφ,     dQ_comb/dφ = Q_fuel dx_b/dφ
//! ```
//!
//! started from p = intake_pressure at IVC and integrated with the classical fourth-order
//! Runge–Kutta method, one step per grid node (0.05°), with a step boundary at the combustion
//! start (where the burn law and the Woschni velocity switch on) and a graded mesh over the
//! first quarter of the burn (the burn rate grows like y^m from the start, not smooth for m < 3),
//! so the integration stays fourth order: halving the step changes the peak by ~1e-12.
//!
//! **Burn law — Wiebe (1970)**, I. I. Wiebe, *Brennverlauf und Kreisprozess von
//! Verbrennungsmotoren*, VEB Verlag Technik, Berlin 1970:
//!
//! ```text
//!   x_b(θ) = 1 − exp(−a y^(m+1)),   y = (θ − θ_s)/Δθ,   x_b = 0 for θ ≤ θ_s
//!   dx_b/dθ = a (m+1)/Δθ · y^m exp(−a y^(m+1))
//! ```
//!
//! The burn is not truncated at θ_s + Δθ (x_b = 1 − e^(−a) there, 0.9933 for a = 5); it runs on
//! towards 1, so the heat released by EVO is Q_fuel x_b(θ_EVO).
//!
//! **Heat transfer — Woschni (1967)**, G. Woschni, "A universally applicable equation for the
//! instantaneous heat transfer coefficient in the internal combustion engine", SAE 670931, in the
//! form of Heywood 1988 ch. 12:
//!
//! ```text
//!   h = 3.26 B^−0.2 p^0.8 T^−0.55 w^0.8          (h W/(m²K), B m, p kPa, T K, w m/s)
//!   w = C1 S̄_p + C2 · V_d T_r/(p_r V_r) · (p − p_mot)
//!   C1 = 2.28 (compression, combustion, expansion),
//!   C2 = 0 before the combustion start, 3.24e-3 m/(s·K) from it
//!   dQ_wall/dφ = h A_w (T − T_wall) / ω
//! ```
//!
//! S̄_p = 2 S n = S ω/π the mean piston speed (S = z_max − z_min); the reference state r is IVC
//! (p_r = intake_pressure, T_r = intake_temperature, V_r = V(IVC)); the motored pressure is the
//! isentrope p_mot = p_r (V_r/V)^γ; the combustion term is kept ≥ 0. The gas temperature follows
//! from the ideal gas law with the mass trapped at IVC: T = T_r p V/(p_r V_r). The wall area is
//! the flat head and piston crown plus the liner above the piston, A_w = 2A + π B V/A, at one wall
//! temperature.
//!
//! Motored: the same with Q_fuel = 0. Without heat transfer it is adiabatic and isentropic,
//! p V^γ = const, so the curve is symmetric about TDC when the kinematics are.
//!
//! # Open part, EVO → IVC: simple open-cycle model
//!
//! Gas exchange is not modelled: the exhaust and intake strokes are at the intake pressure (no
//! pumping loop). At EVO the cylinder blows down to the intake pressure over
//! `blowdown_duration` (default 40°) along a cubic Hermite segment that starts with the pressure
//! *and slope* of the closed cycle at EVO and ends flat at the intake pressure, so the curve is C¹
//! through the blowdown. Should the expansion slope at EVO be steeper than 3(p_EVO − p_in)/Δ,
//! the slope is limited to that value (the monotonicity bound of F. N. Fritsch and R. E. Carlson,
//! SIAM J. Numer. Anal. 17 (1980) 238–246), which keeps the segment
//! monotone and above the intake pressure at the cost of a kink at EVO.
//!
//! # Tables
//!
//! A table of (φ, p) over one cycle is interpolated by the periodic monotone piecewise cubic
//! Hermite interpolant (PCHIP; node slopes by the weighted harmonic mean of F. N. Fritsch and
//! J. Butland, SIAM J. Sci. Stat. Comput. 5 (1984) 300–304, zero at local extrema): it passes
//! through every point, is C¹, periodic across 4π, and never leaves the range of the neighbouring
//! points, so a non-negative table gives a non-negative pressure.

use super::kinematics::CrankGeometry;
use std::f64::consts::PI;

/// Length of the four-stroke cycle, rad.
pub const CYCLE: f64 = 4.0 * PI;
/// Nodes per cycle of a model curve: 0.05° spacing, which is also the Runge–Kutta step.
pub const GRID_NODES: usize = 14_400;
/// Largest gap allowed between consecutive table points (and across the wrap), rad (5°).
pub const MAX_TABLE_GAP: f64 = 5.0 * PI / 180.0;
/// Woschni's constant for the mean piston speed term (compression, combustion, expansion).
pub const WOSCHNI_C1: f64 = 2.28;
/// Woschni's constant for the combustion term, m/(s·K).
pub const WOSCHNI_C2: f64 = 3.24e-3;

const DEG: f64 = PI / 180.0;

/// φ wrapped into [0, 4π).
fn wrap(angle: f64) -> f64 {
    let a = angle.rem_euclid(CYCLE);
    if a >= CYCLE {
        0.0
    } else {
        a
    }
}

/// A cycle angle expressed about firing TDC, in (−2π, 2π]: the compression and expansion
/// strokes map into (−π, π].
pub fn about_firing_tdc(cycle_angle: f64) -> f64 {
    let a = wrap(cycle_angle);
    if a > 2.0 * PI {
        a - CYCLE
    } else {
        a
    }
}

// ---------------------------------------------------------------------------------------------
// Wiebe
// ---------------------------------------------------------------------------------------------

/// Wiebe mass fraction burned x_b = 1 − exp(−a ((θ−θ_s)/Δθ)^(m+1)), 0 for θ ≤ θ_s.
pub fn wiebe_fraction(theta: f64, start: f64, duration: f64, a: f64, m: f64) -> f64 {
    if theta <= start {
        return 0.0;
    }
    let y = (theta - start) / duration;
    -(-a * y.powf(m + 1.0)).exp_m1()
}

/// Wiebe burn rate dx_b/dθ = a (m+1)/Δθ · y^m exp(−a y^(m+1)), 1/rad, 0 for θ ≤ θ_s.
pub fn wiebe_rate(theta: f64, start: f64, duration: f64, a: f64, m: f64) -> f64 {
    if theta <= start {
        return 0.0;
    }
    let y = (theta - start) / duration;
    let ym = y.powf(m);
    a * (m + 1.0) / duration * ym * (-a * ym * y).exp()
}

/// Woschni's heat transfer coefficient, W/(m²·K), from SI arguments: bore m, pressure Pa (the
/// correlation takes kPa), gas temperature K, characteristic gas velocity m/s.
pub fn woschni_coefficient(bore: f64, pressure: f64, temperature: f64, gas_velocity: f64) -> f64 {
    if !(pressure > 0.0 && temperature > 0.0 && gas_velocity > 0.0) {
        return 0.0;
    }
    3.26 * bore.powf(-0.2) * (pressure * 1e-3).powf(0.8) * temperature.powf(-0.55) * gas_velocity.powf(0.8)
}

// ---------------------------------------------------------------------------------------------
// Cylinder volume
// ---------------------------------------------------------------------------------------------

/// The cylinder volume of a crank–slider at a compression ratio.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cylinder {
    pub geometry: CrankGeometry,
    /// A = π B²/4
    pub area: f64,
    /// Pin height at TDC and BDC.
    pub z_max: f64,
    pub z_min: f64,
    /// V_d = A (z_max − z_min)
    pub swept_volume: f64,
    /// V_c = V_d/(CR − 1)
    pub clearance_volume: f64,
}

fn check_geometry(g: &CrankGeometry) -> Result<(), String> {
    for (name, v) in [("crank_radius", g.crank_radius), ("conrod_length", g.conrod_length), ("bore", g.bore)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(format!("{name} must be finite and > 0, got {v}"));
        }
    }
    if !(g.pin_offset.is_finite() && g.crank_offset.is_finite()) {
        return Err("pin_offset and crank_offset must be finite".into());
    }
    let d = (g.pin_offset - g.crank_offset).abs();
    if g.conrod_length <= g.crank_radius + d {
        return Err(format!(
            "conrod_length = {} must exceed crank_radius + |pin_offset − crank_offset| = {}",
            g.conrod_length,
            g.crank_radius + d
        ));
    }
    Ok(())
}

impl Cylinder {
    pub fn new(geometry: &CrankGeometry, compression_ratio: f64) -> Result<Self, String> {
        check_geometry(geometry)?;
        if !(compression_ratio.is_finite() && compression_ratio > 1.0) {
            return Err(format!("compression_ratio must be finite and > 1, got {compression_ratio}"));
        }
        let area = geometry.piston_area();
        let z_max = geometry.kinematics(geometry.top_dead_centre()).z[0];
        let z_min = geometry.kinematics(geometry.bottom_dead_centre()).z[0];
        let swept_volume = area * (z_max - z_min);
        Ok(Cylinder {
            geometry: *geometry,
            area,
            z_max,
            z_min,
            swept_volume,
            clearance_volume: swept_volume / (compression_ratio - 1.0),
        })
    }

    /// S = z_max − z_min (≥ 2r with offsets).
    pub fn stroke(&self) -> f64 {
        self.z_max - self.z_min
    }

    /// [V, dV/dφ] at crank angle φ.
    pub fn volume(&self, phi: f64) -> [f64; 2] {
        let z = self.geometry.kinematics(phi).z;
        [self.clearance_volume + self.area * (self.z_max - z[0]), -self.area * z[1]]
    }

    /// Heat-transfer area at volume V: head and crown 2A plus the exposed liner π B V/A.
    pub fn wall_area(&self, volume: f64) -> f64 {
        2.0 * self.area + PI * self.geometry.bore * volume / self.area
    }
}

// ---------------------------------------------------------------------------------------------
// Parameters
// ---------------------------------------------------------------------------------------------

/// Parameters of the single-zone model. SI units, angles in rad about firing TDC.
#[derive(Clone, Debug, PartialEq)]
pub struct SingleZone {
    /// CR = (V_d + V_c)/V_c. Default 10.
    pub compression_ratio: f64,
    /// Ratio of specific heats of the charge, constant over the cycle. Default 1.35.
    pub gamma: f64,
    /// Pressure at intake-valve closure, and of the whole gas-exchange part, Pa. Default 1e5.
    pub intake_pressure: f64,
    /// Charge temperature at IVC, K (sets the gas temperature for Woschni). Default 330 K.
    pub intake_temperature: f64,
    /// Heat released by the fuel per cycle if burned completely, J. Default 0 (motored): set it
    /// or use `calibrate`.
    pub fuel_energy: f64,
    /// Wiebe start θ_s, rad (negative = before TDC). Default −10°.
    pub combustion_start: f64,
    /// Wiebe duration Δθ, rad. Default 50°.
    pub combustion_duration: f64,
    /// Wiebe efficiency parameter a. Default 5 (x_b = 0.9933 at θ_s + Δθ).
    pub wiebe_a: f64,
    /// Wiebe form factor m. Default 2.
    pub wiebe_m: f64,
    /// Woschni heat transfer on/off. Default off (adiabatic).
    pub heat_transfer: bool,
    /// Wall temperature for Woschni, K. Default 450 K.
    pub wall_temperature: f64,
    /// IVC, rad about firing TDC, in (−2π, 0). Default −π (BDC ending the intake stroke).
    pub intake_valve_close: f64,
    /// EVO, rad about firing TDC, in (0, 2π). Default +π (BDC ending the expansion stroke).
    pub exhaust_valve_open: f64,
    /// Length of the blowdown to the intake pressure after EVO, rad. Default 40°.
    pub blowdown_duration: f64,
}

impl Default for SingleZone {
    fn default() -> Self {
        SingleZone {
            compression_ratio: 10.0,
            gamma: 1.35,
            intake_pressure: 1.0e5,
            intake_temperature: 330.0,
            fuel_energy: 0.0,
            combustion_start: -10.0 * DEG,
            combustion_duration: 50.0 * DEG,
            wiebe_a: 5.0,
            wiebe_m: 2.0,
            heat_transfer: false,
            wall_temperature: 450.0,
            intake_valve_close: -PI,
            exhaust_valve_open: PI,
            blowdown_duration: 40.0 * DEG,
        }
    }
}

impl SingleZone {
    pub fn validate(&self) -> Result<(), String> {
        let finite = |name: &str, v: f64| -> Result<(), String> {
            if v.is_finite() {
                Ok(())
            } else {
                Err(format!("{name} must be finite, got {v}"))
            }
        };
        let positive = |name: &str, v: f64| -> Result<(), String> {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!("{name} must be finite and > 0, got {v}"))
            }
        };
        if !(self.compression_ratio.is_finite() && self.compression_ratio > 1.0) {
            return Err(format!("compression_ratio must be finite and > 1, got {}", self.compression_ratio));
        }
        if !(self.gamma.is_finite() && self.gamma > 1.0 && self.gamma <= 5.0 / 3.0) {
            return Err(format!(
                "gamma (ratio of specific heats) must lie in (1, 5/3], got {}",
                self.gamma
            ));
        }
        positive("intake_pressure", self.intake_pressure)?;
        positive("intake_temperature", self.intake_temperature)?;
        if !(self.fuel_energy.is_finite() && self.fuel_energy >= 0.0) {
            return Err(format!("fuel_energy must be finite and >= 0, got {}", self.fuel_energy));
        }
        positive("combustion_duration", self.combustion_duration)?;
        positive("wiebe_a", self.wiebe_a)?;
        if !(self.wiebe_m.is_finite() && self.wiebe_m >= 0.0) {
            return Err(format!("wiebe_m must be finite and >= 0, got {}", self.wiebe_m));
        }
        positive("wall_temperature", self.wall_temperature)?;
        finite("intake_valve_close", self.intake_valve_close)?;
        finite("exhaust_valve_open", self.exhaust_valve_open)?;
        finite("combustion_start", self.combustion_start)?;
        if !(self.intake_valve_close > -2.0 * PI && self.intake_valve_close < 0.0) {
            return Err(format!(
                "intake_valve_close must lie in (−360°, 0°) about firing TDC, got {:.3}°",
                self.intake_valve_close / DEG
            ));
        }
        if !(self.exhaust_valve_open > 0.0 && self.exhaust_valve_open < 2.0 * PI) {
            return Err(format!(
                "exhaust_valve_open must lie in (0°, 360°) about firing TDC, got {:.3}°",
                self.exhaust_valve_open / DEG
            ));
        }
        if !(self.combustion_start > self.intake_valve_close && self.combustion_start < self.exhaust_valve_open) {
            return Err(format!(
                "combustion_start = {:.3}° must lie between intake_valve_close = {:.3}° and \
                 exhaust_valve_open = {:.3}°",
                self.combustion_start / DEG,
                self.intake_valve_close / DEG,
                self.exhaust_valve_open / DEG
            ));
        }
        positive("blowdown_duration", self.blowdown_duration)?;
        if self.exhaust_valve_open + self.blowdown_duration >= self.intake_valve_close + CYCLE {
            return Err(format!(
                "blowdown_duration = {:.3}° does not end before the next intake_valve_close",
                self.blowdown_duration / DEG
            ));
        }
        Ok(())
    }
}

/// The three ways of getting the pressure; `index` is the CrankTrain `pressure_model` parameter.
#[derive(Clone, Debug, PartialEq)]
pub enum PressureModel {
    /// (cycle angle rad, pressure Pa) over one cycle, see `CylinderPressure::from_table`.
    Table(Vec<(f64, f64)>),
    /// Fired single-zone model.
    SingleZone(SingleZone),
    /// The same parameters with the fuel energy ignored (set to 0).
    Motored(SingleZone),
}

impl PressureModel {
    /// 0 table, 1 single-zone Wiebe, 2 motored (DESIGN.md, `pressure_model`).
    pub fn index(&self) -> i32 {
        match self {
            PressureModel::Table(_) => 0,
            PressureModel::SingleZone(_) => 1,
            PressureModel::Motored(_) => 2,
        }
    }

    /// Precompute the curve. The crank geometry and speed are not used by a table.
    pub fn build(&self, geometry: &CrankGeometry, speed_rad_s: f64) -> Result<CylinderPressure, String> {
        match self {
            PressureModel::Table(points) => CylinderPressure::from_table(points),
            PressureModel::SingleZone(p) => CylinderPressure::single_zone(geometry, p, speed_rad_s)?.within(p.pressure_bound(geometry, true)?),
            PressureModel::Motored(p) => CylinderPressure::motored(geometry, p, speed_rad_s)?.within(p.pressure_bound(geometry, false)?),
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The curve
// ---------------------------------------------------------------------------------------------

/// p(φ) over one cycle: nodes (strictly increasing in [0, 4π), wrapping to the first node plus
/// 4π), values and slopes, evaluated by cubic Hermite interpolation.
#[derive(Clone, Debug, PartialEq)]
pub struct CylinderPressure {
    angle: Vec<f64>,
    p: Vec<f64>,
    dp: Vec<f64>,
    /// Node spacing when `angle[k]` = k·step.
    step: Option<f64>,
    peak: (f64, f64),
}

impl SingleZone {
    /// The highest pressure the charge can reach (issue 20: an intake pressure or temperature of
    /// 1e-300 gave nodes of −4.7e275 and 5.8e226 Pa): adiabatic compression from the whole
    /// cylinder to the clearance volume, p_ivc r^γ, plus the whole fuel energy released there at
    /// constant volume, (γ − 1) Q / V_c (the Otto limit); a later, spread release and heat loss
    /// only lower it.
    fn pressure_bound(&self, geometry: &CrankGeometry, fired: bool) -> Result<f64, String> {
        let cylinder = Cylinder::new(geometry, self.compression_ratio)?;
        let q = if fired { self.fuel_energy.max(0.0) } else { 0.0 };
        Ok(self.intake_pressure * self.compression_ratio.powf(self.gamma) + (self.gamma - 1.0) * q / cylinder.clearance_volume)
    }
}

impl CylinderPressure {
    /// The curve, if every node lies in [0, bound]; otherwise the parameters describe no
    /// working cylinder and are refused with the node that leaves it.
    fn within(self, bound: f64) -> Result<Self, String> {
        let limit = bound * (1.0 + 1e-9);
        match self.angle.iter().zip(&self.p).find(|(_, &p)| !(p >= 0.0 && p <= limit)) {
            None => Ok(self),
            Some((a, p)) => Err(format!(
                "the single-zone pressure reaches {p:e} Pa at {:.2}°, outside [0, {bound:e}] Pa (adiabatic compression and the whole fuel energy at top dead centre): the parameters describe no working cylinder",
                a.to_degrees()
            )),
        }
    }
}

/// Value and x-derivative of the cubic Hermite segment through (p0, m0) at t = 0 and (p1, m1) at
/// t = 1, over an interval of length h.
fn hermite(p0: f64, m0: f64, p1: f64, m1: f64, h: f64, t: f64) -> (f64, f64) {
    let t2 = t * t;
    let t3 = t2 * t;
    let v = (2.0 * t3 - 3.0 * t2 + 1.0) * p0 + (t3 - 2.0 * t2 + t) * h * m0 + (3.0 * t2 - 2.0 * t3) * p1 + (t3 - t2) * h * m1;
    let d = ((6.0 * t2 - 6.0 * t) * (p0 - p1) + (3.0 * t2 - 4.0 * t + 1.0) * h * m0 + (3.0 * t2 - 2.0 * t) * h * m1) / h;
    (v, d)
}

/// Roots in (0, 1) of the t-derivative of the Hermite segment.
fn hermite_stationary(p0: f64, m0: f64, p1: f64, m1: f64, h: f64) -> [Option<f64>; 2] {
    let a = 6.0 * (p0 - p1) + 3.0 * h * (m0 + m1);
    let b = -6.0 * (p0 - p1) - 4.0 * h * m0 - 2.0 * h * m1;
    let c = h * m0;
    let inside = |t: f64| if t > 0.0 && t < 1.0 { Some(t) } else { None };
    let scale = a.abs().max(b.abs()).max(c.abs());
    if scale == 0.0 {
        return [None, None];
    }
    if a.abs() <= 1e-14 * scale {
        return if b != 0.0 { [inside(-c / b), None] } else { [None, None] };
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return [None, None];
    }
    let q = -0.5 * (b + b.signum() * disc.sqrt());
    let r1 = q / a;
    let r2 = if q != 0.0 { c / q } else { -b / a - r1 };
    [inside(r1), inside(r2)]
}

impl CylinderPressure {
    fn from_nodes(angle: Vec<f64>, p: Vec<f64>, dp: Vec<f64>, step: Option<f64>) -> Self {
        let mut c = CylinderPressure { angle, p, dp, step, peak: (0.0, 0.0) };
        c.peak = c.find_peak();
        c
    }

    /// Interval containing the wrapped angle x: (k, x_k, x_{k+1}, x), the last interval ending
    /// at `angle[0]` + 4π, and x moved by 4π when it lies before the first node of a table.
    fn interval(&self, x: f64) -> (usize, f64, f64, f64) {
        let n = self.angle.len();
        let mut x = x;
        let k = match self.step {
            Some(h) => {
                let mut k = ((x / h) as usize).min(n - 1);
                // k h may round above x: step back (t stays in [0, 1]).
                while k > 0 && self.angle[k] > x {
                    k -= 1;
                }
                k
            }
            None => {
                if x < self.angle[0] {
                    x += CYCLE;
                    n - 1
                } else {
                    self.angle.partition_point(|&a| a <= x) - 1
                }
            }
        };
        let x1 = if k + 1 < n { self.angle[k + 1] } else { self.angle[0] + CYCLE };
        (k, self.angle[k], x1, x)
    }

    fn eval(&self, cycle_angle: f64) -> (f64, f64) {
        let (k, x0, x1, x) = self.interval(wrap(cycle_angle));
        let k1 = (k + 1) % self.angle.len();
        let h = x1 - x0;
        hermite(self.p[k], self.dp[k], self.p[k1], self.dp[k1], h, (x - x0) / h)
    }

    /// Cylinder pressure, Pa, at any angle (wrapped mod 4π).
    pub fn pressure(&self, cycle_angle: f64) -> f64 {
        self.eval(cycle_angle).0
    }

    /// dp/dφ, Pa/rad (multiply by the crank speed for dp/dt).
    pub fn derivative(&self, cycle_angle: f64) -> f64 {
        self.eval(cycle_angle).1
    }

    /// The highest pressure of the interpolated curve: (angle about firing TDC in (−2π, 2π],
    /// i.e. in (−π, π] for a peak in the compression or expansion stroke; Pa).
    pub fn peak(&self) -> (f64, f64) {
        self.peak
    }

    /// Nodes of the curve: (cycle angles, pressures, slopes).
    pub fn nodes(&self) -> (&[f64], &[f64], &[f64]) {
        (&self.angle, &self.p, &self.dp)
    }

    fn find_peak(&self) -> (f64, f64) {
        let n = self.angle.len();
        let (mut best_x, mut best_p) = (self.angle[0], self.p[0]);
        for k in 0..n {
            if self.p[k] > best_p {
                best_p = self.p[k];
                best_x = self.angle[k];
            }
        }
        let node_max = best_p;
        for k in 0..n {
            let k1 = (k + 1) % n;
            let (p0, p1) = (self.p[k], self.p[k1]);
            if p0.max(p1) < node_max - 1e-3 * node_max.abs() {
                continue;
            }
            let x0 = self.angle[k];
            let h = if k1 == 0 { self.angle[0] + CYCLE - x0 } else { self.angle[k1] - x0 };
            for t in hermite_stationary(p0, self.dp[k], p1, self.dp[k1], h).into_iter().flatten() {
                let v = hermite(p0, self.dp[k], p1, self.dp[k1], h, t).0;
                if v > best_p {
                    best_p = v;
                    best_x = x0 + t * h;
                }
            }
        }
        (about_firing_tdc(best_x), best_p)
    }

    /// Indicated work ∮ p dV over the cycle, J (composite Simpson, four panels per node interval).
    pub fn indicated_work(&self, cylinder: &Cylinder) -> f64 {
        let n = 4 * self.angle.len().max(GRID_NODES);
        let h = CYCLE / n as f64;
        let f = |x: f64| self.pressure(x) * cylinder.volume(x)[1];
        let mut s = f(0.0) + f(CYCLE);
        for i in 1..n {
            s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(i as f64 * h);
        }
        s * h / 3.0
    }

    // ---------------------------------------------------------------------------------------
    // Tables
    // ---------------------------------------------------------------------------------------

    /// A periodic curve through measured points (cycle angle rad, pressure Pa).
    ///
    /// The points must be strictly increasing in angle, span at most one cycle, and cover it:
    /// no gap between consecutive points, nor across the wrap from the last point to the first
    /// plus 4π, may exceed 5° (`MAX_TABLE_GAP`). Any one-cycle window is accepted (0…720° or
    /// −360…360°); the angles are wrapped into [0, 4π). A last point exactly one cycle after the
    /// first repeats it and must carry the same pressure (within 1e-6 relative); it is dropped.
    /// Pressures must be finite and ≥ 0.
    pub fn from_table(points: &[(f64, f64)]) -> Result<Self, String> {
        let min_points = (CYCLE / MAX_TABLE_GAP).ceil() as usize;
        if points.len() < min_points {
            return Err(format!(
                "pressure table has {} points; at least {min_points} are needed to cover the 720° cycle \
                 with gaps of at most {}°",
                points.len(),
                MAX_TABLE_GAP / DEG
            ));
        }
        for (i, &(a, p)) in points.iter().enumerate() {
            if !a.is_finite() {
                return Err(format!("pressure table point {}: angle is not finite ({a})", i + 1));
            }
            if !(p.is_finite() && p >= 0.0) {
                return Err(format!(
                    "pressure table point {} at {:.3}°: pressure must be finite and >= 0, got {p} Pa",
                    i + 1,
                    a / DEG
                ));
            }
            if i > 0 && a <= points[i - 1].0 {
                return Err(format!(
                    "pressure table angles must be strictly increasing: point {} at {:.4}° follows {:.4}°",
                    i + 1,
                    a / DEG,
                    points[i - 1].0 / DEG
                ));
            }
        }
        let mut pts = points.to_vec();
        let first = pts[0];
        let span = pts[pts.len() - 1].0 - first.0;
        let tol = 1e-9 * CYCLE;
        if span > CYCLE + tol {
            return Err(format!(
                "pressure table spans {:.3}°, more than one 720° cycle (from {:.3}° to {:.3}°)",
                span / DEG,
                first.0 / DEG,
                pts[pts.len() - 1].0 / DEG
            ));
        }
        if (span - CYCLE).abs() <= tol {
            let last = pts.pop().unwrap();
            let scale = pts.iter().fold(0.0f64, |m, q| m.max(q.1));
            if (last.1 - first.1).abs() > 1e-6 * scale {
                return Err(format!(
                    "pressure table: the point at {:.3}° is one cycle after the first and must repeat its \
                     pressure ({} Pa), got {} Pa",
                    last.0 / DEG,
                    first.1,
                    last.1
                ));
            }
        }
        for w in pts.windows(2) {
            if w[1].0 - w[0].0 > MAX_TABLE_GAP + tol {
                return Err(format!(
                    "pressure table does not cover the cycle: gap of {:.3}° between {:.3}° and {:.3}° \
                     (at most {}° allowed)",
                    (w[1].0 - w[0].0) / DEG,
                    w[0].0 / DEG,
                    w[1].0 / DEG,
                    MAX_TABLE_GAP / DEG
                ));
            }
        }
        let wrap_gap = first.0 + CYCLE - pts[pts.len() - 1].0;
        if wrap_gap > MAX_TABLE_GAP + tol {
            return Err(format!(
                "pressure table does not cover the cycle: it runs from {:.3}° to {:.3}°, leaving a gap of \
                 {:.3}° across the end of the 720° cycle (at most {}° allowed)",
                first.0 / DEG,
                pts[pts.len() - 1].0 / DEG,
                wrap_gap / DEG,
                MAX_TABLE_GAP / DEG
            ));
        }
        // Wrap into [0, 4π) and rotate so that the angles increase from the smallest.
        for q in pts.iter_mut() {
            q.0 = wrap(q.0);
        }
        let start = (0..pts.len()).min_by(|&i, &j| pts[i].0.total_cmp(&pts[j].0)).unwrap();
        pts.rotate_left(start);
        if pts.windows(2).any(|w| w[1].0 <= w[0].0) {
            return Err("pressure table: two points fall on the same cycle angle after wrapping".into());
        }
        let angle: Vec<f64> = pts.iter().map(|q| q.0).collect();
        let p: Vec<f64> = pts.iter().map(|q| q.1).collect();
        let dp = pchip_slopes_periodic(&angle, &p);
        Ok(Self::from_nodes(angle, p, dp, None))
    }

    /// Parse a pressure table in CSV: a header naming the columns, then one point per line.
    /// Angle column `crank_angle_deg` (or `crank_angle_rad`); pressure column `pressure_bar`,
    /// `pressure_pa`/`pressure_Pa`, `pressure_kpa` or `pressure_mpa` (MPa). Header names are
    /// matched case-insensitively and other columns are ignored. Blank lines and lines starting
    /// with '#' are skipped. Returns (cycle angle rad, pressure Pa) for `from_table`.
    pub fn parse_csv(text: &str) -> Result<Vec<(f64, f64)>, String> {
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim_start_matches('\u{feff}').trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let (hline, header) = lines.next().ok_or("pressure CSV is empty: expected a header such as \
                                                  \"crank_angle_deg,pressure_bar\"")?;
        let names: Vec<String> = header.split(',').map(|s| s.trim().trim_matches('"').to_ascii_lowercase()).collect();
        let find = |cands: &[(&str, f64)]| {
            names.iter().enumerate().find_map(|(i, n)| cands.iter().find(|c| c.0 == n).map(|c| (i, c.1)))
        };
        let (ia, sa) = find(&[("crank_angle_deg", DEG), ("crank_angle_rad", 1.0)]).ok_or_else(|| {
            format!("pressure CSV line {hline}: no angle column in the header \"{header}\" (expected crank_angle_deg or crank_angle_rad)")
        })?;
        let (ip, sp) = find(&[("pressure_bar", 1e5), ("pressure_pa", 1.0), ("pressure_kpa", 1e3), ("pressure_mpa", 1e6)])
            .ok_or_else(|| {
                format!(
                    "pressure CSV line {hline}: no pressure column in the header \"{header}\" (expected \
                     pressure_bar, pressure_Pa, pressure_kPa or pressure_MPa)"
                )
            })?;
        let mut out = Vec::new();
        for (ln, line) in lines {
            let fields: Vec<&str> = line.split(',').map(|s| s.trim()).collect();
            let get = |i: usize, what: &str| -> Result<f64, String> {
                let s = fields.get(i).ok_or_else(|| format!("pressure CSV line {ln}: missing the {what} column"))?;
                s.parse::<f64>().map_err(|_| format!("pressure CSV line {ln}: {what} \"{s}\" is not a number"))
            };
            out.push((get(ia, &names[ia])? * sa, get(ip, &names[ip])? * sp));
        }
        if out.is_empty() {
            return Err("pressure CSV has a header but no data".into());
        }
        Ok(out)
    }

    /// `parse_csv` then `from_table`.
    pub fn from_csv(text: &str) -> Result<Self, String> {
        Self::from_table(&Self::parse_csv(text)?)
    }

    // ---------------------------------------------------------------------------------------
    // Models
    // ---------------------------------------------------------------------------------------

    /// The fired single-zone cycle (see the module notes). `speed_rad_s` is the crank speed the
    /// heat transfer is computed at; with heat transfer off it is not used.
    pub fn single_zone(geometry: &CrankGeometry, p: &SingleZone, speed_rad_s: f64) -> Result<Self, String> {
        build_single_zone(geometry, p, speed_rad_s, GRID_NODES, 1)
    }

    /// The motored cycle: `p` with no fuel.
    pub fn motored(geometry: &CrankGeometry, p: &SingleZone, speed_rad_s: f64) -> Result<Self, String> {
        let q = SingleZone { fuel_energy: 0.0, ..p.clone() };
        build_single_zone(geometry, &q, speed_rad_s, GRID_NODES, 1)
    }
}

/// Periodic PCHIP node slopes (Fritsch–Butland weighted harmonic mean; 0 at local extrema).
fn pchip_slopes_periodic(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let h = |k: usize| if k + 1 < n { x[k + 1] - x[k] } else { x[0] + CYCLE - x[n - 1] };
    let delta = |k: usize| (y[(k + 1) % n] - y[k]) / h(k);
    (0..n)
        .map(|k| {
            let km = (k + n - 1) % n;
            let (d0, d1) = (delta(km), delta(k));
            if d0 * d1 <= 0.0 {
                return 0.0;
            }
            let (h0, h1) = (h(km), h(k));
            let (w1, w2) = (2.0 * h1 + h0, h1 + 2.0 * h0);
            (w1 + w2) / (w1 / d0 + w2 / d1)
        })
        .collect()
}

/// The closed-cycle right-hand side.
struct FirstLaw<'a> {
    cyl: &'a Cylinder,
    sz: &'a SingleZone,
    omega: f64,
    v_ivc: f64,
    /// C1 S̄_p
    w_piston: f64,
    /// C2 V_d T_r/(p_r V_r)
    w_comb: f64,
}

impl<'a> FirstLaw<'a> {
    fn new(cyl: &'a Cylinder, sz: &'a SingleZone, omega: f64) -> Self {
        let v_ivc = cyl.volume(sz.intake_valve_close)[0];
        let mean_piston_speed = cyl.stroke() * omega / PI;
        FirstLaw {
            cyl,
            sz,
            omega,
            v_ivc,
            w_piston: WOSCHNI_C1 * mean_piston_speed,
            w_comb: WOSCHNI_C2 * cyl.swept_volume * sz.intake_temperature / (sz.intake_pressure * v_ivc),
        }
    }

    /// Gas temperature from the ideal gas law with the mass trapped at IVC.
    fn temperature(&self, p: f64, v: f64) -> f64 {
        self.sz.intake_temperature * p * v / (self.sz.intake_pressure * self.v_ivc)
    }

    /// dQ_wall/dθ, J/rad (positive from gas to wall).
    #[cfg(test)]
    fn wall_heat_rate(&self, theta: f64, p: f64, v: f64) -> f64 {
        self.wall_heat_rate_side(theta, p, v, false)
    }

    /// Whether θ counts as burning: after the start, or at it when the limit from the right is
    /// wanted (the first stage of a step that starts at θ_s, where a rate with m = 0 jumps).
    fn burning(&self, theta: f64, right: bool) -> bool {
        theta > self.sz.combustion_start || (right && theta == self.sz.combustion_start)
    }

    fn wall_heat_rate_side(&self, theta: f64, p: f64, v: f64, right: bool) -> f64 {
        if !self.sz.heat_transfer || p <= 0.0 {
            return 0.0;
        }
        let t = self.temperature(p, v);
        let mut w = self.w_piston;
        if self.burning(theta, right) {
            let p_mot = self.sz.intake_pressure * (self.v_ivc / v).powf(self.sz.gamma);
            w += self.w_comb * (p - p_mot).max(0.0);
        }
        let h = woschni_coefficient(self.cyl.geometry.bore, p, t, w);
        h * self.cyl.wall_area(v) * (t - self.sz.wall_temperature) / self.omega
    }

    /// dQ_comb/dθ, J/rad.
    fn combustion_rate(&self, theta: f64, right: bool) -> f64 {
        let s = self.sz;
        if !self.burning(theta, right) {
            return 0.0;
        }
        let y = (theta - s.combustion_start) / s.combustion_duration;
        let ym = y.powf(s.wiebe_m); // 0^0 = 1: the right limit for m = 0
        s.fuel_energy * s.wiebe_a * (s.wiebe_m + 1.0) / s.combustion_duration * ym * (-s.wiebe_a * ym * y).exp()
    }

    /// dp/dθ (at θ_s the limit from the left).
    fn rate(&self, theta: f64, p: f64) -> f64 {
        self.rate_side(theta, p, false)
    }

    fn rate_side(&self, theta: f64, p: f64, right: bool) -> f64 {
        let [v, dv] = self.cyl.volume(theta);
        let g = self.sz.gamma;
        (g - 1.0) / v * (self.combustion_rate(theta, right) - self.wall_heat_rate_side(theta, p, v, right))
            - g * p / v * dv
    }

    /// One classical RK4 step from (θ0, p) to θ1.
    fn rk4(&self, theta0: f64, p: f64, theta1: f64) -> f64 {
        let h = theta1 - theta0;
        let mid = theta0 + 0.5 * h;
        let k1 = self.rate_side(theta0, p, true);
        let k2 = self.rate(mid, p + 0.5 * h * k1);
        let k3 = self.rate(mid, p + 0.5 * h * k2);
        let k4 = self.rate(theta1, p + h * k3);
        p + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    }

    /// p at b from p at a by RK4 steps of at most h_max, with step boundaries at the combustion
    /// start θ_s and, over the first quarter of the burn, on the graded mesh
    /// θ_i = θ_s + L (i/n)^q, q = 4/(m+1) clamped to [1, 4], n = ⌈q L/h_max⌉: the burn rate
    /// behaves like y^m at the start, and the grading keeps RK4 fourth order for any m ≥ 0.
    fn integrate(&self, a: f64, p: f64, b: f64, h_max: f64) -> f64 {
        let s = self.sz.combustion_start;
        let len = (0.25 * self.sz.combustion_duration).min(self.sz.exhaust_valve_open - s);
        let q = (4.0 / (self.sz.wiebe_m + 1.0)).clamp(1.0, 4.0);
        let n = (q * len / h_max).ceil().max(1.0) as usize;
        let graded = |i: usize| s + len * (i as f64 / n as f64).powf(q);
        let mut p = p;
        let mut from = a;
        let mut go = |to: f64, p: &mut f64| {
            let span = to - from;
            if span <= 0.0 {
                return;
            }
            let steps = crate::physics::substeps(span, h_max);
            let h = span / steps as f64;
            for i in 0..steps {
                // The last step ends exactly at `to` (a breakpoint such as θ_s must not be
                // overshot by rounding: k4 there takes the limit from the left).
                let t0 = from + i as f64 * h;
                let t1 = if i + 1 == steps { to } else { from + (i + 1) as f64 * h };
                *p = self.rk4(t0, *p, t1);
            }
            from = to;
        };
        if s > a && s < b {
            go(s, &mut p);
        }
        if b > s && a < s + len {
            let mut i = if a <= s { 1 } else { (n as f64 * ((a - s) / len).powf(1.0 / q)) as usize };
            while i > 1 && graded(i - 1) > a {
                i -= 1;
            }
            while i <= n && graded(i) <= a {
                i += 1;
            }
            while i <= n && graded(i) < b {
                go(graded(i), &mut p);
                i += 1;
            }
        }
        go(b, &mut p);
        p
    }
}

/// The single-zone curve on `nodes` equally spaced nodes with `substeps` RK4 steps per node
/// interval.
fn build_single_zone(
    geometry: &CrankGeometry,
    sz: &SingleZone,
    speed_rad_s: f64,
    nodes: usize,
    substeps: usize,
) -> Result<CylinderPressure, String> {
    sz.validate()?;
    if sz.heat_transfer {
        if !(speed_rad_s.is_finite() && speed_rad_s > 0.0) {
            return Err(format!("speed_rad_s must be finite and > 0 for Woschni heat transfer, got {speed_rad_s}"));
        }
    } else if !speed_rad_s.is_finite() {
        return Err(format!("speed_rad_s must be finite, got {speed_rad_s}"));
    }
    let cyl = Cylinder::new(geometry, sz.compression_ratio)?;
    let law = FirstLaw::new(&cyl, sz, speed_rad_s);
    assert!(nodes.is_multiple_of(2) && nodes >= 720);
    let h = CYCLE / nodes as f64;
    let h_rk = h / substeps as f64;
    let half = nodes / 2;
    // Relative grid θ_j = −2π + j h, j = 0..nodes; node j is cycle node (j + nodes/2) mod nodes.
    let theta = |j: usize| -2.0 * PI + j as f64 * h;
    let p_in = sz.intake_pressure;
    let mut p_rel = vec![p_in; nodes];
    let mut dp_rel = vec![0.0; nodes];
    let (ivc, evo) = (sz.intake_valve_close, sz.exhaust_valve_open);
    let j0 = ((ivc + 2.0 * PI) / h - 1e-9).ceil() as usize;
    let mut th = ivc;
    let mut p = p_in;
    let mut j = j0;
    while theta(j) <= evo {
        p = law.integrate(th, p, theta(j), h_rk);
        th = theta(j);
        if !p.is_finite() {
            return Err(format!("single-zone integration failed at {:.2}° (pressure {p})", th / DEG));
        }
        p_rel[j] = p;
        dp_rel[j] = law.rate(th, p);
        j += 1;
    }
    let p_evo = law.integrate(th, p, evo, h_rk);
    let mut m_evo = law.rate(evo, p_evo);
    if !(p_evo.is_finite() && m_evo.is_finite()) {
        return Err(format!("single-zone integration failed at EVO (pressure {p_evo})"));
    }
    // Blowdown: Hermite from (EVO, p_evo, m_evo) to (EVO + Δ, p_in, 0), slope limited.
    let bd = sz.blowdown_duration;
    let drop = p_in - p_evo;
    if drop * m_evo > 0.0 && m_evo.abs() * bd > 3.0 * drop.abs() {
        m_evo = 3.0 * drop / bd;
    }
    while theta(j) < evo + bd {
        let t = (theta(j) - evo) / bd;
        let (v, d) = hermite(p_evo, m_evo, p_in, 0.0, bd, t);
        p_rel[j % nodes] = v;
        dp_rel[j % nodes] = d;
        j += 1;
    }
    let mut p_cyc = vec![0.0; nodes];
    let mut dp_cyc = vec![0.0; nodes];
    for j in 0..nodes {
        let k = (j + half) % nodes;
        p_cyc[k] = p_rel[j];
        dp_cyc[k] = dp_rel[j];
    }
    let angle = (0..nodes).map(|k| k as f64 * h).collect();
    Ok(CylinderPressure::from_nodes(angle, p_cyc, dp_cyc, Some(h)))
}

// ---------------------------------------------------------------------------------------------
// Calibration
// ---------------------------------------------------------------------------------------------

/// Find `fuel_energy` and `combustion_start` such that the single-zone curve peaks at
/// `target_peak_pa` at `target_angle_rad` (about firing TDC, measured from φ = 0), keeping every
/// other parameter of `base`. Damped Newton on the 2×2 system with a forward-difference
/// Jacobian; converges to 1e-7 in relative pressure and 1e-6 rad, and fails with a readable
/// error unless the result is within 0.1 % and 0.1°.
pub fn calibrate(
    geometry: &CrankGeometry,
    base: &SingleZone,
    speed_rad_s: f64,
    target_peak_pa: f64,
    target_angle_rad: f64,
) -> Result<SingleZone, String> {
    base.validate()?;
    if !(target_peak_pa.is_finite() && target_peak_pa > 0.0) {
        return Err(format!("target peak pressure must be finite and > 0, got {target_peak_pa}"));
    }
    if !target_angle_rad.is_finite() {
        return Err(format!("target peak angle must be finite, got {target_angle_rad}"));
    }
    let tdc = geometry.top_dead_centre();
    if !(target_angle_rad > tdc + 0.1 * DEG && target_angle_rad < base.exhaust_valve_open) {
        return Err(format!(
            "target peak angle {:.3}° must lie after top dead centre ({:.3}°) and before exhaust_valve_open ({:.3}°)",
            target_angle_rad / DEG,
            tdc / DEG,
            base.exhaust_valve_open / DEG
        ));
    }
    let motored = CylinderPressure::motored(geometry, base, speed_rad_s)?;
    if target_peak_pa <= motored.peak().1 * 1.001 {
        return Err(format!(
            "target peak {:.3} bar is not above the motored peak {:.3} bar: no fuel energy reaches it \
             (lower the compression ratio or the intake pressure)",
            target_peak_pa / 1e5,
            motored.peak().1 / 1e5
        ));
    }
    let cyl = Cylinder::new(geometry, base.compression_ratio)?;
    let lo = base.intake_valve_close + 1.0 * DEG;
    let hi = target_angle_rad - 0.1 * DEG;
    let clamp_start = |s: f64| s.max(lo).min(hi);
    let (mut q, mut s) = if base.fuel_energy > 0.0 {
        (base.fuel_energy, clamp_start(base.combustion_start))
    } else {
        // Start half a burn before the target; the energy a constant-volume rise from the
        // motored pressure to the target would take, doubled for the expansion.
        let s0 = clamp_start(target_angle_rad - 0.5 * base.combustion_duration);
        let v = cyl.volume(target_angle_rad)[0];
        let p_mot = motored.pressure(target_angle_rad);
        (2.0 * (target_peak_pa - p_mot) * v / (base.gamma - 1.0), s0)
    };
    let residual = |q: f64, s: f64| -> Result<[f64; 2], String> {
        let sz = SingleZone { fuel_energy: q, combustion_start: s, ..base.clone() };
        let (a, p) = CylinderPressure::single_zone(geometry, &sz, speed_rad_s)?.peak();
        Ok([p / target_peak_pa - 1.0, a - target_angle_rad])
    };
    // Merit function for the line search: 1 % of pressure weighs like 1° of angle.
    let norm = |r: [f64; 2]| (r[0] / 0.01).powi(2) + (r[1] / DEG).powi(2);
    let mut r = residual(q, s)?;
    for _ in 0..80 {
        if r[0].abs() < 1e-7 && r[1].abs() < 1e-6 {
            break;
        }
        let dq = 1e-5 * q;
        let ds = 1e-5;
        let rq = residual(q + dq, s)?;
        let rs = residual(q, s + ds)?;
        let j = [[(rq[0] - r[0]) / dq, (rs[0] - r[0]) / ds], [(rq[1] - r[1]) / dq, (rs[1] - r[1]) / ds]];
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        let (mut step_q, mut step_s) = if det.abs() > 1e-300 && det.is_finite() {
            ((-r[0] * j[1][1] + r[1] * j[0][1]) / det, (-r[1] * j[0][0] + r[0] * j[1][0]) / det)
        } else {
            // Singular: the peak does not follow combustion (still the compression peak).
            (if r[0] < 0.0 { 0.5 * q } else { -0.3 * q }, 0.0)
        };
        // Trust region, keeping the Newton direction (a descent direction of the norm): at most
        // ×2 / ÷2 in energy and 5° in start.
        let mut shrink = 1.0f64;
        if step_q > q {
            shrink = shrink.min(q / step_q);
        }
        if step_q < -0.5 * q {
            shrink = shrink.min(-0.5 * q / step_q);
        }
        if step_s.abs() > 5.0 * DEG {
            shrink = shrink.min(5.0 * DEG / step_s.abs());
        }
        step_q *= shrink;
        step_s *= shrink;
        let mut lambda = 1.0;
        let mut accepted = false;
        for _ in 0..12 {
            let (qn, sn) = (q + lambda * step_q, clamp_start(s + lambda * step_s));
            if let Ok(rn) = residual(qn, sn) {
                if norm(rn) < norm(r) {
                    q = qn;
                    s = sn;
                    r = rn;
                    accepted = true;
                    break;
                }
            }
            lambda *= 0.5;
        }
        if !accepted {
            break;
        }
    }
    if r[0].abs() > 1e-3 || r[1].abs() > 0.1 * DEG {
        return Err(format!(
            "calibration did not converge: peak off by {:.4} % and {:.4}° (fuel_energy {q:.3} J, combustion_start {:.3}°)",
            100.0 * r[0],
            r[1] / DEG,
            s / DEG
        ));
    }
    Ok(SingleZone { fuel_energy: q, combustion_start: s, ..base.clone() })
}

// ---------------------------------------------------------------------------------------------
// Tests
// ---------------------------------------------------------------------------------------------

#[cfg(test)]
mod tests {
    use super::*;

    fn geometry(r: f64, l: f64, bore: f64, pin: f64, crank: f64) -> CrankGeometry {
        CrankGeometry {
            crank_radius: r,
            conrod_length: l,
            pin_offset: pin,
            crank_offset: crank,
            bore,
            reciprocating_mass: 0.5,
            conrod_mass: 0.4,
            conrod_inertia: 1e-3,
            conrod_cg: 0.3 * l,
            crank_inertia: 0.1,
            gravity: 0.0,
        }
    }

    /// Honda CRF450R: bore 96 mm, stroke 62 mm, con-rod 107 mm, crank offset 7.5 mm.
    fn crf450r() -> CrankGeometry {
        geometry(0.031, 0.107, 0.096, 0.0, 7.5e-3)
    }
    /// Ricardo E6: bore 76.2 mm, stroke 111.1 mm, con-rod 241.3 mm (assumed).
    fn e6() -> CrankGeometry {
        geometry(0.1111 / 2.0, 0.2413, 0.0762, 0.0, 0.0)
    }
    /// Research Diesel: r 44 mm, con-rod 167.34 mm, bore 59.96 mm, pin offset 0.446 mm.
    fn diesel() -> CrankGeometry {
        geometry(0.044, 0.16734, 0.05996, 0.446e-3, 0.0)
    }
    fn rpm(n: f64) -> f64 {
        n * PI / 30.0
    }
    /// CRF450R base set: CR 12.5 (assumed), γ 1.35, 1 bar / 330 K at IVC, Wiebe 50°, a 5, m 2.
    fn crf_base(heat: bool) -> SingleZone {
        SingleZone { compression_ratio: 12.5, heat_transfer: heat, ..SingleZone::default() }
    }
    fn fired_crf() -> SingleZone {
        SingleZone { fuel_energy: 1200.0, combustion_start: -15.0 * DEG, ..crf_base(false) }
    }

    // ----- Wiebe --------------------------------------------------------------------------

    #[test]
    fn wiebe_burn_angles_match_the_analytic_inversion() {
        // θ_x = θs + Δθ (−ln(1−x)/a)^(1/(m+1)) against a bisection of wiebe_fraction, 1e-12 rad.
        for (s, d, a, m) in [(-0.2, 0.9, 5.0, 2.0), (0.1, 0.5, 6.9, 1.0), (-0.3, 1.2, 3.0, 0.5)] {
            for x in [0.1, 0.5, 0.9] {
                let analytic = s + d * (-(1.0f64 - x).ln() / a).powf(1.0 / (m + 1.0));
                let (mut lo, mut hi) = (s, s + 3.0 * d);
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if wiebe_fraction(mid, s, d, a, m) < x {
                        lo = mid
                    } else {
                        hi = mid
                    }
                }
                assert!((0.5 * (lo + hi) - analytic).abs() < 1e-12, "x = {x}: {lo} vs {analytic}");
                assert!((wiebe_fraction(analytic, s, d, a, m) - x).abs() < 1e-12);
            }
            assert_eq!(wiebe_fraction(s - 0.1, s, d, a, m), 0.0);
            assert_eq!(wiebe_rate(s - 0.1, s, d, a, m), 0.0);
            assert!((wiebe_fraction(s + d, s, d, a, m) - (1.0 - (-a).exp())).abs() < 1e-15);
        }
    }

    #[test]
    fn wiebe_peak_rate_is_the_analytic_maximum() {
        // d/dθ of the rate vanishes at y^(m+1) = m/(a(m+1)); the rate there is
        // a(m+1)/Δθ · y^m · exp(−m/(m+1)). Golden-section search of wiebe_rate: location to
        // 1e-7 rad, value to 1e-12 relative.
        for (s, d, a, m) in [(-0.2f64, 0.9f64, 5.0f64, 2.0f64), (0.0, 0.6, 6.9, 1.0), (0.1, 1.1, 4.0, 3.0)] {
            let y: f64 = (m / (a * (m + 1.0))).powf(1.0 / (m + 1.0));
            let theta_max = s + d * y;
            let rate_max = a * (m + 1.0) / d * y.powf(m) * (-m / (m + 1.0)).exp();
            let g = (5f64.sqrt() - 1.0) / 2.0;
            let (mut lo, mut hi) = (s, s + d);
            for _ in 0..200 {
                let (x1, x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
                if wiebe_rate(x1, s, d, a, m) < wiebe_rate(x2, s, d, a, m) {
                    lo = x1
                } else {
                    hi = x2
                }
            }
            assert!((0.5 * (lo + hi) - theta_max).abs() < 1e-7, "{lo} vs {theta_max}");
            let r = wiebe_rate(theta_max, s, d, a, m);
            assert!((r - rate_max).abs() < 1e-12 * rate_max, "{r} vs {rate_max}");
        }
    }

    #[test]
    fn wiebe_rate_integrates_to_the_fraction() {
        // Composite Simpson of the rate from θs, 4000 panels, against x_b: 1e-10.
        for (s, d, a, m) in [(-0.2, 0.9, 5.0, 2.0), (0.0, 0.6, 6.9, 1.0)] {
            for end in [s + 0.3 * d, s + d, s + 1.7 * d] {
                let n = 4000;
                let h = (end - s) / n as f64;
                let mut sum = wiebe_rate(s, s, d, a, m) + wiebe_rate(end, s, d, a, m);
                for i in 1..n {
                    sum += if i % 2 == 1 { 4.0 } else { 2.0 } * wiebe_rate(s + i as f64 * h, s, d, a, m);
                }
                let integral = sum * h / 3.0;
                let x = wiebe_fraction(end, s, d, a, m);
                assert!((integral - x).abs() < 1e-10, "{integral} vs {x}");
            }
        }
    }

    #[test]
    fn woschni_spot_value() {
        // h = 3.26 · 0.1^−0.2 · 5000^0.8 · 2000^−0.55 · 10^0.8
        //   = 3.26 · 1.5848932 · 910.28210 · 0.015290916 · 6.3095734 = 453.761 W/(m²K), 1e-6.
        let h = woschni_coefficient(0.1, 5.0e6, 2000.0, 10.0);
        let hand = 3.26 * 1.584893192 * 910.2821015 * 0.015290916 * 6.309573445;
        assert!((h - hand).abs() < 1e-6 * hand, "{h} vs {hand}");
        assert!((h - 453.761).abs() < 1e-3, "{h}");
        assert_eq!(woschni_coefficient(0.1, 0.0, 2000.0, 10.0), 0.0);
    }

    #[test]
    fn woschni_wall_heat_follows_the_documented_formula() {
        // dQ_wall/dθ = h A_w (T − T_w)/ω with T = T_r pV/(p_r V_r), A_w = 2A + πBV/A,
        // w = 2.28 S ω/π (+ 3.24e-3 V_d T_r/(p_r V_r)(p − p_r (V_r/V)^γ) after the start), written
        // out here with the literal constants; 1e-12 relative, before and after the start.
        let g = crf450r();
        let sz = SingleZone { heat_transfer: true, wall_temperature: 420.0, ..fired_crf() };
        let w = rpm(4250.0);
        let cyl = Cylinder::new(&g, sz.compression_ratio).unwrap();
        let law = FirstLaw::new(&cyl, &sz, w);
        let (pr, tr) = (sz.intake_pressure, sz.intake_temperature);
        let vr = cyl.volume(-PI)[0];
        let a = PI * 0.096 * 0.096 / 4.0;
        for (deg, p) in [(-30.0, 12e5), (20.0, 70e5)] {
            let th = deg * DEG;
            let v = cyl.volume(th)[0];
            let t = tr * p * v / (pr * vr);
            let mut gas = 2.28 * cyl.stroke() * w / PI;
            if th > sz.combustion_start {
                gas += 3.24e-3 * cyl.swept_volume * tr / (pr * vr) * (p - pr * (vr / v).powf(1.35));
            }
            let h = 3.26 * 0.096f64.powf(-0.2) * (p / 1e3).powf(0.8) * t.powf(-0.55) * gas.powf(0.8);
            let expect = h * (2.0 * a + PI * 0.096 * v / a) * (t - 420.0) / w;
            let got = law.wall_heat_rate(th, p, v);
            assert!((got / expect - 1.0).abs() < 1e-12, "{deg}°: {got} vs {expect}");
        }
        // Mean piston speed of the offset CRF450R: S slightly above 2r.
        assert!(cyl.stroke() > 0.062 && cyl.stroke() < 0.0622, "{}", cyl.stroke());
    }

    // ----- closed cycle ---------------------------------------------------------------------

    /// Closed-part nodes (θ about TDC, p, p') of a model curve.
    fn closed_nodes(c: &CylinderPressure, sz: &SingleZone) -> Vec<(f64, f64, f64)> {
        let (a, p, d) = c.nodes();
        let mut v: Vec<_> = (0..a.len())
            .map(|k| (about_firing_tdc(a[k]), p[k], d[k]))
            .filter(|n| n.0 >= sz.intake_valve_close && n.0 <= sz.exhaust_valve_open)
            .collect();
        v.sort_by(|x, y| x.0.total_cmp(&y.0));
        v
    }

    #[test]
    fn motored_adiabatic_cycle_is_isentropic() {
        // p V^γ = p_ivc V_ivc^γ at every closed node, 1e-6 relative, for zero and non-zero offsets.
        for g in [geometry(0.04, 0.14, 0.08, 0.0, 0.0), crf450r(), diesel()] {
            let sz = SingleZone { compression_ratio: 15.0, gamma: 1.38, ..SingleZone::default() };
            let c = CylinderPressure::motored(&g, &sz, rpm(3000.0)).unwrap();
            let cyl = Cylinder::new(&g, sz.compression_ratio).unwrap();
            let k0 = sz.intake_pressure * cyl.volume(sz.intake_valve_close)[0].powf(sz.gamma);
            let nodes = closed_nodes(&c, &sz);
            assert!(nodes.len() > 7000);
            for (th, p, _) in nodes {
                let k = p * cyl.volume(th)[0].powf(sz.gamma);
                assert!((k / k0 - 1.0).abs() < 1e-6, "p V^γ at {}°: {}", th / DEG, k / k0 - 1.0);
            }
            // The peak is at the geometric TDC (to 0.01°) and equals p_ivc (V_ivc/V_c)^γ (1e-6).
            let (a, p) = c.peak();
            assert!((a - g.top_dead_centre()).abs() < 0.01 * DEG, "{} vs {}", a / DEG, g.top_dead_centre() / DEG);
            let v_ivc = cyl.volume(sz.intake_valve_close)[0];
            let expect = sz.intake_pressure * (v_ivc / cyl.clearance_volume).powf(sz.gamma);
            assert!((p / expect - 1.0).abs() < 1e-6);
        }
    }

    #[test]
    fn motored_adiabatic_cycle_is_symmetric_about_tdc() {
        // Zero offsets: V(−θ) = V(θ), so p(−θ) = p(θ), 1e-6 relative, including the interpolated
        // curve between nodes and the open part.
        let g = geometry(0.04, 0.14, 0.08, 0.0, 0.0);
        let sz = SingleZone { compression_ratio: 11.0, ..SingleZone::default() };
        let c = CylinderPressure::motored(&g, &sz, rpm(2000.0)).unwrap();
        for i in 0..=3600 {
            let th = i as f64 * 0.0993 * DEG;
            let (a, b) = (c.pressure(th), c.pressure(-th));
            assert!((a / b - 1.0).abs() < 1e-6, "at ±{}°: {a} vs {b}", th / DEG);
        }
        // Offsets: the kinematics are not mirror-symmetric about TDC, so the symmetry that holds
        // is in volume: at the two angles either side of TDC with the same volume (found by
        // bisection) the pressures agree to 1e-6.
        let g = crf450r();
        let cyl = Cylinder::new(&g, sz.compression_ratio).unwrap();
        let c = CylinderPressure::motored(&g, &sz, rpm(4250.0)).unwrap();
        let tdc = g.top_dead_centre();
        for deg in [3.0, 20.0, 60.0, 120.0, 170.0] {
            let before = tdc - deg * DEG;
            let target = cyl.volume(before)[0];
            let (mut lo, mut hi) = (tdc, g.bottom_dead_centre());
            for _ in 0..100 {
                let mid = 0.5 * (lo + hi);
                if cyl.volume(mid)[0] < target {
                    lo = mid
                } else {
                    hi = mid
                }
            }
            let after = 0.5 * (lo + hi);
            if deg >= 20.0 {
                assert!((after - tdc - deg * DEG).abs() > 1e-4, "the offset makes the pair asymmetric in angle");
            }
            let (a, b) = (c.pressure(before), c.pressure(after));
            assert!((a / b - 1.0).abs() < 1e-6, "{deg}°: {a} vs {b}");
        }
    }

    /// Apparent heat release from the curve with the same γ, at each closed node:
    /// Q_app(θ) = (pV − p_ivc V_ivc)/(γ−1) + ∫ p dV (Simpson per node interval, midpoint from
    /// the interpolant).
    fn apparent_heat_release(c: &CylinderPressure, g: &CrankGeometry, sz: &SingleZone) -> Vec<(f64, f64)> {
        let cyl = Cylinder::new(g, sz.compression_ratio).unwrap();
        let nodes = closed_nodes(c, sz);
        let pv0 = sz.intake_pressure * cyl.volume(sz.intake_valve_close)[0];
        let mut work = 0.0;
        let mut out = Vec::new();
        let mut prev = sz.intake_valve_close;
        let f = |th: f64, p: f64| p * cyl.volume(th)[1];
        let mut f_prev = f(prev, sz.intake_pressure);
        for (th, p, _) in nodes {
            if th > prev {
                let mid = 0.5 * (prev + th);
                let f_here = f(th, p);
                work += (th - prev) / 6.0 * (f_prev + 4.0 * f(mid, c.pressure(mid)) + f_here);
                f_prev = f_here;
            }
            prev = th;
            out.push((th, (p * cyl.volume(th)[0] - pv0) / (sz.gamma - 1.0) + work));
        }
        out
    }

    #[test]
    fn fired_cycle_apparent_heat_release_recovers_the_wiebe_law() {
        // Adiabatic: Q_app(θ) = Q_fuel x_b(θ) at every closed node to 1e-4 Q_fuel.
        let g = crf450r();
        let sz = fired_crf();
        let c = CylinderPressure::single_zone(&g, &sz, rpm(4250.0)).unwrap();
        let mut worst = 0.0f64;
        for (th, q) in apparent_heat_release(&c, &g, &sz) {
            let x = wiebe_fraction(th, sz.combustion_start, sz.combustion_duration, sz.wiebe_a, sz.wiebe_m);
            worst = worst.max((q - sz.fuel_energy * x).abs());
        }
        assert!(worst < 1e-4 * sz.fuel_energy, "worst {worst} J");
        assert!(c.peak().1 > 50e5 && c.peak().0 > 0.0, "{:?}", c.peak());
    }

    #[test]
    fn fired_cycle_with_woschni_balances_the_wall_heat() {
        // With heat transfer: Q_app = Q_fuel x_b − Q_wall, Q_wall = ∫ dQ_wall/dθ from the curve
        // (trapezoid on the nodes), to 1e-4 Q_fuel. And a plausible loss: 5–35 % of the fuel
        // energy by EVO, a lower peak than adiabatic.
        let g = crf450r();
        let sz = SingleZone { heat_transfer: true, wall_temperature: 420.0, ..fired_crf() };
        let w = rpm(4250.0);
        let c = CylinderPressure::single_zone(&g, &sz, w).unwrap();
        let cyl = Cylinder::new(&g, sz.compression_ratio).unwrap();
        let law = FirstLaw::new(&cyl, &sz, w);
        let release = apparent_heat_release(&c, &g, &sz);
        let mut q_wall = 0.0;
        let mut prev: Option<(f64, f64)> = None;
        let mut worst = 0.0f64;
        for (th, q) in release.iter().copied() {
            let rate = law.wall_heat_rate(th, c.pressure(th), cyl.volume(th)[0]);
            if let Some((t0, r0)) = prev {
                // Simpson with the midpoint for accuracy.
                let mid = 0.5 * (t0 + th);
                let rm = law.wall_heat_rate(mid, c.pressure(mid), cyl.volume(mid)[0]);
                q_wall += (th - t0) / 6.0 * (r0 + 4.0 * rm + rate);
            }
            prev = Some((th, rate));
            let x = wiebe_fraction(th, sz.combustion_start, sz.combustion_duration, sz.wiebe_a, sz.wiebe_m);
            worst = worst.max((q - (sz.fuel_energy * x - q_wall)).abs());
        }
        assert!(worst < 1e-4 * sz.fuel_energy, "worst {worst} J");
        let loss = q_wall / sz.fuel_energy;
        assert!(loss > 0.05 && loss < 0.35, "wall loss fraction {loss}");
        let adiabatic = CylinderPressure::single_zone(&g, &fired_crf(), w).unwrap();
        assert!(c.peak().1 < adiabatic.peak().1);
    }

    #[test]
    fn integration_converges_with_the_step() {
        // Halving the RK4 step (same grid), halving the grid spacing, and doubling it change the
        // peak by less than 1e-6 relative and its angle by less than 1e-4°: fired with and
        // without Woschni, m = 2, 1, 0.5 and 0 (a burn rate that jumps at the start), with the
        // start on a node (−15°) and between nodes (−15.013°).
        let g = crf450r();
        let mut cases = vec![fired_crf(), SingleZone { heat_transfer: true, ..fired_crf() }];
        for m in [1.0, 0.5, 0.0] {
            for start in [-15.0, -15.013] {
                cases.push(SingleZone { wiebe_m: m, combustion_start: start * DEG, heat_transfer: m == 0.0, ..fired_crf() });
            }
        }
        for sz in cases {
            let w = rpm(6250.0);
            let a = build_single_zone(&g, &sz, w, GRID_NODES, 1).unwrap().peak();
            let b = build_single_zone(&g, &sz, w, GRID_NODES, 2).unwrap().peak();
            let c = build_single_zone(&g, &sz, w, 2 * GRID_NODES, 1).unwrap().peak();
            let d = build_single_zone(&g, &sz, w, GRID_NODES / 2, 1).unwrap().peak();
            for (x, y) in [(a, b), (a, c), (d, a)] {
                assert!((x.1 / y.1 - 1.0).abs() < 1e-6, "m = {}: {x:?} vs {y:?}", sz.wiebe_m);
                assert!((x.0 - y.0).abs() < 1e-4 * DEG, "m = {}: {x:?} vs {y:?}", sz.wiebe_m);
            }
        }
    }

    #[test]
    fn curve_is_c1_and_continuous_through_evo_and_blowdown() {
        // derivative() against central differences of pressure() everywhere (1e-5 of the peak
        // pressure per rad), continuity at EVO and IVC (1e-6 relative), intake pressure after the
        // blowdown, no pressure below it in the blowdown.
        let g = crf450r();
        // EVO at 60° with a 120° blowdown has an expansion slope steeper than 3(p_EVO − p_in)/Δ:
        // the limited slope keeps the blowdown monotone and above the intake pressure.
        for (evo, bd) in [(PI, 40.0 * DEG), (130.0 * DEG, 40.0 * DEG), (60.0 * DEG, 120.0 * DEG)] {
            let sz = SingleZone { exhaust_valve_open: evo, blowdown_duration: bd, heat_transfer: true, ..fired_crf() };
            let c = CylinderPressure::single_zone(&g, &sz, rpm(4250.0)).unwrap();
            let pk = c.peak().1;
            let h = 1e-6;
            for i in 0..7200 {
                let x = i as f64 * 0.1 * DEG + 0.0137;
                let fd = (c.pressure(x + h) - c.pressure(x - h)) / (2.0 * h);
                assert!((c.derivative(x) - fd).abs() < 1e-5 * pk, "at {}°", x / DEG);
            }
            for at in [evo, CYCLE + sz.intake_valve_close] {
                let (a, b) = (c.pressure(at - 1e-9), c.pressure(at + 1e-9));
                assert!((a / b - 1.0).abs() < 1e-6);
            }
            let p_evo = c.pressure(evo);
            assert!(p_evo > 2.0 * sz.intake_pressure, "{p_evo}");
            for i in 0..=(bd / DEG * 10.0).round() as usize {
                let x = evo + i as f64 * 0.1 * DEG;
                assert!(c.pressure(x) >= sz.intake_pressure * (1.0 - 1e-12));
                assert!(c.pressure(x) <= p_evo * (1.0 + 1e-12));
                assert!(i == 0 || c.pressure(x) <= c.pressure(x - 0.1 * DEG) * (1.0 + 1e-12), "monotone blowdown");
            }
            for deg in [1.0, 60.0, 200.0] {
                assert!((c.pressure(evo + bd + deg * DEG) / sz.intake_pressure - 1.0).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn bad_parameters_are_refused_by_name() {
        let g = crf450r();
        let w = rpm(4250.0);
        let base = fired_crf();
        let cases: Vec<(SingleZone, &str)> = vec![
            (SingleZone { compression_ratio: 1.0, ..base.clone() }, "compression_ratio"),
            (SingleZone { gamma: 1.0, ..base.clone() }, "gamma"),
            (SingleZone { gamma: f64::NAN, ..base.clone() }, "gamma"),
            (SingleZone { fuel_energy: -1.0, ..base.clone() }, "fuel_energy"),
            (SingleZone { combustion_duration: 0.0, ..base.clone() }, "combustion_duration"),
            (SingleZone { intake_pressure: f64::NAN, ..base.clone() }, "intake_pressure"),
            (SingleZone { intake_temperature: -3.0, ..base.clone() }, "intake_temperature"),
            (SingleZone { wiebe_a: 0.0, ..base.clone() }, "wiebe_a"),
            (SingleZone { wiebe_m: -0.5, ..base.clone() }, "wiebe_m"),
            (SingleZone { exhaust_valve_open: 7.0, ..base.clone() }, "exhaust_valve_open"),
            (SingleZone { intake_valve_close: 0.5, ..base.clone() }, "intake_valve_close"),
            (SingleZone { combustion_start: 3.5, ..base.clone() }, "combustion_start"),
            (SingleZone { blowdown_duration: 9.0, ..base.clone() }, "blowdown_duration"),
            (SingleZone { wall_temperature: 0.0, ..base.clone() }, "wall_temperature"),
        ];
        for (sz, name) in cases {
            let e = CylinderPressure::single_zone(&g, &sz, w).unwrap_err();
            assert!(e.contains(name), "{name}: {e}");
        }
        let heat = SingleZone { heat_transfer: true, ..base.clone() };
        assert!(CylinderPressure::single_zone(&g, &heat, 0.0).unwrap_err().contains("speed"));
        let bad = CrankGeometry { bore: f64::NAN, ..g };
        assert!(CylinderPressure::single_zone(&bad, &base, w).unwrap_err().contains("bore"));
        // Calibration targets.
        assert!(calibrate(&g, &base, w, 20e5, 20.0 * DEG).unwrap_err().contains("motored peak"));
        assert!(calibrate(&g, &base, w, 80e5, -5.0 * DEG).unwrap_err().contains("after top dead centre"));
        assert!(calibrate(&g, &base, w, f64::NAN, 20.0 * DEG).unwrap_err().contains("target peak"));
    }

    // ----- tables -------------------------------------------------------------------------

    fn synthetic_table(step_deg: f64, from_deg: f64) -> Vec<(f64, f64)> {
        let n = (720.0 / step_deg).round() as usize;
        (0..n)
            .map(|i| {
                let deg = from_deg + i as f64 * step_deg;
                let th = deg * DEG;
                (th, 1e5 + 60e5 * (-((about_firing_tdc(th) - 0.2) / 0.35).powi(2)).exp() + 2e4 * (0.5 * th).sin())
            })
            .collect()
    }

    #[test]
    fn table_passes_through_its_points_and_is_periodic_c1() {
        for (step, from) in [(1.0, 0.0), (2.5, -360.0), (0.7, 0.3)] {
            let pts = synthetic_table(step, from);
            let c = CylinderPressure::from_table(&pts).unwrap();
            for &(a, p) in &pts {
                assert_eq!(c.pressure(a), p, "at {}°", a / DEG);
                assert!((c.pressure(a + CYCLE) - p).abs() < 1e-12 * p, "periodic at {}°", a / DEG);
            }
            // Periodic and C¹ across 4π (1e-9 relative / 1e-6 of the peak per rad) and at every node.
            let e = 1e-10;
            assert!((c.pressure(CYCLE - e) / c.pressure(e) - 1.0).abs() < 1e-9);
            let pk = c.peak().1;
            assert!((c.derivative(CYCLE - e) - c.derivative(e)).abs() < 1e-6 * pk);
            for &(a, _) in &pts {
                assert!((c.derivative(a - e) - c.derivative(a + e)).abs() < 1e-6 * pk, "C¹ at {}°", a / DEG);
            }
            assert!((c.pressure(-1.0) - c.pressure(CYCLE - 1.0)).abs() < 1e-9 * pk);
            // Monotone interpolant: never above the largest point nor below the smallest.
            let (lo, hi) = pts.iter().fold((f64::MAX, 0.0f64), |m, q| (m.0.min(q.1), m.1.max(q.1)));
            for i in 0..20000 {
                let p = c.pressure(i as f64 * CYCLE / 20000.0);
                assert!(p >= lo && p <= hi);
            }
        }
        // A closing point at 720° equal to the one at 0° is accepted and dropped.
        let mut pts = synthetic_table(1.0, 0.0);
        pts.push((CYCLE, pts[0].1));
        assert!(CylinderPressure::from_table(&pts).is_ok());
    }

    #[test]
    fn bad_tables_are_refused_readably() {
        let good = synthetic_table(1.0, 0.0);
        let err = |pts: &[(f64, f64)]| CylinderPressure::from_table(pts).unwrap_err();
        // Not covering the cycle: ends at 700°, starts late, a hole inside.
        assert!(err(&good[..701]).contains("does not cover the cycle"));
        assert!(err(&good[10..]).contains("does not cover the cycle"));
        let mut holed = good.clone();
        holed.drain(100..110);
        assert!(err(&holed).contains("gap of 11.000°"));
        assert!(err(&good[..50]).contains("at least 144"));
        // Non-monotone, repeated, too long.
        let mut swapped = good.clone();
        swapped.swap(20, 21);
        assert!(err(&swapped).contains("strictly increasing"));
        let mut long = good.clone();
        long.push((CYCLE + 0.5 * DEG, 1e5));
        assert!(err(&long).contains("more than one 720° cycle"));
        let mut closing = good.clone();
        closing.push((CYCLE, 7e5));
        assert!(err(&closing).contains("must repeat"));
        // Negative and NaN pressure, NaN angle.
        let mut neg = good.clone();
        neg[5].1 = -1.0;
        assert!(err(&neg).contains("point 6") && err(&neg).contains(">= 0"));
        let mut nan = good.clone();
        nan[7].1 = f64::NAN;
        assert!(err(&nan).contains("finite"));
        let mut nan_a = good.clone();
        nan_a[3].0 = f64::NAN;
        assert!(err(&nan_a).contains("angle is not finite"));
    }

    #[test]
    fn csv_tables_parse_with_bar_and_pa_headers() {
        let bar = "# CRF450R indicated pressure\n\ncrank_angle_deg,pressure_bar\n0,30.5\n# mid\n1.5, 31\n720,30.5\n";
        let v = CylinderPressure::parse_csv(bar).unwrap();
        assert_eq!(v.len(), 3);
        assert_eq!(v[1], (1.5 * DEG, 31e5));
        let pa = "\u{feff}time_s,Pressure_Pa,crank_angle_deg\n0.1,101325,-360\n0.2,2e6,10\n";
        let v = CylinderPressure::parse_csv(pa).unwrap();
        assert_eq!(v, vec![(-360.0 * DEG, 101325.0), (10.0 * DEG, 2e6)]);
        let v = CylinderPressure::parse_csv("crank_angle_deg,pressure_pa\n5,7\n").unwrap();
        assert_eq!(v, vec![(5.0 * DEG, 7.0)]);
        assert!(CylinderPressure::parse_csv("angle,p\n0,1\n").unwrap_err().contains("no angle column"));
        assert!(CylinderPressure::parse_csv("crank_angle_deg,p\n0,1\n").unwrap_err().contains("no pressure column"));
        let e = CylinderPressure::parse_csv("crank_angle_deg,pressure_bar\n0,1\n2,x\n").unwrap_err();
        assert!(e.contains("line 3") && e.contains("\"x\""), "{e}");
        assert!(CylinderPressure::parse_csv("crank_angle_deg,pressure_bar\n0\n").unwrap_err().contains("missing"));
        assert!(CylinderPressure::parse_csv("# only\n").unwrap_err().contains("empty"));
        // Round trip: a table written from a model curve at 1° reproduces it between points to 0.5 %.
        let g = crf450r();
        let model = CylinderPressure::single_zone(&g, &fired_crf(), rpm(4250.0)).unwrap();
        let mut text = String::from("crank_angle_deg,pressure_bar\n");
        for i in 0..=720 {
            text += &format!("{i},{:.6}\n", model.pressure(i as f64 * DEG) / 1e5);
        }
        let table = CylinderPressure::from_csv(&text).unwrap();
        for i in 0..720 {
            let x = (i as f64 + 0.5) * DEG;
            assert!((table.pressure(x) - model.pressure(x)).abs() < 5e-3 * model.peak().1);
        }
        assert!((table.peak().1 / model.peak().1 - 1.0).abs() < 2e-3);
    }

    #[test]
    fn pressure_model_index_and_build() {
        let g = crf450r();
        let fired = PressureModel::SingleZone(fired_crf());
        let motored = PressureModel::Motored(fired_crf());
        let table = PressureModel::Table(synthetic_table(1.0, 0.0));
        assert_eq!([table.index(), fired.index(), motored.index()], [0, 1, 2]);
        let w = rpm(4250.0);
        let pm = motored.build(&g, w).unwrap().peak().1;
        let pf = fired.build(&g, w).unwrap().peak().1;
        assert!(pf > 2.0 * pm);
        assert!(table.build(&g, w).is_ok());
        // Issue 20: a charge of 1e-300 Pa or 1e-300 K gives no working cylinder, refused by name.
        // (With Woschni heat transfer the integration left every physical range: nodes of
        // −4.7e275 Pa and 5.8e226 Pa.)
        let hot = SingleZone { heat_transfer: true, ..fired_crf() };
        for z in [SingleZone { intake_pressure: 1e-300, ..hot.clone() }, SingleZone { intake_temperature: 1e-300, ..hot }] {
            let refused = PressureModel::SingleZone(z).build(&g, w).unwrap_err();
            assert!(refused.contains("describe no working cylinder") || refused.contains("integration failed"), "{refused}");
        }
        let bound = fired_crf().pressure_bound(&g, true).unwrap();
        assert!(pf < bound && pm < fired_crf().pressure_bound(&g, false).unwrap(), "{pf} {pm} {bound}");
    }

    // ----- calibration --------------------------------------------------------------------

    fn check_calibration(g: &CrankGeometry, base: &SingleZone, speed: f64, peak: f64, angle_deg: f64) -> SingleZone {
        let sz = calibrate(g, base, speed, peak, angle_deg * DEG).unwrap();
        let (a, p) = CylinderPressure::single_zone(g, &sz, speed).unwrap().peak();
        assert!((p / peak - 1.0).abs() < 1e-3, "peak {p} vs {peak}");
        assert!((a - angle_deg * DEG).abs() < 0.1 * DEG, "angle {} vs {angle_deg}", a / DEG);
        sz
    }

    #[test]
    fn calibration_reaches_the_crf450r_targets() {
        // 80 bar at 23° (4250 rpm) and 92 bar at 15° (6250 rpm), 0.1 % and 0.1°, with and without
        // heat transfer, and from a poor start (fuel 300 J at −40°).
        let g = crf450r();
        for heat in [false, true] {
            let base = crf_base(heat);
            let a = check_calibration(&g, &base, rpm(4250.0), 80e5, 23.0);
            let b = check_calibration(&g, &base, rpm(6250.0), 92e5, 15.0);
            assert!(a.fuel_energy > 300.0 && a.fuel_energy < 3000.0);
            assert!(b.combustion_start < a.combustion_start + 10.0 * DEG);
        }
        let poor = SingleZone { fuel_energy: 300.0, combustion_start: -40.0 * DEG, ..crf_base(true) };
        check_calibration(&g, &poor, rpm(4250.0), 80e5, 23.0);
    }

    #[test]
    fn calibration_reaches_the_e6_and_diesel_targets() {
        check_calibration(&e6(), &e6_base(true), rpm(1800.0), 35e5, 15.0);
        check_calibration(&diesel(), &diesel_base(true), rpm(3500.0), 70e5, 8.0);
    }

    /// Ricardo E6: CR 8 (assumed), otherwise the defaults.
    fn e6_base(heat: bool) -> SingleZone {
        SingleZone { compression_ratio: 8.0, heat_transfer: heat, ..SingleZone::default() }
    }
    /// Research Diesel: CR 18 (assumed), otherwise the defaults.
    fn diesel_base(heat: bool) -> SingleZone {
        SingleZone { compression_ratio: 18.0, heat_transfer: heat, ..SingleZone::default() }
    }

    #[test]
    #[ignore]
    fn print_calibrated_parameter_sets() {
        // cargo test --lib cylinder_pressure -- --ignored --nocapture
        type Case = (&'static str, CrankGeometry, fn(bool) -> SingleZone, f64, f64, f64);
        let cases: Vec<Case> = vec![
            ("CRF450R 4250 rpm", crf450r(), crf_base, 4250.0, 80e5, 23.0),
            ("CRF450R 6250 rpm", crf450r(), crf_base, 6250.0, 92e5, 15.0),
            ("Ricardo E6 1800 rpm", e6(), e6_base, 1800.0, 35e5, 15.0),
            ("Research Diesel 3500 rpm", diesel(), diesel_base, 3500.0, 70e5, 8.0),
        ];
        for (name, g, base, n, peak, angle) in cases {
            for heat in [true, false] {
                let w = rpm(n);
                let sz = calibrate(&g, &base(heat), w, peak, angle * DEG).unwrap();
                let c = CylinderPressure::single_zone(&g, &sz, w).unwrap();
                let cyl = Cylinder::new(&g, sz.compression_ratio).unwrap();
                let work = c.indicated_work(&cyl);
                let motored = CylinderPressure::motored(&g, &sz, w).unwrap().peak();
                println!(
                    "{name:26} woschni={heat:5}: fuel_energy = {:.3} J, combustion_start = {:.4}° \
                     (duration {:.0}°, a {}, m {}, CR {}, γ {}, p_ivc {} bar, T_ivc {} K, T_wall {} K) \
                     → peak {:.4} bar at {:.4}°; motored peak {:.3} bar at {:.3}°; V_d = {:.2} cm³; \
                     W_i = {:.1} J, IMEP = {:.3} bar, mean indicated torque = {:.2} N·m",
                    sz.fuel_energy,
                    sz.combustion_start / DEG,
                    sz.combustion_duration / DEG,
                    sz.wiebe_a,
                    sz.wiebe_m,
                    sz.compression_ratio,
                    sz.gamma,
                    sz.intake_pressure / 1e5,
                    sz.intake_temperature,
                    sz.wall_temperature,
                    c.peak().1 / 1e5,
                    c.peak().0 / DEG,
                    motored.1 / 1e5,
                    motored.0 / DEG,
                    cyl.swept_volume * 1e6,
                    work,
                    work / cyl.swept_volume / 1e5,
                    work / CYCLE
                );
            }
        }
    }
}
