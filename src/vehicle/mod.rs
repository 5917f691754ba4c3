//! The half passenger car of the paper's section 2.2.1 (Figs. 3-4): a half carbody (lateral,
//! vertical, roll; its pitch and yaw held at zero as the paper does), one bogie frame (lateral,
//! vertical, roll, pitch, yaw) and two wheelsets (lateral, vertical, roll, yaw and a spin
//! perturbation), joined by primary and secondary springs and dampers in three directions.
//!
//! Frames (docs/physics.md): X forward, Y right, Z down, rotations right-handed; every body's
//! coordinates are measured in the track frame at its own position along the curve (the frame
//! moves with the vehicle at speed V and yaws with rate V kappa). The displacement of a point at
//! offset r from a body's centre is u + theta x r for small rotations theta = (roll, pitch, yaw).
//! Vertical coordinates are measured from the unloaded nominal pose: the springs carry their
//! static preload at zero deflection; a wheelset's zero is where its wheels just touch.
//! The springs' preloads also enter to second order (geometric stiffness): their arms turn
//! with the bodies and a spring sheared by d_y passes the weight it carries on at its displaced
//! position (end couples -P d_y / 2). Without these terms the lean of the carbody on its
//! secondary suspension would not shift the wheel loads.

use serde::{Deserialize, Serialize};

/// Vehicle parameters (SI). Values and sources: `resources/parameters/default.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct VehicleParams {
    /// Half-carbody mass M_c (kg).
    pub carbody_mass: f64,
    /// Half-carbody roll inertia (kg m^2).
    pub carbody_roll_inertia: f64,
    /// Bogie frame mass (kg) and inertias (kg m^2).
    pub bogie_mass: f64,
    pub bogie_roll_inertia: f64,
    pub bogie_pitch_inertia: f64,
    pub bogie_yaw_inertia: f64,
    /// Wheelset mass (kg) and inertias (kg m^2): roll, spin (about the axle), yaw.
    pub wheelset_mass: f64,
    pub wheelset_roll_inertia: f64,
    pub wheelset_spin_inertia: f64,
    pub wheelset_yaw_inertia: f64,
    /// Primary suspension per axle box: stiffness (N/m) and damping (N s/m) in x, y, z.
    pub primary_kx: f64,
    pub primary_ky: f64,
    pub primary_kz: f64,
    pub primary_cx: f64,
    pub primary_cy: f64,
    pub primary_cz: f64,
    /// Secondary suspension per side: stiffness (N/m) and damping (N s/m) in x, y, z.
    pub secondary_kx: f64,
    pub secondary_ky: f64,
    pub secondary_kz: f64,
    pub secondary_cx: f64,
    pub secondary_cy: f64,
    pub secondary_cz: f64,
    /// Half wheelbase of the bogie (m).
    pub half_wheelbase: f64,
    /// Lateral half-spacing of the primary springs (m).
    pub primary_half_spacing: f64,
    /// Lateral half-spacing of the secondary springs (m).
    pub secondary_half_spacing: f64,
    /// Heights above the rail top (m): carbody and bogie centres of gravity, secondary springs.
    pub carbody_cg_height: f64,
    pub bogie_cg_height: f64,
    pub secondary_height: f64,
    /// Nominal wheel rolling radius r0 (m); the wheelset centre is at this height.
    pub wheel_radius: f64,
}

/// Number of vehicle degrees of freedom.
pub const NDOF: usize = 18;
/// Carbody lateral, vertical, roll.
pub const YC: usize = 0;
pub const ZC: usize = 1;
pub const RC: usize = 2;
/// Bogie lateral, vertical, roll, pitch, yaw.
pub const YT: usize = 3;
pub const ZT: usize = 4;
pub const RT: usize = 5;
pub const PT: usize = 6;
pub const WT: usize = 7;
/// Wheelset i (0 leading, 1 trailing): lateral, vertical, roll, yaw are `4 i + 8 + (0..4)`.
pub const fn yw(i: usize) -> usize {
    8 + 4 * i
}
pub const fn zw(i: usize) -> usize {
    9 + 4 * i
}
pub const fn rw(i: usize) -> usize {
    10 + 4 * i
}
pub const fn ww(i: usize) -> usize {
    11 + 4 * i
}
/// Spin perturbation of wheelset i (rad, positive speeds up the forward rolling).
pub const fn sw(i: usize) -> usize {
    16 + i
}

