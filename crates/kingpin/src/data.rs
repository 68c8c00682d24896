//! Test data at the boundary: reading with the user's convention, mapping and units, the
//! `inspect` summary, and the virtual test run of `synth`.

use crate::error::{bail, Result};
use kingpin_data::csvfile::{CsvOptions, Mapping};
use kingpin_data::segment::{segment, SegmentOptions, Swept};
use kingpin_data::synth::{generate, Noise, Protocol};
use kingpin_data::{io, Run};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

/// How test data is read: sign convention, CSV column mapping and units.
#[derive(Clone, Debug, Default)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct DataOptions {
    /// Sign convention of the input (default: SAE for .dat/.mat, ISO-W otherwise).
    #[cfg_attr(feature = "clap", arg(long))]
    pub convention: Option<kingpin_tire::axes::Convention>,
    /// TOML column mapping for CSV input (units, channel names, convention).
    #[cfg_attr(feature = "clap", arg(long))]
    pub map: Option<PathBuf>,
    /// Units of every CSV column, comma-separated (instead of a units row).
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ','))]
    pub units: Vec<String>,
}

/// Read one test-data file (.dat, .mat, .tdx, .csv) into SI and ISO-W.
pub fn read(path: &Path, input: &DataOptions) -> Result<Run> {
    let is_csv = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("csv"));
    if !is_csv && (input.map.is_some() || !input.units.is_empty()) {
        bail!(
            "{}: --map and --units describe CSV columns; this file's format names its own channels and units",
            path.display()
        );
    }
    let mapping = match &input.map {
        Some(m) => {
            let text = crate::files::read_text(m)?;
            Some(Mapping::from_toml(&text, &m.display().to_string())?)
        }
        None => None,
    };
    let units = if input.units.is_empty() { None } else { Some(input.units.clone()) };
    let csv = CsvOptions {
        mapping,
        units,
        ..Default::default()
    };
    Ok(io::read(path, input.convention, Some(&csv))?)
}

/// The warnings about a run's values (channels whose values cannot be in the unit they are said
/// to be in), each naming the file.
pub fn warnings(path: &Path, run: &Run) -> Vec<String> {
    kingpin_data::plausible::check(run)
        .into_iter()
        .map(|w| format!("{}: {w}", path.display()))
        .collect()
}

/// Refuse a run a tyre cannot be made of: no vertical load (no Fz channel, or none of its
/// values finite), or no sweep found.
pub fn require_sweeps(path: &Path, run: &Run, seg: &kingpin_data::segment::Segmentation) -> Result<()> {
    let loads = run
        .signal(kingpin_data::Signal::Fz)
        .map_or(0, |v| v.iter().filter(|x| x.is_finite()).count());
    if loads == 0 {
        bail!(
            "{}: no vertical load (an Fz channel with finite values): no tyre can be made without the load (is the channel named as Kingpin knows it, or mapped?)",
            path.display()
        );
    }
    if seg.segments.is_empty() {
        bail!(
            "{}: no sweep found in its {} samples (slip angle or slip ratio swept at a steady load, pressure and camber)",
            path.display(),
            run.len()
        );
    }
    Ok(())
}

/// [`warnings`], and a run with samples in which the segmentation finds no sweep.
fn summary_warnings(path: &Path, run: &Run, seg: &kingpin_data::segment::Segmentation) -> Vec<String> {
    let mut w = warnings(path, run);
    if !run.is_empty() && seg.segments.is_empty() {
        w.push(format!(
            "{}: no sweep found in its {} samples{} (slip angle or slip ratio swept at a steady load, pressure and camber)",
            path.display(),
            run.len(),
            if seg.skipped > 0 {
                format!(", {} of them skipped as not finite", seg.skipped)
            } else {
                String::new()
            }
        ));
    }
    w
}

/// The inspect summary of one run (the JSON schema of the README).
pub fn summary(path: &std::path::Path, run: &Run) -> Value {
    let seg = segment(run, &SegmentOptions::default());
    let (nan_count, nan_first) = run.nan_rows();
    json!({
        "file": path.display().to_string(),
        "samples": run.len(),
        "duration_s": run.duration(),
        "convention": run.meta.convention.to_string(),
        "channels": run.channels.iter().map(|c| json!({"name": c.name, "unit": c.unit, "source_unit": c.source_unit})).collect::<Vec<_>>(),
        "nan_rows": {"count": nan_count, "first": nan_first},
        "conditions": {
            "load_n": seg.levels.load_n,
            "pressure_pa": seg.levels.pressure_pa,
            "inclination_rad": seg.levels.inclination_rad,
            "speed_mps": seg.levels.speed_mps,
        },
        "segments": seg.segments.iter().map(|s| {
            let mut o = json!({
                "start": s.start, "end": s.end, "kind": s.kind, "swept": s.swept,
                "load_n": s.load_n, "pressure_pa": s.pressure_pa,
                "inclination_rad": s.inclination_rad, "speed_mps": s.speed_mps,
            });
            match s.swept {
                Swept::SlipAngle => o["slip_ratio"] = json!(s.fixed_slip),
                Swept::SlipRatio => o["slip_angle_rad"] = json!(s.fixed_slip),
            }
            o
        }).collect::<Vec<_>>(),
        "holds": seg.holds,
        "skipped_samples": seg.skipped,
        "warnings": summary_warnings(path, run, &seg),
        "info": run.meta.info.iter().map(|(k, v)| (k.clone(), json!(v))).collect::<serde_json::Map<String, Value>>(),
    })
}

