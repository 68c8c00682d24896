//! Combined-slip stages on virtual runs made from the MF 6.1 sample: Fy0, Fx0, then the Gxa and
//! Gyk weightings from drive/brake sweeps at several slip angles. The fitted model's combined Fx
//! and Fy must match the truth's over the data's domain to 1 % of their peaks (RMS).

mod common;

use kingpin_data::segment::{segment, SegmentOptions};
use kingpin_data::synth::{generate, Protocol};
use kingpin_fit::mf::{fit_pure, pure_samples};
use kingpin_fit::sweep::fit_sweeps;
use kingpin_mf::{MagicFormula, MfOptions, PureForce};

/// Virtual runs of the truth: cornering at three loads and two cambers, drive/brake at the same
/// and three slip angles.
fn runs(truth: &kingpin_mf::MagicFormula) -> (common::Prepared, common::Prepared) {
    let loads = vec![2500.0, 6752.0, 9000.0];
    (
        common::virtual_run(truth, &Protocol::cornering(loads.clone(), vec![260e3], vec![0.0, 0.05])),
        common::virtual_run(
            truth,
            &Protocol::drive_brake(
                loads,
                vec![260e3],
                vec![0.0, 0.05],
                vec![0.0, -3f64.to_radians(), -6f64.to_radians()],
            ),
        ),
    )
}

#[test]
fn combined_fx_and_fy_stages_recover_the_truth() {
    let truth = common::mf61_sample();
    let ((corner, sc, wc), (brake, sb, wb)) = runs(&truth);
    let template = common::template(0.3936);
    let fy0 = fit_pure(PureForce::Fy0, &corner, &sc, &wc, &template, true).expect("fy0");
    let fx0 = fit_pure(PureForce::Fx0, &brake, &sb, &wb, &fy0.model, false).expect("fx0");
    let fx = fit_pure(PureForce::Fx, &brake, &sb, &wb, &fx0.model, false).expect("fx");
    let fy = fit_pure(PureForce::Fy, &brake, &sb, &wb, &fx.model, false).expect("fy");
    common::print_stages(&fx.stages, "N");
    common::print_stages(&fy.stages, "N");
    // the pure-slip coefficients are held by the combined stages
    assert_eq!(fy.model.params.PKX1, fx0.model.params.PKX1);
    assert_eq!(fy.model.params.PKY1, fy0.model.params.PKY1);
    let o = MfOptions::default();
    for which in [PureForce::Fx, PureForce::Fy] {
        let (rms, peak) = common::rms_to_truth(&fy.model, &truth, which, &o, &pure_samples(&brake, &sb, which, 5));
        eprintln!(
            "{which:?}: RMS to the truth {rms:.2} N = {:.3} % of peak {peak:.0} N",
            100.0 * rms / peak
        );
        assert!(rms <= 0.01 * peak, "{which:?}: {rms} vs peak {peak}");
    }
    for f in [&fx, &fy] {
        let last = f.stages.last().expect("stages");
        assert!(last.quality.r2 >= 0.995, "{}: R^2 {}", last.name, last.quality.r2);
        assert!(last.solver.termination.converged(), "{}: {:?}", last.name, last.solver.termination);
    }
}

#[test]
fn my_stages_after_fx0_follow_the_truth() {
    let truth = common::mf61_sample();
    let brake = generate(
        &truth,
        &Protocol::drive_brake(vec![2500.0, 6752.0, 9000.0], vec![220e3, 300e3], vec![0.0, 0.05], vec![0.0]),
    )
    .expect("run");
    let sb = segment(&brake, &SegmentOptions::default());
    let wb = fit_sweeps(&brake, &sb, None, false);
    let fx0 = fit_pure(PureForce::Fx0, &brake, &sb, &wb, &common::template(0.3936), true).expect("fx0");
    let my = fit_pure(PureForce::My, &brake, &sb, &wb, &fx0.model, false).expect("my");
    common::print_stages(&my.stages, "N m");
    // one speed: the speed terms are left out, the offset is fitted
    assert!(my.stages[0].params.iter().all(|(k, _, _)| k != "QSY3" && k != "QSY4"));
    assert!(my.stages.iter().all(|s| s.unidentifiable.is_empty()), "{:?}", my.stages);
    let o = MfOptions {
        combined: false,
        ..MfOptions::default()
    };
    let (rms, peak) = common::rms_to_truth(&my.model, &truth, PureForce::My, &o, &pure_samples(&brake, &sb, PureForce::My, 5));
    eprintln!(
        "My RMS to the truth {rms:.3} N m = {:.3} % of peak {peak:.1} N m",
        100.0 * rms / peak
    );
    assert!(rms <= 0.03 * peak, "{rms} vs {peak}");
}

