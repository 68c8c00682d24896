//! `kingpin steer VEHICLE.toml`: static geometry, bump and roll steer, Ackermann, load transfer,
//! peak lateral acceleration and the toe the tyres ask for.

mod report;
mod run;
mod spec;
mod text;

pub use run::*;
pub use spec::*;
pub use text::*;
