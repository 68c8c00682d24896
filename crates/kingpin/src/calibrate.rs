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
//! ## Reference
//! The residuals are per channel, scaled by that channel's RMS over the target, so that Fy, Mz
//! and Fx weigh alike; the parameters are fitted as logarithms (positive by construction) within
//! bounds; the Jacobian is by central differences (the brush's element march has kinks where
//! elements change between adhesion and sliding, so dual numbers would not help). Reported: each
//! parameter before and after with its standard error, and each channel's RMSE and R^2 before
//! and after.

use crate::error::{bail, Error, Result};
use kingpin_fit::{LevenbergMarquardt, LmReport, Problem};
use kingpin_physics::brush::{BrushTire, PressureShape};
use kingpin_tire::{OperatingPoint, TireModel};
use rayon::prelude::*;
use serde::Serialize;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

/// A measured channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Channel {
    /// Lateral force.
    Fy,
    /// Aligning moment.
    Mz,
    /// Longitudinal force.
    Fx,
}

impl Channel {
    fn of(self, o: &kingpin_tire::TireOutput) -> f64 {
        match self {
            Channel::Fy => o.fy,
            Channel::Mz => o.mz,
            Channel::Fx => o.fx,
        }
    }
    /// The channel's symbol.
    pub fn name(self) -> &'static str {
        match self {
            Channel::Fy => "Fy",
            Channel::Mz => "Mz",
            Channel::Fx => "Fx",
        }
    }
    fn unit(self) -> &'static str {
        match self {
            Channel::Mz => "N m",
            _ => "N",
        }
    }
}

/// One target sample: the operating point, the channel and its value.
#[derive(Debug, Clone, Copy)]
struct Sample {
    op: OperatingPoint,
    channel: Channel,
    y: f64,
}

/// A calibrated parameter: its key, a getter and a setter on the tyre.
struct Param {
    key: &'static str,
    get: fn(&BrushTire) -> f64,
    set: fn(&mut BrushTire, f64),
    lo: f64,
    hi: f64,
}

/// The parameters a cornering and braking calibration fits, those the tyre has.
fn params(t: &BrushTire, with_fx: bool) -> Vec<Param> {
    let mut v = vec![
        Param {
            key: "tread_lateral_stiffness_n_per_m2",
            get: |t| t.p.tread_lateral_stiffness_n_per_m2,
            set: |t, x| t.p.tread_lateral_stiffness_n_per_m2 = x,
            lo: 1e4,
            hi: 1e10,
        },
        Param {
            key: "friction",
            get: |t| t.p.friction,
            set: |t, x| t.p.friction = x,
            lo: 0.05,
            hi: 5.0,
        },
    ];
    if t.p.friction_speed_decay_s_per_m > 0.0 {
        v.push(Param {
            key: "friction_speed_decay_s_per_m",
            get: |t| t.p.friction_speed_decay_s_per_m,
            set: |t, x| t.p.friction_speed_decay_s_per_m = x,
            lo: 1e-5,
            hi: 5.0,
        });
    }
    // the load sensitivity of the target's friction needs a fall with load: from a small
    // exponent where the tyre has none; the fall with contact pressure only where the tyre has
    // one (at one inflation the two are one effect: both free, friction is not identifiable)
    v.push(Param {
        key: "friction_load_exponent",
        get: |t| t.p.friction_load_exponent.max(0.02),
        set: |t, x| t.p.friction_load_exponent = x,
        lo: 1e-7,
        hi: 3.0,
    });
    if t.p.friction_pressure_exponent > 0.0 {
        v.push(Param {
            key: "friction_pressure_exponent",
            get: |t| t.p.friction_pressure_exponent,
            set: |t, x| t.p.friction_pressure_exponent = x,
            lo: 1e-7,
            hi: 3.0,
        });
    }
    if t.p.carcass_torsional_stiffness_nm_per_rad.is_some() {
        v.push(Param {
            key: "carcass_torsional_stiffness_nm_per_rad",
            get: |t| t.p.carcass_torsional_stiffness_nm_per_rad.unwrap_or(0.0),
            set: |t, x| t.p.carcass_torsional_stiffness_nm_per_rad = Some(x),
            lo: 1.0,
            hi: 1e9,
        });
    }
    if t.p.carcass_torsional_stiffness_per_pa > 0.0 {
        v.push(Param {
            key: "carcass_torsional_stiffness_per_pa",
            get: |t| t.p.carcass_torsional_stiffness_per_pa,
            set: |t, x| t.p.carcass_torsional_stiffness_per_pa = x,
            lo: 1e-6,
            hi: 1e4,
        });
    }
    if t.p.carcass_relaxation_length_m.is_some() {
        v.push(Param {
            key: "carcass_relaxation_length_m",
            get: |t| t.p.carcass_relaxation_length_m.unwrap_or(0.0),
            set: |t, x| t.p.carcass_relaxation_length_m = Some(x),
            lo: 0.01,
            hi: 2.5,
        });
        if t.p.carcass_lateral_stiffness_per_pa > 0.0 {
            v.push(Param {
                key: "carcass_lateral_stiffness_per_pa",
                get: |t| t.p.carcass_lateral_stiffness_per_pa,
                set: |t, x| t.p.carcass_lateral_stiffness_per_pa = x,
                lo: 1e-4,
                hi: 1e3,
            });
        }
    }
    if t.p.pressure_distribution == PressureShape::Trapezoidal {
        v.push(Param {
            key: "trapezoid_ramp_fraction",
            get: |t| t.p.trapezoid_ramp_fraction,
            set: |t, x| t.p.trapezoid_ramp_fraction = x,
            lo: 0.05,
            hi: 1.0,
        });
    }
    if with_fx {
        v.push(Param {
            key: "tread_longitudinal_stiffness_n_per_m2",
            get: |t| t.p.tread_longitudinal_stiffness_n_per_m2,
            set: |t, x| t.p.tread_longitudinal_stiffness_n_per_m2 = x,
            lo: 1e4,
            hi: 1e10,
        });
    }
    v
}

