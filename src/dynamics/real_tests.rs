//! System tests of the dynamics on the real contact geometry: S1002 wheels on 60E1 rails
//! (cant 1:40, 1:30, 1:20) through the interpolated `ContactTable`, rigid track.

use super::*;
use crate::geometry::placement::side_sign;
use crate::geometry::{ContactTable, TrackPlacement, WheelsetGeometryModel};
use crate::profile::standard::{rail_60e1, s1002};
use crate::track::route::Route;
use crate::track::RigidTrack;
use crate::vehicle;
use std::sync::Arc;

/// The coupling's default table over y (+-12 mm, 0.1 mm step) with yaw -8 to 8 mrad (the
/// default reaches 12 mrad, for sharper curves than these tests run).
pub(super) fn table(cant_ratio: f64) -> Arc<ContactTable> {
    let m = WheelsetGeometryModel::new(
        s1002(),
        rail_60e1(),
        TrackPlacement::default().with_cant_ratio(cant_ratio),
    )
    .unwrap();
    Arc::new(
        ContactTable::build(&m, (-0.012, 0.012), 241, &[-8e-3, -4e-3, 0.0, 4e-3, 8e-3]).unwrap(),
    )
}

pub(super) fn params(speed_kmh: f64) -> Params {
    let mut p = Params::paper_default().unwrap();
    p.route = Route::short(800.0, 0.100);
    p.solver.speed = speed_kmh / 3.6;
    p
}

fn model(p: &Params, g: &Arc<ContactTable>) -> Model {
    Model::new(p.clone(), Box::new(RigidTrack::new(p.vehicle.half_wheelbase)), g.clone()).unwrap()
}

fn loads(o: &Outputs) -> [f64; 4] {
    [0, 1, 2, 3].map(|k| o.wheels[k].vertical_load)
}

fn qs(
    p: &Params,
    g: &Arc<ContactTable>,
    s: f64,
) -> Result<(quasi_static::Equilibrium, Outputs), String> {
    let m = model(p, g);
    let eq = quasi_static::solve(&m, s, p.solver.speed, &[[0.0; 2]; 2])?;
    let out = quasi_static::outputs(&m, &eq, s, p.solver.speed, &[[0.0; 2]; 2], &[])?;
    Ok((eq, out))
}

const CANTS: [f64; 3] = [40.0, 30.0, 20.0];

/// Static equilibrium on tangent track, for each rail cant: the quasi-static start gives each
/// wheel load W/4 within 0.5 %, and so does the dynamic run from a disturbed start (carbody
/// 3 mm down, leading wheelset moving left at 20 mm/s), averaged over the last 0.5 s of 3 s.
#[test]
fn real_static_equilibrium_on_tangent() {
    for cant in CANTS {
        let g = table(cant);
        let mut p = params(60.0);
        p.route.tangent_in = 500.0;
        let quarter = 0.25 * p.vehicle.total_mass() * p.gravity;
        let mut s = Simulation::new(
            p.clone(),
            Box::new(RigidTrack::new(p.vehicle.half_wheelbase)),
            g.clone(),
        )
        .unwrap();
        for l in loads(s.outputs()) {
            assert!(
                (l - quarter).abs() < 0.005 * quarter,
                "cant 1:{cant}: quasi-static {l} vs {quarter}"
            );
        }
        let mut st = s.state().clone();
        st.q[vehicle::ZC] += 0.003;
        st.v[vehicle::yw(0)] -= 0.02;
        s.set_state(st).unwrap();
        let mut mean = [0.0; 4];
        let n = 50;
        for k in 0..300 {
            s.step(0.01).unwrap();
            if k >= 300 - n {
                for (m, l) in mean.iter_mut().zip(loads(s.outputs())) {
                    *m += l / n as f64;
                }
            }
        }
        println!("cant 1:{cant}: mean loads {mean:?}, quarter {quarter}");
        for m in mean {
            assert!(
                (m - quarter).abs() < 0.005 * quarter,
                "cant 1:{cant}: mean load {m} vs {quarter}"
            );
        }
    }
}

