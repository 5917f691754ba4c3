//! Profile file readers. Each converts its format's sign and origin conventions into the
//! project convention of [`super`] (m; y towards the field side; z down; wheel z = radius
//! increase; wheel origin at the tread datum).
//!
//! Formats (chosen by file extension):
//! - `.prw` / `.prr`: SIMPACK profile. `header.begin`..`header.end` (`type` 0 rail, 1 wheel),
//!   `spline.begin`..`spline.end` with `units.len.f` (user length units per metre: 1000 = mm),
//!   `mirror.y`, `mirror.z` (1: negate that coordinate) and `inversion` (1: reverse the point
//!   order), then `y z [weight]` rows between `point.begin` and `point.end`. `!` starts a
//!   comment; a line starting with `%` is a comment. After the flags SIMPACK's profile frame is
//!   taken as ours: z down (wheel: radius increase), origin at the tread datum / rail reference
//!   point as stored.
//! - `.ban` / `.whl`: MiniProf text. A header (`key=value` lines for rails, `#MINIWHEELPROF` and
//!   free text for wheels) ends at the first blank line; then `y z` rows in mm, a row may begin
//!   with a `"` marker. MiniProf wheels (`.whl`) measure y from the back of the flange: the
//!   tread datum is at y = 70 mm, so the reader subtracts 70 mm ([`MINIPROF_DATUM_FROM_BACK`]).
//! - anything else (`.txt`, `.dat`, ...): two columns `y z` in mm, `#` comments. Directive
//!   comments may state conventions: `# units: m` (default mm), `# z: up` (default down),
//!   `# y: flange` (y positive towards the flange / gauge side; default field side).
//!
//! Files whose vertical axis points up or whose flange lies on the +y side are common (the
//! UIC 519 set, measured MiniProf rails). [`orient`] detects them from the shape and flips them,
//! so every reader ends with it: a wheel's flange is the interior maximum of z (largest radius)
//! on the -y side; a rail's head top is the minimum of z with both ends lower.

use super::{Profile, ProfileError, ProfileKind, ProfileSide};
use std::path::Path;

/// Lateral distance of the tread datum from the back of the flange (m), EN 13715 / UIC 510-2.
pub const MINIPROF_DATUM_FROM_BACK: f64 = 0.070;

/// Read a profile file (format by extension) and orient it into the project convention.
/// Strict: a duplicate or folded point is an error naming its line.
pub fn read_profile(path: &Path, kind: ProfileKind) -> Result<Profile, ProfileError> {
    read_profile_with(path, kind, false).map(|(p, _)| p)
}

/// Like [`read_profile`]; with `repair`, points that duplicate the previous one or fold back
/// (turn by more than 90 degrees, typical glitches of measured profiles) are dropped instead,
/// and their source lines are returned.
pub fn read_profile_with(
    path: &Path,
    kind: ProfileKind,
    repair: bool,
) -> Result<(Profile, Vec<usize>), ProfileError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| ProfileError::new(&name, None, format!("cannot read the file: {e}")))?;
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    let raw = match ext.as_str() {
        "prw" | "prr" => parse_simpack(&name, &text)?,
        "ban" | "whl" => parse_miniprof(&name, &text, ext == "whl")?,
        _ => parse_two_column(&name, &text)?,
    };
    let side = side_from_name(&name);
    let (raw, dropped) = if repair { drop_glitches(raw) } else { (raw, vec![]) };
    let profile = Profile::from_points(&name, kind, side, raw.y, raw.z, &raw.lines)?;
    let profile = orient(profile)?;
    check_shape(&name, &profile)?;
    Ok((profile, dropped))
}

/// A file of the wrong kind (a rail given as the wheel profile, or the other way round) is
/// refused by its shape, after [`orient`]: a wheel has one flange (the largest z, 15 mm or more
/// above the tread's level, the median z) and no second one at its field-side end (within 10 mm
/// of the tread's level); a rail head's top (its smallest z, Z down) lies inside it, at least
/// 15 % of the width from either end. S1002's flange tip sits 8 % from its end; 60E1's top in
/// the middle.
fn check_shape(name: &str, p: &Profile) -> Result<(), ProfileError> {
    let n = p.z.len();
    let (ymin, ymax) = (p.y[0].min(p.y[n - 1]), p.y[0].max(p.y[n - 1]));
    let wrong = |why: String| {
        Err(ProfileError::new(name, None, format!("not a {:?} profile: {why}", p.kind)))
    };
    match p.kind {
        ProfileKind::Wheel => {
            // The tread's level: the median z (most of a wheel profile is tread).
            let mut sorted = p.z.clone();
            sorted.sort_by(f64::total_cmp);
            let z0 = sorted[n / 2];
            let zmax = p.z.iter().cloned().fold(f64::MIN, f64::max);
            let field_end = if p.y[0] > p.y[n - 1] { p.z[0] } else { p.z[n - 1] };
            if zmax - z0 < 0.015 {
                return wrong(format!("no flange: the largest z is {:.1} mm above the tread's median level (at least 15 mm)", (zmax - z0) * 1e3));
            }
            if field_end - z0 > 0.010 {
                return wrong(format!("the field-side end stands {:.1} mm above the tread's median level (a rail head?)", (field_end - z0) * 1e3));
            }
        }
        ProfileKind::Rail => {
            let top = (0..n).min_by(|&a, &b| p.z[a].total_cmp(&p.z[b])).unwrap_or(0);
            let margin =
                (p.y[top] - ymin).min(ymax - p.y[top]) / (ymax - ymin).max(f64::MIN_POSITIVE);
            if margin < 0.15 {
                return wrong(format!("the head top lies {:.0} % of the width from an end (a rail head's top is inside it: 15 % or more)", margin * 100.0));
            }
        }
    }
    Ok(())
}

