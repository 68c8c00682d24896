//! `kingpin rig TYRE.toml --test ...`: the virtual tests of Umsrithong and Sandu's seed 002 on
//! the physical tyre, and a TTC-like virtual protocol run the fitter can consume.

use crate::error::{bail, Result};
use kingpin_data::Run;
use kingpin_physics::brush::BrushTire;
use kingpin_physics::rig::{cornering, footprint, modal, vertical_stiffness, Drum};
use kingpin_report::html::fmt_num;
use kingpin_report::{Chart, Report, Section, Series, Table};
use kingpin_tire::TireModel;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

const DEG: f64 = 180.0 / std::f64::consts::PI;

/// The virtual tests.
#[derive(Clone, Copy, PartialEq, Eq, Debug, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum RigTest {
    /// Contact area and length against load and pressure.
    Footprint,
    /// Vertical stiffness against pressure (quasi-static load ramp).
    Stiffness,
    /// Fy and Mz against slip angle 0-12 deg over loads, pressures and speeds.
    Cornering,
    /// First vertical and fore-aft modes against pressure from a drum-cleat run (rigid ring).
    Modal,
    /// A TTC-like cornering protocol written with -o (for `kingpin fit`).
    Protocol,
}

#[derive(Clone, Debug, serde::Deserialize)]
#[serde(deny_unknown_fields)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
/// The options of `kingpin rig`: the test and its conditions.
pub struct RigOptions {
    /// Which test.
    #[cfg_attr(feature = "clap", arg(long, value_enum))]
    pub test: RigTest,
    /// Loads [kN], comma-separated (default: seed 002's for the test).
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ','))]
    #[serde(default)]
    pub loads_kn: Vec<f64>,
    /// Pressures [kPa] (default: half, nominal and 1.5 x nominal).
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ','))]
    #[serde(default)]
    pub pressures_kpa: Vec<f64>,
    /// Speeds [km/h] (cornering; default 10, 50, 100).
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ','))]
    #[serde(default)]
    pub speeds_kph: Vec<f64>,
}

/// The test conditions in SI, from the options and the tyre's defaults.
struct Conditions {
    loads_kn: Vec<f64>,
    pressures: Vec<f64>,
    speeds: Vec<f64>,
    p0: f64,
}

impl Conditions {
    fn new(t: &BrushTire, a: &RigOptions) -> Result<Conditions> {
        for (name, v) in [
            ("--loads-kn", &a.loads_kn),
            ("--pressures-kpa", &a.pressures_kpa),
            ("--speeds-kph", &a.speeds_kph),
        ] {
            if let Some(x) = v.iter().find(|x| !(x.is_finite() && **x > 0.0)) {
                bail!("{name}: {x} must be positive");
            }
        }
        let p0 = t.p.nominal_pressure_pa;
        let pressures: Vec<f64> = if a.pressures_kpa.is_empty() {
            vec![0.5 * p0, p0, 1.5 * p0]
        } else {
            a.pressures_kpa.iter().map(|p| p * 1e3).collect()
        };
        let speeds: Vec<f64> = if a.speeds_kph.is_empty() {
            vec![10.0 / 3.6, 50.0 / 3.6, 100.0 / 3.6]
        } else {
            a.speeds_kph.iter().map(|v| v / 3.6).collect()
        };
        Ok(Conditions {
            loads_kn: a.loads_kn.clone(),
            pressures,
            speeds,
            p0,
        })
    }

    /// The loads \[N\]: the options', else `default` \[kN\].
    fn loads(&self, default: &[f64]) -> Vec<f64> {
        if self.loads_kn.is_empty() {
            default.iter().map(|l| l * 1e3).collect()
        } else {
            self.loads_kn.iter().map(|l| l * 1e3).collect()
        }
    }
}

/// What one test gives.
struct Outcome {
    json: Value,
    text: String,
    section: Section,
    run: Option<(Run, kingpin_data::synth::Protocol)>,
}

