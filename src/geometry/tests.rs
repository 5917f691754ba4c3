//! Contact geometry tests against analytic solutions and symmetry, and the table against the
//! direct search.

use super::conicity::{equivalent_conicity, equivalent_conicity_klingel};
use super::*;
use crate::profile::standard::{rail_60e1, s1002};
use crate::profile::{Profile, ProfileKind, ProfileSide};

/// A conical wheel profile z = -lambda y over |y| <= 60 mm (1 mm points: the spline is exact).
fn cone(lambda: f64) -> Profile {
    let y: Vec<f64> = (0..=120).map(|i| -0.060 + 1e-3 * i as f64).collect();
    let z = y.iter().map(|&v| -lambda * v).collect();
    Profile::from_points("cone", ProfileKind::Wheel, ProfileSide::Either, y, z, &[]).unwrap()
}

/// A circular rail crown of radius r over |y| <= 50 mm, 0.25 mm points (a conicity of 0.1 puts
/// the contact 30 mm off the crown centre).
fn crown(r: f64) -> Profile {
    let y: Vec<f64> = (0..=400).map(|i| -0.050 + 0.25e-3 * i as f64).collect();
    let z = y.iter().map(|&v| r - (r * r - v * v).sqrt()).collect();
    Profile::from_points("crown", ProfileKind::Rail, ProfileSide::Either, y, z, &[]).unwrap()
}

/// Upright rails whose crown tops are 1.5 m apart (gauge point = top: depth 0), wheels 1.5 m
/// apart at their datum: a cone centred on each crown at y = 0.
fn cone_placement() -> TrackPlacement {
    TrackPlacement {
        gauge: 1.5,
        gauge_depth: 0.0,
        cant: 0.0,
        back_to_back: 1.36,
        flange_back_to_datum: 0.07,
        nominal_radius: 0.4575,
    }
}

/// Exact rigid contact of cones (conicity lambda) on circular crowns (radius rc, centres at
/// (+-g, rc)) for wheelset lateral y: tangency of each cone line to its circle in the rolled
/// wheelset frame gives tan(phi) = lambda y / (lambda a - g) and
/// a cos(phi) = K - y sin(phi) - lambda g cos(phi), a = rc - z, K = r0 + lambda L + rc sqrt(1+lambda^2).
/// Returns (phi, r_left, r_right).
fn cone_on_circles(lambda: f64, rc: f64, g: f64, l: f64, r0: f64, y: f64) -> (f64, f64, f64) {
    let q = (1.0 + lambda * lambda).sqrt();
    let k = r0 + lambda * l + rc * q;
    let (mut phi, mut a) = (0.0f64, k - lambda * g);
    for _ in 0..200 {
        phi = (lambda * y / (lambda * a - g)).atan();
        a = (k - y * phi.sin() - lambda * g * phi.cos()) / phi.cos();
    }
    let (c, s) = (phi.cos(), phi.sin());
    // Circle centres in the wheelset frame.
    let ycr = c * (g - y) + s * a;
    let ycl = c * (-g - y) + s * a;
    let y_wr = ycr - rc * lambda / q - l;
    let y_wl = -(ycl + rc * lambda / q) - l;
    (phi, r0 - lambda * y_wl, r0 - lambda * y_wr)
}

/// Cone on circular crowns: roll, rolling radii and their difference equal the exact analytic
/// solution within 1e-12 m / 1e-12 rad (observed ~1e-14: machine tolerance; the margin covers
/// the crown spline's interpolation error), and the contact angle
/// is the cone angle atan(lambda) within 1e-12 rad, inside the tread (|y| <= 8 mm). The first-
/// order Δr = 2 lambda y holds to the neglected roll term: Δr = 2 lambda y / (1 - x) to first
/// order with x = lambda (r0 + rc) / g (checked with that bound plus 1 %).
#[test]
fn cone_on_circular_crown_is_exact() {
    let p = cone_placement();
    for lambda in [0.025, 0.05, 0.1] {
        let m = WheelsetGeometryModel::new(cone(lambda), crown(0.3), p).unwrap();
        for y in [-8e-3, -3e-3, -1e-3, 0.0, 0.5e-3, 2e-3, 5e-3, 8e-3] {
            let g = m.search(&WheelsetPose { lateral: y, ..Default::default() }).unwrap();
            let (phi, rl, rr) = cone_on_circles(lambda, 0.3, 0.75, 0.75, 0.4575, y);
            let (cl, cr) = (g.wheels[LEFT].points[0], g.wheels[RIGHT].points[0]);
            assert!((g.roll - phi).abs() < 1e-12, "roll {} vs {phi}", g.roll);
            assert!((cl.rolling_radius - rl).abs() < 1e-12, "left r {} vs {rl}", cl.rolling_radius);
            assert!(
                (cr.rolling_radius - rr).abs() < 1e-12,
                "right r {} vs {rr}",
                cr.rolling_radius
            );
            let dr = cr.rolling_radius - cl.rolling_radius;
            assert!((dr - (rr - rl)).abs() < 1e-12);
            for c in [cl, cr] {
                assert!((c.contact_angle - lambda.atan()).abs() < 1e-12);
            }
            let first_order = 2.0 * lambda * y;
            let x = lambda * (0.4575 + 0.3) / 0.75;
            assert!((dr - first_order).abs() <= 1.01 * x / (1.0 - x) * first_order.abs() + 1e-15);
        }
    }
}