/// Body index: carbody, bogie, wheelset 0, wheelset 1.
pub const CARBODY: usize = 0;
pub const BOGIE: usize = 1;
pub const fn wheelset(i: usize) -> usize {
    2 + i
}

/// Which DOF of the vector holds each of a body's (lateral, vertical, roll, pitch, yaw);
/// `None` where the paper holds it at zero.
pub fn body_dofs(body: usize) -> [Option<usize>; 5] {
    match body {
        CARBODY => [Some(YC), Some(ZC), Some(RC), None, None],
        BOGIE => [Some(YT), Some(ZT), Some(RT), Some(PT), Some(WT)],
        b => {
            let i = b - 2;
            [Some(yw(i)), Some(zw(i)), Some(rw(i)), None, Some(ww(i))]
        }
    }
}

/// Offsets of a wheelset's local track frame relative to the bogie's (the curving kinematics):
/// the curve's chord offset a^2 kappa / 2 (m), the radial yaw a kappa (rad) and the cant
/// difference a dtheta/ds (rad), with their time rates, for a wheelset at a (m) ahead.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FrameOffset {
    pub lateral: f64,
    pub roll: f64,
    pub yaw: f64,
    pub lateral_rate: f64,
    pub yaw_rate: f64,
}

impl FrameOffset {
    /// For a wheelset a (m) ahead of the bogie centre: the local tangent is turned by
    /// a kappa_m and the centre line lies a^2 kappa_m / 2 to the right of the bogie's tangent
    /// (circle geometry, kappa_m the curvature midway, exact for a clothoid's heading), the
    /// cant differs by `droll`; rates for speed V with dkappa/ds = `dkappa`.
    pub fn wheelset(a: f64, kappa_m: f64, dkappa: f64, droll: f64, speed: f64) -> FrameOffset {
        FrameOffset {
            lateral: 0.5 * a * a * kappa_m,
            roll: droll,
            yaw: a * kappa_m,
            lateral_rate: 0.5 * a * a * dkappa * speed,
            yaw_rate: a * dkappa * speed,
        }
    }
}

/// Small-rotation displacement of a point at offset r from a body's centre: u + theta x r.
/// `u` = (lateral, vertical, roll, pitch, yaw) of the body; returns (x, y, z).
fn point_motion(u: &[f64; 5], r: [f64; 3]) -> [f64; 3] {
    let (roll, pitch, yaw) = (u[2], u[3], u[4]);
    [pitch * r[2] - yaw * r[1], u[0] + yaw * r[0] - roll * r[2], u[1] + roll * r[1] - pitch * r[0]]
}

/// Generalised forces (lateral, vertical, roll, pitch, yaw) of a force F at offset r:
/// (F_y, F_z, r x F).
pub fn generalised(f: [f64; 3], r: [f64; 3]) -> [f64; 5] {
    [f[1], f[2], r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]]
}

/// A spring-damper joining a point of an upper body A to a point of a lower body B, with a
/// static preload (N) that the spring carries at zero deflection (pushing A up, -Z).
#[derive(Clone, Copy, Debug)]
pub struct Connection {
    pub upper: usize,
    pub lower: usize,
    /// Attachment offsets from each body's centre (m).
    pub r_upper: [f64; 3],
    pub r_lower: [f64; 3],
    pub k: [f64; 3],
    pub c: [f64; 3],
    pub preload: f64,
    /// Which wheelset's frame offset applies to the lower body (None for bogie-carbody).
    pub wheelset: Option<usize>,
}

/// The body's (lateral, vertical, roll, pitch, yaw) displacement and velocity from the DOF vectors.
fn body_state(body: usize, q: &[f64], v: &[f64]) -> ([f64; 5], [f64; 5]) {
    let mut u = [0.0; 5];
    let mut w = [0.0; 5];
    for (j, d) in body_dofs(body).iter().enumerate() {
        if let Some(d) = d {
            u[j] = q[*d];
            w[j] = v[*d];
        }
    }
    (u, w)
}

/// Add a body's generalised force to the DOF force vector.
pub fn add_body_force(body: usize, g: [f64; 5], out: &mut [f64]) {
    for (j, d) in body_dofs(body).iter().enumerate() {
        if let Some(d) = d {
            out[*d] += g[j];
        }
    }
}

