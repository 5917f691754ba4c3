//! Quasi-static curving (the fast option and the reference of the dynamic solution): the
//! equilibrium of the half vehicle on a rigid track with no vibration inertia. In the track
//! frame every displacement is constant and every velocity zero except the wheelsets' spin
//! perturbation rates, which settle where the longitudinal creep forces balance about the
//! axle. Unknowns: the 16 displacements and the 2 spin rates; equations: the 18 accelerations
//! = 0. Newton's method with a forward-difference Jacobian and a backtracking line search;
//! where it fails, pseudo-transient continuation and Newton's method on the residual averaged
//! over the contact table's resolution in the wheelsets' lateral positions (see
//! `smoothed_residual`), for the jumps of the contact point.

use super::inputs::ExternalInputs;
use super::system::Model;
use crate::vehicle::{sw, ww, yw, NDOF};
use nalgebra::{DMatrix, DVector};

/// The equilibrium: vehicle displacements and velocities (only the spin rates non-zero).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Equilibrium {
    pub q: [f64; NDOF],
    pub v: [f64; NDOF],
    /// Largest remaining acceleration (m/s^2 or rad/s^2) and Newton iterations used.
    pub residual: f64,
    pub iterations: usize,
    /// Width (m) of the lateral window the residual was averaged over (`AVERAGING_WIDTH` where
    /// the fallback for contact jumps was used, else 0): the equilibrium then holds for the
    /// forces averaged over that window (`window_points`), not for those at `q` alone.
    pub averaged_over: f64,
}

fn unpack(x: &DVector<f64>, track_q: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let nt = track_q.len();
    let mut q = vec![0.0; NDOF + nt];
    let mut v = vec![0.0; NDOF + nt];
    q[NDOF..].copy_from_slice(track_q);
    for d in 0..NDOF {
        if d == sw(0) || d == sw(1) {
            v[d] = x[d];
        } else {
            q[d] = x[d];
        }
    }
    (q, v)
}

fn residual(
    model: &Model,
    s: f64,
    speed: f64,
    x: &DVector<f64>,
    wear: &[[f64; 2]; 2],
    track_q: &[f64],
) -> Result<DVector<f64>, String> {
    let (q, v) = unpack(x, track_q);
    let a = model.vehicle_acc(s, speed, &q, &v, wear)?;
    Ok(DVector::from_row_slice(&a))
}

/// Solve the quasi-static equilibrium at bogie position s and speed V (track held undeformed).
pub fn solve(
    model: &Model,
    s: f64,
    speed: f64,
    wear: &[[f64; 2]; 2],
) -> Result<Equilibrium, String> {
    solve_on_track(model, s, speed, wear, &vec![0.0; model.track.dof()])
}

/// The same with the track held at the displacements `track_q` (length `track.dof()`).
pub fn solve_on_track(
    model: &Model,
    s: f64,
    speed: f64,
    wear: &[[f64; 2]; 2],
    track_q: &[f64],
) -> Result<Equilibrium, String> {
    if track_q.len() != model.track.dof() {
        return Err(format!(
            "quasi-static solver: {} track displacements given, the track has {} DOFs",
            track_q.len(),
            model.track.dof()
        ));
    }
    // Start from the static approach of the Hertz springs: delta_0 = (Q / C_H)^(2/3).
    let mut x = DVector::<f64>::zeros(NDOF);
    let p = &model.params;
    let delta0 = (p.static_wheel_load() / p.contact.hertz_coefficient).powf(2.0 / 3.0);
    // On a deflected track the wheelsets start where their wheels touch the displaced rails,
    // the bodies above them by the mean of it; on an irregular track centred on the rails'
    // mean irregularity (on the design track instead, a rail offset of 1 mm sent Newton's
    // first step to the flange). The track's own lateral deflection is left out of the guess:
    // the design case's iterations stay as they were, bit for bit.
    let rails = model.rails_under_wheels(s, 0.0, track_q, &vec![0.0; track_q.len()]);
    let (mut mean, mut mean_y) = (0.0, 0.0);
    for (i, r) in rails.iter().enumerate() {
        let o = model.irregularity_offsets(i, s + p.vehicle.wheelset_offset(i));
        let lateral = 0.5 * (o.lateral[0] + o.lateral[1]);
        let pose =
            crate::geometry::WheelsetPose { lateral, yaw: 0.0, rails: [r[0].offset, r[1].offset] };
        let g = model.geometry.evaluate(&pose);
        x[yw(i)] = lateral;
        x[crate::vehicle::zw(i)] = g.height + delta0;
        x[crate::vehicle::rw(i)] = g.roll;
        mean += 0.5 * g.height;
        mean_y += 0.5 * lateral;
    }
    x[crate::vehicle::YT] = mean_y;
    x[crate::vehicle::YC] = mean_y;
    x[crate::vehicle::ZT] = mean;
    x[crate::vehicle::ZC] = mean;
    solve_from_guess(model, s, speed, wear, track_q, x)
}

