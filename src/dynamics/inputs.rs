//! Loads and track offsets a coupling partner applies to the half vehicle while it runs (the
//! FMU's inputs): friction factors per rail, brake torques per wheelset, external loads on the
//! carbody and the irregularity offsets of the rails under each wheelset. They are part of the
//! plain state ([`super::SimState::inputs`]), held constant over a communication step.
//!
//! Where each enters the equations of motion (docs/physics.md, "Inputs"):
//! - `friction_factor[r]` multiplies the friction coefficient f of every contact on rail r
//!   (Shen-Hedrick-Elkins' saturation limit f N; the rolling-contact samples' Coulomb limit);
//! - `brake_torque[i]` acts on wheelset i's spin perturbation DOF, against the rolling: its
//!   steady state is carried by the longitudinal creep forces, sum of r_k F_x,k = -T;
//! - `carbody` force and moment act at the carbody's centre of gravity (track frame);
//! - `rail_offsets[i]` is the irregularity hook: what reaches the rails under wheelset i
//!   ([`super::Model::irregularity_offsets`] adds the generated irregularities to it).

use crate::track::irregularity::RailOffsets;
use serde::{Deserialize, Serialize};

/// External loads on the carbody at its centre of gravity, track frame: lateral force (N, +Y
/// right), vertical force (N, +Z down) and roll moment (N m, right-handed about +X).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CarbodyLoads {
    pub lateral: f64,
    pub vertical: f64,
    pub roll_moment: f64,
}

/// The dynamics' inputs (SI). The default is the design case: factors 1, no torque, no load,
/// no irregularity; with it the equations are the ones without inputs, bit for bit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExternalInputs {
    /// Factor on the friction coefficient per rail: 0 rail 1 (left, high), 1 rail 2 (right, low).
    pub friction_factor: [f64; 2],
    /// Brake torque on wheelset i = 0 (leading), 1 (trailing), N m, positive against rolling.
    pub brake_torque: [f64; 2],
    pub carbody: CarbodyLoads,
    /// Irregularity offsets of the rails under wheelset i from the inputs (m, track frame).
    pub rail_offsets: [RailOffsets; 2],
}

impl Default for ExternalInputs {
    fn default() -> Self {
        ExternalInputs {
            friction_factor: [1.0; 2],
            brake_torque: [0.0; 2],
            carbody: CarbodyLoads::default(),
            rail_offsets: [RailOffsets::default(); 2],
        }
    }
}

/// Accepted friction factor range: 0 (no friction: a dry rail sprayed with oil is about 0.2 of
/// dry) to 3 (the factor times the coefficient must stay at most 1, checked with the
/// coefficient in [`ExternalInputs::validate`]).
pub const FRICTION_FACTOR_MAX: f64 = 3.0;

impl ExternalInputs {
    /// The inputs a fraction `t` of the way from the design case (the default) to `self`:
    /// factors 1 + t (k - 1), torques, loads and offsets times t (the start's continuation).
    pub fn towards(&self, t: f64) -> ExternalInputs {
        let scale = |o: &RailOffsets| RailOffsets {
            lateral: o.lateral.map(|x| t * x),
            vertical: o.vertical.map(|x| t * x),
        };
        let c = &self.carbody;
        ExternalInputs {
            friction_factor: self.friction_factor.map(|k| 1.0 + t * (k - 1.0)),
            brake_torque: self.brake_torque.map(|x| t * x),
            carbody: CarbodyLoads {
                lateral: t * c.lateral,
                vertical: t * c.vertical,
                roll_moment: t * c.roll_moment,
            },
            rail_offsets: [scale(&self.rail_offsets[0]), scale(&self.rail_offsets[1])],
        }
    }

    /// Checks every value: finite, friction factors in [0, 3] with factor x `friction` <= 1,
    /// irregularity offsets within 50 mm (beyond, the contact geometry is left anyway).
    pub fn validate(&self, friction: f64) -> Result<(), String> {
        let finite = |name: &str, x: f64| {
            if x.is_finite() {
                Ok(())
            } else {
                Err(format!("input {name} = {x} is not finite"))
            }
        };
        for (r, k) in self.friction_factor.iter().enumerate() {
            finite(&format!("rail[{}].friction_factor", r + 1), *k)?;
            if !(0.0..=FRICTION_FACTOR_MAX).contains(k) || k * friction > 1.0 {
                return Err(format!(
                    "input rail[{}].friction_factor = {k} must be in [0, {FRICTION_FACTOR_MAX}] with factor x friction coefficient ({friction}) at most 1",
                    r + 1
                ));
            }
        }
        for (i, t) in self.brake_torque.iter().enumerate() {
            finite(&format!("wheelset[{}].brake_torque", i + 1), *t)?;
        }
        let c = &self.carbody;
        for (name, x) in [
            ("carbody.external_force_lateral", c.lateral),
            ("carbody.external_force_vertical", c.vertical),
            ("carbody.external_roll_moment", c.roll_moment),
        ] {
            finite(name, x)?;
        }
        for (i, o) in self.rail_offsets.iter().enumerate() {
            for x in o.lateral.iter().chain(&o.vertical) {
                finite(&format!("wheelset[{}].irregularity", i + 1), *x)?;
                if x.abs() > 0.05 {
                    return Err(format!(
                        "input wheelset[{}].irregularity: rail offset {x} m is beyond 50 mm",
                        i + 1
                    ));
                }
            }
        }
        Ok(())
    }
}
