//! The run: test data read, segmented and selected, fitted stage by stage, to a typed outcome (the model and what it was fitted to).

use super::spec::*;
use crate::data::DataOptions;
use crate::error::{bail, Context, Result};
use kingpin_data::segment::{segment, Kind, SegmentOptions, Segmentation, Swept};
use kingpin_data::{Run, Signal};
use kingpin_fit::mf::{FitOptions, StageReport};
use kingpin_fit::staged::{Event, FamilyFit};
use kingpin_mf::{MagicFormula, MfVersion};
use std::path::PathBuf;

/// One data file, read and segmented.
pub struct DataRun {
    /// The file.
    pub path: PathBuf,
    /// Its samples (SI, ISO-W).
    pub run: Run,
    /// Its sweeps and condition levels.
    pub segments: Segmentation,
}

/// What the fit tells its caller as it goes.
pub enum Progress<'a> {
    /// A file was read and segmented in `secs`.
    Read {
        /// The file.
        run: &'a DataRun,
        /// Seconds.
        secs: f64,
    },
    /// A warning (the fit goes on).
    Warning(String),
    /// An event of the staged fit.
    Fit(Event<'a>),
    /// What the fit did not use, and why.
    Note(String),
}

/// A staged Magic Formula fit.
pub struct Fitted {
    /// The fitted tyre, ranges set from all the data.
    pub model: MagicFormula,
    /// The data it was fitted to.
    pub runs: Vec<DataRun>,
    /// The families in the order fitted.
    pub families: Vec<FamilyFit>,
    /// `tir check` of the model.
    pub check: kingpin_mf::check::CheckReport,
    /// The warnings the fit gave.
    pub warnings: Vec<String>,
    /// What it did not use, and why.
    pub notes: Vec<String>,
}

impl Fitted {
    /// Every stage report with the file it was fitted on.
    pub fn stage_reports(&self) -> Vec<(String, StageReport)> {
        self.families
            .iter()
            .flat_map(|fam| {
                let f = self.runs[fam.run].path.display().to_string();
                fam.fit.stages.iter().map(move |s| (f.clone(), s.clone()))
            })
            .collect()
    }
}

/// Apply the job's selection to each run (segments not picked become [`Kind::Excluded`]),
/// saying how many sweeps each leaves out.
pub fn apply_selection(runs: &mut [DataRun], job: &FitJob, on: &mut dyn FnMut(Progress)) -> Result<()> {
    if job.only.is_empty() && job.exclude.is_empty() && job.select.is_none() {
        return Ok(());
    }
    let n = runs.len();
    for (i, r) in runs.iter_mut().enumerate() {
        let sel = selection(job, i, n)?;
        if sel.only.is_empty() && sel.exclude.is_empty() {
            continue;
        }
        let total = r.segments.segments.len();
        let left = r.segments.select(&sel).with_context(|| r.path.display().to_string())?;
        on(Progress::Note(format!(
            "{}: the selection leaves out {left} of {total} sweeps (fitted: {})",
            r.path.display(),
            total - r.segments.segments.iter().filter(|s| s.kind == Kind::Excluded).count()
        )));
    }
    Ok(())
}

/// Read and segment the data files.
pub fn read_runs(files: &[PathBuf], data: &DataOptions, include_warmup: bool, on: &mut dyn FnMut(Progress)) -> Result<Vec<DataRun>> {
    let mut runs = Vec::new();
    for f in files {
        let t0 = std::time::Instant::now();
        let run = crate::data::read(f, data)?;
        let mut seg = segment(&run, &SegmentOptions::default());
        if include_warmup {
            seg.include_warmups();
        }
        for w in crate::data::warnings(f, &run) {
            on(Progress::Warning(w));
        }
        let r = DataRun {
            path: f.clone(),
            run,
            segments: seg,
        };
        on(Progress::Read {
            run: &r,
            secs: t0.elapsed().as_secs_f64(),
        });
        runs.push(r);
    }
    Ok(runs)
}

/// The staged Magic Formula fit of `files` (`job.model` must be a Magic Formula version).
pub fn fit_files(files: &[PathBuf], data: &DataOptions, job: &FitJob, on: &mut dyn FnMut(Progress)) -> Result<Fitted> {
    validate(job)?;
    let template = template(job)?;
    if let Some(t) = &job.template {
        // the template's coefficients start the fit: the reader's warnings are the user's
        for w in &template.warnings {
            on(Progress::Warning(format!("{}: {w}", t.display())));
        }
    }
    let runs = read_runs(files, data, job.include_warmup, on)?;
    fit_runs(runs, template, job.template.is_some(), job, on)
}

