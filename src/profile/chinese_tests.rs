//! The generated Chinese profiles against their arc definitions: every point on its element,
//! every joint tangent, the published tangent points, flange heights and thicknesses.

use super::*;
use crate::profile::arcs::norm;

/// Points (mm) of `p` with `y` in [y0, y1], shifted back by `dz` into the definition's frame.
fn points_between(p: &Profile, y0: f64, y1: f64, dz: f64) -> Vec<P2> {
    p.y.iter()
        .zip(&p.z)
        .map(|(y, z)| [y * 1e3, z * 1e3 - dz])
        .filter(|q| q[0] >= y0.min(y1) - 1e-9 && q[0] <= y0.max(y1) + 1e-9)
        .collect()
}

/// Distance (mm) of a point from an element's curve (the circle or the infinite line).
fn off_element(e: &Element, q: P2) -> f64 {
    match *e {
        Element::Arc { centre, radius, .. } => (norm(sub(q, centre)) - radius).abs(),
        Element::Line { from, to } => {
            let d = sub(to, from);
            ((q[0] - from[0]) * d[1] - (q[1] - from[1]) * d[0]).abs() / norm(d)
        }
    }
}

/// Every generated point lies on its element within 1 um, at least 2 points per element; the
/// returned count is the number of points checked.
fn assert_points_on_chain(p: &Profile, chain: &[Element], dz: f64) -> usize {
    let mut checked = 0;
    for (k, e) in chain.iter().enumerate() {
        let pts = points_between(p, e.start()[0], e.end()[0], dz);
        assert!(pts.len() >= 2, "{}: element {k} has {} points", p.name, pts.len());
        for q in &pts {
            let off = off_element(e, *q);
            assert!(off < 1e-3, "{}: element {k} {e:?}: point {q:?} {off} mm off", p.name);
        }
        checked += pts.len();
    }
    checked
}

/// Joints: each element starts where the previous one ends (1e-12 mm) and, except at the
/// listed corner joints, with the same tangent (1e-9 rad).
fn assert_tangent_chain(name: &str, chain: &[Element], corners: &[usize]) {
    for k in 1..chain.len() {
        let gap = norm(sub(chain[k].start(), chain[k - 1].end()));
        assert!(gap < 1e-12, "{name}: gap {gap} mm at joint {k}");
        let (a, b) = (chain[k - 1].tangent(true), chain[k].tangent(false));
        let kink = (a[0] * b[1] - a[1] * b[0]).atan2(a[0] * b[0] + a[1] * b[1]).abs();
        if corners.contains(&k) {
            assert!(kink > 1e-3, "{name}: joint {k} was to be a corner");
        } else {
            assert!(kink < 1e-9, "{name}: joint {k} kinks by {kink} rad");
        }
    }
}

/// CHN60: points on the arcs and the flank within 1 um, the chain tangent, the derived centres
/// and tangent points as the definition gives them (R80 centre (7.3626, 80.1232), R13
/// (22.4102, 14.8349), flank from y = 35.394 at 14.19 mm below the top; to the printed digits),
/// the head width 70.79 mm at the flank tangent and 70.97 mm at 16 mm below the top (0.01 mm).
#[test]
fn chn60_follows_its_arc_table() {
    let chain = chn60_half_chain();
    let p = rail_chn60();
    assert!(assert_points_on_chain(&p, &chain, 0.0) > 100);
    assert_tangent_chain("CHN60", &chain, &[]);
    let centre = |k: usize| match chain[k] {
        Element::Arc { centre, .. } => centre,
        _ => panic!("element {k} is an arc"),
    };
    let close = |a: f64, b: f64, tol: f64| (a - b).abs() < tol;
    assert!(close(centre(1)[0], 7.3626, 1e-4) && close(centre(1)[1], 80.1232, 1e-4));
    assert!(close(centre(2)[0], 22.4102, 1e-4) && close(centre(2)[1], 14.8349, 1e-4));
    let flank = chain[3].start();
    assert!(close(flank[0], 35.394, 1e-3) && close(flank[1], 14.19, 5e-3), "{flank:?}");
    assert!(close(2.0 * flank[0], 70.79, 0.01));
    // Width at 16 mm below the top: bisection for z(y) = 16 mm on the field-side half.
    let (mut lo, mut hi) = (0.030, 0.0369);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if p.z_at(mid).unwrap() < 0.016 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let width16 = 2.0 * lo * 1e3;
    assert!(close(width16, 70.97, 0.01), "width at 16 mm: {width16}");
}