/// Balance speed sqrt(g R h / s) in the circle, each cant. The task's check, left and right
/// loads (wheels 1 + 3 against 2 + 4) equal within 2 % of their mean, is NOT met by the real
/// geometry: the figures are printed (|L - R| / mean = 3.8 % at 1:40, 3.9 % at 1:30, 3.5 % at
/// 1:20). The frame load has no roll moment there (`tests::balance_speed_equal_loads`); the
/// contacts are not at +-s_c / 2. At 1:40 the creep forces hold the leading wheelset 5.1 mm
/// and the trailing 1.4 mm towards the high rail. S1002 on 60E1 at 1:40 has a contact jump at
/// |y| = 0.3 mm (`railwear geometry --y-min -1 --y-max 1`: the rolling-radius difference jumps
/// from 0.05 to 0.53 mm): beyond it the high-rail contact sits on the gauge side of the head
/// (leading: flange root, 23.5 mm in from nominal; trailing: 8.6 mm) and
/// the low-rail ones 6 to 8 mm to the field side, so the contacts' centre lies about 12 mm
/// towards the low rail while the weight acts near the track centre, and the high-rail wheels
/// carry more. With contacts that stay at +-s_c / 2 the check holds
/// (`tests::balance_speed_equal_loads_with_contacts_fixed_on_the_rails`).
/// Asserted: the difference equals the moment balance's (contact shift moment less frame
/// moment, over s_c / 2) within 2 % of the mean load, and the contacts' mean shift is towards
/// the low rail.
#[test]
fn real_balance_speed_loads() {
    for cant in CANTS {
        let g = table(cant);
        let mut p = params(0.0);
        p.solver.speed = p.route.balance_speed(p.gravity);
        let (_, o) = qs(&p, &g, p.route.analysis_position()).unwrap();
        let q = loads(&o);
        let (l, r) = (q[0] + q[2], q[1] + q[3]);
        let b = 0.5 * p.route.contact_distance;
        let shift_moment: f64 = o
            .wheels
            .iter()
            .enumerate()
            .map(|(k, w)| {
                let nominal = side_sign(k % 2) * b;
                (super::tests::wheelset_y(&p, &o, k / 2) + w.contact_arm_y - nominal)
                    * w.vertical_load
            })
            .sum();
        let expect = (shift_moment - super::tests::frame_moment(&p, &o)) / b;
        let mean = 0.5 * (l + r);
        let shifts: Vec<f64> = (0..4)
            .map(|k| o.wheelsets[k / 2].lateral + o.wheels[k].contact_arm_y - side_sign(k % 2) * b)
            .collect();
        println!(
            "cant 1:{cant}: balance speed {:.2} m/s: left {l:.0} N, right {r:.0} N, |L - R| / mean = {:.4} (the task's limit 0.02); moment balance expects {expect:.0} N; contacts' shifts from +-s_c/2 {:.1?} mm",
            p.solver.speed,
            (l - r).abs() / mean,
            shifts.iter().map(|d| d * 1e3).collect::<Vec<_>>()
        );
        assert!(shifts.iter().sum::<f64>() > 0.0, "cant 1:{cant}: contacts' shifts {shifts:?}");
        assert!(
            ((l - r) - expect).abs() < 0.02 * mean,
            "cant 1:{cant}: left {l} vs right {r}, expected difference {expect}"
        );
    }
}

/// The balance-speed check on the paper's own pair, LM on CHN60 at 1:40 with its placement
/// (gauge point 16 mm, back-to-back 1353 mm, tread datums 1493 mm apart). Printed: |L - R| /
/// mean and the contacts' shifts from +-s_c / 2 (`cargo test --release --lib
/// real_balance_speed_lm_chn60 -- --nocapture`). Asserted as for S1002 on 60E1: the difference
/// equals the moment balance's within 2 % of the mean load.
#[test]
fn real_balance_speed_lm_chn60() {
    use crate::profile::chinese::{lm, rail_chn60};
    let placement =
        TrackPlacement { gauge_depth: 0.016, back_to_back: 1.353, ..Default::default() };
    let m = WheelsetGeometryModel::new(lm(), rail_chn60(), placement).unwrap();
    let g = Arc::new(
        ContactTable::build(&m, (-0.012, 0.012), 241, &[-8e-3, -4e-3, 0.0, 4e-3, 8e-3]).unwrap(),
    );
    let mut p = params(0.0);
    p.route.contact_distance = 2.0 * placement.datum_offset();
    p.solver.speed = p.route.balance_speed(p.gravity);
    let (_, o) = qs(&p, &g, p.route.analysis_position()).unwrap();
    let q = loads(&o);
    let (l, r) = (q[0] + q[2], q[1] + q[3]);
    let b = 0.5 * p.route.contact_distance;
    let shifts: Vec<f64> = (0..4)
        .map(|k| o.wheelsets[k / 2].lateral + o.wheels[k].contact_arm_y - side_sign(k % 2) * b)
        .collect();
    let shift_moment: f64 = (0..4).map(|k| shifts[k] * o.wheels[k].vertical_load).sum();
    let expect = (shift_moment - super::tests::frame_moment(&p, &o)) / b;
    let mean = 0.5 * (l + r);
    println!(
        "LM/CHN60 1:40: balance speed {:.2} m/s: left {l:.0} N, right {r:.0} N, |L - R| / mean = {:.4}; wheelsets' lateral {:.2} / {:.2} mm; trailing |L - R| / mean = {:.4}; moment balance expects {expect:.0} N; contacts' shifts from +-s_c/2 {:.1?} mm",
        p.solver.speed,
        (l - r).abs() / mean,
        o.wheelsets[0].lateral * 1e3,
        o.wheelsets[1].lateral * 1e3,
        (q[2] - q[3]).abs() / (0.5 * (q[2] + q[3])),
        shifts.iter().map(|d| d * 1e3).collect::<Vec<_>>()
    );
    assert!(((l - r) - expect).abs() < 0.02 * mean, "left {l} vs right {r}, expected {expect}");
}

