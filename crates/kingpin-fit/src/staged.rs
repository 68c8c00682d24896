//! The whole staged Magic Formula fit of one or more test runs, as `kingpin fit`, the study
//! and the Python bindings run it: the families in order (Fy0, Mz0, Mx on the slip-angle
//! sweeps; Fx0, My, combined Fx, Fy, Mz on the slip-ratio sweeps), each on the run with the most
//! sweeps of its kind, each starting from the model the previous ones left; FNOMIN, NOMPRES and
//! LONGVL from the first family's data; R0 from the loaded radius when no template gives it; the
//! validity ranges from all the data at the end.
//!
//! What each family fits is [`crate::mf`]'s; this module only decides which families the data
//! supports, in which order, on which run, and reports progress through [`Event`]s.

use crate::mf::{fit_pure_observed, hold_curvature, set_ranges_from_sweeps, unloaded_radius_from_data, FitOptions, PureFit};
use crate::sweep::{fit_sweeps, SweepFit};
use kingpin_data::segment::{Segmentation, Swept};
use kingpin_data::{Run, Signal};
use kingpin_mf::{MagicFormula, PureForce};

/// A family of the staged fit: what it fits, on which sweeps, by the name `--stages` takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase", try_from = "String")]
pub enum Stage {
    /// Pure lateral force Fy0, on the slip-angle sweeps.
    Fy0,
    /// Pure-slip aligning moment Mz0 (trail and residual torque, on the fitted Fy0).
    Mz0,
    /// Overturning moment Mx (on the fitted Fy0).
    Mx,
    /// Pure longitudinal force Fx0, on the slip-ratio sweeps at zero slip angle.
    Fx0,
    /// Rolling resistance My (on the fitted Fx0).
    My,
    /// Combined-slip Fx weighting Gxa, on the slip-ratio sweeps at all slip angles.
    Fx,
    /// Combined-slip Fy weighting Gyk and SVyk.
    Fy,
    /// Combined-slip aligning moment (the arm of Fx, SSZ1..4).
    Mz,
}

impl Stage {
    /// The families in the order they are fitted.
    pub const ALL: [Stage; 8] = [
        Stage::Fy0,
        Stage::Mz0,
        Stage::Mx,
        Stage::Fx0,
        Stage::My,
        Stage::Fx,
        Stage::Fy,
        Stage::Mz,
    ];

    /// The name `--stages` takes and reports print.
    pub fn name(self) -> &'static str {
        match self {
            Stage::Fy0 => "fy0",
            Stage::Mz0 => "mz0",
            Stage::Mx => "mx",
            Stage::Fx0 => "fx0",
            Stage::My => "my",
            Stage::Fx => "fx",
            Stage::Fy => "fy",
            Stage::Mz => "mz",
        }
    }

    /// The quantity the family fits.
    pub fn quantity(self) -> PureForce {
        match self {
            Stage::Fy0 => PureForce::Fy0,
            Stage::Mz0 => PureForce::Mz0,
            Stage::Mx => PureForce::Mx,
            Stage::Fx0 => PureForce::Fx0,
            Stage::My => PureForce::My,
            Stage::Fx => PureForce::Fx,
            Stage::Fy => PureForce::Fy,
            Stage::Mz => PureForce::Mz,
        }
    }

    /// The sweeps it is fitted on.
    pub fn swept(self) -> Swept {
        match self {
            Stage::Fy0 | Stage::Mz0 | Stage::Mx => Swept::SlipAngle,
            _ => Swept::SlipRatio,
        }
    }
}

impl std::fmt::Display for Stage {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl TryFrom<String> for Stage {
    type Error = StagedError;
    fn try_from(s: String) -> Result<Stage, StagedError> {
        s.parse()
    }
}

impl std::str::FromStr for Stage {
    type Err = StagedError;
    fn from_str(s: &str) -> Result<Stage, StagedError> {
        Stage::ALL
            .into_iter()
            .find(|x| x.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| StagedError::UnknownStage(s.to_string()))
    }
}

/// What the fit tells its caller as it goes (for progress display and logs).
#[derive(Debug)]
pub enum Event<'a> {
    /// A warning (the fit goes on).
    Warning(String),
    /// The per-sweep curve fits of a run took `secs`.
    Sweeps {
        /// The run's name.
        run: &'a str,
        /// Seconds.
        secs: f64,
    },
    /// A family starts on a run, in `subs` sub-stages (twice that with a hold-out).
    FamilyStart {
        /// Family name.
        name: &'static str,
        /// The run's name.
        run: &'a str,
        /// Sub-stages.
        subs: u64,
    },
    /// A sub-stage starts (`validating` for the hold-out fit).
    SubStage {
        /// Sub-stage name, e.g. "fy0 camber".
        name: &'a str,
        /// Part of the hold-out validation fit.
        validating: bool,
    },
    /// A family is done.
    FamilyDone {
        /// The family.
        family: &'a FamilyFit,
        /// Seconds.
        secs: f64,
    },
}

