//! The film between one ring face and the liner: the one-dimensional average Reynolds equation
//! across the face width with the entraining and squeeze terms, Reynolds (Swift–Stieber) exit
//! cavitation, a flooded or starved inlet, Greenwood–Tripp asperity contact, and the ring's
//! radial motion from its load balance.
//!
//! Frame: x across the face from the lower edge (x = 0, crankcase side) to the upper edge
//! (x = b, combustion side), along +z. The ring is at rest; the liner slides past it at
//! u = −v_piston. The gap is h(x, t) = h_min(t) + s(x) with s the face profile.
//!
//! # Equations
//!
//! Average Reynolds equation (Patir & Cheng 1978, (PC-1) of `contact.rs`), liner = surface 1
//! moving at u, ring = surface 2 at rest, per unit circumference:
//!
//! ```text
//!   ∂/∂x(φ_x h³/(12µ) ∂p/∂x) = (u/2) ∂h̄_T/∂x + (u/2) σ ∂φ_s/∂x + ∂h̄_T/∂t,      (R-1)
//!   φ_s = (2 s_L − 1) Φ_s(h/σ),   s_L = σ_L²/σ² the liner's share of the roughness,
//!   ∂h̄_T/∂t = (dh̄_T/dh) ḣ_min,
//! ```
//!
//! discretised by finite volumes on the nodes x_i with the flux through the face between i and
//! i+1, q = c (p_i − p_{i+1}) + (u/2)(h̄_T + σφ_s), c = φ_x h³/(12µ Δx), all at the face's mid
//! point; a node's volume balance is q₊ − q₋ + w_i (dh̄_T/dh) ḣ_min = 0 (w_i its width).
//!
//! Boundary conditions: the gas pressures at the two edges. Cavitation (Reynolds exit, the
//! Swift–Stieber condition): p ≥ p_cav everywhere, with the balance holding where p > p_cav and
//! a net outflow capacity where p = p_cav — the linear complementarity problem, solved by an
//! active set on the tridiagonal system; in one dimension it gives p = p_cav and ∂p/∂x = 0 at the
//! film rupture. Starved inlet: the liner carries an oil layer of thickness h_oil towards the
//! ring; the film starts where the gap closes to it, h(x_in) = h_oil (the meniscus), and the gap
//! upstream is dry at the inlet edge's gas pressure (the usual geometric inlet condition, e.g.
//! Ma, Sherrington & Smith 1995). Flooded: the film starts at the inlet edge.
//!
//! Radial balance of the ring (per unit circumference; the ring's radial inertia is neglected
//! against the film's squeeze damping):
//!
//! ```text
//!   ∫₀ᵇ p dx + ∫₀ᵇ p_a(h) dx = (p_e + p_back) b,        p_a = K E' F_{5/2}(h/σ)  (GT-1)   (R-2)
//! ```
//!
//! With the active set fixed, p is linear in ḣ_min, so (R-2) is an equation for ḣ_min at a given
//! h_min ([`Mode::Rate`]); [`Mode::Step`] integrates it by an implicit Euler step,
//! ḣ_min = (h_min − h_prev)/Δt, solved for h_min by Newton's method with the exact derivative of
//! the discrete load (one more back-substitution with the same factors). The squeeze term keeps
//! the film at the reversals, where u = 0 and only ∂h/∂t carries the load.
//!
//! Friction on the ring along +z (Patir & Cheng 1979, (PC-2) seen from the ring, surface 2):
//! τ = µ u/h (φ_f + (2 s_L − 1) φ_fs) θ − φ_fp (h/2) ∂p/∂x, θ the fluid fraction of the
//! cavitated part (the rupture flow over the Couette capacity, streamers carried by the liner),
//! plus the boundary friction of the asperities in the direction of u, τ₀ A_a/A + µ_b p_a
//! (Greenwood & Tripp 1970, (GT-2); the boundary shear law τ = τ₀ + µ_b p of the asperity
//! tips, e.g. Teodorescu, Balakrishnan & Rahnejat 2005).

