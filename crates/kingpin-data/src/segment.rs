//! Cutting a run into sweeps at settled operating conditions.
//!
//! 1. **Blocks**: the run is cut where the time channel jumps (more than 5 median steps and
//!    0.5 s).
//! 2. **Settled stretches**: within a block, a sample is settled when the moving means (over
//!    `window_s`) of load, pressure, inclination and speed just before and just after it differ by
//!    less than their tolerances (within a window of a block's edge, the nearest sample a whole
//!    window inside decides); settled samples form candidate segments, which are cut again
//!    wherever a condition has drifted by more than its tolerance from the segment's start.
//!    A rig holding a load against the tyre's force leaves it rippling (in the real TTC run of
//!    the tests, the 0.5-s means of Fz move by about 100 N within one cycle at 2.7 kN, more than
//!    the 4 % tolerance): neighbouring pieces of a block whose medians agree within the
//!    tolerances, with no other condition between them, are one stretch again. Transients
//!    between settings fall out; stretches shorter than `min_duration_s` are dropped.
//! 3. **Sweeps**: a stretch holding several sweeps at the same conditions (no time gap, no
//!    transition between them) is split into cycles: a cycle ends at the first return to near
//!    zero after the swept variable has passed half its amplitude on each side it sweeps (the
//!    amplitude of each side on its own: a drive/brake sweep drives less far than it brakes; a
//!    side reaching less than a quarter of the other is not swept). A piece that is not a whole
//!    cycle (a stretch cut mid-sweep) joins its neighbour, so a condition's one cycle through
//!    zero is one sweep.
//!    **Swept variable**: a segment whose slip angle spans more than `min_sa_span` (5th to 95th
//!    percentile) is a slip-angle sweep; one whose slip ratio spans more than `min_sr_span` is a
//!    slip-ratio sweep; others are holds (kept out of the table).
//! 4. **Levels**: each condition's segment medians are clustered into levels (a new level where
//!    sorted values jump by more than the tolerance); segments take the level values.
//! 5. **Kinds**: the leading sweeps at the first sweep's conditions are warm-up sweeps, except the
//!    last of them, which starts the protocol proper; with `cold_margin` set, so are the leading
//!    sweeps with a cold tread (mean tread temperature more than `cold_margin` below the median
//!    sweep's), whatever their conditions. A later sweep at conditions already swept
//!    is a repeat. Everything else is a sweep.
//!
//! Designed for real TTC runs (levels not exactly nominal, uneven sweeps, a rippling load, no
//! time gaps between settings), checked on the synthetic sets, on virtual runs of the rig's own
//! protocol (`synth::Protocol::rig_like`) and on a real TTC cornering run.

use crate::run::{Run, Signal};
use serde::Serialize;

/// Tolerances and thresholds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentOptions {
    /// Load tolerance: the larger of this absolute value \[N\] ...
    pub load_abs_n: f64,
    /// ... and this fraction of the load.
    pub load_rel: f64,
    /// Pressure tolerance \[Pa\].
    pub pressure_pa: f64,
    /// Inclination tolerance \[rad\].
    pub inclination_rad: f64,
    /// Speed tolerance [m/s].
    pub speed_mps: f64,
    /// Smoothing window for the settled test \[s\].
    pub window_s: f64,
    /// Shortest segment kept \[s\].
    pub min_duration_s: f64,
    /// Smallest slip-angle span of a sweep \[rad\].
    pub min_sa_span: f64,
    /// Smallest slip-ratio span of a sweep [-].
    pub min_sr_span: f64,
    /// Cold-tread warm-up rule (opt-in; off by default, NaN): leading sweeps whose mean tread
    /// temperature (TSTC, else the first temperature channel) is more than this many degrees below
    /// the median sweep's are warm-up sweeps, whatever their conditions. Off by default because a
    /// tread that keeps warming through the first protocol sweeps makes them look cold too: on the
    /// shared synthetic drive/brake run, 8 degrees flags 6 sweeps instead of its 2 warm-ups.
    pub cold_margin: f64,
}

