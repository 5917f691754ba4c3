//! Checks of the flexible track against independent references: the beam on an elastic
//! foundation (Timoshenko; Hetenyi 1946), the pinned-pinned frequency of a rail between rigid
//! supports, modal convergence, Clapeyron's theorem, energy conservation of the undamped track.

use super::solve::{static_deflection, vertical_receptance};
use super::{FlexibleTrack, TrackModel, TrackParams, WheelForces, WheelRailForce};

/// The paper's average static wheel load (N).
const WHEEL_LOAD: f64 = 56_050.0;

fn single_load(vertical: f64, lateral: f64, offset: f64) -> WheelForces {
    let mut f = WheelForces::default();
    f[0][0] = WheelRailForce { vertical, lateral, contact_offset: offset, roll_moment: 0.0 };
    f
}

/// Vertical rail deflection under the leading left wheel for a single wheel load.
fn deflection_under_wheel(p: TrackParams) -> f64 {
    let t = FlexibleTrack::centred(p, 1.25).unwrap();
    let q = static_deflection(&t, &single_load(WHEEL_LOAD, 0.0, 0.0)).unwrap();
    t.rail_under_wheels(&q, &vec![0.0; q.len()])[0][0].offset.vertical
}

/// Winkler beam: w0 = P beta / (2 k), beta = (k / 4 EI)^(1/4) (Hetenyi 1946; Timoshenko).
fn winkler_deflection(p: &TrackParams, load: f64) -> f64 {
    let k = p.winkler_modulus();
    let beta = (k / (4.0 * p.youngs_modulus * p.inertia_vertical)).powf(0.25);
    load * beta / (2.0 * k)
}

fn undamped() -> TrackParams {
    TrackParams::undamped(TrackParams::default().mode_count)
}

#[test]
fn static_deflection_matches_winkler_beam_within_10_percent() {
    let p = TrackParams::default();
    let w = deflection_under_wheel(p.clone());
    let w_ref = winkler_deflection(&p, WHEEL_LOAD);
    println!("default track: w0 = {w:.4e} m, Winkler {w_ref:.4e} m, ratio {:.4}", w / w_ref);
    // The ballast shear springs spread the load (Winkler ignores them): about -6 %.
    assert!((w / w_ref - 1.0).abs() < 0.10, "w0 {w} vs Winkler {w_ref}");
    // Without the shear coupling the discrete supports are a Winkler foundation: the
    // deflection agrees to within 2 % (discrete 0.6 m supports against a continuous one).
    let p0 = TrackParams { ballast_shear_stiffness: 0.0, ..TrackParams::default() };
    let w0 = deflection_under_wheel(p0.clone());
    let w0_ref = winkler_deflection(&p0, WHEEL_LOAD);
    println!("no shear springs: w0 = {w0:.4e} m, Winkler {w0_ref:.4e} m");
    assert!((w0 / w0_ref - 1.0).abs() < 0.02, "w0 {w0} vs Winkler {w0_ref}");
}

#[test]
fn static_deflection_converges_with_mode_count() {
    // Doubling the modes from 120 to 240 changes the vertical deflection under the wheel by
    // < 1 % (bending: modal terms fall as 1/k^4). Under a combined load (56 kN at e = 12 mm,
    // 20 kN lateral) the head's lateral displacement and roll converge more slowly (torsion
    // terms fall as 1/k^2): doubling the modes changes them by < 3 % (measured 1.2 % and
    // 2.1 %; see `torsion_modal_convergence_study`).
    let w120 = deflection_under_wheel(TrackParams::default());
    let w240 = deflection_under_wheel(TrackParams { mode_count: 240, ..TrackParams::default() });
    let change = (w240 / w120 - 1.0).abs();
    println!("w0(120 modes) = {w120:.6e}, w0(240) = {w240:.6e}, change {change:.2e}");
    assert!(change < 0.01);
    let head = |modes: usize| {
        let t = FlexibleTrack::centred(
            TrackParams { mode_count: modes, ..TrackParams::default() },
            1.25,
        )
        .unwrap();
        let q = t.static_deflection(&single_load(WHEEL_LOAD, 20_000.0, 0.012)).unwrap();
        t.rail_under_wheels(&q, &vec![0.0; q.len()])[0][0].offset
    };
    let (a, b) = (head(120), head(240));
    let (dl, dr) = ((b.lateral / a.lateral - 1.0).abs(), (b.roll / a.roll - 1.0).abs());
    println!("combined load: lateral change {dl:.3e}, roll change {dr:.3e}");
    assert!(dl < 0.03 && dr < 0.03);
}

