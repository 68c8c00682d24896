//! Filters a tyre engineer expects: decimation, a moving average over one wheel revolution,
//! zero-phase Butterworth low-pass, and mirroring to force lateral symmetry.
//!
//! ## Reference
//! Butterworth sections by the bilinear transform with pre-warping (e.g. Oppenheim & Schafer,
//! *Discrete-Time Signal Processing*, 3rd ed., 7.1); zero phase by filtering forward and backward
//! over an odd-reflected extension of the signal (as MATLAB's and SciPy's `filtfilt` do).

use crate::run::{Run, Signal};

/// Keep every `factor`-th sample (after a moving average over `factor` samples, so that the
/// result is not aliased).
pub fn decimate(run: &Run, factor: usize) -> Run {
    if factor <= 1 {
        return run.clone();
    }
    let mut out = run.clone();
    for c in &mut out.channels {
        let smooth = if c.signal == Some(Signal::Time) {
            c.values.clone()
        } else {
            moving_average(&c.values, factor)
        };
        c.values = smooth.into_iter().step_by(factor).collect();
    }
    out
}

/// Centred moving average over `window` samples (shrinking at the ends).
pub fn moving_average(x: &[f64], window: usize) -> Vec<f64> {
    let n = x.len();
    if window <= 1 || n == 0 {
        return x.to_vec();
    }
    let mut prefix = vec![0.0; n + 1];
    for i in 0..n {
        prefix[i + 1] = prefix[i] + x[i];
    }
    let h = window / 2;
    (0..n)
        .map(|i| {
            let a = i.saturating_sub(h);
            let b = (i + window - h).min(n);
            (prefix[b] - prefix[a]) / (b - a) as f64
        })
        .collect()
}

/// Samples per wheel revolution, from the median speed and effective (else loaded) radius and
/// the median time step. `None` if the run lacks them.
pub fn samples_per_revolution(run: &Run) -> Option<usize> {
    let med = |v: &[f64]| {
        let mut s: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
        s.sort_by(|a, b| a.total_cmp(b));
        s.get(s.len() / 2).copied()
    };
    let t = run.signal(Signal::Time)?;
    let dts: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).filter(|d| *d > 0.0).collect();
    let dt = med(&dts)?;
    let v = med(run.signal(Signal::Speed)?)?;
    let r = med(run.signal(Signal::EffectiveRadius).or_else(|| run.signal(Signal::LoadedRadius))?)?;
    if !(v > 0.0 && r > 0.0 && dt > 0.0) {
        return None;
    }
    Some(((2.0 * std::f64::consts::PI * r / v) / dt).round().max(1.0) as usize)
}

/// Moving average over one wheel revolution of every force and moment channel.
pub fn revolution_average(run: &Run) -> Option<Run> {
    let w = samples_per_revolution(run)?;
    let mut out = run.clone();
    for c in &mut out.channels {
        if matches!(
            c.signal,
            Some(Signal::Fx | Signal::Fy | Signal::Fz | Signal::Mx | Signal::My | Signal::Mz)
        ) {
            c.values = moving_average(&c.values, w);
        }
    }
    Some(out)
}

/// One second-order section: b0, b1, b2, a1, a2 (a0 = 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Biquad(pub [f64; 5]);

/// Butterworth low-pass of even `order` (2, 4, 6, ...) with cutoff `fc` at sample rate `fs`.
pub fn butterworth_lowpass(order: usize, fc: f64, fs: f64) -> Vec<Biquad> {
    let n = order.max(2) / 2 * 2;
    let k = (std::f64::consts::PI * fc / fs).tan();
    (1..=n / 2)
        .map(|i| {
            let q = 1.0 / (2.0 * ((2 * i - 1) as f64 * std::f64::consts::PI / (2 * n) as f64).sin());
            let norm = 1.0 / (1.0 + k / q + k * k);
            let b0 = k * k * norm;
            Biquad([b0, 2.0 * b0, b0, 2.0 * (k * k - 1.0) * norm, (1.0 - k / q + k * k) * norm])
        })
        .collect()
}

fn run_sections(x: &mut [f64], sections: &[Biquad]) {
    for s in sections {
        let [b0, b1, b2, a1, a2] = s.0;
        // Start from the steady state of the first value (DC gain 1: y0 = x0), transposed
        // direct form II.
        let x0 = x.first().copied().unwrap_or(0.0);
        let (mut z1, mut z2) = (x0 - b0 * x0, b2 * x0 - a2 * x0);
        for v in x.iter_mut() {
            let y = b0 * *v + z1;
            z1 = b1 * *v - a1 * y + z2;
            z2 = b2 * *v - a2 * y;
            *v = y;
        }
    }
}

