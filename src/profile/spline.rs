//! Parametric cubic spline through profile points, parametrised by chord length.
//!
//! Each coordinate y(s), z(s) is a natural cubic interpolating spline (second derivative zero at
//! both ends) in the cumulative chord length s (de Boor, "A Practical Guide to Splines", 1978,
//! ch. IV). A parametric spline handles vertical parts (flange back, rail gauge face) that a
//! function z(y) could not.

use serde::{Deserialize, Serialize};

/// A natural cubic spline of one coordinate over shared knots.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Cubic {
    value: Vec<f64>,
    /// Second derivative at the knots.
    second: Vec<f64>,
}

impl Cubic {
    /// Solve the tridiagonal system for the knot second derivatives (natural end conditions).
    fn natural(s: &[f64], v: &[f64]) -> Cubic {
        let n = s.len();
        let mut m = vec![0.0; n];
        if n < 3 {
            return Cubic { value: v.to_vec(), second: m };
        }
        // Thomas algorithm on rows 1..n-1: h0 m0 + 2(h0+h1) m1 + h1 m2 = 6 (d1 - d0).
        let mut diag = vec![0.0; n];
        let mut rhs = vec![0.0; n];
        for i in 1..n - 1 {
            let h0 = s[i] - s[i - 1];
            let h1 = s[i + 1] - s[i];
            diag[i] = 2.0 * (h0 + h1);
            rhs[i] = 6.0 * ((v[i + 1] - v[i]) / h1 - (v[i] - v[i - 1]) / h0);
        }
        for i in 2..n - 1 {
            let h0 = s[i] - s[i - 1];
            let w = h0 / diag[i - 1];
            diag[i] -= w * h0;
            rhs[i] -= w * rhs[i - 1];
        }
        for i in (1..n - 1).rev() {
            let h1 = s[i + 1] - s[i];
            m[i] = (rhs[i] - h1 * m[i + 1]) / diag[i];
        }
        Cubic { value: v.to_vec(), second: m }
    }

    /// Power-basis coefficients [c0, c1, c2, c3] of interval `i` (width `h`) in the local offset
    /// t = s - s_i, from the second-derivative form of [`Cubic::eval`] multiplied out:
    /// c0 = v_i, c1 = (v_{i+1} - v_i)/h - h (2 m_i + m_{i+1})/6, c2 = m_i/2,
    /// c3 = (m_{i+1} - m_i)/(6 h) (de Boor 1978, ch. IV).
    fn power_coefficients(&self, i: usize, h: f64) -> [f64; 4] {
        let (v0, v1) = (self.value[i], self.value[i + 1]);
        let (m0, m1) = (self.second[i], self.second[i + 1]);
        [v0, (v1 - v0) / h - h * (2.0 * m0 + m1) / 6.0, 0.5 * m0, (m1 - m0) / (6.0 * h)]
    }

    /// Value, first and second derivative on interval `i` at local offset `t = s - s_i`
    /// (the defining second-derivative form; the reference for the power-basis evaluation).
    fn eval(&self, i: usize, h: f64, t: f64) -> [f64; 3] {
        let (v0, v1) = (self.value[i], self.value[i + 1]);
        let (m0, m1) = (self.second[i], self.second[i + 1]);
        let a = h - t;
        let value = m0 * a * a * a / (6.0 * h)
            + m1 * t * t * t / (6.0 * h)
            + (v0 / h - m0 * h / 6.0) * a
            + (v1 / h - m1 * h / 6.0) * t;
        let first =
            -m0 * a * a / (2.0 * h) + m1 * t * t / (2.0 * h) + (v1 - v0) / h - (m1 - m0) * h / 6.0;
        let second = (m0 * a + m1 * t) / h;
        [value, first, second]
    }
}

/// A point of a parametric curve with its first and second derivatives in the parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurvePoint {
    pub y: f64,
    pub z: f64,
    pub dy: f64,
    pub dz: f64,
    pub ddy: f64,
    pub ddz: f64,
}

impl CurvePoint {
    /// Signed curvature (1/m) of the curve in the (y, z) plane: (y' z'' - z' y'') / |r'|^3.
    pub fn curvature(&self) -> f64 {
        let speed2 = self.dy * self.dy + self.dz * self.dz;
        (self.dy * self.ddz - self.dz * self.ddy) / (speed2 * speed2.sqrt())
    }
}

