//! Every reference property file loads, converts and round-trips; errors name file, line, key.

use kingpin_mf::{check::check, MagicFormula, MfOptions, MfVersion, TirError};
use kingpin_tire::OperatingPoint;
use std::path::PathBuf;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/tir")
}

fn all() -> Vec<(String, MagicFormula)> {
    let mut v: Vec<_> = std::fs::read_dir(dir())
        .expect("fixture dir")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "tir"))
        .map(|p| {
            let name = p.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
            let mf = MagicFormula::from_file(&p).unwrap_or_else(|e| panic!("{name}: {e}"));
            (name, mf)
        })
        .collect();
    v.sort_by(|a, b| a.0.cmp(&b.0));
    v
}

#[test]
fn every_fixture_loads_with_the_right_version() {
    let files = all();
    assert_eq!(files.len(), 14);
    for (name, mf) in &files {
        let expect = if name.contains("MagicFormula62") {
            MfVersion::Mf62
        } else if name.contains("chrono") || name.contains("MagicFormula52") {
            MfVersion::Mf52
        } else {
            MfVersion::Mf61
        };
        assert_eq!(mf.version, expect, "{name}");
        assert!(mf.params.FNOMIN > 0.0, "{name}");
    }
}

#[test]
fn quirks_are_handled() {
    let get = |n: &str| MagicFormula::from_file(dir().join(n)).expect("loads");
    // MASS in [UNITS] is a unit, in [INERTIA] a number.
    let mf61 = get("simscape__MagicFormula61_Paramerters.tir");
    assert_eq!(mf61.params.MASS, 10.0);
    assert_eq!(mf61.params.FNOMIN, 6752.0);
    assert_eq!(mf61.params.Q_FCX, -0.13);
    assert_eq!(mf61.string("TYRESIDE"), Some("RIGHT"));
    // Duplicated [DEFLECTION_LOAD_CURVE] is kept twice and reported.
    let c60 = get("chrono__335_65R22_5_G275MSA_60psi.tir");
    assert_eq!(c60.extra_blocks.iter().filter(|b| b.name == "DEFLECTION_LOAD_CURVE").count(), 2);
    assert!(c60.warnings.iter().any(|w| w.contains("[DEFLECTION_LOAD_CURVE] appears again")));
    // 3-digit exponents, empty strings in a proprietary block.
    let c40 = get("chrono__335_65R22_5_G275MSA_40psi.tir");
    assert_eq!(c40.params.VERTICAL_STIFFNESS, 406520.0);
    assert!(c40.extra_entries.iter().any(|(b, e)| b == "GOODYEAR" && e.key == "TEST_NUMBER"));
    // A string key that lands in [ALIGNING_COEFFICIENTS] is kept, not fatal.
    let hm = get("chrono__HMMWV_pacejka.tir");
    assert!(hm
        .extra_entries
        .iter()
        .any(|(b, e)| b == "ALIGNING_COEFFICIENTS" && e.key == "CONTACT_MODEL"));
    // IP / IP_NOM aliases.
    let bus = get("chrono__CityBus_Pac02Tire.tir");
    assert_eq!(bus.params.INFLPRES, 800000.0);
    assert_eq!(bus.params.NOMPRES, 800000.0);
    // Indented [UNITS] keys, capital 'Newton', keys outside their usual block.
    let ext = get("externdata__sample.tir");
    assert_eq!(ext.params.NOMPRES, 200000.0);
    assert!(ext.present.contains(&"Q_RE0"));
}

#[test]
fn write_then_read_gives_identical_parameters() {
    for (name, mf) in all() {
        let text = mf.to_tir();
        let back = MagicFormula::from_tir_str(&text).unwrap_or_else(|e| panic!("{name}: {e}\n{text}"));
        assert_eq!(back.params, mf.params, "{name}");
        assert_eq!(back.version, mf.version, "{name}");
        let names = |m: &MagicFormula| m.extra_blocks.iter().map(|b| b.name.clone()).collect::<Vec<_>>();
        assert_eq!(names(&back), names(&mf), "{name}: unknown blocks survive");
        for (b, e) in &mf.extra_entries {
            assert!(
                back.extra_entries
                    .iter()
                    .any(|(b2, e2)| b2 == b && e2.key == e.key && e2.value == e.value),
                "{name}: lost [{b}] {}",
                e.key
            );
        }
        // and a second round is stable text
        assert_eq!(MagicFormula::from_tir_str(&back.to_tir()).expect("again").params, mf.params);
    }
}

