//! The `kingpin` binary: exit codes, messages, formats (insta snapshots of help and errors).

mod common;

use common::{kingpin, root, tir};

#[test]
fn eval_matches_mfeval_reference_rows_through_the_cli() {
    // MF 5.2 reference, mode 111: feed the first rows' inputs, compare Fy and Mz.
    let text = std::fs::read_to_string(root().join("tests/fixtures/mfeval/MagicFormula52_Parameters_mode111.csv")).expect("csv");
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .take(20)
        .map(|l| l.split(',').map(|s| s.parse().unwrap_or(f64::NAN)).collect())
        .collect();
    let mut input = String::from("Fz,kappa,alpha,gamma,phit,Vx,P\n");
    for r in &rows {
        input.push_str(&format!("{},{},{},{},0,{},{}\n", r[2], r[6], r[7], r[8], r[10], r[11]));
    }
    let out = kingpin()
        .args(["eval", &tir("simscape__MagicFormula52_Paramerters.tir"), "-i", "-"])
        .write_stdin(input)
        .assert()
        .success();
    let stdout = String::from_utf8(out.get_output().stdout.clone()).expect("utf8");
    let mut lines = stdout.lines();
    assert_eq!(
        lines.next(),
        Some("Fx,Fy,Fz,Mx,My,Mz,kappa,alpha,gamma,phit,Vx,P,Re,rho,2a,t,mux,muy,omega,Rl,2b,Mzr,Cx,Cy,Cz,Kya,sigmax,sigmay,iKya,Kxk")
    );
    for (line, r) in lines.zip(&rows) {
        let v: Vec<f64> = line.split(',').map(|s| s.parse().expect("number")).collect();
        assert_eq!(v.len(), 30);
        for c in [0, 1, 3, 5] {
            assert!(
                (v[c] - r[c]).abs() <= 1e-9 * r[c].abs().max(9.4166),
                "col {c}: {} vs {}",
                v[c],
                r[c]
            );
        }
    }
}

#[test]
fn eval_without_phit_and_pressure_columns_and_json() {
    let input = "Fz,kappa,alpha,gamma,Vx\n4000,0,0.05,0,16.6\n";
    let out = kingpin()
        .args(["eval", &tir("simscape__MagicFormula61_Paramerters.tir"), "-i", "-", "--json"])
        .write_stdin(input)
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).expect("json");
    assert_eq!(v[0]["P"], serde_json::json!(260000.0));
    assert_eq!(v[0]["phit"], serde_json::json!(0.0));
    assert!(v[0]["Fy"].as_f64().expect("Fy") < 0.0);
}

