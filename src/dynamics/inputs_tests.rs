//! The inputs' physics with the rigid track and the cone-on-crown geometry, on tangent track
//! (the short test route with a 500 m tangent): irregularity offsets, friction factors, brake
//! torques and carbody loads against hand balances and the creep law.

use super::standins::ConeOnCrown;
use super::wheel_rail::kalker_coefficients;
use super::*;
use crate::track::irregularity::RailOffsets;
use crate::track::route::Route;
use crate::track::RigidTrack;
use crate::vehicle;

fn params(speed_kmh: f64) -> Params {
    let mut p = Params::paper_default().unwrap();
    p.route = Route::short(800.0, 0.100);
    p.route.tangent_in = 500.0;
    p.solver.speed = speed_kmh / 3.6;
    p
}

/// The simulation at its start equilibrium (quasi-static) with `inputs`.
fn start(p: &Params, inputs: &ExternalInputs) -> Simulation {
    let t = Box::new(RigidTrack::new(p.vehicle.half_wheelbase));
    let g = Arc::new(ConeOnCrown::from_params(p));
    Simulation::with_inputs(p.clone(), t, g, inputs).unwrap()
}

fn loads(o: &Outputs) -> [f64; 4] {
    [0, 1, 2, 3].map(|k| o.wheels[k].vertical_load)
}

fn level(v: f64) -> RailOffsets {
    RailOffsets { lateral: [0.0; 2], vertical: [v; 2] }
}

/// A vertical irregularity (mean level, +down) under both wheelsets moves the whole vehicle
/// down by it on the rigid track and leaves every load as it was (a rigid-body motion:
/// reference, the unshifted equilibrium; 1e-9 m and 1e-9 of the load). Under the leading
/// wheelset only, the bogie pitches over it (8e-4 rad for 2 mm): that wheelset moves by it
/// (1e-3 of the offset) and the loads stay within 0.5 % of the static load (measured 0.23 %:
/// the bogie's pitch shears the primary springs' longitudinal stiffness at the axle boxes
/// below its centre, which nothing relieves in a model without longitudinal DOFs).
#[test]
fn vertical_irregularity_shifts_the_wheelset_and_keeps_the_loads() {
    let p = params(80.0);
    let base = start(&p, &ExternalInputs::default());
    let q0 = base.outputs().wheelsets;
    let l0 = loads(base.outputs());
    let quarter = p.static_wheel_load();
    let v = 0.002;
    let inputs = ExternalInputs { rail_offsets: [level(v); 2], ..Default::default() };
    let all = start(&p, &inputs);
    for (i, w0) in q0.iter().enumerate() {
        let dz = all.outputs().wheelsets[i].vertical - w0.vertical;
        assert!((dz - v).abs() < 1e-9, "wheelset {i}: moved {dz} m for {v} m");
    }
    for (a, b) in loads(all.outputs()).iter().zip(l0) {
        assert!((a - b).abs() < 1e-9 * quarter, "load {a} vs {b}");
    }
    let lead = ExternalInputs { rail_offsets: [level(v), level(0.0)], ..Default::default() };
    let one = start(&p, &lead);
    let dz = [0, 1].map(|i| one.outputs().wheelsets[i].vertical - q0[i].vertical);
    assert!((dz[0] - v).abs() < 1e-3 * v && dz[1].abs() < 1e-3 * v, "moved {dz:?}");
    for (a, b) in loads(one.outputs()).iter().zip(l0) {
        assert!((a - b).abs() < 5e-3 * quarter, "load {a} vs {b}");
    }
}

/// The same as a jump of the input in a running simulation (0.03 mm under both wheelsets, set
/// between two steps; below the static Hertz approach of about 0.07 mm: a larger drop lifts
/// the wheels off the rails and the step fails with that reason): after 1.5 s the wheelsets
/// sit 0.03 mm lower (within 2 %) and the
/// loads are back at their values before the jump (within 0.5 % of the static load).
#[test]
fn irregularity_jump_settles_to_the_shifted_equilibrium() {
    let p = params(80.0);
    let mut s = start(&p, &ExternalInputs::default());
    let q0 = s.outputs().wheelsets;
    let l0 = loads(s.outputs());
    s.step(0.1).unwrap();
    let v = 3e-5;
    s.set_inputs(&ExternalInputs { rail_offsets: [level(v); 2], ..Default::default() }).unwrap();
    for _ in 0..30 {
        s.step(0.05).unwrap();
    }
    for (i, w0) in q0.iter().enumerate() {
        let dz = s.outputs().wheelsets[i].vertical - w0.vertical;
        assert!((dz - v).abs() < 0.02 * v, "wheelset {i}: moved {dz} m for {v} m");
    }
    for (a, b) in loads(s.outputs()).iter().zip(l0) {
        assert!((a - b).abs() < 5e-3 * p.static_wheel_load(), "load {a} vs {b}");
    }
    assert_eq!(s.state().inputs.rail_offsets, [level(v); 2], "the state carries the inputs");
}

