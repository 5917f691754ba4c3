//! The tangential problem of rolling contact (the paper's eqs. 6-8, 11): given the pressure p3,
//! find tractions p_t = (p1, p2) on body 1 with
//!   slip  S_j = W_j + sum_i A(j - i) p_i - u'_j                                  (eq. 11)
//!   stick |p_t| <= f p3 and S = 0;  slip p_t = -f' p3 S / |S|                  (eq. 7)
//! where W_j is the rigid slip over one step dq (eq. 8):
//!   W1 = dq (xi - phi y),   W2 = dq (eta + phi (x + dq/6)),
//! its spin term evaluated a sixth of the step ahead of the element centre as in Vollebregt's
//! CONTACT (`steady_slip.rs`; `TangentialOptions::spin_slip` selects another point),
//! and u'_j the previous step's displacement difference at the same material particle, which
//! was at x_j + dq (the patch moves in +x). Transient rolling marches steps from rest; steady
//! rolling has u'(x) = u(x + dx) of the same solution (dq = dx), i.e. the kernel A(x) - A(x + dx)
//! (Kalker 1990, section 2.4: the discretised transport derivative).
//!
//! Solvers (`TangentialOptions::method`): by default the active-set Newton method with GMRES
//! and FFT products of `newton.rs` (equal bounds f = f'; it falls back to the line
//! Gauss-Seidel, from its last iterate, if it does not converge in 40 iterations, and hands
//! f > f' to it: that solution depends on the iteration path). Both stop on the largest
//! traction change of an iteration (Newton step or sweep) below `tolerance` times the largest
//! |p_t| with no element changing between stick and slip.
//!
//! The line Gauss-Seidel (`line_gauss_seidel.rs`) solves each contact row (a line in the
//! rolling direction) for its own tractions with the other rows fixed, accelerated by Anderson
//! mixing. The products act on the contact's bounding box (`window.rs`); the small dense
//! factorisations of both solvers are in `linalg.rs`.

use super::fft::Convolver;
use super::influence::Kernels;
use super::line_gauss_seidel::gauss_seidel;
use super::normal::NormalSolution;
use super::steady_slip::{rigid_slip, SpinSlipPoint};
use super::window::{window_convolver, KernelSet, TangKernel, Window};
use super::{newton, ContactError, ContactSolver, Grid};
use serde::{Deserialize, Serialize};

/// Creepages (Kalker's definition: rigid slip velocity over rolling speed).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Creepage {
    /// xi, longitudinal (-).
    pub longitudinal: f64,
    /// eta, lateral (-).
    pub lateral: f64,
    /// phi, spin (1/m).
    pub spin: f64,
}

/// Coulomb friction (eq. 7): f in the stick area, f' in the slip area.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Friction {
    /// Static coefficient f.
    #[serde(rename = "static")]
    pub static_coefficient: f64,
    /// Kinetic coefficient f' (<= f).
    pub kinetic: f64,
}

impl Friction {
    pub fn validate(&self) -> Result<(), ContactError> {
        let (f, fk) = (self.static_coefficient, self.kinetic);
        if !(f.is_finite() && f > 0.0) {
            return Err(ContactError::BadInput(format!(
                "friction.static = {f}: must be finite and > 0"
            )));
        }
        if !(fk.is_finite() && fk > 0.0 && fk <= f) {
            return Err(ContactError::BadInput(format!(
                "friction.kinetic = {fk}: accepted range is 0 < f' <= friction.static = {f}"
            )));
        }
        Ok(())
    }
}

/// Steady-state or transient rolling.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum RollingMode {
    /// Steady state: step length equals the element size dx.
    Steady,
    /// Transient rolling from rest (zero traction): `steps` steps of `step_length` (m).
    Transient { steps: usize, step_length: f64 },
}

/// Rolling: speed V (m/s) and mode.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Rolling {
    pub speed: f64,
    pub mode: RollingMode,
}

impl Rolling {
    pub fn validate(&self) -> Result<(), ContactError> {
        if !(self.speed.is_finite() && self.speed > 0.0) {
            let m = format!("rolling.speed = {} m/s: must be finite and > 0", self.speed);
            return Err(ContactError::BadInput(m));
        }
        if let RollingMode::Transient { steps, step_length } = self.mode {
            if !(1..=100_000).contains(&steps) {
                let m = format!("rolling.steps = {steps}: accepted range is 1..=100000");
                return Err(ContactError::BadInput(m));
            }
            if !(step_length.is_finite() && step_length > 0.0) {
                return Err(ContactError::BadInput(format!(
                    "rolling.step_length = {step_length} m: must be finite and > 0"
                )));
            }
        }
        Ok(())
    }
}

