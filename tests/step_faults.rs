//! Faults while stepping return fmi2Error with the reason, never a wrong
//! number silently; the last good state is restored with fmi2SetFMUstate and the run retried
//! with a smaller step.

mod common;
use common::*;
use railwear::fmi2::*;

/// A step far too large to take (v = 100 m/s, h = 1e307 s: s would overflow to 1e309, and the
/// coupled run would need ~5e311 internal steps): refused with the reason.
#[test]
fn a_diverging_step_is_refused_and_a_smaller_retry_succeeds() {
    let imp = Importer::new();
    let (speed, position) = (vr("speed"), vr("position"));
    unsafe {
        let c = imp.initialized("diverge", None);
        assert_eq!(set_real(c, speed, 100.0), OK);
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), OK);
        let good = save(c);
        imp.take_messages();
        assert_eq!(fmi2DoStep(c, 0.5, 1e307, 1), ERR, "a step of 1e307 s cannot be taken");
        let why = imp.errors();
        assert!(
            why.contains("internal steps")
                && why.contains("split it into smaller communication steps"),
            "{why}"
        );
        assert!(why.contains("fmi2SetFMUstate"), "the reason says how to recover: {why}");
        // The error state: no further step until the master recovers.
        assert_eq!(fmi2DoStep(c, 0.5, 1.0, 1), ERR);
        // The outputs of the failed step are not reported and the bad model is not saved;
        // parameters still are readable.
        let mut x = 0.0;
        imp.take_messages();
        assert_eq!(fmi2GetReal(c, &position, 1, &mut x), ERR, "no infinite position");
        assert!(imp.errors().contains("not valid after the failed step"));
        let mut bad: FmuState = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut bad), ERR);
        assert!(bad.is_null());
        assert_eq!(get_real(c, speed), 100.0);
        assert_eq!(fmi2SetFMUstate(c, good), OK);
        // Positions to 1e-10 relative: the coupled run integrates s in equal internal sub-steps.
        let close = |x: f64, want: f64| (x - want).abs() <= 1e-10 * want;
        let x = get_real(c, position);
        assert!(close(x, 50.0), "the last good state (100 m/s x 0.5 s): {x}");
        // Retry with a smaller step: 50 + 100 x 0.25 = 75.
        assert_eq!(fmi2DoStep(c, 0.5, 0.25, 1), OK);
        let x = get_real(c, position);
        assert!(close(x, 75.0), "{x}");
        let mut t = f64::NAN;
        assert_eq!(fmi2GetRealStatus(c, 2, &mut t), OK);
        assert_eq!(t, 0.75, "fmi2LastSuccessfulTime is the end of the good step");
        let mut st = good;
        assert_eq!(fmi2FreeFMUstate(c, &mut st), OK);
        fmi2FreeInstance(c);
    }
}

#[test]
fn time_overflow_is_refused() {
    // t + h overflows only with both huge: the experiment starts at f64::MAX (finite), and the
    // step by f64::MAX would end at infinity. Refused before anything is computed.
    let imp = Importer::new();
    unsafe {
        let c = imp.instantiate("time", false);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, f64::MAX, 0, 0.0), OK, "t = f64::MAX is finite");
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        let saved = save(c);
        imp.take_messages();
        assert_eq!(fmi2DoStep(c, f64::MAX, f64::MAX, 1), ERR);
        let why = imp.errors();
        assert!(why.contains("non-finite time"), "{why}");
        assert_eq!(fmi2SetFMUstate(c, saved), OK);
        assert_eq!(get_real(c, vr("position")), 0.0);
        let mut t = 0.0;
        assert_eq!(fmi2GetRealStatus(c, 2, &mut t), OK);
        assert_eq!(t, f64::MAX, "the last successful time is the start");
        fmi2FreeInstance(c);
    }
}

