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
    out
}