/// The solver of the tangential problem.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum TangentialMethod {
    /// Active-set Newton with GMRES and FFT products (`newton.rs`); falls back to the line
    /// Gauss-Seidel, from its last iterate, if it does not converge.
    #[default]
    Newton,
    /// Line Gauss-Seidel with Anderson mixing (`line_gauss_seidel.rs`).
    LineGaussSeidel,
}

/// Solver controls.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TangentialOptions {
    /// Stop when the largest traction change of a sweep (Newton: of a Newton step) is below
    /// tolerance * max |p_t| and no element changed between stick and slip.
    pub tolerance: f64,
    /// Give up (error) after this many Gauss-Seidel sweeps (per step in transient rolling;
    /// the Newton method's own limit is 40 iterations, then Gauss-Seidel takes over).
    pub max_sweeps: usize,
    /// Rows per block of the line Gauss-Seidel (0: chosen from an operation count, see
    /// `row_block_size` in `line_gauss_seidel.rs`). Within a block a row's traction change is
    /// added to the later rows of the block by dense kernel columns; the next block starts from
    /// the exact slip by one FFT product. Every block size gives the same iterates (up to
    /// round-off).
    #[serde(default)]
    pub row_block: usize,
    /// The solver; both stop on the same measure (see `tolerance`).
    #[serde(default)]
    pub method: TangentialMethod,
    /// Where the spin part of the rigid slip is evaluated within a rolling step (see
    /// `steady_slip.rs`); the default is CONTACT's x + dq / 6.
    #[serde(default)]
    pub spin_slip: SpinSlipPoint,
}

impl Default for TangentialOptions {
    fn default() -> Self {
        TangentialOptions {
            tolerance: 1e-5,
            max_sweeps: 1000,
            row_block: 0,
            method: TangentialMethod::Newton,
            spin_slip: SpinSlipPoint::default(),
        }
    }
}

/// The solution of the tangential problem (the last step in transient rolling).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TangentialSolution {
    pub grid: Grid,
    /// Tractions p1, p2 on body 1 (Pa).
    pub px: Vec<f64>,
    pub py: Vec<f64>,
    /// Pressure p3 (Pa), copied from the normal solution.
    pub pressure: Vec<f64>,
    /// Slip S1, S2 over the last step (m), eq. 11; zero outside the contact.
    pub sx: Vec<f64>,
    pub sy: Vec<f64>,
    /// Element in contact and sticking.
    pub stick: Vec<bool>,
    /// Step length dq (m): dx in steady rolling.
    pub step_length: f64,
    /// Rolling speed V (m/s).
    pub speed: f64,
    /// Creepages of the solve.
    pub creepage: Creepage,
    /// Iterations used, summed over the steps: Newton iterations or Gauss-Seidel sweeps
    /// (including the sweeps of a fallback to Gauss-Seidel).
    pub sweeps: usize,
    /// Influence products by FFT used, summed over the steps.
    #[serde(default)]
    pub products: usize,
    /// Steps rolled (1 in steady rolling).
    pub steps: usize,
}

/// An element's own influence (A11, A22 at offset 0): the diagonal D of the local problems.
pub(super) fn self_influence(k: &Kernels) -> Result<[f64; 2], ContactError> {
    let c0 = k.index(0, 0);
    let d = [k.a11[c0], k.a22[c0]];
    if !(d[0] > 0.0 && d[1] > 0.0) {
        return Err(ContactError::Singular(format!(
            "tangential problem: non-positive diagonal influence ({}, {})",
            d[0], d[1]
        )));
    }
    Ok(d)
}