#[test]
fn nan_inputs_are_refused() {
    // Every input of the table refuses NaN (the current model has no inputs: the loop then
    // checks none and says so; it covers inputs as they are added to the table).
    let inputs: Vec<_> = railwear::model::variables::table()
        .into_iter()
        .filter(|v| v.causality == railwear::model::variables::Causality::Input)
        .collect();
    let imp = Importer::new();
    for v in &inputs {
        unsafe {
            let c = imp.initialized("input", None);
            assert_eq!(set_real(c, v.vr, f64::NAN), ERR, "{}", v.name);
            assert!(imp.errors().contains(&v.name));
            fmi2FreeInstance(c);
        }
    }
    println!("inputs checked with NaN: {}", inputs.len());
}

#[test]
fn bad_step_arguments_are_refused_and_change_nothing() {
    let imp = Importer::new();
    let cases = [
        (0.0, 0.0),
        (0.0, -1.0),
        (0.0, -0.0),
        (0.0, f64::NAN),
        (0.0, f64::INFINITY),
        (0.0, f64::NEG_INFINITY),
        (f64::NAN, 0.1),
        (f64::INFINITY, 0.1),
        (1e-3, 0.1),
        (-1e-3, 0.1),
        (0.0, 10.0 + 1e-6),
    ];
    for (t, h) in cases {
        unsafe {
            let c = imp.initialized("args", Some(10.0));
            let saved = save(c);
            imp.take_messages();
            assert_eq!(fmi2DoStep(c, t, h, 1), ERR, "t {t} h {h}");
            assert!(imp.errors().contains("fmi2DoStep"));
            assert_eq!(get_real(c, vr("position")), 0.0, "nothing moved: t {t} h {h}");
            assert_eq!(fmi2SetFMUstate(c, saved), OK);
            assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), OK);
            fmi2FreeInstance(c);
        }
    }
    println!("bad step arguments tried: {}", cases.len());
}

#[test]
fn tiny_steps_are_exact_enough() {
    // 1e-300 s steps are legal: the position grows by v h (subnormal-free: 27.8 x 1e-300).
    let imp = Importer::new();
    unsafe {
        let c = imp.initialized("tiny", None);
        let mut t = 0.0;
        for _ in 0..10 {
            assert_eq!(fmi2DoStep(c, t, 1e-300, 1), OK);
            t += 1e-300;
        }
        let s = get_real(c, vr("position"));
        // Reference s = 10 v h; rounding of 10 additions: rel. 1e-14.
        let want = 10.0 * (100.0 / 3.6) * 1e-300;
        assert!((s - want).abs() <= 1e-14 * want, "{s} vs {want}");
        fmi2FreeInstance(c);
    }
}

/// Steps far beyond anything the model can integrate (1e6 s, 1e300 s) must return at once,
/// fmi2OK or fmi2Error, never hang: a physics part that sub-steps must refuse a step it cannot
/// take in reasonable time. Watchdog: RAILWEAR_STEP_TIMEOUT seconds (default 60).
#[test]
fn huge_steps_return_without_hanging() {
    let timeout = env_u64("RAILWEAR_STEP_TIMEOUT", 60);
    for h in [1e6, 1e300] {
        let (done, finished) = std::sync::mpsc::channel();
        std::thread::spawn(move || {
            let imp = Importer::new();
            let c = imp.initialized("huge", None);
            let status = unsafe { fmi2DoStep(c, 0.0, h, 1) };
            if status == OK {
                // A step it takes gives finite outputs (checked after every step).
                for v in real_outputs() {
                    assert!(unsafe { get_real(c, v.vr) }.is_finite(), "{}", v.name);
                }
            } else {
                assert_eq!(status, ERR);
            }
            unsafe { fmi2FreeInstance(c) };
            let _ = done.send(status);
        });
        match finished.recv_timeout(std::time::Duration::from_secs(timeout)) {
            Ok(status) => println!("fmi2DoStep(0, {h:e}) returned status {status}"),
            Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => {
                panic!("fmi2DoStep(0, {h:e} s): the stepping thread failed (see its panic)")
            }
            Err(std::sync::mpsc::RecvTimeoutError::Timeout) => panic!("fmi2DoStep(0, {h:e} s) did not return within {timeout} s: the model must refuse a step it cannot take with fmi2Error"),
        }
    }
}
