//! What `kingpin fit` prints: the family lines and the JSON.

use super::run::*;
use kingpin_fit::staged::FamilyFit;
use serde_json::{json, Value};
use std::path::Path;

impl Fitted {
    /// The JSON fit report (`kingpin fit --json`); `output` is the written property file.
    pub fn to_json(&self, output: Option<&Path>) -> Value {
        let conditions: Vec<Value> = self
            .families
            .iter()
            .map(|fam| {
                json!({
                    "file": self.runs[fam.run].path.display().to_string(),
                    "family": fam.stage.name(),
                    "conditions": fam.fit.conditions,
                    "holdout_conditions": fam.fit.holdout_conditions,
                })
            })
            .collect();
        let mut v = json!({
            "usable": self.check.usable(),
            "stages": self.families.iter().flat_map(|f| {
                let file = self.runs[f.run].path.display().to_string();
                f.fit.stages.iter().map(move |s| json!({"file": file, "family": f.stage.name(), "report": s}))
            }).collect::<Vec<_>>(),
            "conditions": conditions,
            "warnings": self.warnings,
            "notes": self.notes,
        });
        if let (Some(o), Some(obj)) = (output, v.as_object_mut()) {
            obj.insert("output".into(), json!(o.display().to_string()));
        }
        v
    }
}

/// One fitted family's lines (each stage's outcome, its hold-out quality, the worst condition),
/// as `kingpin fit` prints them on stderr.
pub fn family_text(fam: &FamilyFit) -> String {
    use kingpin_mf::PureForce;
    let mut out = String::new();
    let unit = if matches!(fam.stage.quantity(), PureForce::Mz0 | PureForce::Mx | PureForce::My | PureForce::Mz) {
        "N m"
    } else {
        "N"
    };
    let fit = &fam.fit;
    for s in &fit.stages {
        outln!(
            out,
            "  {:<14} {:>6} samples  {:>2} coefficients  {} after {} iterations  RMSE {:.2} {unit}  R^2 {:.5}{}",
            s.name,
            s.samples,
            s.params.len(),
            s.solver.termination,
            s.solver.iterations,
            s.quality.rmse,
            s.quality.r2,
            if s.unidentifiable.is_empty() {
                String::new()
            } else {
                format!("  not identifiable: {}", s.unidentifiable.join(", "))
            }
        );
        if s.starts > 1 {
            outln!(
                out,
                "  {:<14} best of {} starts: start {} (0 = from the sweep fits)",
                "",
                s.starts,
                s.best_start
            );
        }
        if let Some(h) = s.holdout {
            outln!(
                out,
                "  {:<14} {:>6} held out                                        RMSE {:.2} {unit}  R^2 {:.5}  RMSE/peak {:.2} %",
                "",
                s.holdout_samples,
                h.rmse,
                h.r2,
                100.0 * h.nrmse
            );
        }
    }
    for (what, conds) in [("conditions", &fit.conditions), ("held-out conditions", &fit.holdout_conditions)] {
        let Some(w) = conds.iter().max_by(|a, b| a.quality.nrmse.total_cmp(&b.quality.nrmse)) else {
            continue;
        };
        outln!(
            out,
            "  {:<14} {} {what}; worst RMSE/peak {:.2} % at Fz {:.0} N, IA {:.2} deg, P {:.1} kPa{}",
            "",
            conds.len(),
            100.0 * w.quality.nrmse,
            w.load_n,
            w.inclination_rad.to_degrees(),
            w.pressure_pa / 1e3,
            if w.fixed_slip != 0.0 {
                format!(", SA {:.1} deg", w.fixed_slip.to_degrees())
            } else {
                String::new()
            }
        );
    }
    out
}
