//! Study of a partitioned scheme for the coupled run (docs/performance.md, section "The
//! internal step"): the flexible track integrated implicitly (Newmark's average acceleration,
//! unconditionally stable for the linear track) with the wheel-rail forces explicit, the
//! vehicle by Zhai's explicit method as now. Prints
//!
//! 1. the pieces of today's internal step (`Model::step_limit_parts`) at the default case's
//!    start in the circle;
//! 2. the rail heads' effective point inertance under the implicit track,
//!    g^T (M + h/2 C + h^2/4 K)^-1 g (g a unit wheel force), and the step the vehicle and the
//!    contacts alone then allow (the same bounds without the track's own, the rail side with
//!    that inertance, the creep's rail side explicit), found as a fixed point in h;
//! 3. a prototype of the scheme (the solve by blocks, `BlockSolver`, checked against a dense
//!    Cholesky factor of M + h/2 C + h^2/4 K; the wheel forces of the step's start applied
//!    over the step) against the explicit scheme, disturbed as in the dynamics' step tests
//!    (from the joint equilibrium in the circle, wheelset 1 pushed laterally at 0.05 m/s and
//!    the carbody lifted 3 mm, 0.15 s sampled every 1 ms), the largest differences of the wheel
//!    loads and creep forces in the tests' units (1 % of the static load, 1 % of the largest
//!    creep force), for several steps. `RAILWEAR_STUDY_QUICK=1` runs one step (0.1 ms) only,
//!    for callgrind.
//!
//! Run: `cargo run --release --example implicit_track` (about a minute).

// The prototype's loops run over DOF indices into several arrays at once.
#![allow(clippy::needless_range_loop)]

use nalgebra::{DMatrix, DVector};
use railwear::coupling::{CurvingParams, CurvingRun};
use railwear::dynamics::{Model, SimState, Simulation};
use railwear::track::{FlexibleTrack, TrackModel, WheelForces, WheelRailForce};
use railwear::vehicle::{self, NDOF};
use std::time::Instant;

