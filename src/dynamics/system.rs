//! The assembled system: vehicle, contacts and track; its accelerations, outputs, energy and
//! stable step.

use super::inputs::ExternalInputs;
use super::params::Params;
use super::wheel_rail::{
    eq2_rail_forces, hertz_ellipse, hertz_normal_load, hunt_crossley, shen_hedrick_elkins, Creepage,
};
use crate::geometry::{
    ContactGeometry, ContactPoint, WheelsetGeometry, WheelsetPose, MAX_CONTACTS,
};
use crate::track::irregularity::source::TrackIrregularity;
use crate::track::irregularity::RailOffsets;
use crate::track::route::Route;
use crate::track::{RailMotion, TrackModel, WheelForces, WheelRailForce};
use crate::vehicle::{
    self, frame_acceleration, generalised, rw, suspension_energy, suspension_forces, sw, ww, yw,
    zw, Connection, FrameOffset, NDOF,
};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Outputs of one wheel (wheel k = 2 i + side, i.e. the paper's wheels 1..4 in order).
/// Forces are those on the rail, in the track frame (N, N m); creepages are the primary
/// (tread) contact's.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct WheelOutput {
    /// Vertical load P_wrz of eq. (2) (N), all contacts of the wheel.
    pub vertical_load: f64,
    /// Normal load P_wrn of eq. (1) (N), all contacts.
    pub normal_load: f64,
    /// Normal load of the second (flange) contact (N).
    pub flange_normal_load: f64,
    /// Lateral force on the rail F_wry of eq. (2) (N, +Y).
    pub lateral_force: f64,
    /// Longitudinal and lateral (contact-plane) creep forces on the wheel (N), spin moment (N m).
    pub long_creep_force: f64,
    pub lat_creep_force: f64,
    pub spin_moment: f64,
    /// Creepages of the primary contact: longitudinal, lateral (1), spin (1/m).
    pub creepage_long: f64,
    pub creepage_lat: f64,
    pub creepage_spin: f64,
    /// Contact angle delta_k (rad) and rolling radius (m) of the primary contact.
    pub contact_angle: f64,
    pub rolling_radius: f64,
    /// Contact positions on the wheel and rail profiles (m, the geometry's frames).
    pub wheel_contact_y: f64,
    pub rail_contact_y: f64,
    /// Position of the primary contact relative to the wheelset centre, track frame (m):
    /// lateral (+right) and vertical (+down).
    pub contact_arm_y: f64,
    pub contact_arm_z: f64,
    /// Roll moment about the wheelset centre's X axis of the rail forces of all this wheel's
    /// contacts, each at its own arm: sum of (-arm_y vertical + arm_z lateral) (N m). With
    /// two or three contacts sharing the load, the primary's arm alone misses the others'.
    #[serde(default)]
    pub arm_moment: f64,
    /// Hertz semi-axes of the primary contact (m).
    pub semi_axis_a: f64,
    pub semi_axis_b: f64,
    /// Number of closed contacts.
    pub contacts: usize,
    /// Derailment quotient Y/Q: lateral force pushing the rail outwards over the vertical load.
    pub derailment_quotient: f64,
    /// Wheel unloading ratio (Q_static - Q) / Q_static.
    pub unloading_ratio: f64,
    /// Rail displacement under the wheel (m): vertical (+down), lateral (+right).
    pub rail_vertical: f64,
    pub rail_lateral: f64,
}

/// Outputs of one wheelset.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct WheelsetOutput {
    /// Lateral displacement from the track centre line Y_wi (m, +right).
    pub lateral: f64,
    /// Attack angle (rad): the wheelset's yaw relative to the radial position (the local
    /// tangent), positive when its front turns towards the high (left, outer) rail, the railway
    /// convention and the paper's Table 1 (leading wheelset +0.085 deg at 80 km/h, trailing
    /// -0.087 deg at 120 km/h). It is minus the yaw DOF psi_wi, which is right-handed about +Z
    /// (down) and so positive towards the curve's centre.
    pub attack_angle: f64,
    /// Roll (rad) and vertical displacement (m, +down, from the touching pose).
    pub roll: f64,
    pub vertical: f64,
    /// Spin perturbation rate (rad/s).
    pub spin_rate: f64,
    /// Track lateral force: sum of the two wheels' lateral forces on the rails (N, +Y).
    pub track_lateral_force: f64,
}

/// Everything the simulation reports at one instant.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    pub time: f64,
    /// Bogie centre position along the route (m) and speed (m/s).
    pub s: f64,
    pub speed: f64,
    /// Curvature (1/m) and cant angle (rad) at the bogie centre.
    pub curvature: f64,
    pub cant: f64,
    pub wheels: [WheelOutput; 4],
    pub wheelsets: [WheelsetOutput; 2],
    /// Carbody lateral (m), vertical (m), roll (rad).
    pub carbody: [f64; 3],
    /// Bogie lateral, vertical (m), roll, pitch, yaw (rad).
    pub bogie: [f64; 5],
    /// The forces the wheels apply to the rails, as passed to the track, `[wheelset][side]`.
    pub rail_forces: WheelForces,
}

