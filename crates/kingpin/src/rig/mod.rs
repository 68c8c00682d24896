//! `kingpin rig TYRE.toml --test ...`: the virtual tests of the truck-tyre cornering study (a
//! finite-element study of a 315/80R22.5 tyre) on the physical tyre, and a TTC-like virtual
//! protocol run the fitter can consume.

mod report;
mod run;
mod spec;
mod text;

pub use run::*;
pub use spec::*;
