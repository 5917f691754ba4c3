//! Wheelset-track contact geometry (the paper's section 2.2.5, Figs. 10-12).
//!
//! This file holds the contract between the geometry and its users (the dynamics, the rolling
//! contact coupling and the wear loop): the pose of a wheelset on its rails and what the contact
//! search returns for it. Frames and numbering follow the paper (docs/physics.md, section
//! Frames and numbering): X forward, Y to the right, Z down; side index 0 is the left
//! rail/wheel, 1 the right.
//! All quantities in SI units (m, rad, 1/m).
//!
//! Submodules (added by the geometry branch; the contract types below are unchanged):
//! - [`placement`]: track and wheelset placement (gauge at 14 mm, cant 1:N, back-to-back,
//!   nominal radius) and the rails' frames with their offsets;
//! - [`search`]: [`WheelsetGeometryModel`], the direct contact search (roll and height balance,
//!   yaw, second contact), the gap grid h(x1, x2) of Fig. 12 with the rail wear depth, worn rails;
//! - [`table`]: [`ContactTable`], precomputed and interpolated for the dynamics' hot loop;
//! - [`hybrid`]: [`TableWithSearch`], the table with the direct search at the actual roll near
//!   the flange, what the dynamics runs on;
//! - [`conicity`]: equivalent conicity after EN 15302 (Annex B integration, Annex C regression).
//!
//! Build the model and the table:
//! ```
//! use railwear::geometry::{ContactGeometry, ContactTable, TrackPlacement, WheelsetGeometryModel, WheelsetPose};
//! use railwear::profile::standard::{rail_60e1, s1002};
//! let model = WheelsetGeometryModel::new(s1002(), rail_60e1(), TrackPlacement::default().with_cant_ratio(40.0)).unwrap();
//! let table = ContactTable::build(&model, (-10e-3, 10e-3), 201, &[0.0]).unwrap();
//! let g = table.evaluate(&WheelsetPose { lateral: 2e-3, ..Default::default() });
//! assert_eq!(g.wheels[1].count >= 1, true);
//! ```

pub mod conicity;
#[cfg(test)]
mod flange_tests;
pub mod hybrid;
pub mod placement;
pub mod search;
#[cfg(test)]
mod stepped_profile_tests;
pub mod table;
#[cfg(test)]
mod tests;

pub use hybrid::TableWithSearch;
pub use placement::TrackPlacement;
pub use search::{GapGrid, GridSpec, SearchSettings, Solution, WheelsetGeometryModel};
pub use table::ContactTable;

/// Side index of the left wheel and rail.
pub const LEFT: usize = 0;
/// Side index of the right wheel and rail.
pub const RIGHT: usize = 1;

/// Rigid-body offset of one rail head from its nominal (track-fixed, canted) position,
/// as the flexible track moves it. Zero for a rigid track.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RailOffset {
    /// Lateral displacement of the rail (m, +Y to the right).
    pub lateral: f64,
    /// Vertical displacement of the rail (m, +Z down).
    pub vertical: f64,
    /// Roll of the rail about the track's X axis (rad, right-handed about +X).
    pub roll: f64,
}

/// What the contact search needs to know of a wheelset's position relative to the track.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WheelsetPose {
    /// Lateral displacement of the wheelset centre from the track centre line (m, +Y right).
    pub lateral: f64,
    /// Yaw angle of the wheelset relative to the track (rad, right-handed about +Z).
    pub yaw: f64,
    /// Offsets of the left and right rails.
    pub rails: [RailOffset; 2],
}

/// One contact point between a wheel and its rail, as found by the contact search.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ContactPoint {
    /// Lateral coordinate of the contact point on the wheel profile, in the wheel profile's own
    /// frame (m): where on the tread or flange the wheel touches.
    pub wheel_y: f64,
    /// Lateral coordinate of the contact point on the rail profile, in the rail profile's own
    /// frame (m): where on the rail head the wheel touches (what the wear map is indexed by).
    pub rail_y: f64,
    /// Contact angle delta_k (rad): the angle between the contact plane and the wheelset axle's
    /// plane, positive when the normal leans so that the rail pushes the wheel towards the
    /// track centre (flange side). Eq. (2) of the paper uses it.
    pub contact_angle: f64,
    /// Rolling radius of the wheel at the contact point (m).
    pub rolling_radius: f64,
    /// Principal relative curvatures of the gap at the contact point (1/m): `a` along the
    /// rolling direction, `b` across it, such that h(x, y) ~ a x^2 + b y^2 near the contact
    /// (Hertz's A and B). For a Hertz ellipse and Kalker's coefficients.
    pub curvature_a: f64,
    /// See `curvature_a`.
    pub curvature_b: f64,
    /// Undeformed normal separation at this point (m): 0 for the primary (closest) contact on
    /// the wheel, positive for a secondary one that is not yet closed.
    pub separation: f64,
}