/// Parametric natural cubic spline (y(s), z(s)) with chord-length parameter s (m).
///
/// Evaluation uses per-interval power-basis coefficients (no divisions) and an O(1) interval
/// look-up (uniform buckets over s, each pointing at the interval holding its start, then a
/// short walk). Both are derived from the knots and knot second derivatives, which are all
/// that is serialized: a deserialized spline rebuilds them and evaluates bit-identically.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(from = "SplineData", into = "SplineData")]
pub struct ParametricSpline {
    s: Vec<f64>,
    y: Cubic,
    z: Cubic,
    /// Power-basis coefficients of interval i in the local offset t = s - s_i:
    /// y(t) = c[0] + c[1] t + c[2] t^2 + c[3] t^3, z(t) likewise with c[4..8].
    coef: Vec<[f64; 8]>,
    /// Buckets per metre of parameter of the interval look-up.
    bucket_scale: f64,
    /// Interval holding the start of each bucket.
    bucket_start: Vec<u32>,
}

/// The serialized form of a [`ParametricSpline`]: knots and knot values / second derivatives.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct SplineData {
    s: Vec<f64>,
    y: Cubic,
    z: Cubic,
}

impl From<SplineData> for ParametricSpline {
    fn from(d: SplineData) -> Self {
        ParametricSpline::assemble(d.s, d.y, d.z)
    }
}

impl From<ParametricSpline> for SplineData {
    fn from(p: ParametricSpline) -> Self {
        SplineData { s: p.s, y: p.y, z: p.z }
    }
}

impl ParametricSpline {
    /// Build through the points (distinct consecutive points; extra z values are ignored).
    pub fn new(y: &[f64], z: &[f64]) -> ParametricSpline {
        let n = y.len().min(z.len());
        let (y, z) = (&y[..n], &z[..n]);
        let mut s = Vec::with_capacity(n);
        if n > 0 {
            s.push(0.0);
        }
        for i in 1..n {
            let d = ((y[i] - y[i - 1]).powi(2) + (z[i] - z[i - 1]).powi(2)).sqrt();
            s.push(s[i - 1] + d);
        }
        let cy = Cubic::natural(&s, y);
        let cz = Cubic::natural(&s, z);
        ParametricSpline::assemble(s, cy, cz)
    }

    /// The spline of knots and per-coordinate cubics, with its evaluation tables.
    fn assemble(s: Vec<f64>, y: Cubic, z: Cubic) -> ParametricSpline {
        let intervals = s.len().saturating_sub(1);
        let ok = y.value.len() == s.len()
            && y.second.len() == s.len()
            && z.value.len() == s.len()
            && z.second.len() == s.len();
        let coef: Vec<[f64; 8]> = if ok {
            (0..intervals)
                .map(|i| {
                    let h = s[i + 1] - s[i];
                    let [a0, a1, a2, a3] = y.power_coefficients(i, h);
                    let [b0, b1, b2, b3] = z.power_coefficients(i, h);
                    [a0, a1, a2, a3, b0, b1, b2, b3]
                })
                .collect()
        } else {
            vec![]
        };
        let length = s.last().copied().unwrap_or(0.0);
        let (bucket_scale, bucket_start) = if intervals >= 1 && length > 0.0 && length.is_finite() {
            // Two buckets per interval on average: most look-ups land on their interval at once.
            let count = 2 * intervals;
            let scale = count as f64 / length;
            let start =
                (0..count).map(|b| interval_by_bisection(&s, b as f64 / scale) as u32).collect();
            (scale, start)
        } else {
            (0.0, vec![])
        };
        ParametricSpline { s, y, z, coef, bucket_scale, bucket_start }
    }

    /// Parameter range [0, length].
    pub fn length(&self) -> f64 {
        *self.s.last().unwrap_or(&0.0)
    }

    /// Knot parameters.
    pub fn knots(&self) -> &[f64] {
        &self.s
    }

    /// Interval index containing `s` (clamped to the ends; 0 for fewer than two points): the
    /// largest i <= n - 2 with s_i <= s. From the bucket of `s`, walking to the interval (the
    /// same index as a bisection over the knots, see the test `interval_lookup_equals_bisection`).
    pub fn interval(&self, s: f64) -> usize {
        let n = self.s.len();
        if n < 2 || s <= self.s[0] || s.is_nan() {
            return 0;
        }
        if s >= self.s[n - 1] {
            return n - 2;
        }
        if self.bucket_start.is_empty() {
            return interval_by_bisection(&self.s, s);
        }
        self.locate(s)
    }

