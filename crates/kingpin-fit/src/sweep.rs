//! Curve fits per sweep of a segmented run: the per-condition characteristics seed 001 reads
//! off its polynomial fits, and the starting values of the staged Magic Formula fits.

use crate::curve::{fit_magic, quality, CurveKind, MagicCurve, Poly, Quality};
use kingpin_data::segment::{Kind, Segmentation, Swept};
use kingpin_data::{Run, Signal};
use serde::Serialize;

/// The fits of one sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepFit {
    /// Index of the segment in the segmentation.
    pub segment: usize,
    /// Kind of the segment.
    pub kind: Kind,
    /// Swept variable (slip angle: y = Fy; slip ratio: y = Fx).
    pub swept: Swept,
    /// Load level \[N\].
    pub load_n: f64,
    /// Pressure level \[Pa\].
    pub pressure_pa: f64,
    /// Inclination level \[rad\].
    pub inclination_rad: f64,
    /// The Magic Formula curve.
    pub magic: MagicCurve,
    /// The polynomial of the requested order, if asked for.
    pub poly: Option<Poly>,
    /// dy/dx of the curve at zero slip: cornering stiffness [N/rad] or slip stiffness \[N\].
    pub stiffness_at_zero: f64,
    /// Largest |y| of the curve over the sweep's range and the slip where it occurs.
    pub peak: (f64, f64),
    /// The swept variable's range in the sweep (lowest, highest).
    pub range: (f64, f64),
    /// Quality of the curve against the sweep.
    pub quality: Quality,
    /// Whether the curve fit converged.
    pub converged: bool,
}

/// Fit every sweep (warm-up sweeps only if `include_warmup`). `poly_order` adds a polynomial.
pub fn fit_sweeps(run: &Run, seg: &Segmentation, poly_order: Option<usize>, include_warmup: bool) -> Vec<SweepFit> {
    use rayon::prelude::*;
    seg.segments
        .par_iter()
        .enumerate()
        .filter_map(|(k, s)| {
            if (s.kind == Kind::Warmup && !include_warmup) || s.kind == Kind::Excluded {
                return None;
            }
            let (xs, ys, kind) = match s.swept {
                Swept::SlipAngle => (run.signal(Signal::SlipAngle)?, run.signal(Signal::Fy)?, CurveKind::Lateral),
                Swept::SlipRatio => (run.signal(Signal::SlipRatio)?, run.signal(Signal::Fx)?, CurveKind::Longitudinal),
            };
            let (x, y) = (&xs[s.start..s.end], &ys[s.start..s.end]);
            let (magic, rep) = fit_magic(x, y, kind)?;
            let (lo, hi) = x
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
            let mut peak = (0.0f64, 0.0f64);
            for i in 0..=400 {
                let xi = lo + (hi - lo) * i as f64 / 400.0;
                let v = magic.eval(xi);
                if v.abs() > peak.0.abs() {
                    peak = (v, xi);
                }
            }
            Some(SweepFit {
                segment: k,
                kind: s.kind,
                swept: s.swept,
                load_n: s.load_n,
                pressure_pa: s.pressure_pa,
                inclination_rad: s.inclination_rad,
                magic,
                poly: poly_order.and_then(|o| Poly::fit(x, y, o)),
                stiffness_at_zero: magic.derivative(0.0),
                peak,
                range: (lo, hi),
                quality: quality(y, |i| magic.eval(x[i])),
                converged: rep.termination.converged(),
            })
        })
        .collect()
}

/// Which per-sweep curve a [`SweepTire`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum CurveChoice {
    /// The polynomial of each sweep (seed 001's polyfit); needs the sweeps fitted with an order.
    Poly,
    /// The basic Magic Formula curve of each sweep.
    Magic,
}

/// A load level, its curve and the slip range the curve holds for.
type LoadCurve = (f64, Curve, (f64, f64));

#[derive(Debug, Clone, PartialEq, Serialize)]
enum Curve {
    Poly(Poly),
    Magic(MagicCurve),
}

impl Curve {
    fn eval(&self, x: f64, range: (f64, f64)) -> f64 {
        // a polynomial is only meaningful over the sweep it was fitted to
        let x = x.clamp(range.0, range.1);
        match self {
            Curve::Poly(p) => p.eval(x),
            Curve::Magic(m) => m.eval(x),
        }
    }
}

