//! What `kingpin lap` and `kingpin gg` are asked: the car file (a point mass: friction per
//! direction, aero, powertrain, brakes), the track (a built-in, distance and curvature, or
//! segments) and the start.
//!
//! The car file, SI with units in the key names, converted here:
//!
//! ```toml
//! name = "Gp2Dummy"
//! mass_kg = 728.0
//! tyres = 1                  # tyres sharing the load the friction laws take (1: the car's)
//! ellipse_exponent = 2.0
//! rolling_resistance = 0.0
//! rotating_mass_factor = 1.0
//! [friction]
//! mu_x = 1.15
//! mu_y = 1.40
//! dmu_x_per_kn = -0.0115     # change of mu per kN on one tyre
//! dmu_y_per_kn = -0.014
//! fz0_kn = 0.0               # the load at which mu is mu_x / mu_y
//! scale_x = 1.0              # rig grip to road grip (0.5-0.7 common)
//! scale_y = 1.0
//! [aero]
//! rho_kg_m3 = 1.22
//! cl_a_m2 = 3.1              # downforce positive
//! cd_a_m2 = 1.0
//! [powertrain]               # power_kw and efficiency, or an engine:
//! torque_curve = [[0, 200], [3000, 300], [7000, 430], [10000, 380]]   # rpm, N m
//! gears = [10.0, 7.8, 6.1, 7.8, 5.2, 4.5, 4.0]
//! final_drive = 1.0
//! efficiency = 0.95
//! tyre_radius_m = 0.32
//! [brakes]
//! force_n = 21875.0          # or torque_nm at the powertrain's tyre radius
//! ```

use crate::error::{bail, Error, Result};
use kingpin_vehicle::car::{Aero, Friction, PointMass, Powertrain};
use kingpin_vehicle::track::{Segment, Track};
use serde::Deserialize;
use std::path::Path;

/// The car file as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CarFile {
    /// Name.
    pub name: String,
    /// Mass with driver \[kg\].
    pub mass_kg: f64,
    /// Tyres sharing the load the friction laws take.
    #[serde(default = "four")]
    pub tyres: f64,
    /// Friction ellipse exponent.
    #[serde(default = "two")]
    pub ellipse_exponent: f64,
    /// Rolling resistance coefficient.
    #[serde(default)]
    pub rolling_resistance: f64,
    /// Rotating-mass factor.
    #[serde(default = "one")]
    pub rotating_mass_factor: f64,
    /// `[friction]`.
    pub friction: FrictionSpec,
    /// `[aero]`.
    #[serde(default)]
    pub aero: AeroSpec,
    /// `[powertrain]`.
    pub powertrain: PowertrainSpec,
    /// `[brakes]`.
    pub brakes: BrakeSpec,
}

fn four() -> f64 {
    4.0
}
fn two() -> f64 {
    2.0
}
fn one() -> f64 {
    1.0
}

/// `[friction]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrictionSpec {
    /// Longitudinal friction at the reference load.
    pub mu_x: f64,
    /// Lateral friction at the reference load.
    pub mu_y: f64,
    /// Change of mu_x per kN on one tyre.
    #[serde(default)]
    pub dmu_x_per_kn: f64,
    /// Change of mu_y per kN on one tyre.
    #[serde(default)]
    pub dmu_y_per_kn: f64,
    /// The reference load on one tyre \[kN\].
    #[serde(default)]
    pub fz0_kn: f64,
    /// Scale on mu_x.
    #[serde(default = "one")]
    pub scale_x: f64,
    /// Scale on mu_y.
    #[serde(default = "one")]
    pub scale_y: f64,
}

/// `[aero]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroSpec {
    /// Air density.
    #[serde(default = "rho")]
    pub rho_kg_m3: f64,
    /// Lift area, downforce positive.
    #[serde(default)]
    pub cl_a_m2: f64,
    /// Drag area.
    #[serde(default)]
    pub cd_a_m2: f64,
}

fn rho() -> f64 {
    1.2
}

impl Default for AeroSpec {
    fn default() -> Self {
        AeroSpec {
            rho_kg_m3: 1.2,
            cl_a_m2: 0.0,
            cd_a_m2: 0.0,
        }
    }
}

/// `[powertrain]`: a power limit, or an engine.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PowertrainSpec {
    /// Power at the engine \[kW\].
    pub power_kw: Option<f64>,
    /// (rpm, N m) points.
    pub torque_curve: Option<Vec<[f64; 2]>>,
    /// Gear ratios.
    pub gears: Option<Vec<f64>>,
    /// Final drive.
    #[serde(default = "one")]
    pub final_drive: f64,
    /// Efficiency to the wheels.
    #[serde(default = "one")]
    pub efficiency: f64,
    /// Driven tyres' radius \[m\].
    pub tyre_radius_m: Option<f64>,
}

