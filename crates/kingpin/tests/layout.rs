//! The facade's shape: a folder per job, each with its `spec` (what it is asked), its `run` (to
//! a typed outcome), its `text` (what the command prints) and its `report`; a report depends on
//! its run, never the other way round, and no job reaches up into the study that chains them.

use std::path::{Path, PathBuf};

const JOBS: [&str; 9] = ["fit", "characteristics", "doe", "steer", "eps", "rig", "study", "lap", "ymd"];

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn each_job_is_a_folder_whose_run_never_reaches_its_text_or_report() {
    for job in JOBS {
        let dir = src().join(job);
        for part in ["mod", "spec", "run", "text", "report"] {
            assert!(dir.join(format!("{part}.rs")).exists(), "{job}/{part}.rs");
        }
        assert!(!src().join(format!("{job}.rs")).exists(), "{job}.rs beside {job}/");
        for (part, never) in [
            ("spec", &["super::run", "super::text", "super::report", "super::rank"][..]),
            ("run", &["super::text", "super::report"][..]),
            ("text", &["super::report"][..]),
        ] {
            let text = read(&dir.join(format!("{part}.rs")));
            for n in never {
                assert!(!text.contains(n), "{job}/{part}.rs uses {n}");
            }
            // nor another job's text or report
            for other in JOBS {
                for layer in ["text", "report"] {
                    let path = format!("crate::{other}::{layer}");
                    assert!(!text.contains(&path), "{job}/{part}.rs uses {path}");
                }
            }
        }
    }
    assert!(!src().join("report").exists(), "the reports live in their jobs' folders");
}

#[test]
fn no_job_reaches_up_into_the_study() {
    for entry in std::fs::read_dir(src()).expect("src") {
        let p = entry.expect("entry").path();
        let files: Vec<PathBuf> = if p.is_dir() {
            if p.ends_with("study") {
                continue;
            }
            std::fs::read_dir(&p).expect("dir").map(|e| e.expect("e").path()).collect()
        } else {
            vec![p]
        };
        for f in files.iter().filter(|f| f.extension().is_some_and(|e| e == "rs")) {
            // the crate root, and the fuzzing entry points of every parser (the study file's too)
            if f.ends_with("lib.rs") || f.ends_with("fuzz.rs") {
                continue;
            }
            assert!(!read(f).contains("crate::study"), "{} uses the study", f.display());
        }
    }
}
