//! `kingpin inspect`, `convert`, `synth`, `fit`.

use crate::{load, ConvertArgs, FitArgs, InspectArgs, SynthArgs};
use anyhow::Result;
use kingpin::data::{read, summary, summary_text};
use kingpin_data::{io, Signal};
use serde_json::Value;

pub fn inspect(a: InspectArgs) -> Result<i32> {
    let mut all = Vec::new();
    for f in &a.files {
        let run = read(f, &a.input)?;
        let s = summary(f, &run);
        let warnings: Vec<String> = s["warnings"]
            .as_array()
            .into_iter()
            .flatten()
            .filter_map(|w| w.as_str().map(String::from))
            .collect();
        crate::warn_all(&warnings);
        if !a.json {
            say!("{}", kingpin_report::html::tidy_zeros(&summary_text(&s)));
        }
        all.push(s);
    }
    if a.json {
        let v = if all.len() == 1 { all.remove(0) } else { Value::Array(all) };
        sayln!("{}", serde_json::to_string_pretty(&v)?);
    }
    Ok(0)
}

pub fn convert(a: ConvertArgs) -> Result<i32> {
    let map = a.input.map.as_deref();
    crate::guard_paths(&[&a.output], &[&[a.input_file.as_path()], map.as_slice()].concat())?;
    let mut run = read(&a.input_file, &a.input)?;
    crate::warn_all(&kingpin::data::warnings(&a.input_file, &run));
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
    crate::guard_paths(&[&a.output], &[&a.tir])?;
    let mf = load(&a.tir)?;
    // virtual data from an unusable or incomplete tyre would be taken for a tyre's
    crate::warn_all(&kingpin::tyre::vet(&mf, kingpin::tyre::Checks::default())?);
    let run = kingpin::data::synth(&mf, &a.synth)?;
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
    let (out, n) = kingpin::fit::poly_table(&a.files, &a.input, &a.job, &mut |p| {
        if let kingpin::fit::Progress::Note(n) = p {
            eprintln!("note: {n}");
        }
    })?;
    kingpin::files::write_atomic(&a.output, out.as_bytes())?;
    eprintln!(
        "written {} ({n} sweeps; SI, ISO-W; polynomial in t = (x - shift) / scale, coefficients t0..t{})",
        a.output.display(),
        a.job.order
    );
    Ok(0)
}

/// The staged fit's progress on stderr: a line per file read, the warnings, a bar over each
/// family's sub-stages (only when stderr is a terminal), and each family's result lines.
pub(crate) struct FitProgress {
    bar: Option<indicatif::ProgressBar>,
    started: u64,
}

impl FitProgress {
    pub(crate) fn new() -> FitProgress {
        FitProgress { bar: None, started: 0 }
    }

    pub(crate) fn on(&mut self, p: kingpin::fit::Progress) {
        use kingpin::fit::Progress;
        use kingpin_fit::staged::Event;
        match p {
            Progress::Read { run, secs } => {
                eprintln!(
                    "{}: {} samples, {} sweeps (read and segmented in {secs:.1} s)",
                    run.path.display(),
                    run.run.len(),
                    run.segments.segments.len(),
                );
                if run.segments.skipped > 0 {
                    eprintln!(
                        "warning: {}: {} samples skipped (a non-finite Fz, P, IA, V, SA or SR); the sweeps around them are used",
                        run.path.display(),
                        run.segments.skipped
                    );
                }
            }
            Progress::Warning(w) | Progress::Fit(Event::Warning(w)) => eprintln!(
                "{}",
                if w.starts_with("unloaded radius") {
                    w
                } else {
                    format!("warning: {w}")
                }
            ),
            Progress::Note(n) => eprintln!("note: {n}"),
            Progress::Fit(Event::Sweeps { secs, .. }) => eprintln!("  (sweep curve fits: {secs:.1} s)"),
            Progress::Fit(Event::FamilyStart { name, run, subs }) => {
                eprintln!("fitting {name} on {run} ...");
                let b = indicatif::ProgressBar::new(subs)
                    .with_style(
                        indicatif::ProgressStyle::with_template("  {prefix:<4} [{bar:24}] {pos}/{len} {msg} ({elapsed})")
                            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
                    )
                    .with_prefix(name);
                b.enable_steady_tick(std::time::Duration::from_millis(120));
                self.bar = Some(b);
                self.started = 0;
            }
            Progress::Fit(Event::SubStage { name, validating }) => {
                if let Some(b) = &self.bar {
                    // the position counts the sub-stages done; the message names the running one
                    b.set_position(self.started);
                    self.started += 1;
                    if self.started > b.length().unwrap_or(0) {
                        b.set_length(self.started);
                    }
                    b.set_message(format!("{}{name}", if validating { "validating " } else { "fitting " }));
                }
            }
            Progress::Fit(Event::FamilyDone { family, secs }) => {
                if let Some(b) = self.bar.take() {
                    b.finish_and_clear();
                }
                eprintln!("  ({}: {secs:.1} s)", family.stage.name());
                eprint!("{}", kingpin::fit::family_text(family));
            }
        }
    }
}

pub fn fit(a: FitArgs) -> Result<i32> {
    // every output against every input, and writable, before reading or fitting anything
    let mut inputs: Vec<&std::path::Path> = a.files.iter().map(|f| f.as_path()).collect();
    inputs.extend(a.job.template.as_deref());
    inputs.extend(a.input.map.as_deref());
    let mut outputs = vec![a.output.as_path()];
    outputs.extend(a.json.as_deref());
    crate::guard_paths(&outputs, &inputs)?;
    if let Some(dir) = &a.report {
        kingpin::files::check_folder(dir, &inputs)?;
    }
    if a.job.model == kingpin::fit::FitModel::Poly {
        return fit_poly(&a);
    }
    let mut progress = FitProgress::new();
    let fitted = kingpin::fit::fit_files(&a.files, &a.input, &a.job, &mut |p| progress.on(p))?;
    let usable = fitted.check.usable();
    if !usable {
        let why: Vec<String> = fitted
            .check
            .of(kingpin_mf::check::Severity::Error)
            .map(|f| f.message.clone())
            .collect();
        anyhow::bail!(
            "the fitted tyre fails `tir check` ({}); {} is not written",
            why.join("; "),
            a.output.display()
        );
    }
    kingpin::files::write_atomic(&a.output, fitted.model.to_tir().as_bytes())?;
    eprintln!(
        "written {} ({}; tir check: {})",
        a.output.display(),
        fitted.model.version,
        if usable { "usable" } else { "UNUSABLE" }
    );
    if let Some(dir) = &a.report {
        let p = fitted.report(&a.output).write_with(dir, a.png)?;
        eprintln!("report written to {}", p.display());
    }
    if let Some(j) = &a.json {
        let v = fitted.to_json(Some(&a.output));
        kingpin::files::write_atomic(j, serde_json::to_string_pretty(&v)?.as_bytes())?;
    }
    Ok(if usable { 0 } else { 1 })
}
