//! Checks of the spin term of the rolling discretisation (`steady_slip.rs`), and the grid
//! convergence study behind its choice (`spin_discretisation_study`, ignored: run it with
//! `cargo test --release --lib spin_discretisation_study -- --ignored --nocapture`).

use super::*;

pub(super) const STEEL: Material = Material { shear_modulus: 8.0769e10, poisson: 0.3 };

/// Side of the study's square grid (m): the paper's 21 elements of 0.8 mm.
const EXTENT: f64 = 21.0 * 0.8e-3;

/// A Hertzian patch of the study: gap a1 x^2 + b1 y^2 (1/m) under `load` (N).
#[derive(Clone, Copy, Debug)]
pub(super) struct Patch {
    pub(super) name: &'static str,
    pub(super) a1: f64,
    pub(super) b1: f64,
    pub(super) load: f64,
}

/// The paper's case (R460 wheel on an R300 crown, 70 kN: a = 6.36, b = 4.78 mm, about 16 x 12
/// elements of 0.8 mm) and a circle of about the same size (a = 6.01 mm).
pub(super) const ELLIPSE: Patch =
    Patch { name: "ellipse", a1: 1.0 / 0.92, b1: 1.0 / 0.6, load: 70e3 };
pub(super) const CIRCLE: Patch = Patch { name: "circle", a1: 1.05, b1: 1.05, load: 70e3 };

/// Solver and normal solution of `patch` on n x n elements over the fixed extent.
pub(super) fn normal_on(patch: Patch, n: usize, m: Material) -> (ContactSolver, NormalSolution) {
    let d = EXTENT / n as f64;
    let grid = Grid { nx: n, ny: n, dx: d, dy: d };
    let mut s = ContactSolver::new(grid, m).unwrap();
    let h = grid.quadratic_gap(patch.a1, patch.b1);
    let sol = s.solve_normal(&h, None, patch.load, None, &NormalOptions::default()).unwrap();
    (s, sol)
}

fn steady() -> Rolling {
    Rolling { speed: 30.0, mode: RollingMode::Steady }
}

fn friction(f: f64) -> Friction {
    Friction { static_coefficient: f, kinetic: f }
}

fn creep(xi: f64, eta: f64, phi: f64) -> Creepage {
    Creepage { longitudinal: xi, lateral: eta, spin: phi }
}

/// Steady solution of one case at tolerance `tol` with the spin term at `point`.
fn solve(
    s: &mut ContactSolver,
    normal: &NormalSolution,
    c: Creepage,
    f: f64,
    point: SpinSlipPoint,
    tol: f64,
) -> TangentialSolution {
    let opts = TangentialOptions { tolerance: tol, spin_slip: point, ..Default::default() };
    s.solve_tangential(normal, &c, &friction(f), &steady(), None, &opts).unwrap()
}

/// The study's cases: (xi, eta, phi (1/m), f).
const STUDY_CASES: [(f64, f64, f64, f64); 8] = [
    (0.0, 0.0, 0.02, 0.3),
    (0.0, 0.0, 0.3, 0.3),
    (0.0, 0.0, 1.0, 0.3),
    (0.0, 0.0, 3.0, 0.3),
    (0.0, 0.0, 0.1, 0.3),
    (0.0, -5e-4, 0.3, 0.3),
    (0.0, 1e-3, 1.0, 0.3),
    (3e-3, 1e-3, 1.0, 0.3),
];

