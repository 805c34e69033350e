//! Gas pressures around the rings: above the top ring the cylinder pressure, below the last one
//! the crankcase pressure, between them either fixed fractions of the cylinder pressure or a
//! blow-by model.
//!
//! # Blow-by (orifice flow through the ring gaps, ideal gas)
//!
//! The inter-ring volumes V_i (lands and grooves between ring i and ring i+1) hold gas of mass
//! m_i at the temperature T (isothermal, the piston's temperature), p_i = m_i R T / V_i. Ring k
//! lets gas through its gap, of effective area C_d A_k, as an isentropic nozzle from the
//! higher to the lower of its two neighbouring pressures (Heywood, Internal Combustion Engine
//! Fundamentals (1988), App. C; the ring-pack use as in Namazian & Heywood, SAE 820088):
//!
//! ```text
//!   ṁ = C_d A p_up / √(R T) · Ψ(p_down/p_up),
//!   Ψ(r) = r^{1/γ} √( 2γ/(γ−1) (1 − r^{(γ−1)/γ}) )                 r > r* = (2/(γ+1))^{γ/(γ−1)}
//!   Ψ*   = √γ (2/(γ+1))^{(γ+1)/(2(γ−1))}                             r ≤ r* (choked)        (G-1)
//! ```
//!
//! and the volumes balance their in- and outflows, dm_i/dt = ṁ_i − ṁ_{i+1} (ṁ_0 from the
//! cylinder through the top ring, ṁ_N to the crankcase through the last). The same flows are
//! added to the one volume and taken from the next, so the gas mass is conserved by construction:
//! Σm_i(t) − Σm_i(0) = ∫ṁ_0 dt − ∫ṁ_N dt to rounding (checked in the tests). Integrated by
//! Heun's method with sub-steps of at most 1/20 of the volumes' filling time V/(C_d ΣA √(RT)).

/// Ideal-gas data of the blow-by gas.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gas {
    /// Specific gas constant, J/(kg·K).
    pub gas_constant: f64,
    /// Ratio of specific heats.
    pub gamma: f64,
    /// Gas temperature in the inter-ring volumes, K.
    pub temperature: f64,
}

impl Gas {
    /// Critical pressure ratio r* of (G-1).
    pub fn critical_ratio(&self) -> f64 {
        let g = self.gamma;
        (2.0 / (g + 1.0)).powf(g / (g - 1.0))
    }

    /// Flow function Ψ(r) of (G-1), r = p_down/p_up in [0, 1].
    pub fn flow_function(&self, r: f64) -> f64 {
        let g = self.gamma;
        if r <= self.critical_ratio() {
            g.sqrt() * (2.0 / (g + 1.0)).powf((g + 1.0) / (2.0 * (g - 1.0)))
        } else {
            let r = r.min(1.0);
            r.powf(1.0 / g) * (2.0 * g / (g - 1.0) * (1.0 - r.powf((g - 1.0) / g))).max(0.0).sqrt()
        }
    }

    /// Mass flow (kg/s) through an orifice of effective area `cd_area` from a to b (negative when
    /// the gas flows from b to a).
    pub fn orifice_flow(&self, cd_area: f64, p_a: f64, p_b: f64) -> f64 {
        let (up, down, sign) = if p_a >= p_b { (p_a, p_b, 1.0) } else { (p_b, p_a, -1.0) };
        if up <= 0.0 {
            return 0.0;
        }
        sign * cd_area * up / (self.gas_constant * self.temperature).sqrt() * self.flow_function(down / up)
    }
}

/// The blow-by model's data: N rings, N − 1 volumes.
#[derive(Clone, Debug, PartialEq)]
pub struct BlowBy {
    pub gas: Gas,
    pub volumes: Vec<f64>,
    /// Discharge coefficient times gap area of each ring, m².
    pub gap_areas: Vec<f64>,
}

/// How the inter-ring pressures are found.
#[derive(Clone, Debug, PartialEq)]
pub enum GasModel {
    /// p_i = p_cc + f_i (p_cyl − p_cc).
    Fractions(Vec<f64>),
    BlowBy(BlowBy),
}

/// The blow-by state: the gas mass of each volume and the cumulative flows in and out.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GasState {
    pub masses: Vec<f64>,
    /// Mass that has entered from the cylinder and left to the crankcase since the start, kg.
    pub mass_in: f64,
    pub mass_out: f64,
    /// Flow to the crankcase at the end of the last step, kg/s.
    pub flow_out: f64,
}

