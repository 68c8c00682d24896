//! The brush tyre: tread elements (bristles) on a carcass, a parabolic contact pressure, friction
//! that falls with sliding speed and with contact pressure, and a vertical spring linear in the
//! inflation pressure.
//!
//! ## Equations (Pacejka, *Tire and Vehicle Dynamics*, 3rd ed. (2012), section 3.2; the simple
//! brush model with a parabolic pressure distribution)
//! * Vertical: deflection rho = Fz / k_z with k_z = k_z0 + k_zp p: linear in pressure and
//!   independent of load, as seed 002's finite-element and measured tyre shows.
//! * Contact: half-length a = q_a sqrt(2 R rho - rho^2) (the chord of the deflected circle),
//!   width 2b = w (1 - exp(-rho / rho_w)) (the shoulders come into contact as the tyre deflects),
//!   area = pi a b (elliptic footprint).
//! * Slip: theoretical slips sigma_x = kappa / (1 + kappa), sigma_y = tan(alpha) / (1 + kappa);
//!   camber acts as an extra side slip sigma_gamma = c_gamma gamma (a linear camber thrust that
//!   saturates with the rest).
//! * Forces: with theta_i = 2 c_pi a^2 / (3 mu Fz), the normalised slip phi = |(theta_x sigma_x,
//!   theta_y sigma_y)|; for phi < 1 the force magnitude is mu Fz (3 phi - 3 phi^2 + phi^3)
//!   (Pacejka 3.35 with 3.41), mu Fz beyond (full sliding), shared between x and y as the
//!   normalised slip components. ISO-W signs: Fx = F theta_x sigma_x / phi,
//!   Fy = -F theta_y sigma_y / phi.
//! * Aligning moment: Mz = mu Fz a theta_y sigma_y (1 - 3 phi + 3 phi^2 - phi^3) (Pacejka 3.38
//!   for the parabolic pressure): zero-slip pneumatic trail a / 3, falling to zero at full
//!   sliding.
//! * Adhesion: the leading fraction 1 - phi of the contact length adheres, the rest slides.
//! * Friction: mu = mu_0 / (1 + k_v V_s) x (p_c / p_ref)^(-n_p), V_s = V phi / theta (the
//!   sliding speed, the slip speed where it slides) and p_c = Fz / area the mean contact pressure.
//!
//! Deviations and limits: the carcass is rigid in this steady-state model (its lateral and
//! torsional compliance, which shifts the contact line, is not modelled yet); the combined-slip
//! normalisation with different c_px and c_py is the usual generalisation of the isotropic brush,
//! not an exact solution; no overturning or rolling-resistance moment (NaN); no relaxation length
//! yet (steady state only).

use kingpin_tire::{ModelError, OperatingPoint, TireModel, TireOutput};
use serde::{Deserialize, Serialize};

/// The parameters of a brush tyre, SI units (the TOML file's keys).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BrushParams {
    /// Name.
    pub name: String,
    /// Unloaded radius R [m].
    pub unloaded_radius_m: f64,
    /// Nominal load [N].
    pub nominal_load_n: f64,
    /// Nominal inflation pressure [Pa].
    pub nominal_pressure_pa: f64,
    /// Vertical stiffness at zero gauge pressure (the structure's share) [N/m].
    pub vertical_stiffness_structure_n_per_m: f64,
    /// Vertical stiffness per pascal of inflation pressure [N/m/Pa].
    pub vertical_stiffness_per_pa: f64,
    /// Contact-length factor q_a [-] (1: the chord of the deflected circle).
    #[serde(default = "one")]
    pub contact_length_factor: f64,
    /// Tread width w [m].
    pub tread_width_m: f64,
    /// Deflection over which the full width comes into contact, rho_w [m].
    pub width_deflection_m: f64,
    /// Tread lateral stiffness per unit length of contact, c_py [N/m^2].
    pub tread_lateral_stiffness_n_per_m2: f64,
    /// Tread longitudinal stiffness per unit length, c_px [N/m^2].
    pub tread_longitudinal_stiffness_n_per_m2: f64,
    /// Static friction coefficient mu_0 [-].
    pub friction: f64,
    /// Fall of friction with sliding speed k_v [s/m].
    #[serde(default)]
    pub friction_speed_decay_s_per_m: f64,
    /// Fall of friction with contact pressure: exponent n_p [-] (0: none).
    #[serde(default)]
    pub friction_pressure_exponent: f64,
    /// Reference contact pressure p_ref [Pa].
    #[serde(default = "pref")]
    pub friction_reference_pressure_pa: f64,
    /// Camber side slip per radian of inclination, c_gamma [-] (ISO-W sign).
    #[serde(default)]
    pub camber_slip_per_rad: f64,
}

