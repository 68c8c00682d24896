//! Nothing lost, nothing silent: one row per case, each run in
//! a fresh folder, with the expected outcome and every input's bytes checked unchanged after the
//! run. Rows are (name, files to make, arguments, expected exit code, text the output must
//! contain: stderr, or stdout for what a report command such as `tir check` finds).

mod common;
use common::{kingpin, root};
use std::path::{Path, PathBuf};

/// A file of the case: its name in the case's folder and its bytes.
enum Src {
    /// A repository file, copied.
    Copy(&'static str),
    /// A repository file with every line starting with one of these keys removed.
    Without(&'static str, &'static [&'static str]),
    /// A repository file with a line added after the line that starts with `after`.
    Plus(&'static str, &'static str, &'static str),
    /// A repository file with texts replaced.
    Replace(&'static str, &'static [(&'static str, &'static str)]),
    /// Literal text.
    Text(&'static str),
    /// The first bytes of a repository file (a file cut short).
    Head(&'static str, usize),
    /// A symbolic link to another file of the case (Unix; elsewhere a copy of it).
    Link(&'static str),
}

struct Case {
    name: &'static str,
    files: &'static [(&'static str, Src)],
    args: &'static [&'static str],
    code: i32,
    stderr: &'static str,
}

const TIR61: &str = "tests/fixtures/tir/simscape__MagicFormula61_Paramerters.tir";
const UNSTABLE: &str = "tests/fixtures/tir/simscape__Model_Unstable.tir";
const RUN: &str = "tests/fixtures/ttc/synthetic_cornering_subset.dat";
const TRUCK: &str = "examples/truck_315_80R22.5.toml";
const SWEEP: &str = "examples/sweep.csv";

const VEHICLE: &str = r#"
name = "guard test"
hardpoint_axes = "lotus"
hardpoint_unit = "mm"
[mass]
total_kg = 1400.0
front_fraction = 0.58
cg_height_m = 0.55
unsprung_front_kg = 80.0
unsprung_rear_kg = 80.0
unsprung_height_m = 0.3
[dimensions]
wheelbase_m = 2.6
track_front_m = 1.5
track_rear_m = 1.5
[roll]
stiffness_front_nm_per_deg = 1000.0
stiffness_rear_nm_per_deg = 800.0
centre_front_m = 0.05
centre_rear_m = 0.1
[tyre]
file = "t.tir"
"#;

/// The passenger car with its tyre file `t.tir` beside it.
const DOE: &str = "examples/doe/fsae_camber_pressure.toml";
const DOE_TYRE: &str = "../../tests/fixtures/ttc/truth_fsae_10in.tir";
const TYRE_PATH: &str = "../../tests/fixtures/tir/chrono__mf_185_80R14.tir";
const PASSENGER_FILE: &str = "examples/vehicles/passenger.toml";
const PASSENGER: Src = Src::Replace(PASSENGER_FILE, &[(TYRE_PATH, "t.tir")]);
/// The passenger car in a subfolder, its tyre `t.tir` one level up.
const PASSENGER_UP: Src = Src::Replace(PASSENGER_FILE, &[(TYRE_PATH, "../t.tir")]);
const CHRONO: &str = "tests/fixtures/tir/chrono__mf_185_80R14.tir";
const FSAE: &str = "tests/fixtures/ttc/truth_fsae_10in.tir";

const CASES: &[Case] = &[
    // ---- never lose data: an output that is an input, refused before any work
    Case { name: "eval -o the input table", files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Copy(SWEEP))], args: &["eval", "t.tir", "-i", "in.csv", "-o", "in.csv"], code: 2, stderr: "refusing to write in.csv: it is the input in.csv" },
    Case { name: "eval -o the tir", files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Copy(SWEEP))], args: &["eval", "t.tir", "-i", "in.csv", "-o", "t.tir"], code: 2, stderr: "refusing to write t.tir" },
    Case { name: "eval -o ./the tir (another spelling)", files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Copy(SWEEP))], args: &["eval", "t.tir", "-i", "in.csv", "-o", "./t.tir"], code: 2, stderr: "it is the input t.tir" },
    Case { name: "eval -o sub/../the tir", files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Copy(SWEEP)), ("sub/keep", Src::Text(""))], args: &["eval", "t.tir", "-i", "in.csv", "-o", "sub/../t.tir"], code: 2, stderr: "refusing to write" },
    Case { name: "tir convert -o the input", files: &[("t.tir", Src::Copy(TIR61))], args: &["tir", "convert", "t.tir", "-o", "t.tir"], code: 2, stderr: "refusing to write t.tir" },
    Case { name: "convert -o the input", files: &[("r.dat", Src::Copy(RUN))], args: &["convert", "r.dat", "-o", "r.dat"], code: 2, stderr: "refusing to write r.dat" },
    Case { name: "synth -o the tir", files: &[("t.tir", Src::Copy(TIR61))], args: &["synth", "t.tir", "-o", "t.tir"], code: 2, stderr: "refusing to write t.tir" },
    Case { name: "fit X.dat -o X.dat", files: &[("r.dat", Src::Copy(RUN))], args: &["fit", "r.dat", "-o", "r.dat"], code: 2, stderr: "refusing to write r.dat" },
    Case { name: "fit --json onto the data", files: &[("r.dat", Src::Copy(RUN))], args: &["fit", "r.dat", "-o", "out.tir", "--json", "r.dat"], code: 2, stderr: "refusing to write r.dat" },
    Case { name: "fit --template T -o T", files: &[("r.dat", Src::Copy(RUN)), ("t.tir", Src::Copy(TIR61))], args: &["fit", "r.dat", "--template", "t.tir", "-o", "t.tir"], code: 2, stderr: "refusing to write t.tir" },
    Case { name: "fit -o and --json the same file", files: &[("r.dat", Src::Copy(RUN))], args: &["fit", "r.dat", "-o", "out.tir", "--json", "./out.tir"], code: 2, stderr: "two outputs are the same file" },
    Case { name: "rig protocol -o the tyre", files: &[("t.toml", Src::Copy(TRUCK))], args: &["rig", "t.toml", "--test", "protocol", "-o", "t.toml"], code: 2, stderr: "refusing to write t.toml" },
    // ---- unwritable outputs fail before the work
    Case { name: "fit into a folder that does not exist", files: &[("r.dat", Src::Copy(RUN))], args: &["fit", "r.dat", "-o", "missing/out.tir"], code: 2, stderr: "cannot write missing/out.tir" },
    Case { name: "eval into a folder that does not exist", files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Copy(SWEEP))], args: &["eval", "t.tir", "-i", "in.csv", "-o", "missing/out.csv"], code: 2, stderr: "cannot write missing/out.csv" },
    Case { name: "eval onto a folder", files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Copy(SWEEP)), ("dir/keep", Src::Text(""))], args: &["eval", "t.tir", "-i", "in.csv", "-o", "dir"], code: 2, stderr: "is a folder" },
    Case { name: "fit --report under a file", files: &[("r.dat", Src::Copy(RUN))], args: &["fit", "r.dat", "-o", "out.tir", "--report", "r.dat/rep"], code: 2, stderr: "cannot create r.dat/rep" },
    Case { name: "analyze --report under a file", files: &[("t.tir", Src::Copy(TIR61))], args: &["analyze", "t.tir", "--report", "t.tir/rep"], code: 2, stderr: "cannot create t.tir/rep" },
    // ---- property files: unusable ones and missing core coefficients refused, duplicates warned
    Case { name: "eval refuses an unusable tir", files: &[("u.tir", Src::Copy(UNSTABLE)), ("in.csv", Src::Copy(SWEEP))], args: &["eval", "u.tir", "-i", "in.csv"], code: 2, stderr: "u.tir is unusable (`kingpin tir check` fails)" },
    Case { name: "analyze refuses an unusable tir", files: &[("u.tir", Src::Copy(UNSTABLE))], args: &["analyze", "u.tir"], code: 2, stderr: "is unusable" },
    Case { name: "compare names the samples of the data that are not numbers", files: &[("t.tir", Src::Copy(FSAE)), ("d.dat", Src::Replace(RUN, &[("-73.3131", "NaN"), ("-420.745", "NaN")]))], args: &["compare", "t.tir", "d.dat"], code: 0, stderr: "channel FY (Fy): 2 of 638 samples are not numbers: they are left out" },
    Case { name: "compare refuses an unusable tir", files: &[("t.tir", Src::Copy(TIR61)), ("u.tir", Src::Copy(UNSTABLE))], args: &["compare", "t.tir", "u.tir"], code: 2, stderr: "u.tir is unusable" },
    Case { name: "eps refuses an unusable vehicle tyre", files: &[("t.tir", Src::Copy(UNSTABLE)), ("v.toml", PASSENGER)], args: &["eps", "v.toml"], code: 2, stderr: "t.tir is unusable" },
    Case { name: "steer refuses a vehicle tyre without PDY1", files: &[("t.tir", Src::Without(TIR61, &["PDY1 "])), ("v.toml", PASSENGER)], args: &["steer", "v.toml"], code: 2, stderr: "lacks PDY1" },
    Case { name: "steer --allow-defaults takes it", files: &[("t.tir", Src::Without(TIR61, &["PDY1 "])), ("v.toml", PASSENGER)], args: &["steer", "v.toml", "--allow-defaults"], code: 0, stderr: "" },
    Case { name: "doe refuses an unusable tyre", files: &[("t.tir", Src::Copy(UNSTABLE)), ("d.toml", Src::Replace("examples/doe/fsae_camber_pressure.toml", &[("../../tests/fixtures/ttc/truth_fsae_10in.tir", "t.tir")]))], args: &["doe", "d.toml"], code: 2, stderr: "t.tir is unusable" },
    Case { name: "steer refuses an unusable vehicle tyre", files: &[("t.tir", Src::Copy(UNSTABLE)), ("v.toml", PASSENGER)], args: &["steer", "v.toml"], code: 2, stderr: "t.tir is unusable" },
    Case { name: "eval refuses a tir without PDY1", files: &[("t.tir", Src::Without(TIR61, &["PDY1 "])), ("in.csv", Src::Copy(SWEEP))], args: &["eval", "t.tir", "-i", "in.csv"], code: 2, stderr: "lacks PDY1" },
    Case { name: "eval refuses a tir without FNOMIN and PKX1", files: &[("t.tir", Src::Without(TIR61, &["FNOMIN", "PKX1 "])), ("in.csv", Src::Copy(SWEEP))], args: &["eval", "t.tir", "-i", "in.csv"], code: 2, stderr: "lacks FNOMIN, PKX1" },
    Case { name: "eval --allow-defaults takes it", files: &[("t.tir", Src::Without(TIR61, &["PDY1 "])), ("in.csv", Src::Copy(SWEEP))], args: &["eval", "t.tir", "-i", "in.csv", "-o", "out.csv", "--allow-defaults"], code: 0, stderr: "rows evaluated" },
    Case { name: "analyze refuses a tir without PCY1", files: &[("t.tir", Src::Without(TIR61, &["PCY1 "]))], args: &["analyze", "t.tir"], code: 2, stderr: "lacks PCY1" },
    Case { name: "eval warns of a key given twice", files: &[("t.tir", Src::Plus(TIR61, "PDY1 ", "PDY1 = 1.0")), ("in.csv", Src::Copy(SWEEP))], args: &["eval", "t.tir", "-i", "in.csv", "-o", "out.csv"], code: 0, stderr: "warning: t.tir: line" },
    Case { name: "analyze warns of a key given twice", files: &[("t.tir", Src::Plus(TIR61, "PDY1 ", "PDY1 = 1.0"))], args: &["analyze", "t.tir"], code: 0, stderr: "is given again" },
    // ---- real data and other tools' files (issue: no misleading number)
    Case { name: "fit refuses loads of the wrong sign and writes nothing", files: &[("d.dat", Src::Copy(RUN))], args: &["fit", "d.dat", "--convention", "iso-w", "-o", "o.tir"], code: 2, stderr: "Fz is zero or negative in 638 of 638 samples" },
    Case { name: "tir show takes the nominal pressure for a blank INFLPRES, prominently", files: &[("t.tir", Src::Replace(TIR61, &[("INFLPRES                  \t = 260000", "INFLPRES = ")]))], args: &["tir", "show", "t.tir"], code: 0, stderr: "operating conditions the file does not state: the tyre's own pressure stands in: INFLPRES = NOMPRES" },
    Case { name: "tir show --strict refuses a blank INFLPRES", files: &[("t.tir", Src::Replace(TIR61, &[("INFLPRES                  \t = 260000", "INFLPRES = ")]))], args: &["tir", "show", "t.tir", "--strict"], code: 2, stderr: "--strict refuses" },
    Case { name: "tir show flags a mu no tyre has", files: &[("t.tir", Src::Replace(TIR61, &[("PDY1                      \t = 1.0184", "PDY1 = 6.5")]))], args: &["tir", "show", "t.tir"], code: 0, stderr: "is no tyre's" },
    Case { name: "tir show --strict refuses a mu no tyre has", files: &[("t.tir", Src::Replace(TIR61, &[("PDY1                      \t = 1.0184", "PDY1 = 6.5")]))], args: &["tir", "show", "t.tir", "--strict"], code: 2, stderr: "is no tyre's" },
    // ---- property files written by other tools
    Case {
        name: "a blank value is absent, with a warning naming the line",
        files: &[("t.tir", Src::Replace(TIR61, &[("ROAD_INCREMENT            \t = 0.01", "ROAD_INCREMENT = ")])), ("in.csv", Src::Copy(SWEEP))],
        args: &["eval", "t.tir", "-i", "in.csv", "-o", "out.csv"],
        code: 0,
        stderr: "ROAD_INCREMENT has no value; treated as absent",
    },
    Case {
        name: "a blank core coefficient is refused without --allow-defaults",
        files: &[("t.tir", Src::Replace(TIR61, &[("PDY1                      \t = 1.0184", "PDY1 =")])), ("in.csv", Src::Copy(SWEEP))],
        args: &["eval", "t.tir", "-i", "in.csv", "-o", "out.csv"],
        code: 2,
        stderr: "lacks PDY1",
    },
    Case {
        name: "text in a key the steady state does not use is a warning",
        files: &[("t.tir", Src::Replace(TIR61, &[("MASS                      \t = 10 ", "MASS = kg ")])), ("in.csv", Src::Copy(SWEEP))],
        args: &["eval", "t.tir", "-i", "in.csv", "-o", "out.csv"],
        code: 0,
        stderr: "MASS = kg is not a number; the steady-state model does not use MASS",
    },
    Case {
        name: "text in a coefficient is an error naming the line",
        files: &[("t.tir", Src::Replace(TIR61, &[("PKY1                      \t = ", "PKY1 = high ! ")])), ("in.csv", Src::Copy(SWEEP))],
        args: &["eval", "t.tir", "-i", "in.csv", "-o", "out.csv"],
        code: 2,
        stderr: "key PKY1 has value",
    },
    Case {
        name: "--strict refuses what the reader warns about",
        files: &[("t.tir", Src::Plus(TIR61, "PDY1 ", "PDY1 = 1.0")), ("in.csv", Src::Copy(SWEEP))],
        args: &["eval", "t.tir", "-i", "in.csv", "-o", "out.csv", "--strict"],
        code: 2,
        stderr: "PDY1 is given again; the last value is used (--strict refuses what the reader warns about)",
    },
    Case {
        name: "steer --strict too",
        files: &[("t.tir", Src::Replace(TIR61, &[("ROAD_INCREMENT            \t = 0.01", "ROAD_INCREMENT = ")])), ("v.toml", PASSENGER)],
        args: &["steer", "v.toml", "--strict"],
        code: 2,
        stderr: "--strict refuses",
    },
    Case {
        name: "synth warns of a key given twice",
        files: &[("t.tir", Src::Plus(TIR61, "PDY1 ", "PDY1 = 1.0"))],
        args: &["synth", "t.tir", "-o", "v.dat"],
        code: 0,
        stderr: "warning: t.tir: line",
    },
    Case {
        name: "synth refuses an unusable tir",
        files: &[("u.tir", Src::Copy(UNSTABLE))],
        args: &["synth", "u.tir", "-o", "v.dat"],
        code: 2,
        stderr: "u.tir is unusable",
    },
    Case {
        name: "tir show warns of a key given twice",
        files: &[("t.tir", Src::Plus(TIR61, "PDY1 ", "PDY1 = 1.0"))],
        args: &["tir", "show", "t.tir"],
        code: 0,
        stderr: "PDY1 is given again",
    },
    Case {
        name: "fit warns of a key given twice in its template",
        files: &[("r.dat", Src::Copy(RUN)), ("t.tir", Src::Plus(TIR61, "PDY1 ", "PDY1 = 1.0"))],
        args: &["fit", "r.dat", "--template", "t.tir", "-o", "out.tir", "--stages", "fy0"],
        code: 0,
        stderr: "t.tir: line",
    },
    // ---- units that cannot be right
    Case {
        name: "eval refuses a tir whose LENGTH makes R0 0.3 mm",
        files: &[("t.tir", Src::Replace(TIR61, &[("LENGTH                    \t = 'meter'", "LENGTH = 'millimeter'")])), ("in.csv", Src::Copy(SWEEP))],
        args: &["eval", "t.tir", "-i", "in.csv"],
        code: 2,
        stderr: "is LENGTH in [UNITS] right?",
    },
    Case {
        name: "analyze refuses NOMPRES 2.6e11 Pa",
        files: &[("t.tir", Src::Plus(TIR61, "NOMPRES", "NOMPRES = 2.6e11"))],
        args: &["analyze", "t.tir"],
        code: 2,
        stderr: "NOMPRES = 2.6e11 Pa is outside what a tyre has",
    },
    Case {
        name: "inspect warns of SA in rad reaching 12",
        files: &[("r.dat", Src::Replace(RUN, &[("sec\tkph\trpm\tdeg\tdeg", "sec\tkph\trpm\trad\tdeg")]))],
        args: &["inspect", "r.dat"],
        code: 0,
        stderr: "channel SA (SlipAngle): values reach",
    },
    Case {
        name: "inspect warns of FZ in kN by the header but N by the values",
        files: &[("r.dat", Src::Replace(RUN, &[("N\tN\tN\tN-m", "N\tN\tkN\tN-m")]))],
        args: &["inspect", "r.dat"],
        code: 0,
        stderr: "its unit is 'kN': newtons read as kN?",
    },
    Case {
        name: "fit warns of FZ in kN by the header but N by the values",
        files: &[("r.dat", Src::Replace(RUN, &[("N\tN\tN\tN-m", "N\tN\tkN\tN-m")]))],
        args: &["fit", "r.dat", "-o", "out.tir", "--stages", "fy0"],
        // and the tyre it makes has FNOMIN 1e6 N, which tir check calls unusable: not written
        code: 2,
        stderr: "newtons read as kN?",
    },
    Case {
        name: "fit of FZ in kN by the header but N by the values writes no unusable tyre",
        files: &[("r.dat", Src::Replace(RUN, &[("N\tN\tN\tN-m", "N\tN\tkN\tN-m")]))],
        args: &["fit", "r.dat", "-o", "out.tir", "--stages", "fy0"],
        code: 2,
        stderr: "out.tir is not written",
    },
    Case {
        name: "steer refuses hardpoints in mm under hardpoint_unit m",
        files: &[("t.tir", Src::Copy(TIR61)), ("v.toml", Src::Replace("examples/vehicles/passenger.toml", &[("hardpoint_unit = \"mm\"", "hardpoint_unit = \"m\""), (TYRE_PATH, "t.tir")]))],
        args: &["steer", "v.toml", "--allow-defaults"],
        code: 2,
        stderr: "hardpoints span",
    },
    Case {
        name: "steer warns of a track that disagrees with the hardpoints",
        files: &[("t.tir", Src::Copy("tests/fixtures/tir/chrono__mf_185_80R14.tir")), ("v.toml", Src::Replace("examples/vehicles/passenger.toml", &[("track_front_m = 1.30", "track_front_m = 1.60"), (TYRE_PATH, "t.tir")]))],
        args: &["steer", "v.toml"],
        code: 0,
        stderr: "dimensions.track_front_m = 1.6 m, but the wheel centre's hardpoint gives a track of 1.300 m",
    },
    Case {
        name: "analyze warns of loads far outside FZMIN..FZMAX",
        files: &[("t.tir", Src::Copy("tests/fixtures/ttc/truth_fsae_10in.tir"))],
        args: &["analyze", "t.tir", "--loads", "300,700,5000"],
        code: 0,
        stderr: "loads 5000 N lie far outside its FZMIN..FZMAX (100 to 2500 N)",
    },
    Case {
        name: "compare warns of them too, and the report has a Warnings section",
        files: &[("t.tir", Src::Copy("tests/fixtures/ttc/truth_fsae_10in.tir")), ("b.tir", Src::Copy("examples/fsae/tyre_b_lower_grip.tir"))],
        args: &["compare", "t.tir", "b.tir", "--loads", "300,700,5000", "--report", "rep"],
        code: 0,
        stderr: "far outside its FZMIN..FZMAX",
    },
    // ---- DOE factors outside what the tyre was made for
    Case {
        name: "doe refuses camber levels up to 90 deg",
        files: &[("t.tir", Src::Copy("tests/fixtures/ttc/truth_fsae_10in.tir")), ("d.toml", Src::Replace(DOE, &[(DOE_TYRE, "t.tir"), ("levels = [0.0, 2.0, 4.0]", "levels = [0.0, 45.0, 90.0]")]))],
        args: &["doe", "d.toml"],
        code: 2,
        stderr: "factor camber 0 to 90 deg leaves the range of the tyre's file (-6.8755 to 6.8755 deg) by more than its width",
    },
    Case {
        name: "doe refuses pressures up to 5000 kPa",
        files: &[("t.tir", Src::Copy("tests/fixtures/ttc/truth_fsae_10in.tir")), ("d.toml", Src::Replace(DOE, &[(DOE_TYRE, "t.tir"), ("levels = [68.95, 82.74, 96.53]", "range = [0.0, 5000.0]")]))],
        args: &["doe", "d.toml"],
        code: 2,
        stderr: "factor pressure 0 to 5000 kPa leaves the range of the tyre's file",
    },
    Case {
        name: "doe takes the shipped design",
        files: &[("t.tir", Src::Copy("tests/fixtures/ttc/truth_fsae_10in.tir")), ("d.toml", Src::Replace(DOE, &[(DOE_TYRE, "t.tir")]))],
        args: &["doe", "d.toml"],
        code: 0,
        stderr: "",
    },
    // ---- inputs the model's limits move: counted and named, as MFeval warns
    Case {
        name: "eval counts the rows beyond ALPMAX and KPUMAX",
        files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Text("Fz,kappa,alpha,gamma,phit,Vx\n4000,0,1.2,0,0,16\n4000,1.5,0,0,0,16\n4000,0,0.1,0,0,16\n"))],
        args: &["eval", "t.tir", "-i", "in.csv", "-o", "out.csv"],
        code: 0,
        stderr: "some of the 3 rows (as MFeval warns; --no-limits evaluates them as given): 1 with slip angle above ALPMAX = 0.96, 1 with slip ratio above KPUMAX = 1",
    },
    Case {
        name: "eval counts a negative load and a slow row",
        files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Text("Fz,kappa,alpha,gamma,phit,Vx\n-100,0,0.1,0,0,16\n4000,0,0.1,0,0,0.5\n"))],
        args: &["eval", "t.tir", "-i", "in.csv", "-o", "out.csv"],
        code: 0,
        stderr: "1 with load below zero (no contact: zero forces), 1 with speed below VXLOW = 1 m/s (low-speed model)",
    },
    Case {
        name: "study with a negative load",
        files: &[("t.tir", Src::Copy(TIR61)), ("v.toml", PASSENGER), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"v.toml\"\n[[tyre]]\nname = \"A\"\ntir = \"t.tir\"\n[[tyre]]\nname = \"B\"\ntir = \"t.tir\"\n[selection]\nload_n = -1100.0\n"))],
        args: &["study", "s.toml", "--report", "rep"],
        code: 2,
        stderr: "[selection] load_n = -1100 must be positive",
    },
    Case {
        name: "study with an empty speed list",
        files: &[("t.tir", Src::Copy(TIR61)), ("v.toml", PASSENGER), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"v.toml\"\n[[tyre]]\nname = \"A\"\ntir = \"t.tir\"\n[[tyre]]\nname = \"B\"\ntir = \"t.tir\"\n[eps]\nspeeds_kph = []\n"))],
        args: &["study", "s.toml", "--report", "rep"],
        code: 2,
        stderr: "[eps] speeds_kph is empty",
    },
    Case {
        name: "study with a zero speed",
        files: &[("t.tir", Src::Copy(TIR61)), ("v.toml", PASSENGER), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"v.toml\"\n[[tyre]]\nname = \"A\"\ntir = \"t.tir\"\n[[tyre]]\nname = \"B\"\ntir = \"t.tir\"\n[eps]\nspeeds_kph = [0.0, 50.0]\n"))],
        args: &["study", "s.toml", "--report", "rep"],
        code: 2,
        stderr: "[eps] speeds_kph: 0 is not a speed above 0.5 km/h",
    },
    Case {
        name: "study with a hollow column thicker than itself",
        files: &[("t.tir", Src::Copy(TIR61)), ("v.toml", PASSENGER), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"v.toml\"\n[[tyre]]\nname = \"A\"\ntir = \"t.tir\"\n[[tyre]]\nname = \"B\"\ntir = \"t.tir\"\n[column]\nouter_diameter_mm = 19.0\ninner_diameter_mm = 25.0\n"))],
        args: &["study", "s.toml", "--report", "rep"],
        code: 2,
        stderr: "[column] inner_diameter_mm = 25 must be at least 0 and below outer_diameter_mm = 19",
    },
    // ---- study: its own files never overwrite its inputs; tyre names unique
    Case { name: "study with two tyres of the same name", files: &[("t.tir", Src::Copy(TIR61)), ("v.toml", Src::Text(VEHICLE)), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"v.toml\"\n[[tyre]]\nname = \"A\"\ntir = \"t.tir\"\n[[tyre]]\nname = \"A\"\ntir = \"t.tir\"\n"))], args: &["study", "s.toml", "--report", "rep"], code: 2, stderr: "tyres \"A\" and \"A\" would write the same files" },
    Case { name: "study fitting over one of its inputs", files: &[("t.tir", Src::Copy(TIR61)), ("r.dat", Src::Copy(RUN)), ("v.toml", Src::Text(VEHICLE)), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"v.toml\"\n[[tyre]]\nname = \"t\"\ndata = [\"r.dat\"]\n[[tyre]]\nname = \"B\"\ntir = \"t.tir\"\n"))], args: &["study", "s.toml", "--report", "."], code: 2, stderr: "refusing to write ./t.tir: it is the input" },
    // ---- (second table) links, other spellings and other writers
    Case { name: "tir convert -o a link to the input", files: &[("t.tir", Src::Copy(TIR61)), ("l.tir", Src::Link("t.tir"))], args: &["tir", "convert", "t.tir", "-o", "l.tir"], code: 2, stderr: "refusing to write l.tir: it is the input t.tir" },
    Case { name: "eval -o a link to the input table", files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Copy(SWEEP)), ("l.csv", Src::Link("in.csv"))], args: &["eval", "t.tir", "-i", "in.csv", "-o", "l.csv"], code: 2, stderr: "refusing to write l.csv" },
    Case { name: "convert -o ./the input", files: &[("r.dat", Src::Copy(RUN))], args: &["convert", "r.dat", "-o", "./r.dat"], code: 2, stderr: "refusing to write ./r.dat: it is the input r.dat" },
    Case { name: "convert -o its column mapping", files: &[("in.csv", Src::Copy(SWEEP)), ("m.toml", Src::Text("[columns]\n"))], args: &["convert", "in.csv", "--map", "m.toml", "-o", "m.toml"], code: 2, stderr: "refusing to write m.toml" },
    Case { name: "synth -o sub/../the tir", files: &[("t.tir", Src::Copy(TIR61)), ("sub/keep", Src::Text(""))], args: &["synth", "t.tir", "-o", "sub/../t.tir"], code: 2, stderr: "refusing to write sub/../t.tir" },
    Case { name: "rig protocol -o ./the tyre", files: &[("t.toml", Src::Copy(TRUCK))], args: &["rig", "t.toml", "--test", "protocol", "-o", "./t.toml"], code: 2, stderr: "refusing to write ./t.toml" },
    Case { name: "convert into a folder that does not exist", files: &[("r.dat", Src::Copy(RUN))], args: &["convert", "r.dat", "-o", "missing/x.csv"], code: 2, stderr: "cannot write missing/x.csv" },
    Case { name: "synth into a folder that does not exist", files: &[("t.tir", Src::Copy(TIR61))], args: &["synth", "t.tir", "-o", "missing/x.dat"], code: 2, stderr: "cannot write missing/x.dat" },
    Case { name: "tir convert into a folder that does not exist", files: &[("t.tir", Src::Copy(TIR61))], args: &["tir", "convert", "t.tir", "-o", "missing/x.tir"], code: 2, stderr: "cannot write missing/x.tir" },
    Case { name: "rig protocol into a folder that does not exist", files: &[("t.toml", Src::Copy(TRUCK))], args: &["rig", "t.toml", "--test", "protocol", "-o", "missing/p.dat"], code: 2, stderr: "cannot write missing/p.dat" },
    Case { name: "fit --json into a folder that does not exist", files: &[("r.dat", Src::Copy(RUN))], args: &["fit", "r.dat", "-o", "out.tir", "--json", "missing/f.json"], code: 2, stderr: "cannot write missing/f.json" },
    Case { name: "rig protocol needs -o", files: &[("t.toml", Src::Copy(TRUCK))], args: &["rig", "t.toml", "--test", "protocol"], code: 2, stderr: "--test protocol writes a data file: give -o OUT" },
    // ---- report folders: what a report writes never replaces an input inside it
    Case { name: "fit --report into the folder of an input named like a chart", files: &[("rep/01-data.csv", Src::Copy(SWEEP))], args: &["fit", "rep/01-data.csv", "-o", "out.tir", "--report", "rep"], code: 2, stderr: "it would replace the input rep/01-data.csv" },
    Case { name: "analyze --report into the folder of a tyre named index.html", files: &[("rep/index.html", Src::Copy(TIR61))], args: &["analyze", "rep/index.html", "--report", "rep"], code: 2, stderr: "refusing to write the report into rep" },
    Case { name: "compare --report where an input is a chart's name", files: &[("t.tir", Src::Copy(TIR61)), ("rep/02-fy.svg", Src::Copy(TIR61))], args: &["compare", "t.tir", "rep/02-fy.svg", "--report", "./rep"], code: 2, stderr: "would replace the input rep/02-fy.svg" },
    Case { name: "study --report into the folder of its vehicle named index.html", files: &[("t.tir", Src::Copy(TIR61)), ("rep/index.html", PASSENGER_UP), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"rep/index.html\"\n[[tyre]]\nname = \"A\"\ntir = \"t.tir\"\n[[tyre]]\nname = \"B\"\ntir = \"t.tir\"\n"))], args: &["study", "s.toml", "--report", "rep"], code: 2, stderr: "would replace the input" },
    Case { name: "doe --report into the folder of its study named index.html", files: &[("rep/index.html", Src::Text(""))], args: &["doe", "rep/index.html", "--report", "rep"], code: 2, stderr: "would replace the input rep/index.html" },
    Case { name: "a report folder holding inputs of other names is fine", files: &[("rep/t.tir", Src::Copy(TIR61))], args: &["analyze", "rep/t.tir", "--report", "rep"], code: 0, stderr: "" },
    Case { name: "steer --report under a file", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", PASSENGER)], args: &["steer", "v.toml", "--report", "v.toml/rep"], code: 2, stderr: "cannot create v.toml/rep" },
    Case { name: "eps --report under a file", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", PASSENGER)], args: &["eps", "v.toml", "--report", "v.toml/rep"], code: 2, stderr: "cannot create v.toml/rep" },
    Case { name: "rig --report under a file", files: &[("t.toml", Src::Copy(TRUCK))], args: &["rig", "t.toml", "--test", "footprint", "--report", "t.toml/rep"], code: 2, stderr: "cannot create t.toml/rep" },
    Case { name: "compare --report under a file", files: &[("t.tir", Src::Copy(TIR61)), ("b.tir", Src::Copy(CHRONO))], args: &["compare", "t.tir", "b.tir", "--report", "t.tir/rep"], code: 2, stderr: "cannot create t.tir/rep" },
    // ---- eval input tables
    Case { name: "eval of a tir that does not exist", files: &[("in.csv", Src::Copy(SWEEP))], args: &["eval", "missing.tir", "-i", "in.csv"], code: 2, stderr: "cannot read missing.tir: No such file" },
    Case { name: "eval of a table that does not exist", files: &[("t.tir", Src::Copy(TIR61))], args: &["eval", "t.tir", "-i", "missing.csv"], code: 2, stderr: "cannot read missing.csv" },
    Case { name: "eval of a header without rows", files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Text("Fz,kappa,alpha,gamma,phit,Vx\n"))], args: &["eval", "t.tir", "-i", "in.csv"], code: 2, stderr: "in.csv: no data rows under the header" },
    Case { name: "eval without an Fz column", files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Text("kappa,alpha,gamma,phit,Vx\n0,0.1,0,0,16\n"))], args: &["eval", "t.tir", "-i", "in.csv"], code: 2, stderr: "column Fz is missing" },
    Case { name: "eval with text in a cell", files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Text("Fz,kappa,alpha,gamma,phit,Vx\n4000,0,0.1,0,0,16\n4000,0,abc,0,0,16\n"))], args: &["eval", "t.tir", "-i", "in.csv"], code: 2, stderr: "row 2, column alpha: 'abc' is not a number" },
    Case { name: "eval with NaN in a cell", files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Text("Fz,kappa,alpha,gamma,phit,Vx\n4000,0,NaN,0,0,16\n"))], args: &["eval", "t.tir", "-i", "in.csv"], code: 2, stderr: "row 1, column alpha: NaN is not a finite number" },
    Case { name: "eval with a short row", files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Text("Fz,kappa,alpha,gamma,phit,Vx\n4000,0,0.1,0\n"))], args: &["eval", "t.tir", "-i", "in.csv"], code: 2, stderr: "in.csv: row 1: 4 fields, the header needs 6" },
    Case { name: "eval with loads in kN", files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Text("Fz,kappa,alpha,gamma,phit,Vx\n4,0,0.1,0,0,16\n"))], args: &["eval", "t.tir", "-i", "in.csv", "-o", "out.csv"], code: 0, stderr: "Fz is at most 4 N, under 2 % of the tyre's FNOMIN = 6752 N: eval takes newtons (kN given?)" },
    Case { name: "eval with slip angles in degrees", files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Text("Fz,kappa,alpha,gamma,phit,Vx\n4000,0,5,0,0,16\n"))], args: &["eval", "t.tir", "-i", "in.csv", "-o", "out.csv"], code: 0, stderr: "alpha reaches 5 rad, beyond 90 deg: eval takes radians (degrees given?)" },
    Case { name: "eval with camber in degrees", files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Text("Fz,kappa,alpha,gamma,phit,Vx\n4000,0,0.1,3,0,16\n"))], args: &["eval", "t.tir", "-i", "in.csv", "-o", "out.csv"], code: 0, stderr: "gamma reaches 3 rad, beyond 45 deg" },
    Case { name: "eval with pressure in kPa", files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Text("Fz,kappa,alpha,gamma,phit,Vx,P\n4000,0,0.1,0,0,16,220\n"))], args: &["eval", "t.tir", "-i", "in.csv", "-o", "out.csv"], code: 0, stderr: "P is at most 220 Pa (0.2 bar): eval takes pascals" },
    Case { name: "eval with an invalid use mode", files: &[("t.tir", Src::Copy(TIR61)), ("in.csv", Src::Copy(SWEEP))], args: &["eval", "t.tir", "-i", "in.csv", "--use-mode", "999"], code: 2, stderr: "useMode 999 is not valid" },
    // ---- property files
    Case { name: "eval of an empty tir", files: &[("t.tir", Src::Text("")), ("in.csv", Src::Copy(SWEEP))], args: &["eval", "t.tir", "-i", "in.csv"], code: 2, stderr: "cannot tell the Magic Formula version" },
    Case { name: "tir show of bytes that are no property file", files: &[("t.tir", Src::Text("\u{1}\u{2}PK\u{3}\u{4} garbage = = [ ]"))], args: &["tir", "show", "t.tir"], code: 2, stderr: "cannot tell the Magic Formula version" },
    Case { name: "eval of FITTYP 99", files: &[("t.tir", Src::Replace(TIR61, &[("FITTYP                    \t = 61", "FITTYP = 99")])), ("in.csv", Src::Copy(SWEEP))], args: &["eval", "t.tir", "-i", "in.csv"], code: 2, stderr: "FITTYP = 99 is not a Magic Formula version Kingpin evaluates" },
    Case { name: "eval of a coefficient beyond f64 (1e400)", files: &[("t.tir", Src::Replace(TIR61, &[("PDY1                      \t = 1.0184", "PDY1 = 1e400")])), ("in.csv", Src::Copy(SWEEP))], args: &["eval", "t.tir", "-i", "in.csv"], code: 2, stderr: "key PDY1 has value '1e400', which is not a number" },
    Case { name: "eval of an empty pressure range", files: &[("t.tir", Src::Replace(TIR61, &[("PRESMIN                   \t = 200000", "PRESMIN = 500000")])), ("in.csv", Src::Copy(SWEEP))], args: &["eval", "t.tir", "-i", "in.csv"], code: 2, stderr: "range PRESMIN = 500000 .. PRESMAX = 400000 is empty" },
    Case { name: "eval of a tir cut short", files: &[("t.tir", Src::Head(TIR61, 3000)), ("in.csv", Src::Copy(SWEEP))], args: &["eval", "t.tir", "-i", "in.csv"], code: 2, stderr: "keys defaulted): the Magic Formula defaults would stand in for this tyre" },
    Case { name: "tir check of a tir cut short names what it lacks", files: &[("t.tir", Src::Head(TIR61, 3000))], args: &["tir", "check", "t.tir"], code: 0, stderr: "PDY1 is absent; the default 1.1 is used" },
    Case { name: "compare refuses a tir cut short", files: &[("t.tir", Src::Copy(TIR61)), ("c.tir", Src::Head(TIR61, 3000))], args: &["compare", "t.tir", "c.tir"], code: 2, stderr: "c.tir lacks PCY1" },
    // ---- test data files
    Case { name: "inspect an empty .dat", files: &[("r.dat", Src::Text(""))], args: &["inspect", "r.dat"], code: 2, stderr: "r.dat:1: empty file" },
    Case { name: "inspect a .dat of headers only", files: &[("r.dat", Src::Head(RUN, 272))], args: &["inspect", "r.dat"], code: 0, stderr: "no samples: the file has its header and no data" },
    Case { name: "inspect a .dat cut in a row", files: &[("r.dat", Src::Head(RUN, 5000))], args: &["inspect", "r.dat"], code: 2, stderr: "fields, expected 22" },
    Case { name: "inspect a .mat too short for its header", files: &[("r.mat", Src::Text("not a mat file at all"))], args: &["inspect", "r.mat"], code: 2, stderr: "r.mat: too short for a MAT-file header" },
    Case { name: "inspect a .mat that is not one", files: &[("r.mat", Src::Head(TIR61, 2000))], args: &["inspect", "r.mat"], code: 2, stderr: "not a MATLAB level-5 MAT-file" },
    Case { name: "inspect an unknown extension", files: &[("r.xyz", Src::Copy(RUN))], args: &["inspect", "r.xyz"], code: 2, stderr: "unknown extension '.xyz'" },
    Case { name: "inspect a CSV of channels Kingpin does not know", files: &[("r.csv", Src::Text("a,b,c\n1,2,3\n"))], args: &["inspect", "r.csv"], code: 0, stderr: "no slip angle and no slip ratio (SA, SR): no sweep can be found" },
    Case { name: "inspect a .dat without FZ", files: &[("r.dat", Src::Replace(RUN, &[("\tFZ\t", "\tFQ\t")]))], args: &["inspect", "r.dat"], code: 0, stderr: "no vertical load (Fz channel" },
    Case { name: "fit a .dat without FZ", files: &[("r.dat", Src::Replace(RUN, &[("\tFZ\t", "\tFQ\t")]))], args: &["fit", "r.dat", "-o", "out.tir"], code: 2, stderr: "r.dat: no vertical load (an Fz channel with finite values)" },
    Case { name: "analyze a .dat without FZ", files: &[("r.dat", Src::Replace(RUN, &[("\tFZ\t", "\tFQ\t")]))], args: &["analyze", "r.dat"], code: 2, stderr: "no tyre can be made without the load" },
    Case { name: "inspect --units on a .dat", files: &[("r.dat", Src::Copy(RUN))], args: &["inspect", "r.dat", "--units", "a,b"], code: 2, stderr: "--map and --units describe CSV columns" },
    Case { name: "convert --units on a .dat", files: &[("r.dat", Src::Copy(RUN))], args: &["convert", "r.dat", "--units", "N", "-o", "x.csv"], code: 2, stderr: "--map and --units describe CSV columns" },
    Case { name: "convert to an unknown extension", files: &[("r.dat", Src::Copy(RUN))], args: &["convert", "r.dat", "-o", "x.xyz"], code: 2, stderr: "cannot write '.xyz'" },
    Case { name: "inspect with an unknown convention", files: &[("r.dat", Src::Copy(RUN))], args: &["inspect", "r.dat", "--convention", "bogus"], code: 2, stderr: "unknown axis convention 'bogus'" },
    Case { name: "fit an unknown stage", files: &[("r.dat", Src::Copy(RUN))], args: &["fit", "r.dat", "-o", "out.tir", "--stages", "bogus"], code: 2, stderr: "unknown or not yet supported stage \"bogus\"" },
    Case { name: "fit --holdout 1", files: &[("r.dat", Src::Copy(RUN))], args: &["fit", "r.dat", "-o", "out.tir", "--holdout", "1"], code: 2, stderr: "--holdout K needs K >= 2" },
    Case { name: "fit poly of order 0", files: &[("r.dat", Src::Copy(RUN))], args: &["fit", "r.dat", "-o", "out.tir", "--model", "poly", "--order", "0"], code: 2, stderr: "--order must be 1 to 15" },
    // ---- synth
    Case { name: "synth a negative load", files: &[("t.tir", Src::Copy(TIR61))], args: &["synth", "t.tir", "-o", "v.dat", "--loads=-100"], code: 2, stderr: "--loads: -100 N is not a load above 0" },
    Case { name: "synth a load 100 times FNOMIN", files: &[("t.tir", Src::Copy(TIR61))], args: &["synth", "t.tir", "-o", "v.dat", "--loads", "400000"], code: 2, stderr: "at most 5 times the tyre's FNOMIN = 6752 N" },
    Case { name: "synth a zero pressure", files: &[("t.tir", Src::Copy(TIR61))], args: &["synth", "t.tir", "-o", "v.dat", "--pressures-kpa", "0"], code: 2, stderr: "--pressures-kpa: 0 kPa is outside what a tyre is inflated to" },
    Case { name: "synth camber 45 deg", files: &[("t.tir", Src::Copy(TIR61))], args: &["synth", "t.tir", "-o", "v.dat", "--inclinations-deg", "45"], code: 2, stderr: "--inclinations-deg: 45 deg is beyond 30 deg" },
    Case { name: "synth slip angles for a cornering run", files: &[("t.tir", Src::Copy(TIR61))], args: &["synth", "t.tir", "-o", "v.dat", "--slip-angles-deg", "5"], code: 2, stderr: "--slip-angles-deg sets the fixed slip angles of --protocol drive-brake" },
    // ---- analyze and compare options
    Case { name: "analyze a negative load", files: &[("t.tir", Src::Copy(TIR61))], args: &["analyze", "t.tir", "--loads=-5"], code: 2, stderr: "--loads must be positive loads in N, got -5" },
    Case { name: "analyze camber 45 deg", files: &[("t.tir", Src::Copy(TIR61))], args: &["analyze", "t.tir", "--inclination-deg", "45"], code: 2, stderr: "--inclination-deg must be within +-30 deg" },
    Case { name: "analyze a zero slip range", files: &[("t.tir", Src::Copy(TIR61))], args: &["analyze", "t.tir", "--alpha-max-deg", "0"], code: 2, stderr: "--alpha-max-deg must be in (0.5, 80]" },
    Case { name: "compare --load far outside both tyres", files: &[("a.tir", Src::Copy(FSAE)), ("b.tir", Src::Copy("examples/fsae/tyre_b_lower_grip.tir"))], args: &["compare", "a.tir", "b.tir", "--load", "20000"], code: 0, stderr: "loads 20000 N lie far outside its FZMIN..FZMAX (100 to 2500 N)" },
    Case { name: "compare --load negative", files: &[("a.tir", Src::Copy(FSAE)), ("b.tir", Src::Copy(TIR61))], args: &["compare", "a.tir", "b.tir", "--load=-1"], code: 2, stderr: "--load must be a positive load in N, got -1" },
    Case { name: "compare an unknown criterion", files: &[("a.tir", Src::Copy(FSAE)), ("b.tir", Src::Copy(TIR61))], args: &["compare", "a.tir", "b.tir", "--weights", "bogus=1"], code: 2, stderr: "--weights: unknown criterion 'bogus'" },
    Case { name: "compare a weight that is no number", files: &[("a.tir", Src::Copy(FSAE)), ("b.tir", Src::Copy(TIR61))], args: &["compare", "a.tir", "b.tir", "--weights", "grip=abc"], code: 2, stderr: "--weights: 'abc' is not a number" },
    // ---- vehicle files
    Case { name: "steer a front fraction of 1.5", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", Src::Replace(PASSENGER_FILE, &[(TYRE_PATH, "t.tir"), ("front_fraction = 0.58", "front_fraction = 1.5")]))], args: &["steer", "v.toml"], code: 2, stderr: "mass.front_fraction = 1.5: must be between 0 and 1" },
    Case { name: "steer a negative mass", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", Src::Replace(PASSENGER_FILE, &[(TYRE_PATH, "t.tir"), ("total_kg = 1400.0", "total_kg = -1400.0")]))], args: &["steer", "v.toml"], code: 2, stderr: "mass.total_kg = -1400: must be positive" },
    Case { name: "steer an unsprung mass above the axle's", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", Src::Replace(PASSENGER_FILE, &[(TYRE_PATH, "t.tir"), ("unsprung_front_kg = 80.0", "unsprung_front_kg = 900.0")]))], args: &["steer", "v.toml"], code: 2, stderr: "mass.unsprung_front_kg = 900: must be at least 0 and below the axle's mass (812.0 kg" },
    Case { name: "steer a centre of gravity 5.5 m up", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", Src::Replace(PASSENGER_FILE, &[(TYRE_PATH, "t.tir"), ("cg_height_m = 0.55", "cg_height_m = 5.5")]))], args: &["steer", "v.toml"], code: 0, stderr: "mass.cg_height_m = 5.5 m is above the track (1.3 m)" },
    Case { name: "steer Lotus points said to be SAE", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", Src::Replace(PASSENGER_FILE, &[(TYRE_PATH, "t.tir"), ("hardpoint_axes = \"lotus\"", "hardpoint_axes = \"sae\"")]))], args: &["steer", "v.toml"], code: 0, stderr: "the upper ball joint lies 140.0 mm below the lower one in ISO axes: is hardpoint_axes = \"sae\" right" },
    Case { name: "steer an unknown key", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", Src::Replace(PASSENGER_FILE, &[(TYRE_PATH, "t.tir"), ("total_kg = 1400.0", "total_kgs = 1400.0")]))], args: &["steer", "v.toml"], code: 2, stderr: "unknown field `total_kgs`" },
    Case { name: "steer without [mass] gives the geometry alone, and says so", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", Src::Without(PASSENGER_FILE, &["[mass]", "total_kg", "front_fraction", "cg_height_m", "unsprung_"]))], args: &["steer", "v.toml"], code: 0, stderr: "a geometry-only file (no [mass])" },
    Case { name: "steer --loads without [mass]", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", Src::Without(PASSENGER_FILE, &["[mass]", "total_kg", "front_fraction", "cg_height_m", "unsprung_"]))], args: &["steer", "v.toml", "--loads"], code: 2, stderr: "--loads needs [mass], which this geometry-only file leaves out" },
    Case { name: "eps without [mass]", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", Src::Without(PASSENGER_FILE, &["[mass]", "total_kg", "front_fraction", "cg_height_m", "unsprung_"]))], args: &["eps", "v.toml"], code: 2, stderr: "kingpin eps needs [mass]" },
    Case { name: "steer a tyre file that does not exist", files: &[("v.toml", Src::Replace(PASSENGER_FILE, &[(TYRE_PATH, "nope.tir")]))], args: &["steer", "v.toml"], code: 2, stderr: "cannot read nope.tir" },
    Case { name: "steer a point of two coordinates", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", Src::Replace(PASSENGER_FILE, &[(TYRE_PATH, "t.tir"), ("lower_ball = [-12.46, 562.18, -60.00]", "lower_ball = [-12.46, 562.18]")]))], args: &["steer", "v.toml"], code: 2, stderr: "invalid length 2, expected an array of length 3" },
    Case { name: "steer no radius steps", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", Src::Replace(PASSENGER_FILE, &[(TYRE_PATH, "t.tir"), ("radius_steps = 15", "radius_steps = 0")]))], args: &["steer", "v.toml"], code: 2, stderr: "analysis.radius_steps = 0: must be at least 1" },
    Case { name: "steer a roll of 60 deg", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", Src::Replace(PASSENGER_FILE, &[(TYRE_PATH, "t.tir"), ("roll_deg = 4.0", "roll_deg = 60.0")]))], args: &["steer", "v.toml"], code: 2, stderr: "the corner cannot reach heave" },
    Case { name: "steer a negative rack travel", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", Src::Replace(PASSENGER_FILE, &[(TYRE_PATH, "t.tir"), ("rack_travel_mm = 70.0", "rack_travel_mm = -70.0")]))], args: &["steer", "v.toml"], code: 2, stderr: "steering.rack_travel_mm = -70: must be positive" },
    Case { name: "steer unknown hardpoint axes", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", Src::Replace(PASSENGER_FILE, &[(TYRE_PATH, "t.tir"), ("hardpoint_axes = \"lotus\"", "hardpoint_axes = \"nonsense\"")]))], args: &["steer", "v.toml"], code: 2, stderr: "unknown variant `nonsense`" },
    Case { name: "steer --ay-g 30", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", PASSENGER)], args: &["steer", "v.toml", "--ay-g", "30"], code: 2, stderr: "--ay-g 30: must be above 0 and at most 10 g" },
    Case { name: "eps --friction 0", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", PASSENGER)], args: &["eps", "v.toml", "--friction", "0"], code: 2, stderr: "--friction = 0 is out of range (0, 3]" },
    Case { name: "eps --efficiency 1.5", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", PASSENGER)], args: &["eps", "v.toml", "--efficiency", "1.5"], code: 2, stderr: "--efficiency = 1.5 is out of range (0, 1]" },
    Case { name: "eps a speed of 0.1 km/h", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", PASSENGER)], args: &["eps", "v.toml", "--speeds-kph", "0.1"], code: 2, stderr: "0.1 is not a speed above 0.5 km/h" },
    Case { name: "eps 2000 deg at the wheel", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", PASSENGER)], args: &["eps", "v.toml", "--steer-max-deg", "2000"], code: 2, stderr: "--steer-max-deg = 2000 is out of range (0, 1080]" },
    // ---- design of experiments files
    Case { name: "doe a load far beyond FZMAX", files: &[("t.tir", Src::Copy(FSAE)), ("d.toml", Src::Replace(DOE, &[(DOE_TYRE, "t.tir"), ("load_n = 1112.0", "load_n = 1112000.0")]))], args: &["doe", "d.toml"], code: 2, stderr: "load_n 1112000 N leaves the range of the tyre's file (100 to 2500 N) by more than its width" },
    Case { name: "doe a load a little above FZMAX", files: &[("t.tir", Src::Copy(FSAE)), ("d.toml", Src::Replace(DOE, &[(DOE_TYRE, "t.tir"), ("load_n = 1112.0", "load_n = 3000.0")]))], args: &["doe", "d.toml"], code: 0, stderr: "load_n 3000 N leaves the range of the tyre's file (100 to 2500 N): the surface is extrapolated there" },
    Case { name: "doe at standstill", files: &[("t.tir", Src::Copy(FSAE)), ("d.toml", Src::Replace(DOE, &[(DOE_TYRE, "t.tir"), ("speed_kph = 40.0", "speed_kph = 0.0")]))], args: &["doe", "d.toml"], code: 2, stderr: "speed_kph must be a speed of at least 1 km/h, got 0" },
    Case { name: "doe an unknown factor", files: &[("t.tir", Src::Copy(FSAE)), ("d.toml", Src::Replace(DOE, &[(DOE_TYRE, "t.tir"), ("name = \"camber\"", "name = \"toe\"")]))], args: &["doe", "d.toml"], code: 2, stderr: "unknown factor 'toe' (known: camber, pressure, caster, caster_trail)" },
    Case { name: "doe a factor without levels", files: &[("t.tir", Src::Copy(FSAE)), ("d.toml", Src::Replace(DOE, &[(DOE_TYRE, "t.tir"), ("levels = [0.0, 2.0, 4.0]", "levels = []")]))], args: &["doe", "d.toml"], code: 2, stderr: "factor 'camber' needs levels = [...] or range = [low, high]" },
    Case { name: "doe a factor of one level", files: &[("t.tir", Src::Copy(FSAE)), ("d.toml", Src::Replace(DOE, &[(DOE_TYRE, "t.tir"), ("levels = [0.0, 2.0, 4.0]", "levels = [2.0]")]))], args: &["doe", "d.toml"], code: 2, stderr: "factor camber: the range [2, 2] is empty" },
    Case { name: "doe an unknown response", files: &[("t.tir", Src::Copy(FSAE)), ("d.toml", Src::Replace(DOE, &[(DOE_TYRE, "t.tir"), ("response = \"peak_fy_neg\"", "response = \"grip\"")]))], args: &["doe", "d.toml"], code: 2, stderr: "unknown response 'grip'" },
    Case { name: "doe an unknown goal", files: &[("t.tir", Src::Copy(FSAE)), ("d.toml", Src::Replace(DOE, &[(DOE_TYRE, "t.tir"), ("goal = \"max\"", "goal = \"best\"")]))], args: &["doe", "d.toml"], code: 2, stderr: "goal 'best' is not max, min or target" },
    Case { name: "rig --calibrate without --to", files: &[("t.toml", Src::Copy(TRUCK))], args: &["rig", "t.toml", "--calibrate"], code: 2, stderr: "--to" },
    Case { name: "rig --calibrate with --test", files: &[("t.toml", Src::Copy(TRUCK))], args: &["rig", "t.toml", "--calibrate", "--to", "t.toml", "--test", "cornering"], code: 2, stderr: "cannot be used with" },
    Case { name: "rig --calibrate writing over its tyre", files: &[("t.toml", Src::Copy(TRUCK))], args: &["rig", "t.toml", "--calibrate", "--to", "t.toml", "-o", "t.toml"], code: 2, stderr: "t.toml" },
    Case { name: "rig without --test or --calibrate", files: &[("t.toml", Src::Copy(TRUCK))], args: &["rig", "t.toml"], code: 2, stderr: "--test" },
    Case { name: "rig --calibrate to data without sweeps", files: &[("t.toml", Src::Copy(TRUCK)), ("d.csv", Src::Text("Fz [N],alpha [deg],Fy [N]\n1000,0,0\n1000,0,0\n"))], args: &["rig", "t.toml", "--calibrate", "--to", "d.csv"], code: 2, stderr: "d.csv" },
    Case { name: "doe measured: --goal on a study file", files: &[("t.tir", Src::Copy(FSAE)), ("d.toml", Src::Replace(DOE, &[(DOE_TYRE, "t.tir")]))], args: &["doe", "d.toml", "--goal", "min"], code: 2, stderr: "--response, --goal and --target are for a CSV of measured responses" },
    Case { name: "doe measured: --goal target without --target", files: &[("m.csv", Src::Text("a,b,y\n0,0,1\n1,1,2\n2,2,3\n"))], args: &["doe", "m.csv", "--goal", "target"], code: 2, stderr: "--goal target needs --target VALUE" },
    Case { name: "doe measured: an unknown response column", files: &[("m.csv", Src::Text("a,b,y\n0,0,1\n1,1,2\n2,2,3\n"))], args: &["doe", "m.csv", "--response", "grip"], code: 2, stderr: "no column 'grip' for --response (columns: a, b, y)" },
    Case { name: "doe measured: text in a cell", files: &[("m.csv", Src::Text("a,b,y\n0,0,1\n1,one,2\n2,2,3\n"))], args: &["doe", "m.csv"], code: 2, stderr: "line 3, column 'b': 'one' is not a finite number" },
    Case { name: "doe measured: a short row", files: &[("m.csv", Src::Text("a,b,y\n0,0,1\n1,2\n2,2,3\n"))], args: &["doe", "m.csv"], code: 2, stderr: "line 3: 2 cells where the header has 3" },
    Case { name: "doe measured: a header alone", files: &[("m.csv", Src::Text("a,b,y\n"))], args: &["doe", "m.csv"], code: 2, stderr: "factor 'a' takes 0 value(s)" },
    Case { name: "doe measured: a file of nothing", files: &[("m.csv", Src::Text(""))], args: &["doe", "m.csv"], code: 2, stderr: "no header row" },
    Case { name: "doe an unknown design", files: &[("t.tir", Src::Copy(FSAE)), ("d.toml", Src::Replace(DOE, &[(DOE_TYRE, "t.tir"), ("kind = \"full-factorial\"", "kind = \"random\"")]))], args: &["doe", "d.toml"], code: 2, stderr: "design kind 'random' is not one of" },
    Case { name: "doe a slip range of 150 deg", files: &[("t.tir", Src::Copy(FSAE)), ("d.toml", Src::Replace(DOE, &[(DOE_TYRE, "t.tir"), ("alpha_max_deg = 15.0", "alpha_max_deg = 150.0")]))], args: &["doe", "d.toml"], code: 2, stderr: "alpha_max_deg must be in (0, 80)" },
    Case { name: "doe an unknown table", files: &[("t.tir", Src::Copy(FSAE)), ("d.toml", Src::Replace(DOE, &[(DOE_TYRE, "t.tir"), ("[design]", "[desin]")]))], args: &["doe", "d.toml"], code: 2, stderr: "unknown field `desin`" },
    Case { name: "doe a tyre that does not exist", files: &[("d.toml", Src::Replace(DOE, &[(DOE_TYRE, "nope.tir")]))], args: &["doe", "d.toml"], code: 2, stderr: "cannot read nope.tir" },
    // ---- physical tyres and the rig
    Case { name: "rig a negative friction", files: &[("t.toml", Src::Replace(TRUCK, &[("friction = 0.8", "friction = -0.8")]))], args: &["rig", "t.toml", "--test", "footprint"], code: 2, stderr: "friction = -0.8 must be positive" },
    Case { name: "rig a radius in mm", files: &[("t.toml", Src::Replace(TRUCK, &[("unloaded_radius_m = 0.538", "unloaded_radius_m = 538")]))], args: &["rig", "t.toml", "--test", "footprint"], code: 2, stderr: "unloaded_radius_m = 538 m is outside what a tyre has (0.1 to 2 m): mm given as m?" },
    Case { name: "rig a pressure in kPa", files: &[("t.toml", Src::Replace(TRUCK, &[("nominal_pressure_pa = 848100.0", "nominal_pressure_pa = 848.1")]))], args: &["rig", "t.toml", "--test", "footprint"], code: 2, stderr: "nominal_pressure_pa = 848.1 Pa is outside what a tyre has" },
    Case { name: "rig no elements", files: &[("t.toml", Src::Replace(TRUCK, &[("elements = 100", "elements = 0")]))], args: &["rig", "t.toml", "--test", "footprint"], code: 2, stderr: "elements = 0 must be between 4 and 10000" },
    Case { name: "rig an unknown pressure distribution", files: &[("t.toml", Src::Replace(TRUCK, &[("pressure_distribution = \"trapezoidal\"", "pressure_distribution = \"flat\"")]))], args: &["rig", "t.toml", "--test", "footprint"], code: 2, stderr: "unknown variant `flat`" },
    Case { name: "rig a damping ratio of 5", files: &[("t.toml", Src::Replace(TRUCK, &[("damping_ratio = 0.05", "damping_ratio = 5")]))], args: &["rig", "t.toml", "--test", "modal"], code: 2, stderr: "0 <= damping_ratio < 1" },
    Case { name: "rig 4000 kN", files: &[("t.toml", Src::Copy(TRUCK))], args: &["rig", "t.toml", "--test", "footprint", "--loads-kn", "4000"], code: 2, stderr: "--loads-kn: 4000 kN is more than 5 times the tyre's nominal load (40 kN): N given as kN?" },
    Case { name: "rig a pressure of 1e6 kPa", files: &[("t.toml", Src::Copy(TRUCK))], args: &["rig", "t.toml", "--test", "footprint", "--pressures-kpa", "1e6"], code: 2, stderr: "--pressures-kpa: 1000000 kPa is outside what a tyre is inflated to" },
    Case { name: "rig a zero speed", files: &[("t.toml", Src::Copy(TRUCK))], args: &["rig", "t.toml", "--test", "cornering", "--speeds-kph", "0"], code: 2, stderr: "--speeds-kph: 0 must be positive" },
    Case { name: "rig 1000 km/h", files: &[("t.toml", Src::Copy(TRUCK))], args: &["rig", "t.toml", "--test", "cornering", "--speeds-kph", "1000"], code: 2, stderr: "--speeds-kph: 1000 km/h is above 500 km/h" },
    Case { name: "rig a Magic Formula file", files: &[("t.tir", Src::Copy(TIR61))], args: &["rig", "t.tir", "--test", "cornering"], code: 2, stderr: "t.tir is a Magic Formula property file: the rig runs a physical tyre" },
    // ---- study files: checked before the first fit
    Case { name: "study of one tyre", files: &[("t.tir", Src::Copy(TIR61)), ("v.toml", PASSENGER), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"v.toml\"\n[[tyre]]\nname = \"A\"\ntir = \"t.tir\"\n"))], args: &["study", "s.toml", "--report", "rep"], code: 2, stderr: "a study compares two or more [[tyre]]s" },
    Case { name: "study a tyre of a file and data", files: &[("t.tir", Src::Copy(TIR61)), ("r.dat", Src::Copy(RUN)), ("v.toml", PASSENGER), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"v.toml\"\n[[tyre]]\nname = \"A\"\ntir = \"t.tir\"\ndata = [\"r.dat\"]\n[[tyre]]\nname = \"B\"\ntir = \"t.tir\"\n"))], args: &["study", "s.toml", "--report", "rep"], code: 2, stderr: "[[tyre]] A: give exactly one of tir = \"...\", data = [...] or synth = \"...\" (it has 2)" },
    Case { name: "study a tyre of nothing", files: &[("t.tir", Src::Copy(TIR61)), ("v.toml", PASSENGER), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"v.toml\"\n[[tyre]]\nname = \"A\"\n[[tyre]]\nname = \"B\"\ntir = \"t.tir\"\n"))], args: &["study", "s.toml", "--report", "rep"], code: 2, stderr: "(it has 0)" },
    Case { name: "study a tyre file that does not exist", files: &[("t.tir", Src::Copy(TIR61)), ("v.toml", PASSENGER), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"v.toml\"\n[[tyre]]\nname = \"A\"\ntir = \"t.tir\"\n[[tyre]]\nname = \"B\"\ntir = \"nope.tir\"\n"))], args: &["study", "s.toml", "--report", "rep"], code: 2, stderr: "nope.tir is not a file (named in the study" },
    Case { name: "study a DOE file that does not exist", files: &[("t.tir", Src::Copy(TIR61)), ("v.toml", PASSENGER), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"v.toml\"\n[[tyre]]\nname = \"A\"\ntir = \"t.tir\"\n[[tyre]]\nname = \"B\"\ntir = \"t.tir\"\n[doe]\nfile = \"nope.toml\"\n"))], args: &["study", "s.toml", "--report", "rep"], code: 2, stderr: "nope.toml is not a file" },
    Case { name: "study a vehicle that does not exist", files: &[("t.tir", Src::Copy(TIR61)), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"car.toml\"\n[[tyre]]\nname = \"A\"\ntir = \"t.tir\"\n[[tyre]]\nname = \"B\"\ntir = \"t.tir\"\n"))], args: &["study", "s.toml", "--report", "rep"], code: 2, stderr: "car.toml is not a file" },
    Case { name: "study an unknown criterion", files: &[("t.tir", Src::Copy(TIR61)), ("v.toml", PASSENGER), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"v.toml\"\n[[tyre]]\nname = \"A\"\ntir = \"t.tir\"\n[[tyre]]\nname = \"B\"\ntir = \"t.tir\"\n[selection]\nweights = { bogus = 1.0 }\n"))], args: &["study", "s.toml", "--report", "rep"], code: 2, stderr: "unknown criterion 'bogus' in [selection] weights" },
    Case { name: "study an unknown key", files: &[("t.tir", Src::Copy(TIR61)), ("v.toml", PASSENGER), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"v.toml\"\n[[tyre]]\nname = \"A\"\ntir = \"t.tir\"\nbogus = 1\n[[tyre]]\nname = \"B\"\ntir = \"t.tir\"\n"))], args: &["study", "s.toml", "--report", "rep"], code: 2, stderr: "unknown field `bogus`" },
    Case { name: "study a tyre without a name", files: &[("t.tir", Src::Copy(TIR61)), ("v.toml", PASSENGER), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"v.toml\"\n[[tyre]]\nname = \" \"\ntir = \"t.tir\"\n[[tyre]]\nname = \"B\"\ntir = \"t.tir\"\n"))], args: &["study", "s.toml", "--report", "rep"], code: 2, stderr: "a [[tyre]] has an empty name" },
    Case { name: "study a negative steering-wheel angle", files: &[("t.tir", Src::Copy(TIR61)), ("v.toml", PASSENGER), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"v.toml\"\n[[tyre]]\nname = \"A\"\ntir = \"t.tir\"\n[[tyre]]\nname = \"B\"\ntir = \"t.tir\"\n[eps]\nsteer_max_deg = -5.0\n"))], args: &["study", "s.toml", "--report", "rep"], code: 2, stderr: "[eps] steer_max_deg = -5 must be positive" },
    Case { name: "study a choice far outside the tyres' loads", files: &[("t.tir", Src::Copy(CHRONO)), ("v.toml", PASSENGER), ("s.toml", Src::Text("name = \"x\"\nvehicle = \"v.toml\"\n[[tyre]]\nname = \"A\"\ntir = \"t.tir\"\n[[tyre]]\nname = \"B\"\ntir = \"t.tir\"\n[selection]\nload_n = 1e7\n"))], args: &["study", "s.toml", "--report", "rep"], code: 0, stderr: "tyre A: the choice's load 10000000 N lies far outside its FZMIN..FZMAX" },
];

