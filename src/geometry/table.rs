//! Precomputed contact tables: the direct search on a grid of lateral displacements (and yaw
//! angles where they matter), interpolated for the dynamics' hot loop.
//!
//! Interpolation: linear in y and in psi. Roll and height are continuous functions of the pose
//! (kinked at two-point contact) and are always interpolated. The contact points are smooth
//! only between jumps of the contact point (tread to flange, or across a tread ridge): a wheel's
//! contacts at two neighbouring nodes are paired by their wheel position (within
//! [`ContactTable::JUMP`]) and each pair is interpolated, separation included, so a change of
//! the primary contact between two contacts both nodes hold (tread and flange) is smooth; an
//! unpaired primary contact (a jump of the contact point) comes from the nearer node, so such a
//! jump is located to within half a table step; an unpaired secondary contact fades out towards
//! the node that lacks it (`ContactTable::FADE_GAP`). Next to a jump interval the other branch's
//! contacts are carried over too, fading out over the interval, so that a contact the
//! carry-over closed does not vanish at the jump's end node.
//!
//! Rail offsets: the table is built for undisplaced rails. It accounts for a common lateral and
//! vertical rail displacement (a rigid track shift: the wheelset's y relative to the rails, and
//! the height) and, to first order, for a vertical difference between the rails (a track roll
//! added to the wheelset roll). Gauge changes and rail roll are ignored by the table: use the
//! direct search when they matter.

use super::search::{GeometryError, WheelsetGeometryModel};
use super::{ContactGeometry, WheelContacts, WheelsetGeometry, WheelsetPose, LEFT, RIGHT};
use serde::{Deserialize, Serialize};

/// A contact geometry table over lateral displacement y (uniform) and yaw psi (sorted list).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ContactTable {
    y0: f64,
    dy: f64,
    ny: usize,
    psi: Vec<f64>,
    /// Results, `nodes[ip * ny + iy]`.
    nodes: Vec<WheelsetGeometry>,
    /// Lateral distance between the two rails' reference points (m), for the track roll.
    rail_spacing: f64,
    /// Distance of each wheel's tread datum from the wheelset centre (m): back-to-back / 2 +
    /// flange back to datum, the origin of `wheel_y` (for the contacts' lever arms).
    datum_half: f64,
}

impl ContactTable {
    /// Contacts whose wheel positions differ by more than this (m) between two nodes are
    /// different contacts (a jump lies between the nodes).
    pub const JUMP: f64 = 2.0e-3;

    /// Separation (m) that a secondary contact missing at one node of an interval fades to
    /// there (`unpaired`), and that a contact carried over from beyond a neighbouring jump fades
    /// to at the far end of its interval (`carry_from_neighbouring_jumps`): far beyond any Hertz
    /// approach (0.1 to 0.3 mm), so that such a contact comes and goes without load.
    pub const FADE_GAP: f64 = 1.0e-3;

