//! A fixed workload for profilers (`valgrind --tool=callgrind`, `perf`): the benchmark's points
//! (MF 6.1 sample, full combined slip) once through one kernel on one thread (AVX2 by default:
//! valgrind cannot run AVX-512).
//! `cargo build --release --example profile_batch -p kingpin-mf`, then run the binary with the
//! number of points (default 10 000) and the kernel (`avx512`, `avx2` or `baseline`).

use kingpin_mf::MfOptions;
use kingpin_tire::TireOutput;

#[path = "../benches/common/mod.rs"]
mod common;

fn main() {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(10_000);
    let kernel = args.next().unwrap_or_else(|| "avx2".into());
    let (mf, pts) = (common::tyre(), common::points(n));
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
