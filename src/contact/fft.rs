//! FFT convolution of grid fields with an influence kernel (2D, zero-padded so that the circular
//! convolution equals the linear one on the grid). `rustfft` does the transforms. A convolver
//! of nx x ny also serves an nx x ny window of larger fields (`Placement`): fields vanishing
//! outside a window (the contact area) are convolved at the window's padded size.

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};
use std::sync::Arc;

/// Transform lengths up to 144 that no longer length (up to twice as long) transforms faster,
/// from a measurement of rustfft 6.4's forward transforms (f64, AVX2 planner, 24 transforms a
/// call, 18 Dec 2026): lengths with hand-written butterflies (radix 2, 3 and their products up to
/// 36, 48, 64, 128) take 0.4-1.2 ns a point, those with a factor 5 other than 40, 80 and 90
/// mostly 1.5-3 ns (30: 43 ns a transform against 23 ns for 32; 45: 70 ns against 59 ns for
/// 48), and 27 and 32 tie (27 kept: fewer points for the other direction). Only the speed
/// depends on this choice; any length >= 2 n - 1 gives the same linear convolution.
const FAST_LENGTHS: [usize; 24] =
    [1, 2, 3, 4, 5, 6, 8, 9, 12, 16, 18, 24, 27, 32, 36, 40, 48, 64, 72, 80, 81, 90, 128, 144];

/// The padded transform length for m >= 1 points: the first of `FAST_LENGTHS` >= m, past
/// them the smallest n >= m with prime factors 2 and 3 only (rustfft's fast radices).
fn fast_size(m: usize) -> usize {
    if let Some(&n) = FAST_LENGTHS.iter().find(|&&n| n >= m) {
        return n;
    }
    let mut n = m;
    loop {
        let mut k = n;
        for p in [2, 3] {
            while k.is_multiple_of(p) {
                k /= p;
            }
        }
        if k == 1 {
            return n;
        }
        n += 1;
    }
}

/// Plans and buffers for convolving nx x ny fields with kernels of offsets -(n-1)..=(n-1).
pub struct Convolver {
    nx: usize,
    ny: usize,
    px: usize,
    py: usize,
    fx: Arc<dyn Fft<f64>>,
    fy: Arc<dyn Fft<f64>>,
    ix: Arc<dyn Fft<f64>>,
    iy: Arc<dyn Fft<f64>>,
    buf: Vec<Complex<f64>>,
    tbuf: Vec<Complex<f64>>,
    scratch: Vec<Complex<f64>>,
}

impl std::fmt::Debug for Convolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Convolver({}x{} padded {}x{})", self.nx, self.ny, self.px, self.py)
    }
}

/// The spectrum of one kernel, in the convolver's transposed layout, scaled by 1/(px py).
#[derive(Clone, Debug)]
pub struct Spectrum(Vec<Complex<f64>>);

impl Convolver {
    pub fn new(nx: usize, ny: usize) -> Self {
        let px = fast_size(2 * nx - 1);
        let py = fast_size(2 * ny - 1);
        let mut planner = FftPlanner::new();
        let fx = planner.plan_fft_forward(px);
        let fy = planner.plan_fft_forward(py);
        let ix = planner.plan_fft_inverse(px);
        let iy = planner.plan_fft_inverse(py);
        let s = [&fx, &fy, &ix, &iy].iter().map(|f| f.get_inplace_scratch_len()).max().unwrap_or(0);
        Convolver {
            nx,
            ny,
            px,
            py,
            fx,
            fy,
            ix,
            iy,
            buf: vec![Complex::new(0.0, 0.0); px * py],
            tbuf: vec![Complex::new(0.0, 0.0); px * py],
            scratch: vec![Complex::new(0.0, 0.0); s],
        }
    }

    /// Floating-point operations of one two-component product (`convolve2`): a forward and an
    /// inverse complex 2D transform, about 5 N log2 N each (N = px py, Cooley-Tukey count),
    /// plus the spectral multiply (about 30 N).
    pub fn flops_per_product(&self) -> f64 {
        let n = (self.px * self.py) as f64;
        10.0 * n * n.log2() + 30.0 * n
    }

