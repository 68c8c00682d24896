//! Any tyre behind one function: a Magic Formula property file (`.tir`), a physical (brush)
//! tyre (`.toml`), or test data (any other extension), which becomes a tyre of its per-sweep
//! curves ([`kingpin_fit::sweep::SweepTire`]) at the condition asked.

use crate::error::{bail, Context, Result};
use kingpin_tire::TireModel;
use std::path::{Path, PathBuf};

const DEG: f64 = 180.0 / std::f64::consts::PI;

/// The per-sweep curve of a tyre made from test data.
#[derive(Clone, Copy, PartialEq, Eq, Debug, Default, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Curve {
    /// The basic Magic Formula curve of each sweep.
    #[default]
    Magic,
    /// A polynomial of --order per sweep.
    Poly,
}

/// How a tyre of test data is made (a property file or a physical tyre ignores these).
#[derive(Clone, Debug, PartialEq)]
pub struct FromData {
    /// The per-sweep curve.
    pub curve: Curve,
    /// Polynomial order with [`Curve::Poly`] (1 to 15).
    pub order: usize,
    /// The pressure \[Pa\] of the sweeps used (None: the median level).
    pub pressure: Option<f64>,
    /// The inclination \[rad\] of the sweeps used (nearest level).
    pub inclination: f64,
    /// The data's sign convention (None: SAE for .dat/.mat, ISO-W otherwise).
    pub convention: Option<kingpin_tire::axes::Convention>,
}

impl Default for FromData {
    fn default() -> Self {
        FromData {
            curve: Curve::Magic,
            order: 7,
            pressure: None,
            inclination: 0.0,
            convention: None,
        }
    }
}

/// A loaded tyre.
pub struct Loaded {
    /// The model.
    pub model: Box<dyn TireModel>,
    /// The file it came from.
    pub path: PathBuf,
    /// For a tyre of test data, its measured load levels \[N\].
    pub measured_loads: Option<Vec<f64>>,
    /// The reader's warnings.
    pub warnings: Vec<String>,
}

/// True for the extensions that name a tyre model rather than test data.
pub fn is_model_file(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("tir") || e.eq_ignore_ascii_case("toml"))
}

/// A Magic Formula tyre from its property file, as it is (for `tir check`, `tir show` and the
/// fit template; everything that evaluates a tyre goes through [`vet`]).
pub fn load_mf(path: &Path) -> Result<kingpin_mf::MagicFormula> {
    Ok(kingpin_mf::MagicFormula::from_file(path)?)
}

pub use kingpin_mf::check::CORE as CORE_KEYS;

/// How strictly a property file is taken by the commands that evaluate it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Checks {
    /// Use a file that lacks some of [`CORE_KEYS`] with the Magic Formula defaults.
    pub allow_defaults: bool,
    /// Refuse a file the reader has warnings about (a key given twice, a blank value, ...).
    pub strict: bool,
}

/// What a property file must pass before it is evaluated: `tir check` does not call it
/// unusable (the failed checks are named), none of [`CORE_KEYS`] is defaulted unless
/// `checks.allow_defaults`, and with `checks.strict` the reader has no warnings. Returns the
/// reader's warnings (a key given twice, a line it could not read, ...), each naming the file.
pub fn vet(mf: &kingpin_mf::MagicFormula, checks: Checks) -> Result<Vec<String>> {
    use kingpin_mf::check::Severity;
    let file = mf
        .source
        .as_ref()
        .map_or_else(|| "the property file".to_string(), |p| p.display().to_string());
    let report = kingpin_mf::check::check(mf);
    if !report.usable() {
        let why: Vec<String> = report.of(Severity::Error).map(|f| f.message.clone()).collect();
        bail!("{file} is unusable (`kingpin tir check` fails): {}", why.join("; "));
    }
    let missing: Vec<&str> = CORE_KEYS.iter().copied().filter(|k| mf.defaulted.contains(k)).collect();
    if !missing.is_empty() && !checks.allow_defaults {
        bail!(
            "{file} lacks {} ({} of {} keys defaulted): the Magic Formula defaults would stand in for this tyre; pass --allow-defaults to use them anyway",
            missing.join(", "),
            mf.defaulted.len(),
            mf.defaulted.len() + mf.present.len()
        );
    }
    if checks.strict && !mf.warnings.is_empty() {
        bail!("{file}: {} (--strict refuses what the reader warns about)", mf.warnings.join("; "));
    }
    let mut out: Vec<String> = mf.warnings.iter().map(|w| format!("{file}: {w}")).collect();
    out.extend(below_floor_warning(mf));
    Ok(out)
}

