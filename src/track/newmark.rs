//! The flexible track's solve for Newmark's average acceleration (Newmark 1959; the
//! trapezoidal rule): x = A^-1 b with A = M + h/2 C + h^2/4 K, by blocks.
//!
//! On the uniform sleeper grid (x_i = (i + 1) L / P, P = sleepers + 1) A falls apart: the
//! orthonormal discrete sine transform (DST-I, S^_ic = sqrt(2/P) sin(pi (i+1)(c+1) / P); Press
//! et al., "Numerical Recipes", 3rd ed., sec. 12.4) of the sleepers' and ballast bodies' five
//! fields diagonalises the fastenings (the same at every sleeper), the sleepers' own springs
//! and the ballast's shear chain with its fixed ends (eq. 3: the Dirichlet second difference),
//! and each rail mode samples the sleepers as +-S^ of the column it folds onto (`kernels`).
//! So A is one block per column (the rail modes folded onto it, 12 for 120 modes, and the
//! column's 5 support fields: 17) plus the modes that vanish at every sleeper (1 x 1).
//!
//! [`TrackBlocks`] holds the blocks of M, C and K (probed once per track through
//! `generalized_forces`); [`NewmarkSolver`] the blocks' inverses for one step h, from their
//! Cholesky factors (nalgebra; cheap: 59 blocks of 17 x 17 for the defaults). The inverses are
//! applied as dense matrix-vector products, four columns' blocks interleaved on contiguous
//! storage (`BlockSlots`), which for blocks of 17 costs a fraction of the two triangular
//! solves through nalgebra's general code.

use nalgebra::DMatrix;

use super::flexible::FlexibleTrack;
use super::kernels::{dots6, padded_len, slot, FIELDS};
use super::TrackError;

/// Support fields per sleeper: its vertical, lateral and roll motion and its two ballast
/// bodies.
const SUPPORT: usize = 5;

/// The blocks of M, C and K of the flexible track under the DST of its support fields.
#[derive(Clone, Debug)]
pub struct TrackBlocks {
    /// Per column: the rail DOFs folded onto it (the block's first rows), then its blocks of
    /// M, C and K (the rail DOFs, then the 5 support fields).
    rails: Vec<Vec<usize>>,
    blocks: Vec<[DMatrix<f64>; 3]>,
    /// The modes that vanish at every sleeper: DOF and (M, C, K) on the diagonal.
    lone: Vec<(usize, [f64; 3])>,
    /// Each sleeper's five support DOFs.
    support: Vec<[usize; SUPPORT]>,
    /// S^ (without the factor sqrt(2/P)) row-major `[sleeper][column]`, each row padded for
    /// `kernels::dots6` (S^ is symmetric: row i is also column i), and the factor.
    s_hat: Vec<f64>,
    scale: f64,
    dof: usize,
}

