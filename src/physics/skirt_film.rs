//! The piston skirt–liner film: the average Reynolds equation on the thrust and anti-thrust
//! skirt panels, Greenwood–Tripp asperity contact, viscous and boundary friction, and the loads
//! they put on the piston ([`SkirtFilm`], a [`SkirtFilmModel`]).
//!
//! # Frames
//!
//! Engine frame as in `skirt.rs`: z up the cylinder axis, y lateral towards major thrust. Each
//! skirt panel is unwrapped onto a film grid of the Reynolds kernel: kernel x runs along the
//! cylinder axis from the skirt's bottom edge (x = 0) to its top edge (x = L), kernel z along
//! the arc of width W. A point of the panel sits at the angle ψ from +y, ψ = (s − W/2)/R on the
//! thrust side and π + (s − W/2)/R on the anti-thrust side (s the arc coordinate, R the bore
//! radius), at the height a = x − (L − d_pin) above the pin (d_pin below the skirt top).
//!
//! The film is solved in the piston's frame, where the skirt profile is steady and the liner
//! slides past at −V (V = `sliding_speed`, the piston's velocity relative to the liner). So the
//! kernel's surface-speed sum is U = U_piston + U_liner = −V: the entraining speed is V/2 in
//! magnitude, and ∂h/∂t is due to the secondary motion alone.
//!
//! # Film geometry (Zhu et al. 1992; Littlefair et al. 2014)
//!
//! ```text
//!   h = c + δ_p(d) + δ_th(d) + (Δ_ov/2) sin²ψ − e(x) cosψ + δ_el,                       (G-1)
//!   e(x) = e_b + (e_t − e_b) x/L,     ∂h/∂t = −(v_b + (v_t − v_b) x/L) cosψ,
//! ```
//!
//! c the radial clearance at the profile's crown, δ_p(d) the profile drop at the depth d = L − x
//! below the skirt top (a parabolic barrel or a table), δ_th = −α R (T(d) − T_ref) the thermal
//! expansion of a skirt whose temperature varies linearly from top to bottom (the profile is
//! given at T_ref), Δ_ov the ovality (diametral, thrust axis minus pin axis), e the lateral
//! position of the skirt relative to the liner at height x and δ_el the elastic deflection of
//! the skirt wall under the film and asperity pressures, δ_el = C (p + p_a) with an
//! influence-coefficient (compliance) matrix C ([`ComplianceMatrix`]).
//!
//! # Average Reynolds equation (Patir & Cheng 1978, 1979)
//!
//! ```text
//!   ∇·(φ h³/(12µ*) ∇p) = (U/2) ∂(ρ̂ h̄_T)/∂x + (U/2) σ (V_rp − V_rl) ∂(ρ̂ Φ_s)/∂x + ρ̂ ∂h̄_T/∂t,  (PC-1)
//! ```
//!
//! φ = φ_x(h/σ) (isotropic roughness, so φ_z = φ_x), h̄_T the mean local gap, Φ_s the shear-flow
//! factor of one rough surface and V_rp = σ_p²/σ² the piston's share of the composite roughness
//! (V_rl = 1 − V_rp the liner's; piston surface moving at U₁ = 0, liner at U₂ = −V in this frame).
//! ρ̂ = ρ/ρ₀ is the Dowson–Higginson density ratio and µ* = µ/ρ̂: a compressible film is the
//! kernel's equation with these per-node fields, at a density frozen within one linear solve.
//! The kernel takes h for the conductance, h̄_T − h + σ(V_rp − V_rl)Φ_s (times ρ̂) as the
//! shear-flow thickness of its Couette term, and ρ̂ (dh̄_T/dh) ∂h/∂t = ρ̂ Φ(h/σ) ∂h/∂t as the
//! squeeze field (Φ the normal distribution function). Cavitation: Swift–Stieber
//! (complementarity, the default) or the mass-conserving JFO model, both from the kernel; the
//! mass-conserving film is solved at its steady state with the current squeeze (no film history
//! is carried between steps). Both skirt edges and both arc edges are at ambient (crankcase)
//! pressure: the skirt sits below the oil-control ring, so the cylinder pressure does not
//! reach it.
//!
//! Oil supply: flooded, or limited by an oil film of thickness h_oil on the liner. The liner
//! carries V·h_oil into the gap at the leading edge (the top edge when the piston moves up); a
//! full film with no pressure gradient carries V·h/2, so the gap is filled from the meniscus
//! where h = 2 h_oil (Tipei 1957's starved-inlet picture). Swift–Stieber: the nodes between the
//! leading edge and the meniscus are held at ambient pressure with fluid fraction 2h_oil/h. JFO:
//! the leading-edge nodes enter with fluid fraction min(1, 2h_oil/h) and the kernel transports it.
//!
//! # Rheology (`lubricant.rs`)
//!
//! µ = µ(T_liner, p, γ̇) per node: Vogel at the liner temperature (the film is taken isothermal
//! at the liner temperature), the lubricant's pressure law (Roelands for SAE 20W50), Cross
//! shear thinning at the Couette shear rate γ̇ = |V|/h, and the Dowson–Higginson density. A
//! pressure-dependent viscosity or density and a compliant skirt make the film nonlinear in p;
//! it is solved by fixed-point iteration (the deflection under-relaxed) to the tolerance of
//! [`SkirtParameters::tolerance`].
//!
//! # Contact and friction
//!
//! Asperity pressure p_a = K E' F_{5/2}(h/σ) per node (Greenwood & Tripp 1970–71, `contact.rs`).
//! Shear stress of the film on the piston along z (PC-2 seen from the piston surface, whose
//! fluid velocity is 0 while the liner's is −V):
//!
//! ```text
//!   τ_v = −µ V/h (φ_f + (V_rp − V_rl) φ_fs) − φ_fp (h/2) ∂p/∂z,      τ_b = −µ_b p_a sign V,   (F-1)
//! ```
//!
//! the viscous term scaled by the fluid fraction (1 in a Swift–Stieber film except ahead of a
//! starved meniscus; θ of the JFO film).
//!
//! # Loads (on the piston; `skirt.rs` conventions)
//!
//! ```text
//!   F_y = −∫∫ (p + p_a) cosψ dA,   M = ∫∫ [−(p + p_a) cosψ a − τ (y − y_pin)] dA,   F_z = ∫∫ τ dA,
//! ```
//!
//! y = R cosψ the lateral position of the skirt surface, y_pin the pin offset. The damping
//! ∂(F_y, M)/∂(v_t, v_b) comes from the Swift–Stieber factorisation: for a fixed cavitation set
//! the discrete film equation is linear in ∂h/∂t, so each squeeze velocity is one extra back
//! substitution. It is exact for a rigid skirt with a pressure-independent viscosity and
//! density; otherwise it is the tangent of the last linear solve (viscosity, density and
//! deflection frozen). The mass-conserving film has no kept factor: its damping is the central
//! difference of two extra solves per velocity.