/// [`solve_on_track`] from a known nearby equilibrium (a continuation's previous step).
pub fn solve_from(
    model: &Model,
    s: f64,
    speed: f64,
    wear: &[[f64; 2]; 2],
    track_q: &[f64],
    near: &Equilibrium,
) -> Result<Equilibrium, String> {
    let mut x = DVector::<f64>::zeros(NDOF);
    for d in 0..NDOF {
        x[d] = if d == sw(0) || d == sw(1) { near.v[d] } else { near.q[d] };
    }
    solve_from_guess(model, s, speed, wear, track_q, x)
}

/// Newton's method from `x`, with the fallback of the averaged contact geometry.
fn solve_from_guess(
    model: &Model,
    s: f64,
    speed: f64,
    wear: &[[f64; 2]; 2],
    track_q: &[f64],
    x: DVector<f64>,
) -> Result<Equilibrium, String> {
    let plain = |x: &DVector<f64>| residual(model, s, speed, x, wear, track_q);
    let newton_err = match newton(&plain, s, x.clone(), 1e-9) {
        Ok((x, norm, it)) => return Ok(finish(x, norm, it, track_q)),
        Err(e) => e,
    };
    // Fallback: the residual averaged over one table step of each wheelset's lateral position.
    let smooth = |x: &DVector<f64>| smoothed_residual(model, s, speed, x, wear, track_q);
    let start = pseudo_transient(&smooth, x.clone(), 1e-9)?;
    match newton(&smooth, s, start, 1e-9) {
        Ok((x, norm, it)) => {
            Ok(Equilibrium { averaged_over: AVERAGING_WIDTH, ..finish(x, norm, it, track_q) })
        }
        Err(e) => Err(format!("{newton_err}; with the averaged contact geometry: {e}")),
    }
}

/// The start equilibrium with the inputs and irregularity in force ([`solve_on_track`]).
/// Where that fails:
/// - with a generated or measured irregularity, it is faded in after the start instead
///   ([`Model::fade_in_irregularity`]: zero under both wheelsets at the start), so that the
///   start is on the design track and the dynamics run into the irregularity;
/// - with inputs other than the design case still in the way, by continuation from the design
///   case: the inputs a growing fraction of the way (steps from 1/4, halved on a failure down
///   to 1/64, doubled on a success up to 1/2), each solved from the last. A step that moves a
///   wheelset by more than 1 mm laterally counts as failed (Newton's jump to a far flange
///   equilibrium, not the continued one).
///
/// The model's inputs are restored whatever the outcome; the error names the fraction reached.
pub fn solve_start(
    model: &mut Model,
    s: f64,
    speed: f64,
    wear: &[[f64; 2]; 2],
    track_q: &[f64],
) -> Result<Equilibrium, String> {
    let direct = match solve_on_track(model, s, speed, wear, track_q) {
        Ok(eq) => return Ok(eq),
        Err(e) => e,
    };
    if model.irregularity.is_some() && model.irregularity_fade.is_none() {
        model.fade_in_irregularity(s);
        if let Ok(eq) = solve_on_track(model, s, speed, wear, track_q) {
            return Ok(eq);
        }
    }
    let inputs = model.inputs.clone();
    if inputs == ExternalInputs::default() {
        return Err(format!(
            "start-up: no quasi-static equilibrium at the start position s = {s} m ({direct})"
        ));
    }
    let result = continuation(model, s, speed, wear, track_q, &inputs);
    model.inputs = inputs;
    result.map_err(|(t, e)| {
        format!(
            "start-up: no quasi-static equilibrium at the start position s = {s} m with the \
             inputs set before initialization ({direct}); continued from their start values, it \
             reached {:.1} % of them ({e}). Set the inputs after initialization, between steps, \
             or start elsewhere (solver.start_position)",
            100.0 * t
        )
    })
}

