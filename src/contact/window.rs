//! The contact window of the tangential and normal influence products: the products need the
//! tractions and the slip on the contact area (or the pressure's support) only, so they are
//! convolutions over the window's bounding box, zero-padded to (2 w - 1) x (2 h - 1) or more
//! instead of (2 nx - 1) x (2 ny - 1) (the FFT products of `fft.rs`).
//!
//! - [`Window`]: the bounding box on the grid.
//! - [`sub_kernel`]: a kernel's offsets for a window size, in the convolver's layout.
//! - [`KernelSet`], [`TangKernel`]: a tangential kernel A (eq. 6) with the spectra of its
//!   window sizes, and that kernel on one window: s = b + K p by one FFT product.
//! - [`window_convolver`]: the solver's cache of convolvers by window size.

use super::fft::{Convolver, Placement, Spectrum2};
use super::influence::Kernels;
use super::{ContactError, Grid};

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
    pub(super) fn apply(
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
}
