//! The tyre reports (characteristics, comparison, ranking), from the runs' outcomes.

use super::rank::*;
use super::run::*;
use super::spec::*;
use super::text::*;
use kingpin_analysis::characteristics::{Characteristics, LoadSummary};
use kingpin_report::html::fmt_num;
use kingpin_report::Report;
use kingpin_report::{Chart, Series};
use kingpin_report::{Section, Table};

pub(super) const DEG: f64 = 180.0 / std::f64::consts::PI;

pub(super) fn load_label(fz: f64) -> String {
    format!("Fz {fz:.0} N")
}

/// The loads shown in the per-load charts: all of them for one tyre, three (lowest, nominal,
/// highest) when several tyres share the axes.
pub(super) fn shown_loads(c: &Characteristics, several: bool) -> Vec<usize> {
    let n = c.loads.len();
    if !several || n <= 3 {
        return (0..n).collect();
    }
    let mid = (0..n)
        .min_by(|a, b| {
            (c.loads[*a].load - c.spec.loads[n / 2])
                .abs()
                .total_cmp(&(c.loads[*b].load - c.spec.loads[n / 2]).abs())
        })
        .unwrap_or(n / 2);
    vec![0, mid, n - 1]
}

pub(super) fn series_name(c: &Characteristics, several: bool, load: f64) -> String {
    if several {
        format!("{} {}", short(&c.name), load_label(load))
    } else {
        load_label(load)
    }
}

/// A tyre's label in legends: its name without the "(MF 6.1)" part and without ".tir" (a study
/// names its tyres; a file's model is named by its file name, never its path, so a '/' in a
/// name is the name's: "tyre B (drive/brake)"), cut at 40 characters.
pub(super) fn short(name: &str) -> String {
    let n = name.split(" (MF").next().unwrap_or(name);
    let n = n.trim_end_matches(".tir");
    if n.chars().count() > 40 {
        let s: String = n.chars().take(39).collect();
        format!("{s}…")
    } else {
        n.to_string()
    }
}

/// A tyre's line style: the same colour for the same load position across tyres, a dash per
/// tyre (solid, dashed, then solid with markers, dashed with markers).
pub(super) fn styled(s: Series, tyre: usize, load_pos: usize) -> Series {
    let s = s.colour(load_pos);
    let s = if tyre % 2 == 1 { s.dashed() } else { s };
    if tyre >= 2 {
        s.with_markers()
    } else {
        s
    }
}

/// A chart of one lateral-sweep quantity against slip angle (deg) for every tyre and shown load.
pub(super) fn lateral_chart(
    tyres: &[Characteristics],
    title: &str,
    y_label: &str,
    f: impl Fn(&kingpin_analysis::characteristics::LateralCurve, usize) -> f64,
) -> Chart {
    lateral_chart_of(tyres, title, y_label, |_| false, f)
}

/// [`lateral_chart`] leaving out the tyres `skip` names (a family with no data behind it).
pub(super) fn lateral_chart_of(
    tyres: &[Characteristics],
    title: &str,
    y_label: &str,
    skip: impl Fn(&Characteristics) -> bool,
    f: impl Fn(&kingpin_analysis::characteristics::LateralCurve, usize) -> f64,
) -> Chart {
    let several = tyres.len() > 1;
    let mut ch = Chart::new(title, "slip angle alpha [deg]", y_label);
    for (t, c) in tyres.iter().enumerate() {
        if skip(c) {
            continue;
        }
        for (j, i) in shown_loads(c, several).into_iter().enumerate() {
            let curve = &c.lateral[i];
            let x = curve.alpha.iter().map(|a| a * DEG).collect();
            let y = (0..curve.alpha.len()).map(|k| f(curve, k)).collect();
            ch.series
                .push(styled(Series::line(series_name(c, several, curve.load), x, y), t, j));
        }
    }
    ch
}

/// A chart of per-load numbers against load for every tyre.
pub(super) fn load_chart(tyres: &[Characteristics], title: &str, y_label: &str, f: impl Fn(&LoadSummary) -> f64) -> Chart {
    load_chart_of(tyres, title, y_label, |_| false, f)
}

