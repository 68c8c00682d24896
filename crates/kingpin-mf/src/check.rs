//! Coefficient check: can this property file be evaluated sensibly over its own ranges?
//!
//! The Magic Formula needs, for every load, camber and pressure the file claims valid:
//! C > 0, D != 0 and E <= 1 for Fx0 and Fy0 (Book 4.E11-4.E14, 4.E21-4.E24), Kxk > 0 and
//! Kya < 0 (ISO-W), Bt > 0, Ct > 0, Et <= 1 for the trail (4.E40-4.E44), and positive B and C
//! with E <= 1 for the combined-slip weights (4.E54-4.E56, 4.E62-4.E64). Also positive
//! dimensions, stiffness and nominal values, and non-empty ranges. The factors are taken from
//! the solver itself (one implementation), with limits off so that nothing is clipped.
//!
//! A sign or bound condition that fails at the nominal point (FNOMIN, zero camber, NOMPRES) is an
//! error: the file is unusable. One that fails only elsewhere in the ranges is a warning that
//! says where. E > 1 is always a warning, since evaluation with limits clips it to 1 (as MFeval
//! and TNO do). A negative D (older PDY1 < 0 files) is information only: B changes sign with it,
//! so the force is the same.

use crate::solver::{self, combined_x_factors, combined_y_factors, fx0, fy0, parse_inputs, trail_factors};
use crate::{MagicFormula, MfOptions, MfVersion};
use kingpin_tire::OperatingPoint;
use std::fmt;

/// How bad a finding is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, serde::Serialize)]
pub enum Severity {
    /// For information (defaulted keys, ...).
    Info,
    /// Suspicious, but evaluation works.
    Warning,
    /// The file cannot be used as it is.
    Error,
}

/// One finding.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Finding {
    /// Severity.
    pub severity: Severity,
    /// What was found, with the offending value and where.
    pub message: String,
}

/// The result of [`check`].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CheckReport {
    /// All findings, errors first.
    pub findings: Vec<Finding>,
    /// Keys that took their default value.
    pub defaulted: Vec<&'static str>,
}

impl CheckReport {
    /// No error-level finding.
    pub fn usable(&self) -> bool {
        !self.findings.iter().any(|f| f.severity == Severity::Error)
    }

    /// Findings of one severity.
    pub fn of(&self, s: Severity) -> impl Iterator<Item = &Finding> {
        self.findings.iter().filter(move |f| f.severity == s)
    }
}

impl fmt::Display for CheckReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for x in &self.findings {
            let tag = match x.severity {
                Severity::Error => "error",
                Severity::Warning => "warning",
                Severity::Info => "info",
            };
            writeln!(f, "{tag}: {}", x.message)?;
        }
        Ok(())
    }
}

/// The coefficients without which a property file describes no particular tyre: the nominal
/// load and radius, and the shape, peak and stiffness of Fy and Fx (the evaluating commands
/// refuse a file that lacks one unless told to use the defaults).
pub const CORE: [&str; 8] = ["FNOMIN", "UNLOADED_RADIUS", "PCY1", "PDY1", "PKY1", "PCX1", "PDX1", "PKX1"];

/// Keys whose absence matters (they fix the tyre's size and operating point): [`CORE`] and
/// WIDTH, VERTICAL_STIFFNESS, LONGVL, NOMPRES.
const IMPORTANT: &[&str] = &[
    "FNOMIN",
    "UNLOADED_RADIUS",
    "WIDTH",
    "VERTICAL_STIFFNESS",
    "LONGVL",
    "NOMPRES",
    "PCY1",
    "PDY1",
    "PKY1",
    "PCX1",
    "PDX1",
    "PKX1",
];

/// Check a tyre over its load, camber and pressure ranges.
pub fn check(mf: &MagicFormula) -> CheckReport {
    let mut out: Vec<Finding> = Vec::new();
    let mut add = |severity, message: String| out.push(Finding { severity, message });
    dimensions(mf, &mut add);
    ranges_and_scaling(&mf.params, &mut add);
    shape_factors(mf, &mut add);
    warnings_and_defaults(mf, &mut add);
    out.sort_by_key(|f| std::cmp::Reverse(f.severity));
    CheckReport {
        findings: out,
        defaulted: mf.defaulted.clone(),
    }
}

