//! The one in-memory form of a test run: named columns, SI units, ISO-W signs.

use kingpin_tire::axes::{Convention, Quantity};
use kingpin_tire::units::Kind;
use kingpin_tire::OperatingPoint;
use serde::Serialize;

/// A physical signal Kingpin knows. Stored in SI units and ISO-W signs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
pub enum Signal {
    /// Elapsed time \[s\].
    Time,
    /// Road (forward) speed [m/s].
    Speed,
    /// Wheel rotational speed (magnitude) [rad/s].
    WheelSpeed,
    /// Slip angle \[rad\].
    SlipAngle,
    /// Inclination angle \[rad\].
    Inclination,
    /// Loaded radius \[m\].
    LoadedRadius,
    /// Effective rolling radius \[m\].
    EffectiveRadius,
    /// Inflation pressure \[Pa\].
    Pressure,
    /// Longitudinal force \[N\].
    Fx,
    /// Lateral force \[N\].
    Fy,
    /// Vertical force, positive in compression \[N\].
    Fz,
    /// Overturning moment [N m].
    Mx,
    /// Rolling resistance moment [N m].
    My,
    /// Aligning moment [N m].
    Mz,
    /// Slip ratio based on the effective radius: kappa [-].
    SlipRatio,
    /// Slip ratio based on the loaded radius [-] (kept as a channel, not used as kappa).
    SlipRatioLoaded,
    /// Turn slip [1/m].
    TurnSlip,
    /// A temperature \[degC\] (road, tread, ambient).
    Temperature,
}

impl Signal {
    /// The signed quantity for convention conversion.
    pub fn quantity(self) -> Quantity {
        match self {
            Signal::Fx => Quantity::Fx,
            Signal::Fy => Quantity::Fy,
            Signal::Fz => Quantity::Fz,
            Signal::Mx => Quantity::Mx,
            Signal::My => Quantity::My,
            Signal::Mz => Quantity::Mz,
            Signal::SlipAngle => Quantity::Alpha,
            Signal::Inclination => Quantity::Gamma,
            Signal::SlipRatio | Signal::SlipRatioLoaded => Quantity::Kappa,
            Signal::TurnSlip => Quantity::Phit,
            _ => Quantity::Unsigned,
        }
    }

    /// The unit kind of the SI values.
    pub fn kind(self) -> Kind {
        match self {
            Signal::Time => Kind::Time,
            Signal::Speed => Kind::Speed,
            Signal::WheelSpeed => Kind::AngularSpeed,
            Signal::SlipAngle | Signal::Inclination => Kind::Angle,
            Signal::LoadedRadius | Signal::EffectiveRadius => Kind::Length,
            Signal::Pressure => Kind::Pressure,
            Signal::Fx | Signal::Fy | Signal::Fz => Kind::Force,
            Signal::Mx | Signal::My | Signal::Mz => Kind::Moment,
            Signal::SlipRatio | Signal::SlipRatioLoaded => Kind::Dimensionless,
            Signal::TurnSlip => Kind::Dimensionless,
            Signal::Temperature => Kind::Temperature,
        }
    }

    /// The TTC channel name of a signal (the names Kingpin writes in .dat and CSV).
    pub fn ttc_name(self) -> &'static str {
        match self {
            Signal::Time => "ET",
            Signal::Speed => "V",
            Signal::WheelSpeed => "N",
            Signal::SlipAngle => "SA",
            Signal::Inclination => "IA",
            Signal::LoadedRadius => "RL",
            Signal::EffectiveRadius => "RE",
            Signal::Pressure => "P",
            Signal::Fx => "FX",
            Signal::Fy => "FY",
            Signal::Fz => "FZ",
            Signal::Mx => "MX",
            Signal::My => "MY",
            Signal::Mz => "MZ",
            Signal::SlipRatio => "SL",
            Signal::SlipRatioLoaded => "SR",
            Signal::TurnSlip => "PHIT",
            Signal::Temperature => "TEMP",
        }
    }

    /// Recognise a channel name (TTC, TYDEX and common CSV spellings).
    pub fn from_name(name: &str) -> Option<Signal> {
        let n = name.trim().to_ascii_uppercase();
        Some(match n.as_str() {
            "ET" | "TIME" | "RUNTIME" | "T" => Signal::Time,
            "V" | "VX" | "LONGVEL" | "SPEED" => Signal::Speed,
            "N" | "OMEGA" | "ROTSPEED" | "WHEELSPEED" => Signal::WheelSpeed,
            "SA" | "ALPHA" | "SLIPANGL" | "SLIP_ANGLE" => Signal::SlipAngle,
            "IA" | "GAMMA" | "INCLANGL" | "CAMBER" => Signal::Inclination,
            "RL" | "RLOADED" | "LOADRAD" => Signal::LoadedRadius,
            "RE" | "REFF" | "EFFROLRAD" => Signal::EffectiveRadius,
            "P" | "INFLPRES" | "PRESSURE" => Signal::Pressure,
            "FX" | "FXW" | "FCX" => Signal::Fx,
            "FY" | "FYW" | "FCY" => Signal::Fy,
            "FZ" | "FZW" | "FCZ" => Signal::Fz,
            "MX" | "MXW" => Signal::Mx,
            "MY" | "MYW" => Signal::My,
            "MZ" | "MZW" => Signal::Mz,
            "SL" | "KAPPA" | "LONGSLIP" => Signal::SlipRatio,
            "SR" => Signal::SlipRatioLoaded,
            "PHIT" | "TURNSLIP" => Signal::TurnSlip,
            "RST" | "TSTI" | "TSTC" | "TSTO" | "AMBTMP" => Signal::Temperature,
            _ => return None,
        })
    }
}

