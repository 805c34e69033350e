//! The ring's own elastic pressure on the liner, from its free gap, cross-section and modulus.
//!
//! # Curved-beam closed form (thin ring, Castigliano)
//!
//! A ring of mean radius r in the bore, axial width b, radial thickness a (I = b a³/12), closed
//! from its free state by the bore, presses on the liner with a uniform contact pressure p_e
//! (the design intent of a ring's free shape). Per unit circumference the liner pushes the ring
//! inward with q = p_e b. With φ measured from the point opposite the gap (the gap ends at
//! φ = ±π), the bending moment at φ from the load on the arc between φ and the free end is
//!
//! ```text
//!   M(φ) = ∫_φ^π q r² sin(ψ − φ) dψ = q r² (1 + cos φ).                        (E-1)
//! ```
//!
//! Two opposite tangential forces F at the gap ends give M_F = F r (1 + cos φ), the same shape:
//! the uniform pressure is equivalent to the tangential force F_t = q r = p_e b r that closes the
//! ring to its working gap. By Castigliano the closing of the gap, δ = free gap − working gap, is
//!
//! ```text
//!   δ = ∫ M (∂M/∂F) ds / (E I) = (q r⁴ / E I) ∫_{−π}^{π} (1 + cos φ)² dφ = 3π q r⁴ / (E I),
//!   p_e = E I δ / (3π b r⁴) = E a³ δ / (36π r⁴),      F_t = E I δ / (3π r³).        (E-2)
//! ```
//!
//! (the textbook ring-tension formula from the thin curved bar, as in Timoshenko's Strength of
//! Materials, Part II, and the ring-pack models of Baker, Theodossiades, Rahnejat & Fitzsimons
//! (J. Eng. Gas Turbines Power, 2012) and the research Diesel dissertation of DESIGN.md). The
//! thin-beam form needs a ≪ r (a/r ≈ 0.08 for the research Diesel rings).
//!
//! The free gap is given as the opening angle α of the free ring of (outer) radius R_f: the gap
//! measured across the ends is the chord 2 R_f sin(α/2); the working gap in the bore is a
//! parameter.

/// Elastic data of one ring.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RingElastic {
    /// Young's modulus, Pa.
    pub modulus: f64,
    /// Axial width b and radial thickness a, m.
    pub width: f64,
    pub thickness: f64,
    /// Mean radius in the bore, m.
    pub mean_radius: f64,
    /// Free gap minus working gap, m.
    pub gap_closure: f64,
}

/// Free gap across the ends of a free ring of radius R_f with opening angle α (rad): 2 R_f sin(α/2).
pub fn free_gap(free_radius: f64, gap_angle: f64) -> f64 {
    2.0 * free_radius * (0.5 * gap_angle).sin()
}

