//! Staged Fy0 fit on a virtual TTC-like cornering run made from the MF 6.1 sample (loads,
//! pressures, inclinations, TTC-like noise), from a default template: the fitted model must give
//! the truth's Fy over the data's domain to 1 % of the peak (RMS), with R^2 >= 0.995.

mod common;

use kingpin_data::segment::{segment, SegmentOptions};
use kingpin_data::synth::{generate, Protocol};
use kingpin_fit::mf::{fit_fy0, lateral_samples};
use kingpin_mf::{MfOptions, PureForce};

/// The MF 6.1 sample's cornering run at four loads, three pressures and three cambers.
fn full_cornering(truth: &kingpin_mf::MagicFormula) -> common::Prepared {
    let p = Protocol::cornering(
        vec![2000.0, 4000.0, 6752.0, 9000.0],
        vec![220e3, 260e3, 300e3],
        vec![0.0, 0.035, 0.07],
    );
    common::virtual_run(truth, &p)
}

#[test]
fn staged_fy0_fit_recovers_the_truth() {
    let truth = common::mf61_sample();
    let (run, seg, sweeps) = full_cornering(&truth);
    let template = common::template(0.3936);
    let t0 = std::time::Instant::now();
    let fit = fit_fy0(&run, &seg, &sweeps, &template).expect("fit");
    let secs = t0.elapsed().as_secs_f64();
    common::print_stages(&fit.stages, "N");
    eprintln!("fit took {secs:.2} s");
    assert!(
        (fit.model.params.FNOMIN - 6752.0).abs() < 0.01 * 6752.0,
        "FNOMIN {} from the load levels",
        fit.model.params.FNOMIN
    );
    // Over the data's domain, against the truth without noise.
    let o = MfOptions {
        combined: false,
        ..MfOptions::default()
    };
    let samples = lateral_samples(&run, &seg, 5);
    let (rms, peak) = common::rms_to_truth(&fit.model, &truth, PureForce::Fy0, &o, &samples);
    // The shape constraint: the curvature factor stays <= 1 wherever the data went, both slip
    // signs (E > 1 is clipped by the model and bends the curve back).
    let worst_e = samples
        .iter()
        .flat_map(|(_, s)| [1.0, -1.0].map(|sg| kingpin_tire::OperatingPoint { alpha: 0.05 * sg, ..s.op }))
        .map(|op| fit.model.pure_curvature(PureForce::Fy0, &op, None).0)
        .fold(f64::NEG_INFINITY, f64::max);
    eprintln!("largest Ey over the data {worst_e:.4}");
    assert!(worst_e <= 1.0, "Ey {worst_e}");
    eprintln!(
        "Fy RMS difference to the truth {rms:.2} N = {:.3} % of peak {peak:.0} N",
        100.0 * rms / peak
    );
    assert!(rms <= 0.01 * peak, "{rms} vs peak {peak}");
    let last = fit.stages.last().expect("stages");
    assert!(last.quality.r2 >= 0.995, "R^2 {}", last.quality.r2);
    assert!(last.solver.termination.converged(), "{:?}", last.solver.termination);
    // per condition: 4 loads x 3 pressures x 3 inclinations, every sample in exactly one
    assert_eq!(fit.conditions.len(), 36);
    assert_eq!(fit.conditions.iter().map(|c| c.samples).sum::<usize>(), last.samples);
    for c in &fit.conditions {
        assert!(c.quality.nrmse < 0.03, "{c:?}");
    }
}

