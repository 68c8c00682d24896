//! The `TireModel` trait.

use crate::{OperatingPoint, TireOutput};
use thiserror::Error;

/// Error of a tyre model evaluation.
#[derive(Debug, Error, PartialEq)]
pub enum ModelError {
    /// An input value is not a finite number.
    #[error("input {field} is not finite ({value})")]
    NonFinite {
        /// Which input.
        field: &'static str,
        /// The value.
        value: f64,
    },
    /// The model cannot evaluate this point.
    #[error("{0}")]
    Other(String),
}

/// Where a family of a model's outputs comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Source {
    /// Fitted to measured (or virtual) test data.
    Fitted,
    /// Taken unchanged from the template the fit started from.
    Template,
    /// The model's default coefficients: no data behind them.
    Default,
}

impl Source {
    /// Whether data stands behind the family (fitted, or a template that was itself a tyre).
    pub fn measured(self) -> bool {
        self != Source::Default
    }
}

/// The source of each family of a model's outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct Sources {
    /// Pure lateral force Fy0.
    pub lateral: Source,
    /// Aligning moment Mz0 (trail, residual torque).
    pub aligning: Source,
    /// Overturning moment Mx.
    pub overturning: Source,
    /// Pure longitudinal force Fx0.
    pub longitudinal: Source,
    /// Rolling resistance My.
    pub rolling: Source,
    /// Combined slip (the weightings of Fx and Fy, the arm of Fx in Mz).
    pub combined: Source,
}

/// A steady-state tyre model.
///
/// Analysis and steering code take `&dyn TireModel` (or a generic `M: TireModel`), never a concrete
/// model. Inputs and outputs are SI and ISO-W.
///
/// ## Requirements
/// * `evaluate` is pure: the same point gives the same output, whatever was evaluated before.
/// * It does not allocate, so that it can sit in residual and Jacobian loops.
/// * `Send + Sync`, so that callers may evaluate in parallel.
pub trait TireModel: Send + Sync {
    /// Evaluate the full output set at one operating point.
    fn evaluate(&self, op: &OperatingPoint) -> Result<TireOutput, ModelError>;

    /// The nominal (rated) vertical load \[N\].
    fn nominal_load(&self) -> f64;

    /// The nominal inflation pressure \[Pa\], if the model has one.
    fn nominal_pressure(&self) -> Option<f64> {
        None
    }

    /// The unloaded radius \[m\].
    fn unloaded_radius(&self) -> f64;

    /// A short human-readable name.
    fn name(&self) -> String {
        String::from("tyre model")
    }

    /// The speed the model was made for [m/s] (the Magic Formula's LONGVL), if it has one.
    fn nominal_speed(&self) -> Option<f64> {
        None
    }

    /// The ranges of load, inclination and pressure the model was made for (a property file's
    /// FZMIN..FZMAX, CAMMIN..CAMMAX, PRESMIN..PRESMAX), if it states them.
    fn validity(&self) -> Option<Validity> {
        None
    }

    /// Where each family of outputs comes from (fitted to data, a template, or defaults), when
    /// the model records it (a Magic Formula file Kingpin fitted does). Reports leave out or
    /// label what does not come from data.
    fn sources(&self) -> Option<Sources> {
        None
    }

    /// The condition levels the model's data was tested at, when it records them (a Magic
    /// Formula file Kingpin fitted does): charts of a family draw these, not the range's ends.
    fn tested(&self) -> Option<Tested> {
        None
    }

    /// The derivative of every output with respect to one input at `op` (each field of the
    /// result is d(field)/d(`wrt`), in SI per SI).
    ///
    /// The default is Richardson-extrapolated central differences, `(4 D(h/2) - D(h)) / 3` with
    /// `D(h) = (f(x + h) - f(x - h)) / 2h`: truncation error O(h^4), about 1e-9 relative for the
    /// smooth models here with the steps of [`Input::step`]. Models with exact derivatives
    /// override it (the Magic Formula gives dFy/dalpha analytically).
    fn derivative(&self, op: &OperatingPoint, wrt: Input) -> Result<TireOutput, ModelError> {
        richardson(self, op, wrt)
    }
}

/// The condition levels of the test data a model was made from, each in SI, ascending.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Tested {
    /// Inflation pressures \[Pa\].
    pub pressures: Vec<f64>,
    /// Inclinations \[rad\].
    pub inclinations: Vec<f64>,
}

