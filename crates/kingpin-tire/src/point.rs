//! Operating point and output set.

use serde::{Deserialize, Serialize};

/// The inputs of a steady-state tyre evaluation, in SI units and ISO-W axes.
///
/// | field | meaning | unit |
/// |---|---|---|
/// | `fz` | vertical load, positive in compression | N |
/// | `kappa` | longitudinal slip ratio (-1 = locked wheel) | - |
/// | `alpha` | slip angle, `tan(alpha) = Vsy / abs(Vx)` | rad |
/// | `gamma` | inclination (camber) angle | rad |
/// | `phit` | turn slip | 1/m |
/// | `vx` | longitudinal speed of the wheel centre | m/s |
/// | `p` | inflation pressure; `0` means "the model's own nominal inflation pressure" | Pa |
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct OperatingPoint {
    /// Vertical load \[N\].
    pub fz: f64,
    /// Longitudinal slip [-].
    pub kappa: f64,
    /// Slip angle \[rad\].
    pub alpha: f64,
    /// Inclination angle \[rad\].
    pub gamma: f64,
    /// Turn slip [1/m].
    pub phit: f64,
    /// Forward speed [m/s].
    pub vx: f64,
    /// Inflation pressure \[Pa\]; 0 selects the model's inflation pressure.
    pub p: f64,
}

impl OperatingPoint {
    /// A free-rolling, straight-running point at load `fz` and speed `vx`.
    pub fn new(fz: f64, vx: f64) -> Self {
        Self { fz, vx, ..Self::default() }
    }

    /// The same point with slip ratio, slip angle and inclination set.
    pub fn with_slip(mut self, kappa: f64, alpha: f64, gamma: f64) -> Self {
        self.kappa = kappa;
        self.alpha = alpha;
        self.gamma = gamma;
        self
    }

    /// Whether every field is a finite number.
    pub fn is_finite(&self) -> bool {
        [self.fz, self.kappa, self.alpha, self.gamma, self.phit, self.vx, self.p]
            .iter()
            .all(|v| v.is_finite())
    }
}

/// Column names of [`TireOutput`] in MFeval's order (30 columns).
pub const OUTPUT_NAMES: [&str; 30] = [
    "Fx", "Fy", "Fz", "Mx", "My", "Mz", "kappa", "alpha", "gamma", "phit", "Vx", "P", "Re", "rho", "2a", "t", "mux", "muy", "omega", "Rl",
    "2b", "Mzr", "Cx", "Cy", "Cz", "Kya", "sigmax", "sigmay", "iKya", "Kxk",
];

/// The full steady-state output of a tyre model, SI units, ISO-W axes.
///
/// The fields are MFeval's 30 outputs in its order (see [`OUTPUT_NAMES`]); the echoed inputs are
/// the values the model actually used after its own input processing (for the Magic Formula:
/// low-speed reduction of kappa, turn slip scaled by `cos(alpha)`, pressure substituted).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct TireOutput {
    /// Longitudinal force \[N\].
    pub fx: f64,
    /// Lateral force \[N\].
    pub fy: f64,
    /// Vertical force \[N\].
    pub fz: f64,
    /// Overturning moment \[Nm\].
    pub mx: f64,
    /// Rolling resistance moment \[Nm\].
    pub my: f64,
    /// Self-aligning moment \[Nm\].
    pub mz: f64,
    /// Longitudinal slip used [-].
    pub kappa: f64,
    /// Slip angle used \[rad\].
    pub alpha: f64,
    /// Inclination angle used \[rad\].
    pub gamma: f64,
    /// Turn slip used [1/m].
    pub phit: f64,
    /// Forward speed [m/s].
    pub vx: f64,
    /// Inflation pressure used \[Pa\].
    pub p: f64,
    /// Effective rolling radius \[m\].
    pub re: f64,
    /// Vertical tyre deflection \[m\].
    pub rho: f64,
    /// Contact patch length 2a \[m\].
    pub contact_length: f64,
    /// Pneumatic trail \[m\].
    pub trail: f64,
    /// Longitudinal friction coefficient [-].
    pub mux: f64,
    /// Lateral friction coefficient [-].
    pub muy: f64,
    /// Wheel angular speed [rad/s].
    pub omega: f64,
    /// Loaded radius \[m\].
    pub rl: f64,
    /// Contact patch width 2b \[m\].
    pub contact_width: f64,
    /// Residual aligning moment \[Nm\].
    pub mzr: f64,
    /// Longitudinal carcass stiffness [N/m].
    pub cx: f64,
    /// Lateral carcass stiffness [N/m].
    pub cy: f64,
    /// Vertical stiffness [N/m].
    pub cz: f64,
    /// Cornering stiffness at zero slip, dFy0/dalpha [N/rad].
    pub kya: f64,
    /// Longitudinal relaxation length \[m\].
    pub sigmax: f64,
    /// Lateral relaxation length \[m\].
    pub sigmay: f64,
    /// Instantaneous cornering stiffness dFy/dalpha at this point [N/rad].
    pub ikya: f64,
    /// Longitudinal slip stiffness at zero slip, dFx0/dkappa \[N\].
    pub kxk: f64,
}

impl TireOutput {
    /// The 30 values in MFeval's column order.
    pub fn to_array(&self) -> [f64; 30] {
        [
            self.fx,
            self.fy,
            self.fz,
            self.mx,
            self.my,
            self.mz,
            self.kappa,
            self.alpha,
            self.gamma,
            self.phit,
            self.vx,
            self.p,
            self.re,
            self.rho,
            self.contact_length,
            self.trail,
            self.mux,
            self.muy,
            self.omega,
            self.rl,
            self.contact_width,
            self.mzr,
            self.cx,
            self.cy,
            self.cz,
            self.kya,
            self.sigmax,
            self.sigmay,
            self.ikya,
            self.kxk,
        ]
    }

    /// Build from the 30 values in MFeval's column order.
    pub fn from_array(a: &[f64; 30]) -> Self {
        Self {
            fx: a[0],
            fy: a[1],
            fz: a[2],
            mx: a[3],
            my: a[4],
            mz: a[5],
            kappa: a[6],
            alpha: a[7],
            gamma: a[8],
            phit: a[9],
            vx: a[10],
            p: a[11],
            re: a[12],
            rho: a[13],
            contact_length: a[14],
            trail: a[15],
            mux: a[16],
            muy: a[17],
            omega: a[18],
            rl: a[19],
            contact_width: a[20],
            mzr: a[21],
            cx: a[22],
            cy: a[23],
            cz: a[24],
            kya: a[25],
            sigmax: a[26],
            sigmay: a[27],
            ikya: a[28],
            kxk: a[29],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn array_round_trip_keeps_order() {
        let mut a = [0.0; 30];
        for (i, v) in a.iter_mut().enumerate() {
            *v = i as f64 + 0.5;
        }
        let o = TireOutput::from_array(&a);
        assert_eq!(o.fx, 0.5);
        assert_eq!(o.kxk, 29.5);
        assert_eq!(o.ikya, 28.5);
        assert_eq!(o.to_array(), a);
        assert_eq!(OUTPUT_NAMES[14], "2a");
        assert_eq!(OUTPUT_NAMES[29], "Kxk");
    }

    #[test]
    fn finite_check() {
        let p = OperatingPoint::new(1000.0, 10.0).with_slip(0.1, 0.05, 0.0);
        assert!(p.is_finite());
        let q = OperatingPoint { alpha: f64::NAN, ..p };
        assert!(!q.is_finite());
    }
}
