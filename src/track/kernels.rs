//! The flexible track's hot loops: the rail's modal fields sampled at the sleepers and the
//! sleepers' forces projected back on the modes. Both are products with the (constant) matrix
//! of mode shapes at the supports, S_ik = sin(k pi x_i / L).
//!
//! With the sleepers on the uniform grid x_i = i L / P (i = 1..P-1, P = sleepers + 1: the
//! default 59 sleepers at 0.6 m on the 36 m beam), the mode shapes alias: sin(k pi i / P) has
//! period 2P in k and is odd about k = P, so mode k samples the supports exactly like mode
//! k mod 2P, or minus mode 2P - (k mod 2P), and modes k = P and 2P vanish at every support (the
//! discrete sine transform DST-I; e.g. Press et al., "Numerical Recipes", 3rd ed., sec. 12.4).
//! The modal fields are then folded onto P - 1 reduced columns before sampling, and the
//! projection is computed on the reduced columns and unfolded: for 120 modes on 59 sleepers
//! half the work of the dense product, and the reduced matrix sin(pi i c / P) is symmetric, so
//! one copy serves both directions. Off the grid the dense matrix is used.
//!
//! Data layout: the six fields (rail side 0/1 x vertical, lateral, torsion, index
//! 3 side + motion) are stored in groups of four points, `[point / 4][field][point % 4]`
//! ("array of structures of arrays"), padded with zeros to a multiple of four, so the kernel
//! runs over one contiguous slice with four independent lanes per field. The sums are plain
//! multiply-adds in a fixed lane order (no FMA), so the results are bit-identical with and
//! without the AVX version chosen at run time.

/// Fields per point (two rails x three motions).
pub const FIELDS: usize = 6;
/// Points per group of the padded layout.
const LANES: usize = 4;

/// Number of padded entries for `points` points of six fields.
pub fn padded_len(points: usize) -> usize {
    points.div_ceil(LANES) * LANES * FIELDS
}

/// Index of field `b` of point `j` in the padded layout.
#[inline]
pub fn slot(j: usize, b: usize) -> usize {
    (j / LANES) * LANES * FIELDS + b * LANES + j % LANES
}

/// `[row . f_b]` for the six fields `f_b` of `f` (padded layout, `row` padded with zeros to
/// the same number of points): the fields' values at the point whose mode shapes (or, for the
/// projection, whose transposed row) `row` holds. Four lanes per field, each lane a plain
/// running sum of products, the lanes added as (0 + 2) + (1 + 3).
pub fn dots6(row: &[f64], f: &[f64]) -> [f64; FIELDS] {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx") {
            // SAFETY: the CPU supports AVX (checked just above).
            return unsafe { dots6_avx(row, f) };
        }
    }
    dots6_portable(row, f)
}

/// `dots6` in portable code (the compiler's own vectorisation).
fn dots6_portable(row: &[f64], f: &[f64]) -> [f64; FIELDS] {
    let mut acc = [[0.0f64; LANES]; FIELDS];
    for (r, g) in row.chunks_exact(LANES).zip(f.chunks_exact(LANES * FIELDS)) {
        for (a, x) in acc.iter_mut().zip(g.chunks_exact(LANES)) {
            for l in 0..LANES {
                a[l] += r[l] * x[l];
            }
        }
    }
    acc.map(|a| (a[0] + a[2]) + (a[1] + a[3]))
}

/// `dots6` with one 256-bit register per field: the same multiplies and adds in the same
/// order as `dots6_portable` (no FMA), so the results are bit-identical. LLVM's own
/// vectorisation of the portable loop transposes the fields into registers and measured about
/// twice slower.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn dots6_avx(row: &[f64], f: &[f64]) -> [f64; FIELDS] {
    use std::arch::x86_64::{
        _mm256_add_pd, _mm256_loadu_pd, _mm256_mul_pd, _mm256_setzero_pd, _mm256_storeu_pd,
    };
    let mut acc = [_mm256_setzero_pd(); FIELDS];
    for (r, g) in row.chunks_exact(LANES).zip(f.chunks_exact(LANES * FIELDS)) {
        // SAFETY: `r` holds 4 and `g` 24 doubles (chunks_exact), so every load is in bounds.
        let rv = _mm256_loadu_pd(r.as_ptr());
        for (b, a) in acc.iter_mut().enumerate() {
            let x = _mm256_loadu_pd(g.as_ptr().add(b * LANES));
            *a = _mm256_add_pd(*a, _mm256_mul_pd(rv, x));
        }
    }
    let mut out = [0.0; FIELDS];
    for (o, a) in out.iter_mut().zip(acc) {
        let mut l = [0.0; LANES];
        // SAFETY: `l` holds 4 doubles.
        _mm256_storeu_pd(l.as_mut_ptr(), a);
        *o = (l[0] + l[2]) + (l[1] + l[3]);
    }
    out
}

