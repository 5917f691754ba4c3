//! The rigid slip of one rolling step (the paper's eq. 8) and where its spin part is evaluated.
//!
//! Over a step dq the particle now at the element centre x_I came from x_I + dq (the patch
//! moves in +x). The slip of eq. 11 is the rigid slip plus the displacement difference,
//!   S_I = W_I + u_I - u_I',   u_I' = u(x_I + dq) of the previous step (steady: of the same
//! solution), i.e. a one-sided (upwind) difference of the continuous slip
//!   s = dq (w - du/dx),   w = (xi - phi y, eta + phi x),
//! taken over [x_I, x_I + dq]. The creepages xi, eta are constant in x, so where W is evaluated
//! matters only for the spin term of W2 = dq (eta + phi x). Evaluated at the element centre
//! (W2 = dq (eta + phi x_I)) it differs from the step's mean dq (eta + phi (x_I + dq / 2)) by
//! dq^2 phi / 2, so the discrete stick equations carry a first-order error in spin only.
//!
//! [`SpinSlipPoint::SixthStep`], the default, is the discretisation of Vollebregt's CONTACT
//! (its steady-state and transient rolling rigid slip; kinematic input `facphi`, default 1/6):
//!   W1 = dq (xi - phi y),   W2 = dq (eta + phi (x_I + dq / 6))
//! for rolling in +x (for a rolling direction chi the offset is dq/6 (cos chi, sin chi)).
//! Shifting the spin term by a fraction theta of the step is exactly the lateral creepage
//! phi theta dq added to eta: in the linear (all-stick) regime it moves Fy by
//! -G c^2 C22 phi theta dq, of the size of the upwind difference's own first-order error.
//!
//! Which theta is best is not settled by a truncation argument: the half step (the mean of w
//! over the particle's path) would be consistent for a pointwise exact u, but the discrete u of
//! piecewise-constant tractions with square-root edges is not. The grid-convergence study
//! (`docs/physics/spin-discretisation.md`; the ignored test `spin_discretisation_study`
//! reproduces it) finds all three points first order and converging to the same limit; with
//! 1/6 the error constant of Fy is about a third of the element centre's (RMS over 16 spin
//! cases on the paper's 21 x 21 grid 0.67 % against 1.95 % of f N) and Mz, Fx improve too. In
//! the all-stick limit the element centre is the better one (C23 within 0.6 % of Kalker's on
//! every grid, the dq/6 term adding +C22 dq / (6 c), 6 % on 21 x 21). The best theta varies
//! from case to case (about 0 to 0.3); CONTACT's 1/6 is taken as published, not fitted.
//!
//! [`SpinSlipPoint::ThreePoint`] (steady rolling only, a study option) replaces the two-point
//! difference by the three-point upwind one, S_I = W(x_I) + (3 u_I - 4 u(x_I + dq) +
//! u(x_I + 2 dq)) / 2, so that slip, rigid slip and Coulomb's law all refer to the element
//! centre. It removes the first-order term of the all-stick coefficients (C22 1.0 % from
//! Kalker's on 21 x 21 against 5.9 %) and most of the full-slip error, but on the paper's grid
//! partial slip at moderate spin is dominated by where the discrete leading edge falls within
//! an element (up to 3 % f N), so it does not meet 0.5 % f N in every case and is not the
//! default (the doc above, section "The three-point transport difference").
//!
//! [`SpinSlipPoint::ThreePointCutEdges`] (steady rolling, f = f', a study option) adds to it
//! each row's end elements cut at the contact edge estimated from the pressure, and the
//! leading element's difference over its distance to that edge (`cut_edges.rs`): all 16 spin
//! cases of the paper's grid within 0.5 % f N (Fy RMS 0.27 %), but not every patch size (the
//! doc's lattice check: RMS 0.40 %, largest 1.1 %), and a dense solve.

use super::influence::Kernels;
use super::tangential::Creepage;
use super::Grid;
use serde::{Deserialize, Serialize};