impl Outputs {
    /// Replace the force-like outputs (loads, forces, creepages, moments, the safety figures
    /// and the forces on the rails) by their weighted mean over `parts` (weights summing to 1);
    /// the contact geometry (angles, positions, radii, semi-axes, counts) and the motions stay
    /// those of `self`. For an equilibrium that balances averaged forces
    /// (`quasi_static::Equilibrium::averaged_over`).
    pub fn average_forces(&mut self, parts: &[(f64, Outputs)]) {
        for k in 0..4 {
            let w = &mut self.wheels[k];
            let fields = |o: &WheelOutput| {
                [
                    o.vertical_load,
                    o.normal_load,
                    o.flange_normal_load,
                    o.lateral_force,
                    o.long_creep_force,
                    o.lat_creep_force,
                    o.spin_moment,
                    o.creepage_long,
                    o.creepage_lat,
                    o.creepage_spin,
                    o.derailment_quotient,
                    o.unloading_ratio,
                ]
            };
            let mut sum = [0.0; 12];
            for (wt, o) in parts {
                for (s, v) in sum.iter_mut().zip(fields(&o.wheels[k])) {
                    *s += wt * v;
                }
            }
            [
                w.vertical_load,
                w.normal_load,
                w.flange_normal_load,
                w.lateral_force,
                w.long_creep_force,
                w.lat_creep_force,
                w.spin_moment,
                w.creepage_long,
                w.creepage_lat,
                w.creepage_spin,
                w.derailment_quotient,
                w.unloading_ratio,
            ] = sum;
        }
        for i in 0..2 {
            self.wheelsets[i].track_lateral_force =
                parts.iter().map(|(wt, o)| wt * o.wheelsets[i].track_lateral_force).sum();
            for side in 0..2 {
                let f = &mut self.rail_forces[i][side];
                f.vertical = parts.iter().map(|(wt, o)| wt * o.rail_forces[i][side].vertical).sum();
                f.lateral = parts.iter().map(|(wt, o)| wt * o.rail_forces[i][side].lateral).sum();
                let moment: f64 = parts
                    .iter()
                    .map(|(wt, o)| {
                        wt * o.rail_forces[i][side].vertical * o.rail_forces[i][side].contact_offset
                    })
                    .sum();
                f.contact_offset = if f.vertical != 0.0 { moment / f.vertical } else { 0.0 };
            }
        }
    }
}

/// The assembled model: parameters, suspension and the two plug-in objects.
pub struct Model {
    pub params: Params,
    pub route: Route,
    pub connections: Vec<Connection>,
    pub mass: [f64; NDOF],
    pub track: Box<dyn TrackModel>,
    pub geometry: Arc<dyn ContactGeometry>,
    /// Point inertance of the rail head under each wheel (1/kg): the head's lateral and
    /// vertical acceleration per newton of wheel force, `[wheelset][side][lateral, vertical]`.
    pub rail_inertance: [[[f64; 2]; 2]; 2],
    /// Track accelerations under a unit wheel force at wheel w = 2 i + side in direction d
    /// (0 lateral, 1 vertical), index 2 w + d: the columns M^-1 g of the rail-head force
    /// directions (the track is linear), for the implicit creep update.
    pub rail_response: Vec<Vec<f64>>,
    /// The nonzero entries of each `rail_response` column as index ranges (a wheel force
    /// excites only its rail's modal coordinates): the implicit update touches these alone.
    pub rail_response_runs: Vec<Vec<std::ops::Range<usize>>>,
    /// Head velocity (direction d at wheel w, row 2 w + d) under the velocity field
    /// `rail_response[col]`: the rail heads' point and transfer inertances (1/kg).
    pub rail_cross: [[f64; 8]; 8],
    /// The inputs in force (a copy of `SimState::inputs`, set by the simulation).
    pub inputs: ExternalInputs,
    /// A generated or measured track irregularity along the route (none by default), rebuilt
    /// from the parameters with the model: never part of the plain state.
    pub irregularity: Option<Arc<TrackIrregularity>>,
    /// Where the irregularity is faded in (route position of its start, length; m), when the
    /// start could not be found on the irregular track; None: in force everywhere.
    pub irregularity_fade: Option<(f64, f64)>,
}

/// Length (m) over which an irregularity is faded in after a start that needs it (a few
/// wheelbases: the wheelsets' lateral modes settle over it at running speed).
pub const IRREGULARITY_FADE: f64 = 20.0;

/// The linearised damping of one contact's lateral creep force, for the implicit update:
/// F = F0 - c (s - s0) along the contact plane's lateral tangent tau, with s = b^T v the
/// lateral slip velocity; b has the wheelset entries `veh` (DOF, coefficient) and the rail
/// head's -tau at wheel `wheel` (2 i + side). The generalised force of a unit F is b itself
/// (the force is work-conjugate to the slip velocity).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CreepLink {
    pub wheel: usize,
    pub veh: [(usize, f64); 3],
    /// Lateral and vertical components of tau (track frame).
    pub tau: [f64; 2],
    /// Damping coefficient -dF/ds (N s/m), the tangent of Shen-Hedrick-Elkins.
    pub c: f64,
    /// Slip velocity s at the evaluation (m/s).
    pub slip: f64,
}

/// The rail's point inertance under each wheel, probed through the `TrackModel` trait alone:
/// accelerations under a unit wheel force (less those under none) read back as head motion.
type RailProbe = ([[[f64; 2]; 2]; 2], Vec<Vec<f64>>, [[f64; 8]; 8]);

fn rail_inertance(track: &dyn TrackModel) -> RailProbe {
    let n = track.dof();
    let mut out = [[[0.0; 2]; 2]; 2];
    let mut responses = Vec::new();
    let mut cross = [[0.0; 8]; 8];
    if n == 0 {
        return (out, responses, cross);
    }
    let zero = vec![0.0; n];
    let none: WheelForces = [[WheelRailForce::default(); 2]; 2];
    let mut a0 = vec![0.0; n];
    track.accelerations(&zero, &zero, &none, &mut a0);
    let mut a = vec![0.0; n];
    for i in 0..2 {
        for side in 0..2 {
            for (dir, slot) in out[i][side].iter_mut().enumerate() {
                let mut f = none;
                if dir == 0 {
                    f[i][side].lateral = 1.0;
                } else {
                    f[i][side].vertical = 1.0;
                }
                track.accelerations(&zero, &zero, &f, &mut a);
                let da: Vec<f64> = a.iter().zip(&a0).map(|(x, y)| x - y).collect();
                let heads = track.rail_under_wheels(&zero, &da);
                let head = heads[i][side].velocity;
                *slot = if dir == 0 { head.lateral.abs() } else { head.vertical.abs() };
                let col = 2 * (2 * i + side) + dir;
                for w in 0..4 {
                    let hv = heads[w / 2][w % 2].velocity;
                    cross[2 * w][col] = hv.lateral;
                    cross[2 * w + 1][col] = hv.vertical;
                }
                responses.push(da);
            }
        }
    }
    (out, responses, cross)
}

