//! The lap and envelope reports, from the runs' outcomes.

use super::run::*;
use kingpin_report::{Chart, Report, Section, Series};

impl LapRun {
    /// The HTML report: speed and accelerations against distance.
    pub fn report(&self) -> Report {
        let l = &self.lap;
        let mut speed = Chart::new("Speed", "distance [m]", "speed [km/h]");
        speed.series.push(Series::line(
            self.name.clone(),
            l.distance.clone(),
            l.speed.iter().map(|v| v * 3.6).collect(),
        ));
        let mut acc = Chart::new("Accelerations", "distance [m]", "acceleration [g]");
        let g = kingpin_vehicle::G;
        acc.series
            .push(Series::line("ax", l.distance.clone(), l.ax.iter().map(|a| a / g).collect()));
        acc.series
            .push(Series::line("ay", l.distance.clone(), l.ay.iter().map(|a| a / g).collect()).dashed());
        Report {
            title: format!("Lap: {} on {}", self.name, self.track.name),
            subtitle: "Quasi-steady-state lap of a point-mass car (kingpin-vehicle)".into(),
            inputs: vec![
                ("car".into(), self.car_file.display().to_string()),
                ("track".into(), format!("{} ({:.0} m)", self.track.name, self.track.length())),
            ],
            sections: vec![Section {
                title: "Lap".into(),
                text: vec![self.text()],
                tables: Vec::new(),
                charts: vec![speed, acc],
            }],
        }
    }
}

impl GgRun {
    /// The HTML report: the g-g diagram at each speed.
    pub fn report(&self) -> Report {
        let g = kingpin_vehicle::G;
        let mut c = Chart::new("g-g-V envelope", "lateral acceleration [g]", "longitudinal acceleration [g]");
        for (k, s) in self.slices.iter().enumerate() {
            let ay: Vec<f64> = s.ay.iter().map(|a| a / g).collect();
            c.series.push(
                Series::line(
                    format!("{:.0} km/h", s.speed * 3.6),
                    ay.clone(),
                    s.ax_drive.iter().map(|a| a / g).collect(),
                )
                .colour(k),
            );
            c.series.push(
                Series::line(
                    format!("{:.0} km/h braking", s.speed * 3.6),
                    ay,
                    s.ax_brake.iter().map(|a| a / g).collect(),
                )
                .colour(k)
                .dashed(),
            );
        }
        Report {
            title: format!("g-g-V envelope: {}", self.name),
            subtitle: "Driving and braking against lateral acceleration, a point-mass car (kingpin-vehicle)".into(),
            inputs: Vec::new(),
            sections: vec![Section {
                title: "Envelope".into(),
                text: vec![self.text()],
                tables: Vec::new(),
                charts: vec![c],
            }],
        }
    }
}
