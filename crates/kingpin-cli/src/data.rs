//! `kingpin inspect`, `convert`, `synth`.

use crate::{load, ConvertArgs, DataIn, FitArgs, FitModel, InspectArgs, SynthArgs};
use anyhow::{bail, Context, Result};
use kingpin_data::csvfile::{CsvOptions, Mapping};
use kingpin_data::segment::{segment, SegmentOptions, Swept};
use kingpin_data::synth::{generate, Noise, Protocol};
use kingpin_data::{io, Run, Signal};
use serde_json::{json, Value};

pub(crate) fn read(path: &std::path::Path, input: &DataIn) -> Result<Run> {
    let mapping = match &input.map {
        Some(m) => {
            let text = std::fs::read_to_string(m).with_context(|| format!("cannot read {}", m.display()))?;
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
        "info": run.meta.info.iter().map(|(k, v)| (k.clone(), json!(v))).collect::<serde_json::Map<String, Value>>(),
    })
}

pub fn inspect(a: InspectArgs) -> Result<i32> {
    let mut all = Vec::new();
    for f in &a.files {
        let run = read(f, &a.input)?;
        let s = summary(f, &run);
        if !a.json {
            print_summary(&s);
        }
        all.push(s);
    }
    if a.json {
        let v = if all.len() == 1 { all.remove(0) } else { Value::Array(all) };
        println!("{}", serde_json::to_string_pretty(&v)?);
    }
    Ok(0)
}