/// The template a job starts from: its `.tir`, else the defaults of its version.
pub fn template(job: &FitJob) -> Result<MagicFormula> {
    let want_version = fitted_version(job)?;
    let template = match &job.template {
        Some(t) => crate::tyre::load_mf(t)?,
        None => {
            let fittyp = match want_version {
                MfVersion::Mf62 => 62,
                MfVersion::Mf52 => 6,
                _ => 61,
            };
            MagicFormula::from_tir_str(&format!("[MODEL]\nFITTYP = {fittyp}\n"))?
        }
    };
    same_version(&template, want_version)?;
    Ok(template)
}

/// The Magic Formula version a job fits (an error for `--model poly`).
pub(super) fn fitted_version(job: &FitJob) -> Result<MfVersion> {
    let Some(v) = job.model.version() else {
        bail!("--model poly makes a table of sweeps, not a tyre: use fit::poly_table");
    };
    Ok(v)
}

/// The template must be of the version the job fits.
pub(super) fn same_version(template: &MagicFormula, want: MfVersion) -> Result<()> {
    if template.version != want {
        bail!(
            "the template is {} but --model asks for {want}: pass a template of that version or the matching --model",
            template.version
        );
    }
    Ok(())
}

/// The staged Magic Formula fit of runs in memory, from `template` (see [`template`]);
/// `template_given`: it is the user's (its R0 and coefficients count), not the defaults.
pub fn fit_runs(
    runs: Vec<DataRun>,
    template: MagicFormula,
    template_given: bool,
    job: &FitJob,
    on: &mut dyn FnMut(Progress),
) -> Result<Fitted> {
    validate(job)?;
    let want_version = fitted_version(job)?;
    same_version(&template, want_version)?;
    let mut runs = runs;
    apply_selection(&mut runs, job, on)?;
    for r in &runs {
        crate::data::require_sweeps(&r.path, &r.run, &r.segments)?;
    }
    let mut warnings = Vec::new();
    if want_version == MfVersion::Mf52 {
        for r in &runs {
            if r.segments.levels.pressure_pa.len() > 1 {
                let w = format!(
                    "{} has {} pressure levels but MF 5.2 has no pressure terms: they are fitted as one tyre",
                    r.path.display(),
                    r.segments.levels.pressure_pa.len()
                );
                on(Progress::Warning(w.clone()));
                warnings.push(w);
            }
        }
    }
    let options = FitOptions {
        stages: job.stages.clone(),
        unloaded_radius: job.unloaded_radius,
        template_given,
        set_nominal: true,
        nominal_load: job.nominal_load,
        nominal_pressure: job.nominal_pressure,
        holdout: job.holdout,
        seed: job.seed,
        starts: job.starts,
    };
    let named: Vec<(String, &Run, &Segmentation)> = runs.iter().map(|r| (r.path.display().to_string(), &r.run, &r.segments)).collect();
    let mut fit_warnings = Vec::new();
    let staged = kingpin_fit::staged::fit_runs(&named, &template, &options, &mut |e| {
        if let Event::Warning(w) = &e {
            fit_warnings.push(w.clone());
        }
        on(Progress::Fit(e));
    })?;
    warnings.extend(fit_warnings);
    let poor = below_floor(&staged.families);
    if job.strict && !poor.is_empty() {
        let said: Vec<String> = poor.iter().map(ToString::to_string).collect();
        bail!("{} (--strict refuses a fit below the quality floor)", said.join("; "));
    }
    for p in &poor {
        let w = p.to_string();
        on(Progress::Warning(w.clone()));
        warnings.push(w);
    }
    let mut staged = staged;
    let template_name = match (&job.template, template_given) {
        (Some(t), true) => t.display().to_string(),
        _ => String::new(),
    };
    if !template_given {
        if let Some(n) = size_from_tyre_id(&mut staged.model, &runs) {
            on(Progress::Note(n));
        }
    }
    staged
        .model
        .set_provenance(&provenance(&runs, &staged.families, &poor, template_name));
    let check = kingpin_mf::check::check(&staged.model);
    let notes = unused_sweeps(&runs, &staged.families);
    for n in &notes {
        on(Progress::Note(n.clone()));
    }
    Ok(Fitted {
        model: staged.model,
        runs,
        families: staged.families,
        check,
        warnings,
        notes,
    })
}

