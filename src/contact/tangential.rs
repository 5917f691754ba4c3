//! The tangential problem of rolling contact (the paper's eqs. 6-8, 11): given the pressure p3,
//! find tractions p_t = (p1, p2) on body 1 with
//!   slip  S_j = W_j + sum_i A(j - i) p_i - u'_j                                  (eq. 11)
//!   stick |p_t| <= f p3 and S = 0;  slip p_t = -f' p3 S / |S|                  (eq. 7)
//! where W_j is the rigid slip over one step dq (eq. 8):
//!   W1 = dq (xi - phi y),   W2 = dq (eta + phi (x + dq/6)),
//! its spin term evaluated a sixth of the step ahead of the element centre as in Vollebregt's
//! CONTACT (`steady_slip.rs`; `TangentialOptions::spin_slip` selects another point),
//! and u'_j the previous step's displacement difference at the same material particle, which
//! was at x_j + dq (the patch moves in +x). Transient rolling marches steps from rest; steady
//! rolling has u'(x) = u(x + dx) of the same solution (dq = dx), i.e. the kernel A(x) - A(x + dx)
//! (Kalker 1990, section 2.4: the discretised transport derivative).
//!
//! Solvers (`TangentialOptions::method`): by default the active-set Newton method with GMRES
//! and FFT products of `newton.rs` (equal bounds f = f'; it falls back to the line
//! Gauss-Seidel below, from its last iterate, if it does not converge in 40 iterations, and
//! hands f > f' to it: that solution depends on the iteration path). Both stop on the largest
//! traction change of an iteration (Newton step or sweep) below `tolerance` times the largest
//! |p_t| with no element changing between stick and slip.
//!
//! Line Gauss-Seidel with the friction-disc projection, in the spirit of Kalker's KOMBI
//! and Vollebregt's line-wise steady-state solver: each contact row (a line in the rolling
//! direction) is solved for its own tractions with the other rows fixed (active set: stick
//! elements by LU of the row matrix, slip elements by the exact local 2 x 2 disc problem). The
//! rows are taken in blocks of `row_block` rows: after each row its traction change is added to
//! the later rows of its block by kernel columns (SIMD-friendly row slices), and each block
//! starts from the exact slip s = b + K p by one FFT product. The iterates are those of the
//! plain sequential sweep (one block) up to round-off, at a cost per sweep of
//! (rows / B) FFT products plus elements * B * row length / 2 column updates instead of
//! elements^2 / 2. Convergence: the largest traction change of a sweep below
//! `tolerance` times the largest |p_t|, and no element changing between stick and slip;
//! more than `max_sweeps` sweeps is an error.

use super::fft::{Convolver, Placement, Spectrum2};
use super::influence::Kernels;
use super::normal::NormalSolution;
use super::steady_slip::{rigid_slip, SpinSlipPoint};
use super::{newton, ContactError, ContactSolver, Grid};
use serde::{Deserialize, Serialize};

/// Creepages (Kalker's definition: rigid slip velocity over rolling speed).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Creepage {
    /// xi, longitudinal (-).
    pub longitudinal: f64,
    /// eta, lateral (-).
    pub lateral: f64,
    /// phi, spin (1/m).
    pub spin: f64,
}

/// Coulomb friction (eq. 7): f in the stick area, f' in the slip area.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Friction {
    /// Static coefficient f.
    #[serde(rename = "static")]
    pub static_coefficient: f64,
    /// Kinetic coefficient f' (<= f).
    pub kinetic: f64,
}

impl Friction {
    pub fn validate(&self) -> Result<(), ContactError> {
        let (f, fk) = (self.static_coefficient, self.kinetic);
        if !(f.is_finite() && f > 0.0) {
            return Err(ContactError::BadInput(format!(
                "friction.static = {f}: must be finite and > 0"
            )));
        }
        if !(fk.is_finite() && fk > 0.0 && fk <= f) {
            return Err(ContactError::BadInput(format!(
                "friction.kinetic = {fk}: accepted range is 0 < f' <= friction.static = {f}"
            )));
        }
        Ok(())
    }
}

/// Steady-state or transient rolling.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum RollingMode {
    /// Steady state: step length equals the element size dx.
    Steady,
    /// Transient rolling from rest (zero traction): `steps` steps of `step_length` (m).
    Transient { steps: usize, step_length: f64 },
}

/// Rolling: speed V (m/s) and mode.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Rolling {
    pub speed: f64,
    pub mode: RollingMode,
}

impl Rolling {
    pub fn validate(&self) -> Result<(), ContactError> {
        if !(self.speed.is_finite() && self.speed > 0.0) {
            let m = format!("rolling.speed = {} m/s: must be finite and > 0", self.speed);
            return Err(ContactError::BadInput(m));
        }
        if let RollingMode::Transient { steps, step_length } = self.mode {
            if !(1..=100_000).contains(&steps) {
                let m = format!("rolling.steps = {steps}: accepted range is 1..=100000");
                return Err(ContactError::BadInput(m));
            }
            if !(step_length.is_finite() && step_length > 0.0) {
                return Err(ContactError::BadInput(format!(
                    "rolling.step_length = {step_length} m: must be finite and > 0"
                )));
            }
        }
        Ok(())
    }
}

/// The solver of the tangential problem.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum TangentialMethod {
    /// Active-set Newton with GMRES and FFT products (`newton.rs`); falls back to the line
    /// Gauss-Seidel, from its last iterate, if it does not converge.
    #[default]
    Newton,
    /// Line Gauss-Seidel with Anderson mixing (below).
    LineGaussSeidel,
}

/// Solver controls.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TangentialOptions {
    /// Stop when the largest traction change of a sweep (Newton: of a Newton step) is below
    /// tolerance * max |p_t| and no element changed between stick and slip.
    pub tolerance: f64,
    /// Give up (error) after this many Gauss-Seidel sweeps (per step in transient rolling;
    /// the Newton method's own limit is 40 iterations, then Gauss-Seidel takes over).
    pub max_sweeps: usize,
    /// Rows per block of the line Gauss-Seidel (0: chosen from an operation count, see
    /// `row_block_size`). Within a block a row's traction change is added to the later rows
    /// of the block by dense kernel columns; the next block starts from the exact slip by one
    /// FFT product. Every block size gives the same iterates (up to round-off).
    #[serde(default)]
    pub row_block: usize,
    /// The solver; both stop on the same measure (see `tolerance`).
    #[serde(default)]
    pub method: TangentialMethod,
    /// Where the spin part of the rigid slip is evaluated within a rolling step (see
    /// `steady_slip.rs`); the default is CONTACT's x + dq / 6.
    #[serde(default)]
    pub spin_slip: SpinSlipPoint,
}

