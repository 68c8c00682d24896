//! The EPS report, from the run's outcome.

use super::run::*;
use kingpin_report::html::fmt_num;
use kingpin_report::{Chart, Report, Section, Series, Table};

pub(super) const DEG: f64 = 180.0 / std::f64::consts::PI;

/// The EPS report (`kingpin eps --report`): torque by speed, rack force by source.
pub fn eps_report(run: &EpsRun) -> Report {
    let (a, v, map) = (&run.options, &run.vehicle, &run.map);
    let (coef, tir) = (run.tyre.cornering_coefficient, &run.model.1);
    let speeds = a.speeds();
    let mut torque = Chart::new(
        "Resistant torque at the steering wheel",
        "steering-wheel angle [deg]",
        "torque [N m]",
    );
    let mut parts = Chart::new(
        format!("Rack force by source at {:.0} km/h", a.speeds_kph.last().copied().unwrap_or(0.0)),
        "steering-wheel angle [deg]",
        "rack force [N]",
    );
    for &u in &speeds {
        let pts: Vec<_> = map.iter().filter(|p| p.speed == u).collect();
        torque.series.push(Series::line(
            format!("{:.0} km/h", u * 3.6),
            pts.iter().map(|p| p.steering_wheel * DEG).collect(),
            pts.iter().map(|p| p.wheel_torque).collect(),
        ));
    }
    if let Some(&u) = speeds.last() {
        let pts: Vec<_> = map.iter().filter(|p| p.speed == u).collect();
        let x: Vec<f64> = pts.iter().map(|p| p.steering_wheel * DEG).collect();
        parts.series.push(Series::line(
            "Fx (scrub radius)",
            x.clone(),
            pts.iter().map(|p| p.rack_parts.0).collect(),
        ));
        parts.series.push(Series::line(
            "Fy and Mz (trail)",
            x.clone(),
            pts.iter().map(|p| p.rack_parts.1).collect(),
        ));
        parts.series.push(Series::line(
            "Fz (kingpin inclination, caster)",
            x.clone(),
            pts.iter().map(|p| p.rack_parts.2).collect(),
        ));
        parts
            .series
            .push(Series::line("total", x, pts.iter().map(|p| p.rack_force).collect()).dashed());
    }
    let table = Table {
        caption: "Linear tyre (EPS resistant-torque summary after Jazar 2013)".into(),
        header: vec!["parameter".into(), "value".into()],
        rows: vec![
            vec!["cornering stiffness per load [1/rad]".into(), fmt_num(coef)],
            vec!["pneumatic trail at zero slip [m]".into(), fmt_num(a.trail_zero)],
            vec!["slip of zero trail [deg]".into(), fmt_num(a.trail_zero_slip_deg)],
            vec!["rolling resistance [-]".into(), fmt_num(a.rolling_resistance)],
            vec!["friction [-]".into(), fmt_num(a.friction)],
            vec![
                "column forward / backward efficiency [-]".into(),
                format!(
                    "{} / {}",
                    fmt_num(v.column.forward_efficiency),
                    fmt_num(v.column.backward_efficiency)
                ),
            ],
            vec!["column friction [N m]".into(), fmt_num(v.column.friction_torque)],
        ],
    };
    let mut extra = Vec::new();
    if let Some(p) = run.scalar_point() {
        extra.push(Table {
            caption: format!(
                "The textbook scalar forms (static arms, small angles: Gillespie 1992, the EPS summary) beside the vector form at {} km/h, {} deg [N m]",
                fmt_num(p.speed * 3.6),
                fmt_num(p.steering_wheel.to_degrees())
            ),
            header: ["wheel", "Fx", "Fx scalar", "Fy", "Fy scalar", "Fz", "Fz scalar", "Mz", "Mz scalar"].map(String::from).to_vec(),
            rows: [("left", &p.kingpin.0, &p.scalar.0), ("right", &p.kingpin.1, &p.scalar.1)]
                .iter()
                .map(|(w, k, sc)| {
                    vec![
                        w.to_string(),
                        fmt_num(k.fx),
                        fmt_num(sc.fx),
                        fmt_num(k.fy),
                        fmt_num(sc.fy),
                        fmt_num(k.fz),
                        fmt_num(sc.fz),
                        fmt_num(k.mz),
                        fmt_num(sc.mz),
                    ]
                })
                .collect(),
        });
    }
    if let Some((f, m)) = &run.motor {
        extra.push(Table {
            caption: "Assist motor sizing".into(),
            header: vec!["quantity".into(), "value".into()],
            rows: vec![
                vec!["assist's rack force [N]".into(), fmt_num(*f)],
                vec!["rack speed [m/s]".into(), fmt_num(m.rack_speed)],
                vec!["power at the rack [W]".into(), fmt_num(m.rack_power)],
                vec!["motor shaft power [W]".into(), fmt_num(m.shaft_power)],
                vec!["electrical power [W]".into(), fmt_num(m.electrical_power)],
                vec!["motor torque [N m]".into(), fmt_num(m.motor_torque)],
                vec![
                    "motor speed [rpm]".into(),
                    fmt_num(m.motor_speed * 60.0 / (2.0 * std::f64::consts::PI)),
                ],
            ],
        });
    }
    let mut text = vec!["Steady-state bicycle model for the slip angles, Milliken's transfer for the wheel loads, the vector kingpin moment at each wheel's steered position, the rack force by virtual work.".to_string()];
    if a.fx_left_n != 0.0 || a.fx_right_n != 0.0 {
        text.push(format!(
            "Driving (+) / braking (-) force at the front wheels: left {} N, right {} N (torque steer and brake pull through the scrub radius, in the rack's Fx part).",
            fmt_num(a.fx_left_n),
            fmt_num(a.fx_right_n)
        ));
    }
    text.extend(run.warnings.iter().cloned());
    let r = Report {
    title: format!("EPS resistant torque: {}", v.name),
    subtitle: "EPS resistant torque (after Jazar 2013 and Bhardwaj et al. 2021): the tyre forces' moments about the kingpin axes, through the rack, at the pinion and the wheel".into(),
    inputs: vec![("vehicle".into(), run.file.display().to_string()), ("tyre (for C_alpha)".into(), tir.display().to_string())],
    sections: vec![Section {
        title: "Resistant torque".into(),
        text,
        tables: std::iter::once(table).chain(extra).collect(),
        charts: vec![torque, parts],
    }],
};
    r
}

impl EpsRun {
    /// The HTML report.
    pub fn report(&self) -> Report {
        eps_report(self)
    }
}