    /// Transform a kernel stored as offsets (row length 2 nx - 1, see `influence::Kernels`).
    pub fn spectrum(&mut self, kernel: &[f64]) -> Spectrum {
        let (nx, ny, px, py) = (self.nx as isize, self.ny as isize, self.px, self.py);
        let width = (2 * nx - 1) as usize;
        self.buf.iter_mut().for_each(|c| *c = Complex::new(0.0, 0.0));
        for dj in -(ny - 1)..ny {
            for di in -(nx - 1)..nx {
                let k = kernel[((dj + ny - 1) as usize) * width + (di + nx - 1) as usize];
                let r = dj.rem_euclid(py as isize) as usize;
                let c = di.rem_euclid(px as isize) as usize;
                self.buf[r * px + c] = Complex::new(k, 0.0);
            }
        }
        self.fx.process_with_scratch(&mut self.buf, &mut self.scratch);
        transpose(&self.buf, &mut self.tbuf, px, py, py);
        self.fy.process_with_scratch(&mut self.tbuf, &mut self.scratch);
        let scale = 1.0 / (px * py) as f64;
        Spectrum(self.tbuf.iter().map(|c| c * scale).collect())
    }

    /// Load the window at `at` of in1 + i in2 zero-padded and transform it: the result is in
    /// `tbuf` in the transposed layout. Rows j >= ny are zero, so only ny rows are transformed
    /// in x. (Slices rather than a per-element closure: the loops are plain copies.)
    fn forward2(&mut self, in1: &[f64], in2: &[f64], at: Placement) {
        let (nx, ny, px, py) = (self.nx, self.ny, self.px, self.py);
        let zero = Complex::new(0.0, 0.0);
        let base = at.j0 * at.stride + at.i0;
        for (j, b) in self.buf[..ny * px].chunks_exact_mut(px).enumerate() {
            let o = base + j * at.stride;
            let (head, pad) = b.split_at_mut(nx);
            for ((v, a), c) in head.iter_mut().zip(&in1[o..o + nx]).zip(&in2[o..o + nx]) {
                *v = Complex::new(*a, *c);
            }
            pad.fill(zero);
        }
        self.fx.process_with_scratch(&mut self.buf[..ny * px], &mut self.scratch);
        // Transposed: column c of the x-spectrum becomes row c (length py); zero-padded in y.
        let buf = &self.buf;
        for (c, row) in self.tbuf.chunks_exact_mut(py).enumerate() {
            let (head, pad) = row.split_at_mut(ny);
            for (v, b) in head.iter_mut().zip(buf[c..].iter().step_by(px)) {
                *v = *b;
            }
            pad.fill(zero);
        }
        self.fy.process_with_scratch(&mut self.tbuf, &mut self.scratch);
    }

    /// Inverse of `forward2` for the spectrum in `tbuf`: the ny wanted rows end in `buf`.
    fn inverse(&mut self) {
        let (ny, px, py) = (self.ny, self.px, self.py);
        self.iy.process_with_scratch(&mut self.tbuf, &mut self.scratch);
        let buf = &mut self.buf[..ny * px];
        for (c, t) in self.tbuf.chunks_exact(py).enumerate() {
            for (v, b) in buf[c..].iter_mut().step_by(px).zip(&t[..ny]) {
                *v = *b;
            }
        }
        self.ix.process_with_scratch(&mut self.buf[..ny * px], &mut self.scratch);
    }

    /// out = kernel * input (linear convolution on the grid), fields nx x ny, x fastest.
    ///
    /// Real input, real output: half the transforms of a complex product. Rows 2m and 2m + 1
    /// are transformed in x together as the real and imaginary part of one complex row and
    /// separated by Hermitian symmetry, X_2m(c) = (Z(c) + conj Z(-c)) / 2,
    /// X_2m+1(c) = (Z(c) - conj Z(-c)) / (2 i); only the columns c <= px / 2 are transformed
    /// in y and multiplied (the spectrum of a real field is Hermitian, F(-c, -r) = conj F(c, r),
    /// so after the inverse y transform G(-c, j) = conj G(c, j)); the inverse x transform again
    /// takes two real output rows as one complex row.
    pub fn convolve(&mut self, spec: &Spectrum, input: &[f64], out: &mut [f64]) {
        let at = Placement { stride: self.nx, i0: 0, j0: 0 };
        self.convolve_placed(spec, input, out, at);
    }

