//! `cargo bench -p kingpin-physics`: the brush tyre's speed. Issue 8's targets: one steady-state
//! point with 100 or more tread elements in at most 2 us; a protocol of 100k points in at most
//! 1 s on 2 cores. Measured here: 0.66 us pure side slip and 1.56 us combined slip with the
//! carcass twist, 0.82 us with a rigid carcass; 100k points 0.09 s.

use kingpin_physics::brush::BrushTire;
use kingpin_tire::{OperatingPoint, TireModel};
use rayon::prelude::*;

fn main() {
    divan::main();
}

fn truck() -> BrushTire {
    BrushTire::from_toml(include_str!("../../../examples/truck_315_80R22.5.toml"), "truck").expect("params")
}

fn point(i: usize) -> OperatingPoint {
    // a cornering sweep's points: -12..12 deg, three loads, some slip ratio
    let k = i % 400;
    OperatingPoint {
        fz: [26.7e3, 40e3, 53.4e3][i % 3],
        kappa: 0.02 * ((i / 400) % 3) as f64 - 0.02,
        alpha: (-12.0 + 24.0 * k as f64 / 399.0f64).to_radians(),
        gamma: 0.0,
        phit: 0.0,
        vx: 50.0 / 3.6,
        p: 848.1e3,
    }
}

/// One point at 4 deg (partly sliding, carcass twist iterated), 100 elements.
#[divan::bench]
fn one_point_100_elements(b: divan::Bencher) {
    let t = truck();
    let op = OperatingPoint {
        alpha: 4f64.to_radians(),
        ..point(0)
    };
    b.bench(|| t.evaluate(divan::black_box(&op)).map(|o| o.fy).unwrap_or(f64::NAN));
}

/// The same with a rigid carcass (no twist iteration).
#[divan::bench]
fn one_point_rigid_carcass(b: divan::Bencher) {
    let mut t = truck();
    t.p.carcass_torsional_stiffness_nm_per_rad = None;
    let op = OperatingPoint {
        alpha: 4f64.to_radians(),
        ..point(0)
    };
    b.bench(|| t.evaluate(divan::black_box(&op)).map(|o| o.fy).unwrap_or(f64::NAN));
}

/// 100k points of a protocol, in parallel.
#[divan::bench(sample_count = 5)]
fn protocol_100k_points() -> f64 {
    let t = truck();
    (0..100_000usize)
        .into_par_iter()
        .map(|i| t.evaluate(&point(i)).map(|o| o.fy).unwrap_or(0.0))
        .sum()
}

/// One point of pure side slip at 4 deg (the cornering tests' case), carcass twist iterated.
#[divan::bench]
fn one_point_pure_side_slip(b: divan::Bencher) {
    let t = truck();
    let op = OperatingPoint {
        alpha: 4f64.to_radians(),
        kappa: 0.0,
        ..point(0)
    };
    b.bench(|| t.evaluate(divan::black_box(&op)).map(|o| o.fy).unwrap_or(f64::NAN));
}
