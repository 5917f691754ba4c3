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

use super::fft::Convolver;
use super::influence::Kernels;
use super::tangential::{dot, local_solve, pivot, self_influence, Lu, TangKernel};
use super::{ContactError, Grid};
use std::sync::Arc;

/// Newton iterations before the caller falls back to the line Gauss-Seidel.
pub(super) const MAX_NEWTON: usize = 40;
/// GMRES restart length and iteration limit per Newton step.
const RESTART: usize = 40;
const MAX_GMRES: usize = 200;
/// Largest relative residual of GMRES in a Newton step (inexact Newton forcing term).
const FORCING: f64 = 0.1;
/// The forcing term of a step expected to confirm convergence (its size is the measure).
const CHECK_FORCING: f64 = 0.3;
/// The smallest forcing term.
const MIN_FORCING: f64 = 0.05;
/// Largest rotation of a slip traction in one Newton step (rad).
const MAX_ROTATION: f64 = 1.0;

/// The data of one quasi-static tangential step: s = b + K p over the contact.
pub(super) struct Step<'a> {
    pub grid: &'a Grid,
    pub contact: &'a [bool],
    pub bound_static: &'a [f64],
    pub bound_kinetic: &'a [f64],
    pub b1: &'a [f64],
    pub b2: &'a [f64],
    /// Steady rolling: b is the rigid slip W over one element (the strip-theory cold start
    /// of [`strip_start`] applies).
    pub steady: bool,
}

/// The result of a solve: converged or not, Newton iterations, FFT products, slip S1, S2 (zero
/// in the stick area and outside the contact; empty when not converged).
pub(super) struct Solved {
    pub converged: bool,
    pub iterations: usize,
    pub products: usize,
    pub s1: Vec<f64>,
    pub s2: Vec<f64>,
}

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

/// GMRES work space: basis V, preconditioned basis Z, the slip products K Q z (two grid
/// fields each), Hessenberg columns; `Vec`s grown on demand and reused.
#[derive(Default)]
struct Krylov {
    v: Vec<Vec<f64>>,
    z: Vec<Vec<f64>>,
    k1: Vec<Vec<f64>>,
    k2: Vec<Vec<f64>>,
    h: Vec<Vec<f64>>,
    r: Vec<f64>,
    w: Vec<f64>,
}

/// Slot `j` of `pool`, grown to hold it, resized to `len` (contents unspecified).
fn slot(pool: &mut Vec<Vec<f64>>, j: usize, len: usize) -> &mut Vec<f64> {
    while pool.len() <= j {
        pool.push(Vec::new());
    }
    let v = &mut pool[j];
    v.resize(len, 0.0);
    v
}

/// The inverse of one line block of the Jacobian, by its structure: within a line the kernel
/// has no x-y coupling (A12(di, 0) = 0 up to round-off: the integrand x y / r^3 is odd in y over
/// the element; the preconditioner leaves the round-off out), so with the stick unknowns ordered (x, y) the block is [[D, E], [F, G]] with
/// D = diag(B11_HH, B22_HH). Factors: LU of B11_HH and B22_HH and of the slip Schur complement
/// G - F D^-1 E (Schur complement elimination, e.g. Golub & Van Loan, Matrix Computations,
/// sec. 3.2): about 2 h^3 / 3 + s^3 / 3 flops instead of (2 h + s)^3 / 3 for h stick and s
/// slip elements. The three factors are kept as explicit inverses (Gauss-Jordan): applied as
/// matrix-vector products of independent row dot products, not as triangular solves whose
/// steps wait for each other (the preconditioner is applied once per GMRES iteration).
#[derive(Clone, Debug)]
struct LineFactor {
    /// Local indices of the stick x and y unknowns and of the slip unknowns.
    ix: Vec<usize>,
    iy: Vec<usize>,
    is: Vec<usize>,
    /// The inverses of B11_HH and B22_HH (shared through the solve's cache).
    stick_inverses: Option<Arc<[Inverse; 2]>>,
    /// D^-1 E for the x and y rows (h x s, row-major) and F (s x h).
    dex: Vec<f64>,
    dey: Vec<f64>,
    fx: Vec<f64>,
    fy: Vec<f64>,
    schur: Option<Schur>,
}

