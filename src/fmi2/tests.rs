//! The C ABI driven from Rust, as an importer would.

use super::states::{Call, MachineState};
use super::test_support::apply_quick_case;
use super::*;
use std::ptr::{null, null_mut};

const OK: c_int = Status::OK as c_int;
const ERR: c_int = Status::Error as c_int;
const DISCARD: c_int = Status::Discard as c_int;

fn no_logger() -> CallbackFunctions {
    CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: null_mut(),
    }
}

fn guid() -> CString {
    CString::new(xml::guid(&crate::model::variables::table())).unwrap()
}

/// An instance with the quick case's parameters (`crate::model::QUICK_CASE`): every
/// initialization builds the coupled model.
unsafe fn instantiate(resource: Option<&str>) -> Component {
    let name = CString::new("test instance").unwrap();
    let res = resource.map(|r| CString::new(r).unwrap());
    let f = no_logger();
    let c = fmi2Instantiate(
        name.as_ptr(),
        1,
        guid().as_ptr(),
        res.as_ref().map_or(null(), |r| r.as_ptr()),
        &f,
        0,
        0,
    );
    if !c.is_null() {
        apply_quick_case(c).unwrap();
    }
    c
}

unsafe fn initialized() -> Component {
    let c = instantiate(None);
    assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 10.0), OK);
    assert_eq!(fmi2EnterInitializationMode(c), OK);
    assert_eq!(fmi2ExitInitializationMode(c), OK);
    c
}

unsafe fn get_real(c: Component, vr: u32) -> f64 {
    let mut v = f64::NAN;
    assert_eq!(fmi2GetReal(c, &vr, 1, &mut v), OK);
    v
}

unsafe fn state_of(c: Component) -> MachineState {
    (*(c as *mut instance::Instance)).state()
}

#[test]
fn instantiate_checks_name_type_and_guid() {
    unsafe {
        let f = no_logger();
        let name = CString::new("x").unwrap();
        let empty = CString::new("").unwrap();
        let bad = CString::new("{bad}").unwrap();
        let g = guid();
        assert!(
            fmi2Instantiate(name.as_ptr(), 0, g.as_ptr(), null(), &f, 0, 0).is_null(),
            "Model Exchange refused"
        );
        assert!(
            fmi2Instantiate(name.as_ptr(), 1, bad.as_ptr(), null(), &f, 0, 0).is_null(),
            "wrong GUID refused"
        );
        assert!(fmi2Instantiate(empty.as_ptr(), 1, g.as_ptr(), null(), &f, 0, 0).is_null());
        assert!(fmi2Instantiate(null(), 1, g.as_ptr(), null(), &f, 0, 0).is_null());
        assert!(fmi2Instantiate(name.as_ptr(), 1, g.as_ptr(), null(), null(), 0, 0).is_null());
        let c = fmi2Instantiate(name.as_ptr(), 1, g.as_ptr(), null(), &f, 0, 0);
        assert!(!c.is_null());
        fmi2FreeInstance(c);
        fmi2FreeInstance(null_mut());
        assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
        assert_eq!(CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(), "default");
    }
}

