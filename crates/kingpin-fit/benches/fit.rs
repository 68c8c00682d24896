//! `cargo bench -p kingpin-fit`: the full staged MF 6.1 fit of a cornering and a drive/brake run,
//! reading and segmenting included, in the order `kingpin fit` runs the stages (Fy0, Mz0, Mx,
//! Fx0, My, combined Fx, Fy, Mz). Issue 4's target: both synthetic TTC runs of ../shared (114k
//! samples) in at most 10 s on 2 cores. Without ../shared the runs are generated from the MF 6.1
//! fixture (same protocol shape, fewer samples) and written to the temporary directory first.

use kingpin_data::segment::{segment, SegmentOptions};
use kingpin_data::{io, Run};
use kingpin_fit::mf::{fit_pure_with, FitOptions, DEFAULT_STARTS};
use kingpin_fit::sweep::fit_sweeps;
use kingpin_mf::{MagicFormula, PureForce};
use kingpin_tire::axes::Convention;
use std::path::PathBuf;

fn main() {
    divan::main();
}

fn runs() -> [(PathBuf, Convention); 2] {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data/ttc-synthetic");
    let (c, b) = (dir.join("synthetic_cornering.mat"), dir.join("synthetic_drivebrake.mat"));
    if c.exists() && b.exists() {
        return [(c, Convention::Sae), (b, Convention::Sae)];
    }
    let mf =
        MagicFormula::from_tir_str(include_str!("../../../tests/fixtures/tir/simscape__MagicFormula61_Paramerters.tir")).expect("fixture");
    let loads = vec![2500.0, 4500.0, 6752.0, 9000.0];
    let mut out = Vec::new();
    for (name, proto) in [
        (
            "kingpin-bench-fit-cornering.dat",
            kingpin_data::synth::Protocol::cornering(loads.clone(), vec![220e3, 260e3], vec![0.0, 0.035, 0.07]),
        ),
        (
            "kingpin-bench-fit-drivebrake.dat",
            kingpin_data::synth::Protocol::drive_brake(loads.clone(), vec![220e3, 260e3], vec![0.0, 0.035], vec![0.0, -0.05, -0.1]),
        ),
    ] {
        let p = std::env::temp_dir().join(name);
        if !p.exists() {
            io::write(&kingpin_data::synth::generate(&mf, &proto).expect("run"), &p, None).expect("write");
        }
        out.push((p, Convention::IsoW));
    }
    [out[0].clone(), out[1].clone()]
}

fn read(p: &PathBuf, c: Convention) -> Run {
    io::read(p, Some(c), None).expect("read")
}

#[divan::bench(sample_count = 3)]
fn full_staged_fit_of_two_runs() -> f64 {
    let [(pc, cc), (pb, cb)] = runs();
    let (corner, brake) = (read(&pc, cc), read(&pb, cb));
    let (sc, sb) = (
        segment(&corner, &SegmentOptions::default()),
        segment(&brake, &SegmentOptions::default()),
    );
    let (wc, wb) = (fit_sweeps(&corner, &sc, None, true), fit_sweeps(&brake, &sb, None, true));
    let mut model = MagicFormula::from_tir_str("[MODEL]\nFITTYP = 61\n[DIMENSION]\nUNLOADED_RADIUS = 0.3\n").expect("template");
    let mut first = true;
    for which in [
        PureForce::Fy0,
        PureForce::Mz0,
        PureForce::Mx,
        PureForce::Fx0,
        PureForce::My,
        PureForce::Fx,
        PureForce::Fy,
        PureForce::Mz,
    ] {
        let (run, seg, sweeps) = match which {
            PureForce::Fy0 | PureForce::Mz0 | PureForce::Mx => (&corner, &sc, &wc),
            _ => (&brake, &sb, &wb),
        };
        let fo = FitOptions {
            set_nominal: first,
            starts: DEFAULT_STARTS,
            ..FitOptions::default()
        };
        if let Some(f) = fit_pure_with(which, run, seg, sweeps, &model, &fo) {
            model = f.model;
            first = false;
        }
    }
    model.params.PKY1
}
