//! Virtual protocols made from the MF 6.1 sample, cut again by the segmentation.

use kingpin_data::segment::{segment, Kind, SegmentOptions, Swept};
use kingpin_data::synth::{generate, Noise, Protocol};
use kingpin_data::Signal;
use kingpin_mf::MagicFormula;
use std::path::PathBuf;

fn tyre() -> MagicFormula {
    MagicFormula::from_file(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/tir/simscape__MagicFormula61_Paramerters.tir"),
    )
    .expect("fixture")
}

#[test]
fn ttc_like_cornering_with_time_gaps() {
    let mf = tyre();
    let p = Protocol::cornering(vec![4000.0, 2000.0, 6000.0], vec![220e3, 260e3], vec![0.0, 0.035]);
    let run = generate(&mf, &p).expect("run");
    assert_eq!(run.meta.convention, kingpin_tire::axes::Convention::IsoW);
    let seg = segment(&run, &SegmentOptions::default());
    let kinds: Vec<Kind> = seg.segments.iter().map(|s| s.kind).collect();
    assert_eq!(kinds.len(), 3 + 12 + 1, "{kinds:?}");
    assert_eq!(&kinds[..3], &[Kind::Warmup; 3]);
    assert!(kinds[3..15].iter().all(|k| *k == Kind::Sweep));
    assert_eq!(kinds[15], Kind::Repeat);
    assert_eq!(seg.levels.load_n.len(), 3);
    for (got, want) in seg.levels.load_n.iter().zip([2000.0, 4000.0, 6000.0]) {
        assert!((got - want).abs() < 0.01 * want, "{got} vs {want}");
    }
    assert_eq!(seg.levels.pressure_pa.len(), 2);
    assert!(seg.segments.iter().all(|s| s.swept == Swept::SlipAngle));
}

#[test]
fn real_like_run_without_gaps_and_off_nominal_levels() {
    let mf = tyre();
    let mut p = Protocol::cornering(vec![3870.0, 1930.0, 6150.0, 4920.0], vec![231e3], vec![0.0, 0.017, 0.07]);
    p.gap_s = 0.0;
    p.transition_s = 2.5;
    p.warmup_grip = vec![0.9, 0.96];
    p.repeat_grip = None;
    p.noise = Noise::ttc_like(7);
    let run = generate(&mf, &p).expect("run");
    let seg = segment(&run, &SegmentOptions::default());
    let kinds: Vec<Kind> = seg.segments.iter().map(|s| s.kind).collect();
    assert_eq!(kinds.len(), 2 + 12, "{kinds:?}");
    assert_eq!(&kinds[..2], &[Kind::Warmup; 2]);
    assert!(kinds[2..].iter().all(|k| *k == Kind::Sweep));
    for (got, want) in seg.levels.load_n.iter().zip([1930.0, 3870.0, 4920.0, 6150.0]) {
        assert!((got - want).abs() < 0.01 * want, "{got} vs {want}");
    }
    for (got, want) in seg.levels.inclination_rad.iter().zip([0.0, 0.017, 0.07]) {
        assert!((got - want).abs() < 0.1f64.to_radians(), "{got} vs {want}");
    }
    // Segments hold no transition samples: load within 2 % of its level throughout (noise aside).
    for s in &seg.segments {
        let fz = &run.signal(Signal::Fz).expect("fz")[s.start..s.end];
        let worst = fz.iter().map(|f| (f - s.load_n).abs()).fold(0.0, f64::max);
        assert!(worst < 0.02 * s.load_n + 80.0, "{worst} at {}", s.load_n);
    }
}

#[test]
fn drive_brake_protocol() {
    let mf = tyre();
    let p = Protocol::drive_brake(vec![4000.0, 6500.0], vec![260e3], vec![0.0], vec![0.0, 0.05]);
    let run = generate(&mf, &p).expect("run");
    let seg = segment(&run, &SegmentOptions::default());
    let kinds: Vec<Kind> = seg.segments.iter().map(|s| s.kind).collect();
    assert_eq!(kinds, [vec![Kind::Warmup; 2], vec![Kind::Sweep; 4]].concat(), "{kinds:?}");
    assert!(seg.segments.iter().all(|s| s.swept == Swept::SlipRatio));
    let mut fixed: Vec<f64> = seg.segments.iter().map(|s| s.fixed_slip).collect();
    fixed.sort_by(|a, b| a.total_cmp(b));
    assert!(fixed[0].abs() < 1e-3 && (fixed[5] - 0.05).abs() < 1e-3, "{fixed:?}");
}

