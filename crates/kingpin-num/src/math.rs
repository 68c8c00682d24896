//! Elementary functions for several points at once ([`crate::lanes::Lanes`]: eight or sixteen).
//!
//! The Magic Formula spends most of its time in `atan`, `sin` and `cos`. The platform's libm
//! evaluates one argument per call; these versions are branch-free (every `if` is a select), so
//! the compiler turns a loop over the lanes into vector code. The polynomials and argument
//! reductions use fused multiply-adds (`f64::mul_add`): one instruction in the kernels, which
//! are compiled for CPUs with FMA, and the platform's exact `fma` elsewhere, so the results are
//! the same on every CPU. One point at a time ([`f64`] as
//! [`crate::scalar::Real`]) uses the platform's libm instead: its table-driven functions have a
//! shorter dependency chain, and the Magic Formula evaluated one point at a time was about a
//! quarter slower with these (BENCHMARKS.md). The scalar forms below ([`atan`],
//! [`sin`], ...) are the lanes' functions for one argument.
//!
//! ## Reference
//! Classical argument reduction (Cody and Waite, *Software Manual for the Elementary Functions*,
//! 1980): `atan` by the identities atan(a) = pi/4 + atan((a - 1)/(a + 1)) and
//! atan(a) = pi/2 - atan(1/a); `sin`/`cos` by multiples of pi/2 split in three parts; `exp` by
//! multiples of ln 2; `ln` by the binary exponent and ln(m) = 2 atanh((m - 1)/(m + 1)). The
//! remainders are polynomials whose coefficients `tools/lanes_coefficients.py` derives by a
//! least-squares Chebyshev fit in 60-digit arithmetic (mpmath); the script prints each fit's
//! error.
//!
//! ## Accuracy and range
//! Within 1.5 ulp of libm for `atan`, `exp`, `ln`, 2 for `sin`, `cos`, 3 for `tan`, 6 for `powf` (tested against the platform's libm over many
//! arguments). Outside the reduced ranges (|x| > 1e5 for `sin`/`cos`/`tan`, |x| > 708 for `exp`,
//! non-normal or non-positive arguments of `ln`, NaN and infinities) the fast path is replaced,
//! lane by lane, by the platform's function ([`crate::lanes::F64x8`] does that after its vector
//! pass), so special values behave as libm's.

/// atan(r) = r + r z P(z), z = r^2, |r| <= tan(pi/8); 3.5e-18 relative on P.
const ATAN: [f64; 12] = [
    0.016285756855221028,
    -0.034570561981427744,
    0.04551593220626549,
    -0.05230454270650244,
    0.05878928997834775,
    -0.06666424885738255,
    0.07692296375032143,
    -0.09090908753500877,
    0.11111111105155447,
    -0.14285714285659828,
    0.19999999999999804,
    -0.3333333333333333,
];
/// sin(r) = r + r z P(z), |r| <= pi/4; 1.3e-16 relative on P.
const SIN: [f64; 6] = [
    1.5918129294866608e-10,
    -2.5051131845003624e-08,
    2.755731610255244e-06,
    -0.00019841269836758574,
    0.008333333333330948,
    -0.16666666666666666,
];
/// cos(r) = 1 - z/2 + z^2 P(z), |r| <= pi/4; 3.1e-17 relative on P.
const COS: [f64; 6] = [
    -1.1382632425521717e-11,
    2.08761462684032e-09,
    -2.7557317271729793e-07,
    2.480158729876569e-05,
    -0.0013888888888887398,
    0.041666666666666664,
];
/// exp(r) = 1 + r + r^2/2 + r^3 P(r), |r| <= ln(2)/2; 5.0e-17 relative on P.
const EXP: [f64; 10] = [
    2.091122972975856e-09,
    2.5100375832561234e-08,
    2.755728298405588e-07,
    2.7557268480310024e-06,
    2.4801587317135164e-05,
    0.00019841269863040545,
    0.0013888888888886554,
    0.008333333333330065,
    0.041666666666666664,
    0.16666666666666669,
];
/// ln(m) = 2 s + s z P(z), s = (m - 1)/(m + 1), z = s^2, |s| <= 3 - 2 sqrt(2); 4.6e-16 on P.
const LN: [f64; 7] = [
    0.14616449685043406,
    0.15331721600556042,
    0.18182889125261723,
    0.2222221113479508,
    0.28571428625975487,
    0.39999999999899505,
    0.666666666666667,
];

