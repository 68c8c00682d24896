//! `kingpin analyze` and `kingpin compare`: tyre characteristics, key numbers, ranking, report.

use anyhow::{bail, Context, Result};
use clap::Args;
use kingpin_report::tyre::{rank, ranking_section, sections, Criterion};
use kingpin_report::Report;
use kingpin_tire::characteristics::{characteristics, Characteristics, Spec};
use kingpin_tire::TireModel;
use serde_json::json;
use std::path::PathBuf;

const DEG: f64 = 180.0 / std::f64::consts::PI;

/// Picks one number out of a load summary.
type Pick = fn(&kingpin_tire::characteristics::LoadSummary) -> f64;

#[derive(Args)]
pub struct SweepArgs {
    /// Loads [N], comma-separated (default: 0.25 to 1.5 x the first tyre's nominal load, six).
    #[arg(long, value_delimiter = ',')]
    pub loads: Vec<f64>,
    /// Inflation pressure [kPa] (default: each tyre's own).
    #[arg(long)]
    pub pressure_kpa: Option<f64>,
    /// Inclination [deg].
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub inclination_deg: f64,
    /// Speed [km/h] (default: the first tyre's nominal speed).
    #[arg(long)]
    pub speed_kph: Option<f64>,
    /// Largest slip angle of the lateral sweeps [deg].
    #[arg(long, default_value_t = 15.0)]
    pub alpha_max_deg: f64,
    /// Largest slip ratio of the longitudinal sweeps [-].
    #[arg(long, default_value_t = 0.3)]
    pub kappa_max: f64,
    /// For test-data inputs: the per-sweep curve the tyre is made of (magic: the basic Magic
    /// Formula curve of each sweep; poly: seed 001's polynomial of --order).
    #[arg(long, value_enum, default_value_t = CurveArg::Magic)]
    pub curve: CurveArg,
    /// Polynomial order with --curve poly.
    #[arg(long, default_value_t = 7)]
    pub order: usize,
}

/// The per-sweep curve of a tyre made from test data.
#[derive(Clone, Copy, PartialEq, Eq, Debug, clap::ValueEnum)]
pub enum CurveArg {
    /// The basic Magic Formula curve of each sweep.
    Magic,
    /// A polynomial of --order per sweep.
    Poly,
}

#[derive(Args)]
pub struct AnalyzeArgs {
    /// Property files (.tir).
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    #[command(flatten)]
    pub sweep: SweepArgs,
    /// Print the characteristics as JSON on standard output instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Write an HTML report (index.html, each chart as SVG and CSV) into this folder.
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// With --report: each chart as PNG too.
    #[arg(long, requires = "report")]
    pub png: bool,
}

#[derive(Args)]
pub struct CompareArgs {
    /// Property files (.tir), two or more; differences are to the first.
    #[arg(required = true, num_args = 2..)]
    pub files: Vec<PathBuf>,
    #[command(flatten)]
    pub sweep: SweepArgs,
    /// Weights of the ranking criteria, e.g. grip=2,stiffness=1,load-sensitivity=1,camber=0.5,progressive=0
    /// (criteria not named keep their default; a negative weight prefers the low end).
    #[arg(long, value_delimiter = ',')]
    pub weights: Vec<String>,
    /// Reference load of the ranking and the difference table [N] (default: the first tyre's nominal load).
    #[arg(long)]
    pub load: Option<f64>,
    /// Print the comparison as JSON on standard output instead of the tables.
    #[arg(long)]
    pub json: bool,
    /// Write an HTML report into this folder.
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// With --report: each chart as PNG too.
    #[arg(long, requires = "report")]
    pub png: bool,
}

/// A `.tir` file is a Magic Formula tyre; any other file is test data, made into a tyre of its
/// per-sweep curves at the condition asked (nearest pressure and inclination).
/// Each model with, for a tyre of test data, its measured load levels.
type Loaded = (Box<dyn TireModel>, Option<Vec<f64>>);

fn load_models(files: &[PathBuf], a: &SweepArgs) -> Result<Vec<Loaded>> {
    files
        .iter()
        .map(|f| -> Result<Loaded> {
            // a property file or a physical (brush) tyre; anything else is test data
            if f.extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("tir") || e.eq_ignore_ascii_case("toml"))
            {
                return Ok((crate::steer::load_tyre(f)?, None));
            }
            let run = crate::data::read(f, &crate::DataIn::default())?;
            let seg = kingpin_data::segment::segment(&run, &kingpin_data::segment::SegmentOptions::default());
            let (choice, order) = match a.curve {
                CurveArg::Magic => (kingpin_fit::sweep::CurveChoice::Magic, None),
                CurveArg::Poly => {
                    if !(1..=15).contains(&a.order) {
                        bail!("--order must be 1 to 15, got {}", a.order);
                    }
                    (kingpin_fit::sweep::CurveChoice::Poly, Some(a.order))
                }
            };
            let fits = kingpin_fit::sweep::fit_sweeps(&run, &seg, order, false);
            let radius = kingpin_fit::mf::unloaded_radius_from_data(&[&run]).unwrap_or(0.25);
            let name = f
                .file_name()
                .map_or_else(|| f.display().to_string(), |n| n.to_string_lossy().into_owned());
            let t = kingpin_fit::sweep::SweepTire::from_sweeps(
                &name,
                &fits,
                &seg,
                choice,
                a.pressure_kpa.map(|p| p * 1e3),
                Some(a.inclination_deg / DEG),
                radius,
            )
            .with_context(|| {
                format!(
                    "{}: no slip-angle sweeps at the condition asked (pressure {}, inclination {} deg)",
                    f.display(),
                    a.pressure_kpa.map_or("the median".into(), |p| format!("{p} kPa")),
                    a.inclination_deg
                )
            })?;
            let loads = t.loads();
            Ok((Box::new(t), Some(loads)))
        })
        .collect()
}

