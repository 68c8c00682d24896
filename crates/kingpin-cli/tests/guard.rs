//! Nothing lost, nothing silent (issue 22, the part built so far): one row per case, each run in
//! a fresh folder, with the expected outcome and every input's bytes checked unchanged after the
//! run. Rows are (name, files to make, arguments, expected exit code, text stderr must contain).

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
const PASSENGER: Src = Src::Replace("examples/vehicles/passenger.toml", &[(TYRE_PATH, "t.tir")]);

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
        // and the tyre it makes has FNOMIN 1e6 N, which tir check calls unusable: exit 1
        code: 1,
        stderr: "newtons read as kN?",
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
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("case folder");
        let inputs = make(&dir, c.files);
        let out = kingpin().current_dir(&dir).args(c.args).output().expect("run");
        let err = String::from_utf8_lossy(&out.stderr);
        let code = out.status.code().unwrap_or(-1);
        if code != c.code || !err.contains(c.stderr) || err.contains("panicked") {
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
    // outputs larger than a pipe's buffer (64 KiB), so that writing meets the closed pipe
    let mut inspect = vec!["inspect".to_string(), "--json".to_string()];
    inspect.extend(std::iter::repeat_n(f, 12));
    for args in [
        inspect,
        ["steer", &car, "--json", "--loads", "--speed-kph", "40"].map(String::from).to_vec(),
        ["eps", &car, "--json"].map(String::from).to_vec(),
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
