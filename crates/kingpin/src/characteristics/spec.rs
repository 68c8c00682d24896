//! What `kingpin analyze` and `compare` are asked: the sweeps, the ranking criteria and weights, how files are read.

use crate::error::{bail, Context, Result};
use crate::tyre::Curve;
use kingpin_analysis::characteristics::LoadSummary;
use kingpin_analysis::characteristics::{Characteristics, Spec};
use kingpin_tire::TireModel;
use serde::Serialize;
use std::path::PathBuf;

pub(super) const DEG: f64 = 180.0 / std::f64::consts::PI;

/// The sweeps of `analyze` and `compare`.
// the unit brackets ([N], [kPa]) of the docs are clap help text, not links
#[allow(rustdoc::broken_intra_doc_links)]
#[derive(Clone, Debug, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct SweepOptions {
    /// Loads [N], comma-separated (default: 0.25 to 1.5 x the first tyre's nominal load, six).
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ','))]
    pub loads: Vec<f64>,
    /// Inflation pressure [kPa] (default: each tyre's own).
    #[cfg_attr(feature = "clap", arg(long))]
    pub pressure_kpa: Option<f64>,
    /// Inclination [deg].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = SweepOptions::default().inclination_deg, allow_negative_numbers = true))]
    pub inclination_deg: f64,
    /// Speed [km/h] (default: the first tyre's nominal speed).
    #[cfg_attr(feature = "clap", arg(long))]
    pub speed_kph: Option<f64>,
    /// Largest slip angle of the lateral sweeps [deg].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = SweepOptions::default().alpha_max_deg))]
    pub alpha_max_deg: f64,
    /// Largest slip ratio of the longitudinal sweeps [-].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = SweepOptions::default().kappa_max))]
    pub kappa_max: f64,
    /// For test-data inputs: the per-sweep curve the tyre is made of (magic: the basic Magic
    /// Formula curve of each sweep; poly: Swamy et al.'s (2020) polynomial of --order).
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value_t = SweepOptions::default().curve))]
    pub curve: Curve,
    /// Polynomial order with --curve poly [-].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = SweepOptions::default().order))]
    pub order: usize,
    /// Sign convention of test-data inputs (default: SAE for .dat/.mat, ISO-W otherwise;
    /// property files are ISO-W). The fix when a tyre of the data and a property file fitted
    /// by another tool are mirrored against each other.
    #[cfg_attr(feature = "clap", arg(long))]
    pub convention: Option<kingpin_tire::axes::Convention>,
    /// A property file made in another convention's signs, as FILE=CONVENTION (sae: a file
    /// fitted to TTC data by a tool that turned only the load round), read back into ISO-W;
    /// repeatable.
    #[cfg_attr(feature = "clap", arg(long, value_name = "FILE=CONVENTION"))]
    pub read_as: Vec<String>,
}

impl Default for SweepOptions {
    fn default() -> Self {
        SweepOptions {
            loads: Vec::new(),
            pressure_kpa: None,
            inclination_deg: 0.0,
            speed_kph: None,
            alpha_max_deg: 15.0,
            kappa_max: 0.3,
            curve: Curve::Magic,
            order: 7,
            convention: None,
            read_as: Vec::new(),
        }
    }
}

/// The sweep specification the options ask for, around the first tyre's defaults.
pub fn spec(a: &SweepOptions, first: &dyn TireModel) -> Result<Spec> {
    let mut s = Spec::for_model(first);
    if !a.loads.is_empty() {
        if let Some(bad) = a.loads.iter().find(|l| !(l.is_finite() && **l > 0.0)) {
            bail!("--loads must be positive loads in N, got {bad}");
        }
        s.loads.clone_from(&a.loads);
    }
    if let Some(p) = a.pressure_kpa {
        if !(p.is_finite() && p > 0.0) {
            bail!("--pressure-kpa must be a positive pressure, got {p}");
        }
        s.pressure = p * 1e3;
    }
    if !a.inclination_deg.is_finite() || a.inclination_deg.abs() > 30.0 {
        bail!("--inclination-deg must be within +-30 deg, got {}", a.inclination_deg);
    }
    s.inclination = a.inclination_deg / DEG;
    if let Some(v) = a.speed_kph {
        if !(v.is_finite() && v > 0.0) {
            bail!("--speed-kph must be a positive speed, got {v}");
        }
        s.speed = v / 3.6;
    }
    if !(a.alpha_max_deg > 0.5 && a.alpha_max_deg <= 80.0) {
        bail!("--alpha-max-deg must be in (0.5, 80], got {}", a.alpha_max_deg);
    }
    s.alpha_max = a.alpha_max_deg / DEG;
    if !(a.kappa_max > 0.005 && a.kappa_max <= 1.0) {
        bail!("--kappa-max must be in (0.005, 1], got {}", a.kappa_max);
    }
    s.kappa_max = a.kappa_max;
    Ok(s)
}

