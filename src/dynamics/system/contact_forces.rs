//! The wheel-rail forces of the assembled system ([`Model::evaluate_links`]): per wheelset
//! (the checks that refuse a pose, the sums into its generalised forces), per wheel (the
//! forces on the rail, the wheel's outputs) and per contact (eq. 1's normal load, the
//! creepages, Shen-Hedrick-Elkins, the creep link of the implicit update).

use super::{side_sign, CreepLink, Model, WheelsetContact};
use crate::dynamics::outputs::{Outputs, WheelOutput, WheelsetOutput};
use crate::dynamics::wheel_rail::{
    eq2_rail_forces, hertz_ellipse, hertz_normal_load, hunt_crossley, shen_hedrick_elkins,
    CreepForce, Creepage, HertzEllipse,
};
use crate::geometry::ContactPoint;
use crate::track::{RailMotion, WheelRailForce};
use crate::vehicle::{self, generalised, rw, sw, ww, yw, zw, NDOF};

/// The instant and the vehicle's state (positions `qv`, velocities `vv`) of one evaluation.
#[derive(Clone, Copy)]
pub(super) struct Evaluation<'a> {
    pub time: f64,
    /// Bogie position (m) and speed (m/s).
    pub s: f64,
    pub speed: f64,
    pub qv: &'a [f64],
    pub vv: &'a [f64],
}

/// The rails under one wheelset's wheels: as the contacts see them (with the irregularities)
/// and the track's own motion (the deflection outputs).
pub(super) struct WheelsetRails<'a> {
    pub rails: &'a [RailMotion; 2],
    pub track: &'a [RailMotion; 2],
}

/// The per-evaluation constants of the contact forces.
pub(super) struct ContactConstants {
    /// The speed the creepages divide by (m/s): the speed, at least `creep_speed_floor`.
    pub v_ref: f64,
    /// E* = G / (1 - nu) of the Hertz ellipse (Pa).
    pub e_star: f64,
    /// The static wheel load (N), for the unloading ratio.
    pub q_static: f64,
    /// Friction coefficient on each rail.
    pub friction: [f64; 2],
}

/// Wheelset i at one evaluation: the curvature under it (1/m) and its angular velocity about
/// the axle omega = V / r0 + the spin perturbation (rad/s).
struct WheelsetMotion<'a> {
    i: usize,
    at: Evaluation<'a>,
    kappa: f64,
    omega: f64,
}

/// What a wheelset's contacts add up to: generalised forces about its centre (lateral,
/// vertical, roll, pitch, yaw) and the torque on its spin DOF.
struct WheelsetSums {
    gen: [f64; 5],
    spin_torque: f64,
}

/// One contact point of a wheel on side `side`: the geometry's point at the geometry's roll,
/// and its normal approach (m).
struct ContactAt<'a> {
    side: usize,
    point: &'a ContactPoint,
    roll: f64,
    approach: f64,
}

/// The forces of one contact.
struct ContactForce {
    /// Normal load P (N).
    normal_load: f64,
    creepage: Creepage,
    ellipse: HertzEllipse,
    /// Creep forces on the wheel and the spin moment.
    creep_force: CreepForce,
    /// The contact normal n (rail to wheel, track frame).
    normal: [f64; 3],
    /// The contact's arm from the wheelset centre (lateral, vertical; m).
    arm: (f64, f64),
    /// Generalised forces about the wheelset centre of the force on the wheel.
    generalised: [f64; 5],
    link: Option<CreepLink>,
}

