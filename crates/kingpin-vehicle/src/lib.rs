//! # kingpin-vehicle
//!
//! What the tyre does to the car. This first layer is the car as a point mass on its tyres'
//! friction, its power and its brakes, with aero, and the lap it drives:
//!
//! * [`car`]: the [`car::PointMass`] car, friction per direction that falls with load (mu(Fz) =
//!   mu0 + dmu/dFz (Fz - Fz0), TUMFTM's laptime-simulation form; OpenLapSim's mu = grip (1 -
//!   k Fz / 10 kN) is one case of it) on a friction ellipse of a given exponent, a friction
//!   scale per direction (test-rig grip overstates the road's), downforce and drag, a
//!   powertrain (a power limit, or a torque curve through gears and final drive with an
//!   efficiency and a rotating-mass factor), brakes and rolling resistance.
//! * [`envelope`]: the g-g-V envelope: at each speed the largest lateral acceleration and the
//!   driving and braking accelerations at each lateral one.
//! * [`track`]: tracks as distance and curvature (OpenLapSim's form), as an x, y centre line
//!   (TUMFTM's raceline form), as straights and arcs, and the built-in Formula Student skidpad
//!   and acceleration.
//! * [`ymd`]: the four-wheel car at constant speed on any tyre model and its yaw-moment diagram.
//! * [`mod@lap`]: the quasi-steady-state lap: the speed each curvature allows, a forward pass on the
//!   driving limit and a backward pass on the braking limit, flying or standing start.
//!
//! ## What it is for, and not for
//! For lap time and the g-g-V envelope of a car whose tyres are summed up as friction per
//! direction, and for the yaw-moment diagram of the four-wheel car on its tyre models. The
//! four-wheel model does not yet take the linkage's wheel angles or camber with roll, nor drive
//! the lap (the g-g-V of the four-wheel car comes next). SI throughout, angles in radians.
//!
//! ## Reference
//! Quasi-steady-state lap simulation as in OpenLapSim (D. Strassera) and TUMFTM's
//! laptime-simulation (A. Heilmeier et al., "Minimum curvature trajectory planning and control for
//! an autonomous race car", Vehicle System Dynamics, 2020, for the track and friction forms):
//! the speed of each point of the track is the least of what its curvature allows and what the
//! car can reach from the points before it (accelerating) and after it (braking). Deviations from
//! OpenLapSim: the envelope is evaluated at each step's speed, not interpolated between ten
//! sampled speeds; a speed step is v^2 = v0^2 + 2 a ds with a at the step's start; the cornering
//! limit is the steady one (the friction ellipse leaves the longitudinal grip that holds the
//! speed against drag). On OpenLapSim's own case this gives 121.29 s and 300.4 km/h against its
//! published 121.054 s and 296.6 km/h.

pub mod car;
pub mod envelope;
pub mod lap;
pub mod track;
pub mod ymd;

pub use car::PointMass;
pub use lap::{lap, Lap, Start};
pub use track::Track;

/// Standard gravity [m/s^2].
pub const G: f64 = 9.80665;

/// What stops a vehicle calculation, naming the key or the point.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VehicleError {
    /// A car parameter that no car has.
    #[error("{key} = {value}: {why}")]
    Car {
        /// The parameter.
        key: String,
        /// Its value.
        value: f64,
        /// What is wrong.
        why: String,
    },
    /// A track that cannot be driven or read.
    #[error("track: {0}")]
    Track(String),
    /// The car cannot do what the lap asks (e.g. move off at all).
    #[error("lap: {0}")]
    Lap(String),
}
