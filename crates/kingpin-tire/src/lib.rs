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
//! * [`scalar`]: `Scalar`, `Real` and dual numbers, so that models give exact derivatives;
//!   [`lanes`]: eight points at once; [`math`]: the elementary functions both use.
//!
//! ## What it is for, and not for
//! It is for passing tyre states between crates without ambiguity of sign or unit. It holds no
//! physics: models live in `kingpin-mf` (Magic Formula) and, later, `kingpin-physics`.

pub mod axes;
pub mod characteristics;
pub mod lanes;
pub mod math;
mod model;
mod point;
pub mod scalar;
pub mod units;

pub use model::{richardson, Input, ModelError, TireModel};
pub use point::{OperatingPoint, TireOutput, OUTPUT_NAMES};
