//! Wheel and rail profiles: the profile type, file readers and the built-in profiles (S1002,
//! LMA, LM wheels; 60E1, CHN60 rails), generated from their published definitions.
//!
//! # The project's profile convention (every reader converts to it)
//! - Units: metres.
//! - `y`: lateral coordinate, positive towards the field side, i.e. away from the track centre
//!   (for a wheel: away from the flange; for a rail: away from the gauge face). The same profile
//!   serves the left and the right side; the track placement mirrors it for the left side.
//! - `z`: positive downward (the paper's Z down).
//!   - wheel: the increase of the wheel radius over the nominal rolling radius, so that the
//!     wheel radius at lateral position `y` is `r0 + z(y)`; origin `y = 0` at the tread datum
//!     (the nominal rolling circle, 70 mm from the back of the flange for S1002 / EN 13715).
//!   - rail: depth below the profile's reference point (for 60E1: the top of the crown of the
//!     upright rail, on the rail's centre line).
//!
//! Points are ordered along the curve; a profile must not fold back on itself.

pub mod arcs;
pub mod chinese;
pub mod readers;
pub mod spline;
pub mod standard;

use serde::{Deserialize, Serialize};
use spline::{CurvePoint, ParametricSpline};
use std::fmt;

/// Whether a profile belongs to a wheel or a rail.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ProfileKind {
    Wheel,
    Rail,
}

/// Which side a profile was measured on (informative: the placement mirrors the left side).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum ProfileSide {
    Left,
    Right,
    /// Not side-specific (design profiles).
    Either,
}

/// A profile error: which file, which line (1-based, when a line is at fault) and why.
#[derive(Clone, Debug, PartialEq)]
pub struct ProfileError {
    pub file: String,
    pub line: Option<usize>,
    pub reason: String,
}

impl ProfileError {
    pub fn new(file: &str, line: Option<usize>, reason: impl Into<String>) -> ProfileError {
        ProfileError { file: file.to_string(), line, reason: reason.into() }
    }
}

impl fmt::Display for ProfileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(l) => write!(f, "{}:{}: {}", self.file, l, self.reason),
            None => write!(f, "{}: {}", self.file, self.reason),
        }
    }
}

impl std::error::Error for ProfileError {}

/// Minimum number of points of a profile.
pub const MIN_POINTS: usize = 10;
/// Consecutive points closer than this (m) count as duplicates.
pub const DUPLICATE_DISTANCE: f64 = 1e-9;
/// Accepted lateral extent of a profile (m): catches files in the wrong unit.
pub const LATERAL_EXTENT_RANGE: (f64, f64) = (0.010, 0.500);

/// A wheel or rail profile: points in the project convention (see the module doc) and a
/// smooth parametric spline through them.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Profile {
    /// Name (file name or standard designation).
    pub name: String,
    pub kind: ProfileKind,
    pub side: ProfileSide,
    /// Lateral coordinates of the points (m).
    pub y: Vec<f64>,
    /// Vertical coordinates of the points (m, down).
    pub z: Vec<f64>,
    spline: ParametricSpline,
}

impl Profile {
    /// Build a profile from points (m, project convention). `lines[i]` is the source line of
    /// point i for error messages (empty: the point index + 1 is reported).
    pub fn from_points(
        name: &str,
        kind: ProfileKind,
        side: ProfileSide,
        y: Vec<f64>,
        z: Vec<f64>,
        lines: &[usize],
    ) -> Result<Profile, ProfileError> {
        validate_points(name, &y, &z, lines)?;
        let spline = ParametricSpline::new(&y, &z);
        Ok(Profile { name: name.to_string(), kind, side, y, z, spline })
    }

    /// Arc length of the profile (m); the spline parameter runs over [0, length].
    pub fn length(&self) -> f64 {
        self.spline.length()
    }

    /// Point, slope and curvature data at arc-length parameter `s`.
    #[inline]
    pub fn at(&self, s: f64) -> CurvePoint {
        self.spline.eval(s)
    }

    /// [`Self::at`] by the spline's plain defining formula (bisection for the interval, no
    /// precomputed coefficients): the reference the fast evaluation is tested against.
    pub fn at_reference(&self, s: f64) -> CurvePoint {
        self.spline.eval_reference(s)
    }

    /// Knot parameters (arc length at each point).
    pub fn knots(&self) -> &[f64] {
        self.spline.knots()
    }

    /// Whether y increases strictly along the whole profile (a function z(y)).
    pub fn is_monotonic_in_y(&self) -> bool {
        self.y.windows(2).all(|w| w[1] > w[0])
    }

