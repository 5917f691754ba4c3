//! Contact solver timings: normal + steady tangential solves on 21 x 21, 41 x 41 and 61 x 61
//! grids (the paper's case: R460 wheel on an R300 crown, 70 kN, f = 0.3), cold and warm
//! started, with iteration counts, and one influence product by FFT versus the dense sum.
//! Run: `cargo bench --bench contact`. The machine may be shared: each figure is the minimum
//! wall time over repetitions (the least disturbed run), the median in brackets.

use railwear::contact::fft::{Convolver, Spectrum2};
use railwear::contact::influence::Kernels;
use railwear::contact::*;
use std::time::Instant;

/// Run `f` `reps` times; (minimum, median) wall time in ms and the last result.
fn time<T>(reps: usize, mut f: impl FnMut() -> T) -> (f64, f64, T) {
    let mut times = Vec::with_capacity(reps);
    let mut last = None;
    for _ in 0..reps {
        let t0 = Instant::now();
        last = Some(f());
        times.push(t0.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(|a, b| a.total_cmp(b));
    (times[0], times[reps / 2], last.expect("reps >= 1"))
}

/// One two-component influence product u = K p over the whole grid: FFT versus the dense
/// direct sum (the solver refreshes the exact slip by FFT once per sweep).
fn fft_versus_direct(grid: Grid, m: &Material, reps: usize) -> (f64, f64) {
    let k = Kernels::new(grid.nx, grid.ny, grid.dx, grid.dy, 0.0, m);
    let mut conv = Convolver::new(grid.nx, grid.ny);
    let spec = [conv.spectrum(&k.a11), conv.spectrum(&k.a12), conv.spectrum(&k.a22)];
    let spec = Spectrum2::new([&spec[0], &spec[1], &spec[2]]);
    let n = grid.len();
    let p1: Vec<f64> = (0..n).map(|e| (e % 7) as f64).collect();
    let p2: Vec<f64> = (0..n).map(|e| (e % 5) as f64).collect();
    let (mut u1, mut u2) = (vec![0.0; n], vec![0.0; n]);
    let (t_fft, _, _) = time(reps, || conv.convolve2(&spec, &p1, &p2, &mut u1, &mut u2));
    let (nx, ny) = (grid.nx as isize, grid.ny as isize);
    let (t_direct, _, _) = time(reps, || {
        for j in 0..ny {
            for i in 0..nx {
                let (mut a, mut b) = (0.0, 0.0);
                for jj in 0..ny {
                    let base = k.index(i, j - jj);
                    for ii in 0..nx {
                        let kk = base - ii as usize;
                        let e = (jj * nx + ii) as usize;
                        a += k.a11[kk] * p1[e] + k.a12[kk] * p2[e];
                        b += k.a12[kk] * p1[e] + k.a22[kk] * p2[e];
                    }
                }
                u1[(j * nx + i) as usize] = a;
                u2[(j * nx + i) as usize] = b;
            }
        }
        std::hint::black_box((&u1, &u2));
    });
    (t_fft, t_direct)
}

fn main() {
    let m = Material { shear_modulus: 8.0769e10, poisson: 0.3 };
    let (a1, b1, load) = (1.0 / 0.92, 1.0 / 0.6, 70e3);
    let hz = Hertz::solve(a1, b1, load, m.combined_modulus()).expect("hertz");
    let fr = Friction { static_coefficient: 0.3, kinetic: 0.3 };
    let roll = Rolling { speed: 30.0, mode: RollingMode::Steady };
    let nopt = NormalOptions::default();
    // CONTACT_BENCH_SPIN_SLIP=ElementCentre (or HalfStep) times the spin term at another point
    // of the step (the cost of the discretisation choice; default: the model's).
    let spin_slip = match std::env::var("CONTACT_BENCH_SPIN_SLIP").as_deref() {
        Ok("ElementCentre") => SpinSlipPoint::ElementCentre,
        Ok("HalfStep") => SpinSlipPoint::HalfStep,
        Ok("ThreePoint") => SpinSlipPoint::ThreePoint,
        Ok("ThreePointCutEdges") => SpinSlipPoint::ThreePointCutEdges,
        Ok("SixthStep") | Err(_) => SpinSlipPoint::SixthStep,
        Ok(other) => panic!(
            "CONTACT_BENCH_SPIN_SLIP={other}: ElementCentre, SixthStep, HalfStep, ThreePoint, \
             ThreePointCutEdges"
        ),
    };
    let newton = TangentialOptions { spin_slip, ..Default::default() };
    println!("spin term of the rigid slip at {spin_slip:?}");
    let gs = TangentialOptions { method: TangentialMethod::LineGaussSeidel, ..newton };
    println!("time per solve in ms: minimum over repetitions [median]; warm = previous sample's");
    println!(
        "solutions as start, load and creepages changed by 1 %; tangential tolerance {:e}",
        newton.tolerance
    );
    println!("tangential columns: (iterations / FFT products); Newton = active-set Newton-GMRES (default),");
    println!("GS = line Gauss-Seidel; N+T = normal + tangential warm (one contact sample)");
    println!("grid     | normal cold (CG it)  | normal warm (CG it)  | Newton cold               | Newton warm tang.         | Newton N+T warm                  | GS cold                   | GS N+T warm                      | xi, eta, phi");
    // Grids: n x n elements over 1.1 times the Hertz ellipse, and "21c", the coupled run's grid
    // (21 x 21 elements of 0.8 mm, `coupling::ContactLoopParams`, the patch about 15 x 12
    // elements of it). CONTACT_BENCH_GRIDS="21,21c" (comma-separated) restricts them;
    // CONTACT_BENCH_REPEAT multiplies the repetitions (profiling).
    let grids: Vec<String> = std::env::var("CONTACT_BENCH_GRIDS")
        .ok()
        .map(|v| v.split(',').map(|t| t.trim().to_string()).collect())
        .unwrap_or_else(|| ["21", "21c", "41", "61"].map(String::from).to_vec());
    let repeat: usize =
        std::env::var("CONTACT_BENCH_REPEAT").ok().and_then(|v| v.parse().ok()).unwrap_or(1);
    for label in grids {
        let coupled = label.ends_with('c');
        let Ok(n) = label.trim_end_matches('c').parse::<usize>() else {
            eprintln!("CONTACT_BENCH_GRIDS: {label:?} is not a grid side (21, 21c, 41, 61)");
            continue;
        };
        let grid = if coupled {
            Grid { nx: n, ny: n, dx: 0.8e-3, dy: 0.8e-3 }
        } else {
            Grid { nx: n, ny: n, dx: 2.2 * hz.a / n as f64, dy: 2.2 * hz.b / n as f64 }
        };
        let n = label.as_str();
        let reps = match grid.nx {
            0..=21 => 40,
            22..=41 => 8,
            _ => 3,
        } * repeat;
        let (tf, td) = fft_versus_direct(grid, &m, reps);
        println!(
            "{n:>3} x {} | one 2-component influence product over the whole grid: FFT {tf:.3} ms, dense direct {td:.3} ms",
            grid.ny
        );
        let mut s = ContactSolver::new(grid, m).expect("solver");
        let h = grid.quadratic_gap(a1, b1);
        for &(xi, eta, phi) in &[(1e-3, 0.0, 0.0), (1e-3, -5e-4, 0.3), (3e-3, 1e-3, 1.0)] {
            let c = Creepage { longitudinal: xi, lateral: eta, spin: phi };
            let c2 = Creepage { longitudinal: xi * 1.01, lateral: eta * 1.01, spin: phi * 1.01 };
            let (n_min, n_med, normal) =
                time(reps, || s.solve_normal(&h, None, load, None, &nopt).expect("normal"));
            let (nw_min, nw_med, n2) = time(reps, || {
                s.solve_normal(&h, None, load * 1.01, Some(&normal), &nopt).expect("normal")
            });
            let mut cols = Vec::new();
            // CONTACT_BENCH_NEWTON_ONLY=1 times the default solver only (profiling).
            let methods = if std::env::var_os("CONTACT_BENCH_NEWTON_ONLY").is_some() {
                vec![&newton, &newton]
            } else {
                vec![&newton, &gs]
            };
            for opts in methods {
                let (t_min, t_med, tang) = time(reps, || {
                    s.solve_tangential(&normal, &c, &fr, &roll, None, opts).expect("tangential")
                });
                cols.push(format!(
                    "{t_min:7.3} [{t_med:7.3}] ({:2}/{:3})",
                    tang.sweeps, tang.products
                ));
                let (tw_min, tw_med, tw) = time(reps, || {
                    s.solve_tangential(&n2, &c2, &fr, &roll, Some(&tang), opts).expect("tangential")
                });
                cols.push(format!(
                    "{tw_min:7.3} [{tw_med:7.3}] ({:2}/{:3})",
                    tw.sweeps, tw.products
                ));
                let (w_min, w_med, warm) = time(reps, || {
                    let n2 = s
                        .solve_normal(&h, None, load * 1.01, Some(&normal), &nopt)
                        .expect("normal");
                    let t2 = s
                        .solve_tangential(&n2, &c2, &fr, &roll, Some(&tang), opts)
                        .expect("tangential");
                    (n2.iterations, t2.sweeps, t2.products)
                });
                cols.push(format!(
                    "{w_min:7.3} [{w_med:7.3}] ({:2}/{:3}) CG {:2}",
                    warm.1, warm.2, warm.0
                ));
            }
            println!(
                "{n:>3} x {} | {n_min:6.3} [{n_med:6.3}] ({:2}) | {nw_min:6.3} [{nw_med:6.3}] ({:2}) | {} | {} | {} | {} | {} | {xi:e}, {eta:e}, {phi}",
                grid.ny,
                normal.iterations,
                n2.iterations,
                cols[0],
                cols[1],
                cols[2],
                cols[3],
                cols[5]
            );
        }
    }
}