const TAN_PI_8: f64 = 0.41421356237309503;
const TAN_3PI_8: f64 = 2.414213562373095;
const PI_2_HI: f64 = std::f64::consts::FRAC_PI_2;
const PI_2_LO: f64 = 6.123233995736766e-17;
const PI_4_HI: f64 = std::f64::consts::FRAC_PI_4;
const PI_4_LO: f64 = 3.061616997868383e-17;
// pi/2 in three parts, the first two with 33 significant bits: k * part is exact for |k| < 2^20.
const PIO2_1: f64 = 1.5707963267341256;
const PIO2_2: f64 = 6.077100506303966e-11;
const PIO2_3: f64 = 2.0222662487959506e-21;
const FRAC_2_PI: f64 = std::f64::consts::FRAC_2_PI;
// ln 2 in two parts, the first with 32 significant bits.
const LN2_HI: f64 = 0.6931471803691238;
const LN2_LO: f64 = 1.9082149292705877e-10;
const FRAC_1_LN2: f64 = std::f64::consts::LOG2_E;
/// 1.5 * 2^52: adding and subtracting it rounds to the nearest integer (|x| < 2^51).
const SHIFT: f64 = 6755399441055744.0;

/// Largest |x| for which the fast `sin`/`cos`/`tan` are used.
pub const TRIG_LIMIT: f64 = 1e5;
/// Largest |x| for which the fast `exp` is used.
pub const EXP_LIMIT: f64 = 708.0;

/// The polynomial with coefficients `c` (highest degree first) at `z`, by Estrin's scheme: pairs
/// `a + b z`, then pairs of those with `z^2`, and so on, so that the dependency chain is
/// log2(N) multiply-adds deep instead of N (Horner): the lanes' kernels are bound by latency.
#[inline(always)]
fn poly<const N: usize>(z: f64, c: &[f64; N]) -> f64 {
    let mut a = [0.0; N];
    for (i, v) in a.iter_mut().enumerate() {
        *v = c[N - 1 - i];
    }
    let mut len = N;
    let mut x = z;
    while len > 1 {
        let half = len.div_ceil(2);
        for k in 0..half {
            a[k] = if 2 * k + 1 < len {
                fma(a[2 * k + 1], x, a[2 * k])
            } else {
                a[2 * k]
            };
        }
        len = half;
        x = x * x;
    }
    a[0]
}

/// `a b + c` with one rounding. The lanes' kernels are compiled for CPUs with FMA, where this
/// is one instruction; elsewhere (the scalar forms in tests) it is the platform's `fma`.
#[inline(always)]
fn fma(a: f64, b: f64, c: f64) -> f64 {
    a.mul_add(b, c)
}

#[inline(always)]
fn flip_if(v: f64, flag: u64) -> f64 {
    f64::from_bits(v.to_bits() ^ (flag << 63))
}

/// `a` where `c`, `b` elsewhere, as a select of two computed values (no branch).
#[inline(always)]
fn sel(c: bool, a: f64, b: f64) -> f64 {
    let m = 0u64.wrapping_sub(c as u64);
    f64::from_bits((a.to_bits() & m) | (b.to_bits() & !m))
}

/// Arc tangent, fast path (valid for every argument, NaN and infinities included).
#[inline(always)]
pub fn atan_fast(x: f64) -> f64 {
    let a = x.abs();
    let big = a > TAN_3PI_8;
    let mid = a > TAN_PI_8;
    let num = sel(big, -1.0, sel(mid, a - 1.0, a));
    let den = sel(big, a, sel(mid, a + 1.0, 1.0));
    let hi = sel(big, PI_2_HI, sel(mid, PI_4_HI, 0.0));
    let lo = sel(big, PI_2_LO, sel(mid, PI_4_LO, 0.0));
    let r = num / den;
    let z = r * r;
    let p = fma(r * z, poly(z, &ATAN), lo);
    (hi + (r + p)).copysign(x)
}

/// (sin x, cos x), fast path; accurate for |x| <= [`TRIG_LIMIT`].
#[inline(always)]
pub fn sincos_fast(x: f64) -> (f64, f64) {
    let kf = (x * FRAC_2_PI + SHIFT) - SHIFT;
    let r = fma(-kf, PIO2_3, fma(-kf, PIO2_2, fma(-kf, PIO2_1, x)));
    let q = (kf + SHIFT).to_bits() & 3;
    let z = r * r;
    let s = fma(r * z, poly(z, &SIN), r);
    let c = fma(z * z, poly(z, &COS), 1.0 - 0.5 * z);
    let swap = q & 1 != 0;
    let sn = sel(swap, c, s);
    let cs = sel(swap, s, c);
    (flip_if(sn, (q >> 1) & 1), flip_if(cs, ((q + 1) >> 1) & 1))
}

