//! The Newmark track integrator (`solver.track_integrator` 1): the flexible track by Newmark's
//! average acceleration (Newmark 1959, the trapezoidal rule; unconditionally stable for the
//! linear track), the vehicle by Zhai's explicit method as with the explicit integrator: a
//! partitioned scheme. The wheel-rail forces applied to the track over a step are evaluated
//! at the step's end with the vehicle's new state (Zhai's update needs no forces of the new
//! step) and the track's Newmark predictors q* = q + h v + h^2/4 a (one more evaluation per
//! step): with the forces of the step's start (the prototype's scheme) the one-step lag acts
//! as a negative damping of the Hertz springs, and on the coupled pass an oscillation grew
//! tenfold per 0.25 s in the circle. The lateral creep forces' damping is split off and taken
//! implicitly as in `Simulation::substep`, its rail side through Newmark's response: an
//! impulse of generalized force g F over the step changes the track's acceleration by
//! A^-1 g F (A = M + h/2 C + h^2/4 K) and its velocity by h/2 of that, so the slips' mutual
//! inertance has the rail part B^T A^-1 B / 2 in place of B^T M^-1 B.
//!
//! The internal step: the vehicle's and the contacts' bounds without the track's own
//! (`StepLimitParts::bounds` with `with_track` false), the rail side with the rail heads'
//! effective point inertance under Newmark's scheme, g^T A^-1 g (the high modes stiffened by
//! h^2/4 K), which depends on h: the step is the fixed point h = safety x Zhai's limit(h).

use super::outputs::Outputs;
use super::system::{nonzero_runs, zhai_step_limit, CreepLink, Model};
use super::{zhai_update, Simulation};
use crate::track::newmark::{NewmarkSolver, TrackBlocks};
use crate::track::{TrackModel, WheelForces, WheelRailForce};
use crate::vehicle::NDOF;

/// The Newmark track's kernel and work space, held by the simulation.
pub(super) struct NewmarkTrack {
    blocks: TrackBlocks,
    /// The factors for the step in use (rebuilt when the step changes beyond round-off).
    solver: Option<NewmarkSolver>,
    /// The generalized forces of unit wheel forces (column 2 w + d: wheel w, d 0 lateral,
    /// 1 vertical) and their nonzero runs.
    g_unit: Vec<Vec<f64>>,
    g_runs: Vec<Vec<std::ops::Range<usize>>>,
    /// A^-1 g_unit for the current step, the heads' velocities under half of those (rows as
    /// `Model::rail_cross`) and the heads' effective point inertances per wheel (lateral,
    /// vertical; 1/kg).
    response: Vec<Vec<f64>>,
    cross: [[f64; 8]; 8],
    inertance: [[f64; 2]; 4],
    /// The state at the step's end with the track's predictors (`predict` writes them there),
    /// its accelerations (unused) and creep links: where the wheel-rail forces applied over
    /// the step are evaluated.
    q_mid: Vec<f64>,
    v_mid: Vec<f64>,
    acc_mid: Vec<f64>,
    links_mid: Vec<CreepLink>,
    g: Vec<f64>,
}

impl NewmarkTrack {
    /// The kernel of `track` (its blocks of M, C and K, probed once).
    pub(super) fn new(track: &dyn TrackModel) -> Result<NewmarkTrack, String> {
        let blocks = track.newmark_blocks()?;
        let nt = track.dof();
        let zero = vec![0.0; nt];
        let mut g_unit = Vec::with_capacity(8);
        for col in 0..8 {
            let (w, d) = (col / 2, col % 2);
            let mut f: WheelForces = [[WheelRailForce::default(); 2]; 2];
            if d == 0 {
                f[w / 2][w % 2].lateral = 1.0;
            } else {
                f[w / 2][w % 2].vertical = 1.0;
            }
            let mut g = vec![0.0; nt];
            track.generalized_forces(&zero, &zero, Some(&f), &mut g);
            g_unit.push(g);
        }
        let g_runs = g_unit.iter().map(|g| nonzero_runs(g)).collect();
        Ok(NewmarkTrack {
            blocks,
            solver: None,
            g_unit,
            g_runs,
            response: vec![vec![0.0; nt]; 8],
            cross: [[0.0; 8]; 8],
            inertance: [[0.0; 2]; 4],
            q_mid: vec![0.0; NDOF + nt],
            v_mid: vec![0.0; NDOF + nt],
            acc_mid: vec![0.0; NDOF + nt],
            links_mid: Vec::new(),
            g: vec![0.0; nt],
        })
    }