impl Default for SegmentOptions {
    fn default() -> Self {
        SegmentOptions {
            load_abs_n: 60.0,
            load_rel: 0.04,
            pressure_pa: 3000.0,
            inclination_rad: 0.5f64.to_radians(),
            speed_mps: 2.0 / 3.6,
            window_s: 0.5,
            min_duration_s: 2.0,
            min_sa_span: 2f64.to_radians(),
            min_sr_span: 0.04,
            cold_margin: f64::NAN,
        }
    }
}

/// What a segment is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    /// A sweep of the protocol proper.
    Sweep,
    /// A warm-up sweep before the protocol.
    Warmup,
    /// A later sweep at conditions already swept.
    Repeat,
    /// Left out by the user's selection ([`Segmentation::select`]).
    Excluded,
}

impl Kind {
    /// Whether a fit uses a segment of this kind (sweeps and repeats; warm-ups only when
    /// included, never an excluded one).
    pub fn fitted(self) -> bool {
        matches!(self, Kind::Sweep | Kind::Repeat)
    }
}

/// Conditions and sweep numbers that pick sweeps, SI: a sweep matches a list when its
/// condition is within the level tolerance of one value (load 5 % or 50 N, pressure 3 kPa,
/// inclination 0.3 deg, speed 2 km/h), or its number (1-based, as `kingpin inspect` numbers
/// them) is in `sweeps`.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Criteria {
    /// Loads \[N\].
    pub loads: Vec<f64>,
    /// Pressures \[Pa\].
    pub pressures: Vec<f64>,
    /// Inclinations \[rad\].
    pub inclinations: Vec<f64>,
    /// Speeds [m/s].
    pub speeds: Vec<f64>,
    /// Sweep numbers, 1-based.
    pub sweeps: Vec<usize>,
}

impl Criteria {
    /// No criterion given.
    pub fn is_empty(&self) -> bool {
        self.loads.is_empty()
            && self.pressures.is_empty()
            && self.inclinations.is_empty()
            && self.speeds.is_empty()
            && self.sweeps.is_empty()
    }

    /// Each given list with its values and a test of one segment (number `k`, 0-based).
    #[allow(clippy::type_complexity)]
    fn lists(&self) -> Vec<(&'static str, Vec<String>, Box<dyn Fn(usize, &Segment) -> bool + '_>)> {
        let mut out: Vec<(&'static str, Vec<String>, Box<dyn Fn(usize, &Segment) -> bool + '_>)> = Vec::new();
        if !self.loads.is_empty() {
            out.push((
                "load",
                self.loads.iter().map(|x| format!("{x:.0} N")).collect(),
                Box::new(|_, s: &Segment| self.loads.iter().any(|x| (s.load_n - x).abs() <= (0.05 * x.abs()).max(50.0))),
            ));
        }
        if !self.pressures.is_empty() {
            out.push((
                "pressure",
                self.pressures.iter().map(|x| format!("{:.1} kPa", x / 1e3)).collect(),
                Box::new(|_, s: &Segment| self.pressures.iter().any(|x| (s.pressure_pa - x).abs() <= 3e3)),
            ));
        }
        if !self.inclinations.is_empty() {
            out.push((
                "inclination",
                self.inclinations.iter().map(|x| format!("{:.2} deg", x.to_degrees())).collect(),
                Box::new(|_, s: &Segment| {
                    self.inclinations
                        .iter()
                        .any(|x| (s.inclination_rad - x).abs() <= 0.3f64.to_radians())
                }),
            ));
        }
        if !self.speeds.is_empty() {
            out.push((
                "speed",
                self.speeds.iter().map(|x| format!("{:.1} km/h", x * 3.6)).collect(),
                Box::new(|_, s: &Segment| self.speeds.iter().any(|x| (s.speed_mps - x).abs() <= 2.0 / 3.6)),
            ));
        }
        if !self.sweeps.is_empty() {
            out.push((
                "sweep",
                self.sweeps.iter().map(|x| x.to_string()).collect(),
                Box::new(|k, _: &Segment| self.sweeps.contains(&(k + 1))),
            ));
        }
        out
    }
}

/// Which sweeps a fit uses: those matching every list of `only` (all sweeps when it is empty),
/// less those matching any list of `exclude`.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Selection {
    /// Keep only the sweeps matching each given list.
    pub only: Criteria,
    /// Leave out the sweeps matching any given list.
    pub exclude: Criteria,
}

