//! Wheel-rail forces of the paper's section 2.2.3: the Hertz normal load of eq. (1), Kalker's
//! linear creep coefficients from the Hertz ellipse, Shen-Hedrick-Elkins saturation and the
//! force transformation of eq. (2).

use serde::{Deserialize, Serialize};

/// Complete elliptic integrals K(m) and E(m) of the parameter m = e^2 (0 <= m < 1), by the
/// arithmetic-geometric mean (Abramowitz & Stegun 17.6): K = pi / (2 AGM(1, sqrt(1-m))),
/// E = K (1 - sum 2^(n-1) c_n^2).
pub fn elliptic_ke(m: f64) -> (f64, f64) {
    let mut a = 1.0;
    let mut b = (1.0 - m).sqrt();
    let mut c2_sum = 0.5 * m; // 2^(-1) c_0^2 with c_0^2 = m
    let mut pow = 0.5;
    for _ in 0..40 {
        let an = 0.5 * (a + b);
        let cn = 0.5 * (a - b);
        b = (a * b).sqrt();
        a = an;
        pow *= 2.0;
        c2_sum += pow * cn * cn;
        if cn.abs() < 1e-16 {
            break;
        }
    }
    let k = std::f64::consts::PI / (2.0 * a);
    (k, k * (1.0 - c2_sum))
}

/// The Hertz contact ellipse: semi-axes a along the rolling direction x and b across it (m).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct HertzEllipse {
    pub a: f64,
    pub b: f64,
    /// Maximum pressure p0 = 3 N / (2 pi a b) (Pa).
    pub p0: f64,
}

/// Hertz ellipse for the gap h = A x^2 + B y^2 (A, B > 0, 1/m) pressed by the normal load N (N)
/// with the contact modulus E* = E / (2 (1 - nu^2)) of two equal bodies (Pa). Johnson 1985,
/// section 4.2 (eqs. 4.39-4.41): with k = short/long semi-axis and e^2 = 1 - k^2,
/// B/A (long along the smaller curvature) = (E(e)/k^2 - K(e)) / (K(e) - E(e)) and
/// long^3 = 3 N (K - E) / (2 pi E* A_min e^2).
pub fn hertz_ellipse(curv_a: f64, curv_b: f64, load: f64, e_star: f64) -> HertzEllipse {
    if load <= 0.0 || curv_a <= 0.0 || curv_b <= 0.0 {
        return HertzEllipse::default();
    }
    let (amin, amax) = if curv_a <= curv_b { (curv_a, curv_b) } else { (curv_b, curv_a) };
    let ratio = amax / amin;
    let (long, k) = if ratio < 1.0 + 1e-9 {
        // Circle: a^3 = 3 N R / (4 E*) with R = 1 / (2 A).
        ((3.0 * load / (8.0 * e_star * amin)).cbrt(), 1.0)
    } else {
        // ratio(k) decreases monotonically from infinity (k -> 0) to 1 (k = 1). Newton's method
        // in x = ln k from Greenwood's estimate k ~ (A/B)^(2/3), with a bracket kept for a
        // bisection fallback. f(x) = ln(N / D) - ln(A/B) with N = E/k^2 - K, D = K - E
        // (m = 1 - k^2); from dK/dm = (E - (1 - m) K) / (2 m (1 - m)) and dE/dm = (E - K) / (2 m)
        // (Abramowitz and Stegun 17.3.10-11) and dm/dx = -2 k^2: dN/dx = K - 2 E / k^2 and
        // dD/dx = -E, so f'(x) = (K - 2 E / k^2) / N + E / D.
        let ln_ratio = ratio.ln();
        let f = |x: f64| {
            let k = x.exp();
            let k2 = k * k;
            let (kk, ee) = elliptic_ke(1.0 - k2);
            let (num, den) = (ee / k2 - kk, kk - ee);
            ((num / den).ln() - ln_ratio, (kk - 2.0 * ee / k2) / num + ee / den)
        };
        let (mut lo, mut hi) = (1e-6f64.ln(), -1e-12);
        let mut x = (2.0 / 3.0) * (1.0 / ratio).ln();
        for _ in 0..60 {
            let (fx, d) = f(x);
            if fx > 0.0 {
                lo = x;
            } else {
                hi = x;
            }
            if fx.abs() < 1e-13 || hi - lo < 1e-13 {
                break;
            }
            let xn = x - fx / d;
            x = if d < 0.0 && xn > lo && xn < hi { xn } else { 0.5 * (lo + hi) };
        }
        let k = x.exp();
        let m = 1.0 - k * k;
        let (kk, ee) = elliptic_ke(m);
        let long =
            (3.0 * load * (kk - ee) / (2.0 * std::f64::consts::PI * e_star * amin * m)).cbrt();
        (long, k)
    };
    let short = k * long;
    let (a, b) = if curv_a <= curv_b { (long, short) } else { (short, long) };
    HertzEllipse { a, b, p0: 3.0 * load / (2.0 * std::f64::consts::PI * a * b) }
}

