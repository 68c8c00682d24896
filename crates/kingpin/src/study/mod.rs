//! `kingpin study STUDY.toml`: the seeds' workflow in one run. Each step calls the library code
//! (or the command) of its issue: fit the tyres that come as test data, compare and choose one by
//! the study's criteria, the steering geometry with the chosen tyre (load transfer, peak lateral
//! acceleration, Ackermann and static toe), the steering loads in the tightest turn of the radius
//! range the linkage holds at 90 % of the peak (kingpin moments, column torque and its stress), the EPS resistant torque, and one report with a summary page.
//!
//! ## Study file (TOML)
//! ```toml
//! name = "FSAE study"
//! vehicle = "../vehicles/fsae.toml"           # relative to the study file
//! [[tyre]]                                      # two or more
//! name = "A"
//! tir = "a.tir"                                 # a property file, a physical tyre (.toml), or
//! # data = ["corner.dat", "brake.mat"]          # test data, fitted to MF 6.1 first
//! # synth = "b.tir"                              # virtual test data made from a model, then fitted
//! [selection]                                   # optional
//! load_n = 1100.0                               # reference load (default: the first tyre's FNOMIN)
//! weights = { grip = 1.0, stiffness = 1.0 }     # kingpin compare's criteria
//! [column]                                      # optional: the column / universal-joint shaft
//! outer_diameter_mm = 19.05
//! inner_diameter_mm = 0.0
//! yield_mpa = 245.0                             # mild steel (seed 001)
//! [doe]                                         # optional: a `kingpin doe` file, run on the chosen tyre
//! file = "../doe/fsae_camber_pressure.toml"
//! [eps]                                         # optional
//! speeds_kph = [10.0, 50.0, 100.0]
//! steer_max_deg = 90.0
//! ```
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
