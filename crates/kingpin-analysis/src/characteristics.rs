//! What a vehicle dynamicist reads off a tyre, computed from any [`TireModel`] (seed 001, §2.4):
//! lateral force against slip angle per load, its peak and the slip angle of the peak, the lateral
//! friction coefficient and its load sensitivity, the instantaneous and zero-slip cornering
//! stiffness and the cornering-stiffness coefficient, the instantaneous camber stiffness, the
//! aligning moment and its peak, the pneumatic trail and residual moment, the longitudinal
//! counterparts, the combined-slip friction ellipse, and seed 001's "energy" measure (the area
//! under Fy(alpha) up to the peak).
//!
//! ## Conventions
//! SI and ISO-W, like the models. A positive slip angle gives a negative lateral force in ISO-W,
//! so the lateral peaks, stiffnesses and friction coefficients are reported as magnitudes on the
//! positive-slip side (`fy_peak` = max of -Fy over alpha in (0, alpha_max]) and, where the
//! tyre is asymmetric, also on the negative side (`fy_peak_neg`). The camber stiffness is signed
//! (dFy/dgamma in ISO-W). The pneumatic trail is t = -Mz / Fy (positive behind the contact
//! centre), left out (NaN) where |Fy| is below 1 % of the curve's peak.
//!
//! ## Reference
//! * Derivatives: [`TireModel::derivative`] (exact where the model has it, Richardson-
//!   extrapolated central differences otherwise), never differences of the sampled curve.
//! * Peaks: the sampled maximum refined by golden-section search to 1e-9 of the slip range.
//! * Areas: composite 8-point Gauss–Legendre quadrature on 32 panels (exact for the smooth
//!   curves here to about 1e-12 relative).

use kingpin_tire::{Input, ModelError, OperatingPoint, TireModel};
use serde::Serialize;

/// What to sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Spec {
    /// Vertical loads \[N\].
    pub loads: Vec<f64>,
    /// Inflation pressure \[Pa\]; 0 means the model's own.
    pub pressure: f64,
    /// Inclination \[rad\].
    pub inclination: f64,
    /// Forward speed [m/s].
    pub speed: f64,
    /// Largest slip angle of the lateral sweeps \[rad\].
    pub alpha_max: f64,
    /// Largest slip ratio of the longitudinal sweeps [-].
    pub kappa_max: f64,
    /// Points per sweep (each side of zero).
    pub points: usize,
    /// Slip angles of the friction-ellipse curves \[rad\] (slip ratio swept at each).
    pub ellipse_alphas: Vec<f64>,
    /// Inclinations of the camber family \[rad\] (Fy against slip at the middle load).
    pub family_inclinations: Vec<f64>,
    /// Pressures of the pressure family \[Pa\] (Fy against slip at the middle load, mu_y
    /// against load); empty for a model without pressure terms.
    pub family_pressures: Vec<f64>,
}

impl Spec {
    /// Seed 001's reading of a tyre: six loads from 0.25 to 1.5 x the nominal load, the model's
    /// pressure, zero inclination, its nominal speed (else 16.7 m/s), slip angle to 15 deg, slip
    /// ratio to 0.3, 121 points per side, the ellipse at 0 to 10 deg.
    pub fn for_model(m: &dyn TireModel) -> Self {
        let f0 = m.nominal_load();
        Spec {
            loads: [0.25, 0.5, 0.75, 1.0, 1.25, 1.5].iter().map(|k| k * f0).collect(),
            pressure: 0.0,
            inclination: 0.0,
            speed: m.nominal_speed().unwrap_or(16.7),
            alpha_max: 15f64.to_radians(),
            kappa_max: 0.3,
            points: 121,
            ellipse_alphas: [0.0, 2.0, 4.0, 6.0, 8.0, 10.0].iter().map(|d: &f64| d.to_radians()).collect(),
            family_inclinations: family_inclinations(m),
            family_pressures: family_pressures(m),
        }
    }

    fn point(&self, fz: f64, kappa: f64, alpha: f64, gamma: f64) -> OperatingPoint {
        OperatingPoint {
            fz,
            kappa,
            alpha,
            gamma,
            phit: 0.0,
            vx: self.speed,
            p: self.pressure,
        }
    }
}

/// A lateral sweep at one load (slip angle from -alpha_max to alpha_max, kappa = 0).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LateralCurve {
    /// Load \[N\].
    pub load: f64,
    /// Slip angles \[rad\].
    pub alpha: Vec<f64>,
    /// Lateral force \[N\].
    pub fy: Vec<f64>,
    /// Aligning moment [N m].
    pub mz: Vec<f64>,
    /// Overturning moment [N m].
    pub mx: Vec<f64>,
    /// Pneumatic trail \[m\]: the model's own where it gives one (the Magic Formula's t in
    /// Mz = -t Fy + Mzr; -Mz/Fy would mix in the residual moment and diverge where Fy crosses
    /// zero); else -Mz/Fy, and where |Fy| is below 5 % of its peak (a 0/0 near zero slip) the
    /// limit from the slopes, -(dMz/dalpha)/(dFy/dalpha), so the curve runs through
    /// `trail_zero` without a spike ([`LateralCurve::trail_from_slopes`] says which points).
    pub trail: Vec<f64>,
    /// Where `trail` is the slope ratio (the 0/0 limit) rather than -Mz/Fy.
    pub trail_from_slopes: Vec<bool>,
    /// dMz/dalpha [N m/rad].
    pub dmz_dalpha: Vec<f64>,
    /// The model's residual aligning moment [N m] (0 where it has none).
    pub mzr: Vec<f64>,
    /// Instantaneous cornering stiffness dFy/dalpha [N/rad].
    pub dfy_dalpha: Vec<f64>,
    /// Instantaneous camber stiffness dFy/dgamma [N/rad].
    pub dfy_dgamma: Vec<f64>,
}

