//! [`MagicFormula`]: a property file given meaning.

use crate::params::{self, MfParams, ALIASES, PARAMS};
use crate::{batch, solver};

/// Points per parallel task of the batch APIs.
const BLOCK: usize = 1024;
use crate::tir::{self, Block, Entry, Item, TirDocument, Value};
use kingpin_tire::units::{self, Dimension, UnitSystem};
use kingpin_tire::{ModelError, OperatingPoint, TireModel, TireOutput};
use rayon::prelude::*;
use std::fmt;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The Magic Formula version used for evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MfVersion {
    /// MF 5.2 (FITTYP 5, 6, 21 or 52; PAC2002 / MF_05 files).
    Mf52,
    /// MF 6.1 (FITTYP 60, 61).
    Mf61,
    /// MF 6.2 (FITTYP 62).
    Mf62,
}

impl fmt::Display for MfVersion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            MfVersion::Mf52 => "MF 5.2",
            MfVersion::Mf61 => "MF 6.1",
            MfVersion::Mf62 => "MF 6.2",
        })
    }
}

impl MfVersion {
    /// Version from a FITTYP code.
    pub fn from_fittyp(code: f64) -> Option<Self> {
        match code as i64 {
            _ if code.fract() != 0.0 => None,
            5 | 6 | 21 | 52 => Some(MfVersion::Mf52),
            60 | 61 => Some(MfVersion::Mf61),
            62 => Some(MfVersion::Mf62),
            _ => None,
        }
    }

    /// Version from a PROPERTY_FILE_FORMAT string.
    pub fn from_format(s: &str) -> Option<Self> {
        let u = s.trim().to_ascii_uppercase().replace(['.', '-'], "_");
        match u.as_str() {
            "PAC2002" | "MF_05" | "MF_5" | "MF_52" | "MF_5_2" | "MF52" | "PAC_2002" => Some(MfVersion::Mf52),
            "MF_61" | "MF_6_1" | "MF61" | "MF_60" => Some(MfVersion::Mf61),
            "MF_62" | "MF_6_2" | "MF62" => Some(MfVersion::Mf62),
            _ => None,
        }
    }
}

/// A fitted quantity (pure-slip force or moment, or combined-slip force), for
/// [`MagicFormula::pure_force`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PureForce {
    /// Pure lateral force Fy0.
    Fy0,
    /// Pure longitudinal force Fx0.
    Fx0,
    /// Pure-slip aligning moment Mz0 (the lateral-force coefficients enter as constants).
    Mz0,
    /// Combined-slip Fx: the Gxa weighting of Fx0 (4.E50 - 4.E57), Fx0 held.
    Fx,
    /// Combined-slip Fy: the Gyk weighting and SVyk of Fy0 (4.E58 - 4.E67), Fy0 held.
    Fy,
    /// Overturning moment Mx (Draft (49), as MFeval) in pure lateral slip, Fy0 held.
    Mx,
    /// Rolling resistance moment My (Paper (A48); MF 5.2 manual) in pure longitudinal slip, Fx0
    /// held.
    My,
    /// Combined-slip aligning moment Mz (4.E71 - 4.E78): the arm s of the longitudinal force
    /// (Paper (A56), SSZ1 .. SSZ4), with the pure-slip trail and residual torque and the
    /// combined forces held.
    Mz,
}

/// What [`MagicFormula::pure_force`] holds constant at a point.
enum Held {
    Nothing,
    Mz(solver::Mz0Inputs),
    Fx0(f64),
    Fy0(solver::Fy0<kingpin_num::scalar::Dual>),
    Fy(f64),
    /// Combined Mz without its s Fx term, and the combined Fx and Fy.
    MzCombined {
        rest: f64,
        fx: f64,
        fy: f64,
    },
}

/// The loaded radius of one evaluated point against its equation
/// ([`MagicFormula::loaded_radius_check`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RlCheck {
    /// Fz(Rl) - Fz by the MF 6.2 vertical-force equation \[N\].
    pub residual: f64,
    /// Whether MFeval's secant converged (|residual| <= FNOMIN 1e-6 N). Where it did not, Rl is
    /// the secant's last point, as MFeval reports it, and not a root.
    pub converged: bool,
    /// The number of roots between the rim and 1.25 R0, where they were counted.
    pub roots: Option<usize>,
    /// A root of the equation \[m\]: `Rl` itself where the secant converged, else the root
    /// nearest the secant's last point (none when the equation has no root in that range).
    pub root: Option<f64>,
}

/// Evaluation options (instead of MFeval's magic `useMode` digits).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MfOptions {
    /// Apply the input limits of the file and the low-speed model (useMode 1xx).
    pub limits: bool,
    /// Use alpha* = tan(alpha) sign(Vx) and gamma* = sin(gamma) as the 2012 book (useMode x2x).
    pub alpha_star: bool,
    /// Include turn slip (MF 6.x; useMode xx2).
    pub turn_slip: bool,
    /// Combined-slip weighting (true) or pure slip: Fx = Fx0, Fy = Fy0, no s*Fx term (false).
    pub combined: bool,
}

impl Default for MfOptions {
    /// useMode 111: limits, no alpha*, combined slip, no turn slip.
    fn default() -> Self {
        MfOptions {
            limits: true,
            alpha_star: false,
            turn_slip: false,
            combined: true,
        }
    }
}

/// A `useMode` that MFeval would not accept.
#[derive(Debug, thiserror::Error, PartialEq)]
#[error("useMode {0} is not valid: it needs three digits, hundreds 1 (limits) or 2 (no limits), tens 1 (no alpha*) or 2 (alpha*), units 1 (combined) or 2 (combined + turn slip)")]
pub struct UseModeError(pub i64);

impl MfOptions {
    /// Options from MFeval's useMode (111, 112, 121, 122, 211, 212, 221, 222).
    pub fn from_use_mode(mode: i64) -> Result<Self, UseModeError> {
        if !(100..1000).contains(&mode) {
            return Err(UseModeError(mode));
        }
        let (h, t, u) = (mode / 100, (mode / 10) % 10, mode % 10);
        let limits = match h {
            1 => true,
            2 => false,
            _ => return Err(UseModeError(mode)),
        };
        let alpha_star = match t {
            1 => false,
            2 => true,
            _ => return Err(UseModeError(mode)),
        };
        let turn_slip = match u {
            1 => false,
            2 => true,
            _ => return Err(UseModeError(mode)),
        };
        Ok(MfOptions {
            limits,
            alpha_star,
            turn_slip,
            combined: true,
        })
    }
}