/// The warning a fitted file's provenance block gives when families were fitted below the
/// quality floor (none for a file without the block or without such families).
pub fn below_floor_warning(mf: &kingpin_mf::MagicFormula) -> Option<String> {
    let p = mf.provenance()?;
    if p.below_floor.is_empty() {
        return None;
    }
    let file = mf
        .source
        .as_ref()
        .map_or_else(|| "the property file".to_string(), |p| p.display().to_string());
    Some(format!(
        "{file}: fitted below the quality floor (R^2 < {}), not to be trusted: {}",
        kingpin_mf::provenance::QUALITY_FLOOR,
        p.below_floor_text()
    ))
}

/// What no tyre can be, read off `model` at 0.25 to 1.5 times its nominal load (its own pressure,
/// zero inclination): friction coefficients above 4 or of the wrong sign, stiffnesses of the
/// wrong sign, peaks beyond the model's slip range
/// ([`kingpin_analysis::characteristics::Characteristics::implausible`]), each naming the tyre.
pub fn plausibility(model: &dyn TireModel) -> Result<Vec<String>> {
    let mut spec = kingpin_analysis::characteristics::Spec::for_model(model);
    spec.points = 61;
    spec.ellipse_alphas.clear();
    spec.family_inclinations.clear();
    spec.family_pressures.clear();
    let c = kingpin_analysis::characteristics::characteristics(model, &spec)?;
    Ok(c.implausible())
}

/// A tyre model for evaluation: a `.toml` is a physical (brush) tyre, anything else a property
/// file, [`vet`]ted; with the reader's warnings.
pub fn load_model(path: &Path, checks: Checks) -> Result<(Box<dyn TireModel>, Vec<String>)> {
    if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("toml")) {
        let text = crate::files::read_text(path)?;
        let t = kingpin_physics::brush::BrushTire::from_toml(&text, &path.display().to_string())?;
        Ok((Box::new(t), Vec::new()))
    } else {
        let mf = load_mf(path)?;
        let warnings = vet(&mf, checks)?;
        Ok((Box::new(mf), warnings))
    }
}

/// Any tyre: a model file ([`load_model`]) or test data made into a tyre of its sweeps.
pub fn load(path: &Path, data: &FromData, checks: Checks) -> Result<Loaded> {
    if is_model_file(path) {
        let (model, warnings) = load_model(path, checks)?;
        return Ok(Loaded {
            model,
            path: path.to_path_buf(),
            measured_loads: None,
            warnings,
        });
    }
    let run = crate::data::read(
        path,
        &crate::data::DataOptions {
            convention: data.convention,
            ..crate::data::DataOptions::default()
        },
    )?;
    let warnings = crate::data::warnings(path, &run);
    let seg = kingpin_data::segment::segment(&run, &kingpin_data::segment::SegmentOptions::default());
    crate::data::require_sweeps(path, &run, &seg)?;
    let (choice, order) = match data.curve {
        Curve::Magic => (kingpin_fit::sweep::CurveChoice::Magic, None),
        Curve::Poly => {
            if !(1..=15).contains(&data.order) {
                bail!("--order must be 1 to 15, got {}", data.order);
            }
            (kingpin_fit::sweep::CurveChoice::Poly, Some(data.order))
        }
    };
    let fits = kingpin_fit::sweep::fit_sweeps(&run, &seg, order, false);
    let radius = kingpin_fit::mf::unloaded_radius_from_data(&[&run]).unwrap_or(0.25);
    let name = path
        .file_name()
        .map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned());
    let t = kingpin_fit::sweep::SweepTire::from_sweeps(&name, &fits, &seg, choice, data.pressure, Some(data.inclination), radius)
        .with_context(|| {
            format!(
                "{}: no slip-angle sweeps at the condition asked (pressure {}, inclination {} deg)",
                path.display(),
                data.pressure.map_or("the median".into(), |p| format!("{} kPa", p / 1e3)),
                data.inclination * DEG
            )
        })?;
    let loads = t.loads();
    Ok(Loaded {
        model: Box::new(t),
        path: path.to_path_buf(),
        measured_loads: Some(loads),
        warnings,
    })
}

/// A file named in another file (a vehicle, a study): relative to that file's folder.
pub fn relative_to(base: &Path, file: &Path) -> PathBuf {
    if file.is_absolute() {
        file.to_path_buf()
    } else {
        base.join(file)
    }
}
