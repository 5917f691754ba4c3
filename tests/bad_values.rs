//! Bad parameter values are refused with fmi2Error and a logged reason naming
//! the variable, the value and the accepted range; the instance keeps its previous values, Get*
//! still reports them in the error state, and fmi2SetFMUstate or fmi2Reset recovers it.
//!
//! The variables are taken generically from the variable table: every Real parameter with a
//! min/max gets NaN, +inf, -inf, the next double below min and the next double above max (the
//! tightest possible out-of-range values: the bounds are inclusive), in every state where the
//! parameter may be set. Every String parameter gets the empty string and blanks.

mod common;
use common::*;
use railwear::fmi2::*;
use railwear::model::variables::{format_real, Variability, Variable};
use std::ffi::c_int;

/// The next double towards -inf / +inf (IEEE 754 bit stepping; finite, non-NaN input).
fn next_toward(x: f64, up: bool) -> f64 {
    if x == 0.0 {
        let tiny = f64::from_bits(1);
        return if up { tiny } else { -tiny };
    }
    let bits = x.to_bits();
    let away_from_zero = (x > 0.0) == up;
    f64::from_bits(if away_from_zero { bits + 1 } else { bits - 1 })
}

/// The refused values of a Real parameter with range [lo, hi].
fn bad_values(v: &Variable) -> Vec<f64> {
    let lo = v.min.expect("parameter has a min");
    let hi = v.max.expect("parameter has a max");
    vec![
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        next_toward(lo, false),
        next_toward(hi, true),
        -f64::MAX,
        f64::MAX,
    ]
}

/// The logged reason `why` of refusing `bad` for the Real variable `v` names the variable, the
/// value and the accepted range.
fn assert_refusal_names(why: &str, v: &Variable, bad: f64) {
    let range = format!("[{}, {}]", format_real(v.min.unwrap()), format_real(v.max.unwrap()));
    assert!(why.contains(&format!("'{}'", v.name)), "{why}");
    assert!(why.contains(&format_real(bad)), "value {bad} not named: {why}");
    assert!(why.contains(&range), "range {range} not named: {why}");
}

/// A valid value different from the start value (the range's midpoint, or a quarter).
fn other_valid(v: &Variable, start: f64) -> f64 {
    // A value 1e-4 of the way from the start value towards a bound: valid on its own and, unlike
    // the middle of a wide range (a 50 km tangent, a wear window longer than the route), also in
    // combination with the other start values, which ExitInitializationMode cross-checks.
    // The placement's "0 = the profile pair's own" parameters: their other valid value is the
    // default pair's own, set explicitly (a value just above 0 is refused at initialization).
    let pair = railwear::geometry::placement::pair_defaults("S1002", "60E1");
    match v.name.as_str() {
        "track.gauge_depth" => return pair.gauge_depth,
        "wheelset.back_to_back" => return pair.back_to_back,
        _ => {}
    }
    let (lo, hi) = (v.min.unwrap(), v.max.unwrap());
    if start < hi {
        start + 1e-4 * (hi - start)
    } else {
        start - 1e-4 * (start - lo)
    }
}

/// The states in which a parameter of this variability may be set: (label, setup function).
fn settable_states(v: &Variable) -> Vec<&'static str> {
    match v.variability {
        Variability::Tunable => vec!["instantiated", "initializationMode", "stepComplete"],
        _ => vec!["instantiated", "initializationMode"],
    }
}

unsafe fn instance_in(imp: &Importer, state: &str) -> Component {
    let c = imp.instantiate("bad values", false);
    assert!(!c.is_null());
    if state != "instantiated" {
        assert_eq!(fmi2EnterInitializationMode(c), OK);
    }
    if state == "stepComplete" {
        assert_eq!(fmi2ExitInitializationMode(c), OK);
    }
    c
}

/// After the refusal the instance can go on: it is brought to stepComplete and steps.
unsafe fn continues(imp: &Importer, c: Component, state: &str) {
    if state == "instantiated" {
        assert_eq!(fmi2EnterInitializationMode(c), OK);
    }
    if state != "stepComplete" {
        assert_eq!(
            fmi2ExitInitializationMode(c),
            OK,
            "initialization after the restore: {}",
            imp.errors()
        );
    }
    let t = get_real_status_time(c);
    assert_eq!(fmi2DoStep(c, t, 0.01, 1), OK, "a step after the restore");
}

