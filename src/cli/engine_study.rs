//! `tribodyn engine-study`: the coupling error of the master's algorithms on an engine system,
//! against the in-process reference.

use super::DEFAULT_SYSTEM;
use std::path::{Path, PathBuf};

/// The engine system, the reference step, the steps and algorithms to study.
#[derive(clap::Args)]
pub struct Args {
    #[arg(long, default_value = DEFAULT_SYSTEM)]
    pub system: PathBuf,
    /// Reference step (crank-angle degrees at the initial speed); also run at half of it.
    #[arg(long, default_value_t = 0.05)]
    pub reference_step: f64,
    /// Macro steps to study (degrees).
    #[arg(long, value_delimiter = ',', default_value = "0.25,0.5,1,2")]
    pub steps: Vec<f64>,
    #[arg(long, value_delimiter = ',', default_value = "jacobi,gauss-seidel,iterative")]
    pub algorithms: Vec<String>,
}

pub fn run(a: Args) -> Result<(), String> {
    engine_study(&a.system, a.reference_step, &a.steps, &a.algorithms)
}

/// See [`Args`]. The reference runs first at its step and at half of it: their
/// difference bounds the reference's own error (printed as a comment line).
fn engine_study(path: &Path, reference_deg: f64, steps_deg: &[f64], algorithms: &[String]) -> Result<(), String> {
    use tribodyn::master::cosim::{self, Algorithm, Loaded, Settings};
    use tribodyn::master::{engine::Report, reference};
    let system = tribodyn::master::system::System::read(path)?;
    let loaded = Loaded::load(&system)?;
    let stop = system.default_experiment.ok_or("the system has no default experiment")?.stop_time;
    let crank = tribodyn::master::engine::crank_component(&system, &loaded).ok_or("not an engine system")?;
    let speed = system
        .components
        .iter()
        .find(|c| c.name == crank)
        .and_then(|c| c.parameters.iter().rev().find(|(n, _)| n == "initial_speed"))
        .and_then(|(_, v)| if let tribodyn::master::ssv::ParameterValue::Real(w) = v { Some(*w) } else { None })
        .ok_or("the crank's initial_speed is not set by the system")?;
    let seconds = |deg: f64| deg.to_radians() / speed;
    let h_ref = seconds(reference_deg);
    let every = ((seconds(0.25) / h_ref).round() as usize).max(1);
    let fine = reference::simulate(&system, &loaded, h_ref / 2.0, stop, 2 * every)?;
    let run = reference::simulate(&system, &loaded, h_ref, stop, every)?;
    let reference = Report::new(&system, &loaded, &run)?;
    let check = Report::new(&system, &loaded, &fine)?.compare(&reference)?;
    println!("# reference: step {reference_deg} deg ({:.3e} s), {:.3} s wall; halving its step changes the total power by {:.2e}, a conjunction's by {:.2e}, a minimum film by {:.2e}, a closed film to {:.2e} m",
        h_ref, run.wall_seconds, check.total_power_error, check.conjunction_power_error, check.film_error, check.closed_film);
    let fine_report = Report::new(&system, &loaded, &fine)?;
    for (c, f) in reference.conjunctions.iter().zip(&fine_report.conjunctions) {
        let range = |h: f64| if c.keeps_film(h) { String::new() } else { format!(" (below its model's range, {:.3} µm)", c.film_floor * 1e6) };
        let films: Vec<String> = c.min_films.iter().zip(&f.min_films).map(|((n, a), (_, b))| format!("{n} {:.3} / {:.3} µm{}", a * 1e6, b * 1e6, range(*a))).collect();
        println!("# reference {}: {:.4} W (half step {:.4} W); {}", c.name, c.mean_power, f.mean_power, films.join(", "));
    }
    println!("# reference total friction power {:.4} W", reference.total_power());
    // Then the film the run keeps where the reference's is below its model's range (m), the
    // total's error over the conjunctions the reference keeps within it, and each conjunction's.
    let each: Vec<String> = reference.conjunctions.iter().map(|c| format!(",{}_power_error", c.name)).collect();
    println!("algorithm,step_deg,step_s,total_power_error,conjunction_power_error,film_error,wall_s,rtf,closed_film_m,open_power_error{}", each.concat());
    for a in algorithms {
        for &deg in steps_deg {
            let mut settings = Settings::for_system(&system)?;
            settings.algorithm = Algorithm::parse(a)?;
            settings.step = seconds(deg);
            let run = match cosim::simulate(&system, &loaded, &settings, 0.0, stop, &[]) {
                Ok(run) if run.stopped.is_none() => run,
                Ok(run) => {
                    println!("{a},{deg},{:.6e},stopped: {},,,,", settings.step, run.stopped.unwrap_or_default().replace(',', ";"));
                    continue;
                }
                Err(e) => {
                    println!("{a},{deg},{:.6e},failed: {},,,,", settings.step, e.replace(',', ";"));
                    continue;
                }
            };
            let c = Report::new(&system, &loaded, &run)?.compare(&reference)?;
            let each: Vec<String> = c.conjunction_errors.iter().map(|(_, e)| format!(",{e:.3e}")).collect();
            println!("{a},{deg},{:.6e},{:.3e},{:.3e},{:.3e},{:.3},{:.3},{:.3e},{:.3e}{}", settings.step, c.total_power_error, c.conjunction_power_error, c.film_error, run.wall_seconds, run.real_time_factor(), c.closed_film, c.open_power_error, each.concat());
        }
    }
    Ok(())
}