/// The index of the first entry of `x` that is NaN or infinite. The common case (all finite)
/// runs as a branch-free OR of the exponent test, which vectorises; only a hit searches.
fn first_non_finite(x: &[f64]) -> Option<usize> {
    const EXP: u64 = 0x7ff0_0000_0000_0000;
    let any = x.iter().fold(0u64, |acc, v| acc | u64::from(v.to_bits() & EXP == EXP));
    if any == 0 {
        None
    } else {
        x.iter().position(|v| !v.is_finite())
    }
}

/// The index ranges of the nonzero entries of `x`.
fn nonzero_runs(x: &[f64]) -> Vec<std::ops::Range<usize>> {
    let mut runs: Vec<std::ops::Range<usize>> = Vec::new();
    for (i, v) in x.iter().enumerate() {
        if *v == 0.0 {
            continue;
        }
        match runs.last_mut() {
            Some(r) if r.end == i => r.end = i + 1,
            _ => runs.push(i..i + 1),
        }
    }
    runs
}

/// The contact of one wheelset: geometry and per-wheel, per-point approaches.
struct WheelsetContact {
    geo: WheelsetGeometry,
    approach: [[f64; MAX_CONTACTS]; 2],
}

impl Model {
    pub fn new(
        params: Params,
        track: Box<dyn TrackModel>,
        geometry: Arc<dyn ContactGeometry>,
    ) -> Result<Model, String> {
        params.validate()?;
        let connections = params.vehicle.connections(params.gravity);
        let mass = params.vehicle.mass_diagonal();
        let (rail_inertance, rail_response, rail_cross) = rail_inertance(track.as_ref());
        let rail_response_runs = rail_response.iter().map(|r| nonzero_runs(r)).collect();
        Ok(Model {
            route: params.route.clone(),
            connections,
            mass,
            track,
            geometry,
            params,
            rail_inertance,
            rail_response,
            rail_response_runs,
            rail_cross,
            inputs: ExternalInputs::default(),
            irregularity: None,
            irregularity_fade: None,
        })
    }

    /// Position of a contact point relative to the wheelset centre in the track frame (m):
    /// (Y, Z) = R(phi0) (y', r), with y' = m (s_c / 2 + `wheel_y`) along the axle, m = -1 left,
    /// +1 right: the geometry contract reports `wheel_y` in the wheel profile's own frame, an
    /// outward (field-side positive) coordinate from the tread datum, and the datums sit at
    /// s_c / 2 from the wheelset centre (`back_to_back / 2 + flange_back_to_datum` = 0.75 m),
    /// r the rolling radius and phi0 the rigid wheelset's roll. With these arms the approach
    /// below is exactly consistent with the normal force's direction (first-order envelope
    /// relation of the gap), so the Hertz springs derive from a potential.
    fn arm(&self, side: usize, p: &ContactPoint, roll0: f64) -> (f64, f64) {
        p.arm(side, 0.5 * self.route.contact_distance, roll0)
    }

    /// Offsets of the wheelsets' local frames relative to the bogie's, at bogie position s.
    fn frame_offsets(&self, s: f64, speed: f64) -> [FrameOffset; 2] {
        let mut out = [FrameOffset::default(); 2];
        let th0 = self.route.at(s).cant;
        for (i, o) in out.iter_mut().enumerate() {
            let a = self.params.vehicle.wheelset_offset(i);
            let mid = self.route.at(s + 0.5 * a);
            let droll = self.route.at(s + a).cant - th0;
            *o = FrameOffset::wheelset(a, mid.curvature, mid.curvature_rate, droll, speed);
        }
        out
    }

    /// The irregularity hook: the offsets of the rails under wheelset i (at route position
    /// `s_wheelset`, m) from their design position, the sum of every source: the inputs
    /// (`ExternalInputs::rail_offsets`, held over a step) and the generated or measured
    /// irregularity ([`TrackIrregularity`]). Track frame, m (`RailOffsets`).
    pub fn irregularity_offsets(&self, i: usize, s_wheelset: f64) -> RailOffsets {
        match self.irregularity_at(s_wheelset) {
            None => self.inputs.rail_offsets[i],
            Some((o, _)) => self.inputs.rail_offsets[i].plus(&o),
        }
    }

    /// The generated or measured irregularity at route position s (m): offsets and their
    /// slopes d/ds, times the fade-in where one is set ([`Self::fade_in_irregularity`]).
    fn irregularity_at(&self, s: f64) -> Option<(RailOffsets, RailOffsets)> {
        let irr = self.irregularity.as_ref()?;
        let (o, slope) = irr.at(s);
        let Some((begin, length)) = self.irregularity_fade else { return Some((o, slope)) };
        // Smoothstep w = 3 x^2 - 2 x^3 of x = (s - begin) / length: C1, so the rails' velocity
        // under the wheels has no jump (w' = 6 x (1 - x) / length).
        let x = ((s - begin) / length).clamp(0.0, 1.0);
        let (w, dw) = (x * x * (3.0 - 2.0 * x), 6.0 * x * (1.0 - x) / length);
        let both = |f: &dyn Fn(f64, f64) -> f64| RailOffsets {
            lateral: [0, 1].map(|r| f(o.lateral[r], slope.lateral[r])),
            vertical: [0, 1].map(|r| f(o.vertical[r], slope.vertical[r])),
        };
        Some((both(&|v, _| w * v), both(&|v, d| w * d + dw * v)))
    }

    /// Fade the generated or measured irregularity in after the bogie position `s_start`
    /// (m): zero up to the leading wheelset's start position, full [`IRREGULARITY_FADE`] m
    /// later. For a start the quasi-static solver cannot find on the irregular track
    /// (`quasi_static::solve_start`); the run is then on the irregularity as given only from
    /// there on (the FMU logs a warning).
    pub fn fade_in_irregularity(&mut self, s_start: f64) {
        let lead =
            self.params.vehicle.wheelset_offset(0).max(self.params.vehicle.wheelset_offset(1));
        self.irregularity_fade = Some((s_start + lead, IRREGULARITY_FADE));
    }