#[test]
fn run_steps_position_and_stop_time() {
    unsafe {
        let c = initialized();
        let speed = get_real(c, 1);
        let mut t = 0.0;
        for _ in 0..10 {
            assert_eq!(fmi2DoStep(c, t, 0.5, 1), OK);
            t += 0.5;
        }
        // s = v t, analytic. The coupled run advances s in its internal sub-steps (~2e-5 s, so
        // ~2.5e5 additions over 5 s, each rounded to 1.1e-16 relative: bound ~3e-11); 1e-10.
        let s = get_real(c, 100);
        assert!((s - speed * 5.0).abs() <= 1e-10 * s, "{s}");
        let mut lst = 0.0;
        assert_eq!(fmi2GetRealStatus(c, LAST_SUCCESSFUL_TIME, &mut lst), OK);
        assert_eq!(lst, 5.0);
        let mut term = 1;
        assert_eq!(fmi2GetBooleanStatus(c, TERMINATED, &mut term), OK);
        assert_eq!(term, 0);
        let mut st = 0;
        assert_eq!(fmi2GetStatus(c, DO_STEP_STATUS, &mut st), DISCARD);
        // Tunable speed between steps.
        let v2 = 10.0;
        assert_eq!(fmi2SetReal(c, &1, 1, &v2), OK);
        assert_eq!(fmi2DoStep(c, t, 1.0, 1), OK);
        // Rounding bound: the coupled run adds v h over ~1e5 internal sub-steps (flexible
        // track), each rounded to ulp(150 m) = 2.8e-14 m: at most ~3e-9 m; tolerance 1e-8 m.
        assert!((get_real(c, 100) - (s + 10.0)).abs() < 1e-8, "{}", get_real(c, 100) - (s + 10.0));
        // Stop time 10 s: a step to 6 + 4.5 passes it.
        assert_eq!(fmi2DoStep(c, 6.0, 4.5, 1), ERR);
        assert_eq!(state_of(c), MachineState::Error);
        assert_eq!(fmi2Terminate(c), ERR, "Terminate is illegal after an error");
        assert_eq!(fmi2Reset(c), OK);
        assert_eq!(state_of(c), MachineState::Instantiated);
        fmi2FreeInstance(c);
    }
}

#[test]
fn do_step_checks_time_and_step() {
    unsafe {
        for (t, h) in [(0.1, 0.1), (0.0, 0.0), (0.0, -0.1), (f64::NAN, 0.1), (0.0, f64::INFINITY)] {
            let c = initialized();
            assert_eq!(fmi2DoStep(c, t, h, 1), ERR, "t {t} h {h}");
            fmi2FreeInstance(c);
        }
        // Rounding within the tolerance is accepted (fmpy: 0.009999999999999998 steps).
        let c = initialized();
        let mut t = 0.0;
        for _ in 0..100 {
            assert_eq!(fmi2DoStep(c, t, 0.009999999999999998, 1), OK);
            t += 0.01;
        }
        // The step that lands on the stop time within rounding is accepted.
        assert_eq!(fmi2DoStep(c, t, 10.0 - t + 1e-12, 1), OK);
        fmi2FreeInstance(c);
    }
}

#[test]
fn set_checks_range_variability_and_keeps_previous() {
    unsafe {
        let c = instantiate(None);
        let r = 500.0;
        assert_eq!(fmi2SetReal(c, &10, 1, &r), OK, "fixed parameter settable when instantiated");
        assert_eq!(get_real_after_init(c, 10), 500.0);
        fmi2FreeInstance(c);

        let c = initialized();
        let r = 600.0;
        assert_eq!(fmi2SetReal(c, &10, 1, &r), ERR, "fixed parameter not settable after init");
        fmi2FreeInstance(c);

        let c = initialized();
        let bad = f64::NAN;
        assert_eq!(fmi2SetReal(c, &1, 1, &bad), ERR);
        assert_eq!(
            get_real(c, 1),
            100.0 / 3.6,
            "previous value kept (Get allowed in error for debugging)"
        );
        fmi2FreeInstance(c);

        let c = initialized();
        assert_eq!(fmi2SetReal(c, &100, 1, &1.0), ERR, "output not settable");
        fmi2FreeInstance(c);

        let c = initialized();
        assert_eq!(fmi2SetReal(c, &9999, 1, &1.0), ERR, "unknown vr");
        fmi2FreeInstance(c);

        let c = initialized();
        let mut v = 0.0;
        assert_eq!(fmi2GetReal(c, null(), 1, &mut v), ERR, "NULL vr array");
        fmi2FreeInstance(c);
    }
}

