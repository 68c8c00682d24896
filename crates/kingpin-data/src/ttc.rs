//! FSAE TTC (Calspan TIRF) ASCII `.dat` files: line 1 title, line 2 channel names, line 3 units,
//! then rows of numbers separated by tabs or blanks. Units come from the units line (SI files:
//! `kph`, `deg`, `kPa`, `N`, `N-m`; USCS files: `mph`, `lb`, `ft-lb`, `in`, `psi`, `deg F`), never
//! from guessing. The TTC sign convention is SAE.

use crate::error::{io, DataError};
use crate::run::{from_internal, to_internal, Channel, Format, Meta, Run, Signal};
use kingpin_tire::axes::Convention;
use kingpin_tire::units::data_unit;
use std::fmt::Write as _;
use std::path::Path;

/// Read a `.dat` file; `conv` is the sign convention of the file (TTC: SAE).
pub fn read_dat(path: impl AsRef<Path>, conv: Convention) -> Result<Run, DataError> {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).map_err(|e| io(path, e))?;
    let mut run = parse_dat(&text, &path.display().to_string(), conv)?;
    run.meta.path = Some(path.display().to_string());
    Ok(run)
}

/// Split a line on tabs, or on runs of blanks if it has no tab.
fn fields(line: &str) -> Vec<&str> {
    if line.contains('\t') {
        line.split('\t').map(str::trim).collect()
    } else {
        line.split_whitespace().collect()
    }
}

/// Check units of known signals and build the channel list; values converted in place.
/// `signal_of` says which signal a channel name carries.
pub(crate) fn build_channels(
    file: &str,
    names: &[String],
    units: &[String],
    mut cols: Vec<Vec<f64>>,
    conv: Convention,
    signal_of: impl Fn(&str) -> Option<Signal>,
) -> Result<Vec<Channel>, DataError> {
    if cols.len() != names.len() {
        return Err(DataError::Format {
            file: file.into(),
            message: format!("{} channels are named but the data has {} columns", names.len(), cols.len()),
        });
    }
    let mut out = Vec::with_capacity(names.len());
    for (i, name) in names.iter().enumerate() {
        let unit = units.get(i).cloned().unwrap_or_default();
        let mut signal = signal_of(name);
        // A second column of a signal already present (e.g. a second temperature) is kept by name.
        if signal.is_some() && signal != Some(Signal::Temperature) && out.iter().any(|c: &Channel| c.signal == signal) {
            signal = None;
        }
        if let Some(s) = signal {
            match data_unit(&unit) {
                None => {
                    return Err(DataError::Unit {
                        file: file.into(),
                        channel: name.clone(),
                        unit,
                        message: "unknown unit".into(),
                    });
                }
                Some(du) if du.kind != s.kind() && !(s == Signal::TurnSlip) => {
                    return Err(DataError::Unit {
                        file: file.into(),
                        channel: name.clone(),
                        unit,
                        message: format!("a {:?} channel needs a {:?} unit", s, s.kind()),
                    });
                }
                _ => {}
            }
        }
        let mut values = std::mem::take(&mut cols[i]);
        let si_unit = if signal.is_some() || data_unit(&unit).is_some() {
            to_internal(&mut values, signal, &unit, conv)
        } else {
            unit.clone()
        };
        out.push(Channel {
            name: name.clone(),
            signal,
            unit: si_unit,
            source_unit: unit,
            values,
        });
    }
    Ok(out)
}

