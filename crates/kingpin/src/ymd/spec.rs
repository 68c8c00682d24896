//! What `kingpin ymd` is asked: the speed and the grid (the vehicle file is `kingpin steer`'s).

use crate::error::{bail, Result};

/// The options of `kingpin ymd`.
// the unit brackets of the docs are clap help text, not links
#[allow(rustdoc::broken_intra_doc_links)]
#[derive(Clone, Debug, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct YmdOptions {
    /// Speed [km/h].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = YmdOptions::default().speed_kph))]
    pub speed_kph: f64,
    /// Largest steer angle of the front wheels either way [deg].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = YmdOptions::default().steer_max_deg))]
    pub steer_max_deg: f64,
    /// Largest body slip either way [deg].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = YmdOptions::default().beta_max_deg))]
    pub beta_max_deg: f64,
    /// Points each way of the steer x slip grid (odd) [-].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = YmdOptions::default().grid))]
    pub grid: usize,
}

impl Default for YmdOptions {
    fn default() -> Self {
        YmdOptions {
            speed_kph: 60.0,
            steer_max_deg: 12.0,
            beta_max_deg: 12.0,
            grid: 31,
        }
    }
}

impl YmdOptions {
    /// Check the values.
    pub fn check(&self) -> Result<()> {
        if !(self.speed_kph > 1.0 && self.speed_kph < 500.0) {
            bail!("--speed-kph {}: a speed from 1 to 500 km/h", self.speed_kph);
        }
        for (k, v) in [("--steer-max-deg", self.steer_max_deg), ("--beta-max-deg", self.beta_max_deg)] {
            if !(v > 0.0 && v <= 45.0) {
                bail!("{k} {v}: an angle in (0, 45] deg");
            }
        }
        if !(3..=101).contains(&self.grid) {
            bail!("--grid {}: 3 to 101 points", self.grid);
        }
        Ok(())
    }
}