/// A selection that picks nothing it names, or leaves no sweep.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SelectionError {
    /// A value no segment has.
    #[error("{which} {value}: no sweep of the data is at it (the data's {which} levels: {levels})")]
    NoMatch {
        /// "--only load" etc.
        which: String,
        /// The value as given.
        value: String,
        /// The levels or sweep numbers the data has.
        levels: String,
    },
    /// Nothing left to fit.
    #[error("the selection leaves no sweep to fit ({total} sweeps in the data)")]
    Empty {
        /// Segments in the data.
        total: usize,
    },
}

impl Segmentation {
    /// Mark the segments `sel` does not pick [`Kind::Excluded`]. Returns how many it left out;
    /// a value that matches no segment, or a selection that leaves none to fit, is an error
    /// (nothing changed then).
    pub fn select(&mut self, sel: &Selection) -> Result<usize, SelectionError> {
        let levels = |which: &str| -> String {
            let l = &self.levels;
            let f = |v: &[f64], k: f64, d: usize| v.iter().map(|x| format!("{:.*}", d, x * k)).collect::<Vec<_>>().join(", ");
            match which {
                "load" => format!("{} N", f(&l.load_n, 1.0, 0)),
                "pressure" => format!("{} kPa", f(&l.pressure_pa, 1e-3, 1)),
                "inclination" => format!("{} deg", f(&l.inclination_rad, 180.0 / std::f64::consts::PI, 2)),
                "speed" => format!("{} km/h", f(&l.speed_mps, 3.6, 1)),
                _ => format!("1 to {}", self.segments.len()),
            }
        };
        let mut keep = vec![true; self.segments.len()];
        for (flag, crit) in [("--only", &sel.only), ("--exclude", &sel.exclude)] {
            for (which, values, test) in crit.lists() {
                // each value must pick something: test it alone
                for (i, v) in values.iter().enumerate() {
                    let one = Criteria {
                        loads: if which == "load" { vec![crit.loads[i]] } else { Vec::new() },
                        pressures: if which == "pressure" { vec![crit.pressures[i]] } else { Vec::new() },
                        inclinations: if which == "inclination" {
                            vec![crit.inclinations[i]]
                        } else {
                            Vec::new()
                        },
                        speeds: if which == "speed" { vec![crit.speeds[i]] } else { Vec::new() },
                        sweeps: if which == "sweep" { vec![crit.sweeps[i]] } else { Vec::new() },
                    };
                    let lists = one.lists();
                    let t = &lists[0].2;
                    if !self.segments.iter().enumerate().any(|(k, s)| t(k, s)) {
                        return Err(SelectionError::NoMatch {
                            which: format!("{flag} {which}"),
                            value: v.clone(),
                            levels: levels(which),
                        });
                    }
                }
                for (k, s) in self.segments.iter().enumerate() {
                    let hit = test(k, s);
                    if (flag == "--only" && !hit) || (flag == "--exclude" && hit) {
                        keep[k] = false;
                    }
                }
            }
        }
        let total = self.segments.len();
        if !self.segments.iter().zip(&keep).any(|(s, k)| *k && s.kind != Kind::Excluded) {
            return Err(SelectionError::Empty { total });
        }
        let mut n = 0;
        for (s, k) in self.segments.iter_mut().zip(keep) {
            if !k && s.kind != Kind::Excluded {
                s.kind = Kind::Excluded;
                n += 1;
            }
        }
        Ok(n)
    }
}

/// The swept variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Swept {
    /// Slip-angle sweep (cornering).
    SlipAngle,
    /// Slip-ratio sweep (drive/brake).
    SlipRatio,
}

/// One segment: samples `start..end` of the run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Segment {
    /// First sample.
    pub start: usize,
    /// One past the last sample.
    pub end: usize,
    /// Kind.
    pub kind: Kind,
    /// Swept variable.
    pub swept: Swept,
    /// Load level \[N\] (ISO-W, positive).
    pub load_n: f64,
    /// Pressure level \[Pa\].
    pub pressure_pa: f64,
    /// Inclination level \[rad\] (ISO-W).
    pub inclination_rad: f64,
    /// Speed level [m/s].
    pub speed_mps: f64,
    /// Median slip angle of a slip-ratio sweep \[rad\] (ISO-W), or median slip ratio of a slip-angle
    /// sweep.
    pub fixed_slip: f64,
}