/// The continuation of [`solve_start`]: the equilibrium with `target`, or the fraction reached
/// and the last error.
fn continuation(
    model: &mut Model,
    s: f64,
    speed: f64,
    wear: &[[f64; 2]; 2],
    track_q: &[f64],
    target: &ExternalInputs,
) -> Result<Equilibrium, (f64, String)> {
    model.inputs = ExternalInputs::default();
    let mut last = solve_on_track(model, s, speed, wear, track_q).map_err(|e| (0.0, e))?;
    let (mut t, mut dt) = (0.0f64, 0.25f64);
    while t < 1.0 {
        let next = (t + dt).min(1.0);
        model.inputs = target.towards(next);
        let step = solve_from(model, s, speed, wear, track_q, &last).and_then(|eq| {
            let jump = (0..2).map(|i| (eq.q[yw(i)] - last.q[yw(i)]).abs()).fold(0.0, f64::max);
            if jump > 1e-3 {
                Err(format!("a step of the continuation moved a wheelset by {jump} m laterally"))
            } else {
                Ok(eq)
            }
        });
        match step {
            Ok(eq) => {
                (last, t) = (eq, next);
                dt = (2.0 * dt).min(0.5);
            }
            Err(e) if dt <= 1.0 / 64.0 => return Err((t, e)),
            Err(_) => dt *= 0.5,
        }
    }
    Ok(last)
}

/// Forward-difference Jacobian of a residual (columns with no dependence get a unit diagonal:
/// the spin rates without friction keep their value).
fn jacobian<F>(res: &F, x: &DVector<f64>, r: &DVector<f64>) -> Result<DMatrix<f64>, String>
where
    F: Fn(&DVector<f64>) -> Result<DVector<f64>, String>,
{
    let mut jac = DMatrix::<f64>::zeros(NDOF, NDOF);
    for j in 0..NDOF {
        let h = if j == sw(0) || j == sw(1) { 1e-6 } else { 1e-9 };
        let mut xp = x.clone();
        xp[j] += h;
        jac.set_column(j, &((res(&xp)? - r) / h));
    }
    for j in 0..NDOF {
        if jac.column(j).amax() == 0.0 {
            jac[(j, j)] = 1.0;
        }
    }
    Ok(jac)
}

/// Newton's method with a backtracking line search on the largest residual; returns the
/// solution, its residual and the iterations used.
fn newton<F>(
    res: &F,
    s: f64,
    mut x: DVector<f64>,
    tol: f64,
) -> Result<(DVector<f64>, f64, usize), String>
where
    F: Fn(&DVector<f64>) -> Result<DVector<f64>, String>,
{
    let mut r = res(&x)?;
    for it in 0..60 {
        let norm = r.amax();
        if norm < tol {
            return Ok((x, norm, it));
        }
        let jac = jacobian(res, &x, &r)?;
        let dx = jac.lu().solve(&(-&r)).ok_or_else(|| {
            format!("quasi-static solver: singular Jacobian at s = {s} m, iteration {it}")
        })?;
        let mut t = 1.0;
        loop {
            let xt = &x + &dx * t;
            if let Ok(rt) = res(&xt) {
                if rt.amax() < norm || t < 1e-3 {
                    x = xt;
                    r = rt;
                    break;
                }
            }
            t *= 0.5;
            if t < 1e-4 {
                return Err(format!(
                    "quasi-static solver: line search failed at s = {s} m (residual {norm})"
                ));
            }
        }
    }
    let norm = r.amax();
    if norm < 1e3 * tol {
        return Ok((x, norm, 60));
    }
    Err(format!("quasi-static solver did not converge at s = {s} m: residual {norm}"))
}

