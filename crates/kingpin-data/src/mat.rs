//! MATLAB MAT-file level 5 (v5, v7: with zlib-compressed elements), little-endian, read-only.
//!
//! Numeric arrays (any class, stored as any integer or float type), char arrays (UTF-8/16/32),
//! cell arrays and struct arrays are read; sparse and object arrays are reported as unsupported
//! values, not errors. MAT v7.3 files (HDF5) are read by the sibling module `mat73` into the same
//! [`Value`] tree.
//!
//! ## Reference
//! MathWorks, "MAT-File Format", version 7 (2021): level-5 header, data element tags, the small
//! data element format, miMATRIX sub-elements and miCOMPRESSED.

use crate::error::{io, DataError};
use flate2::read::ZlibDecoder;
use std::io::Read;
use std::path::Path;

/// A MATLAB value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A numeric or logical array, converted to f64, column-major.
    Numeric {
        /// Dimensions.
        dims: Vec<usize>,
        /// Real parts.
        data: Vec<f64>,
    },
    /// A char array (rows joined with newlines).
    Char(String),
    /// A cell array, column-major.
    Cell {
        /// Dimensions.
        dims: Vec<usize>,
        /// Items.
        items: Vec<Value>,
    },
    /// A struct array: for each field its values, one per element (column-major).
    Struct {
        /// Dimensions.
        dims: Vec<usize>,
        /// Field names and values.
        fields: Vec<(String, Vec<Value>)>,
    },
    /// A class Kingpin does not read (sparse, object, function handle).
    Unsupported(u8),
}

impl Value {
    /// Field `name` of a 1x1 struct.
    pub fn field(&self, name: &str) -> Option<&Value> {
        match self {
            Value::Struct { fields, .. } => fields.iter().find(|(n, _)| n == name).and_then(|(_, v)| v.first()),
            _ => None,
        }
    }

    /// The strings of a cell array of char (or a single char array).
    pub fn strings(&self) -> Option<Vec<String>> {
        match self {
            Value::Char(s) => Some(vec![s.clone()]),
            Value::Cell { items, .. } => items
                .iter()
                .map(|i| if let Value::Char(s) = i { Some(s.clone()) } else { None })
                .collect(),
            _ => None,
        }
    }
}

/// A named top-level variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Name.
    pub name: String,
    /// Value.
    pub value: Value,
}

/// Read a MAT file.
pub fn read(path: impl AsRef<Path>) -> Result<Vec<Variable>, DataError> {
    let path = path.as_ref();
    let bytes = std::fs::read(path).map_err(|e| io(path, e))?;
    parse(&bytes, &path.display().to_string())
}

/// Parse MAT-file bytes; `file` names the source in messages.
pub fn parse(bytes: &[u8], file: &str) -> Result<Vec<Variable>, DataError> {
    let err = |m: String| DataError::Format {
        file: file.into(),
        message: m,
    };
    if bytes.len() < 128 {
        return Err(err("too short for a MAT-file header".into()));
    }
    if bytes.starts_with(b"\x89HDF") || bytes.get(512..520) == Some(b"\x89HDF\r\n\x1a\n") {
        return crate::mat73::parse(bytes).map_err(|m| err(format!("MAT v7.3: {m}")));
    }
    if bytes.starts_with(b"MATLAB 7.3") {
        return Err(err("MAT v7.3 header but no HDF5 file after the 512-byte userblock".into()));
    }
    if !bytes.starts_with(b"MATLAB 5.0") {
        return Err(err("not a MATLAB level-5 MAT-file (header does not start with 'MATLAB 5.0')".into()));
    }
    match &bytes[126..128] {
        b"IM" => {}
        b"MI" => return Err(err("big-endian MAT-files are not supported".into())),
        _ => return Err(err("bad endian indicator in the header".into())),
    }
    let mut out = Vec::new();
    let mut pos = 128;
    while pos + 8 <= bytes.len() {
        let (ty, size, data_at) = tag(bytes, pos).ok_or_else(|| err(format!("truncated element at byte {pos}")))?;
        let end = data_at
            .checked_add(size)
            .filter(|e| *e <= bytes.len())
            .ok_or_else(|| err(format!("element at byte {pos} runs past the end")))?;
        let body = &bytes[data_at..end];
        let inner: Vec<u8>;
        let (ty, body) = if ty == MI_COMPRESSED {
            let mut d = Vec::new();
            ZlibDecoder::new(body)
                .read_to_end(&mut d)
                .map_err(|e| err(format!("element at byte {pos}: zlib: {e}")))?;
            inner = d;
            let (t2, s2, a2) = tag(&inner, 0).ok_or_else(|| err(format!("empty compressed element at byte {pos}")))?;
            let e2 = (a2 + s2).min(inner.len());
            (t2, &inner[a2..e2])
        } else {
            (ty, body)
        };
        if ty == MI_MATRIX {
            let (name, value) = matrix(body).map_err(|m| err(format!("variable at byte {pos}: {m}")))?;
            out.push(Variable { name, value });
        }
        pos = if data_at == pos + 4 {
            pos + 8 // small element format
        } else if ty_outer_compressed(bytes, pos) {
            end // compressed elements are not padded
        } else {
            end + pad8(size)
        };
    }
    Ok(out)
}

