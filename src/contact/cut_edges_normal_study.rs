//! The study of the cut normal problem (`cut_edges_normal.rs`; ignored tests,
//! `docs/physics/spin-discretisation.md`, section "Cut cells in the normal problem"): the
//! lattice of patch sizes as acceptance test and the 16 cases, for the cut edges with the
//! whole-element and with the cut normal solution. Run with `cargo test --release --lib
//! cut_normal_ -- --ignored --nocapture` (about a minute); `LATTICE_GRID=nx,ny` sets the
//! coarse grid of the lattice and of the full-slip quadrature (default the paper's 21 x 21).
use super::spin_tests::{normal_on, Patch, CIRCLE, CONVERGED, ELLIPSE, PAPER_N, STEEL};
use super::*;

const F: f64 = 0.3;

fn fy(s: &mut ContactSolver, n: &NormalSolution, c: Creepage, p: SpinSlipPoint) -> f64 {
    let opts = TangentialOptions { tolerance: 1e-9, spin_slip: p, ..Default::default() };
    let fr = Friction { static_coefficient: F, kinetic: F };
    let r = Rolling { speed: 30.0, mode: RollingMode::Steady };
    s.solve_tangential(n, &c, &fr, &r, None, &opts).unwrap().fy()
}

/// The cut edges on the whole-element (`cut_normal` false) or cut normal solution.
fn cut_solution(
    s: &ContactSolver,
    n: &NormalSolution,
    c: Creepage,
    cut_normal: bool,
) -> TangentialSolution {
    let opts = TangentialOptions {
        tolerance: 1e-9,
        spin_slip: SpinSlipPoint::ThreePointCutEdges,
        ..Default::default()
    };
    let fr = Friction { static_coefficient: F, kinetic: F };
    let r = Rolling { speed: 30.0, mode: RollingMode::Steady };
    cut_edges::solve_with(s, n, &c, &fr, &r, None, &opts, cut_normal).unwrap()
}

/// (Fx, Fy) of [`cut_solution`].
fn cut(s: &ContactSolver, n: &NormalSolution, c: Creepage, cut_normal: bool) -> (f64, f64) {
    let t = cut_solution(s, n, c, cut_normal);
    (t.fx(), t.fy())
}

/// Fy of a cut-edge solution with the traction of each slip cell the cell's mean of Coulomb's
/// law, -f p3 mean(s / |s|), over a slip s(x) = S_I + grad S (x - x_I) linear in the cell
/// (8 x 8 points): with `rigid` the rigid slip's gradient dx phi (-(y - y_I), x - x_I), else
/// the discrete slip's own (central differences of the neighbours' slip, zero in stick, over
/// the collocation points). The diagnostic of how much of the error is the one-point sampling
/// of the slip direction; not a scheme (the solution is not solved again).
fn direction_averaged_fy(
    g: &Grid,
    runs: &[cut_edges::Run],
    t: &TangentialSolution,
    phi: f64,
    rigid: bool,
) -> f64 {
    let sub = 8;
    let mut xcol = vec![f64::NAN; g.len()];
    for run in runs {
        for k in run.lo..=run.hi {
            xcol[run.j * g.nx + k] = cut_edges::extent(g, run, k).2;
        }
    }
    // Slip of element e (zero outside the contact and in stick) and its position.
    let at = |i: isize, j: isize, e0: usize| -> Option<(f64, f64, f64, f64)> {
        if i < 0 || j < 0 || i >= g.nx as isize || j >= g.ny as isize {
            return None;
        }
        let e = j as usize * g.nx + i as usize;
        let x = if xcol[e].is_nan() { g.x(i as usize) } else { xcol[e] };
        let _ = e0;
        Some((x, g.y(j as usize), t.sx[e], t.sy[e]))
    };
    let mut fy = 0.0;
    for run in runs {
        for k in run.lo..=run.hi {
            let e = run.j * g.nx + k;
            let force = t.py[e] * g.element_area();
            if t.stick[e] {
                fy += force;
                continue;
            }
            let (l, r, x) = cut_edges::extent(g, run, k);
            let (i, j) = (k as isize, run.j as isize);
            let grad = if rigid {
                [[0.0, -g.dx * phi], [g.dx * phi, 0.0]]
            } else {
                let d =
                    |a: Option<(f64, f64, f64, f64)>, b: Option<(f64, f64, f64, f64)>, c: usize| {
                        let own = (x, g.y(run.j), t.sx[e], t.sy[e]);
                        let (a, b) = (a.unwrap_or(own), b.unwrap_or(own));
                        let h = if c == 0 { b.0 - a.0 } else { b.1 - a.1 };
                        if h == 0.0 {
                            [0.0, 0.0]
                        } else {
                            [(b.2 - a.2) / h, (b.3 - a.3) / h]
                        }
                    };
                let gx = d(at(i - 1, j, e), at(i + 1, j, e), 0);
                let gy = d(at(i, j - 1, e), at(i, j + 1, e), 1);
                [[gx[0], gy[0]], [gx[1], gy[1]]]
            };
            let mut mean = 0.0;
            for b in 0..sub {
                for a in 0..sub {
                    let xs = l + (r - l) * (a as f64 + 0.5) / sub as f64 - x;
                    let ys = g.dy * ((b as f64 + 0.5) / sub as f64 - 0.5);
                    let s1 = t.sx[e] + grad[0][0] * xs + grad[0][1] * ys;
                    let s2 = t.sy[e] + grad[1][0] * xs + grad[1][1] * ys;
                    mean += s2 / s1.hypot(s2);
                }
            }
            let bound = F * t.pressure[e] * g.element_area();
            fy += -bound * mean / (sub * sub) as f64;
        }
    }
    fy
}

