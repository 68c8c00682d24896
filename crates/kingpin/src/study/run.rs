//! The run: every step of the chain from one study file, in memory, to a typed outcome.

use super::spec::*;
use crate::characteristics::{rank, Criterion, Ranked};
use crate::doe::Evaluated;
use crate::error::{bail, Context, Error, Result};
use crate::fit::{DataRun, FitJob};
use kingpin_analysis::characteristics::{characteristics, Characteristics, Spec};
use kingpin_steer::analysis::{analyse, SteerReport};
use kingpin_steer::eps::EpsPoint;
use kingpin_steer::loads::Shaft;
use kingpin_steer::manoeuvre::{turn_chain, ChainPoint, Pace};
use kingpin_steer::vehicle::Vehicle;
use kingpin_tire::TireModel;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// What the study tells its caller as it goes.
pub enum StudyEvent<'a> {
    /// Step `n` of 9 starts.
    Step {
        /// Its number.
        n: usize,
        /// What it does.
        name: &'static str,
    },
    /// The step that started last is done.
    Done {
        /// Seconds it took.
        secs: f64,
    },
    /// A line of information inside a step.
    Note(String),
    /// The fit of a tyre given as data.
    Fit(crate::fit::Progress<'a>),
}

/// The whole chain from one study file.
pub struct Study {
    /// The study file.
    pub file: PathBuf,
    /// Its contents.
    pub spec: StudyFile,
    /// The vehicle file.
    pub vehicle_file: PathBuf,
    /// Each tyre's file (the fitted `.tir` for a tyre of data).
    pub tyre_files: Vec<PathBuf>,
    /// The tyres' characteristics.
    pub chars: Vec<Characteristics>,
    /// The reference load of the choice \[N\].
    pub load: f64,
    /// The ranking weights.
    pub weights: Vec<(Criterion, f64)>,
    /// The tyres, best first.
    pub ranked: Vec<Ranked>,
    /// The DOE on the chosen tyre.
    pub doe: Option<Evaluated>,
    /// The vehicle with the chosen tyre.
    pub vehicle: Vehicle,
    /// Its steering analyses.
    pub steering: SteerReport,
    /// The torque chain at the tightest radius held at 90 % of the peak.
    pub chain: ChainPoint,
    /// The EPS map.
    pub eps: Vec<EpsPoint>,
    /// The chosen tyre's model.
    pub chosen_model: Arc<dyn TireModel>,
    /// The warnings of every step (also told to the progress as they came).
    pub warnings: Vec<String>,
    /// Each tyre's fit, stage by stage (empty for a tyre given as a property file).
    pub fits: Vec<Vec<kingpin_fit::mf::StageReport>>,
}

/// Runs `f` as step `n`, telling `on` when it starts and ends, naming it on error.
pub(super) fn step<T>(
    n: usize,
    name: &'static str,
    what: &Path,
    on: &mut dyn FnMut(StudyEvent),
    f: impl FnOnce(&mut dyn FnMut(StudyEvent)) -> Result<T>,
) -> Result<T> {
    on(StudyEvent::Step { n, name });
    let t0 = std::time::Instant::now();
    let r = f(on).with_context(|| format!("step {n} ({name}) of {}", what.display()))?;
    on(StudyEvent::Done {
        secs: t0.elapsed().as_secs_f64(),
    });
    Ok(r)
}

/// A file-name-safe label.
pub(super) fn slug(name: &str) -> String {
    name.replace(|c: char| !c.is_ascii_alphanumeric(), "_")
}

impl Study {
    /// Read the study file.
    pub fn read(path: &Path) -> Result<StudyFile> {
        let s: StudyFile = crate::files::read_toml(path)?;
        if s.tyre.len() < 2 {
            bail!("{}: a study compares two or more [[tyre]]s", path.display());
        }
        s.check().map_err(|e| Error::invalid(format!("{}: {e}", path.display())))?;
        Ok(s)
    }

    /// Run steps 1 to 8 of the study in `path`; the fitted tyres and virtual runs are written
    /// into `out_dir`, where the report goes.
    pub fn run(path: &Path, out_dir: &Path, checks: crate::tyre::Checks, on: &mut dyn FnMut(StudyEvent)) -> Result<Study> {
        let warnings = std::cell::RefCell::new(Vec::new());
        let mut on = |e: StudyEvent| {
            if let StudyEvent::Note(n) = &e {
                if let Some(w) = n.strip_prefix("warning: ") {
                    warnings.borrow_mut().push(w.to_string());
                }
            }
            on(e);
        };
        let mut study = Study::run_steps(path, out_dir, checks, &mut on)?;
        study.warnings = warnings.take();
        Ok(study)
    }