pub(crate) fn standard_model(cant_n: f64) -> WheelsetGeometryModel {
    WheelsetGeometryModel::new(
        s1002(),
        rail_60e1(),
        TrackPlacement::default().with_cant_ratio(cant_n),
    )
    .unwrap()
}

fn at(m: &WheelsetGeometryModel, y: f64) -> WheelsetGeometry {
    m.search(&WheelsetPose { lateral: y, ..Default::default() }).unwrap()
}

/// Mirror symmetry, S1002 on 60E1 1:40: y -> -y swaps the wheels (contact positions, angles,
/// radii within 1e-9), reverses the roll, keeps the height; at y = 0 the rolling radius
/// difference and the roll vanish (1e-12).
#[test]
fn mirror_symmetry() {
    let m = standard_model(40.0);
    let g0 = at(&m, 0.0);
    assert!(
        (g0.wheels[RIGHT].points[0].rolling_radius - g0.wheels[LEFT].points[0].rolling_radius)
            .abs()
            < 1e-12
    );
    assert!(g0.roll.abs() < 1e-12 && g0.height.abs() < 1e-12);
    for y in [0.7e-3, 2.5e-3, 4.5e-3, 6.5e-3] {
        let (a, b) = (at(&m, y), at(&m, -y));
        assert!((a.roll + b.roll).abs() < 1e-9, "roll {} {}", a.roll, b.roll);
        assert!((a.height - b.height).abs() < 1e-9);
        for side in [LEFT, RIGHT] {
            let (p, q) = (a.wheels[side].points[0], b.wheels[1 - side].points[0]);
            assert!((p.wheel_y - q.wheel_y).abs() < 1e-9, "y {y}: {} vs {}", p.wheel_y, q.wheel_y);
            assert!((p.rail_y - q.rail_y).abs() < 1e-9);
            assert!((p.contact_angle - q.contact_angle).abs() < 1e-9);
            assert!((p.rolling_radius - q.rolling_radius).abs() < 1e-9);
        }
    }
}

/// Gap field, cone (conicity 0.05, radius 0.4575 m) on an R300 crown: on the 21 x 21 grid of
/// 0.8 mm the gap equals the quadratic Hertz gap A x^2 + B y^2 with A = cos(delta) / (2 r),
/// B = 1 / (2 * 0.3 m) within 1 um (the task's tolerance; observed error ~1e-8 m from the
/// quartic terms), is zero at the contact point (1e-12 m), and the reported principal
/// curvatures are A within 1e-9 and B within 1e-6 relative (B comes from the spline's
/// curvature of the crown sampled every 0.25 mm).
#[test]
fn gap_field_is_hertzian_for_cone_on_crown() {
    let lambda: f64 = 0.05;
    let m = WheelsetGeometryModel::new(cone(lambda), crown(0.3), cone_placement()).unwrap();
    for y in [0.0, 3e-3] {
        let pose = WheelsetPose { lateral: y, ..Default::default() };
        let g = m.search(&pose).unwrap();
        for side in [LEFT, RIGHT] {
            let c = g.wheels[side].points[0];
            let a = lambda.atan().cos() / (2.0 * c.rolling_radius);
            let b = 1.0 / (2.0 * 0.3);
            assert!((c.curvature_a - a).abs() < 1e-9 * a, "a {} vs {a}", c.curvature_a);
            assert!((c.curvature_b - b).abs() < 1e-6 * b, "b {} vs {b}", c.curvature_b);
            let grid = m.gap_grid(&pose, side, 0, 21, 21, 0.8e-3, 0.8e-3, None).unwrap();
            let mut worst: f64 = 0.0;
            for j in 0..21 {
                for i in 0..21 {
                    let (x, yy) = ((i as f64 - 10.0) * 0.8e-3, (j as f64 - 10.0) * 0.8e-3);
                    worst = worst.max((grid.h[j * 21 + i] - (a * x * x + b * yy * yy)).abs());
                }
            }
            assert!(worst < 1e-6, "worst {worst}");
            assert!(grid.h[10 * 21 + 10].abs() < 1e-12, "centre {}", grid.h[220]);
            println!("cone on R300, y = {y}, side {side}: max |h - Hertz| = {worst:.3e} m");
        }
    }
}

/// The wear depth enters h: h(worn) - h(new) equals the wear depth at each column's rail
/// lateral coordinate (1e-15 m), and the columns' rail coordinates are where lines along the
/// contact normal, offset by y_j along the tangent, cross the R300 crown: analytically
/// y_rail = y_j tau_y + sqrt(R^2 - y_j^2) u_y with u the crown's unit radius at the contact
/// (within 1e-9 m).
#[test]
fn wear_depth_enters_gap() {
    let m = WheelsetGeometryModel::new(cone(0.05), crown(0.3), cone_placement()).unwrap();
    let pose = WheelsetPose { lateral: 1e-3, ..Default::default() };
    let new = m.gap_grid(&pose, RIGHT, 0, 11, 9, 1e-3, 1e-3, None).unwrap();
    let wear = |y: f64| 1e-5 + 1e-3 * (y + 0.03);
    let worn = m.gap_grid(&pose, RIGHT, 0, 11, 9, 1e-3, 1e-3, Some(&wear)).unwrap();
    for j in 0..9 {
        for i in 0..11 {
            let d = worn.h[j * 11 + i] - new.h[j * 11 + i];
            assert!((d - wear(new.y_rail_centre[j])).abs() < 1e-15);
        }
    }
    let c = m.search(&pose).unwrap().wheels[RIGHT].points[0];
    let r: f64 = 0.3;
    let (uy, uz) = (c.rail_y / r, -(r * r - c.rail_y * c.rail_y).sqrt() / r);
    let tau_y = -uz;
    for j in 0..9 {
        let yj = (j as f64 + 0.5 - 4.5) * 1e-3;
        let want = yj * tau_y + (r * r - yj * yj).sqrt() * uy;
        assert!(
            (new.y_rail_centre[j] - want).abs() < 1e-9,
            "column {j}: {} vs {want}",
            new.y_rail_centre[j]
        );
    }
}

