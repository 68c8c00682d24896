//! # kingpin-steer
//!
//! Vehicle and steering geometry: the kingpin geometry of a corner from its hardpoints
//! ([`geometry`]), Ackermann angles and the toe the tyres ask for ([`ackermann`]), and lateral
//! load transfer with the peak lateral acceleration from a tyre model ([`transfer`]).
//!
//! ## What it is for, and not for
//! For designing a double-wishbone, rack-and-pinion front end against its tyres (seed 001):
//! quasi-static geometry and forces in SI units and ISO 8855 axes. Not a multibody dynamics
//! code: no compliance, no transient motion.
//!
//! ## Reference
//! Lotus Suspension Analysis report conventions (kingpin quantities); W. F. and D. L. Milliken,
//! *Race Car Vehicle Dynamics* (1995), ch. 16 and 19; seed 001 (Formula Student tyre selection
//! and steering design), equations (1)-(10). Each module states its equations.

pub mod ackermann;
pub mod eps;
pub mod geometry;
pub mod kinematics;
pub mod loads;
pub mod manoeuvre;
pub mod transfer;
pub mod vehicle;