    /// Parameter s at which the curve reaches lateral coordinate `y`, for a profile monotonic
    /// in y (Newton iteration on the spline, started from the bracketing knots). None outside
    /// the profile's y range.
    pub fn param_at_y(&self, y: f64) -> Option<f64> {
        let n = self.y.len();
        let (lo, hi) = (self.y[0].min(self.y[n - 1]), self.y[0].max(self.y[n - 1]));
        if !(lo..=hi).contains(&y) {
            return None;
        }
        let increasing = self.y[n - 1] > self.y[0];
        let i = if increasing {
            self.y.partition_point(|&v| v <= y)
        } else {
            self.y.partition_point(|&v| v >= y)
        }
        .clamp(1, n - 1);
        let knots = self.knots();
        let (mut a, mut b) = (knots[i - 1], knots[i]);
        let mut s = a + (b - a) * (y - self.y[i - 1]) / (self.y[i] - self.y[i - 1]);
        for _ in 0..40 {
            let p = self.at(s);
            let f = p.y - y;
            if f.abs() < 1e-14 {
                break;
            }
            if (f > 0.0) == (p.dy > 0.0) {
                b = s;
            } else {
                a = s;
            }
            let next = s - f / p.dy;
            s = if next > a && next < b && p.dy.abs() > 1e-12 { next } else { 0.5 * (a + b) };
        }
        Some(s)
    }

    /// Height z at lateral coordinate y (for a profile monotonic in y).
    pub fn z_at(&self, y: f64) -> Option<f64> {
        self.param_at_y(y).map(|s| self.at(s).z)
    }

    /// Shortest distance (m) from a point (y, z) to the profile curve: nearest knot, then a
    /// golden-section search on the spline over the two neighbouring intervals.
    pub fn distance_to(&self, y: f64, z: f64) -> f64 {
        let k = (0..self.y.len())
            .min_by(|&a, &b| {
                let da = (self.y[a] - y).powi(2) + (self.z[a] - z).powi(2);
                let db = (self.y[b] - y).powi(2) + (self.z[b] - z).powi(2);
                da.total_cmp(&db)
            })
            .unwrap_or(0);
        let knots = self.knots();
        let lo = knots[k.saturating_sub(1)];
        let hi = knots[(k + 1).min(knots.len() - 1)];
        let dist2 = |s: f64| {
            let p = self.at(s);
            (p.y - y).powi(2) + (p.z - z).powi(2)
        };
        crate::numeric::golden_min(dist2, lo, hi, 1e-12).1.sqrt()
    }

    /// A copy shifted by (dy, dz) (m): moves the profile's origin.
    pub fn shifted(&self, dy: f64, dz: f64) -> Profile {
        let y: Vec<f64> = self.y.iter().map(|v| v + dy).collect();
        let z: Vec<f64> = self.z.iter().map(|v| v + dz).collect();
        let spline = ParametricSpline::new(&y, &z);
        Profile { y, z, spline, ..self.clone() }
    }

    /// A copy mirrored in y (y -> -y, point order reversed so that y keeps its direction of
    /// travel) and/or in z.
    pub fn flipped(&self, flip_y: bool, flip_z: bool) -> Profile {
        let (mut y, mut z) = (self.y.clone(), self.z.clone());
        if flip_y {
            y.iter_mut().for_each(|v| *v = -*v);
            y.reverse();
            z.reverse();
        }
        if flip_z {
            z.iter_mut().for_each(|v| *v = -*v);
        }
        let spline = ParametricSpline::new(&y, &z);
        Profile { y, z, spline, ..self.clone() }
    }

    /// A worn copy of a rail: every point moved into the material, along the profile's inner
    /// normal, by the wear depth at its lateral coordinate (m). The wear loop feeds rails back
    /// this way. Errors when the worn points fold (wear depth varying faster than the profile
    /// can follow).
    pub fn worn(&self, wear: &dyn WearDepth) -> Result<Profile, ProfileError> {
        let (mut y, mut z) = (Vec::with_capacity(self.y.len()), Vec::with_capacity(self.z.len()));
        for (k, &s) in self.knots().iter().enumerate() {
            let p = self.at(s);
            let d = wear.depth(self.y[k]);
            if !d.is_finite() || d < 0.0 {
                return Err(ProfileError::new(
                    &self.name,
                    None,
                    format!("wear depth {d} m at y = {} m: accepted: finite and >= 0", self.y[k]),
                ));
            }
            let speed = (p.dy * p.dy + p.dz * p.dz).sqrt();
            // Material normal: the side of +z (below the surface) for a rail.
            let (mut ny, mut nz) = (-p.dz / speed, p.dy / speed);
            if nz < 0.0 {
                ny = -ny;
                nz = -nz;
            }
            y.push(self.y[k] + d * ny);
            z.push(self.z[k] + d * nz);
        }
        Profile::from_points(&format!("{} (worn)", self.name), self.kind, self.side, y, z, &[])
    }
}