// Film kernels index parallel per-node arrays by node number.
#![allow(clippy::needless_range_loop)]

use super::contact::{self, GreenwoodTripp};
use super::lubricant::{Lubricant, PressureViscosity};
use super::reynolds::{Boundary, Grid, Reynolds, XBoundary};
use super::skirt::{SkirtFilmModel, SkirtLoads, SkirtOperating, SkirtPosition};
use std::sync::Arc;

pub use super::reynolds::Cavitation;

const CELSIUS_ZERO_K: f64 = 273.15;

/// Radial profile of the skirt: the drop of the skirt surface below its crown (m), a function of
/// the depth d below the skirt top.
#[derive(Clone, Debug, PartialEq)]
pub enum SkirtProfile {
    /// Barrel of two parabolas meeting at the crown: δ = drop_top ((d_c − d)/d_c)² above the
    /// crown, drop_bottom ((d − d_c)/(L − d_c))² below it.
    Parabolic { crown_below_top: f64, drop_top: f64, drop_bottom: f64 },
    /// Tabulated (linear interpolation, held at the ends), e.g. read from a resource file.
    Table(ProfileTable),
}

impl SkirtProfile {
    /// Profile drop at the depth d below the skirt top (m), skirt length `length`.
    pub fn drop_at(&self, depth: f64, length: f64) -> f64 {
        match self {
            SkirtProfile::Parabolic { crown_below_top: dc, drop_top, drop_bottom } => {
                if depth < *dc {
                    drop_top * ((dc - depth) / dc).powi(2)
                } else {
                    drop_bottom * ((depth - dc) / (length - dc)).powi(2)
                }
            }
            SkirtProfile::Table(t) => t.drop_at(depth),
        }
    }

    fn validate(&self, length: f64) -> Result<(), String> {
        match self {
            SkirtProfile::Parabolic { crown_below_top, drop_top, drop_bottom } => {
                if !(crown_below_top.is_finite() && *crown_below_top > 0.0 && *crown_below_top < length) {
                    return Err(format!("skirt profile: crown_below_top must be inside (0, skirt_length = {length}), got {crown_below_top}"));
                }
                for (n, v) in [("drop_top", drop_top), ("drop_bottom", drop_bottom)] {
                    if !(v.is_finite() && *v >= 0.0) {
                        return Err(format!("skirt profile: {n} must be finite and >= 0, got {v}"));
                    }
                }
                Ok(())
            }
            SkirtProfile::Table(_) => Ok(()),
        }
    }
}

/// A tabulated skirt profile: depth below the skirt top (m, increasing) and radial drop (m).
///
/// Text format (resource file `*.csv`): lines `depth_m,drop_m`; `#` starts a comment; blank
/// lines and a header line starting with a letter are skipped. At least two rows, depths
/// strictly increasing, drops finite.
#[derive(Clone, Debug, PartialEq)]
pub struct ProfileTable {
    depth: Vec<f64>,
    drop: Vec<f64>,
}

impl ProfileTable {
    pub fn new(depth: Vec<f64>, drop: Vec<f64>) -> Result<Self, String> {
        if depth.len() != drop.len() || depth.len() < 2 {
            return Err(format!("skirt profile table: needs >= 2 rows of (depth, drop), got {} depths and {} drops", depth.len(), drop.len()));
        }
        for i in 0..depth.len() {
            if !(depth[i].is_finite() && drop[i].is_finite()) {
                return Err(format!("skirt profile table: row {} is not finite", i + 1));
            }
            if i > 0 && depth[i] <= depth[i - 1] {
                return Err(format!("skirt profile table: depths must increase strictly (row {}: {} after {})", i + 1, depth[i], depth[i - 1]));
            }
        }
        Ok(ProfileTable { depth, drop })
    }

    /// Parses the text format above.
    pub fn parse(text: &str) -> Result<Self, String> {
        let (mut depth, mut drop) = (vec![], vec![]);
        for (n, line) in text.lines().enumerate() {
            let line = line.split('#').next().unwrap_or("").trim();
            if line.is_empty() || line.starts_with(|c: char| c.is_ascii_alphabetic()) {
                continue;
            }
            let f: Vec<&str> = line.split(',').map(str::trim).collect();
            if f.len() != 2 {
                return Err(format!("skirt profile table, line {}: expected `depth_m,drop_m`, got `{line}`", n + 1));
            }
            let num = |s: &str| s.parse::<f64>().map_err(|e| format!("skirt profile table, line {}: `{s}`: {e}", n + 1));
            depth.push(num(f[0])?);
            drop.push(num(f[1])?);
        }
        Self::new(depth, drop)
    }

    pub fn read(path: &std::path::Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("skirt profile table {}: {e}", path.display()))?;
        Self::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Linear interpolation, held at the end values outside the table.
    pub fn drop_at(&self, depth: f64) -> f64 {
        let (d, v) = (&self.depth, &self.drop);
        if depth <= d[0] {
            return v[0];
        }
        let n = d.len();
        if depth >= d[n - 1] {
            return v[n - 1];
        }
        let i = d.partition_point(|&x| x <= depth) - 1;
        v[i] + (v[i + 1] - v[i]) * (depth - d[i]) / (d[i + 1] - d[i])
    }
}

/// Thermal expansion of the skirt: temperature linear from the top edge to the bottom edge,
/// radial growth α R (T − T_ref) against the profile given at T_ref.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThermalProfile {
    /// Linear expansion coefficient of the piston, 1/K.
    pub expansion_coefficient: f64,
    /// Skirt temperature at the top and bottom edge, K.
    pub temperature_top: f64,
    pub temperature_bottom: f64,
    /// Temperature at which clearance and profile are given, K.
    pub temperature_reference: f64,
}

impl ThermalProfile {
    /// δ_th(d) = −α R (T(d) − T_ref) (m), d the depth below the top, L the skirt length.
    pub fn film_change(&self, depth: f64, length: f64, radius: f64) -> f64 {
        let t = self.temperature_top + (self.temperature_bottom - self.temperature_top) * depth / length;
        -self.expansion_coefficient * radius * (t - self.temperature_reference)
    }
}

/// Lubricant supply at the skirt's leading edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum OilSupply {
    /// Fully flooded edges.
    Flooded,
    /// An oil film of this thickness (m) on the liner ahead of the skirt.
    LinerFilm { thickness: f64 },
}

/// Elasticity of the skirt wall.
#[derive(Clone, Debug, PartialEq)]
pub enum SkirtCompliance {
    Rigid,
    /// The analytic default: a uniform wall of thickness t, modulus E, Poisson ratio ν, each
    /// axial station bending as a plate strip clamped at the panel's arc ends
    /// ([`ComplianceMatrix::uniform_wall`]).
    UniformWall { thickness: f64, youngs_modulus: f64, poisson_ratio: f64 },
    /// An influence-coefficient matrix from a resource file (e.g. reduced from a finite-element
    /// model), the same for both panels (mirror-symmetric skirt).
    Matrix(Arc<ComplianceMatrix>),
}

