//! The point-mass car and the quasi-steady-state lap against closed forms and OpenLapSim's own
//! case (`shared-data`).

use kingpin_vehicle::car::{Aero, Friction, PointMass, Powertrain};
use kingpin_vehicle::envelope::gg_v;
use kingpin_vehicle::track::{Segment, Track};
use kingpin_vehicle::{lap, Start, VehicleError, G};

fn car(mu: f64, power: f64) -> PointMass {
    PointMass {
        mass: 250.0,
        friction_x: Friction::constant(mu),
        friction_y: Friction::constant(mu),
        tyres: 4.0,
        ellipse_exponent: 2.0,
        aero: Aero::default(),
        powertrain: Powertrain::Power {
            power_w: power,
            efficiency: 1.0,
        },
        brake_force: 1e5,
        rolling_resistance: 0.0,
        rotating_mass_factor: 1.0,
    }
}

/// A point mass with constant friction on the skidpad: v = sqrt(mu g R); with downforce
/// m v^2 / R = mu (m g + 0.5 rho cl_a v^2), so v^2 = mu m g / (m / R - 0.5 mu rho cl_a).
#[test]
fn skidpad_is_the_closed_form() {
    let r = 9.125;
    let mut c = car(1.5, 60e3);
    let l = lap(&c, &Track::skidpad(), Start::Flying).expect("lap");
    let v = (1.5 * G * r).sqrt();
    let t = 2.0 * std::f64::consts::PI * r / v;
    assert!((l.time / t - 1.0).abs() < 1e-6, "{} vs {t}", l.time);
    assert!(l.speed.iter().all(|s| (s / v - 1.0).abs() < 1e-6));
    // (no drag: holding a circle against drag needs longitudinal grip the closed form has not)
    c.aero = Aero {
        rho: 1.2,
        cl_a: 3.0,
        cd_a: 0.0,
    };
    let l = lap(&c, &Track::skidpad(), Start::Flying).expect("lap");
    let v = (1.5 * c.mass * G / (c.mass / r - 0.5 * 1.5 * 1.2 * 3.0)).sqrt();
    assert!((l.speed[10] / v - 1.0).abs() < 1e-6, "{} vs {v}", l.speed[10]);
    let t = 2.0 * std::f64::consts::PI * r / v;
    assert!((l.time / t - 1.0).abs() < 1e-6, "{} vs {t}", l.time);
}

/// Straight-line acceleration under a constant power limit (no drag): grip-limited at mu g up
/// to v1 = P / (m mu g), then m v dv/ds = P / v, so s - s1 = m (v^3 - v1^3) / (3 P) and
/// t - t1 = m (v^2 - v1^2) / (2 P).
#[test]
fn constant_power_acceleration_is_the_closed_form() {
    let (mu, p) = (1.4, 60e3);
    let c = car(mu, p);
    let l = lap(&c, &Track::acceleration(), Start::From(0.0)).expect("lap");
    let m = c.mass;
    let a = mu * G;
    let v1 = p / (m * a);
    let (t1, s1) = (v1 / a, v1 * v1 / (2.0 * a));
    let v2 = (v1.powi(3) + 3.0 * p * (75.0 - s1) / m).cbrt();
    let t = t1 + m * (v2 * v2 - v1 * v1) / (2.0 * p);
    assert!((l.time / t - 1.0).abs() < 0.005, "{} vs {t}", l.time);
    assert!((l.top_speed / v2 - 1.0).abs() < 0.005, "{} vs {v2}", l.top_speed);
    // a flying lap of a sprint is refused
    let e = lap(&c, &Track::acceleration(), Start::Flying).expect_err("open track");
    assert!(e.to_string().contains("a flying lap needs a closed track"), "{e}");
}

/// A flying lap is the second lap of two from standing (the start speed is the end speed, not
/// the slowest corner's): an oval of 100 + 200 + 100 m straights and two 20 m hairpins.
#[test]
fn a_flying_lap_is_the_second_of_two() {
    use std::f64::consts::PI;
    let c = car(1.4, 40e3);
    let one = [
        Segment::Straight { length: 100.0 },
        Segment::Arc { radius: 20.0, angle: PI },
        Segment::Straight { length: 200.0 },
        Segment::Arc { radius: 20.0, angle: PI },
        Segment::Straight { length: 100.0 },
    ];
    let oval = Track::from_segments("oval", &one, 0.1, true).expect("oval");
    let flying = lap(&c, &oval, Start::Flying).expect("flying");
    let two: Vec<Segment> = one.iter().chain(one.iter()).copied().collect();
    let twice = Track::from_segments("two laps", &two, 0.1, false).expect("two");
    let both = lap(&c, &twice, Start::From(0.0)).expect("two laps");
    let n = both.elapsed.len();
    let second = both.elapsed[n - 1] - both.elapsed[(n - 1) / 2];
    assert!((flying.time / second - 1.0).abs() < 2e-3, "{} vs {second}", flying.time);
    let corner = c.corner_speed(1.0 / 20.0, 150.0);
    let (first, last) = (flying.speed[0], flying.speed[flying.speed.len() - 1]);
    assert!(first > 1.2 * corner, "{first} vs the hairpin's {corner}");
    assert!((first - last).abs() < 1e-6 * first, "{first} {last}");
}

