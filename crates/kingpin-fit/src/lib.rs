//! # kingpin-fit
//!
//! Fitting tyre models to test data: nonlinear least squares, the per-sweep curves, and the
//! staged Magic Formula fits.
//!
//! * [`Problem`]: what is fitted — residuals and their exact Jacobian. [`ScalarProblem`] builds
//!   both from one residual function written once over [`Scalar`] (dual numbers give the
//!   Jacobian, one column per pass, rows in parallel).
//! * [`LevenbergMarquardt`]: the solver — bounded (projection onto the box), scaled (Moré's
//!   column scaling), with fixed-parameter masks and a robust loss option, reporting why it
//!   stopped, the gradient norm, the condition number and the parameters' standard errors.
//! * [`curve`]: a polynomial and the basic Magic Formula curve (B, C, D, E, Sh, Sv) on one sweep.
//! * [`sweep`]: those curves on every sweep of a run, and [`sweep::SweepTire`], a `TireModel`
//!   made of one condition's sweeps.
//! * [`mf`]: one family of the staged Magic Formula fit (Fy0, Mz0, Mx, Fx0, My, combined Fx,
//!   Fy, Mz) through the engine's own equations, with its stage reports and condition quality.
//! * [`staged`]: the whole staged fit of one or more runs: which families ([`staged::Stage`])
//!   the data supports, in which order, on which run, with progress as events.
//!
//! ## What it is for, and not for
//! Dense problems of up to a few dozen parameters and up to millions of residuals. Not for
//! sparse or large parameter sets (the solve is a dense SVD of the Jacobian).
//!
//! ## Reference
//! J. J. Moré, "The Levenberg-Marquardt algorithm: implementation and theory", Lecture Notes in
//! Mathematics 630 (1978) — scaling and the trust-region view; H. B. Nielsen, "Damping parameter
//! in Marquardt's method", IMM-REP-1999-05 — the damping update; the robust losses follow the
//! iteratively-reweighted form (B. Triggs et al., "Bundle adjustment — a modern synthesis", 2000,
//! section 3.3).

pub mod brush;
pub mod curve;
mod lm;
pub mod mf;
mod problem;
pub mod staged;
pub mod sweep;

pub use kingpin_num::scalar::{Dual, Scalar};
pub use lm::{LevenbergMarquardt, LmReport, Loss, Termination};
pub use problem::{Problem, ScalarProblem, ScalarResiduals};