impl Default for TangentialOptions {
    fn default() -> Self {
        TangentialOptions {
            tolerance: 1e-5,
            max_sweeps: 1000,
            row_block: 0,
            method: TangentialMethod::Newton,
            spin_slip: SpinSlipPoint::default(),
        }
    }
}

/// The solution of the tangential problem (the last step in transient rolling).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TangentialSolution {
    pub grid: Grid,
    /// Tractions p1, p2 on body 1 (Pa).
    pub px: Vec<f64>,
    pub py: Vec<f64>,
    /// Pressure p3 (Pa), copied from the normal solution.
    pub pressure: Vec<f64>,
    /// Slip S1, S2 over the last step (m), eq. 11; zero outside the contact.
    pub sx: Vec<f64>,
    pub sy: Vec<f64>,
    /// Element in contact and sticking.
    pub stick: Vec<bool>,
    /// Step length dq (m): dx in steady rolling.
    pub step_length: f64,
    /// Rolling speed V (m/s).
    pub speed: f64,
    /// Creepages of the solve.
    pub creepage: Creepage,
    /// Iterations used, summed over the steps: Newton iterations or Gauss-Seidel sweeps
    /// (including the sweeps of a fallback to Gauss-Seidel).
    pub sweeps: usize,
    /// Influence products by FFT used, summed over the steps.
    #[serde(default)]
    pub products: usize,
    /// Steps rolled (1 in steady rolling).
    pub steps: usize,
}

/// An element's own influence (A11, A22 at offset 0): the diagonal D of the local problems.
pub(super) fn self_influence(k: &Kernels) -> Result<[f64; 2], ContactError> {
    let c0 = k.index(0, 0);
    let d = [k.a11[c0], k.a22[c0]];
    if !(d[0] > 0.0 && d[1] > 0.0) {
        return Err(ContactError::Singular(format!(
            "tangential problem: non-positive diagonal influence ({}, {})",
            d[0], d[1]
        )));
    }
    Ok(d)
}

/// Rows of the contact area: (row j, first i, last i).
fn contact_rows(g: &Grid, contact: &[bool]) -> Vec<(usize, usize, usize)> {
    let mut rows = Vec::new();
    for j in 0..g.ny {
        let row = &contact[j * g.nx..(j + 1) * g.nx];
        if let (Some(lo), Some(hi)) = (row.iter().position(|c| *c), row.iter().rposition(|c| *c)) {
            rows.push((j, lo, hi));
        }
    }
    rows
}

/// Rows per block of the line Gauss-Seidel that minimise the operation count of one sweep:
/// (rows / B) FFT products of `fft_flops` each plus the dense column updates within blocks,
/// about 8 flops per element pair, elements * (B / 2) * mean row length pairs:
/// B = sqrt(2 rows c F / (8 elements mean_len)), clamped to 1..=rows. The factor c = 1.5
/// weighs the FFT's operations against the vectorised column updates; it was read off
/// instruction counts (valgrind callgrind) of the 61 x 61 bench case, whose minimum lies at
/// B = 20 (1.13e9 instructions per solve, against 1.50e9 unblocked and 1.24e9 at B = 10).
/// The block size changes the cost only, never the result.
fn row_block_size(rows: usize, elements: usize, fft_flops: f64) -> usize {
    if rows == 0 || elements == 0 {
        return 1;
    }
    const FFT_WEIGHT: f64 = 1.5;
    let mean_len = elements as f64 / rows as f64;
    let b =
        (2.0 * rows as f64 * FFT_WEIGHT * fft_flops / (8.0 * elements as f64 * mean_len)).sqrt();
    (b.round() as usize).clamp(1, rows)
}

/// s += K(. - J) d over the contact rows, J = (i, j); K the 2 x 2 tangential kernel.
#[allow(clippy::too_many_arguments)]
fn add_column(
    k: &Kernels,
    rows: &[(usize, usize, usize)],
    i: usize,
    j: usize,
    d1: f64,
    d2: f64,
    s1: &mut [f64],
    s2: &mut [f64],
) {
    let (nx, ny) = (k.nx, k.ny);
    for &(jj, lo, hi) in rows {
        let len = hi - lo + 1;
        let base = (jj + ny - 1 - j) * k.width + (lo + nx - 1 - i);
        let (k11, k12, k22) =
            (&k.a11[base..base + len], &k.a12[base..base + len], &k.a22[base..base + len]);
        let start = jj * nx + lo;
        let (r1, r2) = (&mut s1[start..start + len], &mut s2[start..start + len]);
        for ((((u, v), a), b), c) in r1.iter_mut().zip(r2.iter_mut()).zip(k11).zip(k12).zip(k22) {
            *u += a * d1 + b * d2;
            *v += b * d1 + c * d2;
        }
    }
}

/// The local problem of one element: minimise over the disc |p| <= g with slip
/// s = sr + D p, D = diag(d1, d2) > 0. Stick if |D^-1 sr| <= g_stick, else slip on the disc of
/// radius g (|p| = g, p = -g s/|s|): s_k = sr_k sigma / (sigma + g d_k) with sigma = |s| the
/// root of sum sr_k^2 / (sigma + g d_k)^2 = 1 (Newton from sigma = 0, monotone).
/// Returns (p1, p2, stick).
pub(super) fn local_solve(
    sr: [f64; 2],
    d: [f64; 2],
    g_stick: f64,
    g_slip: f64,
) -> (f64, f64, bool) {
    let pst = [-sr[0] / d[0], -sr[1] / d[1]];
    if pst[0] * pst[0] + pst[1] * pst[1] <= g_stick * g_stick {
        return (pst[0], pst[1], true);
    }
    let g = g_slip;
    if g <= 0.0 {
        return (0.0, 0.0, false);
    }
    // Start left of the root: at sigma = |sr| - g max(d) every term has denominator <= |sr|,
    // so the sum is >= 1 (exact for d1 = d2).
    let mut sigma = ((sr[0] * sr[0] + sr[1] * sr[1]).sqrt() - g * d[0].max(d[1])).max(0.0);
    // Newton from the left of the root of a convex decreasing function: monotone; quadratic
    // convergence, 1e-13 relative is reached in a handful of steps.
    for _ in 0..60 {
        let (a, b) = (sigma + g * d[0], sigma + g * d[1]);
        let (qa, qb) = (sr[0] / a, sr[1] / b);
        let psi = qa * qa + qb * qb - 1.0;
        let dpsi = -2.0 * (qa * qa / a + qb * qb / b);
        let step = psi / dpsi;
        sigma -= step;
        if step.abs() <= 1e-13 * sigma.abs() || psi <= 0.0 {
            break;
        }
    }
    let sigma = sigma.max(0.0);
    (-g * sr[0] / (sigma + g * d[0]), -g * sr[1] / (sigma + g * d[1]), false)
}