    /// The interval of `s` (within the knot range) from its bucket: step back while the
    /// bucket's interval starts beyond s (rounding of the bucket index), then forward while the
    /// next knot is not beyond s. Needs a non-empty bucket table.
    #[inline]
    fn locate(&self, s: f64) -> usize {
        let last_bucket = self.bucket_start.len() - 1;
        let last_interval = self.s.len() - 2;
        let b = ((s * self.bucket_scale) as usize).min(last_bucket);
        let mut i = self.bucket_start[b] as usize;
        while i > 0 && self.s[i] > s {
            i -= 1;
        }
        while i < last_interval && self.s[i + 1] <= s {
            i += 1;
        }
        i
    }

    /// The curve of fewer than two points: its point (or the origin) with zero derivatives.
    fn single_point(&self) -> CurvePoint {
        let (y, z) = (
            self.y.value.first().copied().unwrap_or(0.0),
            self.z.value.first().copied().unwrap_or(0.0),
        );
        CurvePoint { y, z, dy: 0.0, dz: 0.0, ddy: 0.0, ddz: 0.0 }
    }

    /// Point and derivatives at parameter s (clamped to the curve's range). A spline of fewer
    /// than two points is a single point (or the origin) with zero derivatives.
    #[inline(always)]
    pub fn eval(&self, s: f64) -> CurvePoint {
        if self.coef.is_empty() {
            return self.single_point();
        }
        let s = s.clamp(0.0, self.length());
        let i = if self.bucket_start.is_empty() {
            interval_by_bisection(&self.s, s)
        } else {
            self.locate(s)
        };
        let t = s - self.s[i];
        let c = &self.coef[i];
        // Horner in t; derivatives of the same polynomial.
        CurvePoint {
            y: c[0] + t * (c[1] + t * (c[2] + t * c[3])),
            z: c[4] + t * (c[5] + t * (c[6] + t * c[7])),
            dy: c[1] + t * (2.0 * c[2] + 3.0 * c[3] * t),
            dz: c[5] + t * (2.0 * c[6] + 3.0 * c[7] * t),
            ddy: 2.0 * c[2] + 6.0 * c[3] * t,
            ddz: 2.0 * c[6] + 6.0 * c[7] * t,
        }
    }

    /// Point and derivatives by the spline's defining formula (de Boor's second-derivative form
    /// on the interval found by bisection): the plain reference the fast [`Self::eval`] is
    /// tested against.
    pub fn eval_reference(&self, s: f64) -> CurvePoint {
        if self.s.len() < 2 {
            return self.single_point();
        }
        let s = s.clamp(0.0, self.length());
        let i = interval_by_bisection(&self.s, s);
        let h = self.s[i + 1] - self.s[i];
        let t = s - self.s[i];
        let [y, dy, ddy] = self.y.eval(i, h, t);
        let [z, dz, ddz] = self.z.eval(i, h, t);
        CurvePoint { y, z, dy, dz, ddy, ddz }
    }
}

