//! The study behind `cut_edges.rs` (ignored tests; `docs/physics/spin-discretisation.md`,
//! section "Cut edge elements"): where on the paper's grid the spin error sits
//! (`column_error_diagnostic`), the leading-edge variants tried (`leading_edge_variants`, on a
//! dense solver of its own with every variant as a switch, checked against the model's solver),
//! and the chosen one on cases outside the 16 of its choice (`cut_edges_*_check`). Run with
//! `cargo test --release --lib cut_edges_ -- --ignored --nocapture` (about three minutes).
use super::*;

const STEEL: Material = Material { shear_modulus: 8.0769e10, poisson: 0.3 };
const EXTENT: f64 = 21.0 * 0.8e-3;
/// Traction change at which the module's Newton stops (relative to the largest |p|), far
/// below the digits the studies print.
const NEWTON_TOL: f64 = 1e-12;

fn normal_on(a1: f64, b1: f64, load: f64, n: usize) -> (ContactSolver, NormalSolution) {
    let d = EXTENT / n as f64;
    let grid = Grid { nx: n, ny: n, dx: d, dy: d };
    let mut s = ContactSolver::new(grid, STEEL).unwrap();
    let h = grid.quadratic_gap(a1, b1);
    let sol = s.solve_normal(&h, None, load, None, &NormalOptions::default()).unwrap();
    (s, sol)
}

fn solve(
    s: &mut ContactSolver,
    nrm: &NormalSolution,
    c: Creepage,
    p: SpinSlipPoint,
) -> TangentialSolution {
    let opts = TangentialOptions { tolerance: 1e-9, spin_slip: p, ..Default::default() };
    let fr = Friction { static_coefficient: 0.3, kinetic: 0.3 };
    let r = Rolling { speed: 30.0, mode: RollingMode::Steady };
    s.solve_tangential(nrm, &c, &fr, &r, None, &opts).unwrap()
}

#[test]
#[ignore = "per-column and per-row Fy error of 21 x 21 against 168 x 168 (seconds)"]
fn column_error_diagnostic() {
    let patches = [("ellipse", 1.0 / 0.92, 1.0 / 0.6), ("circle", 1.05, 1.05)];
    for (name, a1, b1) in patches {
        let load = 70e3;
        let (mut sc, nc) = normal_on(a1, b1, load, 21);
        let (mut sf, nf) = normal_on(a1, b1, load, 168);
        for (eta, phi) in [(0.0, 0.3), (-5e-4, 0.3), (0.0, 1.0)] {
            let c = Creepage { longitudinal: 0.0, lateral: eta, spin: phi };
            let tf = solve(&mut sf, &nf, c, SpinSlipPoint::ThreePoint);
            let fnrm = 0.3 * load;
            let af = sf.grid().element_area();
            let ac = sc.grid().element_area();
            let mut fine_col = [0.0; 21];
            let mut fine_row = [0.0; 21];
            let mut fine_p = [0.0; 21];
            for j in 0..168 {
                for i in 0..168 {
                    fine_col[i / 8] += tf.py[j * 168 + i] * af / fnrm;
                    fine_row[j / 8] += tf.py[j * 168 + i] * af / fnrm;
                    fine_p[i / 8] += nf.pressure[j * 168 + i] * af / load;
                }
            }
            for p in [SpinSlipPoint::SixthStep, SpinSlipPoint::ThreePoint] {
                let t = solve(&mut sc, &nc, c, p);
                println!(
                    "{name} eta {eta} phi {phi} {p:?}: Fy21 {:.4} Fy168 {:.4}",
                    t.fy() / fnrm,
                    tf.fy() / fnrm
                );
                println!(" i  x_mm  p21/N  p168/N  fy21  fy168  diff  stick21");
                for i in 0..21 {
                    let (mut col, mut pc, mut st) = (0.0, 0.0, 0);
                    for j in 0..21 {
                        col += t.py[j * 21 + i] * ac / fnrm;
                        pc += nc.pressure[j * 21 + i] * ac / load;
                        if t.stick[j * 21 + i] && nc.pressure[j * 21 + i] > 0.0 {
                            st += 1;
                        }
                    }
                    if pc > 0.0 || fine_p[i] > 0.0 {
                        println!(
                            "{i:2} {:6.2} {:.4} {:.4} {:+.5} {:+.5} {:+.5} {st}",
                            sc.grid().x(i) * 1e3,
                            pc,
                            fine_p[i],
                            col,
                            fine_col[i],
                            col - fine_col[i]
                        );
                    }
                }
                let mut rows = String::new();
                for (j, fine) in fine_row.iter().enumerate() {
                    let r: f64 = t.py[j * 21..(j + 1) * 21].iter().sum::<f64>() * ac / fnrm;
                    if r != 0.0 || *fine != 0.0 {
                        rows += &format!(" {j}:{:+.4}", r - fine);
                    }
                }
                println!(" row diffs:{rows}");
            }
        }
    }
}

