//! The g-g-V envelope: at each speed, the lateral accelerations from -ay_max to ay_max and the
//! driving and braking accelerations the car has at each (the power and brake limits and the
//! friction ellipse together, not one friction number).

use crate::car::PointMass;
use serde::Serialize;

/// The envelope at one speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Slice {
    /// Speed [m/s].
    pub speed: f64,
    /// Largest lateral acceleration [m/s^2].
    pub ay_max: f64,
    /// Lateral accelerations [m/s^2], -ay_max to ay_max.
    pub ay: Vec<f64>,
    /// Driving acceleration at each [m/s^2] (the upper boundary).
    pub ax_drive: Vec<f64>,
    /// Braking deceleration at each, as a negative acceleration [m/s^2] (the lower boundary).
    pub ax_brake: Vec<f64>,
}

/// The envelope at each of `speeds` [m/s], `points` lateral accelerations each (at least 3).
pub fn gg_v(car: &PointMass, speeds: &[f64], points: usize) -> Vec<Slice> {
    let n = points.max(3);
    speeds
        .iter()
        .map(|&v| {
            let ay_max = car.limits(v, 0.0).ay_max;
            let ay: Vec<f64> = (0..n).map(|i| ay_max * (2.0 * i as f64 / (n - 1) as f64 - 1.0)).collect();
            let l: Vec<_> = ay.iter().map(|a| car.limits(v, *a)).collect();
            Slice {
                speed: v,
                ay_max,
                ax_drive: l.iter().map(|x| x.ax_drive).collect(),
                ax_brake: l.iter().map(|x| -x.ax_brake).collect(),
                ay,
            }
        })
        .collect()
}
