//! The study file: tyres, selection weights, vehicle, DOE, column and EPS.

use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::PathBuf;

pub(super) const DEG: f64 = 180.0 / std::f64::consts::PI;

/// A study file.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyFile {
    /// The study's name.
    pub name: String,
    /// The vehicle file (relative to the study file).
    pub vehicle: PathBuf,
    /// The tyres, two or more.
    pub tyre: Vec<TireEntry>,
    /// How the tyre is chosen.
    #[serde(default)]
    pub selection: Selection,
    /// The column shaft.
    pub column: Option<ColumnSpec>,
    /// The EPS map.
    pub eps: Option<EpsSpec>,
    /// A DOE run on the chosen tyre.
    pub doe: Option<DoeSpec>,
}

/// `[doe]`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DoeSpec {
    /// A `kingpin doe` study file; its tyre is replaced by the chosen one.
    pub file: PathBuf,
}

/// A `[[tyre]]` of a study.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TireEntry {
    /// Its label.
    pub name: String,
    /// A property file or a physical tyre (.toml).
    pub tir: Option<PathBuf>,
    /// Test data, fitted to MF 6.1.
    #[serde(default)]
    pub data: Vec<PathBuf>,
    /// A tyre model (.tir or physical .toml) to make virtual test data from (a cornering
    /// protocol at 0.5, 1 and 1.5 x its nominal load, 0 and 2 deg, 0.85, 1 and 1.15 x its
    /// nominal pressure), which is then fitted like measured data.
    pub synth: Option<PathBuf>,
}

/// `[selection]`.
#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct Selection {
    /// Reference load \[N\] (default: the first tyre's FNOMIN).
    pub load_n: Option<f64>,
    /// Weights of the ranking criteria.
    #[serde(default)]
    pub weights: BTreeMap<String, f64>,
}

/// `[column]`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ColumnSpec {
    /// Outer diameter \[mm\].
    pub outer_diameter_mm: f64,
    /// Inner diameter \[mm\].
    #[serde(default)]
    pub inner_diameter_mm: f64,
    /// Yield stress \[MPa\].
    #[serde(default = "yield_default")]
    pub yield_mpa: f64,
}

pub(super) fn yield_default() -> f64 {
    245.0
}

/// `[eps]`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EpsSpec {
    /// Speeds \[km/h\].
    #[serde(default = "eps_speeds")]
    pub speeds_kph: Vec<f64>,
    /// Largest steering-wheel angle \[deg\].
    #[serde(default = "eps_steer")]
    pub steer_max_deg: f64,
}

pub(super) fn eps_speeds() -> Vec<f64> {
    vec![10.0, 50.0, 100.0]
}

pub(super) fn eps_steer() -> f64 {
    90.0
}

impl StudyFile {
    /// The values that cannot be right (a load, a diameter, a speed that is not positive, an
    /// empty list), named with their section.
    pub fn check(&self) -> std::result::Result<(), String> {
        let positive = |what: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(format!("{what} = {v} must be positive"))
            }
        };
        if let Some(l) = self.selection.load_n {
            positive("[selection] load_n", l)?;
        }
        if let Some((k, w)) = self.selection.weights.iter().find(|(_, w)| !w.is_finite()) {
            return Err(format!("[selection] weights: {k} = {w} is not a number"));
        }
        if let Some(c) = &self.column {
            positive("[column] outer_diameter_mm", c.outer_diameter_mm)?;
            positive("[column] yield_mpa", c.yield_mpa)?;
            if !(c.inner_diameter_mm >= 0.0 && c.inner_diameter_mm < c.outer_diameter_mm) {
                return Err(format!(
                    "[column] inner_diameter_mm = {} must be at least 0 and below outer_diameter_mm = {}",
                    c.inner_diameter_mm, c.outer_diameter_mm
                ));
            }
        }
        if let Some(e) = &self.eps {
            if e.speeds_kph.is_empty() {
                return Err("[eps] speeds_kph is empty: give one or more speeds".into());
            }
            for v in &e.speeds_kph {
                if !(v.is_finite() && *v > 0.5) {
                    return Err(format!("[eps] speeds_kph: {v} is not a speed above 0.5 km/h"));
                }
            }
            positive("[eps] steer_max_deg", e.steer_max_deg)?;
        }
        for t in &self.tyre {
            if t.name.trim().is_empty() {
                return Err("a [[tyre]] has an empty name".into());
            }
            let sources = usize::from(t.tir.is_some()) + usize::from(t.synth.is_some()) + usize::from(!t.data.is_empty());
            if sources != 1 {
                return Err(format!(
                    "[[tyre]] {}: give exactly one of tir = \"...\", data = [...] or synth = \"...\" (it has {sources})",
                    t.name
                ));
            }
        }
        Ok(())
    }
}
