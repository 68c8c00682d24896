//! The yaw-moment diagram's report, from the run's outcome.

use super::run::*;
use super::text::overlay_text;
use kingpin_report::{Chart, Report, Section, Series};

impl YmdRun {
    /// The HTML report: CN against Ay, lines of constant steer and of constant body slip.
    pub fn report(&self) -> Report {
        overlay_report(std::slice::from_ref(self))
    }
}

/// The diagrams of several vehicles overlaid (a colour each): lines of constant steer solid, of
/// constant body slip dashed.
pub fn overlay_report(runs: &[YmdRun]) -> Report {
    let g = kingpin_vehicle::G;
    let several = runs.len() > 1;
    let mut c = Chart::new(
        format!(
            "Yaw-moment diagram at {:.0} km/h",
            runs.first().map_or(0.0, |r| r.diagram.speed * 3.6)
        ),
        "lateral acceleration [g]",
        "yaw moment coefficient CN [-]",
    );
    for (k, run) in runs.iter().enumerate() {
        let d = &run.diagram;
        let label = |s: String| if several { format!("{}: {s}", run.name) } else { s };
        let (steer_colour, slip_colour) = if several { (k, k) } else { (0, 1) };
        let every = (d.steers.len() / 7).max(1);
        for (i, row) in d.points.iter().enumerate().filter(|(i, _)| i % every == 0) {
            c.series.push(
                Series::line(
                    label(format!("steer {:.1} deg", d.steers[i].to_degrees())),
                    row.iter().map(|p| p.ay / g).collect(),
                    row.iter().map(|p| p.cn).collect(),
                )
                .colour(steer_colour),
            );
        }
        for j in (0..d.betas.len()).filter(|j| j % every == 0) {
            c.series.push(
                Series::line(
                    label(format!("slip {:.1} deg", d.betas[j].to_degrees())),
                    d.points.iter().map(|r| r[j].ay / g).collect(),
                    d.points.iter().map(|r| r[j].cn).collect(),
                )
                .colour(slip_colour)
                .dashed(),
            );
        }
    }
    Report {
        title: format!(
            "Yaw-moment diagram: {}",
            runs.iter().map(|r| r.name.clone()).collect::<Vec<_>>().join(" vs ")
        ),
        subtitle: "The four-wheel car at constant speed (Milliken & Milliken 1995, ch. 8)".into(),
        inputs: runs
            .iter()
            .flat_map(|r| {
                [
                    ("vehicle".to_string(), r.file.display().to_string()),
                    ("tyre".to_string(), r.tyre.clone()),
                ]
            })
            .collect(),
        sections: vec![Section {
            title: "Diagram".into(),
            text: vec![overlay_text(runs)],
            tables: Vec::new(),
            charts: vec![c],
        }],
    }
}