/// The accumulated wear depth of a rail as a function of the rail's lateral coordinate (m in,
/// m out, depth >= 0 measured into the material).
pub trait WearDepth {
    fn depth(&self, y_rail: f64) -> f64;
}

impl<F: Fn(f64) -> f64> WearDepth for F {
    fn depth(&self, y_rail: f64) -> f64 {
        self(y_rail)
    }
}

/// A wear depth map sampled on a uniform lateral grid, linearly interpolated, zero outside.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SampledWear {
    /// Rail lateral coordinate of the first sample (m).
    pub y0: f64,
    /// Sample spacing (m, > 0).
    pub dy: f64,
    /// Wear depths (m).
    pub depth: Vec<f64>,
}

impl WearDepth for SampledWear {
    fn depth(&self, y_rail: f64) -> f64 {
        if self.depth.is_empty() || self.dy <= 0.0 {
            return 0.0;
        }
        let u = (y_rail - self.y0) / self.dy;
        if u < 0.0 || u > (self.depth.len() - 1) as f64 {
            return 0.0;
        }
        let i = (u.floor() as usize).min(self.depth.len().saturating_sub(2));
        let t = u - i as f64;
        if self.depth.len() == 1 {
            return self.depth[0];
        }
        self.depth[i] * (1.0 - t) + self.depth[i + 1] * t
    }
}

/// Check points: enough of them, finite, no duplicates, no fold-back, plausible extent (m).
fn validate_points(name: &str, y: &[f64], z: &[f64], lines: &[usize]) -> Result<(), ProfileError> {
    let line = |i: usize| Some(lines.get(i).copied().unwrap_or(i + 1));
    if y.len() != z.len() {
        return Err(ProfileError::new(name, None, "y and z have different lengths"));
    }
    if y.len() < MIN_POINTS {
        return Err(ProfileError::new(
            name,
            None,
            format!("{} points: a profile needs at least {MIN_POINTS}", y.len()),
        ));
    }
    for i in 0..y.len() {
        if !y[i].is_finite() || !z[i].is_finite() {
            return Err(ProfileError::new(
                name,
                line(i),
                format!("not a finite number: y = {}, z = {}", y[i], z[i]),
            ));
        }
    }
    for i in 1..y.len() {
        let (dy, dz) = (y[i] - y[i - 1], z[i] - z[i - 1]);
        if (dy * dy + dz * dz).sqrt() < DUPLICATE_DISTANCE {
            return Err(ProfileError::new(
                name,
                line(i),
                format!(
                    "duplicate point (closer than {} um to the previous one)",
                    DUPLICATE_DISTANCE * 1e6
                ),
            ));
        }
        if i >= 2 {
            let (py, pz) = (y[i - 1] - y[i - 2], z[i - 1] - z[i - 2]);
            if py * dy + pz * dz < 0.0 {
                return Err(ProfileError::new(
                    name,
                    line(i),
                    "folded profile: the curve turns back by more than 90 degrees at this point",
                ));
            }
        }
    }
    let (ymin, ymax) = y.iter().fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
    let extent = ymax - ymin;
    let (lo, hi) = LATERAL_EXTENT_RANGE;
    if extent < lo || extent > hi {
        return Err(ProfileError::new(
            name,
            None,
            format!(
                "wrong units? lateral extent {:.4} mm; accepted {} to {} mm (profile files are in mm unless stated)",
                extent * 1e3,
                lo * 1e3,
                hi * 1e3
            ),
        ));
    }
    Ok(())
}

/// The practice a built-in profile belongs to: where gauge and back-to-back are measured.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Practice {
    /// European (EN): gauge 14 mm below the rail top, back-to-back 1360 mm.
    En,
    /// Chinese: gauge 16 mm below the rail top, back-to-back 1353 mm.
    Chinese,
}

