//! Tyre characteristics of Magic Formula models (kingpin_analysis::characteristics through the
//! `TireModel` trait): the zero-slip cornering stiffness against MFeval's Kya column, the exact
//! dFy/dalpha against Richardson differences, and seed 001's numbers on the MF 6.1 sample.

use kingpin_analysis::characteristics::{characteristics, Spec};
use kingpin_mf::MagicFormula;
use kingpin_tire::{richardson, Input, OperatingPoint, TireModel};
use std::path::PathBuf;

fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures")
}

/// MFeval 4.3.1's Kya at kappa = alpha = gamma = 0 (MF 5.2 sample, mode 111; CSV lines 26, 76,
/// 126). Kya does not depend on the shifts; with PHY1, PHY2, PVY1, PVY2 zeroed the zero-slip
/// slope -dFy/dalpha at alpha = 0 is By Cy Dy = -Kya exactly, so the characteristics' cornering
/// stiffness must equal MFeval's column.
#[test]
fn zero_slip_cornering_stiffness_is_mfevals_kya() {
    let mut mf = MagicFormula::from_file(fixtures().join("tir/simscape__MagicFormula52_Paramerters.tir")).expect("tir");
    for k in ["PHY1", "PHY2", "PVY1", "PVY2"] {
        assert!(mf.params.set(k, 0.0));
    }
    let csv = std::fs::read_to_string(fixtures().join("mfeval/MagicFormula52_Parameters_mode111.csv")).expect("csv");
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap_or(f64::NAN)).collect())
        .filter(|r: &Vec<f64>| r[6] == 0.0 && r[7] == 0.0 && r[8] == 0.0)
        .collect();
    assert_eq!(rows.len(), 3);
    let mut spec = Spec::for_model(&mf);
    spec.loads = rows.iter().map(|r| r[2]).collect();
    spec.speed = rows[0][10];
    spec.points = 31;
    let ch = characteristics(&mf, &spec).expect("characteristics");
    for (s, r) in ch.loads.iter().zip(&rows) {
        let kya = r[25];
        let rel = (s.cornering_stiffness + kya).abs() / kya.abs();
        eprintln!(
            "Fz {:.1} N: C_alpha {:.6} N/rad, MFeval Kya {kya} ({rel:.2e})",
            s.load, s.cornering_stiffness
        );
        assert!(rel < 1e-9, "Fz {}: {} vs MFeval {kya}", s.load, s.cornering_stiffness);
        assert!((s.cornering_coefficient - s.cornering_stiffness / s.load).abs() < 1e-12);
    }
}

/// The Magic Formula's own dFy/dalpha (dual numbers) and Richardson differences agree; the
/// other derivatives come from the differences.
#[test]
fn exact_and_difference_derivatives_agree() {
    let mf = MagicFormula::from_file(fixtures().join("tir/simscape__MagicFormula61_Paramerters.tir")).expect("tir");
    for (fz, kappa, alpha, gamma) in [(3000.0, 0.0, 0.02, 0.0), (6752.0, 0.05, -0.1, 0.03), (9000.0, -0.1, 0.2, -0.02)] {
        let op = OperatingPoint {
            fz,
            kappa,
            alpha,
            gamma,
            phit: 0.0,
            vx: 16.6,
            p: 0.0,
        };
        let exact = mf.derivative(&op, Input::Alpha).expect("d").fy;
        let diff = richardson(&mf, &op, Input::Alpha).expect("d").fy;
        assert!((exact - diff).abs() < 1e-7 * exact.abs(), "{exact} vs {diff}");
        // dFx/dkappa (differences) against an independent 5-point stencil of another step
        let fx = |k: f64| TireModel::evaluate(&mf, &OperatingPoint { kappa: k, ..op }).expect("e").fx;
        let h = 3e-4;
        let five = (fx(kappa - 2.0 * h) - 8.0 * fx(kappa - h) + 8.0 * fx(kappa + h) - fx(kappa + 2.0 * h)) / (12.0 * h);
        let dfx = mf.derivative(&op, Input::Kappa).expect("d").fx;
        assert!((dfx - five).abs() < 1e-6 * five.abs(), "{dfx} vs {five}");
    }
}

/// The MF 6.1 sample read as seed 001 reads a tyre: peaks rise with load and move to larger slip,
/// friction falls with load (load sensitivity < 0), the cornering-stiffness coefficient falls,
/// the aligning moment peaks before the lateral force, and the trail at zero slip is positive
/// and a fraction of the contact length.
#[test]
fn seed_001_trends_on_the_mf61_sample() {
    let mf = MagicFormula::from_file(fixtures().join("tir/simscape__MagicFormula61_Paramerters.tir")).expect("tir");
    let ch = characteristics(&mf, &Spec::for_model(&mf)).expect("characteristics");
    let l = &ch.loads;
    for w in l.windows(2) {
        assert!(w[1].fy_peak > w[0].fy_peak, "{:?}", w);
        assert!(w[1].mu_y < w[0].mu_y);
        assert!(w[1].cornering_coefficient < w[0].cornering_coefficient);
        assert!(w[1].energy_to_peak > w[0].energy_to_peak);
    }
    assert!(ch.load_sensitivity_y.slope < 0.0);
    for s in l {
        assert!(s.fy_peak_inside && s.alpha_mz_peak < s.alpha_fy_peak, "{s:?}");
        let o = TireModel::evaluate(
            &mf,
            &OperatingPoint {
                fz: s.load,
                kappa: 0.0,
                alpha: 0.0,
                gamma: 0.0,
                phit: 0.0,
                vx: ch.spec.speed,
                p: 0.0,
            },
        )
        .expect("e");
        assert!(
            s.trail_zero > 0.0 && s.trail_zero < 0.5 * o.contact_length,
            "{} vs 2a {}",
            s.trail_zero,
            o.contact_length
        );
        assert!(s.mu_y > 0.5 && s.mu_y < 2.0 && s.mu_x > 0.5 && s.mu_x < 2.0);
    }
}