#[test]
fn static_state_is_an_equilibrium_and_obeys_clapeyron() {
    // A vertical load off the rail centre line and a lateral load at the head: the static
    // state gives zero acceleration (residual < 1e-9 of the load's modal scale), and the work
    // of the loads on the rail motion under the wheel equals twice the strain energy
    // (Clapeyron's theorem, to 1e-8 relative), which checks that the torsion lever arms of
    // the loads and the kinematics of `rail_under_wheels` agree.
    let t = FlexibleTrack::centred(TrackParams::default(), 1.25).unwrap();
    let f = single_load(WHEEL_LOAD, 20_000.0, 0.012);
    let q = static_deflection(&t, &f).unwrap();
    // The trait's entry point gives the same state.
    let q_trait = (&t as &dyn TrackModel).static_displacements(&f).unwrap();
    assert_eq!(q, q_trait);
    let zero = vec![0.0; q.len()];
    let mut g = vec![0.0; q.len()];
    t.generalized_forces(&q, &zero, Some(&f), &mut g);
    let residual = g.iter().map(|x| x * x).sum::<f64>().sqrt();
    assert!(residual < 1e-9 * WHEEL_LOAD, "residual {residual}");
    let m = t.rail_under_wheels(&q, &zero)[0][0].offset;
    // The contact point at offset e moves vertically by z + e * roll; the head top laterally
    // by the reported lateral offset.
    let work = f[0][0].vertical * (m.vertical + f[0][0].contact_offset * m.roll)
        + f[0][0].lateral * m.lateral;
    let (_, strain) = t.energy_parts(&q, &zero);
    println!("work {work:.6e} J, 2 U {:.6e} J; head {m:?}", 2.0 * strain);
    assert!((work / (2.0 * strain) - 1.0).abs() < 1e-8);
    // Signs: the loaded rail goes down and to the right and rolls outward (+X right-handed).
    assert!(m.vertical > 0.0 && m.lateral > 0.0 && m.roll > 0.0, "{m:?}");
    // The same state at an arbitrary x agrees with the precomputed wheel mode shapes.
    let x = t.wheel_positions()[0][0];
    let o = t.rail_offset_at(&q, 0, x);
    assert!((o.vertical - m.vertical).abs() < 1e-15 && (o.lateral - m.lateral).abs() < 1e-15);
}

#[test]
fn receptance_shows_the_pinned_pinned_resonance() {
    // Analytic pinned-pinned frequency of a rail span l0 between rigid supports:
    // f = (pi / l0)^2 sqrt(EI / m) / (2 pi) = 1442 Hz for 60E1 at 0.6 m. It needs the mode
    // k = 2 L / l0 = 60 (half wavelength l0), so N >= 60 modes; the default N = 120.
    let p = TrackParams::default();
    let f_pp = (std::f64::consts::PI / p.sleeper_spacing).powi(2)
        * (p.youngs_modulus * p.inertia_vertical / p.rail_mass_per_length).sqrt()
        / (2.0 * std::f64::consts::PI);
    let t = FlexibleTrack::centred(p.clone(), 1.25).unwrap();
    let freqs: Vec<f64> = (0..41).map(|i| 1000.0 + 25.0 * i as f64).collect(); // 1000-2000 Hz
    let seat_x = t.sleeper_positions()[29];
    let mid = vertical_receptance(&t, seat_x + 0.5 * p.sleeper_spacing, &freqs).unwrap();
    let seat = vertical_receptance(&t, seat_x, &freqs).unwrap();
    let peak = (0..freqs.len()).max_by(|&a, &b| mid[a].norm().total_cmp(&mid[b].norm())).unwrap();
    println!("pinned-pinned: analytic {f_pp:.1} Hz, mid-span peak {} Hz", freqs[peak]);
    for (i, f) in freqs.iter().enumerate() {
        println!("{f:7.1} Hz  mid {:.3e}  seat {:.3e} m/N", mid[i].norm(), seat[i].norm());
    }
    // The peak between sleepers lies within 2 % of the analytic value (grid step 25 Hz).
    assert!((freqs[peak] / f_pp - 1.0).abs() < 0.02);
    // It is a resonance: at least 3 times the receptance 200 Hz below it.
    let below = freqs.iter().position(|&f| f >= freqs[peak] - 200.0).unwrap();
    assert!(mid[peak].norm() > 3.0 * mid[below].norm());
    // Above a rail seat the mode has a node: no peak there, the seat receptance is at least 3
    // times smaller than mid-span's at the resonance.
    assert!(seat[peak].norm() * 3.0 < mid[peak].norm());
    // With too few modes (N = 50 < 60) the resonance is absent from the band.
    let t50 = FlexibleTrack::centred(TrackParams { mode_count: 50, ..p }, 1.25).unwrap();
    let mid50 = vertical_receptance(&t50, seat_x + 0.3, &freqs).unwrap();
    let peak50 = mid50.iter().map(|z| z.norm()).fold(0.0, f64::max);
    assert!(peak50 < 0.5 * mid[peak].norm());
}