fn one() -> f64 {
    1.0
}
fn pref() -> f64 {
    5e5
}

/// What the brush model computes beyond the common tyre outputs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BrushState {
    /// Vertical deflection [m].
    pub deflection: f64,
    /// Vertical stiffness [N/m].
    pub vertical_stiffness: f64,
    /// Contact half-length a [m].
    pub half_length: f64,
    /// Contact width 2b [m].
    pub width: f64,
    /// Contact area [m^2].
    pub area: f64,
    /// Mean contact pressure [Pa].
    pub contact_pressure: f64,
    /// Friction coefficient used [-].
    pub friction: f64,
    /// Fraction of the contact length in adhesion [-].
    pub adhesion_fraction: f64,
    /// Forces and moments [N, N m].
    pub fx: f64,
    /// Lateral force.
    pub fy: f64,
    /// Aligning moment.
    pub mz: f64,
    /// Pneumatic trail -Mz / Fy [m] (a/3 at zero slip).
    pub trail: f64,
}

/// A brush tyre.
#[derive(Debug, Clone, PartialEq)]
pub struct BrushTyre {
    /// Its parameters.
    pub p: BrushParams,
}

/// A parameter file that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum BrushError {
    /// TOML or a key.
    #[error("{file}: {message}")]
    File {
        /// The file.
        file: String,
        /// What.
        message: String,
    },
}

impl BrushTyre {
    /// From a TOML parameter file's text; `file` names it in messages.
    pub fn from_toml(text: &str, file: &str) -> Result<BrushTyre, BrushError> {
        let p: BrushParams = toml::from_str(text).map_err(|e| BrushError::File {
            file: file.into(),
            message: e.to_string(),
        })?;
        let checks = [
            ("unloaded_radius_m", p.unloaded_radius_m),
            ("nominal_load_n", p.nominal_load_n),
            ("nominal_pressure_pa", p.nominal_pressure_pa),
            ("tread_width_m", p.tread_width_m),
            ("width_deflection_m", p.width_deflection_m),
            ("tread_lateral_stiffness_n_per_m2", p.tread_lateral_stiffness_n_per_m2),
            ("tread_longitudinal_stiffness_n_per_m2", p.tread_longitudinal_stiffness_n_per_m2),
            ("friction", p.friction),
            ("contact_length_factor", p.contact_length_factor),
            ("friction_reference_pressure_pa", p.friction_reference_pressure_pa),
        ];
        for (k, v) in checks {
            if !(v.is_finite() && v > 0.0) {
                return Err(BrushError::File {
                    file: file.into(),
                    message: format!("{k} = {v} must be positive"),
                });
            }
        }
        if !(p.vertical_stiffness_structure_n_per_m >= 0.0 && p.vertical_stiffness_per_pa >= 0.0)
            || p.vertical_stiffness_structure_n_per_m + p.vertical_stiffness_per_pa * p.nominal_pressure_pa <= 0.0
        {
            return Err(BrushError::File {
                file: file.into(),
                message: "the vertical stiffness must be positive at the nominal pressure".into(),
            });
        }
        Ok(BrushTyre { p })
    }

    /// Vertical stiffness at pressure `p` [N/m].
    pub fn vertical_stiffness(&self, p: f64) -> f64 {
        self.p.vertical_stiffness_structure_n_per_m + self.p.vertical_stiffness_per_pa * p
    }