/// Above this size the slip Schur complement of a line is kept as an LU factorisation (n^3 / 3
/// multiply-adds, applied by two triangular solves) rather than as its explicit inverse
/// (about 1.5 n^3, applied as a matrix-vector product): a warm solve applies it only some
/// 20 times, and on 61 x 61 in full slip the Gauss-Jordan inverses took a third of the time.
const LU_ABOVE: usize = 24;

/// The slip Schur complement's factors.
#[derive(Clone, Debug)]
enum Schur {
    Inverse(Inverse),
    Lu(Lu),
}

/// The explicit inverse of a small dense matrix (n x n, row-major), by Gauss-Jordan
/// elimination with partial pivoting (Golub & Van Loan, Matrix Computations, sec. 3.2/3.4).
#[derive(Clone, Debug)]
struct Inverse {
    n: usize,
    inv: Vec<f64>,
}

impl Inverse {
    fn new(mut a: Vec<f64>, n: usize) -> Result<Inverse, ContactError> {
        let mut inv = vec![0.0; n * n];
        let (mut pa, mut pi) = (vec![0.0; n], vec![0.0; n]);
        for r in 0..n {
            inv[r * n + r] = 1.0;
        }
        for c in 0..n {
            let best = pivot(&a, n, c, "line block")?;
            if best != c {
                for k in 0..n {
                    a.swap(c * n + k, best * n + k);
                    inv.swap(c * n + k, best * n + k);
                }
            }
            let d = 1.0 / a[c * n + c];
            a[c * n..(c + 1) * n].iter_mut().for_each(|v| *v *= d);
            inv[c * n..(c + 1) * n].iter_mut().for_each(|v| *v *= d);
            pa.copy_from_slice(&a[c * n..(c + 1) * n]);
            pi.copy_from_slice(&inv[c * n..(c + 1) * n]);
            for r in (0..n).filter(|&r| r != c) {
                let l = a[r * n + c];
                if l != 0.0 {
                    // Columns left of c are zero in the pivot row by now.
                    a[r * n + c..(r + 1) * n]
                        .iter_mut()
                        .zip(&pa[c..])
                        .for_each(|(v, p)| *v -= l * p);
                    inv[r * n..(r + 1) * n].iter_mut().zip(&pi).for_each(|(v, p)| *v -= l * p);
                }
            }
        }
        Ok(Inverse { n, inv })
    }

    /// out = A^-1 b.
    fn apply(&self, b: &[f64], out: &mut [f64]) {
        let n = self.n;
        for (o, row) in out[..n].iter_mut().zip(self.inv.chunks_exact(n)) {
            *o = dot(row, &b[..n]);
        }
    }

    /// b <- A^-1 b, `tmp` work space.
    fn apply_in_place(&self, b: &mut [f64], tmp: &mut Vec<f64>) {
        tmp.clear();
        tmp.extend_from_slice(&b[..self.n]);
        self.apply(tmp, b);
    }
}

/// The inverses of B11_HH and B22_HH of the line blocks by the stick columns of a line: within
/// a line the kernel depends on the column difference only (Toeplitz), so the blocks of lines
/// whose stick columns have the same offsets from the first are equal. Keyed by those offsets;
/// one cache per kernel, kept by the solver across solves (at most `MAX_CACHED` patterns and
/// `MAX_CACHED_VALUES` matrix entries, the oldest dropped). The cache changes the cost only: a
/// cached inverse is the one the same matrix would give again.
#[derive(Debug, Default)]
pub(super) struct StickInverses(Vec<(Vec<usize>, Arc<[Inverse; 2]>)>);

/// Stick patterns kept by [`StickInverses`], and matrix entries (32 MB).
const MAX_CACHED: usize = 64;
const MAX_CACHED_VALUES: usize = 1 << 22;

