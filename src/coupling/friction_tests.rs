//! The friction factor (the input `rail[r].friction_factor`) in the rolling-contact solve of a
//! contact sample, not only in the dynamics' Shen-Hedrick-Elkins limit: Kalker's traction bound
//! k f p, the full-slip creep force k f N, and the partial-slip solution's homogeneity.

use super::sample::{solve_sample, SampleInput, Solved};
use super::tests::quadratic_gap;
use super::*;

/// One sample on the Hertz-like gap with the loop's default grid (21 x 21), 60 kN.
fn solve(factor: f64, creepage: [f64; 3]) -> Solved {
    let c = params::ContactLoopParams::default();
    let mut solver = ContactSolver::new(
        Grid { nx: c.nx, ny: c.ny, dx: c.dx, dy: c.dy },
        Material { shear_modulus: c.shear_modulus, poisson: c.poisson },
    )
    .unwrap();
    let gap = quadratic_gap(&c, c.nx, c.ny);
    let material = WearMaterial { wear_coefficient: 1e-6, density: 7850.0 };
    let input = SampleInput {
        side: 1,
        load: 60e3,
        creepage,
        contact_angle: 0.03,
        speed: 33.3,
        friction_factor: factor,
    };
    let wear = vec![0.0; c.nx * c.ny];
    solve_sample(&mut solver, &c, &material, &gap, &wear, &input, 0, None).unwrap()
}

/// Full slip (longitudinal creepage 0.05, far beyond saturation): every loaded element slides
/// (no stick area), each element's traction is at Kalker's bound k f p (1e-9 of f p_max) and
/// the creep force is the analytic full-slip value k f N, the integral of k f p over the patch,
/// for k = 1 and 0.5 (2e-5; measured 6e-6 below it: the slip directions turn slightly with the
/// tractions' own lateral displacements, Poisson's coupling in the influence coefficients, so
/// the resultant of the bounded tractions falls just short of their sum): the factor halves it
/// (1e-5: the turn is smaller under half the tractions, measured 1.5e-6 at k = 0.5). Partial slip (creepages 1e-3, -5e-4 and
/// spin 0.2 1/m): with equal static and kinetic coefficients the steady problem is
/// homogeneous, the solution for (k f, k xi) is k times that for (f, xi) (stick conditions
/// scale with the displacements, slip directions are unchanged), so with k = 0.5 and half the
/// creepages the creep forces halve (1e-5 of f N, the solver's tolerance 1e-6 on the
/// tractions) and the stick area stays (one element's area); with half the friction alone the
/// slip area grows.
#[test]
fn friction_factor_scales_kalkers_traction_bound_and_full_slip_force() {
    let c = params::ContactLoopParams::default();
    assert_eq!(c.friction_static, c.friction_kinetic, "the homogeneity needs f_s = f_k");
    let f = c.friction_kinetic;
    let mut full = [0.0; 2];
    for (n, k) in [1.0, 0.5].into_iter().enumerate() {
        let s = solve(k, [0.05, 0.0, 0.0]);
        let (w, t) = (&s.sample, &s.warm.tangential);
        assert_eq!(w.stick_area, 0.0, "k = {k}: full slip");
        assert!((w.slip_area - w.contact_area).abs() < 1e-12 * w.contact_area, "k = {k}");
        let pmax = w.max_pressure;
        for e in 0..t.pressure.len() {
            let bound = k * f * t.pressure[e];
            let q = t.px[e].hypot(t.py[e]);
            assert!((q - bound).abs() < 1e-9 * f * pmax, "k = {k}, element {e}: {q} vs {bound}");
        }
        let force = w.creep_force_long.hypot(w.creep_force_lat);
        let analytic = k * f * w.normal_load;
        println!("k = {k}: creep force {force:.3} N, k f N {analytic:.3} N");
        assert!((force - analytic).abs() < 2e-5 * analytic, "k = {k}: {force} vs k f N {analytic}");
        full[n] = force;
    }
    assert!((full[1] - 0.5 * full[0]).abs() < 1e-5 * full[0], "halved: {full:?}");
    let xi = [1e-3, -5e-4, 0.2];
    let one = solve(1.0, xi).sample;
    let half = solve(0.5, xi.map(|x| 0.5 * x)).sample;
    println!(
        "partial slip: Fx {:.1} / {:.1} N, Fy {:.1} / {:.1} N, stick area {:.3e} / {:.3e} m^2",
        one.creep_force_long,
        half.creep_force_long,
        one.creep_force_lat,
        half.creep_force_lat,
        one.stick_area,
        half.stick_area
    );
    assert!(one.stick_area > 0.0 && one.slip_area > 0.0, "partial slip");
    let fn_ = f * one.normal_load;
    for (x, y) in
        [(one.creep_force_long, half.creep_force_long), (one.creep_force_lat, half.creep_force_lat)]
    {
        assert!((0.5 * x - y).abs() < 1e-5 * fn_, "{x} halves to {y}");
    }
    assert!((one.stick_area - half.stick_area).abs() <= c.dx * c.dy * 1.0001, "stick areas");
    let less = solve(0.5, xi).sample;
    assert!(less.slip_area > one.slip_area, "slip area {} vs {}", less.slip_area, one.slip_area);
}
