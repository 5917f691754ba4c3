//! The normal problem on the cut cells of `cut_edges.rs` (a study option;
//! `docs/physics/spin-discretisation.md`, section "Cut cells in the normal problem").
//!
//! The whole-element normal solution ends every row at an element edge, and its end columns
//! carry the load of whole elements collocated at their centres. On the same contact elements
//! this solves the normal problem again with each row's first and last element cut at the edge
//! (cut or extended as in `cut_edges::extent`), the traction uniform over the cell and the
//! gap condition at the cell's collocation point:
//!
//! ```text
//! sum_b A33(x_a - c_b, y_a - y_b; h_b) p_b + h(x_a, y_a) = q,   sum_b A_b p_b = P,
//! ```
//!
//! A33 the closed form of `influence::coefficients` for cell b's rectangle (centre c_b, half
//! length h_b), q the approach, P the load. The edges come from the cells' own pressures (the
//! zero of the quadratic through p^2 at the last three collocation points, exact for Hertz
//! pressure sampled anywhere along a row), so cells and edges are solved together by a
//! fixed-point iteration, started from the whole-element solution's edges.
//!
//! The gap is not an input of the tangential problem; it is recovered from the whole-element
//! solution itself, h_i = q - u_i at the contact centres (the discrete normal problem holds
//! there with equality), and interpolated along the row (quadratic through the three nearest
//! contact centres of the run: exact for the quadratic gaps of the paper's profiles near the
//! contact point, second order otherwise). The contact set is the whole-element one: only the
//! end cells' extent changes.

use super::cut_edges::{clamp_edges, extent, runs, zero_beyond, Run};
use super::influence::{coefficients, Material};
use super::normal::NormalSolution;
use super::{ContactError, Grid};
use nalgebra::{DMatrix, DVector};

/// Fixed-point iterations of the edges before giving up.
const MAX_EDGE_ITERATIONS: usize = 400;
/// Edge change (fraction of an element) at which the iteration has converged.
const EDGE_TOL: f64 = 1e-9;

/// The cut normal solution: the runs with their edges, and per element the normal force over
/// A0 (`load[e] A0` is cell e's force; zero outside the contact).
pub(super) struct CutNormal {
    pub runs: Vec<Run>,
    pub load: Vec<f64>,
    /// Pressure of each cell (Pa), per element (read by the study and the tests).
    #[cfg_attr(not(test), allow(dead_code))]
    pub pressure: Vec<f64>,
    /// Fixed-point iterations of the edges (read by the study).
    #[cfg_attr(not(test), allow(dead_code))]
    pub iterations: usize,
}

/// Lagrange interpolation of the points (x, v) at x.
fn lagrange(pts: &[(f64, f64)], x: f64) -> f64 {
    let mut sum = 0.0;
    for (a, &(xa, va)) in pts.iter().enumerate() {
        let mut l = 1.0;
        for (b, &(xb, _)) in pts.iter().enumerate() {
            if a != b {
                l *= (x - xb) / (xa - xb);
            }
        }
        sum += l * va;
    }
    sum
}

/// The gap up to a constant, h_i = -u_i, at the contact centres of the whole-element solution.
pub(super) fn recovered_gap(g: &Grid, m: &Material, p3: &[f64]) -> Vec<f64> {
    let contact: Vec<usize> = (0..g.len()).filter(|&e| p3[e] > 0.0).collect();
    let mut h = vec![0.0; g.len()];
    for &a in &contact {
        let (xa, ya) = (g.x(a % g.nx), g.y(a / g.nx));
        let u: f64 = contact
            .iter()
            .map(|&b| {
                let (xb, yb) = (g.x(b % g.nx), g.y(b / g.nx));
                coefficients(xa - xb, ya - yb, 0.5 * g.dx, 0.5 * g.dy, m).a33 * p3[b]
            })
            .sum();
        h[a] = -u;
    }
    h
}

/// The gap of run `run` at x, from the three contact centres of the run nearest to x.
pub(super) fn gap_at(g: &Grid, h: &[f64], run: &Run, x: f64) -> f64 {
    let n = run.hi - run.lo + 1;
    let k = ((x - g.x(run.lo)) / g.dx).round().clamp(0.0, (n - 1) as f64) as usize + run.lo;
    let (a, b) = match n {
        1 => (run.lo, run.lo),
        2 => (run.lo, run.hi),
        _ => {
            let a = k.saturating_sub(1).clamp(run.lo, run.hi - 2);
            (a, a + 2)
        }
    };
    let pts: Vec<(f64, f64)> = (a..=b).map(|i| (g.x(i), h[run.j * g.nx + i])).collect();
    lagrange(&pts, x)
}

