//! Active-set Newton solver of the tangential problem (steady and transient rolling), the
//! default behind [`super::ContactSolver::solve_tangential`].
//!
//! The idea is Kalker's KOMBI active set (Kalker 1990, ch. 3) with the slip tractions written
//! by their azimuth, as in Zhao, Vollebregt & Oosterlee ("A fast nonlinear conjugate gradient
//! based method for 3D frictional contact problems", Delft report 14-02, 2014), and the linear
//! systems solved by a Krylov method with FFT products in the spirit of Vollebregt's TangCG
//! (CONTACT user guide): with the stick set H and slip set S fixed,
//!   stick e in H: unknowns p_e (2), equations s_e = b_e + (K p)_e = 0;
//!   slip  e in S: p_e = g_e (cos th_e, sin th_e), one unknown th_e, equation t_perp . s_e = 0
//!                 (slip parallel to the traction: eq. 7), t = p_e / g_e, t_perp = (-t2, t1).
//! Newton's correction, with phi_e = g_e d th_e (traction units) and the basis q_k of unknown
//! k (the unit vectors for a stick element, t_perp for a slip element):
//!   sum_l q_k . K(e_k - e_l) q_l u_l + c_k u_k = -q_k . s_{e_k},  c_k = (-t . s_e) / g_e
//! (c_k, slip unknowns only, is the derivative of t_perp(th) . s by the rotation itself). The
//! system is solved by right-preconditioned restarted GMRES (Saad & Schultz, SIAM J. Sci.
//! Stat. Comput. 7, 1986) with one FFT product per iteration; the preconditioner is the exact
//! inverse of the Jacobian's blocks of one grid row (a line in the rolling direction, where
//! the steady-state kernel A(x) - A(x + dx) couples neighbours as strongly as an element to
//! itself), i.e. block Jacobi over the lines that the line Gauss-Seidel solves one by one.
//! After each step the active set is updated: a stick element over the static bound f p3
//! slips (traction scaled onto the kinetic disc), a slip element whose own local problem
//! (with the other elements fixed) sticks goes back to stick. Convergence: no element changed
//! between stick and slip on the exact slip, and either the last Newton step (traction units,
//! Pa) or the line-Jacobi correction M^-1 F (the estimate of the next step) at most a fifth
//! of it below `tolerance` times the largest |p_t| (the measure of the line Gauss-Seidel's
//! sweep change). After `MAX_NEWTON` iterations without convergence the caller falls back to
//! the line Gauss-Seidel, started from the current iterate.
//!
//! A cold start of steady rolling (all stick, zero traction) takes the full-stick Newton step
//! and then the simplified theory (FASTSIM, [`strip_start`]) for the active set. The stick
//! blocks' inverses depend on the stick columns of a line only (Toeplitz): the solver keeps
//! them across solves ([`StickInverses`]).
//!
//! Parts: `newton/gmres.rs` (the Krylov solver, hand-written because it is matrix-free and
//! keeps the basis' slip products, see its doc), `newton/line_blocks.rs` (the line-block
//! preconditioner and the inverse cache); the dense factorisations are `linalg.rs`'s.

use super::fft::Convolver;
use super::linalg::dot;
use super::tangential::{local_solve, self_influence, Solved, Step};
use super::window::TangKernel;
use super::{ContactError, Grid};
use gmres::{gmres, Krylov};
use line_blocks::LineFactor;
use line_blocks::StickInverses;

mod gmres;
mod line_blocks;

/// Newton iterations before the caller falls back to the line Gauss-Seidel.
pub(super) const MAX_NEWTON: usize = 40;
/// Largest relative residual of GMRES in a Newton step (inexact Newton forcing term).
const FORCING: f64 = 0.1;
/// The forcing term of a step expected to confirm convergence (its size is the measure).
const CHECK_FORCING: f64 = 0.3;
/// The smallest forcing term.
const MIN_FORCING: f64 = 0.05;
/// Largest rotation of a slip traction in one Newton step (rad).
const MAX_ROTATION: f64 = 1.0;

