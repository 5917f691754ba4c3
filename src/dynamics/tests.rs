//! System tests of the coupled dynamics with the rigid track and the cone-on-crown geometry.
//! The short test route: tangent 5 m, transitions 30 m, circle 40 m (longer where a test
//! needs time to settle, said there).

use super::standins::ConeOnCrown;
use super::*;
use crate::geometry::placement::side_sign;
use crate::track::route::Route;
use crate::track::RigidTrack;
use crate::vehicle;
use std::sync::Arc;

/// The default parameters on the short test route at a speed in km/h.
fn params(speed_kmh: f64) -> Params {
    let mut p = Params::paper_default().unwrap();
    p.route = Route::short(800.0, 0.100);
    p.solver.speed = speed_kmh / 3.6;
    p
}

fn geometry(p: &Params) -> Arc<ConeOnCrown> {
    Arc::new(ConeOnCrown::from_params(p))
}

fn sim(p: Params) -> Simulation {
    let t = Box::new(RigidTrack::new(p.vehicle.half_wheelbase));
    let g = geometry(&p);
    Simulation::new(p, t, g).unwrap()
}

fn model(p: &Params) -> Model {
    Model::new(p.clone(), Box::new(RigidTrack::new(p.vehicle.half_wheelbase)), geometry(p)).unwrap()
}

/// Quasi-static outputs at the middle of the circle.
fn qs_outputs(p: &Params) -> (quasi_static::Equilibrium, Outputs) {
    let via_api = sim(p.clone()).quasi_static_outputs(p.route.analysis_position()).unwrap();
    let m = model(p);
    let s = p.route.analysis_position();
    let eq = quasi_static::solve(&m, s, p.solver.speed, &[[0.0; 2]; 2]).unwrap();
    let mut acc = vec![0.0; vehicle::NDOF];
    let out = m.evaluate(0.0, s, p.solver.speed, &eq.q, &eq.v, &[[0.0; 2]; 2], &mut acc).unwrap();
    assert_eq!(via_api.wheels, out.wheels);
    (eq, out)
}

fn loads(o: &Outputs) -> [f64; 4] {
    [0, 1, 2, 3].map(|k| o.wheels[k].vertical_load)
}

/// Static equilibrium on tangent track: from a disturbed start (carbody 5 mm down, 2 mm right,
/// leading wheelset moving left at 20 mm/s) the vehicle settles, and each wheel load equals a quarter of the weight
/// within 0.5 % (mean over the last 0.5 s of 6 s). The quasi-static solver gives the same
/// within 1e-6 relative (symmetry).
#[test]
fn static_equilibrium_on_tangent() {
    let mut p = params(60.0);
    p.route.tangent_in = 500.0;
    let quarter = 0.25 * p.vehicle.total_mass() * p.gravity;
    let mut s = sim(p.clone());
    for l in loads(s.outputs()) {
        assert!((l - quarter).abs() < 1e-6 * quarter, "quasi-static {l} vs {quarter}");
    }
    let mut st = s.state().clone();
    st.q[vehicle::ZC] += 0.005;
    st.q[vehicle::YC] += 0.002;
    st.v[vehicle::yw(0)] -= 0.02;
    s.set_state(st).unwrap();
    let mut mean = [0.0; 4];
    let n = 50;
    for k in 0..600 {
        s.step(0.01).unwrap();
        if k >= 600 - n {
            for (m, l) in mean.iter_mut().zip(loads(s.outputs())) {
                *m += l / n as f64;
            }
        }
    }
    for m in mean {
        assert!((m - quarter).abs() < 0.005 * quarter, "mean load {m} vs {quarter}");
    }
}

/// Lateral position of wheelset i in the bogie's track frame: its displacement from its own
/// centre line plus the curve's chord offset a^2 / (2 R) in the circle.
pub(super) fn wheelset_y(p: &Params, o: &Outputs, i: usize) -> f64 {
    o.wheelsets[i].lateral + 0.5 * p.vehicle.half_wheelbase.powi(2) / p.route.radius
}

/// The roll moment (about +X) of the contact forces on the wheels about the track centre line
/// at rail level, with the contact points at their displaced positions: wheelset centre
/// (Y_w, -r0 + Z_w) plus each contact's arm (`arm_moment`); M = y F_z - z F_y with F = -(rail
/// forces).
pub(super) fn contact_moment(p: &Params, o: &Outputs) -> f64 {
    o.wheels
        .iter()
        .enumerate()
        .map(|(k, w)| {
            let ws = &o.wheelsets[k / 2];
            let (y, z) = (wheelset_y(p, o, k / 2), -p.vehicle.wheel_radius + ws.vertical);
            -y * w.vertical_load + z * w.lateral_force + w.arm_moment
        })
        .sum()
}

