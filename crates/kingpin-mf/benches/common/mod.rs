//! The benchmark's workload, shared with `examples/profile_batch.rs`: the MF 6.1 sample and `n`
//! combined-slip points (Fz 2-10 kN, kappa and alpha within +-0.2, camber 0.02 rad, 16.6 m/s).

use kingpin_mf::MagicFormula;
use kingpin_tire::OperatingPoint;

/// The MF 6.1 sample shipped in `tests/fixtures`.
pub fn tyre() -> MagicFormula {
    MagicFormula::from_tir_str(include_str!(
        "../../../../tests/fixtures/tir/simscape__MagicFormula61_Paramerters.tir"
    ))
    .expect("the shipped fixture loads")
}

/// `n` points spread over load, slip ratio and slip angle.
pub fn points(n: usize) -> Vec<OperatingPoint> {
    (0..n)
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
        .collect()
}