impl RingElastic {
    /// From the ring data as drawings give them: bore, free (outer) radius, free gap angle,
    /// working gap in the bore, modulus, width and radial thickness.
    pub fn from_free_shape(bore: f64, free_radius: f64, gap_angle: f64, working_gap: f64, modulus: f64, width: f64, thickness: f64) -> Result<Self, String> {
        let positive = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!("ring {name} must be finite and > 0, got {v}"))
            }
        };
        positive("bore", bore)?;
        positive("free radius", free_radius)?;
        positive("modulus", modulus)?;
        positive("width", width)?;
        positive("radial thickness", thickness)?;
        if !(gap_angle.is_finite() && (0.0..std::f64::consts::PI).contains(&gap_angle)) {
            return Err(format!("ring free gap angle must be in [0, π), got {gap_angle}"));
        }
        if !(working_gap.is_finite() && working_gap >= 0.0) {
            return Err(format!("ring working gap must be finite and >= 0, got {working_gap}"));
        }
        if thickness >= 0.5 * bore {
            return Err(format!("ring radial thickness {thickness} m does not fit the bore {bore} m"));
        }
        let closure = free_gap(free_radius, gap_angle) - working_gap;
        if closure < 0.0 {
            return Err(format!("the ring's free gap {} m is smaller than its working gap {working_gap} m", free_gap(free_radius, gap_angle)));
        }
        Ok(RingElastic { modulus, width, thickness, mean_radius: 0.5 * (bore - thickness), gap_closure: closure })
    }

    /// Second moment of area of the cross-section for in-plane bending, b a³/12.
    pub fn second_moment(&self) -> f64 {
        self.width * self.thickness.powi(3) / 12.0
    }

    /// Uniform elastic pressure on the liner (E-2), Pa.
    pub fn pressure(&self) -> f64 {
        self.modulus * self.second_moment() * self.gap_closure / (3.0 * std::f64::consts::PI * self.width * self.mean_radius.powi(4))
    }

    /// Tangential force F_t = p_e b r (E-2), N.
    pub fn tangential_force(&self) -> f64 {
        self.pressure() * self.width * self.mean_radius
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Castigliano done numerically: the moment of (E-1) built by quadrature of the pressure's
    /// moment about each section (not from its closed form), the gap closure ∫ M ∂M/∂F ds / EI by
    /// quadrature, and the pressure that closes the gap by δ. The closed form (E-2) must agree
    /// to 1e-8 at three rings (the research Diesel ring and two others).
    #[test]
    fn elastic_pressure_matches_a_numerical_castigliano_integration() {
        let cases = [
            (0.05996, 0.03053, 16.16f64.to_radians(), 0.25e-3, 131e9, 2.49e-3, 2.38e-3),
            (0.096, 0.0505, 12.0f64.to_radians(), 0.3e-3, 110e9, 1.2e-3, 3.8e-3),
            (0.08, 0.0415, 8.0f64.to_radians(), 0.2e-3, 200e9, 1.5e-3, 3.0e-3),
        ];
        for (bore, rf, alpha, gap, e, b, a) in cases {
            let ring = RingElastic::from_free_shape(bore, rf, alpha, gap, e, b, a).unwrap();
            let r = ring.mean_radius;
            let q = 1.0; // unit line load; the closure is linear in q
            // M(φ) = ∫_φ^π q r² sin(ψ − φ) dψ by Simpson, then δ = ∫ M · r(1 + cos φ) · r dφ / EI.
            let simpson = |f: &dyn Fn(f64) -> f64, a0: f64, b0: f64, n: usize| {
                let h = (b0 - a0) / n as f64;
                let mut s = f(a0) + f(b0);
                for k in 1..n {
                    s += f(a0 + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
                }
                s * h / 3.0
            };
            let moment = |phi: f64| simpson(&|psi: f64| q * r * r * (psi - phi.abs()).sin(), phi.abs(), PI, 200);
            let delta_per_q = simpson(&|phi: f64| moment(phi) * r * (1.0 + phi.cos()) * r, -PI, PI, 400) / (e * ring.second_moment());
            let p_numerical = ring.gap_closure / delta_per_q / b;
            let rel = (ring.pressure() - p_numerical).abs() / p_numerical;
            assert!(rel < 1e-8, "bore {bore}: closed form {} Pa, numerical {p_numerical} Pa ({rel:e})", ring.pressure());
            assert!((ring.tangential_force() - ring.pressure() * b * r).abs() < 1e-12 * ring.tangential_force());
        }
    }

    /// The research Diesel ring (DESIGN.md: 2.49 × 2.38 mm, free radius 30.53 mm, gap 16.16°,
    /// E = 131 GPa, bore 59.96 mm; working gap 0.25 mm assumed): free gap 8.583 mm, p_e ≈ 1.9 bar,
    /// F_t ≈ 13.6 N — inside the usual range of compression rings of this bore (0.1–0.3 MPa).
    #[test]
    fn research_diesel_ring_tension() {
        let ring = RingElastic::from_free_shape(0.05996, 0.03053, 16.16f64.to_radians(), 0.25e-3, 131e9, 2.49e-3, 2.38e-3).unwrap();
        assert!((free_gap(0.03053, 16.16f64.to_radians()) - 8.5830e-3).abs() < 1e-6);
        let p = ring.pressure();
        assert!((1.0e5..3.0e5).contains(&p), "{p}");
        assert!((ring.tangential_force() - 13.6).abs() < 0.2, "{}", ring.tangential_force());
    }

    #[test]
    fn impossible_rings_are_refused() {
        assert!(RingElastic::from_free_shape(0.06, 0.0305, 0.28, 0.25e-3, -1.0, 2.5e-3, 2.4e-3).is_err());
        assert!(RingElastic::from_free_shape(0.06, 0.0305, 0.001, 0.25e-3, 131e9, 2.5e-3, 2.4e-3).is_err());
        assert!(RingElastic::from_free_shape(0.06, 0.0305, 0.28, 0.25e-3, 131e9, 2.5e-3, 0.04).is_err());
        assert!(RingElastic::from_free_shape(0.06, f64::NAN, 0.28, 0.25e-3, 131e9, 2.5e-3, 2.4e-3).is_err());
    }
}
