//! The steering torque chain along a manoeuvre, for any tyre model: steady-state turns over a
//! range of radii at a given speed or lateral acceleration, and parking (standstill steering).
//!
//! ## Steady-state turn (`turn_chain`)
//! At radius R (to the rear-axle centre) and speed u: yaw rate r = u / R, lateral acceleration
//! Ay = u^2 / R; wheel loads by Milliken's transfer on both axles ([`crate::transfer::milliken`])
//! and the body roll by its roll gradient, the front corners solved at the rolled wheel travels;
//! the rear slip angle (common to both rear wheels) that makes the rear axle carry its share
//! (1 - rho) m Ay, found by bisection; the rear-axle velocity then points along alpha_r (ISO: a
//! wheel's slip angle is its path angle minus its heading). Each front wheel's path angle comes
//! from the planar rigid-body velocity at its contact point (x = L, y = +-t/2):
//! v = (u cos alpha_r - r y, u sin alpha_r + r L); its slip angle is that minus its road-wheel
//! steer from the kinematics. The rack travel is found by bisection so that the front wheels'
//! lateral forces, resolved on the body y axis, carry rho m Ay. At that position: each wheel's
//! full wrench (Fx, Fy, Fz, Mx, My, Mz from the tyre, yawed by its steer) about its kingpin axis
//! by the vector form ([`crate::loads::wheel_moment`]), the small-angle scalar forms beside it
//! ([`crate::loads::caster_moment`], [`crate::loads::aligning_about_axis`]), tie-rod forces by
//! moment balance, the rack force by virtual work with each upright's rotation about its axis
//! per rack travel with the ball joints held ([`Solver::axis_rate`]; not d(steer)/d(rack) at
//! constant wheel travel, which differs by several per cent),
//! the pinion torque from the rack gain, the steering-wheel torque through the column both ways,
//! and the shaft's torsional stress.
//!
//! ## Parking (`parking`)
//! At standstill, each front wheel carries its static load; turning it about its kingpin axis
//! scrubs the contact patch (an elliptic patch of the tyre's contact length and width, uniform
//! pressure, friction mu, turning about the kingpin's ground point: [`crate::loads::scrub_friction_torque`])
//! and lifts the front of the car (the load's moment about the inclined, castored axis at the
//! steered position: the Fz part of the vector form, the jacking moment). Friction opposes the
//! steering motion; the jacking moment has the sign the geometry gives it. Rack force by virtual
//! work, then pinion and wheel torque as above.
//!
//! Deviations: the front wheels' slip angles ignore the small lateral offset of the contact
//! point from x = L; the rear axle is unsteered, with no compliance steer.

use crate::geometry::Vec3;
use crate::kinematics::{KinematicsError, Solver, State, SteerReference};
use crate::loads::{aligning_about_axis, caster_moment, rack_force, scrub_friction_torque, shaft_stress, tie_rod_force, wheel_moment};
use crate::loads::{KingpinMoment, ShaftStress};
use crate::transfer::{milliken, G};
use crate::vehicle::Vehicle;
use kingpin_tire::{OperatingPoint, TireModel, TireOutput};
use serde::Serialize;

/// One wheel at one point of a manoeuvre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WheelLoads {
    /// Road-wheel steer \[rad\] (ISO, left positive).
    pub steer: f64,
    /// Wheel travel relative to the body \[m\] (up positive).
    pub heave: f64,
    /// Vertical load \[N\].
    pub fz: f64,
    /// Slip angle (ISO-W) \[rad\].
    pub alpha: f64,
    /// Tyre forces in the wheel's W axes \[N\].
    pub force: [f64; 3],
    /// Tyre moments in the wheel's W axes [N m].
    pub moment: [f64; 3],
    /// Moment about the kingpin axis by source (vector form) [N m].
    pub kingpin: KingpinMoment,
    /// Seed 001 / Gillespie scalar forms with the vector form's signs: the caster moment
    /// -Fy r tan(caster) (a lateral force behind the axis turns the wheel away from it) and the
    /// aligning moment about the axis Mz cos(sqrt(kpi^2 + caster^2)) [N m].
    pub scalar: (f64, f64),
    /// Tie-rod force, tension positive \[N\].
    pub tie_rod: f64,
    /// The upright's rotation about the kingpin axis per rack travel with the ball joints held,
    /// d(psi)/d(rack) [rad/m] (the virtual-work ratio, [`Solver::axis_rate`]).
    pub axis_rate: f64,
    /// Parking only: the scrub and jacking moments beside their textbook forms.
    pub parking: Option<ParkingForms>,
    /// Steady turns: each source in the textbook scalar forms (Gillespie 1992 and the EPS
    /// summary after Jazar 2013: static arms, small angles; [`crate::loads::scalar_forms`])
    /// beside the vector form in `kingpin`.
    pub textbook: Option<crate::loads::ScalarForms>,
}

