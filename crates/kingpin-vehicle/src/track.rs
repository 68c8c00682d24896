//! Tracks: the curvature along the distance at a uniform step, closed (a lap that ends where it
//! starts) or open (a sprint).

use crate::VehicleError;
use serde::Serialize;

/// A track: curvature [1/m] at `step` intervals from 0 to `length`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Track {
    /// Its name.
    pub name: String,
    /// The step \[m\].
    pub step: f64,
    /// Curvature at each point, `length / step + 1` points [1/m] (sign: the turn's direction,
    /// left positive).
    pub curvature: Vec<f64>,
    /// Whether the end joins the start (a flying lap may start at the end's speed).
    pub closed: bool,
}

/// Below this radius a track point is a kink in the points, not a corner \[m\].
pub const MIN_RADIUS: f64 = 2.0;

impl Track {
    /// Its length \[m\].
    pub fn length(&self) -> f64 {
        self.step * (self.curvature.len().saturating_sub(1)) as f64
    }

    /// From (distance \[m\], curvature [1/m]) points, distances rising, resampled at `step` by
    /// linear interpolation; `closed` for a lap. A radius below [`MIN_RADIUS`] or distances not
    /// rising are errors naming the point (1-based).
    pub fn from_curvature(name: &str, points: &[(f64, f64)], step: f64, closed: bool) -> Result<Track, VehicleError> {
        if points.len() < 2 {
            return Err(VehicleError::Track(format!(
                "{name}: {} points; a track needs two at least",
                points.len()
            )));
        }
        if !(step > 0.0 && step.is_finite()) {
            return Err(VehicleError::Track(format!("{name}: step {step} m must be positive")));
        }
        for (i, p) in points.iter().enumerate() {
            if !(p.0.is_finite() && p.1.is_finite()) {
                return Err(VehicleError::Track(format!("{name}: point {}: not a number", i + 1)));
            }
            if p.1.abs() > 1.0 / MIN_RADIUS {
                return Err(VehicleError::Track(format!(
                    "{name}: point {} (at {} m): radius {:.3} m, below {MIN_RADIUS} m: a kink in the points, not a corner (curvature in 1/km, or degrees?)",
                    i + 1,
                    p.0,
                    1.0 / p.1.abs()
                )));
            }
        }
        if let Some((i, _)) = points.windows(2).enumerate().find(|(_, w)| !(w[1].0 > w[0].0)) {
            return Err(VehicleError::Track(format!(
                "{name}: point {}: distance {} m does not rise from {} m",
                i + 2,
                points[i + 1].0,
                points[i].0
            )));
        }
        let (s0, s1) = (points[0].0, points[points.len() - 1].0);
        let n = ((s1 - s0) / step).round() as usize;
        let step = (s1 - s0) / n.max(1) as f64;
        let mut k = 0;
        let curvature = (0..=n)
            .map(|i| {
                let s = s0 + step * i as f64;
                while k + 2 < points.len() && points[k + 1].0 < s {
                    k += 1;
                }
                let (a, b) = (points[k], points[k + 1]);
                let t = ((s - a.0) / (b.0 - a.0)).clamp(0.0, 1.0);
                a.1 + t * (b.1 - a.1)
            })
            .collect();
        Ok(Track {
            name: name.into(),
            step,
            curvature,
            closed,
        })
    }

    /// Straights (`radius` None) and arcs (radius \[m\], positive left, through `angle` \[rad\]) one after
    /// the other, as (length or angle, radius) segments.
    pub fn from_segments(name: &str, segments: &[Segment], step: f64, closed: bool) -> Result<Track, VehicleError> {
        let mut pts = Vec::new();
        let mut s = 0.0;
        for (i, seg) in segments.iter().enumerate() {
            let (len, k) = match *seg {
                Segment::Straight { length } => (length, 0.0),
                Segment::Arc { radius, angle } => {
                    if radius.abs() < MIN_RADIUS {
                        return Err(VehicleError::Track(format!(
                            "{name}: segment {}: radius {radius} m below {MIN_RADIUS} m",
                            i + 1
                        )));
                    }
                    (radius.abs() * angle.abs(), radius.signum() / radius.abs())
                }
            };
            if !(len > 0.0 && len.is_finite()) {
                return Err(VehicleError::Track(format!(
                    "{name}: segment {}: length {len} m must be positive",
                    i + 1
                )));
            }
            pts.push((s, k));
            s += len;
            pts.push((s - 1e-9 * len, k));
        }
        Track::from_curvature(name, &pts, step, closed)
    }