/// The roll moment of the frame load m_i (a_y, a_z) (cant's share of gravity and centrifugal)
/// at the bodies' displaced centres (Y_i, -h_i + Z_i), at the middle of the circle.
pub(super) fn frame_moment(p: &Params, o: &Outputs) -> f64 {
    let tp = p.route.at(p.route.analysis_position());
    let (ay, az) = vehicle::frame_acceleration(p.gravity, p.solver.speed, tp.curvature, tp.cant);
    let y = [o.carbody[0], o.bogie[0], wheelset_y(p, o, 0), wheelset_y(p, o, 1)];
    let z = [o.carbody[1], o.bogie[1], o.wheelsets[0].vertical, o.wheelsets[1].vertical];
    let h = p.vehicle.cg_heights();
    let m = p.vehicle.body_masses();
    (0..4).map(|i| m[i] * (y[i] * az - (z[i] - h[i]) * ay)).sum()
}

/// The rigid estimate of the vehicle's load shift, sum over wheelsets of Q_L - Q_R =
/// -sum m_i h_i a_y / (s_c / 2) (bodies and contacts at their nominal positions).
fn rigid_shift(p: &Params) -> f64 {
    let tp = p.route.at(p.route.analysis_position());
    let (ay, _) = vehicle::frame_acceleration(p.gravity, p.solver.speed, tp.curvature, tp.cant);
    let mh: f64 =
        p.vehicle.body_masses().iter().zip(p.vehicle.cg_heights()).map(|(m, h)| m * h).sum();
    -mh * ay / (0.5 * p.route.contact_distance)
}

/// Balance speed sqrt(g R h / s) in the circle: the frame load's moment about the rail-level
/// centre comes only from the bodies' lateral displacements, and the left and right loads of
/// the vehicle (wheels 1 + 3 against 2 + 4) then follow the whole vehicle's moment balance
/// within 2 % of the mean load: (Q_L - Q_R) = (moment of the contacts' displacement from their
/// nominal +-s_c/2 - frame moment) / (s_c / 2). The raw left/right difference is
/// printed: with the hollow-tread stand-in the contacts move about 20 mm across the rail heads
/// when the running gear sits 10 mm towards the high rail, so raw equality does not hold.
#[test]
fn balance_speed_equal_loads() {
    let mut p = params(0.0);
    p.solver.speed = p.route.balance_speed(p.gravity);
    let (_, o) = qs_outputs(&p);
    let q = loads(&o);
    let b = 0.5 * p.route.contact_distance;
    let (l, r) = (q[0] + q[2], q[1] + q[3]);
    let shift_moment: f64 = o
        .wheels
        .iter()
        .enumerate()
        .map(|(k, w)| {
            let nominal = side_sign(k % 2) * b;
            (wheelset_y(&p, &o, k / 2) + w.contact_arm_y - nominal) * w.vertical_load
        })
        .sum();
    let expect = (shift_moment - frame_moment(&p, &o)) / b;
    println!("balance speed: left {l} N, right {r} N; expected difference {expect} N");
    assert!(
        ((l - r) - expect).abs() < 0.02 * 0.5 * (l + r),
        "left {l} vs right {r}, expected {expect}"
    );
    // The frame load itself has (almost) no moment: sqrt(g R h / s) is the small-angle balance.
    assert!(rigid_shift(&p).abs() < 5e-3 * p.static_wheel_load());
}

