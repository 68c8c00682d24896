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
