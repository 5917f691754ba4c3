//! Steady rolling with the row ends cut at the contact edge ([`SpinSlipPoint::ThreePointCutEdges`],
//! a study option; `docs/physics/spin-discretisation.md`, section "Cut edge elements").
//!
//! On the paper's grid the partial-slip spin error follows where each row's discrete contact
//! ends within an element: the contact is a set of whole elements, while the traction of the
//! continuous problem vanishes at the true edge x_le(y) (leading) and x_te(y) (trailing). This
//! scheme places both ends of every row at an edge estimated from the discrete pressure and
//! keeps the three-point transport difference of [`super::steady_slip::three_point_kernel`]
//! elsewhere:
//!
//! - Edge: along a row the Hertz pressure satisfies p^2 = p0^2 (1 - x^2 / a^2 - y^2 / b^2), a
//!   quadratic in x, so the zero of the quadratic through p^2 at the last three element centres
//!   is the edge (exact for sampled Hertz pressure, a local fit for any other patch; two
//!   centres: the straight line, one: the element's own edge). It is kept between the last
//!   loaded centre and the next centre, which the normal solution leaves out of contact.
//! - Cells: the row's first and last elements carry their traction uniformly over
//!   [x_te, x_i + dx/2] and [x_i - dx/2, x_le] (cut or extended), collocated at the centre of
//!   that interval; their traction bound f p3 A0 / A keeps the normal load of the element.
//! - Transport: the leading element's particle entered the contact at x_le, where the traction
//!   is zero, so its slip is the two-point difference over delta = x_le - x_I,
//!   S_I = (dx / delta) (delta w(x_I) + u(x_I) - u(x_le)) (scaled to one element; only its
//!   direction and zero enter Coulomb's law); every other element has the three-point one,
//!   S_I = dx w(x_I) + (3 u(x_I) - 4 u(x_I + dx) + u(x_I + 2 dx)) / 2, with the rigid slip
//!   w = (xi - phi y, eta + phi x) at its collocation point (Kalker 1990, section 2.4, for the
//!   discretised transport derivative).
//!
//! The influence of a cut cell is the closed form of `influence::coefficients` for its
//! rectangle, so the operator is no longer a convolution: it is assembled densely over the
//! contact and solved by a semismooth Newton method on the fixed-point form of Coulomb's law,
//! p = P(p - r S(p)), P the projection on the disc |p| <= f p3 (Alart and Curnier, Comput.
//! Methods Appl. Mech. Eng. 92, 1991), with dense LU. That is O(n^3) in the contact's element
//! count: meant for the paper's grid (about 170 elements), not for fine grids.

use super::influence::{coefficients, Material};
use super::normal::NormalSolution;
use super::tangential::{Creepage, Friction, Rolling, TangentialOptions, TangentialSolution};
use super::{ContactError, Grid};
use nalgebra::{DMatrix, DVector};

/// Newton iterations before giving up.
const MAX_NEWTON: usize = 100;

/// One element of the contact: collocation point, the rectangle its traction covers, the
/// transport stencil (offsets from the collocation point and weights) and the rigid-slip length.
struct Cell {
    e: usize,
    x: f64,
    y: f64,
    src_c: f64,
    src_h: f64,
    area: f64,
    bound: f64,
    stencil: Vec<(f64, f64)>,
    w_len: f64,
}

/// The zero of p^2 beyond centre `edge` of row `j`, from the quadratic through the centres
/// `inner2`, `inner1`, `edge` (None: fewer points given, or no root on the outer side).
fn quadratic_edge(g: &Grid, p: &[f64], j: usize, pts: &[usize]) -> Option<f64> {
    let q: Vec<(f64, f64)> = pts.iter().map(|&i| (g.x(i), p[j * g.nx + i].powi(2))).collect();
    zero_beyond(&q)
}