/// Dimensions and stiffnesses that must be positive; Q_FZ2 that keeps Q_FZ1 real.
fn dimensions(mf: &MagicFormula, add: &mut dyn FnMut(Severity, String)) {
    let m = &mf.params;
    for (key, v) in [
        ("FNOMIN", m.FNOMIN),
        ("UNLOADED_RADIUS", m.UNLOADED_RADIUS),
        ("WIDTH", m.WIDTH),
        ("VERTICAL_STIFFNESS", m.VERTICAL_STIFFNESS),
        ("LONGVL", m.LONGVL),
        ("NOMPRES", m.NOMPRES),
    ] {
        if !(v > 0.0) {
            add(Severity::Error, format!("{key} = {v} must be positive"));
        }
    }
    // values no tyre has: most often a wrong unit in [UNITS] (LENGTH = 'millimeter' with a
    // radius written in metres) or a value in other units than the file says
    for (key, v, lo, hi, unit, severity, cause) in [
        (
            "UNLOADED_RADIUS",
            m.UNLOADED_RADIUS,
            0.05,
            3.0,
            "m",
            Severity::Error,
            "LENGTH in [UNITS]",
        ),
        ("FNOMIN", m.FNOMIN, 10.0, 5e5, "N", Severity::Error, "FORCE in [UNITS]"),
        ("NOMPRES", m.NOMPRES, 1e4, 2e6, "Pa", Severity::Error, "PRESSURE in [UNITS]"),
        ("WIDTH", m.WIDTH, 0.02, 2.0, "m", Severity::Warning, "LENGTH in [UNITS]"),
        ("LONGVL", m.LONGVL, 0.1, 200.0, "m/s", Severity::Warning, "VELOCITY in [UNITS]"),
    ] {
        if v > 0.0 && !(lo..=hi).contains(&v) {
            add(
                severity,
                format!("{key} = {v:e} {unit} is outside what a tyre has ({lo:e} to {hi:e} {unit}): is {cause} right?"),
            );
        }
    }
    if m.RIM_RADIUS >= m.UNLOADED_RADIUS {
        add(
            Severity::Error,
            format!("RIM_RADIUS = {} is not below UNLOADED_RADIUS = {}", m.RIM_RADIUS, m.UNLOADED_RADIUS),
        );
    }
    if mf.version != MfVersion::Mf52 {
        for (key, v) in [
            ("LONGITUDINAL_STIFFNESS", m.LONGITUDINAL_STIFFNESS),
            ("LATERAL_STIFFNESS", m.LATERAL_STIFFNESS),
        ] {
            if !(v > 0.0) {
                add(
                    Severity::Error,
                    format!("{key} = {v} must be positive (relaxation lengths divide by it)"),
                );
            }
        }
    }
    if (m.VERTICAL_STIFFNESS * m.UNLOADED_RADIUS / m.FNOMIN).powi(2) - 4.0 * m.Q_FZ2 < 0.0 {
        add(
            Severity::Error,
            format!(
                "Q_FZ2 = {} is too large: Q_FZ1 = sqrt((Cz0 R0 / Fz0)^2 - 4 Q_FZ2) is not real",
                m.Q_FZ2
            ),
        );
    }
}