/// Pseudo-transient continuation (Kelley & Keyes 1998, "Convergence analysis of
/// pseudo-transient continuation", SIAM J. Numer. Anal. 35): linearly implicit Euler steps of
/// the artificial flow dx/dt = r(x), (I / tau - J) dx = r, with the pseudo-step tau grown by
/// switched evolution relaxation (tau_k+1 = tau_k |r_k-1| / |r_k|), so that it turns into
/// Newton's method near the root, and cut by 4 where a step raises the residual by more than a
/// factor 2. It follows the stable equilibrium's basin where full Newton steps overshoot (the
/// flat lateral stiffness of a low conicity). Returns the last point (at most 400 steps), for
/// Newton's method to finish.
fn pseudo_transient<F>(res: &F, mut x: DVector<f64>, tol: f64) -> Result<DVector<f64>, String>
where
    F: Fn(&DVector<f64>) -> Result<DVector<f64>, String>,
{
    let mut r = res(&x)?;
    let mut norm = r.amax();
    let mut tau = 1e-6;
    for _ in 0..400 {
        if norm < tol || tau < 1e-14 {
            break;
        }
        let mut a = -jacobian(res, &x, &r)?;
        for d in 0..NDOF {
            a[(d, d)] += 1.0 / tau;
        }
        let Some(dx) = a.lu().solve(&r) else { break };
        let xt = &x + &dx;
        match res(&xt) {
            Ok(rt) if rt.amax() < 2.0 * norm => {
                let nt = rt.amax();
                tau = (tau * norm / nt.max(1e-300)).min(1e12);
                x = xt;
                r = rt;
                norm = nt;
            }
            _ => tau *= 0.25,
        }
    }
    Ok(x)
}

/// Width (m) of the lateral window the fallback averages the residual over: the default
/// contact table's step (0.1 mm), within which the table locates a contact jump.
pub const AVERAGING_WIDTH: f64 = 1e-4;

/// Break points of the contact geometry of wheelset i in the lateral window [lo, hi]: where a
/// contact point moves by more than 2 mm on a wheel or the number of contacts changes (the
/// table's jumps), located by bisection to 1e-11 m in each of 4 sub-intervals.
fn jumps_in(model: &Model, yaw: f64, lo: f64, hi: f64) -> Vec<f64> {
    let key = |y: f64| {
        let pose = crate::geometry::WheelsetPose { lateral: y, yaw, ..Default::default() };
        model.geometry.evaluate(&pose).wheels
    };
    let differs = |a: &[crate::geometry::WheelContacts; 2],
                   b: &[crate::geometry::WheelContacts; 2]| {
        a.iter().zip(b).any(|(p, q)| {
            p.count != q.count
                || p.valid()
                    .iter()
                    .zip(q.valid())
                    .any(|(u, v)| (u.wheel_y - v.wheel_y).abs() > 2e-3)
        })
    };
    let n = 4;
    let mut out = Vec::new();
    for k in 0..n {
        let (mut a, mut b) =
            (lo + (hi - lo) * k as f64 / n as f64, lo + (hi - lo) * (k + 1) as f64 / n as f64);
        let ka = key(a);
        if !differs(&ka, &key(b)) {
            continue;
        }
        while b - a > 1e-11 {
            let m = 0.5 * (a + b);
            if differs(&ka, &key(m)) {
                b = m;
            } else {
                a = m;
            }
        }
        out.push(0.5 * (a + b));
    }
    out
}