    /// `convolve` of the nx x ny window at (`at.i0`, `at.j0`) of larger fields with row length
    /// `at.stride`: reads the input and writes the output inside the window only.
    pub fn convolve_placed(
        &mut self,
        spec: &Spectrum,
        input: &[f64],
        out: &mut [f64],
        at: Placement,
    ) {
        let (nx, ny, px, py) = (self.nx, self.ny, self.px, self.py);
        let base = at.j0 * at.stride + at.i0;
        let pairs = ny.div_ceil(2);
        let cols = px / 2 + 1;
        let zero = Complex::new(0.0, 0.0);
        // Row pairs (2m, 2m + 1) as one complex row; a missing last odd row is zero.
        for (m, b) in self.buf[..pairs * px].chunks_exact_mut(px).enumerate() {
            let o = base + 2 * m * at.stride;
            let (head, pad) = b.split_at_mut(nx);
            let r0 = &input[o..o + nx];
            if 2 * m + 1 < ny {
                let r1 = &input[o + at.stride..o + at.stride + nx];
                for ((v, a), c) in head.iter_mut().zip(r0).zip(r1) {
                    *v = Complex::new(*a, *c);
                }
            } else {
                for (v, a) in head.iter_mut().zip(r0) {
                    *v = Complex::new(*a, 0.0);
                }
            }
            pad.fill(zero);
        }
        self.fx.process_with_scratch(&mut self.buf[..pairs * px], &mut self.scratch);
        let buf = &self.buf;
        for (c, t) in self.tbuf[..cols * py].chunks_exact_mut(py).enumerate() {
            let cm = (px - c) % px;
            let (head, pad) = t.split_at_mut(ny);
            pad.fill(zero);
            for (m, pair) in head.chunks_mut(2).enumerate() {
                let z = buf[m * px + c];
                let zm = buf[m * px + cm].conj();
                pair[0] = (z + zm) * 0.5;
                if let Some(v) = pair.get_mut(1) {
                    let d = z - zm;
                    *v = Complex::new(0.5 * d.im, -0.5 * d.re);
                }
            }
        }
        let half = &mut self.tbuf[..cols * py];
        self.fy.process_with_scratch(half, &mut self.scratch);
        for (t, s) in half.iter_mut().zip(&spec.0) {
            *t *= s;
        }
        self.iy.process_with_scratch(half, &mut self.scratch);
        let tbuf = &self.tbuf;
        for (m, b) in self.buf[..pairs * px].chunks_exact_mut(px).enumerate() {
            let (j0, j1) = (2 * m, 2 * m + 1);
            let (lo, hi) = b.split_at_mut(cols);
            // Columns c < cols from the transformed half; c >= cols from G(-c) = conj G(c).
            for (v, t) in lo.iter_mut().zip(tbuf.chunks_exact(py)) {
                let g0 = t[j0];
                let g1 = if j1 < ny { t[j1] } else { zero };
                // g0 + i g1
                *v = Complex::new(g0.re - g1.im, g0.im + g1.re);
            }
            for (k, v) in hi.iter_mut().enumerate() {
                let t = &tbuf[(px - cols - k) * py..];
                let g0 = t[j0].conj();
                let g1 = if j1 < ny { t[j1].conj() } else { zero };
                *v = Complex::new(g0.re - g1.im, g0.im + g1.re);
            }
        }
        self.ix.process_with_scratch(&mut self.buf[..pairs * px], &mut self.scratch);
        for j in 0..ny {
            let b = &self.buf[(j / 2) * px..(j / 2) * px + nx];
            let o = &mut out[base + j * at.stride..base + j * at.stride + nx];
            if j % 2 == 0 {
                o.iter_mut().zip(b).for_each(|(a, v)| *a = v.re);
            } else {
                o.iter_mut().zip(b).for_each(|(a, v)| *a = v.im);
            }
        }
    }
}

/// The spectra of a symmetric 2 x 2 kernel (k11, k12 = k21, k22) combined for `convolve2`:
/// alpha = (K11 + K22) / 2 and beta = (K11 - K22) / 2 + i K12 (see there).
#[derive(Clone, Debug)]
pub struct Spectrum2 {
    alpha: Vec<Complex<f64>>,
    beta: Vec<Complex<f64>>,
}

impl Spectrum2 {
    /// Combine the spectra of k11, k12 and k22 (same convolver).
    pub fn new(spec: [&Spectrum; 3]) -> Self {
        let [a, b, c] = spec;
        let alpha = a.0.iter().zip(&c.0).map(|(x, z)| (x + z) * 0.5).collect();
        let beta =
            a.0.iter()
                .zip(&b.0)
                .zip(&c.0)
                .map(|((x, y), z)| (x - z) * 0.5 + Complex::new(-y.im, y.re))
                .collect();
        Spectrum2 { alpha, beta }
    }
}