/// Distinct levels of each condition.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Levels {
    /// Loads \[N\].
    pub load_n: Vec<f64>,
    /// Pressures \[Pa\].
    pub pressure_pa: Vec<f64>,
    /// Inclinations \[rad\].
    pub inclination_rad: Vec<f64>,
    /// Speeds [m/s].
    pub speed_mps: Vec<f64>,
}

/// Result of [`segment`].
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Segmentation {
    /// Sweeps in time order.
    pub segments: Vec<Segment>,
    /// Condition levels.
    pub levels: Levels,
    /// Settled stretches that were not sweeps (holds).
    pub holds: usize,
    /// Samples skipped because a condition or slip channel (Fz, P, IA, V, SA, SR) is not finite
    /// there; the blocks around them are segmented on their own.
    pub skipped: usize,
}

impl Segmentation {
    /// Count the warm-up sweeps as ordinary sweeps (`kingpin fit --include-warmup`).
    pub fn include_warmups(&mut self) {
        for s in &mut self.segments {
            if s.kind == Kind::Warmup {
                s.kind = Kind::Sweep;
            }
        }
    }
}

fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(|a, b| a.total_cmp(b));
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn percentile(v: &mut [f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(|a, b| a.total_cmp(b));
    v[((v.len() - 1) as f64 * q).round() as usize]
}

/// Prefix sums for O(1) window means.
struct Prefix(Vec<f64>);
impl Prefix {
    fn new(x: &[f64]) -> Self {
        let mut s = Vec::with_capacity(x.len() + 1);
        s.push(0.0);
        let mut acc = 0.0;
        for v in x {
            // (a non-finite sample counts as 0: the blocks end before it, so no mean spans it)
            if v.is_finite() {
                acc += v;
            }
            s.push(acc);
        }
        Prefix(s)
    }
    fn mean(&self, a: usize, b: usize) -> f64 {
        (self.0[b] - self.0[a]) / (b - a).max(1) as f64
    }
}

/// Cluster values into levels: sorted, a new level where the gap exceeds `tol(value)`.
fn levels(values: &[f64], tol: impl Fn(f64) -> f64) -> Vec<f64> {
    let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    v.sort_by(|a, b| a.total_cmp(b));
    let mut groups: Vec<Vec<f64>> = Vec::new();
    for x in v {
        match groups.last_mut() {
            Some(g) if x - g[g.len() - 1] <= tol(x) => g.push(x),
            _ => groups.push(vec![x]),
        }
    }
    groups.iter_mut().map(|g| median(g)).collect()
}

fn nearest(levels: &[f64], x: f64) -> (usize, f64) {
    levels
        .iter()
        .enumerate()
        .map(|(i, l)| (i, *l))
        .min_by(|a, b| (a.1 - x).abs().total_cmp(&(b.1 - x).abs()))
        .unwrap_or((0, x))
}

/// Split a stretch into sweep cycles: a cycle ends at the first return to near zero after the
/// swept variable has been beyond half its amplitude on each side it sweeps (each side's
/// amplitude on its own; a side under a quarter of the other's is not swept). Pieces that are
/// not a whole cycle, or shorter than `min_len`, join their neighbour. Returns (start, end)
/// offsets.
fn split_cycles(x: &[f64], min_len: usize) -> Vec<(usize, usize)> {
    let mut up: Vec<f64> = x.iter().copied().filter(|v| *v > 0.0).collect();
    let mut down: Vec<f64> = x.iter().filter(|v| **v < 0.0).map(|v| -v).collect();
    let amp_up = if up.is_empty() { 0.0 } else { percentile(&mut up, 0.95) };
    let amp_down = if down.is_empty() { 0.0 } else { percentile(&mut down, 0.95) };
    let amp = amp_up.max(amp_down);
    if !(amp > 0.0) {
        return vec![(0, x.len())];
    }
    let (need_up, need_down) = (amp_up > 0.25 * amp, amp_down > 0.25 * amp);
    let zero = 0.1 * amp;
    // (start, end, whole cycle)
    let mut cuts: Vec<(usize, usize, bool)> = Vec::new();
    let mut s = 0;
    let (mut pos, mut neg) = (false, false);
    for (i, v) in x.iter().enumerate() {
        pos |= *v > 0.5 * amp_up;
        neg |= *v < -0.5 * amp_down;
        if (pos || !need_up) && (neg || !need_down) && (pos || neg) && v.abs() < zero {
            cuts.push((s, i + 1, true));
            s = i + 1;
            pos = false;
            neg = false;
        }
    }
    if s < x.len() {
        cuts.push((s, x.len(), false));
    }
    let mut out: Vec<(usize, usize, bool)> = Vec::new();
    for (s, e, whole) in cuts {
        match out.last_mut() {
            Some(last) if e - s < min_len || !whole => last.1 = e,
            _ => out.push((s, e, whole && e - s >= min_len)),
        }
    }
    // a leading piece that is no whole cycle joins the next
    if out.len() > 1 && !out[0].2 {
        let first = out.remove(0);
        out[0].0 = first.0;
    }
    out.into_iter().map(|(s, e, _)| (s, e)).collect()
}

/// A tolerance as a function of the value.
type Tolerance<'a> = Box<dyn Fn(f64) -> f64 + 'a>;

/// A candidate sweep: its samples, swept variable, medians of Fz, P, IA, V and the fixed slip.
struct Cand {
    s: usize,
    e: usize,
    swept: Swept,
    med: [f64; 4],
    fixed: f64,
}

/// Step 1: blocks of samples between gaps in time (or time running backwards).
fn time_blocks(t: &[f64], dt: f64, bad: &[bool]) -> Vec<(usize, usize)> {
    let n = t.len();
    let mut blocks = Vec::new();
    let mut a = usize::from(bad.first() == Some(&true));
    for i in 1..n {
        let d = t[i] - t[i - 1];
        if bad[i] {
            // a non-finite sample ends the block; the next one starts after it
            if i > a {
                blocks.push((a, i));
            }
            a = i + 1;
        } else if d > (5.0 * dt).max(0.5) || d < 0.0 {
            if i > a {
                blocks.push((a, i));
            }
            a = i;
        }
    }
    if n > a {
        blocks.push((a, n));
    }
    blocks
}

/// Step 2: stretches where every condition is settled (its mean over `w` samples before and
/// after agrees within its tolerance), cut where a condition drifts from the stretch's start.
fn settled_stretches(
    blocks: &[(usize, usize)],
    conds: &[(&[f64], Tolerance); 4],
    prefix: &[Prefix],
    w: usize,
    min_len: usize,
) -> Vec<(usize, usize)> {
    let mut raw: Vec<(usize, usize)> = Vec::new();
    for &(a, b) in blocks {
        if b - a < min_len {
            continue;
        }
        let settled = |i: usize| -> bool {
            // within a window of the block's edge, the nearest sample a window inside decides
            let i = if b - a > 2 * w { i.clamp(a + w, b - w) } else { i };
            let lo = i.saturating_sub(w).max(a);
            let hi = (i + w).min(b);
            if i <= lo || hi <= i {
                return true;
            }
            conds.iter().zip(prefix).all(|((x, tol), pf)| {
                let before = pf.mean(lo, i);
                let after = pf.mean(i, hi);
                (after - before).abs() <= tol(x[i])
            })
        };
        let mut start: Option<usize> = None;
        let mut reference: [f64; 4] = [0.0; 4];
        for i in a..=b {
            let ok = i < b && settled(i);
            if let (true, Some(s)) = (ok, start) {
                // drift from the segment's start
                let hi = (i + 1).min(b);
                let drifted = conds
                    .iter()
                    .zip(prefix)
                    .zip(reference)
                    .any(|(((x, tol), pf), r)| (pf.mean(hi.saturating_sub(w).max(s), hi) - r).abs() > tol(x[i]));
                if drifted {
                    if i - s >= w {
                        raw.push((s, i));
                    }
                    start = None;
                    continue;
                }
            }
            match (ok, start) {
                (true, None) => {
                    start = Some(i);
                    let hi = (i + w).min(b);
                    for (k, pf) in prefix.iter().enumerate() {
                        reference[k] = pf.mean(i, hi);
                    }
                }
                (false, Some(s)) => {
                    if i - s >= w {
                        raw.push((s, i));
                    }
                    start = None;
                }
                _ => {}
            }
        }
        merge_pieces(&mut raw, a, conds, w);
        extend_pieces(&mut raw, a, b, conds, w);
    }
    raw.retain(|(s, e)| e - s >= min_len);
    raw
}

/// The stretches of one block (those from `a` on) grown back and forth over the samples the
/// settled test's windows left at their ends: while the mean of the next few samples (a fifth of
/// the window) of every condition lies within half its tolerance of the stretch's median, up to the
/// neighbouring stretch or the block's edge. A cycle that ends at zero slip as the next
/// condition ramps in keeps its ends.
fn extend_pieces(pieces: &mut [(usize, usize)], a: usize, b: usize, conds: &[(&[f64], Tolerance); 4], w: usize) {
    let first = pieces.iter().position(|p| p.0 >= a).unwrap_or(pieces.len());
    let k = (w / 5).max(1);
    let n = pieces.len();
    for j in first..n {
        let (s, e) = pieces[j];
        let meds: Vec<f64> = conds.iter().map(|(x, _)| median(&mut x[s..e].to_vec())).collect();
        let fits = |lo: usize, hi: usize| {
            conds.iter().zip(&meds).all(|((x, tol), m)| {
                let mean = x[lo..hi].iter().sum::<f64>() / (hi - lo) as f64;
                (mean - m).abs() <= 0.5 * tol(*m)
            })
        };
        let floor = if j > first { pieces[j - 1].1 } else { a };
        let ceil = if j + 1 < n { pieces[j + 1].0 } else { b };
        let mut ns = s;
        while ns > floor && fits(ns.saturating_sub(k).max(floor), ns) {
            ns -= 1;
        }
        let mut ne = e;
        while ne < ceil && fits(ne, (ne + k).min(ceil)) {
            ne += 1;
        }
        pieces[j] = (ns, ne);
    }
}

/// How far apart (in tolerances) the medians of two pieces of one condition may lie: the real
/// run's rippling load puts the medians of pieces of one cycle up to about 1.5 load tolerances
/// apart at 530 N, while the closest levels of a test plan lie several tolerances apart.
const RIPPLE: f64 = 2.0;

/// Neighbouring settled pieces of one block (those from `from` on in `pieces`) whose condition
/// medians agree within [`RIPPLE`] tolerances, with the samples between them at the same conditions
/// too, become one stretch (a rippling load cuts one condition into pieces).
fn merge_pieces(pieces: &mut Vec<(usize, usize)>, from: usize, conds: &[(&[f64], Tolerance); 4], w: usize) {
    let first = pieces.iter().position(|p| p.0 >= from).unwrap_or(pieces.len());
    let mut out: Vec<(usize, usize)> = pieces[..first].to_vec();
    let meds = |s: usize, e: usize| conds.iter().map(|(x, _)| median(&mut x[s..e].to_vec())).collect::<Vec<f64>>();
    let agree = |m1: &[f64], m2: &[f64]| {
        conds
            .iter()
            .zip(m1.iter().zip(m2))
            .all(|((_, tol), (a, b))| (a - b).abs() <= RIPPLE * tol(*a))
    };
    let mut cur: Option<((usize, usize), Vec<f64>)> = None;
    for &(s, e) in &pieces[first..] {
        let m = meds(s, e);
        cur = match cur {
            // (a gap shorter than the window is a noisy sample or two, not a condition)
            Some(((cs, ce), cm)) if agree(&cm, &m) && (ce + w > s || agree(&cm, &meds(ce, s))) => {
                let merged = (cs, e);
                Some((merged, meds(merged.0, merged.1)))
            }
            Some((c, _)) => {
                out.push(c);
                Some(((s, e), m))
            }
            None => Some(((s, e), m)),
        };
    }
    if let Some((c, _)) = cur {
        out.push(c);
    }
    *pieces = out;
}

/// Step 3: stretches holding several sweeps at the same conditions split into single sweeps,
/// each with its swept variable, condition medians and fixed slip; stretches that sweep
/// nothing are counted as holds.
fn candidates(
    raw: Vec<(usize, usize)>,
    sa: &[f64],
    sl: &[f64],
    conds: [&[f64]; 4],
    o: &SegmentOptions,
    min_len: usize,
) -> (Vec<Cand>, usize) {
    let [fz, p, ia, v] = conds;
    // 3a. split stretches holding several sweeps at the same conditions into single sweeps
    let mut pieces = Vec::new();
    for (s, e) in raw {
        let span = |x: &[f64]| {
            let mut v = x.to_vec();
            percentile(&mut v, 0.95) - percentile(&mut v, 0.05)
        };
        let x = if span(&sa[s..e]) / o.min_sa_span >= span(&sl[s..e]) / o.min_sr_span {
            sa
        } else {
            sl
        };
        for piece in split_cycles(&x[s..e], min_len) {
            pieces.push((s + piece.0, s + piece.1));
        }
    }
    let mut cands = Vec::new();
    let mut holds = 0;
    for (s, e) in pieces {
        let sa_span = {
            let mut x = sa[s..e].to_vec();
            percentile(&mut x, 0.95) - percentile(&mut x, 0.05)
        };
        let sr_span = {
            let mut x = sl[s..e].to_vec();
            percentile(&mut x, 0.95) - percentile(&mut x, 0.05)
        };
        let swept = if sa_span > o.min_sa_span && sa_span / o.min_sa_span >= sr_span / o.min_sr_span {
            Swept::SlipAngle
        } else if sr_span > o.min_sr_span {
            Swept::SlipRatio
        } else {
            holds += 1;
            continue;
        };
        let med = [fz, p, ia, v].map(|x| median(&mut x[s..e].to_vec()));
        let fixed = match swept {
            Swept::SlipAngle => median(&mut sl[s..e].to_vec()),
            Swept::SlipRatio => median(&mut sa[s..e].to_vec()),
        };
        cands.push(Cand { s, e, swept, med, fixed });
    }

    (cands, holds)
}

/// Step 5 (warm-up): the number of leading sweeps whose tread is well below the median sweep
/// temperature (a cold tyre), from the TSTC channel or a temperature signal.
fn cold_lead(run: &Run, cands: &[Cand], o: &SegmentOptions) -> usize {
    // cold tread: the leading sweeps well below the median sweep temperature
    let tread = run
        .channels
        .iter()
        .find(|c| c.name.eq_ignore_ascii_case("TSTC"))
        .or_else(|| run.channels.iter().find(|c| c.signal == Some(Signal::Temperature)))
        .map(|c| &c.values);
    match tread {
        Some(t) if o.cold_margin.is_finite() && !cands.is_empty() => {
            let mean_t: Vec<f64> = cands
                .iter()
                .map(|c| {
                    let v: Vec<f64> = t[c.s..c.e].iter().copied().filter(|x| x.is_finite()).collect();
                    v.iter().sum::<f64>() / v.len().max(1) as f64
                })
                .collect();
            let mut sorted: Vec<f64> = mean_t.iter().copied().filter(|x| x.is_finite()).collect();
            sorted.sort_by(|a, b| a.total_cmp(b));
            match sorted.get(sorted.len() / 2) {
                Some(med) => mean_t.iter().take_while(|m| **m < med - o.cold_margin).count(),
                None => 0,
            }
        }
        _ => 0,
    }
}

/// Cut `run` into sweeps. Channels that are absent count as constant.
pub fn segment(run: &Run, o: &SegmentOptions) -> Segmentation {
    let n = run.len();
    let zeros = vec![0.0; n];
    let get = |s: Signal| run.signal(s).unwrap_or(&zeros);
    let t: Vec<f64> = match run.signal(Signal::Time) {
        Some(t) => t.to_vec(),
        None => (0..n).map(|i| i as f64 * 0.02).collect(),
    };
    let (fz, p, ia, v, sa, sl) = (
        get(Signal::Fz),
        get(Signal::Pressure),
        get(Signal::Inclination),
        get(Signal::Speed),
        get(Signal::SlipAngle),
        get(Signal::SlipRatio),
    );
    if n < 4 {
        return Segmentation::default();
    }
    let mut dts: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).filter(|d| *d > 0.0).collect();
    let dt = median(&mut dts).max(1e-6);
    let w = ((o.window_s / dt).round() as usize).max(2);
    let min_len = ((o.min_duration_s / dt).round() as usize).max(w);
    let load_tol = |x: f64| o.load_abs_n.max(o.load_rel * x.abs());
    let conds: [(&[f64], Tolerance); 4] = [
        (fz, Box::new(load_tol)),
        (p, Box::new(|_| o.pressure_pa)),
        (ia, Box::new(|_| o.inclination_rad)),
        (v, Box::new(|_| o.speed_mps)),
    ];
    let prefix: Vec<Prefix> = conds.iter().map(|(x, _)| Prefix::new(x)).collect();

    // 1. blocks, 2. settled stretches cut on drift, 3. single sweeps with their swept variable
    let bad: Vec<bool> = (0..n)
        .map(|i| [fz, p, ia, v, sa, sl].iter().any(|x| !x[i].is_finite()) || !t[i].is_finite())
        .collect();
    let skipped = bad.iter().filter(|b| **b).count();
    let blocks = time_blocks(&t, dt, &bad);
    let raw = settled_stretches(&blocks, &conds, &prefix, w, min_len);
    let (cands, holds) = candidates(raw, sa, sl, [fz, p, ia, v], o, min_len);
    // 4. levels
    let lv: Vec<Vec<f64>> = (0..4)
        .map(|k| levels(&cands.iter().map(|c| c.med[k]).collect::<Vec<_>>(), &conds[k].1))
        .collect();
    let fixed_tol = |sw: Swept| match sw {
        Swept::SlipAngle => 0.01,
        Swept::SlipRatio => 0.5f64.to_radians(),
    };
    let fixed_levels: Vec<Vec<f64>> = [Swept::SlipAngle, Swept::SlipRatio]
        .iter()
        .map(|sw| {
            levels(
                &cands.iter().filter(|c| c.swept == *sw).map(|c| c.fixed).collect::<Vec<_>>(),
                |_| fixed_tol(*sw),
            )
        })
        .collect();

    // 5. kinds
    type Key = (Swept, [usize; 4], usize);
    let keys: Vec<Key> = cands
        .iter()
        .map(|c| {
            let idx = [0, 1, 2, 3].map(|k| nearest(&lv[k], c.med[k]).0);
            let fl = &fixed_levels[usize::from(c.swept == Swept::SlipRatio)];
            (c.swept, idx, nearest(fl, c.fixed).0)
        })
        .collect();
    let lead = keys.iter().take_while(|k| keys.first() == Some(k)).count();
    let lead_cold = cold_lead(run, &cands, o);
    let mut seen: Vec<Key> = Vec::new();
    let mut segments = Vec::new();
    for (i, (c, key)) in cands.iter().zip(&keys).enumerate() {
        let kind = if i + 1 < lead || i < lead_cold {
            Kind::Warmup
        } else if seen.contains(key) {
            Kind::Repeat
        } else {
            seen.push(*key);
            Kind::Sweep
        };
        let lvl = |k: usize| nearest(&lv[k], c.med[k]).1;
        let fl = &fixed_levels[usize::from(c.swept == Swept::SlipRatio)];
        segments.push(Segment {
            start: c.s,
            end: c.e,
            kind,
            swept: c.swept,
            load_n: lvl(0),
            pressure_pa: lvl(1),
            inclination_rad: lvl(2),
            speed_mps: lvl(3),
            fixed_slip: nearest(fl, c.fixed).1,
        });
    }
    let levels = Levels {
        load_n: lv[0].clone(),
        pressure_pa: lv[1].clone(),
        inclination_rad: lv[2].clone(),
        speed_mps: lv[3].clone(),
    };
    Segmentation {
        segments,
        levels,
        holds,
        skipped,
    }
}
