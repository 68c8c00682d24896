//! Staged Fy0 fit of ../shared/data/ttc-synthetic/synthetic_cornering.mat (feature
//! `shared-data`) against its truth, `truth_fsae_10in.tir`.
#![cfg(feature = "shared-data")]

mod common;

use kingpin_data::ttc;
use kingpin_fit::mf::{fit_fy0, lateral_samples};
use kingpin_mf::{MagicFormula, MfOptions, PureForce};
use kingpin_tire::axes::Convention;
use std::path::PathBuf;

#[test]
fn synthetic_cornering_fy0_fit_is_within_one_percent_of_the_truth() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/ttc-synthetic");
    let t0 = std::time::Instant::now();
    let truth = MagicFormula::from_file(dir.join("truth_fsae_10in.tir")).expect("truth");
    let (run, seg, sweeps) = common::prepare(ttc::read_mat(dir.join("synthetic_cornering.mat"), Convention::Sae).expect("mat"));
    let template = common::template(0.2032);
    let fit = fit_fy0(&run, &seg, &sweeps, &template).expect("fit");
    let secs = t0.elapsed().as_secs_f64();
    let o = MfOptions {
        combined: false,
        ..MfOptions::default()
    };
    let (rms, peak) = common::rms_to_truth(&fit.model, &truth, PureForce::Fy0, &o, &lateral_samples(&run, &seg, 3));
    common::print_stages(&fit.stages, "N");
    eprintln!(
        "read + segment + fit: {secs:.2} s; Fy RMS to the truth {rms:.2} N = {:.3} % of peak {peak:.0} N",
        100.0 * rms / peak
    );
    assert!(rms <= 0.01 * peak);
    assert!(fit.stages.last().expect("stages").quality.r2 >= 0.995);
    // E <= 1 over the data's range (what `kingpin fit` writes into the file)
    let mut model = fit.model.clone();
    kingpin_fit::mf::set_ranges_from_data(&mut model, &[&run]);
    let check = kingpin_mf::check::check(&model);
    assert!(
        !check.findings.iter().any(|f| f.message.starts_with("Ey <= 1")),
        "{:?}",
        check.findings
    );
}

#[test]
fn synthetic_drive_brake_fx0_fit_is_within_one_percent_of_the_truth() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/ttc-synthetic");
    let t0 = std::time::Instant::now();
    let truth = MagicFormula::from_file(dir.join("truth_fsae_10in.tir")).expect("truth");
    let (run, seg, sweeps) = common::prepare(ttc::read_mat(dir.join("synthetic_drivebrake.mat"), Convention::Sae).expect("mat"));
    let template = common::template(0.2032);
    let fit = kingpin_fit::mf::fit_pure(PureForce::Fx0, &run, &seg, &sweeps, &template, true).expect("fit");
    let secs = t0.elapsed().as_secs_f64();
    let o = MfOptions {
        combined: false,
        ..MfOptions::default()
    };
    let (rms, peak) = common::rms_to_truth(
        &fit.model,
        &truth,
        PureForce::Fx0,
        &o,
        &kingpin_fit::mf::pure_samples(&run, &seg, PureForce::Fx0, 3),
    );
    common::print_stages(&fit.stages, "N");
    eprintln!(
        "read + segment + fit: {secs:.2} s; Fx RMS to the truth {rms:.2} N = {:.3} % of peak {peak:.0} N",
        100.0 * rms / peak
    );
    assert!(rms <= 0.01 * peak);
    assert!(fit.stages.last().expect("stages").quality.r2 >= 0.995);
}

#[test]
fn synthetic_cornering_mz0_fit_is_within_three_percent_of_the_truth() {
    use kingpin_fit::mf::{fit_mz0, pure_samples};
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/ttc-synthetic");
    let truth = MagicFormula::from_file(dir.join("truth_fsae_10in.tir")).expect("truth");
    let (run, seg, sweeps) = common::prepare(ttc::read_mat(dir.join("synthetic_cornering.mat"), Convention::Sae).expect("mat"));
    let template = common::template(0.2032);
    let fy = fit_fy0(&run, &seg, &sweeps, &template).expect("fy0 fit");
    let fit = fit_mz0(&run, &seg, &sweeps, &fy.model).expect("mz0 fit");
    let o = MfOptions {
        combined: false,
        ..MfOptions::default()
    };
    let (rms, peak) = common::rms_to_truth(&fit.model, &truth, PureForce::Mz0, &o, &pure_samples(&run, &seg, PureForce::Mz0, 3));
    common::print_stages(&fit.stages, "N m");
    eprintln!(
        "Mz RMS to the truth {rms:.3} N m = {:.3} % of peak {peak:.1} N m",
        100.0 * rms / peak
    );
    assert!(rms <= 0.03 * peak);
    assert!(fit.stages.last().expect("stages").quality.r2 >= 0.98);
    let mut model = fit.model.clone();
    kingpin_fit::mf::set_ranges_from_data(&mut model, &[&run]);
    let check = kingpin_mf::check::check(&model);
    assert!(
        !check.findings.iter().any(|f| f.message.starts_with("Et <= 1")),
        "{:?}",
        check.findings
    );
}