/// Balance speed sqrt(g R h / s) in the circle, the check as the task states it: left and right
/// loads (wheels 1 + 3 against 2 + 4) equal within 2 % of their mean. It holds where its
/// premise does, that the contacts stay at +-s_c / 2 in the track frame: a pure cone
/// (`tread_radius` 0) touches the crown where the crown's slope equals the cone's, a point
/// fixed on the rail head whatever the wheelset's lateral position (asserted within 1 mm).
/// Conicity 0.2 puts the wheelsets where the paper's Table 1 has them (-7.4 and -3.4 mm here;
/// the paper's -6.65 and 0.08 mm at 80 km/h, -7.0 and -4.0 mm at 100 km/h); a smaller conicity
/// lets the vehicle drift further out, and the weight's moment about the track centre,
/// m g y, grows with it (0.1: 15 and 11 mm, 3 %). With the real profiles the contacts
/// themselves move across the rail heads: `real_tests::real_balance_speed_loads`.
#[test]
fn balance_speed_equal_loads_with_contacts_fixed_on_the_rails() {
    let mut p = params(0.0);
    p.standin.conicity = 0.2;
    p.standin.tread_radius = 0.0;
    p.solver.speed = p.route.balance_speed(p.gravity);
    let (_, o) = qs_outputs(&p);
    let b = 0.5 * p.route.contact_distance;
    for (k, w) in o.wheels.iter().enumerate() {
        // From the rails under the wheelset (no versine: the wheelset's own track centre).
        let y = o.wheelsets[k / 2].lateral + w.contact_arm_y;
        let nominal = side_sign(k % 2) * b;
        assert!(
            (y - nominal).abs() < 1e-3,
            "wheel {}: contact at {y} m, nominal {nominal} m",
            k + 1
        );
    }
    let q = loads(&o);
    let (l, r) = (q[0] + q[2], q[1] + q[3]);
    let mean = 0.5 * (l + r);
    println!(
        "balance speed, pure cone 0.2: left {l:.0} N, right {r:.0} N, |L - R| / mean = {:.4}",
        (l - r).abs() / mean
    );
    assert!((l - r).abs() < 0.02 * mean, "left {l} vs right {r}");
}

/// Above the balance speed, the load shift matches the quasi-static moment balance of the
/// model's own masses m_i and centre heights h_i about the track centre at rail level, with
/// bodies and contacts at their displaced positions: contact moment + frame moment = 0 within
/// 1 % of the frame moment. The rigid estimate (nominal positions) is printed beside the
/// model's shift: the difference is the lean of the bodies and the contacts' shift.
#[test]
fn load_shift_matches_moment_balance() {
    for kmh in [100.0, 120.0] {
        let p = params(kmh);
        let (_, o) = qs_outputs(&p);
        let q = loads(&o);
        let (mc, mf) = (contact_moment(&p, &o), frame_moment(&p, &o));
        assert!((mc + mf).abs() < 0.01 * mf.abs(), "{kmh} km/h: contact {mc} vs frame {mf}");
        let shift = (q[0] - q[1]) + (q[2] - q[3]);
        println!("{kmh} km/h: shift {shift} N, rigid estimate {} N", rigid_shift(&p));
    }
}

/// The dynamic solution, run from the tangent through the transition into a long circle
/// (tangent 5 m, transition 30 m, circle 700 m) at 80 and 120 km/h, settles to the quasi-static
/// solver's wheelset lateral displacements and attack angles within 2 % and wheel loads within
/// 1 % of the static load. (The slowest mode, the carbody's sway at 0.56 Hz, decays at about
/// 0.22 1/s: after the 20 to 30 s in the circle the entry transient is down to about 1 %.)
#[test]
fn dynamic_settles_to_quasi_static() {
    for kmh in [80.0, 120.0] {
        let mut p = params(kmh);
        p.route.circle = 700.0;
        let (eq, oq) = qs_outputs(&p);
        let mut s = sim(p.clone());
        let t_end = (p.route.analysis_position() - p.solver.start_position) / p.solver.speed;
        let n = (t_end / 0.05) as usize;
        for _ in 0..n {
            s.step(0.05).unwrap();
        }
        let o = s.outputs();
        for i in 0..2 {
            let (y, a) = (o.wheelsets[i].lateral, o.wheelsets[i].attack_angle);
            let (yq, aq) = (eq.q[vehicle::yw(i)], -eq.q[vehicle::ww(i)]);
            assert!((y - yq).abs() < 0.02 * yq.abs(), "{kmh} km/h wheelset {i}: y {y} vs {yq}");
            assert!(
                (a - aq).abs() < 0.02 * aq.abs(),
                "{kmh} km/h wheelset {i}: attack {a} vs {aq}"
            );
        }
        for (l, lq) in loads(o).iter().zip(loads(&oq)) {
            assert!((l - lq).abs() < 0.01 * p.static_wheel_load(), "{kmh} km/h: load {l} vs {lq}");
        }
    }
}

