//! `kingpin`: from tyre test data to a steering design. This binary holds only argument
//! parsing, file I/O at the boundary and rendering; the work is in the library crates.

// The doc comments are clap's help texts: their unit brackets ([deg], [N]) are not links.
#![allow(rustdoc::broken_intra_doc_links)]

use anyhow::{Context, Result};
use clap::{Args, Parser, Subcommand};
use kingpin::data::DataOptions;
use kingpin_mf::check::{check, Severity};
use kingpin_mf::{MagicFormula, MfOptions};
use kingpin_tire::OperatingPoint;
use std::io::Write;
use std::path::{Path, PathBuf};

/// `print!` to standard output through [`print_out`] (a closed pipe ends the program quietly).
macro_rules! say {
    ($($t:tt)*) => {
        $crate::print_out(&format!($($t)*))?
    };
}

/// `println!` through [`print_out`].
macro_rules! sayln {
    ($($t:tt)*) => {{
        let mut line = format!($($t)*);
        line.push('\n');
        $crate::print_out(&line)?
    }};
}

mod data;
mod doe;
mod eps;
mod rig;
mod steer;
mod study;
mod tyre;

#[derive(Parser)]
#[command(name = "kingpin", version, about = "Kingpin: tyre data to steering design", long_about = None, term_width = 100)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Evaluate the Magic Formula on a table of operating points.
    #[command(
        after_help = "Example:\n  kingpin eval tests/fixtures/tir/simscape__MagicFormula61_Paramerters.tir \\\n      --input examples/sweep.csv --output out.csv\n  kingpin eval T.tir -i big.csv -o out.csv --columns Fx,Fy,Mz\n\n\
Input columns (SI, ISO-W unless units are given): Fz,kappa,alpha,gamma,Vx[,phit][,P]; phit absent means 0; P absent or 0 means INFLPRES. \
Output columns: MFeval's 30 names in MFeval's order: Fx, Fy, Fz, Mx, My, Mz, kappa, alpha, gamma, phit, Vx, P, Re, \
rho, 2a, t, mux, muy, omega, Rl, 2b, Mzr, Cx, Cy, Cz, Kya, sigmax, sigmay, iKya, Kxk (iKya is the exact dFy/dalpha). \
Streamed: memory stays bounded whatever the input's size; progress shows on a terminal for inputs over 16 MB."
    )]
    Eval(EvalArgs),
    /// Check, show or convert Magic Formula property files.
    #[command(subcommand)]
    Tir(TirCommand),
    /// Describe test data: samples, channels, convention, condition levels, segment table.
    #[command(after_help = "Example:\n  kingpin inspect run4.dat --json\n\n\
Formats by extension: .dat (TTC ASCII, SAE), .mat (TTC MATLAB v5/v7, SAE), .tdx (TYDEX, ISO), .csv (ISO-W \
unless --convention; units from a units row or --map). See README for the JSON schema.")]
    Inspect(InspectArgs),
    /// Convert test data between formats (.dat, .mat, .tdx, .csv) and sign conventions.
    #[command(
        after_help = "Example:\n  kingpin convert run4.mat -o run4.tdx\n  kingpin convert run4.dat -o run4.csv --to-convention iso-w"
    )]
    Convert(ConvertArgs),
    /// Fit a Magic Formula tyre to test data (staged pure-slip fits; writes a .tir).
    #[command(
        after_help = "Example:\n  kingpin fit cornering.mat drivebrake.mat -o fitted.tir --json fit.json\n  kingpin fit cornering.mat -o fy.tir --stages fy0,mz0 --holdout 5 --nominal-load 1100\n\n\
Stages: fy0 on the slip-angle sweeps, then mz0 (pneumatic trail and residual torque, on the \
fitted Fy0) where the data has Mz, mx (overturning moment, on the fitted Fy0) where it has Mx, \
fx0 on the slip-ratio sweeps at zero slip angle, my (rolling resistance, on the fitted Fx0) \
where the data has My, then the \
combined-slip weightings fx (Gxa) and fy (Gyk, SVyk) on the slip-ratio sweeps at all slip \
angles, and mz (the arm s of Fx in the combined aligning moment, SSZ1..4) where they have Mz; \
each in sub-stages nominal, load, camber, pressure (where the family has them). Warm-up sweeps are left out unless --include-warmup."
    )]
    Fit(FitArgs),
    /// Write a virtual test run (TTC-like protocol) made from a .tir tyre.
    #[command(
        after_help = "Example:\n  kingpin synth tests/fixtures/tir/simscape__FSAE_Defaults.tir -o virtual.dat \\\n      --loads 300,700,1100 --pressures-kpa 70,85"
    )]
    Synth(SynthArgs),
    /// Tyre characteristics of property files: peaks, stiffnesses, sensitivities, trail (and an HTML report).
    #[command(
        after_help = "Example:\n  kingpin analyze tests/fixtures/tir/simscape__FSAE_Defaults.tir --report report/\n  kingpin analyze a.tir --loads 300,700,1100 --pressure-kpa 83 --inclination-deg 2 --json\n\n\
Per load: peak |Fy| and its slip angle, mu_y, cornering stiffness and its coefficient, camber \
stiffness, Mz peak and its slip angle, trail at zero slip, Swamy et al.'s (2020) energy to peak, Fx peak, mu_x; \
the load sensitivity of mu_y. SI and ISO-W; peaks are magnitudes on the positive-slip side."
    )]
    Analyze(tyre::AnalyzeArgs),
    /// Compare tyres on the same axes: differences in percent and a ranking by weighted criteria.
    #[command(
        after_help = "Example:\n  kingpin compare r25b.tir lco.tir --report compare/\n  kingpin compare a.tir b.tir c.tir --weights grip=2,progressive=0 --load 1100 --json\n\n\
Criteria (higher is better; a negative weight prefers the low end): grip (mu_y), stiffness \
(C_alpha), load-sensitivity (slope of mu_y against Fz), camber (|dFy/dgamma|), progressive \
(C_alpha alpha_peak / Fy_peak). Defaults: 1, 1, 1, 0.5, 0.5."
    )]
    Compare(tyre::CompareArgs),
    /// Choose camber, pressure and caster by design of experiments on a tyre model or on measured responses.
    #[command(after_help = "Examples:\n  kingpin doe examples/doe/fsae_camber_pressure.toml --report doe/\n  \
