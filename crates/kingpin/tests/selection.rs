//! Choosing what to fit: `--only` / `--exclude` by condition and sweep number, and a selection
//! file; the fit uses the chosen sweeps only, its ranges and tested levels are theirs, and a
//! value that picks nothing is an error naming the data's levels.

use kingpin::data::DataOptions;
use kingpin::fit::{apply_selection, fit_files, read_runs, FitJob};
use kingpin_data::segment::Kind;
use kingpin_fit::staged::Stage;
use std::path::PathBuf;

fn run_file() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/ttc/synthetic_cornering_subset.dat")
}

/// An error with its causes, as the CLI prints it.
fn chain(e: &dyn std::error::Error) -> String {
    let mut out = e.to_string();
    let mut s = e.source();
    while let Some(c) = s {
        out.push_str(": ");
        out.push_str(&c.to_string());
        s = c.source();
    }
    out
}

fn excluded(job: &FitJob) -> Result<Vec<usize>, String> {
    let mut runs = read_runs(&[run_file()], &DataOptions::default(), false, &mut |_| {}).expect("reads");
    apply_selection(&mut runs, job, &mut |_| {}).map_err(|e| chain(&e))?;
    Ok(runs[0]
        .segments
        .segments
        .iter()
        .enumerate()
        .filter(|(_, s)| s.kind == Kind::Excluded)
        .map(|(k, _)| k + 1)
        .collect())
}

#[test]
fn only_and_exclude_pick_sweeps_by_condition_and_number() {
    // the shipped subset: 39 sweeps, 13 a pressure (83, 69, 97 kPa in that order), IA 0/2/4 deg
    let job = |only: &[&str], exclude: &[&str]| FitJob {
        only: only.iter().map(|s| s.to_string()).collect(),
        exclude: exclude.iter().map(|s| s.to_string()).collect(),
        ..FitJob::default()
    };
    let all: Vec<usize> = (1..=39).collect();
    // only 83 kPa: sweeps 1-13 kept
    assert_eq!(excluded(&job(&["pressure-kpa=83"], &[])).expect("ok"), all[13..].to_vec());
    // and IA 0: sweeps 1-3 of them
    let e = excluded(&job(&["pressure-kpa=83", "ia-deg=0"], &[])).expect("ok");
    assert_eq!(39 - e.len(), 3);
    assert!(!e.contains(&1) && !e.contains(&2) && !e.contains(&3));
    // exclude by number and range, and a load: union
    let e = excluded(&job(&[], &["sweep=1,5-7", "load-n=1557"])).expect("ok");
    for k in [1, 5, 6, 7, 3, 8, 13] {
        assert!(e.contains(&k), "{k} in {e:?}");
    }
    // errors name the levels and do not change anything
    let err = excluded(&job(&["pressure-kpa=150"], &[])).expect_err("no such level");
    assert!(
        err.contains("no sweep of the data is at it") && err.contains("69.0, 83.0, 97.0 kPa"),
        "{err}"
    );
    for (spec, msg) in [
        ("sweep=0", "sweep numbers start at 1"),
        ("sweep=7-3", "a range runs upwards"),
        ("sweep=2:4", "the file before ':' is its position, 1 to 1"),
        ("load", "takes KEY=VALUES"),
        ("ia-deg=x", "'x' is not a number"),
        ("tread=1", "unknown key 'tread'"),
    ] {
        let err = excluded(&job(&[spec], &[])).expect_err(spec);
        assert!(err.contains(msg), "{spec}: {err}");
    }
    let err = excluded(&job(&[], &["pressure-kpa=69,83,97"])).expect_err("nothing left");
    assert!(err.contains("leaves no sweep to fit"), "{err}");
}

#[test]
fn a_selection_file_and_the_fit_of_the_selection() {
    let dir = std::env::temp_dir().join(format!("kingpin-selection-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let sel = dir.join("select.toml");
    std::fs::write(&sel, "[only]\npressure_kpa = [83]\n\n[exclude]\nsweeps = [\"1-2\", 13]\n").expect("write");
    let job = FitJob {
        select: Some(sel.clone()),
        stages: vec![Stage::Fy0],
        starts: 1,
        ..FitJob::default()
    };
    let e = excluded(&job).expect("file");
    assert_eq!(e.len(), 39 - 10);
    assert!(e.contains(&1) && e.contains(&2) && e.contains(&13) && !e.contains(&3));
    // the fit is of the selection: one pressure level, the file's pressure range is that level's
    let fitted = fit_files(&[run_file()], &DataOptions::default(), &job, &mut |_| {}).expect("fits");
    let p = fitted.model.provenance().expect("provenance");
    assert_eq!(p.pressures.len(), 1, "{:?}", p.pressures);
    assert!((p.pressures[0] - 83e3).abs() < 2e3);
    let m = &fitted.model.params;
    assert!(m.PRESMIN > 80e3 && m.PRESMAX < 86e3, "{} {}", m.PRESMIN, m.PRESMAX);
    assert!(fitted.notes.iter().chain(&fitted.warnings).all(|n| !n.contains("Ey reached")));
    // a bad file is an error naming it
    std::fs::write(&sel, "[keep]\nload_n = [1]\n").expect("write");
    let err = excluded(&job).expect_err("bad table");
    assert!(err.contains("unknown table [keep]"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
