//! A fixed workload for profilers (`valgrind --tool=callgrind`, `perf`): the benchmark's points
//! (MF 6.1 sample, full combined slip) once through one kernel on one thread (AVX2 by default:
//! valgrind cannot run AVX-512).
//! `cargo build --release --example profile_batch -p kingpin-mf`, then run the binary with the
//! number of points (default 10 000), the kernel (`avx512`, `avx2` or `baseline`) and,
//! optionally, `window`: the points in chunks of 1024 into one reused output buffer, so that
//! the outputs stay in cache (the difference to a run without it is the cost of writing 240
//! bytes a point to memory). One untimed pass runs first, so that page faults are not timed.

use kingpin_mf::MfOptions;
use kingpin_tire::TireOutput;

#[path = "../benches/common/mod.rs"]
mod common;

fn main() {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(10_000);
    let kernel = args.next().unwrap_or_else(|| "avx2".into());
    let window = args.next().is_some_and(|a| a == "window");
    let (mf, pts) = (common::tyre(), common::points(n));
    let mut out = vec![TireOutput::default(); if window { n.min(1024) } else { n }];
    let o = MfOptions::default();
    // one untimed pass first: the output's pages are touched, as in the benchmark's loop
    let mut ok = matches!(mf.evaluate_batch_on(&kernel, &pts[..out.len()], &o, &mut out), Some(Ok(())));
    let t0 = std::time::Instant::now();
    let mut sum = 0.0;
    for chunk in pts.chunks(out.len().max(1)) {
        let out = &mut out[..chunk.len()];
        ok &= matches!(mf.evaluate_batch_on(&kernel, chunk, &o, out), Some(Ok(())));
        if window {
            sum += out.iter().map(|o| o.fy + o.mz).sum::<f64>();
        }
    }
    let dt = t0.elapsed();
    if !window {
        sum = out.iter().map(|o| o.fy + o.mz).sum();
    }
    println!(
        "{kernel} ran: {ok}; {:.1} ns per point; checksum {sum:e}",
        dt.as_secs_f64() * 1e9 / n as f64
    );
}