impl TrackBlocks {
    /// The blocks of `track`'s M, C and K. Errors when the sleepers are not on the uniform grid
    /// (the transform then does not decouple the columns).
    pub fn new(track: &FlexibleTrack) -> Result<TrackBlocks, TrackError> {
        let lay = track.layout();
        let (ns, n) = (lay.sleepers, lay.modes);
        let p = ns + 1;
        let length = track.params().beam_length;
        let pitch = length / p as f64;
        let on_grid = track
            .sleeper_positions()
            .iter()
            .enumerate()
            .all(|(i, &x)| (x - (i + 1) as f64 * pitch).abs() <= 1e-9 * length);
        if !on_grid {
            return Err(TrackError::new(
                "the Newmark track integrator needs the sleepers on the uniform grid \
                 L / (sleepers + 1)"
                    .to_string(),
            ));
        }
        let pad = padded_len(ns) / FIELDS;
        let mut s_hat = vec![0.0; ns * pad];
        for i in 0..ns {
            for c in 0..ns {
                // sin(pi m / P) with m = (i + 1)(c + 1) mod 2P: exact symmetry in (i, c).
                let m = ((i + 1) * (c + 1)) % (2 * p);
                s_hat[i * pad + c] = (std::f64::consts::PI * m as f64 / p as f64).sin();
            }
        }
        let scale = (2.0 / p as f64).sqrt();
        let support: Vec<[usize; SUPPORT]> = (0..ns)
            .map(|i| {
                let s = |c| lay.sleeper(i, c);
                [s(0), s(1), s(2), lay.ballast(i, 0), lay.ballast(i, 1)]
            })
            .collect();
        let mut rails = vec![Vec::new(); ns];
        let mut lone_dofs = Vec::new();
        for side in 0..2 {
            for motion in 0..3 {
                for k in 0..n {
                    let dof = lay.rail_mode(side, motion, k);
                    match (k + 1) % (2 * p) {
                        r if r == 0 || r == p => lone_dofs.push(dof),
                        r if r < p => rails[r - 1].push(dof),
                        r => rails[2 * p - r - 1].push(dof),
                    }
                }
            }
        }
        for r in &mut rails {
            r.sort_unstable();
        }
        let nt = lay.dof();
        let mass = track.mass_diagonal();
        let zero = vec![0.0; nt];
        let (mut kx, mut cx) = (vec![0.0; nt], vec![0.0; nt]);
        let mut e = vec![0.0; nt];
        let mut blocks = Vec::with_capacity(ns);
        for c in 0..ns {
            let m = rails[c].len() + SUPPORT;
            // Basis vector j of column c into `e` (a rail unit vector or a support field's S^).
            let fill = |j: usize, e: &mut [f64], sign: f64| {
                if j < rails[c].len() {
                    e[rails[c][j]] = sign;
                } else {
                    for (i, sup) in support.iter().enumerate() {
                        e[sup[j - rails[c].len()]] = sign * scale * s_hat[i * pad + c];
                    }
                }
            };
            // t_i . x for the basis vector i of column c.
            let project = |i: usize, x: &[f64]| -> f64 {
                if i < rails[c].len() {
                    x[rails[c][i]]
                } else {
                    let f = i - rails[c].len();
                    support
                        .iter()
                        .enumerate()
                        .map(|(s, sup)| scale * s_hat[s * pad + c] * x[sup[f]])
                        .sum()
                }
            };
            let mut bl = [DMatrix::zeros(m, m), DMatrix::zeros(m, m), DMatrix::zeros(m, m)];
            for j in 0..m {
                fill(j, &mut e, 1.0);
                track.generalized_forces(&e, &zero, None, &mut kx);
                track.generalized_forces(&zero, &e, None, &mut cx);
                let mx: Vec<f64> = e.iter().zip(mass).map(|(e, m)| e * m).collect();
                fill(j, &mut e, 0.0);
                for i in 0..m {
                    bl[0][(i, j)] = project(i, &mx);
                    bl[1][(i, j)] = -project(i, &cx);
                    bl[2][(i, j)] = -project(i, &kx);
                }
            }
            blocks.push(bl);
        }
        let lone = lone_dofs
            .into_iter()
            .map(|d| {
                e[d] = 1.0;
                track.generalized_forces(&e, &zero, None, &mut kx);
                track.generalized_forces(&zero, &e, None, &mut cx);
                e[d] = 0.0;
                (d, [mass[d], -cx[d], -kx[d]])
            })
            .collect();
        Ok(TrackBlocks { rails, blocks, lone, support, s_hat, scale, dof: nt })
    }

    /// The inverses of the blocks of A = M + h/2 C + h^2/4 K for the step `h` (s), from their
    /// Cholesky factors (each block symmetrised first: the probed blocks are symmetric to
    /// round-off), stored interleaved across the columns (`BlockSlots`).
    pub fn factor(&self, h: f64) -> Result<NewmarkSolver, TrackError> {
        let (ch, kh) = (0.5 * h, 0.25 * h * h);
        let slots = BlockSlots::new(&self.rails);
        let mut inverse = vec![0.0; slots.len() * slots.size];
        for (c, [m, cm, k]) in self.blocks.iter().enumerate() {
            let a = m + cm * ch + k * kh;
            let a = (&a + a.transpose()) * 0.5;
            let chol = a.cholesky().ok_or_else(|| {
                TrackError::new(format!(
                    "Newmark track: M + h/2 C + h^2/4 K not positive definite at h = {h} s"
                ))
            })?;
            let inv = chol.inverse();
            let rails = self.rails[c].len();
            for i in 0..inv.nrows() {
                for j in 0..inv.ncols() {
                    let (pi, pj) = (slots.padded(rails, i), slots.padded(rails, j));
                    inverse[slots.inverse_slot(c, pi, pj)] = inv[(i, j)];
                }
            }
        }
        let lone =
            self.lone.iter().map(|&(d, [m, c, k])| (d, 1.0 / (m + ch * c + kh * k))).collect();
        let rail_slots = self
            .rails
            .iter()
            .enumerate()
            .flat_map(|(c, r)| r.iter().enumerate().map(move |(j, &d)| (d, (c, j))))
            .map(|(d, (c, j))| (d, slots.slot(c, j)))
            .collect();
        let support_slots = self
            .support
            .iter()
            .enumerate()
            .flat_map(|(i, sup)| sup.iter().enumerate().map(move |(f, &d)| (d, slot(i, f))))
            .collect();
        Ok(NewmarkSolver {
            h,
            inverse,
            lone,
            work: Work {
                fields: vec![0.0; padded_len(self.support.len())],
                rhs: vec![0.0; slots.len()],
                sol: vec![0.0; slots.len()],
            },
            rail_slots,
            support_slots,
            slots,
            blocks: self.clone_layout(),
        })
    }

