//! Physics checks of the contact solver against independent references. Grids are modest so
//! the suite stays fast at the test profile's opt-level 1.

use super::*;

const STEEL: Material = Material { shear_modulus: 8.0769e10, poisson: 0.3 };

/// Solve the normal problem for gap a1 x^2 + b1 y^2 on an odd n x n grid of `scale` times the
/// Hertz semi-axes.
fn hertz_case(
    a1: f64,
    b1: f64,
    load: f64,
    m: Material,
    n: usize,
    scale: f64,
) -> (ContactSolver, NormalSolution, Hertz) {
    let hz = Hertz::solve(a1, b1, load, m.combined_modulus()).unwrap();
    let grid =
        Grid { nx: n, ny: n, dx: 2.0 * scale * hz.a / n as f64, dy: 2.0 * scale * hz.b / n as f64 };
    let mut s = ContactSolver::new(grid, m).unwrap();
    let h = grid.quadratic_gap(a1, b1);
    let sol = s.solve_normal(&h, None, load, None, &NormalOptions::default()).unwrap();
    (s, sol, hz)
}

/// Semi-axis from a least-squares fit of p^2 = p0^2 (1 - t^2 / c^2) along the central row or
/// column (t = x or y) of the computed pressure: c^2 = -intercept / slope.
fn fitted_semi_axis(sol: &NormalSolution, along_x: bool) -> f64 {
    let g = &sol.grid;
    let pts: Vec<(f64, f64)> = if along_x {
        let j = g.ny / 2;
        (0..g.nx).map(|i| (g.x(i).powi(2), sol.pressure[j * g.nx + i].powi(2))).collect()
    } else {
        let i = g.nx / 2;
        (0..g.ny).map(|j| (g.y(j).powi(2), sol.pressure[j * g.nx + i].powi(2))).collect()
    };
    let pts: Vec<_> = pts.into_iter().filter(|p| p.1 > 0.0).collect();
    let n = pts.len() as f64;
    let (sx, sy) = pts.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
    let (mx, my) = (sx / n, sy / n);
    let (sxy, sxx) = pts
        .iter()
        .fold((0.0, 0.0), |a, p| (a.0 + (p.0 - mx) * (p.1 - my), a.1 + (p.0 - mx).powi(2)));
    let slope = sxy / sxx;
    let icpt = my - slope * mx;
    (-icpt / slope).sqrt()
}

/// Relative errors (p0, a, b, area, approach) of a numerical solution against Hertz.
fn hertz_errors(sol: &NormalSolution, hz: &Hertz) -> [f64; 5] {
    let rel = |x: f64, r: f64| (x - r).abs() / r;
    [
        rel(sol.max_pressure(), hz.p0),
        rel(fitted_semi_axis(sol, true), hz.a),
        rel(fitted_semi_axis(sol, false), hz.b),
        rel(sol.contact_area(), hz.area()),
        rel(sol.approach, hz.approach),
    ]
}

/// Solve on 21 x 21 and 61 x 61 grids; every quantity within 2 % of Hertz on 61 x 61, and the
/// smooth measures (p0, approach) closer on 61 x 61 than on 21 x 21 (the element count of the
/// area is a lattice count, noisy and not monotone). Returns the fine solution.
fn check_hertz_convergence(a1: f64, b1: f64, m: Material, label: &str) -> NormalSolution {
    let coarse = hertz_case(a1, b1, 70e3, m, 21, 1.2);
    let fine = hertz_case(a1, b1, 70e3, m, 61, 1.2);
    let ec = hertz_errors(&coarse.1, &coarse.2);
    let ef = hertz_errors(&fine.1, &fine.2);
    println!(
        "{label} Hertz rel. errors (p0, a, b, area, approach): 21x21 {ec:.4?}, 61x61 {ef:.4?}"
    );
    assert!(ef.iter().all(|e| *e < 0.02), "61x61 errors {ef:?}");
    let worst = |e: &[f64; 5]| e[0].max(e[4]);
    assert!(worst(&ef) < worst(&ec), "no convergence: {ec:?} -> {ef:?}");
    fine.1
}

#[test]
fn normal_circular_hertz_converges_with_refinement() {
    // Reference: Hertz (analytic), tolerances in check_hertz_convergence.
    let a1 = 1.0 / (2.0 * 0.46);
    let fine = check_hertz_convergence(a1, a1, STEEL, "circular");
    // Load balance: A0 sum p = P to round-off (1e-9).
    let total: f64 = fine.pressure.iter().sum::<f64>() * fine.grid.element_area();
    assert!((total - 70e3).abs() < 1e-9 * 70e3);
}