/// The largest interval index i <= n - 2 with s_i <= s (0 below the first knot) by bisection.
fn interval_by_bisection(knots: &[f64], s: f64) -> usize {
    let n = knots.len();
    if n < 2 || s <= knots[0] {
        return 0;
    }
    if s >= knots[n - 1] {
        return n - 2;
    }
    knots.partition_point(|&k| k <= s).saturating_sub(1).min(n - 2)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A circle of radius R sampled every 1 mm: the spline's curvature must be 1/R within
    /// 1e-4 relative away from the ends (natural end conditions disturb the first few knots),
    /// and its points must lie on the circle within 1e-12 m (interpolation error ~ h^4/R^3).
    #[test]
    fn circle_curvature_and_position() {
        let r = 0.3;
        let n = 101;
        let (mut y, mut z) = (vec![], vec![]);
        for i in 0..n {
            let a = -0.05 + 0.1 * i as f64 / (n - 1) as f64;
            y.push(r * a.sin());
            z.push(r - r * a.cos());
        }
        let sp = ParametricSpline::new(&y, &z);
        let len = sp.length();
        for k in 20..=80 {
            let p = sp.eval(len * k as f64 / 100.0);
            let rad = (p.y * p.y + (p.z - r) * (p.z - r)).sqrt();
            assert!((rad - r).abs() < 1e-12, "radius error {}", rad - r);
            assert!((p.curvature() - 1.0 / r).abs() < 1e-4 / r, "curvature {}", p.curvature());
        }
    }

    /// Straight points: the spline is the line itself, zero curvature to round-off.
    #[test]
    fn line_is_exact() {
        let y: Vec<f64> = (0..20).map(|i| i as f64 * 1e-3).collect();
        let z: Vec<f64> = y.iter().map(|v| 0.025 * v + 1e-3).collect();
        let sp = ParametricSpline::new(&y, &z);
        for k in 0..50 {
            let p = sp.eval(sp.length() * k as f64 / 49.0);
            assert!((p.z - (0.025 * p.y + 1e-3)).abs() < 1e-15);
            assert!(p.curvature().abs() < 1e-9);
        }
    }

    /// Fewer than two points: both evaluations give the point (the origin when empty) with zero
    /// derivatives, at any parameter.
    #[test]
    fn single_point_and_empty_splines() {
        for (y, z, at) in
            [(vec![0.002], vec![-0.001], [0.002, -0.001]), (vec![], vec![], [0.0, 0.0])]
        {
            let sp = ParametricSpline::new(&y, &z);
            for s in [-1.0, 0.0, 0.5] {
                for p in [sp.eval(s), sp.eval_reference(s)] {
                    assert_eq!(
                        [p.y, p.z, p.dy, p.dz, p.ddy, p.ddz],
                        [at[0], at[1], 0.0, 0.0, 0.0, 0.0]
                    );
                }
            }
        }
    }

    /// Parameters to test a spline at: every knot, its neighbours one ulp either side, and 7
    /// interior points of every interval.
    fn test_parameters(sp: &ParametricSpline) -> Vec<f64> {
        let k = sp.knots();
        let mut out = vec![];
        for (i, &s) in k.iter().enumerate() {
            out.extend([
                s,
                f64::from_bits(s.to_bits().saturating_sub(1)).max(0.0),
                f64::from_bits(s.to_bits() + 1),
            ]);
            if i + 1 < k.len() {
                out.extend((1..8).map(|j| s + (k[i + 1] - s) * j as f64 / 8.0));
            }
        }
        out
    }

    fn standard_splines() -> Vec<ParametricSpline> {
        let mut out = vec![];
        for p in [crate::profile::standard::s1002(), crate::profile::standard::rail_60e1()] {
            out.push(ParametricSpline::new(&p.y, &p.z));
        }
        out
    }

    /// The O(1) bucket look-up finds exactly the interval that bisection over the knots finds,
    /// at knots, one ulp beside them, inside intervals and beyond the ends (exact equality).
    #[test]
    fn interval_lookup_equals_bisection() {
        for sp in standard_splines() {
            let mut params = test_parameters(&sp);
            params.extend([
                -1.0,
                -1e-300,
                0.0,
                sp.length() * 2.0,
                f64::INFINITY,
                f64::NEG_INFINITY,
            ]);
            for s in params {
                assert_eq!(sp.interval(s), interval_by_bisection(sp.knots(), s), "s = {s:e}");
            }
        }
    }

    /// The power-basis evaluation against the defining second-derivative formula on S1002 and
    /// 60E1 (points 0.25 mm apart): positions within 1e-15 m (their magnitude is below 0.2 m, so
    /// this is a few ulps), slopes within 1e-12, second derivatives within 1e-9 of their scale
    /// max(1, |y''|) (1/m) - rounding differences of the two forms only.
    #[test]
    fn fast_evaluation_matches_defining_formula() {
        let (mut e_pos, mut e_slope, mut e_second) = (0.0f64, 0.0f64, 0.0f64);
        for sp in standard_splines() {
            for s in test_parameters(&sp) {
                let (a, b) = (sp.eval(s), sp.eval_reference(s));
                e_pos = e_pos.max((a.y - b.y).abs()).max((a.z - b.z).abs());
                e_slope = e_slope.max((a.dy - b.dy).abs()).max((a.dz - b.dz).abs());
                e_second = e_second
                    .max((a.ddy - b.ddy).abs() / b.ddy.abs().max(1.0))
                    .max((a.ddz - b.ddz).abs() / b.ddz.abs().max(1.0));
            }
        }
        println!("fast vs reference spline: position {e_pos:e} m, slope {e_slope:e}, second derivative {e_second:e} (relative)");
        assert!(e_pos < 1e-15, "position difference {e_pos:e} m");
        assert!(e_slope < 1e-12, "slope difference {e_slope:e}");
        assert!(e_second < 1e-9, "second derivative difference {e_second:e}");
    }

    /// The serialized spline carries only knots, values and second derivatives; deserializing
    /// rebuilds the evaluation tables, and the copy evaluates bit-identically.
    #[test]
    fn deserialized_spline_evaluates_identically() {
        for sp in standard_splines() {
            let text = serde_json::to_string(&sp).unwrap();
            assert!(
                !text.contains("coef") && !text.contains("bucket"),
                "evaluation tables are not serialized"
            );
            let back: ParametricSpline = serde_json::from_str(&text).unwrap();
            for s in test_parameters(&sp) {
                assert_eq!(sp.eval(s), back.eval(s), "s = {s:e}");
            }
        }
    }
}