kingpin doe examples/doe/swamy2020_table2.csv --goal max\n\n\
Measured responses (CSV): a header of `name [unit]` cells, one row per run; the response is the last \
column (or --response NAME), every other column a factor; the surface is fitted in the file's units. \
A row with an empty response is left out and counted.\n\n\
Study file (TOML): tyre = \"x.tir\" (relative to the study), load_n, speed_kph, alpha_max_deg, \
fixed camber_deg / pressure_kpa / caster_trail_mm; [[factor]] name = camber (deg) | pressure (kPa) \
| caster (deg) | caster_trail (mm), levels = [..] or range = [lo, hi]; [design] kind = \
full-factorial | latin-hypercube (points, seed) | central-composite (alpha, centre); \
[objective] response = peak_fy | peak_fy_neg | mu_y | alpha_fy_peak | cornering_stiffness | mz_peak | \
alpha_mz_peak | steer_moment_peak | alpha_steer_peak | steer_peak_ratio, goal = max | min | \
target (with target = value). A quadratic response surface is fitted to every response.")]
    Doe(doe::DoeArgs),
    /// Steering geometry of a vehicle: kinematics from hardpoints, Ackermann, load transfer, the toe the tyres ask for.
    #[command(
        after_help = "Example:\n  kingpin steer examples/vehicles/fsae.toml --report steer/\n  kingpin steer examples/vehicles/passenger.toml --json\n  kingpin steer examples/vehicles/fsae.toml --transfer milliken --optimise steering-arm\n  kingpin steer examples/vehicles/passenger.toml --loads --speed-kph 40 --report loads/\n\n\
Static kingpin geometry (castor, kingpin inclination, trails, offsets, scrub radius), bump and \
roll steer, the Ackermann curve over the rack travel with percent Ackermann by definitions A, \
B and C (named in the output), load transfer (Milliken) and the peak lateral acceleration by \
Swamy et al.'s (2020) iteration and by Milliken's with the tyre, and the toe difference the tyres ask for \
over the radius range (loads by --transfer, at the peak or --ay-g) against the linkage, with \
the static toe that meets it best and, with --optimise, the fore/aft shift of the steering \
arm's or the rack's tie-rod points that meets it better. With --loads: the torque chain in \
steady left turns over the radius range (or a steer sweep at one speed, --steer-sweep-deg) (kingpin moments by source, tie rods, rack, pinion, \
steering wheel both ways through the column, shaft stress) and parking to full lock."
    )]
    Steer(steer::SteerArgs),
    /// EPS resistant torque against steering-wheel angle and speed, by source (after Jazar 2013).
    #[command(
        after_help = "Example:\n  kingpin eps examples/vehicles/passenger.toml --speeds-kph 10,50,100 --report eps/\n\n\
Linear tyre (Fy = C_alpha alpha, pneumatic trail falling linearly from t_p0 = 0.03 m, rolling \
resistance 0.011 Fz, forces capped at mu Fz), slip angles from the steady-state bicycle model, \
wheel loads by Milliken's transfer, the kingpin moments in vector form at the linkage's steered \
positions, the rack force by virtual work, the pinion and steering-wheel torque."
    )]
    Eps(eps::EpsArgs),
    /// A steering box replaced by a rack and pinion: the pinion's turns and steering-wheel torque per module.
    #[command(
        after_help = "Example:\n  kingpin gear --wheel-torque-nm 50 --box-turns 3.5 --pitman-arm-mm 140 --pitman-swing-deg 37\n  kingpin gear --wheel-torque-nm 50 --box-turns 3.5 --travel-mm 168.5 --module-mm 3,2.5 --teeth 7 --json\n\n\
The same work at the road wheels over the same travel (Barton & Fieldhouse 2018, section 2.7): \
T = T0 eta_box n_box / (eta_rack n_rack), n_rack = travel / (pi PCD), PCD = module x teeth; and \
the pinion that keeps the box's torque (n_box eta_box / eta_rack turns)."
    )]
    Gear(GearArgs),
    /// A lap of a point-mass car on a track: time, thirds, speed and accelerations (quasi-steady-state).
    #[command(
        after_help = "Example:\n  kingpin lap examples/laptime/gp2_openlapsim.toml examples/laptime/openlapsim_track.txt\n  kingpin lap examples/laptime/fs_car.toml skidpad\n  kingpin lap examples/laptime/fs_car.toml acceleration --json\n\n\
TRACK: skidpad (the Formula Student timed circle, centre-line radius 9.125 m, a flying lap), \
acceleration (75 m from standing), a .toml of segments ([[segment]] straight_m = 100, or \
radius_m = 20 with angle_deg = 90, positive radius a left turn; closed = true), an x, y \
centre line (TUMFTM's raceline CSV, header x_m,y_m,...), or a text/CSV file of distance [m] \
and curvature [1/m] (OpenLapSim's). The car file (TOML) gives mass_kg, \
[friction] mu_x, mu_y (with their fall per kN and a scale for rig-versus-road grip), [aero], \
[powertrain] (power_kw, or torque_curve with gears and tyre_radius_m) and [brakes]: see \
docs/formats.md. At each point the least of what the curvature allows (steady: the friction \
ellipse holding the speed against drag), the speed reached accelerating from before and the \
speed that can still brake for what comes after."
    )]
    Lap(LapArgs),
    /// The g-g-V envelope of a point-mass car: driving and braking against lateral acceleration at each speed.
    #[command(after_help = "Example:\n  kingpin gg examples/laptime/fs_car.toml --speeds-kph 30,60,90 --report gg/")]
    Gg(GgArgs),
    /// The yaw-moment diagram of a vehicle file's car on its tyre: CN against Ay over steer and body slip, with its key numbers.
    #[command(
        after_help = "Example:\n  kingpin ymd examples/vehicles/fsae.toml --speed-kph 60 --report ymd/\n  kingpin ymd a.toml b.toml --report ymd/   (overlaid, the differences to the first)\n\n\
The four-wheel car at constant speed (Milliken & Milliken 1995, ch. 8): for each steer and body \
slip the lateral acceleration the tyres balance (yaw rate Ay / u, wheel loads by Milliken's \
transfer) and the yaw moment left, CN = N / (m g l). Key numbers: the largest Ay at trim \
(CN = 0), the limit balance (CN at the largest Ay: negative understeer), the control and \
stability moments at straight running. For now the front wheels steer parallel, camber does not \
change with roll and the same tyre is on both axles."
    )]
    Ymd(YmdArgs),
    /// Virtual test rig on the physical (brush) tyre: footprint, stiffness, cornering, modal, a protocol run.
    #[command(
        after_help = "Example:\n  kingpin rig examples/truck_315_80R22.5.toml --test cornering --report rig/\n  kingpin rig examples/truck_315_80R22.5.toml --test protocol -o truck.dat\n  kingpin fit truck.dat -o truck.tir\n\n\
Tests (after the truck-tyre cornering FE study on a 315/80R22.5): footprint (contact area and length vs load and pressure), stiffness (vertical \
stiffness vs pressure from a load ramp), cornering (Fy, Mz vs slip 0-12 deg over loads, pressures \
and speeds; cornering stiffness as the 0-2 deg slope), modal (first vertical and fore-aft modes \
vs pressure from a 2.5 m drum with a 15 mm cleat, rigid ring, spectrum of the hub forces), \
protocol (a TTC-like cornering run for the fitter)."
    )]
    Rig(rig::RigArgs),
    /// The whole chain from one study file: fit, compare and choose, steering, loads, EPS, report.
    #[command(after_help = "Example:\n  kingpin study examples/fsae/study.toml --report report/\n\n\
