//! Speed of the flexible track: time per `accelerations` call (120 modes per rail and motion,
//! 59 sleepers, 4 wheels), per `rail_under_wheels` call, and the one-off costs.
//! Run: `cargo bench --bench track`.

use std::hint::black_box;
use std::time::Instant;

use railwear::track::{FlexibleTrack, TrackModel, TrackParams, WheelForces, WheelRailForce};

/// Seconds per call: the fastest of 20 batches of `calls / 20` calls (the machine is shared,
/// the minimum is the least disturbed figure).
fn time_per_call(calls: usize, mut f: impl FnMut()) -> f64 {
    let batch = (calls / 20).max(1);
    for _ in 0..batch {
        f();
    }
    let mut best = f64::INFINITY;
    for _ in 0..20 {
        let t0 = Instant::now();
        for _ in 0..batch {
            f();
        }
        best = best.min(t0.elapsed().as_secs_f64() / batch as f64);
    }
    best
}

fn main() {
    // TRACK_BENCH_CALLS=N: N accelerations calls at 120 modes only (for instruction counts
    // under valgrind, which are not disturbed by other processes).
    let quick: Option<usize> = std::env::var("TRACK_BENCH_CALLS").ok().and_then(|s| s.parse().ok());
    let sizes: &[usize] = if quick.is_some() { &[120] } else { &[60, 120, 240] };
    for &modes in sizes {
        let params = TrackParams { mode_count: modes, ..TrackParams::default() };
        let t0 = Instant::now();
        let track = match FlexibleTrack::centred(params, 1.25) {
            Ok(t) => t,
            Err(e) => {
                eprintln!("{e}");
                return;
            }
        };
        let build = t0.elapsed().as_secs_f64();
        let t0 = Instant::now();
        let omega = track.max_circular_frequency();
        let bound = t0.elapsed().as_secs_f64();
        let n = track.dof();
        let q: Vec<f64> = (0..n).map(|i| 1e-6 * ((i * 37 % 101) as f64 - 50.0)).collect();
        let v: Vec<f64> = (0..n).map(|i| 1e-4 * ((i * 53 % 97) as f64 - 48.0)).collect();
        let mut forces = WheelForces::default();
        for pair in forces.iter_mut() {
            for f in pair.iter_mut() {
                *f = WheelRailForce {
                    vertical: 56e3,
                    lateral: 5e3,
                    contact_offset: 0.01,
                    roll_moment: 0.0,
                };
            }
        }
        let mut acc = vec![0.0; n];
        if let Some(calls) = quick {
            for _ in 0..calls {
                track.accelerations(black_box(&q), black_box(&v), black_box(&forces), &mut acc);
                black_box(&acc);
            }
            continue;
        }
        let t_acc = time_per_call(20_000, || {
            track.accelerations(black_box(&q), black_box(&v), black_box(&forces), &mut acc);
            black_box(&acc);
        });
        let t_rail = time_per_call(200_000, || {
            black_box(track.rail_under_wheels(black_box(&q), black_box(&v)));
        });
        // Zhai's explicit scheme needs omega dt <= about 1.8 (docs/physics.md): the calls per
        // simulated second and the track's share of a real-time budget at that step.
        let dt = 1.8 / omega;
        println!(
            "modes {modes:3} ({n} dof): accelerations {:.2} us/call, rail_under_wheels {:.3} us/call; \
             build {:.2} ms, max_circular_frequency {:.1} ms ({omega:.0} rad/s, dt(1.8) {:.2e} s: \
             track alone {:.3} s wall per simulated s)",
            t_acc * 1e6,
            t_rail * 1e6,
            build * 1e3,
            bound * 1e3,
            dt,
            t_acc / dt
        );
    }
}