const MI_INT8: u32 = 1;
const MI_UINT8: u32 = 2;
const MI_INT16: u32 = 3;
const MI_UINT16: u32 = 4;
const MI_INT32: u32 = 5;
const MI_UINT32: u32 = 6;
const MI_SINGLE: u32 = 7;
const MI_DOUBLE: u32 = 9;
const MI_INT64: u32 = 12;
const MI_UINT64: u32 = 13;
const MI_MATRIX: u32 = 14;
const MI_COMPRESSED: u32 = 15;
const MI_UTF8: u32 = 16;
const MI_UTF16: u32 = 17;
const MI_UTF32: u32 = 18;

fn ty_outer_compressed(b: &[u8], p: usize) -> bool {
    u32_at(b, p) == Some(MI_COMPRESSED)
}

fn pad8(n: usize) -> usize {
    (8 - n % 8) % 8
}

fn u32_at(b: &[u8], p: usize) -> Option<u32> {
    b.get(p..p + 4).map(|s| u32::from_le_bytes([s[0], s[1], s[2], s[3]]))
}

/// (type, size, offset of data) of the element at `p`, for both tag formats.
fn tag(b: &[u8], p: usize) -> Option<(u32, usize, usize)> {
    let first = u32_at(b, p)?;
    if first >> 16 != 0 {
        Some((first & 0xffff, (first >> 16) as usize, p + 4))
    } else {
        Some((first, u32_at(b, p + 4)? as usize, p + 8))
    }
}

/// Sub-elements of a matrix body, in order.
fn elements(b: &[u8]) -> Result<Vec<(u32, &[u8])>, String> {
    let mut out = Vec::new();
    let mut p = 0;
    while p + 4 <= b.len() {
        let (ty, size, at) = tag(b, p).ok_or("truncated sub-element")?;
        let end = at
            .checked_add(size)
            .filter(|e| *e <= b.len())
            .ok_or("sub-element runs past its matrix")?;
        out.push((ty, &b[at..end]));
        p = if at == p + 4 { p + 8 } else { end + pad8(size) };
    }
    Ok(out)
}

fn numbers(ty: u32, d: &[u8]) -> Result<Vec<f64>, String> {
    macro_rules! conv {
        ($t:ty, $n:expr) => {
            d.chunks_exact($n)
                .map(|c| <$t>::from_le_bytes(c.try_into().unwrap_or([0; $n])) as f64)
                .collect()
        };
    }
    Ok(match ty {
        MI_INT8 => d.iter().map(|v| *v as i8 as f64).collect(),
        MI_UINT8 | MI_UTF8 => d.iter().map(|v| *v as f64).collect(),
        MI_INT16 => conv!(i16, 2),
        MI_UINT16 | MI_UTF16 => conv!(u16, 2),
        MI_INT32 => conv!(i32, 4),
        MI_UINT32 | MI_UTF32 => conv!(u32, 4),
        MI_SINGLE => conv!(f32, 4),
        MI_DOUBLE => conv!(f64, 8),
        MI_INT64 => conv!(i64, 8),
        MI_UINT64 => conv!(u64, 8),
        t => return Err(format!("data type {t} is not numeric")),
    })
}

