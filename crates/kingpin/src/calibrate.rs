//! `kingpin rig TYRE.toml --calibrate --to MEASURED`: a physical tyre for a tyre you have data
//! for. The brush tyre's parameters that the cornering and braking behaviour depend on (the
//! tread stiffnesses, the carcass's stiffnesses and their pressure shares, the carcass string's
//! relaxation length, the friction and its fall with sliding speed and contact pressure, the
//! trapezoid's ramp) are fitted by the project's bounded Levenberg-Marquardt to measured Fy,
//! Mz and, where there are slip-ratio sweeps, Fx. The geometry and the vertical spring (radius,
//! width, vertical stiffness) are kept: they come from the footprint and load-ramp tests, not
//! from cornering. The physical tyre then extrapolates where the measurements end with its
//! physics behind it.
//!
//! The target is a tyre model (a `.tir` or another physical `.toml`), sampled on the truck-tyre
//! study's grid (0.5, 1 and 1.5 x its nominal load within its load range; 427.5 / 848.1, 1 and
//! 1.5 x its nominal pressure within its pressure range where that is wider than 10 % of the
//! nominal or the target is a physical tyre, else the nominal alone; slip angles 0-12 deg;
//! slip ratios -0.15 to 0.15 at zero slip angle; its nominal speed; the families its file's
//! provenance marks as defaults left out), or test data (every second sample of its sweeps,
//! warm-ups left out).
//!
//! This module is the file handling: reading the tyre, sampling the target, writing the
//! calibrated tyre, the text, JSON and report. The fit itself (residuals scaled per channel,
//! log-parameters within bounds, central-difference Jacobian) is [`kingpin_fit::brush`]'s,
//! beside the Magic Formula fitter.

use crate::error::{Error, Result};
use kingpin_fit::LmReport;
use kingpin_physics::brush::BrushTire;
use kingpin_tire::{OperatingPoint, TireModel};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

use kingpin_fit::brush::Sample;
pub use kingpin_fit::brush::{Calibrated, Channel, ChannelQuality};

/// A calibration.
pub struct Calibration {
    /// The starting tyre's file.
    pub tyre_file: PathBuf,
    /// The target.
    pub target: String,
    /// The calibrated tyre.
    pub tyre: BrushTire,
    /// Each parameter.
    pub params: Vec<Calibrated>,
    /// Each channel's quality.
    pub channels: Vec<ChannelQuality>,
    /// The solver's report.
    pub solver: LmReport,
    samples: Vec<Sample>,
}

