//! What `kingpin study` prints: the summary rows, the text and the JSON.

use super::run::*;
use super::spec::*;
use kingpin_report::html::fmt_num;
use serde_json::{json, Value};
use std::path::Path;

impl Study {
    /// The decisions: (what, value) rows of the summary.
    pub fn summary_rows(&self) -> Vec<Vec<String>> {
        let (s, sr, chain, ranked) = (&self.spec, &self.steering, &self.chain, &self.ranked);
        let chosen = ranked[0].index;
        let tyre = self.chosen_model.as_ref();
        let (kl, kr) = (chain.wheels.0.kingpin.total, chain.wheels.1.kingpin.total);
        let (column, stress, tie_left) = (chain.pinion_torque, chain.stress, chain.wheels.0.tie_rod);
        let best_eps = self.best_eps();
        let (ay, _, _) = sr.peak_ay;
        let mut summary_rows = vec![
            vec!["chosen tyre".to_string(), format!("{} ({})", s.tyre[chosen].name, tyre.name())],
            vec![
                "ranking score".into(),
                format!(
                    "{:.4} of {} tyres{}",
                    ranked[0].score,
                    ranked.len(),
                    if ranked.get(1).is_some_and(|r| r.tied_with_above) {
                        " (a tie: see the ranking)"
                    } else {
                        ""
                    }
                ),
            ],
            vec![
                "peak lateral acceleration".into(),
                format!("{} m/s^2 ({} g)", fmt_num(ay), fmt_num(ay / kingpin_steer::transfer::G)),
            ],
            vec![
                "castor / kingpin inclination".into(),
                format!(
                    "{} / {} deg",
                    fmt_num(sr.geometry.static_left.kingpin.castor * DEG),
                    fmt_num(sr.geometry.static_left.kingpin.kingpin_inclination * DEG)
                ),
            ],
            vec![
                "static toe-in (now) and best change".into(),
                format!(
                    "{:.3} deg, {:+.3} deg per wheel (RMS mismatch left {:.3} deg)",
                    sr.geometry.static_toe * DEG + 0.0,
                    sr.best_toe_change.0 * DEG,
                    sr.best_toe_change.1 * DEG
                ),
            ],
            vec![
                "percent Ackermann at full rack (A / B / C)".into(),
                sr.geometry.ackermann.last().map_or(String::new(), |p| {
                    format!(
                        "{:.1} / {:.1} / {:.1} %",
                        100.0 * p.percent[0],
                        100.0 * p.percent[1],
                        100.0 * p.percent[2]
                    )
                }),
            ],
            vec![
                "kingpin moments at the tightest radius held (inner / outer; negative: restoring)".into(),
                format!(
                    "{} / {} N m at {} m, {} m/s^2 (90 % of the peak)",
                    fmt_num(kl),
                    fmt_num(kr),
                    fmt_num(chain.radius),
                    fmt_num(chain.ay)
                ),
            ],
            vec![
                "inner tie-rod force there (tension positive)".into(),
                format!("{} N", fmt_num(tie_left)),
            ],
            vec![
                "pinion (column) torque there (positive: the driver holds against it)".into(),
                format!(
                    "{} N m; at the wheel {} N m steering further, {} N m letting it return",
                    fmt_num(column),
                    fmt_num(chain.wheel_torque.0),
                    fmt_num(chain.wheel_torque.1)
                ),
            ],
            vec![
                "column stress, factor of safety".into(),
                stress.map_or("no [column] or vehicle shaft given".into(), |st| {
                    format!(
                        "shear {} MPa, von Mises {} MPa, FoS {} (von Mises) / {} (Tresca shear)",
                        fmt_num(st.shear / 1e6),
                        fmt_num(st.von_mises / 1e6),
                        fmt_num(st.safety_von_mises),
                        fmt_num(st.safety_shear_tresca)
                    )
                }),
            ],
            vec![
                "largest EPS resistant torque at the wheel".into(),
                format!("{} N m", fmt_num(best_eps)),
            ],
        ];

        if let Some(e) = &self.doe {
            let (objective, at, value, r2) = e.decision();
            summary_rows.insert(
                2,
                vec![
                    format!("set-up by DOE ({objective})"),
                    format!("{at} -> {} (surface R^2 {:.4})", fmt_num(value), r2),
                ],
            );
        }
        summary_rows
    }

    /// `kingpin study --json`; `page` is the written report.
    pub fn to_json(&self, page: &Path) -> Value {
        let (s, sr, chain, ranked) = (&self.spec, &self.steering, &self.chain, &self.ranked);
        let (kl, kr) = (chain.wheels.0.kingpin.total, chain.wheels.1.kingpin.total);
        let (column, stress) = (chain.pinion_torque, chain.stress);
        let (ay, _, _) = sr.peak_ay;
        let doe = &self.doe;
        json!({
            "chosen_tyre": self.chosen(),
            "warnings": self.warnings,
            "ranking": ranked.iter().map(|r| json!({
                "name": s.tyre[r.index].name,
                "score": r.score,
                "tied_with_above": r.tied_with_above,
                "contributions": r.contributions.iter().map(|(c, w, p)| json!({"criterion": c.key(), "weight": w, "contribution": p})).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
            "peak_ay_mps2": ay,
            "static_toe_rad": sr.geometry.static_toe,
            "best_toe_change_rad": sr.best_toe_change.0,
            "kingpin_moments_nm": [kl, kr],
            "column_torque_nm": column,
            "steering_loads": chain,
            "column_stress": stress,
            "eps_max_wheel_torque_nm": self.best_eps(),
            "doe": doe.as_ref().map(|e| { let (o, at, v, r2) = e.decision(); json!({"objective": o, "optimum": at, "value": v, "r2": r2}) }),
            "report": page.display().to_string(),
        })
    }

    /// The summary `kingpin study` prints; `page` is the written report.
    pub fn text(&self, page: &Path) -> String {
        let mut out = String::new();
        outln!(out, "study {}: report in {}", self.spec.name, page.display());
        for r in &self.summary_rows() {
            outln!(out, "  {:<55} {}", r[0], r[1]);
        }
        out
    }
}