impl GasModel {
    /// Checks the data for `rings` rings.
    pub fn validate(&self, rings: usize) -> Result<(), String> {
        match self {
            GasModel::Fractions(f) => {
                if f.len() + 1 != rings {
                    return Err(format!("{rings} rings need {} inter-ring fractions, got {}", rings - 1, f.len()));
                }
                if f.iter().any(|x| !(0.0..=1.0).contains(x)) {
                    return Err(format!("inter-ring pressure fractions must be in [0, 1], got {f:?}"));
                }
            }
            GasModel::BlowBy(b) => {
                if b.volumes.len() + 1 != rings || b.gap_areas.len() != rings {
                    return Err(format!("{rings} rings need {} volumes and {rings} gap areas", rings - 1));
                }
                if b.volumes.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
                    return Err(format!("inter-ring volumes must be finite and > 0, got {:?}", b.volumes));
                }
                if b.gap_areas.iter().any(|v| !(v.is_finite() && *v >= 0.0)) {
                    return Err(format!("ring gap areas must be finite and >= 0, got {:?}", b.gap_areas));
                }
                let g = b.gas;
                if !(g.gas_constant > 0.0 && g.gas_constant.is_finite() && g.gamma > 1.0 && g.gamma.is_finite() && g.temperature > 0.0 && g.temperature.is_finite()) {
                    return Err(format!("blow-by gas needs R > 0, γ > 1, T > 0, got {g:?}"));
                }
            }
        }
        Ok(())
    }

    /// The state with every volume at the crankcase pressure.
    pub fn initial_state(&self, crankcase_pressure: f64) -> GasState {
        match self {
            GasModel::Fractions(_) => GasState::default(),
            GasModel::BlowBy(b) => GasState {
                masses: b.volumes.iter().map(|v| crankcase_pressure * v / (b.gas.gas_constant * b.gas.temperature)).collect(),
                ..GasState::default()
            },
        }
    }

    /// Inter-ring pressures (N − 1 of them).
    pub fn pressures(&self, state: &GasState, cylinder: f64, crankcase: f64) -> Vec<f64> {
        match self {
            GasModel::Fractions(f) => f.iter().map(|x| crankcase + x * (cylinder - crankcase)).collect(),
            GasModel::BlowBy(b) => b.pressures(&state.masses),
        }
    }

    /// Advances the blow-by state over dt with the cylinder and crankcase pressures held.
    pub fn advance(&self, state: &mut GasState, cylinder: f64, crankcase: f64, dt: f64) {
        if let GasModel::BlowBy(b) = self {
            b.advance(state, cylinder, crankcase, dt);
        }
    }
}

impl BlowBy {
    fn pressures(&self, masses: &[f64]) -> Vec<f64> {
        let rt = self.gas.gas_constant * self.gas.temperature;
        masses.iter().zip(&self.volumes).map(|(m, v)| m * rt / v).collect()
    }

    /// Flows through the rings (N of them) at the given volume masses.
    pub fn flows(&self, masses: &[f64], cylinder: f64, crankcase: f64) -> Vec<f64> {
        let p = self.pressures(masses);
        let n = self.gap_areas.len();
        (0..n)
            .map(|k| {
                let up = if k == 0 { cylinder } else { p[k - 1] };
                let down = if k == n - 1 { crankcase } else { p[k] };
                self.gas.orifice_flow(self.gap_areas[k], up, down)
            })
            .collect()
    }

    /// Filling time of the fastest volume, s.
    fn filling_time(&self) -> f64 {
        let c = (self.gas.gas_constant * self.gas.temperature).sqrt();
        (0..self.volumes.len())
            .map(|i| self.volumes[i] / ((self.gap_areas[i] + self.gap_areas[i + 1]) * c).max(1e-300))
            .fold(f64::INFINITY, f64::min)
    }