fn make(dir: &Path, files: &[(&str, Src)]) -> Vec<(PathBuf, Vec<u8>)> {
    let mut made = Vec::new();
    for (name, src) in files {
        let p = dir.join(name);
        if let Some(parent) = p.parent() {
            std::fs::create_dir_all(parent).expect("folder");
        }
        let bytes = match src {
            Src::Copy(f) => std::fs::read(root().join(f)).expect("fixture"),
            Src::Without(f, keys) => {
                let text = std::fs::read_to_string(root().join(f)).expect("fixture");
                text.lines()
                    .filter(|l| !keys.iter().any(|k| l.trim_start().starts_with(k)))
                    .map(|l| format!("{l}\n"))
                    .collect::<String>()
                    .into_bytes()
            }
            Src::Plus(f, after, line) => {
                let text = std::fs::read_to_string(root().join(f)).expect("fixture");
                let mut out = String::new();
                for l in text.lines() {
                    out.push_str(l);
                    out.push('\n');
                    if l.trim_start().starts_with(after) {
                        out.push_str(line);
                        out.push('\n');
                    }
                }
                out.into_bytes()
            }
            Src::Replace(f, pairs) => pairs
                .iter()
                .fold(std::fs::read_to_string(root().join(f)).expect("fixture"), |t, (from, to)| {
                    t.replace(from, to)
                })
                .into_bytes(),
            Src::Text(t) => t.as_bytes().to_vec(),
            Src::Head(f, n) => {
                let mut b = std::fs::read(root().join(f)).expect("fixture");
                b.truncate(*n);
                b
            }
            Src::Link(target) => {
                #[cfg(unix)]
                {
                    std::os::unix::fs::symlink(target, &p).expect("link");
                    continue;
                }
                #[cfg(not(unix))]
                std::fs::read(dir.join(target)).expect("target")
            }
        };
        std::fs::write(&p, &bytes).expect("write");
        made.push((p, bytes));
    }
    made
}