    /// The rails under the wheels as the contacts see them: the track's own motion
    /// (`TrackModel::rail_under_wheels`) plus the irregularity offsets of each wheelset
    /// ([`Self::irregularity_offsets`]) at bogie position s (m). The inputs' offsets are held
    /// over a step and add no velocity; the irregularity along the route moves the rails
    /// under the wheels at `speed` times its slope d/ds.
    pub fn rails_under_wheels(
        &self,
        s: f64,
        speed: f64,
        qt: &[f64],
        vt: &[f64],
    ) -> [[RailMotion; 2]; 2] {
        let mut rails = self.track.rail_under_wheels(qt, vt);
        for (i, r) in rails.iter_mut().enumerate() {
            let s_i = s + self.params.vehicle.wheelset_offset(i);
            let o = self.irregularity_offsets(i, s_i);
            // Skipped when zero: the design track stays bit-identical (x + 0.0 turns -0.0 to 0.0).
            if !o.is_zero() {
                for (side, m) in r.iter_mut().enumerate() {
                    m.offset.lateral += o.lateral[side];
                    m.offset.vertical += o.vertical[side];
                }
            }
            if let Some((_, slope)) = self.irregularity_at(s_i) {
                for (side, m) in r.iter_mut().enumerate() {
                    m.velocity.lateral += speed * slope.lateral[side];
                    m.velocity.vertical += speed * slope.vertical[side];
                }
            }
        }
        rails
    }

    /// Err when wheelset i's pose lies outside what the contact geometry covers (a table's
    /// lateral or yaw range): its geometry there would be the table edge's, a wrong number.
    /// In a curve too sharp for a table the leading wheelset's attack angle leaves the
    /// table's yaw range; past its lateral range the wheel climbs the flange. (The table with
    /// search the FMU runs on covers what the direct search accepts, +-50 mm and +-0.2 rad.)
    fn check_covered(
        &self,
        i: usize,
        time: f64,
        s: f64,
        q: &[f64],
        rails: &[RailMotion; 2],
    ) -> Result<(), String> {
        let pose = WheelsetPose {
            lateral: q[yw(i)],
            yaw: q[ww(i)],
            rails: [rails[0].offset, rails[1].offset],
        };
        match self.geometry.uncovered(&pose) {
            None => Ok(()),
            Some(why) => Err(format!(
                "wheelset {}: {why} at t = {time} s, s = {s} m (a curve too sharp for the contact geometry's range, or flange climbing)",
                i + 1
            )),
        }
    }

    /// Contact geometry and normal approaches of wheelset i: the displacement of the wheel's
    /// contact point relative to the rigid touching pose (vertical dz_k = (Z_w - z0) +
    /// Y_k (phi_w - phi0), lateral -Z_k (phi_w - phi0) from the roll about the wheelset centre)
    /// projected on each contact's normal, less the point's separation and the wear depth U_wk:
    /// the argument of eq. (1). Its gradient is the normal's direction, so the Hertz springs
    /// derive from a potential (checked by the energy test). A geometry that searches at the
    /// wheelset's actual roll (near the flank) returns that roll, and the roll term vanishes.
    fn wheelset_contact(
        &self,
        i: usize,
        q: &[f64],
        rails: &[RailMotion; 2],
        wear: &[f64; 2],
    ) -> WheelsetContact {
        let pose = WheelsetPose {
            lateral: q[yw(i)],
            yaw: q[ww(i)],
            rails: [rails[0].offset, rails[1].offset],
        };
        let geo = self.geometry.evaluate_at_roll(&pose, q[rw(i)]);
        let mut approach = [[0.0; MAX_CONTACTS]; 2];
        for side in 0..2 {
            let droll = q[rw(i)] - geo.roll;
            for (j, p) in geo.wheels[side].valid().iter().enumerate() {
                let (ay, az) = self.arm(side, p, geo.roll);
                let dz = (q[zw(i)] - geo.height) + ay * droll;
                let (sd, cd) = p.contact_angle.sin_cos();
                let dy = -az * droll;
                approach[side][j] = dz * cd + side_sign(side) * sd * dy - p.separation - wear[side];
            }
        }
        WheelsetContact { geo, approach }
    }

    /// Generalised forces, accelerations and outputs of the whole system at (q, v).
    /// `acc` receives the accelerations of all DOFs (vehicle then track).
    #[allow(clippy::too_many_arguments)]
    pub fn evaluate(
        &self,
        time: f64,
        s: f64,
        speed: f64,
        q: &[f64],
        v: &[f64],
        wear: &[[f64; 2]; 2],
        acc: &mut [f64],
    ) -> Result<Outputs, String> {
        self.evaluate_links(time, s, speed, q, v, wear, acc, None)
    }

