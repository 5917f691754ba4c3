//! Tests of the coupled run on the reduced case (`CurvingParams::reduced`: short route, rigid
//! track, wear loop over the 4 m around the analysis section). Tolerances are stated per test.

use super::*;

/// Communication step of the tests (s).
const DT: f64 = 0.01;

fn reduced(speed_kmh: f64, superelevation: f64, cant: f64) -> CurvingParams {
    CurvingParams::reduced(speed_kmh, superelevation, cant).unwrap()
}

/// The reduced case on the paper's own profile pair: LM wheels (approximate) on CHN60 rails,
/// placed as Chinese practice places them (gauge point 16 mm, back-to-back 1353 mm).
fn reduced_paper_pair(speed_kmh: f64, superelevation: f64, cant: f64) -> CurvingParams {
    let mut p = reduced(speed_kmh, superelevation, cant);
    p.place_pair("LM", "CHN60", None, None);
    p.wheel_profile = "LM".into();
    p.rail_profile = "CHN60".into();
    p
}

fn run(p: CurvingParams) -> CurvingRun {
    let mut r = CurvingRun::new(p, None).unwrap();
    r.run_to_end(DT, 100.0).unwrap();
    r
}

/// Mass balance of the loop (eqs. 9 and 12): the worn volume of both rails (cumulative over the
/// map, worn area x section length) times the density equals the wear coefficient times the
/// frictional work the coupling fed in (each sample's work per metre, projected on the rail's y
/// like the strips, times the rail length it stands for, times the committed scale), within
/// 1e-9 relative, over two passes at scale 3. The volume must also be non-zero on both rails.
#[test]
fn worn_volume_balances_frictional_work() {
    let mut p = reduced(120.0, 0.100, 40.0);
    p.wear.passes = 2;
    p.wear.scale = 3.0;
    let r = run(p.clone());
    let st = r.state();
    assert_eq!(st.passes, 2);
    for rail in 0..2 {
        let v = st.map.total_volume(rail).unwrap();
        let lhs = v * p.wear.density;
        let rhs = p.wear.coefficient * st.fed_work[rail];
        assert!(v > 0.0, "rail {rail}: no wear");
        assert!((lhs - rhs).abs() <= 1e-9 * rhs, "rail {rail}: rho V = {lhs} kg, C_w W = {rhs} kg");
    }
}

/// Scaling: 1 pass at scale 2s and 2 passes at scale s give the same worn areas at the analysis
/// section and the same cumulative volumes within 1 % while the profile change is small (depths
/// of a few um against contact patches of several mm; the second pass differs only by the
/// wear fed back into the gap and U_wk). s = 1: one simulated pass already removes about 5 um at
/// the high rail's gauge corner (wheels 1 and 3), so the step guard is raised to 20 um here to
/// let the scale-2 pass through unsplit.
#[test]
fn scale_and_passes_are_interchangeable_for_small_wear() {
    let mut a = reduced(120.0, 0.100, 40.0);
    a.wear.map.max_step_depth = 20e-6;
    a.wear.passes = 1;
    a.wear.scale = 2.0;
    let mut b = a.clone();
    b.wear.passes = 2;
    b.wear.scale = 1.0;
    let (ra, rb) = (run(a), run(b));
    let (oa, ob) = (ra.outputs(), rb.outputs());
    assert_eq!(oa.real_passes, 2.0);
    assert_eq!(ob.real_passes, 2.0);
    println!(
        "worn areas {:?} vs {:?}",
        oa.rails.each_ref().map(|r| r.worn_area),
        ob.rails.each_ref().map(|r| r.worn_area)
    );
    for rail in 0..2 {
        let (x, y) = (oa.rails[rail].worn_area, ob.rails[rail].worn_area);
        assert!(
            oa.rails[rail].max_depth < 20e-6,
            "profile change not small: {}",
            oa.rails[rail].max_depth
        );
        assert!((x - y).abs() < 0.01 * x, "rail {rail}: worn area {x} (1 x 40) vs {y} (2 x 20)");
        let (x, y) = (oa.rails[rail].cumulative_volume, ob.rails[rail].cumulative_volume);
        assert!((x - y).abs() < 0.01 * x, "rail {rail}: volume {x} vs {y}");
    }
}