/// The target's samples: a model on the study's grid, or test data's sweeps.
fn target_samples(t: &BrushTire, to: &Path, checks: crate::tyre::Checks) -> Result<(Vec<Sample>, String)> {
    let ext = to.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    if ext == "tir" || ext == "toml" {
        let (m, _) = crate::tyre::load_model(to, checks)?;
        // the target's own nominal load and pressure (where it has them)
        let f0 = if m.nominal_load() > 0.0 {
            m.nominal_load()
        } else {
            t.p.nominal_load_n
        };
        let p0 = m.nominal_pressure().filter(|p| *p > 0.0).unwrap_or(t.p.nominal_pressure_pa);
        let speed = m.nominal_speed().unwrap_or(50.0 / 3.6);
        // a family the target has no data behind (its file's provenance says so) is no target
        let (use_mz, use_fx) = m
            .sources()
            .map_or((true, true), |s| (s.aligning.measured(), s.longitudinal.measured()));
        let mut s = Vec::new();
        // the study's three pressures, within the target's pressure range where it states one
        // wider than 10 % of its nominal (a physical tyre has its pressure physics whatever it
        // states), else its nominal alone; the loads within its load range
        let v = m.validity();
        let ps: Vec<f64> = match (ext == "toml", v.and_then(|v| v.pressure)) {
            (true, _) => vec![427.5 / 848.1 * p0, p0, 1.5 * p0],
            (_, Some((lo, hi))) if hi - lo > 0.1 * p0 => [427.5 / 848.1, 1.0, 1.5].iter().map(|q| (q * p0).clamp(lo, hi)).collect(),
            _ => vec![p0],
        };
        let fzs: Vec<f64> = [0.5, 1.0, 1.5]
            .iter()
            .map(|k| match v {
                Some(v) if v.load.1 > v.load.0 && ext != "toml" => (k * f0).clamp(v.load.0, v.load.1),
                _ => k * f0,
            })
            .collect();
        for &fz in &fzs {
            for &p in &ps {
                let op0 = OperatingPoint {
                    fz,
                    kappa: 0.0,
                    alpha: 0.0,
                    gamma: 0.0,
                    phit: 0.0,
                    vx: speed,
                    p,
                };
                for i in 1..=24 {
                    let op = OperatingPoint {
                        alpha: (0.5 * i as f64).to_radians(),
                        ..op0
                    };
                    let o = m.evaluate(&op).map_err(|e| Error::invalid(format!("{}: {e}", to.display())))?;
                    s.push(Sample {
                        op,
                        channel: Channel::Fy,
                        y: o.fy,
                    });
                    if use_mz {
                        s.push(Sample {
                            op,
                            channel: Channel::Mz,
                            y: o.mz,
                        });
                    }
                }
                for i in -6..=6 {
                    if i == 0 || !use_fx {
                        continue;
                    }
                    let op = OperatingPoint {
                        kappa: 0.025 * i as f64,
                        ..op0
                    };
                    let o = m.evaluate(&op).map_err(|e| Error::invalid(format!("{}: {e}", to.display())))?;
                    if o.fx.is_finite() && o.fx != 0.0 {
                        s.push(Sample {
                            op,
                            channel: Channel::Fx,
                            y: o.fx,
                        });
                    }
                }
            }
        }
        return Ok((s, format!("{} (sampled on the truck-tyre study's grid)", m.name())));
    }
    let runs = crate::fit::read_runs(&[to.to_path_buf()], &Default::default(), false, &mut |_| {})?;
    let mut s = Vec::new();
    for r in &runs {
        for (which, channel) in [
            (kingpin_mf::PureForce::Fy0, Channel::Fy),
            (kingpin_mf::PureForce::Mz0, Channel::Mz),
            (kingpin_mf::PureForce::Fx0, Channel::Fx),
        ] {
            for (_, x) in kingpin_fit::mf::pure_samples(&r.run, &r.segments, which, 2) {
                if x.y.is_finite() {
                    s.push(Sample { op: x.op, channel, y: x.y });
                }
            }
        }
    }
    Ok((s, to.display().to_string()))
}

/// Calibrate the physical tyre in `tyre` to `to` (a tyre model or test data).
pub fn calibrate(tyre: &Path, to: &Path, checks: crate::tyre::Checks) -> Result<Calibration> {
    let text = crate::files::read_text(tyre)?;
    let base = BrushTire::from_toml(&text, &tyre.display().to_string())?;
    let (samples, target) = target_samples(&base, to, checks)?;
    let fit = kingpin_fit::brush::fit(&base, samples).map_err(|e| Error::invalid(format!("{}: {e}", to.display())))?;
    Ok(Calibration {
        tyre_file: tyre.to_path_buf(),
        target,
        tyre: fit.tyre,
        params: fit.params,
        channels: fit.channels,
        solver: fit.solver,
        samples: fit.samples,
    })
}

/// A JSON object of numbers, strings and one level of sub-objects as TOML (keys in order,
/// sub-objects as tables after the plain keys; nulls left out). Numbers are written so that
/// they read back to the same f64.
fn flat_toml(v: &Value) -> String {
    let mut plain = String::new();
    let mut tables = String::new();
    let scalar = |x: &Value| -> Option<String> {
        match x {
            Value::Number(n) if !n.is_f64() => Some(n.to_string()),
            Value::Number(n) => n.as_f64().map(|f| {
                if f.fract() == 0.0 && f.abs() < 1e15 {
                    format!("{f:.1}")
                } else {
                    format!("{f:?}")
                }
            }),
            Value::String(t) => Some(format!("{t:?}")),
            Value::Bool(b) => Some(b.to_string()),
            _ => None,
        }
    };
    if let Value::Object(m) = v {
        for (k, x) in m {
            match x {
                Value::Object(sub) => {
                    tables.push_str(&format!("\n[{k}]\n"));
                    for (k2, y) in sub {
                        if let Some(t) = scalar(y) {
                            tables.push_str(&format!("{k2} = {t}\n"));
                        }
                    }
                }
                _ => {
                    if let Some(t) = scalar(x) {
                        plain.push_str(&format!("{k} = {t}\n"));
                    }
                }
            }
        }
    }
    plain + &tables
}

