//! The runs: a design evaluated on a tyre model, or measured responses read, to a fitted surface.

use super::spec::*;
use crate::error::{bail, Context, Error, Result};
use kingpin_analysis::characteristics::{responses, Responses, Setup};
use kingpin_analysis::doe::Goal;
use kingpin_analysis::doe::{self, Design, Factor, Surface};
use kingpin_report::html::fmt_num;
use kingpin_tire::{OperatingPoint, TireModel};
use std::path::{Path, PathBuf};
use std::sync::Arc;

pub(crate) struct Prepared {
    pub(crate) model: Arc<dyn TireModel>,
    pub(crate) study: Study,
    pub(crate) factors: Vec<Factor>,
    pub(crate) design: Design,
    pub(crate) goal: Goal,
    pub(crate) objective: String,
}

pub(super) fn prepare(
    path: &Path,
    tyre_override: Option<Arc<dyn TireModel>>,
    checks: crate::tyre::Checks,
) -> Result<(Prepared, Vec<String>)> {
    let study: Study = crate::files::read_toml(path)?;
    let base = path.parent().unwrap_or(Path::new("."));
    let tyre = crate::tyre::relative_to(base, &study.tyre);
    let (model, warnings): (Arc<dyn TireModel>, Vec<String>) = match tyre_override {
        Some(m) => (m, Vec::new()),
        None => {
            let (m, w) = crate::tyre::load_model(&tyre, checks)?;
            (Arc::from(m), w)
        }
    };
    if !(study.load_n.is_finite() && study.load_n > 0.0) {
        bail!("{}: load_n must be a positive load in N, got {}", path.display(), study.load_n);
    }
    if let Some(v) = study.speed_kph {
        if !(v.is_finite() && v >= 1.0) {
            bail!("{}: speed_kph must be a speed of at least 1 km/h, got {v}", path.display());
        }
    }
    if study.factor.is_empty() {
        bail!("{}: no [[factor]]: name one of {}", path.display(), FACTORS.map(|f| f.0).join(", "));
    }
    let mut factors = Vec::new();
    for f in &study.factor {
        let Some((name, unit)) = FACTORS.iter().find(|(n, _)| *n == f.name) else {
            bail!(
                "{}: unknown factor '{}' (known: {})",
                path.display(),
                f.name,
                FACTORS.map(|f| f.0).join(", ")
            );
        };
        if factors.iter().any(|x: &Factor| x.name == *name) {
            bail!("{}: factor '{name}' given twice", path.display());
        }
        if f.name == "caster" && study.factor.iter().any(|g| g.name == "caster_trail") {
            bail!("{}: give caster or caster_trail, not both", path.display());
        }
        let (lo, hi) = match (f.range, f.levels.is_empty()) {
            (Some([a, b]), _) => (a, b),
            (None, false) => (
                f.levels.iter().copied().fold(f64::INFINITY, f64::min),
                f.levels.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            ),
            (None, true) => bail!("{}: factor '{name}' needs levels = [...] or range = [low, high]", path.display()),
        };
        factors.push(Factor::new(name, unit, lo, hi, f.levels.clone()).map_err(|e| Error::invalid(format!("{}: {e}", path.display())))?);
    }
    let d = &study.design;
    let design = match d.kind.as_str() {
        "full-factorial" => Design::FullFactorial,
        "latin-hypercube" => Design::LatinHypercube {
            points: d.points.unwrap_or(10 * factors.len()),
            seed: d.seed.unwrap_or(1),
        },
        "central-composite" => Design::CentralComposite {
            alpha: d.alpha.unwrap_or(1.0),
            centre: d.centre.unwrap_or(3),
        },
        k => bail!(
            "{}: design kind '{k}' is not one of full-factorial, latin-hypercube, central-composite",
            path.display()
        ),
    };
    let (objective, goal) = match &study.objective {
        None => ("peak_fy".to_string(), Goal::Max),
        Some(o) => {
            if !RESPONSES.iter().any(|(n, _)| *n == o.response) {
                bail!(
                    "{}: unknown response '{}' (known: {})",
                    path.display(),
                    o.response,
                    RESPONSES.map(|r| r.0).join(", ")
                );
            }
            let goal = match (o.goal.as_str(), o.target) {
                ("max", _) => Goal::Max,
                ("min", _) => Goal::Min,
                ("target", Some(t)) if t.is_finite() => Goal::Target(t),
                ("target", _) => bail!("{}: goal = \"target\" needs target = <value>", path.display()),
                (g, _) => bail!("{}: goal '{g}' is not max, min or target", path.display()),
            };
            (o.response.clone(), goal)
        }
    };
    let mut warnings = warnings;
    warnings.extend(within_model(path, model.as_ref(), &factors, &study)?);
    Ok((
        Prepared {
            model,
            study,
            factors,
            design,
            goal,
            objective,
        },
        warnings,
    ))
}