/// A longitudinal sweep at one load (slip ratio from -kappa_max to kappa_max, alpha = 0).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LongitudinalCurve {
    /// Load \[N\].
    pub load: f64,
    /// Slip ratios [-].
    pub kappa: Vec<f64>,
    /// Longitudinal force \[N\].
    pub fx: Vec<f64>,
    /// Instantaneous slip stiffness dFx/dkappa \[N\].
    pub dfx_dkappa: Vec<f64>,
}

/// Combined slip at one load: for each slip angle, Fx and Fy over the slip-ratio sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EllipseCurve {
    /// Load \[N\].
    pub load: f64,
    /// Slip angle of this curve \[rad\].
    pub alpha: f64,
    /// Slip ratios [-].
    pub kappa: Vec<f64>,
    /// Longitudinal force \[N\].
    pub fx: Vec<f64>,
    /// Lateral force \[N\].
    pub fy: Vec<f64>,
}

/// The key numbers at one load.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LoadSummary {
    /// Load \[N\].
    pub load: f64,
    /// Peak lateral force magnitude on the positive-slip side \[N\].
    pub fy_peak: f64,
    /// Slip angle of that peak \[rad\].
    pub alpha_fy_peak: f64,
    /// Peak lateral force magnitude on the negative-slip side \[N\].
    pub fy_peak_neg: f64,
    /// False when the lateral force still rises at the end of the sweep or of the model's slip
    /// range, whichever comes first (the peak lies beyond: `alpha_range`).
    pub fy_peak_inside: bool,
    /// The largest slip angle the peak was sought to \[rad\]: the sweep's alpha_max, or the
    /// model's own slip-angle limit where that is smaller (a fitted file's ALPMAX is the data's
    /// range; beyond it the model is held, and a peak found there would be the clamp's).
    pub alpha_range: f64,
    /// False when the driving force still rises at the end of the sweep or of the model's slip
    /// ratio range (`kappa_range`).
    pub fx_peak_inside: bool,
    /// The largest slip ratio the driving peak was sought to [-] (kappa_max or the model's limit).
    pub kappa_range: f64,
    /// Lateral friction coefficient fy_peak / Fz [-].
    pub mu_y: f64,
    /// Cornering stiffness at zero slip angle, -dFy/dalpha [N/rad].
    pub cornering_stiffness: f64,
    /// Cornering-stiffness coefficient, cornering_stiffness / Fz [1/rad].
    pub cornering_coefficient: f64,
    /// Camber stiffness at zero slip angle, dFy/dgamma [N/rad] (signed, ISO-W).
    pub camber_stiffness: f64,
    /// Peak aligning moment on the positive-slip side [N m].
    pub mz_peak: f64,
    /// Slip angle of that peak \[rad\].
    pub alpha_mz_peak: f64,
    /// Pneumatic trail at zero slip angle \[m\]: the model's own where it gives one, else the
    /// limit of -Mz/Fy from the slopes.
    pub trail_zero: f64,
    /// Seed 001's energy measure: the area under |Fy|(alpha) from 0 to the peak [N rad].
    pub energy_to_peak: f64,
    /// Peak driving force \[N\].
    pub fx_peak: f64,
    /// Slip ratio of that peak [-].
    pub kappa_fx_peak: f64,
    /// Peak braking force magnitude \[N\].
    pub fx_peak_brake: f64,
    /// Longitudinal friction coefficient fx_peak / Fz [-].
    pub mu_x: f64,
    /// Slip stiffness at zero slip ratio, dFx/dkappa \[N\].
    pub slip_stiffness: f64,
}

/// A least-squares line y = intercept + slope x with its R^2.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Line {
    /// Slope.
    pub slope: f64,
    /// Value at x = 0.
    pub intercept: f64,
    /// Coefficient of determination.
    pub r2: f64,
}

impl Line {
    /// The least-squares line through the points (NaN slope with fewer than two distinct x).
    pub fn fit(x: &[f64], y: &[f64]) -> Line {
        let n = x.len().min(y.len()) as f64;
        let mx = x.iter().sum::<f64>() / n;
        let my = y.iter().sum::<f64>() / n;
        let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
        for (a, b) in x.iter().zip(y) {
            sxx += (a - mx) * (a - mx);
            sxy += (a - mx) * (b - my);
            syy += (b - my) * (b - my);
        }
        let slope = sxy / sxx;
        let r2 = if syy > 0.0 { sxy * sxy / (sxx * syy) } else { 1.0 };
        Line {
            slope,
            intercept: my - slope * mx,
            r2,
        }
    }
}

/// The camber family's inclinations: the tested levels where the model records them (a fitted
/// file), else 0, 2 and 4 deg (Swamy et al.'s DOE levels) where the
/// model's inclination range holds them, else its range's ends and middle.
fn family_inclinations(m: &dyn TireModel) -> Vec<f64> {
    if let Some(t) = m.tested().filter(|t| t.inclinations.len() >= 2) {
        return t.inclinations;
    }
    let want: Vec<f64> = [0.0f64, 2.0, 4.0].iter().map(|d| d.to_radians()).collect();
    match m.validity() {
        Some(v) if v.inclination.1 > v.inclination.0 => {
            let (lo, hi) = v.inclination;
            let inside: Vec<f64> = want.iter().copied().filter(|g| *g >= lo - 1e-9 && *g <= hi + 1e-9).collect();
            if inside.len() >= 2 {
                inside
            } else {
                vec![lo, 0.5 * (lo + hi), hi]
            }
        }
        _ => want,
    }
}

