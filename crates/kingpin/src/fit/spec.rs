//! What `kingpin fit` is asked: the model, the stages and options, the selection of sweeps.

use crate::error::{bail, Context, Result};
use kingpin_data::segment::{Criteria, Selection};
use kingpin_fit::staged::Stage;
use kingpin_mf::MfVersion;
use std::path::PathBuf;

/// What `kingpin fit` fits.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default, serde::Deserialize)]
#[serde(try_from = "String")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum FitModel {
    /// Magic Formula 6.1
    #[default]
    Mf61,
    /// Magic Formula 6.2
    Mf62,
    /// Magic Formula 5.2 (no pressure terms: data at several pressures is fitted as one)
    Mf52,
    /// Polynomial per sweep
    Poly,
}

impl FitModel {
    /// The Magic Formula version fitted (None for the polynomials).
    pub fn version(self) -> Option<MfVersion> {
        match self {
            FitModel::Mf61 => Some(MfVersion::Mf61),
            FitModel::Mf62 => Some(MfVersion::Mf62),
            FitModel::Mf52 => Some(MfVersion::Mf52),
            FitModel::Poly => None,
        }
    }
}

impl TryFrom<String> for FitModel {
    type Error = crate::Error;

    fn try_from(s: String) -> Result<FitModel> {
        s.parse()
    }
}

impl std::str::FromStr for FitModel {
    type Err = crate::Error;

    fn from_str(s: &str) -> Result<FitModel> {
        match s.to_ascii_lowercase().as_str() {
            "mf61" => Ok(FitModel::Mf61),
            "mf62" => Ok(FitModel::Mf62),
            "mf52" => Ok(FitModel::Mf52),
            "poly" => Ok(FitModel::Poly),
            m => bail!("model {m:?}: one of mf61, mf62, mf52, poly"),
        }
    }
}

/// A fit: the model and every option of the staged fit (one type for the CLI, the study and
/// Python; the staged fit's own options are made from it).
// the unit brackets ([N], [kPa]) of the docs are clap help text, not links
#[allow(rustdoc::broken_intra_doc_links)]
#[derive(Clone, Debug, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct FitJob {
    /// Model: mf61, mf62 or mf52 (staged Magic Formula, a .tir), poly (a polynomial of --order
    /// per sweep with the basic Magic Formula curve, a .csv).
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value_t = FitJob::default().model))]
    pub model: FitModel,
    /// Polynomial order for --model poly.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = FitJob::default().order))]
    pub order: usize,
    /// Template .tir for dimensions and the coefficients not fitted (default: MF 6.1 defaults).
    #[cfg_attr(feature = "clap", arg(long))]
    pub template: Option<PathBuf>,
    /// Stages, comma-separated: fy0, mz0, mx, fx0, my, fx, fy, mz (default: those the data supports).
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ','))]
    pub stages: Vec<Stage>,
    /// Unloaded radius R0 [m] (default: the template's; without a template, the loaded radius of
    /// the data extrapolated to zero load).
    #[cfg_attr(feature = "clap", arg(long))]
    pub unloaded_radius: Option<f64>,
    /// Include warm-up sweeps.
    #[cfg_attr(feature = "clap", arg(long))]
    pub include_warmup: bool,
    /// Nominal load FNOMIN [N] (default: the median load level of the data).
    #[cfg_attr(feature = "clap", arg(long))]
    pub nominal_load: Option<f64>,
    /// Nominal pressure NOMPRES [Pa] (default: the median pressure level of the data).
    #[cfg_attr(feature = "clap", arg(long))]
    pub nominal_pressure: Option<f64>,
    /// Validate on held-out sweeps: a second fit leaves about one sweep in K out (whole sweeps,
    /// chosen by --seed) and reports each stage's quality on them; the written .tir is fitted on
    /// all sweeps. About doubles the time.
    #[cfg_attr(feature = "clap", arg(long, value_name = "K"))]
    pub holdout: Option<usize>,
    /// Seed of the held-out choice and the multistart (same inputs and seed give the same
    /// report and file).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = FitJob::default().seed))]
    pub seed: u64,
    /// Start points of each family's first stage (the staged start and seeded perturbations;
    /// the best is kept).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = FitJob::default().starts))]
    pub starts: usize,
    /// Refuse a fit a family of which stays below the quality floor (R^2 0.5 on its widest
    /// stage) instead of writing it with a warning.
    #[cfg_attr(feature = "clap", arg(long))]
    pub strict: bool,
    /// Fit only the sweeps at these conditions, as KEY=VALUES: load-n, pressure-kpa, ia-deg,
    /// speed-kph (each value matches its level within 5 % or 50 N, 3 kPa, 0.3 deg, 2 km/h) or
    /// sweep (numbers as `kingpin inspect` gives them, ranges 3-7; with several files FILE:3-7,
    /// FILE the file's position from 1). Repeatable; a sweep must match every KEY given, e.g.
    /// --only pressure-kpa=83,97 --only ia-deg=0.
    #[cfg_attr(feature = "clap", arg(long, value_name = "KEY=VALUES"))]
    pub only: Vec<String>,
    /// Leave out the sweeps at these conditions or numbers (KEY=VALUES as for --only; a sweep
    /// matching any is left out), e.g. --exclude sweep=1,17-19 --exclude load-n=223.
    #[cfg_attr(feature = "clap", arg(long, value_name = "KEY=VALUES"))]
    pub exclude: Vec<String>,
    /// A selection file (TOML): tables [only] and [exclude] with the keys load_n, pressure_kpa,
    /// ia_deg, speed_kph (lists of numbers) and sweeps (numbers or "3-7" / "2:3-7" strings),
    /// applied with --only and --exclude.
    #[cfg_attr(feature = "clap", arg(long, value_name = "FILE"))]
    pub select: Option<PathBuf>,
}