/// With yaw the reported curvatures still describe the gap: second differences of h at the
/// contact (grid of 0.2 mm) match 2A and 2B within 1 % on S1002 / 60E1 at yaw 5 mrad, and
/// the gap's minimum sits at the grid centre (h >= -1e-9 m everywhere).
#[test]
fn yawed_gap_matches_curvatures() {
    let m = standard_model(40.0);
    let pose = WheelsetPose { lateral: 1e-3, yaw: 5e-3, ..Default::default() };
    let g = m.search(&pose).unwrap();
    for side in [LEFT, RIGHT] {
        let c = g.wheels[side].points[0];
        let grid = m.gap_grid(&pose, side, 0, 3, 3, 0.2e-3, 0.2e-3, None).unwrap();
        let h = |i: usize, j: usize| grid.h[j * 3 + i];
        let hxx = (h(0, 1) + h(2, 1) - 2.0 * h(1, 1)) / (0.2e-3f64).powi(2);
        let hyy = (h(1, 0) + h(1, 2) - 2.0 * h(1, 1)) / (0.2e-3f64).powi(2);
        assert!(
            (hxx - 2.0 * c.curvature_a).abs() < 0.01 * 2.0 * c.curvature_a,
            "side {side}: {hxx} vs {}",
            2.0 * c.curvature_a
        );
        assert!(
            (hyy - 2.0 * c.curvature_b).abs() < 0.01 * 2.0 * c.curvature_b.abs(),
            "side {side}: {hyy} vs {}",
            2.0 * c.curvature_b
        );
        let big = m.gap_grid(&pose, side, 0, 21, 21, 0.8e-3, 0.8e-3, None).unwrap();
        assert!(big.h.iter().all(|&v| v > -1e-9), "negative gap");
    }
}

/// The y-sweep of S1002 on 60E1 1:40 (0.05 mm steps), shared by the tests below.
fn sweep(m: &WheelsetGeometryModel, y_max: f64, step: f64) -> Vec<(f64, WheelsetGeometry)> {
    let n = (y_max / step).round() as usize;
    (0..=n).map(|i| (i as f64 * step, at(m, i as f64 * step))).collect()
}

/// S1002 on 60E1 1:40, 1435 mm (0.05 mm steps of y): the rolling radius difference never
/// decreases (by more than 1e-9 m between steps) up to flange contact; the jump to the flange
/// (first contact angle above 1.0 rad, the flange flank is 70 degrees = 1.22 rad) is found
/// between 5 and 8 mm with the wheel contact position jumping by more than 3 mm in one step;
/// before it a tread / flange-root two-point contact appears: the second contact's separation
/// closes as y grows and, when the primary contact jumps, it lands within 0.5 mm of where the
/// second contact was.
#[test]
fn s1002_on_60e1_radius_difference_and_flange_jump() {
    let m = standard_model(40.0);
    let s = sweep(&m, 9e-3, 0.05e-3);
    let dr = |g: &WheelsetGeometry| {
        g.wheels[RIGHT].points[0].rolling_radius - g.wheels[LEFT].points[0].rolling_radius
    };
    let flange = s
        .iter()
        .position(|(_, g)| g.wheels[RIGHT].points[0].contact_angle > 1.0)
        .expect("flange contact found");
    let (y_f, g_f) = &s[flange];
    let prev = &s[flange - 1].1;
    let jump = (g_f.wheels[RIGHT].points[0].wheel_y - prev.wheels[RIGHT].points[0].wheel_y).abs();
    println!(
        "flange contact from y = {:.2} mm: contact angle {:.3} rad, wheel position jumps {:.2} mm",
        y_f * 1e3,
        g_f.wheels[RIGHT].points[0].contact_angle,
        jump * 1e3
    );
    assert!(jump > 3e-3, "jump {jump}");
    assert!((5e-3..8e-3).contains(y_f), "flange contact at {y_f}");
    for w in s[..=flange].windows(2) {
        assert!(dr(&w[1].1) >= dr(&w[0].1) - 1e-9, "delta r decreases at y = {}", w[1].0);
    }
    // Two-point contact: a step where the primary jumps onto the former second contact.
    let mut swaps = 0;
    for w in s[..flange].windows(2) {
        let (a, b) = (&w[0].1.wheels[RIGHT], &w[1].1.wheels[RIGHT]);
        if a.count == 2 && (b.points[0].wheel_y - a.points[0].wheel_y).abs() > 3e-3 {
            assert!(
                (b.points[0].wheel_y - a.points[1].wheel_y).abs() < 0.5e-3,
                "jump at {} lands elsewhere",
                w[1].0
            );
            assert!(
                a.points[1].separation < 0.02e-3,
                "separation before the jump {}",
                a.points[1].separation
            );
            swaps += 1;
            println!(
                "two-point contact jump at y = {:.2} mm: {:.2} -> {:.2} mm on the wheel",
                w[1].0 * 1e3,
                a.points[0].wheel_y * 1e3,
                b.points[0].wheel_y * 1e3
            );
        }
    }
    assert!(swaps >= 1, "no tread / flange-root two-point contact found");
    // Equivalent conicity of this pair (EN 15302 regression) at 2 and 4 mm, for the record.
    let mut y_full = vec![];
    let mut dr_full = vec![];
    for (y, g) in s.iter().rev() {
        if *y > 0.0 {
            y_full.push(-y);
            dr_full.push(-dr(g));
        }
    }
    for (y, g) in &s {
        y_full.push(*y);
        dr_full.push(dr(g));
    }
    for amp in [2e-3, 4e-3] {
        let lam = equivalent_conicity(&y_full, &dr_full, amp).unwrap();
        println!("S1002 / 60E1 1:40 / 1435 mm: equivalent conicity at {} mm = {lam:.4}", amp * 1e3);
        assert!(lam > 0.0 && lam < 1.0);
    }
}