/// Dot product with four independent partial sums (the compiler may then use SIMD lanes and
/// need not wait for each addition; a strict left-to-right sum is latency bound).
#[inline]
pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for k in 0..4 {
            acc[k] += x[k] * y[k];
        }
    }
    let tail: f64 = ra.iter().zip(rb).map(|(x, y)| x * y).sum();
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// Dense LU factorisation with partial pivoting of a small row matrix (n x n, row-major).
#[derive(Clone, Debug)]
pub(super) struct Lu {
    n: usize,
    a: Vec<f64>,
    piv: Vec<usize>,
    /// 1 / U_cc.
    inv_diag: Vec<f64>,
}

/// Partial pivoting: the row r >= c of the n x n row-major matrix `a` with the largest
/// |a[r][c]|; an error naming `what` when that is zero or not finite (singular).
pub(super) fn pivot(a: &[f64], n: usize, c: usize, what: &str) -> Result<usize, ContactError> {
    let (mut best, mut big) = (c, a[c * n + c].abs());
    for r in c + 1..n {
        if a[r * n + c].abs() > big {
            best = r;
            big = a[r * n + c].abs();
        }
    }
    if big == 0.0 || !big.is_finite() {
        return Err(ContactError::Singular(format!("tangential problem: singular {what}")));
    }
    Ok(best)
}

impl Lu {
    pub(super) fn factor(mut a: Vec<f64>, n: usize) -> Result<Lu, ContactError> {
        let mut piv = vec![0; n];
        for c in 0..n {
            let best = pivot(&a, n, c, "row matrix")?;
            piv[c] = best;
            if best != c {
                for k in 0..n {
                    a.swap(c * n + k, best * n + k);
                }
            }
            let inv = 1.0 / a[c * n + c];
            for r in c + 1..n {
                let l = a[r * n + c] * inv;
                a[r * n + c] = l;
                if l != 0.0 {
                    for k in c + 1..n {
                        a[r * n + k] -= l * a[c * n + k];
                    }
                }
            }
        }
        let inv_diag = (0..n).map(|c| 1.0 / a[c * n + c]).collect();
        Ok(Lu { n, a, piv, inv_diag })
    }

    #[allow(clippy::needless_range_loop)]
    pub(super) fn solve(&self, b: &mut [f64]) {
        let n = self.n;
        // P A = L U with whole rows swapped in `factor`: permute b, then two substitutions by
        // row dot products (contiguous).
        for c in 0..n {
            b.swap(c, self.piv[c]);
        }
        for r in 1..n {
            let v = dot(&self.a[r * n..r * n + r], &b[..r]);
            b[r] -= v;
        }
        for c in (0..n).rev() {
            let v = dot(&self.a[c * n + c + 1..(c + 1) * n], &b[c + 1..]);
            b[c] = (b[c] - v) * self.inv_diag[c];
        }
    }
}

/// Factorisations of one row's stick set, reused while the set does not change.
#[derive(Clone, Debug, Default)]
struct RowCache {
    stick_set: Vec<usize>,
    lu: Option<(Lu, Lu)>,
    /// Scratch of `solve_row`.
    rhs1: Vec<f64>,
    rhs2: Vec<f64>,
    h: Vec<usize>,
}

/// One contact row of the line solver: element columns and friction bounds.
struct Row<'a> {
    /// Columns i of the row's contact elements.
    cols: &'a [usize],
    /// Row matrices B11(i_a - i_b, 0) and B22 (A12 vanishes within a row).
    b11: &'a [f64],
    b22: &'a [f64],
    g_static: &'a [f64],
    g_kinetic: &'a [f64],
}

/// Solve the Coulomb problem of one row with the other rows' tractions fixed:
/// s = r + B_row p, |p| <= g. Active-set iterations: stick elements solved exactly by LU,
/// stick elements over the bound moved to slip, slip elements updated by the exact local
/// element solution (direction and re-sticking). p, stick in/out (row-local).
#[allow(clippy::too_many_arguments)]
fn solve_row(
    row: &Row,
    r: [&[f64]; 2],
    d: [f64; 2],
    p1: &mut [f64],
    p2: &mut [f64],
    stick: &mut [bool],
    cache: &mut RowCache,
    eps: f64,
) -> Result<(), ContactError> {
    let m = row.cols.len();
    let mut rhs1 = std::mem::take(&mut cache.rhs1);
    let mut rhs2 = std::mem::take(&mut cache.rhs2);
    let mut h = std::mem::take(&mut cache.h);
    rhs1.resize(m, 0.0);
    rhs2.resize(m, 0.0);
    // A few active-set passes per row and sweep: the outer sweeps finish the job.
    for _inner in 0..4 {
        h.clear();
        h.extend((0..m).filter(|&a| stick[a]));
        if !h.is_empty() {
            if cache.lu.is_none() || cache.stick_set != h {
                let nh = h.len();
                let mut m11 = vec![0.0; nh * nh];
                let mut m22 = vec![0.0; nh * nh];
                for (x, &a) in h.iter().enumerate() {
                    for (y, &b) in h.iter().enumerate() {
                        m11[x * nh + y] = row.b11[a * m + b];
                        m22[x * nh + y] = row.b22[a * m + b];
                    }
                }
                cache.lu = Some((Lu::factor(m11, nh)?, Lu::factor(m22, nh)?));
                cache.stick_set.clear();
                cache.stick_set.extend_from_slice(&h);
            }
            let (lu11, lu22) = cache.lu.as_ref().expect("factorised above");
            for (x, &a) in h.iter().enumerate() {
                let (mut v1, mut v2) = (-r[0][a], -r[1][a]);
                for b in 0..m {
                    if !stick[b] {
                        v1 -= row.b11[a * m + b] * p1[b];
                        v2 -= row.b22[a * m + b] * p2[b];
                    }
                }
                rhs1[x] = v1;
                rhs2[x] = v2;
            }
            lu11.solve(&mut rhs1[..h.len()]);
            lu22.solve(&mut rhs2[..h.len()]);
            for (x, &a) in h.iter().enumerate() {
                p1[a] = rhs1[x];
                p2[a] = rhs2[x];
            }
        }
        let mut changed = false;
        for &a in &h {
            let t = (p1[a] * p1[a] + p2[a] * p2[a]).sqrt();
            if t > row.g_static[a] {
                stick[a] = false;
                let sc = row.g_kinetic[a] / t;
                p1[a] *= sc;
                p2[a] *= sc;
                changed = true;
            }
        }
        for a in 0..m {
            if stick[a] {
                continue;
            }
            let (mut s1, mut s2) = (r[0][a], r[1][a]);
            for b in 0..m {
                s1 += row.b11[a * m + b] * p1[b];
                s2 += row.b22[a * m + b] * p2[b];
            }
            let sr = [s1 - d[0] * p1[a], s2 - d[1] * p2[a]];
            let (q1, q2, st) = local_solve(sr, d, row.g_kinetic[a], row.g_kinetic[a]);
            if st || (q1 - p1[a]).abs() + (q2 - p2[a]).abs() > eps {
                changed = true;
            }
            stick[a] = st;
            p1[a] = q1;
            p2[a] = q2;
        }
        if !changed {
            break;
        }
    }
    cache.rhs1 = rhs1;
    cache.rhs2 = rhs2;
    cache.h = h;
    Ok(())
}