Steps: 1 read, segment and fit the tyres given as data; 2 load the others; 3 characteristics, \
comparison and the choice by the study's weights; 4 DOE on the chosen tyre ([doe]); 5-6 load transfer, \
peak lateral acceleration, Ackermann and the static toe the tyres ask for; 7 kingpin moments, \
tie-rod force, column torque and stress at the tightest radius; 8 EPS resistant torque; 9 report. \
The report goes into --report, or a `report` folder beside the study; the fitted tyres too. \
The study file format is in the kingpin::study module docs and examples/fsae/study.toml.")]
    Study(study::StudyArgs),
}

/// How strictly the commands that evaluate a tyre take its property file.
#[derive(Args, Clone, Copy, Default)]
pub(crate) struct TyreChecks {
    /// Use a property file that lacks core coefficients (FNOMIN, UNLOADED_RADIUS, PCY1, PDY1,
    /// PKY1, PCX1, PDX1, PKX1) with the Magic Formula defaults instead of refusing it.
    #[arg(long)]
    pub(crate) allow_defaults: bool,
    /// Refuse a property file the reader has warnings about (a key given twice, a blank value,
    /// text where a number belongs in a key the steady state does not use).
    #[arg(long)]
    pub(crate) strict: bool,
}

impl TyreChecks {
    /// The library's form.
    pub(crate) fn checks(self) -> kingpin::tyre::Checks {
        kingpin::tyre::Checks {
            allow_defaults: self.allow_defaults,
            strict: self.strict,
        }
    }
}

