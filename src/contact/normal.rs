//! The normal contact problem, eqs. 4-6 of the paper with eq. 5's wear term:
//!   e_j = sum_i A33(j - i) p_i + (h_j + w_j - h_min) - q,   p_j >= 0,  e_j >= 0,  p_j e_j = 0,
//!   A0 sum_j p_j = P,
//! with h the undeformed gap, w the rail's accumulated wear depth, q the approach.
//! Solved by the projected conjugate gradient method with load constraint of Polonsky and Keer
//! (Wear 231, 1999, 206-219), the matrix product by FFT convolution.
//!
//! Hand-written rather than a library CG: Polonsky and Keer's iteration is not plain CG on a
//! fixed system. Each iteration projects onto p >= 0, lets penetrating elements enter the
//! contact set (and then restarts the conjugacy, delta = 0), rescales to the load P and
//! shifts the gap residual to zero mean over the set (the approach q as a multiplier); the
//! products are FFT convolutions on a window around the support, between them updated by a
//! sparse sum over the few clipped or entering elements.

use super::fft::Placement;
use super::window::{sub_kernel, window_convolver, Window};
use super::{ContactError, ContactSolver, Grid, GridEdge};

/// Elements of margin around the pressure's support in the window of the normal iteration.
const MARGIN: usize = 2;
use serde::{Deserialize, Serialize};

/// Solver controls.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct NormalOptions {
    /// Stop when A0 sum |p - p_old| / P < tolerance.
    pub tolerance: f64,
    /// Give up (error) after this many CG iterations.
    pub max_iterations: usize,
}

impl Default for NormalOptions {
    fn default() -> Self {
        NormalOptions { tolerance: 1e-8, max_iterations: 1000 }
    }
}

/// The solution of the normal problem.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NormalSolution {
    pub grid: Grid,
    /// Pressure p3 per element (Pa), `p[j * nx + i]`.
    pub pressure: Vec<f64>,
    /// Approach q (m), measured from first touch (the gap's minimum h_min).
    pub approach: f64,
    /// Total load P (N).
    pub load: f64,
    /// CG iterations used.
    pub iterations: usize,
}

impl NormalSolution {
    /// Whether element k carries pressure.
    pub fn in_contact(&self, k: usize) -> bool {
        self.pressure[k] > 0.0
    }
    /// Number of elements in contact.
    pub fn elements_in_contact(&self) -> usize {
        self.pressure.iter().filter(|p| **p > 0.0).count()
    }
    /// Contact area (m^2).
    pub fn contact_area(&self) -> f64 {
        self.elements_in_contact() as f64 * self.grid.element_area()
    }
    /// Maximum pressure (Pa).
    pub fn max_pressure(&self) -> f64 {
        self.pressure.iter().cloned().fold(0.0, f64::max)
    }
}

fn check_field(name: &str, f: &[f64], n: usize) -> Result<(), ContactError> {
    if f.len() != n {
        let m = format!("{name}: {} values given, the grid has {n} elements", f.len());
        return Err(ContactError::BadInput(m));
    }
    if let Some(k) = f.iter().position(|v| !v.is_finite()) {
        return Err(ContactError::BadInput(format!("{name}[{k}] = {}: must be finite", f[k])));
    }
    Ok(())
}

/// u += A33(. - k) c over the whole grid (the displacement of one element's pressure c).
fn add_normal_column(kern: &super::influence::Kernels, g: &Grid, k: usize, c: f64, u: &mut [f64]) {
    let (i, j) = ((k % g.nx) as isize, (k / g.nx) as isize);
    for jj in 0..g.ny {
        let base = kern.index(-i, jj as isize - j);
        let row = &kern.a33[base..base + g.nx];
        for (v, a) in u[jj * g.nx..(jj + 1) * g.nx].iter_mut().zip(row) {
            *v += a * c;
        }
    }
}

/// The mean of u + h over the contact set p > 0 (the approach q; nonempty set).
fn mean_gap(p: &[f64], u: &[f64], h: &[f64]) -> f64 {
    let (mut sum, mut nc) = (0.0, 0usize);
    for k in (0..p.len()).filter(|&k| p[k] > 0.0) {
        sum += u[k] + h[k];
        nc += 1;
    }
    sum / nc.max(1) as f64
}

