//! The EPS report (`kingpin eps --report`).

use crate::eps::EpsRun;
use kingpin_report::html::fmt_num;
use kingpin_report::{Chart, Report, Section, Series, Table};

const DEG: f64 = 180.0 / std::f64::consts::PI;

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
    let r = Report {
    title: format!("EPS resistant torque: {}", v.name),
    subtitle: "EPS resistant torque (after Jazar 2013 and Bhardwaj et al. 2021): the tyre forces' moments about the kingpin axes, through the rack, at the pinion and the wheel".into(),
    inputs: vec![("vehicle".into(), run.file.display().to_string()), ("tyre (for C_alpha)".into(), tir.display().to_string())],
    sections: vec![Section {
        title: "Resistant torque".into(),
        text: vec!["Steady-state bicycle model for the slip angles, Milliken's transfer for the wheel loads, the vector kingpin moment at each wheel's steered position, the rack force by virtual work.".into()],
        tables: vec![table],
        charts: vec![torque, parts],
    }],
};
    r
}
