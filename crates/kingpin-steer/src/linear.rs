//! Seed 003's linear tyre: Fy = C_alpha alpha capped at mu Fz, a pneumatic trail falling
//! linearly from t_p0 to zero at alpha_0, rolling resistance f_r Fz; the tyre of the EPS map and
//! of a vehicle file's inline `[tyre] linear`.

use kingpin_tire::{ModelError, OperatingPoint, TireModel, TireOutput};
use serde::{Deserialize, Serialize};

/// Seed 003's linear tyre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LinearTire {
    /// Cornering stiffness per unit load [1/rad] (C_alpha = this x Fz).
    pub cornering_coefficient: f64,
    /// Camber thrust per unit load [1/rad], ISO-W sign (Fy += this x Fz x gamma).
    #[serde(default)]
    pub camber_coefficient: f64,
    /// Pneumatic trail at zero slip \[m\].
    #[serde(default = "tp0")]
    pub trail_zero: f64,
    /// Slip angle where the pneumatic trail reaches zero \[rad\].
    #[serde(default = "alpha0")]
    pub trail_zero_slip: f64,
    /// Rolling-resistance coefficient [-].
    #[serde(default = "fr")]
    pub rolling_resistance: f64,
    /// Friction coefficient capping |Fx| and |Fy| at mu Fz [-].
    #[serde(default = "mu")]
    pub friction: f64,
    /// Nominal load \[N\].
    pub nominal_load: f64,
    /// Unloaded radius \[m\].
    pub radius: f64,
}

fn tp0() -> f64 {
    0.03
}
fn alpha0() -> f64 {
    10f64.to_radians()
}
fn fr() -> f64 {
    0.011
}
fn mu() -> f64 {
    0.375
}

impl LinearTire {
    /// Seed 003's defaults (t_p0 0.03 m to zero at 10 deg, f_r 0.011, mu 0.375, no camber thrust)
    /// with the cornering stiffness per unit load of `model` at its nominal load, |Kya| / Fz.
    pub fn seed_003(model: &dyn TireModel) -> Result<LinearTire, ModelError> {
        let f0 = model.nominal_load();
        let o = model.evaluate(&OperatingPoint {
            fz: f0,
            kappa: 0.0,
            alpha: 0.0,
            gamma: 0.0,
            phit: 0.0,
            vx: model.nominal_speed().unwrap_or(16.7),
            p: 0.0,
        })?;
        Ok(LinearTire {
            cornering_coefficient: o.kya.abs() / f0,
            camber_coefficient: 0.0,
            trail_zero: tp0(),
            trail_zero_slip: alpha0(),
            rolling_resistance: fr(),
            friction: mu(),
            nominal_load: f0,
            radius: model.unloaded_radius(),
        })
    }
}

impl TireModel for LinearTire {
    fn evaluate(&self, op: &OperatingPoint) -> Result<TireOutput, ModelError> {
        if !op.is_finite() {
            return Err(ModelError::Other("input is not finite".into()));
        }
        let fz = op.fz.max(0.0);
        let cap = self.friction * fz;
        let fy = (-self.cornering_coefficient * fz * op.alpha + self.camber_coefficient * fz * op.gamma).clamp(-cap, cap);
        let tp = self.trail_zero * (1.0 - op.alpha.abs() / self.trail_zero_slip).max(0.0);
        Ok(TireOutput {
            fx: (-self.rolling_resistance * fz).clamp(-cap, cap),
            fy,
            fz,
            mz: -tp * fy,
            trail: tp,
            kappa: op.kappa,
            alpha: op.alpha,
            gamma: op.gamma,
            vx: op.vx,
            p: op.p,
            kya: -self.cornering_coefficient * fz,
            ..TireOutput::default()
        })
    }
    fn nominal_load(&self) -> f64 {
        self.nominal_load
    }
    fn unloaded_radius(&self) -> f64 {
        self.radius
    }
    fn name(&self) -> String {
        "linear tyre (EPS resistant-torque summary after Jazar 2013)".into()
    }
}
