//! Influence coefficients of the elastic half-space for uniform tractions on the rectangular
//! elements of a uniform grid, and their storage as convolution kernels.
//!
//! Bodies are quasi-identical (same G and nu, Kalker 1990 section 1.4): the normal and tangential
//! problems decouple, and the coefficients below are for the displacement *difference* of the two
//! bodies, i.e. twice the single-body value. Point-load solutions (Boussinesq and Cerruti, Johnson
//! 1985 eqs. 3.19 and 3.86 / 2.2): for a unit force at the origin of one half-space
//!   u3 from F3: (1 - nu) / (2 pi G r)
//!   u1 from F1: [ (1 - nu) / r + nu x^2 / r^3 ] / (2 pi G)
//!   u2 from F1: nu x y / r^3 / (2 pi G)
//! (the normal displacement due to shear cancels between quasi-identical bodies). Integrated over
//! a rectangle with closed-form antiderivatives (Love 1929 for the normal case):
//!   int int 1/r      = X ln(Y + R) + Y ln(X + R)
//!   int int X^2/r^3  = Y ln(X + R)
//!   int int Y^2/r^3  = X ln(Y + R)
//!   int int XY/r^3   = -R
//! evaluated at the four corners. These are the paper's A_{IjJi} (eqs. 4-6).

use serde::{Deserialize, Serialize};

/// The elastic constants shared by both bodies (quasi-identical).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Material {
    /// Shear modulus G (Pa).
    pub shear_modulus: f64,
    /// Poisson's ratio nu (-).
    pub poisson: f64,
}

impl Material {
    /// Combined plane-strain modulus E* of the pair, E* = E / (2 (1 - nu^2)) = G / (1 - nu)
    /// (Johnson 1985 eq. 4.22, both bodies alike).
    pub fn combined_modulus(&self) -> f64 {
        self.shear_modulus / (1.0 - self.poisson)
    }

    /// Check the constants: G > 0 finite, 0 <= nu < 0.5.
    pub fn validate(&self) -> Result<(), super::ContactError> {
        if !(self.shear_modulus.is_finite() && self.shear_modulus > 0.0) {
            return Err(super::ContactError::BadInput(format!(
                "material.shear_modulus = {} Pa: must be finite and > 0",
                self.shear_modulus
            )));
        }
        if !(self.poisson.is_finite() && self.poisson >= 0.0 && self.poisson < 0.5) {
            return Err(super::ContactError::BadInput(format!(
                "material.poisson = {}: accepted range is 0 <= nu < 0.5",
                self.poisson
            )));
        }
        Ok(())
    }
}

/// `a * ln(b + r)` for r = sqrt(a^2 + b^2), zero when `a == 0`, computed without
/// cancellation for b < 0.
fn a_ln_b_plus_r(a: f64, b: f64, r: f64) -> f64 {
    if a == 0.0 {
        return 0.0;
    }
    let s = if b >= 0.0 { b + r } else { a * a / (r - b) };
    a * s.ln()
}

/// The three antiderivatives at one corner (X, Y) of the module doc: X ln(Y + R),
/// Y ln(X + R) and -R, with R computed once (glibc's hypot orders its arguments by size, so
/// hypot(X, Y) and hypot(Y, X) are the same number).
fn corner_terms(xx: f64, yy: f64) -> [f64; 3] {
    let r = xx.hypot(yy);
    [a_ln_b_plus_r(xx, yy, r), a_ln_b_plus_r(yy, xx, r), -r]
}

/// Sums of the corner terms over the four corners of the rectangle [x - hx, x + hx] x
/// [y - hy, y + hy] with the signs of a double integral.
fn corners(x: f64, y: f64, hx: f64, hy: f64) -> [f64; 3] {
    let pp = corner_terms(x + hx, y + hy);
    let mp = corner_terms(x - hx, y + hy);
    let pm = corner_terms(x + hx, y - hy);
    let mm = corner_terms(x - hx, y - hy);
    std::array::from_fn(|q| pp[q] - mp[q] - pm[q] + mm[q])
}

