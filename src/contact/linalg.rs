//! The small dense linear algebra of the tangential solvers: row-major n x n matrices of one
//! contact line (n up to the elements of a grid row) or of Anderson mixing's normal equations.
//!
//! - [`dot`]: a dot product with four partial sums; [`sub_scaled_dot`] the same after a
//!   subtraction w -= h v in the same pass.
//! - [`Lu`]: LU factorisation with partial pivoting, P A = L U (Golub & Van Loan, Matrix
//!   Computations, sec. 3.4), solved by two substitutions of row dot products.
//! - [`Inverse`]: the explicit inverse by Gauss-Jordan elimination with partial pivoting
//!   (Golub & Van Loan, sec. 3.2/3.4), applied as a matrix-vector product.
//!
//! Why hand-written rather than nalgebra's LU and `try_inverse` (nalgebra is a dependency of
//! the crate and the reference of the tests below): the matrices are built, factorised and
//! applied in the solvers' inner loops (per line and active-set change; an inverse once per
//! GMRES iteration or row solve) on plain row-major slices of the kernels, while nalgebra's
//! matrices are column-major (a copy per factorisation, and the inverse's rows, applied as
//! independent dot products rather than a triangular solve whose steps wait for each other,
//! would be strided columns); and the results' round-off is fixed by this operation order:
//! nalgebra's factorisations order their operations differently, so a switch would change the
//! solvers' last bits (kept bit-identical across changes of the code's layout).

use super::ContactError;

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

/// The dot products a.x and b.x, each with [`dot`]'s partial sums (the same bits), in one
/// pass over x. Slices of equal length.
#[inline]
fn dot2(a: &[f64], b: &[f64], x: &[f64]) -> [f64; 2] {
    let n = x.len();
    let (a, b) = (&a[..n], &b[..n]);
    let (mut p, mut q) = ([0.0; 4], [0.0; 4]);
    let (ca, cb, cx) = (a.chunks_exact(4), b.chunks_exact(4), x.chunks_exact(4));
    let (ra, rb, rx) = (ca.remainder(), cb.remainder(), cx.remainder());
    for ((u, v), y) in ca.zip(cb).zip(cx) {
        for k in 0..4 {
            p[k] += u[k] * y[k];
            q[k] += v[k] * y[k];
        }
    }
    let tp: f64 = ra.iter().zip(rx).map(|(u, y)| u * y).sum();
    let tq: f64 = rb.iter().zip(rx).map(|(v, y)| v * y).sum();
    [(p[0] + p[1]) + (p[2] + p[3]) + tp, (q[0] + q[1]) + (q[2] + q[3]) + tq]
}