#[test]
fn units_are_converted_to_si() {
    let text = "[UNITS]\nLENGTH = 'mm'\nFORCE = 'kN'\nANGLE = 'deg'\nMASS = 'lbm'\nTIME = 'second'\n[MODEL]\nFITTYP = 61\nLONGVL = 16000\n\
                [DIMENSION]\nUNLOADED_RADIUS = 300\n[VERTICAL]\nFNOMIN = 4\nVERTICAL_STIFFNESS = 0.2\n[INERTIA]\nMASS = 10\n\
                [OPERATING_CONDITIONS]\nNOMPRES = 0.00022\n[SLIP_ANGLE_RANGE]\nALPMAX = 30\n[LATERAL_COEFFICIENTS]\nPKY1 = -20\n";
    let mf = MagicFormula::from_tir_str(text).expect("loads");
    let p = &mf.params;
    assert!((p.UNLOADED_RADIUS - 0.3).abs() < 1e-15);
    assert!((p.FNOMIN - 4000.0).abs() < 1e-9);
    assert!((p.VERTICAL_STIFFNESS - 200000.0).abs() < 1e-6); // kN/mm -> N/m
    assert!((p.NOMPRES - 220000.0).abs() < 1e-6); // kN/mm^2 -> Pa
    assert!((p.LONGVL - 16.0).abs() < 1e-12); // mm/s -> m/s
    assert!((p.ALPMAX - 30f64.to_radians()).abs() < 1e-15);
    assert!((p.MASS - 4.5359237).abs() < 1e-12);
    assert_eq!(p.PKY1, -20.0); // coefficients are dimensionless
                               // Written back in SI
    let back = MagicFormula::from_tir_str(&mf.to_tir()).expect("again");
    assert_eq!(back.params, mf.params);
}

#[test]
fn bad_values_name_file_line_and_key() {
    // a blank value (as other tools write what they did not fit) is absent, with a warning that
    // names the line; the commands that evaluate a tyre then refuse a core key defaulted
    let mf = MagicFormula::from_tir_str("[MODEL]\nFITTYP = 61\n[VERTICAL]\nFNOMIN =\n").expect("blank is absent");
    assert!(mf.defaulted.contains(&"FNOMIN"));
    assert!(
        mf.warnings
            .iter()
            .any(|w| w == "line 4: FNOMIN has no value; treated as absent (the default 4000 is used)"),
        "{:?}",
        mf.warnings
    );
    // text in a key the steady-state model does not use is noted; in a coefficient it is an error
    let mf = MagicFormula::from_tir_str("[MODEL]\nFITTYP = 61\n[INERTIA]\nMASS = kg\n").expect("unused key");
    assert!(
        mf.warnings.iter().any(|w| w.starts_with("line 4: MASS = kg is not a number")),
        "{:?}",
        mf.warnings
    );
    let e = MagicFormula::from_tir_str("[MODEL]\nFITTYP = 61\n[VERTICAL]\nFNOMIN = 'heavy'\n").expect_err("text");
    assert!(matches!(&e, TirError::NotNumeric { line: 4, .. }), "{e}");
    let e = MagicFormula::from_tir_str("[UNITS]\nFORCE = 'stone'\n[MODEL]\nFITTYP = 61\n").expect_err("unit");
    assert!(e.to_string().contains("'stone'"), "{e}");
    let path = dir().join("does_not_exist.tir");
    let e = MagicFormula::from_file(&path).expect_err("missing");
    assert!(e.to_string().contains("does_not_exist.tir"));
}

#[test]
fn version_detection() {
    for (code, v) in [
        (5, MfVersion::Mf52),
        (6, MfVersion::Mf52),
        (21, MfVersion::Mf52),
        (52, MfVersion::Mf52),
        (60, MfVersion::Mf61),
        (61, MfVersion::Mf61),
        (62, MfVersion::Mf62),
    ] {
        let mf = MagicFormula::from_tir_str(&format!("[MODEL]\nFITTYP = {code}\n")).expect("loads");
        assert_eq!(mf.version, v, "FITTYP {code}");
    }
    let mf = MagicFormula::from_tir_str("[MODEL]\nPROPERTY_FILE_FORMAT = 'PAC2002'\n").expect("loads");
    assert_eq!(mf.version, MfVersion::Mf52);
    let mf = MagicFormula::from_tir_str("[MODEL]\nPROPERTY_FILE_FORMAT = 'MF_62'\n").expect("loads");
    assert_eq!(mf.version, MfVersion::Mf62);
    let e = MagicFormula::from_tir_str("[MODEL]\nFITTYP = 7\n").expect_err("rejected");
    assert!(e.to_string().contains("FITTYP = 7"), "{e}");
    let e = MagicFormula::from_tir_str("[MODEL]\nPROPERTY_FILE_FORMAT = 'USER'\n").expect_err("rejected");
    assert!(e.to_string().contains("cannot tell"), "{e}");
}

