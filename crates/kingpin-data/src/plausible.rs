//! Values that cannot be right for their channel: most often a units line (or `--units`, or a
//! mapping) that names another unit than the values are in, such as a slip angle said to be in
//! rad that reaches 12, or a load said to be in kN that reaches a million newtons.

use crate::run::{Run, Signal};

/// For each known channel whose values leave what a tyre test can give: a sentence with the
/// channel, the largest magnitude (in the source's unit), and the likely cause.
pub fn check(run: &Run) -> Vec<String> {
    // (signal, largest plausible magnitude in SI, the SI unit, the likely cause)
    const LIMITS: [(Signal, f64, &str, &str); 8] = [
        (Signal::SlipAngle, 1.6, "rad", "degrees read as radians?"),
        (Signal::Inclination, 0.8, "rad", "degrees read as radians?"),
        (Signal::SlipRatio, 5.0, "-", "percent read as a ratio?"),
        (Signal::Fz, 5e5, "N", "newtons read as kN?"),
        (Signal::Fy, 5e5, "N", "newtons read as kN?"),
        (Signal::Fx, 5e5, "N", "newtons read as kN?"),
        (Signal::Pressure, 2e7, "Pa", "the wrong pressure unit?"),
        (Signal::Speed, 150.0, "m/s", "the wrong speed unit?"),
    ];
    let mut out = Vec::new();
    if run.is_empty() {
        out.push("no samples: the file has its header and no data".into());
        return out;
    }
    // the channels a tyre test needs, by what Kingpin does with them
    let present = |s: Signal| {
        run.channels
            .iter()
            .any(|c| c.signal == Some(s) && c.values.iter().any(|v| v.is_finite()))
    };
    if !present(Signal::Fz) {
        out.push(
            "no vertical load (Fz channel, or every value not a number): the runs cannot be separated by load and no tyre can be fitted (is the channel named as Kingpin knows it, or mapped?)"
                .into(),
        );
    }
    if !present(Signal::SlipAngle) && !present(Signal::SlipRatio) {
        out.push("no slip angle and no slip ratio (SA, SR): no sweep can be found".into());
    }
    if ![Signal::Fy, Signal::Fx, Signal::Mz].into_iter().any(present) {
        out.push("no force or moment channel (Fy, Fx, Mz): nothing to fit or analyse".into());
    }
    for (signal, limit, unit, cause) in LIMITS {
        let Some(ch) = run.channels.iter().find(|c| c.signal == Some(signal)) else {
            continue;
        };
        let peak = ch.values.iter().filter(|v| v.is_finite()).fold(0.0f64, |m, v| m.max(v.abs()));
        if peak > limit {
            out.push(format!(
                "channel {} ({:?}): values reach {peak:.4e} {unit}, more than a tyre test gives ({limit:e} {unit}); its unit is '{}': {cause}",
                ch.name, signal, ch.source_unit
            ));
        }
    }
    // samples that are not numbers in the channels the analyses read: left out, and said
    for ch in &run.channels {
        let Some(signal) = ch.signal else { continue };
        if !matches!(
            signal,
            Signal::Fx
                | Signal::Fy
                | Signal::Fz
                | Signal::Mx
                | Signal::My
                | Signal::Mz
                | Signal::SlipAngle
                | Signal::SlipRatio
                | Signal::Inclination
                | Signal::Pressure
                | Signal::Speed
        ) {
            continue;
        }
        let bad = ch.values.iter().filter(|v| !v.is_finite()).count();
        if bad > 0 && bad < ch.values.len() {
            out.push(format!(
                "channel {} ({signal:?}): {bad} of {} samples are not numbers: they are left out of the sweeps, fits and tyres made of this file",
                ch.name,
                ch.values.len()
            ));
        }
    }
    // channels that contradict the others (recorded wrong, or not at all: a real TTC run's N,
    // RE and SR can be such). Kingpin's fits do not read them; they are said so that nobody else
    // trusts them either.
    let median = |s: Signal| -> Option<(String, f64)> {
        let ch = run.channels.iter().find(|c| c.signal == Some(s))?;
        let mut v: Vec<f64> = ch.values.iter().copied().filter(|x| x.is_finite()).collect();
        if v.is_empty() {
            return None;
        }
        v.sort_by(f64::total_cmp);
        Some((ch.name.clone(), v[v.len() / 2]))
    };
    if let (Some((_, speed)), Some((_, rl))) = (median(Signal::Speed), median(Signal::LoadedRadius)) {
        if speed.abs() > 1.0 && rl > 0.05 {
            let rolling = speed.abs() / rl;
            if let Some((name, n)) = median(Signal::WheelSpeed) {
                if !(0.5 * rolling..=2.0 * rolling).contains(&n.abs()) {
                    out.push(format!(
                        "channel {name} (WheelSpeed): median {n:.4} rad/s against the {rolling:.1} rad/s of rolling at the speed and loaded radius: not the wheel's speed (not recorded, or another unit); Kingpin's fits do not use it"
                    ));
                }
            }
            if let Some((name, re)) = median(Signal::EffectiveRadius) {
                if !(0.5 * rl..=1.5 * rl).contains(&re) {
                    out.push(format!(
                        "channel {name} (EffectiveRadius): median {re:.4} m against a loaded radius of {rl:.4} m: no rolling radius (computed from a wheel speed that is not one?); Kingpin's fits do not use it"
                    ));
                }
            }
        }
    }
    if let Some((name, sr)) = median(Signal::SlipRatioLoaded) {
        if sr.abs() > 0.5 {
            out.push(format!(
                "channel {name} (SlipRatioLoaded): median {sr:.4}, a wheel {} through most of the run: not a slip ratio of this test (computed from a wheel speed that is not one?); Kingpin's fits use the slip ratio SL",
                if sr < 0.0 { "locked" } else { "spinning" }
            ));
        }
    }
    // held positive in compression (ISO-W): mostly negative loads mean the wrong convention
    if let Some(ch) = run.channels.iter().find(|c| c.signal == Some(Signal::Fz)) {
        let finite = ch.values.iter().filter(|v| v.is_finite()).count();
        let negative = ch.values.iter().filter(|v| **v < 0.0).count();
        if finite > 0 && 2 * negative > finite {
            out.push(format!(
                "channel {} (Fz): negative in {negative} of {finite} samples, where Kingpin holds the load positive in compression: is the sign convention right (--convention)?",
                ch.name
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::Channel;

    fn channel(signal: Signal, name: &str, unit: &str, values: Vec<f64>) -> Channel {
        Channel {
            name: name.into(),
            signal: Some(signal),
            unit: unit.into(),
            source_unit: unit.into(),
            values,
        }
    }

    /// A run of plausible Fz, SA and Fy with one channel replaced (or added).
    fn run_with(signal: Signal, name: &str, unit: &str, values: Vec<f64>) -> Run {
        let mut channels: Vec<Channel> = vec![
            channel(Signal::Fz, "FZ", "N", vec![1000.0; 3]),
            channel(Signal::SlipAngle, "SA", "rad", vec![0.0, 0.1, -0.1]),
            channel(Signal::Fy, "FY", "N", vec![0.0, -900.0, 900.0]),
        ]
        .into_iter()
        .filter(|c| c.signal != Some(signal))
        .collect();
        channels.push(channel(signal, name, unit, values));
        Run {
            channels,
            ..Run::default()
        }
    }

    #[test]
    fn values_beyond_their_unit_and_loads_of_the_wrong_sign_are_named() {
        let sa = run_with(Signal::SlipAngle, "SA", "rad", vec![0.0, 12.0, -12.0]);
        let w = check(&sa);
        assert!(
            w.len() == 1 && w[0].contains("channel SA (SlipAngle): values reach 1.2000e1 rad") && w[0].contains("degrees read as radians?"),
            "{w:?}"
        );
        let fz = run_with(Signal::Fz, "FZ", "N", vec![-1000.0, -1100.0, 50.0]);
        let w = check(&fz);
        assert!(w.len() == 1 && w[0].contains("negative in 2 of 3 samples"), "{w:?}");
        let ok = run_with(Signal::Fz, "FZ", "N", vec![1000.0, 1100.0, -5.0]);
        assert!(check(&ok).is_empty(), "{:?}", check(&ok));
    }

    /// Samples that are not numbers are counted; channels that contradict the others (the
    /// real TTC cornering run: N about 0 rad/s at 11.2 m/s, RE from -2682 to 3755 m, SR -1.000)
    /// are named.
    #[test]
    fn not_numbers_and_contradicting_channels_are_named() {
        let mut r = run_with(Signal::Fy, "FY", "N", vec![0.0, f64::NAN, 900.0]);
        let w = check(&r);
        assert!(
            w.len() == 1 && w[0].contains("channel FY (Fy): 1 of 3 samples are not numbers"),
            "{w:?}"
        );
        r.channels[2].values[1] = -900.0;
        for (s, n, u, v) in [
            (Signal::Speed, "V", "m/s", 11.17),
            (Signal::LoadedRadius, "RL", "m", 0.198),
            (Signal::WheelSpeed, "N", "rad/s", 0.0031),
            (Signal::EffectiveRadius, "RE", "m", 641.8),
            (Signal::SlipRatioLoaded, "SR", "-", -0.9999),
        ] {
            r.channels.push(channel(s, n, u, vec![v; 3]));
        }
        let w = check(&r);
        assert_eq!(w.len(), 3, "{w:?}");
        assert!(
            w[0].contains("channel N (WheelSpeed): median 0.0031 rad/s against the 56.4 rad/s"),
            "{w:?}"
        );
        assert!(w[1].contains("channel RE (EffectiveRadius): median 641.8000 m"), "{w:?}");
        assert!(
            w[2].contains("channel SR (SlipRatioLoaded): median -0.9999, a wheel locked"),
            "{w:?}"
        );
        // a consistent wheel says nothing
        for c in &mut r.channels {
            match c.signal {
                Some(Signal::WheelSpeed) => c.values = vec![11.17 / 0.2; 3],
                Some(Signal::EffectiveRadius) => c.values = vec![0.2; 3],
                Some(Signal::SlipRatioLoaded) => c.values = vec![0.001; 3],
                _ => {}
            }
        }
        assert!(check(&r).is_empty(), "{:?}", check(&r));
    }

    #[test]
    fn missing_channels_are_named_with_what_they_stop() {
        let no_load = run_with(Signal::Fz, "FZ", "N", vec![f64::NAN; 3]);
        let w = check(&no_load);
        assert!(w.len() == 1 && w[0].starts_with("no vertical load"), "{w:?}");
        let mut bare = run_with(Signal::Mx, "MX", "N m", vec![0.0; 3]);
        bare.channels.retain(|c| c.signal == Some(Signal::Mx));
        let w = check(&bare);
        assert_eq!(w.len(), 3, "{w:?}");
        assert!(
            w[1].contains("no slip angle and no slip ratio") && w[2].contains("no force or moment channel"),
            "{w:?}"
        );
        let empty = Run::default();
        assert_eq!(check(&empty), vec!["no samples: the file has its header and no data".to_string()]);
    }
}
