//! The DOE study file (factors, design, objective) and the responses it can name.

use kingpin_analysis::characteristics::Responses;

use serde::Deserialize;
use std::path::PathBuf;

pub(super) const DEG: f64 = 180.0 / std::f64::consts::PI;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Study {
    pub(super) tyre: PathBuf,
    pub(crate) load_n: f64,
    pub(super) speed_kph: Option<f64>,
    #[serde(default = "default_alpha_max")]
    pub(super) alpha_max_deg: f64,
    /// Fixed values of the factors not varied.
    #[serde(default)]
    pub(super) camber_deg: f64,
    pub(super) pressure_kpa: Option<f64>,
    #[serde(default)]
    pub(super) caster_trail_mm: f64,
    pub(super) factor: Vec<FactorSpec>,
    pub(super) design: DesignSpec,
    pub(super) objective: Option<Objective>,
}

pub(super) fn default_alpha_max() -> f64 {
    15.0
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct FactorSpec {
    pub(super) name: String,
    #[serde(default)]
    pub(super) levels: Vec<f64>,
    pub(super) range: Option<[f64; 2]>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct DesignSpec {
    pub(super) kind: String,
    pub(super) points: Option<usize>,
    pub(super) seed: Option<u64>,
    pub(super) alpha: Option<f64>,
    pub(super) centre: Option<usize>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Objective {
    pub(super) response: String,
    #[serde(default = "default_goal")]
    pub(super) goal: String,
    pub(super) target: Option<f64>,
}

pub(super) fn default_goal() -> String {
    "max".into()
}

/// The factors a study can vary, with their units.
pub(super) const FACTORS: [(&str, &str); 4] = [("camber", "deg"), ("pressure", "kPa"), ("caster", "deg"), ("caster_trail", "mm")];

/// The responses, their units and how to read them (natural units as reported).
pub(crate) const RESPONSES: [(&str, &str); 10] = [
    ("peak_fy", "N"),
    ("peak_fy_neg", "N"),
    ("mu_y", "-"),
    ("alpha_fy_peak", "deg"),
    ("cornering_stiffness", "N/deg"),
    ("mz_peak", "N m"),
    ("alpha_mz_peak", "deg"),
    ("steer_moment_peak", "N m"),
    ("alpha_steer_peak", "deg"),
    ("steer_peak_ratio", "-"),
];

pub(crate) fn response(r: &Responses, name: &str) -> f64 {
    match name {
        "peak_fy" => r.peak_fy,
        "peak_fy_neg" => r.peak_fy_neg,
        "mu_y" => r.mu_y,
        "alpha_fy_peak" => r.alpha_fy_peak * DEG,
        "cornering_stiffness" => r.cornering_stiffness / DEG,
        "mz_peak" => r.mz_peak,
        "alpha_mz_peak" => r.alpha_mz_peak * DEG,
        "steer_moment_peak" => r.steer_moment_peak,
        "alpha_steer_peak" => r.alpha_steer_peak * DEG,
        _ => r.steer_peak_ratio,
    }
}