#[test]
fn eval_writes_a_file_and_use_mode_is_accepted() {
    let dir = std::env::temp_dir().join(format!("kingpin-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp");
    let out = dir.join("out.csv");
    kingpin()
        .args([
            "eval",
            &tir("simscape__MagicFormula62_Paramerters.tir"),
            "--input",
            "examples/sweep.csv",
            "--output",
            &out.display().to_string(),
            "--use-mode",
            "112",
        ])
        .assert()
        .success();
    let text = std::fs::read_to_string(&out).expect("written");
    assert_eq!(text.lines().count(), 1 + 3 * 31 + 41);
}

/// Run `kingpin eval` on the MF 6.1 sample with `input` on stdin and `extra` arguments; expect
/// exit status 2 and return standard error.
fn eval_fails(input: &str, extra: &[&str]) -> String {
    let t = tir("simscape__MagicFormula61_Paramerters.tir");
    let mut args = vec!["eval", t.as_str(), "-i", "-"];
    args.extend_from_slice(extra);
    let out = kingpin().args(&args).write_stdin(input.to_string()).assert().code(2);
    String::from_utf8(out.get_output().stderr.clone()).expect("utf8")
}

#[test]
fn bad_input_names_row_and_column() {
    let err = eval_fails("Fz,kappa,alpha,gamma,phit,Vx\n4000,0,0.05,0,0,16.6\n4000,0,abc,0,0,16.6\n", &[]);
    insta::assert_snapshot!("bad_number", err);
    let err = eval_fails("Fz,kappa,alpha,gamma,phit,Vx\n4000,0,NaN,0,0,16.6\n", &[]);
    assert!(err.contains("row 1, column alpha"), "{err}");
    let err = eval_fails("Fz,alpha\n1,2\n", &[]);
    assert!(err.contains("column kappa is missing"), "{err}");
    let err = eval_fails("Fz,kappa,alpha,gamma,Vx\n", &["--use-mode", "131"]);
    assert!(err.contains("useMode 131 is not valid"), "{err}");
    let out = kingpin().args(["eval", "nope.tir", "-i", "-"]).write_stdin("").assert().code(2);
    let err = String::from_utf8(out.get_output().stderr.clone()).expect("utf8");
    assert!(err.contains("cannot read nope.tir"), "{err}");
}

#[test]
fn tir_check_exit_codes() {
    let out = kingpin()
        .args(["tir", "check", &tir("simscape__Model_Unstable.tir")])
        .assert()
        .code(1);
    let text = String::from_utf8(out.get_output().stdout.clone()).expect("utf8");
    assert!(text.contains("UNUSABLE"), "{text}");
    assert!(text.contains("error: WIDTH = 0 must be positive"), "{text}");
    for f in [
        "simscape__MagicFormula52_Paramerters.tir",
        "simscape__MagicFormula61_Paramerters.tir",
        "simscape__MagicFormula62_Paramerters.tir",
    ] {
        kingpin().args(["tir", "check", &tir(f)]).assert().success();
    }
    let out = kingpin()
        .args(["tir", "check", &tir("simscape__Model_Unstable.tir"), "--json"])
        .assert()
        .code(1);
    let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).expect("json");
    assert_eq!(v["usable"], serde_json::json!(false));
}

#[test]
fn tir_show_and_convert() {
    let out = kingpin()
        .args(["tir", "show", &tir("simscape__MagicFormula61_Paramerters.tir"), "--json"])
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).expect("json");
    assert_eq!(v["version"], serde_json::json!("MF 6.1"));
    assert_eq!(v["nominal_load_N"], serde_json::json!(6752.0));
    assert!(v["peak_Fy_at_nominal_N"].as_f64().expect("peak") > 6000.0);
    let out = kingpin()
        .args(["tir", "convert", &tir("chrono__HMMWV_pacejka.tir"), "-o", "-"])
        .assert()
        .success();
    let text = String::from_utf8(out.get_output().stdout.clone()).expect("utf8");
    assert!(text.contains("[UNITS]") && text.contains("FNOMIN"), "{text}");
}

#[test]
fn help_has_examples() {
    for args in [
        vec!["eval", "--help"],
        vec!["tir", "show", "--help"],
        vec!["tir", "check", "--help"],
        vec!["tir", "convert", "--help"],
        vec!["inspect", "--help"],
        vec!["convert", "--help"],
        vec!["fit", "--help"],
        vec!["synth", "--help"],
        vec!["analyze", "--help"],
        vec!["compare", "--help"],
        vec!["doe", "--help"],
        vec!["steer", "--help"],
        vec!["eps", "--help"],
        vec!["rig", "--help"],
        vec!["study", "--help"],
    ] {
        let out = kingpin().args(&args).assert().success();
        let text = String::from_utf8(out.get_output().stdout.clone()).expect("utf8");
        assert!(text.contains("Example:") || text.contains("Examples:"), "{args:?}");
        // no line beyond the help's width, and no prose line broken short by hand before clap's
        // own wrapping (a short line whose paragraph goes on)
        let lines: Vec<&str> = text.lines().collect();
        for (i, l) in lines.iter().enumerate() {
            assert!(
                l.chars().count() <= 100,
                "{args:?}: a line of {} characters: {l}",
                l.chars().count()
            );
            if let Some(next) = lines.get(i + 1) {
                let prose = |s: &str| !s.is_empty() && !s.starts_with(' ');
                assert!(
                    !(prose(l) && prose(next) && l.chars().count() < 60 && !l.ends_with(':')),
                    "{args:?}: an odd hard wrap after '{l}'"
                );
            }
        }
        // each help text is a snapshot: a changed option or example shows up in review
        let name = format!("help_{}", args[..args.len() - 1].join("_"));
        insta::assert_snapshot!(name, text);
    }
    let out = kingpin().args(["eval", "--help"]).assert().success();
    insta::assert_snapshot!("eval_help", String::from_utf8(out.get_output().stdout.clone()).expect("utf8"));
    let out = kingpin().arg("--help").assert().success();
    insta::assert_snapshot!("help_top", String::from_utf8(out.get_output().stdout.clone()).expect("utf8"));
}

