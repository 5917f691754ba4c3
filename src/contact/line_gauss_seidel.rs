//! The line Gauss-Seidel solver of one quasi-static tangential step (eqs. 7, 11), with the
//! friction-disc projection, in the spirit of Kalker's KOMBI and Vollebregt's line-wise
//! steady-state solver: each contact row (a line in the rolling direction) is solved for its
//! own tractions with the other rows fixed (active set: stick elements by LU of the row matrix,
//! slip elements by the exact local 2 x 2 disc problem). The rows are taken in blocks of
//! `row_block` rows: after each row its traction change is added to the later rows of its block
//! by kernel columns (SIMD-friendly row slices), and each block starts from the exact slip
//! s = b + K p by one FFT product. The iterates are those of the plain sequential sweep (one
//! block) up to round-off, at a cost per sweep of (rows / B) FFT products plus
//! elements * B * row length / 2 column updates instead of elements^2 / 2. Sweeps are
//! accelerated by Anderson mixing. Convergence: the largest traction change of a sweep below
//! `tolerance` times the largest |p_t|, and no element changing between stick and slip; more
//! than `max_sweeps` sweeps is an error.
//!
//! It is the option `TangentialMethod::LineGaussSeidel`, the Newton method's fallback, and the
//! solver for f > f' (whose solution depends on the iteration path), see `tangential.rs`.

use super::fft::Convolver;
use super::influence::Kernels;
use super::linalg::Lu;
use super::tangential::{local_solve, self_influence, Solved, Step, TangentialOptions};
use super::window::TangKernel;
use super::{ContactError, Grid};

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
fn add_column(
    k: &Kernels,
    rows: &[(usize, usize, usize)],
    (i, j): (usize, usize),
    [d1, d2]: [f64; 2],
    s: [&mut [f64]; 2],
) {
    let [s1, s2] = s;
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
fn solve_row(
    row: &Row,
    r: [&[f64]; 2],
    d: [f64; 2],
    p: [&mut [f64]; 2],
    stick: &mut [bool],
    cache: &mut RowCache,
    eps: f64,
) -> Result<(), ContactError> {
    let [p1, p2] = p;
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

/// One contact row's data: element columns, grid indices, row matrices, bounds, the
/// self-influence D of the local problems, factorisations and scratch.
struct RowData {
    j: usize,
    cols: Vec<usize>,
    b11: Vec<f64>,
    b22: Vec<f64>,
    gs: Vec<f64>,
    gk: Vec<f64>,
    idx: Vec<usize>,
    d: [f64; 2],
    cache: RowCache,
    scratch: RowScratch,
}

/// The row's tractions and status before its solve, its slip without its own tractions
/// (r = s - B_row p_row) and the solve's result.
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

impl RowData {
    /// Row j's contact elements between columns lo and hi, its row matrices B11, B22 of the
    /// kernel `k` and its bounds.
    fn new(k: &Kernels, st: &Step, (j, lo, hi): (usize, usize, usize), d: [f64; 2]) -> RowData {
        let g = st.grid;
        let cols: Vec<usize> = (lo..=hi).filter(|&i| st.contact[j * g.nx + i]).collect();
        let m = cols.len();
        let (mut b11, mut b22) = (vec![0.0; m * m], vec![0.0; m * m]);
        for (a, &ia) in cols.iter().enumerate() {
            for (b, &ib) in cols.iter().enumerate() {
                let idx = k.index(ia as isize - ib as isize, 0);
                b11[a * m + b] = k.a11[idx];
                b22[a * m + b] = k.a22[idx];
            }
        }
        let gs = cols.iter().map(|&i| st.bound_static[j * g.nx + i]).collect();
        let gk = cols.iter().map(|&i| st.bound_kinetic[j * g.nx + i]).collect();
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
        RowData { j, cols, b11, b22, gs, gk, idx, d, cache: RowCache::default(), scratch }
    }

    /// The row's step of a sweep: its tractions solved with the other rows fixed
    /// (`solve_row`), s = r + B_row p_row, and their change added to the slip of the `later`
    /// rows of the block (kernel columns). Returns whether an element changed between stick
    /// and slip.
    fn sweep(
        &mut self,
        k: &Kernels,
        later: &[(usize, usize, usize)],
        p: [&mut [f64]; 2],
        stick: &mut [bool],
        s: [&mut [f64]; 2],
        tol: f64,
    ) -> Result<bool, ContactError> {
        let ([p1, p2], [s1, s2]) = (p, s);
        let mut status_changed = false;
        let row = self;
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
        let (r1, r2, q1, q2, st, old1, old2, old_st) =
            (&sc.r1, &sc.r2, &mut sc.q1, &mut sc.q2, &mut sc.st, &sc.old1, &sc.old2, &sc.old_st);
        let view = Row {
            cols: &row.cols,
            b11: &row.b11,
            b22: &row.b22,
            g_static: &row.gs,
            g_kinetic: &row.gk,
        };
        solve_row(&view, [r1, r2], row.d, [&mut q1[..], &mut q2[..]], st, &mut row.cache, tol)?;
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
                add_column(k, later, (row.cols[a], j), [d1, d2], [&mut *s1, &mut *s2]);
            }
        }
        Ok(status_changed)
    }
}