/// Drop points closer than the duplicate distance to the last kept point or turning back by
/// more than 90 degrees against the last kept segment; returns the kept points and the
/// dropped points' lines.
fn drop_glitches(raw: RawPoints) -> (RawPoints, Vec<usize>) {
    let mut kept = RawPoints::default();
    let mut dropped = vec![];
    for i in 0..raw.y.len() {
        let n = kept.y.len();
        let ok = if n == 0 {
            true
        } else {
            let (dy, dz) = (raw.y[i] - kept.y[n - 1], raw.z[i] - kept.z[n - 1]);
            let far = (dy * dy + dz * dz).sqrt() >= super::DUPLICATE_DISTANCE;
            let forward = n < 2
                || (kept.y[n - 1] - kept.y[n - 2]) * dy + (kept.z[n - 1] - kept.z[n - 2]) * dz
                    >= 0.0;
            far && forward
        };
        if ok {
            kept.y.push(raw.y[i]);
            kept.z.push(raw.z[i]);
            kept.lines.push(raw.lines[i]);
        } else {
            dropped.push(raw.lines[i]);
        }
    }
    (kept, dropped)
}

/// Parsed points (m) with their source lines.
#[derive(Default)]
struct RawPoints {
    y: Vec<f64>,
    z: Vec<f64>,
    lines: Vec<usize>,
}

/// Guess the side from a name such as `..._r.whl`, `...(R)...`, `..._left...`.
fn side_from_name(name: &str) -> ProfileSide {
    let stem =
        Path::new(name).file_stem().and_then(|s| s.to_str()).unwrap_or("").to_ascii_lowercase();
    if stem.ends_with('r') && stem.chars().rev().nth(1).is_some_and(|c| c.is_ascii_digit())
        || stem.contains("right")
    {
        ProfileSide::Right
    } else if stem.ends_with('l') && stem.chars().rev().nth(1).is_some_and(|c| c.is_ascii_digit())
        || stem.contains("left")
    {
        ProfileSide::Left
    } else {
        ProfileSide::Either
    }
}

/// Parse a row of two (or more) numbers; Err with a reason if the row is not numeric.
fn parse_row(row: &str) -> Result<(f64, f64), String> {
    let mut it =
        row.split(|c: char| c.is_whitespace() || c == ',' || c == ';').filter(|t| !t.is_empty());
    let a = it.next().ok_or("empty row")?;
    let b = it.next().ok_or_else(|| format!("one column '{a}': expected two numbers 'y z'"))?;
    let y: f64 = a.parse().map_err(|_| format!("'{a}' is not a number"))?;
    let z: f64 = b.parse().map_err(|_| format!("'{b}' is not a number"))?;
    if !y.is_finite() || !z.is_finite() {
        return Err(format!("not a finite number: '{a} {b}'"));
    }
    Ok((y, z))
}

fn no_points(name: &str) -> ProfileError {
    ProfileError::new(name, None, "no numbers: the file holds no 'y z' rows")
}

/// Two-column `y z` text (see the module doc for the directives).
fn parse_two_column(name: &str, text: &str) -> Result<RawPoints, ProfileError> {
    let (mut scale, mut flip_z, mut flip_y) = (1e-3, false, false);
    let mut raw = RawPoints::default();
    for (k, line) in text.lines().enumerate() {
        let t = line.trim();
        if let Some(c) = t.strip_prefix('#') {
            let c = c.trim().to_ascii_lowercase().replace(' ', "");
            match c.as_str() {
                "units:m" => scale = 1.0,
                "units:mm" => scale = 1e-3,
                "z:up" => flip_z = true,
                "z:down" => flip_z = false,
                "y:flange" | "y:gauge" => flip_y = true,
                "y:field" => flip_y = false,
                _ => {}
            }
            continue;
        }
        if t.is_empty() {
            continue;
        }
        let (y, z) = parse_row(t).map_err(|r| ProfileError::new(name, Some(k + 1), r))?;
        raw.y.push(if flip_y { -y } else { y } * scale);
        raw.z.push(if flip_z { -z } else { z } * scale);
        raw.lines.push(k + 1);
    }
    if raw.y.is_empty() {
        return Err(no_points(name));
    }
    if flip_y {
        reverse(&mut raw);
    }
    Ok(raw)
}

