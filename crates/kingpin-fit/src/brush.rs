//! The physical (brush) tyre calibrated to target samples: the parameters its cornering and
//! braking behaviour depend on (tread stiffnesses, the carcass's stiffnesses and their pressure
//! shares, the carcass string's relaxation length, friction and its fall with sliding speed,
//! contact pressure and load, the trapezoid's ramp) fitted by the bounded Levenberg-Marquardt of
//! the crate's solver to Fy, Mz and, where given, Fx. Geometry and the vertical spring are kept.
//!
//! What the samples are (a tyre model on a grid, test data's sweeps) is the caller's: the
//! `kingpin` facade reads the files (`kingpin rig --calibrate --to`). This is the fit alone,
//! beside the Magic Formula fitter.
//!
//! ## Reference
//! The residuals are per channel, scaled by that channel's RMS over the target, so that Fy, Mz
//! and Fx weigh alike; the parameters are fitted as logarithms (positive by construction) within
//! bounds; the Jacobian is by central differences (the brush's element march has kinks where
//! elements change between adhesion and sliding, so dual numbers would not help). Reported: each
//! parameter before and after with its standard error, and each channel's RMSE and R^2 before
//! and after.

use crate::{LevenbergMarquardt, LmReport, Problem};
use kingpin_physics::brush::{BrushTire, PressureShape};
use kingpin_tire::{OperatingPoint, TireModel};
use rayon::prelude::*;
use serde::Serialize;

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
    /// The channel's value in a tyre's output.
    pub fn of(self, o: &kingpin_tire::TireOutput) -> f64 {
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
    /// Its unit.
    pub fn unit(self) -> &'static str {
        match self {
            Channel::Mz => "N m",
            _ => "N",
        }
    }
}

/// One target sample: the operating point, the channel and its value.
#[derive(Debug, Clone, Copy)]
pub struct Sample {
    /// Where.
    pub op: OperatingPoint,
    /// Which channel.
    pub channel: Channel,
    /// Its measured or modelled value (N, N m).
    pub y: f64,
}

/// A calibrated parameter: its key, a getter and a setter on the tyre.
pub struct Param {
    /// The parameter file's key.
    pub key: &'static str,
    /// Its value on a tyre.
    pub get: fn(&BrushTire) -> f64,
    /// Set it on a tyre.
    pub set: fn(&mut BrushTire, f64),
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
}

/// The parameters a cornering and braking calibration fits, those the tyre has.
pub fn params(t: &BrushTire, with_fx: bool) -> Vec<Param> {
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

/// The calibration's outcome.
pub struct BrushFit {
    /// The calibrated tyre.
    pub tyre: BrushTire,
    /// Each parameter fitted.
    pub params: Vec<Calibrated>,
    /// Each channel's quality.
    pub channels: Vec<ChannelQuality>,
    /// The solver's report.
    pub solver: LmReport,
    /// The samples fitted (Fx left out where the target has none worth the name).
    pub samples: Vec<Sample>,
}

/// What stops a calibration.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BrushFitError {
    /// Too few lateral-force samples.
    #[error("{samples} lateral-force samples to calibrate to; the calibration needs slip-angle sweeps with Fy")]
    TooFewLateral {
        /// How many there are.
        samples: usize,
    },
}

/// Calibrate `base` to `samples` (at least 10 of Fy).
pub fn fit(base: &BrushTire, samples: Vec<Sample>) -> Result<BrushFit, BrushFitError> {
    let count = |c: Channel| samples.iter().filter(|s| s.channel == c).count();
    if count(Channel::Fy) < 10 {
        return Err(BrushFitError::TooFewLateral {
            samples: count(Channel::Fy),
        });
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
    let ps = params(base, with_fx);
    let mut scale = [1.0; 3];
    for c in [Channel::Fy, Channel::Mz, Channel::Fx] {
        let v: Vec<f64> = samples.iter().filter(|s| s.channel == c).map(|s| s.y).collect();
        if !v.is_empty() {
            let rms = (v.iter().map(|y| y * y).sum::<f64>() / v.len() as f64).sqrt();
            scale[channel_index(c)] = rms.max(1e-9);
        }
    }
    let x0: Vec<f64> = ps.iter().map(|p| (p.get)(base).max(p.lo).ln()).collect();
    let problem = Fit {
        base,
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
            before: (p.get)(base),
            after: x.exp(),
            std_error: x.exp() * se,
        })
        .collect();
    let channels = [Channel::Fy, Channel::Mz, Channel::Fx]
        .into_iter()
        .filter_map(|c| {
            let (n, rb, qb) = quality(base, &samples, c);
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
    Ok(BrushFit {
        tyre: fitted,
        params,
        channels,
        solver,
        samples,
    })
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
