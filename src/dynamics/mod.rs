//! The coupled vehicle-track dynamics through the curve (the paper's sections 2.2.3-2.2.4):
//! wheel-rail forces (eqs. 1-2, Shen-Hedrick-Elkins), the assembly of the half vehicle
//! (`crate::vehicle`) with a track model (`crate::track::TrackModel`) and a contact geometry
//! (`crate::geometry::ContactGeometry`), and Zhai's explicit integration (Zhai 1996).
//!
//! State vector: the vehicle's 18 DOFs (`crate::vehicle`) followed by the track's.
//!
//! Model choices (what the paper leaves open):
//! - Normal load (eq. 1): the approach is the displacement of each wheel's contact point
//!   relative to the geometry's rigid touching pose, projected on the contact normal; Z_w is
//!   measured from that pose, so delta_0 is the static approach the equilibrium finds.
//! - Creepages: slip velocity of the wheel's contact point relative to the rail in the curving
//!   track frame (yaw rate V kappa, rolling V (1 - kappa y)), projected on the contact plane;
//!   spin from the wheelset's angular velocity along Kalker's normal; the wheelset spin
//!   perturbation is a DOF so that the longitudinal creep forces balance about the axle.
//! - Creep forces: Kalker's linear coefficients of the Hertz ellipse, Shen-Hedrick-Elkins
//!   saturation of the resultant, the spin moment scaled alike.
//! - The carbody sits over the bogie in the bogie's track frame (its yaw and pitch held at 0,
//!   the chord offset of the half-car's 8.75 m is not modelled); the wheelsets' frames are the
//!   local tangents (chord offset a^2 kappa / 2, radial yaw a kappa, cant difference).
//! - Inertial terms of the moving frame: centrifugal and cant's share of gravity on every body,
//!   yaw inertia times V^2 dkappa/ds; Coriolis terms and the cant's roll acceleration are
//!   neglected (small; the latter vanishes inside the linear ramps).
//! - `ContactGeometry` convention (src/geometry/mod.rs): `wheel_y` and `rail_y` are outward
//!   (field-side positive) profile coordinates from the tread datum and the rail's centre line;
//!   the tread datums are s_c / 2 from the wheelset centre, so `route.contact_distance` must equal
//!   the geometry's `back_to_back + 2 flange_back_to_datum` (1.5 m).
//! - Integration: Zhai's explicit method, with the lateral creep forces' damping of the slip
//!   velocities (wheelset and rail head) split off and taken linearly implicitly
//!   (`solver.implicit_creep`, `Simulation::substep`), so the light rail head's creep damping
//!   does not limit the step. The internal step is `solver.step_safety` (0.8) times Zhai's
//!   limit 2 / (sqrt(omega^2 + c^2) + c) for the bounds of the highest frequency and the
//!   fastest damping rate (`Model::stable_step`).
//! - Known limit with `ContactTable`: where the table's primary contact jumps between two
//!   nodes (S1002 on 60E1 at cant 1:40 near y = +-0.25 mm on the tread; near the flange root at
//!   1:20) the forces are discontinuous in y. The quasi-static solver handles it by averaging
//!   over the table step; the dynamics does not, and on the rigid track a wheelset resting at
//!   such a jump can chatter until it loses contact (the default route's exit transition).

pub mod inputs;
mod newmark;
mod outputs;
pub mod params;
pub mod quasi_static;
pub mod standins;
mod step_limit;
mod system;
pub mod wheel_rail;

#[cfg(test)]
mod inputs_tests;
#[cfg(test)]
mod irregularity_tests;
#[cfg(test)]
mod newmark_tests;
#[cfg(test)]
pub(crate) mod real_tests;
#[cfg(test)]
mod tests;

pub use inputs::{CarbodyLoads, ExternalInputs};
pub use outputs::{largest_force_differences, Outputs, WheelOutput, WheelsetOutput};
pub use params::Params;
pub use step_limit::StepLimitParts;
pub use system::{zhai_step_limit, Model, IRREGULARITY_FADE};

