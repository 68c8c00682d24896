//! `kingpin gear`: a steering box replaced by a rack and pinion for the same travel at the
//! linkage (Barton & Fieldhouse 2018, section 2.7): the pinion's turns and the steering-wheel
//! torque for each module, and the pinion that keeps the box's torque.
//!
//! The work at the road wheels over the same travel is the same, so the steering-wheel torque
//! goes as T = T0 eta_box n_box / (eta_rack n_rack) ([`kingpin_steer::gear::converted_wheel_torque`]),
//! n_rack = travel / (pi PCD), PCD = module x teeth. The pinion with the box's torque turns
//! n_box eta_box / eta_rack times.

use crate::error::{bail, Result};
use kingpin_report::{Report, Section, Table};
use kingpin_steer::gear::{converted_wheel_torque, RackPinion};
use serde::Serialize;
use serde_json::{json, Value};

/// The box, the linkage's travel and the pinions to try.
// the unit brackets ([N m], [mm]) of the docs are clap help text, not links
#[allow(rustdoc::broken_intra_doc_links)]
#[derive(Clone, Debug, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
#[cfg_attr(feature = "clap", derive(clap::Args))]
pub struct BoxToRack {
    /// The box's steering-wheel torque [N m].
    #[cfg_attr(feature = "clap", arg(long))]
    pub wheel_torque_nm: f64,
    /// Steering-wheel turns of the box over the travel [-].
    #[cfg_attr(feature = "clap", arg(long))]
    pub box_turns: f64,
    /// The box's efficiency [-].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = BoxToRack::default().box_efficiency))]
    pub box_efficiency: f64,
    /// The rack's travel [mm] (or give the Pitman arm and its swing).
    #[cfg_attr(feature = "clap", arg(long, conflicts_with_all = ["pitman_arm_mm", "pitman_swing_deg"]))]
    pub travel_mm: Option<f64>,
    /// The Pitman arm's length [mm]: the travel is 2 arm sin(swing).
    #[cfg_attr(feature = "clap", arg(long, requires = "pitman_swing_deg"))]
    pub pitman_arm_mm: Option<f64>,
    /// The Pitman arm's swing either way from centre [deg].
    #[cfg_attr(feature = "clap", arg(long, requires = "pitman_arm_mm"))]
    pub pitman_swing_deg: Option<f64>,
    /// Pinion modules to try [mm], comma-separated.
    #[cfg_attr(feature = "clap", arg(long, value_delimiter = ',', default_values_t = BoxToRack::default().module_mm))]
    pub module_mm: Vec<f64>,
    /// Pinion teeth [-].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = BoxToRack::default().teeth))]
    pub teeth: u32,
    /// The rack and pinion's efficiency [-].
    #[cfg_attr(feature = "clap", arg(long, default_value_t = BoxToRack::default().rack_efficiency))]
    pub rack_efficiency: f64,
}

impl Default for BoxToRack {
    fn default() -> Self {
        BoxToRack {
            wheel_torque_nm: f64::NAN,
            box_turns: f64::NAN,
            box_efficiency: 0.8,
            travel_mm: None,
            pitman_arm_mm: None,
            pitman_swing_deg: None,
            module_mm: vec![3.0, 2.5],
            teeth: 7,
            rack_efficiency: 0.97,
        }
    }
}

/// One pinion.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Pinion {
    /// Module \[m\].
    pub module: f64,
    /// Pitch circle diameter \[m\].
    pub pcd: f64,
    /// Turns over the travel [-].
    pub turns: f64,
    /// Steering-wheel torque [N m].
    pub wheel_torque: f64,
    /// Against the box's [-] (0.13: 13 % more).
    pub change: f64,
}

/// The conversion.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Conversion {
    /// The rack's travel \[m\].
    pub travel: f64,
    /// Each module tried.
    pub pinions: Vec<Pinion>,
    /// The pinion that keeps the box's torque: its turns, PCD \[m\] and module \[m\] (teeth as given).
    pub same_torque: (f64, f64, f64),
}

