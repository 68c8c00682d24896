//! # kingpin-physics
//!
//! A physics-based tyre and a virtual test rig (seed 002): [`brush`] is the brush model (tread
//! elements on the carcass, parabolic contact pressure, vertical spring linear in pressure,
//! friction falling with sliding speed and contact pressure), a `TireModel` like any `.tir`, so
//! characteristics, steering and the fitter use it unchanged; [`rig`] runs seed 002's virtual
//! tests (footprint, vertical stiffness, cornering) on any tyre model.
//!
//! ## What it is for, and not for
//! For predicting a tyre's trends (load, pressure, speed) before it has been on a rig, and for
//! making test data that the Magic Formula fitter turns into a property file. Not a finite-element
//! model: it has no modes, no belt or sidewall structure, and its carcass is rigid (steady state).

pub mod brush;
pub mod rig;
