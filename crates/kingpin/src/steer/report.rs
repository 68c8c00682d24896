//! The steering report, from the run's outcome.

use super::run::*;
use super::text::*;
use kingpin_report::html::fmt_num;
use kingpin_report::{Chart, Report, Section, Series, Table};
use kingpin_steer::ackermann::AckermannDefinition;
use kingpin_steer::analysis::Geometry;
use kingpin_steer::analysis::SteerReport;
use kingpin_steer::vehicle::Vehicle;
use std::path::Path;

pub(super) const DEG: f64 = 180.0 / std::f64::consts::PI;

/// The report of `kingpin steer`: geometry, bump and roll steer, Ackermann, transfer, toe need.
/// `overlay`: a toe table's name and its (Ackermann angle L/R \[rad\], outer minus inner \[rad\])
/// points, drawn on the toe chart (`kingpin steer --toe-overlay`).
pub fn steer_report(
    file: &Path,
    tyre: &Path,
    v: &Vehicle,
    g: &Geometry,
    r: Option<&SteerReport>,
    overlay: Option<(&str, &[(f64, f64)])>,
) -> Report {
    let k = &g.static_left.kingpin;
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
            vec!["camber [deg]".into(), fmt_num(g.static_left.camber * DEG)],
            vec!["toe-in [deg]".into(), fmt_num(g.static_toe * DEG)],
            vec!["steering ratio at straight-ahead [-]".into(), fmt_num(g.steering_ratio)],
        ],
    };
    let bump = Chart::new("Bump steer", "wheel travel [mm]", "toe-in [deg]").with(Series::line(
        "left front",
        g.bump.iter().map(|b| b.0 * 1e3).collect(),
        g.bump.iter().map(|b| b.1 * DEG).collect(),
    ));
    let camber = Chart::new("Camber against wheel travel", "wheel travel [mm]", "camber [deg]").with(Series::line(
        "left front",
        g.bump.iter().map(|b| b.0 * 1e3).collect(),
        g.bump.iter().map(|b| b.2 * DEG).collect(),
    ));
    let roll = Chart::new("Roll steer", "roll angle [deg]", "toe-in [deg]")
        .with(Series::line(
            "left",
            g.roll.iter().map(|b| b.0 * DEG).collect(),
            g.roll.iter().map(|b| b.1 * DEG).collect(),
        ))
        .with(Series::line(
            "right",
            g.roll.iter().map(|b| b.0 * DEG).collect(),
            g.roll.iter().map(|b| b.2 * DEG).collect(),
        ));
    let ack = Chart::new(
        "Ackermann curve (left turn)",
        "outer road-wheel angle [deg]",
        "inner road-wheel angle [deg]",
    )
    .with(Series::line(
        "linkage",
        g.ackermann.iter().map(|p| p.outer * DEG).collect(),
        g.ackermann.iter().map(|p| p.inner * DEG).collect(),
    ))
    .with(
        Series::line(
            "ideal (100 % Ackermann)",
            g.ackermann.iter().map(|p| p.outer * DEG).collect(),
            g.ackermann.iter().map(|p| p.ideal_inner * DEG).collect(),
        )
        .dashed(),
    )
    .with(
        Series::line(
            "parallel",
            g.ackermann.iter().map(|p| p.outer * DEG).collect(),
            g.ackermann.iter().map(|p| p.outer * DEG).collect(),
        )
        .dashed(),
    );
    let mut pct = Chart::new("Percent Ackermann by definition", "outer road-wheel angle [deg]", "Ackermann [%]");
    for (i, d) in AckermannDefinition::ALL.iter().enumerate() {
        pct.series.push(Series::line(
            format!("{d:?}"),
            g.ackermann.iter().map(|p| p.outer * DEG).collect(),
            g.ackermann.iter().map(|p| 100.0 * p.percent[i]).collect(),
        ));
    }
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
        ]
        .into_iter()
        .chain(r.map(|r| {
            let (ay, loads, fys) = r.peak_ay;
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
            let toe = match overlay {
                Some((name, pts)) => toe.with(
                    Series::line(
                        format!("given: {name}"),
                        pts.iter().map(|p| p.0 * DEG).collect(),
                        pts.iter().map(|p| p.1 * DEG).collect(),
                    )
                    .with_markers(),
                ),
                None => toe,
            };
            Section {
                title: "Load transfer and the tyres' toe need".into(),
                text: vec![
                    format!(
                        "Peak lateral acceleration by Swamy et al.'s (2020) equations (1)-(5): {} m/s^2 ({} g), front wheel loads {} / {} N, peak lateral forces {} / {} N (outer / inner). Milliken at 1 g: front {} N, rear {} N transferred.",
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
                        "Swamy et al.'s (2020) equations (6)-(10) with the slip angle of peak lateral force at each wheel's load, at {} {} m/s^2 with the loads by {}; a static toe-in change of {} deg per wheel meets the need best (RMS mismatch left {} deg).",
                        if r.toe_basis.given { "the given" } else { "the peak" },
                        fmt_num(r.toe_basis.ay),
                        r.toe_basis.transfer_name,
                        fmt_num(r.best_toe_change.0 * DEG),
                        fmt_num(r.best_toe_change.1 * DEG)
                    ),
                ]
                .into_iter()
                .chain(r.shift.as_ref().map(|s| format!("Hardpoint shift: {}.", shift_sentence(s))))
                .collect(),
                charts: vec![toe],
                ..Section::default()
            }
        }))
        .collect(),
    }
}