#[test]
fn receptance_at_zero_frequency_is_the_static_deflection() {
    // Two independent solution paths of the same model: the reduced symmetric subsystem by
    // complex LU at 0 Hz and the full system by conjugate gradients under equal unit loads on
    // both rails; agreement to 1e-6 relative.
    let t = FlexibleTrack::centred(TrackParams::default(), 1.25).unwrap();
    let x = t.wheel_positions()[1][0];
    let mut f = WheelForces::default();
    f[1][0].vertical = 1.0;
    f[1][1].vertical = 1.0;
    let q = static_deflection(&t, &f).unwrap();
    let w = t.rail_under_wheels(&q, &vec![0.0; q.len()])[1][0].offset.vertical;
    let r = vertical_receptance(&t, x, &[0.0]).unwrap()[0];
    println!("static {w:.6e} m/N, receptance(0) {:.6e} {:.1e}i m/N", r.re, r.im);
    assert!((r.re / w - 1.0).abs() < 1e-6 && r.im.abs() < 1e-9 * w);
}

#[test]
fn undamped_free_vibration_conserves_energy() {
    // Released from the static state under a wheel load (vertical, lateral and torsion
    // excited), the undamped track is integrated by the central-difference (velocity Verlet,
    // symplectic) scheme at omega_max dt = 0.5 for 0.05 s; the total energy stays within
    // 0.1 % of its initial value, and halving the step reduces the error (second order).
    let t = FlexibleTrack::centred(undamped(), 1.25).unwrap();
    let f = single_load(WHEEL_LOAD, 20_000.0, 0.01);
    let q0 = static_deflection(&t, &f).unwrap();
    let run = |dt: f64, duration: f64| -> f64 {
        let n = q0.len();
        let (mut q, mut v, mut a) = (q0.clone(), vec![0.0; n], vec![0.0; n]);
        let e0 = t.energy_parts(&q, &v).1;
        let zero = WheelForces::default();
        t.accelerations(&q, &v, &zero, &mut a);
        let steps = (duration / dt).round() as usize;
        let mut max_err: f64 = 0.0;
        for step in 1..=steps {
            for i in 0..n {
                v[i] += 0.5 * dt * a[i];
                q[i] += dt * v[i];
            }
            t.accelerations(&q, &v, &zero, &mut a);
            for i in 0..n {
                v[i] += 0.5 * dt * a[i];
            }
            if step % 25 == 0 {
                max_err = max_err.max((t.mechanical_energy(&q, &v) / e0 - 1.0).abs());
            }
        }
        max_err
    };
    let dt = 0.5 / t.max_circular_frequency();
    let e1 = run(dt, 0.05);
    let e2 = run(0.5 * dt, 0.01);
    let e1_short = run(dt, 0.01);
    println!("energy error: dt {dt:.3e} s -> {e1:.2e} (0.05 s); over 0.01 s {e1_short:.2e}, dt/2 {e2:.2e}");
    assert!(e1 < 1e-3);
    assert!(e2 < 0.5 * e1_short);
}