/// Kalker's creepage and spin coefficients C11, C22, C23, C33 (Kalker 1967; Kalker 1990,
/// "Three-dimensional elastic bodies in rolling contact", Table E.3), for Poisson's ratio
/// nu = 0, 0.25, 0.5. Rows 0..10: a/b = 0.1 .. 1.0; rows 10..19: b/a = 0.9 .. 0.1.
/// Each row: [C11(nu=0, .25, .5), C22(...), C23(...), C33(...)].
#[allow(clippy::approx_constant)]
const KALKER: [[f64; 12]; 19] = [
    [2.51, 3.31, 4.85, 2.51, 2.52, 2.53, 0.334, 0.473, 0.731, 6.42, 8.28, 11.7],
    [2.59, 3.37, 4.81, 2.59, 2.63, 2.66, 0.483, 0.603, 0.809, 3.46, 4.27, 5.66],
    [2.68, 3.44, 4.80, 2.68, 2.75, 2.81, 0.607, 0.715, 0.889, 2.49, 2.96, 3.72],
    [2.78, 3.53, 4.82, 2.78, 2.88, 2.98, 0.720, 0.823, 0.977, 2.02, 2.32, 2.77],
    [2.88, 3.62, 4.83, 2.88, 3.01, 3.14, 0.827, 0.929, 1.07, 1.74, 1.93, 2.22],
    [2.98, 3.72, 4.91, 2.98, 3.14, 3.31, 0.930, 1.03, 1.18, 1.56, 1.68, 1.86],
    [3.09, 3.81, 4.97, 3.09, 3.28, 3.48, 1.03, 1.14, 1.29, 1.43, 1.50, 1.60],
    [3.19, 3.91, 5.05, 3.19, 3.41, 3.65, 1.13, 1.25, 1.40, 1.34, 1.37, 1.42],
    [3.29, 4.01, 5.12, 3.29, 3.54, 3.82, 1.23, 1.36, 1.51, 1.27, 1.27, 1.27],
    [3.40, 4.12, 5.20, 3.40, 3.67, 3.98, 1.33, 1.47, 1.63, 1.21, 1.19, 1.16],
    [3.51, 4.22, 5.30, 3.51, 3.81, 4.16, 1.44, 1.59, 1.77, 1.16, 1.11, 1.06],
    [3.65, 4.36, 5.42, 3.65, 3.99, 4.39, 1.58, 1.75, 1.94, 1.10, 1.04, 0.95],
    [3.82, 4.54, 5.58, 3.82, 4.21, 4.67, 1.76, 1.95, 2.18, 1.05, 0.965, 0.85],
    [4.06, 4.78, 5.80, 4.06, 4.50, 5.04, 2.01, 2.23, 2.50, 1.01, 0.892, 0.75],
    [4.37, 5.10, 6.11, 4.37, 4.90, 5.56, 2.35, 2.62, 2.96, 0.958, 0.819, 0.65],
    [4.84, 5.57, 6.57, 4.84, 5.48, 6.31, 2.88, 3.24, 3.70, 0.912, 0.747, 0.55],
    [5.57, 6.34, 7.34, 5.57, 6.40, 7.51, 3.79, 4.32, 5.01, 0.868, 0.674, 0.45],
    [6.96, 7.78, 8.82, 6.96, 8.14, 9.79, 5.72, 6.63, 7.89, 0.828, 0.601, 0.35],
    [10.7, 11.7, 12.9, 10.7, 12.8, 16.0, 12.2, 14.6, 18.0, 0.795, 0.526, 0.25],
];