/// The coarse grid of the lattice check: the paper's 21 x 21, or nx x ny over the same square
/// from `LATTICE_GRID=nx,ny` (which direction's element size carries the scatter).
fn coarse_grid() -> (usize, usize) {
    match std::env::var("LATTICE_GRID") {
        Ok(v) => {
            let n: Vec<usize> = v.split(',').map(|t| t.trim().parse().unwrap()).collect();
            (n[0], n[1])
        }
        Err(_) => (PAPER_N, PAPER_N),
    }
}

/// The normal solution of `patch` on nx x ny elements over the paper's 16.8 mm square.
fn normal_on_grid(patch: Patch, (nx, ny): (usize, usize)) -> (ContactSolver, NormalSolution) {
    let extent = 21.0 * 0.8e-3;
    let grid = Grid { nx, ny, dx: extent / nx as f64, dy: extent / ny as f64 };
    let mut s = ContactSolver::new(grid, STEEL).unwrap();
    let h = grid.quadratic_gap(patch.a1, patch.b1);
    let sol = s.solve_normal(&h, None, patch.load, None, &NormalOptions::default()).unwrap();
    (s, sol)
}

/// RMS, largest and count within 0.5 % of a list of errors in % of f N.
fn summary(e: &[f64]) -> String {
    let rms = (e.iter().map(|v| v * v).sum::<f64>() / e.len() as f64).sqrt();
    let max = e.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let within = e.iter().filter(|v| v.abs() <= 0.5).count();
    format!("RMS {rms:.3} max {max:.3} within 0.5 %: {within}/{}", e.len())
}

#[test]
#[ignore = "the lattice, 60-80 kN, cut edges on the whole-element and the cut normal solution"]
fn cut_normal_lattice_check() {
    // Reference per load: three-point 2 F(168) - F(84), as `cut_edges_lattice_check`.
    let coarse = coarse_grid();
    println!("lattice on {} x {}", coarse.0, coarse.1);
    println!("lattice,patch,load,eta,phi,cut21,cutnormal21,cut21_avg_rigid,cut21_avg_discrete,ref,end_load_whole,end_load_cut");
    let (mut e_cut, mut e_new, mut e_avg, mut e_avg2) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (name, a1, b1) in [("circle", 1.05, 1.05), ("ellipse", 1.0 / 0.92, 1.0 / 0.6)] {
        for k in 0..9 {
            let load = 60e3 + 2.5e3 * k as f64;
            let patch = Patch { name, a1, b1, load };
            let (s21, n21) = normal_on_grid(patch, coarse);
            let (mut s84, n84) = normal_on(patch, 84, STEEL);
            let (mut s168, n168) = normal_on(patch, 168, STEEL);
            let cn = cut_edges_normal::solve(s21.grid(), &STEEL, &n21).unwrap();
            // The leading end column's share of the load, whole-element and cut.
            let g = *s21.grid();
            let col = |p: &[f64]| {
                let last =
                    (0..g.nx).rev().find(|&i| (0..g.ny).any(|j| n21.pressure[j * g.nx + i] > 0.0));
                let i = last.unwrap();
                (0..g.ny).map(|j| p[j * g.nx + i]).sum::<f64>() * g.element_area() / load
            };
            let (lw, lc) = (col(&n21.pressure), col(&cn.load));
            for (eta, phi) in [(0.0, 0.02), (0.0, 0.3), (0.0, 1.0), (1e-3, 1.0)] {
                let c = Creepage { longitudinal: 0.0, lateral: eta, spin: phi };
                let fnrm = F * load;
                let r = 2.0 * fy(&mut s168, &n168, c, SpinSlipPoint::ThreePoint) / fnrm
                    - fy(&mut s84, &n84, c, SpinSlipPoint::ThreePoint) / fnrm;
                let t = cut_solution(&s21, &n21, c, false);
                let a = 100.0 * (t.fy() / fnrm - r);
                let b = 100.0 * (cut(&s21, &n21, c, true).1 / fnrm - r);
                let rs = cut_edges::runs(&g, &n21.pressure);
                let d = 100.0 * (direction_averaged_fy(&g, &rs, &t, phi, true) / fnrm - r);
                let d2 = 100.0 * (direction_averaged_fy(&g, &rs, &t, phi, false) / fnrm - r);
                println!(
                    "lattice,{name},{load},{eta:e},{phi},{a:+.3},{b:+.3},{d:+.3},{d2:+.3},{r:.5},{lw:.5},{lc:.5}"
                );
                e_cut.push(a);
                e_new.push(b);
                e_avg.push(d);
                e_avg2.push(d2);
            }
        }
    }
    println!("lattice cut edges: {}", summary(&e_cut));
    println!("lattice cut edges + cut normal: {}", summary(&e_new));
    println!("lattice cut edges, direction averaged, rigid gradient: {}", summary(&e_avg));
    println!("lattice cut edges, direction averaged, discrete gradient: {}", summary(&e_avg2));
}

