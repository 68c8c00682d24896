//! What `kingpin eps` prints: the summary and the JSON.

use super::run::*;
use super::spec::*;
use kingpin_steer::eps::EpsPoint;
use kingpin_tire::TireModel;
use serde_json::{json, Value};

impl StraightAhead {
    /// The line the text and report give (None when the rack carries less than 0.5 N).
    pub fn text(&self) -> Option<String> {
        (self.rack_force.abs() >= 0.5).then(|| {
            format!(
                "straight ahead at {:.0} km/h the rack carries {:.1} N (from Fy+Mz {:.1} N, from Fz {:.1} N): the tyre's own Fy {:+.1} N and Mz {:+.2} N m at zero slip (Fz {:.0} N, IA {:.2} deg), its ply steer and conicity, which one tyre model puts on both wheels alike; not a sign error (the linear tyre, --model linear, has none)",
                self.speed * 3.6,
                self.rack_force,
                self.rack_parts.1,
                self.rack_parts.2,
                self.fy,
                self.mz,
                self.fz,
                self.gamma * DEG
            )
        })
    }
}

impl EpsRun {
    /// `kingpin eps --json`.
    pub fn to_json(&self) -> Value {
        json!({
            "warnings": self.warnings,
            "tyre": self.tyre,
            "map": self.map,
            "assist": self.assist,
            "boost": self.boost,
            "parking": self.parking_json,
            "front_fx_n": [self.options.fx_left_n, self.options.fx_right_n],
            "motor_sizing": self.motor.map(|(f, m)| json!({"assist_rack_force_n": f, "duty": m})),
            "straight_ahead": self.straight,
            "tables": self.tables(),
            "column": self.vehicle.column,
        })
    }

    /// The map as named columns in the text's units (km/h, deg, N, N m), one entry a map point:
    /// speed_kph, steering_wheel_deg, road_wheel_left_deg, road_wheel_right_deg, ay_m_s2,
    /// rack_n, rack_from_fx_n, rack_from_fy_mz_n, rack_from_fz_n, pinion_nm, wheel_nm,
    /// wheel_return_nm. The map itself is SI.
    pub fn tables(&self) -> Value {
        let col = |f: fn(&EpsPoint) -> f64| self.map.iter().map(f).collect::<Vec<f64>>();
        json!({"map": {
            "speed_kph": col(|p| p.speed * 3.6),
            "steering_wheel_deg": col(|p| p.steering_wheel.to_degrees()),
            "road_wheel_left_deg": col(|p| p.road_wheel.0.to_degrees()),
            "road_wheel_right_deg": col(|p| p.road_wheel.1.to_degrees()),
            "ay_m_s2": col(|p| p.ay),
            "rack_n": col(|p| p.rack_force),
            "rack_from_fx_n": col(|p| p.rack_parts.0),
            "rack_from_fy_mz_n": col(|p| p.rack_parts.1),
            "rack_from_fz_n": col(|p| p.rack_parts.2),
            "pinion_nm": col(|p| p.pinion_torque),
            "wheel_nm": col(|p| p.wheel_torque),
            "wheel_return_nm": col(|p| p.wheel_torque_return),
        }})
    }