/// The factor ranges and fixed values against what the tyre was made for (its file's
/// CAMMIN..CAMMAX, PRESMIN..PRESMAX and FZMIN..FZMAX for the load; without stated ranges, what any tyre takes: camber
/// within 15 deg, pressure 20 to 2000 kPa). Beyond the range by more than its width (at least
/// 2 deg or 20 kPa) is an error: an "optimum" at 90 deg of camber or 5000 kPa is no set-up.
/// Outside it by less is a warning: the surface is extrapolated there.
pub(super) fn within_model(path: &Path, model: &dyn TireModel, factors: &[Factor], study: &Study) -> Result<Vec<String>> {
    let v = model.validity();
    let camber = v.map_or((-15.0, 15.0), |v| (v.inclination.0 * DEG, v.inclination.1 * DEG));
    let pressure = v.and_then(|v| v.pressure).map_or((20.0, 2000.0), |p| (p.0 / 1e3, p.1 / 1e3));
    let whose = if v.is_some() { "the tyre's file" } else { "a tyre" };
    let mut warnings = Vec::new();
    let mut check = |what: &str, lo: f64, hi: f64, range: (f64, f64), unit: &str, floor: f64| -> Result<()> {
        let tol = 1e-9 * (range.1 - range.0).abs().max(1.0);
        let width = (range.1 - range.0).abs().max(floor);
        let values = if lo == hi {
            fmt_num(lo)
        } else {
            format!("{} to {}", fmt_num(lo), fmt_num(hi))
        };
        let text = format!(
            "{}: {what} {values} {unit} leaves the range of {whose} ({} to {} {unit})",
            path.display(),
            fmt_num(range.0),
            fmt_num(range.1)
        );
        if lo < range.0 - width || hi > range.1 + width {
            bail!("{text} by more than its width: no set-up can be read off there");
        }
        if lo < range.0 - tol || hi > range.1 + tol {
            warnings.push(format!("{text}: the surface is extrapolated there"));
        }
        Ok(())
    };
    for f in factors {
        match f.name.as_str() {
            "camber" => check("factor camber", f.low, f.high, camber, "deg", 2.0)?,
            "pressure" => check("factor pressure", f.low, f.high, pressure, "kPa", 20.0)?,
            _ => {}
        }
    }
    if let Some(v) = v {
        check("load_n", study.load_n, study.load_n, v.load, "N", 0.0)?;
    }
    if !factors.iter().any(|f| f.name == "camber") {
        check("camber_deg", study.camber_deg, study.camber_deg, camber, "deg", 2.0)?;
    }
    if let (Some(p), false) = (study.pressure_kpa, factors.iter().any(|f| f.name == "pressure")) {
        check("pressure_kpa", p, p, pressure, "kPa", 20.0)?;
    }
    Ok(warnings)
}

