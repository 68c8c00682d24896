//! The whole staged Magic Formula fit of one or more test runs, as `kingpin fit`, the study
//! and the Python bindings run it: the families in order (Fy0, Mz0, Mx on the slip-angle
//! sweeps; Fx0, My, combined Fx, Fy, Mz on the slip-ratio sweeps), each on the run with the most
//! sweeps of its kind, each starting from the model the previous ones left; FNOMIN, NOMPRES and
//! LONGVL from the first family's data; R0 from the loaded radius when no template gives it; the
//! validity ranges from all the data at the end.
//!
//! What each family fits is [`crate::mf`]'s; this module only decides which families the data
//! supports, in which order, on which run, and reports progress through [`Event`]s.

use crate::mf::{fit_pure_observed, set_ranges_from_data, unloaded_radius_from_data, FitOptions, PureFit};
use crate::sweep::{fit_sweeps, SweepFit};
use kingpin_data::segment::{Segmentation, Swept};
use kingpin_data::{Run, Signal};
use kingpin_mf::{MagicFormula, PureForce};

/// The families in the order they are fitted, with their names and the sweeps they use.
pub const FAMILIES: [(PureForce, Swept, &str); 8] = [
    (PureForce::Fy0, Swept::SlipAngle, "fy0"),
    (PureForce::Mz0, Swept::SlipAngle, "mz0"),
    (PureForce::Mx, Swept::SlipAngle, "mx"),
    (PureForce::Fx0, Swept::SlipRatio, "fx0"),
    (PureForce::My, Swept::SlipRatio, "my"),
    (PureForce::Fx, Swept::SlipRatio, "fx"),
    (PureForce::Fy, Swept::SlipRatio, "fy"),
    (PureForce::Mz, Swept::SlipRatio, "mz"),
];

/// How to run the staged fit.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StagedOptions {
    /// Families to fit by name (see [`FAMILIES`]); empty: every family the data supports. A
    /// family asked for by name that the data cannot support is an error.
    pub stages: Vec<String>,
    /// Unloaded radius R0 \[m\]; None: the template's if `template_given`, else from the data.
    pub unloaded_radius: Option<f64>,
    /// The template is the user's (its R0 and coefficients count).
    pub template_given: bool,
    /// FNOMIN \[N\] instead of the median load level.
    pub nominal_load: Option<f64>,
    /// NOMPRES \[Pa\] instead of the median pressure level.
    pub nominal_pressure: Option<f64>,
    /// Validate each family on held-out sweeps: a second fit leaves about one sweep in k out.
    pub holdout: Option<usize>,
    /// Seed of the held-out choice and the multistart.
    pub seed: u64,
    /// Start points of each family's first stage.
    pub starts: usize,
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
    /// Which quantity.
    pub which: PureForce,
    /// Its name.
    pub name: &'static str,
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
    /// A family name not in [`FAMILIES`].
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
    #[error("stage {0}: too little data")]
    TooLittleData(String),
    /// No family could be fitted.
    #[error("nothing to fit: the data has no slip-angle or slip-ratio sweeps")]
    Nothing,
}

/// The staged fit of `runs` (name, run, segmentation) from `template` (see the module docs).
pub fn fit_runs(
    runs: &[(String, &Run, &Segmentation)],
    template: &MagicFormula,
    o: &StagedOptions,
    on: &mut dyn FnMut(Event),
) -> Result<StagedFit, StagedError> {
    if let Some(bad) = o
        .stages
        .iter()
        .find(|s| !FAMILIES.iter().any(|(_, _, k)| k.eq_ignore_ascii_case(s)))
    {
        return Err(StagedError::UnknownStage(bad.clone()));
    }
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
    let asked = !o.stages.is_empty();
    let want = |s: &str| !asked || o.stages.iter().any(|x| x.eq_ignore_ascii_case(s));
    let unsupported = |stage: &str, why: String| StagedError::Unsupported {
        stage: stage.to_string(),
        why,
    };
    let mut families: Vec<FamilyFit> = Vec::new();
    let mut sweep_cache: Vec<Option<Vec<SweepFit>>> = vec![None; runs.len()];
    let mut nominal_set = false;
    for (which, swept, name) in FAMILIES {
        if !want(name) {
            continue;
        }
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
                continue;
            }
        }
        let Some((run_index, (run_name, run, seg))) = runs
            .iter()
            .enumerate()
            .max_by_key(|(_, (_, _, seg))| seg.segments.iter().filter(|s| s.swept == swept).count())
        else {
            continue;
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
            continue;
        }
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
        let fitted = |k: &str| families.iter().any(|f| f.name == k);
        if matches!(which, PureForce::Mz0 | PureForce::Mx | PureForce::Fy | PureForce::Mz) && !fitted("fy0") && !o.template_given {
            on(Event::Warning(format!(
                "stage {name} rests on Fy0, which is not fitted here (no slip-angle sweeps, no template): MF defaults"
            )));
        }
        if matches!(which, PureForce::My | PureForce::Fx) && !fitted("fx0") && !o.template_given {
            on(Event::Warning(format!(
                "stage {name} rests on Fx0, which is not fitted here (no template): MF defaults"
            )));
        }
        let fo = FitOptions {
            set_nominal: !nominal_set,
            nominal_load: o.nominal_load,
            nominal_pressure: o.nominal_pressure,
            holdout_every: None,
            seed: o.seed,
            starts: o.starts,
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
        let t0 = std::time::Instant::now();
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
        let mut fit =
            fit_pure_observed(which, run, seg, sweeps, &model, &fo, &sub(false)).ok_or_else(|| StagedError::TooLittleData(name.into()))?;
        if let Some(k) = o.holdout {
            // the validation fit: same start, about one sweep in k left out
            let v = fit_pure_observed(
                which,
                run,
                seg,
                sweeps,
                &model,
                &FitOptions {
                    holdout_every: Some(k),
                    ..fo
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
        nominal_set = true;
        model = fit.model.clone();
        families.push(FamilyFit {
            which,
            name,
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
    let all: Vec<&Run> = runs.iter().map(|(_, r, _)| *r).collect();
    set_ranges_from_data(&mut model, &all);
    Ok(StagedFit { model, families })
}