/// The local problem of one element: minimise over the disc |p| <= g with slip
/// s = sr + D p, D = diag(d1, d2) > 0. Stick if |D^-1 sr| <= g_stick, else slip on the disc of
/// radius g (|p| = g, p = -g s/|s|): s_k = sr_k sigma / (sigma + g d_k) with sigma = |s| the
/// root of sum sr_k^2 / (sigma + g d_k)^2 = 1 (Newton from sigma = 0, monotone).
/// Returns (p1, p2, stick).
pub(super) fn local_solve(
    sr: [f64; 2],
    d: [f64; 2],
    g_stick: f64,
    g_slip: f64,
) -> (f64, f64, bool) {
    let pst = [-sr[0] / d[0], -sr[1] / d[1]];
    if pst[0] * pst[0] + pst[1] * pst[1] <= g_stick * g_stick {
        return (pst[0], pst[1], true);
    }
    let g = g_slip;
    if g <= 0.0 {
        return (0.0, 0.0, false);
    }
    // Start left of the root: at sigma = |sr| - g max(d) every term has denominator <= |sr|,
    // so the sum is >= 1 (exact for d1 = d2).
    let mut sigma = ((sr[0] * sr[0] + sr[1] * sr[1]).sqrt() - g * d[0].max(d[1])).max(0.0);
    // Newton from the left of the root of a convex decreasing function: monotone; quadratic
    // convergence, 1e-13 relative is reached in a handful of steps.
    for _ in 0..60 {
        let (a, b) = (sigma + g * d[0], sigma + g * d[1]);
        let (qa, qb) = (sr[0] / a, sr[1] / b);
        let psi = qa * qa + qb * qb - 1.0;
        let dpsi = -2.0 * (qa * qa / a + qb * qb / b);
        let step = psi / dpsi;
        sigma -= step;
        if step.abs() <= 1e-13 * sigma.abs() || psi <= 0.0 {
            break;
        }
    }
    let sigma = sigma.max(0.0);
    (-g * sr[0] / (sigma + g * d[0]), -g * sr[1] / (sigma + g * d[1]), false)
}

/// The data of one quasi-static tangential step: s = b + K p over the contact.
#[derive(Clone, Copy)]
pub(super) struct Step<'a> {
    pub grid: &'a Grid,
    pub contact: &'a [bool],
    pub bound_static: &'a [f64],
    pub bound_kinetic: &'a [f64],
    pub b1: &'a [f64],
    pub b2: &'a [f64],
    /// Steady rolling: b is the rigid slip W over one element (the strip-theory cold start
    /// of the Newton method applies).
    pub steady: bool,
}

/// The result of a step's solve: converged or not, iterations (Newton iterations or
/// Gauss-Seidel sweeps), FFT products, slip S1, S2 (zero in the stick area and outside the
/// contact; empty when not converged).
pub(super) struct Solved {
    pub converged: bool,
    pub iterations: usize,
    pub products: usize,
    pub s1: Vec<f64>,
    pub s2: Vec<f64>,
}

/// Solve one quasi-static step s = b + K p, Coulomb's law, by `opts.method`: the active-set
/// Newton (`newton.rs`, falling back to the line Gauss-Seidel from its last iterate if it does
/// not converge) or the line Gauss-Seidel (`line_gauss_seidel.rs`); the iterations and products
/// of both are summed.
fn solve_step(
    tk: &TangKernel,
    conv: &mut Convolver,
    st: &Step,
    p: [&mut [f64]; 2],
    stick: &mut [bool],
    opts: &TangentialOptions,
    inverses: &mut newton::Cache,
) -> Result<Solved, ContactError> {
    let [p1, p2] = p;
    let (mut iterations, mut products) = (0, 0);
    // With f > f' the solution depends on the iteration path (a band of stick/slip splits
    // satisfies eq. 7): the line Gauss-Seidel, whose results the earlier figures are, decides.
    let single_bound = st.bound_static == st.bound_kinetic;
    if opts.method == TangentialMethod::Newton && single_bound {
        let r = newton::solve(tk, conv, st, [&mut *p1, &mut *p2], stick, opts.tolerance, inverses)?;
        if r.converged {
            return Ok(r);
        }
        iterations = r.iterations;
        products = r.products;
    }
    let r = gauss_seidel(tk, conv, st, [p1, p2], stick, opts)?;
    Ok(Solved { iterations: iterations + r.iterations, products: products + r.products, ..r })
}

/// The checks of the tangential problem's input besides `Friction::validate` and
/// `Rolling::validate`: the normal solution on grid `g`, finite creepages.
fn check_input(g: &Grid, normal: &NormalSolution, creepage: &Creepage) -> Result<(), ContactError> {
    if normal.grid != *g {
        return Err(ContactError::BadInput(
            "tangential problem: the normal solution is on a different grid".to_string(),
        ));
    }
    for (name, v) in [
        ("longitudinal", creepage.longitudinal),
        ("lateral", creepage.lateral),
        ("spin", creepage.spin),
    ] {
        if !v.is_finite() {
            return Err(ContactError::BadInput(format!("creepage.{name} = {v}: must be finite")));
        }
    }
    Ok(())
}

