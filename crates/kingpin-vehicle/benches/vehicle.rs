//! `cargo bench -p kingpin-vehicle`: issue 34's targets: a 31 x 31 yaw-moment diagram with four
//! MF tyres and load transfer in at most 50 ms; a g-g-V of 40 speeds x 72 directions in at most
//! 1 s; a 1 km lap at 1 m steps in at most 100 ms. Figures in BENCHMARKS.md.

use kingpin_steer::transfer::Chassis;
use kingpin_vehicle::car::{Aero, Friction, PointMass, Powertrain};
use kingpin_vehicle::envelope::gg_v;
use kingpin_vehicle::track::{Segment, Track};
use kingpin_vehicle::ymd::{ymd, FourWheel};
use kingpin_vehicle::{lap, Start};

fn main() {
    divan::main();
}

fn chassis() -> Chassis {
    Chassis {
        mass: 280.0,
        front_fraction: 0.47,
        wheelbase: 1.55,
        track_front: 1.2,
        track_rear: 1.15,
        cg_height: 0.3,
        roll_centre_front: 0.03,
        roll_centre_rear: 0.05,
        roll_stiffness_front: 3e4,
        roll_stiffness_rear: 3e4,
        unsprung_front: 0.0,
        unsprung_rear: 0.0,
        unsprung_height: 0.0,
        unsprung_height_rear: None,
        sprung_front_fraction: None,
    }
}

fn car() -> PointMass {
    PointMass {
        mass: 280.0,
        friction_x: Friction {
            mu0: 1.5,
            dmu_dfz: -2e-4,
            fz0: 700.0,
            scale: 1.0,
        },
        friction_y: Friction {
            mu0: 1.6,
            dmu_dfz: -2e-4,
            fz0: 700.0,
            scale: 1.0,
        },
        tyres: 4.0,
        ellipse_exponent: 2.0,
        aero: Aero {
            rho: 1.2,
            cl_a: 3.0,
            cd_a: 1.3,
        },
        powertrain: Powertrain::Power {
            power_w: 60e3,
            efficiency: 0.9,
        },
        brake_force: 6000.0,
        rolling_resistance: 0.015,
        rotating_mass_factor: 1.05,
    }
}

/// The 31 x 31 diagram of the FSAE car on the MF 6.1 truth, front and rear.
#[divan::bench]
fn ymd_31_by_31_mf_tyres(b: divan::Bencher) {
    let tir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/ttc/truth_fsae_10in.tir");
    let mf = kingpin_mf::MagicFormula::from_file(tir).expect("tir");
    let c = chassis();
    let w = FourWheel {
        chassis: &c,
        front: &mf,
        rear: &mf,
        toe: (0.0, 0.0),
        camber: (0.0, 0.0),
    };
    b.bench(|| ymd(&w, 60.0 / 3.6, 12f64.to_radians(), 12f64.to_radians(), 31).trim_ay_max);
}

/// 40 speeds x 72 lateral accelerations.
#[divan::bench]
fn gg_v_40_by_72() -> usize {
    let speeds: Vec<f64> = (1..=40).map(|i| i as f64 * 1.0).collect();
    gg_v(&car(), divan::black_box(&speeds), 72).len()
}

/// A 1 km flying lap at 1 m steps.
#[divan::bench]
fn lap_1_km_at_1_m() -> f64 {
    use std::f64::consts::PI;
    let t = Track::from_segments(
        "1 km",
        &[
            Segment::Straight { length: 250.0 },
            Segment::Arc { radius: 30.0, angle: PI },
            Segment::Straight { length: 250.0 },
            Segment::Arc { radius: 50.0, angle: PI },
            Segment::Straight { length: 500.0 - 80.0 * PI },
        ],
        1.0,
        true,
    )
    .expect("track");
    lap(&car(), divan::black_box(&t), Start::Flying).expect("lap").time
}