/// Gauss points (position, weight; weights sum to 1) of the window average over wheelset i's
/// lateral position: 2-point Gauss-Legendre on each smooth piece between the jumps.
pub(crate) fn window_points(model: &Model, x: &DVector<f64>, i: usize) -> Vec<(f64, f64)> {
    let (y, w) = (x[yw(i)], AVERAGING_WIDTH);
    let mut cuts = vec![y - 0.5 * w];
    cuts.extend(jumps_in(model, x[ww(i)], y - 0.5 * w, y + 0.5 * w));
    cuts.push(y + 0.5 * w);
    let g = 0.5 / 3f64.sqrt();
    let mut pts = Vec::new();
    for c in cuts.windows(2) {
        let (m, h) = (0.5 * (c[0] + c[1]), c[1] - c[0]);
        pts.push((m - g * h, 0.5 * h / w));
        pts.push((m + g * h, 0.5 * h / w));
    }
    pts
}

/// The residual averaged over a window of width `AVERAGING_WIDTH` in each wheelset's lateral
/// position (a mollifier): continuous where the table's contact points jump (S1002 on 60E1 at
/// cant 1:20 near the flange root, where the contact point crosses the wheel faster than the
/// table step resolves), so that the equilibrium exists and Newton's method finds it; the
/// pieces between the jumps are integrated exactly to Gauss order. Its root is the equilibrium
/// of the jumps located to within the window, the table's own resolution. (Where nothing jumps
/// it differs from the plain residual by O(w^2) of the residual's curvature.)
fn smoothed_residual(
    model: &Model,
    s: f64,
    speed: f64,
    x: &DVector<f64>,
    wear: &[[f64; 2]; 2],
    track_q: &[f64],
) -> Result<DVector<f64>, String> {
    let (p0, p1) = (window_points(model, x, 0), window_points(model, x, 1));
    let mut total = DVector::<f64>::zeros(NDOF);
    let mut xp = x.clone();
    for &(y0, w0) in &p0 {
        for &(y1, w1) in &p1 {
            xp[yw(0)] = y0;
            xp[yw(1)] = y1;
            total += residual(model, s, speed, &xp, wear, track_q)? * (w0 * w1);
        }
    }
    Ok(total)
}

/// The outputs of an equilibrium at bogie position s and speed V with the track at
/// `track_q`: evaluated at the solution, with the force-like outputs averaged over the
/// solver's lateral window where it used one (`Outputs::average_forces`), so that they are
/// the forces the equilibrium balances.
pub fn outputs(
    model: &Model,
    eq: &Equilibrium,
    s: f64,
    speed: f64,
    wear: &[[f64; 2]; 2],
    track_q: &[f64],
) -> Result<super::Outputs, String> {
    let n = NDOF + track_q.len();
    let (mut q, mut v) = (vec![0.0; n], vec![0.0; n]);
    q[..NDOF].copy_from_slice(&eq.q);
    v[..NDOF].copy_from_slice(&eq.v);
    q[NDOF..].copy_from_slice(track_q);
    let mut a = vec![0.0; n];
    let mut out = model.evaluate(0.0, s, speed, &q, &v, wear, &mut a)?;
    if eq.averaged_over > 0.0 {
        let x = DVector::from_row_slice(&eq.q);
        let (p0, p1) = (window_points(model, &x, 0), window_points(model, &x, 1));
        let mut parts = Vec::with_capacity(p0.len() * p1.len());
        for &(y0, w0) in &p0 {
            for &(y1, w1) in &p1 {
                q[yw(0)] = y0;
                q[yw(1)] = y1;
                parts.push((w0 * w1, model.evaluate(0.0, s, speed, &q, &v, wear, &mut a)?));
            }
        }
        out.average_forces(&parts);
    }
    Ok(out)
}

fn finish(x: DVector<f64>, residual: f64, iterations: usize, track_q: &[f64]) -> Equilibrium {
    let (q, v) = unpack(&x, track_q);
    let mut e =
        Equilibrium { q: [0.0; NDOF], v: [0.0; NDOF], residual, iterations, averaged_over: 0.0 };
    e.q.copy_from_slice(&q[..NDOF]);
    e.v.copy_from_slice(&v[..NDOF]);
    e
}
