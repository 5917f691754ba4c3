//! The model against a direct coupled run, snapshots mid-run, and the mapping of every parameter.

use super::*;
use crate::coupling::{CurvingRun, TableParams};

/// The coupled run's own reduced case at 100 km/h, 100 mm, 1:40, with the contact table the
/// FMU uses (the FMU does not expose the table's resolution).
fn direct_params() -> CurvingParams {
    let mut c = CurvingParams::reduced(100.0, 0.100, 40.0).unwrap();
    c.table = TableParams::default();
    c
}

#[test]
fn parameters_map_onto_the_coupled_runs_reduced_case() {
    // Independent reference: CurvingParams::reduced (written by the coupling module) versus the
    // FMU parameters set by name; exact equality of the whole parameter set.
    let m = Model::new(reduced_params(100.0));
    assert_eq!(m.curving_params().unwrap(), direct_params());
}

#[test]
fn every_parameter_reaches_the_coupled_run() {
    let mut p = Params {
        superelevation: 0.12,
        rail_cant: 1.0 / 20.0,
        friction_coefficient: 0.25,
        wear_coefficient: 2e-6,
        curve: CurveParams {
            radius: 600.0,
            circle_length: 100.0,
            transition_length: 80.0,
            tangent_length: 20.0,
        },
        wear: WearSettings { passes: 3, scale: 50.0, window: 10.0 },
        track: TrackSettings {
            modes: 60,
            flexible: false,
            newmark: true,
            irregularity: Default::default(),
        },
        contact: ContactSettings {
            nx: 31,
            ny: 25,
            element_size: 0.6e-3,
            sample_spacing: 0.2,
            analysis_sample_spacing: 0.05,
            transient_at_analysis: true,
            table_points: 61,
            worker_thread: false,
            normal_damping: 0.7,
        },
        fields_wheel: 3,
        ..Params::default()
    };
    let c = p.curving_params(None, None, None).unwrap();
    let r = &c.dynamics.route;
    assert_eq!(
        (r.radius, r.circle, r.transition_in, r.transition_out, r.tangent_in, r.tangent_out),
        (600.0, 100.0, 80.0, 80.0, 20.0, 20.0)
    );
    assert_eq!(r.superelevation, 0.12);
    assert_eq!(c.placement.cant, (1.0f64 / 20.0).atan());
    assert_eq!(c.table.y_count, 61);
    assert_eq!(
        (c.dynamics.contact.friction, c.contact.friction_static, c.contact.friction_kinetic),
        (0.25, 0.25, 0.25)
    );
    assert_eq!((c.wear.coefficient, c.wear.passes, c.wear.scale), (2e-6, 3, 50.0));
    assert_eq!(
        (c.wear.map.s_begin, c.wear.map.s_end),
        (20.0 + 80.0 + 50.0 - 5.0, 20.0 + 80.0 + 50.0 + 5.0)
    );
    assert_eq!((c.track.mode_count, c.flexible_track), (60, false));
    assert_eq!(c.dynamics.solver.track_integrator, 1.0);
    assert_eq!((c.contact.nx, c.contact.ny, c.contact.dx, c.contact.dy), (31, 25, 0.6e-3, 0.6e-3));
    assert_eq!((c.sampling.spacing, c.sampling.analysis_spacing), (0.2, 0.05));
    assert!(c.sampling.transient_at_analysis);
    assert!(!c.sampling.contact_thread);
    assert_eq!(c.dynamics.contact.normal_damping, 0.7);
    assert_eq!(c.sampling.field_wheel, 3);
    assert_eq!(c.dynamics.solver.speed, p.speed);
    // No window: the wear map covers the whole (changed) route.
    p.wear.window = 0.0;
    let c = p.curving_params(None, None, None).unwrap();
    assert_eq!((c.wear.map.s_begin, c.wear.map.s_end), (0.0, 2.0 * 20.0 + 2.0 * 80.0 + 100.0));
}

#[test]
fn cross_checks_are_refused_with_a_reason() {
    // Sample spacing larger than the 0.5 m wear-map section: the coupled run's cross check.
    // Friction below the rolling-contact solver's 1e-3 (the table accepts 0..1).
    let mut p = reduced_params(100.0);
    p.friction_coefficient = 5e-4;
    let e = Model::new(p).initialize().unwrap_err();
    assert!(e.contains("friction") && e.contains("0.0005"), "{e}");
    // A wear window longer than the route.
    let mut p = reduced_params(100.0);
    p.wear.window = 500.0;
    let e = Model::new(p).initialize().unwrap_err();
    assert!(e.contains("wear"), "{e}");
    let mut p = reduced_params(100.0);
    p.wheel_profile = "no_such_profile".into();
    let e = Model::new(p).initialize().unwrap_err();
    assert!(e.contains("no_such_profile"), "{e}");
}

