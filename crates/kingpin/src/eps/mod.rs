//! `kingpin eps VEHICLE.toml`: the EPS resistant torque against steering-wheel angle and speed
//! (Pfeffer's seed 003 method), with each source apart, the boost curve, the motor and parking.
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