/// The ranges a model was made for, each (low, high) in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Validity {
    /// Vertical load \[N\].
    pub load: (f64, f64),
    /// Inclination \[rad\].
    pub inclination: (f64, f64),
    /// Inflation pressure \[Pa\], where the model has pressure terms.
    pub pressure: Option<(f64, f64)>,
    /// Slip angle \[rad\], where the model limits it (a property file's ALPMIN..ALPMAX, which a
    /// fit sets to the data's range): beyond it the model's outputs are held, not measured.
    pub slip_angle: Option<(f64, f64)>,
    /// Slip ratio [-], where the model limits it (KPUMIN..KPUMAX).
    pub slip_ratio: Option<(f64, f64)>,
}

/// An input of a steady-state tyre model, as a variable to differentiate with respect to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    /// Vertical load \[N\].
    Fz,
    /// Longitudinal slip [-].
    Kappa,
    /// Slip angle \[rad\].
    Alpha,
    /// Inclination angle \[rad\].
    Gamma,
    /// Turn slip [1/m].
    Phit,
    /// Forward speed [m/s].
    Vx,
    /// Inflation pressure \[Pa\].
    P,
}

impl Input {
    /// The value of this input at `op`.
    pub fn get(self, op: &OperatingPoint) -> f64 {
        match self {
            Input::Fz => op.fz,
            Input::Kappa => op.kappa,
            Input::Alpha => op.alpha,
            Input::Gamma => op.gamma,
            Input::Phit => op.phit,
            Input::Vx => op.vx,
            Input::P => op.p,
        }
    }

    /// `op` with this input set to `v`.
    pub fn with(self, op: &OperatingPoint, v: f64) -> OperatingPoint {
        let mut o = *op;
        match self {
            Input::Fz => o.fz = v,
            Input::Kappa => o.kappa = v,
            Input::Alpha => o.alpha = v,
            Input::Gamma => o.gamma = v,
            Input::Phit => o.phit = v,
            Input::Vx => o.vx = v,
            Input::P => o.p = v,
        }
        o
    }

    /// The difference step of [`TireModel::derivative`]'s default at value `x`: small against
    /// the scale on which tyre outputs change (1e-4 rad, 1e-4 slip, 1e-3 relative for load,
    /// speed and pressure), large against rounding.
    pub fn step(self, x: f64) -> f64 {
        match self {
            Input::Kappa | Input::Alpha | Input::Gamma | Input::Phit => 1e-4,
            Input::Fz => 1e-3 * x.abs().max(100.0),
            Input::Vx => 1e-3 * x.abs().max(1.0),
            Input::P => 1e-3 * x.abs().max(1e4),
        }
    }
}

/// [`TireModel::derivative`]'s default: Richardson-extrapolated central differences.
pub fn richardson<M: TireModel + ?Sized>(m: &M, op: &OperatingPoint, wrt: Input) -> Result<TireOutput, ModelError> {
    let x = wrt.get(op);
    let h = wrt.step(x);
    let central = |h: f64| -> Result<[f64; 30], ModelError> {
        let a = m.evaluate(&wrt.with(op, x + h))?.to_array();
        let b = m.evaluate(&wrt.with(op, x - h))?.to_array();
        let mut d = [0.0; 30];
        for i in 0..30 {
            d[i] = (a[i] - b[i]) / (2.0 * h);
        }
        Ok(d)
    };
    let (d1, d2) = (central(h)?, central(0.5 * h)?);
    let mut r = [0.0; 30];
    for i in 0..30 {
        r[i] = (4.0 * d2[i] - d1[i]) / 3.0;
    }
    Ok(TireOutput::from_array(&r))
}

/// A reference or a box of a model is the model: every method forwarded, the defaults too (a
/// wrapper that forgot `validity` once hid a fitted file's slip range).
macro_rules! forward_tire_model {
    ($($ty:ty),*) => {$(
        impl<T: TireModel + ?Sized> TireModel for $ty {
    fn evaluate(&self, op: &OperatingPoint) -> Result<TireOutput, ModelError> {
        (**self).evaluate(op)
    }
    fn nominal_load(&self) -> f64 {
        (**self).nominal_load()
    }
    fn nominal_pressure(&self) -> Option<f64> {
        (**self).nominal_pressure()
    }
    fn unloaded_radius(&self) -> f64 {
        (**self).unloaded_radius()
    }
    fn name(&self) -> String {
        (**self).name()
    }
    fn nominal_speed(&self) -> Option<f64> {
        (**self).nominal_speed()
    }
    fn validity(&self) -> Option<Validity> {
        (**self).validity()
    }
    fn sources(&self) -> Option<Sources> {
        (**self).sources()
    }
    fn tested(&self) -> Option<Tested> {
        (**self).tested()
    }
    fn derivative(&self, op: &OperatingPoint, wrt: Input) -> Result<TireOutput, ModelError> {
        (**self).derivative(op, wrt)
    }
        }
    )*};
}

forward_tire_model!(&T, Box<T>);