/// Convergence: halving the internal step (step_safety 0.8 -> 0.4) changes the wheel loads by
/// less than 1 % of the static load, sampled every 0.05 s through transition and circle at
/// 100 km/h.
#[test]
fn halving_the_step_changes_loads_less_than_1_percent() {
    let p = params(100.0);
    let mut p2 = p.clone();
    p2.solver.step_safety = 0.5 * p.solver.step_safety;
    let (mut a, mut b) = (sim(p.clone()), sim(p2));
    let q0 = p.static_wheel_load();
    let mut worst = 0.0f64;
    let t_end = p.route.length() / p.solver.speed;
    for _ in 0..(t_end / 0.05) as usize {
        a.step(0.05).unwrap();
        b.step(0.05).unwrap();
        for (x, y) in loads(a.outputs()).iter().zip(loads(b.outputs())) {
            worst = worst.max((x - y).abs() / q0);
        }
    }
    println!("halving the step: largest load change {worst} of the static load");
    assert!(worst < 0.01, "largest load change {worst}");
}

/// The energy tests' vehicle: `kmh` on 100 m of tangent track, suspension dampers, the
/// contact's damping and friction off.
fn undamped_frictionless(kmh: f64) -> Params {
    let mut p = params(kmh);
    p.route.tangent_in = 100.0;
    p.contact.friction = 0.0;
    p.contact.normal_damping = 0.0;
    for c in
        ["primary_cx", "primary_cy", "primary_cz", "secondary_cx", "secondary_cy", "secondary_cz"]
    {
        p.set(&format!("vehicle.{c}"), 0.0).unwrap();
    }
    p
}

/// The energy tests' disturbance: carbody dropped 4 mm and rolled 2 mrad, leading wheelset and
/// bogie pushed sideways at 0.02 m/s, the leading wheelset pushed down at `bounce` (m/s).
fn disturb(s: &mut Simulation, bounce: f64) {
    let mut st = s.state().clone();
    st.q[vehicle::ZC] += 0.004;
    st.q[vehicle::RC] += 0.002;
    st.v[vehicle::yw(0)] += 0.02;
    st.v[vehicle::zw(0)] += bounce;
    st.v[vehicle::YT] += 0.02;
    s.set_state(st).unwrap();
}

/// Energy: with damping and creep off (all dampers 0, friction 0) on tangent track, from a
/// disturbed start, the total energy (kinetic + springs + Hertz + gravity) drifts less than
/// 0.1 % of the disturbance's energy over 1 s.
#[test]
fn energy_conserved_without_damping_and_creep() {
    let mut s = sim(undamped_frictionless(72.0));
    let e_eq = s.energy();
    disturb(&mut s, 0.0);
    let e0 = s.energy();
    let disturbance = e0 - e_eq;
    assert!(disturbance > 1.0, "disturbance {disturbance} J");
    let mut worst = 0.0f64;
    for _ in 0..100 {
        s.step(0.01).unwrap();
        worst = worst.max((s.energy() - e0).abs());
    }
    println!("energy drift {worst} J of a {disturbance} J disturbance");
    assert!(worst < 1e-3 * disturbance, "drift {worst} J of {disturbance} J");
}

/// Hunt and Crossley's contact damping dissipates: the energy test's disturbed vehicle (no
/// suspension damping, no friction), with the leading wheelset also kicked downwards at
/// 0.02 m/s (its bounce on the Hertz springs), run with `contact.normal_damping` = 1 s/m,
/// never gains energy beyond 1e-3 of the disturbance, and within 1 s it loses at least half
/// the kick's kinetic energy (measured: 0.440 J, the kick's 0.440 J). A wrong sign of the
/// approach rate would feed energy in.
/// (The undamped run's measured energy swings by up to 1.3 J here: with the step near the
/// stability limit of the bounce on the Hertz springs, the explicit scheme's velocities make
/// that mode's energy oscillate, which is why the conservation test leaves the bounce alone.)
#[test]
fn hunt_crossley_contact_damping_dissipates() {
    let p = undamped_frictionless(72.0);
    let run = |alpha: f64| -> (f64, Vec<f64>) {
        let mut q = p.clone();
        q.set("contact.normal_damping", alpha).unwrap();
        let mut s = sim(q);
        let e_eq = s.energy();
        disturb(&mut s, 0.02);
        let mut e = vec![s.energy()];
        for _ in 0..100 {
            s.step(0.01).unwrap();
            e.push(s.energy());
        }
        (e[0] - e_eq, e)
    };
    let (disturbance, elastic) = run(0.0);
    let (_, damped) = run(1.0);
    let loss = damped[0] - damped[100];
    let kick = 0.5 * p.vehicle.wheelset_mass * 0.02f64.powi(2);
    println!(
        "disturbance {disturbance} J, kick {kick} J: after 1 s elastic {} J, damped {} J",
        elastic[100] - elastic[0],
        damped[100] - damped[0]
    );
    assert!(damped.iter().all(|&e| e < damped[0] + 1e-3 * disturbance), "damped run gained energy");
    assert!(loss > 0.5 * kick, "loss {loss} J, kick {kick} J");
}