/// The section of the torque chain (`kingpin steer --loads`).
pub fn loads_section(l: &Loads) -> Section {
    let x: Vec<f64> = l.turns.iter().map(|p| p.radius).collect();
    let torque = Chart::new("Steering torque in steady turns", "turn radius [m]", "torque [N m]")
        .with(Series::line("pinion", x.clone(), l.turns.iter().map(|p| p.pinion_torque).collect()))
        .with(Series::line(
            "steering wheel, steering further",
            x.clone(),
            l.turns.iter().map(|p| p.wheel_torque.0).collect(),
        ))
        .with(
            Series::line(
                "steering wheel, returning",
                x.clone(),
                l.turns.iter().map(|p| p.wheel_torque.1).collect(),
            )
            .dashed(),
        );
    let mut parts = Chart::new("Kingpin moment of the outer wheel by source", "turn radius [m]", "moment [N m]");
    type Part = fn(&kingpin_steer::loads::KingpinMoment) -> f64;
    let sources: [(&str, Part); 4] = [
        ("Fx (scrub radius)", |k| k.fx),
        ("Fy (trail)", |k| k.fy),
        ("Fz (inclination, castor)", |k| k.fz),
        ("Mx + My + Mz", |k| k.mx + k.my + k.mz),
    ];
    for (name, f) in sources {
        parts.series.push(Series::line(
            name,
            x.clone(),
            l.turns.iter().map(|p| f(&p.wheels.1.kingpin)).collect(),
        ));
    }
    parts
        .series
        .push(Series::line("total", x.clone(), l.turns.iter().map(|p| p.wheels.1.kingpin.total).collect()).dashed());
    // Swamy et al. (2020) Fig. 12: which way each tie rod is loaded (tension positive)
    let tie = Chart::new(
        "Tie-rod forces in steady turns (tension positive; left wheel inner)",
        "turn radius [m]",
        "force [N]",
    )
    .with(Series::line(
        "inner (left) tie rod",
        x.clone(),
        l.turns.iter().map(|p| p.wheels.0.tie_rod).collect(),
    ))
    .with(Series::line(
        "outer (right) tie rod",
        x.clone(),
        l.turns.iter().map(|p| p.wheels.1.tie_rod).collect(),
    ))
    .with(Series::line("rack force (towards +y)", x.clone(), l.turns.iter().map(|p| p.rack_force).collect()).dashed());
    let mut charts = vec![torque, parts, tie];
    if let Some(pts) = &l.parking {
        charts.push(
            Chart::new("Parking torque at the steering wheel", "steering-wheel angle [deg]", "torque [N m]").with(Series::line(
                format!("friction {}", l.parking_friction),
                pts.iter().map(|p| p.steering_wheel * DEG).collect(),
                pts.iter().map(|p| p.wheel_torque.0).collect(),
            )),
        );
    }
    let rows = l
        .turns
        .iter()
        .map(|p| {
            vec![
                fmt_num(p.radius),
                fmt_num(p.speed * 3.6),
                fmt_num(p.ay),
                fmt_num(p.steering_wheel * DEG),
                fmt_num(p.wheels.0.kingpin.total),
                fmt_num(p.wheels.1.kingpin.total),
                fmt_num(p.wheels.0.tie_rod),
                fmt_num(p.wheels.1.tie_rod),
                fmt_num(p.rack_force),
                fmt_num(p.pinion_torque),
                fmt_num(p.wheel_torque.0),
                p.stress.map_or("-".into(), |s| fmt_num(s.safety_von_mises)),
            ]
        })
        .collect();
    Section {
        title: "Steering loads".into(),
        text: vec![
            "Steady left turns: wheel loads by Milliken's transfer, slip angles from the rear axle's share and the front wheels' paths, each wheel's tyre wrench about its kingpin axis (vector form), tie rods by moment balance, the rack by virtual work, the column both ways. Parking: scrub friction of the contact patch and the jacking moments at standstill.".into(),
            l.parking_error.as_ref().map_or(String::new(), |e| format!("Parking not computed: {e}.")),
        ]
        .into_iter()
        .chain(l.skipped.iter().map(|(r, why)| {
            if l.manoeuvre == "steer" {
                format!("Steering-wheel angle {} deg skipped: {why}.", fmt_num(*r))
            } else {
                format!("Radius {} m skipped: {why}.", fmt_num(*r))
            }
        }))
        .filter(|t| !t.is_empty())
        .collect(),
        tables: vec![Table {
            caption: "Torque chain by radius (inner = left wheel)".into(),
            header: [
                "R [m]",
                "V [km/h]",
                "Ay [m/s^2]",
                "steering wheel [deg]",
                "Mkp inner [N m]",
                "Mkp outer [N m]",
                "tie rod inner [N]",
                "tie rod outer [N]",
                "rack [N]",
                "pinion [N m]",
                "wheel [N m]",
                "shaft FoS (von Mises)",
            ]
            .iter()
            .map(|s| s.to_string())
            .collect(),
            rows,
        }]
        .into_iter()
        .chain(textbook_table(l))
        .collect(),
        charts,
    }
}

