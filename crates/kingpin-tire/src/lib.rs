//! # kingpin-tire
//!
//! The shared vocabulary of Kingpin: what every tyre model, data reader, fitter and steering
//! calculation agrees on.
//!
//! * [`OperatingPoint`]: the inputs of a steady-state tyre model (Fz, kappa, alpha, gamma, phit,
//!   Vx, pressure), always SI and ISO-W.
//! * [`TireOutput`]: the full steady-state output set (forces, moments, radii, contact patch,
//!   stiffnesses, relaxation lengths), the 30 quantities MFeval reports.
//! * [`axes`]: the axis conventions ISO-W, SAE and adapted ISO, with conversions to and from
//!   ISO-W. Conversions happen only at file and CLI boundaries.
//! * [`units`]: unit names and their SI factors, the one place where units are converted.
//! * [`TireModel`]: the trait that analysis and steering code use for any tyre model.
//! * [`ReadAs`]: a model whose file was made in another convention's signs, read in ISO-W.
//!
//! ## What it is for, and not for
//! It is for passing tyre states between crates without ambiguity of sign or unit. It holds no
//! physics and no numerics: models live in `kingpin-mf` (Magic Formula) and `kingpin-physics`
//! (the brush tyre), the numerics they are written in in `kingpin-num`, and what is computed
//! from a tyre (characteristics, design of experiments) in `kingpin-analysis`.

pub mod axes;
mod model;
mod point;
pub mod signs;
pub mod units;

pub use model::{richardson, Input, ModelError, Source, Sources, Tested, TireModel, Validity};
pub use point::{OperatingPoint, TireOutput, OUTPUT_NAMES};
pub use signs::ReadAs;