use super::profile::FaceProfile;
use crate::physics::contact::{self, GreenwoodTripp};

/// The rough-surface description of the ring–liner pair.
#[derive(Clone, Debug, PartialEq)]
pub struct Roughness {
    pub contact: GreenwoodTripp,
    /// σ_L²/σ²: the liner's share of the composite roughness (0.5: equally rough surfaces, where
    /// the shear-flow and φ_fs terms cancel).
    pub liner_share: f64,
    /// Boundary shear strength τ₀ of the asperity tips, Pa.
    pub boundary_shear_strength: f64,
    /// Pressure coefficient µ_b of the boundary shear strength.
    pub boundary_friction_coefficient: f64,
}

/// What the film sees besides its own thickness.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FilmConditions {
    /// Liner velocity relative to the ring along +z, m/s (= −piston velocity).
    pub sliding_speed: f64,
    /// Dynamic viscosity, Pa·s.
    pub viscosity: f64,
    /// Gas pressure at the lower (crankcase-side) and upper edges, Pa.
    pub p_lower: f64,
    pub p_upper: f64,
    /// Oil layer carried by the liner into the inlet, m; `f64::INFINITY` floods the inlet.
    pub oil_supply: f64,
}

/// How the radial balance is used.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Mode {
    /// At the given h_min, solve (R-2) for ḣ_min.
    Rate,
    /// One implicit Euler step of (R-2) from h_prev over dt, solved for h_min.
    Step { h_prev: f64, dt: f64 },
    /// Both h_min and ḣ_min given (the load is then an output; for tests and inspection).
    Given { h_dot: f64 },
}

/// Film results per unit circumference.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FilmSolution {
    pub h_min: f64,
    pub h_dot: f64,
    /// ∫ p dx, N/m (absolute pressure).
    pub film_load: f64,
    /// ∫ p_a dx, N/m.
    pub asperity_load: f64,
    /// Viscous and boundary friction on the ring along +z, N/m.
    pub viscous_friction: f64,
    pub boundary_friction: f64,
    pub max_pressure: f64,
    /// Newton iterations of the step (0 for the other modes).
    pub iterations: usize,
}

const MAX_NEWTON: usize = 60;
const MAX_ACTIVE_SET: usize = 200;

/// One ring face on its grid, with the workspace of its solver.
#[derive(Clone, Debug)]
pub struct RingFilm {
    pub width: f64,
    pub profile: FaceProfile,
    pub roughness: Option<Roughness>,
    pub cavitation_pressure: f64,
    n: usize,
    x: Vec<f64>,
    s_node: Vec<f64>,
    s_face: Vec<f64>,
    /// The active set (cavitated nodes), kept from solve to solve as the warm start.
    cavitated: Vec<bool>,
    // Workspace, rebuilt by every assembly.
    xs: Vec<f64>,
    dry: Vec<bool>,
    dirichlet: Vec<f64>,
    c: Vec<f64>,
    dc: Vec<f64>,
    hc: Vec<f64>,
    dhc: Vec<f64>,
    sq: Vec<f64>,
    w: Vec<f64>,
    hf: Vec<f64>,
    p0: Vec<f64>,
    p1: Vec<f64>,
    p: Vec<f64>,
    r: Vec<f64>,
    y: Vec<f64>,
    diag: Vec<f64>,
}

