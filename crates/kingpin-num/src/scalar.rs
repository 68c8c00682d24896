//! A minimal real-number abstraction so that one implementation of a model serves both plain
//! evaluation (`f64`) and its exact derivatives (forward-mode dual numbers, [`Dual`]): the Magic
//! Formula's dFy/dalpha, and the Jacobians of the fitter.

use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// The truth values of a comparison: `bool` for one point, [`crate::lanes::Mask8`] for eight.
pub trait Mask: Copy + BitAnd<Output = Self> + BitOr<Output = Self> + Not<Output = Self> {
    /// True in at least one lane.
    fn any(self) -> bool;
    /// True in every lane.
    fn all(self) -> bool;
}

impl Mask for bool {
    #[inline(always)]
    fn any(self) -> bool {
        self
    }
    #[inline(always)]
    fn all(self) -> bool {
        self
    }
}

/// Operations the Magic Formula needs. Implemented for the real types ([`f64`],
/// [`crate::lanes::F64x8`]) and for dual numbers over them ([`Dual`]).
pub trait Scalar:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
    + Add<<Self as Scalar>::Real, Output = Self>
    + Sub<<Self as Scalar>::Real, Output = Self>
    + Mul<<Self as Scalar>::Real, Output = Self>
    + Div<<Self as Scalar>::Real, Output = Self>
{
    /// The real numbers this scalar is made of (itself for `f64` and `F64x8`).
    type Real: Real;
    /// Whether it carries a derivative (dual numbers), so that code may keep what does not
    /// depend on the variable on [`Scalar::Real`].
    const DERIVATIVE: bool = false;
    /// A constant (the same in every lane).
    fn c(v: f64) -> Self;
    /// A constant from real values.
    fn lift(v: Self::Real) -> Self;
    /// The independent variable at `v` (derivative 1 for dual numbers, `v` for reals).
    fn seeded(v: f64) -> Self;
    /// The value part.
    fn re(self) -> Self::Real;
    /// `a` where `m` holds, `b` elsewhere.
    fn select(m: <Self::Real as Real>::Mask, a: Self, b: Self) -> Self;
    /// Sine.
    fn sin(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
    /// Tangent.
    fn tan(self) -> Self;
    /// Arc tangent.
    fn atan(self) -> Self;
    /// Square root.
    fn sqrt(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// Exponential.
    fn exp(self) -> Self;
    /// Natural logarithm.
    fn ln(self) -> Self;
    /// Power with a real exponent of the same kind.
    fn powf(self, e: Self) -> Self;
    /// (sin x, cos x). Lanes compute both from one argument reduction.
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        (self.sin(), self.cos())
    }
    /// `cos(atan(x))`, computed as `1 / sqrt(1 + x^2)` (one square root instead of two
    /// transcendental calls; equal to within an ulp or two).
    #[inline(always)]
    fn cos_atan(self) -> Self {
        Self::c(1.0) / (self * self + 1.0).sqrt()
    }
}

/// Real numbers: one (`f64`) or several points at once ([`crate::lanes::F64x8`]). Code written
/// against this trait runs the same operations in every lane; the elementary functions differ
/// (the platform's libm for `f64`, [`crate::math`] for lanes), so the two agree within a few ulp.
pub trait Real: Scalar<Real = Self> + From<f64> {
    /// Result of a comparison.
    type Mask: Mask;
    /// Number of points.
    const LANES: usize;
    /// `self < o`, lane by lane (false for NaN).
    fn is_lt(self, o: Self) -> Self::Mask;
    /// `self <= o`.
    fn is_le(self, o: Self) -> Self::Mask;
    /// `self > o`.
    fn is_gt(self, o: Self) -> Self::Mask;
    /// `self >= o`.
    fn is_ge(self, o: Self) -> Self::Mask;
    /// `self == o`.
    fn is_eq(self, o: Self) -> Self::Mask;
    /// Cube root.
    fn cbrt(self) -> Self;
    /// Lane `i` (`i < LANES`).
    fn lane(self, i: usize) -> f64;
    /// Built lane by lane.
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self;
    /// A scalar function lane by lane (for what has no vector form).
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        Self::from_fn(|i| f(self.lane(i)))
    }
    /// Smaller of the two (MATLAB's `min` for non-NaN values).
    #[inline(always)]
    fn min_(self, o: Self) -> Self {
        Self::select(o.is_lt(self), o, self)
    }
    /// Larger of the two.
    #[inline(always)]
    fn max_(self, o: Self) -> Self {
        Self::select(o.is_gt(self), o, self)
    }
    /// MATLAB's `sign`: -1, 0 or 1 (0 for NaN).
    #[inline(always)]
    fn sign(self) -> Self {
        let z = Self::c(0.0);
        Self::select(self.is_gt(z), Self::c(1.0), Self::select(self.is_lt(z), Self::c(-1.0), z))
    }
    /// `sign` with 0 (and NaN) mapped to 1, as MFeval uses to protect divisions.
    #[inline(always)]
    fn sign_nz(self) -> Self {
        Self::select(self.is_lt(Self::c(0.0)), Self::c(-1.0), Self::c(1.0))
    }
    /// The square.
    #[inline(always)]
    fn sq(self) -> Self {
        self * self
    }
}