fn spec(a: &SweepArgs, first: &dyn TireModel) -> Result<Spec> {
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

fn compute(files: &[PathBuf], a: &SweepArgs) -> Result<(Spec, Vec<Characteristics>, f64)> {
    let models = load_models(files, a)?;
    let mut s = spec(a, models[0].0.as_ref())?;
    if a.loads.is_empty() {
        // a tyre of test data first: its measured loads
        if let Some(l) = &models[0].1 {
            s.loads.clone_from(l);
        }
    }
    let chars = models
        .iter()
        .zip(files)
        .map(|((m, _), f)| characteristics(m.as_ref(), &s).with_context(|| format!("{}: characteristics", f.display())))
        .collect::<Result<Vec<_>>>()?;
    Ok((s, chars, models[0].0.nominal_load()))
}

fn print_table(c: &Characteristics) {
    println!("{}", c.name);
    println!(
        "  {:>8} {:>9} {:>7} {:>6} {:>9} {:>8} {:>8} {:>8} {:>7} {:>7} {:>9} {:>6}",
        "Fz N", "Fy pk N", "a pk °", "mu_y", "Ca N/°", "Ca/Fz", "Cg N/°", "Mz pk Nm", "aMz °", "t0 mm", "Fx pk N", "mu_x"
    );
    for l in &c.loads {
        println!(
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
            if l.fy_peak_inside { "" } else { "  (Fy still rising at alpha max)" }
        );
    }
    println!(
        "  load sensitivity d(mu_y)/dFz = {:.4} 1/kN (R^2 {:.4}); energy to peak at the middle load {:.1} N deg",
        c.load_sensitivity_y.slope * 1e3,
        c.load_sensitivity_y.r2,
        c.loads.get(c.loads.len() / 2).map_or(f64::NAN, |l| l.energy_to_peak * DEG)
    );
}

/// The characteristics without the dense curves (key numbers, load sensitivity, conditions).
fn summary_json(c: &Characteristics) -> serde_json::Value {
    json!({
        "name": c.name,
        "loads": c.loads,
        "load_sensitivity_y": c.load_sensitivity_y,
        "load_sensitivity_x": c.load_sensitivity_x,
    })
}

fn inputs(files: &[PathBuf], s: &Spec) -> Vec<(String, String)> {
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

pub fn analyze(a: AnalyzeArgs) -> Result<i32> {
    let (s, chars, _) = compute(&a.files, &a.sweep)?;
    if a.json {
        let v = json!({
            "spec": s,
            "tyres": chars.iter().map(summary_json).collect::<Vec<_>>(),
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        for c in &chars {
            print_table(c);
        }
    }
    if let Some(dir) = &a.report {
        let r = Report {
            title: if chars.len() == 1 {
                format!("Tyre characteristics: {}", chars[0].name)
            } else {
                format!("Tyre characteristics: {} tyres", chars.len())
            },
            subtitle: "Seed 001's reading of a tyre: grip, stiffness, load and camber sensitivity, aligning moment, trail".into(),
            inputs: inputs(&a.files, &s),
            sections: sections(&chars),
        };
        let p = r.write_with(dir, a.png)?;
        eprintln!("report written to {}", p.display());
    }
    Ok(0)
}

fn weights(specs: &[String]) -> Result<Vec<(Criterion, f64)>> {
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

pub fn compare(a: CompareArgs) -> Result<i32> {
    let w = weights(&a.weights)?;
    let (s, chars, nominal) = compute(&a.files, &a.sweep)?;
    let load = match a.load {
        Some(l) if l.is_finite() && l > 0.0 => l,
        Some(l) => bail!("--load must be a positive load in N, got {l}"),
        None => nominal,
    };
    let ranked = rank(&chars, load, &w);
    if a.json {
        let v = json!({
            "spec": s,
            "reference_load_n": load,
            "weights": w.iter().map(|(c, x)| (c.key(), *x)).collect::<std::collections::BTreeMap<_, _>>(),
            "tyres": chars.iter().map(summary_json).collect::<Vec<_>>(),
            "ranking": ranked.iter().map(|r| json!({
                "index": r.index,
                "name": r.name,
                "score": r.score,
                "values": r.values.iter().map(|(c, v)| (c.key(), *v)).collect::<std::collections::BTreeMap<_, _>>(),
            })).collect::<Vec<_>>(),
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        let at: Vec<_> = chars.iter().map(|c| kingpin_report::tyre::at_load(c, load)).collect();
        let Some(b) = at[0] else {
            bail!("no load to compare at");
        };
        println!("at Fz = {:.0} N (differences to {}):", b.load, chars[0].name);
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
            println!("  {name:<26}{}", cells.join("  "));
        }
        println!(
            "ranking (weights {}):",
            w.iter().map(|(c, x)| format!("{}={x}", c.key())).collect::<Vec<_>>().join(", ")
        );
        for (i, r) in ranked.iter().enumerate() {
            println!("  {}. {}  score {:.3}", i + 1, r.name, r.score);
        }
    }
    if let Some(dir) = &a.report {
        let mut secs = vec![ranking_section(&ranked, load, &w)];
        secs.extend(sections(&chars));
        let r = Report {
            title: format!(
                "Tyre comparison: {}",
                chars.iter().map(|c| c.name.clone()).collect::<Vec<_>>().join(" vs ")
            ),
            subtitle: "The same characteristics on the same axes; differences to the first tyre; ranking by weighted criteria".into(),
            inputs: inputs(&a.files, &s),
            sections: secs,
        };
        let p = r.write_with(dir, a.png)?;
        eprintln!("report written to {}", p.display());
    }
    Ok(0)
}