impl ContactSolver {
    /// out = A33 * input inside window `win` (input read there only; output outside untouched):
    /// on the whole grid by the solver's convolver, otherwise on the window's convolver with
    /// the kernel's spectrum for the window size (built on first use, at most 8 kept).
    fn normal_product(&mut self, win: Window, input: &[f64], out: &mut [f64]) {
        let g = self.grid;
        if win == Window::full(&g) {
            self.conv.convolve(&self.normal_spectrum, input, out);
            return;
        }
        let conv = window_convolver(&mut self.window_convs, win);
        let dims = (win.w, win.h);
        let idx = match self.normal_spectra.iter().position(|(d, _)| *d == dims) {
            Some(k) => k,
            None => {
                let k = &self.kernels;
                let spec = conv.spectrum(&sub_kernel(k, &k.a33, win.w, win.h));
                if self.normal_spectra.len() >= 8 {
                    self.normal_spectra.remove(0);
                }
                self.normal_spectra.push((dims, spec));
                self.normal_spectra.len() - 1
            }
        };
        let at = Placement { stride: g.nx, i0: win.i0, j0: win.j0 };
        conv.convolve_placed(&self.normal_spectra[idx].1, input, out, at);
    }

    /// A cold start: the pressure shape of a Hertz contact on the gap `h` (minimum 0),
    /// p = C sqrt(max(0, h_c - h)), sized by one influence product: for a trial h_c0 (the gap
    /// value below which 30 % of the elements lie) u = A f of f = sqrt(max(0, h_c0 - h)) is
    /// fitted as u = alpha - beta h over f > 0 (least squares); inside a contact
    /// C u + h = const, so C = 1 / beta, while the load gives C_L = P / (A0 sum f). For a
    /// quadratic gap (Hertz, Johnson 1985 sec. 4.2) the contact grows like h_c, sum f like
    /// h_c^(3/2) and beta does not depend on h_c: C_L = 1 / beta at h_c = h_c0 (C_L beta)^(2/3).
    /// Only a start (the iteration then solves the actual problem); None when the fit fails.
    pub(super) fn hertz_like_start(&mut self, h: &[f64], load: f64) -> Option<Vec<f64>> {
        let g = self.grid;
        let a0 = g.element_area();
        // The 30 % quantile: the element a full sort would put there (a total order, so the
        // selection finds the same value without sorting).
        let mut sorted = h.to_vec();
        let q = (3 * sorted.len()) / 10;
        let hc0 = *sorted.select_nth_unstable_by(q, |a, b| a.total_cmp(b)).1;
        let shape = |hc: f64| -> Vec<f64> { h.iter().map(|&v| (hc - v).max(0.0).sqrt()).collect() };
        let f = shape(hc0);
        let mut u = vec![0.0; g.len()];
        self.conv.convolve(&self.normal_spectrum, &f, &mut u);
        // Least-squares slope of u against h over the trial contact.
        let (mut m, mut sh, mut su) = (0.0, 0.0, 0.0);
        for k in (0..g.len()).filter(|&k| f[k] > 0.0) {
            m += 1.0;
            sh += h[k];
            su += u[k];
        }
        let (hm, um) = (sh / m, su / m);
        let (mut cov, mut var) = (0.0, 0.0);
        for k in (0..g.len()).filter(|&k| f[k] > 0.0) {
            cov += (h[k] - hm) * (u[k] - um);
            var += (h[k] - hm) * (h[k] - hm);
        }
        let beta = -cov / var;
        let sum_f: f64 = f.iter().sum();
        let c_load = load / (a0 * sum_f);
        let hc = hc0 * (c_load * beta).powf(2.0 / 3.0);
        if !(m >= 4.0 && beta > 0.0 && hc.is_finite() && hc > 0.0) {
            return None;
        }
        let p = shape(hc);
        let total: f64 = p.iter().sum::<f64>() * a0;
        if total.is_nan() || total <= 0.0 {
            return None;
        }
        Some(p.iter().map(|v| v * load / total).collect())
    }

