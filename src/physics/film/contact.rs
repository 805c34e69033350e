//! Rough-surface contact and mixed lubrication shared by the skirt and the rings: the
//! Greenwood–Tripp asperity load and contact area, and the Patir–Cheng average-flow and
//! shear-stress factors.
//!
//! # Greenwood–Tripp (Greenwood & Tripp 1970–71)
//!
//! Two rough surfaces with a Gaussian distribution of summit heights, composite rms roughness σ,
//! summit density η and summit radius β, at a mean separation h (λ = h/σ the Stribeck oil-film
//! parameter), carry a nominal asperity pressure and a real contact area per nominal area
//!
//! ```text
//!   p_a(λ)   = K · E' · F_{5/2}(λ),        K = (16√2 π / 15) (ηβσ)² √(σ/β)          (GT-1)
//!   A_a/A(λ) = π² (ηβσ)² · F_2(λ)                                                  (GT-2)
//!   F_n(λ)   = (2π)^{-1/2} ∫_λ^∞ (s − λ)^n e^{−s²/2} ds                             (GT-3)
//! ```
//!
//! with E' the composite modulus, 2/E' = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂. The integrals are
//! evaluated exactly, not by the (4 − λ)^6.8 fit: F_0, F_1, F_2 in closed form through the
//! normal tail Q(λ) = ½ erfc(λ/√2) and density φ(λ),
//!
//! ```text
//!   F_0 = Q,   F_1 = φ − λQ,   F_2 = (1 + λ²) Q − λ φ,
//! ```
//!
//! and the half orders F_{1/2}, F_{3/2}, F_{5/2} by quadrature, tabulated once; F_{3/2} and F_{5/2}
//! are interpolated by cubic Hermite polynomials that use the exact derivative dF_n/dλ = −n F_{n−1}. Past the
//! table the asymptotic series F_n(λ) ≈ Γ(n+1) φ(λ) λ^{−(n+1)} Σ_k (−1)^k (n+1)…(n+2k)/(2^k k!)
//! λ^{−2k} is used (λ ≥ 14, where it is exact to ~1e−9 and F_{5/2} < 1e−44).
//!
//! # Patir–Cheng average flow (Patir & Cheng 1978, 1979)
//!
//! The average Reynolds equation for rough surfaces,
//!
//! ```text
//!   ∇·(φ_x h³/(12µ) ∇p̄) = (U₁ + U₂)/2 · ∂h̄_T/∂x + (U₁ − U₂)/2 · σ ∂φ_s/∂x + ∂h̄_T/∂t,   (PC-1)
//! ```
//!
//! with h the nominal gap, h̄_T the mean local gap (`expected_gap`), the pressure-flow factor φ_x
//! and the shear-flow factor φ_s = (σ₁/σ)² Φ_s(H) − (σ₂/σ)² Φ_s(H), Φ_s the factor of a
//! single rough surface (`shear_flow_factor`); the sign term says that each surface's roughness
//! drags fluid with it. The mean viscous shear stress on a surface is
//!
//! ```text
//!   τ̄ = µ (U₂ − U₁)/h · (φ_f ± φ_fs) ± φ_fp · (h/2) ∂p̄/∂x                              (PC-2)
//! ```
//!
//! (φ_fs with the sign of (σ₁² − σ₂²)/σ² seen from the surface in question). The factors here are
//! Patir & Cheng's fits for isotropic roughness (surface pattern parameter γ = 1), as functions
//! of H = h/σ: φ_x = 1 − 0.9 e^{−0.56 H}; Φ_s = 1.899 H^0.98 e^{−0.92 H + 0.05 H²} (H ≤ 5),
//! 1.126 e^{−0.25 H} (H > 5); φ_fs = 11.1 H^2.31 e^{−2.38 H + 0.11 H²} (H < 7), 0 beyond;
//! φ_fp = 1 − 1.40 e^{−0.66 H}; φ_f from the Gaussian gap distribution (Patir & Cheng 1979,
//! eq. for φ_f with ε* = 1/300). The fits are stated for H > 0.5; below that they are held at
//! their H = 0.5 value (the film is then mostly asperity contact, and the held values keep the
//! flow conductance positive and the friction factors finite).

use std::f64::consts::{PI, SQRT_2};
use std::sync::OnceLock;

/// Standard normal density φ(λ).
fn normal_density(lambda: f64) -> f64 {
    (-0.5 * lambda * lambda).exp() / (2.0 * PI).sqrt()
}

/// Standard normal upper tail Q(λ) = P(s > λ).
pub(crate) fn normal_tail(lambda: f64) -> f64 {
    0.5 * libm::erfc(lambda / SQRT_2)
}

