//! `kingpin steer VEHICLE.toml`: static geometry, bump and roll steer, Ackermann, load transfer,
//! peak lateral acceleration and the toe the tyres ask for.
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
pub use text::*;