use crate::geometry::ContactGeometry;
use crate::track::TrackModel;
use crate::vehicle::NDOF;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The whole integrable state: plain data, serializable; the track and geometry objects are
/// not part of it (they are rebuilt from the parameters).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SimState {
    /// Time (s).
    pub time: f64,
    /// Position of the bogie centre along the route (m).
    pub s: f64,
    /// Running speed (m/s).
    pub speed: f64,
    /// Displacements, velocities, accelerations and the previous step's accelerations of all
    /// DOFs (vehicle then track). With `solver.implicit_creep` the accelerations are those less
    /// the linearised lateral creep damping's share (the part Zhai's formulas advance). With
    /// `solver.track_integrator` 1 the track's entries of `a` are Newmark's accelerations
    /// (those of `a_prev` are not used).
    pub q: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
    pub a_prev: Vec<f64>,
    /// False until the first step (Zhai's first step uses psi = phi = 0).
    pub started: bool,
    /// Accumulated wear depth U_wk under each wheel (m), `[wheelset][side]`: an input.
    pub wear_depth: [[f64; 2]; 2],
    /// Internal step (s) and the speed it was derived for.
    pub internal_step: f64,
    pub step_speed: f64,
    /// With the Newmark track: the time (s) the internal step was derived at (its bound is
    /// the contacts', which change along the route: derived again every
    /// `NEWMARK_STEP_INTERVAL`); unused otherwise.
    #[serde(default)]
    pub step_time: f64,

    /// The inputs in force (friction factors, brake torques, carbody loads, irregularity
    /// offsets), held over each step; the default for states written before inputs existed.
    #[serde(default)]
    pub inputs: ExternalInputs,
    /// Where the generated or measured irregularity is faded in (start, length; m), when the
    /// start equilibrium could not be found on the irregular track (`Model::irregularity_fade`).
    #[serde(default)]
    pub irregularity_fade: Option<(f64, f64)>,
}

/// Zhai's explicit update of the displacements and velocities over one step h (see
/// `Simulation::substep`). Compiled also for AVX2: each entry's operations are the same in the
/// same order (no FMA), so the results are bit-identical on every CPU.
#[multiversion::multiversion(targets("x86_64+avx2"))]
fn zhai_update(
    q: &mut [f64],
    v: &mut [f64],
    a: &[f64],
    a_prev: &[f64],
    h: f64,
    psi: f64,
    phi: f64,
) {
    for (((q, v), &a), &am) in q.iter_mut().zip(v.iter_mut()).zip(a).zip(a_prev) {
        *q += *v * h + (0.5 + psi) * a * h * h - psi * am * h * h;
        *v += (1.0 + phi) * a * h - phi * am * h;
    }
}

/// The implicit creep update's impulse `dv` applied, v += dv and q += h dv / 2, and `dv` reset
/// to zeros (so that its work space needs no clearing before the next sub-step). Compiled also
/// for AVX2, bit-identical as `zhai_update`.
#[multiversion::multiversion(targets("x86_64+avx2"))]
fn apply_impulse(q: &mut [f64], v: &mut [f64], dv: &mut [f64], h: f64) {
    for ((v, q), d) in v.iter_mut().zip(q.iter_mut()).zip(dv.iter_mut()) {
        *v += *d;
        *q += 0.5 * h * *d;
        *d = 0.0;
    }
}

/// Simulated time (s) after which the Newmark track's internal step is derived again: its
/// bound is the contacts' (loads, contact angles, flange contact), which change along the
/// route, where the explicit scheme's is the track's own top mode.
pub const NEWMARK_STEP_INTERVAL: f64 = 0.05;

/// A simulation of the half vehicle through the route.
pub struct Simulation {
    model: Model,
    state: SimState,
    outputs: Outputs,
    /// The contacts' linearised creep damping at the current state (implicit update).
    links: Vec<system::CreepLink>,
    /// Work space of the implicit update (the velocity impulse), reused between sub-steps.
    impulse: Vec<f64>,
    /// The Newmark track integrator (`solver.track_integrator` 1 on a track with DOFs).
    newmark: Option<newmark::NewmarkTrack>,
}

impl Simulation {
    /// Build the simulation and place the vehicle in its quasi-static equilibrium at the start
    /// position and speed, and the track in its static deflection under the resulting wheel
    /// forces (`TrackModel::static_displacements`), alternated until the track displacements
    /// change by less than 1e-9 m (a fixed point; a few rounds), so that it starts without a
    /// transient.
    pub fn new(
        params: Params,
        track: Box<dyn TrackModel>,
        geometry: Arc<dyn ContactGeometry>,
    ) -> Result<Simulation, String> {
        Self::with_inputs(params, track, geometry, &ExternalInputs::default())
    }