use super::influence::coefficients;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Edge {
    Hertz,
    PLin,
    PQuad,
}

#[derive(Clone, Copy, Debug)]
struct Variant {
    three: bool,
    theta: f64,
    lead_delta: Option<Edge>,
    cut: Option<Edge>,
    theta_edge: f64,
    centroid: bool,
    nonuni: bool,
}

struct Cell {
    xc: f64,
    y: f64,
    src_c: f64,
    src_h: f64,
    area: f64,
    bound: f64,
    /// transport points (offset, weight) and rigid-slip length, spin point
    pts: Vec<(f64, f64)>,
    wlen: f64,
    wx: f64,
}

/// Row edges (x_te, x_le) of row j estimated by `edge`.
fn row_edges(
    g: &Grid,
    p: &[f64],
    j: usize,
    lo: usize,
    hi: usize,
    edge: Edge,
    ab: (f64, f64),
) -> (f64, f64) {
    let dx = g.dx;
    let def = (g.x(lo) - dx / 2.0, g.x(hi) + dx / 2.0);
    let at = |i: usize| p[j * g.nx + i];
    match edge {
        Edge::Hertz => {
            let (a, b) = ab;
            let y = g.y(j);
            if y.abs() >= b {
                return def;
            }
            let aj = a * (1.0 - (y / b).powi(2)).sqrt();
            (-aj, aj)
        }
        Edge::PLin | Edge::PQuad => {
            if hi < lo + 2 {
                return def;
            }
            let lin = |i0: usize, i1: usize| {
                // zero of p^2 linear through centres i0 (inner), i1 (edge)
                let (q0, q1) = (at(i0).powi(2), at(i1).powi(2));
                if q0 <= q1 {
                    return None;
                }
                let s = if i1 > i0 { dx } else { -dx };
                Some(g.x(i1) + s * q1 / (q0 - q1))
            };
            let quad = |i0: usize, i1: usize, i2: usize| {
                // p^2 quadratic through i0, i1, i2 (i2 the edge); root beyond i2 nearest it
                let (x0, x1, x2) = (g.x(i0), g.x(i1), g.x(i2));
                let (q0, q1, q2) = (at(i0).powi(2), at(i1).powi(2), at(i2).powi(2));
                // Newton form
                let d01 = (q1 - q0) / (x1 - x0);
                let d12 = (q2 - q1) / (x2 - x1);
                let c2 = (d12 - d01) / (x2 - x0);
                // q(x) = q2 + (x - x2) (d12 + c2 (x - x1))
                // = q2 + t (d12 + c2 (t + x2 - x1)), t = x - x2
                let (aa, bb, cc) = (c2, d12 + c2 * (x2 - x1), q2);
                let s = (x2 - x1).signum();
                let roots = if aa.abs() < 1e-30 * bb.abs() {
                    vec![-cc / bb]
                } else {
                    let disc = bb * bb - 4.0 * aa * cc;
                    if disc < 0.0 {
                        vec![]
                    } else {
                        vec![(-bb + disc.sqrt()) / (2.0 * aa), (-bb - disc.sqrt()) / (2.0 * aa)]
                    }
                };
                roots
                    .into_iter()
                    .filter(|t| t * s >= 0.0)
                    .min_by(|a, b| a.abs().partial_cmp(&b.abs()).unwrap())
                    .map(|t| x2 + t)
            };
            let (le, te) = match edge {
                Edge::PLin => (lin(hi - 1, hi), lin(lo + 1, lo)),
                _ => (
                    quad(hi - 2, hi - 1, hi).or(lin(hi - 1, hi)),
                    quad(lo + 2, lo + 1, lo).or(lin(lo + 1, lo)),
                ),
            };
            (te.unwrap_or(def.0), le.unwrap_or(def.1))
        }
    }
}