    /// `evaluate`, also collecting each contact's linearised lateral creep damping into
    /// `links` (cleared first) when given.
    #[allow(clippy::too_many_arguments)]
    pub fn evaluate_links(
        &self,
        time: f64,
        s: f64,
        speed: f64,
        q: &[f64],
        v: &[f64],
        wear: &[[f64; 2]; 2],
        acc: &mut [f64],
        mut links: Option<&mut Vec<CreepLink>>,
    ) -> Result<Outputs, String> {
        if let Some(l) = links.as_deref_mut() {
            l.clear();
        }
        if let Some(i) = first_non_finite(q).or_else(|| first_non_finite(v).map(|i| q.len() + i)) {
            return Err(format!("state is not finite (entry {i}) at t = {time} s, s = {s} m"));
        }
        let p = &self.params;
        let veh = &p.vehicle;
        let (qv, qt) = q.split_at(NDOF);
        let (vv, vt) = v.split_at(NDOF);
        let mut f = [0.0; NDOF];
        let offsets = self.frame_offsets(s, speed);
        suspension_forces(&self.connections, qv, vv, &offsets, &mut f);
        // Frame loads: gravity's and the centrifugal share in the canted, curving frame, and
        // the yaw inertia of the frame's turning rate V^2 dkappa/ds.
        let here = self.route.at(s);
        let pos = [s, s, s + veh.wheelset_offset(0), s + veh.wheelset_offset(1)];
        let masses = veh.body_masses();
        for body in 0..4 {
            let tp = self.route.at(pos[body]);
            let (ay, az) = frame_acceleration(p.gravity, speed, tp.curvature, tp.cant);
            vehicle::add_body_force(
                body,
                [masses[body] * ay, masses[body] * az, 0.0, 0.0, 0.0],
                &mut f,
            );
        }
        let yaw_acc = |s: f64| speed * speed * self.route.at(s).curvature_rate;
        f[vehicle::WT] -= veh.bogie_yaw_inertia * yaw_acc(s);
        for i in 0..2 {
            f[ww(i)] -= veh.wheelset_yaw_inertia * yaw_acc(pos[2 + i]);
        }
        let ext = &self.inputs.carbody;
        // External loads on the carbody at its centre of gravity (inputs; skipped at zero so
        // that the design case stays bit-identical).
        for (d, x) in [
            (vehicle::YC, ext.lateral),
            (vehicle::ZC, ext.vertical),
            (vehicle::RC, ext.roll_moment),
        ] {
            if x != 0.0 {
                f[d] += x;
            }
        }
        // Wheel-rail contact: the rails with the irregularities (the deflection outputs read
        // the track's own motion).
        let track_rails = self.track.rail_under_wheels(qt, vt);
        let rails = self.rails_under_wheels(s, speed, qt, vt);
        let mut forces: WheelForces = [[WheelRailForce::default(); 2]; 2];
        let mut out = Outputs {
            time,
            s,
            speed,
            curvature: here.curvature,
            cant: here.cant,
            carbody: [qv[vehicle::YC], qv[vehicle::ZC], qv[vehicle::RC]],
            bogie: [
                qv[vehicle::YT],
                qv[vehicle::ZT],
                qv[vehicle::RT],
                qv[vehicle::PT],
                qv[vehicle::WT],
            ],
            ..Default::default()
        };
        let v_ref = speed.max(p.contact.creep_speed_floor);
        let e_star = p.contact.shear_modulus / (1.0 - p.contact.poisson);
        let q_static = p.static_wheel_load();
        // Friction coefficient on each rail: the input factor times f (x 1.0 is exact).
        let friction = self.inputs.friction_factor.map(|k| p.contact.friction * k);
        for i in 0..2 {
            self.check_covered(i, time, s, qv, &rails[i])?;
            let wc = self.wheelset_contact(i, qv, &rails[i], &wear[i]);
            let kappa = self.route.at(pos[2 + i]).curvature;
            let omega = speed / veh.wheel_radius + vv[sw(i)];
            let torque = self.inputs.brake_torque[i];
            if torque != 0.0 && omega <= 0.0 {
                // A brake torque beyond the adhesion limit sum f N r stops the wheelset's
                // rotation; the model has no sliding-wheel (locked) state: refused, not run on.
                return Err(format!(
                    "wheelset {} stopped rolling (angular velocity {omega} rad/s) under the brake torque {torque} N m at t = {time} s, s = {s} m: the torque exceeds the adhesion limit of its wheels (a locked, sliding wheelset is not modelled)",
                    i + 1
                ));
            }
            let mut gen = [0.0; 5];
            let mut spin_torque = 0.0;
            let mut in_contact = 0;
            for side in 0..2 {
                let sgn = side_sign(side);
                let rail = &rails[i][side];
                let wo = &mut out.wheels[2 * i + side];
                let mut fr = WheelRailForce::default();
                for (j, cp) in wc.geo.wheels[side].valid().iter().enumerate() {
                    let (sd, cd) = cp.contact_angle.sin_cos();
                    let r = cp.rolling_radius;
                    let (yk, zk) = self.arm(side, cp, wc.geo.roll);
                    // Lateral and vertical velocity of the wheel's contact point relative to the
                    // rail head (track frame), from the wheelset's lateral, vertical and roll
                    // motion.
                    let v_lat = vv[yw(i)] - zk * vv[rw(i)] - rail.velocity.lateral;
                    let v_vert = vv[zw(i)] + yk * vv[rw(i)] - rail.velocity.vertical;
                    // Normal load, eq. (1), with Hunt and Crossley's damping where set: the rate
                    // of the approach is that velocity along -n (the approach's gradient); the
                    // material's flow through the contact does not change the approach.
                    let elastic =
                        hertz_normal_load(p.contact.hertz_coefficient, wc.approach[side][j]);
                    let pn = if p.contact.normal_damping > 0.0 {
                        hunt_crossley(
                            elastic,
                            p.contact.normal_damping,
                            sgn * sd * v_lat + cd * v_vert,
                        )
                    } else {
                        elastic
                    };
                    // Slip velocity of the wheel's contact point relative to the rail (track
                    // frame): rolling in the turning frame V (1 - kappa y), relative yaw rate,
                    // spin, the motion above, and the yaw of the rolling direction.
                    let slip_x =
                        speed * (1.0 - kappa * (qv[yw(i)] + yk)) - vv[ww(i)] * yk - omega * r;
                    let slip_y = v_lat - omega * r * qv[ww(i)];
                    let slip_z = v_vert;
                    // Normal n (rail to wheel) and lateral tangent tau of the contact plane.
                    let n = [0.0, -sgn * sd, -cd];
                    let tau = [0.0, cd, -sgn * sd];
                    // Spin: wheelset angular velocity (roll, -Omega about Y, absolute yaw rate)
                    // along the axis m = x * tau = -n that completes (x, tau, m) to Kalker's
                    // right-handed contact frame (Kalker 1990, sec. 1.2; slip of the wheel,
                    // body 1, relative to the rail); the spin moment acts about m. The spin then
                    // pushes a coned wheel towards its cone's apex (outwards), against the
                    // gravitational stiffness, as Wickens 2003 (sec. 2.5) describes.
                    let w_abs = [vv[rw(i)], -omega, vv[ww(i)] + speed * kappa];
                    let creep = Creepage {
                        long: slip_x / v_ref,
                        lat: (slip_y * tau[1] + slip_z * tau[2]) / v_ref,
                        spin: -(w_abs[1] * n[1] + w_abs[2] * n[2]) / v_ref,
                    };
                    let el = hertz_ellipse(cp.curvature_a, cp.curvature_b, pn, e_star);
                    let cf = shen_hedrick_elkins(
                        &el,
                        pn,
                        &creep,
                        p.contact.shear_modulus,
                        p.contact.poisson,
                        friction[side],
                    );
                    if let Some(l) = links.as_deref_mut() {
                        if pn > 0.0 {
                            // Tangent damping of the lateral creep force in the lateral slip
                            // velocity: forward difference of SHE in the lateral creepage.
                            let d = 1e-7;
                            let bumped = Creepage { lat: creep.lat + d, ..creep };
                            let cb = shen_hedrick_elkins(
                                &el,
                                pn,
                                &bumped,
                                p.contact.shear_modulus,
                                p.contact.poisson,
                                friction[side],
                            );
                            let c = (-(cb.lat - cf.lat) / d / v_ref).max(0.0);
                            l.push(CreepLink {
                                wheel: 2 * i + side,
                                veh: [
                                    (yw(i), tau[1]),
                                    (zw(i), tau[2]),
                                    (rw(i), -zk * tau[1] + yk * tau[2]),
                                ],
                                tau: [tau[1], tau[2]],
                                c,
                                slip: slip_y * tau[1]
                                    + slip_z * tau[2]
                                    + (omega * r * qv[ww(i)]) * tau[1],
                            });
                        }
                    }
                    // Force on the wheel and its generalised forces about the wheelset centre.
                    let fw = [cf.long, pn * n[1] + cf.lat * tau[1], pn * n[2] + cf.lat * tau[2]];
                    let g = generalised(fw, [0.0, yk, zk]);
                    for c in 0..5 {
                        gen[c] += g[c];
                    }
                    gen[4] -= cf.spin_moment * n[2];
                    spin_torque -= g[3] - cf.spin_moment * n[1];
                    let (vert, lat) = eq2_rail_forces(pn, -cf.lat, cp.contact_angle, sgn);
                    fr.vertical += vert;
                    fr.lateral += lat;
                    // `rail_y` is outward from the rail profile's origin (its centre line): the
                    // lever arm e of Fig. 5 in the track frame is m rail_y.
                    fr.contact_offset += vert * sgn * cp.rail_y;
                    wo.arm_moment += -yk * vert + zk * lat;
                    wo.normal_load += pn;
                    if pn > 0.0 {
                        wo.contacts += 1;
                    }
                    if j == 0 {
                        wo.creepage_long = creep.long;
                        wo.creepage_lat = creep.lat;
                        wo.creepage_spin = creep.spin;
                        wo.contact_angle = cp.contact_angle;
                        wo.rolling_radius = r;
                        wo.wheel_contact_y = cp.wheel_y;
                        wo.rail_contact_y = cp.rail_y;
                        wo.contact_arm_y = yk;
                        wo.contact_arm_z = zk;
                        wo.semi_axis_a = el.a;
                        wo.semi_axis_b = el.b;
                    } else {
                        wo.flange_normal_load += pn;
                    }
                    wo.long_creep_force += cf.long;
                    wo.lat_creep_force += cf.lat;
                    wo.spin_moment += cf.spin_moment;
                }
                if fr.vertical.abs() > 0.0 {
                    fr.contact_offset /= fr.vertical;
                }
                in_contact += wo.contacts;
                wo.vertical_load = fr.vertical;
                wo.lateral_force = fr.lateral;
                wo.derailment_quotient =
                    if fr.vertical > 0.0 { sgn * fr.lateral / fr.vertical } else { 0.0 };
                wo.unloading_ratio = (q_static - fr.vertical) / q_static;
                wo.rail_vertical = track_rails[i][side].offset.vertical;
                wo.rail_lateral = track_rails[i][side].offset.lateral;
                forces[i][side] = fr;
            }
            if in_contact == 0 {
                // A contact at the flange root or flange (contact angle beyond any tread's): the
                // known limit of hard two-point flange contact (README).
                let at_flange = wc
                    .geo
                    .wheels
                    .iter()
                    .flat_map(|w| w.valid())
                    .any(|cp| cp.contact_angle > crate::geometry::hybrid::FLANGE_CONTACT_ANGLE);
                let hint = if at_flange {
                    let damping = match p.contact.normal_damping {
                        a if a > 0.0 => format!("the contact damping contact.normal_damping is {a} s/m here"),
                        _ => "Hunt and Crossley's contact damping (contact.normal_damping, e.g. 1 s/m) steadies it in many such cases".to_string(),
                    };
                    format!(
                        "; the wheelset was at the flange, where in hard two-point contact (sharp curves, high friction \
                         or cant deficiency) its load can swing between the flange root and the flank across the \
                         near-conformal arc between them, which single-point Hertz contacts represent poorly: a known \
                         limit that a smaller step does not remove; {damping} (README, Robustness)"
                    )
                } else {
                    String::new()
                };
                return Err(format!(
                    "wheelset {} lost contact on both wheels at t = {time} s, s = {s} m (lateral {} m){hint}",
                    i + 1,
                    qv[yw(i)]
                ));
            }
            let ws = vehicle::wheelset(i);
            vehicle::add_body_force(ws, gen, &mut f);
            f[sw(i)] += spin_torque;
            // The brake torque (input) against the rolling: -T on the spin DOF (x - 0.0 = x).
            f[sw(i)] -= self.inputs.brake_torque[i];
            out.wheelsets[i] = WheelsetOutput {
                lateral: qv[yw(i)],
                attack_angle: -qv[ww(i)],
                roll: qv[rw(i)],
                vertical: qv[zw(i)],
                spin_rate: vv[sw(i)],
                track_lateral_force: forces[i][0].lateral + forces[i][1].lateral,
            };
            if qv[yw(i)].abs() > 0.1 {
                return Err(format!(
                    "wheelset {} diverged: lateral displacement {} m at t = {time} s, s = {s} m",
                    i + 1,
                    qv[yw(i)]
                ));
            }
        }
        for d in 0..NDOF {
            acc[d] = f[d] / self.mass[d];
        }
        self.track.accelerations(qt, vt, &forces, &mut acc[NDOF..]);
        out.rail_forces = forces;
        if let Some(d) = first_non_finite(acc) {
            return Err(format!(
                "acceleration of DOF {d} is not finite at t = {time} s, s = {s} m"
            ));
        }
        Ok(out)
    }