/// The bounding box of the contact area (columns i0..i0 + w, rows j0..j0 + h): the tangential
/// products need tractions and slip there only, so they are convolutions on this window,
/// zero-padded to (2 w - 1) x (2 h - 1) or more instead of (2 nx - 1) x (2 ny - 1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Window {
    pub(crate) i0: usize,
    pub(crate) j0: usize,
    pub(crate) w: usize,
    pub(crate) h: usize,
}

impl Window {
    /// The bounding box of `contact` on grid `g` (the whole grid when nothing is in contact).
    pub(crate) fn of(g: &Grid, contact: &[bool]) -> Window {
        Window::around(g, |e| contact[e], 0)
    }

    /// The bounding box of the elements e with `inside(e)`, grown by `margin` elements on
    /// every side and clipped to the grid (the whole grid when there are none).
    pub(crate) fn around(g: &Grid, inside: impl Fn(usize) -> bool, margin: usize) -> Window {
        let (mut i0, mut i1, mut j0, mut j1) = (g.nx, 0, g.ny, 0);
        for j in 0..g.ny {
            for i in 0..g.nx {
                if inside(j * g.nx + i) {
                    i0 = i0.min(i);
                    i1 = i1.max(i);
                    j0 = j0.min(j);
                    j1 = j1.max(j);
                }
            }
        }
        if i0 > i1 {
            return Window::full(g);
        }
        let (i0, j0) = (i0.saturating_sub(margin), j0.saturating_sub(margin));
        let (i1, j1) = ((i1 + margin).min(g.nx - 1), (j1 + margin).min(g.ny - 1));
        Window { i0, j0, w: i1 - i0 + 1, h: j1 - j0 + 1 }
    }

    /// The whole grid.
    pub(crate) fn full(g: &Grid) -> Window {
        Window { i0: 0, j0: 0, w: g.nx, h: g.ny }
    }

    /// Whether `other` lies inside this window.
    pub(crate) fn contains(&self, other: &Window) -> bool {
        other.i0 >= self.i0
            && other.j0 >= self.j0
            && other.i0 + other.w <= self.i0 + self.w
            && other.j0 + other.h <= self.j0 + self.h
    }

    /// Whether grid element e of a grid with rows of `nx` lies inside.
    pub(crate) fn has(&self, e: usize, nx: usize) -> bool {
        let (i, j) = (e % nx, e / nx);
        i >= self.i0 && i < self.i0 + self.w && j >= self.j0 && j < self.j0 + self.h
    }
}

/// The offsets -(w-1)..=w-1, -(h-1)..=h-1 of a kernel stored over a larger grid (row length
/// `k.width`), in the layout `Convolver::spectrum` reads for a w x h convolver.
pub(crate) fn sub_kernel(k: &Kernels, field: &[f64], w: usize, h: usize) -> Vec<f64> {
    let mut out = Vec::with_capacity((2 * w - 1) * (2 * h - 1));
    for dj in -(h as isize - 1)..h as isize {
        let base = k.index(-(w as isize - 1), dj);
        out.extend_from_slice(&field[base..base + 2 * w - 1]);
    }
    out
}

/// A tangential kernel (k11, k12, k22) with the spectra of its window sizes, built on demand.
#[derive(Clone, Debug)]
pub(crate) struct KernelSet {
    pub(crate) k: Kernels,
    spectra: Vec<((usize, usize), Spectrum2)>,
}

impl KernelSet {
    pub(crate) fn new(k: Kernels) -> Self {
        KernelSet { k, spectra: Vec::new() }
    }

    /// The kernel on window `win`, with the spectrum of the window's size computed once on
    /// `conv`, the window's convolver (at most 8 sizes are kept).
    pub(crate) fn on(
        &mut self,
        conv: &mut Convolver,
        win: Window,
    ) -> Result<TangKernel<'_>, ContactError> {
        let (w, h) = conv.dims();
        if (w, h) != (win.w, win.h) {
            return Err(ContactError::BadInput(format!(
                "tangential problem: a {w} x {h} convolver for a {} x {} window",
                win.w, win.h
            )));
        }
        let i = match self.spectra.iter().position(|(d, _)| *d == (w, h)) {
            Some(i) => i,
            None => {
                let k = &self.k;
                let s: Vec<_> = [&k.a11, &k.a12, &k.a22]
                    .iter()
                    .map(|f| conv.spectrum(&sub_kernel(k, f, w, h)))
                    .collect();
                if self.spectra.len() >= 8 {
                    self.spectra.remove(0);
                }
                self.spectra.push(((w, h), Spectrum2::new([&s[0], &s[1], &s[2]])));
                self.spectra.len() - 1
            }
        };
        Ok(TangKernel { k: &self.k, spec: &self.spectra[i].1, win })
    }
}

/// A tangential kernel on the contact window: products by FFT on the window's convolver.
#[derive(Clone, Copy, Debug)]
pub(crate) struct TangKernel<'a> {
    pub(crate) k: &'a Kernels,
    spec: &'a Spectrum2,
    win: Window,
}

