//! The runs: the car driven round the track, and its envelope at given speeds.

use super::spec::*;
use crate::error::{bail, Error, Result};
use kingpin_vehicle::car::PointMass;
use kingpin_vehicle::envelope::{gg_v, Slice};
use kingpin_vehicle::{lap, Lap, Start, Track};
use std::path::{Path, PathBuf};

/// A lap driven.
pub struct LapRun {
    /// The car file and the car's name.
    pub car_file: PathBuf,
    /// The car's name.
    pub name: String,
    /// The car.
    pub car: PointMass,
    /// The track.
    pub track: Track,
    /// How it started.
    pub start: Start,
    /// The lap.
    pub lap: Lap,
    /// What the readers skipped.
    pub notes: Vec<String>,
}

impl LapRun {
    /// Drive the car of `car_file` round `track` (see [`read_track`]).
    pub fn run(car_file: &Path, track: &str, a: &LapOptions) -> Result<LapRun> {
        let (name, car) = read_car(car_file)?;
        let (track, notes) = read_track(track, a.step_m, a.open)?;
        let start = match a.start_kph {
            Some(v) if !(0.0..500.0).contains(&v) => bail!("--start-kph {v}: a speed from 0 to 500 km/h"),
            Some(v) => Start::From(v / 3.6),
            None if track.closed => Start::Flying,
            None => Start::From(0.0),
        };
        let l = lap(&car, &track, start).map_err(|e| Error::invalid(e.to_string()))?;
        Ok(LapRun {
            car_file: car_file.to_path_buf(),
            name,
            car,
            track,
            start,
            lap: l,
            notes,
        })
    }

    /// Times of the lap's thirds \[s\].
    pub fn sectors(&self) -> [f64; 3] {
        let e = &self.lap.elapsed;
        let n = e.len() - 1;
        let (a, b) = (n / 3, 2 * n / 3);
        [e[a], e[b] - e[a], e[n] - e[b]]
    }
}

/// The envelope of a car.
pub struct GgRun {
    /// The car's name.
    pub name: String,
    /// The slices.
    pub slices: Vec<Slice>,
}

impl GgRun {
    /// The envelope of the car of `car_file` at the asked speeds.
    pub fn run(car_file: &Path, a: &GgOptions) -> Result<GgRun> {
        let (name, car) = read_car(car_file)?;
        if a.speeds_kph.is_empty() {
            bail!("--speeds-kph: give one speed at least");
        }
        if let Some(v) = a.speeds_kph.iter().find(|v| !(**v > 0.0 && **v < 500.0)) {
            bail!("--speeds-kph {v}: speeds from 0 to 500 km/h");
        }
        if !(3..=721).contains(&a.points) {
            bail!("--points {}: 3 to 721", a.points);
        }
        let speeds: Vec<f64> = a.speeds_kph.iter().map(|v| v / 3.6).collect();
        Ok(GgRun {
            name,
            slices: gg_v(&car, &speeds, a.points),
        })
    }
}
