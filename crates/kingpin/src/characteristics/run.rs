//! The runs: the characteristics of tyres on the same sweeps, the differences and the ranking, with what the pair says of itself (mirrored, beyond the other's range).

use super::rank::*;
use super::spec::*;
use crate::error::{bail, Context, Result};
use crate::tyre::FromData;
use kingpin_analysis::characteristics::{characteristics, Characteristics, Spec};
use kingpin_tire::TireModel;
use std::path::PathBuf;

/// The loads far outside what a tyre was made for (its file's FZMIN..FZMAX) or measured at (a
/// tyre of test data): below half the low end or above 1.5 times the high end.
pub fn outside_loads(m: &crate::tyre::Loaded, loads: &[f64]) -> Option<String> {
    let (range, what) = match (m.model.validity(), &m.measured_loads) {
        (Some(v), _) => (v.load, "its FZMIN..FZMAX"),
        (None, Some(l)) if !l.is_empty() => (
            (
                l.iter().copied().fold(f64::INFINITY, f64::min),
                l.iter().copied().fold(0.0, f64::max),
            ),
            "its measured loads",
        ),
        _ => return None,
    };
    let far: Vec<String> = loads
        .iter()
        .filter(|l| **l > 1.5 * range.1 || (range.0 > 0.0 && **l < 0.5 * range.0))
        .map(|l| format!("{l:.0}"))
        .collect();
    (!far.is_empty()).then(|| {
        format!(
            "{}: loads {} N lie far outside {what} ({:.0} to {:.0} N): its numbers there are extrapolated",
            m.model.name(),
            far.join(", "),
            range.0,
            range.1
        )
    })
}

/// The characteristics of the tyres in `files` on the same sweeps, with the sweep
/// specification and the first tyre's nominal load. A `reference` load (compare's `--load`) is
/// added to the swept loads, so that the ranking is at that load and not at the nearest swept
/// one, and is checked against each tyre's range like the others.
pub fn compute(
    files: &[PathBuf],
    a: &SweepOptions,
    reference: Option<f64>,
    checks: crate::tyre::Checks,
) -> Result<(Spec, Vec<Characteristics>, f64, Vec<String>)> {
    let from = FromData {
        curve: a.curve,
        order: a.order,
        pressure: a.pressure_kpa.map(|p| p * 1e3),
        inclination: a.inclination_deg / DEG,
        convention: a.convention,
    };
    let read_as = read_as(&a.read_as, files)?;
    let models: Vec<crate::tyre::Loaded> = files
        .iter()
        .zip(&read_as)
        .map(|(f, c)| {
            let mut m = crate::tyre::load(f, &from, checks)?;
            if let Some(c) = c {
                if !crate::tyre::is_model_file(f) {
                    bail!("--read-as {}: a property file's signs; test data takes --convention", f.display());
                }
                m.model = Box::new(kingpin_tire::ReadAs {
                    inner: m.model,
                    convention: *c,
                });
            }
            Ok(m)
        })
        .collect::<Result<_>>()?;
    let mut s = spec(a, models[0].model.as_ref())?;
    if a.loads.is_empty() {
        // a tyre of test data first: its measured loads
        if let Some(l) = &models[0].measured_loads {
            s.loads.clone_from(l);
        }
    }
    if let Some(r) = reference {
        if !s.loads.iter().any(|l| (l - r).abs() <= 1e-9 * r) {
            s.loads.push(r);
            s.loads.sort_by(f64::total_cmp);
        }
    }
    let chars = models
        .iter()
        .zip(files)
        .map(|(m, f)| characteristics(m.model.as_ref(), &s).with_context(|| format!("{}: characteristics", f.display())))
        .collect::<Result<Vec<_>>>()?;
    let mut warnings: Vec<String> = models.iter().flat_map(|m| m.warnings.iter().cloned()).collect();
    for m in &models {
        warnings.extend(outside_loads(m, &s.loads));
    }
    for c in &chars {
        warnings.extend(c.implausible());
    }
    if models.len() > 1 {
        let load = reference.unwrap_or_else(|| models[0].model.nominal_load());
        let p = a.pressure_kpa.map_or(0.0, |p| p * 1e3);
        let zero: Vec<Option<ZeroSlip>> = models
            .iter()
            .map(|m| zero_slip(m.model.as_ref(), load, s.inclination, s.speed, p))
            .collect();
        for (i, m) in models.iter().enumerate().skip(1) {
            if let (Some(a0), Some(ai)) = (zero[0], zero[i]) {
                // the property file of the pair not already read in other signs, this one first
                let tir = [i, 0]
                    .into_iter()
                    .find(|&k| crate::tyre::is_model_file(&files[k]) && read_as[k].is_none())
                    .map(|k| &files[k]);
                let fix = match tir {
                    Some(f) => format!(
                        "if {} was fitted that way, read it with --read-as {}=sae; test data is read with the --convention it was written in",
                        f.display(),
                        f.display()
                    ),
                    None => "read each test-data file with the --convention it was written in".to_string(),
                };
                warnings.extend(mirrored(&models[0].model.name(), &a0, &m.model.name(), &ai, load, &fix));
            }
        }
        warnings.extend(beyond_each_other(&chars, load));
    }
    Ok((s, chars, models[0].model.nominal_load(), warnings))
}

