//! Randomized sequences of FMI calls with random arguments, legal and illegal
//! (NULL pointers where the API allows them to be checked, wrong states, huge and tiny steps,
//! NaN and infinities, foreign and freed FMU states, damaged state blobs), called through the
//! exported `extern "C"` functions. Nothing may crash; every status is a defined fmi2Status; a
//! value read back with fmi2OK is finite (also in the error state: the outputs of a failed step
//! are refused); after each sequence every live instance still resets and runs.
//!
//! Deterministic: a seeded xorshift64* per sequence (sequence i uses seed i), so a failure is
//! reproduced with RAILWEAR_FUZZ_FIRST=i RAILWEAR_FUZZ_SEQUENCES=1. The count is
//! RAILWEAR_FUZZ_SEQUENCES (default 10 000); progress is printed every 500 sequences.
//!
//! Not tried because they are undefined behaviour for any C API: dangling instance pointers
//! (a freed fmi2Component) and arrays shorter than the count passed with them.

mod common;
use common::*;
use railwear::fmi2::instance::Instance;
use railwear::fmi2::states::MachineState;
use railwear::fmi2::*;
use std::ffi::{c_char, c_int, c_void, CString};
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// Doubles that break things: NaN, infinities, signed zeros, subnormals, extremes.
const NASTY: [f64; 14] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    5e-324,
    -5e-324,
    1e-300,
    f64::MAX,
    -f64::MAX,
    f64::MIN_POSITIVE,
    1.0,
    -1.0,
    1e300,
];

/// Upper end of the ordinary (legal) communication steps, s: small, so that the sequences stay
/// cheap once the physics sub-steps inside a step.
const NORMAL_STEP: f64 = 1e-3;

#[derive(Default)]
struct Counts {
    calls: u64,
    refused: u64,
    instantiations: u64,
    failed_instantiations: u64,
}

struct Live {
    c: Component,
    /// FMU states handed out and not freed, and ones already freed (to pass back illegally).
    states: Vec<FmuState>,
    freed: Vec<FmuState>,
    blobs: Vec<Vec<u8>>,
}

struct Fuzzer<'a> {
    rng: XorShift,
    imp: &'a Importer,
    silent: CallbackFunctions,
    guid: CString,
    vrs: Vec<u32>,
    strings: Vec<CString>,
    live: Vec<Live>,
    n: Counts,
    /// Bit set of the machine states the live instances were seen in.
    seen: u16,
}

impl<'a> Fuzzer<'a> {
    fn real(&mut self) -> f64 {
        match self.rng.below(4) {
            0 => NASTY[self.rng.below(NASTY.len() as u64) as usize],
            1 => 1000.0 * (self.rng.unit() - 0.5),
            2 => f64::from_bits(self.rng.next()),
            _ => self.rng.unit(),
        }
    }

    fn step_size(&mut self) -> f64 {
        match self.rng.below(5) {
            0 => NASTY[self.rng.below(NASTY.len() as u64) as usize],
            // Huge to tiny, without 1 to 100 s: those are legal steps that take long to run
            // (up to 2e7 internal steps), not faults; 1e3 s and more are refused at once.
            1 => 10f64.powi(match self.rng.below(640) as i32 - 320 {
                k @ 0..=2 => -k - 1,
                k => k,
            }),
            _ => NORMAL_STEP * (0.01 + self.rng.unit()),
        }
    }

    fn vr(&mut self) -> u32 {
        if self.rng.chance(85) {
            self.vrs[self.rng.below(self.vrs.len() as u64) as usize]
        } else {
            self.rng.next() as u32
        }
    }

    fn string(&mut self) -> *const c_char {
        if self.rng.chance(5) {
            return null();
        }
        self.strings[self.rng.below(self.strings.len() as u64) as usize].as_ptr()
    }

    /// NULL (a new state) `percent_new` % of the time, else a state to reuse (any kind).
    fn new_or_reused_state(&mut self, i: Option<usize>, percent_new: u64) -> FmuState {
        if self.rng.chance(percent_new) {
            null_mut()
        } else {
            self.fmu_state(i)
        }
    }

