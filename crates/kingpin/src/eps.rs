//! `kingpin eps VEHICLE.toml`: the EPS resistant torque against steering-wheel angle and speed
//! (Pfeffer's seed 003 method), with each source apart, the boost curve, the motor and parking.

use crate::error::{bail, Context, Result};
use kingpin_report::Report;
use kingpin_steer::eps::{Boost, EpsPoint};
use kingpin_steer::linear::LinearTire;
use kingpin_steer::manoeuvre::ChainPoint;
use kingpin_steer::vehicle::Vehicle;
use kingpin_tire::TireModel;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

const DEG: f64 = 180.0 / std::f64::consts::PI;

// the unit brackets ([N], [kPa]) of the docs are clap help text, not links
#[allow(rustdoc::broken_intra_doc_links)]
#[derive(Clone, Debug, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
/// The options of `kingpin eps` (the linear tyre, the column, the boost curve).
pub struct EpsOptions {
    /// Speeds [km/h], comma-separated.
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ',', default_values_t = EpsOptions::default().speeds_kph))]
    pub speeds_kph: Vec<f64>,
    /// Largest steering-wheel angle [deg] (swept from minus to plus in --step-deg steps).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EpsOptions::default().steer_max_deg))]
    pub steer_max_deg: f64,
    /// Step of the steering-wheel sweep [deg] (the map, --json and the report's chart).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EpsOptions::default().step_deg))]
    pub step_deg: f64,
    /// Step of the rows the text table prints [deg], from minus to plus the largest angle (a
    /// multiple of --step-deg; the largest angle is always printed).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EpsOptions::default().table_step_deg))]
    pub table_step_deg: f64,
    /// Cornering stiffness per unit load of the linear tyre [1/rad] (default: the vehicle's
    /// .tir at its nominal load, |Kya| / Fz).
    #[cfg_attr(feature = "clap", arg(long))]
    pub cornering_coefficient: Option<f64>,
    /// Pneumatic trail at zero slip [m] (the EPS summary after Jazar 2013: 0.03).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EpsOptions::default().trail_zero))]
    pub trail_zero: f64,
    /// Slip angle where the pneumatic trail reaches zero [deg].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EpsOptions::default().trail_zero_slip_deg))]
    pub trail_zero_slip_deg: f64,
    /// Rolling-resistance coefficient [-] (the EPS summary after Jazar 2013: 0.011).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EpsOptions::default().rolling_resistance))]
    pub rolling_resistance: f64,
    /// Friction coefficient capping the forces [-] (the EPS summary after Jazar 2013: 0.35 to 0.4).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EpsOptions::default().friction))]
    pub friction: f64,
    /// Tyre forces from: linear (the EPS summary's linear tyre, C_alpha from the vehicle's tyre or
    /// --cornering-coefficient) or tyre (the vehicle's tyre model itself).
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value_t = EpsOptions::default().model))]
    pub model: ForceModel,
    /// Forward efficiency of the column, pinion to steering wheel (default: the vehicle file's
    /// [steering] column_forward_efficiency, 0.9 unless given).
    #[cfg_attr(feature = "clap", arg(long))]
    pub efficiency: Option<f64>,
    /// Backward efficiency of the column (default: the vehicle file's, 0.8 unless given).
    #[cfg_attr(feature = "clap", arg(long))]
    pub backward_efficiency: Option<f64>,
    /// Coulomb friction of the column at the steering wheel [N m] (default: the vehicle file's).
    #[cfg_attr(feature = "clap", arg(long))]
    pub column_friction: Option<f64>,
    /// Boost curve: driver torque below which there is no assist [N m].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EpsOptions::default().assist_threshold))]
    pub assist_threshold: f64,
    /// Boost curve: assist gain at standstill [-].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EpsOptions::default().assist_gain))]
    pub assist_gain: f64,
    /// Boost curve: speed at which the gain has halved [km/h].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EpsOptions::default().assist_fade_kph))]
    pub assist_fade_kph: f64,
    /// Motor-to-column gear ratio [-] (column assist).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EpsOptions::default().motor_ratio))]
    pub motor_ratio: f64,
    /// Rack assist instead of column assist: rack travel per motor revolution [mm] (ball-screw
    /// lead over belt ratio).
    #[cfg_attr(feature = "clap", arg(long))]
    pub screw_lead_mm: Option<f64>,
    /// A driving (positive) or braking (negative) force at the left front wheel [N], added to its
    /// tyre's Fx: torque steer and brake pull through the scrub radius.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 0.0, allow_hyphen_values = true))]
    pub fx_left_n: f64,
    /// The same at the right front wheel [N] (unequal to the left: a pull).
    #[cfg_attr(feature = "clap", arg(long, default_value_t = 0.0, allow_hyphen_values = true))]
    pub fx_right_n: f64,
    /// Size the assist motor: the time to move the rack from lock to lock [s]; the motor then
    /// supplies the assist's share of the largest parking rack force at that rack speed
    /// (power at the rack, shaft and electrical power, the motor's torque and speed through the
    /// column's worm gear or the rack's ball screw).
    #[cfg_attr(feature = "clap", arg(long))]
    pub lock_to_lock_s: Option<f64>,
    /// With --lock-to-lock-s: efficiency of the motor's gear (worm or ball screw) [-].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EpsOptions::default().gear_efficiency))]
    pub gear_efficiency: f64,
    /// With --lock-to-lock-s: the motor's efficiency, shaft over electrical power [-].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EpsOptions::default().motor_efficiency))]
    pub motor_efficiency: f64,
    /// Steering-wheel rate for the motor power [deg/s].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EpsOptions::default().wheel_rate_deg_s))]
    pub wheel_rate_deg_s: f64,
    /// Friction coefficient of the parking (standstill) scrub torque [-].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = EpsOptions::default().parking_friction))]
    pub parking_friction: f64,
    /// Use a property file that lacks core coefficients (FNOMIN, UNLOADED_RADIUS, PCY1, PDY1,
    /// PKY1, PCX1, PDX1, PKX1) with the Magic Formula defaults instead of refusing it.
    #[cfg_attr(feature = "clap", arg(long))]
    pub allow_defaults: bool,
    /// Refuse a property file the reader has warnings about (a key given twice, a blank value,
    /// text where a number belongs in a key the steady state does not use).
    #[cfg_attr(feature = "clap", arg(long))]
    pub strict: bool,
}