/// buf[k] = alpha[k] z[k] + beta[k] conj(z[-k]) over the transposed px x py spectrum, -k the
/// index of the negated frequencies (row c -> px - c, entry r -> py - r, modulo px, py).
#[multiversion::multiversion(targets("x86_64+avx2"))]
fn combine(z: &[Complex<f64>], spec: &Spectrum2, out: &mut [Complex<f64>], px: usize, py: usize) {
    for c in 0..px {
        let cm = if c == 0 { 0 } else { px - c };
        let (zr, zm) = (&z[c * py..(c + 1) * py], &z[cm * py..(cm + 1) * py]);
        let (al, be) = (&spec.alpha[c * py..(c + 1) * py], &spec.beta[c * py..(c + 1) * py]);
        let o = &mut out[c * py..(c + 1) * py];
        // r = 0 pairs with 0, r > 0 with py - r.
        let mul = |a: Complex<f64>, b: Complex<f64>, x: Complex<f64>, y: Complex<f64>| {
            // a x + b conj(y), written out (no FMA: the same rounding on every target).
            Complex::new(
                a.re * x.re - a.im * x.im + (b.re * y.re + b.im * y.im),
                a.re * x.im + a.im * x.re + (b.im * y.re - b.re * y.im),
            )
        };
        o[0] = mul(al[0], be[0], zr[0], zm[0]);
        // Entry r pairs with py - r: zm[1..] read backwards.
        for ((((ov, a), b), x), y) in
            o[1..].iter_mut().zip(&al[1..]).zip(&be[1..]).zip(&zr[1..]).zip(zm[1..].iter().rev())
        {
            *ov = mul(*a, *b, *x, *y);
        }
    }
}

impl Convolver {
    /// Two-component convolution with a symmetric 2 x 2 kernel (k11, k12 = k21, k22):
    /// out1 = k11 * in1 + k12 * in2, out2 = k12 * in1 + k22 * in2, with one forward and one
    /// inverse complex transform: z = in1 + i in2 is transformed; with the spectra of the two
    /// real fields P1 = (Z(k) + conj Z(-k)) / 2, P2 = (Z(k) - conj Z(-k)) / (2 i) (Hermitian
    /// symmetry), the spectrum of out1 + i out2 = (K11 P1 + K12 P2) + i (K12 P1 + K22 P2)
    /// collects to alpha Z(k) + beta conj Z(-k), alpha = (K11 + K22) / 2,
    /// beta = (K11 - K22) / 2 + i K12 (two complex products per frequency), and is
    /// transformed back.
    pub fn convolve2(
        &mut self,
        spec: &Spectrum2,
        in1: &[f64],
        in2: &[f64],
        out1: &mut [f64],
        out2: &mut [f64],
    ) {
        let at = Placement { stride: self.nx, i0: 0, j0: 0 };
        self.convolve2_placed(spec, [in1, in2], [out1, out2], at);
    }

    /// `convolve2` of the nx x ny window at (`at.i0`, `at.j0`) of larger fields with row
    /// length `at.stride`: reads the inputs and writes the outputs inside the window only.
    pub fn convolve2_placed(
        &mut self,
        spec: &Spectrum2,
        input: [&[f64]; 2],
        output: [&mut [f64]; 2],
        at: Placement,
    ) {
        let [in1, in2] = input;
        let [out1, out2] = output;
        let (px, py) = (self.px, self.py);
        let base = at.j0 * at.stride + at.i0;
        self.forward2(in1, in2, at);
        combine(&self.tbuf, spec, &mut self.buf, px, py);
        std::mem::swap(&mut self.buf, &mut self.tbuf);
        self.inverse();
        let nx = self.nx;
        for j in 0..self.ny {
            let o = base + j * at.stride;
            let (o1, o2) = (&mut out1[o..o + nx], &mut out2[o..o + nx]);
            for ((a, b), v) in o1.iter_mut().zip(o2.iter_mut()).zip(&self.buf[j * px..j * px + nx])
            {
                *a = v.re;
                *b = v.im;
            }
        }
    }

    /// The field size (nx, ny) of the convolver.
    pub fn dims(&self) -> (usize, usize) {
        (self.nx, self.ny)
    }
}

/// Where a convolver's nx x ny window lies in larger fields: row length and first element.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Placement {
    pub stride: usize,
    pub i0: usize,
    pub j0: usize,
}

