//! Several points at once: [`Lanes`] (`F64x16`, `F64x8`, `F64x4`), a [`Real`] whose operations
//! run lane by lane.
//!
//! Every operation is a loop over the lanes with no branches, so that, inlined into a kernel
//! compiled for a vector instruction set (AVX2, AVX-512), it becomes vector code; the elementary
//! functions are those of [`crate::math`], run lane by lane. A model written against
//! [`Real`] therefore evaluates N operating points in one pass, running in each lane the
//! operations of the one-point (`f64`) evaluation; the two differ only where the elementary
//! functions do (a few ulp, the one-point path using the platform's libm).
//!
//! ## What it is for, and not for
//! For batch evaluation of models on many points. It is not a general SIMD library: it has the
//! operations the tyre models need, and relies on the compiler's vectoriser rather than on
//! intrinsics (no `unsafe`).

use crate::math;
use crate::scalar::{Mask, Real, Scalar};
use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

/// `N` `f64` lanes.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(64))]
pub struct Lanes<const N: usize>(pub [f64; N]);

/// Sixteen lanes: two AVX-512 registers.
pub type F64x16 = Lanes<16>;
/// Eight lanes: one AVX-512 register, two AVX2 registers.
pub type F64x8 = Lanes<8>;
/// Four lanes: one AVX2 register.
pub type F64x4 = Lanes<4>;

/// `N` truth values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LaneMask<const N: usize>(pub [bool; N]);

/// Eight truth values.
pub type Mask8 = LaneMask<8>;

#[inline(always)]
fn build<const N: usize>(mut f: impl FnMut(usize) -> f64) -> Lanes<N> {
    let mut o = [0.0; N];
    for (i, v) in o.iter_mut().enumerate() {
        *v = f(i);
    }
    Lanes(o)
}

#[inline(always)]
fn build_mask<const N: usize>(mut f: impl FnMut(usize) -> bool) -> LaneMask<N> {
    let mut o = [false; N];
    for (i, v) in o.iter_mut().enumerate() {
        *v = f(i);
    }
    LaneMask(o)
}

impl<const N: usize> Lanes<N> {
    /// The same value in every lane.
    #[inline(always)]
    pub fn splat(v: f64) -> Self {
        Lanes([v; N])
    }

    /// Lanes where `ok` fails are recomputed with `slow` (the vector pass stays branch-free).
    #[inline(always)]
    fn patch(self, x: Lanes<N>, ok: impl Fn(f64) -> bool, slow: impl Fn(f64) -> f64) -> Self {
        let good: LaneMask<N> = build_mask(|i| ok(x.0[i]));
        patch_where(self, good, |i| slow(x.0[i]))
    }
}

/// `o` with lane `i` replaced by `slow(i)` where `good` fails.
///
/// From sixteen lanes on, the replacement is out of line and cold (inlined, it was compiled into
/// the fast path of the AVX-512 kernel too); for eight lanes (AVX2) the inlined loop is the
/// faster. `slow` stays a closure or function item, not a `fn` pointer, which was slower.
/// Figures in BENCHMARKS.md.
#[inline(always)]
fn patch_where<const N: usize>(o: Lanes<N>, good: LaneMask<N>, slow: impl Fn(usize) -> f64) -> Lanes<N> {
    if good.all() {
        o
    } else if N >= 16 {
        patched(o, good, slow)
    } else {
        replace(o, good, slow)
    }
}

/// [`patch_where`]'s cold path.
#[cold]
#[inline(never)]
fn patched<const N: usize>(o: Lanes<N>, good: LaneMask<N>, slow: impl Fn(usize) -> f64) -> Lanes<N> {
    replace(o, good, slow)
}

/// Lane `i` of `o` replaced by `slow(i)` where `good` fails, one lane at a time: the loop both
/// of [`patch_where`]'s paths run.
#[inline(always)]
fn replace<const N: usize>(mut o: Lanes<N>, good: LaneMask<N>, slow: impl Fn(usize) -> f64) -> Lanes<N> {
    for i in 0..N {
        if !good.0[i] {
            o.0[i] = slow(i);
        }
    }
    o
}

impl<const N: usize> From<f64> for Lanes<N> {
    #[inline(always)]
    fn from(v: f64) -> Self {
        Lanes::splat(v)
    }
}

impl<const N: usize> Mask for LaneMask<N> {
    #[inline(always)]
    fn any(self) -> bool {
        self.0.iter().fold(0u8, |a, &m| a | m as u8) != 0
    }
    #[inline(always)]
    fn all(self) -> bool {
        self.0.iter().fold(1u8, |a, &m| a & m as u8) != 0
    }
}