/// A tyre made of the per-sweep curves of one test condition (pressure and inclination): Fy
/// against slip angle and Fx against slip ratio at each measured load, interpolated linearly in
/// load (proportionally to the load below the lowest, linearly extrapolated above the highest).
/// This is the model seed 001 reads its characteristics off; it implements `TireModel`, so the
/// characteristics module treats it like any other tyre.
///
/// It knows no moments (they come out NaN), no combined slip (Fy uses the slip angle only, Fx
/// the slip ratio only), no camber or pressure sensitivity (one condition), and holds each curve
/// at its end value outside the slip range the sweep covered.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepTire {
    /// Name (the source and the condition).
    pub name: String,
    /// The condition's pressure \[Pa\] and inclination \[rad\].
    pub pressure_pa: f64,
    /// Inclination \[rad\].
    pub inclination_rad: f64,
    lateral: Vec<LoadCurve>,
    longitudinal: Vec<LoadCurve>,
    radius: f64,
}

impl SweepTire {
    /// From the sweep fits of a run: the sweeps (not warm-ups) within 3 kPa and 0.3 deg of the
    /// condition asked (default: the median pressure of the slip-angle sweeps and the inclination
    /// nearest zero), one per load level (the first). None if no slip-angle sweep matches, or
    /// with `Poly` when the sweeps carry no polynomial.
    pub fn from_sweeps(
        name: &str,
        sweeps: &[SweepFit],
        seg: &Segmentation,
        choice: CurveChoice,
        pressure: Option<f64>,
        inclination: Option<f64>,
        radius: f64,
    ) -> Option<SweepTire> {
        let lat: Vec<&SweepFit> = sweeps
            .iter()
            .filter(|f| f.swept == Swept::SlipAngle && f.kind != Kind::Warmup)
            .collect();
        let mut ps: Vec<f64> = lat.iter().map(|f| f.pressure_pa).collect();
        ps.sort_by(f64::total_cmp);
        let p = pressure.or_else(|| ps.get(ps.len() / 2).copied())?;
        let g = inclination.unwrap_or_else(|| {
            lat.iter()
                .map(|f| f.inclination_rad)
                .min_by(|a, b| a.abs().total_cmp(&b.abs()))
                .unwrap_or(0.0)
        });
        let at = |f: &&SweepFit| (f.pressure_pa - p).abs() < 3000.0 && (f.inclination_rad - g).abs() < 0.3f64.to_radians();
        // One curve a load: of the sweeps at a load, the widest; a piece of a sweep (cut by the
        // file's start or end) spanning less than half the widest sweep is no curve of the tyre.
        let pick = |fits: Vec<&SweepFit>| -> Option<Vec<LoadCurve>> {
            let span = |f: &SweepFit| f.range.1 - f.range.0;
            let mut fits: Vec<&SweepFit> = fits.into_iter().filter(at).collect();
            let widest = fits.iter().map(|f| span(f)).fold(0.0f64, f64::max);
            fits.retain(|f| span(f) >= 0.5 * widest);
            fits.sort_by(|a, b| span(b).total_cmp(&span(a)));
            let mut out: Vec<LoadCurve> = Vec::new();
            for f in fits {
                if out.iter().any(|(l, _, _)| (l - f.load_n).abs() < 0.05 * f.load_n.abs().max(1.0)) {
                    continue;
                }
                let curve = match choice {
                    CurveChoice::Poly => Curve::Poly(f.poly.clone()?),
                    CurveChoice::Magic => Curve::Magic(f.magic),
                };
                let range = match &curve {
                    Curve::Poly(p) => (p.shift - p.scale, p.shift + p.scale),
                    Curve::Magic(_) => f.range,
                };
                out.push((f.load_n, curve, range));
            }
            out.sort_by(|a, b| a.0.total_cmp(&b.0));
            Some(out)
        };
        let lateral = pick(lat)?;
        if lateral.is_empty() {
            return None;
        }
        let longitudinal = pick(
            sweeps
                .iter()
                .filter(|f| {
                    f.swept == Swept::SlipRatio && f.kind != Kind::Warmup && seg.segments[f.segment].fixed_slip.abs() < 0.5f64.to_radians()
                })
                .collect(),
        )
        .unwrap_or_default();
        Some(SweepTire {
            name: format!(
                "{name} ({} sweeps, {:.1} kPa, IA {:.1} deg)",
                match choice {
                    CurveChoice::Poly => "polynomial",
                    CurveChoice::Magic => "Magic Formula curve",
                },
                p / 1e3,
                g.to_degrees() + 0.0
            ),
            pressure_pa: p,
            inclination_rad: g,
            lateral,
            longitudinal,
            radius,
        })
    }

