//! The car as a point mass: friction per direction falling with load on a friction ellipse,
//! aero, a powertrain, brakes, rolling resistance.

use crate::{VehicleError, G};
use serde::{Deserialize, Serialize};

/// Friction in one direction: mu(Fz) = (mu0 + dmu_dfz (Fz - fz0)) x scale, Fz the load on one
/// tyre (the car's load over [`PointMass::tyres`]), never below zero.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Friction {
    /// Friction coefficient at the reference load [-].
    pub mu0: f64,
    /// Its change per newton of load on the tyre [1/N] (negative: friction falls with load).
    #[serde(default)]
    pub dmu_dfz: f64,
    /// The reference load on one tyre \[N\].
    #[serde(default)]
    pub fz0: f64,
    /// A factor on the result (test-rig grip overstates road grip: 0.5 to 0.7 is common) [-].
    #[serde(default = "one")]
    pub scale: f64,
}

fn one() -> f64 {
    1.0
}

impl Friction {
    /// Constant friction `mu`.
    pub fn constant(mu: f64) -> Friction {
        Friction {
            mu0: mu,
            dmu_dfz: 0.0,
            fz0: 0.0,
            scale: 1.0,
        }
    }

    /// The coefficient at a load `fz` on one tyre \[N\].
    pub fn mu(&self, fz: f64) -> f64 {
        ((self.mu0 + self.dmu_dfz * (fz - self.fz0)) * self.scale).max(0.0)
    }
}

/// Aerodynamics: downforce 0.5 rho cl_a v^2 and drag 0.5 rho cd_a v^2.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Aero {
    /// Air density [kg/m^3].
    pub rho: f64,
    /// Lift area, downforce positive: c_L A [m^2].
    pub cl_a: f64,
    /// Drag area c_D A [m^2].
    pub cd_a: f64,
}

impl Default for Aero {
    fn default() -> Self {
        Aero {
            rho: 1.2,
            cl_a: 0.0,
            cd_a: 0.0,
        }
    }
}

/// What drives the car.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Powertrain {
    /// A power limit at the wheels: F = power x efficiency / v.
    Power {
        /// Power \[W\].
        power_w: f64,
        /// Efficiency to the wheels [-].
        efficiency: f64,
    },
    /// An engine torque curve through gears: at each speed the gear with the largest wheel
    /// force, F = T(rpm) x ratio x final_drive x efficiency / tyre radius, no torque outside the
    /// curve's speeds (the last point is the rev limit).
    Engine {
        /// (engine speed \[rpm\], torque \[N m\]) points, speeds rising; linear between.
        torque_curve: Vec<(f64, f64)>,
        /// Gear ratios [-] (with `final_drive` their product is the overall ratio).
        gears: Vec<f64>,
        /// Final drive ratio [-].
        final_drive: f64,
        /// Efficiency to the wheels [-].
        efficiency: f64,
        /// The driven tyres' rolling radius \[m\].
        tyre_radius: f64,
    },
}

impl Powertrain {
    /// The largest driving force at the wheels at speed `v` [m/s], with the gear that gives it
    /// (an engine; none for a power limit).
    pub fn force(&self, v: f64) -> (f64, Option<usize>) {
        match self {
            Powertrain::Power { power_w, efficiency } => (power_w * efficiency / v.max(0.1), None),
            Powertrain::Engine {
                torque_curve,
                gears,
                final_drive,
                efficiency,
                tyre_radius,
            } => {
                let mut best = (0.0, None);
                for (k, g) in gears.iter().enumerate() {
                    let ratio = g * final_drive;
                    let rpm = v / tyre_radius * ratio * 60.0 / (2.0 * std::f64::consts::PI);
                    let t = torque_at(torque_curve, rpm);
                    let f = t * ratio * efficiency / tyre_radius;
                    if f > best.0 {
                        best = (f, Some(k));
                    }
                }
                best
            }
        }
    }
}

/// The torque of a curve at `rpm`: linear between its points, 0 outside them.
fn torque_at(curve: &[(f64, f64)], rpm: f64) -> f64 {
    let (Some(first), Some(last)) = (curve.first(), curve.last()) else {
        return 0.0;
    };
    if rpm < first.0 || rpm > last.0 {
        return 0.0;
    }
    for w in curve.windows(2) {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        if rpm <= x1 {
            return y0 + (y1 - y0) * (rpm - x0) / (x1 - x0);
        }
    }
    last.1
}

/// A car as a point mass.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PointMass {
    /// Mass with driver \[kg\].
    pub mass: f64,
    /// Longitudinal friction.
    pub friction_x: Friction,
    /// Lateral friction.
    pub friction_y: Friction,
    /// The tyres that share the load, for the load the friction laws take (4 for a law of one
    /// tyre's load; 1 for a law of the whole car's, as OpenLapSim's) [-].
    pub tyres: f64,
    /// Exponent of the friction ellipse (|ax/ax_max|^n + |ay/ay_max|^n = 1; 2 an ellipse) [-].
    pub ellipse_exponent: f64,
    /// Aerodynamics.
    pub aero: Aero,
    /// The powertrain.
    pub powertrain: Powertrain,
    /// The largest braking force at the wheels \[N\].
    pub brake_force: f64,
    /// Rolling resistance coefficient (force per load) [-].
    pub rolling_resistance: f64,
    /// Rotating-mass factor on the mass in longitudinal acceleration (>= 1) [-].
    pub rotating_mass_factor: f64,
}