/// One unknown of the Newton system: element (grid index, column, line), basis vector q and
/// the rotation term c (zero for stick unknowns).
#[derive(Clone, Copy, Debug)]
struct Unknown {
    e: usize,
    i: usize,
    q: [f64; 2],
    c: f64,
    /// A slip unknown (rotation), else a stick traction component.
    slip: bool,
}

/// Work space of the Newton solver.
#[derive(Debug, Default)]
struct Work {
    unknowns: Vec<Unknown>,
    /// Unknown ranges [start, end) of the lines (block-Jacobi preconditioner blocks).
    blocks: Vec<(usize, usize)>,
    lus: Vec<LineFactor>,
    /// The stick flags of each line at its last factorisation.
    patterns: Vec<Vec<bool>>,
    scratch: Vec<f64>,
    dp1: Vec<f64>,
    dp2: Vec<f64>,
    w1: Vec<f64>,
    w2: Vec<f64>,
    /// GMRES vectors, kept between Newton steps (no allocation per iteration).
    gm: Krylov,
}

impl Work {
    /// The work space as a new one for a grid of `n` elements, its allocations kept: no line
    /// factors (a solve must not start from another solve's slip directions), the grid fields
    /// zero. The scratch and GMRES vectors are overwritten before they are read.
    fn reset(&mut self, n: usize) {
        self.unknowns.clear();
        self.blocks.clear();
        self.lus.clear();
        self.patterns.clear();
        for v in [&mut self.dp1, &mut self.dp2, &mut self.w1, &mut self.w2] {
            v.clear();
            v.resize(n, 0.0);
        }
    }
}

/// What the Newton solver keeps between the solves on one kernel: the stick line inverses
/// ([`StickInverses`]) and the work space, so that a solve allocates (almost) nothing. The
/// work space is reset at the start of each solve; the result does not depend on the solves
/// before (test `cached_line_inverses_leave_the_solution_bit_identical`).
#[derive(Debug, Default)]
pub(in crate::contact) struct Cache {
    inverses: StickInverses,
    work: Work,
    /// The slip change K Q u of a GMRES solution (two grid fields).
    ks: [Vec<f64>; 2],
    /// The Newton system's right-hand side, its solution and the line-Jacobi estimate.
    rhs: Vec<f64>,
    u: Vec<f64>,
    est: Vec<f64>,
}

/// Contact elements by line: (row j, grid indices in x order).
fn lines(g: &Grid, contact: &[bool]) -> Vec<Vec<usize>> {
    (0..g.ny)
        .map(|j| (0..g.nx).map(|i| j * g.nx + i).filter(|&e| contact[e]).collect())
        .filter(|l: &Vec<usize>| !l.is_empty())
        .collect()
}

impl Work {
    /// The unknowns of the current active set, line by line: slip directions t = p / |p|,
    /// slip traction magnitude the kinetic bound `gk`.
    fn build(
        &mut self,
        st: &Step,
        lines: &[Vec<usize>],
        stick: &[bool],
        p: [&[f64]; 2],
        s: [&[f64]; 2],
    ) {
        let g = st.grid;
        self.unknowns.clear();
        self.blocks.clear();
        for line in lines {
            let start = self.unknowns.len();
            for &e in line {
                let i = e % g.nx;
                if stick[e] {
                    self.unknowns.push(Unknown { e, i, q: [1.0, 0.0], c: 0.0, slip: false });
                    self.unknowns.push(Unknown { e, i, q: [0.0, 1.0], c: 0.0, slip: false });
                } else {
                    let norm = norm2(p[0][e], p[1][e]);
                    let t = [p[0][e] / norm, p[1][e] / norm];
                    let gm = st.bound_kinetic[e];
                    let ts = -(t[0] * s[0][e] + t[1] * s[1][e]);
                    self.unknowns.push(Unknown {
                        e,
                        i,
                        q: [-t[1], t[0]],
                        c: ts.max(0.0) / gm,
                        slip: true,
                    });
                }
            }
            self.blocks.push((start, self.unknowns.len()));
        }
    }

