//! TYDEX (`.tdx`), release 1.3: `**HEADER`, `**COMMENTS`, `**CONSTANTS`, `**MEASURCHANNELS`,
//! `**MEASURDATA`, optional `**MODELPARAMETERS` ... `**MODELEND`, `**END`.
//!
//! Channel lines carry name (columns 1-10), description (11-40), unit (41-50), conversion factor,
//! measurement offset and physical offset; Kingpin reads the value as
//! `(raw - measurement offset) * factor + physical offset` and then converts the unit to SI.
//! `NOTAVAIL` cells read as NaN. TYDEX uses ISO axes; W-axis channels (`FXW`, `FYW`, `FZW`, `MXW`,
//! `MYW`, `MZW`) and the axis-free ones (`LONGSLIP`, `SLIPANGL`, `INCLANGL`, `INFLPRES`,
//! `LONGVEL`, `RUNTIME`, `FX`) become signals; C- and H-axis channels (`FY`, `FZ`, `MX`, `MY`,
//! `MZ`, `FYH`, ...) are kept as named channels and, where the file has no W-axis channel of a
//! quantity, converted to W (see [`derive_w_axis`]); the conversion is recorded in the run's
//! information under `AXES`.
//!
//! ## Reference
//! H.-J. Unrau, J. Zamow, *TYDEX-Format, Description and Reference Manual*, Release 1.3 (1997).

use crate::error::{io, DataError};
use crate::run::{from_internal, Channel, Format, Meta, Run, Signal};
use crate::ttc::build_channels;
use kingpin_tire::axes::Convention;
use std::fmt::Write as _;
use std::path::Path;

/// TYDEX name of a signal (W axis where there is a choice).
pub fn tydex_name(s: Signal) -> &'static str {
    match s {
        Signal::Time => "RUNTIME",
        Signal::Speed => "LONGVEL",
        Signal::WheelSpeed => "ROTSPEED",
        Signal::SlipAngle => "SLIPANGL",
        Signal::Inclination => "INCLANGL",
        Signal::LoadedRadius => "RLOADED",
        Signal::EffectiveRadius => "REFF",
        Signal::Pressure => "INFLPRES",
        Signal::Fx => "FXW",
        Signal::Fy => "FYW",
        Signal::Fz => "FZW",
        Signal::Mx => "MXW",
        Signal::My => "MYW",
        Signal::Mz => "MZW",
        Signal::SlipRatio => "LONGSLIP",
        Signal::SlipRatioLoaded => "SR",
        Signal::TurnSlip => "TURNSLIP",
        Signal::Temperature => "TEMP",
    }
}

fn tydex_signal(name: &str) -> Option<Signal> {
    match name.to_ascii_uppercase().as_str() {
        // C/H-axis channels are not W-axis signals.
        "FY" | "FZ" | "MX" | "MY" | "MZ" | "FXH" | "FYH" | "FZH" | "MXH" | "MYH" | "MZH" => None,
        n => Signal::from_name(n),
    }
}

/// Read a `.tdx` file; `conv` is its sign convention (TYDEX: ISO-W).
pub fn read(path: impl AsRef<Path>, conv: Convention) -> Result<Run, DataError> {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).map_err(|e| io(path, e))?;
    let mut run = parse(&text, &path.display().to_string(), conv)?;
    run.meta.path = Some(path.display().to_string());
    Ok(run)
}

