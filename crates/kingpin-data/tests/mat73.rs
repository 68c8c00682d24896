//! MAT v7.3 (HDF5) against the ASCII `.dat` it was made from. The fixture was written by a
//! third-party writer (hdf5storage on libhdf5, deflate + shuffle on the channels; script and
//! source in tests/fixtures/mat73/), so the reader is checked against files nobody here wrote.

use kingpin_data::{mat, ttc, Signal};
use kingpin_tire::axes::Convention;
use std::path::PathBuf;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/mat73")
}

#[test]
fn v73_channels_equal_the_dat_bit_for_bit() {
    let dat = ttc::read_dat(dir().join("ttc_cornering_head.dat"), Convention::Sae).expect("dat");
    let m73 = ttc::read_mat(dir().join("ttc_cornering_head_v73.mat"), Convention::Sae).expect("v7.3");
    assert_eq!(dat.len(), 200);
    assert_eq!(m73.len(), 200);
    for c in &dat.channels {
        let other = m73.channel(&c.name).unwrap_or_else(|| panic!("channel {} missing", c.name));
        assert_eq!(other.unit, c.unit, "{}", c.name);
        assert_eq!(other.source_unit, c.source_unit, "{}", c.name);
        assert_eq!(other.signal, c.signal, "{}", c.name);
        // Same decimal text -> same double: equality, not a tolerance.
        assert_eq!(other.values, c.values, "{}", c.name);
    }
    // The TTC layout's extras: RUN (uint8) kept as a channel, the strings as metadata.
    let run = m73.channel("RUN").expect("RUN");
    assert!(run.values.iter().all(|&v| v == 4.0));
    let info = |k: &str| m73.meta.info.iter().find(|(n, _)| n == k).map(|(_, v)| v.clone());
    assert_eq!(info("tireid").as_deref(), Some("FSAE 16x7.5-10 (synthetic)"));
    assert_eq!(
        info("source").as_deref(),
        Some("Kingpin fixture: first 200 rows of synthetic_cornering.dat")
    );
    assert!(info("testid").expect("testid").starts_with("Synthetic Cornering run 4"));
    // ISO-W inside: loads positive, slip angle sign flipped from SAE.
    assert!(m73.signal(Signal::Fz).expect("fz").iter().all(|v| *v > 0.0));
}

#[test]
fn v73_value_tree_has_matlab_shapes() {
    let vars = mat::read(dir().join("ttc_cornering_head_v73.mat")).expect("v7.3");
    let get = |n: &str| &vars.iter().find(|v| v.name == n).unwrap_or_else(|| panic!("{n}")).value;
    match get("FZ") {
        mat::Value::Numeric { dims, data } => {
            assert_eq!(dims, &vec![200, 1]);
            assert_eq!(data.len(), 200);
        }
        v => panic!("FZ: {v:?}"),
    }
    let ch = get("channel");
    let names = ch.field("name").and_then(|v| v.strings()).expect("channel.name");
    assert_eq!(names.len(), 22);
    assert_eq!(names[0], "ET");
    assert_eq!(names[21], "SL");
    match ch.field("units") {
        Some(mat::Value::Cell { dims, items }) => {
            assert_eq!(dims, &vec![1, 22]);
            assert_eq!(items[15], mat::Value::Char("deg C".into()));
        }
        v => panic!("channel.units: {v:?}"),
    }
}

#[test]
fn truncated_v73_is_an_error_naming_the_file() {
    let bytes = std::fs::read(dir().join("ttc_cornering_head_v73.mat")).expect("fixture");
    let cut = &bytes[..bytes.len() / 3];
    let e = mat::parse(cut, "cut.mat").expect_err("truncated");
    let msg = e.to_string();
    assert!(msg.contains("cut.mat") && msg.contains("v7.3"), "{msg}");
}