/// One fitted family.
#[derive(Debug, Clone)]
pub struct FamilyFit {
    /// The family (its quantity, name and sweeps).
    pub stage: Stage,
    /// Index of the run it was fitted on.
    pub run: usize,
    /// The fit (stage reports with their hold-out quality merged in, conditions).
    pub fit: PureFit,
}

/// The result of [`fit_runs`].
#[derive(Debug, Clone)]
pub struct StagedFit {
    /// The fitted model, ranges set from all the data.
    pub model: MagicFormula,
    /// The families in the order fitted.
    pub families: Vec<FamilyFit>,
}

/// Why the staged fit could not run.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum StagedError {
    /// A family name that is not a [`Stage`].
    #[error("unknown or not yet supported stage {0:?}; supported: fy0, mz0, mx, fx0, my, fx, fy, mz")]
    UnknownStage(String),
    /// A family asked for by name that the data cannot support.
    #[error("stage {stage}: {why}")]
    Unsupported {
        /// The family.
        stage: String,
        /// Why.
        why: String,
    },
    /// Too few samples for a family.
    #[error("stage {stage}: too little data ({why})")]
    TooLittleData {
        /// The family.
        stage: String,
        /// What is missing.
        why: String,
    },
    /// No family could be fitted.
    #[error("nothing to fit: the data has no slip-angle or slip-ratio sweeps")]
    Nothing,
    /// The loads of a run's sweeps are no loads (zero or negative in most samples).
    #[error("{run}: Fz is zero or negative in {bad} of {samples} samples on its sweeps, and nothing can be fitted on them: loads are positive in ISO-W, so the sign convention is likely wrong (--convention sae for TTC and SAE data)")]
    NoLoads {
        /// The run.
        run: String,
        /// Samples with Fz <= 0.
        bad: usize,
        /// Samples on the sweeps.
        samples: usize,
    },
}

/// Why a run gives a family too few samples: the channel it lacks, or loads of the wrong sign
/// (SAE data read as ISO-W, or the other way), or too few samples on its sweeps.
fn missing(stage: Stage, run: &Run) -> String {
    let needed = match stage {
        Stage::Fy0 | Stage::Fy => [Signal::Fy, Signal::SlipAngle],
        Stage::Mz0 | Stage::Mz => [Signal::Mz, Signal::SlipAngle],
        Stage::Mx => [Signal::Mx, Signal::SlipAngle],
        Stage::Fx0 | Stage::Fx => [Signal::Fx, Signal::SlipRatio],
        Stage::My => [Signal::My, Signal::SlipRatio],
    };
    for s in [Signal::Fz].iter().chain(&needed) {
        if !run.signal(*s).is_some_and(|v| v.iter().any(|x| x.is_finite())) {
            return format!("the data has no {s:?} channel");
        }
    }
    if let Some(fz) = run.signal(Signal::Fz) {
        let negative = fz.iter().filter(|v| **v < 0.0).count();
        if 2 * negative > fz.len() {
            return format!(
                "Fz is negative in {negative} of {} samples: is the sign convention right (--convention)?",
                fz.len()
            );
        }
    }
    "fewer than 50 samples on its sweeps".into()
}

/// The template with its unloaded radius: the options', else (without a template of the
/// user's) the loaded radius of the data extrapolated to zero load, telling `on` which.
fn with_unloaded_radius(
    template: &MagicFormula,
    runs: &[(String, &Run, &Segmentation)],
    o: &FitOptions,
    on: &mut dyn FnMut(Event),
) -> MagicFormula {
    let mut model = template.clone();
    if let Some(r0) = o.unloaded_radius {
        model.params.UNLOADED_RADIUS = r0;
    } else if !o.template_given {
        let all: Vec<&Run> = runs.iter().map(|(_, r, _)| *r).collect();
        match unloaded_radius_from_data(&all) {
            Some(r0) => {
                model.params.UNLOADED_RADIUS = r0;
                on(Event::Warning(format!(
                    "unloaded radius {r0:.4} m from the loaded radius extrapolated to zero load"
                )));
            }
            None => on(Event::Warning(format!(
                "no usable loaded-radius channel; unloaded radius {} m is the default (give the unloaded radius)",
                model.params.UNLOADED_RADIUS
            ))),
        }
    }
    model
}