/// Number of wheels whose mode-shape rows `dots_wheels` takes at once.
pub const WHEELS: usize = 4;

/// `(rows_w . a, rows_w . c)` for the four rows w of `rows` (row-major, each `a.len()` long):
/// the rail's displacement field `a` and velocity field `c` (one modal block each) under the
/// four wheels. Each vector is loaded once for the four rows. Lanes of four, added as
/// (0 + 2) + (1 + 3), then the tail in order: bit-identical with and without AVX.
pub fn dots_wheels(rows: &[f64], a: &[f64], c: &[f64]) -> [[f64; WHEELS]; 2] {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx") {
            // SAFETY: the CPU supports AVX (checked just above).
            return unsafe { dots_wheels_avx(rows, a, c) };
        }
    }
    dots_wheels_portable(rows, a, c)
}

/// The tail of `dots_wheels` beyond the last full lane group, added to the lane sums.
fn wheels_tail(rows: &[f64], a: &[f64], c: &[f64], sums: &mut [[f64; WHEELS]; 2]) {
    let n = a.len();
    for j in n - n % LANES..n {
        for w in 0..WHEELS {
            sums[0][w] += rows[w * n + j] * a[j];
            sums[1][w] += rows[w * n + j] * c[j];
        }
    }
}

/// `dots_wheels` in portable code.
fn dots_wheels_portable(rows: &[f64], a: &[f64], c: &[f64]) -> [[f64; WHEELS]; 2] {
    let n = a.len();
    let mut acc = [[[0.0f64; LANES]; WHEELS]; 2];
    for j in (0..n - n % LANES).step_by(LANES) {
        for w in 0..WHEELS {
            let r = &rows[w * n + j..w * n + j + LANES];
            for l in 0..LANES {
                acc[0][w][l] += r[l] * a[j + l];
                acc[1][w][l] += r[l] * c[j + l];
            }
        }
    }
    let mut sums = acc.map(|f| f.map(|x| (x[0] + x[2]) + (x[1] + x[3])));
    wheels_tail(rows, a, c, &mut sums);
    sums
}

/// `dots_wheels` with 256-bit registers, the same operations in the same order.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn dots_wheels_avx(rows: &[f64], a: &[f64], c: &[f64]) -> [[f64; WHEELS]; 2] {
    use std::arch::x86_64::{
        _mm256_add_pd, _mm256_loadu_pd, _mm256_mul_pd, _mm256_setzero_pd, _mm256_storeu_pd,
    };
    let n = a.len();
    assert!(rows.len() >= WHEELS * n && c.len() >= n, "dots_wheels: rows or c too short");
    let mut acc = [[_mm256_setzero_pd(); WHEELS]; 2];
    for j in (0..n - n % LANES).step_by(LANES) {
        // SAFETY: j + 4 <= n, and every row holds n doubles (asserted above).
        let av = _mm256_loadu_pd(a.as_ptr().add(j));
        let cv = _mm256_loadu_pd(c.as_ptr().add(j));
        let [acc_a, acc_c] = &mut acc;
        for (w, (sa, sc)) in acc_a.iter_mut().zip(acc_c.iter_mut()).enumerate() {
            let r = _mm256_loadu_pd(rows.as_ptr().add(w * n + j));
            *sa = _mm256_add_pd(*sa, _mm256_mul_pd(r, av));
            *sc = _mm256_add_pd(*sc, _mm256_mul_pd(r, cv));
        }
    }
    let mut sums = [[0.0; WHEELS]; 2];
    for (s, f) in sums.iter_mut().zip(acc) {
        for (o, v) in s.iter_mut().zip(f) {
            let mut l = [0.0; LANES];
            // SAFETY: `l` holds 4 doubles.
            _mm256_storeu_pd(l.as_mut_ptr(), v);
            *o = (l[0] + l[2]) + (l[1] + l[3]);
        }
    }
    wheels_tail(rows, a, c, &mut sums);
    sums
}