    /// From an x, y centre line \[m\] (TUMFTM's raceline form; a closed line does not repeat its
    /// first point): the curvature of each point from its neighbours (the circle through three
    /// points), smoothed over five points, along the arc length, resampled at `step`. A closed
    /// line whose end lies more than five spacings from its start does not close, and is an
    /// error saying how far; points closer than 1 mm to the one before are an error.
    pub fn from_xy(name: &str, points: &[(f64, f64)], step: f64, closed: bool) -> Result<Track, VehicleError> {
        let n = points.len();
        if n < 5 {
            return Err(VehicleError::Track(format!(
                "{name}: {n} points; a centre line needs five at least"
            )));
        }
        let d = |a: (f64, f64), b: (f64, f64)| ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt();
        let mut seg: Vec<f64> = (1..n).map(|i| d(points[i - 1], points[i])).collect();
        if let Some(i) = seg.iter().position(|l| !(*l >= 1e-3)) {
            return Err(VehicleError::Track(format!(
                "{name}: point {} lies within 1 mm of the one before (or is not a number)",
                i + 2
            )));
        }
        let mut spacing = seg.clone();
        spacing.sort_by(f64::total_cmp);
        let median = spacing[spacing.len() / 2];
        if closed {
            let gap = d(points[n - 1], points[0]);
            if gap > 5.0 * median {
                return Err(VehicleError::Track(format!(
                    "{name}: the line does not close: its last point lies {gap:.1} m from its first ({median:.2} m between points); give a closed line, or drive it open"
                )));
            }
            seg.push(gap.max(1e-3));
        }
        let at = |i: isize| -> (f64, f64) { points[i.rem_euclid(n as isize) as usize] };
        let menger = |a: (f64, f64), b: (f64, f64), c: (f64, f64)| {
            let cross = (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0);
            2.0 * cross / (d(a, b) * d(b, c) * d(a, c))
        };
        let raw: Vec<f64> = (0..n as isize)
            .map(|i| {
                if !closed && (i == 0 || i == n as isize - 1) {
                    let j = i.clamp(1, n as isize - 2);
                    menger(at(j - 1), at(j), at(j + 1))
                } else {
                    menger(at(i - 1), at(i), at(i + 1))
                }
            })
            .collect();
        // a kink is a kink in the points as given, before the smoothing spreads it
        if let Some((i, k)) = raw.iter().enumerate().find(|(_, k)| !(k.abs() <= 1.0 / MIN_RADIUS)) {
            return Err(VehicleError::Track(format!(
                "{name}: point {} (x {:.2}, y {:.2} m): radius {:.3} m through it and its neighbours, below {MIN_RADIUS} m: a kink in the points, not a corner",
                i + 1,
                points[i].0,
                points[i].1,
                1.0 / k.abs()
            )));
        }
        let smooth: Vec<f64> = (0..n as isize)
            .map(|i| {
                let idx: Vec<isize> = (-2..=2).map(|k| i + k).filter(|j| closed || (*j >= 0 && *j < n as isize)).collect();
                idx.iter().map(|j| raw[j.rem_euclid(n as isize) as usize]).sum::<f64>() / idx.len() as f64
            })
            .collect();
        let mut s_at = vec![0.0];
        for l in &seg[..n - 1] {
            let last = *s_at.last().unwrap_or(&0.0);
            s_at.push(last + l);
        }
        let mut pts: Vec<(f64, f64)> = s_at.iter().copied().zip(smooth.iter().copied()).collect();
        if closed {
            // back to the start: the first point's curvature at the full length
            pts.push((s_at[n - 1] + seg[n - 1], smooth[0]));
        }
        Track::from_curvature(name, &pts, step, closed)
    }

    /// The Formula Student skidpad's timed lap: one circle of the centre-line radius 9.125 m (a
    /// flying lap: the car arrives at its steady speed).
    pub fn skidpad() -> Track {
        let r = 9.125;
        Track::from_segments(
            "Formula Student skidpad (9.125 m circle)",
            &[Segment::Arc {
                radius: r,
                angle: 2.0 * std::f64::consts::PI,
            }],
            0.05,
            true,
        )
        .expect("the skidpad is a track")
    }

    /// The Formula Student acceleration: 75 m from standing.
    pub fn acceleration() -> Track {
        Track::from_segments(
            "Formula Student acceleration (75 m)",
            &[Segment::Straight { length: 75.0 }],
            0.05,
            false,
        )
        .expect("the acceleration is a track")
    }
}

/// A piece of a track made of segments.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Segment {
    /// A straight of this length \[m\].
    Straight {
        /// Length \[m\].
        length: f64,
    },
    /// An arc of this radius (positive: a left turn) \[m\] through this angle \[rad\].
    Arc {
        /// Radius \[m\].
        radius: f64,
        /// Angle turned \[rad\].
        angle: f64,
    },
}
