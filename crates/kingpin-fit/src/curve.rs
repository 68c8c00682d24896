//! Per-sweep curve fits: a polynomial of chosen order (seed 001's polyfit, with its derivative
//! for the instantaneous cornering stiffness) and the basic Magic Formula curve
//! y = D sin(C atan(B u - E (B u - atan(B u)))) + Sv, u = x + Sh (Pacejka 2012, eq. 4.6).
//!
//! Starting values come from the data, not from the user: Sh and Sv from the crossing near zero
//! slip, D from the peak, B C D from the slope of the linear range, C from the curve type
//! (1.3 lateral, 1.65 longitudinal, the book's typical values), E = 0.

use crate::lm::{LevenbergMarquardt, LmReport};
use crate::problem::{ScalarProblem, ScalarResiduals};
use kingpin_num::scalar::Scalar;
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

/// A polynomial in x, evaluated on x scaled to about [-1, 1] for conditioning.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Poly {
    /// Coefficients of the scaled variable t = (x - shift) / scale, lowest order first.
    pub coeffs: Vec<f64>,
    /// Shift of x.
    pub shift: f64,
    /// Scale of x.
    pub scale: f64,
}

impl Poly {
    /// Least-squares fit of `order` (SVD, so that high orders stay stable).
    pub fn fit(x: &[f64], y: &[f64], order: usize) -> Option<Poly> {
        let n = x.len().min(y.len());
        if n <= order {
            return None;
        }
        let (lo, hi) = x
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
        let shift = 0.5 * (lo + hi);
        let scale = (0.5 * (hi - lo)).max(1e-300);
        let a = DMatrix::from_fn(n, order + 1, |i, j| ((x[i] - shift) / scale).powi(j as i32));
        let b = DVector::from_column_slice(&y[..n]);
        let c = a.svd(true, true).solve(&b, 1e-14).ok()?;
        Some(Poly {
            coeffs: c.iter().copied().collect(),
            shift,
            scale,
        })
    }

    /// Value at x.
    pub fn eval(&self, x: f64) -> f64 {
        let t = (x - self.shift) / self.scale;
        self.coeffs.iter().rev().fold(0.0, |acc, c| acc * t + c)
    }

    /// dy/dx at x.
    pub fn derivative(&self, x: f64) -> f64 {
        let t = (x - self.shift) / self.scale;
        let mut acc = 0.0;
        for (k, c) in self.coeffs.iter().enumerate().skip(1).rev() {
            acc = acc * t + k as f64 * c;
        }
        acc / self.scale
    }
}

/// Which kind of curve (for the starting shape factor).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum CurveKind {
    /// Fy or Mz against slip angle (C about 1.3).
    Lateral,
    /// Fx against slip ratio (C about 1.65).
    Longitudinal,
}

/// The basic Magic Formula curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MagicCurve {
    /// Stiffness factor.
    pub b: f64,
    /// Shape factor.
    pub c: f64,
    /// Peak factor.
    pub d: f64,
    /// Curvature factor.
    pub e: f64,
    /// Horizontal shift.
    pub sh: f64,
    /// Vertical shift.
    pub sv: f64,
}

fn magic<S: Scalar>(p: &[S], x: f64) -> S {
    let (b, c, d, e, sh, sv) = (p[0], p[1], p[2], p[3], p[4], p[5]);
    let u = b * (sh + x);
    d * (c * (u - e * (u - u.atan())).atan()).sin() + sv
}

impl MagicCurve {
    /// Value at x.
    pub fn eval(&self, x: f64) -> f64 {
        magic(&[self.b, self.c, self.d, self.e, self.sh, self.sv], x)
    }

    /// dy/dx at x (exact).
    pub fn derivative(&self, x: f64) -> f64 {
        let p = [self.b, self.c, self.d, self.e, self.sh, self.sv].map(kingpin_num::scalar::Dual::c);
        let xd = kingpin_num::scalar::Dual::var(x);
        // d/dx through u = B (Sh + x)
        let (b, c, d, e, sh, sv) = (p[0], p[1], p[2], p[3], p[4], p[5]);
        let u = b * (sh + xd);
        (d * (c * (u - e * (u - u.atan())).atan()).sin() + sv).d
    }
}

struct MagicFit<'a> {
    x: &'a [f64],
    y: &'a [f64],
}

impl ScalarResiduals for MagicFit<'_> {
    fn n_params(&self) -> usize {
        6
    }
    fn n_residuals(&self) -> usize {
        self.x.len()
    }
    fn residual<S: Scalar>(&self, p: &[S], i: usize) -> S {
        magic(p, self.x[i]) - self.y[i]
    }
}

