//! The run: the physical tyre on the virtual rig, to a typed outcome.

use super::spec::*;
use crate::error::{bail, Result};
use kingpin_data::Run;
use kingpin_physics::brush::BrushTire;
use kingpin_physics::rig::{cornering, footprint, modal, vertical_stiffness, Cornering, Drum, Footprint, Modal};
use std::path::{Path, PathBuf};

pub(super) const DEG: f64 = 180.0 / std::f64::consts::PI;

/// What a test gives.
pub enum RigResult {
    /// Contact length, width and area at each load and pressure.
    Footprint(Vec<Footprint>),
    /// Vertical stiffness \[N/m\] at each pressure \[Pa\].
    Stiffness(Vec<(f64, f64)>),
    /// Fy and Mz against slip angle at each load, pressure and speed.
    Cornering(Vec<Cornering>),
    /// The drum-cleat run at `load` \[N\] and the first modes at each pressure.
    Modal {
        /// The drum.
        drum: Drum,
        /// The load.
        load: f64,
        /// The modes.
        modes: Vec<Modal>,
    },
    /// A virtual protocol run for the fitter.
    Protocol {
        /// The run.
        run: Run,
        /// Its protocol.
        protocol: Box<kingpin_data::synth::Protocol>,
        /// Where it was written, once it is.
        output: Option<PathBuf>,
    },
}

/// A rig run on a physical tyre.
pub struct RigRun {
    /// The tyre's file.
    pub file: PathBuf,
    /// The tyre.
    pub tyre: BrushTire,
    /// The test.
    pub test: RigTest,
    /// Its conditions.
    pub conditions: Conditions,
    /// What it gives.
    pub result: RigResult,
}

impl RigRun {
    /// Run `a.test` on the physical tyre in `path`.
    pub fn run(path: &Path, a: &RigOptions) -> Result<RigRun> {
        let Some(test) = a.test else {
            bail!("give the test to run: --test footprint, stiffness, cornering, modal or protocol");
        };
        let text = crate::files::read_text(path)?;
        if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("tir")) || text.contains("[MODEL]") {
            bail!(
                "{} is a Magic Formula property file: the rig runs a physical tyre (a .toml such as examples/truck_315_80R22.5.toml); `kingpin synth` makes test data from a .tir",
                path.display()
            );
        }
        let t = BrushTire::from_toml(&text, &path.display().to_string())?;
        let c = Conditions::new(&t, a)?;
        let result = match test {
            RigTest::Footprint => RigResult::Footprint(footprint(&t, &c.loads(&[11.3, 22.5, 45.0]), &c.pressures)?),
            RigTest::Stiffness => RigResult::Stiffness(vertical_stiffness(&t, &c.pressures)?),
            RigTest::Cornering => RigResult::Cornering(cornering(&t, &c.loads(&[26.7, 40.0, 53.4]), &c.pressures, &c.speeds)?),
            RigTest::Modal => {
                let load = c.loads(&[Drum::STUDY_LOAD / 1e3]).first().copied().unwrap_or(Drum::STUDY_LOAD);
                let drum = Drum::truck_study(load);
                let modes = modal(&t, &c.pressures, &drum)?;
                RigResult::Modal { drum, load, modes }
            }
            RigTest::Protocol => {
                let mut p = kingpin_data::synth::Protocol::cornering(
                    c.loads(&[26.7, 40.0, 53.4]),
                    c.pressures.clone(),
                    vec![0.0, 2f64.to_radians(), 4f64.to_radians()],
                );
                p.speed_mps = c.speeds.get(c.speeds.len() / 2).copied().unwrap_or(50.0 / 3.6);
                let run = kingpin_data::synth::generate(&t, &p)?;
                RigResult::Protocol {
                    run,
                    protocol: Box::new(p),
                    output: None,
                }
            }
        };
        Ok(RigRun {
            file: path.to_path_buf(),
            tyre: t,
            test,
            conditions: c,
            result,
        })
    }

    /// The protocol run, if this is one.
    pub fn protocol_run(&self) -> Option<&Run> {
        match &self.result {
            RigResult::Protocol { run, .. } => Some(run),
            _ => None,
        }
    }

    /// Record where the protocol run was written (for the JSON and the report).
    pub fn protocol_written(&mut self, out: &Path) {
        if let RigResult::Protocol { output, .. } = &mut self.result {
            *output = Some(out.to_path_buf());
        }
    }
}
