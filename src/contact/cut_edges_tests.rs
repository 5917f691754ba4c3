//! Checks of the cut-edge discretisation (`cut_edges.rs`, `SpinSlipPoint::ThreePointCutEdges`).

use super::spin_tests::{
    normal_on, C22_025, C23_025, CIRCLE, CONVERGED, ELLIPSE, KALKER_MATERIAL, PAPER_N, STEEL,
};
use super::*;

const CUT: SpinSlipPoint = SpinSlipPoint::ThreePointCutEdges;

fn steady() -> Rolling {
    Rolling { speed: 30.0, mode: RollingMode::Steady }
}

fn solve_cut(
    s: &mut ContactSolver,
    normal: &NormalSolution,
    c: Creepage,
    point: SpinSlipPoint,
) -> TangentialSolution {
    let opts = TangentialOptions { tolerance: 1e-10, spin_slip: point, ..Default::default() };
    let f = Friction { static_coefficient: 0.3, kinetic: 0.3 };
    s.solve_tangential(normal, &c, &f, &steady(), None, &opts).unwrap()
}

fn creep(xi: f64, eta: f64, phi: f64) -> Creepage {
    Creepage { longitudinal: xi, lateral: eta, spin: phi }
}

#[test]
fn the_edge_of_a_sampled_hertz_pressure_is_its_semi_axis() {
    // Hand check: along a row the Hertz pressure is p0 sqrt(1 - x^2 / a^2 - y^2 / b^2), so p^2
    // is a quadratic in x and the quadratic through three samples has its zero at the row's
    // half length a sqrt(1 - y^2 / b^2) exactly. Tolerance 1e-9 of the element (round-off).
    let g = Grid { nx: 21, ny: 21, dx: 0.8e-3, dy: 0.8e-3 };
    let (a, b) = (6.36e-3, 4.78e-3);
    let p: Vec<f64> = (0..g.len())
        .map(|e| {
            let (x, y) = (g.x(e % g.nx), g.y(e / g.nx));
            (1.0 - (x / a).powi(2) - (y / b).powi(2)).max(0.0).sqrt() * 1e9
        })
        .collect();
    for j in [10, 12, 14] {
        let row: Vec<usize> = (0..g.nx).filter(|&i| p[j * g.nx + i] > 0.0).collect();
        let (lo, hi) = (row[0], *row.last().unwrap());
        let (te, le) = cut_edges::run_edges(&g, &p, j, lo, hi);
        let half = a * (1.0 - (g.y(j) / b).powi(2)).sqrt();
        assert!((le - half).abs() <= 1e-9 * g.dx, "row {j}: {le} vs {half}");
        assert!((te + half).abs() <= 1e-9 * g.dx, "row {j}: {te} vs {}", -half);
    }
}

#[test]
fn interior_cells_have_the_three_point_kernel() {
    // Reference: `steady_slip::three_point_kernel` of the grid's convolution kernels. Away from
    // the cut ends the dense operator must be that kernel (only the rows' first and last cells
    // and the leading cells' stencils differ). Tolerance 1e-12 of the largest entry.
    let (s, normal) = normal_on(ELLIPSE, PAPER_N, STEEL);
    let g = *s.grid();
    let k = |shift: f64| influence::Kernels::new(g.nx, g.ny, g.dx, g.dy, shift, &STEEL);
    let three = steady_slip::three_point_kernel(&k(0.0), &k(g.dx), &k(2.0 * g.dx));
    let (mm, diffs) = cut_edges::interior_check(&g, &STEEL, &normal.pressure, &three);
    assert!(diffs > 1000, "{diffs} interior pairs compared");
    let big = three.a11.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(mm <= 1e-12 * big, "{mm} vs {big}");
}

#[test]
fn cut_edges_meet_half_a_percent_on_the_paper_grid() {
    // Reference: `CONVERGED` (the fine-grid extrapolation of the study, independent of the
    // 21 x 21 grid). Tolerance 0.5 % f N on Fx and Fy in each of the 16 cases (measured at
    // most 0.47 %, Fy RMS 0.27 %; the adopted dq/6 1.33 %, 0.67 %).
    let (mut circle, circle_normal) = normal_on(CIRCLE, PAPER_N, STEEL);
    let (mut ellipse, ellipse_normal) = normal_on(ELLIPSE, PAPER_N, STEEL);
    let mut sq = 0.0;
    for (patch, xi, eta, phi, reference, _) in CONVERGED {
        let (s, normal) = if patch.name == "circle" {
            (&mut circle, &circle_normal)
        } else {
            (&mut ellipse, &ellipse_normal)
        };
        let fnrm = 0.3 * patch.load;
        let t = solve_cut(s, normal, creep(xi, eta, phi), CUT);
        let err = [t.fx() / fnrm - reference[0], t.fy() / fnrm - reference[1]];
        println!(
            "{} ({xi}, {eta}, {phi}): error / fN ({:+.4}, {:+.4})",
            patch.name, err[0], err[1]
        );
        assert!(
            err[0].abs() <= 0.005 && err[1].abs() <= 0.005,
            "{} ({xi}, {eta}, {phi})",
            patch.name
        );
        sq += err[1] * err[1];
    }
    println!("RMS Fy error / fN {:.4}", (sq / CONVERGED.len() as f64).sqrt());
}

