//! The run: the linkage, transfer, toe need, loads and extras of a vehicle, to a typed outcome.

use super::spec::*;
use crate::error::{bail, Context, Result};
use kingpin_steer::analysis::{analyse, SteerReport};
use kingpin_steer::vehicle::Vehicle;
use std::path::{Path, PathBuf};

/// `kingpin steer`: the analyses of a vehicle file with its tyre, and the steering loads when
/// asked for.
pub struct Steering {
    /// The tyre file's warnings.
    pub warnings: Vec<String>,
    /// The vehicle file.
    pub file: PathBuf,
    /// The tyre's file (or a note that it is inline).
    pub tyre_path: PathBuf,
    /// The vehicle, with the options applied.
    pub vehicle: Vehicle,
    /// The analyses: all of them, or the linkage's alone for a geometry-only file.
    pub analyses: Analyses,
    /// The torque chain (with `loads`).
    pub loads: Option<Loads>,
    /// The wheel loads at `--transfer-at-g`.
    pub turns: Vec<kingpin_steer::transfer::Turn>,
    /// The banked turn.
    pub banked: Option<kingpin_steer::transfer::Banked>,
    /// `--toe-overlay`: the file and its rows beside the linkage.
    pub toe_overlay: Option<(PathBuf, Vec<ToeOverlayRow>)>,
    /// `--box-ratio`: the rack against a box of that ratio.
    pub steering_box: Option<BoxComparison>,
    /// `--swamy-chain`: the paper's torque chain, formula by formula.
    pub swamy_chain: Option<Vec<kingpin_steer::loads::Check>>,
    /// `--wrench`: the left wheel's steer \[rad\] and the wrench's kingpin moment by source.
    pub wrench: Option<(f64, kingpin_steer::loads::KingpinMoment)>,
}

impl Steering {
    /// Analyse the vehicle file `path` with the options applied.
    pub fn run(path: &Path, a: &SteerOptions) -> Result<Steering> {
        let mut v = read_vehicle(path)?;
        a.apply(&mut v)?;
        let base = path.parent().unwrap_or(Path::new("."));
        let file = path.display().to_string();
        // a geometry-only file: the linkage's analyses alone, and a clear refusal of the rest
        let needs_more = [
            (a.loads, "--loads"),
            (!a.transfer_at_g.is_empty(), "--transfer-at-g"),
            (a.bank_deg.is_some(), "--bank-deg"),
            (a.toe_overlay.is_some(), "--toe-overlay"),
            (a.ay_g.is_some(), "--ay-g"),
            (a.optimise.is_some(), "--optimise"),
        ];
        if !v.missing.is_empty() {
            if let Some((_, what)) = needs_more.iter().find(|(asked, _)| *asked) {
                v.require(&file, what)?;
            }
        }
        let (analyses, tyre_path, warnings, loads) = if v.missing.is_empty() {
            let (tyre, tyre_path, tyre_warnings) = vehicle_tyre(&v, base, a.checks())?;
            let warnings = [v.warnings.clone(), tyre_warnings].concat();
            let r = analyse(&v, tyre.as_ref()).with_context(|| format!("{}: analysis", path.display()))?;
            let loads = if a.loads {
                Some(steering_loads(a, &v, tyre.as_ref(), &r).with_context(|| format!("{}: steering loads", path.display()))?)
            } else {
                None
            };
            (Analyses::Complete(Box::new(r)), tyre_path, warnings, loads)
        } else {
            let g = kingpin_steer::analysis::analyse_geometry(&v).with_context(|| format!("{}: analysis", path.display()))?;
            let note = format!(
                "{}: a geometry-only file (no {}): the static geometry and steer kinematics alone",
                file,
                v.missing.join(", ")
            );
            let warnings = [v.warnings.clone(), vec![note]].concat();
            (
                Analyses::GeometryOnly(Box::new(g)),
                PathBuf::from("(none: a geometry-only vehicle file)"),
                warnings,
                None,
            )
        };
        let (turns, banked) = transfers(a, &v)?;
        let wrench = wrench(a, &v)?;
        let ratio = match &analyses {
            Analyses::Complete(r) => r.geometry.steering_ratio,
            Analyses::GeometryOnly(g) => g.steering_ratio,
        };
        let steering_box = steering_box(a, &v, ratio, loads.as_ref())?;
        let toe_overlay = match (&a.toe_overlay, &analyses) {
            (Some(f), Analyses::Complete(r)) => Some((f.clone(), toe_overlay(f, &v, r)?)),
            _ => None,
        };
        let swamy_chain = if a.swamy_chain {
            let (i, published) = kingpin_steer::loads::swamy_2020();
            Some(kingpin_steer::loads::seed_chain(&i, &published).map_err(crate::Error::invalid)?)
        } else {
            None
        };
        Ok(Steering {
            warnings,
            file: path.to_path_buf(),
            tyre_path,
            vehicle: v,
            analyses,
            loads,
            turns,
            banked,
            wrench,
            swamy_chain,
            steering_box,
            toe_overlay,
        })
    }