/// The pressure family: the tested levels where the model records them (a fitted file), else
/// the model's PRESMIN, nominal and PRESMAX when it states them (within
/// a factor of two of the nominal), else 85 %, 100 % and 115 % of the nominal; none without a
/// nominal pressure or pressure range (a model without pressure terms).
fn family_pressures(m: &dyn TireModel) -> Vec<f64> {
    if let Some(t) = m.tested().filter(|t| t.pressures.len() >= 2) {
        return t.pressures;
    }
    let (Some(p0), Some(v)) = (m.nominal_pressure(), m.validity()) else {
        return Vec::new();
    };
    let Some((lo, hi)) = v.pressure else {
        return Vec::new();
    };
    if !(p0 > 0.0) {
        return Vec::new();
    }
    if lo > 0.5 * p0 && hi < 2.0 * p0 && lo < p0 && hi > p0 {
        vec![lo, p0, hi]
    } else {
        vec![0.85 * p0, p0, 1.15 * p0]
    }
}

/// Fy (and Mz) against the slip angles of the lateral sweeps at one condition of a family.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FamilyCurve {
    /// The inclination \[rad\] or pressure \[Pa\] of the curve.
    pub value: f64,
    /// Lateral force \[N\] at each slip angle of the load sweeps.
    pub fy: Vec<f64>,
    /// Peak |Fy| over the positive-slip side \[N\].
    pub fy_peak: f64,
}

/// Everything the module computes for one tyre.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Characteristics {
    /// The model's name.
    pub name: String,
    /// What was swept.
    pub spec: Spec,
    /// Key numbers per load.
    pub loads: Vec<LoadSummary>,
    /// Lateral friction coefficient against load: its slope [1/N] is the load sensitivity.
    pub load_sensitivity_y: Line,
    /// Longitudinal friction coefficient against load.
    pub load_sensitivity_x: Line,
    /// Lateral sweeps per load.
    pub lateral: Vec<LateralCurve>,
    /// Longitudinal sweeps per load.
    pub longitudinal: Vec<LongitudinalCurve>,
    /// Friction-ellipse curves per load and slip angle.
    pub ellipse: Vec<EllipseCurve>,
    /// The load of the camber and pressure families (the middle load) \[N\].
    pub family_load: f64,
    /// Fy against slip at each of [`Spec::family_inclinations`], at the family load.
    pub camber_family: Vec<FamilyCurve>,
    /// Fy against slip at each of [`Spec::family_pressures`], at the family load.
    pub pressure_family: Vec<FamilyCurve>,
    /// mu_y at each load of the spec, for each family pressure: (pressure \[Pa\], mu_y).
    pub mu_by_pressure: Vec<(f64, Vec<f64>)>,
    /// Where the model's families come from, when it records it
    /// ([`kingpin_tire::TireModel::sources`]): reports leave out what has no data behind it.
    pub sources: Option<kingpin_tire::Sources>,
    /// The slip angles the curves hold data for \[rad\]: the sweep's, or the model's own
    /// slip-angle limits where they are narrower (a fitted file's ALPMIN..ALPMAX, the data's
    /// range). The curves are NaN beyond: there the model is held at its limit, and a chart
    /// drawing it would show the clamp as saturation.
    pub slip_angle_range: (f64, f64),
    /// The slip ratios the curves hold data for (the sweep's or KPUMIN..KPUMAX) [-].
    pub slip_ratio_range: (f64, f64),
}

impl Characteristics {
    /// What no tyre can be, said in words: a friction coefficient above 4 or of the wrong sign
    /// (the force pointing with the slip), a cornering or slip stiffness of the wrong sign, a
    /// peak beyond the model's range. The longitudinal numbers only where they have data behind
    /// them (`longitudinal_measured`).
    pub fn implausible(&self) -> Vec<String> {
        let mut out = Vec::new();
        let mut say = |what: String| out.push(format!("{}: {what}", self.name));
        let loads = |pick: &dyn Fn(&LoadSummary) -> bool| {
            self.loads
                .iter()
                .filter(|l| pick(l))
                .map(|l| format!("{:.0}", l.load))
                .collect::<Vec<_>>()
        };
        let bad_mu = |mu: f64| !(mu.is_nan() || (0.0..=4.0).contains(&mu));
        // the implausible friction coefficient furthest from zero
        let worst = |pick: fn(&LoadSummary) -> f64| {
            self.loads
                .iter()
                .map(pick)
                .filter(|m| bad_mu(*m))
                .fold(f64::NAN, |a, b| if a.is_nan() || b.abs() > a.abs() { b } else { a })
        };
        let odd = loads(&|l| bad_mu(l.mu_y));
        if !odd.is_empty() {
            let worst = worst(|l| l.mu_y);
            say(format!(
                "mu_y {worst:.3} (at {} N) is no tyre's: a friction coefficient lies between 0 and about 4, with the lateral force against the slip angle; check the file's sign convention (--convention), its pressure and its units",
                odd.join(", ")
            ));
        }
        let odd = loads(&|l| l.cornering_stiffness < 0.0);
        if !odd.is_empty() {
            say(format!(
                "the cornering stiffness is negative at {} N: the lateral force acts with the slip angle (a mirrored sign convention, or a sweep of noise)",
                odd.join(", ")
            ));
        }
        if self.longitudinal_measured() {
            let odd = loads(&|l| bad_mu(l.mu_x));
            if !odd.is_empty() {
                say(format!("mu_x {:.3} (at {} N) is no tyre's", worst(|l| l.mu_x), odd.join(", ")));
            }
            let odd = loads(&|l| l.slip_stiffness < 0.0);
            if !odd.is_empty() {
                say(format!("the slip stiffness is negative at {} N", odd.join(", ")));
            }
        }
        let edge = loads(&|l| !l.fy_peak_inside && l.alpha_range < self.spec.alpha_max);
        if !edge.is_empty() {
            say(format!(
                "the lateral peak lies beyond the data at {} N: Fy still rises at {:.2} deg, the end of the slip-angle range the model holds data for (a fitted file's ALPMAX, a tyre of sweeps' own); the peak and mu_y given are at that slip angle, a lower bound",
                edge.join(", "),
                self.slip_angle_range.1.to_degrees()
            ));
        }
        if self.longitudinal_measured() {
            let edge = loads(&|l| !l.fx_peak_inside && l.kappa_range < self.spec.kappa_max);
            if !edge.is_empty() {
                say(format!(
                    "the driving peak lies beyond the data at {} N: Fx still rises at slip ratio {:.3}, the end of the range the model holds data for (KPUMAX)",
                    edge.join(", "),
                    self.slip_ratio_range.1
                ));
            }
        }
        out
    }
}

