//! What `kingpin steer` prints: the summary and the JSON.

use super::run::*;
use super::spec::*;
use crate::error::Result;
use kingpin_steer::analysis::SteerReport;
use kingpin_steer::vehicle::Vehicle;

impl Steering {
    /// `kingpin steer --json`.
    pub fn to_json(&self) -> Result<serde_json::Value> {
        let mut j = match self.result() {
            Some(r) => serde_json::to_value(r)?,
            None => {
                let mut g = serde_json::to_value(self.geometry())?;
                if let Some(o) = g.as_object_mut() {
                    o.insert("geometry_only".into(), serde_json::to_value(&self.vehicle.missing)?);
                }
                g
            }
        };
        if let Some(obj) = j.as_object_mut() {
            obj.insert("tables".into(), self.tables());
            obj.insert(
                "steer_reference".into(),
                serde_json::to_value(self.vehicle.analysis.steer_reference)?,
            );
            if let Some(l) = &self.loads {
                obj.insert("loads".into(), serde_json::to_value(l)?);
            }
            if !self.turns.is_empty() {
                obj.insert("transfer_at".into(), serde_json::to_value(&self.turns)?);
            }
            if let Some(b) = &self.banked {
                obj.insert("banked".into(), serde_json::to_value(b)?);
            }
            if let Some(b) = &self.steering_box {
                obj.insert("steering_box".into(), serde_json::to_value(b)?);
            }
            if let Some((f, rows)) = &self.toe_overlay {
                obj.insert(
                    "toe_overlay".into(),
                    serde_json::json!({"file": f.display().to_string(), "rows": rows}),
                );
            }
            if let Some(c) = &self.swamy_chain {
                obj.insert("swamy_chain".into(), serde_json::to_value(c)?);
                obj.insert("swamy_chain_notes".into(), serde_json::to_value(SWAMY_NOTES)?);
            }
            if let Some((steer, m)) = &self.wrench {
                obj.insert("wrench".into(), serde_json::json!({"steer": steer, "kingpin": m}));
            }
        }
        Ok(j)
    }

    /// The sweeps as named columns in the units the text gives (mm, deg, percent), each column a
    /// list of the same length: `bump` (heave_mm, toe_in_deg, camber_deg), `roll` (roll_deg,
    /// toe_in_left_deg, toe_in_right_deg), `ackermann` (rack_mm, steering_wheel_deg, inner_deg,
    /// outer_deg, ideal_inner_deg, radius_m, percent_a/b/c) and, with a tyre, `toe` (radius_m,
    /// ackermann_deg, need_deg, linkage_deg, load_outer_n, load_inner_n). The rest of the JSON
    /// is SI (radians, metres), as every `--json`.
    pub fn tables(&self) -> serde_json::Value {
        use serde_json::json;
        let g = self.geometry();
        let deg = |x: f64| x.to_degrees();
        let col = |f: &dyn Fn(usize) -> f64, n: usize| (0..n).map(f).collect::<Vec<f64>>();
        let (nb, nr, na) = (g.bump.len(), g.roll.len(), g.ackermann.len());
        let mut t = json!({
            "bump": {
                "heave_mm": col(&|i| g.bump[i].0 * 1e3, nb),
                "toe_in_deg": col(&|i| deg(g.bump[i].1), nb),
                "camber_deg": col(&|i| deg(g.bump[i].2), nb),
            },
            "roll": {
                "roll_deg": col(&|i| deg(g.roll[i].0), nr),
                "toe_in_left_deg": col(&|i| deg(g.roll[i].1), nr),
                "toe_in_right_deg": col(&|i| deg(g.roll[i].2), nr),
            },
            "ackermann": {
                "rack_mm": col(&|i| g.ackermann[i].rack * 1e3, na),
                "steering_wheel_deg": col(&|i| deg(g.ackermann[i].pinion), na),
                "inner_deg": col(&|i| deg(g.ackermann[i].inner), na),
                "outer_deg": col(&|i| deg(g.ackermann[i].outer), na),
                "ideal_inner_deg": col(&|i| deg(g.ackermann[i].ideal_inner), na),
                "radius_m": col(&|i| g.ackermann[i].radius, na),
                "percent_a": col(&|i| 100.0 * g.ackermann[i].percent[0], na),
                "percent_b": col(&|i| 100.0 * g.ackermann[i].percent[1], na),
                "percent_c": col(&|i| 100.0 * g.ackermann[i].percent[2], na),
            },
        });
        if let (Some(r), Some(o)) = (self.result(), t.as_object_mut()) {
            let n = r.toe.len();
            o.insert(
                "toe".into(),
                json!({
                    "radius_m": col(&|i| r.toe[i].need.radius, n),
                    "ackermann_deg": col(&|i| deg(r.toe[i].need.ackermann_angle), n),
                    "need_deg": col(&|i| deg(r.toe[i].need.difference), n),
                    "linkage_deg": col(&|i| deg(r.toe[i].linkage_difference), n),
                    "load_outer_n": col(&|i| r.toe[i].loads.0, n),
                    "load_inner_n": col(&|i| r.toe[i].loads.1, n),
                }),
            );
        }
        t
    }