/// Empty or zero-width ranges; scaling factors that zero the model or switch a shift off.
fn ranges_and_scaling(m: &crate::params::MfParams, add: &mut dyn FnMut(Severity, String)) {
    for (lo, hi, vlo, vhi) in [
        ("FZMIN", "FZMAX", m.FZMIN, m.FZMAX),
        ("KPUMIN", "KPUMAX", m.KPUMIN, m.KPUMAX),
        ("ALPMIN", "ALPMAX", m.ALPMIN, m.ALPMAX),
        ("CAMMIN", "CAMMAX", m.CAMMIN, m.CAMMAX),
        ("PRESMIN", "PRESMAX", m.PRESMIN, m.PRESMAX),
    ] {
        if vlo > vhi {
            add(Severity::Error, format!("range {lo} = {vlo} .. {hi} = {vhi} is empty"));
        } else if vlo == vhi {
            add(Severity::Warning, format!("range {lo} = {hi} = {vlo} has no width"));
        }
    }
    if m.KPUMAX == 0.0 || m.KPUMIN == 0.0 {
        add(
            Severity::Info,
            format!("slip range {} .. {} covers only one of driving and braking", m.KPUMIN, m.KPUMAX),
        );
    }
    for (key, v) in [
        ("LFZO", m.LFZO),
        ("LMUX", m.LMUX),
        ("LMUY", m.LMUY),
        ("LKX", m.LKX),
        ("LKY", m.LKY),
        ("LCX", m.LCX),
        ("LCY", m.LCY),
    ] {
        if v == 0.0 {
            add(Severity::Error, format!("scaling factor {key} = 0 zeroes or divides the model"));
        }
    }
    for (key, v) in [
        ("LHX", m.LHX),
        ("LVX", m.LVX),
        ("LHY", m.LHY),
        ("LVY", m.LVY),
        ("LRES", m.LRES),
        ("LVMX", m.LVMX),
    ] {
        if v == 0.0 {
            add(Severity::Info, format!("scaling factor {key} = 0 switches its shift off"));
        }
    }
}

/// The shape factors (C > 0, D != 0, E <= 1, K of the right sign, trail and combined-slip
/// factors) on a grid over the load, camber and pressure ranges, limits off so that nothing is
/// clipped: an error if a condition fails at the nominal point, else a warning.
fn shape_factors(mf: &MagicFormula, add: &mut dyn FnMut(Severity, String)) {
    let m = &mf.params;
    let positive_dims = m.FNOMIN > 0.0 && m.UNLOADED_RADIUS > 0.0 && m.NOMPRES > 0.0 && m.LFZO != 0.0;
    if positive_dims {
        let o = MfOptions {
            limits: false,
            ..MfOptions::default()
        };
        // (condition, kind, worst value, where): kind 0 = error if it fails at the nominal point,
        // else warning; kind 1 = always a warning (E <= 1 is clipped when limits are on; degenerate
        // combined-slip weights); kind 2 = information.
        let mut bad: Vec<(&'static str, u8, f64, String, bool)> = Vec::new();
        let mut note = |cond: bool, what: &'static str, kind: u8, value: f64, at: &str, nominal: bool| {
            if cond {
                return;
            }
            match bad.iter_mut().find(|b| b.0 == what) {
                Some(b) => b.4 |= nominal,
                None => bad.push((what, kind, value, at.to_string(), nominal)),
            }
        };
        for (op, nominal) in range_points(mf) {
            let at = format!("Fz = {:.0} N, gamma = {:.3} rad, p = {:.0} Pa", op.fz, op.gamma, op.p);
            point_conditions(m, &o, mf.version, &op, &mut |cond, what, kind, value| {
                note(cond, what, kind, value, &at, nominal)
            });
        }
        for (what, kind, value, at, nominal) in bad {
            let msg = format!("{what} fails: {value:.6e} at {at}");
            match (kind, nominal) {
                (0, true) => add(Severity::Error, format!("{msg} (and at the nominal point)")),
                (0, false) => add(
                    Severity::Warning,
                    format!("{msg}; holds at the nominal point, fails in part of the file's range"),
                ),
                (1, _) => add(
                    Severity::Warning,
                    if what.contains("<= 1") {
                        format!("{msg} (clipped to 1 when limits are on)")
                    } else {
                        msg
                    },
                ),
                _ => add(Severity::Info, msg),
            }
        }
    }
}

