//! `kingpin doe STUDY.toml`: camber, pressure and caster by design of experiments (seed 001,
//! §2.5 and §2.6) on a tyre model.

mod report;
mod run;
mod spec;
mod text;

pub use kingpin_analysis::doe::Goal;
pub use run::*;