impl RingFilm {
    /// A face of width b (m) on `nodes` equally spaced nodes (edges included).
    pub fn new(width: f64, profile: FaceProfile, roughness: Option<Roughness>, cavitation_pressure: f64, nodes: usize) -> Result<Self, String> {
        if !(width.is_finite() && width > 0.0) {
            return Err(format!("ring face width must be finite and > 0, got {width}"));
        }
        if !(5..=100_000).contains(&nodes) {
            return Err(format!("the ring film needs 5 to 100000 nodes, got {nodes}"));
        }
        if !cavitation_pressure.is_finite() {
            return Err(format!("cavitation pressure must be finite, got {cavitation_pressure}"));
        }
        if let Some(r) = &roughness {
            if !(0.0..=1.0).contains(&r.liner_share) {
                return Err(format!("the liner's roughness share must be in [0, 1], got {}", r.liner_share));
            }
            if !(r.boundary_shear_strength >= 0.0 && r.boundary_shear_strength.is_finite()) || !(r.boundary_friction_coefficient >= 0.0 && r.boundary_friction_coefficient.is_finite()) {
                return Err("boundary shear strength and friction coefficient must be finite and >= 0".into());
            }
        }
        profile.validate(width)?;
        let dx = width / (nodes - 1) as f64;
        let x: Vec<f64> = (0..nodes).map(|i| if i == nodes - 1 { width } else { i as f64 * dx }).collect();
        let s_node = x.iter().map(|&xi| profile.height(xi, width)).collect();
        let s_face = x.windows(2).map(|w| profile.height(0.5 * (w[0] + w[1]), width)).collect();
        let zeros = vec![0.0; nodes];
        Ok(RingFilm {
            width,
            profile,
            roughness,
            cavitation_pressure,
            n: nodes,
            xs: x.clone(),
            x,
            s_node,
            s_face,
            cavitated: vec![false; nodes],
            dry: vec![false; nodes],
            dirichlet: vec![f64::NAN; nodes],
            c: zeros.clone(),
            dc: zeros.clone(),
            hc: zeros.clone(),
            dhc: zeros.clone(),
            sq: zeros.clone(),
            w: zeros.clone(),
            hf: zeros.clone(),
            p0: zeros.clone(),
            p1: zeros.clone(),
            p: zeros.clone(),
            r: zeros.clone(),
            y: zeros.clone(),
            diag: zeros,
        })
    }

    pub fn nodes(&self) -> usize {
        self.n
    }

    /// Node positions of the last solve (the meniscus node moved to the starved inlet) and the
    /// pressures there.
    pub fn positions(&self) -> &[f64] {
        &self.xs
    }
    pub fn pressure(&self) -> &[f64] {
        &self.p
    }

    /// The active set, for FMU states: 1 where a node is cavitated.
    pub fn cavitation_state(&self) -> Vec<f64> {
        self.cavitated.iter().map(|&c| if c { 1.0 } else { 0.0 }).collect()
    }
    pub fn set_cavitation_state(&mut self, s: &[f64]) -> Result<(), String> {
        if s.len() != self.n {
            return Err(format!("a ring film state has {} cavitation flags, got {}", self.n, s.len()));
        }
        for (c, &v) in self.cavitated.iter_mut().zip(s) {
            *c = v != 0.0;
        }
        Ok(())
    }

    /// Mean local gap h̄_T, its slope dh̄_T/dh, and the shear-flow film σφ_s with its slope.
    fn flow_gap(&self, h: f64) -> (f64, f64, f64, f64) {
        match &self.roughness {
            None => (h, 1.0, 0.0, 0.0),
            Some(r) => {
                let sigma = r.contact.sigma;
                let d = 1e-4 * sigma;
                let ht = contact::expected_gap(h, sigma);
                let slope = (contact::expected_gap(h + d, sigma) - contact::expected_gap(h - d, sigma)) / (2.0 * d);
                let k = 2.0 * r.liner_share - 1.0;
                if k == 0.0 {
                    (ht, slope, 0.0, 0.0)
                } else {
                    let f = |g: f64| k * sigma * contact::shear_flow_factor(g / sigma);
                    (ht, slope, f(h), (f(h + d) - f(h - d)) / (2.0 * d))
                }
            }
        }
    }

    /// φ_x h³ and its slope in h.
    fn conductance(&self, h: f64) -> (f64, f64) {
        match &self.roughness {
            None => (h * h * h, 3.0 * h * h),
            Some(r) => {
                let sigma = r.contact.sigma;
                let big_h = h / sigma;
                let phi = contact::pressure_flow_factor(big_h);
                // dφ_x/dH = 0.504 e^{−0.56 H} above the fits' floor H = 0.5, 0 below.
                let dphi = if big_h > 0.5 { 0.504 * (-0.56 * big_h).exp() / sigma } else { 0.0 };
                (phi * h * h * h, dphi * h * h * h + 3.0 * phi * h * h)
            }
        }
    }

