//! `kingpin rig TYRE.toml --test ...`: the virtual tests of the truck-tyre cornering study (a
//! finite-element study of a 315/80R22.5 tyre) on the physical tyre, and a TTC-like virtual
//! protocol run the fitter can consume.
//!
//! Its parts, in the order they depend on each other: `spec` (what it is asked: options and
//! file format), `run` (to a typed outcome), `text` (what the command prints, and its
//! JSON) and `report` (the HTML report, from the outcome). A report depends on its run, never
//! the other way round.

mod report;
mod run;
mod spec;
mod text;

pub use run::*;
pub use spec::*;