/// Parse `.dat` text; `file` names the source in messages.
pub fn parse_dat(text: &str, file: &str, conv: Convention) -> Result<Run, DataError> {
    let mut lines = text.lines().enumerate();
    let syntax = |line: usize, message: String| DataError::Syntax {
        file: file.into(),
        line,
        message,
    };
    let (_, title) = lines.next().ok_or_else(|| syntax(1, "empty file".into()))?;
    let (_, names) = lines.next().ok_or_else(|| syntax(2, "no channel-name line".into()))?;
    let (_, units) = lines.next().ok_or_else(|| syntax(3, "no units line".into()))?;
    let names: Vec<String> = fields(names).iter().map(|s| s.to_string()).filter(|s| !s.is_empty()).collect();
    let mut units: Vec<String> = fields(units).iter().map(|s| s.to_string()).collect();
    // Blank-separated units lines split "deg C" in two: rejoin tokens that are not units alone.
    if !text.lines().nth(2).is_some_and(|l| l.contains('\t')) && units.len() > names.len() {
        let mut joined: Vec<String> = Vec::new();
        for u in units {
            if matches!(u.as_str(), "C" | "F") && joined.last().is_some_and(|l| l == "deg") {
                if let Some(last) = joined.last_mut() {
                    last.push(' ');
                    last.push_str(&u);
                }
            } else {
                joined.push(u);
            }
        }
        units = joined;
    }
    if units.len() != names.len() {
        return Err(syntax(3, format!("{} units for {} channels", units.len(), names.len())));
    }
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    for (i, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        let f = fields(line);
        if f.len() != names.len() {
            return Err(syntax(i + 1, format!("{} fields, expected {}", f.len(), names.len())));
        }
        for (j, cell) in f.iter().enumerate() {
            let v = match *cell {
                "NaN" | "nan" | "NAN" => f64::NAN,
                c => c
                    .parse::<f64>()
                    .map_err(|_| syntax(i + 1, format!("channel {}: '{}' is not a number", names[j], c)))?,
            };
            cols[j].push(v);
        }
    }
    let channels = build_channels(file, &names, &units, cols, conv, Signal::from_name)?;
    Ok(Run {
        meta: Meta {
            title: title.trim().to_string(),
            path: None,
            format: Some(Format::TtcDat),
            convention: conv,
            info: Vec::new(),
        },
        channels,
    })
}

/// Read a TTC MATLAB file (v5/v7): one n x 1 column per channel, a `channel` struct whose
/// `name` and `units` cell arrays give the channel order and units, and strings (`source`,
/// `testid`, `tireid`) kept as metadata. Other n x 1 arrays (e.g. `RUN`) are kept as channels.
pub fn read_mat(path: impl AsRef<Path>, conv: Convention) -> Result<Run, DataError> {
    let path = path.as_ref();
    let file = path.display().to_string();
    let vars = crate::mat::read(path)?;
    let mut run = from_mat_vars(&vars, &file, conv)?;
    run.meta.path = Some(file);
    Ok(run)
}

/// Build a run from the variables of a TTC-layout MAT file.
pub fn from_mat_vars(vars: &[crate::mat::Variable], file: &str, conv: Convention) -> Result<Run, DataError> {
    use crate::mat::Value;
    let fmt = |m: String| DataError::Format {
        file: file.into(),
        message: m,
    };
    let ch = vars
        .iter()
        .find(|v| v.name == "channel")
        .ok_or_else(|| fmt("no 'channel' struct (TTC layout): channel units unknown".into()))?;
    let names = ch
        .value
        .field("name")
        .and_then(|v| v.strings())
        .ok_or_else(|| fmt("'channel.name' is not a cell array of strings".into()))?;
    let units = ch
        .value
        .field("units")
        .and_then(|v| v.strings())
        .ok_or_else(|| fmt("'channel.units' is not a cell array of strings".into()))?;
    if names.len() != units.len() {
        return Err(fmt(format!("{} channel names but {} units", names.len(), units.len())));
    }
    let column = |n: &str| -> Option<&Vec<f64>> {
        vars.iter().find(|v| v.name == n).and_then(|v| match &v.value {
            Value::Numeric { dims, data } if dims.iter().filter(|d| **d != 1).count() <= 1 => Some(data),
            _ => None,
        })
    };
    let mut cols = Vec::new();
    let mut all_names = Vec::new();
    let mut all_units = Vec::new();
    let mut len = None;
    for (n, u) in names.iter().zip(&units) {
        let c = column(n).ok_or_else(|| DataError::MissingChannel {
            file: file.into(),
            channel: n.clone(),
        })?;
        if *len.get_or_insert(c.len()) != c.len() {
            return Err(fmt(format!(
                "channel {n} has {} samples, the first channel {}",
                c.len(),
                len.unwrap_or(0)
            )));
        }
        cols.push(c.clone());
        all_names.push(n.clone());
        all_units.push(u.clone());
    }
    let n = len.unwrap_or(0);
    let mut info = Vec::new();
    for v in vars {
        match &v.value {
            Value::Char(s) => info.push((v.name.clone(), s.clone())),
            Value::Numeric { data, .. } if data.len() == n && n > 1 && !all_names.contains(&v.name) => {
                cols.push(data.clone());
                all_names.push(v.name.clone());
                all_units.push("none".into());
            }
            _ => {}
        }
    }
    let channels = build_channels(file, &all_names, &all_units, cols, conv, Signal::from_name)?;
    let title = info.iter().find(|(k, _)| k == "testid").map(|(_, v)| v.clone()).unwrap_or_default();
    Ok(Run {
        meta: Meta {
            title,
            path: None,
            format: Some(Format::Mat),
            convention: conv,
            info,
        },
        channels,
    })
}