impl ContactPoint {
    /// Position (Y, Z) of the contact point relative to the wheelset centre in the track frame
    /// (m): R(roll) (m (d + wheel_y), r) with m = -1 left, +1 right, d the distance of the tread
    /// datums from the wheelset centre (`wheel_y` is outward from the datum), r the rolling
    /// radius and `roll` the wheelset's roll. The lever arm of the dynamics' normal approach
    /// and of the table's two-point contact.
    pub fn arm(&self, side: usize, datum_distance: f64, roll: f64) -> (f64, f64) {
        let y = placement::side_sign(side) * (datum_distance + self.wheel_y);
        let (s, c) = roll.sin_cos();
        (y * c - self.rolling_radius * s, y * s + self.rolling_radius * c)
    }
}

/// At most three contact points per wheel: tread and flange root or flank, and a second tread
/// contact (S1002 on 60E1 at cant 1:20 or on upright rails touches the tread at two points
/// 20 mm apart; beside the root they are three contacts, and with two slots the pair kept
/// changed from one step to the next with the load of the one dropped).
pub const MAX_CONTACTS: usize = 3;

/// The contacts of one wheel: `points[..count]` are valid, the primary (smallest separation)
/// first. Fixed size so that the dynamics' hot loop never allocates.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WheelContacts {
    pub count: usize,
    pub points: [ContactPoint; MAX_CONTACTS],
}

impl WheelContacts {
    /// The valid contact points.
    pub fn valid(&self) -> &[ContactPoint] {
        &self.points[..self.count.min(MAX_CONTACTS)]
    }

    /// The contacts of `list` sorted by separation (primary first), the closest
    /// [`MAX_CONTACTS`] kept.
    pub fn closest_of(list: &mut [ContactPoint]) -> WheelContacts {
        list.sort_by(|p, q| p.separation.total_cmp(&q.separation));
        let count = list.len().min(MAX_CONTACTS);
        let mut w = WheelContacts { count, ..Default::default() };
        w.points[..count].copy_from_slice(&list[..count]);
        w
    }

    /// This wheel's contacts (of side `side`, tread datums at `datum_half` from the wheelset
    /// centre) found at the rigid pose `from` (height, roll), re-expressed at the pose `to`:
    /// each contact's separation grows by the normal displacement of its wheel point between
    /// the poses, with the lever arm (Y, Z) = R(roll) (m (s_c / 2 + wheel_y), r) about the
    /// wheelset centre that the dynamics' approach uses (vertical (h_from - h_to) + Y
    /// (phi_from - phi_to), lateral Z (phi_to - phi_from), projected on the normal
    /// (m sin delta, cos delta)). The dynamics' first-order step, so equal poses change
    /// nothing. Not re-sorted; a separation may turn negative (closer than the pose `to`).
    pub fn moved(
        &self,
        side: usize,
        datum_half: f64,
        from: (f64, f64),
        to: (f64, f64),
    ) -> WheelContacts {
        let m = placement::side_sign(side);
        let (dh, droll) = (from.0 - to.0, from.1 - to.1);
        let mut out = *self;
        for p in out.points[..self.valid().len()].iter_mut() {
            let (ay, az) = p.arm(side, datum_half, to.1);
            let (sd, cd) = p.contact_angle.sin_cos();
            p.separation += (dh + ay * droll) * cd - m * sd * az * droll;
        }
        out
    }
}

/// The result of the contact search for one wheelset pose: the rigid wheelset's roll and height
/// at which both wheels touch (the minimum distances on both sides are equal), and the contacts.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WheelsetGeometry {
    /// Roll angle of the wheelset relative to the track (rad, right-handed about +X).
    pub roll: f64,
    /// Height of the wheelset centre relative to its position at zero displacement on
    /// undisplaced rails (m, +Z down: positive means the wheelset dropped).
    pub height: f64,
    /// Contacts of the left and right wheels.
    pub wheels: [WheelContacts; 2],
}

/// Anything that gives the contact geometry of a wheelset pose: the direct search, a
/// precomputed table, or an analytic stand-in in tests.
pub trait ContactGeometry: Send + Sync {
    /// Evaluate the contact geometry for one pose.
    fn evaluate(&self, pose: &WheelsetPose) -> WheelsetGeometry;

    /// The contact geometry for the pose with the wheelset at roll `roll` (rad, track frame):
    /// its `roll` is either the rigid touching roll of [`Self::evaluate`] (the default; the
    /// dynamics then adds the roll difference to first order through each contact's lever arm)
    /// or `roll` itself, with the contacts at that roll (a geometry that searches at the
    /// actual roll, where the first-order step misses a contact: hard flange contact).
    fn evaluate_at_roll(&self, pose: &WheelsetPose, _roll: f64) -> WheelsetGeometry {
        self.evaluate(pose)
    }

    /// Why `pose` lies outside the poses this geometry covers (a table's lateral and yaw
    /// range), or None where it is covered. A geometry valid everywhere (the direct search,
    /// analytic stand-ins) covers every pose.
    fn uncovered(&self, _pose: &WheelsetPose) -> Option<String> {
        None
    }
}