impl StickInverses {
    /// The inverses for the stick unknowns of `un` whose x components are `ix` (in column
    /// order): from the cache, else computed and kept.
    fn get(
        &mut self,
        k: &Kernels,
        un: &[Unknown],
        ix: &[usize],
    ) -> Result<Arc<[Inverse; 2]>, ContactError> {
        let first = un[ix[0]].i;
        let key: Vec<usize> = ix.iter().map(|&a| un[a].i - first).collect();
        if let Some((_, inv)) = self.0.iter().find(|(kk, _)| *kk == key) {
            return Ok(inv.clone());
        }
        let h = key.len();
        let dense = |a: &[f64]| {
            let mut m = vec![0.0; h * h];
            for (x, &cx) in key.iter().enumerate() {
                for (y, &cy) in key.iter().enumerate() {
                    m[x * h + y] = a[k.index(cx as isize - cy as isize, 0)];
                }
            }
            m
        };
        let inv = Arc::new([Inverse::new(dense(&k.a11), h)?, Inverse::new(dense(&k.a22), h)?]);
        let size = |entry: &(Vec<usize>, Arc<[Inverse; 2]>)| 2 * entry.0.len() * entry.0.len();
        let mut held: usize = self.0.iter().map(size).sum::<usize>() + 2 * h * h;
        while !self.0.is_empty() && (self.0.len() >= MAX_CACHED || held > MAX_CACHED_VALUES) {
            held -= size(&self.0.remove(0));
        }
        if held <= MAX_CACHED_VALUES {
            self.0.push((key, inv.clone()));
        }
        Ok(inv)
    }
}

impl LineFactor {
    fn new(k: &Kernels, un: &[Unknown], cache: &mut StickInverses) -> Result<Self, ContactError> {
        let pick =
            |f: &dyn Fn(&Unknown) -> bool| (0..un.len()).filter(|&a| f(&un[a])).collect::<Vec<_>>();
        let ix = pick(&|u| !u.slip && u.q[0] == 1.0);
        let iy = pick(&|u| !u.slip && u.q[1] == 1.0);
        let is = pick(&|u| u.slip);
        let (h, ns) = (ix.len(), is.len());
        let coef = |a: &Unknown, b: &Unknown| {
            let idx = k.index(a.i as isize - b.i as isize, 0);
            (k.a11[idx], k.a12[idx], k.a22[idx])
        };
        let dense = |idx: &[usize], f: &dyn Fn(&Unknown, &Unknown) -> f64| {
            let mut m = vec![0.0; idx.len() * idx.len()];
            for (x, &a) in idx.iter().enumerate() {
                for (y, &b) in idx.iter().enumerate() {
                    m[x * idx.len() + y] = f(&un[a], &un[b]);
                }
            }
            m
        };
        let stick_inverses = if h > 0 { Some(cache.get(k, un, &ix)?) } else { None };
        let (mut dex, mut dey) = (vec![0.0; h * ns], vec![0.0; h * ns]);
        let (mut fx, mut fy) = (vec![0.0; ns * h], vec![0.0; ns * h]);
        let mut g = dense(&is, &|a, b| {
            let (k11, _, k22) = coef(a, b);
            a.q[0] * k11 * b.q[0] + a.q[1] * k22 * b.q[1]
        });
        for (x, &a) in is.iter().enumerate() {
            g[x * ns + x] += un[a].c;
        }
        if let (Some(inv), true) = (&stick_inverses, ns > 0) {
            let [l11, l22] = &**inv;
            let (mut col, mut tmp) = (vec![0.0; h], Vec::with_capacity(h));
            for (y, &b) in is.iter().enumerate() {
                for (comp, (lu, idx, de)) in
                    [(l11, &ix, &mut dex), (l22, &iy, &mut dey)].into_iter().enumerate()
                {
                    for (x, &a) in idx.iter().enumerate() {
                        let (k11, _, k22) = coef(&un[a], &un[b]);
                        col[x] = if comp == 0 { k11 * un[b].q[0] } else { k22 * un[b].q[1] };
                    }
                    lu.apply_in_place(&mut col, &mut tmp);
                    for x in 0..h {
                        de[x * ns + y] = col[x];
                    }
                }
            }
            for (x, &a) in is.iter().enumerate() {
                for l in 0..h {
                    fx[x * h + l] = un[a].q[0] * coef(&un[a], &un[ix[l]]).0;
                    fy[x * h + l] = un[a].q[1] * coef(&un[a], &un[iy[l]]).2;
                }
            }
            for x in 0..ns {
                for y in 0..ns {
                    let mut v = 0.0;
                    for l in 0..h {
                        v += fx[x * h + l] * dex[l * ns + y] + fy[x * h + l] * dey[l * ns + y];
                    }
                    g[x * ns + y] -= v;
                }
            }
        }
        let schur = match ns {
            0 => None,
            1..=LU_ABOVE => Some(Schur::Inverse(Inverse::new(g, ns)?)),
            _ => Some(Schur::Lu(Lu::factor(g, ns)?)),
        };
        Ok(LineFactor { ix, iy, is, stick_inverses, dex, dey, fx, fy, schur })
    }

