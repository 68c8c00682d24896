//! What `kingpin ymd` prints: the key numbers and the JSON.

use super::run::*;
use serde_json::{json, Value};

const G: f64 = kingpin_vehicle::G;

impl YmdRun {
    /// The key numbers `kingpin ymd` prints.
    pub fn text(&self) -> String {
        let d = &self.diagram;
        let mut out = String::new();
        outln!(
            out,
            "{} on {}: yaw-moment diagram at {:.0} km/h",
            self.name,
            self.tyre,
            d.speed * 3.6
        );
        let (ay, steer, beta) = d.trim_ay_max;
        outln!(
            out,
            "  largest Ay at trim (CN = 0): {:.3} g at steer {:.2} deg, body slip {:.2} deg",
            ay / G,
            steer.to_degrees(),
            beta.to_degrees()
        );
        outln!(
            out,
            "  limit balance (CN at the largest Ay): {:+.4} ({})",
            d.limit_balance,
            if d.limit_balance < 0.0 {
                "understeer: the car pushes"
            } else {
                "oversteer: it turns in"
            }
        );
        outln!(
            out,
            "  at straight running: control moment {:.0} N m/deg, stability moment {:.0} N m/deg ({})",
            d.control.to_radians(),
            d.stability.to_radians(),
            if d.stability > 0.0 { "stable" } else { "unstable" }
        );
        if d.understeer_gradient.is_finite() {
            outln!(
                out,
                "  understeer gradient {:+.3} deg/g ({})",
                (d.understeer_gradient * G).to_degrees(),
                if d.understeer_gradient > 0.0 { "understeer" } else { "oversteer" }
            );
        }
        if d.unconverged > 0 {
            outln!(
                out,
                "  {} points of the grid did not balance laterally (beyond the tyres' grip)",
                d.unconverged
            );
        }
        out
    }

    /// `kingpin ymd --json`: SI, the grid's points with their steer, slip, Ay, N and CN.
    pub fn to_json(&self) -> Value {
        json!({
            "vehicle": self.name,
            "tyre": self.tyre,
            "warnings": self.warnings,
            "diagram": self.diagram,
        })
    }
}

/// The text of several diagrams overlaid: each's key numbers, then the differences to the first.
pub fn overlay_text(runs: &[YmdRun]) -> String {
    let mut out: String = runs.iter().map(YmdRun::text).collect();
    if let Some((first, rest)) = runs.split_first() {
        for r in rest {
            let (a, b) = (&first.diagram, &r.diagram);
            outln!(
                out,
                "{} against {}: trim Ay {:+.3} g, limit balance {:+.4}, understeer gradient {:+.3} deg/g",
                r.name,
                first.name,
                (b.trim_ay_max.0 - a.trim_ay_max.0) / G,
                b.limit_balance - a.limit_balance,
                ((b.understeer_gradient - a.understeer_gradient) * G).to_degrees()
            );
        }
    }
    out
}

/// The JSON of several diagrams: `{"vehicles": [each's JSON]}`.
pub fn overlay_json(runs: &[YmdRun]) -> Value {
    json!({"vehicles": runs.iter().map(YmdRun::to_json).collect::<Vec<_>>()})
}
