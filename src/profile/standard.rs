//! The standard profiles, generated from their published definitions (no coordinates copied):
//! - S1002 wheel: the piecewise definition of EN 13715 / UIC 510-2 (sections A-H: two
//!   polynomials, a line and circular arcs), coefficients as published in the standard
//!   (tabulated, e.g., by H. Netter, DLR Oberpfaffenhofen).
//! - 60E1 (UIC60) rail head, EN 13674-1: crown R300 to |y| = 10.5 mm, R80 to 25.988 mm, R13 to
//!   36.0 mm, then the 1:20 flank (each arc tangent to the previous one).
//!
//! Both in the project convention (see [`super`]): mm in the definitions, m in the profile.

use super::{Profile, ProfileKind, ProfileSide};

/// Target point spacing along the curve (mm) of the generated profiles.
pub const POINT_SPACING_MM: f64 = 0.25;

/// The S1002 function F(S) (mm): wheel radius increase over the tread datum at lateral
/// coordinate S (mm, from the tread datum, positive towards the field side; the back of the
/// flange at S = -70). EN 13715 annex / UIC 510-2 section definitions A..H.
pub fn s1002_f(s: f64) -> f64 {
    let arc = |a: f64, b: f64, c: f64| a + (b * b - (s + c) * (s + c)).max(0.0).sqrt();
    if s >= S1002_BOUNDS[7] {
        // Section A: line.
        1.364323640 - 0.066666667 * s
    } else if s >= S1002_BOUNDS[6] {
        // Section B: 8th-degree polynomial (tread).
        let c = [
            0.0,
            -3.358537058e-02,
            1.565681624e-03,
            -2.810427944e-05,
            5.844240864e-08,
            -1.562379023e-08,
            5.309217349e-15,
            -5.957839843e-12,
            2.646656573e-13,
        ];
        c.iter().rev().fold(0.0, |acc, &k| acc * s + k)
    } else if s >= S1002_BOUNDS[5] {
        // Section C: 7th-degree polynomial (flange root).
        let c = [
            -4.320221063e+03,
            -1.038384026e+03,
            -1.065501873e+02,
            -6.051367875,
            -2.054332446e-01,
            -4.169739389e-03,
            -4.687195829e-05,
            -2.252755540e-07,
        ];
        c.iter().rev().fold(0.0, |acc, &k| acc * s + k)
    } else if s >= S1002_BOUNDS[4] {
        // Section D: arc R13 (concave).
        16.446 - (13.0f64 * 13.0 - (s + 26.210665).powi(2)).max(0.0).sqrt()
    } else if s >= S1002_BOUNDS[3] {
        // Section E: line (flange flank).
        -93.576667419 - 2.747477419 * s
    } else if s >= S1002_BOUNDS[2] {
        // Section F: arc R20.
        arc(8.834924130, 20.0, 58.558326413)
    } else if s >= S1002_BOUNDS[1] {
        // Section G: arc R12 (flange tip).
        arc(16.0, 12.0, 55.0)
    } else {
        // Section H: arc R20.5 (back of flange).
        arc(9.519259302, 20.5, 49.5)
    }
}

/// Section boundaries of S1002 (mm), from the back of the flange to the field side end.
pub const S1002_BOUNDS: [f64; 9] = [
    -70.0,
    -62.764705882,
    -49.662510381,
    -39.764473993,
    -38.426669071,
    -35.0,
    -26.0,
    32.15796,
    60.0,
];

/// The S1002 wheel profile, S = -70..60 mm, points about [`POINT_SPACING_MM`] apart along the
/// curve (denser where the flange back turns vertical), every section boundary a point.
pub fn s1002() -> Profile {
    let (mut y, mut z) = (vec![], vec![]);
    for w in S1002_BOUNDS.windows(2) {
        let (a, b) = (w[0], w[1]);
        let mut s = a;
        while s < b - 1e-9 {
            y.push(s * 1e-3);
            z.push(s1002_f(s) * 1e-3);
            // Step so that the chord is about POINT_SPACING_MM: dS = ds / sqrt(1 + F'^2).
            let h = 1e-5;
            let slope = (s1002_f((s + h).min(b)) - s1002_f(s)) / ((s + h).min(b) - s);
            let step = (POINT_SPACING_MM / (1.0 + slope * slope).sqrt()).max(2e-4);
            s = if s + step > b - 0.3 * step { b } else { s + step };
        }
    }
    y.push(S1002_BOUNDS[8] * 1e-3);
    z.push(s1002_f(S1002_BOUNDS[8]) * 1e-3);
    Profile::from_points("S1002", ProfileKind::Wheel, ProfileSide::Either, y, z, &[])
        .expect("the S1002 definition yields a valid profile")
}

