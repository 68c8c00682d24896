//! The four-wheel car at constant speed and the yaw-moment diagram (Milliken & Milliken, "Race
//! Car Vehicle Dynamics", 1995, ch. 8): for each steer and body slip, the lateral acceleration
//! at which the tyres' lateral forces balance (the path's yaw rate r = Ay / u following it, the
//! wheel loads from `kingpin-steer`'s Milliken transfer at that Ay) and the yaw moment left over,
//! as the coefficient CN = N / (m g l).
//!
//! Each wheel's slip angle comes from the body slip, the yaw rate and its own steer (the steer
//! angle, parallel on both front wheels, plus the static toe); its inclination from the static
//! camber. Deviations, for now: the front wheels' angles are parallel (the linkage's Ackermann,
//! bump and roll steer are the next layer), camber does not change with roll, the tyres roll
//! freely (no driving or braking force), and any `TireModel` gives the forces at its own
//! pressure.

use crate::G;
use kingpin_steer::transfer::{milliken, Chassis};
use kingpin_tire::{OperatingPoint, TireModel};
use serde::Serialize;

/// The car on its four tyres.
pub struct FourWheel<'a> {
    /// Masses, dimensions, roll stiffnesses.
    pub chassis: &'a Chassis,
    /// The front axle's tyre.
    pub front: &'a dyn TireModel,
    /// The rear axle's tyre.
    pub rear: &'a dyn TireModel,
    /// Static toe-in per wheel, front and rear \[rad\].
    pub toe: (f64, f64),
    /// Static camber per wheel, top outboard positive, front and rear \[rad\].
    pub camber: (f64, f64),
}

/// One point of the diagram.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Point {
    /// Steer angle of the front wheels \[rad\] (positive left).
    pub steer: f64,
    /// Body slip angle \[rad\] (positive: the velocity to the left of the heading).
    pub beta: f64,
    /// Lateral acceleration [m/s^2].
    pub ay: f64,
    /// Yaw moment about the CG [N m] (positive: turning left).
    pub yaw_moment: f64,
    /// Its coefficient N / (m g l) [-].
    pub cn: f64,
    /// Whether the lateral balance converged.
    pub converged: bool,
}