    /// Where the starved film starts: `None` when the inlet is flooded, `Some((k, x_in))` with
    /// the nodes up to k dry and node k moved to the meniscus x_in; k = n marks a dry face.
    fn meniscus(&self, h_min: f64, cond: &FilmConditions) -> Option<(usize, f64)> {
        let u = cond.sliding_speed;
        if u == 0.0 || !cond.oil_supply.is_finite() {
            return None;
        }
        let n = self.n;
        let node = |j: usize| if u > 0.0 { j } else { n - 1 - j };
        let gap = |j: usize| h_min + self.s_node[node(j)];
        if gap(0) <= cond.oil_supply {
            return None;
        }
        let first_wet = (1..n).find(|&j| gap(j) <= cond.oil_supply);
        let Some(j) = first_wet else { return Some((n, 0.0)) };
        // Bisection on the exact profile between the last dry node and the first wet one.
        let (mut a, mut b) = (self.x[node(j - 1)], self.x[node(j)]);
        for _ in 0..50 {
            let m = 0.5 * (a + b);
            if h_min + self.profile.height(m, self.width) > cond.oil_supply {
                a = m;
            } else {
                b = m;
            }
        }
        Some((j - 1, 0.5 * (a + b)))
    }

    /// Builds the faces' coefficients, the node widths and the fixed nodes at h_min.
    fn assemble(&mut self, h_min: f64, cond: &FilmConditions) {
        let n = self.n;
        let mu = cond.viscosity;
        self.xs.copy_from_slice(&self.x);
        for v in self.dry.iter_mut() {
            *v = false;
        }
        let inlet = if cond.sliding_speed >= 0.0 { cond.p_lower } else { cond.p_upper };
        let mut moved_face = None;
        match self.meniscus(h_min, cond) {
            None => {}
            Some((k, _)) if k == n => {
                // No oil reaches the face: dry, gas pressure varying linearly between the edges.
                for i in 0..n {
                    self.dry[i] = true;
                    self.dirichlet[i] = cond.p_lower + (cond.p_upper - cond.p_lower) * self.x[i] / self.width;
                }
            }
            Some((k, x_in)) => {
                let u = cond.sliding_speed;
                for j in 0..=k {
                    let i = if u > 0.0 { j } else { n - 1 - j };
                    self.dry[i] = true;
                    self.dirichlet[i] = inlet;
                }
                let i = if u > 0.0 { k } else { n - 1 - k };
                self.xs[i] = x_in;
                moved_face = Some(if u > 0.0 { i } else { i - 1 });
            }
        }
        self.dry[0] = true;
        self.dirichlet[0] = cond.p_lower;
        self.dry[n - 1] = true;
        self.dirichlet[n - 1] = cond.p_upper;
        for f in 0..n - 1 {
            let dx = self.xs[f + 1] - self.xs[f];
            let s = if moved_face == Some(f) { self.profile.height(0.5 * (self.xs[f] + self.xs[f + 1]), self.width) } else { self.s_face[f] };
            let h = h_min + s;
            let (k, dk) = self.conductance(h);
            let (ht, dht, shear, dshear) = self.flow_gap(h);
            self.hf[f] = h;
            self.c[f] = k / (12.0 * mu * dx);
            self.dc[f] = dk / (12.0 * mu * dx);
            self.hc[f] = ht + shear;
            self.dhc[f] = dht + dshear;
        }
        for i in 0..n {
            let left = if i == 0 { self.xs[0] } else { 0.5 * (self.xs[i - 1] + self.xs[i]) };
            let right = if i == n - 1 { self.xs[n - 1] } else { 0.5 * (self.xs[i] + self.xs[i + 1]) };
            self.w[i] = right - left;
            self.sq[i] = self.flow_gap(h_min + self.node_profile(i)).1;
        }
    }

