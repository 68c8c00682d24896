//! `kingpin steer VEHICLE.toml`: static geometry, bump and roll steer, Ackermann, load transfer,
//! peak lateral acceleration and the toe the tyres ask for.

use anyhow::{Context, Result};
use clap::Args;
use kingpin_report::html::fmt_num;
use kingpin_report::{Chart, Report, Section, Series, Table};
use kingpin_steer::ackermann::AckermannDefinition;
use kingpin_steer::vehicle::{analyse, SteerReport, Vehicle};
use std::path::{Path, PathBuf};

const DEG: f64 = 180.0 / std::f64::consts::PI;

#[derive(Args)]
pub struct SteerArgs {
    /// The vehicle file (TOML; see examples/vehicles/ and the kingpin_steer::vehicle docs).
    pub vehicle: PathBuf,
    /// Print the analyses as JSON on standard output instead of the summary.
    #[arg(long)]
    pub json: bool,
    /// Write an HTML report into this folder.
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// With --report: each chart as PNG too.
    #[arg(long, requires = "report")]
    pub png: bool,
}

pub fn run(a: SteerArgs) -> Result<i32> {
    let text = std::fs::read_to_string(&a.vehicle).with_context(|| format!("cannot read {}", a.vehicle.display()))?;
    let v = Vehicle::parse(&text, &a.vehicle.display().to_string())?;
    let base = a.vehicle.parent().unwrap_or(Path::new("."));
    let (tyre, tyre_path) = vehicle_tyre(&v, base)?;
    let r = analyse(&v, tyre.as_ref()).with_context(|| format!("{}: analysis", a.vehicle.display()))?;
    if a.json {
        println!("{}", serde_json::to_string_pretty(&r)?);
    } else {
        print_summary(&v, &r);
    }
    if let Some(dir) = &a.report {
        let rep = report(&a.vehicle, &tyre_path, &v, &r);
        let p = rep.write_with(dir, a.png)?;
        eprintln!("report written to {}", p.display());
    }
    Ok(0)
}

/// The vehicle's tyre (a file relative to the vehicle file, or its inline linear tyre) and a
/// name for reports.
pub(crate) fn vehicle_tyre(v: &Vehicle, base: &Path) -> Result<(Box<dyn kingpin_tire::TireModel>, PathBuf)> {
    match (&v.tyre_file, &v.linear_tyre) {
        (Some(f), _) => {
            let p = if Path::new(f).is_absolute() {
                PathBuf::from(f)
            } else {
                base.join(f)
            };
            Ok((load_tyre(&p)?, p))
        }
        (None, Some(l)) => Ok((Box::new(*l), PathBuf::from("(linear tyre in the vehicle file)"))),
        (None, None) => anyhow::bail!("the vehicle file names no tyre"),
    }
}

/// A vehicle's tyre: a Magic Formula `.tir` or a physical (brush) tyre's `.toml`.
pub(crate) fn load_tyre(path: &Path) -> Result<Box<dyn kingpin_tire::TireModel>> {
    if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("toml")) {
        let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
        Ok(Box::new(kingpin_physics::brush::BrushTyre::from_toml(
            &text,
            &path.display().to_string(),
        )?))
    } else {
        Ok(Box::new(kingpin_mf::MagicFormula::from_file(path).map_err(anyhow::Error::from)?))
    }
}