/// Error giving meaning to a property file.
#[derive(Debug, thiserror::Error)]
pub enum TirError {
    /// The file could not be read.
    #[error(transparent)]
    Read(#[from] tir::ReadError),
    /// A value that is not a number where a number belongs.
    #[error("{file}:{line}: key {key} has value '{value}', which is not a number")]
    NotNumeric {
        /// File.
        file: String,
        /// Line.
        line: usize,
        /// Key.
        key: String,
        /// The value as written.
        value: String,
    },
    /// An unknown unit in \[UNITS\].
    #[error("{file}:{line}: [UNITS] {key} = '{unit}' is not a unit Kingpin knows")]
    UnknownUnit {
        /// File.
        file: String,
        /// Line.
        line: usize,
        /// Key.
        key: String,
        /// Unit name.
        unit: String,
    },
    /// The version cannot be told or cannot be evaluated.
    #[error("{file}: {message}")]
    Version {
        /// File.
        file: String,
        /// What is wrong.
        message: String,
    },
}

/// Error evaluating a batch.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum EvalError {
    /// An input value is NaN or infinite.
    #[error("row {row}, column {field}: {value} is not a finite number")]
    NonFinite {
        /// 1-based row number.
        row: usize,
        /// The input name.
        field: &'static str,
        /// The value.
        value: f64,
    },
}

/// A Magic Formula tyre: SI parameters, version, and what the file held besides.
#[derive(Debug, Clone)]
pub struct MagicFormula {
    /// All numeric parameters, SI.
    pub params: MfParams,
    /// Version used for evaluation.
    pub version: MfVersion,
    /// Where it came from.
    pub source: Option<PathBuf>,
    /// Keys that were absent from the file and took their default.
    pub defaulted: Vec<&'static str>,
    /// Keys the file had, in the standard spelling.
    pub present: Vec<&'static str>,
    /// Entries that are not numeric parameters (strings, unknown keys), with their block.
    pub extra_entries: Vec<(String, Entry)>,
    /// Blocks that hold no known parameter (unknown blocks, tables), in file order.
    pub extra_blocks: Vec<Block>,
    /// The unit system the file was written in.
    pub file_units: UnitSystem,
    /// Things worth telling the user (duplicate keys, aliases, odd lines).
    pub warnings: Vec<String>,
}

const META_BLOCKS: &[&str] = &["MDI_HEADER", "UNITS"];

/// The operating conditions and ranges of a property file: a default in one of them changes
/// results (the pressure every pressure term starts from, the loads and radius the coefficients
/// are scaled by, the ranges the inputs are limited to), so a file that leaves one out is told
/// in a warning of its own.
pub const CONDITION_KEYS: &[&str] = &[
    "FNOMIN",
    "UNLOADED_RADIUS",
    "LONGVL",
    "NOMPRES",
    "INFLPRES",
    "WIDTH",
    "RIM_RADIUS",
    "FZMIN",
    "FZMAX",
    "ALPMIN",
    "ALPMAX",
    "KPUMIN",
    "KPUMAX",
    "CAMMIN",
    "CAMMAX",
    "PRESMIN",
    "PRESMAX",
];

/// One warning for the blank values (other tools leave what they did not fit blank): a line of
/// its own for one, one line listing the keys for several.
fn blank_warning(blanks: &[(usize, String, Option<f64>)]) -> Option<String> {
    match blanks {
        [] => None,
        [(line, key, default)] => Some(match default {
            Some(d) => format!("line {line}: {key} has no value; treated as absent (the default {d} is used)"),
            None => format!("line {line}: {key} has no value; treated as absent (taken from the file's other pressure)"),
        }),
        _ => Some(format!(
            "{} keys have no value; treated as absent (their defaults are used): {}",
            blanks.len(),
            blanks
                .iter()
                .map(|(l, k, _)| format!("{k} (line {l})"))
                .collect::<Vec<_>>()
                .join(", ")
        )),
    }
}

