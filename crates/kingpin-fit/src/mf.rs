//! Staged Magic Formula fits: pure lateral force Fy0, pure aligning moment Mz0 (pneumatic trail
//! and residual torque, with the fitted Fy0 held), pure longitudinal force Fx0 (nominal, then
//! load, camber, pressure), and the combined-slip weightings of Fx (Gxa, 4.E50 - 4.E57) and Fy
//! (Gyk and SVyk, 4.E58 - 4.E67) on the slip-ratio sweeps at all slip angles, with the pure-slip
//! coefficients held (nominal, load, camber; MF 6.x has no pressure terms there), and the
//! overturning moment Mx (Draft (49) as MFeval, QSX1..QSX14, PPMX1) on the fitted Fy0 and the
//! rolling resistance moment My (Paper (A48), QSY1..QSY8) on the fitted Fx0, and the combined
//! aligning moment Mz (4.E71 - 4.E78): the arm s of Fx (Paper (A56), SSZ1..SSZ4) on the
//! slip-ratio sweeps, with the fitted trail, residual torque and combined forces held. A
//! family's stages use every 2nd sample, thinned to at most [`MAX_SAMPLES`].
//!
//! Each stage fits a few coefficients on the data that excites them (segments from the data
//! layer, warm-up sweeps excluded), starting from the previous stage; the first stage starts
//! from the per-sweep curve fit at the nominal condition (C, D, E, B C D, shifts), not from the
//! user. Residuals and the exact Jacobian come from `MagicFormula::pure_force`, i.e. the same
//! equations the engine evaluates.
//!
//! The Mz0 stages start from the zero-slip trail t0 = -Mz/Fy (least squares over the nominal
//! sweep's |alpha| < 2 deg, giving QDZ1 = t0/R0) and typical trail shape values (QBZ1 = 10,
//! QCZ1 = 1.2, QEZ1 = -1), no residual torque; QBZ9 stays at the template's value.
//!
//! Shape constraint: the curvature factor E (Ey of 4.E24, Ex of 4.E14, the trail's Et of 4.E44)
//! must stay <= 1, which the model otherwise enforces by clipping (and a clipped E has no
//! gradient, so an unconstrained fit drifts past 1). Each stage adds hinge residuals `0.3 peak max(0, E - 0.99)` at five loads
//! (0.8x the lowest to 1.2x the highest sampled), five cambers and three pressures over the
//! stage's data, both slip signs. The solver's cost, RSS and standard errors include these rows
//! (zero when the constraint is inactive); the stage's [`Quality`] is on the data alone. Without
//! it the fit of the shared synthetic cornering run sat in a worse basin (BENCHMARKS.md).
//!
//! Stages stop at a relative cost change of 1e-10, or when the cost fell by less than 0.1 % over
//! 25 iterations ([`crate::lm::Termination::SlowProgress`]): camber and pressure stages can crawl
//! along a curved valley of strongly correlated coefficients.

use crate::curve::{quality, Quality};
use crate::lm::{LevenbergMarquardt, LmReport};
use crate::problem::Problem;

use crate::sweep::SweepFit;
use kingpin_data::segment::{Kind, Segmentation, Swept};
use kingpin_data::{Run, Signal};
use kingpin_mf::{MagicFormula, MfOptions, MfVersion, ParamId, PureForce};
use kingpin_tire::OperatingPoint;
use rayon::prelude::*;
use serde::Serialize;

/// One measured point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Operating point (measured).
    pub op: OperatingPoint,
    /// Measured force.
    pub y: f64,
}

/// What one stage did.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StageReport {
    /// Stage name.
    pub name: String,
    /// Samples used.
    pub samples: usize,
    /// Fitted coefficients with their standard errors.
    pub params: Vec<(String, f64, f64)>,
    /// Coefficients the stage's data cannot identify (kept at their start values).
    pub unidentifiable: Vec<String>,
    /// Solver report.
    pub solver: LmReport,
    /// Quality on the stage's data.
    pub quality: Quality,
    /// Quality of the model after this stage on the held-out sweeps the stage would have used
    /// (with [`fit_pure_holdout`]; None otherwise or when none were held out).
    pub holdout: Option<Quality>,
    /// Held-out samples behind `holdout`.
    pub holdout_samples: usize,
    /// Start points tried (see [`fit_stage_multistart`]).
    pub starts: usize,
    /// Which start gave the kept solution (0: the staged start itself).
    pub best_start: usize,
}

struct Stage<'a> {
    base: &'a MagicFormula,
    ids: &'a [ParamId],
    which: PureForce,
    data: &'a [Sample],
    opts: MfOptions,
    /// Points where the curvature factor must stay <= 1 (both signs of slip), and the weight of
    /// the hinge residual w max(0, E - 1 + margin).
    shape: &'a [OperatingPoint],
    shape_weight: f64,
}

const E_MARGIN: f64 = 0.01;

/// Start points of a family's first stage in [`fit_pure`] and `kingpin fit`.
pub const DEFAULT_STARTS: usize = 4;

/// Most samples a family's stages are fitted on (see [`fit_pure_with`]).
pub const MAX_SAMPLES: usize = 10_000;

impl Stage<'_> {
    fn model(&self, p: &[f64]) -> MagicFormula {
        let mut m = self.base.clone();
        for (id, v) in self.ids.iter().zip(p) {
            m.params.set_by_id(*id, *v);
        }
        m
    }
}

impl Problem for Stage<'_> {
    fn n_params(&self) -> usize {
        self.ids.len()
    }
    fn n_residuals(&self) -> usize {
        self.data.len() + self.shape.len()
    }
    fn residuals(&self, p: &[f64], out: &mut [f64]) {
        let m = self.model(p);
        let (data_out, shape_out) = out.split_at_mut(self.data.len());
        data_out
            .par_iter_mut()
            .zip(self.data.par_iter())
            .with_min_len(256)
            .for_each(|(o, s)| {
                *o = m.pure_force(self.which, &s.op, &self.opts, None).0 - s.y;
            });
        for (o, op) in shape_out.iter_mut().zip(self.shape) {
            let (e, _) = m.pure_curvature(self.which, op, None);
            *o = self.shape_weight * (e - 1.0 + E_MARGIN).max(0.0);
        }
    }
    fn jacobian(&self, p: &[f64], out: &mut [f64]) {
        let m = self.model(p);
        let n = self.ids.len();
        let (data_out, shape_out) = out.split_at_mut(self.data.len() * n);
        data_out
            .par_chunks_mut(n)
            .zip(self.data.par_iter())
            .with_min_len(64)
            .for_each(|(row, s)| {
                m.pure_force_gradient(self.which, &s.op, &self.opts, self.ids, row);
            });
        for (row, op) in shape_out.chunks_mut(n).zip(self.shape) {
            let (e, _) = m.pure_curvature(self.which, op, None);
            for (r, id) in row.iter_mut().zip(self.ids) {
                *r = if e - 1.0 + E_MARGIN > 0.0 {
                    self.shape_weight * m.pure_curvature(self.which, op, Some(*id)).1
                } else {
                    0.0
                };
            }
        }
    }
}

