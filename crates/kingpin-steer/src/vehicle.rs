//! The vehicle description (a documented TOML file) and the analyses of `kingpin steer`:
//! static geometry, bump and roll steer, the Ackermann curve over the rack travel, load transfer,
//! peak lateral acceleration, and the toe the tyres ask for against what the linkage gives.
//!
//! ## File format (TOML; see `examples/vehicles/*.toml`)
//! ```toml
//! name = "FSAE example"
//! hardpoint_axes = "lotus"     # iso (X fwd, Y left, Z up) | lotus (X rear, Y right, Z up) | sae
//! hardpoint_unit = "mm"        # mm | m
//! [mass]                       # total_kg, front_fraction, cg_height_m,
//!                              # unsprung_front_kg, unsprung_rear_kg, unsprung_height_m
//! [dimensions]                 # wheelbase_m, track_front_m, track_rear_m
//! [roll]                       # stiffness_front_nm_per_deg, stiffness_rear_nm_per_deg,
//!                              # centre_front_m, centre_rear_m
//! [tyre]                       # file = "x.tir" or "x.toml" (relative to this file), or
//!                              # linear = { cornering_coefficient, nominal_load, radius, ... };
//!                              # inclination_deg
//! [front_corner]               # ONE front corner (either side; the other is its mirror):
//!                              # lower_front, lower_rear, lower_ball, upper_front, upper_rear,
//!                              # upper_ball, tie_inner, tie_outer, wheel_centre, spindle
//!                              # ([x, y, z] in hardpoint_axes / hardpoint_unit),
//!                              # loaded_radius_m, rack_axis (optional, ISO unit vector)
//! [steering]                   # rack_travel_mm (each way), rack_gain_mm_per_rev (c-factor),
//!                              # column_forward_efficiency (0.9), column_backward_efficiency
//!                              # (0.8), column_friction_nm (0), shaft = { outer_diameter_mm,
//!                              # inner_diameter_mm (0: solid), yield_mpa (245) } (optional)
//! [analysis]                   # radius_min_m, radius_max_m, radius_steps, bump_mm, roll_deg,
//!                              # transfer = "seed" | "milliken" (loads of the toe need),
//!                              # lateral_acceleration_g (the need at this Ay, not the peak),
//!                              # optimise = "steering_arm" | "rack", shift_range_mm
//! ```
//!
//! ## The toe the tyres ask for
//! At each radius of the range: the front wheel loads at the peak lateral acceleration (or the
//! given one) by the chosen transfer form (seed 001 (1)-(5), or Milliken's with roll centres and
//! unsprung masses), the slip angle of peak Fy at each load, and seed 001's (6)-(10) toe need
//! ([`toe_need`]); against it the linkage's toe difference where its mean steer equals the
//! need's. A static toe-in change s adds 2 s to the difference: its least-squares value is the
//! mean gap / 2. With `optimise`, the steering arm's outer tie-rod point (or the rack with its
//! inner tie-rod points) is moved fore/aft (ISO X) as well, the tie rod keeping its static
//! length so the static toe stays: a grid over +-`shift_range_mm` and a golden-section
//! refinement find the shift of least remaining RMS mismatch (each shift with its own best
//! static toe).

use crate::ackermann::{percent, toe_need, AckermannDefinition, ToeNeed};
use crate::geometry::{Axes, Vec3};
use crate::kinematics::{Corner, KinematicsError, Solver, State};
use crate::loads::{Column, Shaft};
use crate::transfer::{milliken, peak_ay_milliken, peak_ay_seed, roll_arm, Chassis, PeakAy, G};
use kingpin_tire::TireModel;
use serde::{Deserialize, Serialize};

/// The vehicle file as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleFile {
    /// Name.
    pub name: String,
    /// Axes of the hardpoints.
    #[serde(default)]
    pub hardpoint_axes: Axes,
    /// Unit of the hardpoints: "mm" or "m".
    #[serde(default = "default_unit")]
    pub hardpoint_unit: String,
    /// Masses.
    pub mass: MassSpec,
    /// Dimensions.
    pub dimensions: DimSpec,
    /// Roll.
    pub roll: RollSpec,
    /// Tyre.
    pub tyre: TireSpec,
    /// The front corner's hardpoints.
    pub front_corner: CornerSpec,
    /// Steering.
    pub steering: SteeringSpec,
    /// What to analyse.
    #[serde(default)]
    pub analysis: AnalysisSpec,
}

fn default_unit() -> String {
    "mm".into()
}

/// `[mass]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassSpec {
    /// Total with driver \[kg\].
    pub total_kg: f64,
    /// Front weight fraction [-].
    pub front_fraction: f64,
    /// CG height \[m\].
    pub cg_height_m: f64,
    /// Front unsprung mass \[kg\].
    #[serde(default)]
    pub unsprung_front_kg: f64,
    /// Rear unsprung mass \[kg\].
    #[serde(default)]
    pub unsprung_rear_kg: f64,
    /// Unsprung CG height \[m\].
    #[serde(default)]
    pub unsprung_height_m: f64,
}

/// `[dimensions]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DimSpec {
    /// Wheelbase \[m\].
    pub wheelbase_m: f64,
    /// Front track \[m\].
    pub track_front_m: f64,
    /// Rear track \[m\].
    pub track_rear_m: f64,
}