/// The tightest turn's kingpin moments by source, the vector form beside the textbook scalar
/// forms (Gillespie 1992; the EPS summary after Jazar 2013), per wheel.
pub(super) fn textbook_table(l: &Loads) -> Option<Table> {
    let p = l.turns.first()?;
    let (i, o) = p.wheels;
    let (a, b) = (i.textbook?, o.textbook?);
    let row = |name: &str, vi: f64, si: f64, vo: f64, so: f64| vec![name.to_string(), fmt_num(vi), fmt_num(si), fmt_num(vo), fmt_num(so)];
    Some(Table {
        caption: format!(
            "Kingpin moment by source at {} m: the vector form at the linkage's position beside the textbook scalar forms (static arms, small angles)",
            fmt_num(p.radius)
        ),
        header: ["source", "inner, vector [N m]", "inner, textbook [N m]", "outer, vector [N m]", "outer, textbook [N m]"]
            .iter()
            .map(|h| h.to_string())
            .collect(),
        rows: vec![
            row("Fx (scrub radius)", i.kingpin.fx, a.fx, o.kingpin.fx, b.fx),
            row("Fy (trail)", i.kingpin.fy, a.fy, o.kingpin.fy, b.fy),
            row("Fz (inclination, castor)", i.kingpin.fz, a.fz, o.kingpin.fz, b.fz),
            row("Mz (and Mx, My in the vector form)", i.kingpin.mz + i.kingpin.mx + i.kingpin.my, a.mz, o.kingpin.mz + o.kingpin.mx + o.kingpin.my, b.mz),
            row("total", i.kingpin.total, a.total, o.kingpin.total, b.total),
        ],
    })
}

impl Steering {
    /// The HTML report.
    pub fn report(&self) -> Report {
        let overlay = self.toe_overlay.as_ref().map(|(f, rows)| {
            let name = f
                .file_name()
                .map_or_else(|| f.display().to_string(), |n| n.to_string_lossy().into_owned());
            let l = self.vehicle.chassis.wheelbase;
            (name, rows.iter().map(|r| (l / r.radius, r.difference)).collect::<Vec<_>>())
        });
        let mut rep = steer_report(
            &self.file,
            &self.tyre_path,
            &self.vehicle,
            self.geometry(),
            self.result(),
            overlay.as_ref().map(|(n, p)| (n.as_str(), p.as_slice())),
        );
        if let Some(l) = &self.loads {
            rep.sections.push(loads_section(l));
        }
        if let Some(sec) = self.extras_section() {
            rep.sections.push(sec);
        }
        rep
    }
}

impl Steering {
    /// The report section of the optional analyses (`--transfer-at-g`, `--bank-deg`,
    /// `--parking-at-deg`, `--wrench`, `--box-ratio`, `--swamy-chain`), when any was asked for.
    pub(super) fn extras_section(&self) -> Option<kingpin_report::Section> {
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
