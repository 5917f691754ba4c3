//! Four instances stepped on four threads give bit-identical results to the
//! same runs one after another, and runs are deterministic bit for bit.

mod common;
use common::*;
use railwear::fmi2::*;

/// One run: its own speed and a seeded sequence of variable steps, a state saved, serialized,
/// restored and re-stepped on the way. Returns the bits of every Real output after every step
/// and the serialized states.
fn run(imp: &Importer, seed: u64, steps: usize) -> (Vec<u64>, Vec<Vec<u8>>) {
    let mut rng = XorShift::new(seed);
    let outputs: Vec<u32> = real_outputs().iter().map(|v| v.vr).collect();
    let mut bits = Vec::with_capacity(steps * outputs.len());
    let mut blobs = Vec::new();
    unsafe {
        let c = imp.initialized(&format!("run {seed}"), None);
        assert_eq!(set_real(c, vr("speed"), 5.0 + 90.0 * rng.unit()), OK);
        let mut t = 0.0;
        let mut vals = vec![0.0; outputs.len()];
        for k in 0..steps {
            let h = 1e-5 + 1e-3 * rng.unit();
            assert_eq!(fmi2DoStep(c, t, h, 1), OK);
            t += h;
            if k % 97 == 0 {
                // Tunable speed changed between steps.
                assert_eq!(set_real(c, vr("speed"), 5.0 + 90.0 * rng.unit()), OK);
            }
            if k % 500 == 250 {
                let st = save(c);
                let mut size = 0;
                assert_eq!(fmi2SerializedFMUstateSize(c, st, &mut size), OK);
                let mut blob = vec![0u8; size];
                assert_eq!(fmi2SerializeFMUstate(c, st, blob.as_mut_ptr() as *mut _, size), OK);
                blobs.push(blob);
                // Step on, then go back and step again: the second path is the one kept.
                assert_eq!(fmi2DoStep(c, t, 0.1, 1), OK);
                assert_eq!(fmi2SetFMUstate(c, st), OK);
                let mut st = st;
                assert_eq!(fmi2FreeFMUstate(c, &mut st), OK);
            }
            assert_eq!(fmi2GetReal(c, outputs.as_ptr(), outputs.len(), vals.as_mut_ptr()), OK);
            bits.extend(vals.iter().map(|x| x.to_bits()));
        }
        fmi2FreeInstance(c);
    }
    (bits, blobs)
}

#[test]
fn four_threads_equal_four_sequential_runs_bit_for_bit() {
    let steps = env_u64("RAILWEAR_THREAD_STEPS", 1000) as usize;
    let seeds = [11u64, 22, 33, 44];
    let imp = Importer::new();
    let sequential: Vec<_> = seeds.iter().map(|&s| run(&imp, s, steps)).collect();
    let again: Vec<_> = seeds.iter().map(|&s| run(&imp, s, steps)).collect();
    assert!(sequential == again, "two sequential runs differ: not deterministic");
    let threaded: Vec<_> = std::thread::scope(|scope| {
        let handles: Vec<_> = seeds
            .iter()
            .map(|&s| {
                scope.spawn(move || {
                    // Each thread its own importer (logger environment), as a master would.
                    let imp = Importer::new();
                    run(&imp, s, steps)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (i, (a, b)) in sequential.iter().zip(&threaded).enumerate() {
        assert_eq!(a.0.len(), b.0.len());
        let first = a.0.iter().zip(&b.0).position(|(x, y)| x != y);
        assert_eq!(first, None, "run {i}: threaded output differs at value {first:?}");
        assert_eq!(a.1, b.1, "run {i}: serialized states differ");
    }
    // The runs differ from each other (their speeds differ): the comparison is not vacuous.
    assert_ne!(sequential[0].0, sequential[1].0);
    println!(
        "threads: 4 runs x {steps} steps, {} output values compared bit for bit",
        sequential.iter().map(|r| r.0.len()).sum::<usize>()
    );
}