/// Influence coefficients of one skirt panel: the radial deflection (m, positive opening the
/// film) of node i under a pressure of 1 Pa at node j, δ = C p, stored sparse by rows. Nodes are
/// numbered as the film grid: index = i_axial · n_circumferential + j_circumferential, i_axial
/// from the skirt bottom, j along the arc.
///
/// Text format (resource file): `#` comments; first data line `n_axial n_circumferential`; then
/// one line `i j c` per nonzero coefficient (node indices as above, c in m/Pa). Entries may come
/// in any order; repeated entries add.
#[derive(Clone, Debug, PartialEq)]
pub struct ComplianceMatrix {
    nodes_axial: usize,
    nodes_circumferential: usize,
    row_start: Vec<usize>,
    col: Vec<u32>,
    val: Vec<f64>,
}

impl ComplianceMatrix {
    pub fn from_triplets(nodes_axial: usize, nodes_circumferential: usize, entries: &[(usize, usize, f64)]) -> Result<Self, String> {
        let n = nodes_axial * nodes_circumferential;
        if nodes_axial < 3 || nodes_circumferential < 3 {
            return Err(format!("compliance matrix: needs at least 3 × 3 nodes, got {nodes_axial} × {nodes_circumferential}"));
        }
        let mut rows: Vec<Vec<(u32, f64)>> = vec![vec![]; n];
        for &(i, j, c) in entries {
            if i >= n || j >= n {
                return Err(format!("compliance matrix: entry ({i}, {j}) outside the {n} nodes"));
            }
            if !c.is_finite() {
                return Err(format!("compliance matrix: entry ({i}, {j}) is not finite: {c}"));
            }
            rows[i].push((j as u32, c));
        }
        let mut m = ComplianceMatrix { nodes_axial, nodes_circumferential, row_start: vec![0], col: vec![], val: vec![] };
        for mut r in rows {
            r.sort_by_key(|e| e.0);
            let mut last = u32::MAX;
            for (j, c) in r {
                if j == last {
                    *m.val.last_mut().expect("a previous entry") += c;
                } else {
                    m.col.push(j);
                    m.val.push(c);
                    last = j;
                }
            }
            m.row_start.push(m.col.len());
        }
        Ok(m)
    }

    /// Parses the text format above.
    pub fn parse(text: &str) -> Result<Self, String> {
        let mut size: Option<(usize, usize)> = None;
        let mut entries = vec![];
        for (n, line) in text.lines().enumerate() {
            let line = line.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            let f: Vec<&str> = line.split_whitespace().collect();
            let bad = || format!("compliance matrix, line {}: cannot read `{line}`", n + 1);
            match size {
                None => {
                    if f.len() != 2 {
                        return Err(format!("compliance matrix, line {}: expected `n_axial n_circumferential`, got `{line}`", n + 1));
                    }
                    size = Some((f[0].parse().map_err(|_| bad())?, f[1].parse().map_err(|_| bad())?));
                }
                Some(_) => {
                    if f.len() != 3 {
                        return Err(format!("compliance matrix, line {}: expected `i j c`, got `{line}`", n + 1));
                    }
                    entries.push((f[0].parse().map_err(|_| bad())?, f[1].parse().map_err(|_| bad())?, f[2].parse().map_err(|_| bad())?));
                }
            }
        }
        let (na, nc) = size.ok_or("compliance matrix: empty file (no size line)")?;
        Self::from_triplets(na, nc, &entries)
    }

    pub fn read(path: &std::path::Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("compliance matrix {}: {e}", path.display()))?;
        Self::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// The text format (full precision), for writing a resource file.
    pub fn to_text(&self) -> String {
        let mut s = format!("# skirt panel compliance: i j c (m/Pa), nodes i_axial*n_circ + j_circ\n{} {}\n", self.nodes_axial, self.nodes_circumferential);
        for i in 0..self.row_start.len() - 1 {
            for q in self.row_start[i]..self.row_start[i + 1] {
                s.push_str(&format!("{i} {} {:e}\n", self.col[q], self.val[q]));
            }
        }
        s
    }

    /// The analytic default for a uniform skirt wall. Each axial station of the panel is taken as
    /// a plate strip in cylindrical bending, clamped at the two arc ends (the pin-boss struts)
    /// and free of its neighbours; the wall's curvature (and so its membrane stiffness) is
    /// neglected, which errs on the soft side. A line load P (N/m of axial width) at arc
    /// position a on a strip of span W deflects it at s ≤ a by (Roark, fixed–fixed beam, point
    /// load, with the plate rigidity D = E t³/(12(1 − ν²)) per unit width)
    ///   w(s; a) = P (W − a)² s² [3aW − s(3a + W − a)] / (6 D W³),   w(s; a) = w(W − s; W − a) for s > a,
    /// symmetric in (s, a) (Maxwell–Betti). The node force of a pressure p_j is p_j ds_j per unit
    /// width (ds_j the node's share of the arc), so C_ij = w(s_i; s_j)|_{P=1} ds_j, coupling only
    /// the nodes of the same axial station.
    pub fn uniform_wall(nodes_axial: usize, nodes_circumferential: usize, arc_length: f64, thickness: f64, youngs_modulus: f64, poisson_ratio: f64) -> Result<Self, String> {
        for (n, v) in [("wall thickness", thickness), ("Young's modulus", youngs_modulus), ("arc length", arc_length)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("uniform skirt wall: {n} must be finite and > 0, got {v}"));
            }
        }
        if !(poisson_ratio.is_finite() && (0.0..0.5).contains(&poisson_ratio)) {
            return Err(format!("uniform skirt wall: Poisson ratio must be in [0, 0.5), got {poisson_ratio}"));
        }
        let d = youngs_modulus * thickness.powi(3) / (12.0 * (1.0 - poisson_ratio * poisson_ratio));
        let nc = nodes_circumferential;
        let ds = arc_length / (nc - 1) as f64;
        let mut entries = Vec::with_capacity(nodes_axial * nc * nc);
        for ia in 0..nodes_axial {
            for i in 1..nc - 1 {
                for j in 1..nc - 1 {
                    let w = clamped_strip_deflection(i as f64 * ds, j as f64 * ds, arc_length) / d * ds;
                    entries.push((ia * nc + i, ia * nc + j, w));
                }
            }
        }
        Self::from_triplets(nodes_axial, nodes_circumferential, &entries)
    }

    pub fn nodes(&self) -> (usize, usize) {
        (self.nodes_axial, self.nodes_circumferential)
    }

    /// δ = C p.
    pub fn apply(&self, p: &[f64], out: &mut [f64]) {
        for i in 0..out.len() {
            let mut s = 0.0;
            for q in self.row_start[i]..self.row_start[i + 1] {
                s += self.val[q] * p[self.col[q] as usize];
            }
            out[i] = s;
        }
    }

    /// Coefficient C_ij (0 where not stored).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let r = &self.col[self.row_start[i]..self.row_start[i + 1]];
        r.binary_search(&(j as u32)).map_or(0.0, |q| self.val[self.row_start[i] + q])
    }
}