impl TangKernel<'_> {
    /// out = K p (exact, by FFT) inside the window, zero outside; p is read inside the window
    /// only (it vanishes outside the contact). `conv` is the window's convolver.
    pub(super) fn product(
        &self,
        conv: &mut Convolver,
        p1: &[f64],
        p2: &[f64],
        out1: &mut [f64],
        out2: &mut [f64],
    ) {
        out1.iter_mut().for_each(|v| *v = 0.0);
        out2.iter_mut().for_each(|v| *v = 0.0);
        let at = Placement { stride: self.k.nx, i0: self.win.i0, j0: self.win.j0 };
        conv.convolve2_placed(self.spec, [p1, p2], [out1, out2], at);
    }

    /// out = b + K p (exact, by FFT).
    fn apply(
        &self,
        conv: &mut Convolver,
        b: [&[f64]; 2],
        p: [&[f64]; 2],
        out1: &mut [f64],
        out2: &mut [f64],
    ) {
        self.product(conv, p[0], p[1], out1, out2);
        out1.iter_mut().zip(b[0]).for_each(|(o, v)| *o += v);
        out2.iter_mut().zip(b[1]).for_each(|(o, v)| *o += v);
    }
}

/// Anderson acceleration (type II, Walker & Ni, SIAM J. Numer. Anal. 49, 2011) of the sweep
/// map x -> G(x): x_new = G(x) - dG gamma, gamma = argmin |f - dF gamma|, f = G(x) - x,
/// over the last `depth` differences.
struct Anderson {
    depth: usize,
    df: Vec<Vec<f64>>,
    dg: Vec<Vec<f64>>,
    last: Option<(Vec<f64>, Vec<f64>)>,
}

impl Anderson {
    fn new(depth: usize) -> Self {
        Anderson { depth, df: Vec::new(), dg: Vec::new(), last: None }
    }

    fn reset(&mut self) {
        self.df.clear();
        self.dg.clear();
        self.last = None;
    }

    /// Given x and g = G(x), return the accelerated iterate (or g itself).
    fn step(&mut self, x: &[f64], g: &[f64]) -> Vec<f64> {
        let f: Vec<f64> = g.iter().zip(x).map(|(a, b)| a - b).collect();
        if let Some((lf, lg)) = self.last.take() {
            self.df.push(f.iter().zip(&lf).map(|(a, b)| a - b).collect());
            self.dg.push(g.iter().zip(&lg).map(|(a, b)| a - b).collect());
            if self.df.len() > self.depth {
                self.df.remove(0);
                self.dg.remove(0);
            }
        }
        self.last = Some((f.clone(), g.to_vec()));
        let m = self.df.len();
        if m == 0 {
            return g.to_vec();
        }
        // Normal equations (m <= depth, small), Tikhonov-regularised.
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        let mut a = vec![0.0; m * m];
        let mut r = vec![0.0; m];
        for i in 0..m {
            for j in 0..m {
                a[i * m + j] = dot(&self.df[i], &self.df[j]);
            }
            r[i] = dot(&self.df[i], &f);
        }
        let trace: f64 = (0..m).map(|i| a[i * m + i]).sum();
        if trace.is_nan() || trace <= 0.0 {
            return g.to_vec();
        }
        for i in 0..m {
            a[i * m + i] += 1e-10 * trace;
        }
        let gamma = match Lu::factor(a, m) {
            Ok(lu) => {
                lu.solve(&mut r);
                r
            }
            Err(_) => return g.to_vec(),
        };
        let mut out = g.to_vec();
        for (i, gi) in gamma.iter().enumerate() {
            for (o, d) in out.iter_mut().zip(&self.dg[i]) {
                *o -= gi * d;
            }
        }
        out
    }
}

