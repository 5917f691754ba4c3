//! What the dynamics reports at one instant: per wheel, per wheelset and for the bodies
//! ([`Outputs`], the values behind the FMU's wheel and wheelset outputs).

use crate::track::WheelForces;
use serde::{Deserialize, Serialize};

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

/// The largest differences between two runs' samples of the four wheels, for comparing
/// integration schemes and steps: (wheel load, longitudinal or lateral creep force) in N, and
/// the reference's largest creep force (N), the scale the dynamics' tests measure them against.
pub fn largest_force_differences(
    reference: &[[WheelOutput; 4]],
    other: &[[WheelOutput; 4]],
) -> (f64, f64, f64) {
    let f_max = reference
        .iter()
        .flatten()
        .map(|w| w.lat_creep_force.abs().max(w.long_creep_force.abs()))
        .fold(0.0, f64::max);
    let (mut dq, mut df) = (0.0f64, 0.0f64);
    for (a, b) in reference.iter().zip(other) {
        for (x, y) in a.iter().zip(b) {
            dq = dq.max((x.vertical_load - y.vertical_load).abs());
            df = df
                .max((x.lat_creep_force - y.lat_creep_force).abs())
                .max((x.long_creep_force - y.long_creep_force).abs());
        }
    }
    (dq, df, f_max)
}
