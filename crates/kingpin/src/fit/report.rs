//! The fit report, from the run's outcome.

use super::run::*;
use kingpin_data::segment::{Segmentation, Swept};
use kingpin_data::Run;
use kingpin_fit::mf::{pure_samples, ConditionQuality, StageReport};
use kingpin_fit::staged::FamilyFit;
use kingpin_mf::{MagicFormula, MfOptions, PureForce};
use kingpin_report::html::fmt_num;
use kingpin_report::{Chart, Report, Section, Series, Table};
use std::path::Path;
use std::path::PathBuf;

pub(super) const DEG: f64 = 180.0 / std::f64::consts::PI;

/// Radians to degrees, with the sign of a value that prints as zero dropped.
/// A test level as a label: two decimals at most, trailing zeros dropped, no "-0" (1.59 deg is
/// "1.59", not "2"; 83.37 kPa "83.37"; 0.0 and -0.004 "0").
pub(super) fn level(x: f64) -> String {
    let t = format!("{x:.2}");
    let t = if t.contains('.') {
        t.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        t
    };
    if t == "-0" {
        "0".into()
    } else {
        t
    }
}

pub(super) fn deg0(r: f64) -> f64 {
    let d = r * DEG;
    if d.abs() < 0.005 {
        0.0
    } else {
        d
    }
}

pub(super) fn quantity(which: PureForce) -> (&'static str, &'static str) {
    match which {
        PureForce::Fy0 => ("lateral force Fy (pure slip)", "N"),
        PureForce::Fx0 => ("longitudinal force Fx (pure slip)", "N"),
        PureForce::Mz0 => ("aligning moment Mz (pure slip)", "N m"),
        PureForce::Mx => ("overturning moment Mx", "N m"),
        PureForce::My => ("rolling-resistance moment My", "N m"),
        PureForce::Fx => ("longitudinal force Fx (combined slip)", "N"),
        PureForce::Fy => ("lateral force Fy (combined slip)", "N"),
        PureForce::Mz => ("aligning moment Mz (combined slip)", "N m"),
    }
}

/// The report of a fit: `model` is the final model, `runs` the data, `families` what was fitted.
pub fn fit_report(
    model: &MagicFormula,
    runs: &[(PathBuf, &Run, &Segmentation)],
    families: &[FamilyFit],
    stages: &[(String, StageReport)],
    warnings: &[String],
    output: &std::path::Path,
) -> Report {
    let opts = MfOptions {
        combined: false,
        limits: true,
        ..MfOptions::default()
    };
    let mut sections = Vec::new();
    if !warnings.is_empty() {
        sections.push(Section {
            title: "Warnings".into(),
            text: warnings.iter().map(|w| format!("warning: {w}")).collect(),
            tables: Vec::new(),
            charts: Vec::new(),
        });
    }
    sections.push(stage_section(stages, model, output));
    for fam in families {
        sections.push(family_section(model, runs, fam, stages, &opts));
    }
    Report {
        title: format!("Fit report: {}", output.display()),
        subtitle: format!("Staged Magic Formula fit ({}) against the test data", model.version),
        inputs: runs
            .iter()
            .enumerate()
            .map(|(i, (f, r, s))| {
                (
                    format!("data {}", i + 1),
                    format!("{} ({} samples, {} segments)", f.display(), r.len(), s.segments.len()),
                )
            })
            .collect(),
        sections,
    }
}

/// The table of every stage: samples, coefficients, solver outcome, quality, hold-out quality.
pub(super) fn stage_section(stages: &[(String, StageReport)], model: &MagicFormula, output: &std::path::Path) -> Section {
    let stage_rows: Vec<Vec<String>> = stages
        .iter()
        .map(|(f, s)| {
            vec![
                s.name.clone(),
                f.rsplit('/').next().unwrap_or(f).to_string(),
                s.samples.to_string(),
                s.params.len().to_string(),
                format!("{} after {} iterations", s.solver.termination, s.solver.iterations),
                fmt_num(s.quality.rmse),
                format!("{:.5}", s.quality.r2),
                s.holdout.map_or(String::new(), |h| format!("{} / {:.5}", fmt_num(h.rmse), h.r2)),
                s.unidentifiable.join(", "),
            ]
        })
        .collect();
    Section {
        title: "Stages".into(),
        text: vec![format!(
            "The model written to {} ({}). Each family is fitted in sub-stages (nominal, load, camber, pressure) on the data that excites it; RMSE in N or N m.",
            output.display(),
            model.version
        )],
        tables: vec![Table {
            caption: "Stage by stage".into(),
            header: [
                "stage",
                "data",
                "samples",
                "coefficients",
                "solver",
                "RMSE",
                "R^2",
                "held out RMSE / R^2",
                "not identifiable",
            ]
            .iter()
            .map(|s| s.to_string())
            .collect(),
            rows: stage_rows,
        }],
        charts: Vec::new(),
    }
}