/// F_n(λ) (GT-3) by quadrature, for any order n ≥ 0: exact to ~1e−12 relative, but costs a few
/// thousand exponentials. With s − λ = u² the integrand 2u^{2n+1} φ(u² + λ) is smooth at u = 0
/// for every n ≥ 0 and is integrated by Simpson's rule up to where φ has fallen below e^{−40}.
pub fn greenwood_tripp_integral(n: f64, lambda: f64) -> f64 {
    simpson_integral(n, lambda, 4000)
}

/// (GT-3) by Simpson's rule with `intervals` (even) panels in u.
fn simpson_integral(n: f64, lambda: f64, intervals: usize) -> f64 {
    assert!(n >= 0.0, "Greenwood–Tripp integral of negative order");
    // (u² + λ)²/2 − (min over u of the same) ≥ 40 at u = U.
    let u2_max = if lambda >= 0.0 { -lambda + (lambda * lambda + 80.0).sqrt() } else { -lambda + 80f64.sqrt() };
    let u_max = u2_max.sqrt();
    let du = u_max / intervals as f64;
    // u^{2n+1} by multiplication where the power is whole (the half orders: 2, 4, 6), which
    // makes the half-order table, built at a film's first use, several times cheaper.
    let m = 2.0 * n + 1.0;
    let power = |u: f64| if m.fract() == 0.0 && m <= 16.0 { u.powi(m as i32) } else { u.powf(m) };
    let f = |u: f64| 2.0 * power(u) * normal_density(u * u + lambda);
    let mut sum = f(0.0) + f(u_max);
    for i in 1..intervals {
        sum += if i % 2 == 1 { 4.0 } else { 2.0 } * f(i as f64 * du);
    }
    sum * du / 3.0
}

/// F_2(λ) in closed form.
pub fn f_2(lambda: f64) -> f64 {
    (1.0 + lambda * lambda) * normal_tail(lambda) - lambda * normal_density(lambda)
}

/// F_1(λ) in closed form.
pub fn f_1(lambda: f64) -> f64 {
    normal_density(lambda) - lambda * normal_tail(lambda)
}

const TABLE_START: f64 = -4.0;
const TABLE_END: f64 = 14.0;
const TABLE_SPACING: f64 = 0.01;

/// F_{1/2}, F_{3/2}, F_{5/2} at λ = TABLE_START + i·TABLE_SPACING.
struct HalfOrderTable {
    f: [Vec<f64>; 3],
}

fn half_order_table() -> &'static HalfOrderTable {
    static TABLE: OnceLock<HalfOrderTable> = OnceLock::new();
    TABLE.get_or_init(|| {
        let nodes = ((TABLE_END - TABLE_START) / TABLE_SPACING).round() as usize + 1;
        // 600 panels resolve the smooth integrand to ~1e−11; the table costs ~1e6 exponentials once.
        let column = |n: f64| (0..nodes).map(|i| simpson_integral(n, TABLE_START + i as f64 * TABLE_SPACING, 600)).collect();
        HalfOrderTable { f: [column(0.5), column(1.5), column(2.5)] }
    })
}

/// From here on φ(λ) = e^{−λ²/2}/√(2π) is 0 in f64 (e^x underflows to 0 below x ≈ −745.13), and
/// with it the asymptotic series: F_n(λ) = 0 exactly, without the series' power and
/// exponential (a skirt film's nodes mostly lie here, at h/σ of 20 to 300).
const UNDERFLOW_LAMBDA: f64 = 38.61;

/// Γ(n + 1) for the half orders 1/2, 3/2, 5/2.
fn gamma_of_order_plus_one(order: usize) -> f64 {
    let sqrt_pi = PI.sqrt();
    [sqrt_pi / 2.0, 3.0 * sqrt_pi / 4.0, 15.0 * sqrt_pi / 8.0][order]
}

/// The asymptotic series of F_n(λ) for large λ (repeated integration by parts of GT-3).
fn asymptotic(n: f64, gamma: f64, lambda: f64) -> f64 {
    let inv2 = 1.0 / (lambda * lambda);
    let mut term = 1.0;
    let mut sum = 1.0;
    for k in 1..=6 {
        let k = k as f64;
        term *= -(n + 2.0 * k - 1.0) * (n + 2.0 * k) / (2.0 * k) * inv2;
        sum += term;
    }
    gamma * normal_density(lambda) * lambda.powf(-(n + 1.0)) * sum
}