/// A tyre at zero slip: what tells a mirrored pair apart.
#[derive(Clone, Copy, Debug)]
pub struct ZeroSlip {
    /// Lateral force at zero slip angle \[N\].
    pub fy: f64,
    /// Aligning moment at zero slip angle \[N m\].
    pub mz: f64,
    /// Camber stiffness dFy/dgamma \[N/rad\].
    pub camber_stiffness: f64,
    /// Cornering stiffness -dFy/dalpha \[N/rad\].
    pub cornering_stiffness: f64,
}

/// `model` at zero slip, load `fz`, inclination `gamma`, speed `vx`, pressure `p` (0: its own);
/// None where it gives no numbers there.
pub fn zero_slip(model: &dyn TireModel, fz: f64, gamma: f64, vx: f64, p: f64) -> Option<ZeroSlip> {
    let d = 0.5f64.to_radians();
    let at = |alpha: f64, g: f64| {
        model
            .evaluate(&kingpin_tire::OperatingPoint {
                fz,
                alpha,
                gamma: g,
                vx,
                p,
                ..Default::default()
            })
            .ok()
    };
    let z = at(0.0, gamma)?;
    let (gp, gm) = (at(0.0, gamma + d)?, at(0.0, gamma - d)?);
    let (ap, am) = (at(d, gamma)?, at(-d, gamma)?);
    let out = ZeroSlip {
        fy: z.fy,
        mz: z.mz,
        camber_stiffness: (gp.fy - gm.fy) / (2.0 * d),
        cornering_stiffness: -(ap.fy - am.fy) / (2.0 * d),
    };
    [out.fy, out.mz, out.camber_stiffness, out.cornering_stiffness]
        .iter()
        .all(|v| v.is_finite())
        .then_some(out)
}

/// The warning when `b` looks mirrored against `a` (the y axis of one read the other way: a
/// file fitted by a tool that took SAE data as ISO-W, or the other side's tyre): the cornering
/// stiffness of the same sign, but at least two of the camber stiffness, Fy and Mz at zero slip
/// of opposite sign, each beyond what noise or a small offset gives (1 % of the cornering
/// stiffness, 0.5 % of the load as force, 0.01 % of the load times 1 m as moment).
/// `fix` names the cure (the `--read-as` or `--convention` to give).
pub fn mirrored(a_name: &str, a: &ZeroSlip, b_name: &str, b: &ZeroSlip, load: f64, fix: &str) -> Option<String> {
    if a.cornering_stiffness.signum() != b.cornering_stiffness.signum() {
        return None;
    }
    let c = a.cornering_stiffness.abs().min(b.cornering_stiffness.abs());
    let opposite = |x: f64, y: f64, floor: f64| x.abs() > floor && y.abs() > floor && x.signum() != y.signum();
    let mut said = Vec::new();
    if opposite(a.camber_stiffness, b.camber_stiffness, 0.01 * c) {
        said.push(format!(
            "camber stiffness {:+.1} against {:+.1} N/deg",
            a.camber_stiffness / DEG,
            b.camber_stiffness / DEG
        ));
    }
    if opposite(a.fy, b.fy, 0.005 * load) {
        said.push(format!("Fy at zero slip {:+.1} against {:+.1} N", a.fy, b.fy));
    }
    if opposite(a.mz, b.mz, 1e-4 * load) {
        said.push(format!("Mz at zero slip {:+.2} against {:+.2} N m", a.mz, b.mz));
    }
    (said.len() >= 2).then(|| {
        format!(
            "{b_name} looks mirrored against {a_name} at Fz = {load:.0} N ({}): one of them reads the lateral axis the other way (a property file a tool fitted to SAE test data turning only the load round), so its camber and offset differences are sign errors, not tyre differences; {fix}",
            said.join("; ")
        )
    })
}