/// The analysis-section outputs of the chosen wheel are exactly (bit for bit) what a standalone
/// contact solve gives for the same load, creepages, gap (direct search at the held pose) and
/// rail wear, with the same warm start: every field of the sample and the pressure field. Done
/// in the second pass (scale 20) so that the gap carries the first pass's wear; the held wear
/// grid must equal the map's wear on that grid (exact: the map does not change within a pass).
#[test]
fn analysis_outputs_match_a_standalone_solve() {
    let mut p = reduced(120.0, 0.100, 40.0);
    p.wear.passes = 2;
    p.wear.scale = 20.0;
    p.sampling.field_wheel = 2;
    let mut r = CurvingRun::new(p.clone(), None).unwrap();
    // Run into the second pass, past the analysis position, before its end.
    let a = p.analysis_position();
    while !(r.state().passes == 1 && r.simulation().state().s > a + 2.0) {
        r.step(DT).unwrap();
    }
    let held = r.state().held.clone().unwrap();
    assert_eq!(held.wheel, 2);
    let got = r.outputs().wheels_at_analysis[1];
    let mut c = p.contact.clone();
    c.nx = held.nx;
    c.ny = held.ny;
    let gap = r
        .geometry()
        .gap_grid(&held.pose, held.input.side, held.centre_contact, c.nx, c.ny, c.dx, c.dy, None)
        .unwrap();
    let spec = sample::grid_spec(&c, &gap);
    let w = r.wear_map().wear_on_contact_grid(1, got.s, &spec).unwrap();
    assert_eq!(w, held.wear, "held wear differs from the map's");
    assert!(w.iter().any(|v| *v > 0.0), "the second pass should see wear");
    let mut solver = ContactSolver::new(
        Grid { nx: c.nx, ny: c.ny, dx: c.dx, dy: c.dy },
        Material { shear_modulus: c.shear_modulus, poisson: c.poisson },
    )
    .unwrap();
    let material = WearMaterial { wear_coefficient: p.wear.coefficient, density: p.wear.density };
    let solo = sample::solve_sample(
        &mut solver,
        &c,
        &material,
        &gap,
        &w,
        &held.input,
        held.transient_steps,
        held.warm.as_ref(),
    )
    .unwrap();
    let mut expect = solo.sample;
    expect.s = got.s;
    assert_eq!(got, expect);
    assert_eq!(r.state().fields.as_ref().unwrap().pressure, solo.warm.tangential.pressure);
}

/// A state snapshot (JSON) restored into a new run continues bit-identically: 40 steps of the
/// original and of the restored run give identical serialized states. Taken mid-pass inside the
/// wear range (warm starts, staged wear and a pending sample schedule all in play).
#[test]
fn state_round_trip_continues_identically() {
    let mut p = reduced(120.0, 0.100, 40.0);
    p.wear.passes = 2;
    let mut r = CurvingRun::new(p.clone(), None).unwrap();
    let a = p.analysis_position();
    while r.simulation().state().s < a - 1.0 {
        r.step(DT).unwrap();
    }
    let json = serde_json::to_string(r.state()).unwrap();
    let back: CurvingState = serde_json::from_str(&json).unwrap();
    let mut r2 = CurvingRun::from_state(p, None, back).unwrap();
    for _ in 0..40 {
        r.step(DT).unwrap();
        r2.step(DT).unwrap();
    }
    assert!(r.state().outputs.samples > 10);
    assert_eq!(
        serde_json::to_string(r.state()).unwrap(),
        serde_json::to_string(r2.state()).unwrap()
    );
}

/// Bad parameters are refused with the value and range named.
#[test]
fn bad_parameters_are_refused() {
    let mut p = reduced(120.0, 0.100, 40.0);
    p.wear.scale = -1.0;
    let e = CurvingRun::new(p, None).err().unwrap();
    assert!(e.contains("wear.scale = -1"), "{e}");
    let mut p = reduced(120.0, 0.100, 40.0);
    p.sampling.field_wheel = 5;
    let e = p.validate().unwrap_err();
    assert!(e.contains("field_wheel = 5") && e.contains("[1, 4]"), "{e}");
    let mut p = reduced(120.0, 0.100, 40.0);
    p.rail_profile = "/nonexistent/rail.txt".into();
    assert!(CurvingRun::new(p, None).is_err());
}

/// Left-right difference of the leading wheelset's vertical loads at the analysis position (N).
fn load_difference(o: &CurvingOutputs) -> f64 {
    let w = &o.dynamics_at_analysis.wheels;
    w[0].vertical_load - w[1].vertical_load
}

/// The paper's first conclusion (Table 1), on its own pair (LM on CHN60): the left-right load
/// difference of the leading wheelset grows with speed from 80 to 120 km/h (100 mm, 1:40).
/// Strictly increasing; a physical consequence of the unbalanced centrifugal acceleration
/// V^2/R - g h/s. The total wear of the four wheels grows too (printed).
#[test]
fn load_difference_grows_with_speed() {
    let outs: Vec<CurvingOutputs> = [80.0, 100.0, 120.0]
        .iter()
        .map(|&v| run(reduced_paper_pair(v, 0.100, 40.0)).outputs().clone())
        .collect();
    let d: Vec<f64> = outs.iter().map(load_difference).collect();
    let total: Vec<f64> = outs.iter().map(|o| o.wear_volume_at_analysis.iter().sum()).collect();
    println!("LM/CHN60: load differences {d:?} N, total wear {total:?} m3/m");
    assert!(d[0] < d[1] && d[1] < d[2], "load differences {d:?}");
}

fn superelevation_study() -> Vec<CurvingOutputs> {
    [0.100, 0.120, 0.140]
        .iter()
        .map(|&h| run(reduced_paper_pair(120.0, h, 40.0)).outputs().clone())
        .collect()
}