/// F_{order + 1/2}(λ) for order 1, 2 (n = 3/2, 5/2), interpolated with the derivative
/// −n F_{n−1} from the next lower column.
fn half_order(order: usize, lambda: f64) -> f64 {
    debug_assert!(order == 1 || order == 2);
    let n = order as f64 + 0.5;
    if lambda.is_nan() {
        return f64::NAN;
    }
    if lambda >= UNDERFLOW_LAMBDA {
        return 0.0;
    }
    if lambda >= TABLE_END {
        return asymptotic(n, gamma_of_order_plus_one(order), lambda);
    }
    if lambda < TABLE_START {
        return greenwood_tripp_integral(n, lambda);
    }
    let table = half_order_table();
    let s = (lambda - TABLE_START) / TABLE_SPACING;
    let i = (s.floor() as usize).min(table.f[order].len() - 2);
    let t = s - i as f64;
    let (y0, y1) = (table.f[order][i], table.f[order][i + 1]);
    let (d0, d1) = (-n * table.f[order - 1][i], -n * table.f[order - 1][i + 1]);
    let h = TABLE_SPACING;
    // Cubic Hermite on [λ_i, λ_{i+1}].
    let t2 = t * t;
    let t3 = t2 * t;
    (2.0 * t3 - 3.0 * t2 + 1.0) * y0 + (t3 - 2.0 * t2 + t) * h * d0 + (-2.0 * t3 + 3.0 * t2) * y1 + (t3 - t2) * h * d1
}

/// F_{5/2}(λ), the Greenwood–Tripp load integral.
pub fn f_5_2(lambda: f64) -> f64 {
    half_order(2, lambda)
}

/// F_{3/2}(λ); dF_{5/2}/dλ = −(5/2) F_{3/2}.
pub fn f_3_2(lambda: f64) -> f64 {
    half_order(1, lambda)
}

/// Composite modulus E' of two elastic bodies, 2/E' = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂ (Pa).
pub fn composite_modulus(e1: f64, nu1: f64, e2: f64, nu2: f64) -> f64 {
    2.0 / ((1.0 - nu1 * nu1) / e1 + (1.0 - nu2 * nu2) / e2)
}

/// (16√2 π / 15) in K (GT-1).
const LOAD_CONSTANT: f64 = 16.0 * SQRT_2 * PI / 15.0;

/// The Greenwood–Tripp model of a rough contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GreenwoodTripp {
    /// Composite rms roughness σ = √(σ₁² + σ₂²) (m).
    pub sigma: f64,
    /// Roughness parameter ηβσ (dimensionless, typically 0.03–0.07).
    pub eta_beta_sigma: f64,
    /// Asperity slope measure σ/β (dimensionless, typically 1e−4–1e−2).
    pub sigma_over_beta: f64,
    /// Composite modulus E' (Pa).
    pub composite_modulus: f64,
}

impl GreenwoodTripp {
    pub fn new(sigma: f64, eta_beta_sigma: f64, sigma_over_beta: f64, composite_modulus: f64) -> Result<Self, String> {
        for (name, value) in [("roughness sigma", sigma), ("eta_beta_sigma", eta_beta_sigma), ("sigma_over_beta", sigma_over_beta), ("composite modulus", composite_modulus)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(format!("Greenwood–Tripp: {name} must be finite and positive, got {value}"));
            }
        }
        // Build the F_n table now, once per process, rather than at the first thin film of a run
        // (a model's memory then stays flat while it runs).
        half_order_table();
        Ok(GreenwoodTripp { sigma, eta_beta_sigma, sigma_over_beta, composite_modulus })
    }

    /// From the combined constant K of (GT-1), as papers often give it, and σ/β.
    pub fn from_k(k: f64, sigma: f64, sigma_over_beta: f64, composite_modulus: f64) -> Result<Self, String> {
        if !(k.is_finite() && k > 0.0 && sigma_over_beta.is_finite() && sigma_over_beta > 0.0) {
            return Err(format!("Greenwood–Tripp: K ({k}) and sigma_over_beta ({sigma_over_beta}) must be finite and positive"));
        }
        let eta_beta_sigma = (k / (LOAD_CONSTANT * sigma_over_beta.sqrt())).sqrt();
        GreenwoodTripp::new(sigma, eta_beta_sigma, sigma_over_beta, composite_modulus)
    }

    /// K = (16√2 π/15)(ηβσ)²√(σ/β).
    pub fn k(&self) -> f64 {
        LOAD_CONSTANT * self.eta_beta_sigma.powi(2) * self.sigma_over_beta.sqrt()
    }

    /// Nominal asperity pressure at the gap h (Pa), (GT-1).
    pub fn pressure(&self, h: f64) -> f64 {
        self.k() * self.composite_modulus * f_5_2(h / self.sigma)
    }

    /// d p_a / dh (Pa/m) = −(5/2) K E' F_{3/2}(h/σ)/σ.
    pub fn pressure_derivative(&self, h: f64) -> f64 {
        -2.5 * self.k() * self.composite_modulus * f_3_2(h / self.sigma) / self.sigma
    }

    /// Real contact area per nominal area, (GT-2).
    pub fn area_fraction(&self, h: f64) -> f64 {
        PI * PI * self.eta_beta_sigma.powi(2) * f_2(h / self.sigma)
    }
}