impl Characteristics {
    /// Whether the longitudinal numbers (Fx, mu_x, slip stiffness, the friction ellipse) have
    /// data behind them (unknown counts as yes: a file that does not say is taken as it is).
    pub fn longitudinal_measured(&self) -> bool {
        self.sources.is_none_or(|s| s.longitudinal.measured())
    }

    /// Whether the aligning moment has data behind it.
    pub fn aligning_measured(&self) -> bool {
        self.sources.is_none_or(|s| s.aligning.measured())
    }
}

/// Compute the characteristics of `model` over `spec`.
pub fn characteristics(model: &dyn TireModel, spec: &Spec) -> Result<Characteristics, ModelError> {
    let n = spec.points.max(5);
    let alphas: Vec<f64> = (0..2 * n - 1).map(|i| spec.alpha_max * (i as f64 / (n - 1) as f64 - 1.0)).collect();
    let kappas: Vec<f64> = (0..2 * n - 1).map(|i| spec.kappa_max * (i as f64 / (n - 1) as f64 - 1.0)).collect();
    let g = spec.inclination;
    // the peaks are sought within the model's own slip ranges where it limits them: beyond,
    // a fitted model is held at its data's last slip, and a "peak" there is the clamp's
    let validity = model.validity();
    let within = |range: Option<(f64, f64)>, max: f64| match range {
        Some((lo, hi)) => ((-lo).clamp(1e-6, max), hi.clamp(1e-6, max)),
        None => (max, max),
    };
    let (a_lo, a_hi) = within(validity.and_then(|v| v.slip_angle), spec.alpha_max);
    let (k_lo, k_hi) = within(validity.and_then(|v| v.slip_ratio), spec.kappa_max);
    let mut loads = Vec::new();
    let mut lateral = Vec::new();
    let mut longitudinal = Vec::new();
    let mut ellipse = Vec::new();
    for &fz in &spec.loads {
        // lateral sweep
        let mut c = LateralCurve {
            load: fz,
            alpha: alphas.clone(),
            fy: Vec::with_capacity(alphas.len()),
            mz: Vec::with_capacity(alphas.len()),
            mx: Vec::with_capacity(alphas.len()),
            trail: Vec::with_capacity(alphas.len()),
            trail_from_slopes: Vec::with_capacity(alphas.len()),
            dmz_dalpha: Vec::with_capacity(alphas.len()),
            mzr: Vec::with_capacity(alphas.len()),
            dfy_dalpha: Vec::with_capacity(alphas.len()),
            dfy_dgamma: Vec::with_capacity(alphas.len()),
        };
        let mut model_trails = Vec::with_capacity(alphas.len());
        for &a in &alphas {
            let op = spec.point(fz, 0.0, a, g);
            let o = model.evaluate(&op)?;
            c.fy.push(o.fy);
            c.mz.push(o.mz);
            c.mx.push(o.mx);
            c.mzr.push(o.mzr);
            model_trails.push(o.trail);
            let d = model.derivative(&op, Input::Alpha)?;
            c.dfy_dalpha.push(d.fy);
            c.dmz_dalpha.push(d.mz);
            c.dfy_dgamma.push(model.derivative(&op, Input::Gamma)?.fy);
        }
        let peak_abs = c.fy.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        // a model that gives its pneumatic trail (the Magic Formula's t, with Mz = -t Fy +
        // Mzr; the brush tyre's) is taken at its word: -Mz/Fy would mix in the residual
        // moment, which diverges where Fy crosses zero away from zero slip
        let model_trail = model_trails.iter().any(|t| *t != 0.0);
        // otherwise t = -Mz/Fy; near Fy = 0 both vanish (without shifts) and the ratio of two
        // small, rounded numbers spikes: the limit by l'Hopital from the exact slopes instead
        c.trail_from_slopes = c.fy.iter().map(|fy| !model_trail && fy.abs() < 0.05 * peak_abs).collect();
        c.trail = (0..c.fy.len())
            .map(|k| {
                if model_trail {
                    model_trails[k]
                } else if c.trail_from_slopes[k] {
                    let (dm, df) = (c.dmz_dalpha[k], c.dfy_dalpha[k]);
                    if df != 0.0 {
                        -dm / df
                    } else {
                        f64::NAN
                    }
                } else {
                    -c.mz[k] / c.fy[k]
                }
            })
            .collect();
        let fy_at = |a: f64| model.evaluate(&spec.point(fz, 0.0, a, g)).map(|o| o.fy);
        let mz_at = |a: f64| model.evaluate(&spec.point(fz, 0.0, a, g)).map(|o| o.mz);
        let (alpha_fy_peak, fy_peak, inside) = peak(&|a| fy_at(a).map(|v| -v), 0.0, a_hi, n)?;
        let (_, fy_peak_neg, _) = peak(&|a| fy_at(-a), 0.0, a_lo, n)?;
        let (alpha_mz_peak, mz_peak, _) = peak(&mz_at, 0.0, a_hi, n)?;
        let op0 = spec.point(fz, 0.0, 0.0, g);
        let d0 = model.derivative(&op0, Input::Alpha)?;
        let energy_to_peak = integrate(&|a| fy_at(a).map(f64::abs), 0.0, alpha_fy_peak)?;
        // longitudinal sweep
        let mut l = LongitudinalCurve {
            load: fz,
            kappa: kappas.clone(),
            fx: Vec::with_capacity(kappas.len()),
            dfx_dkappa: Vec::with_capacity(kappas.len()),
        };
        for &k in &kappas {
            let op = spec.point(fz, k, 0.0, g);
            l.fx.push(model.evaluate(&op)?.fx);
            l.dfx_dkappa.push(model.derivative(&op, Input::Kappa)?.fx);
        }
        let fx_at = |k: f64| model.evaluate(&spec.point(fz, k, 0.0, g)).map(|o| o.fx);
        let (kappa_fx_peak, fx_peak, fx_inside) = peak(&fx_at, 0.0, k_hi, n)?;
        let (_, fx_peak_brake, _) = peak(&|k| fx_at(-k).map(|v| -v), 0.0, k_lo, n)?;
        let slip_stiffness = model.derivative(&op0, Input::Kappa)?.fx;
        let camber_stiffness = model.derivative(&op0, Input::Gamma)?.fy;
        let cornering_stiffness = -d0.fy;
        loads.push(LoadSummary {
            load: fz,
            fy_peak,
            alpha_fy_peak,
            fy_peak_neg,
            fy_peak_inside: inside,
            alpha_range: a_hi,
            fx_peak_inside: fx_inside,
            kappa_range: k_hi,
            mu_y: fy_peak / fz,
            cornering_stiffness,
            cornering_coefficient: cornering_stiffness / fz,
            camber_stiffness,
            mz_peak,
            alpha_mz_peak,
            // the model's own trail at zero slip where it gives one; else t(0) = -Mz/Fy ->
            // -(dMz/dalpha) / (dFy/dalpha) where both vanish (no shifts)
            trail_zero: if model_trails.iter().any(|t| *t != 0.0) {
                model.evaluate(&op0)?.trail
            } else {
                -d0.mz / d0.fy
            },
            energy_to_peak,
            fx_peak,
            kappa_fx_peak,
            fx_peak_brake,
            mu_x: fx_peak / fz,
            slip_stiffness,
        });
        for &a in &spec.ellipse_alphas {
            let mut e = EllipseCurve {
                load: fz,
                alpha: a,
                kappa: kappas.clone(),
                fx: Vec::with_capacity(kappas.len()),
                fy: Vec::with_capacity(kappas.len()),
            };
            for &k in &kappas {
                let o = model.evaluate(&spec.point(fz, k, a, g))?;
                e.fx.push(o.fx);
                e.fy.push(o.fy);
            }
            ellipse.push(e);
        }
        for (k, a) in alphas.iter().enumerate().filter(|(_, a)| held(**a, a_lo, a_hi)) {
            let _ = a;
            for v in [
                &mut c.fy,
                &mut c.mz,
                &mut c.mx,
                &mut c.trail,
                &mut c.dmz_dalpha,
                &mut c.mzr,
                &mut c.dfy_dalpha,
                &mut c.dfy_dgamma,
            ] {
                v[k] = f64::NAN;
            }
        }
        for (k, _) in kappas.iter().enumerate().filter(|(_, x)| held(**x, k_lo, k_hi)) {
            l.fx[k] = f64::NAN;
            l.dfx_dkappa[k] = f64::NAN;
        }
        lateral.push(c);
        longitudinal.push(l);
    }
    let fzs: Vec<f64> = loads.iter().map(|s| s.load).collect();
    let load_sensitivity_y = Line::fit(&fzs, &loads.iter().map(|s| s.mu_y).collect::<Vec<_>>());
    let load_sensitivity_x = Line::fit(&fzs, &loads.iter().map(|s| s.mu_x).collect::<Vec<_>>());
    // the camber and pressure families at the middle load
    let family_load = spec.loads.get(spec.loads.len() / 2).copied().unwrap_or(model.nominal_load());
    let at = |gamma: f64, p: f64, fz: f64, a: f64| OperatingPoint {
        p,
        ..spec.point(fz, 0.0, a, gamma)
    };
    let peak_fy = |gamma: f64, p: f64, fz: f64| -> Result<f64, ModelError> {
        Ok(peak(&|a| model.evaluate(&at(gamma, p, fz, a)).map(|o| -o.fy), 0.0, a_hi, n)?.1)
    };
    let family = |value: f64, gamma: f64, p: f64| -> Result<FamilyCurve, ModelError> {
        let fy = alphas
            .iter()
            .map(|a| match held(*a, a_lo, a_hi) {
                true => Ok(f64::NAN),
                false => model.evaluate(&at(gamma, p, family_load, *a)).map(|o| o.fy),
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(FamilyCurve {
            value,
            fy,
            fy_peak: peak_fy(gamma, p, family_load)?,
        })
    };
    let camber_family = spec
        .family_inclinations
        .iter()
        .map(|gm| family(*gm, *gm, spec.pressure))
        .collect::<Result<Vec<_>, ModelError>>()?;
    let pressure_family = spec
        .family_pressures
        .iter()
        .map(|p| family(*p, g, *p))
        .collect::<Result<Vec<_>, ModelError>>()?;
    // only the peaks: no sweep is kept for these
    let mu_by_pressure = spec
        .family_pressures
        .iter()
        .map(|p| {
            let mu = spec
                .loads
                .iter()
                .map(|fz| peak_fy(g, *p, *fz).map(|f| f / fz))
                .collect::<Result<Vec<_>, ModelError>>()?;
            Ok((*p, mu))
        })
        .collect::<Result<Vec<_>, ModelError>>()?;
    Ok(Characteristics {
        family_load,
        camber_family,
        pressure_family,
        mu_by_pressure,
        name: model.name(),
        spec: spec.clone(),
        loads,
        load_sensitivity_y,
        load_sensitivity_x,
        lateral,
        longitudinal,
        ellipse,
        sources: model.sources(),
        slip_angle_range: (-a_lo, a_hi),
        slip_ratio_range: (-k_lo, k_hi),
    })
}

/// Whether `x` lies beyond the range -lo..hi by more than rounding (the model holds it there).
fn held(x: f64, lo: f64, hi: f64) -> bool {
    x > hi * (1.0 + 1e-12) || x < -lo * (1.0 + 1e-12)
}

/// One set-up of a design of experiments: the tyre's operating condition and the steering
/// geometry's mechanical (caster) trail.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Setup {
    /// Vertical load \[N\].
    pub load: f64,
    /// Inclination \[rad\].
    pub inclination: f64,
    /// Inflation pressure \[Pa\] (0: the model's own).
    pub pressure: f64,
    /// Forward speed [m/s].
    pub speed: f64,
    /// Mechanical trail at the ground \[m\]: with the pneumatic trail it gives the steering moment.
    pub caster_trail: f64,
}

/// The responses of one set-up (positive-slip side, magnitudes as in [`LoadSummary`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Responses {
    /// Peak lateral force on the positive-slip side \[N\] (in ISO-W a positive inclination adds
    /// camber thrust on this side).
    pub peak_fy: f64,
    /// Peak lateral force magnitude on the negative-slip side \[N\].
    pub peak_fy_neg: f64,
    /// Slip angle of the peak lateral force \[rad\].
    pub alpha_fy_peak: f64,
    /// Lateral friction coefficient [-].
    pub mu_y: f64,
    /// Cornering stiffness at zero slip [N/rad].
    pub cornering_stiffness: f64,
    /// Peak aligning moment [N m].
    pub mz_peak: f64,
    /// Slip angle of the peak aligning moment \[rad\].
    pub alpha_mz_peak: f64,
    /// Peak steering moment Mz - t_c Fy (pneumatic plus mechanical trail times the force) [N m].
    pub steer_moment_peak: f64,
    /// Slip angle of the peak steering moment \[rad\].
    pub alpha_steer_peak: f64,
    /// alpha of the steering-moment peak over alpha of the lateral-force peak: seed 001's caster
    /// rule wants it just under 1 (the moment falls off just before the force saturates).
    pub steer_peak_ratio: f64,
}

