//! The internal step's bound for the explicit scheme (`Model::stable_step`) and its pieces
//! (`StepLimitParts`): what the vehicle, the track and the wheel-rail coupling each allow.

use super::system::{zhai_step_limit, Model};
use crate::vehicle::{yw, zw, NDOF};

impl Model {
    /// The pieces of the internal step's bound at a state (see [`Self::stable_step`]): the
    /// vehicle's stiffness and damping (finite differences of its accelerations; the Hertz
    /// springs to ground), the track's bounds and, per wheel, the rates whose rail side the
    /// rail head's point inertance scales.
    pub fn step_limit_parts(
        &self,
        s: f64,
        speed: f64,
        q: &[f64],
        v: &[f64],
        wear: &[[f64; 2]; 2],
    ) -> Result<StepLimitParts, String> {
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
        let mut parts = StepLimitParts {
            vehicle_w2: scaled(&kq),
            vehicle_c: scaled(&cv),
            track_w2: self.track.max_circular_frequency().powi(2),
            track_c: self.track.max_damping_rate(),
            normal_damping: self.params.contact.normal_damping,
            implicit_creep: self.params.solver.implicit_creep > 0.5,
            safety: self.params.solver.step_safety,
            ..Default::default()
        };
        for i in 0..2 {
            for side in 0..2 {
                let w = 2 * i + side;
                parts.hertz[w] = [0.5 * kq[(yw(i), yw(i))], 0.5 * kq[(zw(i), zw(i))]];
                parts.creep[w] = [0.5 * cv[(yw(i), yw(i))], 0.5 * cv[(zw(i), zw(i))]];
                let o = &out0.wheels[w];
                parts.loads[w] =
                    [o.normal_load - o.flange_normal_load, o.contact_angle, o.flange_normal_load];
            }
        }
        Ok(parts)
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
        let parts = self.step_limit_parts(s, speed, q, v, wear)?;
        let [[a, b], [c, d]] = self.rail_inertance;
        let (w2, c) = parts.bounds(&[a, b, c, d], true);
        let limit = zhai_step_limit(w2, c);
        if !limit.is_finite() || limit <= 0.0 {
            return Err(format!("no stable step: omega^2 = {w2}, damping rate = {c}"));
        }
        Ok(parts.safety * limit)
    }
}

/// The pieces of the internal step's bound (`Model::step_limit_parts`): what the vehicle, the
/// track and the wheel-rail coupling each contribute. Wheels are indexed 2 i + side.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepLimitParts {
    /// Largest eigenvalues of the vehicle's mass-scaled stiffness (1/s^2, with the linearised
    /// Hertz springs to ground) and damping (1/s, suspension and creep).
    pub vehicle_w2: f64,
    pub vehicle_c: f64,
    /// The track's bounds of its highest squared circular frequency (1/s^2) and fastest
    /// damping rate (1/s).
    pub track_w2: f64,
    pub track_c: f64,
    /// Half the wheelset's lateral and vertical diagonal stiffness (N/m) and damping (N s/m)
    /// per wheel: the Hertz and creep rates the rail head feels.
    pub hertz: [[f64; 2]; 4],
    pub creep: [[f64; 2]; 4],
    /// Per wheel: the primary contact's normal load (N), its contact angle (rad) and the
    /// other contacts' normal load (N), for Hunt and Crossley's damping on the rail side.
    pub loads: [[f64; 3]; 4],
    /// `contact.normal_damping` (s/m), whether the creep's rail side is implicit, and
    /// `solver.step_safety`.
    pub normal_damping: f64,
    pub implicit_creep: bool,
    pub safety: f64,
}

impl StepLimitParts {
    /// The bounds (omega^2, c) of `Model::stable_step` for the rail heads' point inertances
    /// `inertance` (1/kg, lateral and vertical per wheel), with or without the track's own
    /// bounds (`with_track` false: what the vehicle and the contacts alone allow, e.g. when
    /// the track is integrated by an unconditionally stable scheme).
    pub fn bounds(&self, inertance: &[[f64; 2]; 4], with_track: bool) -> (f64, f64) {
        // The wheel-rail coupling's rail side: the Hertz and creep rates of each wheel (half of
        // its wheelset's diagonal terms) times the rail's point inertance under it.
        let (mut w2_rail, mut c_rail) = (0.0f64, 0.0f64);
        for ((&[il, iv], [ky, kz]), [cy, cz]) in inertance.iter().zip(self.hertz).zip(self.creep) {
            w2_rail = w2_rail.max(ky.abs() * il + kz.abs() * iv);
            c_rail = c_rail.max(cy.abs() * il + cz.abs() * iv);
        }
        let (track_w2, track_c) =
            if with_track { (self.track_w2, self.track_c) } else { (0.0, 0.0) };
        let w2 = self.vehicle_w2 + track_w2 + w2_rail;
        // Hunt and Crossley's normal damping 3/2 alpha P_j along each contact's normal n_j on the
        // rail side (explicit also with the implicit creep update): the rate 3/2 alpha P_j
        // (cos^2 delta_j i_v + sin^2 delta_j i_l) with the rail's point inertances, at the
        // primary contact's angle for the primary's load and bounded by max(i_l, i_v) for the
        // wheel's other contacts (the tread's normal is nearly vertical, and the rail head is
        // lighter laterally: the bound with max(i_l, i_v) for all made the main job 30 % slower).
        let alpha = self.normal_damping;
        let mut c_normal_rail = 0.0f64;
        if alpha > 0.0 {
            for (&[il, iv], [primary_load, angle, flange_load]) in inertance.iter().zip(self.loads)
            {
                let (sd, cd) = angle.sin_cos();
                let primary = primary_load * (cd * cd * iv + sd * sd * il);
                c_normal_rail =
                    c_normal_rail.max(1.5 * alpha * (primary + flange_load * il.max(iv)));
            }
        }
        // With the implicit creep update the rail side of the creep damping is unconditionally
        // stable (implicit Euler on the slip velocity) and leaves the step.
        let c = self.vehicle_c
            + track_c
            + c_normal_rail
            + if self.implicit_creep { 0.0 } else { c_rail };
        (w2, c)
    }
}