/// A profile the project generates from its published definition.
#[derive(Clone, Copy, Debug)]
pub struct Builtin {
    /// The names it is known by (upper case; the first is its designation).
    pub names: &'static [&'static str],
    pub kind: ProfileKind,
    pub practice: Practice,
    /// Whether the definition is approximate (the LM wheel: no exact public definition).
    pub approximate: bool,
    /// What it is, for help texts and variable descriptions.
    pub what: &'static str,
    /// The definition it is generated from.
    pub source: &'static str,
    pub generate: fn() -> Profile,
}

/// Every built-in profile.
pub const BUILTIN: [Builtin; 5] = [
    Builtin {
        names: &["S1002"],
        practice: Practice::En,
        kind: ProfileKind::Wheel,
        approximate: false,
        what: "S1002 wheel (EN 13715)",
        source: "the EN 13715 / UIC 510-2 section definition",
        generate: standard::s1002,
    },
    Builtin {
        names: &["LMA"],
        practice: Practice::Chinese,
        kind: ProfileKind::Wheel,
        approximate: false,
        what: "LMA wheel (TB/T 449-2016)",
        source: "the TB/T 449-2016 arc definition (R25/R12/R15, 70 deg flank, R14/R90/R450)",
        generate: chinese::lma,
    },
    Builtin {
        names: &["LM"],
        practice: Practice::Chinese,
        kind: ProfileKind::Wheel,
        approximate: true,
        what: "LM wheel (TB/T 449-2003, the paper's wheel; approximate)",
        source: "approximate figures of the TB/T 449-2003 LM wheel (R12/R20/R14/R100/R380/R150)",
        generate: chinese::lm,
    },
    Builtin {
        names: &["60E1", "UIC60"],
        practice: Practice::En,
        kind: ProfileKind::Rail,
        approximate: false,
        what: "60E1 (UIC60) rail (EN 13674-1)",
        source: "the EN 13674-1 head arcs R300/R80/R13 and the 1:20 flank",
        generate: standard::rail_60e1,
    },
    Builtin {
        names: &["CHN60"],
        practice: Practice::Chinese,
        kind: ProfileKind::Rail,
        approximate: false,
        what: "CHN60 rail (60 kg/m, GB 2585; the paper's rail)",
        source:
            "the CHN60 head arcs R300/R80/R13 (tangent points 10.04/25.33/35.39 mm), 1:20 flank",
        generate: chinese::rail_chn60,
    },
];

/// The built-in profile of a name (case-insensitive, surrounding blanks ignored).
pub fn builtin(name: &str) -> Option<&'static Builtin> {
    let n = name.trim().to_ascii_uppercase();
    BUILTIN.iter().find(|b| b.names.contains(&n.as_str()))
}

/// The built-in names of one kind, for help texts and messages: "S1002, LMA, LM".
pub fn builtin_names(kind: ProfileKind) -> String {
    let names: Vec<&str> =
        BUILTIN.iter().filter(|b| b.kind == kind).flat_map(|b| b.names.iter().copied()).collect();
    names.join(", ")
}

/// Resolve a profile name: the names of [`BUILTIN`] are generated by the project's code;
/// anything else is read as a file (format by extension, see [`readers`]).
pub fn resolve(name: &str, kind: ProfileKind) -> Result<Profile, ProfileError> {
    match builtin(name) {
        Some(b) if b.kind == kind => Ok((b.generate)()),
        Some(b) => Err(ProfileError::new(
            name,
            None,
            format!(
                "'{name}' is a built-in {} profile, not a {kind:?} profile (built-in {kind:?} profiles: {})",
                if b.kind == ProfileKind::Rail { "rail" } else { "wheel" },
                builtin_names(kind)
            ),
        )),
        None => readers::read_profile(std::path::Path::new(name), kind),
    }
}

/// The reference profiles outside the repository for the tests (the unit tests, and those in
/// `tests/` through the `test-support` feature); not in the shipped library.
#[cfg(any(test, feature = "test-support"))]
#[doc(hidden)]
pub mod test_data {
    use std::path::{Path, PathBuf};

    /// `$RAILWEAR_SHARED/reference/profiles` (by default the `shared` directory beside the
    /// repository), None with a SKIP message if absent: the one place the tests look for it.
    pub fn reference_dir() -> Option<PathBuf> {
        let shared = std::env::var("RAILWEAR_SHARED")
            .map(PathBuf::from)
            .unwrap_or_else(|_| Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared"));
        let dir = shared.join("reference/profiles");
        if dir.is_dir() {
            Some(dir)
        } else {
            println!(
                "SKIP: reference profiles not found at {} (set RAILWEAR_SHARED)",
                dir.display()
            );
            None
        }
    }
}

#[cfg(test)]
pub(crate) mod tests;
