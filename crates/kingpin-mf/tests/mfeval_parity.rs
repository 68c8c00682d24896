//! Parity with MFeval 4.3.1 outputs (tests/fixtures/mfeval, copied from shared/reference/mfeval;
//! MFeval is BSD-3-Clause, M. Furlan Tassara; the .tir files' sources are in
//! tests/fixtures/tir/SOURCES.md).

use kingpin_mf::{MagicFormula, MfOptions};
use kingpin_tire::{OperatingPoint, OUTPUT_NAMES};
use std::path::PathBuf;

fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures")
}

struct Case {
    rows: Vec<[f64; 30]>,
}

fn read_csv(name: &str) -> Case {
    let path = fixtures().join("mfeval").join(name);
    let mut rdr = csv::Reader::from_path(&path).expect("open reference csv");
    let hdr: Vec<String> = rdr.headers().expect("header").iter().map(str::to_string).collect();
    assert_eq!(hdr, OUTPUT_NAMES.to_vec(), "column names");
    let mut rows = Vec::new();
    for rec in rdr.records() {
        let rec = rec.expect("record");
        let mut row = [0.0; 30];
        for (i, f) in rec.iter().enumerate() {
            row[i] = match f.trim() {
                "Inf" => f64::INFINITY,
                "-Inf" => f64::NEG_INFINITY,
                "NaN" => f64::NAN,
                s => s.parse().expect("number"),
            };
        }
        rows.push(row);
    }
    Case { rows }
}

/// Geometry columns compared to 1e-6: Re, rho, 2a, Rl, 2b; and omega (it comes from Re).
const GEOMETRY: [&str; 6] = ["Re", "rho", "2a", "Rl", "2b", "omega"];

/// Columns derived from rho (Cz = Fz / rho) share its tolerance.
fn tolerance(col: &str) -> f64 {
    if GEOMETRY.contains(&col) || col == "Cz" {
        1e-6
    } else {
        1e-9
    }
}

/// Largest error per column, relative with an absolute floor.
fn compare(tir: &str, csv: &str, mode: i64) -> Vec<(String, f64, usize)> {
    compare_file(&fixtures().join("tir").join(tir), csv, mode)
}

fn compare_file(tir: &std::path::Path, csv: &str, mode: i64) -> Vec<(String, f64, usize)> {
    let mf = MagicFormula::from_file(tir).expect("load tir");
    let opts = MfOptions::from_use_mode(mode).expect("mode");
    let case = read_csv(csv);
    let fnomin = mf.params.FNOMIN;
    let mut worst: Vec<(String, f64, usize)> = OUTPUT_NAMES.iter().map(|n| (n.to_string(), 0.0, 0)).collect();
    let ops: Vec<OperatingPoint> = case
        .rows
        .iter()
        .map(|row| {
            let alpha = row[7];
            let phit = if opts.limits && row[9] != 0.0 {
                row[9] / alpha.cos()
            } else {
                row[9]
            };
            OperatingPoint {
                fz: row[2],
                kappa: row[6],
                alpha,
                gamma: row[8],
                phit,
                vx: row[10],
                p: row[11],
            }
        })
        .collect();
    // the batch kernel (eight lanes where the CPU has AVX2) is held to the same tolerances
    let mut batch = vec![Default::default(); ops.len()];
    mf.evaluate_batch(&ops, &opts, &mut batch).expect("evaluate_batch");
    let both = ops
        .iter()
        .zip(&batch)
        .flat_map(|(op, b)| [mf.evaluate(op, &opts).expect("evaluate").to_array(), b.to_array()]);
    for (k, out) in both.enumerate() {
        let r = k / 2;
        let row = &case.rows[r];
        for c in 0..30 {
            if OUTPUT_NAMES[c] == "iKya" {
                continue;
            }
            let (a, b) = (out[c], row[c]);
            if !b.is_finite() {
                // MFeval's complex/infinite results (see solver docs): ours must be finite.
                assert!(a.is_finite(), "{csv} line {}: {} not finite", r + 2, OUTPUT_NAMES[c]);
                continue;
            }
            // The CSV has 12 significant digits: never ask for better than 5e-12 relative.
            let floor = match OUTPUT_NAMES[c] {
                "Fx" | "Fy" | "Fz" | "Mx" | "My" | "Mz" | "Mzr" => 1e-9 * fnomin,
                _ => 1e-12,
            };
            let err = if a == b { 0.0 } else { (a - b).abs() / b.abs().max(floor) };
            if err > worst[c].1 || err.is_nan() {
                worst[c] = (OUTPUT_NAMES[c].to_string(), err, r + 2);
            }
        }
    }
    worst
}

fn assert_parity(tir: &str, csv: &str, mode: i64) {
    assert_worst(compare(tir, csv, mode), csv);
}