    /// Factorise the Jacobian's line blocks: q_k . K(i_k - i_l, 0) q_l + c_k delta_kl. A line
    /// whose stick flags did not change keeps its factors (of the previous slip directions:
    /// the preconditioner need not be exact).
    fn factor(
        &mut self,
        tk: &TangKernel,
        lines: &[Vec<usize>],
        stick: &[bool],
        cache: &mut StickInverses,
    ) -> Result<(), ContactError> {
        let k = &tk.k;
        if self.lus.len() != self.blocks.len() {
            self.lus.clear();
            self.patterns.clear();
        }
        for (li, &(a, b)) in self.blocks.iter().enumerate() {
            let same = self
                .patterns
                .get(li)
                .is_some_and(|pat| pat.iter().zip(&lines[li]).all(|(f, &e)| *f == stick[e]));
            if same {
                continue;
            }
            let lu = LineFactor::new(k, &self.unknowns[a..b], cache)?;
            let pattern = lines[li].iter().map(|&e| stick[e]).collect();
            if li < self.lus.len() {
                self.lus[li] = lu;
                self.patterns[li] = pattern;
            } else {
                self.lus.push(lu);
                self.patterns.push(pattern);
            }
        }
        Ok(())
    }

    /// v <- M^-1 v (block Jacobi over the lines).
    fn precondition(&mut self, v: &mut [f64]) {
        for (&(a, b), lu) in self.blocks.iter().zip(&self.lus) {
            lu.solve(&mut v[a..b], &mut self.scratch);
        }
    }

    /// out = J u: the traction change of u, its slip by one FFT product, projected on q.
    fn apply(&mut self, tk: &TangKernel, conv: &mut Convolver, u: &[f64], out: &mut [f64]) {
        // Q u. The unknowns cover the contact elements, one element's consecutively, in every
        // step of a solve, and dp1, dp2 are zero elsewhere (`reset`): the first unknown of an
        // element sets its entries, as the sum from zero (0.0 + a, the same bits as before
        // without zeroing the whole grid per product).
        let mut last = usize::MAX;
        for (un, &x) in self.unknowns.iter().zip(u) {
            let (a, b) = (un.q[0] * x, un.q[1] * x);
            if un.e == last {
                self.dp1[un.e] += a;
                self.dp2[un.e] += b;
            } else {
                self.dp1[un.e] = 0.0 + a;
                self.dp2[un.e] = 0.0 + b;
                last = un.e;
            }
        }
        tk.product(conv, &self.dp1, &self.dp2, &mut self.w1, &mut self.w2);
        for ((un, o), &x) in self.unknowns.iter().zip(out.iter_mut()).zip(u) {
            *o = un.q[0] * self.w1[un.e] + un.q[1] * self.w2[un.e] + un.c * x;
        }
    }
}

/// |(x, y)| without `hypot`'s overflow guard (several times slower): tractions (Pa) and
/// slips (m) here are far from the square root of the overflow and underflow limits.
#[inline]
fn norm2(x: f64, y: f64) -> f64 {
    (x * x + y * y).sqrt()
}

/// Update the active set from the slip s of the current tractions (see the module doc): a
/// stick element over the static bound slips (its traction scaled onto the kinetic disc), a
/// slip element whose local problem sticks goes back to stick with the local stick traction.
/// Returns whether any status changed and the largest traction change made (Pa).
fn update_active_set(
    st: &Step,
    d: [f64; 2],
    p: [&mut [f64]; 2],
    stick: &mut [bool],
    s: [&[f64]; 2],
) -> (bool, f64) {
    let [p1, p2] = p;
    let (mut changed, mut moved) = (false, 0.0f64);
    for e in 0..st.grid.len() {
        if !st.contact[e] {
            continue;
        }
        let (x, y) = (p1[e], p2[e]);
        if stick[e] {
            let t = norm2(x, y);
            if t > st.bound_static[e] {
                stick[e] = false;
                let sc = st.bound_kinetic[e] / t;
                p1[e] = sc * x;
                p2[e] = sc * y;
                changed = true;
            }
        } else {
            let gk = st.bound_kinetic[e];
            let sr = [s[0][e] - d[0] * x, s[1][e] - d[1] * y];
            let (q1, q2, sticks) = local_solve(sr, d, gk, gk);
            if sticks {
                stick[e] = true;
                p1[e] = q1;
                p2[e] = q2;
                changed = true;
            }
        }
        moved = moved.max(norm2(p1[e] - x, p2[e] - y));
    }
    (changed, moved)
}