unsafe fn get_real_status_time(c: Component) -> f64 {
    let mut t = f64::NAN;
    assert_eq!(fmi2GetRealStatus(c, 2, &mut t), OK);
    t
}

#[test]
fn every_real_parameter_refuses_nan_inf_and_out_of_range_and_recovers() {
    let imp = Importer::new();
    let params = real_parameters();
    assert!(params.len() >= 9, "speed, superelevation, cant, friction, wear, 4 curve lengths");
    let mut tried = 0;
    for v in &params {
        assert!(v.min.is_some() && v.max.is_some(), "{} has no accepted range", v.name);
        let start = match v.start() {
            Some(railwear::model::variables::Value::Real(x)) => x,
            other => panic!("{}: start {other:?}", v.name),
        };
        let previous = other_valid(v, start);
        for state in settable_states(v) {
            for bad in bad_values(v) {
                unsafe {
                    let c = instance_in(&imp, state);
                    assert_eq!(set_real(c, v.vr, previous), OK, "{} = {previous}", v.name);
                    let saved = save(c);
                    imp.take_messages();
                    assert_eq!(set_real(c, v.vr, bad), ERR, "{} = {bad} in {state}", v.name);
                    tried += 1;
                    let why = imp.errors();
                    assert_refusal_names(&why, v, bad);
                    // Previous value intact and readable in the error state (Get* is allowed
                    // there "for debugging", FMI 2.0.4 4.2.4).
                    assert_eq!(get_real(c, v.vr).to_bits(), previous.to_bits(), "{}", v.name);
                    // The standard's error state: a step or a further set is refused now.
                    assert_eq!(set_real(c, v.vr, previous), ERR, "error state until recovered");
                    // Recovery 1: the state saved before the bad value.
                    assert_eq!(fmi2SetFMUstate(c, saved), OK);
                    continues(&imp, c, state);
                    assert_eq!(get_real(c, v.vr).to_bits(), previous.to_bits());
                    // Recovery 2: Reset gives the start values.
                    assert_eq!(set_real(c, v.vr, bad), ERR);
                    assert_eq!(fmi2Reset(c), OK);
                    assert_eq!(fmi2EnterInitializationMode(c), OK);
                    assert_eq!(get_real(c, v.vr).to_bits(), start.to_bits());
                    let mut st = saved;
                    assert_eq!(fmi2FreeFMUstate(c, &mut st), OK);
                    fmi2FreeInstance(c);
                }
            }
        }
    }
    println!("bad Real values tried: {tried} over {} parameters", params.len());
    assert!(tried >= params.len() * 7 * 2);
}

#[test]
fn bounds_themselves_are_accepted() {
    // The ranges are inclusive (the XML's min/max): the bound is accepted, the next double out
    // is refused (the test above). Only where the model accepts the bound physically.
    let imp = Importer::new();
    for v in real_parameters() {
        for x in [v.min.unwrap(), v.max.unwrap()] {
            unsafe {
                let c = imp.instantiate("bounds", false);
                assert_eq!(set_real(c, v.vr, x), OK, "{} = {x}", v.name);
                assert_eq!(fmi2EnterInitializationMode(c), OK);
                assert_eq!(get_real(c, v.vr), x);
                fmi2FreeInstance(c);
            }
        }
    }
}

#[test]
fn fixed_parameters_are_refused_after_initialization() {
    let imp = Importer::new();
    let mut tried = 0;
    for v in real_parameters() {
        if v.variability != Variability::Fixed {
            continue;
        }
        unsafe {
            let c = imp.initialized("fixed", None);
            let before = get_real(c, v.vr);
            imp.take_messages();
            assert_eq!(set_real(c, v.vr, before), ERR, "{}", v.name);
            let why = imp.errors();
            assert!(why.contains(&v.name) && why.contains("stepComplete"), "{why}");
            assert_eq!(get_real(c, v.vr).to_bits(), before.to_bits());
            fmi2FreeInstance(c);
            tried += 1;
        }
    }
    assert!(tried >= 8);
}