/// Fit `ids` of `mf` to `data`; the model is updated in place. Bounds keep shape factors sane.
pub fn fit_stage(mf: &mut MagicFormula, name: &str, which: PureForce, ids: &[ParamId], data: &[Sample]) -> StageReport {
    fit_stage_multistart(mf, name, which, ids, data, 1, 0)
}

/// [`fit_stage`] from `starts` start points: the current coefficients and `starts - 1` seeded
/// perturbations of them (each coefficient scaled by a factor in [0.5, 1.5], or moved by up to
/// 0.01 when it is 0, then put inside its bounds); the solution of least cost is kept. A guard
/// against local minima for the first stage of a family, whose start comes from one sweep.
pub fn fit_stage_multistart(
    mf: &mut MagicFormula,
    name: &str,
    which: PureForce,
    ids: &[ParamId],
    data: &[Sample],
    starts: usize,
    seed: u64,
) -> StageReport {
    let opts = MfOptions {
        combined: false,
        limits: true,
        ..MfOptions::default()
    };
    let x0: Vec<f64> = ids.iter().map(|id| mf.params.by_id(*id)).collect();
    let bounds: Vec<(f64, f64)> = ids
        .iter()
        .map(|id| match id {
            ParamId::PCY1 | ParamId::PCX1 => (0.3, 3.0),
            ParamId::PDY1 | ParamId::PDX1 => (0.05, 10.0),
            ParamId::PKY2 => (0.05, 20.0),
            ParamId::PKY4 => (0.5, 4.0),
            ParamId::QCZ1 | ParamId::RCX1 | ParamId::RCY1 => (0.3, 3.0),
            ParamId::QBZ1 => (0.1, 100.0),
            // Combined slip: physical ranges (a weighting stiffer than 100 per unit slip, or an
            // SVyk sine that switches like a step, only fits noise; the kappa-induced SVyk group
            // is weakly excited by test data and wanders without them).
            ParamId::RBX1 | ParamId::RBY1 => (0.5, 100.0),
            ParamId::RBX2 | ParamId::RBY2 => (-100.0, 100.0),
            ParamId::RBY4 | ParamId::RBX3 => (-100.0, 100.0),
            ParamId::RVY4 => (-200.0, 200.0),
            ParamId::RVY5 => (0.0, 3.0),
            ParamId::RVY6 => (-100.0, 100.0),
            _ => (f64::NEG_INFINITY, f64::INFINITY),
        })
        .collect();
    let lm = LevenbergMarquardt {
        lower: Some(bounds.iter().map(|b| b.0).collect()),
        upper: Some(bounds.iter().map(|b| b.1).collect()),
        max_iterations: 300,
        // Relative cost changes below 1e-10 are far below what test data can tell apart. The
        // camber and pressure stages can crawl along a long curved valley (strongly correlated
        // coefficients): 0.1 % of cost over 25 iterations is practical convergence.
        ftol: 1e-10,
        slow_progress: Some((25, 1e-3)),
        ..Default::default()
    };
    // Shape constraint E <= 1 over the data's load, camber and pressure range, both slip signs.
    let shape = shape_grid(data, which);
    let peak = data.iter().fold(0.0f64, |a, s| a.max(s.y.abs()));
    let shape_weight = 0.3 * peak;
    let stage = Stage {
        base: mf,
        ids,
        which,
        data,
        opts,
        shape: &shape,
        shape_weight,
    };
    let mut rep = lm.solve(&stage, &x0);
    let mut best_start = 0;
    for k in 1..starts.max(1) {
        let xk: Vec<f64> = x0
            .iter()
            .zip(&bounds)
            .enumerate()
            .map(|(j, (v, (lo, hi)))| {
                let u = (splitmix64(seed ^ ((k as u64) << 32) ^ j as u64) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
                let x = if v.abs() > 1e-9 { v * (1.0 + 0.5 * u) } else { 0.01 * u };
                x.clamp(*lo, *hi)
            })
            .collect();
        let r = lm.solve(&stage, &xk);
        if r.cost.is_finite() && r.cost < rep.cost {
            rep = r;
            best_start = k;
        }
    }
    // unidentifiable coefficients keep their start values
    let mut p = rep.params.clone();
    for j in &rep.unidentifiable {
        p[*j] = x0[*j];
    }
    let fitted = stage.model(&p);
    let q = quality(&data.iter().map(|s| s.y).collect::<Vec<_>>(), |i| {
        fitted.pure_force(which, &data[i].op, &opts, None).0
    });
    *mf = fitted;
    StageReport {
        name: name.to_string(),
        samples: data.len(),
        params: ids
            .iter()
            .zip(&p)
            .zip(&rep.std_errors)
            .map(|((id, v), se)| (id.key().to_string(), *v, *se))
            .collect(),
        unidentifiable: rep.unidentifiable.iter().map(|j| ids[*j].key().to_string()).collect(),
        solver: rep,
        quality: q,
        holdout: None,
        holdout_samples: 0,
        starts: starts.max(1),
        best_start,
    }
}

/// Five cambers over the data's camber range and its pressure corners and middle, at five loads from
/// 0.8x the lowest to 1.2x the highest sampled load, at both signs of small slip: where the
/// curvature factor is checked.
fn shape_grid(data: &[Sample], which: PureForce) -> Vec<OperatingPoint> {
    let span = |f: &dyn Fn(&Sample) -> f64| {
        data.iter()
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)))
    };
    let (fz0, fz1) = span(&|s| s.op.fz);
    let (g0, g1) = span(&|s| s.op.gamma);
    let (p0, p1) = span(&|s| s.op.p);
    let vx = data.first().map_or(10.0, |s| s.op.vx);
    let mut out = Vec::new();
    // (Mx and My have no curvature factor: no constraint points, no wasted evaluations)
    if !fz0.is_finite() || matches!(which, PureForce::Mx | PureForce::My | PureForce::Mz) {
        return out;
    }
    // loads 20 % beyond the sampled range: raw data (and so FZMIN/FZMAX) reaches further
    for fz in (0..5).map(|i| 0.8 * fz0 + (1.2 * fz1 - 0.8 * fz0) * i as f64 / 4.0) {
        for gamma in (0..5).map(|i| g0 + (g1 - g0) * i as f64 / 4.0) {
            for p in [p0, 0.5 * (p0 + p1), p1] {
                for sgn in [-1.0, 1.0] {
                    let (kappa, alpha) = match which {
                        PureForce::Fy0 | PureForce::Mz0 | PureForce::Mx => (0.0, 0.05 * sgn),
                        PureForce::Fx0 | PureForce::My => (0.05 * sgn, 0.0),
                        PureForce::Fx | PureForce::Fy | PureForce::Mz => (0.05 * sgn, 0.05 * sgn),
                    };
                    out.push(OperatingPoint {
                        fz,
                        kappa,
                        alpha,
                        gamma,
                        phit: 0.0,
                        vx,
                        p,
                    });
                }
            }
        }
    }
    out
}