/// `[roll]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollSpec {
    /// Front roll stiffness [N m/deg].
    pub stiffness_front_nm_per_deg: f64,
    /// Rear roll stiffness [N m/deg].
    pub stiffness_rear_nm_per_deg: f64,
    /// Front roll-centre height \[m\].
    #[serde(default)]
    pub centre_front_m: f64,
    /// Rear roll-centre height \[m\].
    #[serde(default)]
    pub centre_rear_m: f64,
}

/// `[tyre]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TireSpec {
    /// Property file (`.tir`) or physical tyre (`.toml`), relative to the vehicle file.
    pub file: Option<String>,
    /// Or seed 003's linear tyre, inline: `linear = { cornering_coefficient = 12.0,
    /// nominal_load = 4000.0, radius = 0.3 }` (and optionally trail_zero, trail_zero_slip,
    /// rolling_resistance, friction, camber_coefficient).
    pub linear: Option<crate::eps::LinearTire>,
    /// Inclination of the front wheels for the tyre forces \[deg\].
    #[serde(default)]
    pub inclination_deg: f64,
}

/// `[front_corner]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CornerSpec {
    /// Lower wishbone front pivot.
    pub lower_front: [f64; 3],
    /// Lower wishbone rear pivot.
    pub lower_rear: [f64; 3],
    /// Lower ball joint.
    pub lower_ball: [f64; 3],
    /// Upper wishbone front pivot.
    pub upper_front: [f64; 3],
    /// Upper wishbone rear pivot.
    pub upper_rear: [f64; 3],
    /// Upper ball joint.
    pub upper_ball: [f64; 3],
    /// Tie-rod inner point.
    pub tie_inner: [f64; 3],
    /// Tie-rod outer point.
    pub tie_outer: [f64; 3],
    /// Wheel centre.
    pub wheel_centre: [f64; 3],
    /// A point on the spin axis inboard of the wheel centre.
    pub spindle: [f64; 3],
    /// Loaded radius \[m\].
    pub loaded_radius_m: f64,
    /// Rack axis, ISO unit vector (default [0, 1, 0]).
    pub rack_axis: Option<[f64; 3]>,
}

/// `[steering]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SteeringSpec {
    /// Rack travel each way \[mm\].
    pub rack_travel_mm: f64,
    /// Rack travel per pinion revolution \[mm\].
    pub rack_gain_mm_per_rev: f64,
    /// Column efficiency with the driver's power flowing to the road wheels [-] (default 0.9).
    #[serde(default = "eta_f")]
    pub column_forward_efficiency: f64,
    /// Column efficiency with the road wheels driving the steering wheel back [-] (default 0.8).
    #[serde(default = "eta_b")]
    pub column_backward_efficiency: f64,
    /// Coulomb friction torque of the column at the steering wheel [N m] (default 0).
    #[serde(default)]
    pub column_friction_nm: f64,
    /// The column (or universal-joint) shaft, for its torsional stress.
    #[serde(default)]
    pub shaft: Option<ShaftSpec>,
}

/// `[steering] shaft = { ... }`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShaftSpec {
    /// Outer diameter \[mm\].
    pub outer_diameter_mm: f64,
    /// Inner diameter \[mm\] (0: solid).
    #[serde(default)]
    pub inner_diameter_mm: f64,
    /// Yield stress \[MPa\] (default 245, mild steel as seed 001).
    #[serde(default = "yield_mpa")]
    pub yield_mpa: f64,
}

impl ShaftSpec {
    /// In SI.
    pub fn shaft(&self) -> Shaft {
        Shaft {
            outer_diameter: self.outer_diameter_mm * 1e-3,
            inner_diameter: self.inner_diameter_mm * 1e-3,
            yield_stress: self.yield_mpa * 1e6,
        }
    }
}

fn eta_f() -> f64 {
    0.9
}
fn eta_b() -> f64 {
    0.8
}
fn yield_mpa() -> f64 {
    245.0
}

/// `[analysis]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnalysisSpec {
    /// Smallest turn radius \[m\].
    #[serde(default = "default_radius_min")]
    pub radius_min_m: f64,
    /// Largest turn radius \[m\].
    #[serde(default = "default_radius_max")]
    pub radius_max_m: f64,
    /// Radii.
    #[serde(default = "default_radius_steps")]
    pub radius_steps: usize,
    /// Bump travel each way \[mm\].
    #[serde(default = "default_bump")]
    pub bump_mm: f64,
    /// Roll angle each way \[deg\].
    #[serde(default = "default_roll")]
    pub roll_deg: f64,
    /// The transfer form behind the loads of the toe need.
    #[serde(default)]
    pub transfer: TransferForm,
    /// The lateral acceleration of the toe need \[g\] (default: the peak of the chosen form).
    #[serde(default)]
    pub lateral_acceleration_g: Option<f64>,
    /// Which hardpoint to move fore/aft to meet the need (default: none, static toe only).
    #[serde(default)]
    pub optimise: Option<ShiftPoint>,
    /// Largest shift tried each way \[mm\].
    #[serde(default = "default_shift_range")]
    pub shift_range_mm: f64,
}

/// The load-transfer form of the toe need (both are always computed and reported).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TransferForm {
    /// Seed 001 (1)-(5): the front axle, CG height above the roll axis, elastic only.
    #[default]
    Seed,
    /// Milliken (RCVD ch. 16): roll centres, elastic split, unsprung masses, both axles.
    Milliken,
}

