//! Tests of the search at the actual roll and of the table with search.

use super::*;
use crate::geometry::flange_tests::{approaches, largest_relative_step, vertical_support};
use crate::geometry::tests::standard_model;
use crate::geometry::{LEFT, RIGHT};

fn model(cant_n: f64) -> WheelsetGeometryModel {
    standard_model(cant_n)
}

fn pose(y: f64, yaw: f64) -> WheelsetPose {
    WheelsetPose { lateral: y, yaw, ..Default::default() }
}

/// At the rigid touching roll the search at roll is the direct search: same height, same
/// contacts (positions, angles, separations), over the tread, the root and the flank and with
/// yaw. Both start from the same scan, but the direct search balances the roll and this one
/// does not: they agree only if the roll given is the balanced one.
#[test]
fn search_at_the_touching_roll_is_the_search() {
    let m = model(40.0);
    for y in [-6.5e-3, -6.3e-3, -6.0e-3, -5.0e-3, -2.0e-3, 0.0, 3.0e-3, 6.4e-3] {
        for yaw in [0.0, 4e-3] {
            let p = pose(y, yaw);
            let g = m.search(&p).unwrap();
            let r = m.search_at_roll(&p, g.roll).unwrap();
            assert!(
                (r.height - g.height).abs() < 1e-9,
                "y {y}: height {} vs {}",
                r.height,
                g.height
            );
            for side in [LEFT, RIGHT] {
                let (a, b) = (g.wheels[side].valid(), r.wheels[side].valid());
                assert_eq!(a.len(), b.len(), "y {y} yaw {yaw} side {side}: {a:?} vs {b:?}");
                for (c, d) in a.iter().zip(b) {
                    assert!(
                        (c.wheel_y - d.wheel_y).abs() < 1e-6
                            && (c.contact_angle - d.contact_angle).abs() < 1e-6,
                        "y {y}: {c:?} vs {d:?}"
                    );
                    assert!((c.separation - d.separation).abs() < 1e-9, "y {y}: {c:?} vs {d:?}");
                }
            }
        }
    }
}

/// Away from the flange the dynamics' first-order roll step is right: the approach of a
/// wheelset rolled by dphi from the touching roll, formed from the geometry at the touching
/// roll, differs from the one formed from the search at the rolled roll by a second-order
/// term (ratio near 4 when dphi halves), below 0.5 um at 0.2 mrad: under 1 % of a 60 um Hertz
/// approach (measured 0.12 um).
#[test]
fn first_order_roll_step_is_right_on_the_tread() {
    let m = model(40.0);
    for y in [-3.0e-3, 0.0, 2.0e-3, 5.0e-3] {
        let p = pose(y, 0.0);
        let g = m.search(&p).unwrap();
        let z = g.height + 60e-6;
        let err = |dphi: f64| {
            let phi = g.roll + dphi;
            let r = m.search_at_roll(&p, phi).unwrap();
            let mut worst = 0.0f64;
            for side in [LEFT, RIGHT] {
                let (a, b) = (approaches(&g, z, phi, side), approaches(&r, z, phi, side));
                assert_eq!(a.len(), b.len(), "y {y} side {side}");
                for (x, w) in a.iter().zip(&b) {
                    worst = worst.max((x.0 - w.0).abs());
                }
            }
            worst
        };
        let (e2, e1) = (err(2e-4), err(1e-4));
        println!(
            "y {:.1} mm: first-order error {:.2e} m at 0.2 mrad, {:.2e} m at 0.1 mrad",
            y * 1e3,
            e2,
            e1
        );
        assert!(e2 < 0.5e-6, "y {y}: error {e2} m at 0.2 mrad");
        assert!(e1 < 0.4 * e2 || e2 < 1e-12, "y {y}: not second order: {e2} then {e1}");
    }
}

