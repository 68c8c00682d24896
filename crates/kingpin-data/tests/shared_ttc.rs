//! The synthetic TTC runs in ../shared/data/ttc-synthetic (feature `shared-data`).
#![cfg(feature = "shared-data")]

use kingpin_data::{ttc, Signal};
use kingpin_tire::axes::Convention;
use std::path::PathBuf;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/ttc-synthetic")
}

#[test]
fn dat_and_mat_of_the_cornering_run_agree() {
    let dat = ttc::read_dat(dir().join("synthetic_cornering.dat"), Convention::Sae).expect("dat");
    let mat = ttc::read_mat(dir().join("synthetic_cornering.mat"), Convention::Sae).expect("mat");
    assert_eq!(dat.len(), 33075);
    assert_eq!(mat.len(), 33075);
    for s in [
        Signal::Time,
        Signal::Fz,
        Signal::Fy,
        Signal::SlipAngle,
        Signal::Pressure,
        Signal::Mz,
    ] {
        let (a, b) = (dat.signal(s).expect("dat signal"), mat.signal(s).expect("mat signal"));
        let worst = a.iter().zip(b).map(|(x, y)| (x - y).abs() / y.abs().max(1e-6)).fold(0.0, f64::max);
        assert!(worst < 1e-5, "{s:?}: {worst}");
    }
    // ISO-W: loads positive.
    assert!(mat.signal(Signal::Fz).expect("fz").iter().all(|v| *v > 0.0));
    assert!(mat.meta.info.iter().any(|(k, _)| k == "tireid"));
    assert!(mat.channel("RUN").is_some());
}

#[test]
fn drive_brake_mat_reads() {
    let r = ttc::read_mat(dir().join("synthetic_drivebrake.mat"), Convention::Sae).expect("mat");
    assert!(r.len() > 80_000, "{}", r.len());
    let sl = r.signal(Signal::SlipRatio).expect("SL");
    assert!(sl.iter().cloned().fold(f64::MIN, f64::max) > 0.15);
}

mod protocol {
    use super::*;
    use kingpin_data::segment::{segment, Kind, SegmentOptions, Swept};

    const LBF: f64 = 4.4482216152605;

    fn check_levels(got: &[f64], want: &[f64], tol: impl Fn(f64) -> f64, what: &str) {
        assert_eq!(got.len(), want.len(), "{what}: {got:?} vs {want:?}");
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() <= tol(*w), "{what}: level {g} vs {w}");
        }
    }

    #[test]
    fn cornering_protocol_is_recovered() {
        let run = ttc::read_mat(dir().join("synthetic_cornering.mat"), Convention::Sae).expect("mat");
        let seg = segment(&run, &SegmentOptions::default());
        let kinds: Vec<Kind> = seg.segments.iter().map(|s| s.kind).collect();
        assert_eq!(seg.segments.len(), 3 + 45 + 1, "{kinds:?}");
        assert!(kinds[..3].iter().all(|k| *k == Kind::Warmup), "{kinds:?}");
        assert!(kinds[3..48].iter().all(|k| *k == Kind::Sweep), "{kinds:?}");
        assert_eq!(kinds[48], Kind::Repeat);
        assert!(seg.segments.iter().all(|s| s.swept == Swept::SlipAngle));
        let loads: Vec<f64> = [50.0, 150.0, 200.0, 250.0, 350.0].iter().map(|l| l * LBF).collect();
        check_levels(&seg.levels.load_n, &loads, |w| 0.02 * w, "load");
        check_levels(&seg.levels.pressure_pa, &[69e3, 83e3, 97e3], |_| 1000.0, "pressure");
        check_levels(
            &seg.levels.inclination_rad,
            &[0.0, 2f64.to_radians(), 4f64.to_radians()],
            |_| 0.1f64.to_radians(),
            "inclination",
        );
        // Protocol order: P outer, IA, then Fz in {250, 150, 50, 200, 350} lbf.
        let order = [250.0, 150.0, 50.0, 200.0, 350.0];
        for (i, s) in seg.segments[3..48].iter().enumerate() {
            let want = order[i % 5] * LBF;
            assert!((s.load_n - want).abs() < 0.02 * want, "segment {i}: {} vs {want}", s.load_n);
            let p = [83e3, 69e3, 97e3][i / 15];
            assert!((s.pressure_pa - p).abs() < 1000.0);
            let ia = [0.0, 2.0, 4.0][(i / 5) % 3] * std::f64::consts::PI / 180.0;
            assert!((s.inclination_rad - ia).abs() < 0.1f64.to_radians());
        }
    }

    #[test]
    fn drive_brake_protocol_is_recovered() {
        let run = ttc::read_mat(dir().join("synthetic_drivebrake.mat"), Convention::Sae).expect("mat");
        let seg = segment(&run, &SegmentOptions::default());
        let kinds: Vec<Kind> = seg.segments.iter().map(|s| s.kind).collect();
        assert_eq!(seg.segments.len(), 2 + 108, "{kinds:?}");
        assert!(kinds[..2].iter().all(|k| *k == Kind::Warmup), "{kinds:?}");
        assert!(kinds[2..].iter().all(|k| *k == Kind::Sweep), "{kinds:?}");
        assert!(seg.segments.iter().all(|s| s.swept == Swept::SlipRatio));
        let loads: Vec<f64> = [50.0, 150.0, 250.0, 350.0].iter().map(|l| l * LBF).collect();
        check_levels(&seg.levels.load_n, &loads, |w| 0.02 * w, "load");
        check_levels(&seg.levels.pressure_pa, &[69e3, 83e3, 97e3], |_| 1000.0, "pressure");
        check_levels(
            &seg.levels.inclination_rad,
            &[0.0, 2f64.to_radians(), 4f64.to_radians()],
            |_| 0.1f64.to_radians(),
            "inclination",
        );
        // The README says SA in {0, -3, -6} deg (SAE), but the file's SA channel holds
        // {0, 3, 6} deg, which is {0, -3, -6} deg in ISO-W: the levels are checked by magnitude.
        let mut sas: Vec<f64> = seg.segments.iter().map(|s| s.fixed_slip.to_degrees()).collect();
        sas.sort_by(|a, b| a.total_cmp(b));
        sas.dedup_by(|a, b| (*a - *b).abs() < 0.5);
        assert_eq!(sas.len(), 3, "{sas:?}");
        assert!(
            (sas[0] + 6.0).abs() < 0.1 && (sas[1] + 3.0).abs() < 0.1 && sas[2].abs() < 0.1,
            "{sas:?}"
        );
    }
}