#[test]
fn model_steps_exactly_as_the_direct_run() {
    // Reference: CurvingRun driven directly with the same parameters and steps. Exact (bit)
    // equality of every figure: the model adds nothing but the mapping.
    let mut m = Model::new(reduced_params(100.0));
    m.initialize().unwrap();
    let mut direct = CurvingRun::new(direct_params(), None).unwrap();
    let mut t = 0.0;
    // 2.3 s at 100 km/h: the leading wheelset is inside the wear window (53-57 m) at the end.
    for dt in [0.05, 0.013, 1.8, 0.1, 0.037, 0.2, 0.1] {
        m.do_step(t, dt).unwrap();
        direct.step(dt).unwrap();
        t += dt;
    }
    assert_eq!(m.run.state().unwrap(), direct.state());
    assert_eq!(&m.dynamics, direct.simulation().outputs());
    assert!(direct.outputs().samples > 0, "contact samples were solved");
    let table = variables::VariableTable::default();
    let get = |name: &str| {
        let v = table.vars.iter().find(|v| v.name == name).unwrap();
        (v.get)(&m, v.index)
    };
    let w = &direct.simulation().outputs().wheels[0];
    assert_eq!(get("wheel[1].normal_load"), Value::Real(w.normal_load));
    assert_eq!(get("wheel[1].vertical_load"), Value::Real(w.vertical_load));
    assert_eq!(get("wheel[3].max_pressure"), Value::Real(direct.outputs().wheels[2].max_pressure));
    assert_eq!(
        get("wheelset[2].attack_angle"),
        Value::Real(direct.simulation().outputs().wheelsets[1].attack_angle)
    );
    assert_eq!(get("position"), Value::Real(direct.simulation().state().s));
}

#[test]
fn serialize_mid_run_and_continue_in_another_instance_bit_identical() {
    let mut a = Model::new(reduced_params(100.0));
    a.initialize().unwrap();
    // Into the wear window (53-57 m; 1.95 s puts the leading wheelset at 55.4 m).
    a.do_step(0.0, 1.95).unwrap();
    let mut t = 1.95;
    assert!(a.run.state().unwrap().outputs.samples > 0, "mid-run inside the wear window");
    let blob = snapshot::encode(&a).unwrap();
    let mut b: Model = snapshot::decode(&blob).unwrap();
    assert!(matches!(b.run, RunSlot::Parked(_)));
    assert_eq!(b, a);
    // A clone (fmi2GetFMUstate) continues the same way too.
    let mut c = a.clone();
    for _ in 0..3 {
        a.do_step(t, 0.05).unwrap();
        b.do_step(t, 0.05).unwrap();
        c.do_step(t, 0.05).unwrap();
        t += 0.05;
    }
    assert!(matches!(b.run, RunSlot::Live(_)), "rebuilt at the first step");
    assert_eq!(snapshot::encode(&b).unwrap(), snapshot::encode(&a).unwrap(), "bit-identical");
    assert_eq!(snapshot::encode(&c).unwrap(), snapshot::encode(&a).unwrap());
    assert!(a.run.state().unwrap().map.params().s_end > 0.0);
}

#[test]
fn wear_profile_points_are_fixed_and_interpolated() {
    // Linear interpolation is exact for a linear profile (tolerance 1e-15 m); 0 outside.
    let ys: Vec<f64> = (0..401).map(|i| -0.04 + i as f64 * 0.2e-3).collect();
    let d: Vec<f64> = ys.iter().map(|y| 1e-6 * (y + 0.05)).collect();
    for j in [1, 2, 80, 81, 160, 161] {
        let y = outputs::wear_y(j);
        assert!((outputs::depth_at(&ys, &d, y) - 1e-6 * (y + 0.05)).abs() < 1e-15, "j {j}");
    }
    assert_eq!(outputs::wear_y(81), 0.0);
    assert!((outputs::wear_y(161) - 0.04).abs() < 1e-15);
    assert_eq!(outputs::depth_at(&ys, &d, 0.05), 0.0);
    assert_eq!(outputs::depth_at(&[], &[], 0.0), 0.0);
}