    /// Records a state handed out by a successful call.
    fn register(&mut self, status: c_int, i: Option<usize>, st: FmuState) {
        if let (OK, Some(i)) = (status, i) {
            if !self.live[i].states.contains(&st) {
                self.live[i].states.push(st);
            }
        }
    }

    /// The pointer to `v`, or NULL one time in ten.
    fn sometimes_null<T>(&mut self, v: &mut T) -> *mut T {
        if self.rng.chance(10) {
            null_mut()
        } else {
            v
        }
    }

    /// A live component (mostly) or NULL.
    fn component(&mut self) -> (Component, Option<usize>) {
        if self.live.is_empty() || self.rng.chance(4) {
            return (null_mut(), None);
        }
        let i = self.rng.below(self.live.len() as u64) as usize;
        (self.live[i].c, Some(i))
    }

    /// A state to pass: one of this instance, another instance's, a freed one, NULL, garbage.
    fn fmu_state(&mut self, i: Option<usize>) -> FmuState {
        let pick = |rng: &mut XorShift, v: &[FmuState]| {
            (!v.is_empty()).then(|| v[rng.below(v.len() as u64) as usize])
        };
        let own = i.map(|i| &self.live[i]);
        let choice = self.rng.below(10);
        let s = match choice {
            0..=5 => own.and_then(|l| pick(&mut self.rng, &l.states)),
            6 => own.and_then(|l| pick(&mut self.rng, &l.freed)),
            7 => {
                let j = self.rng.below(self.live.len().max(1) as u64) as usize;
                self.live.get(j).and_then(|l| pick(&mut self.rng, &l.states))
            }
            8 => Some((self.rng.next() & !7) as usize as FmuState),
            _ => None,
        };
        s.unwrap_or(null_mut())
    }

    fn instantiate(&mut self) {
        let name = match self.rng.below(10) {
            0 => null(),
            1 | 2 => self.string(),
            _ => self.strings[0].as_ptr(),
        };
        let kind = match self.rng.below(12) {
            0 => 0,
            1 => self.rng.next() as c_int,
            _ => 1,
        };
        let guid = match self.rng.below(12) {
            0 => null(),
            1 => self.string(),
            _ => self.guid.as_ptr(),
        };
        let resource = self.string();
        let functions: *const CallbackFunctions = match self.rng.below(20) {
            0 => null(),
            1..=3 => &self.silent,
            _ => &self.imp.functions,
        };
        let logging = self.rng.below(3) as c_int;
        // SAFETY: every pointer is NULL or valid for the call.
        let c = unsafe { fmi2Instantiate(name, kind, guid, resource, functions, 0, logging) };
        self.n.instantiations += 1;
        if c.is_null() {
            self.n.failed_instantiations += 1;
        } else {
            unsafe { fuzz_case(c) };
            self.live.push(Live { c, states: Vec::new(), freed: Vec::new(), blobs: Vec::new() });
        }
    }