/// A tyre size in a test's tyre id, in metres: "16x7.5-10" (outer diameter x section width -
/// rim diameter, inches, as Formula Student tyres are named) or "205/55R16" (width mm / aspect
/// ratio R rim diameter in), and a rim width "7 inch rim". (outer diameter, width, rim
/// diameter, rim width), each where given.
pub(super) fn tyre_size(id: &str) -> Option<(Option<f64>, f64, f64, Option<f64>)> {
    pub(super) const IN: f64 = 0.0254;
    let num = |t: &str| t.trim().parse::<f64>().ok().filter(|v| v.is_finite() && *v > 0.0);
    let rim_width = {
        let low = id.to_ascii_lowercase();
        low.find("inch rim")
            .and_then(|i| low[..i].split_whitespace().last().and_then(num))
            .map(|v| v * IN)
    };
    for word in id.split(|c: char| c.is_whitespace() || c == ',') {
        // 16x7.5-10
        if let Some((d, rest)) = word.split_once(['x', 'X']) {
            if let (Some(d), Some((w, r))) = (num(d), rest.split_once('-')) {
                let r: String = r.chars().take_while(|c| c.is_ascii_digit() || *c == '.').collect();
                if let (Some(w), Some(r)) = (num(w), num(&r)) {
                    if (8.0..=40.0).contains(&d) && w < d && r < d {
                        return Some((Some(d * IN), w * IN, r * IN, rim_width));
                    }
                }
            }
        }
        // 205/55R16
        if let Some((w, rest)) = word.split_once('/') {
            if let (Some(w), Some((ar, r))) = (
                num(w),
                rest.to_ascii_uppercase()
                    .split_once('R')
                    .map(|(a, b)| (a.to_string(), b.to_string())),
            ) {
                let r: String = r.chars().take_while(|c| c.is_ascii_digit() || *c == '.').collect();
                if let (Some(ar), Some(r)) = (num(&ar), num(&r)) {
                    if (100.0..=500.0).contains(&w) && (20.0..=100.0).contains(&ar) {
                        let wm = w * 1e-3;
                        return Some((Some(r * IN + 2.0 * wm * ar / 100.0), wm, r * IN, rim_width));
                    }
                }
            }
        }
    }
    None
}

/// WIDTH, RIM_RADIUS (and RIM_WIDTH) from the data's tyre id where it gives a size (the TTC
/// files' `tireid`), else a note that they are the template's; the message says which.
pub(super) fn size_from_tyre_id(model: &mut MagicFormula, runs: &[DataRun]) -> Option<String> {
    let id = runs.iter().find_map(|r| {
        r.run
            .meta
            .info
            .iter()
            .find(|(k, _)| k.eq_ignore_ascii_case("tireid"))
            .map(|(_, v)| v.clone())
    });
    match id.as_deref().and_then(|id| tyre_size(id).map(|s| (id, s))) {
        Some((id, (_, width, rim, rim_width))) => {
            let m = &mut model.params;
            m.WIDTH = width;
            m.RIM_RADIUS = 0.5 * rim;
            if let Some(rw) = rim_width {
                m.RIM_WIDTH = rw;
            }
            Some(format!(
                "WIDTH {:.4} m, RIM_RADIUS {:.4} m{} from the tyre id '{id}'",
                m.WIDTH,
                m.RIM_RADIUS,
                rim_width.map(|rw| format!(", RIM_WIDTH {rw:.4} m")).unwrap_or_default()
            ))
        }
        None => Some(format!(
            "WIDTH {} m and RIM_RADIUS {} m are the template's: the data names no tyre size (give a --template with this tyre's dimensions)",
            model.params.WIDTH, model.params.RIM_RADIUS
        )),
    }
}

/// A fitted family whose widest stage (most samples) stays below [`QUALITY_FLOOR`].
#[derive(Debug, Clone, PartialEq)]
pub struct BelowFloor {
    /// The family ("mz").
    pub family: String,
    /// R^2 of its widest stage.
    pub r2: f64,
    /// That stage's samples.
    pub samples: usize,
}

impl std::fmt::Display for BelowFloor {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}: R^2 {:.3} on {} samples, below the quality floor {QUALITY_FLOOR}: its coefficients describe the data poorly (fitted, not to be trusted)",
            self.family, self.r2, self.samples
        )
    }
}