#[test]
fn every_case_refuses_warns_or_succeeds_as_stated_and_leaves_its_inputs_alone() {
    let base = std::env::temp_dir().join(format!("kingpin-guard-{}", std::process::id()));
    let mut failures = Vec::new();
    for (i, c) in CASES.iter().enumerate() {
        let dir = base.join(format!("{i:03}"));
        assert!(
            !c.stderr.is_empty() || c.code == 0,
            "{}: an error row must name what it expects",
            c.name
        );
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("case folder");
        let inputs = make(&dir, c.files);
        let out = kingpin().current_dir(&dir).args(c.args).output().expect("run");
        let err = String::from_utf8_lossy(&out.stderr);
        // a report command (tir check) says what it finds on standard output
        let said = format!("{err}{}", String::from_utf8_lossy(&out.stdout));
        let code = out.status.code().unwrap_or(-1);
        if code != c.code || !said.contains(c.stderr) || err.contains("panicked") {
            failures.push(format!("{}: exit {code} (want {}), stderr: {err}", c.name, c.code));
        }
        for (p, bytes) in &inputs {
            if std::fs::read(p).ok().as_ref() != Some(bytes) {
                failures.push(format!("{}: input {} changed", c.name, p.display()));
            }
        }
    }
    let _ = std::fs::remove_dir_all(&base);
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        CASES.len(),
        failures.join("\n")
    );
}