/// The responses of `model` at one set-up, over slip angles (0, alpha_max] sampled at `n`
/// points and refined. The steering moment about the axis is Mz - t_c Fy (seed 001, §2.6:
/// "the sum of pneumatic trail and caster trail, multiplied by the lateral force").
pub fn responses(model: &dyn TireModel, s: &Setup, alpha_max: f64, n: usize) -> Result<Responses, ModelError> {
    let op = |a: f64| OperatingPoint {
        fz: s.load,
        kappa: 0.0,
        alpha: a,
        gamma: s.inclination,
        phit: 0.0,
        vx: s.speed,
        p: s.pressure,
    };
    let fy = |a: f64| model.evaluate(&op(a)).map(|o| -o.fy);
    let mz = |a: f64| model.evaluate(&op(a)).map(|o| o.mz);
    let ms = |a: f64| model.evaluate(&op(a)).map(|o| o.mz - s.caster_trail * o.fy);
    let (alpha_fy_peak, peak_fy, _) = peak(&fy, 0.0, alpha_max, n)?;
    let (_, peak_fy_neg, _) = peak(&|a| fy(-a).map(|v| -v), 0.0, alpha_max, n)?;
    let (alpha_mz_peak, mz_peak, _) = peak(&mz, 0.0, alpha_max, n)?;
    let (alpha_steer_peak, steer_moment_peak, _) = peak(&ms, 0.0, alpha_max, n)?;
    let cornering_stiffness = -model.derivative(&op(0.0), Input::Alpha)?.fy;
    Ok(Responses {
        peak_fy,
        peak_fy_neg,
        alpha_fy_peak,
        mu_y: peak_fy / s.load,
        cornering_stiffness,
        mz_peak,
        alpha_mz_peak,
        steer_moment_peak,
        alpha_steer_peak,
        steer_peak_ratio: alpha_steer_peak / alpha_fy_peak,
    })
}

