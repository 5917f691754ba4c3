//! Checks of the spin term of the rolling discretisation (`steady_slip.rs`), and the grid
//! convergence study behind its choice (`spin_discretisation_study`, ignored: run it with
//! `cargo test --release --lib spin_discretisation_study -- --ignored --nocapture`).

use super::*;

const STEEL: Material = Material { shear_modulus: 8.0769e10, poisson: 0.3 };

/// Side of the study's square grid (m): the paper's 21 elements of 0.8 mm.
const EXTENT: f64 = 21.0 * 0.8e-3;

/// A Hertzian patch of the study: gap a1 x^2 + b1 y^2 (1/m) under `load` (N).
#[derive(Clone, Copy, Debug)]
struct Patch {
    name: &'static str,
    a1: f64,
    b1: f64,
    load: f64,
}

/// The paper's case (R460 wheel on an R300 crown, 70 kN: a = 6.0, b = 4.9 mm, about 15 x 12
/// elements of 0.8 mm) and a circle of about the same size.
const ELLIPSE: Patch = Patch { name: "ellipse", a1: 1.0 / 0.92, b1: 1.0 / 0.6, load: 70e3 };
const CIRCLE: Patch = Patch { name: "circle", a1: 1.05, b1: 1.05, load: 70e3 };

/// Solver and normal solution of `patch` on n x n elements over the fixed extent.
fn normal_on(patch: Patch, n: usize, m: Material) -> (ContactSolver, NormalSolution) {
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

#[test]
#[ignore = "grid convergence study (minutes in release); prints the table of the physics doc"]
fn spin_discretisation_study() {
    // Grids: the paper's 21 x 21 over 16.8 mm, refined by halving the element (same patch).
    // STUDY_NS (comma-separated sides, default 21,42,84,168) chooses the grids.
    let ns = study_grids();
    let points = [SpinSlipPoint::ElementCentre, SpinSlipPoint::SixthStep, SpinSlipPoint::HalfStep];
    println!("patch,n,dx_mm,xi,eta,phi,f,point,fx_fn,fy_fn,mz_fnc,stick_frac,iters,ms");
    for patch in [CIRCLE, ELLIPSE] {
        let hz = Hertz::solve(patch.a1, patch.b1, patch.load, STEEL.combined_modulus()).unwrap();
        let c = (hz.a * hz.b).sqrt();
        eprintln!("{}: a {:.3} mm, b {:.3} mm", patch.name, hz.a * 1e3, hz.b * 1e3);
        for &n in &ns {
            let (mut s, normal) = normal_on(patch, n, STEEL);
            let area = normal.contact_area();
            for &(xi, eta, phi, f) in &STUDY_CASES {
                for point in points {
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

/// Kalker's creepage coefficients (Kalker 1990, Table E.3; nu = 0.25, a/b = 1), from his
/// linear theory (no grid): the independent reference of the small-spin regime.
const C22_025: f64 = 3.67;
const C23_025: f64 = 1.47;
const KALKER_MATERIAL: Material = Material { shear_modulus: 8.0e10, poisson: 0.25 };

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
        for point in
            [SpinSlipPoint::ElementCentre, SpinSlipPoint::SixthStep, SpinSlipPoint::HalfStep]
        {
            let (c22, c23, h) = linear_coefficients(n, point);
            println!("{n},{h:.5},{point:?},{c22:.5},{c23:.5}");
        }
    }
    println!("Kalker: C22 {C22_025}, C23 {C23_025}");
}