#[test]
fn normal_elliptic_hertz_published_case() {
    // The published Hertz case (R460 wheel on R300 crown, 70 kN, E = 210 GPa, nu = 0.3): its
    // figures are checked in hertz.rs (`published_hertz_case_r460_on_r300`); here the solver
    // must approach them (tolerances in check_hertz_convergence).
    let m = Material { shear_modulus: 210e9 / 2.6, poisson: 0.3 };
    check_hertz_convergence(1.0 / 0.92, 1.0 / 0.6, m, "elliptic");
}

/// Kalker's creepage coefficients from Table E.3 of Kalker, "Three-dimensional elastic bodies
/// in rolling contact" (1990), nu = 0.25, a/b = 1.
const C11_025: f64 = 4.12;
const C22_025: f64 = 3.67;
const C23_025: f64 = 1.47;

fn rolling_steady() -> Rolling {
    Rolling { speed: 30.0, mode: RollingMode::Steady }
}

#[test]
fn linear_theory_gives_kalkers_coefficients() {
    // Reference: Kalker's C11, C22, C23 (Table E.3, nu = 0.25, a/b = 1, values above) with
    // Fx = -G c^2 C11 xi, Fy = -G c^2 (C22 eta + c C23 phi), c = sqrt(a b), at creepages so small
    // that the contact sticks. Tolerance 3 % on a 41 x 41 grid (steady-state discretisation
    // error is O(dx)).
    let m = Material { shear_modulus: 8.0e10, poisson: 0.25 };
    let a1 = 1.0 / (2.0 * 0.46);
    let (mut s, normal, hz) = hertz_case(a1, a1, 20e3, m, 41, 1.1);
    let c = (hz.a * hz.b).sqrt();
    let tiny = 1e-7;
    let mut solve = |cr: Creepage| {
        let opts = TangentialOptions::default();
        s.solve_tangential(&normal, &cr, &friction(0.3), &rolling_steady(), None, &opts).unwrap()
    };
    let g = m.shear_modulus;
    let c11 = -solve(creep(tiny, 0.0, 0.0)).fx() / (g * c * c * tiny);
    let c22 = -solve(creep(0.0, tiny, 0.0)).fy() / (g * c * c * tiny);
    let phi = tiny / c;
    let t = solve(creep(0.0, 0.0, phi));
    let c23 = -t.fy() / (g * c.powi(3) * phi);
    println!("C11 {c11:.4} C22 {c22:.4} C23 {c23:.4} sweeps {}", t.sweeps);
    assert!((c11 - C11_025).abs() < 0.03 * C11_025, "C11 {c11}");
    assert!((c22 - C22_025).abs() < 0.03 * C22_025, "C22 {c22}");
    assert!((c23 - C23_025).abs() < 0.03 * C23_025, "C23 {c23}");
}

fn friction(f: f64) -> Friction {
    Friction { static_coefficient: f, kinetic: f }
}

fn creep(xi: f64, eta: f64, phi: f64) -> Creepage {
    Creepage { longitudinal: xi, lateral: eta, spin: phi }
}

#[test]
fn force_grows_monotonically_and_saturates_at_f_p() {
    // Reference: Coulomb's law, |F| <= f P with equality in full slip. Tolerances: monotone
    // growth (each |Fx| larger than the previous), |Fx| <= f P (1 + 1e-9) always, and
    // |F| >= 0.999 f P at creepage 0.05 (full slip).
    let a1 = 1.0 / (2.0 * 0.46);
    let (mut s, normal, _) = hertz_case(a1, 1.0 / 0.6, 70e3, STEEL, 21, 1.1);
    let fp = 0.3 * 70e3;
    let mut last = 0.0;
    let mut warm: Option<TangentialSolution> = None;
    for &xi in &[1e-5, 1e-4, 3e-4, 1e-3, 2e-3, 4e-3, 8e-3, 0.05] {
        let t = s
            .solve_tangential(
                &normal,
                &creep(xi, 0.0, 0.0),
                &friction(0.3),
                &rolling_steady(),
                warm.as_ref(),
                &TangentialOptions::default(),
            )
            .unwrap();
        let fx = t.fx();
        println!("xi {xi:e}: Fx/fP = {:.5}, sweeps {}", fx / fp, t.sweeps);
        assert!(fx < 0.0, "Kalker's sign: positive creepage, negative Fx");
        assert!(fx.abs() > last, "not monotone at xi = {xi}");
        assert!(fx.abs() <= fp * (1.0 + 1e-9));
        last = fx.abs();
        warm = Some(t);
    }
    assert!(last >= 0.999 * fp, "no saturation: {last} vs {fp}");
    // Combined creepage: the resultant saturates too.
    let t = s
        .solve_tangential(
            &normal,
            &creep(0.03, -0.04, 0.0),
            &friction(0.3),
            &rolling_steady(),
            None,
            &TangentialOptions::default(),
        )
        .unwrap();
    let f = t.fx().hypot(t.fy());
    assert!(f >= 0.999 * fp && f <= fp * (1.0 + 1e-9), "{f} vs {fp}");
}