/// The set-up of a design point (factor values in natural units) on the study's fixed values.
pub(super) fn setup(p: &Prepared, v: &[f64]) -> Setup {
    let s = &p.study;
    let mut camber = s.camber_deg;
    let mut pressure = s.pressure_kpa.map_or(0.0, |k| k * 1e3);
    let mut trail = s.caster_trail_mm * 1e-3;
    let mut caster = None;
    for (f, x) in p.factors.iter().zip(v) {
        match f.name.as_str() {
            "camber" => camber = *x,
            "pressure" => pressure = x * 1e3,
            "caster" => caster = Some(*x),
            _ => trail = x * 1e-3,
        }
    }
    let speed = s.speed_kph.map_or_else(|| p.model.nominal_speed().unwrap_or(16.7), |v| v / 3.6);
    if let Some(c) = caster {
        // mechanical trail at the ground of an axis through the wheel centre: R_l tan(caster)
        let rl = TireModel::evaluate(
            p.model.as_ref(),
            &OperatingPoint {
                fz: s.load_n,
                kappa: 0.0,
                alpha: 0.0,
                gamma: camber / DEG,
                phit: 0.0,
                vx: speed,
                p: pressure,
            },
        )
        .map(|o| o.rl)
        .ok()
        .filter(|r| *r > 0.0)
        .unwrap_or(p.model.unloaded_radius());
        trail = rl * (c / DEG).tan();
    }
    Setup {
        load: s.load_n,
        inclination: camber / DEG,
        pressure,
        speed,
        caster_trail: trail,
    }
}

/// The index of the best of `ys` for `goal` (the first of equals; 0 for none).
pub(super) fn best_of(ys: &[f64], goal: Goal) -> usize {
    (0..ys.len())
        .reduce(|b, i| {
            let better = match goal {
                Goal::Max => ys[i] > ys[b],
                Goal::Min => ys[i] < ys[b],
                Goal::Target(t) => (ys[i] - t).abs() < (ys[b] - t).abs(),
            };
            if better {
                i
            } else {
                b
            }
        })
        .unwrap_or(0)
}