/// An x, y centre line (TUMFTM's form): a circle of 50 m sampled at 300 points drives as the
/// arc of segments; a line that does not close, and a square's kinked corners, are errors.
#[test]
fn a_centre_line_is_its_curvature() {
    use std::f64::consts::PI;
    let c = car(1.5, 60e3);
    let r = 50.0;
    let pts: Vec<(f64, f64)> = (0..300)
        .map(|i| {
            let t = 2.0 * PI * i as f64 / 300.0;
            (r * t.cos(), r * t.sin())
        })
        .collect();
    let xy = Track::from_xy("circle", &pts, 0.5, true).expect("circle");
    assert!((xy.length() / (2.0 * PI * r) - 1.0).abs() < 1e-3, "{}", xy.length());
    assert!(xy.curvature.iter().all(|k| (k * r - 1.0).abs() < 1e-3), "left turn, 1/50");
    let arc = Track::from_segments(
        "arc",
        &[Segment::Arc {
            radius: r,
            angle: 2.0 * PI,
        }],
        0.5,
        true,
    )
    .expect("arc");
    let (a, b) = (lap(&c, &xy, Start::Flying).expect("xy"), lap(&c, &arc, Start::Flying).expect("arc"));
    assert!((a.time / b.time - 1.0).abs() < 2e-3, "{} vs {}", a.time, b.time);
    // half the circle, said to be closed
    let e = Track::from_xy("half", &pts[..150], 0.5, true).expect_err("open");
    assert!(
        e.to_string().contains("does not close: its last point lies 100.0 m from its first"),
        "{e}"
    );
    // a square of 100 m sides, 1 m apart: its corners are kinks
    let mut sq = Vec::new();
    for (x0, y0, dx, dy) in [
        (0.0, 0.0, 1.0, 0.0),
        (100.0, 0.0, 0.0, 1.0),
        (100.0, 100.0, -1.0, 0.0),
        (0.0, 100.0, 0.0, -1.0),
    ] {
        for k in 0..100 {
            sq.push((x0 + dx * k as f64, y0 + dy * k as f64));
        }
    }
    let e = Track::from_xy("square", &sq, 0.5, true).expect_err("kink");
    assert!(e.to_string().contains("a kink in the points"), "{e}");
}

/// The envelope: at zero lateral acceleration the whole grip (or the power) drives and brakes;
/// at the largest lateral acceleration nothing is left; it is symmetric in ay.
#[test]
fn the_gg_envelope_closes_at_the_lateral_limit() {
    let c = car(1.5, 60e3);
    let s = &gg_v(&c, &[5.0, 20.0], 21)[1];
    assert!((s.ay_max - 1.5 * G).abs() < 1e-9);
    let mid = 10;
    assert!((s.ax_brake[mid] + 1.5 * G).abs() < 1e-9, "{}", s.ax_brake[mid]);
    assert!((s.ax_drive[mid] - 60e3 / 20.0 / c.mass).abs() < 1e-9);
    assert!(s.ax_drive[0].abs() < 1e-9 && s.ax_brake[20].abs() < 1e-9);
    for i in 0..21 {
        assert!((s.ax_brake[i] - s.ax_brake[20 - i]).abs() < 1e-9);
    }
}