    /// Factorise for step `h` unless the factors in use are for it (to 1e-12 relative: the
    /// pipeline's sub-steps k h / k differ from h by round-off), with the unit responses,
    /// the heads' inertances under them and the effective point inertances.
    fn prepare(&mut self, track: &dyn TrackModel, h: f64) -> Result<(), String> {
        if let Some(s) = &self.solver {
            if (s.h - h).abs() <= 1e-12 * h {
                return Ok(());
            }
        }
        let mut solver = self.blocks.factor(h).map_err(|e| e.to_string())?;
        let zero = vec![0.0; self.g.len()];
        for col in 0..8 {
            solver.solve(&self.g_unit[col], &mut self.response[col]);
            let heads = track.rail_under_wheels(&zero, &self.response[col]);
            for w in 0..4 {
                let hv = heads[w / 2][w % 2].velocity;
                self.cross[2 * w][col] = 0.5 * hv.lateral;
                self.cross[2 * w + 1][col] = 0.5 * hv.vertical;
            }
            let (w, d) = (col / 2, col % 2);
            let own = heads[w / 2][w % 2].velocity;
            self.inertance[w][d] = if d == 0 { own.lateral.abs() } else { own.vertical.abs() };
        }
        self.solver = Some(solver);
        Ok(())
    }

    /// Newmark's predictors q* = q + h v + h^2/4 a, v* = v + h/2 a of the track (its entries
    /// of the state), into the track's entries of `q_mid` and `v_mid`.
    fn predict(&mut self, h: f64, q: &[f64], v: &[f64], a: &[f64]) {
        let (ch, kh) = (0.5 * h, 0.25 * h * h);
        let (qs, vs) = (&mut self.q_mid[NDOF..], &mut self.v_mid[NDOF..]);
        for (((qs, vs), (&q, &v)), &a) in
            qs.iter_mut().zip(vs.iter_mut()).zip(q.iter().zip(v.iter())).zip(a.iter())
        {
            *qs = q + h * v + kh * a;
            *vs = v + ch * a;
        }
    }

    /// One Newmark step of the track from its predictors (`predict`) under the wheel forces
    /// `forces` less the creep links' damping share c s (the part the implicit update takes):
    /// A a+ = F - K q* - C v*, q+ = q* + h^2/4 a+, v+ = v* + h/2 a+.
    fn track_step(
        &mut self,
        track: &dyn TrackModel,
        (forces, links): (&WheelForces, &[CreepLink]),
        h: f64,
        (q, v, a): (&mut [f64], &mut [f64], &mut [f64]),
    ) {
        let (ch, kh) = (0.5 * h, 0.25 * h * h);
        let (qs, vs) = (&self.q_mid[NDOF..], &self.v_mid[NDOF..]);
        track.generalized_forces(qs, vs, Some(forces), &mut self.g);
        let mut column = [0.0; 8];
        for l in links {
            let cs = l.c * l.slip;
            column[2 * l.wheel] -= cs * l.tau[0];
            column[2 * l.wheel + 1] -= cs * l.tau[1];
        }
        for ((g, runs), &t) in self.g_unit.iter().zip(&self.g_runs).zip(&column) {
            if t != 0.0 {
                for r in runs {
                    for (o, x) in self.g[r.clone()].iter_mut().zip(&g[r.clone()]) {
                        *o += t * x;
                    }
                }
            }
        }
        let solver = self.solver.as_mut().expect("prepared");
        solver.solve(&self.g, a);
        for (((q, v), (&qs, &vs)), &a) in
            q.iter_mut().zip(v.iter_mut()).zip(qs.iter().zip(vs)).zip(a.iter())
        {
            *q = qs + kh * a;
            *v = vs + ch * a;
        }
    }
}