/// The samples of a run for a pure-slip stage: every `step`-th sample of the non-warm-up
/// slip-angle sweeps (Fy0 and Mz0, slip ratio set to 0), of the slip-ratio sweeps at zero slip
/// angle (Fx0; within 0.5 deg), or of all slip-ratio sweeps (combined Fx and Fy).
pub fn pure_samples(run: &Run, seg: &Segmentation, which: PureForce, step: usize) -> Vec<(usize, Sample)> {
    let (swept, signal) = match which {
        PureForce::Fy0 => (Swept::SlipAngle, Signal::Fy),
        PureForce::Fx0 => (Swept::SlipRatio, Signal::Fx),
        PureForce::Mz0 => (Swept::SlipAngle, Signal::Mz),
        PureForce::Fx => (Swept::SlipRatio, Signal::Fx),
        PureForce::Fy => (Swept::SlipRatio, Signal::Fy),
        PureForce::Mx => (Swept::SlipAngle, Signal::Mx),
        PureForce::My => (Swept::SlipRatio, Signal::My),
        PureForce::Mz => (Swept::SlipRatio, Signal::Mz),
    };
    let Some(y) = run.signal(signal) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for (k, s) in seg.segments.iter().enumerate() {
        if !s.kind.fitted() || s.swept != swept {
            continue;
        }
        if matches!(which, PureForce::Fx0 | PureForce::My) && s.fixed_slip.abs() > 0.5f64.to_radians() {
            continue;
        }
        for i in (s.start..s.end).step_by(step.max(1)) {
            let mut op = run.operating_point(i);
            match which {
                PureForce::Fy0 | PureForce::Mz0 | PureForce::Mx => op.kappa = 0.0,
                PureForce::Fx0 | PureForce::My => op.alpha = 0.0,
                PureForce::Fx | PureForce::Fy | PureForce::Mz => {}
            }
            if op.is_finite() && y[i].is_finite() {
                out.push((k, Sample { op, y: y[i] }));
            }
        }
    }
    out
}

/// The lateral samples of a run (see [`pure_samples`]).
pub fn lateral_samples(run: &Run, seg: &Segmentation, step: usize) -> Vec<(usize, Sample)> {
    pure_samples(run, seg, PureForce::Fy0, step)
}

/// Result of [`fit_pure`].
#[derive(Debug, Clone)]
pub struct PureFit {
    /// The fitted tyre.
    pub model: MagicFormula,
    /// Stage reports in order.
    pub stages: Vec<StageReport>,
    /// Quality of the final model per test condition, on the samples the fit used.
    pub conditions: Vec<ConditionQuality>,
    /// Quality of the final model per test condition on the held-out sweeps (empty without a
    /// hold-out). Whole sweeps are held out, so a condition measured by one sweep only appears
    /// here and not in `conditions`.
    pub holdout_conditions: Vec<ConditionQuality>,
}

/// Quality of a fit at one test condition (the sweeps of one load, inclination, pressure and,
/// for slip-ratio sweeps, slip angle).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ConditionQuality {
    /// Load level \[N\].
    pub load_n: f64,
    /// Inclination \[rad\].
    pub inclination_rad: f64,
    /// Pressure \[Pa\].
    pub pressure_pa: f64,
    /// The fixed slip of the sweeps (slip angle \[rad\] of slip-ratio sweeps; 0 otherwise).
    pub fixed_slip: f64,
    /// Samples.
    pub samples: usize,
    /// Quality at this condition.
    pub quality: Quality,
}

/// MF 6.x coefficients that MF 5.2 does not have (PKY4 is there, but as the constant 2 of
/// Kya's sine, not a coefficient: it is not fitted either). Held at zero in an MF 5.2 fit.
const NOT_IN_MF52: [ParamId; 29] = {
    use ParamId as P;
    [
        P::PKY5,
        P::PKY6,
        P::PKY7,
        P::PEY5,
        P::PPY1,
        P::PPY2,
        P::PPY3,
        P::PPY4,
        P::PPY5,
        P::PPX1,
        P::PPX2,
        P::PPX3,
        P::PPX4,
        P::PPZ1,
        P::PPZ2,
        P::RBX3,
        P::RBY4,
        P::QDZ10,
        P::QDZ11,
        P::QSX4,
        P::QSX5,
        P::QSX6,
        P::QSX7,
        P::QSX8,
        P::QSX9,
        P::QSX10,
        P::QSX11,
        P::QSX12,
        P::PPMX1,
    ]
};

/// The coefficients of each stage of a pure-slip fit for the model's version: the MF 6.x sets,
/// or for MF 5.2 those without the coefficients 5.2 lacks (pressure terms, the 6.x camber
/// forms of Kya and Ey, QSX4 .. QSX14 of Mx, QSY5 .. QSY8 of My) and with the 5.2 camber
/// shift PHY3 (Pacejka 2006, 4.E27 of the 2nd edition; MFeval's MF 5.2 branch).
fn stage_sets(which: PureForce, version: MfVersion) -> [Vec<ParamId>; 4] {
    use ParamId as P;
    let mut sets = stage_sets_6x(which);
    if version == MfVersion::Mf52 {
        for set in &mut sets {
            set.retain(|id| {
                !NOT_IN_MF52.contains(id) && !matches!(id, P::PKY4 | P::QSX13 | P::QSX14 | P::QSY5 | P::QSY6 | P::QSY7 | P::QSY8)
            });
        }
        if which == PureForce::Fy0 {
            sets[2].push(P::PHY3);
        }
    }
    sets
}

/// Zero the MF 6.x-only coefficients of an MF 5.2 model (its equations do not read most of
/// them, but the file should not carry values that were never fitted).
fn clear_non_52(mf: &mut MagicFormula) {
    use ParamId as P;
    if mf.version == MfVersion::Mf52 {
        for id in NOT_IN_MF52.iter().chain(&[P::QSX13, P::QSX14, P::QSY5, P::QSY6, P::QSY7, P::QSY8]) {
            mf.params.set_by_id(*id, 0.0);
        }
        // the 5.2 rolling-resistance form has no load exponent: My = -R0 Fz (QSY1 + ...)
    }
}

