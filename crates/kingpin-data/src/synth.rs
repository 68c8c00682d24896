//! Virtual test protocols: TTC-like runs made from any [`TireModel`], with seeded noise.
//!
//! A protocol is a list of settings (load x pressure x inclination, and for drive/brake the
//! fixed slip angles), each held while the slip angle or slip ratio is swept
//! 0 -> +max -> -max -> 0 at a constant rate, after a settle time. Between settings the run
//! either jumps in time (`gap_s` > 0, as the TTC files do) or ramps the conditions over
//! `transition_s` (as a real machine does). Warm-up sweeps at the first setting come first
//! (forces scaled by `warmup_grip`), an optional repeat of the first setting last.
//! [`Protocol::rig_like`] turns a protocol into the one a real TTC rig runs: one cycle a
//! condition with no settle, the conditions ramping while the slip passes zero, the load
//! rippling as the rig holds it against the force, the heaviest load again at the end of each
//! block, and for drive/brake a drive side shorter than the brake side.
//! Everything is in SI and ISO-W; writers convert.

use crate::run::{Channel, Format, Meta, Run, Signal};
use kingpin_tire::axes::Convention;
use kingpin_tire::{OperatingPoint, TireModel};

/// The swept variable and its range.
#[derive(Debug, Clone, PartialEq)]
pub enum Sweep {
    /// Slip-angle sweep to +-`max` \[rad\] at `rate` [rad/s].
    SlipAngle {
        /// Amplitude \[rad\].
        max: f64,
        /// Rate [rad/s].
        rate: f64,
    },
    /// Slip-ratio sweep to +-`max` at `rate` [1/s], at each fixed slip angle \[rad\].
    SlipRatio {
        /// Amplitude [-].
        max: f64,
        /// Rate [1/s].
        rate: f64,
        /// Fixed slip angles \[rad\].
        slip_angles: Vec<f64>,
    },
}

/// Noise model (standard deviations), seeded.
#[derive(Debug, Clone, PartialEq)]
pub struct Noise {
    /// Force noise, absolute \[N\] ...
    pub force_n: f64,
    /// ... plus relative [-].
    pub force_rel: f64,
    /// Moment noise [N m].
    pub moment_nm: f64,
    /// Slip-angle measurement noise \[rad\].
    pub slip_angle_rad: f64,
    /// Inclination noise \[rad\].
    pub inclination_rad: f64,
    /// Pressure noise \[Pa\].
    pub pressure_pa: f64,
    /// Slow load wander amplitude \[N\].
    pub load_wander_n: f64,
    /// Seed.
    pub seed: u64,
}

impl Noise {
    /// No noise.
    pub fn none() -> Self {
        Noise {
            force_n: 0.0,
            force_rel: 0.0,
            moment_nm: 0.0,
            slip_angle_rad: 0.0,
            inclination_rad: 0.0,
            pressure_pa: 0.0,
            load_wander_n: 0.0,
            seed: 1,
        }
    }
    /// About the TTC's measurement noise.
    pub fn ttc_like(seed: u64) -> Self {
        Noise {
            force_n: 8.0,
            force_rel: 0.004,
            moment_nm: 0.7,
            slip_angle_rad: 0.015f64.to_radians(),
            inclination_rad: 0.01f64.to_radians(),
            pressure_pa: 300.0,
            load_wander_n: 12.0,
            seed,
        }
    }
}