    /// [`Self::new`] with the inputs in force from the start: the start equilibrium carries
    /// them (e.g. a brake torque, a carbody load, an irregularity under a wheelset).
    pub fn with_inputs(
        params: Params,
        track: Box<dyn TrackModel>,
        geometry: Arc<dyn ContactGeometry>,
        inputs: &ExternalInputs,
    ) -> Result<Simulation, String> {
        Self::with_irregularity(params, track, geometry, inputs, None)
    }

    /// [`Self::with_inputs`] on a track with a generated or measured irregularity along the
    /// route (in force from the start equilibrium on).
    pub fn with_irregularity(
        params: Params,
        track: Box<dyn TrackModel>,
        geometry: Arc<dyn ContactGeometry>,
        inputs: &ExternalInputs,
        irregularity: Option<Arc<crate::track::irregularity::source::TrackIrregularity>>,
    ) -> Result<Simulation, String> {
        params.validate()?;
        inputs.validate(params.contact.friction)?;
        let mut model = Model::new(params, track, geometry)?;
        model.inputs = inputs.clone();
        model.irregularity = irregularity;
        let n = NDOF + model.track.dof();
        let p = &model.params;
        let mut state = SimState {
            time: 0.0,
            s: p.solver.start_position,
            speed: p.solver.speed,
            q: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
            a_prev: vec![0.0; n],
            started: false,
            wear_depth: [[0.0; 2]; 2],
            internal_step: 0.0,
            step_speed: f64::NAN,
            step_time: 0.0,
            inputs: inputs.clone(),
            irregularity_fade: None,
        };
        let wear = [[0.0; 2]; 2];
        let mut track_q = vec![0.0; model.track.dof()];
        let mut converged = false;
        for _ in 0..20 {
            let eq = quasi_static::solve_start(&mut model, state.s, state.speed, &wear, &track_q)?;
            state.q[..NDOF].copy_from_slice(&eq.q);
            state.v[..NDOF].copy_from_slice(&eq.v);
            state.q[NDOF..].copy_from_slice(&track_q);
            if model.track.dof() == 0 || converged {
                break;
            }
            let mut a = vec![0.0; n];
            let out =
                model.evaluate(0.0, state.s, state.speed, &state.q, &state.v, &wear, &mut a)?;
            let next = model.track.static_displacements(&out.rail_forces)?;
            if next.len() != track_q.len() {
                return Err(format!(
                    "track static_displacements returned {} values for {} DOFs",
                    next.len(),
                    track_q.len()
                ));
            }
            let change = next.iter().zip(&track_q).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            track_q = next;
            converged = change < 1e-9;
        }
        state.irregularity_fade = model.irregularity_fade;
        if model.track.dof() > 0 && !converged {
            return Err(
                "start-up: vehicle and track static equilibria did not converge in 20 rounds"
                    .into(),
            );
        }
        let newmark = if model.params.solver.track_integrator > 0.5 && model.track.dof() > 0 {
            Some(newmark::NewmarkTrack::new(model.track.as_ref())?)
        } else {
            None
        };
        let mut sim = Simulation {
            model,
            state,
            outputs: Outputs::default(),
            links: Vec::new(),
            impulse: Vec::new(),
            newmark,
        };
        sim.refresh()?;
        Ok(sim)
    }

    /// Zhai's psi and phi for the next step: zero for the first step (no previous
    /// acceleration yet), the parameters' after it.
    fn zhai_coefficients(&self) -> (f64, f64) {
        if self.state.started {
            (self.model.params.solver.zhai_psi, self.model.params.solver.zhai_phi)
        } else {
            (0.0, 0.0)
        }
    }

    fn implicit(&self) -> bool {
        self.model.params.solver.implicit_creep > 0.5
    }

    /// Evaluate accelerations and outputs at the current state; with the implicit creep
    /// update `state.a` holds the accelerations less the linearised creep damping's share.
    /// With the Newmark track after the first step the track's accelerations are the state's
    /// own (Newmark's), and only the vehicle's are evaluated.
    fn refresh(&mut self) -> Result<(), String> {
        if self.newmark.is_some() && self.state.started {
            return self.refresh_newmark();
        }
        let st = &mut self.state;
        let mut a = vec![0.0; st.q.len()];
        let implicit = self.model.params.solver.implicit_creep > 0.5;
        let links = if implicit { Some(&mut self.links) } else { None };
        self.outputs = self.model.evaluate_links(
            st.time,
            st.s,
            st.speed,
            &st.q,
            &st.v,
            &st.wear_depth,
            &mut a,
            links,
        )?;
        if implicit {
            self.model.add_links_response(self.links.iter().map(|l| (l, l.c * l.slip)), &mut a);
        }
        st.a = a;
        Ok(())
    }

