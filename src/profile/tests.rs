//! Profile tests: readers on the shared reference files, the generated standards against the
//! Manchester benchmark profiles, malformed files, shipped files.

use super::readers::read_profile;
use super::standard::{rail_60e1, s1002, s1002_f, shipped};
use super::test_data::reference_dir;
use super::*;
use std::path::{Path, PathBuf};

fn temp_file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("railwear-profile-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// The generated S1002 against MBench_S1002_v3.prw (CONTACT's Manchester benchmark profile):
/// every file point from the flange back to the field-side tread end lies within 0.05 mm of
/// the generated curve (the task's tolerance). The file's mirror.y flag must be honoured.
#[test]
fn s1002_matches_manchester_benchmark() {
    let Some(dir) = reference_dir() else { return };
    let file = read_profile(&dir.join("MBench_S1002_v3.prw"), ProfileKind::Wheel).unwrap();
    let ours = s1002();
    let mut worst: f64 = 0.0;
    for (&y, &z) in file.y.iter().zip(&file.z) {
        if (-0.0695..=0.060).contains(&y) {
            worst = worst.max(ours.distance_to(y, z));
        }
    }
    println!("S1002 vs MBench_S1002_v3.prw: max distance {:.5} mm", worst * 1e3);
    assert!(worst < 0.05e-3, "max distance {} mm", worst * 1e3);
}

/// The published S1002 definition is continuous at its section boundaries (a check of the
/// coded coefficients, independent of the benchmark file): jumps below 2e-4 mm. Observed: up
/// to 1.2e-4 mm at S = -35 and 3.7e-5 mm at S = -26 (the polynomial of section C is published
/// with rounded coefficients), below 1e-7 mm elsewhere.
#[test]
fn s1002_definition_continuous() {
    for &b in &super::standard::S1002_BOUNDS[1..8] {
        let jump = (s1002_f(b - 1e-9) - s1002_f(b + 1e-9)).abs();
        assert!(jump < 2e-4, "jump {jump} mm at S = {b}");
    }
    // Flange height 28 mm at the flange tip S = -55 (section G: 16 + 12).
    assert!((s1002_f(-55.0) - 28.0).abs() < 1e-12);
}

/// Rotate (y, z) by angle a (rad) then shift.
fn transform(y: f64, z: f64, a: f64, dy: f64, dz: f64) -> (f64, f64) {
    (y * a.cos() + z * a.sin() + dy, -y * a.sin() + z * a.cos() + dz)
}

/// The generated 60E1 against MBench_UIC60_v3.prr, which is stored inclined 1:40 about an
/// unstated reference point. A rigid fit (rotation, lateral and vertical shift, Gauss-Newton
/// on the point-to-curve distances) must find the rotation atan(1/40) within 0.5 mrad, and then
/// every file point over the head (crown, gauge corner and flanks down to 30 mm) must lie
/// within 0.05 mm of our curve.
#[test]
fn rail_60e1_matches_manchester_benchmark() {
    let Some(dir) = reference_dir() else { return };
    let file = read_profile(&dir.join("MBench_UIC60_v3.prr"), ProfileKind::Rail).unwrap();
    let ours = rail_60e1();
    // Start: un-incline by the sign that brings the head centre (mid y) under the top.
    let ztop = file.z.iter().cloned().fold(f64::MAX, f64::min);
    let itop = file.z.iter().position(|&z| z == ztop).unwrap();
    let mid = 0.5 * (file.y[0] + file.y[file.y.len() - 1]);
    let a0 = if mid < file.y[itop] { -(1.0f64 / 40.0).atan() } else { (1.0f64 / 40.0).atan() };
    let mut p = [a0, 0.0, 0.0];
    let pts: Vec<(f64, f64)> = file.y.iter().zip(&file.z).map(|(&y, &z)| (y, z)).collect();
    // Initial shift: the file's head centre to ours.
    let (cy, cz) = transform(mid, ztop, p[0], 0.0, 0.0);
    p[1] = -cy;
    p[2] = -cz;
    let used = |y: f64, z: f64| z < 30e-3 && y.abs() < 40e-3;
    let residuals = |p: &[f64; 3]| -> Vec<f64> {
        pts.iter()
            .map(|&(y, z)| transform(y, z, p[0], p[1], p[2]))
            .filter(|&(y, z)| used(y, z))
            .map(|(y, z)| {
                let d = ours.distance_to(y, z);
                let zc = ours.z_at(y).unwrap_or(z);
                if z < zc {
                    -d
                } else {
                    d
                }
            })
            .collect()
    };
    for _ in 0..15 {
        let r0 = residuals(&p);
        let mut jac = vec![];
        for k in 0..3 {
            let mut q = p;
            q[k] += 1e-7;
            let r1 = residuals(&q);
            jac.push(r1.iter().zip(&r0).map(|(a, b)| (a - b) / 1e-7).collect::<Vec<f64>>());
        }
        let n = r0.len().min(jac.iter().map(|j| j.len()).min().unwrap());
        let mut a = [[0.0; 3]; 3];
        let mut g = [0.0; 3];
        for i in 0..n {
            for r in 0..3 {
                g[r] -= jac[r][i] * r0[i];
                for c in 0..3 {
                    a[r][c] += jac[r][i] * jac[c][i];
                }
            }
        }
        let dp = solve3(a, g);
        for k in 0..3 {
            p[k] += dp[k];
        }
    }
    let worst = residuals(&p).iter().fold(0.0f64, |m, r| m.max(r.abs()));
    println!(
        "60E1 vs MBench_UIC60_v3.prr: rotation {:.6} rad (1:40 = {:.6}), max distance {:.5} mm",
        p[0],
        (1.0f64 / 40.0).atan(),
        worst * 1e3
    );
    assert!((p[0].abs() - (1.0f64 / 40.0).atan()).abs() < 5e-4);
    assert!(worst < 0.05e-3, "max distance {} mm", worst * 1e3);
}

// Gaussian elimination reads best with the matrix indices written out.
#[allow(clippy::needless_range_loop)]
fn solve3(mut a: [[f64; 3]; 3], mut b: [f64; 3]) -> [f64; 3] {
    for i in 0..3 {
        let piv = a[i][i];
        for j in i + 1..3 {
            let f = a[j][i] / piv;
            for k in 0..3 {
                a[j][k] -= f * a[i][k];
            }
            b[j] -= f * b[i];
        }
    }
    let mut x = [0.0; 3];
    for i in (0..3).rev() {
        let s: f64 = (i + 1..3).map(|k| a[i][k] * x[k]).sum();
        x[i] = (b[i] - s) / a[i][i];
    }
    x
}

/// The 60E1 head width is 72.0 mm at 14.26 mm below the crown (the published dimension):
/// within 0.01 mm.
#[test]
fn rail_60e1_head_width() {
    let r = rail_60e1();
    let s_at = |target: f64, gauge: bool| {
        let idx: Vec<usize> = (0..r.y.len()).filter(|&i| (r.y[i] < 0.0) == gauge).collect();
        let i = idx
            .iter()
            .min_by(|&&a, &&b| (r.z[a] - target).abs().total_cmp(&(r.z[b] - target).abs()))
            .unwrap();
        r.y[*i]
    };
    let w = s_at(14.26e-3, false) - s_at(14.26e-3, true);
    assert!((w - 72.0e-3).abs() < 0.01e-3, "width {} mm", w * 1e3);
}

/// The MiniProf and SIMPACK copies of the same UIC60 rail agree once the .ban's opposite
/// lateral sign is undone (within 1e-6 mm: same numbers), and the other reference files load
/// with plausible shapes: the R300 crown's curvature, the flange height of the measured worn wheel (the measured
/// MiniProf wheel is rejected: it folds at line 223),
/// the UIC 519 set.
#[test]
fn reference_files_load() {
    let Some(dir) = reference_dir() else { return };
    let prr = read_profile(&dir.join("MBench_UIC60_v3.prr"), ProfileKind::Rail).unwrap();
    let ban = read_profile(&dir.join("MBench_UIC60_v3.ban"), ProfileKind::Rail)
        .unwrap()
        .flipped(true, false);
    let worst = ban.y.iter().zip(&ban.z).map(|(&y, &z)| prr.distance_to(y, z)).fold(0.0, f64::max);
    assert!(worst < 1e-9, "ban vs prr {worst}");

    let circ = read_profile(&dir.join("circ_r300.prr"), ProfileKind::Rail).unwrap();
    let s0 = circ.param_at_y(0.0).unwrap();
    let k = circ.at(s0).curvature();
    assert!((k.abs() - 1.0 / 0.3).abs() < 1e-6 / 0.3, "curvature {k}");

    // The measured MiniProf wheel folds back at its flange tip (line 223 returns 0.6 mm in y)
    // and the measured rail at line 136 (0.01 mm back): measurement glitches. The strict
    // reader must say so, naming the line; the repairing reader drops those few points.
    for (file, kind, line) in
        [("Car7216_0001r.whl", ProfileKind::Wheel, 223), ("avg_HR.BAN", ProfileKind::Rail, 136)]
    {
        let err = read_profile(&dir.join(file), kind).unwrap_err();
        assert_eq!(err.line, Some(line), "{err}");
        assert!(err.reason.contains("folded"), "{err}");
        let (_, dropped) = super::readers::read_profile_with(&dir.join(file), kind, true).unwrap();
        assert!(dropped.contains(&line) && dropped.len() <= 3, "{file}: dropped {dropped:?}");
    }
    for (file, hmin, hmax) in
        [("worn_high_mileage.prw", 0.025, 0.045), ("Car7216_0001r.whl", 0.025, 0.040)]
    {
        let w =
            super::readers::read_profile_with(&dir.join(file), ProfileKind::Wheel, true).unwrap().0;
        let zmax = w.z.iter().cloned().fold(f64::MIN, f64::max);
        let zmed = {
            let mut s = w.z.clone();
            s.sort_by(f64::total_cmp);
            s[s.len() / 2]
        };
        let h = zmax - zmed;
        println!(
            "{file}: {} points, flange stands {:.2} mm out from the median tread",
            w.y.len(),
            h * 1e3
        );
        assert!((hmin..hmax).contains(&h), "{file}: flange height {h}");
    }
    let ours = s1002();
    for f in ["RUIC519A.dat", "RUIC519B.dat", "RUIC519H.dat", "RUIC519I.dat"] {
        let w = read_profile(&dir.join(f), ProfileKind::Wheel).unwrap();
        // The UIC 519 set keeps the S1002 flange (S = -69..-40 mm, sections H, G, F) and
        // varies the tread: on the flange within 0.05 mm (observed: 0.044 mm on the nearly
        // vertical flange back near S = -68.5, below 1 um from S = -65 mm on). Its last 1 mm
        // of flange back (S < -69 mm) departs by up to 0.12 mm: not compared.
        let worst =
            w.y.iter()
                .zip(&w.z)
                .filter(|(&y, _)| (-0.069..-0.040).contains(&y))
                .map(|(&y, &z)| ours.distance_to(y, z))
                .fold(0.0, f64::max);
        let iw = (0..w.y.len())
            .filter(|&i| (-0.069..-0.040).contains(&w.y[i]))
            .max_by(|&a, &b| {
                ours.distance_to(w.y[a], w.z[a]).total_cmp(&ours.distance_to(w.y[b], w.z[b]))
            })
            .unwrap();
        println!(
            "{f}: flange vs S1002 max distance {:.4} mm at y = {:.3} mm",
            worst * 1e3,
            w.y[iw] * 1e3
        );
        assert!(worst < 0.05e-3, "{f}: {worst}");
    }
    for f in ["SUIC519A.dat", "avg_HR.BAN"] {
        let r = super::readers::read_profile_with(&dir.join(f), ProfileKind::Rail, true).unwrap().0;
        let n = r.z.len();
        let ztop = r.z.iter().cloned().fold(f64::MAX, f64::min);
        // The head top is interior and at least one end (the measured gauge face) lies more
        // than 10 mm below it (avg_HR.BAN covers only part of the field side).
        assert!(
            r.z[0] > ztop && r.z[n - 1] > ztop && r.z[0].max(r.z[n - 1]) > ztop + 10e-3,
            "{f}: head top not above the ends"
        );
    }
}

/// Malformed files give errors naming the file, the line and the reason.
#[test]
fn malformed_files_are_rejected() {
    let good: String =
        (0..12).map(|i| format!("{} {}\n", i as f64 * 2.0, 0.01 * i as f64)).collect();
    let cases: Vec<(&str, String, Option<usize>, &str)> = vec![
        ("none.txt", "# nothing\n\n".into(), None, "no numbers"),
        ("few.txt", "0 0\n1 0\n2 0\n".into(), None, "at least 10"),
        ("nan.txt", good.replace("6 0.03", "6 NaN"), Some(4), "not a finite number"),
        ("word.txt", good.replace("6 0.03", "6 abc"), Some(4), "not a number"),
        ("dup.txt", good.replace("6 0.03\n", "6 0.03\n6 0.03\n"), Some(5), "duplicate"),
        ("fold.txt", good.replace("8 0.04", "3 0.04"), Some(5), "folded"),
        ("metres.txt", format!("# units: m\n{good}"), None, "wrong units"),
        (
            "micro.txt",
            (0..12).map(|i| format!("{} 0\n", i as f64 * 1e-3)).collect(),
            None,
            "wrong units",
        ),
    ];
    for (name, text, line, reason) in cases {
        let path = temp_file(name, &text);
        let err = read_profile(&path, ProfileKind::Rail).expect_err(name);
        assert!(err.file.ends_with(name), "{err}");
        assert_eq!(err.line, line, "{name}: {err}");
        assert!(err.reason.contains(reason), "{name}: {err}");
    }
    let missing = read_profile(Path::new("/nonexistent/x.prw"), ProfileKind::Wheel).unwrap_err();
    assert!(missing.reason.contains("cannot read"));
}

/// The files shipped in resources/profiles/ are exactly what the code generates (regenerate
/// with `railwear geometry --write-standard resources/profiles`), and read back within 1e-6 mm.
#[test]
fn shipped_profiles_equal_generated() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/profiles");
    for (name, text) in shipped() {
        let on_disk = std::fs::read_to_string(dir.join(&name)).unwrap_or_default();
        assert!(on_disk == text, "resources/profiles/{name} differs from the generated profile");
    }
    let back = read_profile(&dir.join("S1002.txt"), ProfileKind::Wheel).unwrap();
    let ours = s1002();
    assert_eq!(back.y.len(), ours.y.len());
    for i in 0..back.y.len() {
        assert!((back.y[i] - ours.y[i]).abs() < 1e-9 && (back.z[i] - ours.z[i]).abs() < 1e-9);
    }
}