    pub(super) fn run_steps(path: &Path, out_dir: &Path, checks: crate::tyre::Checks, on: &mut dyn FnMut(StudyEvent)) -> Result<Study> {
        let s = Study::read(path)?;
        let base = path.parent().unwrap_or(Path::new(".")).to_path_buf();
        let rel = |p: &Path| crate::tyre::relative_to(&base, p);
        guard_outputs(&s, path, out_dir, &rel)?;
        let weights = selection_weights(&s.selection, path)?;
        // 1-2: read and fit the tyres that come as data, load the others
        let tyres: Vec<(PathBuf, Box<dyn TireModel>, Vec<kingpin_fit::mf::StageReport>)> =
            step(1, "read, segment and fit the tyres given as test data", path, on, |on| {
                s.tyre.iter().map(|t| tyre_of(t, &rel, out_dir, checks, on)).collect()
            })?;
        let mut tyre_files = Vec::new();
        let mut models: Vec<Box<dyn TireModel>> = Vec::new();
        let mut fits = Vec::new();
        for (f, m, st) in tyres {
            tyre_files.push(f);
            models.push(m);
            fits.push(st);
        }
        on(StudyEvent::Note(format!(
            "[2/9] tyres: {}",
            tyre_files.iter().map(|f| f.display().to_string()).collect::<Vec<_>>().join(", ")
        )));
        // 3: characteristics, comparison, choice
        let load = s.selection.load_n.unwrap_or_else(|| models[0].nominal_load());
        for (t, m) in s.tyre.iter().zip(&models) {
            if let Some(v) = m.validity() {
                if load > 1.5 * v.load.1 || load < 0.5 * v.load.0 {
                    on(StudyEvent::Note(format!(
                        "warning: tyre {}: the choice's load {load:.0} N lies far outside its FZMIN..FZMAX ({:.0} to {:.0} N): its numbers there are extrapolated",
                        t.name, v.load.0, v.load.1
                    )));
                }
            }
        }
        let (chars, ranked) = step(3, "characteristics, comparison and the choice of tyre", path, on, |_| {
            let spec = Spec::for_model(models[0].as_ref());
            // each tyre under the study's name for it: short, and the same in every legend
            let chars = models
                .iter()
                .zip(&s.tyre)
                .map(|(m, t)| {
                    let mut c = characteristics(m.as_ref(), &spec)?;
                    c.name = t.name.clone();
                    Ok(c)
                })
                .collect::<Result<Vec<_>>>()?;
            let ranked = rank(&chars, load, &weights);
            Ok((chars, ranked))
        })?;
        for r in ranked.iter().filter(|r| !r.not_a_number.is_empty()) {
            on(StudyEvent::Note(format!(
                "warning: tyre {} is not ranked: {} not a number at Fz = {load:.0} N",
                s.tyre[r.index].name,
                r.missing()
            )));
        }
        if ranked[0].score.is_nan() {
            bail!(
                "{}: no tyre can be ranked at Fz = {load:.0} N (each has a weighted criterion that is not a number)",
                path.display()
            );
        }
        let chosen = ranked[0].index;
        let mut models = models;
        let chosen_model: Arc<dyn TireModel> = Arc::from(models.swap_remove(chosen));
        on(StudyEvent::Note(format!(
            "      chosen: {} (score {:.4})",
            s.tyre[chosen].name, ranked[0].score
        )));
        if let Some(t) = crate::characteristics::tie_note(&ranked) {
            on(StudyEvent::Note(format!("warning: {t}")));
        }
        let doe = match &s.doe {
            Some(d) => Some(step(4, "design of experiments on the chosen tyre", path, on, |on| {
                let e = crate::doe::evaluate(&rel(&d.file), Some(Arc::clone(&chosen_model)), checks, &|_, _| {})?;
                for w in &e.warnings {
                    on(StudyEvent::Note(format!("warning: {w}")));
                }
                Ok(e)
            })?),
            None => {
                on(StudyEvent::Note("[4/9] design of experiments: no [doe] in the study".into()));
                None
            }
        };
        // 5-6: vehicle with the chosen tyre: transfer, peak Ay, Ackermann, static toe
        let vehicle_file = rel(&s.vehicle);
        let mut v = crate::steer::read_vehicle(&vehicle_file)?;
        v.require(&vehicle_file.display().to_string(), "a study")?;
        let tyre = chosen_model.as_ref();
        let sr = step(
            5,
            "load transfer, peak lateral acceleration, Ackermann and static toe",
            path,
            on,
            |_| Ok(analyse(&v, tyre)?),
        )?;
        on(StudyEvent::Note(format!("[6/9] toe need over {} radii", sr.toe.len())));
        if let Some(c) = &s.column {
            v.shaft = Some(Shaft {
                outer_diameter: c.outer_diameter_mm * 1e-3,
                inner_diameter: c.inner_diameter_mm * 1e-3,
                yield_stress: c.yield_mpa * 1e6,
            });
        }
        // 7: steering loads in the tightest turn held at 90 % of the peak
        let chain = step(7, "steering loads and column torque with stress", path, on, |_| {
            tightest_turn(&v, tyre, &sr)
        })?;
        // 8: EPS resistant torque with the linear model of the chosen tyre
        let eps = step(8, "EPS resistant torque", path, on, |_| eps_map(&v, tyre, s.eps.as_ref()))?;
        Ok(Study {
            file: path.to_path_buf(),
            spec: s,
            vehicle_file,
            tyre_files,
            chars,
            load,
            weights,
            ranked,
            doe,
            vehicle: v,
            steering: sr,
            chain,
            eps,
            chosen_model,
            warnings: Vec::new(),
            fits,
        })
    }
}