/// The paper's trend (Table 1): the left-right load difference of both wheelsets grows with
/// speed 80 -> 100 -> 120 km/h (quasi-static solution in the circle's middle).
#[test]
fn load_difference_grows_with_speed() {
    let mut last = [f64::NEG_INFINITY; 2];
    for kmh in [80.0, 100.0, 120.0] {
        let (_, o) = qs_outputs(&params(kmh));
        let q = loads(&o);
        for i in 0..2 {
            let d = q[2 * i] - q[2 * i + 1];
            assert!(d > last[i], "{kmh} km/h wheelset {i}: {d} after {}", last[i]);
            last[i] = d;
        }
    }
}

/// Snapshots: the serialized state restores to an identical continuation.
#[test]
fn state_round_trip_through_json() {
    let p = params(100.0);
    let mut a = sim(p.clone());
    a.step(0.3).unwrap();
    let text = serde_json::to_string(a.state()).unwrap();
    let mut b = sim(p);
    b.set_state(serde_json::from_str(&text).unwrap()).unwrap();
    a.step(0.1).unwrap();
    b.step(0.1).unwrap();
    assert_eq!(a.outputs(), b.outputs());
}

/// Bad inputs give errors with reasons: a non-positive step, a lifted wheelset (both wheels off
/// the rails; on the treads, so without the flange hint of
/// `real_tests::a_wheelset_lost_at_the_flange_names_the_limit`), a wrong-sized state.
#[test]
fn errors_name_the_reason() {
    let mut s = sim(params(100.0));
    assert!(s.step(0.0).unwrap_err().contains("dt"));
    assert!(s.step(f64::NAN).unwrap_err().contains("dt"));
    let mut st = s.state().clone();
    st.q[vehicle::zw(1)] = -0.01;
    let e = s.set_state(st).unwrap_err();
    assert!(e.contains("wheelset 2 lost contact") && !e.contains("at the flange"), "{e}");
    let mut st = s.state().clone();
    st.q.pop();
    assert!(s.set_state(st).unwrap_err().contains("state.q"));
    assert!(s.set_speed(-1.0).is_err());
}

/// Any communication step is accepted: sub-steps make up odd steps, and speed may change.
#[test]
fn odd_steps_and_speed_change() {
    let mut s = sim(params(100.0));
    s.step(0.0123).unwrap();
    s.step(1e-5).unwrap();
    s.set_speed(20.0).unwrap();
    s.step(0.2).unwrap();
    assert!((s.outputs().speed - 20.0).abs() < 1e-12);
    assert!(s.outputs().time > 0.2123);
}

/// With friction and damping off, the generalised forces are the negative gradient of
/// `Model::energy` (central differences, h = 1e-7) within 2e-3 of the largest force, at a state
/// reached 0.3 s after a carbody roll disturbance (all 16 displacement DOFs). Not exact: the
/// Hertz approach is linearised about the rigid contact pose, so its gradient misses terms of
/// order approach x d(delta)/dy (about 1e-3 of the lateral contact force with the arc tread).
#[test]
fn forces_are_the_energy_gradient() {
    let mut p = params(72.0);
    p.route.tangent_in = 100.0;
    p.contact.friction = 0.0;
    for c in
        ["primary_cx", "primary_cy", "primary_cz", "secondary_cx", "secondary_cy", "secondary_cz"]
    {
        p.set(&format!("vehicle.{c}"), 0.0).unwrap();
    }
    let mut s = sim(p);
    let mut st = s.state().clone();
    st.q[vehicle::RC] += 0.002;
    st.v[vehicle::yw(0)] += 0.02;
    s.set_state(st).unwrap();
    for _ in 0..30 {
        s.step(0.01).unwrap();
    }
    let (m, st) = (s.model(), s.state());
    let v = vec![0.0; st.q.len()];
    let a = m.vehicle_acc(st.s, st.speed, &st.q, &v, &st.wear_depth).unwrap();
    let f: Vec<f64> = (0..16).map(|d| a[d] * m.mass[d]).collect();
    let fmax = f.iter().fold(0.0f64, |x, y| x.max(y.abs()));
    for d in 0..16 {
        let h = 1e-7;
        let mut qp = st.q.clone();
        qp[d] += h;
        let mut qm = st.q.clone();
        qm[d] -= h;
        let e = |q: &[f64]| m.energy(st.s, st.speed, q, &v, &st.wear_depth);
        let grad = (e(&qp) - e(&qm)) / (2.0 * h);
        assert!((f[d] + grad).abs() < 2e-3 * fmax, "DOF {d}: force {} vs -grad {}", f[d], -grad);
    }
}