/// With the wheelset's rolling slowed by 5 % of V / r0 (creepage 0.05, far beyond
/// saturation), the creep force resultant of each wheel is the Shen-Hedrick-Elkins limit f N
/// (u >= 3: exactly f N, 1e-9 relative). A friction factor 0.5 on rail 1 halves it on the
/// wheels of rail 1 (0.5 f N at the same loads) and leaves rail 2's wheels bit for bit.
#[test]
fn friction_factor_halves_the_saturated_creep_forces_on_its_rail() {
    let p = params(80.0);
    let mut s = start(&p, &ExternalInputs::default());
    let mut st = s.state().clone();
    for i in 0..2 {
        st.v[vehicle::sw(i)] -= 0.05 * p.solver.speed / p.vehicle.wheel_radius;
    }
    s.set_state(st.clone()).unwrap();
    let full = s.outputs().clone();
    st.inputs.friction_factor = [0.5, 1.0];
    s.set_state(st).unwrap();
    let half = s.outputs().clone();
    for k in 0..4 {
        let (a, b) = (&full.wheels[k], &half.wheels[k]);
        assert_eq!(a.normal_load, b.normal_load, "wheel {k}: the loads do not see friction");
        let resultant = |w: &WheelOutput| w.long_creep_force.hypot(w.lat_creep_force);
        let f = p.contact.friction;
        assert!((resultant(a) - f * a.normal_load).abs() < 1e-9 * f * a.normal_load, "wheel {k}");
        if k % 2 == 0 {
            let limit = 0.5 * f * b.normal_load;
            assert!((resultant(b) - limit).abs() < 1e-9 * limit, "wheel {k}: {}", resultant(b));
        } else {
            assert_eq!(a, b, "wheel {k} on rail 2");
        }
    }
}

/// A brake torque T on the leading wheelset: in the steady state (the start equilibrium, and a
/// running simulation 1 s after the torque is applied) its two longitudinal creep forces sum
/// to -T / r0 (the spin balance about the axle; the contacts sit at the rolling radius r0 on
/// the centred cone; 1 % for the spin moment's share and, in the run, the decay), the trailing
/// wheelset carries none (1 % of T / r0), and below saturation each wheel's force follows
/// Kalker's linear law F_x = -G a b C11 xi_x times the Shen-Hedrick-Elkins reduction
/// 1 - u0 / 3 + u0^2 / 27 of the resultant (u0 = |F_linear| / (f N) = u / ratio, u = |F| / (f N)
/// about 0.13 here with the spin's lateral force; 1e-6).
#[test]
fn brake_torque_is_carried_by_the_longitudinal_creep_forces() {
    let p = params(80.0);
    let t = 500.0;
    let brake = ExternalInputs { brake_torque: [t, 0.0], ..Default::default() };
    let expected = -t / p.vehicle.wheel_radius;
    let check = |o: &Outputs, tol: f64| {
        let total =
            [0, 1].map(|i| o.wheels[2 * i].long_creep_force + o.wheels[2 * i + 1].long_creep_force);
        assert!((total[0] - expected).abs() < tol * expected.abs(), "{total:?} vs {expected}");
        assert!(total[1].abs() < 0.01 * expected.abs(), "trailing wheelset: {}", total[1]);
    };
    let s = start(&p, &brake);
    check(s.outputs(), 0.01);
    for k in 0..2 {
        let w = &s.outputs().wheels[k];
        let c = kalker_coefficients(w.semi_axis_a / w.semi_axis_b, p.contact.poisson);
        let linear =
            -p.contact.shear_modulus * w.semi_axis_a * w.semi_axis_b * c[0] * w.creepage_long;
        let ratio = w.long_creep_force / linear;
        let u = w.long_creep_force.hypot(w.lat_creep_force) / (p.contact.friction * w.normal_load);
        let u0 = u / ratio;
        let she = 1.0 - u0 / 3.0 + u0 * u0 / 27.0;
        assert!(u0 < 3.0 && (ratio - she).abs() < 1e-6, "wheel {k}: ratio {ratio}, law {she}");
    }
    let mut run = start(&p, &ExternalInputs::default());
    run.step(0.1).unwrap();
    run.set_inputs(&brake).unwrap();
    for _ in 0..20 {
        run.step(0.05).unwrap();
    }
    check(run.outputs(), 0.01);
}