    fn clone_layout(&self) -> Layout {
        Layout {
            support: self.support.clone(),
            s_hat: self.s_hat.clone(),
            scale: self.scale,
            dof: self.dof,
        }
    }
}

/// The transform's layout, shared by the blocks and their factors.
#[derive(Clone, Debug)]
struct Layout {
    support: Vec<[usize; SUPPORT]>,
    s_hat: Vec<f64>,
    scale: f64,
    dof: usize,
}

/// Work space of a solve.
#[derive(Debug)]
struct Work {
    /// The support fields in the padded layout of `kernels` (field 5 stays zero).
    fields: Vec<f64>,
    /// The blocks' right-hand sides and solutions (`BlockSlots`).
    rhs: Vec<f64>,
    sol: Vec<f64>,
}

/// Lanes of the interleaved block storage: four columns' blocks side by side.
const BLOCK_LANES: usize = 4;

/// The interleaved storage of the blocks: every block padded to the largest (its rail DOFs
/// first, zeros up to the largest rail count, then the 5 support fields), four columns'
/// blocks side by side in lanes, so that one pass of 4-wide multiply-adds applies four
/// blocks' inverses at once (on contiguous storage, without a call per block column).
#[derive(Clone, Debug)]
struct BlockSlots {
    /// The largest rail count and block size.
    rails: usize,
    size: usize,
    /// Groups of `BLOCK_LANES` columns.
    groups: usize,
}

impl BlockSlots {
    fn new(rails: &[Vec<usize>]) -> BlockSlots {
        let r = rails.iter().map(|r| r.len()).max().unwrap_or(0);
        BlockSlots { rails: r, size: r + SUPPORT, groups: rails.len().div_ceil(BLOCK_LANES) }
    }

    /// Entries of one vector of all blocks.
    fn len(&self) -> usize {
        self.groups * self.size * BLOCK_LANES
    }

    /// The padded index of entry `i` of a block with `rails` rail DOFs.
    fn padded(&self, rails: usize, i: usize) -> usize {
        if i < rails {
            i
        } else {
            self.rails + i - rails
        }
    }

    /// Entry `i` (padded) of column `c`'s block in a vector: `[group][i][lane]`.
    fn slot(&self, c: usize, i: usize) -> usize {
        ((c / BLOCK_LANES) * self.size + i) * BLOCK_LANES + c % BLOCK_LANES
    }

    /// Entry (i, j) (padded) of column `c`'s block in the inverses: `[group][i][j][lane]`.
    fn inverse_slot(&self, c: usize, i: usize, j: usize) -> usize {
        (((c / BLOCK_LANES) * self.size + i) * self.size + j) * BLOCK_LANES + c % BLOCK_LANES
    }
}