unsafe fn get_real_after_init(c: Component, vr: u32) -> f64 {
    assert_eq!(fmi2EnterInitializationMode(c), OK);
    assert_eq!(fmi2ExitInitializationMode(c), OK);
    get_real(c, vr)
}

#[test]
fn strings_round_trip() {
    unsafe {
        let c = instantiate(None);
        let s = CString::new("/some/where/my wheel.prw").unwrap();
        let p = s.as_ptr();
        assert_eq!(fmi2SetString(c, &1, 1, &p), OK);
        let empty = CString::new("").unwrap();
        let pe = empty.as_ptr();
        assert_eq!(fmi2SetString(c, &2, 1, &pe), ERR, "empty profile refused");
        let c2 = instantiate(None);
        assert_eq!(fmi2EnterInitializationMode(c2), OK);
        let mut out = [null::<c_char>(); 2];
        assert_eq!(fmi2GetString(c2, [1u32, 2].as_ptr(), 2, out.as_mut_ptr()), OK);
        assert_eq!(CStr::from_ptr(out[0]).to_str().unwrap(), "S1002", "instances are independent");
        assert_eq!(CStr::from_ptr(out[1]).to_str().unwrap(), "60E1");
        let mut one = null::<c_char>();
        assert_eq!(fmi2GetString(c, &1, 1, &mut one), OK, "Get allowed in error for debugging");
        assert_eq!(CStr::from_ptr(one).to_str().unwrap(), "/some/where/my wheel.prw");
        fmi2FreeInstance(c);
        fmi2FreeInstance(c2);
    }
}

/// Calls `call` with harmless arguments and returns its status.
unsafe fn invoke(c: Component, call: Call) -> c_int {
    let vr = 1u32;
    let mut x = 0.0f64;
    let mut i = 0;
    let mut s = null::<c_char>();
    let mut st: FmuState = null_mut();
    let mut size = 0usize;
    let mut buf = [0 as c_char; 8];
    match call {
        Call::SetDebugLogging => fmi2SetDebugLogging(c, 0, 0, null()),
        Call::FreeInstance => OK,
        Call::SetupExperiment => fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
        Call::EnterInitializationMode => fmi2EnterInitializationMode(c),
        Call::ExitInitializationMode => fmi2ExitInitializationMode(c),
        Call::Terminate => fmi2Terminate(c),
        Call::Reset => fmi2Reset(c),
        Call::GetReal => fmi2GetReal(c, &vr, 1, &mut x),
        Call::GetInteger => fmi2GetInteger(c, &vr, 0, &mut i),
        Call::GetBoolean => fmi2GetBoolean(c, &vr, 0, &mut i),
        Call::GetString => fmi2GetString(c, &vr, 1, &mut s),
        Call::SetReal => fmi2SetReal(c, &vr, 1, &20.0),
        Call::SetInteger => fmi2SetInteger(c, &vr, 0, &i),
        Call::SetBoolean => fmi2SetBoolean(c, &vr, 0, &i),
        Call::SetString => {
            let v = CString::new("S1002").unwrap();
            let p = v.as_ptr();
            fmi2SetString(c, &vr, 1, &p)
        }
        Call::GetFMUstate => {
            let r = fmi2GetFMUstate(c, &mut st);
            if !st.is_null() {
                let _ = fmi2FreeFMUstate(c, &mut st);
            }
            r
        }
        Call::SetFMUstate => fmi2SetFMUstate(c, null_mut()),
        Call::FreeFMUstate => fmi2FreeFMUstate(c, &mut st),
        Call::SerializedFMUstateSize => fmi2SerializedFMUstateSize(c, null_mut(), &mut size),
        Call::SerializeFMUstate => fmi2SerializeFMUstate(c, null_mut(), buf.as_mut_ptr(), 8),
        Call::DeSerializeFMUstate => fmi2DeSerializeFMUstate(c, buf.as_ptr(), 8, &mut st),
        Call::GetDirectionalDerivative => {
            fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut())
        }
        Call::SetRealInputDerivatives => fmi2SetRealInputDerivatives(c, null(), 0, null(), null()),
        Call::GetRealOutputDerivatives => {
            fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut())
        }
        Call::DoStep => fmi2DoStep(c, 0.0, 0.1, 1),
        Call::CancelStep => fmi2CancelStep(c),
        Call::GetStatus => fmi2GetStatus(c, 0, &mut i),
        Call::GetRealStatus => fmi2GetRealStatus(c, 2, &mut x),
        Call::GetIntegerStatus => fmi2GetIntegerStatus(c, 0, &mut i),
        Call::GetBooleanStatus => fmi2GetBooleanStatus(c, 3, &mut i),
        Call::GetStringStatus => fmi2GetStringStatus(c, 1, &mut s),
    }
}