fn print_summary(s: &Value) {
    let f = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    println!("{}", s["file"].as_str().unwrap_or(""));
    println!(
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
    println!("  channels: {}", ch.join(", "));
    if s["nan_rows"]["count"].as_u64().unwrap_or(0) > 0 {
        println!("  rows with NaN: {} (first: {})", s["nan_rows"]["count"], s["nan_rows"]["first"]);
    }
    let list = |k: &str, scale: f64, unit: &str| {
        let v: Vec<String> = s["conditions"][k]
            .as_array()
            .into_iter()
            .flatten()
            .map(|x| format!("{:.4}", f(x) * scale))
            .collect();
        println!("  {k}: {} {unit}", v.join(", "));
    };
    list("load_n", 1.0, "N");
    list("pressure_pa", 1e-3, "kPa");
    list("inclination_rad", 180.0 / std::f64::consts::PI, "deg");
    list("speed_mps", 3.6, "km/h");
    println!(
        "  {:>4} {:>8} {:>8} {:>7} {:>10} {:>8} {:>8} {:>7} {:>8}",
        "#", "start", "end", "kind", "swept", "Fz N", "P kPa", "IA deg", "V km/h"
    );
    for (i, g) in s["segments"].as_array().into_iter().flatten().enumerate() {
        println!(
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
}

pub fn convert(a: ConvertArgs) -> Result<i32> {
    let mut run = read(&a.input_file, &a.input)?;
    let (n, first) = run.nan_rows();
    if n > 0 {
        if a.drop_nan {
            run.drop_nan_rows();
            eprintln!("dropped {n} rows with NaN (first: {first:?})");
        } else {
            eprintln!("warning: {n} rows have NaN (first: {first:?}); kept (use --drop-nan to drop them)");
        }
    }
    io::write(&run, &a.output, a.to_convention)?;
    eprintln!(
        "{} samples, {} channels written to {}",
        run.len(),
        run.channels.len(),
        a.output.display()
    );
    Ok(0)
}

pub fn synth(a: SynthArgs) -> Result<i32> {
    let mf = load(&a.tir)?;
    let m = &mf.params;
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
    let run = generate(&mf, &p)?;
    io::write(&run, &a.output, a.to_convention)?;
    let n_fz = run.signal(Signal::Fz).map_or(0, |v| v.len());
    eprintln!(
        "{n_fz} samples ({:.0} s) written to {}",
        run.duration().unwrap_or(0.0),
        a.output.display()
    );
    Ok(0)
}

/// `kingpin fit --model poly`: per-sweep polynomial and basic Magic Formula curve, as a table.
fn fit_poly(a: &FitArgs) -> Result<i32> {
    use std::fmt::Write as _;
    if a.order == 0 || a.order > 15 {
        bail!("--order must be 1 to 15, got {}", a.order);
    }
    let mut out = String::new();
    let _ = write!(
        out,
        "file,segment,kind,swept,load_N,inclination_rad,pressure_Pa,r2_poly,slope_at_zero_poly,slope_at_zero_magic,B,C,D,E,Sh,Sv,peak,peak_at,shift,scale"
    );
    for i in 0..=a.order {
        let _ = write!(out, ",t{i}");
    }
    out.push('\n');
    let mut n = 0usize;
    for f in &a.files {
        let run = read(f, &a.input)?;
        let seg = segment(&run, &SegmentOptions::default());
        let sweeps = kingpin_fit::sweep::fit_sweeps(&run, &seg, Some(a.order), a.include_warmup);
        for s in &sweeps {
            let Some(p) = &s.poly else { continue };
            let sg = &seg.segments[s.segment];
            let (xs, ys) = match s.swept {
                Swept::SlipAngle => (run.signal(Signal::SlipAngle), run.signal(Signal::Fy)),
                Swept::SlipRatio => (run.signal(Signal::SlipRatio), run.signal(Signal::Fx)),
            };
            let (Some(xs), Some(ys)) = (xs, ys) else { continue };
            let (x, y) = (&xs[sg.start..sg.end], &ys[sg.start..sg.end]);
            let r2 = kingpin_fit::curve::quality(y, |i| p.eval(x[i])).r2;
            let m = s.magic;
            let _ = write!(
                out,
                "{},{},{:?},{:?},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
                f.display(),
                s.segment,
                s.kind,
                s.swept,
                s.load_n,
                s.inclination_rad,
                s.pressure_pa,
                r2,
                p.derivative(0.0),
                s.stiffness_at_zero,
                m.b,
                m.c,
                m.d,
                m.e,
                m.sh,
                m.sv,
                s.peak.0,
                s.peak.1,
                p.shift,
                p.scale
            );
            for c in &p.coeffs {
                let _ = write!(out, ",{c}");
            }
            out.push('\n');
            n += 1;
        }
    }
    if n == 0 {
        bail!("nothing to fit: the data has no slip-angle or slip-ratio sweeps");
    }
    let tmp = a.output.with_extension("csv.tmp");
    std::fs::write(&tmp, out).with_context(|| format!("cannot write {}", tmp.display()))?;
    std::fs::rename(&tmp, &a.output).with_context(|| format!("cannot write {}", a.output.display()))?;
    eprintln!(
        "written {} ({n} sweeps; SI, ISO-W; polynomial in t = (x - shift) / scale, coefficients t0..t{})",
        a.output.display(),
        a.order
    );
    Ok(0)
}

pub fn fit(a: FitArgs) -> Result<i32> {
    use kingpin_fit::mf::StageReport;
    use kingpin_mf::MagicFormula;
    let fittyp = match a.model {
        FitModel::Mf61 => 61,
        FitModel::Mf62 => 62,
        FitModel::Mf52 => 6,
        FitModel::Poly => return fit_poly(&a),
    };
    let template = match &a.template {
        Some(t) => load(t)?,
        None => MagicFormula::from_tir_str(&format!("[MODEL]\nFITTYP = {fittyp}\n")).map_err(anyhow::Error::from)?,
    };
    let want_version = match fittyp {
        62 => kingpin_mf::MfVersion::Mf62,
        6 => kingpin_mf::MfVersion::Mf52,
        _ => kingpin_mf::MfVersion::Mf61,
    };
    if template.version != want_version {
        bail!(
            "the template is {} but --model asks for {want_version}: pass a template of that version or the matching --model",
            template.version
        );
    }
    let mut runs = Vec::new();
    for f in &a.files {
        let t0 = std::time::Instant::now();
        let run = read(f, &a.input)?;
        let mut seg = segment(&run, &SegmentOptions::default());
        if a.include_warmup {
            seg.include_warmups();
        }
        eprintln!(
            "{}: {} samples, {} sweeps (read and segmented in {:.1} s)",
            f.display(),
            run.len(),
            seg.segments.len(),
            t0.elapsed().as_secs_f64()
        );
        if want_version == kingpin_mf::MfVersion::Mf52 && seg.levels.pressure_pa.len() > 1 {
            eprintln!(
                "warning: {} has {} pressure levels but MF 5.2 has no pressure terms: they are fitted as one tyre",
                f.display(),
                seg.levels.pressure_pa.len()
            );
        }
        runs.push((f.clone(), run, seg));
    }
    if let Some(f) = a.nominal_load {
        if !(f.is_finite() && f > 0.0) {
            bail!("--nominal-load must be a positive load in N, got {f}");
        }
    }
    if let Some(p) = a.nominal_pressure {
        if !(p.is_finite() && p > 0.0) {
            bail!("--nominal-pressure must be a positive pressure in Pa, got {p}");
        }
    }
    if a.holdout.is_some_and(|k| k < 2) {
        bail!("--holdout K needs K >= 2 (every K-th sweep is held out)");
    }
    let staged_opts = kingpin_fit::staged::StagedOptions {
        stages: a.stages.clone(),
        unloaded_radius: a.unloaded_radius,
        template_given: a.template.is_some(),
        nominal_load: a.nominal_load,
        nominal_pressure: a.nominal_pressure,
        holdout: a.holdout,
        seed: a.seed,
        starts: a.starts,
    };
    let named: Vec<(String, &Run, &kingpin_data::segment::Segmentation)> =
        runs.iter().map(|(f, r, s)| (f.display().to_string(), r, s)).collect();
    // a bar over each family's sub-stages (nominal, load, camber, pressure; twice with a
    // hold-out), drawn only when stderr is a terminal
    let mut bar: Option<indicatif::ProgressBar> = None;
    let mut started = 0u64;
    let mut on = |e: kingpin_fit::staged::Event| {
        use kingpin_fit::staged::Event;
        match e {
            Event::Warning(w) => eprintln!(
                "{}",
                if w.starts_with("unloaded radius") {
                    w
                } else {
                    format!("warning: {w}")
                }
            ),
            Event::Sweeps { secs, .. } => eprintln!("  (sweep curve fits: {secs:.1} s)"),
            Event::FamilyStart { name, run, subs } => {
                eprintln!("fitting {name} on {run} ...");
                let b = indicatif::ProgressBar::new(subs)
                    .with_style(
                        indicatif::ProgressStyle::with_template("  {prefix:<4} [{bar:24}] {pos}/{len} {msg} ({elapsed})")
                            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
                    )
                    .with_prefix(name);
                b.enable_steady_tick(std::time::Duration::from_millis(120));
                bar = Some(b);
                started = 0;
            }
            Event::SubStage { name, validating } => {
                if let Some(b) = &bar {
                    // the position counts the sub-stages done; the message names the running one
                    b.set_position(started);
                    started += 1;
                    if started > b.length().unwrap_or(0) {
                        b.set_length(started);
                    }
                    b.set_message(format!("{}{name}", if validating { "validating " } else { "fitting " }));
                }
            }
            Event::FamilyDone { family, secs } => {
                if let Some(b) = bar.take() {
                    b.finish_and_clear();
                }
                eprintln!("  ({}: {secs:.1} s)", family.name);
                print_family(family);
            }
        }
    };
    let staged = kingpin_fit::staged::fit_runs(&named, &template, &staged_opts, &mut on)?;
    let model = staged.model;
    let mut reports: Vec<(String, StageReport)> = Vec::new();
    let mut conditions: Vec<Value> = Vec::new();
    let mut families: Vec<crate::fitreport::Family> = Vec::new();
    for fam in &staged.families {
        let f = &runs[fam.run].0;
        for s in &fam.fit.stages {
            reports.push((f.display().to_string(), s.clone()));
        }
        families.push(crate::fitreport::Family {
            which: fam.which,
            name: fam.name,
            run: fam.run,
            conditions: fam.fit.conditions.clone(),
            holdout_conditions: fam.fit.holdout_conditions.clone(),
        });
        conditions.push(json!({
            "file": f.display().to_string(),
            "family": fam.name,
            "conditions": fam.fit.conditions,
            "holdout_conditions": fam.fit.holdout_conditions,
        }));
    }
    let check = kingpin_mf::check::check(&model);
    // atomic write: a temporary file beside the target, then a rename
    let tmp = a.output.with_extension("tir.tmp");
    std::fs::write(&tmp, model.to_tir()).with_context(|| format!("cannot write {}", tmp.display()))?;
    std::fs::rename(&tmp, &a.output).with_context(|| format!("cannot write {}", a.output.display()))?;
    eprintln!(
        "written {} ({}; tir check: {})",
        a.output.display(),
        model.version,
        if check.usable() { "usable" } else { "UNUSABLE" }
    );
    if let Some(dir) = &a.report {
        let r = crate::fitreport::report(&model, &runs, &families, &reports, &a.output);
        let p = r.write_with(dir, a.png)?;
        eprintln!("report written to {}", p.display());
    }
    if let Some(j) = &a.json {
        let v = json!({
            "output": a.output.display().to_string(),
            "usable": check.usable(),
            "stages": reports.iter().map(|(f, s)| json!({"file": f, "report": s})).collect::<Vec<_>>(),
            "conditions": conditions,
        });
        std::fs::write(j, serde_json::to_string_pretty(&v)?).with_context(|| format!("cannot write {}", j.display()))?;
    }
    Ok(if check.usable() { 0 } else { 1 })
}

/// One fitted family's lines on stderr: each stage's outcome, its hold-out quality, and the
/// worst condition.
fn print_family(fam: &kingpin_fit::staged::FamilyFit) {
    use kingpin_mf::PureForce;
    let unit = if matches!(fam.which, PureForce::Mz0 | PureForce::Mx | PureForce::My | PureForce::Mz) {
        "N m"
    } else {
        "N"
    };
    let fit = &fam.fit;
    for s in &fit.stages {
        eprintln!(
            "  {:<14} {:>6} samples  {:>2} coefficients  {:?} after {} iterations  RMSE {:.2} {unit}  R^2 {:.5}{}",
            s.name,
            s.samples,
            s.params.len(),
            s.solver.termination,
            s.solver.iterations,
            s.quality.rmse,
            s.quality.r2,
            if s.unidentifiable.is_empty() {
                String::new()
            } else {
                format!("  not identifiable: {}", s.unidentifiable.join(", "))
            }
        );
        if s.starts > 1 {
            eprintln!(
                "  {:<14} best of {} starts: start {} (0 = from the sweep fits)",
                "", s.starts, s.best_start
            );
        }
        if let Some(h) = s.holdout {
            eprintln!(
                "  {:<14} {:>6} held out                                        RMSE {:.2} {unit}  R^2 {:.5}  RMSE/peak {:.2} %",
                "",
                s.holdout_samples,
                h.rmse,
                h.r2,
                100.0 * h.nrmse
            );
        }
    }
    for (what, conds) in [("conditions", &fit.conditions), ("held-out conditions", &fit.holdout_conditions)] {
        let Some(w) = conds.iter().max_by(|a, b| a.quality.nrmse.total_cmp(&b.quality.nrmse)) else {
            continue;
        };
        eprintln!(
            "  {:<14} {} {what}; worst RMSE/peak {:.2} % at Fz {:.0} N, IA {:.2} deg, P {:.1} kPa{}",
            "",
            conds.len(),
            100.0 * w.quality.nrmse,
            w.load_n,
            w.inclination_rad.to_degrees(),
            w.pressure_pa / 1e3,
            if w.fixed_slip != 0.0 {
                format!(", SA {:.1} deg", w.fixed_slip.to_degrees())
            } else {
                String::new()
            }
        );
    }
}