/// The warning for operating conditions the file does not state (first among its warnings).
fn conditions_warning(version: MfVersion, defaulted: &[&'static str], stated_from: &[String]) -> Option<String> {
    let pressure_key = |k: &str| matches!(k, "NOMPRES" | "INFLPRES" | "PRESMIN" | "PRESMAX");
    let missing: Vec<String> = CONDITION_KEYS
        .iter()
        .filter(|k| defaulted.contains(k))
        .filter(|k| !(version == MfVersion::Mf52 && pressure_key(k)))
        .filter(|k| !stated_from.iter().any(|s| s.starts_with(**k)))
        .map(|k| match params::info(k) {
            Some(info) => format!("{k} = {}", info.default),
            None => k.to_string(),
        })
        .collect();
    if missing.is_empty() && stated_from.is_empty() {
        return None;
    }
    let mut w = String::from("operating conditions the file does not state:");
    if !missing.is_empty() {
        w += &format!(
            " the Magic Formula defaults stand in, and they change results: {}",
            missing.join(", ")
        );
    }
    if !stated_from.is_empty() {
        w += &format!(
            "{} the tyre's own pressure stands in: {}",
            if missing.is_empty() { "" } else { ";" },
            stated_from.join(", ")
        );
    }
    Some(w)
}

/// Whether the steady-state evaluation reads the key: not the mass and inertia, the transient
/// and ADAMS switches of [MODEL], the structural frequencies and dampings, nor the enveloping
/// ellipsoids.
fn steady_state_uses(info: &params::ParamInfo) -> bool {
    let k = info.key;
    !(info.block == "INERTIA"
        || matches!(
            k,
            "ROAD_INCREMENT"
                | "ROAD_DIRECTION"
                | "USER_SUB_ID"
                | "N_TIRE_STATES"
                | "USE_MODE"
                | "HMAX_LOCAL"
                | "TIME_SWITCH_INTEG"
                | "SWITCH_INTEG"
        )
        || k.starts_with("FREQ_")
        || k.starts_with("DAMP_")
        || k.starts_with("ELLIPS_")
        || k.starts_with("ENV_C"))
}

impl MagicFormula {
    /// Read a property file.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, TirError> {
        let doc = TirDocument::read(path)?;
        Self::from_document(&doc)
    }

    /// Parse property-file text.
    pub fn from_tir_str(text: &str) -> Result<Self, TirError> {
        Self::from_document(&TirDocument::parse(text))
    }

    /// Give a parsed document its meaning.
    pub fn from_document(doc: &TirDocument) -> Result<Self, TirError> {
        let file = doc.source_name();
        let mut warnings = Vec::new();
        // Units
        let mut us = UnitSystem::SI;
        for b in doc.blocks_named("UNITS") {
            for e in b.entries() {
                let dim = match e.key.as_str() {
                    "LENGTH" => Dimension::Length,
                    "FORCE" => Dimension::Force,
                    "ANGLE" => Dimension::Angle,
                    "MASS" => Dimension::Mass,
                    "TIME" => Dimension::Time,
                    "PRESSURE" => Dimension::Pressure,
                    _ => {
                        warnings.push(format!("line {}: [UNITS] key {} is not a unit dimension; ignored", e.line, e.key));
                        continue;
                    }
                };
                let name = match &e.value {
                    Value::Quoted(s) | Value::Word(s) => s.clone(),
                    other => other.to_tir_text(),
                };
                let f = units::factor(dim, &name).map_err(|_| TirError::UnknownUnit {
                    file: file.clone(),
                    line: e.line,
                    key: e.key.clone(),
                    unit: name.clone(),
                })?;
                match dim {
                    Dimension::Length => us.length = f,
                    Dimension::Force => us.force = f,
                    Dimension::Angle => us.angle = f,
                    Dimension::Mass => us.mass = f,
                    Dimension::Time => us.time = f,
                    Dimension::Pressure => us.pressure = Some(f),
                }
            }
        }
        let mut params = MfParams::default();
        let mut present: Vec<&'static str> = Vec::new();
        let mut extra_entries = Vec::new();
        let mut extra_blocks = Vec::new();
        let mut seen_blocks: Vec<&str> = Vec::new();
        let mut blanks: Vec<(usize, String, f64)> = Vec::new(); // (line, key, default)
        for b in &doc.blocks {
            if b.name == "UNITS" {
                continue;
            }
            if seen_blocks.contains(&b.name.as_str()) && !b.name.is_empty() {
                warnings.push(format!("line {}: block [{}] appears again", b.line, b.name));
            }
            seen_blocks.push(&b.name);
            let mut holds_param = false;
            for it in &b.items {
                match it {
                    Item::Entry(e) => {
                        let key = ALIASES.iter().find(|(a, _)| *a == e.key).map(|(_, k)| *k).unwrap_or(e.key.as_str());
                        let info = if META_BLOCKS.contains(&b.name.as_str()) {
                            None
                        } else {
                            params::info(key)
                        };
                        match info {
                            Some(info) => {
                                holds_param = true;
                                let v = match &e.value {
                                    Value::Number(v) => *v,
                                    // other tools leave what they did not fit blank: absent
                                    Value::Blank => {
                                        blanks.push((e.line, e.key.clone(), info.default));
                                        continue;
                                    }
                                    // text where the steady-state model does not look: noted
                                    _ if !steady_state_uses(info) => {
                                        warnings.push(format!(
                                            "line {}: {} = {} is not a number; the steady-state model does not use {}, so it is ignored",
                                            e.line,
                                            e.key,
                                            e.raw.trim(),
                                            e.key
                                        ));
                                        continue;
                                    }
                                    _ => {
                                        return Err(TirError::NotNumeric {
                                            file,
                                            line: e.line,
                                            key: e.key.clone(),
                                            value: e.raw.clone(),
                                        })
                                    }
                                };
                                if key != e.key {
                                    if present.contains(&info.key) {
                                        warnings.push(format!(
                                            "line {}: {} is an alias of {}, which the file also has; the alias is ignored",
                                            e.line, e.key, key
                                        ));
                                        continue;
                                    }
                                    warnings.push(format!("line {}: {} read as {}", e.line, e.key, key));
                                }
                                if present.contains(&info.key) {
                                    warnings.push(format!("line {}: {} is given again; the last value is used", e.line, info.key));
                                } else {
                                    present.push(info.key);
                                }
                                params.set(info.key, v * us.factor(info.dim));
                            }
                            None => extra_entries.push((b.name.clone(), e.clone())),
                        }
                    }
                    Item::Raw { text, line } => {
                        warnings.push(format!("line {line}: cannot read '{text}'; kept as it is"));
                    }
                    _ => {}
                }
            }
            if !holds_param && !META_BLOCKS.contains(&b.name.as_str()) && b.items.iter().any(|i| !matches!(i, Item::Entry(_))) {
                let mut nb = b.clone();
                convert_table(&mut nb, &us);
                extra_blocks.push(nb);
                extra_entries.retain(|(bn, e)| !(bn == &b.name && b.items.contains(&Item::Entry(e.clone()))));
            }
        }
        let defaulted: Vec<&'static str> = PARAMS.iter().filter(|p| !present.contains(&p.key)).map(|p| p.key).collect();
        let version = if present.contains(&"FITTYP") {
            MfVersion::from_fittyp(params.FITTYP).ok_or_else(|| TirError::Version {
                file: file.clone(),
                message: format!(
                    "FITTYP = {} is not a Magic Formula version Kingpin evaluates (5, 6, 21, 52 for MF 5.2; 60, 61; 62)",
                    params.FITTYP
                ),
            })?
        } else {
            let fmt = extra_entries
                .iter()
                .find(|(_, e)| e.key == "PROPERTY_FILE_FORMAT")
                .and_then(|(_, e)| e.value.as_str().map(str::to_string));
            match fmt.as_deref().and_then(MfVersion::from_format) {
                Some(v) => v,
                None => {
                    return Err(TirError::Version {
                        file,
                        message: format!(
                            "cannot tell the Magic Formula version: FITTYP is absent and PROPERTY_FILE_FORMAT is {}",
                            fmt.map(|f| format!("'{f}'")).unwrap_or_else(|| "absent".into())
                        ),
                    })
                }
            }
        };
        // a tyre's own pressure, where it states none, is its nominal one (and the other way
        // round): the Magic Formula's 220 kPa default would move every pressure term
        let has = |k: &str| present.contains(&k);
        let mut stated_from = Vec::new();
        if version != MfVersion::Mf52 {
            if !has("INFLPRES") && has("NOMPRES") {
                params.INFLPRES = params.NOMPRES;
                stated_from.push(format!("INFLPRES = NOMPRES = {} Pa", params.NOMPRES));
            } else if !has("NOMPRES") && has("INFLPRES") {
                params.NOMPRES = params.INFLPRES;
                stated_from.push(format!("NOMPRES = INFLPRES = {} Pa", params.INFLPRES));
            }
        }
        // a blank pressure taken from the other one says so, not "the default is used"
        let blanks: Vec<(usize, String, Option<f64>)> = blanks
            .into_iter()
            .map(|(l, k, d)| {
                let taken = stated_from.iter().any(|s| s.starts_with(&k));
                (l, k, (!taken).then_some(d))
            })
            .collect();
        warnings.extend(blank_warning(&blanks));
        if let Some(w) = conditions_warning(version, &defaulted, &stated_from) {
            warnings.insert(0, w);
        }
        Ok(MagicFormula {
            params,
            version,
            source: doc.path.clone(),
            defaulted,
            present,
            extra_entries,
            extra_blocks,
            file_units: us,
            warnings,
        })
    }

    /// A string entry of the file (upper-case key), e.g. TYRESIDE.
    pub fn string(&self, key: &str) -> Option<&str> {
        self.extra_entries
            .iter()
            .find(|(_, e)| e.key == key)
            .and_then(|(_, e)| e.value.as_str())
    }

    /// Evaluate one operating point.
    pub fn evaluate(&self, op: &OperatingPoint, opts: &MfOptions) -> Result<TireOutput, EvalError> {
        check_finite(op, 1)?;
        Ok(solver::evaluate(&self.params, self.version, opts, op))
    }

    /// Evaluate one point without the finiteness check (inputs must be finite).
    pub fn evaluate_unchecked(&self, op: &OperatingPoint, opts: &MfOptions) -> TireOutput {
        solver::evaluate(&self.params, self.version, opts, op)
    }

    /// The loaded radius of an evaluated point against the MF 6.2 vertical-force equation
    /// (MF 6.2 and 5.2; `None` for MF 6.1, whose deflection is in closed form): whether MFeval
    /// 4.3.1's secant, which Kingpin follows step for step, converged there, and, where it did
    /// not or where several roots are possible, how many roots the equation has.
    ///
    /// The root count samples the equation at 257 loaded radii between the rim and 1.25 R0
    /// (about 5 us), so it is made only where it can differ from one: rows whose secant did not
    /// converge, and rows with camber whose load is within three times what the camber
    /// deflection alone carries (the equation's Fz at R_omega and at 1.25 R0: there the camber
    /// term can fold the equation back). On MFeval's grids (0.5 to 1.5 FNOMIN) every row has
    /// one root.
    pub fn loaded_radius_check(&self, out: &TireOutput) -> Option<RlCheck> {
        if self.version == MfVersion::Mf61 || !(out.fz > 0.0) {
            return None;
        }
        let m = &self.params;
        let r0 = m.UNLOADED_RADIUS;
        let romega = r0 * (m.Q_RE0 + m.Q_V1 * (out.omega * r0 / m.LONGVL).powi(2));
        let dpi = (out.p - m.NOMPRES) / m.NOMPRES;
        let residual = solver::rl_62_residual(m, out.fz, out.rl, out.gamma, out.omega, dpi, out.fx, out.fy, romega);
        let converged = residual.abs() <= m.FNOMIN * 1e-6;
        // where the equation can fold back: the load within three times what the camber
        // deflection alone carries (the equation's Fz at R_omega and at 1.25 R0)
        let camber_load = || {
            let at = |rl: f64| solver::rl_62_residual(m, 0.0, rl, out.gamma, out.omega, dpi, out.fx, out.fy, romega);
            at(romega).max(at(1.25 * r0))
        };
        let search = !converged || (out.gamma != 0.0 && out.fz < 3.0 * camber_load());
        let found = search.then(|| solver::rl_62_roots(m, out.fz, out.gamma, out.omega, dpi, out.fx, out.fy, romega, out.rl));
        Some(RlCheck {
            residual,
            converged,
            roots: found.map(|f| f.0),
            root: if converged { Some(out.rl) } else { found.and_then(|f| f.1) },
        })
    }

    /// How many of `points` the input limits move (when `opts.limits` is on, as MFeval warns):
    /// for each limit that acts on at least one point, its description and the count. The
    /// limits are those of [`MfOptions::limits`]: slip angle to ALPMIN..ALPMAX, inclination to
    /// CAMMIN..CAMMAX, slip ratio to KPUMIN..KPUMAX, load above FZMAX and (the low-load
    /// reduction) below FZMIN, pressure to PRESMIN..PRESMAX, and the low-speed model below VXLOW.
    pub fn limits_hit(&self, points: &[OperatingPoint], opts: &MfOptions) -> Vec<(String, usize)> {
        if !opts.limits {
            return Vec::new();
        }
        let m = &self.params;
        type Test<'a> = (String, Box<dyn Fn(&OperatingPoint) -> bool + 'a>);
        let p_of = |op: &OperatingPoint| if op.p == 0.0 { m.INFLPRES } else { op.p };
        let tests: Vec<Test> = vec![
            (
                format!("slip angle below ALPMIN = {}", m.ALPMIN),
                Box::new(|op| op.alpha < m.ALPMIN),
            ),
            (
                format!("slip angle above ALPMAX = {}", m.ALPMAX),
                Box::new(|op| op.alpha > m.ALPMAX),
            ),
            (
                format!("inclination below CAMMIN = {}", m.CAMMIN),
                Box::new(|op| op.gamma < m.CAMMIN),
            ),
            (
                format!("inclination above CAMMAX = {}", m.CAMMAX),
                Box::new(|op| op.gamma > m.CAMMAX),
            ),
            (
                format!("slip ratio below KPUMIN = {}", m.KPUMIN),
                Box::new(|op| op.kappa < m.KPUMIN),
            ),
            (
                format!("slip ratio above KPUMAX = {}", m.KPUMAX),
                Box::new(|op| op.kappa > m.KPUMAX),
            ),
            (format!("load above FZMAX = {} N", m.FZMAX), Box::new(|op| op.fz > m.FZMAX)),
            ("load below zero (no contact: zero forces)".to_string(), Box::new(|op| op.fz < 0.0)),
            (
                format!("load below FZMIN = {} N (low-load reduction)", m.FZMIN),
                Box::new(|op| op.fz >= 0.0 && op.fz < m.FZMIN),
            ),
            (
                format!("pressure below PRESMIN = {} Pa", m.PRESMIN),
                Box::new(move |op| p_of(op) < m.PRESMIN),
            ),
            (
                format!("pressure above PRESMAX = {} Pa", m.PRESMAX),
                Box::new(move |op| p_of(op) > m.PRESMAX),
            ),
            (
                format!("speed below VXLOW = {} m/s (low-speed model)", m.VXLOW),
                Box::new(|op| op.vx.abs() < m.VXLOW),
            ),
        ];
        tests
            .into_iter()
            .filter_map(|(what, hit)| {
                let n = points.iter().filter(|op| hit(op)).count();
                (n > 0).then_some((what, n))
            })
            .collect()
    }

    /// Evaluate many points in parallel into `out` (same length as `inputs`), in blocks of
    /// eight with the CPU's AVX2 (sixteen with AVX-512 when built with the `avx512` feature;
    /// one at a time without either), within a few ulp of [`Self::evaluate`].
    /// No allocation per point. The first non-finite input is an error naming its 1-based row
    /// (`out` is then partly written: the kernels test each block's inputs as they load them,
    /// in parallel, and stop at the first bad one).
    pub fn evaluate_batch(&self, inputs: &[OperatingPoint], opts: &MfOptions, out: &mut [TireOutput]) -> Result<(), EvalError> {
        assert_eq!(inputs.len(), out.len(), "evaluate_batch: inputs and out differ in length");
        let isa = batch::Isa::detect_cached();
        let bad = out
            .par_chunks_mut(BLOCK)
            .zip(inputs.par_chunks(BLOCK))
            .enumerate()
            .find_map_first(|(k, (o, i))| self.eval_points(isa, i, k * BLOCK, opts, o).err());
        bad.map_or(Ok(()), Err)
    }

    /// Evaluate points given as columns (structure of arrays) into output columns: `inputs`
    /// holds Fz, kappa, alpha, gamma, phit, Vx, P (SI, ISO-W; P 0 for INFLPRES), each of the same
    /// length n; `out` holds the 30 outputs in [`kingpin_tire::OUTPUT_NAMES`] order, each of
    /// length n (a programming error otherwise: panics). In parallel over chunks of points,
    /// in blocks as [`Self::evaluate_batch`], no allocation per point. The first
    /// non-finite input is an error naming its 1-based row and column (`out` is then partly
    /// written, as in [`Self::evaluate_batch`]).
    pub fn evaluate_columns(&self, inputs: [&[f64]; 7], opts: &MfOptions, out: &mut [&mut [f64]]) -> Result<(), EvalError> {
        let n = inputs[0].len();
        assert!(
            out.len() == 30 && inputs.iter().all(|c| c.len() == n) && out.iter().all(|c| c.len() == n),
            "evaluate_columns: 7 input and 30 output columns of one length"
        );
        // every output column cut into the same chunks; each chunk of points fills its pieces
        let mut chunks: Vec<Vec<&mut [f64]>> = (0..n.div_ceil(BLOCK)).map(|_| Vec::with_capacity(30)).collect();
        for col in out.iter_mut() {
            for (k, piece) in col.chunks_mut(BLOCK).enumerate() {
                chunks[k].push(piece);
            }
        }
        let isa = batch::Isa::detect_cached();
        let bad = chunks.into_par_iter().enumerate().find_map_first(|(k, mut pieces)| {
            let start = k * BLOCK;
            let len = pieces.first().map_or(0, |c| c.len());
            let load = |i: usize, len: usize, stride: usize, cols: &mut [f64]| {
                for (f, col) in inputs.iter().enumerate() {
                    cols[f * stride..][..len].copy_from_slice(&col[start + i..][..len]);
                }
            };
            let mut store = |i: usize, len: usize, stride: usize, cols: &[f64]| {
                for (f, piece) in pieces.iter_mut().enumerate() {
                    piece[i..][..len].copy_from_slice(&cols[f * stride..][..len]);
                    // the next block's piece of this column, fetched while the kernel computes it
                    batch::prefetch_next(piece, i + len, len);
                }
            };
            let done = batch::evaluate_with(isa, self.job(opts, len, &load, &mut store));
            done.err().map(|e| non_finite(e, start, inputs[e.input][start + e.point]))
        });
        bad.map_or(Ok(()), Err)
    }

    /// Like [`Self::evaluate_batch`] on one thread.
    pub fn evaluate_batch_serial(&self, inputs: &[OperatingPoint], opts: &MfOptions, out: &mut [TireOutput]) -> Result<(), EvalError> {
        assert_eq!(inputs.len(), out.len(), "evaluate_batch_serial: inputs and out differ in length");
        self.eval_points(batch::Isa::detect_cached(), inputs, 0, opts, out)
    }

    /// Points through the kernel compiled for `isa`, in blocks of its lane count, up to the
    /// first non-finite input (an error naming its row: `before` rows come before `inputs`).
    fn eval_points(
        &self,
        isa: batch::Isa,
        inputs: &[OperatingPoint],
        before: usize,
        opts: &MfOptions,
        out: &mut [TireOutput],
    ) -> Result<(), EvalError> {
        let load = |i: usize, len: usize, stride: usize, cols: &mut [f64]| {
            for (j, p) in inputs[i..][..len].iter().enumerate() {
                for (f, v) in input_values(p).into_iter().enumerate() {
                    cols[f * stride + j] = v;
                }
            }
        };
        let mut store = |i: usize, len: usize, stride: usize, cols: &[f64]| {
            for (j, o) in out[i..][..len].iter_mut().enumerate() {
                *o = TireOutput::from_array(&std::array::from_fn(|f| cols[f * stride + j]));
            }
            // the next block's 240 bytes a point, fetched while the kernel computes it
            batch::prefetch_next(out, i + len, len);
        };
        let done = batch::evaluate_with(isa, self.job(opts, inputs.len(), &load, &mut store));
        done.map_err(|e| non_finite(e, before, input_values(&inputs[e.point])[e.input]))
    }

    /// A kernel's job: `n` points of this tyre with `opts`, read by `load`, written by `store`.
    fn job<'a>(&'a self, opts: &'a MfOptions, n: usize, load: batch::Load<'a>, store: batch::Store<'a>) -> batch::Job<'a> {
        batch::Job {
            m: &self.params,
            ver: self.version,
            o: opts,
            n,
            load,
            store,
        }
    }

    /// [`Self::evaluate_batch_serial`] on a chosen kernel (for tests and benchmarks): `avx512`
    /// (sixteen lanes), `avx2` (eight lanes) or `baseline` (one point at a time); `None` when
    /// this CPU cannot run it or this build does not have it (`avx512` without the feature).
    #[doc(hidden)]
    pub fn evaluate_batch_on(
        &self,
        kernel: &str,
        inputs: &[OperatingPoint],
        opts: &MfOptions,
        out: &mut [TireOutput],
    ) -> Option<Result<(), EvalError>> {
        let isa = match kernel {
            "avx2" => batch::Isa::Avx2,
            "avx512" => batch::Isa::Avx512,
            _ => batch::Isa::Baseline,
        };
        assert_eq!(inputs.len(), out.len(), "evaluate_batch_on: inputs and out differ in length");
        isa.available().then(|| self.eval_points(isa, inputs, 0, opts, out))
    }

    /// Write the tyre as an MF 6.1/6.2 property file in SI units and standard block order.
    /// Unknown entries and blocks are written back (tables converted to SI; unknown numeric keys
    /// as written, since their dimension is unknown).
    pub fn to_tir(&self) -> String {
        let mut out = String::new();
        let src = self
            .source
            .as_ref()
            .map(|p| p.display().to_string())
            .unwrap_or_else(|| "<input>".into());
        let _ = writeln!(out, "$ written by kingpin {} from {}", env!("CARGO_PKG_VERSION"), src);
        if let Some(p) = self.provenance() {
            for line in p.header() {
                let _ = writeln!(out, "$ {line}");
            }
        }
        out.push_str("[MDI_HEADER]\n");
        tir::write_entry(&mut out, "FILE_TYPE", "'tir'", None);
        tir::write_entry(&mut out, "FILE_VERSION", "3", None);
        tir::write_entry(&mut out, "FILE_FORMAT", "'ASCII'", None);
        for (_, e) in self.extra_entries.iter().filter(|(b, _)| b == "MDI_HEADER") {
            if !["FILE_TYPE", "FILE_VERSION", "FILE_FORMAT"].contains(&e.key.as_str()) {
                tir::write_entry(&mut out, &e.key, &e.value.to_tir_text(), e.comment.as_deref());
            }
        }
        out.push_str("[UNITS]\n");
        for (k, v) in [
            ("LENGTH", "'meter'"),
            ("FORCE", "'newton'"),
            ("ANGLE", "'radian'"),
            ("MASS", "'kg'"),
            ("TIME", "'second'"),
        ] {
            tir::write_entry(&mut out, k, v, None);
        }
        let v52_only = [
            "PHY3", "PTX1", "PTX2", "PTX3", "PTY1", "PTY2", "LSGKP", "LSGAL", "Q_A1", "Q_A2", "LGAX", "LGAY", "LGAZ", "QTZ1", "MBELT",
        ];
        let v62_only = [
            "Q_FCY2", "Q_CAM1", "Q_CAM2", "Q_CAM3", "Q_FYS1", "Q_FYS2", "Q_FYS3", "ENV_C1", "ENV_C2",
        ];
        for block in params::standard_blocks() {
            let _ = writeln!(out, "${:-<60}", block.to_ascii_lowercase());
            let _ = writeln!(out, "[{block}]");
            for p in PARAMS.iter().filter(|p| p.block == block) {
                let was_present = self.present.contains(&p.key);
                let relevant = match self.version {
                    MfVersion::Mf52 => !v62_only.contains(&p.key),
                    MfVersion::Mf61 => !v52_only.contains(&p.key) && !v62_only.contains(&p.key),
                    MfVersion::Mf62 => !v52_only.contains(&p.key),
                };
                if p.key == "FITTYP" && !was_present {
                    continue;
                }
                if was_present || relevant {
                    let v = self.params.get(p.key).unwrap_or(p.default);
                    tir::write_entry(&mut out, p.key, &tir::format_number(v), Some(p.doc));
                }
            }
            for (_, e) in self.extra_entries.iter().filter(|(b, _)| b == block) {
                tir::write_entry(&mut out, &e.key, &e.value.to_tir_text(), e.comment.as_deref());
            }
        }
        let std_blocks = params::standard_blocks();
        let mut written: Vec<&str> = Vec::new();
        for (b, e) in &self.extra_entries {
            if !std_blocks.contains(&b.as_str()) && !META_BLOCKS.contains(&b.as_str()) {
                if !written.contains(&b.as_str()) {
                    written.push(b);
                    if b.is_empty() {
                        out.push_str("$ entries before the first block\n");
                    } else {
                        let _ = writeln!(out, "[{b}]");
                    }
                    for (_, e2) in self.extra_entries.iter().filter(|(b2, _)| b2 == b) {
                        tir::write_entry(&mut out, &e2.key, &e2.value.to_tir_text(), e2.comment.as_deref());
                    }
                }
                let _ = e;
            }
        }
        for b in &self.extra_blocks {
            let _ = writeln!(out, "[{}]", b.name);
            tir::write_items(&mut out, &b.items);
        }
        out
    }

    /// What stays constant at one point while a fitted quantity is differentiated with respect
    /// to its own coefficients.
    fn held(&self, which: PureForce, o: &MfOptions, op: &OperatingPoint, pre: &solver::Pre, g_star: f64) -> Held {
        use kingpin_num::scalar::Dual;
        match which {
            PureForce::Mz => {
                let oc = MfOptions { combined: true, ..*o };
                let out = solver::evaluate(&self.params, self.version, &oc, op);
                let sfx = solver::mz_fx_moment::<f64>(&self.params, pre, out.fx, out.fy, None);
                Held::MzCombined {
                    rest: out.mz - sfx,
                    fx: out.fx,
                    fy: out.fy,
                }
            }
            PureForce::Fy0 | PureForce::Fx0 => Held::Nothing,
            PureForce::Mz0 => Held::Mz(solver::mz0_inputs(&self.params, o, self.version, pre)),
            PureForce::Fx | PureForce::My => Held::Fx0(solver::fx0::<f64>(&self.params, o, pre, 0.0, false, None).fx0),
            PureForce::Mx => Held::Fy(solver::fy0::<f64>(&self.params, o, self.version, pre, pre.alpha, g_star, false, None).fy0),
            PureForce::Fy => Held::Fy0(solver::fy0::<Dual>(
                &self.params,
                o,
                self.version,
                pre,
                Dual { v: pre.alpha, d: 0.0 },
                g_star,
                false,
                None,
            )),
        }
    }

    /// The fitted quantity at one point, differentiated with respect to `seed`.
    fn quantity(
        &self,
        which: PureForce,
        o: &MfOptions,
        pre: &solver::Pre,
        g_star: f64,
        held: &Held,
        seed: Option<params::ParamId>,
    ) -> kingpin_num::scalar::Dual {
        use kingpin_num::scalar::Dual;
        let m = &self.params;
        let nan = Dual { v: f64::NAN, d: f64::NAN };
        match (which, held) {
            (PureForce::Fy0, _) => solver::fy0::<Dual>(m, o, self.version, pre, Dual { v: pre.alpha, d: 0.0 }, g_star, false, seed).fy0,
            (PureForce::Fx0, _) => solver::fx0::<Dual>(m, o, pre, 0.0, false, seed).fx0,
            (PureForce::Mz0, Held::Mz(inp)) => solver::mz0::<Dual>(m, o, pre, inp, seed).0,
            (PureForce::Fx, Held::Fx0(fx0)) => {
                let a_star = solver::alpha_star(o, pre, pre.alpha);
                solver::fx_combined::<Dual>(m, o, pre, a_star, g_star, *fx0, seed)
            }
            (PureForce::Fy, Held::Fy0(lat)) => {
                let a_star = solver::alpha_star(o, pre, Dual { v: pre.alpha, d: 0.0 });
                solver::fy_combined::<Dual>(m, o, pre, a_star, g_star, lat, lat.zeta2, seed).0
            }
            (PureForce::Mx, Held::Fy(fy)) => solver::mx::<Dual>(m, pre, *fy, seed),
            (PureForce::My, Held::Fx0(fx0)) => solver::my::<Dual>(m, self.version, pre, *fx0, seed),
            (PureForce::Mz, Held::MzCombined { rest, fx, fy }) => solver::mz_fx_moment::<Dual>(m, pre, *fx, *fy, seed) + *rest,
            _ => nan,
        }
    }

    /// A fitted quantity at `op` and its exact derivative with respect to the coefficient `wrt`
    /// (0 when `None`): the same equations as [`Self::evaluate`], for fitting. Pure-slip
    /// quantities (Fy0, Fx0, Mz0) leave out the combined weighting; the combined-slip ones (Fx,
    /// Fy) are the weighted forces with the pure-slip coefficients held, and the combined Mz
    /// (always with the combined weighting, whatever `opts` says) with everything but SSZ1 ..
    /// SSZ4 held. No turn slip. Inputs must be finite.
    pub fn pure_force(&self, which: PureForce, op: &OperatingPoint, opts: &MfOptions, wrt: Option<params::ParamId>) -> (f64, f64) {
        let o = MfOptions { turn_slip: false, ..*opts };
        let pre = solver::parse_inputs(&self.params, &o, &solver::Inputs::from(op));
        let g_star = if o.alpha_star { pre.gamma.sin() } else { pre.gamma };
        let held = self.held(which, &o, op, &pre, g_star);
        let d = self.quantity(which, &o, &pre, g_star, &held, wrt);
        (d.v, d.d)
    }

    /// [`Self::pure_force`] at `op` with its exact gradient with respect to each of `wrt` (into
    /// `grad`, same length), the input processing and the held quantities done once.
    pub fn pure_force_gradient(
        &self,
        which: PureForce,
        op: &OperatingPoint,
        opts: &MfOptions,
        wrt: &[params::ParamId],
        grad: &mut [f64],
    ) -> f64 {
        let o = MfOptions { turn_slip: false, ..*opts };
        let pre = solver::parse_inputs(&self.params, &o, &solver::Inputs::from(op));
        let g_star = if o.alpha_star { pre.gamma.sin() } else { pre.gamma };
        let held = self.held(which, &o, op, &pre, g_star);
        let mut value = f64::NAN;
        for (g, id) in grad.iter_mut().zip(wrt) {
            let d = self.quantity(which, &o, &pre, g_star, &held, Some(*id));
            *g = d.d;
            value = d.v;
        }
        if wrt.is_empty() {
            value = self.quantity(which, &o, &pre, g_star, &held, None).v;
        }
        value
    }

    /// The curvature factor E of the fitted curve (Ey of 4.E24, Ex of 4.E14, the trail's Et of
    /// 4.E44, Exa of 4.E56, Eyk of 4.E64; before the limit at 1) at `op`, with its derivative
    /// with respect to `wrt`: for shape constraints.
    pub fn pure_curvature(&self, which: PureForce, op: &OperatingPoint, wrt: Option<params::ParamId>) -> (f64, f64) {
        use kingpin_num::scalar::Dual;
        let o = MfOptions {
            turn_slip: false,
            limits: false,
            combined: false,
            alpha_star: false,
        };
        let m = &self.params;
        let pre = solver::parse_inputs(m, &o, &solver::Inputs::from(op));
        let e = match which {
            PureForce::Fy0 => solver::fy0::<Dual>(m, &o, self.version, &pre, Dual { v: pre.alpha, d: 0.0 }, pre.gamma, false, wrt).ey,
            PureForce::Fx0 => solver::fx0::<Dual>(m, &o, &pre, 0.0, false, wrt).ex,
            PureForce::Mz0 => {
                let inp = solver::mz0_inputs(m, &o, self.version, &pre);
                solver::mz0::<Dual>(m, &o, &pre, &inp, wrt).1
            }
            PureForce::Fx => solver::combined_x_factors::<Dual>(m, &o, &pre, pre.gamma, wrt).2,
            PureForce::Fy => solver::combined_y_factors::<Dual>(m, &o, &pre, Dual { v: pre.alpha, d: 0.0 }, pre.gamma, wrt).2,
            // no curvature factor in Mx, My, the s Fx term of Mz: 0 (the constraint never binds)
            PureForce::Mx | PureForce::My | PureForce::Mz => Dual { v: 0.0, d: 0.0 },
        };
        (e.v, e.d)
    }

    /// Nominal load FNOMIN \[N\].
    pub fn fnomin(&self) -> f64 {
        self.params.FNOMIN
    }
}