/// Hard flange contact (S1002 on 60E1, cant 1:30, y = -6.30 mm, where the rigid wheelset
/// touches with the flank only: the root's minimum of the rigid gap has vanished). A wheelset
/// pressed 70 um below and rolled 0.1 mrad below the touching pose (in a dynamic run at
/// R = 218 m the root carried 45 kN there) has its root contact at its actual roll, closed,
/// where the first-order step from the touching pose knows only the flank. The table with
/// search uses the search there; at y = -5 mm (the paper's case: the root alone, 0.3 rad) and
/// on the tread it uses the table.
#[test]
fn the_flange_root_keeps_its_contact_at_the_actual_roll() {
    let m = model(30.0);
    let p = pose(-6.30e-3, 0.0);
    let g = m.search(&p).unwrap();
    let is_root = |c: &crate::geometry::ContactPoint| {
        c.contact_angle > FLANGE_CONTACT_ANGLE && c.contact_angle < FLANK_CONTACT_ANGLE
    };
    let root = |w: &crate::geometry::WheelContacts| w.valid().iter().any(is_root);
    assert!(
        !root(&g.wheels[LEFT]) && g.wheels[LEFT].points[0].contact_angle > FLANK_CONTACT_ANGLE,
        "rigid pose: {:?}",
        g.wheels[LEFT]
    );
    let (z, phi) = (g.height + 70e-6, g.roll - 1e-4);
    let r = m.search_at_roll(&p, phi).unwrap();
    assert!(root(&r.wheels[LEFT]), "at the actual roll: {:?}", r.wheels[LEFT]);
    let a: Vec<(f64, f64)> = approaches(&r, z, phi, LEFT)
        .into_iter()
        .filter(|x| x.1 > FLANGE_CONTACT_ANGLE && x.1 < FLANK_CONTACT_ANGLE)
        .collect();
    println!("root approach at the actual roll: {:.1} um", a[0].0 * 1e6);
    assert!(a[0].0 > 20e-6, "{a:?}");
    let t = TableWithSearch::new(
        Arc::new(ContactTable::build(&m, (-12e-3, 12e-3), 241, &[0.0]).unwrap()),
        Arc::new(m.clone()),
    );
    assert!(t.searches(&p));
    assert!(
        !t.searches(&pose(-5.0e-3, 0.0))
            && !t.searches(&pose(0.0, 0.0))
            && !t.searches(&pose(3.0e-3, 0.0))
    );
    let h = t.evaluate_at_roll(&p, phi);
    assert_eq!(h.roll, phi);
    assert!(root(&h.wheels[LEFT]), "table with search: {:?}", h.wheels[LEFT]);
}

/// The windowed search at roll (around the table's contacts on the flange-side wheel, the
/// other wheel whole) gives the whole-profile search's contacts, over -7 to -5 mm (root and
/// flank), with yaw, at rolls off the touching one.
#[test]
fn windowed_search_at_roll_equals_the_whole_scan() {
    let m = model(30.0);
    let t = ContactTable::build(&m, (-8e-3, 8e-3), 161, &[0.0, 4e-3]).unwrap();
    for k in 0..40 {
        let y = -7.0e-3 + k as f64 * 0.05e-3;
        for yaw in [0.0, 2.5e-3] {
            let p = pose(y, yaw);
            let mut g = t.evaluate(&p);
            g.wheels[RIGHT].count = 0;
            for dphi in [-1e-4, 0.0, 5e-5] {
                let full = m.search_at_roll(&p, g.roll + dphi).unwrap();
                let near = m.search_at_roll_near(&p, g.roll + dphi, &g.wheels).unwrap();
                assert!(g.wheels[LEFT].count > 0);
                // The same to round-off (a window's first probe starts its rail search afresh).
                let close = (full.height - near.height).abs() < 1e-12
                    && [LEFT, RIGHT].iter().all(|&side| {
                        let (a, b) = (full.wheels[side].valid(), near.wheels[side].valid());
                        a.len() == b.len()
                            && a.iter().zip(b).all(|(c, d)| {
                                (c.wheel_y - d.wheel_y).abs() < 1e-9
                                    && (c.separation - d.separation).abs() < 1e-12
                                    && (c.contact_angle - d.contact_angle).abs() < 1e-9
                            })
                    });
                assert!(close, "y {y} yaw {yaw} dphi {dphi}: {full:?} vs {near:?}");
            }
        }
    }
}