/// A test protocol.
#[derive(Debug, Clone, PartialEq)]
pub struct Protocol {
    /// Swept variable.
    pub sweep: Sweep,
    /// Loads \[N\], innermost loop.
    pub loads_n: Vec<f64>,
    /// Pressures \[Pa\], outermost loop.
    pub pressures_pa: Vec<f64>,
    /// Inclinations \[rad\].
    pub inclinations_rad: Vec<f64>,
    /// Road speed [m/s].
    pub speed_mps: f64,
    /// Sample rate \[Hz\].
    pub sample_rate_hz: f64,
    /// Settle time at the start of each setting \[s\].
    pub settle_s: f64,
    /// Time jump between settings \[s\] (0: continuous, with ramps).
    pub gap_s: f64,
    /// Ramp time between settings when `gap_s` is 0 \[s\].
    pub transition_s: f64,
    /// Force scaling of each warm-up sweep (their number is the length).
    pub warmup_grip: Vec<f64>,
    /// Repeat the first setting at the end with this force scaling.
    pub repeat_grip: Option<f64>,
    /// Grip drift over the run: forces and aligning moment scaled by (1 + this x t) [1/s]
    /// (wear and heat of a real test; 0: none).
    pub grip_drift_per_s: f64,
    /// Uneven load levels: each setting's actual load is its nominal times (1 + this x N(0, 1))
    /// (a seeded normal per setting; 0: exact levels).
    pub level_error: f64,
    /// Repeat the heaviest load at the end of each pressure x inclination (x fixed slip) block
    /// (a real TTC protocol does: that sweep is a repeat of the block's first).
    pub block_repeat_heaviest: bool,
    /// Load ripple \[N\]: a sinusoid of this amplitude and `load_ripple_period_s` on Fz, as a
    /// rig's load control leaves it (the real TTC run's 0.5-s means of Fz move by about 100 N
    /// within a cycle at 2.7 kN; 0: none).
    pub load_ripple_n: f64,
    /// Period of the load ripple \[s\].
    pub load_ripple_period_s: f64,
    /// The positive half of each sweep as a fraction of `max` (1: symmetric; a real drive/brake
    /// sweep drives to a smaller slip ratio than it brakes).
    pub positive_side: f64,
    /// Noise.
    pub noise: Noise,
}

impl Protocol {
    /// A TTC-like cornering protocol: 3 warm-ups, P x IA x Fz sweeps to +-12 deg at 4 deg/s, a repeat.
    pub fn cornering(loads_n: Vec<f64>, pressures_pa: Vec<f64>, inclinations_rad: Vec<f64>) -> Self {
        Protocol {
            sweep: Sweep::SlipAngle {
                max: 12f64.to_radians(),
                rate: 4f64.to_radians(),
            },
            loads_n,
            pressures_pa,
            inclinations_rad,
            speed_mps: 40.0 / 3.6,
            sample_rate_hz: 50.0,
            settle_s: 1.5,
            gap_s: 5.0,
            transition_s: 2.0,
            warmup_grip: vec![0.86, 0.93, 0.98],
            repeat_grip: Some(0.97),
            grip_drift_per_s: 0.0,
            level_error: 0.0,
            block_repeat_heaviest: false,
            load_ripple_n: 0.0,
            load_ripple_period_s: 2.0,
            positive_side: 1.0,
            noise: Noise::ttc_like(42),
        }
    }

    /// The protocol as a real TTC rig runs it (the real run `cornering.mat` of
    /// magic-formula-tyre-library shows it): one cycle a condition to +-9.75 deg at 3.25 deg/s
    /// (12 s) or, for drive/brake, to -0.15 (brake) and +0.075 (drive) at 0.05/s; no settle
    /// time, the conditions ramping over 0.6 s as the slip passes zero, no time gaps; one
    /// warm-up cycle; the heaviest load again at the end of each block; 100 Hz; a 70 N load
    /// ripple of 2.5 s period; a grip drift of -2e-5/s (heat and wear).
    pub fn rig_like(mut self) -> Self {
        match &mut self.sweep {
            Sweep::SlipAngle { max, rate } => {
                *max = 9.75f64.to_radians();
                *rate = 3.25f64.to_radians();
            }
            Sweep::SlipRatio { max, rate, .. } => {
                *max = 0.15;
                *rate = 0.05;
                self.positive_side = 0.5;
            }
        }
        self.sample_rate_hz = 100.0;
        self.settle_s = 0.0;
        self.gap_s = 0.0;
        self.transition_s = 0.6;
        self.warmup_grip.truncate(1);
        self.repeat_grip = None;
        self.block_repeat_heaviest = true;
        self.load_ripple_n = 70.0;
        self.load_ripple_period_s = 2.5;
        self.grip_drift_per_s = -2e-5;
        self
    }