/// The maximum of `f` over `[lo, hi]`: the best of `n` samples, refined by golden-section search
/// on its neighbours. Returns (argument, value, whether the maximum is inside the interval).
pub fn peak(f: &dyn Fn(f64) -> Result<f64, ModelError>, lo: f64, hi: f64, n: usize) -> Result<(f64, f64, bool), ModelError> {
    let n = n.max(3);
    let xs: Vec<f64> = (0..n).map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64).collect();
    let mut best = (0, f64::NEG_INFINITY);
    for (i, &x) in xs.iter().enumerate() {
        let v = f(x)?;
        if v > best.1 {
            best = (i, v);
        }
    }
    let i = best.0;
    if !best.1.is_finite() {
        // nothing to maximise (a model without this quantity gives NaN)
        return Ok((f64::NAN, f64::NAN, false));
    }
    if i == n - 1 {
        return Ok((hi, best.1, false));
    }
    let (mut a, mut b) = (xs[i.saturating_sub(1)], xs[i + 1]);
    let r = (5f64.sqrt() - 1.0) / 2.0;
    let mut c = b - r * (b - a);
    let mut d = a + r * (b - a);
    let (mut fc, mut fd) = (f(c)?, f(d)?);
    let tol = 1e-9 * (hi - lo).abs().max(f64::MIN_POSITIVE);
    while (b - a).abs() > tol {
        if fc > fd {
            b = d;
            d = c;
            fd = fc;
            c = b - r * (b - a);
            fc = f(c)?;
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + r * (b - a);
            fd = f(d)?;
        }
    }
    let x = 0.5 * (a + b);
    let v = f(x)?;
    // a maximum at the sampled start of the interval is not an interior peak
    Ok((x, v, i > 0 || x > lo + 10.0 * tol))
}