    /// Build the table: `n` lateral displacements uniformly over `y_range` (m) for each yaw in
    /// `psi` (rad; one value, e.g. `[0.0]`, for a table over y only).
    pub fn build(
        model: &WheelsetGeometryModel,
        y_range: (f64, f64),
        n: usize,
        psi: &[f64],
    ) -> Result<ContactTable, GeometryError> {
        let (a, b) = y_range;
        if !(a.is_finite() && b.is_finite() && b > a) {
            return Err(format!(
                "contact table: y range ({a}, {b}) m must be finite and increasing"
            ));
        }
        if !(2..=100_000).contains(&n) {
            return Err(format!("contact table: n = {n} lateral positions, accepted 2 to 100000"));
        }
        if psi.is_empty()
            || psi.windows(2).any(|w| w[1] <= w[0])
            || psi.iter().any(|p| !p.is_finite())
        {
            return Err(
                "contact table: yaw values must be finite, strictly increasing and at least one"
                    .into(),
            );
        }
        let dy = (b - a) / (n - 1) as f64;
        let mut nodes = Vec::with_capacity(n * psi.len());
        for &p in psi {
            for i in 0..n {
                let pose =
                    WheelsetPose { lateral: a + dy * i as f64, yaw: p, ..Default::default() };
                // Each node's roll iteration starts from the previous node's roll.
                let roll = if i > 0 {
                    nodes.last().map(|g: &WheelsetGeometry| g.roll).unwrap_or(0.0)
                } else {
                    0.0
                };
                nodes.push(model.search_from(&pose, roll).map_err(|e| {
                    format!("contact table node y = {} m, psi = {p} rad: {e}", pose.lateral)
                })?);
            }
        }
        let rail_spacing = model.rail_nominal(LEFT).u0 + model.rail_nominal(RIGHT).u0;
        let datum_half = 0.5 * model.placement.back_to_back + model.placement.flange_back_to_datum;
        Ok(ContactTable { y0: a, dy, ny: n, psi: psi.to_vec(), nodes, rail_spacing, datum_half })
    }

    /// Lateral range of the table (m).
    pub fn y_range(&self) -> (f64, f64) {
        (self.y0, self.y0 + self.dy * (self.ny - 1) as f64)
    }

    /// Table step in y (m).
    pub fn y_step(&self) -> f64 {
        self.dy
    }

    /// The node result at (iy, ip); None outside the table.
    pub fn node(&self, iy: usize, ip: usize) -> Option<&WheelsetGeometry> {
        if iy < self.ny && ip < self.psi.len() {
            self.nodes.get(ip * self.ny + iy)
        } else {
            None
        }
    }

    fn at(&self, iy: usize, ip: usize) -> &WheelsetGeometry {
        &self.nodes[ip * self.ny + iy]
    }

    /// For each wheel, whether a node of the table cell around (y, psi) (the two y nodes of
    /// its interval at the two neighbouring yaw nodes) holds on that wheel a contact with a
    /// contact angle beyond `angle` (rad) that is closed or open by less than `separation` (m):
    /// where a flange contact may carry load.
    pub fn flange_near(&self, y: f64, psi: f64, angle: f64, separation: f64) -> [bool; 2] {
        let ((iy, _), yaw) = self.cell(y, psi);
        let yaws = yaw.map_or(0..1, |(ip, _)| ip..ip + 2);
        let mut out = [false; 2];
        for g in yaws.flat_map(|ip| [self.at(iy, ip), self.at(iy + 1, ip)]) {
            for (side, w) in g.wheels.iter().enumerate() {
                out[side] |= w
                    .valid()
                    .iter()
                    .any(|p| p.contact_angle.abs() > angle && p.separation < separation);
            }
        }
        out
    }

    /// Interpolated geometry for undisplaced rails at (y, psi); Err outside the table.
    pub fn lookup(&self, y: f64, psi: f64) -> Result<WheelsetGeometry, GeometryError> {
        match self.outside(y, psi) {
            Some(why) => Err(format!("contact table: {why}")),
            None => Ok(self.interpolate(y, psi)),
        }
    }

    /// Why (y, psi) lies outside the table's lateral or yaw range by more than rounding
    /// (1e-12 m, 1e-15 rad), or None inside.
    fn outside(&self, y: f64, psi: f64) -> Option<String> {
        let (lo, hi) = self.y_range();
        let (p_lo, p_hi) = (self.psi[0], self.psi[self.psi.len() - 1]);
        if !(y >= lo - 1e-12 && y <= hi + 1e-12) {
            Some(format!(
                "lateral displacement {:.4} mm is outside the table's {} to {} mm",
                y * 1e3,
                lo * 1e3,
                hi * 1e3
            ))
        } else if !(psi >= p_lo - 1e-15 && psi <= p_hi + 1e-15) {
            Some(format!(
                "yaw {:.4} mrad is outside the table's {} to {} mrad",
                psi * 1e3,
                p_lo * 1e3,
                p_hi * 1e3
            ))
        } else {
            None
        }
    }