/// A brake torque far beyond adhesion (5e4 N m against about 1.8e4 N m of f N r0 for the
/// wheelset) stops the wheelset's rotation within a fraction of a second: the step fails with
/// the reason named, it never runs on with a wheel turning backwards.
#[test]
fn brake_torque_beyond_adhesion_is_refused_by_the_step() {
    let p = params(80.0);
    let mut s = start(&p, &ExternalInputs::default());
    s.set_inputs(&ExternalInputs { brake_torque: [5e4, 0.0], ..Default::default() }).unwrap();
    let mut err = None;
    for _ in 0..40 {
        if let Err(e) = s.step(0.05) {
            err = Some(e);
            break;
        }
    }
    let e = err.expect("the locked wheelset is refused");
    assert!(e.contains("stopped rolling") && e.contains("adhesion"), "{e}");
}

/// External carbody loads (lateral 10 kN, vertical 20 kN, roll moment 5 kN m at the carbody's
/// centre of gravity) in the start equilibrium on tangent track, against the hand balance of
/// the whole half vehicle: the vertical loads sum to the weight plus F_z (1e-6), the lateral
/// forces on the rails to F_y (1e-6), and the roll moments about the track centre at rail
/// level, with the bodies and contacts at their displaced positions, leave a residual of
/// 828 N m of 22.8 kN m (3.6 %). That residual is the suspension's, and it is exact: the
/// springs are linear, their incremental forces F (the load beyond the static preload P)
/// acting at the undeflected attachments, while the preload's own P-delta terms are modelled
/// (`vehicle::suspension_forces`). Summed over all bodies, the internal forces of a spring pair
/// then leave the moment e x F, e the relative translation of the two bodies' centres and F
/// the pair's incremental force on the upper body, found here from each lower body's
/// equilibrium alone (carbody: F = (-F_y, -F_z); wheelset i: minus its rail forces and its
/// weight, plus the preloads). The balance with these terms closes to 1e-8 of the external
/// moment (measured 2e-11: round-off and the start solver's tolerance). Of the 828 N m,
/// 848 N m are the secondary pair's: the added load F_z through the springs' lateral shear,
/// less F_y through their vertical deflection under F_z; a geometrically nonlinear suspension
/// would carry them (docs/physics.md, Known limits). The rigid estimate of the load shift,
/// (Q_R - Q_L) s_c / 2 = F_y h_c + M over both wheelsets, is printed beside the model's and is
/// exceeded by it (measured 39.7 kN against 29.3 kN: the bodies lean and shift towards the
/// force, and their weight's moment adds to the shift).
#[test]
fn carbody_loads_shift_the_wheel_loads_as_the_balance_says() {
    let p = params(80.0);
    let (fy, fz, mx) = (10e3, 20e3, 5e3);
    let inputs = ExternalInputs {
        carbody: CarbodyLoads { lateral: fy, vertical: fz, roll_moment: mx },
        ..Default::default()
    };
    let s = start(&p, &inputs);
    let o = s.outputs();
    let g = p.gravity;
    let weight = p.vehicle.total_mass() * g;
    let q = loads(o);
    let sum: f64 = q.iter().sum();
    assert!((sum - weight - fz).abs() < 1e-6 * weight, "loads {sum} vs {}", weight + fz);
    let lateral: f64 = o.wheels.iter().map(|w| w.lateral_force).sum();
    assert!((lateral - fy).abs() < 1e-6 * weight, "lateral {lateral} vs {fy}");
    // Roll moments about +X at rail level (y right, z down; M = y F_z - z F_y).
    let h = p.vehicle.cg_heights();
    let m = p.vehicle.body_masses();
    let y = [o.carbody[0], o.bogie[0], o.wheelsets[0].lateral, o.wheelsets[1].lateral];
    let gravity: f64 = (0..4).map(|b| m[b] * g * y[b]).sum();
    let external = y[0] * fz - (o.carbody[1] - h[0]) * fy + mx;
    let contacts: f64 = o
        .wheels
        .iter()
        .enumerate()
        .map(|(k, w)| {
            let ws = &o.wheelsets[k / 2];
            let z = -p.vehicle.wheel_radius + ws.vertical;
            -ws.lateral * w.vertical_load + z * w.lateral_force + w.arm_moment
        })
        .sum();
    let residual = contacts + gravity + external;
    // The linear suspension's e x F per spring pair (upper body, lower body).
    let cross = |e: [f64; 2], f: [f64; 2]| e[0] * f[1] - e[1] * f[0];
    let (yt, zt) = (o.bogie[0], o.bogie[1]);
    let secondary = cross([o.carbody[0] - yt, o.carbody[1] - zt], [-fy, -fz]);
    let primary_preload = 0.5 * (m[0] + m[1]) * g;
    let primary: f64 = (0..2)
        .map(|i| {
            let ws = &o.wheelsets[i];
            let (l, r) = (&o.wheels[2 * i], &o.wheels[2 * i + 1]);
            let f = [
                -(l.lateral_force + r.lateral_force),
                -(l.vertical_load + r.vertical_load) + m[2 + i] * g + primary_preload,
            ];
            cross([yt - ws.lateral, zt - ws.vertical], f)
        })
        .sum();
    let suspension = -(secondary + primary);
    println!(
        "carbody loads: moment residual {residual:.1} N m of {external:.1} N m; the linear \
         suspension's e x F {suspension:.1} N m (secondary {:.1}), left {:.1e} N m",
        -secondary,
        residual - suspension
    );
    assert!(
        (residual - suspension).abs() < 1e-8 * external.abs(),
        "moment residual {residual} against the suspension's {suspension} of {external}"
    );
    let b = 0.5 * p.route.contact_distance;
    let shift = (q[1] + q[3]) - (q[0] + q[2]);
    let rigid = (fy * h[0] + mx) / b;
    println!("carbody loads: shift Q_R - Q_L {shift:.0} N, rigid estimate {rigid:.0} N");
    assert!(shift > rigid && y[0] > 0.0, "shift {shift} vs rigid {rigid}, carbody at {} m", y[0]);
}

