//! The run: the EPS map of a vehicle to a typed outcome (map, assist, parking, motor).

use super::spec::*;
use crate::error::{bail, Context, Result};
use kingpin_steer::eps::{Boost, EpsPoint};
use kingpin_steer::linear::LinearTire;
use kingpin_steer::manoeuvre::ChainPoint;
use kingpin_steer::vehicle::Vehicle;
use kingpin_tire::TireModel;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

/// The EPS map of a vehicle.
pub struct EpsRun {
    /// The tyre file's warnings.
    pub warnings: Vec<String>,
    /// The options.
    pub options: EpsOptions,
    /// The vehicle file.
    pub file: PathBuf,
    /// The vehicle (column values from the options).
    pub vehicle: Vehicle,
    /// The vehicle's tyre and its file.
    pub model: (Box<dyn TireModel>, PathBuf),
    /// The linear tyre.
    pub tyre: LinearTire,
    /// The map over speeds and steering-wheel angles.
    pub map: Vec<EpsPoint>,
    /// The boost curve and motor.
    pub boost: Boost,
    /// Driver and assist torque, motor torque and power at each map point.
    pub assist: Vec<Value>,
    /// Parking from straight ahead to full lock (or why it could not be computed).
    pub parking: std::result::Result<Vec<ChainPoint>, String>,
    /// The parking summary (JSON).
    pub parking_json: Value,
    /// The assist motor's sizing (with `lock_to_lock_s`): the rack force it supplies and its duty.
    pub motor: Option<(f64, kingpin_steer::gear::MotorSizing)>,
    /// Straight ahead at each speed: what the rack carries with no steer, and why.
    pub straight: Vec<StraightAhead>,
}

/// The rack force straight ahead (0 deg steering-wheel angle) and the tyre's own forces there:
/// a tyre model with a lateral force and aligning moment at zero slip (ply steer and conicity,
/// the same on both wheels as one model serves both sides) loads the rack with no steer; a
/// linear tyre has none.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct StraightAhead {
    /// Speed [m/s].
    pub speed: f64,
    /// Rack force \[N\].
    pub rack_force: f64,
    /// The parts (Fx, Fy and Mz, Fz) \[N\].
    pub rack_parts: (f64, f64, f64),
    /// The left wheel's load \[N\].
    pub fz: f64,
    /// Inclination \[rad\] (ISO-W, left wheel).
    pub gamma: f64,
    /// The tyre's lateral force at zero slip there \[N\].
    pub fy: f64,
    /// The tyre's aligning moment at zero slip there [N m].
    pub mz: f64,
}

/// The straight-ahead point of each speed of `map`, with the tyre's zero-slip forces at the left
/// wheel's static position.
pub(super) fn straight_ahead(v: &Vehicle, tyre: &dyn TireModel, map: &[EpsPoint]) -> Result<Vec<StraightAhead>> {
    let mut solver = kingpin_steer::kinematics::Solver::new(v.left).context("the left corner")?;
    let st = solver.solve(0.0, 0.0).context("the left corner straight ahead")?;
    // the map's own load at Ay = 0
    let fz = kingpin_steer::transfer::milliken(&v.chassis, 0.0).0.inner;
    let mut out = Vec::new();
    for p in map.iter().filter(|p| p.steering_wheel.abs() < 1e-12) {
        let o = kingpin_steer::manoeuvre::tyre_at(tyre, &st, fz, 0.0, p.speed).context("the tyre straight ahead")?;
        out.push(StraightAhead {
            speed: p.speed,
            rack_force: p.rack_force,
            rack_parts: p.rack_parts,
            fz,
            gamma: if st.wheel_centre[1] > 0.0 { -st.camber } else { st.camber },
            fy: o.fy,
            mz: o.mz,
        });
    }
    Ok(out)
}