#[test]
fn highest_frequency_bounds_the_top_rail_mode() {
    // The top vertical bending mode k = N of a hinged beam, sqrt(EI/m) (N pi / L)^2, is an
    // eigenmode of the assembled track when all sleepers sit on its nodes (N = 120, 0.6 m);
    // the Gershgorin bound must be >= it and, the supports being soft, within 1 % of it.
    let p = TrackParams::default();
    let t = FlexibleTrack::centred(p.clone(), 1.25).unwrap();
    let top = (p.youngs_modulus * p.inertia_vertical / p.rail_mass_per_length).sqrt()
        * (p.mode_count as f64 * std::f64::consts::PI / p.beam_length).powi(2);
    let w = t.max_circular_frequency();
    println!(
        "omega_max {w:.1} rad/s ({:.1} Hz), top mode {top:.1} rad/s",
        w / (2.0 * std::f64::consts::PI)
    );
    assert!(w >= top * (1.0 - 1e-12) && w < 1.01 * top);
    // Halving the modes lowers it (not hard-coded): by (60/120)^2 within 5 %.
    let t60 = FlexibleTrack::centred(TrackParams { mode_count: 60, ..p }, 1.25).unwrap();
    let r = t60.max_circular_frequency() / w;
    assert!((r / 0.25 - 1.0).abs() < 0.05, "ratio {r}");
}

#[test]
fn rail_velocity_under_wheels_is_the_rate_of_the_offset() {
    // The rail motion is linear in q, so offset(q + h v) - offset(q) = h * velocity(v)
    // exactly (to rounding, 1e-9 relative), for every wheel and component.
    let t = FlexibleTrack::new(TrackParams::default(), [[19.3, 19.25], [16.8, 16.75]]).unwrap();
    let n = t.dof();
    let q: Vec<f64> = (0..n).map(|i| 1e-5 * (((i * 37) % 101) as f64 - 50.0) / 50.0).collect();
    let v: Vec<f64> = (0..n).map(|i| 1e-3 * (((i * 53) % 97) as f64 - 48.0) / 48.0).collect();
    let h = 1e-3;
    let q2: Vec<f64> = q.iter().zip(&v).map(|(q, v)| q + h * v).collect();
    let (a, b) = (t.rail_under_wheels(&q, &v), t.rail_under_wheels(&q2, &v));
    for ws in 0..2 {
        for side in 0..2 {
            let (m, m2) = (a[ws][side], b[ws][side]);
            for (d, r) in [
                (m2.offset.lateral - m.offset.lateral, m.velocity.lateral),
                (m2.offset.vertical - m.offset.vertical, m.velocity.vertical),
                (m2.offset.roll - m.offset.roll, m.velocity.roll),
            ] {
                assert!((d - h * r).abs() <= 1e-9 * (h * r).abs().max(1e-12), "{d} vs {}", h * r);
            }
        }
    }
}

#[test]
fn bad_wheel_positions_are_refused() {
    let e = FlexibleTrack::new(TrackParams::default(), [[18.0, 36.5], [16.0, 16.0]]).unwrap_err();
    assert!(e.message.contains("wheelset 0") && e.message.contains("36.5"), "{}", e.message);
    let e = FlexibleTrack::new(TrackParams::default(), [[f64::NAN, 1.0], [1.0, 1.0]]).unwrap_err();
    assert!(e.message.contains("NaN"));
    // State vectors of the wrong length give NaN accelerations instead of a panic.
    let t = FlexibleTrack::centred(TrackParams::default(), 1.25).unwrap();
    let mut acc = vec![0.0; 10];
    t.accelerations(&[0.0; 10], &[0.0; 10], &WheelForces::default(), &mut acc);
    assert!(acc.iter().all(|a| a.is_nan()));
    let p = TrackParams { rail_mass_per_length: 0.0, ..TrackParams::default() };
    assert!(FlexibleTrack::centred(p, 1.25).unwrap_err().message.contains("rail_mass_per_length"));
}