    /// `refresh` with the Newmark track after the first step (see there).
    fn refresh_newmark(&mut self) -> Result<(), String> {
        let st = &mut self.state;
        let implicit = self.model.params.solver.implicit_creep > 0.5;
        let links = if implicit { Some(&mut self.links) } else { None };
        self.outputs = self.model.evaluate_state(st, links, false)?;
        if implicit {
            newmark::add_links_vehicle_response(&self.model, &self.links, &mut st.a);
        }
        Ok(())
    }

    /// The model (parameters, track and geometry).
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The state (for snapshots).
    pub fn state(&self) -> &SimState {
        &self.state
    }

    /// Restore a snapshot taken from a simulation built with the same parameters and track.
    pub fn set_state(&mut self, state: SimState) -> Result<(), String> {
        let n = NDOF + self.model.track.dof();
        for (name, len) in [
            ("q", state.q.len()),
            ("v", state.v.len()),
            ("a", state.a.len()),
            ("a_prev", state.a_prev.len()),
        ] {
            if len != n {
                return Err(format!("state.{name} has {len} entries, the model has {n} DOFs"));
            }
        }
        state.inputs.validate(self.model.params.contact.friction)?;
        self.model.inputs = state.inputs.clone();
        self.model.irregularity_fade = state.irregularity_fade;
        self.state = state;
        self.refresh()
    }

    /// Set the inputs for the next steps (held over each step). The accelerations and outputs
    /// are re-evaluated at the current state with them; equal inputs change nothing.
    pub fn set_inputs(&mut self, inputs: &ExternalInputs) -> Result<(), String> {
        if *inputs == self.state.inputs {
            return Ok(());
        }
        inputs.validate(self.model.params.contact.friction)?;
        self.model.inputs = inputs.clone();
        self.state.inputs = inputs.clone();
        self.refresh()
    }

    /// Outputs at the current state.
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    /// Set the running speed (m/s) for the next steps.
    pub fn set_speed(&mut self, speed: f64) -> Result<(), String> {
        params::check_value("solver.speed", speed)?;
        self.state.speed = speed;
        Ok(())
    }

    /// Set the accumulated wear depth U_wk (m) of eq. (1) under each wheel, `[wheelset][side]`.
    pub fn set_wear_depth(&mut self, depth: [[f64; 2]; 2]) -> Result<(), String> {
        for (i, w) in depth.iter().enumerate() {
            for (k, d) in w.iter().enumerate() {
                if !d.is_finite() || *d < 0.0 || *d > 0.05 {
                    return Err(format!(
                        "wear depth of wheel {} = {d} m is outside [0, 0.05]",
                        2 * i + k + 1
                    ));
                }
            }
        }
        self.state.wear_depth = depth;
        Ok(())
    }

    /// The internal step (s) for the current speed: derived from the highest natural frequency
    /// of the assembled system and the fastest damping rate (see `Model::stable_step`).
    pub fn internal_step(&mut self) -> Result<f64, String> {
        let st = &self.state;
        let stale = st.internal_step.is_nan()
            || st.internal_step <= 0.0
            || (st.speed - st.step_speed).abs() > 0.02 * st.step_speed.max(1.0)
            || (self.newmark_on() && st.time - st.step_time >= NEWMARK_STEP_INTERVAL);
        if stale {
            let h = if self.newmark_on() {
                self.newmark_step()?
            } else {
                self.model.stable_step(st.s, st.speed, &st.q, &st.v, &st.wear_depth)?
            };
            self.state.internal_step = h;
            self.state.step_speed = self.state.speed;
            if self.newmark_on() {
                self.state.step_time = self.state.time;
            }
        }
        Ok(self.state.internal_step)
    }

    /// Advance by a communication step dt (s), in equal internal sub-steps no longer than the
    /// stable step. Errors on NaN, divergence or a wheelset losing both contacts; the state is
    /// then left at the failing sub-step (restore a snapshot to retry).
    pub fn step(&mut self, dt: f64) -> Result<(), String> {
        if !dt.is_finite() || dt <= 0.0 {
            return Err(format!(
                "step: communication step dt = {dt} s must be positive and finite"
            ));
        }
        let h_max = self.internal_step()?;
        let n = (dt / h_max).ceil().max(1.0) as usize;
        let h = dt / n as f64;
        let mut outputs = None;
        for _ in 0..n {
            outputs =
                Some(if self.newmark_on() { self.substep_newmark(h)? } else { self.substep(h)? });
        }
        // The last sub-step evaluated the accelerations (and the creep links) at the new state;
        // its outputs are those of that state (evaluating again would give the same bits).
        if let Some(o) = outputs {
            self.outputs = o;
        }
        Ok(())
    }

