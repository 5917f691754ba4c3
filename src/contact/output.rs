//! Results of a rolling-contact solution: forces, frictional work and power (eq. 10) and the
//! wear a wheel pass leaves on the rail (eqs. 9 and 12, Fig. 13).
//!
//! Wear per pass of a steady patch (derived here, the paper's Fig. 13): the patch moves over the
//! rail at speed V, so a rail particle at lateral position y_j passes under every element of row
//! j, spending dt = dx / V under each. The frictional power density of element (i, j) is
//! |p_t . S| / (dq / V) (eq. 10 divided by the step time dq / V, S the slip over the step, eq. 11),
//! so the frictional work per unit area the particle receives in one pass is
//!   f_w(y_j) = sum_i |p1 S1 + p2 S2|_(i,j) dx / dq,
//! and with eq. 9 (mass loss per area C_w f_w) the depth per pass (eq. 12) is
//!   w(y_j) = C_w f_w(y_j) / rho.
//! In steady rolling dq = dx and this is the column sum of eq. 12 over the row.

use super::tangential::TangentialSolution;
use serde::{Deserialize, Serialize};

/// Wear law constants (eq. 9): C_w in kg/J (1e-6 kg/J reproduces the paper's magnitudes, its
/// printed 1e-9 kg/(N m) being per N mm: docs/physics.md, section Wear coefficient unit) and
/// the rail density rho (kg/m^3).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WearLaw {
    pub coefficient: f64,
    pub density: f64,
}

impl Default for WearLaw {
    fn default() -> Self {
        WearLaw { coefficient: 1e-6, density: 7800.0 }
    }
}

impl WearLaw {
    pub fn validate(&self) -> Result<(), String> {
        if !(self.coefficient.is_finite() && self.coefficient >= 0.0) {
            return Err(format!(
                "wear.coefficient = {} kg/J: must be finite and >= 0",
                self.coefficient
            ));
        }
        if !(self.density.is_finite() && self.density > 0.0) {
            return Err(format!("wear.density = {} kg/m3: must be finite and > 0", self.density));
        }
        Ok(())
    }
}

/// Wear depth per wheel pass along lateral strips.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StripWear {
    /// Strip centres y_j (m).
    pub y: Vec<f64>,
    /// Depth per pass (m).
    pub depth: Vec<f64>,
}

impl TangentialSolution {
    /// Fx = A0 sum p1 (N), force on body 1.
    pub fn fx(&self) -> f64 {
        self.px.iter().sum::<f64>() * self.grid.element_area()
    }
    /// Fy = A0 sum p2 (N).
    pub fn fy(&self) -> f64 {
        self.py.iter().sum::<f64>() * self.grid.element_area()
    }
    /// Spin moment Mz = A0 sum (x p2 - y p1) (N m).
    pub fn mz(&self) -> f64 {
        let g = &self.grid;
        let mut m = 0.0;
        for j in 0..g.ny {
            for i in 0..g.nx {
                let e = j * g.nx + i;
                m += g.x(i) * self.py[e] - g.y(j) * self.px[e];
            }
        }
        m * g.element_area()
    }
    /// Frictional work density of the step per element, eq. 10: |p1 S1 + p2 S2| (J/m^2).
    pub fn work_density(&self) -> Vec<f64> {
        (0..self.px.len())
            .map(|e| (self.px[e] * self.sx[e] + self.py[e] * self.sy[e]).abs())
            .collect()
    }
    /// Slip velocity magnitude per element |S| V / dq (m/s).
    pub fn slip_speed(&self) -> Vec<f64> {
        let f = self.speed / self.step_length;
        (0..self.px.len()).map(|e| self.sx[e].hypot(self.sy[e]) * f).collect()
    }
    /// Frictional power density per element, eq. 10 over the step time dq / V (W/m^2).
    pub fn power_density(&self) -> Vec<f64> {
        let f = self.speed / self.step_length;
        self.work_density().into_iter().map(|w| w * f).collect()
    }
    /// Total frictional power (W).
    pub fn frictional_power(&self) -> f64 {
        self.power_density().iter().sum::<f64>() * self.grid.element_area()
    }
    /// Largest |p_t| (Pa).
    pub fn max_tangential_traction(&self) -> f64 {
        self.px.iter().zip(&self.py).map(|(a, b)| a.hypot(*b)).fold(0.0, f64::max)
    }
    /// Elements in contact.
    pub fn elements_in_contact(&self) -> usize {
        self.pressure.iter().filter(|p| **p > 0.0).count()
    }
    /// Stick area (m^2).
    pub fn stick_area(&self) -> f64 {
        self.stick.iter().filter(|s| **s).count() as f64 * self.grid.element_area()
    }
    /// Slip area (m^2): contact elements that slip.
    pub fn slip_area(&self) -> f64 {
        let n = self.elements_in_contact() - self.stick.iter().filter(|s| **s).count();
        n as f64 * self.grid.element_area()
    }
    /// Rail wear depth per wheel pass for each lateral strip (see the module doc).
    pub fn wear_per_pass(&self, law: &WearLaw) -> StripWear {
        let g = &self.grid;
        let wd = self.work_density();
        let factor = law.coefficient / law.density * g.dx / self.step_length;
        let y = (0..g.ny).map(|j| g.y(j)).collect();
        let depth =
            (0..g.ny).map(|j| wd[j * g.nx..(j + 1) * g.nx].iter().sum::<f64>() * factor).collect();
        StripWear { y, depth }
    }
}