/// Mean local gap h̄_T = E[max(h − δ, 0)] of a nominal gap h over Gaussian roughness of rms σ:
/// σ·(H Φ(H) + φ(H)) with H = h/σ, Φ the normal distribution; → h for H ≫ 1 (the film volume
/// of (PC-1), Patir & Cheng 1978).
pub fn expected_gap(h: f64, sigma: f64) -> f64 {
    let big_h = h / sigma;
    sigma * (big_h * (1.0 - normal_tail(big_h)) + normal_density(big_h))
}

/// Lower end of the range the Patir–Cheng fits were made for.
pub const FIT_MIN_H: f64 = 0.5;

/// Where a rough film's nominal gap `gap` (m) leaves the range of the average Reynolds
/// equation with Greenwood–Tripp contact, for a composite roughness `sigma` (issue 20): below
/// zero the nominal surfaces overlap (interference: the bodies' bulk deformation, which the
/// model leaves out, carries the load), below [`FIT_MIN_H`] σ the Patir–Cheng flow factors are
/// held at their fits' end. A message naming `what`, the value and the limit.
pub fn film_validity(what: &str, gap: f64, sigma: f64) -> Option<String> {
    if gap < 0.0 {
        Some(format!("{what}: the nominal surfaces overlap by {:.3} µm (interference; the film model needs a gap >= 0)", -gap * 1e6))
    } else if gap < FIT_MIN_H * sigma {
        Some(format!("{what} = {:.3} µm is below {FIT_MIN_H} σ = {:.3} µm, the end of the Patir–Cheng flow factors' range (composite roughness σ = {:.3} µm)", gap * 1e6, FIT_MIN_H * sigma * 1e6, sigma * 1e6))
    } else {
        None
    }
}

/// Pressure-flow factor φ_x(H), isotropic roughness (PC-1).
pub fn pressure_flow_factor(h_over_sigma: f64) -> f64 {
    1.0 - 0.9 * (-0.56 * h_over_sigma.max(FIT_MIN_H)).exp()
}

/// Shear-flow factor Φ_s(H) of one rough surface, isotropic roughness (PC-1).
pub fn shear_flow_factor(h_over_sigma: f64) -> f64 {
    let h = h_over_sigma.max(FIT_MIN_H);
    if h <= 5.0 {
        1.899 * h.powf(0.98) * (-0.92 * h + 0.05 * h * h).exp()
    } else {
        1.126 * (-0.25 * h).exp()
    }
}

/// The Patir–Cheng and mean-gap functions of H = h/σ for isotropic roughness (universal in H),
/// tabulated once per process on a fine uniform grid and interpolated linearly, with the slope
/// of the interpolant (so a Newton derivative is the exact derivative of what is evaluated).
/// Past the table the functions themselves are called. The spacing ΔH = 0.002 keeps the
/// interpolation error ΔH²/8·max|f''| below 3e-7 for h̄_T/σ (relative to H), φ_x, φ_fp, F₂ and
/// Φ, and below 2e-6 for Φ_s, φ_f and φ_fs, whose fits curve most near H = 0.5 (absolute, the
/// smooth-surface values being 1 and 0). The branch points of the fits (H = 0.5, 3, 5, 7 and
/// φ_f's 15) are nodes, so no interval straddles a kink, except the one below H = 7 where the
/// φ_fs fit is cut to 0: on [6.998, 7) the interpolant falls linearly from 0.0127 to 0 instead of
/// jumping at 7. The contact area's F₂ (for boundary friction) is tabulated too, its
/// interpolation error below 1e-4 relative where F₂ > 1e-12. Used by the ring films and the
/// skirt film.
pub struct FactorTable {
    rows: Vec<[f64; FACTOR_COLUMNS]>,
}

/// The columns of a [`FactorTable`] row.
pub mod factor {
    /// h̄_T/σ, the mean gap over σ ([`super::expected_gap`]).
    pub const MEAN_GAP: usize = 0;
    /// φ_x ([`super::pressure_flow_factor`]).
    pub const PRESSURE_FLOW: usize = 1;
    /// Φ_s ([`super::shear_flow_factor`]).
    pub const SHEAR_FLOW: usize = 2;
    /// φ_f, φ_fs, φ_fp ([`super::shear_stress_factors`]).
    pub const PHI_F: usize = 3;
    pub const PHI_FS: usize = 4;
    pub const PHI_FP: usize = 5;
    /// F₂ ([`super::f_2`]).
    pub const F2: usize = 6;
    /// Φ(H) = dh̄_T/dh, the standard normal distribution function.
    pub const NORMAL_CDF: usize = 7;
}

const FACTOR_COLUMNS: usize = 8;
pub const FACTOR_TABLE_SPACING: f64 = 0.002;
pub const FACTOR_TABLE_END: f64 = 64.0;