/// The least-squares problem: log-parameters, per-channel scaled residuals.
struct Fit<'a> {
    base: &'a BrushTire,
    params: &'a [Param],
    samples: &'a [Sample],
    scale: [f64; 3],
}

fn channel_index(c: Channel) -> usize {
    match c {
        Channel::Fy => 0,
        Channel::Mz => 1,
        Channel::Fx => 2,
    }
}

impl Fit<'_> {
    fn tyre(&self, x: &[f64]) -> BrushTire {
        let mut t = self.base.clone();
        for (p, v) in self.params.iter().zip(x) {
            (p.set)(&mut t, v.exp());
        }
        t
    }
}

impl Problem for Fit<'_> {
    fn n_params(&self) -> usize {
        self.params.len()
    }
    fn n_residuals(&self) -> usize {
        self.samples.len()
    }
    fn residuals(&self, x: &[f64], out: &mut [f64]) {
        let t = self.tyre(x);
        out.par_iter_mut().zip(self.samples.par_iter()).for_each(|(r, s)| {
            let m = t.evaluate(&s.op).map_or(f64::NAN, |o| s.channel.of(&o));
            *r = (m - s.y) / self.scale[channel_index(s.channel)];
        });
    }
    fn jacobian(&self, x: &[f64], out: &mut [f64]) {
        let (m, n) = (self.samples.len(), self.params.len());
        let cols: Vec<Vec<f64>> = (0..n)
            .into_par_iter()
            .map(|j| {
                let h = 1e-5;
                let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
                xp[j] += h;
                xm[j] -= h;
                let (mut rp, mut rm) = (vec![0.0; m], vec![0.0; m]);
                self.residuals(&xp, &mut rp);
                self.residuals(&xm, &mut rm);
                rp.iter().zip(&rm).map(|(a, b)| (a - b) / (2.0 * h)).collect()
            })
            .collect();
        for (j, col) in cols.iter().enumerate() {
            for i in 0..m {
                out[i * n + j] = col[i];
            }
        }
    }
}

/// A channel's quality before and after.
#[derive(Debug, Clone, Serialize)]
pub struct ChannelQuality {
    /// The channel.
    pub channel: Channel,
    /// Samples.
    pub samples: usize,
    /// RMSE of the starting tyre [N or N m].
    pub rmse_before: f64,
    /// RMSE of the calibrated tyre.
    pub rmse_after: f64,
    /// R^2 of the starting tyre.
    pub r2_before: f64,
    /// R^2 of the calibrated tyre.
    pub r2_after: f64,
}