impl ContactSolver {
    /// Steady-state kernel A(x) - A(x + dx), built once per solver.
    fn ensure_steady_kernels(&mut self) {
        if self.steady.is_none() {
            let dx = self.grid.dx;
            let sh = self.shifted_kernels(dx).k.clone();
            let k = self.kernels.minus(&sh);
            self.steady = Some(KernelSet::new(k));
        }
    }

    /// Steady-state kernel of the three-point transport difference, built once per solver.
    fn ensure_three_point_kernels(&mut self) {
        if self.steady_three_point.is_none() {
            let dx = self.grid.dx;
            let a1 = self.shifted_kernels(dx).k.clone();
            let a2 = self.shifted_kernels(2.0 * dx).k.clone();
            let k = super::steady_slip::three_point_kernel(&self.kernels, &a1, &a2);
            self.steady_three_point = Some(KernelSet::new(k));
        }
    }

    /// The unshifted kernel A with spectra (transient rolling).
    fn ensure_plain_kernels(&mut self) {
        if self.plain.is_none() {
            self.plain = Some(KernelSet::new(self.kernels.clone()));
        }
    }

    /// Steady rolling (dq = dx, eq. 8 with u' = u(x + dx) of the same solution): one step with
    /// the steady-state kernel; `st.b1`, `st.b2` are the rigid slip W.
    fn roll_steady(
        &mut self,
        st: &Step,
        p: [&mut [f64]; 2],
        stick: &mut [bool],
        opts: &TangentialOptions,
    ) -> Result<Solved, ContactError> {
        let win = Window::of(st.grid, st.contact);
        let three = opts.spin_slip.three_point();
        if three {
            self.ensure_three_point_kernels();
        } else {
            self.ensure_steady_kernels();
        }
        let conv = window_convolver(&mut self.window_convs, win);
        let (set, inv) = if three {
            (&mut self.steady_three_point, &mut self.three_point_inverses)
        } else {
            (&mut self.steady, &mut self.steady_inverses)
        };
        let k = &set.as_mut().expect("built above").on(conv, win)?;
        solve_step(k, conv, st, p, stick, opts, inv)
    }

    /// Transient rolling from rest (zero traction, everything sticking): `steps` steps of
    /// `step_length`, each with b = W - u', u' = A(x + dq) p of the previous step (eq. 8);
    /// `st.b1`, `st.b2` are the rigid slip W. The result has the iterations and products
    /// summed over the steps and the last step's slip.
    fn roll_transient(
        &mut self,
        st: &Step,
        steps: usize,
        step_length: f64,
        p: [&mut [f64]; 2],
        stick: &mut [bool],
        opts: &TangentialOptions,
    ) -> Result<Solved, ContactError> {
        let [p1, p2] = p;
        let n = st.grid.len();
        let win = Window::of(st.grid, st.contact);
        self.shifted_kernels(step_length);
        self.ensure_plain_kernels();
        let conv = window_convolver(&mut self.window_convs, win);
        let shifted =
            &mut self.shifted.iter_mut().find(|(s, _)| *s == step_length).expect("cached above").1;
        let shifted = &shifted.on(conv, win)?;
        let plain = &self.plain.as_mut().expect("built above").on(conv, win)?;
        let (w1, w2) = (st.b1, st.b2);
        // From rest: zero traction, everything sticking.
        p1.iter_mut().for_each(|v| *v = 0.0);
        p2.iter_mut().for_each(|v| *v = 0.0);
        stick.copy_from_slice(st.contact);
        let (mut total, mut products) = (0, 0);
        let (mut s1, mut s2) = (vec![0.0; n], vec![0.0; n]);
        let (mut b1, mut b2) = (vec![0.0; n], vec![0.0; n]);
        let zero = vec![0.0; n];
        for _ in 0..steps {
            // b = W - u', u' = A(x + dq) p_prev (FFT).
            shifted.apply(conv, [&zero, &zero], [&*p1, &*p2], &mut b1, &mut b2);
            for e in 0..n {
                b1[e] = w1[e] - b1[e];
                b2[e] = w2[e] - b2[e];
            }
            let step = Step { b1: &b1, b2: &b2, ..*st };
            let (p, inv) = ([&mut *p1, &mut *p2], &mut self.plain_inverses);
            let r = solve_step(plain, conv, &step, p, stick, opts, inv)?;
            total += r.iterations;
            products += r.products + 1;
            s1 = r.s1;
            s2 = r.s2;
        }
        Ok(Solved { converged: true, iterations: total, products, s1, s2 })
    }

