//! `kingpin doe STUDY.toml`: camber, pressure and caster by design of experiments (seed 001,
//! §2.5 and §2.6) on a tyre model.
//!
//! Its parts, in the order they depend on each other: `spec` (what it is asked: options and
//! file format), `run` (to a typed outcome), `text` (what the command prints, and its
//! JSON) and `report` (the HTML report, from the outcome). A report depends on its run, never
//! the other way round.

mod report;
mod run;
mod spec;
mod text;

pub use kingpin_analysis::doe::Goal;
pub use run::*;