    fn node_profile(&self, i: usize) -> f64 {
        if self.xs[i] == self.x[i] {
            self.s_node[i]
        } else {
            self.profile.height(self.xs[i], self.width)
        }
    }

    fn fixed(&self, i: usize) -> Option<f64> {
        if self.dry[i] {
            Some(self.dirichlet[i])
        } else if self.cavitated[i] {
            Some(self.cavitation_pressure)
        } else {
            None
        }
    }

    /// Solves the tridiagonal system for p0 (entraining and boundaries) and p1 (per unit ḣ).
    fn solve_pressures(&mut self, u: f64) {
        let n = self.n;
        // Thomas algorithm; `diag` holds the eliminated diagonal, `r` the eliminated upper / diag.
        let mut prev_upper = 0.0;
        for i in 0..n {
            let (lower, mut d, upper, mut b0, mut b1);
            match self.fixed(i) {
                Some(v) => {
                    lower = 0.0;
                    d = 1.0;
                    upper = 0.0;
                    b0 = v;
                    b1 = 0.0;
                }
                None => {
                    lower = -self.c[i - 1];
                    upper = -self.c[i];
                    d = self.c[i - 1] + self.c[i];
                    b0 = -0.5 * u * (self.hc[i] - self.hc[i - 1]);
                    b1 = -self.w[i] * self.sq[i];
                }
            }
            if i > 0 && lower != 0.0 {
                d -= lower * prev_upper;
                b0 -= lower * self.p0[i - 1];
                b1 -= lower * self.p1[i - 1];
            }
            self.diag[i] = d;
            prev_upper = upper / d;
            self.r[i] = prev_upper;
            self.p0[i] = b0 / d;
            self.p1[i] = b1 / d;
        }
        for i in (0..n - 1).rev() {
            self.p0[i] -= self.r[i] * self.p0[i + 1];
            self.p1[i] -= self.r[i] * self.p1[i + 1];
        }
    }

    /// Solves M y = rhs with the factors of the last `solve_pressures` (rhs in `p0`'s place is
    /// passed in `y`, overwritten with the solution).
    fn back_substitute(&self, y: &mut [f64]) {
        let n = self.n;
        for i in 0..n {
            let lower = if self.fixed(i).is_some() || i == 0 { 0.0 } else { -self.c[i - 1] };
            let v = if lower != 0.0 { y[i] - lower * y[i - 1] } else { y[i] };
            y[i] = v / self.diag[i];
        }
        for i in (0..n - 1).rev() {
            y[i] -= self.r[i] * y[i + 1];
        }
    }

    /// Trapezoidal integral over the face of a nodal quantity.
    fn integrate(&self, v: impl Fn(usize) -> f64) -> f64 {
        (0..self.n - 1).map(|f| 0.5 * (v(f) + v(f + 1)) * (self.xs[f + 1] - self.xs[f])).sum()
    }

    /// Net outflow capacity of node i at pressure p and squeeze rate ḣ (the complementarity
    /// multiplier: ≥ 0 where the film may rupture).
    fn multiplier(&self, i: usize, u: f64, h_dot: f64) -> f64 {
        let p = &self.p;
        self.c[i] * (p[i] - p[i + 1]) + self.c[i - 1] * (p[i] - p[i - 1]) + 0.5 * u * (self.hc[i] - self.hc[i - 1]) + self.w[i] * self.sq[i] * h_dot
    }

    /// Updates the active set from the current p; true when it changed.
    fn update_active_set(&mut self, u: f64, h_dot: f64) -> bool {
        let mut changed = false;
        let pc = self.cavitation_pressure;
        for i in 1..self.n - 1 {
            if self.dry[i] {
                if self.cavitated[i] {
                    self.cavitated[i] = false;
                }
                continue;
            }
            if self.cavitated[i] {
                if self.multiplier(i, u, h_dot) < 0.0 {
                    self.cavitated[i] = false;
                    changed = true;
                }
            } else if self.p[i] < pc {
                self.cavitated[i] = true;
                changed = true;
            }
        }
        changed
    }