impl TransferForm {
    /// Name in reports.
    pub fn describe(self) -> &'static str {
        match self {
            TransferForm::Seed => "seed 001 equations (1)-(5)",
            TransferForm::Milliken => "Milliken, RCVD ch. 16 (roll centres, elastic split, unsprung masses)",
        }
    }
}

/// A hardpoint moved fore/aft (ISO X, both corners alike) to meet the tyres' toe need.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ShiftPoint {
    /// The outer tie-rod point (the steering arm's length and angle).
    SteeringArm,
    /// The rack with the inner tie-rod points.
    Rack,
}

// serde defaults: the values of `AnalysisSpec::default()`
fn default_radius_min() -> f64 {
    AnalysisSpec::default().radius_min_m
}
fn default_radius_max() -> f64 {
    AnalysisSpec::default().radius_max_m
}
fn default_radius_steps() -> usize {
    AnalysisSpec::default().radius_steps
}
fn default_bump() -> f64 {
    AnalysisSpec::default().bump_mm
}
fn default_roll() -> f64 {
    AnalysisSpec::default().roll_deg
}
fn default_shift_range() -> f64 {
    AnalysisSpec::default().shift_range_mm
}

impl Default for AnalysisSpec {
    fn default() -> Self {
        AnalysisSpec {
            radius_min_m: 8.0,
            radius_max_m: 14.0,
            radius_steps: 13,
            bump_mm: 25.0,
            roll_deg: 2.0,
            transfer: TransferForm::Seed,
            lateral_acceleration_g: None,
            optimise: None,
            shift_range_mm: 20.0,
        }
    }
}

/// A vehicle file that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum VehicleError {
    /// TOML syntax or a missing / unknown key.
    #[error("{file}: {message}")]
    File {
        /// The file.
        file: String,
        /// What is wrong.
        message: String,
    },
    /// A value out of range.
    #[error("{file}: {key} = {value}: {message}")]
    Value {
        /// The file.
        file: String,
        /// The key.
        key: &'static str,
        /// Its value.
        value: f64,
        /// Why.
        message: String,
    },
    /// The linkage.
    #[error("{file}: {source}")]
    Kinematics {
        /// The file.
        file: String,
        /// What the solver said.
        source: KinematicsError,
    },
}

/// A vehicle in SI units and ISO axes.
#[derive(Debug, Clone)]
pub struct Vehicle {
    /// Name.
    pub name: String,
    /// What the load-transfer forms need.
    pub chassis: Chassis,
    /// The left front corner.
    pub left: Corner,
    /// Rack travel each way \[m\].
    pub rack_travel: f64,
    /// Rack travel per pinion revolution \[m\].
    pub rack_gain: f64,
    /// The column between pinion and steering wheel.
    pub column: Column,
    /// The column shaft, when the file gives one.
    pub shaft: Option<Shaft>,
    /// The tyre's file (as written, relative to the vehicle file), if the tyre is a file.
    pub tyre_file: Option<String>,
    /// The inline linear tyre, if the tyre is one.
    pub linear_tyre: Option<crate::eps::LinearTire>,
    /// Front inclination \[rad\].
    pub inclination: f64,
    /// The analysis ranges.
    pub analysis: AnalysisSpec,
}