/// w(s; a) D / P of a clamped–clamped strip of span W (see [`ComplianceMatrix::uniform_wall`]).
fn clamped_strip_deflection(s: f64, a: f64, span: f64) -> f64 {
    let (s, a) = if s <= a { (s, a) } else { (span - s, span - a) };
    let b = span - a;
    b * b * s * s * (3.0 * a * span - s * (3.0 * a + b)) / (6.0 * span.powi(3))
}

/// Parameters of the skirt film. SI units throughout.
#[derive(Clone, Debug, PartialEq)]
pub struct SkirtParameters {
    /// Liner bore radius R (m).
    pub bore_radius: f64,
    /// Radial clearance at the profile's crown, at the reference temperature (m).
    pub radial_clearance: f64,
    /// Axial length of the skirt L (m).
    pub skirt_length: f64,
    /// Arc length of each skirt panel W (m), centred on the thrust and anti-thrust axes.
    pub skirt_arc_length: f64,
    /// Depth of the gudgeon-pin axis below the skirt top (m).
    pub pin_below_top: f64,
    /// Lateral offset of the pin axis from the piston axis, + towards thrust (m).
    pub pin_offset: f64,
    pub profile: SkirtProfile,
    /// Ovality Δ_ov: thrust-axis minus pin-axis diameter (m, ≥ 0).
    pub ovality: f64,
    pub thermal: Option<ThermalProfile>,
    /// Composite rms roughness σ (m); also the σ of `asperity`.
    pub roughness: f64,
    /// The piston's share V_rp = σ_p²/σ² of the composite roughness (0…1; 0.5 equal roughness,
    /// no shear flow).
    pub piston_roughness_share: f64,
    /// Use the Patir–Cheng flow and shear-stress factors (else the smooth-film equations).
    pub flow_factors: bool,
    pub asperity: GreenwoodTripp,
    /// Boundary friction coefficient µ_b of the asperity load.
    pub boundary_friction: f64,
    pub lubricant: Lubricant,
    /// Dowson–Higginson density in the film (else incompressible).
    pub compressible: bool,
    pub cavitation: Cavitation,
    pub supply: OilSupply,
    /// Film grid nodes along the axis and along each arc.
    pub nodes_axial: usize,
    pub nodes_circumferential: usize,
    pub compliance: SkirtCompliance,
    /// Under-relaxation of the deflection in the fixed-point iteration (0, 1].
    pub relaxation: f64,
    /// Convergence of the fixed-point iteration: change of the deflection below tolerance × σ and
    /// of the peak pressure below tolerance relative.
    pub tolerance: f64,
    pub max_iterations: usize,
    /// Floor of the film gap passed to the Reynolds equation (m): where the asperities carry the
    /// load the nominal gap can approach zero; the film there is held at this gap (the asperity
    /// pressure uses the true gap).
    pub min_film_gap: f64,
}

/// Typical aluminium-alloy piston and liner (ASSUMED where a paper gives none): E = 70 GPa,
/// ν = 0.33 for both, E' = 2/[2(1 − ν²)/E] = 78.5 GPa.
fn aluminium_composite_modulus() -> f64 {
    contact::composite_modulus(70e9, 0.33, 70e9, 0.33)
}

impl Default for SkirtParameters {
    /// The Honda CRF450R skirt, [`SkirtParameters::honda_crf450r`].
    fn default() -> Self {
        Self::honda_crf450r()
    }
}

impl SkirtParameters {
    /// Honda CRF450R (Littlefair et al. 2014, "Transient tribo-dynamics of thermo-elastic
    /// compliant high-performance piston skirts", DESIGN.md): bore 96 mm, skirt 27 mm axial ×
    /// 47 mm arc, pin 13 mm below the skirt top, no pin offset, 18 µm minimum clearance, 0.4 µm
    /// composite roughness, liner 110 °C (the liner temperature is an operating input), a
    /// 27 × 47 film grid (1 mm spacing). Values marked ASSUMED are not in the paper.
    pub fn honda_crf450r() -> Self {
        let sigma = 0.4e-6;
        SkirtParameters {
            bore_radius: 0.048,
            radial_clearance: 18e-6,
            skirt_length: 0.027,
            skirt_arc_length: 0.047,
            pin_below_top: 0.013,
            pin_offset: 0.0,
            // ASSUMED: barrel crown at the pin height, 15 µm drop at the top edge, 10 µm at the
            // bottom edge (the paper's profile is not tabulated).
            profile: SkirtProfile::Parabolic { crown_below_top: 0.013, drop_top: 15e-6, drop_bottom: 10e-6 },
            // ASSUMED: 0.1 mm diametral ovality.
            ovality: 0.1e-3,
            // ASSUMED: forged aluminium (α = 2.2e-5 /K), skirt 10 K hotter at the top than at the
            // bottom about a 150 °C reference.
            thermal: Some(ThermalProfile {
                expansion_coefficient: 2.2e-5,
                temperature_top: CELSIUS_ZERO_K + 155.0,
                temperature_bottom: CELSIUS_ZERO_K + 145.0,
                temperature_reference: CELSIUS_ZERO_K + 150.0,
            }),
            roughness: sigma,
            // ASSUMED: equal roughness of skirt and liner.
            piston_roughness_share: 0.5,
            flow_factors: true,
            // ASSUMED: ηβσ = 0.04, σ/β = 1e-3 (typical of run-in engine surfaces), aluminium E'.
            asperity: GreenwoodTripp::new(sigma, 0.04, 1e-3, aluminium_composite_modulus()).expect("valid constants"),
            // ASSUMED: boundary friction 0.1.
            boundary_friction: 0.1,
            // ASSUMED: SAE 20W50 (the paper's oil grade is not used here).
            lubricant: Lubricant::sae_20w50(),
            compressible: true,
            cavitation: Cavitation::SwiftStieber,
            supply: OilSupply::Flooded,
            nodes_axial: 27,
            nodes_circumferential: 47,
            compliance: SkirtCompliance::Rigid,
            relaxation: 0.7,
            tolerance: 1e-6,
            max_iterations: 200,
            min_film_gap: 0.05e-6,
        }
    }