    /// The lateral displacement relative to the rails' mean lateral position, the table's
    /// argument (m).
    pub fn relative_lateral(pose: &WheelsetPose) -> f64 {
        let [l, r] = pose.rails;
        pose.lateral - 0.5 * (l.lateral + r.lateral)
    }

    /// The table cell of (y, psi), clamped to the table: the y interval (iy, iy + 1) with the
    /// fraction ty, and, for a table over several yaws, the yaw interval (ip, ip + 1) with the
    /// fraction tp (None for a table of one yaw).
    fn cell(&self, y: f64, psi: f64) -> ((usize, f64), Option<(usize, f64)>) {
        let u = ((y - self.y0) / self.dy).clamp(0.0, (self.ny - 1) as f64);
        let iy = (u.floor() as usize).min(self.ny - 2);
        if self.psi.len() == 1 {
            return ((iy, u - iy as f64), None);
        }
        let psi = psi.clamp(self.psi[0], self.psi[self.psi.len() - 1]);
        let ip = self.psi.partition_point(|&p| p <= psi).clamp(1, self.psi.len() - 1) - 1;
        let tp = (psi - self.psi[ip]) / (self.psi[ip + 1] - self.psi[ip]);
        ((iy, u - iy as f64), Some((ip, tp)))
    }

    fn interpolate(&self, y: f64, psi: f64) -> WheelsetGeometry {
        let ((iy, ty), yaw) = self.cell(y, psi);
        let along_y = |ip: usize| self.along_y(iy, ip, ty);
        match yaw {
            None => along_y(0),
            Some((ip, tp)) => blend(&along_y(ip), &along_y(ip + 1), tp),
        }
    }

    /// The geometry at fraction `t` of the interval (iy, iy + 1) at yaw index ip. Where the
    /// primary contact jumps inside the interval (tread to flange), height and roll have a kink
    /// there with slopes that differ by an order of magnitude (0.4 against 12 for S1002 on 60E1
    /// at the flange), and the chord errs by a quarter of the slope change times the step
    /// (0.3 mm of normal approach at a 0.1 mm step: the loads would jump). Instead each node's
    /// branch is extended with its one-sided slope from its smooth neighbour interval, and the
    /// wheelset rests on the branch that touches first: the smaller height (Z down), as the
    /// rigid touching pose is the envelope of the branches. The contacts are that branch's.
    /// Without a smooth neighbour interval to take a slope from, the nearer node's contacts.
    fn along_y(&self, iy: usize, ip: usize, t: f64) -> WheelsetGeometry {
        let (a, b) = (self.at(iy, ip), self.at(iy + 1, ip));
        if !primary_jumps(a, b) {
            let mut g = blend(a, b, t);
            self.carry_from_neighbouring_jumps(&mut g, iy, ip, t);
            return g;
        }
        let slope = |i: usize, j: usize| self.smooth_slope(i, j, ip);
        let (sa, sb) = (
            if iy >= 1 { slope(iy - 1, iy) } else { None },
            if iy + 2 < self.ny { slope(iy + 1, iy + 2) } else { None },
        );
        let (da, db) = (t * self.dy, (1.0 - t) * self.dy);
        // Without a smooth neighbour interval on either side (a table edge, or a coarse table
        // with jumps in neighbouring intervals) there is no branch to extend: the nearer
        // node's geometry, with the chord's height and roll.
        let (Some(sa), Some(sb)) = (sa, sb) else {
            let mut g = if t < 0.5 { *a } else { *b };
            g.height = a.height + (b.height - a.height) * t;
            g.roll = a.roll + (b.roll - a.roll) * t;
            return g;
        };
        let (ha, ra) = (a.height + sa.0 * da, a.roll + sa.1 * da);
        let (hb, rb) = (b.height - sb.0 * db, b.roll - sb.1 * db);
        let use_a = ha <= hb;
        let ((branch, height, roll), (other, h_other, r_other)) =
            if use_a { ((a, ha, ra), (b, hb, rb)) } else { ((b, hb, rb), (a, ha, ra)) };
        let mut g = WheelsetGeometry { height, roll, ..*branch };
        for side in [LEFT, RIGHT] {
            g.wheels[side] = if side_jumps(&a.wheels[side], &b.wheels[side]) {
                // Two-point contact: the other branch's contacts stay, open by what that
                // branch's pose differs from the resting one, so that the load passes from
                // one contact to the other as the wheelset moves instead of switching.
                let carried = other.wheels[side].moved(
                    side,
                    self.datum_half,
                    (h_other, r_other),
                    (height, roll),
                );
                merge_contacts(&branch.wheels[side], &carried)
            } else {
                // A wheel whose own contacts do not jump is interpolated as usual.
                blend_contacts(&a.wheels[side], &b.wheels[side], t)
            };
        }
        g
    }