fn main() {
    let mut p = CurvingParams::paper_default().expect("default case");
    p.sampling.contact_thread = false;
    let run = CurvingRun::new(p.clone(), None).expect("run");
    let base = run.simulation().model();
    let mut dp = base.params.clone();
    dp.solver.start_position = p.analysis_position();
    let half = dp.vehicle.half_wheelbase;
    let new_track = || FlexibleTrack::centred(p.track.clone(), half).expect("track");
    let mut sim =
        Simulation::new(dp.clone(), Box::new(new_track()), base.geometry.clone()).expect("sim");
    let mut st = sim.state().clone();
    st.v[vehicle::yw(0)] += 0.05;
    st.q[vehicle::ZC] += 0.003;
    sim.set_state(st.clone()).expect("state");
    let model = sim.model();
    let parts =
        model.step_limit_parts(st.s, st.speed, &st.q, &st.v, &st.wear_depth).expect("parts");
    let [[a, b], [c, d]] = model.rail_inertance;
    let explicit_inertance = [a, b, c, d];
    let (w2, cr) = parts.bounds(&explicit_inertance, true);
    let h_explicit = parts.safety * railwear::dynamics::zhai_step_limit(w2, cr);
    println!("1. today's step {h_explicit:.4e} s (safety {}):", parts.safety);
    println!(
        "   omega^2: vehicle {:.3e}, track {:.3e} (omega {:.0} rad/s), rail side {:.3e} 1/s^2; \
         damping: vehicle {:.3e}, track {:.3e}, rail side (Hunt and Crossley) {:.3e} 1/s",
        parts.vehicle_w2,
        parts.track_w2,
        parts.track_w2.sqrt(),
        w2 - parts.vehicle_w2 - parts.track_w2,
        parts.vehicle_c,
        parts.track_c,
        cr - parts.vehicle_c - parts.track_c
    );
    println!("   rail point inertances (1/kg, lateral, vertical): {explicit_inertance:.4?}");
    let (w2v, cv) = parts.bounds(&explicit_inertance, false);
    println!(
        "   without the track's own bounds (rail inertances kept): {:.4e} s",
        parts.safety * railwear::dynamics::zhai_step_limit(w2v, cv)
    );

    let track = new_track();
    let t0 = Instant::now();
    let (mass, kc) = assemble(&track);
    println!("   (K and C assembled by probing in {:.2} s)", t0.elapsed().as_secs_f64());
    for implicit_creep in [false, true] {
        let mut parts = parts;
        parts.implicit_creep = implicit_creep;
        println!(
            "2. implicit track, explicit contacts, the creep's rail side {}:",
            if implicit_creep { "implicit (as today)" } else { "explicit" }
        );
        let mut h = h_explicit;
        for _ in 0..12 {
            let a = newmark_matrix(&mass, &kc, h);
            let chol = a.cholesky().expect("M + h/2 C + h^2/4 K is SPD");
            let inertance = effective_inertance(&track, &chol);
            let (w2, c) = parts.bounds(&inertance, false);
            let next = parts.safety * railwear::dynamics::zhai_step_limit(w2, c);
            println!(
                "   h {h:.4e} s: effective inertances {:.4?} 1/kg (wheel 1) -> omega^2 {w2:.3e}, c {c:.3e}: step {next:.4e} s",
                inertance[0]
            );
            if (next - h).abs() < 1e-3 * h {
                break;
            }
            h = next;
        }
    }

    println!("3. prototype against the explicit scheme (0.15 s, every 1 ms):");
    let q0 = dp.static_wheel_load();
    let reference = explicit_run(&mut sim, &st);
    // RAILWEAR_STUDY_QUICK: one step (0.1 ms) of the prototype against the default explicit
    // run only (for callgrind: the per-step costs of both schemes).
    let quick = std::env::var("RAILWEAR_STUDY_QUICK").is_ok();
    let reference_small = if quick {
        reference.clone()
    } else {
        let mut small = dp.clone();
        small.solver.step_safety = 0.2;
        let mut s =
            Simulation::new(small, Box::new(new_track()), base.geometry.clone()).expect("sim");
        explicit_run(&mut s, &st)
    };
    let (dq, df, f_max) =
        railwear::dynamics::largest_force_differences(&reference_small, &reference);
    println!(
        "   explicit, default step {h_explicit:.3e} s against safety 0.2: loads {:.4} %, creep forces {:.4} % (of {f_max:.0} N)",
        100.0 * dq / q0,
        100.0 * df / f_max
    );
    let model = sim.model();
    let per_ms: &[usize] = if quick { &[10] } else { &[40, 20, 10, 8, 6, 5] };
    for &steps_per_ms in per_ms {
        let h = 1e-3 / steps_per_ms as f64;
        let a = newmark_matrix(&mass, &kc, h);
        let (blocks, leak) = BlockSolver::new(&track, &a);
        // The blocks against the dense factor on a test vector.
        let b: Vec<f64> = (0..a.nrows()).map(|i| ((i * 37 % 101) as f64 - 50.0) * 1e3).collect();
        let dense = Solver::Dense(a.cholesky().expect("SPD")).solve(&b);
        let fast = Solver::Blocks(blocks);
        let x = fast.solve(&b);
        let err = x.iter().zip(&dense).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
            / dense.iter().map(|y| y.abs()).fold(0.0, f64::max);
        let t = Instant::now();
        match partitioned_run(model, &track, &fast, &st, h, steps_per_ms) {
            Ok(out) => {
                let wall = t.elapsed().as_secs_f64();
                let (dq, df, _) =
                    railwear::dynamics::largest_force_differences(&reference_small, &out);
                println!(
                    "   h {h:.3e} s: loads {:.4} %, creep forces {:.4} % of the explicit small-step run; {:.1} us per step wall (block solve: coupling outside the blocks {leak:.1e}, against the dense solve {err:.1e})",
                    100.0 * dq / q0,
                    100.0 * df / f_max,
                    1e6 * wall / (150 * steps_per_ms) as f64
                );
            }
            Err(e) => println!("   h {h:.3e} s: failed: {e}"),
        }
    }
    let t = Instant::now();
    explicit_run(&mut sim, &st);
    println!(
        "   (explicit scheme, default step: {:.1} us per step wall)",
        1e6 * t.elapsed().as_secs_f64() / (0.15 / h_explicit)
    );
}