    /// v <- (line block)^-1 v; `scratch` is work space.
    fn solve(&self, v: &mut [f64], scratch: &mut Vec<f64>) {
        let (h, ns) = (self.ix.len(), self.is.len());
        let m = 2 * h + ns;
        scratch.clear();
        scratch.extend(self.ix.iter().map(|&a| v[a]));
        scratch.extend(self.iy.iter().map(|&a| v[a]));
        scratch.extend(self.is.iter().map(|&a| v[a]));
        scratch.resize(2 * m, 0.0);
        // Input (gathered) in the first m entries, the solution in the last m.
        let (inp, sol) = scratch.split_at_mut(m);
        let (x, rest) = sol.split_at_mut(h);
        let (y, r) = rest.split_at_mut(h);
        if let Some(inv) = &self.stick_inverses {
            inv[0].apply(&inp[..h], x);
            inv[1].apply(&inp[h..2 * h], y);
        }
        if let Some(sc) = &self.schur {
            // r = S^-1 (v_s - F D^-1 v_h), then x -= D^-1 E r (likewise y).
            let vs = &mut inp[2 * h..];
            for (k, rk) in vs.iter_mut().enumerate() {
                *rk -= dot(&self.fx[k * h..(k + 1) * h], x) + dot(&self.fy[k * h..(k + 1) * h], y);
            }
            match sc {
                Schur::Inverse(inv) => inv.apply(vs, r),
                Schur::Lu(lu) => {
                    lu.solve(vs);
                    r.copy_from_slice(vs);
                }
            }
            for l in 0..h {
                x[l] -= dot(&self.dex[l * ns..(l + 1) * ns], r);
                y[l] -= dot(&self.dey[l * ns..(l + 1) * ns], r);
            }
        }
        let all = self.ix.iter().chain(&self.iy).chain(&self.is);
        for (&a, val) in all.zip(sol.iter()) {
            v[a] = *val;
        }
    }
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
        self.dp1.iter_mut().for_each(|v| *v = 0.0);
        self.dp2.iter_mut().for_each(|v| *v = 0.0);
        for (un, &x) in self.unknowns.iter().zip(u) {
            self.dp1[un.e] += un.q[0] * x;
            self.dp2[un.e] += un.q[1] * x;
        }
        tk.product(conv, &self.dp1, &self.dp2, &mut self.w1, &mut self.w2);
        for ((un, o), &x) in self.unknowns.iter().zip(out.iter_mut()).zip(u) {
            *o = un.q[0] * self.w1[un.e] + un.q[1] * self.w2[un.e] + un.c * x;
        }
    }
}