/// The table (0.1 mm steps) against the direct search at unsampled points (quarter and
/// midpoints). Where the four surrounding nodes and the direct search share one contact
/// topology on both wheels (a jump on one wheel kinks the other's functions through the roll), linear interpolation's error bound applies: |error| <= t (1 - t) / 2 h^2 |f''|,
/// with h^2 f'' estimated from the nodes' second differences (checked with a factor 2 margin
/// plus 1e-9 absolute) for roll, rolling radii and contact angles; on the tread (|y| <= 4 mm)
/// additionally within fixed bounds: rolling radius 2 um, contact angle 2 mrad, roll 2 urad,
/// contact positions 0.2 mm. Across a jump the table returns the nearer node's contacts
/// exactly. Poses in flange contact (contact angle above 0.6 rad) are left to
/// `table_converges_in_flange_contact`: there roll and contact position change fast (the
/// flange kinematics are close to singular just after the jump) and the 0.1 mm table errs by
/// up to 0.16 mm in rolling radius and 2 mrad in contact angle near the onset.
#[test]
fn table_agrees_with_direct_search() {
    let m = standard_model(40.0);
    let table = ContactTable::build(&m, (-9e-3, 9e-3), 181, &[0.0]).unwrap();
    let node = |k: usize| table.node(k, 0).unwrap();
    let same_topology = |a: &WheelsetGeometry, b: &WheelsetGeometry, s: usize| {
        a.wheels[s].count == b.wheels[s].count
            && a.wheels[s]
                .valid()
                .iter()
                .zip(b.wheels[s].valid())
                .all(|(p, q)| (p.wheel_y - q.wheel_y).abs() < ContactTable::JUMP)
    };
    let mut smooth = 0;
    for k in 1..179 {
        for frac in [0.25, 0.5] {
            let y = -9e-3 + (k as f64 + frac) * 1e-4;
            let pose = WheelsetPose { lateral: y, ..Default::default() };
            let t = table.evaluate(&pose);
            let d = m.search(&pose).unwrap();
            let nodes = [node(k - 1), node(k), node(k + 1), node(k + 2)];
            let smooth_side = |s: usize| {
                nodes.windows(2).all(|w| same_topology(w[0], w[1], s))
                    && same_topology(&d, nodes[1], s)
            };
            let bound = |f: &dyn Fn(&WheelsetGeometry) -> f64| {
                let v: Vec<f64> = nodes.iter().map(|g| f(g)).collect();
                let d2 = (v[0] - 2.0 * v[1] + v[2]).abs().max((v[1] - 2.0 * v[2] + v[3]).abs());
                2.0 * frac * (1.0 - frac) / 2.0 * d2 + 1e-9
            };
            let smooth_both = smooth_side(LEFT) && smooth_side(RIGHT);
            let flange = [LEFT, RIGHT].iter().any(|&s| d.wheels[s].points[0].contact_angle > 0.6);
            if flange {
                // Checked by `table_converges_in_flange_contact`.
                continue;
            }
            if smooth_both {
                let e = (t.roll - d.roll).abs();
                assert!(e <= bound(&|g| g.roll), "roll at {y}: {e}");
                if y.abs() <= 4e-3 {
                    assert!(e < 2e-6, "roll at {y}: {e}");
                }
            }
            for s in [LEFT, RIGHT] {
                if smooth_both {
                    smooth += 1;
                    let nc = t.wheels[s].count;
                    for c in 0..nc {
                        let (p, q) = (t.wheels[s].points[c], d.wheels[s].points[c]);
                        let er = (p.rolling_radius - q.rolling_radius).abs();
                        let ea = (p.contact_angle - q.contact_angle).abs();
                        assert!(
                            er <= bound(&|g| g.wheels[s].points[c].rolling_radius),
                            "r at {y} side {s}: {er}"
                        );
                        assert!(
                            ea <= bound(&|g| g.wheels[s].points[c].contact_angle),
                            "delta at {y} side {s}: {ea}"
                        );
                        if y.abs() <= 4e-3 {
                            assert!(er < 2e-6 && ea < 2e-3, "tread at {y} side {s}: {er} {ea}");
                            assert!(
                                (p.wheel_y - q.wheel_y).abs() < 0.2e-3
                                    && (p.rail_y - q.rail_y).abs() < 0.2e-3
                            );
                        }
                    }
                }
                // Between nodes of different topology: the normal approach is checked by
                // `table_approach_matches_direct_search_across_the_flange_jump`.
            }
        }
    }
    println!("table vs direct search: {smooth} smooth wheel comparisons");
    assert!(smooth > 300, "only {smooth} smooth comparisons");
    // A rigid track shift: rails moved 1 mm right and 0.5 mm down equal the wheelset 1 mm left.
    let mut pose = WheelsetPose { lateral: 2e-3, ..Default::default() };
    for r in &mut pose.rails {
        r.lateral = 1e-3;
        r.vertical = 0.5e-3;
    }
    let shifted = table.evaluate(&pose);
    let plain = table.evaluate(&WheelsetPose { lateral: 1e-3, ..Default::default() });
    assert!((shifted.height - plain.height - 0.5e-3).abs() < 1e-15);
    assert_eq!(shifted.wheels, plain.wheels);
    // The direct search agrees with that shift (within 1e-9).
    let direct = m.search(&pose).unwrap();
    let direct_plain = m.search(&WheelsetPose { lateral: 1e-3, ..Default::default() }).unwrap();
    assert!((direct.height - direct_plain.height - 0.5e-3).abs() < 1e-9);
    assert!((direct.roll - direct_plain.roll).abs() < 1e-9);
    assert!(table.lookup(0.02, 0.0).is_err());
}