/// `sol = inv rhs` for every block of the interleaved storage (`BlockSlots`, blocks of
/// `size`): each entry a plain running sum from zero over the block's columns in order, the
/// same products and sums as a sum of the inverse's columns (the padding adds zeros). Compiled
/// also for AVX2 (no FMA: bit-identical on every CPU).
#[multiversion::multiversion(targets("x86_64+avx2"))]
fn block_products(size: usize, inv: &[f64], rhs: &[f64], sol: &mut [f64]) {
    let vec = size * BLOCK_LANES;
    for ((inv, rhs), sol) in
        inv.chunks_exact(size * vec).zip(rhs.chunks_exact(vec)).zip(sol.chunks_exact_mut(vec))
    {
        for (row, out) in inv.chunks_exact(vec).zip(sol.chunks_exact_mut(BLOCK_LANES)) {
            let mut acc = [0.0f64; BLOCK_LANES];
            for (a, r) in row.chunks_exact(BLOCK_LANES).zip(rhs.chunks_exact(BLOCK_LANES)) {
                for l in 0..BLOCK_LANES {
                    acc[l] += a[l] * r[l];
                }
            }
            out.copy_from_slice(&acc);
        }
    }
}

/// The factorised A = M + h/2 C + h^2/4 K of one step h: x = A^-1 b by blocks.
#[derive(Debug)]
pub struct NewmarkSolver {
    /// The step (s) the factors are for.
    pub h: f64,
    /// The blocks' inverses, interleaved (`BlockSlots::inverse_slot`).
    inverse: Vec<f64>,
    lone: Vec<(usize, f64)>,
    /// The rail DOFs' and the support DOFs' slots (in the blocks' vectors, in the padded
    /// fields of `kernels`).
    rail_slots: Vec<(usize, usize)>,
    support_slots: Vec<(usize, usize)>,
    slots: BlockSlots,
    blocks: Layout,
    work: Work,
}