/// The MF 6.x coefficients of each stage of a pure-slip fit: nominal, load, camber, pressure.
fn stage_sets_6x(which: PureForce) -> [Vec<ParamId>; 4] {
    use ParamId as P;
    match which {
        PureForce::Fy0 => [
            vec![P::PCY1, P::PDY1, P::PEY1, P::PKY1, P::PHY1, P::PVY1],
            vec![P::PDY2, P::PEY2, P::PKY2, P::PKY4, P::PHY2, P::PVY2],
            vec![P::PDY3, P::PEY3, P::PEY4, P::PKY3, P::PKY6, P::PKY7, P::PVY3, P::PVY4],
            vec![P::PPY1, P::PPY2, P::PPY3, P::PPY4, P::PPY5],
        ],
        PureForce::Fx0 => [
            vec![P::PCX1, P::PDX1, P::PEX1, P::PEX4, P::PKX1, P::PHX1, P::PVX1],
            vec![P::PDX2, P::PEX2, P::PEX3, P::PKX2, P::PKX3, P::PHX2, P::PVX2],
            vec![P::PDX3],
            vec![P::PPX1, P::PPX2, P::PPX3, P::PPX4],
        ],
        // QBZ9 stays at its template value (0 in most MF 6.x files: Br from QBZ10 By Cy).
        PureForce::Mz0 => [
            vec![P::QBZ1, P::QCZ1, P::QDZ1, P::QEZ1, P::QEZ4, P::QHZ1, P::QBZ10, P::QDZ6],
            vec![P::QBZ2, P::QBZ3, P::QDZ2, P::QEZ2, P::QEZ3, P::QHZ2, P::QDZ7],
            vec![
                P::QBZ4,
                P::QBZ5,
                P::QDZ3,
                P::QDZ4,
                P::QEZ5,
                P::QHZ3,
                P::QHZ4,
                P::QDZ8,
                P::QDZ9,
                P::QDZ10,
                P::QDZ11,
            ],
            vec![P::PPZ1, P::PPZ2],
        ],
        // Combined slip: the weighting functions (4.E50 - 4.E67); no pressure terms in MF 6.x.
        PureForce::Fx => [
            vec![P::RBX1, P::RBX2, P::RCX1, P::REX1, P::RHX1],
            vec![P::REX2],
            vec![P::RBX3],
            vec![],
        ],
        PureForce::Fy => [
            vec![
                P::RBY1,
                P::RBY2,
                P::RBY3,
                P::RCY1,
                P::REY1,
                P::RHY1,
                P::RVY1,
                P::RVY4,
                P::RVY5,
                P::RVY6,
            ],
            vec![P::REY2, P::RHY2, P::RVY2],
            vec![P::RBY4, P::RVY3],
            vec![],
        ],
        // Overturning moment (Draft (49)): offset, Fy terms and the load/Fy sine term at zero
        // camber, its load shape, then the camber terms, then pressure.
        PureForce::Mx => [
            vec![P::QSX1, P::QSX3, P::QSX13, P::QSX4, P::QSX8, P::QSX9],
            vec![P::QSX5, P::QSX6],
            vec![P::QSX2, P::QSX7, P::QSX10, P::QSX11, P::QSX12, P::QSX14],
            vec![P::PPMX1],
        ],
        // Rolling resistance (Paper (A48)): QSY3/QSY4 only with several speed levels (at one
        // speed they are collinear with QSY1), QSY7 the load exponent, QSY5/6 camber, QSY8
        // pressure.
        PureForce::My => [
            vec![P::QSY1, P::QSY2, P::QSY3, P::QSY4],
            vec![P::QSY7],
            vec![P::QSY5, P::QSY6],
            vec![P::QSY8],
        ],
        // Combined Mz: the arm of Fx (Paper (A56)); its Fy term varies within every sweep.
        PureForce::Mz => [vec![P::SSZ1, P::SSZ2], vec![], vec![P::SSZ3, P::SSZ4], vec![]],
    }
}

/// Staged pure-slip fit of Fy0 or Fx0. `template` gives dimensions and the other coefficients
/// (the fitted family is replaced); FNOMIN, NOMPRES and LONGVL are set from the data's levels
/// (kept from the template if it was fitted to other data first: pass the result of a previous
/// fit), and the first stage starts from the sweep fit nearest the nominal condition.
pub fn fit_pure(
    which: PureForce,
    run: &Run,
    seg: &Segmentation,
    sweeps: &[SweepFit],
    template: &MagicFormula,
    set_nominal: bool,
) -> Option<PureFit> {
    fit_pure_holdout(which, run, seg, sweeps, template, set_nominal, None)
}

/// [`fit_pure`] with whole sweeps held out: with `Some(k)`, about one in k of the sweeps the fit
/// would use (chosen by a seeded hash of the segment index, seed 0 here; at least one) is left out
/// of the fit and of the choice of start values, and each stage reports its quality on the held-out sweeps it would have used
/// ([`StageReport::holdout`]). Whole sweeps, not random samples: neighbouring samples of one
/// sweep are nearly the same measurement, so a random split leaks. `None` or `k < 2`: no hold-out.
pub fn fit_pure_holdout(
    which: PureForce,
    run: &Run,
    seg: &Segmentation,
    sweeps: &[SweepFit],
    template: &MagicFormula,
    set_nominal: bool,
    holdout_every: Option<usize>,
) -> Option<PureFit> {
    let o = FitOptions {
        set_nominal,
        holdout: holdout_every,
        starts: DEFAULT_STARTS,
        ..FitOptions::default()
    };
    fit_pure_with(which, run, seg, sweeps, template, &o)
}

/// The options of the Magic Formula fit: one type for the staged fit of whole runs
/// ([`crate::staged::fit_runs`]) and for one family's fit ([`fit_pure_with`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FitOptions {
    /// Families to fit ([`crate::staged::fit_runs`]); empty: every family the data supports. A
    /// family asked for that the data cannot support is an error.
    pub stages: Vec<crate::staged::Stage>,
    /// Unloaded radius R0 \[m\]; None: the template's if `template_given`, else from the data.
    pub unloaded_radius: Option<f64>,
    /// The template is the user's (its R0 and coefficients count).
    pub template_given: bool,
    /// Set FNOMIN, NOMPRES (and INFLPRES), LONGVL from the data's levels (medians), LFZO = 1
    /// ([`fit_pure_with`]; [`crate::staged::fit_runs`] sets it for its first family).
    pub set_nominal: bool,
    /// FNOMIN \[N\] instead of the median load level.
    pub nominal_load: Option<f64>,
    /// NOMPRES \[Pa\] instead of the median pressure level.
    pub nominal_pressure: Option<f64>,
    /// About one sweep in k held out (whole sweeps, chosen by `seed`). [`fit_pure_with`] fits
    /// without them and reports its quality on them; [`crate::staged::fit_runs`] fits each
    /// family on all sweeps and once more without them, for the hold-out quality.
    pub holdout: Option<usize>,
    /// Seed of the choice of held-out sweeps and of the multistart perturbations.
    pub seed: u64,
    /// Start points of each family's first (nominal) stage; 0 or 1: the staged start only.
    pub starts: usize,
}