/// In established flange contact (y = 7 to 9 mm, S1002 / 60E1 1:40) the linear table
/// converges at second order: halving the step from 0.1 to 0.05 mm reduces the largest rolling
/// radius and roll errors at the quarter points of smooth intervals by more than a factor 3
/// (observed 3.8; errors 2.7 um and 3.0 urad at 0.1 mm). Just after the jump to the flange
/// (6.3 to 7 mm) roll and contact position vary root-like and the table converges slowly
/// (0.1 mm step: up to 0.16 mm in rolling radius, 0.12 mrad in roll; 0.05 mm: 0.10 mm,
/// 0.05 mrad): a known limitation, use a finer table or the direct search there.
#[test]
fn table_converges_in_flange_contact() {
    let m = standard_model(40.0);
    let errors = |n: usize| {
        let t = ContactTable::build(&m, (7.0e-3, 9.0e-3), n, &[0.0]).unwrap();
        let h = t.y_step();
        let (mut er, mut ephi) = (0.0f64, 0.0f64);
        for k in 0..n - 1 {
            let (a, b) = (t.node(k, 0).unwrap(), t.node(k + 1, 0).unwrap());
            if a.wheels[RIGHT].count != b.wheels[RIGHT].count
                || (a.wheels[RIGHT].points[0].wheel_y - b.wheels[RIGHT].points[0].wheel_y).abs()
                    > 1e-3
            {
                continue;
            }
            for frac in [0.25, 0.5, 0.75] {
                let pose =
                    WheelsetPose { lateral: 7.0e-3 + (k as f64 + frac) * h, ..Default::default() };
                let (g, d) = (t.evaluate(&pose), m.search(&pose).unwrap());
                er = er.max(
                    (g.wheels[RIGHT].points[0].rolling_radius
                        - d.wheels[RIGHT].points[0].rolling_radius)
                        .abs(),
                );
                ephi = ephi.max((g.roll - d.roll).abs());
            }
        }
        (er, ephi)
    };
    let (coarse, fine) = (errors(21), errors(41));
    println!("flange-contact table errors: step 0.1 mm {coarse:?}, 0.05 mm {fine:?}");
    assert!(coarse.0 > 3.0 * fine.0 && coarse.1 > 3.0 * fine.1, "{coarse:?} vs {fine:?}");
}

/// Yaw tables: with psi values the table interpolates in yaw too; at an unsampled yaw the
/// rolling radii agree with the direct search within 2 um on the tread (y = 1 mm).
#[test]
fn table_interpolates_in_yaw() {
    let m = standard_model(40.0);
    let table = ContactTable::build(&m, (0.0, 2e-3), 5, &[-0.01, 0.0, 0.01]).unwrap();
    let pose = WheelsetPose { lateral: 1e-3, yaw: 0.004, ..Default::default() };
    let (t, d) = (table.evaluate(&pose), m.search(&pose).unwrap());
    for s in [LEFT, RIGHT] {
        assert!(
            (t.wheels[s].points[0].rolling_radius - d.wheels[s].points[0].rolling_radius).abs()
                < 2e-6
        );
    }
}

/// Bad inputs give errors, not panics.
#[test]
fn bad_inputs_are_errors() {
    let m = standard_model(40.0);
    assert!(m.search(&WheelsetPose { lateral: f64::NAN, ..Default::default() }).is_err());
    assert!(m.search(&WheelsetPose { lateral: 0.2, ..Default::default() }).is_err());
    assert!(m.gap_grid(&WheelsetPose::default(), 2, 0, 21, 21, 8e-4, 8e-4, None).is_err());
    assert!(m.gap_grid(&WheelsetPose::default(), 0, 5, 21, 21, 8e-4, 8e-4, None).is_err());
    assert!(ContactTable::build(&m, (1.0, 0.0), 10, &[0.0]).is_err());
    let bad = TrackPlacement { gauge: 1.0, ..Default::default() };
    assert!(WheelsetGeometryModel::new(s1002(), rail_60e1(), bad).is_err());
    assert!(
        WheelsetGeometryModel::new(rail_60e1(), rail_60e1(), TrackPlacement::default()).is_err()
    );
}