/// 60E1 tangent points and radii (mm): crown R300 to 10.5, R80 to 25.988, R13 to 36.0.
const RAIL_60E1_ARCS: [(f64, f64); 3] = [(300.0, 10.5), (80.0, 25.988), (13.0, 36.0)];
/// Depth (mm) to which the 1:20 flank is generated.
pub const RAIL_60E1_FLANK_DEPTH: f64 = 37.0;

/// Half of the 60E1 head (y >= 0) as (y, z) in mm, from the crown top outwards: the arcs'
/// centres follow from tangency (each centre lies on the previous arc's normal at the
/// tangent point).
fn rail_60e1_half() -> Vec<(f64, f64)> {
    let mut pts = vec![(0.0, 0.0)];
    // Current arc centre and radius; crown centre straight below the top.
    let (mut cy, mut cz) = (0.0, RAIL_60E1_ARCS[0].0);
    let mut start = (0.0f64, 0.0f64);
    for (k, &(r, y_end)) in RAIL_60E1_ARCS.iter().enumerate() {
        if k > 0 {
            // New centre on the line from the tangent point to the old centre, at distance r.
            let rp = RAIL_60E1_ARCS[k - 1].0;
            cy = start.0 + r * (cy - start.0) / rp;
            cz = start.1 + r * (cz - start.1) / rp;
        }
        let end = (y_end, cz - (r * r - (y_end - cy).powi(2)).sqrt());
        // Angles from the centre (measured from the upward direction -z).
        let a0 = (start.0 - cy).atan2(cz - start.1);
        let a1 = (end.0 - cy).atan2(cz - end.1);
        let n = (((a1 - a0) * r / POINT_SPACING_MM).ceil() as usize).max(1);
        for i in 1..=n {
            let a = a0 + (a1 - a0) * i as f64 / n as f64;
            pts.push((cy + r * a.sin(), cz - r * a.cos()));
        }
        start = end;
    }
    // 1:20 flank: y grows by 1 for 20 down.
    let (y0, z0) = start;
    let len = RAIL_60E1_FLANK_DEPTH - z0;
    let n = ((len / POINT_SPACING_MM).ceil() as usize).max(1);
    for i in 1..=n {
        let dz = len * i as f64 / n as f64;
        pts.push((y0 + dz / 20.0, z0 + dz));
    }
    pts
}

/// The 60E1 rail head, upright (no cant), origin at the crown top, y from the gauge-side flank
/// to the field-side flank (symmetric).
pub fn rail_60e1() -> Profile {
    let half = rail_60e1_half();
    let mut pts: Vec<(f64, f64)> = half.iter().skip(1).rev().map(|&(y, z)| (-y, z)).collect();
    pts.extend(half.iter().copied());
    let y = pts.iter().map(|p| p.0 * 1e-3).collect();
    let z = pts.iter().map(|p| p.1 * 1e-3).collect();
    Profile::from_points("60E1", ProfileKind::Rail, ProfileSide::Either, y, z, &[])
        .expect("the 60E1 definition yields a valid profile")
}

/// Write a profile in the project's two-column format (mm, `#` header stating the convention).
pub fn to_two_column(p: &Profile, source: &str) -> String {
    let mut out = String::new();
    out.push_str(&format!(
        "# {} {:?} profile, generated by railwear from {source}\n",
        p.name, p.kind
    ));
    out.push_str("# columns: y z in mm; y positive towards the field side; z positive down\n");
    out.push_str(match p.kind {
        ProfileKind::Wheel => "# wheel: z = radius increase over the tread datum (y = 0)\n",
        ProfileKind::Rail => "# rail: z = depth below the crown top, upright rail (no cant)\n",
    });
    out.push_str("# units: mm\n# z: down\n# y: field\n");
    for (y, z) in p.y.iter().zip(&p.z) {
        out.push_str(&format!("{:.6} {:.6}\n", y * 1e3, z * 1e3));
    }
    out
}

/// Every built-in profile ([`super::BUILTIN`]) with the file name it is shipped under in
/// `resources/profiles/` (its designation, `.txt`).
pub fn shipped() -> Vec<(String, String)> {
    super::BUILTIN
        .iter()
        .map(|b| {
            let source = if b.approximate {
                format!("{} (APPROXIMATE: no exact public definition)", b.source)
            } else {
                b.source.to_string()
            };
            (format!("{}.txt", b.names[0]), to_two_column(&(b.generate)(), &source))
        })
        .collect()
}