/// Bad input is named: a torque curve out of order, no gears, a radius given in mm, a kink
/// below 2 m radius, distances that do not rise, a car that cannot move off.
#[test]
fn bad_input_is_named() {
    let mut c = car(1.4, 60e3);
    c.powertrain = Powertrain::Engine {
        torque_curve: vec![(0.0, 200.0), (7000.0, 430.0), (3000.0, 300.0)],
        gears: vec![10.0],
        final_drive: 1.0,
        efficiency: 0.95,
        tyre_radius: 0.32,
    };
    let e = c.check().expect_err("order");
    assert!(e.to_string().starts_with("torque_curve[2] = 3000: engine speeds must rise"), "{e}");
    if let Powertrain::Engine { torque_curve, gears, .. } = &mut c.powertrain {
        torque_curve.swap(1, 2);
        gears.clear();
    }
    assert!(c.check().expect_err("gears").to_string().contains("a gear list needs one gear"));
    if let Powertrain::Engine { gears, tyre_radius, .. } = &mut c.powertrain {
        gears.push(10.0);
        *tyre_radius = 320.0;
    }
    assert!(c.check().expect_err("mm").to_string().contains("mm given as m?"));
    let kink = Track::from_curvature("t", &[(0.0, 0.0), (10.0, 0.8), (20.0, 0.0)], 1.0, false).expect_err("kink");
    assert!(
        matches!(&kink, VehicleError::Track(m) if m.contains("point 2 (at 10 m): radius 1.250 m")),
        "{kink}"
    );
    let back = Track::from_curvature("t", &[(0.0, 0.0), (10.0, 0.0), (5.0, 0.0)], 1.0, false).expect_err("order");
    assert!(back.to_string().contains("point 3: distance 5 m does not rise from 10 m"), "{back}");
    let arc = Track::from_segments("t", &[Segment::Arc { radius: 1.0, angle: 1.0 }], 1.0, false).expect_err("arc");
    assert!(arc.to_string().contains("radius 1 m below 2 m"), "{arc}");
    let mut still = car(1.4, 60e3);
    still.powertrain = Powertrain::Engine {
        torque_curve: vec![(1000.0, 200.0), (7000.0, 300.0)],
        gears: vec![10.0],
        final_drive: 1.0,
        efficiency: 0.95,
        tyre_radius: 0.32,
    };
    let e = lap(&still, &Track::acceleration(), Start::From(0.0)).expect_err("stall");
    assert!(e.to_string().contains("cannot move off"), "{e}");
}

/// OpenLapSim's own case (`../shared/reference/laptime/openlapsim`, GPL-3.0 data, no code):
/// its point-mass car on its 6950 m track, a flying lap, within 2 % of its published 121.054 s
/// and 296.6 km/h (its README: an exact integration of the same physics gives about 122.0 s and
/// 300.1 km/h).
#[cfg(feature = "shared-data")]
#[test]
fn openlapsim_case_within_two_percent() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/reference/laptime/openlapsim");
    let setup: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("SetupFile.json")).expect("setup")).expect("json");
    let num = |k: &str| setup[k].as_f64().unwrap_or_else(|| panic!("{k}"));
    let list = |k: &str| {
        setup[k]
            .as_array()
            .expect(k)
            .iter()
            .map(|x| x.as_f64().expect(k))
            .collect::<Vec<_>>()
    };
    let grip = |g: f64| Friction {
        mu0: g,
        dmu_dfz: -g * num("loadEff") / 1e4,
        fz0: 0.0,
        scale: 1.0,
    };
    let c = PointMass {
        mass: num("mcar"),
        friction_x: grip(num("gripx")),
        friction_y: grip(num("gripy")),
        tyres: 1.0,
        ellipse_exponent: 2.0,
        aero: Aero {
            rho: num("rho"),
            cl_a: num("clt") * num("afrcar"),
            cd_a: num("cx") * num("afrcar"),
        },
        powertrain: Powertrain::Engine {
            torque_curve: list("EngRpm").into_iter().zip(list("EngNm")).collect(),
            gears: list("rGearRat"),
            final_drive: 1.0,
            efficiency: num("reff"),
            tyre_radius: num("rtyre"),
        },
        brake_force: num("mbrk") / num("rtyre"),
        rolling_resistance: 0.0,
        rotating_mass_factor: 1.0,
    };
    let text = std::fs::read_to_string(dir.join("TrackFile.txt")).expect("track");
    let points: Vec<(f64, f64)> = text
        .lines()
        .filter_map(|l| {
            let mut it = l.split_whitespace().map(|x| x.parse::<f64>());
            Some((it.next()?.ok()?, it.next()?.ok()?))
        })
        .collect();
    let track = Track::from_curvature("OpenLapSim", &points, 1.0, true).expect("track");
    let l = lap(&c, &track, Start::Flying).expect("lap");
    let kph = l.top_speed * 3.6;
    eprintln!("OpenLapSim case: {:.3} s, {kph:.1} km/h ({} passes)", l.time, l.passes);
    assert!((l.time / 121.054 - 1.0).abs() < 0.02, "{}", l.time);
    assert!((kph / 296.6 - 1.0).abs() < 0.02, "{kph}");
}
