//! The worn rail profile: each point of the rail profile moved by the local wear depth along the
//! profile normal, into the rail.
//!
//! Frame and sign. Points (y, z) in the rail profile's frame, in metres, y lateral, z DOWN (the
//! paper's frame). The material of the rail lies below its running surface (larger z). Wear
//! removes material, so a point moves along the INWARD normal (into the material) by the depth
//! d >= 0: on the crown, where the surface is level, its z grows by d. The inward normal is
//! chosen as the one with a positive z-component across the head, i.e. for a profile traversed
//! with growing y it is the tangent turned from +y towards +z; a profile traversed with
//! decreasing y is handled by the opposite turn.
//!
//! Normals from finite differences. At an interior point with neighbouring chords d- and d+
//! (lengths L-, L+) the tangent is d-/L-^2 + d+/L+^2: the unit chords weighted by 1/L, which is
//! exact for points on any circle however unevenly spaced (each chord leans off the tangent by
//! half its arc angle, theta/2, and sin(theta/2)/L = 1/(2R) on both sides), and second-order
//! accurate on a smooth curve. At an end point, the neighbour's tangent reflected about the end
//! chord (again exact on a circle).
//!
//! Folding. The worn polyline must keep its order: every worn segment must point the same way as
//! the unworn one (positive dot product), i.e. the arc length stays monotone. Otherwise (a depth
//! larger than the local radius of a convex part) the result is [`WearError::ProfileFold`].

use super::map::RailWearMap;
use super::{check_finite, check_non_negative, invalid, WearError};

type P = (f64, f64);

fn sub(a: P, b: P) -> P {
    (a.0 - b.0, a.1 - b.1)
}
fn dot(a: P, b: P) -> f64 {
    a.0 * b.0 + a.1 * b.1
}
fn scaled(a: P, f: f64) -> P {
    (a.0 * f, a.1 * f)
}
fn add(a: P, b: P) -> P {
    (a.0 + b.0, a.1 + b.1)
}

/// Unit tangent (direction of traversal) at every point, see the module notes.
fn tangents(points: &[P]) -> Vec<P> {
    let n = points.len();
    let chord = |i: usize| sub(points[i + 1], points[i]);
    let unit = |v: P| scaled(v, 1.0 / dot(v, v).sqrt());
    let mut t = vec![(0.0, 0.0); n];
    for (i, ti) in t.iter_mut().enumerate().take(n - 1).skip(1) {
        let (a, b) = (chord(i - 1), chord(i));
        *ti = unit(add(scaled(a, 1.0 / dot(a, a)), scaled(b, 1.0 / dot(b, b))));
    }
    let reflect = |t_next: P, c: P| {
        let u = unit(c);
        sub(scaled(u, 2.0 * dot(t_next, u)), t_next)
    };
    if n == 2 {
        t[0] = unit(chord(0));
        t[1] = t[0];
    } else {
        t[0] = reflect(t[1], chord(0));
        t[n - 1] = reflect(t[n - 2], chord(n - 2));
    }
    t
}

/// Checks the points: at least two, finite, no repeated consecutive point.
fn check_points(points: &[P]) -> Result<(), WearError> {
    if points.len() < 2 {
        return Err(invalid("rail profile point count", points.len() as f64, "at least 2"));
    }
    for (i, &(y, z)) in points.iter().enumerate() {
        check_finite(format_args!("rail profile point[{i}].y"), y)?;
        check_finite(format_args!("rail profile point[{i}].z"), z)?;
    }
    for i in 0..points.len() - 1 {
        let c = sub(points[i + 1], points[i]);
        if dot(c, c) == 0.0 {
            return Err(invalid(
                format!("distance between rail profile points {i} and {}", i + 1),
                0.0,
                "> 0 (no repeated points)",
            ));
        }
    }
    Ok(())
}

/// The inward unit normal (into the rail, z down) at each profile point.
pub fn inward_normals(points: &[P]) -> Result<Vec<P>, WearError> {
    check_points(points)?;
    let sign = if points[points.len() - 1].0 >= points[0].0 { 1.0 } else { -1.0 };
    Ok(tangents(points).into_iter().map(|(ty, tz)| (-sign * tz, sign * ty)).collect())
}

