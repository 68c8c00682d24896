//! `cargo bench -p kingpin-mf`: nanoseconds per point, full combined slip, MF 6.1 sample.
//! Divide the reported time by `POINTS` for ns/point (divan also prints items/s throughput).
//! The figures, with the CPU, commit and command, are in BENCHMARKS.md.

use kingpin_mf::{MagicFormula, MfOptions};
use kingpin_tire::{OperatingPoint, TireOutput};

mod common;

const POINTS: usize = 100_000;

fn main() {
    divan::main();
}

fn setup() -> (MagicFormula, Vec<OperatingPoint>, Vec<TireOutput>) {
    (common::tyre(), common::points(POINTS), vec![TireOutput::default(); POINTS])
}

#[divan::bench(sample_count = 20)]
fn combined_one_thread(b: divan::Bencher) {
    let (mf, pts, mut out) = setup();
    let o = MfOptions::default();
    b.counter(divan::counter::ItemsCount::new(POINTS)).bench_local(|| {
        mf.evaluate_batch_serial(divan::black_box(&pts), &o, &mut out).expect("finite");
    });
}

#[divan::bench(sample_count = 20)]
fn combined_all_threads(b: divan::Bencher) {
    let (mf, pts, mut out) = setup();
    let o = MfOptions::default();
    b.counter(divan::counter::ItemsCount::new(POINTS)).bench_local(|| {
        mf.evaluate_batch(divan::black_box(&pts), &o, &mut out).expect("finite");
    });
}

#[divan::bench(sample_count = 20)]
fn pure_slip_one_thread(b: divan::Bencher) {
    let (mf, pts, mut out) = setup();
    let o = MfOptions {
        combined: false,
        ..MfOptions::default()
    };
    b.counter(divan::counter::ItemsCount::new(POINTS)).bench_local(|| {
        mf.evaluate_batch_serial(divan::black_box(&pts), &o, &mut out).expect("finite");
    });
}

/// The column (structure-of-arrays) API on the same points, all threads.
#[divan::bench(sample_count = 20)]
fn combined_columns_all_threads(b: divan::Bencher) {
    let (mf, pts, _) = setup();
    let o = MfOptions::default();
    let cols: Vec<Vec<f64>> = (0..7)
        .map(|k| {
            pts.iter()
                .map(|p| [p.fz, p.kappa, p.alpha, p.gamma, p.phit, p.vx, p.p][k])
                .collect()
        })
        .collect();
    let mut outs: Vec<Vec<f64>> = (0..30).map(|_| vec![0.0; POINTS]).collect();
    b.counter(divan::counter::ItemsCount::new(POINTS)).bench_local(|| {
        let mut views: Vec<&mut [f64]> = outs.iter_mut().map(|v| v.as_mut_slice()).collect();
        let inputs: [&[f64]; 7] = std::array::from_fn(|k| cols[k].as_slice());
        mf.evaluate_columns(divan::black_box(inputs), &o, &mut views).expect("finite");
    });
}

/// The kernels this build has: sixteen lanes (AVX-512, with the `avx512` feature), eight
/// (AVX2), one point at a time (baseline).
#[cfg(feature = "avx512")]
const KERNELS: [&str; 3] = ["avx512", "avx2", "baseline"];
/// The kernels this build has: eight lanes (AVX2), one point at a time (baseline).
#[cfg(not(feature = "avx512"))]
const KERNELS: [&str; 2] = ["avx2", "baseline"];

/// Each kernel of [`KERNELS`].
#[divan::bench(args = KERNELS, sample_count = 10)]
fn combined_one_thread_kernel(b: divan::Bencher, kernel: &str) {
    let (mf, pts, mut out) = setup();
    let o = MfOptions::default();
    b.counter(divan::counter::ItemsCount::new(POINTS)).bench_local(|| {
        // None (nothing measured but the check) where this CPU lacks the kernel's instructions
        mf.evaluate_batch_on(kernel, divan::black_box(&pts), &o, &mut out)
            .map(|r| r.expect("finite"))
    });
}