/// The cells of variant `v` on the contact of `p3` (each row one run of elements).
fn study_cells(g: &Grid, p3: &[f64], f: f64, v: Variant, ab: (f64, f64)) -> Vec<Cell> {
    let dx = g.dx;
    let a0 = g.element_area();
    let mut cells: Vec<Cell> = Vec::new();
    for j in 0..g.ny {
        let row: Vec<usize> = (0..g.nx).filter(|&i| p3[j * g.nx + i] > 0.0).collect();
        if row.is_empty() {
            continue;
        }
        let (lo, hi) = (row[0], *row.last().unwrap());
        assert_eq!(row.len(), hi - lo + 1, "row {j} not contiguous");
        let cut = v.cut.map(|e| row_edges(g, p3, j, lo, hi, e, ab));
        let lead = v.lead_delta.map(|e| row_edges(g, p3, j, lo, hi, e, ab).1);
        // leading elements first (upwind order for the sweeps)
        for i in (lo..=hi).rev() {
            let e = j * g.nx + i;
            let x0 = g.x(i);
            let (mut l, mut r) = (x0 - dx / 2.0, x0 + dx / 2.0);
            if let Some((te, le)) = cut {
                if i == hi {
                    r = le.max(x0 + 1e-3 * dx);
                }
                if i == lo {
                    l = te.min(x0 - 1e-3 * dx);
                }
            }
            let xc = if v.centroid && (i == hi || i == lo) { (l + r) / 2.0 } else { x0 };
            let area = (r - l) * g.dy;
            let mut pts = if v.three {
                vec![(0.0, 1.5), (dx, -2.0), (2.0 * dx, 0.5)]
            } else {
                vec![(0.0, 1.0), (dx, -1.0)]
            };
            let (mut wlen, mut wx) = (dx, xc + v.theta * dx);
            if let Some(le) = lead {
                if i == hi {
                    let d = (le - xc).max(1e-3 * dx);
                    pts = vec![(0.0, 1.0), (d, -1.0)];
                    wlen = d;
                    wx = xc + v.theta_edge * d;
                } else if i + 1 == hi && v.three && v.nonuni {
                    // second-order one-sided difference on the points 0, h1, h2 scaled by dx
                    let xn = if v.centroid {
                        (g.x(hi) - dx / 2.0 + le.max(g.x(hi))) / 2.0
                    } else {
                        g.x(hi)
                    };
                    let h1 = xn - xc;
                    let h2 = (le - xc).max(h1 * 1.05);
                    let c0 = -(h1 + h2) / (h1 * h2);
                    let c1 = h2 / (h1 * (h2 - h1));
                    let c2 = -h1 / (h2 * (h2 - h1));
                    pts = vec![(0.0, -c0 * dx), (h1, -c1 * dx), (h2, -c2 * dx)];
                }
            }
            let bound = f * p3[e] * a0 / area;
            cells.push(Cell {
                xc,
                y: g.y(j),
                src_c: (l + r) / 2.0,
                src_h: (r - l) / 2.0,
                area,
                bound,
                pts,
                wlen,
                wx,
            });
        }
    }
    cells
}