/// The vertical support of the flange-side wheel (sum over its contacts of approach^1.5
/// cos delta) of a wheelset held at a pressed pose and moved in y through the table with
/// search is continuous where the table hands over to the search: windows of 20 um (a new
/// held pose each: the touching pose at the window's centre, 60 um down and 0.025 mrad less
/// roll) over -7 to -5.5 mm in 0.1 um steps; no step above 2 % of the window's largest. The
/// step is the table's first-order roll step's error where the search takes over (next to the
/// root's vanishing minimum, where it is not second order): 0.7 and 1.2 % at cants 1:30 and
/// 1:40 with 0.025 mrad; 3.5 and 5.3 % with 0.1 mrad. In the R = 218 m run the wheelset sat
/// 0.01 mrad below the touching roll there.
#[test]
fn support_is_continuous_where_the_table_hands_over_to_the_search() {
    for cant in [30.0, 40.0] {
        let m = model(cant);
        let t = TableWithSearch::new(
            Arc::new(ContactTable::build(&m, (-8e-3, -4e-3), 41, &[0.0]).unwrap()),
            Arc::new(m.clone()),
        );
        let mut worst = (0.0f64, 0.0);
        let mut switches = 0;
        for w in 0..75 {
            let y0 = -7.0e-3 + w as f64 * 20e-6;
            let g0 = t.table.evaluate(&pose(y0 + 10e-6, 0.0));
            let (z, phi) = (g0.height + 60e-6, g0.roll - 2.5e-5);
            let mut last = None;
            let support: Vec<f64> = (0..=200)
                .map(|j| {
                    let p = pose(y0 + j as f64 * 0.1e-6, 0.0);
                    let s = t.searches(&p);
                    if last.is_some_and(|l| l != s) {
                        switches += 1;
                    }
                    last = Some(s);
                    vertical_support(&t.evaluate_at_roll(&p, phi), z, phi, LEFT)
                })
                .collect();
            let (step, at_j) = largest_relative_step(&support);
            assert!(step.is_finite(), "cant 1:{cant}: no support near y = {y0}");
            if step > worst.0 {
                worst = (step, y0 + at_j as f64 * 0.1e-6);
            }
        }
        println!(
            "cant 1:{cant}: {switches} hand-overs, largest step {:.2} % at y = {:.4} mm",
            100.0 * worst.0,
            worst.1 * 1e3
        );
        assert!(switches >= 1, "cant 1:{cant}: the sweep never reached the search");
        assert!(worst.0 < 0.02, "cant 1:{cant}: step {:.3} at y = {}", worst.0, worst.1);
    }
}

/// The approach the search at roll gives, a = P cos(delta) with P = z - D the vertical overlap
/// at the minimum of the vertical distance D, has the gradient the dynamics assumes (its
/// normal n = (0, -m sin delta, -cos delta) at the contact's lever arm: (m sin delta,
/// cos delta, the first-order step's roll coefficient)) plus the term the contact angle's
/// change adds, -P sin(delta) grad(delta). Central differences (1e-7 m, 1e-7 rad) of a and of
/// delta match that within 1 % of the gradient's size, on the tread, at the root (also where
/// the rigid pose lost it) and on the flank, pressed 70 um and off the touching roll. The
/// check holds only if the minimum is found exactly (wheel and rail parallel there). The second
/// term is what the Hertz springs along the normal leave out (multi-Hertz models do): it
/// reaches 14 % of the gradient at the near-conformal root at y = -6.3 mm, where the contact
/// angle turns by about 2 rad per mm of lateral motion, so there the contact forces are not
/// exactly conservative.
#[test]
fn search_at_roll_approach_gradient_is_the_normal_plus_the_angle_term() {
    let m = model(30.0);
    let at = |y: f64, z: f64, phi: f64, wheel_y: f64, side: usize| -> (f64, f64) {
        let r = m.search_at_roll(&pose(y, 0.0), phi).unwrap();
        let (k, c) = r.wheels[side]
            .valid()
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1.wheel_y - wheel_y).abs().total_cmp(&(b.1.wheel_y - wheel_y).abs()))
            .unwrap();
        (approaches(&r, z, phi, side)[k].0, c.contact_angle)
    };
    let (mut checked, mut largest_angle_term) = (0, 0.0f64);
    for (y, dphi) in
        [(-6.30e-3, -1e-4), (-6.29e-3, -1e-5), (-6.0e-3, 0.0), (-2.0e-3, 5e-5), (3.0e-3, -5e-5)]
    {
        let g = m.search(&pose(y, 0.0)).unwrap();
        let (z, phi) = (g.height + 70e-6, g.roll + dphi);
        let r = m.search_at_roll(&pose(y, 0.0), phi).unwrap();
        for side in [LEFT, RIGHT] {
            let sign = crate::geometry::placement::side_sign(side);
            for (k, c) in r.wheels[side].valid().iter().enumerate() {
                let (sd, cd) = c.contact_angle.sin_cos();
                let (ay, az) = c.arm(side, 0.75, phi);
                let normal = [sign * sd, cd, ay * cd - sign * sd * az];
                let overlap = approaches(&r, z, phi, side)[k].0 / cd;
                let h = 1e-7;
                let diff = |d: [f64; 3]| {
                    let (p, q) = (
                        at(y + d[0], z + d[1], phi + d[2], c.wheel_y, side),
                        at(y - d[0], z - d[1], phi - d[2], c.wheel_y, side),
                    );
                    ((p.0 - q.0) / (2.0 * h), (p.1 - q.1) / (2.0 * h))
                };
                let size = (normal[0] * normal[0] + normal[1] * normal[1]).sqrt();
                for (j, d) in [[h, 0.0, 0.0], [0.0, h, 0.0], [0.0, 0.0, h]].into_iter().enumerate()
                {
                    let (grad_a, grad_delta) = diff(d);
                    let angle_term = -overlap * sd * grad_delta;
                    largest_angle_term = largest_angle_term.max(angle_term.abs() / size);
                    let want = normal[j] + angle_term;
                    assert!((grad_a - want).abs() < 0.01 * size, "y {y} side {side} contact {:.2} mm (angle {:.2}), direction {j}: gradient {grad_a} vs {want} (normal {}, angle term {angle_term})", c.wheel_y * 1e3, c.contact_angle, normal[j]);
                }
                checked += 1;
            }
        }
    }
    println!(
        "{checked} contacts; largest angle term {:.1} % of the gradient",
        100.0 * largest_angle_term
    );
    assert!(checked >= 10, "{checked} contacts checked");
}