/// Each warning on stderr.
pub(crate) fn warn_all(warnings: &[String]) {
    for w in warnings {
        eprintln!("warning: {w}");
    }
}

/// The output options every analysis command shares.
#[derive(Args)]
pub(crate) struct OutputArgs {
    /// Print the results as JSON on standard output instead of the summary.
    #[arg(long)]
    pub(crate) json: bool,
    /// Write an HTML report (index.html, each chart as SVG and CSV) into this folder.
    #[arg(long)]
    report: Option<PathBuf>,
    /// With --report: each chart as PNG too.
    #[arg(long, requires = "report")]
    png: bool,
}

impl OutputArgs {
    /// Before any work: the report folder can be made and written into, and holds none of the
    /// `inputs` under a name the report writes.
    pub(crate) fn check(&self, inputs: &[&Path]) -> Result<()> {
        if let Some(dir) = &self.report {
            kingpin::files::check_folder(dir, inputs)?;
        }
        Ok(())
    }

    /// The JSON or the text summary on standard output, then the report if asked for.
    pub(crate) fn emit(
        &self,
        json: impl FnOnce() -> Result<serde_json::Value>,
        text: impl FnOnce() -> Result<String>,
        report: impl FnOnce() -> Result<kingpin_report::Report>,
    ) -> Result<()> {
        if self.json {
            let mut s = serde_json::to_string_pretty(&json()?)?;
            s.push('\n');
            print_out(&s)?;
        } else {
            print_out(&kingpin_report::html::tidy_zeros(&text()?))?;
        }
        if let Some(dir) = &self.report {
            let p = report()?.write_with(dir, self.png)?;
            eprintln!("report written to {}", p.display());
        }
        Ok(())
    }
}

/// Write to standard output; a closed pipe (`kingpin ... | head`) ends the program quietly.
pub(crate) fn print_out(text: &str) -> Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(0),
        Err(e) => Err(anyhow::Error::from(e).context("writing standard output")),
    }
}

#[derive(Args)]
struct InspectArgs {
    /// Test data files.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    #[command(flatten)]
    input: DataOptions,
    /// JSON output.
    #[arg(long)]
    pub(crate) json: bool,
}

#[derive(Args)]
struct ConvertArgs {
    /// Input file.
    input_file: PathBuf,
    /// Output file (.dat, .mat, .tdx or .csv).
    #[arg(long, short)]
    output: PathBuf,
    #[command(flatten)]
    input: DataOptions,
    /// Sign convention of the output (default: the output format's).
    #[arg(long)]
    to_convention: Option<kingpin_tire::axes::Convention>,
    /// Drop rows with NaN in a known channel (they are reported either way).
    #[arg(long)]
    drop_nan: bool,
}

#[derive(Args)]
pub(crate) struct FitArgs {
    /// Test data files.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// Output: the property file (.tir), or with --model poly the per-sweep table (.csv).
    #[arg(long, short)]
    output: PathBuf,
    #[command(flatten)]
    input: DataOptions,
    #[command(flatten)]
    job: kingpin::fit::FitJob,
    /// Write a JSON fit report here.
    #[arg(long)]
    json: Option<PathBuf>,
    /// Write an HTML fit report (data against model per segment, residuals, stage and condition
    /// tables) into this folder.
    #[arg(long)]
    report: Option<PathBuf>,
    /// With --report: each chart as PNG too.
    #[arg(long, requires = "report")]
    png: bool,
}

#[derive(Args)]
struct SynthArgs {
    /// Property file (.tir) of the tyre.
    tir: PathBuf,
    /// Output file (.dat, .mat, .tdx or .csv).
    #[arg(long, short)]
    output: PathBuf,
    #[command(flatten)]
    synth: kingpin::data::SynthOptions,
    /// Sign convention of the output (default: the output format's).
    #[arg(long)]
    to_convention: Option<kingpin_tire::axes::Convention>,
}