impl Scalar for f64 {
    type Real = f64;
    #[inline(always)]
    fn c(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn lift(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn seeded(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn re(self) -> f64 {
        self
    }
    #[inline(always)]
    fn select(m: bool, a: f64, b: f64) -> f64 {
        if m {
            a
        } else {
            b
        }
    }
    #[inline(always)]
    fn sin(self) -> Self {
        f64::sin(self)
    }
    #[inline(always)]
    fn cos(self) -> Self {
        f64::cos(self)
    }
    #[inline(always)]
    fn tan(self) -> Self {
        f64::tan(self)
    }
    #[inline(always)]
    fn atan(self) -> Self {
        f64::atan(self)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn exp(self) -> Self {
        f64::exp(self)
    }
    #[inline(always)]
    fn ln(self) -> Self {
        f64::ln(self)
    }
    #[inline(always)]
    fn powf(self, e: Self) -> Self {
        f64::powf(self, e)
    }
}

impl Real for f64 {
    type Mask = bool;
    const LANES: usize = 1;
    #[inline(always)]
    fn is_lt(self, o: f64) -> bool {
        self < o
    }
    #[inline(always)]
    fn is_le(self, o: f64) -> bool {
        self <= o
    }
    #[inline(always)]
    fn is_gt(self, o: f64) -> bool {
        self > o
    }
    #[inline(always)]
    fn is_ge(self, o: f64) -> bool {
        self >= o
    }
    #[inline(always)]
    fn is_eq(self, o: f64) -> bool {
        self == o
    }
    #[inline(always)]
    fn cbrt(self) -> f64 {
        f64::cbrt(self)
    }
    #[inline(always)]
    fn lane(self, _i: usize) -> f64 {
        self
    }
    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        f(0)
    }
}

/// A forward-mode dual number `v + d*eps`, `eps^2 = 0`, over one point or several.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dual<R = f64> {
    /// Value.
    pub v: R,
    /// Derivative.
    pub d: R,
}

impl<R: Real> Dual<R> {
    /// The independent variable at `v` (derivative 1).
    #[inline(always)]
    pub fn var(v: R) -> Self {
        Dual { v, d: R::c(1.0) }
    }
}

impl<R: Real> Add for Dual<R> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Dual {
            v: self.v + o.v,
            d: self.d + o.d,
        }
    }
}
impl<R: Real> Sub for Dual<R> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Dual {
            v: self.v - o.v,
            d: self.d - o.d,
        }
    }
}
impl<R: Real> Mul for Dual<R> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Dual {
            v: self.v * o.v,
            d: self.d * o.v + self.v * o.d,
        }
    }
}
impl<R: Real> Div for Dual<R> {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        // one division: (a/b)' = (a' - (a/b) b') / b
        let inv = R::c(1.0) / o.v;
        let v = self.v * inv;
        Dual {
            v,
            d: (self.d - v * o.d) * inv,
        }
    }
}
impl<R: Real> Neg for Dual<R> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Dual { v: -self.v, d: -self.d }
    }
}

macro_rules! dual_const_ops {
    ($t:ty, $d:ty, $($g:tt)*) => {
        impl<$($g)*> Add<$t> for Dual<$d> {
            type Output = Self;
            #[inline(always)]
            fn add(self, o: $t) -> Self {
                Dual { v: self.v + o, d: self.d }
            }
        }
        impl<$($g)*> Sub<$t> for Dual<$d> {
            type Output = Self;
            #[inline(always)]
            fn sub(self, o: $t) -> Self {
                Dual { v: self.v - o, d: self.d }
            }
        }
        impl<$($g)*> Mul<$t> for Dual<$d> {
            type Output = Self;
            #[inline(always)]
            fn mul(self, o: $t) -> Self {
                Dual {
                    v: self.v * o,
                    d: self.d * o,
                }
            }
        }
        impl<$($g)*> Div<$t> for Dual<$d> {
            type Output = Self;
            #[inline(always)]
            fn div(self, o: $t) -> Self {
                Dual {
                    v: self.v / o,
                    d: self.d / o,
                }
            }
        }
    };
}
dual_const_ops!(f64, R, R: Real);
// Dual<Lanes<N>> by Lanes<N> (Dual<f64> by f64 is the line above)
use crate::lanes::Lanes;
dual_const_ops!(Lanes<N>, Lanes<N>, const N: usize);

