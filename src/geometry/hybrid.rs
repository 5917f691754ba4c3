//! The contact table where it is exact enough, the direct search at the wheelset's actual roll
//! where it is not: what the dynamics runs on.
//!
//! The table holds each pose's rigid touching roll and height; the dynamics adds the wheelset's
//! roll and bounce relative to them to first order through the contacts' lever arms. On the
//! tread that is exact to far below a Hertz approach. In hard two-point flange contact (sharp
//! curves) it is not: the rigid wheelset climbs the flange (its height changes by 12 mm per mm
//! of lateral displacement for S1002 on 60E1), and at the rigid climbed pose the flange root's
//! local minimum of the gap vanishes while the actual wheelset, pressed into both contacts,
//! still loads the root with tens of kN. Its contact disappeared with its load, and the
//! wheelset was thrown off the rail (random sharp-curve cases, R 115-308 m). At the actual
//! roll the root's minimum exists as long as the root is loaded
//! ([`WheelsetGeometryModel::search_at_roll`]), so near the flange the contacts come from the
//! direct search at that roll: the wheel near its flank is searched, in windows around the
//! table's contacts, and the other wheel's table contacts are moved to that roll to first order
//! ([`WheelsetGeometryModel::search_side_at_roll`]). Outside the table's range (yaw of very
//! sharp curves) both wheels are searched.
//!
//! Known limit: between the root and the flank (S1002 on 60E1 at y about -6.1 to -6.3 mm) the
//! profiles are nearly conformal: the gap changes by some 10 um over 5 mm, the contact angle
//! turns by about 2 rad per mm of lateral motion, and the approach's gradient has, besides the
//! normal, a term from that turning (up to 14 %). A patch spread over that arc is represented
//! by the gap's local minima only, each a Hertz contact; in high friction or cant deficiency
//! the load can swing between root and flank until the wheelset loses contact
//! (README, Robustness).

use super::search::WheelsetGeometryModel;
use super::{ContactGeometry, ContactTable, WheelsetGeometry, WheelsetPose, LEFT, RIGHT};
use std::sync::Arc;

/// Contact angle (rad) beyond which a contact lies on the flange root or the flange: treads
/// stay below about 0.1 rad with the rail cant (S1002 on 60E1: the root from 0.3, the flange
/// 1.22). What the dynamics' lost-contact error calls "at the flange".
pub const FLANGE_CONTACT_ANGLE: f64 = 0.3;

/// Contact angle (rad) beyond which a contact lies on the flange's flank: S1002's flank is
/// inclined 70 degrees (1.22 rad), its root reaches 0.65 rad in hard flange contact on 60E1.
/// Where the flank takes over from the root, the root's minimum of the rigid gap vanishes.
pub const FLANK_CONTACT_ANGLE: f64 = 0.8;

/// A flank contact open by less than this at a neighbouring table node (m) switches to the
/// direct search: several Hertz approaches (0.1 mm at 50 kN), so that the switch happens
/// before the flank takes load, and far below the table's 1 mm window of secondary contacts.
pub const SEARCH_WITHIN: f64 = 0.5e-3;

/// The contact table, with the direct search at the actual roll near the flange and outside
/// the table (see the module doc).
#[derive(Clone, Debug)]
pub struct TableWithSearch {
    pub table: Arc<ContactTable>,
    pub model: Arc<WheelsetGeometryModel>,
}

impl TableWithSearch {
    pub fn new(table: Arc<ContactTable>, model: Arc<WheelsetGeometryModel>) -> TableWithSearch {
        TableWithSearch { table, model }
    }

    /// Whether the pose needs the direct search: outside the table, or where a table node of
    /// the pose's cell has a contact on the flank within [`SEARCH_WITHIN`] of closing.
    pub fn searches(&self, pose: &WheelsetPose) -> bool {
        self.table.uncovered(pose).is_some() || self.flank_near(pose).iter().any(|&f| f)
    }

    /// Per wheel, whether a node of the pose's table cell has a contact on that wheel's flank
    /// within [`SEARCH_WITHIN`] of closing.
    fn flank_near(&self, pose: &WheelsetPose) -> [bool; 2] {
        self.table.flange_near(
            ContactTable::relative_lateral(pose),
            pose.yaw,
            FLANK_CONTACT_ANGLE,
            SEARCH_WITHIN,
        )
    }
}

impl ContactGeometry for TableWithSearch {
    /// The table's geometry at the rigid touching roll; outside the table the direct search's.
    fn evaluate(&self, pose: &WheelsetPose) -> WheelsetGeometry {
        if self.table.uncovered(pose).is_some() {
            self.model.evaluate(pose)
        } else {
            self.table.evaluate(pose)
        }
    }

    /// Outside the table, the direct search at `roll`. Where a wheel may touch its flank, that
    /// wheel's contacts from the search at `roll` around the table's contacts, the other
    /// wheel's from the table moved to `roll` to first order
    /// ([`WheelsetGeometryModel::search_side_at_roll`]). Elsewhere the table's geometry at the
    /// rigid touching roll. A pose the search cannot solve (a wheel off its rail) gives no
    /// contacts.
    fn evaluate_at_roll(&self, pose: &WheelsetPose, roll: f64) -> WheelsetGeometry {
        if self.table.uncovered(pose).is_some() {
            return self.model.search_at_roll(pose, roll).unwrap_or_default();
        }
        let tab = self.table.evaluate(pose);
        match self.flank_near(pose) {
            [false, false] => tab,
            // One wheel on its flank (hard flange contact): that wheel searched around the
            // table's contacts, the other (on its tread) moved from the table's pose.
            [true, false] => self
                .model
                .search_side_at_roll(pose, roll, LEFT, &tab.wheels[LEFT], &tab)
                .unwrap_or_default(),
            [false, true] => self
                .model
                .search_side_at_roll(pose, roll, RIGHT, &tab.wheels[RIGHT], &tab)
                .unwrap_or_default(),
            [true, true] => {
                self.model.search_at_roll_near(pose, roll, &tab.wheels).unwrap_or_default()
            }
        }
    }

    /// Poses beyond the direct search's own limits (+-50 mm, +-0.2 rad).
    fn uncovered(&self, pose: &WheelsetPose) -> Option<String> {
        WheelsetGeometryModel::check_pose(pose).err()
    }
}

#[cfg(test)]
#[path = "hybrid_tests.rs"]
mod tests;