#[test]
fn carter_law_on_the_centre_line_of_a_long_narrow_contact() {
    // Reference: Carter's 2D law T/(fN) = -(2k - k^2), k = xi R / (f a) (reference README),
    // applied to the centre line (y = 0) of an elliptic contact with b/a = 27, where the
    // contact is locally two-dimensional: N and T per unit length summed over the line, a from
    // the line load with the 2D Hertz relation a^2 = 4 N R / (pi E*), R = 1/(2 a1).
    // Tolerance: 2 % of Carter's value (the 3D patch is only approximately plane strain;
    // measured 0.4-0.5 % on 41 x 21 elements).
    let m = STEEL;
    let (a1, b1) = (20.0, 0.1);
    let load = 20e3;
    let hz = Hertz::solve(a1, b1, load, m.combined_modulus()).unwrap();
    let (nx, ny) = (41, 21);
    let scale = 1.1;
    let grid =
        Grid { nx, ny, dx: 2.0 * scale * hz.a / nx as f64, dy: 2.0 * scale * hz.b / ny as f64 };
    let mut s = ContactSolver::new(grid, m).unwrap();
    let normal = s
        .solve_normal(&grid.quadratic_gap(a1, b1), None, load, None, &NormalOptions::default())
        .unwrap();
    let j = ny / 2;
    let row = |f: &[f64]| f[j * nx..(j + 1) * nx].iter().sum::<f64>() * grid.dx;
    let n_line = row(&normal.pressure);
    let r = 1.0 / (2.0 * a1);
    let a2d = (4.0 * n_line * r / (std::f64::consts::PI * m.combined_modulus())).sqrt();
    let f = 0.3;
    assert!(hz.b / hz.a > 20.0);
    for &k in &[0.2, 0.5, 0.8] {
        let xi = k * f * a2d / r;
        let t = s
            .solve_tangential(
                &normal,
                &creep(xi, 0.0, 0.0),
                &friction(f),
                &rolling_steady(),
                None,
                &TangentialOptions::default(),
            )
            .unwrap();
        let ratio = row(&t.px) / (f * n_line);
        let carter = -(2.0 * k - k * k);
        println!("Carter k {k}: T/fN = {ratio:.4}, Carter {carter:.4}");
        assert!((ratio - carter).abs() < 0.02 * carter.abs(), "k {k}: {ratio} vs {carter}");
    }
}

fn steady_case(n: usize, c: &Creepage) -> TangentialSolution {
    let (mut s, normal, _) = hertz_case(1.0 / 0.92, 1.0 / 0.6, 70e3, STEEL, n, 1.1);
    s.solve_tangential(
        &normal,
        c,
        &friction(0.3),
        &rolling_steady(),
        None,
        &TangentialOptions::default(),
    )
    .unwrap()
}