/// A fresh instance driven into `state` (the states this synchronous FMU can reach).
unsafe fn in_state(state: MachineState) -> Component {
    match state {
        MachineState::Instantiated => instantiate(None),
        MachineState::InitializationMode => {
            let c = instantiate(None);
            assert_eq!(fmi2EnterInitializationMode(c), OK);
            c
        }
        MachineState::StepComplete => initialized(),
        MachineState::Terminated => {
            let c = initialized();
            assert_eq!(fmi2Terminate(c), OK);
            c
        }
        MachineState::Error => {
            let c = initialized();
            assert_eq!(fmi2DoStep(c, 5.0, 0.1, 1), ERR);
            c
        }
        other => panic!("state {other:?} is not reachable"),
    }
}

#[test]
fn every_illegal_call_returns_error_and_enters_error_state() {
    let reachable = [
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::StepComplete,
        MachineState::Terminated,
        MachineState::Error,
    ];
    let mut checked = 0;
    unsafe {
        for state in reachable {
            for call in Call::ALL {
                if call.allowed_in(state) || call == Call::FreeInstance {
                    continue;
                }
                let c = in_state(state);
                assert_eq!(invoke(c, call), ERR, "{call:?} in {state:?}");
                assert_eq!(state_of(c), MachineState::Error, "{call:?} in {state:?}");
                fmi2FreeInstance(c);
                checked += 1;
            }
        }
    }
    // Counted by hand from the standard's table (31 calls taking an instance, FreeInstance
    // left out): instantiated 15, initializationMode 11, stepComplete 4, terminated 11, error 16.
    assert_eq!(checked, 57);
}

#[test]
fn unsupported_functions_return_error() {
    unsafe {
        for call in [
            Call::GetDirectionalDerivative,
            Call::SetRealInputDerivatives,
            Call::GetRealOutputDerivatives,
        ] {
            let c = initialized();
            assert_eq!(invoke(c, call), ERR, "{call:?}");
            fmi2FreeInstance(c);
        }
    }
}

