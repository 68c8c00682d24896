//! The quasi-steady-state lap: at each point of the track the least of the speed its curvature
//! allows, the speed the car reaches accelerating from the points before, and the speed from
//! which it can still brake for the points after.

use crate::car::PointMass;
use crate::track::Track;
use crate::VehicleError;
use serde::Serialize;

/// How the lap starts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Start {
    /// A flying lap on a closed track: the start speed is the end speed.
    Flying,
    /// From this speed [m/s] (0: standing).
    From(f64),
}

/// A driven lap: speed and accelerations at each point of the track.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Lap {
    /// Lap time \[s\].
    pub time: f64,
    /// Distance at each point \[m\].
    pub distance: Vec<f64>,
    /// Speed [m/s].
    pub speed: Vec<f64>,
    /// Longitudinal acceleration [m/s^2] (over the step that starts at the point).
    pub ax: Vec<f64>,
    /// Lateral acceleration v^2 kappa [m/s^2].
    pub ay: Vec<f64>,
    /// The gear at each point (an engine).
    pub gear: Vec<Option<usize>>,
    /// Elapsed time at each point \[s\].
    pub elapsed: Vec<f64>,
    /// Top speed [m/s].
    pub top_speed: f64,
    /// Passes of a flying lap until its start and end speeds agreed.
    pub passes: usize,
}

/// Speeds the solver never exceeds [m/s] (a car with enough downforce has no cornering limit).
pub const SPEED_CAP: f64 = 150.0;

/// One pass over the track from `v0`: the forward (driving) pass against the cornering limits,
/// then the backward (braking) pass from `v_end` (None: no constraint at the end).
fn passes(car: &PointMass, track: &Track, limit: &[f64], v0: f64, v_end: Option<f64>) -> Vec<f64> {
    let n = track.curvature.len();
    let ds = track.step;
    let mut v = vec![0.0; n];
    v[0] = v0.min(limit[0]);
    for i in 0..n - 1 {
        let ay = v[i] * v[i] * track.curvature[i];
        let a = car.limits(v[i], ay).ax_drive;
        let next = (v[i] * v[i] + 2.0 * a * ds).max(0.0).sqrt();
        v[i + 1] = next.min(limit[i + 1]);
    }
    if let Some(e) = v_end {
        v[n - 1] = v[n - 1].min(e);
    }
    for i in (0..n - 1).rev() {
        let ay = v[i + 1] * v[i + 1] * track.curvature[i + 1];
        let b = car.limits(v[i + 1], ay).ax_brake;
        let prev = (v[i + 1] * v[i + 1] + 2.0 * b * ds).sqrt();
        v[i] = v[i].min(prev);
    }
    v
}

/// Drive `track` with `car` from `start`.
pub fn lap(car: &PointMass, track: &Track, start: Start) -> Result<Lap, VehicleError> {
    car.check()?;
    let n = track.curvature.len();
    if n < 2 {
        return Err(VehicleError::Track(format!("{}: no length to drive", track.name)));
    }
    let cap = car.top_speed(SPEED_CAP);
    let limit: Vec<f64> = track.curvature.iter().map(|k| car.corner_speed(*k, cap)).collect();
    let (v, count) = match start {
        Start::Flying => {
            if !track.closed {
                return Err(VehicleError::Track(format!(
                    "{}: a flying lap needs a closed track (its end joined to its start); give a start speed",
                    track.name
                )));
            }
            // from above: start at what the first point's curvature allows; each pass the end
            // speed (never above the start's) becomes the next start, falling to the speed at
            // which the lap ends as it began
            let mut v0 = limit[0];
            let mut v = passes(car, track, &limit, v0, Some(v0));
            let mut k = 1;
            while k < 50 {
                let end = v[n - 1];
                if (end - v0).abs() < 1e-9 * end.max(1.0) {
                    break;
                }
                v0 = end;
                v = passes(car, track, &limit, v0, Some(v0));
                k += 1;
            }
            (v, k)
        }
        Start::From(v0) => {
            if !(v0 >= 0.0 && v0.is_finite()) {
                return Err(VehicleError::Lap(format!("start speed {v0} m/s must be a speed, not negative")));
            }
            let a0 = car.limits(v0, 0.0).ax_drive;
            if v0 < 1e-9 && !(a0 > 0.0) {
                return Err(VehicleError::Lap("the car cannot move off: no driving force at standstill".into()));
            }
            (passes(car, track, &limit, v0, None), 1)
        }
    };
    let ds = track.step;
    let mut elapsed = vec![0.0; n];
    for i in 0..n - 1 {
        let vm = 0.5 * (v[i] + v[i + 1]);
        if !(vm > 0.0) {
            return Err(VehicleError::Lap(format!(
                "{}: the car stops at {:.1} m (it cannot drive on from there)",
                track.name,
                ds * i as f64
            )));
        }
        elapsed[i + 1] = elapsed[i] + ds / vm;
    }
    let ax: Vec<f64> = (0..n)
        .map(|i| {
            if i + 1 < n {
                (v[i + 1] * v[i + 1] - v[i] * v[i]) / (2.0 * ds)
            } else {
                0.0
            }
        })
        .collect();
    Ok(Lap {
        time: elapsed[n - 1],
        distance: (0..n).map(|i| ds * i as f64).collect(),
        ay: v.iter().zip(&track.curvature).map(|(v, k)| v * v * k).collect(),
        gear: v.iter().map(|v| car.powertrain.force(*v).1).collect(),
        top_speed: v.iter().copied().fold(0.0, f64::max),
        speed: v,
        ax,
        elapsed,
        passes: count,
    })
}