impl Vehicle {
    /// Parse a vehicle file's text; `file` names it in messages.
    pub fn parse(text: &str, file: &str) -> Result<Vehicle, VehicleError> {
        let f: VehicleFile = toml::from_str(text).map_err(|e| VehicleError::File {
            file: file.into(),
            message: e.to_string(),
        })?;
        let bad = |key: &'static str, value: f64, message: &str| VehicleError::Value {
            file: file.into(),
            key,
            value,
            message: message.into(),
        };
        let pos = |key: &'static str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err(bad(key, v, "must be positive"))
            }
        };
        pos("mass.total_kg", f.mass.total_kg)?;
        pos("dimensions.wheelbase_m", f.dimensions.wheelbase_m)?;
        pos("dimensions.track_front_m", f.dimensions.track_front_m)?;
        pos("dimensions.track_rear_m", f.dimensions.track_rear_m)?;
        pos("mass.cg_height_m", f.mass.cg_height_m)?;
        pos("roll.stiffness_front_nm_per_deg", f.roll.stiffness_front_nm_per_deg)?;
        pos("roll.stiffness_rear_nm_per_deg", f.roll.stiffness_rear_nm_per_deg)?;
        pos("steering.rack_travel_mm", f.steering.rack_travel_mm)?;
        pos("steering.rack_gain_mm_per_rev", f.steering.rack_gain_mm_per_rev)?;
        pos("front_corner.loaded_radius_m", f.front_corner.loaded_radius_m)?;
        if !(f.mass.front_fraction > 0.0 && f.mass.front_fraction < 1.0) {
            return Err(bad("mass.front_fraction", f.mass.front_fraction, "must be between 0 and 1"));
        }
        let a = &f.analysis;
        if !(a.radius_min_m > f.dimensions.track_front_m / 2.0 && a.radius_max_m >= a.radius_min_m && a.radius_steps >= 1) {
            return Err(bad(
                "analysis.radius_min_m",
                a.radius_min_m,
                "needs track/2 < radius_min <= radius_max and radius_steps >= 1",
            ));
        }
        let st = &f.steering;
        for (key, v) in [
            ("steering.column_forward_efficiency", st.column_forward_efficiency),
            ("steering.column_backward_efficiency", st.column_backward_efficiency),
        ] {
            if !(v > 0.0 && v <= 1.0) {
                return Err(bad(key, v, "must be in (0, 1]"));
            }
        }
        if !(st.column_friction_nm.is_finite() && st.column_friction_nm >= 0.0) {
            return Err(bad("steering.column_friction_nm", st.column_friction_nm, "must be >= 0"));
        }
        if let Some(sh) = &st.shaft {
            if !(sh.outer_diameter_mm > 0.0
                && sh.inner_diameter_mm >= 0.0
                && sh.inner_diameter_mm < sh.outer_diameter_mm
                && sh.yield_mpa > 0.0)
            {
                return Err(bad(
                    "steering.shaft.outer_diameter_mm",
                    sh.outer_diameter_mm,
                    "needs 0 <= inner < outer diameter and a positive yield stress",
                ));
            }
        }
        if let Some(g) = a.lateral_acceleration_g {
            if !(g.is_finite() && g > 0.0) {
                return Err(bad("analysis.lateral_acceleration_g", g, "must be positive"));
            }
        }
        if !(a.shift_range_mm.is_finite() && a.shift_range_mm > 0.0) {
            return Err(bad("analysis.shift_range_mm", a.shift_range_mm, "must be positive"));
        }
        if f.tyre.file.is_some() == f.tyre.linear.is_some() {
            return Err(VehicleError::File {
                file: file.into(),
                message: "[tyre] needs exactly one of file = \"...\" and linear = { ... }".into(),
            });
        }
        let scale = match f.hardpoint_unit.as_str() {
            "mm" => 1e-3,
            "m" => 1.0,
            u => {
                return Err(VehicleError::File {
                    file: file.into(),
                    message: format!("hardpoint_unit = \"{u}\" is not mm or m"),
                })
            }
        };
        let ax = f.hardpoint_axes;
        let p = |q: [f64; 3]| {
            let v = ax.to_iso(Vec3::new(q[0], q[1], q[2]) * scale);
            [v.x, v.y, v.z]
        };
        let c = &f.front_corner;
        let corner = Corner {
            lower_front: p(c.lower_front),
            lower_rear: p(c.lower_rear),
            lower_ball: p(c.lower_ball),
            upper_front: p(c.upper_front),
            upper_rear: p(c.upper_rear),
            upper_ball: p(c.upper_ball),
            tie_inner: p(c.tie_inner),
            tie_outer: p(c.tie_outer),
            wheel_centre: p(c.wheel_centre),
            spindle: p(c.spindle),
            loaded_radius: c.loaded_radius_m,
            rack_axis: c.rack_axis.unwrap_or([0.0, 1.0, 0.0]),
        };
        let left = if corner.wheel_centre[1] > 0.0 { corner } else { corner.mirrored() };
        // the linkage must assemble at the static position
        Solver::new(left)
            .and_then(|mut s| s.solve(0.0, 0.0).map(|_| ()))
            .map_err(|source| VehicleError::Kinematics { file: file.into(), source })?;
        let per_deg = 180.0 / std::f64::consts::PI;
        Ok(Vehicle {
            name: f.name,
            chassis: Chassis {
                mass: f.mass.total_kg,
                front_fraction: f.mass.front_fraction,
                wheelbase: f.dimensions.wheelbase_m,
                track_front: f.dimensions.track_front_m,
                track_rear: f.dimensions.track_rear_m,
                cg_height: f.mass.cg_height_m,
                roll_centre_front: f.roll.centre_front_m,
                roll_centre_rear: f.roll.centre_rear_m,
                roll_stiffness_front: f.roll.stiffness_front_nm_per_deg * per_deg,
                roll_stiffness_rear: f.roll.stiffness_rear_nm_per_deg * per_deg,
                unsprung_front: f.mass.unsprung_front_kg,
                unsprung_rear: f.mass.unsprung_rear_kg,
                unsprung_height: f.mass.unsprung_height_m,
            },
            left,
            rack_travel: f.steering.rack_travel_mm * 1e-3,
            rack_gain: f.steering.rack_gain_mm_per_rev * 1e-3,
            column: Column {
                forward_efficiency: f.steering.column_forward_efficiency,
                backward_efficiency: f.steering.column_backward_efficiency,
                friction_torque: f.steering.column_friction_nm,
            },
            shaft: f.steering.shaft.map(|sh| sh.shaft()),
            tyre_file: f.tyre.file,
            linear_tyre: f.tyre.linear,
            inclination: f.tyre.inclination_deg.to_radians(),
            analysis: f.analysis,
        })
    }
}

/// One rack position of the Ackermann curve (a left turn: the left wheel is the inner one).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AckermannPoint {
    /// Rack travel \[m\].
    pub rack: f64,
    /// Pinion (steering-wheel) angle for that travel \[rad\].
    pub pinion: f64,
    /// Inner (left) road-wheel steer \[rad\].
    pub inner: f64,
    /// Outer (right) road-wheel steer \[rad\].
    pub outer: f64,
    /// The ideal inner angle for that outer angle \[rad\].
    pub ideal_inner: f64,
    /// Turn radius L / tan((inner + outer)/2) to the rear-axle mid-point \[m\].
    pub radius: f64,
    /// Steering ratios d(steer)/d(rack) of the inner and outer wheel [rad/m] (central
    /// differences along the sweep).
    pub d_steer_d_rack: (f64, f64),
    /// Percent Ackermann by A, B, C (fractions).
    pub percent: [f64; 3],
    /// The same three without the static toe (the linkage's own steer) (fractions).
    pub percent_no_toe: [f64; 3],
}