/// The explicit scheme from `st` over 0.15 s, the wheel outputs every 1 ms.
fn explicit_run(sim: &mut Simulation, st: &SimState) -> Vec<[railwear::dynamics::WheelOutput; 4]> {
    sim.set_state(st.clone()).expect("state");
    (0..150)
        .map(|_| {
            sim.step(1e-3).expect("explicit step");
            sim.outputs().wheels
        })
        .collect()
}

/// The track's diagonal mass and its stiffness and damping matrices (dense, by probing the
/// generalized forces with unit displacements and velocities): (M, (K, C)).
fn assemble(track: &FlexibleTrack) -> (Vec<f64>, (DMatrix<f64>, DMatrix<f64>)) {
    let n = track.dof();
    let zero = vec![0.0; n];
    let mut unit = vec![0.0; n];
    let mut col = vec![0.0; n];
    let mut k = DMatrix::zeros(n, n);
    let mut c = DMatrix::zeros(n, n);
    for j in 0..n {
        unit[j] = 1.0;
        track.generalized_forces(&unit, &zero, None, &mut col);
        for i in 0..n {
            k[(i, j)] = -col[i];
        }
        track.generalized_forces(&zero, &unit, None, &mut col);
        for i in 0..n {
            c[(i, j)] = -col[i];
        }
        unit[j] = 0.0;
    }
    (track.mass_diagonal().to_vec(), (k, c))
}

/// Newmark's (average acceleration) iteration matrix M + h/2 C + h^2/4 K, symmetrised.
fn newmark_matrix(mass: &[f64], (k, c): &(DMatrix<f64>, DMatrix<f64>), h: f64) -> DMatrix<f64> {
    let mut a = k * (0.25 * h * h) + c * (0.5 * h);
    for (i, m) in mass.iter().enumerate() {
        a[(i, i)] += m;
    }
    (&a + a.transpose()) * 0.5
}

/// The rail heads' acceleration per newton of wheel force under Newmark's scheme, per wheel
/// (lateral, vertical): g^T A^-1 g for the unit wheel force's generalized force g.
fn effective_inertance(
    track: &FlexibleTrack,
    chol: &nalgebra::Cholesky<f64, nalgebra::Dyn>,
) -> [[f64; 2]; 4] {
    let n = track.dof();
    let zero = vec![0.0; n];
    let mut g = vec![0.0; n];
    let mut out = [[0.0; 2]; 4];
    for (w, o) in out.iter_mut().enumerate() {
        for (dir, slot) in o.iter_mut().enumerate() {
            let mut f: WheelForces = [[WheelRailForce::default(); 2]; 2];
            if dir == 0 {
                f[w / 2][w % 2].lateral = 1.0;
            } else {
                f[w / 2][w % 2].vertical = 1.0;
            }
            track.generalized_forces(&zero, &zero, Some(&f), &mut g);
            let da = chol.solve(&DVector::from_column_slice(&g));
            let heads = track.rail_under_wheels(&zero, da.as_slice());
            let head = heads[w / 2][w % 2].velocity;
            *slot = if dir == 0 { head.lateral.abs() } else { head.vertical.abs() };
        }
    }
    out
}

