//! Kalker's non-Hertzian rolling contact with frictional work (the paper's sections 2.3-2.4,
//! eqs. 4-12), for quasi-identical bodies on a uniform grid of rectangular elements.
//!
//! - [`influence`]: half-space influence coefficients as convolution kernels.
//! - [`fft`]: FFT convolution of grid fields with a kernel: real fields (the normal problem)
//!   by half-size transforms, two-component fields (tangential) as one complex field, both
//!   also on a window of larger fields. The products act on the contact's bounding box
//!   (tangential) or the pressure's support grown by two elements (normal iteration, checked
//!   over the whole grid at convergence), zero-padded to twice the window, not the grid.
//! - [`hertz`]: the analytic Hertz solution (the reference of the tests, and grid sizing).
//! - `window.rs`: the contact window of the products, kernels with the spectra of their
//!   window sizes, the convolver cache.
//! - [`normal`]: the normal problem (eqs. 4-6 with eq. 5's wear term), Polonsky-Keer CG.
//! - [`steady_slip`]: the rigid slip of a rolling step, its spin term at x + dq/6 (CONTACT's).
//! - `cut_edges`: a study option of steady rolling, each row's end elements cut at the
//!   pressure's edge (`SpinSlipPoint::ThreePointCutEdges`; dense, for the paper's grid);
//!   `cut_edges_normal`: the normal problem on the same cut cells (a study path of it).
//! - [`tangential`]: steady and transient rolling (eqs. 6-8): by default the active-set Newton
//!   method of `newton.rs` (GMRES with FFT products in `newton/gmres.rs`, line-Jacobi
//!   preconditioner in `newton/line_blocks.rs`); the line Gauss-Seidel with the friction disc
//!   projection (`line_gauss_seidel.rs`) as option, fallback and for f > f'. Their small dense
//!   factorisations are in `linalg.rs`.
//! - [`output`]: forces, slip (eq. 11), frictional work and power (eq. 10), wear (eq. 12).
//!
//! Conventions (Kalker 1990): x is the rolling direction, the contact patch travels in +x over
//! both bodies, so the leading edge is at +x; tractions p1, p2, p3 act on body 1 (the wheel);
//! p3 >= 0 is compressive; a positive longitudinal creepage gives a negative Fx. Grid fields are
//! stored as `f[j * nx + i]`, x fastest, element centres x_i = (i + 0.5 - nx/2) dx, likewise y.
//!
//! Usage: build one [`ContactSolver`] per grid and material (it holds the kernels and FFT plans),
//! then call [`ContactSolver::solve_normal`] and [`ContactSolver::solve_tangential`] for each
//! contact sample, passing the previous solutions as warm starts. The solver holds FFT plans and
//! is not serialisable; the solutions are plain serde structs (rebuild the solver on restore).
//!
//! Accuracy (tests in `tests.rs`, `spin_tests.rs`): Hertz p0 and approach within 0.01 %,
//! semi-axes 0.07 % and the element-count area 1.2 % on 61 x 61; Kalker's C11, C22, C23
//! (nu = 0.25, a/b = 1) within 1.5 %, 1.8 %, 1.6 % on 41 x 41 (C23 0.7 % with the spin term at
//! the element centre; the adopted x + dq/6 of `steady_slip.rs` is a first-order term in the
//! all-stick limit and the better choice once spin makes the contact slip, see
//! docs/physics/spin-discretisation.md); Carter's law on the centre line of a b/a = 27 ellipse
//! within 0.5 %. The discrete transport derivative of steady rolling dissipates: the frictional
//! power is below the rigid-slip power -(Fx xi + Fy eta + Mz phi) V by 18.1 % on 21 x 21 and
//! 9.9 % on 41 x 41 for a partial-slip case (first order in dx).
//!
//! Speed: the measured solve times, where the time goes and what was tried are in
//! docs/performance.md, section Rolling contact.

mod cut_edges;
mod cut_edges_normal;
pub mod fft;
pub mod hertz;
pub mod influence;
mod linalg;
mod line_gauss_seidel;
mod newton;
pub mod normal;
pub mod output;
pub mod steady_slip;
pub mod tangential;
mod window;

pub use hertz::Hertz;
pub use influence::Material;
pub use normal::{NormalOptions, NormalSolution};
pub use steady_slip::SpinSlipPoint;
pub use tangential::{
    Creepage, Friction, Rolling, RollingMode, TangentialMethod, TangentialOptions,
    TangentialSolution,
};

use serde::{Deserialize, Serialize};

/// Why a contact solve failed. The message (Display) names the value or the iteration.
#[derive(Clone, Debug, PartialEq)]
pub enum ContactError {
    /// A parameter or input field outside its accepted range, or of the wrong size.
    BadInput(String),
    /// An iteration did not converge or broke down (CG breakdown, empty contact set).
    NotConverged(String),
    /// A singular matrix or a non-positive self-influence in the tangential solvers.
    Singular(String),
    /// The converged contact patch carries pressure on element (`i`, `j`) of the grid's edge:
    /// the grid is too small for it (`edge` says in which direction to widen it).
    PatchOffGrid { i: usize, j: usize, edge: GridEdge },
}

/// The edges of a contact grid a patch can reach.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GridEdge {
    /// The first or last column (i = 0 or nx - 1): the patch is too long in x.
    Rolling,
    /// The first or last row only (j = 0 or ny - 1): the patch is too wide in y.
    Lateral,
}

impl std::fmt::Display for ContactError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ContactError::BadInput(m)
            | ContactError::NotConverged(m)
            | ContactError::Singular(m) => {
                write!(f, "{m}")
            }
            ContactError::PatchOffGrid { i, j, .. } => write!(
                f,
                "contact patch does not fit the grid: element (i = {i}, j = {j}) on the grid's \
                 edge carries pressure; enlarge the grid (grid.scale or gap.dx/dy)"
            ),
        }
    }
}