pub fn factor_table() -> &'static FactorTable {
    static TABLE: std::sync::OnceLock<FactorTable> = std::sync::OnceLock::new();
    TABLE.get_or_init(|| {
        let n = (FACTOR_TABLE_END / FACTOR_TABLE_SPACING).round() as usize + 1;
        let rows = (0..n)
            .map(|k| {
                let h = k as f64 * FACTOR_TABLE_SPACING;
                let s = shear_stress_factors(h);
                [expected_gap(h, 1.0), pressure_flow_factor(h), shear_flow_factor(h), s.phi_f, s.phi_fs, s.phi_fp, f_2(h), 1.0 - normal_tail(h)]
            })
            .collect();
        FactorTable { rows }
    })
}

impl FactorTable {
    /// The two rows around H and the fraction between them; `None` past the table.
    pub fn around(&self, big_h: f64) -> Option<(&[f64; FACTOR_COLUMNS], &[f64; FACTOR_COLUMNS], f64)> {
        // Compared as floats first: an infinite H would cast to usize::MAX and wrap past the
        // end, and a NaN (which max(0) would turn into 0) fails the comparison.
        let x = if big_h < 0.0 { 0.0 } else { big_h * (1.0 / FACTOR_TABLE_SPACING) };
        if !(x < (self.rows.len() - 1) as f64) {
            return None;
        }
        let k = x as usize;
        Some((&self.rows[k], &self.rows[k + 1], x - k as f64))
    }

    /// Column c at H: (value, d/dH); `None` past the table.
    pub fn at(&self, c: usize, big_h: f64) -> Option<(f64, f64)> {
        self.around(big_h).map(|(a, b, t)| (a[c] + t * (b[c] - a[c]), (b[c] - a[c]) * (1.0 / FACTOR_TABLE_SPACING)))
    }

    /// Every column at H (values only): from the table, or past it (H ≥ 64) from the forms the
    /// functions take there to rounding: h̄_T/σ = H (F₁(64) < 1e-890), φ_x = 1 (0.9 e^{−0.56·64}
    /// = 2.5e-16), Φ_s = 1.126 e^{−H/4}, φ_f its large-H series, φ_fs = 0, φ_fp = 1
    /// (1.4 e^{−0.66·64} = 7e-19), F₂ = 0, Φ = 1.
    pub fn row(&self, big_h: f64) -> [f64; FACTOR_COLUMNS] {
        self.row_with(big_h, true)
    }

    /// [`Self::row`], with Φ_s past the table taken only when `shear_flow` (else 0): a film whose
    /// roughness is shared equally takes it times 0, and its exponential is most of a thick film's
    /// row.
    pub fn row_with(&self, big_h: f64, shear_flow: bool) -> [f64; FACTOR_COLUMNS] {
        match self.around(big_h) {
            Some((a, b, t)) => std::array::from_fn(|c| a[c] + t * (b[c] - a[c])),
            None => [big_h, 1.0, if shear_flow { shear_flow_factor(big_h) } else { 0.0 }, sliding_shear_factor(big_h), 0.0, 1.0, 0.0, 1.0],
        }
    }

    /// φ_fp at H alone, as [`Self::row`] gives it.
    pub fn poiseuille_shear(&self, big_h: f64) -> f64 {
        self.at(factor::PHI_FP, big_h).map_or(1.0, |v| v.0)
    }
}

/// The shear-stress factors of (PC-2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShearStressFactors {
    /// Couette (sliding) shear factor φ_f; → 1 for smooth surfaces.
    pub phi_f: f64,
    /// Roughness correction φ_fs of the sliding shear; → 0 for smooth surfaces.
    pub phi_fs: f64,
    /// Poiseuille (pressure) shear factor φ_fp; → 1 for smooth surfaces.
    pub phi_fp: f64,
}

/// Shear-stress factors at H = h/σ, isotropic roughness.
pub fn shear_stress_factors(h_over_sigma: f64) -> ShearStressFactors {
    let h = h_over_sigma.max(FIT_MIN_H);
    let phi_fs = if h < 7.0 { 11.1 * h.powf(2.31) * (-2.38 * h + 0.11 * h * h).exp() } else { 0.0 };
    ShearStressFactors { phi_f: sliding_shear_factor(h), phi_fs, phi_fp: 1.0 - 1.40 * (-0.66 * h).exp() }
}