/// Influence coefficients at offset (x, y) from the centre of an element of half-sizes (hx, hy),
/// for the displacement difference of two quasi-identical bodies per unit uniform traction (m/Pa).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients {
    /// A33: normal displacement per unit pressure.
    pub a33: f64,
    /// A11: longitudinal displacement per unit longitudinal traction.
    pub a11: f64,
    /// A22: lateral displacement per unit lateral traction.
    pub a22: f64,
    /// A12 = A21: cross coupling.
    pub a12: f64,
}

/// Closed-form coefficients (see the module doc), x and y the offset of the field point from the
/// element centre.
pub fn coefficients(x: f64, y: f64, hx: f64, hy: f64, m: &Material) -> Coefficients {
    let nu = m.poisson;
    let scale = 1.0 / (std::f64::consts::PI * m.shear_modulus);
    // xl = int Y^2/r^3, yl = int X^2/r^3, xy = int XY/r^3.
    let [xl, yl, xy] = corners(x, y, hx, hy);
    let inv_r = xl + yl;
    Coefficients {
        a33: scale * (1.0 - nu) * inv_r,
        a11: scale * ((1.0 - nu) * inv_r + nu * yl),
        a22: scale * ((1.0 - nu) * inv_r + nu * xl),
        a12: scale * nu * xy,
    }
}

/// Coefficients of one grid stored as convolution kernels over all element offsets
/// di in -(nx-1)..=nx-1, dj in -(ny-1)..=ny-1 (x fastest), with an optional extra offset
/// `shift_x` of the field point in the rolling direction (used for the previous step's
/// displacement at the same material particle, eq. 6's u').
#[derive(Clone, Debug)]
pub struct Kernels {
    pub nx: usize,
    pub ny: usize,
    /// Row length 2 nx - 1.
    pub width: usize,
    pub a33: Vec<f64>,
    pub a11: Vec<f64>,
    pub a22: Vec<f64>,
    pub a12: Vec<f64>,
}

impl Kernels {
    /// Build the kernels for elements dx x dy; the field point is shifted by `shift_x` (m).
    pub fn new(nx: usize, ny: usize, dx: f64, dy: f64, shift_x: f64, m: &Material) -> Self {
        let width = 2 * nx - 1;
        let height = 2 * ny - 1;
        let n = width * height;
        let mut k = Kernels {
            nx,
            ny,
            width,
            a33: vec![0.0; n],
            a11: vec![0.0; n],
            a22: vec![0.0; n],
            a12: vec![0.0; n],
        };
        for r in 0..height {
            let y = (r as f64 - (ny as f64 - 1.0)) * dy;
            for c in 0..width {
                let x = (c as f64 - (nx as f64 - 1.0)) * dx + shift_x;
                let co = coefficients(x, y, 0.5 * dx, 0.5 * dy, m);
                let idx = r * width + c;
                k.a33[idx] = co.a33;
                k.a11[idx] = co.a11;
                k.a22[idx] = co.a22;
                k.a12[idx] = co.a12;
            }
        }
        k
    }

    /// Index of offset (target - source) = (di, dj) elements.
    #[inline]
    pub fn index(&self, di: isize, dj: isize) -> usize {
        ((dj + self.ny as isize - 1) as usize) * self.width + (di + self.nx as isize - 1) as usize
    }