/// A design evaluated: the responses at every run, a surface per response, the objective's
/// optimum and best run.
pub struct Evaluated {
    /// The tyre file's warnings.
    pub warnings: Vec<String>,
    pub(super) study: PathBuf,
    pub(super) p: Prepared,
    pub(super) pts: Vec<Vec<f64>>,
    pub(super) res: Vec<Responses>,
    pub(super) surfaces: Vec<(&'static str, Surface)>,
    pub(super) x_opt: Vec<f64>,
    pub(super) y_opt: f64,
    pub(super) best_run: usize,
}

impl Evaluated {
    /// The objective, the optimum of its surface ("name value unit" per factor) and its value.
    pub fn decision(&self) -> (String, String, f64, f64) {
        let at: Vec<String> = self
            .p
            .factors
            .iter()
            .zip(&self.x_opt)
            .map(|(f, v)| format!("{} {} {}", f.name, fmt_num(*v), f.unit))
            .collect();
        let r2 = self
            .surfaces
            .iter()
            .find(|(n, _)| *n == self.p.objective)
            .map_or(f64::NAN, |s| s.1.r2);
        (self.p.objective.clone(), at.join(", "), self.y_opt, r2)
    }
}

/// Evaluate a DOE study file, on `tyre_override` (a model in memory) instead of the file's tyre
/// when given;
/// `tick(done, total)` is called once per design point evaluated (from any thread).
pub fn evaluate(
    study: &Path,
    tyre_override: Option<Arc<dyn TireModel>>,
    checks: crate::tyre::Checks,
    tick: &(dyn Fn(usize, usize) + Sync),
) -> Result<Evaluated> {
    let (p, warnings) = prepare(study, tyre_override, checks)?;
    let pts = doe::points(&p.factors, &p.design).map_err(|e| Error::invalid(format!("{}: {e}", study.display())))?;
    let done = std::sync::atomic::AtomicUsize::new(0);
    let alpha_max = p.study.alpha_max_deg / DEG;
    if !(alpha_max > 0.0 && alpha_max < 1.4) {
        bail!("{}: alpha_max_deg must be in (0, 80)", study.display());
    }
    let res = doe::run(&pts, |v| responses(p.model.as_ref(), &setup(&p, v), alpha_max, 121), &|| {
        tick(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1, pts.len())
    })
    .with_context(|| format!("{}: evaluating the design", study.display()))?;
    let mut surfaces = Vec::new();
    for (name, _) in RESPONSES {
        let y: Vec<f64> = res.iter().map(|r| response(r, name)).collect();
        surfaces.push((
            name,
            Surface::fit(&p.factors, &pts, &y).map_err(|e| Error::invalid(format!("{}: {e}", study.display())))?,
        ));
    }
    let obj = surfaces
        .iter()
        .find(|(n, _)| *n == p.objective)
        .map(|(_, s)| s)
        .context("objective surface")?;
    let (x_opt, y_opt) = obj.optimum(p.goal);
    let ys: Vec<f64> = res.iter().map(|r| response(r, &p.objective)).collect();
    let best_run = best_of(&ys, p.goal);
    Ok(Evaluated {
        warnings,
        study: study.to_path_buf(),
        p,
        pts,
        res,
        surfaces,
        x_opt,
        y_opt,
        best_run,
    })
}

/// A design of experiments on measured responses (`kingpin doe RESPONSES.csv`): the factor
/// levels and results a team measured, fitted with the same quadratic response surface, its
/// optimum and effects, as a study on a tyre model (Swamy et al. 2020, section 2.5, Table 2 is
/// the example shipped: examples/doe/swamy2020_table2.csv).
///
/// The CSV: a header row of `name [unit]` cells (the unit optional), then one row per run.
/// The response is the last column unless named; every other column is a factor. The surface
/// is fitted in the file's own units (they are labels here, not converted). A row with an
/// empty response is left out and counted; any other empty or non-numeric cell is an error
/// naming its row and column.
pub struct Measured {
    /// Rows left out and other notes, for the user.
    pub warnings: Vec<String>,
    pub(super) path: PathBuf,
    pub(super) factors: Vec<Factor>,
    pub(super) response: (String, String),
    pub(super) pts: Vec<Vec<f64>>,
    pub(super) ys: Vec<f64>,
    pub(super) surface: Surface,
    pub(super) goal: Goal,
    pub(super) x_opt: Vec<f64>,
    pub(super) y_opt: f64,
    pub(super) best_run: usize,
}

/// A header cell's name and unit: `peak Fy [N]` -> ("peak Fy", "N").
pub(super) fn name_unit(cell: &str) -> (String, String) {
    let c = cell.trim().trim_matches('"').trim();
    match (c.rfind('['), c.ends_with(']')) {
        (Some(i), true) => (c[..i].trim().to_string(), c[i + 1..c.len() - 1].trim().to_string()),
        _ => (c.to_string(), String::new()),
    }
}

/// Read and fit a CSV of measured responses ([`Measured`]); `response` names the response
/// column (default: the last), `goal` what the optimum seeks.
pub fn measured(path: &Path, response: Option<&str>, goal: Goal) -> Result<Measured> {
    let text = crate::files::read_text(path)?;
    measured_text(&text, path, response, goal)
}

/// [`measured`] on the file's text; `path` names it in messages.
pub fn measured_text(text: &str, path: &Path, response: Option<&str>, goal: Goal) -> Result<Measured> {
    let src = path.display();
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let Some((_, head)) = lines.next() else {
        bail!("{src}: no header row: give `factor [unit], ..., response [unit]` and one row per run");
    };
    let cols: Vec<(String, String)> = head.split(',').map(name_unit).collect();
    if cols.len() < 2 {
        bail!(
            "{src}: the header names {} column; a DOE needs at least one factor and a response",
            cols.len()
        );
    }
    for (i, (n, _)) in cols.iter().enumerate() {
        if n.is_empty() {
            bail!("{src}: line 1, column {}: an empty column name", i + 1);
        }
        if cols[..i].iter().any(|(m, _)| m == n) {
            bail!("{src}: line 1: column '{n}' named twice");
        }
    }
    let r = match response {
        None => cols.len() - 1,
        Some(want) => cols.iter().position(|(n, _)| n == want).ok_or_else(|| {
            Error::invalid(format!(
                "{src}: no column '{want}' for --response (columns: {})",
                cols.iter().map(|c| c.0.as_str()).collect::<Vec<_>>().join(", ")
            ))
        })?,
    };
    let rows: Vec<(usize, Vec<&str>)> = lines
        .map(|(ln, line)| (ln, line.split(',').map(|c| c.trim().trim_matches('"').trim()).collect()))
        .collect();
    // a factor given as coded levels, as papers tabulate a design (Swamy et al.'s Table 2:
    // -, 0, +): -1, 0, +1, the surface then in coded units
    let coded_cell = |c: &str| matches!(c, "-" | "0" | "+" | "\u{2212}");
    let coded: Vec<bool> = (0..cols.len())
        .map(|j| {
            j != r
                && rows
                    .iter()
                    .any(|(_, cells)| cells.get(j).is_some_and(|c| *c == "-" || *c == "+" || *c == "\u{2212}"))
                && rows.iter().all(|(_, cells)| cells.get(j).is_none_or(|c| coded_cell(c)))
        })
        .collect();
    let mut pts = Vec::new();
    let mut ys = Vec::new();
    let mut left_out = Vec::new();
    for (ln, cells) in &rows {
        let ln = *ln;
        if cells.len() != cols.len() {
            bail!("{src}: line {}: {} cells where the header has {}", ln + 1, cells.len(), cols.len());
        }
        if cells[r].is_empty() {
            left_out.push(ln + 1);
            continue;
        }
        let mut x = Vec::with_capacity(cols.len() - 1);
        for (j, c) in cells.iter().enumerate() {
            let v: f64 = if coded[j] {
                match *c {
                    "-" | "\u{2212}" => -1.0,
                    "+" => 1.0,
                    _ => 0.0,
                }
            } else {
                c.parse().ok().filter(|v: &f64| v.is_finite()).ok_or_else(|| {
                    Error::invalid(format!(
                        "{src}: line {}, column '{}': '{c}' is not a finite number",
                        ln + 1,
                        cols[j].0
                    ))
                })?
            };
            if j == r {
                ys.push(v);
            } else {
                x.push(v);
            }
        }
        pts.push(x);
    }
    let mut warnings = Vec::new();
    if !left_out.is_empty() {
        warnings.push(format!(
            "{src}: {} row(s) without a response left out (lines {})",
            left_out.len(),
            left_out.iter().map(|l| l.to_string()).collect::<Vec<_>>().join(", ")
        ));
    }
    let mut cols = cols;
    for (j, c) in coded.iter().enumerate() {
        if *c {
            warnings.push(format!(
                "{src}: factor '{}' is given as coded levels (-, 0, +): read as -1, 0, +1, so its optimum is in coded units; give the levels' values to read it in natural units",
                cols[j].0
            ));
            if cols[j].1.is_empty() {
                cols[j].1 = "coded".into();
            }
        }
    }
    let fcols: Vec<&(String, String)> = cols.iter().enumerate().filter(|(j, _)| *j != r).map(|(_, c)| c).collect();
    let mut factors = Vec::new();
    for (j, (name, unit)) in fcols.iter().enumerate() {
        let mut levels: Vec<f64> = pts.iter().map(|x| x[j]).collect();
        levels.sort_by(f64::total_cmp);
        levels.dedup();
        let (lo, hi) = (levels.first().copied().unwrap_or(0.0), levels.last().copied().unwrap_or(0.0));
        if levels.len() < 2 {
            bail!(
                "{src}: factor '{name}' takes {} value(s) over the runs; a factor must vary",
                levels.len()
            );
        }
        factors.push(Factor::new(name, unit, lo, hi, levels).map_err(|e| Error::invalid(format!("{src}: {e}")))?);
    }
    let surface = Surface::fit(&factors, &pts, &ys).map_err(|e| Error::invalid(format!("{src}: {e}")))?;
    if surface.se.iter().all(|s| s.is_nan()) {
        warnings.push(format!(
            "{src}: {} runs for {} terms: the surface passes through every run, with no standard errors",
            pts.len(),
            surface.terms.len()
        ));
    }
    let (x_opt, y_opt) = surface.optimum(goal);
    let best_run = best_of(&ys, goal);
    Ok(Measured {
        warnings,
        path: path.to_path_buf(),
        factors,
        response: cols[r].clone(),
        pts,
        ys,
        surface,
        goal,
        x_opt,
        y_opt,
        best_run,
    })
}

impl Measured {
    /// The optimum of the surface, factor by factor, and the value there.
    pub fn optimum(&self) -> (&[f64], f64) {
        (&self.x_opt, self.y_opt)
    }