/// One column.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Channel {
    /// Name as in the source file.
    pub name: String,
    /// The signal, if known (then `values` are SI and ISO-W).
    pub signal: Option<Signal>,
    /// Unit of `values`: the SI unit for known units, else the source unit (values unchanged).
    pub unit: String,
    /// Unit as written in the source.
    pub source_unit: String,
    /// The samples.
    #[serde(skip)]
    pub values: Vec<f64>,
}

/// File formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Format {
    /// TTC ASCII `.dat`.
    TtcDat,
    /// MATLAB `.mat` (TTC layout).
    Mat,
    /// TYDEX `.tdx`.
    Tydex,
    /// CSV.
    Csv,
    /// Made in memory (virtual protocol).
    Synthetic,
}

/// File-level information.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Meta {
    /// Title line or header.
    pub title: String,
    /// Source path.
    pub path: Option<String>,
    /// Source format.
    pub format: Option<Format>,
    /// Sign convention of the source.
    pub convention: Convention,
    /// Other key/value information (TTC `tireid`, `testid`, `source`; TYDEX header/constants).
    pub info: Vec<(String, String)>,
}

/// A test run in SI and ISO-W.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Run {
    /// File-level information.
    pub meta: Meta,
    /// Columns, all of the same length.
    pub channels: Vec<Channel>,
}

impl Run {
    /// Number of samples.
    pub fn len(&self) -> usize {
        self.channels.first().map_or(0, |c| c.values.len())
    }

    /// No samples.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The first channel carrying `s` (the TTC `SL` before any other slip ratio, etc.).
    pub fn signal(&self, s: Signal) -> Option<&[f64]> {
        self.channels.iter().find(|c| c.signal == Some(s)).map(|c| c.values.as_slice())
    }

    /// A channel by source name (case-insensitive).
    pub fn channel(&self, name: &str) -> Option<&Channel> {
        self.channels.iter().find(|c| c.name.eq_ignore_ascii_case(name))
    }

    /// Duration from the time channel \[s\].
    pub fn duration(&self) -> Option<f64> {
        let t = self.signal(Signal::Time)?;
        Some(t.last()? - t.first()?)
    }

    /// Operating point of sample `i` (absent signals are 0; absent pressure means the model's).
    pub fn operating_point(&self, i: usize) -> OperatingPoint {
        let g = |s| self.signal(s).and_then(|v| v.get(i).copied()).unwrap_or(0.0);
        OperatingPoint {
            fz: g(Signal::Fz),
            kappa: g(Signal::SlipRatio),
            alpha: g(Signal::SlipAngle),
            gamma: g(Signal::Inclination),
            phit: g(Signal::TurnSlip),
            vx: g(Signal::Speed),
            p: g(Signal::Pressure),
        }
    }

    /// Rows (1-based) with a NaN in any known signal: count and the first few.
    pub fn nan_rows(&self) -> (usize, Vec<usize>) {
        let mut count = 0;
        let mut first = Vec::new();
        for i in 0..self.len() {
            if self.channels.iter().any(|c| c.signal.is_some() && c.values[i].is_nan()) {
                count += 1;
                if first.len() < 5 {
                    first.push(i + 1);
                }
            }
        }
        (count, first)
    }

    /// Drop rows with a NaN in any known signal; returns how many were dropped.
    pub fn drop_nan_rows(&mut self) -> usize {
        let keep: Vec<bool> = (0..self.len())
            .map(|i| !self.channels.iter().any(|c| c.signal.is_some() && c.values[i].is_nan()))
            .collect();
        let n = keep.iter().filter(|k| !**k).count();
        for c in &mut self.channels {
            let mut it = keep.iter();
            c.values.retain(|_| *it.next().unwrap_or(&true));
        }
        n
    }

    /// Keep only the samples in `range`.
    pub fn slice(&self, range: std::ops::Range<usize>) -> Run {
        Run {
            meta: self.meta.clone(),
            channels: self
                .channels
                .iter()
                .map(|c| Channel {
                    values: c.values[range.clone()].to_vec(),
                    ..c.clone()
                })
                .collect(),
        }
    }
}

/// Convert a raw column to SI / ISO-W in place, given its unit and the source convention.
/// Returns the unit now describing the values.
pub(crate) fn to_internal(values: &mut [f64], signal: Option<Signal>, unit: &str, conv: Convention) -> String {
    let du = kingpin_tire::units::data_unit(unit);
    let Some(du) = du else {
        return unit.to_string();
    };
    let sign = signal.map_or(1.0, |s| conv.sign_to_iso_w(s.quantity()));
    for v in values.iter_mut() {
        *v = du.to_si(*v) * sign;
    }
    kingpin_tire::units::DataUnit::si_name(du.kind).to_string()
}

/// The inverse of [`to_internal`]: SI / ISO-W back to `unit` in convention `conv`.
pub(crate) fn from_internal(values: &[f64], signal: Option<Signal>, unit: &str, conv: Convention) -> Vec<f64> {
    match kingpin_tire::units::data_unit(unit) {
        Some(du) => {
            let sign = signal.map_or(1.0, |s| conv.sign_to_iso_w(s.quantity()));
            values.iter().map(|v| du.from_si(v * sign)).collect()
        }
        None => values.to_vec(),
    }
}
