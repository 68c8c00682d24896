//! `kingpin lap CAR TRACK` and `kingpin gg CAR`: the point-mass car of `kingpin-vehicle` on a
//! track (a quasi-steady-state lap) and its g-g-V envelope, from the car file and the track
//! formats.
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