#[test]
fn output_into_a_closed_pipe_ends_quietly() {
    use std::io::Read;
    use std::process::{Command, Stdio};
    let bin = assert_cmd::cargo::cargo_bin("kingpin");
    let fixture = root().join(RUN);
    let f = fixture.display().to_string();
    let car = root().join("examples/vehicles/passenger.toml").display().to_string();
    let tir = root().join(TIR61).display().to_string();
    let sweep = root().join(SWEEP).display().to_string();
    // outputs larger than a pipe's buffer (64 KiB), so that writing meets the closed pipe
    let mut inspect = vec!["inspect".to_string(), "--json".to_string()];
    inspect.extend(std::iter::repeat_n(f, 12));
    for args in [
        inspect,
        ["steer", &car, "--json", "--loads", "--speed-kph", "40"].map(String::from).to_vec(),
        ["eps", &car, "--json"].map(String::from).to_vec(),
        vec!["eval".into(), tir.clone(), "-i".into(), sweep.clone(), "--json".into()],
    ] {
        let mut child = Command::new(&bin)
            .args(&args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("spawn");
        // read a few bytes, then close the pipe as `| head -c 10` would
        let mut first = [0u8; 10];
        let mut stdout = child.stdout.take().expect("stdout");
        let _ = stdout.read(&mut first);
        drop(stdout);
        let out = child.wait_with_output().expect("wait");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert!(out.status.success(), "{args:?}: {:?} {err}", out.status);
    }
}

#[test]
fn help_cites_the_papers_not_the_seed_documents() {
    let commands = [
        "eval", "tir", "inspect", "convert", "synth", "fit", "analyze", "compare", "doe", "steer", "eps", "rig", "study",
    ];
    let mut said = Vec::new();
    for c in commands.iter().map(|c| vec![*c]).chain([vec![]]) {
        let out = kingpin().args(&c).arg("--help").output().expect("run");
        let text = String::from_utf8_lossy(&out.stdout).to_lowercase();
        assert!(text.contains("usage: kingpin"), "{c:?}: {text}");
        for (n, line) in text.lines().enumerate() {
            if line.contains("seed 00") || line.contains("seed's") || line.contains("the seed") {
                said.push(format!("kingpin {} --help line {}: {line}", c.join(" "), n + 1));
            }
        }
    }
    assert!(said.is_empty(), "{}", said.join("\n"));
}
