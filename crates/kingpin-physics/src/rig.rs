//! The virtual test rig: seed 002's static and dynamic tests run on any tyre model.
//!
//! * Footprint: contact length, width and area against load and pressure (area = pi/4 x length
//!   x width, the elliptic footprint).
//! * Vertical stiffness: a quasi-static load ramp from 10 % to 150 % of the nominal load; the
//!   stiffness is the least-squares slope of load against deflection (seed 002's "spring rate").
//! * Cornering: Fy and Mz against slip angle 0-12 deg over loads, pressures and speeds; the
//!   cornering stiffness as seed 002 takes it, the slope between 0 and 2 deg.

use kingpin_tire::{ModelError, OperatingPoint, TireModel};
use serde::Serialize;

/// One footprint measurement.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Footprint {
    /// Load [N].
    pub load: f64,
    /// Pressure [Pa].
    pub pressure: f64,
    /// Contact length [m].
    pub length: f64,
    /// Contact width [m].
    pub width: f64,
    /// Contact area [m^2].
    pub area: f64,
}

fn op(fz: f64, alpha: f64, p: f64, v: f64) -> OperatingPoint {
    OperatingPoint {
        fz,
        kappa: 0.0,
        alpha,
        gamma: 0.0,
        phit: 0.0,
        vx: v,
        p,
    }
}

/// Footprints at every load and pressure.
pub fn footprint(m: &dyn TireModel, loads: &[f64], pressures: &[f64]) -> Result<Vec<Footprint>, ModelError> {
    let mut out = Vec::new();
    for &p in pressures {
        for &fz in loads {
            let o = m.evaluate(&op(fz, 0.0, p, 0.0))?;
            out.push(Footprint {
                load: fz,
                pressure: p,
                length: o.contact_length,
                width: o.contact_width,
                area: std::f64::consts::FRAC_PI_4 * o.contact_length * o.contact_width,
            });
        }
    }
    Ok(out)
}

/// Vertical stiffness [N/m] at each pressure from a load ramp (pressure, stiffness).
pub fn vertical_stiffness(m: &dyn TireModel, pressures: &[f64]) -> Result<Vec<(f64, f64)>, ModelError> {
    let f0 = m.nominal_load();
    pressures
        .iter()
        .map(|&p| {
            let pts: Vec<(f64, f64)> = (0..=28)
                .map(|i| {
                    let fz = f0 * (0.1 + 1.4 * i as f64 / 28.0);
                    m.evaluate(&op(fz, 0.0, p, 0.0)).map(|o| (o.rho, fz))
                })
                .collect::<Result<_, _>>()?;
            let n = pts.len() as f64;
            let (mx, my) = (pts.iter().map(|q| q.0).sum::<f64>() / n, pts.iter().map(|q| q.1).sum::<f64>() / n);
            let sxy: f64 = pts.iter().map(|q| (q.0 - mx) * (q.1 - my)).sum();
            let sxx: f64 = pts.iter().map(|q| (q.0 - mx).powi(2)).sum();
            Ok((p, sxy / sxx))
        })
        .collect()
}

/// A cornering sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Cornering {
    /// Load [N].
    pub load: f64,
    /// Pressure [Pa].
    pub pressure: f64,
    /// Speed [m/s].
    pub speed: f64,
    /// Slip angles [rad].
    pub alpha: Vec<f64>,
    /// Lateral force [N] (ISO-W: negative for positive slip).
    pub fy: Vec<f64>,
    /// Aligning moment [N m].
    pub mz: Vec<f64>,
    /// Cornering stiffness, the slope between 0 and 2 deg [N/rad].
    pub stiffness_0_2: f64,
}

/// Cornering sweeps 0-12 deg in 0.25 deg steps at every load, pressure and speed.
pub fn cornering(m: &dyn TireModel, loads: &[f64], pressures: &[f64], speeds: &[f64]) -> Result<Vec<Cornering>, ModelError> {
    let alpha: Vec<f64> = (0..=48).map(|i| (i as f64 * 0.25).to_radians()).collect();
    let mut out = Vec::new();
    for &v in speeds {
        for &p in pressures {
            for &fz in loads {
                let outs: Vec<_> = alpha.iter().map(|a| m.evaluate(&op(fz, *a, p, v))).collect::<Result<_, _>>()?;
                let fy: Vec<f64> = outs.iter().map(|o| o.fy).collect();
                let two = 2f64.to_radians();
                let f2 = m.evaluate(&op(fz, two, p, v))?.fy;
                let f0 = m.evaluate(&op(fz, 0.0, p, v))?.fy;
                out.push(Cornering {
                    load: fz,
                    pressure: p,
                    speed: v,
                    mz: outs.iter().map(|o| o.mz).collect(),
                    fy,
                    alpha: alpha.clone(),
                    stiffness_0_2: -(f2 - f0) / two,
                });
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::brush::BrushTyre;

    fn truck() -> BrushTyre {
        let text =
            std::fs::read_to_string(std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/truck/rhs_315_80r22_5.toml"))
                .expect("example");
        BrushTyre::from_toml(&text, "truck").expect("params")
    }

    #[test]
    fn rig_tests_on_the_truck_tyre() {
        let t = truck();
        let ps = [427.5e3, 848.1e3, 1272.2e3];
        // the ramp gives back the model's spring, linear in pressure
        let k = vertical_stiffness(&t, &ps).expect("stiffness");
        for (p, kz) in &k {
            assert!((kz - t.vertical_stiffness(*p)).abs() < 1e-6 * kz, "{p}: {kz}");
        }
        let fp = footprint(&t, &[11.3e3, 22.5e3, 45.0e3], &ps).expect("footprint");
        assert_eq!(fp.len(), 9);
        assert!(fp.iter().all(|f| f.area > 0.0 && f.length > 0.0));
        // cornering: the 0-2 deg secant is below the brush's tangent 2 c a^2 (the curve bends: by
        // 16 % at the lightest load, whose theta is largest)
        let c = cornering(&t, &[26.7e3, 40.0e3, 53.4e3], &[848.1e3], &[10.0 / 3.6, 100.0 / 3.6]).expect("cornering");
        assert_eq!(c.len(), 6);
        for s in &c {
            let o = t.evaluate(&op(s.load, 0.0, s.pressure, s.speed)).expect("e");
            assert!(
                s.stiffness_0_2 < -o.kya && s.stiffness_0_2 > 0.8 * -o.kya,
                "{} vs {}",
                s.stiffness_0_2,
                -o.kya
            );
            assert_eq!(s.alpha.len(), 49);
        }
        // peak force grows with load; seed 002: about 33 kN at 53.4 kN and 100 km/h, lower at speed
        let peak = |s: &Cornering| s.fy.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(peak(&c[2]) > peak(&c[1]) && peak(&c[1]) > peak(&c[0]));
        assert!(peak(&c[5]) < peak(&c[2]));
        assert!(peak(&c[5]) > 28e3 && peak(&c[5]) < 40e3, "{}", peak(&c[5]));
    }
}
