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
}

impl Default for FromData {
    fn default() -> Self {
        FromData {
            curve: Curve::Magic,
            order: 7,
            pressure: None,
            inclination: 0.0,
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
}

/// True for the extensions that name a tyre model rather than test data.
pub fn is_model_file(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("tir") || e.eq_ignore_ascii_case("toml"))
}

/// A Magic Formula tyre from its property file.
pub fn load_mf(path: &Path) -> Result<kingpin_mf::MagicFormula> {
    Ok(kingpin_mf::MagicFormula::from_file(path)?)
}

/// A tyre model: a `.toml` is a physical (brush) tyre, anything else a property file.
pub fn load_model(path: &Path) -> Result<Box<dyn TireModel>> {
    if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("toml")) {
        let text = crate::error::read_text(path)?;
        Ok(Box::new(kingpin_physics::brush::BrushTire::from_toml(
            &text,
            &path.display().to_string(),
        )?))
    } else {
        Ok(Box::new(load_mf(path)?))
    }
}

/// Any tyre: a model file ([`load_model`]) or test data made into a tyre of its sweeps.
pub fn load(path: &Path, data: &FromData) -> Result<Loaded> {
    if is_model_file(path) {
        return Ok(Loaded {
            model: load_model(path)?,
            path: path.to_path_buf(),
            measured_loads: None,
        });
    }
    let run = crate::data::read(path, &crate::data::DataOptions::default())?;
    let seg = kingpin_data::segment::segment(&run, &kingpin_data::segment::SegmentOptions::default());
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
