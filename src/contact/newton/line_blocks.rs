//! The block-Jacobi preconditioner of the Newton correction (`newton.rs`): the exact inverse
//! of the Jacobian's block of each grid line (a line in the rolling direction, where the
//! steady-state kernel A(x) - A(x + dx) couples neighbours as strongly as an element to
//! itself), by the block's structure (stick x, stick y and slip unknowns, a slip Schur
//! complement), and the solver's cache of the stick blocks' inverses across solves.
//!
//! The small dense factorisations (Gauss-Jordan inverses, LU) are the hand-written ones of
//! `linalg.rs`: the blocks are assembled as row-major slices of the kernel and applied once
//! per GMRES iteration as independent row dot products (see that module's doc for why).

use super::super::influence::Kernels;
use super::super::linalg::{dot, Inverse, Lu};
use super::super::ContactError;
use super::Unknown;
use std::sync::Arc;

/// The inverse of one line block of the Jacobian, by its structure: within a line the kernel has no
/// x-y coupling (A12(di, 0) = 0 up to round-off: the integrand x y / r^3 is odd in y over the
/// element; the preconditioner leaves the round-off out), so with the stick unknowns ordered (x, y)
/// the block is [[D, E], [F, G]] with D = diag(B11_HH, B22_HH). Factors: LU of B11_HH and B22_HH
/// and of the slip Schur complement G - F D^-1 E (Schur complement elimination, e.g. Golub & Van
/// Loan, Matrix Computations, sec. 3.2): about 2 h^3 / 3 + s^3 / 3 flops instead of (2 h + s)^3 / 3
/// for h stick and s slip elements. The three factors are kept as explicit inverses (Gauss-Jordan):
/// applied as matrix-vector products of independent row dot products, not as triangular solves
/// whose steps wait for each other (the preconditioner is applied once per GMRES iteration).
#[derive(Clone, Debug)]
pub(super) struct LineFactor {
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

/// The inverses of B11_HH and B22_HH of the line blocks by the stick columns of a line: within
/// a line the kernel depends on the column difference only (Toeplitz), so the blocks of lines
/// whose stick columns have the same offsets from the first are equal. Keyed by those offsets;
/// one cache per kernel, kept by the solver across solves (at most `MAX_CACHED` patterns and
/// `MAX_CACHED_VALUES` matrix entries, the oldest dropped). The cache changes the cost only: a
/// cached inverse is the one the same matrix would give again.
#[derive(Debug, Default)]
pub(in crate::contact) struct StickInverses(Vec<(Vec<usize>, Arc<[Inverse; 2]>)>);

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
    pub(super) fn new(
        k: &Kernels,
        un: &[Unknown],
        cache: &mut StickInverses,
    ) -> Result<Self, ContactError> {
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
    pub(super) fn solve(&self, v: &mut [f64], scratch: &mut Vec<f64>) {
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
        // Scattered back part by part (a chained iterator costs a branch per element).
        let (sx, rest) = sol.split_at(h);
        let (sy, ss) = rest.split_at(h);
        for (idx, part) in [(&self.ix, sx), (&self.iy, sy), (&self.is, ss)] {
            for (&a, val) in idx.iter().zip(part) {
                v[a] = *val;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stick_inverse_cache_reuses_equal_patterns_and_stays_bounded() {
        // Reference: the cache's contract. A pattern asked for again is served from the cache
        // (the same shared inverse, equal to a fresh one to the bit); 70 distinct patterns
        // leave at most MAX_CACHED; the inverse times its matrix is the identity (1e-12).
        let m = crate::contact::Material { shear_modulus: 8.0769e10, poisson: 0.3 };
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
}