impl EpsRun {
    /// The EPS map of the vehicle file `path`.
    pub fn run(path: &Path, a: &EpsOptions) -> Result<EpsRun> {
        let mut v = crate::steer::read_vehicle(path)?;
        v.require(&path.display().to_string(), "kingpin eps")?;
        a.apply_column(&mut v)?;
        let base = path.parent().unwrap_or(Path::new("."));
        let (mf, tir, tyre_warnings) = crate::steer::vehicle_tyre(&v, base, a.checks())?;
        let mut warnings = [v.warnings.clone(), tyre_warnings].concat();
        let tyre = a.linear_tyre(mf.as_ref())?;
        let forces: &dyn TireModel = match a.model {
            ForceModel::Linear => &tyre,
            ForceModel::Tire => mf.as_ref(),
        };
        for (name, f) in [("--fx-left-n", a.fx_left_n), ("--fx-right-n", a.fx_right_n)] {
            if !(f.is_finite() && f.abs() <= 2.0 * v.chassis.mass * kingpin_steer::transfer::G) {
                bail!("{name} {f}: must be a force within twice the car's weight");
            }
        }
        let map = kingpin_steer::eps::eps_map_with(&v, forces, &a.speeds(), &a.angles(), (a.fx_left_n, a.fx_right_n))
            .with_context(|| format!("{}: EPS map", path.display()))?;
        warnings.extend(held_at_limit(&map));
        let straight = straight_ahead(&v, forces, &map)?;
        let boost = a.boost()?;
        let assist = assist(&boost, &map, a.wheel_rate_deg_s / DEG, v.rack_gain);
        let (parking, parking_json) = parking(&v, mf.as_ref(), &boost, a.parking_friction)?;
        let motor = motor_sizing(a, &v, &boost, &parking_json)?;
        Ok(EpsRun {
            warnings,
            options: a.clone(),
            file: path.to_path_buf(),
            vehicle: v,
            model: (mf, tir),
            tyre,
            map,
            boost,
            assist,
            parking,
            parking_json,
            motor,
            straight,
        })
    }

    /// The point whose textbook scalar forms the text and the report show: the largest
    /// steering-wheel angle at the first speed.
    pub fn scalar_point(&self) -> Option<&EpsPoint> {
        let first = self.map.first()?.speed;
        self.map
            .iter()
            .filter(|p| p.speed == first)
            .max_by(|a, b| a.steering_wheel.total_cmp(&b.steering_wheel))
    }
}

/// Driver and assist torque, motor torque and power at each map point.
pub(super) fn assist(boost: &Boost, map: &[EpsPoint], rate: f64, rack_gain: f64) -> Vec<Value> {
    map.iter()
        .map(|p| {
            let (d, t) = boost.split(p.wheel_torque, p.speed);
            let (tm, pw) = boost.motor(t, rate, rack_gain);
            json!({"speed": p.speed, "steering_wheel": p.steering_wheel, "driver_torque": d, "assist_torque": t, "motor_torque": tm, "motor_power_w": pw})
        })
        .collect()
}

/// Parking: scrub friction and jacking about the kingpin axes at standstill, static loads,
/// from straight ahead to full lock, with the contact patch of the vehicle's tyre.
pub(super) fn parking(
    v: &Vehicle,
    model: &dyn TireModel,
    boost: &Boost,
    friction: f64,
) -> Result<(std::result::Result<Vec<ChainPoint>, String>, Value)> {
    let park_angles = kingpin_steer::manoeuvre::lock_angles(v, 10);
    let parking = kingpin_steer::manoeuvre::parking(v, model, &park_angles, friction, kingpin_steer::manoeuvre::Patch::FromTyre)
        .map_err(|e| e.to_string());
    let parking_json = match &parking {
        Ok(points) => {
            let worst = points
                .iter()
                .max_by(|x, y| x.wheel_torque.0.abs().total_cmp(&y.wheel_torque.0.abs()))
                .context("parking: no points")?;
            let park_wheel = worst.wheel_torque.0;
            let (park_d, park_a) = boost.split(park_wheel, 0.0);
            json!({
                "friction": friction,
                "scrub_torque_per_wheel_nm": points[0].wheels.0.kingpin.mz.abs(),
                "wheel_torque_nm": park_wheel,
                "at_steering_wheel_deg": worst.steering_wheel * DEG,
                "driver_torque_nm": park_d,
                "assist_torque_nm": park_a,
                "points": points,
            })
        }
        Err(e) => json!({"error": e}),
    };
    Ok((parking, parking_json))
}

