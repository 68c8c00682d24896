//! The DOE report, from the run's outcome.

use super::run::*;
use super::spec::{response, RESPONSES};
use kingpin_analysis::characteristics::Responses;
use kingpin_analysis::doe::{Factor, Goal, Surface};
use kingpin_report::html::fmt_num;
use kingpin_report::{Chart, Report, Section, Series, Table};
use std::path::Path;

#[allow(clippy::too_many_arguments)]
/// The report of a design of experiments: runs, surfaces, main effects and the optimum.
pub(crate) fn doe_report(
    study: &Path,
    p: &Prepared,
    pts: &[Vec<f64>],
    res: &[Responses],
    surfaces: &[(&str, Surface)],
    x_opt: &[f64],
    y_opt: f64,
    best_run: usize,
) -> Report {
    let mut header = vec!["run".to_string()];
    header.extend(p.factors.iter().map(|f| format!("{} [{}]", f.name, f.unit)));
    header.extend(RESPONSES.iter().map(|(n, u)| format!("{n} [{u}]")));
    let runs = Table {
        caption: "Runs and responses".into(),
        header,
        rows: pts
            .iter()
            .zip(res)
            .enumerate()
            .map(|(i, (x, r))| {
                let mut row = vec![(i + 1).to_string()];
                row.extend(x.iter().map(|v| fmt_num(*v)));
                row.extend(RESPONSES.iter().map(|(n, _)| fmt_num(response(r, n))));
                row
            })
            .collect(),
    };
    let fit_table = Table {
        caption: "Quadratic response surfaces (coded factors): goodness of fit and main effects (low to high, others at their centres)"
            .into(),
        header: {
            let mut h = vec!["response".to_string(), "R^2".into(), "adjusted R^2".into(), "RMSE".into()];
            h.extend(p.factors.iter().map(|f| format!("effect of {}", f.name)));
            h
        },
        rows: surfaces
            .iter()
            .map(|(n, s)| {
                let mut r = vec![n.to_string(), format!("{:.5}", s.r2), format!("{:.5}", s.adj_r2), fmt_num(s.rmse)];
                r.extend(s.main_effects().iter().map(|e| fmt_num(*e)));
                r
            })
            .collect(),
    };
    let obj = &surfaces.iter().find(|(n, _)| *n == p.objective).expect("objective").1;
    let coef_table = Table {
        caption: format!("Surface of {}: coefficients in coded units with standard errors", p.objective),
        header: vec!["term".into(), "coefficient".into(), "standard error".into()],
        rows: obj
            .terms
            .iter()
            .zip(obj.coef.iter().zip(&obj.se))
            .map(|(t, (c, e))| vec![t.label(&p.factors), fmt_num(*c), fmt_num(*e)])
            .collect(),
    };
    let unit = RESPONSES.iter().find(|(n, _)| *n == p.objective).map_or("", |x| x.1);
    let charts = effect_charts(p, obj, pts, res, x_opt, unit);
    let at: Vec<String> = p
        .factors
        .iter()
        .zip(x_opt)
        .map(|(f, v)| format!("{} {} {}", f.name, fmt_num(*v), f.unit))
        .collect();
    let bx: Vec<String> = p
        .factors
        .iter()
        .zip(&pts[best_run])
        .map(|(f, v)| format!("{} {} {}", f.name, fmt_num(*v), f.unit))
        .collect();
    let summary = Section {
        title: "Decision".into(),
        text: vec![
            format!(
                "Objective: {} ({}). Optimum of the fitted surface inside the factor ranges: {} giving {} {unit} (surface R^2 {:.4}).",
                p.objective,
                p.goal,
                at.join(", "),
                fmt_num(y_opt),
                obj.r2
            ),
            format!("Best run: {} ({}) with {} {unit}.", best_run + 1, bx.join(", "), fmt_num(response(&res[best_run], &p.objective))),
            "The steering moment is Mz - t_c Fy: aligning moment plus mechanical (caster) trail times the lateral force (Swamy et al. 2020, section 2.6). steer_peak_ratio is the slip angle of its peak over that of the lateral-force peak; their caster rule wants it just under 1.".into(),
        ],
        tables: vec![coef_table],
        charts,
    };
    let mut inputs = vec![
        ("study".to_string(), study.display().to_string()),
        ("tyre".into(), p.model.name()),
        ("load".into(), format!("{} N", fmt_num(p.study.load_n))),
        ("design".into(), format!("{}, {} runs", p.design, pts.len())),
    ];
    inputs.extend(factor_inputs(&p.factors));
    Report {
        title: format!("Design of experiments: {}", p.model.name()),
        subtitle: "Camber, pressure and caster chosen from the tyre model by a response surface".into(),
        inputs,
        sections: vec![
            summary,
            Section {
                title: "Runs".into(),
                tables: vec![runs],
                ..Section::default()
            },
            Section {
                title: "Response surfaces".into(),
                tables: vec![fit_table],
                ..Section::default()
            },
        ],
    }
}