/// The run a family is fitted on (the one with the most sweeps of its kind), or None when the
/// data cannot support it and it was not asked for by name (an error when it was).
fn family_run(stage: Stage, runs: &[(String, &Run, &Segmentation)], asked: bool) -> Result<Option<usize>, StagedError> {
    let (which, swept, name) = (stage.quantity(), stage.swept(), stage.name());
    let unsupported = |stage: &str, why: String| StagedError::Unsupported {
        stage: stage.to_string(),
        why,
    };
    let moment = match which {
        PureForce::Mz0 | PureForce::Mz => Some((Signal::Mz, "aligning")),
        PureForce::Mx => Some((Signal::Mx, "overturning")),
        PureForce::My => Some((Signal::My, "rolling-resistance")),
        _ => None,
    };
    if let Some((signal, what)) = moment {
        // a channel of NaN only (a model without that moment made the data) is no channel
        if !runs
            .iter()
            .any(|(_, r, _)| r.signal(signal).is_some_and(|v| v.iter().any(|x| x.is_finite())))
        {
            if asked {
                return Err(unsupported(name, format!("no {what}-moment channel in the data")));
            }
            return Ok(None);
        }
    }
    let Some((run_index, (_, _, seg))) = runs
        .iter()
        .enumerate()
        .max_by_key(|(_, (_, _, seg))| seg.segments.iter().filter(|s| s.swept == swept).count())
    else {
        return Ok(None);
    };
    let combined = matches!(which, PureForce::Fx | PureForce::Fy | PureForce::Mz);
    // combined slip needs slip-ratio sweeps at a slip angle
    let usable = |s: &kingpin_data::segment::Segment| s.swept == swept && (!combined || s.fixed_slip.abs() > 0.5f64.to_radians());
    if !seg.segments.iter().any(usable) {
        if asked {
            return Err(unsupported(
                name,
                format!("no {swept:?} sweeps{} in the data", if combined { " at a slip angle" } else { "" }),
            ));
        }
        return Ok(None);
    }
    Ok(Some(run_index))
}

/// One family's fit on its run (with the nominal values set from the data when
/// `set_nominal`), and with a hold-out its validation fit, whose quality is merged into the
/// stage reports.
fn fit_family(
    stage: Stage,
    run_name: &str,
    run: &Run,
    seg: &Segmentation,
    sweeps: &[SweepFit],
    model: &MagicFormula,
    o: &FitOptions,
    set_nominal: bool,
    on: &mut dyn FnMut(Event),
) -> Result<PureFit, StagedError> {
    let (which, name) = (stage.quantity(), stage.name());
    let fo = FitOptions {
        stages: Vec::new(),
        set_nominal,
        holdout: None,
        ..o.clone()
    };
    let lv = &seg.levels;
    let subs = 1
        + u64::from(lv.load_n.len() > 1)
        + u64::from(lv.inclination_rad.iter().any(|g| g.abs() > 0.2f64.to_radians()))
        + u64::from(lv.pressure_pa.len() > 1);
    on(Event::FamilyStart {
        name,
        run: run_name,
        subs: subs * if o.holdout.is_some() { 2 } else { 1 },
    });
    // (the observer is called from inside the fit; events are forwarded through a cell)
    let on_cell = std::cell::RefCell::new(&mut *on);
    let sub = |validating: bool| {
        let on_cell = &on_cell;
        move |stage: &str| {
            if let Ok(mut f) = on_cell.try_borrow_mut() {
                f(Event::SubStage { name: stage, validating });
            }
        }
    };
    let mut fit = fit_pure_observed(which, run, seg, sweeps, model, &fo, &sub(false)).ok_or_else(|| StagedError::TooLittleData {
        stage: name.into(),
        why: missing(stage, run),
    })?;
    if let Some(k) = o.holdout {
        // the validation fit: same start, about one sweep in k left out
        let v = fit_pure_observed(
            which,
            run,
            seg,
            sweeps,
            model,
            &FitOptions {
                holdout: Some(k),
                ..fo.clone()
            },
            &sub(true),
        );
        for (s, vs) in fit.stages.iter_mut().zip(v.iter().flat_map(|v| v.stages.iter())) {
            if s.name == vs.name {
                s.holdout = vs.holdout;
                s.holdout_samples = vs.holdout_samples;
            }
        }
        if let Some(v) = &v {
            fit.holdout_conditions.clone_from(&v.holdout_conditions);
        }
    }
    Ok(fit)
}