/// Convert the columns of known table blocks to SI.
fn convert_table(b: &mut Block, us: &UnitSystem) {
    use kingpin_tire::units::Dim;
    let dims: &[Dim] = match b.name.as_str() {
        "DEFLECTION_LOAD_CURVE" | "BOTTOMING_CURVE" => &[Dim::LENGTH, Dim::FORCE],
        _ => return,
    };
    for it in &mut b.items {
        if let Item::Row(r) = it {
            for (v, d) in r.iter_mut().zip(dims) {
                *v *= us.factor(*d);
            }
        }
    }
}

/// The inputs' names in [`input_values`] order, as errors give them.
const INPUT_NAMES: [&str; 7] = ["Fz", "kappa", "alpha", "gamma", "phit", "Vx", "P"];

/// Fz, kappa, alpha, gamma, phit, Vx, P: the order of the kernels' inputs.
#[inline(always)]
fn input_values(op: &OperatingPoint) -> [f64; 7] {
    [op.fz, op.kappa, op.alpha, op.gamma, op.phit, op.vx, op.p]
}

/// The error for a kernel's non-finite input `value`, `before` rows coming before its batch.
fn non_finite(e: batch::NonFinite, before: usize, value: f64) -> EvalError {
    EvalError::NonFinite {
        row: before + e.point + 1,
        field: INPUT_NAMES[e.input],
        value,
    }
}

