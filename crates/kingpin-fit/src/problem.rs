//! What is fitted.

use kingpin_num::scalar::{Dual, Scalar};
use rayon::prelude::*;

/// A least-squares problem: minimise 1/2 sum r_i(p)^2.
///
/// ## Requirements
/// * `residuals` and `jacobian` agree (the Jacobian is that of the residuals, exactly).
/// * Both are pure and `Sync`, so that the solver may call them from several threads.
pub trait Problem: Sync {
    /// Number of parameters n.
    fn n_params(&self) -> usize;
    /// Number of residuals m.
    fn n_residuals(&self) -> usize;
    /// Residuals at `p` into `out` (length m).
    fn residuals(&self, p: &[f64], out: &mut [f64]);
    /// Jacobian at `p` into `out`, row-major m x n: `out[i * n + j] = d r_i / d p_j`.
    fn jacobian(&self, p: &[f64], out: &mut [f64]);
}

/// A residual function written once over [`Scalar`]: `residual(p, i)` is r_i.
pub trait ScalarResiduals: Sync {
    /// Number of parameters.
    fn n_params(&self) -> usize;
    /// Number of residuals.
    fn n_residuals(&self) -> usize;
    /// Residual `i` at parameters `p`.
    fn residual<S: Scalar>(&self, p: &[S], i: usize) -> S;
}

/// A [`Problem`] from a [`ScalarResiduals`]: residuals with `f64`, the Jacobian with dual numbers
/// (one pass per parameter, exact to rounding), rows in parallel for large problems.
pub struct ScalarProblem<R>(pub R);

const PAR_MIN: usize = 2048;

impl<R: ScalarResiduals> Problem for ScalarProblem<R> {
    fn n_params(&self) -> usize {
        self.0.n_params()
    }
    fn n_residuals(&self) -> usize {
        self.0.n_residuals()
    }
    fn residuals(&self, p: &[f64], out: &mut [f64]) {
        let f = |(i, o): (usize, &mut f64)| *o = self.0.residual(p, i);
        if out.len() >= PAR_MIN {
            out.par_iter_mut().enumerate().with_min_len(512).for_each(f);
        } else {
            out.iter_mut().enumerate().for_each(f);
        }
    }
    fn jacobian(&self, p: &[f64], out: &mut [f64]) {
        let n = p.len();
        let row = |(i, r): (usize, &mut [f64])| {
            // One dual pass per parameter; the parameter vector lives on the stack for small n.
            let mut buf = [Dual { v: 0.0, d: 0.0 }; 32];
            let mut heap;
            let pd: &mut [Dual] = if n <= 32 {
                &mut buf[..n]
            } else {
                heap = vec![Dual { v: 0.0, d: 0.0 }; n];
                &mut heap[..]
            };
            for (k, v) in pd.iter_mut().zip(p) {
                *k = Dual { v: *v, d: 0.0 };
            }
            for j in 0..n {
                pd[j].d = 1.0;
                r[j] = self.0.residual(pd, i).d;
                pd[j].d = 0.0;
            }
        };
        if out.len() / n.max(1) >= PAR_MIN {
            out.par_chunks_mut(n).enumerate().with_min_len(256).for_each(row);
        } else {
            out.chunks_mut(n).enumerate().for_each(row);
        }
    }
}