impl<const N: usize> BitAnd for LaneMask<N> {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        build_mask(|i| self.0[i] & o.0[i])
    }
}
impl<const N: usize> BitOr for LaneMask<N> {
    type Output = Self;
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        build_mask(|i| self.0[i] | o.0[i])
    }
}
impl<const N: usize> Not for LaneMask<N> {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        build_mask(|i| !self.0[i])
    }
}

macro_rules! lane_ops {
    ($tr:ident, $f:ident, $op:tt) => {
        impl<const N: usize> $tr for Lanes<N> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                build(|i| self.0[i] $op o.0[i])
            }
        }
        impl<const N: usize> $tr<f64> for Lanes<N> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: f64) -> Self {
                build(|i| self.0[i] $op o)
            }
        }
    };
}
lane_ops!(Add, add, +);
lane_ops!(Sub, sub, -);
lane_ops!(Mul, mul, *);

impl<const N: usize> Div for Lanes<N> {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        build(|i| self.0[i] / o.0[i])
    }
}

/// By a constant: times its reciprocal (within an ulp of the quotient). Divisions are the
/// kernels' bottleneck (the divider is not pipelined), and most divisors in the tyre models are
/// parameters (Fz0, V0, p0, ...).
impl<const N: usize> Div<f64> for Lanes<N> {
    type Output = Self;
    #[inline(always)]
    #[allow(clippy::suspicious_arithmetic_impl)] // the reciprocal is meant
    fn div(self, o: f64) -> Self {
        let r = 1.0 / o;
        build(|i| self.0[i] * r)
    }
}

impl<const N: usize> Neg for Lanes<N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        build(|i| -self.0[i])
    }
}

impl<const N: usize> Scalar for Lanes<N> {
    type Real = Lanes<N>;
    #[inline(always)]
    fn c(v: f64) -> Self {
        Lanes::splat(v)
    }
    #[inline(always)]
    fn lift(v: Self) -> Self {
        v
    }
    #[inline(always)]
    fn seeded(v: f64) -> Self {
        Lanes::splat(v)
    }
    #[inline(always)]
    fn re(self) -> Self {
        self
    }
    #[inline(always)]
    fn select(m: LaneMask<N>, a: Self, b: Self) -> Self {
        build(|i| if m.0[i] { a.0[i] } else { b.0[i] })
    }
    #[inline(always)]
    fn sin(self) -> Self {
        self.sin_cos().0
    }
    #[inline(always)]
    fn cos(self) -> Self {
        self.sin_cos().1
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (mut s, mut c) = ([0.0; N], [0.0; N]);
        for i in 0..N {
            (s[i], c[i]) = math::sincos_fast(self.0[i]);
        }
        (
            Lanes(s).patch(self, math::trig_ok, f64::sin),
            Lanes(c).patch(self, math::trig_ok, f64::cos),
        )
    }
    #[inline(always)]
    fn tan(self) -> Self {
        build(|i| math::tan_fast(self.0[i])).patch(self, math::trig_ok, f64::tan)
    }
    #[inline(always)]
    fn atan(self) -> Self {
        build(|i| math::atan_fast(self.0[i]))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        build(|i| self.0[i].sqrt())
    }
    #[inline(always)]
    fn abs(self) -> Self {
        build(|i| self.0[i].abs())
    }
    #[inline(always)]
    fn exp(self) -> Self {
        build(|i| math::exp_fast(self.0[i])).patch(self, math::exp_ok, f64::exp)
    }
    #[inline(always)]
    fn ln(self) -> Self {
        build(|i| math::ln_fast(self.0[i])).patch(self, math::ln_ok, f64::ln)
    }
    #[inline(always)]
    fn powf(self, e: Self) -> Self {
        // y ln x once, for the value and for the range check (math::pow_ok's condition)
        let t = build::<N>(|i| e.0[i] * math::ln_fast(self.0[i]));
        let o = build(|i| math::exp_fast(t.0[i]));
        let good: LaneMask<N> = build_mask(|i| math::ln_ok(self.0[i]) && math::exp_ok(t.0[i]));
        patch_where(o, good, |i| self.0[i].powf(e.0[i]))
    }
}

