//! What the fit did not use is said: warm-up sweeps left out, with the flag that uses them.

use kingpin::fit::{unused_sweeps, DataRun};
use kingpin_data::segment::{segment, SegmentOptions};
use kingpin_data::synth::{generate, Protocol};
use std::path::PathBuf;

#[test]
fn warm_up_sweeps_left_out_are_named_with_their_count() {
    let mf = kingpin_mf::MagicFormula::from_file(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/tir/simscape__MagicFormula61_Paramerters.tir"),
    )
    .expect("fixture");
    let p = Protocol::cornering(vec![4000.0, 2000.0, 6000.0], vec![220e3], vec![0.0]);
    let run = generate(&mf, &p).expect("run");
    let segments = segment(&run, &SegmentOptions::default());
    let warm = segments
        .segments
        .iter()
        .filter(|s| s.kind == kingpin_data::segment::Kind::Warmup)
        .count();
    assert!(warm > 0, "the protocol has warm-ups");
    let runs = vec![DataRun {
        path: PathBuf::from("virtual.dat"),
        run,
        segments,
    }];
    let notes = unused_sweeps(&runs, &[]);
    assert_eq!(
        notes,
        vec![format!("virtual.dat: {warm} warm-up sweeps not used (--include-warmup uses them)")]
    );
    // with the warm-ups included there is nothing to say
    let mut runs = runs;
    runs[0].segments.include_warmups();
    assert!(unused_sweeps(&runs, &[]).is_empty());
}