impl VehicleParams {
    /// Heights of the body centres above the rail (m): carbody, bogie, wheelsets.
    pub fn cg_heights(&self) -> [f64; 4] {
        [self.carbody_cg_height, self.bogie_cg_height, self.wheel_radius, self.wheel_radius]
    }

    /// Body masses (kg): carbody, bogie, wheelset 0, wheelset 1.
    pub fn body_masses(&self) -> [f64; 4] {
        [self.carbody_mass, self.bogie_mass, self.wheelset_mass, self.wheelset_mass]
    }

    /// Total mass of the half vehicle (kg).
    pub fn total_mass(&self) -> f64 {
        self.body_masses().iter().sum()
    }

    /// Diagonal mass matrix (kg, kg m^2) of the DOF vector.
    pub fn mass_diagonal(&self) -> [f64; NDOF] {
        let mut m = [0.0; NDOF];
        m[YC] = self.carbody_mass;
        m[ZC] = self.carbody_mass;
        m[RC] = self.carbody_roll_inertia;
        m[YT] = self.bogie_mass;
        m[ZT] = self.bogie_mass;
        m[RT] = self.bogie_roll_inertia;
        m[PT] = self.bogie_pitch_inertia;
        m[WT] = self.bogie_yaw_inertia;
        for i in 0..2 {
            m[yw(i)] = self.wheelset_mass;
            m[zw(i)] = self.wheelset_mass;
            m[rw(i)] = self.wheelset_roll_inertia;
            m[ww(i)] = self.wheelset_yaw_inertia;
            m[sw(i)] = self.wheelset_spin_inertia;
        }
        m
    }

    /// Longitudinal position of wheelset i relative to the bogie centre (m): +a leading.
    pub fn wheelset_offset(&self, i: usize) -> f64 {
        if i == 0 {
            self.half_wheelbase
        } else {
            -self.half_wheelbase
        }
    }

    /// The suspension: 4 primary axle-box springs, 2 secondary springs (Fig. 4), with the static
    /// preloads of the tangent-track equilibrium under gravity g.
    pub fn connections(&self, g: f64) -> Vec<Connection> {
        let mut out = Vec::with_capacity(6);
        let dz_bogie = self.bogie_cg_height - self.wheel_radius;
        let primary_load = 0.25 * (self.carbody_mass + self.bogie_mass) * g;
        for i in 0..2 {
            for side in [-1.0, 1.0] {
                out.push(Connection {
                    upper: BOGIE,
                    lower: wheelset(i),
                    r_upper: [self.wheelset_offset(i), side * self.primary_half_spacing, dz_bogie],
                    r_lower: [0.0, side * self.primary_half_spacing, 0.0],
                    k: [self.primary_kx, self.primary_ky, self.primary_kz],
                    c: [self.primary_cx, self.primary_cy, self.primary_cz],
                    preload: primary_load,
                    wheelset: Some(i),
                });
            }
        }
        for side in [-1.0, 1.0] {
            let ys = side * self.secondary_half_spacing;
            out.push(Connection {
                upper: CARBODY,
                lower: BOGIE,
                r_upper: [0.0, ys, self.carbody_cg_height - self.secondary_height],
                r_lower: [0.0, ys, self.bogie_cg_height - self.secondary_height],
                k: [self.secondary_kx, self.secondary_ky, self.secondary_kz],
                c: [self.secondary_cx, self.secondary_cy, self.secondary_cz],
                preload: 0.5 * self.carbody_mass * g,
                wheelset: None,
            });
        }
        out
    }
}

/// Deflection (B relative to A at the attachment), its rate, and the sum of the two bodies'
/// rolls (with the wheelset's frame offset) for one connection.
fn deflection(
    con: &Connection,
    q: &[f64],
    v: &[f64],
    offsets: &[FrameOffset; 2],
) -> ([f64; 3], [f64; 3], f64) {
    let (ua, va) = body_state(con.upper, q, v);
    let (mut ub, mut vb) = body_state(con.lower, q, v);
    if let Some(i) = con.wheelset {
        let o = &offsets[i];
        ub[0] += o.lateral;
        ub[2] += o.roll;
        ub[4] += o.yaw;
        vb[0] += o.lateral_rate;
        vb[4] += o.yaw_rate;
    }
    let pa = point_motion(&ua, con.r_upper);
    let pb = point_motion(&ub, con.r_lower);
    let wa = point_motion(&va, con.r_upper);
    let wb = point_motion(&vb, con.r_lower);
    (
        [pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]],
        [wb[0] - wa[0], wb[1] - wa[1], wb[2] - wa[2]],
        ua[2] + ub[2],
    )
}