/// A rig run on a physical tyre.
pub struct RigRun {
    /// The tyre's file.
    pub file: PathBuf,
    /// The tyre.
    pub tyre: BrushTire,
    /// The test.
    pub test: RigTest,
    /// The results as `--json` prints them.
    pub json: Value,
    /// The table `kingpin rig` prints.
    pub text: String,
    /// The report section.
    pub section: Section,
    /// With [`RigTest::Protocol`]: the virtual run and its protocol.
    pub run: Option<(Run, kingpin_data::synth::Protocol)>,
}

impl RigRun {
    /// Run `a.test` on the physical tyre in `path`.
    pub fn run(path: &Path, a: &RigOptions) -> Result<RigRun> {
        let text = crate::error::read_text(path)?;
        let t = BrushTire::from_toml(&text, &path.display().to_string())?;
        let c = Conditions::new(&t, a)?;
        let mut o = match a.test {
            RigTest::Footprint => footprint_test(&t, &c)?,
            RigTest::Stiffness => stiffness_test(&t, &c)?,
            RigTest::Cornering => cornering_test(&t, &c)?,
            RigTest::Modal => modal_test(&t, &c)?,
            RigTest::Protocol => protocol_test(&t, &c)?,
        };
        o.section.title = format!("{:?} test", a.test);
        Ok(RigRun {
            file: path.to_path_buf(),
            tyre: t,
            test: a.test,
            json: o.json,
            text: o.text,
            section: o.section,
            run: o.run,
        })
    }

    /// After the protocol run was written to `out`: its summary (`--json`) and report table.
    pub fn protocol_written(&mut self, out: &Path) {
        let Some((run, p)) = &self.run else { return };
        self.json = json!({
            "output": out.display().to_string(),
            "samples": run.len(),
            "duration_s": run.duration(),
            "loads_n": p.loads_n,
            "pressures_pa": p.pressures_pa,
            "inclinations_rad": p.inclinations_rad,
            "speed_mps": p.speed_mps,
        });
        self.section.tables.push(Table {
            caption: "Virtual protocol run".into(),
            header: vec!["item".into(), "value".into()],
            rows: vec![
                vec!["file".into(), out.display().to_string()],
                vec!["samples".into(), run.len().to_string()],
                vec!["duration [s]".into(), fmt_num(run.duration().unwrap_or(0.0))],
                vec![
                    "loads [kN]".into(),
                    p.loads_n.iter().map(|l| fmt_num(l / 1e3)).collect::<Vec<_>>().join(", "),
                ],
                vec![
                    "pressures [kPa]".into(),
                    p.pressures_pa.iter().map(|l| fmt_num(l / 1e3)).collect::<Vec<_>>().join(", "),
                ],
                vec![
                    "inclinations [deg]".into(),
                    p.inclinations_rad.iter().map(|l| fmt_num(l * DEG)).collect::<Vec<_>>().join(", "),
                ],
                vec!["speed [km/h]".into(), fmt_num(p.speed_mps * 3.6)],
            ],
        });
    }

    /// The HTML report.
    pub fn report(&self) -> Report {
        Report {
            title: format!("Virtual rig: {}", self.tyre.name()),
            subtitle: "Seed 002's virtual tests on the physical tyre".into(),
            inputs: vec![("tyre".into(), self.file.display().to_string())],
            sections: vec![self.section.clone()],
        }
    }
}

fn footprint_test(t: &BrushTire, c: &Conditions) -> Result<Outcome> {
    let pressures = &c.pressures;
    let loads = |d: &[f64]| c.loads(d);
    let mut section = Section::default();
    let fp = footprint(&t, &loads(&[11.3, 22.5, 45.0]), pressures)?;
    let json = json!({"footprint": fp});
    let mut out = String::new();
    outln!(out, "{}: footprint", t.name());
    outln!(
        out,
        "  {:>8} {:>8} {:>10} {:>10} {:>12}",
        "Fz kN",
        "P kPa",
        "length mm",
        "width mm",
        "area cm^2"
    );
    for f in &fp {
        outln!(
            out,
            "  {:>8.1} {:>8.1} {:>10.1} {:>10.1} {:>12.1}",
            f.load / 1e3,
            f.pressure / 1e3,
            f.length * 1e3,
            f.width * 1e3,
            f.area * 1e4
        );
    }
    let mut c = Chart::new("Contact area against load", "vertical load [kN]", "contact area [cm^2]");
    for &p in pressures {
        let r: Vec<_> = fp.iter().filter(|f| f.pressure == p).collect();
        c.series.push(
            Series::line(
                format!("{:.1} kPa", p / 1e3),
                r.iter().map(|f| f.load / 1e3).collect(),
                r.iter().map(|f| f.area * 1e4).collect(),
            )
            .with_markers(),
        );
    }
    section.charts.push(c);
    Ok(Outcome {
        json,
        text: out,
        section,
        run: None,
    })
}