/// The R^2 below which a fitted family is said to describe its data poorly (on the stage with
/// the most samples): a warning in the fit text, report and the file's provenance block, an
/// error with `strict`.
pub use kingpin_mf::provenance::QUALITY_FLOOR;

impl Default for FitJob {
    /// The defaults of `kingpin fit DATA... -o OUT` (MF 6.1, every stage the data supports).
    fn default() -> Self {
        FitJob {
            model: FitModel::Mf61,
            order: 7,
            template: None,
            stages: Vec::new(),
            unloaded_radius: None,
            include_warmup: false,
            nominal_load: None,
            nominal_pressure: None,
            holdout: None,
            seed: 0,
            starts: kingpin_fit::mf::DEFAULT_STARTS,
            strict: false,
            only: Vec::new(),
            exclude: Vec::new(),
            select: None,
        }
    }
}

/// Check the values of a job before any work.
pub fn validate(job: &FitJob) -> Result<()> {
    if let Some(f) = job.nominal_load {
        if !(f.is_finite() && f > 0.0) {
            bail!("--nominal-load must be a positive load in N, got {f}");
        }
    }
    if let Some(p) = job.nominal_pressure {
        if !(p.is_finite() && p > 0.0) {
            bail!("--nominal-pressure must be a positive pressure in Pa, got {p}");
        }
    }
    if let Some(r) = job.unloaded_radius {
        if !(r.is_finite() && r > 0.0) {
            bail!("--unloaded-radius must be a positive radius in m, got {r}");
        }
    }
    if job.holdout.is_some_and(|k| k < 2) {
        bail!("--holdout K needs K >= 2 (every K-th sweep is held out)");
    }
    if job.model == FitModel::Poly && (job.order == 0 || job.order > 15) {
        bail!("--order must be 1 to 15, got {}", job.order);
    }
    Ok(())
}