/// The families whose widest stage (most samples) stays below [`QUALITY_FLOOR`].
pub fn below_floor(families: &[FamilyFit]) -> Vec<BelowFloor> {
    families
        .iter()
        .filter_map(|f| {
            let widest = f.fit.stages.iter().max_by_key(|s| s.samples)?;
            (widest.quality.r2 < QUALITY_FLOOR).then(|| BelowFloor {
                family: f.stage.name().to_string(),
                r2: widest.quality.r2,
                samples: widest.samples,
            })
        })
        .collect()
}

/// What the written file records of this fit: the families fitted, the template, each data
/// file's name, size and FNV-1a 64 hash (a run held only in memory has size 0 and no hash).
pub(super) fn provenance(
    runs: &[DataRun],
    families: &[FamilyFit],
    poor: &[BelowFloor],
    template: String,
) -> kingpin_mf::provenance::Provenance {
    use kingpin_mf::provenance::{fnv1a64, DataFile, Provenance};
    let mut fitted: Vec<String> = families.iter().map(|f| f.stage.name().to_string()).collect();
    fitted.dedup();
    Provenance {
        fitted,
        below_floor: poor.iter().map(|p| (p.family.clone(), p.r2)).collect(),
        pressures: levels(runs, |l| &l.pressure_pa, |s| s.pressure_pa, 3e3),
        inclinations: levels(runs, |l| &l.inclination_rad, |s| s.inclination_rad, 0.3f64.to_radians()),
        template,
        data: runs
            .iter()
            .map(|r| {
                let (bytes, hash) =
                    std::fs::read(&r.path).map_or((0, String::new()), |b| (b.len() as u64, format!("{:016x}", fnv1a64(&b))));
                DataFile {
                    name: r
                        .path
                        .file_name()
                        .map_or_else(|| r.path.display().to_string(), |n| n.to_string_lossy().into_owned()),
                    bytes,
                    fnv1a64: hash,
                }
            })
            .collect(),
    }
}

/// The condition levels of the sweeps fitted in all `runs` (one list, ascending; a level of
/// the data no fitted sweep lies at, within `tol`, is left out; levels within 0.5 % or 0.05 deg
/// of one another merged).
pub(super) fn levels(
    runs: &[DataRun],
    of: fn(&kingpin_data::segment::Levels) -> &Vec<f64>,
    at: fn(&kingpin_data::segment::Segment) -> f64,
    tol: f64,
) -> Vec<f64> {
    let mut all: Vec<f64> = runs
        .iter()
        .flat_map(|r| {
            of(&r.segments.levels)
                .iter()
                .copied()
                .filter(|x| x.is_finite() && r.segments.segments.iter().any(|s| s.kind.fitted() && (at(s) - x).abs() <= tol))
        })
        .collect();
    all.sort_by(f64::total_cmp);
    let mut out: Vec<f64> = Vec::new();
    for x in all {
        if out
            .last()
            .is_none_or(|l: &f64| (x - l).abs() > (0.005 * l.abs()).max(0.05f64.to_radians()))
        {
            out.push(x);
        }
    }
    out
}

/// The sweeps the fit did not use, and why: warm-ups (unless included), and the sweeps of a
/// family's kind on the runs other than the one it was fitted on (each family is fitted on the
/// run with the most sweeps of its kind).
pub fn unused_sweeps(runs: &[DataRun], families: &[FamilyFit]) -> Vec<String> {
    use kingpin_data::segment::Kind;
    let mut notes = Vec::new();
    for r in runs {
        let warm = r.segments.segments.iter().filter(|s| s.kind == Kind::Warmup).count();
        if warm > 0 {
            notes.push(format!(
                "{}: {warm} warm-up sweeps not used (--include-warmup uses them)",
                r.path.display()
            ));
        }
    }
    for fam in families {
        let swept = fam.stage.swept();
        for (k, r) in runs.iter().enumerate().filter(|(k, _)| *k != fam.run) {
            let n = r.segments.segments.iter().filter(|s| s.swept == swept && s.kind.fitted()).count();
            if n > 0 {
                notes.push(format!(
                    "{}: {n} {swept:?} sweeps not used by {} (fitted on {}, the run with the most; run {k})",
                    r.path.display(),
                    fam.stage.name(),
                    runs[fam.run].path.display()
                ));
            }
        }
    }
    notes
}

