//! Ackermann geometry and the toe the tyres ask for.
//!
//! * Ideal (Ackermann) steer angles for a turn radius R to the rear-axle mid-point:
//!   delta_i = atan(L / (R - T/2)), delta_o = atan(L / (R + T/2)), so that
//!   cot(delta_o) - cot(delta_i) = T / L (reference case S2).
//! * Percent Ackermann by three definitions that disagree (reference case S3); every result is
//!   named by its definition.
//! * Seed 001, equations (6)-(10): geometric slip angles alpha_G = l / (R +- t/2) + beta, the
//!   required toe, and the Ackermann angle l / R. Deviation: the seed writes
//!   delta = alpha_G - alpha_I with its slip angles signed (in its convention the ideal slip
//!   angle is of the opposite sign to the geometric one); here every angle is a magnitude, so the
//!   steer a wheel needs is delta = alpha_G + alpha_I: the kinematic (Ackermann) part plus the
//!   slip angle its tyre wants. With this, a heavily loaded outer tyre that wants more slip asks
//!   for anti-Ackermann, as the seed concludes.
//!
//! Angles in radians, lengths in metres; steer angles are magnitudes (inner and outer wheel).

use serde::Serialize;

/// The ideal inner and outer steer angles (inner, outer) for wheelbase `l`, track `t` and turn
/// radius `r` to the rear-axle mid-point.
pub fn ideal_angles(l: f64, t: f64, r: f64) -> (f64, f64) {
    ((l / (r - t / 2.0)).atan(), (l / (r + t / 2.0)).atan())
}

/// The ideal inner angle for a given outer angle: cot(delta_i) = cot(delta_o) - T/L.
pub fn ideal_inner(l: f64, t: f64, outer: f64) -> f64 {
    (1.0 / (1.0 / outer.tan() - t / l)).atan()
}

/// A definition of percent Ackermann.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum AckermannDefinition {
    /// (delta_i - delta_o) / (delta_i,ideal(delta_o) - delta_o): the toe difference against the
    /// ideal one at the same outer angle.
    A,
    /// Altair "method 1": turn radius R_t = L / tan((delta_i + delta_o)/2), then
    /// 100 (L / tan(delta_o) - R_t) / (T/2).
    B,
    /// (delta_i - delta_o) against the ideal difference at the same turn radius R_t as in B.
    C,
}

impl AckermannDefinition {
    /// All three.
    pub const ALL: [AckermannDefinition; 3] = [AckermannDefinition::A, AckermannDefinition::B, AckermannDefinition::C];

    /// A one-line statement of the definition, for reports.
    pub fn describe(self) -> &'static str {
        match self {
            AckermannDefinition::A => "A: (di - do) / (di_ideal(do) - do)",
            AckermannDefinition::B => "B (Altair method 1): Rt = L / tan((di + do)/2); (L / tan(do) - Rt) / (T/2)",
            AckermannDefinition::C => "C: (di - do) / ideal difference at Rt = L / tan((di + do)/2)",
        }
    }
}

/// Percent Ackermann (a fraction: 1 = 100 %) of inner and outer steer angles by a definition.
pub fn percent(def: AckermannDefinition, l: f64, t: f64, inner: f64, outer: f64) -> f64 {
    match def {
        AckermannDefinition::A => (inner - outer) / (ideal_inner(l, t, outer) - outer),
        AckermannDefinition::B => {
            let rt = l / (0.5 * (inner + outer)).tan();
            (l / outer.tan() - rt) / (t / 2.0)
        }
        AckermannDefinition::C => {
            let rt = l / (0.5 * (inner + outer)).tan();
            let (i, o) = ideal_angles(l, t, rt);
            (inner - outer) / (i - o)
        }
    }
}

/// Seed 001's toe requirement at one turn radius (equations (6)-(10)).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ToeNeed {
    /// Turn radius \[m\].
    pub radius: f64,
    /// Ackermann angle l / R \[rad\] (equation (10)).
    pub ackermann_angle: f64,
    /// Geometric slip angle of the outer (right, in a left turn) wheel, l/(R + t/2) + beta \[rad\].
    pub geometric_outer: f64,
    /// Geometric slip angle of the inner wheel, l/(R - t/2) + beta \[rad\].
    pub geometric_inner: f64,
    /// Required steer of the outer wheel, alpha_G + alpha_ideal \[rad\] (equation (8), magnitudes).
    pub toe_outer: f64,
    /// Required steer of the inner wheel \[rad\] (equation (9), magnitudes).
    pub toe_inner: f64,
    /// Toe difference, outer minus inner \[rad\]: positive asks for anti-Ackermann.
    pub difference: f64,
}