#[test]
fn frictional_power_balances() {
    // (a) Eq. 10 summed: frictional power = sum |p_t| |slip velocity| A0, i.e. traction opposite
    // to slip in every slipping element (Coulomb); tolerance 1e-9 relative.
    // (b) Conservation: in the continuum the frictional power equals the rigid-slip power
    // -(Fx xi + Fy eta + Mz phi) V (the elastic term int p . du/dx vanishes for the symmetric
    // half-space kernel). The discrete transport derivative adds an O(dx) numerical term, so the
    // check is a convergence study: the mismatch must shrink from 21 x 21 to 41 x 41.
    let c = creep(1e-3, -5e-4, 0.3);
    let mut mismatch = Vec::new();
    for n in [21, 41] {
        let t = steady_case(n, &c);
        let a0 = t.grid.element_area();
        let pw = t.frictional_power();
        let v = t.slip_speed();
        let alt: f64 = (0..t.px.len()).map(|e| t.px[e].hypot(t.py[e]) * v[e] * a0).sum();
        assert!((pw - alt).abs() < 1e-9 * pw, "{pw} vs {alt}");
        let global = -(t.fx() * c.longitudinal + t.fy() * c.lateral + t.mz() * c.spin) * t.speed;
        println!("{n}x{n}: frictional power {pw:.3} W, rigid-slip power {global:.3} W");
        mismatch.push((global - pw).abs() / global);
    }
    println!("relative mismatch 21x21 {:.4}, 41x41 {:.4}", mismatch[0], mismatch[1]);
    assert!(mismatch[1] < mismatch[0]);
}

#[test]
fn transient_rolling_from_rest_converges_to_steady_state() {
    // Transient rolling with step length dx from zero traction must approach the steady
    // solution of the same discretisation. Tolerances: after 168 steps (8 patch lengths)
    // Fx, Fy and Mz within 1e-5 relative; the error after 168 steps below that after 42.
    let (mut s, normal, _) = hertz_case(1.0 / 0.92, 1.0 / 0.6, 70e3, STEEL, 21, 1.1);
    let c = creep(1e-3, -5e-4, 0.3);
    let opts = TangentialOptions { tolerance: 1e-10, ..Default::default() };
    let st =
        s.solve_tangential(&normal, &c, &friction(0.3), &rolling_steady(), None, &opts).unwrap();
    let mut errs = Vec::new();
    for steps in [42, 168] {
        let mode = RollingMode::Transient { steps, step_length: st.grid.dx };
        let tr = s
            .solve_tangential(
                &normal,
                &c,
                &friction(0.3),
                &Rolling { speed: 30.0, mode },
                None,
                &opts,
            )
            .unwrap();
        let e = [
            (tr.fx() - st.fx()) / st.fx(),
            (tr.fy() - st.fy()) / st.fy(),
            (tr.mz() - st.mz()) / st.mz(),
        ];
        let e = e.iter().map(|v| v.abs()).fold(0.0, f64::max);
        println!("transient {steps} steps: worst relative force/moment difference {e:.2e}");
        errs.push(e);
    }
    assert!(errs[1] < 1e-5 && errs[1] < errs[0], "{errs:?}");
}

#[test]
fn rail_wear_depth_enters_the_gap_as_in_eq_5() {
    // Eq. 5: the gap is h + w - h_min. A wear depth w = c x^2 + w0 on the gap a1 x^2 + b1 y^2
    // must give the solution of the gap (a1 + c) x^2 + b1 y^2 (to solver tolerance, 1e-6 on
    // p and q), and the approach of the larger curvature must be that of Hertz within 2 % on 41.
    let (a1, b1, c) = (1.0 / 0.92, 1.0 / 0.6, 0.5);
    let (mut s, _, _) = hertz_case(a1, b1, 70e3, STEEL, 41, 1.2);
    let g = *s.grid();
    let h = g.quadratic_gap(a1, b1);
    let w: Vec<f64> = (0..g.len()).map(|k| c * g.x(k % g.nx).powi(2) + 3e-6).collect();
    let opts = NormalOptions::default();
    let worn = s.solve_normal(&h, Some(&w), 70e3, None, &opts).unwrap();
    let direct = s.solve_normal(&g.quadratic_gap(a1 + c, b1), None, 70e3, None, &opts).unwrap();
    let pmax = direct.max_pressure();
    let dp =
        worn.pressure.iter().zip(&direct.pressure).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(dp < 1e-6 * pmax, "pressure differs by {dp}");
    assert!((worn.approach - direct.approach).abs() < 1e-6 * direct.approach);
    let hz = Hertz::solve(a1 + c, b1, 70e3, STEEL.combined_modulus()).unwrap();
    assert!((worn.approach - hz.approach).abs() < 0.02 * hz.approach);
}