impl Simulation {
    /// Whether the track is integrated by Newmark's scheme (`solver.track_integrator` 1 on a
    /// track with degrees of freedom).
    pub(super) fn newmark_on(&self) -> bool {
        self.newmark.is_some()
    }

    /// The internal step with the Newmark track: the fixed point h = safety x Zhai's limit for
    /// the vehicle's and the contacts' bounds, the rail side with the heads' effective point
    /// inertances at h, iterated from the step in use (or at the start from the explicit
    /// step), to 1e-3 relative. Derived at the start, when the speed changes by 2 % and every
    /// `NEWMARK_STEP_INTERVAL` of simulated time (the contacts' bounds change along the route).
    pub(super) fn newmark_step(&mut self) -> Result<f64, String> {
        let st = &self.state;
        let m = &self.model;
        let parts = m.step_limit_parts(st.s, st.speed, &st.q, &st.v, &st.wear_depth)?;
        // From the step in use (a warm start: the fixed point moves little between two
        // derivations), else from today's explicit step.
        let mut h = if st.internal_step > 0.0 {
            st.internal_step
        } else {
            let [[a, b], [c, d]] = m.rail_inertance;
            let (w2, cr) = parts.bounds(&[a, b, c, d], true);
            parts.safety * zhai_step_limit(w2, cr)
        };
        let nm = self.newmark.as_mut().expect("newmark_on");
        for _ in 0..50 {
            if !h.is_finite() || h <= 0.0 {
                break;
            }
            nm.prepare(m.track.as_ref(), h)?;
            let (w2, cr) = parts.bounds(&nm.inertance, false);
            let next = parts.safety * zhai_step_limit(w2, cr);
            let done = (next - h).abs() < 1e-3 * h;
            h = next;
            if done {
                break;
            }
        }
        if !h.is_finite() || h <= 0.0 {
            return Err(format!("no stable step with the Newmark track: {h} s"));
        }
        Ok(h)
    }