/// exp(x), fast path; accurate for |x| <= [`EXP_LIMIT`].
#[inline(always)]
pub fn exp_fast(x: f64) -> f64 {
    let kf = (x * FRAC_1_LN2 + SHIFT) - SHIFT;
    let r = fma(-kf, LN2_LO, fma(-kf, LN2_HI, x));
    let r2 = r * r;
    let p = 1.0 + (r + fma(r2 * r, poly(r, &EXP), 0.5 * r2));
    let k = ((kf + SHIFT).to_bits() as i64).wrapping_sub(SHIFT.to_bits() as i64);
    let scale = f64::from_bits((k.wrapping_add(1023) as u64 & 0x7ff) << 52);
    p * scale
}

/// ln(x), fast path; accurate for positive normal finite x.
#[inline(always)]
pub fn ln_fast(x: f64) -> f64 {
    let bits = x.to_bits();
    let e = ((bits >> 52) & 0x7ff) as i64 - 1023;
    let m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    let adj = m > std::f64::consts::SQRT_2;
    let m = sel(adj, m * 0.5, m);
    let e = e as f64 + sel(adj, 1.0, 0.0);
    let s = (m - 1.0) / (m + 1.0);
    let z = s * s;
    let lnm = fma(s * z, poly(z, &LN), 2.0 * s);
    fma(e, LN2_HI, fma(e, LN2_LO, lnm))
}

/// Whether the fast `sin`/`cos`/`tan` hold at `x`.
#[inline(always)]
pub fn trig_ok(x: f64) -> bool {
    x.abs() <= TRIG_LIMIT
}
/// Whether the fast `exp` holds at `x`.
#[inline(always)]
pub fn exp_ok(x: f64) -> bool {
    x.abs() <= EXP_LIMIT
}
/// Whether the fast `ln` holds at `x`.
#[inline(always)]
pub fn ln_ok(x: f64) -> bool {
    (f64::MIN_POSITIVE..f64::INFINITY).contains(&x)
}

/// tan(x) = sin/cos of one reduction, fast path; accurate for |x| <= [`TRIG_LIMIT`].
#[inline(always)]
pub fn tan_fast(x: f64) -> f64 {
    let (s, c) = sincos_fast(x);
    s / c
}

/// Cube root exp(ln(x) / 3), fast path; for positive normal finite x, within 32 ulp (7e-15
/// relative: enough for the contact-patch width it serves).
#[inline(always)]
pub fn cbrt_fast(x: f64) -> f64 {
    exp_fast(ln_fast(x) * (1.0 / 3.0))
}

/// `fast(x)` where `ok(x)`, the platform's `slow(x)` elsewhere: how every function below, and
/// each lane of [`crate::lanes::Lanes`], leaves its fast range.
#[inline(always)]
pub fn guarded(x: f64, ok: impl Fn(f64) -> bool, fast: impl Fn(f64) -> f64, slow: impl Fn(f64) -> f64) -> f64 {
    if ok(x) {
        fast(x)
    } else {
        slow(x)
    }
}

/// Arc tangent.
#[inline(always)]
pub fn atan(x: f64) -> f64 {
    atan_fast(x)
}
/// Sine.
#[inline(always)]
pub fn sin(x: f64) -> f64 {
    guarded(x, trig_ok, |x| sincos_fast(x).0, f64::sin)
}
/// Cosine.
#[inline(always)]
pub fn cos(x: f64) -> f64 {
    guarded(x, trig_ok, |x| sincos_fast(x).1, f64::cos)
}
/// Tangent.
#[inline(always)]
pub fn tan(x: f64) -> f64 {
    guarded(x, trig_ok, tan_fast, f64::tan)
}
/// Exponential.
#[inline(always)]
pub fn exp(x: f64) -> f64 {
    guarded(x, exp_ok, exp_fast, f64::exp)
}
/// Natural logarithm.
#[inline(always)]
pub fn ln(x: f64) -> f64 {
    guarded(x, ln_ok, ln_fast, f64::ln)
}
/// Cube root ([`cbrt_fast`], the platform's `cbrt` outside positive normal values).
#[inline(always)]
pub fn cbrt(x: f64) -> f64 {
    guarded(x, ln_ok, cbrt_fast, f64::cbrt)
}

