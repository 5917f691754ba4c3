//! The flange region: the vertical support the dynamics' Hertz springs see stays continuous
//! across the jump from the flange root to the flange (table and direct search), and the
//! helpers that form it (also used by `hybrid_tests`).

use super::tests::standard_model;
use super::*;

/// The normal approach the dynamics forms from a geometry for a wheelset at height `z` and roll
/// `phi` (eq. 1's argument, as `dynamics::system` computes it), for each of a wheel's contacts
/// with the contact angle: 0 for the primary contact at the rigid touching pose.
pub(crate) fn approaches(g: &WheelsetGeometry, z: f64, phi: f64, side: usize) -> Vec<(f64, f64)> {
    let sign = super::placement::side_sign(side);
    let droll = phi - g.roll;
    g.wheels[side]
        .valid()
        .iter()
        .map(|p| {
            let (ay, az) = p.arm(side, 0.75, g.roll);
            let dz = (z - g.height) + ay * droll;
            let (sd, cd) = p.contact_angle.sin_cos();
            (dz * cd + sign * sd * (-az * droll) - p.separation, p.contact_angle)
        })
        .collect()
}

/// The vertical support of a wheel held at (z, phi): the sum over its contacts of
/// approach^1.5 cos delta, the Hertz law's vertical component up to its coefficient.
pub(crate) fn vertical_support(g: &WheelsetGeometry, z: f64, phi: f64, side: usize) -> f64 {
    approaches(g, z, phi, side).iter().map(|&(a, delta)| a.max(0.0).powf(1.5) * delta.cos()).sum()
}

/// The largest step between neighbours of `values` relative to their largest value, and the
/// index before it; NaN when no value is positive.
pub(crate) fn largest_relative_step(values: &[f64]) -> (f64, usize) {
    let top = values.iter().cloned().fold(0.0, f64::max);
    if top <= 0.0 {
        return (f64::NAN, 0);
    }
    values
        .windows(2)
        .enumerate()
        .map(|(j, s)| ((s[1] - s[0]).abs() / top, j))
        .fold((0.0, 0), |a, b| if b.0 > a.0 { b } else { a })
}

/// The largest of [`approaches`]: 0 at the rigid touching pose of the direct search.
fn largest_approach(g: &WheelsetGeometry, z: f64, phi: f64, side: usize) -> f64 {
    approaches(g, z, phi, side).iter().map(|a| a.0).fold(f64::NEG_INFINITY, f64::max)
}

/// Two-point contact at the jump from the flange root to the flange (S1002 on 60E1 near
/// y = -6.3 mm, contact angle 0.53 -> 1.22 rad): where the table's primary contact of the
/// flange-side wheel switches (found by scanning y at 1 um), a wheelset held at one pose
/// (the table's resting pose there, pressed 60 um down, a typical Hertz approach) and moved
/// across the switch by +-10 um in 0.05 um steps must see the vertical support of that wheel
/// (sum over its contacts of approach^1.5 cos delta, the Hertz law's vertical component up to
/// its constant) change continuously: no step above 2 % of its largest value, at yaw 0 and
/// -6 mrad (between the table's yaws), with the 0.1 mm default step. Before the two-point
/// carry-over the contact switched at once from root to flange and the support fell to about a
/// tenth (in a dynamic run at R = 300 m: 60 kN to 6 kN in one step, then an impact that lifted
/// the wheelset off both rails).
#[test]
fn vertical_support_is_continuous_across_the_flange_jump() {
    let m = standard_model(40.0);
    let t = ContactTable::build(&m, (-8e-3, -4e-3), 41, &[-8e-3, -4e-3, 0.0]).unwrap();
    let at =
        |y: f64, psi: f64| t.evaluate(&WheelsetPose { lateral: y, yaw: psi, ..Default::default() });
    for psi in [0.0, -6e-3] {
        let on_flange = |y: f64| at(y, psi).wheels[LEFT].points[0].contact_angle > 1.0;
        let k = (0..600)
            .find(|&k| {
                on_flange(-6.6e-3 + k as f64 * 1e-6) && !on_flange(-6.6e-3 + (k + 1) as f64 * 1e-6)
            })
            .expect("a switch from the flange");
        let ys = -6.6e-3 + k as f64 * 1e-6;
        let g0 = at(ys, psi);
        let (z, phi) = (g0.height + 60e-6, g0.roll);
        let support: Vec<f64> = (0..=400)
            .map(|j| {
                let g = at(ys - 10e-6 + j as f64 * 0.05e-6, psi);
                approaches(&g, z, phi, LEFT)
                    .iter()
                    .map(|&(a, delta)| a.max(0.0).powf(1.5) * delta.cos())
                    .sum()
            })
            .collect();
        let top = support.iter().cloned().fold(0.0, f64::max);
        let step = support.windows(2).map(|w| (w[1] - w[0]).abs()).fold(0.0, f64::max);
        println!(
            "psi {psi}: switch at y = {:.3} mm; largest step {:.2} % of the largest support",
            ys * 1e3,
            100.0 * step / top
        );
        assert!(top > 0.0 && step < 0.02 * top, "psi {psi}: support step {step} against {top}");
    }
}