/// The text `kingpin inspect` prints for a [`summary`].
pub fn summary_text(s: &Value) -> String {
    let mut out = String::new();
    let f = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    outln!(out, "{}", s["file"].as_str().unwrap_or(""));
    outln!(
        out,
        "  {} samples, {:.1} s, {} convention",
        s["samples"],
        f(&s["duration_s"]),
        s["convention"].as_str().unwrap_or("")
    );
    let ch: Vec<String> = s["channels"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|c| format!("{} [{}]", c["name"].as_str().unwrap_or(""), c["unit"].as_str().unwrap_or("")))
        .collect();
    outln!(out, "  channels: {}", ch.join(", "));
    if s["nan_rows"]["count"].as_u64().unwrap_or(0) > 0 {
        outln!(
            out,
            "  rows with NaN: {} (first: {})",
            s["nan_rows"]["count"],
            s["nan_rows"]["first"]
        );
    }
    if s["skipped_samples"].as_u64().unwrap_or(0) > 0 {
        outln!(
            out,
            "  {} samples skipped by the segmentation (a non-finite Fz, P, IA, V, SA or SR; the sweeps around them are kept)",
            s["skipped_samples"]
        );
    }
    // the levels in the units a reader thinks in, each labelled with its unit (the JSON keys
    // name theirs: load_n in N, pressure_pa in Pa, ...)
    let mut list = |k: &str, label: &str, scale: f64, unit: &str, digits: usize| {
        let v: Vec<String> = s["conditions"][k]
            .as_array()
            .into_iter()
            .flatten()
            .map(|x| format!("{:.digits$}", f(x) * scale))
            .collect();
        outln!(out, "  {label} [{unit}]: {}", v.join(", "));
    };
    list("load_n", "load levels", 1.0, "N", 1);
    list("pressure_pa", "pressure levels", 1e-3, "kPa", 2);
    list("inclination_rad", "inclination levels", 180.0 / std::f64::consts::PI, "deg", 2);
    list("speed_mps", "speed levels", 3.6, "km/h", 1);
    outln!(
        out,
        "  {:>4} {:>8} {:>8} {:>7} {:>10} {:>8} {:>8} {:>7} {:>8}",
        "#",
        "start",
        "end",
        "kind",
        "swept",
        "Fz N",
        "P kPa",
        "IA deg",
        "V km/h"
    );
    for (i, g) in s["segments"].as_array().into_iter().flatten().enumerate() {
        outln!(
            out,
            "  {:>4} {:>8} {:>8} {:>7} {:>10} {:>8.0} {:>8.1} {:>7.2} {:>8.1}",
            i + 1,
            g["start"].as_u64().unwrap_or(0),
            g["end"].as_u64().unwrap_or(0),
            g["kind"].as_str().unwrap_or(""),
            g["swept"].as_str().unwrap_or(""),
            f(&g["load_n"]),
            f(&g["pressure_pa"]) * 1e-3,
            f(&g["inclination_rad"]).to_degrees(),
            f(&g["speed_mps"]) * 3.6
        );
    }
    out
}