/// Solve one quasi-static step: s = b + K p over the contact, Coulomb's law (eq. 7).
/// Line Gauss-Seidel: each contact row (a line in the rolling direction) is solved exactly
/// for its own tractions (`solve_row`). The lines are needed for steady rolling: the kernel
/// A(x) - A(x + dx) couples an element to its upstream neighbour as strongly as to itself, so
/// element-wise Gauss-Seidel diverges, while the line iteration contracts (spectral radius 0.31
/// for 21 x 21 and 0.44 for 41 x 41 elements in a circle, measured on the linear full-stick
/// problem). Each sweep starts from the exact slip s = b + K p (FFT); within the sweep a row's
/// traction change is added to the rows still to come. Sweeps are accelerated by Anderson
/// mixing, the mixed tractions projected back onto the friction discs. Returns (sweeps, FFT
/// products, S1, S2).
#[allow(clippy::too_many_arguments)]
fn gauss_seidel(
    tk: &TangKernel,
    conv: &mut Convolver,
    g: &Grid,
    contact: &[bool],
    bound_static: &[f64],
    bound_kinetic: &[f64],
    b1: &[f64],
    b2: &[f64],
    p1: &mut [f64],
    p2: &mut [f64],
    stick: &mut [bool],
    opts: &TangentialOptions,
) -> Result<(usize, usize, Vec<f64>, Vec<f64>), ContactError> {
    let k = &tk.k;
    let rows = contact_rows(g, contact);
    let mut products = 0;
    let n = g.len();
    let (mut s1, mut s2) = (vec![0.0; n], vec![0.0; n]);
    for e in 0..n {
        if !contact[e] {
            p1[e] = 0.0;
            p2[e] = 0.0;
            stick[e] = false;
        }
    }
    let d = self_influence(k)?;
    // Per-row data.
    struct RowData {
        j: usize,
        cols: Vec<usize>,
        b11: Vec<f64>,
        b22: Vec<f64>,
        gs: Vec<f64>,
        gk: Vec<f64>,
        idx: Vec<usize>,
        cache: RowCache,
        scratch: RowScratch,
    }
    #[derive(Default)]
    struct RowScratch {
        old1: Vec<f64>,
        old2: Vec<f64>,
        old_st: Vec<bool>,
        r1: Vec<f64>,
        r2: Vec<f64>,
        q1: Vec<f64>,
        q2: Vec<f64>,
        st: Vec<bool>,
    }
    let mut rd: Vec<RowData> = rows
        .iter()
        .map(|&(j, lo, hi)| {
            let cols: Vec<usize> = (lo..=hi).filter(|&i| contact[j * g.nx + i]).collect();
            let m = cols.len();
            let (mut b11, mut b22) = (vec![0.0; m * m], vec![0.0; m * m]);
            for (a, &ia) in cols.iter().enumerate() {
                for (b, &ib) in cols.iter().enumerate() {
                    let idx = k.index(ia as isize - ib as isize, 0);
                    b11[a * m + b] = k.a11[idx];
                    b22[a * m + b] = k.a22[idx];
                }
            }
            let gs = cols.iter().map(|&i| bound_static[j * g.nx + i]).collect();
            let gk = cols.iter().map(|&i| bound_kinetic[j * g.nx + i]).collect();
            let idx = cols.iter().map(|&i| j * g.nx + i).collect();
            let scratch = RowScratch {
                old1: vec![0.0; m],
                old2: vec![0.0; m],
                old_st: vec![false; m],
                r1: vec![0.0; m],
                r2: vec![0.0; m],
                q1: vec![0.0; m],
                q2: vec![0.0; m],
                st: vec![false; m],
            };
            RowData { j, cols, b11, b22, gs, gk, idx, cache: RowCache::default(), scratch }
        })
        .collect();
    // The contact elements in row order: the unknowns of the acceleration.
    let elems: Vec<usize> =
        rd.iter().flat_map(|r| r.cols.iter().map(move |&i| r.j * g.nx + i)).collect();
    let gather = |p1: &[f64], p2: &[f64]| -> Vec<f64> {
        elems.iter().flat_map(|&e| [p1[e], p2[e]]).collect()
    };
    let gmax = bound_static.iter().cloned().fold(0.0, f64::max);
    let traction_scale = |p1: &[f64], p2: &[f64]| {
        let m = p1.iter().zip(p2).map(|(a, b)| a * a + b * b).fold(0.0, f64::max).sqrt();
        m.max(1e-12 * gmax)
    };
    let mut tol = opts.tolerance * traction_scale(p1, p2);
    let mut accel = Anderson::new(5);
    let mut last_change = f64::INFINITY;
    let nrows = rd.len();
    let block = match opts.row_block {
        0 => row_block_size(nrows, elems.len(), conv.flops_per_product()),
        b => b.min(nrows.max(1)),
    };
    for sweep in 1..=opts.max_sweeps {
        tk.apply(conv, [b1, b2], [p1, p2], &mut s1, &mut s2);
        products += 1;
        let x = gather(p1, p2);
        let mut status_changed = false;
        for ri in 0..nrows {
            if ri > 0 && ri % block == 0 {
                // A new block: the exact slip of the current tractions, as the dense updates of
                // the rows before would have left it.
                tk.apply(conv, [b1, b2], [p1, p2], &mut s1, &mut s2);
                products += 1;
            }
            let row = &mut rd[ri];
            let m = row.cols.len();
            let j = row.j;
            let sc = &mut row.scratch;
            let idx = &row.idx;
            for (a, &e) in idx.iter().enumerate() {
                sc.old1[a] = p1[e];
                sc.old2[a] = p2[e];
                sc.old_st[a] = stick[e];
            }
            // r = s - B_row p_row.
            for a in 0..m {
                let (mut v1, mut v2) = (s1[idx[a]], s2[idx[a]]);
                let (r11, r22) = (&row.b11[a * m..(a + 1) * m], &row.b22[a * m..(a + 1) * m]);
                for b in 0..m {
                    v1 -= r11[b] * sc.old1[b];
                    v2 -= r22[b] * sc.old2[b];
                }
                sc.r1[a] = v1;
                sc.r2[a] = v2;
            }
            sc.q1.copy_from_slice(&sc.old1);
            sc.q2.copy_from_slice(&sc.old2);
            sc.st.copy_from_slice(&sc.old_st);
            let (r1, r2, q1, q2, st, old1, old2, old_st) = (
                &sc.r1, &sc.r2, &mut sc.q1, &mut sc.q2, &mut sc.st, &sc.old1, &sc.old2, &sc.old_st,
            );
            let view = Row {
                cols: &row.cols,
                b11: &row.b11,
                b22: &row.b22,
                g_static: &row.gs,
                g_kinetic: &row.gk,
            };
            solve_row(&view, [r1, r2], d, q1, q2, st, &mut row.cache, tol)?;
            let later = &rows[ri + 1..((ri / block + 1) * block).min(nrows)];
            for a in 0..m {
                let e = idx[a];
                let (d1, d2) = (q1[a] - old1[a], q2[a] - old2[a]);
                if st[a] != old_st[a] {
                    status_changed = true;
                }
                stick[e] = st[a];
                if d1 != 0.0 || d2 != 0.0 {
                    p1[e] = q1[a];
                    p2[e] = q2[a];
                    add_column(k, later, row.cols[a], j, d1, d2, &mut s1, &mut s2);
                }
            }
        }
        let gx = gather(p1, p2);
        let max_change = (0..elems.len())
            .map(|a| (gx[2 * a] - x[2 * a]).powi(2) + (gx[2 * a + 1] - x[2 * a + 1]).powi(2))
            .fold(0.0, f64::max)
            .sqrt();
        let converged = max_change <= tol && !status_changed;
        tol = opts.tolerance * traction_scale(p1, p2);
        if converged {
            let (mut t1, mut t2) = (vec![0.0; n], vec![0.0; n]);
            tk.apply(conv, [b1, b2], [p1, p2], &mut t1, &mut t2);
            for e in 0..n {
                if !contact[e] || stick[e] {
                    t1[e] = 0.0;
                    t2[e] = 0.0;
                }
            }
            return Ok((sweep, products + 1, t1, t2));
        }
        // Safeguard: restart the acceleration when the sweep change grows.
        if max_change > 10.0 * last_change {
            accel.reset();
        }
        last_change = max_change;
        let xn = accel.step(&x, &gx);
        for (a, &e) in elems.iter().enumerate() {
            let (mut v1, mut v2) = (xn[2 * a], xn[2 * a + 1]);
            let bound = if stick[e] { bound_static[e] } else { bound_kinetic[e] };
            let t = (v1 * v1 + v2 * v2).sqrt();
            if t > bound {
                v1 *= bound / t;
                v2 *= bound / t;
            }
            p1[e] = v1;
            p2[e] = v2;
        }
    }
    Err(ContactError::NotConverged(format!(
        "tangential problem: line Gauss-Seidel did not converge to {:e} in {} sweeps",
        opts.tolerance, opts.max_sweeps
    )))
}