/// The grid sides of the studies: STUDY_NS (comma-separated), default 21, 42, 84, 168 (the
/// element halved each time over the same extent).
fn study_grids() -> Vec<usize> {
    std::env::var("STUDY_NS")
        .ok()
        .map(|v| v.split(',').filter_map(|t| t.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![21, 42, 84, 168])
}

/// The discretisations of the studies: STUDY_POINTS (comma-separated names of
/// [`SpinSlipPoint`]), default all four.
fn study_points() -> Vec<SpinSlipPoint> {
    let all = [
        SpinSlipPoint::ElementCentre,
        SpinSlipPoint::SixthStep,
        SpinSlipPoint::HalfStep,
        SpinSlipPoint::ThreePoint,
    ];
    match std::env::var("STUDY_POINTS") {
        Ok(v) => {
            all.into_iter().filter(|p| v.split(',').any(|t| t.trim() == format!("{p:?}"))).collect()
        }
        Err(_) => all.to_vec(),
    }
}

#[test]
#[ignore = "grid convergence study (minutes in release); prints the table of the physics doc"]
fn spin_discretisation_study() {
    // Grids: the paper's 21 x 21 over 16.8 mm, refined by halving the element (same patch).
    // STUDY_NS (comma-separated sides, default 21,42,84,168) chooses the grids.
    let ns = study_grids();
    let points = study_points();
    println!("patch,n,dx_mm,xi,eta,phi,f,point,fx_fn,fy_fn,mz_fnc,stick_frac,iters,ms");
    for patch in [CIRCLE, ELLIPSE] {
        let hz = Hertz::solve(patch.a1, patch.b1, patch.load, STEEL.combined_modulus()).unwrap();
        let c = (hz.a * hz.b).sqrt();
        eprintln!("{}: a {:.3} mm, b {:.3} mm", patch.name, hz.a * 1e3, hz.b * 1e3);
        for &n in &ns {
            let (mut s, normal) = normal_on(patch, n, STEEL);
            let area = normal.contact_area();
            for &(xi, eta, phi, f) in &STUDY_CASES {
                for &point in &points {
                    let t0 = std::time::Instant::now();
                    let t = solve(&mut s, &normal, creep(xi, eta, phi), f, point, 1e-9);
                    let ms = t0.elapsed().as_secs_f64() * 1e3;
                    let fnrm = f * patch.load;
                    println!(
                        "{},{n},{:.5},{xi:e},{eta:e},{phi},{f},{point:?},{:.7},{:.7},{:.7},{:.4},{},{ms:.1}",
                        patch.name,
                        s.grid().dx * 1e3,
                        t.fx() / fnrm,
                        t.fy() / fnrm,
                        t.mz() / (fnrm * c),
                        t.stick_area() / area,
                        t.sweeps,
                    );
                }
            }
        }
    }
}

#[test]
#[ignore = "refinement in one direction at a time (a minute in release)"]
fn spin_anisotropic_refinement_study() {
    // Which direction's element size carries the paper grid's error: the study's cases on
    // nx x ny elements over the same square, refining x (the rolling direction: transport
    // difference, leading and trailing edges) and y (the rows: the patch's lateral edges) one
    // at a time. STUDY_POINTS chooses the discretisations.
    let points = study_points();
    println!("patch,nx,ny,xi,eta,phi,point,fx_fn,fy_fn,mz_fnc,stick_frac,area_over_hertz");
    for patch in [CIRCLE, ELLIPSE] {
        let hz = Hertz::solve(patch.a1, patch.b1, patch.load, STEEL.combined_modulus()).unwrap();
        let c = (hz.a * hz.b).sqrt();
        for (nx, ny) in [(21, 21), (42, 21), (21, 42), (42, 42), (84, 21), (21, 84)] {
            let grid = Grid { nx, ny, dx: EXTENT / nx as f64, dy: EXTENT / ny as f64 };
            let mut s = ContactSolver::new(grid, STEEL).unwrap();
            let h = grid.quadratic_gap(patch.a1, patch.b1);
            let normal =
                s.solve_normal(&h, None, patch.load, None, &NormalOptions::default()).unwrap();
            let area = normal.contact_area();
            let hertz_area = std::f64::consts::PI * hz.a * hz.b;
            for &(xi, eta, phi, f) in &STUDY_CASES {
                for &point in &points {
                    let t = solve(&mut s, &normal, creep(xi, eta, phi), f, point, 1e-9);
                    let fnrm = f * patch.load;
                    println!(
                        "{},{nx},{ny},{xi:e},{eta:e},{phi},{point:?},{:.7},{:.7},{:.7},{:.4},{:.4}",
                        patch.name,
                        t.fx() / fnrm,
                        t.fy() / fnrm,
                        t.mz() / (fnrm * c),
                        t.stick_area() / area,
                        area / hertz_area,
                    );
                }
            }
        }
    }
}

/// Kalker's creepage coefficients (Kalker 1990, Table E.3; nu = 0.25, a/b = 1), from his
/// linear theory (no grid): the independent reference of the small-spin regime.
pub(super) const C22_025: f64 = 3.67;
pub(super) const C23_025: f64 = 1.47;
pub(super) const KALKER_MATERIAL: Material = Material { shear_modulus: 8.0e10, poisson: 0.25 };

/// Linear-regime coefficients (C22, C23) of the circle on n x n elements over the extent, with
/// the spin term at `point`: Fy = -G c^2 (C22 eta + c C23 phi) at creepages so small that the
/// contact sticks.
fn linear_coefficients(n: usize, point: SpinSlipPoint) -> (f64, f64, f64) {
    let (mut s, normal) = normal_on(CIRCLE, n, KALKER_MATERIAL);
    let m = KALKER_MATERIAL;
    let hz = Hertz::solve(CIRCLE.a1, CIRCLE.b1, CIRCLE.load, m.combined_modulus()).unwrap();
    let c = (hz.a * hz.b).sqrt();
    let tiny = 1e-7;
    let g = m.shear_modulus;
    let c22 =
        -solve(&mut s, &normal, creep(0.0, tiny, 0.0), 0.3, point, 1e-10).fy() / (g * c * c * tiny);
    let phi = tiny / c;
    let c23 = -solve(&mut s, &normal, creep(0.0, 0.0, phi), 0.3, point, 1e-10).fy()
        / (g * c.powi(3) * phi);
    (c22, c23, s.grid().dx / c)
}

#[test]
#[ignore = "grid convergence of Kalker's C23 (a minute in release)"]
fn kalker_c23_study() {
    println!("n,dx_over_c,point,c22,c23");
    for n in study_grids() {
        for point in study_points() {
            let (c22, c23, h) = linear_coefficients(n, point);
            println!("{n},{h:.5},{point:?},{c22:.5},{c23:.5}");
        }
    }
    println!("Kalker: C22 {C22_025}, C23 {C23_025}");
}

/// The paper's grid: 21 x 21 elements of 0.8 mm.
pub(super) const PAPER_N: usize = 21;

#[test]
fn pure_spin_gives_no_longitudinal_force_by_symmetry() {
    // Reference: symmetry. Pressure and grid are symmetric in y, and pure spin has W1 = -dq phi
    // y odd and W2 = dq phi (x + dq/6) even in y, so p1 is odd, p2 even and Fx = 0. Tolerance
    // 1e-8 f N (round-off and the solver tolerance 1e-10); a spin offset wrongly put into W1
    // (which is y-even) would give |Fx| of order 1e-2 f N.
    for patch in [CIRCLE, ELLIPSE] {
        let (mut s, normal) = normal_on(patch, PAPER_N, STEEL);
        for phi in [0.3, 1.0, 3.0] {
            let t =
                solve(&mut s, &normal, creep(0.0, 0.0, phi), 0.3, SpinSlipPoint::SixthStep, 1e-10);
            let fx = t.fx() / (0.3 * patch.load);
            assert!(fx.abs() <= 1e-8, "{} phi {phi}: Fx / fN = {fx:e}", patch.name);
            assert!(t.fy() < 0.0, "{} phi {phi}: positive spin gives negative Fy", patch.name);
        }
    }
}

#[test]
fn the_sixth_step_is_the_lateral_creepage_phi_dq_over_six() {
    // Hand check: W2 = dq (eta + phi (x + dq/6)) = dq ((eta + phi dq/6) + phi x), so the
    // adopted discretisation of (xi, eta, phi) is the element-centre one of
    // (xi, eta + phi dq/6, phi), exactly. Reference: that solve. Tolerance: tractions within
    // 1e-7 of the largest (both solved to 1e-10; the right-hand sides differ by round-off),
    // identical stick flags.
    let (mut s, normal) = normal_on(ELLIPSE, PAPER_N, STEEL);
    let dq = s.grid().dx;
    for (xi, eta, phi) in [(0.0, 0.0, 0.3), (0.0, -5e-4, 0.3), (3e-3, 1e-3, 1.0)] {
        let sixth =
            solve(&mut s, &normal, creep(xi, eta, phi), 0.3, SpinSlipPoint::SixthStep, 1e-10);
        let shifted = creep(xi, eta + phi * dq / 6.0, phi);
        let centre = solve(&mut s, &normal, shifted, 0.3, SpinSlipPoint::ElementCentre, 1e-10);
        assert_eq!(sixth.stick, centre.stick, "phi {phi}");
        let pmax = centre.max_tangential_traction();
        for e in 0..sixth.px.len() {
            let d = (sixth.px[e] - centre.px[e]).hypot(sixth.py[e] - centre.py[e]);
            assert!(d <= 1e-7 * pmax, "({xi}, {eta}, {phi}) element {e}: {d} vs {pmax}");
        }
    }
}

#[test]
fn small_spin_shift_of_fy_is_kalkers_c22_times_phi_dq_over_six() {
    // Hand check of the extra term in the linear (all-stick) regime: by the identity above it
    // adds the lateral creepage phi dq/6, so it changes Fy by -G c^2 C22 phi dq/6 with
    // Kalker's C22 = 3.67 (nu = 0.25, a/b = 1; his linear theory, no grid). Tolerance 8 %:
    // the discrete C22 of this 21 x 21 grid (dx = 0.13 c) is 3.886, 5.9 % above Kalker's (the
    // first-order error of the transport difference; 3.699 on 168 x 168, `kalker_c23_study`).
    let m = KALKER_MATERIAL;
    let (mut s, normal) = normal_on(CIRCLE, PAPER_N, m);
    let hz = Hertz::solve(CIRCLE.a1, CIRCLE.b1, CIRCLE.load, m.combined_modulus()).unwrap();
    let c = (hz.a * hz.b).sqrt();
    let dq = s.grid().dx;
    let phi = 1e-7 / c;
    let cr = creep(0.0, 0.0, phi);
    let sixth = solve(&mut s, &normal, cr, 0.3, SpinSlipPoint::SixthStep, 1e-10);
    let centre = solve(&mut s, &normal, cr, 0.3, SpinSlipPoint::ElementCentre, 1e-10);
    assert!(sixth.stick.iter().zip(&normal.pressure).all(|(st, p)| *st || *p <= 0.0));
    let by_hand = -m.shear_modulus * c * c * C22_025 * phi * dq / 6.0;
    let dfy = sixth.fy() - centre.fy();
    println!("dFy {dfy:e} N, by hand {by_hand:e} N, ratio {:.4}", dfy / by_hand);
    assert!((dfy / by_hand - 1.0).abs() <= 0.08, "{dfy} vs {by_hand}");
}

#[test]
fn large_spin_approaches_full_slip_along_the_rigid_slip() {
    // Reference: the full-slip limit, computed by hand from the pressure. As phi grows the
    // elastic part of the slip (bounded by the tractions, |p_t| <= f p3) becomes negligible
    // against the rigid slip, so p_t -> -f p3 W / |W| in every element, with W the adopted
    // rigid slip (spin pole at x = -dq/6, y = 0). Tolerances: |F| <= f N (1 + 1e-9) (Coulomb),
    // Fx, Fy within 1e-3 f N and Mz within 1e-3 f N c of the hand sums at phi = 1e4 / m (the
    // elastic slip is about 1e-4 of the rigid slip away from the pole).
    let f = 0.3;
    for patch in [CIRCLE, ELLIPSE] {
        let (mut s, normal) = normal_on(patch, PAPER_N, STEEL);
        let g = *s.grid();
        let hz = Hertz::solve(patch.a1, patch.b1, patch.load, STEEL.combined_modulus()).unwrap();
        let c = (hz.a * hz.b).sqrt();
        let cr = creep(0.0, 0.0, 1e4);
        let t = solve(&mut s, &normal, cr, f, SpinSlipPoint::SixthStep, 1e-9);
        let (w1, w2) = steady_slip::rigid_slip(&g, &cr, g.dx, SpinSlipPoint::SixthStep);
        let (mut hx, mut hy, mut hm) = (0.0, 0.0, 0.0);
        for j in 0..g.ny {
            for i in 0..g.nx {
                let e = j * g.nx + i;
                let w = w1[e].hypot(w2[e]);
                let (p1, p2) =
                    (-f * normal.pressure[e] * w1[e] / w, -f * normal.pressure[e] * w2[e] / w);
                hx += p1;
                hy += p2;
                hm += g.x(i) * p2 - g.y(j) * p1;
            }
        }
        let a0 = g.element_area();
        let fnrm = f * patch.load;
        let (hx, hy, hm) = (hx * a0 / fnrm, hy * a0 / fnrm, hm * a0 / (fnrm * c));
        let (fx, fy, mz) = (t.fx() / fnrm, t.fy() / fnrm, t.mz() / (fnrm * c));
        println!("{}: F/fN ({fx:.5}, {fy:.5}) by hand ({hx:.5}, {hy:.5}); Mz/(fNc) {mz:.5} by hand {hm:.5}", patch.name);
        assert!(fx.hypot(fy) <= 1.0 + 1e-9);
        assert!((fx - hx).abs() <= 1e-3 && (fy - hy).abs() <= 1e-3, "{}", patch.name);
        assert!((mz - hm).abs() <= 1e-3, "{}", patch.name);
    }
}

#[test]
fn small_spin_converges_to_kalkers_c23() {
    // Reference: Kalker's C23 = 1.47 (nu = 0.25, a/b = 1, his linear theory, no grid), at
    // creepages so small that the contact sticks, on the circle over the paper's extent with
    // 21, 42 and 84 elements a side. In this all-stick limit the dq/6 term is a first-order
    // error of its own (+C22 dq / (6 c), `kalker_c23_study`: 1.558, 1.511, 1.482, 1.481 on
    // 21 to 168 a side, the element-centre spin 1.474, 1.470, 1.462, 1.471), so the check is
    // convergence: the error shrinks with each halving of the element, and on 84 x 84 (dx =
    // 0.032 c) C23 is within 1.5 % of Kalker's.
    let mut errs = Vec::new();
    for n in [21, 42, 84] {
        let (_, c23, h) = linear_coefficients(n, SpinSlipPoint::SixthStep);
        println!("{n} x {n} (dx/c {h:.4}): C23 {c23:.4} (Kalker {C23_025})");
        errs.push((c23 - C23_025).abs() / C23_025);
    }
    assert!(errs[1] < errs[0] && errs[2] < errs[1], "not converging: {errs:?}");
    assert!(errs[2] <= 0.015, "{errs:?}");
}

#[test]
fn three_point_transport_gives_kalkers_c22_and_c23_on_the_paper_grid() {
    // Reference: Kalker's C22 = 3.67 and C23 = 1.47 (nu = 0.25, a/b = 1; his linear theory, no
    // grid), all stick, circle on the paper's 21 x 21 grid (dx = 0.13 c). The three-point
    // difference is dx du/dx at the element centre to second order, where the two-point one is
    // that half an element ahead: its C22 error is the two-point's first-order error removed
    // (`kalker_c23_study`: C22 3.706, C23 1.467 against 3.886 and 1.474 with two points; 3.672,
    // 1.468 on 42 x 42). Tolerances: C22 and C23 within 1.5 % (measured 1.0 % and 0.2 %), and
    // the C22 error at most a third of the two-point scheme's (measured 5.9 %).
    let (c22, c23, _) = linear_coefficients(PAPER_N, SpinSlipPoint::ThreePoint);
    let (c22_two, _, _) = linear_coefficients(PAPER_N, SpinSlipPoint::ElementCentre);
    let (e22, e23) = ((c22 / C22_025 - 1.0).abs(), (c23 / C23_025 - 1.0).abs());
    let e22_two = (c22_two / C22_025 - 1.0).abs();
    println!("three-point C22 {c22:.4}, C23 {c23:.4}; two-point C22 {c22_two:.4}");
    assert!(e22 <= 0.015 && e23 <= 0.015, "C22 {c22}, C23 {c23}");
    assert!(e22 <= e22_two / 3.0, "{e22} vs {e22_two}");
}

#[test]
fn three_point_transport_is_refused_in_transient_rolling() {
    // The three-point difference needs the displacements of two earlier steps, which the
    // transient march does not keep: the option is refused with a typed error, not ignored.
    let (mut s, normal) = normal_on(CIRCLE, PAPER_N, STEEL);
    let opts = TangentialOptions { spin_slip: SpinSlipPoint::ThreePoint, ..Default::default() };
    let rolling =
        Rolling { speed: 30.0, mode: RollingMode::Transient { steps: 3, step_length: 0.4e-3 } };
    let r =
        s.solve_tangential(&normal, &creep(0.0, 0.0, 0.3), &friction(0.3), &rolling, None, &opts);
    assert!(matches!(r, Err(ContactError::BadInput(_))), "{r:?}");
}

#[test]
#[ignore = "error of the paper's grid over patch sizes (minutes in release)"]
fn spin_lattice_study() {
    // On 21 x 21 elements the error mixes the discretisation's first-order term with the
    // lattice (where the patch edge falls between element centres). Sweeping the load over
    // 60-80 kN moves the edge through about one element, so the spread of the 21 x 21 error
    // over the sweep shows the lattice part and its mean the systematic part. Reference per
    // load: Richardson extrapolation 2 F(168) - F(84) (first order).
    let points = study_points();
    let cases = [(0.0, 0.02), (0.0, 0.3), (0.0, 1.0), (1e-3, 1.0)];
    println!("patch,load,eta,phi,point,fy21,fy84,fy168,mz21,mz84,mz168");
    for base in [CIRCLE, ELLIPSE] {
        for k in 0..9 {
            let patch = Patch { load: 60e3 + 2.5e3 * k as f64, ..base };
            let mut rows = vec![vec![[0.0; 6]; points.len()]; cases.len()];
            for (slot, n) in [21, 84, 168].into_iter().enumerate() {
                let (mut s, normal) = normal_on(patch, n, STEEL);
                let hz =
                    Hertz::solve(patch.a1, patch.b1, patch.load, STEEL.combined_modulus()).unwrap();
                let c = (hz.a * hz.b).sqrt();
                for (ci, &(eta, phi)) in cases.iter().enumerate() {
                    for (pi, &point) in points.iter().enumerate() {
                        let t = solve(&mut s, &normal, creep(0.0, eta, phi), 0.3, point, 1e-9);
                        let fnrm = 0.3 * patch.load;
                        rows[ci][pi][slot] = t.fy() / fnrm;
                        rows[ci][pi][3 + slot] = t.mz() / (fnrm * c);
                    }
                }
            }
            for (ci, &(eta, phi)) in cases.iter().enumerate() {
                for (pi, point) in points.iter().enumerate() {
                    let r = rows[ci][pi];
                    println!(
                        "{},{},{eta:e},{phi},{point:?},{:.7},{:.7},{:.7},{:.7},{:.7},{:.7}",
                        patch.name, patch.load, r[0], r[1], r[2], r[3], r[4], r[5]
                    );
                }
            }
        }
    }
}

/// Converged solutions of the study's cases (f = 0.3): (patch, xi, eta, phi, [Fx, Fy] / f N,
/// tolerance of the 21 x 21 solution in f N). Reproduced by
/// `STUDY_NS=21,42,84,168,336 cargo test --release --lib spin_discretisation_study -- --ignored
/// --nocapture` (2026-12-18): each value is the Richardson extrapolation 2 F(336) - F(168)
/// (first order, the order the study measures), averaged over the three spin points, whose
/// extrapolations agree within 2.1e-5 f N; the element is 0.05 mm on 336 x 336.
/// Tolerances: 0.5 % f N where the adopted discretisation meets it; 1.5 % f N in the five
/// cases where it does not (pure spin 0.3 and 1 on both patches, (0, -5e-4, 0.3) on the
/// ellipse; its 21 x 21 Fy error there is 0.9-1.3 % f N, the element-centre one 0.9-3.0 %)
/// and in the ellipse's combined case (its Fx error 0.53 %); see
/// `docs/physics/spin-discretisation.md`.
#[rustfmt::skip]
pub(super) const CONVERGED: [(Patch, f64, f64, f64, [f64; 2], f64); 16] = [
    (CIRCLE, 0.0, -5e-4, 0.3, [0.0, -0.13408], 0.005),
    (CIRCLE, 0.0, 0.0, 0.02, [0.0, -0.02490], 0.005),
    (CIRCLE, 0.0, 0.0, 0.1, [0.0, -0.12360], 0.005),
    (CIRCLE, 0.0, 0.0, 0.3, [0.0, -0.35326], 0.015),
    (CIRCLE, 0.0, 0.0, 1.0, [0.0, -0.55784], 0.015),
    (CIRCLE, 0.0, 0.0, 3.0, [0.0, -0.28791], 0.005),
    (CIRCLE, 0.0, 1e-3, 1.0, [0.0, -0.67683], 0.005),
    (CIRCLE, 3e-3, 1e-3, 1.0, [-0.51452, -0.59047], 0.005),
    (ELLIPSE, 0.0, -5e-4, 0.3, [0.0, -0.13635], 0.015),
    (ELLIPSE, 0.0, 0.0, 0.02, [0.0, -0.02418], 0.005),
    (ELLIPSE, 0.0, 0.0, 0.1, [0.0, -0.12031], 0.005),
    (ELLIPSE, 0.0, 0.0, 0.3, [0.0, -0.35088], 0.015),
    (ELLIPSE, 0.0, 0.0, 1.0, [0.0, -0.63269], 0.015),
    (ELLIPSE, 0.0, 0.0, 3.0, [0.0, -0.34183], 0.005),
    (ELLIPSE, 0.0, 1e-3, 1.0, [0.0, -0.74252], 0.005),
    (ELLIPSE, 3e-3, 1e-3, 1.0, [-0.56051, -0.62271], 0.015),
];

#[test]
fn spin_cases_on_the_paper_grid_are_near_the_converged_solution() {
    // Reference: `CONVERGED` (fine-grid extrapolation, independent of the 21 x 21 grid).
    // Tolerances: per case (above) on Fx and Fy; over the 16 cases the RMS Fy error at most
    // 0.8 % f N (measured 0.67 %) and at most half that of the element-centre discretisation
    // (measured 1.95 %), the reason for the adoption.
    let (mut circle, circle_normal) = normal_on(CIRCLE, PAPER_N, STEEL);
    let (mut ellipse, ellipse_normal) = normal_on(ELLIPSE, PAPER_N, STEEL);
    let (mut sq_new, mut sq_old) = (0.0, 0.0);
    for (patch, xi, eta, phi, reference, tol) in CONVERGED {
        let (s, normal) = if patch.name == "circle" {
            (&mut circle, &circle_normal)
        } else {
            (&mut ellipse, &ellipse_normal)
        };
        let fnrm = 0.3 * patch.load;
        let mut err = |point| {
            let t = solve(s, normal, creep(xi, eta, phi), 0.3, point, 1e-9);
            [t.fx() / fnrm - reference[0], t.fy() / fnrm - reference[1]]
        };
        let new = err(SpinSlipPoint::SixthStep);
        let old = err(SpinSlipPoint::ElementCentre);
        let three = err(SpinSlipPoint::ThreePoint);
        println!(
            "{} ({xi}, {eta}, {phi}): error / fN adopted ({:+.4}, {:+.4}), element centre ({:+.4}, {:+.4}), three-point ({:+.4}, {:+.4})",
            patch.name, new[0], new[1], old[0], old[1], three[0], three[1]
        );
        assert!(new[0].abs() <= tol && new[1].abs() <= tol, "{} ({xi}, {eta}, {phi})", patch.name);
        if phi >= 1.0 {
            // Nearly full slip: the three-point transport's error is within 0.6 % f N (measured
            // at most 0.56 %, the adopted dq/6 up to 1.21 %).
            let ok = three[0].abs() <= 0.006 && three[1].abs() <= 0.006;
            assert!(ok, "three-point {} ({xi}, {eta}, {phi}): {three:?}", patch.name);
        }
        sq_new += new[1] * new[1];
        sq_old += old[1] * old[1];
    }
    let (rms_new, rms_old) =
        ((sq_new / CONVERGED.len() as f64).sqrt(), (sq_old / CONVERGED.len() as f64).sqrt());
    println!("RMS Fy error / fN: adopted {rms_new:.4}, element centre {rms_old:.4}");
    assert!(rms_new <= 0.008 && rms_new <= 0.5 * rms_old, "{rms_new} vs {rms_old}");
}