#[test]
fn noise_is_seeded() {
    let mf = tyre();
    let p = Protocol::cornering(vec![4000.0], vec![260e3], vec![0.0]);
    let a = generate(&mf, &p).expect("a");
    let b = generate(&mf, &p).expect("b");
    assert_eq!(a, b);
    let mut q = p.clone();
    q.noise.seed = 43;
    assert_ne!(generate(&mf, &q).expect("c").signal(Signal::Fy), a.signal(Signal::Fy));
}

#[test]
fn filters_on_a_noisy_run() {
    use kingpin_data::filter;
    let mf = tyre();
    let mut p = Protocol::cornering(vec![4000.0], vec![260e3], vec![0.0]);
    p.warmup_grip.clear();
    p.repeat_grip = None;
    let noisy = generate(&mf, &p).expect("noisy");
    p.noise = Noise::none();
    let clean = generate(&mf, &p).expect("clean");
    let rms = |a: &[f64], b: &[f64]| (a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt();
    let fy = |r: &kingpin_data::Run| r.signal(Signal::Fy).expect("fy").to_vec();
    let raw = rms(&fy(&noisy), &fy(&clean));
    let low = filter::lowpass(&noisy, 4, 2.0).expect("time channel");
    let filtered = rms(&fy(&low), &fy(&clean));
    // White force noise goes; the slow load wander (about 12 N of Fz) stays.
    assert!(filtered < 0.8 * raw, "{filtered} vs {raw}");
    let w = filter::samples_per_revolution(&noisy).expect("speed and radius");
    // 40 km/h, radius about 0.38 m: about 0.21 s per revolution, 11 samples at 50 Hz.
    assert!((9..=13).contains(&w), "{w}");
    let avg = filter::revolution_average(&noisy).expect("avg");
    // On the load, which is held, averaging over a revolution removes white noise without bias.
    let fz = |r: &kingpin_data::Run| r.signal(Signal::Fz).expect("fz").to_vec();
    let (fz_raw, fz_avg) = (rms(&fz(&noisy), &fz(&clean)), rms(&fz(&avg), &fz(&clean)));
    assert!(fz_avg < 0.7 * fz_raw, "{fz_avg} vs {fz_raw}");
    let dec = filter::decimate(&noisy, 5);
    assert_eq!(dec.len(), noisy.len().div_ceil(5));
    let m = filter::mirror(&clean);
    let n = clean.len();
    assert_eq!(m.len(), 2 * n);
    let (fy_m, sa_m) = (m.signal(Signal::Fy).expect("fy"), m.signal(Signal::SlipAngle).expect("sa"));
    assert_eq!(fy_m[n + 10], -fy_m[10]);
    assert_eq!(sa_m[n + 10], -sa_m[10]);
    assert_eq!(m.signal(Signal::Fz).expect("fz")[n + 10], m.signal(Signal::Fz).expect("fz")[10]);
    let t = m.signal(Signal::Time).expect("t");
    assert!(t[n] > t[n - 1]);
}

#[test]
fn every_format_round_trips_a_virtual_run() {
    use kingpin_data::io;
    use kingpin_tire::axes::Convention;
    let mf = tyre();
    let mut p = Protocol::cornering(vec![4000.0], vec![260e3], vec![0.0, 0.03]);
    p.warmup_grip.truncate(1);
    let run = generate(&mf, &p).expect("run");
    let dir = std::env::temp_dir().join(format!("kingpin-data-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp");
    for (name, conv) in [
        ("a.tdx", None),
        ("b.csv", None),
        ("c.dat", None),
        ("f.mat", None),
        ("d.csv", Some(Convention::Sae)),
        ("e.tdx", Some(Convention::AdaptedIso)),
    ] {
        let path = dir.join(name);
        io::write(&run, &path, conv).expect("write");
        let back = io::read(&path, conv, None).expect("read");
        assert_eq!(back.len(), run.len(), "{name}");
        for s in [
            Signal::Time,
            Signal::Fz,
            Signal::Fy,
            Signal::Mz,
            Signal::SlipAngle,
            Signal::Inclination,
            Signal::Pressure,
            Signal::Speed,
        ] {
            let (a, b) = (run.signal(s).expect("orig"), back.signal(s).expect("back"));
            let worst = a
                .iter()
                .zip(b)
                .map(|(x, y)| (x - y).abs() / x.abs().max(1e-300))
                .fold(0.0, f64::max);
            // TYDEX and CSV write SI: exact. TTC .dat/.mat convert to kph, deg, kPa: rounding only.
            let tol = if name.ends_with(".dat") || name.ends_with(".mat") {
                1e-14
            } else {
                0.0
            };
            assert!(worst <= tol, "{name} {s:?}: {worst}");
        }
    }
    let e = io::read(dir.join("x.xyz"), None, None).expect_err("unknown extension");
    assert!(e.to_string().contains("unknown extension"));
}

#[test]
fn cold_tread_warm_ups_at_other_conditions_are_flagged() {
    use kingpin_data::Channel;
    let mf = tyre();
    let p = Protocol::cornering(vec![4000.0, 2000.0, 6000.0], vec![220e3], vec![0.0]);
    let mut run = generate(&mf, &p).expect("run");
    let seg0 = segment(&run, &SegmentOptions::default());
    assert_eq!(seg0.segments.iter().filter(|s| s.kind == Kind::Warmup).count(), 3);
    // Warm-ups run at a lighter load than the protocol's first sweep: the same-condition rule no
    // longer sees them, the tread temperature does (cold first, then the protocol's 50 degC).
    let w: Vec<(usize, usize)> = seg0.segments.iter().take(3).map(|s| (s.start, s.end)).collect();
    let n = run.len();
    let fz = run.channels.iter_mut().find(|c| c.signal == Some(Signal::Fz)).expect("Fz");
    for &(a, b) in &w {
        for v in &mut fz.values[a..b] {
            *v *= 0.7;
        }
    }
    let mut t = vec![50.0; n];
    for (k, &(a, b)) in w.iter().enumerate() {
        for v in &mut t[a..b] {
            *v = 30.0 + 5.0 * k as f64; // 30, 35, 40 degC: all more than 8 below 50
        }
    }
    run.channels.push(Channel {
        name: "TSTC".into(),
        signal: Some(Signal::Temperature),
        unit: "degC".into(),
        source_unit: "degC".into(),
        values: t.clone(),
    });
    let on = SegmentOptions {
        cold_margin: 8.0,
        ..SegmentOptions::default()
    };
    let seg = segment(&run, &on);
    let kinds: Vec<Kind> = seg.segments.iter().map(|s| s.kind).collect();
    assert_eq!(&kinds[..3], &[Kind::Warmup; 3], "{kinds:?}");
    assert!(kinds[3..].iter().all(|k| *k != Kind::Warmup), "{kinds:?}");
    // rule off (the default): the third light-load sweep counts as the protocol's first
    let kinds_off: Vec<Kind> = segment(&run, &SegmentOptions::default()).segments.iter().map(|s| s.kind).collect();
    assert!(kinds_off[..3].iter().any(|k| *k != Kind::Warmup), "{kinds_off:?}");
}

/// `include_warmups` turns the warm-up sweeps into ordinary ones and changes nothing else.
#[test]
fn warmups_can_be_included() {
    let run = generate(&tyre(), &Protocol::cornering(vec![3000.0, 6000.0], vec![260e3], vec![0.0])).expect("run");
    let seg = segment(&run, &SegmentOptions::default());
    let warm = seg.segments.iter().filter(|s| s.kind == Kind::Warmup).count();
    assert_eq!(warm, 3, "the protocol's three warm-ups");
    let mut all = seg.clone();
    all.include_warmups();
    assert!(all.segments.iter().all(|s| s.kind != Kind::Warmup));
    assert_eq!(all.segments.len(), seg.segments.len());
    for (a, b) in all.segments.iter().zip(&seg.segments) {
        assert_eq!((a.start, a.end), (b.start, b.end));
    }
}

/// One non-finite sample in a condition channel (Fz, P, ...) used to end the segmentation there
/// (half the sweeps and a whole pressure level lost, without a word): the blocks around it are
/// segmented on their own, and the skipped samples are counted.
#[test]
fn a_non_finite_sample_skips_itself_not_the_rest_of_the_run() {
    let mf = tyre();
    let p = Protocol::cornering(vec![4000.0, 2000.0, 6000.0], vec![220e3, 260e3], vec![0.0, 0.035]);
    let clean = generate(&mf, &p).expect("run");
    let want = segment(&clean, &SegmentOptions::default());
    assert_eq!(want.skipped, 0);
    for signal in [Signal::Fz, Signal::Pressure, Signal::SlipAngle] {
        let mut run = clean.clone();
        let ch = run.channels.iter_mut().find(|c| c.signal == Some(signal)).expect("channel");
        let k = ch.values.len() / 3;
        ch.values[k] = f64::NAN;
        let got = segment(&run, &SegmentOptions::default());
        assert_eq!(got.skipped, 1, "{signal:?}");
        assert_eq!(got.levels.pressure_pa.len(), 2, "{signal:?}: every pressure level stays");
        assert_eq!(got.levels.load_n.len(), 3, "{signal:?}");
        // the sweep holding the sample may be cut in two, no sweep is lost
        let sweeps = |s: &kingpin_data::segment::Segmentation| s.segments.iter().filter(|x| x.kind != Kind::Warmup).count();
        assert!(
            sweeps(&got) >= sweeps(&want) && sweeps(&got) <= sweeps(&want) + 1,
            "{signal:?}: {} against {}",
            sweeps(&got),
            sweeps(&want)
        );
        assert!(
            got.segments.iter().all(|s| !(s.start..s.end).contains(&k)),
            "{signal:?}: no sweep holds the sample"
        );
    }
}

/// The protocol as a real rig runs it (`Protocol::rig_like`): one cycle a condition with no
/// settle and no time gap, the load rippling by 70 N and changing as the slip passes zero, one
/// warm-up, the heaviest load again at the end of each block. Each condition is one sweep
/// spanning its whole cycle, each block's last heaviest load a repeat.
#[test]
fn rig_like_cornering_is_one_sweep_a_condition() {
    let mf = tyre();
    let loads = vec![6000.0, 4800.0, 3600.0, 1200.0];
    let p = Protocol::cornering(loads.clone(), vec![220e3, 250e3], vec![0.0, 0.035]).rig_like();
    let run = generate(&mf, &p).expect("run");
    let seg = segment(&run, &SegmentOptions::default());
    let kinds: Vec<Kind> = seg.segments.iter().map(|s| s.kind).collect();
    let count = |k: Kind| kinds.iter().filter(|x| **x == k).count();
    // 1 warm-up, 2 x 2 blocks of 4 loads, each block's heaviest again
    assert_eq!(
        (count(Kind::Warmup), count(Kind::Sweep), count(Kind::Repeat)),
        (1, 16, 4),
        "{kinds:?}"
    );
    assert_eq!(seg.levels.load_n.len(), 4, "{:?}", seg.levels.load_n);
    let cycle = (4.0 * 9.75 / 3.25 * p.sample_rate_hz) as usize; // 1200 samples
    let sa = run.signal(Signal::SlipAngle).expect("SA");
    for s in &seg.segments {
        // a whole cycle: both sides to 9 deg; at most the ends at zero slip lost (the 70 N ripple
        // is more than the 60 N tolerance at 1.2 kN: there the ends are trimmed most)
        let x = &sa[s.start..s.end];
        let (lo, hi) = x.iter().fold((0.0f64, 0.0f64), |(l, h), v| (l.min(*v), h.max(*v)));
        assert!(lo < -9f64.to_radians() && hi > 9f64.to_radians(), "{}..{}", s.start, s.end);
        let least = if s.load_n > 2000.0 { cycle * 9 / 10 } else { cycle * 3 / 4 };
        assert!(s.end - s.start >= least, "{}..{} of {cycle}", s.start, s.end);
    }
}

/// A drive/brake sweep that drives to half the slip ratio it brakes to: the drive side is part
/// of the sweeps (the old splitter took one amplitude for both sides and left most of it out).
#[test]
fn rig_like_drive_brake_keeps_the_drive_side() {
    let mf = tyre();
    let p = Protocol::drive_brake(vec![5000.0, 3000.0], vec![220e3], vec![0.0], vec![0.0, -0.05]).rig_like();
    let run = generate(&mf, &p).expect("run");
    let seg = segment(&run, &SegmentOptions::default());
    let sl = run.signal(Signal::SlipRatio).expect("SL");
    let sa = run.signal(Signal::SlipAngle).expect("SA");
    let (mut inside, mut warm) = (vec![false; run.len()], vec![false; run.len()]);
    for s in &seg.segments {
        assert_eq!(s.swept, Swept::SlipRatio);
        let mark = if s.kind == Kind::Warmup { &mut warm } else { &mut inside };
        mark[s.start..s.end].iter_mut().for_each(|b| *b = true);
    }
    let share = |pick: &dyn Fn(f64) -> bool| {
        let all: Vec<usize> = (0..run.len()).filter(|&i| pick(sl[i]) && sa[i].abs() < 1e-3 && !warm[i]).collect();
        all.iter().filter(|&&i| inside[i]).count() as f64 / all.len().max(1) as f64
    };
    let (drive, brake) = (share(&|k| k > 0.05), share(&|k| k < -0.05));
    assert!(drive > 0.85 && brake > 0.85, "drive {drive}, brake {brake}");
}
