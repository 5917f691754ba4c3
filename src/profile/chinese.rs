//! The Chinese profiles of the paper's vehicle and track, generated from their published arc
//! definitions (centres, radii, tangent points; no coordinates copied):
//! - CHN60 (60 kg/m, GB 2585 / TB/T 2344) rail head: crown R300, R80, R13, 1:20 flank;
//! - LMA wheel (TB/T 449-2016): flange back R25, flange top R12, flange face R15, a 70 degree
//!   flank, flange root R14, tread R90 and R450, 1:40 and 1:15 lines, 45 degree chamfer;
//! - LM wheel (TB/T 449-2003, the paper's wheel), **approximate**: the only public figures are
//!   a digitised copy whose flange arcs are not exact circles (flange top R12, face about R20,
//!   flank about 69.6 degrees, root about R14, tread R100 and R380, convex R150 beyond).
//!
//! The standards are not freely published. The figures are least-squares fits of public data
//! sets; as printed they leave steps of 0.01-0.04 mm at some tangent points, and a profile with
//! steps makes the contact geometry jump. So every chain here is made exactly tangent: radii and
//! the anchoring centre are kept, each next centre is put on the line of centres at the sum or
//! difference of the radii, in the published direction (see [`super::arcs`]). What each
//! construction keeps and what it derives is said at each profile. `docs/profiles.md` lists
//! the figures and their sources.
//!
//! Frames: the wheels are defined with y = 0 at the nominal rolling circle, 70 mm from the
//! inner face, y towards the field side and z towards the flange tip, i.e. the radius increase:
//! the project's wheel convention once z is shifted so that z(0) = 0. The rail is defined with
//! z up from the crown top; the project's rail convention is z down, so z changes sign.

use super::arcs::{
    centre_at, dot, internal_tangent_point, line_circle, sample_chain, scale, sub, Element, P2,
};
use super::{Profile, ProfileKind, ProfileSide};

/// CHN60: crown radius and the (radius, tangent point y) of the R300 and R80 arcs; the R13
/// arc ends where it is tangent to the 1:20 flank (at y = 35.394 mm, 14.19 mm below the top).
const CHN60_ARCS: [(f64, f64); 2] = [(300.0, 10.0399), (80.0, 25.3299)];
/// CHN60 gauge-corner radius (mm).
const CHN60_CORNER_RADIUS: f64 = 13.0;
/// Depth (mm) to which the 1:20 flank is generated (the same as for 60E1).
const CHN60_FLANK_DEPTH: f64 = 37.0;

/// The elements of half a CHN60 head (y >= 0), project convention (z down), from the crown top.
/// Kept: the radii, the crown centre (0, 300) and the tangent points y = 10.0399 and 25.3299;
/// derived: the R80 and R13 centres on the lines of centres (R80 (7.3626, 80.1232), R13
/// (22.4102, 14.8349)), the R13 end at its tangency with the 1:20 flank.
pub fn chn60_half_chain() -> Vec<Element> {
    let mut chain = vec![];
    let mut centre = [0.0, CHN60_ARCS[0].0];
    let mut start: P2 = [0.0, 0.0];
    for (k, &(r, y_end)) in CHN60_ARCS.iter().enumerate() {
        if k > 0 {
            centre = centre_at(start, r, centre);
        }
        let end = [y_end, centre[1] - (r * r - (y_end - centre[0]).powi(2)).sqrt()];
        chain.push(Element::Arc { centre, radius: r, from: start, to: end });
        start = end;
    }
    // Gauge corner: tangent to the R80 at its end; it ends where its tangent is the flank's
    // (dy, dz) ~ (1/20, 1), i.e. at the angle atan(20) from the upward direction.
    let r = CHN60_CORNER_RADIUS;
    let centre = centre_at(start, r, centre);
    let a = 20.0f64.atan();
    let end = [centre[0] + r * a.sin(), centre[1] - r * a.cos()];
    chain.push(Element::Arc { centre, radius: r, from: start, to: end });
    let depth = CHN60_FLANK_DEPTH - end[1];
    chain.push(Element::Line { from: end, to: [end[0] + depth / 20.0, CHN60_FLANK_DEPTH] });
    chain
}

/// The CHN60 rail head, upright (no cant), origin at the crown top, symmetric.
pub fn rail_chn60() -> Profile {
    let half = sample_chain(&chn60_half_chain());
    let mut pts: Vec<P2> = half.iter().skip(1).rev().map(|p| [-p[0], p[1]]).collect();
    pts.extend(half.iter().copied());
    profile_from_mm("CHN60", ProfileKind::Rail, &pts)
}

/// A wheel's chain with the z shift that puts z(0) = 0 (the nominal rolling circle).
pub struct WheelChain {
    pub elements: Vec<Element>,
    /// Added to every z of the definition's frame: minus the definition's z at y = 0.
    pub z_shift: f64,
}

/// z of the lower branch (towards smaller z) of a circle at lateral coordinate y: on a wheel's
/// concave tread arc, whose centre lies on the rail side (larger z).
fn lower_branch(centre: P2, r: f64, y: f64) -> f64 {
    centre[1] - (r * r - (y - centre[0]).powi(2)).sqrt()
}