/// The zero beyond the last point of the quadratic (three points) or line (two) through
/// (x, q) points ordered from inside to the edge, q = p^2; None when there is none on the
/// outer side (a quadratic without one falls back to the line through its last two points).
pub(super) fn zero_beyond(pts: &[(f64, f64)]) -> Option<f64> {
    match *pts {
        [(x0, q0), (x1, q1), (x2, q2)] => {
            // Newton's divided differences: q(x) = q2 + t (d12 + c2 (t + x2 - x1)), t = x - x2.
            let d01 = (q1 - q0) / (x1 - x0);
            let d12 = (q2 - q1) / (x2 - x1);
            let c2 = (d12 - d01) / (x2 - x0);
            let (a, b, c) = (c2, d12 + c2 * (x2 - x1), q2);
            let side = (x2 - x1).signum();
            let roots = if a.abs() <= 1e-30 * b.abs() {
                vec![-c / b]
            } else {
                let disc = b * b - 4.0 * a * c;
                if disc < 0.0 {
                    return zero_beyond(&pts[1..]);
                }
                vec![(-b + disc.sqrt()) / (2.0 * a), (-b - disc.sqrt()) / (2.0 * a)]
            };
            let t = roots
                .into_iter()
                .filter(|t| t.is_finite() && t * side >= 0.0)
                .min_by(|s, t| s.abs().total_cmp(&t.abs()));
            t.map(|t| x2 + t).or_else(|| zero_beyond(&pts[1..]))
        }
        [(x1, q1), (x2, q2)] => (q1 > q2).then(|| x2 + (x2 - x1) * q2 / (q1 - q2)),
        _ => None,
    }
}

/// The edges (x_te, x_le) of the run lo..=hi of row j, each kept between the run's end centre
/// and the next centre outside.
pub(super) fn run_edges(g: &Grid, p: &[f64], j: usize, lo: usize, hi: usize) -> (f64, f64) {
    let dx = g.dx;
    let n = (hi - lo + 1).min(3);
    let lead: Vec<usize> = (hi + 1 - n..=hi).collect();
    let trail: Vec<usize> = (lo..lo + n).rev().collect();
    let le = quadratic_edge(g, p, j, &lead).unwrap_or(g.x(hi) + dx / 2.0);
    let te = quadratic_edge(g, p, j, &trail).unwrap_or(g.x(lo) - dx / 2.0);
    clamp_edges(g, lo, hi, te, le)
}

/// The edges kept between the run's end centres and the next centres outside.
pub(super) fn clamp_edges(g: &Grid, lo: usize, hi: usize, te: f64, le: f64) -> (f64, f64) {
    let (dx, tiny) = (g.dx, 1e-3 * g.dx);
    (te.clamp(g.x(lo) - dx, g.x(lo) - tiny), le.clamp(g.x(hi) + tiny, g.x(hi) + dx))
}

/// A run lo..=hi of contact elements in row j with its trailing and leading edges.
#[derive(Clone, Copy, Debug)]
pub(super) struct Run {
    pub j: usize,
    pub lo: usize,
    pub hi: usize,
    pub te: f64,
    pub le: f64,
}

/// The runs of the contact `p3 > 0`, row by row, with the edges of [`run_edges`].
pub(super) fn runs(g: &Grid, p3: &[f64]) -> Vec<Run> {
    let mut out = Vec::new();
    for j in 0..g.ny {
        let mut i = 0;
        while i < g.nx {
            if p3[j * g.nx + i] <= 0.0 {
                i += 1;
                continue;
            }
            let lo = i;
            while i + 1 < g.nx && p3[j * g.nx + i + 1] > 0.0 {
                i += 1;
            }
            let hi = i;
            let (te, le) = run_edges(g, p3, j, lo, hi);
            out.push(Run { j, lo, hi, te, le });
            i += 1;
        }
    }
    out
}

/// Element k of run r: the interval [l, r] its traction covers and its collocation point
/// (the interval's centre at the cut ends, the element centre elsewhere).
pub(super) fn extent(g: &Grid, run: &Run, k: usize) -> (f64, f64, f64) {
    let dx = g.dx;
    let l = if k == run.lo { run.te } else { g.x(k) - dx / 2.0 };
    let r = if k == run.hi { run.le } else { g.x(k) + dx / 2.0 };
    let x = if k == run.lo || k == run.hi { 0.5 * (l + r) } else { g.x(k) };
    (l, r, x)
}