/// The partitioned scheme from `st`: the vehicle by Zhai's formulas (psi = phi = 1/2 after
/// the first step) with the accelerations of the whole model's evaluation, the track by
/// Newmark's average acceleration with the wheel forces of the step's start; the lateral
/// creep forces' damping split off and taken implicitly as in `Simulation::substep`, its
/// rail side through Newmark's response (v+ = v~+ + h/2 A^-1 g F, so the slips' mutual
/// inertance has the rail part B^T A^-1 B / 2 in place of B^T M^-1 B); 0.15 s in steps of h,
/// the wheel outputs every `per_ms` steps (1 ms). (Not inlined: callgrind counts it apart.)
#[inline(never)]
fn partitioned_run(
    model: &Model,
    track: &FlexibleTrack,
    chol: &Solver,
    st: &SimState,
    h: f64,
    per_ms: usize,
) -> Result<Vec<[railwear::dynamics::WheelOutput; 4]>, String> {
    let n = st.q.len();
    let nt = n - NDOF;
    // The generalized track forces of unit wheel forces (column 2 w + d: lateral, vertical),
    // their Newmark responses A^-1 g and the heads' velocities under half of those.
    let zero = vec![0.0; nt];
    let mut g_unit = Vec::new();
    let mut response = Vec::new();
    let mut cross = [[0.0; 8]; 8];
    for col in 0..8 {
        let (w, d) = (col / 2, col % 2);
        let mut f: WheelForces = [[WheelRailForce::default(); 2]; 2];
        if d == 0 {
            f[w / 2][w % 2].lateral = 1.0;
        } else {
            f[w / 2][w % 2].vertical = 1.0;
        }
        let mut g = vec![0.0; nt];
        track.generalized_forces(&zero, &zero, Some(&f), &mut g);
        let r = chol.solve(&g);
        let heads = track.rail_under_wheels(&zero, &r);
        for row_w in 0..4 {
            let hv = heads[row_w / 2][row_w % 2].velocity;
            cross[2 * row_w][col] = 0.5 * hv.lateral;
            cross[2 * row_w + 1][col] = 0.5 * hv.vertical;
        }
        g_unit.push(g);
        response.push(r);
    }
    let (mut q, mut v) = (st.q.clone(), st.v.clone());
    let (mut s, mut time, speed) = (st.s, st.time, st.speed);
    let mut acc = vec![0.0; n];
    let mut links = Vec::new();
    let mut out =
        model.evaluate_links(time, s, speed, &q, &v, &st.wear_depth, &mut acc, Some(&mut links))?;
    model.add_links_response(links.iter().map(|l| (l, l.c * l.slip)), &mut acc);
    let mut a_v: Vec<f64> = acc[..NDOF].to_vec();
    let mut a_prev = a_v.clone();
    // The first step's track accelerations: the explicit ones (equilibrium, near zero).
    let mut a_t: Vec<f64> = acc[NDOF..].to_vec();
    let (mut qs, mut vs, mut g) = (vec![0.0; nt], vec![0.0; nt], vec![0.0; nt]);
    let mut samples = Vec::new();
    for step in 0..150 * per_ms {
        let (psi, phi) = if step == 0 { (0.0, 0.0) } else { (0.5, 0.5) };
        for i in 0..NDOF {
            q[i] += v[i] * h + (0.5 + psi) * a_v[i] * h * h - psi * a_prev[i] * h * h;
            v[i] += (1.0 + phi) * a_v[i] * h - phi * a_prev[i] * h;
        }
        // Newmark: predictors, A a~+ = F~ - K q* - C v* (F~ less the creep damping at the
        // step's start), correctors.
        for j in 0..nt {
            qs[j] = q[NDOF + j] + h * v[NDOF + j] + 0.25 * h * h * a_t[j];
            vs[j] = v[NDOF + j] + 0.5 * h * a_t[j];
        }
        track.generalized_forces(&qs, &vs, Some(&out.rail_forces), &mut g);
        for l in &links {
            let cs = l.c * l.slip;
            let (gl, gv) = (&g_unit[2 * l.wheel], &g_unit[2 * l.wheel + 1]);
            for j in 0..nt {
                g[j] -= cs * (l.tau[0] * gl[j] + l.tau[1] * gv[j]);
            }
        }
        let a_new = chol.solve(&g);
        for j in 0..nt {
            a_t[j] = a_new[j];
            q[NDOF + j] = qs[j] + 0.25 * h * h * a_t[j];
            v[NDOF + j] = vs[j] + 0.5 * h * a_t[j];
        }
        // The implicit creep update: (I + h A~ C) s+ = B^T v~+.
        if !links.is_empty() {
            let m = links.len();
            let rails = model.rails_under_wheels(s + speed * h, speed, &q[NDOF..], &v[NDOF..]);
            let mut sys = DMatrix::<f64>::identity(m, m);
            let mut rhs = DVector::<f64>::zeros(m);
            for (r, la) in links.iter().enumerate() {
                rhs[r] = model.link_slip(la, &v, &rails);
                for (c, lb) in links.iter().enumerate() {
                    let mut x = 0.0;
                    for &(da, ca) in &la.veh {
                        for &(db, cb) in &lb.veh {
                            if da == db {
                                x += ca * cb / model.mass[da];
                            }
                        }
                    }
                    for (ia, ta) in la.tau.iter().enumerate() {
                        for (ib, tb) in lb.tau.iter().enumerate() {
                            x += ta * tb * cross[2 * la.wheel + ia][2 * lb.wheel + ib];
                        }
                    }
                    sys[(r, c)] += h * x * lb.c;
                }
            }
            let slip = sys.lu().solve(&rhs).ok_or("singular slip system")?;
            for (l, s_new) in links.iter().zip(slip.iter()) {
                let f = -l.c * s_new;
                for &(d, b) in &l.veh {
                    let dv = h * f * b / model.mass[d];
                    v[d] += dv;
                    q[d] += 0.5 * h * dv;
                }
                // The rail side: generalized force -f (tau0 g_lat + tau1 g_vert).
                let (rl, rv) = (&response[2 * l.wheel], &response[2 * l.wheel + 1]);
                for j in 0..nt {
                    let da = -f * (l.tau[0] * rl[j] + l.tau[1] * rv[j]);
                    a_t[j] += da;
                    v[NDOF + j] += 0.5 * h * da;
                    q[NDOF + j] += 0.25 * h * h * da;
                }
            }
        }
        s += speed * h;
        time += h;
        out = model.evaluate_links(
            time,
            s,
            speed,
            &q,
            &v,
            &st.wear_depth,
            &mut acc,
            Some(&mut links),
        )?;
        model.add_links_response(links.iter().map(|l| (l, l.c * l.slip)), &mut acc);
        a_prev.copy_from_slice(&a_v);
        a_v.copy_from_slice(&acc[..NDOF]);
        if (step + 1) % per_ms == 0 {
            samples.push(out.wheels);
        }
    }
    Ok(samples)
}