/// The paper's Table 1 (R = 800 m, h_t = 100 mm, cant 1:40): the quasi-static wheel loads at
/// 80, 100 and 120 km/h within 2.5 kN (4.5 % of the static load) of the paper's normal loads.
/// The paper's profiles (LM on CHN60) and suspension data are not public; the half carbody's
/// mass is set from its mean static load and nothing else is fitted (`resources/parameters`).
/// At 80 km/h, just below the balance speed, the paper's left and right sums are equal
/// (112.1 kN) while each wheelset has 2 kN more on one side, of opposite signs: the track's
/// lateral forces on the two wheelsets are opposite and roll them opposite ways.
#[test]
fn quasi_static_loads_match_the_papers_table_1() {
    // Jin et al. (2009), Table 1, normal load (kN), wheels 1-4, at 80, 100, 120 km/h.
    const PAPER: [(f64, [f64; 4]); 3] = [
        (80.0, [55.2, 57.2, 56.9, 54.9]),
        (100.0, [60.4, 52.0, 63.4, 49.0]),
        (120.0, [66.8, 45.8, 70.7, 41.9]),
    ];
    let g = table(40.0);
    for (kmh, paper) in PAPER {
        let p = params(kmh);
        let (_, o) = qs(&p, &g, p.route.analysis_position()).unwrap();
        let q = loads(&o);
        println!("{kmh} km/h: loads {:.2?} kN, paper {paper:?}", q.map(|x| x * 1e-3));
        for k in 0..4 {
            assert!(
                (q[k] - 1e3 * paper[k]).abs() < 2.5e3,
                "{kmh} km/h wheel {}: {} N vs the paper's {} kN",
                k + 1,
                q[k],
                paper[k]
            );
        }
    }
}

/// A wheelset that loses both contacts at the flange (lifted 10 mm while 6.3 mm towards the
/// high rail, on the flange of S1002 on 60E1) fails with the reason naming the known limit of
/// hard two-point flange contact; lifted on the treads (centred), without it.
#[test]
fn a_wheelset_lost_at_the_flange_names_the_limit() {
    let g = table(40.0);
    let p = params(80.0);
    let mut s =
        Simulation::new(p.clone(), Box::new(RigidTrack::new(p.vehicle.half_wheelbase)), g).unwrap();
    for (y, hint) in [(0.0, false), (-6.3e-3, true)] {
        let mut st = s.state().clone();
        st.q[vehicle::zw(0)] = -0.01;
        st.q[vehicle::yw(0)] = y;
        let e = s.set_state(st).unwrap_err();
        assert!(e.contains("wheelset 1 lost contact"), "{e}");
        assert_eq!(e.contains("at the flange") && e.contains("README"), hint, "y {y}: {e}");
    }
}

/// Contact and frame roll moments at an equilibrium, averaged over the solver's lateral
/// window where it used one (the forces it balanced), else at the point.
fn window_moments(p: &Params, g: &Arc<ContactTable>, eq: &quasi_static::Equilibrium) -> (f64, f64) {
    let m = model(p, g);
    let s = p.route.analysis_position();
    let x = nalgebra::DVector::from_row_slice(&eq.q);
    let pts = |i: usize| {
        if eq.averaged_over > 0.0 {
            quasi_static::window_points(&m, &x, i)
        } else {
            vec![(eq.q[vehicle::yw(i)], 1.0)]
        }
    };
    let (mut mc, mut mf) = (0.0, 0.0);
    for (y0, w0) in pts(0) {
        for &(y1, w1) in &pts(1) {
            let mut q = eq.q;
            q[vehicle::yw(0)] = y0;
            q[vehicle::yw(1)] = y1;
            let mut acc = vec![0.0; vehicle::NDOF];
            let o =
                m.evaluate(0.0, s, p.solver.speed, &q, &eq.v, &[[0.0; 2]; 2], &mut acc).unwrap();
            mc += w0 * w1 * super::tests::contact_moment(p, &o);
            mf += w0 * w1 * super::tests::frame_moment(p, &o);
        }
    }
    (mc, mf)
}