/// Everything `kingpin steer` reports.
#[derive(Debug, Clone, Serialize)]
pub struct SteerReport {
    /// Static state of the left corner.
    pub static_left: State,
    /// Static toe of the front wheels (positive toe-in) \[rad\].
    pub static_toe: f64,
    /// Bump steer: (heave \[m\], toe \[rad\], camber \[rad\]) of the left corner.
    pub bump: Vec<(f64, f64, f64)>,
    /// Roll steer: (roll angle \[rad\], toe left \[rad\], toe right \[rad\]).
    pub roll: Vec<(f64, f64, f64)>,
    /// The Ackermann curve over the rack travel (left turns).
    pub ackermann: Vec<AckermannPoint>,
    /// Steering ratio at the straight-ahead: pinion angle per mean road-wheel angle [-].
    pub steering_ratio: f64,
    /// Load transfer (Milliken) at 1 g: front and rear axle transfer \[N\], roll gradient [rad/g].
    pub transfer_1g: (f64, f64, f64),
    /// Peak lateral acceleration by seed 001's iteration [m/s^2], the front loads (outer,
    /// inner) \[N\] and the peak forces (outer, inner) \[N\].
    pub peak_ay: (f64, (f64, f64), (f64, f64)),
    /// The same by Milliken's transfer on both axles, with the limiting axle.
    pub peak_ay_milliken: PeakAy,
    /// The tyres' toe need over the radius range, and what the linkage gives there.
    pub toe: Vec<ToeRow>,
    /// Static toe-in change that best meets the need (least squares over the radii) \[rad\], and
    /// the remaining RMS mismatch of the toe difference \[rad\].
    pub best_toe_change: (f64, f64),
    /// What the toe need rests on.
    pub toe_basis: ToeBasis,
    /// The hardpoint shift of `[analysis] optimise`, when asked for.
    pub shift: Option<ShiftResult>,
}

/// The loads behind the toe need.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ToeBasis {
    /// The transfer form used.
    pub transfer: TransferForm,
    /// Its name.
    pub transfer_name: &'static str,
    /// The lateral acceleration [m/s^2].
    pub ay: f64,
    /// True when the acceleration was given, false when it is the form's peak.
    pub given: bool,
}

/// The best fore/aft shift of a hardpoint (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ShiftResult {
    /// The point moved.
    pub point: ShiftPoint,
    /// Its shift along ISO X (forward positive) \[m\].
    pub shift: f64,
    /// The static toe-in change that goes with it \[rad\].
    pub toe_change: f64,
    /// The remaining RMS mismatch of the toe difference \[rad\].
    pub rms: f64,
    /// The same with the static toe change alone (no shift) \[rad\].
    pub rms_without: f64,
    /// Percent Ackermann by definition A at full rack with the shift (fraction).
    pub percent_a: f64,
}

/// The tyres' need at one radius and the linkage's answer.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ToeRow {
    /// Seed 001's need.
    pub need: ToeNeed,
    /// Wheel loads (outer, inner) \[N\].
    pub loads: (f64, f64),
    /// Ideal slip angles (outer, inner): slip of peak Fy at those loads \[rad\].
    pub ideal_slip: (f64, f64),
    /// The linkage's toe difference (outer minus inner steer) at the rack travel whose mean
    /// steer meets the need's mean \[rad\].
    pub linkage_difference: f64,
}

