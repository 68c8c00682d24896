//! Helpers shared by the CLI tests.
#![allow(dead_code)]

use assert_cmd::Command;
use std::path::PathBuf;

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// A fixture property file's path.
pub fn tir(name: &str) -> String {
    root().join("tests/fixtures/tir").join(name).display().to_string()
}

/// The binary, run from the repository root with a fixed terminal width and no colours.
pub fn kingpin() -> Command {
    let mut c = Command::cargo_bin("kingpin").expect("binary");
    c.current_dir(root()).env("COLUMNS", "100").env_remove("TERM");
    c
}

/// Write `text` to `file`, run `kingpin <command> <file>`, expect exit code 2 and a message
/// that names the file and contains `msg`.
pub fn refuses(command: &str, file: &std::path::Path, text: &str, msg: &str) {
    std::fs::write(file, text).expect("write");
    let o = kingpin().args([command, file.to_str().expect("path")]).assert().code(2);
    let err = String::from_utf8_lossy(&o.get_output().stderr).to_string();
    let name = file.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    assert!(err.contains(msg) && err.contains(&name), "{msg}: {err}");
}