/// What the car can do at one speed and lateral acceleration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Limits {
    /// The car's vertical load \[N\].
    pub fz: f64,
    /// Largest lateral acceleration [m/s^2].
    pub ay_max: f64,
    /// Driving acceleration at the asked lateral one [m/s^2] (drag and rolling resistance
    /// taken off; may be negative where drag wins).
    pub ax_drive: f64,
    /// Braking deceleration there, positive [m/s^2].
    pub ax_brake: f64,
    /// The gear of the driving force (an engine).
    pub gear: Option<usize>,
}

impl PointMass {
    /// Check the parameters, naming the first that no car has.
    pub fn check(&self) -> Result<(), VehicleError> {
        let bad = |key: &str, value: f64, why: &str| {
            Err(VehicleError::Car {
                key: key.into(),
                value,
                why: why.into(),
            })
        };
        if !(self.mass.is_finite() && self.mass > 1.0 && self.mass < 1e5) {
            return bad("mass", self.mass, "a car's mass is 1 kg to 100 t (t given as kg?)");
        }
        for (k, f) in [("friction_x", &self.friction_x), ("friction_y", &self.friction_y)] {
            if !(f.mu0 > 0.0 && f.mu0 < 5.0) {
                return bad(&format!("{k}.mu0"), f.mu0, "friction lies between 0 and about 4");
            }
            if !(f.scale > 0.0 && f.scale <= 2.0) {
                return bad(&format!("{k}.scale"), f.scale, "a friction scale lies in (0, 2]");
            }
            if !(f.dmu_dfz.is_finite() && f.fz0.is_finite() && f.fz0 >= 0.0) {
                return bad(
                    &format!("{k}.dmu_dfz"),
                    f.dmu_dfz,
                    "the load sensitivity and its reference load must be numbers, the load not negative",
                );
            }
        }
        if !(self.tyres >= 1.0 && self.tyres <= 8.0) {
            return bad("tyres", self.tyres, "1 to 8 tyres share the load");
        }
        if !(self.ellipse_exponent >= 1.0 && self.ellipse_exponent <= 10.0) {
            return bad("ellipse_exponent", self.ellipse_exponent, "1 (a diamond) to 10 (nearly a box)");
        }
        if !(self.aero.rho > 0.3 && self.aero.rho < 2.0) {
            return bad("rho", self.aero.rho, "air density is about 1.2 kg/m^3");
        }
        if !(self.aero.cl_a.is_finite() && self.aero.cd_a >= 0.0 && self.aero.cd_a < 20.0 && self.aero.cl_a.abs() < 50.0) {
            return bad("cd_a", self.aero.cd_a, "drag and lift areas are a few m^2 (mm^2 given?)");
        }
        if !(self.brake_force >= 0.0 && self.brake_force.is_finite()) {
            return bad("brake_force", self.brake_force, "the braking force is a force in N, not negative");
        }
        if !(self.rolling_resistance >= 0.0 && self.rolling_resistance < 0.1) {
            return bad(
                "rolling_resistance",
                self.rolling_resistance,
                "a rolling resistance coefficient is about 0.01",
            );
        }
        if !(self.rotating_mass_factor >= 1.0 && self.rotating_mass_factor < 2.0) {
            return bad("rotating_mass_factor", self.rotating_mass_factor, "1 (no rotating mass) to below 2");
        }
        match &self.powertrain {
            Powertrain::Power { power_w, efficiency } => {
                if !(*power_w > 0.0 && *power_w < 1e7) {
                    return bad("power_w", *power_w, "a power in W, up to 10 MW (kW given as W?)");
                }
                if !(*efficiency > 0.0 && *efficiency <= 1.0) {
                    return bad("efficiency", *efficiency, "an efficiency lies in (0, 1]");
                }
            }
            Powertrain::Engine {
                torque_curve,
                gears,
                final_drive,
                efficiency,
                tyre_radius,
            } => {
                if torque_curve.len() < 2 {
                    return bad("torque_curve", torque_curve.len() as f64, "a torque curve has two points at least");
                }
                for (k, w) in torque_curve.windows(2).enumerate() {
                    if !(w[1].0 > w[0].0) {
                        return bad(
                            &format!("torque_curve[{}]", k + 1),
                            w[1].0,
                            &format!("engine speeds must rise from point to point (after {} rpm)", w[0].0),
                        );
                    }
                }
                if let Some((k, p)) = torque_curve
                    .iter()
                    .enumerate()
                    .find(|(_, p)| !(p.1 >= 0.0 && p.1.is_finite() && p.0 >= 0.0))
                {
                    return bad(&format!("torque_curve[{k}]"), p.1, "torques and speeds are numbers, not negative");
                }
                if gears.is_empty() {
                    return bad("gears", 0.0, "a gear list needs one gear at least");
                }
                if let Some((k, g)) = gears.iter().enumerate().find(|(_, g)| !(**g > 0.0 && g.is_finite())) {
                    return bad(&format!("gears[{k}]"), *g, "a gear ratio is positive");
                }
                if !(*final_drive > 0.0 && final_drive.is_finite()) {
                    return bad("final_drive", *final_drive, "a ratio is positive");
                }
                if !(*efficiency > 0.0 && *efficiency <= 1.0) {
                    return bad("efficiency", *efficiency, "an efficiency lies in (0, 1]");
                }
                if !(*tyre_radius > 0.1 && *tyre_radius < 2.0) {
                    return bad("tyre_radius", *tyre_radius, "a tyre radius is 0.1 to 2 m (mm given as m?)");
                }
            }
        }
        Ok(())
    }