    /// The measured load levels of the lateral sweeps \[N\].
    pub fn loads(&self) -> Vec<f64> {
        self.lateral.iter().map(|l| l.0).collect()
    }

    fn interpolate(curves: &[LoadCurve], fz: f64, x: f64) -> f64 {
        match curves.len() {
            0 => f64::NAN,
            1 => curves[0].1.eval(x, curves[0].2) * fz / curves[0].0,
            n => {
                if fz <= curves[0].0 {
                    return curves[0].1.eval(x, curves[0].2) * fz / curves[0].0;
                }
                let i = curves.iter().position(|c| c.0 >= fz).unwrap_or(n - 1).max(1);
                let (a, b) = (&curves[i - 1], &curves[i]);
                let t = (fz - a.0) / (b.0 - a.0);
                (1.0 - t) * a.1.eval(x, a.2) + t * b.1.eval(x, b.2)
            }
        }
    }
}

impl kingpin_tire::TireModel for SweepTire {
    fn evaluate(&self, op: &kingpin_tire::OperatingPoint) -> Result<kingpin_tire::TireOutput, kingpin_tire::ModelError> {
        if !op.is_finite() {
            return Err(kingpin_tire::ModelError::Other("input is not finite".into()));
        }
        Ok(kingpin_tire::TireOutput {
            fx: Self::interpolate(&self.longitudinal, op.fz, op.kappa),
            fy: Self::interpolate(&self.lateral, op.fz, op.alpha),
            fz: op.fz,
            mx: f64::NAN,
            my: f64::NAN,
            mz: f64::NAN,
            mzr: f64::NAN,
            trail: f64::NAN,
            kappa: op.kappa,
            alpha: op.alpha,
            gamma: op.gamma,
            vx: op.vx,
            p: self.pressure_pa,
            ..kingpin_tire::TireOutput::default()
        })
    }
    /// Richardson differences in load and slip; NaN for inclination, pressure, speed and turn
    /// slip, which one condition's curves know nothing about.
    fn derivative(
        &self,
        op: &kingpin_tire::OperatingPoint,
        wrt: kingpin_tire::Input,
    ) -> Result<kingpin_tire::TireOutput, kingpin_tire::ModelError> {
        use kingpin_tire::Input;
        match wrt {
            Input::Fz | Input::Alpha | Input::Kappa => kingpin_tire::richardson(self, op, wrt),
            Input::Gamma | Input::P | Input::Vx | Input::Phit => Ok(kingpin_tire::TireOutput::from_array(&[f64::NAN; 30])),
        }
    }
    /// The measured loads and the slip ranges every load's sweep covers (beyond them each curve
    /// is held at its end value, which is no measurement).
    fn validity(&self) -> Option<kingpin_tire::Validity> {
        let common = |curves: &[LoadCurve]| {
            (!curves.is_empty()).then(|| {
                curves
                    .iter()
                    .fold((f64::NEG_INFINITY, f64::INFINITY), |(lo, hi), c| (lo.max(c.2 .0), hi.min(c.2 .1)))
            })
        };
        let loads = self.loads();
        Some(kingpin_tire::Validity {
            load: (
                loads.iter().copied().fold(f64::INFINITY, f64::min),
                loads.iter().copied().fold(0.0, f64::max),
            ),
            inclination: (self.inclination_rad, self.inclination_rad),
            pressure: None,
            slip_angle: common(&self.lateral),
            slip_ratio: common(&self.longitudinal),
        })
    }
    fn nominal_load(&self) -> f64 {
        let l = self.loads();
        l.get(l.len() / 2).copied().unwrap_or(f64::NAN)
    }
    fn nominal_pressure(&self) -> Option<f64> {
        Some(self.pressure_pa)
    }
    fn unloaded_radius(&self) -> f64 {
        self.radius
    }
    fn name(&self) -> String {
        self.name.clone()
    }
}
