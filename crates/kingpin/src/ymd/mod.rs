//! `kingpin ymd VEHICLE`: the yaw-moment diagram of a vehicle file's car on its tyre (the
//! four-wheel model of `kingpin_vehicle::ymd`), with its key numbers.
//!
//! Its parts, in the order they depend on each other: `spec` (what it is asked: options and
//! file format), `run` (to a typed outcome), `text` (what the command prints, and its
//! JSON) and `report` (the HTML report, from the outcome). A report depends on its run, never
//! the other way round.

mod report;
mod run;
mod spec;
mod text;

pub use report::overlay_report;
pub use run::*;
pub use spec::*;
pub use text::{overlay_json, overlay_text};