    /// All the analyses, when the vehicle file is complete.
    pub fn result(&self) -> Option<&SteerReport> {
        match &self.analyses {
            Analyses::Complete(r) => Some(r),
            Analyses::GeometryOnly(_) => None,
        }
    }

    /// The linkage's own analyses: the result's, or the geometry-only file's.
    pub fn geometry(&self) -> &kingpin_steer::analysis::Geometry {
        match &self.analyses {
            Analyses::Complete(r) => &r.geometry,
            Analyses::GeometryOnly(g) => g,
        }
    }
}

/// The torque chain of `--loads`.
#[derive(serde::Serialize)]
pub struct Loads {
    /// How the turns are paced.
    pub pace: kingpin_steer::manoeuvre::Pace,
    /// "radius" (the radius range) or "steer" (a steering-wheel angle sweep at one speed).
    pub manoeuvre: &'static str,
    /// Steady left turns over the radius range or the steer sweep.
    pub turns: Vec<kingpin_steer::manoeuvre::ChainPoint>,
    /// Radii \[m\] (or steering-wheel angles \[deg\]) that cannot be driven so, and why.
    pub skipped: Vec<(f64, String)>,
    /// Parking friction.
    pub parking_friction: f64,
    /// Parking from straight ahead to full lock.
    pub parking: Option<Vec<kingpin_steer::manoeuvre::ChainPoint>>,
    /// Why parking could not be computed (a tyre without a contact patch).
    pub parking_error: Option<String>,
    /// Parking with the inner wheel at `--parking-at-deg`: the steering-wheel angle found.
    pub parking_at: Option<kingpin_steer::manoeuvre::ChainPoint>,
}

pub(super) fn steering_loads(a: &SteerOptions, v: &Vehicle, tyre: &dyn kingpin_tire::TireModel, r: &SteerReport) -> Result<Loads> {
    use kingpin_steer::manoeuvre::{lock_angles, parking, turn_each, Pace};
    let pace = match (a.speed_kph, v.analysis.lateral_acceleration_g) {
        (Some(kph), _) => {
            if !(kph.is_finite() && kph > 0.5) {
                bail!("--speed-kph {kph}: must be above 0.5 km/h (standstill is the parking case)");
            }
            Pace::Speed(kph / 3.6)
        }
        (None, Some(g)) => Pace::LateralAcceleration(g * kingpin_steer::transfer::G),
        (None, None) => Pace::LateralAcceleration(0.9 * r.peak_ay.0.min(r.peak_ay_milliken.ay)),
    };
    if !(a.parking_friction.is_finite() && a.parking_friction >= 0.0) {
        bail!("--parking-friction {}: must be >= 0", a.parking_friction);
    }
    let (mut turns, mut skipped) = (Vec::new(), Vec::new());
    let manoeuvre = match (a.steer_sweep_deg, pace) {
        (Some(max), Pace::Speed(u)) => {
            if !(max.is_finite() && max > 0.0) {
                bail!("--steer-sweep-deg {max}: must be positive");
            }
            for k in 1..=12 {
                let sw = max * k as f64 / 12.0;
                match kingpin_steer::manoeuvre::steer_point(v, tyre, u, sw / DEG) {
                    Ok(p) => turns.push(p),
                    Err(e) => skipped.push((sw, e.to_string())),
                }
            }
            "steer"
        }
        _ => {
            let radii: Vec<f64> = r.toe.iter().map(|t| t.need.radius).collect();
            for (radius, point) in turn_each(v, tyre, &radii, pace)? {
                match point {
                    Ok(p) => turns.push(p),
                    Err(e) => skipped.push((radius, e.to_string())),
                }
            }
            "radius"
        }
    };
    if turns.is_empty() {
        bail!(
            "no radius of the range can be driven so: {}",
            skipped.first().map_or(String::new(), |s| s.1.clone())
        );
    }
    let patch = parking_patch(a)?;
    let (parking, parking_error) = match parking(v, tyre, &lock_angles(v, 20), a.parking_friction, patch) {
        Ok(p) => (Some(p), None),
        Err(e) => (None, Some(e.to_string())),
    };
    let parking_at = match a.parking_at_deg {
        None => None,
        Some(deg) => {
            if !(deg.is_finite() && deg > 0.0 && deg < 80.0) {
                bail!("--parking-at-deg {deg}: must be a road-wheel angle in (0, 80) deg");
            }
            let Some(sw) = kingpin_steer::manoeuvre::angle_for_steer(v, deg / DEG, true)? else {
                bail!("--parking-at-deg {deg}: the inner wheel does not reach {deg} deg within the rack's travel");
            };
            Some(kingpin_steer::manoeuvre::parking(v, tyre, &[sw], a.parking_friction, patch)?.remove(0))
        }
    };
    Ok(Loads {
        pace,
        manoeuvre,
        turns,
        skipped,
        parking_friction: a.parking_friction,
        parking,
        parking_error,
        parking_at,
    })
}