    /// The car's vertical load at speed `v` \[N\].
    pub fn load(&self, v: f64) -> f64 {
        self.mass * G + 0.5 * self.aero.rho * self.aero.cl_a * v * v
    }

    /// Drag at speed `v` \[N\].
    pub fn drag(&self, v: f64) -> f64 {
        0.5 * self.aero.rho * self.aero.cd_a * v * v
    }

    /// The largest lateral and longitudinal forces at speed `v` \[N\].
    pub fn grip(&self, v: f64) -> (f64, f64) {
        let fz = self.load(v).max(0.0);
        let per = fz / self.tyres;
        (self.friction_x.mu(per) * fz, self.friction_y.mu(per) * fz)
    }

    /// The longitudinal force the tyres have left at lateral acceleration `ay` \[N\].
    fn x_left(&self, v: f64, ay: f64) -> f64 {
        let (fx, fy) = self.grip(v);
        if fy <= 0.0 {
            return 0.0;
        }
        let used = (self.mass * ay.abs() / fy).min(1.0);
        let n = self.ellipse_exponent;
        fx * (1.0 - used.powf(n)).max(0.0).powf(1.0 / n)
    }

    /// What the car can do at speed `v` [m/s] and lateral acceleration `ay` [m/s^2].
    pub fn limits(&self, v: f64, ay: f64) -> Limits {
        let fz = self.load(v);
        let (_, fy) = self.grip(v);
        let left = self.x_left(v, ay);
        let (drive, gear) = self.powertrain.force(v);
        let resist = self.drag(v) + self.rolling_resistance * fz.max(0.0);
        let m = self.mass * self.rotating_mass_factor;
        Limits {
            fz,
            ay_max: fy / self.mass,
            ax_drive: (drive.min(left) - resist) / m,
            ax_brake: (self.brake_force.min(left) + resist) / m,
            gear,
        }
    }

    /// The largest speed [m/s] at which the car holds a path of curvature `kappa` [1/m] in a
    /// steady state (m v^2 |kappa| within the lateral grip at v, downforce included, with the
    /// longitudinal grip the friction ellipse leaves covering drag and rolling resistance), at
    /// most `cap`.
    pub fn corner_speed(&self, kappa: f64, cap: f64) -> f64 {
        let k = kappa.abs();
        if k < 1e-12 {
            return cap;
        }
        // steady: the lateral force m v^2 |kappa| within the grip, and what the ellipse leaves
        // of the longitudinal grip covering drag and rolling resistance (else the car slows
        // through the corner and the limit is not one it can hold)
        let f = |v: f64| {
            let lateral = self.grip(v).1 - self.mass * v * v * k;
            if lateral < 0.0 {
                return lateral;
            }
            let resist = self.drag(v) + self.rolling_resistance * self.load(v).max(0.0);
            self.x_left(v, v * v * k) - resist
        };
        if f(cap) >= 0.0 {
            // check there is no dip below zero before the cap (load sensitivity can make one)
            let steps = 200;
            if (1..steps).all(|i| f(cap * i as f64 / steps as f64) >= 0.0) {
                return cap;
            }
        }
        // the first crossing from below: bracket by a scan, then bisect
        let steps = 400;
        let mut lo = 0.0;
        let mut hi = cap;
        for i in 1..=steps {
            let v = cap * i as f64 / steps as f64;
            if f(v) < 0.0 {
                hi = v;
                break;
            }
            lo = v;
        }
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if f(mid) >= 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        lo
    }

    /// The highest speed the car reaches on a straight: where driving force and resistance
    /// balance (at most `cap`) [m/s].
    pub fn top_speed(&self, cap: f64) -> f64 {
        let a = |v: f64| self.limits(v, 0.0).ax_drive;
        if a(cap) > 0.0 {
            return cap;
        }
        let (mut lo, mut hi) = (0.0, cap);
        // the last speed with a positive acceleration before the cap
        let steps = 2000;
        for i in (0..steps).rev() {
            let v = cap * i as f64 / steps as f64;
            if a(v) > 0.0 {
                lo = v;
                hi = cap * (i + 1) as f64 / steps as f64;
                break;
            }
        }
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if a(mid) > 0.0 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        lo
    }
}