/// Add the suspension forces of all connections to `out` (generalised forces on the DOFs).
/// The force on the upper body is K d + C d' - preload e_z, the lower body gets its opposite.
/// The preload P also gives the geometric (P-delta) terms of the potential
/// U_g = P d_y (phi_A + phi_B) / 2: a roll couple -P d_y / 2 on each body (the sheared spring's
/// end moments, which put the weight carried at its laterally displaced position) and lateral
/// forces -+P (phi_A + phi_B) / 2 at the attachments. With them the moment balance of the whole
/// vehicle holds with the bodies' displaced positions (a test).
pub fn suspension_forces(
    cons: &[Connection],
    q: &[f64],
    v: &[f64],
    offsets: &[FrameOffset; 2],
    out: &mut [f64],
) {
    for con in cons {
        let (d, dd, rolls) = deflection(con, q, v, offsets);
        let mut f = [0.0; 3];
        for j in 0..3 {
            f[j] = con.k[j] * d[j] + con.c[j] * dd[j];
        }
        f[2] -= con.preload;
        // Geometric terms: -dU_g/dq with d_y = u_B,y - u_A,y at the attachment.
        let fy_geo = 0.5 * con.preload * rolls;
        let couple = -0.5 * con.preload * d[1];
        let mut ga = generalised([f[0], f[1] + fy_geo, f[2]], con.r_upper);
        let mut gb = generalised([-f[0], -f[1] - fy_geo, -f[2]], con.r_lower);
        ga[2] += couple;
        gb[2] += couple;
        // The preload's arms turn with the bodies: M = (theta x r) x F for F = -+P e_z gives
        // P r_z,A (roll, pitch)_A on the upper and -P r_z,B (roll, pitch)_B on the lower body.
        let (ua, ub) = (body_state(con.upper, q, v).0, body_state(con.lower, q, v).0);
        ga[2] += con.preload * con.r_upper[2] * ua[2];
        ga[3] += con.preload * con.r_upper[2] * ua[3];
        gb[2] -= con.preload * con.r_lower[2] * ub[2];
        gb[3] -= con.preload * con.r_lower[2] * ub[3];
        add_body_force(con.upper, ga, out);
        add_body_force(con.lower, gb, out);
    }
}

/// Elastic energy of the suspension (J): sum of K d^2 / 2 - preload d_z + P d_y (phi_A +
/// phi_B) / 2 - P r_z,A |theta_A|^2 / 2 + P r_z,B |theta_B|^2 / 2 (roll and pitch), whose
/// negative gradient is the spring part of `suspension_forces`.
pub fn suspension_energy(cons: &[Connection], q: &[f64], offsets: &[FrameOffset; 2]) -> f64 {
    let zero = [0.0; NDOF];
    let mut e = 0.0;
    for con in cons {
        let (d, _, rolls) = deflection(con, q, &zero[..q.len().min(NDOF)], offsets);
        e += 0.5 * (con.k[0] * d[0] * d[0] + con.k[1] * d[1] * d[1] + con.k[2] * d[2] * d[2]);
        e -= con.preload * d[2];
        e += 0.5 * con.preload * d[1] * rolls;
        let (ua, ub) = (body_state(con.upper, q, &zero).0, body_state(con.lower, q, &zero).0);
        e -= 0.5 * con.preload * con.r_upper[2] * (ua[2] * ua[2] + ua[3] * ua[3]);
        e += 0.5 * con.preload * con.r_lower[2] * (ub[2] * ub[2] + ub[3] * ub[3]);
    }
    e
}

/// Specific body load (m/s^2) in the canted, curving track frame: the cant's share of gravity
/// and the centrifugal acceleration V^2 kappa (outwards, -Y for a right-hand curve):
/// a_y = g sin(theta) - V^2 kappa cos(theta), a_z = g cos(theta) + V^2 kappa sin(theta).
pub fn frame_acceleration(g: f64, speed: f64, kappa: f64, cant: f64) -> (f64, f64) {
    let c = speed * speed * kappa;
    (g * cant.sin() - c * cant.cos(), g * cant.cos() + c * cant.sin())
}