/// Modes `first..first + len` of a fold, on columns `column + j * step` (j = 0..len, step
/// +1, -1, or 0 for a single mode) with sign `sign`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FoldRun {
    pub first: usize,
    pub len: usize,
    pub column: usize,
    pub step: isize,
    pub sign: f64,
}

impl FoldRun {
    /// The runs of `fold` (each mode in exactly one run, in mode order).
    fn of(fold: &[(usize, f64)]) -> Vec<FoldRun> {
        let mut runs: Vec<FoldRun> = Vec::new();
        for (k, &(c, sg)) in fold.iter().enumerate() {
            if let Some(r) = runs.last_mut() {
                let last = r.column as isize + (r.len as isize - 1) * r.step;
                let step = c as isize - last;
                let joins = r.sign == sg && sg != 0.0 && step.abs() == 1;
                if joins && (r.len == 1 || step == r.step) {
                    r.step = step;
                    r.len += 1;
                    continue;
                }
            }
            runs.push(FoldRun { first: k, len: 1, column: c, step: 0, sign: sg });
        }
        runs
    }

    /// The run's columns in increasing order (the run's modes visit them in reverse when
    /// `step` is -1).
    #[inline]
    pub fn columns(&self) -> std::ops::Range<usize> {
        if self.step < 0 {
            self.column + 1 - self.len..self.column + 1
        } else {
            self.column..self.column + self.len
        }
    }
}

/// The mode shapes at the supports in the form the kernels use.
#[derive(Clone, Debug, PartialEq)]
pub struct SupportBasis {
    /// For each mode k (0-based), its reduced column and sign; sign 0 where the mode vanishes
    /// at every support.
    pub fold: Vec<(usize, f64)>,
    /// Number of reduced columns.
    pub cols: usize,
    /// The inverse of `fold`: the modes of each reduced column with their signs, by column and
    /// within a column by mode (`col_start[c]..col_start[c + 1]` indexes `col_modes`); the
    /// vanishing modes are in none.
    col_modes: Vec<(usize, f64)>,
    col_start: Vec<usize>,
    /// `fold` as runs of consecutive modes whose columns step by +1, -1 or 0 with one sign,
    /// for the unfolding loops (contiguous slices instead of a gather per mode).
    pub runs: Vec<FoldRun>,
    /// Number of supports.
    pub rows: usize,
    /// Row-major `[support][reduced column]`, each row padded to a multiple of four.
    s: Vec<f64>,
    /// Row-major `[reduced column][support]`, padded alike; empty when `s` is symmetric
    /// (then `s` serves both directions).
    s_t: Vec<f64>,
}

impl SupportBasis {
    /// The basis for supports at `x` (m) on a hinged beam of `length` with `modes` modes.
    pub fn new(x: &[f64], length: f64, modes: usize) -> SupportBasis {
        let rows = x.len();
        let p = rows + 1;
        let pitch = length / p as f64;
        let on_grid = x
            .iter()
            .enumerate()
            .all(|(i, &xi)| (xi - (i + 1) as f64 * pitch).abs() <= 1e-9 * length);
        let pi = std::f64::consts::PI;
        if on_grid && p - 1 <= modes {
            let fold = (1..=modes)
                .map(|k| match k % (2 * p) {
                    r if r == 0 || r == p => (0, 0.0),
                    r if r < p => (r - 1, 1.0),
                    r => (2 * p - r - 1, -1.0),
                })
                .collect();
            let cols = p - 1;
            let pad = padded_len(cols) / FIELDS;
            let mut s = vec![0.0; rows * pad];
            for i in 0..rows {
                for c in 0..cols {
                    // sin(pi m / P) with m = (i + 1)(c + 1) mod 2P: exact symmetry in (i, c).
                    let m = ((i + 1) * (c + 1)) % (2 * p);
                    s[i * pad + c] = (pi * m as f64 / p as f64).sin();
                }
            }
            SupportBasis::with_columns(fold, cols, rows, s, Vec::new())
        } else {
            let fold = (0..modes).map(|k| (k, 1.0)).collect();
            let cols = modes;
            let (pad_c, pad_r) = (padded_len(cols) / FIELDS, padded_len(rows) / FIELDS);
            let mut s = vec![0.0; rows * pad_c];
            let mut s_t = vec![0.0; cols * pad_r];
            for (i, &xi) in x.iter().enumerate() {
                for c in 0..cols {
                    let v = ((c + 1) as f64 * pi * xi / length).sin();
                    s[i * pad_c + c] = v;
                    s_t[c * pad_r + i] = v;
                }
            }
            SupportBasis::with_columns(fold, cols, rows, s, s_t)
        }
    }