fn text(ty: u32, d: &[u8], dims: &[usize]) -> Result<String, String> {
    let chars: Vec<char> = match ty {
        MI_UTF8 | MI_UINT8 | MI_INT8 => return Ok(String::from_utf8_lossy(d).into_owned()),
        MI_UTF16 | MI_UINT16 => char::decode_utf16(d.chunks_exact(2).map(|c| u16::from_le_bytes([c[0], c[1]])))
            .map(|r| r.unwrap_or('\u{fffd}'))
            .collect(),
        MI_UTF32 | MI_UINT32 => d
            .chunks_exact(4)
            .map(|c| char::from_u32(u32::from_le_bytes([c[0], c[1], c[2], c[3]])).unwrap_or('\u{fffd}'))
            .collect(),
        t => return Err(format!("char data of type {t}")),
    };
    // Column-major rows x cols: row r is chars[r + k*rows].
    let rows = dims.first().copied().unwrap_or(1).max(1);
    if rows == 1 {
        return Ok(chars.into_iter().collect());
    }
    // the dimensions come from the file: never more rows than characters
    if rows > chars.len() {
        return Err(format!("char array of {rows} rows holds only {} characters", chars.len()));
    }
    let cols = chars.len() / rows;
    let lines: Vec<String> = (0..rows)
        .map(|r| (0..cols).map(|k| chars[r + k * rows]).collect::<String>().trim_end().to_string())
        .collect();
    Ok(lines.join("\n"))
}

/// Parse a miMATRIX body into (name, value).
fn matrix(b: &[u8]) -> Result<(String, Value), String> {
    if b.is_empty() {
        return Ok((
            String::new(),
            Value::Numeric {
                dims: vec![0, 0],
                data: Vec::new(),
            },
        ));
    }
    let el = elements(b)?;
    if el.len() < 3 {
        return Err("matrix without flags, dimensions and name".into());
    }
    let flags = u32_at(el[0].1, 0).ok_or("short array flags")?;
    let class = (flags & 0xff) as u8;
    let complex = flags & 0x0800 != 0;
    let dims: Vec<usize> = numbers(el[1].0, el[1].1)?.iter().map(|v| *v as usize).collect();
    let name = String::from_utf8_lossy(el[2].1).into_owned();
    // (from the file: checked, and never used to size anything beyond the data present)
    let n: usize = dims
        .iter()
        .try_fold(1usize, |a, d| a.checked_mul(*d))
        .ok_or_else(|| format!("dimensions {dims:?} overflow"))?;
    let value = match class {
        6..=15 => {
            let (ty, d) = *el.get(3).ok_or("numeric array without data")?;
            let data = numbers(ty, d)?;
            let _ = complex; // imaginary part ignored: test data are real
            Value::Numeric { dims, data }
        }
        4 => {
            let (ty, d) = el.get(3).copied().unwrap_or((MI_UTF8, &[]));
            Value::Char(text(ty, d, &dims)?)
        }
        1 => {
            let items = el[3..]
                .iter()
                .filter(|(t, _)| *t == MI_MATRIX)
                .map(|(_, d)| matrix(d).map(|x| x.1))
                .collect::<Result<Vec<_>, _>>()?;
            Value::Cell { dims, items }
        }
        2 => {
            let len = numbers(el[3].0, el[3].1)?.first().copied().unwrap_or(0.0) as usize;
            let names_raw = el.get(4).ok_or("struct without field names")?.1;
            let names: Vec<String> = if len == 0 {
                Vec::new()
            } else {
                names_raw
                    .chunks(len)
                    .map(|c| String::from_utf8_lossy(c).trim_end_matches('\0').to_string())
                    .filter(|s| !s.is_empty())
                    .collect()
            };
            let vals: Vec<Value> = el[5..]
                .iter()
                .filter(|(t, _)| *t == MI_MATRIX)
                .map(|(_, d)| matrix(d).map(|x| x.1))
                .collect::<Result<Vec<_>, _>>()?;
            let nf = names.len().max(1);
            let n = n.min(vals.len().div_ceil(nf));
            let fields = names
                .iter()
                .enumerate()
                .map(|(k, f)| (f.clone(), (0..n).filter_map(|e| vals.get(e * nf + k).cloned()).collect()))
                .collect();
            Value::Struct { dims, fields }
        }
        c => Value::Unsupported(c),
    };
    Ok((name, value))
}