/// The main effects (the surface along each factor, the others at the optimum, with the runs)
/// and the interaction of the first two factors.
pub(super) fn effect_charts(p: &Prepared, obj: &Surface, pts: &[Vec<f64>], res: &[Responses], x_opt: &[f64], unit: &str) -> Vec<Chart> {
    let ys: Vec<f64> = res.iter().map(|r| response(r, &p.objective)).collect();
    surface_charts(&p.factors, &p.objective, obj, pts, &ys, x_opt, unit)
}

/// [`effect_charts`] for any factors and measured responses `ys`.
pub(super) fn surface_charts(
    factors: &[Factor],
    objective: &str,
    obj: &Surface,
    pts: &[Vec<f64>],
    ys_runs: &[f64],
    x_opt: &[f64],
    unit: &str,
) -> Vec<Chart> {
    let mut charts = Vec::new();
    let yl = |u: &str| {
        if u.is_empty() {
            objective.to_string()
        } else {
            format!("{objective} [{u}]")
        }
    };
    let xl = |f: &Factor| {
        if f.unit.is_empty() {
            f.name.clone()
        } else {
            format!("{} [{}]", f.name, f.unit)
        }
    };
    for (i, f) in factors.iter().enumerate() {
        let xs: Vec<f64> = (0..=40).map(|k| f.low + (f.high - f.low) * k as f64 / 40.0).collect();
        let ys: Vec<f64> = xs
            .iter()
            .map(|x| {
                let mut v = x_opt.to_vec();
                v[i] = *x;
                obj.predict(&v)
            })
            .collect();
        let mut c = Chart::new(
            format!("Effect of {} on {objective} (surface: others at the optimum)", f.name),
            xl(f),
            yl(unit),
        )
        .with(Series::line("surface", xs, ys));
        c.series
            .push(Series::line("runs", pts.iter().map(|x| x[i]).collect(), ys_runs.to_vec()).with_markers());
        // markers only: break the line between runs
        if let Some(s) = c.series.last_mut() {
            let (x, y) = (s.x.clone(), s.y.clone());
            s.x = x.iter().flat_map(|v| [*v, f64::NAN]).collect();
            s.y = y.iter().flat_map(|v| [*v, f64::NAN]).collect();
        }
        charts.push(c);
    }
    // interaction: the objective against the first factor at the low, centre and high second
    if factors.len() >= 2 {
        let (f0, f1) = (&factors[0], &factors[1]);
        let mut c = Chart::new(format!("Interaction of {} and {}", f0.name, f1.name), xl(f0), yl(unit));
        for lvl in [f1.low, 0.5 * (f1.low + f1.high), f1.high] {
            let xs: Vec<f64> = (0..=40).map(|k| f0.low + (f0.high - f0.low) * k as f64 / 40.0).collect();
            let ys = xs
                .iter()
                .map(|x| {
                    let mut v = x_opt.to_vec();
                    v[0] = *x;
                    v[1] = lvl;
                    obj.predict(&v)
                })
                .collect();
            c.series.push(Series::line(
                format!("{} {} {}", f1.name, fmt_num(lvl), f1.unit).trim_end().to_string(),
                xs,
                ys,
            ));
        }
        charts.push(c);
    }
    charts
}