/// A stand-in with a second contact per wheel: a copy of the tread contact at a chosen
/// separation (and contact angle), to check the summation over contact points.
struct TwoPoint {
    inner: ConeOnCrown,
    separation: f64,
    angle: Option<f64>,
}

impl crate::geometry::ContactGeometry for TwoPoint {
    fn evaluate(&self, pose: &crate::geometry::WheelsetPose) -> crate::geometry::WheelsetGeometry {
        let mut g = self.inner.evaluate(pose);
        for w in g.wheels.iter_mut() {
            let mut second = w.points[0];
            second.separation = self.separation;
            if let Some(a) = self.angle {
                second.contact_angle = a;
            }
            w.points[1] = second;
            w.count = 2;
        }
        g
    }
}

/// A second contact carries its own normal load: an identical copy at zero separation doubles
/// each wheel's normal load at the same state (1e-9 relative) and reports half of it as the
/// flange load; a copy separated by more than the approach carries nothing; a steep second
/// contact (1.2 rad) adds its eq. (2) lateral component P sin(delta) pushing the rail outwards.
#[test]
fn second_contact_carries_its_own_load() {
    let p = params(100.0);
    let m1 = model(&p);
    let s = p.route.analysis_position();
    let eq = quasi_static::solve(&m1, s, p.solver.speed, &[[0.0; 2]; 2]).unwrap();
    let eval = |g: TwoPoint| {
        let m = Model::new(p.clone(), Box::new(RigidTrack::new(1.25)), Arc::new(g)).unwrap();
        let mut acc = vec![0.0; vehicle::NDOF];
        m.evaluate(0.0, s, p.solver.speed, &eq.q, &eq.v, &[[0.0; 2]; 2], &mut acc).unwrap()
    };
    let mut acc = vec![0.0; vehicle::NDOF];
    let one = m1.evaluate(0.0, s, p.solver.speed, &eq.q, &eq.v, &[[0.0; 2]; 2], &mut acc).unwrap();
    let inner = ConeOnCrown::from_params(&p);
    let two = eval(TwoPoint { inner: inner.clone(), separation: 0.0, angle: None });
    let far = eval(TwoPoint { inner: inner.clone(), separation: 1e-3, angle: None });
    let steep = eval(TwoPoint { inner, separation: 0.0, angle: Some(1.2) });
    for k in 0..4 {
        let n1 = one.wheels[k].normal_load;
        assert!((two.wheels[k].normal_load - 2.0 * n1).abs() < 1e-9 * n1);
        assert!((two.wheels[k].flange_normal_load - n1).abs() < 1e-9 * n1);
        assert_eq!(two.wheels[k].contacts, 2);
        assert!((far.wheels[k].normal_load - n1).abs() < 1e-9 * n1);
        assert_eq!(far.wheels[k].flange_normal_load, 0.0);
        // Outwards is -Y on the left rail (k even), +Y on the right.
        let out = if k % 2 == 0 { -1.0 } else { 1.0 };
        let extra = out * (steep.wheels[k].lateral_force - one.wheels[k].lateral_force);
        assert!(
            extra > 0.5 * steep.wheels[k].flange_normal_load * 1.2f64.sin(),
            "wheel {k}: {extra}"
        );
    }
}

/// A rigid track that reports a given highest circular frequency.
struct StiffTrack(RigidTrack, f64);

impl crate::track::TrackModel for StiffTrack {
    fn dof(&self) -> usize {
        0
    }
    fn wheel_positions(&self) -> [[f64; 2]; 2] {
        self.0.wheel_positions()
    }
    fn accelerations(&self, _: &[f64], _: &[f64], _: &crate::track::WheelForces, _: &mut [f64]) {}
    fn rail_under_wheels(&self, q: &[f64], v: &[f64]) -> [[crate::track::RailMotion; 2]; 2] {
        self.0.rail_under_wheels(q, v)
    }
    fn max_circular_frequency(&self) -> f64 {
        self.1
    }
}