/// The integral of `f` over `[a, b]` by composite 8-point Gauss–Legendre quadrature on 32 panels.
pub fn integrate(f: &dyn Fn(f64) -> Result<f64, ModelError>, a: f64, b: f64) -> Result<f64, ModelError> {
    // nodes and weights of the 8-point rule on [-1, 1] (Abramowitz & Stegun, table 25.4)
    const X: [f64; 4] = [
        0.183_434_642_495_649_8,
        0.525_532_409_916_329,
        0.796_666_477_413_626_7,
        0.960_289_856_497_536_3,
    ];
    const W: [f64; 4] = [
        0.362_683_783_378_362,
        0.313_706_645_877_887_3,
        0.222_381_034_453_374_5,
        0.101_228_536_290_376_3,
    ];
    const PANELS: usize = 32;
    let h = (b - a) / PANELS as f64;
    let mut sum = 0.0;
    for p in 0..PANELS {
        let mid = a + (p as f64 + 0.5) * h;
        for k in 0..4 {
            let dx = 0.5 * h * X[k];
            sum += W[k] * (f(mid - dx)? + f(mid + dx)?);
        }
    }
    Ok(0.5 * h * sum)
}

#[cfg(test)]
mod tests {
    use super::*;
    use kingpin_tire::TireOutput;

    /// A tyre with known answers: Fy = -D sin(C atan(B alpha)) + Cg gamma, Fx = Dx sin(Cx atan(Bx
    /// kappa)), Mz = Dm sin(Cm atan(Bm alpha)); D = mu(Fz) Fz with mu falling linearly in load.
    struct Bcd;
    const B: f64 = 10.0;
    const C: f64 = 1.4;
    const MU0: f64 = 1.6;
    const KMU: f64 = 0.2;
    const F0: f64 = 4000.0;
    const CG: f64 = -800.0;
    impl Bcd {
        fn mu(fz: f64) -> f64 {
            MU0 * (1.0 - KMU * (fz / F0 - 1.0))
        }
    }
    impl TireModel for Bcd {
        fn evaluate(&self, op: &OperatingPoint) -> Result<TireOutput, ModelError> {
            let d = Bcd::mu(op.fz) * op.fz;
            Ok(TireOutput {
                fy: -d * (C * (B * op.alpha).atan()).sin() + CG * op.gamma,
                fx: 0.9 * d * (1.6 * (12.0 * op.kappa).atan()).sin(),
                mz: 0.02 * d * (1.8 * (8.0 * op.alpha).atan()).sin(),
                fz: op.fz,
                ..TireOutput::default()
            })
        }
        fn nominal_load(&self) -> f64 {
            F0
        }
        fn unloaded_radius(&self) -> f64 {
            0.25
        }
    }