    /// The summary `kingpin steer` prints.
    pub fn text(&self) -> String {
        let mut s = summary_text(&self.vehicle, self.geometry(), self.result());
        if let Some(l) = &self.loads {
            s.push_str(&loads_text(l));
        }
        s.push_str(&transfers_text(&self.turns, self.banked.as_ref()));
        if let Some((f, rows)) = &self.toe_overlay {
            outln!(s, "toe table {} beside the linkage (outer minus inner steer) [deg]:", f.display());
            outln!(
                s,
                "  {:>9} {:>9} {:>9} {:>9} {:>11} {:>11}",
                "radius m",
                "outer",
                "inner",
                "given",
                "linkage",
                "difference"
            );
            for r in rows {
                outln!(
                    s,
                    "  {:>9.3} {:>9.2} {:>9.2} {:>9.2} {:>11} {:>11}",
                    r.radius,
                    r.outer * DEG,
                    r.inner * DEG,
                    r.difference * DEG,
                    r.linkage.map_or("-".into(), |x| format!("{:.2}", x * DEG)),
                    r.linkage.map_or("-".into(), |x| format!("{:+.2}", (x - r.difference) * DEG))
                );
            }
        }
        if let Some(b) = &self.steering_box {
            outln!(
                s,
                "steering box of ratio {} (efficiency {}): {:.2} turns lock to lock for the road wheel's {:.1} deg; this rack: overall ratio {:.2} at centre, {:.2} turns; the rack of the box's ratio for this corner's {:.1} mm steering arm: {:.1} mm a turn{}",
                b.ratio,
                b.efficiency,
                b.box_turns,
                b.road_wheel_lock_to_lock * DEG,
                b.rack_ratio,
                b.rack_turns,
                b.steering_arm * 1e3,
                b.equivalent_rack_per_turn * 1e3,
                match b.parking_wheel_torque {
                    Some((bx, rk)) => format!("; parking peak at the steering wheel: {bx:.2} N m through the box, {rk:.2} N m through this rack"),
                    None => String::new(),
                }
            );
        }
        if let Some(checks) = &self.swamy_chain {
            outln!(s, "Swamy et al. (2020), Tables 4-7, from the paper's inputs (stepwise: on the printed inputs of the step; chained: from the inputs):");
            outln!(s, "  {:<70} {:>10} {:>10} {:>10}", "", "stepwise", "chained", "printed");
            for c in checks {
                outln!(
                    s,
                    "  {:<70} {:>10.4} {:>10.4} {:>10.4}{}",
                    c.name,
                    c.stepwise,
                    c.chained,
                    c.published,
                    if c.agrees { "" } else { "  <- the printed number does not follow" }
                );
            }
            for n in SWAMY_NOTES {
                outln!(s, "  note: {n}");
            }
        }
        if let Some((steer, m)) = &self.wrench {
            outln!(
                s,
                "wrench at the left wheel ({:.2} deg of steer): kingpin moment {:.2} N m = Fx {:.2} + Fy {:.2} + Fz {:.2} + Mx {:.2} + My {:.2} + Mz {:.2} (vector form)",
                if (steer * DEG).abs() < 5e-3 { 0.0 } else { steer * DEG },
                m.total,
                m.fx,
                m.fy,
                m.fz,
                m.mx,
                m.my,
                m.mz
            );
        }
        s
    }
}