/// SplitMix64 (Steele, Lea, Flood 2014): a seeded, platform-independent hash.
fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The staged pure-slip fit with all its options (see [`fit_pure`], [`fit_pure_holdout`]).
pub fn fit_pure_with(
    which: PureForce,
    run: &Run,
    seg: &Segmentation,
    sweeps: &[SweepFit],
    template: &MagicFormula,
    fo: &FitOptions,
) -> Option<PureFit> {
    fit_pure_observed(which, run, seg, sweeps, template, fo, &|_| {})
}

/// Samples tagged with their segment.
type Tagged = Vec<(usize, Sample)>;

/// The samples of a family's fit (every 2nd, thinned to about [`MAX_SAMPLES`]) split into
/// those fitted and those held out (about one segment in `fo.holdout`, by a seeded hash), with
/// the held-out segments (sorted).
fn split_samples(run: &Run, seg: &Segmentation, which: PureForce, fo: &FitOptions) -> (Tagged, Tagged, Vec<usize>) {
    let holdout_every = fo.holdout;
    // every 2nd sample, thinned further to at most about MAX_SAMPLES (dense logs add time, not
    // information: neighbouring samples are nearly the same measurement)
    let mut all_samples = pure_samples(run, seg, which, 2);
    if all_samples.len() > MAX_SAMPLES {
        all_samples = pure_samples(run, seg, which, 2 * all_samples.len().div_ceil(MAX_SAMPLES));
    }
    let mut used: Vec<usize> = all_samples.iter().map(|(k, _)| *k).collect();
    used.dedup();
    let held: Vec<usize> = match holdout_every {
        Some(k) if k >= 2 => {
            // a seeded hash of the segment, not a stride: a stride aliases with the protocol's
            // cycle of levels (every 5th sweep of a 5-load block is always the same load)
            let mut h: Vec<usize> = used
                .iter()
                .copied()
                .filter(|s| splitmix64(fo.seed ^ (*s as u64)).is_multiple_of(k as u64))
                .collect();
            if h.is_empty() {
                h.extend(used.get(used.len() / 2).copied());
            }
            h
        }
        _ => Vec::new(),
    };
    let is_held = |k: usize| held.binary_search(&k).is_ok();
    let (held_samples, samples): (Tagged, Tagged) = all_samples.into_iter().partition(|(k, _)| is_held(*k));
    (samples, held_samples, held)
}

/// FNOMIN, NOMPRES (and INFLPRES), LONGVL from the data's levels (medians) or the options,
/// LFZO = 1.
fn set_nominal_levels(mf: &mut MagicFormula, seg: &Segmentation, fo: &FitOptions) {
    let med = |v: &[f64]| -> Option<f64> {
        let mut s = v.to_vec();
        s.sort_by(|a, b| a.total_cmp(b));
        s.get(s.len() / 2).copied()
    };
    let lv = &seg.levels;
    {
        let m = &mut mf.params;
        if let Some(f) = fo.nominal_load.or_else(|| med(&lv.load_n)) {
            m.FNOMIN = f;
        }
        if let Some(p) = fo.nominal_pressure.or_else(|| med(&lv.pressure_pa)) {
            m.NOMPRES = p;
            m.INFLPRES = p;
        }
        if let Some(v) = med(&lv.speed_mps) {
            m.LONGVL = v;
        }
        m.LFZO = 1.0;
    }
}

/// The start of a family's fit: the terms beyond the nominal ones zeroed, the nominal ones
/// from the basic Magic Formula curve of the nominal sweep (or typical shapes).
fn start_values(
    mf: &mut MagicFormula,
    which: PureForce,
    sets: &[Vec<ParamId>],
    nominal: &SweepFit,
    samples: &[(usize, Sample)],
    template: &MagicFormula,
) {
    use ParamId as P;
    let fnom = mf.params.FNOMIN;
    let c = nominal.magic;
    let m = &mut mf.params;
    for id in sets[1..].iter().flatten() {
        m.set_by_id(*id, 0.0);
    }
    match which {
        PureForce::Fy0 => {
            m.PCY1 = c.c.clamp(0.5, 2.5);
            m.PDY1 = (c.d / nominal.load_n).abs().max(0.1);
            m.PEY1 = c.e.min(0.9);
            m.PKY2 = 1.5;
            m.PKY4 = 2.0;
            m.PKY1 = c.b * c.c * c.d / (fnom * (2.0 * (nominal.load_n / (1.5 * fnom)).atan()).sin());
            m.PHY1 = c.sh;
            m.PVY1 = c.sv / nominal.load_n;
        }
        PureForce::Fx0 => {
            m.PCX1 = c.c.clamp(0.5, 2.5);
            m.PDX1 = (c.d / nominal.load_n).abs().max(0.1);
            m.PEX1 = c.e.min(0.9);
            m.PEX4 = 0.0;
            m.PKX1 = c.b * c.c * c.d / nominal.load_n;
            m.PHX1 = c.sh;
            m.PVX1 = c.sv / nominal.load_n;
        }
        PureForce::Mz0 => {
            // Start: the zero-slip trail t0 = -Mz/Fy by least squares on the nominal sweep's
            // small slip angles (|alpha| < 2 deg) gives QDZ1 = t0 / R0 (4.E40 at Fz = Fz0); the
            // others take typical values (shape of a trail curve, no residual torque).
            let o = MfOptions {
                combined: false,
                ..MfOptions::default()
            };
            let small = |s: &Sample| {
                (s.op.fz - nominal.load_n).abs() < 0.1 * nominal.load_n
                    && s.op.gamma.abs() < 0.2f64.to_radians()
                    && s.op.alpha.abs() < 2f64.to_radians()
            };
            let (mut num, mut den) = (0.0, 0.0);
            for (_, s) in samples.iter().filter(|(_, s)| small(s)) {
                let fy = template.pure_force(PureForce::Fy0, &s.op, &o, None).0;
                num -= s.y * fy;
                den += fy * fy;
            }
            let t0 = if den > 0.0 { num / den } else { 0.02 };
            m.QBZ1 = 10.0;
            m.QCZ1 = 1.2;
            m.QDZ1 = t0 / m.UNLOADED_RADIUS.max(0.05);
            m.QEZ1 = -1.0;
            m.QEZ4 = 0.0;
            m.QHZ1 = 0.0;
            m.QBZ10 = 0.0;
            m.QDZ6 = 0.0;
        }
        // Typical weighting shapes (Pacejka 2012, Table 4.2 magnitudes), no shifts: a combined
        // stage refines the template's pure-slip model and starts from a plausible reduction.
        PureForce::Fx => {
            m.RBX1 = 12.0;
            m.RBX2 = 10.0;
            m.RCX1 = 1.0;
            m.REX1 = 0.0;
            m.RHX1 = 0.0;
        }
        // Unit shapes, no moment: the sine and arctangent terms start where their coefficients
        // have gradients (a zero amplitude or rate would leave its partners unidentifiable).
        PureForce::Mx => {
            for id in [
                P::QSX1,
                P::QSX3,
                P::QSX13,
                P::QSX4,
                P::QSX2,
                P::QSX7,
                P::QSX10,
                P::QSX12,
                P::QSX14,
                P::PPMX1,
            ] {
                m.set_by_id(id, 0.0);
            }
            m.QSX5 = 0.5;
            m.QSX6 = 1.0;
            m.QSX8 = 1.0;
            m.QSX9 = 0.5;
            m.QSX11 = 1.0;
        }
        // My proportional to the load, QSY1 from the mean rolling-resistance coefficient
        // -My / (R0 Fz) of the nominal sweep (My is negative rolling forward in ISO-W).
        PureForce::My => {
            let (mut num, mut den) = (0.0, 0.0);
            for (_, s) in samples
                .iter()
                .filter(|(_, s)| (s.op.fz - nominal.load_n).abs() < 0.1 * nominal.load_n)
            {
                num -= s.y * s.op.fz;
                den += s.op.fz * s.op.fz;
            }
            let r0 = m.UNLOADED_RADIUS.max(0.05);
            for id in [P::QSY1, P::QSY2, P::QSY3, P::QSY4, P::QSY5, P::QSY6, P::QSY8] {
                m.set_by_id(id, 0.0);
            }
            m.QSY1 = if den > 0.0 { num / den / r0 } else { 0.01 };
            m.QSY7 = 1.0;
        }
        // No arm: the trail and residual torque of Mz0 explain the moment until s is fitted.
        PureForce::Mz => {
            for id in [P::SSZ1, P::SSZ2, P::SSZ3, P::SSZ4] {
                m.set_by_id(id, 0.0);
            }
        }
        PureForce::Fy => {
            m.RBY1 = 10.0;
            m.RBY2 = 8.0;
            m.RBY3 = 0.0;
            m.RCY1 = 1.0;
            m.REY1 = 0.0;
            m.RHY1 = 0.0;
            m.RVY1 = 0.0;
            m.RVY4 = 10.0;
            m.RVY5 = 1.9;
            m.RVY6 = 10.0;
        }
    }
}