    /// The slope (height, roll per metre of y) of the interval (i, j) at yaw index ip, None
    /// where a primary contact jumps inside it (no smooth branch to extend).
    fn smooth_slope(&self, i: usize, j: usize, ip: usize) -> Option<(f64, f64)> {
        let (p, q) = (self.at(i, ip), self.at(j, ip));
        (!primary_jumps(p, q))
            .then(|| ((q.height - p.height) / self.dy, (q.roll - p.roll) / self.dy))
    }

    /// A smooth interval (iy, iy + 1) next to a jump interval: the jump interval carries the
    /// other branch's contacts over to its resting pose (`along_y`), up to its end node, which
    /// holds only its own branch's contacts (S1002 on 60E1 near y = -6.3 mm: the node on the
    /// flange branch has the flange contact only, the flange root being no local minimum of
    /// the gap there). Without more, a contact the carry-over had closed (the wheelset pressed
    /// into the flange loads the root too) would vanish at that node. So the other branch,
    /// extended from its node beyond the jump with its one-sided slope, is carried over into
    /// this interval as well, its contacts' separations faded towards [`Self::FADE_GAP`] at the
    /// far node (weight 1 at the node next to the jump, 0 at the other), so that they leave
    /// without load where no carry-over continues them. Nothing is carried where the other
    /// branch has no smooth interval to extend.
    fn carry_from_neighbouring_jumps(
        &self,
        g: &mut WheelsetGeometry,
        iy: usize,
        ip: usize,
        t: f64,
    ) {
        // (node beyond the jump, its smooth neighbour, the jump's near node, signed distance
        // from the far node to the pose in table steps, weight of the carried contacts)
        let mut sides = [None, None];
        if iy + 3 < self.ny {
            sides[0] = Some((iy + 2, iy + 3, iy + 1, -(2.0 - t), t));
        }
        if iy >= 2 {
            sides[1] = Some((iy - 1, iy - 2, iy, 1.0 + t, 1.0 - t));
        }
        for (far, beyond, near, steps, weight) in sides.into_iter().flatten() {
            let (c, n) = (self.at(far, ip), self.at(near, ip));
            if weight <= 0.0 || !primary_jumps(n, c) {
                continue;
            }
            let Some((sh, sr)) = self.smooth_slope(far.min(beyond), far.max(beyond), ip) else {
                continue;
            };
            let from = (c.height + sh * steps * self.dy, c.roll + sr * steps * self.dy);
            for side in [LEFT, RIGHT] {
                if !side_jumps(&n.wheels[side], &c.wheels[side]) {
                    continue;
                }
                let mut carried =
                    c.wheels[side].moved(side, self.datum_half, from, (g.height, g.roll));
                let count = carried.valid().len();
                for p in carried.points[..count].iter_mut() {
                    p.separation = faded(p.separation, 1.0 - weight);
                }
                g.wheels[side] = merge_contacts(&g.wheels[side], &carried);
            }
        }
    }
}