/// `[brakes]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BrakeSpec {
    /// Largest braking force at the wheels \[N\].
    pub force_n: Option<f64>,
    /// Or the largest braking torque at the wheels [N m], over the powertrain's tyre radius.
    pub torque_nm: Option<f64>,
}

/// Read a car file into the point-mass car (checked, each bad value naming its key and file).
pub fn read_car(path: &Path) -> Result<(String, PointMass)> {
    let f: CarFile = crate::files::read_toml(path)?;
    let file = path.display();
    let p = &f.powertrain;
    let powertrain = match (p.power_kw, &p.torque_curve) {
        (Some(kw), None) => Powertrain::Power {
            power_w: kw * 1e3,
            efficiency: p.efficiency,
        },
        (None, Some(curve)) => Powertrain::Engine {
            torque_curve: curve.iter().map(|c| (c[0], c[1])).collect(),
            gears: p.gears.clone().unwrap_or_default(),
            final_drive: p.final_drive,
            efficiency: p.efficiency,
            tyre_radius: p.tyre_radius_m.unwrap_or(f64::NAN),
        },
        _ => bail!("{file}: [powertrain] takes power_kw, or torque_curve with gears and tyre_radius_m (one of them)"),
    };
    let brake_force = match (f.brakes.force_n, f.brakes.torque_nm) {
        (Some(n), None) => n,
        (None, Some(t)) => match p.tyre_radius_m {
            Some(r) if r > 0.0 => t / r,
            _ => bail!("{file}: [brakes] torque_nm needs [powertrain] tyre_radius_m"),
        },
        _ => bail!("{file}: [brakes] takes force_n or torque_nm (one of them)"),
    };
    let fr = &f.friction;
    let friction = |mu: f64, dmu: f64, scale: f64| Friction {
        mu0: mu,
        dmu_dfz: dmu * 1e-3,
        fz0: fr.fz0_kn * 1e3,
        scale,
    };
    let car = PointMass {
        mass: f.mass_kg,
        friction_x: friction(fr.mu_x, fr.dmu_x_per_kn, fr.scale_x),
        friction_y: friction(fr.mu_y, fr.dmu_y_per_kn, fr.scale_y),
        tyres: f.tyres,
        ellipse_exponent: f.ellipse_exponent,
        aero: Aero {
            rho: f.aero.rho_kg_m3,
            cl_a: f.aero.cl_a_m2,
            cd_a: f.aero.cd_a_m2,
        },
        powertrain,
        brake_force,
        rolling_resistance: f.rolling_resistance,
        rotating_mass_factor: f.rotating_mass_factor,
    };
    car.check().map_err(|e| Error::invalid(format!("{file}: {e}")))?;
    Ok((f.name, car))
}

/// A segments track file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct SegmentsFile {
    name: Option<String>,
    #[serde(default = "yes")]
    closed: bool,
    segment: Vec<SegmentSpec>,
}