/// A parked wheel's moments about the kingpin axis, exact and by the textbook (Barton &
/// Fieldhouse, Automotive Chassis Engineering, 2018, eqs. 2.15-2.17), with the vector form's
/// signs [N m].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ParkingForms {
    /// Scrub friction, the integral over the elliptic patch about the axis's ground point
    /// ([`scrub_friction_torque`]).
    pub scrub: f64,
    /// mu W h with h = sqrt(d^2 + (D/3)^2) ([`crate::loads::scrub_moment_textbook`]): D the
    /// diameter of the circle of the patch's area, d the static scrub radius.
    pub scrub_textbook: f64,
    /// The arm h of the textbook form \[m\].
    pub scrub_arm: f64,
    /// Jacking: the moment of the wheel load about the linkage's axis at this steer (the
    /// vector form's Fz part: caster and the axis's real motion included).
    pub jacking: f64,
    /// W d sin(k) cos(k) sin(delta) with the static kingpin inclination k and scrub radius d
    /// ([`crate::loads::jacking_moment_textbook`]).
    pub jacking_textbook: f64,
}

/// The contact patch a parking run turns: the tyre model's at the static load, or given.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub enum Patch {
    /// The tyre's contact length and width (a tyre without a contact length is an error).
    #[default]
    FromTyre,
    /// Length and width \[m\] (an ellipse of these axes).
    LengthWidth(f64, f64),
    /// A circle of this diameter \[m\].
    Diameter(f64),
}

/// One point of a manoeuvre: both front wheels, the rack, the column.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ChainPoint {
    /// Turn radius \[m\] (infinite when parking).
    pub radius: f64,
    /// Speed [m/s].
    pub speed: f64,
    /// Lateral acceleration [m/s^2].
    pub ay: f64,
    /// Rack travel \[m\].
    pub rack: f64,
    /// Steering-wheel angle \[rad\].
    pub steering_wheel: f64,
    /// Rear slip angle \[rad\].
    pub rear_alpha: f64,
    /// Body roll out of the turn (Milliken's roll gradient) \[rad\]; the front wheels sit at
    /// wheel travels -+ (t/2) sin(roll) (inner, outer).
    pub roll: f64,
    /// Left and right front wheel.
    pub wheels: (WheelLoads, WheelLoads),
    /// Rack force the steering must supply (towards +y positive) \[N\].
    pub rack_force: f64,
    /// Pinion torque [N m].
    pub pinion_torque: f64,
    /// Steering-wheel torque steering further and letting it return [N m].
    pub wheel_torque: (f64, f64),
    /// Torsion of the column shaft under the larger of the two, when the vehicle has a shaft.
    pub stress: Option<ShaftStress>,
}

fn model_err(e: kingpin_tire::ModelError) -> KinematicsError {
    KinematicsError::Geometry(format!("tyre: {e}"))
}

fn v3(a: [f64; 3]) -> Vec3 {
    Vec3::new(a[0], a[1], a[2])
}

/// The first root of f on [a, b]: a scan of `n` steps from `a` finds the first sign change,
/// bisection refines it; None when f keeps its sign.
fn first_root(a: f64, b: f64, n: usize, f: &mut dyn FnMut(f64) -> Result<f64, KinematicsError>) -> Result<Option<f64>, KinematicsError> {
    let mut x0 = a;
    let mut f0 = f(a)?;
    for i in 1..=n {
        let x1 = a + (b - a) * i as f64 / n as f64;
        let f1 = f(x1)?;
        if f0 * f1 <= 0.0 {
            return bisect(x0, x1, f0, f);
        }
        (x0, f0) = (x1, f1);
    }
    Ok(None)
}

/// Bisection for f(x) = 0 on [a, b], f(a) = `fa` and f(b) of opposite signs.
fn bisect(
    mut a: f64,
    mut b: f64,
    mut fa: f64,
    f: &mut dyn FnMut(f64) -> Result<f64, KinematicsError>,
) -> Result<Option<f64>, KinematicsError> {
    for _ in 0..80 {
        let m = 0.5 * (a + b);
        let fm = f(m)?;
        if fm * fa <= 0.0 {
            b = m;
        } else {
            a = m;
            fa = fm;
        }
        if (b - a).abs() < 1e-12 * (1.0 + a.abs()) {
            break;
        }
    }
    Ok(Some(0.5 * (a + b)))
}

struct Corners {
    left: Solver,
    right: Solver,
    dir: f64,
    reference: SteerReference,
    /// The static kingpin geometry of the left and right corners (the textbook forms' arms).
    statics: (crate::geometry::KingpinGeometry, crate::geometry::KingpinGeometry),
}

impl Corners {
    fn new(v: &Vehicle) -> Result<Corners, KinematicsError> {
        let mut left = Solver::new(v.left)?;
        let mut right = Solver::new(v.left.mirrored())?;
        let dir = left.left_turn_rack_sign()?;
        let statics = (left.solve(0.0, 0.0)?.kingpin, right.solve(0.0, 0.0)?.kingpin);
        Ok(Corners {
            left,
            right,
            dir,
            reference: v.analysis.steer_reference,
            statics,
        })
    }
    /// Both corners at rack travel `x` and wheel travels `heave` (left, right, on top of the
    /// vehicle's steer reference, [`Solver::solve_held`]) with their rotations about the kingpin
    /// axis per rack travel ([`Solver::axis_rate`]).
    fn at(&mut self, x: f64, heave: (f64, f64)) -> Result<(State, State, f64, f64), KinematicsError> {
        let r = self.reference;
        let (l, r) = (self.left.solve_held(heave.0, x, r)?, self.right.solve_held(heave.1, x, r)?);
        let (dl, dr) = (self.left.axis_rate(&l), self.right.axis_rate(&r));
        Ok((l, r, dl, dr))
    }
}