/// The truth and both synthetic runs, segmented, with their sweep curve fits.
fn both_runs() -> (MagicFormula, common::Prepared, common::Prepared) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/ttc-synthetic");
    let truth = MagicFormula::from_file(dir.join("truth_fsae_10in.tir")).expect("truth");
    let read = |f: &str| ttc::read_mat(dir.join(f), Convention::Sae).expect("mat");
    (
        truth,
        common::prepare(read("synthetic_cornering.mat")),
        common::prepare(read("synthetic_drivebrake.mat")),
    )
}

#[test]
fn synthetic_combined_fx_and_fy_fits_are_within_one_percent_of_the_truth() {
    use kingpin_fit::mf::{fit_pure, pure_samples};
    let (truth, (corner, sc, wc), (brake, sb, wb)) = both_runs();
    let template = common::template(0.2032);
    let fy0 = fit_pure(PureForce::Fy0, &corner, &sc, &wc, &template, true).expect("fy0");
    let fx0 = fit_pure(PureForce::Fx0, &brake, &sb, &wb, &fy0.model, false).expect("fx0");
    let fx = fit_pure(PureForce::Fx, &brake, &sb, &wb, &fx0.model, false).expect("fx");
    let fy = fit_pure(PureForce::Fy, &brake, &sb, &wb, &fx.model, false).expect("fy");
    let o = MfOptions::default();
    for which in [PureForce::Fx, PureForce::Fy] {
        let (rms, peak) = common::rms_to_truth(&fy.model, &truth, which, &o, &pure_samples(&brake, &sb, which, 5));
        eprintln!(
            "combined {which:?}: RMS to the truth {rms:.2} N = {:.3} % of peak {peak:.0} N",
            100.0 * rms / peak
        );
        assert!(rms <= 0.01 * peak, "{which:?}: {rms} vs {peak}");
    }
    for f in [&fx, &fy] {
        let last = f.stages.last().expect("stages");
        eprintln!(
            "{}: {:?}, RMSE {:.2} N, R^2 {:.5}",
            last.name, last.solver.termination, last.quality.rmse, last.quality.r2
        );
        assert!(last.quality.r2 >= 0.995);
    }
    // The shape conditions (C > 0, D > 0, E <= 1, K signs, combined weights) hold over the data's
    // range: the only warnings left are keys the minimal template lacks.
    let mut model = fy.model.clone();
    kingpin_fit::mf::set_ranges_from_data(&mut model, &[&corner, &brake]);
    let check = kingpin_mf::check::check(&model);
    let shape: Vec<_> = check
        .findings
        .iter()
        .filter(|f| {
            f.severity != kingpin_mf::check::Severity::Info
                && !f.message.contains("is absent")
                && !f.message.starts_with("operating conditions the file does not state")
        })
        .collect();
    assert!(shape.is_empty(), "{shape:?}");
}

/// The combined aligning moment of the whole chain (Fy0, Mz0 on the cornering run; Fx0, Gxa,
/// Gyk and the arm of Fx on the drive/brake run) against the truth on the drive/brake sweeps.
#[test]
fn synthetic_combined_mz_fit_is_within_three_percent_of_the_truth() {
    use kingpin_fit::mf::{fit_pure, pure_samples};
    let (truth, (corner, sc, wc), (brake, sb, wb)) = both_runs();
    let mut model = common::template(0.2032);
    let mut first = true;
    for (which, run, seg, sweeps) in [
        (PureForce::Fy0, &corner, &sc, &wc),
        (PureForce::Mz0, &corner, &sc, &wc),
        (PureForce::Fx0, &brake, &sb, &wb),
        (PureForce::Fx, &brake, &sb, &wb),
        (PureForce::Fy, &brake, &sb, &wb),
    ] {
        model = fit_pure(which, run, seg, sweeps, &model, first).expect("stage").model;
        first = false;
    }
    let samples = pure_samples(&brake, &sb, PureForce::Mz, 5);
    let o = MfOptions::default();
    let (rms0, _) = common::rms_to_truth(&model, &truth, PureForce::Mz, &o, &samples);
    let mz = fit_pure(PureForce::Mz, &brake, &sb, &wb, &model, false).expect("mz");
    let (rms, peak) = common::rms_to_truth(&mz.model, &truth, PureForce::Mz, &o, &samples);
    let last = mz.stages.last().expect("stages");
    eprintln!(
        "combined Mz: RMS to the truth {rms:.3} N m = {:.3} % of peak {peak:.1} N m (before the stage {rms0:.3}); R^2 {:.5}",
        100.0 * rms / peak,
        last.quality.r2
    );
    assert!(rms <= 0.03 * peak, "{rms} vs {peak}");
    assert!(rms < rms0);
    assert!(last.quality.r2 >= 0.98);
}

