//! A tyre model made in another convention's signs, read in ISO-W.
//!
//! Some tools fit a property file to TTC test data (SAE J670 signs) turning only the load round:
//! the file then gives Fy, Mz and takes the slip angle in SAE signs while Kingpin, like the Magic
//! Formula's own definition, reads every property file in ISO-W. Against the same data read in
//! ISO-W such a file looks mirrored: its Fy and Mz at zero slip and its camber stiffness have the
//! opposite sign, its cornering stiffness the same. [`ReadAs`] undoes that: it turns each ISO-W
//! input into the file's convention, evaluates, and turns each output back, with the signs of
//! [`Convention::sign_to_iso_w`] (the one table of signs), except the load, which every property
//! file holds positive in compression.

use crate::axes::{Convention, Quantity};
use crate::{Input, ModelError, OperatingPoint, Sources, Tested, TireModel, TireOutput, Validity};

/// `inner`, whose signed quantities are in `convention` (the load excepted), read in ISO-W.
pub struct ReadAs<M> {
    /// The model as its file gives it.
    pub inner: M,
    /// The convention of its signs.
    pub convention: Convention,
}

impl<M: TireModel> ReadAs<M> {
    fn s(&self, q: Quantity) -> f64 {
        self.convention.sign_to_iso_w(q)
    }

    /// An ISO-W point in the file's signs.
    fn point(&self, op: &OperatingPoint) -> OperatingPoint {
        OperatingPoint {
            kappa: self.s(Quantity::Kappa) * op.kappa,
            alpha: self.s(Quantity::Alpha) * op.alpha,
            gamma: self.s(Quantity::Gamma) * op.gamma,
            phit: self.s(Quantity::Phit) * op.phit,
            ..*op
        }
    }

    /// The file's outputs in ISO-W (a derivative by `wrt` takes that input's sign too).
    fn output(&self, o: TireOutput, wrt: Option<Input>) -> TireOutput {
        use Quantity::*;
        let d = match wrt {
            Some(Input::Kappa) => self.s(Kappa),
            Some(Input::Alpha) => self.s(Alpha),
            Some(Input::Gamma) => self.s(Gamma),
            Some(Input::Phit) => self.s(Phit),
            _ => 1.0,
        };
        TireOutput {
            fx: d * self.s(Fx) * o.fx,
            fy: d * self.s(Fy) * o.fy,
            mx: d * self.s(Mx) * o.mx,
            my: d * self.s(My) * o.my,
            mz: d * self.s(Mz) * o.mz,
            kappa: d * self.s(Kappa) * o.kappa,
            alpha: d * self.s(Alpha) * o.alpha,
            gamma: d * self.s(Gamma) * o.gamma,
            phit: d * self.s(Phit) * o.phit,
            omega: d * self.s(Omega) * o.omega,
            trail: d * self.s(Mz) * self.s(Fy) * o.trail,
            mzr: d * self.s(Mz) * o.mzr,
            kya: d * self.s(Fy) * self.s(Alpha) * o.kya,
            ikya: d * self.s(Fy) * self.s(Alpha) * o.ikya,
            kxk: d * self.s(Fx) * self.s(Kappa) * o.kxk,
            fz: d * o.fz,
            vx: d * o.vx,
            p: d * o.p,
            re: d * o.re,
            rho: d * o.rho,
            contact_length: d * o.contact_length,
            mux: d * o.mux,
            muy: d * o.muy,
            rl: d * o.rl,
            contact_width: d * o.contact_width,
            cx: d * o.cx,
            cy: d * o.cy,
            cz: d * o.cz,
            sigmax: d * o.sigmax,
            sigmay: d * o.sigmay,
        }
    }
}

/// A range (low, high) of a quantity whose sign `s` turns: (-high, -low).
fn range(s: f64, r: (f64, f64)) -> (f64, f64) {
    if s < 0.0 {
        (-r.1, -r.0)
    } else {
        r
    }
}

