//! What `kingpin analyze` and `compare` print: the tables and the JSON.

use super::rank::*;
use super::run::*;
use super::spec::*;
use crate::error::{bail, Result};
use kingpin_analysis::characteristics::{Characteristics, Spec};
use serde_json::{json, Value};
use std::path::PathBuf;

/// Picks one number out of a load summary.
pub(super) type Pick = fn(&kingpin_analysis::characteristics::LoadSummary) -> f64;

/// The table `kingpin analyze` prints for one tyre.
pub fn table_text(c: &Characteristics) -> String {
    let mut out = String::new();
    outln!(out, "{}", c.name);
    outln!(
        out,
        "  {:>8} {:>9} {:>7} {:>6} {:>9} {:>8} {:>8} {:>8} {:>7} {:>7} {:>9} {:>6}",
        "Fz N",
        "Fy pk N",
        "a pk °",
        "mu_y",
        "Ca N/°",
        "Ca/Fz",
        "Cg N/°",
        "Mz pk Nm",
        "aMz °",
        "t0 mm",
        "Fx pk N",
        "mu_x"
    );
    for l in &c.loads {
        outln!(
            out,
            "  {:>8.0} {:>9.1} {:>7.2} {:>6.3} {:>9.1} {:>8.4} {:>8.2} {:>8.2} {:>7.2} {:>7.2} {:>9.1} {:>6.3}{}",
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
            l.fx_peak,
            l.mu_x,
            match (l.fy_peak_inside, l.alpha_range < c.spec.alpha_max) {
                (true, _) => String::new(),
                (false, true) => format!(
                    "  (peak beyond the data: Fy still rising at {:.2}°, the model's ALPMAX)",
                    l.alpha_range.to_degrees()
                ),
                (false, false) => "  (Fy still rising at alpha max)".to_string(),
            }
        );
    }
    outln!(
        out,
        "  load sensitivity d(mu_y)/dFz = {:.4} 1/kN (R^2 {:.4}); energy to peak at the middle load {:.1} N deg",
        c.load_sensitivity_y.slope * 1e3,
        c.load_sensitivity_y.r2,
        c.loads.get(c.loads.len() / 2).map_or(f64::NAN, |l| l.energy_to_peak * DEG)
    );
    for (measured, what) in [
        (c.longitudinal_measured(), "Fx pk and mu_x (the longitudinal family)"),
        (c.aligning_measured(), "Mz pk, aMz and t0 (the aligning moment)"),
    ] {
        if !measured {
            outln!(
                out,
                "  {what}: NOT fitted to data, Magic Formula default coefficients (the file's [KINGPIN_PROVENANCE] block)"
            );
        }
    }
    out
}

/// The characteristics without the dense curves (key numbers, load sensitivity, conditions).
pub fn summary_json(c: &Characteristics) -> serde_json::Value {
    json!({
        "name": c.name,
        "loads": c.loads,
        "load_sensitivity_y": c.load_sensitivity_y,
        "load_sensitivity_x": c.load_sensitivity_x,
        "sources": c.sources,
    })
}

/// The report's inputs table.
pub fn inputs(files: &[PathBuf], s: &Spec) -> Vec<(String, String)> {
    let mut v: Vec<(String, String)> = files
        .iter()
        .enumerate()
        .map(|(i, f)| (format!("tyre {}", i + 1), f.display().to_string()))
        .collect();
    v.push((
        "loads [N]".into(),
        s.loads.iter().map(|l| format!("{l:.0}")).collect::<Vec<_>>().join(", "),
    ));
    v.push((
        "pressure".into(),
        if s.pressure > 0.0 {
            format!("{:.1} kPa", s.pressure / 1e3)
        } else {
            "each tyre's own".into()
        },
    ));
    v.push(("inclination".into(), format!("{:.2} deg", s.inclination * DEG)));
    v.push(("speed".into(), format!("{:.1} km/h", s.speed * 3.6)));
    v.push((
        "sweeps".into(),
        format!(
            "alpha to {:.1} deg, kappa to {:.2}, {} points a side",
            s.alpha_max * DEG,
            s.kappa_max,
            s.points
        ),
    ));
    v
}