impl Model {
    /// The contact forces of wheelset i added to the vehicle's generalised forces `f`, its
    /// wheels' and its own outputs written into `out`; the forces on its two rails returned.
    /// Err when its pose leaves the contact geometry's range, when it stops rolling under a
    /// brake torque, loses contact on both wheels or diverges laterally.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn wheelset_loads(
        &self,
        i: usize,
        at: &Evaluation,
        wheels: &WheelsetRails,
        wear: &[f64; 2],
        constants: &ContactConstants,
        out: &mut Outputs,
        f: &mut [f64; NDOF],
        mut links: Option<&mut Vec<CreepLink>>,
    ) -> Result<[WheelRailForce; 2], String> {
        let Evaluation { time, s, speed, qv, vv } = *at;
        self.check_covered(i, time, s, qv, wheels.rails)?;
        let wc = self.wheelset_contact(i, qv, wheels.rails, wear);
        let motion = WheelsetMotion {
            i,
            at: *at,
            kappa: self.route.at(s + self.params.vehicle.wheelset_offset(i)).curvature,
            omega: speed / self.params.vehicle.wheel_radius + vv[sw(i)],
        };
        let torque = self.inputs.brake_torque[i];
        if torque != 0.0 && motion.omega <= 0.0 {
            // A brake torque beyond the adhesion limit sum f N r stops the wheelset's
            // rotation; the model has no sliding-wheel (locked) state: refused, not run on.
            return Err(format!(
                "wheelset {} stopped rolling (angular velocity {} rad/s) under the brake torque {torque} N m at t = {time} s, s = {s} m: the torque exceeds the adhesion limit of its wheels (a locked, sliding wheelset is not modelled)",
                i + 1,
                motion.omega
            ));
        }
        let mut sums = WheelsetSums { gen: [0.0; 5], spin_torque: 0.0 };
        let mut forces = [WheelRailForce::default(); 2];
        let mut in_contact = 0;
        for (side, fr) in forces.iter_mut().enumerate() {
            let wo = &mut out.wheels[2 * i + side];
            *fr =
                self.wheel_forces(&motion, side, &wc, wheels, constants, &mut sums, wo, &mut links);
            in_contact += wo.contacts;
        }
        let WheelsetSums { gen, spin_torque } = sums;
        if in_contact == 0 {
            return Err(self.lost_contact(i, time, s, qv[yw(i)], &wc));
        }
        let ws = vehicle::wheelset(i);
        vehicle::add_body_force(ws, gen, f);
        f[sw(i)] += spin_torque;
        // The brake torque (input) against the rolling: -T on the spin DOF (x - 0.0 = x).
        f[sw(i)] -= self.inputs.brake_torque[i];
        out.wheelsets[i] = WheelsetOutput {
            lateral: qv[yw(i)],
            attack_angle: -qv[ww(i)],
            roll: qv[rw(i)],
            vertical: qv[zw(i)],
            spin_rate: vv[sw(i)],
            track_lateral_force: forces[0].lateral + forces[1].lateral,
        };
        if qv[yw(i)].abs() > 0.1 {
            return Err(format!(
                "wheelset {} diverged: lateral displacement {} m at t = {time} s, s = {s} m",
                i + 1,
                qv[yw(i)]
            ));
        }
        Ok(forces)
    }

    /// The forces of one wheel's contacts: added to the wheelset's generalised forces and spin
    /// torque (`sums`) and to the wheel's outputs `wo`, its links pushed to `links`; the force
    /// on the rail returned (its `contact_offset` the vertical-load-weighted lever arm).
    #[allow(clippy::too_many_arguments)]
    fn wheel_forces(
        &self,
        m: &WheelsetMotion,
        side: usize,
        wc: &WheelsetContact,
        wheels: &WheelsetRails,
        constants: &ContactConstants,
        sums: &mut WheelsetSums,
        wo: &mut WheelOutput,
        links: &mut Option<&mut Vec<CreepLink>>,
    ) -> WheelRailForce {
        let sgn = side_sign(side);
        let mut fr = WheelRailForce::default();
        for (j, cp) in wc.geo.wheels[side].valid().iter().enumerate() {
            let contact =
                ContactAt { side, point: cp, roll: wc.geo.roll, approach: wc.approach[side][j] };
            let c =
                self.contact_force(m, &contact, &wheels.rails[side], constants, links.is_some());
            if let (Some(l), Some(link)) = (links.as_deref_mut(), c.link) {
                l.push(link);
            }
            let (pn, cf, n, yk, zk) = (c.normal_load, c.creep_force, c.normal, c.arm.0, c.arm.1);
            for k in 0..5 {
                sums.gen[k] += c.generalised[k];
            }
            sums.gen[4] -= cf.spin_moment * n[2];
            sums.spin_torque -= c.generalised[3] - cf.spin_moment * n[1];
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
                wo.creepage_long = c.creepage.long;
                wo.creepage_lat = c.creepage.lat;
                wo.creepage_spin = c.creepage.spin;
                wo.contact_angle = cp.contact_angle;
                wo.rolling_radius = cp.rolling_radius;
                wo.wheel_contact_y = cp.wheel_y;
                wo.rail_contact_y = cp.rail_y;
                wo.contact_arm_y = yk;
                wo.contact_arm_z = zk;
                wo.semi_axis_a = c.ellipse.a;
                wo.semi_axis_b = c.ellipse.b;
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
        let track_rail = &wheels.track[side];
        wo.vertical_load = fr.vertical;
        wo.lateral_force = fr.lateral;
        wo.derailment_quotient =
            if fr.vertical > 0.0 { sgn * fr.lateral / fr.vertical } else { 0.0 };
        wo.unloading_ratio = (constants.q_static - fr.vertical) / constants.q_static;
        wo.rail_vertical = track_rail.offset.vertical;
        wo.rail_lateral = track_rail.offset.lateral;
        fr
    }

    /// One contact's normal load (eq. 1, with Hunt and Crossley's damping where set), its
    /// creepages, Hertz ellipse and Shen-Hedrick-Elkins creep forces, and the generalised
    /// forces about the wheelset centre of the force on the wheel; with `link`, its creep link
    /// for the implicit update (when the contact is closed).
    fn contact_force(
        &self,
        m: &WheelsetMotion,
        c: &ContactAt,
        rail: &RailMotion,
        constants: &ContactConstants,
        link: bool,
    ) -> ContactForce {
        let p = &self.params;
        let (i, qv, vv, speed) = (m.i, m.at.qv, m.at.vv, m.at.speed);
        let (side, cp) = (c.side, c.point);
        let sgn = side_sign(side);
        let v_ref = constants.v_ref;
        let (sd, cd) = cp.contact_angle.sin_cos();
        let r = cp.rolling_radius;
        let (yk, zk) = self.arm(side, cp, c.roll);
        // Lateral and vertical velocity of the wheel's contact point relative to the rail
        // head (track frame), from the wheelset's lateral, vertical and roll motion.
        let v_lat = vv[yw(i)] - zk * vv[rw(i)] - rail.velocity.lateral;
        let v_vert = vv[zw(i)] + yk * vv[rw(i)] - rail.velocity.vertical;
        // Normal load, eq. (1), with Hunt and Crossley's damping where set: the rate of the
        // approach is that velocity along -n (the approach's gradient); the material's flow
        // through the contact does not change the approach.
        let elastic = hertz_normal_load(p.contact.hertz_coefficient, c.approach);
        let pn = if p.contact.normal_damping > 0.0 {
            hunt_crossley(elastic, p.contact.normal_damping, sgn * sd * v_lat + cd * v_vert)
        } else {
            elastic
        };
        // Slip velocity of the wheel's contact point relative to the rail (track frame):
        // rolling in the turning frame V (1 - kappa y), relative yaw rate, spin, the motion
        // above, and the yaw of the rolling direction.
        let (kappa, omega) = (m.kappa, m.omega);
        let slip_x = speed * (1.0 - kappa * (qv[yw(i)] + yk)) - vv[ww(i)] * yk - omega * r;
        let slip_y = v_lat - omega * r * qv[ww(i)];
        let slip_z = v_vert;
        // Normal n (rail to wheel) and lateral tangent tau of the contact plane.
        let n = [0.0, -sgn * sd, -cd];
        let tau = [0.0, cd, -sgn * sd];
        // Spin: wheelset angular velocity (roll, -Omega about Y, absolute yaw rate) along the
        // axis m = x * tau = -n that completes (x, tau, m) to Kalker's right-handed contact
        // frame (Kalker 1990, sec. 1.2; slip of the wheel, body 1, relative to the rail); the
        // spin moment acts about m. The spin then pushes a coned wheel towards its cone's apex
        // (outwards), against the gravitational stiffness, as Wickens 2003 (sec. 2.5) describes.
        let w_abs = [vv[rw(i)], -omega, vv[ww(i)] + speed * kappa];
        let creep = Creepage {
            long: slip_x / v_ref,
            lat: (slip_y * tau[1] + slip_z * tau[2]) / v_ref,
            spin: -(w_abs[1] * n[1] + w_abs[2] * n[2]) / v_ref,
        };
        let el = hertz_ellipse(cp.curvature_a, cp.curvature_b, pn, constants.e_star);
        let she = |creep: &Creepage| {
            shen_hedrick_elkins(
                &el,
                pn,
                creep,
                p.contact.shear_modulus,
                p.contact.poisson,
                constants.friction[side],
            )
        };
        let cf = she(&creep);
        let link = (link && pn > 0.0).then(|| {
            // Tangent damping of the lateral creep force in the lateral slip velocity:
            // forward difference of SHE in the lateral creepage.
            let d = 1e-7;
            let cb = she(&Creepage { lat: creep.lat + d, ..creep });
            let c = (-(cb.lat - cf.lat) / d / v_ref).max(0.0);
            CreepLink {
                wheel: 2 * i + side,
                veh: [(yw(i), tau[1]), (zw(i), tau[2]), (rw(i), -zk * tau[1] + yk * tau[2])],
                tau: [tau[1], tau[2]],
                c,
                slip: slip_y * tau[1] + slip_z * tau[2] + (omega * r * qv[ww(i)]) * tau[1],
            }
        });
        // Force on the wheel and its generalised forces about the wheelset centre.
        let fw = [cf.long, pn * n[1] + cf.lat * tau[1], pn * n[2] + cf.lat * tau[2]];
        ContactForce {
            normal_load: pn,
            creepage: creep,
            ellipse: el,
            creep_force: cf,
            normal: n,
            arm: (yk, zk),
            generalised: generalised(fw, [0.0, yk, zk]),
            link,
        }
    }

    /// The error of a wheelset that lost contact on both wheels (lateral displacement
    /// `lateral`, m), with the known limit of hard two-point flange contact named when a
    /// contact was at the flange root or flange (README).
    fn lost_contact(
        &self,
        i: usize,
        time: f64,
        s: f64,
        lateral: f64,
        wc: &WheelsetContact,
    ) -> String {
        // A contact angle beyond any tread's.
        let at_flange = wc
            .geo
            .wheels
            .iter()
            .flat_map(|w| w.valid())
            .any(|cp| cp.contact_angle > crate::geometry::hybrid::FLANGE_CONTACT_ANGLE);
        let hint = if at_flange {
            let damping = match self.params.contact.normal_damping {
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
        format!(
            "wheelset {} lost contact on both wheels at t = {time} s, s = {s} m (lateral {lateral} m){hint}",
            i + 1
        )
    }
}