    /// The table `kingpin eps` prints.
    pub fn text(&self) -> String {
        let (a, v, map, parking, parking_json) = (&self.options, &self.vehicle, &self.map, &self.parking, &self.parking_json);
        let (coef, mf) = (self.tyre.cornering_coefficient, &self.model.0);
        let mut out = String::new();
        match a.model {
            ForceModel::Linear => outln!(
                out,
                "{}: linear tyre C_alpha/Fz {:.2} 1/rad, t_p0 {} m, f_r {}, mu {}",
                v.name,
                coef,
                a.trail_zero,
                a.rolling_resistance,
                a.friction
            ),
            ForceModel::Tire => outln!(out, "{}: forces from {}", v.name, mf.name()),
        }
        if a.fx_left_n != 0.0 || a.fx_right_n != 0.0 {
            outln!(
                out,
                "  driving (+) / braking (-) force at the front wheels: left {} N, right {} N (torque steer and brake pull through the scrub radius; the rack's 'from Fx' column)",
                a.fx_left_n,
                a.fx_right_n
            );
        }
        outln!(
            out,
            "  column efficiency {} forward, {} backward, friction {} N m",
            v.column.forward_efficiency,
            v.column.backward_efficiency,
            v.column.friction_torque
        );
        outln!(
            out,
            "  {:>8} {:>8} {:>8} {:>8} {:>10} {:>10} {:>10} {:>10} {:>10}",
            "V km/h",
            "SW deg",
            "RW deg",
            "Ay m/s2",
            "rack N",
            "from Fx",
            "from Fy+Mz",
            "from Fz",
            "wheel Nm"
        );
        for p in map.iter().filter(|p| a.in_table(p.steering_wheel)) {
            outln!(
                out,
                "  {:>8.0} {:>8.0} {:>8.2} {:>8.2} {:>10.1} {:>10.1} {:>10.1} {:>10.1} {:>10.3}",
                p.speed * 3.6,
                p.steering_wheel * DEG,
                0.5 * (p.road_wheel.0 + p.road_wheel.1) * DEG,
                p.ay,
                p.rack_force,
                p.rack_parts.0,
                p.rack_parts.1,
                p.rack_parts.2,
                p.wheel_torque
            );
        }
        if let Some(t) = self.straight.first().and_then(StraightAhead::text) {
            outln!(out, "  {t}");
        }
        match &parking {
        Ok(_) => outln!(out,
            "  parking (standstill, friction {}): scrub torque {:.1} N m per wheel; with the jacking moments at most {:.2} N m at the wheel ({:.0} deg); driver {:.2} N m with {:.2} N m of assist",
            a.parking_friction,
            parking_json["scrub_torque_per_wheel_nm"].as_f64().unwrap_or(f64::NAN),
            parking_json["wheel_torque_nm"].as_f64().unwrap_or(f64::NAN),
            parking_json["at_steering_wheel_deg"].as_f64().unwrap_or(f64::NAN),
            parking_json["driver_torque_nm"].as_f64().unwrap_or(f64::NAN),
            parking_json["assist_torque_nm"].as_f64().unwrap_or(f64::NAN)
        ),
        Err(e) => outln!(out, "  parking: not computed ({e})"),
    }
        if let Some(p) = self.scalar_point() {
            outln!(
                out,
                "  scalar forms (static arms, small angles: Gillespie 1992, the EPS summary) beside the vector form at {:.0} km/h, {:.0} deg [N m]:",
                p.speed * 3.6,
                p.steering_wheel * DEG
            );
            for (side, k, sc) in [("left", &p.kingpin.0, &p.scalar.0), ("right", &p.kingpin.1, &p.scalar.1)] {
                outln!(
                    out,
                    "    {side:<5} Fx {:>8.2} / {:>8.2}   Fy {:>8.2} / {:>8.2}   Fz {:>8.2} / {:>8.2}   Mz {:>8.2} / {:>8.2}   total {:>8.2} / {:>8.2}",
                    k.fx, sc.fx, k.fy, sc.fy, k.fz, sc.fz, k.mz, sc.mz, k.total, sc.total
                );
            }
        }
        if let Some((f, m)) = &self.motor {
            outln!(
                out,
                "  motor sizing (lock to lock in {} s): rack {:.3} m/s with {:.0} N of assist: {:.0} W at the rack, {:.0} W at the motor shaft, {:.0} W electrical; motor {:.2} N m at {:.0} rpm",
                a.lock_to_lock_s.unwrap_or(f64::NAN),
                m.rack_speed,
                f,
                m.rack_power,
                m.shaft_power,
                m.electrical_power,
                m.motor_torque,
                m.motor_speed * 60.0 / (2.0 * std::f64::consts::PI)
            );
        }
        out
    }
}
