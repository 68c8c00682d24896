//! # kingpin-num
//!
//! The numerics under Kingpin's models, apart from any tyre:
//!
//! * [`scalar`]: the `Scalar` and `Real` traits, so that one implementation of a model serves
//!   plain evaluation (`f64`), several points at once (lanes) and exact derivatives
//!   (forward-mode dual numbers, `Dual`).
//! * [`lanes`]: `F64x8`, eight `f64` lanes with their masks, in portable code the compiler
//!   vectorises (AVX2 and AVX-512 kernels are `kingpin-mf`'s, built on these types).
//! * [`math`]: the elementary functions (atan, sin, cos, exp, ln, ...) for the lanes, with
//!   polynomial coefficients derived by `tools/lanes_coefficients.py`.
//!
//! ## What it is for, and not for
//! For writing a model's equations once and running them on one point, eight points, or dual
//! numbers. Not a general SIMD or automatic-differentiation library: it has exactly the
//! operations the Magic Formula and the fitter need, and no tyre, unit or sign convention.

pub mod lanes;
pub mod math;
pub mod scalar;
