//! The assembled system: vehicle, contacts and track; its accelerations, outputs, energy and
//! stable step.

mod contact_forces;

use super::inputs::ExternalInputs;
use super::outputs::Outputs;
use super::params::Params;
use crate::geometry::{
    ContactGeometry, ContactPoint, WheelsetGeometry, WheelsetPose, MAX_CONTACTS,
};
use crate::track::irregularity::source::TrackIrregularity;
use crate::track::irregularity::RailOffsets;
use crate::track::route::Route;
use crate::track::{RailMotion, TrackModel, WheelForces, WheelRailForce};
use crate::vehicle::{
    self, frame_acceleration, rw, suspension_energy, suspension_forces, ww, yw, zw, Connection,
    FrameOffset, NDOF,
};
use contact_forces::{ContactConstants, Evaluation, WheelsetRails};
use std::sync::Arc;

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

/// `out += t r` entry by entry. Compiled also for AVX2 (no FMA: bit-identical on every CPU).
#[multiversion::multiversion(targets("x86_64+avx2"))]
fn add_scaled(t: f64, r: &[f64], out: &mut [f64]) {
    for (o, r) in out.iter_mut().zip(r) {
        *o += t * r;
    }
}

/// The index ranges of the nonzero entries of `x`.
pub(super) fn nonzero_runs(x: &[f64]) -> Vec<std::ops::Range<usize>> {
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
        self.with_irregularity(s, speed, self.track.rail_under_wheels(qt, vt))
    }

    /// [`Self::rails_under_wheels`] from the track's own motion under the wheels, `rails`
    /// (`TrackModel::rail_under_wheels`), when the caller has it already.
    pub fn with_irregularity(
        &self,
        s: f64,
        speed: f64,
        mut rails: [[RailMotion; 2]; 2],
    ) -> [[RailMotion; 2]; 2] {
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
        links: Option<&mut Vec<CreepLink>>,
    ) -> Result<Outputs, String> {
        self.evaluate_parts(time, s, speed, q, v, wear, acc, links, true)
    }

    /// `evaluate_links` without the track's accelerations (`acc`'s track entries are left as
    /// they are): for the Newmark track integrator, which solves for them itself.
    #[allow(clippy::too_many_arguments)]
    pub fn evaluate_vehicle_links(
        &self,
        time: f64,
        s: f64,
        speed: f64,
        q: &[f64],
        v: &[f64],
        wear: &[[f64; 2]; 2],
        acc: &mut [f64],
        links: Option<&mut Vec<CreepLink>>,
    ) -> Result<Outputs, String> {
        self.evaluate_parts(time, s, speed, q, v, wear, acc, links, false)
    }

    /// `evaluate_links` (`track` true) or `evaluate_vehicle_links` (false) at the state `st`,
    /// the accelerations into `st.a`.
    pub fn evaluate_state(
        &self,
        st: &mut super::SimState,
        links: Option<&mut Vec<CreepLink>>,
        track: bool,
    ) -> Result<Outputs, String> {
        self.evaluate_parts(
            st.time,
            st.s,
            st.speed,
            &st.q,
            &st.v,
            &st.wear_depth,
            &mut st.a,
            links,
            track,
        )
    }

    #[allow(clippy::too_many_arguments)]
    fn evaluate_parts(
        &self,
        time: f64,
        s: f64,
        speed: f64,
        q: &[f64],
        v: &[f64],
        wear: &[[f64; 2]; 2],
        acc: &mut [f64],
        mut links: Option<&mut Vec<CreepLink>>,
        track_acc: bool,
    ) -> Result<Outputs, String> {
        if let Some(l) = links.as_deref_mut() {
            l.clear();
        }
        if let Some(i) = first_non_finite(q).or_else(|| first_non_finite(v).map(|i| q.len() + i)) {
            return Err(format!("state is not finite (entry {i}) at t = {time} s, s = {s} m"));
        }
        let (qv, qt) = q.split_at(NDOF);
        let (vv, vt) = v.split_at(NDOF);
        let mut f = self.vehicle_loads(s, speed, qv, vv);
        // Wheel-rail contact: the rails with the irregularities (the deflection outputs read
        // the track's own motion).
        let track_rails = self.track.rail_under_wheels(qt, vt);
        let rails = self.with_irregularity(s, speed, track_rails);
        let mut forces: WheelForces = [[WheelRailForce::default(); 2]; 2];
        let here = self.route.at(s);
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
        let p = &self.params;
        let constants = ContactConstants {
            v_ref: speed.max(p.contact.creep_speed_floor),
            e_star: p.contact.shear_modulus / (1.0 - p.contact.poisson),
            q_static: p.static_wheel_load(),
            // Friction coefficient on each rail: the input factor times f (x 1.0 is exact).
            friction: self.inputs.friction_factor.map(|k| p.contact.friction * k),
        };
        for i in 0..2 {
            let at = Evaluation { time, s, speed, qv, vv };
            let wheels = WheelsetRails { rails: &rails[i], track: &track_rails[i] };
            forces[i] = self.wheelset_loads(
                i,
                &at,
                &wheels,
                &wear[i],
                &constants,
                &mut out,
                &mut f,
                links.as_deref_mut(),
            )?;
        }
        for d in 0..NDOF {
            acc[d] = f[d] / self.mass[d];
        }
        if track_acc {
            self.track.accelerations(qt, vt, &forces, &mut acc[NDOF..]);
        }
        out.rail_forces = forces;
        if let Some(d) = first_non_finite(acc) {
            return Err(format!(
                "acceleration of DOF {d} is not finite at t = {time} s, s = {s} m"
            ));
        }
        Ok(out)
    }

    /// The vehicle's generalised forces without the wheel-rail contact: the suspension, the
    /// frame loads (gravity's and the centrifugal share in the canted, curving frame, the yaw
    /// inertia of the frame's turning rate V^2 dkappa/ds) and the inputs' loads on the carbody.
    fn vehicle_loads(&self, s: f64, speed: f64, qv: &[f64], vv: &[f64]) -> [f64; NDOF] {
        let p = &self.params;
        let veh = &p.vehicle;
        let mut f = [0.0; NDOF];
        let offsets = self.frame_offsets(s, speed);
        suspension_forces(&self.connections, qv, vv, &offsets, &mut f);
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
        f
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
                add_scaled(t, &resp[run.clone()], &mut track[run.clone()]);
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

    /// The rail heads' inertances of the explicit track for [`Self::link_coupling_with`]
    /// (None: a track without DOFs).
    pub fn rail_cross(&self) -> Option<&[[f64; 8]; 8]> {
        if self.rail_response.is_empty() {
            None
        } else {
            Some(&self.rail_cross)
        }
    }

    /// The implicit creep update's slips at the end of a step h (`Simulation::substep`):
    /// (I + h A C) s+ = B^T v with A_ab = [`Self::link_coupling_with`] (the rail heads'
    /// inertances `cross`: the explicit track's [`Self::rail_cross`] or the Newmark track's
    /// effective ones) and v the predicted velocities at route position s.
    pub fn solve_link_slips(
        &self,
        links: &[CreepLink],
        (s, speed): (f64, f64),
        (q, v): (&[f64], &[f64]),
        h: f64,
        cross: Option<&[[f64; 8]; 8]>,
    ) -> Result<nalgebra::DVector<f64>, String> {
        let n = links.len();
        let mut sys = nalgebra::DMatrix::<f64>::identity(n, n);
        let mut rhs = nalgebra::DVector::<f64>::zeros(n);
        // Only the heads' velocities enter the slips (the offsets' q is immaterial).
        let rails = self.rails_under_wheels(s, speed, &q[NDOF..], &v[NDOF..]);
        for (r, la) in links.iter().enumerate() {
            rhs[r] = self.link_slip(la, v, &rails);
            for (c, lb) in links.iter().enumerate() {
                sys[(r, c)] += h * self.link_coupling_with(la, lb, cross) * lb.c;
            }
        }
        sys.lu()
            .solve(&rhs)
            .ok_or_else(|| "implicit creep update: singular slip system".to_string())
    }

    /// b_a^T M^-1 g_b: the slip velocity of link a per unit impulse of link b's force, with
    /// the rail heads' inertances `cross` (rows and columns as `rail_cross`; None: a track
    /// without DOFs).
    pub fn link_coupling_with(
        &self,
        a: &CreepLink,
        b: &CreepLink,
        cross: Option<&[[f64; 8]; 8]>,
    ) -> f64 {
        let mut x = 0.0;
        for &(da, ca) in &a.veh {
            for &(db, cb) in &b.veh {
                if da == db {
                    x += ca * cb / self.mass[da];
                }
            }
        }
        if let Some(cross) = cross {
            for (ia, ta) in a.tau.iter().enumerate() {
                for (ib, tb) in b.tau.iter().enumerate() {
                    x += ta * tb * cross[2 * a.wheel + ia][2 * b.wheel + ib];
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
