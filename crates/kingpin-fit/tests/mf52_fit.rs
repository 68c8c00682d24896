//! MF 5.2 staged fits on virtual runs made from the MF 5.2 sample (a 9.4 kN passenger/van
//! tyre, loads up to 1.5 x FNOMIN = 14 kN, above the 10 kN FZMAX of a default template: the
//! fit must widen the model's ranges or the limits clip the data). Pure Fy0, Mz0, Fx0 and
//! combined Fx, Fy must match the truth over the data's domain to 1 % (forces) and 3 % (Mz)
//! of their peaks, RMS; the file written is MF 5.2 and carries no MF 6.x-only coefficients.

mod common;

use kingpin_data::synth::Protocol;
use kingpin_fit::mf::{fit_pure, pure_samples, PureFit};
use kingpin_mf::{MagicFormula, MfOptions, MfVersion, PureForce};

fn truth() -> MagicFormula {
    MagicFormula::from_file(
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/tir/simscape__MagicFormula52_Paramerters.tir"),
    )
    .expect("fixture")
}

fn assert_close(which: PureForce, fit: &PureFit, truth: &MagicFormula, prep: &common::Prepared, frac: f64) {
    let (run, seg, _) = prep;
    let o = MfOptions {
        combined: matches!(which, PureForce::Fx | PureForce::Fy),
        ..MfOptions::default()
    };
    let (rms, peak) = common::rms_to_truth(&fit.model, truth, which, &o, &pure_samples(run, seg, which, 5));
    eprintln!(
        "{which:?}: RMS to the truth {rms:.2} = {:.3} % of peak {peak:.0}",
        100.0 * rms / peak
    );
    assert!(rms <= frac * peak, "{which:?}: RMS {rms} vs peak {peak}");
    let last = fit.stages.last().expect("stages");
    assert!(last.quality.r2 >= 0.995, "{}: R^2 {}", last.name, last.quality.r2);
}

#[test]
fn mf52_stages_recover_an_mf52_truth_above_the_default_load_range() {
    let truth = truth();
    assert_eq!(truth.version, MfVersion::Mf52);
    let f0 = truth.params.FNOMIN;
    let loads = vec![0.5 * f0, f0, 1.5 * f0];
    let cambers = vec![0.0, 2f64.to_radians(), 4f64.to_radians()];
    let corner = common::virtual_run(&truth, &Protocol::cornering(loads.clone(), vec![220e3], cambers.clone()));
    let brake = common::virtual_run(
        &truth,
        &Protocol::drive_brake(loads, vec![220e3], cambers, vec![0.0, -3f64.to_radians(), -6f64.to_radians()]),
    );
    let template = MagicFormula::from_tir_str("[MODEL]\nFITTYP = 6\n[DIMENSION]\nUNLOADED_RADIUS = 0.4\n").expect("template");
    assert_eq!(template.version, MfVersion::Mf52);
    assert!(template.params.FZMAX < 1.5 * f0, "the case must exercise the range widening");
    let (rc, sc, wc) = &corner;
    let (rb, sb, wb) = &brake;
    let fy0 = fit_pure(PureForce::Fy0, rc, sc, wc, &template, true).expect("fy0");
    let mz0 = fit_pure(PureForce::Mz0, rc, sc, wc, &fy0.model, false).expect("mz0");
    let fx0 = fit_pure(PureForce::Fx0, rb, sb, wb, &mz0.model, false).expect("fx0");
    let fx = fit_pure(PureForce::Fx, rb, sb, wb, &fx0.model, false).expect("fx");
    let fy = fit_pure(PureForce::Fy, rb, sb, wb, &fx.model, false).expect("fy");
    for f in [&fy0, &mz0, &fx0, &fx, &fy] {
        common::print_stages(&f.stages, "");
    }
    assert_close(PureForce::Fy0, &fy0, &truth, &corner, 0.01);
    assert_close(PureForce::Mz0, &mz0, &truth, &corner, 0.03);
    assert_close(PureForce::Fx0, &fx0, &truth, &brake, 0.01);
    assert_close(PureForce::Fx, &fx, &truth, &brake, 0.01);
    assert_close(PureForce::Fy, &fy, &truth, &brake, 0.01);
    // the 5.2 camber shift is fitted; the 6.x-only coefficients are neither fitted nor carried
    let m = &fy.model;
    assert_eq!(m.version, MfVersion::Mf52);
    assert!(fy0.stages.iter().any(|s| s.params.iter().any(|p| p.0 == "PHY3")));
    let all: Vec<&str> = [&fy0, &mz0, &fx0, &fx, &fy]
        .iter()
        .flat_map(|f| f.stages.iter().flat_map(|s| s.params.iter().map(|p| p.0.as_str())))
        .collect();
    for not52 in ["PKY4", "PKY6", "PPY1", "PPX1", "PPZ1", "QDZ10", "RBY4", "RBX3", "PEY5"] {
        assert!(!all.contains(&not52), "{not52} fitted in an MF 5.2 model");
    }
    assert_eq!((m.params.PKY6, m.params.PPY1, m.params.QSX4, m.params.QSY7), (0.0, 0.0, 0.0, 0.0));
    assert_eq!(m.params.PKY4, 2.0);
    // written and read back as MF 5.2 with the same coefficients
    let back = MagicFormula::from_tir_str(&m.to_tir()).expect("read back");
    assert_eq!(back.version, MfVersion::Mf52);
    assert_eq!(back.params.PHY3, m.params.PHY3);
    assert!(kingpin_mf::check::check(&back).usable());
}
