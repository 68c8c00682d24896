//! The study report, from the run's outcome.

use super::run::Study;
use crate::characteristics::{ranking_section, sections};
use kingpin_report::html::fmt_num;
use kingpin_report::{Chart, Report, Section, Series, Table};

pub(super) const DEG: f64 = 180.0 / std::f64::consts::PI;

/// The study report: decisions, ranking, the tyres' characteristics, steering, the DOE.
pub fn study_report(study: &Study) -> Report {
    let (s, sr, eps, chars, ranked) = (&study.spec, &study.steering, &study.eps, &study.chars, &study.ranked);
    let (load, weights, v, vpath, tyre_files) = (study.load, &study.weights, &study.vehicle, &study.vehicle_file, &study.tyre_files);
    let summary_rows = study.summary_rows();
    let mut secs = vec![Section {
        title: "Decisions".into(),
        text: vec![format!("Study {} on {}.", s.name, v.name)],
        tables: vec![Table {
            caption: "Summary".into(),
            header: vec!["decision".into(), "value".into()],
            rows: summary_rows,
        }],
        charts: Vec::new(),
    }];
    if !study.warnings.is_empty() {
        secs.push(Section {
            title: "Warnings".into(),
            text: study.warnings.clone(),
            tables: Vec::new(),
            charts: Vec::new(),
        });
    }
    secs.push(ranking_section(ranked, load, weights));
    if study.fits.iter().any(|f| !f.is_empty()) {
        let mut fit = Section {
            title: "Fit quality of the tyres fitted".into(),
            text: vec!["Each tyre given as test data (or a virtual run) was fitted to the Magic Formula stage by stage; the families not listed keep the Magic Formula's defaults and are left out of the charts below (the fitted file's [KINGPIN_PROVENANCE] block).".into()],
            ..Section::default()
        };
        for (t, stages) in s.tyre.iter().zip(&study.fits).filter(|(_, f)| !f.is_empty()) {
            fit.tables.push(Table {
                caption: format!("{}: stage by stage", t.name),
                header: ["stage", "samples", "coefficients", "solver", "RMSE", "R^2", "not identifiable"]
                    .iter()
                    .map(|h| h.to_string())
                    .collect(),
                rows: stages
                    .iter()
                    .map(|st| {
                        vec![
                            st.name.clone(),
                            st.samples.to_string(),
                            st.params.len().to_string(),
                            format!("{} after {} iterations", st.solver.termination, st.solver.iterations),
                            format!(
                                "{} {}",
                                fmt_num(st.quality.rmse),
                                if st.name.starts_with('f') { "N" } else { "N m" }
                            ),
                            format!("{:.5}", st.quality.r2),
                            st.unidentifiable.join(", "),
                        ]
                    })
                    .collect(),
            });
        }
        secs.push(fit);
    }
    secs.extend(sections(chars));
    let mut toe = Chart::new(
        "Toe difference the tyres ask for and the linkage gives",
        "Ackermann angle L/R [deg]",
        "outer minus inner steer [deg]",
    );
    toe.series.push(
        Series::line(
            "tyres' need",
            sr.toe.iter().map(|t| t.need.ackermann_angle * DEG).collect(),
            sr.toe.iter().map(|t| t.need.difference * DEG).collect(),
        )
        .with_markers(),
    );
    toe.series.push(
        Series::line(
            "linkage",
            sr.toe.iter().map(|t| t.need.ackermann_angle * DEG).collect(),
            sr.toe.iter().map(|t| t.linkage_difference * DEG).collect(),
        )
        .with_markers(),
    );
    let mut eps_chart = Chart::new(
        "EPS resistant torque at the steering wheel",
        "steering-wheel angle [deg]",
        "torque [N m]",
    );
    let mut sp: Vec<f64> = eps.iter().map(|p| p.speed).collect();
    sp.dedup();
    for u in sp {
        let pts: Vec<_> = eps.iter().filter(|p| p.speed == u).collect();
        eps_chart.series.push(Series::line(
            format!("{:.0} km/h", u * 3.6),
            pts.iter().map(|p| p.steering_wheel * DEG).collect(),
            pts.iter().map(|p| p.wheel_torque).collect(),
        ));
    }
    secs.push(Section {
        title: "Steering".into(),
        charts: vec![toe, eps_chart],
        ..Section::default()
    });
    if let Some(e) = &study.doe {
        for mut sec in e.report().sections {
            sec.title = format!("DOE: {}", sec.title);
            secs.push(sec);
        }
    }
    let report = Report {
        title: format!("Study: {}", s.name),
        subtitle: "From tyre data to steering design in one run".into(),
        inputs: std::iter::once(("study".to_string(), study.file.display().to_string()))
            .chain(std::iter::once(("vehicle".to_string(), vpath.display().to_string())))
            .chain(
                tyre_files
                    .iter()
                    .zip(&s.tyre)
                    .map(|(f, t)| (format!("tyre {}", t.name), f.display().to_string())),
            )
            .collect(),
        sections: secs,
    };

    report
}

impl Study {
    /// The report (decisions, ranking, tyres, steering, the DOE).
    pub fn report(&self) -> Report {
        study_report(self)
    }
}
