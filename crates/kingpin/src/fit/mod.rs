//! The fit front end: test-data files to a Magic Formula tyre (the staged fit of
//! [`kingpin_fit::staged`]) or to a table of per-sweep polynomials, with typed options, events
//! for progress, and the report. `kingpin fit`, the study and the Python package all run this.
//!
//! Its parts, in the order they depend on each other: `spec` (what it is asked: options and
//! file format), `run` (to a typed outcome), `text` (what the command prints, and its
//! JSON) and `report` (the HTML report, from the outcome). A report depends on its run, never
//! the other way round.

mod report;
mod run;
mod spec;
mod text;

pub use report::fit_report;
pub use run::*;
pub use spec::*;
pub use text::*;
