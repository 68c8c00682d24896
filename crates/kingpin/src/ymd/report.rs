//! The yaw-moment diagram's report, from the run's outcome.

use super::run::*;
use kingpin_report::{Chart, Report, Section, Series};

impl YmdRun {
    /// The HTML report: CN against Ay, lines of constant steer and of constant body slip.
    pub fn report(&self) -> Report {
        let d = &self.diagram;
        let g = kingpin_vehicle::G;
        let mut c = Chart::new(
            format!("Yaw-moment diagram at {:.0} km/h", d.speed * 3.6),
            "lateral acceleration [g]",
            "yaw moment coefficient CN [-]",
        );
        let every = (d.steers.len() / 7).max(1);
        for (i, row) in d.points.iter().enumerate().filter(|(i, _)| i % every == 0) {
            c.series.push(
                Series::line(
                    format!("steer {:.1} deg", d.steers[i].to_degrees()),
                    row.iter().map(|p| p.ay / g).collect(),
                    row.iter().map(|p| p.cn).collect(),
                )
                .colour(0),
            );
        }
        for j in (0..d.betas.len()).filter(|j| j % every == 0) {
            c.series.push(
                Series::line(
                    format!("slip {:.1} deg", d.betas[j].to_degrees()),
                    d.points.iter().map(|r| r[j].ay / g).collect(),
                    d.points.iter().map(|r| r[j].cn).collect(),
                )
                .colour(1)
                .dashed(),
            );
        }
        Report {
            title: format!("Yaw-moment diagram: {}", self.name),
            subtitle: "The four-wheel car at constant speed (Milliken & Milliken 1995, ch. 8)".into(),
            inputs: vec![
                ("vehicle".into(), self.file.display().to_string()),
                ("tyre".into(), self.tyre.clone()),
            ],
            sections: vec![Section {
                title: "Diagram".into(),
                text: vec![self.text()],
                tables: Vec::new(),
                charts: vec![c],
            }],
        }
    }
}