/// The tyre's output at a solved corner position: load `fz`, ISO-W slip angle `alpha`, speed
/// `u`, no slip ratio, the inclination from the position's camber.
pub fn tyre_at(tyre: &dyn TireModel, st: &State, fz: f64, alpha: f64, u: f64) -> Result<TireOutput, KinematicsError> {
    tyre.evaluate(&OperatingPoint {
        fz,
        kappa: 0.0,
        alpha,
        // ISO inclination: a positive rotation about x, the top towards -y; camber is
        // top-outboard positive on either side
        gamma: if st.wheel_centre[1] > 0.0 { -st.camber } else { st.camber },
        phit: 0.0,
        vx: u,
        p: 0.0,
    })
    .map_err(model_err)
}

fn wheel_loads(st: &State, o: &TireOutput, fz: f64, alpha: f64, axis_rate: f64) -> WheelLoads {
    let finite = |x: f64| if x.is_finite() { x } else { 0.0 };
    let (f, m) = (
        [finite(o.fx), finite(o.fy), finite(o.fz)],
        [finite(o.mx), finite(o.my), finite(o.mz)],
    );
    let km = wheel_moment(st, v3(f), v3(m));
    let k = &st.kingpin;
    WheelLoads {
        steer: st.steer,
        heave: st.heave,
        fz,
        alpha,
        force: f,
        moment: m,
        kingpin: km,
        scalar: (
            -caster_moment(f[1], st.wheel_centre[2] - st.contact[2], k.castor),
            aligning_about_axis(m[2], k.kingpin_inclination, k.castor),
        ),
        tie_rod: tie_rod_force(km.total, v3(k.axis), v3(k.ground_point), v3(st.tie_rod.0), v3(st.tie_rod.1)),
        axis_rate,
        parking: None,
        textbook: None,
    }
}

/// `w` with its textbook scalar forms at the static geometry `g` of side `side` (+1 left).
fn with_textbook(mut w: WheelLoads, g: &crate::geometry::KingpinGeometry, side: f64) -> WheelLoads {
    w.textbook = Some(crate::loads::scalar_forms(g, side, w.steer, w.force, w.moment[2]));
    w
}

#[allow(clippy::too_many_arguments)]
fn close(
    v: &Vehicle,
    dir: f64,
    radius: f64,
    speed: f64,
    ay: f64,
    rack: f64,
    (rear_alpha, roll): (f64, f64),
    wl: WheelLoads,
    wr: WheelLoads,
) -> ChainPoint {
    let rack_f = rack_force(&[(wl.kingpin.total, wl.axis_rate), (wr.kingpin.total, wr.axis_rate)]);
    let per_rad = v.rack_gain / (2.0 * std::f64::consts::PI);
    // the pinion torque a positive (left-turn) steering-wheel rotation must supply
    let pinion = rack_f * per_rad * dir;
    let wheel = (v.column.wheel_torque(pinion, true), v.column.wheel_torque(pinion, false));
    ChainPoint {
        radius,
        speed,
        ay,
        rack,
        steering_wheel: rack.abs() / per_rad,
        rear_alpha,
        roll,
        wheels: (wl, wr),
        rack_force: rack_f,
        pinion_torque: pinion,
        wheel_torque: wheel,
        stress: v.shaft.map(|s| shaft_stress(&s, wheel.0.abs().max(wheel.1.abs()))),
    }
}

/// The manoeuvre of [`turn_chain`]: at each radius, either one speed or one lateral acceleration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Pace {
    /// The same speed at every radius [m/s].
    Speed(f64),
    /// The same lateral acceleration at every radius [m/s^2].
    LateralAcceleration(f64),
}

/// Steady-state left turns at `radii` (see the module docs). A radius whose acceleration the
/// tyres cannot carry, or whose steer the rack cannot reach, is an error naming it.
pub fn turn_chain(v: &Vehicle, tyre: &dyn TireModel, radii: &[f64], pace: Pace) -> Result<Vec<ChainPoint>, KinematicsError> {
    let mut corners = Corners::new(v)?;
    radii.iter().map(|r| turn(v, tyre, &mut corners, *r, pace)).collect()
}

/// A radius and its turn, or why it cannot be driven so.
pub type RadiusPoint = (f64, Result<ChainPoint, KinematicsError>);

/// [`turn_chain`] that goes on past the radii the car cannot drive so: each radius with its
/// point or the reason. Only a linkage that does not assemble fails the whole call.
pub fn turn_each(v: &Vehicle, tyre: &dyn TireModel, radii: &[f64], pace: Pace) -> Result<Vec<RadiusPoint>, KinematicsError> {
    let mut corners = Corners::new(v)?;
    Ok(radii.iter().map(|r| (*r, turn(v, tyre, &mut corners, *r, pace))).collect())
}