/// Run every analysis of `kingpin steer` on a vehicle and its front tyre.
pub fn analyse(v: &Vehicle, tyre: &dyn TireModel) -> Result<SteerReport, KinematicsError> {
    let mut left = Solver::new(v.left)?;
    let mut right = Solver::new(v.left.mirrored())?;
    let static_left = left.solve(0.0, 0.0)?;
    let static_toe = static_left.toe;
    // bump
    let b = v.analysis.bump_mm * 1e-3;
    let n = 51;
    let bump_in: Vec<(f64, f64)> = (0..n).map(|i| (-b + 2.0 * b * i as f64 / (n - 1) as f64, 0.0)).collect();
    let mut bs = Solver::new(v.left)?;
    // start at the static position and walk out both ways so the sweep stays on one branch
    let mut bump: Vec<(f64, f64, f64)> = Vec::new();
    for (h, r) in &bump_in {
        let st = bs.solve(*h, *r)?;
        bump.push((st.heave, st.toe, st.camber));
    }
    // roll: heave +- (t/2) sin(phi)
    let rd = v.analysis.roll_deg.to_radians();
    let (mut rl, mut rr) = (Solver::new(v.left)?, Solver::new(v.left.mirrored())?);
    let mut roll = Vec::new();
    for i in 0..n {
        let phi = -rd + 2.0 * rd * i as f64 / (n - 1) as f64;
        let h = 0.5 * v.chassis.track_front * phi.sin();
        let (a, c) = (rl.solve(h, 0.0)?, rr.solve(-h, 0.0)?);
        roll.push((phi, a.toe, c.toe));
    }
    let l = v.chassis.wheelbase;
    let t = v.chassis.track_front;
    let ackermann = ackermann_curve(v, &mut left, &mut right, static_toe)?;
    let steering_ratio = ackermann
        .first()
        .map_or(f64::NAN, |p| p.pinion / (0.5 * (p.inner + p.outer) - 0.0).max(1e-12));
    let (f1, r1, grad) = milliken(&v.chassis, G);
    let h = roll_arm(&v.chassis);
    let speed = tyre.nominal_speed().unwrap_or(16.7);
    let tyre_err = |e: kingpin_tire::ModelError| KinematicsError::Geometry(format!("tyre: {e}"));
    let (ay, loads, fys) = peak_ay_seed(&v.chassis, h, tyre, v.inclination, speed).map_err(tyre_err)?;
    let peak_m = peak_ay_milliken(&v.chassis, tyre, v.inclination, speed).map_err(tyre_err)?;
    // the tyres' need at each radius, at the chosen form's loads and acceleration
    let a = &v.analysis;
    let (need_ay, given) = match (a.lateral_acceleration_g, a.transfer) {
        (Some(g), _) => (g * G, true),
        (None, TransferForm::Seed) => (ay, false),
        (None, TransferForm::Milliken) => (peak_m.ay, false),
    };
    let need_loads = match a.transfer {
        TransferForm::Seed => crate::transfer::seed(&v.chassis, h, need_ay),
        TransferForm::Milliken => milliken(&v.chassis, need_ay).0,
    };
    let slip_of_peak = |fz: f64| crate::transfer::peak_lateral(tyre, fz, v.inclination, speed).map_or(f64::NAN, |p| p.0);
    let (so, si) = (slip_of_peak(need_loads.outer), slip_of_peak(need_loads.inner.max(1.0)));
    let mut toe = Vec::new();
    for k in 0..a.radius_steps {
        let r = if a.radius_steps == 1 {
            a.radius_min_m
        } else {
            a.radius_min_m + (a.radius_max_m - a.radius_min_m) * k as f64 / (a.radius_steps - 1) as f64
        };
        let need = toe_need(l, t, r, 0.0, so, si);
        toe.push(ToeRow {
            need,
            loads: (need_loads.outer, need_loads.inner),
            ideal_slip: (so, si),
            linkage_difference: linkage_difference(&ackermann, &need),
        });
    }
    let diffs: Vec<f64> = toe.iter().map(|r| r.linkage_difference).collect();
    let needs: Vec<ToeNeed> = toe.iter().map(|r| r.need).collect();
    let best = best_static_toe(&needs, &diffs);
    let shift = match a.optimise {
        Some(point) => Some(optimise_shift(v, point, &needs, &diffs, best.1)?),
        None => None,
    };
    Ok(SteerReport {
        static_left,
        static_toe,
        bump,
        roll,
        ackermann,
        steering_ratio,
        transfer_1g: (f1.transfer, r1.transfer, grad),
        peak_ay: (ay, (loads.outer, loads.inner), fys),
        peak_ay_milliken: peak_m,
        toe,
        best_toe_change: best,
        toe_basis: ToeBasis {
            transfer: a.transfer,
            transfer_name: a.transfer.describe(),
            ay: need_ay,
            given,
        },
        shift,
    })
}

/// The Ackermann curve of a left turn over the rack travel (101 steps; positions where either
/// wheel does not yet steer left are left out), with central-difference steering ratios.
fn ackermann_curve(v: &Vehicle, left: &mut Solver, right: &mut Solver, static_toe: f64) -> Result<Vec<AckermannPoint>, KinematicsError> {
    let (l, t) = (v.chassis.wheelbase, v.chassis.track_front);
    // a left turn moves the rack so that both wheels steer left
    let dir = left.left_turn_rack_sign()?;
    let mut ackermann = Vec::new();
    let steps = 101;
    for i in 1..=steps {
        let x = dir * v.rack_travel * i as f64 / steps as f64;
        let (a, c) = (left.solve(0.0, x)?, right.solve(0.0, x)?);
        let (inner, outer) = (a.steer, c.steer);
        if !(inner > 0.0 && outer > 0.0) {
            continue;
        }
        let (i0, o0) = (inner - (-static_toe), outer - static_toe);
        let pct = |i: f64, o: f64| AckermannDefinition::ALL.map(|d| percent(d, l, t, i, o));
        ackermann.push(AckermannPoint {
            rack: x,
            pinion: x.abs() / v.rack_gain * 2.0 * std::f64::consts::PI,
            inner,
            outer,
            ideal_inner: crate::ackermann::ideal_inner(l, t, outer),
            radius: l / (0.5 * (inner + outer)).tan(),
            d_steer_d_rack: (f64::NAN, f64::NAN),
            percent: pct(inner, outer),
            percent_no_toe: pct(i0, o0),
        });
    }
    for i in 0..ackermann.len() {
        let (a, b) = (i.saturating_sub(1), (i + 1).min(ackermann.len() - 1));
        if b > a {
            let dx = ackermann[b].rack - ackermann[a].rack;
            ackermann[i].d_steer_d_rack = (
                (ackermann[b].inner - ackermann[a].inner) / dx,
                (ackermann[b].outer - ackermann[a].outer) / dx,
            );
        }
    }
    Ok(ackermann)
}