impl FourWheel<'_> {
    /// Lateral force sum and yaw moment at body slip `beta`, steer `steer`, yaw rate `r` and
    /// lateral acceleration `ay` (for the loads), speed `u`.
    pub fn forces(&self, u: f64, beta: f64, steer: f64, r: f64, ay: f64) -> (f64, f64) {
        let c = self.chassis;
        let a = c.wheelbase * (1.0 - c.front_fraction);
        let b = c.wheelbase * c.front_fraction;
        let (fl, rl, _) = milliken(c, ay.abs());
        // in a left turn (ay > 0) the right wheels are the outer ones
        let (lf, rf, lr, rr) = if ay >= 0.0 {
            (fl.inner, fl.outer, rl.inner, rl.outer)
        } else {
            (fl.outer, fl.inner, rl.outer, rl.inner)
        };
        let v = u * beta.tan();
        let wheels = [
            (a, 0.5 * c.track_front, steer - self.toe.0, lf, self.front, self.camber.0),
            (a, -0.5 * c.track_front, steer + self.toe.0, rf, self.front, self.camber.0),
            (-b, 0.5 * c.track_rear, -self.toe.1, lr, self.rear, self.camber.1),
            (-b, -0.5 * c.track_rear, self.toe.1, rr, self.rear, self.camber.1),
        ];
        let (mut fy, mut n) = (0.0, 0.0);
        for (x, y, d, fz, tyre, camber) in wheels {
            if !(fz > 0.0) {
                continue;
            }
            let (vx, vy) = (u - r * y, v + r * x);
            let alpha = vy.atan2(vx) - d;
            let o = tyre.evaluate(&OperatingPoint {
                fz,
                kappa: 0.0,
                alpha,
                // ISO inclination: top towards +y positive; camber top-outboard positive
                gamma: if y > 0.0 { camber } else { -camber },
                phit: 0.0,
                vx: vx.abs().max(0.1),
                p: 0.0,
            });
            let Ok(o) = o else { continue };
            let (fyw, fxw, mz) = (finite(o.fy), finite(o.fx), finite(o.mz));
            let (fyb, fxb) = (fyw * d.cos() + fxw * d.sin(), fxw * d.cos() - fyw * d.sin());
            fy += fyb;
            n += x * fyb - y * fxb + mz;
        }
        (fy, n)
    }

    /// The diagram's point at speed `u` [m/s], body slip `beta`, steer `steer` \[rad\]: the lateral
    /// acceleration balanced by fixed-point iteration (r = Ay / u).
    pub fn point(&self, u: f64, beta: f64, steer: f64) -> Point {
        let m = self.chassis.mass;
        // the lateral balance h(ay) = sum Fy(ay) / m - ay = 0 by the secant method from the
        // fixed-point step (a few evaluations where relaxation took tens); a relaxed
        // fixed-point iteration where the secant does not settle
        let h = |ay: f64| self.forces(u, beta, steer, ay / u, ay).0 / m - ay;
        let tol = 1e-7 * G;
        let (mut x0, mut h0) = (0.0, h(0.0));
        let mut x1 = x0 + h0;
        let mut converged = h0.abs() < tol;
        let mut ay = if converged { x0 } else { x1 };
        if !converged {
            for _ in 0..30 {
                let h1 = h(x1);
                if h1.abs() < tol {
                    ay = x1;
                    converged = true;
                    break;
                }
                let d = h1 - h0;
                if d.abs() < 1e-300 {
                    break;
                }
                let x2 = x1 - h1 * (x1 - x0) / d;
                (x0, h0, x1) = (x1, h1, x2);
                if !x1.is_finite() || x1.abs() > 20.0 * G {
                    break;
                }
            }
            if !converged {
                ay = 0.0;
                for _ in 0..300 {
                    let d = h(ay);
                    ay += 0.5 * d;
                    if d.abs() < tol {
                        converged = true;
                        break;
                    }
                }
            }
        }
        let (_, n) = self.forces(u, beta, steer, ay / u, ay);
        Point {
            steer,
            beta,
            ay,
            yaw_moment: n,
            cn: n / (m * G * self.chassis.wheelbase),
            converged,
        }
    }
}

fn finite(x: f64) -> f64 {
    if x.is_finite() {
        x
    } else {
        0.0
    }
}

/// A yaw-moment diagram and its key numbers.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Ymd {
    /// Speed [m/s].
    pub speed: f64,
    /// Steer angles of the grid \[rad\].
    pub steers: Vec<f64>,
    /// Body slips of the grid \[rad\].
    pub betas: Vec<f64>,
    /// The points, `points[i][j]` at `steers[i]`, `betas[j]` (a row is a constant-steer line,
    /// a column a constant-slip line).
    pub points: Vec<Vec<Point>>,
    /// The largest lateral acceleration at trim (CN = 0) in a left turn [m/s^2], with its steer
    /// and slip \[rad\].
    pub trim_ay_max: (f64, f64, f64),
    /// The limit balance: CN at the diagram's largest lateral acceleration in a left turn
    /// (positive: the car turns in further, oversteer; negative: it pushes, understeer) [-].
    pub limit_balance: f64,
    /// Control moment at straight running, the partial dN/d(steer) at zero yaw rate [N m/rad].
    pub control: f64,
    /// Stability moment at straight running, the partial dN/d(beta) at zero yaw rate [N m/rad]
    /// (positive: a slip to the left yaws the car left, back into its path: stable).
    pub stability: f64,
    /// Understeer gradient K = d(steer)/d(Ay) - l / u^2 from the trim points of the two smallest
    /// positive steers (the linear range) [rad per m/s^2]; positive: understeer.
    pub understeer_gradient: f64,
    /// Points whose lateral balance did not converge.
    pub unconverged: usize,
}