/// Parse `.tdx` text.
pub fn parse(text: &str, file: &str, conv: Convention) -> Result<Run, DataError> {
    #[derive(PartialEq)]
    enum Sec {
        None,
        Header,
        Comments,
        Constants,
        Channels,
        Data,
        Other,
    }
    let syntax = |line: usize, message: String| DataError::Syntax {
        file: file.into(),
        line,
        message,
    };
    let mut sec = Sec::None;
    let mut info = Vec::new();
    let mut comments = Vec::new();
    let mut names: Vec<String> = Vec::new();
    let mut units: Vec<String> = Vec::new();
    let mut scale: Vec<(f64, f64, f64)> = Vec::new();
    let mut cols: Vec<Vec<f64>> = Vec::new();
    let mut ended = false;
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim_end();
        let t = line.trim();
        if t.starts_with("**") {
            sec = match t.to_ascii_uppercase().as_str() {
                "**HEADER" => Sec::Header,
                "**COMMENTS" => Sec::Comments,
                "**CONSTANTS" => Sec::Constants,
                "**MEASURCHANNELS" => Sec::Channels,
                "**MEASURDATA" => {
                    cols = vec![Vec::new(); names.len()];
                    Sec::Data
                }
                "**END" => {
                    ended = true;
                    break;
                }
                _ => Sec::Other,
            };
            continue;
        }
        if t.is_empty() || t.starts_with('!') {
            continue;
        }
        match sec {
            Sec::Header | Sec::Constants => {
                let tok: Vec<&str> = t.split_whitespace().collect();
                if let (Some(k), Some(v)) = (tok.first(), tok.last()) {
                    let key = if sec == Sec::Constants {
                        format!("CONST {k}")
                    } else {
                        k.to_string()
                    };
                    let unit = if sec == Sec::Constants && tok.len() >= 3 {
                        format!(" [{}]", tok[tok.len() - 2])
                    } else {
                        String::new()
                    };
                    info.push((key, format!("{v}{unit}")));
                }
            }
            Sec::Comments => comments.push(t.to_string()),
            Sec::Channels => {
                let tok: Vec<&str> = t.split_whitespace().collect();
                // a name, a unit, then up to three numbers (factor, offsets)
                if tok.len() < 2 {
                    return Err(syntax(i + 1, format!("channel line '{t}' has no unit")));
                }
                let nums: Vec<f64> = tok
                    .iter()
                    .rev()
                    .take(3.min(tok.len() - 2))
                    .map_while(|s| s.parse::<f64>().ok())
                    .collect();
                let n_num = nums.len();
                let unit = tok[tok.len() - n_num - 1].to_string();
                // nums are in reverse order: phys offset, meas offset, factor
                let (factor, meas_off, phys_off) = match n_num {
                    3 => (nums[2], nums[1], nums[0]),
                    2 => (nums[1], nums[0], 0.0),
                    1 => (nums[0], 0.0, 0.0),
                    _ => (1.0, 0.0, 0.0),
                };
                names.push(tok[0].to_string());
                units.push(unit);
                scale.push((factor, meas_off, phys_off));
            }
            Sec::Data => {
                let tok: Vec<&str> = t.split_whitespace().collect();
                if tok.len() != names.len() {
                    return Err(syntax(i + 1, format!("{} values, expected {} channels", tok.len(), names.len())));
                }
                for (j, c) in tok.iter().enumerate() {
                    let v = if c.eq_ignore_ascii_case("NOTAVAIL") {
                        f64::NAN
                    } else {
                        c.parse::<f64>()
                            .map_err(|_| syntax(i + 1, format!("channel {}: '{c}' is not a number", names[j])))?
                    };
                    let (f, mo, po) = scale[j];
                    cols[j].push((v - mo) * f + po);
                }
            }
            Sec::None | Sec::Other => {}
        }
    }
    if !ended {
        return Err(syntax(text.lines().count(), "no **END line".into()));
    }
    if names.is_empty() {
        return Err(DataError::Format {
            file: file.into(),
            message: "no **MEASURCHANNELS".into(),
        });
    }
    let mut channels = build_channels(file, &names, &units, cols, conv, tydex_signal)?;
    if let Some(note) = derive_w_axis(&mut channels, conv) {
        info.push(("AXES".into(), note));
    }
    let title = comments.first().cloned().unwrap_or_default();
    if !comments.is_empty() {
        info.push(("COMMENTS".into(), comments.join("\n")));
    }
    Ok(Run {
        meta: Meta {
            title,
            path: None,
            format: Some(Format::Tydex),
            convention: conv,
            info,
        },
        channels,
    })
}