/// The flange back of both wheels: an R25 arc, vertical at the inner face y = -70 (so its
/// centre is at y = -45), internally tangent to the flange top R12 about `tip_centre`.
fn flange_back(tip_centre: P2) -> (P2, P2, Element) {
    let dy: f64 = tip_centre[0] + 45.0;
    let c1 = [-45.0, tip_centre[1] - (13.0f64 * 13.0 - dy * dy).sqrt()];
    let t12 = internal_tangent_point(c1, 25.0, tip_centre);
    (c1, t12, Element::Arc { centre: c1, radius: 25.0, from: [-70.0, c1[1]], to: t12 })
}

/// LMA (TB/T 449-2016). Kept: the flange top R12 centre (-54, 16) (flange height 28 mm), the
/// radii, the flank angle 70 degrees and the published directions of the centres; derived:
/// the flange back's centre height (6.619 for 6.62), the R15 centre on the line of centres,
/// the flank's ends, the R14 centre on the flank's normal nearest its published
/// (-24.90, 16.86), the R90 and R450 centres on the lines of centres, the 1:40 line from the
/// R450's tangency (y = 4.25). The 1:40 -> 1:15 break at y = 30 and the 45 degree chamfer
/// from y = 60 to 65 are corners in the definition and stay corners (outside any contact).
pub fn lma_chain() -> WheelChain {
    let c2 = [-54.0, 16.0];
    let (_, t12, back) = flange_back(c2);
    let c3 = centre_at(c2, 3.0, [-54.36, 13.02]);
    let t23 = internal_tangent_point(c3, 15.0, c2);
    let th = 70f64.to_radians();
    let (d, n) = ([th.cos(), -th.sin()], [th.sin(), th.cos()]);
    let t34 = [c3[0] + 15.0 * n[0], c3[1] + 15.0 * n[1]];
    // Root centre: on the flank's normal at distance 14 (rail side), nearest the published one.
    let along = dot(sub(sub([-24.90, 16.86], scale(n, 14.0)), t34), d);
    let t45 = [t34[0] + along * d[0], t34[1] + along * d[1]];
    let c5 = [t45[0] + 14.0 * n[0], t45[1] + 14.0 * n[1]];
    let c6 = centre_at(c5, 76.0, [-5.5, 90.35]);
    let t56 = internal_tangent_point(c6, 90.0, c5);
    let c7 = centre_at(c6, 360.0, [15.5, 449.73]);
    let t67 = internal_tangent_point(c7, 450.0, c6);
    let b = -(1.0f64 / 40.0).atan();
    let t78 = [c7[0] + 450.0 * b.sin(), c7[1] - 450.0 * b.cos()];
    let p30 = [30.0, t78[1] - (30.0 - t78[0]) / 40.0];
    let p60 = [60.0, p30[1] - 30.0 / 15.0];
    let p65 = [65.0, p60[1] - 5.0];
    let elements = vec![
        back,
        Element::Arc { centre: c2, radius: 12.0, from: t12, to: t23 },
        Element::Arc { centre: c3, radius: 15.0, from: t23, to: t34 },
        Element::Line { from: t34, to: t45 },
        Element::Arc { centre: c5, radius: 14.0, from: t45, to: t56 },
        Element::Arc { centre: c6, radius: 90.0, from: t56, to: t67 },
        Element::Arc { centre: c7, radius: 450.0, from: t67, to: t78 },
        Element::Line { from: t78, to: p30 },
        Element::Line { from: p30, to: p60 },
        Element::Line { from: p60, to: p65 },
    ];
    WheelChain { elements, z_shift: -lower_branch(c7, 450.0, 0.0) }
}

/// Inclination of the LM flank (the steepest part of the flange face), degrees.
pub const LM_FLANK_DEGREES: f64 = 69.6;
/// LM flange thickness (mm), measured 12 mm above the datum from the inner face (y = -70).
pub const LM_FLANGE_THICKNESS: f64 = 32.37;

/// LM (TB/T 449-2003), approximate. Kept: the flange top R12 centre (-54, 15.69), the tread
/// R100 centre (0, 100.21), the radii R12, R20, R14, R100, R380 and R150 and the flank angle
/// 69.6 degrees. Chosen here to close the gaps (the published figures do not give them): the
/// flank line's position is the one that gives the published flange thickness, 32.37 mm from
/// the inner face at z = 12 mm (there the face is already on the root arc, so the line is
/// found by a secant iteration); the face R20 is tangent to the R12 and to the flank; the root
/// R14 is tangent to the flank and to the R100; the flange back is an R25 arc vertical at the
/// inner face, as the LMA's. Derived: the R380 centre on the line of centres in its published
/// direction (25.0, 379.09), the R150 centre below the R380's lowest point (both horizontal
/// there); the profile ends at y = 60 on the R150.
pub fn lm_chain() -> WheelChain {
    let target = -70.0 + LM_FLANGE_THICKNESS;
    let miss = |y: f64| lm_face_at_12(&lm_chain_through(y)) - target;
    let (mut a, mut b) = (target, target - 0.1);
    let (mut fa, mut fb) = (miss(a), miss(b));
    for _ in 0..30 {
        if fb.abs() < 1e-12 || fb == fa {
            break;
        }
        let c = b - fb * (b - a) / (fb - fa);
        (a, fa) = (b, fb);
        (b, fb) = (c, miss(c));
    }
    lm_chain_through(b)
}