#[test]
fn synthetic_cornering_mx_fit_is_within_three_percent_of_the_truth() {
    use kingpin_fit::mf::{fit_pure, pure_samples};
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/ttc-synthetic");
    let truth = MagicFormula::from_file(dir.join("truth_fsae_10in.tir")).expect("truth");
    let (run, seg, sweeps) = common::prepare(ttc::read_mat(dir.join("synthetic_cornering.mat"), Convention::Sae).expect("mat"));
    let template = common::template(0.2032);
    let fy = fit_fy0(&run, &seg, &sweeps, &template).expect("fy0 fit");
    let fit = fit_pure(PureForce::Mx, &run, &seg, &sweeps, &fy.model, false).expect("mx fit");
    let o = MfOptions {
        combined: false,
        ..MfOptions::default()
    };
    let (rms, peak) = common::rms_to_truth(&fit.model, &truth, PureForce::Mx, &o, &pure_samples(&run, &seg, PureForce::Mx, 3));
    eprintln!(
        "Mx RMS to the truth {rms:.3} N m = {:.3} % of peak {peak:.1} N m",
        100.0 * rms / peak
    );
    assert!(rms <= 0.03 * peak);
    assert!(fit.stages.last().expect("stages").quality.r2 >= 0.98);
}

/// The real TTC cornering run read as a tyre of its own sweeps (what `kingpin analyze
/// cornering.mat` reads): mu_y used to come out -0.210, -0.351, -0.005, -0.415 and the cornering
/// stiffness 0 at four of five loads (sweeps cut into uneven pieces). Now every load has a
/// positive mu_y between 1 and 1.5 falling with load, a positive cornering stiffness rising with
/// it, and the peaks at the data's end are said to lie beyond the data.
#[test]
fn real_run_as_a_tyre_of_sweeps_reads_plausibly() {
    use kingpin_analysis::characteristics::{characteristics, Spec};
    use kingpin_data::segment::{segment, SegmentOptions};
    use kingpin_fit::sweep::{fit_sweeps, CurveChoice, SweepTire};
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/ttc-real/cornering.mat");
    let run = ttc::read_mat(path, Convention::Sae).expect("real run");
    let seg = segment(&run, &SegmentOptions::default());
    let sweeps = fit_sweeps(&run, &seg, None, false);
    let tyre = SweepTire::from_sweeps("cornering.mat", &sweeps, &seg, CurveChoice::Magic, None, None, 0.2).expect("tyre");
    assert_eq!(tyre.loads().len(), 5, "{:?}", tyre.loads());
    let mut spec = Spec::for_model(&tyre);
    spec.loads = tyre.loads();
    spec.points = 61;
    let c = characteristics(&tyre, &spec).expect("characteristics");
    for w in c.loads.windows(2) {
        assert!(
            w[1].mu_y < w[0].mu_y + 0.02,
            "mu_y falls with load: {} then {}",
            w[0].mu_y,
            w[1].mu_y
        );
        assert!(w[1].cornering_stiffness > w[0].cornering_stiffness);
    }
    for l in &c.loads {
        assert!((1.0..1.5).contains(&l.mu_y), "{} N: mu_y {}", l.load, l.mu_y);
        assert!(l.cornering_stiffness > 0.0);
        assert!(l.alpha_fy_peak <= 9.8f64.to_radians(), "the peak within the data");
    }
    let said = c.implausible().join("\n");
    assert!(said.contains("beyond the data"), "{said}");
    assert!(!said.contains("no tyre's") && !said.contains("negative"), "{said}");
}
