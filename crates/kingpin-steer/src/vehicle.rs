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
//! [steering]                   # rack_travel_mm (each way), rack_gain_mm_per_rev (c-factor)
//! [analysis]                   # radius_min_m, radius_max_m, radius_steps, bump_mm, roll_deg
//! ```

use crate::ackermann::{percent, toe_need, AckermannDefinition, ToeNeed};
use crate::geometry::{Axes, Vec3};
use crate::kinematics::{Corner, KinematicsError, Solver, State};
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
    pub tyre: TyreSpec,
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
    /// Total with driver [kg].
    pub total_kg: f64,
    /// Front weight fraction [-].
    pub front_fraction: f64,
    /// CG height [m].
    pub cg_height_m: f64,
    /// Front unsprung mass [kg].
    #[serde(default)]
    pub unsprung_front_kg: f64,
    /// Rear unsprung mass [kg].
    #[serde(default)]
    pub unsprung_rear_kg: f64,
    /// Unsprung CG height [m].
    #[serde(default)]
    pub unsprung_height_m: f64,
}

/// `[dimensions]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DimSpec {
    /// Wheelbase [m].
    pub wheelbase_m: f64,
    /// Front track [m].
    pub track_front_m: f64,
    /// Rear track [m].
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
    /// Front roll-centre height [m].
    #[serde(default)]
    pub centre_front_m: f64,
    /// Rear roll-centre height [m].
    #[serde(default)]
    pub centre_rear_m: f64,
}

/// `[tyre]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TyreSpec {
    /// Property file (`.tir`) or physical tyre (`.toml`), relative to the vehicle file.
    pub file: Option<String>,
    /// Or seed 003's linear tyre, inline: `linear = { cornering_coefficient = 12.0,
    /// nominal_load = 4000.0, radius = 0.3 }` (and optionally trail_zero, trail_zero_slip,
    /// rolling_resistance, friction, camber_coefficient).
    pub linear: Option<crate::eps::LinearTyre>,
    /// Inclination of the front wheels for the tyre forces [deg].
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
    /// Loaded radius [m].
    pub loaded_radius_m: f64,
    /// Rack axis, ISO unit vector (default [0, 1, 0]).
    pub rack_axis: Option<[f64; 3]>,
}

/// `[steering]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SteeringSpec {
    /// Rack travel each way [mm].
    pub rack_travel_mm: f64,
    /// Rack travel per pinion revolution [mm].
    pub rack_gain_mm_per_rev: f64,
}

/// `[analysis]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnalysisSpec {
    /// Smallest turn radius [m].
    #[serde(default = "d8")]
    pub radius_min_m: f64,
    /// Largest turn radius [m].
    #[serde(default = "d14")]
    pub radius_max_m: f64,
    /// Radii.
    #[serde(default = "d13")]
    pub radius_steps: usize,
    /// Bump travel each way [mm].
    #[serde(default = "d25")]
    pub bump_mm: f64,
    /// Roll angle each way [deg].
    #[serde(default = "d2")]
    pub roll_deg: f64,
}

fn d8() -> f64 {
    8.0
}
fn d14() -> f64 {
    14.0
}
fn d13() -> usize {
    13
}
fn d25() -> f64 {
    25.0
}
fn d2() -> f64 {
    2.0
}

