//! What `kingpin doe` prints: the summary and the JSON.

use super::run::*;
use super::spec::*;
use crate::error::{Context, Result};
use kingpin_analysis::doe::{Factor, Surface};
use kingpin_report::html::fmt_num;
use serde_json::{json, Value};

impl Evaluated {
    /// `kingpin doe --json`.
    pub fn to_json(&self) -> Value {
        let p = &self.p;
        json!({
            "study": self.study.display().to_string(),
            "factors": p.factors,
            "runs": self.pts.iter().zip(&self.res).map(|(x, r)| json!({"factors": x, "responses": r})).collect::<Vec<_>>(),
            "surfaces": self.surfaces.iter().map(|(n, s)| json!({
                "response": n,
                "terms": s.terms.iter().map(|t| t.label(&s.factors)).collect::<Vec<_>>(),
                "coef": s.coef, "se": s.se, "r2": s.r2, "adj_r2": s.adj_r2, "rmse": s.rmse,
                "main_effects": s.main_effects(),
            })).collect::<Vec<_>>(),
            "objective": {"response": p.objective, "goal": p.goal, "optimum": self.x_opt, "value": self.y_opt, "best_run": self.best_run + 1},
        })
    }

    /// The tables `kingpin doe` prints.
    pub fn text(&self) -> Result<String> {
        let Evaluated {
            p,
            pts,
            res,
            surfaces,
            x_opt,
            y_opt,
            best_run,
            ..
        } = self;
        let (x_opt, y_opt, best_run) = (x_opt.as_slice(), *y_opt, *best_run);
        let obj = &surfaces.iter().find(|(n, _)| *n == p.objective).context("objective surface")?.1;
        let ys: Vec<f64> = res.iter().map(|r| response(r, &p.objective)).collect();
        let unit_of = |r: &str| RESPONSES.iter().find(|(n, _)| *n == r).map_or("", |x| x.1);
        let mut out = String::new();
        outln!(out, "{} runs ({}) on {}:", pts.len(), p.design, p.model.name());
        surface_text(&mut out, &p.factors, pts, &ys, &p.objective, unit_of(&p.objective), obj);
        let at: Vec<String> = p
            .factors
            .iter()
            .zip(x_opt.iter())
            .map(|(f, v)| format!("{} {} {}", f.name, fmt_num(*v), f.unit))
            .collect();
        outln!(
            out,
            "optimum ({}) of the surface: {} -> {} {}",
            p.goal,
            at.join(", "),
            fmt_num(y_opt),
            unit_of(&p.objective)
        );
        let bx: Vec<String> = p
            .factors
            .iter()
            .zip(&pts[best_run])
            .map(|(f, v)| format!("{} {} {}", f.name, fmt_num(*v), f.unit))
            .collect();
        outln!(out, "best run: {} ({}) -> {}", best_run + 1, bx.join(", "), fmt_num(ys[best_run]));
        Ok(out)
    }
}

impl Measured {
    /// `kingpin doe RESPONSES.csv --json`.
    pub fn to_json(&self) -> Value {
        let s = &self.surface;
        json!({
            "measured": self.path.display().to_string(),
            "factors": self.factors,
            "response": {"name": self.response.0, "unit": self.response.1},
            "runs": self.pts.iter().zip(&self.ys).map(|(x, y)| json!({"factors": x, "response": y})).collect::<Vec<_>>(),
            "surface": {
                "terms": s.terms.iter().map(|t| t.label(&s.factors)).collect::<Vec<_>>(),
                "coef": s.coef, "se": s.se, "r2": s.r2, "adj_r2": s.adj_r2, "rmse": s.rmse,
                "main_effects": s.main_effects(),
            },
            "objective": {"goal": self.goal, "optimum": self.x_opt, "value": self.y_opt, "best_run": self.best_run + 1},
            "warnings": self.warnings,
        })
    }

    /// The tables `kingpin doe RESPONSES.csv` prints.
    pub fn text(&self) -> String {
        let (name, unit) = (&self.response.0, &self.response.1);
        let s = &self.surface;
        let mut out = String::new();
        outln!(out, "{} measured runs from {}:", self.pts.len(), self.path.display());
        surface_text(&mut out, &self.factors, &self.pts, &self.ys, name, unit, s);
        outln!(
            out,
            "optimum ({}) of the surface inside the measured ranges: {} -> {} {unit}",
            self.goal,
            self.at(&self.x_opt),
            fmt_num(self.y_opt)
        );
        outln!(
            out,
            "best measured run: {} ({}) -> {} {unit}",
            self.best_run + 1,
            self.at(&self.pts[self.best_run]),
            fmt_num(self.ys[self.best_run])
        );
        out
    }
}

/// The runs table (factor values and the response), the surface's fit and its main effects
/// and interactions, as both designs print them.
pub(super) fn surface_text(out: &mut String, factors: &[Factor], pts: &[Vec<f64>], ys: &[f64], name: &str, unit: &str, s: &Surface) {
    let head: Vec<String> = factors.iter().map(|f| label(&f.name, &f.unit)).collect();
    outln!(out, "  run  {}  {}", head.join("  "), label(name, unit));
    for (i, (x, y)) in pts.iter().zip(ys).enumerate() {
        let xs: Vec<String> = x
            .iter()
            .zip(&head)
            .map(|(v, h)| format!("{:>w$}", fmt_num(*v), w = h.len()))
            .collect();
        outln!(out, "  {:>3}  {}  {}", i + 1, xs.join("  "), fmt_num(*y));
    }
    outln!(
        out,
        "surface of {name}: R^2 {:.5}, adjusted {:.5}, RMSE {} {unit}",
        s.r2,
        s.adj_r2,
        fmt_num(s.rmse)
    );
    for (f, e) in factors.iter().zip(s.main_effects()) {
        outln!(
            out,
            "  main effect of {} ({} to {} {}): {} {unit}",
            f.name,
            fmt_num(f.low),
            fmt_num(f.high),
            f.unit,
            fmt_num(e)
        );
    }
    for (i, j, c) in s.interactions() {
        outln!(
            out,
            "  interaction {} x {}: {} {unit} (coded)",
            factors[i].name,
            factors[j].name,
            fmt_num(c)
        );
    }
}

/// `name [unit]`, or the name alone without a unit.
pub(super) fn label(name: &str, unit: &str) -> String {
    if unit.is_empty() {
        name.to_string()
    } else {
        format!("{name} [{unit}]")
    }
}