    /// The fitted surface.
    pub fn surface(&self) -> &Surface {
        &self.surface
    }

    /// The run with the best measured response (0-based) and its value.
    pub fn best_run(&self) -> (usize, f64) {
        (self.best_run, self.ys[self.best_run])
    }

    pub(super) fn at(&self, x: &[f64]) -> String {
        self.factors
            .iter()
            .zip(x)
            .map(|(f, v)| format!("{} {} {}", f.name, fmt_num(*v), f.unit).trim_end().to_string())
            .collect::<Vec<_>>()
            .join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(super) fn table2() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/doe/swamy2020_table2.csv")
    }

    /// Swamy et al. (2020) Table 2 (peak Fy at inclination 0/2/4 deg and 10/12/14 psi): the
    /// quadratic surface puts the best grip at 0 deg and between 10 and 11 psi (the paper: "the
    /// maximum grip is offered ... at 0 deg inclination angle and 10 psi"), inside the runs'
    /// range, with the best measured run the paper's run 1 (2109 N); pressure's main effect is
    /// the larger and negative, as its Figure 6 discussion says.
    #[test]
    pub(super) fn swamy_table_2_from_measurements() {
        let m = measured(&table2(), None, Goal::Max).expect("table 2");
        let (x, y) = m.optimum();
        assert_eq!(x[0], 0.0, "inclination at its low end: {x:?}");
        assert!(x[1] > 10.0 && x[1] < 11.0, "pressure {x:?}");
        assert!(y > 2109.0 && y < 2140.0, "{y}");
        assert_eq!(m.best_run(), (0, 2109.0));
        let e = m.surface().main_effects();
        assert!(e[1] < e[0] && e[1] < -100.0 && e[0] < 0.0, "{e:?}");
        assert!(m.surface().r2 > 0.95 && m.surface().r2 < 1.0, "{}", m.surface().r2);
        assert!(m.warnings.is_empty(), "{:?}", m.warnings);
        let t = m.text();
        assert!(t.contains("inclination [deg]") && t.contains("optimum (maximum)"), "{t}");
        // the same surface whichever column is named the response
        let n = measured(&table2(), Some("peak Fy"), Goal::Max).expect("named");
        assert_eq!(n.optimum(), m.optimum());
    }