    /// The starting pressure: a previous solution on the same grid scaled to `load`, else
    /// the Hertz-like start, else uniform.
    fn start_pressure(&mut self, h: &[f64], load: f64, warm: Option<&NormalSolution>) -> Vec<f64> {
        let g = self.grid;
        let (n, a0) = (g.len(), g.element_area());
        match warm {
            Some(w) if w.grid == g && w.pressure.iter().any(|v| *v > 0.0) => {
                let s: f64 = w.pressure.iter().sum::<f64>() * a0;
                w.pressure.iter().map(|v| v * load / s).collect()
            }
            _ => self.hertz_like_start(h, load).unwrap_or_else(|| vec![load / (a0 * n as f64); n]),
        }
    }

    /// Solve the normal problem for undeformed gap `gap` (m), optional rail wear depth `wear` (m,
    /// added to the gap as in eq. 5) and total load `load` (N). `warm` (a previous solution on
    /// the same grid) is the starting pressure. Errors: bad input, non-convergence, or a contact
    /// patch reaching the edge of the grid (the grid is too small for the patch).
    pub fn solve_normal(
        &mut self,
        gap: &[f64],
        wear: Option<&[f64]>,
        load: f64,
        warm: Option<&NormalSolution>,
        opts: &NormalOptions,
    ) -> Result<NormalSolution, ContactError> {
        let g = self.grid;
        let n = g.len();
        let h = normal_gap(gap, wear, load, n)?;
        let a0 = g.element_area();
        let mut p = self.start_pressure(&h, load, warm);
        let mut u = vec![0.0; n];
        let mut r = vec![0.0; n];
        let mut t = vec![0.0; n];
        let mut gres = vec![0.0; n];
        let mut p_old = vec![0.0; n];
        let mut corrections: Vec<(usize, f64)> = Vec::new();
        // The products act on a window: the pressure's support grown by MARGIN elements (the
        // whole grid from a uniform cold start). Only elements inside may enter the contact; the
        // window follows the support (grown when the support nears its edge, shrunk when it
        // falls below 0.8 of its area), and at convergence a product over the whole grid
        // confirms that no element outside penetrates (else the iteration goes on over the
        // whole grid). Up to round-off the iterates are those of the whole-grid iteration.
        let full = Window::full(&g);
        let mut win = Window::around(&g, |k| p[k] > 0.0, MARGIN);
        let mut inside: Vec<bool> = (0..n).map(|k| win.has(k, g.nx)).collect();
        let mut u_valid = false;
        let mut g_old = 1.0;
        let mut delta = 0.0;
        let mut converged = false;
        let mut iterations = 0;
        for it in 0..opts.max_iterations {
            iterations = it + 1;
            // u = A p: by FFT at the start, every 8th iteration and after large set changes;
            // otherwise updated from the previous iteration (see below).
            if !u_valid || it % 8 == 0 {
                self.normal_product(win, &p, &mut u);
            }
            let (nc, gg) = centred_gap(&p, &u, &h, &inside, &mut gres);
            if nc == 0 {
                let m = "normal problem: contact set became empty".to_string();
                return Err(ContactError::NotConverged(m));
            }
            let beta = if it == 0 { 0.0 } else { delta * gg / g_old };
            for k in 0..n {
                t[k] = if p[k] > 0.0 { gres[k] + beta * t[k] } else { 0.0 };
            }
            g_old = gg;
            self.normal_product(win, &t, &mut r);
            let (gt, rt) = step_products(&p, &gres, &t, &r, nc);
            let Some(tau) = step_length((gg, gt, rt), &p, &u, nc, iterations)? else {
                converged = true;
                break;
            };
            let (total, overlap) =
                project_step(&mut p, &mut p_old, &t, &gres, &inside, tau, &mut corrections);
            delta = if overlap { 0.0 } else { 1.0 };
            let scale = load / (a0 * total);
            // A p_new = scale (A p - tau A t + A c), c the few clipped / entering elements:
            // a sparse direct sum instead of another FFT.
            // Each correction costs n operations, an FFT about 10 n log2 n: keep it sparse.
            u_valid = corrections.len() <= 24;
            let step = (tau, scale, &r[..], &corrections[..]);
            let change =
                rescale(&self.kernels, &g, step, (&mut p, &p_old), u_valid.then_some(&mut u));
            // Follow the support with the window (u is then recomputed on the new one).
            let want = Window::around(&g, |k| p[k] > 0.0, MARGIN);
            if !win.contains(&want) || 5 * want.w * want.h <= 4 * win.w * win.h {
                win = want;
                inside.iter_mut().enumerate().for_each(|(k, v)| *v = win.has(k, g.nx));
                u_valid = false;
            }
            // Polonsky-Keer measure: A0 sum |p - p_old| / P.
            if change * a0 / load < opts.tolerance {
                if win != full {
                    // Confirm over the whole grid: no penetration outside the window.
                    self.conv.convolve(&self.normal_spectrum, &p, &mut u);
                    let q = mean_gap(&p, &u, &h);
                    if (0..n).any(|k| !inside[k] && u[k] + h[k] < q) {
                        win = full;
                        inside.iter_mut().for_each(|v| *v = true);
                        u_valid = false;
                        continue;
                    }
                }
                converged = true;
                break;
            }
        }
        if !converged {
            return Err(ContactError::NotConverged(format!(
                "normal problem: no convergence to {:e} in {} iterations",
                opts.tolerance, opts.max_iterations
            )));
        }
        if win == full {
            // (Otherwise u is the whole-grid product of the confirmation above.)
            self.conv.convolve(&self.normal_spectrum, &p, &mut u);
        }
        let approach = mean_gap(&p, &u, &h);
        patch_on_grid(&g, &p)?;
        Ok(NormalSolution { grid: g, pressure: p, approach, load, iterations })
    }
}

