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
    /// Load \[N\].
    pub load: f64,
    /// Pressure \[Pa\].
    pub pressure: f64,
    /// Contact length \[m\].
    pub length: f64,
    /// Contact width \[m\].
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
    /// Load \[N\].
    pub load: f64,
    /// Pressure \[Pa\].
    pub pressure: f64,
    /// Speed [m/s].
    pub speed: f64,
    /// Slip angles \[rad\].
    pub alpha: Vec<f64>,
    /// Lateral force \[N\] (ISO-W: negative for positive slip).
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

/// The drum-cleat run of the modal test, as the truck-tyre study sets it up: a 2.5 m drum
/// turning at 11.1 rad/s with a half-cylinder cleat of 15 mm radius, the tyre at 26.7 kN, its
/// hub locked vertically after 0.1 s (the study locks it to avoid bouncing before the cleat
/// arrives; the cleat reaches the contact at the lock).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Drum {
    /// Drum radius \[m\].
    pub radius: f64,
    /// Drum speed [rad/s].
    pub speed: f64,
    /// Radius of the half-cylinder cleat \[m\] (its height; it is twice as long on the drum).
    pub cleat_radius: f64,
    /// Tyre load \[N\].
    pub load: f64,
    /// Time at which the hub is locked vertically and the cleat reaches the contact \[s\].
    pub hub_locked_after: f64,
}

impl Drum {
    /// The study's load for the modal test \[N\].
    pub const STUDY_LOAD: f64 = 26.7e3;

    /// The truck-tyre study's drum and cleat at `load` \[N\] (the study's: [`Drum::STUDY_LOAD`]).
    pub fn truck_study(load: f64) -> Drum {
        Drum {
            radius: 1.25,
            speed: 11.1,
            cleat_radius: 0.015,
            load,
            hub_locked_after: 0.1,
        }
    }

    /// The cleat's height above the drum surface at `u` \[m\] from its centre line (a half
    /// circle of the cleat radius; zero beyond).
    pub fn cleat_height(&self, u: f64) -> f64 {
        let r = self.cleat_radius;
        if u.abs() >= r {
            0.0
        } else {
            (r * r - u * u).sqrt()
        }
    }

    /// The cleat's cross-section area between `u0` and `u1` from its centre line [m^2]: the
    /// integral of [`Drum::cleat_height`].
    pub fn cleat_area(&self, u0: f64, u1: f64) -> f64 {
        let r = self.cleat_radius;
        let prim = |u: f64| {
            let u = u.clamp(-r, r);
            0.5 * (u * (r * r - u * u).max(0.0).sqrt() + r * r * (u / r).asin())
        };
        if u1 <= u0 {
            0.0
        } else {
            prim(u1) - prim(u0)
        }
    }
}

/// The first vertical and longitudinal modes at one pressure.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Modal {
    /// Pressure \[Pa\].
    pub pressure: f64,
    /// First vertical mode from the spectrum of the hub's vertical force \[Hz\].
    pub vertical_hz: f64,
    /// First longitudinal (fore-aft) mode from the hub's longitudinal force \[Hz\].
    pub longitudinal_hz: f64,
    /// The rigid ring's damped natural frequencies, vertical and longitudinal \[Hz\].
    pub analytic_hz: (f64, f64),
    /// Spectrum frequencies \[Hz\] and magnitudes of the hub forces (vertical, longitudinal)
    /// [N s] after the cleat has left the contact.
    pub spectrum: (Vec<f64>, Vec<f64>, Vec<f64>),
}

