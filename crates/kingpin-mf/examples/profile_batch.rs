//! A fixed workload for profilers (`valgrind --tool=callgrind`, `perf`): the benchmark's points
//! (MF 6.1 sample, full combined slip) once through the eight-lane kernel on one thread.
//! `cargo build --release --example profile_batch -p kingpin-mf`, then run the binary with the
//! number of points (default 10 000) and the kernel (`avx2` or `baseline`).

use kingpin_mf::{MagicFormula, MfOptions};
use kingpin_tire::{OperatingPoint, TireOutput};

fn main() {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(10_000);
    let kernel = args.next().unwrap_or_else(|| "avx2".into());
    let mf = MagicFormula::from_tir_str(include_str!("../../../tests/fixtures/tir/simscape__MagicFormula61_Paramerters.tir"))
        .expect("the shipped fixture loads");
    let pts: Vec<_> = (0..n)
        .map(|i| {
            let t = i as f64 / n as f64;
            OperatingPoint {
                fz: 2000.0 + 8000.0 * t,
                kappa: -0.2 + 0.4 * ((i * 7) % 101) as f64 / 100.0,
                alpha: -0.2 + 0.4 * ((i * 13) % 97) as f64 / 96.0,
                gamma: 0.02,
                phit: 0.0,
                vx: 16.6,
                p: 0.0,
            }
        })
        .collect();
    let mut out = vec![TireOutput::default(); n];
    let t0 = std::time::Instant::now();
    let ok = mf.evaluate_batch_on(&kernel, &pts, &MfOptions::default(), &mut out);
    let dt = t0.elapsed();
    let sum: f64 = out.iter().map(|o| o.fy + o.mz).sum();
    println!(
        "{kernel} ran: {ok}; {:.1} ns per point; checksum {sum:e}",
        dt.as_secs_f64() * 1e9 / n as f64
    );
}