/// Rail roll: rolling a circular crown by eps about its reference point (the crown top) is a
/// rotation about the circle's centre - which leaves the circle unchanged - plus the shift of
/// that centre, (-R sin eps, R cos eps - R) for a right-handed roll about +X. The search with
/// the roll equals the search with that translation within 1e-12 (roll, height, radii),
/// which checks the rail offsets' frames and signs.
#[test]
fn rail_roll_equals_equivalent_shift_on_a_circle() {
    let r = 0.3;
    let m = WheelsetGeometryModel::new(cone(0.05), crown(r), cone_placement()).unwrap();
    for (side, eps) in [(RIGHT, 0.004), (LEFT, -0.003)] {
        let mut rolled = WheelsetPose { lateral: 1.5e-3, ..Default::default() };
        rolled.rails[side].roll = eps;
        let mut shifted = WheelsetPose { lateral: 1.5e-3, ..Default::default() };
        shifted.rails[side].lateral = -r * eps.sin();
        shifted.rails[side].vertical = r * eps.cos() - r;
        let (a, b) = (m.search(&rolled).unwrap(), m.search(&shifted).unwrap());
        assert!(
            (a.roll - b.roll).abs() < 1e-12 && (a.height - b.height).abs() < 1e-12,
            "{a:?} vs {b:?}"
        );
        for s in [LEFT, RIGHT] {
            let (p, q) = (a.wheels[s].points[0], b.wheels[s].points[0]);
            assert!((p.rolling_radius - q.rolling_radius).abs() < 1e-12);
            assert!((p.contact_angle - q.contact_angle).abs() < 1e-12);
        }
    }
}

/// Yawed contact location, S1002 / 60E1 1:40, yaw 5 mrad, on the tread (y = 1 mm) and in flange
/// contact (y = 7 mm, where yaw moves the contact point longitudinally): on a fine 41 x 41 grid
/// of 0.05 mm around the reported contact, no gap is negative (below -1e-13 m; observed
/// -1e-16) - a misplaced contact point shows as a negative gap next to it (a single Newton step
/// in the circle angle, ignoring the rail's curvature, gave -5.6e-10 m in flange contact).
#[test]
fn yawed_contact_is_the_closest_point() {
    let m = standard_model(40.0);
    for y in [1e-3, 7e-3] {
        let pose = WheelsetPose { lateral: y, yaw: 5e-3, ..Default::default() };
        let sol = m.solve_pose(&pose).unwrap();
        for side in [LEFT, RIGHT] {
            let grid = m
                .gap_grid_of(
                    &sol,
                    side,
                    0,
                    &GridSpec { nx: 41, ny: 41, dx: 0.05e-3, dy: 0.05e-3 },
                    None,
                )
                .unwrap();
            let min = grid.h.iter().cloned().fold(f64::MAX, f64::min);
            println!("y = {y}, side {side}: min gap on the fine grid {min:.3e} m");
            assert!(min > -1e-13, "y {y} side {side}: min gap {min}");
        }
    }
}

/// EN 15302 Annex E reference cases E1-E4: wheels R-UIC519-A, -B, -H, -I on the rail
/// S-UIC519-A (profiles as given, no further cant), gauge 1435.16 mm, wheel diameter 920 mm,
/// back-to-back 1360 mm. Our Δr (0.1 mm steps) and the Klingel integration (Annex B) must give
/// the standard's reference equivalent conicities within its tolerance
/// ±min(0.05, 0.5 tan γe) (Annex F; ±0.01 where the reference is 0, the band tabulated there)
/// at amplitudes where the reference curve is not in a
/// steep transition (a jump of the contact point; there it changes by more than 0.05 per
/// 0.1 mm of amplitude and the tolerance is meaningless). Reference values: EN 15302:2008
/// Annex E, as tabulated by criogenox/B_ECC-Equivalent-Conicity-Calculation (data/ben_E1-4).
/// Observed: all 24 values inside, ours 0.001 to 0.03 above the reference (largest for the A
/// wheel at 6 mm: 0.333 vs 0.303).
#[test]
fn en15302_reference_conicities() {
    let Some(dir) = crate::profile::test_data::reference_dir() else { return };
    let rail = crate::profile::readers::read_profile(&dir.join("SUIC519A.dat"), ProfileKind::Rail)
        .unwrap();
    // (wheel file, [(amplitude mm, reference tan γe)]).
    let cases: [(&str, [(f64, f64); 6]); 4] = [
        (
            "RUIC519A.dat",
            [(1.0, 0.125), (2.0, 0.155), (3.0, 0.188), (4.0, 0.216), (5.0, 0.254), (6.0, 0.303)],
        ),
        (
            "RUIC519B.dat",
            [(1.0, 0.025), (2.0, 0.025), (2.5, 0.025), (4.0, 0.241), (5.0, 0.283), (6.0, 0.302)],
        ),
        (
            "RUIC519H.dat",
            [(1.0, 0.025), (2.0, 0.025), (3.5, 0.308), (4.0, 0.319), (5.0, 0.306), (6.0, 0.284)],
        ),
        (
            "RUIC519I.dat",
            [(1.0, 0.000), (1.5, 0.000), (3.0, 0.489), (4.0, 0.485), (5.0, 0.475), (6.0, 0.447)],
        ),
    ];
    for (file, refs) in cases {
        let wheel =
            crate::profile::readers::read_profile(&dir.join(file), ProfileKind::Wheel).unwrap();
        let p = TrackPlacement {
            gauge: 1.43516,
            cant: 0.0,
            nominal_radius: 0.46,
            ..Default::default()
        };
        let m = WheelsetGeometryModel::new(wheel, rail.clone(), p).unwrap();
        let ys: Vec<f64> = (-80..=80).map(|i| i as f64 * 1e-4).collect();
        let dr: Vec<f64> = ys
            .iter()
            .map(|&y| {
                let g = m.search(&WheelsetPose { lateral: y, ..Default::default() }).unwrap();
                g.wheels[RIGHT].points[0].rolling_radius - g.wheels[LEFT].points[0].rolling_radius
            })
            .collect();
        for (amp, want) in refs {
            let got = equivalent_conicity_klingel(&ys, &dr, amp * 1e-3).unwrap();
            let tol = (0.5 * want).clamp(0.01, 0.05);
            println!("EN 15302 {file} amplitude {amp} mm: tan γe {got:.3} (reference {want:.3}, tolerance {tol:.3})");
            assert!((got - want).abs() <= tol, "{file} at {amp} mm: {got} vs {want}");
        }
    }
}

