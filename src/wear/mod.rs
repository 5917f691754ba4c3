//! The rail wear map and its feedback rules (the paper's Fig. 2 loop, section 2.4, eqs. 9-12).
//!
//! This module needs none of the other physics modules; the wear loop wires it to them:
//! - [`work`]: frictional work density on the contact grid -> wear depth per lateral strip
//!   (eqs. 9-12), for a transient step-by-step solution (work of one step of dx per element)
//!   or a steady rolling solution (frictional power density and speed V: W_j = sum_i P dx / V);
//!   and the wear w_3j the contact grid sees in its gap (eq. 5).
//! - [`map`]: [`RailWearMap`], the accumulated wear depth of each rail on a grid of route
//!   sections (along s, default 0.5 m) times lateral cells across the head (default 0.2 mm over
//!   -40 .. +40 mm); conservative updates, immediate or staged per simulated pass and committed
//!   with `wear.scale`; the step guard; lookups for the Hertz spring's U_wk (eq. 1, linear in s
//!   and y) and the gap's w_3j (eq. 5, per section, linear in y); figures (worn area = wear
//!   volume per metre, maximum depth, total volume, wheel passes, depth across the head).
//! - [`remap`]: the conservative remapping of contact strips onto the map's lateral cells, with
//!   the box smoothing (default width 0.8 mm, the contact element) that preserves the area.
//! - [`profile`]: the worn rail profile (points moved into the rail along the profile normal).
//!
//! Typical use in the coupled run's wear loop, per simulated pass: for each contact sample (every
//! 0.1 m) and wheel, `strip_work_from_power` -> `strip_depths` -> `map.stage(rail, s, &strips,
//! 0.1)`; at the end of the pass `map.commit_pass(scale)`; on `StepTooLarge { sub_steps }`
//! commit at `scale / sub_steps` and run the next passes at that scale. Between passes the
//! geometry takes `map.worn_rail_profile(rail, s, &points)`, the contact solver
//! `map.wear_on_contact_grid(rail, s, &grid)`, and the Hertz spring
//! `map.depth_at_smooth_s(rail, s, contact.rail_y)`.
//!
//! Units are SI throughout (m, kg, J). Rails: 0 left (the high rail of the right-hand curve),
//! 1 right (low rail), as in docs/physics.md. The lateral coordinate is the rail profile's
//! own y (`geometry::ContactPoint::rail_y`); the worn area is the integral of depth over y,
//! which is the removed cross-section where the head is level and cos(slope) times it on an
//! inclined part (2e-3 smaller at a slope of 1:16).

pub mod map;
pub mod profile;
pub mod remap;
pub mod work;

pub use map::{DepositReport, PassReport, RailWearMap, SectionFigures, WearMapParams};
pub use profile::worn_profile;
pub use remap::StripDepths;
pub use work::{ContactGridSpec, WearMaterial};

use std::fmt;

/// Number of rails in the map.
pub const RAILS: usize = 2;

/// What went wrong in the wear module. Every variant names the offending quantity, its value and
/// what would have been accepted.
#[derive(Clone, Debug, PartialEq)]
pub enum WearError {
    /// A parameter or input value outside its accepted range (or not finite).
    InvalidInput {
        /// Which input: parameter name, argument name, or `array[index]`.
        what: String,
        /// The offending value (NaN where it was NaN; a length for length mismatches).
        value: f64,
        /// The accepted range, in words.
        accepted: String,
    },
    /// The step guard: one update would add more than `max_step_depth` somewhere. Nothing was
    /// changed; split the update into `sub_steps` updates (e.g. divide `wear.scale` by it and
    /// re-solve the contact between them) so that each one stays within the limit.
    StepTooLarge {
        rail: usize,
        section: usize,
        /// Lateral position (m) of the largest increment.
        y: f64,
        /// Largest depth increment the update would add (m).
        increment: f64,
        /// The limit `max_step_depth` (m).
        limit: f64,
        /// Number of equal sub-steps that keeps every one within the limit.
        sub_steps: usize,
    },
    /// The worn profile would fold over itself (its arc length would not be monotone).
    ProfileFold {
        /// Index of the first point of the segment that reverses.
        index: usize,
        /// Lateral coordinate (m) of that point on the unworn profile.
        y: f64,
        /// Depth (m) at that point.
        depth: f64,
    },
}

impl fmt::Display for WearError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WearError::InvalidInput { what, value, accepted } => {
                write!(f, "wear: invalid {what} = {}; accepted: {accepted}", Num(*value))
            }
            WearError::StepTooLarge { rail, section, y, increment, limit, sub_steps } => write!(
                f,
                "wear: one update would add {increment:e} m of depth on rail {rail}, section \
                 {section}, at y = {y:e} m, above max_step_depth = {limit:e} m; split it into \
                 {sub_steps} sub-steps (or reduce wear.scale by that factor)"
            ),
            WearError::ProfileFold { index, y, depth } => write!(
                f,
                "wear: the worn rail profile folds over itself at point {index} (y = {y:e} m, \
                 depth {depth:e} m): the wear depth exceeds the local radius of curvature of \
                 the profile; reduce the update or smooth the wear"
            ),
        }
    }
}

impl std::error::Error for WearError {}

/// A number printed plainly in [1e-3, 1e6) and in exponent form otherwise.
struct Num(f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || (1e-3..1e6).contains(&a) || !a.is_finite() {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

/// An `InvalidInput` error.
pub(crate) fn invalid(what: impl Into<String>, value: f64, accepted: &str) -> WearError {
    WearError::InvalidInput { what: what.into(), value, accepted: accepted.to_string() }
}

/// Checks that `value` is finite and strictly positive; `what` (e.g. `format_args!`) is only
/// formatted on error, so the checks cost nothing in hot loops.
pub(crate) fn check_positive(what: impl fmt::Display, value: f64) -> Result<f64, WearError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(invalid(what.to_string(), value, "a finite number > 0"))
    }
}

/// Checks that `value` is finite and not negative.
pub(crate) fn check_non_negative(what: impl fmt::Display, value: f64) -> Result<f64, WearError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(invalid(what.to_string(), value, "a finite number >= 0"))
    }
}

/// Checks that `value` is finite.
pub(crate) fn check_finite(what: impl fmt::Display, value: f64) -> Result<f64, WearError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(invalid(what.to_string(), value, "a finite number"))
    }
}

/// Checks the rail index.
pub(crate) fn check_rail(rail: usize) -> Result<usize, WearError> {
    if rail < RAILS {
        Ok(rail)
    } else {
        Err(invalid("rail", rail as f64, "0 (left, high) or 1 (right, low)"))
    }
}
