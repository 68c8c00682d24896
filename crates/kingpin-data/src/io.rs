//! Reading and writing by file extension.

use crate::csvfile::{self, CsvOptions};
use crate::error::{io, DataError};
use crate::run::Run;
use crate::{ttc, tydex};
use kingpin_tire::axes::Convention;
use std::path::Path;

/// The sign convention a format uses unless told otherwise: TTC files are SAE, TYDEX is ISO,
/// CSV is ISO-W.
pub fn default_convention(path: &Path) -> Convention {
    match ext(path).as_str() {
        "dat" | "mat" => Convention::Sae,
        _ => Convention::IsoW,
    }
}

fn ext(path: &Path) -> String {
    path.extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default()
}

/// Read `.dat`, `.mat`, `.tdx` or `.csv`. `convention` overrides the format's default; `csv`
/// gives units or a mapping for CSV files.
pub fn read(path: impl AsRef<Path>, convention: Option<Convention>, csv: Option<&CsvOptions>) -> Result<Run, DataError> {
    let path = path.as_ref();
    let conv = convention.unwrap_or_else(|| default_convention(path));
    match ext(path).as_str() {
        "dat" | "txt" => ttc::read_dat(path, conv),
        "mat" => ttc::read_mat(path, conv),
        "tdx" => tydex::read(path, conv),
        "csv" => {
            let mut o = csv.cloned().unwrap_or_default();
            o.convention = conv;
            csvfile::read(path, &o)
        }
        e => Err(DataError::Format {
            file: path.display().to_string(),
            message: format!("unknown extension '.{e}' (expected .dat, .mat, .tdx or .csv)"),
        }),
    }
}

/// Write `.dat`, `.mat`, `.tdx` or `.csv` in `convention` (the format's default when `None`).
pub fn write(run: &Run, path: impl AsRef<Path>, convention: Option<Convention>) -> Result<(), DataError> {
    let path = path.as_ref();
    let conv = convention.unwrap_or_else(|| default_convention(path));
    let bytes = match ext(path).as_str() {
        "dat" | "txt" => ttc::write_dat(run, conv).into_bytes(),
        "mat" => ttc::write_mat(run, conv),
        "tdx" => tydex::write(run, conv).into_bytes(),
        "csv" => csvfile::write(run, conv).into_bytes(),
        e => {
            return Err(DataError::Format {
                file: path.display().to_string(),
                message: format!("cannot write '.{e}' (write .dat, .mat, .tdx or .csv)"),
            })
        }
    };
    // atomically: a temporary file beside the target, then a rename (an interrupted write
    // leaves the old file or the new one, never half of one)
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.kingpin-tmp"));
    std::fs::write(&tmp, bytes).map_err(|e| io(&tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        io(path, e)
    })
}
