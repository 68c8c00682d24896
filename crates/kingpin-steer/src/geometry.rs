//! Points and axes: hardpoints in ISO 8855 vehicle axes (X forward, Y left, Z up, metres) inside;
//! Lotus-style (X rearward, Y right, Z up) and SAE (X forward, Y right, Z down) accepted at the
//! boundary. The static kingpin geometry of a corner from its hardpoints.
//!
//! ## Definitions (ISO axes, a corner at lateral position y_c; "inboard" is towards y = 0)
//! * Kingpin (steering) axis: from the lower to the upper ball joint, unit vector k.
//! * Castor angle: the axis' inclination in side view, positive with its top rearward:
//!   atan(-k_x / k_z).
//! * Kingpin inclination: in front view, positive with its top inboard.
//! * G: where the axis meets the ground; P: the contact point (the wheel centre's foot on the
//!   ground for an upright wheel).
//! * Castor trail at the ground: x_G - x_P (positive: the axis meets the ground ahead of the
//!   contact point). Castor offset at the hub: x_wc - x_axis(z_wc) (positive: the axis passes
//!   behind the hub). Mechanical trail normal to the axis: castor trail at the ground x cos(castor).
//! * Kingpin offset at the ground (scrub radius): lateral distance from G to P, positive with P
//!   outboard; at the wheel centre: from the axis (at hub height) to the wheel centre.
//!
//! These are the quantities and signs of the Lotus Suspension Analysis report (reference case S1
//! of `shared/reference/cases/steering.md`), which the tests reproduce.

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

/// A point or vector in metres.
pub type Vec3 = Vector3<f64>;

/// The axis system hardpoints are given in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Axes {
    /// ISO 8855: X forward, Y left, Z up.
    #[default]
    Iso,
    /// Lotus / many kinematics tools: X rearward, Y right, Z up.
    Lotus,
    /// SAE J670: X forward, Y right, Z down.
    Sae,
}

impl Axes {
    /// A point given in these axes, in ISO axes.
    pub fn to_iso(self, p: Vec3) -> Vec3 {
        match self {
            Axes::Iso => p,
            Axes::Lotus => Vec3::new(-p.x, -p.y, p.z),
            Axes::Sae => Vec3::new(p.x, -p.y, -p.z),
        }
    }

    /// An ISO point in these axes (the inverse of [`Axes::to_iso`]; each is its own inverse).
    pub fn from_iso(self, p: Vec3) -> Vec3 {
        self.to_iso(p)
    }
}

/// The static kingpin geometry of a corner.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct KingpinGeometry {
    /// Castor angle \[rad\].
    pub castor: f64,
    /// Kingpin inclination \[rad\].
    pub kingpin_inclination: f64,
    /// Castor trail at the ground \[m\].
    pub castor_trail_ground: f64,
    /// Castor offset at the hub \[m\].
    pub castor_offset_hub: f64,
    /// Mechanical trail normal to the axis \[m\].
    pub mechanical_trail: f64,
    /// Kingpin offset at the ground, the scrub radius \[m\].
    pub scrub_radius: f64,
    /// Kingpin offset at the wheel centre \[m\].
    pub kingpin_offset_hub: f64,
    /// Unit steering axis (lower to upper ball joint), ISO.
    pub axis: [f64; 3],
    /// Where the axis meets the ground, ISO \[m\].
    pub ground_point: [f64; 3],
}

/// The point of the line through `a` with direction `d` at height `z` (None if the line is
/// horizontal).
pub fn at_height(a: Vec3, d: Vec3, z: f64) -> Option<Vec3> {
    (d.z.abs() > 1e-12).then(|| a + d * ((z - a.z) / d.z))
}

