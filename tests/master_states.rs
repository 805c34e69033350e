//! The master frees every FMU state it saves (src/master/cosim.rs). In a process of its own, so
//! that the C heap's count is this test's alone.

mod common;

use tribodyn::master::conformance::heap_in_use;
use tribodyn::master::cosim::{simulate, Algorithm, Loaded, Settings};

// A variable-step run saves both components' states before every macro step (step doubling) and
// frees them once the step is taken or retried. Repeated on one loaded system, the run leaves
// the C heap as it was: the second and third runs (2141 macro steps each at a tolerance of 1e-7)
// may not grow it by more than 64 kB (measured +11 kB), where states left unfreed grew it by
// 5.0 MB (`release` made to free nothing).
#[test]
fn the_states_a_run_saves_are_freed() {
    let system = common::system();
    let loaded = Loaded::load(&system).unwrap();
    let settings = Settings { algorithm: Algorithm::GaussSeidel, extrapolation: 1, step: 2e-3, step_tolerance: Some(1e-7), ..Settings::default() };
    let record = ["a.x1".to_string(), "b.x2".to_string()];
    let once = || {
        let run = simulate(&system, &loaded, &settings, 0.0, 2.0, &record).unwrap();
        assert!(run.macro_steps > 1000, "{} macro steps", run.macro_steps);
        run.macro_steps
    };
    once();
    let Some(before) = heap_in_use() else {
        eprintln!("heap check skipped: this C library gives no count of the heap in use (glibc's mallinfo2)");
        return;
    };
    let steps = once() + once();
    let after = heap_in_use().unwrap();
    let growth = after as i64 - before as i64;
    eprintln!("{steps} macro steps: heap {before} -> {after} bytes ({growth:+})");
    assert!(growth < 64 * 1024, "the heap grew by {growth} bytes over {steps} macro steps");
}