#[test]
fn static_and_kinetic_friction_bounds_of_eq_7() {
    // Eq. 7: |p_t| <= f p3 in the stick area, |p_t| = f' p3 in the slip area (1e-9 relative),
    // with f = 0.4, f' = 0.3, at partial slip; and |F| <= f P.
    let (mut s, normal, _) = hertz_case(1.0 / 0.92, 1.0 / 0.6, 70e3, STEEL, 21, 1.1);
    let fr = Friction { static_coefficient: 0.4, kinetic: 0.3 };
    let opts = TangentialOptions::default();
    let t = s
        .solve_tangential(&normal, &creep(1.5e-3, 5e-4, 0.5), &fr, &rolling_steady(), None, &opts)
        .unwrap();
    let mut nslip = 0;
    for e in 0..t.px.len() {
        let p3 = normal.pressure[e];
        if p3 <= 0.0 {
            continue;
        }
        let pt = t.px[e].hypot(t.py[e]);
        if t.stick[e] {
            assert!(pt <= 0.4 * p3 * (1.0 + 1e-9), "stick element {e}: {pt} > f p3");
        } else {
            nslip += 1;
            assert!((pt - 0.3 * p3).abs() <= 1e-9 * p3, "slip element {e}: {pt} vs f' p3");
        }
    }
    assert!(nslip > 0 && t.stick_area() > 0.0, "expected partial slip");
    assert!(t.fx().hypot(t.fy()) <= 0.4 * 70e3);
}

/// Transient rolling: 20 steps of half an element.
fn twenty_half_steps(g: &Grid) -> Rolling {
    Rolling { speed: 30.0, mode: RollingMode::Transient { steps: 20, step_length: 0.5 * g.dx } }
}

#[test]
fn blocked_line_gauss_seidel_reproduces_the_sequential_iterates() {
    // Reference: the original sequential line Gauss-Seidel (one block of all rows, dense
    // column updates). Refreshing the slip by FFT at block starts gives the same iterates in
    // exact arithmetic, so the sweep counts must be equal and the tractions agree to round-off:
    // tolerance 1e-9 of the largest traction, stick flags identical. Steady partial slip with
    // spin, steady near saturation, and 20 transient steps.
    let (mut s, normal, _) = hertz_case(1.0 / 0.92, 1.0 / 0.6, 70e3, STEEL, 21, 1.1);
    let transient = twenty_half_steps(s.grid());
    let cases = [
        (creep(1e-3, -5e-4, 0.3), rolling_steady()),
        (creep(3e-3, 1e-3, 1.0), rolling_steady()),
        (creep(1e-3, -5e-4, 0.3), transient),
    ];
    for (c, roll) in cases {
        let solve = |s: &mut ContactSolver, row_block: usize| {
            let opts = TangentialOptions {
                row_block,
                method: TangentialMethod::LineGaussSeidel,
                ..Default::default()
            };
            s.solve_tangential(&normal, &c, &friction(0.3), &roll, None, &opts).unwrap()
        };
        let reference = solve(&mut s, 1000);
        let pmax =
            reference.px.iter().zip(&reference.py).map(|(a, b)| a.hypot(*b)).fold(0.0, f64::max);
        for block in [1, 3, 0] {
            let t = solve(&mut s, block);
            assert_eq!(t.sweeps, reference.sweeps, "block {block}, {c:?}");
            assert_eq!(t.stick, reference.stick, "block {block}, {c:?}");
            for e in 0..t.px.len() {
                let d = (t.px[e] - reference.px[e]).hypot(t.py[e] - reference.py[e]);
                assert!(d <= 1e-9 * pmax, "block {block}, element {e}: {d} vs {pmax}");
            }
        }
    }
}

#[test]
fn warm_start_from_the_solution_exits_after_one_sweep() {
    // A warm start that already satisfies the tolerance must be recognised at once: one sweep,
    // forces equal to the cold solution's within 1e-5 relative (the solver tolerance).
    let (mut s, normal, _) = hertz_case(1.0 / 0.92, 1.0 / 0.6, 70e3, STEEL, 21, 1.1);
    let c = creep(1e-3, -5e-4, 0.3);
    let opts = TangentialOptions::default();
    let cold =
        s.solve_tangential(&normal, &c, &friction(0.3), &rolling_steady(), None, &opts).unwrap();
    let warm = s
        .solve_tangential(&normal, &c, &friction(0.3), &rolling_steady(), Some(&cold), &opts)
        .unwrap();
    assert_eq!(warm.sweeps, 1, "cold took {} sweeps", cold.sweeps);
    for (a, b) in [(warm.fx(), cold.fx()), (warm.fy(), cold.fy()), (warm.mz(), cold.mz())] {
        assert!((a - b).abs() <= 1e-5 * b.abs(), "{a} vs {b}");
    }
}