/// Dense steady solve of variant `v`; returns (Fx, Fy, Mz) in N, N m, and Newton iterations.
fn dense_solve(
    g: &Grid,
    m: &Material,
    p3: &[f64],
    c: Creepage,
    f: f64,
    v: Variant,
    ab: (f64, f64),
) -> (f64, f64, f64, usize) {
    let dx = g.dx;
    let cells = study_cells(g, p3, f, v, ab);
    let n = cells.len();
    // M: 2n x 2n, s = w + M p
    let mut mm = vec![0.0; 4 * n * n];
    for (a, ci) in cells.iter().enumerate() {
        for (b, cj) in cells.iter().enumerate() {
            let (mut m11, mut m12, mut m22) = (0.0, 0.0, 0.0);
            for &(off, wt) in &ci.pts {
                let co = coefficients(ci.xc + off - cj.src_c, ci.y - cj.y, cj.src_h, g.dy / 2.0, m);
                m11 += wt * co.a11;
                m12 += wt * co.a12;
                m22 += wt * co.a22;
            }
            mm[(2 * a) * 2 * n + 2 * b] = m11;
            mm[(2 * a) * 2 * n + 2 * b + 1] = m12;
            mm[(2 * a + 1) * 2 * n + 2 * b] = m12;
            mm[(2 * a + 1) * 2 * n + 2 * b + 1] = m22;
        }
    }
    let w: Vec<f64> = cells
        .iter()
        .flat_map(|ci| {
            let sc = dx / ci.wlen; // scale slip to per-dx (direction only matters)
            [
                sc * ci.wlen * (c.longitudinal - c.spin * ci.y),
                sc * ci.wlen * (c.lateral + c.spin * ci.wx),
            ]
        })
        .collect();
    // scale rows of the leading cells likewise
    for (a, ci) in cells.iter().enumerate() {
        let sc = dx / ci.wlen;
        if sc != 1.0 {
            for r in [2 * a, 2 * a + 1] {
                for k in 0..2 * n {
                    mm[r * 2 * n + k] *= sc;
                }
            }
        }
    }
    let bounds: Vec<f64> = cells.iter().map(|c| c.bound).collect();
    let mut p = vec![0.0; 2 * n];
    let sweeps = super::cut_edges::newton(&mm, &w, &bounds, &mut p, NEWTON_TOL).unwrap();
    let (mut fx, mut fy, mut mz) = (0.0, 0.0, 0.0);
    for (a, ci) in cells.iter().enumerate() {
        fx += p[2 * a] * ci.area;
        fy += p[2 * a + 1] * ci.area;
        mz += (ci.src_c * p[2 * a + 1] - ci.y * p[2 * a]) * ci.area;
    }
    (fx, fy, mz, sweeps)
}

#[test]
#[ignore = "the leading-edge variants on the 16 spin cases (a minute)"]
fn leading_edge_variants() {
    let base2 = Variant {
        three: false,
        theta: 1.0 / 6.0,
        lead_delta: None,
        cut: None,
        theta_edge: 1.0 / 6.0,
        centroid: false,
        nonuni: false,
    };
    let base3 = Variant { three: true, theta: 0.0, ..base2 };
    let mut vs: Vec<(String, Variant)> = vec![("sixth".into(), base2), ("three".into(), base3)];
    for e in [Edge::PLin, Edge::PQuad, Edge::Hertz] {
        for (bn, b) in [("sixth", base2), ("three", base3)] {
            for te in [b.theta, 0.5] {
                for cen in [false, true] {
                    for nu in [false, true] {
                        if nu && !b.three {
                            continue;
                        }
                        let v = Variant {
                            cut: Some(e),
                            lead_delta: Some(e),
                            theta_edge: te,
                            centroid: cen,
                            nonuni: nu,
                            ..b
                        };
                        vs.push((
                            format!("{bn}+cutlead{e:?}/te{te:.2}/c{}/n{}", cen as u8, nu as u8),
                            v,
                        ));
                    }
                }
            }
        }
    }
    if let Ok(f) = std::env::var("VARIANTS") {
        vs.retain(|(n, _)| f.split(',').any(|t| t == n));
    }
    let mut setups = Vec::new();
    for (name, a1, b1) in [("circle", 1.05, 1.05), ("ellipse", 1.0 / 0.92, 1.0 / 0.6)] {
        let load = 70e3;
        let (s, nrm) = normal_on(a1, b1, load, 21);
        let hz = Hertz::solve(a1, b1, load, STEEL.combined_modulus()).unwrap();
        setups.push((name, s, nrm, (hz.a, hz.b)));
    }
    // validation of the harness against the solver (baseline)
    {
        let (_, s, nrm, ab) = &mut setups[1];
        let c = Creepage { longitudinal: 0.0, lateral: 0.0, spin: 0.3 };
        let t = solve(s, nrm, c, SpinSlipPoint::SixthStep);
        let d = dense_solve(s.grid(), &STEEL, &nrm.pressure, c, 0.3, base2, *ab);
        let t3 = solve(s, nrm, c, SpinSlipPoint::ThreePoint);
        let d3 = dense_solve(s.grid(), &STEEL, &nrm.pressure, c, 0.3, base3, *ab);
        println!(
            "harness check: solver {:.7} dense {:.7} ({} sweeps); three {:.7} dense {:.7}",
            t.fy() / 21e3,
            d.1 / 21e3,
            d.3,
            t3.fy() / 21e3,
            d3.1 / 21e3
        );
    }
    for (vn, v) in &vs {
        let (mut sq, mut worst, mut within, mut worstx) = (0.0, 0.0f64, 0, 0.0f64);
        let mut line = String::new();
        for (patch, xi, eta, phi, r, _) in super::spin_tests::CONVERGED {
            let (_, s, nrm, ab) = setups.iter().find(|x| x.0 == patch.name).unwrap();
            let c = Creepage { longitudinal: xi, lateral: eta, spin: phi };
            let d = dense_solve(s.grid(), &STEEL, &nrm.pressure, c, 0.3, *v, *ab);
            let ey = 100.0 * (d.1 / 21e3 - r[1]);
            let ex = 100.0 * (d.0 / 21e3 - r[0]);
            sq += ey * ey;
            worst = worst.max(ey.abs());
            worstx = worstx.max(ex.abs());
            if ey.abs() <= 0.5 && ex.abs() <= 0.5 {
                within += 1;
            }
            line += &format!(" {ey:+.2}");
        }
        println!(
            "{vn:34} RMS {:.3} max {worst:.2} fx {worstx:.2} in {within}/16 |{line}",
            (sq / 16.0).sqrt()
        );
    }
}

