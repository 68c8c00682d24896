//! What `kingpin steer` is asked (its options) and the vehicle file with its tyre.

use crate::error::{bail, Result};
use kingpin_steer::vehicle::Vehicle;
use std::path::{Path, PathBuf};

pub(super) const DEG: f64 = 180.0 / std::f64::consts::PI;

// the unit brackets ([N], [kPa]) of the docs are clap help text, not links
#[allow(rustdoc::broken_intra_doc_links)]
#[derive(Clone, Debug, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
/// The options of `kingpin steer` (each overrides the vehicle file's `[analysis]`).
pub struct SteerOptions {
    /// Transfer form behind the loads of the toe need (overrides [analysis] transfer; both
    /// forms' peaks are always reported).
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    pub transfer: Option<Transfer>,
    /// Toe need at this lateral acceleration [g] instead of the peak (overrides [analysis]
    /// lateral_acceleration_g).
    #[cfg_attr(feature = "clap", arg(long))]
    pub ay_g: Option<f64>,
    /// What every steer holds while the rack moves (overrides [analysis] steer_reference): the
    /// wheel centre's height, the lower wishbone's angle, or the contact point on the ground.
    /// The steer sweeps, the torque chain, parking and the EPS map all steer so.
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    pub steer_reference: Option<SteerReferenceArg>,
    /// Also move this hardpoint fore/aft to meet the toe need (overrides [analysis] optimise).
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    pub optimise: Option<Optimise>,
    /// Largest shift tried each way [mm] (overrides [analysis] shift_range_mm).
    #[cfg_attr(feature = "clap", arg(long))]
    pub shift_range_mm: Option<f64>,
    /// Also the steering loads: the torque chain in steady left turns over the radius range
    /// (kingpin moments by source, tie-rod and rack force, pinion and wheel torque, shaft
    /// stress), at --speed-kph, or at --ay-g, or at 90 % of the peak lateral acceleration; and
    /// parking from straight ahead to full lock.
    #[cfg_attr(feature = "clap", arg(long))]
    pub loads: bool,
    /// With --loads: the same speed at every radius [km/h].
    #[cfg_attr(feature = "clap", arg(long, requires = "loads", conflicts_with = "ay_g"))]
    pub speed_kph: Option<f64>,
    /// With --loads and --speed-kph: a steer sweep instead of the radius range, steering-wheel
    /// angles from 0 to this [deg] in 12 steps, each the steady turn it gives at that speed.
    #[cfg_attr(feature = "clap", arg(long, requires = "speed_kph"))]
    pub steer_sweep_deg: Option<f64>,
    /// The four wheel loads (Milliken's form) at these lateral accelerations [g], comma-separated;
    /// negative for right turns.
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ',', allow_hyphen_values = true))]
    pub transfer_at_g: Vec<f64>,
    /// A banked turn: the bank angle [deg] (positive: the road falls towards the centre), with
    /// --turn-radius-m and --turn-speed-kph; the accelerations in the road plane and normal to
    /// it, the effective weight and the wheel loads (Milliken's form on the bank).
    #[cfg_attr(feature = "clap", arg(long, requires_all = ["turn_radius_m", "turn_speed_kph"], allow_hyphen_values = true))]
    pub bank_deg: Option<f64>,
    /// The banked turn's radius [m].
    #[cfg_attr(feature = "clap", arg(long, requires = "bank_deg"))]
    pub turn_radius_m: Option<f64>,
    /// The banked turn's speed [km/h].
    #[cfg_attr(feature = "clap", arg(long, requires = "bank_deg"))]
    pub turn_speed_kph: Option<f64>,
    /// The vector kingpin moment of a contact-patch wrench at the left wheel, with its parts:
    /// Fx,Fy,Fz[,Mx,My,Mz] in the wheel's W axes [N, N m], comma-separated.
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ',', allow_hyphen_values = true))]
    pub wrench: Vec<f64>,
    /// With --wrench: the left wheel steered this far to the left [deg] (default: straight
    /// ahead).
    #[cfg_attr(feature = "clap", arg(long, requires = "wrench"))]
    pub wrench_steer_deg: Option<f64>,
    /// Compare with a steering box of this overall ratio [-] (steering-wheel angle per road-wheel
    /// angle): its turns lock to lock, the rack of the same ratio for this corner's steering arm,
    /// and (with --loads) the steering-wheel torque of the parking peak through each.
    #[cfg_attr(feature = "clap", arg(long))]
    pub box_ratio: Option<f64>,
    /// With --box-ratio: the box's efficiency [-].
    #[cfg_attr(feature = "clap", arg(long, requires = "box_ratio", default_value_t = SteerOptions::default().box_efficiency))]
    pub box_efficiency: f64,
    /// Overlay a toe table on the linkage's toe difference: a CSV of radius_m, outer_deg,
    /// inner_deg[, difference_deg] (`#` lines are comments), such as Swamy et al.'s (2020)
    /// Table 3 in examples/fsae/swamy2020_table3_toe.csv.
    #[cfg_attr(feature = "clap", arg(long))]
    pub toe_overlay: Option<PathBuf>,
    /// Also Swamy et al.'s (2020) torque chain (Tables 4-7) from the paper's own inputs, each
    /// formula against the number it prints, with where the printed numbers disagree.
    #[cfg_attr(feature = "clap", arg(long))]
    pub swamy_chain: bool,
    /// With --loads: friction coefficient of the parking scrub torque [-].
    #[cfg_attr(feature = "clap", arg(long, requires = "loads", default_value_t = SteerOptions::default().parking_friction))]
    pub parking_friction: f64,
    /// With --loads: also park at this road-wheel angle of the inner wheel [deg] (each wheel's
    /// scrub and jacking moments beside the textbook forms).
    #[cfg_attr(feature = "clap", arg(long, requires = "loads"))]
    pub parking_at_deg: Option<f64>,
    /// With --loads: the parking contact patch's length [mm] (with --patch-width-mm), when the
    /// tyre model has none or to override it.
    #[cfg_attr(feature = "clap", arg(long, requires = "patch_width_mm", conflicts_with = "patch_diameter_mm"))]
    pub patch_length_mm: Option<f64>,
    /// With --patch-length-mm: the patch's width [mm].
    #[cfg_attr(feature = "clap", arg(long, requires = "patch_length_mm"))]
    pub patch_width_mm: Option<f64>,
    /// With --loads: a circular parking contact patch of this diameter [mm].
    #[cfg_attr(feature = "clap", arg(long, requires = "loads"))]
    pub patch_diameter_mm: Option<f64>,
    /// Use a property file that lacks core coefficients (FNOMIN, UNLOADED_RADIUS, PCY1, PDY1,
    /// PKY1, PCX1, PDX1, PKX1) with the Magic Formula defaults instead of refusing it.
    #[cfg_attr(feature = "clap", arg(long))]
    pub allow_defaults: bool,
    /// Refuse a property file the reader has warnings about (a key given twice, a blank value,
    /// text where a number belongs in a key the steady state does not use).
    #[cfg_attr(feature = "clap", arg(long))]
    pub strict: bool,
}