    /// The full state at an operating point (pressure 0: the nominal one).
    pub fn state(&self, op: &OperatingPoint) -> BrushState {
        let q = &self.p;
        let pr = if op.p > 0.0 { op.p } else { q.nominal_pressure_pa };
        let fz = op.fz.max(0.0);
        let kz = self.vertical_stiffness(pr);
        let r = q.unloaded_radius_m;
        let rho = (fz / kz).min(r);
        let a = q.contact_length_factor * (2.0 * r * rho - rho * rho).max(0.0).sqrt();
        let width = q.tread_width_m * (1.0 - (-rho / q.width_deflection_m).exp());
        let area = std::f64::consts::PI * a * 0.5 * width;
        let pc = if area > 0.0 { fz / area } else { 0.0 };
        let one_k = 1.0 + op.kappa;
        let (sx, sy) = if one_k.abs() > 1e-9 {
            (op.kappa / one_k, op.alpha.tan() / one_k + q.camber_slip_per_rad * op.gamma)
        } else {
            (op.kappa.signum() * 1e9, 0.0)
        };
        let base = |mu: f64| -> (f64, f64, f64) {
            if fz <= 0.0 || a <= 0.0 {
                return (0.0, 0.0, 0.0);
            }
            let tx = 2.0 * q.tread_longitudinal_stiffness_n_per_m2 * a * a / (3.0 * mu * fz);
            let ty = 2.0 * q.tread_lateral_stiffness_n_per_m2 * a * a / (3.0 * mu * fz);
            let (px, py) = (tx * sx, ty * sy);
            (px, py, (px * px + py * py).sqrt())
        };
        // friction at the sliding speed and contact pressure: one fixed-point pass from mu_0 is
        // enough for the smooth laws here (a second changes mu by < 1e-4 relative)
        let pressure_factor = if q.friction_pressure_exponent != 0.0 && pc > 0.0 {
            (pc / q.friction_reference_pressure_pa).powf(-q.friction_pressure_exponent)
        } else {
            1.0
        };
        let mut mu = q.friction * pressure_factor;
        for _ in 0..2 {
            let (_, _, phi) = base(mu);
            let slip_speed = op.vx.abs() * (sx * sx + sy * sy).sqrt();
            let sliding = slip_speed * phi.min(1.0);
            mu = q.friction * pressure_factor / (1.0 + q.friction_speed_decay_s_per_m * sliding);
        }
        let (px, py, phi) = base(mu);
        let (fx, fy, mz, adhesion) = if phi <= 0.0 {
            (0.0, 0.0, 0.0, 1.0)
        } else if phi < 1.0 {
            let f = mu * fz * (3.0 * phi - 3.0 * phi * phi + phi * phi * phi);
            let m = mu * fz * a * py * (1.0 - 3.0 * phi + 3.0 * phi * phi - phi * phi * phi);
            (f * px / phi, -f * py / phi, m, 1.0 - phi)
        } else {
            let f = mu * fz;
            (f * px / phi, -f * py / phi, 0.0, 0.0)
        };
        let trail = if fy.abs() > 1e-9 * fz.max(1.0) { -mz / fy } else { a / 3.0 };
        BrushState {
            deflection: rho,
            vertical_stiffness: kz,
            half_length: a,
            width,
            area,
            contact_pressure: pc,
            friction: mu,
            adhesion_fraction: adhesion,
            fx,
            fy,
            mz,
            trail,
        }
    }
}