#[test]
fn lateral_and_torsion_deflections_match_elastic_foundation_solutions() {
    // With the torsion centre at the foot (shear_centre_height = 0) the lateral pad does not
    // couple bending and torsion, and a lateral force applied with the counter-moment -h F_y
    // acts at the torsion centre. Lateral: equal forces on both rails at the same x; each rail
    // seat then sees the pad in series with half the sleeper's lateral restraint, and the
    // Winkler beam gives w0 = F beta / (2 k) with beta = (k / 4 EI_lat)^(1/4). Torsion: a pure
    // moment on one rail; the foundation is the two vertical pad springs' rotational
    // stiffness k_pv a^2 per seat (the sleeper's roll, about 1000 times stiffer through the
    // ballast, is neglected), and the torsion bar on a rotational Winkler foundation gives
    // theta0 = M / (2 sqrt(GK k_theta)) (the same differential equation, second order).
    // Tolerance 10 % (discrete supports: the torsional decay length is only about 1 m).
    let p = TrackParams { shear_centre_height: 0.0, ..TrackParams::default() };
    let t = FlexibleTrack::centred(p.clone(), 1.25).unwrap();
    let h = t.head_lever();
    let fy = 20_000.0;
    let mut f = WheelForces::default();
    for wheel in f[0].iter_mut() {
        *wheel = WheelRailForce { lateral: fy, roll_moment: -h * fy, ..Default::default() };
    }
    let q = static_deflection(&t, &f).unwrap();
    let m = t.rail_under_wheels(&q, &vec![0.0; q.len()])[0][0].offset;
    let seat = 1.0 / (1.0 / p.fastening_lateral_stiffness + 2.0 / p.sleeper_lateral_stiffness);
    let k = seat / p.sleeper_spacing;
    let beta = (k / (4.0 * p.youngs_modulus * p.inertia_lateral)).powf(0.25);
    let y_ref = fy * beta / (2.0 * k);
    let y = m.lateral - h * m.roll; // the torsion centre's lateral motion
    println!(
        "lateral: y0 = {y:.4e} m, Winkler {y_ref:.4e} m, ratio {:.4}; roll {:.1e}",
        y / y_ref,
        m.roll
    );
    assert!((y / y_ref - 1.0).abs() < 0.10);
    assert!(m.roll.abs() < 1e-3 * y.abs() / h, "pure lateral load must not roll the rail");

    let moment = 2_000.0;
    let f = {
        let mut f = WheelForces::default();
        f[0][0].roll_moment = moment;
        f
    };
    let q = static_deflection(&t, &f).unwrap();
    let m = t.rail_under_wheels(&q, &vec![0.0; q.len()])[0][0].offset;
    let k_theta = p.fastening_vertical_stiffness * p.pad_spring_offset.powi(2) / p.sleeper_spacing;
    let th_ref = moment / (2.0 * (p.torsional_stiffness * k_theta).sqrt());
    println!(
        "torsion: theta0 = {:.4e} rad, analytic {th_ref:.4e}, ratio {:.4}",
        m.roll,
        m.roll / th_ref
    );
    assert!((m.roll / th_ref - 1.0).abs() < 0.10);
}

/// Modal convergence of the rail's torsion under a concentrated moment (slow: the rotation
/// has kinks at the load and at the discrete supports, so the modal series converges like a
/// 1/k^2 Fourier series). Run with `cargo test --release --lib track:: -- --ignored`.
#[test]
#[ignore = "modal convergence study of the rail torsion up to 960 modes (slow): see this doc comment"]
fn torsion_modal_convergence_study() {
    let mut last = 0.0;
    let mut th_ref = 0.0;
    for n in [120, 240, 480, 960] {
        let p = TrackParams { shear_centre_height: 0.0, mode_count: n, ..TrackParams::default() };
        let t = FlexibleTrack::centred(p.clone(), 1.25).unwrap();
        let mut f = WheelForces::default();
        f[0][0].roll_moment = 2000.0;
        let q = static_deflection(&t, &f).unwrap();
        let th = t.rail_under_wheels(&q, &vec![0.0; q.len()])[0][0].offset.roll;
        let k_theta =
            p.fastening_vertical_stiffness * p.pad_spring_offset.powi(2) / p.sleeper_spacing;
        th_ref = 2000.0 / (2.0 * (p.torsional_stiffness * k_theta).sqrt());
        println!(
            "N = {n:4}: theta0 = {th:.5e} rad, analytic {th_ref:.5e}, ratio {:.4}",
            th / th_ref
        );
        assert!(th > last, "the rotation grows monotonically with the mode count");
        last = th;
    }
    // With 960 modes within 3 % of the continuous-foundation solution.
    assert!((last / th_ref - 1.0).abs() < 0.03);
}