fn yes() -> bool {
    true
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct SegmentSpec {
    straight_m: Option<f64>,
    radius_m: Option<f64>,
    angle_deg: Option<f64>,
}

/// The track a `TRACK` argument names: `skidpad`, `acceleration`, a `.toml` of segments
/// (`[[segment]] straight_m = ..` or `radius_m = .., angle_deg = ..`, radius positive left;
/// `closed`, default true), an x, y centre-line CSV with an `x_m,y_m[,...]` header (TUMFTM's
/// raceline form), or a text/CSV file of distance \[m\] and curvature [1/m] columns
/// (OpenLapSim's; lines that are not two numbers are counted and said), a lap unless `open`.
/// Returns the track and what was skipped.
pub fn read_track(arg: &str, step: f64, open: bool) -> Result<(Track, Vec<String>)> {
    if !(step > 0.0 && step <= 10.0) {
        bail!("--step-m {step}: the step is 0 to 10 m");
    }
    match arg {
        "skidpad" => return Ok((Track::skidpad(), Vec::new())),
        "acceleration" => return Ok((Track::acceleration(), Vec::new())),
        _ => {}
    }
    let path = Path::new(arg);
    let text = crate::files::read_text(path)?;
    let name = path
        .file_name()
        .map_or_else(|| arg.to_string(), |n| n.to_string_lossy().into_owned());
    let invalid = |e: kingpin_vehicle::VehicleError| Error::invalid(format!("{}: {e}", path.display()));
    if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("toml")) {
        let f: SegmentsFile = crate::files::parse_toml(&text, path)?;
        let mut segs = Vec::new();
        for (i, s) in f.segment.iter().enumerate() {
            segs.push(match (s.straight_m, s.radius_m, s.angle_deg) {
                (Some(l), None, None) => Segment::Straight { length: l },
                (None, Some(r), Some(a)) => Segment::Arc {
                    radius: r,
                    angle: a.to_radians(),
                },
                _ => bail!("{}: segment {}: give straight_m, or radius_m with angle_deg", path.display(), i + 1),
            });
        }
        let t = Track::from_segments(&f.name.unwrap_or(name), &segs, step, f.closed && !open).map_err(invalid)?;
        return Ok((t, Vec::new()));
    }
    // TUMFTM's raceline CSV: `# x_m,y_m,w_tr_right_m,w_tr_left_m`, a closed centre line
    let first = text.lines().find(|l| !l.trim().is_empty()).unwrap_or("").to_ascii_lowercase();
    if first.contains("x_m") {
        let mut xy = Vec::new();
        for (k, line) in text.lines().enumerate() {
            let l = line.trim();
            if l.is_empty() || l.starts_with('#') || l.to_ascii_lowercase().contains("x_m") {
                continue;
            }
            let cells: Vec<Option<f64>> = l.split([',', ';']).map(|c| c.trim().parse::<f64>().ok()).collect();
            match (cells.first().copied().flatten(), cells.get(1).copied().flatten()) {
                (Some(x), Some(y)) => xy.push((x, y)),
                _ => bail!("{}: line {}: x_m and y_m must be numbers", path.display(), k + 1),
            }
        }
        let t = Track::from_xy(&name, &xy, step, !open).map_err(invalid)?;
        return Ok((t, Vec::new()));
    }
    let mut points = Vec::new();
    let mut skipped = Vec::new();
    for (k, line) in text.lines().enumerate() {
        let cells: Vec<&str> = line
            .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
            .filter(|c| !c.is_empty())
            .collect();
        let nums: Option<Vec<f64>> = cells.iter().map(|c| c.parse::<f64>().ok()).collect();
        match nums {
            Some(v) if v.len() >= 2 => points.push((v[0], v[1])),
            _ if line.trim().is_empty() => {}
            _ => skipped.push(k + 1),
        }
    }
    let mut notes = Vec::new();
    if !skipped.is_empty() {
        if skipped.len() > 3 || skipped.iter().any(|l| *l > 3) {
            bail!(
                "{}: lines {} are not two numbers (distance m, curvature 1/m)",
                path.display(),
                skipped.iter().take(10).map(|l| l.to_string()).collect::<Vec<_>>().join(", ")
            );
        }
        notes.push(format!(
            "{}: {} header line(s) skipped ({})",
            path.display(),
            skipped.len(),
            skipped.iter().map(|l| l.to_string()).collect::<Vec<_>>().join(", ")
        ));
    }
    let t = Track::from_curvature(&name, &points, step, !open).map_err(invalid)?;
    Ok((t, notes))
}

/// The options of `kingpin lap`.
// the unit brackets ([m], [km/h]) of the docs are clap help text, not links
#[allow(rustdoc::broken_intra_doc_links)]
#[derive(Clone, Debug, Deserialize)]
#[serde(default, deny_unknown_fields)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct LapOptions {
    /// Resample the track at this step [m].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = LapOptions::default().step_m))]
    pub step_m: f64,
    /// Start speed [km/h] (0: standing; default: a flying lap on a closed track, standing on an
    /// open one).
    #[cfg_attr(feature = "clap", arg(long))]
    pub start_kph: Option<f64>,
    /// The track does not close (a sprint): its end is not joined to its start.
    #[cfg_attr(feature = "clap", arg(long))]
    pub open: bool,
}

impl Default for LapOptions {
    fn default() -> Self {
        LapOptions {
            step_m: 1.0,
            start_kph: None,
            open: false,
        }
    }
}

/// The options of `kingpin gg`.
// the unit brackets of the docs are clap help text, not links
#[allow(rustdoc::broken_intra_doc_links)]
#[derive(Clone, Debug, Deserialize)]
#[serde(default, deny_unknown_fields)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct GgOptions {
    /// Speeds [km/h], comma-separated.
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ',', default_values_t = GgOptions::default().speeds_kph))]
    pub speeds_kph: Vec<f64>,
    /// Lateral accelerations per speed, -ay_max to ay_max [-].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = GgOptions::default().points))]
    pub points: usize,
}

impl Default for GgOptions {
    fn default() -> Self {
        GgOptions {
            speeds_kph: vec![50.0, 100.0, 200.0],
            points: 37,
        }
    }
}