impl std::error::Error for ContactError {}

impl From<ContactError> for String {
    fn from(e: ContactError) -> Self {
        e.to_string()
    }
}

/// A uniform grid of nx x ny rectangular elements dx x dy centred on the origin.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Grid {
    pub nx: usize,
    pub ny: usize,
    /// Element size in the rolling direction (m).
    pub dx: f64,
    /// Element size across (m).
    pub dy: f64,
}

impl Grid {
    /// Check sizes: at least 2 x 2 elements, at most 1000 per side, dx, dy finite and > 0.
    pub fn validate(&self) -> Result<(), ContactError> {
        for (name, n) in [("nx", self.nx), ("ny", self.ny)] {
            if !(2..=1000).contains(&n) {
                let m = format!("grid.{name} = {n}: accepted range is 2..=1000");
                return Err(ContactError::BadInput(m));
            }
        }
        for (name, d) in [("dx", self.dx), ("dy", self.dy)] {
            if !(d.is_finite() && d > 0.0) {
                let m = format!("grid {name} = {d} m: must be finite and > 0");
                return Err(ContactError::BadInput(m));
            }
        }
        Ok(())
    }
    /// Number of elements.
    pub fn len(&self) -> usize {
        self.nx * self.ny
    }
    /// Always false for a validated grid.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Element area A0 = dx dy (eq. 6).
    pub fn element_area(&self) -> f64 {
        self.dx * self.dy
    }
    /// Centre of column i.
    pub fn x(&self, i: usize) -> f64 {
        (i as f64 + 0.5 - self.nx as f64 / 2.0) * self.dx
    }
    /// Centre of row j.
    pub fn y(&self, j: usize) -> f64 {
        (j as f64 + 0.5 - self.ny as f64 / 2.0) * self.dy
    }
    /// The quadratic gap a1 x^2 + b1 y^2 sampled at the element centres.
    pub fn quadratic_gap(&self, a1: f64, b1: f64) -> Vec<f64> {
        let mut h = Vec::with_capacity(self.len());
        for j in 0..self.ny {
            for i in 0..self.nx {
                h.push(a1 * self.x(i).powi(2) + b1 * self.y(j).powi(2));
            }
        }
        h
    }
}

/// Kernels and FFT plans for one grid and material, reused across solves.
#[derive(Debug)]
pub struct ContactSolver {
    grid: Grid,
    material: Material,
    /// Unshifted kernels A (normal and tangential).
    kernels: influence::Kernels,
    conv: fft::Convolver,
    normal_spectrum: fft::Spectrum,
    /// Kernels shifted by one step length in x, cached by step length (m).
    shifted: Vec<(f64, window::KernelSet)>,
    /// The steady-state kernel A(x) - A(x + dx), once built.
    steady: Option<window::KernelSet>,
    /// The three-point steady-state kernel (`steady_slip::three_point_kernel`), once built.
    steady_three_point: Option<window::KernelSet>,
    /// The unshifted tangential kernel with spectra, once built.
    plain: Option<window::KernelSet>,
    /// Convolvers of the contact windows of the products, by window size.
    window_convs: Vec<((usize, usize), fft::Convolver)>,
    /// Spectra of the normal kernel for the windows of the normal iteration, by window size.
    normal_spectra: Vec<((usize, usize), fft::Spectrum)>,
    /// Inverses of the Newton preconditioner's stick line blocks, for the steady and the
    /// unshifted (transient) kernel, by stick pattern.
    steady_inverses: newton::Cache,
    three_point_inverses: newton::Cache,
    plain_inverses: newton::Cache,
}

impl ContactSolver {
    /// Build the influence kernels of `grid` for `material`.
    pub fn new(grid: Grid, material: Material) -> Result<Self, ContactError> {
        grid.validate()?;
        material.validate()?;
        let kernels = influence::Kernels::new(grid.nx, grid.ny, grid.dx, grid.dy, 0.0, &material);
        let mut conv = fft::Convolver::new(grid.nx, grid.ny);
        let normal_spectrum = conv.spectrum(&kernels.a33);
        Ok(ContactSolver {
            grid,
            material,
            kernels,
            conv,
            normal_spectrum,
            shifted: Vec::new(),
            steady: None,
            steady_three_point: None,
            plain: None,
            window_convs: Vec::new(),
            normal_spectra: Vec::new(),
            steady_inverses: newton::Cache::default(),
            three_point_inverses: newton::Cache::default(),
            plain_inverses: newton::Cache::default(),
        })
    }

    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    pub fn material(&self) -> &Material {
        &self.material
    }

    /// Kernels of the field point shifted by `step` in x (the previous position of a particle).
    fn shifted_kernels(&mut self, step: f64) -> &window::KernelSet {
        let pos = self.shifted.iter().position(|(s, _)| *s == step);
        let idx = match pos {
            Some(k) => k,
            None => {
                let g = self.grid;
                let k = influence::Kernels::new(g.nx, g.ny, g.dx, g.dy, step, &self.material);
                let k = window::KernelSet::new(k);
                if self.shifted.len() >= 4 {
                    self.shifted.remove(0);
                }
                self.shifted.push((step, k));
                self.shifted.len() - 1
            }
        };
        &self.shifted[idx].1
    }
}

#[cfg(test)]
mod cut_edges_normal_study;
#[cfg(test)]
mod cut_edges_study;
#[cfg(test)]
mod cut_edges_tests;
#[cfg(test)]
mod spin_tests;
#[cfg(test)]
mod tests;