impl Default for EpsOptions {
    /// The EPS summary's values (after Jazar 2013) and the defaults of `kingpin eps`.
    fn default() -> Self {
        EpsOptions {
            speeds_kph: vec![10.0, 30.0, 60.0, 100.0],
            steer_max_deg: 90.0,
            step_deg: 1.0,
            table_step_deg: 15.0,
            cornering_coefficient: None,
            trail_zero: 0.03,
            trail_zero_slip_deg: 10.0,
            rolling_resistance: 0.011,
            friction: 0.375,
            model: ForceModel::Linear,
            efficiency: None,
            backward_efficiency: None,
            column_friction: None,
            assist_threshold: 1.0,
            assist_gain: 4.0,
            assist_fade_kph: 60.0,
            motor_ratio: 16.0,
            screw_lead_mm: None,
            lock_to_lock_s: None,
            fx_left_n: 0.0,
            fx_right_n: 0.0,
            gear_efficiency: 0.9,
            motor_efficiency: 0.85,
            wheel_rate_deg_s: 360.0,
            parking_friction: 0.8,
            allow_defaults: false,
            strict: false,
        }
    }
}

/// `--model`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum ForceModel {
    /// The EPS summary's linear tyre (after Jazar 2013).
    Linear,
    /// The vehicle's tyre model.
    #[cfg_attr(feature = "clap", value(name = "tyre", alias = "tire"))]
    #[serde(rename = "tyre", alias = "tire")]
    Tire,
}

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

impl StraightAhead {
    /// The line the text and report give (None when the rack carries less than 0.5 N).
    pub fn text(&self) -> Option<String> {
        (self.rack_force.abs() >= 0.5).then(|| {
            format!(
                "straight ahead at {:.0} km/h the rack carries {:.1} N (from Fy+Mz {:.1} N, from Fz {:.1} N): the tyre's own Fy {:+.1} N and Mz {:+.2} N m at zero slip (Fz {:.0} N, IA {:.2} deg), its ply steer and conicity, which one tyre model puts on both wheels alike; not a sign error (the linear tyre, --model linear, has none)",
                self.speed * 3.6,
                self.rack_force,
                self.rack_parts.1,
                self.rack_parts.2,
                self.fy,
                self.mz,
                self.fz,
                self.gamma * DEG
            )
        })
    }
}

