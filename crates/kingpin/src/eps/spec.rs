//! What `kingpin eps` is asked: the tyre forces, speeds, angles, column and assist.

use crate::error::{bail, Result};
use kingpin_steer::eps::Boost;
use kingpin_steer::linear::LinearTire;
use kingpin_steer::vehicle::Vehicle;
use kingpin_tire::TireModel;

pub(super) const DEG: f64 = 180.0 / std::f64::consts::PI;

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

impl EpsOptions {
    /// Check the column options and put them into the vehicle.
    pub(super) fn apply_column(&self, v: &mut Vehicle) -> Result<()> {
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

impl EpsOptions {
    /// How strictly the vehicle's property file is taken.
    pub fn checks(&self) -> crate::tyre::Checks {
        crate::tyre::Checks {
            allow_defaults: self.allow_defaults,
            strict: self.strict,
        }
    }
}