/// One steady turn of [`turn_chain`], on the corners' solvers.
fn turn(v: &Vehicle, tyre: &dyn TireModel, corners: &mut Corners, radius: f64, pace: Pace) -> Result<ChainPoint, KinematicsError> {
    let c = &v.chassis;
    let (l, t) = (c.wheelbase, c.track_front);
    let (u, ay) = match pace {
        Pace::Speed(u) => (u, u * u / radius),
        Pace::LateralAcceleration(ay) => ((ay * radius).sqrt(), ay),
    };
    let r = u / radius;
    let (front, rear, roll_gradient) = milliken(c, ay);
    // the body rolls out of the turn: the outer (right) wheel travels up relative to it
    let roll = roll_gradient.abs() * ay / G;
    let bump = 0.5 * t * roll.sin();
    let heave = (-bump, bump);
    let unreachable = |why: String| KinematicsError::Unreachable {
        what: "turn radius",
        value: radius,
        why,
    };
    // rear slip: the rear axle carries (1 - rho) m Ay (ISO: negative slip, force to the left)
    let need_r = (1.0 - c.front_fraction) * c.mass * ay;
    let lat = |fz: f64, a: f64| -> Result<f64, KinematicsError> {
        let o = tyre
            .evaluate(&OperatingPoint {
                fz: fz.max(0.0),
                kappa: 0.0,
                alpha: a,
                gamma: 0.0,
                phit: 0.0,
                vx: u,
                p: 0.0,
            })
            .map_err(model_err)?;
        Ok(o.fy)
    };
    let mut rear_gap = |a: f64| -> Result<f64, KinematicsError> { Ok(lat(rear.outer, a)? + lat(rear.inner, a)? - need_r) };
    let a_peak = -crate::transfer::peak_lateral(tyre, rear.outer, 0.0, u).map_err(model_err)?.0;
    let rear_alpha = first_root(0.0, a_peak.min(-1e-6), 20, &mut rear_gap)?
        .ok_or_else(|| unreachable(format!("the rear tyres cannot carry {ay:.3} m/s^2")))?;
    // front: the rack travel whose wheel forces carry rho m Ay on the body y axis
    let need_f = c.front_fraction * c.mass * ay;
    let path = |y: f64| ((u * rear_alpha.sin() + r * l) / (u * rear_alpha.cos() - r * y)).atan();
    // a left turn: the left wheel is the inner one
    let (fz_l, fz_r) = (front.inner, front.outer);
    let dir = corners.dir;
    let mut front_force = |x: f64| -> Result<f64, KinematicsError> {
        let (sl, sr, _, _) = corners.at(x, heave)?;
        let (al, ar) = (path(0.5 * t) - sl.steer, path(-0.5 * t) - sr.steer);
        let (ol, or) = (tyre_at(tyre, &sl, fz_l, al, u)?, tyre_at(tyre, &sr, fz_r, ar, u)?);
        let body_y = |o: &TireOutput, d: f64| o.fx * d.sin() + o.fy * d.cos();
        Ok(body_y(&ol, sl.steer) + body_y(&or, sr.steer) - need_f)
    };
    let x = first_root(0.0, dir * v.rack_travel, 60, &mut front_force)?.ok_or_else(|| {
        unreachable(format!(
            "the front tyres need more steer than the rack travel gives at {ay:.3} m/s^2"
        ))
    })?;
    let (sl, sr, dl, dr) = corners.at(x, heave)?;
    let (al, ar) = (path(0.5 * t) - sl.steer, path(-0.5 * t) - sr.steer);
    let (ol, or) = (tyre_at(tyre, &sl, fz_l, al, u)?, tyre_at(tyre, &sr, fz_r, ar, u)?);
    Ok(close(
        v,
        dir,
        radius,
        u,
        ay,
        x,
        (rear_alpha, roll),
        with_textbook(wheel_loads(&sl, &ol, fz_l, al, dl), &corners.statics.0, 1.0),
        with_textbook(wheel_loads(&sr, &or, fz_r, ar, dr), &corners.statics.1, -1.0),
    ))
}

/// The steady turn at speed `u` [m/s] that a steering-wheel angle `sw` \[rad, > 0, a left turn\]
/// gives: the curvature 1 / R found by bisection so that [`turn_chain`]'s rack travel is the
/// one `sw` sets (the steer sweep of a manoeuvre). An angle beyond what the tyres hold at that
/// speed (the car at its limit; 99 % of Milliken's peak lateral acceleration) is an error.
pub fn steer_point(v: &Vehicle, tyre: &dyn TireModel, u: f64, sw: f64) -> Result<ChainPoint, KinematicsError> {
    let per_rad = v.rack_gain / (2.0 * std::f64::consts::PI);
    let target = sw.abs() * per_rad;
    let peak = crate::transfer::peak_ay_milliken(&v.chassis, tyre, v.inclination, u).map_err(model_err)?;
    let kappa_hi = 0.99 * peak.ay / (u * u);
    let mut corners = Corners::new(v)?;
    let mut at = |kappa: f64| turn(v, tyre, &mut corners, 1.0 / kappa, Pace::Speed(u));
    let hi = at(kappa_hi)?;
    if hi.rack.abs() < target {
        return Err(KinematicsError::Unreachable {
            what: "steering-wheel angle",
            value: sw,
            why: format!(
                "beyond the tyres' limit at {:.1} km/h ({:.1} deg holds {:.3} m/s^2)",
                u * 3.6,
                hi.steering_wheel.to_degrees(),
                hi.ay
            ),
        });
    }
    let (mut lo, mut hi_k) = (0.0, kappa_hi);
    let mut best = hi;
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi_k);
        let p = at(mid)?;
        if p.rack.abs() < target {
            lo = mid;
        } else {
            hi_k = mid;
            best = p;
        }
        if (best.rack.abs() - target).abs() < 1e-9 {
            break;
        }
    }
    Ok(best)
}