    /// Ricardo E6 (paper "A multi-physics multi-scale approach in engine design analysis"):
    /// bore 76.2 mm, skirt clearance 100 µm. Skirt size, profile and roughness are ASSUMED.
    pub fn ricardo_e6() -> Self {
        let sigma = 0.5e-6;
        SkirtParameters {
            bore_radius: 0.0381,
            radial_clearance: 100e-6,
            // ASSUMED: 40 mm skirt, 50 mm arc, pin 15 mm below the top, crown 20 mm below.
            skirt_length: 0.040,
            skirt_arc_length: 0.050,
            pin_below_top: 0.015,
            profile: SkirtProfile::Parabolic { crown_below_top: 0.020, drop_top: 20e-6, drop_bottom: 10e-6 },
            ovality: 0.0,
            thermal: None,
            roughness: sigma,
            // ASSUMED: ηβσ = 0.04, σ/β = 1e-3, cast-iron liner on an aluminium piston.
            asperity: GreenwoodTripp::new(sigma, 0.04, 1e-3, contact::composite_modulus(70e9, 0.33, 120e9, 0.26)).expect("valid constants"),
            nodes_axial: 31,
            nodes_circumferential: 41,
            ..Self::honda_crf450r()
        }
    }

    /// Four-stroke gasoline engine with liner vibration (paper "The tribo-dynamics performance
    /// of the lubricated piston skirt–cylinder system considering the cylinder liner
    /// vibration"): piston radius 36.485 mm, 15 µm radial clearance (bore radius = piston
    /// radius + clearance), skirt 28 mm, pin 11.8 mm below the top, pin offset 0.7 mm, asperity
    /// friction 0.13, Greenwood–Tripp K = 1.198e-4, SAE 20W50. Arc, profile, σ, σ/β and E' are
    /// ASSUMED.
    pub fn liner_vibration_gasoline() -> Self {
        let sigma = 0.5e-6; // ASSUMED
        SkirtParameters {
            bore_radius: 0.036485 + 15e-6,
            radial_clearance: 15e-6,
            skirt_length: 0.028,
            // ASSUMED: 45 mm arc (≈ 70° of the piston).
            skirt_arc_length: 0.045,
            pin_below_top: 0.0118,
            pin_offset: 0.7e-3,
            // ASSUMED: crown at the pin, 15/10 µm drops.
            profile: SkirtProfile::Parabolic { crown_below_top: 0.0118, drop_top: 15e-6, drop_bottom: 10e-6 },
            ovality: 0.0,
            thermal: None,
            roughness: sigma,
            // Paper: K = 1.198e-4; ASSUMED σ/β = 1e-3 and the aluminium E'.
            asperity: GreenwoodTripp::from_k(1.198e-4, sigma, 1e-3, aluminium_composite_modulus()).expect("valid constants"),
            boundary_friction: 0.13,
            lubricant: Lubricant::sae_20w50(),
            nodes_axial: 29,
            nodes_circumferential: 45,
            ..Self::honda_crf450r()
        }
    }

    /// Checks every parameter; the error names it.
    pub fn validate(&self) -> Result<(), String> {
        let pos = |n: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!("skirt film: {n} must be finite and > 0, got {v}"))
            }
        };
        pos("bore_radius", self.bore_radius)?;
        pos("radial_clearance", self.radial_clearance)?;
        pos("skirt_length", self.skirt_length)?;
        pos("skirt_arc_length", self.skirt_arc_length)?;
        pos("roughness", self.roughness)?;
        pos("tolerance", self.tolerance)?;
        pos("min_film_gap", self.min_film_gap)?;
        if self.skirt_arc_length >= std::f64::consts::PI * self.bore_radius {
            return Err(format!("skirt film: skirt_arc_length {} must be below half the circumference π R = {}", self.skirt_arc_length, std::f64::consts::PI * self.bore_radius));
        }
        if !(self.pin_below_top.is_finite() && (0.0..=self.skirt_length).contains(&self.pin_below_top)) {
            return Err(format!("skirt film: pin_below_top must be within the skirt [0, {}], got {}", self.skirt_length, self.pin_below_top));
        }
        if !(self.pin_offset.is_finite() && self.pin_offset.abs() < self.bore_radius) {
            return Err(format!("skirt film: pin_offset must be finite and inside the bore, got {}", self.pin_offset));
        }
        if !(self.ovality.is_finite() && self.ovality >= 0.0) {
            return Err(format!("skirt film: ovality must be finite and >= 0, got {}", self.ovality));
        }
        if !(self.piston_roughness_share.is_finite() && (0.0..=1.0).contains(&self.piston_roughness_share)) {
            return Err(format!("skirt film: piston_roughness_share must be in [0, 1], got {}", self.piston_roughness_share));
        }
        if !(self.boundary_friction.is_finite() && self.boundary_friction >= 0.0) {
            return Err(format!("skirt film: boundary_friction must be finite and >= 0, got {}", self.boundary_friction));
        }
        if !(self.relaxation.is_finite() && self.relaxation > 0.0 && self.relaxation <= 1.0) {
            return Err(format!("skirt film: relaxation must be in (0, 1], got {}", self.relaxation));
        }
        if self.max_iterations == 0 {
            return Err("skirt film: max_iterations must be >= 1".into());
        }
        if (self.asperity.sigma - self.roughness).abs() > 1e-9 * self.roughness {
            return Err(format!("skirt film: the Greenwood–Tripp σ ({}) must equal the roughness ({})", self.asperity.sigma, self.roughness));
        }
        for (n, v) in [("nodes_axial", self.nodes_axial), ("nodes_circumferential", self.nodes_circumferential)] {
            if !(3..=2001).contains(&v) {
                return Err(format!("skirt film: {n} must be in [3, 2001], got {v}"));
            }
        }
        self.profile.validate(self.skirt_length)?;
        if let Some(t) = &self.thermal {
            for (n, v) in [("expansion_coefficient", t.expansion_coefficient), ("temperature_top", t.temperature_top), ("temperature_bottom", t.temperature_bottom), ("temperature_reference", t.temperature_reference)] {
                if !(v.is_finite() && v >= 0.0) {
                    return Err(format!("skirt film: thermal {n} must be finite and >= 0, got {v}"));
                }
            }
        }
        if let OilSupply::LinerFilm { thickness } = self.supply {
            pos("supply oil film thickness", thickness)?;
        }
        match &self.compliance {
            SkirtCompliance::Rigid | SkirtCompliance::UniformWall { .. } => {}
            SkirtCompliance::Matrix(m) => {
                if m.nodes() != (self.nodes_axial, self.nodes_circumferential) {
                    return Err(format!("skirt film: the compliance matrix is for {:?} nodes, the film grid has ({}, {})", m.nodes(), self.nodes_axial, self.nodes_circumferential));
                }
            }
        }
        self.lubricant.validate()
    }

    /// The film gap of the undeformed, centred skirt at depth d and angle ψ from the panel's
    /// axis: c + δ_p + δ_th + (Δ_ov/2) sin²ψ (G-1 without the lateral position).
    pub fn centred_gap(&self, depth: f64, psi: f64) -> f64 {
        let th = self.thermal.map_or(0.0, |t| t.film_change(depth, self.skirt_length, self.bore_radius));
        self.radial_clearance + self.profile.drop_at(depth, self.skirt_length) + th + 0.5 * self.ovality * psi.sin().powi(2)
    }
}