/// The speeds at which the map asks for more than the friction limit: there the bicycle model
/// is held at mu g and the torque stops growing with the angle, which is the model's cap, not
/// the car's steering.
pub(super) fn held_at_limit(map: &[EpsPoint]) -> Vec<String> {
    let mut out = Vec::new();
    let mut speeds: Vec<f64> = map.iter().map(|p| p.speed).collect();
    speeds.dedup();
    for u in speeds {
        let at: Vec<&EpsPoint> = map.iter().filter(|p| p.speed == u).collect();
        let held: Vec<&&EpsPoint> = at.iter().filter(|p| p.ay_asked.abs() > p.ay.abs() * (1.0 + 1e-9)).collect();
        if let Some(first) = held.first() {
            let asked = held.iter().map(|p| p.ay_asked.abs()).fold(0.0, f64::max);
            let from = held.iter().map(|p| p.steering_wheel.abs()).fold(f64::INFINITY, f64::min);
            out.push(format!(
                "at {:.0} km/h, {} of the {} steering-wheel angles, those of {:.0} deg and more either way, ask for more lateral acceleration than the tyre's friction gives ({:.2} g, up to {:.2} g asked): the map is held at {:.2} g there, its torques are the limit's",
                u * 3.6,
                held.len(),
                at.len(),
                from.to_degrees(),
                first.ay.abs() / kingpin_steer::transfer::G,
                asked / kingpin_steer::transfer::G,
                first.ay.abs() / kingpin_steer::transfer::G
            ));
        }
    }
    out
}

/// The assist motor's duty at the largest parking rack force (the assist's share of it), the
/// rack moving lock to lock in `lock_to_lock_s` ([`kingpin_steer::gear::size_motor`]).
pub(super) fn motor_sizing(
    a: &EpsOptions,
    v: &Vehicle,
    boost: &Boost,
    parking: &Value,
) -> Result<Option<(f64, kingpin_steer::gear::MotorSizing)>> {
    use kingpin_steer::eps::Placement;
    use kingpin_steer::gear::{size_motor, Drive};
    let Some(t) = a.lock_to_lock_s else {
        return Ok(None);
    };
    if !(t.is_finite() && t > 0.05 && t < 60.0) {
        bail!("--lock-to-lock-s {t}: must be a time in (0.05, 60) s");
    }
    for (name, e) in [("--gear-efficiency", a.gear_efficiency), ("--motor-efficiency", a.motor_efficiency)] {
        if !(e > 0.0 && e <= 1.0) {
            bail!("{name} = {e} is out of range (0, 1]");
        }
    }
    let points = parking["points"]
        .as_array()
        .context("motor sizing: parking was not computed (it sizes the motor)")?;
    let force = points
        .iter()
        .filter_map(|p| p["rack_force"].as_f64())
        .fold(0.0f64, |m, f| m.max(f.abs()));
    let (wheel, assist) = (
        parking["wheel_torque_nm"].as_f64().unwrap_or(0.0),
        parking["assist_torque_nm"].as_f64().unwrap_or(0.0),
    );
    let share = if wheel != 0.0 { (assist / wheel).abs().min(1.0) } else { 0.0 };
    let drive = match boost.placement {
        Placement::Rack { lead } => Drive::Rack { lead },
        _ => Drive::Column { ratio: boost.gear_ratio },
    };
    let f = force * share;
    Ok(Some((
        f,
        size_motor(f, v.rack_travel, t, v.rack_gain, drive, a.gear_efficiency, a.motor_efficiency),
    )))
}
