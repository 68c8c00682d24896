//! What `kingpin rig` is asked: the test and its conditions.

use crate::error::{bail, Result};
use kingpin_physics::brush::BrushTire;

/// The virtual tests.
#[derive(Clone, Copy, PartialEq, Eq, Debug, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum RigTest {
    /// Contact area and length against load and pressure.
    Footprint,
    /// Vertical stiffness against pressure (quasi-static load ramp).
    Stiffness,
    /// Fy and Mz against slip angle 0-12 deg over loads, pressures and speeds.
    Cornering,
    /// First vertical and fore-aft modes against pressure from a drum-cleat run (rigid ring).
    Modal,
    /// A TTC-like cornering protocol written with -o (for `kingpin fit`).
    Protocol,
}

// the unit brackets ([N], [kPa]) of the docs are clap help text, not links
#[allow(rustdoc::broken_intra_doc_links)]
#[derive(Clone, Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
/// The options of `kingpin rig`: the test and its conditions.
pub struct RigOptions {
    /// Which test (not with --calibrate).
    #[cfg_attr(feature = "clap", arg(long, value_enum, required_unless_present = "calibrate"))]
    pub test: Option<RigTest>,
    /// Loads [kN], comma-separated (default: the truck-tyre cornering study's for the test).
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ','))]
    #[serde(default)]
    pub loads_kn: Vec<f64>,
    /// Pressures [kPa] (default: the truck-tyre study's three, scaled to the tyre's nominal:
    /// 427.5 / 848.1 of it, which the study calls half, the nominal, and 1.5 times it).
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ','))]
    #[serde(default)]
    pub pressures_kpa: Vec<f64>,
    /// Speeds [km/h] (cornering; default 10, 50, 100).
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ','))]
    #[serde(default)]
    pub speeds_kph: Vec<f64>,
}

/// The test conditions in SI, from the options and the tyre's defaults.
pub struct Conditions {
    pub(super) loads_kn: Vec<f64>,
    /// Pressures \[Pa\].
    pub pressures: Vec<f64>,
    /// Speeds \[m/s\].
    pub speeds: Vec<f64>,
    /// The tyre's nominal pressure \[Pa\].
    pub p0: f64,
}

impl Conditions {
    pub(super) fn new(t: &BrushTire, a: &RigOptions) -> Result<Conditions> {
        for (name, v) in [
            ("--loads-kn", &a.loads_kn),
            ("--pressures-kpa", &a.pressures_kpa),
            ("--speeds-kph", &a.speeds_kph),
        ] {
            if let Some(x) = v.iter().find(|x| !(x.is_finite() && **x > 0.0)) {
                bail!("{name}: {x} must be positive");
            }
        }
        let fz0 = t.p.nominal_load_n / 1e3;
        if let Some(l) = a.loads_kn.iter().find(|l| **l > 5.0 * fz0) {
            bail!("--loads-kn: {l} kN is more than 5 times the tyre's nominal load ({fz0} kN): N given as kN?");
        }
        if let Some(p) = a.pressures_kpa.iter().find(|p| !(20.0..=20_000.0).contains(*p)) {
            bail!("--pressures-kpa: {p} kPa is outside what a tyre is inflated to (20 to 20000 kPa): Pa or bar given as kPa?");
        }
        if let Some(v) = a.speeds_kph.iter().find(|v| **v > 500.0) {
            bail!("--speeds-kph: {v} km/h is above 500 km/h: m/s or another unit given as km/h?");
        }
        let p0 = t.p.nominal_pressure_pa;
        let pressures: Vec<f64> = if a.pressures_kpa.is_empty() {
            // the study's 427.5 kPa "half" of 848.1 kPa, scaled to this tyre's nominal
            vec![427.5 / 848.1 * p0, p0, 1.5 * p0]
        } else {
            a.pressures_kpa.iter().map(|p| p * 1e3).collect()
        };
        let speeds: Vec<f64> = if a.speeds_kph.is_empty() {
            vec![10.0 / 3.6, 50.0 / 3.6, 100.0 / 3.6]
        } else {
            a.speeds_kph.iter().map(|v| v / 3.6).collect()
        };
        Ok(Conditions {
            loads_kn: a.loads_kn.clone(),
            pressures,
            speeds,
            p0,
        })
    }

    /// The loads \[N\]: the options', else `default` \[kN\].
    pub(super) fn loads(&self, default: &[f64]) -> Vec<f64> {
        if self.loads_kn.is_empty() {
            default.iter().map(|l| l * 1e3).collect()
        } else {
            self.loads_kn.iter().map(|l| l * 1e3).collect()
        }
    }
}