/// (C11, C22 and C23 checked digit by digit against a published copy of Table E.3; the C33
/// column is checked against its asymptote only, see the tests.)
///
/// Kalker's coefficients [C11, C22, C23, C33] for the semi-axis ratio a/b (a along rolling) and
/// Poisson's ratio nu in [0, 0.5]: linear in the table's abscissa (a/b up to 1, then b/a),
/// quadratic (Lagrange through nu = 0, 0.25, 0.5) in nu. Ratios beyond 10:1 take the end rows.
pub fn kalker_coefficients(a_over_b: f64, nu: f64) -> [f64; 4] {
    // Abscissa t in [0, 18]: row index.
    let t = if a_over_b <= 1.0 {
        (a_over_b.max(0.1) - 0.1) / 0.1
    } else {
        9.0 + (1.0 - (1.0 / a_over_b).max(0.1)) / 0.1
    };
    let i = (t.floor() as usize).min(17);
    let w = t - i as f64;
    let nu = nu.clamp(0.0, 0.5);
    // Lagrange weights on nodes 0, 0.25, 0.5.
    let l0 = (nu - 0.25) * (nu - 0.5) / ((0.0 - 0.25) * (0.0 - 0.5));
    let l1 = (nu - 0.0) * (nu - 0.5) / ((0.25 - 0.0) * (0.25 - 0.5));
    let l2 = (nu - 0.0) * (nu - 0.25) / ((0.5 - 0.0) * (0.5 - 0.25));
    let mut out = [0.0; 4];
    for (c, o) in out.iter_mut().enumerate() {
        let row = |r: usize| {
            let x = &KALKER[r][3 * c..3 * c + 3];
            l0 * x[0] + l1 * x[1] + l2 * x[2]
        };
        *o = (1.0 - w) * row(i) + w * row(i + 1);
    }
    out
}

/// Creepages of one contact: longitudinal, lateral (in the contact plane), spin (1/m).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Creepage {
    pub long: f64,
    pub lat: f64,
    pub spin: f64,
}

/// Creep forces on the wheel in the contact plane (N) and spin moment about the normal (N m).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CreepForce {
    pub long: f64,
    pub lat: f64,
    pub spin_moment: f64,
}

/// Kalker's linear theory (Kalker 1967) with the coefficients of the Hertz ellipse:
/// F_x = -G ab C11 xi_x, F_y = -G ab C22 xi_y - G (ab)^1.5 C23 phi,
/// M_z = G (ab)^1.5 C23 xi_y - G (ab)^2 C33 phi; then the Shen-Hedrick-Elkins saturation
/// (Shen, Hedrick & Elkins 1983): with F = |(F_x, F_y)| and u = F / (mu N),
/// F' = mu N (u - u^2/3 + u^3/27) for u < 3, F' = mu N otherwise; all three scaled by F'/F.
pub fn shen_hedrick_elkins(
    ellipse: &HertzEllipse,
    load: f64,
    creep: &Creepage,
    shear_modulus: f64,
    nu: f64,
    friction: f64,
) -> CreepForce {
    if load <= 0.0 || ellipse.a <= 0.0 || friction <= 0.0 {
        return CreepForce::default();
    }
    let c = kalker_coefficients(ellipse.a / ellipse.b, nu);
    let ab = ellipse.a * ellipse.b;
    let g = shear_modulus;
    let fx = -g * ab * c[0] * creep.long;
    let fy = -g * ab * c[1] * creep.lat - g * ab.powf(1.5) * c[2] * creep.spin;
    let mz = g * ab.powf(1.5) * c[2] * creep.lat - g * ab * ab * c[3] * creep.spin;
    let f = fx.hypot(fy);
    let limit = friction * load;
    let scale = if f <= 1e-12 * limit {
        1.0
    } else {
        let u = f / limit;
        let fs = if u < 3.0 { limit * (u - u * u / 3.0 + u * u * u / 27.0) } else { limit };
        fs / f
    };
    CreepForce { long: fx * scale, lat: fy * scale, spin_moment: mz * scale }
}

/// Normal load of eq. (1): P = C_H pen^(3/2) for a positive approach pen (m), else 0 (loss of
/// contact).
pub fn hertz_normal_load(c_h: f64, approach: f64) -> f64 {
    if approach > 0.0 {
        c_h * approach * approach.sqrt()
    } else {
        0.0
    }
}

/// Hunt and Crossley's dissipative normal load (Hunt & Crossley 1975, "Coefficient of
/// restitution interpreted as damping in vibroimpact", J. Appl. Mech. 42, 440-445): the
/// elastic load `elastic` = C_H delta^1.5 of eq. (1) times (1 + 3/2 alpha d(delta)/dt), with
/// `approach_rate` d(delta)/dt (m/s, positive while the contact closes) and `alpha` (s/m); never
/// negative (no tension while the contact opens fast). The damping vanishes with the elastic
/// load, so the load stays continuous where a contact closes or opens. A free impact at the
/// normal speed v rebounds with e ~ 1 - alpha v for small alpha v (checked by a test).
pub fn hunt_crossley(elastic: f64, alpha: f64, approach_rate: f64) -> f64 {
    if elastic > 0.0 {
        (elastic * (1.0 + 1.5 * alpha * approach_rate)).max(0.0)
    } else {
        0.0
    }
}