/// φ_f(H): the mean of h/h_local over the Gaussian gap distribution truncated at ±3σ (the
/// polynomial density of Patir & Cheng 1979), z = H/3, with the local gap cut off at ε* = 1/300
/// of 3σ where the asperities touch (H ≤ 3).
fn sliding_shear_factor(h: f64) -> f64 {
    let z = h / 3.0;
    let c = 1.0 - z * z;
    if h <= 3.0 {
        let poly = -55.0 + z * (132.0 + z * (345.0 + z * (-160.0 + z * (-405.0 + z * (60.0 + 147.0 * z)))));
        35.0 / 32.0 * z * (c * c * c * (300.0 * (z + 1.0)).ln() + poly / 60.0)
    } else if z <= 5.0 {
        35.0 / 32.0 * z * (c * c * c * ((z + 1.0) / (z - 1.0)).ln() + z / 15.0 * (66.0 + z * z * (30.0 * z * z - 80.0)))
    } else {
        // The large-z expansion of the same expression, free of its z⁶ cancellation:
        // 1 + 1/(9z²) + 1/(33z⁴) + 5/(429z⁶) + 7/(1287z⁸) + O(z⁻¹⁰).
        let w = 1.0 / (z * z);
        1.0 + w * (1.0 / 9.0 + w * (1.0 / 33.0 + w * (5.0 / 429.0 + w * 7.0 / 1287.0)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An independent quadrature of (GT-3) in the original variable: Gauss–Legendre (8 points)
    /// on 0.01-wide panels of s ∈ [λ, λ + 14] after t = s − λ; the integrand's t^n end
    /// singularity in a derivative is handled by a graded first panel set.
    fn reference_integral(n: f64, lambda: f64) -> f64 {
        const X: [f64; 4] = [0.1834346424956498, 0.525532409916329, 0.7966664774136267, 0.9602898564975363];
        const W: [f64; 4] = [0.362683783378362, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763];
        let f = |t: f64| t.powf(n) * normal_density(t + lambda);
        let panel = |a: f64, b: f64| {
            let (m, r) = (0.5 * (a + b), 0.5 * (b - a));
            (0..4).map(|k| W[k] * (f(m - r * X[k]) + f(m + r * X[k]))).sum::<f64>() * r
        };
        // Graded panels near t = 0 (geometric, ratio 2), then uniform ones.
        let mut total = 0.0;
        let mut a = 0.0;
        let mut b = 1e-12;
        while b < 0.01 {
            total += panel(a, b);
            a = b;
            b *= 2.0;
        }
        let upper = 14.0 + (-lambda).max(0.0);
        let panels = ((upper - a) / 0.01).ceil() as usize;
        let width = (upper - a) / panels as f64;
        for i in 0..panels {
            total += panel(a + i as f64 * width, a + (i + 1) as f64 * width);
        }
        total
    }

    fn assert_relative(value: f64, reference: f64, tolerance: f64, what: &str) {
        let error = ((value - reference) / reference).abs();
        assert!(error <= tolerance, "{what}: {value:e} vs {reference:e} (relative error {error:e} > {tolerance:e})");
    }

    #[test]
    fn the_factor_table_answers_an_infinite_or_undefined_gap_without_indexing() {
        let t = factor_table();
        assert!(t.around(f64::INFINITY).is_none() && t.around(f64::NAN).is_none() && t.around(1e300).is_none());
        let row = t.row(f64::INFINITY);
        assert_eq!(row[factor::PRESSURE_FLOW], 1.0);
        assert!(t.row(f64::NAN)[factor::MEAN_GAP].is_nan());
    }

    #[test]
    fn past_the_underflow_the_half_orders_are_the_series_zero() {
        // The shortcut changes nothing: where it returns 0 the asymptotic series is 0 too.
        for lambda in [UNDERFLOW_LAMBDA, 38.7, 40.0, 100.0, 1e3] {
            for order in [1, 2] {
                let n = order as f64 + 0.5;
                assert_eq!(asymptotic(n, gamma_of_order_plus_one(order), lambda), 0.0, "λ {lambda}");
                assert_eq!(half_order(order, lambda), 0.0);
            }
        }
        assert!(half_order(2, 30.0) > 0.0);
    }

    /// The issue's acceptance: F_{5/2} and F_2 against numerical quadrature to 1e−6 relative on
    /// 0 ≤ λ ≤ 4, and F_{5/2}(1) = 0.0805623 (7 figures, the value tabulated in the literature).
    #[test]
    fn the_integrals_match_quadrature_on_zero_to_four() {
        for i in 0..=80 {
            let lambda = i as f64 * 0.05 + 0.003 * (i % 3) as f64; // off the table nodes too
            assert_relative(f_5_2(lambda), reference_integral(2.5, lambda), 1e-6, &format!("F_5/2({lambda})"));
            assert_relative(f_3_2(lambda), reference_integral(1.5, lambda), 1e-6, &format!("F_3/2({lambda})"));
            assert_relative(f_2(lambda), reference_integral(2.0, lambda), 1e-6, &format!("F_2({lambda})"));
            assert_relative(greenwood_tripp_integral(2.5, lambda), reference_integral(2.5, lambda), 1e-9, &format!("quadrature F_5/2({lambda})"));
        }
        assert!((f_5_2(1.0) - 0.0805623).abs() < 5e-8, "F_5/2(1) = {}", f_5_2(1.0));
    }

    /// Beyond 0…4: penetration (λ < 0), the far tail, and the asymptotic branch, which must
    /// join the table smoothly at its end.
    #[test]
    fn the_integrals_hold_outside_the_usual_range() {
        for lambda in [-5.0, -3.7, -1.0, 5.5, 8.0, 11.3, 13.9] {
            assert_relative(f_5_2(lambda), reference_integral(2.5, lambda), 1e-6, &format!("F_5/2({lambda})"));
            assert_relative(f_2(lambda), reference_integral(2.0, lambda), 1e-6, &format!("F_2({lambda})"));
        }
        let below = f_5_2(TABLE_END - 1e-9);
        let above = f_5_2(TABLE_END + 1e-9);
        assert_relative(above, below, 1e-7, "F_5/2 across the table end");
        assert_relative(f_5_2(20.0), reference_integral(2.5, 20.0), 1e-6, "F_5/2(20)");
        assert!(f_5_2(40.0).is_finite() && f_5_2(40.0) >= 0.0 && f_5_2(40.0) < 1e-300);
    }

    /// dF_n/dλ = −n F_{n−1}: the derivative of the GT load (used by Newton steps) against a
    /// central difference, at several gaps.
    #[test]
    fn the_pressure_derivative_is_the_slope_of_the_pressure() {
        let gt = GreenwoodTripp::new(0.4e-6, 0.04, 1e-3, 2.0e11).unwrap();
        for h in [0.1e-6, 0.5e-6, 1.2e-6, 2.0e-6] {
            let dh = 1e-4 * gt.sigma;
            let numeric = (gt.pressure(h + dh) - gt.pressure(h - dh)) / (2.0 * dh);
            assert_relative(gt.pressure_derivative(h), numeric, 1e-6, &format!("dp/dh at {h}"));
        }
        // F_2' = −2F_1 in closed form.
        for lambda in [0.0, 1.0, 2.5] {
            let d = 1e-5;
            assert_relative((f_2(lambda + d) - f_2(lambda - d)) / (2.0 * d), -2.0 * f_1(lambda), 1e-8, "F_2'");
        }
    }

    /// K from ηβσ and σ/β and back; the gasoline-skirt paper's K = 1.198e−4 with σ/β = 1e−3
    /// gives ηβσ = √(1.198e−4 / (4.73904 · 0.0316228)) = 0.028274; at λ = 2 the asperity pressure is K E' F_{5/2}(2).
    #[test]
    fn the_load_constant_round_trips() {
        let gt = GreenwoodTripp::from_k(1.198e-4, 0.4e-6, 1e-3, 2.0e11).unwrap();
        assert_relative(gt.k(), 1.198e-4, 1e-14, "K");
        assert!((gt.eta_beta_sigma - 0.028274).abs() < 1e-6, "ηβσ = {}", gt.eta_beta_sigma);
        assert_relative(gt.pressure(0.8e-6), 1.198e-4 * 2.0e11 * f_5_2(2.0), 1e-14, "p_a(λ = 2)");
        assert!(GreenwoodTripp::new(-1.0, 0.04, 1e-3, 2e11).is_err());
        assert!(GreenwoodTripp::from_k(f64::NAN, 1e-6, 1e-3, 2e11).is_err());
        // E' of steel on cast iron.
        assert_relative(composite_modulus(2.1e11, 0.3, 1.1e11, 0.26), 2.0 / ((1.0 - 0.09) / 2.1e11 + (1.0 - 0.0676) / 1.1e11), 1e-15, "E'");
    }

    /// The mean gap tends to the nominal gap for smooth surfaces and to σφ(0) = σ/√(2π) at
    /// zero nominal gap, and is the integral of the Gaussian tail: d h̄_T/dh = Φ(H).
    #[test]
    fn the_mean_gap_has_its_limits() {
        let sigma = 1e-6;
        assert_relative(expected_gap(6.0 * sigma, sigma), 6.0 * sigma, 1e-8, "h̄_T at H = 6");
        assert_relative(expected_gap(0.0, sigma), sigma / (2.0 * PI).sqrt(), 1e-14, "h̄_T at H = 0");
        for big_h in [-1.0, 0.5, 2.0] {
            let d = 1e-6;
            let slope = (expected_gap((big_h + d) * sigma, sigma) - expected_gap((big_h - d) * sigma, sigma)) / (2.0 * d * sigma);
            assert_relative(slope, 1.0 - normal_tail(big_h), 1e-8, "dh̄_T/dh");
        }
    }

    /// The flow and stress factors reduce to the smooth-surface values far from contact
    /// (φ_x, φ_f, φ_fp → 1; Φ_s, φ_fs → 0), their two branches join where the fits change
    /// (Φ_s at H = 5 to the fits' 3 figures, φ_f at H = 3 exactly and at z = 5 to 1e−9), and
    /// φ_f grows as the film thins toward H ≈ 1.5 (h/h_local grows) and falls below that, where
    /// the cut-off ε* removes the touching part of the gap (its peak 1.92 near H = 1.5).
    #[test]
    fn the_factors_have_the_smooth_limit_and_join_their_branches() {
        let far = shear_stress_factors(40.0);
        assert!((pressure_flow_factor(40.0) - 1.0).abs() < 1e-9);
        assert!(shear_flow_factor(40.0) < 1e-4);
        assert!((far.phi_f - 1.0).abs() < 1e-3 && far.phi_fs == 0.0 && (far.phi_fp - 1.0).abs() < 1e-9);
        assert!((shear_flow_factor(5.0 - 1e-12) - shear_flow_factor(5.0 + 1e-12)).abs() < 1e-3);
        assert!((sliding_shear_factor(3.0 - 1e-12) - sliding_shear_factor(3.0 + 1e-12)).abs() < 1e-9);
        assert!((sliding_shear_factor(15.0 - 1e-9) - sliding_shear_factor(15.0 + 1e-9)).abs() < 1e-9);
        // φ_f = 1 + 1/H² + … for large H.
        assert!((sliding_shear_factor(30.0) - (1.0 + 1.0 / 900.0)).abs() < 1e-5);
        let mut last = f64::INFINITY;
        for i in 0..40 {
            let big_h = 1.75 + 0.25 * i as f64;
            let phi_f = sliding_shear_factor(big_h);
            assert!(phi_f < last && phi_f >= 1.0, "φ_f not decreasing toward 1 at H = {big_h}");
            last = phi_f;
        }
        assert!(sliding_shear_factor(1.0) < sliding_shear_factor(1.5) && sliding_shear_factor(0.5) < sliding_shear_factor(1.0));
        assert!((sliding_shear_factor(1.5) - 1.9209).abs() < 1e-4);
        // Published values of the isotropic fits (Patir & Cheng 1978, Fig. 6 reads φ_x ≈ 0.63 at H = 1.5
        // for γ = 1; the fit gives 1 − 0.9 e^{−0.84}).
        assert_relative(pressure_flow_factor(1.5), 1.0 - 0.9 * (-0.84f64).exp(), 1e-15, "φ_x(1.5)");
        assert!((pressure_flow_factor(1.5) - 0.61).abs() < 0.03);
    }

    #[test]
    fn factor_table_rows_match_the_functions_in_and_past_the_table() {
        // Linear interpolation at ΔH = 0.002 (FactorTable's doc); past H = 64 the closed forms
        // to rounding. φ_fs jumps to 0 at H = 7 (the fit's cut-off),
        // smeared over the one interval below it, which the sample points avoid.
        let t = factor_table();
        let mut worst = [0.0f64; FACTOR_COLUMNS];
        // The bounds of the doc of FactorTable (measured: 1.8e-7, 8.7e-8, 4.6e-7, 8.9e-7,
        // 1.5e-6, 1.7e-7, 2.0e-7, 1.2e-7).
        let bound = [3e-7, 3e-7, 1e-6, 2e-6, 2e-6, 3e-7, 3e-7, 3e-7];
        for k in 0..=2000 {
            let h = 0.5 + k as f64 * 0.04987;
            if (6.998..7.0).contains(&h) {
                continue;
            }
            let r = t.row(h);
            let s = shear_stress_factors(h);
            let exact = [expected_gap(h, 1.0), pressure_flow_factor(h), shear_flow_factor(h), s.phi_f, s.phi_fs, s.phi_fp, f_2(h), 1.0 - normal_tail(h)];
            for c in 0..FACTOR_COLUMNS {
                let scale = if c == factor::MEAN_GAP { h } else { 1.0 };
                worst[c] = worst[c].max((r[c] - exact[c]).abs() / scale);
                assert!((r[c] - exact[c]).abs() <= bound[c] * scale, "column {c} at H = {h}: {} vs {}", r[c], exact[c]);
            }
        }
        eprintln!("factor table, largest errors by column: {worst:?}");
    }

    /// Issue 20: a film inside the rough-film model's range is valid; below 0.5 σ (the
    /// Patir–Cheng fits' end) or in interference it is named with its value and limit, at two
    /// roughnesses.
    #[test]
    fn a_film_below_the_flow_factors_range_or_in_interference_is_named() {
        for sigma in [0.37e-6, 1.2e-6] {
            assert_eq!(film_validity("h", FIT_MIN_H * sigma * (1.0 + 1e-12), sigma), None);
            assert_eq!(film_validity("h", 20.0 * sigma, sigma), None);
            let thin = film_validity("ring1_min_film", 0.4 * sigma, sigma).unwrap();
            assert!(thin.starts_with("ring1_min_film = ") && thin.contains(&format!("{:.3} µm", 0.4 * sigma * 1e6)) && thin.contains(&format!("{:.3} µm", 0.5 * sigma * 1e6)), "{thin}");
            let overlap = film_validity("min_film_thrust", -0.2e-6, sigma).unwrap();
            assert!(overlap.contains("overlap by 0.200 µm") && overlap.contains("interference"), "{overlap}");
            assert!(film_validity("h", 0.0, sigma).unwrap().contains("below"));
        }
    }
}