/// The internal step follows the highest natural frequency: without damping and creep the
/// stiffest vehicle mode is the wheelset roll on its Hertz springs, omega^2 = 2 k_H Y^2 / I_wx
/// with the linearised k_H = 1.5 C_H^(2/3) P^(1/3) cos^2(delta) (eq. 1), so dt = safety x 2 /
/// omega within 3 %; a track reporting 40 000 rad/s sets dt = 2 safety / sqrt(omega^2 + 40000^2)
/// within 1 %.
#[test]
fn internal_step_from_highest_frequency() {
    let p = undamped_frictionless(100.0);
    let mut s = sim(p.clone());
    let w = s.outputs().wheels[0];
    let kh = 1.5
        * p.contact.hertz_coefficient.powf(2.0 / 3.0)
        * w.normal_load.cbrt()
        * w.contact_angle.cos().powi(2);
    let omega = (2.0 * kh * w.contact_arm_y.powi(2) / p.vehicle.wheelset_roll_inertia).sqrt();
    let dt = s.internal_step().unwrap();
    let two_safety = 2.0 * p.solver.step_safety;
    assert!((dt * omega / two_safety - 1.0).abs() < 0.03, "dt {dt}, omega {omega}");
    let stiff = StiffTrack(RigidTrack::new(1.25), 4.0e4);
    let mut s2 = Simulation::new(p.clone(), Box::new(stiff), geometry(&p)).unwrap();
    let dt2 = s2.internal_step().unwrap();
    let expect = two_safety / (omega * omega + 1.6e9).sqrt();
    assert!((dt2 / expect - 1.0).abs() < 0.01, "dt {dt2} vs {expect}");
}

/// The flexible track (`crate::track::FlexibleTrack`, 40 modes per rail and direction to keep
/// the test short) on tangent track at 60 km/h: the start-up places vehicle and track in their
/// joint static equilibrium, so over 0.2 s each wheel load stays at a quarter of the weight
/// within 0.5 % and the rail deflection under each wheel within 1 % of its start value, which is
/// downwards (positive) and of the order of a millimetre (0.3 to 3 mm).
#[test]
fn flexible_track_static_start() {
    use crate::track::{FlexibleTrack, TrackParams};
    let mut p = params(60.0);
    p.route.tangent_in = 100.0;
    let tp = TrackParams { mode_count: 40, ..TrackParams::default() };
    let track = FlexibleTrack::centred(tp, p.vehicle.half_wheelbase).unwrap();
    let mut s = Simulation::new(p.clone(), Box::new(track), geometry(&p)).unwrap();
    let quarter = 0.25 * p.vehicle.total_mass() * p.gravity;
    let start: Vec<f64> = s.outputs().wheels.iter().map(|w| w.rail_vertical).collect();
    for &d in &start {
        assert!(d > 3e-4 && d < 3e-3, "static rail deflection {d}");
    }
    for _ in 0..20 {
        s.step(0.01).unwrap();
        for (k, w) in s.outputs().wheels.iter().enumerate() {
            assert!(
                (w.vertical_load - quarter).abs() < 0.005 * quarter,
                "wheel {k}: {}",
                w.vertical_load
            );
            assert!(
                (w.rail_vertical - start[k]).abs() < 0.01 * start[k],
                "wheel {k}: {} vs {}",
                w.rail_vertical,
                start[k]
            );
        }
    }
}

/// Energy of the coupled system with the flexible track (40 modes): with every damper of
/// vehicle and track off and no creep, the total energy (vehicle + Hertz + track's
/// `mechanical_energy`) drifts less than 0.1 % of a disturbance's energy over 0.5 s. This checks
/// that the forces passed to the track and the rail motion read back are work-conjugate.
#[test]
fn flexible_track_energy_conserved() {
    use crate::track::{FlexibleTrack, TrackParams};
    let p = undamped_frictionless(60.0);
    let tp = TrackParams::undamped(40);
    let track = FlexibleTrack::centred(tp, p.vehicle.half_wheelbase).unwrap();
    let mut s = Simulation::new(p.clone(), Box::new(track), geometry(&p)).unwrap();
    let e_eq = s.energy();
    let mut st = s.state().clone();
    st.q[vehicle::ZC] += 0.004;
    st.q[vehicle::RC] += 0.002;
    st.v[vehicle::yw(0)] += 0.02;
    s.set_state(st).unwrap();
    let e0 = s.energy();
    let mut worst = 0.0f64;
    for _ in 0..50 {
        s.step(0.01).unwrap();
        worst = worst.max((s.energy() - e0).abs());
    }
    println!("flexible track: energy drift {worst} J of {} J", e0 - e_eq);
    assert!(worst < 1e-3 * (e0 - e_eq), "drift {worst} J of {} J", e0 - e_eq);
}