/// The per-sweep polynomials of `--model poly` (and each sweep's basic Magic Formula curve) as
/// a CSV table, with the number of sweeps in it.
pub fn poly_table(files: &[PathBuf], data: &DataOptions, job: &FitJob, on: &mut dyn FnMut(Progress)) -> Result<(String, usize)> {
    use std::fmt::Write as _;
    let (order, include_warmup) = (job.order, job.include_warmup);
    if order == 0 || order > 15 {
        bail!("--order must be 1 to 15, got {order}");
    }
    let mut out = String::new();
    let _ = write!(
        out,
        "file,segment,kind,swept,load_N,inclination_rad,pressure_Pa,r2_poly,slope_at_zero_poly,slope_at_zero_magic,B,C,D,E,Sh,Sv,peak,peak_at,shift,scale"
    );
    for i in 0..=order {
        let _ = write!(out, ",t{i}");
    }
    out.push('\n');
    let mut n = 0usize;
    let mut runs = Vec::new();
    for f in files {
        let run = crate::data::read(f, data)?;
        let segments = segment(&run, &SegmentOptions::default());
        runs.push(DataRun {
            path: f.clone(),
            run,
            segments,
        });
    }
    apply_selection(&mut runs, job, on)?;
    for r in &runs {
        let (f, run, seg) = (&r.path, &r.run, &r.segments);
        let sweeps = kingpin_fit::sweep::fit_sweeps(run, seg, Some(order), include_warmup);
        for s in &sweeps {
            let Some(p) = &s.poly else { continue };
            let sg = &seg.segments[s.segment];
            let (xs, ys) = match s.swept {
                Swept::SlipAngle => (run.signal(Signal::SlipAngle), run.signal(Signal::Fy)),
                Swept::SlipRatio => (run.signal(Signal::SlipRatio), run.signal(Signal::Fx)),
            };
            let (Some(xs), Some(ys)) = (xs, ys) else { continue };
            let (x, y) = (&xs[sg.start..sg.end], &ys[sg.start..sg.end]);
            let r2 = kingpin_fit::curve::quality(y, |i| p.eval(x[i])).r2;
            let m = s.magic;
            let _ = write!(
                out,
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                f.display(),
                s.segment,
                // the names inspect --json uses (sweep, slip_angle)
                serde_json::to_value(s.kind)
                    .ok()
                    .and_then(|v| v.as_str().map(str::to_string))
                    .unwrap_or_default(),
                serde_json::to_value(s.swept)
                    .ok()
                    .and_then(|v| v.as_str().map(str::to_string))
                    .unwrap_or_default(),
                s.load_n,
                s.inclination_rad,
                s.pressure_pa,
                r2,
                p.derivative(0.0),
                s.stiffness_at_zero,
                m.b,
                m.c,
                m.d,
                m.e,
                m.sh,
                m.sv,
                s.peak.0,
                s.peak.1,
                p.shift,
                p.scale
            );
            for c in &p.coeffs {
                let _ = write!(out, ",{c}");
            }
            out.push('\n');
            n += 1;
        }
    }
    if n == 0 {
        bail!("nothing to fit: the data has no slip-angle or slip-ratio sweeps");
    }
    Ok((out, n))
}

#[cfg(test)]
mod size_tests {
    use super::tyre_size;

    #[test]
    pub(super) fn tyre_sizes_from_test_ids() {
        let (d, w, r, rw) = tyre_size("Hoosier 43075 16x7.5-10 LCO, 7 inch rim").expect("fsae size");
        assert!((d.expect("d") - 16.0 * 0.0254).abs() < 1e-12);
        assert!((w - 7.5 * 0.0254).abs() < 1e-12 && (r - 10.0 * 0.0254).abs() < 1e-12);
        assert!((rw.expect("rim") - 7.0 * 0.0254).abs() < 1e-12);
        let (d, w, r, rw) = tyre_size("Brand 205/55R16 91V").expect("metric size");
        assert!((w - 0.205).abs() < 1e-12 && (r - 0.4064).abs() < 1e-12 && rw.is_none());
        assert!((d.expect("d") - (0.4064 + 2.0 * 0.205 * 0.55)).abs() < 1e-12);
        assert!(tyre_size("Tyre A, run 4").is_none());
        assert!(tyre_size("").is_none());
    }
}