/// Forces and moments in the W axis system (contact point, road plane) from C-axis channels
/// (wheel centre, axes tilted with the wheel: `FX FY FZ MX MY MZ`) or H-axis channels (wheel
/// centre, road-aligned axes: `FXH ... MZH`), for each quantity the file has no W-axis channel
/// of. Values are SI by now; TYDEX axes are ISO, so nothing is done in another convention.
///
/// With inclination `g` (ISO: a positive rotation about x, the wheel top towards -y) the C axes
/// are the H axes turned by `g` about x: `y_C = (0, cos g, sin g)`, `z_C = (0, -sin g, cos g)`,
/// so `v_H = (v_x, cos g v_y - sin g v_z, sin g v_y + cos g v_z)` for forces and moments alike.
/// The wheel centre is `d = R_l z_C` from the contact point (TYDEX: W's origin is where the C z
/// axis meets the road), so the moments move by `M_W = M_H + d x F`:
/// `Mx_W = Mx_H - R_l (sin g Fz + cos g Fy)`, `My_W = My_H + R_l cos g Fx`,
/// `Mz_W = Mz_H + R_l sin g Fx`. Without an inclination channel `g = 0`; without a loaded-radius
/// channel the moments are left where they are (the note says so).
///
/// Reference: TYDEX-Format Release 1.3, section 2 (axis systems C, H, W); ISO 8855 angle signs.
pub fn derive_w_axis(channels: &mut Vec<Channel>, conv: Convention) -> Option<String> {
    let find = |chs: &[Channel], n: &str| chs.iter().position(|c| c.name.eq_ignore_ascii_case(n) && c.signal.is_none());
    let has = |chs: &[Channel], s: Signal| chs.iter().any(|c| c.signal == Some(s));
    let wanted = [Signal::Fx, Signal::Fy, Signal::Fz, Signal::Mx, Signal::My, Signal::Mz];
    if wanted.iter().all(|s| has(channels, *s)) {
        return None;
    }
    // Which system the file gives: H if any H channel is there, else C.
    let h_names = ["FXH", "FYH", "FZH", "MXH", "MYH", "MZH"];
    let c_names = ["FX", "FY", "FZ", "MX", "MY", "MZ"];
    let use_h = h_names.iter().any(|n| find(channels, n).is_some());
    let names = if use_h { h_names } else { c_names };
    let idx: Vec<Option<usize>> = names.iter().map(|n| find(channels, n)).collect();
    if idx.iter().all(Option::is_none) {
        return None;
    }
    let system = if use_h { "H" } else { "C" };
    if conv != Convention::IsoW {
        return Some(format!(
            "{system}-axis channels not converted to W: the file was read as {conv:?}, TYDEX axes are ISO"
        ));
    }
    let n = channels.first().map_or(0, |c| c.values.len());
    let col = |chs: &[Channel], s: Signal| chs.iter().find(|c| c.signal == Some(s)).map(|c| c.values.clone());
    let gamma = col(channels, Signal::Inclination).unwrap_or_else(|| vec![0.0; n]);
    let rl = col(channels, Signal::LoadedRadius);
    let get = |chs: &[Channel], k: usize| idx[k].map(|i| chs[i].values.clone());
    let (fx_c, fy_c, fz_c) = (get(channels, 0), get(channels, 1), get(channels, 2));
    let (mx_c, my_c, mz_c) = (get(channels, 3), get(channels, 4), get(channels, 5));
    // Rotate a (y, z) pair from C to H; H channels need no rotation.
    let rot = |y: &Option<Vec<f64>>, z: &Option<Vec<f64>>| -> (Option<Vec<f64>>, Option<Vec<f64>>) {
        if use_h {
            return (y.clone(), z.clone());
        }
        match (y, z) {
            (Some(y), Some(z)) => {
                let (yy, zz) = (0..n)
                    .map(|i| {
                        let (s, c) = gamma[i].sin_cos();
                        (c * y[i] - s * z[i], s * y[i] + c * z[i])
                    })
                    .unzip();
                (Some(yy), Some(zz))
            }
            // One of the pair alone cannot be rotated (unless upright everywhere).
            (y, z) if gamma.iter().all(|g| *g == 0.0) => (y.clone(), z.clone()),
            _ => (None, None),
        }
    };
    let (fy_h, fz_h) = rot(&fy_c, &fz_c);
    let (my_h, mz_h) = rot(&my_c, &mz_c);
    let fx = fx_c;
    let mut made = Vec::new();
    let mut skipped = Vec::new();
    let push = |chs: &mut Vec<Channel>, s: Signal, v: Option<Vec<f64>>, made: &mut Vec<&'static str>| {
        if let Some(values) = v {
            let unit = if matches!(s, Signal::Fx | Signal::Fy | Signal::Fz) {
                "N"
            } else {
                "N m"
            };
            chs.push(Channel {
                name: tydex_name(s).to_string(),
                signal: Some(s),
                unit: unit.into(),
                source_unit: unit.into(),
                values,
            });
            made.push(tydex_name(s));
        }
    };
    for (s, v) in [(Signal::Fx, fx.clone()), (Signal::Fy, fy_h.clone()), (Signal::Fz, fz_h.clone())] {
        if !has(channels, s) {
            push(channels, s, v, &mut made);
        }
    }
    // Forces in W (from the file or just made) for the moment transfer.
    let (fxw, fyw, fzw) = (col(channels, Signal::Fx), col(channels, Signal::Fy), col(channels, Signal::Fz));
    let moments = [(Signal::Mx, mx_c), (Signal::My, my_h), (Signal::Mz, mz_h)];
    for (s, m) in moments {
        if has(channels, s) || m.is_none() {
            continue;
        }
        let (Some(rl), Some(m)) = (&rl, m) else {
            skipped.push(tydex_name(s));
            continue;
        };
        let v: Option<Vec<f64>> = match s {
            Signal::Mx => match (&fyw, &fzw) {
                (Some(fy), Some(fz)) => Some(
                    (0..n)
                        .map(|i| m[i] - rl[i] * (gamma[i].sin() * fz[i] + gamma[i].cos() * fy[i]))
                        .collect(),
                ),
                _ => None,
            },
            Signal::My => fxw
                .as_ref()
                .map(|fx| (0..n).map(|i| m[i] + rl[i] * gamma[i].cos() * fx[i]).collect()),
            _ => fxw
                .as_ref()
                .map(|fx| (0..n).map(|i| m[i] + rl[i] * gamma[i].sin() * fx[i]).collect()),
        };
        if v.is_none() {
            skipped.push(tydex_name(s));
        }
        push(channels, s, v, &mut made);
    }
    let mut note = if made.is_empty() {
        String::new()
    } else {
        format!("{} from {system}-axis channels (inclination, loaded radius)", made.join(", "))
    };
    if !skipped.is_empty() {
        if !note.is_empty() {
            note.push_str("; ");
        }
        note.push_str(&format!(
            "{} not derived from the {system}-axis moments: needs a loaded-radius channel and the forces",
            skipped.join(", ")
        ));
    }
    (!note.is_empty()).then_some(note)
}