/// One selection key's values, SI, into `c` (`file` is the run's position, `files` how many).
pub(super) fn add_values(c: &mut Criteria, key: &str, values: &[String], file: usize, files: usize, what: &str) -> Result<()> {
    let nums = || -> Result<Vec<f64>> {
        values
            .iter()
            .map(|v| {
                v.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .with_context(|| format!("{what}: '{v}' is not a number"))
            })
            .collect()
    };
    match key.trim().replace('_', "-").to_ascii_lowercase().as_str() {
        "load-n" | "load" => c.loads.extend(nums()?),
        "pressure-kpa" | "pressure" => c.pressures.extend(nums()?.iter().map(|p| p * 1e3)),
        "ia-deg" | "inclination-deg" | "ia" => c.inclinations.extend(nums()?.iter().map(|g| g.to_radians())),
        "speed-kph" | "speed" => c.speeds.extend(nums()?.iter().map(|v| v / 3.6)),
        "sweep" | "sweeps" => {
            for v in values {
                let v = v.trim();
                let (f, range) = match v.split_once(':') {
                    Some((f, r)) => (
                        Some(
                            f.trim()
                                .parse::<usize>()
                                .ok()
                                .filter(|f| (1..=files).contains(f))
                                .with_context(|| format!("{what}: '{v}': the file before ':' is its position, 1 to {files}"))?,
                        ),
                        r,
                    ),
                    None if files > 1 => {
                        bail!("{what}: '{v}': with {files} data files a sweep number names its file, e.g. 2:{v} for the second")
                    }
                    None => (None, v),
                };
                if f.is_some_and(|f| f != file + 1) {
                    continue;
                }
                let num = |t: &str| {
                    t.trim()
                        .parse::<usize>()
                        .ok()
                        .filter(|n| *n >= 1)
                        .with_context(|| format!("{what}: '{v}': sweep numbers start at 1"))
                };
                match range.split_once('-') {
                    Some((a, b)) => {
                        let (a, b) = (num(a)?, num(b)?);
                        if b < a {
                            bail!("{what}: '{v}': a range runs upwards");
                        }
                        c.sweeps.extend(a..=b);
                    }
                    None => c.sweeps.push(num(range)?),
                }
            }
        }
        k => bail!("{what}: unknown key '{k}' (load-n, pressure-kpa, ia-deg, speed-kph, sweep)"),
    }
    Ok(())
}

/// The selection of the job for run `file` of `files` (`--only`, `--exclude`, `--select`).
pub fn selection(job: &FitJob, file: usize, files: usize) -> Result<Selection> {
    let mut sel = Selection::default();
    for (flag, specs, c) in [("--only", &job.only, &mut sel.only), ("--exclude", &job.exclude, &mut sel.exclude)] {
        for spec in specs {
            let Some((k, v)) = spec.split_once('=') else {
                bail!("{flag} takes KEY=VALUES (e.g. pressure-kpa=83,97), got '{spec}'");
            };
            let values: Vec<String> = v.split(',').filter(|x| !x.trim().is_empty()).map(str::to_string).collect();
            if values.is_empty() {
                bail!("{flag} {spec}: no values");
            }
            add_values(c, k, &values, file, files, &format!("{flag} {spec}"))?;
        }
    }
    if let Some(path) = &job.select {
        let doc: toml::Table = crate::files::read_toml(path)?;
        for (name, table) in &doc {
            let c = match name.as_str() {
                "only" => &mut sel.only,
                "exclude" => &mut sel.exclude,
                other => bail!("{}: unknown table [{other}] (only, exclude)", path.display()),
            };
            let Some(table) = table.as_table() else {
                bail!("{}: [{name}] must be a table", path.display());
            };
            for (k, v) in table {
                let items: Vec<String> = match v {
                    toml::Value::Array(a) => a.iter().map(toml_item).collect(),
                    one => vec![toml_item(one)],
                };
                add_values(c, k, &items, file, files, &format!("{}: [{name}] {k}", path.display()))?;
            }
        }
    }
    Ok(sel)
}

pub(super) fn toml_item(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        toml::Value::Integer(i) => i.to_string(),
        toml::Value::Float(x) => x.to_string(),
        other => format!("{other:?}"),
    }
}