/// [`fit_pure_with`], telling `on_stage` the name of each stage as it starts (for progress
/// display).
pub fn fit_pure_observed(
    which: PureForce,
    run: &Run,
    seg: &Segmentation,
    sweeps: &[SweepFit],
    template: &MagicFormula,
    fo: &FitOptions,
    on_stage: &dyn Fn(&str),
) -> Option<PureFit> {
    use ParamId as P;
    let (samples, held_samples, held) = split_samples(run, seg, which, fo);
    let is_held = |k: usize| held.binary_search(&k).is_ok();
    if samples.len() < 50 {
        return None;
    }
    let mut mf = template.clone();
    // The model is evaluated with its limits on: ranges narrower than the data (a template's
    // FZMAX of 10 kN under a truck tyre's 14 kN, say) would clip the inputs and make the data
    // unrepresentable. Widen them to every sample of this fit, held-out ones included.
    widen_ranges(&mut mf, samples.iter().chain(&held_samples).map(|(_, s)| &s.op));
    let lv = &seg.levels;
    if fo.set_nominal {
        set_nominal_levels(&mut mf, seg, fo);
    }
    let (fnom, pnom) = (mf.params.FNOMIN, mf.params.NOMPRES);
    let swept = match which {
        PureForce::Fy0 | PureForce::Mz0 | PureForce::Mx => Swept::SlipAngle,
        PureForce::Fx0 | PureForce::Fx | PureForce::Fy | PureForce::My | PureForce::Mz => Swept::SlipRatio,
    };
    let nominal = sweeps
        .iter()
        .filter(|f| {
            f.kind == Kind::Sweep
                && !is_held(f.segment)
                && f.swept == swept
                && (!matches!(which, PureForce::Fx0 | PureForce::My) || seg.segments[f.segment].fixed_slip.abs() < 0.5f64.to_radians())
        })
        .min_by(|a, b| {
            let score =
                |f: &SweepFit| ((f.load_n - fnom) / fnom).abs() + f.inclination_rad.abs() * 10.0 + ((f.pressure_pa - pnom) / pnom).abs();
            score(a).total_cmp(&score(b))
        })?;
    let sets = stage_sets(which, mf.version);
    start_values(&mut mf, which, &sets, nominal, &samples, template);
    clear_non_52(&mut mf);
    let name = match which {
        PureForce::Fy0 => "fy0",
        PureForce::Fx0 => "fx0",
        PureForce::Mz0 => "mz0",
        PureForce::Fx => "fx",
        PureForce::Fy => "fy",
        PureForce::Mx => "mx",
        PureForce::My => "my",
        PureForce::Mz => "mz",
    };
    let near = |a: f64, b: f64, tol: f64| (a - b).abs() <= tol;
    let pick_from = |from: &[(usize, Sample)], load: Option<f64>, camber0: bool, p_nom: bool| -> Vec<Sample> {
        from.iter()
            .filter(|(_, s)| {
                load.is_none_or(|l| near(s.op.fz, l, 0.1 * l))
                    && (!camber0 || s.op.gamma.abs() < 0.2f64.to_radians())
                    && (!p_nom || near(s.op.p, pnom, 3000.0))
            })
            .map(|(_, s)| *s)
            .collect()
    };
    let pick = |load: Option<f64>, camber0: bool, p_nom: bool| pick_from(&samples, load, camber0, p_nom);
    let opts = MfOptions {
        combined: false,
        limits: true,
        ..MfOptions::default()
    };
    // the held-out quality of the model after a stage, on the held-out samples of its filter
    let validate = |mf: &MagicFormula, r: &mut StageReport, load: Option<f64>, camber0: bool, p_nom: bool| {
        let h = pick_from(&held_samples, load, camber0, p_nom);
        if !h.is_empty() {
            r.holdout = Some(quality(&h.iter().map(|s| s.y).collect::<Vec<_>>(), |i| {
                mf.pure_force(which, &h[i].op, &opts, None).0
            }));
            r.holdout_samples = h.len();
        }
    };
    let mut stages = Vec::new();
    // speed terms only with several speeds (at one speed they are collinear with the offset)
    let mut ids: Vec<ParamId> = sets[0]
        .iter()
        .copied()
        .filter(|id| lv.speed_mps.len() > 1 || !matches!(id, P::QSY3 | P::QSY4))
        .collect();
    // (stage, coefficients added, sample filter: load, zero camber only, nominal pressure only)
    let mut run_stage = |mf: &mut MagicFormula, ids: &[ParamId], label: &str, load: Option<f64>, camber0: bool, p_nom: bool| {
        let stage_name = format!("{name} {label}");
        on_stage(&stage_name);
        let starts = if label == "nominal" { fo.starts } else { 1 };
        let mut r = fit_stage_multistart(mf, &stage_name, which, ids, &pick(load, camber0, p_nom), starts, fo.seed);
        validate(mf, &mut r, load, camber0, p_nom);
        stages.push(r);
    };
    run_stage(&mut mf, &ids, "nominal", Some(nominal.load_n), true, true);
    if lv.load_n.len() > 1 {
        ids.extend(sets[1].iter().copied());
        run_stage(&mut mf, &ids, "load", None, true, true);
    }
    let has_camber = lv.inclination_rad.iter().any(|g| g.abs() > 0.2f64.to_radians());
    if has_camber {
        ids.extend(sets[2].iter().copied());
        // (the last stage of a family without pressure terms takes every pressure)
        run_stage(&mut mf, &ids, "camber", None, false, !sets[3].is_empty());
    }
    if lv.pressure_pa.len() > 1 && !sets[3].is_empty() {
        ids.extend(sets[3].iter().copied().filter(|id| has_camber || *id != P::PPY5));
        run_stage(&mut mf, &ids, "pressure", None, false, false);
    }
    let conditions = condition_quality(seg, &samples, |smp| mf.pure_force(which, &smp.op, &opts, None).0);
    let holdout_conditions = condition_quality(seg, &held_samples, |smp| mf.pure_force(which, &smp.op, &opts, None).0);
    Some(PureFit {
        model: mf,
        stages,
        conditions,
        holdout_conditions,
    })
}