/// Flange height (tip over the y = 0 point) and thickness (inner face y = -70 to the flange
/// face at z = 12 mm) of a wheel, mm.
fn flange_height_and_thickness(p: &Profile) -> (f64, f64) {
    let tip = p.z.iter().copied().fold(f64::MIN, f64::max) * 1e3;
    let height = tip - p.z_at(0.0).expect("y = 0 on the profile") * 1e3;
    // The face: from the tip towards the tread, where z falls through 12 mm.
    let itip = p.z.iter().position(|&z| z * 1e3 == tip).expect("the tip is a point");
    let k = (itip..p.z.len()).find(|&i| p.z[i] * 1e3 < 12.0).expect("the face reaches 12 mm");
    let (y0, z0, y1, z1) = (p.y[k - 1], p.z[k - 1], p.y[k], p.z[k]);
    let y12 = y0 + (y1 - y0) * (0.012 - z0) / (z1 - z0);
    (height, y12 * 1e3 + 70.0)
}

/// LMA: points on their elements within 1 um, every joint tangent but the two corners of the
/// definition (1:40 -> 1:15 at y = 30, chamfer at 60); the derived ends as published (flank
/// y = -40.27 to -38.05, R90 from -28.47 to -10.75, 1:40 from 4.25: 0.01 mm, the published
/// digits), flange height 28.0 and thickness 32.0 mm (0.1 mm).
#[test]
fn lma_follows_its_arc_table() {
    let chain = lma_chain();
    let p = lma();
    assert!(assert_points_on_chain(&p, &chain.elements, chain.z_shift) > 200);
    assert_tangent_chain("LMA", &chain.elements, &[8, 9]);
    let ys: Vec<f64> = chain.elements.iter().map(|e| e.start()[0]).collect();
    for (k, want) in [(3, -40.27), (4, -38.05), (5, -28.47), (6, -10.75), (7, 4.25)] {
        assert!((ys[k] - want).abs() < 0.01, "LMA joint {k} at y = {} (published {want})", ys[k]);
    }
    let (h, t) = flange_height_and_thickness(&p);
    eprintln!("LMA: flange height {h:.3} mm, thickness {t:.3} mm, joints at y {ys:.3?}");
    assert!((h - 28.0).abs() < 0.1 && (t - 32.0).abs() < 0.1, "LMA: height {h}, thickness {t}");
}

/// LM (approximate): points on their elements within 1 um, every joint tangent; flange height
/// 27.79 mm over the y = 0 tread point and thickness 32.37 mm (0.1 mm, the definition's
/// figures), the tread slope at y = 0 about 1:15 (within 10 %), the R100 tread from about
/// y = -28 to -9 (within 1.5 mm: the published figures say "about" and the root's tangency is
/// this construction's choice; it comes out at -29.05 and -8.93).
#[test]
fn lm_follows_its_arc_table() {
    let chain = lm_chain();
    let p = lm();
    assert!(assert_points_on_chain(&p, &chain.elements, chain.z_shift) > 200);
    assert_tangent_chain("LM", &chain.elements, &[]);
    let (h, t) = flange_height_and_thickness(&p);
    let ys: Vec<f64> = chain.elements.iter().map(|e| e.start()[0]).collect();
    eprintln!("LM: flange height {h:.3} mm, thickness {t:.3} mm, joints at y {ys:.3?}");
    assert!((h - 27.79).abs() < 0.1 && (t - 32.37).abs() < 0.1, "LM: height {h}, thickness {t}");
    let s0 = p.param_at_y(0.0).unwrap();
    let slope = -p.at(s0).dz / p.at(s0).dy;
    assert!((slope * 15.0 - 1.0).abs() < 0.1, "LM: slope at y = 0 is 1:{}", 1.0 / slope);
    let (a, b) = (chain.elements[5].start()[0], chain.elements[5].end()[0]);
    assert!((a + 28.0).abs() < 1.5 && (b + 9.0).abs() < 1.5, "LM: R100 from {a} to {b}");
}