/// One panel: its kernel and the per-node geometry.
#[derive(Clone, Debug)]
struct Panel {
    /// +1 thrust, −1 anti-thrust: cos of the node's angle from +y is side·cosψ_j.
    side: f64,
    k: Reynolds,
    /// Centred gap per node (m).
    base: Vec<f64>,
    /// Deflection per node (m).
    deflection: Vec<f64>,
    // Last solution, per node.
    gap: Vec<f64>,
    asperity: Vec<f64>,
    mu: Vec<f64>,
    fluid: Vec<f64>,
    converged_once: bool,
}

/// Per-axial-row and per-arc-column geometry shared by both panels.
#[derive(Clone, Debug)]
struct Layout {
    ni: usize,
    nj: usize,
    /// x/L of each axial row (0 bottom, 1 top) and its height above the pin (m).
    frac: Vec<f64>,
    height: Vec<f64>,
    /// cosψ of each arc column (on the thrust panel; the anti-thrust panel has −cosψ).
    cos: Vec<f64>,
}

/// The skirt film, a [`SkirtFilmModel`].
#[derive(Clone, Debug)]
pub struct SkirtFilm {
    params: SkirtParameters,
    layout: Layout,
    compliance: Option<Arc<ComplianceMatrix>>,
    panels: [Panel; 2],
    /// Fixed-point iterations of the last `loads` call (both panels).
    pub last_iterations: usize,
    scratch: Scratch,
}

#[derive(Clone, Debug, Default)]
struct Scratch {
    h: Vec<f64>,
    dhdt: Vec<f64>,
    mu_star: Vec<f64>,
    phi: Vec<f64>,
    shear: Vec<f64>,
    squeeze_factor: Vec<f64>,
    rho: Vec<f64>,
    load: Vec<f64>,
    new_deflection: Vec<f64>,
    dp: Vec<f64>,
    d_dhdt: Vec<f64>,
}

/// The integrated loads of one panel.
#[derive(Clone, Copy, Debug, Default)]
struct PanelLoads {
    hydrodynamic_force: f64,
    hydrodynamic_moment: f64,
    asperity_force: f64,
    asperity_moment: f64,
    friction: f64,
    friction_moment: f64,
    normal: f64,
    min_film: f64,
    max_pressure: f64,
}

impl SkirtFilm {
    pub fn new(params: SkirtParameters) -> Result<Self, String> {
        params.validate()?;
        let (ni, nj) = (params.nodes_axial, params.nodes_circumferential);
        let (l, w, r) = (params.skirt_length, params.skirt_arc_length, params.bore_radius);
        let grid = Grid {
            nx: ni - 1,
            nz: nj - 1,
            lx: l,
            lz: w,
            x_boundary: XBoundary::Open { lower: Boundary::AMBIENT, upper: Boundary::AMBIENT },
            z_lower: Boundary::AMBIENT,
            z_upper: Boundary::AMBIENT,
        };
        let mu0 = params.lubricant.viscosity(CELSIUS_ZERO_K + 100.0, 0.0, 0.0);
        let k = Reynolds::new(grid, mu0)?;
        let frac: Vec<f64> = (0..ni).map(|i| i as f64 / (ni - 1) as f64).collect();
        let height: Vec<f64> = frac.iter().map(|f| f * l - (l - params.pin_below_top)).collect();
        let psi: Vec<f64> = (0..nj).map(|j| (k.node_z(j) - 0.5 * w) / r).collect();
        let cos: Vec<f64> = psi.iter().map(|p| p.cos()).collect();
        let n = ni * nj;
        let mut base = vec![0.0; n];
        for i in 0..ni {
            for j in 0..nj {
                base[k.index(i, j)] = params.centred_gap(l - k.node_x(i), psi[j]);
            }
        }
        let compliance = match &params.compliance {
            SkirtCompliance::Rigid => None,
            SkirtCompliance::UniformWall { thickness, youngs_modulus, poisson_ratio } => Some(Arc::new(ComplianceMatrix::uniform_wall(ni, nj, w, *thickness, *youngs_modulus, *poisson_ratio)?)),
            SkirtCompliance::Matrix(m) => Some(m.clone()),
        };
        let panel = |side| Panel {
            side,
            k: k.clone(),
            base: base.clone(),
            deflection: vec![0.0; n],
            gap: vec![0.0; n],
            asperity: vec![0.0; n],
            mu: vec![mu0; n],
            fluid: vec![1.0; n],
            converged_once: false,
        };
        let z = || vec![0.0; n];
        let scratch = Scratch { h: z(), dhdt: z(), mu_star: z(), phi: z(), shear: z(), squeeze_factor: z(), rho: z(), load: z(), new_deflection: z(), dp: z(), d_dhdt: z() };
        Ok(SkirtFilm { params, layout: Layout { ni, nj, frac, height, cos }, compliance, panels: [panel(1.0), panel(-1.0)], last_iterations: 0, scratch })
    }

    pub fn parameters(&self) -> &SkirtParameters {
        &self.params
    }

    /// Film pressure (Pa), gap (m), asperity pressure (Pa) and fluid fraction per node of the
    /// last solution, of the thrust (`thrust` = true) or anti-thrust panel; node index
    /// i_axial · n_circumferential + j.
    pub fn panel_fields(&self, thrust: bool) -> (&[f64], &[f64], &[f64], &[f64]) {
        let p = &self.panels[if thrust { 0 } else { 1 }];
        (p.k.pressure(), &p.gap, &p.asperity, &p.fluid)
    }

}

fn check_finite(name: &str, v: f64) -> Result<(), String> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(format!("skirt film: {name} must be finite, got {v}"))
    }
}

/// Standard normal distribution function Φ(H) = dh̄_T/dh.
fn normal_cdf(x: f64) -> f64 {
    0.5 * libm::erfc(-x / std::f64::consts::SQRT_2)
}

