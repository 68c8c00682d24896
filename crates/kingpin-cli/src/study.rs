//! `kingpin study STUDY.toml`: the seeds' workflow in one run. Each step calls the library code
//! (or the command) of its issue: fit the tyres that come as test data, compare and choose one by
//! the study's criteria, the steering geometry with the chosen tyre (load transfer, peak lateral
//! acceleration, Ackermann and static toe), the steering loads in the tightest turn of the radius
//! range the linkage holds at 90 % of the peak (kingpin moments, column torque and its stress), the EPS resistant torque, and one report with a summary page.
//!
//! ## Study file (TOML)
//! ```toml
//! name = "FSAE study"
//! vehicle = "../vehicles/fsae.toml"           # relative to the study file
//! [[tyre]]                                      # two or more
//! name = "A"
//! tir = "a.tir"                                 # a property file, a physical tyre (.toml), or
//! # data = ["corner.dat", "brake.mat"]          # test data, fitted to MF 6.1 first
//! # synth = "b.tir"                              # virtual test data made from a model, then fitted
//! [selection]                                   # optional
//! load_n = 1100.0                               # reference load (default: the first tyre's FNOMIN)
//! weights = { grip = 1.0, stiffness = 1.0 }     # kingpin compare's criteria
//! [column]                                      # optional: the column / universal-joint shaft
//! outer_diameter_mm = 19.05
//! inner_diameter_mm = 0.0
//! yield_mpa = 245.0                             # mild steel (seed 001)
//! [doe]                                         # optional: a `kingpin doe` file, run on the chosen tyre
//! file = "../doe/fsae_camber_pressure.toml"
//! [eps]                                         # optional
//! speeds_kph = [10.0, 50.0, 100.0]
//! steer_max_deg = 90.0
//! ```

use anyhow::{bail, Context, Result};
use clap::Args;
use kingpin_report::html::fmt_num;
use kingpin_report::tyre::{rank, ranking_section, sections, Criterion};
use kingpin_report::{Chart, Report, Section, Series, Table};
use kingpin_steer::loads::Shaft;
use kingpin_steer::manoeuvre::{turn_chain, Pace};
use kingpin_steer::vehicle::{analyse, Vehicle};
use kingpin_tire::characteristics::{characteristics, Spec};
use kingpin_tire::TireModel;
use serde::Deserialize;
use serde_json::json;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

const DEG: f64 = 180.0 / std::f64::consts::PI;