    #[test]
    fn a_pure_bcd_curve_gives_its_known_numbers() {
        let m = Bcd;
        let spec = Spec::for_model(&m);
        let ch = characteristics(&m, &spec).unwrap();
        let alpha_peak = (std::f64::consts::PI / (2.0 * C)).tan() / B;
        for s in &ch.loads {
            let d = Bcd::mu(s.load) * s.load;
            assert!((s.fy_peak - d).abs() < 1e-9 * d, "{s:?}");
            assert!((s.alpha_fy_peak - alpha_peak).abs() < 1e-6, "{} vs {alpha_peak}", s.alpha_fy_peak);
            assert!(s.fy_peak_inside);
            assert!((s.fy_peak_neg - d).abs() < 1e-9 * d);
            assert!((s.mu_y - Bcd::mu(s.load)).abs() < 1e-12);
            // C_alpha = B C D, exactly (Richardson on a smooth curve: 1e-9)
            assert!(
                (s.cornering_stiffness - B * C * d).abs() < 1e-8 * B * C * d,
                "{} vs {}",
                s.cornering_stiffness,
                B * C * d
            );
            assert!((s.cornering_coefficient - B * C * Bcd::mu(s.load)).abs() < 1e-8 * B * C);
            assert!((s.camber_stiffness - CG).abs() < 1e-6);
            let am = (std::f64::consts::PI / 3.6).tan() / 8.0;
            assert!((s.alpha_mz_peak - am).abs() < 1e-6 && (s.mz_peak - 0.02 * d).abs() < 1e-9 * d);
            // t(0) = -Mz'(0) / Fy'(0) = (0.02 d 1.8 8) / (B C d)
            assert!((s.trail_zero - 0.02 * 1.8 * 8.0 / (B * C)).abs() < 1e-9);
            assert!((s.fx_peak - 0.9 * d).abs() < 1e-9 * d && (s.fx_peak_brake - 0.9 * d).abs() < 1e-9 * d);
            assert!((s.kappa_fx_peak - (std::f64::consts::PI / 3.2).tan() / 12.0).abs() < 1e-6);
            assert!((s.slip_stiffness - 0.9 * d * 1.6 * 12.0).abs() < 1e-8 * d * 20.0);
            // area under D sin(C atan(B a)) from 0 to the peak found (the argmax of a flat top is
            // known to about 1e-8 only), by an independent fine midpoint sum
            let m_steps = 200_000;
            let h = s.alpha_fy_peak / m_steps as f64;
            let area: f64 = (0..m_steps).map(|i| d * (C * (B * (i as f64 + 0.5) * h).atan()).sin() * h).sum();
            assert!((s.energy_to_peak - area).abs() < 1e-8 * area, "{} vs {area}", s.energy_to_peak);
        }
        // mu falls linearly: slope -MU0 KMU / F0 exactly, R^2 = 1
        let ls = ch.load_sensitivity_y;
        assert!((ls.slope + MU0 * KMU / F0).abs() < 1e-15, "{ls:?}");
        assert!((ls.r2 - 1.0).abs() < 1e-12);
        // the curves: instantaneous stiffness falls from B C D to zero at the peak
        let c = &ch.lateral[3];
        let mid = c.alpha.len() / 2;
        assert_eq!(c.alpha[mid], 0.0);
        assert!((c.dfy_dalpha[mid] + B * C * c.load * Bcd::mu(c.load)).abs() < 1e-6 * c.load);
        // at Fy = 0 the trail is its limit from the slopes, the summary's trail at zero slip,
        // and the curve is smooth through it (no spike from the 0/0)
        assert!(c.trail_from_slopes[mid] && !c.trail_from_slopes[0]);
        let s3 = &ch.loads[3];
        assert!(
            (c.trail[mid] - s3.trail_zero).abs() < 1e-12,
            "{} vs {}",
            c.trail[mid],
            s3.trail_zero
        );
        let step = c.trail.windows(2).map(|w| (w[1] - w[0]).abs()).fold(0.0, f64::max);
        assert!(step < 0.1 * c.trail[mid].abs(), "largest step {step} against {}", c.trail[mid]);
        assert_eq!(ch.ellipse.len(), spec.loads.len() * spec.ellipse_alphas.len());
    }

    #[test]
    fn a_force_still_rising_at_the_end_has_no_interior_peak() {
        let f = |x: f64| Ok(x.atan());
        let (x, v, inside) = peak(&f, 0.0, 1.0, 11).unwrap();
        assert_eq!((x, v, inside), (1.0, 1f64.atan(), false));
        let (x, _, inside) = peak(&|x: f64| Ok(-(x - 0.3).powi(2)), 0.0, 1.0, 11).unwrap();
        assert!((x - 0.3).abs() < 1e-8 && inside);
        let (x, v, inside) = peak(&|_| Ok(f64::NAN), 0.0, 1.0, 11).unwrap();
        assert!(x.is_nan() && v.is_nan() && !inside);
        let i = integrate(&|x: f64| Ok(x.powi(15)), 0.0, 2.0).unwrap();
        assert!((i - 2f64.powi(16) / 16.0).abs() < 1e-10);
    }

    #[test]
    fn steering_moment_peak_moves_towards_the_force_peak_with_caster_trail() {
        let m = Bcd;
        let base = Setup {
            load: 4000.0,
            inclination: 0.0,
            pressure: 0.0,
            speed: 16.7,
            caster_trail: 0.0,
        };
        let r0 = responses(&m, &base, 15f64.to_radians(), 121).unwrap();
        // no mechanical trail: the steering moment is the aligning moment
        assert!((r0.alpha_steer_peak - r0.alpha_mz_peak).abs() < 1e-6 && (r0.steer_moment_peak - r0.mz_peak).abs() < 1e-9);
        let mut last = r0.steer_peak_ratio;
        for t in [0.005, 0.01, 0.02, 0.05] {
            let r = responses(&m, &Setup { caster_trail: t, ..base }, 15f64.to_radians(), 121).unwrap();
            assert!(
                r.steer_peak_ratio > last && r.steer_peak_ratio <= 1.0 + 1e-6,
                "{t}: {}",
                r.steer_peak_ratio
            );
            last = r.steer_peak_ratio;
            // Mz - t Fy at the force peak is at least Mz there plus t times the peak
            let d = Bcd::mu(4000.0) * 4000.0;
            assert!(r.steer_moment_peak >= t * d);
        }
        assert!((r0.peak_fy - Bcd::mu(4000.0) * 4000.0).abs() < 1e-6);
    }
}