/// The worn profile: point i moved by `depths[i]` (m, >= 0) along the inward normal. Errors on
/// bad input and when the worn polyline would fold.
pub fn worn_profile(points: &[P], depths: &[f64]) -> Result<Vec<P>, WearError> {
    let normals = inward_normals(points)?;
    if depths.len() != points.len() {
        return Err(invalid(
            "wear depth count",
            depths.len() as f64,
            &format!("{} (one per point)", points.len()),
        ));
    }
    for (i, &d) in depths.iter().enumerate() {
        check_non_negative(format_args!("wear depth[{i}]"), d)?;
    }
    let worn: Vec<P> = points
        .iter()
        .zip(&normals)
        .zip(depths)
        .map(|((&p, &n), &d)| add(p, scaled(n, d)))
        .collect();
    for i in 0..points.len() - 1 {
        if dot(sub(worn[i + 1], worn[i]), sub(points[i + 1], points[i])) <= 0.0 {
            return Err(WearError::ProfileFold { index: i, y: points[i].0, depth: depths[i] });
        }
    }
    Ok(worn)
}

impl RailWearMap {
    /// The worn profile of `rail` in the section containing `s`: `points` (the unworn rail
    /// profile, y z-down, m, in the same lateral coordinate as the map) moved by
    /// [`RailWearMap::depth_at`] at each point's y.
    pub fn worn_rail_profile(
        &self,
        rail: usize,
        s: f64,
        points: &[P],
    ) -> Result<Vec<P>, WearError> {
        let depths = points
            .iter()
            .map(|&(y, _)| self.depth_at(rail, s, y))
            .collect::<Result<Vec<_>, _>>()?;
        worn_profile(points, &depths)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Points on a circle of radius r centred at (0, zc), at angles `angles` from the downward
    /// (+z) axis... measured so that angle 0 is the top (smallest z) when the centre is below.
    fn arc(r: f64, zc: f64, angles: &[f64], up: bool) -> Vec<P> {
        let s = if up { -1.0 } else { 1.0 };
        angles.iter().map(|&a| (r * a.sin(), zc + s * r * a.cos())).collect()
    }

    /// Uneven angles over +-0.15 rad (a crown +-45 mm wide at R = 300 mm).
    fn uneven_angles(n: usize) -> Vec<f64> {
        (0..n)
            .map(|i| {
                let u = i as f64 / (n - 1) as f64;
                -0.15 + 0.3 * (u + 0.3 * u * (1.0 - u) * (7.0 * u).sin())
            })
            .collect()
    }

    /// A uniform depth d on a convex circular crown of radius R (centre below the surface, the
    /// material inside) gives the concentric arc of radius R - d, every point within 1e-9 m,
    /// unevenly spaced points and both traversal directions.
    #[test]
    fn uniform_depth_on_crown_gives_concentric_arc() {
        let (r, d) = (0.3, 2.0e-4);
        let mut pts = arc(r, r, &uneven_angles(41), true);
        for _ in 0..2 {
            let worn = worn_profile(&pts, &vec![d; pts.len()]).unwrap();
            for (p, q) in pts.iter().zip(&worn) {
                let rad = (q.0 * q.0 + (q.1 - r).powi(2)).sqrt();
                assert!((rad - (r - d)).abs() < 1e-9, "radius {rad} at y {}", p.0);
                assert!(q.1 > p.1, "wear must move the crown down (z grows)");
            }
            pts.reverse();
        }
    }

    /// On a concave arc (a groove: centre above the surface, material outside the circle) the
    /// worn arc is concentric with radius R + d, within 1e-9 m.
    #[test]
    fn uniform_depth_on_groove_gives_larger_arc() {
        let (r, d) = (0.013, 1.0e-4);
        let pts: Vec<P> = arc(r, -r, &uneven_angles(31), false);
        let worn = worn_profile(&pts, &vec![d; pts.len()]).unwrap();
        for q in &worn {
            let rad = (q.0 * q.0 + (q.1 + r).powi(2)).sqrt();
            assert!((rad - (r + d)).abs() < 1e-9, "radius {rad}");
        }
    }

    /// On a straight inclined line (a 1:20 flank) the normal is exact and zero depth leaves the
    /// points unchanged (bit for bit).
    #[test]
    fn straight_line_and_zero_depth() {
        let pts: Vec<P> = (0..10).map(|i| (i as f64 * 1e-3, 0.05 * i as f64 * 1e-3)).collect();
        let n = inward_normals(&pts).unwrap();
        let len = (1.0f64 + 0.0025).sqrt();
        for v in &n {
            assert!(
                (v.0 - (-0.05 / len)).abs() < 1e-12 && (v.1 - 1.0 / len).abs() < 1e-12,
                "{v:?}"
            );
        }
        assert_eq!(worn_profile(&pts, &[0.0; 10]).unwrap(), pts);
    }

    /// Convergence study on an ellipse (semi-axes 30 and 10 mm, so the curvature varies 27-fold):
    /// the worn points against the exact offset p + d n(t) (d = 1 mm), for 41 and 81 points.
    /// The finite-difference normal is second order: doubling the points must cut the largest
    /// error (end points included) at least 3.5-fold, and with 81 points it is below 1 um
    /// (measured 2.2e-6 and 5.7e-7 m).
    #[test]
    fn normals_converge_at_second_order_on_an_ellipse() {
        let (a, b, d) = (0.03, 0.01, 1e-3);
        let mut errs = vec![];
        for n in [41usize, 81] {
            let ts: Vec<f64> = (0..n).map(|i| -1.0 + 2.0 * i as f64 / (n - 1) as f64).collect();
            let pts: Vec<P> = ts.iter().map(|&t| (a * t.sin(), b * (1.0 - t.cos()))).collect();
            let worn = worn_profile(&pts, &vec![d; n]).unwrap();
            let mut e = 0.0f64;
            for ((&t, p), q) in ts.iter().zip(&pts).zip(&worn) {
                let (ny, nz) = (-b * t.sin(), a * t.cos());
                let len = (ny * ny + nz * nz).sqrt();
                let exact = (p.0 + d * ny / len, p.1 + d * nz / len);
                e = e.max(((q.0 - exact.0).powi(2) + (q.1 - exact.1).powi(2)).sqrt());
            }
            errs.push(e);
        }
        assert!(errs[1] < errs[0] / 3.5, "not second order: {errs:?}");
        assert!(errs[1] < 1e-6, "{errs:?}");
    }

    /// A depth larger than the radius of a convex part folds the profile: reported as an
    /// error, not a tangled polyline.
    #[test]
    fn folding_is_an_error() {
        let r = 1.0e-3;
        let pts = arc(r, r, &uneven_angles(21), true);
        let e = worn_profile(&pts, &vec![2.5e-3; pts.len()]).unwrap_err();
        assert!(matches!(e, WearError::ProfileFold { .. }), "{e}");
        // the same depth on a gently curved crown is fine
        let pts = arc(0.3, 0.3, &uneven_angles(21), true);
        assert!(worn_profile(&pts, &vec![2.5e-3; pts.len()]).is_ok());
    }

    /// Bad input: too few points, repeated points, NaN, negative depth, wrong length.
    #[test]
    fn bad_profiles_are_errors() {
        let pts = vec![(0.0, 0.0), (1e-3, 0.0), (2e-3, 0.0)];
        assert!(worn_profile(&pts[..1], &[0.0]).is_err());
        assert!(worn_profile(&[(0.0, 0.0), (0.0, 0.0)], &[0.0, 0.0]).is_err());
        assert!(worn_profile(&[(0.0, 0.0), (f64::NAN, 0.0)], &[0.0, 0.0]).is_err());
        assert!(worn_profile(&pts, &[0.0, -1e-6, 0.0]).is_err());
        assert!(worn_profile(&pts, &[0.0, f64::NAN, 0.0]).is_err());
        assert!(worn_profile(&pts, &[0.0, 0.0]).is_err());
    }

    /// Reads the `y z` rows (mm) between `point.begin` and `point.end` of a SIMPACK profile,
    /// in metres; None (test skipped, with the message of
    /// [`crate::profile::test_data::reference_dir`]) when the reference profiles are absent.
    fn reference_rail() -> Option<Vec<P>> {
        let path = crate::profile::test_data::reference_dir()?.join("MBench_UIC60_v3.prr");
        let text =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut inside = false;
        let mut pts = vec![];
        for line in text.lines().map(str::trim) {
            if line.starts_with("point.begin") {
                inside = true;
            } else if line.starts_with("point.end") {
                break;
            } else if inside && !line.starts_with('!') && !line.is_empty() {
                let v: Vec<f64> = line.split_whitespace().filter_map(|x| x.parse().ok()).collect();
                pts.push((v[0] * 1e-3, v[1] * 1e-3));
            }
        }
        Some(pts)
    }

    /// The whole chain on the 60E1 (UIC60) reference rail, inclined 1:40: a pass of 21 strips
    /// deposited on the map, the worn profile from the map. Checks against independent
    /// computations of the removed cross-section: the shoelace area of the polygon between the
    /// unworn and the worn polylines equals the trapezoidal integral of depth along the unworn
    /// arc, relative 1e-4 (the offset-curve area differs from it by kappa d^2 / 2 per unit length
    /// and by the trapezoid's error on a depth varying over 0.8 mm with points about 0.3 mm
    /// apart; measured 1.1e-5), and the map's worn area (integral over y) relative 1e-3 (where
    /// the crown wears its slope stays below about 0.04, so d sigma / dy - 1 < 8e-4; measured
    /// 3.8e-5). No point moves upwards and the profile does not fold.
    #[test]
    fn worn_reference_rail_keeps_removed_area() {
        let Some(pts) = reference_rail() else { return };
        assert!(pts.len() > 400);
        let mut map = RailWearMap::new(crate::wear::WearMapParams::over(0.0, 1.0)).unwrap();
        let y: Vec<f64> = (0..21).map(|j| -2.0e-3 + (j as f64 - 10.0) * 0.8e-3).collect();
        let depth = (0..21)
            .map(|j| {
                let u = (j as f64 - 10.0) / 7.0;
                if u.abs() < 1.0 {
                    8e-6 * (1.0 - u * u)
                } else {
                    0.0
                }
            })
            .collect();
        let strips = crate::wear::StripDepths { y, depth, width: 0.8e-3 };
        map.deposit(0, 0.3, &strips, 1.0).unwrap();
        let worn = map.worn_rail_profile(0, 0.3, &pts).unwrap();
        let depths: Vec<f64> = pts.iter().map(|p| map.depth_at(0, 0.3, p.0).unwrap()).collect();
        let mut ring: Vec<P> = pts.clone();
        ring.extend(worn.iter().rev());
        let shoelace = 0.5
            * (0..ring.len())
                .map(|i| {
                    let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
                    a.0 * b.1 - b.0 * a.1
                })
                .sum::<f64>()
                .abs();
        let along_arc: f64 = (0..pts.len() - 1)
            .map(|i| {
                let c = sub(pts[i + 1], pts[i]);
                0.5 * (depths[i] + depths[i + 1]) * dot(c, c).sqrt()
            })
            .sum();
        let map_area = map.worn_area(0, 0).unwrap();
        assert!((shoelace - along_arc).abs() < 1e-4 * along_arc, "{shoelace:e} vs {along_arc:e}");
        assert!((shoelace - map_area).abs() < 1e-3 * map_area, "{shoelace:e} vs map {map_area:e}");
        for (p, q) in pts.iter().zip(&worn) {
            assert!(q.1 >= p.1, "a worn point moved up at y = {}", p.0);
        }
        eprintln!(
            "removed area: polygon {shoelace:e}, along arc {along_arc:e}, map {map_area:e} m^2"
        );
    }
}
