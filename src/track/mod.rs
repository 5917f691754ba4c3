//! The track: the route through the curve (`route`) and the flexible track under the vehicle
//! (the paper's section 2.2.2, Figs. 5-8: two rails as Euler beams by modal superposition,
//! discrete sleepers, ballast bodies with shear coupling, boundary conditions of eq. (3)).
//!
//! - [`params`]: [`TrackParams`], every value SI with its source, `validate()`.
//! - [`flexible`]: [`FlexibleTrack`], the modal track implementing [`TrackModel`]; build it
//!   with `FlexibleTrack::centred(params, 1.25)` (vehicle at the beam's middle) or
//!   `FlexibleTrack::new(params, wheel_positions)`; start a run from
//!   `track.static_deflection(&static_wheel_forces)`.
//! - [`rigid`]: [`RigidTrack`], the track without degrees of freedom (rails that never move).
//! - [`solve`]: the static deflection (conjugate gradients) and the vertical receptance
//!   (complex LU on the symmetric vertical subsystem); the Lanczos estimate of the fastest
//!   damping rate for the dynamics' step.
//! - [`newmark`]: the block solve of Newmark's average acceleration on the uniform sleeper
//!   grid (`solver.track_integrator` 1).
//! - `kernels` (private): the hot loops, the mode shapes at the sleepers folded where they
//!   alias on the uniform sleeper grid (DST-I) and the products as contiguous AVX kernels,
//!   bit-identical to their portable versions.
//!
//! Eq. (3) of the paper fixes "the ballast bodies next to the two ends": here these are two
//! virtual bodies beyond the first and the last of the 59 sleepers (at the hinged beam ends);
//! the first and last real ballast bodies are tied to them by the shear springs.
//!
//! This file holds the contract between the track and the vehicle dynamics that drives it.
//! Frames as in docs/physics.md: X forward, Y right, Z down; side 0 left, 1 right; wheelset
//! 0 leading, 1 trailing. The wheels sit at fixed positions along the track model (Fig. 8),
//! near the middle of the 36 m beams; the track moves with the vehicle.

pub mod flexible;
pub mod irregularity;
// AVX intrinsics behind a runtime CPU check (`is_x86_feature_detected!`).
#[allow(unsafe_code)]
mod kernels;
pub mod newmark;
pub mod params;
pub mod rigid;
pub mod route;
pub mod solve;

pub use flexible::{DofLayout, FlexibleTrack};
pub use params::{TrackError, TrackParams};
pub use rigid::RigidTrack;

use crate::geometry::RailOffset;

/// The force a wheel applies to its rail, in the track frame (SI).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WheelRailForce {
    /// Vertical force on the rail (N, +Z down: a wheel pressing on the rail is positive).
    pub vertical: f64,
    /// Lateral force on the rail (N, +Y right).
    pub lateral: f64,
    /// Lateral position of the contact point relative to the rail's centre line (m, +Y right):
    /// the lever arm `e` of the paper's Fig. 5 for the vertical force's torsion moment.
    pub contact_offset: f64,
    /// Any further moment about the rail's longitudinal axis applied directly at the contact
    /// (N m, right-handed about +X), e.g. the spin moment's share of eq. (2).
    pub roll_moment: f64,
}

/// Forces of all four wheels: `[wheelset][side]`.
pub type WheelForces = [[WheelRailForce; 2]; 2];

/// Motion of the rail under one wheel: its offset and the offset's time derivative.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RailMotion {
    pub offset: RailOffset,
    pub velocity: RailOffset,
}

/// A track model as a second-order system M a = F(q, v, wheel forces), integrated together with
/// the vehicle by the dynamics' explicit scheme. Implemented by the flexible track and by
/// [`RigidTrack`] (zero degrees of freedom).
pub trait TrackModel: Send + Sync {
    /// Number of second-order degrees of freedom (length of `q`, `v`, `acc`).
    fn dof(&self) -> usize;
    /// Longitudinal positions of the wheels along the track model (m from end A of the beams),
    /// `[wheelset][side]`; constant in time (the paper's Fig. 8).
    fn wheel_positions(&self) -> [[f64; 2]; 2];
    /// Accelerations for the given displacements, velocities and wheel forces.
    fn accelerations(&self, q: &[f64], v: &[f64], forces: &WheelForces, acc: &mut [f64]);
    /// Motion of each rail head under each wheel, `[wheelset][side]`.
    fn rail_under_wheels(&self, q: &[f64], v: &[f64]) -> [[RailMotion; 2]; 2];
    /// The highest natural circular frequency of the undamped track (rad/s), from which the
    /// dynamics derives its stable step (Zhai's method: omega dt <= about 1.8).
    fn max_circular_frequency(&self) -> f64;
    /// An upper bound of the track's fastest damping rate (1/s): the largest eigenvalue of
    /// M^-1/2 C M^-1/2, for the step's damping limit (Zhai's method with psi = phi = 1/2 needs
    /// c dt < 1 for a pure damper). Zero for a track without damping (the default).
    fn max_damping_rate(&self) -> f64 {
        0.0
    }
    /// Kinetic plus strain energy of the track (J) at (q, v), for the energy balance of the
    /// coupled system; zero for a rigid track (the default).
    fn mechanical_energy(&self, _q: &[f64], _v: &[f64]) -> f64 {
        0.0
    }
    /// Static displacements `q` (length `dof()`) under constant wheel forces, K q = F: to start
    /// a run with the track in equilibrium under the vehicle's static loads instead of
    /// undeflected. The default (a track without degrees of freedom) returns zeros.
    fn static_displacements(&self, _forces: &WheelForces) -> Result<Vec<f64>, String> {
        Ok(vec![0.0; self.dof()])
    }
    /// The generalized forces F_wheels - K q - C v (before the division by the mass) into
    /// `out` (`forces` None: no wheel loads): the right-hand side of the Newmark integrator.
    /// The default (a track without degrees of freedom) writes nothing.
    fn generalized_forces(
        &self,
        _q: &[f64],
        _v: &[f64],
        _forces: Option<&WheelForces>,
        _out: &mut [f64],
    ) {
    }
    /// The blocks of M, C and K for the Newmark integrator's block solve
    /// (`solver.track_integrator` 1). The default: not supported.
    fn newmark_blocks(&self) -> Result<newmark::TrackBlocks, String> {
        Err("this track model has no Newmark integrator (solver.track_integrator 1)".into())
    }
}

#[cfg(test)]
mod checks;