/// The summary of the analyses `kingpin steer` prints.
pub fn summary_text(v: &Vehicle, g: &kingpin_steer::analysis::Geometry, r: Option<&SteerReport>) -> String {
    let mut out = String::new();
    let k = &g.static_left.kingpin;
    outln!(out, "{}", v.name);
    outln!(out,
        "  static (left front): castor {:.2} deg, kingpin inclination {:.2} deg, castor trail at ground {:.1} mm, mechanical trail {:.1} mm,",
        k.castor * DEG,
        k.kingpin_inclination * DEG,
        k.castor_trail_ground * 1e3,
        k.mechanical_trail * 1e3
    );
    outln!(
        out,
        "    scrub radius {:.1} mm, kingpin offset at hub {:.1} mm, camber {:.2} deg, toe-in {:.3} deg",
        k.scrub_radius * 1e3,
        k.kingpin_offset_hub * 1e3,
        g.static_left.camber * DEG,
        g.static_toe * DEG
    );
    let slope = |pts: &[(f64, f64)]| -> f64 {
        let mid = pts.len() / 2;
        if mid == 0 || mid + 1 >= pts.len() {
            return f64::NAN;
        }
        (pts[mid + 1].1 - pts[mid - 1].1) / (pts[mid + 1].0 - pts[mid - 1].0)
    };
    let bump: Vec<(f64, f64)> = g.bump.iter().map(|b| (b.0, b.1)).collect();
    let roll: Vec<(f64, f64)> = g.roll.iter().map(|b| (b.0, b.1)).collect();
    outln!(
        out,
        "  bump steer {:.3} deg/10 mm (toe-in per wheel travel up), roll steer {:.3} deg/deg (left toe-in per roll)",
        slope(&bump) * DEG * 0.01,
        slope(&roll)
    );
    if let (Some(f), Some(l)) = (g.ackermann.first(), g.ackermann.last()) {
        outln!(
            out,
            "  steering ratio {:.2}:1 at straight-ahead; full rack: inner {:.2} deg, outer {:.2} deg (ideal inner {:.2}), radius {:.2} m",
            g.steering_ratio,
            l.inner * DEG,
            l.outer * DEG,
            l.ideal_inner * DEG,
            l.radius
        );
        outln!(out,
            "  percent Ackermann at full rack: A {:.1} %, B {:.1} %, C {:.1} % (without static toe: {:.1} / {:.1} / {:.1} %); first step A {:.1} %",
            100.0 * l.percent[0],
            100.0 * l.percent[1],
            100.0 * l.percent[2],
            100.0 * l.percent_no_toe[0],
            100.0 * l.percent_no_toe[1],
            100.0 * l.percent_no_toe[2],
            100.0 * f.percent[0]
        );
    }
    let Some(r) = r else {
        outln!(
            out,
            "  (a geometry-only vehicle file: no load transfer, peak lateral acceleration or toe need without [mass], [roll] and [tyre])"
        );
        return out;
    };
    outln!(
        out,
        "  load transfer at 1 g (Milliken): front {:.1} N, rear {:.1} N; roll gradient {:.3} deg/g",
        r.transfer_1g.0,
        r.transfer_1g.1,
        r.transfer_1g.2 * DEG
    );
    let (ay, loads, fys) = r.peak_ay;
    outln!(out,
        "  peak lateral acceleration (Swamy et al. 2020, (1)-(5)): {:.3} m/s^2 = {:.2} g; front loads {:.1} / {:.1} N, peak forces {:.1} / {:.1} N (outer / inner)",
        ay,
        ay / kingpin_steer::transfer::G,
        loads.0,
        loads.1,
        fys.0,
        fys.1
    );
    let m = &r.peak_ay_milliken;
    outln!(
        out,
        "  peak lateral acceleration (Milliken, both axles): {:.3} m/s^2, limited by the {} axle (capacities {:.3} / {:.3} m/s^2)",
        m.ay,
        m.limiting_axle,
        m.capacity.0,
        m.capacity.1
    );
    let b = &r.toe_basis;
    outln!(
        out,
        "  toe the tyres ask for at {} {:.3} m/s^2 = {:.2} g, loads by {} (outer minus inner steer) against the linkage:",
        if b.given { "the given" } else { "the peak" },
        b.ay,
        b.ay / kingpin_steer::transfer::G,
        b.transfer_name
    );
    outln!(out, "    {:>6} {:>10} {:>10} {:>10}", "R m", "Ack. deg", "need deg", "link deg");
    for t in &r.toe {
        outln!(
            out,
            "    {:>6.2} {:>10.3} {:>10.3} {:>10.3}",
            t.need.radius,
            t.need.ackermann_angle * DEG,
            t.need.difference * DEG,
            t.linkage_difference * DEG
        );
    }
    outln!(
        out,
        "  best static toe-in change {:.3} deg per wheel; remaining RMS mismatch {:.3} deg",
        r.best_toe_change.0 * DEG,
        r.best_toe_change.1 * DEG
    );
    if let Some(s) = &r.shift {
        outln!(out, "  {}", shift_sentence(s));
    }
    out
}