#[test]
fn newton_agrees_with_line_gauss_seidel() {
    // Reference: the line Gauss-Seidel (the previous default solver, itself checked against
    // Kalker, Carter and Coulomb above). Both solve the same discrete problem; at tolerance
    // 1e-9 the tractions must agree within 1e-6 of the largest traction, Fx and Fy within 1e-6
    // of |F|, Mz within 1e-6 of |F| times the grid's half length, the stick flags be identical,
    // and the slip of slipping elements agree within 1e-5 of the largest slip. Cases: partial slip
    // with spin, near saturation, full slip, tiny creepage (all stick), f > f', and 20
    // transient steps, on 21 x 21 elements.
    let (mut s, normal, _) = hertz_case(1.0 / 0.92, 1.0 / 0.6, 70e3, STEEL, 21, 1.1);
    let transient = twenty_half_steps(s.grid());
    let kinetic = Friction { static_coefficient: 0.4, kinetic: 0.3 };
    let cases = [
        (creep(1e-3, -5e-4, 0.3), friction(0.3), rolling_steady()),
        (creep(3e-3, 1e-3, 1.0), friction(0.3), rolling_steady()),
        (creep(0.05, 0.0, 0.0), friction(0.3), rolling_steady()),
        (creep(1e-7, 0.0, 0.0), friction(0.3), rolling_steady()),
        (creep(1.5e-3, 5e-4, 0.5), kinetic, rolling_steady()),
        (creep(1e-3, -5e-4, 0.3), friction(0.3), transient),
    ];
    for (c, fr, roll) in cases {
        let solve = |s: &mut ContactSolver, method| {
            let opts = TangentialOptions { tolerance: 1e-9, method, ..Default::default() };
            s.solve_tangential(&normal, &c, &fr, &roll, None, &opts).unwrap()
        };
        let gs = solve(&mut s, TangentialMethod::LineGaussSeidel);
        let nw = solve(&mut s, TangentialMethod::Newton);
        println!(
            "{c:?}: Gauss-Seidel {} sweeps {} products, Newton {} iterations {} products",
            gs.sweeps, gs.products, nw.sweeps, nw.products
        );
        let pmax = gs.max_tangential_traction();
        let smax = gs.sx.iter().zip(&gs.sy).map(|(a, b)| a.hypot(*b)).fold(0.0, f64::max);
        assert_eq!(nw.stick, gs.stick, "{c:?}");
        for e in 0..gs.px.len() {
            let d = (nw.px[e] - gs.px[e]).hypot(nw.py[e] - gs.py[e]);
            assert!(d <= 1e-6 * pmax, "{c:?} element {e}: {d} vs {pmax}");
            let ds = (nw.sx[e] - gs.sx[e]).hypot(nw.sy[e] - gs.sy[e]);
            assert!(ds <= 1e-5 * smax.max(1e-30), "{c:?} slip at {e}: {ds} vs {smax}");
        }
        let f = gs.fx().hypot(gs.fy());
        for (a, b) in [(nw.fx(), gs.fx()), (nw.fy(), gs.fy())] {
            assert!((a - b).abs() <= 1e-6 * f, "{c:?}: {a} vs {b}");
        }
        // Mz relative to |F| times the grid's half length (Mz vanishes by symmetry at pure xi).
        let arm = 0.5 * gs.grid.nx as f64 * gs.grid.dx;
        assert!((nw.mz() - gs.mz()).abs() <= 1e-6 * f * arm, "{c:?}");
    }
}