/// The paper's second conclusion on its own pair (LM on CHN60, 120 km/h, 1:40): more
/// super-elevation (100, 120, 140 mm) lowers the left-right load difference of the leading
/// wheelset, the leading wheel's largest pressure, the total wear of the four wheels and the
/// wear of wheels 2, 3 and 4. Strictly decreasing: less cant deficiency leaves less lateral
/// force for the creep forces to carry, so less creep and less frictional work overall
/// (wheel 1 alone does not follow: see `superelevation_lowers_leading_wheel_wear`).
#[test]
fn superelevation_lowers_load_difference_and_total_wear() {
    let outs = superelevation_study();
    let d: Vec<f64> = outs.iter().map(load_difference).collect();
    assert!(d[0] > d[1] && d[1] > d[2], "load differences {d:?}");
    let p: Vec<f64> = outs.iter().map(|o| o.wheels_at_analysis[0].max_pressure).collect();
    assert!(p[0] > p[1] && p[1] > p[2], "wheel 1 largest pressure {p:?}");
    let w: Vec<[f64; 4]> = outs.iter().map(|o| o.wear_volume_at_analysis).collect();
    let total: Vec<f64> = w.iter().map(|x| x.iter().sum()).collect();
    assert!(total[0] > total[1] && total[1] > total[2], "total wear {total:?}");
    for k in [1, 2, 3] {
        assert!(w[0][k] > w[1][k] && w[1][k] > w[2][k], "wheel {} wear {w:?}", k + 1);
    }
}

/// The paper's second conclusion for the leading wheel on the high rail (the largest wear):
/// more super-elevation lowers it too. IGNORED: the model disagrees for wheel 1 on both
/// pairs. Measured on the whole route (flexible track, 120 km/h, 1:40, 18 Dec 2026; mm3/mm per
/// pass): LM/CHN60 8.23e-3, 8.55e-3, 8.89e-3 for 100, 120, 140 mm (+4 % per 20 mm) while its
/// load falls 64.4 -> 61.3 kN and its pressure 3.01 -> 2.75 GPa. The leading wheel runs on the
/// high rail's gauge corner in full slip; its frictional work follows the attack angle
/// (0.070 -> 0.076 deg, the less cant deficiency the less the creep forces steer the wheelset)
/// more than the load. The sensitivity study (docs/findings.md) shows the attack angle set by
/// the primary longitudinal stiffness, which the paper does not publish. Not tuned.
#[test]
#[ignore = "disagrees with the paper: see this doc comment and docs/findings.md"]
fn superelevation_lowers_leading_wheel_wear() {
    let w: Vec<[f64; 4]> =
        superelevation_study().iter().map(|o| o.wear_volume_at_analysis).collect();
    println!("wear volumes per wheel for 100, 120, 140 mm: {w:?}");
    assert!(w[0][0] > w[1][0] && w[1][0] > w[2][0], "wheel 1 wear volumes {w:?}");
}

/// The paper's third conclusion on its own pair (LM on CHN60, 120 km/h, 120 mm): a steeper
/// rail cant (1/40 -> 1/20) raises the low rail's wear (wheels 2 + 4) and lowers the high
/// rail's (wheels 1 + 3), and so for the leading wheelset's wheels 1 and 2 alone. On S1002 /
/// 60E1 it is reversed (docs/findings.md). Compared 1/40 with 1/20 (1/30 printed).
#[test]
fn steeper_cant_shifts_wear_to_the_low_rail() {
    let w: Vec<[f64; 4]> = [40.0, 30.0, 20.0]
        .iter()
        .map(|&n| run(reduced_paper_pair(120.0, 0.120, n)).outputs().wear_volume_at_analysis)
        .collect();
    println!("LM/CHN60 wear volumes per wheel for cant 1/40, 1/30, 1/20: {w:?}");
    let (high, low) = (|x: &[f64; 4]| x[0] + x[2], |x: &[f64; 4]| x[1] + x[3]);
    assert!(low(&w[2]) > low(&w[0]) && high(&w[2]) < high(&w[0]), "rails: {w:?}");
    assert!(w[2][1] > w[0][1] && w[2][0] < w[0][0], "leading wheelset: {w:?}");
}

/// The transient option (the paper's Fig. 13: rolling from rest in steps of one element length
/// at the analysis section): after nx + ny steps the patch has rolled well beyond its own length,
/// so every wheel's wear volume at the analysis section matches the steady solve's within 1 % (measured: 0.3 %)
/// (the transient's memory of the start has decayed; a steady-state convergence check).
#[test]
fn transient_rolling_at_analysis_approaches_steady() {
    let steady = run(reduced(120.0, 0.100, 40.0));
    let mut p = reduced(120.0, 0.100, 40.0);
    p.sampling.transient_at_analysis = true;
    let transient = run(p);
    let (a, b) =
        (steady.outputs().wear_volume_at_analysis, transient.outputs().wear_volume_at_analysis);
    println!("steady {a:?}\ntransient {b:?}");
    for k in 0..4 {
        assert!(
            (a[k] - b[k]).abs() < 0.01 * a[k],
            "wheel {}: steady {} vs transient {}",
            k + 1,
            a[k],
            b[k]
        );
    }
}