/// The straight-ahead point of each speed of `map`, with the tyre's zero-slip forces at the left
/// wheel's static position.
fn straight_ahead(v: &Vehicle, tyre: &dyn TireModel, map: &[EpsPoint]) -> Result<Vec<StraightAhead>> {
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

    /// `kingpin eps --json`.
    pub fn to_json(&self) -> Value {
        json!({
            "warnings": self.warnings,
            "tyre": self.tyre,
            "map": self.map,
            "assist": self.assist,
            "boost": self.boost,
            "parking": self.parking_json,
            "front_fx_n": [self.options.fx_left_n, self.options.fx_right_n],
            "motor_sizing": self.motor.map(|(f, m)| json!({"assist_rack_force_n": f, "duty": m})),
            "straight_ahead": self.straight,
            "tables": self.tables(),
            "column": self.vehicle.column,
        })
    }

    /// The map as named columns in the text's units (km/h, deg, N, N m), one entry a map point:
    /// speed_kph, steering_wheel_deg, road_wheel_left_deg, road_wheel_right_deg, ay_m_s2,
    /// rack_n, rack_from_fx_n, rack_from_fy_mz_n, rack_from_fz_n, pinion_nm, wheel_nm,
    /// wheel_return_nm. The map itself is SI.
    pub fn tables(&self) -> Value {
        let col = |f: fn(&EpsPoint) -> f64| self.map.iter().map(f).collect::<Vec<f64>>();
        json!({"map": {
            "speed_kph": col(|p| p.speed * 3.6),
            "steering_wheel_deg": col(|p| p.steering_wheel.to_degrees()),
            "road_wheel_left_deg": col(|p| p.road_wheel.0.to_degrees()),
            "road_wheel_right_deg": col(|p| p.road_wheel.1.to_degrees()),
            "ay_m_s2": col(|p| p.ay),
            "rack_n": col(|p| p.rack_force),
            "rack_from_fx_n": col(|p| p.rack_parts.0),
            "rack_from_fy_mz_n": col(|p| p.rack_parts.1),
            "rack_from_fz_n": col(|p| p.rack_parts.2),
            "pinion_nm": col(|p| p.pinion_torque),
            "wheel_nm": col(|p| p.wheel_torque),
            "wheel_return_nm": col(|p| p.wheel_torque_return),
        }})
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

    /// The table `kingpin eps` prints.
    pub fn text(&self) -> String {
        let (a, v, map, parking, parking_json) = (&self.options, &self.vehicle, &self.map, &self.parking, &self.parking_json);
        let (coef, mf) = (self.tyre.cornering_coefficient, &self.model.0);
        let mut out = String::new();
        match a.model {
            ForceModel::Linear => outln!(
                out,
                "{}: linear tyre C_alpha/Fz {:.2} 1/rad, t_p0 {} m, f_r {}, mu {}",
                v.name,
                coef,
                a.trail_zero,
                a.rolling_resistance,
                a.friction
            ),
            ForceModel::Tire => outln!(out, "{}: forces from {}", v.name, mf.name()),
        }
        if a.fx_left_n != 0.0 || a.fx_right_n != 0.0 {
            outln!(
                out,
                "  driving (+) / braking (-) force at the front wheels: left {} N, right {} N (torque steer and brake pull through the scrub radius; the rack's 'from Fx' column)",
                a.fx_left_n,
                a.fx_right_n
            );
        }
        outln!(
            out,
            "  column efficiency {} forward, {} backward, friction {} N m",
            v.column.forward_efficiency,
            v.column.backward_efficiency,
            v.column.friction_torque
        );
        outln!(
            out,
            "  {:>8} {:>8} {:>8} {:>8} {:>10} {:>10} {:>10} {:>10} {:>10}",
            "V km/h",
            "SW deg",
            "RW deg",
            "Ay m/s2",
            "rack N",
            "from Fx",
            "from Fy+Mz",
            "from Fz",
            "wheel Nm"
        );
        for p in map.iter().filter(|p| a.in_table(p.steering_wheel)) {
            outln!(
                out,
                "  {:>8.0} {:>8.0} {:>8.2} {:>8.2} {:>10.1} {:>10.1} {:>10.1} {:>10.1} {:>10.3}",
                p.speed * 3.6,
                p.steering_wheel * DEG,
                0.5 * (p.road_wheel.0 + p.road_wheel.1) * DEG,
                p.ay,
                p.rack_force,
                p.rack_parts.0,
                p.rack_parts.1,
                p.rack_parts.2,
                p.wheel_torque
            );
        }
        if let Some(t) = self.straight.first().and_then(StraightAhead::text) {
            outln!(out, "  {t}");
        }
        match &parking {
        Ok(_) => outln!(out,
            "  parking (standstill, friction {}): scrub torque {:.1} N m per wheel; with the jacking moments at most {:.2} N m at the wheel ({:.0} deg); driver {:.2} N m with {:.2} N m of assist",
            a.parking_friction,
            parking_json["scrub_torque_per_wheel_nm"].as_f64().unwrap_or(f64::NAN),
            parking_json["wheel_torque_nm"].as_f64().unwrap_or(f64::NAN),
            parking_json["at_steering_wheel_deg"].as_f64().unwrap_or(f64::NAN),
            parking_json["driver_torque_nm"].as_f64().unwrap_or(f64::NAN),
            parking_json["assist_torque_nm"].as_f64().unwrap_or(f64::NAN)
        ),
        Err(e) => outln!(out, "  parking: not computed ({e})"),
    }
        if let Some(p) = self.scalar_point() {
            outln!(
                out,
                "  scalar forms (static arms, small angles: Gillespie 1992, the EPS summary) beside the vector form at {:.0} km/h, {:.0} deg [N m]:",
                p.speed * 3.6,
                p.steering_wheel * DEG
            );
            for (side, k, sc) in [("left", &p.kingpin.0, &p.scalar.0), ("right", &p.kingpin.1, &p.scalar.1)] {
                outln!(
                    out,
                    "    {side:<5} Fx {:>8.2} / {:>8.2}   Fy {:>8.2} / {:>8.2}   Fz {:>8.2} / {:>8.2}   Mz {:>8.2} / {:>8.2}   total {:>8.2} / {:>8.2}",
                    k.fx, sc.fx, k.fy, sc.fy, k.fz, sc.fz, k.mz, sc.mz, k.total, sc.total
                );
            }
        }
        if let Some((f, m)) = &self.motor {
            outln!(
                out,
                "  motor sizing (lock to lock in {} s): rack {:.3} m/s with {:.0} N of assist: {:.0} W at the rack, {:.0} W at the motor shaft, {:.0} W electrical; motor {:.2} N m at {:.0} rpm",
                a.lock_to_lock_s.unwrap_or(f64::NAN),
                m.rack_speed,
                f,
                m.rack_power,
                m.shaft_power,
                m.electrical_power,
                m.motor_torque,
                m.motor_speed * 60.0 / (2.0 * std::f64::consts::PI)
            );
        }
        out
    }

    /// The HTML report.
    pub fn report(&self) -> Report {
        crate::report::eps::eps_report(self)
    }
}

impl EpsOptions {
    /// Check the column options and put them into the vehicle.
    fn apply_column(&self, v: &mut Vehicle) -> Result<()> {
        let a = self;
        for (name, val) in [("--efficiency", a.efficiency), ("--backward-efficiency", a.backward_efficiency)] {
            if let Some(e) = val {
                if !(e > 0.0 && e <= 1.0) {
                    bail!("{name} = {e} is out of range (0, 1]");
                }
            }
        }
        if let Some(f) = a.column_friction {
            if !(f.is_finite() && f >= 0.0) {
                bail!("--column-friction = {f} must be >= 0");
            }
        }
        v.column.forward_efficiency = a.efficiency.unwrap_or(v.column.forward_efficiency);
        v.column.backward_efficiency = a.backward_efficiency.unwrap_or(v.column.backward_efficiency);
        v.column.friction_torque = a.column_friction.unwrap_or(v.column.friction_torque);
        Ok(())
    }

    /// The EPS summary's linear tyre with the options' values, C_alpha from `model` unless given.
    pub fn linear_tyre(&self, model: &dyn TireModel) -> Result<LinearTire> {
        let a = self;
        let seed = kingpin_steer::linear::LinearTire::seed_003(model)?;
        let coef = a.cornering_coefficient.unwrap_or(seed.cornering_coefficient);
        // (name, value, low, high, whether the low end is allowed): each range with its reason
        for (name, val, lo, hi, closed) in [
            ("--cornering-coefficient", coef, 0.0, 100.0, false),
            ("--trail-zero", a.trail_zero, 0.0, 0.2, true),
            ("--trail-zero-slip-deg", a.trail_zero_slip_deg, 0.0, 30.0, false),
            ("--rolling-resistance", a.rolling_resistance, 0.0, 0.2, true),
            ("--friction", a.friction, 0.0, 3.0, false),
            ("--steer-max-deg", a.steer_max_deg, 0.0, 1080.0, false),
            ("--step-deg", a.step_deg, 0.05, 90.0, true),
            ("--table-step-deg", a.table_step_deg, 0.05, 1080.0, true),
        ] {
            let above_low = if closed { val >= lo } else { val > lo };
            if !(val.is_finite() && above_low && val <= hi) {
                bail!("{name} = {val} is out of range {}{lo}, {hi}]", if closed { "[" } else { "(" });
            }
        }
        if let Some(s) = a.speeds_kph.iter().find(|s| !(s.is_finite() && **s > 0.5)) {
            bail!("--speeds-kph: {s} is not a speed above 0.5 km/h (standstill is the parking case, not built yet)");
        }
        let tyre = LinearTire {
            cornering_coefficient: coef,
            trail_zero: a.trail_zero,
            trail_zero_slip: a.trail_zero_slip_deg / DEG,
            rolling_resistance: a.rolling_resistance,
            friction: a.friction,
            ..seed
        };
        if let Some(s) = a.speeds_kph.iter().find(|s| !(s.is_finite() && **s > 0.5)) {
            bail!("--speeds-kph: {s} is not a speed above 0.5 km/h (standstill is the parking case, not built yet)");
        }
        Ok(tyre)
    }

    /// The speeds \[m/s\].
    pub fn speeds(&self) -> Vec<f64> {
        self.speeds_kph.iter().map(|s| s / 3.6).collect()
    }

    /// The steering-wheel angles \[rad\]: minus to plus the largest in `step_deg` steps (the
    /// largest angle itself the last step each way).
    pub fn angles(&self) -> Vec<f64> {
        let a = self;
        let step = if a.step_deg > 0.0 { a.step_deg } else { 1.0 };
        let n = (a.steer_max_deg / step - 1e-9).ceil() as i64;
        (-n..=n)
            .map(|k| (k as f64 * step).clamp(-a.steer_max_deg, a.steer_max_deg) / DEG)
            .collect()
    }

    /// Whether the text table prints the row of steering-wheel angle `sw` \[rad\]: every
    /// `table_step_deg` from minus to plus the largest, and the largest each way.
    pub fn in_table(&self, sw: f64) -> bool {
        let d = sw * DEG;
        let k = d / self.table_step_deg;
        (k - k.round()).abs() < 1e-6 || (d.abs() - self.steer_max_deg).abs() < 1e-9
    }

    /// The boost curve and motor.
    pub fn boost(&self) -> Result<Boost> {
        let a = self;
        for (name, val) in [
            ("--assist-gain", a.assist_gain),
            ("--assist-fade-kph", a.assist_fade_kph),
            ("--motor-ratio", a.motor_ratio),
            ("--screw-lead-mm", a.screw_lead_mm.unwrap_or(1.0)),
        ] {
            if !(val.is_finite() && val > 0.0) {
                bail!("{name} = {val} must be positive");
            }
        }
        Ok(Boost {
            threshold: a.assist_threshold.max(0.0),
            gain: a.assist_gain,
            fade_speed: a.assist_fade_kph / 3.6,
            gear_ratio: a.motor_ratio,
            placement: match a.screw_lead_mm {
                Some(l) => kingpin_steer::eps::Placement::Rack { lead: l * 1e-3 },
                None => kingpin_steer::eps::Placement::Column,
            },
        })
    }
}

/// Driver and assist torque, motor torque and power at each map point.
fn assist(boost: &Boost, map: &[EpsPoint], rate: f64, rack_gain: f64) -> Vec<Value> {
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
fn parking(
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

impl EpsOptions {
    /// How strictly the vehicle's property file is taken.
    pub fn checks(&self) -> crate::tyre::Checks {
        crate::tyre::Checks {
            allow_defaults: self.allow_defaults,
            strict: self.strict,
        }
    }
}

/// The speeds at which the map asks for more than the friction limit: there the bicycle model
/// is held at mu g and the torque stops growing with the angle, which is the model's cap, not
/// the car's steering.
fn held_at_limit(map: &[EpsPoint]) -> Vec<String> {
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
fn motor_sizing(a: &EpsOptions, v: &Vehicle, boost: &Boost, parking: &Value) -> Result<Option<(f64, kingpin_steer::gear::MotorSizing)>> {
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
