//! The ranking of tyres by weighted criteria at a reference load.

use super::spec::*;
use kingpin_analysis::characteristics::{Characteristics, LoadSummary};
use serde::Serialize;

/// One tyre's place in the ranking.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Ranked {
    /// Index of the tyre in the input.
    pub index: usize,
    /// Its name.
    pub name: String,
    /// Weighted score in [0, 1] (1: the best on every weighted criterion); NaN when a weighted
    /// criterion is not a number for this tyre (it is then not ranked, and listed last).
    pub score: f64,
    /// The weighted criteria that are not a number for this tyre (why it is not ranked).
    pub not_a_number: Vec<Criterion>,
    /// Raw value of each criterion at the reference load.
    pub values: Vec<(Criterion, f64)>,
    /// Each weighted criterion's weight and its contribution to the score (the contributions
    /// add up to the score).
    pub contributions: Vec<(Criterion, f64, f64)>,
    /// The score is within [`TIE`] of the tyre ranked above: a tie, not a choice.
    pub tied_with_above: bool,
}

/// Scores closer than this are a tie (0.1 % of the scale).
pub const TIE: f64 = 1e-3;

impl Ranked {
    /// The criteria that are not a number, as their keys (`grip, stiffness`).
    pub fn missing(&self) -> String {
        self.not_a_number.iter().map(|c| c.key()).collect::<Vec<_>>().join(", ")
    }
}

/// The summary row of `c` at the load nearest `load`.
pub fn at_load(c: &Characteristics, load: f64) -> Option<&LoadSummary> {
    c.loads
        .iter()
        .min_by(|a, b| (a.load - load).abs().total_cmp(&(b.load - load).abs()))
}

/// Rank tyres by weighted criteria at the reference load. Each criterion is scaled relative to
/// the best tyre's value: 1 - |v - best| / max |v| over the tyres (clamped to [0, 1]), so a tyre
/// 1 % below the best scores 0.99 on it, not 0 as min-max scaling would give two tyres; the
/// score is the weighted mean, each criterion's contribution w_k s_k / sum |w|. A negative
/// weight prefers the low end. Scores within [`TIE`] of the one above are marked tied. Sorted
/// best first; a tyre with a weighted criterion that is not a number (a model that gives NaN at
/// the reference load) has a NaN score, names the criteria and comes last, unranked: it is
/// never scored as if that criterion were its worst.
pub fn rank(tyres: &[Characteristics], load: f64, weights: &[(Criterion, f64)]) -> Vec<Ranked> {
    let rows: Vec<Vec<(Criterion, f64)>> = tyres
        .iter()
        .map(|c| {
            let at = at_load(c, load);
            Criterion::ALL
                .iter()
                .map(|k| (*k, at.map_or(f64::NAN, |a| k.value(c, a))))
                .collect()
        })
        .collect();
    let wsum: f64 = weights.iter().map(|(_, w)| w.abs()).sum();
    let mut out: Vec<Ranked> = tyres
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let mut score = 0.0;
            let mut not_a_number = Vec::new();
            let mut contributions = Vec::new();
            for (k, w) in weights {
                let vals: Vec<f64> = rows
                    .iter()
                    .map(|r| r.iter().find(|(c, _)| c == k).map_or(f64::NAN, |v| v.1))
                    .collect();
                let finite = || vals.iter().copied().filter(|v| v.is_finite());
                let best = if *w >= 0.0 {
                    finite().fold(f64::NEG_INFINITY, f64::max)
                } else {
                    finite().fold(f64::INFINITY, f64::min)
                };
                let scale = finite().fold(0.0f64, |m, v| m.max(v.abs()));
                let v = vals[i];
                if !v.is_finite() {
                    if *w != 0.0 {
                        not_a_number.push(*k);
                    }
                    continue;
                }
                let norm = if scale > 0.0 {
                    (1.0 - (v - best).abs() / scale).clamp(0.0, 1.0)
                } else {
                    1.0
                };
                let part = if wsum > 0.0 { w.abs() * norm / wsum } else { 0.0 };
                score += part;
                contributions.push((*k, *w, part));
            }
            Ranked {
                index: i,
                name: c.name.clone(),
                score: if !not_a_number.is_empty() { f64::NAN } else { score },
                not_a_number,
                values: rows[i].clone(),
                contributions,
                tied_with_above: false,
            }
        })
        .collect();
    // the ranked by score, then the unranked in input order
    out.sort_by(|a, b| {
        a.score
            .is_nan()
            .cmp(&b.score.is_nan())
            .then(b.score.total_cmp(&a.score))
            .then(a.index.cmp(&b.index))
    });
    for k in 1..out.len() {
        let (above, here) = (out[k - 1].score, out[k].score);
        out[k].tied_with_above = here.is_finite() && above.is_finite() && above - here < TIE;
    }
    out
}

/// "A and B tie (0.9991 and 0.9987): the first in input order is listed first", or None.
pub fn tie_note(ranked: &[Ranked]) -> Option<String> {
    let n = ranked.iter().skip(1).take_while(|r| r.tied_with_above).count();
    (n > 0).then(|| {
        let names: Vec<String> = ranked[..=n].iter().map(|r| format!("{} ({:.4})", r.name, r.score)).collect();
        format!(
            "a tie at the top: {} differ by less than {TIE} in score; the order between them is the input order, not a choice: decide on other grounds",
            names.join(", ")
        )
    })
}