    /// out += scale M^-1 g for a creep link (g = b, its generalised force direction): the
    /// wheelset entries over their masses, the rail heads' through `rail_response`.
    pub fn add_link_response(&self, link: &CreepLink, scale: f64, out: &mut [f64]) {
        self.add_links_response([(link, scale)], out);
    }

    /// out += sum over the (link, scale) terms of scale M^-1 g (`add_link_response` for each): the
    /// rail heads' parts are first summed per response column, then added over the column's
    /// nonzero entries only (`rail_response_runs`).
    pub fn add_links_response<'a>(
        &self,
        terms: impl IntoIterator<Item = (&'a CreepLink, f64)>,
        out: &mut [f64],
    ) {
        let mut column = [0.0; 8];
        for (link, sc) in terms {
            for &(d, b) in &link.veh {
                out[d] += sc * b / self.mass[d];
            }
            column[2 * link.wheel] -= sc * link.tau[0];
            column[2 * link.wheel + 1] -= sc * link.tau[1];
        }
        let track = &mut out[NDOF..];
        for ((resp, runs), &t) in
            self.rail_response.iter().zip(&self.rail_response_runs).zip(&column)
        {
            if t == 0.0 {
                continue;
            }
            for run in runs {
                for (o, r) in track[run.clone()].iter_mut().zip(&resp[run.clone()]) {
                    *o += t * r;
                }
            }
        }
    }