/// y (mm) where the flange face of an LM chain passes 12 mm above the y = 0 tread point (the
/// thickness is measured from there): on the flank line or on the root arc (elements 3 and 4).
fn lm_face_at_12(chain: &WheelChain) -> f64 {
    let z12 = 12.0 - chain.z_shift;
    match (chain.elements[3], chain.elements[4]) {
        (Element::Line { from, to }, _) if to[1] <= z12 => {
            from[0] + (to[0] - from[0]) * (from[1] - z12) / (from[1] - to[1])
        }
        (_, Element::Arc { centre, radius, .. }) => {
            centre[0] - (radius * radius - (z12 - centre[1]).powi(2)).sqrt()
        }
        _ => unreachable!("LM elements 3 and 4 are the flank line and the root arc"),
    }
}

/// The LM chain with its flank line through y_flank at 12 mm above the y = 0 tread point.
fn lm_chain_through(y_flank: f64) -> WheelChain {
    let c6 = [0.0, 100.21];
    let c7 = centre_at(c6, 280.0, [25.0, 379.09]);
    let z_shift = -lower_branch(c7, 380.0, 0.0);
    let c2 = [-54.0, 15.69];
    let (_, t12, back) = flange_back(c2);
    let th = LM_FLANK_DEGREES.to_radians();
    let (d, n) = ([th.cos(), -th.sin()], [th.sin(), th.cos()]);
    let f = [y_flank, 12.0 - z_shift];
    // Face R20: its centre 20 mm inside the flank line and 8 mm from the R12 centre; of the two
    // such centres, the one towards the tread (larger parameter along the flank).
    let off = sub(f, scale(n, 20.0));
    let t = line_circle(off, d, c2, 8.0).expect("the LM face arc meets the flange top")[1];
    let c3 = [off[0] + t * d[0], off[1] + t * d[1]];
    let t23 = internal_tangent_point(c3, 20.0, c2);
    let t34 = [c3[0] + 20.0 * n[0], c3[1] + 20.0 * n[1]];
    // Root R14: 14 mm outside the flank line, 86 mm from the R100 centre; the solution near the
    // thickness point.
    let off = [f[0] + 14.0 * n[0], f[1] + 14.0 * n[1]];
    let s = line_circle(off, d, c6, 86.0).expect("the LM root arc meets the tread")[1];
    let t45 = [f[0] + s * d[0], f[1] + s * d[1]];
    let c5 = [off[0] + s * d[0], off[1] + s * d[1]];
    let t56 = internal_tangent_point(c6, 100.0, c5);
    let t67 = internal_tangent_point(c7, 380.0, c6);
    let t78 = [c7[0], c7[1] - 380.0];
    let c8 = [c7[0], t78[1] - 150.0];
    let end = [60.0, c8[1] + (150.0f64 * 150.0 - (60.0 - c8[0]).powi(2)).sqrt()];
    let elements = vec![
        back,
        Element::Arc { centre: c2, radius: 12.0, from: t12, to: t23 },
        Element::Arc { centre: c3, radius: 20.0, from: t23, to: t34 },
        Element::Line { from: t34, to: t45 },
        Element::Arc { centre: c5, radius: 14.0, from: t45, to: t56 },
        Element::Arc { centre: c6, radius: 100.0, from: t56, to: t67 },
        Element::Arc { centre: c7, radius: 380.0, from: t67, to: t78 },
        Element::Arc { centre: c8, radius: 150.0, from: t78, to: end },
    ];
    WheelChain { elements, z_shift }
}

/// The wheel profile of a chain: sampled, shifted so that z(0) = 0, in metres.
fn wheel_from_chain(name: &str, chain: &WheelChain) -> Profile {
    let pts: Vec<P2> =
        sample_chain(&chain.elements).iter().map(|p| [p[0], p[1] + chain.z_shift]).collect();
    profile_from_mm(name, ProfileKind::Wheel, &pts)
}

/// The LMA wheel profile, y = -70..65 mm.
pub fn lma() -> Profile {
    wheel_from_chain("LMA", &lma_chain())
}

/// The LM wheel profile (approximate, see [`lm_chain`]), y = -70..60 mm.
pub fn lm() -> Profile {
    wheel_from_chain("LM", &lm_chain())
}

fn profile_from_mm(name: &str, kind: ProfileKind, pts: &[P2]) -> Profile {
    let y = pts.iter().map(|p| p[0] * 1e-3).collect();
    let z = pts.iter().map(|p| p[1] * 1e-3).collect();
    Profile::from_points(name, kind, ProfileSide::Either, y, z, &[])
        .unwrap_or_else(|e| panic!("the {name} definition yields a valid profile: {e}"))
}

#[cfg(test)]
#[path = "chinese_tests.rs"]
mod tests;