#[test]
fn staged_mz0_fit_after_fy0_recovers_the_truth() {
    use kingpin_fit::mf::{fit_mz0, pure_samples};
    let truth = common::mf61_sample();
    let (run, seg, sweeps) = full_cornering(&truth);
    let template = common::template(0.3936);
    let fy = fit_fy0(&run, &seg, &sweeps, &template).expect("fy0 fit");
    let fit = fit_mz0(&run, &seg, &sweeps, &fy.model).expect("mz0 fit");
    common::print_stages(&fit.stages, "N m");
    // The Fy0 coefficients are untouched by the Mz0 stages.
    assert_eq!(fit.model.params.PKY1, fy.model.params.PKY1);
    assert_eq!(fit.model.params.PDY1, fy.model.params.PDY1);
    let o = MfOptions {
        combined: false,
        ..MfOptions::default()
    };
    let samples = pure_samples(&run, &seg, PureForce::Mz0, 5);
    let (rms, peak) = common::rms_to_truth(&fit.model, &truth, PureForce::Mz0, &o, &samples);
    eprintln!(
        "Mz RMS difference to the truth {rms:.2} N m = {:.3} % of peak {peak:.0} N m",
        100.0 * rms / peak
    );
    assert!(rms <= 0.03 * peak, "{rms} vs peak {peak}");
    let last = fit.stages.last().expect("stages");
    assert!(last.quality.r2 >= 0.98, "R^2 {}", last.quality.r2);
    assert!(last.solver.termination.converged(), "{:?}", last.solver.termination);
}

#[test]
fn held_out_sweeps_are_left_out_and_validate_each_stage() {
    use kingpin_fit::mf::{fit_pure, fit_pure_holdout};
    let truth = common::mf61_sample();
    // one sweep per condition: a held-out sweep is a condition the fit has not seen
    let p = Protocol::cornering(vec![2000.0, 4000.0, 6752.0, 9000.0], vec![220e3, 300e3], vec![0.0, 0.05]);
    let (run, seg, sweeps) = common::virtual_run(&truth, &p);
    let template = common::template(0.3936);
    let full = fit_pure(PureForce::Fy0, &run, &seg, &sweeps, &template, true).expect("fit");
    let ho = fit_pure_holdout(PureForce::Fy0, &run, &seg, &sweeps, &template, true, Some(4)).expect("fit");
    assert!(full.stages.iter().all(|s| s.holdout.is_none() && s.holdout_samples == 0));
    assert!(full.holdout_conditions.is_empty());
    assert_eq!(full.stages.len(), ho.stages.len());
    let (fl, hl) = (full.stages.last().expect("stage"), ho.stages.last().expect("stage"));
    // about a quarter of the sweeps left out of the fit, and exactly those validate it
    let left = fl.samples - hl.samples;
    assert!(left > fl.samples / 10 && left < 2 * fl.samples / 5, "{} of {}", left, fl.samples);
    assert_eq!(hl.holdout_samples, left);
    // per condition on the held-out sweeps: every held-out sample in exactly one condition, each
    // predicted to within 3 % of the force range (RMS) although the fit never saw it
    assert!(!ho.holdout_conditions.is_empty());
    assert_eq!(ho.holdout_conditions.iter().map(|c| c.samples).sum::<usize>(), hl.holdout_samples);
    let same = |a: &kingpin_fit::mf::ConditionQuality, b: &kingpin_fit::mf::ConditionQuality| {
        (a.load_n - b.load_n).abs() < 0.05 * b.load_n
            && (a.inclination_rad - b.inclination_rad).abs() < 0.003
            && (a.pressure_pa - b.pressure_pa).abs() < 3000.0
    };
    // each held-out condition is one of the protocol's, and (one sweep per condition, but for a
    // repeated one) most are conditions the fit never saw
    assert!(ho.holdout_conditions.iter().all(|h| full.conditions.iter().any(|c| same(h, c))));
    let unseen = ho
        .holdout_conditions
        .iter()
        .filter(|h| !ho.conditions.iter().any(|c| same(h, c)))
        .count();
    assert!(unseen >= ho.holdout_conditions.len().saturating_sub(1) && unseen >= 1, "{unseen}");
    for c in &ho.holdout_conditions {
        assert!(c.quality.nrmse < 0.03, "held out {c:?}");
    }
    for s in ho.stages.iter().filter(|s| s.holdout_samples > 0 || std::ptr::eq(*s, hl)) {
        let h = s.holdout.expect("held-out quality");
        eprintln!(
            "{}: fit RMSE {:.1} N on {}, held-out RMSE {:.1} N R^2 {:.5} on {}",
            s.name, s.quality.rmse, s.samples, h.rmse, h.r2, s.holdout_samples
        );
        assert!(h.r2 >= 0.995, "{}: held-out R^2 {}", s.name, h.r2);
        assert!(
            h.rmse <= 2.0 * s.quality.rmse,
            "{}: held-out RMSE {} vs fit {}",
            s.name,
            h.rmse,
            s.quality.rmse
        );
    }
}