    /// The lateral slip velocity b^T v of a link for the vehicle velocities v and the rail
    /// motion `rails` read from the track at the same velocities.
    pub fn link_slip(&self, link: &CreepLink, v: &[f64], rails: &[[RailMotion; 2]; 2]) -> f64 {
        let head = rails[link.wheel / 2][link.wheel % 2].velocity;
        link.veh.iter().map(|&(d, b)| b * v[d]).sum::<f64>()
            - link.tau[0] * head.lateral
            - link.tau[1] * head.vertical
    }

    /// b_a^T M^-1 g_b: the slip velocity of link a per unit impulse of link b's force.
    pub fn link_coupling(&self, a: &CreepLink, b: &CreepLink) -> f64 {
        let mut x = 0.0;
        for &(da, ca) in &a.veh {
            for &(db, cb) in &b.veh {
                if da == db {
                    x += ca * cb / self.mass[da];
                }
            }
        }
        if !self.rail_response.is_empty() {
            for (ia, ta) in a.tau.iter().enumerate() {
                for (ib, tb) in b.tau.iter().enumerate() {
                    x += ta * tb * self.rail_cross[2 * a.wheel + ia][2 * b.wheel + ib];
                }
            }
        }
        x
    }

    /// Vehicle accelerations only (track state held), for Jacobians and the quasi-static solver.
    pub fn vehicle_acc(
        &self,
        s: f64,
        speed: f64,
        q: &[f64],
        v: &[f64],
        wear: &[[f64; 2]; 2],
    ) -> Result<[f64; NDOF], String> {
        let mut acc = vec![0.0; q.len()];
        self.evaluate(0.0, s, speed, q, v, wear, &mut acc)?;
        let mut out = [0.0; NDOF];
        out.copy_from_slice(&acc[..NDOF]);
        Ok(out)
    }