/// Write a run as a TTC-layout MAT-file (v5): one n x 1 double per channel in TTC SI units and
/// convention `conv`, the `channel` struct of names and units, and the metadata strings.
pub fn write_mat(run: &Run, conv: Convention) -> Vec<u8> {
    use crate::mat::{Value, Variable};
    let mut vars = Vec::new();
    let mut names = Vec::new();
    let mut units = Vec::new();
    for c in &run.channels {
        let unit = if let Some(s) = c.signal {
            ttc_si_unit(s).to_string()
        } else {
            c.unit.clone()
        };
        let data = from_internal(&c.values, c.signal, &unit, conv);
        vars.push(Variable {
            name: c.name.clone(),
            value: Value::Numeric {
                dims: vec![data.len(), 1],
                data,
            },
        });
        names.push(Value::Char(c.name.clone()));
        units.push(Value::Char(unit));
    }
    let n = names.len();
    vars.push(Variable {
        name: "channel".into(),
        value: Value::Struct {
            dims: vec![1, 1],
            fields: vec![
                (
                    "name".into(),
                    vec![Value::Cell {
                        dims: vec![1, n],
                        items: names,
                    }],
                ),
                (
                    "units".into(),
                    vec![Value::Cell {
                        dims: vec![1, n],
                        items: units,
                    }],
                ),
            ],
        },
    });
    for (k, v) in &run.meta.info {
        if matches!(k.as_str(), "source" | "testid" | "tireid") {
            vars.push(Variable {
                name: k.clone(),
                value: Value::Char(v.clone()),
            });
        }
    }
    crate::mat::write(&vars)
}

/// TTC "SI" unit Kingpin writes for a signal.
pub fn ttc_si_unit(s: Signal) -> &'static str {
    match s {
        Signal::Time => "sec",
        Signal::Speed => "kph",
        Signal::WheelSpeed => "rpm",
        Signal::SlipAngle | Signal::Inclination => "deg",
        Signal::LoadedRadius | Signal::EffectiveRadius => "cm",
        Signal::Pressure => "kPa",
        Signal::Fx | Signal::Fy | Signal::Fz => "N",
        Signal::Mx | Signal::My | Signal::Mz => "N-m",
        Signal::SlipRatio | Signal::SlipRatioLoaded | Signal::TurnSlip => "none",
        Signal::Temperature => "deg C",
    }
}