fn print_summary(v: &Vehicle, r: &SteerReport) {
    let k = &r.static_left.kingpin;
    println!("{}", v.name);
    println!(
        "  static (left front): castor {:.2} deg, kingpin inclination {:.2} deg, castor trail at ground {:.1} mm, mechanical trail {:.1} mm,",
        k.castor * DEG,
        k.kingpin_inclination * DEG,
        k.castor_trail_ground * 1e3,
        k.mechanical_trail * 1e3
    );
    println!(
        "    scrub radius {:.1} mm, kingpin offset at hub {:.1} mm, camber {:.2} deg, toe-in {:.3} deg",
        k.scrub_radius * 1e3,
        k.kingpin_offset_hub * 1e3,
        r.static_left.camber * DEG,
        r.static_toe * DEG
    );
    let slope = |pts: &[(f64, f64)]| -> f64 {
        let mid = pts.len() / 2;
        if mid == 0 || mid + 1 >= pts.len() {
            return f64::NAN;
        }
        (pts[mid + 1].1 - pts[mid - 1].1) / (pts[mid + 1].0 - pts[mid - 1].0)
    };
    let bump: Vec<(f64, f64)> = r.bump.iter().map(|b| (b.0, b.1)).collect();
    let roll: Vec<(f64, f64)> = r.roll.iter().map(|b| (b.0, b.1)).collect();
    println!(
        "  bump steer {:.3} deg/10 mm (toe-in per wheel travel up), roll steer {:.3} deg/deg (left toe-in per roll)",
        slope(&bump) * DEG * 0.01,
        slope(&roll)
    );
    if let (Some(f), Some(l)) = (r.ackermann.first(), r.ackermann.last()) {
        println!(
            "  steering ratio {:.2}:1 at straight-ahead; full rack: inner {:.2} deg, outer {:.2} deg (ideal inner {:.2}), radius {:.2} m",
            r.steering_ratio,
            l.inner * DEG,
            l.outer * DEG,
            l.ideal_inner * DEG,
            l.radius
        );
        println!(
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
    println!(
        "  load transfer at 1 g (Milliken): front {:.1} N, rear {:.1} N; roll gradient {:.3} deg/g",
        r.transfer_1g.0,
        r.transfer_1g.1,
        r.transfer_1g.2 * DEG
    );
    let (ay, loads, fys) = r.peak_ay;
    println!(
        "  peak lateral acceleration (seed 001 (1)-(5)): {:.3} m/s^2 = {:.2} g; front loads {:.1} / {:.1} N, peak forces {:.1} / {:.1} N (outer / inner)",
        ay,
        ay / kingpin_steer::transfer::G,
        loads.0,
        loads.1,
        fys.0,
        fys.1
    );
    let m = &r.peak_ay_milliken;
    println!(
        "  peak lateral acceleration (Milliken, both axles): {:.3} m/s^2, limited by the {} axle (capacities {:.3} / {:.3} m/s^2)",
        m.ay, m.limiting_axle, m.capacity.0, m.capacity.1
    );
    println!("  toe the tyres ask for at that acceleration (outer minus inner steer) against the linkage:");
    println!("    {:>6} {:>10} {:>10} {:>10}", "R m", "Ack. deg", "need deg", "link deg");
    for t in &r.toe {
        println!(
            "    {:>6.2} {:>10.3} {:>10.3} {:>10.3}",
            t.need.radius,
            t.need.ackermann_angle * DEG,
            t.need.difference * DEG,
            t.linkage_difference * DEG
        );
    }
    println!(
        "  best static toe-in change {:.3} deg per wheel; remaining RMS mismatch {:.3} deg",
        r.best_toe_change.0 * DEG,
        r.best_toe_change.1 * DEG
    );
}

fn report(file: &Path, tyre: &Path, v: &Vehicle, r: &SteerReport) -> Report {
    let k = &r.static_left.kingpin;
    let geometry = Table {
        caption: "Static geometry of the left front corner".into(),
        header: vec!["quantity".into(), "value".into()],
        rows: vec![
            vec!["castor [deg]".into(), fmt_num(k.castor * DEG)],
            vec!["kingpin inclination [deg]".into(), fmt_num(k.kingpin_inclination * DEG)],
            vec!["castor trail at ground [mm]".into(), fmt_num(k.castor_trail_ground * 1e3)],
            vec!["castor offset at hub [mm]".into(), fmt_num(k.castor_offset_hub * 1e3)],
            vec!["mechanical trail normal to the axis [mm]".into(), fmt_num(k.mechanical_trail * 1e3)],
            vec!["scrub radius (kingpin offset at ground) [mm]".into(), fmt_num(k.scrub_radius * 1e3)],
            vec!["kingpin offset at wheel centre [mm]".into(), fmt_num(k.kingpin_offset_hub * 1e3)],
            vec!["camber [deg]".into(), fmt_num(r.static_left.camber * DEG)],
            vec!["toe-in [deg]".into(), fmt_num(r.static_toe * DEG)],
            vec!["steering ratio at straight-ahead [-]".into(), fmt_num(r.steering_ratio)],
        ],
    };
    let bump = Chart::new("Bump steer", "wheel travel [mm]", "toe-in [deg]").with(Series::line(
        "left front",
        r.bump.iter().map(|b| b.0 * 1e3).collect(),
        r.bump.iter().map(|b| b.1 * DEG).collect(),
    ));
    let camber = Chart::new("Camber against wheel travel", "wheel travel [mm]", "camber [deg]").with(Series::line(
        "left front",
        r.bump.iter().map(|b| b.0 * 1e3).collect(),
        r.bump.iter().map(|b| b.2 * DEG).collect(),
    ));
    let roll = Chart::new("Roll steer", "roll angle [deg]", "toe-in [deg]")
        .with(Series::line(
            "left",
            r.roll.iter().map(|b| b.0 * DEG).collect(),
            r.roll.iter().map(|b| b.1 * DEG).collect(),
        ))
        .with(Series::line(
            "right",
            r.roll.iter().map(|b| b.0 * DEG).collect(),
            r.roll.iter().map(|b| b.2 * DEG).collect(),
        ));
    let ack = Chart::new(
        "Ackermann curve (left turn)",
        "outer road-wheel angle [deg]",
        "inner road-wheel angle [deg]",
    )
    .with(Series::line(
        "linkage",
        r.ackermann.iter().map(|p| p.outer * DEG).collect(),
        r.ackermann.iter().map(|p| p.inner * DEG).collect(),
    ))
    .with(
        Series::line(
            "ideal (100 % Ackermann)",
            r.ackermann.iter().map(|p| p.outer * DEG).collect(),
            r.ackermann.iter().map(|p| p.ideal_inner * DEG).collect(),
        )
        .dashed(),
    )
    .with(
        Series::line(
            "parallel",
            r.ackermann.iter().map(|p| p.outer * DEG).collect(),
            r.ackermann.iter().map(|p| p.outer * DEG).collect(),
        )
        .dashed(),
    );
    let mut pct = Chart::new("Percent Ackermann by definition", "outer road-wheel angle [deg]", "Ackermann [%]");
    for (i, d) in AckermannDefinition::ALL.iter().enumerate() {
        pct.series.push(Series::line(
            format!("{d:?}"),
            r.ackermann.iter().map(|p| p.outer * DEG).collect(),
            r.ackermann.iter().map(|p| 100.0 * p.percent[i]).collect(),
        ));
    }
    let toe = Chart::new(
        "Toe difference the tyres ask for and the linkage gives",
        "Ackermann angle L/R [deg]",
        "outer minus inner steer [deg]",
    )
    .with(
        Series::line(
            "tyres' need",
            r.toe.iter().map(|t| t.need.ackermann_angle * DEG).collect(),
            r.toe.iter().map(|t| t.need.difference * DEG).collect(),
        )
        .with_markers(),
    )
    .with(
        Series::line(
            "linkage",
            r.toe.iter().map(|t| t.need.ackermann_angle * DEG).collect(),
            r.toe.iter().map(|t| t.linkage_difference * DEG).collect(),
        )
        .with_markers(),
    );
    let (ay, loads, fys) = r.peak_ay;
    Report {
        title: format!("Steering geometry: {}", v.name),
        subtitle: "Kinematics from hardpoints, Ackermann, load transfer and the toe the tyres ask for".into(),
        inputs: vec![
            ("vehicle".into(), file.display().to_string()),
            ("tyre".into(), tyre.display().to_string()),
            ("percent Ackermann definitions".into(), AckermannDefinition::ALL.map(|d| d.describe()).join("; ")),
        ],
        sections: vec![
            Section {
                title: "Geometry".into(),
                tables: vec![geometry],
                charts: vec![bump, camber, roll],
                ..Section::default()
            },
            Section {
                title: "Ackermann".into(),
                text: vec!["Left turns: the left wheel is the inner one. Angles include the static toe; the JSON also gives the percentages without it.".into()],
                charts: vec![ack, pct],
                ..Section::default()
            },
            Section {
                title: "Load transfer and the tyres' toe need".into(),
                text: vec![
                    format!(
                        "Peak lateral acceleration by seed 001's equations (1)-(5): {} m/s^2 ({} g), front wheel loads {} / {} N, peak lateral forces {} / {} N (outer / inner). Milliken at 1 g: front {} N, rear {} N transferred.",
                        fmt_num(ay),
                        fmt_num(ay / kingpin_steer::transfer::G),
                        fmt_num(loads.0),
                        fmt_num(loads.1),
                        fmt_num(fys.0),
                        fmt_num(fys.1),
                        fmt_num(r.transfer_1g.0),
                        fmt_num(r.transfer_1g.1)
                    ),
                    format!(
                        "Seed 001's equations (6)-(10) with the slip angle of peak lateral force at each wheel's load; a static toe-in change of {} deg per wheel meets the need best (RMS mismatch left {} deg).",
                        fmt_num(r.best_toe_change.0 * DEG),
                        fmt_num(r.best_toe_change.1 * DEG)
                    ),
                ],
                charts: vec![toe],
                ..Section::default()
            },
        ],
    }
}