/// The cold start's active set and tractions by Kalker's simplified theory (FASTSIM; Kalker,
/// Vehicle System Dynamics 11, 1982, 1-13): along each line from the leading edge (+x) the
/// stick traction grows by the rigid slip over a flexibility L, p_i = p_(i+1) - W_i / L, and
/// is cut to the kinetic bound where it exceeds the static one (slip). L1, L2 are not
/// Kalker's formulas but fitted by least squares to `p` on entry, the full-stick solution of
/// the real kernel: 1/L_c = sum R_c p_c / sum R_c^2, R_i = R_(i+1) - W_i. It only starts the
/// Newton iteration (whose active-set rules correct it). Returns false, with nothing
/// changed, when the fit is degenerate (no rigid slip, or a non-positive flexibility).
#[inline(never)]
fn strip_start(st: &Step, lines: &[Vec<usize>], p: [&mut [f64]; 2], stick: &mut [bool]) -> bool {
    let [p1, p2] = p;
    // Each line's contiguous segments, from the leading edge: `restart` at a segment's start.
    let restart = |e: usize, prev: Option<usize>| prev != Some(e + 1);
    let (mut rp, mut rr) = ([0.0f64; 2], [0.0f64; 2]);
    for line in lines {
        let (mut prev, mut r) = (None, [0.0f64; 2]);
        for &e in line.iter().rev() {
            if restart(e, prev) {
                r = [0.0, 0.0];
            }
            r = [r[0] - st.b1[e], r[1] - st.b2[e]];
            rp[0] += r[0] * p1[e];
            rp[1] += r[1] * p2[e];
            rr[0] += r[0] * r[0];
            rr[1] += r[1] * r[1];
            prev = Some(e);
        }
    }
    let total = rr[0] + rr[1];
    if total.is_nan() || total <= 0.0 {
        return false;
    }
    // A component without rigid slip borrows the other's flexibility.
    let fit = |c: usize| (rr[c] > 1e-6 * total).then(|| rp[c] / rr[c]);
    let (inv1, inv2) = match (fit(0), fit(1)) {
        (Some(a), Some(b)) => (a, b),
        (Some(a), None) => (a, a),
        (None, Some(b)) => (b, b),
        (None, None) => return false,
    };
    if !(inv1 > 0.0 && inv2 > 0.0 && inv1.is_finite() && inv2.is_finite()) {
        return false;
    }
    for line in lines {
        let (mut prev, mut q) = (None, [0.0f64; 2]);
        for &e in line.iter().rev() {
            if restart(e, prev) {
                q = [0.0, 0.0];
            }
            q = [q[0] - st.b1[e] * inv1, q[1] - st.b2[e] * inv2];
            let t = norm2(q[0], q[1]);
            stick[e] = t <= st.bound_static[e];
            if !stick[e] {
                let sc = st.bound_kinetic[e] / t;
                q = [q[0] * sc, q[1] * sc];
            }
            p1[e] = q[0];
            p2[e] = q[1];
            prev = Some(e);
        }
    }
    true
}

/// The start of a solve: nothing outside the contact; slip tractions scaled onto the kinetic
/// disc (a slip element without traction sticks).
fn project_start(st: &Step, p: [&mut [f64]; 2], stick: &mut [bool]) {
    let [p1, p2] = p;
    for e in 0..st.grid.len() {
        if !st.contact[e] {
            p1[e] = 0.0;
            p2[e] = 0.0;
            stick[e] = false;
        } else if !stick[e] {
            let t = norm2(p1[e], p2[e]);
            if t > 0.0 {
                let sc = st.bound_kinetic[e] / t;
                p1[e] *= sc;
                p2[e] *= sc;
            } else {
                stick[e] = true;
            }
        }
    }
}