/// Right-preconditioned restarted GMRES for J x = rhs from x = 0 (Saad & Schultz 1986; the
/// preconditioned basis vectors are kept, as in flexible GMRES, so M^-1 is applied once per
/// iteration). Stops when |rhs - J x|_2 <= tol. Also returns the slip change K Q x of the
/// solution in `ks` (grid fields), accumulated from the products of the basis, so neither a
/// restart nor the caller needs another product. `first`: M^-1 rhs when the caller has it (the
/// first preconditioning is then not repeated). Returns the iterations (= products).
#[allow(clippy::too_many_arguments)]
fn gmres(
    work: &mut Work,
    tk: &TangKernel,
    conv: &mut Convolver,
    rhs: &[f64],
    x: &mut [f64],
    ks: [&mut [f64]; 2],
    tol: f64,
    first: Option<&[f64]>,
) -> usize {
    let [ks1, ks2] = ks;
    let n = rhs.len();
    let grid = work.dp1.len();
    x.iter_mut().for_each(|v| *v = 0.0);
    ks1.iter_mut().for_each(|v| *v = 0.0);
    ks2.iter_mut().for_each(|v| *v = 0.0);
    let mut gm = std::mem::take(&mut work.gm);
    gm.r.resize(n, 0.0);
    gm.w.resize(n, 0.0);
    let mut total = 0;
    let result = 'outer: loop {
        // r = rhs - J x from the accumulated K Q x.
        for (k, un) in work.unknowns.iter().enumerate() {
            gm.r[k] = rhs[k] - (un.q[0] * ks1[un.e] + un.q[1] * ks2[un.e] + un.c * x[k]);
        }
        let beta = dot(&gm.r, &gm.r).sqrt();
        if beta <= tol || total >= MAX_GMRES {
            break total;
        }
        {
            let v0 = slot(&mut gm.v, 0, n);
            v0.iter_mut().zip(&gm.r).for_each(|(a, b)| *a = b / beta);
        }
        // Givens rotations and the rotated right-hand side.
        let (mut cs, mut sn) = ([0.0; RESTART], [0.0; RESTART]);
        let mut gv = [0.0; RESTART + 1];
        gv[0] = beta;
        for j in 0..RESTART {
            {
                let zj = slot(&mut gm.z, j, n);
                match first {
                    // z_0 = M^-1 (rhs / beta) from the given M^-1 rhs (x = 0, r = rhs).
                    Some(mr) if total == 0 => {
                        zj.iter_mut().zip(mr).for_each(|(z, m)| *z = m / beta);
                    }
                    _ => {
                        zj.copy_from_slice(&gm.v[j]);
                        work.precondition(zj);
                    }
                }
            }
            work.apply(tk, conv, &gm.z[j], &mut gm.w);
            slot(&mut gm.k1, j, grid).copy_from_slice(&work.w1);
            slot(&mut gm.k2, j, grid).copy_from_slice(&work.w2);
            total += 1;
            let col = slot(&mut gm.h, j, j + 2);
            for (i, vi) in gm.v[..=j].iter().enumerate() {
                let hij = dot(&gm.w, vi);
                col[i] = hij;
                gm.w.iter_mut().zip(vi).for_each(|(a, b)| *a -= hij * b);
            }
            let hn = dot(&gm.w, &gm.w).sqrt();
            col[j + 1] = hn;
            for i in 0..j {
                let (a, b) = (col[i], col[i + 1]);
                col[i] = cs[i] * a + sn[i] * b;
                col[i + 1] = -sn[i] * a + cs[i] * b;
            }
            let rho = col[j].hypot(col[j + 1]);
            let (c, s) = if rho > 0.0 { (col[j] / rho, col[j + 1] / rho) } else { (1.0, 0.0) };
            col[j] = rho;
            col[j + 1] = 0.0;
            cs[j] = c;
            sn[j] = s;
            gv[j + 1] = -s * gv[j];
            gv[j] *= c;
            let resid = gv[j + 1].abs();
            let done = resid <= tol || total >= MAX_GMRES || hn == 0.0 || rho == 0.0;
            if !done {
                let vn = slot(&mut gm.v, j + 1, n);
                vn.iter_mut().zip(&gm.w).for_each(|(a, b)| *a = b / hn);
            }
            if done || j + 1 == RESTART {
                // Back substitution H y = g, x += Z y, K Q x += (K Z) y.
                let m = j + 1;
                let mut y = [0.0; RESTART];
                for i in (0..m).rev() {
                    let mut t = gv[i];
                    for (hl, yl) in gm.h[i + 1..m].iter().zip(&y[i + 1..m]) {
                        t -= hl[i] * yl;
                    }
                    y[i] = if gm.h[i][i] != 0.0 { t / gm.h[i][i] } else { 0.0 };
                }
                for (l, &yi) in y[..m].iter().enumerate() {
                    x.iter_mut().zip(&gm.z[l]).for_each(|(a, b)| *a += yi * b);
                    ks1.iter_mut().zip(&gm.k1[l]).for_each(|(a, b)| *a += yi * b);
                    ks2.iter_mut().zip(&gm.k2[l]).for_each(|(a, b)| *a += yi * b);
                }
                if done {
                    break 'outer total;
                }
                break;
            }
        }
    };
    work.gm = gm;
    result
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