#[test]
fn synth_inspect_convert_chain() {
    let dir = std::env::temp_dir().join(format!("kingpin-cli-data-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp");
    let dat = dir.join("v.dat").display().to_string();
    kingpin()
        .args([
            "synth",
            &tir("simscape__FSAE_Defaults.tir"),
            "-o",
            &dat,
            "--loads",
            "300,700,1100",
            "--pressures-kpa",
            "70,85",
            "--inclinations-deg",
            "0,3",
        ])
        .assert()
        .success();
    let out = kingpin().args(["inspect", &dat, "--json"]).assert().success();
    let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).expect("json");
    assert_eq!(v["convention"], "sae");
    for key in ["samples", "duration_s", "channels", "conditions", "segments"] {
        assert!(!v[key].is_null(), "{key}");
    }
    let loads: Vec<f64> = v["conditions"]["load_n"]
        .as_array()
        .expect("loads")
        .iter()
        .map(|x| x.as_f64().expect("n"))
        .collect();
    assert_eq!(loads.len(), 3);
    assert!((loads[1] - 700.0).abs() < 14.0, "{loads:?}");
    let segs = v["segments"].as_array().expect("segments");
    assert_eq!(segs.len(), 3 + 12 + 1);
    assert_eq!(segs[0]["kind"], "warmup");
    assert_eq!(segs[3]["kind"], "sweep");
    assert_eq!(segs[15]["kind"], "repeat");
    assert_eq!(segs[4]["swept"], "slip_angle");
    assert!(segs[4]["slip_ratio"].as_f64().is_some());
    let seg_keys: Vec<&str> = segs[0].as_object().expect("obj").keys().map(|k| k.as_str()).collect();
    insta::assert_snapshot!("inspect_segment_keys", seg_keys.join(","));
    // convert to TYDEX and CSV and inspect again: same segment table
    for ext in ["tdx", "csv"] {
        let p = dir.join(format!("v.{ext}")).display().to_string();
        kingpin().args(["convert", &dat, "-o", &p]).assert().success();
        let out = kingpin().args(["inspect", &p, "--json"]).assert().success();
        let w: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).expect("json");
        assert_eq!(w["segments"], v["segments"], "{ext}");
    }
    // .mat round trip through the CLI, and CSV units from the command line
    let mat = dir.join("v.mat").display().to_string();
    kingpin().args(["convert", &dat, "-o", &mat]).assert().success();
    let out = kingpin().args(["inspect", &mat, "--json"]).assert().success();
    let w: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).expect("json");
    assert_eq!(w["segments"], v["segments"]);
    let plain = dir.join("plain.csv");
    std::fs::write(&plain, "ET,SA,FZ\n0,1,1000\n0.02,2,1001\n").expect("write");
    let out = kingpin()
        .args(["inspect", &plain.display().to_string(), "--json", "--units", "s,deg,N"])
        .assert()
        .success();
    let w: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).expect("json");
    assert_eq!(w["channels"][1]["unit"], "rad");
    kingpin().args(["inspect", &plain.display().to_string()]).assert().code(2);
    // bad input
    let out = kingpin().args(["inspect", "missing.dat"]).assert().code(2);
    assert!(String::from_utf8_lossy(&out.get_output().stderr).contains("missing.dat"));
    let bad = dir.join("bad.dat");
    std::fs::write(&bad, "t\nET\tFZ\nsec\tN\n0\t1\n1\n").expect("write");
    let out = kingpin().args(["inspect", &bad.display().to_string()]).assert().code(2);
    assert!(String::from_utf8_lossy(&out.get_output().stderr).contains("bad.dat:5: 1 fields, expected 2"));
}