/// A calibrated parameter.
#[derive(Debug, Clone, Serialize)]
pub struct Calibrated {
    /// The TOML key.
    pub key: String,
    /// The starting value.
    pub before: f64,
    /// The fitted value.
    pub after: f64,
    /// Its standard error (from the log-parameter's).
    pub std_error: f64,
}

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

fn quality(t: &BrushTire, samples: &[Sample], c: Channel) -> (usize, f64, f64) {
    let s: Vec<&Sample> = samples.iter().filter(|s| s.channel == c).collect();
    if s.is_empty() {
        return (0, f64::NAN, f64::NAN);
    }
    let mean = s.iter().map(|s| s.y).sum::<f64>() / s.len() as f64;
    let (mut ss_res, mut ss_tot) = (0.0, 0.0);
    for x in &s {
        let m = t.evaluate(&x.op).map_or(f64::NAN, |o| c.of(&o));
        ss_res += (m - x.y).powi(2);
        ss_tot += (x.y - mean).powi(2);
    }
    (s.len(), (ss_res / s.len() as f64).sqrt(), 1.0 - ss_res / ss_tot)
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
    let count = |c: Channel| samples.iter().filter(|s| s.channel == c).count();
    if count(Channel::Fy) < 10 {
        bail!(
            "{}: {} lateral-force samples to calibrate to; the calibration needs slip-angle sweeps with Fy",
            to.display(),
            count(Channel::Fy)
        );
    }
    // Fx only where the target has a longitudinal force worth the name (a property file
    // without longitudinal coefficients gives none)
    let fx_max = samples
        .iter()
        .filter(|s| s.channel == Channel::Fx)
        .map(|s| s.y.abs())
        .fold(0.0, f64::max);
    let fz_max = samples.iter().map(|s| s.op.fz).fold(0.0, f64::max);
    let with_fx = count(Channel::Fx) >= 10 && fx_max > 0.05 * fz_max;
    let samples: Vec<Sample> = samples.into_iter().filter(|s| with_fx || s.channel != Channel::Fx).collect();
    let ps = params(&base, with_fx);
    let mut scale = [1.0; 3];
    for c in [Channel::Fy, Channel::Mz, Channel::Fx] {
        let v: Vec<f64> = samples.iter().filter(|s| s.channel == c).map(|s| s.y).collect();
        if !v.is_empty() {
            let rms = (v.iter().map(|y| y * y).sum::<f64>() / v.len() as f64).sqrt();
            scale[channel_index(c)] = rms.max(1e-9);
        }
    }
    let x0: Vec<f64> = ps.iter().map(|p| (p.get)(&base).max(p.lo).ln()).collect();
    let problem = Fit {
        base: &base,
        params: &ps,
        samples: &samples,
        scale,
    };
    let lm = LevenbergMarquardt {
        max_iterations: 200,
        ftol: 1e-12,
        xtol: 1e-10,
        gtol: 1e-10,
        lower: Some(ps.iter().map(|p| p.lo.ln()).collect()),
        upper: Some(ps.iter().map(|p| p.hi.ln()).collect()),
        slow_progress: Some((10, 1e-9)),
        ..LevenbergMarquardt::default()
    };
    let solver = lm.solve(&problem, &x0);
    let fitted = problem.tyre(&solver.params);
    let params = ps
        .iter()
        .zip(&solver.params)
        .zip(&solver.std_errors)
        .map(|((p, x), se)| Calibrated {
            key: p.key.to_string(),
            before: (p.get)(&base),
            after: x.exp(),
            std_error: x.exp() * se,
        })
        .collect();
    let channels = [Channel::Fy, Channel::Mz, Channel::Fx]
        .into_iter()
        .filter_map(|c| {
            let (n, rb, qb) = quality(&base, &samples, c);
            let (_, ra, qa) = quality(&fitted, &samples, c);
            (n > 0).then_some(ChannelQuality {
                channel: c,
                samples: n,
                rmse_before: rb,
                rmse_after: ra,
                r2_before: qb,
                r2_after: qa,
            })
        })
        .collect();
    Ok(Calibration {
        tyre_file: tyre.to_path_buf(),
        target,
        tyre: fitted,
        params,
        channels,
        solver,
        samples,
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
            let truth = params(&want, true)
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