/// `n + 1` steering-wheel angles from straight ahead to full lock (the rack's full travel)
/// \[rad\].
pub fn lock_angles(v: &Vehicle, n: usize) -> Vec<f64> {
    let lock = v.rack_travel / (v.rack_gain / (2.0 * std::f64::consts::PI));
    (0..=n).map(|k| lock * k as f64 / n.max(1) as f64).collect()
}

/// Parking (see the module docs) at steering-wheel angles `angles` [rad, >= 0, a left turn],
/// friction `mu`, on the contact patch `patch`; each wheel also carries its scrub and jacking
/// moments beside the textbook forms ([`ParkingForms`]).
pub fn parking(v: &Vehicle, tyre: &dyn TireModel, angles: &[f64], mu: f64, patch: Patch) -> Result<Vec<ChainPoint>, KinematicsError> {
    let c = &v.chassis;
    let fz = 0.5 * c.mass * G * c.front_fraction;
    let (a, b) = match patch {
        Patch::LengthWidth(l, w) => (0.5 * l, 0.5 * w),
        Patch::Diameter(d) => (0.5 * d, 0.5 * d),
        Patch::FromTyre => {
            let o = tyre
                .evaluate(&OperatingPoint {
                    fz,
                    kappa: 0.0,
                    alpha: 0.0,
                    gamma: 0.0,
                    phit: 0.0,
                    vx: 0.0,
                    p: 0.0,
                })
                .map_err(model_err)?;
            let a = 0.5 * o.contact_length;
            if !(a.is_finite() && a > 0.0) {
                return Err(KinematicsError::Geometry(format!(
                    "parking: the tyre ({}) gives no contact length: give the patch (length and width, or diameter)",
                    tyre.name()
                )));
            }
            let b = if o.contact_width.is_finite() && o.contact_width > 0.0 {
                0.5 * o.contact_width
            } else {
                a
            };
            (a, b)
        }
    };
    if !(a.is_finite() && a > 0.0 && b.is_finite() && b > 0.0) {
        return Err(KinematicsError::Geometry(format!(
            "parking: the contact patch must have a positive length and width (got {} x {} m)",
            2.0 * a,
            2.0 * b
        )));
    }
    let per_rad = v.rack_gain / (2.0 * std::f64::consts::PI);
    let mut corners = Corners::new(v)?;
    let dir = corners.dir;
    // the textbook forms take the static geometry, as a hand calculation would
    let (s0, _, _, _) = corners.at(0.0, (0.0, 0.0))?;
    let (kpi0, d0) = (s0.kingpin.kingpin_inclination, s0.kingpin.scrub_radius);
    let diameter = 2.0 * (a * b).sqrt();
    let mut out = Vec::with_capacity(angles.len());
    for &sw in angles {
        let x = dir * sw.abs() * per_rad;
        let (sl, sr, dl, dr) = corners.at(x, (0.0, 0.0))?;
        let wheel = |st: &State, rate: f64| {
            let o = TireOutput {
                fz,
                ..TireOutput::default()
            };
            let mut w = wheel_loads(st, &o, fz, 0.0, rate);
            // friction opposes the wheel's rotation about its axis (steering further to the
            // left: a negative moment, turning right); it is a moment about the axis itself and
            // is reported as the Mz part
            let scrub = scrub_friction_torque(mu, fz, a, b, st.kingpin.scrub_radius);
            let sign = if rate == 0.0 { 1.0 } else { (rate * dir).signum() };
            w.kingpin.total += -sign * scrub - w.kingpin.mz;
            w.kingpin.mz = -sign * scrub;
            w.tie_rod = tie_rod_force(
                w.kingpin.total,
                v3(st.kingpin.axis),
                v3(st.kingpin.ground_point),
                v3(st.tie_rod.0),
                v3(st.tie_rod.1),
            );
            let jacking_textbook = crate::loads::jacking_moment_textbook(fz, d0.abs(), kpi0, st.steer.abs());
            w.parking = Some(ParkingForms {
                scrub: -sign * scrub,
                scrub_textbook: -sign * crate::loads::scrub_moment_textbook(mu, fz, diameter, d0),
                scrub_arm: crate::loads::scrub_arm_textbook(diameter, d0),
                jacking: w.kingpin.fz,
                jacking_textbook: if w.kingpin.fz < 0.0 { -jacking_textbook } else { jacking_textbook },
            });
            w
        };
        let (wl, wr) = (wheel(&sl, dl), wheel(&sr, dr));
        out.push(close(v, dir, f64::INFINITY, 0.0, 0.0, x, (0.0, 0.0), wl, wr));
    }
    Ok(out)
}