/// Quasi-static curving at 80 and 120 km/h for each cant (1:20 needs the solver's fallback:
/// the table's contact point jumps near the flange root where the leading wheelset sits): the
/// solution exists and satisfies the whole vehicle's roll-moment balance about the track centre
/// at rail level (contact moment + frame moment = 0) within 1 % of the frame moment at 120 km/h
/// (an equilibrium check independent of the solver's residual; for 1:20 the moments of the
/// forces averaged over the solver's window, `Equilibrium::averaged_over`), and the load difference grows
/// with speed (the paper's trend).
#[test]
fn real_quasi_static_all_cants() {
    for cant in CANTS {
        let g = table(cant);
        let mut diff = Vec::new();
        for kmh in [80.0, 120.0] {
            let p = params(kmh);
            let (eq, o) = qs(&p, &g, p.route.analysis_position())
                .unwrap_or_else(|e| panic!("cant 1:{cant}, {kmh} km/h: {e}"));
            let q = loads(&o);
            diff.push((q[0] + q[2]) - (q[1] + q[3]));
            println!(
                "cant 1:{cant}, {kmh} km/h: iterations {}, y {:.3e} {:.3e} m, attack {:.3e} {:.3e} rad, loads {q:.0?}",
                eq.iterations,
                eq.q[vehicle::yw(0)],
                eq.q[vehicle::yw(1)],
                eq.q[vehicle::ww(0)],
                eq.q[vehicle::ww(1)]
            );
            if kmh == 120.0 {
                let (mc, mf) = window_moments(&p, &g, &eq);
                assert!(
                    (mc + mf).abs() < 0.01 * mf.abs(),
                    "cant 1:{cant}: contact {mc} vs frame {mf}"
                );
            }
        }
        assert!(diff[1] > diff[0], "cant 1:{cant}: load difference {diff:?}");
    }
}

/// The dynamic solution, from the tangent through the transition (30 m) into a long circle
/// (700 m), at 120 km/h, settles to the quasi-static solver's wheelset lateral displacements
/// within 0.1 mm (the table's step, within which the table locates a contact jump) and attack
/// angles within 0.1 mrad, and its wheel loads (mean over the last 0.5 s) to the quasi-static
/// ones within 1 % of the static load; for cant 1:40 and 1:20.
#[test]
fn real_dynamic_settles_to_quasi_static() {
    for cant in [40.0, 20.0] {
        let g = table(cant);
        let mut p = params(120.0);
        p.route.circle = 700.0;
        let (eq, oq) = qs(&p, &g, p.route.analysis_position()).unwrap();
        let mut s = Simulation::new(
            p.clone(),
            Box::new(RigidTrack::new(p.vehicle.half_wheelbase)),
            g.clone(),
        )
        .unwrap();
        let t_end = (p.route.analysis_position() - p.solver.start_position) / p.solver.speed;
        let dt = 0.01;
        let n = (t_end / dt) as usize;
        let avg = 50;
        let mut mean = [0.0; 4];
        let mut ys = [0.0; 2];
        let mut att = [0.0; 2];
        for k in 0..n {
            s.step(dt).unwrap();
            if k >= n - avg {
                let o = s.outputs();
                for (m, l) in mean.iter_mut().zip(loads(o)) {
                    *m += l / avg as f64;
                }
                for i in 0..2 {
                    ys[i] += o.wheelsets[i].lateral / avg as f64;
                    att[i] += o.wheelsets[i].attack_angle / avg as f64;
                }
            }
        }
        println!("cant 1:{cant}: dynamic y {ys:?} attack {att:?} loads {mean:.0?}");
        println!(
            "cant 1:{cant}: quasi-static y {:?} attack {:?} loads {:.0?}",
            [eq.q[vehicle::yw(0)], eq.q[vehicle::yw(1)]],
            [-eq.q[vehicle::ww(0)], -eq.q[vehicle::ww(1)]],
            loads(&oq)
        );
        for i in 0..2 {
            let (yq, aq) = (eq.q[vehicle::yw(i)], -eq.q[vehicle::ww(i)]);
            assert!((ys[i] - yq).abs() < 1e-4, "cant 1:{cant} wheelset {i}: y {} vs {yq}", ys[i]);
            assert!(
                (att[i] - aq).abs() < 1e-4,
                "cant 1:{cant} wheelset {i}: attack {} vs {aq}",
                att[i]
            );
        }
        for (l, lq) in mean.iter().zip(loads(&oq)) {
            assert!(
                (l - lq).abs() < 0.01 * p.static_wheel_load(),
                "cant 1:{cant}: load {l} vs {lq}"
            );
        }
    }
}

