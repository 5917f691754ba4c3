//! A reduced but representative pass for profiling (e.g. under `valgrind --tool=callgrind`):
//! the default case (flexible track with 120 modes, S1002 on 60E1, 120 km/h, contact samples
//! at the default spacings, Kalker at every sample) on the short route (tangent 5 m,
//! transitions 30 m, circle 40 m) with the radius and cant of the default route, contact
//! samples inline on the calling thread, for `RAILWEAR_PROFILE_TIME` simulated seconds
//! (default 2 s: through the entry transition into the circle). Prints the internal step, the
//! samples and each part's time, and a digest of the final state and outputs (FNV-1a of their
//! bits: equal digests before and after a change mean bit-identical results).
//! Run: `cargo run --release --example profile_pass`; `RAILWEAR_BENCH_TRACK_INTEGRATOR=1` integrates
//! the track by Newmark's scheme (`solver.track_integrator`).

use railwear::coupling::CurvingParams;
use railwear::coupling::CurvingRun;
use railwear::track::route::Route;
use std::time::Instant;

fn main() {
    let time: f64 =
        std::env::var("RAILWEAR_PROFILE_TIME").ok().and_then(|s| s.parse().ok()).unwrap_or(2.0);
    let mut p = CurvingParams::paper_default().expect("default case");
    let (radius, cant, contact) = {
        let r = &p.dynamics.route;
        (r.radius, r.superelevation, r.contact_distance)
    };
    p.dynamics.route = Route { contact_distance: contact, ..Route::short(radius, cant) };
    let a = p.analysis_position();
    p.wear.map.s_begin = a - 2.0;
    p.wear.map.s_end = a + 2.0;
    p.sampling.contact_thread = false;
    // RAILWEAR_BENCH_TRACK_INTEGRATOR=1: the track by Newmark's scheme (solver.track_integrator).
    if let Some(x) =
        std::env::var("RAILWEAR_BENCH_TRACK_INTEGRATOR").ok().and_then(|v| v.parse().ok())
    {
        p.dynamics.solver.track_integrator = x;
    }
    p.validate().expect("valid reduced case");
    let t0 = Instant::now();
    let mut run = CurvingRun::new(p.clone(), None).expect("run");
    let build = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let dt = 0.01;
    let steps = (time / dt).round() as usize;
    for _ in 0..steps {
        run.step(dt).expect("step");
    }
    let wall = t1.elapsed().as_secs_f64();
    let h = run.simulation().state().internal_step;
    let tm = run.timings;
    println!(
        "route {:.0} m, analysis at {a:.1} m; build {build:.2} s; {time} s simulated in {wall:.2} s \
         wall (real-time factor {:.3}); internal step {h:.3e} s; position {:.3} m",
        p.dynamics.route.length(),
        time / wall,
        run.simulation().state().s
    );
    println!(
        "samples (wheelsets) {}; dynamics {:.2} s, geometry {:.2} s, contact {:.2} s, wear {:.2} s",
        run.outputs().samples,
        tm.dynamics,
        tm.geometry,
        tm.contact,
        tm.wear
    );
    let st = run.simulation().state();
    let outputs = serde_json::to_string(run.outputs()).expect("outputs serialize");
    let mut digest = Fnv::default();
    for x in st.q.iter().chain(&st.v).chain(&st.a) {
        digest.add(&x.to_bits().to_le_bytes());
    }
    let state_digest = digest.0;
    digest.add(outputs.as_bytes());
    println!("digest: state {state_digest:016x}, state and outputs {:016x}", digest.0);
}

/// FNV-1a (64 bit) over bytes: a digest to compare two runs' results bit for bit.
struct Fnv(u64);

impl Default for Fnv {
    fn default() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
}

impl Fnv {
    fn add(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
    }
}