    /// One random call; returns its status (-1 for calls without one).
    unsafe fn call(&mut self) -> c_int {
        let (c, i) = self.component();
        if !c.is_null() && self.rng.chance(45) {
            return self.progress(c, i);
        }
        let n = self.rng.below(4) as usize;
        let null_array = self.rng.chance(10);
        let vrs: Vec<u32> = (0..n).map(|_| self.vr()).collect();
        let vr_ptr = if null_array { null() } else { vrs.as_ptr() };
        match self.rng.below(33) {
            0 => {
                self.instantiate();
                -1
            }
            1 => {
                if let Some(i) = i {
                    let l = self.live.swap_remove(i);
                    fmi2FreeInstance(l.c);
                } else {
                    fmi2FreeInstance(null_mut());
                }
                -1
            }
            2 => {
                let (tol, t0, stop) = (self.real(), self.real(), self.real());
                let t0 = if self.rng.chance(70) { 0.0 } else { t0 };
                fmi2SetupExperiment(
                    c,
                    self.rng.below(2) as c_int,
                    tol,
                    t0,
                    self.rng.below(2) as c_int,
                    stop,
                )
            }
            3 => fmi2EnterInitializationMode(c),
            4 => fmi2ExitInitializationMode(c),
            5 => fmi2Terminate(c),
            6 => reset(c),
            7 => {
                let mut out = vec![0.0f64; n];
                let p = out_ptr(&mut out, null_array);
                let s = fmi2GetReal(c, vr_ptr, n, p);
                if s == OK && !null_array {
                    // Also in the error state: the outputs of a failed step are not reported.
                    for x in &out {
                        assert!(x.is_finite(), "fmi2GetReal gave {x} with fmi2OK");
                    }
                }
                s
            }
            8 => {
                let mut out = vec![0 as c_int; n];
                fmi2GetInteger(c, vr_ptr, n, out_ptr(&mut out, null_array))
            }
            9 => {
                let mut out = vec![0 as c_int; n];
                fmi2GetBoolean(c, vr_ptr, n, out_ptr(&mut out, null_array))
            }
            10 => {
                let mut out = vec![null::<c_char>(); n];
                let s = fmi2GetString(c, vr_ptr, n, out_ptr(&mut out, null_array));
                if s == OK && !null_array {
                    for p in &out {
                        assert!(!p.is_null());
                        let _ = std::ffi::CStr::from_ptr(*p).to_bytes().len();
                    }
                }
                s
            }
            11 => {
                let vals: Vec<f64> = (0..n).map(|_| self.real()).collect();
                fmi2SetReal(c, vr_ptr, n, if null_array { null() } else { vals.as_ptr() })
            }
            12 => {
                let vals: Vec<c_int> = (0..n).map(|_| self.rng.next() as c_int).collect();
                fmi2SetInteger(c, vr_ptr, n, vals.as_ptr())
            }
            13 => {
                let vals: Vec<c_int> = (0..n).map(|_| self.rng.below(3) as c_int).collect();
                fmi2SetBoolean(c, vr_ptr, n, vals.as_ptr())
            }
            14 => {
                let vals: Vec<*const c_char> = (0..n).map(|_| self.string()).collect();
                fmi2SetString(c, vr_ptr, n, if null_array { null() } else { vals.as_ptr() })
            }
            15 => {
                let mut st = self.new_or_reused_state(i, 70);
                let p: *mut FmuState = self.sometimes_null(&mut st);
                let s = fmi2GetFMUstate(c, p);
                self.register(s, i, st);
                s
            }
            16 => {
                let st = self.fmu_state(i);
                fmi2SetFMUstate(c, st)
            }
            17 => {
                let mut st = self.fmu_state(i);
                let before = st;
                let p: *mut FmuState = if self.rng.chance(5) { null_mut() } else { &mut st };
                let s = fmi2FreeFMUstate(c, p);
                if let (OK, Some(i)) = (s, i) {
                    if !p.is_null() && !before.is_null() {
                        assert!(st.is_null(), "FreeFMUstate sets the pointer to NULL");
                        let l = &mut self.live[i];
                        l.states.retain(|&x| x != before);
                        l.freed.push(before);
                    }
                }
                s
            }
            18 => {
                let st = self.fmu_state(i);
                let mut size = 0usize;
                let p: *mut usize = if self.rng.chance(5) { null_mut() } else { &mut size };
                fmi2SerializedFMUstateSize(c, st, p)
            }
            19 => {
                let st = self.fmu_state(i);
                let mut size = 0usize;
                let _ = fmi2SerializedFMUstateSize(c, st, &mut size);
                let cap = match self.rng.below(4) {
                    0 => 0,
                    1 => self.rng.below(size as u64 + 1) as usize,
                    _ => size,
                };
                let mut buf = vec![0u8; cap];
                let p =
                    if self.rng.chance(5) { null_mut() } else { buf.as_mut_ptr() as *mut c_char };
                let s = fmi2SerializeFMUstate(c, st, p, cap);
                if let (OK, Some(i)) = (s, i) {
                    buf.truncate(size);
                    self.live[i].blobs.push(buf);
                }
                s
            }
            20 => {
                let blob = self.blob(i);
                let mut st = self.new_or_reused_state(i, 80);
                let p: *mut FmuState = self.sometimes_null(&mut st);
                let bp = if self.rng.chance(5) { null() } else { blob.as_ptr() as *const c_char };
                let s = fmi2DeSerializeFMUstate(c, bp, blob.len(), p);
                self.register(s, i, st);
                s
            }
            21 => {
                let mut out = vec![0.0; n];
                let dv = vec![1.0; n];
                fmi2GetDirectionalDerivative(c, vr_ptr, n, vr_ptr, n, dv.as_ptr(), out.as_mut_ptr())
            }
            22 => {
                let order = vec![1 as c_int; n];
                let v = vec![0.0; n];
                fmi2SetRealInputDerivatives(c, vr_ptr, n, order.as_ptr(), v.as_ptr())
            }
            23 => {
                let order = vec![1 as c_int; n];
                let mut v = vec![0.0; n];
                fmi2GetRealOutputDerivatives(c, vr_ptr, n, order.as_ptr(), v.as_mut_ptr())
            }
            24..=27 => {
                // Mostly at the FMU's own time (legal), sometimes elsewhere.
                let now = if c.is_null() { 0.0 } else { (*(c as *const Instance)).snap.model.time };
                let t = if self.rng.chance(85) { now } else { self.real() };
                let h = self.step_size();
                let s = fmi2DoStep(c, t, h, self.rng.below(2) as c_int);
                if s == OK {
                    let pos = (*(c as *const Instance)).snap.model.position;
                    assert!(pos.is_finite(), "fmi2DoStep OK with position {pos} (t {t}, h {h})");
                }
                s
            }
            28 => fmi2CancelStep(c),
            29 => {
                let mut v: c_int = 0;
                let kind = self.rng.below(6) as c_int - 1;
                fmi2GetStatus(c, kind, self.sometimes_null(&mut v))
            }
            30 => {
                let mut v = 0.0;
                let kind = self.rng.below(6) as c_int - 1;
                fmi2GetRealStatus(c, kind, self.sometimes_null(&mut v))
            }
            31 => {
                let mut v: c_int = 0;
                let mut p: *const c_char = null();
                let kind = self.rng.below(6) as c_int - 1;
                if self.rng.chance(50) {
                    fmi2GetBooleanStatus(c, kind, &mut v)
                } else if self.rng.chance(50) {
                    fmi2GetIntegerStatus(c, kind, &mut v)
                } else {
                    fmi2GetStringStatus(c, kind, &mut p)
                }
            }
            _ => {
                let cats: Vec<*const c_char> = (0..n).map(|_| self.string()).collect();
                let p = if null_array { null() } else { cats.as_ptr() };
                fmi2SetDebugLogging(c, self.rng.below(2) as c_int, n, p)
            }
        }
    }

