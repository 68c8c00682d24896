//! # kingpin-analysis
//!
//! What a vehicle dynamicist reads off any tyre model ([`kingpin_tire::TireModel`]), after
//! Broglia's seed 001 (§2.4 to §2.6):
//!
//! * [`characteristics`]: per load, the peak lateral force and its slip angle, friction and its
//!   load sensitivity, cornering and camber stiffness, aligning moment and trail, the
//!   longitudinal counterparts, the friction ellipse; and the responses of one set-up
//!   ([`characteristics::responses`]) that a design of experiments varies.
//! * [`doe`]: designs (full factorial, Latin hypercube, central composite) and the quadratic
//!   response surface fitted to any response, with its optimum.
//!
//! ## What it is for, and not for
//! For comparing tyres and choosing a set-up from a model. It does not fit models to data
//! (`kingpin-fit`) and holds no model (`kingpin-mf`, `kingpin-physics`); the DOE study file and
//! its report are the `kingpin` crate's.

pub mod characteristics;
pub mod doe;