#[test]
fn cut_edges_give_kalkers_c22_and_c23_on_the_paper_grid() {
    // Reference: Kalker's C22 = 3.67, C23 = 1.47 (nu = 0.25, a/b = 1; his linear theory, no
    // grid), all stick on the circle of the paper's 21 x 21 grid. Tolerance 1.5 % (measured
    // -1.2 % and -0.9 %; the adopted dq/6 +5.9 % and +6 %, the three-point +1.0 % and -0.2 %).
    let m = KALKER_MATERIAL;
    let (mut s, normal) = normal_on(CIRCLE, PAPER_N, m);
    let hz = Hertz::solve(CIRCLE.a1, CIRCLE.b1, CIRCLE.load, m.combined_modulus()).unwrap();
    let c = (hz.a * hz.b).sqrt();
    let (tiny, g) = (1e-7, m.shear_modulus);
    let t22 = solve_cut(&mut s, &normal, creep(0.0, tiny, 0.0), CUT);
    let t23 = solve_cut(&mut s, &normal, creep(0.0, 0.0, tiny / c), CUT);
    assert!(t22.stick.iter().zip(&normal.pressure).all(|(st, p)| *st || *p <= 0.0));
    let c22 = -t22.fy() / (g * c * c * tiny);
    let c23 = -t23.fy() / (g * c * c * tiny);
    println!("C22 {c22:.4}, C23 {c23:.4}");
    assert!((c22 / C22_025 - 1.0).abs() <= 0.015, "C22 {c22}");
    assert!((c23 / C23_025 - 1.0).abs() <= 0.015, "C23 {c23}");
}

#[test]
fn cut_edges_are_refused_in_transient_rolling_and_with_two_coefficients() {
    // Steady rolling only, one friction coefficient: typed errors, not silent fallbacks.
    let (mut s, normal) = normal_on(CIRCLE, PAPER_N, STEEL);
    let opts = TangentialOptions { spin_slip: CUT, ..Default::default() };
    let one = Friction { static_coefficient: 0.3, kinetic: 0.3 };
    let transient =
        Rolling { speed: 30.0, mode: RollingMode::Transient { steps: 3, step_length: 0.4e-3 } };
    let c = creep(0.0, 0.0, 0.3);
    let r = s.solve_tangential(&normal, &c, &one, &transient, None, &opts);
    assert!(matches!(r, Err(ContactError::BadInput(_))), "{r:?}");
    let two = Friction { static_coefficient: 0.35, kinetic: 0.3 };
    let r = s.solve_tangential(&normal, &c, &two, &steady(), None, &opts);
    assert!(matches!(r, Err(ContactError::BadInput(_))), "{r:?}");
}

#[test]
fn the_cut_normal_problem_keeps_the_load_and_recovers_the_gap() {
    // References: the load P (the cut cells' forces must sum to it, round-off), the gap
    // a1 x^2 + b1 y^2 the normal problem was solved with (the gap recovered from the discrete
    // solution must equal it up to a constant, at the contact centres and, interpolated, at
    // the cut cells' collocation points: exact for a quadratic gap, to the normal solution's
    // tolerance), and the Hertz half lengths a (1 - y^2 / b^2)^(1/2) of the rows (no grid).
    let (s, normal) = normal_on(ELLIPSE, PAPER_N, STEEL);
    let g = *s.grid();
    let cn = cut_edges_normal::solve(&g, &STEEL, &normal).unwrap();
    let total: f64 = cn.load.iter().sum::<f64>() * g.element_area();
    assert!((total / ELLIPSE.load - 1.0).abs() <= 1e-9, "{total}");
    assert!(cn.pressure.iter().all(|p| *p >= 0.0), "a cut cell in tension");
    let h = cut_edges_normal::recovered_gap(&g, &STEEL, &normal.pressure);
    let quad = |x: f64, y: f64| ELLIPSE.a1 * x * x + ELLIPSE.b1 * y * y;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for run in &cn.runs {
        for k in run.lo..=run.hi {
            let x = cut_edges::extent(&g, run, k).2;
            let d = quad(x, g.y(run.j)) - cut_edges_normal::gap_at(&g, &h, run, x);
            (lo, hi) = (lo.min(d), hi.max(d));
        }
    }
    let range = quad(6.4e-3, 0.0);
    println!("recovered gap: offset spread {:.3e} of the gap range", (hi - lo) / range);
    assert!(hi - lo <= 1e-6 * range, "{lo} {hi}");
    let hz = Hertz::solve(ELLIPSE.a1, ELLIPSE.b1, ELLIPSE.load, STEEL.combined_modulus()).unwrap();
    let (mut worst_whole, mut worst_cut) = (0.0f64, 0.0f64);
    for run in &cn.runs {
        let y = g.y(run.j);
        if y.abs() >= 0.9 * hz.b {
            continue;
        }
        let half = hz.a * (1.0 - (y / hz.b).powi(2)).sqrt();
        let (te, le) = cut_edges::run_edges(&g, &normal.pressure, run.j, run.lo, run.hi);
        worst_whole = worst_whole.max((le - half).abs()).max((te + half).abs());
        worst_cut = worst_cut.max((run.le - half).abs()).max((run.te + half).abs());
    }
    println!(
        "row edges against Hertz (|y| < 0.9 b), in elements: whole-element {:.3}, cut {:.3}",
        worst_whole / g.dx,
        worst_cut / g.dx
    );
    // Tolerance 0.2 of an element (measured 0.126; the whole-element edges 0.125).
    assert!(worst_cut <= 0.2 * g.dx, "{worst_cut}");
}