/// The cells' pressures for the given runs: the dense system of the module doc.
fn pressures(g: &Grid, m: &Material, runs: &[Run], h: &[f64], load: f64) -> Option<Vec<f64>> {
    let mut cells = Vec::new();
    for run in runs {
        for k in run.lo..=run.hi {
            let (l, r, x) = extent(g, run, k);
            cells.push((run.j * g.nx + k, x, g.y(run.j), 0.5 * (l + r), 0.5 * (r - l), run));
        }
    }
    let n = cells.len();
    let mut k = DMatrix::<f64>::zeros(n + 1, n + 1);
    let mut rhs = DVector::<f64>::zeros(n + 1);
    for (a, &(_, xa, ya, _, _, run)) in cells.iter().enumerate() {
        for (b, &(_, _, yb, cb, hb, _)) in cells.iter().enumerate() {
            k[(a, b)] = coefficients(xa - cb, ya - yb, hb, 0.5 * g.dy, m).a33;
        }
        k[(a, n)] = -1.0;
        rhs[a] = -gap_at(g, h, run, xa);
    }
    for (b, &(_, _, _, _, hb, _)) in cells.iter().enumerate() {
        k[(n, b)] = 2.0 * hb * g.dy;
    }
    rhs[n] = load;
    let sol = k.lu().solve(&rhs)?;
    let mut p = vec![0.0; g.len()];
    for (a, c) in cells.iter().enumerate() {
        p[c.0] = sol[a];
    }
    Some(p)
}

/// New edges of each run from the cells' pressures (the quadratic through p^2 at the last
/// three collocation points of each end).
fn edges_from(g: &Grid, runs: &[Run], p: &[f64]) -> Vec<Run> {
    runs.iter()
        .map(|run| {
            let n = (run.hi - run.lo + 1).min(3);
            let pt = |k: usize| (extent(g, run, k).2, p[run.j * g.nx + k].max(0.0).powi(2));
            let lead: Vec<(f64, f64)> = (run.hi + 1 - n..=run.hi).map(pt).collect();
            let trail: Vec<(f64, f64)> = (run.lo..run.lo + n).rev().map(pt).collect();
            let le = zero_beyond(&lead).unwrap_or(run.le);
            let te = zero_beyond(&trail).unwrap_or(run.te);
            let (te, le) = clamp_edges(g, run.lo, run.hi, te, le);
            Run { te, le, ..*run }
        })
        .collect()
}

/// The normal problem on cut cells (module doc), from the whole-element solution `normal`.
pub(super) fn solve(
    g: &Grid,
    m: &Material,
    normal: &NormalSolution,
) -> Result<CutNormal, ContactError> {
    let h = recovered_gap(g, m, &normal.pressure);
    let mut rs = runs(g, &normal.pressure);
    let singular = || ContactError::Singular("cut normal problem: singular matrix".to_string());
    for it in 1..=MAX_EDGE_ITERATIONS {
        let p = pressures(g, m, &rs, &h, normal.load).ok_or_else(singular)?;
        let next = edges_from(g, &rs, &p);
        let change = rs
            .iter()
            .zip(&next)
            .fold(0.0f64, |c, (a, b)| c.max((a.te - b.te).abs()).max((a.le - b.le).abs()));
        rs = next;
        if change <= EDGE_TOL * g.dx {
            let p = pressures(g, m, &rs, &h, normal.load).ok_or_else(singular)?;
            let a0 = g.element_area();
            let mut load = vec![0.0; g.len()];
            for run in &rs {
                for k in run.lo..=run.hi {
                    let (l, r, _) = extent(g, run, k);
                    let e = run.j * g.nx + k;
                    load[e] = p[e] * (r - l) * g.dy / a0;
                }
            }
            return Ok(CutNormal { runs: rs, load, pressure: p, iterations: it });
        }
    }
    Err(ContactError::NotConverged(format!(
        "cut normal problem: the edges did not settle in {MAX_EDGE_ITERATIONS} iterations"
    )))
}