/// Two nodes' contacts are the same contact when their wheel positions differ by less than
/// [`ContactTable::JUMP`].
fn same_contact(p: &super::ContactPoint, q: &super::ContactPoint) -> bool {
    (p.wheel_y - q.wheel_y).abs() < ContactTable::JUMP
}

/// True when either wheel's contact jumps between the nodes ([`side_jumps`]).
fn primary_jumps(a: &WheelsetGeometry, b: &WheelsetGeometry) -> bool {
    [LEFT, RIGHT].iter().any(|&s| side_jumps(&a.wheels[s], &b.wheels[s]))
}

/// True when one node's primary contact has no partner (same wheel position within
/// [`ContactTable::JUMP`]) at the other: the wheel's contact point jumps between the nodes.
fn side_jumps(wa: &WheelContacts, wb: &WheelContacts) -> bool {
    let paired =
        |p: &super::ContactPoint, w: &WheelContacts| w.valid().iter().any(|q| same_contact(p, q));
    match (wa.valid().first(), wb.valid().first()) {
        (Some(p), Some(q)) => !paired(p, wb) || !paired(q, wa),
        (None, None) => false,
        _ => true,
    }
}

/// The contacts of `primary` followed by those of `extra` that are not the same contact as one
/// of them ([`same_contact`]), sorted by separation, the closest [`super::MAX_CONTACTS`] kept
/// ([`WheelContacts::closest_of`]).
fn merge_contacts(primary: &WheelContacts, extra: &WheelContacts) -> WheelContacts {
    let mut list = [super::ContactPoint::default(); 2 * super::MAX_CONTACTS];
    let mut n = 0;
    for p in primary.valid() {
        list[n] = *p;
        n += 1;
    }
    for q in extra.valid() {
        if !primary.valid().iter().any(|p| same_contact(p, q)) {
            list[n] = *q;
            n += 1;
        }
    }
    WheelContacts::closest_of(&mut list[..n])
}

/// Linear blend of two geometries with weight t for `b` (see the module doc for contacts).
fn blend(a: &WheelsetGeometry, b: &WheelsetGeometry, t: f64) -> WheelsetGeometry {
    let lin = |x: f64, y: f64| x + (y - x) * t;
    let mut out = WheelsetGeometry {
        roll: lin(a.roll, b.roll),
        height: lin(a.height, b.height),
        ..Default::default()
    };
    for side in [LEFT, RIGHT] {
        out.wheels[side] = blend_contacts(&a.wheels[side], &b.wheels[side], t);
    }
    out
}

/// The contacts of one wheel between two nodes. Contacts are paired by their position on the
/// wheel (within [`ContactTable::JUMP`]), not by their order: where the primary contact moves
/// from tread to flange between the nodes, both nodes hold both contacts (the second within
/// the search's secondary window) in swapped order, and each keeps its own continuous
/// separation. Interpolating each pair's separation keeps every contact's normal approach
/// consistent with the interpolated height to first order, so the normal loads do not jump when
/// the primary contact changes. An unpaired primary contact (a jump of one contact) comes from
/// the nearer node; an unpaired secondary one (a contact that leaves the secondary window) fades
/// out towards the node that lacks it ([`unpaired`]). Sorted by separation, primary first.
fn blend_contacts(wa: &WheelContacts, wb: &WheelContacts, t: f64) -> WheelContacts {
    let lin = |x: f64, y: f64| x + (y - x) * t;
    let (pa, pb) = (wa.valid(), wb.valid());
    let partner = |p: &super::ContactPoint| pb.iter().position(|q| same_contact(p, q));
    let mut used = [false; super::MAX_CONTACTS];
    // At most every contact of both nodes (no allocation: this runs in the dynamics' loop).
    let mut list = [super::ContactPoint::default(); 2 * super::MAX_CONTACTS];
    let mut n = 0;
    let mut push = |p: super::ContactPoint| {
        list[n] = p;
        n += 1;
    };
    for p in pa {
        match partner(p) {
            Some(k) if !used[k] => {
                used[k] = true;
                let q = &pb[k];
                push(super::ContactPoint {
                    wheel_y: lin(p.wheel_y, q.wheel_y),
                    rail_y: lin(p.rail_y, q.rail_y),
                    contact_angle: lin(p.contact_angle, q.contact_angle),
                    rolling_radius: lin(p.rolling_radius, q.rolling_radius),
                    curvature_a: lin(p.curvature_a, q.curvature_a),
                    curvature_b: lin(p.curvature_b, q.curvature_b),
                    separation: lin(p.separation, q.separation),
                });
            }
            _ => {
                if let Some(f) = unpaired(p, pa, t, false) {
                    push(f);
                }
            }
        }
    }
    for (k, q) in pb.iter().enumerate() {
        if !used[k] {
            if let Some(f) = unpaired(q, pb, 1.0 - t, true) {
                push(f);
            }
        }
    }
    WheelContacts::closest_of(&mut list[..n])
}

