//! # kingpin-data
//!
//! Tyre test data in, tyre test data out: FSAE TTC runs (`.dat`, `.mat`), TYDEX and CSV, all
//! read into one columnar form ([`Run`]) in SI units and ISO-W signs, with the source convention,
//! units, metadata and unknown channels kept.
//!
//! * `run`: the one in-memory form, [`Run`] (named columns tagged with a [`Signal`], metadata).
//! * [`ttc`], [`mat`] (and `mat73`, MAT v7.3 through HDF5), [`tydex`], [`csvfile`]: the
//!   formats; [`io`] reads and writes by extension.
//! * [`plausible`]: channels whose values cannot be in the unit they are said to be in.
//! * [`segment`]: a run cut into sweeps with their condition levels, warm-ups and repeats.
//! * [`filter`]: decimation, revolution averages, zero-phase Butterworth, mirroring.
//! * [`synth`]: TTC-like virtual runs from any tyre model, with seeded noise.
//!
//! ## What it is for, and not for
//! For reading, converting, cleaning and cutting steady-state force-and-moment test runs.
//! Not for time-domain signal processing beyond the filters a tyre engineer expects.

pub mod csvfile;
mod error;
pub mod filter;
pub mod io;
pub mod mat;
mod mat73;
pub mod plausible;
mod run;
pub mod segment;
pub mod synth;
pub mod ttc;
pub mod tydex;

pub use error::DataError;
pub use run::{Channel, Format, Meta, Run, Signal};