fn stiffness_test(t: &BrushTire, c: &Conditions) -> Result<Outcome> {
    let pressures = &c.pressures;
    let mut section = Section::default();
    let k = vertical_stiffness(&t, pressures)?;
    let json = json!({"stiffness": k.iter().map(|(p, k)| json!({"pressure_pa": p, "stiffness_n_per_m": k})).collect::<Vec<_>>()});
    let mut out = String::new();
    outln!(out, "{}: vertical stiffness (load ramp 10-150 % of nominal)", t.name());
    for (p, kz) in &k {
        outln!(out, "  {:>8.1} kPa  {:>10.1} kN/m", p / 1e3, kz / 1e3);
    }
    section.charts.push(
        Chart::new(
            "Vertical stiffness against pressure",
            "inflation pressure [kPa]",
            "vertical stiffness [kN/m]",
        )
        .with(
            Series::line(
                "load ramp",
                k.iter().map(|q| q.0 / 1e3).collect(),
                k.iter().map(|q| q.1 / 1e3).collect(),
            )
            .with_markers(),
        ),
    );
    Ok(Outcome {
        json,
        text: out,
        section,
        run: None,
    })
}

fn cornering_test(t: &BrushTire, c: &Conditions) -> Result<Outcome> {
    let (pressures, speeds, p0) = (&c.pressures, &c.speeds, c.p0);
    let loads = |d: &[f64]| c.loads(d);
    let mut section = Section::default();
    let c = cornering(&t, &loads(&[26.7, 40.0, 53.4]), pressures, speeds)?;
    let json = json!({"cornering": c});
    let mut out = String::new();
    outln!(out, "{}: cornering 0-12 deg", t.name());
    outln!(
        out,
        "  {:>8} {:>8} {:>8} {:>14} {:>12} {:>12} {:>10}",
        "Fz kN",
        "P kPa",
        "V km/h",
        "C(0-2) kN/deg",
        "Fy max kN",
        "Mz max N m",
        "at deg"
    );
    for s in &c {
        let fy = s.fy.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let (i, mz) =
            s.mz.iter()
                .enumerate()
                .fold((0, f64::MIN), |b, (i, v)| if *v > b.1 { (i, *v) } else { b });
        outln!(
            out,
            "  {:>8.1} {:>8.1} {:>8.0} {:>14.2} {:>12.2} {:>12.0} {:>10.2}",
            s.load / 1e3,
            s.pressure / 1e3,
            s.speed * 3.6,
            s.stiffness_0_2 / DEG / 1e3,
            fy / 1e3,
            mz,
            s.alpha[i] * DEG
        );
    }
    let mid = pressures.get(pressures.len() / 2).copied().unwrap_or(p0);
    let fast = speeds.last().copied().unwrap_or(0.0);
    let mut fy = Chart::new(
        format!("Lateral force at {:.0} kPa, {:.0} km/h", mid / 1e3, fast * 3.6),
        "slip angle [deg]",
        "lateral force -Fy [kN]",
    );
    let mut mz = Chart::new(
        format!("Aligning moment at {:.0} kPa, {:.0} km/h", mid / 1e3, fast * 3.6),
        "slip angle [deg]",
        "aligning moment Mz [N m]",
    );
    for s in c.iter().filter(|s| s.pressure == mid && s.speed == fast) {
        let x: Vec<f64> = s.alpha.iter().map(|a| a * DEG).collect();
        fy.series.push(Series::line(
            format!("{:.1} kN", s.load / 1e3),
            x.clone(),
            s.fy.iter().map(|v| -v / 1e3).collect(),
        ));
        mz.series.push(Series::line(format!("{:.1} kN", s.load / 1e3), x, s.mz.clone()));
    }
    section.charts.push(fy);
    section.charts.push(mz);
    section.tables.push(Table {
        caption: "Cornering stiffness, slope between 0 and 2 deg (seed 002)".into(),
        header: vec!["Fz [kN]".into(), "P [kPa]".into(), "V [km/h]".into(), "C [kN/deg]".into()],
        rows: c
            .iter()
            .map(|s| {
                vec![
                    fmt_num(s.load / 1e3),
                    fmt_num(s.pressure / 1e3),
                    fmt_num(s.speed * 3.6),
                    fmt_num(s.stiffness_0_2 / DEG / 1e3),
                ]
            })
            .collect(),
    });
    Ok(Outcome {
        json,
        text: out,
        section,
        run: None,
    })
}

