//! Right-preconditioned restarted GMRES (Saad & Schultz, SIAM J. Sci. Stat. Comput. 7, 1986)
//! for the Newton correction J u = -F of `newton.rs`, with one FFT product per iteration.
//!
//! Hand-written because the method is bound to the problem's structure: the operator J is
//! applied matrix-free (traction change Q u, its slip by one FFT product on the contact
//! window, projected on the unknowns' basis), the preconditioner is the exact line-block
//! inverse of `line_blocks.rs` (the preconditioned basis kept as in flexible GMRES, so M^-1 is
//! applied once per iteration), and the slip products K Q z of the basis are accumulated
//! with the solution, so that neither a restart nor the Newton update needs another FFT
//! product. No dependency of the crate offers a matrix-free Krylov solver (nalgebra has
//! dense factorisations only), and the work space is kept across Newton steps (no allocation
//! per iteration).

use super::super::fft::Convolver;
use super::super::linalg::{dot, sub_scaled_dot};
use super::super::window::TangKernel;
use super::Work;

/// GMRES restart length and iteration limit per Newton step.
const RESTART: usize = 40;
const MAX_GMRES: usize = 200;

/// GMRES work space: basis V, preconditioned basis Z, the slip products K Q z (two grid
/// fields each), Hessenberg columns; `Vec`s grown on demand and reused.
#[derive(Debug, Default)]
pub(super) struct Krylov {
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

/// Right-preconditioned restarted GMRES for J x = rhs from x = 0 (Saad & Schultz 1986; the
/// preconditioned basis vectors are kept, as in flexible GMRES, so M^-1 is applied once per
/// iteration). Stops when |rhs - J x|_2 <= tol. Also returns the slip change K Q x of the
/// solution in `ks` (grid fields), accumulated from the products of the basis, so neither a
/// restart nor the caller needs another product. `first`: M^-1 rhs when the caller has it (the
/// first preconditioning is then not repeated). Returns the iterations (= products).
#[allow(clippy::too_many_arguments)]
pub(super) fn gmres(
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
            // Modified Gram-Schmidt: h_ij = w.v_i, w -= h_ij v_i, each subtraction in one pass
            // with the next product (the same bits as separate passes).
            let mut hij = dot(&gm.w, &gm.v[0]);
            for (i, ci) in col[..=j].iter_mut().enumerate() {
                *ci = hij;
                let next = (i < j).then(|| &gm.v[i + 1][..]);
                hij = sub_scaled_dot(&mut gm.w, &gm.v[i], hij, next);
            }
            let hn = hij.sqrt();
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