impl NewmarkSolver {
    /// x = A^-1 b (both of the track's length): transform the support fields (S^ b, as the
    /// sleeper products of `generalized_forces`, `kernels::dots6`), solve each column's block
    /// with its Cholesky factor, the lone modes by their diagonal, transform back (S^ is its
    /// own inverse).
    pub fn solve(&mut self, b: &[f64], x: &mut [f64]) {
        let lay = &self.blocks;
        assert!(b.len() == lay.dof && x.len() == lay.dof, "Newmark solve: length mismatch");
        let w = &mut self.work;
        let sl = &self.slots;
        let ns = lay.support.len();
        let pad = padded_len(ns) / FIELDS;
        for &(d, k) in &self.support_slots {
            w.fields[k] = b[d];
        }
        for &(d, k) in &self.rail_slots {
            w.rhs[k] = b[d];
        }
        for c in 0..ns {
            let hat = dots6(&lay.s_hat[c * pad..(c + 1) * pad], &w.fields);
            for (f, &h) in hat[..SUPPORT].iter().enumerate() {
                w.rhs[sl.slot(c, sl.rails + f)] = lay.scale * h;
            }
        }
        block_products(sl.size, &self.inverse, &w.rhs, &mut w.sol);
        for &(d, k) in &self.rail_slots {
            x[d] = w.sol[k];
        }
        for c in 0..ns {
            for f in 0..SUPPORT {
                w.fields[slot(c, f)] = w.sol[sl.slot(c, sl.rails + f)];
            }
        }
        for &(d, inv) in &self.lone {
            x[d] = b[d] * inv;
        }
        for (i, sup) in lay.support.iter().enumerate() {
            let back = dots6(&lay.s_hat[i * pad..(i + 1) * pad], &w.fields);
            for (f, &d) in sup.iter().enumerate() {
                x[d] = lay.scale * back[f];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::{TrackParams, WheelForces, WheelRailForce};
    use nalgebra::DVector;

    /// The track's dense M + h/2 C + h^2/4 K, probed column by column.
    fn dense_newmark_matrix(track: &FlexibleTrack, h: f64) -> DMatrix<f64> {
        let n = track.layout().dof();
        let (zero, mut e) = (vec![0.0; n], vec![0.0; n]);
        let (mut kx, mut cx) = (vec![0.0; n], vec![0.0; n]);
        let mut a = DMatrix::zeros(n, n);
        for j in 0..n {
            e[j] = 1.0;
            track.generalized_forces(&e, &zero, None, &mut kx);
            track.generalized_forces(&zero, &e, None, &mut cx);
            e[j] = 0.0;
            for i in 0..n {
                a[(i, j)] = -0.25 * h * h * kx[i] - 0.5 * h * cx[i];
            }
            a[(j, j)] += track.mass_diagonal()[j];
        }
        a
    }

    /// The block solve against a dense Cholesky solve of the probed A = M + h/2 C + h^2/4 K
    /// (70 modes on the default 59 sleepers: columns with two modes per rail field and with one,
    /// and the mode k = 60 that vanishes at every sleeper), for a wheel load's generalized force
    /// and a mixed vector: equal to 1e-11 of the largest entry. This checks that A has no
    /// coupling outside the blocks (the DST's decoupling on the uniform grid).
    #[test]
    fn block_solve_matches_the_dense_solve() {
        let tp = TrackParams { mode_count: 70, ..TrackParams::default() };
        let track = FlexibleTrack::centred(tp, 1.25).unwrap();
        let n = track.layout().dof();
        let blocks = TrackBlocks::new(&track).unwrap();
        for h in [2e-5, 1e-4] {
            let mut solver = blocks.factor(h).unwrap();
            let chol = dense_newmark_matrix(&track, h).cholesky().unwrap();
            let mut f: WheelForces = [[WheelRailForce::default(); 2]; 2];
            f[0][1] = WheelRailForce {
                vertical: 6e4,
                lateral: -2e4,
                contact_offset: 0.01,
                roll_moment: 0.0,
            };
            let mut g = vec![0.0; n];
            track.generalized_forces(&vec![0.0; n], &vec![0.0; n], Some(&f), &mut g);
            let mixed: Vec<f64> = (0..n).map(|i| ((i * 37 % 101) as f64 - 50.0) * 1e3).collect();
            for b in [g, mixed] {
                let dense = chol.solve(&DVector::from_column_slice(&b));
                let mut x = vec![0.0; n];
                solver.solve(&b, &mut x);
                let scale = dense.iter().fold(0.0f64, |m, y| m.max(y.abs()));
                let err = x.iter().zip(dense.iter()).fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
                assert!(err <= 1e-11 * scale, "h {h}: block solve off by {err} of {scale}");
            }
        }
    }

    /// Newmark's average acceleration conserves the energy of the undamped, unloaded linear
    /// track (the trapezoidal rule: T + U is invariant for M a + K q = 0; Hughes, "The Finite
    /// Element Method", 2000, sec. 9.1): with all damping off, from a deflected and moving
    /// start, 200 steps of 1 ms (about 30 times the explicit limit of the top mode) keep
    /// T + U within 1e-9 relative. A wrong block (the solve not A^-1) would not conserve it.
    #[test]
    fn undamped_track_conserves_energy_under_newmark() {
        let tp = TrackParams::undamped(30);
        let track = FlexibleTrack::centred(tp, 1.25).unwrap();
        let n = track.layout().dof();
        let h = 1e-3;
        let mut solver = TrackBlocks::new(&track).unwrap().factor(h).unwrap();
        let mut q: Vec<f64> = (0..n).map(|i| 1e-4 * ((i * 13 % 17) as f64 / 17.0 - 0.5)).collect();
        let mut v: Vec<f64> = (0..n).map(|i| 1e-2 * ((i * 7 % 11) as f64 / 11.0 - 0.5)).collect();
        let mut g = vec![0.0; n];
        let mut a = vec![0.0; n];
        track.generalized_forces(&q, &vec![0.0; n], None, &mut g);
        for ((a, g), m) in a.iter_mut().zip(&g).zip(track.mass_diagonal()) {
            *a = g / m;
        }
        let energy = |q: &[f64], v: &[f64]| {
            let (t, u) = track.energy_parts(q, v);
            t + u
        };
        let e0 = energy(&q, &v);
        let (mut qs, mut vs) = (vec![0.0; n], vec![0.0; n]);
        for _ in 0..200 {
            for j in 0..n {
                qs[j] = q[j] + h * v[j] + 0.25 * h * h * a[j];
                vs[j] = v[j] + 0.5 * h * a[j];
            }
            track.generalized_forces(&qs, &vs, None, &mut g);
            solver.solve(&g, &mut a);
            for j in 0..n {
                q[j] = qs[j] + 0.25 * h * h * a[j];
                v[j] = vs[j] + 0.5 * h * a[j];
            }
        }
        let e = energy(&q, &v);
        assert!(((e - e0) / e0).abs() < 1e-9, "energy {e0} J -> {e} J");
    }
}