    /// One step of Zhai's explicit method (Zhai 1996):
    /// x+ = x + v h + (1/2 + psi) a h^2 - psi a- h^2, v+ = v + (1 + phi) a h - phi a- h,
    /// with psi = phi = 0 on the first step.
    ///
    /// With `solver.implicit_creep` the lateral creep forces' damping is split off:
    /// a = a~ - sum_c M^-1 b_c c_c b_c^T v (c_c the tangent damping of contact c, b_c its slip
    /// velocity's direction through wheelset and rail head, `CreepLink`). Zhai's formulas
    /// advance with a~, and the damping part is taken at the new velocity (linearly implicit,
    /// a Rosenbrock-type splitting; Hairer & Wanner 1996, "Solving ODEs II", sec. IV.7; the
    /// treatment of stiff creep in explicit vehicle codes, e.g. Shabana, Zaazaa & Sugiyama
    /// 2008, "Railroad vehicle dynamics", ch. 7): with v* the Zhai velocity of a~,
    /// (I + h A C) s+ = B^T v*, A = B^T M^-1 B (the slips' mutual inertances: wheelset masses
    /// plus the rail heads' point and transfer inertances), v+ = v* - h M^-1 B C s+, and the
    /// displacement takes half of that impulse, x+ = x~+ - h^2/2 M^-1 B C s+. For one damper it
    /// is implicit Euler, v+ = v / (1 + h c / m): stable for any step.
    ///
    /// Returns the outputs at the new state.
    fn substep(&mut self, h: f64) -> Result<Outputs, String> {
        let (psi, phi) = self.zhai_coefficients();
        let implicit_on = self.implicit();
        let implicit = implicit_on && !self.links.is_empty();
        let st = &mut self.state;
        zhai_update(&mut st.q, &mut st.v, &st.a, &st.a_prev, h, psi, phi);
        if implicit {
            let m = &self.model;
            let slip = m.solve_link_slips(
                &self.links,
                (st.s, st.speed),
                (&st.q, &st.v),
                h,
                m.rail_cross(),
            )?;
            // The impulse's work space is all zeros between sub-steps (reset as it is applied),
            // so it is not cleared here.
            let dv = &mut self.impulse;
            if dv.len() != st.v.len() {
                dv.clear();
                dv.resize(st.v.len(), 0.0);
            }
            m.add_links_response(
                self.links.iter().zip(slip.iter()).map(|(l, s_new)| (l, -h * l.c * s_new)),
                dv,
            );
            apply_impulse(&mut st.q, &mut st.v, dv, h);
        }
        st.s += st.speed * h;
        st.time += h;
        std::mem::swap(&mut st.a_prev, &mut st.a);
        st.started = true;
        let links = if implicit_on { Some(&mut self.links) } else { None };
        let outputs = self.model.evaluate_state(st, links, true)?;
        if implicit_on {
            self.model.add_links_response(self.links.iter().map(|l| (l, l.c * l.slip)), &mut st.a);
        }
        Ok(outputs)
    }

    /// The fast option: the quasi-static curving solution (rigid track, no vibration inertia)
    /// at route position s (m) for the current speed and wear depths, as outputs (the forces
    /// averaged over the solver's window where it needed one: `quasi_static::outputs`).
    pub fn quasi_static_outputs(&self, s: f64) -> Result<Outputs, String> {
        let st = &self.state;
        let eq = quasi_static::solve(&self.model, s, st.speed, &st.wear_depth)?;
        let mut out = quasi_static::outputs(
            &self.model,
            &eq,
            s,
            st.speed,
            &st.wear_depth,
            &vec![0.0; self.model.track.dof()],
        )?;
        out.time = st.time;
        Ok(out)
    }

    /// Mechanical energy of the vehicle (J): kinetic + suspension + Hertz springs + the
    /// potential of the constant frame load (gravity; valid where curvature and cant are
    /// constant). Conserved when damping and creep are off (a test).
    pub fn energy(&self) -> f64 {
        let st = &self.state;
        self.model.energy(st.s, st.speed, &st.q, &st.v, &st.wear_depth)
    }
}