#[test]
fn cornering_run_survives_tydex_and_back() {
    let run = ttc::read_dat(dir().join("synthetic_cornering.dat"), Convention::Sae).expect("dat");
    let text = kingpin_data::tydex::write(&run, Convention::IsoW);
    let back = kingpin_data::tydex::parse(&text, "mem.tdx", Convention::IsoW).expect("tdx");
    assert_eq!(back.len(), run.len());
    for (a, b) in run.channels.iter().zip(&back.channels) {
        assert_eq!(a.values, b.values, "{}", a.name);
    }
}

/// The real TTC cornering run in ../shared/data/ttc-real: each condition's one continuous cycle
/// (0 -> +9.75 -> -9.75 -> 0 deg, about 12 s) is one sweep, the heaviest load run again later in
/// its block a repeat: 48 cycles, 45 conditions. (The segmentation used to cut the rippling
/// load's cycles into 115 sweeps and repeats of uneven length.)
#[test]
fn real_cornering_run_is_one_sweep_a_condition() {
    use kingpin_data::segment::{segment, Kind, SegmentOptions};
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/ttc-real/cornering.mat");
    let run = ttc::read_mat(path, Convention::Sae).expect("real run");
    let seg = segment(&run, &SegmentOptions::default());
    let count = |k: Kind| seg.segments.iter().filter(|s| s.kind == k).count();
    assert_eq!((count(Kind::Sweep), count(Kind::Repeat), count(Kind::Warmup)), (45, 3, 0));
    // its wheel speed, rolling radius and loaded slip ratio are not recorded as such: said
    let said = kingpin_data::plausible::check(&run).join("\n");
    for ch in [
        "channel N (WheelSpeed)",
        "channel RE (EffectiveRadius)",
        "channel SR (SlipRatioLoaded)",
    ] {
        assert!(said.contains(ch), "{ch}: {said}");
    }
    assert_eq!(seg.levels.load_n.len(), 5, "{:?}", seg.levels.load_n);
    assert_eq!(seg.levels.pressure_pa.len(), 3);
    assert_eq!(seg.levels.inclination_rad.len(), 3);
    let sa = run.signal(Signal::SlipAngle).expect("SA");
    for s in &seg.segments {
        // a whole cycle: at least 90 % of the 12.5-s block, both sides swept to 9 deg
        assert!(s.end - s.start >= 1125, "{}..{}", s.start, s.end);
        let x = &sa[s.start..s.end];
        let (lo, hi) = x.iter().fold((0.0f64, 0.0f64), |(l, h), v| (l.min(*v), h.max(*v)));
        assert!(lo < -9f64.to_radians() && hi > 9f64.to_radians(), "{}..{}", s.start, s.end);
    }
    // the repeats are the heaviest load, each at conditions swept earlier
    for r in seg.segments.iter().filter(|s| s.kind == Kind::Repeat) {
        assert!((r.load_n - 2750.0).abs() < 60.0, "{}", r.load_n);
    }
}