pub(crate) fn shift_sentence(s: &kingpin_steer::analysis::ShiftResult) -> String {
    format!(
        "with the {} moved {:+.2} mm along X (forward positive) and a static toe-in change of {:.3} deg per wheel: RMS mismatch {:.3} deg (static toe alone: {:.3} deg); Ackermann A at full rack {:.1} %",
        match s.point {
            kingpin_steer::schema::ShiftPoint::SteeringArm => "outer tie-rod point (steering arm)",
            kingpin_steer::schema::ShiftPoint::Rack => "rack (inner tie-rod points)",
        },
        s.shift * 1e3,
        s.toe_change * DEG,
        s.rms * DEG,
        s.rms_without * DEG,
        100.0 * s.percent_a
    )
}

/// The torque chain as `kingpin steer --loads` prints it.
pub fn loads_text(l: &Loads) -> String {
    let mut out = String::new();
    use kingpin_steer::manoeuvre::Pace;
    outln!(out,
        "steering loads in steady left turns ({}{}; inner = left wheel; moments positive to the left; pinion torque positive: the driver holds against it):",
        match l.pace {
            Pace::Speed(u) => format!("at {:.1} km/h", u * 3.6),
            Pace::LateralAcceleration(ay) => format!("at {ay:.3} m/s^2"),
        },
        if l.manoeuvre == "steer" { ", a steer sweep" } else { ", over the radius range" }
    );
    outln!(
        out,
        "  {:>6} {:>7} {:>7} {:>7} {:>9} {:>9} {:>9} {:>9} {:>9} {:>8} {:>8} {:>8} {:>7}",
        "R m",
        "V km/h",
        "Ay",
        "SW deg",
        "Mkp in",
        "Mkp out",
        "tie in N",
        "tie out",
        "rack N",
        "pinion",
        "wheel",
        "return",
        "FoS"
    );
    for p in &l.turns {
        let (i, o) = p.wheels;
        outln!(
            out,
            "  {:>6.2} {:>7.1} {:>7.3} {:>7.1} {:>9.2} {:>9.2} {:>9.1} {:>9.1} {:>9.1} {:>8.3} {:>8.3} {:>8.3} {:>7}",
            p.radius,
            p.speed * 3.6,
            p.ay,
            p.steering_wheel * DEG,
            i.kingpin.total,
            o.kingpin.total,
            i.tie_rod,
            o.tie_rod,
            p.rack_force,
            p.pinion_torque,
            p.wheel_torque.0,
            p.wheel_torque.1,
            p.stress.map_or("-".to_string(), |s| format!("{:.1}", s.safety_von_mises))
        );
    }
    for (x, why) in &l.skipped {
        outln!(
            out,
            "  {x:>6.2} {} skipped: {why}",
            if l.manoeuvre == "steer" { "deg" } else { "m" }
        );
    }
    if let Some(p) = l.turns.first() {
        let (i, o) = p.wheels;
        outln!(out, "  kingpin moment by source at {:.2} m (inner / outer, N m):", p.radius);
        for (name, a, b) in [
            ("Fx (scrub radius)", i.kingpin.fx, o.kingpin.fx),
            ("Fy (trail)", i.kingpin.fy, o.kingpin.fy),
            ("Fz (inclination, castor)", i.kingpin.fz, o.kingpin.fz),
            ("Mx", i.kingpin.mx, o.kingpin.mx),
            ("My", i.kingpin.my, o.kingpin.my),
            ("Mz", i.kingpin.mz, o.kingpin.mz),
        ] {
            outln!(out, "    {name:<26} {a:>9.3} {b:>9.3}");
        }
        outln!(out,
            "    scalar forms (Swamy et al. 2020, Table 5): caster moment Fy r tan(castor) {:.3} / {:.3}, aligning moment about the axis {:.3} / {:.3}",
            i.scalar.0, o.scalar.0, i.scalar.1, o.scalar.1
        );
        if let (Some(a), Some(b)) = (i.textbook, o.textbook) {
            outln!(
                out,
                "    textbook scalar forms (Gillespie 1992, the EPS summary after Jazar 2013: static arms, small angles), inner / outer beside the vector form's total: Fx {:.3} / {:.3}, Fy {:.3} / {:.3}, Fz {:.3} / {:.3}, Mz {:.3} / {:.3}, total {:.3} / {:.3} (vector {:.3} / {:.3})",
                a.fx, b.fx, a.fy, b.fy, a.fz, b.fz, a.mz, b.mz, a.total, b.total, i.kingpin.total, o.kingpin.total
            );
        }
    }
    match &l.parking {
        Some(pts) => {
            if let Some(w) = pts.iter().max_by(|a, b| a.wheel_torque.0.abs().total_cmp(&b.wheel_torque.0.abs())) {
                outln!(
                    out,
                    "  parking (friction {}): at most {:.2} N m at the steering wheel ({:.0} deg), rack force {:.0} N, pinion {:.2} N m",
                    l.parking_friction,
                    w.wheel_torque.0,
                    w.steering_wheel * DEG,
                    w.rack_force,
                    w.pinion_torque
                );
            }
        }
        None => outln!(out, "  parking: not computed ({})", l.parking_error.as_deref().unwrap_or("")),
    }
    let full = l.parking.as_ref().and_then(|p| p.last());
    for (what, p) in [("at full lock", full), ("at the asked road-wheel angle", l.parking_at.as_ref())] {
        let Some(p) = p else { continue };
        outln!(
            out,
            "  parking {what} (steering wheel {:.1} deg): inner / outer wheel at {:.1} / {:.1} deg; exact beside Barton & Fieldhouse (2018) eqs. 2.15-2.17 [N m]:",
            p.steering_wheel * DEG,
            p.wheels.0.steer.abs() * DEG,
            p.wheels.1.steer.abs() * DEG
        );
        let (i, o) = (p.wheels.0.parking, p.wheels.1.parking);
        if let (Some(i), Some(o)) = (i, o) {
            outln!(
                out,
                "    {:<34} {:>9} {:>9} {:>9} {:>9}",
                "",
                "inner",
                "textbook",
                "outer",
                "textbook"
            );
            outln!(
                out,
                "    {:<34} {:>9.2} {:>9.2} {:>9.2} {:>9.2}",
                format!("scrub (textbook arm h {:.1} mm)", i.scrub_arm * 1e3),
                i.scrub,
                i.scrub_textbook,
                o.scrub,
                o.scrub_textbook
            );
            outln!(
                out,
                "    {:<34} {:>9.2} {:>9.2} {:>9.2} {:>9.2}",
                "jacking",
                i.jacking,
                i.jacking_textbook,
                o.jacking,
                o.jacking_textbook
            );
            outln!(
                out,
                "    {:<34} {:>9.2} {:>9.2} {:>9.2} {:>9.2}",
                "scrub + jacking",
                i.scrub + i.jacking,
                i.scrub_textbook + i.jacking_textbook,
                o.scrub + o.jacking,
                o.scrub_textbook + o.jacking_textbook
            );
        }
    }
    out
}

