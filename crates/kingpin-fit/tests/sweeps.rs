//! Per-sweep fits on a virtual TTC-like run made from the MF 6.1 sample: the curves must give the
//! model's cornering stiffness and peak force back, within what the noise allows.

use kingpin_data::segment::{segment, Kind, SegmentOptions};
use kingpin_data::synth::{generate, Protocol};
use kingpin_fit::sweep::fit_sweeps;
use kingpin_mf::{MagicFormula, MfOptions};
use kingpin_tire::OperatingPoint;
use std::path::PathBuf;

#[test]
fn sweep_curves_recover_stiffness_and_peak() {
    let mf = MagicFormula::from_file(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/tir/simscape__MagicFormula61_Paramerters.tir"),
    )
    .expect("fixture");
    let p = Protocol::cornering(vec![2000.0, 4000.0, 6000.0], vec![260e3], vec![0.0, 0.035]);
    let run = generate(&mf, &p).expect("run");
    let seg = segment(&run, &SegmentOptions::default());
    let fits = fit_sweeps(&run, &seg, Some(7), false);
    assert_eq!(fits.len(), 6 + 1, "sweeps and the repeat, no warm-ups");
    for f in fits.iter().filter(|f| f.kind == Kind::Sweep) {
        assert!(f.converged);
        assert!(f.quality.r2 > 0.999, "R^2 {}", f.quality.r2);
        let op = OperatingPoint {
            fz: f.load_n,
            kappa: 0.0,
            alpha: 0.0,
            gamma: f.inclination_rad,
            phit: 0.0,
            vx: p.speed_mps,
            p: f.pressure_pa,
        };
        let truth = mf.evaluate(&op, &MfOptions::default()).expect("model");
        let rel = (f.stiffness_at_zero - truth.ikya).abs() / truth.ikya.abs();
        assert!(
            rel < 0.01,
            "Fz {:.0}: stiffness {:.0} vs {:.0}",
            f.load_n,
            f.stiffness_at_zero,
            truth.ikya
        );
        // peak |Fy| over the sweep range
        let mut peak = 0.0f64;
        for i in 0..=400 {
            let a = -0.21 + 0.42 * i as f64 / 400.0;
            peak = peak.max(
                mf.evaluate(&OperatingPoint { alpha: a, ..op }, &MfOptions::default())
                    .expect("model")
                    .fy
                    .abs(),
            );
        }
        assert!(
            (f.peak.0.abs() - peak).abs() < 0.01 * peak,
            "Fz {:.0}: peak {:.0} vs {:.0}",
            f.load_n,
            f.peak.0,
            peak
        );
        // The polynomial follows the data (seed 001's polyfit) but its slope at zero is much
        // less reliable than the curve's: it is checked for fit quality only.
        let poly = f.poly.as_ref().expect("asked for");
        let (s0, s1) = (seg.segments[f.segment].start, seg.segments[f.segment].end);
        let sa = &run.signal(kingpin_data::Signal::SlipAngle).expect("sa")[s0..s1];
        let fy = &run.signal(kingpin_data::Signal::Fy).expect("fy")[s0..s1];
        let q = kingpin_fit::curve::quality(fy, |i| poly.eval(sa[i]));
        assert!(q.r2 > 0.995, "poly R^2 {}", q.r2);
        eprintln!(
            "Fz {:.0}: curve slope {:.0}, poly slope {:.0}, model {:.0}; peak {:.0} vs {:.0}",
            f.load_n,
            f.stiffness_at_zero,
            poly.derivative(0.0),
            truth.ikya,
            f.peak.0,
            peak
        );
    }
}

/// The per-sweep curves as a tyre (seed 001's polyfit model): its characteristics at the
/// measured loads match the truth's, and it interpolates between loads.
#[test]
fn a_tyre_of_sweep_curves_gives_the_truths_characteristics() {
    use kingpin_analysis::characteristics::{characteristics, Spec};
    use kingpin_fit::sweep::{CurveChoice, SweepTire};
    use kingpin_tire::TireModel;
    let mf = MagicFormula::from_file(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/tir/simscape__MagicFormula61_Paramerters.tir"),
    )
    .expect("fixture");
    let loads = vec![2000.0, 4000.0, 6000.0, 8000.0];
    let p = Protocol::cornering(loads.clone(), vec![260e3], vec![0.0, 0.035]);
    let run = generate(&mf, &p).expect("run");
    let seg = segment(&run, &SegmentOptions::default());
    let fits = fit_sweeps(&run, &seg, Some(7), false);
    let mut spec = Spec::for_model(&mf);
    spec.loads = loads.clone();
    spec.pressure = 260e3;
    spec.speed = p.speed_mps;
    spec.alpha_max = 11f64.to_radians(); // inside the 12 deg sweeps
    spec.points = 61;
    let truth = characteristics(&mf, &spec).expect("truth");
    for choice in [CurveChoice::Magic, CurveChoice::Poly] {
        let t = SweepTire::from_sweeps("virtual", &fits, &seg, choice, None, None, 0.3).expect("sweep tyre");
        assert_eq!(t.loads().len(), 4, "one sweep per load at zero camber");
        assert!(t.inclination_rad.abs() < 1e-3 && (t.pressure_pa - 260e3).abs() < 3000.0);
        let ch = characteristics(&t, &spec).expect("characteristics");
        for (a, b) in ch.loads.iter().zip(&truth.loads) {
            let (dp, dc) = (
                (a.fy_peak - b.fy_peak) / b.fy_peak,
                (a.cornering_stiffness - b.cornering_stiffness) / b.cornering_stiffness,
            );
            eprintln!("{choice:?} Fz {:.0}: peak {dp:+.4}, C_alpha {dc:+.4}", a.load);
            // (a polynomial's wiggle overshoots the flat top by a few per cent)
            let ptol = if choice == CurveChoice::Magic { 0.01 } else { 0.04 };
            assert!(dp.abs() < ptol, "{choice:?} Fz {}: peak {} vs {}", a.load, a.fy_peak, b.fy_peak);
            // a 7th-order polynomial through the whole sweep flattens the slope at zero (seed 001's
            // polyfit; see the --model poly table): the Magic curve is the one to trust there
            let tol = if choice == CurveChoice::Magic { 0.02 } else { 0.25 };
            assert!(
                dc.abs() < tol,
                "{choice:?} Fz {}: C_alpha {} vs {}",
                a.load,
                a.cornering_stiffness,
                b.cornering_stiffness
            );
            assert!(a.mz_peak.is_nan(), "no moments in a sweep-curve tyre");
        }
        // between loads: linear in load
        let op = |fz: f64| OperatingPoint {
            fz,
            kappa: 0.0,
            alpha: 0.05,
            gamma: 0.0,
            phit: 0.0,
            vx: p.speed_mps,
            p: 0.0,
        };
        let l = t.loads();
        let (a, b, m) = (
            t.evaluate(&op(l[1])).expect("e").fy,
            t.evaluate(&op(l[2])).expect("e").fy,
            t.evaluate(&op(0.5 * (l[1] + l[2]))).expect("e").fy,
        );
        assert!((m - 0.5 * (a + b)).abs() < 1e-9 * a.abs());
        // below the lowest load: proportional to load
        let (l0, h) = (t.evaluate(&op(l[0])).expect("e").fy, t.evaluate(&op(0.5 * l[0])).expect("e").fy);
        assert!((h - 0.5 * l0).abs() < 1e-9 * l0.abs());
    }
    // a condition with no sweeps: none
    assert!(SweepTire::from_sweeps("virtual", &fits, &seg, CurveChoice::Magic, Some(100e3), None, 0.3).is_none());
}
