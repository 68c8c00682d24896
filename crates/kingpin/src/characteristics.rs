//! `analyze` and `compare`: the characteristics of tyres on the same sweeps (peaks,
//! stiffnesses, sensitivities, trail), the differences to the first, the ranking by weighted
//! criteria, and their JSON, text and reports.

use crate::error::{bail, Context, Result};
use crate::report::tyre::{at_load, rank, ranking_section, sections, Criterion, Ranked};
use crate::tyre::{Curve, FromData};
use kingpin_analysis::characteristics::{characteristics, Characteristics, Spec};
use kingpin_report::Report;
use kingpin_tire::TireModel;
use serde_json::{json, Value};
use std::path::PathBuf;

const DEG: f64 = 180.0 / std::f64::consts::PI;

/// Picks one number out of a load summary.
type Pick = fn(&kingpin_analysis::characteristics::LoadSummary) -> f64;

/// The sweeps of `analyze` and `compare`.
// the unit brackets ([N], [kPa]) of the docs are clap help text, not links
#[allow(rustdoc::broken_intra_doc_links)]
#[derive(Clone, Debug, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct SweepOptions {
    /// Loads [N], comma-separated (default: 0.25 to 1.5 x the first tyre's nominal load, six).
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ','))]
    pub loads: Vec<f64>,
    /// Inflation pressure [kPa] (default: each tyre's own).
    #[cfg_attr(feature = "clap", arg(long))]
    pub pressure_kpa: Option<f64>,
    /// Inclination [deg].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = SweepOptions::default().inclination_deg, allow_negative_numbers = true))]
    pub inclination_deg: f64,
    /// Speed [km/h] (default: the first tyre's nominal speed).
    #[cfg_attr(feature = "clap", arg(long))]
    pub speed_kph: Option<f64>,
    /// Largest slip angle of the lateral sweeps [deg].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = SweepOptions::default().alpha_max_deg))]
    pub alpha_max_deg: f64,
    /// Largest slip ratio of the longitudinal sweeps [-].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = SweepOptions::default().kappa_max))]
    pub kappa_max: f64,
    /// For test-data inputs: the per-sweep curve the tyre is made of (magic: the basic Magic
    /// Formula curve of each sweep; poly: Swamy et al.'s (2020) polynomial of --order).
    #[cfg_attr(feature = "clap", arg(long, value_enum, default_value_t = SweepOptions::default().curve))]
    pub curve: Curve,
    /// Polynomial order with --curve poly [-].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = SweepOptions::default().order))]
    pub order: usize,
    /// Sign convention of test-data inputs (default: SAE for .dat/.mat, ISO-W otherwise;
    /// property files are ISO-W). The fix when a tyre of the data and a property file fitted
    /// by another tool are mirrored against each other.
    #[cfg_attr(feature = "clap", arg(long))]
    pub convention: Option<kingpin_tire::axes::Convention>,
    /// A property file made in another convention's signs, as FILE=CONVENTION (sae: a file
    /// fitted to TTC data by a tool that turned only the load round), read back into ISO-W;
    /// repeatable.
    #[cfg_attr(feature = "clap", arg(long, value_name = "FILE=CONVENTION"))]
    pub read_as: Vec<String>,
}

impl Default for SweepOptions {
    fn default() -> Self {
        SweepOptions {
            loads: Vec::new(),
            pressure_kpa: None,
            inclination_deg: 0.0,
            speed_kph: None,
            alpha_max_deg: 15.0,
            kappa_max: 0.3,
            curve: Curve::Magic,
            order: 7,
            convention: None,
            read_as: Vec::new(),
        }
    }
}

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