/// The checked input of the normal problem as the gap of eq. 5, h_j + w_j - h_min (minimum
/// 0), from the undeformed gap, the optional rail wear depth and the load.
fn normal_gap(
    gap: &[f64],
    wear: Option<&[f64]>,
    load: f64,
    n: usize,
) -> Result<Vec<f64>, ContactError> {
    check_field("gap h", gap, n)?;
    if let Some(w) = wear {
        check_field("rail wear depth w", w, n)?;
    }
    if !(load.is_finite() && load > 0.0) {
        let m = format!("normal_force = {load} N: must be finite and > 0");
        return Err(ContactError::BadInput(m));
    }
    // Eq. 5: h_j + w_j - h_min.
    let mut h: Vec<f64> = match wear {
        Some(w) => gap.iter().zip(w).map(|(a, b)| a + b).collect(),
        None => gap.to_vec(),
    };
    let hmin = h.iter().cloned().fold(f64::INFINITY, f64::min);
    h.iter_mut().for_each(|v| *v -= hmin);
    Ok(h)
}

/// The gap residual u + h inside the window (zero outside), shifted to zero mean over the
/// current contact set p > 0 (the mean is the approach q). Returns the size of the set and
/// the residual's square sum g.g over it (zero for an empty set).
fn centred_gap(p: &[f64], u: &[f64], h: &[f64], inside: &[bool], gres: &mut [f64]) -> (usize, f64) {
    let mut sum = 0.0;
    let mut nc = 0usize;
    for k in 0..p.len() {
        gres[k] = if inside[k] { u[k] + h[k] } else { 0.0 };
        if p[k] > 0.0 {
            sum += gres[k];
            nc += 1;
        }
    }
    if nc == 0 {
        return (0, 0.0);
    }
    let gbar = sum / nc as f64;
    // g.g in the same pass, summed in the same order as a pass of its own.
    let mut gg = 0.0;
    for (v, &pk) in gres.iter_mut().zip(p) {
        *v -= gbar;
        if pk > 0.0 {
            gg += *v * *v;
        }
    }
    (nc, gg)
}

/// The products of the CG step length over the contact set (p > 0): g.t and (r - mean r).t,
/// r = A t, `nc` the set's size.
fn step_products(p: &[f64], gres: &[f64], t: &[f64], r: &[f64], nc: usize) -> (f64, f64) {
    let n = p.len();
    let rbar = (0..n).filter(|&k| p[k] > 0.0).map(|k| r[k]).sum::<f64>() / nc as f64;
    let (mut gt, mut rt) = (0.0, 0.0);
    for k in 0..n {
        if p[k] > 0.0 {
            gt += gres[k] * t[k];
            rt += (r[k] - rbar) * t[k];
        }
    }
    (gt, rt)
}