/// The convention `--read-as FILE=CONVENTION` gives each of `files` (None: ISO-W as read).
pub(super) fn read_as(specs: &[String], files: &[PathBuf]) -> Result<Vec<Option<kingpin_tire::axes::Convention>>> {
    let mut out = vec![None; files.len()];
    for s in specs {
        let Some((f, c)) = s.rsplit_once('=') else {
            bail!("--read-as takes FILE=CONVENTION (e.g. other.tir=sae), got '{s}'");
        };
        let c: kingpin_tire::axes::Convention = match c.parse() {
            Ok(c) => c,
            Err(e) => bail!("--read-as {s}: {e}"),
        };
        let Some(i) = files.iter().position(|p| p.as_os_str() == f) else {
            bail!("--read-as {s}: {f} is none of the tyres given");
        };
        out[i] = Some(c);
    }
    Ok(out)
}

/// The ranking weights from NAME=WEIGHT texts (criteria not named keep their default).
pub fn weights(specs: &[String]) -> Result<Vec<(Criterion, f64)>> {
    let mut w: Vec<(Criterion, f64)> = Criterion::ALL.iter().map(|c| (*c, c.default_weight())).collect();
    for s in specs {
        let (k, v) = s.split_once('=').with_context(|| format!("--weights: '{s}' is not NAME=WEIGHT"))?;
        let c = Criterion::from_key(k.trim()).with_context(|| {
            format!(
                "--weights: unknown criterion '{k}' (known: {})",
                Criterion::ALL.iter().map(|c| c.key()).collect::<Vec<_>>().join(", ")
            )
        })?;
        let x: f64 = v
            .trim()
            .parse()
            .ok()
            .filter(|x: &f64| x.is_finite())
            .with_context(|| format!("--weights: '{v}' is not a number"))?;
        if let Some(e) = w.iter_mut().find(|(k, _)| *k == c) {
            e.1 = x;
        }
    }
    if w.iter().all(|(_, x)| *x == 0.0) {
        bail!("--weights: every weight is zero");
    }
    Ok(w)
}

/// A criterion of the ranking, each "higher is better" (give a negative weight to invert).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Criterion {
    /// Lateral friction coefficient at the reference load.
    Grip,
    /// Cornering stiffness at zero slip at the reference load.
    CorneringStiffness,
    /// Slope of the lateral friction coefficient against load (less negative is better).
    LoadSensitivity,
    /// Magnitude of the camber stiffness at zero slip at the reference load.
    CamberSensitivity,
    /// C_alpha alpha_peak / Fy_peak: 1 for a force that stays linear to a sharp peak, larger
    /// for one that bends over gently (seed 001's "smoother feedback before breakaway").
    Progressiveness,
}

impl Criterion {
    /// All criteria, in report order.
    pub const ALL: [Criterion; 5] = [
        Criterion::Grip,
        Criterion::CorneringStiffness,
        Criterion::LoadSensitivity,
        Criterion::CamberSensitivity,
        Criterion::Progressiveness,
    ];

    /// The name used on the command line.
    pub fn key(self) -> &'static str {
        match self {
            Criterion::Grip => "grip",
            Criterion::CorneringStiffness => "stiffness",
            Criterion::LoadSensitivity => "load-sensitivity",
            Criterion::CamberSensitivity => "camber",
            Criterion::Progressiveness => "progressive",
        }
    }

    /// The criterion of a command-line name.
    pub fn from_key(k: &str) -> Option<Self> {
        Criterion::ALL.into_iter().find(|c| c.key() == k)
    }

    /// Default weight.
    pub fn default_weight(self) -> f64 {
        match self {
            Criterion::Grip | Criterion::CorneringStiffness | Criterion::LoadSensitivity => 1.0,
            Criterion::CamberSensitivity | Criterion::Progressiveness => 0.5,
        }
    }

    /// The unit the reports give the criterion in.
    pub fn unit(self) -> &'static str {
        match self {
            Criterion::Grip | Criterion::Progressiveness => "-",
            Criterion::CorneringStiffness | Criterion::CamberSensitivity => "N/deg",
            Criterion::LoadSensitivity => "1/kN",
        }
    }

    /// A value (SI: N/rad, 1/N) in [`Criterion::unit`].
    pub fn display(self, v: f64) -> f64 {
        match self {
            Criterion::Grip | Criterion::Progressiveness => v,
            Criterion::CorneringStiffness | Criterion::CamberSensitivity => v / DEG,
            Criterion::LoadSensitivity => v * 1e3,
        }
    }

    pub(super) fn value(self, c: &Characteristics, at: &LoadSummary) -> f64 {
        match self {
            Criterion::Grip => at.mu_y,
            Criterion::CorneringStiffness => at.cornering_stiffness,
            Criterion::LoadSensitivity => c.load_sensitivity_y.slope,
            Criterion::CamberSensitivity => at.camber_stiffness.abs(),
            Criterion::Progressiveness => at.cornering_stiffness * at.alpha_fy_peak / at.fy_peak,
        }
    }
}