/// The slip S = b + K p of the converged tractions (eq. 11), zero in the stick area and
/// outside the contact (one FFT product).
fn slip_area_slip(
    tk: &TangKernel,
    conv: &mut Convolver,
    st: &Step,
    p: [&[f64]; 2],
    stick: &[bool],
) -> (Vec<f64>, Vec<f64>) {
    let n = st.grid.len();
    let (mut t1, mut t2) = (vec![0.0; n], vec![0.0; n]);
    tk.apply(conv, [st.b1, st.b2], p, &mut t1, &mut t2);
    for e in 0..n {
        if !st.contact[e] || stick[e] {
            t1[e] = 0.0;
            t2[e] = 0.0;
        }
    }
    (t1, t2)
}

/// The mixed iterate `xn` (pairs p1, p2 of the elements `elems`) projected onto the friction
/// discs: the static bound for sticking elements, the kinetic one for slipping ones.
fn project_on_discs(xn: &[f64], elems: &[usize], st: &Step, stick: &[bool], p: [&mut [f64]; 2]) {
    let [p1, p2] = p;
    for (a, &e) in elems.iter().enumerate() {
        let (mut v1, mut v2) = (xn[2 * a], xn[2 * a + 1]);
        let bound = if stick[e] { st.bound_static[e] } else { st.bound_kinetic[e] };
        let t = (v1 * v1 + v2 * v2).sqrt();
        if t > bound {
            v1 *= bound / t;
            v2 *= bound / t;
        }
        p1[e] = v1;
        p2[e] = v2;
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
/// mixing, the mixed tractions projected back onto the friction discs. `p`, `stick` are the
/// start and the result; the result's iterations are sweeps (it is always converged: more
/// than `opts.max_sweeps` sweeps is an error).
pub(super) fn gauss_seidel(
    tk: &TangKernel,
    conv: &mut Convolver,
    st: &Step,
    p: [&mut [f64]; 2],
    stick: &mut [bool],
    opts: &TangentialOptions,
) -> Result<Solved, ContactError> {
    let [p1, p2] = p;
    let (g, contact, b1, b2) = (st.grid, st.contact, st.b1, st.b2);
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
    let mut rd: Vec<RowData> = rows.iter().map(|&row| RowData::new(k, st, row, d)).collect();
    // The contact elements in row order: the unknowns of the acceleration.
    let elems: Vec<usize> =
        rd.iter().flat_map(|r| r.cols.iter().map(move |&i| r.j * g.nx + i)).collect();
    let gather = |p1: &[f64], p2: &[f64]| -> Vec<f64> {
        elems.iter().flat_map(|&e| [p1[e], p2[e]]).collect()
    };
    let gmax = st.bound_static.iter().cloned().fold(0.0, f64::max);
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
            let later = &rows[ri + 1..((ri / block + 1) * block).min(nrows)];
            let s = [&mut s1[..], &mut s2[..]];
            if rd[ri].sweep(k, later, [&mut *p1, &mut *p2], stick, s, tol)? {
                status_changed = true;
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
            let (s1, s2) = slip_area_slip(tk, conv, st, [p1, p2], stick);
            let products = products + 1;
            return Ok(Solved { converged: true, iterations: sweep, products, s1, s2 });
        }
        // Safeguard: restart the acceleration when the sweep change grows.
        if max_change > 10.0 * last_change {
            accel.reset();
        }
        last_change = max_change;
        let xn = accel.step(&x, &gx);
        project_on_discs(&xn, &elems, st, stick, [&mut *p1, &mut *p2]);
    }
    Err(ContactError::NotConverged(format!(
        "tangential problem: line Gauss-Seidel did not converge to {:e} in {} sweeps",
        opts.tolerance, opts.max_sweeps
    )))
}