/// Eq. (2) of the paper for one contact: the vertical load P_wrz = P_n cos(delta) + F_ty sin(delta)
/// and lateral force F_wry = -P_n sin(delta) + F_ty cos(delta) on the rail, expressed for a
/// contact angle delta measured so that the normal pushes the wheel towards the track centre.
/// `side_sign` is -1 for the left wheel, +1 for the right; `f_tau` is the lateral creep force on
/// the rail in the contact plane, along the tangent pointing to +Y. Returns (vertical, lateral)
/// on the rail in the track frame.
pub fn eq2_rail_forces(normal: f64, f_tau: f64, delta: f64, side_sign: f64) -> (f64, f64) {
    let (s, c) = delta.sin_cos();
    // Rail pushes the wheel along n = (0, -side sin, -cos); the wheel pushes the rail along -n:
    // vertical component P_n cos(delta), lateral side * P_n sin(delta) (outwards).
    let vertical = normal * c - side_sign * f_tau * s;
    let lateral = side_sign * normal * s + f_tau * c;
    (vertical, lateral)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// K and E against Abramowitz & Stegun Table 17.1 (m = 0.5: K = 1.8540747, E = 1.3506439),
    /// tolerance 1e-7.
    #[test]
    fn elliptic_integrals_match_tables() {
        let (k, e) = elliptic_ke(0.5);
        assert!((k - 1.854_074_677).abs() < 1e-7, "{k}");
        assert!((e - 1.350_643_881).abs() < 1e-7, "{e}");
        let (k0, e0) = elliptic_ke(0.0);
        assert!((k0 - std::f64::consts::FRAC_PI_2).abs() < 1e-14);
        assert!((e0 - std::f64::consts::FRAC_PI_2).abs() < 1e-14);
    }

    /// Sphere on plane (A = B = 1/(2R)): a^3 = 3 N R / (4 E*) exactly (Johnson eq. 4.22); a
    /// nearly circular ellipse (B/A = 1.0001) converges to it within 1e-4 relative.
    #[test]
    fn hertz_circle_limit() {
        let (r, n, es) = (0.5f64, 1.0e5f64, 1.15e11f64);
        let exact = (3.0 * n * r / (4.0 * es)).cbrt();
        let c = hertz_ellipse(1.0 / (2.0 * r), 1.0 / (2.0 * r), n, es);
        assert!((c.a - exact).abs() < 1e-12 && (c.b - exact).abs() < 1e-12);
        let near = hertz_ellipse(1.0 / (2.0 * r), 1.0001 / (2.0 * r), n, es);
        assert!((near.a - exact).abs() / exact < 1e-4 && (near.b - exact).abs() / exact < 1e-4);
        // Load balance: the ellipsoidal pressure integrates to N: 2/3 p0 pi a b = N (1e-12).
        let el = hertz_ellipse(0.8, 3.0, n, es);
        assert!((2.0 / 3.0 * el.p0 * std::f64::consts::PI * el.a * el.b - n).abs() < 1e-6);
        // The long axis lies along the smaller curvature.
        assert!(el.a > el.b);
    }

    /// Johnson 1985 Fig. 4.4 / the classic Hertz table: for B/A = 10 (ellipticity
    /// k = b/a about 0.2 ... 0.22); independent check with the approximation of
    /// Greenwood (1997) b/a ~ (A/B)^(2/3) within 5 %.
    #[test]
    fn hertz_ellipticity_against_greenwood_approximation() {
        for &ratio in &[2.0f64, 5.0, 10.0] {
            let el = hertz_ellipse(1.0, ratio, 1.0e5, 1.15e11);
            let k = el.b / el.a;
            let approx = (1.0f64 / ratio).powf(2.0 / 3.0);
            assert!((k - approx).abs() / approx < 0.05, "ratio {ratio}: {k} vs {approx}");
        }
    }

    /// Kalker's asymptotes for a/b -> 0 (Kalker 1967): C11 -> pi^2 / (4 (1 - nu)),
    /// C22 -> pi^2 / 4; the a/b = 0.1 row lies within 3 % of them (further asymptotes below). And C11 = C22 for nu = 0
    /// (exact property of the theory) across the table, to the table's 3 digits.
    #[test]
    fn kalker_table_limits() {
        let p2 = std::f64::consts::PI.powi(2) / 4.0;
        for &nu in &[0.0, 0.25, 0.5] {
            let c = kalker_coefficients(0.1, nu);
            assert!((c[0] - p2 / (1.0 - nu)).abs() / (p2 / (1.0 - nu)) < 0.03, "{nu} {c:?}");
            assert!((c[1] - p2).abs() / p2 < 0.03);
        }
        for row in &KALKER {
            assert_eq!(row[0], row[3]);
        }
        // C23 -> pi sqrt(g) / 3 for nu = 0 (Kalker 1967), within 2 % at g = 0.1; C33 ->
        // pi^2 / (16 (1 - nu) g), within 6 % at g = 0.1 for nu = 0, 0.25, 0.5.
        let c = kalker_coefficients(0.1, 0.0);
        let c23 = std::f64::consts::PI * 0.1f64.sqrt() / 3.0;
        assert!((c[2] - c23).abs() < 0.02 * c23, "{c:?}");
        for &nu in &[0.0, 0.25, 0.5] {
            let c33 = std::f64::consts::PI.powi(2) / (16.0 * (1.0 - nu) * 0.1);
            let c = kalker_coefficients(0.1, nu);
            assert!((c[3] - c33).abs() < 0.06 * c33, "nu {nu}: {} vs {c33}", c[3]);
        }
        // Interpolation reproduces nodes exactly and is monotone in C11 with nu.
        let c = kalker_coefficients(1.0, 0.25);
        assert!((c[0] - 4.12).abs() < 1e-12 && (c[3] - 1.19).abs() < 1e-12);
        let c = kalker_coefficients(2.0, 0.5);
        assert!((c[2] - 2.96).abs() < 1e-12);
    }

    /// SHE: for small creepage the force equals Kalker's linear force (within 0.1 % at
    /// u = 0.003); it saturates at mu N for large creepage (exactly), and F' / (mu N) at u = 1
    /// is 1 - 1/3 + 1/27.
    #[test]
    fn she_linear_and_saturated() {
        let el = HertzEllipse { a: 6e-3, b: 5e-3, p0: 0.0 };
        let (n, g, nu, mu) = (6e4, 8e10, 0.3, 0.3);
        let c = kalker_coefficients(1.2, nu);
        let small = Creepage { long: 1e-6, lat: 0.0, spin: 0.0 };
        let f = shen_hedrick_elkins(&el, n, &small, g, nu, mu);
        let lin = -g * 3e-5 * c[0] * 1e-6;
        assert!((f.long - lin).abs() / lin.abs() < 1e-3);
        let big = Creepage { long: 0.0, lat: 0.5, spin: 0.0 };
        let f = shen_hedrick_elkins(&el, n, &big, g, nu, mu);
        assert!((f.lat.abs() - mu * n).abs() < 1e-9 * n);
        let x = mu * n / (g * 3e-5 * c[0]);
        let f = shen_hedrick_elkins(&el, n, &Creepage { long: x, lat: 0.0, spin: 0.0 }, g, nu, mu);
        assert!((f.long.abs() / (mu * n) - (1.0 - 1.0 / 3.0 + 1.0 / 27.0)).abs() < 1e-12);
    }

    /// Eq. (2) conserves the force's magnitude and reduces to (P_n, 0) at delta = 0.
    #[test]
    fn eq2_rotation() {
        let (z, y) = eq2_rail_forces(5e4, 3e3, 0.05, 1.0);
        assert!(((z * z + y * y).sqrt() - (5e4f64.hypot(3e3))).abs() < 1e-9);
        assert_eq!(eq2_rail_forces(5e4, 0.0, 0.0, -1.0), (5e4, 0.0));
    }

    /// Surface approach under the Hertz pressure p0 sqrt(1 - x^2/a^2 - y^2/b^2) at (x0, y0):
    /// Boussinesq, u = 1/(pi E*) integral p / r dA, integrated in polar coordinates around the
    /// point, the radial integral in closed form (sqrt of a quadratic), 4000 angles.
    fn boussinesq_approach(el: &HertzEllipse, e_star: f64, x0: f64, y0: f64) -> f64 {
        let n = 4000;
        let mut sum = 0.0;
        for i in 0..n {
            let t = (i as f64 + 0.5) * 2.0 * std::f64::consts::PI / n as f64;
            let (s, c) = t.sin_cos();
            // 1 - q(rho) = -(alpha rho^2 + beta rho + gamma0), q the ellipse form on the ray.
            let alpha = (c / el.a).powi(2) + (s / el.b).powi(2);
            let beta = 2.0 * (x0 * c / (el.a * el.a) + y0 * s / (el.b * el.b));
            let gamma = (x0 / el.a).powi(2) + (y0 / el.b).powi(2) - 1.0;
            let disc = (beta * beta - 4.0 * alpha * gamma).sqrt();
            let (r1, r2) = ((-beta + disc) / (2.0 * alpha), (-beta - disc) / (2.0 * alpha));
            let (cm, h) = (0.5 * (r1 + r2), 0.5 * (r1 - r2));
            let t0 = (-cm / h).acos();
            sum += alpha.sqrt() * 0.5 * h * h * (t0 - t0.sin() * t0.cos());
        }
        el.p0 * sum * (2.0 * std::f64::consts::PI / n as f64) / (std::f64::consts::PI * e_star)
    }

    /// Independent check of the ellipse: the Boussinesq surface approach under its pressure is
    /// delta - A x^2 - B y^2 inside the contact (Johnson 1985, eq. 3.39): A and B recovered from
    /// the numerical integral at (0, 0), (a/2, 0), (0, b/2) within 1e-8, for B/A = 0.5, 3, 20.
    #[test]
    fn hertz_ellipse_reproduces_the_gap() {
        let (n, es) = (6.0e4, 1.15e11);
        for &(ca, cb) in &[(1.09, 0.545), (1.09, 3.27), (0.2, 4.0)] {
            let el = hertz_ellipse(ca, cb, n, es);
            let u0 = boussinesq_approach(&el, es, 0.0, 0.0);
            let ux = boussinesq_approach(&el, es, 0.5 * el.a, 0.0);
            let uy = boussinesq_approach(&el, es, 0.0, 0.5 * el.b);
            let a_num = (u0 - ux) / (0.25 * el.a * el.a);
            let b_num = (u0 - uy) / (0.25 * el.b * el.b);
            assert!((a_num - ca).abs() < 1e-8 * ca, "A {a_num} vs {ca}");
            assert!((b_num - cb).abs() < 1e-8 * cb, "B {b_num} vs {cb}");
        }
    }

    /// Hunt and Crossley (1975): a free mass striking the contact at the normal speed v rebounds
    /// with the restitution e ~ 1 - alpha v for small alpha v. A 700 kg wheel on the paper's
    /// C_H (1.13e11 N/m^1.5), integrated by RK4 with 0.2 us steps through the impact: (1 - e) /
    /// (alpha v) within 2 % of 1 for alpha v = 0.004 and 0.01 (0.996 and 0.990 measured); at
    /// alpha = 0 the impact is elastic to 1e-6; the load never pulls (no tension at rebound).
    #[test]
    fn hunt_crossley_restitution_is_one_less_alpha_v() {
        let (m, c_h) = (700.0, 1.13e11);
        let rebound = |alpha: f64, v0: f64| -> f64 {
            let force = |d: f64, v: f64| {
                let f = hunt_crossley(hertz_normal_load(c_h, d), alpha, v);
                assert!(f >= 0.0);
                f
            };
            let rate = |d: f64, v: f64| (v, -force(d, v) / m);
            let (mut d, mut v, h) = (0.0f64, v0, 2e-7);
            for _ in 0..200_000 {
                let k1 = rate(d, v);
                let k2 = rate(d + 0.5 * h * k1.0, v + 0.5 * h * k1.1);
                let k3 = rate(d + 0.5 * h * k2.0, v + 0.5 * h * k2.1);
                let k4 = rate(d + h * k3.0, v + h * k3.1);
                d += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
                v += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
                if d < 0.0 && v < 0.0 {
                    return -v / v0;
                }
            }
            panic!("no rebound");
        };
        assert!((rebound(0.0, 0.05) - 1.0).abs() < 1e-6);
        for (alpha, v0) in [(0.2, 0.02), (0.2, 0.05)] {
            let e = rebound(alpha, v0);
            let ratio = (1.0 - e) / (alpha * v0);
            println!("alpha {alpha} s/m, v {v0} m/s: e = {e:.6}, (1 - e) / (alpha v) = {ratio:.4}");
            assert!((ratio - 1.0).abs() < 0.02, "alpha {alpha}, v {v0}: e {e}");
        }
    }
}