/// The sweep specification the options ask for, around the first tyre's defaults.
pub fn spec(a: &SweepOptions, first: &dyn TireModel) -> Result<Spec> {
    let mut s = Spec::for_model(first);
    if !a.loads.is_empty() {
        if let Some(bad) = a.loads.iter().find(|l| !(l.is_finite() && **l > 0.0)) {
            bail!("--loads must be positive loads in N, got {bad}");
        }
        s.loads.clone_from(&a.loads);
    }
    if let Some(p) = a.pressure_kpa {
        if !(p.is_finite() && p > 0.0) {
            bail!("--pressure-kpa must be a positive pressure, got {p}");
        }
        s.pressure = p * 1e3;
    }
    if !a.inclination_deg.is_finite() || a.inclination_deg.abs() > 30.0 {
        bail!("--inclination-deg must be within +-30 deg, got {}", a.inclination_deg);
    }
    s.inclination = a.inclination_deg / DEG;
    if let Some(v) = a.speed_kph {
        if !(v.is_finite() && v > 0.0) {
            bail!("--speed-kph must be a positive speed, got {v}");
        }
        s.speed = v / 3.6;
    }
    if !(a.alpha_max_deg > 0.5 && a.alpha_max_deg <= 80.0) {
        bail!("--alpha-max-deg must be in (0.5, 80], got {}", a.alpha_max_deg);
    }
    s.alpha_max = a.alpha_max_deg / DEG;
    if !(a.kappa_max > 0.005 && a.kappa_max <= 1.0) {
        bail!("--kappa-max must be in (0.005, 1], got {}", a.kappa_max);
    }
    s.kappa_max = a.kappa_max;
    Ok(s)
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
                let tir = [&files[i], &files[0]]
                    .into_iter()
                    .find(|f| crate::tyre::is_model_file(f) && read_as[files.iter().position(|g| g == *f).unwrap_or(0)].is_none());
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

/// The convention `--read-as FILE=CONVENTION` gives each of `files` (None: ISO-W as read).
fn read_as(specs: &[String], files: &[PathBuf]) -> Result<Vec<Option<kingpin_tire::axes::Convention>>> {
    let mut out = vec![None; files.len()];
    for s in specs {
        let Some((f, c)) = s.rsplit_once('=') else {
            bail!("--read-as takes FILE=CONVENTION (e.g. other.tir=sae), got '{s}'");
        };
        let c: kingpin_tire::axes::Convention = match c.parse() {
            Ok(c) => c,
            Err(e) => bail!("--read-as {s}: {e}"),
        };
        let Some(i) = files.iter().position(|p| p.as_os_str() == f) else {
            bail!("--read-as {s}: {f} is none of the tyres given");
        };
        out[i] = Some(c);
    }
    Ok(out)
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
fn beyond_each_other(chars: &[Characteristics], load: f64) -> Vec<String> {
    let at: Vec<_> = chars.iter().map(|c| crate::report::tyre::at_load(c, load)).collect();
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

/// The table `kingpin analyze` prints for one tyre.
pub fn table_text(c: &Characteristics) -> String {
    let mut out = String::new();
    outln!(out, "{}", c.name);
    outln!(
        out,
        "  {:>8} {:>9} {:>7} {:>6} {:>9} {:>8} {:>8} {:>8} {:>7} {:>7} {:>9} {:>6}",
        "Fz N",
        "Fy pk N",
        "a pk °",
        "mu_y",
        "Ca N/°",
        "Ca/Fz",
        "Cg N/°",
        "Mz pk Nm",
        "aMz °",
        "t0 mm",
        "Fx pk N",
        "mu_x"
    );
    for l in &c.loads {
        outln!(
            out,
            "  {:>8.0} {:>9.1} {:>7.2} {:>6.3} {:>9.1} {:>8.4} {:>8.2} {:>8.2} {:>7.2} {:>7.2} {:>9.1} {:>6.3}{}",
            l.load,
            l.fy_peak,
            l.alpha_fy_peak * DEG,
            l.mu_y,
            l.cornering_stiffness / DEG,
            l.cornering_coefficient / DEG,
            l.camber_stiffness / DEG,
            l.mz_peak,
            l.alpha_mz_peak * DEG,
            l.trail_zero * 1e3,
            l.fx_peak,
            l.mu_x,
            match (l.fy_peak_inside, l.alpha_range < c.spec.alpha_max) {
                (true, _) => String::new(),
                (false, true) => format!(
                    "  (peak beyond the data: Fy still rising at {:.2}°, the model's ALPMAX)",
                    l.alpha_range.to_degrees()
                ),
                (false, false) => "  (Fy still rising at alpha max)".to_string(),
            }
        );
    }
    outln!(
        out,
        "  load sensitivity d(mu_y)/dFz = {:.4} 1/kN (R^2 {:.4}); energy to peak at the middle load {:.1} N deg",
        c.load_sensitivity_y.slope * 1e3,
        c.load_sensitivity_y.r2,
        c.loads.get(c.loads.len() / 2).map_or(f64::NAN, |l| l.energy_to_peak * DEG)
    );
    for (measured, what) in [
        (c.longitudinal_measured(), "Fx pk and mu_x (the longitudinal family)"),
        (c.aligning_measured(), "Mz pk, aMz and t0 (the aligning moment)"),
    ] {
        if !measured {
            outln!(
                out,
                "  {what}: NOT fitted to data, Magic Formula default coefficients (the file's [KINGPIN_PROVENANCE] block)"
            );
        }
    }
    out
}

/// The characteristics without the dense curves (key numbers, load sensitivity, conditions).
pub fn summary_json(c: &Characteristics) -> serde_json::Value {
    json!({
        "name": c.name,
        "loads": c.loads,
        "load_sensitivity_y": c.load_sensitivity_y,
        "load_sensitivity_x": c.load_sensitivity_x,
        "sources": c.sources,
    })
}

/// The report's inputs table.
pub fn inputs(files: &[PathBuf], s: &Spec) -> Vec<(String, String)> {
    let mut v: Vec<(String, String)> = files
        .iter()
        .enumerate()
        .map(|(i, f)| (format!("tyre {}", i + 1), f.display().to_string()))
        .collect();
    v.push((
        "loads [N]".into(),
        s.loads.iter().map(|l| format!("{l:.0}")).collect::<Vec<_>>().join(", "),
    ));
    v.push((
        "pressure".into(),
        if s.pressure > 0.0 {
            format!("{:.1} kPa", s.pressure / 1e3)
        } else {
            "each tyre's own".into()
        },
    ));
    v.push(("inclination".into(), format!("{:.2} deg", s.inclination * DEG)));
    v.push(("speed".into(), format!("{:.1} km/h", s.speed * 3.6)));
    v.push((
        "sweeps".into(),
        format!(
            "alpha to {:.1} deg, kappa to {:.2}, {} points a side",
            s.alpha_max * DEG,
            s.kappa_max,
            s.points
        ),
    ));
    v
}

/// The ranking weights from NAME=WEIGHT texts (criteria not named keep their default).
pub fn weights(specs: &[String]) -> Result<Vec<(Criterion, f64)>> {
    let mut w: Vec<(Criterion, f64)> = Criterion::ALL.iter().map(|c| (*c, c.default_weight())).collect();
    for s in specs {
        let (k, v) = s.split_once('=').with_context(|| format!("--weights: '{s}' is not NAME=WEIGHT"))?;
        let c = Criterion::from_key(k.trim()).with_context(|| {
            format!(
                "--weights: unknown criterion '{k}' (known: {})",
                Criterion::ALL.iter().map(|c| c.key()).collect::<Vec<_>>().join(", ")
            )
        })?;
        let x: f64 = v
            .trim()
            .parse()
            .ok()
            .filter(|x: &f64| x.is_finite())
            .with_context(|| format!("--weights: '{v}' is not a number"))?;
        if let Some(e) = w.iter_mut().find(|(k, _)| *k == c) {
            e.1 = x;
        }
    }
    if w.iter().all(|(_, x)| *x == 0.0) {
        bail!("--weights: every weight is zero");
    }
    Ok(w)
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

    /// `kingpin analyze --json`.
    pub fn to_json(&self) -> Value {
        json!({
            "spec": self.spec,
            "tyres": self.tyres.iter().map(summary_json).collect::<Vec<_>>(),
            "warnings": self.warnings,
        })
    }

    /// The tables `kingpin analyze` prints.
    pub fn text(&self) -> String {
        self.tyres.iter().map(table_text).collect()
    }

    /// The HTML report.
    pub fn report(&self) -> Report {
        let chars = &self.tyres;
        Report {
            title: if chars.len() == 1 {
                format!("Tyre characteristics: {}", chars[0].name)
            } else {
                format!("Tyre characteristics: {} tyres", chars.len())
            },
            subtitle: "Swamy et al.'s (2020) reading of a tyre: grip, stiffness, load and camber sensitivity, aligning moment, trail"
                .into(),
            inputs: inputs(&self.files, &self.spec),
            sections: warnings_section(&self.warnings).into_iter().chain(sections(chars)).collect(),
        }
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

    /// `kingpin compare --json`.
    pub fn to_json(&self) -> Value {
        let w = &self.weights;
        json!({
            "spec": self.analysis.spec,
            "reference_load_n": self.load,
            "weights": w.iter().map(|(c, x)| (c.key(), *x)).collect::<std::collections::BTreeMap<_, _>>(),
            "tyres": self.analysis.tyres.iter().map(summary_json).collect::<Vec<_>>(),
            "warnings": self.analysis.warnings,
            "ranking": self.ranked.iter().map(|r| json!({
                "index": r.index,
                "name": r.name,
                "score": r.score,
                "tied_with_above": r.tied_with_above,
                "values": r.values.iter().map(|(c, v)| (c.key(), *v)).collect::<std::collections::BTreeMap<_, _>>(),
                "contributions": r.contributions.iter().map(|(c, w, p)| json!({"criterion": c.key(), "weight": w, "contribution": p})).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
            "tie": crate::report::tyre::tie_note(&self.ranked),
        })
    }

    /// The tables `kingpin compare` prints.
    pub fn text(&self) -> Result<String> {
        let mut out = String::new();
        let chars = &self.analysis.tyres;
        let (load, w, ranked) = (self.load, &self.weights, &self.ranked);
        let at: Vec<_> = chars.iter().map(|c| at_load(c, load)).collect();
        let Some(b) = at[0] else {
            bail!("no load to compare at");
        };
        outln!(out, "at Fz = {:.0} N (differences to {}):", b.load, chars[0].name);
        let rows: [(&str, Pick); 7] = [
            ("peak Fy [N]", |l| l.fy_peak),
            ("mu_y [-]", |l| l.mu_y),
            ("alpha at peak [deg]", |l| l.alpha_fy_peak * DEG),
            ("C_alpha [N/deg]", |l| l.cornering_stiffness / DEG),
            ("camber stiffness [N/deg]", |l| l.camber_stiffness / DEG),
            ("Mz peak [N m]", |l| l.mz_peak),
            ("energy to peak [N deg]", |l| l.energy_to_peak * DEG),
        ];
        for (name, f) in rows {
            let base = f(b);
            let cells: Vec<String> = at
                .iter()
                .enumerate()
                .map(|(i, l)| {
                    let v = l.map_or(f64::NAN, f);
                    if i == 0 || base == 0.0 {
                        format!("{v:>10.3}")
                    } else {
                        format!("{v:>10.3} ({:+.1} %)", 100.0 * (v - base) / base.abs())
                    }
                })
                .collect();
            outln!(out, "  {name:<26}{}", cells.join("  "));
        }
        outln!(
            out,
            "ranking (weights {}):",
            w.iter().map(|(c, x)| format!("{}={x}", c.key())).collect::<Vec<_>>().join(", ")
        );
        for (i, r) in ranked.iter().enumerate() {
            if r.not_a_number.is_empty() {
                let parts: Vec<String> = r.contributions.iter().map(|(c, _, p)| format!("{} {p:.4}", c.key())).collect();
                outln!(
                    out,
                    "  {}. {}  score {:.4}{}  ({})",
                    i + 1,
                    r.name,
                    r.score,
                    if r.tied_with_above { " (tie)" } else { "" },
                    parts.join(" + ")
                );
            } else {
                outln!(out, "  -. {}  not ranked: {} not a number at this load", r.name, r.missing());
            }
        }
        if let Some(t) = crate::report::tyre::tie_note(ranked) {
            outln!(out, "  {t}");
        }
        Ok(out)
    }

    /// The HTML report.
    pub fn report(&self) -> Report {
        let chars = &self.analysis.tyres;
        let mut secs: Vec<_> = warnings_section(&self.analysis.warnings).into_iter().collect();
        secs.push(ranking_section(&self.ranked, self.load, &self.weights));
        secs.extend(sections(chars));
        Report {
            title: format!(
                "Tyre comparison: {}",
                chars.iter().map(|c| c.name.clone()).collect::<Vec<_>>().join(" vs ")
            ),
            subtitle: "The same characteristics on the same axes; differences to the first tyre; ranking by weighted criteria".into(),
            inputs: inputs(&self.analysis.files, &self.analysis.spec),
            sections: secs,
        }
    }
}

/// The warnings as the report's first section (none without warnings).
fn warnings_section(warnings: &[String]) -> Option<kingpin_report::Section> {
    (!warnings.is_empty()).then(|| kingpin_report::Section {
        title: "Warnings".into(),
        text: warnings.to_vec(),
        ..kingpin_report::Section::default()
    })
}