fn check_finite(op: &OperatingPoint, row: usize) -> Result<(), EvalError> {
    let values = input_values(op);
    match values.iter().position(|v| !v.is_finite()) {
        Some(f) => Err(EvalError::NonFinite {
            row,
            field: INPUT_NAMES[f],
            value: values[f],
        }),
        None => Ok(()),
    }
}

impl TireModel for MagicFormula {
    fn evaluate(&self, op: &OperatingPoint) -> Result<TireOutput, ModelError> {
        check_finite(op, 1).map_err(|e| match e {
            EvalError::NonFinite { field, value, .. } => ModelError::NonFinite { field, value },
        })?;
        Ok(solver::evaluate(&self.params, self.version, &MfOptions::default(), op))
    }
    fn validity(&self) -> Option<kingpin_tire::Validity> {
        let m = &self.params;
        let stated = |a: &str, b: &str| self.present.contains(&a) && self.present.contains(&b);
        Some(kingpin_tire::Validity {
            load: (m.FZMIN, m.FZMAX),
            inclination: (m.CAMMIN, m.CAMMAX),
            pressure: (self.version != MfVersion::Mf52 && stated("PRESMIN", "PRESMAX")).then_some((m.PRESMIN, m.PRESMAX)),
            slip_angle: stated("ALPMIN", "ALPMAX").then_some((m.ALPMIN, m.ALPMAX)),
            slip_ratio: stated("KPUMIN", "KPUMAX").then_some((m.KPUMIN, m.KPUMAX)),
        })
    }