/// `--transfer`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Transfer {
    /// Swamy et al. (2020), equations (1)-(5).
    Seed,
    /// Milliken (RCVD ch. 16): roll centres, elastic split, unsprung masses.
    Milliken,
}

/// `--steer-reference`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum SteerReferenceArg {
    /// The wheel centre at its static height.
    WheelCentre,
    /// The lower wishbone at its static angle (Rill and most textbooks).
    LowerArm,
    /// The contact point on the ground.
    ContactPatch,
}

/// `--optimise`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum Optimise {
    /// The outer tie-rod point (steering arm).
    SteeringArm,
    /// The rack with the inner tie-rod points.
    Rack,
}

impl Default for SteerOptions {
    fn default() -> Self {
        SteerOptions {
            transfer: None,
            ay_g: None,
            steer_reference: None,
            optimise: None,
            shift_range_mm: None,
            loads: false,
            speed_kph: None,
            steer_sweep_deg: None,
            parking_friction: 0.8,
            transfer_at_g: Vec::new(),
            wrench: Vec::new(),
            swamy_chain: false,
            toe_overlay: None,
            box_ratio: None,
            box_efficiency: 0.8,
            wrench_steer_deg: None,
            bank_deg: None,
            turn_radius_m: None,
            turn_speed_kph: None,
            parking_at_deg: None,
            patch_length_mm: None,
            patch_width_mm: None,
            patch_diameter_mm: None,
            allow_defaults: false,
            strict: false,
        }
    }
}