impl<const N: usize> Real for Lanes<N> {
    type Mask = LaneMask<N>;
    const LANES: usize = N;
    #[inline(always)]
    fn is_lt(self, o: Self) -> LaneMask<N> {
        build_mask(|i| self.0[i] < o.0[i])
    }
    #[inline(always)]
    fn is_le(self, o: Self) -> LaneMask<N> {
        build_mask(|i| self.0[i] <= o.0[i])
    }
    #[inline(always)]
    fn is_gt(self, o: Self) -> LaneMask<N> {
        build_mask(|i| self.0[i] > o.0[i])
    }
    #[inline(always)]
    fn is_ge(self, o: Self) -> LaneMask<N> {
        build_mask(|i| self.0[i] >= o.0[i])
    }
    #[inline(always)]
    fn is_eq(self, o: Self) -> LaneMask<N> {
        build_mask(|i| self.0[i] == o.0[i])
    }
    #[inline(always)]
    fn cbrt(self) -> Self {
        build(|i| math::cbrt_fast(self.0[i])).patch(self, math::ln_ok, f64::cbrt)
    }
    #[inline(always)]
    fn lane(self, i: usize) -> f64 {
        self.0[i]
    }
    #[inline(always)]
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self {
        build(f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scalar::Dual;

    /// Arguments with the awkward ones mixed in: zeros, signs, NaN, infinities, huge values.
    fn awkward() -> Vec<f64> {
        let mut v = vec![
            0.0,
            -0.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e300,
            -1e-300,
            5e-324,
            1e5,
            1.5e5,
            -709.5,
            710.0,
            f64::MIN_POSITIVE,
        ];
        for u in crate::math::tests::uniform(0x2545_f491_4f6c_dd1d, 4000) {
            v.push((u - 0.5) * 20.0);
            v.push((u - 0.3) * 2000.0);
        }
        while v.len() % 8 != 0 {
            v.push(0.25);
        }
        v
    }

    fn same(a: f64, b: f64) -> bool {
        a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
    }

    #[test]
    fn every_lane_gives_the_bits_of_the_scalar_functions() {
        lanes_against_scalars::<8>();
        lanes_against_scalars::<4>();
    }

    fn lanes_against_scalars<const N: usize>() {
        let xs = awkward();
        let f1 = |x: f64| -> [f64; 8] {
            [
                math::sin(x),
                math::cos(x),
                math::tan(x),
                math::atan(x),
                math::exp(x),
                math::ln(x),
                math::powf(x.abs(), 0.37 * x),
                Real::sign(x) + Real::sign_nz(x) * 10.0 + Scalar::cos_atan(x) + math::cbrt(x),
            ]
        };
        for chunk in xs.chunks(N) {
            let v = Lanes::<N>::from_fn(|i| chunk[i]);
            let got = [
                v.sin(),
                v.cos(),
                v.tan(),
                v.atan(),
                v.exp(),
                v.ln(),
                v.abs().powf(v * 0.37),
                v.sign() + v.sign_nz() * 10.0 + v.cos_atan() + v.cbrt(),
            ];
            for (i, &x) in chunk.iter().enumerate() {
                let want = f1(x);
                for k in 0..8 {
                    assert!(same(got[k].0[i], want[k]), "function {k} at {x}: {} vs {}", got[k].0[i], want[k]);
                }
            }
        }
    }

    #[test]
    fn dual_lanes_match_dual_scalars() {
        let xs: Vec<f64> = (0..64).map(|i| -1.3 + 0.05 * i as f64).collect();
        let f = |x: Dual<F64x8>| (x.tan() * 3.0 + x.atan()).sin() / (x * x + 1.0).sqrt() - x.cos().abs() + (x * 0.5).exp();
        let g = |x: Dual<f64>| (x.tan() * 3.0 + x.atan()).sin() / (x * x + 1.0).sqrt() - x.cos().abs() + (x * 0.5).exp();
        for chunk in xs.chunks(8) {
            let v = Dual::var(F64x8::from_fn(|i| chunk[i]));
            let r = f(v);
            for (i, &x) in chunk.iter().enumerate() {
                // the f64 dual uses libm, the lanes crate::math: a few ulp apart
                let s = g(Dual::var(x));
                let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1.0);
                assert!(
                    close(r.v.0[i], s.v) && close(r.d.0[i], s.d),
                    "{x}: {:?} vs {:?}",
                    (r.v.0[i], r.d.0[i]),
                    s
                );
            }
        }
        let m = F64x8::from_fn(|i| i as f64).is_gt(F64x8::splat(3.0));
        assert!(m.any() && !m.all() && (!m).any() && (m & !m) == LaneMask([false; 8]));
        assert_eq!((m | !m), LaneMask([true; 8]));
        let m4 = F64x4::from_fn(|i| i as f64).is_ge(F64x4::splat(0.0));
        assert!(m4.all() && !(!m4).any());
    }
}