    /// A design tabulated in coded levels, as the paper prints Table 2 (-, 0, +): read as -1,
    /// 0, +1 with a warning, and the same surface as the natural levels (inclination 0 / 2 / 4
    /// deg is -1 / 0 / +1, so the optimum maps back).
    #[test]
    pub(super) fn coded_levels_as_papers_print_them() {
        let text = std::fs::read_to_string(table2()).expect("table 2");
        let mut coded = String::from("inclination,pressure,peak Fy [N]\n");
        for l in text.lines().filter(|l| !l.starts_with('#')).skip(1) {
            let c: Vec<&str> = l.split(',').collect();
            let code = |v: &str, mid: &str| {
                if v == mid {
                    "0"
                } else if v.parse::<f64>().expect("n") < mid.parse::<f64>().expect("m") {
                    "-"
                } else {
                    "+"
                }
            };
            coded.push_str(&format!("{},{},{}\n", code(c[0], "2"), code(c[1], "12"), c[2]));
        }
        let m = measured_text(&coded, Path::new("t2.csv"), None, Goal::Max).expect("coded");
        assert_eq!(m.warnings.len(), 2, "{:?}", m.warnings);
        assert!(m.warnings[0].contains("coded levels (-, 0, +)"));
        let natural = measured(&table2(), None, Goal::Max).expect("natural");
        let (xc, yc) = m.optimum();
        let (xn, yn) = natural.optimum();
        assert!((yc - yn).abs() < 1e-9 * yn, "{yc} vs {yn}");
        assert!(
            (2.0 + 2.0 * xc[0] - xn[0]).abs() < 1e-9 && (12.0 + 2.0 * xc[1] - xn[1]).abs() < 1e-9,
            "{xc:?} {xn:?}"
        );
        assert!(m.text().contains("inclination [coded]"));
    }