impl Default for AnalysisSpec {
    fn default() -> Self {
        AnalysisSpec {
            radius_min_m: 8.0,
            radius_max_m: 14.0,
            radius_steps: 13,
            bump_mm: 25.0,
            roll_deg: 2.0,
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
    /// Rack travel each way [m].
    pub rack_travel: f64,
    /// Rack travel per pinion revolution [m].
    pub rack_gain: f64,
    /// The tyre's file (as written, relative to the vehicle file), if the tyre is a file.
    pub tyre_file: Option<String>,
    /// The inline linear tyre, if the tyre is one.
    pub linear_tyre: Option<crate::eps::LinearTyre>,
    /// Front inclination [rad].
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
    /// Rack travel [m].
    pub rack: f64,
    /// Pinion (steering-wheel) angle for that travel [rad].
    pub pinion: f64,
    /// Inner (left) road-wheel steer [rad].
    pub inner: f64,
    /// Outer (right) road-wheel steer [rad].
    pub outer: f64,
    /// The ideal inner angle for that outer angle [rad].
    pub ideal_inner: f64,
    /// Turn radius L / tan((inner + outer)/2) to the rear-axle mid-point [m].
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
    /// Static toe of the front wheels (positive toe-in) [rad].
    pub static_toe: f64,
    /// Bump steer: (heave [m], toe [rad], camber [rad]) of the left corner.
    pub bump: Vec<(f64, f64, f64)>,
    /// Roll steer: (roll angle [rad], toe left [rad], toe right [rad]).
    pub roll: Vec<(f64, f64, f64)>,
    /// The Ackermann curve over the rack travel (left turns).
    pub ackermann: Vec<AckermannPoint>,
    /// Steering ratio at the straight-ahead: pinion angle per mean road-wheel angle [-].
    pub steering_ratio: f64,
    /// Load transfer (Milliken) at 1 g: front and rear axle transfer [N], roll gradient [rad/g].
    pub transfer_1g: (f64, f64, f64),
    /// Peak lateral acceleration by seed 001's iteration [m/s^2], the front loads (outer,
    /// inner) [N] and the peak forces (outer, inner) [N].
    pub peak_ay: (f64, (f64, f64), (f64, f64)),
    /// The same by Milliken's transfer on both axles, with the limiting axle.
    pub peak_ay_milliken: PeakAy,
    /// The tyres' toe need over the radius range, and what the linkage gives there.
    pub toe: Vec<ToeRow>,
    /// Static toe-in change that best meets the need (least squares over the radii) [rad], and
    /// the remaining RMS mismatch of the toe difference [rad].
    pub best_toe_change: (f64, f64),
}

/// The tyres' need at one radius and the linkage's answer.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ToeRow {
    /// Seed 001's need.
    pub need: ToeNeed,
    /// Wheel loads (outer, inner) [N].
    pub loads: (f64, f64),
    /// Ideal slip angles (outer, inner): slip of peak Fy at those loads [rad].
    pub ideal_slip: (f64, f64),
    /// The linkage's toe difference (outer minus inner steer) at the rack travel whose mean
    /// steer meets the need's mean [rad].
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
    // Ackermann over the rack travel: a left turn moves the rack so that both wheels steer left
    let l = v.chassis.wheelbase;
    let t = v.chassis.track_front;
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
    let steering_ratio = ackermann
        .first()
        .map_or(f64::NAN, |p| p.pinion / (0.5 * (p.inner + p.outer) - 0.0).max(1e-12));
    let (f1, r1, grad) = milliken(&v.chassis, G);
    let h = roll_arm(&v.chassis);
    let (ay, loads, fys) = peak_ay_seed(&v.chassis, h, tyre, v.inclination, tyre.nominal_speed().unwrap_or(16.7))
        .map_err(|e| KinematicsError::Geometry(format!("tyre: {e}")))?;
    let peak_m = peak_ay_milliken(&v.chassis, tyre, v.inclination, tyre.nominal_speed().unwrap_or(16.7))
        .map_err(|e| KinematicsError::Geometry(format!("tyre: {e}")))?;
    // the tyres' need at each radius, at the peak lateral acceleration's loads
    let speed = tyre.nominal_speed().unwrap_or(16.7);
    let slip_of_peak = |fz: f64| crate::transfer::peak_lateral(tyre, fz, v.inclination, speed).map_or(f64::NAN, |p| p.0);
    let (so, si) = (slip_of_peak(loads.outer), slip_of_peak(loads.inner.max(1.0)));
    let mut toe = Vec::new();
    let a = &v.analysis;
    for k in 0..a.radius_steps {
        let r = if a.radius_steps == 1 {
            a.radius_min_m
        } else {
            a.radius_min_m + (a.radius_max_m - a.radius_min_m) * k as f64 / (a.radius_steps - 1) as f64
        };
        let need = toe_need(l, t, r, 0.0, so, si);
        let mean = 0.5 * (need.toe_outer + need.toe_inner);
        // the linkage's difference where its mean steer equals the need's mean
        let diff = ackermann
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
            .unwrap_or(f64::NAN);
        toe.push(ToeRow {
            need,
            loads: (loads.outer, loads.inner),
            ideal_slip: (so, si),
            linkage_difference: diff,
        });
    }
    // a static toe-in change s adds 2 s to outer-minus-inner steer: the least-squares s
    let gaps: Vec<f64> = toe
        .iter()
        .filter(|r| r.linkage_difference.is_finite())
        .map(|r| r.need.difference - r.linkage_difference)
        .collect();
    let best = if gaps.is_empty() {
        (f64::NAN, f64::NAN)
    } else {
        let s = gaps.iter().sum::<f64>() / gaps.len() as f64 / 2.0;
        let rms = (gaps.iter().map(|g| (g - 2.0 * s).powi(2)).sum::<f64>() / gaps.len() as f64).sqrt();
        (s, rms)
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
    })
}