impl Calibration {
    /// The calibrated tyre as a parameter file (TOML), with a header saying what it was
    /// calibrated to.
    pub fn to_toml(&self) -> Result<String> {
        let v = serde_json::to_value(&self.tyre.p).map_err(|e| Error::invalid(format!("writing the calibrated tyre: {e}")))?;
        let body = flat_toml(&v);
        let mut out = format!(
            "# {} calibrated by kingpin {} to {}\n# R^2 per channel: {}\n",
            self.tyre_file.display(),
            env!("CARGO_PKG_VERSION"),
            self.target,
            self.channels
                .iter()
                .map(|c| format!("{} {:.4}", c.channel.name(), c.r2_after))
                .collect::<Vec<_>>()
                .join(", ")
        );
        out.push_str(&body);
        Ok(out)
    }

    /// `--json`.
    pub fn to_json(&self) -> Value {
        json!({
            "tyre": self.tyre_file.display().to_string(),
            "target": self.target,
            "params": self.params,
            "channels": self.channels,
            "solver": {"termination": self.solver.termination.to_string(), "iterations": self.solver.iterations},
        })
    }

    /// The summary.
    pub fn text(&self) -> String {
        let mut out = String::new();
        outln!(out, "{} calibrated to {}", self.tyre_file.display(), self.target);
        outln!(
            out,
            "  solver: {} after {} iterations",
            self.solver.termination,
            self.solver.iterations
        );
        outln!(
            out,
            "  {:<10} {:>8} {:>12} {:>12} {:>10} {:>10}",
            "channel",
            "samples",
            "RMSE before",
            "RMSE after",
            "R^2 before",
            "R^2 after"
        );
        for c in &self.channels {
            outln!(
                out,
                "  {:<10} {:>8} {:>12.1} {:>12.1} {:>10.4} {:>10.4}",
                format!("{} [{}]", c.channel.name(), c.channel.unit()),
                c.samples,
                c.rmse_before,
                c.rmse_after,
                c.r2_before,
                c.r2_after
            );
        }
        outln!(out, "  {:<40} {:>14} {:>14} {:>14}", "parameter", "before", "after", "std. error");
        for p in &self.params {
            outln!(
                out,
                "  {:<40} {:>14} {:>14} {:>14}",
                p.key,
                kingpin_report::html::fmt_num(p.before),
                kingpin_report::html::fmt_num(p.after),
                kingpin_report::html::fmt_num(p.std_error)
            );
        }
        out
    }
}

