//! Conservative remapping of contact strips onto the wear map's lateral cells.
//!
//! A strip j of the contact grid (a lateral column of elements, width w, centre c_j) carries a
//! uniform wear depth d_j (eq. 12 summed over the column). As a function of y it is the top-hat
//! `d_j 1[c_j - w/2, c_j + w/2](y)`. The map cell k = `[e_k, e_k+1]` receives its exact cell
//! average: `d_k += d_j |[e_k, e_k+1] /\ strip| / dy` (overlap weights, not point sampling), so that the
//! integral of depth over y is preserved exactly, whatever the strips' positions.
//!
//! Smoothing (the guard against unstable profile steps): optionally the top-hat
//! is first convolved with a normalised box of width W (the moving average of width W, written
//! in continuous y), and the cell averages of the result are taken analytically. A convolution
//! with a unit-area kernel preserves the integral exactly. With W equal to the strip width, the
//! staircase `sum_j d_j 1[strip j]` becomes exactly the piecewise-linear interpolant of the d_j
//! between strip centres: the steps of the strip discretisation are removed and nothing the
//! contact grid resolves is blurred further than its own element. Hence the default
//! W = 0.8 mm, the paper's element width (section 2.3, A_0 = 0.8 x 0.8 mm^2).

use super::{check_finite, check_non_negative, check_positive, invalid, WearError};

/// One wheel pass's wear depth profile across the rail head, as a set of lateral strips of
/// equal width (the contact grid's columns), at arbitrary positions.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StripDepths {
    /// Strip centres on the rail profile's lateral coordinate (m).
    pub y: Vec<f64>,
    /// Wear depth of each strip along the rail surface normal (m), w_3 of eq. (12), >= 0.
    pub depth: Vec<f64>,
    /// Width of every strip (m), > 0.
    pub width: f64,
}

impl StripDepths {
    /// Checks lengths, finiteness and signs.
    pub fn validate(&self) -> Result<(), WearError> {
        check_positive("strip width", self.width)?;
        if self.y.len() != self.depth.len() {
            return Err(invalid(
                format!("strip depth count (strip y count is {})", self.y.len()),
                self.depth.len() as f64,
                "as many depths as strip centres",
            ));
        }
        for (j, (&y, &d)) in self.y.iter().zip(&self.depth).enumerate() {
            check_finite(format_args!("strip y[{j}]"), y)?;
            check_non_negative(format_args!("strip depth[{j}]"), d)?;
        }
        Ok(())
    }

    /// Integral of depth over y (m^2): sum_j d_j w.
    pub fn area(&self) -> f64 {
        self.depth.iter().sum::<f64>() * self.width
    }
}

/// Lateral support [lo, hi] of a strip of centre `c` and width `w` after the box of width
/// `smoothing`.
pub fn support(c: f64, w: f64, smoothing: f64) -> (f64, f64) {
    let half = 0.5 * (w + smoothing);
    (c - half, c + half)
}

/// Phi(t) = integral from -inf to c + t of the unit top-hat of width `w` centred at c, convolved
/// with the normalised box of width `smoothing` (W). With W = 0 it is clamp(t + w/2, 0, w); with
/// W > 0 it is [J(t + W/2) - J(t - W/2)] / W, J(v) = R(v + w/2) - R(v - w/2), R(u) =
/// max(u, 0)^2 / 2 (the second antiderivative of the Heaviside step). Exact 0 and w outside
/// the support, so that sums over cells telescope to exactly w.
pub fn cumulative_weight(t: f64, w: f64, smoothing: f64) -> f64 {
    let half = 0.5 * (w + smoothing);
    if t <= -half {
        return 0.0;
    }
    if t >= half {
        return w;
    }
    if smoothing <= 0.0 {
        return t + 0.5 * w;
    }
    let r = |u: f64| if u > 0.0 { 0.5 * u * u } else { 0.0 };
    let j = |v: f64| r(v + 0.5 * w) - r(v - 0.5 * w);
    let hw = 0.5 * smoothing;
    (j(t + hw) - j(t - hw)) / smoothing
}

/// Lateral cells of a uniform grid: `n` cells of width `dy` starting at `y0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LateralGrid {
    pub y0: f64,
    pub dy: f64,
    pub n: usize,
}

impl LateralGrid {
    /// Upper end of the last cell.
    pub fn y_end(&self) -> f64 {
        self.y0 + self.n as f64 * self.dy
    }
    /// Centre of cell k.
    pub fn centre(&self, k: usize) -> f64 {
        self.y0 + (k as f64 + 0.5) * self.dy
    }
}