#[derive(Args)]
struct EvalArgs {
    /// Property file (.tir).
    tir: PathBuf,
    /// Input CSV: a header naming Fz, kappa, alpha, gamma, Vx and optionally phit and P (or
    /// the TTC names FZ, SR, SA, IA, V), then optionally a units row; or units in the header
    /// (`alpha [deg]`). Without units: Fz in N, kappa in -, alpha and gamma in rad, phit in 1/m,
    /// Vx in m/s, P in Pa (0 or absent: the file's INFLPRES); deg, kN, km/h, kPa, psi and bar
    /// convert. ISO-W signs. `-` for standard input.
    #[arg(long, short)]
    input: String,
    /// Output CSV; `-` (the default) for standard output.
    #[arg(long, short, default_value = "-")]
    output: String,
    /// MFeval useMode (111, 121, 112, 211, ...). Overrides the switches below.
    #[arg(long)]
    use_mode: Option<i64>,
    /// Do not apply the file's input limits and low-speed model.
    #[arg(long)]
    no_limits: bool,
    /// Use alpha* = tan(alpha) and gamma* = sin(gamma) (2012 book).
    #[arg(long)]
    alpha_star: bool,
    /// Include turn slip.
    #[arg(long)]
    turn_slip: bool,
    /// Pure slip: no combined-slip weighting.
    #[arg(long)]
    pure: bool,
    /// Write JSON (an array of objects) instead of CSV; with MF 6.2 and 5.2 each row also
    /// says whether MFeval's secant for the loaded radius converged (rl_converged, rl_roots,
    /// rl_root).
    #[arg(long)]
    json: bool,
    /// Only these output columns, in this order, by MFeval's names (`Fx,Fy,Mz`; all 30 are
    /// listed under "Output columns" below).
    #[arg(long, value_delimiter = ',')]
    columns: Vec<String>,
    #[command(flatten)]
    checks: TyreChecks,
}

#[derive(Subcommand)]
enum TirCommand {
    /// Version, dimensions, nominal values, ranges, peak friction and cornering stiffness.
    #[command(after_help = "Example:\n  kingpin tir show tests/fixtures/tir/simscape__FSAE_Defaults.tir --json")]
    Show {
        /// Property file.
        file: PathBuf,
        /// JSON output.
        #[arg(long)]
        json: bool,
        /// Refuse a file the reader warns about (a blank value, a key given twice, a pressure
        /// the file does not state) or whose key numbers no tyre has.
        #[arg(long)]
        strict: bool,
    },
    /// Sign and bound conditions on the coefficients over the file's ranges; defaulted keys.
    /// Exits with status 1 if the file is unusable.
    #[command(after_help = "Example:\n  kingpin tir check tests/fixtures/tir/simscape__Model_Unstable.tir")]
    Check {
        /// Property file.
        file: PathBuf,
        /// JSON output.
        #[arg(long)]
        json: bool,
        /// Count warnings as errors (the reader's and the checks'): exit 1 on any.
        #[arg(long)]
        strict: bool,
    },
    /// Write the file again as an MF 6.x property file in SI units and standard block order.
    #[command(after_help = "Example:\n  kingpin tir convert in.tir -o out.tir")]
    Convert {
        /// Property file.
        file: PathBuf,
        /// Output file (`-` for standard output).
        #[arg(long, short)]
        output: String,
    },
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Eval(a) => eval(a),
        Command::Tir(t) => tir(t),
        Command::Inspect(a) => data::inspect(a),
        Command::Convert(a) => data::convert(a),
        Command::Synth(a) => data::synth(a),
        Command::Fit(a) => data::fit(a),
        Command::Analyze(a) => tyre::analyze(a),
        Command::Compare(a) => tyre::compare(a),
        Command::Doe(a) => doe::run(a),
        Command::Steer(a) => steer::run(a),
        Command::Eps(a) => eps::run(a),
        Command::Gear(a) => gear(a),
        Command::Lap(a) => lap(a),
        Command::Gg(a) => gg(a),
        Command::Ymd(a) => ymd(a),
        Command::Rig(a) => rig::run(a),
        Command::Study(a) => study::run(a),
    };
    match result {
        Ok(code) => std::process::exit(code),
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::exit(2);
        }
    }
}

fn load(path: &Path) -> Result<MagicFormula> {
    MagicFormula::from_file(path).map_err(anyhow::Error::from)
}

fn write_text(dst: &str, text: &str) -> Result<()> {
    if dst == "-" {
        print_out(text)
    } else {
        Ok(kingpin::files::write_atomic(Path::new(dst), text.as_bytes())?)
    }
}

/// Before any work: the outputs (`-` is standard output) are not inputs and can be written.
fn guard(outputs: &[&str], inputs: &[&Path]) -> Result<()> {
    let outs: Vec<&Path> = outputs.iter().filter(|o| **o != "-").map(Path::new).collect();
    guard_paths(&outs, inputs)
}

/// [`guard`] for output paths.
pub(crate) fn guard_paths(outputs: &[&Path], inputs: &[&Path]) -> Result<()> {
    kingpin::files::refuse_overwrite(outputs, inputs)?;
    for o in outputs {
        kingpin::files::check_writable(o)?;
    }
    Ok(())
}

