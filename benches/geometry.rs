//! Geometry benchmark: time of one direct contact search and of one table look-up per wheelset
//! position (S1002 on 60E1 1:40, 1435 mm). Run: `cargo bench --bench geometry`.
//! `RAILWEAR_GEOMETRY_DUMP=path cargo bench --bench geometry` writes the search results of a pose
//! sweep instead (see `dump`), to compare two builds number by number.

use railwear::geometry::{
    ContactGeometry, ContactTable, TableWithSearch, TrackPlacement, WheelsetGeometryModel,
    WheelsetPose,
};
use railwear::profile::standard::{rail_60e1, s1002};
use std::hint::black_box;
use std::time::Instant;

fn main() {
    let model =
        WheelsetGeometryModel::new(s1002(), rail_60e1(), TrackPlacement::default()).expect("model");
    if let Ok(path) = std::env::var("RAILWEAR_GEOMETRY_DUMP") {
        dump(&model, &path);
        return;
    }
    let poses: Vec<WheelsetPose> = (0..200)
        .map(|i| WheelsetPose {
            lateral: -9e-3 + 18e-3 * (i as f64 + 0.37) / 200.0,
            yaw: 1e-3 * ((i % 7) as f64 - 3.0),
            ..Default::default()
        })
        .collect();

    let t = Instant::now();
    let mut n = 0;
    while t.elapsed().as_secs_f64() < 2.0 {
        for p in &poses {
            black_box(model.evaluate(black_box(p)));
            n += 1;
        }
    }
    let direct = t.elapsed().as_secs_f64() / n as f64;
    println!("direct search: {:.1} us per wheelset position ({n} searches)", direct * 1e6);

    let t = Instant::now();
    let table = ContactTable::build(&model, (-10e-3, 10e-3), 401, &[-4e-3, -2e-3, 0.0, 2e-3, 4e-3])
        .expect("table");
    println!("table build (401 y x 5 yaw = 2005 searches): {:.2} s", t.elapsed().as_secs_f64());

    let t = Instant::now();
    let mut n = 0u64;
    while t.elapsed().as_secs_f64() < 1.0 {
        for p in &poses {
            black_box(table.evaluate(black_box(p)));
            n += 1;
        }
    }
    let lookup = t.elapsed().as_secs_f64() / n as f64;
    println!("table look-up: {:.3} us per wheelset position ({n} look-ups)", lookup * 1e6);

    let grid_pose = WheelsetPose { lateral: 2e-3, yaw: 2e-3, ..Default::default() };
    let t = Instant::now();
    let mut n = 0;
    while t.elapsed().as_secs_f64() < 1.0 {
        black_box(model.gap_grid(&grid_pose, 1, 0, 21, 21, 0.8e-3, 0.8e-3, None).expect("grid"));
        n += 1;
    }
    println!(
        "gap grid 21 x 21 (search included): {:.1} us",
        t.elapsed().as_secs_f64() / n as f64 * 1e6
    );

    let sol = model.solve_pose(&grid_pose).expect("solve");
    let t = Instant::now();
    let mut n = 0;
    while t.elapsed().as_secs_f64() < 1.0 {
        black_box(
            model
                .gap_grid_of(black_box(&sol), 1, 0, &railwear::geometry::GridSpec::default(), None)
                .expect("grid"),
        );
        n += 1;
    }
    println!(
        "gap grid 21 x 21 of a solved pose: {:.1} us",
        t.elapsed().as_secs_f64() / n as f64 * 1e6
    );

    // The table with search near the flank (hard two-point contact): poses over -6.4 to -6.1 mm
    // with yaw, at a roll 0.02 mrad below the touching one.
    let flank: Vec<(WheelsetPose, f64)> = (0..50)
        .map(|i| {
            let p = WheelsetPose {
                lateral: -6.4e-3 + 0.3e-3 * (i as f64 + 0.37) / 50.0,
                yaw: 1e-3 * ((i % 5) as f64),
                ..Default::default()
            };
            (p, table.evaluate(&p).roll - 2e-5)
        })
        .collect();
    let both = TableWithSearch::new(std::sync::Arc::new(table), std::sync::Arc::new(model.clone()));
    let searched = flank.iter().filter(|(p, _)| both.searches(p)).count();
    for (name, whole) in
        [("whole profiles", true), ("windows around the table's flank contacts", false)]
    {
        let t = Instant::now();
        let mut n = 0u64;
        while t.elapsed().as_secs_f64() < 1.0 {
            for (p, roll) in &flank {
                if whole {
                    black_box(model.search_at_roll(black_box(p), *roll).ok());
                } else {
                    black_box(both.evaluate_at_roll(black_box(p), *roll));
                }
                n += 1;
            }
        }
        println!("search at roll near the flank, {name}: {:.1} us per wheelset position ({searched} of {} poses searched)", t.elapsed().as_secs_f64() / n as f64 * 1e6, flank.len());
    }
}

/// Write the direct search's results (roll, height, every contact's fields) and gap grids for a
/// sweep of poses to `path`, one line per pose (shortest round-trip decimals), so that two builds
/// can be compared number by number (RAILWEAR_GEOMETRY_DUMP=path cargo bench --bench geometry).
fn dump(model: &WheelsetGeometryModel, path: &str) {
    use std::fmt::Write as _;
    let mut out = String::new();
    let offsets = [
        railwear::geometry::RailOffset::default(),
        railwear::geometry::RailOffset { lateral: 0.7e-3, vertical: 0.4e-3, roll: 2e-3 },
    ];
    for (k, off) in offsets.iter().enumerate() {
        for &yaw in &[-6e-3, 0.0, 3e-3] {
            for i in 0..=220 {
                let pose = WheelsetPose {
                    lateral: -11e-3 + 0.1e-3 * i as f64,
                    yaw,
                    rails: [*off, railwear::geometry::RailOffset::default()],
                };
                let _ = write!(out, "{k} {:?} {:?}", pose.lateral, yaw);
                match model.solve_pose(&pose) {
                    Ok(sol) => {
                        let g = &sol.geometry;
                        let _ = write!(out, " {:?} {:?}", g.roll, g.height);
                        for (side, w) in g.wheels.iter().enumerate() {
                            for (index, c) in w.valid().iter().enumerate() {
                                let _ = write!(
                                    out,
                                    " {:?} {:?} {:?} {:?} {:?} {:?} {:?}",
                                    c.wheel_y,
                                    c.rail_y,
                                    c.contact_angle,
                                    c.rolling_radius,
                                    c.curvature_a,
                                    c.curvature_b,
                                    c.separation
                                );
                                if i % 10 == 0 {
                                    match model.gap_grid_of(
                                        &sol,
                                        side,
                                        index,
                                        &railwear::geometry::GridSpec::default(),
                                        None,
                                    ) {
                                        Ok(grid) => grid.h.iter().for_each(|h| {
                                            let _ = write!(out, " {h:?}");
                                        }),
                                        Err(e) => {
                                            let _ = write!(
                                                out,
                                                " grid-error:{}",
                                                e.to_string().replace(' ', "_")
                                            );
                                        }
                                    }
                                }
                            }
                        }
                    }
                    Err(e) => {
                        let _ = write!(out, " error:{}", e.replace(' ', "_"));
                    }
                }
                out.push('\n');
            }
        }
    }
    std::fs::write(path, out).expect("write the dump");
    println!("wrote {path}");
}