/// The linkage's toe difference (outer minus inner steer) where its mean steer equals the
/// need's mean, interpolated along the curve; NaN when the rack travel does not reach it.
fn linkage_difference(ackermann: &[AckermannPoint], need: &ToeNeed) -> f64 {
    let mean = 0.5 * (need.toe_outer + need.toe_inner);
    ackermann
        .windows(2)
        .find_map(|w| {
            let (m0, m1) = (0.5 * (w[0].inner + w[0].outer), 0.5 * (w[1].inner + w[1].outer));
            ((m0 - mean) * (m1 - mean) <= 0.0 && m1 != m0).then(|| {
                let s = (mean - m0) / (m1 - m0);
                let d0 = w[0].outer - w[0].inner;
                let d1 = w[1].outer - w[1].inner;
                d0 + s * (d1 - d0)
            })
        })
        .unwrap_or(f64::NAN)
}

/// The static toe-in change s that best meets the need (a change s adds 2 s to outer-minus-inner
/// steer: the least-squares s is the mean gap / 2) and the RMS mismatch left, over the radii the
/// linkage reaches; NaN for both when it reaches none.
fn best_static_toe(needs: &[ToeNeed], diffs: &[f64]) -> (f64, f64) {
    let gaps: Vec<f64> = needs
        .iter()
        .zip(diffs)
        .filter(|(_, d)| d.is_finite())
        .map(|(n, d)| n.difference - d)
        .collect();
    if gaps.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    let s = gaps.iter().sum::<f64>() / gaps.len() as f64 / 2.0;
    let rms = (gaps.iter().map(|g| (g - 2.0 * s).powi(2)).sum::<f64>() / gaps.len() as f64).sqrt();
    (s, rms)
}

/// The vehicle with `point` moved by `dx` along ISO X (the right corner follows as the mirror).
pub fn shifted(v: &Vehicle, point: ShiftPoint, dx: f64) -> Vehicle {
    let mut w = v.clone();
    match point {
        ShiftPoint::SteeringArm => w.left.tie_outer[0] += dx,
        ShiftPoint::Rack => w.left.tie_inner[0] += dx,
    }
    w
}