/// The points where the shape factors are checked: the nominal point, and 9 loads over
/// FZMIN..FZMAX (0.05 to 2 FNOMIN where the range is not set) by 5 inclinations over
/// CAMMIN..CAMMAX by 3 pressures over PRESMIN..PRESMAX (when the file states them, else NOMPRES),
/// each at slip angle and slip ratio +0.05 and -0.05 at LONGVL; `true` marks the nominal point.
/// The fitter holds the curvature factors to these same points.
pub fn range_points(mf: &MagicFormula) -> Vec<(OperatingPoint, bool)> {
    let m = &mf.params;
    let fz_lo = if m.FZMIN > 0.0 { m.FZMIN } else { 0.05 * m.FNOMIN };
    let fz_hi = if m.FZMAX > fz_lo { m.FZMAX } else { 2.0 * m.FNOMIN };
    let has_p_range = mf.present.contains(&"PRESMIN") && mf.present.contains(&"PRESMAX");
    let (p_lo, p_hi) = if has_p_range && m.PRESMIN > 0.0 && m.PRESMAX >= m.PRESMIN {
        (m.PRESMIN, m.PRESMAX)
    } else {
        (m.NOMPRES, m.NOMPRES)
    };
    let n_fz = 9;
    let mut points: Vec<(f64, f64, f64, bool)> = vec![(m.FNOMIN, 0.0, m.NOMPRES, true)];
    for i in 0..n_fz {
        let fz = fz_lo + (fz_hi - fz_lo) * i as f64 / (n_fz - 1) as f64;
        for gamma in grid(m.CAMMIN.min(m.CAMMAX), m.CAMMAX.max(m.CAMMIN), 5) {
            for p in grid(p_lo, p_hi, 3) {
                points.push((fz, gamma, p, false));
            }
        }
    }
    points
        .into_iter()
        .flat_map(|(fz, gamma, p, nominal)| {
            [-1.0, 1.0].map(|sgn| {
                (
                    OperatingPoint {
                        fz,
                        kappa: 0.05 * sgn,
                        alpha: 0.05 * sgn,
                        gamma,
                        phit: 0.0,
                        vx: m.LONGVL,
                        p,
                    },
                    nominal,
                )
            })
        })
        .collect()
}