impl BoxToRack {
    /// Check the inputs and convert.
    pub fn run(&self) -> Result<Conversion> {
        let positive = |name: &str, x: f64| -> Result<()> {
            if !(x.is_finite() && x > 0.0) {
                bail!("--{name} must be a positive number, got {x}");
            }
            Ok(())
        };
        positive("wheel-torque-nm", self.wheel_torque_nm)?;
        positive("box-turns", self.box_turns)?;
        for (name, e) in [("box-efficiency", self.box_efficiency), ("rack-efficiency", self.rack_efficiency)] {
            if !(e > 0.0 && e <= 1.0) {
                bail!("--{name} must be in (0, 1], got {e}");
            }
        }
        if self.teeth < 4 || self.teeth > 60 {
            bail!("--teeth must be 4 to 60, got {}", self.teeth);
        }
        let travel = match (self.travel_mm, self.pitman_arm_mm, self.pitman_swing_deg) {
            (Some(t), None, None) => {
                positive("travel-mm", t)?;
                t * 1e-3
            }
            (None, Some(a), Some(s)) => {
                positive("pitman-arm-mm", a)?;
                if !(s > 0.0 && s < 90.0) {
                    bail!("--pitman-swing-deg must be in (0, 90), got {s}");
                }
                2.0 * a * 1e-3 * s.to_radians().sin()
            }
            _ => bail!("give the rack's travel: --travel-mm, or --pitman-arm-mm with --pitman-swing-deg"),
        };
        if self.module_mm.is_empty() {
            bail!("--module-mm: give at least one module");
        }
        let pinions = self
            .module_mm
            .iter()
            .map(|m| {
                positive("module-mm", *m)?;
                let p = RackPinion::from_module(m * 1e-3, self.teeth, self.rack_efficiency);
                let turns = p.turns(travel);
                let t = converted_wheel_torque(
                    self.wheel_torque_nm,
                    self.box_efficiency,
                    self.box_turns,
                    self.rack_efficiency,
                    turns,
                );
                Ok(Pinion {
                    module: m * 1e-3,
                    pcd: 2.0 * p.pitch_radius,
                    turns,
                    wheel_torque: t,
                    change: t / self.wheel_torque_nm - 1.0,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let turns = self.box_turns * self.box_efficiency / self.rack_efficiency;
        let pcd = travel / (std::f64::consts::PI * turns);
        Ok(Conversion {
            travel,
            pinions,
            same_torque: (turns, pcd, pcd / f64::from(self.teeth)),
        })
    }
}

impl Conversion {
    /// `kingpin gear --json`.
    pub fn to_json(&self, a: &BoxToRack) -> Value {
        json!({"input": {
            "wheel_torque_nm": a.wheel_torque_nm, "box_turns": a.box_turns, "box_efficiency": a.box_efficiency,
            "teeth": a.teeth, "rack_efficiency": a.rack_efficiency}, "conversion": self})
    }

    fn rows(&self) -> Vec<Vec<String>> {
        self.pinions
            .iter()
            .map(|p| {
                vec![
                    format!("{:.2}", p.module * 1e3),
                    format!("{:.2}", p.pcd * 1e3),
                    format!("{:.3}", p.turns),
                    format!("{:.2}", p.wheel_torque),
                    format!("{:+.1}", 100.0 * p.change),
                ]
            })
            .collect()
    }

    /// The text `kingpin gear` prints.
    pub fn text(&self, a: &BoxToRack) -> String {
        let mut out = String::new();
        outln!(
            out,
            "box {} N m at the wheel, {} turns, efficiency {}; rack travel {:.1} mm, {} teeth, efficiency {} (Barton & Fieldhouse 2018, section 2.7):",
            a.wheel_torque_nm,
            a.box_turns,
            a.box_efficiency,
            self.travel * 1e3,
            a.teeth,
            a.rack_efficiency
        );
        outln!(
            out,
            "  {:>10} {:>9} {:>8} {:>11} {:>8}",
            "module mm",
            "PCD mm",
            "turns",
            "wheel N m",
            "change %"
        );
        for r in self.rows() {
            outln!(out, "  {:>10} {:>9} {:>8} {:>11} {:>8}", r[0], r[1], r[2], r[3], r[4]);
        }
        let (n, pcd, m) = self.same_torque;
        outln!(
            out,
            "  the box's torque with {n:.3} turns: PCD {:.2} mm, module {:.3} mm (round to a standard module and check the turns)",
            pcd * 1e3,
            m * 1e3
        );
        out
    }

    /// The HTML report: the table.
    pub fn report(&self, a: &BoxToRack) -> Report {
        Report {
            title: "Steering box to rack and pinion".into(),
            subtitle: "The same work over the same travel (Barton & Fieldhouse 2018, section 2.7)".into(),
            inputs: vec![
                (
                    "box".into(),
                    format!("{} N m, {} turns, efficiency {}", a.wheel_torque_nm, a.box_turns, a.box_efficiency),
                ),
                (
                    "rack".into(),
                    format!(
                        "travel {:.1} mm, {} teeth, efficiency {}",
                        self.travel * 1e3,
                        a.teeth,
                        a.rack_efficiency
                    ),
                ),
            ],
            sections: vec![Section {
                title: "Pinions".into(),
                text: vec![self.text(a)],
                tables: vec![Table {
                    caption: "Each module".into(),
                    header: ["module mm", "PCD mm", "turns", "wheel N m", "change %"]
                        .iter()
                        .map(|s| s.to_string())
                        .collect(),
                    rows: self.rows(),
                }],
                charts: Vec::new(),
            }],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The book's case: 50 N m through a 3.5-turn box (efficiency 0.8), a 140 mm Pitman arm
    /// swinging 37 deg either way (168.5 mm), a 0.97 rack with 7 teeth: module 3 gives 2.55 turns
    /// and 56.5 N m (the book 56.59 with its rounded 2.55 turns), module 2.5 3.06 turns and
    /// 47.1 N m (the book 47.16 with its truncated 168.5 mm); the box's torque wants 2.887 turns,
    /// PCD 18.58 mm, module 2.65 (the book 2.89 turns and 18.55 mm: it divides by the rounded
    /// turns).
    #[test]
    fn barton_and_fieldhouse_section_2_7() {
        let a = BoxToRack {
            wheel_torque_nm: 50.0,
            box_turns: 3.5,
            pitman_arm_mm: Some(140.0),
            pitman_swing_deg: Some(37.0),
            ..BoxToRack::default()
        };
        let c = a.run().expect("runs");
        assert!((c.travel * 1e3 - 168.5).abs() < 0.05);
        let (m3, m25) = (c.pinions[0], c.pinions[1]);
        assert!((m3.turns - 2.55).abs() < 0.005 && (m3.wheel_torque - 56.5).abs() < 0.05, "{m3:?}");
        assert!((m25.turns - 3.06).abs() < 0.01 && (m25.wheel_torque - 47.1).abs() < 0.1, "{m25:?}");
        assert!(
            (c.same_torque.0 - 2.887).abs() < 0.0005 && (c.same_torque.1 * 1e3 - 18.58).abs() < 0.005,
            "{:?}",
            c.same_torque
        );
        // with the book's rounded 2.89 turns, its 18.55 mm
        assert!((c.travel / (std::f64::consts::PI * 2.89) * 1e3 - 18.56).abs() < 0.01);
        assert!((c.same_torque.2 * 1e3 - 2.65).abs() < 0.005);
        let t = c.text(&a);
        assert!(t.contains("56.51") && t.contains("47.09") && t.contains("+13.0"), "{t}");
        for (bad, msg) in [
            (
                BoxToRack {
                    box_turns: -1.0,
                    ..a.clone()
                },
                "--box-turns",
            ),
            (
                BoxToRack {
                    pitman_arm_mm: None,
                    ..a.clone()
                },
                "give the rack's travel",
            ),
            (
                BoxToRack {
                    rack_efficiency: 1.5,
                    ..a.clone()
                },
                "--rack-efficiency",
            ),
            (BoxToRack { teeth: 1, ..a.clone() }, "--teeth"),
        ] {
            let e = bad.run().expect_err(msg).to_string();
            assert!(e.contains(msg), "{e}");
        }
    }
}