fn reverse(raw: &mut RawPoints) {
    raw.y.reverse();
    raw.z.reverse();
    raw.lines.reverse();
}

/// SIMPACK `.prw` / `.prr` (see the module doc).
fn parse_simpack(name: &str, text: &str) -> Result<RawPoints, ProfileError> {
    let (mut factor, mut mirror_y, mut mirror_z, mut inversion) = (1000.0, false, false, false);
    let mut in_points = false;
    let mut raw = RawPoints::default();
    for (k, line) in text.lines().enumerate() {
        let t = line.trim();
        if t.starts_with('%') {
            continue;
        }
        let t = t.split('!').next().unwrap_or("").trim();
        if t.is_empty() {
            continue;
        }
        if t == "point.begin" {
            in_points = true;
            continue;
        }
        if t == "point.end" {
            in_points = false;
            continue;
        }
        if in_points {
            let (y, z) = parse_row(t).map_err(|r| ProfileError::new(name, Some(k + 1), r))?;
            raw.y.push(y);
            raw.z.push(z);
            raw.lines.push(k + 1);
            continue;
        }
        if let Some((key, value)) = t.split_once('=') {
            let value = value.trim().trim_matches('\'');
            let number = || -> Result<f64, ProfileError> {
                value.parse::<f64>().map_err(|_| {
                    ProfileError::new(
                        name,
                        Some(k + 1),
                        format!("{}: '{value}' is not a number", key.trim()),
                    )
                })
            };
            match key.trim() {
                "units.len.f" => {
                    factor = number()?;
                    if !(factor > 0.0 && factor.is_finite()) {
                        return Err(ProfileError::new(
                            name,
                            Some(k + 1),
                            format!("units.len.f = {factor}: accepted > 0 (1000 for mm)"),
                        ));
                    }
                }
                "mirror.y" => mirror_y = number()? != 0.0,
                "mirror.z" => mirror_z = number()? != 0.0,
                "inversion" => inversion = number()? != 0.0,
                _ => {}
            }
        }
    }
    if raw.y.is_empty() {
        return Err(no_points(name));
    }
    for (y, z) in raw.y.iter_mut().zip(raw.z.iter_mut()) {
        *y = if mirror_y { -*y } else { *y } / factor;
        *z = if mirror_z { -*z } else { *z } / factor;
    }
    if inversion {
        reverse(&mut raw);
    }
    Ok(raw)
}

/// MiniProf `.ban` (rail) / `.whl` (wheel) text (see the module doc).
fn parse_miniprof(name: &str, text: &str, wheel: bool) -> Result<RawPoints, ProfileError> {
    let mut raw = RawPoints::default();
    let mut in_data = false;
    let mut header_seen = false;
    for (k, line) in text.lines().enumerate() {
        let t = line.trim();
        if !in_data {
            if t.is_empty() && header_seen {
                in_data = true;
            }
            header_seen |= !t.is_empty();
            continue;
        }
        let t = t.trim_start_matches('"').trim();
        if t.is_empty() {
            continue;
        }
        let (y, z) = parse_row(t).map_err(|r| ProfileError::new(name, Some(k + 1), r))?;
        raw.y.push(y * 1e-3 - if wheel { MINIPROF_DATUM_FROM_BACK } else { 0.0 });
        raw.z.push(z * 1e-3);
        raw.lines.push(k + 1);
    }
    if raw.y.is_empty() {
        return Err(no_points(name));
    }
    Ok(raw)
}

/// Bring a profile whose vertical axis points up, or whose flange lies on the +y side, into the
/// project convention (module doc). Idempotent for a profile already in the convention.
pub fn orient(p: Profile) -> Result<Profile, ProfileError> {
    let n = p.z.len();
    let mut sorted = p.z.clone();
    sorted.sort_by(f64::total_cmp);
    let (zmin, zmed, zmax) = (sorted[0], sorted[n / 2], sorted[n - 1]);
    let flip_z = match p.kind {
        // The flange stands 25-35 mm out from the tread: the far extreme of z is the flange.
        ProfileKind::Wheel => zmed - zmin > zmax - zmed,
        // The head top is an interior extreme; the profile ends lie below it.
        ProfileKind::Rail => {
            let ends = 0.5 * (p.z[0] + p.z[n - 1]);
            ends < zmed
        }
    };
    let p = if flip_z { p.flipped(false, true) } else { p };
    if p.kind == ProfileKind::Wheel {
        // The flange tip (max z) must lie on the -y side of the tread.
        let imax = (0..n).max_by(|&a, &b| p.z[a].total_cmp(&p.z[b])).unwrap_or(0);
        let (ymin, ymax) = p.y.iter().fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
        if p.y[imax] > 0.5 * (ymin + ymax) {
            return Ok(p.flipped(true, false));
        }
    }
    Ok(p)
}