/// A run on the flexible track (120 modes) with the real geometry, from the joint equilibrium
/// and disturbed (leading wheelset moving right at 50 mm/s, carbody 3 mm down): the internal
/// step and the wheel outputs every 1 ms over 0.15 s.
fn disturbed_flexible_run(p: &Params, g: &Arc<ContactTable>) -> (f64, Vec<[WheelOutput; 4]>) {
    disturbed_run_with_modes(p, g, crate::track::TrackParams::default().mode_count)
}

/// The flexible track `tp` at the joint equilibrium in the circle, disturbed: wheelset 1 pushed
/// laterally at 0.05 m/s, the carbody lifted 3 mm (the start of the disturbed runs).
pub(super) fn disturbed_simulation(
    p: &Params,
    g: &Arc<ContactTable>,
    tp: crate::track::TrackParams,
) -> Simulation {
    let track = crate::track::FlexibleTrack::centred(tp, p.vehicle.half_wheelbase).unwrap();
    let mut s = Simulation::new(p.clone(), Box::new(track), g.clone()).unwrap();
    let mut st = s.state().clone();
    st.v[vehicle::yw(0)] += 0.05;
    st.q[vehicle::ZC] += 0.003;
    s.set_state(st).unwrap();
    s
}

/// [`disturbed_flexible_run`] with `modes` rail modes per bending and torsion direction.
fn disturbed_run_with_modes(
    p: &Params,
    g: &Arc<ContactTable>,
    modes: usize,
) -> (f64, Vec<[WheelOutput; 4]>) {
    let tp = crate::track::TrackParams { mode_count: modes, ..Default::default() };
    let mut s = disturbed_simulation(p, g, tp);
    let h = s.internal_step().unwrap();
    let mut out = Vec::new();
    for _ in 0..150 {
        s.step(1e-3).unwrap();
        out.push(s.outputs().wheels);
    }
    (h, out)
}

/// The implicit creep update against the explicit small-step solution, on the flexible track
/// (120 modes) with the real geometry (cant 1:40) at 120 km/h, starting in the circle in the
/// joint equilibrium and disturbed (`disturbed_flexible_run`): over 0.15 s, sampled every
/// 1 ms, the wheel loads agree within 1 % of the static load and the longitudinal and lateral
/// creep forces within 1 % of the reference's largest creep force. The implicit run's internal
/// step is printed beside the explicit one's: it must be at least 1.5 times as long (measured
/// with safety 0.4 and the former damped limit: 1.91, 2.10e-5 s against 1.10e-5 s; it is then
/// limited by the track's own highest frequency, not by the rail head's creep damping).
#[test]
fn implicit_creep_matches_explicit_small_step() {
    let g = table(40.0);
    let mut p = params(120.0);
    p.solver.start_position = p.route.analysis_position();
    let run = |implicit: f64| {
        let mut p = p.clone();
        p.solver.implicit_creep = implicit;
        disturbed_flexible_run(&p, &g)
    };
    let (h_ref, reference) = run(0.0);
    let (h_imp, implicit) = run(1.0);
    let q0 = p.static_wheel_load();
    let (dq, df, f_max) = largest_force_differences(&reference, &implicit);
    println!("internal step: explicit {h_ref:e} s, implicit {h_imp:e} s; largest load difference {:.4} of the static load, creep force difference {:.4} of {f_max:.0} N", dq / q0, df / f_max);
    assert!(h_imp > 1.5 * h_ref, "implicit step {h_imp} vs explicit {h_ref}");
    assert!(dq < 0.01 * q0, "load difference {dq} N");
    assert!(df < 0.01 * f_max, "creep force difference {df} N of {f_max} N");
}

