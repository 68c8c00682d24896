//! The run: the vehicle file's car and tyre through the four-wheel model at one speed.

use super::spec::*;
use crate::error::{Context, Result};
use kingpin_vehicle::ymd::{ymd, FourWheel, Ymd};
use std::path::{Path, PathBuf};

/// A yaw-moment diagram of a vehicle.
pub struct YmdRun {
    /// The vehicle file.
    pub file: PathBuf,
    /// The vehicle's name.
    pub name: String,
    /// The tyre's name.
    pub tyre: String,
    /// The diagram.
    pub diagram: Ymd,
    /// The files' warnings.
    pub warnings: Vec<String>,
}

impl YmdRun {
    /// The diagram of the vehicle file `path` (its masses, roll stiffnesses and tyre, the same
    /// tyre on both axles; no toe or camber: the four-wheel model's first layer).
    pub fn run(path: &Path, a: &YmdOptions) -> Result<YmdRun> {
        a.check()?;
        let mut v = crate::steer::read_vehicle(path)?;
        v.require(&path.display().to_string(), "kingpin ymd")?;
        let base = path.parent().unwrap_or(Path::new("."));
        let (tyre, _, tyre_warnings) = crate::steer::vehicle_tyre(&v, base, crate::tyre::Checks::default())
            .with_context(|| format!("{}: its tyre", path.display()))?;
        let warnings = [std::mem::take(&mut v.warnings), tyre_warnings].concat();
        let car = FourWheel {
            chassis: &v.chassis,
            front: tyre.as_ref(),
            rear: tyre.as_ref(),
            toe: (0.0, 0.0),
            camber: (0.0, 0.0),
        };
        let diagram = ymd(
            &car,
            a.speed_kph / 3.6,
            a.steer_max_deg.to_radians(),
            a.beta_max_deg.to_radians(),
            a.grid,
        );
        Ok(YmdRun {
            file: path.to_path_buf(),
            name: v.name.clone(),
            tyre: tyre.name(),
            diagram,
            warnings,
        })
    }
}