/// The modal test on the rigid-ring model (Zegelaar and Pacejka's rigid ring, reduced to the
/// belt's vertical and fore-aft translations with the hub held; Pacejka 2012 ch. 9): the belt
/// (mass m) on the sidewall springs (radial k_sv, from the tyre's vertical stiffness k_z and
/// the residual contact stiffness k_cz in series, 1/k_z = 1/k_sv + 1/k_cz; longitudinal
/// k_sx = k_sx0 + k_sxp p), the contact as residual springs to the drum surface (k_cz, k_cx),
/// damping ratio zeta per mode. The cleat enters through the enveloped road: the effective
/// height h_e(t) is the half cylinder's cross-section inside the contact over the contact
/// length, and the
/// effective fore-aft input is -R dh_e/dx (the belt pushed back by the inclined effective
/// plane). The equations m z'' = -k_sv z - c_z z' - k_cz (z - h_e) (and the same in x) are
/// integrated with RK4 at 20 kHz for 1 s after the hub is locked; the hub forces k_s q + c q' after the cleat leaves the
/// contact are transformed (a DFT at 0.1 Hz steps, 5-300 Hz) and the peak is the mode.
pub fn modal(t: &crate::brush::BrushTire, pressures: &[f64], drum: &Drum) -> Result<Vec<Modal>, ModelError> {
    let ring =
        t.p.ring
            .ok_or_else(|| ModelError::Other(format!("{}: the modal test needs the [ring] parameters", t.p.name)))?;
    let m = ring.belt_mass_kg;
    let v = drum.radius * drum.speed;
    let mut out = Vec::new();
    for &p in pressures {
        let st = t.state(&op(drum.load, 0.0, p, v));
        let kz = st.vertical_stiffness;
        let kcz = ring.contact_vertical_stiffness_n_per_m;
        if kcz <= kz {
            return Err(ModelError::Other(format!(
                "{}: [ring] contact_vertical_stiffness_n_per_m ({kcz}) must exceed the tyre's vertical stiffness ({kz:.0} N/m at {:.0} kPa)",
                t.p.name,
                p / 1e3
            )));
        }
        let ksv = kz * kcz / (kcz - kz);
        let ksx = ring.sidewall_longitudinal_structure_n_per_m + ring.sidewall_longitudinal_per_pa * p;
        let kcx = ring.contact_longitudinal_stiffness_n_per_m;
        let two_a = 2.0 * st.half_length;
        let rt = t.p.unloaded_radius_m;
        // the enveloped cleat: the half cylinder's cross-section inside the contact [-a, a] over
        // the contact length (the contact averages the road), the cleat's front reaching the
        // leading edge at the lock and moving back at the surface speed; before the lock the
        // tyre stands loaded on the smooth drum (nothing moves)
        let (a, rc, t0) = (0.5 * two_a, drum.cleat_radius, drum.hub_locked_after);
        let height = |time: f64| {
            let centre = a + rc - v * (time - t0); // the cleat's centre line position
            let (lo, hi) = ((-a - centre).max(-rc), (a - centre).min(rc));
            drum.cleat_area(lo, hi) / two_a
        };
        let dh = |time: f64| {
            let e = 1e-6;
            (height(time + e) - height(time - e)) / (2.0 * e * v)
        };
        let inputs = [(ksv, kcz), (ksx, kcx)];
        let dt = 5e-5;
        let n = ((t0 + 1.0) / dt) as usize;
        let leave = t0 + (two_a + 2.0 * rc) / v;
        let mut forces: Vec<Vec<f64>> = Vec::new();
        let mut analytic = [0.0; 2];
        for (dir, (ks, kc)) in inputs.iter().enumerate() {
            let k = ks + kc;
            let wn = (k / m).sqrt();
            let c = 2.0 * ring.damping_ratio * (k * m).sqrt();
            analytic[dir] = wn * (1.0 - ring.damping_ratio * ring.damping_ratio).sqrt() / (2.0 * std::f64::consts::PI);
            let u = |time: f64| if dir == 0 { height(time) } else { -rt * dh(time) };
            let acc = |time: f64, q: f64, qd: f64| (-ks * q - c * qd - kc * (q - u(time))) / m;
            let (mut q, mut qd) = (0.0, 0.0);
            let mut f = Vec::new();
            for i in 0..n {
                let time = i as f64 * dt;
                if time >= leave {
                    f.push(ks * q + c * qd);
                }
                // RK4
                let (k1q, k1v) = (qd, acc(time, q, qd));
                let (k2q, k2v) = (qd + 0.5 * dt * k1v, acc(time + 0.5 * dt, q + 0.5 * dt * k1q, qd + 0.5 * dt * k1v));
                let (k3q, k3v) = (qd + 0.5 * dt * k2v, acc(time + 0.5 * dt, q + 0.5 * dt * k2q, qd + 0.5 * dt * k2v));
                let (k4q, k4v) = (qd + dt * k3v, acc(time + dt, q + dt * k3q, qd + dt * k3v));
                q += dt / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
                qd += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            }
            forces.push(f);
        }
        let freqs: Vec<f64> = (0..=2950).map(|i| 5.0 + 0.1 * i as f64).collect();
        let dft = |f: &[f64]| -> Vec<f64> {
            freqs
                .iter()
                .map(|hz| {
                    let w = 2.0 * std::f64::consts::PI * hz * dt;
                    let (mut re, mut im) = (0.0, 0.0);
                    let (c1, s1) = (w.cos(), w.sin());
                    let (mut c, mut s) = (1.0, 0.0);
                    for x in f {
                        re += x * c;
                        im -= x * s;
                        (c, s) = (c * c1 - s * s1, s * c1 + c * s1);
                    }
                    (re * re + im * im).sqrt() * dt
                })
                .collect()
        };
        let (sz, sx) = (dft(&forces[0]), dft(&forces[1]));
        let peak = |sp: &[f64]| {
            sp.iter()
                .enumerate()
                .max_by(|x, y| x.1.total_cmp(y.1))
                .map_or(f64::NAN, |(i, _)| freqs[i])
        };
        out.push(Modal {
            pressure: p,
            vertical_hz: peak(&sz),
            longitudinal_hz: peak(&sx),
            analytic_hz: (analytic[0], analytic[1]),
            spectrum: (freqs.clone(), sz, sx),
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::brush::BrushTire;

    fn truck() -> BrushTire {
        let text =
            std::fs::read_to_string(std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/truck_315_80R22.5.toml"))
                .expect("example");
        BrushTire::from_toml(&text, "truck").expect("params")
    }

    /// The footprint as the tests read the truck-tyre study: its text says the contact area
    /// falls with pressure and grows with load, non-linearly; its printed percentages ("halving
    /// the pressure to 427.5 kPa reduced the contact area by 63 / 37 / 33 %, an increase of
    /// 50 % increased it by 52 / 92 / 113 %" at 11.3 / 22.5 / 45 kN) cannot all be what they
    /// say (a 113 % change of area by a 50 % rise in pressure in the opposite sense to the
    /// text's). The tests follow the text: halving the pressure enlarges the area, by less at
    /// higher loads (as the study's 63 / 37 / 33 % fall with load), and 1.5 times the pressure
    /// shrinks it.
    #[test]
    fn footprint_as_the_study_reads() {
        let t = truck();
        let fp = footprint(&t, &[11.3e3, 22.5e3, 45.0e3], &[427.5e3, 848.1e3, 1272.15e3]).expect("footprint");
        let area = |l: f64, p: f64| fp.iter().find(|f| f.load == l && f.pressure == p).expect("point").area;
        let mut gain = Vec::new();
        for l in [11.3e3, 22.5e3, 45.0e3] {
            let (half, nom, over) = (area(l, 427.5e3), area(l, 848.1e3), area(l, 1272.15e3));
            assert!(half > nom && over < nom, "{l}: {half} {nom} {over}");
            gain.push(half / nom - 1.0);
        }
        assert!(gain[0] > gain[1] && gain[1] > gain[2], "{gain:?}");
    }

    /// The study's set-up: 26.7 kN, a 15 mm half-cylinder cleat (area pi r^2 / 2, its height
    /// r at the centre line), the hub locked at 0.1 s; the cleat's effect on the belt starts
    /// only then.
    #[test]
    fn the_drum_is_the_studys() {
        let d = Drum::truck_study(Drum::STUDY_LOAD);
        assert_eq!(
            (d.radius * 2.0, d.speed, d.cleat_radius, d.load, d.hub_locked_after),
            (2.5, 11.1, 0.015, 26.7e3, 0.1)
        );
        let r = d.cleat_radius;
        assert!((d.cleat_area(-1.0, 1.0) - std::f64::consts::PI * r * r / 2.0).abs() < 1e-15);
        assert!((d.cleat_area(0.0, r) - std::f64::consts::PI * r * r / 4.0).abs() < 1e-15);
        assert_eq!((d.cleat_height(0.0), d.cleat_height(r), d.cleat_height(-2.0 * r)), (r, 0.0, 0.0));
        // the area is the integral of the height (midpoint sum)
        let n = 20_000;
        let sum: f64 = (0..n)
            .map(|i| d.cleat_height(-r + 2.0 * r * (i as f64 + 0.5) / n as f64) * 2.0 * r / n as f64)
            .sum();
        assert!((sum - d.cleat_area(-r, r)).abs() < 1e-8, "{sum}");
    }

    /// The modal test finds the rigid ring's modes in the spectra of the hub forces (within the
    /// 0.1 Hz grid and the decay's spectral spread), and both modes rise with pressure
    /// (seed 002: the sidewalls stiffen with inflation).
    #[test]
    fn modal_test_finds_the_ring_modes() {
        let t = truck();
        let m = modal(&t, &[427.5e3, 848.1e3, 1272.2e3], &Drum::truck_study(Drum::STUDY_LOAD)).expect("modal");
        for r in &m {
            assert!((r.vertical_hz - r.analytic_hz.0).abs() < 0.01 * r.analytic_hz.0, "{r:?}");
            assert!(
                (r.longitudinal_hz - r.analytic_hz.1).abs() < 0.01 * r.analytic_hz.1,
                "{:?}",
                (r.longitudinal_hz, r.analytic_hz)
            );
            assert!(r.vertical_hz > 20.0 && r.vertical_hz < 150.0);
        }
        assert!(m[1].vertical_hz > m[0].vertical_hz && m[2].vertical_hz > m[1].vertical_hz);
        assert!(m[1].longitudinal_hz > m[0].longitudinal_hz && m[2].longitudinal_hz > m[1].longitudinal_hz);
        // without [ring] the test says what is missing
        let mut bare = truck();
        bare.p.ring = None;
        assert!(modal(&bare, &[848.1e3], &Drum::truck_study(40e3))
            .expect_err("no ring")
            .to_string()
            .contains("[ring]"));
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
        // cornering: the 0-2 deg secant is below the tangent at zero slip (the curve bends:
        // most at the lightest load, which saturates first)
        let c = cornering(&t, &[26.7e3, 40.0e3, 53.4e3], &[848.1e3], &[10.0 / 3.6, 100.0 / 3.6]).expect("cornering");
        assert_eq!(c.len(), 6);
        for s in &c {
            let o = t.evaluate(&op(s.load, 0.0, s.pressure, s.speed)).expect("e");
            assert!(
                s.stiffness_0_2 < -o.kya && s.stiffness_0_2 > 0.85 * -o.kya,
                "{} vs {}",
                s.stiffness_0_2,
                -o.kya
            );
            assert_eq!(s.alpha.len(), 49);
        }
        // peak force grows with load and falls with speed; the truck-tyre study: about 31 kN
        // at most at 40 kN and 33 kN at 53.4 kN at 10 km/h, 25 kN at 12 deg and 100 km/h: one
        // friction law falling with sliding speed and contact pressure gives all three
        let peak = |s: &Cornering| s.fy.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(peak(&c[2]) > peak(&c[1]) && peak(&c[1]) > peak(&c[0]));
        assert!(peak(&c[5]) < peak(&c[2]));
        assert!((peak(&c[1]) / 31e3 - 1.0).abs() < 0.05, "{}", peak(&c[1]));
        assert!((peak(&c[2]) / 33e3 - 1.0).abs() < 0.05, "{}", peak(&c[2]));
        assert!(
            (c[4].fy.last().expect("12 deg").abs() / 25e3 - 1.0).abs() < 0.05,
            "{}",
            c[4].fy.last().expect("12")
        );
    }
}