/// Zero-phase low-pass: Butterworth of `order` at `fc` \[Hz\], forward and backward, over an
/// odd-reflected extension of three cutoff periods at each end.
pub fn filtfilt_lowpass(x: &[f64], order: usize, fc: f64, fs: f64) -> Vec<f64> {
    let n = x.len();
    if n < 3 || !(fc > 0.0 && fc < 0.5 * fs) {
        return x.to_vec();
    }
    let sections = butterworth_lowpass(order, fc, fs);
    let pad = ((3.0 * fs / fc).round() as usize).max(3 * (order + 1)).min(n - 1);
    let mut ext = Vec::with_capacity(n + 2 * pad);
    for i in (1..=pad).rev() {
        ext.push(2.0 * x[0] - x[i]);
    }
    ext.extend_from_slice(x);
    for i in 1..=pad {
        ext.push(2.0 * x[n - 1] - x[n - 1 - i]);
    }
    run_sections(&mut ext, &sections);
    ext.reverse();
    run_sections(&mut ext, &sections);
    ext.reverse();
    ext[pad..pad + n].to_vec()
}

/// Zero-phase low-pass of every force and moment channel of a run.
pub fn lowpass(run: &Run, order: usize, fc: f64) -> Option<Run> {
    let t = run.signal(Signal::Time)?;
    let mut dts: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).filter(|d| *d > 0.0).collect();
    dts.sort_by(|a, b| a.total_cmp(b));
    let fs = 1.0 / *dts.get(dts.len() / 2)?;
    let mut out = run.clone();
    for c in &mut out.channels {
        if matches!(
            c.signal,
            Some(Signal::Fx | Signal::Fy | Signal::Fz | Signal::Mx | Signal::My | Signal::Mz)
        ) {
            c.values = filtfilt_lowpass(&c.values, order, fc, fs);
        }
    }
    Some(out)
}

/// The run followed by its mirror image: slip angle, inclination, turn slip, Fy, Mx and Mz
/// negated (ISO-W), so that a fit sees a laterally symmetric tyre. Time continues.
pub fn mirror(run: &Run) -> Run {
    let mut out = run.clone();
    let t_end = run.signal(Signal::Time).and_then(|t| t.last().copied()).unwrap_or(0.0);
    let t0 = run.signal(Signal::Time).and_then(|t| t.first().copied()).unwrap_or(0.0);
    for (c, orig) in out.channels.iter_mut().zip(&run.channels) {
        let flip = matches!(
            orig.signal,
            Some(Signal::SlipAngle | Signal::Inclination | Signal::TurnSlip | Signal::Fy | Signal::Mx | Signal::Mz)
        );
        let shift = if orig.signal == Some(Signal::Time) { t_end - t0 + 1.0 } else { 0.0 };
        c.values.extend(orig.values.iter().map(|v| if flip { -v } else { v + shift }));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn sine(f: f64, fs: f64, n: usize) -> Vec<f64> {
        (0..n).map(|i| (2.0 * PI * f * i as f64 / fs).sin()).collect()
    }

    #[test]
    fn butterworth_passes_low_and_stops_high_without_phase() {
        let fs = 50.0;
        let low = sine(0.5, fs, 2000);
        let y = filtfilt_lowpass(&low, 4, 5.0, fs);
        let err = low
            .iter()
            .zip(&y)
            .skip(100)
            .take(1800)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(err < 1e-3, "passband error {err}");
        let high = sine(15.0, fs, 2000);
        let y = filtfilt_lowpass(&high, 4, 5.0, fs);
        let amp = y.iter().skip(100).take(1800).map(|v| v.abs()).fold(0.0, f64::max);
        assert!(amp < 1e-3, "stopband amplitude {amp}");
        // -3 dB per pass at the cutoff: -6 dB forward-backward.
        let c = sine(5.0, fs, 4000);
        let y = filtfilt_lowpass(&c, 2, 5.0, fs);
        let amp_in = c.iter().map(|v| v.abs()).fold(0.0, f64::max);
        let amp = y.iter().skip(500).take(3000).map(|v| v.abs()).fold(0.0, f64::max);
        assert!((amp / amp_in - 0.5).abs() < 0.01, "{amp} of {amp_in}");
        let k = vec![3.0; 100];
        assert!(filtfilt_lowpass(&k, 4, 2.0, fs).iter().all(|v| (v - 3.0).abs() < 1e-9));
    }

    #[test]
    fn moving_average_and_decimation() {
        let x: Vec<f64> = (0..10).map(|i| i as f64).collect();
        let m = moving_average(&x, 3);
        assert_eq!(m[0], 0.5);
        assert_eq!(m[5], 5.0);
        assert_eq!(m[9], 8.5);
        assert_eq!(moving_average(&x, 1), x);
    }
}