/// The default internal step (safety 0.8 of Zhai's limit, with the track's damping rate from
/// Lanczos) against the small-step solution (safety 0.2, a quarter of the step), on the
/// flexible track (120 modes) with the real geometry (cant 1:40) at 120 km/h, from the joint
/// equilibrium in the circle, disturbed (`disturbed_flexible_run`): over 0.15 s, sampled every
/// 1 ms, the wheel loads agree within 1 % of the static load and the longitudinal and lateral
/// creep forces within 1 % of the reference's largest creep force (measured 0.03 % and
/// 0.07 %; steps 3.6e-5 s and 9.1e-6 s).
#[test]
fn default_step_matches_small_step_on_the_flexible_track() {
    let g = table(40.0);
    let mut p = params(120.0);
    p.solver.start_position = p.route.analysis_position();
    let mut small = p.clone();
    small.solver.step_safety = 0.2;
    let (h_ref, reference) = disturbed_flexible_run(&small, &g);
    let (h_def, default) = disturbed_flexible_run(&p, &g);
    let q0 = p.static_wheel_load();
    let (dq, df, f_max) = largest_force_differences(&reference, &default);
    println!("internal step: small {h_ref:e} s, default {h_def:e} s; largest load difference {:.5} of the static load, creep force difference {:.5} of {f_max:.0} N", dq / q0, df / f_max);
    assert!(dq < 0.01 * q0, "load difference {dq} N");
    assert!(df < 0.01 * f_max, "creep force difference {df} N of {f_max} N");
}

/// Convergence in the rail modes: doubling them (120 -> 240 per direction) changes the wheel
/// loads by less than 1 % of the static load, on the flexible track with the real geometry
/// (cant 1:40) at 120 km/h from the joint equilibrium in the circle, disturbed
/// (`disturbed_flexible_run`: 0.15 s sampled every 1 ms). The creep forces are printed beside.
/// (Measured 0.08 % and 0.21 % of the largest creep force; the internal step follows the top
/// rail mode, 3.6e-5 s with 120 modes and 1.0e-5 s with 240.)
#[test]
fn doubling_the_rail_modes_changes_loads_less_than_1_percent() {
    let g = table(40.0);
    let mut p = params(120.0);
    p.solver.start_position = p.route.analysis_position();
    let (h120, m120) = disturbed_run_with_modes(&p, &g, 120);
    let (h240, m240) = disturbed_run_with_modes(&p, &g, 240);
    let q0 = p.static_wheel_load();
    let (dq, df, f_max) = largest_force_differences(&m240, &m120);
    println!("internal step: 120 modes {h120:e} s, 240 modes {h240:e} s; largest load difference {:.5} of the static load, creep force difference {:.5} of {f_max:.0} N", dq / q0, df / f_max);
    assert!(h240 < h120, "the step must follow the top mode: {h240} vs {h120}");
    assert!(dq < 0.01 * q0, "load difference {dq} N");
}

/// The sign of the attack angle (the output's convention: positive with the wheelset's front
/// towards the high rail): in a bogie curving on R = 800 m at 80, 100 and 120 km/h (100 mm,
/// 1:40), the leading wheelset is under-radial (front towards the high rail, angle > 0) and the
/// trailing one over-radial (< 0), as the paper's Table 1 (+0.085..+0.028 and -0.020..-0.087
/// deg) and the classical bogie curving analysis (the leading wheelset's flange leads towards the
/// outer rail) have it. Also the paper's trends with speed: the leading wheelset's angle
/// falls and the trailing one's grows in size. The quasi-static equilibrium at the middle of
/// the circle (measured: +0.118, +0.101, +0.079 deg and -0.016, -0.033, -0.056 deg).
#[test]
fn attack_angles_have_the_papers_signs_and_trends() {
    let g = table(40.0);
    let mut angles = Vec::new();
    for kmh in [80.0, 100.0, 120.0] {
        let p = params(kmh);
        let (_, o) = qs(&p, &g, p.route.analysis_position()).unwrap();
        let (lead, trail) = (o.wheelsets[0].attack_angle, o.wheelsets[1].attack_angle);
        println!(
            "{kmh} km/h: attack angles {:.4} deg, {:.4} deg",
            lead.to_degrees(),
            trail.to_degrees()
        );
        assert!(lead > 0.0 && trail < 0.0, "{kmh} km/h: leading {lead} rad, trailing {trail} rad");
        angles.push((lead, trail));
    }
    for w in angles.windows(2) {
        assert!(w[1].0 < w[0].0 && w[1].1 < w[0].1, "trends with speed: {angles:?}");
    }
}