fn eval(a: EvalArgs) -> Result<i32> {
    let input = (a.input != "-").then(|| Path::new(&a.input));
    guard(&[&a.output], &[&[a.tir.as_path()], input.as_slice()].concat())?;
    let mf = load(&a.tir)?;
    warn_all(&kingpin::tyre::vet(&mf, a.checks.checks())?);
    let mf_opts = match a.use_mode {
        Some(m) => {
            let mut o = MfOptions::from_use_mode(m)?;
            o.combined = !a.pure;
            o
        }
        None => MfOptions {
            limits: !a.no_limits,
            alpha_star: a.alpha_star,
            turn_slip: a.turn_slip,
            combined: !a.pure,
        },
    };
    let o = kingpin::eval::EvalOptions {
        mf: mf_opts,
        columns: a.columns.clone(),
        json: a.json,
        ..Default::default()
    };
    let src = if a.input == "-" { "<stdin>" } else { a.input.as_str() };
    // progress on a terminal for inputs of more than 16 MB (about 250 000 rows)
    let total = input.and_then(|p| std::fs::metadata(p).ok()).map_or(0, |m| m.len());
    let bar = if total > 16 << 20 {
        indicatif::ProgressBar::new(total).with_style(
            indicatif::ProgressStyle::with_template("  eval [{bar:30}] {bytes}/{total_bytes} ({elapsed}, {eta} left)")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        )
    } else {
        indicatif::ProgressBar::hidden()
    };
    let mut on = |bytes: u64| bar.set_position(bytes);
    let t0 = std::time::Instant::now();
    let summary = match input {
        Some(p) => {
            let file = std::fs::File::open(p).with_context(|| format!("cannot read {}", p.display()))?;
            run_eval(&mf, file, src, &a.output, &o, &mut on)?
        }
        None => run_eval(&mf, std::io::stdin(), src, &a.output, &o, &mut on)?,
    };
    bar.finish_and_clear();
    warn_all(&summary.warnings());
    if a.output != "-" {
        eprintln!(
            "{} rows evaluated ({}) in {:.2} s, written to {}{}",
            summary.rows,
            mf.version,
            t0.elapsed().as_secs_f64(),
            a.output,
            if mf.version == kingpin_mf::MfVersion::Mf61 {
                String::new()
            } else {
                format!(
                    "; loaded radius: {} rows where MFeval's secant did not converge, {} with several roots",
                    summary.rl_stalled, summary.rl_several
                )
            }
        );
    }
    Ok(0)
}

/// [`kingpin::eval::stream`] into `output` (`-`: standard output, where a closed pipe ends the
/// run quietly; a file: written atomically).
fn run_eval<R: std::io::Read + Send>(
    mf: &MagicFormula,
    input: R,
    src: &str,
    output: &str,
    o: &kingpin::eval::EvalOptions,
    on: &mut dyn FnMut(u64),
) -> Result<kingpin::eval::EvalSummary> {
    if output == "-" {
        let out = std::io::BufWriter::with_capacity(1 << 20, std::io::stdout());
        match kingpin::eval::stream(mf, input, src, out, o, on) {
            Err(kingpin::Error::Io { source, .. }) if source.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(0),
            r => Ok(r?),
        }
    } else {
        let mut file = kingpin::files::AtomicFile::create(Path::new(output))?;
        let summary = kingpin::eval::stream(mf, input, src, &mut file, o, on)?;
        file.commit()?;
        Ok(summary)
    }
}

fn tir(t: TirCommand) -> Result<i32> {
    match t {
        TirCommand::Show { file, json, strict } => {
            let mf = load(&file)?;
            let implausible = kingpin::tyre::plausibility(&mf)?;
            if strict && !(mf.warnings.is_empty() && implausible.is_empty()) {
                anyhow::bail!(
                    "{}: {} (--strict refuses what the reader warns about)",
                    file.display(),
                    mf.warnings.iter().chain(&implausible).cloned().collect::<Vec<_>>().join("; ")
                );
            }
            warn_all(&mf.warnings.iter().map(|w| format!("{}: {w}", file.display())).collect::<Vec<_>>());
            warn_all(&implausible);
            warn_all(&kingpin::tyre::below_floor_warning(&mf).into_iter().collect::<Vec<_>>());
            let mut info = show(&mf);
            info["implausible"] = serde_json::json!(implausible);
            if json {
                sayln!("{}", serde_json::to_string_pretty(&info)?);
            } else {
                for (k, v) in info.as_object().into_iter().flatten() {
                    sayln!("{k:<28} {}", v.to_string().trim_matches('"'));
                }
            }
            Ok(0)
        }
        TirCommand::Check { file, json, strict } => {
            let mf = load(&file)?;
            let mut r = check(&mf);
            for message in kingpin::tyre::plausibility(&mf)
                .unwrap_or_default()
                .into_iter()
                .chain(kingpin::tyre::below_floor_warning(&mf))
            {
                r.findings.push(kingpin_mf::check::Finding {
                    severity: Severity::Warning,
                    message,
                });
            }
            if strict {
                for f in &mut r.findings {
                    if f.severity == Severity::Warning {
                        f.severity = Severity::Error;
                    }
                }
            }
            r.findings.sort_by_key(|f| std::cmp::Reverse(f.severity));
            if json {
                sayln!(
                    "{}",
                    serde_json::to_string_pretty(
                        &serde_json::json!({"file": file.display().to_string(), "usable": r.usable(), "report": r})
                    )?
                );
            } else {
                say!("{r}");
                let n_err = r.of(Severity::Error).count();
                let n_warn = r.of(Severity::Warning).count();
                sayln!(
                    "{}: {} ({n_err} errors, {n_warn} warnings)",
                    file.display(),
                    if r.usable() { "usable" } else { "UNUSABLE" }
                );
            }
            Ok(if r.usable() { 0 } else { 1 })
        }
        TirCommand::Convert { file, output } => {
            guard(&[&output], &[&file])?;
            let mf = load(&file)?;
            write_text(&output, &mf.to_tir())?;
            if output != "-" {
                eprintln!("written {} ({}, SI units)", output, mf.version);
            }
            Ok(0)
        }
    }
}