/// The lines for [`transfers`]' turns.
pub(super) fn transfers_text(turns: &[kingpin_steer::transfer::Turn], banked: Option<&kingpin_steer::transfer::Banked>) -> String {
    use kingpin_steer::transfer::G;
    let mut out = String::new();
    if !turns.is_empty() {
        outln!(
            out,
            "wheel loads (Milliken's form; positive ay a left turn) [N]: {:>8} {:>9} {:>9} {:>9} {:>9} {:>10} {:>10} {:>9}",
            "ay [g]",
            "FL",
            "FR",
            "RL",
            "RR",
            "dW front",
            "dW rear",
            "roll deg"
        );
        for t in turns {
            outln!(
                out,
                "  {:>62.3} {:>9.1} {:>9.1} {:>9.1} {:>9.1} {:>10.1} {:>10.1} {:>9.3}",
                t.ay / G,
                t.wheels[0],
                t.wheels[1],
                t.wheels[2],
                t.wheels[3],
                t.transfer.0,
                t.transfer.1,
                t.roll * DEG
            );
        }
        outln!(
            out,
            "  by mechanism [N] (front / rear): {:>8} {:>19} {:>19} {:>19} {:>22} {:>24}",
            "ay [g]",
            "elastic",
            "geometric",
            "unsprung",
            "elastic with overhang",
            "roll with overhang [deg]"
        );
        for t in turns {
            let (f, r) = &t.parts;
            outln!(
                out,
                "  {:>41.3} {:>9.1} / {:>7.1} {:>9.1} / {:>7.1} {:>9.1} / {:>7.1} {:>12.1} / {:>7.1} {:>24.3}",
                t.ay / G,
                f.elastic,
                r.elastic,
                f.geometric,
                r.geometric,
                f.unsprung,
                r.unsprung,
                f.elastic_overhung,
                r.elastic_overhung,
                t.roll_overhung * DEG
            );
        }
        outln!(
            out,
            "  (the transfers above use Milliken's elastic part, the roll moment of the undeflected body; Barton & Fieldhouse (2018) add the sprung weight's overhung moment as the body rolls)"
        );
    }
    if let Some(b) = banked {
        let t = &b.turn;
        outln!(
            out,
            "banked left turn: bank {:.1} deg, R {:.1} m, {:.1} km/h (neutral speed {:.1} km/h): ay in the road plane {:.3} g, normal {:.3} g, effective weight {:.0} N; wheels FL {:.0} FR {:.0} RL {:.0} RR {:.0} N, transfer {:.0} / {:.0} N",
            b.bank * DEG,
            b.radius,
            b.speed * 3.6,
            b.neutral_speed * 3.6,
            t.ay / G,
            t.an / G,
            b.effective_weight,
            t.wheels[0],
            t.wheels[1],
            t.wheels[2],
            t.wheels[3],
            t.transfer.0,
            t.transfer.1
        );
    }
    out
}

/// Where Swamy et al.'s (2020) printed chain slips, as the numbers show.
pub(super) const SWAMY_NOTES: [&str; 3] = [
    "the outer tie-rod reaction 1327.71 N is 73.436 / 0.05531: the total with M_S = 50.796 N m (their Table 5) instead of the 53.758 N m their Table 4 gives (22.64 + 50.796 = 73.436)",
    "the totals 76.390 and 5.755 N m are not the sums of their parts (76.398 and 5.720)",
    "the conclusion's 24.953 N m of column torque is not Table 7's 24.038 N m",
];