/// Built-in names resolve; a wrong kind is an error; orientation is idempotent.
#[test]
fn resolve_names_and_orientation() {
    assert_eq!(resolve("s1002", ProfileKind::Wheel).unwrap().name, "S1002");
    assert_eq!(resolve("60E1", ProfileKind::Rail).unwrap().name, "60E1");
    assert!(resolve("S1002", ProfileKind::Rail).is_err());
    let w = s1002();
    let again = readers::orient(w.clone()).unwrap();
    assert_eq!(again.y, w.y);
    let flipped = readers::orient(w.flipped(true, true)).unwrap();
    for i in 0..w.y.len() {
        assert!((flipped.y[i] - w.y[i]).abs() < 1e-15 && (flipped.z[i] - w.z[i]).abs() < 1e-15);
    }
}

/// A uniform 1 mm wear depth on an R300 crown gives an R299 crown 1 mm lower: curvature within
/// 1e-3 relative, top within 1e-9 m.
#[test]
fn worn_profile_offsets_along_normal() {
    let y: Vec<f64> = (0..201).map(|i| -0.02 + 0.0002 * i as f64).collect();
    let z: Vec<f64> = y.iter().map(|&v| 0.3 - (0.09 - v * v).sqrt()).collect();
    let rail =
        Profile::from_points("crown", ProfileKind::Rail, ProfileSide::Either, y, z, &[]).unwrap();
    let worn = rail.worn(&|_y: f64| 1e-3).unwrap();
    let s = worn.param_at_y(0.0).unwrap();
    let p = worn.at(s);
    assert!((p.z - 1e-3).abs() < 1e-9);
    assert!((p.curvature().abs() * 0.299 - 1.0).abs() < 1e-3);
    let sampled = SampledWear { y0: -0.01, dy: 0.01, depth: vec![0.0, 2e-4, 0.0] };
    assert!((sampled.depth(0.005) - 1e-4).abs() < 1e-15);
    assert_eq!(sampled.depth(0.5), 0.0);
}