/// The parking contact patch the options give (the tyre's when none).
pub(super) fn parking_patch(a: &SteerOptions) -> Result<kingpin_steer::manoeuvre::Patch> {
    use kingpin_steer::manoeuvre::Patch;
    let mm = |name: &str, v: f64| -> Result<f64> {
        if !(v.is_finite() && v > 5.0 && v < 2000.0) {
            bail!("--{name} {v}: must be a size in mm between 5 and 2000");
        }
        Ok(v * 1e-3)
    };
    Ok(match (a.patch_length_mm, a.patch_width_mm, a.patch_diameter_mm) {
        (Some(l), Some(w), None) => Patch::LengthWidth(mm("patch-length-mm", l)?, mm("patch-width-mm", w)?),
        (None, None, Some(d)) => Patch::Diameter(mm("patch-diameter-mm", d)?),
        (None, None, None) => Patch::FromTyre,
        _ => bail!("give the parking patch as --patch-length-mm with --patch-width-mm, or --patch-diameter-mm"),
    })
}

/// The turns `--transfer-at-g` and `--bank-deg` ask for.
pub(super) fn transfers(
    a: &SteerOptions,
    v: &Vehicle,
) -> Result<(Vec<kingpin_steer::transfer::Turn>, Option<kingpin_steer::transfer::Banked>)> {
    use kingpin_steer::transfer::{banked, turn, G};
    let mut turns = Vec::new();
    for g in &a.transfer_at_g {
        if !(g.is_finite() && g.abs() <= kingpin_steer::vehicle::MAX_AY_G) {
            bail!("--transfer-at-g {g}: must be within +-10 g (negative: a right turn)");
        }
        turns.push(turn(&v.chassis, g * G, G));
    }
    let bank = match (a.bank_deg, a.turn_radius_m, a.turn_speed_kph) {
        (Some(b), Some(r), Some(kph)) => {
            if !(b.is_finite() && b.abs() < 60.0) {
                bail!("--bank-deg {b}: must be within +-60 deg");
            }
            if !(r.is_finite() && r > 0.5 * v.chassis.track_front) {
                bail!("--turn-radius-m {r}: must be above half the track");
            }
            if !(kph.is_finite() && kph > 0.0 && kph < 500.0) {
                bail!("--turn-speed-kph {kph}: must be in (0, 500) km/h");
            }
            Some(banked(&v.chassis, b / DEG, r, kph / 3.6, true))
        }
        (None, None, None) => None,
        _ => bail!("a banked turn needs --bank-deg, --turn-radius-m and --turn-speed-kph"),
    };
    Ok((turns, bank))
}