#[derive(clap::Args)]
struct GearArgs {
    #[command(flatten)]
    conversion: kingpin::gear::BoxToRack,
    #[command(flatten)]
    out: OutputArgs,
}

fn gear(a: GearArgs) -> Result<i32> {
    a.out.check(&[])?;
    let c = a.conversion.run()?;
    a.out.emit(
        || Ok(c.to_json(&a.conversion)),
        || Ok(c.text(&a.conversion)),
        || Ok(c.report(&a.conversion)),
    )?;
    Ok(0)
}

#[derive(clap::Args)]
struct LapArgs {
    /// The car file (TOML, a point mass).
    car: PathBuf,
    /// The track: skidpad, acceleration, a segments .toml, or a distance/curvature file.
    track: String,
    #[command(flatten)]
    options: kingpin::lap::LapOptions,
    #[command(flatten)]
    out: OutputArgs,
}

fn lap(a: LapArgs) -> Result<i32> {
    let track = Path::new(&a.track);
    let inputs: Vec<&Path> = if track.exists() { vec![&a.car, track] } else { vec![&a.car] };
    a.out.check(&inputs)?;
    let r = kingpin::lap::LapRun::run(&a.car, &a.track, &a.options)?;
    for n in &r.notes {
        eprintln!("note: {n}");
    }
    a.out.emit(|| Ok(r.to_json()), || Ok(r.text()), || Ok(r.report()))?;
    Ok(0)
}

#[derive(clap::Args)]
struct GgArgs {
    /// The car file (TOML, a point mass).
    car: PathBuf,
    #[command(flatten)]
    options: kingpin::lap::GgOptions,
    #[command(flatten)]
    out: OutputArgs,
}

fn gg(a: GgArgs) -> Result<i32> {
    a.out.check(&[&a.car])?;
    let r = kingpin::lap::GgRun::run(&a.car, &a.options)?;
    a.out.emit(|| Ok(r.to_json()), || Ok(r.text()), || Ok(r.report()))?;
    Ok(0)
}

#[derive(clap::Args)]
struct YmdArgs {
    /// The vehicle files (as for `kingpin steer`): two or more are overlaid, the differences to
    /// the first said.
    #[arg(required = true)]
    vehicles: Vec<PathBuf>,
    #[command(flatten)]
    options: kingpin::ymd::YmdOptions,
    #[command(flatten)]
    out: OutputArgs,
}

fn ymd(a: YmdArgs) -> Result<i32> {
    a.out.check(&a.vehicles.iter().map(|p| p.as_path()).collect::<Vec<_>>())?;
    let runs = a
        .vehicles
        .iter()
        .map(|v| kingpin::ymd::YmdRun::run(v, &a.options))
        .collect::<kingpin::Result<Vec<_>>>()?;
    for r in &runs {
        warn_all(&r.warnings);
    }
    if let [r] = runs.as_slice() {
        a.out.emit(|| Ok(r.to_json()), || Ok(r.text()), || Ok(r.report()))?;
    } else {
        a.out.emit(
            || Ok(kingpin::ymd::overlay_json(&runs)),
            || Ok(kingpin::ymd::overlay_text(&runs)),
            || Ok(kingpin::ymd::overlay_report(&runs)),
        )?;
    }
    Ok(0)
}

