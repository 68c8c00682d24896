//! The yaw-moment diagram against the bicycle model's closed forms and its invariants.

use kingpin_steer::linear::LinearTire;
use kingpin_steer::transfer::Chassis;
use kingpin_vehicle::ymd::{ymd, FourWheel};

fn chassis(front_fraction: f64, k_front: f64, k_rear: f64) -> Chassis {
    Chassis {
        mass: 280.0,
        front_fraction,
        wheelbase: 1.55,
        track_front: 1.2,
        track_rear: 1.15,
        cg_height: 0.3,
        roll_centre_front: 0.03,
        roll_centre_rear: 0.05,
        roll_stiffness_front: k_front,
        roll_stiffness_rear: k_rear,
        unsprung_front: 0.0,
        unsprung_rear: 0.0,
        unsprung_height: 0.0,
        unsprung_height_rear: None,
        sprung_front_fraction: None,
    }
}

/// A linear tyre with cornering stiffness `coef` x Fz, no trail, no rolling resistance, capped
/// at `mu` Fz.
fn linear(coef: f64, mu: f64) -> LinearTire {
    LinearTire {
        cornering_coefficient: coef,
        camber_coefficient: 0.0,
        trail_zero: 0.0,
        trail_zero_slip: 0.1,
        rolling_resistance: 0.0,
        friction: mu,
        nominal_load: 700.0,
        radius: 0.23,
    }
}

/// Near straight running the control and stability moments (the partial derivatives at zero yaw
/// rate) are the bicycle model's closed forms from the axles' cornering stiffnesses Cf, Cr (the
/// tyres' coefficient times the axle's static load): dN/d(steer) = a Cf, dN/d(beta) = b Cr -
/// a Cf (within 2 %).
#[test]
fn straight_running_is_the_bicycle_model() {
    let c = chassis(0.47, 3e4, 3e4);
    let (tf, tr) = (linear(10.0, 5.0), linear(12.0, 5.0));
    let car = FourWheel {
        chassis: &c,
        front: &tf,
        rear: &tr,
        toe: (0.0, 0.0),
        camber: (0.0, 0.0),
    };
    let u = 15.0;
    let d = ymd(&car, u, 0.1, 0.1, 5);
    let g = kingpin_vehicle::G;
    let (a, b) = (c.wheelbase * (1.0 - c.front_fraction), c.wheelbase * c.front_fraction);
    let (cf, cr) = (10.0 * c.mass * g * c.front_fraction, 12.0 * c.mass * g * (1.0 - c.front_fraction));
    let (control, stability) = (a * cf, b * cr - a * cf);
    assert!((d.control / control - 1.0).abs() < 0.02, "{} vs {control}", d.control);
    assert!((d.stability / stability - 1.0).abs() < 0.02, "{} vs {stability}", d.stability);
    assert!(
        d.stability > 0.0,
        "stiffer rear tyres: stable (a slip to the left yaws the car left, into its path)"
    );
    assert_eq!(d.unconverged, 0);
}

/// Swapping the axles' grip flips the limit balance: less front grip pushes (CN < 0 at the
/// largest Ay), less rear grip turns in (CN > 0).
#[test]
fn axle_grip_sets_the_limit_balance() {
    let c = chassis(0.5, 3e4, 3e4);
    let (lo, hi) = (linear(10.0, 1.2), linear(10.0, 1.5));
    let at = |front: &LinearTire, rear: &LinearTire| {
        let car = FourWheel {
            chassis: &c,
            front,
            rear,
            toe: (0.0, 0.0),
            camber: (0.0, 0.0),
        };
        ymd(&car, 15.0, 15f64.to_radians(), 10f64.to_radians(), 21)
    };
    let push = at(&lo, &hi);
    let turn = at(&hi, &lo);
    assert!(
        push.limit_balance < 0.0 && turn.limit_balance > 0.0,
        "{} {}",
        push.limit_balance,
        turn.limit_balance
    );
    // the trim limit is the weaker axle's grip, about 1.2 g
    let g = kingpin_vehicle::G;
    assert!((push.trim_ay_max.0 / g - 1.2).abs() < 0.05, "{}", push.trim_ay_max.0 / g);
}

/// A saturating tyre whose friction falls with load: mu = 1.6 - 0.4 Fz / kN, Fy = -min(C Fz
/// |alpha|, mu Fz) sign(alpha).
struct Sensitive;

impl kingpin_tire::TireModel for Sensitive {
    fn evaluate(&self, op: &kingpin_tire::OperatingPoint) -> Result<kingpin_tire::TireOutput, kingpin_tire::ModelError> {
        let mu = (1.6 - 0.4 * op.fz / 1e3).max(0.1);
        let f = (10.0 * op.fz * op.alpha.abs()).min(mu * op.fz);
        Ok(kingpin_tire::TireOutput {
            fy: -f * op.alpha.signum(),
            fz: op.fz,
            alpha: op.alpha,
            ..Default::default()
        })
    }
    fn nominal_load(&self) -> f64 {
        700.0
    }
    fn unloaded_radius(&self) -> f64 {
        0.23
    }
}

/// With friction falling with load, more front roll stiffness moves the limit balance towards
/// understeer (more transfer at the front loses front grip), and the trim limit falls.
#[test]
fn front_roll_stiffness_moves_the_balance_towards_understeer() {
    let t = Sensitive;
    let at = |kf: f64| {
        let c = chassis(0.5, kf, 3e4);
        let car = FourWheel {
            chassis: &c,
            front: &t,
            rear: &t,
            toe: (0.0, 0.0),
            camber: (0.0, 0.0),
        };
        ymd(&car, 15.0, 15f64.to_radians(), 10f64.to_radians(), 21)
    };
    let (soft, stiff) = (at(1.5e4), at(6e4));
    assert!(
        stiff.limit_balance < soft.limit_balance,
        "{} vs {}",
        stiff.limit_balance,
        soft.limit_balance
    );
    assert!(
        soft.limit_balance > 0.0 && stiff.limit_balance < 0.0,
        "{} {}",
        soft.limit_balance,
        stiff.limit_balance
    );
}