#[allow(clippy::too_many_arguments)]
/// The report of a design of experiments on measured responses (`kingpin doe RESPONSES.csv`).
pub(crate) fn measured_report(
    path: &Path,
    factors: &[Factor],
    response: &(String, String),
    pts: &[Vec<f64>],
    ys: &[f64],
    s: &Surface,
    goal: Goal,
    (x_opt, y_opt): (&[f64], f64),
    best_run: usize,
) -> Report {
    let (name, unit) = (response.0.as_str(), response.1.as_str());
    let lab = |n: &str, u: &str| if u.is_empty() { n.to_string() } else { format!("{n} [{u}]") };
    let mut header = vec!["run".to_string()];
    header.extend(factors.iter().map(|f| lab(&f.name, &f.unit)));
    header.push(lab(name, unit));
    header.push(format!("surface [{unit}]"));
    let runs = Table {
        caption: "Measured runs and the fitted surface at each".into(),
        header,
        rows: pts
            .iter()
            .zip(ys)
            .enumerate()
            .map(|(i, (x, y))| {
                let mut row = vec![(i + 1).to_string()];
                row.extend(x.iter().map(|v| fmt_num(*v)));
                row.push(fmt_num(*y));
                row.push(fmt_num(s.predict(x)));
                row
            })
            .collect(),
    };
    let coef_table = Table {
        caption: format!("Surface of {name}: coefficients in coded units (-1 low, +1 high) with standard errors"),
        header: vec!["term".into(), format!("coefficient [{unit}]"), format!("standard error [{unit}]")],
        rows: s
            .terms
            .iter()
            .zip(s.coef.iter().zip(&s.se))
            .map(|(t, (c, e))| vec![t.label(factors), fmt_num(*c), fmt_num(*e)])
            .collect(),
    };
    let at = |x: &[f64]| {
        factors
            .iter()
            .zip(x)
            .map(|(f, v)| format!("{} {} {}", f.name, fmt_num(*v), f.unit).trim_end().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let effects: Vec<String> = factors
        .iter()
        .zip(s.main_effects())
        .map(|(f, e)| format!("{} {} {unit}", f.name, fmt_num(e)))
        .collect();
    let summary = Section {
        title: "Decision".into(),
        text: vec![
            format!(
                "Objective: the {goal} of {name}. Optimum of the fitted quadratic surface inside the measured ranges: {} giving {} {unit} (R^2 {:.4}, adjusted {:.4}, RMSE {} {unit}).",
                at(x_opt),
                fmt_num(y_opt),
                s.r2,
                s.adj_r2,
                fmt_num(s.rmse)
            ),
            format!("Best measured run: {} ({}) with {} {unit}.", best_run + 1, at(&pts[best_run]), fmt_num(ys[best_run])),
            format!("Main effects (low to high, the others at their centres): {}.", effects.join("; ")),
        ],
        tables: vec![coef_table],
        charts: surface_charts(factors, name, s, pts, ys, x_opt, unit),
    };
    let mut inputs = vec![
        ("measured responses".to_string(), path.display().to_string()),
        ("runs".into(), pts.len().to_string()),
    ];
    inputs.extend(factor_inputs(factors));
    Report {
        title: format!("Design of experiments on measured {name}"),
        subtitle: "A quadratic response surface fitted to measured runs: optimum and effects".into(),
        inputs,
        sections: vec![
            summary,
            Section {
                title: "Runs".into(),
                tables: vec![runs],
                ..Section::default()
            },
        ],
    }
}

/// The report's input rows of the factors: "factor camber" -> "0 to 4 deg (levels 0, 2, 4)".
pub(super) fn factor_inputs(factors: &[Factor]) -> Vec<(String, String)> {
    factors
        .iter()
        .map(|f| {
            (
                format!("factor {}", f.name),
                format!(
                    "{} to {} {} (levels {})",
                    fmt_num(f.low),
                    fmt_num(f.high),
                    f.unit,
                    f.levels.iter().map(|v| fmt_num(*v)).collect::<Vec<_>>().join(", ")
                ),
            )
        })
        .collect()
}

impl Evaluated {
    /// The report of the design.
    pub fn report(&self) -> Report {
        doe_report(
            &self.study,
            &self.p,
            &self.pts,
            &self.res,
            &self.surfaces,
            &self.x_opt,
            self.y_opt,
            self.best_run,
        )
    }
}

impl Measured {
    /// The report of the measured design.
    pub fn report(&self) -> Report {
        measured_report(
            &self.path,
            &self.factors,
            &self.response,
            &self.pts,
            &self.ys,
            &self.surface,
            self.goal,
            (&self.x_opt, self.y_opt),
            self.best_run,
        )
    }
}