impl TireModel for BrushTyre {
    fn evaluate(&self, op: &OperatingPoint) -> Result<TireOutput, ModelError> {
        if !op.is_finite() {
            return Err(ModelError::Other("input is not finite".into()));
        }
        let s = self.state(op);
        let fz = op.fz.max(0.0);
        let c_alpha = 2.0 * self.p.tread_lateral_stiffness_n_per_m2 * s.half_length * s.half_length;
        Ok(TireOutput {
            fx: s.fx,
            fy: s.fy,
            fz,
            mx: f64::NAN,
            my: f64::NAN,
            mz: s.mz,
            kappa: op.kappa,
            alpha: op.alpha,
            gamma: op.gamma,
            phit: op.phit,
            vx: op.vx,
            p: if op.p > 0.0 { op.p } else { self.p.nominal_pressure_pa },
            re: self.p.unloaded_radius_m - s.deflection / 3.0,
            rho: s.deflection,
            contact_length: 2.0 * s.half_length,
            trail: s.trail,
            mux: s.friction,
            muy: s.friction,
            omega: op.vx / (self.p.unloaded_radius_m - s.deflection / 3.0),
            rl: self.p.unloaded_radius_m - s.deflection,
            contact_width: s.width,
            mzr: 0.0,
            cz: s.vertical_stiffness,
            kya: -c_alpha,
            kxk: 2.0 * self.p.tread_longitudinal_stiffness_n_per_m2 * s.half_length * s.half_length,
            ..TireOutput::default()
        })
    }
    fn nominal_load(&self) -> f64 {
        self.p.nominal_load_n
    }
    fn nominal_pressure(&self) -> Option<f64> {
        Some(self.p.nominal_pressure_pa)
    }
    fn unloaded_radius(&self) -> f64 {
        self.p.unloaded_radius_m
    }
    fn nominal_speed(&self) -> Option<f64> {
        Some(50.0 / 3.6)
    }
    fn name(&self) -> String {
        format!("{} (brush model)", self.p.name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) fn truck() -> BrushTyre {
        let text =
            std::fs::read_to_string(std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/truck/rhs_315_80r22_5.toml"))
                .expect("example");
        BrushTyre::from_toml(&text, "truck").expect("params")
    }

    fn op(fz: f64, alpha: f64) -> OperatingPoint {
        OperatingPoint {
            fz,
            kappa: 0.0,
            alpha,
            gamma: 0.0,
            phit: 0.0,
            vx: 0.0,
            p: 0.0,
        }
    }

    /// Pacejka's closed forms: cornering stiffness 2 c_py a^2, zero-slip trail a / 3, full
    /// sliding at tan(alpha) = 1 / theta with |Fy| = mu Fz and Mz = 0.
    #[test]
    fn brush_closed_forms() {
        let t = truck();
        let fz = 40_000.0;
        let s0 = t.state(&op(fz, 0.0));
        let a = s0.half_length;
        let c = 2.0 * t.p.tread_lateral_stiffness_n_per_m2 * a * a;
        let h = 1e-6;
        let slope = -(t.state(&op(fz, h)).fy - t.state(&op(fz, -h)).fy) / (2.0 * h);
        // (the central difference sees the -3 phi^2 term: a relative error of theta h)
        assert!((slope - c).abs() < 1e-5 * c, "{slope} vs {c}");
        let small = t.state(&op(fz, 1e-8));
        assert!((small.trail - a / 3.0).abs() < 1e-6 * a);
        // (at rest mu is mu_0 times the contact-pressure factor)
        let mu = s0.friction;
        assert!(mu < t.p.friction && mu > 0.9 * t.p.friction);
        let theta = 2.0 * t.p.tread_lateral_stiffness_n_per_m2 * a * a / (3.0 * mu * fz);
        let slide = t.state(&op(fz, (1.0 / theta).atan() * 1.001));
        assert!((slide.fy.abs() - mu * fz).abs() < 1e-9 * fz && slide.mz == 0.0 && slide.adhesion_fraction == 0.0);
        // odd in slip, aligning moment positive for positive slip (ISO-W)
        let (p, n) = (t.state(&op(fz, 0.05)), t.state(&op(fz, -0.05)));
        assert!((p.fy + n.fy).abs() < 1e-9 && p.fy < 0.0 && p.mz > 0.0 && (p.mz + n.mz).abs() < 1e-9);
        // the deflected circle's chord
        let rho = fz / t.vertical_stiffness(t.p.nominal_pressure_pa);
        assert!((a - t.p.contact_length_factor * (2.0 * t.p.unloaded_radius_m * rho - rho * rho).sqrt()).abs() < 1e-12);
    }

    /// Seed 002's trends: vertical stiffness linear in pressure and independent of load; the
    /// contact area grows non-linearly with load and falls with pressure; Mz peaks between 2 and
    /// 4 deg and falls with pressure; higher speed lowers the force where it slides.
    #[test]
    fn seed_002_trends() {
        let t = truck();
        let k = |p: f64| t.vertical_stiffness(p);
        assert!(((k(848.1e3) - k(427.5e3)) / (848.1e3 - 427.5e3) - (k(1272e3) - k(848.1e3)) / (1272e3 - 848.1e3)).abs() < 1e-9);
        let area = |fz: f64, p: f64| t.state(&OperatingPoint { p, ..op(fz, 0.0) }).area;
        let (a1, a2, a3) = (area(11.3e3, 848.1e3), area(22.5e3, 848.1e3), area(45e3, 848.1e3));
        assert!(a2 > a1 && a3 > a2 && (a3 / a1) < 45.0 / 11.3, "non-linear growth with load");
        assert!(area(22.5e3, 427.5e3) > area(22.5e3, 848.1e3) && area(22.5e3, 1272e3) < area(22.5e3, 848.1e3));
        let mz_peak = |p: f64| {
            (0..=120)
                .map(|i| (i as f64 * 0.1f64).to_radians())
                .map(|a| (a, t.state(&OperatingPoint { p, ..op(40e3, a) }).mz))
                .fold((0.0, f64::MIN), |b, x| if x.1 > b.1 { x } else { b })
        };
        let (am, m848) = mz_peak(848.1e3);
        assert!(
            am.to_degrees() > 2.0 && am.to_degrees() < 4.0,
            "Mz peaks at {} deg",
            am.to_degrees()
        );
        assert!(mz_peak(1272e3).1 < m848, "Mz falls with pressure");
        let fy12 = |v: f64| {
            t.state(&OperatingPoint {
                vx: v,
                ..op(53.4e3, 12f64.to_radians())
            })
            .fy
            .abs()
        };
        assert!(fy12(100.0 / 3.6) < fy12(10.0 / 3.6), "speed lowers the sliding force");
    }
}