/// The diagram of `car` at speed `u` over steers within +-`steer_max` and slips within
/// +-`beta_max` \[rad\], `n` x `n` points (odd, at least 3).
pub fn ymd(car: &FourWheel, u: f64, steer_max: f64, beta_max: f64, n: usize) -> Ymd {
    let n = (n.max(3) / 2) * 2 + 1;
    let grid = |max: f64| (0..n).map(|i| max * (2.0 * i as f64 / (n - 1) as f64 - 1.0)).collect::<Vec<f64>>();
    let (steers, betas) = (grid(steer_max), grid(beta_max));
    let points: Vec<Vec<Point>> = steers
        .iter()
        .map(|d| betas.iter().map(|b| car.point(u, *b, *d)).collect())
        .collect();
    // trim: along each constant-steer line, where CN crosses zero (bisection between the grid's
    // slips), the largest |Ay| of those
    let mut trim = (0.0f64, 0.0, 0.0);
    // each constant-steer line's trim point with the largest Ay, for the understeer gradient
    let mut trims: Vec<Option<(f64, f64)>> = vec![None; steers.len()];
    for (i, row) in points.iter().enumerate() {
        for w in row.windows(2) {
            if w[0].cn * w[1].cn <= 0.0 && w[0].cn != w[1].cn {
                // Illinois regula falsi on CN between the two grid slips
                let (mut a, mut b) = ((w[0].beta, w[0].cn), (w[1].beta, w[1].cn));
                let mut p = w[0];
                let mut side = 0;
                for _ in 0..30 {
                    let x = (a.0 * b.1 - b.0 * a.1) / (b.1 - a.1);
                    p = car.point(u, x, steers[i]);
                    if p.cn.abs() < 1e-9 || (b.0 - a.0).abs() < 1e-10 {
                        break;
                    }
                    if p.cn.signum() == a.1.signum() {
                        a = (x, p.cn);
                        if side == -1 {
                            b.1 *= 0.5;
                        }
                        side = -1;
                    } else {
                        b = (x, p.cn);
                        if side == 1 {
                            a.1 *= 0.5;
                        }
                        side = 1;
                    }
                }
                if p.ay > trim.0 {
                    trim = (p.ay, p.steer, p.beta);
                }
                if trims[i].is_none_or(|(ay, _)| p.ay > ay) {
                    trims[i] = Some((p.ay, p.steer));
                }
            }
        }
    }
    // the limit of left turns (the diagram is symmetric): its largest Ay
    let limit = points
        .iter()
        .flatten()
        .fold(None::<Point>, |best, p| match best {
            Some(b) if b.ay >= p.ay => Some(b),
            _ => Some(*p),
        })
        .map_or(f64::NAN, |p| p.cn);
    // the derivatives at straight running, yaw rate and lateral acceleration held at zero (the
    // classical partial derivatives, which the bicycle model gives as a Cf and b Cr - a Cf)
    let h = 1e-4;
    let n_at = |b: f64, d: f64| car.forces(u, b, d, 0.0, 0.0).1;
    let control = (n_at(0.0, h) - n_at(0.0, -h)) / (2.0 * h);
    let stability = (n_at(h, 0.0) - n_at(-h, 0.0)) / (2.0 * h);
    let unconverged = points.iter().flatten().filter(|p| !p.converged).count();
    let positive: Vec<(f64, f64)> = steers
        .iter()
        .zip(&trims)
        .filter(|(d, t)| **d > 0.0 && t.is_some_and(|(ay, _)| ay > 0.0))
        .filter_map(|(_, t)| *t)
        .take(2)
        .collect();
    let understeer_gradient = match positive.as_slice() {
        [(a1, d1), (a2, d2)] if a2 != a1 => (d2 - d1) / (a2 - a1) - car.chassis.wheelbase / (u * u),
        _ => f64::NAN,
    };
    Ymd {
        speed: u,
        steers,
        betas,
        points,
        trim_ay_max: trim,
        limit_balance: limit,
        control,
        stability,
        understeer_gradient,
        unconverged,
    }
}
