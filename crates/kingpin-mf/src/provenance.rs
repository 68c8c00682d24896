//! What a fitted property file records of its making: the `[KINGPIN_PROVENANCE]` block.
//!
//! Kingpin writes it into every `.tir` it fits (other readers skip a block they do not know):
//! the data files (name, size, FNV-1a 64 hash), the families fitted, and those left at the
//! template's or the Magic Formula's default coefficients. Reading the file back, the block
//! gives [`kingpin_tire::TireModel::sources`], so reports can leave out or label a family
//! with no data behind it (an Fx peak from the default PDX1 = 1.3 is no measurement).

use crate::model::MagicFormula;
use crate::tir::{Entry, Value};
use kingpin_tire::{Source, Sources};

/// The block's name.
pub const BLOCK: &str = "KINGPIN_PROVENANCE";

/// The family names, as the fit names its stages.
pub const FAMILIES: [&str; 8] = ["fy0", "mz0", "mx", "fx0", "my", "fx", "fy", "mz"];

/// One data file a fit read.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DataFile {
    /// The file name as given.
    pub name: String,
    /// Its size in bytes.
    pub bytes: u64,
    /// FNV-1a 64 of its bytes, 16 hex digits.
    pub fnv1a64: String,
}

/// The R^2 below which a fitted family is said to describe its data poorly (on its stage with
/// the most samples).
pub const QUALITY_FLOOR: f64 = 0.5;

/// What a fitted file records.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Provenance {
    /// The families fitted (of [`FAMILIES`]).
    pub fitted: Vec<String>,
    /// The fitted families below [`QUALITY_FLOOR`], with the R^2 of their widest stage: fitted,
    /// but not to be trusted.
    pub below_floor: Vec<(String, f64)>,
    /// The template the fit started from (empty: the Magic Formula defaults).
    pub template: String,
    /// The data files.
    pub data: Vec<DataFile>,
    /// The pressure levels of the data fitted \[Pa\] (empty: not recorded).
    pub pressures: Vec<f64>,
    /// The inclination levels of the data fitted \[rad\] (empty: not recorded).
    pub inclinations: Vec<f64>,
}

/// FNV-1a 64 of `bytes` (a check that the file is the one fitted, not a cryptographic hash).
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