/// The solve with A = M + h/2 C + h^2/4 K on the uniform sleeper grid, block by block: the
/// sleepers' and ballast bodies' fields transformed by the orthonormal discrete sine transform
/// (DST-I, Ŝ_ic = sqrt(2/P) sin(pi (i+1)(c+1) / P)), under which the fastenings (the same at
/// every sleeper), the sleepers' own springs and the ballast shear chain (fixed bodies beyond
/// both ends: the Dirichlet second difference) are diagonal, and the rail modes sample the
/// sleepers as +-Ŝ of their folded column: A falls apart into one block per column (the
/// rail modes folded onto it, 12 for 120 modes, and the column's 5 support fields) and the
/// modes that vanish at every sleeper (1 x 1).
struct BlockSolver {
    /// Per column: the rail DOFs on it, then the inverse of its block (row-major, size m).
    rails: Vec<Vec<usize>>,
    inverse: Vec<Vec<f64>>,
    /// The vanishing modes: DOF and 1 / A_kk.
    lone: Vec<(usize, f64)>,
    /// Ŝ row-major [sleeper][column], and each sleeper's five support DOFs.
    s_hat: Vec<f64>,
    support: Vec<[usize; 5]>,
    cols: usize,
}

impl BlockSolver {
    /// The blocks of `a` (dense, from `newmark_matrix`); also returns the largest entry of
    /// T^T A T outside the blocks relative to the largest inside (the check of the claim).
    fn new(track: &FlexibleTrack, a: &DMatrix<f64>) -> (BlockSolver, f64) {
        let lay = track.layout();
        let (ns, n) = (lay.sleepers, lay.modes);
        let p = ns + 1;
        let cols = ns;
        let scale = (2.0 / p as f64).sqrt();
        let mut s_hat = vec![0.0; ns * cols];
        for i in 0..ns {
            for c in 0..cols {
                let m = ((i + 1) * (c + 1)) % (2 * p);
                s_hat[i * cols + c] = scale * (std::f64::consts::PI * m as f64 / p as f64).sin();
            }
        }
        let support: Vec<[usize; 5]> = (0..ns)
            .map(|i| {
                [
                    lay.sleeper(i, 0),
                    lay.sleeper(i, 1),
                    lay.sleeper(i, 2),
                    lay.ballast(i, 0),
                    lay.ballast(i, 1),
                ]
            })
            .collect();
        let mut rails = vec![Vec::new(); cols];
        let mut lone = Vec::new();
        for side in 0..2 {
            for motion in 0..3 {
                for k in 0..n {
                    let r = (k + 1) % (2 * p);
                    let dof = lay.rail_mode(side, motion, k);
                    if r == 0 || r == p {
                        lone.push((dof, 1.0 / a[(dof, dof)]));
                    } else {
                        let c = if r < p { r - 1 } else { 2 * p - r - 1 };
                        rails[c].push(dof);
                    }
                }
            }
        }
        // The transform's columns: unit vectors of the rail DOFs, Ŝ_{:,c} on each support field.
        let nt = lay.dof();
        let basis = |c: usize| -> Vec<Vec<f64>> {
            let mut v: Vec<Vec<f64>> = rails[c]
                .iter()
                .map(|&d| {
                    let mut e = vec![0.0; nt];
                    e[d] = 1.0;
                    e
                })
                .collect();
            for f in 0..5 {
                let mut e = vec![0.0; nt];
                for i in 0..ns {
                    e[support[i][f]] = s_hat[i * cols + c];
                }
                v.push(e);
            }
            v
        };
        let t: Vec<Vec<Vec<f64>>> = (0..cols).map(basis).collect();
        let at =
            |x: &[f64]| -> Vec<f64> { (a * DVector::from_column_slice(x)).as_slice().to_vec() };
        let dot = |x: &[f64], y: &[f64]| x.iter().zip(y).map(|(a, b)| a * b).sum::<f64>();
        let mut inverse = Vec::new();
        let (mut inside, mut outside) = (0.0f64, 0.0f64);
        let products: Vec<Vec<Vec<f64>>> =
            t.iter().map(|tc| tc.iter().map(|e| at(e)).collect()).collect();
        for c in 0..cols {
            let m = t[c].len();
            let mut b = DMatrix::<f64>::zeros(m, m);
            for (j, ae) in products[c].iter().enumerate() {
                for (i, e) in t[c].iter().enumerate() {
                    b[(i, j)] = dot(e, ae);
                    inside = inside.max(b[(i, j)].abs());
                }
                // Coupling to the other columns' basis vectors (a sample: the neighbours and one
                // far column).
                for c2 in [c + 1, c + 2, c + cols / 2] {
                    if c2 < cols {
                        for e in &t[c2] {
                            outside = outside.max(dot(e, ae).abs());
                        }
                    }
                }
            }
            let inv = b.try_inverse().expect("block invertible");
            // Column-major (nalgebra's storage): column j of B^-1 is contiguous.
            inverse.push(inv.as_slice().to_vec());
        }
        (BlockSolver { rails, inverse, lone, s_hat, support, cols }, outside / inside)
    }