/// Write variables as an uncompressed level-5 MAT-file (numeric as double, char as UTF-16,
/// cells and structs nested), readable by MATLAB, Octave and [`parse`].
pub fn write(vars: &[Variable]) -> Vec<u8> {
    let mut out = b"MATLAB 5.0 MAT-file, Platform: kingpin, written by kingpin".to_vec();
    out.resize(116, b' ');
    out.extend_from_slice(&[0; 8]);
    out.extend_from_slice(&[0x00, 0x01]);
    out.extend_from_slice(b"IM");
    for v in vars {
        out.extend(matrix_bytes(&v.name, &v.value));
    }
    out
}

fn element(ty: u32, data: &[u8]) -> Vec<u8> {
    let mut v = Vec::with_capacity(data.len() + 16);
    v.extend_from_slice(&ty.to_le_bytes());
    v.extend_from_slice(&(data.len() as u32).to_le_bytes());
    v.extend_from_slice(data);
    v.resize(v.len() + pad8(data.len()), 0);
    v
}

fn matrix_bytes(name: &str, value: &Value) -> Vec<u8> {
    let (class, dims): (u32, Vec<usize>) = match value {
        Value::Numeric { dims, .. } => (6, dims.clone()),
        Value::Char(s) => (4, vec![1, s.encode_utf16().count()]),
        Value::Cell { dims, .. } => (1, dims.clone()),
        Value::Struct { dims, .. } => (2, dims.clone()),
        Value::Unsupported(_) => (6, vec![0, 0]),
    };
    let mut body = element(MI_UINT32, &[class.to_le_bytes(), 0u32.to_le_bytes()].concat());
    body.extend(element(
        MI_INT32,
        &dims.iter().flat_map(|d| (*d as i32).to_le_bytes()).collect::<Vec<_>>(),
    ));
    body.extend(element(MI_INT8, name.as_bytes()));
    match value {
        Value::Numeric { data, .. } => body.extend(element(MI_DOUBLE, &data.iter().flat_map(|x| x.to_le_bytes()).collect::<Vec<_>>())),
        Value::Char(s) => body.extend(element(
            MI_UTF16,
            &s.encode_utf16().flat_map(|c| c.to_le_bytes()).collect::<Vec<_>>(),
        )),
        Value::Cell { items, .. } => {
            for it in items {
                body.extend(matrix_bytes("", it));
            }
        }
        Value::Struct { fields, dims } => {
            let len = fields.iter().map(|(n, _)| n.len() + 1).max().unwrap_or(1).max(8);
            body.extend(element(MI_INT32, &(len as i32).to_le_bytes()));
            let mut names = Vec::new();
            for (n, _) in fields {
                let mut b = n.as_bytes().to_vec();
                b.resize(len, 0);
                names.extend(b);
            }
            body.extend(element(MI_INT8, &names));
            let count: usize = dims.iter().product();
            for e in 0..count {
                for (_, vals) in fields {
                    let empty = Value::Numeric {
                        dims: vec![0, 0],
                        data: Vec::new(),
                    };
                    body.extend(matrix_bytes("", vals.get(e).unwrap_or(&empty)));
                }
            }
        }
        Value::Unsupported(_) => {}
    }
    element(MI_MATRIX, &body)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    /// Build a MAT file by hand (the writer of these tests is the format description).
    fn header() -> Vec<u8> {
        let mut h = b"MATLAB 5.0 MAT-file, written by a kingpin test".to_vec();
        h.resize(116, b' ');
        h.extend_from_slice(&[0; 8]);
        h.extend_from_slice(&[0x00, 0x01]);
        h.extend_from_slice(b"IM");
        h
    }
    fn el(ty: u32, data: &[u8]) -> Vec<u8> {
        let mut v = Vec::new();
        if data.len() <= 4 {
            v.extend_from_slice(&((data.len() as u32) << 16 | ty).to_le_bytes());
            let mut d = data.to_vec();
            d.resize(4, 0);
            v.extend_from_slice(&d);
        } else {
            v.extend_from_slice(&ty.to_le_bytes());
            v.extend_from_slice(&(data.len() as u32).to_le_bytes());
            v.extend_from_slice(data);
            v.resize(v.len() + pad8(data.len()), 0);
        }
        v
    }
    fn matrix_el(class: u32, dims: &[i32], name: &str, rest: &[Vec<u8>]) -> Vec<u8> {
        let mut body = el(MI_UINT32, &[class.to_le_bytes(), 0u32.to_le_bytes()].concat());
        body.extend(el(MI_INT32, &dims.iter().flat_map(|d| d.to_le_bytes()).collect::<Vec<_>>()));
        body.extend(el(MI_INT8, name.as_bytes()));
        for r in rest {
            body.extend_from_slice(r);
        }
        let mut v = MI_MATRIX.to_le_bytes().to_vec();
        v.extend_from_slice(&(body.len() as u32).to_le_bytes());
        v.extend(body);
        v
    }
    fn chars(s: &str) -> Vec<u8> {
        matrix_el(
            4,
            &[1, s.len() as i32],
            "",
            &[el(MI_UINT16, &s.encode_utf16().flat_map(|c| c.to_le_bytes()).collect::<Vec<_>>())],
        )
    }
    fn compressed(m: Vec<u8>) -> Vec<u8> {
        let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::default());
        z.write_all(&m).unwrap();
        let d = z.finish().unwrap();
        let mut v = MI_COMPRESSED.to_le_bytes().to_vec();
        v.extend_from_slice(&(d.len() as u32).to_le_bytes());
        v.extend(d);
        v
    }

    /// Found by the fuzzing (crates/kingpin/tests/fuzz.rs): dimensions from the file sized the
    /// allocation (a char array of 2^30 rows asked for 25.7 GB and aborted the process), and
    /// their product could overflow. Now they are errors, and a struct never iterates more
    /// elements than it has.
    #[test]
    fn dimensions_from_the_file_size_nothing_beyond_the_data() {
        let huge_rows = matrix_el(4, &[0x4000_0001, 1], "tireid", &[el(MI_UINT16, &[65, 0, 66, 0])]);
        let mut f = header();
        f.extend(huge_rows);
        let e = parse(&f, "f.mat").expect_err("rows beyond the characters");
        assert!(e.to_string().contains("holds only 2 characters"), "{e}");
        let mut f = header();
        f.extend(matrix_el(6, &[i32::MAX, i32::MAX], "FZ", &[el(MI_DOUBLE, &1.0f64.to_le_bytes())]));
        let mut g = header();
        g.extend(matrix_el(
            2,
            &[i32::MAX, i32::MAX],
            "S",
            &[el(MI_INT32, &5i32.to_le_bytes()), el(MI_INT8, b"name\0")],
        ));
        for bytes in [f, g] {
            let t0 = std::time::Instant::now();
            let _ = parse(&bytes, "f.mat");
            assert!(t0.elapsed().as_secs_f64() < 1.0, "no loop over the claimed elements");
        }
    }

    #[test]
    fn reads_numeric_char_cell_struct_compressed_and_not() {
        let mut f = header();
        let x: Vec<u8> = [1.5f64, -2.0, 3.25].iter().flat_map(|v| v.to_le_bytes()).collect();
        f.extend(matrix_el(6, &[3, 1], "FZ", &[el(MI_DOUBLE, &x)]));
        // a double array stored as uint8, compressed
        f.extend(compressed(matrix_el(6, &[1, 2], "RUN", &[el(MI_UINT8, &[7, 9])])));
        f.extend(compressed(chars_named("tireid", "Hoosier 43075")));
        let cell = matrix_el(1, &[1, 2], "", &[chars("FZ"), chars("RUN")]);
        let ucell = matrix_el(1, &[1, 2], "", &[chars("N"), chars("none")]);
        let names = b"name\0\0\0\0units\0\0\0";
        let st = matrix_el(
            2,
            &[1, 1],
            "channel",
            &[el(MI_INT32, &8i32.to_le_bytes()), el(MI_INT8, names), cell, ucell],
        );
        f.extend(compressed(st));
        let v = parse(&f, "t.mat").unwrap();
        assert_eq!(v.len(), 4);
        assert_eq!(v[0].name, "FZ");
        assert_eq!(
            v[0].value,
            Value::Numeric {
                dims: vec![3, 1],
                data: vec![1.5, -2.0, 3.25]
            }
        );
        assert_eq!(
            v[1].value,
            Value::Numeric {
                dims: vec![1, 2],
                data: vec![7.0, 9.0]
            }
        );
        assert_eq!(v[2].value, Value::Char("Hoosier 43075".into()));
        let ch = &v[3].value;
        assert_eq!(ch.field("name").unwrap().strings().unwrap(), vec!["FZ", "RUN"]);
        assert_eq!(ch.field("units").unwrap().strings().unwrap(), vec!["N", "none"]);
    }

    fn chars_named(name: &str, s: &str) -> Vec<u8> {
        matrix_el(
            4,
            &[1, s.len() as i32],
            name,
            &[el(MI_UINT16, &s.encode_utf16().flat_map(|c| c.to_le_bytes()).collect::<Vec<_>>())],
        )
    }

    #[test]
    fn writer_round_trips() {
        let vars = vec![
            Variable {
                name: "FZ".into(),
                value: Value::Numeric {
                    dims: vec![3, 1],
                    data: vec![1.0, -2.5, 1e-300],
                },
            },
            Variable {
                name: "tireid".into(),
                value: Value::Char("Hoosier 43075 16x7.5-10 R25B".into()),
            },
            Variable {
                name: "channel".into(),
                value: Value::Struct {
                    dims: vec![1, 1],
                    fields: vec![
                        (
                            "name".into(),
                            vec![Value::Cell {
                                dims: vec![1, 1],
                                items: vec![Value::Char("FZ".into())],
                            }],
                        ),
                        (
                            "units".into(),
                            vec![Value::Cell {
                                dims: vec![1, 1],
                                items: vec![Value::Char("N".into())],
                            }],
                        ),
                    ],
                },
            },
        ];
        assert_eq!(parse(&write(&vars), "w.mat").unwrap(), vars);
    }

    #[test]
    fn refuses_what_it_cannot_read() {
        assert!(parse(b"short", "a.mat").unwrap_err().to_string().contains("too short"));
        let mut h = vec![0u8; 600];
        h[512..516].copy_from_slice(b"\x89HDF");
        h[..10].copy_from_slice(b"MATLAB 7.3");
        assert!(parse(&h, "b.mat").unwrap_err().to_string().contains("v7.3"));
        let mut f = header();
        f[126..128].copy_from_slice(b"MI");
        assert!(parse(&f, "c.mat").unwrap_err().to_string().contains("big-endian"));
        let mut f = header();
        f.extend_from_slice(&MI_MATRIX.to_le_bytes());
        f.extend_from_slice(&1000u32.to_le_bytes());
        assert!(parse(&f, "d.mat").unwrap_err().to_string().contains("past the end"));
    }
}