/// The steering-wheel angle \[rad\] of a left turn at which the `inner` (left) or outer (right)
/// road wheel is steered `steer` \[rad\]; None beyond the rack's travel.
pub fn angle_for_steer(v: &Vehicle, steer: f64, inner: bool) -> Result<Option<f64>, KinematicsError> {
    let per_rad = v.rack_gain / (2.0 * std::f64::consts::PI);
    let mut corners = Corners::new(v)?;
    let dir = corners.dir;
    let lock = v.rack_travel / per_rad;
    let mut f = |sw: f64| -> Result<f64, KinematicsError> {
        let (sl, sr, _, _) = corners.at(dir * sw * per_rad, (0.0, 0.0))?;
        Ok(if inner { sl.steer } else { -sr.steer } - steer)
    };
    first_root(0.0, lock, 40, &mut f)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eps::tests::{passenger, tyre as linear};
    use crate::linear::LinearTire;

    /// The linear tyre with a contact patch (length 0.16 m, width 0.18 m), for parking.
    struct WithPatch(LinearTire);
    impl TireModel for WithPatch {
        fn evaluate(&self, op: &OperatingPoint) -> Result<TireOutput, kingpin_tire::ModelError> {
            let mut o = self.0.evaluate(op)?;
            o.contact_length = 0.16;
            o.contact_width = 0.18;
            Ok(o)
        }
        fn nominal_load(&self) -> f64 {
            4000.0
        }
        fn unloaded_radius(&self) -> f64 {
            0.3
        }
    }

    /// Each point balances: the axles carry their shares of m Ay, the rack force by virtual work
    /// equals the tie rods' pull on the rack (moment balance, an independent route), the Mz part
    /// of the vector moment is the scalar form's to 1 %, and the neutral-steer linear tyre
    /// (cornering stiffness proportional to load) asks for about the kinematic steer L / R.
    #[test]
    fn a_steady_turn_balances_forces_and_moments() {
        let v = passenger();
        let t = linear();
        let radii = [30.0, 50.0, 100.0];
        let chain = turn_chain(&v, &t, &radii, Pace::Speed(15.0)).expect("chain");
        let c = &v.chassis;
        for p in &chain {
            assert!((p.ay - 225.0 / p.radius).abs() < 1e-12);
            let (wl, wr) = p.wheels;
            let body_y = |w: &WheelLoads| w.force[0] * w.steer.sin() + w.force[1] * w.steer.cos();
            let front = body_y(&wl) + body_y(&wr);
            assert!((front - c.front_fraction * c.mass * p.ay).abs() < 1e-6 * front, "{front}");
            assert!(
                p.rear_alpha < 0.0 && wl.alpha < 0.0 && wr.alpha < 0.0,
                "left turn: ISO slip negative"
            );
            // the rack's equilibrium: F_rack plus the tie rods' pull along the rack axis is zero
            let mut left = Solver::new(v.left).expect("l");
            let mut right = Solver::new(v.left.mirrored()).expect("r");
            let (sl, sr) = (left.solve(wl.heave, p.rack).expect("l"), right.solve(wr.heave, p.rack).expect("r"));
            // rolled out of the turn: the outer wheel up, the inner down, by (t/2) sin(roll)
            assert!(p.roll > 0.0 && (wr.heave - 0.5 * c.track_front * p.roll.sin()).abs() < 1e-12 && wl.heave == -wr.heave);
            let pull = |st: &State, tension: f64| {
                let (o, i) = (v3(st.tie_rod.0), v3(st.tie_rod.1));
                tension * (o - i).normalize().y
            };
            let sum = p.rack_force + pull(&sl, wl.tie_rod) + pull(&sr, wr.tie_rod);
            assert!(
                sum.abs() < 1e-4 * p.rack_force.abs().max(1.0),
                "rack {} vs tie rods: {sum}",
                p.rack_force
            );
            for w in [&wl, &wr] {
                assert!((w.kingpin.mz - w.scalar.1).abs() < 0.01 * w.scalar.1.abs(), "{:?}", w);
            }
            let mean = 0.5 * (wl.steer + wr.steer);
            let kin = c.wheelbase / p.radius;
            assert!((mean - kin).abs() < 0.05 * kin, "steer {mean} vs L/R {kin}");
            // the steering must hold against the aligning moments: resisting torque, the return
            // needs less holding than steering further
            assert!(p.pinion_torque > 0.0 && p.wheel_torque.0 > p.pinion_torque && p.wheel_torque.1 < p.pinion_torque);
        }
        // small steer (1 km, 0.15 deg): the vector form's Fy part is -Fy k_z times the castor
        // trail at the ground, and seed 001's caster moment (-Fy r tan(castor), the axis through
        // the wheel centre, no k_z) is 11 % above it here (S1: r tan(castor) = 81.3 mm against
        // k_z 76.3 = 72.3 mm). (The trail falls quickly with steer: 4 % by 1.4 deg here.)
        let far = turn_chain(&v, &t, &[1000.0], Pace::Speed(15.0)).expect("far")[0];
        let (wl, wr) = far.wheels;
        let k = &Solver::new(v.left).expect("l").solve(wl.heave, far.rack).expect("s").kingpin;
        let trail = -wl.force[1] * k.axis[2] * k.castor_trail_ground;
        assert!((wl.kingpin.fy - trail).abs() < 0.03 * trail.abs(), "{} vs {trail}", wl.kingpin.fy);
        for w in [&wl, &wr] {
            let ratio = w.kingpin.fy / w.scalar.0;
            assert!(ratio > 0.85 && ratio < 0.92, "{} vs {}", w.kingpin.fy, w.scalar.0);
        }
        // tighter at the same speed: more acceleration, more torque
        assert!(chain[0].pinion_torque > chain[1].pinion_torque && chain[1].pinion_torque > chain[2].pinion_torque);
        // the same acceleration at every radius
        let g = turn_chain(&v, &t, &radii, Pace::LateralAcceleration(4.0)).expect("ay");
        for p in &g {
            assert!((p.ay - 4.0).abs() < 1e-12 && (p.speed - (4.0 * p.radius).sqrt()).abs() < 1e-12);
        }
        // the steer sweep: the steady turn a steering-wheel angle gives is the turn chain's point
        // at that radius (round trip)
        let p = steer_point(&v, &t, 15.0, chain[1].steering_wheel).expect("steer point");
        assert!((p.radius - 50.0).abs() < 1e-4 * 50.0, "{}", p.radius);
        assert!((p.pinion_torque - chain[1].pinion_torque).abs() < 1e-4 * chain[1].pinion_torque);
        assert!(
            steer_point(&v, &t, 25.0, 6.0).is_err(),
            "a full turn of the wheel at 90 km/h is beyond the tyres"
        );
        // beyond the tyres: an error naming the radius
        let e = turn_chain(&v, &t, &[30.0], Pace::LateralAcceleration(12.0)).expect_err("too fast");
        assert!(e.to_string().contains("turn radius = 30"), "{e}");
    }

    /// Parking: straight ahead the two jacking moments cancel through the rack and only the
    /// scrub friction resists, and a larger friction resists more at every angle. With the
    /// castor taken out (ball joints and wheel centre in one transverse plane), the jacking of
    /// positive kingpin inclination alone is left: Gillespie's -(Fz_l + Fz_r) d sin(kpi) sin(delta)
    /// at equal loads, restoring and growing with the angle.
    #[test]
    fn parking_is_scrub_friction_plus_jacking() {
        let mut v = passenger();
        let t = WithPatch(linear());
        let angles: Vec<f64> = [0.0f64, 90.0, 180.0, 360.0].iter().map(|d| d.to_radians()).collect();
        let with = parking(&v, &t, &angles, 0.8, Patch::FromTyre).expect("parking");
        let more = parking(&v, &t, &angles, 1.0, Patch::FromTyre).expect("more friction");
        let without = parking(&v, &t, &angles, 0.0, Patch::FromTyre).expect("no friction");
        let fz = 0.5 * v.chassis.mass * G * v.chassis.front_fraction;
        let st = Solver::new(v.left).expect("l").solve(0.0, 0.0).expect("static");
        let scrub = scrub_friction_torque(0.8, fz, 0.08, 0.09, st.kingpin.scrub_radius);
        let (wl, wr) = with[0].wheels;
        assert!((wl.kingpin.mz + scrub).abs() < 1e-9 && (wr.kingpin.mz + scrub).abs() < 1e-9);
        assert!(
            without[0].rack_force.abs() < 1e-6 * with[0].rack_force.abs(),
            "{}",
            without[0].rack_force
        );
        assert!(with[0].pinion_torque > 0.0);
        for (a, b) in more.iter().zip(&with) {
            assert!(a.pinion_torque > b.pinion_torque);
        }
        // no castor: kingpin inclination alone
        let x = v.left.wheel_centre[0];
        v.left.lower_ball[0] = x;
        v.left.upper_ball[0] = x;
        let st = Solver::new(v.left).expect("l").solve(0.0, 0.0).expect("static");
        assert!(st.kingpin.castor.abs() < 1e-9 && st.kingpin.kingpin_inclination > 0.1);
        let jack = parking(&v, &t, &angles, 0.0, Patch::FromTyre).expect("kpi only");
        let torque: Vec<f64> = jack.iter().map(|p| p.pinion_torque).collect();
        assert!(
            torque[0].abs() < 1e-9 && torque[1] > 0.0 && torque[2] > torque[1] && torque[3] > torque[2],
            "{torque:?}"
        );
        // The jacking moment by energy, independently of the cross product: rotate the upright
        // rigidly about its axis (ball joints and body held) and take the height of the wheel
        // disk's lowest point; M = Fz dz_low/dpsi. Gillespie's small-angle form with the scrub
        // radius, -Fz d sin(kpi) sin(delta), is about half of it here: the contact is the lowest
        // point of the disk, which follows the wheel centre (98 mm from the axis), not a point
        // 50 mm from it.
        let mut left = Solver::new(v.left).expect("l");
        let dir = left.left_turn_rack_sign().expect("dir");
        let per_rad = v.rack_gain / (2.0 * std::f64::consts::PI);
        let r0 = v.left.loaded_radius;
        for (p, sw) in jack.iter().zip(&angles).skip(1) {
            let st = left.solve(0.0, dir * sw * per_rad).expect("state");
            let (k, g) = (v3(st.kingpin.axis).normalize(), v3(st.kingpin.ground_point));
            let wc = v3(st.wheel_centre);
            // the spin axis from the steer and camber of the state (left wheel)
            let spin = Vec3::new(
                -st.steer.sin() * st.camber.cos(),
                st.steer.cos() * st.camber.cos(),
                -st.camber.sin(),
            );
            let z_low = |psi: f64| {
                let rot = nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(k), psi);
                let (c, s) = (g + rot * (wc - g), rot * spin);
                c.z - r0 * (1.0 - s.z * s.z).sqrt()
            };
            let h = 1e-6;
            let energy = fz * (z_low(h) - z_low(-h)) / (2.0 * h);
            let (wl, _) = p.wheels;
            assert!(
                (wl.kingpin.fz - energy).abs() < 0.01 * energy.abs(),
                "{} vs {energy}",
                wl.kingpin.fz
            );
            let gillespie = -fz * st.kingpin.scrub_radius * st.kingpin.kingpin_inclination.sin() * st.steer.sin();
            assert!(wl.kingpin.fz / gillespie > 1.5, "{} vs Gillespie {gillespie}", wl.kingpin.fz);
        }
        // a tyre without a contact patch cannot park
        assert!(parking(&v, &linear(), &angles, 0.8, Patch::FromTyre).is_err());
    }

    /// The vehicle's steer reference holds in parking and the torque chain too: at the same
    /// rack travel the lower-arm reference gives each wheel the steer and wheel-centre height
    /// of [`Solver::solve_steer`], not the wheel-centre-held ones, and a turn adds its roll
    /// travel on top of that height.
    #[test]
    fn the_steer_reference_holds_through_parking_and_turns() {
        let mut v = passenger();
        let t = WithPatch(linear());
        let angles = [0.0, 360f64.to_radians()];
        let centre = parking(&v, &t, &angles, 0.8, Patch::FromTyre).expect("centre");
        v.analysis.steer_reference = SteerReference::LowerArm;
        let arm = parking(&v, &t, &angles, 0.8, Patch::FromTyre).expect("arm");
        let x = arm[1].rack;
        assert_eq!(x, centre[1].rack);
        let mut s = Solver::new(v.left).expect("l");
        let held = s.solve_steer(x, SteerReference::LowerArm).expect("held");
        let (wl, _) = arm[1].wheels;
        assert!((wl.steer - held.steer).abs() < 1e-12, "{} vs {}", wl.steer, held.steer);
        let dz = held.wheel_centre[2] - v.left.wheel_centre[2];
        assert!(dz.abs() > 1e-4, "the lower arm held moves the wheel centre: {dz}");
        assert!((wl.steer - centre[1].wheels.0.steer).abs() > 1e-5);
        // a turn: the roll travel on top of the held height
        let turn = turn_chain(&v, &linear(), &[20.0], Pace::LateralAcceleration(4.0)).expect("turn");
        let (l, _) = turn[0].wheels;
        let mut s = Solver::new(v.left).expect("l");
        let h = s.solve_steer(turn[0].rack, SteerReference::LowerArm).expect("h").wheel_centre[2] - v.left.wheel_centre[2];
        let bump = -0.5 * v.chassis.track_front * turn[0].roll.sin();
        assert!((l.heave - (h + bump)).abs() < 1e-12, "{} vs {h} + {bump}", l.heave);
        let st = s.solve(l.heave, turn[0].rack).expect("st");
        assert!((st.steer - l.steer).abs() < 1e-10, "{} vs {}", st.steer, l.steer);
    }

    /// The torque chain carries Gillespie's scalar forms beside the vector moment on every
    /// wheel of a steady turn: the lateral force's and the aligning moment's parts agree with
    /// the vector form's within the small-angle error (the passenger car: castor 16.2 deg), the
    /// vertical force's keeps its sign, and the parts add up.
    #[test]
    fn steady_turns_carry_the_textbook_forms() {
        let v = passenger();
        let pts = turn_chain(&v, &linear(), &[20.0, 40.0], Pace::LateralAcceleration(3.0)).expect("turns");
        for p in &pts {
            for w in [&p.wheels.0, &p.wheels.1] {
                let s = w.textbook.expect("textbook forms");
                let k = &w.kingpin;
                for (name, a, b) in [("fy", k.fy, s.fy), ("mz", k.mz, s.mz)] {
                    assert!(a * b > 0.0 && (b / a - 1.0).abs() < 0.3, "{name}: vector {a} scalar {b}");
                }
                if k.fz.abs() > 1.0 {
                    assert!(k.fz * s.fz > 0.0, "fz: vector {} scalar {}", k.fz, s.fz);
                }
                assert!((s.total - (s.fx + s.fy + s.fz + s.mz)).abs() < 1e-9 * s.total.abs().max(1.0));
            }
        }
        // parking has its own forms, not these
        let park = parking(&v, &WithPatch(linear()), &[0.5], 0.8, Patch::FromTyre).expect("parking");
        assert!(park[0].wheels.0.textbook.is_none() && park[0].wheels.0.parking.is_some());
    }
}
