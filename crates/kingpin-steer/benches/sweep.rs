//! `cargo bench -p kingpin-steer`: a rack sweep of 1001 positions with every output (target:
//! at most 5 ms), on the passenger-car example's corner (reference case S1 with a tie rod).

use kingpin_steer::geometry::{Axes, Vec3};
use kingpin_steer::kinematics::{Corner, Solver};

fn main() {
    divan::main();
}

fn corner() -> Corner {
    let mm = |x: f64, y: f64, z: f64| {
        let p = Axes::Lotus.to_iso(Vec3::new(x, y, z) * 1e-3);
        [p.x, p.y, p.z]
    };
    Corner {
        lower_front: mm(-105.88, 240.00, 65.40),
        lower_rear: mm(116.32, 240.00, 25.57),
        lower_ball: mm(-12.46, 562.18, -60.00),
        upper_front: mm(-184.08, 240.00, 206.34),
        upper_rear: mm(167.42, 240.00, 135.02),
        upper_ball: mm(28.28, 538.13, 80.00),
        tie_inner: mm(120.0, 250.0, -20.0),
        tie_outer: mm(125.0, 545.0, -35.0),
        wheel_centre: mm(0.0, 650.0, 0.0),
        spindle: mm(0.0, 600.0, 0.0),
        loaded_radius: 0.2794,
        rack_axis: [0.0, 1.0, 0.0],
    }
}

#[divan::bench(sample_count = 20)]
fn rack_sweep_1001(b: divan::Bencher) {
    let inputs: Vec<(f64, f64)> = (0..1001).map(|i| (0.0, -0.035 + 0.07 * i as f64 / 1000.0)).collect();
    b.bench_local(|| {
        let mut s = Solver::new(divan::black_box(corner())).expect("corner");
        s.sweep(&inputs).expect("sweep")
    });
}