/// Widen the model's validity ranges (FZMIN/FZMAX, ALPMIN/ALPMAX, KPUMIN/KPUMAX, CAMMIN/CAMMAX,
/// PRESMIN/PRESMAX) to include every operating point given; never narrows them.
fn widen_ranges<'a>(mf: &mut MagicFormula, ops: impl Iterator<Item = &'a OperatingPoint>) {
    let m = &mut mf.params;
    for op in ops {
        m.FZMIN = m.FZMIN.min(op.fz.max(0.0));
        m.FZMAX = m.FZMAX.max(op.fz);
        m.ALPMIN = m.ALPMIN.min(op.alpha);
        m.ALPMAX = m.ALPMAX.max(op.alpha);
        m.KPUMIN = m.KPUMIN.min(op.kappa);
        m.KPUMAX = m.KPUMAX.max(op.kappa);
        m.CAMMIN = m.CAMMIN.min(op.gamma);
        m.CAMMAX = m.CAMMAX.max(op.gamma);
        if op.p > 0.0 {
            m.PRESMIN = m.PRESMIN.min(op.p);
            m.PRESMAX = m.PRESMAX.max(op.p);
        }
    }
}

/// Quality per test condition: the samples grouped by their segment's levels (load within 5 %,
/// inclination within 0.2 deg, pressure within 3 kPa, fixed slip within 0.5 deg), `model` giving
/// the prediction of a sample.
fn condition_quality(seg: &Segmentation, samples: &[(usize, Sample)], model: impl Fn(&Sample) -> f64) -> Vec<ConditionQuality> {
    let mut groups: Vec<([f64; 4], Vec<Sample>)> = Vec::new();
    for (k, smp) in samples {
        let sg = &seg.segments[*k];
        let key = [sg.load_n, sg.inclination_rad, sg.pressure_pa, sg.fixed_slip];
        let same = |g: &[f64; 4]| {
            (g[0] - key[0]).abs() <= 0.05 * key[0].abs().max(1.0)
                && (g[1] - key[1]).abs() <= 0.2f64.to_radians()
                && (g[2] - key[2]).abs() <= 3000.0
                && (g[3] - key[3]).abs() <= 0.5f64.to_radians()
        };
        match groups.iter_mut().find(|(g, _)| same(g)) {
            Some((_, v)) => v.push(*smp),
            None => groups.push((key, vec![*smp])),
        }
    }
    groups
        .iter()
        .map(|(g, v)| ConditionQuality {
            load_n: g[0],
            inclination_rad: g[1],
            pressure_pa: g[2],
            fixed_slip: g[3],
            samples: v.len(),
            quality: quality(&v.iter().map(|s| s.y).collect::<Vec<_>>(), |i| model(&v[i])),
        })
        .collect()
}

/// Staged pure aligning-moment fit (see [`fit_pure`]) on a model whose Fy0 is already fitted
/// (`fy0_fitted`, e.g. the result of [`fit_fy0`]): the pneumatic trail and residual torque.
pub fn fit_mz0(run: &Run, seg: &Segmentation, sweeps: &[SweepFit], fy0_fitted: &MagicFormula) -> Option<PureFit> {
    fit_pure(PureForce::Mz0, run, seg, sweeps, fy0_fitted, false)
}

/// Staged pure-lateral fit (see [`fit_pure`]), setting FNOMIN, NOMPRES and LONGVL from the data.
pub fn fit_fy0(run: &Run, seg: &Segmentation, sweeps: &[SweepFit], template: &MagicFormula) -> Option<PureFit> {
    fit_pure(PureForce::Fy0, run, seg, sweeps, template, true)
}

