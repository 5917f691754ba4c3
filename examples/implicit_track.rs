//! The two track integrators on the default coupled pass (docs/performance.md, section "The
//! internal step: an implicit track"): `solver.track_integrator` 0 (the track by Zhai's
//! explicit method with the vehicle) and 1 (the track by Newmark's average acceleration,
//! `dynamics::newmark`), back to back, contact samples inline. Prints for each the internal
//! step, the wall and dynamics times with the load average, and at the end the largest
//! differences of the wheel loads and creep forces (every 10 ms communication step) in the
//! dynamics' tests' units (% of the static load, % of the largest creep force), of the wheel
//! loads and creep forces at the contact samples (the coupled run's `wheels`) and of the wear
//! volumes per pass at the analysis section. `RAILWEAR_STUDY_SHORT=1` runs the reduced case.
//! Run: `cargo run --release --example implicit_track` (two passes, a minute or more each).

use railwear::coupling::{CurvingParams, CurvingRun};
use railwear::dynamics::WheelOutput;
use std::time::Instant;

/// What one pass gives: the wheel outputs per communication step, the wear volumes and the
/// samples' largest normal load and creep forces per wheel.
struct Pass {
    wheels: Vec<[WheelOutput; 4]>,
    wear: [f64; 4],
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|t| t.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "?".into())
}

fn pass(p: &CurvingParams, integrator: f64) -> Pass {
    let mut p = p.clone();
    p.dynamics.solver.track_integrator = integrator;
    println!("integrator {integrator}: load average before {}", load_average());
    let t = Instant::now();
    let mut run = CurvingRun::new(p, None).expect("run");
    let build = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let mut wheels = Vec::new();
    while !run.finished() {
        if let Err(e) = run.step(0.01) {
            let st = run.simulation().state();
            panic!("step failed ({e}); internal step {:.4e} s", st.internal_step);
        }
        wheels.push(run.simulation().outputs().wheels);
    }
    let wall = t.elapsed().as_secs_f64();
    let st = run.simulation().state();
    println!(
        "  internal step {:.4e} s; build {build:.2} s; pass {wall:.2} s wall for {:.2} s simulated, \
         dynamics {:.2} s; load average after {}",
        st.internal_step,
        st.time,
        run.timings.dynamics,
        load_average()
    );
    Pass { wheels, wear: run.outputs().wear_volume_at_analysis }
}

fn main() {
    let mut p = if std::env::var("RAILWEAR_STUDY_SHORT").is_ok() {
        CurvingParams::reduced(120.0, 0.100, 40.0).expect("reduced case")
    } else {
        CurvingParams::paper_default().expect("default case")
    };
    p.sampling.contact_thread = false;
    // RAILWEAR_STUDY_SAFETY: solver.step_safety of both passes (diagnostics).
    if let Some(x) = std::env::var("RAILWEAR_STUDY_SAFETY").ok().and_then(|v| v.parse().ok()) {
        p.dynamics.solver.step_safety = x;
    }
    if std::env::var("RAILWEAR_STUDY_NEWMARK_ONLY").is_ok() {
        pass(&p, 1.0);
        return;
    }
    let explicit = pass(&p, 0.0);
    let newmark = pass(&p, 1.0);
    let n = explicit.wheels.len().min(newmark.wheels.len());
    let (dq, df, f_max) =
        railwear::dynamics::largest_force_differences(&explicit.wheels[..n], &newmark.wheels[..n]);
    let q0 = p.dynamics.static_wheel_load();
    println!(
        "largest differences over {n} communication steps ({} and {} in the passes): wheel loads \
         {:.3} % of the static load, creep forces {:.3} % of the largest ({f_max:.0} N)",
        explicit.wheels.len(),
        newmark.wheels.len(),
        100.0 * dq / q0,
        100.0 * df / f_max
    );
    for (w, (a, b)) in explicit.wear.iter().zip(&newmark.wear).enumerate() {
        println!(
            "wear volume per pass at the analysis section, wheel {}: {:.5} and {:.5} mm3/mm ({:+.3} %)",
            w + 1,
            a * 1e6,
            b * 1e6,
            100.0 * (b - a) / a
        );
    }
}