#[test]
fn windowed_normal_iteration_finds_a_second_patch_outside_its_window() {
    // The normal products act on a window around the pressure's support; a warm start from a
    // one-patch solution must still find a second patch that only a larger load brings into
    // contact, far outside that window (the whole-grid confirmation at convergence).
    // Reference: the cold solve, whose window is the whole grid at the start; the solutions of
    // the same discrete problem agree to the solver tolerance (1e-6 of the peak pressure, 1e-6
    // of the approach).
    let grid = Grid { nx: 31, ny: 17, dx: 0.5e-3, dy: 0.5e-3 };
    let mut s = ContactSolver::new(grid, STEEL).unwrap();
    // Two bumps (radius 0.25 m) 8 mm apart in x, the right one 15 um higher (Hertz approach
    // of one bump: 9 um at 2 kN, so only the left bump touches; 26 um at 10 kN).
    let (c, xl, xr, d) = (2.0, -4.0e-3, 4.0e-3, 15.0e-6);
    let h: Vec<f64> = (0..grid.len())
        .map(|k| {
            let (x, y) = (grid.x(k % grid.nx), grid.y(k / grid.nx));
            (c * ((x - xl).powi(2) + y * y)).min(c * ((x - xr).powi(2) + y * y) + d)
        })
        .collect();
    let opts = NormalOptions::default();
    let right = |sol: &NormalSolution| {
        (0..grid.len()).filter(|&k| sol.pressure[k] > 0.0 && grid.x(k % grid.nx) > 0.0).count()
    };
    let small = s.solve_normal(&h, None, 2e3, None, &opts).unwrap();
    assert_eq!(right(&small), 0, "the small load must touch the left bump only");
    let cold = s.solve_normal(&h, None, 10e3, None, &opts).unwrap();
    assert!(right(&cold) > 0, "the large load must touch both bumps");
    let warm = s.solve_normal(&h, None, 10e3, Some(&small), &opts).unwrap();
    let pmax = cold.max_pressure();
    for (a, b) in warm.pressure.iter().zip(&cold.pressure) {
        assert!((a - b).abs() <= 1e-6 * pmax, "{a} vs {b}");
    }
    assert!((warm.approach - cold.approach).abs() <= 1e-6 * cold.approach);
}

#[test]
fn cached_line_inverses_leave_the_solution_bit_identical() {
    // Reference: a fresh solver (empty cache of the preconditioner's stick line inverses, new
    // Newton work space). A solver that has solved other cases before (its cache filled, its
    // work space used) must give the same tangential solution bit for bit (tolerance zero:
    // the cache and the kept work space change the cost only).
    let (mut used, normal, _) = hertz_case(1.0 / 0.92, 1.0 / 0.6, 70e3, STEEL, 21, 1.1);
    let opts = TangentialOptions::default();
    let (fr, roll) = (friction(0.3), rolling_steady());
    for c in [creep(3e-3, 1e-3, 1.0), creep(1e-3, 0.0, 0.0)] {
        used.solve_tangential(&normal, &c, &fr, &roll, None, &opts).unwrap();
    }
    let c = creep(1e-3, -5e-4, 0.3);
    let again = used.solve_tangential(&normal, &c, &fr, &roll, None, &opts).unwrap();
    let (mut fresh, normal2, _) = hertz_case(1.0 / 0.92, 1.0 / 0.6, 70e3, STEEL, 21, 1.1);
    assert_eq!(normal2, normal);
    let first = fresh.solve_tangential(&normal, &c, &fr, &roll, None, &opts).unwrap();
    assert_eq!(again, first);
}

#[test]
fn newton_stops_within_its_tolerance() {
    // Reference: the same problem solved to tolerance 1e-12 (the converged discrete
    // solution). At the default tolerance 1e-5 the Newton solution, cold and warm started (from
    // the solution of 1 % smaller creepages), must lie within the tolerance: largest traction
    // difference <= 1e-5 times the largest traction, identical stick flags. Cases: the
    // bench's three creepages on 21 x 21 elements over 1.1 times the Hertz ellipse.
    let (mut s, normal, _) = hertz_case(1.0 / 0.92, 1.0 / 0.6, 70e3, STEEL, 21, 1.1);
    let (fr, roll) = (friction(0.3), rolling_steady());
    let opts = TangentialOptions::default();
    let tight = TangentialOptions { tolerance: 1e-12, ..opts };
    for (xi, eta, phi) in [(1e-3, 0.0, 0.0), (1e-3, -5e-4, 0.3), (3e-3, 1e-3, 1.0)] {
        let c = creep(xi, eta, phi);
        let before = creep(xi / 1.01, eta / 1.01, phi / 1.01);
        let reference = s.solve_tangential(&normal, &c, &fr, &roll, None, &tight).unwrap();
        let prev = s.solve_tangential(&normal, &before, &fr, &roll, None, &opts).unwrap();
        let cold = s.solve_tangential(&normal, &c, &fr, &roll, None, &opts).unwrap();
        let warm = s.solve_tangential(&normal, &c, &fr, &roll, Some(&prev), &opts).unwrap();
        let pmax = reference.max_tangential_traction();
        for (label, sol) in [("cold", &cold), ("warm", &warm)] {
            assert_eq!(sol.stick, reference.stick, "{c:?} {label}");
            let d = (0..sol.px.len())
                .map(|e| (sol.px[e] - reference.px[e]).hypot(sol.py[e] - reference.py[e]))
                .fold(0.0, f64::max);
            println!(
                "{c:?} {label}: {} products, error {:.2e} of the largest traction",
                sol.products,
                d / pmax
            );
            assert!(d <= opts.tolerance * pmax, "{c:?} {label}: {d} vs {pmax}");
        }
    }
}

