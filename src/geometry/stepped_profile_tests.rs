//! Profiles with small steps, as measured and fitted profiles carry them: the contact search
//! and the rolling-contact gap grid must run on them.

use super::search::GridSpec;
use super::*;
use crate::profile::standard::s1002;
use crate::profile::{Profile, ProfileKind, ProfileSide};

/// The CHN60 head built literally from its printed (fitted) arc table: each arc about its own
/// printed centre between the printed tangent points, so consecutive arcs miss each other by
/// 0.01-0.02 mm there (the exact construction in `profile::chinese` closes them).
fn chn60_as_printed() -> Profile {
    // (centre y, centre z down, radius, y from, y to), mm.
    let arcs: [(f64, f64, f64, f64, f64); 3] = [
        (0.0, 300.0, 300.0, 0.0, 10.04),
        (7.362, 80.14, 80.0, 10.04, 25.33),
        (22.409, 14.84, 13.0, 25.33, 35.39),
    ];
    let mut half = vec![];
    for &(cy, cz, r, a, b) in &arcs {
        let n = ((b - a) / 0.25).ceil() as usize;
        for i in 0..n {
            let y: f64 = a + (b - a) * i as f64 / n as f64;
            half.push((y, cz - (r * r - (y - cy) * (y - cy)).sqrt()));
        }
    }
    let (y0, z0) = (35.39, 14.84 - (13.0f64 * 13.0 - (35.39f64 - 22.409).powi(2)).sqrt());
    for k in 0..=12 {
        let z = z0 + (37.0 - z0) * k as f64 / 12.0;
        half.push((y0 + (z - z0) / 20.0, z));
    }
    let mut pts: Vec<(f64, f64)> = half.iter().skip(1).rev().map(|&(y, z)| (-y, z)).collect();
    pts.extend(half);
    let (y, z) = pts.iter().map(|&(y, z)| (y * 1e-3, z * 1e-3)).unzip();
    Profile::from_points("CHN60 as printed", ProfileKind::Rail, ProfileSide::Either, y, z, &[])
        .unwrap()
}

/// The steps are there: the largest jump of z between neighbouring points at a printed
/// tangent point is 0.005 mm or more (so the test below does run on a stepped profile).
#[test]
fn printed_chn60_has_steps() {
    let p = chn60_as_printed();
    let step_at = |y_mm: f64| {
        let i = p.y.iter().position(|&y| y * 1e3 >= y_mm - 1e-9).unwrap();
        let smooth = 0.5 * (p.z[i - 1] + p.z[i + 1]);
        (p.z[i] - smooth).abs() * 1e3
    };
    let steps = [step_at(10.04), step_at(25.33)];
    assert!(steps.iter().all(|&s| s > 0.005), "steps {steps:?} mm");
}

/// S1002 on the stepped CHN60 at 1:40 (EN placement): for every lateral displacement from -6
/// to 6 mm in 0.1 mm and yaw 0 and +-2 mrad, the contact search finds both wheels' contacts and
/// the paper's 21 x 21 gap grid of 0.8 mm is built for each contact.
#[test]
fn search_and_gap_grid_run_on_a_stepped_rail() {
    let placement = TrackPlacement::default();
    let m = WheelsetGeometryModel::new(s1002(), chn60_as_printed(), placement).unwrap();
    let spec = GridSpec::default();
    let mut failures = vec![];
    for k in -60..=60 {
        for yaw in [-2e-3, 0.0, 2e-3] {
            let pose = WheelsetPose { lateral: k as f64 * 1e-4, yaw, ..Default::default() };
            let sol = match m.solve_pose(&pose) {
                Ok(s) => s,
                Err(e) => {
                    failures.push(format!("y {k}e-4 yaw {yaw}: {e}"));
                    continue;
                }
            };
            for side in [LEFT, RIGHT] {
                for index in 0..sol.geometry.wheels[side].count {
                    if let Err(e) = m.gap_grid_of(&sol, side, index, &spec, None) {
                        failures.push(format!("y {k}e-4 yaw {yaw} side {side} #{index}: {e}"));
                    }
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures, first: {:?}",
        failures.len(),
        &failures[..failures.len().min(5)]
    );
}