impl SkirtFilm {
    /// Solves one panel for the position; fills the panel's fields. Returns the iterations.
    fn solve_panel(&mut self, which: usize, pos: &SkirtPosition, op: &SkirtOperating) -> Result<usize, String> {
        let par = &self.params;
        let lay = &self.layout;
        let sc = &mut self.scratch;
        let panel = &mut self.panels[which];
        let (ni, nj) = (lay.ni, lay.nj);
        let sigma = par.roughness;
        let v_slide = op.sliding_speed;
        let t_liner = op.liner_temperature;
        let shear_share = 2.0 * par.piston_roughness_share - 1.0;
        panel.k.set_speed(-v_slide)?;
        let nonlinear = self.compliance.is_some() || par.compressible || par.lubricant.pressure_law != PressureViscosity::None;
        if !panel.converged_once {
            panel.deflection.fill(0.0);
        }
        let mut iterations = 0;
        let mut last_peak = f64::NAN;
        loop {
            iterations += 1;
            // Geometry (G-1) and squeeze.
            for i in 0..ni {
                let (f, col) = (lay.frac[i], i * nj);
                let e = pos.e_bottom + (pos.e_top - pos.e_bottom) * f;
                let v = pos.v_bottom + (pos.v_top - pos.v_bottom) * f;
                for j in 0..nj {
                    let q = col + j;
                    let c = panel.side * lay.cos[j];
                    let gap = panel.base[q] - e * c + panel.deflection[q];
                    panel.gap[q] = gap;
                    sc.h[q] = gap.max(par.min_film_gap);
                    sc.dhdt[q] = -v * c;
                }
            }
            if let Some(q) = sc.h.iter().position(|h| !h.is_finite()) {
                return Err(format!("skirt film: film gap is not finite at node {q} (position {pos:?})"));
            }
            // Rheology at the current pressure, flow factors at the current gap.
            // (The pressure of the previous iteration, or of the previous call: a warm start.)
            let p = panel.k.pressure();
            for q in 0..sc.h.len() {
                let pq = p[q];
                let h = sc.h[q];
                let rate = v_slide.abs() / h;
                let mu = par.lubricant.try_viscosity(t_liner, pq, rate)?;
                let rho = if par.compressible { par.lubricant.density(t_liner, pq) / par.lubricant.density(t_liner, 0.0) } else { 1.0 };
                panel.mu[q] = mu;
                sc.rho[q] = rho;
                sc.mu_star[q] = mu / rho;
                if par.flow_factors {
                    let big_h = h / sigma;
                    sc.phi[q] = contact::pressure_flow_factor(big_h);
                    // Couette thickness ρ̂ (h̄_T + σ(V_rp − V_rl)Φ_s) − h, on the node; faces below.
                    sc.shear[q] = rho * (contact::expected_gap(h, sigma) + sigma * shear_share * contact::shear_flow_factor(big_h)) - h;
                    sc.squeeze_factor[q] = rho * normal_cdf(big_h);
                } else {
                    sc.phi[q] = 1.0;
                    sc.shear[q] = (rho - 1.0) * h;
                    sc.squeeze_factor[q] = rho;
                }
                sc.dhdt[q] *= sc.squeeze_factor[q];
            }
            // Node values of the shear-flow thickness → east faces (mean of the two nodes).
            for i in 0..ni {
                for j in 0..nj {
                    let q = i * nj + j;
                    sc.load[q] = if i + 1 < ni { 0.5 * (sc.shear[q] + sc.shear[q + nj]) } else { sc.shear[q] };
                }
            }
            panel.k.set_film(&sc.h, None, &sc.dhdt)?;
            panel.k.set_viscosity(&sc.mu_star)?;
            panel.k.set_flow_factors(&sc.phi, &sc.phi, Some(&sc.load))?;
            // Limited supply: hold the nodes ahead of the meniscus (h = 2 h_oil).
            if let OilSupply::LinerFilm { thickness } = par.supply {
                panel.k.clear_fixed();
                if v_slide != 0.0 {
                    // The liner moves down past the piston when V > 0: the leading edge is the top.
                    let rows: Vec<usize> = if v_slide > 0.0 { (0..ni).rev().collect() } else { (0..ni).collect() };
                    for j in 1..nj - 1 {
                        for (n, &i) in rows.iter().enumerate() {
                            let q = i * nj + j;
                            let fill = (2.0 * thickness / sc.h[q]).min(1.0);
                            let jfo = par.cavitation == Cavitation::MassConserving;
                            if (jfo && n > 0) || (!jfo && fill >= 1.0) {
                                break;
                            }
                            panel.k.fix_pressure(i, j, 0.0, fill)?;
                        }
                    }
                }
            }
            match par.cavitation {
                Cavitation::SwiftStieber => panel.k.solve_reynolds()?,
                Cavitation::MassConserving => panel.k.solve_mass_conserving()?,
            };
            // Asperity pressure on the true gap.
            for q in 0..sc.h.len() {
                panel.asperity[q] = par.asperity.pressure(panel.gap[q]);
            }
            let p = panel.k.pressure();
            let peak = p.iter().fold(0.0_f64, |a, &b| a.max(b));
            if !nonlinear {
                break;
            }
            let mut change = 0.0_f64;
            if let Some(c) = &self.compliance {
                for q in 0..sc.h.len() {
                    sc.load[q] = p[q] + panel.asperity[q];
                }
                c.apply(&sc.load, &mut sc.new_deflection);
                let w = par.relaxation;
                for q in 0..sc.h.len() {
                    let d = w * (sc.new_deflection[q] - panel.deflection[q]);
                    change = change.max(d.abs() / sigma);
                    panel.deflection[q] += d;
                }
            }
            let dpeak = if last_peak.is_nan() { f64::INFINITY } else { (peak - last_peak).abs() / peak.max(1.0) };
            last_peak = peak;
            if change < par.tolerance && dpeak < par.tolerance {
                break;
            }
            if iterations >= par.max_iterations {
                return Err(format!("skirt film: the film did not converge in {} fixed-point iterations (deflection change {change:.2e} σ, peak-pressure change {dpeak:.2e}) at {pos:?}", par.max_iterations));
            }
        }
        let theta = panel.k.fluid_fraction();
        panel.fluid.copy_from_slice(theta);
        if par.cavitation == Cavitation::SwiftStieber {
            // The Swift–Stieber film is full except ahead of a starved meniscus.
            if let OilSupply::LinerFilm { thickness } = par.supply {
                for q in 0..sc.h.len() {
                    if !panel.k.is_free(q) && q % nj != 0 && q % nj != nj - 1 {
                        panel.fluid[q] = (2.0 * thickness / sc.h[q]).min(1.0);
                    }
                }
            }
        }
        panel.converged_once = true;
        Ok(iterations)
    }

