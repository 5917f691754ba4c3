//! Track irregularities through the dynamics' hook (`Model::rails_under_wheels`): a file's
//! samples reach the rails exactly, and a vertical sine gives the wheel load fluctuation of the
//! unsprung mass on the contact and track springs (reduced cases: cone-on-crown geometry,
//! tangent track).

use super::standins::ConeOnCrown;
use super::*;
use crate::track::irregularity::source::{IrregularitySettings, TrackIrregularity};
use crate::track::route::Route;
use crate::track::RigidTrack;
use std::sync::Arc;

fn params(speed_kmh: f64) -> Params {
    let mut p = Params::paper_default().unwrap();
    p.route = Route::short(800.0, 0.100);
    p.solver.speed = speed_kmh / 3.6;
    p
}

/// An irregularity from a file written to a temporary directory.
fn from_file(name: &str, text: &str) -> Arc<TrackIrregularity> {
    let dir = std::env::temp_dir().join(format!("rw-irr-dyn-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("irr.csv");
    std::fs::write(&path, text).unwrap();
    let s = IrregularitySettings { file: path.display().to_string(), ..Default::default() };
    let t = TrackIrregularity::build(&s, None, 0.0, 100.0).unwrap().unwrap();
    std::fs::remove_dir_all(&dir).ok();
    Arc::new(t)
}

/// On the rigid track the rails under each wheelset are the file's offsets, bit for bit at its
/// samples, and move at speed times the file's slope.
#[test]
fn rails_follow_a_file_exactly_at_its_samples() {
    let p = params(100.0);
    let samples: [[f64; 5]; 4] = [
        [10.0, 0.001, -0.002, 0.0005, 0.003],
        [10.5, -0.0015, 0.0025, 0.002, -0.001],
        [12.75, 0.0, 0.001, -0.003, 0.0],
        [20.0, 0.002, 0.0, 0.0, 0.002],
    ];
    let text: String = samples
        .iter()
        .map(|r| r.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>().join(","))
        .collect::<Vec<_>>()
        .join("\n");
    let mut m = Model::new(p.clone(), Box::new(RigidTrack::new(p.vehicle.half_wheelbase)), {
        Arc::new(ConeOnCrown::from_params(&p))
    })
    .unwrap();
    m.irregularity = Some(from_file("exact", &text));
    let speed = p.solver.speed;
    for i in 0..2 {
        let off = p.vehicle.wheelset_offset(i);
        for (k, r) in samples.iter().enumerate() {
            // Bogie positions that put wheelset i exactly on the sample (1.25 m is exact).
            let s = r[0] - off;
            assert_eq!(s + off, r[0]);
            let rails = m.rails_under_wheels(s, speed, &[], &[]);
            let w = &rails[i];
            assert_eq!([w[0].offset.lateral, w[0].offset.vertical], [r[1], r[2]], "{i} {k}");
            assert_eq!([w[1].offset.lateral, w[1].offset.vertical], [r[3], r[4]], "{i} {k}");
            if k + 1 < samples.len() {
                let n = &samples[k + 1];
                let ds = n[0] - r[0];
                let want = speed * (n[2] - r[2]) / ds;
                assert!((w[0].velocity.vertical - want).abs() < 1e-12 * want.abs().max(1.0));
            }
        }
    }
}

/// A vertical sine of both rails, z0 sin(2 pi s / lambda) with z0 = 0.3 mm and lambda = 2 m,
/// at 100 km/h (13.9 Hz) on the flexible track (40 modes). The wheel load swings about its
/// static value by the P2-type amplitude of the unsprung mass m (half a wheelset) on the
/// contact's linearised Hertz stiffness k_H = 3/2 C_H^(2/3) P^(1/3) in series with the track's
/// static stiffness k_t = P / (static rail deflection): dP = m omega^2 z0 / |1 - omega^2 m / k|.
/// The track's moving mass and damping are left out of the hand calculation, so only the order
/// of magnitude is checked: the simulated amplitude within a factor 2 of it.
#[test]
fn a_vertical_sine_gives_the_p2_type_load_fluctuation() {
    use crate::track::{FlexibleTrack, TrackParams};
    let mut p = params(100.0);
    p.route.tangent_in = 200.0;
    let (z0, lambda) = (3e-4, 2.0);
    let text: String = (0..=2000)
        .map(|k| {
            let s = k as f64 * 0.05;
            let z = z0 * (2.0 * std::f64::consts::PI * s / lambda).sin();
            format!("{s},0,{z},0,{z}\n")
        })
        .collect();
    let irr = from_file("p2", &text);
    let tp = TrackParams { mode_count: 40, ..TrackParams::default() };
    let track = FlexibleTrack::centred(tp, p.vehicle.half_wheelbase).unwrap();
    let g = Arc::new(ConeOnCrown::from_params(&p));
    let mut sim = Simulation::with_irregularity(
        p.clone(),
        Box::new(track),
        g,
        &ExternalInputs::default(),
        Some(irr),
    )
    .unwrap();
    let static_load = p.static_wheel_load();
    // The track's static stiffness under one wheel: the static load over the start deflection
    // of the same track without the irregularity.
    let deflection = {
        let tp = TrackParams { mode_count: 40, ..TrackParams::default() };
        let track = FlexibleTrack::centred(tp, p.vehicle.half_wheelbase).unwrap();
        let s = Simulation::new(p.clone(), Box::new(track), Arc::new(ConeOnCrown::from_params(&p)))
            .unwrap();
        s.outputs().wheels[0].rail_vertical
    };
    let k_t = static_load / deflection;
    let k_h = 1.5 * p.contact.hertz_coefficient.powf(2.0 / 3.0) * static_load.powf(1.0 / 3.0);
    let k = k_h * k_t / (k_h + k_t);
    let m = 0.5 * p.vehicle.wheelset_mass;
    let omega = 2.0 * std::f64::consts::PI * p.solver.speed / lambda;
    let hand = m * omega * omega * z0 / (1.0 - omega * omega * m / k).abs();
    // Let the start transient pass (0.3 s), then the load's swing over 0.3 s (4 periods).
    for _ in 0..30 {
        sim.step(0.01).unwrap();
    }
    let (mut lo, mut hi) = (f64::MAX, f64::MIN);
    for _ in 0..300 {
        sim.step(0.001).unwrap();
        let q = sim.outputs().wheels[0].vertical_load;
        lo = lo.min(q);
        hi = hi.max(q);
    }
    let amplitude = 0.5 * (hi - lo);
    println!(
        "P2-type: simulated {amplitude:.0} N, hand {hand:.0} N (k_H {k_h:.3e}, k_t {k_t:.3e} N/m, m {m} kg, {:.1} Hz)",
        omega / (2.0 * std::f64::consts::PI)
    );
    let r = amplitude / hand;
    assert!((0.5..2.0).contains(&r), "simulated {amplitude} N vs hand {hand} N");
}