/// Adds `scale` times the (smoothed) strip depth profile to `cells` (cell averages of depth on
/// `grid`). Strips with zero depth are ignored wherever they are; a strip with depth whose
/// smoothed support leaves the grid is an error (its wear could not be kept), and then `cells`
/// is left unchanged.
pub fn add_strips(
    grid: &LateralGrid,
    strips: &StripDepths,
    smoothing: f64,
    scale: f64,
    cells: &mut [f64],
) -> Result<(), WearError> {
    strips.validate()?;
    check_non_negative("smoothing width", smoothing)?;
    check_non_negative("scale", scale)?;
    let (y_end, w) = (grid.y_end(), strips.width);
    for (j, (&c, &d)) in strips.y.iter().zip(&strips.depth).enumerate() {
        let (lo, hi) = support(c, w, smoothing);
        if d > 0.0 && (lo < grid.y0 || hi > y_end) {
            return Err(invalid(
                format!(
                    "strip y[{j}] (with width {w:e} m and smoothing {smoothing:e} m it spans \
                     {lo:e} .. {hi:e} m)"
                ),
                c,
                &format!("strips inside the map's lateral range {:e} .. {y_end:e} m", grid.y0),
            ));
        }
    }
    for (&c, &d) in strips.y.iter().zip(&strips.depth) {
        if d > 0.0 {
            add_one_strip(grid, c, w, smoothing, scale * d / grid.dy, cells);
        }
    }
    Ok(())
}