/// The combined aligning moment: Fy0 and Mz0 on the cornering sweeps, Fx0, Gxa and Gyk on the
/// drive/brake sweeps at three slip angles and two cambers, then the arm of Fx (SSZ1 .. SSZ4) on
/// the same sweeps. The whole combined Mz of the fit must follow the truth's to 3 % of its peak
/// (RMS) with R^2 >= 0.98, and the arm's nominal coefficient SSZ1 within 10 % of the truth's.
#[test]
fn combined_mz_stage_recovers_the_arm_of_fx() {
    let truth = common::mf61_sample();
    let ((corner, sc, wc), (brake, sb, wb)) = runs(&truth);
    let template = common::template(0.3936);
    let fy0 = fit_pure(PureForce::Fy0, &corner, &sc, &wc, &template, true).expect("fy0");
    let mz0 = fit_pure(PureForce::Mz0, &corner, &sc, &wc, &fy0.model, false).expect("mz0");
    let fx0 = fit_pure(PureForce::Fx0, &brake, &sb, &wb, &mz0.model, false).expect("fx0");
    let fx = fit_pure(PureForce::Fx, &brake, &sb, &wb, &fx0.model, false).expect("fx");
    let fy = fit_pure(PureForce::Fy, &brake, &sb, &wb, &fx.model, false).expect("fy");
    let mz = fit_pure(PureForce::Mz, &brake, &sb, &wb, &fy.model, false).expect("mz");
    common::print_stages(&mz.stages, "N m");
    // only the arm is fitted: the trail and the forces are held
    assert_eq!(mz.model.params.QDZ1, mz0.model.params.QDZ1);
    assert_eq!(mz.model.params.RBY1, fy.model.params.RBY1);
    let samples = pure_samples(&brake, &sb, PureForce::Mz, 5);
    let o = MfOptions::default();
    let (rms, peak) = common::rms_to_truth(&mz.model, &truth, PureForce::Mz, &o, &samples);
    let (rms0, _) = common::rms_to_truth(&fy.model, &truth, PureForce::Mz, &o, &samples);
    eprintln!(
        "combined Mz: RMS to the truth {rms:.3} N m = {:.3} % of peak {peak:.1} N m (without the arm {rms0:.3} N m); SSZ1 {} (truth {})",
        100.0 * rms / peak,
        mz.model.params.SSZ1,
        truth.params.SSZ1
    );
    assert!(rms <= 0.03 * peak, "{rms} vs {peak}");
    // the stage must explain something the held model does not
    assert!(rms < 0.8 * rms0, "{rms} vs {rms0} without the arm");
    let last = mz.stages.last().expect("stages");
    assert_eq!(last.name, "mz camber");
    assert!(last.quality.r2 >= 0.98, "R^2 {}", last.quality.r2);
    assert!(
        (mz.model.params.SSZ1 - truth.params.SSZ1).abs() <= 0.1 * truth.params.SSZ1.abs(),
        "SSZ1 {} vs {}",
        mz.model.params.SSZ1,
        truth.params.SSZ1
    );
}

/// A fitted curvature factor past 1 somewhere in the file's ranges (the real cornering fit
/// wrote Ey 1.0008, which its own `tir check` then warned of) is brought back to E <= 1 on the
/// check's own points, and the move is said; a factor already within bounds is left alone.
#[test]
fn curvature_factors_are_held_to_the_check() {
    use kingpin_fit::mf::hold_curvature;
    let path =
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/tir/simscape__MagicFormula61_Paramerters.tir");
    let mut mf = MagicFormula::from_file(path).expect("fixture");
    let ey_fails = |m: &MagicFormula| {
        kingpin_mf::check::check(m)
            .findings
            .iter()
            .any(|f| f.message.starts_with("Ey <= 1"))
    };
    let ex_fails = |m: &MagicFormula| {
        kingpin_mf::check::check(m)
            .findings
            .iter()
            .any(|f| f.message.starts_with("Ex <= 1"))
    };
    assert!(!ey_fails(&mf) && !ex_fails(&mf), "the fixture holds");
    let untouched = mf.clone();
    assert!(hold_curvature(&mut mf, &[PureForce::Fy0, PureForce::Fx0]).is_empty());
    assert_eq!(mf.params.PEY1, untouched.params.PEY1);
    // Ey past 1 in part of the range
    mf.params.PEY1 = 0.9;
    mf.params.PEX1 = 1.02;
    assert!(ey_fails(&mf) && ex_fails(&mf));
    // only the fitted families are moved
    let said = hold_curvature(&mut mf, &[PureForce::Fy0]);
    assert_eq!(said.len(), 1, "{said:?}");
    assert!(
        said[0].0 == PureForce::Fy0 && said[0].1.starts_with("Ey reached ") && said[0].1.contains("PEY1 0.90000 -> "),
        "{said:?}"
    );
    assert!(mf.params.PEY1 < 0.9 && !ey_fails(&mf));
    assert!(ex_fails(&mf) && mf.params.PEX1 == 1.02);
    let said = hold_curvature(&mut mf, &[PureForce::Fx0]);
    assert!(said[0].1.contains("PEX1 1.02000 -> "), "{said:?}");
    assert!(!ex_fails(&mf));
}