/// Before any work: the report folder can be written, every tyre has its own name (and so its
/// own fitted `.tir` and virtual run), and nothing the study writes is one of its inputs.
pub(super) fn guard_outputs(s: &StudyFile, path: &Path, out_dir: &Path, rel: &dyn Fn(&Path) -> PathBuf) -> Result<()> {
    for (k, a) in s.tyre.iter().enumerate() {
        if let Some(b) = s.tyre[k + 1..].iter().find(|b| slug(&b.name) == slug(&a.name)) {
            bail!(
                "{}: tyres \"{}\" and \"{}\" would write the same files ({}.tir): give them different names",
                path.display(),
                a.name,
                b.name,
                slug(&a.name)
            );
        }
    }
    let mut inputs: Vec<PathBuf> = vec![path.to_path_buf(), rel(&s.vehicle)];
    inputs.extend(s.doe.iter().map(|d| rel(&d.file)));
    for t in &s.tyre {
        inputs.extend(t.tir.iter().chain(&t.synth).chain(&t.data).map(|f| rel(f)));
    }
    // every file it names is there, before the first fit
    if let Some(missing) = inputs.iter().find(|i| !i.is_file()) {
        bail!(
            "{}: {} is not a file (named in the study; paths are relative to the study file's folder)",
            path.display(),
            missing.display()
        );
    }
    let mut outputs = Vec::new();
    for t in s.tyre.iter().filter(|t| t.tir.is_none()) {
        outputs.push(out_dir.join(format!("{}.tir", slug(&t.name))));
        if t.synth.is_some() {
            outputs.push(out_dir.join(format!("{}_virtual.dat", slug(&t.name))));
        }
    }
    let outs: Vec<&Path> = outputs.iter().map(|p| p.as_path()).collect();
    let ins: Vec<&Path> = inputs.iter().map(|p| p.as_path()).collect();
    crate::files::check_folder(out_dir, &ins)?;
    crate::files::refuse_overwrite(&outs, &ins)
}

/// One `[[tyre]]`: its file and model; a tyre of data (or of virtual data) is fitted in memory
/// and its `.tir` written into `out_dir`.
pub(super) fn tyre_of(
    t: &TireEntry,
    rel: &dyn Fn(&Path) -> PathBuf,
    out_dir: &Path,
    checks: crate::tyre::Checks,
    on: &mut dyn FnMut(StudyEvent),
) -> Result<(PathBuf, Box<dyn TireModel>, Vec<kingpin_fit::mf::StageReport>)> {
    let mut load = |f: &Path| -> Result<Box<dyn TireModel>> {
        let (m, warnings) = crate::tyre::load_model(f, checks)?;
        for w in warnings {
            on(StudyEvent::Note(format!("warning: {w}")));
        }
        Ok(m)
    };
    let runs: Vec<DataRun> = match (&t.tir, &t.synth, t.data.is_empty()) {
        (Some(f), None, true) => {
            let f = rel(f);
            let m = load(&f)?;
            return Ok((f, m, Vec::new()));
        }
        (None, Some(src), true) => {
            let src = rel(src);
            let model = load(&src)?;
            let run = virtual_run(model.as_ref())?;
            let out = out_dir.join(format!("{}_virtual.dat", slug(&t.name)));
            kingpin_data::io::write(&run, &out, None)?;
            on(StudyEvent::Note(format!(
                "      {}: virtual cornering run of {} ({} samples)",
                t.name,
                src.display(),
                run.len()
            )));
            let segments = kingpin_data::segment::segment(&run, &kingpin_data::segment::SegmentOptions::default());
            vec![DataRun { path: out, run, segments }]
        }
        (None, None, false) => {
            let files: Vec<PathBuf> = t.data.iter().map(|d| rel(d)).collect();
            crate::fit::read_runs(&files, &Default::default(), false, &mut |p| on(StudyEvent::Fit(p)))?
        }
        (_, Some(_), _) => bail!("tyre {}: give one of tir, data or synth", t.name),
        _ => bail!("tyre {}: give one of tir = \"...\", data = [...] or synth = \"...\"", t.name),
    };
    let job = FitJob::default();
    let mut fitted = crate::fit::fit_runs(runs, crate::fit::template(&job)?, false, &job, &mut |p| on(StudyEvent::Fit(p)))?;
    let out = out_dir.join(format!("{}.tir", slug(&t.name)));
    crate::files::write_atomic(&out, fitted.model.to_tir().as_bytes())?;
    fitted.model.source = Some(out.clone());
    on(StudyEvent::Note(format!(
        "written {} ({}; tir check: {})",
        out.display(),
        fitted.model.version,
        if fitted.check.usable() { "usable" } else { "UNUSABLE" }
    )));
    if !fitted.check.usable() {
        bail!("tyre {}: the fitted file is not usable", t.name);
    }
    let stages = fitted.stage_reports().into_iter().map(|(_, st)| st).collect();
    Ok((out, Box::new(fitted.model), stages))
}