impl<M: TireModel> TireModel for ReadAs<M> {
    fn evaluate(&self, op: &OperatingPoint) -> Result<TireOutput, ModelError> {
        Ok(self.output(self.inner.evaluate(&self.point(op))?, None))
    }
    fn nominal_load(&self) -> f64 {
        self.inner.nominal_load()
    }
    fn nominal_pressure(&self) -> Option<f64> {
        self.inner.nominal_pressure()
    }
    fn unloaded_radius(&self) -> f64 {
        self.inner.unloaded_radius()
    }
    fn name(&self) -> String {
        format!("{}, read in {} signs", self.inner.name(), self.convention)
    }
    fn nominal_speed(&self) -> Option<f64> {
        self.inner.nominal_speed()
    }
    fn validity(&self) -> Option<Validity> {
        self.inner.validity().map(|v| Validity {
            inclination: range(self.s(Quantity::Gamma), v.inclination),
            slip_angle: v.slip_angle.map(|r| range(self.s(Quantity::Alpha), r)),
            slip_ratio: v.slip_ratio.map(|r| range(self.s(Quantity::Kappa), r)),
            ..v
        })
    }
    fn sources(&self) -> Option<Sources> {
        self.inner.sources()
    }
    fn tested(&self) -> Option<Tested> {
        self.inner.tested().map(|t| {
            let s = self.s(Quantity::Gamma);
            let mut inclinations: Vec<f64> = t.inclinations.iter().map(|g| s * g).collect();
            inclinations.sort_by(f64::total_cmp);
            Tested { inclinations, ..t }
        })
    }
    fn derivative(&self, op: &OperatingPoint, wrt: Input) -> Result<TireOutput, ModelError> {
        Ok(self.output(self.inner.derivative(&self.point(op), wrt)?, Some(wrt)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A linear tyre with offsets and camber: Fy = -C alpha + Cg gamma + F0, Mz = t C alpha + M0.
    struct Lin;
    impl TireModel for Lin {
        fn evaluate(&self, op: &OperatingPoint) -> Result<TireOutput, ModelError> {
            Ok(TireOutput {
                fy: -30000.0 * op.alpha + 2000.0 * op.gamma + 40.0,
                mz: 900.0 * op.alpha + 3.0,
                fx: 20000.0 * op.kappa,
                fz: op.fz,
                alpha: op.alpha,
                gamma: op.gamma,
                kya: -30000.0,
                ..TireOutput::default()
            })
        }
        fn nominal_load(&self) -> f64 {
            1000.0
        }
        fn unloaded_radius(&self) -> f64 {
            0.26
        }
        fn validity(&self) -> Option<Validity> {
            Some(Validity {
                load: (100.0, 2000.0),
                inclination: (-0.05, 0.07),
                pressure: None,
                slip_angle: Some((-0.1, 0.2)),
                slip_ratio: None,
            })
        }
    }

    /// In SAE signs the file's Fy(alpha) is -Fy_iso(-alpha): the offsets and the camber
    /// stiffness turn, the cornering stiffness keeps its sign; ranges of alpha turn round; read
    /// in ISO-W nothing changes; the numbers are checked against the hand-made mirror.
    #[test]
    fn sae_read_turns_offsets_and_camber_not_cornering_stiffness() {
        let m = ReadAs {
            inner: Lin,
            convention: Convention::Sae,
        };
        let op = OperatingPoint {
            fz: 1000.0,
            alpha: 0.03,
            gamma: 0.02,
            kappa: 0.05,
            vx: 10.0,
            ..OperatingPoint::default()
        };
        let o = m.evaluate(&op).expect("eval");
        assert!((o.fy - -(-30000.0 * -0.03 + 2000.0 * 0.02 + 40.0)).abs() < 1e-9);
        assert!((o.mz - -(900.0 * -0.03 + 3.0)).abs() < 1e-9);
        assert!((o.fx - 1000.0).abs() < 1e-9 && o.fz == 1000.0);
        assert_eq!((o.alpha, o.gamma, o.kya), (0.03, 0.02, -30000.0));
        let z = m
            .evaluate(&OperatingPoint {
                alpha: 0.0,
                gamma: 0.0,
                ..op
            })
            .expect("zero");
        assert_eq!((z.fy, z.mz), (-40.0, -3.0));
        let dg = m.derivative(&op, Input::Gamma).expect("d/dgamma");
        assert!((dg.fy - -2000.0).abs() < 1e-3, "{}", dg.fy);
        let da = m.derivative(&op, Input::Alpha).expect("d/dalpha");
        assert!((da.fy - -30000.0).abs() < 1e-2, "{}", da.fy);
        let v = m.validity().expect("validity");
        assert_eq!((v.slip_angle, v.inclination), (Some((-0.2, 0.1)), (-0.05, 0.07)));
        assert!(m.name().ends_with(", read in sae signs"));
        // a reference and a box of a model forward what it states (a reference once dropped
        // the validity)
        let r: &dyn TireModel = &Lin;
        assert_eq!(TireModel::validity(&r), Lin.validity());
        let b: Box<dyn TireModel> = Box::new(Lin);
        assert_eq!(b.validity(), Lin.validity());
        let iso = ReadAs {
            inner: Lin,
            convention: Convention::IsoW,
        };
        assert_eq!(iso.evaluate(&op).expect("iso"), Lin.evaluate(&op).expect("lin"));
    }
}