/// The frame mapping of the module doc (mirrored grid on the left wheel): Kalker's creep forces
/// on each wheel have the signs of the dynamics' Shen-Hedrick-Elkins forces for the same
/// creepages, and magnitudes within 30 % (SHE is a heuristic fit of Kalker's linear theory
/// with saturation on a Hertz ellipse; the non-Hertzian patches here differ by 3-20 %).
/// Checked for every force component above 1 kN at the analysis section.
#[test]
fn kalker_creep_forces_agree_with_shen_hedrick_elkins() {
    let r = run(reduced(120.0, 0.100, 40.0));
    let o = r.outputs();
    let mut checked = 0;
    for k in 0..4 {
        let (kal, she) = (&o.wheels_at_analysis[k], &o.dynamics_at_analysis.wheels[k]);
        for (a, b, name) in [
            (kal.creep_force_long, she.long_creep_force, "longitudinal"),
            (kal.creep_force_lat, she.lat_creep_force, "lateral"),
        ] {
            if b.abs() > 1e3 {
                checked += 1;
                assert!(
                    a * b > 0.0 && (a - b).abs() < 0.3 * b.abs(),
                    "wheel {} {name}: Kalker {a} N, SHE {b} N",
                    k + 1
                );
            }
        }
    }
    assert!(checked >= 5, "only {checked} components above 1 kN");
}

/// The contact samples cover every map section exactly once: their lengths add up to the map's
/// length (1e-9 relative) and each lies inside its section.
#[test]
fn samples_cover_the_map_exactly() {
    let p = reduced(120.0, 0.100, 40.0);
    let r = CurvingRun::new(p.clone(), None).unwrap();
    let map = r.wear_map();
    let pts =
        sample_points(map, map.section_index(p.analysis_position()).unwrap(), 0.3, 0.07).unwrap();
    let total: f64 = pts.iter().map(|q| q.length).sum();
    let len = p.wear.map.s_end - p.wear.map.s_begin;
    assert!((total - len).abs() < 1e-9 * len, "{total} vs {len}");
    assert!(pts.iter().all(|q| q.s > p.wear.map.s_begin && q.s < p.wear.map.s_end));
    assert!(pts.iter().any(|q| q.analysis && q.length <= 0.07));
}