#[test]
fn hertz_like_cold_start_of_the_normal_problem_is_near_hertz() {
    // Reference: the analytic Hertz solution (elliptic integrals). The cold start of the normal
    // iteration, sized by one influence product from a trial patch of 30 % of the grid, must
    // carry the load exactly (1e-12 relative), and for these quadratic gaps come near the
    // Hertz contact: maximum pressure within 2 % of p0 and contact area (elements with
    // pressure) within 5 % of pi a b (discretisation and the fit; found 0.5 % and 1.4 %). Cases: the
    // bench's ellipse (a/b about 0.8) on 41 x 41 elements over 1.5 times the ellipse, and a
    // circle.
    for (a1, b1) in [(1.0 / 0.92, 1.0 / 0.6), (1.0, 1.0)] {
        let (mut s, _, hz) = hertz_case(a1, b1, 70e3, STEEL, 41, 1.5);
        let g = *s.grid();
        let h = g.quadratic_gap(a1, b1);
        let p = s.hertz_like_start(&h, 70e3).expect("a start");
        let load: f64 = p.iter().sum::<f64>() * g.element_area();
        assert!((load - 70e3).abs() <= 1e-12 * 70e3, "{load}");
        let pmax = p.iter().cloned().fold(0.0, f64::max);
        let area = p.iter().filter(|v| **v > 0.0).count() as f64 * g.element_area();
        println!(
            "a1 {a1:.3} b1 {b1:.3}: p max / p0 = {:.4}, area / (pi a b) = {:.4}",
            pmax / hz.p0,
            area / hz.area()
        );
        assert!((pmax / hz.p0 - 1.0).abs() <= 0.02, "{pmax} vs {}", hz.p0);
        assert!((area / hz.area() - 1.0).abs() <= 0.05, "{area} vs {}", hz.area());
    }
}

/// Regression (fresh-clone CI, 13 Dec 2026): a normal problem whose warm start is its solution
/// to round-off (a coupled run's sample on the tangent, where consecutive samples carry the
/// same load) must solve, not report a CG breakdown (t.At was -3e-48 at the first iteration).
/// The data file holds that sample's gap and warm pressure, shortest round-trip decimals. The
/// solution keeps the load (1e-12 relative) and stays the warm pressure within 1e-6 of its
/// maximum.
#[test]
fn a_warm_start_at_the_solution_is_not_a_breakdown() {
    #[derive(serde::Deserialize)]
    struct Case {
        nx: usize,
        ny: usize,
        dx: f64,
        dy: f64,
        load: f64,
        tolerance: f64,
        h: Vec<f64>,
        warm_pressure: Vec<f64>,
    }
    let c: Case =
        serde_json::from_str(include_str!("testdata/warm_start_at_the_solution.json")).unwrap();
    let grid = Grid { nx: c.nx, ny: c.ny, dx: c.dx, dy: c.dy };
    let mut s = ContactSolver::new(grid, STEEL).unwrap();
    let warm = NormalSolution {
        grid,
        pressure: c.warm_pressure.clone(),
        approach: 0.0,
        load: c.load,
        iterations: 0,
    };
    let opts = NormalOptions { tolerance: c.tolerance, max_iterations: 2000 };
    let wear = vec![0.0; grid.len()];
    let sol = s.solve_normal(&c.h, Some(&wear), c.load, Some(&warm), &opts).unwrap();
    let total: f64 = sol.pressure.iter().sum::<f64>() * grid.element_area();
    assert!((total - c.load).abs() < 1e-12 * c.load, "load {total} vs {}", c.load);
    let pmax = c.warm_pressure.iter().cloned().fold(0.0, f64::max);
    for (a, b) in sol.pressure.iter().zip(&c.warm_pressure) {
        assert!((a - b).abs() <= 1e-6 * pmax, "pressure moved from the warm start: {a} vs {b}");
    }
}