    /// The call a master would make next in the instance's state (to reach every state).
    unsafe fn progress(&mut self, c: Component, i: Option<usize>) -> c_int {
        let inst = &*(c as *const Instance);
        match inst.state() {
            MachineState::Instantiated if self.rng.chance(30) => {
                fmi2SetupExperiment(c, 0, 0.0, 0.0, self.rng.below(2) as c_int, 1e3)
            }
            MachineState::Instantiated => fmi2EnterInitializationMode(c),
            MachineState::InitializationMode => fmi2ExitInitializationMode(c),
            MachineState::StepComplete if self.rng.chance(3) => fmi2Terminate(c),
            MachineState::StepComplete => {
                let now = inst.snap.model.time;
                fmi2DoStep(c, now, NORMAL_STEP * (0.01 + self.rng.unit()), 1)
            }
            MachineState::Error if self.rng.chance(50) => {
                let st = self.fmu_state(i);
                fmi2SetFMUstate(c, st)
            }
            _ => reset(c),
        }
    }

    /// A blob to deserialize: a real one (intact or damaged) or random bytes.
    fn blob(&mut self, i: Option<usize>) -> Vec<u8> {
        let real = i.and_then(|i| {
            let b = &self.live[i].blobs;
            (!b.is_empty()).then(|| b[self.rng.below(b.len() as u64) as usize].clone())
        });
        let mut b = match real {
            Some(b) => b,
            None => (0..self.rng.below(200)).map(|_| self.rng.next() as u8).collect(),
        };
        match self.rng.below(5) {
            0 if !b.is_empty() => {
                let k = self.rng.below(b.len() as u64) as usize;
                b[k] ^= 1 << self.rng.below(8);
            }
            1 => {
                let k = self.rng.below(b.len() as u64 + 1) as usize;
                b.truncate(k);
            }
            2 => b.push(self.rng.next() as u8),
            _ => {}
        }
        b
    }

