//! `kingpin steer VEHICLE.toml`: static geometry, bump and roll steer, Ackermann, load transfer,
//! peak lateral acceleration and the toe the tyres ask for.

use crate::error::{bail, Context, Result};
use kingpin_report::Report;
use kingpin_steer::analysis::{analyse, SteerReport};
use kingpin_steer::vehicle::Vehicle;
use std::path::{Path, PathBuf};

const DEG: f64 = 180.0 / std::f64::consts::PI;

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

    /// `kingpin steer --json`.
    pub fn to_json(&self) -> Result<serde_json::Value> {
        let mut j = match self.result() {
            Some(r) => serde_json::to_value(r)?,
            None => {
                let mut g = serde_json::to_value(self.geometry())?;
                if let Some(o) = g.as_object_mut() {
                    o.insert("geometry_only".into(), serde_json::to_value(&self.vehicle.missing)?);
                }
                g
            }
        };
        if let Some(obj) = j.as_object_mut() {
            obj.insert("tables".into(), self.tables());
            obj.insert(
                "steer_reference".into(),
                serde_json::to_value(self.vehicle.analysis.steer_reference)?,
            );
            if let Some(l) = &self.loads {
                obj.insert("loads".into(), serde_json::to_value(l)?);
            }
            if !self.turns.is_empty() {
                obj.insert("transfer_at".into(), serde_json::to_value(&self.turns)?);
            }
            if let Some(b) = &self.banked {
                obj.insert("banked".into(), serde_json::to_value(b)?);
            }
            if let Some(b) = &self.steering_box {
                obj.insert("steering_box".into(), serde_json::to_value(b)?);
            }
            if let Some((f, rows)) = &self.toe_overlay {
                obj.insert(
                    "toe_overlay".into(),
                    serde_json::json!({"file": f.display().to_string(), "rows": rows}),
                );
            }
            if let Some(c) = &self.swamy_chain {
                obj.insert("swamy_chain".into(), serde_json::to_value(c)?);
                obj.insert("swamy_chain_notes".into(), serde_json::to_value(SWAMY_NOTES)?);
            }
            if let Some((steer, m)) = &self.wrench {
                obj.insert("wrench".into(), serde_json::json!({"steer": steer, "kingpin": m}));
            }
        }
        Ok(j)
    }

    /// The sweeps as named columns in the units the text gives (mm, deg, percent), each column a
    /// list of the same length: `bump` (heave_mm, toe_in_deg, camber_deg), `roll` (roll_deg,
    /// toe_in_left_deg, toe_in_right_deg), `ackermann` (rack_mm, steering_wheel_deg, inner_deg,
    /// outer_deg, ideal_inner_deg, radius_m, percent_a/b/c) and, with a tyre, `toe` (radius_m,
    /// ackermann_deg, need_deg, linkage_deg, load_outer_n, load_inner_n). The rest of the JSON
    /// is SI (radians, metres), as every `--json`.
    pub fn tables(&self) -> serde_json::Value {
        use serde_json::json;
        let g = self.geometry();
        let deg = |x: f64| x.to_degrees();
        let col = |f: &dyn Fn(usize) -> f64, n: usize| (0..n).map(f).collect::<Vec<f64>>();
        let (nb, nr, na) = (g.bump.len(), g.roll.len(), g.ackermann.len());
        let mut t = json!({
            "bump": {
                "heave_mm": col(&|i| g.bump[i].0 * 1e3, nb),
                "toe_in_deg": col(&|i| deg(g.bump[i].1), nb),
                "camber_deg": col(&|i| deg(g.bump[i].2), nb),
            },
            "roll": {
                "roll_deg": col(&|i| deg(g.roll[i].0), nr),
                "toe_in_left_deg": col(&|i| deg(g.roll[i].1), nr),
                "toe_in_right_deg": col(&|i| deg(g.roll[i].2), nr),
            },
            "ackermann": {
                "rack_mm": col(&|i| g.ackermann[i].rack * 1e3, na),
                "steering_wheel_deg": col(&|i| deg(g.ackermann[i].pinion), na),
                "inner_deg": col(&|i| deg(g.ackermann[i].inner), na),
                "outer_deg": col(&|i| deg(g.ackermann[i].outer), na),
                "ideal_inner_deg": col(&|i| deg(g.ackermann[i].ideal_inner), na),
                "radius_m": col(&|i| g.ackermann[i].radius, na),
                "percent_a": col(&|i| 100.0 * g.ackermann[i].percent[0], na),
                "percent_b": col(&|i| 100.0 * g.ackermann[i].percent[1], na),
                "percent_c": col(&|i| 100.0 * g.ackermann[i].percent[2], na),
            },
        });
        if let (Some(r), Some(o)) = (self.result(), t.as_object_mut()) {
            let n = r.toe.len();
            o.insert(
                "toe".into(),
                json!({
                    "radius_m": col(&|i| r.toe[i].need.radius, n),
                    "ackermann_deg": col(&|i| deg(r.toe[i].need.ackermann_angle), n),
                    "need_deg": col(&|i| deg(r.toe[i].need.difference), n),
                    "linkage_deg": col(&|i| deg(r.toe[i].linkage_difference), n),
                    "load_outer_n": col(&|i| r.toe[i].loads.0, n),
                    "load_inner_n": col(&|i| r.toe[i].loads.1, n),
                }),
            );
        }
        t
    }

    /// The summary `kingpin steer` prints.
    pub fn text(&self) -> String {
        let mut s = summary_text(&self.vehicle, self.geometry(), self.result());
        if let Some(l) = &self.loads {
            s.push_str(&loads_text(l));
        }
        s.push_str(&transfers_text(&self.turns, self.banked.as_ref()));
        if let Some((f, rows)) = &self.toe_overlay {
            outln!(s, "toe table {} beside the linkage (outer minus inner steer) [deg]:", f.display());
            outln!(
                s,
                "  {:>9} {:>9} {:>9} {:>9} {:>11} {:>11}",
                "radius m",
                "outer",
                "inner",
                "given",
                "linkage",
                "difference"
            );
            for r in rows {
                outln!(
                    s,
                    "  {:>9.3} {:>9.2} {:>9.2} {:>9.2} {:>11} {:>11}",
                    r.radius,
                    r.outer * DEG,
                    r.inner * DEG,
                    r.difference * DEG,
                    r.linkage.map_or("-".into(), |x| format!("{:.2}", x * DEG)),
                    r.linkage.map_or("-".into(), |x| format!("{:+.2}", (x - r.difference) * DEG))
                );
            }
        }
        if let Some(b) = &self.steering_box {
            outln!(
                s,
                "steering box of ratio {} (efficiency {}): {:.2} turns lock to lock for the road wheel's {:.1} deg; this rack: overall ratio {:.2} at centre, {:.2} turns; the rack of the box's ratio for this corner's {:.1} mm steering arm: {:.1} mm a turn{}",
                b.ratio,
                b.efficiency,
                b.box_turns,
                b.road_wheel_lock_to_lock * DEG,
                b.rack_ratio,
                b.rack_turns,
                b.steering_arm * 1e3,
                b.equivalent_rack_per_turn * 1e3,
                match b.parking_wheel_torque {
                    Some((bx, rk)) => format!("; parking peak at the steering wheel: {bx:.2} N m through the box, {rk:.2} N m through this rack"),
                    None => String::new(),
                }
            );
        }
        if let Some(checks) = &self.swamy_chain {
            outln!(s, "Swamy et al. (2020), Tables 4-7, from the paper's inputs (stepwise: on the printed inputs of the step; chained: from the inputs):");
            outln!(s, "  {:<70} {:>10} {:>10} {:>10}", "", "stepwise", "chained", "printed");
            for c in checks {
                outln!(
                    s,
                    "  {:<70} {:>10.4} {:>10.4} {:>10.4}{}",
                    c.name,
                    c.stepwise,
                    c.chained,
                    c.published,
                    if c.agrees { "" } else { "  <- the printed number does not follow" }
                );
            }
            for n in SWAMY_NOTES {
                outln!(s, "  note: {n}");
            }
        }
        if let Some((steer, m)) = &self.wrench {
            outln!(
                s,
                "wrench at the left wheel ({:.2} deg of steer): kingpin moment {:.2} N m = Fx {:.2} + Fy {:.2} + Fz {:.2} + Mx {:.2} + My {:.2} + Mz {:.2} (vector form)",
                if (steer * DEG).abs() < 5e-3 { 0.0 } else { steer * DEG },
                m.total,
                m.fx,
                m.fy,
                m.fz,
                m.mx,
                m.my,
                m.mz
            );
        }
        s
    }

    /// The HTML report.
    pub fn report(&self) -> Report {
        let overlay = self.toe_overlay.as_ref().map(|(f, rows)| {
            let name = f
                .file_name()
                .map_or_else(|| f.display().to_string(), |n| n.to_string_lossy().into_owned());
            let l = self.vehicle.chassis.wheelbase;
            (name, rows.iter().map(|r| (l / r.radius, r.difference)).collect::<Vec<_>>())
        });
        let mut rep = crate::report::steer::steer_report(
            &self.file,
            &self.tyre_path,
            &self.vehicle,
            self.geometry(),
            self.result(),
            overlay.as_ref().map(|(n, p)| (n.as_str(), p.as_slice())),
        );
        if let Some(l) = &self.loads {
            rep.sections.push(crate::report::steer::loads_section(l));
        }
        if let Some(sec) = self.extras_section() {
            rep.sections.push(sec);
        }
        rep
    }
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