/// A pose outside the contact table is refused, not clamped to the table's edge: wheelset 1
/// (or 2) yawed beyond the table's 8 mrad, or displaced beyond its 12 mm relative to the rails,
/// makes the evaluation fail naming the wheelset and the quantity; just inside (7.9 mrad,
/// 11.9 mm) it evaluates. The wheelsets are pressed 50 um into the rails so that they touch.
#[test]
fn poses_outside_the_contact_table_are_refused() {
    let g = table(40.0);
    let p = params(100.0);
    let m = model(&p, &g);
    let n = vehicle::NDOF + m.track.dof();
    let eval = |wheelset: usize, lateral: f64, yaw: f64| {
        let mut q = vec![0.0; n];
        for i in 0..2 {
            q[vehicle::zw(i)] = 50e-6;
        }
        q[vehicle::yw(wheelset)] = lateral;
        q[vehicle::ww(wheelset)] = yaw;
        m.vehicle_acc(0.0, p.solver.speed, &q, &vec![0.0; n], &[[0.0; 2]; 2])
    };
    for i in 0..2 {
        eval(i, 0.0, 7.9e-3).unwrap();
        eval(i, -11.9e-3, 0.0).unwrap();
        for (lateral, yaw, what) in [
            (0.0, 8.1e-3, "yaw 8.1000 mrad"),
            (0.0, -9e-3, "yaw -9.0000 mrad"),
            (12.1e-3, 0.0, "lateral displacement 12.1000 mm"),
            (-13e-3, 0.0, "lateral displacement -13.0000 mm"),
        ] {
            let e = eval(i, lateral, yaw).unwrap_err();
            assert!(
                e.contains(&format!("wheelset {}", i + 1))
                    && e.contains(what)
                    && e.contains("outside"),
                "{e}"
            );
        }
    }
}

/// Hard two-point flange contact in a sharp curve (a case of the random sweep that failed
/// before: R = 218 m, h = 32 mm, cant 1:30, friction 0.56, 39 km/h, rigid track): the leading
/// wheelset runs on its flank beside the root. With the table alone its root contact vanished
/// under load (the rigid touching pose climbs the flank, where the root's minimum of the gap
/// is gone) and the wheelset was thrown off ("lost contact"); the table with the search at the
/// actual roll near the flank runs the route. In the circle, averaged over 2 s ending 3 m
/// before its end, the rail forces balance the frame loads (centrifugal and the cant's share
/// of gravity) within 1 % laterally and 0.5 % vertically, and the whole vehicle's roll moment
/// about the track centre within 1 % of the frame load's: a quasi-static check independent of
/// the contact model. The flank carries over 20 kN there.
/// Runs `p` on a rigid track with the geometry `g` in steps of 10 ms until 10 m past the
/// circle's end; returns the outputs of the last 2 V metres before 3 m ahead of the circle's
/// end (the circle's steady part), or the failure.
fn sharp_curve_run(
    p: &Params,
    g: Arc<dyn crate::geometry::ContactGeometry>,
) -> Result<Vec<Outputs>, String> {
    let mut s = Simulation::new(p.clone(), Box::new(RigidTrack::new(p.vehicle.half_wheelbase)), g)?;
    let circle_end = p.route.tangent_in + p.route.transition_in + p.route.circle;
    let mut kept = vec![];
    while s.outputs().s < circle_end + 10.0 {
        s.step(0.01)?;
        let o = s.outputs();
        if o.s > circle_end - 3.0 - 2.0 * p.solver.speed && o.s < circle_end - 3.0 {
            kept.push(o.clone());
        }
    }
    Ok(kept)
}

/// The table with the direct search at the actual roll (what the FMU runs on), for S1002 on
/// 60E1 at the cant 1:N (N = 0: upright rails), with the yaw range of the coupling's table.
fn table_with_search(
    cant_ratio: f64,
) -> (Arc<ContactTable>, Arc<crate::geometry::TableWithSearch>) {
    let m = WheelsetGeometryModel::new(
        s1002(),
        rail_60e1(),
        TrackPlacement::default().with_cant_ratio(cant_ratio),
    )
    .unwrap();
    let t = Arc::new(
        ContactTable::build(
            &m,
            (-0.012, 0.012),
            241,
            &[-12e-3, -8e-3, -4e-3, 0.0, 4e-3, 8e-3, 12e-3],
        )
        .unwrap(),
    );
    (t.clone(), Arc::new(crate::geometry::TableWithSearch::new(t, Arc::new(m))))
}