    /// A TTC-like drive/brake protocol: 2 warm-ups, slip-ratio sweeps to +-0.2 at 0.1/s.
    pub fn drive_brake(loads_n: Vec<f64>, pressures_pa: Vec<f64>, inclinations_rad: Vec<f64>, slip_angles: Vec<f64>) -> Self {
        Protocol {
            sweep: Sweep::SlipRatio {
                max: 0.2,
                rate: 0.1,
                slip_angles,
            },
            warmup_grip: vec![0.90, 0.97],
            repeat_grip: None,
            grip_drift_per_s: 0.0,
            level_error: 0.0,
            ..Self::cornering(loads_n, pressures_pa, inclinations_rad)
        }
    }
}

/// xorshift64* with Box-Muller normals.
struct Rng(u64, Option<f64>);
impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        ((self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        if let Some(z) = self.1.take() {
            return z;
        }
        let (u, v) = (self.uniform(), self.uniform());
        let r = (-2.0 * u.ln()).sqrt();
        let th = 2.0 * std::f64::consts::PI * v;
        self.1 = Some(r * th.sin());
        r * th.cos()
    }
}

/// One held setting: (Fz, P, IA, fixed slip angle, grip).
type Setting = (f64, f64, f64, f64, f64);

/// The settings of a protocol in the order they are run (load, pressure, inclination, fixed
/// slip, grip): the warm-up sweeps, every combination of levels, the repeat, each load off by
/// the protocol's level error.
fn settings(p: &Protocol) -> Vec<Setting> {
    let fixed: Vec<f64> = match &p.sweep {
        Sweep::SlipAngle { .. } => vec![0.0],
        Sweep::SlipRatio { slip_angles, .. } => slip_angles.clone(),
    };
    let mut settings: Vec<Setting> = Vec::new();
    for &pr in &p.pressures_pa {
        for &ia in &p.inclinations_rad {
            for &sa in &fixed {
                for &fz in &p.loads_n {
                    settings.push((fz, pr, ia, sa, 1.0));
                }
                let heaviest = p.loads_n.iter().copied().fold(f64::NAN, f64::max);
                if p.block_repeat_heaviest && p.loads_n.len() > 1 {
                    settings.push((heaviest, pr, ia, sa, 1.0));
                }
            }
        }
    }
    let Some(&first) = settings.first() else {
        return Vec::new();
    };
    let mut all: Vec<Setting> = p.warmup_grip.iter().map(|g| (first.0, first.1, first.2, first.3, *g)).collect();
    all.extend(settings.iter().copied());
    if let Some(g) = p.repeat_grip {
        all.push((first.0, first.1, first.2, first.3, g));
    }
    if p.level_error != 0.0 {
        // (a generator of its own: the measurement noise stays the same sequence)
        let mut lr = Rng(p.noise.seed.max(1) ^ 0x9E37_79B9_7F4A_7C15, None);
        for s in &mut all {
            s.0 *= 1.0 + p.level_error * lr.normal();
        }
    }
    all
}