/// The cells of the runs, leading elements first in each run; `load[e]` the normal force of
/// element e over A0 (the cell's traction bound is f load A0 / A).
fn cells(g: &Grid, runs: &[Run], load: &[f64], f: f64) -> Vec<Cell> {
    let (dx, a0) = (g.dx, g.element_area());
    let three = vec![(0.0, 1.5), (dx, -2.0), (2.0 * dx, 0.5)];
    let mut out = Vec::new();
    for run in runs {
        for k in (run.lo..=run.hi).rev() {
            let e = run.j * g.nx + k;
            let (l, r, x) = extent(g, run, k);
            let area = (r - l) * g.dy;
            let (stencil, w_len) = if k == run.hi {
                (vec![(0.0, 1.0), (run.le - x, -1.0)], run.le - x)
            } else {
                (three.clone(), dx)
            };
            let bound = f * load[e] * a0 / area;
            let (src_c, src_h) = (0.5 * (l + r), 0.5 * (r - l));
            out.push(Cell { e, x, y: g.y(run.j), src_c, src_h, area, bound, stencil, w_len });
        }
    }
    out
}

/// The dense operator M (2n x 2n, row-major, unknowns (p1, p2) per cell) and rigid slip w of
/// S = w + M p, each cell's rows scaled to one element (dx / its rigid-slip length).
fn operator(g: &Grid, m: &Material, cells: &[Cell], c: &Creepage) -> (Vec<f64>, Vec<f64>) {
    let m2 = 2 * cells.len();
    let mut mm = vec![0.0; m2 * m2];
    let mut w = vec![0.0; m2];
    for (a, ca) in cells.iter().enumerate() {
        let scale = g.dx / ca.w_len;
        w[2 * a] = scale * ca.w_len * (c.longitudinal - c.spin * ca.y);
        w[2 * a + 1] = scale * ca.w_len * (c.lateral + c.spin * ca.x);
        for (b, cb) in cells.iter().enumerate() {
            let (mut m11, mut m12, mut m22) = (0.0, 0.0, 0.0);
            for &(off, wt) in &ca.stencil {
                let co = coefficients(ca.x + off - cb.src_c, ca.y - cb.y, cb.src_h, 0.5 * g.dy, m);
                m11 += wt * co.a11;
                m12 += wt * co.a12;
                m22 += wt * co.a22;
            }
            mm[2 * a * m2 + 2 * b] = scale * m11;
            mm[2 * a * m2 + 2 * b + 1] = scale * m12;
            mm[(2 * a + 1) * m2 + 2 * b] = scale * m12;
            mm[(2 * a + 1) * m2 + 2 * b + 1] = scale * m22;
        }
    }
    (mm, w)
}

/// The slip S = w + M p.
fn slip(mm: &[f64], w: &[f64], p: &[f64]) -> Vec<f64> {
    let m2 = w.len();
    (0..m2).map(|r| w[r] + super::linalg::dot(&mm[r * m2..(r + 1) * m2], p)).collect()
}

