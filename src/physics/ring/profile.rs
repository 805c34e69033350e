//! Ring face profiles: the radial height of the running face above its lowest point, as a
//! function of the axial position x across the face (x = 0 at the lower edge, the crankcase
//! side; x = b at the upper edge, the combustion side). The film is h(x) = h_min + s(x), s ≥ 0,
//! min s = 0.

/// The shape of a ring's running face.
#[derive(Clone, Debug, PartialEq)]
pub enum FaceProfile {
    /// Symmetric barrel: s = δ (2x/b − 1)², the crown height δ reached at both edges. Its radius
    /// of curvature at the crown is R = b²/(8δ).
    Parabolic { crown_height: f64 },
    /// Offset barrel: the lowest point at x_c = b/2 + offset, a parabola on each side reaching
    /// `crown_upper` at the upper edge and `crown_lower` at the lower edge.
    Asymmetric { offset: f64, crown_upper: f64, crown_lower: f64 },
    /// Piecewise linear through (x/b, s) points, x/b from 0 to 1 increasing; shifted so that
    /// its lowest point is 0.
    Tabulated { points: Vec<(f64, f64)> },
}

impl FaceProfile {
    /// Checks the profile against the face width b (m).
    pub fn validate(&self, width: f64) -> Result<(), String> {
        let ok = |v: f64| v.is_finite() && v >= 0.0;
        match self {
            FaceProfile::Parabolic { crown_height } => {
                if !ok(*crown_height) {
                    return Err(format!("crown height must be finite and >= 0, got {crown_height}"));
                }
            }
            FaceProfile::Asymmetric { offset, crown_upper, crown_lower } => {
                if !(offset.is_finite() && offset.abs() < 0.5 * width) {
                    return Err(format!("crown offset {offset} m must lie inside the half width {} m", 0.5 * width));
                }
                if !ok(*crown_upper) || !ok(*crown_lower) {
                    return Err(format!("crown heights must be finite and >= 0, got {crown_upper}, {crown_lower}"));
                }
            }
            FaceProfile::Tabulated { points } => {
                if points.len() < 2 {
                    return Err(format!("a tabulated profile needs at least 2 points, got {}", points.len()));
                }
                if points[0].0 != 0.0 || points[points.len() - 1].0 != 1.0 {
                    return Err("a tabulated profile must run from x/b = 0 to x/b = 1".into());
                }
                if points.iter().any(|p| !p.1.is_finite() || !p.0.is_finite()) {
                    return Err("tabulated profile values must be finite".into());
                }
                for w in points.windows(2) {
                    if w[1].0 <= w[0].0 {
                        return Err(format!("tabulated profile positions must increase, got {} then {}", w[0].0, w[1].0));
                    }
                }
            }
        }
        Ok(())
    }

    /// Parses a tabulated profile "x/b s; x/b s; …" (s in m; commas or spaces between the pair).
    pub fn parse_table(text: &str) -> Result<FaceProfile, String> {
        let mut points = Vec::new();
        for pair in text.split(';').map(str::trim).filter(|p| !p.is_empty()) {
            let nums: Vec<&str> = pair.split(|c: char| c == ',' || c.is_whitespace()).filter(|s| !s.is_empty()).collect();
            if nums.len() != 2 {
                return Err(format!("profile table entry '{pair}' is not a pair 'x/b s'"));
            }
            let x: f64 = nums[0].parse().map_err(|_| format!("profile table: '{}' is not a number", nums[0]))?;
            let s: f64 = nums[1].parse().map_err(|_| format!("profile table: '{}' is not a number", nums[1]))?;
            points.push((x, s));
        }
        let profile = FaceProfile::Tabulated { points };
        profile.validate(1.0)?;
        Ok(profile)
    }

    /// s(x), m, for a face of width b.
    pub fn height(&self, x: f64, width: f64) -> f64 {
        match self {
            FaceProfile::Parabolic { crown_height } => {
                let t = 2.0 * x / width - 1.0;
                crown_height * t * t
            }
            FaceProfile::Asymmetric { offset, crown_upper, crown_lower } => {
                let xc = 0.5 * width + offset;
                if x >= xc {
                    let t = (x - xc) / (width - xc);
                    crown_upper * t * t
                } else {
                    let t = (xc - x) / xc;
                    crown_lower * t * t
                }
            }
            FaceProfile::Tabulated { points } => {
                let lowest = points.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
                let u = (x / width).clamp(0.0, 1.0);
                let k = points.partition_point(|p| p.0 <= u).clamp(1, points.len() - 1);
                let (a, b) = (points[k - 1], points[k]);
                a.1 + (b.1 - a.1) * (u - a.0) / (b.0 - a.0) - lowest
            }
        }
    }

    /// Position of the lowest point of the face (where s = 0), m from the lower edge.
    pub fn lowest_point(&self, width: f64) -> f64 {
        match self {
            FaceProfile::Parabolic { .. } => 0.5 * width,
            FaceProfile::Asymmetric { offset, .. } => 0.5 * width + offset,
            FaceProfile::Tabulated { points } => {
                let i = (0..points.len()).min_by(|&a, &b| points[a].1.total_cmp(&points[b].1)).unwrap_or(0);
                points[i].0 * width
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The three shapes have their lowest point at 0 and reach the stated heights at the edges;
    /// the parabola's curvature radius is b²/(8δ) (s = (x − b/2)²/(2R) to rounding).
    #[test]
    fn profiles_reach_their_crowns_and_have_the_stated_curvature() {
        let b = 2.5e-3;
        let p = FaceProfile::Parabolic { crown_height: 8e-6 };
        assert_eq!(p.height(0.5 * b, b), 0.0);
        assert!((p.height(0.0, b) - 8e-6).abs() < 1e-18 && (p.height(b, b) - 8e-6).abs() < 1e-18);
        let r = b * b / (8.0 * 8e-6);
        for x in [0.1e-3, 0.7e-3, 2.2e-3] {
            let exact = (x - 0.5 * b) * (x - 0.5 * b) / (2.0 * r);
            assert!((p.height(x, b) - exact).abs() < 1e-12 * 8e-6, "{x}");
        }
        let a = FaceProfile::Asymmetric { offset: 0.3e-3, crown_upper: 4e-6, crown_lower: 12e-6 };
        a.validate(b).unwrap();
        assert_eq!(a.height(0.5 * b + 0.3e-3, b), 0.0);
        assert!((a.height(b, b) - 4e-6).abs() < 1e-18 && (a.height(0.0, b) - 12e-6).abs() < 1e-18);
        let t = FaceProfile::parse_table("0 5e-6; 0.4 1e-6; 1 3e-6").unwrap();
        assert!((t.height(0.4 * b, b)).abs() < 1e-18);
        assert!((t.height(0.2 * b, b) - 2e-6).abs() < 1e-15);
        assert!((t.height(b, b) - 2e-6).abs() < 1e-15);
        assert!((t.lowest_point(b) - 0.4 * b).abs() < 1e-15);
    }

    #[test]
    fn bad_profiles_are_refused() {
        assert!(FaceProfile::Parabolic { crown_height: -1e-6 }.validate(1e-3).is_err());
        assert!(FaceProfile::Asymmetric { offset: 0.6e-3, crown_upper: 1e-6, crown_lower: 1e-6 }.validate(1e-3).is_err());
        assert!(FaceProfile::parse_table("0 1e-6; 0.5").is_err());
        assert!(FaceProfile::parse_table("0 1e-6; 0.5 0; 0.4 1e-6; 1 1e-6").is_err());
        assert!(FaceProfile::parse_table("0.1 1e-6; 1 0").is_err());
    }
}
