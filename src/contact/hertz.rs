//! The analytic Hertz solution for an elliptic contact, independent of the numerical solver:
//! the reference of the normal-problem tests and the sizing of `hertz` grids in the CLI.
//!
//! Gap h = A x^2 + B y^2. With semi-axes a along x and b along y and e^2 = 1 - (short/long)^2,
//! Johnson (1985) eqs. 4.39-4.40 for the long axis l (curvature coefficient C_l) and short axis s:
//!   C_l = p0 s (K(e) - E(e)) / (E* l^2 e^2),
//!   C_s = p0 s ((l/s)^2 E(e) - K(e)) / (E* l^2 e^2),
//!   P = (2/3) pi a b p0,   approach delta = p0 s K(e) / E*,
//! with K and E the complete elliptic integrals of the first and second kind (modulus e).

use serde::{Deserialize, Serialize};

/// Complete elliptic integrals K(k) and E(k) of modulus k (0 <= k < 1) by the arithmetic-
/// geometric mean (Abramowitz & Stegun 17.6): K = pi / (2 M), E = K (1 - sum 2^(n-1) c_n^2).
pub fn elliptic_ke(k: f64) -> (f64, f64) {
    let mut a = 1.0;
    let mut b = (1.0 - k * k).sqrt();
    let mut c = k;
    let mut sum = 0.5 * c * c;
    let mut pow = 0.5;
    for _ in 0..60 {
        if c.abs() < 1e-17 {
            break;
        }
        let an = 0.5 * (a + b);
        c = 0.5 * (a - b);
        b = (a * b).sqrt();
        a = an;
        pow *= 2.0;
        sum += pow * c * c;
    }
    let kk = std::f64::consts::PI / (2.0 * a);
    (kk, kk * (1.0 - sum))
}

/// The Hertz solution.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Hertz {
    /// Semi-axis along x (rolling direction), m.
    pub a: f64,
    /// Semi-axis along y, m.
    pub b: f64,
    /// Maximum pressure p0, Pa.
    pub p0: f64,
    /// Approach delta, m.
    pub approach: f64,
}

impl Hertz {
    /// Contact area pi a b (m^2).
    pub fn area(&self) -> f64 {
        std::f64::consts::PI * self.a * self.b
    }

    /// Hertz pressure at (x, y).
    pub fn pressure(&self, x: f64, y: f64) -> f64 {
        let s = 1.0 - (x / self.a).powi(2) - (y / self.b).powi(2);
        if s > 0.0 {
            self.p0 * s.sqrt()
        } else {
            0.0
        }
    }

    /// Solve for gap h = ax2 x^2 + by2 y^2 (1/m), load `load` (N), combined modulus `e_star`
    /// = G / (1 - nu) (Pa).
    pub fn solve(ax2: f64, by2: f64, load: f64, e_star: f64) -> Result<Hertz, String> {
        for (name, v) in [("a1", ax2), ("b1", by2), ("normal_force", load), ("E*", e_star)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("Hertz: {name} = {v} must be finite and > 0"));
            }
        }
        // Long axis goes with the smaller curvature.
        let (cl, cs) = if ax2 <= by2 { (ax2, by2) } else { (by2, ax2) };
        let ratio = cl / cs;
        let (long, short, k) = if (1.0 - ratio).abs() < 1e-12 {
            let r = 1.0 / (2.0 * cl);
            let a = (3.0 * load * r / (4.0 * e_star)).cbrt();
            (a, a, std::f64::consts::PI / 2.0)
        } else {
            // ratio(e) = (K - E) / (E / (1 - e^2) - K) decreases from 1 (e = 0) to 0 (e = 1).
            let f = |e: f64| {
                let (kk, ee) = elliptic_ke(e);
                (kk - ee) / (ee / (1.0 - e * e) - kk)
            };
            let (mut lo, mut hi) = (1e-8, 1.0 - 1e-15);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if f(mid) > ratio {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let e = 0.5 * (lo + hi);
            let (kk, ee) = elliptic_ke(e);
            let l = (3.0 * load * (kk - ee) / (2.0 * std::f64::consts::PI * e_star * cl * e * e))
                .cbrt();
            (l, l * (1.0 - e * e).sqrt(), kk)
        };
        let p0 = 3.0 * load / (2.0 * std::f64::consts::PI * long * short);
        let approach = p0 * short * k / e_star;
        let (a, b) = if ax2 <= by2 { (long, short) } else { (short, long) };
        Ok(Hertz { a, b, p0, approach })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn elliptic_integrals_match_tables() {
        // A&S table 17.1/17.2: K(sin 30 deg) = 1.685750355, E(sin 30 deg) = 1.467462209; 1e-9.
        let (k, e) = elliptic_ke(0.5);
        assert!((k - 1.685_750_355).abs() < 1e-9 && (e - 1.467_462_209).abs() < 1e-9, "{k} {e}");
        let (k0, e0) = elliptic_ke(0.0);
        assert!((k0 - std::f64::consts::FRAC_PI_2).abs() < 1e-15 && (e0 - k0).abs() < 1e-15);
    }

    #[test]
    fn published_hertz_case_r460_on_r300() {
        // The published Hertz case, R460 wheel on R300 crown, 70 kN, E 210 GPa, nu 0.3:
        // a 6.359 mm, b 4.783 mm, p0 1098.8 MPa, area 95.56 mm2, approach 82.1 um;
        // 10 kN: a 3.324, b 2.501 mm, p0 574.4 MPa. Tolerance 0.1 % (the quoted digits).
        let e_star = 210e9 / (2.0 * (1.0 - 0.09));
        let h = Hertz::solve(1.0 / 0.92, 1.0 / 0.6, 70e3, e_star).unwrap();
        let close = |x: f64, r: f64| (x - r).abs() < 1e-3 * r;
        assert!(close(h.a * 1e3, 6.359) && close(h.b * 1e3, 4.783), "{h:?}");
        assert!(close(h.p0 / 1e6, 1098.8) && close(h.area() * 1e6, 95.56), "{h:?}");
        assert!(close(h.approach * 1e6, 82.1), "{h:?}");
        let h = Hertz::solve(1.0 / 0.92, 1.0 / 0.6, 10e3, e_star).unwrap();
        assert!(
            close(h.a * 1e3, 3.324) && close(h.b * 1e3, 2.501) && close(h.p0 / 1e6, 574.4),
            "{h:?}"
        );
        // Swapping the curvatures swaps the axes.
        let s = Hertz::solve(1.0 / 0.6, 1.0 / 0.92, 10e3, e_star).unwrap();
        assert!((s.a - h.b).abs() < 1e-12 && (s.b - h.a).abs() < 1e-12);
    }
}