/// The staged fit of `runs` (name, run, segmentation) from `template` (see the module docs).
pub fn fit_runs(
    runs: &[(String, &Run, &Segmentation)],
    template: &MagicFormula,
    o: &FitOptions,
    on: &mut dyn FnMut(Event),
) -> Result<StagedFit, StagedError> {
    // loads that are no loads (SAE data read as ISO-W, or a unit off) fit every stage on
    // nothing: refuse them first, naming the cause
    for (name, run, seg) in runs {
        if let Some(fz) = run.signal(Signal::Fz) {
            let swept: Vec<f64> = seg.segments.iter().flat_map(|s| fz[s.start..s.end].iter().copied()).collect();
            let bad = swept.iter().filter(|v| !(**v > 0.0)).count();
            if !swept.is_empty() && 2 * bad > swept.len() {
                return Err(StagedError::NoLoads {
                    run: name.clone(),
                    bad,
                    samples: swept.len(),
                });
            }
        }
    }
    let mut model = with_unloaded_radius(template, runs, o, on);
    let asked = !o.stages.is_empty();
    let want = |s: Stage| !asked || o.stages.contains(&s);
    let mut families: Vec<FamilyFit> = Vec::new();
    let mut sweep_cache: Vec<Option<Vec<SweepFit>>> = vec![None; runs.len()];
    let mut nominal_set = false;
    for stage in Stage::ALL {
        if !want(stage) {
            continue;
        }
        let (which, name) = (stage.quantity(), stage.name());
        let run_index = match family_run(stage, runs, asked)? {
            Some(i) => i,
            None => continue,
        };
        let (run_name, run, seg) = &runs[run_index];
        // (the sweep curve fits of a run are made once, for all its stages)
        if sweep_cache[run_index].is_none() {
            let t0 = std::time::Instant::now();
            sweep_cache[run_index] = Some(fit_sweeps(run, seg, None, true));
            on(Event::Sweeps {
                run: run_name,
                secs: t0.elapsed().as_secs_f64(),
            });
        }
        let sweeps = sweep_cache[run_index].as_deref().unwrap_or(&[]);
        let fitted = |k: Stage| families.iter().any(|f| f.stage == k);
        if matches!(which, PureForce::Mz0 | PureForce::Mx | PureForce::Fy | PureForce::Mz) && !fitted(Stage::Fy0) && !o.template_given {
            on(Event::Warning(format!(
                "stage {name} rests on Fy0, which is not fitted here (no slip-angle sweeps, no template): MF defaults"
            )));
        }
        if matches!(which, PureForce::My | PureForce::Fx) && !fitted(Stage::Fx0) && !o.template_given {
            on(Event::Warning(format!(
                "stage {name} rests on Fx0, which is not fitted here (no template): MF defaults"
            )));
        }
        let t0 = std::time::Instant::now();
        let fit = fit_family(stage, run_name, run, seg, sweeps, &model, o, !nominal_set, on)?;
        nominal_set = true;
        model = fit.model.clone();
        families.push(FamilyFit {
            stage,
            run: run_index,
            fit,
        });
        if let Some(f) = families.last() {
            on(Event::FamilyDone {
                family: f,
                secs: t0.elapsed().as_secs_f64(),
            });
        }
    }
    if families.is_empty() {
        return Err(StagedError::Nothing);
    }
    let all: Vec<(&Run, &Segmentation)> = runs.iter().map(|(_, r, s)| (*r, *s)).collect();
    set_ranges_from_sweeps(&mut model, &all);
    let fitted: Vec<PureForce> = families.iter().map(|f| f.stage.quantity()).collect();
    let before = model.clone();
    for (which, w) in hold_curvature(&mut model, &fitted) {
        // the family's R^2 on its run's samples, before and after
        let r2 = families.iter().find(|f| f.stage.quantity() == which).map(|f| {
            let (_, run, seg) = &runs[f.run];
            let samples: Vec<crate::mf::Sample> = crate::mf::pure_samples(run, seg, which, 1).into_iter().map(|(_, s)| s).collect();
            let o = kingpin_mf::MfOptions {
                combined: false,
                limits: true,
                ..kingpin_mf::MfOptions::default()
            };
            let ys: Vec<f64> = samples.iter().map(|s| s.y).collect();
            let q = |m: &MagicFormula| crate::curve::quality(&ys, |i| m.pure_force(which, &samples[i].op, &o, None).0).r2;
            (q(&before), q(&model), samples.len())
        });
        on(Event::Warning(match r2 {
            Some((a, b, n)) => format!("{w} (R^2 {a:.5} -> {b:.5} on its {n} samples)"),
            None => w,
        }));
    }
    Ok(StagedFit { model, families })
}