/// One family's section: data against the final model on every sweep (a chart per condition), the
/// residuals over all of them, the quality per test condition and the coefficients.
pub(super) fn family_section(
    model: &MagicFormula,
    runs: &[(PathBuf, &Run, &Segmentation)],
    fam: &FamilyFit,
    stages: &[(String, StageReport)],
    opts: &MfOptions,
) -> Section {
    let (what, unit) = quantity(fam.stage.quantity());
    let (_, run, seg) = &runs[fam.run];
    let samples = pure_samples(run, seg, fam.stage.quantity(), 2);
    let slip = |op: &kingpin_tire::OperatingPoint| match fam.stage.swept() {
        Swept::SlipAngle => op.alpha * DEG,
        Swept::SlipRatio => op.kappa * 100.0,
    };
    let x_label = match fam.stage.swept() {
        Swept::SlipAngle => "slip angle alpha [deg]",
        Swept::SlipRatio => "slip ratio kappa [%]",
    };
    let mut segs: Vec<usize> = samples.iter().map(|(k, _)| *k).collect();
    segs.dedup();
    // every sweep, a chart per test condition (inclination, pressure, fixed slip), its sweeps
    // in order of load, eight at most to a chart
    let groups = sweep_groups(&segs, seg);
    let mut charts = Vec::new();
    for g in &groups {
        let sg0 = &seg.segments[g[0]];
        let cond = format!(
            "IA {}°, {} kPa{}",
            level(deg0(sg0.inclination_rad)),
            level(sg0.pressure_pa / 1e3),
            if fam.stage.swept() == Swept::SlipRatio {
                format!(", slip angle {}°", level(deg0(sg0.fixed_slip)))
            } else {
                String::new()
            }
        );
        let mut chart = Chart::new(
            format!("{}: data and model at {cond}", fam.stage.name()),
            x_label,
            format!("{what} [{unit}]"),
        );
        for (c, k) in g.iter().enumerate() {
            let sg = &seg.segments[*k];
            let mut pts: Vec<(f64, f64, f64)> = samples
                .iter()
                .filter(|(s, _)| s == k)
                .map(|(_, s)| (slip(&s.op), s.y, model.pure_force(fam.stage.quantity(), &s.op, opts, None).0))
                .collect();
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            let label = format!("Fz {:.0} N (sweep {})", sg.load_n, k + 1);
            chart
                .series
                .push(Series::points(label, pts.iter().map(|p| p.0).collect(), pts.iter().map(|p| p.1).collect()).colour(c));
            chart.series.push(
                Series::line(
                    if c == 0 { "model (lines)" } else { "" },
                    pts.iter().map(|p| p.0).collect(),
                    pts.iter().map(|p| p.2).collect(),
                )
                .colour(c),
            );
        }
        charts.push(chart);
    }
    let thin = samples.len().div_ceil(3000).max(1);
    let res: Vec<(f64, f64)> = samples
        .iter()
        .step_by(thin)
        .map(|(_, s)| (slip(&s.op), s.y - model.pure_force(fam.stage.quantity(), &s.op, opts, None).0))
        .collect();
    let resid = Chart::new(
        format!("{}: residuals (data - model)", fam.stage.name()),
        x_label,
        format!("residual [{unit}]"),
    )
    .with(Series::points(
        format!("{} samples", res.len()),
        res.iter().map(|r| r.0).collect(),
        res.iter().map(|r| r.1).collect(),
    ));
    let cond_rows = |cs: &[ConditionQuality], tag: &str| -> Vec<Vec<String>> {
        cs.iter()
            .map(|c| {
                vec![
                    tag.to_string(),
                    format!("{:.0}", c.load_n),
                    format!("{:.2}", deg0(c.inclination_rad)),
                    format!("{:.1}", c.pressure_pa / 1e3),
                    format!("{:.1}", deg0(c.fixed_slip)),
                    c.samples.to_string(),
                    fmt_num(c.quality.rmse),
                    format!("{:.2}", 100.0 * c.quality.nrmse),
                    format!("{:.5}", c.quality.r2),
                ]
            })
            .collect()
    };
    let mut rows = cond_rows(&fam.fit.conditions, "fit");
    rows.extend(cond_rows(&fam.fit.holdout_conditions, "held out"));
    let coefficients = stages
        .iter()
        .rev()
        .map(|(_, st)| st)
        .find(|st| st.name.split(' ').next() == Some(fam.stage.name()))
        .map(coefficient_table);
    Section {
        title: format!("{} ({what})", fam.stage.name()),
        text: vec![format!(
            "Fitted on {} ({} samples at every 2nd). Data against the final model on every one of its {} sweeps, a chart per test condition; residuals over all of them.",
            runs[fam.run].0.display(),
            samples.len(),
            segs.len()
        )],
        tables: vec![Table {
            caption: "Quality per test condition".into(),
            header: [
                "samples of",
                "Fz [N]",
                "IA [deg]",
                "P [kPa]",
                "fixed slip angle [deg]",
                "samples",
                &format!("RMSE [{unit}]"),
                "RMSE / range [%]",
                "R^2",
            ]
            .iter()
            .map(|s| s.to_string())
            .collect(),
            rows,
        }]
        .into_iter()
        .chain(coefficients)
        .collect(),
        charts: charts.into_iter().chain([resid]).collect(),
    }
}