impl<R: Real> Scalar for Dual<R>
where
    Dual<R>: Add<R, Output = Self> + Sub<R, Output = Self> + Mul<R, Output = Self> + Div<R, Output = Self>,
{
    type Real = R;
    const DERIVATIVE: bool = true;
    #[inline(always)]
    fn c(v: f64) -> Self {
        Dual { v: R::c(v), d: R::c(0.0) }
    }
    #[inline(always)]
    fn lift(v: R) -> Self {
        Dual { v, d: R::c(0.0) }
    }
    #[inline(always)]
    fn seeded(v: f64) -> Self {
        Dual { v: R::c(v), d: R::c(1.0) }
    }
    #[inline(always)]
    fn re(self) -> R {
        self.v
    }
    #[inline(always)]
    fn select(m: R::Mask, a: Self, b: Self) -> Self {
        Dual {
            v: R::select(m, a.v, b.v),
            d: R::select(m, a.d, b.d),
        }
    }
    #[inline(always)]
    fn sin(self) -> Self {
        let (s, c) = self.v.sin_cos();
        Dual { v: s, d: self.d * c }
    }
    #[inline(always)]
    fn cos(self) -> Self {
        let (s, c) = self.v.sin_cos();
        Dual { v: c, d: -(self.d * s) }
    }
    #[inline(always)]
    fn tan(self) -> Self {
        let t = self.v.tan();
        Dual {
            v: t,
            d: self.d * (t * t + 1.0),
        }
    }
    #[inline(always)]
    fn atan(self) -> Self {
        Dual {
            v: self.v.atan(),
            d: self.d / (self.v * self.v + 1.0),
        }
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        let s = self.v.sqrt();
        Dual {
            v: s,
            d: self.d / (s * 2.0),
        }
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Self::select(self.v.is_lt(R::c(0.0)), -self, self)
    }
    #[inline(always)]
    fn exp(self) -> Self {
        let e = self.v.exp();
        Dual { v: e, d: self.d * e }
    }
    #[inline(always)]
    fn ln(self) -> Self {
        Dual {
            v: self.v.ln(),
            d: self.d / self.v,
        }
    }
    #[inline(always)]
    fn powf(self, e: Self) -> Self {
        // x^e = exp(e ln x); derivative e x^(e-1) x' + x^e ln(x) e', each part only where its
        // seed is non-zero (so that x <= 0 with a constant exponent stays finite)
        let zero = R::c(0.0);
        let v = self.v.powf(e.v);
        let base_seeded = !self.d.is_eq(zero);
        let exp_seeded = !e.d.is_eq(zero);
        let d_base = if base_seeded.any() {
            R::select(base_seeded, e.v * self.v.powf(e.v - 1.0) * self.d, zero)
        } else {
            zero
        };
        let d_exp = if exp_seeded.any() {
            R::select(exp_seeded, v * self.v.ln() * e.d, zero)
        } else {
            zero
        };
        Dual { v, d: d_base + d_exp }
    }
}

/// MATLAB's `sign`: -1, 0 or 1.
#[inline(always)]
pub fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// `sign` with 0 mapped to 1, as MFeval uses to protect divisions.
#[inline(always)]
pub fn sign_nz(x: f64) -> f64 {
    if x < 0.0 {
        -1.0
    } else {
        1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dual_derivatives_match_finite_differences() {
        let f = |x: Dual| {
            (x.tan() * 3.0 + x.atan()).sin() / (x * x + 1.0).sqrt() - x.cos().abs()
                + (x * 0.5).exp() * (x + 2.0).ln()
                + (x + 3.0).powf(x * 0.3)
        };
        let g = |x: f64| {
            ((x.tan() * 3.0 + x.atan()).sin()) / (x * x + 1.0).sqrt() - x.cos().abs()
                + (x * 0.5).exp() * (x + 2.0).ln()
                + (x + 3.0).powf(x * 0.3)
        };
        for x0 in [-0.7, -0.1, 0.3, 1.1] {
            let d = f(Dual::var(x0)).d;
            let h = 1e-6;
            let fd = (g(x0 + h) - g(x0 - h)) / (2.0 * h);
            assert!((d - fd).abs() < 1e-7, "{x0}: {d} vs {fd}");
        }
        assert_eq!(sign(0.0), 0.0);
        assert_eq!(sign_nz(0.0), 1.0);
        assert_eq!(sign(-2.0), -1.0);
    }
}