    /// Integrates the loads of one panel from its last solution. `p` is the pressure field to
    /// integrate (the solution, or a sensitivity for the damping; then asperity and Couette
    /// terms are left out).
    fn panel_loads(&self, which: usize, p: &[f64], op: &SkirtOperating, sensitivity: bool) -> PanelLoads {
        let par = &self.params;
        let lay = &self.layout;
        let panel = &self.panels[which];
        let nj = lay.nj;
        let w = panel.k.quadrature_weights();
        let shear_share = 2.0 * par.piston_roughness_share - 1.0;
        let v = op.sliding_speed;
        let sign_v = if v > 0.0 { 1.0 } else if v < 0.0 { -1.0 } else { 0.0 };
        let r = par.bore_radius;
        let mut out = PanelLoads { min_film: f64::INFINITY, ..Default::default() };
        let h = panel.k.film();
        for q in 0..p.len() {
            let (i, j) = (q / nj, q % nj);
            let c = panel.side * lay.cos[j];
            let a = lay.height[i];
            let arm = r * c - par.pin_offset;
            let fh = -p[q] * c * w[q];
            out.hydrodynamic_force += fh;
            out.hydrodynamic_moment += fh * a;
            if sensitivity {
                continue;
            }
            let fa = -panel.asperity[q] * c * w[q];
            out.asperity_force += fa;
            out.asperity_moment += fa * a;
            out.normal += (p[q] + panel.asperity[q]) * c.abs() * w[q];
            // Couette and boundary shear (F-1).
            let (phi_f, phi_fs) = if par.flow_factors {
                let s = contact::shear_stress_factors(h[q] / par.roughness);
                (s.phi_f, s.phi_fs)
            } else {
                (1.0, 0.0)
            };
            let tau = -panel.mu[q] * v / h[q] * (phi_f + shear_share * phi_fs) * panel.fluid[q] - par.boundary_friction * panel.asperity[q] * sign_v;
            out.friction += tau * w[q];
            out.friction_moment -= tau * w[q] * arm;
            out.min_film = out.min_film.min(panel.gap[q]);
            out.max_pressure = out.max_pressure.max(p[q]);
        }
        // Poiseuille shear −φ_fp (h/2) ∂p/∂x on the x-faces.
        let phi_fp = |q: usize| {
            if par.flow_factors {
                let e = (q + nj).min(h.len() - 1);
                contact::shear_stress_factors(0.5 * (h[q] + h[e]) / par.roughness).phi_fp
            } else {
                1.0
            }
        };
        let poiseuille = -panel.k.weighted_poiseuille_shear_integral(p, phi_fp);
        let poiseuille_moment = panel.k.weighted_poiseuille_shear_integral(p, |q| phi_fp(q) * (r * panel.side * lay.cos[q % nj] - par.pin_offset));
        out.friction += poiseuille;
        out.friction_moment += poiseuille_moment;
        out
    }

    /// Damping rows of one panel for the squeeze direction of v_top (`top` = true) or v_bottom,
    /// from the kept Swift–Stieber factor.
    fn panel_damping(&mut self, which: usize, top: bool, op: &SkirtOperating) -> Result<(f64, f64), String> {
        let lay = &self.layout;
        let (ni, nj) = (lay.ni, lay.nj);
        {
            let sc = &mut self.scratch;
            let panel = &self.panels[which];
            for i in 0..ni {
                let f = if top { lay.frac[i] } else { 1.0 - lay.frac[i] };
                for j in 0..nj {
                    let q = i * nj + j;
                    sc.d_dhdt[q] = -f * panel.side * lay.cos[j] * sc.squeeze_factor[q];
                }
            }
        }
        let mut dp = std::mem::take(&mut self.scratch.dp);
        self.panels[which].k.squeeze_sensitivity(&self.scratch.d_dhdt, &mut dp)?;
        let l = self.panel_loads(which, &dp, op, true);
        self.scratch.dp = dp;
        // The friction moment's sensitivity: the Poiseuille shear of dp.
        Ok((l.hydrodynamic_force, l.hydrodynamic_moment + l.friction_moment))
    }
}

impl SkirtFilmModel for SkirtFilm {
    fn loads(&mut self, position: &SkirtPosition, operating: &SkirtOperating) -> Result<SkirtLoads, String> {
        for (n, v) in [("e_top", position.e_top), ("e_bottom", position.e_bottom), ("v_top", position.v_top), ("v_bottom", position.v_bottom), ("sliding_speed", operating.sliding_speed), ("cylinder_pressure", operating.cylinder_pressure)] {
            check_finite(n, v)?;
        }
        self.params.lubricant.check_temperature(operating.liner_temperature).map_err(|e| format!("skirt film: liner temperature: {e}"))?;
        let mut iterations = 0;
        let mut out = SkirtLoads::default();
        let mut sides = [PanelLoads::default(); 2];
        for which in 0..2 {
            iterations += self.solve_panel(which, position, operating)?;
            let p = self.panels[which].k.pressure().to_vec();
            sides[which] = self.panel_loads(which, &p, operating, false);
            let mut d = [[0.0; 2]; 2];
            for (col, top) in [(0, true), (1, false)] {
                let (f, m) = match self.params.cavitation {
                    Cavitation::SwiftStieber => self.panel_damping(which, top, operating)?,
                    Cavitation::MassConserving => self.jfo_damping(which, top, position, operating)?,
                };
                d[0][col] = f;
                d[1][col] = m;
            }
            for r in 0..2 {
                for c in 0..2 {
                    out.damping[r][c] += d[r][c];
                }
            }
        }
        self.last_iterations = iterations;
        let [t, a] = sides;
        out.hydrodynamic_force = t.hydrodynamic_force + a.hydrodynamic_force;
        out.asperity_force = t.asperity_force + a.asperity_force;
        out.force = out.hydrodynamic_force + out.asperity_force;
        out.hydrodynamic_moment = t.hydrodynamic_moment + a.hydrodynamic_moment;
        out.asperity_moment = t.asperity_moment + a.asperity_moment;
        out.friction_force = t.friction + a.friction;
        out.friction_moment = t.friction_moment + a.friction_moment;
        out.moment = out.hydrodynamic_moment + out.asperity_moment + out.friction_moment;
        out.normal_force_thrust = t.normal;
        out.normal_force_antithrust = a.normal;
        out.min_film_thrust = t.min_film;
        out.min_film_antithrust = a.min_film;
        out.max_pressure = t.max_pressure.max(a.max_pressure);
        out.power_loss = (out.friction_force * operating.sliding_speed).abs();
        Ok(out)
    }
}

impl SkirtFilm {
    /// Damping of the mass-conserving film by central differences of the panel's force and
    /// moment (two extra solves per velocity; the panel's solution is restored after).
    fn jfo_damping(&mut self, which: usize, top: bool, pos: &SkirtPosition, op: &SkirtOperating) -> Result<(f64, f64), String> {
        let saved = self.panels[which].clone();
        let scale = pos.v_top.abs().max(pos.v_bottom.abs()).max(1e-3);
        let dv = 1e-6 * scale;
        let mut fm = [(0.0, 0.0); 2];
        for (s, sgn) in [1.0, -1.0].into_iter().enumerate() {
            let mut p = *pos;
            if top {
                p.v_top += sgn * dv;
            } else {
                p.v_bottom += sgn * dv;
            }
            self.solve_panel(which, &p, op)?;
            let pr = self.panels[which].k.pressure().to_vec();
            let l = self.panel_loads(which, &pr, op, false);
            fm[s] = (l.hydrodynamic_force + l.asperity_force, l.hydrodynamic_moment + l.asperity_moment + l.friction_moment);
        }
        self.panels[which] = saved;
        Ok(((fm[0].0 - fm[1].0) / (2.0 * dv), (fm[0].1 - fm[1].1) / (2.0 * dv)))
    }
}