#[test]
fn fit_writes_a_usable_tir_from_virtual_data() {
    let dir = std::env::temp_dir().join(format!("kingpin-cli-fit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp");
    let corner = dir.join("c.dat").display().to_string();
    let brake = dir.join("b.dat").display().to_string();
    let truth = tir("simscape__MagicFormula61_Paramerters.tir");
    kingpin()
        .args([
            "synth",
            &truth,
            "-o",
            &corner,
            "--loads",
            "3000,6000,9000",
            "--inclinations-deg",
            "0,3",
            "--pressures-kpa",
            "260",
        ])
        .assert()
        .success();
    kingpin()
        .args([
            "synth",
            &truth,
            "-o",
            &brake,
            "--protocol",
            "drive-brake",
            "--loads",
            "3000,6000,9000",
            "--inclinations-deg",
            "0",
            "--pressures-kpa",
            "260",
            "--slip-angles-deg",
            "0",
        ])
        .assert()
        .success();
    let out = dir.join("fit.tir").display().to_string();
    let json = dir.join("fit.json").display().to_string();
    kingpin()
        .args([
            "fit",
            &corner,
            &brake,
            "-o",
            &out,
            "--unloaded-radius",
            "0.3936",
            "--json",
            &json,
            "--report",
            &dir.join("fit-report").display().to_string(),
        ])
        .assert()
        .success();
    // the fit report: data against model per family, residuals, stage and condition tables
    let page = std::fs::read_to_string(dir.join("fit-report/index.html")).expect("fit report");
    for needle in [
        "fy0: data and model",
        "fy0: residuals",
        "mz0: data and model",
        "fx0: data and model",
        "Stage by stage",
        "Quality per test condition",
        "fy0 camber",
        "Coefficients after stage fy0 camber",
        "most correlated with",
    ] {
        assert!(page.contains(needle), "{needle}");
    }
    // every sweep is drawn: fy0 a chart per inclination (0 and 3 deg), each with its three
    // loads; the data files' sweeps all appear as legend entries
    assert!(page.contains("fy0: data and model at IA 0°, 260 kPa") && page.contains("fy0: data and model at IA 3°, 260 kPa"));
    let svgs: Vec<String> = std::fs::read_dir(dir.join("fit-report"))
        .expect("dir")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.to_string_lossy().contains("fy0-data-and-model") && p.extension().is_some_and(|e| e == "svg"))
        .map(|p| std::fs::read_to_string(p).expect("svg"))
        .collect();
    assert_eq!(svgs.len(), 2);
    let entries: usize = svgs.iter().map(|s| s.matches("(sweep ").count()).sum();
    let v0: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parse");
    let fy0_conditions = v0["conditions"]
        .as_array()
        .expect("conditions")
        .iter()
        .find(|c| c["family"] == "fy0")
        .expect("fy0")["conditions"]
        .as_array()
        .expect("c")
        .len();
    let inspect = kingpin().args(["inspect", &corner, "--json"]).assert().success();
    let iv: serde_json::Value = serde_json::from_slice(&inspect.get_output().stdout).expect("inspect");
    let sweeps = iv["segments"]
        .as_array()
        .expect("segments")
        .iter()
        .filter(|s| (s["kind"] == "sweep" || s["kind"] == "repeat") && s["swept"] == "slip_angle")
        .count();
    assert_eq!(entries, sweeps, "a legend entry per slip-angle sweep of the run (the repeat too)");
    assert!(entries >= fy0_conditions, "{entries} sweeps for {fy0_conditions} conditions");
    kingpin().args(["tir", "check", &out]).assert().success();
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).expect("json")).expect("parse");
    assert_eq!(v["usable"], true);
    let stages: Vec<&str> = v["stages"]
        .as_array()
        .expect("stages")
        .iter()
        .map(|s| s["report"]["name"].as_str().expect("name"))
        .collect();
    assert!(
        stages.contains(&"fy0 camber") && stages.contains(&"mz0 camber") && stages.contains(&"fx0 load"),
        "{stages:?}"
    );
    for s in v["stages"].as_array().expect("stages") {
        let name = s["report"]["name"].as_str().expect("name");
        // My at one load is nearly constant: R^2 says nothing there (its later stages count)
        if name == "my nominal" {
            continue;
        }
        let floor = if name.starts_with("mz0") || name.starts_with("my") {
            0.98
        } else {
            0.995
        };
        assert!(s["report"]["quality"]["r2"].as_f64().expect("r2") > floor, "{name}");
    }
    assert!(!std::path::Path::new(&format!("{out}.tmp")).exists());
    // per-condition quality of each family
    let conds = v["conditions"].as_array().expect("conditions");
    assert!(
        conds
            .iter()
            .any(|c| c["family"] == "fy0" && c["conditions"].as_array().is_some_and(|a| a.len() == 6)),
        "{conds:?}"
    );
    // a stage the data cannot support is an error
    kingpin().args(["fit", &corner, "-o", &out, "--stages", "fx0"]).assert().code(2);
    // held-out validation, the user's nominal load, a seed
    let out2 = dir.join("fit2.tir").display().to_string();
    let json2 = dir.join("fit2.json").display().to_string();
    let held_fit = |out: &str| {
        vec![
            "fit".to_string(),
            corner.clone(),
            "-o".into(),
            out.to_string(),
            "--stages".into(),
            "fy0".into(),
            "--holdout".into(),
            "3".into(),
            "--seed".into(),
            "5".into(),
            "--nominal-load".into(),
            "6000".into(),
        ]
    };
    kingpin().args(held_fit(&out2)).args(["--json", &json2]).assert().success();
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json2).expect("json")).expect("parse");
    let last = &v["stages"].as_array().expect("stages").last().expect("stage")["report"];
    assert!(last["holdout_samples"].as_u64().expect("n") > 0, "{last}");
    assert!(last["holdout"]["r2"].as_f64().expect("r2") > 0.99);
    // held-out quality per condition too: the held-out samples, split by condition
    let fam = &v["conditions"].as_array().expect("conditions")[0];
    let held = fam["holdout_conditions"].as_array().expect("holdout_conditions");
    assert!(!held.is_empty());
    let n: u64 = held.iter().map(|c| c["samples"].as_u64().expect("samples")).sum();
    assert_eq!(n, last["holdout_samples"].as_u64().expect("n"));
    assert!(held.iter().all(|c| c["quality"]["r2"].as_f64().expect("r2") > 0.98), "{held:?}");
    assert!(std::fs::read_to_string(&out2)
        .expect("tir")
        .lines()
        .any(|l| l.starts_with("FNOMIN") && l.contains("6000")));
    // deterministic: the same inputs and seed give the same file, byte for byte
    let out3 = dir.join("fit3.tir").display().to_string();
    kingpin().args(held_fit(&out3)).assert().success();
    assert_eq!(
        std::fs::read(&out2).expect("fit2"),
        std::fs::read(&out3).expect("fit3"),
        "two fits with the same seed differ"
    );
    for (bad, flag) in [
        ("--holdout=1", "--holdout"),
        ("--nominal-load=-3", "--nominal-load"),
        ("--nominal-pressure=0", "--nominal-pressure"),
    ] {
        let o = kingpin().args(["fit", &corner, "-o", &out2, bad]).assert().code(2);
        assert!(String::from_utf8_lossy(&o.get_output().stderr).contains(flag), "{bad}");
    }
    // --model poly: a per-sweep table with the polynomial's and the curve's slope at zero
    let table = dir.join("poly.csv");
    kingpin()
        .args([
            "fit",
            &corner,
            "-o",
            &table.display().to_string(),
            "--model",
            "poly",
            "--order",
            "7",
        ])
        .assert()
        .success();
    let text = std::fs::read_to_string(&table).expect("csv");
    let header: Vec<&str> = text.lines().next().expect("header").split(',').collect();
    assert_eq!(header.last(), Some(&"t7"));
    let col = |name: &str| header.iter().position(|h| *h == name).expect(name);
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap_or(f64::NAN)).collect())
        .collect();
    assert!(rows.len() >= 6, "{} sweeps", rows.len());
    // kind and swept in the words inspect --json uses, not Rust names
    for l in text.lines().skip(1) {
        let cells: Vec<&str> = l.split(',').collect();
        assert!(matches!(cells[col("kind")], "sweep" | "repeat"), "{l}");
        assert_eq!(cells[col("swept")], "slip_angle", "{l}");
    }
    for r in &rows {
        assert!(r[col("r2_poly")] > 0.99);
        // the two slope estimates agree in sign and within 35 %: a global polynomial through the
        // whole sweep underestimates the slope at zero (seed 001's polyfit; 15-30 % here)
        let (sp, sm) = (r[col("slope_at_zero_poly")], r[col("slope_at_zero_magic")]);
        assert!(sp * sm > 0.0 && (sp - sm).abs() <= 0.35 * sm.abs(), "{sp} vs {sm}");
    }
    kingpin()
        .args(["fit", &corner, "-o", &out2, "--model", "poly", "--order", "0"])
        .assert()
        .code(2);
    // --model mf62 writes FITTYP 62; a template of another version is refused
    kingpin()
        .args([
            "fit",
            &corner,
            "-o",
            &out2,
            "--model",
            "mf62",
            "--stages",
            "fy0",
            "--unloaded-radius",
            "0.3936",
        ])
        .assert()
        .success();
    assert!(std::fs::read_to_string(&out2)
        .expect("tir")
        .lines()
        .any(|l| l.starts_with("FITTYP") && l.contains("62")));
    // --model mf52 writes an MF 5.2 file (FITTYP 6) that evaluates as MF 5.2
    kingpin()
        .args([
            "fit",
            &corner,
            "-o",
            &out2,
            "--model",
            "mf52",
            "--stages",
            "fy0",
            "--unloaded-radius",
            "0.3936",
        ])
        .assert()
        .success();
    let t52 = std::fs::read_to_string(&out2).expect("tir");
    assert!(t52
        .lines()
        .any(|l| l.starts_with("FITTYP") && l.split('$').next().is_some_and(|v| v.trim().ends_with("= 6"))));
    assert_eq!(
        kingpin_mf::MagicFormula::from_tir_str(&t52).expect("mf52").version,
        kingpin_mf::MfVersion::Mf52
    );
    let o = kingpin()
        .args(["fit", &corner, "-o", &out2, "--model", "mf62", "--template", &truth])
        .assert()
        .code(2);
    assert!(String::from_utf8_lossy(&o.get_output().stderr).contains("--model asks for MF 6.2"));
    // rolling resistance on the drive/brake run (the virtual runs carry MY)
    let o = kingpin()
        .args(["fit", &brake, "-o", &out2, "--stages", "fx0,my"])
        .assert()
        .success();
    let err = String::from_utf8_lossy(&o.get_output().stderr).to_string();
    assert!(err.contains("my load") && err.contains("N m"), "{err}");
    // combined slip needs slip-ratio sweeps at a slip angle (this run has none)
    let o = kingpin().args(["fit", &brake, "-o", &out2, "--stages", "fx0,fx"]).assert().code(2);
    assert!(String::from_utf8_lossy(&o.get_output().stderr).contains("stage fx: no SlipRatio sweeps at a slip angle"));
    // an unknown stage is refused with the supported list
    let bad = kingpin().args(["fit", &corner, "-o", &out, "--stages", "fy0,mq"]).assert().code(2);
    assert!(String::from_utf8_lossy(&bad.get_output().stderr).contains("supported: fy0, mz0, mx, fx0, my, fx, fy"));
}