    fn sources(&self) -> Option<kingpin_tire::Sources> {
        self.provenance().map(|p| p.sources())
    }

    fn tested(&self) -> Option<kingpin_tire::Tested> {
        let p = self.provenance()?;
        (!(p.pressures.is_empty() && p.inclinations.is_empty())).then_some(kingpin_tire::Tested {
            pressures: p.pressures,
            inclinations: p.inclinations,
        })
    }

    fn nominal_load(&self) -> f64 {
        self.params.FNOMIN
    }
    fn nominal_pressure(&self) -> Option<f64> {
        Some(self.params.NOMPRES)
    }
    fn unloaded_radius(&self) -> f64 {
        self.params.UNLOADED_RADIUS
    }
    fn nominal_speed(&self) -> Option<f64> {
        Some(self.params.LONGVL)
    }
    /// Richardson differences for every output, except dFy/dalpha, which is the engine's exact
    /// derivative (the `ikya` output, dual numbers through the lateral chain).
    fn derivative(&self, op: &OperatingPoint, wrt: kingpin_tire::Input) -> Result<TireOutput, ModelError> {
        let mut d = kingpin_tire::richardson(self, op, wrt)?;
        if wrt == kingpin_tire::Input::Alpha {
            d.fy = TireModel::evaluate(self, op)?.ikya;
        }
        Ok(d)
    }
    fn name(&self) -> String {
        match &self.source {
            Some(p) => format!(
                "{} ({})",
                p.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default(),
                self.version
            ),
            None => format!("{}", self.version),
        }
    }
}