    fn advance(&self, s: &mut GasState, cylinder: f64, crankcase: f64, dt: f64) {
        let substeps = (dt / (0.05 * self.filling_time())).ceil().clamp(1.0, 1e6) as usize;
        let h = dt / substeps as f64;
        let n = self.gap_areas.len();
        let mut trial = s.masses.clone();
        for _ in 0..substeps {
            let q1 = self.flows(&s.masses, cylinder, crankcase);
            for i in 0..n - 1 {
                trial[i] = s.masses[i] + h * (q1[i] - q1[i + 1]);
            }
            let q2 = self.flows(&trial, cylinder, crankcase);
            let q: Vec<f64> = q1.iter().zip(&q2).map(|(a, b)| 0.5 * (a + b)).collect();
            for i in 0..n - 1 {
                s.masses[i] += h * (q[i] - q[i + 1]);
            }
            s.mass_in += h * q[0];
            s.mass_out += h * q[n - 1];
        }
        s.flow_out = self.flows(&s.masses, cylinder, crankcase)[n - 1];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn air() -> Gas {
        Gas { gas_constant: 287.0, gamma: 1.4, temperature: 400.0 }
    }

    /// (G-1) for air, γ = 1.4: r* = 0.528282 and Ψ* = 0.684731 (the gas-dynamics tables'
    /// values), the two branches join at r* (1e-12), and no flow without a pressure difference.
    #[test]
    fn orifice_flow_function_against_the_gas_tables() {
        let g = air();
        assert!((g.critical_ratio() - 0.528282).abs() < 1e-6);
        assert!((g.flow_function(0.1) - 0.684731).abs() < 1e-6);
        let r = g.critical_ratio();
        let subsonic = r.powf(1.0 / 1.4) * (2.0 * 1.4 / 0.4 * (1.0 - r.powf(0.4 / 1.4))).sqrt();
        assert!((subsonic - g.flow_function(r)).abs() < 1e-12);
        assert_eq!(g.orifice_flow(1e-7, 2e5, 2e5), 0.0);
        assert_eq!(g.orifice_flow(1e-7, 1e5, 3e5), -g.orifice_flow(1e-7, 3e5, 1e5));
    }

    fn cylinder(t: f64) -> f64 {
        // A firing-like pulse every 34 ms (3500 rpm four-stroke) on a 1 bar base.
        let phase = (t / 0.0342857).fract();
        1e5 + 65e5 * (-((phase - 0.5) / 0.04).powi(2)).exp()
    }

    /// Blow-by conserves gas mass: over two cycles of a firing-like cylinder pressure, the gas in
    /// the volumes changes by what came in from the cylinder less what left to the crankcase, to
    /// 1e-12 of the mass that passed; and the top ring's flow is what the pressures say.
    #[test]
    fn blow_by_conserves_gas_mass() {
        for (volumes, areas) in [(vec![3e-7, 3e-7], vec![3e-8, 3e-8, 3e-8]), (vec![1e-7, 5e-7], vec![5e-8, 1e-8, 8e-8])] {
            let model = GasModel::BlowBy(BlowBy { gas: air(), volumes, gap_areas: areas });
            model.validate(3).unwrap();
            let mut s = model.initial_state(1e5);
            let start: f64 = s.masses.iter().sum();
            let dt = 0.0342857 / 720.0;
            let mut peak: f64 = 0.0;
            for k in 0..1440 {
                model.advance(&mut s, cylinder(k as f64 * dt), 1e5, dt);
                peak = peak.max(model.pressures(&s, 0.0, 0.0)[0]);
            }
            let end: f64 = s.masses.iter().sum();
            let balance = (end - start) - (s.mass_in - s.mass_out);
            assert!(s.mass_in > 0.0 && s.mass_out > 0.0);
            assert!(balance.abs() <= 1e-12 * s.mass_in, "mass balance off by {balance:e} kg of {} kg", s.mass_in);
            assert!(peak > 1.5e5 && peak < 66e5, "first inter-ring peak {peak}");
        }
    }

    /// Held cylinder pressure: the pack settles where the same mass flows through every ring
    /// (the steady form of the volume balances), to 1e-6.
    #[test]
    fn steady_blow_by_passes_the_same_flow_through_every_ring() {
        let b = BlowBy { gas: air(), volumes: vec![3e-7, 3e-7], gap_areas: vec![3e-8, 2e-8, 4e-8] };
        let model = GasModel::BlowBy(b.clone());
        let mut s = model.initial_state(1e5);
        for p_cyl in [20e5, 60e5] {
            model.advance(&mut s, p_cyl, 1e5, 2.0);
            let q = b.flows(&s.masses, p_cyl, 1e5);
            assert!(q[0] > 0.0);
            for k in 1..3 {
                assert!((q[k] - q[0]).abs() < 1e-6 * q[0], "{p_cyl}: {q:?}");
            }
        }
    }

    #[test]
    fn bad_gas_data_is_refused() {
        assert!(GasModel::Fractions(vec![0.2]).validate(3).is_err());
        assert!(GasModel::Fractions(vec![0.2, 1.5]).validate(3).is_err());
        let b = BlowBy { gas: air(), volumes: vec![3e-7, -1.0], gap_areas: vec![1e-8; 3] };
        assert!(GasModel::BlowBy(b).validate(3).is_err());
    }
}