/// The CG step length tau = g.t / (r - mean r).t from (g.g, g.t, (r - mean r).t); None when
/// the residual g.g is zero (converged). A residual at round-off (a start that was already the
/// solution to machine precision, e.g. the Hertz-like start on a Hertzian gap) leaves t.At of
/// either sign near 1e-48: no step is left, so take none (tau = 0) and let the convergence
/// test (with its whole-grid check) decide. Anything larger is a real breakdown (error).
fn step_length(
    (gg, gt, rt): (f64, f64, f64),
    p: &[f64],
    u: &[f64],
    nc: usize,
    iterations: usize,
) -> Result<Option<f64>, ContactError> {
    if !(rt <= 0.0 || gg == 0.0) {
        return Ok(Some(gt / rt));
    }
    if gg == 0.0 {
        return Ok(None);
    }
    let umax = (0..p.len()).filter(|&k| p[k] > 0.0).map(|k| u[k].abs()).fold(0.0, f64::max);
    if gg > (1e-10 * umax).powi(2) * nc as f64 {
        return Err(ContactError::NotConverged(format!(
            "normal problem: CG breakdown at iteration {iterations} (t.At = {rt})"
        )));
    }
    Ok(Some(0.0))
}

/// The projected step p - tau t on the contact set, clipped at zero, and the elements inside
/// the window that penetrate outside the set let in with -tau g (`p_old` keeps p). The
/// clipped and entering elements' changes go to `corrections`. Returns the new total sum p
/// and whether an element entered.
fn project_step(
    p: &mut [f64],
    p_old: &mut [f64],
    t: &[f64],
    gres: &[f64],
    inside: &[bool],
    tau: f64,
    corrections: &mut Vec<(usize, f64)>,
) -> (f64, bool) {
    let mut overlap = false;
    let mut total = 0.0;
    corrections.clear();
    p_old.copy_from_slice(p);
    for k in 0..p.len() {
        if p[k] > 0.0 {
            let trial = p[k] - tau * t[k];
            if trial < 0.0 {
                corrections.push((k, -trial));
            }
            p[k] = trial.max(0.0);
        } else if inside[k] && gres[k] < 0.0 {
            // Penetration outside the contact set: let the element enter.
            p[k] = -tau * gres[k];
            corrections.push((k, p[k]));
            overlap = true;
        }
        total += p[k];
    }
    (total, overlap)
}

/// p <- scale p (to the load), and with `u` given u <- scale (u - tau r + A c) for the step
/// (tau, scale, r = A t, corrections c): the displacement of the new pressure without another
/// FFT product. Returns the change sum |p - p_old|. One pass over the grid where the sums and
/// the operations on each element are those of separate passes (the same bits).
fn rescale(
    kern: &super::influence::Kernels,
    g: &Grid,
    step: (f64, f64, &[f64], &[(usize, f64)]),
    (p, p_old): (&mut [f64], &[f64]),
    u: Option<&mut Vec<f64>>,
) -> f64 {
    let (tau, scale, r, corrections) = step;
    let mut change = 0.0;
    let Some(u) = u else {
        for (pk, &old) in p.iter_mut().zip(p_old) {
            *pk *= scale;
            change += (*pk - old).abs();
        }
        return change;
    };
    let fields = p.iter_mut().zip(p_old).zip(u.iter_mut().zip(r));
    if corrections.is_empty() {
        for ((pk, &old), (uk, &rk)) in fields {
            *pk *= scale;
            change += (*pk - old).abs();
            *uk = (*uk - tau * rk) * scale;
        }
        return change;
    }
    for ((pk, &old), (uk, &rk)) in fields {
        *pk *= scale;
        change += (*pk - old).abs();
        *uk -= tau * rk;
    }
    for &(k, c) in corrections {
        add_normal_column(kern, g, k, c, u);
    }
    u.iter_mut().for_each(|v| *v *= scale);
    change
}

/// The patch must not reach the edge of the grid: an element there with pressure is the
/// error `PatchOffGrid`.
fn patch_on_grid(g: &Grid, p: &[f64]) -> Result<(), ContactError> {
    for j in 0..g.ny {
        for i in 0..g.nx {
            let edge = i == 0 || j == 0 || i == g.nx - 1 || j == g.ny - 1;
            if edge && p[j * g.nx + i] > 0.0 {
                let edge =
                    if i == 0 || i == g.nx - 1 { GridEdge::Rolling } else { GridEdge::Lateral };
                return Err(ContactError::PatchOffGrid { i, j, edge });
            }
        }
    }
    Ok(())
}