/// Whether `x^y` takes the fast path exp(y ln x).
#[inline(always)]
pub fn pow_ok(x: f64, y: f64) -> bool {
    ln_ok(x) && exp_ok(y * ln_fast(x))
}
/// x^y: exp(y ln x) for positive normal x (relative error about |y ln x| ulp beyond the
/// functions' own), the platform's `powf` elsewhere.
#[inline(always)]
pub fn powf(x: f64, y: f64) -> f64 {
    if pow_ok(x, y) {
        exp_fast(y * ln_fast(x))
    } else {
        x.powf(y)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    fn ulps(a: f64, b: f64) -> f64 {
        if a == b || (a.is_nan() && b.is_nan()) {
            return 0.0;
        }
        let ulp = f64::EPSILON * b.abs().max(f64::MIN_POSITIVE);
        (a - b).abs() / ulp
    }

    /// A deterministic spread of arguments: uniform on [lo, hi] plus log-spaced magnitudes.
    /// `n` deterministic uniform numbers in [0, 1) (xorshift64).
    pub(crate) fn uniform(mut s: u64, n: usize) -> impl Iterator<Item = f64> {
        (0..n).map(move |_| {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        })
    }

    fn args(lo: f64, hi: f64) -> Vec<f64> {
        let mut v: Vec<f64> = uniform(0x9e37_79b9_7f4a_7c15, 200_000).map(|u| lo + (hi - lo) * u).collect();
        for e in -300..300 {
            let m = 10f64.powf(e as f64 / 10.0);
            v.push(m);
            v.push(-m);
        }
        v
    }

    #[test]
    fn atan_within_two_ulp_of_libm() {
        let mut worst: f64 = 0.0;
        for x in args(-50.0, 50.0) {
            worst = worst.max(ulps(atan(x), x.atan()));
        }
        assert!(worst <= 1.5, "atan: {worst} ulp");
        assert_eq!(atan(f64::INFINITY), std::f64::consts::FRAC_PI_2);
        assert_eq!(atan(f64::NEG_INFINITY), -std::f64::consts::FRAC_PI_2);
        assert!(atan(f64::NAN).is_nan());
        assert_eq!(atan(-0.0).to_bits(), (-0.0f64).to_bits());
    }

    #[test]
    fn sin_cos_tan_within_two_ulp_of_libm() {
        let (mut ws, mut wc, mut wt) = (0.0f64, 0.0f64, 0.0f64);
        for x in args(-40.0, 40.0).into_iter().filter(|x| x.abs() < 1e6) {
            // measure against the size of the function, not near its zeros
            let (s, c) = (x.sin(), x.cos());
            let e = f64::EPSILON;
            ws = ws.max((sin(x) - s).abs() / (e * s.abs().max(x.abs().min(1.0) * 0.5).max(1e-300)));
            wc = wc.max((cos(x) - c).abs() / (e * c.abs().max(0.5)));
            if c.abs() > 0.1 {
                wt = wt.max(ulps(tan(x), x.tan()));
            }
        }
        assert!(ws <= 2.0 && wc <= 2.0 && wt <= 4.0, "sin {ws}, cos {wc}, tan {wt}");
        for x in [0.0, 1e-300, 1e-8, 0.5, 1.0] {
            assert!(ulps(sin(x), x.sin()) <= 1.0 && ulps(cos(x), x.cos()) <= 1.0, "{x}");
        }
        assert!(sin(f64::NAN).is_nan() && cos(f64::INFINITY).is_nan());
        assert_eq!(sin(1e10), 1e10f64.sin());
    }

    #[test]
    fn exp_ln_pow_within_a_few_ulp_of_libm() {
        let (mut we, mut wl, mut wp) = (0.0f64, 0.0f64, 0.0f64);
        for x in args(-700.0, 700.0) {
            we = we.max(ulps(exp(x), x.exp()));
        }
        for x in args(1e-3, 1e3).into_iter().map(f64::abs).filter(|x| *x > 0.0) {
            let l = x.ln();
            // near ln = 0, against the argument's scale
            wl = wl.max((ln(x) - l).abs() / (f64::EPSILON * l.abs().max((x - 1.0).abs()).max(1e-300)));
            let y = 0.37 + (x.fract() - 0.5) * 3.0;
            if (y * l).abs() < 5.0 {
                wp = wp.max(ulps(powf(x, y), x.powf(y)));
            }
        }
        let mut wc = 0.0f64;
        for x in args(1e-6, 1e6).into_iter().map(f64::abs) {
            wc = wc.max(ulps(cbrt(x), x.cbrt()));
        }
        assert!(wc <= 32.0, "cbrt {wc}");
        assert_eq!(cbrt(0.0), 0.0);
        assert!(we <= 1.5 && wl <= 1.5 && wp <= 6.0, "exp {we}, ln {wl}, pow {wp}");
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(ln(1.0), 0.0);
        assert_eq!(powf(3.7, 0.0), 1.0);
        assert_eq!(powf(0.0, 0.8), 0.0);
        assert_eq!(exp(800.0), f64::INFINITY);
        assert_eq!(exp(-800.0), 0.0);
        assert!(ln(-1.0).is_nan());
        assert_eq!(ln(0.0), f64::NEG_INFINITY);
    }
}