/// w <- w - h v, then the dot product of the new w with `next` (with w itself for `None`), in
/// one pass over w: the same operations on each element and the same partial sums as the
/// subtraction followed by [`dot`] (the same bits; one pass of the modified Gram-Schmidt
/// step instead of two). Slices of equal length.
#[inline]
pub(super) fn sub_scaled_dot(w: &mut [f64], v: &[f64], h: f64, next: Option<&[f64]>) -> f64 {
    let n = w.len();
    debug_assert!(v.len() == n && next.is_none_or(|x| x.len() == n));
    let v = &v[..n];
    let mut acc = [0.0; 4];
    let mut cw = w.chunks_exact_mut(4);
    let cv = v.chunks_exact(4);
    let rv = cv.remainder();
    let tail: f64 = match next {
        Some(x) => {
            let x = &x[..n];
            let cx = x.chunks_exact(4);
            let rx = cx.remainder();
            for ((a, b), c) in (&mut cw).zip(cv).zip(cx) {
                for k in 0..4 {
                    a[k] -= h * b[k];
                    acc[k] += a[k] * c[k];
                }
            }
            let rw = cw.into_remainder();
            rw.iter_mut().zip(rv).for_each(|(a, b)| *a -= h * b);
            rw.iter().zip(rx).map(|(a, c)| a * c).sum()
        }
        None => {
            for (a, b) in (&mut cw).zip(cv) {
                for k in 0..4 {
                    a[k] -= h * b[k];
                    acc[k] += a[k] * a[k];
                }
            }
            let rw = cw.into_remainder();
            rw.iter_mut().zip(rv).for_each(|(a, b)| *a -= h * b);
            rw.iter().map(|a| a * a).sum()
        }
    };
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
fn pivot(a: &[f64], n: usize, c: usize, what: &str) -> Result<usize, ContactError> {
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

/// The explicit inverse of a small dense matrix (n x n, row-major), by Gauss-Jordan
/// elimination with partial pivoting (Golub & Van Loan, Matrix Computations, sec. 3.2/3.4).
#[derive(Clone, Debug)]
pub(super) struct Inverse {
    n: usize,
    /// A^-1, row-major.
    pub(super) inv: Vec<f64>,
}

impl Inverse {
    pub(super) fn new(mut a: Vec<f64>, n: usize) -> Result<Inverse, ContactError> {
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
    pub(super) fn apply(&self, b: &[f64], out: &mut [f64]) {
        let n = self.n;
        let b = &b[..n];
        // Two rows at a time (each chunk of b loaded once for both), each row's sum as `dot`.
        let (mut rows, mut outs) = (self.inv.chunks_exact(2 * n), out[..n].chunks_exact_mut(2));
        for (o, pair) in (&mut outs).zip(&mut rows) {
            let (r0, r1) = pair.split_at(n);
            [o[0], o[1]] = dot2(r0, r1, b);
        }
        if let ([o], row) = (outs.into_remainder(), rows.remainder()) {
            *o = dot(row, b);
        }
    }

    /// b <- A^-1 b, `tmp` work space.
    pub(super) fn apply_in_place(&self, b: &mut [f64], tmp: &mut Vec<f64>) {
        tmp.clear();
        tmp.extend_from_slice(&b[..self.n]);
        self.apply(tmp, b);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    /// A non-symmetric n x n test matrix like the steady kernel's line blocks (row-major),
    /// with a zero leading entry so that the first column needs a row swap.
    fn matrix(n: usize) -> Vec<f64> {
        (0..n * n)
            .map(|k| {
                let (r, c) = (k / n, k % n);
                if r == 0 && c == 0 {
                    0.0
                } else {
                    1.0 / (1.0 + (r as f64 - 0.7 * c as f64).abs()) + if r == c { 2.0 } else { 0.0 }
                }
            })
            .collect()
    }

    #[test]
    fn lu_solve_agrees_with_nalgebra() {
        // Reference: nalgebra's LU with partial pivoting on the same matrix and right-hand
        // side; tolerance 1e-13 relative to the largest solution entry (round-off of n = 1..30).
        for n in [1, 2, 5, 13, 30] {
            let a =
                matrix(n).iter().map(|v| v + if n == 1 { 1.0 } else { 0.0 }).collect::<Vec<_>>();
            let b: Vec<f64> = (0..n).map(|r| (r as f64 * 0.37).sin() - 0.2).collect();
            let mut x = b.clone();
            Lu::factor(a.clone(), n).expect("regular").solve(&mut x);
            let want = DMatrix::from_row_slice(n, n, &a)
                .lu()
                .solve(&DVector::from_column_slice(&b))
                .expect("regular");
            let scale = want.amax();
            for r in 0..n {
                assert!(
                    (x[r] - want[r]).abs() <= 1e-13 * scale,
                    "n {n}, {r}: {} vs {}",
                    x[r],
                    want[r]
                );
            }
        }
        let singular = Lu::factor(vec![1.0, 2.0, 2.0, 4.0], 2);
        assert!(matches!(singular, Err(ContactError::Singular(_))));
    }

    #[test]
    fn gauss_jordan_inverse_agrees_with_nalgebra() {
        // Reference: nalgebra's inverse of the same matrix (tolerance 1e-13 relative to its
        // largest entry, round-off) and A^-1 A = I (1e-12); apply and apply_in_place agree.
        for n in [1, 3, 5, 24] {
            let a =
                matrix(n).iter().map(|v| v + if n == 1 { 1.0 } else { 0.0 }).collect::<Vec<_>>();
            let inv = Inverse::new(a.clone(), n).expect("regular");
            let want = DMatrix::from_row_slice(n, n, &a).try_inverse().expect("regular");
            let scale = want.amax();
            for r in 0..n {
                for c in 0..n {
                    let got = inv.inv[r * n + c];
                    assert!((got - want[(r, c)]).abs() <= 1e-13 * scale, "n {n} ({r}, {c})");
                }
            }
            let mut tmp = Vec::new();
            for c in 0..n {
                let col: Vec<f64> = (0..n).map(|r| a[r * n + c]).collect();
                let mut out = vec![0.0; n];
                inv.apply(&col, &mut out);
                let mut again = col.clone();
                inv.apply_in_place(&mut again, &mut tmp);
                assert_eq!(out, again);
                for (r, v) in out.iter().enumerate() {
                    let e = if r == c { 1.0 } else { 0.0 };
                    assert!((v - e).abs() < 1e-12, "({r}, {c}): {v}");
                }
            }
        }
        assert!(Inverse::new(vec![1.0, 2.0, 2.0, 4.0], 2).is_err(), "singular");
    }

    #[test]
    fn dot_agrees_with_the_plain_sum() {
        // Reference: the left-to-right sum, for lengths around the four-lane chunks;
        // tolerance 1e-14 relative to the sum of |a_k b_k| (only the order of the sums differs).
        for n in 0..11 {
            let a: Vec<f64> = (0..n).map(|k| 1.0 + 0.3 * k as f64).collect();
            let b: Vec<f64> = (0..n).map(|k| (k as f64).cos()).collect();
            let plain: f64 = a.iter().zip(&b).map(|(x, y)| x * y).sum();
            let size: f64 = a.iter().zip(&b).map(|(x, y)| (x * y).abs()).sum();
            assert!((dot(&a, &b) - plain).abs() <= 1e-14 * size, "n {n}");
        }
        // Unequal lengths: the common prefix.
        assert_eq!(dot(&[1.0, 2.0, 3.0], &[4.0, 5.0]), 14.0);
    }

    #[test]
    fn dot2_is_two_dots() {
        // Reference: `dot` of each row; tolerance zero (the same partial sums).
        for n in 0..11 {
            let a: Vec<f64> = (0..n).map(|k| (0.7 * k as f64).sin() + 0.1).collect();
            let b: Vec<f64> = (0..n).map(|k| 1.0 / (1.0 + k as f64)).collect();
            let x: Vec<f64> = (0..n).map(|k| (k as f64).cos()).collect();
            let [p, q] = dot2(&a, &b, &x);
            assert_eq!([p.to_bits(), q.to_bits()], [dot(&a, &x).to_bits(), dot(&b, &x).to_bits()]);
        }
    }

    #[test]
    fn sub_scaled_dot_is_the_subtraction_then_dot() {
        // Reference: the two passes it fuses, w -= h v then dot(w, x) (or dot(w, w)); tolerance
        // zero (the same operations in the same order), for lengths around the chunks.
        for n in 0..11 {
            let w: Vec<f64> = (0..n).map(|k| (0.7 * k as f64).sin() + 0.1).collect();
            let v: Vec<f64> = (0..n).map(|k| 1.0 / (1.0 + k as f64)).collect();
            let x: Vec<f64> = (0..n).map(|k| (k as f64).cos()).collect();
            let h = 0.37;
            let mut want = w.clone();
            want.iter_mut().zip(&v).for_each(|(a, b)| *a -= h * b);
            for next in [Some(&x[..]), None] {
                let mut got = w.clone();
                let d = sub_scaled_dot(&mut got, &v, h, next);
                assert_eq!(got, want, "n {n}");
                assert_eq!(d.to_bits(), dot(&want, next.unwrap_or(&want)).to_bits(), "n {n}");
            }
        }
    }
}