/// The fore/aft shift of `point` within +-`shift_range_mm` that leaves the least RMS mismatch
/// with the toe need (each shift with its best static toe): a 41-point grid, then golden
/// section around the best grid point. A shift at which the linkage does not assemble, or
/// reaches fewer radii than the original, is not a candidate.
fn optimise_shift(
    v: &Vehicle,
    point: ShiftPoint,
    needs: &[ToeNeed],
    diffs: &[f64],
    rms_without: f64,
) -> Result<ShiftResult, KinematicsError> {
    let reached = diffs.iter().filter(|d| d.is_finite()).count();
    let eval = |dx: f64| -> Option<((f64, f64), f64)> {
        let w = shifted(v, point, dx);
        let mut left = Solver::new(w.left).ok()?;
        let mut right = Solver::new(w.left.mirrored()).ok()?;
        let st = left.solve(0.0, 0.0).ok()?;
        let curve = ackermann_curve(&w, &mut left, &mut right, st.toe).ok()?;
        let d: Vec<f64> = needs.iter().map(|n| linkage_difference(&curve, n)).collect();
        if d.iter().filter(|x| x.is_finite()).count() < reached {
            return None;
        }
        let pa = curve.last().map_or(f64::NAN, |p| p.percent[0]);
        Some((best_static_toe(needs, &d), pa))
    };
    let cost = |dx: f64| eval(dx).map_or(f64::INFINITY, |((_, rms), _)| rms);
    let range = v.analysis.shift_range_mm * 1e-3;
    let n = 41;
    let grid: Vec<f64> = (0..n).map(|i| -range + 2.0 * range * i as f64 / (n - 1) as f64).collect();
    let costs: Vec<f64> = grid.iter().map(|x| cost(*x)).collect();
    let (k, c0) = costs
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .map(|(k, c)| (k, *c))
        .unwrap_or((n / 2, f64::INFINITY));
    if !c0.is_finite() {
        return Err(KinematicsError::Geometry(format!(
            "no {point:?} shift within +-{} mm assembles and reaches the radii of the toe need",
            v.analysis.shift_range_mm
        )));
    }
    // golden section on the bracket around the best grid point
    let (mut lo, mut hi) = (grid[k.saturating_sub(1)], grid[(k + 1).min(n - 1)]);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
    let (mut f1, mut f2) = (cost(x1), cost(x2));
    for _ in 0..40 {
        if f1 <= f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = cost(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = cost(x2);
        }
        if hi - lo < 1e-7 {
            break;
        }
    }
    let (x, fx) = if f1.min(f2) < c0 {
        if f1 <= f2 {
            (x1, f1)
        } else {
            (x2, f2)
        }
    } else {
        (grid[k], c0)
    };
    let ((toe_change, _), percent_a) = eval(x).ok_or_else(|| KinematicsError::Geometry("shift: the best shift did not re-solve".into()))?;
    Ok(ShiftResult {
        point,
        shift: x,
        toe_change,
        rms: fx,
        rms_without,
        percent_a,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use kingpin_tire::{ModelError, OperatingPoint, TireOutput};

    fn fsae() -> Vehicle {
        Vehicle::parse(include_str!("../../../examples/vehicles/fsae.toml"), "fsae.toml").expect("vehicle")
    }

    /// A saturating tyre whose slip of peak force grows with load (B falls with Fz).
    struct Saturating;
    impl TireModel for Saturating {
        fn evaluate(&self, op: &OperatingPoint) -> Result<TireOutput, ModelError> {
            let fz = op.fz.max(0.0);
            let b = 12.0 * (1.0 - 0.2 * fz / 1000.0);
            let mu = 2.4 - 0.3 * fz / 1000.0;
            Ok(TireOutput {
                fy: -mu * fz * (1.6 * (b * op.alpha).atan()).sin(),
                fz,
                ..Default::default()
            })
        }
        fn nominal_load(&self) -> f64 {
            700.0
        }
        fn unloaded_radius(&self) -> f64 {
            0.2
        }
    }

    /// A need made from the linkage of the vehicle with its hardpoint moved by `dx` and a static
    /// toe change `s0`: the optimiser must find both, with no mismatch left.
    fn recovers(point: ShiftPoint, dx: f64, s0: f64) {
        let v = fsae();
        let (l, t) = (v.chassis.wheelbase, v.chassis.track_front);
        let curve_of = |w: &Vehicle| {
            let mut left = Solver::new(w.left).expect("left");
            let mut right = Solver::new(w.left.mirrored()).expect("right");
            let toe = left.solve(0.0, 0.0).expect("static").toe;
            ackermann_curve(w, &mut left, &mut right, toe).expect("curve")
        };
        let target = curve_of(&shifted(&v, point, dx));
        let base = curve_of(&v);
        let needs: Vec<ToeNeed> = (0..7)
            .map(|k| {
                let mut n = toe_need(l, t, 8.0 + k as f64, 0.0, 0.08, 0.1);
                n.difference = linkage_difference(&target, &n) + 2.0 * s0;
                n
            })
            .collect();
        let diffs: Vec<f64> = needs.iter().map(|n| linkage_difference(&base, n)).collect();
        let (_, rms0) = best_static_toe(&needs, &diffs);
        let r = optimise_shift(&v, point, &needs, &diffs, rms0).expect("shift");
        assert!((r.shift - dx).abs() < 2e-5, "{point:?}: shift {} vs {dx}", r.shift);
        assert!((r.toe_change - s0).abs() < 1e-5, "{point:?}: toe {} vs {s0}", r.toe_change);
        assert!(r.rms < 1e-5 && rms0 > 10.0 * r.rms, "{point:?}: rms {} (without {rms0})", r.rms);
    }

    #[test]
    fn the_steering_arm_shift_of_a_known_need_is_recovered() {
        recovers(ShiftPoint::SteeringArm, 0.006, 0.3f64.to_radians());
    }

    #[test]
    fn the_rack_shift_of_a_known_need_is_recovered() {
        recovers(ShiftPoint::Rack, -0.009, -0.2f64.to_radians());
    }

    #[test]
    fn the_transfer_form_and_a_given_acceleration_set_the_loads_of_the_toe_need() {
        let mut v = fsae();
        let seed_r = analyse(&v, &Saturating).expect("seed");
        assert_eq!(seed_r.toe_basis.transfer, TransferForm::Seed);
        assert!(!seed_r.toe_basis.given);
        assert_eq!(seed_r.toe_basis.ay, seed_r.peak_ay.0);
        assert_eq!(seed_r.toe[0].loads, seed_r.peak_ay.1);
        v.analysis.transfer = TransferForm::Milliken;
        let m = analyse(&v, &Saturating).expect("milliken");
        assert_eq!(m.toe_basis.ay, m.peak_ay_milliken.ay);
        let f = m.peak_ay_milliken.front;
        assert!((m.toe[0].loads.0 - f.outer).abs() < 1e-9 && (m.toe[0].loads.1 - f.inner).abs() < 1e-9);
        // the forms differ here (roll centres), so the needs do
        assert!((m.toe[0].loads.0 - seed_r.toe[0].loads.0).abs() > 1.0);
        v.analysis.lateral_acceleration_g = Some(1.2);
        v.analysis.transfer = TransferForm::Seed;
        let g = analyse(&v, &Saturating).expect("given");
        assert!(g.toe_basis.given);
        assert!((g.toe_basis.ay - 1.2 * G).abs() < 1e-12);
        let want = crate::transfer::seed(&v.chassis, roll_arm(&v.chassis), 1.2 * G);
        assert_eq!(g.toe[0].loads, (want.outer, want.inner));
        // less acceleration, less transfer: the inner wheel keeps more load
        assert!(g.toe[0].loads.1 > seed_r.toe[0].loads.1);
    }

    #[test]
    fn the_analysis_keys_are_checked() {
        let text = include_str!("../../../examples/vehicles/fsae.toml");
        for (line, key) in [
            ("lateral_acceleration_g = -1.0", "analysis.lateral_acceleration_g"),
            ("shift_range_mm = 0.0", "analysis.shift_range_mm"),
        ] {
            let t = text.replace("[analysis]\n", &format!("[analysis]\n{line}\n"));
            let e = Vehicle::parse(&t, "x.toml").expect_err(line).to_string();
            assert!(e.contains(key), "{e}");
        }
        let t = text.replace("[analysis]\n", "[analysis]\noptimise = \"wheel\"\n");
        assert!(Vehicle::parse(&t, "x.toml").is_err());
        let t = text.replace("[analysis]\n", "[analysis]\noptimise = \"steering_arm\"\ntransfer = \"milliken\"\n");
        let v = Vehicle::parse(&t, "x.toml").expect("keys");
        assert_eq!(v.analysis.optimise, Some(ShiftPoint::SteeringArm));
        assert_eq!(v.analysis.transfer, TransferForm::Milliken);
    }
}