#[test]
fn a_refused_value_in_a_batch_writes_none_after_it() {
    // fmi2SetReal with several values: the ones before the refused value are written (FMI
    // leaves the order to the FMU); the refused one and those after it are not.
    let imp = Importer::new();
    let (speed, fric) = (vr("speed"), vr("friction_coefficient"));
    unsafe {
        let c = imp.instantiate("batch", false);
        let vrs = [speed, fric];
        let vals = [f64::NAN, 0.5];
        assert_eq!(fmi2SetReal(c, vrs.as_ptr(), 2, vals.as_ptr()), ERR);
        assert_eq!(fmi2Reset(c), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(get_real(c, fric), 0.3, "the value after the refused one is not written");
        fmi2FreeInstance(c);
    }
}

#[test]
fn every_string_parameter_refuses_empty_and_blank() {
    let imp = Importer::new();
    let mut tried = 0;
    // Only the strings the table marks non-empty (the profiles) must refuse blanks; fields_file
    // accepts "" by design (write no file).
    for v in string_parameters().into_iter().filter(|v| v.non_empty) {
        for bad in ["", " ", "\t\n"] {
            unsafe {
                let c = imp.instantiate("strings", false);
                assert_eq!(fmi2EnterInitializationMode(c), OK);
                let before = get_string(c, v.vr);
                let saved = save(c);
                imp.take_messages();
                assert_eq!(set_string(c, v.vr, bad), ERR, "{} = {bad:?}", v.name);
                tried += 1;
                let why = imp.errors();
                assert!(why.contains(&v.name) && why.contains("empty"), "{why}");
                assert_eq!(get_string(c, v.vr), before);
                assert_eq!(fmi2SetFMUstate(c, saved), OK);
                assert_eq!(fmi2ExitInitializationMode(c), OK);
                assert_eq!(get_string(c, v.vr), before);
                fmi2FreeInstance(c);
            }
        }
    }
    let mut null_tried = 0;
    for v in string_parameters() {
        unsafe {
            let c = imp.instantiate("null string", false);
            let p: *const std::ffi::c_char = std::ptr::null();
            assert_eq!(fmi2SetString(c, &v.vr, 1, &p), ERR, "NULL string for {}", v.name);
            fmi2FreeInstance(c);
            null_tried += 1;
        }
    }
    println!("bad String values tried: {tried} (+{null_tried} NULL)");
}

/// Profile files that must be refused once the model reads profiles at initialization:
/// (label, file content or None for a missing file, which parameter).
fn bad_profile_cases(dir: &std::path::Path) -> Vec<(String, String, &'static str)> {
    let mut cases = Vec::new();
    let missing = dir.join("no_such_profile.prw");
    cases.push(("missing".into(), missing.display().to_string(), "wheel_profile"));
    cases.push(("missing".into(), dir.join("no_such.prr").display().to_string(), "rail_profile"));
    for (label, content) in [
        ("empty", ""),
        ("malformed", "this is not a profile\n1.0 abc\n\u{1}\u{2}\n"),
        ("one point", "0.0 0.0\n"),
        ("NaN coordinates", "0 0\n1 nan\n2 0\n3 0\n"),
    ] {
        for (param, ext) in [("wheel_profile", "prw"), ("rail_profile", "prr")] {
            let p = dir.join(format!("{}_{param}.{ext}", label.replace(' ', "_")));
            std::fs::write(&p, content).unwrap();
            cases.push((label.into(), p.display().to_string(), param));
        }
    }
    cases
}

/// Each bad profile file is accepted by fmi2SetString (a path is a valid string) and refused by
/// fmi2ExitInitializationMode (the coupled model reads the profiles there) with fmi2Error, the
/// reason naming the parameter and the file; the instance then recovers with fmi2SetFMUstate.
#[test]
fn bad_profile_files_are_refused_at_exit_initialization() {
    let dir = std::env::temp_dir().join(format!("rw-bad-profiles-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut cases = bad_profile_cases(&dir);
    // Wrong side: a real rail profile as the wheel profile and the other way round.
    if let Some(profiles) = railwear::profile::test_data::reference_dir() {
        let rail = profiles.join("MBench_UIC60_v3.prr").display().to_string();
        let wheel = profiles.join("MBench_S1002_v3.prw").display().to_string();
        cases.push(("wrong side (rail file)".into(), rail, "wheel_profile"));
        cases.push(("wrong side (wheel file)".into(), wheel, "rail_profile"));
    } else {
        println!("SKIP the wrong-side cases");
    }
    let imp = Importer::new();
    for (label, path, param) in &cases {
        unsafe {
            let c = imp.instantiate("profiles", false);
            let saved = save(c);
            assert_eq!(set_string(c, vr(param), path), OK, "a path is a valid string");
            assert_eq!(fmi2EnterInitializationMode(c), OK);
            imp.take_messages();
            assert_eq!(fmi2ExitInitializationMode(c), ERR, "{label} {param} {path}");
            let why = imp.errors();
            assert!(why.contains(param) && why.contains(path.as_str()), "{label}: {why}");
            assert_eq!(fmi2SetFMUstate(c, saved), OK);
            assert_eq!(fmi2EnterInitializationMode(c), OK);
            let _ = fmi2ExitInitializationMode(c);
            fmi2FreeInstance(c);
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn out_of_range_values_of_a_deserialized_state_are_refused() {
    // A blob with a valid frame and checksum whose content breaks a range (speed = 1000 m/s)
    // is refused by fmi2DeSerializeFMUstate: the validation runs on every restored state.
    use railwear::model::snapshot;
    let imp = Importer::new();
    unsafe {
        let c = imp.instantiate("blob", false);
        let st = save(c);
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(c, st, &mut size), OK);
        let mut blob = vec![0u8; size];
        assert_eq!(fmi2SerializeFMUstate(c, st, blob.as_mut_ptr() as *mut _, size), OK);
        // Find the speed's 8 bytes in the payload and put 1000 m/s there, then re-frame.
        let speed = (100.0f64 / 3.6).to_le_bytes();
        let at = blob.windows(8).position(|w| w == speed).expect("speed in the blob");
        blob[at..at + 8].copy_from_slice(&1000.0f64.to_le_bytes());
        let body = blob.len() - 4;
        let crc = snapshot::crc32(&blob[..body]).to_le_bytes();
        blob[body..].copy_from_slice(&crc);
        let mut out: FmuState = std::ptr::null_mut();
        imp.take_messages();
        let r: c_int = fmi2DeSerializeFMUstate(c, blob.as_ptr() as *const _, size, &mut out);
        assert_eq!(r, ERR);
        let why = imp.errors();
        assert!(why.contains("speed") && why.contains("1000"), "{why}");
        assert!(out.is_null(), "no state handed out");
        fmi2FreeInstance(c);
    }
}

/// A curve too sharp for the contact table: curve.radius = 100 m lies in the variable's range
/// (50 m to 100 km) but below a / psi_max = 1.25 m / 12 mrad = 104 m, the radius at which the
/// leading wheelset's least attack angle leaves the table (`CurvingParams::validate`).
/// fmi2SetReal accepts it, fmi2ExitInitializationMode refuses it with fmi2Error and a reason
/// naming curve.radius and the smallest radius; after fmi2SetFMUstate the instance initializes
/// with its previous radius and steps.
#[test]
fn a_curve_too_sharp_for_the_contact_table_is_refused_at_exit_initialization() {
    let imp = Importer::new();
    unsafe {
        let c = imp.instantiate("radius", false);
        let saved = save(c);
        assert_eq!(set_real(c, vr("curve.radius"), 100.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        imp.take_messages();
        assert_eq!(fmi2ExitInitializationMode(c), ERR);
        let why = imp.errors();
        assert!(why.contains("curve.radius") && why.contains("104 m"), "{why}");
        assert_eq!(fmi2SetFMUstate(c, saved), OK);
        continues(&imp, c, "instantiated");
        fmi2FreeInstance(c);
    }
}

/// Every Real input (speed_input, friction factors, brake torques, carbody loads,
/// irregularities) refuses NaN, +-inf, the next double outside its range and +-MAX with the
/// variable, the value and the range named, in every state where inputs may be set
/// (instantiated, initialization mode, and stepComplete: FMI 2.0 lets inputs change between
/// steps); the previous value stays, fmi2SetFMUstate recovers and the instance steps on with
/// the input set to a new valid value in stepComplete (a jump of the input between steps).
#[test]
fn every_real_input_refuses_nan_inf_and_out_of_range_in_every_state() {
    use railwear::model::variables::Causality;
    let imp = Importer::new();
    let inputs: Vec<Variable> = railwear::model::variables::table()
        .into_iter()
        .filter(|v| v.causality == Causality::Input)
        .collect();
    assert_eq!(inputs.len(), 14, "speed, 3 carbody loads, 2 x 4 per wheelset, 2 friction factors");
    let mut tried = 0;
    for v in &inputs {
        let start = match v.start() {
            Some(railwear::model::variables::Value::Real(x)) => x,
            other => panic!("{}: start {other:?}", v.name),
        };
        for state in ["instantiated", "initializationMode", "stepComplete"] {
            // Before initialization the start value (a carbody roll moment of 50 N m at the
            // start can put the default pair's wheelsets on a contact jump of the table, where
            // the quasi-static start does not converge: the known limit, docs/physics.md);
            // after it, another valid value, a jump of the input between steps.
            let previous = if state == "stepComplete" { other_valid(v, start) } else { start };
            unsafe {
                let c = instance_in(&imp, state);
                assert_eq!(set_real(c, v.vr, previous), OK, "{} = {previous} in {state}", v.name);
                let saved = save(c);
                for bad in bad_values(v) {
                    imp.take_messages();
                    assert_eq!(set_real(c, v.vr, bad), ERR, "{} = {bad} in {state}", v.name);
                    tried += 1;
                    let why = imp.errors();
                    assert_refusal_names(&why, v, bad);
                    assert_eq!(get_real(c, v.vr).to_bits(), previous.to_bits(), "{}", v.name);
                    assert_eq!(fmi2SetFMUstate(c, saved), OK);
                }
                continues(&imp, c, state);
                assert_eq!(get_real(c, v.vr).to_bits(), previous.to_bits());
                let mut st = saved;
                assert_eq!(fmi2FreeFMUstate(c, &mut st), OK);
                fmi2FreeInstance(c);
            }
        }
    }
    println!("bad input values tried: {tried} over {} inputs", inputs.len());
    assert_eq!(tried, inputs.len() * 7 * 3);
}

/// A bad irregularity file or spectrum name is accepted by fmi2SetString and refused by
/// fmi2ExitInitializationMode with fmi2Error, the reason naming the parameter, the line and
/// what is wrong; a good file initializes.
#[test]
fn bad_irregularity_inputs_are_refused_at_exit_initialization() {
    let dir = std::env::temp_dir().join(format!("rw-bad-irregularity-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p.display().to_string()
    };
    let cases = [
        ("track.irregularity_file", file("cols.csv", "0,0,0,0,0\n1,0,0\n"), "line 2"),
        ("track.irregularity_file", file("nan.csv", "# c\n0,0,0,0,0\n1,0,NaN,0,0\n"), "line 3"),
        ("track.irregularity_file", file("text.csv", "s,a,b,c,d\n0,0,0,0,0\n1,x,0,0,0\n"), "'x'"),
        (
            "track.irregularity_file",
            file("order.csv", "0,0,0,0,0\n2,0,0,0,0\n1,0,0,0,0\n"),
            "increase",
        ),
        ("track.irregularity_file", dir.join("missing.csv").display().to_string(), "no such file"),
        ("track.irregularity_spectrum", "fra7".to_string(), "fra7"),
    ];
    let good = file("good.csv", "s,ll,lv,rl,rv\n0,0,0,0,0\n10,0.001,0,0,0.001\n");
    let imp = Importer::new();
    for (param, value, reason) in &cases {
        unsafe {
            let c = imp.instantiate("irregularity", false);
            let saved = save(c);
            assert_eq!(set_string(c, vr(param), value), OK);
            assert_eq!(fmi2EnterInitializationMode(c), OK);
            imp.take_messages();
            assert_eq!(fmi2ExitInitializationMode(c), ERR, "{param} = {value}");
            let why = imp.errors();
            assert!(why.contains(param) && why.contains(reason), "{value}: {why}");
            assert_eq!(fmi2SetFMUstate(c, saved), OK);
            fmi2FreeInstance(c);
        }
    }
    unsafe {
        let c = imp.instantiate("irregularity", false);
        assert_eq!(set_string(c, vr("track.irregularity_file"), &good), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK, "{}", imp.errors());
        fmi2FreeInstance(c);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