#[test]
fn the_held_out_choice_is_seeded_and_deterministic() {
    use kingpin_fit::mf::{fit_pure_with, FitOptions};
    let truth = common::mf61_sample();
    let p = Protocol::cornering(vec![2000.0, 6752.0], vec![260e3], vec![0.0]);
    let (run, seg, sweeps) = common::virtual_run(&truth, &p);
    let template = common::template(0.3936);
    let fit = |seed: u64| {
        let o = FitOptions {
            set_nominal: true,
            holdout: Some(2),
            seed,
            ..FitOptions::default()
        };
        fit_pure_with(PureForce::Fy0, &run, &seg, &sweeps, &template, &o).expect("fit")
    };
    let (a, b) = (fit(7), fit(7));
    assert_eq!(a.model.to_tir(), b.model.to_tir());
    let counts = |f: &kingpin_fit::mf::PureFit| f.stages.iter().map(|s| (s.samples, s.holdout_samples)).collect::<Vec<_>>();
    assert_eq!(counts(&a), counts(&b));
    // some other seed holds out other sweeps
    assert!((0..8).any(|s| counts(&fit(s)) != counts(&a)));
    // the nominal load is the user's when given
    let o = FitOptions {
        set_nominal: true,
        nominal_load: Some(5000.0),
        nominal_pressure: Some(250e3),
        ..FitOptions::default()
    };
    let f = fit_pure_with(PureForce::Fy0, &run, &seg, &sweeps, &template, &o).expect("fit");
    assert_eq!((f.model.params.FNOMIN, f.model.params.NOMPRES), (5000.0, 250e3));
}

#[test]
fn multistart_keeps_the_best_of_seeded_starts() {
    use kingpin_fit::mf::{fit_stage, fit_stage_multistart, lateral_samples};
    use kingpin_mf::ParamId;
    let truth = common::mf61_sample();
    let run = generate(&truth, &Protocol::cornering(vec![6752.0], vec![260e3], vec![0.0])).expect("run");
    let seg = segment(&run, &SegmentOptions::default());
    let data: Vec<_> = lateral_samples(&run, &seg, 2).into_iter().map(|(_, s)| s).collect();
    // a poor start: curvature far too negative, stiffness a third of the truth's
    let mut start = truth.clone();
    start.params.PEY1 = -6.0;
    start.params.PKY1 /= 3.0;
    start.params.PCY1 = 2.6;
    let ids: Vec<ParamId> = ["PCY1", "PDY1", "PEY1", "PKY1", "PHY1", "PVY1"]
        .iter()
        .map(|k| ParamId::from_key(k).expect("key"))
        .collect();
    let mut one = start.clone();
    let single = fit_stage(&mut one, "single", kingpin_mf::PureForce::Fy0, &ids, &data);
    let mut many = start.clone();
    let multi = fit_stage_multistart(&mut many, "multi", kingpin_mf::PureForce::Fy0, &ids, &data, 6, 11);
    eprintln!(
        "single start: cost {:.6e} ({:?}); best of 6: cost {:.6e} from start {}",
        single.solver.cost, single.solver.termination, multi.solver.cost, multi.best_start
    );
    assert_eq!((single.starts, single.best_start), (1, 0));
    assert_eq!(multi.starts, 6);
    assert!(multi.solver.cost <= single.solver.cost);
    assert!(multi.quality.r2 >= 0.999, "{}", multi.quality.r2);
    // deterministic for a seed
    let mut again = start.clone();
    let repeat = fit_stage_multistart(&mut again, "multi", kingpin_mf::PureForce::Fy0, &ids, &data, 6, 11);
    assert_eq!(repeat.best_start, multi.best_start);
    assert_eq!(again.to_tir(), many.to_tir());
}