/// One wheel searched, the other moved from the rigid pose to first order
/// (`search_side_at_roll`, what the table with search does in hard flange contact): the searched
/// wheel's contacts are the whole search's at that roll (approaches within 10 nm: the heights
/// differ, and the vertical-to-normal factors of rail and wheel by round-off), and the moved
/// wheel's approaches match
/// the whole search's within the first-order step's error, below 0.5 um (1 % of a 60 um Hertz
/// approach) at 0.1 mrad from the touching roll, over -7 to -6 mm with yaw.
#[test]
fn one_wheel_searched_matches_both_searched() {
    let m = model(30.0);
    let mut worst = 0.0f64;
    for k in 0..20 {
        let y = -7.0e-3 + k as f64 * 0.05e-3;
        for yaw in [0.0, 2.5e-3] {
            let p = pose(y, yaw);
            let g = m.search(&p).unwrap();
            for dphi in [-1e-4, 0.0, 5e-5] {
                let phi = g.roll + dphi;
                let full = m.search_at_roll(&p, phi).unwrap();
                let side = m.search_side_at_roll(&p, phi, LEFT, &g.wheels[LEFT], &g).unwrap();
                let z = g.height + 60e-6;
                let (a, b) = (approaches(&full, z, phi, LEFT), approaches(&side, z, phi, LEFT));
                assert_eq!(a.len(), b.len(), "y {y} yaw {yaw} dphi {dphi}");
                for (x, w) in a.iter().zip(&b) {
                    assert!(
                        (x.0 - w.0).abs() < 1e-8 && (x.1 - w.1).abs() < 1e-9,
                        "y {y} yaw {yaw} dphi {dphi}: searched wheel {a:?} vs {b:?}"
                    );
                }
                let (a, b) = (approaches(&full, z, phi, RIGHT), approaches(&side, z, phi, RIGHT));
                let (amax, bmax) = (
                    a.iter().map(|x| x.0).fold(f64::MIN, f64::max),
                    b.iter().map(|x| x.0).fold(f64::MIN, f64::max),
                );
                worst = worst.max((amax - bmax).abs());
            }
        }
    }
    println!("moved wheel: largest approach difference {:.3} um", worst * 1e6);
    assert!(worst < 0.5e-6, "moved wheel's approach differs by {worst} m");
}