/// Solve one quasi-static step s = b + K p, Coulomb's law, by `opts.method`: the active-set
/// Newton (`newton.rs`, falling back to the line Gauss-Seidel from its last iterate if it does
/// not converge) or the line Gauss-Seidel. Returns (iterations, products, S1, S2).
#[allow(clippy::too_many_arguments)]
fn solve_step(
    tk: &TangKernel,
    conv: &mut Convolver,
    st: &newton::Step,
    p: [&mut [f64]; 2],
    stick: &mut [bool],
    opts: &TangentialOptions,
    inverses: &mut newton::StickInverses,
) -> Result<(usize, usize, Vec<f64>, Vec<f64>), ContactError> {
    let [p1, p2] = p;
    let (mut iterations, mut products) = (0, 0);
    // With f > f' the solution depends on the iteration path (a band of stick/slip splits
    // satisfies eq. 7): the line Gauss-Seidel, whose results the earlier figures are, decides.
    let single_bound = st.bound_static == st.bound_kinetic;
    if opts.method == TangentialMethod::Newton && single_bound {
        let r = newton::solve(tk, conv, st, p1, p2, stick, opts.tolerance, inverses)?;
        if r.converged {
            return Ok((r.iterations, r.products, r.s1, r.s2));
        }
        iterations = r.iterations;
        products = r.products;
    }
    let (sw, pr, s1, s2) = gauss_seidel(
        tk,
        conv,
        st.grid,
        st.contact,
        st.bound_static,
        st.bound_kinetic,
        st.b1,
        st.b2,
        p1,
        p2,
        stick,
        opts,
    )?;
    Ok((iterations + sw, products + pr, s1, s2))
}

/// The convolver of a window's size from the solver's cache (built on first use; at most 8
/// sizes are kept, the oldest dropped).
pub(crate) fn window_convolver(
    cache: &mut Vec<((usize, usize), Convolver)>,
    win: Window,
) -> &mut Convolver {
    let dims = (win.w, win.h);
    let idx = match cache.iter().position(|(d, _)| *d == dims) {
        Some(k) => k,
        None => {
            if cache.len() >= 8 {
                cache.remove(0);
            }
            cache.push((dims, Convolver::new(win.w, win.h)));
            cache.len() - 1
        }
    };
    &mut cache[idx].1
}

impl ContactSolver {
    /// Steady-state kernel A(x) - A(x + dx), built once per solver.
    fn ensure_steady_kernels(&mut self) {
        if self.steady.is_none() {
            let dx = self.grid.dx;
            let sh = self.shifted_kernels(dx).k.clone();
            let k = self.kernels.minus(&sh);
            self.steady = Some(KernelSet::new(k));
        }
    }

    /// Steady-state kernel of the three-point transport difference, built once per solver.
    fn ensure_three_point_kernels(&mut self) {
        if self.steady_three_point.is_none() {
            let dx = self.grid.dx;
            let a1 = self.shifted_kernels(dx).k.clone();
            let a2 = self.shifted_kernels(2.0 * dx).k.clone();
            let k = super::steady_slip::three_point_kernel(&self.kernels, &a1, &a2);
            self.steady_three_point = Some(KernelSet::new(k));
        }
    }

    /// The unshifted kernel A with spectra (transient rolling).
    fn ensure_plain_kernels(&mut self) {
        if self.plain.is_none() {
            self.plain = Some(KernelSet::new(self.kernels.clone()));
        }
    }