fn modal_test(t: &BrushTire, c: &Conditions) -> Result<Outcome> {
    let pressures = &c.pressures;
    let loads = |d: &[f64]| c.loads(d);
    let mut section = Section::default();
    let load = loads(&[t.p.nominal_load_n / 1e3]).first().copied().unwrap_or(t.p.nominal_load_n);
    let drum = Drum::seed_002(load);
    let m = modal(t, pressures, &drum)?;
    let json = json!({"drum": drum, "modal": m});
    let mut out = String::new();
    outln!(
        out,
        "{}: drum-cleat run (drum {} m at {} rad/s, cleat {} mm), load {:.1} kN",
        t.name(),
        2.0 * drum.radius,
        drum.speed,
        drum.cleat_height * 1e3,
        load / 1e3
    );
    outln!(
        out,
        "  {:>8} {:>12} {:>12} {:>14} {:>14}",
        "P kPa",
        "vertical Hz",
        "fore-aft Hz",
        "ring vert. Hz",
        "ring f-a Hz"
    );
    for r in &m {
        outln!(
            out,
            "  {:>8.1} {:>12.1} {:>12.1} {:>14.2} {:>14.2}",
            r.pressure / 1e3,
            r.vertical_hz,
            r.longitudinal_hz,
            r.analytic_hz.0,
            r.analytic_hz.1
        );
    }
    let mut sp = Chart::new(
        "Spectrum of the hub's vertical force after the cleat",
        "frequency [Hz]",
        "|Fz| [N s]",
    );
    for r in &m {
        sp.series.push(Series::line(
            format!("{:.1} kPa", r.pressure / 1e3),
            r.spectrum.0.clone(),
            r.spectrum.1.clone(),
        ));
    }
    section.charts.push(sp);
    section.charts.push(
        Chart::new("First modes against pressure", "inflation pressure [kPa]", "frequency [Hz]")
            .with(
                Series::line(
                    "vertical",
                    m.iter().map(|r| r.pressure / 1e3).collect(),
                    m.iter().map(|r| r.vertical_hz).collect(),
                )
                .with_markers(),
            )
            .with(
                Series::line(
                    "fore-aft",
                    m.iter().map(|r| r.pressure / 1e3).collect(),
                    m.iter().map(|r| r.longitudinal_hz).collect(),
                )
                .with_markers(),
            ),
    );
    Ok(Outcome {
        json,
        text: out,
        section,
        run: None,
    })
}

fn protocol_test(t: &BrushTire, c: &Conditions) -> Result<Outcome> {
    let mut p = kingpin_data::synth::Protocol::cornering(
        c.loads(&[26.7, 40.0, 53.4]),
        c.pressures.clone(),
        vec![0.0, 2f64.to_radians(), 4f64.to_radians()],
    );
    p.speed_mps = c.speeds.get(c.speeds.len() / 2).copied().unwrap_or(50.0 / 3.6);
    let run = kingpin_data::synth::generate(t, &p)?;
    Ok(Outcome {
        json: Value::Null,
        text: String::new(),
        section: Section::default(),
        run: Some((run, p)),
    })
}