impl KingpinGeometry {
    /// From the ball joints, the wheel centre and the contact point (all ISO). The side of the
    /// car is the sign of the wheel centre's y.
    pub fn new(lower_ball: Vec3, upper_ball: Vec3, wheel_centre: Vec3, contact: Vec3) -> Option<Self> {
        let k = (upper_ball - lower_ball).try_normalize(1e-12)?;
        if k.z <= 0.0 {
            return None;
        }
        let inboard = -wheel_centre.y.signum();
        let castor = (-k.x).atan2(k.z);
        let kingpin_inclination = (k.y * inboard).atan2(k.z);
        let g = at_height(lower_ball, k, contact.z)?;
        let h = at_height(lower_ball, k, wheel_centre.z)?;
        let castor_trail_ground = g.x - contact.x;
        Some(KingpinGeometry {
            castor,
            kingpin_inclination,
            castor_trail_ground,
            castor_offset_hub: wheel_centre.x - h.x,
            mechanical_trail: castor_trail_ground * castor.cos(),
            scrub_radius: (contact.y - g.y) * -inboard,
            kingpin_offset_hub: (wheel_centre.y - h.y) * -inboard,
            axis: [k.x, k.y, k.z],
            ground_point: [g.x, g.y, g.z],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference case S1: the Lotus report "4x4V23.shk", right-hand corner, Lotus axes in mm.
    #[test]
    fn lotus_report_s1_is_reproduced() {
        let mm = |x: f64, y: f64, z: f64| Axes::Lotus.to_iso(Vec3::new(x, y, z) * 1e-3);
        let lbj = mm(-12.46, 562.18, -60.00);
        let ubj = mm(28.28, 538.13, 80.00);
        let wc = mm(0.0, 650.0, 0.0);
        let contact = Vec3::new(wc.x, wc.y, wc.z - 0.2794);
        let g = KingpinGeometry::new(lbj, ubj, wc, contact).expect("geometry");
        let r2 = |v: f64| (v * 100.0).round() / 100.0;
        assert_eq!(r2(g.castor.to_degrees()), 16.22);
        assert_eq!(r2(g.kingpin_inclination.to_degrees()), 9.75);
        assert_eq!(r2(g.castor_offset_hub * 1e3), 5.00);
        assert_eq!(r2(g.castor_trail_ground * 1e3), 76.31);
        assert_eq!(r2(g.kingpin_offset_hub * 1e3), 98.13);
        assert_eq!(r2(g.scrub_radius * 1e3), 50.13);
        assert_eq!(r2(g.mechanical_trail * 1e3), 73.27);
    }

    /// The left corner is the mirror of the right: the same angles and offsets.
    #[test]
    fn mirrored_corners_give_the_same_geometry() {
        let mm = |x: f64, y: f64, z: f64| Axes::Lotus.to_iso(Vec3::new(x, y, z) * 1e-3);
        let mirror = |p: Vec3| Vec3::new(p.x, -p.y, p.z);
        let (lbj, ubj, wc) = (mm(-12.46, 562.18, -60.0), mm(28.28, 538.13, 80.0), mm(0.0, 650.0, 0.0));
        let c = Vec3::new(wc.x, wc.y, wc.z - 0.2794);
        let r = KingpinGeometry::new(lbj, ubj, wc, c).expect("right");
        let l = KingpinGeometry::new(mirror(lbj), mirror(ubj), mirror(wc), mirror(c)).expect("left");
        for (a, b) in [
            (r.castor, l.castor),
            (r.kingpin_inclination, l.kingpin_inclination),
            (r.scrub_radius, l.scrub_radius),
            (r.kingpin_offset_hub, l.kingpin_offset_hub),
            (r.castor_trail_ground, l.castor_trail_ground),
        ] {
            assert!((a - b).abs() < 1e-15, "{a} vs {b}");
        }
        assert!(r.castor > 0.0 && r.kingpin_inclination > 0.0 && r.scrub_radius > 0.0);
        // conversions are involutions
        let p = Vec3::new(0.1, -0.2, 0.3);
        for ax in [Axes::Iso, Axes::Lotus, Axes::Sae] {
            assert_eq!(ax.from_iso(ax.to_iso(p)), p);
        }
    }
}