/// The residual R = p - P(p - r S) per cell (r = 1 / the cell's mean self-influence) and,
/// when asked, its Jacobian I - P'(z) (I - r M); also the stick flags (|z| <= bound).
fn residual(
    mm: &[f64],
    w: &[f64],
    bound: &[f64],
    p: &[f64],
    jacobian: bool,
) -> (Vec<f64>, Option<DMatrix<f64>>, Vec<bool>) {
    let m2 = w.len();
    let s = slip(mm, w, p);
    let mut res = vec![0.0; m2];
    let mut stick = vec![false; m2 / 2];
    let mut jm = jacobian.then(|| DMatrix::<f64>::zeros(m2, m2));
    for a in 0..m2 / 2 {
        let r = 2.0 / (mm[2 * a * m2 + 2 * a] + mm[(2 * a + 1) * m2 + 2 * a + 1]);
        let z = [p[2 * a] - r * s[2 * a], p[2 * a + 1] - r * s[2 * a + 1]];
        let nz = z[0].hypot(z[1]);
        stick[a] = nz <= bound[a];
        let (proj, dp) = if stick[a] {
            (z, [[1.0, 0.0], [0.0, 1.0]])
        } else {
            let (k, u) = (bound[a] / nz, [z[0] / nz, z[1] / nz]);
            let d = [
                [k * (1.0 - u[0] * u[0]), -k * u[0] * u[1]],
                [-k * u[0] * u[1], k * (1.0 - u[1] * u[1])],
            ];
            ([k * z[0], k * z[1]], d)
        };
        res[2 * a] = p[2 * a] - proj[0];
        res[2 * a + 1] = p[2 * a + 1] - proj[1];
        if let Some(jm) = jm.as_mut() {
            for c in 0..2 {
                for col in 0..m2 {
                    let mut v = if col == 2 * a + c { 1.0 } else { 0.0 };
                    for (k, d) in dp[c].iter().enumerate() {
                        let own = if col == 2 * a + k { 1.0 } else { 0.0 };
                        v -= d * (own - r * mm[(2 * a + k) * m2 + col]);
                    }
                    jm[(2 * a + c, col)] = v;
                }
            }
        }
    }
    (res, jm, stick)
}

/// Semismooth Newton with backtracking on |R| from `p`; stops when the largest traction change
/// of a step is below `tol` times the largest |p| with the stick set unchanged. Returns the
/// Newton iterations (also the dense solver of `cut_edges_study`).
pub(super) fn newton(
    mm: &[f64],
    w: &[f64],
    bound: &[f64],
    p: &mut [f64],
    tol: f64,
) -> Result<usize, ContactError> {
    let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    let mut last_stick: Option<Vec<bool>> = None;
    for it in 1..=MAX_NEWTON {
        let (res, jm, stick) = residual(mm, w, bound, p, true);
        let r0 = norm(&res);
        let dp = jm
            .expect("asked for")
            .lu()
            .solve(&DVector::from_iterator(res.len(), res.iter().map(|v| -v)))
            .ok_or_else(|| {
                ContactError::Singular("cut edges: singular Newton matrix".to_string())
            })?;
        let mut t = 1.0;
        let q = loop {
            let q: Vec<f64> = p.iter().zip(dp.iter()).map(|(a, b)| a + t * b).collect();
            if norm(&residual(mm, w, bound, &q, false).0) < (1.0 - 1e-4 * t) * r0 || t < 1e-6 {
                break q;
            }
            t *= 0.5;
        };
        let change = q.iter().zip(p.iter()).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        let pmax = q.chunks(2).fold(0.0f64, |m, v| m.max(v[0].hypot(v[1])));
        p.copy_from_slice(&q);
        let settled = last_stick.as_ref() == Some(&stick);
        if (settled && change <= tol * pmax) || r0 == 0.0 {
            return Ok(it);
        }
        last_stick = Some(stick);
    }
    Err(ContactError::NotConverged(format!(
        "tangential problem (cut edges): semismooth Newton did not converge in {MAX_NEWTON} iterations"
    )))
}

/// Steady rolling on the cut-edge discretisation (module doc). The tractions returned are the
/// element's force over the nominal element area A0 (p A / A0), so that the force sums of
/// `TangentialSolution` hold; the slip is zero in the stick area.
pub(super) fn solve(
    solver: &super::ContactSolver,
    normal: &NormalSolution,
    creepage: &Creepage,
    friction: &Friction,
    rolling: &Rolling,
    warm: Option<&TangentialSolution>,
    opts: &TangentialOptions,
) -> Result<TangentialSolution, ContactError> {
    solve_with(solver, normal, creepage, friction, rolling, warm, opts, false)
}