/// The amplification matrix of Zhai's method (psi = phi = 1/2) for the damped oscillator
/// x'' = -omega^2 x - 2 xi omega x' at the step dt: the map of (x, v dt, a- dt^2).
fn zhai_amplification(omega_dt: f64, xi: f64) -> nalgebra::Matrix3<f64> {
    let (psi, phi) = (0.5, 0.5);
    nalgebra::Matrix3::from_columns(&[0, 1, 2].map(|j| {
        let mut s = [0.0; 3];
        s[j] = 1.0;
        let [x, v, am] = s;
        let a = -omega_dt * omega_dt * x - 2.0 * xi * omega_dt * v;
        nalgebra::Vector3::new(
            x + v + (0.5 + psi) * a - psi * am,
            v + (1.0 + phi) * a - phi * am,
            a,
        )
    }))
}

fn spectral_radius(m: nalgebra::Matrix3<f64>) -> f64 {
    m.complex_eigenvalues().iter().map(|z| z.norm()).fold(0.0, f64::max)
}

/// The step limit `zhai_step_limit` = 2 / (sqrt(omega^2 + c^2) + c): at safety 0.9 Zhai's
/// method is stable (spectral radius of the amplification matrix <= 1 + 1e-9) for damping
/// ratios 0 to 20; the central difference's damped limit 2 / (sqrt(omega^2 + c^2/4) + c/2),
/// used before, is not at safety 0.6 and damping ratio 1 (radius > 1.05), so the check can fail.
#[test]
fn zhai_step_limit_is_stable_for_every_damping_ratio() {
    use super::system::zhai_step_limit;
    let omega = 3.0e4;
    for xi in [0.0, 0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 2.0, 5.0, 20.0] {
        let c = 2.0 * xi * omega;
        let dt = 0.9 * zhai_step_limit(omega * omega, c);
        let r = spectral_radius(zhai_amplification(omega * dt, xi));
        assert!(r <= 1.0 + 1e-9, "damping ratio {xi}: spectral radius {r}");
    }
    let (xi, c) = (1.0, 2.0 * omega);
    let old = 0.6 * 2.0 / ((omega * omega + 0.25 * c * c).sqrt() + 0.5 * c);
    let r = spectral_radius(zhai_amplification(omega * old, xi));
    println!("old damped limit at safety 0.6, damping ratio 1: spectral radius {r}");
    assert!(r > 1.05, "radius {r}");
}

/// Determinism: the coupled run on the flexible track (60 modes, implicit creep, disturbed
/// start) gives bit-identical states run to run and on other threads (two at once), as the
/// FMU's snapshots and users' regression runs need (0.05 s, 50 communication steps).
#[test]
fn flexible_track_runs_are_bit_identical_across_runs_and_threads() {
    use crate::track::{FlexibleTrack, TrackParams};
    let run = || {
        let p = params(100.0);
        let tp = TrackParams { mode_count: 60, ..TrackParams::default() };
        let track = FlexibleTrack::centred(tp, p.vehicle.half_wheelbase).unwrap();
        let g = geometry(&p);
        let mut s = Simulation::new(p, Box::new(track), g).unwrap();
        let mut st = s.state().clone();
        st.v[vehicle::yw(0)] += 0.05;
        s.set_state(st).unwrap();
        for _ in 0..50 {
            s.step(1e-3).unwrap();
        }
        let st = s.state();
        st.q.iter().chain(&st.v).chain(&st.a).map(|x| x.to_bits()).collect::<Vec<u64>>()
    };
    let here = run();
    let threads: Vec<_> = (0..2).map(|_| std::thread::spawn(run)).collect();
    for t in threads {
        assert!(t.join().unwrap() == here, "a run on another thread differs");
    }
    assert!(run() == here, "a second run differs");
}
