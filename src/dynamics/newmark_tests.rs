//! Tests of the Newmark track integrator (`solver.track_integrator` 1) against the explicit
//! scheme, on the flexible track (120 modes) with the real geometry (S1002 on 60E1, cant 1:40)
//! at 120 km/h from the joint equilibrium in the circle, disturbed as in the explicit scheme's
//! step tests (`real_tests::disturbed_flexible_run`: wheelset 1 pushed laterally at 0.05 m/s,
//! the carbody lifted 3 mm).

use super::real_tests::{disturbed_simulation, params, table};
use super::*;
use crate::geometry::ContactTable;
use crate::track::{FlexibleTrack, TrackParams};

/// The disturbed run over `ms` ms sampled every 1 ms, in steps of 1 ms / `per_ms` (0: the
/// simulation's own internal step); the internal step and the wheel outputs.
fn disturbed(
    p: &Params,
    g: &Arc<ContactTable>,
    ms: usize,
    per_ms: usize,
) -> (f64, Vec<[WheelOutput; 4]>) {
    let mut s = disturbed_simulation(p, g, TrackParams::default());
    let h = s.internal_step().unwrap();
    let mut out = Vec::new();
    for _ in 0..ms {
        if per_ms == 0 {
            s.step(1e-3).unwrap();
        } else {
            for _ in 0..per_ms {
                s.step(1e-3 / per_ms as f64).unwrap();
            }
        }
        out.push(s.outputs().wheels);
    }
    (h, out)
}

fn case() -> (Params, Arc<ContactTable>) {
    let mut p = params(120.0);
    p.solver.start_position = p.route.analysis_position();
    (p, table(40.0))
}

/// The Newmark track at its own internal step against the explicit scheme at safety 0.2 (the
/// explicit step tests' reference): over 0.15 s, sampled every 1 ms, the wheel loads agree
/// within 1 % of the static load and the creep forces within 1 % of the reference's largest
/// creep force; the step is at least 2.5 times the explicit default's (the track's own top
/// mode no longer sets it). (The prototype measured 0.26 % and 0.19 % at 1e-4 s.)
#[test]
fn newmark_track_matches_explicit_small_step() {
    let (p, g) = case();
    let mut small = p.clone();
    small.solver.step_safety = 0.2;
    let (h_ref, reference) = disturbed(&small, &g, 150, 0);
    let (h_exp, _) = {
        let track = FlexibleTrack::centred(TrackParams::default(), p.vehicle.half_wheelbase);
        let mut s = Simulation::new(p.clone(), Box::new(track.unwrap()), g.clone()).unwrap();
        (s.internal_step().unwrap(), ())
    };
    let mut nm = p.clone();
    nm.solver.track_integrator = 1.0;
    let (h_nm, newmark) = disturbed(&nm, &g, 150, 0);
    let q0 = p.static_wheel_load();
    let (dq, df, f_max) = largest_force_differences(&reference, &newmark);
    println!(
        "internal step: explicit {h_exp:e} s (reference {h_ref:e} s), Newmark {h_nm:e} s; \
         largest load difference {:.5} of the static load, creep force difference {:.5} of {f_max:.0} N",
        dq / q0,
        df / f_max
    );
    assert!(h_nm > 2.5 * h_exp, "Newmark step {h_nm} s vs explicit {h_exp} s");
    assert!(dq < 0.01 * q0, "load difference {dq} N");
    assert!(df < 0.01 * f_max, "creep force difference {df} N of {f_max} N");
}

/// Convergence: against the explicit reference (safety 0.2), the Newmark track's error in the
/// wheel loads and creep forces over 50 ms falls when the step is halved from 1e-4 s to
/// 5e-5 s and again to 2.5e-5 s (each at most 0.7 of the previous, loads and creep forces
/// together in the tests' units).
#[test]
fn newmark_track_error_falls_with_the_step() {
    let (p, g) = case();
    let mut small = p.clone();
    small.solver.step_safety = 0.2;
    let (_, reference) = disturbed(&small, &g, 50, 0);
    let mut nm = p.clone();
    nm.solver.track_integrator = 1.0;
    let q0 = p.static_wheel_load();
    let errors: Vec<f64> = [11, 22, 44, 88]
        .iter()
        .map(|&k| {
            let (_, out) = disturbed(&nm, &g, 50, k);
            let (dq, df, f_max) = largest_force_differences(&reference, &out);
            println!(
                "step {:.2e} s: loads {:.5}, creep forces {:.5}",
                1e-3 / k as f64,
                dq / q0,
                df / f_max
            );
            (dq / q0).max(df / f_max)
        })
        .collect();
    for w in errors.windows(2) {
        assert!(w[1] < 0.7 * w[0], "errors {errors:?}");
    }
}

/// A snapshot restored into the Newmark run continues it bit for bit (the track's Newmark
/// accelerations are part of the state, `Simulation::refresh` keeps them).
#[test]
fn newmark_snapshot_continues_bit_for_bit() {
    let (mut p, g) = case();
    p.solver.track_integrator = 1.0;
    let build = || {
        let track = FlexibleTrack::centred(TrackParams::default(), p.vehicle.half_wheelbase);
        Simulation::new(p.clone(), Box::new(track.unwrap()), g.clone()).unwrap()
    };
    let mut a = build();
    a.step(2e-3).unwrap();
    let snapshot = a.state().clone();
    a.step(2e-3).unwrap();
    let mut b = build();
    b.set_state(snapshot).unwrap();
    b.step(2e-3).unwrap();
    assert_eq!(a.state(), b.state());
}