/// [`solve`], with `cut_normal` the normal problem solved again on the cut cells
/// (`cut_edges_normal.rs`): the cells' edges and traction bounds are then that solution's, and
/// the pressure returned is its element force over A0.
#[allow(clippy::too_many_arguments)]
pub(super) fn solve_with(
    solver: &super::ContactSolver,
    normal: &NormalSolution,
    creepage: &Creepage,
    friction: &Friction,
    rolling: &Rolling,
    warm: Option<&TangentialSolution>,
    opts: &TangentialOptions,
    cut_normal: bool,
) -> Result<TangentialSolution, ContactError> {
    let (g, material) = (solver.grid(), solver.material());
    if friction.static_coefficient != friction.kinetic {
        return Err(ContactError::BadInput(
            "tangential options: spin_slip = ThreePointCutEdges takes one friction coefficient \
             (friction.static = friction.kinetic)"
                .to_string(),
        ));
    }
    let a0 = g.element_area();
    let (rs, load) = if cut_normal {
        let cn = super::cut_edges_normal::solve(g, material, normal)?;
        (cn.runs, cn.load)
    } else {
        (runs(g, &normal.pressure), normal.pressure.clone())
    };
    let cells = cells(g, &rs, &load, friction.kinetic);
    let (mm, w) = operator(g, material, &cells, creepage);
    let bound: Vec<f64> = cells.iter().map(|c| c.bound).collect();
    let mut p = vec![0.0; 2 * cells.len()];
    if let Some(ws) = warm.filter(|ws| ws.grid == *g) {
        for (a, c) in cells.iter().enumerate() {
            p[2 * a] = ws.px[c.e] * a0 / c.area;
            p[2 * a + 1] = ws.py[c.e] * a0 / c.area;
        }
    }
    let iterations = newton(&mm, &w, &bound, &mut p, opts.tolerance)?;
    let (_, _, stick_cells) = residual(&mm, &w, &bound, &p, false);
    let s = slip(&mm, &w, &p);
    let n = g.len();
    let (mut px, mut py, mut sx, mut sy) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let mut stick = vec![false; n];
    for (a, c) in cells.iter().enumerate() {
        px[c.e] = p[2 * a] * c.area / a0;
        py[c.e] = p[2 * a + 1] * c.area / a0;
        stick[c.e] = stick_cells[a];
        if !stick_cells[a] {
            sx[c.e] = s[2 * a];
            sy[c.e] = s[2 * a + 1];
        }
    }
    Ok(TangentialSolution {
        grid: *g,
        px,
        py,
        pressure: load,
        sx,
        sy,
        stick,
        step_length: g.dx,
        speed: rolling.speed,
        creepage: *creepage,
        sweeps: iterations,
        products: 0,
        steps: 1,
    })
}

/// Test support: the largest difference between the dense operator's entries of interior
/// cell pairs (target and source uncut, three-point target) and the convolution kernel `k`,
/// and the number of pairs compared.
#[cfg(test)]
pub(super) fn interior_check(
    g: &Grid,
    m: &Material,
    p3: &[f64],
    k: &super::influence::Kernels,
) -> (f64, usize) {
    let cells = cells(g, &runs(g, p3), p3, 0.3);
    let (mm, _) = operator(g, m, &cells, &Creepage { longitudinal: 0.0, lateral: 0.0, spin: 0.0 });
    let m2 = 2 * cells.len();
    let uncut = |c: &Cell| (c.src_h - 0.5 * g.dx).abs() <= 1e-15 && c.stencil.len() == 3;
    let (mut worst, mut count) = (0.0f64, 0);
    for (a, ca) in cells.iter().enumerate() {
        for (b, cb) in cells.iter().enumerate() {
            if !(uncut(ca) && uncut(cb)) {
                continue;
            }
            let (ia, ja) = ((ca.e % g.nx) as isize, (ca.e / g.nx) as isize);
            let (ib, jb) = ((cb.e % g.nx) as isize, (cb.e / g.nx) as isize);
            let idx = k.index(ia - ib, ja - jb);
            worst = worst
                .max((mm[2 * a * m2 + 2 * b] - k.a11[idx]).abs())
                .max((mm[2 * a * m2 + 2 * b + 1] - k.a12[idx]).abs())
                .max((mm[(2 * a + 1) * m2 + 2 * b + 1] - k.a22[idx]).abs());
            count += 1;
        }
    }
    (worst, count)
}