    /// What a measured file may not be: a missing response column, a text cell (named by line
    /// and column), a factor that never varies; a row with an empty response is left out and
    /// counted.
    #[test]
    pub(super) fn measured_files_that_are_refused_or_warned() {
        let dir = std::env::temp_dir().join(format!("kingpin-doe-measured-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("dir");
        let write = |name: &str, text: &str| {
            let p = dir.join(name);
            std::fs::write(&p, text).expect("write");
            p
        };
        let e = measured(&table2(), Some("grip"), Goal::Max)
            .err()
            .expect("no such column")
            .to_string();
        assert!(e.contains("no column 'grip'") && e.contains("peak Fy"), "{e}");
        let bad = write("bad.csv", "a [deg],b,y [N]\n0,1,5\n1,x,6\n");
        let e = measured(&bad, None, Goal::Max).err().expect("text").to_string();
        assert!(e.contains("line 3, column 'b'") && e.contains("'x'"), "{e}");
        let flat = write("flat.csv", "a,b,y\n0,1,5\n1,1,6\n2,1,7\n");
        let e = measured(&flat, None, Goal::Max).err().expect("flat").to_string();
        assert!(e.contains("factor 'b' takes 1 value"), "{e}");
        let mut rows = String::from("a,b,y\n");
        for (i, (a, b)) in [(0, 0), (0, 1), (0, 2), (1, 0), (1, 1), (1, 2), (2, 0), (2, 1), (2, 2)]
            .iter()
            .enumerate()
        {
            let y = if i == 4 {
                String::new()
            } else {
                format!("{}", 10 - (a - 1) * (a - 1) - (b - 1) * (b - 1))
            };
            rows.push_str(&format!("{a},{b},{y}\n"));
        }
        let gap = write("gap.csv", &rows);
        let m = measured(&gap, None, Goal::Max).expect("gap");
        assert!(
            m.warnings
                .iter()
                .any(|w| w.contains("1 row(s) without a response left out (lines 6)")),
            "{:?}",
            m.warnings
        );
        let (x, y) = m.optimum();
        assert!(
            (x[0] - 1.0).abs() < 1e-9 && (x[1] - 1.0).abs() < 1e-9 && (y - 10.0).abs() < 1e-9,
            "{x:?} {y}"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
