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
}

impl SpinSlipPoint {
    /// The fraction theta of the step.
    pub fn fraction(self) -> f64 {
        match self {
            SpinSlipPoint::SixthStep => 1.0 / 6.0,
            SpinSlipPoint::ElementCentre => 0.0,
            SpinSlipPoint::HalfStep => 0.5,
        }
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
