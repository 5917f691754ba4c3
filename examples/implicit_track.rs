//! The two track integrators on the default coupled pass (docs/performance.md, section "The
//! internal step: an implicit track"): `solver.track_integrator` 0 (the track by Zhai's
//! explicit method with the vehicle) and 1 (the track by Newmark's average acceleration,
//! `dynamics::newmark`), back to back, contact samples inline. Prints for each the internal
//! step, the wall and dynamics times with the load average, and at the end the largest
//! differences of the wheel loads and creep forces (every 10 ms communication step) in the
//! dynamics' tests' units (% of the static load, % of the largest creep force), of the wheel
//! loads and creep forces at the contact samples (the coupled run's `wheels`) and of the wear
//! volumes per pass at the analysis section. `RAILWEAR_STUDY_SHORT=1` runs the short route of
//! `examples/profile_pass.rs` instead.
//! Run: `cargo run --release --example implicit_track` (two passes, a minute or more each).

use railwear::coupling::{CurvingParams, CurvingRun};
use railwear::dynamics::WheelOutput;
use railwear::track::route::Route;
use std::time::Instant;

/// What one pass gives: the wheel outputs per communication step and the wear volumes.
struct Pass {
    wheels: Vec<[WheelOutput; 4]>,
    steps: Vec<f64>,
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
    let mut steps = Vec::new();
    while !run.finished() {
        if let Err(e) = run.step(0.01) {
            let st = run.simulation().state();
            panic!("step failed ({e}); internal step {:.4e} s", st.internal_step);
        }
        wheels.push(run.simulation().outputs().wheels);
        steps.push(run.simulation().state().internal_step);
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
    Pass { wheels, steps, wear: run.outputs().wear_volume_at_analysis }
}

fn main() {
    let mut p = CurvingParams::paper_default().expect("default case");
    if std::env::var("RAILWEAR_STUDY_SHORT").is_ok() {
        // The short route of `examples/profile_pass.rs` (tangent 5 m, transitions 30 m, circle
        // 40 m) with the default radius and cant, the wear map over the analysis section.
        let r = &p.dynamics.route;
        let (radius, cant, contact) = (r.radius, r.superelevation, r.contact_distance);
        p.dynamics.route = Route { contact_distance: contact, ..Route::short(radius, cant) };
        let a = p.analysis_position();
        p.wear.map.s_begin = a - 2.0;
        p.wear.map.s_end = a + 2.0;
    }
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
    // RAILWEAR_STUDY_SECOND="INTEGRATOR SAFETY": the second pass's integrator and step safety
    // (default "1" and the first's safety), e.g. "0 0.4" for the explicit scheme's own spread.
    let second = std::env::var("RAILWEAR_STUDY_SECOND").unwrap_or_else(|_| "1".into());
    let mut words = second.split_whitespace().map(|w| w.parse::<f64>().expect("a number"));
    let integrator = words.next().unwrap_or(1.0);
    let mut p2 = p.clone();
    if let Some(x) = words.next() {
        p2.dynamics.solver.step_safety = x;
    }
    let newmark = pass(&p2, integrator);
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
    if std::env::var("RAILWEAR_STUDY_TRACE").is_ok() {
        for (k, (a, b)) in explicit.wheels.iter().zip(&newmark.wheels).enumerate().step_by(5) {
            let d = a.iter().zip(b).map(|(x, y)| (x.vertical_load - y.vertical_load).abs());
            println!(
                "t {:.2} s: step {:.3e} s, largest load difference {:.0} N",
                0.01 * (k + 1) as f64,
                newmark.steps[k],
                d.fold(0.0, f64::max)
            );
        }
    }
    // Where the loads differ most: the communication step (time) and the wheel.
    let (mut worst, mut at) = (0.0f64, (0, 0));
    for (k, (a, b)) in explicit.wheels.iter().zip(&newmark.wheels).enumerate() {
        for (w, (x, y)) in a.iter().zip(b).enumerate() {
            let d = (x.vertical_load - y.vertical_load).abs();
            if d > worst {
                (worst, at) = (d, (k, w));
            }
        }
    }
    println!(
        "largest load difference at t = {:.2} s, wheel {}: {:.0} N against {:.0} N",
        0.01 * (at.0 + 1) as f64,
        at.1 + 1,
        explicit.wheels[at.0][at.1].vertical_load,
        newmark.wheels[at.0][at.1].vertical_load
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