impl Analysis {
    /// `kingpin analyze --json`.
    pub fn to_json(&self) -> Value {
        json!({
            "spec": self.spec,
            "tyres": self.tyres.iter().map(summary_json).collect::<Vec<_>>(),
            "warnings": self.warnings,
        })
    }

    /// The tables `kingpin analyze` prints.
    pub fn text(&self) -> String {
        self.tyres.iter().map(table_text).collect()
    }
}

impl Comparison {
    /// `kingpin compare --json`.
    pub fn to_json(&self) -> Value {
        let w = &self.weights;
        json!({
            "spec": self.analysis.spec,
            "reference_load_n": self.load,
            "weights": w.iter().map(|(c, x)| (c.key(), *x)).collect::<std::collections::BTreeMap<_, _>>(),
            "tyres": self.analysis.tyres.iter().map(summary_json).collect::<Vec<_>>(),
            "warnings": self.analysis.warnings,
            "ranking": self.ranked.iter().map(|r| json!({
                "index": r.index,
                "name": r.name,
                "score": r.score,
                "tied_with_above": r.tied_with_above,
                "values": r.values.iter().map(|(c, v)| (c.key(), *v)).collect::<std::collections::BTreeMap<_, _>>(),
                "contributions": r.contributions.iter().map(|(c, w, p)| json!({"criterion": c.key(), "weight": w, "contribution": p})).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
            "tie": tie_note(&self.ranked),
        })
    }

    /// The tables `kingpin compare` prints.
    pub fn text(&self) -> Result<String> {
        let mut out = String::new();
        let chars = &self.analysis.tyres;
        let (load, w, ranked) = (self.load, &self.weights, &self.ranked);
        let at: Vec<_> = chars.iter().map(|c| at_load(c, load)).collect();
        let Some(b) = at[0] else {
            bail!("no load to compare at");
        };
        outln!(out, "at Fz = {:.0} N (differences to {}):", b.load, chars[0].name);
        let rows: [(&str, Pick); 7] = [
            ("peak Fy [N]", |l| l.fy_peak),
            ("mu_y [-]", |l| l.mu_y),
            ("alpha at peak [deg]", |l| l.alpha_fy_peak * DEG),
            ("C_alpha [N/deg]", |l| l.cornering_stiffness / DEG),
            ("camber stiffness [N/deg]", |l| l.camber_stiffness / DEG),
            ("Mz peak [N m]", |l| l.mz_peak),
            ("energy to peak [N deg]", |l| l.energy_to_peak * DEG),
        ];
        for (name, f) in rows {
            let base = f(b);
            let cells: Vec<String> = at
                .iter()
                .enumerate()
                .map(|(i, l)| {
                    let v = l.map_or(f64::NAN, f);
                    if i == 0 || base == 0.0 {
                        format!("{v:>10.3}")
                    } else {
                        format!("{v:>10.3} ({:+.1} %)", 100.0 * (v - base) / base.abs())
                    }
                })
                .collect();
            outln!(out, "  {name:<26}{}", cells.join("  "));
        }
        outln!(
            out,
            "ranking (weights {}):",
            w.iter().map(|(c, x)| format!("{}={x}", c.key())).collect::<Vec<_>>().join(", ")
        );
        for (i, r) in ranked.iter().enumerate() {
            if r.not_a_number.is_empty() {
                let parts: Vec<String> = r.contributions.iter().map(|(c, _, p)| format!("{} {p:.4}", c.key())).collect();
                outln!(
                    out,
                    "  {}. {}  score {:.4}{}  ({})",
                    i + 1,
                    r.name,
                    r.score,
                    if r.tied_with_above { " (tie)" } else { "" },
                    parts.join(" + ")
                );
            } else {
                outln!(out, "  -. {}  not ranked: {} not a number at this load", r.name, r.missing());
            }
        }
        if let Some(t) = tie_note(ranked) {
            outln!(out, "  {t}");
        }
        Ok(out)
    }
}