/// The summary `tir show` prints.
fn show(mf: &MagicFormula) -> serde_json::Value {
    let m = &mf.params;
    let o = MfOptions::default();
    let op = OperatingPoint::new(m.FNOMIN, m.LONGVL);
    let at = |kappa: f64, alpha: f64| mf.evaluate_unchecked(&OperatingPoint { kappa, alpha, ..op }, &o);
    let free = at(0.0, 0.0);
    // Peak |Fy| and |Fx| on fine sweeps at nominal load.
    let (mut fy_peak, mut a_peak) = (0.0f64, 0.0f64);
    for i in 1..=400 {
        let a = m.ALPMAX.min(0.5) * i as f64 / 400.0;
        let f = at(0.0, a).fy.abs();
        if f > fy_peak {
            fy_peak = f;
            a_peak = a;
        }
    }
    let mut fx_peak = 0.0f64;
    for i in 1..=400 {
        let k = m.KPUMAX.min(1.0) * i as f64 / 400.0;
        fx_peak = fx_peak.max(at(k, 0.0).fx.abs());
    }
    let sources = kingpin_tire::TireModel::sources(mf);
    let longitudinal = sources.is_none_or(|s| s.longitudinal.measured());
    let defaults: Vec<&str> = sources
        .map(|s| {
            [
                ("lateral", s.lateral),
                ("aligning", s.aligning),
                ("overturning", s.overturning),
                ("longitudinal", s.longitudinal),
                ("rolling", s.rolling),
                ("combined", s.combined),
            ]
            .into_iter()
            .filter(|(_, x)| !x.measured())
            .map(|(n, _)| n)
            .collect()
        })
        .unwrap_or_default();
    serde_json::json!({
        "file": mf.source.as_ref().map(|p| p.display().to_string()),
        "version": mf.version.to_string(),
        "fittyp": if mf.present.contains(&"FITTYP") { Some(m.FITTYP) } else { None },
        "property_file_format": mf.string("PROPERTY_FILE_FORMAT"),
        "tyre_side": mf.string("TYRESIDE"),
        "unloaded_radius_m": m.UNLOADED_RADIUS,
        "width_m": m.WIDTH,
        "aspect_ratio": m.ASPECT_RATIO,
        "rim_radius_m": m.RIM_RADIUS,
        "nominal_load_N": m.FNOMIN,
        "nominal_pressure_Pa": m.NOMPRES,
        "inflation_pressure_Pa": m.INFLPRES,
        "nominal_speed_m_s": m.LONGVL,
        "load_range_N": [m.FZMIN, m.FZMAX],
        "slip_ratio_range": [m.KPUMIN, m.KPUMAX],
        "slip_angle_range_rad": [m.ALPMIN, m.ALPMAX],
        "inclination_range_rad": [m.CAMMIN, m.CAMMAX],
        "pressure_range_Pa": [m.PRESMIN, m.PRESMAX],
        "condition": format!(
            "Fz {:.0} N, {:.1} kPa (INFLPRES), IA 0 deg, {:.1} km/h, zero slip (mu_x, mu_y, stiffnesses); peaks on sweeps to ALPMAX / KPUMAX",
            m.FNOMIN,
            m.INFLPRES / 1e3,
            m.LONGVL * 3.6
        ),
        "families_from_defaults": defaults,
        "families_below_quality_floor": mf.provenance().map(|p| p.below_floor.iter().map(|(f, r2)| serde_json::json!({"family": f, "r2": r2})).collect::<Vec<_>>()).unwrap_or_default(),
        "mux_at_nominal": free.mux,
        "mux_is_default": !longitudinal,
        "muy_at_nominal": free.muy,
        "peak_Fy_beyond_data": a_peak >= m.ALPMAX.min(0.5) * (1.0 - 1e-9),
        "peak_Fy_at_nominal_N": fy_peak,
        "slip_angle_at_peak_Fy_rad": a_peak,
        "peak_Fx_at_nominal_N": fx_peak,
        "cornering_stiffness_at_nominal_N_per_rad": free.kya,
        "slip_stiffness_at_nominal_N": free.kxk,
        "defaulted_keys": mf.defaulted.len(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The flags' defaults are the library options' `Default` (one source for the CLI and Python).
    #[test]
    fn flag_defaults_are_the_library_defaults() {
        let parse = |args: &[&str]| Cli::try_parse_from(args).expect("parses").command;
        let dbg = |x: &dyn std::fmt::Debug| format!("{x:?}");
        let Command::Eps(a) = parse(&["kingpin", "eps", "v.toml"]) else {
            panic!("eps")
        };
        assert_eq!(dbg(&a.options), dbg(&kingpin::eps::EpsOptions::default()));
        let Command::Steer(a) = parse(&["kingpin", "steer", "v.toml"]) else {
            panic!("steer")
        };
        assert_eq!(dbg(&a.options), dbg(&kingpin::steer::SteerOptions::default()));
        let Command::Fit(a) = parse(&["kingpin", "fit", "d.dat", "-o", "x.tir"]) else {
            panic!("fit")
        };
        assert_eq!(dbg(&a.job), dbg(&kingpin::fit::FitJob::default()));
        let Command::Analyze(a) = parse(&["kingpin", "analyze", "a.tir"]) else {
            panic!("analyze")
        };
        assert_eq!(dbg(&a.sweep), dbg(&kingpin::characteristics::SweepOptions::default()));
        let Command::Synth(a) = parse(&["kingpin", "synth", "a.tir", "-o", "x.dat"]) else {
            panic!("synth")
        };
        assert_eq!(dbg(&a.synth), dbg(&kingpin::data::SynthOptions::default()));
        // and a flag given is the value used
        let Command::Eps(a) = parse(&["kingpin", "eps", "v.toml", "--friction", "0.5"]) else {
            panic!("eps")
        };
        assert_eq!(a.options.friction, 0.5);
    }
}
