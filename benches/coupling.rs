//! Benchmark of the coupled curving run: wall time of one pass of the default case with the
//! wear loop on (full flexible track with 120 modes per rail motion, S1002 on 60E1 through the
//! paper's route at 120 km/h, contact samples every 0.1 m and every 0.8 mm in the analysis
//! section), the share of time in the dynamics (vehicle + track integration, table look-ups),
//! the geometry (direct searches and gap grids), the rolling contact (Kalker normal +
//! tangential) and the wear map, and the real-time factor (simulated s per wall s, one core).
//! Run: `cargo bench --bench coupling`. `RAILWEAR_BENCH_SHORT=1` runs the reduced case instead;
//! `RAILWEAR_BENCH_MODES=N` changes the mode count; `RAILWEAR_BENCH_THREAD=0` (or 1) runs only
//! the inline (or only the worker-thread) pass, both by default; `RAILWEAR_BENCH_TRACK_INTEGRATOR=1`
//! integrates the track by Newmark's scheme (`solver.track_integrator`).
//! `RAILWEAR_BENCH_IRREGULARITY=SPECTRUM` (e.g. `fra4`; with `RAILWEAR_BENCH_SEED=N`, default 1)
//! runs each pass twice, interleaved: on the ideal track and on the same case with the
//! generated irregularity of that spectrum (default band and scale), and prints the cost of the
//! irregularity as the ratio of the wall times, with the load average (`/proc/loadavg`) before
//! and after each pass.

use railwear::coupling::{CurvingParams, CurvingRun};
use std::time::Instant;

fn main() {
    let short = std::env::var("RAILWEAR_BENCH_SHORT").is_ok();
    let mut p = if short {
        CurvingParams::reduced(120.0, 0.100, 40.0).expect("reduced case")
    } else {
        CurvingParams::paper_default().expect("default case")
    };
    if let Some(m) = std::env::var("RAILWEAR_BENCH_MODES").ok().and_then(|v| v.parse().ok()) {
        p.track.mode_count = m;
    }
    // RAILWEAR_BENCH_TRACK_INTEGRATOR=1: the track by Newmark's scheme (solver.track_integrator).
    if let Some(x) =
        std::env::var("RAILWEAR_BENCH_TRACK_INTEGRATOR").ok().and_then(|v| v.parse().ok())
    {
        p.dynamics.solver.track_integrator = x;
    }
    // Inline (one core) first, then with the contact samples on the worker threads (the
    // results are bit-identical: `coupling::tests::contact_worker_thread_gives_the_inline_results`).
    let modes: Vec<bool> = match std::env::var("RAILWEAR_BENCH_THREAD").as_deref() {
        Ok("0") => vec![false],
        Ok("1") => vec![true],
        _ => vec![false, true],
    };
    let spectrum = std::env::var("RAILWEAR_BENCH_IRREGULARITY").ok();
    for thread in modes {
        p.sampling.contact_thread = thread;
        let Some(spectrum) = &spectrum else {
            pass(&p, short);
            continue;
        };
        let mut rough = p.clone();
        rough.irregularity.spectrum = spectrum.clone();
        if let Some(seed) = std::env::var("RAILWEAR_BENCH_SEED").ok().and_then(|v| v.parse().ok()) {
            rough.irregularity.seed = seed;
        }
        let ideal_wall = pass(&p, short);
        println!(
            "irregularity: {spectrum}, seed {}, wavelengths {} to {} m, scale {}",
            rough.irregularity.seed,
            rough.irregularity.wavelength_min,
            rough.irregularity.wavelength_max,
            rough.irregularity.scale
        );
        let rough_wall = pass(&rough, short);
        println!(
            "cost of the irregularity ({}): {rough_wall:.2} s against {ideal_wall:.2} s wall, ratio {:.3}",
            if thread { "worker threads" } else { "inline" },
            rough_wall / ideal_wall
        );
    }
}

/// The load average over 1, 5 and 15 minutes, as `/proc/loadavg` gives it ("?" elsewhere).
fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|t| t.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "?".into())
}

/// One pass of `p`, its figures printed; returns the pass's wall time (s, without the build).
fn pass(p: &CurvingParams, short: bool) -> f64 {
    println!("load average before: {}", load_average());
    let t = Instant::now();
    let mut run = CurvingRun::new(p.clone(), None).expect("run");
    let build = t.elapsed().as_secs_f64();
    println!(
        "case: {}, {} track ({} modes), route {:.0} m at {:.0} km/h, samples every {} m ({} m in the analysis section)",
        if short { "reduced" } else { "default" },
        if p.flexible_track { "flexible" } else { "rigid" },
        p.track.mode_count,
        p.dynamics.route.length(),
        p.dynamics.solver.speed * 3.6,
        p.sampling.spacing,
        p.sampling.analysis_spacing
    );
    println!("build (profiles, contact table, track, quasi-static start): {build:.2} s");
    println!(
        "contact samples {}",
        if p.sampling.contact_thread {
            "on two worker threads, one per wheelset (2 cores): the gap grids and Kalker solves overlap the dynamics and the direct searches; times below are each part's own (their sum exceeds the wall time)"
        } else {
            "inline (1 core)"
        }
    );
    let t = Instant::now();
    run.run_to_end(0.01, 1.0e4).expect("pass");
    let wall = t.elapsed().as_secs_f64();
    let sim = run.simulation().state().time;
    let tm = run.timings;
    let other = wall - tm.dynamics - tm.geometry - tm.contact - tm.wear - tm.table - tm.outputs;
    let o = run.outputs();
    println!(
        "one pass: {wall:.1} s wall for {sim:.2} s simulated: real-time factor {:.3}",
        sim / wall
    );
    println!(
        "contact samples (wheelsets): {}, wheel solves on widened grids: {}, on clipped grids: {}, retried: {}",
        o.samples, o.enlarged_samples, o.clipped_samples, tm.retried_solves
    );
    for (name, v) in [
        ("dynamics", tm.dynamics),
        ("geometry", tm.geometry),
        ("contact", tm.contact),
        ("wear", tm.wear),
        ("table rebuilds", tm.table),
        ("output refresh", tm.outputs),
        ("other", if p.sampling.contact_thread { f64::NAN } else { other }),
    ] {
        if v.is_nan() {
            continue;
        }
        println!("  {name:<16}{v:>9.2} s  {:>5.1} %", 100.0 * v / wall);
    }
    println!(
        "per wheel contact solve: {:.2} ms; paper study (9 cases of one pass): about {:.0} s",
        1e3 * tm.contact / (2.0 * o.samples as f64),
        9.0 * (wall + build)
    );
    println!(
        "wear volume at the analysis section (mm3/mm), wheels 1-4: {:?}",
        o.wear_volume_at_analysis.map(|v| (v * 1e6 * 1e5).round() / 1e5)
    );
    println!("load average after: {}", load_average());
    wall
}
