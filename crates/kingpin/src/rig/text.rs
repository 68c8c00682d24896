//! What `kingpin rig` prints: the summary and the JSON.

use super::run::*;
use kingpin_tire::TireModel;
use serde_json::{json, Value};

impl RigRun {
    /// The results as `kingpin rig --json` prints them.
    pub fn to_json(&self) -> Value {
        match &self.result {
            RigResult::Footprint(fp) => json!({"footprint": fp}),
            RigResult::Stiffness(k) => {
                json!({"stiffness": k.iter().map(|(p, k)| json!({"pressure_pa": p, "stiffness_n_per_m": k})).collect::<Vec<_>>()})
            }
            RigResult::Cornering(c) => json!({"cornering": c}),
            RigResult::Modal { drum, modes: m, .. } => json!({"drum": drum, "modal": m}),
            RigResult::Protocol { run, protocol: p, output } => json!({
                "output": output.as_ref().map(|o| o.display().to_string()),
                "samples": run.len(),
                "duration_s": run.duration(),
                "loads_n": p.loads_n,
                "pressures_pa": p.pressures_pa,
                "inclinations_rad": p.inclinations_rad,
                "speed_mps": p.speed_mps,
            }),
        }
    }

    /// The table `kingpin rig` prints (nothing for the protocol run).
    pub fn text(&self) -> String {
        let t = &self.tyre;
        let mut out = String::new();
        match &self.result {
            RigResult::Footprint(fp) => {
                outln!(out, "{}: footprint", t.name());
                outln!(
                    out,
                    "  {:>8} {:>8} {:>10} {:>10} {:>12}",
                    "Fz kN",
                    "P kPa",
                    "length mm",
                    "width mm",
                    "area cm^2"
                );
                for f in fp {
                    outln!(
                        out,
                        "  {:>8.1} {:>8.1} {:>10.1} {:>10.1} {:>12.1}",
                        f.load / 1e3,
                        f.pressure / 1e3,
                        f.length * 1e3,
                        f.width * 1e3,
                        f.area * 1e4
                    );
                }
            }
            RigResult::Stiffness(k) => {
                outln!(out, "{}: vertical stiffness (load ramp 10-150 % of nominal)", t.name());
                for (p, kz) in k {
                    outln!(out, "  {:>8.1} kPa  {:>10.1} kN/m", p / 1e3, kz / 1e3);
                }
            }
            RigResult::Cornering(c) => {
                outln!(out, "{}: cornering 0-12 deg", t.name());
                outln!(
                    out,
                    "  {:>8} {:>8} {:>8} {:>14} {:>12} {:>12} {:>10}",
                    "Fz kN",
                    "P kPa",
                    "V km/h",
                    "C(0-2) kN/deg",
                    "Fy max kN",
                    "Mz max N m",
                    "at deg"
                );
                for s in c {
                    let fy = s.fy.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                    let (i, mz) =
                        s.mz.iter()
                            .enumerate()
                            .fold((0, f64::MIN), |b, (i, v)| if *v > b.1 { (i, *v) } else { b });
                    outln!(
                        out,
                        "  {:>8.1} {:>8.1} {:>8.0} {:>14.2} {:>12.2} {:>12.0} {:>10.2}",
                        s.load / 1e3,
                        s.pressure / 1e3,
                        s.speed * 3.6,
                        s.stiffness_0_2 / DEG / 1e3,
                        fy / 1e3,
                        mz,
                        s.alpha[i] * DEG
                    );
                }
            }
            RigResult::Modal { drum, load, modes: m } => {
                let load = *load;
                outln!(
                    out,
                    "{}: drum-cleat run (drum {} m at {} rad/s, half-cylinder cleat of {} mm radius, hub locked vertically after {} s), load {:.1} kN",
                    t.name(),
                    2.0 * drum.radius,
                    drum.speed,
                    drum.cleat_radius * 1e3,
                    drum.hub_locked_after,
                    load / 1e3
                );
                outln!(
                    out,
                    "  {:>8} {:>12} {:>12} {:>14} {:>14}",
                    "P kPa",
                    "vertical Hz",
                    "fore-aft Hz",
                    "ring vert. Hz",
                    "ring f-a Hz"
                );
                for r in m {
                    outln!(
                        out,
                        "  {:>8.1} {:>12.1} {:>12.1} {:>14.2} {:>14.2}",
                        r.pressure / 1e3,
                        r.vertical_hz,
                        r.longitudinal_hz,
                        r.analytic_hz.0,
                        r.analytic_hz.1
                    );
                }
            }
            RigResult::Protocol { .. } => {}
        }
        out
    }
}