const BEST: Variant = Variant {
    three: true,
    theta: 0.0,
    lead_delta: Some(Edge::PQuad),
    cut: Some(Edge::PQuad),
    theta_edge: 0.0,
    centroid: true,
    nonuni: false,
};

#[test]
#[ignore = "all-stick coefficients of the chosen variant on 21 x 21 (seconds)"]
fn cut_edges_kalker_check() {
    let f = 0.3;
    {
        let km = Material { shear_modulus: 8.0e10, poisson: 0.25 };
        let d = EXTENT / 21.0;
        let grid = Grid { nx: 21, ny: 21, dx: d, dy: d };
        let mut s = ContactSolver::new(grid, km).unwrap();
        let h = grid.quadratic_gap(1.05, 1.05);
        let nrm = s.solve_normal(&h, None, 70e3, None, &NormalOptions::default()).unwrap();
        let hz = Hertz::solve(1.05, 1.05, 70e3, km.combined_modulus()).unwrap();
        let c = (hz.a * hz.b).sqrt();
        let tiny = 1e-7;
        let g = km.shear_modulus;
        let fy22 = dense_solve(
            &grid,
            &km,
            &nrm.pressure,
            Creepage { longitudinal: 0.0, lateral: tiny, spin: 0.0 },
            f,
            BEST,
            (hz.a, hz.b),
        )
        .1;
        let fy23 = dense_solve(
            &grid,
            &km,
            &nrm.pressure,
            Creepage { longitudinal: 0.0, lateral: 0.0, spin: tiny / c },
            f,
            BEST,
            (hz.a, hz.b),
        )
        .1;
        let fx11 = dense_solve(
            &grid,
            &km,
            &nrm.pressure,
            Creepage { longitudinal: tiny, lateral: 0.0, spin: 0.0 },
            f,
            BEST,
            (hz.a, hz.b),
        )
        .0;
        println!(
            "C11 {:.4} C22 {:.4} C23 {:.4} (Kalker 4.12 3.67 1.47)",
            -fx11 / (g * c * c * tiny),
            -fy22 / (g * c * c * tiny),
            -fy23 / (g * c.powi(3) * tiny / c)
        );
    }
}