impl Calibration {
    /// The report: the channels' quality, the parameters, and for each channel the calibrated
    /// tyre against the target, sample by sample (points on the 1:1 line fit).
    pub fn report(&self) -> kingpin_report::Report {
        use kingpin_report::html::fmt_num;
        use kingpin_report::{Chart, Report, Section, Series, Table};
        let mut sec = Section {
            title: "Calibration".into(),
            text: vec![format!(
                "The physical tyre's tread, carcass and friction parameters fitted to {} ({} after {} iterations). Geometry and vertical stiffness are kept: they come from the footprint and load-ramp tests.",
                self.target, self.solver.termination, self.solver.iterations
            )],
            ..Section::default()
        };
        sec.tables.push(Table {
            caption: "Quality per channel, before and after".into(),
            header: ["channel", "samples", "RMSE before", "RMSE after", "R^2 before", "R^2 after"]
                .iter()
                .map(|h| h.to_string())
                .collect(),
            rows: self
                .channels
                .iter()
                .map(|c| {
                    vec![
                        c.channel.name().to_string(),
                        c.samples.to_string(),
                        format!("{} {}", fmt_num(c.rmse_before), c.channel.unit()),
                        format!("{} {}", fmt_num(c.rmse_after), c.channel.unit()),
                        format!("{:.4}", c.r2_before),
                        format!("{:.4}", c.r2_after),
                    ]
                })
                .collect(),
        });
        sec.tables.push(Table {
            caption: "Parameters (TOML keys; units in the key)".into(),
            header: ["parameter", "before", "after", "standard error"]
                .iter()
                .map(|h| h.to_string())
                .collect(),
            rows: self
                .params
                .iter()
                .map(|p| vec![p.key.clone(), fmt_num(p.before), fmt_num(p.after), fmt_num(p.std_error)])
                .collect(),
        });
        for c in &self.channels {
            let (ys, ms): (Vec<f64>, Vec<f64>) = self
                .samples
                .iter()
                .filter(|s| s.channel == c.channel)
                .map(|s| (s.y, self.tyre.evaluate(&s.op).map_or(f64::NAN, |o| c.channel.of(&o))))
                .unzip();
            let lo = ys
                .iter()
                .chain(&ms)
                .copied()
                .filter(|v| v.is_finite())
                .fold(f64::INFINITY, f64::min);
            let hi = ys
                .iter()
                .chain(&ms)
                .copied()
                .filter(|v| v.is_finite())
                .fold(f64::NEG_INFINITY, f64::max);
            let unit = c.channel.unit();
            sec.charts.push(
                Chart::new(
                    format!("{}: calibrated tyre against the target (R^2 {:.4})", c.channel.name(), c.r2_after),
                    format!("target {} [{unit}]", c.channel.name()),
                    format!("calibrated {} [{unit}]", c.channel.name()),
                )
                .with(Series::points("samples", ys, ms))
                .with(Series::line("1:1", vec![lo, hi], vec![lo, hi]).dashed()),
            );
        }
        Report {
            title: format!("Calibration of {}", self.tyre_file.display()),
            subtitle: format!("A physical tyre fitted to {}", self.target),
            inputs: vec![
                ("physical tyre".into(), self.tyre_file.display().to_string()),
                ("target".into(), self.target.clone()),
            ],
            sections: vec![sec],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn example() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/truck_315_80R22.5.toml")
    }

    /// The round trip: a brush tyre calibrated to another brush tyre of known parameters (the
    /// example with four of them changed) recovers them, R^2 1 on every channel; the written
    /// parameter file reads back as the calibrated tyre.
    #[test]
    fn a_known_brush_tyre_is_recovered() {
        let text = std::fs::read_to_string(example()).expect("example");
        let changed = text
            .replace("friction = 0.8", "friction = 0.72")
            .replace(
                "tread_lateral_stiffness_n_per_m2 = 1.25e7",
                "tread_lateral_stiffness_n_per_m2 = 0.9e7",
            )
            .replace(
                "carcass_torsional_stiffness_per_pa = 0.15",
                "carcass_torsional_stiffness_per_pa = 0.2",
            )
            .replace("friction_speed_decay_s_per_m = 0.065", "friction_speed_decay_s_per_m = 0.08");
        assert_ne!(changed, text);
        let dir = std::env::temp_dir().join(format!("kingpin-calibrate-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("dir");
        let target = dir.join("target.toml");
        std::fs::write(&target, &changed).expect("target");
        let c = calibrate(&example(), &target, crate::tyre::Checks::default()).expect("calibrate");
        let want = BrushTire::from_toml(&changed, "target").expect("target tyre");
        for p in &c.params {
            if p.key == "friction_pressure_exponent" {
                // the target has none: the fit goes to its lower bound, 1e-7
                assert!(p.after <= 1.0001e-7, "{}", p.after);
                continue;
            }
            let truth = kingpin_fit::brush::params(&want, true)
                .into_iter()
                .find(|q| q.key == p.key)
                .map(|q| (q.get)(&want))
                .expect("key");
            assert!(
                (p.after / truth - 1.0).abs() < 1e-4,
                "{}: {} vs {truth} ({} after {}; {:?})",
                p.key,
                p.after,
                c.solver.termination,
                c.solver.iterations,
                c.channels
            );
        }
        assert!(c.params.iter().any(|p| p.key == "friction" && (p.before - 0.8).abs() < 1e-12));
        assert_eq!(c.channels.len(), 3, "Fy, Mz and Fx");
        for q in &c.channels {
            assert!(q.r2_after > 0.999_999 && q.r2_before < q.r2_after, "{q:?}");
        }
        let back = BrushTire::from_toml(&c.to_toml().expect("toml"), "calibrated").expect("reads back");
        assert_eq!(back.p, c.tyre.p);
        let t = c.text();
        assert!(t.contains("R^2 after") && t.contains("tread_lateral_stiffness_n_per_m2"), "{t}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