    /// The basis with the inverse of `fold` (each column's modes in increasing order).
    fn with_columns(
        fold: Vec<(usize, f64)>,
        cols: usize,
        rows: usize,
        s: Vec<f64>,
        s_t: Vec<f64>,
    ) -> SupportBasis {
        let mut col_modes = Vec::with_capacity(fold.len());
        let mut col_start = Vec::with_capacity(cols + 1);
        for c in 0..cols {
            col_start.push(col_modes.len());
            col_modes.extend(
                fold.iter()
                    .enumerate()
                    .filter(|(_, &(fc, sg))| fc == c && sg != 0.0)
                    .map(|(k, &(_, sg))| (k, sg)),
            );
        }
        col_start.push(col_modes.len());
        let runs = FoldRun::of(&fold);
        SupportBasis { fold, cols, col_modes, col_start, runs, rows, s, s_t }
    }

    /// The modes folded onto reduced column `c` with their signs, in increasing mode order.
    #[inline]
    pub fn column_modes(&self, c: usize) -> &[(usize, f64)] {
        &self.col_modes[self.col_start[c]..self.col_start[c + 1]]
    }

    /// Row `i` of S (padded): the reduced mode shapes at support `i`.
    #[inline]
    pub fn support_row(&self, i: usize) -> &[f64] {
        let pad = padded_len(self.cols) / FIELDS;
        &self.s[i * pad..(i + 1) * pad]
    }