/// Adds `factor` times the cell integrals of one smoothed unit strip to `cells`.
fn add_one_strip(
    grid: &LateralGrid,
    c: f64,
    w: f64,
    smoothing: f64,
    factor: f64,
    cells: &mut [f64],
) {
    let (lo, hi) = support(c, w, smoothing);
    // one spare cell on each side, so that rounding of the edges never cuts the support
    let first = ((((lo - grid.y0) / grid.dy).floor() - 1.0).max(0.0) as usize).min(grid.n - 1);
    let last = ((((hi - grid.y0) / grid.dy).ceil() + 1.0).max(1.0) as usize).min(grid.n);
    let edge = |k: usize| grid.y0 + k as f64 * grid.dy;
    let mut below = cumulative_weight(edge(first) - c, w, smoothing);
    for (k, cell) in cells.iter_mut().enumerate().take(last).skip(first) {
        // Phi is monotone, its rounding need not be: a cell must never gain a negative
        // increment (-1e-23 m was seen, and a map holding it is refused when read back).
        // The running maximum keeps the sum telescoping to Phi's last value.
        let above = cumulative_weight(edge(k + 1) - c, w, smoothing).max(below);
        *cell += factor * (above - below);
        below = above;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid() -> LateralGrid {
        LateralGrid { y0: -0.04, dy: 0.2e-3, n: 400 }
    }

    fn area(g: &LateralGrid, cells: &[f64]) -> f64 {
        cells.iter().sum::<f64>() * g.dy
    }

    /// Conservation of the remap for strips at arbitrary (irrational) offsets, with and without
    /// smoothing: the integral of depth over y equals sum d_j w to a relative 1e-12.
    #[test]
    fn remap_conserves_area_at_arbitrary_offsets() {
        let g = grid();
        for &smoothing in &[0.0, 0.8e-3, 1.3e-3] {
            for &offset in &[0.0, 1.0e-4 * std::f64::consts::PI, -7.77e-3 * 2f64.sqrt()] {
                let y: Vec<f64> = (0..21).map(|j| offset + (j as f64 - 10.0) * 0.8e-3).collect();
                let depth: Vec<f64> =
                    (0..21).map(|j| 1e-6 * (1.0 + (j as f64 * 0.7).sin())).collect();
                let strips = StripDepths { y, depth, width: 0.8e-3 };
                let mut cells = vec![0.0; g.n];
                add_strips(&g, &strips, smoothing, 1.0, &mut cells).unwrap();
                let rel = (area(&g, &cells) - strips.area()).abs() / strips.area();
                assert!(rel < 1e-12, "smoothing {smoothing}, offset {offset}: rel error {rel:e}");
            }
        }
    }

    /// Without smoothing, a strip aligned with the cells fills them with exactly its depth, and a
    /// strip shifted by a quarter cell gives the overlap fractions (analytic cell averages).
    #[test]
    fn remap_without_smoothing_gives_overlap_weights() {
        let g = LateralGrid { y0: 0.0, dy: 0.25, n: 8 };
        let strips = StripDepths { y: vec![1.0], depth: vec![2.0], width: 0.5 };
        let mut cells = vec![0.0; g.n];
        add_strips(&g, &strips, 0.0, 1.0, &mut cells).unwrap();
        assert_eq!(cells, vec![0.0, 0.0, 0.0, 2.0, 2.0, 0.0, 0.0, 0.0]);
        let shifted = StripDepths { y: vec![1.0625], ..strips };
        let mut cells = vec![0.0; g.n];
        add_strips(&g, &shifted, 0.0, 1.0, &mut cells).unwrap();
        // strip [0.8125, 1.3125]: cells [0.75,1] 3/4 covered, [1,1.25] full, [1.25,1.5] 1/4.
        let expect = [0.0, 0.0, 0.0, 1.5, 2.0, 0.5, 0.0, 0.0];
        for (c, e) in cells.iter().zip(expect) {
            assert!((c - e).abs() < 1e-15, "{cells:?}");
        }
    }

    /// Smoothing with W = strip width turns the staircase into the piecewise-linear interpolant
    /// between strip centres (checked at fine cells against that interpolant: the cell average
    /// of a linear function is its centre value; tolerance 1e-12 relative to the depths), and
    /// lowers the maximum of a single strip to its cell average of a triangle.
    #[test]
    fn smoothing_with_strip_width_gives_linear_interpolant() {
        let w = 0.8e-3;
        let g = LateralGrid { y0: -0.01, dy: w / 64.0, n: 64 * 25 };
        let y: Vec<f64> = (0..5).map(|j| (j as f64 - 2.0) * w).collect();
        let depth = vec![1.0, 3.0, 2.0, 5.0, 4.0];
        let strips = StripDepths { y: y.clone(), depth: depth.clone(), width: w };
        let mut cells = vec![0.0; g.n];
        add_strips(&g, &strips, w, 1.0, &mut cells).unwrap();
        for (k, &cell) in cells.iter().enumerate() {
            let yc = g.centre(k);
            if yc < y[0] || yc > y[4] {
                continue;
            }
            let j = (((yc - y[0]) / w).floor() as usize).min(3);
            let t = (yc - y[j]) / w;
            let interp = depth[j] * (1.0 - t) + depth[j + 1] * t;
            assert!((cell - interp).abs() < 1e-12 * 5.0, "y {yc}: {cell} vs {interp}");
        }
        let max = cells.iter().cloned().fold(0.0, f64::max);
        assert!(max < 5.0, "smoothing must lower the peak strip depth 5.0, got {max}");
    }

    /// Bad inputs are errors, not panics; nothing is added on error.
    #[test]
    fn bad_strips_are_errors() {
        let g = grid();
        let mut cells = vec![0.0; g.n];
        let ok = StripDepths { y: vec![0.0], depth: vec![1e-6], width: 0.8e-3 };
        let cases = [
            StripDepths { width: 0.0, ..ok.clone() },
            StripDepths { width: -1.0, ..ok.clone() },
            StripDepths { width: f64::NAN, ..ok.clone() },
            StripDepths { y: vec![f64::NAN], ..ok.clone() },
            StripDepths { depth: vec![-1e-6], ..ok.clone() },
            StripDepths { depth: vec![1e-6, 1e-6], ..ok.clone() },
            StripDepths { y: vec![0.0, 0.0399], depth: vec![1e-6, 1e-6], ..ok.clone() },
        ];
        for s in &cases {
            assert!(add_strips(&g, s, 0.8e-3, 1.0, &mut cells).is_err(), "{s:?}");
        }
        assert!(cells.iter().all(|&c| c == 0.0));
        // a zero-depth strip outside the range is fine
        let outside = StripDepths { y: vec![0.0, 0.1], depth: vec![1e-6, 0.0], width: 0.8e-3 };
        assert!(add_strips(&g, &outside, 0.8e-3, 1.0, &mut cells).is_ok());
        assert!(add_strips(&g, &ok, -1.0, 1.0, &mut cells).is_err());
        assert!(add_strips(&g, &ok, 0.0, f64::NAN, &mut cells).is_err());
    }

    /// No cell ever gains a negative increment (a map holding one is refused when read back):
    /// a contact's 21 strips of 0.8 mm with a parabolic depth profile, smoothed over the strip
    /// width (the map's defaults), at 400 offsets in steps of 0.1 mm and 400 pseudo-random
    /// ones: each cell >= 0, and the area still sum d w within 1e-12 relative.
    #[test]
    fn increments_are_never_negative() {
        let g = grid();
        let mut x = 0.5f64;
        let mut next = || {
            x = (x * 3.987 + 0.123).fract();
            x
        };
        let offsets: Vec<f64> = (0..400)
            .map(|k| -0.02 + 1e-4 * k as f64)
            .chain((0..400).map(|_| -0.02 + 0.04 * next()))
            .collect();
        for offset in offsets {
            let y: Vec<f64> = (0..21).map(|j| offset + (j as f64 - 10.0) * 0.8e-3).collect();
            let depth: Vec<f64> = (0..21)
                .map(|j| 1e-7 * (1.0 - ((j as f64 - 10.0) / 8.0).powi(2)).max(0.0))
                .collect();
            let total: f64 = depth.iter().sum::<f64>() * 0.8e-3;
            let strips = StripDepths { y, depth, width: 0.8e-3 };
            let mut cells = vec![0.0; g.n];
            add_strips(&g, &strips, 0.8e-3, 1.0, &mut cells).unwrap();
            if let Some(k) = cells.iter().position(|v| *v < 0.0) {
                panic!("offset {offset}: cell {k} = {}", cells[k]);
            }
            assert!((area(&g, &cells) - total).abs() < 1e-12 * total, "offset {offset}: area");
        }
    }
}