/// A virtual cornering run of a model: 0.5, 1 and 1.5 x its nominal load, 0 and 2 deg,
/// 0.85, 1 and 1.15 x its nominal pressure.
pub(super) fn virtual_run(model: &dyn TireModel) -> Result<kingpin_data::Run> {
    let f0 = model.nominal_load();
    let p0 = model.nominal_pressure().unwrap_or(0.0);
    let pressures = if p0 > 0.0 { vec![0.85 * p0, p0, 1.15 * p0] } else { vec![0.0] };
    let proto = kingpin_data::synth::Protocol::cornering(vec![0.5 * f0, f0, 1.5 * f0], pressures, vec![0.0, 2f64.to_radians()]);
    Ok(kingpin_data::synth::generate(model, &proto)?)
}

/// The ranking weights: the defaults with the study's `[selection] weights`.
pub(super) fn selection_weights(sel: &Selection, path: &Path) -> Result<Vec<(Criterion, f64)>> {
    let mut weights: Vec<(Criterion, f64)> = Criterion::ALL.iter().map(|c| (*c, c.default_weight())).collect();
    for (k, v) in &sel.weights {
        let c = Criterion::from_key(k).with_context(|| format!("{}: unknown criterion '{k}' in [selection] weights", path.display()))?;
        if let Some(e) = weights.iter_mut().find(|(x, _)| *x == c) {
            e.1 = *v;
        }
    }
    Ok(weights)
}

/// The steady-state turn at the smallest radius of the range the linkage holds at 90 % of the
/// peak lateral acceleration (the smaller of the two forms'), through the torque chain.
pub(super) fn tightest_turn(v: &Vehicle, tyre: &dyn TireModel, sr: &SteerReport) -> Result<ChainPoint> {
    let ay = 0.9 * sr.peak_ay.0.min(sr.peak_ay_milliken.ay);
    let mut last = None;
    for r in sr.toe.iter().map(|t| t.need.radius) {
        match turn_chain(v, tyre, &[r], Pace::LateralAcceleration(ay)) {
            Ok(p) => return p.into_iter().next().context("no point"),
            Err(e) => last = Some(e),
        }
    }
    Err(last.map_or_else(|| Error::invalid("no radius range"), Error::from))
}

/// The EPS map with the linear model of the chosen tyre, steering-wheel angles in 10 deg steps.
pub(super) fn eps_map(v: &Vehicle, tyre: &dyn TireModel, e: Option<&EpsSpec>) -> Result<Vec<EpsPoint>> {
    let speeds: Vec<f64> = e
        .map_or_else(eps_speeds, |e| e.speeds_kph.clone())
        .iter()
        .map(|v| v / 3.6)
        .collect();
    let steer_max = e.map_or_else(eps_steer, |e| e.steer_max_deg);
    let lin = kingpin_steer::linear::LinearTire::seed_003(tyre)?;
    let n = (steer_max / 10.0).ceil() as i64;
    let angles: Vec<f64> = (0..=n).map(|k| (k as f64 * 10.0).min(steer_max) / DEG).collect();
    Ok(kingpin_steer::eps::eps_map(v, &lin, &speeds, &angles)?)
}

impl Study {
    /// The chosen tyre's label.
    pub fn chosen(&self) -> &str {
        &self.spec.tyre[self.ranked[0].index].name
    }

    pub(super) fn best_eps(&self) -> f64 {
        self.eps.iter().fold(0.0f64, |m, p| m.max(p.wheel_torque.abs()))
    }
}
