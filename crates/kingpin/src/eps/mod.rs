//! `kingpin eps VEHICLE.toml`: the EPS resistant torque against steering-wheel angle and speed
//! (Pfeffer's seed 003 method), with each source apart, the boost curve, the motor and parking.

mod report;
mod run;
mod spec;
mod text;

pub use run::*;
pub use spec::*;