impl Provenance {
    /// The families not fitted.
    pub fn not_fitted(&self) -> Vec<&'static str> {
        FAMILIES.iter().copied().filter(|f| !self.fitted.iter().any(|g| g == f)).collect()
    }

    /// Where the families not fitted come from.
    fn rest(&self) -> Source {
        if self.template.is_empty() {
            Source::Default
        } else {
            Source::Template
        }
    }

    /// The source of each output family.
    pub fn sources(&self) -> Sources {
        let of = |f: &str| {
            if self.fitted.iter().any(|g| g == f) {
                Source::Fitted
            } else {
                self.rest()
            }
        };
        let combined = if ["fx", "fy", "mz"].iter().any(|f| self.fitted.iter().any(|g| g == f)) {
            Source::Fitted
        } else {
            self.rest()
        };
        Sources {
            lateral: of("fy0"),
            aligning: of("mz0"),
            overturning: of("mx"),
            longitudinal: of("fx0"),
            rolling: of("my"),
            combined,
        }
    }

    /// The header comment lines.
    pub fn header(&self) -> Vec<String> {
        let rest = self.not_fitted();
        let mut out = vec![format!("fitted families: {}", self.fitted.join(" "))];
        if !self.below_floor.is_empty() {
            out.push(format!(
                "BELOW THE QUALITY FLOOR (R^2 < {QUALITY_FLOOR} on the widest stage), fitted but not to be trusted: {}",
                self.below_floor_text()
            ));
        }
        if !rest.is_empty() {
            out.push(if self.template.is_empty() {
                format!(
                    "NOT fitted, Magic Formula default coefficients (no data behind them): {}",
                    rest.join(" ")
                )
            } else {
                format!("NOT fitted, as in the template {}: {}", self.template, rest.join(" "))
            });
        }
        for d in &self.data {
            out.push(format!("data: {} ({} bytes, fnv1a64 {})", d.name, d.bytes, d.fnv1a64));
        }
        out
    }

    /// The families below the floor as text: "mz (R^2 0.020), fy (R^2 0.410)".
    pub fn below_floor_text(&self) -> String {
        self.below_floor
            .iter()
            .map(|(f, r2)| format!("{f} (R^2 {r2:.3})"))
            .collect::<Vec<_>>()
            .join(", ")
    }

    fn entries(&self) -> Vec<Entry> {
        let e = |key: &str, value: Value, comment: &str| Entry {
            key: key.into(),
            raw: value.to_tir_text(),
            value,
            comment: Some(comment.into()),
            line: 0,
        };
        let q = |s: &str| Value::Quoted(s.to_string());
        let mut out = vec![
            e("FITTED", q(&self.fitted.join(" ")), "families fitted to the data"),
            e(
                "BELOW_FLOOR",
                q(&self
                    .below_floor
                    .iter()
                    .map(|(f, r2)| format!("{f}:{r2:.4}"))
                    .collect::<Vec<_>>()
                    .join(" ")),
                "fitted families below the quality floor R^2 0.5 (family:R^2)",
            ),
            e(
                "NOT_FITTED",
                q(&self.not_fitted().join(" ")),
                if self.template.is_empty() {
                    "Magic Formula defaults"
                } else {
                    "as in the template"
                },
            ),
            e(
                "TEMPLATE",
                q(&self.template),
                "the template the fit started from ('': the defaults)",
            ),
            e("DATA_FILES", Value::Number(self.data.len() as f64), "data files read"),
        ];
        let list = |v: &[f64], k: f64| v.iter().map(|x| format!("{}", x * k)).collect::<Vec<_>>().join(" ");
        if !self.pressures.is_empty() {
            out.push(e(
                "TESTED_PRESSURES",
                q(&list(&self.pressures, 1.0)),
                "pressure levels of the data [Pa]",
            ));
        }
        if !self.inclinations.is_empty() {
            out.push(e(
                "TESTED_INCLINATIONS",
                q(&list(&self.inclinations, 1.0)),
                "inclination levels of the data [rad]",
            ));
        }
        for (i, d) in self.data.iter().enumerate() {
            let k = i + 1;
            out.push(e(&format!("DATA_{k}"), q(&d.name), "file"));
            out.push(e(&format!("DATA_{k}_BYTES"), Value::Number(d.bytes as f64), "size"));
            out.push(e(&format!("DATA_{k}_FNV1A64"), q(&d.fnv1a64), "FNV-1a 64 of its bytes"));
        }
        out
    }
}

impl MagicFormula {
    /// The `[KINGPIN_PROVENANCE]` block, when the file has one.
    pub fn provenance(&self) -> Option<Provenance> {
        let mut it = self.extra_entries.iter().filter(|(b, _)| b == BLOCK).map(|(_, e)| e).peekable();
        it.peek()?;
        let mut p = Provenance::default();
        let text = |v: &Value| match v {
            Value::Quoted(s) | Value::Word(s) => s.clone(),
            Value::Number(x) => x.to_string(),
            Value::Blank => String::new(),
        };
        let mut data: Vec<(usize, DataFile)> = Vec::new();
        for e in it {
            match e.key.as_str() {
                "FITTED" => p.fitted = text(&e.value).split_whitespace().map(str::to_string).collect(),
                "TEMPLATE" => p.template = text(&e.value),
                "TESTED_PRESSURES" | "TESTED_INCLINATIONS" => {
                    let v: Vec<f64> = text(&e.value).split_whitespace().filter_map(|t| t.parse().ok()).collect();
                    if e.key == "TESTED_PRESSURES" {
                        p.pressures = v;
                    } else {
                        p.inclinations = v;
                    }
                }
                "BELOW_FLOOR" => {
                    p.below_floor = text(&e.value)
                        .split_whitespace()
                        .filter_map(|t| {
                            let (f, r2) = t.split_once(':')?;
                            Some((f.to_string(), r2.parse().ok()?))
                        })
                        .collect();
                }
                k if k.starts_with("DATA_") && k != "DATA_FILES" => {
                    let rest = &k[5..];
                    let (num, field) = rest.split_once('_').unwrap_or((rest, ""));
                    let Ok(n) = num.parse::<usize>() else { continue };
                    let i = match data.iter().position(|(j, _)| *j == n) {
                        Some(i) => i,
                        None => {
                            data.push((
                                n,
                                DataFile {
                                    name: String::new(),
                                    bytes: 0,
                                    fnv1a64: String::new(),
                                },
                            ));
                            data.len() - 1
                        }
                    };
                    let d = &mut data[i].1;
                    match field {
                        "" => d.name = text(&e.value),
                        "BYTES" => d.bytes = text(&e.value).parse::<f64>().map_or(0, |b| b as u64),
                        "FNV1A64" => d.fnv1a64 = text(&e.value),
                        _ => {}
                    }
                }
                _ => {}
            }
        }
        data.sort_by_key(|(k, _)| *k);
        p.data = data.into_iter().map(|(_, d)| d).collect();
        Some(p)
    }