    /// After a sequence: every live instance still resets, initializes and steps; then freed.
    unsafe fn finish(&mut self) {
        for l in std::mem::take(&mut self.live) {
            assert_eq!(reset(l.c), OK, "Reset after a random sequence");
            assert_eq!(fmi2SetupExperiment(l.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(l.c), OK);
            assert_eq!(fmi2ExitInitializationMode(l.c), OK);
            assert_eq!(fmi2DoStep(l.c, 0.0, 0.1, 1), OK);
            for st in l.states.iter().take(1) {
                // A state handed out during the sequence is still restorable.
                let s = fmi2SetFMUstate(l.c, *st);
                assert_eq!(s, OK, "a live state restores after the sequence");
            }
            fmi2FreeInstance(l.c);
        }
    }
}

/// The array's pointer, or NULL when `null_array` (with a count that may be non-zero).
fn out_ptr<T>(v: &mut [T], null_array: bool) -> *mut T {
    if null_array {
        null_mut()
    } else {
        v.as_mut_ptr()
    }
}

/// fmi2Reset, then the fuzz case's parameters again (Reset restores the full default case's
/// start values).
unsafe fn reset(c: Component) -> c_int {
    let s = fmi2Reset(c);
    if s == OK {
        fuzz_case(c);
    }
    s
}

/// The quick case with a coarser contact table (21 lateral positions instead of 61): every
/// initialization builds the coupled model, and the table's contact searches are most of a
/// sequence's time. The calls, not the physics, are under test here; a coarse table that loses
/// contact after some 65 m of route is one more error path for the sequences.
unsafe fn fuzz_case(c: Component) {
    apply_quick_case(c).expect("the quick case");
    let (vr, points) = (vr("contact.table_points"), 21);
    assert_eq!(fmi2SetInteger(c, &vr, 1, &points), OK, "contact.table_points = 21");
}

#[test]
fn random_call_sequences_never_crash() {
    // A watchdog: a call that hangs (e.g. a model sub-stepping a 1e300 s step) fails the test
    // with the sequence to replay instead of stalling CI. RAILWEAR_FUZZ_TIMEOUT seconds.
    let timeout = env_u64("RAILWEAR_FUZZ_TIMEOUT", 300);
    let progress = Arc::new(AtomicU64::new(u64::MAX));
    let (done, finished) = std::sync::mpsc::channel();
    let p = Arc::clone(&progress);
    let worker = std::thread::spawn(move || {
        let r = std::panic::catch_unwind(|| fuzz(&p));
        let _ = done.send(());
        if let Err(e) = r {
            std::panic::resume_unwind(e);
        }
    });
    if finished.recv_timeout(std::time::Duration::from_secs(timeout)).is_err() {
        let seq = progress.load(Ordering::SeqCst);
        assert_ne!(seq, u64::MAX, "fuzz: not started after {timeout} s");
        panic!("fuzz: not finished after {timeout} s, stuck in sequence {seq}: replay with RAILWEAR_FUZZ_FIRST={seq} RAILWEAR_FUZZ_SEQUENCES=1");
    }
    worker.join().expect("fuzz worker failed");
}

fn fuzz(progress: &AtomicU64) {
    let sequences = env_u64("RAILWEAR_FUZZ_SEQUENCES", 10_000);
    let first = env_u64("RAILWEAR_FUZZ_FIRST", 0);
    let imp = Importer::new();
    let strings: Vec<CString> = [
        "instance",
        "",
        " ",
        "S1002",
        "60E1",
        "/no/such/file.prw",
        "file:///tmp",
        "file://",
        "file:////",
        "file:///%zz/x",
        "http://x/",
        "%s%n%p#r1#",
        "logAll",
        "logEvents",
        "logStatusError",
        "logProgress",
        "unknown",
        "{00000000-0000-0000-0000-000000000000}",
    ]
    .iter()
    .map(|s| CString::new(*s).unwrap())
    .chain([
        CString::new(vec![0xffu8, 0xfe, 0x41]).unwrap(), // not UTF-8
        CString::new("x".repeat(10_000)).unwrap(),
        guid(),
    ])
    .collect();
    let mut total = Counts::default();
    let mut sequences_with_illegal = 0;
    let mut seen = 0u16;
    let started = std::time::Instant::now();
    for seq in first..first + sequences {
        progress.store(seq, Ordering::SeqCst);
        // Progress on stderr for long runs (the full count takes about an hour): a run that is
        // stopped still says how far it got.
        if seq > first && (seq - first).is_multiple_of(500) {
            eprintln!(
                "fuzz: {} of {sequences} sequences done, {:.0} s",
                seq - first,
                started.elapsed().as_secs_f64()
            );
        }
        let mut f = Fuzzer {
            rng: XorShift::new(seq),
            imp: &imp,
            silent: CallbackFunctions {
                logger: None,
                allocate_memory: None,
                free_memory: None,
                step_finished: None,
                component_environment: null_mut::<c_void>(),
            },
            guid: guid(),
            vrs: railwear::model::variables::table().iter().map(|v| v.vr).collect(),
            strings: strings.clone(),
            live: Vec::new(),
            n: Counts::default(),
            seen: 0,
        };
        for _ in 0..1 + f.rng.below(3) {
            f.instantiate();
        }
        let calls = 5 + f.rng.below(40);
        let mut illegal = 0;
        for _ in 0..calls {
            // SAFETY: every pointer passed is NULL, valid, or an FMU-state value the FMU checks
            // before any use; instances are never used after fmi2FreeInstance.
            let s = unsafe { f.call() };
            assert!((-1..=5).contains(&s), "status {s} is not an fmi2Status");
            f.n.calls += 1;
            if s == ERR {
                f.n.refused += 1;
                illegal += 1;
            }
            imp.take_messages();
            for l in &f.live {
                f.seen |= unsafe { (*(l.c as *const Instance)).state() }.bit();
            }
        }
        seen |= f.seen;
        unsafe { f.finish() };
        imp.take_messages();
        sequences_with_illegal += (illegal > 0) as u64;
        total.calls += f.n.calls;
        total.refused += f.n.refused;
        total.instantiations += f.n.instantiations;
        total.failed_instantiations += f.n.failed_instantiations;
    }
    println!(
        "fuzz: {sequences} sequences, {} calls ({} refused with fmi2Error), {} instantiations ({} refused), {sequences_with_illegal} sequences with an illegal call",
        total.calls, total.refused, total.instantiations, total.failed_instantiations
    );
    assert!(total.refused > 0 && total.calls > total.refused, "both legal and illegal calls");
    if sequences >= 100 {
        use MachineState as S;
        for st in [S::Instantiated, S::InitializationMode, S::StepComplete, S::Terminated, S::Error]
        {
            assert!(seen & st.bit() != 0, "no sequence reached {st:?}");
        }
    }
}