/// Write a run as a TTC `.dat` in TTC SI units and the convention `conv`. Known channels are
/// written under their source names in TTC SI units; others as they are.
pub fn write_dat(run: &Run, conv: Convention) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "{}", if run.meta.title.is_empty() { "kingpin" } else { &run.meta.title });
    let names: Vec<&str> = run.channels.iter().map(|c| c.name.as_str()).collect();
    let units: Vec<&str> = run
        .channels
        .iter()
        .map(|c| if let Some(s) = c.signal { ttc_si_unit(s) } else { c.unit.as_str() })
        .collect();
    let _ = writeln!(out, "{}", names.join("\t"));
    let _ = writeln!(out, "{}", units.join("\t"));
    let cols: Vec<Vec<f64>> = run
        .channels
        .iter()
        .zip(&units)
        .map(|(c, u)| from_internal(&c.values, c.signal, u, conv))
        .collect();
    for i in 0..run.len() {
        let row: Vec<String> = cols.iter().map(|c| format!("{:?}", c[i])).collect();
        let _ = writeln!(out, "{}", row.join("\t"));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    const SI: &str = "Run 1\nET\tV\tSA\tIA\tP\tFX\tFY\tFZ\tMX\tMZ\tSL\tTSTC\nsec\tkph\tdeg\tdeg\tkPa\tN\tN\tN\tN-m\tN-m\tnone\tdeg C\n\
                      0.0\t40\t1.0\t2.0\t83\t10\t-1000\t-1100\t5\t-20\t0.01\t50\n0.02\t40\t-1.0\t2.0\t83\t11\t1000\t-1100\t6\t20\t0.02\t51\n";

    #[test]
    fn reads_si_file_into_iso_w() {
        let r = parse_dat(SI, "si.dat", Convention::Sae).unwrap();
        assert_eq!(r.len(), 2);
        assert_eq!(r.meta.title, "Run 1");
        assert_relative_eq!(r.signal(Signal::Speed).unwrap()[0], 40.0 / 3.6);
        assert_relative_eq!(r.signal(Signal::SlipAngle).unwrap()[0], -1f64.to_radians());
        assert_relative_eq!(r.signal(Signal::Inclination).unwrap()[0], 2f64.to_radians());
        assert_eq!(r.signal(Signal::Fz).unwrap()[0], 1100.0);
        assert_eq!(r.signal(Signal::Fy).unwrap()[0], 1000.0);
        assert_eq!(r.signal(Signal::Fx).unwrap()[0], 10.0);
        assert_eq!(r.signal(Signal::Mx).unwrap()[0], 5.0);
        assert_eq!(r.signal(Signal::Mz).unwrap()[0], 20.0);
        assert_eq!(r.signal(Signal::Pressure).unwrap()[0], 83000.0);
        assert_eq!(r.signal(Signal::SlipRatio).unwrap()[1], 0.02);
        assert_eq!(r.channel("TSTC").unwrap().unit, "degC");
        let op = r.operating_point(1);
        assert_eq!(op.fz, 1100.0);
        assert_relative_eq!(op.alpha, 1f64.to_radians());
    }

    #[test]
    fn reads_uscs_file_by_its_units_line() {
        let t = "USCS\nET V SA IA P FX FY FZ MX MZ TSTC RL\ns mph deg deg psi lb lb lb ft-lb ft-lb deg F in\n0 25 1 0 12 10 -200 -250 1 -2 122 10\n";
        let r = parse_dat(t, "us.dat", Convention::Sae).unwrap();
        assert_relative_eq!(r.signal(Signal::Speed).unwrap()[0], 11.176, max_relative = 1e-12);
        assert_relative_eq!(r.signal(Signal::Fz).unwrap()[0], 250.0 * 4.4482216152605, max_relative = 1e-12);
        assert_relative_eq!(
            r.signal(Signal::Pressure).unwrap()[0],
            12.0 * 6894.757293168361,
            max_relative = 1e-12
        );
        assert_relative_eq!(r.signal(Signal::Mz).unwrap()[0], 2.0 * 1.3558179483314004, max_relative = 1e-12);
        assert_relative_eq!(r.signal(Signal::LoadedRadius).unwrap()[0], 0.254, max_relative = 1e-12);
        assert_relative_eq!(r.channel("TSTC").unwrap().values[0], 50.0, max_relative = 1e-12);
    }

    #[test]
    fn errors_name_file_and_line() {
        let bad = SI.replace("0.02\t40\t-1.0", "0.02\t40\tx");
        let e = parse_dat(&bad, "f.dat", Convention::Sae).unwrap_err();
        assert_eq!(e.to_string(), "f.dat:5: channel SA: 'x' is not a number");
        let short = format!("{SI}1\t2\t3\n");
        let e = parse_dat(&short, "f.dat", Convention::Sae).unwrap_err();
        assert_eq!(e.to_string(), "f.dat:6: 3 fields, expected 12");
        let unit = SI.replace("sec\tkph", "sec\tfurlongs");
        let e = parse_dat(&unit, "f.dat", Convention::Sae).unwrap_err();
        assert!(e.to_string().contains("channel V has unit 'furlongs'"), "{e}");
        let kind = SI.replace("sec\tkph\tdeg", "sec\tkph\tN");
        assert!(parse_dat(&kind, "f.dat", Convention::Sae)
            .unwrap_err()
            .to_string()
            .contains("SlipAngle"));
    }

    #[test]
    fn nan_rows_are_reported_and_dropped_on_request() {
        let t = SI.replace("0.02\t40\t-1.0", "0.02\t40\tNaN");
        let mut r = parse_dat(&t, "f.dat", Convention::Sae).unwrap();
        assert_eq!(r.nan_rows(), (1, vec![2]));
        assert_eq!(r.drop_nan_rows(), 1);
        assert_eq!(r.len(), 1);
    }

    #[test]
    fn write_read_round_trip_in_both_conventions() {
        let r = parse_dat(SI, "si.dat", Convention::Sae).unwrap();
        for conv in Convention::ALL {
            let back = parse_dat(&write_dat(&r, conv), "back.dat", conv).unwrap();
            for (a, b) in r.channels.iter().zip(&back.channels) {
                assert_eq!(a.name, b.name);
                for (x, y) in a.values.iter().zip(&b.values) {
                    assert_relative_eq!(x, y, max_relative = 1e-14);
                }
            }
        }
    }
}