    /// x = A^-1 b: gather the support fields, transform (row by row, contiguous
    /// multiply-adds), the blocks (column by column of their inverses), transform back.
    #[inline(never)]
    fn solve(&self, b: &[f64], x: &mut [f64]) {
        let cols = self.cols;
        let ns = self.support.len();
        // hat[f * cols + c] = sum_i Ŝ_ic b_f,i.
        let mut hat = vec![0.0; 5 * cols];
        for (i, sup) in self.support.iter().enumerate() {
            let row = &self.s_hat[i * cols..(i + 1) * cols];
            for (f, &d) in sup.iter().enumerate() {
                axpy(b[d], row, &mut hat[f * cols..(f + 1) * cols]);
            }
        }
        let mut rhs = [0.0; 32];
        let mut sol = [0.0; 32];
        let mut solved = vec![0.0; 5 * cols];
        for c in 0..cols {
            let r = &self.rails[c];
            let m = r.len() + 5;
            for (j, &d) in r.iter().enumerate() {
                rhs[j] = b[d];
            }
            for f in 0..5 {
                rhs[r.len() + f] = hat[f * cols + c];
            }
            // sol = B^-1 rhs as a sum of B^-1's columns (stored row-major of the transpose).
            let inv = &self.inverse[c];
            sol[..m].fill(0.0);
            for j in 0..m {
                axpy(rhs[j], &inv[j * m..(j + 1) * m], &mut sol[..m]);
            }
            for (j, &d) in r.iter().enumerate() {
                x[d] = sol[j];
            }
            for f in 0..5 {
                solved[f * cols + c] = sol[r.len() + f];
            }
        }
        for &(d, inv) in &self.lone {
            x[d] = b[d] * inv;
        }
        // Back: x_f,i = sum_c Ŝ_ic solved_f,c (Ŝ symmetric: row i of Ŝ is its column i).
        for i in 0..ns {
            let row = &self.s_hat[i * cols..(i + 1) * cols];
            for f in 0..5 {
                x[self.support[i][f]] = dot(row, &solved[f * cols..(f + 1) * cols]);
            }
        }
    }
}