#[test]
fn damped_step_response_settles_to_the_static_deflection() {
    // A wheel load applied suddenly at t = 0 to the damped track, integrated with Zhai's
    // explicit scheme (psi = phi = 1/2, docs/physics.md) at omega_max dt = 1.0 for 0.25 s:
    // the rail deflection under the wheel settles to the conjugate-gradient static solution
    // within 1 %, and the damping forces only dissipate (v' C v >= 0).
    let t = FlexibleTrack::centred(TrackParams::default(), 1.25).unwrap();
    let f = single_load(WHEEL_LOAD, 10_000.0, 0.01);
    let qs = t.static_deflection(&f).unwrap();
    let n = t.dof();
    let zero = vec![0.0; n];
    let m_static = t.rail_under_wheels(&qs, &zero)[0][0].offset;
    let dt = 1.0 / t.max_circular_frequency();
    let (psi, phi) = (0.5, 0.5);
    let (mut q, mut v, mut a, mut a_prev) =
        (zero.clone(), zero.clone(), zero.clone(), zero.clone());
    t.accelerations(&q, &v, &f, &mut a);
    let steps = (0.25 / dt) as usize;
    let mut min_power = f64::INFINITY;
    let mut damp = vec![0.0; n];
    for step in 0..steps {
        let (ps, ph) = if step == 0 { (0.0, 0.0) } else { (psi, phi) };
        for i in 0..n {
            q[i] += v[i] * dt + (0.5 + ps) * a[i] * dt * dt - ps * a_prev[i] * dt * dt;
            v[i] += (1.0 + ph) * a[i] * dt - ph * a_prev[i] * dt;
        }
        std::mem::swap(&mut a, &mut a_prev);
        t.accelerations(&q, &v, &f, &mut a);
        if step % 500 == 0 {
            t.generalized_forces(&zero, &v, None, &mut damp);
            let power = -v.iter().zip(&damp).map(|(v, f)| v * f).sum::<f64>();
            min_power = min_power.min(power);
        }
    }
    let m = t.rail_under_wheels(&q, &v)[0][0].offset;
    println!("after 0.25 s: {m:?}; static {m_static:?}; min v'Cv {min_power:.3e}");
    assert!((m.vertical / m_static.vertical - 1.0).abs() < 0.01);
    assert!((m.lateral / m_static.lateral - 1.0).abs() < 0.01);
    assert!((m.roll / m_static.roll - 1.0).abs() < 0.01);
    assert!(min_power >= 0.0);
}