/// Where the spin part of the rigid slip W is evaluated within a rolling step of length dq
/// (steady and transient rolling alike), as a fraction theta of the step ahead of the element
/// centre: W2 = dq (eta + phi (x_I + theta dq)), W1 = dq (xi - phi y_J).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum SpinSlipPoint {
    /// theta = 1/6: Vollebregt's CONTACT (its kinematic input `facphi`, default 1/6).
    #[default]
    SixthStep,
    /// theta = 0: the element centre (the model before the study; kept to reproduce it).
    ElementCentre,
    /// theta = 1/2: the mean of the rigid slip over the particle's path in the step.
    HalfStep,
    /// theta = 0 with the three-point (second-order) upwind transport difference of steady
    /// rolling, S_I = W(x_I) + (3 u_I - 4 u(x_I + dq) + u(x_I + 2 dq)) / 2: slip, rigid slip
    /// and Coulomb's law all at the element centre (steady rolling only; see
    /// [`three_point_kernel`]).
    ThreePoint,
    /// [`SpinSlipPoint::ThreePoint`] with each row's first and last element cut at the contact
    /// edge estimated from the pressure (p^2 quadratic in x along the row), the leading
    /// element's transport difference taken over its distance to that edge (steady rolling
    /// only, f = f'; a dense solve, meant for the paper's grid: `cut_edges.rs`).
    ThreePointCutEdges,
}

impl SpinSlipPoint {
    /// The fraction theta of the step.
    pub fn fraction(self) -> f64 {
        match self {
            SpinSlipPoint::SixthStep => 1.0 / 6.0,
            SpinSlipPoint::ElementCentre => 0.0,
            SpinSlipPoint::HalfStep => 0.5,
            SpinSlipPoint::ThreePoint | SpinSlipPoint::ThreePointCutEdges => 0.0,
        }
    }

    /// Whether the transport difference is the three-point one (steady rolling).
    pub fn three_point(self) -> bool {
        self == SpinSlipPoint::ThreePoint
    }

    /// Whether the discretisation exists for steady rolling only (the three-point ones).
    pub fn steady_only(self) -> bool {
        matches!(self, SpinSlipPoint::ThreePoint | SpinSlipPoint::ThreePointCutEdges)
    }
}

/// The steady-state kernel of the three-point upwind difference,
///   (3 A(x) - 4 A(x + dx) + A(x + 2 dx)) / 2,
/// from the unshifted kernel `a0` and those shifted by one and two elements (`a1`, `a2`).
/// With u sampled exactly it is dx du/dx at x_I up to O(dx^3) (the two-point A(x) - A(x + dx)
/// is that at x_I + dx / 2, i.e. O(dx^2) at x_I), so the stick equations S_I = 0 and the slip
/// direction of Coulomb's law refer to the same point as the traction p_I.
pub fn three_point_kernel(a0: &Kernels, a1: &Kernels, a2: &Kernels) -> Kernels {
    let comb = |x: &[f64], y: &[f64], z: &[f64]| {
        x.iter().zip(y).zip(z).map(|((a, b), c)| 1.5 * a - 2.0 * b + 0.5 * c).collect::<Vec<_>>()
    };
    Kernels {
        nx: a0.nx,
        ny: a0.ny,
        width: a0.width,
        a33: comb(&a0.a33, &a1.a33, &a2.a33),
        a11: comb(&a0.a11, &a1.a11, &a2.a11),
        a22: comb(&a0.a22, &a1.a22, &a2.a22),
        a12: comb(&a0.a12, &a1.a12, &a2.a12),
    }
}

/// The rigid slip (W1, W2) over a step `dq` on every element of `g` (m), eq. 8 with the spin
/// term evaluated at x_I + theta dq (see [`SpinSlipPoint`]).
pub fn rigid_slip(g: &Grid, c: &Creepage, dq: f64, point: SpinSlipPoint) -> (Vec<f64>, Vec<f64>) {
    let n = g.len();
    let shift = point.fraction() * dq;
    let (mut w1, mut w2) = (vec![0.0; n], vec![0.0; n]);
    for j in 0..g.ny {
        for i in 0..g.nx {
            let e = j * g.nx + i;
            w1[e] = dq * (c.longitudinal - c.spin * g.y(j));
            w2[e] = dq * (c.lateral + c.spin * (g.x(i) + shift));
        }
    }
    (w1, w2)
}
