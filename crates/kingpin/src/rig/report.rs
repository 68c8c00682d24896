//! The rig report: the truck-tyre study's figures and the tables, from the run's outcome.

use super::run::*;
use kingpin_physics::rig::Cornering;
use kingpin_report::html::fmt_num;
use kingpin_report::{Chart, Report, Section, Series, Table};
use kingpin_tire::TireModel;

pub(super) const DEG: f64 = 180.0 / std::f64::consts::PI;

/// The report of a rig run.
pub fn rig_report(r: &RigRun) -> Report {
    let mut section = Section {
        title: match r.test {
            crate::rig::RigTest::Footprint => "Footprint test",
            crate::rig::RigTest::Stiffness => "Vertical stiffness test",
            crate::rig::RigTest::Cornering => "Cornering test",
            crate::rig::RigTest::Modal => "Modal (drum-cleat) test",
            crate::rig::RigTest::Protocol => "Protocol run",
        }
        .into(),
        ..Section::default()
    };
    let (pressures, speeds, p0) = (&r.conditions.pressures, &r.conditions.speeds, r.conditions.p0);
    match &r.result {
        RigResult::Footprint(fp) => {
            let mut c = Chart::new("Contact area against load", "vertical load [kN]", "contact area [cm^2]");
            for &p in pressures {
                let r: Vec<_> = fp.iter().filter(|f| f.pressure == p).collect();
                c.series.push(
                    Series::line(
                        format!("{:.1} kPa", p / 1e3),
                        r.iter().map(|f| f.load / 1e3).collect(),
                        r.iter().map(|f| f.area * 1e4).collect(),
                    )
                    .with_markers(),
                );
            }
            section.charts.push(c);
            section.tables.push(Table {
                caption:
                    "Footprint: contact length, width and area (area falls with pressure and grows with load, as in the truck-tyre study)"
                        .into(),
                header: vec![
                    "Fz [kN]".into(),
                    "P [kPa]".into(),
                    "length [mm]".into(),
                    "width [mm]".into(),
                    "area [cm^2]".into(),
                ],
                rows: fp
                    .iter()
                    .map(|f| {
                        vec![
                            fmt_num(f.load / 1e3),
                            fmt_num(f.pressure / 1e3),
                            fmt_num(f.length * 1e3),
                            fmt_num(f.width * 1e3),
                            fmt_num(f.area * 1e4),
                        ]
                    })
                    .collect(),
            });
        }
        RigResult::Stiffness(k) => {
            section.tables.push(Table {
                caption: "Vertical stiffness from the load ramp (linear in pressure, independent of load)".into(),
                header: vec!["P [kPa]".into(), "vertical stiffness [kN/m]".into()],
                rows: k.iter().map(|q| vec![fmt_num(q.0 / 1e3), fmt_num(q.1 / 1e3)]).collect(),
            });
            section.charts.push(
                Chart::new(
                    "Vertical stiffness against pressure",
                    "inflation pressure [kPa]",
                    "vertical stiffness [kN/m]",
                )
                .with(
                    Series::line(
                        "load ramp",
                        k.iter().map(|q| q.0 / 1e3).collect(),
                        k.iter().map(|q| q.1 / 1e3).collect(),
                    )
                    .with_markers(),
                ),
            );
        }
        RigResult::Cornering(c) => {
            // the study's six figures: Fy (12-14) and Mz (15-17) against slip at its three loads
            // (nominal pressure, the highest speed), speeds (nominal load and pressure) and
            // pressures (nominal load, the highest speed)
            let mid_p = pressures.get(pressures.len() / 2).copied().unwrap_or(p0);
            let fast = speeds.last().copied().unwrap_or(0.0);
            let mut loads: Vec<f64> = c.iter().map(|s| s.load).collect();
            loads.sort_by(f64::total_cmp);
            loads.dedup();
            let mid_l = loads.get(loads.len() / 2).copied().unwrap_or(0.0);
            type Pick = fn(&Cornering, f64, f64, f64) -> bool;
            type Label = fn(&Cornering) -> String;
            type Family<'a> = (&'a str, &'a str, String, Pick, Label);
            let families: [Family; 3] = [
                (
                    "12",
                    "15",
                    format!("at {:.1} kPa, {:.0} km/h, the loads", mid_p / 1e3, fast * 3.6),
                    |s, p, v, _| s.pressure == p && s.speed == v,
                    |s| format!("{:.1} kN", s.load / 1e3),
                ),
                (
                    "13",
                    "16",
                    format!("at {:.1} kN, {:.1} kPa, the speeds", mid_l / 1e3, mid_p / 1e3),
                    |s, p, _, l| s.pressure == p && s.load == l,
                    |s| format!("{:.0} km/h", s.speed * 3.6),
                ),
                (
                    "14",
                    "17",
                    format!("at {:.1} kN, {:.0} km/h, the pressures", mid_l / 1e3, fast * 3.6),
                    |s, _, v, l| s.speed == v && s.load == l,
                    |s| format!("{:.1} kPa", s.pressure / 1e3),
                ),
            ];
            let mut mz_charts = Vec::new();
            for (fig_fy, fig_mz, what, pick, label) in families {
                let mut fy = Chart::new(
                    format!("Lateral force {what} (the study's Fig. {fig_fy})"),
                    "slip angle [deg]",
                    "lateral force -Fy [kN]",
                );
                let mut mz = Chart::new(
                    format!("Aligning moment {what} (the study's Fig. {fig_mz})"),
                    "slip angle [deg]",
                    "aligning moment Mz [N m]",
                );
                for s in c.iter().filter(|s| pick(s, mid_p, fast, mid_l)) {
                    let x: Vec<f64> = s.alpha.iter().map(|a| a * DEG).collect();
                    fy.series
                        .push(Series::line(label(s), x.clone(), s.fy.iter().map(|v| -v / 1e3).collect()));
                    mz.series.push(Series::line(label(s), x, s.mz.clone()));
                }
                section.charts.push(fy);
                mz_charts.push(mz);
            }
            section.charts.extend(mz_charts);
            section.tables.push(Table {
                caption: "Cornering stiffness, slope between 0 and 2 deg (as the truck-tyre cornering study takes it)".into(),
                header: vec!["Fz [kN]".into(), "P [kPa]".into(), "V [km/h]".into(), "C [kN/deg]".into()],
                rows: c
                    .iter()
                    .map(|s| {
                        vec![
                            fmt_num(s.load / 1e3),
                            fmt_num(s.pressure / 1e3),
                            fmt_num(s.speed * 3.6),
                            fmt_num(s.stiffness_0_2 / DEG / 1e3),
                        ]
                    })
                    .collect(),
            });
        }
        RigResult::Modal { modes: m, .. } => {
            let mut sp = Chart::new(
                "Spectrum of the hub's vertical force after the cleat",
                "frequency [Hz]",
                "|Fz| [N s]",
            );
            for r in m {
                sp.series.push(Series::line(
                    format!("{:.1} kPa", r.pressure / 1e3),
                    r.spectrum.0.clone(),
                    r.spectrum.1.clone(),
                ));
            }
            section.charts.push(sp);
            section.charts.push(
                Chart::new("First modes against pressure", "inflation pressure [kPa]", "frequency [Hz]")
                    .with(
                        Series::line(
                            "vertical",
                            m.iter().map(|r| r.pressure / 1e3).collect(),
                            m.iter().map(|r| r.vertical_hz).collect(),
                        )
                        .with_markers(),
                    )
                    .with(
                        Series::line(
                            "fore-aft",
                            m.iter().map(|r| r.pressure / 1e3).collect(),
                            m.iter().map(|r| r.longitudinal_hz).collect(),
                        )
                        .with_markers(),
                    ),
            );
        }
        RigResult::Protocol { run, protocol: p, output } => {
            section.tables.push(Table {
                caption: "Virtual protocol run".into(),
                header: vec!["item".into(), "value".into()],
                rows: vec![
                    vec![
                        "file".into(),
                        output.as_ref().map_or("(not written)".into(), |o| o.display().to_string()),
                    ],
                    vec!["samples".into(), run.len().to_string()],
                    vec!["duration [s]".into(), fmt_num(run.duration().unwrap_or(0.0))],
                    vec![
                        "loads [kN]".into(),
                        p.loads_n.iter().map(|l| fmt_num(l / 1e3)).collect::<Vec<_>>().join(", "),
                    ],
                    vec![
                        "pressures [kPa]".into(),
                        p.pressures_pa.iter().map(|l| fmt_num(l / 1e3)).collect::<Vec<_>>().join(", "),
                    ],
                    vec![
                        "inclinations [deg]".into(),
                        p.inclinations_rad.iter().map(|l| fmt_num(l * DEG)).collect::<Vec<_>>().join(", "),
                    ],
                    vec!["speed [km/h]".into(), fmt_num(p.speed_mps * 3.6)],
                ],
            });
        }
    }
    Report {
        title: format!("Virtual rig: {}", r.tyre.name()),
        subtitle: "The truck-tyre cornering study's virtual tests on the physical tyre".into(),
        inputs: vec![("tyre".into(), r.file.display().to_string())],
        sections: vec![section],
    }
}

impl RigRun {
    /// The HTML report.
    pub fn report(&self) -> Report {
        rig_report(self)
    }
}