/// Seed 001 equations (6)-(10) with the tyres' ideal slip angles (slip angle of peak lateral
/// force at each wheel's load) and the body slip angle beta.
pub fn toe_need(l: f64, t: f64, r: f64, beta: f64, ideal_outer: f64, ideal_inner: f64) -> ToeNeed {
    let go = l / (r + t / 2.0) + beta;
    let gi = l / (r - t / 2.0) + beta;
    let (to, ti) = (go + ideal_outer, gi + ideal_inner);
    ToeNeed {
        radius: r,
        ackermann_angle: l / r,
        geometric_outer: go,
        geometric_inner: gi,
        toe_outer: to,
        toe_inner: ti,
        difference: to - ti,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference case S2 (closed form), to the digits given.
    #[test]
    fn ideal_angles_of_s2() {
        for (l, t, r, i, o) in [
            (2.6, 1.6, 6.2, 25.710, 20.376),
            (1.53, 1.22, 4.5, 21.471, 16.668),
            (1.53, 1.22, 8.0, 11.697, 10.076),
        ] {
            let (di, d_o) = ideal_angles(l, t, r);
            assert_eq!(
                ((di.to_degrees() * 1e3).round() / 1e3, (d_o.to_degrees() * 1e3).round() / 1e3),
                (i, o)
            );
            // cot(do) - cot(di) = T / L
            assert!((1.0 / d_o.tan() - 1.0 / di.tan() - t / l).abs() < 1e-12);
            assert!((ideal_inner(l, t, d_o) - di).abs() < 1e-12);
        }
    }

    /// Reference case S3: the three definitions on the same angles.
    #[test]
    fn percent_ackermann_of_s3_by_each_definition() {
        let (l, t) = (1.53, 1.2);
        for (o, i, a, b, c) in [(20.0f64, 23.0f64, 42.9, 53.3, 48.9), (10.0, 11.0, 63.9, 70.3, 66.7)] {
            let (i, o) = (i.to_radians(), o.to_radians());
            let p = |d| (percent(d, l, t, i, o) * 1000.0).round() / 10.0;
            assert_eq!(
                (p(AckermannDefinition::A), p(AckermannDefinition::B), p(AckermannDefinition::C)),
                (a, b, c)
            );
        }
        // an ideal linkage is 100 % by definition A (C takes its radius from the mean angle, so
        // only about 100 %)
        let (i, o) = ideal_angles(l, t, 6.0);
        assert!((percent(AckermannDefinition::A, l, t, i, o) - 1.0).abs() < 1e-12);
        assert!((percent(AckermannDefinition::C, l, t, i, o) - 1.0).abs() < 0.02);
        // parallel steer is 0 % by A and C
        assert_eq!(percent(AckermannDefinition::A, l, t, o, o), 0.0);
    }

    /// Seed 001 (6)-(10): with equal ideal slip angles the tyres ask for Ackermann toe.
    #[test]
    fn toe_need_follows_the_seed_equations() {
        let (l, t) = (1.53, 1.22);
        let n = toe_need(l, t, 10.0, 0.0, 0.1, 0.1);
        assert!((n.ackermann_angle - 0.153).abs() < 1e-15);
        assert!((n.geometric_inner - l / 9.39).abs() < 1e-15 && (n.geometric_outer - l / 10.61).abs() < 1e-15);
        assert!(n.difference < 0.0, "equal slip angles: the inner wheel steers more");
        // a heavily loaded outer tyre that wants more slip turns the need towards anti-Ackermann
        let m = toe_need(l, t, 10.0, 0.0, 0.16, 0.08);
        assert!(m.difference > n.difference);
        assert!((m.toe_outer - (l / 10.61 + 0.16)).abs() < 1e-15);
        // with no slip wanted, the need is the Ackermann steer itself
        let z = toe_need(l, t, 10.0, 0.0, 0.0, 0.0);
        let (i, o) = ideal_angles(l, t, 10.0);
        assert!(
            (z.toe_inner - i).abs() < 2e-3 && (z.toe_outer - o).abs() < 2e-3,
            "small-angle form of the ideal angles"
        );
    }
}