/// The flange-side wheel pressed hard into the two-point contact at the flange root (S1002 on
/// 60E1): a wheelset held at the table's pose pressed 0.25 mm down (the root and the flange
/// then both carry load, as in a dynamic run at R = 308 m where the root carried 40 kN beside
/// the flange) and moved in y by 0.1 um steps must see the vertical support of that wheel (sum
/// over its contacts of approach^1.5 cos delta) change continuously, in windows of 20 um
/// (a new held pose each) over -7.5 to -4.5 mm: no step above 2 % of the window's largest
/// value, for cant 1:30 and 1:40, at a table yaw (0) and between yaws (5.6 mrad). Before, two
/// things stepped by 20 to 85 %: a secondary contact one node lacked appeared at mid-interval,
/// and at the last node on the flange branch before the jump to the root (near y = -6.3 mm,
/// which holds the flange contact only, the root being no local minimum of the gap there) the
/// root carried over by the jump interval vanished. In that run the step was an impact that
/// lifted the wheelset off both rails.
#[test]
fn vertical_support_is_continuous_over_the_flange_region() {
    for cant in [30.0, 40.0] {
        let m = standard_model(cant);
        let t =
            ContactTable::build(&m, (-8e-3, -4e-3), 41, &[-8e-3, -4e-3, 0.0, 4e-3, 8e-3]).unwrap();
        let at = |y: f64, psi: f64| {
            t.evaluate(&WheelsetPose { lateral: y, yaw: psi, ..Default::default() })
        };
        for psi in [0.0, 5.6e-3] {
            let mut worst = (0.0f64, 0.0);
            for w in 0..150 {
                let y0 = -7.5e-3 + w as f64 * 20e-6;
                let g0 = at(y0 + 10e-6, psi);
                let (z, phi) = (g0.height + 0.25e-3, g0.roll);
                let support: Vec<f64> = (0..=200)
                    .map(|j| vertical_support(&at(y0 + j as f64 * 0.1e-6, psi), z, phi, LEFT))
                    .collect();
                let (step, at_j) = largest_relative_step(&support);
                assert!(step.is_finite(), "cant 1:{cant}, psi {psi}: no support near y = {y0}");
                if step > worst.0 {
                    worst = (step, y0 + at_j as f64 * 0.1e-6);
                }
            }
            println!("cant 1:{cant}, psi {psi}: largest step {:.2} % of the window's largest support, at y = {:.4} mm", 100.0 * worst.0, worst.1 * 1e3);
            assert!(
                worst.0 < 0.02,
                "cant 1:{cant}, psi {psi}: support step {:.3} at y = {}",
                worst.0,
                worst.1
            );
        }
    }
}

/// A pose from the coupled run at cant 1:20 (reduced case, s = 78.75 m) where the coarse scan
/// of the yawed wheelset once found no candidate on the left wheel ("not above its rail"): the
/// search must find both wheels' contacts, as at the same lateral position without yaw.
#[test]
fn yawed_pose_near_the_root_contact_at_cant_1_in_20_is_found() {
    let m = standard_model(20.0);
    for yaw in [0.0, 3.3213623989192064e-4] {
        let pose = WheelsetPose { lateral: -4.035635471077966e-3, yaw, ..Default::default() };
        let g = m.search(&pose).unwrap_or_else(|e| panic!("yaw {yaw}: {e}"));
        assert!(g.wheels[LEFT].count > 0 && g.wheels[RIGHT].count > 0, "{g:?}");
    }
}

/// The normal approach the dynamics forms from the table must match the direct search's rigid
/// touching pose (approach 0) across the jump to the flange, where height and roll kink (slopes
/// 0.4 against 12 for S1002 on 60E1): the chord between the nodes erred by 0.32 mm at the
/// default 0.1 mm step (measured before the branch extension), far more than the Hertz
/// deflection (~0.1 mm), so the loads jumped. With each node's branch extended, the largest
/// error over -12..12 mm, both wheels, must stay below 15 um at the 0.1 mm step (measured
/// 11.4 um, just after the jump where the flange kinematics are root-like) and below 80 um at
/// 0.2 mm (measured 62 um; before: 620 um).
#[test]
fn table_approach_matches_direct_search_across_the_flange_jump() {
    let m = standard_model(40.0);
    let worst = |n: usize| {
        let t = ContactTable::build(&m, (-12e-3, 12e-3), n, &[0.0]).unwrap();
        let mut worst = (0.0f64, 0.0);
        for k in 0..2390 {
            let y = -11.95e-3 + k as f64 * 1e-5;
            let pose = WheelsetPose { lateral: y, ..Default::default() };
            let (g, d) = (t.evaluate(&pose), m.search(&pose).unwrap());
            for side in [LEFT, RIGHT] {
                let e = largest_approach(&g, d.height, d.roll, side).abs();
                if e > worst.0 {
                    worst = (e, y);
                }
            }
        }
        worst
    };
    let (fine, coarse) = (worst(241), worst(121));
    println!("largest approach error (m, at y): step 0.1 mm {fine:?}, 0.2 mm {coarse:?}");
    assert!(fine.0 < 15e-6, "{fine:?}");
    assert!(coarse.0 < 80e-6, "{coarse:?}");
}