/// The circle's balance of a sharp-curve run's mean outputs `outs`: the rail forces against
/// the frame loads (lateral within 1 %, vertical within 0.5 %) and the whole vehicle's roll
/// moments (within 1 %). Returns the leading outer wheel's mean flank load.
fn assert_circle_balance(p: &Params, outs: &[Outputs]) -> f64 {
    let n = outs.len() as f64;
    let mean = |f: &dyn Fn(&Outputs) -> f64| outs.iter().map(f).sum::<f64>() / n;
    let tp = p.route.at(p.route.analysis_position());
    let (ay, az) =
        crate::vehicle::frame_acceleration(p.gravity, p.solver.speed, tp.curvature, tp.cant);
    let masses = p.vehicle.body_masses();
    let (fy, fz) = (masses.iter().sum::<f64>() * ay, masses.iter().sum::<f64>() * az);
    let lat = mean(&|o: &Outputs| o.wheels.iter().map(|w| w.lateral_force).sum());
    let vert = mean(&|o: &Outputs| o.wheels.iter().map(|w| w.vertical_load).sum());
    let flank = mean(&|o: &Outputs| o.wheels[0].flange_normal_load);
    println!("circle: rail forces lateral {lat:.0} N vertical {vert:.0} N, frame loads {fy:.0} {fz:.0} N; flank load {flank:.0} N; y {:.2} mm", mean(&|o: &Outputs| o.wheelsets[0].lateral) * 1e3);
    assert!((lat - fy).abs() < 0.01 * fy.abs(), "lateral {lat} vs {fy}");
    assert!((vert - fz).abs() < 0.005 * fz.abs(), "vertical {vert} vs {fz}");
    let (mc, mf) = (
        mean(&|o: &Outputs| super::tests::contact_moment(p, o)),
        mean(&|o: &Outputs| super::tests::frame_moment(p, o)),
    );
    println!("roll moments: contact {mc:.0} frame {mf:.0} N m");
    assert!((mc + mf).abs() < 0.01 * mf.abs(), "contact {mc} vs frame {mf}");
    flank
}

/// The paper's parameters on a sharp curve: radius r (m), super-elevation h (m), transitions
/// of length l (m) between `tangent_in` and `tangent_out`, circle of length c, at the speed v
/// with the friction mu.
#[allow(clippy::too_many_arguments)]
fn sharp_case(r: f64, h: f64, l: f64, c: f64, tangents: (f64, f64), v: f64, mu: f64) -> Params {
    let mut p = Params::paper_default().unwrap();
    p.route = Route {
        tangent_in: tangents.0,
        transition_in: l,
        circle: c,
        transition_out: l,
        tangent_out: tangents.1,
        radius: r,
        superelevation: h,
        contact_distance: 1.5,
    };
    p.solver.speed = v;
    p.contact.friction = mu;
    p
}

#[test]
fn hard_flange_contact_in_a_sharp_curve_runs_through() {
    let (t, hybrid) = table_with_search(30.0);
    let mut p = sharp_case(218.0, 0.032, 40.0, 70.0, (5.0, 5.0), 10.9, 0.56);
    p.contact.normal_damping = 0.0;
    let e = sharp_curve_run(&p, t).unwrap_err();
    assert!(e.contains("lost contact"), "{e}");
    let outs = sharp_curve_run(&p, hybrid).unwrap();
    let flank = assert_circle_balance(&p, &outs);
    assert!(flank > 20e3, "flank load {flank} N");
}

/// Hunt and Crossley's contact damping in hard two-point flange contact: a random case of the
/// sharp-curve sweep (R = 126 m, upright rails, 54 mm super-elevation, friction 0.34, 47 km/h,
/// 87 m transitions) loses contact in the entry transition with the elastic contact of eq. (1)
/// (its loads swing between flange root and flank), and with 1 s/m (restitution 0.9 at
/// 0.1 m/s) it runs through: in the circle the leading outer wheel's load is steady (standard
/// deviation 0.14 kN measured, bound 2 kN) and the circle's force and moment balances hold.
#[test]
fn contact_damping_steadies_hard_flange_contact() {
    let (_, hybrid) = table_with_search(0.0);
    let mut p = sharp_case(125.77, 0.0542, 87.48, 60.0, (20.0, 5.0), 13.11, 0.338);
    p.contact.normal_damping = 0.0;
    let e = sharp_curve_run(&p, hybrid.clone()).unwrap_err();
    assert!(e.contains("lost contact"), "{e}");
    p.set("contact.normal_damping", 1.0).unwrap();
    let outs = sharp_curve_run(&p, hybrid).unwrap();
    let q: Vec<f64> = outs.iter().map(|o| o.wheels[0].vertical_load).collect();
    let mean = q.iter().sum::<f64>() / q.len() as f64;
    let sd = (q.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / q.len() as f64).sqrt();
    println!(
        "leading outer wheel: load {:.1} kN, standard deviation {:.2} kN",
        mean / 1e3,
        sd / 1e3
    );
    assert!(sd < 2e3, "load swings: standard deviation {sd} N about {mean} N");
    assert_circle_balance(&p, &outs);
}