/// The sweeps grouped by test condition (inclination within 0.5 deg, pressure within 3 kPa,
/// fixed slip within 0.01), groups in order of pressure, inclination and slip, each group's
/// sweeps in order of load, cut into charts of eight sweeps at most.
pub(super) fn sweep_groups(segs: &[usize], seg: &Segmentation) -> Vec<Vec<usize>> {
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for k in segs {
        let sg = &seg.segments[*k];
        let same = |j: usize| {
            let o = &seg.segments[j];
            (o.pressure_pa - sg.pressure_pa).abs() < 3000.0
                && (o.inclination_rad - sg.inclination_rad).abs() < 0.5f64.to_radians()
                && (o.fixed_slip - sg.fixed_slip).abs() < 0.01
        };
        match groups.iter_mut().find(|g| same(g[0])) {
            Some(g) => g.push(*k),
            None => groups.push(vec![*k]),
        }
    }
    let key = |k: usize| {
        let s = &seg.segments[k];
        (s.pressure_pa, s.inclination_rad, s.fixed_slip)
    };
    groups.sort_by(|a, b| {
        let (x, y) = (key(a[0]), key(b[0]));
        x.0.total_cmp(&y.0).then(x.1.total_cmp(&y.1)).then(x.2.total_cmp(&y.2))
    });
    let mut out = Vec::new();
    for mut g in groups {
        g.sort_by(|a, b| seg.segments[*a].load_n.total_cmp(&seg.segments[*b].load_n));
        for chunk in g.chunks(8) {
            out.push(chunk.to_vec());
        }
    }
    out
}

/// The coefficients of a family's last stage: value, standard error, and the coefficient each
/// is most correlated with (|r| >= 0.95 is marked: the data hardly tells the two apart).
pub(super) fn coefficient_table(st: &StageReport) -> Table {
    let n = st.params.len();
    let rows = st
        .params
        .iter()
        .enumerate()
        .map(|(i, (key, value, se))| {
            let partner = (0..n)
                .filter(|j| *j != i)
                .filter_map(|j| st.solver.correlation.get(i * n + j).filter(|r| r.is_finite()).map(|r| (j, *r)))
                .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
            let unidentifiable = st.unidentifiable.iter().any(|u| u == key);
            vec![
                key.clone(),
                fmt_num(*value),
                if se.is_finite() { fmt_num(*se) } else { "-".into() },
                if se.is_finite() && *value != 0.0 {
                    format!("{:.1}", 100.0 * se / value.abs())
                } else {
                    "-".into()
                },
                partner.map_or("-".into(), |(j, r)| {
                    format!("{} {r:+.3}{}", st.params[j].0, if r.abs() >= 0.95 { " (strong)" } else { "" })
                }),
                if unidentifiable {
                    "not identifiable: kept at its start value".into()
                } else {
                    String::new()
                },
            ]
        })
        .collect();
    Table {
        caption: format!(
            "Coefficients after stage {} (standard errors and correlations from the final Jacobian)",
            st.name
        ),
        header: [
            "coefficient",
            "value",
            "standard error",
            "standard error / |value| [%]",
            "most correlated with (r)",
            "note",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect(),
        rows,
    }
}

impl Fitted {
    /// The HTML report (data against model per segment, residuals, stage and condition tables).
    pub fn report(&self, output: &Path) -> kingpin_report::Report {
        let runs: Vec<(PathBuf, &Run, &Segmentation)> = self.runs.iter().map(|r| (r.path.clone(), &r.run, &r.segments)).collect();
        fit_report(&self.model, &runs, &self.families, &self.stage_reports(), &self.warnings, output)
    }
}

#[cfg(test)]
mod label_tests {
    /// Chart labels of test levels: "IA -0°" and 1.59 / 3.19 deg labelled "2°" / "3°" were what
    /// the fit report of a real run showed.
    #[test]
    pub(super) fn levels_read_as_tested() {
        assert_eq!(super::level(1.59), "1.59");
        assert_eq!(super::level(3.19), "3.19");
        assert_eq!(super::level(-0.004), "0");
        assert_eq!(super::level(0.0), "0");
        assert_eq!(super::level(2.0), "2");
        assert_eq!(super::level(83.37), "83.37");
        assert_eq!(super::level(69.7), "69.7");
    }
}