/// Where a tyre's peak lateral or driving force at `load` lies beyond another tyre's slip range:
/// the other's grip there is unknown, so a difference in peak grip credits the first with what
/// the second was not tested (or modelled) to.
pub(super) fn beyond_each_other(chars: &[Characteristics], load: f64) -> Vec<String> {
    let at: Vec<_> = chars.iter().map(|c| at_load(c, load)).collect();
    let mut out = Vec::new();
    for (i, ci) in chars.iter().enumerate() {
        for (j, cj) in chars.iter().enumerate() {
            let (Some(li), Some(lj)) = (at[i], at[j]) else { continue };
            if i == j {
                continue;
            }
            if li.fy_peak_inside && li.alpha_fy_peak > lj.alpha_range * (1.0 + 1e-6) {
                out.push(format!(
                    "{}: its peak Fy at {:.0} N lies at {:.2} deg, beyond {}'s slip range ({:.2} deg): {}'s grip there is not known, so a peak-grip difference between them compares a peak with a lower bound",
                    ci.name,
                    li.load,
                    li.alpha_fy_peak * DEG,
                    cj.name,
                    lj.alpha_range * DEG,
                    cj.name
                ));
            }
            if li.fx_peak_inside && li.kappa_fx_peak > lj.kappa_range * (1.0 + 1e-6) {
                out.push(format!(
                    "{}: its peak Fx at {:.0} N lies at slip ratio {:.3}, beyond {}'s range ({:.3}): {}'s grip there is not known, so a peak-grip difference between them compares a peak with a lower bound",
                    ci.name,
                    li.load,
                    li.kappa_fx_peak,
                    cj.name,
                    lj.kappa_range,
                    cj.name
                ));
            }
        }
    }
    out
}

/// `kingpin analyze`: the characteristics of each tyre.
pub struct Analysis {
    /// The files.
    pub files: Vec<PathBuf>,
    /// The sweeps.
    pub spec: Spec,
    /// Each tyre's characteristics.
    pub tyres: Vec<Characteristics>,
    /// The tyre files' warnings.
    pub warnings: Vec<String>,
}

impl Analysis {
    /// Compute (see [`compute`]).
    pub fn run(files: &[PathBuf], sweep: &SweepOptions, checks: crate::tyre::Checks) -> Result<Analysis> {
        let (spec, tyres, _, warnings) = compute(files, sweep, None, checks)?;
        Ok(Analysis {
            files: files.to_vec(),
            spec,
            tyres,
            warnings,
        })
    }
}

/// `kingpin compare`: characteristics, differences to the first tyre, ranking.
pub struct Comparison {
    /// The tyres' characteristics.
    pub analysis: Analysis,
    /// The reference load of the ranking and the differences \[N\].
    pub load: f64,
    /// The ranking weights.
    pub weights: Vec<(Criterion, f64)>,
    /// The tyres, best first.
    pub ranked: Vec<Ranked>,
}

impl Comparison {
    /// Compare `files` at `load` (default: the first tyre's nominal load) by `weights`.
    pub fn run(
        files: &[PathBuf],
        sweep: &SweepOptions,
        weights: Vec<(Criterion, f64)>,
        load: Option<f64>,
        checks: crate::tyre::Checks,
    ) -> Result<Comparison> {
        if let Some(l) = load {
            if !(l.is_finite() && l > 0.0) {
                bail!("--load must be a positive load in N, got {l}");
            }
        }
        let (spec, tyres, nominal, mut warnings) = compute(files, sweep, load, checks)?;
        let load = load.unwrap_or(nominal);
        let ranked = rank(&tyres, load, &weights);
        for r in ranked.iter().filter(|r| !r.not_a_number.is_empty()) {
            warnings.push(format!(
                "{} is not ranked: {} not a number at Fz = {load:.0} N",
                r.name,
                r.missing()
            ));
        }
        Ok(Comparison {
            analysis: Analysis {
                files: files.to_vec(),
                spec,
                tyres,
                warnings,
            },
            load,
            weights,
            ranked,
        })
    }
}

/// The warnings as the report's first section (none without warnings).
pub(super) fn warnings_section(warnings: &[String]) -> Option<kingpin_report::Section> {
    (!warnings.is_empty()).then(|| kingpin_report::Section {
        title: "Warnings".into(),
        text: warnings.to_vec(),
        ..kingpin_report::Section::default()
    })
}