/// Read a vehicle file.
pub fn read_vehicle(path: &Path) -> Result<Vehicle> {
    let text = crate::files::read_text(path)?;
    Ok(Vehicle::parse(&text, &path.display().to_string())?)
}

impl SteerOptions {
    /// Apply the options to the vehicle's `[analysis]`.
    pub fn apply(&self, v: &mut Vehicle) -> Result<()> {
        let a = self;
        use kingpin_steer::schema::{ShiftPoint, TransferForm};
        if let Some(r) = a.steer_reference {
            use kingpin_steer::kinematics::SteerReference;
            v.analysis.steer_reference = match r {
                SteerReferenceArg::WheelCentre => SteerReference::WheelCentre,
                SteerReferenceArg::LowerArm => SteerReference::LowerArm,
                SteerReferenceArg::ContactPatch => SteerReference::ContactPatch,
            };
        }
        if let Some(t) = a.transfer {
            v.analysis.transfer = match t {
                Transfer::Seed => TransferForm::Seed,
                Transfer::Milliken => TransferForm::Milliken,
            };
        }
        if let Some(g) = a.ay_g {
            if !(g.is_finite() && g > 0.0 && g <= kingpin_steer::vehicle::MAX_AY_G) {
                bail!("--ay-g {g}: must be above 0 and at most 10 g (m/s^2 given as g?)");
            }
            v.analysis.lateral_acceleration_g = Some(g);
        }
        if let Some(o) = a.optimise {
            v.analysis.optimise = Some(match o {
                Optimise::SteeringArm => ShiftPoint::SteeringArm,
                Optimise::Rack => ShiftPoint::Rack,
            });
        }
        if let Some(mm) = a.shift_range_mm {
            if !(mm.is_finite() && mm > 0.0) {
                bail!("--shift-range-mm {mm}: must be positive");
            }
            v.analysis.shift_range_mm = mm;
        }
        Ok(())
    }
}

/// The vehicle's tyre (a file relative to the vehicle file, or its inline linear tyre) and a
/// name for reports.
pub fn vehicle_tyre(
    v: &Vehicle,
    base: &Path,
    checks: crate::tyre::Checks,
) -> Result<(Box<dyn kingpin_tire::TireModel>, PathBuf, Vec<String>)> {
    match (&v.tyre_file, &v.linear_tyre) {
        (Some(f), _) => {
            let p = crate::tyre::relative_to(base, Path::new(f));
            let (m, w) = crate::tyre::load_model(&p, checks)?;
            Ok((m, p, w))
        }
        (None, Some(l)) => Ok((Box::new(*l), PathBuf::from("(linear tyre in the vehicle file)"), Vec::new())),
        (None, None) => bail!("the vehicle file names no tyre"),
    }
}

impl SteerOptions {
    /// How strictly the vehicle's property file is taken.
    pub fn checks(&self) -> crate::tyre::Checks {
        crate::tyre::Checks {
            allow_defaults: self.allow_defaults,
            strict: self.strict,
        }
    }
}