/// The field writer: the JSON file reads back equal; the CSV has a header and one row per
/// element.
#[test]
fn contact_fields_write_csv_and_json() {
    let r = run(reduced(120.0, 0.100, 40.0));
    let f = r.state().fields.clone().unwrap();
    let dir = std::env::temp_dir().join(format!("railwear-coupling-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (json, csv) = (dir.join("fields.json"), dir.join("fields.csv"));
    r.write_fields(&json).unwrap();
    r.write_fields(&csv).unwrap();
    let back: ContactFields =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(back, f);
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().count(), 2 + f.nx * f.ny);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Rail cant 1:20 (atan(1/20)) on the short route with the wear loop over the
/// whole route (entry transition included, where the leading wheel touches the high rail at the
/// tread and the gauge corner, 22 mm apart, and the widened grid overhangs the field side of
/// the head). The run must complete; some samples must have needed clipped grids (so the case
/// is exercised), and the mass balance of `worn_volume_balances_frictional_work` must hold
/// (1e-9 relative) with the clipped rows in play.
#[test]
fn cant_1_in_20_runs_with_clipped_grids() {
    let mut p = reduced(100.0, 0.100, 20.0);
    p.wear.map.s_begin = 0.0;
    p.wear.map.s_end = p.dynamics.route.length();
    p.sampling.analysis_spacing = 0.5;
    let r = run(p.clone());
    let o = r.outputs();
    println!(
        "samples {}, enlarged {}, clipped {}",
        o.samples, o.enlarged_samples, o.clipped_samples
    );
    assert!(
        o.clipped_samples > 0,
        "no sample needed a clipped grid: the test does not exercise the case"
    );
    for rail in 0..2 {
        let lhs = r.state().map.total_volume(rail).unwrap() * p.wear.density;
        let rhs = p.wear.coefficient * r.state().fed_work[rail];
        assert!(
            rhs > 0.0 && (lhs - rhs).abs() <= 1e-9 * rhs,
            "rail {rail}: rho V = {lhs} kg, C_w W = {rhs} kg"
        );
    }
}

/// A widened gap grid that overhangs the rail head: the rows beside the head are marked off the
/// rail with the no-contact gap, exactly those whose tangent-plane point lies beyond the head's
/// lateral extent (60E1: the profile's end points); every other row equals, bit for bit, the
/// same row of a narrower grid that stays on the rail (rows do not depend on the grid size).
#[test]
fn gap_grid_rows_beside_the_rail_are_clipped() {
    let p = reduced(100.0, 0.100, 20.0);
    let r = CurvingRun::new(p, None).unwrap();
    let g = r.geometry();
    let pose = WheelsetPose { lateral: -6e-3, yaw: 0.0, rails: Default::default() };
    let sol = g.solve_pose(&pose).unwrap();
    let side = crate::geometry::LEFT;
    let rail = &g.rails[side];
    let (y0, y1) = (rail.at(0.0).y, rail.at(rail.length()).y);
    let (lo, hi) = (y0.min(y1), y0.max(y1));
    let spec = |ny| crate::geometry::GridSpec { nx: 5, ny, dx: 0.8e-3, dy: 0.8e-3 };
    let wide = g.gap_grid_of(&sol, side, 0, &spec(121), None).unwrap();
    let off = wide.off_rail.iter().filter(|o| **o).count();
    assert!(off > 0, "the 96 mm wide grid should overhang the {} mm head", (hi - lo) * 1e3);
    for j in 0..wide.ny {
        let y = wide.y_rail_centre[j];
        assert_eq!(
            wide.off_rail[j],
            y < lo || y > hi,
            "row {j}: rail y {y} m against the head [{lo}, {hi}] m"
        );
        if wide.off_rail[j] {
            assert!(wide.h[j * 5..(j + 1) * 5]
                .iter()
                .all(|h| *h == crate::geometry::search::OFF_RAIL_GAP));
        }
    }
    // The narrower grid: the largest symmetric one without off rows (found by the wide grid).
    let first = wide.off_rail.iter().position(|o| !*o).unwrap();
    let last = wide.off_rail.iter().rposition(|o| !*o).unwrap();
    let half = (wide.ny / 2 - first).min(last - wide.ny / 2);
    let narrow = g.gap_grid_of(&sol, side, 0, &spec(2 * half + 1), None).unwrap();
    assert!(!narrow.off_rail.contains(&true));
    let shift = wide.ny / 2 - half;
    for j in 0..narrow.ny {
        assert_eq!(narrow.y_rail_centre[j], wide.y_rail_centre[j + shift], "row {j}");
        assert_eq!(
            narrow.h[j * 5..(j + 1) * 5],
            wide.h[(j + shift) * 5..(j + shift + 1) * 5],
            "row {j}"
        );
    }
}

/// Wear timing: stepping through one pass, the rail wear outputs show the
/// current pass so far. Before the pass end both rails' worn area at the analysis section is
/// already > 0 (once the wheels have passed it), never decreases from step to step, and the
/// last value before the pass end equals, bit for bit, the committed one after it (no sample
/// between: checked), as does the cumulative volume.
#[test]
fn wear_outputs_grow_during_the_pass() {
    let p = reduced(120.0, 0.100, 40.0);
    let mut r = CurvingRun::new(p, None).unwrap();
    let mut prev = r.outputs().clone();
    let mut seen_before_end = false;
    while r.state().passes == 0 {
        r.step(DT).unwrap();
        let o = r.outputs().clone();
        for rail in 0..2 {
            let (a, b) = (prev.rails[rail].worn_area, o.rails[rail].worn_area);
            assert!(
                b >= a,
                "rail {rail}: worn area fell from {a} to {b} at t = {}",
                r.simulation().state().time
            );
            assert!(o.rails[rail].cumulative_volume >= prev.rails[rail].cumulative_volume);
        }
        if o.passes == 0 {
            seen_before_end |= o.rails.iter().all(|x| x.worn_area > 0.0);
            prev = o;
        } else {
            assert_eq!(
                prev.samples, o.samples,
                "a sample fell into the pass-end step: choose another DT"
            );
            assert_eq!(
                prev.rails, o.rails,
                "the staged figures before the pass end differ from the committed ones"
            );
        }
    }
    assert!(seen_before_end, "no wear shown before the pass end");
}

fn state_json(r: &CurvingRun) -> String {
    serde_json::to_string(r.state()).unwrap()
}

/// Equality of two serialized states, reporting the first difference with some context.
fn assert_same(a: &str, b: &str, what: &str) {
    if let Some(i) = a
        .bytes()
        .zip(b.bytes())
        .position(|(x, y)| x != y)
        .or((a.len() != b.len()).then(|| a.len().min(b.len())))
    {
        let lo = i.saturating_sub(150);
        panic!(
            "{what}: states differ at byte {i}:\n{}\n{}",
            &a[lo..(i + 60).min(a.len())],
            &b[lo..(i + 60).min(b.len())]
        );
    }
}

/// `set_speed` (the FMU's tunable speed) continues bit-identically to
/// rebuilding the run from its state with the new speed (the former way): 40 steps after a
/// change from 120 to 100 km/h mid-pass inside the wear range give identical serialized states,
/// and the run kept its contact table (same shared geometry). Bad speeds are refused.
#[test]
fn set_speed_continues_as_a_rebuild() {
    let p = reduced(120.0, 0.100, 40.0);
    let mut r = CurvingRun::new(p.clone(), None).unwrap();
    while r.simulation().state().s < p.analysis_position() - 1.0 {
        r.step(DT).unwrap();
    }
    let mut st = r.state().clone();
    st.sim.speed = 100.0 / 3.6;
    let mut rebuilt = CurvingRun::from_state(p, None, st).unwrap();
    let shared = Arc::clone(r.shared_geometry());
    r.set_speed(100.0 / 3.6).unwrap();
    assert!(Arc::ptr_eq(&shared, r.shared_geometry()), "set_speed rebuilt the geometry");
    // The dynamics' states (accelerations re-evaluated at the new speed) are equal at once;
    // the run's copy of it in a rebuilt run is refreshed at its first step.
    assert_eq!(r.simulation().state(), rebuilt.simulation().state());
    for _ in 0..40 {
        r.step(DT).unwrap();
        rebuilt.step(DT).unwrap();
    }
    assert!(r.state().outputs.samples > 10);
    assert_eq!(r.simulation().state().speed, 100.0 / 3.6);
    assert_same(&state_json(&r), &state_json(&rebuilt), "after 40 steps");
    for bad in [-1.0, f64::NAN] {
        let e = r.set_speed(bad).unwrap_err();
        assert!(e.contains("solver.speed"), "{e}");
    }
}

/// Restoring a state whose table wear is the current one builds no contact
/// table, and continues bit-identically to a full rebuild. Two passes at scale 20 with the table
/// rebuilt after the first (rebuild depth 1 um), state taken mid-way through the second pass
/// (worn table): a full `from_state`, a `from_state_shared` with the run's geometry (the same
/// `Arc`: no build) and the original run give identical serialized states over 8 steps (still
/// in the pass); the original restored in place to that state (`restore`, geometry kept)
/// repeats them exactly; and so it does once more after running to the end (the table was
/// rebuilt at the pass end, so `restore` rebuilds it for the state's table wear).
#[test]
fn restore_with_the_same_table_wear_reuses_the_table() {
    let mut p = reduced(120.0, 0.100, 40.0);
    p.wear.passes = 2;
    p.wear.scale = 20.0;
    p.wear.table_rebuild_depth = 1e-6;
    let mut r = CurvingRun::new(p.clone(), None).unwrap();
    let a = p.analysis_position();
    while !(r.state().passes == 1 && r.simulation().state().s > a - 1.0) {
        r.step(DT).unwrap();
    }
    assert_eq!(r.outputs().table_builds, 2, "the table should carry the first pass's wear");
    let st = r.state().clone();
    assert_eq!(st.table_wear, r.shared_geometry().table_wear);
    let mut full = CurvingRun::from_state(p.clone(), None, st.clone()).unwrap();
    let mut shared =
        CurvingRun::from_state_shared(p.clone(), None, st.clone(), Some(r.shared_geometry()))
            .unwrap();
    assert!(Arc::ptr_eq(r.shared_geometry(), shared.shared_geometry()), "the table was rebuilt");
    assert!(!Arc::ptr_eq(r.shared_geometry(), full.shared_geometry()));
    let geometry = Arc::clone(r.shared_geometry());
    let mut states = Vec::new();
    for k in 0..8 {
        r.step(DT).unwrap();
        full.step(DT).unwrap();
        shared.step(DT).unwrap();
        let j = state_json(&r);
        assert_same(&j, &state_json(&full), &format!("full rebuild, step {k}"));
        assert_same(&j, &state_json(&shared), &format!("shared geometry, step {k}"));
        states.push(j);
    }
    assert_eq!(r.state().passes, 1, "still in the second pass");
    assert!(r.state().outputs.samples > st.outputs.samples + 10);
    r.restore(st.clone()).unwrap();
    assert!(Arc::ptr_eq(&geometry, r.shared_geometry()), "restore rebuilt the table");
    for (k, j) in states.iter().enumerate() {
        r.step(DT).unwrap();
        assert_same(&state_json(&r), j, &format!("restored in place, step {k}"));
    }
    r.run_to_end(DT, 100.0).unwrap();
    assert_eq!(r.outputs().table_builds, 3);
    r.restore(st).unwrap();
    assert_eq!(r.shared_geometry().table_wear, r.state().table_wear);
    for (k, j) in states.iter().enumerate() {
        r.step(DT).unwrap();
        assert_same(&state_json(&r), j, &format!("restored after the end, step {k}"));
    }
}

/// The radius check of `CurvingParams::validate` (rigid-bogie curving: the leading wheelset's
/// attack angle is at least a / R): with the paper's half wheelbase a = 1.25 m and the default
/// table's yaw range of 12 mrad the smallest radius is a / psi_max = 104.2 m. 100 m is refused
/// with a reason naming curve.radius, the needed angle (12.50 mrad) and the smallest radius;
/// 105 m and the paper's 800 m pass; a table over y only (one yaw) accepts any radius.
#[test]
fn curves_too_sharp_for_the_contact_table_are_refused() {
    let mut p = CurvingParams::paper_default().unwrap();
    assert_eq!(p.dynamics.vehicle.half_wheelbase, 1.25);
    assert_eq!((p.table.yaw[0], p.table.yaw.last()), (-12e-3, Some(&12e-3)));
    p.validate().unwrap();
    p.dynamics.route.radius = 100.0;
    let e = p.validate().unwrap_err();
    assert!(
        e.contains("curve.radius = 100 m") && e.contains("12.50 mrad") && e.contains("104 m"),
        "{e}"
    );
    p.dynamics.route.radius = 105.0;
    p.validate().unwrap();
    p.dynamics.route.radius = 100.0;
    p.table.yaw = vec![0.0];
    p.validate().unwrap();
}

/// A Hertz-like gap h = a x^2 + b y^2 on an nx x ny grid of the loop's element size, centred
/// like the geometry's gap grids (element centres at (i + 0.5 - n / 2) d).
pub(super) fn quadratic_gap(
    c: &params::ContactLoopParams,
    nx: usize,
    ny: usize,
) -> crate::geometry::GapGrid {
    let (a, b) = (1.0870, 1.6667);
    let at = |k: usize, n: usize, d: f64| (k as f64 + 0.5 - n as f64 / 2.0) * d;
    crate::geometry::GapGrid {
        dx: c.dx,
        dy: c.dy,
        nx,
        ny,
        h: (0..nx * ny)
            .map(|e| a * at(e % nx, nx, c.dx).powi(2) + b * at(e / nx, ny, c.dy).powi(2))
            .collect(),
        y_rail_centre: (0..ny).map(|j| at(j, ny, c.dy)).collect(),
        off_rail: vec![false; ny],
    }
}

/// The grid ladder (`sample::widen_step`, `sample::smallest_fitting`) and warm starts moved
/// between grid sizes (`sample::warm_on`). A patch that fits the paper's 21 x 21 grid, solved
/// there and on the grid widened by one step across (21 x 31, same element size and centre:
/// the same discrete problem plus unloaded elements), gives the same contact whether the wide
/// solve starts cold or from the moved warm start: forces within 1e-5 of f P, maximum pressure
/// and areas within 1e-5 relative (the iterations' tolerances are 1e-8 and 1e-6). The ladder
/// brings that solution back to 21 x 21; moving a warm start out and back is exact; an
/// element near the wide grid's edge asks for the step or two it needs.
#[test]
fn widened_grids_and_moved_warm_starts_give_the_same_contact() {
    let c = params::ContactLoopParams::default();
    assert_eq!((c.nx, c.ny), (21, 21));
    assert_eq!(sample::widen_step(21), 10);
    let material = WearMaterial { wear_coefficient: 1e-6, density: 7850.0 };
    let input = SampleInput {
        side: 1,
        load: 60e3,
        creepage: [1.5e-3, -8e-4, 0.2],
        contact_angle: 0.03,
        speed: 33.3,
        friction_factor: 1.0,
    };
    let solve = |ny: usize, warm: Option<&sample::Warm>| {
        let mut cc = c.clone();
        cc.ny = ny;
        let mut solver = ContactSolver::new(
            Grid { nx: cc.nx, ny, dx: cc.dx, dy: cc.dy },
            Material { shear_modulus: cc.shear_modulus, poisson: cc.poisson },
        )
        .unwrap();
        let gap = quadratic_gap(&cc, cc.nx, ny);
        sample::solve_sample(
            &mut solver,
            &cc,
            &material,
            &gap,
            &vec![0.0; cc.nx * ny],
            &input,
            0,
            warm,
        )
        .unwrap()
    };
    let base = solve(21, None);
    let moved = sample::warm_on(&base.warm, 21, 31).unwrap();
    assert_eq!(sample::warm_on(&moved, 21, 21).as_ref(), Some(&base.warm), "out and back");
    assert!(
        sample::warm_on(&base.warm, 21, 30).is_none(),
        "centres of 21 and 30 rows do not align"
    );
    let fp = c.friction_kinetic * input.load;
    for (what, wide) in [("cold", solve(31, None)), ("warm", solve(31, Some(&moved)))] {
        let (a, b) = (&base.sample, &wide.sample);
        for (name, x, y) in [
            ("fx", a.creep_force_long, b.creep_force_long),
            ("fy", a.creep_force_lat, b.creep_force_lat),
        ] {
            assert!((x - y).abs() < 1e-5 * fp, "{what}: {name} {x} on 21 x 21 vs {y} on 21 x 31");
        }
        for (name, x, y) in [
            ("max pressure", a.max_pressure, b.max_pressure),
            ("contact area", a.contact_area, b.contact_area),
            ("stick area", a.stick_area, b.stick_area),
        ] {
            assert!(
                (x - y).abs() <= 1e-5 * x.abs().max(1e-12),
                "{what}: {name} {x} on 21 x 21 vs {y} on 21 x 31"
            );
        }
        assert_eq!(sample::smallest_fitting(&wide.warm.normal, (21, 21)), (21, 21), "{what}");
    }
    // One loaded element in row j of a 21 x 41 grid: the central 21 rows less their edges are
    // 11..=29, the central 31 less theirs 6..=34.
    let grid = Grid { nx: 21, ny: 41, dx: c.dx, dy: c.dy };
    for (j, expect) in
        [(20, 21), (11, 21), (29, 21), (10, 31), (30, 31), (6, 31), (34, 31), (5, 41), (35, 41)]
    {
        let mut pressure = vec![0.0; 21 * 41];
        pressure[j * 21 + 10] = 1e9;
        let n = crate::contact::NormalSolution {
            grid,
            pressure,
            approach: 0.0,
            load: 1.0,
            iterations: 0,
        };
        assert_eq!(sample::smallest_fitting(&n, (21, 21)), (21, expect), "loaded row {j}");
    }
}

/// The contact worker (`sampling.contact_thread`, `pipeline`) changes nothing: two passes of
/// the reduced case with the wear loop on (scale 20), at communication steps of 0.01 s and of
/// 0.037 s, run with the contact samples on the worker threads and inline, give identical
/// serialized states after every step (warm starts, staged and committed wear, outputs).
#[test]
fn contact_worker_thread_gives_the_inline_results() {
    for dt in [DT, 0.037] {
        let mut p = reduced(120.0, 0.100, 40.0);
        p.wear.passes = 2;
        p.wear.scale = 20.0;
        let mut q = p.clone();
        p.sampling.contact_thread = true;
        q.sampling.contact_thread = false;
        let (mut a, mut b) = (CurvingRun::new(p, None).unwrap(), CurvingRun::new(q, None).unwrap());
        let mut steps = 0;
        while !a.state().finished {
            a.step(dt).unwrap();
            b.step(dt).unwrap();
            steps += 1;
            assert_same(&state_json(&a), &state_json(&b), &format!("dt {dt}, step {steps}"));
            assert!(steps < 100_000);
        }
        let st = a.state();
        assert!(
            st.finished && st.passes == 2 && st.outputs.samples >= 40,
            "dt {dt}: finished {}, passes {}, samples {}",
            st.finished,
            st.passes,
            st.outputs.samples
        );
    }
}

/// The quick case's run (the FMU's `model::QUICK_CASE`: 61-point table, rigid track) with the
/// irregularity file `text` (written to a temporary file), or none.
fn quick_run_with_file(name: &str, text: Option<&str>) -> Result<CurvingRun, String> {
    let mut m = crate::model::Params::default();
    m.contact.table_points = 61;
    m.track.flexible = false;
    let mut p = m.curving_params(None, None, None)?;
    let dir = std::env::temp_dir().join(format!("rw-start-{}-{name}", std::process::id()));
    if let Some(text) = text {
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("irr.csv"), text).unwrap();
        p.irregularity.file = dir.join("irr.csv").display().to_string();
    }
    let run = CurvingRun::new(p, None);
    std::fs::remove_dir_all(&dir).ok();
    run
}

/// A file whose irregularity is already there at the start. A 1 mm lateral offset of both
/// rails: the start is found on it directly, the wheelsets centred on the rails (1 mm within
/// 1e-6 m), nothing faded. A 1 mm lateral ramp of the left rail alone over the first 10 m
/// (a gauge change; the start solve on it fails where the wheelsets sit near the table's
/// contact jump): the irregularity is faded in after the start instead, the start is the
/// design track's bit for bit, the fade is in the state, and past it (1.5 s later, the
/// trailing wheelset 10 m beyond the fade's end) the rails under both wheelsets carry the
/// file's offsets exactly.
#[test]
fn an_irregularity_at_the_start_is_started_on_or_faded_in() {
    let offset = quick_run_with_file(
        "offset",
        Some("s,ll,lv,rl,rv\n-50,0.001,0,0.001,0\n500,0.001,0,0.001,0\n"),
    )
    .unwrap();
    assert_eq!(offset.state().start.irregularity_fade, None);
    for w in &offset.simulation().outputs().wheelsets {
        assert!((w.lateral - 1e-3).abs() < 1e-6, "wheelset at {} m", w.lateral);
    }
    let plain = quick_run_with_file("plain", None).unwrap();
    let mut ramp =
        quick_run_with_file("ramp", Some("s,ll,lv,rl,rv\n0,0,0,0,0\n10,0.001,0,0,0\n")).unwrap();
    let s0 = plain.state().start.s;
    let a = plain.params().dynamics.vehicle.half_wheelbase;
    assert_eq!(
        ramp.state().start.irregularity_fade,
        Some((s0 + a, crate::dynamics::IRREGULARITY_FADE))
    );
    assert_eq!(ramp.state().start.q, plain.state().start.q, "the start is the design track's");
    for _ in 0..30 {
        ramp.step(0.05).unwrap();
    }
    let sim = ramp.simulation();
    let s = sim.state().s;
    assert!(s - a > s0 + a + crate::dynamics::IRREGULARITY_FADE + 10.0, "at {s} m");
    for i in 0..2 {
        let o =
            sim.model().irregularity_offsets(i, s + sim.model().params.vehicle.wheelset_offset(i));
        assert_eq!((o.lateral, o.vertical), ([0.001, 0.0], [0.0; 2]), "wheelset {i}");
    }
}

/// The direct search at a pose that failed (a contact sample of the default pass on the
/// `fra4` irregularity at s = 12.45 m: the right wheel at its gauge corner, the rails offset by
/// the irregularity and rolled by the flexible track). The tracked candidates of one side were
/// lost during the roll bracketing and their placeholder distance sent the bracket to -0.1 rad,
/// where the verification scan found the left wheel off its rail. Now the full scans take over:
/// the search balances both wheels (each wheel's primary contact at zero separation, 1e-9 m),
/// at a roll within 1e-3 rad of the pose 0.25 mm beside it, which never needed the fallback.
#[test]
fn a_lost_tracked_candidate_falls_back_to_the_full_scans() {
    use crate::geometry::{RailOffset, WheelsetPose};
    let run = CurvingRun::new(CurvingParams::reduced(120.0, 0.1, 40.0).unwrap(), None).unwrap();
    let g = &run.shared_geometry().geometry;
    let rail = |lateral, vertical, roll| RailOffset { lateral, vertical, roll };
    let pose = WheelsetPose {
        lateral: 0.011249238192330278,
        yaw: 4.336422241660611e-5,
        rails: [
            rail(0.0009373189813855036, 0.0034489401029218236, -0.0018140016299160583),
            rail(0.003802615708774628, 0.007734704695665048, 0.008324333126641777),
        ],
    };
    let sol = g.solve_pose(&pose).unwrap();
    for side in 0..2 {
        let p = sol.geometry.wheels[side].valid()[0];
        assert!(p.separation.abs() < 1e-9, "side {side}: separation {}", p.separation);
    }
    let beside = g.solve_pose(&WheelsetPose { lateral: pose.lateral - 2.5e-4, ..pose }).unwrap();
    let (r, rb) = (sol.geometry.roll, beside.geometry.roll);
    assert!((r - rb).abs() < 1e-3, "roll {r} vs {rb} beside");
}