/// An unpaired contact `p` of a node whose contacts are `own`, at distance `w` (0 at the node,
/// 1 at the other; `second`: the interval's second node, which wins the tie at w = 0.5). The
/// node's primary contact (a jump of the contact point) comes from the nearer node. A
/// secondary contact is missing at the other node because its gap there lies beyond the
/// search's window or is no local minimum any more: it stays, its separation faded linearly
/// towards [`ContactTable::FADE_GAP`] at the other node, so that it gains or loses its load
/// gradually instead of at mid-interval (a wheelset pressed 0.25 mm into the two-point contact
/// at the flange root, S1002 on 60E1 at 1:30 and 1:40, saw its vertical support step by 20 to
/// 36 % there).
fn unpaired(
    p: &super::ContactPoint,
    own: &[super::ContactPoint],
    w: f64,
    second: bool,
) -> Option<super::ContactPoint> {
    let primary = own.first().is_some_and(|q| std::ptr::eq(q, p));
    if primary {
        return (w < 0.5 || (second && w == 0.5)).then_some(*p);
    }
    (w < 1.0).then_some(super::ContactPoint { separation: faded(p.separation, w), ..*p })
}

/// A separation faded linearly towards [`ContactTable::FADE_GAP`] over the distance `w` (0: as
/// it is, 1: the fade gap); one already beyond the fade gap stays.
fn faded(separation: f64, w: f64) -> f64 {
    if separation < ContactTable::FADE_GAP {
        separation + w * (ContactTable::FADE_GAP - separation)
    } else {
        separation
    }
}

impl ContactGeometry for ContactTable {
    /// Table look-up with the rigid rail shift of the module doc; poses outside the table are
    /// clamped to its edge (`uncovered` says when: the dynamics refuses such a pose).
    fn evaluate(&self, pose: &WheelsetPose) -> WheelsetGeometry {
        let [l, r] = pose.rails;
        let y_rel = Self::relative_lateral(pose);
        let mut g = self.interpolate(y_rel, pose.yaw);
        g.height += 0.5 * (l.vertical + r.vertical);
        g.roll += (r.vertical - l.vertical) / self.rail_spacing;
        g
    }

    /// Outside the table's lateral range (relative to the rails' mean lateral position) or its
    /// yaw range ([`ContactTable::lookup`]'s test). A table of one yaw value is a table over y
    /// only and covers every yaw.
    fn uncovered(&self, pose: &WheelsetPose) -> Option<String> {
        let yaw = if self.psi.len() == 1 { self.psi[0] } else { pose.yaw };
        self.outside(Self::relative_lateral(pose), yaw)
            .map(|why| format!("{why} (contact table; lateral relative to the rails)"))
    }
}
