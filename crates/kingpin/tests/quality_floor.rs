//! A family fitted below the quality floor is said: a warning in the fit, a section of the
//! report, a line of the written file's header and its provenance block (read back as a
//! warning by every command that loads the file), and an error with `strict`.

use kingpin::fit::{fit_runs, DataRun, FitJob, QUALITY_FLOOR};
use kingpin_data::segment::{segment, SegmentOptions};
use kingpin_data::synth::{generate, Protocol};
use kingpin_data::Signal;
use kingpin_fit::staged::Stage;
use std::path::PathBuf;

fn noisy_mz_run() -> (kingpin_mf::MagicFormula, Vec<DataRun>) {
    let mf = kingpin_mf::MagicFormula::from_file(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/tir/simscape__MagicFormula61_Paramerters.tir"),
    )
    .expect("fixture");
    let p = Protocol::cornering(vec![4000.0, 2000.0, 6000.0], vec![220e3], vec![0.0]);
    let mut run = generate(&mf, &p).expect("run");
    // the aligning moment replaced by noise of its own size: nothing to fit
    let mz = run.channels.iter_mut().find(|c| c.signal == Some(Signal::Mz)).expect("Mz");
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    for v in &mut mz.values {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        *v = ((state >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 200.0;
    }
    let segments = segment(&run, &SegmentOptions::default());
    (
        mf,
        vec![DataRun {
            path: PathBuf::from("noisy.dat"),
            run,
            segments,
        }],
    )
}

#[test]
fn a_family_below_the_floor_is_said_everywhere_and_refused_when_strict() {
    let (template, runs) = noisy_mz_run();
    let job = FitJob {
        stages: vec![Stage::Fy0, Stage::Mz0],
        starts: 1,
        ..FitJob::default()
    };
    let fitted = fit_runs(runs, template, false, &job, &mut |_| {}).expect("fits");
    let said: Vec<&String> = fitted.warnings.iter().filter(|w| w.contains("below the quality floor")).collect();
    assert_eq!(said.len(), 1, "{:?}", fitted.warnings);
    assert!(said[0].starts_with("mz0: R^2 "), "{}", said[0]);
    // the report's first section is the warnings
    let report = fitted.report(std::path::Path::new("out.tir"));
    assert_eq!(report.sections[0].title, "Warnings");
    assert!(report.sections[0].text.iter().any(|t| t.contains("mz0: R^2")));
    // the file: header line and provenance block, read back
    let p = fitted.model.provenance().expect("provenance");
    assert_eq!(p.below_floor.len(), 1);
    assert_eq!(p.below_floor[0].0, "mz0");
    assert!(p.below_floor[0].1 < QUALITY_FLOOR);
    let text = fitted.model.to_tir();
    assert!(text.contains("$ BELOW THE QUALITY FLOOR"), "{text}");
    let mut back = kingpin_mf::MagicFormula::from_tir_str(&text).expect("reads back");
    back.source = Some(PathBuf::from("out.tir"));
    let w = kingpin::tyre::below_floor_warning(&back).expect("warned on reading");
    assert!(
        w.starts_with("out.tir: fitted below the quality floor") && w.contains("mz0 (R^2 "),
        "{w}"
    );
    // fy0 on clean data is not said
    assert!(!w.contains("fy0"));
    // strict refuses
    let strict = FitJob { strict: true, ..job };
    let (template, runs) = noisy_mz_run();
    let e = fit_runs(runs, template, false, &strict, &mut |_| {}).err().expect("refused");
    assert!(e.to_string().contains("--strict refuses a fit below the quality floor"), "{e}");
}

/// A fitted file records the data's tested pressure and inclination levels, and the families of
/// the characteristics (the pressure and camber charts) are drawn at them, not at the file's
/// range ends (the real run's charts were at 67.8 / 99.2 kPa, its limits, for tests at 69.7,
/// 83.4 and 97.1 kPa).
#[test]
fn charts_of_a_fitted_file_are_at_the_tested_levels() {
    let (mut mf, runs) = noisy_mz_run();
    // without a record: the file's range ends around the nominal
    let spec = kingpin_analysis::characteristics::Spec::for_model(&mf);
    assert_eq!(spec.family_pressures.first(), Some(&mf.params.PRESMIN));
    let p = kingpin_mf::provenance::Provenance {
        fitted: vec!["fy0".into()],
        pressures: vec![69_700.0, 83_400.0, 97_100.0],
        inclinations: vec![0.0, 2f64.to_radians(), 4f64.to_radians()],
        ..Default::default()
    };
    mf.set_provenance(&p);
    let back = kingpin_mf::MagicFormula::from_tir_str(&mf.to_tir()).expect("reads back");
    let spec = kingpin_analysis::characteristics::Spec::for_model(&back);
    assert_eq!(spec.family_pressures, vec![69_700.0, 83_400.0, 97_100.0]);
    for (a, b) in spec.family_inclinations.iter().zip([0.0, 2.0, 4.0]) {
        assert!((a.to_degrees() - b).abs() < 1e-4, "{a}");
    }
    // the fit records what it fitted
    let job = FitJob {
        stages: vec![Stage::Fy0],
        starts: 1,
        ..FitJob::default()
    };
    let fitted = fit_runs(runs, mf, false, &job, &mut |_| {}).expect("fits");
    let p = fitted.model.provenance().expect("provenance");
    assert_eq!((p.pressures.len(), p.inclinations.len()), (1, 1));
    assert!((p.pressures[0] - 220e3).abs() < 2e3 && p.inclinations[0].abs() < 1e-3, "{p:?}");
}