    /// Asperity load and its h-derivative per unit circumference at h_min.
    fn asperity(&self, h_min: f64) -> (f64, f64) {
        match &self.roughness {
            None => (0.0, 0.0),
            Some(r) => {
                let pa = |i: usize| r.contact.pressure(h_min + self.node_profile(i));
                let dpa = |i: usize| r.contact.pressure_derivative(h_min + self.node_profile(i));
                (self.integrate(pa), self.integrate(dpa))
            }
        }
    }

    /// Solves the film at h_min with the active set iterated to consistency; ḣ from `h_dot_of`
    /// (given the loads W0, W1 and the asperity load), returns ḣ.
    fn solve_at(&mut self, h_min: f64, cond: &FilmConditions, h_dot_of: &dyn Fn(f64, f64) -> f64) -> Result<f64, String> {
        self.assemble(h_min, cond);
        let u = cond.sliding_speed;
        for _ in 0..MAX_ACTIVE_SET {
            self.solve_pressures(u);
            let w0 = self.integrate(|i| self.p0[i]);
            let w1 = self.integrate(|i| self.p1[i]);
            let h_dot = h_dot_of(w0, w1);
            for i in 0..self.n {
                self.p[i] = self.p0[i] + h_dot * self.p1[i];
            }
            if !h_dot.is_finite() {
                return Err(format!("the ring film has no squeeze resistance at h_min = {h_min} m"));
            }
            if !self.update_active_set(u, h_dot) {
                return Ok(h_dot);
            }
        }
        Err(format!("the ring film's cavitation set did not settle at h_min = {h_min} m"))
    }

    /// Solves the film and the radial balance (R-2) against `load` (N/m: elastic plus back
    /// pressure times the width) in the given mode, from the guess `h_min`.
    pub fn solve(&mut self, h_min: f64, cond: &FilmConditions, load: f64, mode: Mode) -> Result<FilmSolution, String> {
        if !(cond.viscosity.is_finite() && cond.viscosity > 0.0) {
            return Err(format!("ring film viscosity must be finite and > 0, got {}", cond.viscosity));
        }
        for (name, v) in [("sliding speed", cond.sliding_speed), ("edge pressure", cond.p_lower), ("edge pressure", cond.p_upper), ("load", load)] {
            if !v.is_finite() {
                return Err(format!("ring film {name} must be finite, got {v}"));
            }
        }
        if !(cond.oil_supply >= 0.0) {
            return Err(format!("oil supply must be >= 0, got {}", cond.oil_supply));
        }
        if !(h_min.is_finite() && h_min > 0.0) {
            return Err(format!("ring minimum film must be finite and > 0, got {h_min}"));
        }
        let u = cond.sliding_speed;
        let (h, h_dot, iterations) = match mode {
            Mode::Given { h_dot } => {
                self.solve_at(h_min, cond, &|_, _| h_dot)?;
                (h_min, h_dot, 0)
            }
            Mode::Rate => {
                let (wa, _) = self.asperity(h_min);
                let h_dot = self.solve_at(h_min, cond, &|w0, w1| (load - wa - w0) / w1)?;
                (h_min, h_dot, 0)
            }
            Mode::Step { h_prev, dt } => {
                if !(dt.is_finite() && dt > 0.0) || !(h_prev.is_finite() && h_prev > 0.0) {
                    return Err(format!("ring film step needs dt > 0 and h_prev > 0, got {dt}, {h_prev}"));
                }
                let mut h = h_min;
                let mut converged = None;
                for it in 0..MAX_NEWTON {
                    let h_dot = (h - h_prev) / dt;
                    self.solve_at(h, cond, &|_, _| h_dot)?;
                    let (wa, dwa) = self.asperity(h);
                    let w = self.integrate(|i| self.p[i]);
                    let w1 = self.integrate(|i| self.p1[i]);
                    // ∂W/∂h at fixed ḣ: M⁻¹ of (∂b/∂h − ∂M/∂h p) on the free rows.
                    let mut y = std::mem::take(&mut self.y);
                    for i in 0..self.n {
                        y[i] = if self.fixed(i).is_some() {
                            0.0
                        } else {
                            -0.5 * u * (self.dhc[i] - self.dhc[i - 1])
                                - self.dc[i] * (self.p[i] - self.p[i + 1])
                                - self.dc[i - 1] * (self.p[i] - self.p[i - 1])
                        };
                    }
                    self.back_substitute(&mut y);
                    let dw = self.integrate(|i| y[i]);
                    self.y = y;
                    let f = w + wa - load;
                    let df = dw + w1 / dt + dwa;
                    if !(f.is_finite() && df.is_finite()) || df == 0.0 {
                        return Err(format!("the ring film step failed at h_min = {h} m"));
                    }
                    let mut next = h - f / df;
                    if next <= 0.1 * h {
                        next = 0.1 * h;
                    } else if next > 10.0 * h {
                        next = 10.0 * h;
                    }
                    let dh = next - h;
                    h = next;
                    if dh.abs() <= 1e-10 * h {
                        converged = Some(it + 1);
                        break;
                    }
                }
                let Some(it) = converged else {
                    return Err(format!("the ring film step did not converge (h_min = {h} m, dt = {dt} s)"));
                };
                let h_dot = (h - h_prev) / dt;
                self.solve_at(h, cond, &|_, _| h_dot)?;
                (h, h_dot, it)
            }
        };
        Ok(self.results(h, h_dot, cond, iterations))
    }

