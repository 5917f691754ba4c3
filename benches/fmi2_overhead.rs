//! Overhead of the FMI layer: fmi2DoStep and fmi2GetReal per call, fmi2Instantiate, and the
//! serialized state. Run: `cargo bench --bench fmi2_overhead`.

use railwear::fmi2::*;
use std::ffi::CString;
use std::time::Instant;

fn main() {
    let guid =
        CString::new(railwear::model::xml::guid(&railwear::model::variables::table())).unwrap();
    let name = CString::new("bench").unwrap();
    let f = CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    unsafe {
        let n_inst = 200;
        let t0 = Instant::now();
        for _ in 0..n_inst {
            let c = fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), std::ptr::null(), &f, 0, 0);
            fmi2FreeInstance(c);
        }
        let inst_us = t0.elapsed().as_secs_f64() / n_inst as f64 * 1e6;

        let c = fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), std::ptr::null(), &f, 0, 0);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
        let n = 2_000_000;
        let h = 1e-3;
        let mut t = 0.0;
        let t0 = Instant::now();
        for _ in 0..n {
            assert_eq!(fmi2DoStep(c, t, h, 1), 0);
            t += h;
        }
        let step_ns = t0.elapsed().as_secs_f64() / n as f64 * 1e9;
        let vr = 100u32;
        let mut x = 0.0;
        let t0 = Instant::now();
        for _ in 0..n {
            assert_eq!(fmi2GetReal(c, &vr, 1, &mut x), 0);
        }
        let get_ns = t0.elapsed().as_secs_f64() / n as f64 * 1e9;
        let mut st: FmuState = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut st), 0);
        let mut size = 0usize;
        assert_eq!(fmi2SerializedFMUstateSize(c, st, &mut size), 0);
        fmi2FreeFMUstate(c, &mut st);
        fmi2FreeInstance(c);
        println!(
            "fmi2DoStep (guard + model step, position only): {step_ns:.1} ns/call over {n} calls"
        );
        println!("fmi2GetReal (1 value):                          {get_ns:.1} ns/call");
        println!("fmi2Instantiate + fmi2FreeInstance:              {inst_us:.1} us");
        println!("serialized FMU state:                            {size} bytes");
        println!("final position {x} m after {n} steps of {h} s");
    }
}