#[derive(Args)]
pub struct StudyArgs {
    /// The study file (TOML; see examples/fsae/study.toml).
    pub study: PathBuf,
    /// Write the HTML report into this folder (default: a `report` folder beside the study).
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// Print the decisions as JSON on standard output.
    #[arg(long)]
    pub json: bool,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct StudyFile {
    name: String,
    vehicle: PathBuf,
    tyre: Vec<TireEntry>,
    #[serde(default)]
    selection: Selection,
    column: Option<ColumnSpec>,
    eps: Option<EpsSpec>,
    doe: Option<DoeSpec>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DoeSpec {
    /// A `kingpin doe` study file; its tyre is replaced by the chosen one.
    file: PathBuf,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TireEntry {
    name: String,
    tir: Option<PathBuf>,
    #[serde(default)]
    data: Vec<PathBuf>,
    /// A tyre model (.tir or physical .toml) to make virtual test data from (a cornering
    /// protocol at 0.5, 1 and 1.5 x its nominal load, 0 and 2 deg, 0.85, 1 and 1.15 x its
    /// nominal pressure), which is then fitted like measured data.
    synth: Option<PathBuf>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct Selection {
    load_n: Option<f64>,
    #[serde(default)]
    weights: BTreeMap<String, f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ColumnSpec {
    outer_diameter_mm: f64,
    #[serde(default)]
    inner_diameter_mm: f64,
    #[serde(default = "yield_default")]
    yield_mpa: f64,
}

fn yield_default() -> f64 {
    245.0
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct EpsSpec {
    #[serde(default = "eps_speeds")]
    speeds_kph: Vec<f64>,
    #[serde(default = "eps_steer")]
    steer_max_deg: f64,
}

fn eps_speeds() -> Vec<f64> {
    vec![10.0, 50.0, 100.0]
}
fn eps_steer() -> f64 {
    90.0
}

fn step<T>(n: usize, name: &str, what: &Path, f: impl FnOnce() -> Result<T>) -> Result<T> {
    eprintln!("[{n}/9] {name} ...");
    let t0 = std::time::Instant::now();
    let r = f().with_context(|| format!("step {n} ({name}) of {}", what.display()))?;
    eprintln!("      done in {:.1} s", t0.elapsed().as_secs_f64());
    Ok(r)
}

pub fn run(a: StudyArgs) -> Result<i32> {
    let text = std::fs::read_to_string(&a.study).with_context(|| format!("cannot read {}", a.study.display()))?;
    let s: StudyFile = toml::from_str(&text).map_err(|e| anyhow::anyhow!("{}: {e}", a.study.display()))?;
    let base = a.study.parent().unwrap_or(Path::new(".")).to_path_buf();
    let rel = |p: &Path| if p.is_absolute() { p.to_path_buf() } else { base.join(p) };
    if s.tyre.len() < 2 {
        bail!("{}: a study compares two or more [[tyre]]s", a.study.display());
    }
    let out_dir = a.report.clone().unwrap_or_else(|| base.join("report"));
    std::fs::create_dir_all(&out_dir).with_context(|| format!("cannot create {}", out_dir.display()))?;
    // 1-2: read and fit the tyres that come as data (kingpin fit), load the others
    let tyre_files: Vec<PathBuf> = step(1, "read, segment and fit the tyres given as test data", &a.study, || {
        s.tyre
            .iter()
            .map(|t| -> Result<PathBuf> {
                let data: Vec<PathBuf> = match &t.synth {
                    Some(src) if t.tir.is_none() && t.data.is_empty() => {
                        let src = rel(src);
                        let model = crate::steer::load_tyre(&src)?;
                        let f0 = model.nominal_load();
                        let p0 = model.nominal_pressure().unwrap_or(0.0);
                        let pressures = if p0 > 0.0 { vec![0.85 * p0, p0, 1.15 * p0] } else { vec![0.0] };
                        let proto =
                            kingpin_data::synth::Protocol::cornering(vec![0.5 * f0, f0, 1.5 * f0], pressures, vec![0.0, 2f64.to_radians()]);
                        let run = kingpin_data::synth::generate(model.as_ref(), &proto)?;
                        let out = out_dir.join(format!("{}_virtual.dat", t.name.replace(|c: char| !c.is_ascii_alphanumeric(), "_")));
                        kingpin_data::io::write(&run, &out, None)?;
                        eprintln!(
                            "      {}: virtual cornering run of {} ({} samples)",
                            t.name,
                            src.display(),
                            run.len()
                        );
                        vec![out]
                    }
                    Some(_) => bail!("tyre {}: give one of tir, data or synth", t.name),
                    None => t.data.iter().map(|d| rel(d)).collect(),
                };
                match (&t.tir, data.is_empty()) {
                    (Some(f), true) => Ok(rel(f)),
                    (None, false) => {
                        let out = out_dir.join(format!("{}.tir", t.name.replace(|c: char| !c.is_ascii_alphanumeric(), "_")));
                        let args = crate::FitArgs::for_study(data, out.clone());
                        if crate::data::fit(args)? != 0 {
                            bail!("tyre {}: the fitted file is not usable", t.name);
                        }
                        Ok(out)
                    }
                    _ => bail!("tyre {}: give one of tir = \"...\", data = [...] or synth = \"...\"", t.name),
                }
            })
            .collect()
    })?;
    let models: Vec<Box<dyn TireModel>> = tyre_files.iter().map(|f| crate::steer::load_tyre(f)).collect::<Result<_>>()?;
    eprintln!(
        "[2/9] tyres: {}",
        tyre_files.iter().map(|f| f.display().to_string()).collect::<Vec<_>>().join(", ")
    );
    // 3: characteristics, comparison, choice
    let load = s.selection.load_n.unwrap_or_else(|| models[0].nominal_load());
    let mut weights: Vec<(Criterion, f64)> = Criterion::ALL.iter().map(|c| (*c, c.default_weight())).collect();
    for (k, v) in &s.selection.weights {
        let c = Criterion::from_key(k).with_context(|| format!("{}: unknown criterion '{k}' in [selection] weights", a.study.display()))?;
        if let Some(e) = weights.iter_mut().find(|(x, _)| *x == c) {
            e.1 = *v;
        }
    }
    let (chars, ranked) = step(3, "characteristics, comparison and the choice of tyre", &a.study, || {
        let spec = Spec::for_model(models[0].as_ref());
        let chars = models
            .iter()
            .map(|m| characteristics(m.as_ref(), &spec).map_err(anyhow::Error::from))
            .collect::<Result<Vec<_>>>()?;
        let ranked = rank(&chars, load, &weights);
        Ok((chars, ranked))
    })?;
    let chosen = ranked[0].index;
    eprintln!("      chosen: {} (score {:.3})", s.tyre[chosen].name, ranked[0].score);
    let doe = match &s.doe {
        Some(d) => Some(step(4, "design of experiments on the chosen tyre", &a.study, || {
            crate::doe::evaluate(&rel(&d.file), Some(&tyre_files[chosen]))
        })?),
        None => {
            eprintln!("[4/9] design of experiments: no [doe] in the study");
            None
        }
    };
    // 5-6: vehicle with the chosen tyre: transfer, peak Ay, Ackermann, static toe
    let vpath = rel(&s.vehicle);
    let vtext = std::fs::read_to_string(&vpath).with_context(|| format!("cannot read {}", vpath.display()))?;
    let mut v = Vehicle::parse(&vtext, &vpath.display().to_string())?;
    let tyre = models[chosen].as_ref();
    let sr = step(
        5,
        "load transfer, peak lateral acceleration, Ackermann and static toe",
        &a.study,
        || analyse(&v, tyre).map_err(anyhow::Error::from),
    )?;
    eprintln!("[6/9] toe need over {} radii", sr.toe.len());
    // 7: steering loads: the steady-state turn at the smallest radius of the range at 90 % of
    // the peak lateral acceleration (the smaller of the two forms'), through the torque chain
    if let Some(c) = &s.column {
        v.shaft = Some(Shaft {
            outer_diameter: c.outer_diameter_mm * 1e-3,
            inner_diameter: c.inner_diameter_mm * 1e-3,
            yield_stress: c.yield_mpa * 1e6,
        });
    }
    let chain = step(7, "steering loads and column torque with stress", &a.study, || {
        // the tightest radius of the range the linkage can hold at that acceleration
        let ay = 0.9 * sr.peak_ay.0.min(sr.peak_ay_milliken.ay);
        let mut last = None;
        for r in sr.toe.iter().map(|t| t.need.radius) {
            match turn_chain(&v, tyre, &[r], Pace::LateralAcceleration(ay)) {
                Ok(p) => return p.into_iter().next().context("no point"),
                Err(e) => last = Some(e),
            }
        }
        Err(last.map_or_else(|| anyhow::anyhow!("no radius range"), anyhow::Error::from))
    })?;
    let (kl, kr) = (chain.wheels.0.kingpin.total, chain.wheels.1.kingpin.total);
    let (column, stress, tie_left) = (chain.pinion_torque, chain.stress, chain.wheels.0.tie_rod);
    // 8: EPS resistant torque with the linear model of the chosen tyre
    let eps = step(8, "EPS resistant torque", &a.study, || {
        let e = s.eps.as_ref();
        let speeds: Vec<f64> = e
            .map_or_else(eps_speeds, |e| e.speeds_kph.clone())
            .iter()
            .map(|v| v / 3.6)
            .collect();
        let steer_max = e.map_or_else(eps_steer, |e| e.steer_max_deg);
        let lin = kingpin_steer::eps::LinearTire::seed_003(tyre)?;
        let n = (steer_max / 10.0).ceil() as i64;
        let angles: Vec<f64> = (0..=n).map(|k| (k as f64 * 10.0).min(steer_max) / DEG).collect();
        kingpin_steer::eps::eps_map(&v, &lin, &speeds, &angles).map_err(anyhow::Error::from)
    })?;
    // 9: the report
    let best_eps = eps.iter().fold(0.0f64, |m, p| m.max(p.wheel_torque.abs()));
    let (ay, _, _) = sr.peak_ay;
    let summary_rows = vec![
        vec!["chosen tyre".to_string(), format!("{} ({})", s.tyre[chosen].name, tyre.name())],
        vec!["ranking score".into(), format!("{:.3} of {} tyres", ranked[0].score, ranked.len())],
        vec![
            "peak lateral acceleration".into(),
            format!("{} m/s^2 ({} g)", fmt_num(ay), fmt_num(ay / kingpin_steer::transfer::G)),
        ],
        vec![
            "castor / kingpin inclination".into(),
            format!(
                "{} / {} deg",
                fmt_num(sr.static_left.kingpin.castor * DEG),
                fmt_num(sr.static_left.kingpin.kingpin_inclination * DEG)
            ),
        ],
        vec![
            "static toe-in (now) and best change".into(),
            format!(
                "{:.3} deg, {:+.3} deg per wheel (RMS mismatch left {:.3} deg)",
                sr.static_toe * DEG + 0.0,
                sr.best_toe_change.0 * DEG,
                sr.best_toe_change.1 * DEG
            ),
        ],
        vec![
            "percent Ackermann at full rack (A / B / C)".into(),
            sr.ackermann.last().map_or(String::new(), |p| {
                format!(
                    "{:.1} / {:.1} / {:.1} %",
                    100.0 * p.percent[0],
                    100.0 * p.percent[1],
                    100.0 * p.percent[2]
                )
            }),
        ],
        vec![
            "kingpin moments at the tightest radius held (inner / outer; negative: restoring)".into(),
            format!(
                "{} / {} N m at {} m, {} m/s^2 (90 % of the peak)",
                fmt_num(kl),
                fmt_num(kr),
                fmt_num(chain.radius),
                fmt_num(chain.ay)
            ),
        ],
        vec![
            "inner tie-rod force there (tension positive)".into(),
            format!("{} N", fmt_num(tie_left)),
        ],
        vec![
            "pinion (column) torque there (positive: the driver holds against it)".into(),
            format!(
                "{} N m; at the wheel {} N m steering further, {} N m letting it return",
                fmt_num(column),
                fmt_num(chain.wheel_torque.0),
                fmt_num(chain.wheel_torque.1)
            ),
        ],
        vec![
            "column stress, factor of safety".into(),
            stress.map_or("no [column] or vehicle shaft given".into(), |st| {
                format!(
                    "shear {} MPa, von Mises {} MPa, FoS {} (von Mises) / {} (Tresca shear)",
                    fmt_num(st.shear / 1e6),
                    fmt_num(st.von_mises / 1e6),
                    fmt_num(st.safety_von_mises),
                    fmt_num(st.safety_shear_tresca)
                )
            }),
        ],
        vec![
            "largest EPS resistant torque at the wheel".into(),
            format!("{} N m", fmt_num(best_eps)),
        ],
    ];
    let mut summary_rows = summary_rows;
    if let Some(e) = &doe {
        let (objective, at, value, r2) = e.decision();
        summary_rows.insert(
            2,
            vec![
                format!("set-up by DOE ({objective})"),
                format!("{at} -> {} (surface R^2 {:.4})", fmt_num(value), r2),
            ],
        );
    }
    let mut secs = vec![Section {
        title: "Decisions".into(),
        text: vec![format!("Study {} on {}.", s.name, v.name)],
        tables: vec![Table {
            caption: "Summary".into(),
            header: vec!["decision".into(), "value".into()],
            rows: summary_rows.clone(),
        }],
        charts: Vec::new(),
    }];
    secs.push(ranking_section(&ranked, load, &weights));
    secs.extend(sections(&chars));
    let mut toe = Chart::new(
        "Toe difference the tyres ask for and the linkage gives",
        "Ackermann angle L/R [deg]",
        "outer minus inner steer [deg]",
    );
    toe.series.push(
        Series::line(
            "tyres' need",
            sr.toe.iter().map(|t| t.need.ackermann_angle * DEG).collect(),
            sr.toe.iter().map(|t| t.need.difference * DEG).collect(),
        )
        .with_markers(),
    );
    toe.series.push(
        Series::line(
            "linkage",
            sr.toe.iter().map(|t| t.need.ackermann_angle * DEG).collect(),
            sr.toe.iter().map(|t| t.linkage_difference * DEG).collect(),
        )
        .with_markers(),
    );
    let mut eps_chart = Chart::new(
        "EPS resistant torque at the steering wheel",
        "steering-wheel angle [deg]",
        "torque [N m]",
    );
    let mut sp: Vec<f64> = eps.iter().map(|p| p.speed).collect();
    sp.dedup();
    for u in sp {
        let pts: Vec<_> = eps.iter().filter(|p| p.speed == u).collect();
        eps_chart.series.push(Series::line(
            format!("{:.0} km/h", u * 3.6),
            pts.iter().map(|p| p.steering_wheel * DEG).collect(),
            pts.iter().map(|p| p.wheel_torque).collect(),
        ));
    }
    secs.push(Section {
        title: "Steering".into(),
        charts: vec![toe, eps_chart],
        ..Section::default()
    });
    if let (Some(e), Some(d)) = (&doe, &s.doe) {
        for mut sec in e.report(&rel(&d.file)).sections {
            sec.title = format!("DOE: {}", sec.title);
            secs.push(sec);
        }
    }
    let report = Report {
        title: format!("Study: {}", s.name),
        subtitle: "From tyre data to steering design in one run".into(),
        inputs: std::iter::once(("study".to_string(), a.study.display().to_string()))
            .chain(std::iter::once(("vehicle".to_string(), vpath.display().to_string())))
            .chain(
                tyre_files
                    .iter()
                    .zip(&s.tyre)
                    .map(|(f, t)| (format!("tyre {}", t.name), f.display().to_string())),
            )
            .collect(),
        sections: secs,
    };
    let page = step(9, "report", &a.study, || report.write(&out_dir).map_err(anyhow::Error::from))?;
    if a.json {
        let v = json!({
            "chosen_tyre": s.tyre[chosen].name,
            "ranking": ranked.iter().map(|r| json!({"name": s.tyre[r.index].name, "score": r.score})).collect::<Vec<_>>(),
            "peak_ay_mps2": ay,
            "static_toe_rad": sr.static_toe,
            "best_toe_change_rad": sr.best_toe_change.0,
            "kingpin_moments_nm": [kl, kr],
            "column_torque_nm": column,
            "steering_loads": chain,
            "column_stress": stress,
            "eps_max_wheel_torque_nm": best_eps,
            "doe": doe.as_ref().map(|e| { let (o, at, v, r2) = e.decision(); json!({"objective": o, "optimum": at, "value": v, "r2": r2}) }),
            "report": page.display().to_string(),
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        println!("study {}: report in {}", s.name, page.display());
        for r in &summary_rows {
            println!("  {:<55} {}", r[0], r[1]);
        }
    }
    Ok(0)
}