    /// Record `p` as the file's `[KINGPIN_PROVENANCE]` block (replacing one there was: a
    /// template's record is not this fit's).
    pub fn set_provenance(&mut self, p: &Provenance) {
        self.extra_entries.retain(|(b, _)| b != BLOCK);
        self.extra_entries.extend(p.entries().into_iter().map(|e| (BLOCK.to_string(), e)));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The block round-trips through a written file, gives the sources, and a fitted file's
    /// header says which families are defaults.
    #[test]
    fn provenance_round_trips_and_names_the_defaults() {
        let mut m = MagicFormula::from_tir_str("[MODEL]\nFITTYP = 61\n").expect("mf");
        assert!(m.provenance().is_none() && kingpin_tire::TireModel::sources(&m).is_none());
        let p = Provenance {
            fitted: vec!["fy0".into(), "mz0".into()],
            below_floor: vec![("mz0".into(), 0.25)],
            template: String::new(),
            pressures: vec![69_700.0, 83_400.0],
            inclinations: vec![0.0, 0.034_906_6],
            data: vec![DataFile {
                name: "run 8.dat".into(),
                bytes: 1234,
                fnv1a64: format!("{:016x}", fnv1a64(b"abc")),
            }],
        };
        m.set_provenance(&p);
        let text = m.to_tir();
        assert!(
            text.contains("$ NOT fitted, Magic Formula default coefficients (no data behind them): mx fx0 my fx fy mz"),
            "{text}"
        );
        assert!(text.contains("[KINGPIN_PROVENANCE]"));
        assert!(
            text.contains("$ BELOW THE QUALITY FLOOR (R^2 < 0.5 on the widest stage), fitted but not to be trusted: mz0 (R^2 0.250)"),
            "{text}"
        );
        let back = MagicFormula::from_tir_str(&text).expect("back");
        assert_eq!(back.provenance(), Some(p.clone()));
        let s = kingpin_tire::TireModel::sources(&back).expect("sources");
        assert_eq!(
            (s.lateral, s.aligning, s.longitudinal, s.combined),
            (Source::Fitted, Source::Fitted, Source::Default, Source::Default)
        );
        // FNV-1a 64 of "a" and "foobar" (the published test vectors)
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a64(b"foobar"), 0x8594_4171_f739_67e8);
        // a later fit replaces the record
        let mut again = back.clone();
        again.set_provenance(&Provenance {
            fitted: vec!["fx0".into()],
            below_floor: Vec::new(),
            template: "t.tir".into(),
            pressures: Vec::new(),
            inclinations: Vec::new(),
            data: Vec::new(),
        });
        let p2 = again.provenance().expect("p2");
        assert_eq!(p2.fitted, vec!["fx0".to_string()]);
        assert!(p2.below_floor.is_empty());
        assert_eq!(p2.sources().lateral, Source::Template);
    }
}