/// Worn rails keep their placement: a uniform wear depth w0 on both R300 crowns (offset into
/// the material, same centre, radius R - w0) lowers a centred cone wheelset (conicity lambda)
/// by exactly w0 sqrt(1 + lambda^2) (tangency distance to the circle centre shrinks by w0);
/// within 1e-9 m. A wear map given as samples works the same (1e-9 m).
#[test]
fn worn_rails_lower_the_wheelset() {
    let lambda: f64 = 0.05;
    let m = WheelsetGeometryModel::new(cone(lambda), crown(0.3), cone_placement()).unwrap();
    let w0 = 0.2e-3;
    let uniform = |_y: f64| w0;
    let worn = m.with_worn_rails([Some(&uniform), Some(&uniform)]).unwrap();
    let (a, b) = (
        m.search(&WheelsetPose::default()).unwrap(),
        worn.search(&WheelsetPose::default()).unwrap(),
    );
    let drop = b.height - a.height;
    assert!((drop - w0 * (1.0 + lambda * lambda).sqrt()).abs() < 1e-9, "drop {drop}");
    let sampled = crate::profile::SampledWear { y0: -0.06, dy: 1e-3, depth: vec![w0; 121] };
    let worn2 = m.with_worn_rails([Some(&sampled), Some(&sampled)]).unwrap();
    let c = worn2.search(&WheelsetPose::default()).unwrap();
    assert!((c.height - b.height).abs() < 1e-9);
}

/// The gap grid of a second contact (S1002 / 60E1 1:40 at y = 4.5 mm, right wheel: tread
/// primary, flange root secondary): its centre gap equals the reported (normal) separation
/// within 1e-8 m (the normal through the rail point meets the wheel slightly off the probed
/// point: a second-order difference), and it is the local minimum: no gap within +-1.6 mm
/// (5 x 5 elements) is smaller by more than 1e-8 m (further out the grid approaches the
/// closed tread contact, and the gap falls).
#[test]
fn second_contact_gap_grid() {
    let m = standard_model(40.0);
    let pose = WheelsetPose { lateral: 4.5e-3, ..Default::default() };
    let sol = m.solve_pose(&pose).unwrap();
    let w = sol.geometry.wheels[RIGHT];
    assert_eq!(w.count, 2);
    let sep = w.points[1].separation;
    let grid = m
        .gap_grid_of(&sol, RIGHT, 1, &GridSpec { nx: 21, ny: 21, dx: 0.8e-3, dy: 0.8e-3 }, None)
        .unwrap();
    assert!((grid.h[10 * 21 + 10] - sep).abs() < 1e-8, "{} vs {sep}", grid.h[220]);
    let min = (8..13)
        .flat_map(|j| (8..13).map(move |i| (i, j)))
        .map(|(i, j)| grid.h[j * 21 + i])
        .fold(f64::MAX, f64::min);
    assert!(min >= sep - 1e-8, "min {min} vs separation {sep}");
}

/// Yaw moves the contact point along the track: for a cone (conicity lambda) on a circular
/// crown, the wheel's circle centre sits at X = -m (L + y_w) sin(psi) (m = +1 right, -1 left)
/// and the point of the circle nearest the rail moves from its lowest point along the
/// running direction by theta = -slope sin(psi) (slope = dZ/dY of the rail at the contact,
/// -m lambda), i.e. by +m r lambda psi; to first order x = -m ((L + y_w) - r lambda) psi.
/// Checked within 1 % of the wheel-relative shift r lambda psi at psi = 2 mrad (observed
/// 1e-9 m, second-order terms).
#[test]
fn yaw_moves_contact_longitudinally() {
    let lambda: f64 = 0.05;
    let m = WheelsetGeometryModel::new(cone(lambda), crown(0.3), cone_placement()).unwrap();
    let psi = 2e-3;
    let sol = m.solve_pose(&WheelsetPose { yaw: psi, ..Default::default() }).unwrap();
    let l = cone_placement().datum_offset();
    for (side, sign) in [(RIGHT, 1.0), (LEFT, -1.0)] {
        let x = sol.locations[side][0][0];
        let c = sol.geometry.wheels[side].points[0];
        let want = -sign * ((l + c.wheel_y) - c.rolling_radius * lambda) * psi;
        let shift = c.rolling_radius * lambda * psi;
        println!("side {side}: contact x = {x:.6e} m, first order {want:.6e} m (wheel-relative shift {shift:.3e} m)");
        assert!((x - want).abs() < 0.01 * shift, "side {side}: {x} vs {want}");
    }
}