/// Solve one quasi-static step by the active-set Newton method; `p`, `stick` are the start
/// (warm or zero / all stick) and the result. Not converged in `MAX_NEWTON` iterations: the
/// iterate is left in `p`, `stick` for the fallback.
#[allow(clippy::too_many_arguments)]
pub(super) fn solve(
    tk: &TangKernel,
    conv: &mut Convolver,
    st: &Step,
    p1: &mut [f64],
    p2: &mut [f64],
    stick: &mut [bool],
    tolerance: f64,
    inverses: &mut StickInverses,
) -> Result<Solved, ContactError> {
    let g = st.grid;
    let n = g.len();
    let k = &tk.k;
    let d = self_influence(k)?;
    // Start: nothing outside the contact; slip tractions on the kinetic disc.
    for e in 0..n {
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
    // A cold start of steady rolling: all stick at zero traction. After the full-stick
    // Newton step the strip theory (`strip_start`) sets the active set.
    let cold =
        st.steady && (0..n).all(|e| !st.contact[e] || (stick[e] && p1[e] == 0.0 && p2[e] == 0.0));
    let lines = lines(g, st.contact);
    let mut work = Work {
        unknowns: Vec::new(),
        blocks: Vec::new(),
        lus: Vec::new(),
        patterns: Vec::new(),
        scratch: Vec::new(),
        dp1: vec![0.0; n],
        dp2: vec![0.0; n],
        w1: vec![0.0; n],
        w2: vec![0.0; n],
        gm: Krylov::default(),
    };
    let (mut s1, mut s2) = (vec![0.0; n], vec![0.0; n]);
    let (mut ks1, mut ks2) = (vec![0.0; n], vec![0.0; n]);
    let slip = |p1: &[f64], p2: &[f64], s1: &mut [f64], s2: &mut [f64], conv: &mut Convolver| {
        tk.product(conv, p1, p2, s1, s2);
        s1.iter_mut().zip(st.b1).for_each(|(a, b)| *a += b);
        s2.iter_mut().zip(st.b2).for_each(|(a, b)| *a += b);
    };
    slip(p1, p2, &mut s1, &mut s2, conv);
    let mut products = 1;
    // Whether s is the exact product b + K p (not updated by the linearised change).
    let mut exact = true;
    let gmax = st.bound_static.iter().cloned().fold(0.0, f64::max);
    let (mut rhs, mut u, mut est) = (Vec::new(), Vec::new(), Vec::new());
    // Whether the estimate of the next Newton step (below) is within the tolerance.
    let mut small = false;
    // The largest traction change of the last Newton step (Pa): the convergence measure.
    let mut last_step = f64::INFINITY;
    let mut steps = 0;
    let (mut changed, moved) = update_active_set(st, d, [&mut *p1, &mut *p2], stick, [&s1, &s2]);
    if moved > 0.0 {
        slip(p1, p2, &mut s1, &mut s2, conv);
        products += 1;
    }
    loop {
        let pmax = (0..n).map(|e| norm2(p1[e], p2[e])).fold(0.0, f64::max).max(1e-12 * gmax);
        let tol = tolerance * pmax;
        if !changed && (last_step <= tol || small) {
            if !exact {
                // Confirm on the exact slip.
                slip(p1, p2, &mut s1, &mut s2, conv);
                products += 1;
                exact = true;
                small = false;
                let (c, moved) = update_active_set(st, d, [&mut *p1, &mut *p2], stick, [&s1, &s2]);
                changed = c;
                if moved > 0.0 {
                    slip(p1, p2, &mut s1, &mut s2, conv);
                    products += 1;
                }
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
        if !changed && last_step.is_finite() {
            // The line-preconditioned residual M^-1 F estimates the next Newton step (traction
            // units, the convergence measure); near convergence it was found between 0.35 and
            // 3 times the step GMRES then takes (bench cases, 21 x 21). At or below a fifth
            // of the tolerance the next step is within it and need not be taken (the
            // solution's error against a 1e-12 solve: at most 0.33 tolerance on the bench
            // cases, 0.07 with the step taken; test `newton_stops_within_its_tolerance`).
            est.extend_from_slice(&rhs);
            work.precondition(&mut est);
            if est.iter().fold(0.0f64, |a, b| a.max(b.abs())) <= tol / 5.0 {
                small = true;
                continue;
            }
        }
        steps += 1;
        // Inexact Newton step, |F + J u| <= eta |F|: a loose solve while the active set moves,
        // then the reduction expected to bring the error to a third of the tolerance (within
        // limits; the last step only confirms convergence).
        let eta = if changed || !last_step.is_finite() {
            FORCING
        } else {
            (0.3 * tol / last_step).clamp(MIN_FORCING, CHECK_FORCING)
        };
        let fnorm = dot(&rhs, &rhs).sqrt();
        u.resize(m, 0.0);
        let gi = gmres(
            &mut work,
            tk,
            conv,
            &rhs,
            &mut u,
            [&mut ks1, &mut ks2],
            eta * fnorm,
            (!est.is_empty()).then_some(&est[..]),
        );
        products += gi;
        // Apply: stick tractions move by u, slip tractions turn by u / g and sit on the
        // kinetic disc. `off`: the largest deviation from the linear change Q u.
        last_step = 0.0;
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
        // The slip of the new tractions: linearised, unless they moved off the linear change.
        s1.iter_mut().zip(&ks1).for_each(|(a, b)| *a += b);
        s2.iter_mut().zip(&ks2).for_each(|(a, b)| *a += b);
        exact = false;
        if cold && steps == 1 && strip_start(st, &lines, [&mut *p1, &mut *p2], stick) {
            slip(p1, p2, &mut s1, &mut s2, conv);
            products += 1;
            exact = true;
            changed = true;
            continue;
        }
        let (c, moved) = update_active_set(st, d, [&mut *p1, &mut *p2], stick, [&s1, &s2]);
        changed = c;
        if off.max(moved) > 0.1 * tol {
            slip(p1, p2, &mut s1, &mut s2, conv);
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

    #[test]
    fn stick_inverse_cache_reuses_equal_patterns_and_stays_bounded() {
        // Reference: the cache's contract. A pattern asked for again is served from the cache
        // (the same shared inverse, equal to a fresh one to the bit); 70 distinct patterns
        // leave at most MAX_CACHED; the inverse times its matrix is the identity (1e-12).
        let m = super::super::Material { shear_modulus: 8.0769e10, poisson: 0.3 };
        let k = Kernels::new(72, 2, 1e-3, 1e-3, 0.0, &m);
        let unknown = |i: usize| Unknown { e: i, i, q: [1.0, 0.0], c: 0.0, slip: false };
        let mut cache = StickInverses::default();
        let pair = |d: usize| [unknown(3), unknown(3 + d)];
        let first = cache.get(&k, &pair(2), &[0, 1]).expect("regular");
        let again = cache.get(&k, &pair(2), &[0, 1]).expect("regular");
        assert!(Arc::ptr_eq(&first, &again));
        let fresh = StickInverses::default().get(&k, &pair(2), &[0, 1]).expect("regular");
        assert_eq!(first[0].inv, fresh[0].inv);
        // [A11(0) A11(-2); A11(2) A11(0)] times its inverse.
        let a = [
            k.a11[k.index(0, 0)],
            k.a11[k.index(-2, 0)],
            k.a11[k.index(2, 0)],
            k.a11[k.index(0, 0)],
        ];
        for c in 0..2 {
            let col = [a[c], a[2 + c]];
            let mut out = [0.0; 2];
            first[0].apply(&col, &mut out);
            for (r, v) in out.iter().enumerate() {
                let e = if r == c { 1.0 } else { 0.0 };
                assert!((v - e).abs() < 1e-12, "({r}, {c}): {v}");
            }
        }
        for d in 1..=70 {
            cache.get(&k, &pair(d), &[0, 1]).expect("regular");
        }
        assert!(cache.0.len() <= MAX_CACHED, "{}", cache.0.len());
    }

    #[test]
    fn gauss_jordan_inverse_times_matrix_is_identity() {
        // Reference: A^-1 A = I (tolerance 1e-12, round-off); the matrix needs row swaps (zero
        // leading entry) and is non-symmetric like the steady kernel's line blocks.
        let n = 5;
        let a: Vec<f64> = (0..n * n)
            .map(|k| {
                let (r, c) = (k / n, k % n);
                if r == 0 && c == 0 {
                    0.0
                } else {
                    1.0 / (1.0 + (r as f64 - 0.7 * c as f64).abs()) + if r == c { 2.0 } else { 0.0 }
                }
            })
            .collect();
        let inv = Inverse::new(a.clone(), n).expect("regular");
        for c in 0..n {
            let col: Vec<f64> = (0..n).map(|r| a[r * n + c]).collect();
            let mut out = vec![0.0; n];
            inv.apply(&col, &mut out);
            for (r, v) in out.iter().enumerate() {
                let e = if r == c { 1.0 } else { 0.0 };
                assert!((v - e).abs() < 1e-12, "({r}, {c}): {v}");
            }
        }
        assert!(Inverse::new(vec![1.0, 2.0, 2.0, 4.0], 2).is_err(), "singular");
    }
}