/// The summary of the analyses `kingpin steer` prints.
pub fn summary_text(v: &Vehicle, g: &kingpin_steer::analysis::Geometry, r: Option<&SteerReport>) -> String {
    let mut out = String::new();
    let k = &g.static_left.kingpin;
    outln!(out, "{}", v.name);
    outln!(out,
        "  static (left front): castor {:.2} deg, kingpin inclination {:.2} deg, castor trail at ground {:.1} mm, mechanical trail {:.1} mm,",
        k.castor * DEG,
        k.kingpin_inclination * DEG,
        k.castor_trail_ground * 1e3,
        k.mechanical_trail * 1e3
    );
    outln!(
        out,
        "    scrub radius {:.1} mm, kingpin offset at hub {:.1} mm, camber {:.2} deg, toe-in {:.3} deg",
        k.scrub_radius * 1e3,
        k.kingpin_offset_hub * 1e3,
        g.static_left.camber * DEG,
        g.static_toe * DEG
    );
    let slope = |pts: &[(f64, f64)]| -> f64 {
        let mid = pts.len() / 2;
        if mid == 0 || mid + 1 >= pts.len() {
            return f64::NAN;
        }
        (pts[mid + 1].1 - pts[mid - 1].1) / (pts[mid + 1].0 - pts[mid - 1].0)
    };
    let bump: Vec<(f64, f64)> = g.bump.iter().map(|b| (b.0, b.1)).collect();
    let roll: Vec<(f64, f64)> = g.roll.iter().map(|b| (b.0, b.1)).collect();
    outln!(
        out,
        "  bump steer {:.3} deg/10 mm (toe-in per wheel travel up), roll steer {:.3} deg/deg (left toe-in per roll)",
        slope(&bump) * DEG * 0.01,
        slope(&roll)
    );
    if let (Some(f), Some(l)) = (g.ackermann.first(), g.ackermann.last()) {
        outln!(
            out,
            "  steering ratio {:.2}:1 at straight-ahead; full rack: inner {:.2} deg, outer {:.2} deg (ideal inner {:.2}), radius {:.2} m",
            g.steering_ratio,
            l.inner * DEG,
            l.outer * DEG,
            l.ideal_inner * DEG,
            l.radius
        );
        outln!(out,
            "  percent Ackermann at full rack: A {:.1} %, B {:.1} %, C {:.1} % (without static toe: {:.1} / {:.1} / {:.1} %); first step A {:.1} %",
            100.0 * l.percent[0],
            100.0 * l.percent[1],
            100.0 * l.percent[2],
            100.0 * l.percent_no_toe[0],
            100.0 * l.percent_no_toe[1],
            100.0 * l.percent_no_toe[2],
            100.0 * f.percent[0]
        );
    }
    let Some(r) = r else {
        outln!(
            out,
            "  (a geometry-only vehicle file: no load transfer, peak lateral acceleration or toe need without [mass], [roll] and [tyre])"
        );
        return out;
    };
    outln!(
        out,
        "  load transfer at 1 g (Milliken): front {:.1} N, rear {:.1} N; roll gradient {:.3} deg/g",
        r.transfer_1g.0,
        r.transfer_1g.1,
        r.transfer_1g.2 * DEG
    );
    let (ay, loads, fys) = r.peak_ay;
    outln!(out,
        "  peak lateral acceleration (Swamy et al. 2020, (1)-(5)): {:.3} m/s^2 = {:.2} g; front loads {:.1} / {:.1} N, peak forces {:.1} / {:.1} N (outer / inner)",
        ay,
        ay / kingpin_steer::transfer::G,
        loads.0,
        loads.1,
        fys.0,
        fys.1
    );
    let m = &r.peak_ay_milliken;
    outln!(
        out,
        "  peak lateral acceleration (Milliken, both axles): {:.3} m/s^2, limited by the {} axle (capacities {:.3} / {:.3} m/s^2)",
        m.ay,
        m.limiting_axle,
        m.capacity.0,
        m.capacity.1
    );
    let b = &r.toe_basis;
    outln!(
        out,
        "  toe the tyres ask for at {} {:.3} m/s^2 = {:.2} g, loads by {} (outer minus inner steer) against the linkage:",
        if b.given { "the given" } else { "the peak" },
        b.ay,
        b.ay / kingpin_steer::transfer::G,
        b.transfer_name
    );
    outln!(out, "    {:>6} {:>10} {:>10} {:>10}", "R m", "Ack. deg", "need deg", "link deg");
    for t in &r.toe {
        outln!(
            out,
            "    {:>6.2} {:>10.3} {:>10.3} {:>10.3}",
            t.need.radius,
            t.need.ackermann_angle * DEG,
            t.need.difference * DEG,
            t.linkage_difference * DEG
        );
    }
    outln!(
        out,
        "  best static toe-in change {:.3} deg per wheel; remaining RMS mismatch {:.3} deg",
        r.best_toe_change.0 * DEG,
        r.best_toe_change.1 * DEG
    );
    if let Some(s) = &r.shift {
        outln!(out, "  {}", shift_sentence(s));
    }
    out
}