    /// Solve the tangential problem on the contact of `normal` for `creepage`, `friction` and
    /// `rolling`. `warm`: a previous solution on the same grid as the start (steady rolling).
    pub fn solve_tangential(
        &mut self,
        normal: &NormalSolution,
        creepage: &Creepage,
        friction: &Friction,
        rolling: &Rolling,
        warm: Option<&TangentialSolution>,
        opts: &TangentialOptions,
    ) -> Result<TangentialSolution, ContactError> {
        friction.validate()?;
        rolling.validate()?;
        let g = self.grid;
        check_input(&g, normal, creepage)?;
        let n = g.len();
        let contact: Vec<bool> = normal.pressure.iter().map(|p| *p > 0.0).collect();
        let bs: Vec<f64> =
            normal.pressure.iter().map(|p| friction.static_coefficient * p).collect();
        let bk: Vec<f64> = normal.pressure.iter().map(|p| friction.kinetic * p).collect();
        let (mut p1, mut p2) = (vec![0.0; n], vec![0.0; n]);
        let mut stick = contact.clone();
        if let Some(w) = warm {
            if w.grid == g {
                p1.copy_from_slice(&w.px);
                p2.copy_from_slice(&w.py);
                stick.copy_from_slice(&w.stick);
            }
        }
        let (steady, dq) = match rolling.mode {
            RollingMode::Steady if opts.spin_slip == SpinSlipPoint::ThreePointCutEdges => {
                return super::cut_edges::solve(
                    self, normal, creepage, friction, rolling, warm, opts,
                );
            }
            RollingMode::Steady => (true, g.dx),
            RollingMode::Transient { .. } if opts.spin_slip.steady_only() => {
                return Err(ContactError::BadInput(format!(
                    "tangential options: spin_slip = {:?} is a steady-rolling discretisation; \
                     transient rolling takes SixthStep, ElementCentre or HalfStep",
                    opts.spin_slip
                )));
            }
            RollingMode::Transient { step_length, .. } => (false, step_length),
        };
        // The step's data with the rigid slip W over dq (eq. 8) as the right-hand side.
        let (w1, w2) = rigid_slip(&g, creepage, dq, opts.spin_slip);
        let st = Step {
            grid: &g,
            contact: &contact,
            bound_static: &bs,
            bound_kinetic: &bk,
            b1: &w1,
            b2: &w2,
            steady,
        };
        let p = [&mut p1[..], &mut p2[..]];
        let (solved, steps) = match rolling.mode {
            RollingMode::Steady => (self.roll_steady(&st, p, &mut stick, opts)?, 1),
            RollingMode::Transient { steps, .. } => {
                (self.roll_transient(&st, steps, dq, p, &mut stick, opts)?, steps)
            }
        };
        Ok(TangentialSolution {
            grid: g,
            px: p1,
            py: p2,
            pressure: normal.pressure.clone(),
            sx: solved.s1,
            sy: solved.s2,
            stick,
            step_length: dq,
            speed: rolling.speed,
            creepage: *creepage,
            sweeps: solved.iterations,
            products: solved.products,
            steps,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn local_slip_solution_satisfies_coulomb() {
        // Reference: the element's own equations. With s = sr + D p, the slip solution must
        // have |p| = g and p = -g s / |s| (tolerance 1e-12 relative); the stick solution s = 0.
        let d = [2.0e-12, 2.6e-12];
        let g = 1.0e8;
        for &sr in &[[3.0e-4, 1.0e-4], [-2.0e-4, 5.0e-4], [1.0e-3, 0.0], [0.0, -7.0e-4]] {
            let (p1, p2, st) = local_solve(sr, d, g, g);
            assert!(!st);
            let s = [sr[0] + d[0] * p1, sr[1] + d[1] * p2];
            let ns = s[0].hypot(s[1]);
            assert!((p1.hypot(p2) - g).abs() < 1e-12 * g);
            assert!(
                (p1 + g * s[0] / ns).abs() < 1e-12 * g && (p2 + g * s[1] / ns).abs() < 1e-12 * g
            );
        }
        let (p1, p2, st) = local_solve([1.0e-5, -1.0e-5], d, g, g);
        assert!(st);
        assert!((1.0e-5 + d[0] * p1).abs() < 1e-18 && (-1.0e-5 + d[1] * p2).abs() < 1e-18);
    }
}
