//! `cargo bench -p kingpin-steer`: a rack sweep of 1001 positions with every output (target:
//! at most 5 ms), on the passenger-car example's corner (reference case S1 with a tie rod).

use kingpin_steer::kinematics::{lotus_s1_corner, Solver};

fn main() {
    divan::main();
}

#[divan::bench(sample_count = 20)]
fn rack_sweep_1001(b: divan::Bencher) {
    let inputs: Vec<(f64, f64)> = (0..1001).map(|i| (0.0, -0.035 + 0.07 * i as f64 / 1000.0)).collect();
    b.bench_local(|| {
        let mut s = Solver::new(divan::black_box(lotus_s1_corner())).expect("corner");
        s.sweep(&inputs).expect("sweep")
    });
}