#[test]
fn nan_input_is_an_error_naming_the_row() {
    let mf = MagicFormula::from_file(dir().join("simscape__MagicFormula61_Paramerters.tir")).expect("loads");
    let mut pts = vec![OperatingPoint::new(5000.0, 10.0); 5];
    pts[3].alpha = f64::NAN;
    let mut out = vec![Default::default(); 5];
    let e = mf.evaluate_batch(&pts, &MfOptions::default(), &mut out).expect_err("nan");
    assert_eq!(e.to_string(), "row 4, column alpha: NaN is not a finite number");
}

/// A small deterministic generator (xorshift64*), so that the test needs no seed file.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545F4914F6CDD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

#[test]
fn outputs_are_finite_over_random_points_with_limits_on() {
    let o = MfOptions::default();
    let mut n_files = 0;
    for (name, mf) in all() {
        if !check(&mf).usable() {
            continue; // Model_Unstable: reported unusable, not evaluated
        }
        n_files += 1;
        let m = &mf.params;
        let mut rng = Rng(0x9E3779B97F4A7C15);
        for i in 0..100_000 {
            let mut op = OperatingPoint {
                fz: rng.range(0.0, 1.5 * m.FZMAX.max(m.FNOMIN)),
                kappa: rng.range(-1.0, 1.0),
                alpha: rng.range(-1.55, 1.55),
                gamma: rng.range(-0.2, 0.2),
                phit: 0.0,
                vx: rng.range(-5.0, 40.0),
                p: 0.0,
            };
            match i % 8 {
                0 => op.fz = 0.0,
                1 => op.vx = 0.0,
                2 => op.kappa = -1.0,
                3 => op.alpha = std::f64::consts::FRAC_PI_2 - 1e-9,
                4 => op.fz = 2.0 * m.FZMAX,
                _ => {}
            }
            let out = mf.evaluate(&op, &o).expect("finite input");
            for (k, v) in kingpin_tire::OUTPUT_NAMES.iter().zip(out.to_array()) {
                assert!(v.is_finite(), "{name}: {k} = {v} at {op:?}");
            }
        }
    }
    assert!(n_files >= 13);
}

/// A blank INFLPRES (magic-formula-tyre-library writes it so, with NOMPRES = 97000) was the
/// Magic Formula's 220 kPa: every pressure term then moved the tyre 127 % off its own pressure.
/// The tyre's own pressure stands in, said in a warning of its own, first; several blank keys are
/// one line listing them; an unstated range or nominal value is named among those that change
/// results.
#[test]
fn a_blank_inflation_pressure_is_the_nominal_one() {
    let text = std::fs::read_to_string(dir().join("simscape__FSAE_Defaults.tir")).expect("fixture");
    let edited: String = text
        .lines()
        .map(|l| {
            if l.starts_with("INFLPRES") {
                "INFLPRES = ".to_string()
            } else if l.starts_with("NOMPRES") {
                "NOMPRES = 97000".to_string()
            } else if l.starts_with("PDX3 ") || l.starts_with("PKY6 ") || l.starts_with("ALPMAX ") {
                format!("{} = ", l.split_whitespace().next().unwrap_or_default())
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let mf = MagicFormula::from_tir_str(&edited).expect("reads");
    assert_eq!(mf.params.INFLPRES, 97000.0);
    assert_eq!(mf.params.NOMPRES, 97000.0);
    let first = &mf.warnings[0];
    assert!(
        first.starts_with("operating conditions the file does not state:"),
        "{:?}",
        mf.warnings
    );
    assert!(first.contains("INFLPRES = NOMPRES = 97000 Pa"), "{first}");
    assert!(first.contains("ALPMAX = "), "ALPMAX, defaulted, changes results: {first}");
    let blanks: Vec<&String> = mf.warnings.iter().filter(|w| w.contains("no value")).collect();
    assert_eq!(blanks.len(), 1, "one line for the blank keys: {:?}", mf.warnings);
    assert!(blanks[0].starts_with("4 keys have no value"), "{}", blanks[0]);
    for k in ["INFLPRES (line", "PDX3 (line", "PKY6 (line", "ALPMAX (line"] {
        assert!(blanks[0].contains(k), "{k}: {}", blanks[0]);
    }
    // at its own pressure the tyre is the one the file describes at NOMPRES: the same forces as
    // with both pressures given
    let both = MagicFormula::from_tir_str(&edited.replace("INFLPRES = \n", "INFLPRES = 97000\n")).expect("reads");
    let op = OperatingPoint {
        alpha: 0.1,
        kappa: 0.05,
        ..OperatingPoint::new(1000.0, 11.0)
    };
    let (a, b) = (
        mf.evaluate(&op, &MfOptions::default()).expect("eval"),
        both.evaluate(&op, &MfOptions::default()).expect("eval"),
    );
    assert_eq!((a.fx, a.fy, a.mz), (b.fx, b.fy, b.mz));
    // a file that states both says nothing of pressures; MF 5.2 has no pressure to state
    assert!(!both.warnings.iter().any(|w| w.contains("INFLPRES")), "{:?}", both.warnings);
}