/// docs/commands.md quotes every command's `--help`; the quotes are the binary's, byte for
/// byte (`KINGPIN_UPDATE_DOCS=1` rewrites them), and no command is left out.
#[test]
fn docs_quote_the_help_of_every_command() {
    let path = root().join("docs/commands.md");
    let doc = std::fs::read_to_string(&path).expect("docs/commands.md");
    let mut out = String::new();
    let mut rest = doc.as_str();
    let mut seen = Vec::new();
    while let Some(i) = rest.find("<!-- help: ") {
        out.push_str(&rest[..i]);
        let after = &rest[i + "<!-- help: ".len()..];
        let cmd = after.split(" -->").next().expect("marker").to_string();
        let end = after.find("<!-- end help -->").expect("end marker");
        let args: Vec<&str> = cmd.split(' ').chain(["--help"]).collect();
        let help = kingpin().args(&args).assert().success();
        let text = String::from_utf8(help.get_output().stdout.clone()).expect("utf8");
        let block = format!("<!-- help: {cmd} -->\n```text\n{}\n```\n", text.trim_end_matches('\n'));
        out.push_str(&block);
        rest = &after[end..];
        seen.push(cmd);
    }
    out.push_str(rest);
    if std::env::var_os("KINGPIN_UPDATE_DOCS").is_some() {
        std::fs::write(&path, &out).expect("rewrite docs/commands.md");
    } else {
        assert!(
            out == doc,
            "docs/commands.md quotes an old --help: run KINGPIN_UPDATE_DOCS=1 cargo test -p kingpin-cli --test cli docs"
        );
    }
    for cmd in [
        "eval",
        "tir show",
        "tir check",
        "tir convert",
        "inspect",
        "convert",
        "fit",
        "synth",
        "analyze",
        "compare",
        "doe",
        "steer",
        "eps",
        "gear",
        "lap",
        "gg",
        "ymd",
        "rig",
        "study",
    ] {
        assert!(seen.iter().any(|c| c == cmd), "docs/commands.md has no `kingpin {cmd}`");
    }
    // and the top-level help names no command the page leaves out
    let top = kingpin().arg("--help").assert().success();
    let top = String::from_utf8(top.get_output().stdout.clone()).expect("utf8");
    let commands = top
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "));
    // a command's line starts at column 2; its wrapped description lines further in
    for line in commands.filter(|l| !l[2..].starts_with(' ')) {
        let name = line.split_whitespace().next().expect("name");
        if name != "help" {
            assert!(
                seen.iter().any(|c| c.split(' ').next() == Some(name)),
                "docs/commands.md leaves out `{name}`"
            );
        }
    }
}