#[test]
fn fmu_state_get_set_serialize_bit_exact_across_instances() {
    unsafe {
        let a = initialized();
        let v = 0.1 + 0.2;
        assert_eq!(fmi2SetReal(a, &1, 1, &v), OK);
        let mut t = 0.0;
        for _ in 0..3 {
            assert_eq!(fmi2DoStep(a, t, 0.013, 1), OK);
            t += 0.013;
        }
        let mut st: FmuState = null_mut();
        assert_eq!(fmi2GetFMUstate(a, &mut st), OK);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(a, st, &mut size), OK);
        let mut blob = vec![0 as c_char; size];
        assert_eq!(fmi2SerializeFMUstate(a, st, blob.as_mut_ptr(), size), OK);
        // Continue the original.
        let mut ref_pos = Vec::new();
        let mut ta = t;
        for _ in 0..5 {
            assert_eq!(fmi2DoStep(a, ta, 0.017, 1), OK);
            ta += 0.017;
            ref_pos.push(get_real(a, 100).to_bits());
        }
        // Restore into the same instance and into another one.
        assert_eq!(fmi2SetFMUstate(a, st), OK);
        let b = instantiate(None);
        let mut sb: FmuState = null_mut();
        assert_eq!(fmi2DeSerializeFMUstate(b, blob.as_ptr(), size, &mut sb), OK);
        assert_eq!(fmi2SetFMUstate(b, sb), OK);
        for c in [a, b] {
            let mut tc = t;
            for (k, want) in ref_pos.iter().enumerate() {
                assert_eq!(fmi2DoStep(c, tc, 0.017, 1), OK);
                tc += 0.017;
                assert_eq!(get_real(c, 100).to_bits(), *want, "step {k}");
            }
            assert_eq!(get_real(c, 1).to_bits(), v.to_bits());
        }
        // Damaged blobs are refused.
        for cut in [0, 1, size / 2, size - 1] {
            let mut s2: FmuState = null_mut();
            let c = instantiate(None);
            assert_eq!(fmi2DeSerializeFMUstate(c, blob.as_ptr(), cut, &mut s2), ERR, "cut {cut}");
            fmi2FreeInstance(c);
        }
        let mut bad = blob.clone();
        bad[size / 2] ^= 1;
        let c = instantiate(None);
        let mut s3: FmuState = null_mut();
        assert_eq!(fmi2DeSerializeFMUstate(c, bad.as_ptr(), size, &mut s3), ERR);
        fmi2FreeInstance(c);
        // A state of another instance is refused; freeing clears the pointer.
        assert_eq!(fmi2SetFMUstate(b, st), ERR);
        assert_eq!(fmi2FreeFMUstate(a, &mut st), OK);
        assert!(st.is_null());
        fmi2FreeInstance(a);
        fmi2FreeInstance(b);
    }
}

#[test]
fn reset_restores_start_values_and_time() {
    unsafe {
        let c = initialized();
        assert_eq!(fmi2SetReal(c, &1, 1, &12.5), OK);
        assert_eq!(fmi2DoStep(c, 0.0, 1.0, 1), OK);
        assert_eq!(fmi2Reset(c), OK);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        assert_eq!(get_real(c, 1), 100.0 / 3.6);
        assert_eq!(get_real(c, 100), 0.0);
        assert_eq!(fmi2DoStep(c, 0.0, 1.0, 1), OK, "time restarted at 0");
        fmi2FreeInstance(c);
    }
}