/// SI unit names as TYDEX writes them.
fn tydex_unit(unit: &str) -> &str {
    match unit {
        "N m" => "Nm",
        "-" => "1",
        u => u,
    }
}

/// Write a run as TYDEX in SI units (factor 1, offsets 0) and convention `conv`, with full
/// precision so that reading it back gives the same numbers.
pub fn write(run: &Run, conv: Convention) -> String {
    let mut out = String::new();
    let row = |out: &mut String, a: &str, b: &str, c: &str, d: &str| {
        let _ = writeln!(out, "{a:<10}{b:<30}{c:<10}{d}");
    };
    out.push_str("**HEADER\n");
    row(&mut out, "RELEASE", "Release of TYDEX format", "", "1.3");
    row(
        &mut out,
        "MEASID",
        "Measurement identifier",
        "",
        &run.meta.title.replace(char::is_whitespace, "_"),
    );
    row(&mut out, "SUPPLIER", "Data supplier", "", "kingpin");
    out.push_str("**COMMENTS\n");
    let _ = writeln!(
        out,
        "{}",
        if run.meta.title.is_empty() {
            "written by kingpin"
        } else {
            &run.meta.title
        }
    );
    for (k, v) in &run.meta.info {
        if k != "COMMENTS" {
            let _ = writeln!(out, "{k}: {}", v.replace('\n', " "));
        }
    }
    out.push_str("**CONSTANTS\n");
    out.push_str("**MEASURCHANNELS\n");
    let mut cols = Vec::new();
    for c in &run.channels {
        let (name, unit) = match c.signal {
            Some(s) => (tydex_name(s).to_string(), tydex_unit(&c.unit).to_string()),
            None => (c.name.clone(), c.unit.clone()),
        };
        let unit = if unit.is_empty() { "1".to_string() } else { unit };
        let _ = writeln!(
            out,
            "{:<10}{:<30}{:<10}{:<10}{:<10}{}",
            name,
            c.name,
            unit.replace(' ', ""),
            1,
            0,
            0
        );
        cols.push(from_internal(&c.values, c.signal, &unit, conv));
    }
    out.push_str("**MEASURDATA\n");
    for i in 0..run.len() {
        let cells: Vec<String> = cols
            .iter()
            .map(|c| {
                if c[i].is_nan() {
                    "NOTAVAIL".to_string()
                } else {
                    format!("{:?}", c[i])
                }
            })
            .collect();
        let _ = writeln!(out, "{}", cells.join(" "));
    }
    out.push_str("**END\n");
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Found by the fuzzing (crates/kingpin/tests/fuzz.rs): a channel line of numbers only
    /// indexed before its name, and channels named after **MEASURDATA left the columns short;
    /// both panicked. Both are errors now.
    #[test]
    fn malformed_channel_sections_are_errors_not_panics() {
        let numbers_only = "**MEASURCHANNELS\n1 2 3\nFZ load N\n**MEASURDATA\n1 2\n**END\n";
        let r = parse(numbers_only, "f.tdx", Convention::IsoW).expect("a name, a unit and a factor");
        assert_eq!((r.channels[0].name.as_str(), r.channels[0].source_unit.as_str()), ("1", "2"));
        let late = "**MEASURDATA\n**MEASURCHANNELS\nFZ load N 1 0 0\nRUNTIME time s 1 0 0\n**END\n";
        let e = parse(late, "f.tdx", Convention::IsoW).expect_err("no columns for the channels");
        assert!(e.to_string().contains("2 channels are named but the data has 0 columns"), "{e}");
        let short = "**MEASURCHANNELS\nX\n**END\n";
        let e = parse(short, "f.tdx", Convention::IsoW).expect_err("no unit");
        assert!(e.to_string().contains("has no unit"), "{e}");
    }

    const T: &str = "**HEADER\nRELEASE   Release of TYDEX format                 1.3\nMEASID    id                                      TEST_1\n\
**COMMENTS\nA cornering test\n**CONSTANTS\nNOMPRES   nominal pressure              Pa        200000\n**MEASURCHANNELS\n\
RUNTIME   time                          s         1         0         0\nSLIPANGL  slip angle                    deg       1         0         0\n\
FZW       vertical force                kN        1         0         0\nFYW       lateral force                 N         2         1         0\n\
FY        lateral force C axis          N\n**MEASURDATA\n0.0 1.0 4.0 101 5\n0.02 2.0 4.1 NOTAVAIL 6\n**END\n";

    #[test]
    fn reads_channels_factors_and_axes() {
        let r = parse(T, "t.tdx", Convention::IsoW).unwrap();
        assert_eq!(r.len(), 2);
        assert_eq!(r.meta.title, "A cornering test");
        assert!((r.signal(Signal::SlipAngle).unwrap()[0] - 1f64.to_radians()).abs() < 1e-15);
        assert_eq!(r.signal(Signal::Fz).unwrap()[1], 4100.0);
        assert_eq!(r.signal(Signal::Fy).unwrap()[0], 200.0); // (101 - 1) * 2
        assert!(r.signal(Signal::Fy).unwrap()[1].is_nan());
        let c = r.channel("FY").unwrap();
        assert_eq!(c.signal, None);
        assert!(r.meta.info.iter().any(|(k, v)| k == "CONST NOMPRES" && v.starts_with("200000")));
    }

    #[test]
    fn errors_and_round_trip() {
        let e = parse(&T.replace("0.02 2.0 4.1", "0.02 2.0"), "t.tdx", Convention::IsoW).unwrap_err();
        assert!(e.to_string().starts_with("t.tdx:16:"), "{e}");
        assert!(parse(&T.replace("**END\n", ""), "t.tdx", Convention::IsoW)
            .unwrap_err()
            .to_string()
            .contains("**END"));
        let r = parse(T, "t.tdx", Convention::IsoW).unwrap();
        let back = parse(&write(&r, Convention::IsoW), "b.tdx", Convention::IsoW).unwrap();
        for (a, b) in r.channels.iter().zip(&back.channels) {
            for (x, y) in a.values.iter().zip(&b.values) {
                assert!(x == y || (x.is_nan() && y.is_nan()), "{}: {x} vs {y}", a.name);
            }
        }
    }

    fn tdx(channels: &[(&str, &str)], rows: &[Vec<f64>]) -> String {
        let mut t = String::from("**HEADER\nRELEASE   Release                                 1.3\n**MEASURCHANNELS\n");
        for (n, u) in channels {
            t.push_str(&format!("{n:<10}{:<30}{u:<10}1         0         0\n", "channel"));
        }
        t.push_str("**MEASURDATA\n");
        for r in rows {
            let line: Vec<String> = r.iter().map(|v| format!("{v:e}")).collect();
            t.push_str(&line.join(" "));
            t.push('\n');
        }
        t.push_str("**END\n");
        t
    }

    /// Hand case: upright wheel, 1000 N lateral force at the ground, loaded radius 0.3 m. The hub
    /// (C or H axes) sees the overturning moment R_l Fy = +300 N m about x and -R_l Fx about y; at
    /// the contact point these vanish.
    #[test]
    fn c_axis_upright_moves_moments_to_the_contact_point() {
        let t = tdx(
            &[
                ("INCLANGL", "rad"),
                ("RLOADED", "m"),
                ("FX", "N"),
                ("FY", "N"),
                ("FZ", "N"),
                ("MX", "Nm"),
                ("MY", "Nm"),
                ("MZ", "Nm"),
            ],
            &[vec![0.0, 0.3, 200.0, 1000.0, 4000.0, 300.0, -60.0, -25.0]],
        );
        let r = parse(&t, "c.tdx", Convention::IsoW).unwrap();
        assert_eq!(r.signal(Signal::Fy).unwrap()[0], 1000.0);
        assert_eq!(r.signal(Signal::Fz).unwrap()[0], 4000.0);
        assert!(r.signal(Signal::Mx).unwrap()[0].abs() < 1e-12);
        assert!(r.signal(Signal::My).unwrap()[0].abs() < 1e-12);
        assert_eq!(r.signal(Signal::Mz).unwrap()[0], -25.0);
        let note = &r.meta.info.iter().find(|(k, _)| k == "AXES").unwrap().1;
        assert!(note.contains("C-axis") && note.contains("MXW"), "{note}");
        // The C-axis channels are kept by name.
        assert_eq!(r.channel("MX").unwrap().values[0], 300.0);
    }

    /// Cambered wheel: W-axis forces and moments are taken to the hub in C axes by an
    /// independent route (a rotation matrix applied to vectors and M_C = R^T (M_W - d x F)),
    /// written out, and read back: the reader must recover W to rounding.
    #[test]
    fn c_and_h_axes_round_trip_through_camber() {
        let cross = |a: [f64; 3], b: [f64; 3]| [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
        let cases = [
            (0.07_f64, 0.29, [-350.0, 1200.0, 3900.0], [45.0, -12.0, 31.0]),
            (-0.12, 0.31, [800.0, -2100.0, 5200.0], [-80.0, 20.0, -44.0]),
        ];
        let mut c_rows = Vec::new();
        let mut h_rows = Vec::new();
        for (g, rl, f, m) in cases {
            // R: C components -> W components; columns are x_C, y_C, z_C in W.
            let (s, c): (f64, f64) = g.sin_cos();
            let r = [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]];
            let rt = |v: [f64; 3]| [0, 1, 2].map(|j| (0..3).map(|i| r[i][j] * v[i]).sum::<f64>());
            let d = [r[0][2] * rl, r[1][2] * rl, r[2][2] * rl]; // R_l z_C
            let dxf = cross(d, f);
            let m_hub = [m[0] - dxf[0], m[1] - dxf[1], m[2] - dxf[2]];
            let (fc, mc) = (rt(f), rt(m_hub));
            c_rows.push(vec![g, rl, fc[0], fc[1], fc[2], mc[0], mc[1], mc[2]]);
            h_rows.push(vec![g, rl, f[0], f[1], f[2], m_hub[0], m_hub[1], m_hub[2]]);
        }
        let c = parse(
            &tdx(
                &[
                    ("INCLANGL", "rad"),
                    ("RLOADED", "m"),
                    ("FX", "N"),
                    ("FY", "N"),
                    ("FZ", "N"),
                    ("MX", "Nm"),
                    ("MY", "Nm"),
                    ("MZ", "Nm"),
                ],
                &c_rows,
            ),
            "c.tdx",
            Convention::IsoW,
        )
        .unwrap();
        let h = parse(
            &tdx(
                &[
                    ("INCLANGL", "rad"),
                    ("RLOADED", "m"),
                    ("FXH", "N"),
                    ("FYH", "N"),
                    ("FZH", "N"),
                    ("MXH", "Nm"),
                    ("MYH", "Nm"),
                    ("MZH", "Nm"),
                ],
                &h_rows,
            ),
            "h.tdx",
            Convention::IsoW,
        )
        .unwrap();
        for run in [&c, &h] {
            for (k, (_, _, f, m)) in cases.iter().enumerate() {
                let got = [Signal::Fx, Signal::Fy, Signal::Fz, Signal::Mx, Signal::My, Signal::Mz].map(|s| run.signal(s).unwrap()[k]);
                let want = [f[0], f[1], f[2], m[0], m[1], m[2]];
                for (a, b) in got.iter().zip(want) {
                    assert!(
                        (a - b).abs() < 1e-9 * (1.0 + b.abs()),
                        "{}: {got:?} vs {want:?}",
                        run.meta.info.last().unwrap().1
                    );
                }
            }
        }
        // Without a loaded radius the moments stay at the hub, and the note says why.
        let no_rl: Vec<Vec<f64>> = c_rows.iter().map(|r| [&r[..1], &r[2..]].concat()).collect();
        let r = parse(
            &tdx(
                &[
                    ("INCLANGL", "rad"),
                    ("FX", "N"),
                    ("FY", "N"),
                    ("FZ", "N"),
                    ("MX", "Nm"),
                    ("MY", "Nm"),
                    ("MZ", "Nm"),
                ],
                &no_rl,
            ),
            "n.tdx",
            Convention::IsoW,
        )
        .unwrap();
        assert!(r.signal(Signal::Fy).is_some() && r.signal(Signal::Mx).is_none());
        let note = &r.meta.info.iter().find(|(k, _)| k == "AXES").unwrap().1;
        assert!(note.contains("loaded-radius"), "{note}");
    }
}