#[test]
#[ignore = "the 16 cases, cut edges on the whole-element and the cut normal solution (seconds)"]
fn cut_normal_sixteen_cases() {
    let setups: Vec<_> =
        [CIRCLE, ELLIPSE].into_iter().map(|p| normal_on(p, PAPER_N, STEEL)).collect();
    let (mut e_cut, mut e_new, mut line) = (Vec::new(), Vec::new(), String::new());
    for (patch, xi, eta, phi, r, _) in CONVERGED {
        let (s, n) = &setups[usize::from(patch.name == "ellipse")];
        let c = Creepage { longitudinal: xi, lateral: eta, spin: phi };
        let fnrm = F * patch.load;
        for (cut_normal, errs) in [(false, &mut e_cut), (true, &mut e_new)] {
            let (fx, fy) = cut(s, n, c, cut_normal);
            let (ex, ey) = (100.0 * (fx / fnrm - r[0]), 100.0 * (fy / fnrm - r[1]));
            errs.push(ey);
            if xi != 0.0 {
                line += &format!(" {} Fx {ex:+.3}", patch.name);
            }
        }
        println!(
            "{} ({xi}, {eta}, {phi}): cut {:+.3} cut normal {:+.3}",
            patch.name,
            e_cut.last().unwrap(),
            e_new.last().unwrap()
        );
    }
    println!("Fx:{line}");
    println!("16 cases cut edges: {}", summary(&e_cut));
    println!("16 cases cut edges + cut normal: {}", summary(&e_new));
}

/// Fy / (f N) of full slip along the rigid slip (0, eta) + phi (-y, x), -f sum p A w2 / |w|
/// over the cells (x, y, force): the normal solution's part of the nearly full-slip error.
fn rigid_full_slip(points: &[(f64, f64, f64)], eta: f64, phi: f64) -> f64 {
    let total: f64 = points.iter().map(|p| p.2).sum();
    let s: f64 = points
        .iter()
        .map(|&(x, y, pa)| pa * (eta + phi * x) / (-phi * y).hypot(eta + phi * x))
        .sum();
    -s / total
}

#[test]
#[ignore = "full slip along the rigid slip on the whole-element, cut and fine normal solutions"]
fn cut_normal_full_slip_quadrature() {
    let forces = |g: &Grid, p: &[f64]| -> Vec<(f64, f64, f64)> {
        (0..g.len()).map(|e| (g.x(e % g.nx), g.y(e / g.nx), p[e] * g.element_area())).collect()
    };
    for (name, a1, b1) in [("circle", 1.05, 1.05), ("ellipse", 1.0 / 0.92, 1.0 / 0.6)] {
        for k in [0, 3, 4, 6, 8] {
            let load = 60e3 + 2.5e3 * k as f64;
            let patch = Patch { name, a1, b1, load };
            let (s21, n21) = normal_on_grid(patch, coarse_grid());
            let g = *s21.grid();
            let whole = forces(&g, &n21.pressure);
            let cn = cut_edges_normal::solve(&g, &STEEL, &n21).unwrap();
            let mut cutp = Vec::new();
            for run in &cn.runs {
                for i in run.lo..=run.hi {
                    let (l, r, x) = cut_edges::extent(&g, run, i);
                    cutp.push((x, g.y(run.j), cn.pressure[run.j * g.nx + i] * (r - l) * g.dy));
                }
            }
            let (sf, nf) = normal_on(patch, 168, STEEL);
            let fine = forces(sf.grid(), &nf.pressure);
            // The whole-element pressure with the direction sampled on 8 x 8 points per element.
            let sub = 8;
            let mut whole_sub = Vec::new();
            for &(x, y, pa) in &whole {
                for b in 0..sub {
                    for a in 0..sub {
                        let dx = g.dx * ((a as f64 + 0.5) / sub as f64 - 0.5);
                        let dy = g.dy * ((b as f64 + 0.5) / sub as f64 - 0.5);
                        whole_sub.push((x + dx, y + dy, pa / (sub * sub) as f64));
                    }
                }
            }
            for (eta, phi) in [(1e-3, 1.0), (5e-4, 1.0)] {
                let q = |p: &[(f64, f64, f64)]| 100.0 * rigid_full_slip(p, eta, phi);
                let rf = q(&fine);
                println!(
                    "{name} {load} eta {eta:e} phi {phi}: fine168 {rf:.3} % ; 21 whole {:+.3} cut {:+.3} (its {}) whole, direction 8x8 per element {:+.3}",
                    q(&whole) - rf,
                    q(&cutp) - rf,
                    cn.iterations,
                    q(&whole_sub) - rf
                );
            }
        }
    }
}
