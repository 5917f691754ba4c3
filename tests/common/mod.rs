//! Shared helpers of the integration tests: the FMU's C API called as an importer calls it,
//! with a logger that records every message into a per-instance sink.
#![allow(dead_code)]

use railwear::fmi2::*;
use railwear::model::variables::{table, Causality, VarType, Variable};
use std::ffi::{c_char, c_int, CStr, CString};
use std::ptr::null;
use std::sync::Mutex;

pub const OK: c_int = Status::OK as c_int;
pub const WARNING: c_int = Status::Warning as c_int;
pub const DISCARD: c_int = Status::Discard as c_int;
pub const ERR: c_int = Status::Error as c_int;

pub use railwear::fmi2::test_support::{apply_quick_case, Message, Sink};

/// The GUID the binary expects (the one in the XML the table generates).
pub fn guid() -> CString {
    CString::new(railwear::model::xml::guid(&table())).unwrap()
}

/// An importer: callbacks with a logger writing into its own sink.
pub struct Importer {
    pub sink: Box<Sink>,
    pub functions: CallbackFunctions,
    guid: CString,
}

impl Importer {
    pub fn new() -> Importer {
        let sink: Box<Sink> = Box::new(Mutex::new(Vec::new()));
        let functions = railwear::fmi2::test_support::collecting(&sink);
        Importer { sink, functions, guid: guid() }
    }

    /// fmi2Instantiate (co-simulation, no resources) with the quick case's parameters set
    /// (`railwear::model::QUICK_CASE`: every initialization builds the coupled model).
    pub fn instantiate(&self, name: &str, logging_on: bool) -> Component {
        let c = self.instantiate_default(name, logging_on);
        if !c.is_null() {
            // SAFETY: c is a live instance.
            unsafe { apply_quick_case(c).expect("the quick case") };
            self.take_messages();
        }
        c
    }

    /// fmi2Instantiate (co-simulation, no resources) with the default start values.
    pub fn instantiate_default(&self, name: &str, logging_on: bool) -> Component {
        let name = CString::new(name).unwrap();
        // SAFETY: all pointers live for the call; functions outlives the instance.
        unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                1,
                self.guid.as_ptr(),
                null(),
                &self.functions,
                0,
                logging_on as c_int,
            )
        }
    }

    /// Instantiated, set up (start 0, optional stop time) and initialized.
    pub fn initialized(&self, name: &str, stop: Option<f64>) -> Component {
        let c = self.instantiate(name, false);
        assert!(!c.is_null());
        unsafe {
            assert_eq!(
                fmi2SetupExperiment(c, 0, 0.0, 0.0, stop.is_some() as c_int, stop.unwrap_or(0.0)),
                OK
            );
            assert_eq!(fmi2EnterInitializationMode(c), OK);
            assert_eq!(fmi2ExitInitializationMode(c), OK);
        }
        c
    }

    pub fn take_messages(&self) -> Vec<Message> {
        std::mem::take(&mut *self.sink.lock().unwrap())
    }

    /// The error messages logged since the last take, joined.
    pub fn errors(&self) -> String {
        self.take_messages()
            .into_iter()
            .filter(|m| m.0 == ERR && m.1 == "logStatusError")
            .map(|m| m.2)
            .collect::<Vec<_>>()
            .join("\n")
    }
}

pub unsafe fn get_real(c: Component, vr: u32) -> f64 {
    let mut v = f64::NAN;
    assert_eq!(fmi2GetReal(c, &vr, 1, &mut v), OK, "GetReal vr {vr}");
    v
}

pub unsafe fn set_real(c: Component, vr: u32, x: f64) -> c_int {
    fmi2SetReal(c, &vr, 1, &x)
}

pub unsafe fn get_string(c: Component, vr: u32) -> String {
    let mut p: *const c_char = null();
    assert_eq!(fmi2GetString(c, &vr, 1, &mut p), OK, "GetString vr {vr}");
    CStr::from_ptr(p).to_str().unwrap().to_owned()
}

pub unsafe fn set_string(c: Component, vr: u32, s: &str) -> c_int {
    let s = CString::new(s).unwrap();
    let p = s.as_ptr();
    fmi2SetString(c, &vr, 1, &p)
}

/// fmi2GetFMUstate into a new state.
pub unsafe fn save(c: Component) -> FmuState {
    let mut st: FmuState = std::ptr::null_mut();
    assert_eq!(fmi2GetFMUstate(c, &mut st), OK);
    assert!(!st.is_null());
    st
}

/// The variables of the table by kind.
pub fn real_parameters() -> Vec<Variable> {
    table()
        .into_iter()
        .filter(|v| v.ty == VarType::Real && v.causality == Causality::Parameter)
        .collect()
}

pub fn string_parameters() -> Vec<Variable> {
    table()
        .into_iter()
        .filter(|v| v.ty == VarType::String && v.causality == Causality::Parameter)
        .collect()
}

pub fn real_outputs() -> Vec<Variable> {
    table()
        .into_iter()
        .filter(|v| v.ty == VarType::Real && v.causality == Causality::Output)
        .collect()
}

/// The value reference of a variable by name.
pub fn vr(name: &str) -> u32 {
    table().into_iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no variable {name}")).vr
}

/// A small deterministic PRNG (xorshift64*, Vigna 2016) for the randomized tests.
#[derive(Clone, Debug)]
pub struct XorShift(pub u64);

impl XorShift {
    pub fn new(seed: u64) -> XorShift {
        XorShift(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    pub fn next(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    /// Uniform in 0..n (n > 0).
    pub fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    pub fn chance(&mut self, percent: u64) -> bool {
        self.below(100) < percent
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// An unsigned setting from the environment (test counts, timeouts), or `default`.
pub fn env_u64(name: &str, default: u64) -> u64 {
    std::env::var(name).ok().and_then(|s| s.parse().ok()).unwrap_or(default)
}