/// The exact slip s = b + K p of the tractions (one FFT product).
fn exact_slip(
    tk: &TangKernel,
    conv: &mut Convolver,
    st: &Step,
    p: [&[f64]; 2],
    s: [&mut [f64]; 2],
) {
    let ([p1, p2], [s1, s2]) = (p, s);
    tk.product(conv, p1, p2, s1, s2);
    s1.iter_mut().zip(st.b1).for_each(|(a, b)| *a += b);
    s2.iter_mut().zip(st.b2).for_each(|(a, b)| *a += b);
}

/// The active set updated on the exact slip `s` (`update_active_set`), and `s` made exact
/// again if that moved a traction. Returns whether a status changed and the FFT products.
fn settle(
    tk: &TangKernel,
    conv: &mut Convolver,
    st: &Step,
    d: [f64; 2],
    p: [&mut [f64]; 2],
    stick: &mut [bool],
    s: [&mut [f64]; 2],
) -> (bool, usize) {
    let ([p1, p2], [s1, s2]) = (p, s);
    let (changed, moved) = update_active_set(st, d, [&mut *p1, &mut *p2], stick, [&*s1, &*s2]);
    if moved > 0.0 {
        exact_slip(tk, conv, st, [p1, p2], [s1, s2]);
        return (changed, 1);
    }
    (changed, 0)
}

/// Whether the next Newton step is small enough not to be taken: the line-preconditioned
/// residual M^-1 F (`est`, computed here from `rhs` = F) estimates it (traction units, the
/// convergence measure); near convergence it was found between 0.35 and 3 times the step
/// GMRES then takes (bench cases, 21 x 21). At or below a fifth of the tolerance the next step
/// is within it and need not be taken (the solution's error against a 1e-12 solve: at most
/// 0.33 tolerance on the bench cases, 0.07 with the step taken; test
/// `newton_stops_within_its_tolerance`).
fn next_step_within(work: &mut Work, rhs: &[f64], est: &mut Vec<f64>, tol: f64) -> bool {
    est.extend_from_slice(rhs);
    work.precondition(est);
    est.iter().fold(0.0f64, |a, b| a.max(b.abs())) <= tol / 5.0
}

/// The forcing term eta of an inexact Newton step, |F + J u| <= eta |F|: a loose solve while
/// the active set moves, then the reduction expected to bring the error to a third of the
/// tolerance (within limits; the last step only confirms convergence).
fn forcing(changed: bool, last_step: f64, tol: f64) -> f64 {
    if changed || !last_step.is_finite() {
        FORCING
    } else {
        (0.3 * tol / last_step).clamp(MIN_FORCING, CHECK_FORCING)
    }
}

/// Apply the Newton correction `u` of the unknowns of `work`: stick tractions move by u, slip
/// tractions turn by u / g (at most `MAX_ROTATION`) and sit on the kinetic disc. Returns the
/// largest traction change (Pa) and the largest deviation from the linear change Q u.
fn apply_correction(
    work: &Work,
    st: &Step,
    u: &[f64],
    stick: &[bool],
    p: [&mut [f64]; 2],
) -> (f64, f64) {
    let [p1, p2] = p;
    let mut last_step = 0.0f64;
    let mut off = 0.0f64;
    for (k, un) in work.unknowns.iter().enumerate() {
        let e = un.e;
        if stick[e] {
            p1[e] += un.q[0] * u[k];
            p2[e] += un.q[1] * u[k];
            last_step = last_step.max(u[k].abs());
        } else {
            let gk = st.bound_kinetic[e];
            let (x, y) = (p1[e], p2[e]);
            let a = (u[k] / gk).clamp(-MAX_ROTATION, MAX_ROTATION);
            let (sa, ca) = a.sin_cos();
            let sc = gk / norm2(x, y);
            let (nx, ny) = (sc * (ca * x - sa * y), sc * (sa * x + ca * y));
            let (dx, dy) = (nx - x, ny - y);
            last_step = last_step.max(norm2(dx, dy));
            off = off.max(norm2(dx - un.q[0] * u[k], dy - un.q[1] * u[k]));
            p1[e] = nx;
            p2[e] = ny;
        }
    }
    (last_step, off)
}

