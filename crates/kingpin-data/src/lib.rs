//! # kingpin-data
//!
//! Tyre test data in, tyre test data out: FSAE TTC runs (`.dat`, `.mat`), TYDEX and CSV, all
//! read into one columnar form ([`Run`]) in SI units and ISO-W signs, with the source convention,
//! units, metadata and unknown channels kept.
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
mod run;
pub mod segment;
pub mod synth;
pub mod ttc;
pub mod tydex;

pub use error::DataError;
pub use run::{Channel, Format, Meta, Run, Signal};