/// `--wrench`: the vector kingpin moment of a contact-patch wrench at the left wheel.
pub(super) fn wrench(a: &SteerOptions, v: &Vehicle) -> Result<Option<(f64, kingpin_steer::loads::KingpinMoment)>> {
    use kingpin_steer::geometry::Vec3;
    if a.wrench.is_empty() {
        return Ok(None);
    }
    let w = &a.wrench;
    if !(w.len() == 3 || w.len() == 6) || w.iter().any(|x| !x.is_finite()) {
        bail!(
            "--wrench: give Fx,Fy,Fz or Fx,Fy,Fz,Mx,My,Mz (numbers, N and N m), got {} values",
            w.len()
        );
    }
    let m = if w.len() == 6 { Vec3::new(w[3], w[4], w[5]) } else { Vec3::zeros() };
    let steer = a.wrench_steer_deg.unwrap_or(0.0);
    if !(steer.is_finite() && (0.0..80.0).contains(&steer)) {
        bail!("--wrench-steer-deg {steer}: must be in [0, 80) deg (a left turn)");
    }
    let sw = if steer == 0.0 {
        0.0
    } else {
        kingpin_steer::manoeuvre::angle_for_steer(v, steer / DEG, true)?
            .with_context(|| format!("--wrench-steer-deg {steer}: the left wheel does not reach it within the rack's travel"))?
    };
    let mut solver = kingpin_steer::kinematics::Solver::new(v.left)?;
    let dir = solver.left_turn_rack_sign()?;
    let st = solver.solve(0.0, dir * sw * v.rack_gain / (2.0 * std::f64::consts::PI))?;
    Ok(Some((
        st.steer,
        kingpin_steer::loads::wheel_moment(&st, Vec3::new(w[0], w[1], w[2]), m),
    )))
}

/// A rack against a steering box of a given ratio (`kingpin steer --box-ratio`).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BoxComparison {
    /// The box's overall ratio (steering-wheel angle per road-wheel angle) [-].
    pub ratio: f64,
    /// Its efficiency [-].
    pub efficiency: f64,
    /// The left road wheel's steer from full right to full left lock \[rad\].
    pub road_wheel_lock_to_lock: f64,
    /// The box's steering-wheel turns for that.
    pub box_turns: f64,
    /// The vehicle's rack: the overall ratio at centre (steering-wheel per road-wheel angle, as
    /// the summary's `steering_ratio`).
    pub rack_ratio: f64,
    /// The rack's steering-wheel turns lock to lock.
    pub rack_turns: f64,
    /// The corner's steering arm at centre, rack travel per radian about the kingpin axis \[m\].
    pub steering_arm: f64,
    /// The rack travel per pinion turn of the box's ratio for that arm \[m\].
    pub equivalent_rack_per_turn: f64,
    /// With `--loads`: the parking peak's steering-wheel torque through the box and through
    /// this rack [N m].
    pub parking_wheel_torque: Option<(f64, f64)>,
}

/// `--box-ratio`.
pub(super) fn steering_box(a: &SteerOptions, v: &Vehicle, rack_ratio: f64, loads: Option<&Loads>) -> Result<Option<BoxComparison>> {
    let Some(ratio) = a.box_ratio else {
        return Ok(None);
    };
    if !(ratio.is_finite() && ratio > 1.0 && ratio < 100.0) {
        bail!("--box-ratio {ratio}: must be an overall ratio in (1, 100)");
    }
    if !(a.box_efficiency > 0.0 && a.box_efficiency <= 1.0) {
        bail!("--box-efficiency {}: must be in (0, 1]", a.box_efficiency);
    }
    let b = kingpin_steer::gear::SteeringBox {
        ratio,
        efficiency: a.box_efficiency,
    };
    let mut solver = kingpin_steer::kinematics::Solver::new(v.left)?;
    let centre = solver.solve(0.0, 0.0)?;
    let rate = solver.axis_rate(&centre);
    let arm = 1.0 / rate.abs();
    let (full_left, full_right) = (solver.solve(0.0, v.rack_travel)?.steer, solver.solve(0.0, -v.rack_travel)?.steer);
    let lock = (full_left - full_right).abs();
    let per_turn = v.rack_gain;
    let parking_wheel_torque = loads.and_then(|l| l.parking.as_ref()).and_then(|p| {
        p.iter()
            .max_by(|x, y| x.wheel_torque.0.abs().total_cmp(&y.wheel_torque.0.abs()))
            .map(|w| {
                let m = w.wheels.0.kingpin.total + w.wheels.1.kingpin.total;
                (b.wheel_torque(m.abs()), w.wheel_torque.0.abs())
            })
    });
    Ok(Some(BoxComparison {
        ratio,
        efficiency: a.box_efficiency,
        road_wheel_lock_to_lock: lock,
        box_turns: b.turns_lock_to_lock(lock),
        rack_ratio,
        rack_turns: 2.0 * v.rack_travel / per_turn,
        steering_arm: arm,
        equivalent_rack_per_turn: b.equivalent_rack_travel_per_turn(arm),
        parking_wheel_torque,
    }))
}