/// y += a x, compiled also for AVX2.
#[multiversion::multiversion(targets("x86_64+avx2"))]
fn axpy(a: f64, x: &[f64], y: &mut [f64]) {
    for (y, x) in y.iter_mut().zip(x) {
        *y += a * x;
    }
}

/// x . y in four lanes, compiled also for AVX2.
#[multiversion::multiversion(targets("x86_64+avx2"))]
fn dot(x: &[f64], y: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (xc, yc) = (x.chunks_exact(4), y.chunks_exact(4));
    let tail: f64 = xc.remainder().iter().zip(yc.remainder()).map(|(a, b)| a * b).sum();
    for (a, b) in xc.zip(yc) {
        for l in 0..4 {
            acc[l] += a[l] * b[l];
        }
    }
    (acc[0] + acc[2]) + (acc[1] + acc[3]) + tail
}

/// The solver of the prototype: the dense Cholesky factor or the blocks.
enum Solver {
    Dense(nalgebra::Cholesky<f64, nalgebra::Dyn>),
    Blocks(BlockSolver),
}

impl Solver {
    fn solve(&self, b: &[f64]) -> Vec<f64> {
        match self {
            Solver::Dense(c) => c.solve(&DVector::from_column_slice(b)).as_slice().to_vec(),
            Solver::Blocks(s) => {
                let mut x = vec![0.0; b.len()];
                s.solve(b, &mut x);
                x
            }
        }
    }
}