/// docs/formats.md names every key the shipped example files use (vehicle, study, DOE and
/// physical-tyre files), so a key added to a format without its documentation fails here.
#[test]
fn docs_name_every_key_of_the_example_files() {
    let doc = std::fs::read_to_string(root().join("docs/formats.md")).expect("docs/formats.md");
    fn keys(v: &toml::Value, out: &mut Vec<String>) {
        if let Some(t) = v.as_table() {
            for (k, x) in t {
                out.push(k.clone());
                keys(x, out);
            }
        } else if let Some(a) = v.as_array() {
            for x in a {
                keys(x, out);
            }
        }
    }
    let mut missing = Vec::new();
    for f in [
        "examples/vehicles/fsae.toml",
        "examples/vehicles/passenger.toml",
        "examples/truck/vehicle.toml",
        "examples/fsae/study.toml",
        "examples/truck/study.toml",
        "examples/doe/fsae_camber_pressure.toml",
        "examples/doe/fsae_caster.toml",
        "examples/truck_315_80R22.5.toml",
    ] {
        let v: toml::Value = toml::from_str(&std::fs::read_to_string(root().join(f)).expect(f)).expect(f);
        let mut ks = Vec::new();
        keys(&v, &mut ks);
        for k in ks {
            let named = doc.contains(&format!("`{k}`"))
                || doc.contains(&format!("`[{k}]`"))
                || doc.contains(&format!("[{k}]"))
                || doc.contains(&format!("`[[{k}]]`"))
                || doc.contains(&format!(" {k},"))
                || doc.contains(&format!("{k} ="))
                || doc.contains(&format!(" {k}`"));
            if !named {
                missing.push(format!("{f}: {k}"));
            }
        }
    }
    assert!(
        missing.is_empty(),
        "keys of the examples that docs/formats.md does not name: {missing:?}"
    );
}