/// One row of a `--toe-overlay` table beside the linkage \[rad, m\].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ToeOverlayRow {
    /// Turn radius \[m\].
    pub radius: f64,
    /// Outer and inner wheel toe as given \[rad\].
    pub outer: f64,
    /// Inner.
    pub inner: f64,
    /// Outer minus inner as given (or computed from the two) \[rad\].
    pub difference: f64,
    /// The linkage's outer-minus-inner steer at that radius (interpolated in the Ackermann angle
    /// L/R over the analysis radii; none outside them) \[rad\].
    pub linkage: Option<f64>,
}

/// Read a `--toe-overlay` table and put the linkage's toe difference beside each row.
pub(super) fn toe_overlay(path: &Path, v: &Vehicle, r: &SteerReport) -> Result<Vec<ToeOverlayRow>> {
    let text = crate::files::read_text(path)?;
    let mut rows = Vec::new();
    let mut header_seen = false;
    for (k, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        if !header_seen {
            header_seen = true;
            if line.split(',').next().is_some_and(|c| c.trim().parse::<f64>().is_err()) {
                continue; // the header row
            }
        }
        let cells: Vec<f64> = line
            .split(',')
            .map(|c| c.trim().parse::<f64>())
            .collect::<std::result::Result<_, _>>()
            .map_err(|_| crate::Error::invalid(format!("{}:{}: not numbers: {line}", path.display(), k + 1)))?;
        if !(3..=4).contains(&cells.len()) || cells.iter().any(|c| !c.is_finite()) || !(cells[0] > 0.0) {
            bail!(
                "{}:{}: give radius_m, outer_deg, inner_deg[, difference_deg] (a positive radius)",
                path.display(),
                k + 1
            );
        }
        let (outer, inner) = (cells[1] / DEG, cells[2] / DEG);
        let difference = cells.get(3).map_or(outer - inner, |d| d / DEG);
        rows.push(ToeOverlayRow {
            radius: cells[0],
            outer,
            inner,
            difference,
            linkage: linkage_difference_at(v, r, cells[0]),
        });
    }
    if rows.is_empty() {
        bail!("{}: no rows", path.display());
    }
    Ok(rows)
}

/// The linkage's outer-minus-inner steer at turn radius `radius`, interpolated in the
/// Ackermann angle over the analysis radii.
pub(super) fn linkage_difference_at(v: &Vehicle, r: &SteerReport, radius: f64) -> Option<f64> {
    let x = v.chassis.wheelbase / radius;
    let pts: Vec<(f64, f64)> = r.toe.iter().map(|t| (t.need.ackermann_angle, t.linkage_difference)).collect();
    pts.windows(2).find_map(|w| {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        let (lo, hi) = (x0.min(x1), x0.max(x1));
        (x >= lo - 1e-12 && x <= hi + 1e-12 && x1 != x0).then(|| y0 + (y1 - y0) * (x - x0) / (x1 - x0))
    })
}

/// What `kingpin steer` computed.
#[derive(Debug, Clone)]
pub enum Analyses {
    /// A complete vehicle file: everything.
    Complete(Box<SteerReport>),
    /// A geometry-only file: the linkage alone.
    GeometryOnly(Box<kingpin_steer::analysis::Geometry>),
}