#[test]
fn resource_locations_resolve_profiles() {
    let dir = std::env::temp_dir().join(format!("rw fmi2 res {}", std::process::id()));
    std::fs::create_dir_all(dir.join("profiles")).unwrap();
    std::fs::write(dir.join("profiles/60E1.prr"), "x").unwrap();
    let p = dir.display().to_string().replace(' ', "%20");
    let forms = [
        format!("file:{p}"),
        format!("file://{p}/"),
        format!("file:///{p}"),
        format!("file://localhost{p}"),
    ];
    unsafe {
        for uri in &forms {
            let c = instantiate(Some(uri));
            assert!(!c.is_null(), "{uri}");
            assert_eq!(fmi2EnterInitializationMode(c), OK);
            assert_eq!(fmi2ExitInitializationMode(c), OK);
            let inst = &*(c as *mut instance::Instance);
            assert_eq!(
                inst.snap.model.rail_profile_file,
                Some(dir.join("profiles/60E1.prr")),
                "{uri}"
            );
            fmi2FreeInstance(c);
        }
        // Absent directory and garbage: instantiation still works, without resources.
        for uri in ["file:///does/not/exist", "http://host/x", ""] {
            let c = instantiate(Some(uri));
            assert!(!c.is_null(), "{uri}");
            fmi2FreeInstance(c);
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
mod logging {
    use super::*;
    use std::sync::Mutex;

    use super::test_support::{collecting, Sink};

    #[test]
    fn logger_gets_categories_and_respects_logging_on() {
        let sink: Sink = Mutex::new(Vec::new());
        let f = collecting(&sink);
        let name = CString::new("logged").unwrap();
        unsafe {
            let c = fmi2Instantiate(name.as_ptr(), 1, guid().as_ptr(), null(), &f, 0, 0);
            assert!(sink.lock().unwrap().is_empty(), "loggingOn=false: no debug messages");
            assert_eq!(fmi2DoStep(c, 0.0, 1.0, 1), ERR);
            {
                let log = sink.lock().unwrap();
                assert_eq!(log.len(), 1);
                assert_eq!(log[0].0, ERR);
                assert_eq!(log[0].1, "logStatusError");
                assert!(
                    log[0].2.contains("fmi2DoStep") && log[0].2.contains("instantiated"),
                    "{}",
                    log[0].2
                );
            }
            fmi2FreeInstance(c);
            sink.lock().unwrap().clear();
            let c = fmi2Instantiate(name.as_ptr(), 1, guid().as_ptr(), null(), &f, 0, 1);
            let cat = CString::new("logEvents").unwrap();
            let cats = [cat.as_ptr()];
            assert_eq!(fmi2SetDebugLogging(c, 0, 0, null()), OK);
            assert_eq!(fmi2SetDebugLogging(c, 1, 1, cats.as_ptr()), OK);
            sink.lock().unwrap().clear();
            assert_eq!(fmi2EnterInitializationMode(c), OK);
            assert_eq!(fmi2ExitInitializationMode(c), OK);
            assert_eq!(fmi2DoStep(c, 0.0, 1.0, 1), OK);
            let log = sink.lock().unwrap();
            assert!(!log.is_empty());
            assert!(
                log.iter().all(|(_, c, _)| c == "logEvents"),
                "only logEvents enabled: {log:?}"
            );
            drop(log);
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn a_failing_model_step_surfaces_as_error_with_its_reason_and_recovers() {
        let sink: Sink = Mutex::new(Vec::new());
        let f = collecting(&sink);
        let name = CString::new("faulty").unwrap();
        unsafe {
            let c = fmi2Instantiate(name.as_ptr(), 1, guid().as_ptr(), null(), &f, 0, 0);
            assert_eq!(fmi2EnterInitializationMode(c), OK);
            assert_eq!(fmi2ExitInitializationMode(c), OK);
            assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), OK);
            let mut good: FmuState = null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut good), OK);
            let inst = &mut *(c as *mut instance::Instance);
            inst.inject_step_error = Some("contact solver did not converge".to_string());
            sink.lock().unwrap().clear();
            assert_eq!(fmi2DoStep(c, 0.5, 0.5, 1), ERR);
            {
                let log = sink.lock().unwrap();
                assert_eq!(log.len(), 1, "{log:?}");
                assert_eq!((log[0].0, log[0].1.as_str()), (ERR, "logStatusError"));
                assert!(
                    log[0].2.contains("fmi2DoStep")
                        && log[0].2.contains("contact solver did not converge")
                        && log[0].2.contains("fmi2SetFMUstate"),
                    "{}",
                    log[0].2
                );
            }
            assert_eq!(state_of(c), MachineState::Error);
            let (pos_vr, mut x) = (100u32, 0.0);
            assert_eq!(fmi2GetReal(c, &pos_vr, 1, &mut x), ERR, "failed step: no output");
            assert_eq!(fmi2SetFMUstate(c, good), OK);
            assert_eq!(state_of(c), MachineState::StepComplete);
            // Retried with half the step; position = v (0.5 + 0.25), summed over the coupled
            // run's internal sub-steps (~4e4 roundings of 1.1e-16: bound ~4e-12); 1e-10.
            assert_eq!(fmi2DoStep(c, 0.5, 0.25, 1), OK);
            let want = 100.0 / 3.6 * 0.75;
            let got = get_real(c, 100);
            assert!((got - want).abs() <= 1e-10 * want, "{got} vs {want}");
            fmi2FreeInstance(c);
        }
    }
}