    /// Element-wise `self - other` of the tangential kernels (normal kernel likewise): the
    /// steady-state kernel A(x) - A(x + dx) of Kalker's discretised transport derivative.
    pub fn minus(&self, other: &Kernels) -> Kernels {
        let sub = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x - y).collect::<Vec<_>>();
        Kernels {
            nx: self.nx,
            ny: self.ny,
            width: self.width,
            a33: sub(&self.a33, &other.a33),
            a11: sub(&self.a11, &other.a11),
            a22: sub(&self.a22, &other.a22),
            a12: sub(&self.a12, &other.a12),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const M: Material = Material { shear_modulus: 8.0769e10, poisson: 0.3 };

    /// Gauss-Legendre 2D quadrature of the point-load kernels over the element (only for field
    /// points outside the element, where the integrand is smooth).
    #[allow(clippy::excessive_precision)]
    fn quad(x: f64, y: f64, hx: f64, hy: f64) -> Coefficients {
        // 8-point Gauss-Legendre nodes and weights on [-1, 1] (Abramowitz & Stegun table 25.4).
        let nodes = [
            (-0.960_289_856_497_536_2, 0.101_228_536_290_376_3),
            (-0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
            (-0.525_532_409_916_329_0, 0.313_706_645_877_887_3),
            (-0.183_434_642_495_649_8, 0.362_683_783_378_362_0),
            (0.183_434_642_495_649_8, 0.362_683_783_378_362_0),
            (0.525_532_409_916_329_0, 0.313_706_645_877_887_3),
            (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
            (0.960_289_856_497_536_2, 0.101_228_536_290_376_3),
        ];
        let nu = M.poisson;
        let s = 1.0 / (std::f64::consts::PI * M.shear_modulus);
        let mut c = Coefficients { a33: 0.0, a11: 0.0, a22: 0.0, a12: 0.0 };
        for &(u, wu) in &nodes {
            for &(v, wv) in &nodes {
                let w = wu * wv * hx * hy;
                let (px, py) = (x - u * hx, y - v * hy);
                let r = px.hypot(py);
                c.a33 += w * s * (1.0 - nu) / r;
                c.a11 += w * s * ((1.0 - nu) / r + nu * px * px / r.powi(3));
                c.a22 += w * s * ((1.0 - nu) / r + nu * py * py / r.powi(3));
                c.a12 += w * s * nu * px * py / r.powi(3);
            }
        }
        c
    }

    #[test]
    fn closed_forms_match_quadrature_of_point_load_solutions() {
        // Independent reference: numerical integration of Boussinesq/Cerruti over the element.
        // Field points two or more element sizes away: Gauss error < 1e-6 relative there.
        let (hx, hy) = (0.4e-3, 0.3e-3);
        for &(x, y) in &[(2.0e-3, 0.0), (0.0, 1.9e-3), (1.6e-3, -2.2e-3), (-3.0e-3, 1.1e-3)] {
            let a = coefficients(x, y, hx, hy, &M);
            let b = quad(x, y, hx, hy);
            let tol = 1e-6 * b.a33.abs();
            assert!((a.a33 - b.a33).abs() < tol, "a33 {} vs {}", a.a33, b.a33);
            assert!((a.a11 - b.a11).abs() < tol, "a11 {} vs {}", a.a11, b.a11);
            assert!((a.a22 - b.a22).abs() < tol, "a22 {} vs {}", a.a22, b.a22);
            assert!((a.a12 - b.a12).abs() < tol, "a12 {} vs {}", a.a12, b.a12);
        }
    }

    #[test]
    fn self_influence_of_a_square_matches_love() {
        // Love (1929): centre deflection of a half-space under uniform p on a square of side 2h is
        // (1 - nu^2)/(pi E) p * 8 h ln(1 + sqrt 2) per body; two bodies: (1-nu)/(pi G) 8 h asinh(1).
        let h = 0.4e-3;
        let c = coefficients(0.0, 0.0, h, h, &M);
        let love = (1.0 - M.poisson) / (std::f64::consts::PI * M.shear_modulus)
            * 8.0
            * h
            * (1.0 + 2f64.sqrt()).ln();
        assert!((c.a33 - love).abs() < 1e-12 * love, "{} vs {}", c.a33, love);
        // Symmetry: a12 vanishes on the axes, a11 = a22 at the centre of a square.
        assert!(c.a12.abs() < 1e-20);
        assert!((c.a11 - c.a22).abs() < 1e-12 * c.a11);
    }
}