/// [`load_chart`] leaving out the tyres `skip` names.
pub(super) fn load_chart_of(
    tyres: &[Characteristics],
    title: &str,
    y_label: &str,
    skip: impl Fn(&Characteristics) -> bool,
    f: impl Fn(&LoadSummary) -> f64,
) -> Chart {
    let mut ch = Chart::new(title, "vertical load Fz [N]", y_label);
    for (t, c) in tyres.iter().enumerate() {
        if skip(c) {
            continue;
        }
        let s = Series::line(
            short(&c.name),
            c.loads.iter().map(|l| l.load).collect(),
            c.loads.iter().map(&f).collect(),
        )
        .with_markers();
        ch.series.push(if t % 2 == 1 { s.dashed() } else { s });
    }
    ch
}

/// The key-number table of one tyre (and, for the others, the difference to the first in %).
pub(super) fn key_table(tyres: &[Characteristics]) -> Vec<Table> {
    let header: Vec<String> = [
        "Fz [N]",
        "Fy peak [N]",
        "alpha at peak [deg]",
        "mu_y [-]",
        "C_alpha [N/deg]",
        "C_alpha/Fz [1/deg]",
        "camber stiffness [N/deg]",
        "Mz peak [N m]",
        "alpha at Mz peak [deg]",
        "trail at 0 [mm]",
        "energy to peak [N deg]",
        "Fx peak [N]",
        "mu_x [-]",
        "slip stiffness [N/%]",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let nums = |l: &LoadSummary| -> Vec<f64> {
        vec![
            l.load,
            l.fy_peak,
            l.alpha_fy_peak * DEG,
            l.mu_y,
            l.cornering_stiffness / DEG,
            l.cornering_coefficient / DEG,
            l.camber_stiffness / DEG,
            l.mz_peak,
            l.alpha_mz_peak * DEG,
            l.trail_zero * 1e3,
            l.energy_to_peak * DEG,
            l.fx_peak,
            l.mu_x,
            l.slip_stiffness / 100.0,
        ]
    };
    let mut out = Vec::new();
    for (t, c) in tyres.iter().enumerate() {
        let rows = c
            .loads
            .iter()
            .map(|l| {
                let v = nums(l);
                let base = tyres.first().and_then(|b| at_load(b, l.load)).map(nums);
                let defaulted = |k: usize| (k >= 11 && !c.longitudinal_measured()) || ((7..=9).contains(&k) && !c.aligning_measured());
                let base_defaulted = |k: usize| {
                    tyres
                        .first()
                        .is_some_and(|b| (k >= 11 && !b.longitudinal_measured()) || ((7..=9).contains(&k) && !b.aligning_measured()))
                };
                v.iter()
                    .enumerate()
                    .map(|(k, x)| match (&base, t, k) {
                        _ if defaulted(k) => format!("({}: default)", fmt_num(*x)),
                        (Some(b), t, k) if t > 0 && k > 0 && b[k] != 0.0 && !base_defaulted(k) => {
                            format!("{} ({:+.1} %)", fmt_num(*x), 100.0 * (x - b[k]) / b[k].abs())
                        }
                        _ => fmt_num(*x),
                    })
                    .collect()
            })
            .collect();
        out.push(Table {
            caption: if t == 0 {
                format!("{}: key numbers per load", c.name)
            } else {
                format!("{}: key numbers per load (difference to {})", c.name, tyres[0].name)
            },
            header: header.clone(),
            rows,
        });
    }
    out
}

pub(super) fn several_tyres(tyres: &[Characteristics]) -> bool {
    tyres.len() > 1
}

/// Fy against slip angle for a family of conditions (`family` picks the curves, `label` names
/// a curve's value) at each tyre's family load.
pub(super) fn family_chart(
    tyres: &[Characteristics],
    title: &str,
    family: impl Fn(&Characteristics) -> &Vec<kingpin_analysis::characteristics::FamilyCurve>,
    label: impl Fn(f64) -> String,
) -> Chart {
    let load = tyres.first().map_or(0.0, |c| c.family_load);
    let mut ch = Chart::new(format!("{title}, Fz {load:.0} N"), "slip angle alpha [deg]", "lateral force Fy [N]");
    for (t, c) in tyres.iter().enumerate() {
        let Some(alpha) = c.lateral.first().map(|l| &l.alpha) else {
            continue;
        };
        for (j, f) in family(c).iter().enumerate() {
            let name = if several_tyres(tyres) {
                format!("{} {}, Fz {:.0} N", short(&c.name), label(f.value), c.family_load)
            } else {
                label(f.value)
            };
            let x = alpha.iter().map(|a| a * DEG).collect();
            ch.series.push(styled(Series::line(name, x, f.fy.clone()), t, j));
        }
    }
    ch
}

/// "Left out: B (its longitudinal coefficients were not fitted: Magic Formula defaults)", for
/// the tyres `defaulted` names.
pub(super) fn defaults_note(tyres: &[Characteristics], defaulted: impl Fn(&Characteristics) -> bool, what: &str) -> Option<String> {
    let names: Vec<String> = tyres.iter().filter(|c| defaulted(c)).map(|c| short(&c.name)).collect();
    (!names.is_empty()).then(|| {
        format!(
            "Left out of the {what}: {} (not fitted to data: the Magic Formula's default coefficients, as its file's [KINGPIN_PROVENANCE] block records; the key-number table gives them in brackets, marked default).",
            names.join(", ")
        )
    })
}

/// The report sections for one or more tyres' characteristics.
pub fn sections(tyres: &[Characteristics]) -> Vec<Section> {
    let Some(first) = tyres.first() else {
        return Vec::new();
    };
    let sp = &first.spec;
    let cond = format!(
        "Conditions: inclination {:.2} deg, speed {:.1} km/h, pressure {}; pure slip (kappa = 0 for the lateral sweeps, alpha = 0 for the longitudinal ones). ISO-W: a positive slip angle gives a negative lateral force; peaks and stiffnesses are magnitudes on the positive-slip side.",
        sp.inclination * DEG,
        sp.speed * 3.6,
        if sp.pressure > 0.0 {
            format!("{:.1} kPa", sp.pressure / 1e3)
        } else {
            "each tyre's own".into()
        }
    );
    let mut lat = Section {
        title: "Lateral force".into(),
        text: vec![cond.clone()],
        ..Section::default()
    };
    lat.charts.push(lateral_chart(
        tyres,
        "Lateral force Fy against slip angle",
        "lateral force Fy [N]",
        |c, k| c.fy[k],
    ));
    lat.charts.push(lateral_chart(
        tyres,
        "Instantaneous cornering stiffness dFy/dalpha",
        "dFy/dalpha [N/deg]",
        |c, k| c.dfy_dalpha[k] / DEG,
    ));
    lat.charts.push(lateral_chart(
        tyres,
        "Instantaneous camber stiffness dFy/dgamma",
        "dFy/dgamma [N/deg]",
        |c, k| c.dfy_dgamma[k] / DEG,
    ));
    lat.charts
        .push(load_chart(tyres, "Peak lateral force against load", "peak |Fy| [N]", |l| l.fy_peak));
    lat.charts.push(load_chart(
        tyres,
        "Slip angle of the peak lateral force",
        "alpha at peak [deg]",
        |l| l.alpha_fy_peak * DEG,
    ));
    lat.charts.push(load_chart(
        tyres,
        "Lateral friction coefficient against load",
        "mu_y = Fy peak / Fz [-]",
        |l| l.mu_y,
    ));
    lat.charts.push(load_chart(
        tyres,
        "Cornering-stiffness coefficient against load",
        "C_alpha / Fz [1/deg]",
        |l| l.cornering_coefficient / DEG,
    ));
    lat.charts
        .push(load_chart(tyres, "Cornering stiffness against load", "C_alpha [N/deg]", |l| {
            l.cornering_stiffness / DEG
        }));
    lat.charts.push(lateral_chart(
        tyres,
        "Normalised lateral force Fy/Fz against slip angle",
        "Fy / Fz [-]",
        |c, k| c.fy[k] / c.load,
    ));
    lat.charts.push(family_chart(
        tyres,
        "Lateral force against slip angle at several inclinations",
        |c| &c.camber_family,
        |g| format!("inclination {} deg", fmt_num(g * DEG)),
    ));
    if tyres.iter().any(|c| !c.pressure_family.is_empty()) {
        lat.charts.push(family_chart(
            tyres,
            "Lateral force against slip angle at several pressures",
            |c| &c.pressure_family,
            |p| format!("{} kPa", fmt_num(p / 1e3)),
        ));
        let mut mu = Chart::new(
            "Lateral friction coefficient against load at each pressure",
            "vertical load Fz [N]",
            "mu_y = Fy peak / Fz [-]",
        );
        for (t, c) in tyres.iter().enumerate() {
            for (j, (p, m)) in c.mu_by_pressure.iter().enumerate() {
                let name = if several_tyres(tyres) {
                    format!("{} {} kPa", short(&c.name), fmt_num(p / 1e3))
                } else {
                    format!("{} kPa", fmt_num(p / 1e3))
                };
                mu.series
                    .push(styled(Series::line(name, c.spec.loads.clone(), m.clone()), t, j).with_markers());
            }
        }
        lat.charts.push(mu);
    }

    let mut mz = Section {
        title: "Aligning moment and trail".into(),
        text: vec!["Pneumatic trail: the model's own where it gives one (the Magic Formula's t in Mz = -t Fy + Mzr; the residual moment Mzr is drawn on its own), else t = -Mz / Fy, and near zero slip, where both vanish and the ratio is 0/0, the limit from the slopes, -(dMz/dalpha) / (dFy/dalpha). The table's trail at zero slip is the curve's value there.".into()],
        ..Section::default()
    };
    let no_mz = |c: &Characteristics| !c.aligning_measured();
    mz.charts.push(lateral_chart_of(
        tyres,
        "Aligning moment Mz against slip angle",
        "aligning moment Mz [N m]",
        no_mz,
        |c, k| c.mz[k],
    ));
    mz.charts.push(lateral_chart_of(
        tyres,
        "Pneumatic trail against slip angle",
        "pneumatic trail t [mm]",
        no_mz,
        |c, k| c.trail[k] * 1e3,
    ));
    if tyres.iter().any(|c| c.lateral.iter().any(|l| l.mzr.iter().any(|v| *v != 0.0))) {
        mz.charts
            .push(lateral_chart(tyres, "Residual aligning moment", "Mzr [N m]", |c, k| c.mzr[k]));
    }
    mz.charts.push(load_chart_of(
        tyres,
        "Peak aligning moment against load",
        "Mz peak [N m]",
        no_mz,
        |l| l.mz_peak,
    ));
    // Gough plot: Mz against Fy, one curve per load
    let mut gough = Chart::new(
        "Gough plot: aligning moment against lateral force",
        "lateral force Fy [N]",
        "aligning moment Mz [N m]",
    );
    for (t, c) in tyres.iter().enumerate().filter(|(_, c)| !no_mz(c)) {
        for (j, i) in shown_loads(c, several_tyres(tyres)).into_iter().enumerate() {
            let l = &c.lateral[i];
            let s = Series::line(series_name(c, several_tyres(tyres), l.load), l.fy.clone(), l.mz.clone());
            gough.series.push(styled(s, t, j));
        }
    }
    mz.charts.push(gough);
    // Swamy et al. (2020) Fig. 8: the steering moment Mz - t_c Fy for 10 and 20 mm of trail
    let mut steer = Chart::new(
        "Steering moment Mz - t_c Fy at the middle load, mechanical trail 10 and 20 mm",
        "slip angle alpha [deg]",
        "steering moment [N m]",
    );
    for (t, c) in tyres.iter().enumerate().filter(|(_, c)| !no_mz(c)) {
        let Some(l) = c.lateral.get(c.lateral.len() / 2) else { continue };
        for (j, tc) in [0.010, 0.020].iter().enumerate() {
            let name = if several_tyres(tyres) {
                format!("{} t_c {} mm, Fz {:.0} N", short(&c.name), tc * 1e3, l.load)
            } else {
                format!("t_c {} mm, Fz {:.0} N", tc * 1e3, l.load)
            };
            let y = l.mz.iter().zip(&l.fy).map(|(m, f)| m - tc * f).collect();
            let x = l.alpha.iter().map(|a| a * DEG).collect();
            steer.series.push(styled(Series::line(name, x, y), t, j));
        }
    }
    mz.text.push("The steering moment is the aligning moment plus the mechanical (caster) trail times the lateral force, Mz - t_c Fy in ISO-W (Swamy et al. 2020, section 2.6 and Fig. 8): its peak should come just before the lateral force's.".into());
    mz.charts.push(steer);

    let mut lon = Section {
        title: "Longitudinal force and friction ellipse".into(),
        ..Section::default()
    };
    lon.text.extend(defaults_note(
        tyres,
        |c| !c.longitudinal_measured(),
        "longitudinal force, mu_x, slip stiffness and the friction ellipse",
    ));
    mz.text
        .extend(defaults_note(tyres, |c| !c.aligning_measured(), "aligning moment and trail"));
    let several = tyres.len() > 1;
    let mut fx = Chart::new(
        "Longitudinal force Fx against slip ratio",
        "slip ratio kappa [%]",
        "longitudinal force Fx [N]",
    );
    for (t, c) in tyres.iter().enumerate().filter(|(_, c)| c.longitudinal_measured()) {
        for (j, i) in shown_loads(c, several).into_iter().enumerate() {
            let l = &c.longitudinal[i];
            let s = Series::line(
                series_name(c, several, l.load),
                l.kappa.iter().map(|k| k * 100.0).collect(),
                l.fx.clone(),
            );
            fx.series.push(styled(s, t, j));
        }
    }
    lon.charts.push(fx);
    lon.charts.push(load_chart_of(
        tyres,
        "Longitudinal friction coefficient against load",
        "mu_x = Fx peak / Fz [-]",
        |c| !c.longitudinal_measured(),
        |l| l.mu_x,
    ));
    // friction ellipse at the middle load of each tyre
    let mut el = Chart::new(
        "Friction ellipse (combined slip) at the middle load",
        "longitudinal force Fx [N]",
        "lateral force Fy [N]",
    );
    for (t, c) in tyres.iter().enumerate().filter(|(_, c)| c.longitudinal_measured()) {
        let mid = c.spec.loads.get(c.spec.loads.len() / 2).copied().unwrap_or(0.0);
        for e in c.ellipse.iter().filter(|e| (e.load - mid).abs() < 1e-9 * mid.max(1.0)) {
            let name = if several {
                format!("{} alpha {:.0} deg", short(&c.name), e.alpha * DEG)
            } else {
                format!("alpha {:.0} deg", e.alpha * DEG)
            };
            let s = Series::line(name, e.fx.clone(), e.fy.clone());
            el.series.push(if t % 2 == 1 { s.dashed() } else { s });
        }
    }
    lon.charts.push(el);
    let mut keys = Section {
        title: "Key numbers".into(),
        text: vec![
            cond,
            "Energy to peak: Swamy et al.'s (2020) measure, the area under |Fy| from zero slip to the peak (less is better). Cornering and camber stiffness at zero slip angle; camber stiffness signed in ISO-W.".into(),
        ],
        tables: key_table(tyres),
        ..Section::default()
    };
    keys.tables.push(Table {
        caption: "Load sensitivity: least-squares line of mu_y against Fz".into(),
        header: vec!["tyre".into(), "slope [1/kN]".into(), "mu_y at Fz = 0 [-]".into(), "R^2 [-]".into()],
        rows: tyres
            .iter()
            .map(|c| {
                vec![
                    c.name.clone(),
                    fmt_num(c.load_sensitivity_y.slope * 1e3),
                    fmt_num(c.load_sensitivity_y.intercept),
                    fmt_num(c.load_sensitivity_y.r2),
                ]
            })
            .collect(),
    });
    vec![keys, lat, mz, lon]
}

/// The ranking as a report section.
pub fn ranking_section(ranked: &[Ranked], load: f64, weights: &[(Criterion, f64)]) -> Section {
    let mut header = vec!["rank".to_string(), "tyre".into(), "score [0-1]".into()];
    header.extend(weights.iter().map(|(c, w)| format!("{} (weight {})", c.key(), fmt_num(*w))));
    let mut values_header = vec!["tyre".to_string()];
    values_header.extend(Criterion::ALL.iter().map(|c| format!("{} [{}]", c.key(), c.unit())));
    let mut text = vec![
        format!(
            "At Fz = {load:.0} N. Each criterion is scaled relative to the best tyre, 1 - |value - best| / largest |value| (so a tyre 1 % below the best scores 0.99 on it); the score is the weighted mean and the table gives each criterion's contribution to it. Higher is better for every criterion (a negative weight prefers the low end). Scores within {TIE} are a tie."
        ),
        "Criteria: grip = mu_y; stiffness = C_alpha; load-sensitivity = slope of mu_y against Fz; camber = |dFy/dgamma| at zero slip; progressive = C_alpha alpha_peak / Fy_peak.".into(),
    ];
    text.extend(tie_note(ranked));
    Section {
        title: "Ranking".into(),
        text,
        tables: vec![
            Table {
                caption: "Tyres ranked: score and each criterion's contribution".into(),
                header,
                rows: ranked
                    .iter()
                    .enumerate()
                    .map(|(i, r)| {
                        let place = if r.tied_with_above {
                            format!("{} (tie)", i + 1)
                        } else {
                            (i + 1).to_string()
                        };
                        let mut row = if r.not_a_number.is_empty() {
                            vec![place, r.name.clone(), format!("{:.4}", r.score)]
                        } else {
                            vec!["-".into(), r.name.clone(), format!("not ranked: {} not a number", r.missing())]
                        };
                        row.extend(weights.iter().map(|(k, _)| {
                            r.contributions
                                .iter()
                                .find(|(c, _, _)| c == k)
                                .map_or(String::new(), |(_, _, p)| format!("{p:.4}"))
                        }));
                        row
                    })
                    .collect(),
            },
            Table {
                caption: "Criterion values at the reference load".into(),
                header: values_header,
                rows: ranked
                    .iter()
                    .map(|r| {
                        let mut row = vec![r.name.clone()];
                        row.extend(r.values.iter().map(|(c, v)| fmt_num(c.display(*v))));
                        row
                    })
                    .collect(),
            },
        ],
        charts: Vec::new(),
    }
}

impl Analysis {
    /// The HTML report.
    pub fn report(&self) -> Report {
        let chars = &self.tyres;
        Report {
            title: if chars.len() == 1 {
                format!("Tyre characteristics: {}", chars[0].name)
            } else {
                format!("Tyre characteristics: {} tyres", chars.len())
            },
            subtitle: "Swamy et al.'s (2020) reading of a tyre: grip, stiffness, load and camber sensitivity, aligning moment, trail"
                .into(),
            inputs: inputs(&self.files, &self.spec),
            sections: warnings_section(&self.warnings).into_iter().chain(sections(chars)).collect(),
        }
    }
}

impl Comparison {
    /// The HTML report.
    pub fn report(&self) -> Report {
        let chars = &self.analysis.tyres;
        let mut secs: Vec<_> = warnings_section(&self.analysis.warnings).into_iter().collect();
        secs.push(ranking_section(&self.ranked, self.load, &self.weights));
        secs.extend(sections(chars));
        Report {
            title: format!(
                "Tyre comparison: {}",
                chars.iter().map(|c| c.name.clone()).collect::<Vec<_>>().join(" vs ")
            ),
            subtitle: "The same characteristics on the same axes; differences to the first tyre; ranking by weighted criteria".into(),
            inputs: inputs(&self.analysis.files, &self.analysis.spec),
            sections: secs,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kingpin_analysis::characteristics::{characteristics, Spec};

    pub(super) fn tyre(file: &str) -> Characteristics {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        let m = kingpin_mf::MagicFormula::from_file(root.join(file)).expect("tir");
        characteristics(&m, &Spec::for_model(&m)).expect("characteristics")
    }

    /// A legend label is the name, not a path: a study's "tyre B (drive/brake)" was cut to
    /// "brake)".
    #[test]
    pub(super) fn legend_labels_are_names_not_paths() {
        assert_eq!(short("tyre B (drive/brake)"), "tyre B (drive/brake)");
        assert_eq!(short("truth_fsae_10in.tir (MF 6.1)"), "truth_fsae_10in");
        assert_eq!(short(&"x".repeat(50)).chars().count(), 40);
    }

    #[test]
    pub(super) fn a_tyre_with_a_criterion_that_is_not_a_number_is_not_ranked_and_comes_last() {
        let a = tyre("tests/fixtures/ttc/truth_fsae_10in.tir");
        let b = tyre("examples/fsae/tyre_b_lower_grip.tir");
        let load = a.loads[a.loads.len() / 2].load;
        let weights = [(Criterion::Grip, 1.0), (Criterion::CorneringStiffness, 0.5)];
        let both = rank(&[a.clone(), b.clone()], load, &weights);
        assert!(both.iter().all(|r| r.score.is_finite() && r.not_a_number.is_empty()));
        // the better tyre made NaN in grip: it is not scored as the worst, it is not ranked
        let mut broken = if both[0].index == 0 { a.clone() } else { b.clone() };
        for l in &mut broken.loads {
            l.mu_y = f64::NAN;
        }
        let pair = if both[0].index == 0 { [broken, b] } else { [a, broken] };
        let r = rank(&pair, load, &weights);
        assert_eq!(r[0].index, both[1].index, "the other tyre is first");
        assert!(r[0].score.is_finite());
        assert_eq!(r[1].index, both[0].index);
        assert!(r[1].score.is_nan());
        assert_eq!(r[1].not_a_number, vec![Criterion::Grip]);
        assert_eq!(r[1].missing(), "grip");
        // a NaN in a criterion of zero weight does not matter
        let r = rank(&pair, load, &[(Criterion::CorneringStiffness, 1.0), (Criterion::Grip, 0.0)]);
        assert!(r.iter().all(|r| r.score.is_finite()), "{r:?}");
    }

    /// Small differences stay small: a tyre 1 % below the other in grip (all else equal)
    /// scores 0.99 on it, not 0 (min-max scaling of two tyres gave 0 and 1); the contributions
    /// add up to the score; equal tyres tie and are said to.
    #[test]
    pub(super) fn ranking_keeps_small_differences_small_and_states_ties() {
        let a = tyre("tests/fixtures/ttc/truth_fsae_10in.tir");
        let mut b = a.clone();
        b.name = "B".into();
        for l in &mut b.loads {
            l.mu_y *= 0.99;
        }
        let load = a.loads[a.loads.len() / 2].load;
        let w = [(Criterion::Grip, 1.0), (Criterion::CorneringStiffness, 1.0)];
        let r = rank(&[b.clone(), a.clone()], load, &w);
        assert_eq!(r[0].index, 1, "the better tyre first whatever the input order");
        assert!((r[0].score - 1.0).abs() < 1e-12, "{}", r[0].score);
        assert!((r[1].score - (0.99 + 1.0) / 2.0).abs() < 1e-12, "{}", r[1].score);
        for x in &r {
            let sum: f64 = x.contributions.iter().map(|c| c.2).sum();
            assert!((sum - x.score).abs() < 1e-15);
            assert_eq!(x.contributions.len(), 2);
        }
        assert!(!r[1].tied_with_above && tie_note(&r).is_none(), "0.995 against 1 is no tie");
        // the same tyre twice: a tie, said so, the input order kept
        let mut a2 = a.clone();
        a2.name = "A2".into();
        let t = rank(&[a.clone(), a2], load, &w);
        assert!(t[1].tied_with_above && t[0].index == 0);
        let note = tie_note(&t).expect("tie");
        assert!(note.contains("a tie at the top") && note.contains("A2"), "{note}");
    }
}