    /// One step with the Newmark track (module doc): Zhai's update of the vehicle, the
    /// wheel-rail forces at the step's end (the vehicle's new state, the track's predictors),
    /// Newmark's update of the track under them, then the implicit creep update with the rail
    /// side through Newmark's response, (I + h A~ C) s+ = B^T v~+ with
    /// A~ = B^T M_v^-1 B + B^T A^-1 B / 2 on the rail side; the vehicle takes v += h M^-1 b F,
    /// q += h/2 of that, the track a += A^-1 g F, v += h/2 of that, q += h^2/4 of that.
    /// Returns the outputs at the new state.
    pub(super) fn substep_newmark(&mut self, h: f64) -> Result<Outputs, String> {
        let (psi, phi) = self.zhai_coefficients();
        let implicit_on = self.implicit();
        let implicit = implicit_on && !self.links.is_empty();
        let m = &self.model;
        let nm = self.newmark.as_mut().expect("newmark_on");
        nm.prepare(m.track.as_ref(), h)?;
        let st = &mut self.state;
        {
            let (qv, _) = st.q.split_at_mut(NDOF);
            let (vv, _) = st.v.split_at_mut(NDOF);
            zhai_update(qv, vv, &st.a[..NDOF], &st.a_prev[..NDOF], h, psi, phi);
        }
        st.a_prev.copy_from_slice(&st.a);
        nm.predict(h, &st.q[NDOF..], &st.v[NDOF..], &st.a[NDOF..]);
        // The wheel-rail forces over the step: at the step's end with the vehicle's new state
        // and the track's predictors (with the step start's forces the one-step lag acts as
        // a negative damping of the Hertz springs: an oscillation grew in the circle).
        nm.q_mid[..NDOF].copy_from_slice(&st.q[..NDOF]);
        nm.v_mid[..NDOF].copy_from_slice(&st.v[..NDOF]);
        let mut mid_links = std::mem::take(&mut nm.links_mid);
        let mid = m.evaluate_vehicle_links(
            st.time + h,
            st.s + st.speed * h,
            st.speed,
            &nm.q_mid,
            &nm.v_mid,
            &st.wear_depth,
            &mut nm.acc_mid,
            if implicit { Some(&mut mid_links) } else { None },
        )?;
        let removal: &[CreepLink] = if implicit { &mid_links } else { &[] };
        nm.track_step(
            m.track.as_ref(),
            (&mid.rail_forces, removal),
            h,
            (&mut st.q[NDOF..], &mut st.v[NDOF..], &mut st.a[NDOF..]),
        );
        nm.links_mid = mid_links;
        if implicit {
            let slip = m.solve_link_slips(
                &self.links,
                (st.s, st.speed),
                (&st.q, &st.v),
                h,
                Some(&nm.cross),
            )?;
            let mut column = [0.0; 8];
            for (l, s_new) in self.links.iter().zip(slip.iter()) {
                let f = -l.c * s_new;
                for &(d, b) in &l.veh {
                    let dv = h * f * b / m.mass[d];
                    st.v[d] += dv;
                    st.q[d] += 0.5 * h * dv;
                }
                column[2 * l.wheel] -= f * l.tau[0];
                column[2 * l.wheel + 1] -= f * l.tau[1];
            }
            add_creep_response(
                &column,
                &nm.response,
                h,
                (&mut st.q[NDOF..], &mut st.v[NDOF..], &mut st.a[NDOF..]),
            );
        }
        st.s += st.speed * h;
        st.time += h;
        st.started = true;
        let links = if implicit_on { Some(&mut self.links) } else { None };
        let outputs = m.evaluate_state(st, links, false)?;
        if implicit_on {
            add_links_vehicle_response(m, &self.links, &mut st.a);
        }
        Ok(outputs)
    }
}

/// a += M^-1 b c s on the vehicle's entries for each link (the share of the linearised creep
/// damping that the implicit update takes, as `Model::add_links_response` on the vehicle).
pub(super) fn add_links_vehicle_response(m: &Model, links: &[CreepLink], a: &mut [f64]) {
    for l in links {
        let sc = l.c * l.slip;
        for &(d, b) in &l.veh {
            a[d] += sc * b / m.mass[d];
        }
    }
}

/// The track's share of the implicit creep update: da = A^-1 g F = sum of the unit responses
/// times the wheels' force changes `column`, then a += da, v += h/2 da, q += h^2/4 da, in one
/// pass over the track's DOFs. Each da is a plain running sum from zero over the eight
/// columns in order (a zero force adds an exact zero). Compiled also for AVX2 (no FMA:
/// bit-identical on every CPU).
#[multiversion::multiversion(targets("x86_64+avx2"))]
fn add_creep_response(
    column: &[f64; 8],
    response: &[Vec<f64>],
    h: f64,
    (q, v, a): (&mut [f64], &mut [f64], &mut [f64]),
) {
    let (ch, kh) = (0.5 * h, 0.25 * h * h);
    let n = a.len();
    let r: [&[f64]; 8] = std::array::from_fn(|c| &response[c][..n]);
    let (q, v) = (&mut q[..n], &mut v[..n]);
    for j in 0..n {
        let mut da = 0.0;
        for c in 0..8 {
            da += column[c] * r[c][j];
        }
        a[j] += da;
        v[j] += ch * da;
        q[j] += kh * da;
    }
}