#[test]
#[ignore = "cases without spin against the fine grids (a minute)"]
fn cut_edges_no_spin_check() {
    let f = 0.3;
    // Reference: three-point 2 F(168) - F(84).
    println!("nospin,patch,xi,eta,sixth21,cut21,three84,three168,ref");
    for (name, a1, b1) in [("circle", 1.05, 1.05), ("ellipse", 1.0 / 0.92, 1.0 / 0.6)] {
        let hz = Hertz::solve(a1, b1, 70e3, STEEL.combined_modulus()).unwrap();
        let (mut s21, n21) = normal_on(a1, b1, 70e3, 21);
        let (mut s84, n84) = normal_on(a1, b1, 70e3, 84);
        let (mut s168, n168) = normal_on(a1, b1, 70e3, 168);
        for (xi, eta) in
            [(1e-4, 0.0), (1e-3, 0.0), (3e-3, 0.0), (0.0, 1e-4), (0.0, 1e-3), (1e-3, 1e-3)]
        {
            let c = Creepage { longitudinal: xi, lateral: eta, spin: 0.0 };
            let fnrm = f * 70e3;
            let t21 = solve(&mut s21, &n21, c, SpinSlipPoint::SixthStep);
            let d21 = dense_solve(s21.grid(), &STEEL, &n21.pressure, c, f, BEST, (hz.a, hz.b));
            let t84 = solve(&mut s84, &n84, c, SpinSlipPoint::ThreePoint);
            let t168 = solve(&mut s168, &n168, c, SpinSlipPoint::ThreePoint);
            let q = |t: &TangentialSolution| if xi != 0.0 { t.fx() / fnrm } else { t.fy() / fnrm };
            let dq = if xi != 0.0 { d21.0 / fnrm } else { d21.1 / fnrm };
            println!(
                "nospin,{name},{xi:e},{eta:e},{:.5},{:.5},{:.5},{:.5},{:.5}",
                q(&t21),
                dq,
                q(&t84),
                q(&t168),
                2.0 * q(&t168) - q(&t84)
            );
        }
    }
}

#[test]
#[ignore = "the paper's grid over patch sizes, 60-80 kN (two minutes)"]
fn cut_edges_lattice_check() {
    let f = 0.3;
    // Reference per load: three-point 2 F(168) - F(84), as `spin_lattice_study`.
    println!("lattice,patch,load,eta,phi,sixth21,three21,cut21,ref");
    let (mut sq, mut sq6, mut sq3, mut cnt, mut worst) = (0.0, 0.0, 0.0, 0, 0.0f64);
    for (name, a1, b1) in [("circle", 1.05, 1.05), ("ellipse", 1.0 / 0.92, 1.0 / 0.6)] {
        for k in 0..9 {
            let load = 60e3 + 2.5e3 * k as f64;
            let hz = Hertz::solve(a1, b1, load, STEEL.combined_modulus()).unwrap();
            let (mut s21, n21) = normal_on(a1, b1, load, 21);
            let (mut s84, n84) = normal_on(a1, b1, load, 84);
            let (mut s168, n168) = normal_on(a1, b1, load, 168);
            for (eta, phi) in [(0.0, 0.02), (0.0, 0.3), (0.0, 1.0), (1e-3, 1.0)] {
                let c = Creepage { longitudinal: 0.0, lateral: eta, spin: phi };
                let fnrm = f * load;
                let r = 2.0 * solve(&mut s168, &n168, c, SpinSlipPoint::ThreePoint).fy() / fnrm
                    - solve(&mut s84, &n84, c, SpinSlipPoint::ThreePoint).fy() / fnrm;
                let a = solve(&mut s21, &n21, c, SpinSlipPoint::SixthStep).fy() / fnrm - r;
                let b = solve(&mut s21, &n21, c, SpinSlipPoint::ThreePoint).fy() / fnrm - r;
                let d = dense_solve(s21.grid(), &STEEL, &n21.pressure, c, f, BEST, (hz.a, hz.b)).1
                    / fnrm
                    - r;
                println!(
                    "lattice,{name},{load},{eta:e},{phi},{:+.3},{:+.3},{:+.3},{r:.5}",
                    100.0 * a,
                    100.0 * b,
                    100.0 * d
                );
                sq += d * d;
                sq6 += a * a;
                sq3 += b * b;
                cnt += 1;
                worst = worst.max(d.abs());
            }
        }
    }
    let n = cnt as f64;
    println!(
        "lattice RMS %: sixth {:.3} three {:.3} cut {:.3} (max {:.3})",
        100.0 * (sq6 / n).sqrt(),
        100.0 * (sq3 / n).sqrt(),
        100.0 * (sq / n).sqrt(),
        100.0 * worst
    );
}