/// The pneumatic trail curve of a tyre with shifts and a residual moment (the FSAE file of the
/// synthetic TTC runs): -Mz/Fy jumps where Fy crosses zero, 0.3 deg off zero slip, because Mzr
/// is not zero there; the curve is the Magic Formula's own t (Mz = -t Fy + Mzr), smooth, and
/// through the table's trail at zero slip.
#[test]
fn the_trail_curve_is_the_models_trail_without_a_spike() {
    let mf = MagicFormula::from_file(fixtures().join("ttc/truth_fsae_10in.tir")).expect("tir");
    let ch = characteristics(&mf, &Spec::for_model(&mf)).expect("characteristics");
    for (c, s) in ch.lateral.iter().zip(&ch.loads) {
        let mid = c.alpha.len() / 2;
        assert_eq!(c.alpha[mid], 0.0);
        assert!((c.trail[mid] - s.trail_zero).abs() < 1e-15, "{} vs {}", c.trail[mid], s.trail_zero);
        assert!(c.trail_from_slopes.iter().all(|b| !b));
        // neighbouring points 0.125 deg apart differ by less than 8 % of the largest trail
        // (the light load's sharp peak: 4.6 %)
        let top = c.trail.iter().fold(0.0f64, |m, t| m.max(t.abs()));
        let step = c.trail.windows(2).map(|w| (w[1] - w[0]).abs()).fold(0.0, f64::max);
        assert!(step < 0.08 * top, "load {}: step {step} of {top}", c.load);
        // the ratio it replaces does spike: -Mz/Fy next to the zero crossing of Fy
        let ratio_step = (0..c.fy.len() - 1)
            .map(|k| ((-c.mz[k + 1] / c.fy[k + 1]) - (-c.mz[k] / c.fy[k])).abs())
            .fold(0.0, f64::max);
        assert!(ratio_step > 10.0 * step, "{ratio_step} vs {step}");
    }
}

/// Key numbers no tyre has are said: mu above 4 (PDY1 = 5), a cornering stiffness of the wrong
/// sign (PKY1 mirrored), a friction coefficient pointing with the slip (PDX1 < 0 with a positive
/// slip stiffness ...). A peak at the end of the model's slip range (ALPMAX, a fit's data range)
/// is "beyond the data": the peak is sought within the range, the curves are NaN past it.
#[test]
fn implausible_numbers_and_peaks_beyond_the_data_are_said() {
    let base = MagicFormula::from_file(fixtures().join("tir/simscape__MagicFormula61_Paramerters.tir")).expect("tir");
    let spec = |mf: &MagicFormula| {
        let mut s = Spec::for_model(mf);
        s.points = 41;
        s
    };
    let ok = characteristics(&base, &spec(&base)).expect("characteristics");
    assert!(ok.implausible().is_empty(), "{:?}", ok.implausible());
    let mut grip = base.clone();
    assert!(grip.params.set("PDY1", 5.0));
    let c = characteristics(&grip, &spec(&grip)).expect("characteristics");
    let said = c.implausible().join("\n");
    assert!(said.contains("mu_y") && said.contains("is no tyre's"), "{said}");
    let mut mirrored = base.clone();
    let pky1 = mirrored.params.get("PKY1").expect("PKY1");
    assert!(mirrored.params.set("PKY1", -pky1));
    let c = characteristics(&mirrored, &spec(&mirrored)).expect("characteristics");
    let said = c.implausible().join("\n");
    assert!(said.contains("cornering stiffness is negative"), "{said}");
    // a slip range ending before the peak (as a fit of a sweep to 4 deg sets ALPMAX)
    let mut short = base.clone();
    assert!(short.params.set("ALPMAX", 4f64.to_radians()));
    let c = characteristics(&short, &spec(&short)).expect("characteristics");
    assert!(c
        .loads
        .iter()
        .all(|l| !l.fy_peak_inside && (l.alpha_fy_peak - 4f64.to_radians()).abs() < 1e-6));
    assert!((c.slip_angle_range.1 - 4f64.to_radians()).abs() < 1e-12);
    let said = c.implausible().join("\n");
    assert!(said.contains("beyond the data") && said.contains("4.00 deg"), "{said}");
    // the curves hold no clamped points past the range
    let l = &c.lateral[0];
    for (a, fy) in l.alpha.iter().zip(&l.fy) {
        assert_eq!(fy.is_nan(), *a > 4f64.to_radians() * (1.0 + 1e-12), "alpha {a}");
    }
    // within the range nothing changes
    let (k0, k1) = (&ok.loads[2], &c.loads[2]);
    assert_eq!(k0.cornering_stiffness, k1.cornering_stiffness);
}