/// Every shape condition at one operating point, told to `note(holds, what, kind, value)`.
fn point_conditions(
    m: &crate::params::MfParams,
    o: &MfOptions,
    version: MfVersion,
    op: &OperatingPoint,
    note: &mut dyn FnMut(bool, &'static str, u8, f64),
) {
    let pre = parse_inputs(m, o, &crate::solver::Inputs::from(op));
    let x = fx0::<f64>(m, o, &pre, 0.0, false, None);
    note(x.cx > 0.0, "Cx > 0 (PCX1 LCX)", 0, x.cx);
    note(x.dx != 0.0, "Dx != 0 (mux Fz, PDX1..)", 0, x.dx);
    note(
        x.dx >= 0.0,
        "Dx >= 0 (negative PDX1 convention: Fx is unaffected, as Bx changes sign too)",
        2,
        x.dx,
    );
    note(x.ex <= 1.0, "Ex <= 1 (PEX1..PEX4)", 1, x.ex);
    note(x.kxk > 0.0, "Kxk > 0 (PKX1..PKX3, PPX1, PPX2)", 0, x.kxk);
    let g_star = op.gamma;
    let y = fy0::<f64>(m, o, version, &pre, pre.alpha, g_star, false, None);
    note(y.cy > 0.0, "Cy > 0 (PCY1 LCY)", 0, y.cy);
    note(y.dy != 0.0, "Dy != 0 (muy Fz, PDY1..)", 0, y.dy);
    note(
        y.dy >= 0.0,
        "Dy >= 0 (negative PDY1 convention: Fy is unaffected, as By changes sign too)",
        2,
        y.dy,
    );
    note(y.ey <= 1.0, "Ey <= 1 (PEY1..PEY5)", 1, y.ey);
    note(y.kya < 0.0, "Kya < 0 in ISO-W (PKY1..PKY5, PPY1, PPY2)", 0, y.kya);
    let a_star = solver::alpha_star(o, &pre, pre.alpha);
    let (_, bt, ct, et) = trail_factors::<f64>(m, o, &pre, pre.fz, g_star, a_star, 1.0, None);
    note(bt > 0.0, "Bt > 0 (QBZ1..QBZ5)", 0, bt);
    note(ct > 0.0, "Ct > 0 (QCZ1)", 0, ct);
    note(et <= 1.0, "Et <= 1 (QEZ1..QEZ5)", 1, et);
    let (bxa, cxa, exa) = combined_x_factors::<f64>(m, o, &pre, g_star, None);
    note(bxa > 0.0, "Bxa > 0 (RBX1..RBX3; else no combined-slip reduction of Fx)", 1, bxa);
    note(cxa > 0.0, "Cxa > 0 (RCX1; else no combined-slip reduction of Fx)", 1, cxa);
    note(exa <= 1.0, "Exa <= 1 (REX1, REX2)", 1, exa);
    let (byk, cyk, eyk) = combined_y_factors::<f64>(m, o, &pre, a_star, g_star, None);
    note(byk > 0.0, "Byk > 0 (RBY1..RBY4; else no combined-slip reduction of Fy)", 1, byk);
    note(cyk > 0.0, "Cyk > 0 (RCY1; else no combined-slip reduction of Fy)", 1, cyk);
    note(eyk <= 1.0, "Eyk <= 1 (REY1, REY2)", 1, eyk);
}

/// The reader's warnings, and the important keys that were defaulted.
fn warnings_and_defaults(mf: &MagicFormula, add: &mut dyn FnMut(Severity, String)) {
    for w in &mf.warnings {
        add(Severity::Warning, w.clone());
    }
    for k in IMPORTANT {
        if mf.defaulted.contains(k) {
            add(
                Severity::Warning,
                format!(
                    "{k} is absent; the default {} is used",
                    crate::params::info(k).map(|i| i.default).unwrap_or(f64::NAN)
                ),
            );
        }
    }
    if !mf.defaulted.is_empty() {
        add(
            Severity::Info,
            format!("{} keys absent, defaults used: {}", mf.defaulted.len(), mf.defaulted.join(", ")),
        );
    }
}

fn grid(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..n).map(move |i| {
        if n == 1 || hi == lo {
            lo
        } else {
            lo + (hi - lo) * i as f64 / (n - 1) as f64
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    fn load(name: &str) -> MagicFormula {
        let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../tests/fixtures/tir")
            .join(name);
        MagicFormula::from_file(p).expect("fixture loads")
    }

    #[test]
    fn unstable_model_is_unusable_with_reasons() {
        let r = check(&load("simscape__Model_Unstable.tir"));
        assert!(!r.usable());
        let text = r.to_string();
        for needle in [
            "WIDTH = 0",
            "VERTICAL_STIFFNESS = 0",
            "Cx > 0",
            "Dx != 0",
            "Kxk > 0",
            "Bt > 0",
            "LONGITUDINAL_STIFFNESS = 0",
        ] {
            assert!(text.contains(needle), "missing '{needle}' in:\n{text}");
        }
    }

    #[test]
    fn mfeval_samples_pass() {
        for f in [
            "simscape__MagicFormula52_Paramerters.tir",
            "simscape__MagicFormula61_Paramerters.tir",
            "simscape__MagicFormula62_Paramerters.tir",
        ] {
            let r = check(&load(f));
            assert!(r.usable(), "{f}:\n{r}");
        }
        // The 5.2 sample's Ex exceeds 1 at high load: reported, but only as a warning.
        let r = check(&load("simscape__MagicFormula52_Paramerters.tir"));
        assert!(r.of(Severity::Warning).any(|f| f.message.starts_with("Ex <= 1")), "{r}");
    }

    #[test]
    fn defaulted_keys_are_listed() {
        let r = check(&load("simscape__MagicFormula52_Paramerters.tir"));
        assert!(r.defaulted.contains(&"NOMPRES"));
        assert!(r.to_string().contains("NOMPRES is absent"));
    }
}

#[cfg(test)]
mod core_tests {
    /// `tir check` warns about every key the evaluating commands refuse to default.
    #[test]
    fn every_core_key_is_an_important_one() {
        for k in super::CORE {
            assert!(super::IMPORTANT.contains(&k), "{k}");
        }
    }
}