#[test]
fn track_and_parameters_round_trip_through_serde() {
    let t = FlexibleTrack::new(TrackParams::default(), [[19.0, 19.1], [16.5, 16.6]]).unwrap();
    let json = serde_json::to_string(&t).unwrap();
    let back: FlexibleTrack = serde_json::from_str(&json).unwrap();
    assert_eq!(back.params(), t.params());
    assert_eq!(back.wheel_positions(), t.wheel_positions());
    // An out-of-range value in a file is refused with its name.
    let bad = json.replace("\"sleeper_mass\":251.0", "\"sleeper_mass\":-5.0");
    assert_ne!(bad, json);
    let e = serde_json::from_str::<FlexibleTrack>(&bad).unwrap_err().to_string();
    assert!(e.contains("sleeper_mass"), "{e}");
    // A parameter file may give only the values it changes; unknown names are refused.
    let p: TrackParams = serde_json::from_str("{\"mode_count\": 60}").unwrap();
    assert_eq!(p.mode_count, 60);
    assert_eq!(p.sleeper_count, 59);
    assert!(serde_json::from_str::<TrackParams>("{\"mode_cont\": 60}").is_err());
}
#[test]
fn zhai_scheme_energy_error_is_bounded_without_drift() {
    // Zhai's explicit scheme (psi = phi = 1/2, the step the dynamics uses) on the undamped
    // track at omega_max dt = 1.8, 0.2 s: its velocity is extrapolated, so the energy read from
    // (q, v) carries an O((omega dt)^2) offset (here a few 0.1 %), but it must not drift: the
    // mean relative energy error over the last quarter of the run differs from that over the
    // first quarter by less than 0.05 %, and the error stays below 1 %.
    let t = FlexibleTrack::centred(undamped(), 1.25).unwrap();
    let f = single_load(WHEEL_LOAD, 20_000.0, 0.01);
    let q0 = t.static_deflection(&f).unwrap();
    let n = q0.len();
    let dt = 1.8 / t.max_circular_frequency();
    let (mut q, mut v, mut a, mut a_prev) = (q0.clone(), vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let e0 = t.mechanical_energy(&q, &v);
    let zero = WheelForces::default();
    t.accelerations(&q, &v, &zero, &mut a);
    let steps = (0.2 / dt) as usize;
    let mut errs = Vec::new();
    for step in 0..steps {
        let (ps, ph) = if step == 0 { (0.0, 0.0) } else { (0.5, 0.5) };
        for i in 0..n {
            q[i] += v[i] * dt + (0.5 + ps) * a[i] * dt * dt - ps * a_prev[i] * dt * dt;
            v[i] += (1.0 + ph) * a[i] * dt - ph * a_prev[i] * dt;
        }
        std::mem::swap(&mut a, &mut a_prev);
        t.accelerations(&q, &v, &zero, &mut a);
        if step % 20 == 0 {
            errs.push(t.mechanical_energy(&q, &v) / e0 - 1.0);
        }
    }
    let quarter = errs.len() / 4;
    let mean = |s: &[f64]| s.iter().sum::<f64>() / s.len() as f64;
    let (first, last) = (mean(&errs[..quarter]), mean(&errs[errs.len() - quarter..]));
    let max = errs.iter().fold(0.0f64, |m, e| m.max(e.abs()));
    println!(
        "Zhai, omega dt 1.8: mean dE/E first quarter {first:.3e}, last {last:.3e}, max {max:.3e}"
    );
    assert!((last - first).abs() < 5e-4);
    assert!(max < 1e-2);
}

/// The track's damping rate for the step (`TrackModel::max_damping_rate`, Lanczos) against the
/// largest eigenvalue of the dense M^-1/2 C M^-1/2 (20 modes, 415 DOFs): not below it, and above
/// it by at most 1e-4 relative (the Ritz value's residual after 80 steps is added on purpose;
/// measured 1.1e-5), a step shorter by that fraction; and well inside the Gershgorin bound it replaces (at least a
/// third lower: 120 modes give 4.8e3 against 2.4e4 1/s).
#[test]
fn damping_rate_is_the_largest_eigenvalue_of_the_scaled_damping() {
    let p = TrackParams { mode_count: 20, ..TrackParams::default() };
    let track = FlexibleTrack::centred(p, 1.25).unwrap();
    let n = track.dof();
    let m = track.mass_diagonal().to_vec();
    let zero = vec![0.0; n];
    let mut e = vec![0.0; n];
    let mut col = vec![0.0; n];
    let mut c = nalgebra::DMatrix::<f64>::zeros(n, n);
    let mut gershgorin = vec![0.0f64; n];
    for j in 0..n {
        e[j] = 1.0;
        track.generalized_forces(&zero, &e, None, &mut col);
        e[j] = 0.0;
        for i in 0..n {
            c[(i, j)] = -col[i] / (m[i] * m[j]).sqrt();
            gershgorin[i] += c[(i, j)].abs();
        }
    }
    let sym = 0.5 * (&c + c.transpose());
    let exact = sym.symmetric_eigenvalues().iter().cloned().fold(0.0f64, f64::max);
    let bound = track.max_damping_rate();
    let g = gershgorin.iter().cloned().fold(0.0f64, f64::max);
    println!("damping rate: Lanczos {bound}, dense eigenvalue {exact}, Gershgorin {g} 1/s");
    assert!(bound >= exact * (1.0 - 1e-12) && bound <= exact * (1.0 + 1e-4), "{bound} vs {exact}");
    assert!(bound < g / 1.5, "{bound} vs Gershgorin {g}");
}
