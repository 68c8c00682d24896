//! `analyze` and `compare`: the characteristics of tyres on the same sweeps (peaks,
//! stiffnesses, sensitivities, trail), the differences to the first, the ranking by weighted
//! criteria, and their JSON, text and reports.
//!
//! Its parts, in the order they depend on each other: `spec` (what it is asked: options and
//! file format), `rank` (the ranking), `run` (to a typed outcome), `text` (what the command prints, and its
//! JSON) and `report` (the HTML report, from the outcome). A report depends on its run, never
//! the other way round.

mod rank;
mod report;
mod run;
mod spec;
mod text;

pub use rank::*;
pub(crate) use report::{ranking_section, sections};
pub use run::*;
pub use spec::*;
pub use text::*;