/// Generate the run. Fails only if the model fails.
pub fn generate(model: &dyn TireModel, p: &Protocol) -> Result<Run, kingpin_tire::ModelError> {
    let all = settings(p);
    if all.is_empty() {
        return Ok(Run::default());
    }
    let dt = 1.0 / p.sample_rate_hz;
    let (amp, rate) = match &p.sweep {
        Sweep::SlipAngle { max, rate } | Sweep::SlipRatio { max, rate, .. } => (*max, *rate),
    };
    let sweep_t = 4.0 * amp / rate;
    let shape = |tau: f64| -> f64 {
        // 0 -> +amp -> -amp -> 0, triangle; the positive half scaled by `positive_side`
        let q = tau * rate;
        let x = if q < amp {
            q
        } else if q < 3.0 * amp {
            2.0 * amp - q
        } else {
            q - 4.0 * amp
        };
        if x > 0.0 {
            x * p.positive_side
        } else {
            x
        }
    };
    let mut rng = Rng(p.noise.seed.max(1), None);
    let names = [
        "ET", "V", "SA", "IA", "P", "FX", "FY", "FZ", "MX", "MY", "MZ", "SL", "RL", "RE", "N",
    ];
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    let mut t = 0.0;
    let mut wander = 0.0;
    let mut prev: Option<Setting> = None;
    let nz = &p.noise;
    let push = |cols: &mut Vec<Vec<f64>>,
                t: f64,
                s: Setting,
                kappa: f64,
                alpha: f64,
                fz: f64,
                rng: &mut Rng|
     -> Result<(), kingpin_tire::ModelError> {
        let op = OperatingPoint {
            fz,
            kappa,
            alpha,
            gamma: s.2,
            phit: 0.0,
            vx: p.speed_mps,
            p: s.1,
        };
        let o = model.evaluate(&op)?;
        let g = s.4 * (1.0 + p.grip_drift_per_s * t);
        let fnoise = |f: f64, r: &mut Rng| f + r.normal() * (nz.force_n + nz.force_rel * f.abs());
        let row = [
            t,
            p.speed_mps,
            alpha + rng.normal() * nz.slip_angle_rad,
            s.2 + rng.normal() * nz.inclination_rad,
            s.1 + rng.normal() * nz.pressure_pa,
            fnoise(g * o.fx, rng),
            fnoise(g * o.fy, rng),
            fnoise(fz, rng),
            o.mx + rng.normal() * nz.moment_nm,
            o.my + rng.normal() * nz.moment_nm,
            g * o.mz + rng.normal() * nz.moment_nm,
            kappa,
            o.rl,
            o.re,
            o.omega.abs(),
        ];
        for (c, v) in cols.iter_mut().zip(row) {
            c.push(v);
        }
        Ok(())
    };
    for s in all {
        // transition from the previous setting
        if let Some(q) = prev {
            if p.gap_s > 0.0 {
                t += p.gap_s;
            } else {
                let n = (p.transition_s / dt).round() as usize;
                for k in 0..n {
                    let f = (k as f64 + 0.5) / n as f64;
                    let mix = (
                        q.0 + (s.0 - q.0) * f,
                        q.1 + (s.1 - q.1) * f,
                        q.2 + (s.2 - q.2) * f,
                        q.3 + (s.3 - q.3) * f,
                        1.0,
                    );
                    let (kappa, alpha) = if matches!(p.sweep, Sweep::SlipAngle { .. }) {
                        (0.0, 0.0)
                    } else {
                        (0.0, mix.3)
                    };
                    push(&mut cols, t, mix, kappa, alpha, mix.0, &mut rng)?;
                    t += dt;
                }
            }
        }
        let n_settle = (p.settle_s / dt).round() as usize;
        let n_sweep = (sweep_t / dt).round() as usize;
        for k in 0..(n_settle + n_sweep) {
            let tau = if k < n_settle { 0.0 } else { (k - n_settle) as f64 * dt };
            let x = shape(tau);
            let (kappa, alpha) = match p.sweep {
                Sweep::SlipAngle { .. } => (0.0, x),
                Sweep::SlipRatio { .. } => (x, s.3),
            };
            wander = 0.98 * wander + rng.normal() * nz.load_wander_n * (1.0f64 - 0.98 * 0.98).sqrt();
            let ripple = p.load_ripple_n * (2.0 * std::f64::consts::PI * t / p.load_ripple_period_s).sin();
            push(&mut cols, t, s, kappa, alpha, s.0 + wander + ripple, &mut rng)?;
            t += dt;
        }
        prev = Some(s);
    }
    let channels = names
        .iter()
        .zip(cols)
        .map(|(n, values)| {
            let signal = Signal::from_name(n);
            let unit = signal
                .map(|s| kingpin_tire::units::DataUnit::si_name(s.kind()).to_string())
                .unwrap_or_default();
            Channel {
                name: n.to_string(),
                signal,
                unit: unit.clone(),
                source_unit: unit,
                values,
            }
        })
        .collect();
    Ok(Run {
        meta: Meta {
            title: format!("kingpin virtual protocol from {}", model.name()),
            path: None,
            format: Some(Format::Synthetic),
            convention: Convention::IsoW,
            info: vec![("seed".into(), p.noise.seed.to_string())],
        },
        channels,
    })
}
