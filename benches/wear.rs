//! Speed of the rail wear map: one deposit of a wheel pass (21 strips of 0.8 mm, the paper's
//! contact grid, into a 0.2 mm lateral grid with the 0.8 mm smoothing), one staged contact
//! sample and the commit of a whole pass, and one lookup, plus the frictional-work-to-depth
//! conversion of a 21 x 21 grid and one worn profile of 500 points.
//! Run: `cargo bench --bench wear`. Prints nanoseconds per operation.

use railwear::wear::work::{strip_depths, strip_work_from_power};
use railwear::wear::{
    worn_profile, ContactGridSpec, RailWearMap, StripDepths, WearMapParams, WearMaterial,
};
use std::hint::black_box;
use std::time::Instant;

/// Runs `f` `n` times and prints the mean time per call.
fn time<F: FnMut(usize)>(name: &str, n: usize, mut f: F) {
    for i in 0..n / 10 {
        f(i);
    }
    let t = Instant::now();
    for i in 0..n {
        f(i);
    }
    let ns = t.elapsed().as_secs_f64() * 1e9 / n as f64;
    println!("{name:<52} {ns:>10.1} ns/op  ({n} runs)");
}

fn main() {
    // a route of 1000 m: 2000 sections x 400 lateral cells per rail
    let params =
        WearMapParams { max_step_depth: f64::INFINITY, ..WearMapParams::over(0.0, 1000.0) };
    let mut map = RailWearMap::new(params).expect("map");
    let grid = ContactGridSpec::paper(1.3e-3);
    let power: Vec<f64> = (0..441)
        .map(|n| {
            let (i, j) = ((n % 21) as f64 - 10.0, (n / 21) as f64 - 10.0);
            (1.0 - (i / 8.0).powi(2) - (j / 6.0).powi(2)).max(0.0).sqrt() * 3e7
        })
        .collect();
    let material = WearMaterial::default();
    let work = strip_work_from_power(&grid, &power, 33.3).expect("work");
    let strips: StripDepths = strip_depths(&grid, &work, &material).expect("depths");

    time("deposit (21 strips -> 400 cells, smoothing 0.8 mm)", 200_000, |i| {
        let s = (i % 1000) as f64 + 0.25;
        black_box(map.deposit(i % 2, s, black_box(&strips), 1.0).expect("deposit"));
    });
    time("stage (one 0.1 m contact sample of a pass)", 200_000, |i| {
        let s = (i % 10000) as f64 * 0.1 + 0.05;
        black_box(map.stage(i % 2, s, black_box(&strips), 0.1).expect("stage"));
    });
    let t = Instant::now();
    let report = map.commit_pass(1.0).expect("commit");
    println!(
        "{:<52} {:>10.1} ns/op  (1 run; 4000 staged sections, {:.3e} m3 on rail 0)",
        "commit_pass (1000 m of both rails)",
        t.elapsed().as_secs_f64() * 1e9,
        report.volume[0]
    );
    time("depth_at (section lookup, linear in y)", 5_000_000, |i| {
        let y = -0.01 + 1e-6 * (i % 20000) as f64;
        black_box(map.depth_at(1, 500.3, black_box(y)).expect("lookup"));
    });
    time("depth_at_smooth_s (linear in s and y)", 5_000_000, |i| {
        let y = -0.01 + 1e-6 * (i % 20000) as f64;
        black_box(map.depth_at_smooth_s(0, 500.6, black_box(y)).expect("lookup"));
    });
    time("power density 21x21 -> strip depths (eqs. 9-12)", 500_000, |_| {
        let w = strip_work_from_power(&grid, black_box(&power), 33.3).expect("work");
        black_box(strip_depths(&grid, &w, &material).expect("depths"));
    });
    let profile: Vec<(f64, f64)> = (0..500)
        .map(|i| {
            let a = -0.15 + 0.3 * i as f64 / 499.0;
            (0.3 * a.sin(), 0.3 - 0.3 * a.cos())
        })
        .collect();
    let depths: Vec<f64> =
        profile.iter().map(|p| map.depth_at(0, 500.3, p.0).expect("lookup")).collect();
    time("worn_profile (500 points)", 50_000, |_| {
        black_box(worn_profile(black_box(&profile), &depths).expect("worn"));
    });
}
