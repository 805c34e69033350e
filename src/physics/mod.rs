//! The physics of the conjunctions, free of FMI: each module reads like the equations of its source.
//!
//! One folder per conjunction, and the film machinery they share in one place:
//! - [`bearing`]: the journal bearing — the short (Ocvirk) closed form, the finite-length
//!   Reynolds solution, and the load-driven journal orbit;
//! - [`skirt`]: the piston skirt–liner conjunction — the 2-D average-Reynolds skirt film and the
//!   piston's secondary motion;
//! - [`ring`]: the piston ring pack — ring faces, films, elastic pressure and inter-ring gas;
//! - [`crank`]: the crank train that drives them — kinematics, dynamics, cylinder pressure;
//! - [`film`]: the shared machinery — the Reynolds kernel with cavitation, lubricant rheology,
//!   Greenwood–Tripp contact and flow factors, and the Krylov solver;
//! - [`benchmark`]: the physics of the test-only FMUs that verify the master.

pub mod bearing;
pub mod benchmark;
pub mod crank;
pub mod film;
pub mod ring;
pub mod skirt;

/// The number of equal internal steps that cover `span` with none longer than `max_step` (at
/// least one). A span longer than a whole number of max steps only by the rounding of a
/// master's time base (libcosim counts nanoseconds, others sum steps) is not split once more.
pub fn substeps(span: f64, max_step: f64) -> usize {
    ((span / max_step) * (1.0 - 1e-9)).ceil().max(1.0) as usize
}

/// The most equal internal steps one call may take (issue 20: a step of 1e300 s, or a
/// max_step of 1e-300 s, ran for ever). 1e5 of the costliest, the ring pack's three films,
/// take about a second here (`scripts/bench`: `ring_step_us`).
pub const MAX_SUBSTEPS: usize = 100_000;

/// Seconds of CPU time this thread has used (POSIX: its CPU-time clock), so that a work limit
/// or a timing does not move with the other work on the machine; elsewhere, wall time since a
/// fixed instant.
pub fn thread_cpu_seconds() -> f64 {
    #[cfg(unix)]
    {
        let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
        // SAFETY: clock_gettime writes the timespec it is given.
        unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
        ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
    }
    #[cfg(not(unix))]
    {
        static START: std::sync::OnceLock<std::time::Instant> = std::sync::OnceLock::new();
        START.get_or_init(std::time::Instant::now).elapsed().as_secs_f64()
    }
}

/// [`substeps`], refused with the reason when it would exceed [`MAX_SUBSTEPS`] (a step to
/// take shorter: the FMUs discard it).
pub fn bounded_substeps(span: f64, max_step: f64) -> Result<usize, String> {
    let needed = (span / max_step) * (1.0 - 1e-9);
    if needed <= MAX_SUBSTEPS as f64 {
        Ok(substeps(span, max_step))
    } else {
        Err(format!(
            "a step of {span:e} needs {needed:.3e} internal steps of at most {max_step:e}, more than the {MAX_SUBSTEPS} one step may take: take a shorter step"
        ))
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn substeps_cover_the_span_and_ignore_time_base_rounding() {
        assert_eq!(super::substeps(1.0, 0.25), 4);
        assert_eq!(super::substeps(1.0 + 1e-12, 0.25), 4, "a rounding excess is not a fifth step");
        assert_eq!(super::substeps(1.001, 0.25), 5);
        assert_eq!(super::substeps(0.1, 0.25), 1);
        assert_eq!(super::substeps(0.0, 0.25), 1);
        // A 20 µs step one rounding (an ulp) longer than a 20 µs max step, as a master's time
        // differences give; the plain ceil made two substeps of it.
        let t = f64::from_bits(2e-5f64.to_bits() + 1);
        assert!((t / 2e-5).ceil() == 2.0);
        assert_eq!(super::substeps(t, 2e-5), 1);
    }

    /// The cap is inclusive and refuses what lies beyond it, a NaN count too (0 / 0).
    #[test]
    fn bounded_substeps_refuse_more_than_the_cap() {
        use super::{bounded_substeps, MAX_SUBSTEPS};
        assert_eq!(bounded_substeps(1.0, 1.0 / MAX_SUBSTEPS as f64), Ok(MAX_SUBSTEPS));
        assert_eq!(bounded_substeps(1e-3, 1e-4), Ok(10));
        for (span, max_step) in [(1.0, 0.5 / MAX_SUBSTEPS as f64), (1e300, 1e-4), (1e-3, 1e-300), (0.0, 0.0), (1.0, 0.0)] {
            let refused = bounded_substeps(span, max_step).unwrap_err();
            assert!(refused.contains("more than the 100000 one step may take"), "{span} / {max_step}: {refused}");
        }
    }
}