#[test]
fn staged_mx_fit_after_fy0_follows_the_truth() {
    use kingpin_fit::mf::{fit_pure, pure_samples};
    let truth = common::mf61_sample();
    let (run, seg, sweeps) = full_cornering(&truth);
    let template = common::template(0.3936);
    let fy = fit_fy0(&run, &seg, &sweeps, &template).expect("fy0 fit");
    let fit = fit_pure(PureForce::Mx, &run, &seg, &sweeps, &fy.model, false).expect("mx fit");
    common::print_stages(&fit.stages, "N m");
    let o = MfOptions {
        combined: false,
        ..MfOptions::default()
    };
    let (rms, peak) = common::rms_to_truth(&fit.model, &truth, PureForce::Mx, &o, &pure_samples(&run, &seg, PureForce::Mx, 5));
    eprintln!(
        "Mx RMS to the truth {rms:.2} N m = {:.3} % of peak {peak:.0} N m",
        100.0 * rms / peak
    );
    assert!(rms <= 0.03 * peak, "{rms} vs {peak}");
    assert!(fit.stages.last().expect("stages").quality.r2 >= 0.98);
}

#[test]
fn the_unloaded_radius_comes_from_the_loaded_radius_of_the_data() {
    use kingpin_fit::mf::unloaded_radius_from_data;
    let truth = common::mf61_sample();
    let run = generate(
        &truth,
        &Protocol::cornering(vec![2000.0, 4000.0, 6752.0, 9000.0], vec![260e3], vec![0.0]),
    )
    .expect("run");
    let r0 = unloaded_radius_from_data(&[&run]).expect("R0");
    let want = truth.params.UNLOADED_RADIUS;
    eprintln!("R0 from the data {r0:.5} m, truth {want:.5} m");
    assert!((r0 - want).abs() <= 0.01 * want, "{r0} vs {want}");
    // without a loaded-radius channel there is no estimate
    let mut bare = run.clone();
    bare.channels.retain(|c| c.signal != Some(kingpin_data::Signal::LoadedRadius));
    assert_eq!(unloaded_radius_from_data(&[&bare]), None);
}

/// A run with what real TTC data has beyond noise: the grip drifting by -3 % over the run (wear
/// and heat) and load levels off their nominal values by 4 % (one sigma, a different error per
/// sweep). The segmentation still finds one sweep per setting, and the staged fit still
/// converges to the truth within what the drift itself moves the forces (1.5 % either side of
/// the run's middle), at R^2 >= 0.99. Nothing is tuned to it: the same default options.
#[test]
fn staged_fy0_fit_survives_drift_and_uneven_levels() {
    let truth = common::mf61_sample();
    let mut p = Protocol::cornering(vec![2000.0, 4000.0, 6752.0, 9000.0], vec![220e3, 300e3], vec![0.0, 0.05]);
    let clean = generate(&truth, &p).expect("run");
    let duration = clean.duration().expect("time");
    p.grip_drift_per_s = -0.03 / duration;
    p.level_error = 0.04;
    let (run, seg, sweeps) = common::virtual_run(&truth, &p);
    let clean_seg = segment(&clean, &SegmentOptions::default());
    assert_eq!(seg.segments.len(), clean_seg.segments.len(), "one segment per setting");
    let fit = fit_fy0(&run, &seg, &sweeps, &common::template(0.3936)).expect("fit");
    common::print_stages(&fit.stages, "N");
    let last = fit.stages.last().expect("stages");
    assert!(last.quality.r2 >= 0.99, "R^2 {}", last.quality.r2);
    assert!(last.solver.termination.converged(), "{:?}", last.solver.termination);
    // against the truth at mid-run grip (0.985), over the data's operating points
    let o = MfOptions {
        combined: false,
        ..MfOptions::default()
    };
    let samples = lateral_samples(&run, &seg, 5);
    let (mut se, mut peak, mut n) = (0.0, 0.0f64, 0.0);
    for (_, s) in &samples {
        let want = 0.985 * truth.pure_force(PureForce::Fy0, &s.op, &o, None).0;
        let got = fit.model.pure_force(PureForce::Fy0, &s.op, &o, None).0;
        se += (got - want).powi(2);
        peak = peak.max(want.abs());
        n += 1.0;
    }
    let rms = (se / n).sqrt();
    eprintln!(
        "drift and uneven levels: RMS to the mid-run truth {rms:.1} N = {:.2} % of peak",
        100.0 * rms / peak
    );
    assert!(rms <= 0.015 * peak, "{rms} vs {peak}");
}
