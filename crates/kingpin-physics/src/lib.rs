//! # kingpin-physics
//!
//! A physics-based tyre and a virtual test rig (seed 002): [`brush`] is the brush model (tread
//! elements on a flexible carcass, parabolic or trapezoidal contact pressure, vertical spring
//! linear in pressure and stiffening with speed, friction falling with sliding speed and contact
//! pressure, carcass twist and lateral shift, relaxation lengths), a `TireModel` like any `.tir`,
//! so characteristics, steering and the fitter use it unchanged; [`rig`] runs seed 002's virtual
//! tests (footprint, vertical stiffness, cornering, the drum-cleat modal test on a rigid ring)
//! on it.
//!
//! ## What it is for, and not for
//! For predicting a tyre's trends (load, pressure, speed) before it has been on a rig, and for
//! making test data that the Magic Formula fitter turns into a property file. Not a finite-element
//! model: its modes are a rigid ring's two translations, its carcass is springs (no string
//! bending in steady state, a first-order transient), and its parameters are calibrated to
//! trends, not identified from a tyre's construction.

pub mod brush;
pub mod rig;