/// dst[c * ld + r] = src[r * px + c] for r < rows (px columns).
fn transpose(src: &[Complex<f64>], dst: &mut [Complex<f64>], px: usize, rows: usize, ld: usize) {
    for r in 0..rows {
        for c in 0..px {
            dst[c * ld + r] = src[r * px + c];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fft_convolution_equals_direct_sum() {
        // Odd and even row counts (the real product pairs rows).
        // And the padded lengths of the 21 x 21 solves' windows (15 x 11: 32 x 24; 19 x 17:
        // 40 x 36; 21 x 21: 48 x 48).
        for (nx, ny) in [(7usize, 5usize), (6, 4), (5, 8), (15, 11), (19, 17), (21, 21)] {
            check_against_direct_sum(nx, ny);
        }
    }

    #[test]
    fn padded_lengths_are_fast_and_long_enough() {
        for m in 1..400 {
            let n = fast_size(m);
            assert!(n >= m, "{m} -> {n}");
            // Past the table: 2^a 3^b, the smallest such.
            if m > 144 {
                let smooth = |mut k: usize| {
                    for p in [2, 3] {
                        while k.is_multiple_of(p) {
                            k /= p;
                        }
                    }
                    k == 1
                };
                assert!(smooth(n) && !(m..n).any(smooth), "{m} -> {n}");
            }
        }
        assert_eq!((fast_size(29), fast_size(37), fast_size(41)), (32, 40, 48));
        assert_eq!((fast_size(121), fast_size(145)), (128, 162));
    }

    fn check_against_direct_sum(nx: usize, ny: usize) {
        // Reference: the direct double sum; tolerance 1e-12 relative (round-off only).
        let width = 2 * nx - 1;
        let kernel: Vec<f64> =
            (0..width * (2 * ny - 1)).map(|k| ((k * 37 % 11) as f64) - 4.3).collect();
        let input: Vec<f64> = (0..nx * ny).map(|k| ((k * 13 % 7) as f64) * 0.5 - 1.0).collect();
        let mut conv = Convolver::new(nx, ny);
        let spec = conv.spectrum(&kernel);
        let mut out = vec![0.0; nx * ny];
        conv.convolve(&spec, &input, &mut out);
        for j in 0..ny {
            for i in 0..nx {
                let mut s = 0.0;
                for jj in 0..ny {
                    for ii in 0..nx {
                        let di = i as isize - ii as isize + nx as isize - 1;
                        let dj = j as isize - jj as isize + ny as isize - 1;
                        s += kernel[dj as usize * width + di as usize] * input[jj * nx + ii];
                    }
                }
                assert!(
                    (out[j * nx + i] - s).abs() < 1e-12 * (1.0 + s.abs()),
                    "{} vs {}",
                    out[j * nx + i],
                    s
                );
            }
        }
        // A dirty output buffer must be overwritten everywhere.
        let mut dirty = vec![f64::NAN; nx * ny];
        conv.convolve(&spec, &input, &mut dirty);
        assert_eq!(dirty, out);
        // Two-component version against two single convolutions (tolerance 1e-12 relative).
        let k2: Vec<f64> = kernel.iter().map(|v| v * 0.3 + 1.0).collect();
        let k3: Vec<f64> = kernel.iter().rev().cloned().collect();
        let in2: Vec<f64> = input.iter().map(|v| v * v - 0.2).collect();
        let (s1, s2, s3) = (conv.spectrum(&kernel), conv.spectrum(&k2), conv.spectrum(&k3));
        let (mut o1, mut o2) = (vec![0.0; nx * ny], vec![0.0; nx * ny]);
        conv.convolve2(&Spectrum2::new([&s1, &s2, &s3]), &input, &in2, &mut o1, &mut o2);
        let mut t = vec![0.0; nx * ny];
        let mut r1 = vec![0.0; nx * ny];
        let mut r2 = vec![0.0; nx * ny];
        conv.convolve(&s1, &input, &mut t);
        r1.iter_mut().zip(&t).for_each(|(a, b)| *a += b);
        conv.convolve(&s2, &in2, &mut t);
        r1.iter_mut().zip(&t).for_each(|(a, b)| *a += b);
        conv.convolve(&s2, &input, &mut t);
        r2.iter_mut().zip(&t).for_each(|(a, b)| *a += b);
        conv.convolve(&s3, &in2, &mut t);
        r2.iter_mut().zip(&t).for_each(|(a, b)| *a += b);
        for k in 0..nx * ny {
            assert!((o1[k] - r1[k]).abs() < 1e-12 * (1.0 + r1[k].abs()), "{} vs {}", o1[k], r1[k]);
            assert!((o2[k] - r2[k]).abs() < 1e-12 * (1.0 + r2[k].abs()), "{} vs {}", o2[k], r2[k]);
        }
    }
}