    /// Loads and friction of the solved film.
    fn results(&self, h_min: f64, h_dot: f64, cond: &FilmConditions, iterations: usize) -> FilmSolution {
        let u = cond.sliding_speed;
        let mu = cond.viscosity;
        let film_load = self.integrate(|i| self.p[i]);
        let (asperity_load, _) = self.asperity(h_min);
        let (k_fs, sigma) = match &self.roughness {
            Some(r) => (2.0 * r.liner_share - 1.0, r.contact.sigma),
            None => (0.0, f64::INFINITY),
        };
        // Viscous friction, face by face in the direction of the flow, with the fluid fraction of
        // the cavitated faces from the flux at the rupture.
        let n = self.n;
        let mut viscous = 0.0;
        let mut full_flux: Option<f64> = None;
        let order: Box<dyn Iterator<Item = usize>> = if u >= 0.0 { Box::new(0..n - 1) } else { Box::new((0..n - 1).rev()) };
        for f in order {
            if self.dry[f] && self.dry[f + 1] {
                continue;
            }
            let dx = self.xs[f + 1] - self.xs[f];
            let h = self.hf[f];
            let dpdx = (self.p[f + 1] - self.p[f]) / dx;
            let couette = 0.5 * u * self.hc[f];
            let cav = self.cavitated[f] || self.cavitated[f + 1];
            let theta = if cav && couette != 0.0 {
                full_flux.map_or(1.0, |q: f64| (q / couette).clamp(0.0, 1.0))
            } else {
                full_flux = Some(self.c[f] * (self.p[f] - self.p[f + 1]) + couette);
                1.0
            };
            let (phi_f, phi_fs, phi_fp) = if sigma.is_finite() {
                let s = contact::shear_stress_factors(h / sigma);
                (s.phi_f, s.phi_fs, s.phi_fp)
            } else {
                (1.0, 0.0, 1.0)
            };
            let tau = mu * u / h * (phi_f + k_fs * phi_fs) * theta - phi_fp * 0.5 * h * dpdx;
            viscous += tau * dx;
        }
        let boundary = match &self.roughness {
            Some(r) if u != 0.0 => {
                let area = self.integrate(|i| r.contact.area_fraction(h_min + self.node_profile(i)));
                u.signum() * (r.boundary_shear_strength * area + r.boundary_friction_coefficient * asperity_load)
            }
            _ => 0.0,
        };
        FilmSolution {
            h_min,
            h_dot,
            film_load,
            asperity_load,
            viscous_friction: viscous,
            boundary_friction: boundary,
            max_pressure: self.p.iter().cloned().fold(f64::NEG_INFINITY, f64::max),
            iterations,
        }
    }
}