/// Fit the basic Magic Formula curve to one sweep.
pub fn fit_magic(x: &[f64], y: &[f64], kind: CurveKind) -> Option<(MagicCurve, LmReport)> {
    let n = x.len().min(y.len());
    if n < 8 {
        return None;
    }
    let (x, y) = (&x[..n], &y[..n]);
    let xmax = x.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    // linear range: |x| within 15 % of the sweep's reach
    let near: Vec<usize> = (0..n).filter(|i| x[*i].abs() <= 0.15 * xmax).collect();
    let (slope, icpt) = if near.len() >= 3 {
        let p = Poly::fit(
            &near.iter().map(|i| x[*i]).collect::<Vec<_>>(),
            &near.iter().map(|i| y[*i]).collect::<Vec<_>>(),
            1,
        )?;
        (p.derivative(0.0), p.eval(0.0))
    } else {
        let p = Poly::fit(x, y, 1)?;
        (p.derivative(0.0), p.eval(0.0))
    };
    let c0 = match kind {
        CurveKind::Lateral => 1.3,
        CurveKind::Longitudinal => 1.65,
    };
    let d0 = y.iter().fold(0.0f64, |a, v| a.max((v - icpt).abs())).max(1e-9);
    let b0 = slope / (c0 * d0);
    let start = [b0, c0, d0, 0.0, 0.0, icpt];
    let big = f64::INFINITY;
    let lm = LevenbergMarquardt {
        lower: Some(vec![-big, 1e-3, 0.0, -10.0, -0.5 * xmax, -big]),
        upper: Some(vec![big, 2.5, big, 1.0, 0.5 * xmax, big]),
        // A starting-value and characteristics fit, not a reference problem: stop when the cost
        // moves by less than 1e-7 over 20 iterations; a sweep that is no Magic Formula curve
        // (e.g. drive/brake at large slip angle, C collapsing to its bound) gives up after 200
        // iterations and is reported as not converged (it was 2000: 0.6 s per such sweep).
        ftol: 1e-12,
        slow_progress: Some((20, 1e-7)),
        max_iterations: 200,
        ..Default::default()
    };
    let rep = lm.solve(&ScalarProblem(MagicFit { x, y }), &start);
    let p = &rep.params;
    Some((
        MagicCurve {
            b: p[0],
            c: p[1],
            d: p[2],
            e: p[3],
            sh: p[4],
            sv: p[5],
        },
        rep,
    ))
}

/// Goodness of fit.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Quality {
    /// Root-mean-square error.
    pub rmse: f64,
    /// RMSE divided by the peak |y|.
    pub nrmse: f64,
    /// Coefficient of determination.
    pub r2: f64,
}

/// Quality of predictions `f` against data `y`.
pub fn quality(y: &[f64], f: impl Fn(usize) -> f64) -> Quality {
    let n = y.len().max(1) as f64;
    let mean = y.iter().sum::<f64>() / n;
    let (mut sse, mut sst, mut peak) = (0.0, 0.0, 0.0f64);
    for (i, v) in y.iter().enumerate() {
        sse += (v - f(i)).powi(2);
        sst += (v - mean).powi(2);
        peak = peak.max(v.abs());
    }
    let rmse = (sse / n).sqrt();
    Quality {
        rmse,
        nrmse: rmse / peak.max(1e-300),
        r2: 1.0 - sse / sst.max(1e-300),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polynomial_fit_and_derivative_are_exact_on_polynomials() {
        let x: Vec<f64> = (0..50).map(|i| -0.2 + i as f64 * 0.008).collect();
        let y: Vec<f64> = x.iter().map(|x| 3.0 - 2.0 * x + 5.0 * x * x - 40.0 * x * x * x).collect();
        let p = Poly::fit(&x, &y, 3).unwrap();
        for xi in [-0.1, 0.0, 0.13] {
            assert!((p.eval(xi) - (3.0 - 2.0 * xi + 5.0 * xi * xi - 40.0 * xi * xi * xi)).abs() < 1e-10);
            assert!((p.derivative(xi) - (-2.0 + 10.0 * xi - 120.0 * xi * xi)).abs() < 1e-8);
        }
        assert!(Poly::fit(&x[..3], &y[..3], 3).is_none());
    }

    #[test]
    fn magic_curve_is_recovered() {
        let truth = MagicCurve {
            b: -8.0,
            c: 1.4,
            d: 3000.0,
            e: -0.5,
            sh: 0.004,
            sv: 40.0,
        };
        let x: Vec<f64> = (0..200).map(|i| -0.21 + i as f64 * 0.0021).collect();
        let y: Vec<f64> = x.iter().map(|v| truth.eval(*v)).collect();
        let (fit, rep) = fit_magic(&x, &y, CurveKind::Lateral).unwrap();
        assert!(rep.termination.converged(), "{:?}", rep.termination);
        for (a, b) in [
            (fit.b, truth.b),
            (fit.c, truth.c),
            (fit.d, truth.d),
            (fit.e, truth.e),
            (fit.sh, truth.sh),
            (fit.sv, truth.sv),
        ] {
            assert!((a - b).abs() <= 1e-6 * b.abs().max(1.0), "{a} vs {b}");
        }
        let h = 1e-7;
        let fd = (truth.eval(0.01 + h) - truth.eval(0.01 - h)) / (2.0 * h);
        assert!((fit.derivative(0.01) - fd).abs() < 1e-3 * fd.abs());
        let q = quality(&y, |i| fit.eval(x[i]));
        assert!(q.r2 > 0.999_999 && q.nrmse < 1e-8);
    }
}