/// The virtual test run of `kingpin synth`: which protocol and conditions.
// the unit brackets ([N], [kPa]) of the docs are clap help text, not links
#[allow(rustdoc::broken_intra_doc_links)]
#[derive(Clone, Debug)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct SynthOptions {
    /// Protocol: cornering (slip-angle sweeps) or drive-brake (slip-ratio sweeps).
    #[cfg_attr(feature = "clap", arg(long, default_value = "cornering"))]
    pub protocol: String,
    /// Loads [N], comma-separated (default: 0.5, 1 and 1.5 x FNOMIN).
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ','))]
    pub loads: Vec<f64>,
    /// Pressures [kPa] (default: NOMPRES).
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ','))]
    pub pressures_kpa: Vec<f64>,
    /// Inclinations [deg] (default: 0, 2, 4).
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ','))]
    pub inclinations_deg: Vec<f64>,
    /// Fixed slip angles [deg] of a drive-brake protocol (default: 0, 3, 6).
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ','))]
    pub slip_angles_deg: Vec<f64>,
    /// Noise seed.
    #[cfg_attr(feature = "clap", arg(long, default_value_t = SynthOptions::default().seed))]
    pub seed: u64,
    /// No measurement noise.
    #[cfg_attr(feature = "clap", arg(long))]
    pub no_noise: bool,
    /// Ramp between settings instead of jumping in time.
    #[cfg_attr(feature = "clap", arg(long))]
    pub continuous: bool,
    /// The protocol as a real TTC rig runs it: one cycle a condition (to 9.75 deg at 3.25 deg/s,
    /// or a drive/brake sweep to -0.15 and +0.075), no settle time, the conditions changing as
    /// the slip passes zero, one warm-up cycle, the heaviest load again at the end of each
    /// block, a 70 N load ripple, 100 Hz.
    #[cfg_attr(feature = "clap", arg(long))]
    pub rig_like: bool,
}

impl Default for SynthOptions {
    fn default() -> Self {
        SynthOptions {
            protocol: "cornering".into(),
            loads: Vec::new(),
            pressures_kpa: Vec::new(),
            inclinations_deg: Vec::new(),
            slip_angles_deg: Vec::new(),
            seed: 42,
            no_noise: false,
            continuous: false,
            rig_like: false,
        }
    }
}

/// The options' values against what a tyre test can be: loads above 0 and at most 5 times the
/// tyre's FNOMIN, pressures 20 to 20000 kPa, angles within 30 deg; slip angles for drive-brake.
fn check_synth(a: &SynthOptions, fnomin: f64) -> Result<()> {
    if let Some(l) = a.loads.iter().find(|l| !(l.is_finite() && **l > 0.0 && **l <= 5.0 * fnomin)) {
        bail!("--loads: {l} N is not a load above 0 and at most 5 times the tyre's FNOMIN = {fnomin} N");
    }
    if let Some(p) = a.pressures_kpa.iter().find(|p| !(20.0..=20_000.0).contains(*p)) {
        bail!("--pressures-kpa: {p} kPa is outside what a tyre is inflated to (20 to 20000 kPa)");
    }
    for (name, v) in [
        ("--inclinations-deg", &a.inclinations_deg),
        ("--slip-angles-deg", &a.slip_angles_deg),
    ] {
        if let Some(x) = v.iter().find(|x| !(x.is_finite() && x.abs() <= 30.0)) {
            bail!("{name}: {x} deg is beyond 30 deg (the angles are in degrees)");
        }
    }
    if !a.slip_angles_deg.is_empty() && a.protocol == "cornering" {
        bail!("--slip-angles-deg sets the fixed slip angles of --protocol drive-brake; the cornering protocol sweeps the slip angle");
    }
    Ok(())
}

/// A virtual test run of the Magic Formula tyre `mf` (TTC-like protocol).
pub fn synth(mf: &kingpin_mf::MagicFormula, a: &SynthOptions) -> Result<Run> {
    let m = &mf.params;
    check_synth(a, m.FNOMIN)?;
    let loads = if a.loads.is_empty() {
        vec![0.5 * m.FNOMIN, m.FNOMIN, 1.5 * m.FNOMIN]
    } else {
        a.loads.clone()
    };
    let pressures: Vec<f64> = if a.pressures_kpa.is_empty() {
        vec![m.NOMPRES]
    } else {
        a.pressures_kpa.iter().map(|p| p * 1e3).collect()
    };
    let incl: Vec<f64> = if a.inclinations_deg.is_empty() {
        vec![0.0, 2.0, 4.0]
    } else {
        a.inclinations_deg.clone()
    }
    .iter()
    .map(|d| d.to_radians())
    .collect();
    let mut p = match a.protocol.as_str() {
        "cornering" => Protocol::cornering(loads, pressures, incl),
        "drive-brake" | "drivebrake" => {
            let sa = if a.slip_angles_deg.is_empty() {
                vec![0.0, 3.0, 6.0]
            } else {
                a.slip_angles_deg.clone()
            };
            Protocol::drive_brake(loads, pressures, incl, sa.iter().map(|d| d.to_radians()).collect())
        }
        other => bail!("unknown protocol '{other}' (cornering or drive-brake)"),
    };
    p.speed_mps = m.LONGVL;
    p.noise = if a.no_noise { Noise::none() } else { Noise::ttc_like(a.seed) };
    if a.continuous {
        p.gap_s = 0.0;
    }
    if a.rig_like {
        p = p.rig_like();
    }
    Ok(generate(mf, &p)?)
}