    /// Row `c` of S^T (padded): reduced column `c` at every support.
    #[inline]
    pub fn column_row(&self, c: usize) -> &[f64] {
        if self.s_t.is_empty() {
            self.support_row(c)
        } else {
            let pad = padded_len(self.rows) / FIELDS;
            &self.s_t[c * pad..(c + 1) * pad]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The AVX kernel gives bit for bit the portable kernel's sums (determinism across CPUs).
    #[test]
    fn avx_and_portable_kernels_agree_bit_for_bit() {
        let row: Vec<f64> = (0..64).map(|i| ((i * 31 % 17) as f64 - 8.3).sin()).collect();
        let f: Vec<f64> =
            (0..64 * FIELDS).map(|i| ((i * 13 % 29) as f64 * 0.37).cos() * 1e3).collect();
        let portable = dots6_portable(&row, &f);
        assert_eq!(dots6(&row, &f).map(f64::to_bits), portable.map(f64::to_bits));
        for n in [120, 7] {
            let rows: Vec<f64> =
                (0..WHEELS * n).map(|i| ((i * 7 % 23) as f64 * 0.11).sin()).collect();
            let (a, c) = (&f[..n], &f[n..2 * n]);
            let bits = |x: [[f64; WHEELS]; 2]| x.map(|r| r.map(f64::to_bits));
            assert_eq!(bits(dots_wheels(&rows, a, c)), bits(dots_wheels_portable(&rows, a, c)));
            // And against the plain sums, to rounding (1e-12 of the sum of magnitudes).
            let got = dots_wheels(&rows, a, c);
            for w in 0..WHEELS {
                let want: f64 = (0..n).map(|j| rows[w * n + j] * a[j]).sum();
                let scale: f64 = (0..n).map(|j| (rows[w * n + j] * a[j]).abs()).sum();
                assert!((got[0][w] - want).abs() <= 1e-12 * scale);
            }
        }
    }

    /// The fold's runs cover its modes in order, each mode on the column and with the sign the
    /// fold gives it (on the grid, where the folding applies, and off it).
    #[test]
    fn fold_runs_cover_the_fold() {
        for (x, modes) in [
            ((1..=59).map(|i| 0.6 * i as f64).collect::<Vec<_>>(), 120usize),
            ((1..=59).map(|i| 0.6 * i as f64).collect::<Vec<_>>(), 250usize),
            ((1..=5).map(|i| 6.0 * i as f64).collect::<Vec<_>>(), 13usize),
            ((0..50).map(|i| 0.77 + 0.6 * i as f64).collect::<Vec<_>>(), 37usize),
        ] {
            let basis = SupportBasis::new(&x, 36.0, modes);
            let mut k = 0;
            for r in &basis.runs {
                assert_eq!(r.first, k);
                let cols: Vec<usize> =
                    if r.step < 0 { r.columns().rev().collect() } else { r.columns().collect() };
                assert_eq!(cols.len(), r.len);
                for (j, c) in cols.into_iter().enumerate() {
                    assert_eq!(basis.fold[k + j], (c, r.sign), "mode {}", k + j);
                }
                k += r.len;
            }
            assert_eq!(k, modes);
            // And the inverse: each column's modes in increasing order, the vanishing in none.
            for c in 0..basis.cols {
                let want: Vec<(usize, f64)> = (0..modes)
                    .filter(|&k| basis.fold[k].0 == c && basis.fold[k].1 != 0.0)
                    .map(|k| (k, basis.fold[k].1))
                    .collect();
                assert_eq!(basis.column_modes(c), &want[..]);
            }
        }
    }

    /// The folded products equal the dense ones sum_k sin(k pi x_i / L) f_k (and the
    /// transposed) to rounding (1e-12 relative to sum_k |f_k|: the dense sines of arguments up
    /// to 250 pi carry about 1e-13 absolute error), on the grid where
    /// the folding applies and off it (dense fallback).
    #[test]
    fn folded_products_match_the_dense_mode_shape_sums() {
        let l = 36.0;
        for (x, modes) in [
            ((1..=59).map(|i| 0.6 * i as f64).collect::<Vec<_>>(), 120usize),
            ((1..=59).map(|i| 0.6 * i as f64).collect::<Vec<_>>(), 250usize),
            ((0..50).map(|i| 0.77 + 0.6 * i as f64).collect::<Vec<_>>(), 37usize),
        ] {
            let basis = SupportBasis::new(&x, l, modes);
            let field = |k: usize, b: usize| ((k * 7 + b * 13) % 17) as f64 - 8.0 + 0.1 * b as f64;
            let mut folded = vec![0.0; padded_len(basis.cols)];
            for k in 0..modes {
                let (c, sg) = basis.fold[k];
                for b in 0..FIELDS {
                    folded[slot(c, b)] += sg * field(k, b);
                }
            }
            for (i, &xi) in x.iter().enumerate() {
                let got = dots6(basis.support_row(i), &folded);
                for (b, g) in got.iter().enumerate() {
                    let terms = (0..modes).map(|k| {
                        (((k + 1) as f64 * std::f64::consts::PI * xi / l).sin(), field(k, b))
                    });
                    let (want, scale) =
                        terms.fold((0.0, 0.0), |(s, m), (sn, f)| (s + sn * f, m + f.abs()));
                    assert!(
                        (g - want).abs() <= 1e-12 * scale,
                        "support {i} field {b}: {g} vs {want}"
                    );
                }
            }
            // Projection: sum_i sin(k pi x_i / L) g_i for every mode k.
            let load = |i: usize, b: usize| ((i * 5 + b * 3) % 11) as f64 - 5.0;
            let mut seats = vec![0.0; padded_len(basis.rows)];
            for i in 0..x.len() {
                for b in 0..FIELDS {
                    seats[slot(i, b)] = load(i, b);
                }
            }
            let reduced: Vec<[f64; FIELDS]> =
                (0..basis.cols).map(|c| dots6(basis.column_row(c), &seats)).collect();
            for (k, &(c, sg)) in basis.fold.iter().enumerate() {
                for (b, r) in reduced[c].iter().enumerate() {
                    let got = sg * r;
                    let terms = x.iter().enumerate().map(|(i, &xi)| {
                        (((k + 1) as f64 * std::f64::consts::PI * xi / l).sin(), load(i, b))
                    });
                    let (want, scale) =
                        terms.fold((0.0, 0.0), |(s, m), (sn, f)| (s + sn * f, m + f.abs()));
                    assert!(
                        (got - want).abs() <= 1e-12 * scale,
                        "mode {k} field {b}: {got} vs {want}"
                    );
                }
            }
        }
    }
}