/// The gap grid rebuilt from a known geometry equals the search's (1e-12 m) for the direct
/// search's geometry, and for a table's geometry at a node (both wheels, S1002 / 60E1 1:40).
#[test]
fn gap_grid_for_known_geometry() {
    let m = standard_model(40.0);
    let pose = WheelsetPose { lateral: 2e-3, yaw: 1e-3, ..Default::default() };
    let g = m.search(&pose).unwrap();
    let table = ContactTable::build(&m, (1e-3, 3e-3), 3, &[0.0, 1e-3]).unwrap();
    let gt = table.evaluate(&pose);
    for side in [LEFT, RIGHT] {
        let direct = m.gap_grid(&pose, side, 0, 21, 21, 0.8e-3, 0.8e-3, None).unwrap();
        for geo in [&g, &gt] {
            let rebuilt =
                m.gap_grid_for(&pose, geo, (side, 0), &GridSpec::default(), None).unwrap();
            let worst =
                direct.h.iter().zip(&rebuilt.h).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            assert!(worst < 1e-12, "side {side}: {worst}");
        }
    }
}

/// Cant and placement against an independent rail file: S1002 on the generated upright 60E1
/// canted 1:40 by the placement, and S1002 on MBench_UIC60_v3.prr, which is stored already
/// inclined 1:40 about another reference point (placed with cant 0), give the same rolling
/// radius difference within 2 um and contact angles within 2 mrad for |y| <= 6 mm, away from
/// the contact jumps at |y| ~ 0.25 and 4.85 mm (+-0.1 mm excluded), where the jump location
/// depends on the 0.1 um-level differences of the two profiles. Tests the cant's direction and
/// the gauge / top placement.
#[test]
fn cant_matches_pre_inclined_rail_file() {
    let Some(dir) = crate::profile::test_data::reference_dir() else { return };
    let file =
        crate::profile::readers::read_profile(&dir.join("MBench_UIC60_v3.prr"), ProfileKind::Rail)
            .unwrap();
    let ours = standard_model(40.0);
    let theirs =
        WheelsetGeometryModel::new(s1002(), file, TrackPlacement::default().with_cant_ratio(0.0))
            .unwrap();
    let mut compared = 0;
    for k in -60..=60 {
        let y = k as f64 * 1e-4;
        if [0.25e-3, 4.85e-3].iter().any(|j: &f64| (y.abs() - j).abs() <= 0.1e-3) {
            continue;
        }
        let (a, b) = (at(&ours, y), at(&theirs, y));
        let dr = |g: &WheelsetGeometry| {
            g.wheels[RIGHT].points[0].rolling_radius - g.wheels[LEFT].points[0].rolling_radius
        };
        assert!((dr(&a) - dr(&b)).abs() < 2e-6, "y {y}: {} vs {}", dr(&a), dr(&b));
        for s in [LEFT, RIGHT] {
            assert!(
                (a.wheels[s].points[0].contact_angle - b.wheels[s].points[0].contact_angle).abs()
                    < 2e-3,
                "y {y} side {s}"
            );
        }
        compared += 1;
    }
    assert!(compared > 100);
}

/// The pruned verification scan changes nothing: over a sweep of S1002 / 60E1 1:40 with yaw
/// (tread, two-point and flange contact), pruned and full searches agree to 1e-12 in roll,
/// height and every contact's position, angle and radius, and report the same contacts.
#[test]
fn pruned_search_equals_full_search() {
    let pruned = standard_model(40.0);
    let settings = SearchSettings { prune_verification: false, ..Default::default() };
    let full = WheelsetGeometryModel::with_sides(
        [s1002(), s1002()],
        [rail_60e1(), rail_60e1()],
        pruned.placement,
        settings,
    )
    .unwrap();
    for i in 0..60 {
        let pose = WheelsetPose {
            lateral: -8.5e-3 + 17e-3 * (i as f64 + 0.3) / 60.0,
            yaw: 1e-3 * ((i % 5) as f64 - 2.0),
            ..Default::default()
        };
        let (a, b) = (pruned.search(&pose).unwrap(), full.search(&pose).unwrap());
        assert!((a.roll - b.roll).abs() < 1e-12 && (a.height - b.height).abs() < 1e-12, "{pose:?}");
        for s in [LEFT, RIGHT] {
            assert_eq!(a.wheels[s].count, b.wheels[s].count, "{pose:?}");
            for (p, q) in a.wheels[s].valid().iter().zip(b.wheels[s].valid()) {
                assert!(
                    (p.wheel_y - q.wheel_y).abs() < 1e-12
                        && (p.contact_angle - q.contact_angle).abs() < 1e-12,
                    "{pose:?} side {s}: pruned {p:?}, full {q:?}"
                );
                assert!((p.rolling_radius - q.rolling_radius).abs() < 1e-12);
            }
        }
    }
}