fn assert_worst(worst: Vec<(String, f64, usize)>, csv: &str) {
    let mut failures = Vec::new();
    for (col, err, line) in &worst {
        // 12 printed digits limit what can be shown equal.
        let tol = tolerance(col).max(6e-12);
        if !(*err <= tol) {
            failures.push(format!("{col}: {err:.3e} (csv line {line}, tol {tol:.0e})"));
        }
    }
    assert!(failures.is_empty(), "{csv}:\n  {}", failures.join("\n  "));
}

macro_rules! parity {
    ($name:ident, $tir:literal, $csv:literal, $mode:literal) => {
        #[test]
        fn $name() {
            assert_parity($tir, $csv, $mode);
        }
    };
    (ignore $name:ident, $tir:literal, $csv:literal, $mode:literal) => {
        /// The MF 6.1 / 6.2 reference CSVs were made from property files whose coefficients differ
        /// from the .tir files shipped beside them (at Fz = FNOMIN, p = NOMPRES the CSV has
        /// mux = 1.1632 and Cx = 391219.8116 where the file gives PDX1 = 1.173695 and
        /// LONGITUDINAL_STIFFNESS = 407611.8), so no correct engine can match them: they were made
        /// from MFeval 4.3.1's own samples (see `mf61_against_mfevals_own_sample`, which passes
        /// for MF 6.1). Run with `--ignored` once the reference is regenerated from the shipped
        /// files, or the samples are shipped.
        #[test]
        #[ignore = "reference CSV made from a different .tir than the one shipped (see doc comment)"]
        fn $name() {
            assert_parity($tir, $csv, $mode);
        }
    };
}

parity!(ignore mf61_mode111, "simscape__MagicFormula61_Paramerters.tir", "MagicFormula61_Parameters_mode111.csv", 111);
parity!(ignore mf61_mode121, "simscape__MagicFormula61_Paramerters.tir", "MagicFormula61_Parameters_mode121.csv", 121);
parity!(ignore mf61_mode112, "simscape__MagicFormula61_Paramerters.tir", "MagicFormula61_Parameters_mode112.csv", 112);
parity!(ignore mf61_mode211, "simscape__MagicFormula61_Paramerters.tir", "MagicFormula61_Parameters_mode211.csv", 211);
parity!(ignore mf62_mode111, "simscape__MagicFormula62_Paramerters.tir", "MagicFormula62_Parameters_mode111.csv", 111);
parity!(ignore mf62_mode121, "simscape__MagicFormula62_Paramerters.tir", "MagicFormula62_Parameters_mode121.csv", 121);
parity!(ignore mf62_mode112, "simscape__MagicFormula62_Paramerters.tir", "MagicFormula62_Parameters_mode112.csv", 112);
parity!(ignore mf62_mode211, "simscape__MagicFormula62_Paramerters.tir", "MagicFormula62_Parameters_mode211.csv", 211);
parity!(
    mf52_mode111,
    "simscape__MagicFormula52_Paramerters.tir",
    "MagicFormula52_Parameters_mode111.csv",
    111
);
parity!(
    mf52_mode121,
    "simscape__MagicFormula52_Paramerters.tir",
    "MagicFormula52_Parameters_mode121.csv",
    121
);
parity!(
    mf52_mode112,
    "simscape__MagicFormula52_Paramerters.tir",
    "MagicFormula52_Parameters_mode112.csv",
    112
);
parity!(
    mf52_mode211,
    "simscape__MagicFormula52_Paramerters.tir",
    "MagicFormula52_Parameters_mode211.csv",
    211
);

/// The MF 6.1 reference CSVs against the property file they were made from: MFeval 4.3.1's own
/// sample `MagicFormula61_Parameters.tir` (PDX1 = 1.1632, LONGITUDINAL_STIFFNESS = 391219.8116,
/// as the CSVs' mux and Cx show), which is not the Simscape-vendored MFeval 4.0 example shipped
/// in tests/fixtures. It is not in the repository (no copy with a licence file was found); put
/// it in a folder named by `KINGPIN_MFEVAL_SAMPLES` and run with `--ignored`. Measured with a
/// copy found in a public repository: every column within 1.4e-10 in all four modes.
#[test]
#[ignore = "needs MFeval 4.3.1's sample file in $KINGPIN_MFEVAL_SAMPLES (see doc comment)"]
fn mf61_against_mfevals_own_sample() {
    let dir = std::env::var("KINGPIN_MFEVAL_SAMPLES")
        .expect("KINGPIN_MFEVAL_SAMPLES: the folder with MFeval 4.3.1's MagicFormula61_Parameters.tir");
    let tir = std::path::Path::new(&dir).join("MagicFormula61_Parameters.tir");
    for mode in [111, 121, 112, 211] {
        let csv = format!("MagicFormula61_Parameters_mode{mode}.csv");
        assert_worst(compare_file(&tir, &csv, mode), &csv);
    }
}