pub(crate) fn shift_sentence(s: &kingpin_steer::analysis::ShiftResult) -> String {
    format!(
        "with the {} moved {:+.2} mm along X (forward positive) and a static toe-in change of {:.3} deg per wheel: RMS mismatch {:.3} deg (static toe alone: {:.3} deg); Ackermann A at full rack {:.1} %",
        match s.point {
            kingpin_steer::schema::ShiftPoint::SteeringArm => "outer tie-rod point (steering arm)",
            kingpin_steer::schema::ShiftPoint::Rack => "rack (inner tie-rod points)",
        },
        s.shift * 1e3,
        s.toe_change * DEG,
        s.rms * DEG,
        s.rms_without * DEG,
        100.0 * s.percent_a
    )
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

fn steering_loads(a: &SteerOptions, v: &Vehicle, tyre: &dyn kingpin_tire::TireModel, r: &SteerReport) -> Result<Loads> {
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
fn parking_patch(a: &SteerOptions) -> Result<kingpin_steer::manoeuvre::Patch> {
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

/// The torque chain as `kingpin steer --loads` prints it.
pub fn loads_text(l: &Loads) -> String {
    let mut out = String::new();
    use kingpin_steer::manoeuvre::Pace;
    outln!(out,
        "steering loads in steady left turns ({}{}; inner = left wheel; moments positive to the left; pinion torque positive: the driver holds against it):",
        match l.pace {
            Pace::Speed(u) => format!("at {:.1} km/h", u * 3.6),
            Pace::LateralAcceleration(ay) => format!("at {ay:.3} m/s^2"),
        },
        if l.manoeuvre == "steer" { ", a steer sweep" } else { ", over the radius range" }
    );
    outln!(
        out,
        "  {:>6} {:>7} {:>7} {:>7} {:>9} {:>9} {:>9} {:>9} {:>9} {:>8} {:>8} {:>8} {:>7}",
        "R m",
        "V km/h",
        "Ay",
        "SW deg",
        "Mkp in",
        "Mkp out",
        "tie in N",
        "tie out",
        "rack N",
        "pinion",
        "wheel",
        "return",
        "FoS"
    );
    for p in &l.turns {
        let (i, o) = p.wheels;
        outln!(
            out,
            "  {:>6.2} {:>7.1} {:>7.3} {:>7.1} {:>9.2} {:>9.2} {:>9.1} {:>9.1} {:>9.1} {:>8.3} {:>8.3} {:>8.3} {:>7}",
            p.radius,
            p.speed * 3.6,
            p.ay,
            p.steering_wheel * DEG,
            i.kingpin.total,
            o.kingpin.total,
            i.tie_rod,
            o.tie_rod,
            p.rack_force,
            p.pinion_torque,
            p.wheel_torque.0,
            p.wheel_torque.1,
            p.stress.map_or("-".to_string(), |s| format!("{:.1}", s.safety_von_mises))
        );
    }
    for (x, why) in &l.skipped {
        outln!(
            out,
            "  {x:>6.2} {} skipped: {why}",
            if l.manoeuvre == "steer" { "deg" } else { "m" }
        );
    }
    if let Some(p) = l.turns.first() {
        let (i, o) = p.wheels;
        outln!(out, "  kingpin moment by source at {:.2} m (inner / outer, N m):", p.radius);
        for (name, a, b) in [
            ("Fx (scrub radius)", i.kingpin.fx, o.kingpin.fx),
            ("Fy (trail)", i.kingpin.fy, o.kingpin.fy),
            ("Fz (inclination, castor)", i.kingpin.fz, o.kingpin.fz),
            ("Mx", i.kingpin.mx, o.kingpin.mx),
            ("My", i.kingpin.my, o.kingpin.my),
            ("Mz", i.kingpin.mz, o.kingpin.mz),
        ] {
            outln!(out, "    {name:<26} {a:>9.3} {b:>9.3}");
        }
        outln!(out,
            "    scalar forms (Swamy et al. 2020, Table 5): caster moment Fy r tan(castor) {:.3} / {:.3}, aligning moment about the axis {:.3} / {:.3}",
            i.scalar.0, o.scalar.0, i.scalar.1, o.scalar.1
        );
        if let (Some(a), Some(b)) = (i.textbook, o.textbook) {
            outln!(
                out,
                "    textbook scalar forms (Gillespie 1992, the EPS summary after Jazar 2013: static arms, small angles), inner / outer beside the vector form's total: Fx {:.3} / {:.3}, Fy {:.3} / {:.3}, Fz {:.3} / {:.3}, Mz {:.3} / {:.3}, total {:.3} / {:.3} (vector {:.3} / {:.3})",
                a.fx, b.fx, a.fy, b.fy, a.fz, b.fz, a.mz, b.mz, a.total, b.total, i.kingpin.total, o.kingpin.total
            );
        }
    }
    match &l.parking {
        Some(pts) => {
            if let Some(w) = pts.iter().max_by(|a, b| a.wheel_torque.0.abs().total_cmp(&b.wheel_torque.0.abs())) {
                outln!(
                    out,
                    "  parking (friction {}): at most {:.2} N m at the steering wheel ({:.0} deg), rack force {:.0} N, pinion {:.2} N m",
                    l.parking_friction,
                    w.wheel_torque.0,
                    w.steering_wheel * DEG,
                    w.rack_force,
                    w.pinion_torque
                );
            }
        }
        None => outln!(out, "  parking: not computed ({})", l.parking_error.as_deref().unwrap_or("")),
    }
    let full = l.parking.as_ref().and_then(|p| p.last());
    for (what, p) in [("at full lock", full), ("at the asked road-wheel angle", l.parking_at.as_ref())] {
        let Some(p) = p else { continue };
        outln!(
            out,
            "  parking {what} (steering wheel {:.1} deg): inner / outer wheel at {:.1} / {:.1} deg; exact beside Barton & Fieldhouse (2018) eqs. 2.15-2.17 [N m]:",
            p.steering_wheel * DEG,
            p.wheels.0.steer.abs() * DEG,
            p.wheels.1.steer.abs() * DEG
        );
        let (i, o) = (p.wheels.0.parking, p.wheels.1.parking);
        if let (Some(i), Some(o)) = (i, o) {
            outln!(
                out,
                "    {:<34} {:>9} {:>9} {:>9} {:>9}",
                "",
                "inner",
                "textbook",
                "outer",
                "textbook"
            );
            outln!(
                out,
                "    {:<34} {:>9.2} {:>9.2} {:>9.2} {:>9.2}",
                format!("scrub (textbook arm h {:.1} mm)", i.scrub_arm * 1e3),
                i.scrub,
                i.scrub_textbook,
                o.scrub,
                o.scrub_textbook
            );
            outln!(
                out,
                "    {:<34} {:>9.2} {:>9.2} {:>9.2} {:>9.2}",
                "jacking",
                i.jacking,
                i.jacking_textbook,
                o.jacking,
                o.jacking_textbook
            );
            outln!(
                out,
                "    {:<34} {:>9.2} {:>9.2} {:>9.2} {:>9.2}",
                "scrub + jacking",
                i.scrub + i.jacking,
                i.scrub_textbook + i.jacking_textbook,
                o.scrub + o.jacking,
                o.scrub_textbook + o.jacking_textbook
            );
        }
    }
    out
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

/// The turns `--transfer-at-g` and `--bank-deg` ask for.
fn transfers(a: &SteerOptions, v: &Vehicle) -> Result<(Vec<kingpin_steer::transfer::Turn>, Option<kingpin_steer::transfer::Banked>)> {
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

/// The lines for [`transfers`]' turns.
fn transfers_text(turns: &[kingpin_steer::transfer::Turn], banked: Option<&kingpin_steer::transfer::Banked>) -> String {
    use kingpin_steer::transfer::G;
    let mut out = String::new();
    if !turns.is_empty() {
        outln!(
            out,
            "wheel loads (Milliken's form; positive ay a left turn) [N]: {:>8} {:>9} {:>9} {:>9} {:>9} {:>10} {:>10} {:>9}",
            "ay [g]",
            "FL",
            "FR",
            "RL",
            "RR",
            "dW front",
            "dW rear",
            "roll deg"
        );
        for t in turns {
            outln!(
                out,
                "  {:>62.3} {:>9.1} {:>9.1} {:>9.1} {:>9.1} {:>10.1} {:>10.1} {:>9.3}",
                t.ay / G,
                t.wheels[0],
                t.wheels[1],
                t.wheels[2],
                t.wheels[3],
                t.transfer.0,
                t.transfer.1,
                t.roll * DEG
            );
        }
        outln!(
            out,
            "  by mechanism [N] (front / rear): {:>8} {:>19} {:>19} {:>19} {:>22} {:>24}",
            "ay [g]",
            "elastic",
            "geometric",
            "unsprung",
            "elastic with overhang",
            "roll with overhang [deg]"
        );
        for t in turns {
            let (f, r) = &t.parts;
            outln!(
                out,
                "  {:>41.3} {:>9.1} / {:>7.1} {:>9.1} / {:>7.1} {:>9.1} / {:>7.1} {:>12.1} / {:>7.1} {:>24.3}",
                t.ay / G,
                f.elastic,
                r.elastic,
                f.geometric,
                r.geometric,
                f.unsprung,
                r.unsprung,
                f.elastic_overhung,
                r.elastic_overhung,
                t.roll_overhung * DEG
            );
        }
        outln!(
            out,
            "  (the transfers above use Milliken's elastic part, the roll moment of the undeflected body; Barton & Fieldhouse (2018) add the sprung weight's overhung moment as the body rolls)"
        );
    }
    if let Some(b) = banked {
        let t = &b.turn;
        outln!(
            out,
            "banked left turn: bank {:.1} deg, R {:.1} m, {:.1} km/h (neutral speed {:.1} km/h): ay in the road plane {:.3} g, normal {:.3} g, effective weight {:.0} N; wheels FL {:.0} FR {:.0} RL {:.0} RR {:.0} N, transfer {:.0} / {:.0} N",
            b.bank * DEG,
            b.radius,
            b.speed * 3.6,
            b.neutral_speed * 3.6,
            t.ay / G,
            t.an / G,
            b.effective_weight,
            t.wheels[0],
            t.wheels[1],
            t.wheels[2],
            t.wheels[3],
            t.transfer.0,
            t.transfer.1
        );
    }
    out
}

/// `--wrench`: the vector kingpin moment of a contact-patch wrench at the left wheel.
fn wrench(a: &SteerOptions, v: &Vehicle) -> Result<Option<(f64, kingpin_steer::loads::KingpinMoment)>> {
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

/// Where Swamy et al.'s (2020) printed chain slips, as the numbers show.
const SWAMY_NOTES: [&str; 3] = [
    "the outer tie-rod reaction 1327.71 N is 73.436 / 0.05531: the total with M_S = 50.796 N m (their Table 5) instead of the 53.758 N m their Table 4 gives (22.64 + 50.796 = 73.436)",
    "the totals 76.390 and 5.755 N m are not the sums of their parts (76.398 and 5.720)",
    "the conclusion's 24.953 N m of column torque is not Table 7's 24.038 N m",
];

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
fn steering_box(a: &SteerOptions, v: &Vehicle, rack_ratio: f64, loads: Option<&Loads>) -> Result<Option<BoxComparison>> {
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
fn toe_overlay(path: &Path, v: &Vehicle, r: &SteerReport) -> Result<Vec<ToeOverlayRow>> {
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
fn linkage_difference_at(v: &Vehicle, r: &SteerReport, radius: f64) -> Option<f64> {
    let x = v.chassis.wheelbase / radius;
    let pts: Vec<(f64, f64)> = r.toe.iter().map(|t| (t.need.ackermann_angle, t.linkage_difference)).collect();
    pts.windows(2).find_map(|w| {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        let (lo, hi) = (x0.min(x1), x0.max(x1));
        (x >= lo - 1e-12 && x <= hi + 1e-12 && x1 != x0).then(|| y0 + (y1 - y0) * (x - x0) / (x1 - x0))
    })
}

impl Steering {
    /// The report section of the optional analyses (`--transfer-at-g`, `--bank-deg`,
    /// `--parking-at-deg`, `--wrench`, `--box-ratio`, `--swamy-chain`), when any was asked for.
    fn extras_section(&self) -> Option<kingpin_report::Section> {
        use kingpin_report::html::fmt_num;
        use kingpin_report::{Section, Table};
        use kingpin_steer::transfer::G;
        let mut tables = Vec::new();
        let mut text = Vec::new();
        if !self.turns.is_empty() {
            tables.push(Table {
                caption: "Wheel loads at the asked lateral accelerations (Milliken's form; positive: a left turn) [N]".into(),
                header: ["ay [g]", "FL", "FR", "RL", "RR", "dW front", "dW rear", "roll [deg]"]
                    .map(String::from)
                    .to_vec(),
                rows: self
                    .turns
                    .iter()
                    .map(|t| {
                        let mut r = vec![fmt_num(t.ay / G)];
                        r.extend(t.wheels.iter().map(|w| fmt_num(*w)));
                        r.extend([fmt_num(t.transfer.0), fmt_num(t.transfer.1), fmt_num(t.roll * DEG)]);
                        r
                    })
                    .collect(),
            });
        }
        if let Some(b) = &self.banked {
            let t = &b.turn;
            tables.push(Table {
                caption: "Banked left turn".into(),
                header: vec!["quantity".into(), "value".into()],
                rows: vec![
                    vec!["bank [deg]".into(), fmt_num(b.bank * DEG)],
                    vec!["radius [m]".into(), fmt_num(b.radius)],
                    vec!["speed [km/h]".into(), fmt_num(b.speed * 3.6)],
                    vec!["neutral speed [km/h]".into(), fmt_num(b.neutral_speed * 3.6)],
                    vec!["ay in the road plane [g]".into(), fmt_num(t.ay / G)],
                    vec!["normal acceleration [g]".into(), fmt_num(t.an / G)],
                    vec!["effective weight [N]".into(), fmt_num(b.effective_weight)],
                    vec!["wheel loads FL / FR / RL / RR [N]".into(), t.wheels.map(fmt_num).join(" / ")],
                ],
            });
        }
        if let Some(p) = self.loads.as_ref().and_then(|l| l.parking_at.as_ref()) {
            let (i, o) = (p.wheels.0.parking, p.wheels.1.parking);
            if let (Some(i), Some(o)) = (i, o) {
                tables.push(Table {
                    caption: format!(
                        "Parking with the inner wheel at {} deg: exact beside Barton & Fieldhouse (2018) eqs. 2.15-2.17 [N m]",
                        fmt_num(p.wheels.0.steer.abs() * DEG)
                    ),
                    header: ["moment", "inner", "inner textbook", "outer", "outer textbook"]
                        .map(String::from)
                        .to_vec(),
                    rows: vec![
                        vec![
                            "scrub".into(),
                            fmt_num(i.scrub),
                            fmt_num(i.scrub_textbook),
                            fmt_num(o.scrub),
                            fmt_num(o.scrub_textbook),
                        ],
                        vec![
                            "jacking".into(),
                            fmt_num(i.jacking),
                            fmt_num(i.jacking_textbook),
                            fmt_num(o.jacking),
                            fmt_num(o.jacking_textbook),
                        ],
                    ],
                });
            }
        }
        if let Some((steer, m)) = &self.wrench {
            text.push(format!(
                "The given wrench at the left wheel ({} deg of steer): kingpin moment {} N m = Fx {} + Fy {} + Fz {} + Mx {} + My {} + Mz {} (vector form).",
                fmt_num(steer * DEG),
                fmt_num(m.total),
                fmt_num(m.fx),
                fmt_num(m.fy),
                fmt_num(m.fz),
                fmt_num(m.mx),
                fmt_num(m.my),
                fmt_num(m.mz)
            ));
        }
        if let Some(b) = &self.steering_box {
            text.push(format!(
                "Against a steering box of ratio {} (efficiency {}): {} turns lock to lock against this rack's {}; the rack of the box's ratio for this corner's {} mm steering arm moves {} mm a turn.",
                fmt_num(b.ratio),
                fmt_num(b.efficiency),
                fmt_num(b.box_turns),
                fmt_num(b.rack_turns),
                fmt_num(b.steering_arm * 1e3),
                fmt_num(b.equivalent_rack_per_turn * 1e3)
            ));
        }
        if let Some(checks) = &self.swamy_chain {
            tables.push(Table {
                caption: "Swamy et al. (2020), Tables 4-7, from the paper's inputs".into(),
                header: ["formula", "stepwise", "chained", "printed", "agrees"].map(String::from).to_vec(),
                rows: checks
                    .iter()
                    .map(|c| {
                        vec![
                            c.name.clone(),
                            fmt_num(c.stepwise),
                            fmt_num(c.chained),
                            fmt_num(c.published),
                            if c.agrees { "yes".into() } else { "no".into() },
                        ]
                    })
                    .collect(),
            });
            text.extend(SWAMY_NOTES.iter().map(|n| format!("Note: {n}.")));
        }
        (!tables.is_empty() || !text.is_empty()).then(|| Section {
            title: "Further analyses asked for".into(),
            text,
            tables,
            charts: Vec::new(),
        })
    }
}

/// What `kingpin steer` computed.
#[derive(Debug, Clone)]
pub enum Analyses {
    /// A complete vehicle file: everything.
    Complete(Box<SteerReport>),
    /// A geometry-only file: the linkage alone.
    GeometryOnly(Box<kingpin_steer::analysis::Geometry>),
}