    /// Solve the tangential problem on the contact of `normal` for `creepage`, `friction` and
    /// `rolling`. `warm`: a previous solution on the same grid as the start (steady rolling).
    pub fn solve_tangential(
        &mut self,
        normal: &NormalSolution,
        creepage: &Creepage,
        friction: &Friction,
        rolling: &Rolling,
        warm: Option<&TangentialSolution>,
        opts: &TangentialOptions,
    ) -> Result<TangentialSolution, ContactError> {
        friction.validate()?;
        rolling.validate()?;
        let g = self.grid;
        if normal.grid != g {
            return Err(ContactError::BadInput(
                "tangential problem: the normal solution is on a different grid".to_string(),
            ));
        }
        for (name, v) in [
            ("longitudinal", creepage.longitudinal),
            ("lateral", creepage.lateral),
            ("spin", creepage.spin),
        ] {
            if !v.is_finite() {
                return Err(ContactError::BadInput(format!(
                    "creepage.{name} = {v}: must be finite"
                )));
            }
        }
        let n = g.len();
        let contact: Vec<bool> = normal.pressure.iter().map(|p| *p > 0.0).collect();
        let win = Window::of(&g, &contact);
        let bs: Vec<f64> =
            normal.pressure.iter().map(|p| friction.static_coefficient * p).collect();
        let bk: Vec<f64> = normal.pressure.iter().map(|p| friction.kinetic * p).collect();
        let rigid = |dq: f64| rigid_slip(&g, creepage, dq, opts.spin_slip);
        // The step's data; b1, b2 (the right-hand side) are set per step.
        let base = newton::Step {
            grid: &g,
            contact: &contact,
            bound_static: &bs,
            bound_kinetic: &bk,
            b1: &[],
            b2: &[],
            steady: false,
        };
        let (mut p1, mut p2) = (vec![0.0; n], vec![0.0; n]);
        let mut stick = contact.clone();
        if let Some(w) = warm {
            if w.grid == g {
                p1.copy_from_slice(&w.px);
                p2.copy_from_slice(&w.py);
                stick.copy_from_slice(&w.stick);
            }
        }
        let (s1, s2, step_length, sweeps, products, steps) = match rolling.mode {
            RollingMode::Steady if opts.spin_slip == SpinSlipPoint::ThreePointCutEdges => {
                return super::cut_edges::solve(
                    self, normal, creepage, friction, rolling, warm, opts,
                );
            }
            RollingMode::Steady => {
                let three = opts.spin_slip.three_point();
                if three {
                    self.ensure_three_point_kernels();
                } else {
                    self.ensure_steady_kernels();
                }
                let conv = window_convolver(&mut self.window_convs, win);
                let (set, inv) = if three {
                    (&mut self.steady_three_point, &mut self.three_point_inverses)
                } else {
                    (&mut self.steady, &mut self.steady_inverses)
                };
                let k = &set.as_mut().expect("built above").on(conv, win)?;
                let (w1, w2) = rigid(g.dx);
                let step = newton::Step { b1: &w1, b2: &w2, steady: true, ..base };
                let p = [&mut p1[..], &mut p2[..]];
                let (sweeps, products, s1, s2) =
                    solve_step(k, conv, &step, p, &mut stick, opts, inv)?;
                (s1, s2, g.dx, sweeps, products, 1)
            }
            RollingMode::Transient { .. } if opts.spin_slip.steady_only() => {
                return Err(ContactError::BadInput(format!(
                    "tangential options: spin_slip = {:?} is a steady-rolling discretisation; \
                     transient rolling takes SixthStep, ElementCentre or HalfStep",
                    opts.spin_slip
                )));
            }
            RollingMode::Transient { steps, step_length } => {
                self.shifted_kernels(step_length);
                self.ensure_plain_kernels();
                let conv = window_convolver(&mut self.window_convs, win);
                let shifted = &mut self
                    .shifted
                    .iter_mut()
                    .find(|(s, _)| *s == step_length)
                    .expect("cached above")
                    .1;
                let shifted = &shifted.on(conv, win)?;
                let plain = &self.plain.as_mut().expect("built above").on(conv, win)?;
                let (w1, w2) = rigid(step_length);
                // From rest: zero traction, everything sticking.
                p1.iter_mut().for_each(|v| *v = 0.0);
                p2.iter_mut().for_each(|v| *v = 0.0);
                stick.copy_from_slice(&contact);
                let (mut total, mut products) = (0, 0);
                let (mut s1, mut s2) = (vec![0.0; n], vec![0.0; n]);
                let (mut b1, mut b2) = (vec![0.0; n], vec![0.0; n]);
                let zero = vec![0.0; n];
                for _ in 0..steps {
                    // b = W - u', u' = A(x + dq) p_prev (FFT).
                    shifted.apply(conv, [&zero, &zero], [&p1, &p2], &mut b1, &mut b2);
                    for e in 0..n {
                        b1[e] = w1[e] - b1[e];
                        b2[e] = w2[e] - b2[e];
                    }
                    let step = newton::Step { b1: &b1, b2: &b2, ..base };
                    let (p, inv) = ([&mut p1[..], &mut p2[..]], &mut self.plain_inverses);
                    let (sw, pr, t1, t2) =
                        solve_step(plain, conv, &step, p, &mut stick, opts, inv)?;
                    total += sw;
                    products += pr + 1;
                    s1 = t1;
                    s2 = t2;
                }
                (s1, s2, step_length, total, products, steps)
            }
        };
        Ok(TangentialSolution {
            grid: g,
            px: p1,
            py: p2,
            pressure: normal.pressure.clone(),
            sx: s1,
            sy: s2,
            stick,
            step_length,
            speed: rolling.speed,
            creepage: *creepage,
            sweeps,
            products,
            steps,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn window_product_equals_the_direct_sum() {
        // Reference: the direct double sum of the full-grid kernel over a field that vanishes
        // outside the window; tolerance 1e-12 relative to the largest value (round-off only).
        let g = Grid { nx: 9, ny: 7, dx: 1.0e-3, dy: 0.8e-3 };
        let m = super::super::Material { shear_modulus: 8.0769e10, poisson: 0.3 };
        let full = Kernels::new(g.nx, g.ny, g.dx, g.dy, 0.0, &m);
        let shifted = Kernels::new(g.nx, g.ny, g.dx, g.dy, g.dx, &m);
        let mut set = KernelSet::new(full.minus(&shifted));
        let contact: Vec<bool> = (0..g.len())
            .map(|e| (2..6).contains(&(e % g.nx)) && (1..4).contains(&(e / g.nx)))
            .collect();
        let win = Window::of(&g, &contact);
        assert_eq!((win.i0, win.j0, win.w, win.h), (2, 1, 4, 3));
        let mut conv = Convolver::new(win.w, win.h);
        let tk = set.on(&mut conv, win).expect("the window's convolver");
        let p1: Vec<f64> = (0..g.len())
            .map(|e| if contact[e] { ((e * 7 % 5) as f64) - 1.5 } else { 0.0 })
            .collect();
        let p2: Vec<f64> = (0..g.len())
            .map(|e| if contact[e] { ((e * 3 % 4) as f64) * 0.7 } else { 0.0 })
            .collect();
        let (mut o1, mut o2) = (vec![1.0; g.len()], vec![1.0; g.len()]);
        tk.product(&mut conv, &p1, &p2, &mut o1, &mut o2);
        let k = &set.k;
        let scale = k.a11.iter().fold(0.0f64, |a, b| a.max(b.abs())) * 3.0;
        for e in 0..g.len() {
            let (i, j) = ((e % g.nx) as isize, (e / g.nx) as isize);
            let (mut r1, mut r2) = (0.0, 0.0);
            for f in 0..g.len() {
                let (ii, jj) = ((f % g.nx) as isize, (f / g.nx) as isize);
                let c = k.index(i - ii, j - jj);
                r1 += k.a11[c] * p1[f] + k.a12[c] * p2[f];
                r2 += k.a12[c] * p1[f] + k.a22[c] * p2[f];
            }
            if !contact[e] {
                // Outside the window (here the contact rectangle) the product is zero.
                (r1, r2) = (0.0, 0.0);
            }
            assert!((o1[e] - r1).abs() <= 1e-12 * scale, "{e}: {} vs {r1}", o1[e]);
            assert!((o2[e] - r2).abs() <= 1e-12 * scale, "{e}: {} vs {r2}", o2[e]);
        }
    }

    #[test]
    fn local_slip_solution_satisfies_coulomb() {
        // Reference: the element's own equations. With s = sr + D p, the slip solution must
        // have |p| = g and p = -g s / |s| (tolerance 1e-12 relative); the stick solution s = 0.
        let d = [2.0e-12, 2.6e-12];
        let g = 1.0e8;
        for &sr in &[[3.0e-4, 1.0e-4], [-2.0e-4, 5.0e-4], [1.0e-3, 0.0], [0.0, -7.0e-4]] {
            let (p1, p2, st) = local_solve(sr, d, g, g);
            assert!(!st);
            let s = [sr[0] + d[0] * p1, sr[1] + d[1] * p2];
            let ns = s[0].hypot(s[1]);
            assert!((p1.hypot(p2) - g).abs() < 1e-12 * g);
            assert!(
                (p1 + g * s[0] / ns).abs() < 1e-12 * g && (p2 + g * s[1] / ns).abs() < 1e-12 * g
            );
        }
        let (p1, p2, st) = local_solve([1.0e-5, -1.0e-5], d, g, g);
        assert!(st);
        assert!((1.0e-5 + d[0] * p1).abs() < 1e-18 && (-1.0e-5 + d[1] * p2).abs() < 1e-18);
    }
}
