//! # kingpin
//!
//! Kingpin's chain as a library: from tyre test data to a steering design. This crate is what
//! the `kingpin` binary and the Python package call; each module is one job of the chain with
//! its file format, its run (hand-offs in memory, no temporary files) and its report:
//!
//! - [`tyre`]: any tyre behind one function (`.tir`, physical `.toml`, test data).
//! - [`data`]: reading test data with the user's convention and units, the inspect summary,
//!   virtual test runs.
//! - [`eval`]: a Magic Formula over a table of operating points, streamed in bounded memory.
//! - [`fit`]: the fit front end (staged Magic Formula or per-sweep polynomials) with typed
//!   options, and its report.
//! - [`characteristics`]: `analyze` and `compare` (key numbers, differences, ranking).
//! - [`doe`], [`steer`], [`eps`], [`rig`], [`study`]: the set-up by design of experiments, the
//!   steering geometry and loads, the EPS resistant torque, the virtual rig on the physical
//!   tyre, and the whole chain from one study file.
//!
//! ## What it is not for
//! The physics is in the crates below (`kingpin-mf`, `kingpin-steer`, `kingpin-physics`, ...);
//! this crate only orchestrates them. It prints nothing: progress comes as events or notes, text
//! summaries as strings, and the caller decides where they go.
//!
//! With the `clap` feature the option types derive `clap::Args`, so the binary's arguments are
//! these types (one definition of each option and its help text).

/// `writeln!` into a String (formatting into a String cannot fail).
macro_rules! outln {
    ($out:expr, $($t:tt)*) => {{
        use std::fmt::Write as _;
        let _ = writeln!($out, $($t)*);
    }};
}

pub mod calibrate;
pub mod characteristics;
pub mod data;
pub mod doe;
pub mod eps;
pub mod eval;
pub mod gear;
pub mod lap;
pub mod rig;
pub mod steer;
pub mod study;

pub mod error;
pub mod files;
pub mod fit;

pub mod tyre;
pub mod ymd;

#[doc(hidden)]
pub mod fuzz;

pub use error::{Context, Error, Result};