/// Bad inputs are refused with the input named: NaN, a friction factor outside [0, 3] or
/// whose product with f exceeds 1, an offset beyond 50 mm; the simulation keeps its inputs.
#[test]
fn bad_inputs_are_refused() {
    let p = params(80.0);
    let mut s = start(&p, &ExternalInputs::default());
    let good = s.state().inputs.clone();
    let mut cases = vec![];
    let mut a = good.clone();
    a.friction_factor[1] = f64::NAN;
    cases.push((a, "rail[2].friction_factor"));
    let mut a = good.clone();
    a.friction_factor[0] = 3.4;
    cases.push((a, "rail[1].friction_factor"));
    let mut a = good.clone();
    a.brake_torque[1] = f64::INFINITY;
    cases.push((a, "wheelset[2].brake_torque"));
    let mut a = good.clone();
    a.carbody.roll_moment = f64::NAN;
    cases.push((a, "carbody.external_roll_moment"));
    let mut a = good.clone();
    a.rail_offsets[0].vertical[1] = 0.06;
    cases.push((a, "wheelset[1].irregularity"));
    for (bad, name) in cases {
        let e = s.set_inputs(&bad).unwrap_err();
        assert!(e.contains(name), "{e}");
        assert_eq!(s.state().inputs, good);
    }
}

/// A lateral carbody load beyond what the wheels' friction can hold (80 kN against f W = 67.3 kN
/// for the half vehicle's weight W) set before the start: no quasi-static start
/// exists (the vehicle would slide off); the direct solve and the continuation from the design
/// case both fail, and the error says so in the user's terms (the start, the inputs set before
/// initialization, what to do instead).
#[test]
fn carbody_load_beyond_adhesion_is_refused_at_the_start_in_the_users_terms() {
    let p = params(80.0);
    let fy = 80e3;
    let limit = p.contact.friction * p.vehicle.total_mass() * p.gravity;
    println!("lateral load {fy} N, friction limit f W {limit:.0} N");
    assert!(fy > limit);
    let inputs = ExternalInputs {
        carbody: CarbodyLoads { lateral: fy, ..Default::default() },
        ..Default::default()
    };
    let t = Box::new(RigidTrack::new(p.vehicle.half_wheelbase));
    let g = Arc::new(ConeOnCrown::from_params(&p));
    let e = Simulation::with_inputs(p.clone(), t, g, &inputs).err().expect("refused");
    for part in [
        "start-up",
        "start position s = 0 m",
        "inputs set before initialization",
        "after initialization",
    ] {
        assert!(e.contains(part), "{part}: {e}");
    }
}