    /// The internal step (s): from the highest natural frequency of the assembled system,
    /// omega^2 <= omega_vehicle^2 + omega_track^2 + omega_rail^2 (Weyl's inequality for the sum
    /// of the stiffness operators: the vehicle's with the linearised Hertz springs to ground,
    /// the track's own, and the Hertz springs' rail side, k_H times the rail's point inertance),
    /// and the fastest damping rate c <= c_vehicle + c_track + c_rail (creep and suspension,
    /// the track's own, the creep's rail side; Weyl alike), times `solver.step_safety`:
    /// the limit 2 / (sqrt(omega^2 + c^2) + c) of Zhai's method (psi = phi = 1/2), which meets
    /// the undamped limit omega dt = 2 (the central difference) and the pure damper's
    /// c dt = 1 (the velocity update is then the second-order Adams-Bashforth formula). Below
    /// a safety of 0.9 the scheme is stable for every damping ratio (the amplification
    /// matrix's spectral radius, a test). The central difference's own damped limit
    /// 2 / (sqrt(omega^2 + c^2/4) + c/2) (used before) is not: with Zhai's velocity update it
    /// is unstable from damping ratios near 0.5 at a safety of 0.6.
    pub fn stable_step(
        &self,
        s: f64,
        speed: f64,
        q: &[f64],
        v: &[f64],
        wear: &[[f64; 2]; 2],
    ) -> Result<f64, String> {
        // The base evaluation: accelerations for the differences, loads for the contact damping.
        let mut acc0 = vec![0.0; q.len()];
        let out0 = self.evaluate(0.0, s, speed, q, v, wear, &mut acc0)?;
        let a0 = &acc0[..NDOF];
        let mut kq = nalgebra::DMatrix::<f64>::zeros(NDOF, NDOF);
        let mut cv = nalgebra::DMatrix::<f64>::zeros(NDOF, NDOF);
        for j in 0..NDOF {
            let hq = 1e-8;
            let mut qp = q.to_vec();
            qp[j] += hq;
            let aq = self.vehicle_acc(s, speed, &qp, v, wear)?;
            let hv = 1e-6;
            let mut vp = v.to_vec();
            vp[j] += hv;
            let av = self.vehicle_acc(s, speed, q, &vp, wear)?;
            for i in 0..NDOF {
                kq[(i, j)] = -(aq[i] - a0[i]) / hq * self.mass[i];
                cv[(i, j)] = -(av[i] - a0[i]) / hv * self.mass[i];
            }
        }
        let scaled = |m: &nalgebra::DMatrix<f64>| {
            let mut s = nalgebra::DMatrix::<f64>::zeros(NDOF, NDOF);
            for i in 0..NDOF {
                for j in 0..NDOF {
                    s[(i, j)] =
                        0.5 * (m[(i, j)] + m[(j, i)]) / (self.mass[i] * self.mass[j]).sqrt();
                }
            }
            s.symmetric_eigenvalues().iter().cloned().fold(0.0f64, f64::max)
        };
        // The wheel-rail coupling's rail side: the Hertz and creep rates of each wheel (half of
        // its wheelset's diagonal terms) times the rail's point inertance under it.
        let (mut w2_rail, mut c_rail) = (0.0f64, 0.0f64);
        for i in 0..2 {
            for side in 0..2 {
                let [il, iv] = self.rail_inertance[i][side];
                let (ky, kz) = (0.5 * kq[(yw(i), yw(i))], 0.5 * kq[(zw(i), zw(i))]);
                let (cy, cz) = (0.5 * cv[(yw(i), yw(i))], 0.5 * cv[(zw(i), zw(i))]);
                w2_rail = w2_rail.max(ky.abs() * il + kz.abs() * iv);
                c_rail = c_rail.max(cy.abs() * il + cz.abs() * iv);
            }
        }
        let w2 = scaled(&kq) + self.track.max_circular_frequency().powi(2) + w2_rail;
        // Hunt and Crossley's normal damping 3/2 alpha P_j along each contact's normal n_j on the
        // rail side (explicit also with the implicit creep update): the rate 3/2 alpha P_j
        // (cos^2 delta_j i_v + sin^2 delta_j i_l) with the rail's point inertances, at the
        // primary contact's angle for the primary's load and bounded by max(i_l, i_v) for the
        // wheel's other contacts (the tread's normal is nearly vertical, and the rail head is
        // lighter laterally: the bound with max(i_l, i_v) for all made the main job 30 % slower).
        let alpha = self.params.contact.normal_damping;
        let mut c_normal_rail = 0.0f64;
        if alpha > 0.0 {
            for i in 0..2 {
                for side in 0..2 {
                    let [il, iv] = self.rail_inertance[i][side];
                    let w = &out0.wheels[2 * i + side];
                    let (sd, cd) = w.contact_angle.sin_cos();
                    let primary =
                        (w.normal_load - w.flange_normal_load) * (cd * cd * iv + sd * sd * il);
                    c_normal_rail = c_normal_rail
                        .max(1.5 * alpha * (primary + w.flange_normal_load * il.max(iv)));
                }
            }
        }
        // With the implicit creep update the rail side of the creep damping is unconditionally
        // stable (implicit Euler on the slip velocity) and leaves the step.
        let c = scaled(&cv)
            + self.track.max_damping_rate()
            + c_normal_rail
            + if self.params.solver.implicit_creep > 0.5 { 0.0 } else { c_rail };
        let limit = zhai_step_limit(w2, c);
        if !limit.is_finite() || limit <= 0.0 {
            return Err(format!("no stable step: omega^2 = {w2}, damping rate = {c}"));
        }
        Ok(self.params.solver.step_safety * limit)
    }

    /// Conservative energy (J): kinetic, suspension, Hertz (2/5 C_H pen^(5/2)), the frame
    /// load's potential -m (a_y y + a_z z) at the current frame accelerations, and the track's
    /// `mechanical_energy`.
    pub fn energy(&self, s: f64, speed: f64, q: &[f64], v: &[f64], wear: &[[f64; 2]; 2]) -> f64 {
        let (qv, qt) = q.split_at(NDOF);
        let (vv, vt) = v.split_at(NDOF);
        let mut e: f64 = self.mass.iter().zip(vv).map(|(m, w)| 0.5 * m * w * w).sum();
        e += suspension_energy(&self.connections, qv, &self.frame_offsets(s, speed));
        let masses = self.params.vehicle.body_masses();
        let ys = [qv[vehicle::YC], qv[vehicle::YT], qv[yw(0)], qv[yw(1)]];
        let zs = [qv[vehicle::ZC], qv[vehicle::ZT], qv[zw(0)], qv[zw(1)]];
        let tp = self.route.at(s);
        let (ay, az) = frame_acceleration(self.params.gravity, speed, tp.curvature, tp.cant);
        for b in 0..4 {
            e -= masses[b] * (ay * ys[b] + az * zs[b]);
        }
        e += self.track.mechanical_energy(qt, vt);
        let rails = self.rails_under_wheels(s, speed, qt, vt);
        for i in 0..2 {
            let wc = self.wheelset_contact(i, qv, &rails[i], &wear[i]);
            for side in 0..2 {
                for j in 0..wc.geo.wheels[side].valid().len() {
                    let pen = wc.approach[side][j];
                    if pen > 0.0 {
                        e += 0.4 * self.params.contact.hertz_coefficient * pen * pen * pen.sqrt();
                    }
                }
            }
        }
        e
    }
}

/// The step limit of Zhai's method (psi = phi = 1/2) for the highest squared circular
/// frequency `w2` (1/s^2) and the fastest damping rate `c` (1/s): 2 / (sqrt(w2 + c^2) + c).
pub fn zhai_step_limit(w2: f64, c: f64) -> f64 {
    2.0 / ((w2 + c * c).sqrt() + c)
}

/// -1 for the left side (index 0), +1 for the right (the geometry's side sign).
pub use crate::geometry::placement::side_sign;