/// The unloaded radius R0 \[m\] the data implies: the loaded radius RL extrapolated to zero load by
/// a least-squares line RL = R0 - Fz / Cz through the samples at small slip and inclination
/// (|alpha| < 1 deg, |kappa| < 0.01, |gamma| < 0.5 deg). None without a loaded-radius channel, with
/// fewer than 20 such samples, or when the line is not physical (R0 outside 0.1 .. 1.5 m or a
/// radius that grows with load).
pub fn unloaded_radius_from_data(runs: &[&Run]) -> Option<f64> {
    let (mut n, mut sx, mut sy, mut sxx, mut sxy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for r in runs {
        let (Some(rl), Some(fz)) = (r.signal(Signal::LoadedRadius), r.signal(Signal::Fz)) else {
            continue;
        };
        for i in 0..r.len() {
            let op = r.operating_point(i);
            let ok = op.alpha.abs() < 1f64.to_radians() && op.kappa.abs() < 0.01 && op.gamma.abs() < 0.5f64.to_radians();
            if ok && rl[i].is_finite() && fz[i].is_finite() && fz[i] > 0.0 {
                n += 1.0;
                sx += fz[i];
                sy += rl[i];
                sxx += fz[i] * fz[i];
                sxy += fz[i] * rl[i];
            }
        }
    }
    let det = n * sxx - sx * sx;
    if n < 20.0 || det <= 0.0 {
        return None;
    }
    let slope = (n * sxy - sx * sy) / det;
    let r0 = (sy - slope * sx) / n;
    (slope < 0.0 && (0.1..=1.5).contains(&r0)).then_some(r0)
}

/// Set the file's validity ranges (FZMIN/FZMAX, ALPMIN/ALPMAX, KPUMIN/KPUMAX, CAMMIN/CAMMAX,
/// PRESMIN/PRESMAX) from the span of the runs' data (every sample).
pub fn set_ranges_from_data(mf: &mut MagicFormula, runs: &[&Run]) {
    // one range a run: every sample
    #[allow(clippy::single_range_in_vec_init)]
    let whole: Vec<(&Run, Vec<std::ops::Range<usize>>)> = runs.iter().map(|r| (*r, vec![0..r.len()])).collect();
    set_ranges(mf, &whole);
}

/// Set the file's validity ranges from the samples of the sweeps a fit uses (sweeps and
/// repeats, not warm-ups, not those a selection left out): the model holds data for these, not
/// for the ramps between sweeps or the sweeps it was not fitted to.
pub fn set_ranges_from_sweeps(mf: &mut MagicFormula, runs: &[(&Run, &Segmentation)]) {
    let parts: Vec<(&Run, Vec<std::ops::Range<usize>>)> = runs
        .iter()
        .map(|(r, seg)| {
            (
                *r,
                seg.segments.iter().filter(|s| s.kind.fitted()).map(|s| s.start..s.end).collect(),
            )
        })
        .collect();
    if parts.iter().all(|(_, p)| p.is_empty()) {
        let all: Vec<&Run> = runs.iter().map(|(r, _)| *r).collect();
        return set_ranges_from_data(mf, &all);
    }
    set_ranges(mf, &parts);
}

fn set_ranges(mf: &mut MagicFormula, runs: &[(&Run, Vec<std::ops::Range<usize>>)]) {
    let span = |s: Signal| -> Option<(f64, f64)> {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for (r, parts) in runs {
            let Some(v) = r.signal(s) else { continue };
            for p in parts {
                for x in &v[p.start.min(v.len())..p.end.min(v.len())] {
                    if x.is_finite() {
                        lo = lo.min(*x);
                        hi = hi.max(*x);
                    }
                }
            }
        }
        (lo <= hi).then_some((lo, hi))
    };
    let m = &mut mf.params;
    if let Some((lo, hi)) = span(Signal::Fz) {
        m.FZMIN = lo.max(0.0);
        m.FZMAX = hi;
    }
    if let Some((lo, hi)) = span(Signal::SlipAngle) {
        m.ALPMIN = lo;
        m.ALPMAX = hi;
    }
    if let Some((lo, hi)) = span(Signal::SlipRatio) {
        if hi - lo > 1e-3 {
            m.KPUMIN = lo;
            m.KPUMAX = hi;
        }
    }
    if let Some((lo, hi)) = span(Signal::Inclination) {
        m.CAMMIN = lo;
        m.CAMMAX = hi;
    }
    if let Some((lo, hi)) = span(Signal::Pressure) {
        m.PRESMIN = lo;
        m.PRESMAX = hi;
    }
    // the ranges are now the file's own (not defaults), as the written file will say
    for (key, given) in [
        ("FZMIN", span(Signal::Fz).is_some()),
        ("FZMAX", span(Signal::Fz).is_some()),
        ("CAMMIN", span(Signal::Inclination).is_some()),
        ("CAMMAX", span(Signal::Inclination).is_some()),
        ("PRESMIN", span(Signal::Pressure).is_some()),
        ("PRESMAX", span(Signal::Pressure).is_some()),
    ] {
        if given && !mf.present.contains(&key) {
            mf.present.push(key);
            mf.defaulted.retain(|k| *k != key);
        }
    }
}

/// Hold the fitted curvature factors to E <= 1 on the points `tir check` tests
/// ([`kingpin_mf::check::range_points`]: the file's whole load, inclination and pressure
/// ranges, which reach beyond the sweeps the fit's soft hinge constraint sees): where a factor
/// of a `fitted` family exceeds 1, its leading coefficient (PEY1, PEX1, QEZ1, REX1, REY1) is
/// lowered by Newton steps until the largest E is 1 - 1e-4. Returns one line per coefficient
/// moved (old and new value, the E it had) with its family, for the fit to say (with the
/// family's R^2 before and after).
pub fn hold_curvature(mf: &mut MagicFormula, fitted: &[PureForce]) -> Vec<(PureForce, String)> {
    use kingpin_mf::params::ParamId;
    let mut said = Vec::new();
    let points: Vec<OperatingPoint> = kingpin_mf::check::range_points(mf).into_iter().map(|(op, _)| op).collect();
    for (which, key, name) in [
        (PureForce::Fy0, "PEY1", "Ey"),
        (PureForce::Fx0, "PEX1", "Ex"),
        (PureForce::Mz0, "QEZ1", "Et"),
        (PureForce::Fx, "REX1", "Exa"),
        (PureForce::Fy, "REY1", "Eyk"),
    ] {
        if !fitted.contains(&which) {
            continue;
        }
        let Some(id) = ParamId::from_key(key) else { continue };
        let worst = |m: &MagicFormula| {
            points
                .iter()
                .map(|op| m.pure_curvature(which, op, Some(id)))
                .filter(|(e, _)| e.is_finite())
                .fold((f64::NEG_INFINITY, 0.0), |a, b| if b.0 > a.0 { b } else { a })
        };
        let before = mf.params.get(key).unwrap_or(f64::NAN);
        let (e0, _) = worst(mf);
        if !(e0 > 1.0) {
            continue;
        }
        for _ in 0..30 {
            let (e, de) = worst(mf);
            if e <= 1.0 - 1e-5 {
                break;
            }
            if !(de.abs() > 1e-12) {
                break;
            }
            let v = mf.params.get(key).unwrap_or(0.0);
            mf.params.set_by_id(id, v - (e - (1.0 - 1e-4)) / de);
        }
        let (e1, _) = worst(mf);
        let after = mf.params.get(key).unwrap_or(f64::NAN);
        said.push((
            which,
            if e1 <= 1.0 {
                format!("{name} reached {e0:.4} within the file's ranges: {key} {before:.5} -> {after:.5} holds {name} <= 1 as `tir check` asks")
            } else {
                format!("{name} reaches {e1:.4} within the file's ranges and {key} cannot bring it to 1: `tir check` will warn")
            },
        ));
    }
    said
}