/// Solve one quasi-static step by the active-set Newton method; `p`, `stick` are the start
/// (warm or zero / all stick) and the result. Not converged in `MAX_NEWTON` iterations: the
/// iterate is left in `p`, `stick` for the fallback.
pub(super) fn solve(
    tk: &TangKernel,
    conv: &mut Convolver,
    st: &Step,
    p: [&mut [f64]; 2],
    stick: &mut [bool],
    tolerance: f64,
    cache: &mut Cache,
) -> Result<Solved, ContactError> {
    let [p1, p2] = p;
    let g = st.grid;
    let n = g.len();
    let Cache { inverses, work, ks: [ks1, ks2], rhs, u, est } = cache;
    let k = &tk.k;
    let d = self_influence(k)?;
    project_start(st, [&mut *p1, &mut *p2], stick);
    // A cold start of steady rolling: all stick at zero traction. After the full-stick
    // Newton step the strip theory (`strip_start`) sets the active set.
    let cold =
        st.steady && (0..n).all(|e| !st.contact[e] || (stick[e] && p1[e] == 0.0 && p2[e] == 0.0));
    let lines = lines(g, st.contact);
    work.reset(n);
    let (mut s1, mut s2) = (vec![0.0; n], vec![0.0; n]);
    // (Zeroed by each GMRES solve before use.)
    ks1.resize(n, 0.0);
    ks2.resize(n, 0.0);
    exact_slip(tk, conv, st, [p1, p2], [&mut s1, &mut s2]);
    let (mut changed, pr) =
        settle(tk, conv, st, d, [&mut *p1, &mut *p2], stick, [&mut s1, &mut s2]);
    let mut products = 1 + pr;
    // Whether s is the exact product b + K p (not updated by the linearised change).
    let mut exact = true;
    let gmax = st.bound_static.iter().cloned().fold(0.0, f64::max);
    est.clear();
    // Whether the estimate of the next Newton step (`next_step_within`) is within the
    // tolerance.
    let mut small = false;
    // The largest traction change of the last Newton step (Pa): the convergence measure.
    let mut last_step = f64::INFINITY;
    let mut steps = 0;
    loop {
        // The largest |p_t| as the root of the largest square (the root is correctly rounded
        // and monotone: the same value as the largest root, one root instead of n).
        let sq = p1.iter().zip(&*p2).map(|(x, y)| x * x + y * y).fold(0.0, f64::max);
        let pmax = sq.sqrt().max(1e-12 * gmax);
        let tol = tolerance * pmax;
        if !changed && (last_step <= tol || small) {
            if !exact {
                // Confirm on the exact slip.
                exact_slip(tk, conv, st, [p1, p2], [&mut s1, &mut s2]);
                products += 1;
                exact = true;
                small = false;
                let (c, pr) =
                    settle(tk, conv, st, d, [&mut *p1, &mut *p2], stick, [&mut s1, &mut s2]);
                changed = c;
                products += pr;
                continue;
            }
            for e in 0..n {
                if !st.contact[e] || stick[e] {
                    s1[e] = 0.0;
                    s2[e] = 0.0;
                }
            }
            return Ok(Solved { converged: true, iterations: steps, products, s1, s2 });
        }
        if steps == MAX_NEWTON {
            break;
        }
        work.build(st, &lines, stick, [p1, p2], [&s1, &s2]);
        work.factor(tk, &lines, stick, inverses)?;
        let m = work.unknowns.len();
        rhs.clear();
        rhs.extend(work.unknowns.iter().map(|un| -(un.q[0] * s1[un.e] + un.q[1] * s2[un.e])));
        est.clear();
        if !changed && last_step.is_finite() && next_step_within(work, rhs, est, tol) {
            small = true;
            continue;
        }
        steps += 1;
        let eta = forcing(changed, last_step, tol);
        let fnorm = dot(rhs, rhs).sqrt();
        u.resize(m, 0.0);
        let gi = gmres(
            work,
            tk,
            conv,
            rhs,
            u,
            [&mut *ks1, &mut *ks2],
            eta * fnorm,
            (!est.is_empty()).then_some(&est[..]),
        );
        products += gi;
        let off;
        (last_step, off) = apply_correction(work, st, u, stick, [&mut *p1, &mut *p2]);
        // The slip of the new tractions: linearised, unless they moved off the linear change.
        s1.iter_mut().zip(&*ks1).for_each(|(a, b)| *a += b);
        s2.iter_mut().zip(&*ks2).for_each(|(a, b)| *a += b);
        exact = false;
        if cold && steps == 1 && strip_start(st, &lines, [&mut *p1, &mut *p2], stick) {
            exact_slip(tk, conv, st, [p1, p2], [&mut s1, &mut s2]);
            products += 1;
            exact = true;
            changed = true;
            continue;
        }
        let (c, moved) = update_active_set(st, d, [&mut *p1, &mut *p2], stick, [&s1, &s2]);
        changed = c;
        if off.max(moved) > 0.1 * tol {
            exact_slip(tk, conv, st, [p1, p2], [&mut s1, &mut s2]);
            products += 1;
            exact = true;
        }
    }
    Ok(Solved { converged: false, iterations: steps, products, s1: Vec::new(), s2: Vec::new() })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strip_start_reproduces_fastsim_on_a_strip() {
        // Reference: Kalker's simplified theory worked by hand. A 6 x 3 grid, contact on
        // columns 1..=4 of rows 0 and 2 and on columns 1, 3, 4 of row 1 (two segments), rigid
        // slip W = (w1, w2) everywhere, bound g = 2.5 w1 / L1. Given p = R / L (the fit's
        // own model) the fit recovers 1/L1, 1/L2 and the stick traction k |W| / L at the k-th
        // element from the leading edge; where that exceeds g the traction is g times its
        // direction (slip). Tolerance 1e-12 relative (round-off).
        let g = Grid { nx: 6, ny: 3, dx: 1e-3, dy: 1e-3 };
        let contact: Vec<bool> = (0..g.len())
            .map(|e| {
                let (i, j) = (e % g.nx, e / g.nx);
                (1..=4).contains(&i) && !(j == 1 && i == 2)
            })
            .collect();
        let (w1, w2, inv1, inv2) = (2e-6, -1e-6, 3e11, 2e11);
        let bound = 2.5 * w1 * inv1;
        let bs = vec![bound; g.len()];
        let (b1, b2) = (vec![w1; g.len()], vec![w2; g.len()]);
        let st = Step {
            grid: &g,
            contact: &contact,
            bound_static: &bs,
            bound_kinetic: &bs,
            b1: &b1,
            b2: &b2,
            steady: true,
        };
        // k-th element from its segment's leading edge (1-based), 0 outside the contact.
        let rank = |e: usize| -> f64 {
            let (mut k, mut i) = (0, e % g.nx);
            while contact[e] && i < g.nx && contact[(e / g.nx) * g.nx + i] {
                k += 1;
                i += 1;
            }
            k as f64
        };
        let mut p1: Vec<f64> = (0..g.len()).map(|e| -rank(e) * w1 * inv1).collect();
        let mut p2: Vec<f64> = (0..g.len()).map(|e| -rank(e) * w2 * inv2).collect();
        let mut stick = contact.clone();
        assert!(strip_start(&st, &lines(&g, &contact), [&mut p1, &mut p2], &mut stick));
        for e in (0..g.len()).filter(|&e| contact[e]) {
            let q = [-rank(e) * w1 * inv1, -rank(e) * w2 * inv2];
            let t = q[0].hypot(q[1]);
            let (want, sticks) =
                if t <= bound { (q, true) } else { ([q[0] * bound / t, q[1] * bound / t], false) };
            assert_eq!(stick[e], sticks, "element {e}");
            for (got, w) in [(p1[e], want[0]), (p2[e], want[1])] {
                assert!((got - w).abs() <= 1e-12 * bound, "element {e}: {got} vs {w}");
            }
        }
        // Two slipping elements per full line (ranks 3 and 4), none in the short segments.
        assert_eq!(stick.iter().filter(|s| !**s).count() - (g.len() - 11), 4);
        // No rigid slip: degenerate fit, nothing changed.
        let zero = vec![0.0; g.len()];
        let st0 = Step { b1: &zero, b2: &zero, ..st };
        let before = p1.clone();
        assert!(!strip_start(&st0, &lines(&g, &contact), [&mut p1, &mut p2], &mut stick));
        assert_eq!(p1, before);
    }
}
