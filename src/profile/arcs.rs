//! Profiles built from a chain of circular arcs and straight lines, each element tangent to the
//! next: the construction of the CHN60 rail head and the LMA and LM wheels from their published
//! arc definitions (centres, radii, tangent points).
//!
//! Coordinates here are millimetres in the project convention of [`super`] (y towards the field
//! side, z down for a rail, z = radius increase for a wheel). Each element is sampled so that
//! the chord between points is at most [`super::standard::POINT_SPACING_MM`]; every joint is a
//! point of the profile.

use super::standard::POINT_SPACING_MM;

/// A point or a vector (y, z) in mm.
pub type P2 = [f64; 2];

pub fn add(a: P2, b: P2) -> P2 {
    [a[0] + b[0], a[1] + b[1]]
}
pub fn sub(a: P2, b: P2) -> P2 {
    [a[0] - b[0], a[1] - b[1]]
}
pub fn scale(a: P2, k: f64) -> P2 {
    [a[0] * k, a[1] * k]
}
pub fn norm(a: P2) -> f64 {
    a[0].hypot(a[1])
}
pub fn unit(a: P2) -> P2 {
    scale(a, 1.0 / norm(a))
}
pub fn dot(a: P2, b: P2) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// One element of a profile chain, from its start point to its end point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Element {
    /// A circular arc about `centre` of radius `radius` from `from` to `to` (both on the
    /// circle), the shorter way round.
    Arc { centre: P2, radius: f64, from: P2, to: P2 },
    /// A straight line.
    Line { from: P2, to: P2 },
}

impl Element {
    pub fn start(&self) -> P2 {
        match *self {
            Element::Arc { from, .. } | Element::Line { from, .. } => from,
        }
    }
    pub fn end(&self) -> P2 {
        match *self {
            Element::Arc { to, .. } | Element::Line { to, .. } => to,
        }
    }

    /// Unit tangent (direction of travel) at the start (`at_end` false) or the end.
    pub fn tangent(&self, at_end: bool) -> P2 {
        match *self {
            Element::Line { from, to } => unit(sub(to, from)),
            Element::Arc { centre, from, to, .. } => {
                let p = if at_end { to } else { from };
                let r = sub(p, centre);
                // Perpendicular to the radius, oriented by the sense of rotation from -> to.
                let turn = cross(sub(from, centre), sub(to, centre)).signum();
                unit([-turn * r[1], turn * r[0]])
            }
        }
    }

    /// Points along the element, the start excluded, the end included.
    fn sample(&self) -> Vec<P2> {
        match *self {
            Element::Line { from, to } => {
                let n = ((norm(sub(to, from)) / POINT_SPACING_MM).ceil() as usize).max(1);
                (1..=n).map(|i| add(from, scale(sub(to, from), i as f64 / n as f64))).collect()
            }
            Element::Arc { centre, radius, from, to } => {
                let a0 = angle(sub(from, centre));
                let mut da = angle(sub(to, centre)) - a0;
                if da > std::f64::consts::PI {
                    da -= 2.0 * std::f64::consts::PI;
                } else if da < -std::f64::consts::PI {
                    da += 2.0 * std::f64::consts::PI;
                }
                let n = ((da.abs() * radius / POINT_SPACING_MM).ceil() as usize).max(1);
                (1..=n)
                    .map(|i| {
                        if i == n {
                            return to;
                        }
                        let a = a0 + da * i as f64 / n as f64;
                        add(centre, [radius * a.cos(), radius * a.sin()])
                    })
                    .collect()
            }
        }
    }
}

fn cross(a: P2, b: P2) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

fn angle(v: P2) -> f64 {
    v[1].atan2(v[0])
}

/// The points of a chain of elements (each starting where the previous one ends).
pub fn sample_chain(chain: &[Element]) -> Vec<P2> {
    let mut pts = vec![chain[0].start()];
    for e in chain {
        pts.extend(e.sample());
    }
    pts
}

/// The point where a circle about `centre` of radius `r` touches the circle about `other`
/// that it is internally tangent to (the smaller inside the larger): on the line of centres,
/// on the side of the smaller circle away from the larger one's centre.
pub fn internal_tangent_point(big: P2, r_big: f64, small: P2) -> P2 {
    add(big, scale(unit(sub(small, big)), r_big))
}

/// The centre at distance `dist` from `from` in the direction of `towards` (an approximate,
/// published centre): puts a circle's centre exactly on the line of centres of two tangent
/// circles, keeping the published direction.
pub fn centre_at(from: P2, dist: f64, towards: P2) -> P2 {
    add(from, scale(unit(sub(towards, from)), dist))
}

/// The points `p + t d` (|d| = 1) at distance `dist` from `c`, smallest t first: the
/// intersections of a line with a circle. None when the line misses the circle.
pub fn line_circle(p: P2, d: P2, c: P2, dist: f64) -> Option<[f64; 2]> {
    let w = sub(p, c);
    let b = dot(w, d);
    let disc = b * b - (dot(w, w) - dist * dist);
    (disc >= 0.0).then(|| [-b - disc.sqrt(), -b + disc.sqrt()])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Arc sampling: every point on the circle (within 1e-12 mm), chords at most the spacing,
    /// and the tangent at both ends perpendicular to the radius, oriented along the travel.
    #[test]
    fn arc_points_lie_on_the_circle_and_tangents_follow_the_travel() {
        let c = [1.0, 2.0];
        let e = Element::Arc { centre: c, radius: 10.0, from: [11.0, 2.0], to: [1.0, 12.0] };
        let pts = sample_chain(&[e]);
        for p in &pts {
            assert!((norm(sub(*p, c)) - 10.0).abs() < 1e-12);
        }
        for w in pts.windows(2) {
            assert!(norm(sub(w[1], w[0])) <= POINT_SPACING_MM + 1e-12);
        }
        // Counter-clockwise in (y, z): at (11, 2) the travel goes towards +z.
        let t0 = e.tangent(false);
        assert!((t0[0]).abs() < 1e-12 && (t0[1] - 1.0).abs() < 1e-12, "{t0:?}");
        let t1 = e.tangent(true);
        assert!((t1[0] + 1.0).abs() < 1e-12 && t1[1].abs() < 1e-12, "{t1:?}");
    }

    /// Line-circle intersections against the hand-solved case x^2 + y^2 = 25, y = 3: x = -4, 4.
    #[test]
    fn line_circle_intersections_by_hand() {
        let t = line_circle([-10.0, 3.0], [1.0, 0.0], [0.0, 0.0], 5.0).unwrap();
        assert!((t[0] - 6.0).abs() < 1e-12 && (t[1] - 14.0).abs() < 1e-12, "{t:?}");
        assert!(line_circle([-10.0, 6.0], [1.0, 0.0], [0.0, 0.0], 5.0).is_none());
    }
}
