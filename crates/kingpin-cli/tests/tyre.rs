//! `kingpin analyze` and `kingpin compare`: numbers, ranking, report files, errors, and the
//! report rendered in headless Chromium.

use std::path::PathBuf;

mod common;

use common::{kingpin, root, tir};

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("kingpin-cli-tyre-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn json_of(args: &[&str]) -> serde_json::Value {
    let out = kingpin().args(args).assert().success();
    serde_json::from_slice(&out.get_output().stdout).expect("json")
}

#[test]
fn analyze_reports_key_numbers_per_load() {
    let f = tir("simscape__MagicFormula61_Paramerters.tir");
    let v = json_of(&["analyze", &f, "--loads", "3000,6752,9000", "--json"]);
    let loads = v["tyres"][0]["loads"].as_array().expect("loads");
    assert_eq!(loads.len(), 3);
    let num = |l: &serde_json::Value, k: &str| l[k].as_f64().unwrap_or_else(|| panic!("{k}"));
    // the same numbers as the library computes
    let mf = kingpin_mf::MagicFormula::from_file(&f).expect("tir");
    let mut spec = kingpin_analysis::characteristics::Spec::for_model(&mf);
    spec.loads = vec![3000.0, 6752.0, 9000.0];
    let ch = kingpin_analysis::characteristics::characteristics(&mf, &spec).expect("ch");
    for (l, s) in loads.iter().zip(&ch.loads) {
        assert_eq!(num(l, "fy_peak"), s.fy_peak);
        assert_eq!(num(l, "cornering_stiffness"), s.cornering_stiffness);
        assert!(num(l, "mu_y") > 0.8 && num(l, "alpha_fy_peak") > 0.0);
    }
    // the zero-slip cornering stiffness of the table is the model's |Kya| within its shift effect
    let kya = kingpin_tire::TireModel::evaluate(
        &mf,
        &kingpin_tire::OperatingPoint {
            fz: 6752.0,
            kappa: 0.0,
            alpha: 0.0,
            gamma: 0.0,
            phit: 0.0,
            vx: mf.params.LONGVL,
            p: 0.0,
        },
    )
    .expect("e")
    .kya;
    assert!((num(&loads[1], "cornering_stiffness") + kya).abs() < 0.02 * kya.abs());
    assert!(v["tyres"][0]["load_sensitivity_y"]["slope"].as_f64().expect("slope") < 0.0);
    // conditions are applied: more inclination, other camber thrust at zero slip... and a report
    let dir = tmp("analyze");
    let out = kingpin()
        .args([
            "analyze",
            &f,
            "--inclination-deg",
            "2",
            "--pressure-kpa",
            "220",
            "--report",
            dir.to_str().expect("dir"),
            "--png",
        ])
        .assert()
        .success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    assert!(text.contains("load sensitivity") && text.contains("mu_y"), "{text}");
    let html = std::fs::read_to_string(dir.join("index.html")).expect("index.html");
    for needle in [
        "Lateral force Fy against slip angle",
        "Pneumatic trail",
        "Friction ellipse",
        "inclination 2.00 deg",
        "220.0 kPa",
        "<svg",
    ] {
        assert!(html.contains(needle), "{needle}");
    }
    assert!(!html.contains("<script") && !html.contains("https://"));
    let n_svg = std::fs::read_dir(&dir)
        .expect("dir")
        .filter(|e| e.as_ref().is_ok_and(|e| e.path().extension().is_some_and(|x| x == "svg")))
        .count();
    let n_csv = std::fs::read_dir(&dir)
        .expect("dir")
        .filter(|e| e.as_ref().is_ok_and(|e| e.path().extension().is_some_and(|x| x == "csv")))
        .count();
    let n_png = std::fs::read_dir(&dir)
        .expect("dir")
        .filter(|e| e.as_ref().is_ok_and(|e| e.path().extension().is_some_and(|x| x == "png")))
        .count();
    assert!(
        n_svg >= 10 && n_svg == n_csv && n_png == n_svg,
        "{n_svg} svg, {n_csv} csv, {n_png} png"
    );
    // --png needs --report
    kingpin().args(["analyze", &f, "--png"]).assert().code(2);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn compare_ranks_by_weighted_criteria() {
    let a = tir("simscape__MagicFormula61_Paramerters.tir");
    let b = tir("chrono__mf_185_80R14.tir");
    let v = json_of(&["compare", &a, &b, "--json"]);
    let rk = v["ranking"].as_array().expect("ranking");
    assert_eq!(rk.len(), 2);
    let grip = |r: &serde_json::Value| r["values"]["grip"].as_f64().expect("grip");
    // weights only on grip: the grippier tyre first with score 1, the other its grip over
    // the first's (the scale is relative to the best, not min-max)
    let g = json_of(&[
        "compare",
        &a,
        &b,
        "--json",
        "--weights",
        "grip=1,stiffness=0,load-sensitivity=0,camber=0,progressive=0",
    ]);
    let r = g["ranking"].as_array().expect("ranking");
    assert!(grip(&r[0]) > grip(&r[1]));
    assert_eq!(r[0]["score"].as_f64(), Some(1.0));
    let second = r[1]["score"].as_f64().expect("score");
    assert!(
        (second - (1.0 - (grip(&r[0]) - grip(&r[1])) / grip(&r[0]))).abs() < 1e-12,
        "{second}"
    );
    assert_eq!(r[1]["contributions"][0]["criterion"], "grip");
    assert_eq!(r[1]["contributions"][0]["contribution"].as_f64(), Some(second));
    // a negative weight turns the order round
    let n = json_of(&[
        "compare",
        &a,
        &b,
        "--json",
        "--weights",
        "grip=-1,stiffness=0,load-sensitivity=0,camber=0,progressive=0",
    ]);
    assert_eq!(n["ranking"][0]["index"], r[1]["index"]);
    // the reference load is used
    let at = json_of(&["compare", &a, &b, "--json", "--load", "3000", "--loads", "1000,3000,5000"]);
    assert_eq!(at["reference_load_n"].as_f64(), Some(3000.0));
    // bad input: exit 2 with a message
    for (args, msg) in [
        (vec!["compare", a.as_str()], "2 values"),
        (vec!["compare", a.as_str(), b.as_str(), "--weights", "grip"], "NAME=WEIGHT"),
        (vec!["compare", a.as_str(), b.as_str(), "--weights", "speed=1"], "unknown criterion"),
        (vec!["compare", a.as_str(), b.as_str(), "--loads=-5"], "--loads"),
        (vec!["analyze", a.as_str(), "--alpha-max-deg", "0"], "--alpha-max-deg"),
        (vec!["analyze", "missing.tir"], "missing.tir"),
    ] {
        let o = kingpin().args(&args).assert().code(2);
        let err = String::from_utf8_lossy(&o.get_output().stderr).to_string();
        assert!(err.contains(msg), "{args:?}: {err}");
    }
}

/// The report opened in headless Chromium: it renders (a screenshot is written) and the console
/// stays silent. Runs where Chromium is installed; `.ci/run` installs it and sets
/// KINGPIN_REQUIRE_BROWSER so that a missing browser fails there instead of skipping.
#[test]
fn report_renders_in_headless_chromium_without_console_errors() {
    let browser = ["chromium", "chromium-browser", "google-chrome"].into_iter().find(|b| {
        std::process::Command::new(b)
            .arg("--version")
            .output()
            .is_ok_and(|o| o.status.success())
    });
    let Some(browser) = browser else {
        assert!(
            std::env::var_os("KINGPIN_REQUIRE_BROWSER").is_none(),
            "KINGPIN_REQUIRE_BROWSER is set but no Chromium found"
        );
        eprintln!("skipped: no Chromium on this machine");
        return;
    };
    let dir = tmp("browser");
    kingpin()
        .args([
            "compare",
            &tir("simscape__MagicFormula61_Paramerters.tir"),
            &tir("chrono__mf_185_80R14.tir"),
            "--report",
            dir.to_str().expect("dir"),
        ])
        .assert()
        .success();
    let artefacts = root().join("target/test-artefacts");
    std::fs::create_dir_all(&artefacts).expect("artefacts");
    let shot = artefacts.join("compare-report.png");
    let _ = std::fs::remove_file(&shot);
    let run = |page: &std::path::Path, png: &std::path::Path| {
        std::process::Command::new(browser)
            .args([
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-quic",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--enable-logging=stderr",
                "--v=0",
                "--log-level=0",
                "--window-size=1500,2200",
            ])
            .arg(format!("--user-data-dir={}", dir.join("profile").display()))
            .arg(format!("--screenshot={}", png.display()))
            .arg(format!("file://{}", page.display()))
            .output()
            .expect("chromium runs")
    };
    // the detector works: a page with a script error is caught
    let bad = dir.join("bad.html");
    std::fs::write(&bad, "<html><body><script>undefinedFunction();</script></body></html>").expect("bad page");
    let o = run(&bad, &dir.join("bad.png"));
    assert!(
        String::from_utf8_lossy(&o.stderr).contains(":CONSOLE"),
        "console messages are not captured"
    );
    let o = run(&dir.join("index.html"), &shot);
    let log = String::from_utf8_lossy(&o.stderr);
    let console: Vec<&str> = log.lines().filter(|l| l.contains(":CONSOLE")).collect();
    assert!(console.is_empty(), "console output: {console:?}");
    let png = std::fs::read(&shot).expect("screenshot written");
    assert!(png.starts_with(b"\x89PNG") && png.len() > 50_000, "{} bytes", png.len());
    eprintln!("screenshot: {}", shot.display());
    // every view an engineer expects is there
    let html = std::fs::read_to_string(dir.join("index.html")).expect("index");
    for view in [
        "Lateral force Fy against slip angle",
        "Lateral force against slip angle at several inclinations",
        "Lateral force against slip angle at several pressures",
        "Normalised lateral force Fy/Fz against slip angle",
        "Cornering stiffness against load",
        "Lateral friction coefficient against load at each pressure",
        "Aligning moment Mz against slip angle",
        "Pneumatic trail against slip angle",
        "Gough plot: aligning moment against lateral force",
        "Steering moment Mz - t_c Fy at the middle load",
        "Longitudinal force Fx against slip ratio",
        "Friction ellipse",
        "Tyres ranked: score and each criterion&#x27;s contribution",
    ] {
        assert!(html.contains(view), "the report has no view '{view}'");
    }
    // no legend entry is cut off: the page with a script that measures each legend text in
    // the browser (its right end inside its chart's drawing) and writes what it found
    let probe = r#"<script>
document.addEventListener('DOMContentLoaded', () => {
  let n = 0, cut = [];
  for (const svg of document.querySelectorAll('figure svg')) {
    const w = svg.viewBox.baseVal.width;
    for (const t of svg.querySelectorAll('text')) {
      if (parseFloat(t.getAttribute('x')) < 560) continue; // not the legend column
      n += 1;
      const b = t.getBBox();
      if (b.x + b.width > w + 0.5) cut.push(t.textContent + ' (' + (b.x + b.width).toFixed(0) + ' > ' + w + ')');
    }
  }
  const p = document.createElement('pre');
  p.id = 'legend-check';
  p.textContent = 'legend entries ' + n + '; cut: ' + (cut.length ? cut.join(' | ') : 'none');
  document.body.appendChild(p);
});
</script></body>"#;
    let checked = dir.join("legend-check.html");
    std::fs::write(&checked, html.replace("</body>", probe)).expect("probe page");
    let o = std::process::Command::new(browser)
        .args(["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run"])
        .args(["--disable-background-networking", "--disable-component-update", "--disable-sync"])
        .arg(format!("--user-data-dir={}", dir.join("profile2").display()))
        .arg("--dump-dom")
        .arg(format!("file://{}", checked.display()))
        .output()
        .expect("chromium runs");
    let dom = String::from_utf8_lossy(&o.stdout);
    let line = dom
        .split("<pre id=\"legend-check\">")
        .nth(1)
        .and_then(|r| r.split("</pre>").next())
        .unwrap_or_else(|| panic!("the probe did not run: {}", &dom[dom.len().saturating_sub(400)..]));
    assert!(line.contains("cut: none"), "{line}");
    let n: usize = line
        .split("legend entries ")
        .nth(1)
        .and_then(|r| r.split(';').next())
        .and_then(|x| x.trim().parse().ok())
        .expect("count");
    assert!(n > 50, "the probe saw only {n} legend entries");
}

#[test]
fn doe_runs_the_seed_design_and_fits_the_surface() {
    let study = root().join("examples/doe/fsae_camber_pressure.toml").display().to_string();
    let v = json_of(&["doe", &study, "--json"]);
    let runs = v["runs"].as_array().expect("runs");
    assert_eq!(runs.len(), 9);
    // seed 001 Table 2 order: inclination slowest, pressure fastest
    assert_eq!(runs[1]["factors"][0].as_f64(), Some(0.0));
    assert_eq!(runs[1]["factors"][1].as_f64(), Some(82.74));
    assert_eq!(runs[3]["factors"][0].as_f64(), Some(2.0));
    // each run's response is the library's at that set-up
    let mf = kingpin_mf::MagicFormula::from_file(root().join("tests/fixtures/ttc/truth_fsae_10in.tir")).expect("tir");
    for r in runs {
        let (g, p) = (r["factors"][0].as_f64().expect("g"), r["factors"][1].as_f64().expect("p"));
        let s = kingpin_analysis::characteristics::Setup {
            load: 1112.0,
            inclination: g.to_radians(),
            pressure: p * 1e3,
            speed: 40.0 / 3.6,
            caster_trail: 0.0,
        };
        let want = kingpin_analysis::characteristics::responses(&mf, &s, 15f64.to_radians(), 121).expect("responses");
        assert_eq!(r["responses"]["peak_fy_neg"].as_f64(), Some(want.peak_fy_neg));
    }
    let surf = v["surfaces"]
        .as_array()
        .expect("surfaces")
        .iter()
        .find(|s| s["response"] == "peak_fy_neg")
        .expect("surface");
    assert!(surf["r2"].as_f64().expect("r2") > 0.99);
    assert_eq!(surf["terms"].as_array().expect("terms").len(), 6);
    // the optimum of the surface is inside the ranges and at least as good as every run
    let best = v["objective"]["value"].as_f64().expect("value");
    let opt = v["objective"]["optimum"].as_array().expect("optimum");
    assert!(opt[0].as_f64().is_some_and(|g| (0.0..=4.0).contains(&g)));
    assert!(opt[1].as_f64().is_some_and(|p| (68.95..=96.53).contains(&p)));
    let max_run = runs
        .iter()
        .map(|r| r["responses"]["peak_fy_neg"].as_f64().expect("y"))
        .fold(f64::MIN, f64::max);
    assert!(best >= max_run - 1.0, "{best} vs {max_run}");
    // caster through the steering moment: more trail moves its peak towards the force's
    let c = json_of(&["doe", &root().join("examples/doe/fsae_caster.toml").display().to_string(), "--json"]);
    let ratios: Vec<f64> = c["runs"]
        .as_array()
        .expect("runs")
        .iter()
        .map(|r| r["responses"]["steer_peak_ratio"].as_f64().expect("ratio"))
        .collect();
    assert!(
        ratios.windows(2).all(|w| w[1] > w[0]) && ratios[0] > 0.0 && *ratios.last().expect("r") < 1.0,
        "{ratios:?}"
    );
    let t = c["objective"]["optimum"][0].as_f64().expect("trail");
    assert!(t > 0.0 && t <= 60.0);
    // a report, and bad studies
    let dir = tmp("doe");
    kingpin()
        .args(["doe", &study, "--report", dir.to_str().expect("dir")])
        .assert()
        .success();
    let html = std::fs::read_to_string(dir.join("index.html")).expect("html");
    assert!(html.contains("Decision") && html.contains("Effect of camber") && html.contains("Interaction of camber and pressure"));
    let bad = dir.join("bad.toml");
    for (text, msg) in [
        ("tyre = \"x.tir\"\nload_n = 1000\n[design]\nkind = \"full-factorial\"\n", "factor"),
        (
            &std::fs::read_to_string(&study)
                .expect("study")
                .replace("name = \"camber\"", "name = \"toe\""),
            "unknown factor 'toe'",
        ),
        (
            &std::fs::read_to_string(&study).expect("study").replace("full-factorial", "taguchi"),
            "design kind 'taguchi'",
        ),
        (
            &std::fs::read_to_string(&study)
                .expect("study")
                .replace("goal = \"max\"", "goal = \"target\""),
            "needs target",
        ),
    ] {
        let text = text.replace("../../tests", &root().join("tests").display().to_string());
        common::refuses("doe", &bad, &text, msg);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Test data analysed directly (seed 001's route: per-sweep curves, then the characteristics):
/// a virtual run of a known tyre gives that tyre's numbers back.
#[test]
fn analyze_reads_test_data_through_per_sweep_curves() {
    let truth = root().join("tests/fixtures/ttc/truth_fsae_10in.tir").display().to_string();
    let dir = tmp("data");
    std::fs::create_dir_all(&dir).expect("dir");
    let dat = dir.join("v.dat").display().to_string();
    kingpin()
        .args(["synth", &truth, "-o", &dat, "--loads", "400,800,1200", "--inclinations-deg", "0"])
        .assert()
        .success();
    let v = json_of(&["analyze", &dat, &truth, "--json"]);
    let (data, model) = (&v["tyres"][0], &v["tyres"][1]);
    assert!(data["name"]
        .as_str()
        .is_some_and(|n| n.contains("v.dat") && n.contains("Magic Formula curve")));
    let loads = data["loads"].as_array().expect("loads");
    assert_eq!(loads.len(), 3, "the measured loads");
    for (a, b) in loads.iter().zip(model["loads"].as_array().expect("loads")) {
        let rel = |k: &str| (a[k].as_f64().expect(k) - b[k].as_f64().expect(k)) / b[k].as_f64().expect(k);
        // (the basic curve is symmetric in shape; this tyre's Ey is not: a few per cent)
        assert!(rel("fy_peak").abs() < 0.03, "{a} vs {b}");
        assert!(rel("cornering_stiffness").abs() < 0.02, "{a} vs {b}");
        // one condition's curves know no camber and no moments: not numbers, not zeros
        assert!(a["camber_stiffness"].is_null() && a["mz_peak"].is_null(), "{a}");
    }
    // the polynomial route works too, and bad orders are refused
    let p = json_of(&["analyze", &dat, "--curve", "poly", "--order", "6", "--json"]);
    assert!(p["tyres"][0]["name"].as_str().is_some_and(|n| n.contains("polynomial")));
    kingpin()
        .args(["analyze", &dat, "--curve", "poly", "--order", "0"])
        .assert()
        .code(2);
    let o = kingpin().args(["analyze", &dat, "--pressure-kpa", "150"]).assert().code(2);
    assert!(String::from_utf8_lossy(&o.get_output().stderr).contains("no slip-angle sweeps at the condition"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// A property file made in SAE signs (what a tool that fitted TTC data turning only the load
/// round writes) against the same tyre in ISO-W: `compare` used to turn it into "+200 % camber
/// stiffness"; now it says the pair is mirrored and how to read it, and `--read-as` reads it
/// back so that the pair agrees. The data against its own truth is no mirrored pair; the data's
/// pieces of sweeps cut by the file's ends are no curves of the tyre (they gave a slip range of
/// 0 deg and mu_y 0.03); a peak beyond the other tyre's slip range is said.
#[test]
fn compare_says_a_mirrored_pair_and_reads_it_back() {
    let truth = root().join("tests/fixtures/ttc/truth_fsae_10in.tir").display().to_string();
    let dir = tmp("mirror");
    std::fs::create_dir_all(&dir).expect("dir");
    let other = dir.join("other.tir").display().to_string();
    std::fs::copy(&truth, &other).expect("copy");
    let warned = |v: &serde_json::Value, what: &str| {
        v["warnings"]
            .as_array()
            .expect("warnings")
            .iter()
            .filter_map(|w| w.as_str())
            .filter(|w| w.contains(what))
            .map(str::to_string)
            .collect::<Vec<_>>()
    };
    // the same tyre, one read in SAE signs: a mirrored pair
    let v = json_of(&["compare", &truth, &other, "--read-as", &format!("{other}=sae"), "--json"]);
    let m = warned(&v, "looks mirrored");
    assert_eq!(m.len(), 1, "{v}");
    assert!(m[0].contains("camber stiffness -21.6 against +21.6 N/deg"), "{}", m[0]);
    assert!(m[0].contains("Fy at zero slip") && m[0].contains("Mz at zero slip"), "{}", m[0]);
    assert!(m[0].contains(&format!("--read-as {truth}=sae")), "{}", m[0]);
    let (a, b) = (&v["tyres"][0]["loads"][3], &v["tyres"][1]["loads"][3]);
    assert!((a["camber_stiffness"].as_f64().expect("a") + b["camber_stiffness"].as_f64().expect("b")).abs() < 1e-6);
    // both read alike: no warning, the same numbers
    let v = json_of(&["compare", &truth, &other, "--json"]);
    assert!(warned(&v, "mirrored").is_empty(), "{v}");
    // bad --read-as
    for (arg, msg) in [
        ("nothing", "takes FILE=CONVENTION"),
        ("x.tir=sae", "is none of the tyres given"),
        (&*format!("{other}=upside-down"), "unknown axis convention"),
    ] {
        let o = kingpin().args(["compare", &truth, &other, "--read-as", arg]).assert().code(2);
        assert!(String::from_utf8_lossy(&o.get_output().stderr).contains(msg), "{arg}");
    }
    // the shipped data against its truth: not mirrored, the peak within 3 %
    let dat = root()
        .join("tests/fixtures/ttc/synthetic_cornering_subset.dat")
        .display()
        .to_string();
    let v = json_of(&["compare", &truth, &dat, "--json"]);
    assert!(warned(&v, "mirrored").is_empty(), "{v}");
    let at = |i: usize| v["tyres"][i]["loads"][3]["fy_peak"].as_f64().expect("peak");
    assert!((at(1) / at(0) - 1.0).abs() < 0.03, "{} vs {}", at(1), at(0));
    // a tyre modelled to 8 deg only: the truth's peak at 10.2 deg lies beyond its range
    let narrow = dir.join("narrow.tir").display().to_string();
    let text = std::fs::read_to_string(&truth).expect("truth");
    let text: String = text
        .lines()
        .map(|l| match l.split_whitespace().next() {
            Some("ALPMAX") => "ALPMAX = 0.13963".to_string(),
            Some("ALPMIN") => "ALPMIN = -0.13963".to_string(),
            _ => l.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n");
    std::fs::write(&narrow, text).expect("narrow");
    let v = json_of(&["compare", &truth, &narrow, "--json"]);
    let beyond = warned(&v, "beyond narrow.tir");
    assert_eq!(beyond.len(), 1, "{v}");
    assert!(
        beyond[0].contains("lies at 10.22 deg, beyond") && beyond[0].contains("(8.00 deg)"),
        "{}",
        beyond[0]
    );
    assert!(beyond[0].contains("a peak with a lower bound"), "{}", beyond[0]);
    let _ = std::fs::remove_dir_all(&dir);
}

/// `kingpin lap` on OpenLapSim's own case, shipped in examples/laptime: within 2 % of its
/// published 121.054 s and 296.6 km/h; the skidpad at the closed form sqrt(mu g R) of the car's
/// friction there; `kingpin gg` closes at the lateral limit; bad input is named.
#[test]
fn lap_and_gg_on_the_shipped_cars() {
    let gp2 = root().join("examples/laptime/gp2_openlapsim.toml").display().to_string();
    let track = root().join("examples/laptime/openlapsim_track.txt").display().to_string();
    let v = json_of(&["lap", &gp2, &track, "--json"]);
    let t = v["time_s"].as_f64().expect("time");
    let top = v["top_speed_m_s"].as_f64().expect("top") * 3.6;
    assert!((t / 121.054 - 1.0).abs() < 0.02, "{t}");
    assert!((top / 296.6 - 1.0).abs() < 0.02, "{top}");
    assert_eq!(v["speed_m_s"].as_array().expect("speed").len(), 6951);
    let o = kingpin().args(["lap", &gp2, &track]).assert().success();
    let text = String::from_utf8_lossy(&o.get_output().stdout).to_string();
    assert!(text.contains("flying lap 2:01.") && text.contains(&format!("({t:.3} s)")), "{text}");
    // the skidpad: m v^2 / R = mu(Fz) (m g + downforce), the car's friction at its load there
    let fs = root().join("examples/laptime/fs_car.toml").display().to_string();
    let sk = json_of(&["lap", &fs, "skidpad", "--json"]);
    let v = sk["speed_m_s"][0].as_f64().expect("v");
    let (m, r, g) = (280.0, 9.125, 9.80665);
    let fz = m * g + 0.5 * 1.2 * 3.0 * v * v;
    let mu = (2.4 - 0.25 * (fz / 4.0 / 1e3 - 0.7)) * 0.65;
    // (with drag the steady limit sits a little below the lateral one)
    assert!(m * v * v / r <= mu * fz * (1.0 + 1e-9) && m * v * v / r > 0.97 * mu * fz, "{v}");
    let acc = json_of(&["lap", &fs, "acceleration", "--json"]);
    assert_eq!(acc["start"], "from standing");
    assert!(acc["time_s"].as_f64().expect("t") > 3.0);
    let gg = json_of(&["gg", &fs, "--speeds-kph", "60", "--points", "5", "--json"]);
    let s = &gg["slices"][0];
    assert!(
        s["ax_drive"][0].as_f64().expect("edge") < 0.0,
        "only drag and rolling at the lateral limit: {s}"
    );
    // bad input
    let dir = tmp("lap");
    std::fs::create_dir_all(&dir).expect("dir");
    let car = std::fs::read_to_string(&gp2).expect("car");
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, car.replace("[3000, 300], [7000, 430]", "[7000, 430], [3000, 300]")).expect("w");
    let o = kingpin().args(["lap", bad.to_str().expect("p"), "skidpad"]).assert().code(2);
    assert!(String::from_utf8_lossy(&o.get_output().stderr).contains("torque_curve[2] = 3000: engine speeds must rise"));
    std::fs::write(&bad, car.replace("tyre_radius_m = 0.32", "tyre_radius_m = 320")).expect("w");
    let o = kingpin().args(["lap", bad.to_str().expect("p"), "skidpad"]).assert().code(2);
    assert!(String::from_utf8_lossy(&o.get_output().stderr).contains("mm given as m?"));
    let kink = dir.join("kink.txt");
    std::fs::write(&kink, "0 0\n10 0.9\n20 0\n").expect("w");
    let o = kingpin().args(["lap", &gp2, kink.to_str().expect("p")]).assert().code(2);
    assert!(String::from_utf8_lossy(&o.get_output().stderr).contains("point 2 (at 10 m): radius 1.111 m"));
    // an x, y centre line (TUMFTM's raceline CSV): a 50 m circle drives as the segments' arc;
    // half of it said to be closed does not close
    let circle = |n: usize| -> String {
        let mut t = String::from("# x_m,y_m,w_tr_right_m,w_tr_left_m\n");
        for i in 0..n {
            let a = 2.0 * std::f64::consts::PI * i as f64 / 300.0;
            t.push_str(&format!("{},{},3.0,3.0\n", 50.0 * a.cos(), 50.0 * a.sin()));
        }
        t
    };
    let xy = dir.join("circle.csv");
    std::fs::write(&xy, circle(300)).expect("w");
    let seg = dir.join("circle.toml");
    std::fs::write(&seg, "closed = true\n[[segment]]\nradius_m = 50.0\nangle_deg = 360.0\n").expect("w");
    let (a, b) = (
        json_of(&["lap", &fs, xy.to_str().expect("p"), "--json"]),
        json_of(&["lap", &fs, seg.to_str().expect("p"), "--json"]),
    );
    let (ta, tb) = (a["time_s"].as_f64().expect("a"), b["time_s"].as_f64().expect("b"));
    assert!((ta / tb - 1.0).abs() < 2e-3, "{ta} vs {tb}");
    std::fs::write(&xy, circle(150)).expect("w");
    let o = kingpin().args(["lap", &fs, xy.to_str().expect("p")]).assert().code(2);
    assert!(String::from_utf8_lossy(&o.get_output().stderr).contains("the line does not close"));
    let o = kingpin().args(["lap", &gp2, "nowhere.txt"]).assert().code(2);
    assert!(String::from_utf8_lossy(&o.get_output().stderr).contains("nowhere.txt"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// `kingpin ymd` on the passenger car: a stable, understeering car (positive stability moment,
/// negative limit balance), its trim limit below the tyre's friction; the grid in JSON; bad
/// options named.
#[test]
fn ymd_of_the_passenger_car() {
    let pass = root().join("examples/vehicles/passenger.toml").display().to_string();
    let v = json_of(&["ymd", &pass, "--speed-kph", "80", "--grid", "11", "--json"]);
    let d = &v["diagram"];
    assert_eq!(d["points"].as_array().expect("rows").len(), 11);
    assert_eq!(d["points"][0].as_array().expect("row").len(), 11);
    let trim = d["trim_ay_max"][0].as_f64().expect("trim") / 9.80665;
    assert!(trim > 0.5 && trim < 1.2, "{trim}");
    assert!(d["stability"].as_f64().expect("s") > 0.0 && d["control"].as_f64().expect("c") > 0.0);
    assert!(d["limit_balance"].as_f64().expect("b") < 0.0);
    let k = d["understeer_gradient"].as_f64().expect("K").to_degrees() * 9.80665;
    assert!(k > 0.0 && k < 10.0, "a passenger car understeers a few deg/g: {k}");
    for (arg, msg) in [
        ("--speed-kph=0", "--speed-kph"),
        ("--grid=1", "--grid"),
        ("--beta-max-deg=90", "--beta-max-deg"),
    ] {
        let o = kingpin().args(["ymd", &pass, arg]).assert().code(2);
        assert!(String::from_utf8_lossy(&o.get_output().stderr).contains(msg), "{arg}");
    }
}

#[test]
fn steer_reports_geometry_ackermann_transfer_and_toe_need() {
    let pass = root().join("examples/vehicles/passenger.toml").display().to_string();
    let v = json_of(&["steer", &pass, "--json"]);
    let k = &v["static_left"]["kingpin"];
    let mm = |x: &serde_json::Value| (x.as_f64().expect("num") * 1e5).round() / 100.0;
    let deg = |x: &serde_json::Value| (x.as_f64().expect("num").to_degrees() * 100.0).round() / 100.0;
    // reference case S1 through the whole chain (file, Lotus axes, mirroring to the left side)
    assert_eq!(deg(&k["castor"]), 16.22);
    assert_eq!(deg(&k["kingpin_inclination"]), 9.75);
    assert_eq!(mm(&k["castor_trail_ground"]), 76.31);
    assert_eq!(mm(&k["scrub_radius"]), 50.13);
    assert_eq!(mm(&k["kingpin_offset_hub"]), 98.13);
    // the Ackermann curve: both wheels steer left, the inner more than the outer here
    let ack = v["ackermann"].as_array().expect("ackermann");
    assert!(ack.len() > 50);
    let last = ack.last().expect("last");
    assert!(last["inner"].as_f64() > last["outer"].as_f64() && last["outer"].as_f64() > Some(0.0));
    assert_eq!(last["percent"].as_array().expect("pct").len(), 3);
    // load transfer and the peak lateral acceleration
    assert!(v["transfer_1g"][0].as_f64().expect("f") > 0.0);
    let ay = v["peak_ay"][0].as_f64().expect("ay");
    assert!(ay > 5.0 && ay < 15.0, "{ay}");
    assert_eq!(v["toe"].as_array().expect("toe").len(), 15);
    // the FSAE example has seed 001's angles and trail
    let f = json_of(&["steer", &root().join("examples/vehicles/fsae.toml").display().to_string(), "--json"]);
    let k = &f["static_left"]["kingpin"];
    assert_eq!(deg(&k["castor"]), 2.87);
    assert_eq!(deg(&k["kingpin_inclination"]), 8.75);
    assert!((mm(&k["mechanical_trail"]) - 9.8).abs() < 0.05);
    assert_eq!(f["toe_basis"]["transfer"], "seed");
    assert!(f["shift"].is_null());
    // the transfer form, a given acceleration and a steering-arm shift from the command line
    let fsae = root().join("examples/vehicles/fsae.toml").display().to_string();
    let o = json_of(&[
        "steer",
        &fsae,
        "--transfer",
        "milliken",
        "--ay-g",
        "1.5",
        "--optimise",
        "steering-arm",
        "--shift-range-mm",
        "15",
        "--json",
    ]);
    assert_eq!(o["toe_basis"]["transfer"], "milliken");
    assert_eq!(o["toe_basis"]["given"], true);
    assert!((o["toe_basis"]["ay"].as_f64().expect("ay") - 1.5 * 9.80665).abs() < 1e-9);
    let sh = &o["shift"];
    assert_eq!(sh["point"], "steering_arm");
    assert!(sh["shift"].as_f64().expect("shift").abs() <= 0.015);
    assert!(sh["rms"].as_f64().expect("rms") <= sh["rms_without"].as_f64().expect("without"));
    assert_eq!(sh["rms_without"], o["best_toe_change"][1]);
    for (bad, flag) in [("--ay-g=-1", "--ay-g"), ("--shift-range-mm=0", "--shift-range-mm")] {
        let out = kingpin().args(["steer", &fsae, bad]).assert().code(2);
        assert!(String::from_utf8_lossy(&out.get_output().stderr).contains(flag), "{bad}");
    }
    // the steering loads along steady turns and parking
    let l = json_of(&["steer", &fsae, "--loads", "--json"]);
    let turns = l["loads"]["turns"].as_array().expect("turns");
    assert_eq!(turns.len(), 13);
    for p in turns {
        assert!(
            p["pinion_torque"].as_f64().expect("pinion") > 0.0,
            "the driver holds against the aligning moments"
        );
        assert!(p["wheels"][1]["kingpin"]["total"].as_f64().expect("outer") < 0.0, "restoring");
    }
    assert!(l["loads"]["parking"].as_array().expect("parking").len() == 21);
    // the example's 3/4 in mild-steel column: far from yield at these torques
    let fos = turns[0]["stress"]["safety_von_mises"].as_f64().expect("fos");
    assert!(fos > 10.0 && fos < 1000.0, "{fos}");
    assert!(l["loads"]["parking_error"].is_null());
    let s40 = json_of(&["steer", &pass, "--loads", "--speed-kph", "40", "--json"]);
    assert!(
        !s40["loads"]["skipped"].as_array().expect("skipped").is_empty(),
        "tight radii are too fast at 40 km/h"
    );
    // a steer sweep at one speed: tighter turns, more torque, the same speed throughout
    let sw = json_of(&["steer", &pass, "--loads", "--speed-kph", "60", "--steer-sweep-deg", "120", "--json"]);
    assert_eq!(sw["loads"]["manoeuvre"], "steer");
    let pts = sw["loads"]["turns"].as_array().expect("sweep");
    assert_eq!(pts.len(), 12);
    for w in pts.windows(2) {
        let f = |p: &serde_json::Value, k: &str| p[k].as_f64().expect(k);
        assert!(f(&w[1], "radius") < f(&w[0], "radius") && f(&w[1], "pinion_torque") > f(&w[0], "pinion_torque"));
        assert!((f(&w[1], "speed") - 60.0 / 3.6).abs() < 1e-12);
        assert!((f(&w[1], "steering_wheel") - f(&w[0], "steering_wheel") - 10f64.to_radians()).abs() < 1e-6);
    }
    let out = kingpin().args(["steer", &fsae, "--speed-kph", "40"]).assert().code(2);
    assert!(String::from_utf8_lossy(&out.get_output().stderr).contains("--loads"));
    // a report, and bad vehicles
    let dir = tmp("steer");
    kingpin()
        .args(["steer", &pass, "--loads", "--report", dir.to_str().expect("dir")])
        .assert()
        .success();
    let html = std::fs::read_to_string(dir.join("index.html")).expect("html");
    for needle in [
        "Bump steer",
        "Roll steer",
        "Ackermann curve",
        "Percent Ackermann by definition",
        "Toe difference the tyres ask for",
        "Steering loads",
        "Parking torque at the steering wheel",
        "Tie-rod forces in steady turns (tension positive; left wheel inner)",
        "beside the textbook scalar forms (static arms, small angles)",
    ] {
        assert!(html.contains(needle), "{needle}");
    }
    let text = std::fs::read_to_string(&pass)
        .expect("vehicle")
        .replace("../../tests", &root().join("tests").display().to_string());
    let bad = dir.join("bad.toml");
    for (t, msg) in [
        (text.replace("hardpoint_unit = \"mm\"", "hardpoint_unit = \"in\""), "not mm or m"),
        (text.replace("total_kg = 1400.0", "total_kg = -1.0"), "mass.total_kg"),
        (text.replace("wheelbase_m = 2.6\n", ""), "wheelbase_m"),
        (
            text.replace("tie_outer = [125.0, 545.0, -35.0]", "tie_outer = [125.0, 545.0, -35.0]\ncolour = 1"),
            "colour",
        ),
    ] {
        common::refuses("steer", &bad, &t, msg);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The rack force straight ahead with the tyre model (24.6 N on the example, 35.5 N on a real
/// fit) is the tyre's own Fy and Mz at zero slip (ply steer, conicity) and is said so; the same
/// tyre with those offsets set to zero carries nothing straight ahead (no sign error).
#[test]
fn eps_straight_ahead_is_the_tyres_own_offsets() {
    let fsae = root().join("examples/vehicles/fsae.toml").display().to_string();
    let v = json_of(&["eps", &fsae, "--model", "tyre", "--json"]);
    let s = &v["straight_ahead"][0];
    let rack = s["rack_force"].as_f64().expect("rack");
    assert!(rack.abs() > 5.0, "{s}");
    assert!(
        s["fy"].as_f64().expect("fy").abs() > 1.0 && s["mz"].as_f64().expect("mz").abs() > 0.1,
        "{s}"
    );
    let o = kingpin().args(["eps", &fsae, "--model", "tyre"]).assert().success();
    let text = String::from_utf8_lossy(&o.get_output().stdout).to_string();
    assert!(
        text.contains(&format!("straight ahead at 10 km/h the rack carries {rack:.1} N")) && text.contains("not a sign error"),
        "{text}"
    );
    // the linear tyre has no offsets and says nothing
    let v = json_of(&["eps", &fsae, "--json"]);
    assert!(v["straight_ahead"][0]["rack_force"].as_f64().expect("rack").abs() < 1e-9);
    // the same tyre without its zero-slip offsets: nothing straight ahead
    let dir = tmp("eps-offsets");
    std::fs::create_dir_all(&dir).expect("dir");
    let truth = std::fs::read_to_string(root().join("tests/fixtures/ttc/truth_fsae_10in.tir")).expect("tir");
    let zeroed = [
        "PHX1", "PHX2", "PVX1", "PVX2", "PHY1", "PHY2", "PVY1", "PVY2", "QDZ6", "QDZ7", "QHZ1", "QHZ2",
    ];
    let text: String = truth
        .lines()
        .map(|l| match l.split_whitespace().next() {
            Some(k) if zeroed.contains(&k) => format!("{k} = 0"),
            _ => l.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n");
    std::fs::write(dir.join("t.tir"), text).expect("tir");
    let vehicle = std::fs::read_to_string(&fsae)
        .expect("vehicle")
        .replace("../../tests/fixtures/ttc/truth_fsae_10in.tir", "t.tir");
    std::fs::write(dir.join("v.toml"), vehicle).expect("vehicle");
    let v = json_of(&["eps", &dir.join("v.toml").display().to_string(), "--model", "tyre", "--json"]);
    for s in v["straight_ahead"].as_array().expect("speeds") {
        // (what is left, 0.09 N, is the overturning and rolling moments through the axis)
        assert!(s["rack_force"].as_f64().expect("rack").abs() < 0.5, "{s}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn eps_maps_the_resistant_torque_by_source() {
    let pass = root().join("examples/vehicles/passenger.toml").display().to_string();
    let v = json_of(&["eps", &pass, "--speeds-kph", "30,100", "--steer-max-deg", "60", "--json"]);
    let map = v["map"].as_array().expect("map");
    assert_eq!(map.len(), 2 * 121, "-60 to 60 deg in 1 deg steps at two speeds");
    let at = |kph: f64, deg: f64| {
        map.iter()
            .find(|p| {
                (p["speed"].as_f64().expect("u") * 3.6 - kph).abs() < 1e-9
                    && (p["steering_wheel"].as_f64().expect("sw").to_degrees() - deg).abs() < 1e-9
            })
            .unwrap_or_else(|| panic!("{kph} {deg}"))
    };
    let w = |kph: f64, deg: f64| at(kph, deg)["wheel_torque"].as_f64().expect("torque");
    assert!(w(30.0, 0.0).abs() < 1e-3, "straight ahead: the two sides cancel");
    // below the friction limit the torque rises with angle; at the limit the trail falls and so
    // does the torque (the steering goes light)
    assert!(w(30.0, 15.0) > 0.0 && w(30.0, 30.0) > w(30.0, 15.0) && w(30.0, 60.0) > w(30.0, 30.0));
    let ay = |kph: f64, deg: f64| at(kph, deg)["ay"].as_f64().expect("ay");
    assert!((ay(100.0, 60.0) - 0.375 * 9.80665).abs() < 1e-6, "held at mu g");
    assert!(w(100.0, 60.0) < w(100.0, 15.0));
    // the parts add up to the rack force
    let p = at(30.0, 45.0);
    let parts: f64 = p["rack_parts"]
        .as_array()
        .expect("parts")
        .iter()
        .map(|x| x.as_f64().expect("x"))
        .sum();
    assert!((parts - p["rack_force"].as_f64().expect("f")).abs() < 1e-9);
    // the boost curve splits every wheel torque; parking at standstill: scrub friction through
    // the rack, split between driver and assist
    for (pt, asst) in map.iter().zip(v["assist"].as_array().expect("assist")) {
        let sum = asst["driver_torque"].as_f64().expect("d") + asst["assist_torque"].as_f64().expect("a");
        assert!((sum - pt["wheel_torque"].as_f64().expect("w")).abs() < 1e-9);
    }
    let park = &v["parking"];
    let pw = park["wheel_torque_nm"].as_f64().expect("parking");
    assert!(pw > 5.0 && pw < 100.0, "{pw}");
    assert!((park["driver_torque_nm"].as_f64().expect("d") + park["assist_torque_nm"].as_f64().expect("a") - pw).abs() < 1e-9);
    assert!(park["driver_torque_nm"].as_f64().expect("d") < pw);
    // parking over the lock: scrub friction and jacking, at least the friction straight ahead
    let pts = park["points"].as_array().expect("points");
    assert_eq!(pts.len(), 11);
    assert!(pts[0]["pinion_torque"].as_f64().expect("t") > 0.0);
    assert!(pw >= pts[0]["wheel_torque"][0].as_f64().expect("w"));
    // the vehicle's own tyre instead of the linear one; the column from the command line
    let t = json_of(&[
        "eps",
        &pass,
        "--speeds-kph",
        "30",
        "--steer-max-deg",
        "30",
        "--model",
        "tyre",
        "--column-friction",
        "0.5",
        "--json",
    ]);
    let p30 = t["map"]
        .as_array()
        .expect("map")
        .iter()
        .find(|p| (p["steering_wheel"].as_f64().expect("sw").to_degrees() - 30.0).abs() < 1e-9)
        .expect("30 deg");
    let (pin, wf, wb) = (
        p30["pinion_torque"].as_f64().expect("p"),
        p30["wheel_torque"].as_f64().expect("w"),
        p30["wheel_torque_return"].as_f64().expect("r"),
    );
    assert!(
        pin > 0.0 && (wf - (pin / 0.9 + 0.5)).abs() < 1e-9 && (wb - (pin * 0.8 - 0.5)).abs() < 1e-9,
        "{pin} {wf} {wb}"
    );
    assert!(
        (pin - at(30.0, 30.0)["pinion_torque"].as_f64().expect("lin")).abs() > 1e-3,
        "a different tyre, a different torque"
    );
    // rack assist: a 5 mm lead on the 50 mm/rev rack, the motor torque a tenth of the assist
    let r = json_of(&[
        "eps",
        &pass,
        "--speeds-kph",
        "30",
        "--steer-max-deg",
        "30",
        "--screw-lead-mm",
        "5",
        "--json",
    ]);
    for x in r["assist"].as_array().expect("assist") {
        let (ta, tm) = (x["assist_torque"].as_f64().expect("a"), x["motor_torque"].as_f64().expect("m"));
        assert!((tm - 0.1 * ta).abs() < 1e-12, "{ta} {tm}");
    }
    assert_eq!(r["boost"]["placement"]["rack"]["lead"], 0.005);
    // the default C_alpha comes from the vehicle's .tir; bad inputs are refused
    assert!(v["tyre"]["cornering_coefficient"].as_f64().expect("c") > 5.0);
    for (arg, name) in [
        ("--efficiency=1.5", "--efficiency"),
        ("--speeds-kph=0", "--speeds-kph"),
        ("--friction=-1", "--friction"),
    ] {
        let o = kingpin().args(["eps", &pass, arg]).assert().code(2);
        let err = String::from_utf8_lossy(&o.get_output().stderr).to_string();
        assert!(err.contains(name), "{arg}: {err}");
    }
}

/// The physical tyre through the virtual rig: its tests, and the loop seed 002 is after: a
/// protocol run from the rig, a Magic Formula fitted to it, the fit's characteristics matching
/// the physical tyre's.
#[test]
fn rig_tests_and_the_physical_tyre_to_magic_formula_loop() {
    let tyre = root().join("examples/truck_315_80R22.5.toml").display().to_string();
    let k = json_of(&["rig", &tyre, "--test", "stiffness", "--json"]);
    let ks: Vec<f64> = k["stiffness"]
        .as_array()
        .expect("k")
        .iter()
        .map(|x| x["stiffness_n_per_m"].as_f64().expect("k"))
        .collect();
    assert_eq!(ks.len(), 3);
    let ps: Vec<f64> = k["stiffness"]
        .as_array()
        .expect("k")
        .iter()
        .map(|x| x["pressure_pa"].as_f64().expect("p"))
        .collect();
    // the study's pressures by default: 427.5 (what it calls half), 848.1, 1.5 x 848.1 kPa
    assert_eq!(ps, vec![427.5e3, 848.1e3, 1.5 * 848.1e3]);
    // linear in pressure: the same slope over both steps
    let slope = |i: usize| (ks[i + 1] - ks[i]) / (ps[i + 1] - ps[i]);
    assert!((slope(0) - slope(1)).abs() < 1e-9 * slope(0), "{} vs {}", slope(0), slope(1));
    let c = json_of(&[
        "rig",
        &tyre,
        "--test",
        "cornering",
        "--pressures-kpa",
        "848.1",
        "--speeds-kph",
        "100",
        "--json",
    ]);
    assert_eq!(c["cornering"].as_array().expect("c").len(), 3);
    let f = json_of(&["rig", &tyre, "--test", "footprint", "--json"]);
    assert_eq!(f["footprint"].as_array().expect("f").len(), 9);
    // modal: the rigid ring's modes from the drum-cleat run, rising with pressure
    let m = json_of(&["rig", &tyre, "--test", "modal", "--json"]);
    // the study's set-up: 26.7 kN, a 2.5 m drum at 11.1 rad/s, a 15 mm half-cylinder cleat,
    // the hub locked vertically after 0.1 s
    let d = &m["drum"];
    assert_eq!(
        (
            d["load"].as_f64(),
            d["radius"].as_f64(),
            d["speed"].as_f64(),
            d["cleat_radius"].as_f64(),
            d["hub_locked_after"].as_f64()
        ),
        (Some(26.7e3), Some(1.25), Some(11.1), Some(0.015), Some(0.1))
    );
    let modes = m["modal"].as_array().expect("modal");
    assert_eq!(modes.len(), 3);
    let hz = |i: usize, k: &str| modes[i][k].as_f64().expect(k);
    assert!(hz(0, "vertical_hz") < hz(1, "vertical_hz") && hz(1, "vertical_hz") < hz(2, "vertical_hz"));
    assert!(hz(1, "longitudinal_hz") < hz(1, "vertical_hz"), "fore-aft below vertical here");
    assert!((hz(1, "vertical_hz") - modes[1]["analytic_hz"][0].as_f64().expect("a")).abs() < 0.5);
    // the loop
    let dir = tmp("rig");
    std::fs::create_dir_all(&dir).expect("dir");
    let dat = dir.join("truck.dat").display().to_string();
    let tir_out = dir.join("truck.tir").display().to_string();
    let pj = json_of(&["rig", &tyre, "--test", "protocol", "--pressures-kpa", "848.1", "-o", &dat, "--json"]);
    assert!(pj["samples"].as_u64().expect("samples") > 1000);
    assert_eq!(pj["loads_n"].as_array().expect("loads").len(), 3);
    kingpin()
        .args(["fit", &dat, "-o", &tir_out, "--stages", "fy0,mz0"])
        .assert()
        .success();
    let cmp = json_of(&[
        "compare",
        &tir_out,
        &tyre,
        "--loads",
        "26700,40000,53400",
        "--pressure-kpa",
        "848.1",
        "--speed-kph",
        "50",
        "--json",
    ]);
    let (fitted, physical) = (&cmp["tyres"][0]["loads"], &cmp["tyres"][1]["loads"]);
    // the physical tyre's friction falls with load as a power, (Fz / 40 kN)^-0.8, the Magic
    // Formula's mu_y linearly in dfz (PDY2): one line through three points of a convex curve,
    // so the peaks lie off by -4.8 / +4.2 / -1.9 % at 26.7 / 40 / 53.4 kN (2 % or better with
    // the Coulomb road of before)
    let rels: Vec<(f64, f64)> = (0..3)
        .map(|i| {
            let rel = |k: &str| (fitted[i][k].as_f64().expect(k) - physical[i][k].as_f64().expect(k)) / physical[i][k].as_f64().expect(k);
            (rel("fy_peak"), rel("mz_peak"))
        })
        .collect();
    for (i, (fy, mz)) in rels.iter().enumerate() {
        assert!(fy.abs() < 0.05, "peak {i}: {rels:?}");
        assert!(mz.abs() < 0.08, "Mz peak {i}: {rels:?}");
    }
    // the fitted file says what it was fitted to and which families are defaults, and the
    // reports believe it: no Fx, mu_x or ellipse of a tyre fitted from cornering data alone
    let written = std::fs::read_to_string(&tir_out).expect("tir");
    let bytes = std::fs::metadata(&dat).expect("dat").len();
    assert!(written.contains("$ fitted families: fy0 mz0"), "{}", &written[..400]);
    assert!(written.contains("NOT fitted, Magic Formula default coefficients (no data behind them): mx fx0 my fx fy mz"));
    assert!(
        written.contains(&format!("DATA_1_BYTES              = {bytes}")),
        "size of the data recorded"
    );
    assert_eq!(cmp["tyres"][0]["sources"]["longitudinal"], "default");
    assert_eq!(cmp["tyres"][0]["sources"]["lateral"], "fitted");
    assert!(cmp["tyres"][1]["sources"].is_null(), "a physical tyre does not say");
    let text = kingpin().args(["analyze", &tir_out]).assert().success();
    let text = String::from_utf8_lossy(&text.get_output().stdout).into_owned();
    assert!(
        text.contains("Fx pk and mu_x (the longitudinal family): NOT fitted to data"),
        "{text}"
    );
    let rep = dir.join("rep");
    kingpin()
        .args(["compare", &tir_out, &tyre, "--report"])
        .arg(&rep)
        .assert()
        .success();
    let html = std::fs::read_to_string(rep.join("index.html")).expect("html");
    assert!(
        html.contains("Left out of the longitudinal force, mu_x, slip stiffness and the friction ellipse: truck"),
        "left out, named"
    );
    let fx_csv = std::fs::read_dir(&rep)
        .expect("rep")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .find(|p| p.to_string_lossy().ends_with("-longitudinal-force-fx-against-slip-ratio.csv"))
        .expect("the Fx chart");
    let fx = std::fs::read_to_string(fx_csv).expect("fx csv");
    assert!(
        !fx.lines().next().expect("head").contains("truck Fz"),
        "{}",
        fx.lines().next().expect("head")
    );
    // calibration to the virtual run of a known brush tyre (the example): a start with four
    // parameters changed recovers what one pressure can tell apart: the tread stiffness,
    // friction and its speed fall, the carcass's torsional stiffness at 848.1 kPa and its
    // bending stiffness c_cy sigma_c there (their structural and pressure parts need runs at
    // several pressures)
    let start = dir.join("start.toml");
    let example = std::fs::read_to_string(&tyre).expect("example");
    let changed = example
        .replace("friction = 0.8", "friction = 0.72")
        .replace(
            "tread_lateral_stiffness_n_per_m2 = 1.25e7",
            "tread_lateral_stiffness_n_per_m2 = 0.9e7",
        )
        .replace("carcass_relaxation_length_m = 0.6 ", "carcass_relaxation_length_m = 0.5 ")
        .replace("friction_speed_decay_s_per_m = 0.065", "friction_speed_decay_s_per_m = 0.08");
    assert_eq!(
        changed.matches("0.72").count() + changed.matches("0.9e7").count(),
        2,
        "the example changed"
    );
    std::fs::write(&start, changed).expect("start");
    let run = json_of(&["rig", start.to_str().expect("p"), "--calibrate", "--to", &dat, "--json"]);
    let got = |k: &str| {
        run["params"]
            .as_array()
            .expect("params")
            .iter()
            .find(|p| p["key"] == k)
            .and_then(|p| p["after"].as_f64())
            .unwrap_or_else(|| panic!("{k}"))
    };
    let near = |a: f64, b: f64, tol: f64| (a / b - 1.0).abs() < tol;
    // (since friction falls with load the steady-state fit of the rig's run, whose load
    // ripples as a rig's does, sits at a tread stiffness 2.5 % low, a torsional stiffness 8 %
    // low and a bending stiffness 3.5 % high, with friction and its load exponent within 1 %;
    // with the Coulomb road of before 0.2 %, 4 % and 2 %)
    assert!(near(got("tread_lateral_stiffness_n_per_m2"), 1.25e7, 0.03), "{run}");
    assert!(near(got("friction_load_exponent"), 0.8, 0.02), "{run}");
    assert!(near(got("friction"), 0.8, 0.01), "{run}");
    assert!(near(got("friction_speed_decay_s_per_m"), 0.065, 0.05), "{run}");
    let p0 = 848.1e3;
    let psi = got("carcass_torsional_stiffness_nm_per_rad") + got("carcass_torsional_stiffness_per_pa") * p0;
    assert!(near(psi, 1.0e5 + 0.15 * p0, 0.10), "c_psi {psi}: {run}");
    let bend = (1.0e5 + got("carcass_lateral_stiffness_per_pa") * p0) * got("carcass_relaxation_length_m");
    assert!(near(bend, (1.0e5 + 1.2 * p0) * 0.6, 0.04), "c_cy sigma_c {bend}: {run}");
    for c in run["channels"].as_array().expect("channels") {
        assert!(c["r2_after"].as_f64().expect("r2") > 0.9998, "{c}");
    }
    // calibration: the example tyre calibrated to the Magic Formula fitted from its own rig
    // run (Fy and Mz fitted; its Fx is defaults, so Fx is no target), R^2 per channel; the
    // calibrated tyre is written and runs on the rig
    let cal_out = dir.join("calibrated.toml");
    let cal = json_of(&[
        "rig",
        &tyre,
        "--calibrate",
        "--to",
        &tir_out,
        "-o",
        cal_out.to_str().expect("p"),
        "--json",
    ]);
    let chans = cal["channels"].as_array().expect("channels");
    let r2 = |name: &str| {
        chans
            .iter()
            .find(|c| c["channel"] == name)
            .map(|c| c["r2_after"].as_f64().expect("r2"))
    };
    // (0.989: the fitted file's mu_y is linear in load, the tyre's falls as a power of it, and
    // no brush parameter bends one into the other; 0.999 with the Coulomb road of before)
    assert!(r2("Fy").expect("Fy") > 0.985, "{cal}");
    assert!(r2("Mz").expect("Mz") > 0.99, "{cal}");
    assert!(r2("Fx").is_none(), "the fitted file's Fx is defaults: {cal}");
    kingpin()
        .args(["rig", cal_out.to_str().expect("p"), "--test", "cornering", "--json"])
        .assert()
        .success();
    // the report draws the study's Figs. 12-17 and tabulates the footprint and stiffness
    let rep = dir.join("rig-report");
    kingpin()
        .args(["rig", &tyre, "--test", "cornering", "--report"])
        .arg(&rep)
        .assert()
        .success();
    let html = std::fs::read_to_string(rep.join("index.html")).expect("rig report");
    for fig in 12..=17 {
        assert!(html.contains(&format!("(the study&#x27;s Fig. {fig})")), "Fig. {fig}");
    }
    for (test, table) in [
        ("footprint", "Footprint: contact length, width and area"),
        ("stiffness", "Vertical stiffness from the load ramp"),
    ] {
        let r = dir.join(format!("rig-{test}"));
        kingpin()
            .args(["rig", &tyre, "--test", test, "--report"])
            .arg(&r)
            .assert()
            .success();
        let html = std::fs::read_to_string(r.join("index.html")).expect("report");
        assert!(html.contains(table), "{test}");
    }
    // the protocol needs an output file
    let o = kingpin().args(["rig", &tyre, "--test", "protocol"]).assert().code(2);
    assert!(String::from_utf8_lossy(&o.get_output().stderr).contains("-o OUT"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// The study's summary of decisions, as the user reads it, is a snapshot: any change in a
/// decision or a key number shows up in review.
#[test]
fn the_fsae_study_summary_snapshot() {
    let dir = tmp("study-summary");
    let out = kingpin()
        .args([
            "study",
            &root().join("examples/fsae/study.toml").display().to_string(),
            "--report",
            dir.to_str().expect("dir"),
        ])
        .assert()
        .success();
    let text = String::from_utf8(out.get_output().stdout.clone())
        .expect("utf8")
        .replace(&dir.display().to_string(), "[REPORT]");
    insta::assert_snapshot!("fsae_study_summary", text);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The README's main job: the FSAE study runs every step and writes one report.
#[test]
fn the_fsae_study_runs_the_whole_chain() {
    let dir = tmp("study");
    let v = json_of(&[
        "study",
        &root().join("examples/fsae/study.toml").display().to_string(),
        "--report",
        dir.to_str().expect("dir"),
        "--json",
    ]);
    assert_eq!(v["ranking"].as_array().expect("ranking").len(), 2);
    // the fitted tyre A (the truth) beats the softer B on grip and stiffness
    assert_eq!(v["chosen_tyre"], "A (fitted from test data)");
    let ay = v["peak_ay_mps2"].as_f64().expect("ay");
    assert!(ay > 15.0 && ay < 30.0, "{ay}");
    assert!(v["column_stress"]["safety_von_mises"].as_f64().expect("fos") > 1.0);
    assert!(v["eps_max_wheel_torque_nm"].as_f64().expect("eps") > 0.0);
    let html = std::fs::read_to_string(dir.join("index.html")).expect("report");
    for needle in [
        "Decisions",
        "chosen tyre",
        "Ranking",
        "Key numbers",
        "Toe difference",
        "EPS resistant torque",
        "Fit quality of the tyres fitted",
        "A (fitted from test data): stage by stage",
    ] {
        assert!(html.contains(needle), "{needle}");
    }
    assert!(dir.join("A__fitted_from_test_data_.tir").exists(), "the fitted tyre is kept");
    // a failing step names itself and the input
    let bad = dir.join("bad.toml");
    let text = std::fs::read_to_string(root().join("examples/fsae/study.toml"))
        .expect("study")
        .replace(
            "../vehicles/fsae.toml",
            &root().join("examples/vehicles/missing.toml").display().to_string(),
        )
        .replace("../../tests", &root().join("tests").display().to_string())
        .replace(
            "tyre_b_lower_grip.tir",
            &root().join("examples/fsae/tyre_b_lower_grip.tir").display().to_string(),
        )
        .replace(
            "../doe/fsae_camber_pressure.toml",
            &root().join("examples/doe/fsae_camber_pressure.toml").display().to_string(),
        );
    std::fs::write(&bad, text).expect("write");
    let o = kingpin()
        .args(["study", bad.to_str().expect("bad"), "--report", dir.to_str().expect("dir")])
        .assert()
        .code(2);
    let err = String::from_utf8_lossy(&o.get_output().stderr).to_string();
    assert!(err.contains("missing.toml"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// examples/truck: the physical tyre through the rig and the fitter into the truck's steering
/// and EPS study; a data channel of NaN only (the brush model has no Mx) is skipped, not fitted.
#[test]
fn the_truck_study_runs_from_the_physical_tyre() {
    let dir = tmp("truck");
    let v = json_of(&[
        "study",
        &root().join("examples/truck/study.toml").display().to_string(),
        "--report",
        dir.to_str().expect("dir"),
        "--json",
    ]);
    let scores: Vec<f64> = v["ranking"]
        .as_array()
        .expect("ranking")
        .iter()
        .map(|r| r["score"].as_f64().expect("score"))
        .collect();
    assert_eq!(scores.len(), 2);
    let ay = v["peak_ay_mps2"].as_f64().expect("ay");
    assert!(ay > 4.0 && ay < 9.0, "{ay}");
    assert!(v["column_stress"]["safety_von_mises"].as_f64().expect("fos") > 1.0);
    let fitted = std::fs::read_to_string(dir.join("MF_fitted_to_the_virtual_rig.tir")).expect("fitted tyre");
    assert!(fitted.contains("FNOMIN"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// A vehicle with seed 003's linear tyre inline: steer and eps run on it; a tyre must be given
/// exactly once.
#[test]
fn a_vehicle_with_an_inline_linear_tyre() {
    let dir = tmp("linear");
    std::fs::create_dir_all(&dir).expect("dir");
    let text = std::fs::read_to_string(root().join("examples/vehicles/passenger.toml")).expect("vehicle");
    let file_line = "file = \"../../tests/fixtures/tir/chrono__mf_185_80R14.tir\"";
    assert!(text.contains(file_line));
    let linear = text.replace(
        file_line,
        "linear = { cornering_coefficient = 12.0, nominal_load = 4000.0, radius = 0.29, friction = 1.0 }",
    );
    let p = dir.join("linear.toml");
    std::fs::write(&p, &linear).expect("write");
    let v = json_of(&["steer", p.to_str().expect("p"), "--json"]);
    // the linear tyre saturates at mu Fz: both axles carry mu g, so the peak is about 1 g
    let ay = v["peak_ay_milliken"]["ay"].as_f64().expect("ay");
    assert!((ay - 9.80665).abs() < 0.05 * 9.80665, "{ay}");
    let e = json_of(&[
        "eps",
        p.to_str().expect("p"),
        "--speeds-kph",
        "30",
        "--steer-max-deg",
        "30",
        "--json",
    ]);
    assert_eq!(e["tyre"]["cornering_coefficient"].as_f64(), Some(12.0));
    let both = linear.replace("[tyre]\n", &format!("[tyre]\n{file_line}\n"));
    std::fs::write(&p, both).expect("write");
    let o = kingpin().args(["steer", p.to_str().expect("p")]).assert().code(2);
    assert!(String::from_utf8_lossy(&o.get_output().stderr).contains("exactly one"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// Parking at a road-wheel angle, each wheel's scrub and jacking beside the textbook forms
/// (Barton & Fieldhouse 2018), and a patch given for a tyre model without one.
#[test]
fn parking_at_a_road_wheel_angle_with_the_textbook_forms() {
    let car = root().join("examples/vehicles/passenger.toml").display().to_string();
    let v = json_of(&["steer", &car, "--loads", "--parking-at-deg", "30", "--json"]);
    let p = &v["loads"]["parking_at"];
    let inner = &p["wheels"][0];
    assert!(
        (inner["steer"].as_f64().expect("steer").to_degrees() - 30.0).abs() < 1e-6,
        "{inner}"
    );
    let f = &inner["parking"];
    let (scrub, text) = (f["scrub"].as_f64().expect("scrub"), f["scrub_textbook"].as_f64().expect("textbook"));
    // same sign, same order: the textbook takes the static scrub radius and a circle
    assert!(scrub < 0.0 && text < 0.0 && (text / scrub - 1.0).abs() < 0.5, "{f}");
    let arm = f["scrub_arm"].as_f64().expect("arm");
    assert!(arm > 0.0 && arm < 0.2, "{f}");
    // the parking moments add up to the wheel's kingpin moment
    let total = inner["kingpin"]["total"].as_f64().expect("total");
    let parts: f64 = ["fx", "fy", "fz", "mx", "my", "mz"]
        .iter()
        .map(|k| inner["kingpin"][k].as_f64().expect("part"))
        .sum();
    assert!((total - parts).abs() < 1e-9 * total.abs().max(1.0));
    assert_eq!(inner["kingpin"]["mz"].as_f64(), Some(scrub));
    assert_eq!(inner["kingpin"]["fz"].as_f64(), f["jacking"].as_f64());
    // a wheel angle beyond the rack: an error naming it
    let o = kingpin()
        .args(["steer", &car, "--loads", "--parking-at-deg", "70"])
        .assert()
        .code(2);
    assert!(String::from_utf8_lossy(&o.get_output().stderr).contains("does not reach 70 deg"));

    // the inline linear tyre has no contact patch: parking needs one given
    let dir = tmp("patch");
    std::fs::create_dir_all(&dir).expect("dir");
    let text = std::fs::read_to_string(root().join("examples/vehicles/passenger.toml")).expect("vehicle");
    let linear = text.replace(
        "file = \"../../tests/fixtures/tir/chrono__mf_185_80R14.tir\"",
        "linear = { cornering_coefficient = 12.0, nominal_load = 4000.0, radius = 0.29, friction = 1.0 }",
    );
    let lin = dir.join("linear.toml");
    std::fs::write(&lin, &linear).expect("write");
    let l = lin.display().to_string();
    let none = json_of(&["steer", &l, "--loads", "--json"]);
    assert!(none["loads"]["parking"].is_null(), "no patch, no parking");
    assert!(none["loads"]["parking_error"].as_str().expect("why").contains("give the patch"));
    let round = json_of(&["steer", &l, "--loads", "--patch-diameter-mm", "250", "--json"]);
    let last = round["loads"]["parking"]
        .as_array()
        .expect("parking")
        .last()
        .expect("full lock")
        .clone();
    let arm = last["wheels"][0]["parking"]["scrub_arm"].as_f64().expect("arm");
    // h = sqrt(d^2 + (D/3)^2) with the static scrub radius d (S1: 50.13 mm) and D = 250 mm
    let d0 = round["static_left"]["kingpin"]["scrub_radius"].as_f64().expect("scrub radius");
    assert!((d0 - 0.05013).abs() < 1e-4, "{d0}");
    assert!((arm - (d0 * d0 + (0.25f64 / 3.0).powi(2)).sqrt()).abs() < 1e-12, "{arm} {d0}");
    let ellipse = json_of(&[
        "steer",
        &l,
        "--loads",
        "--patch-length-mm",
        "160",
        "--patch-width-mm",
        "180",
        "--json",
    ]);
    assert!(ellipse["loads"]["parking"].is_array());
    let o = kingpin()
        .args(["steer", &l, "--loads", "--patch-diameter-mm", "1"])
        .assert()
        .code(2);
    assert!(String::from_utf8_lossy(&o.get_output().stderr).contains("between 5 and 2000"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// Transfers at any lateral acceleration both ways, and a banked turn, in --json.
#[test]
fn transfers_at_any_acceleration_and_on_a_bank() {
    let car = root().join("examples/vehicles/passenger.toml").display().to_string();
    let v = json_of(&["steer", &car, "--transfer-at-g", "1,-1,0.5", "--json"]);
    let t = v["transfer_at"].as_array().expect("turns");
    assert_eq!(t.len(), 3);
    let w = |k: usize| -> Vec<f64> {
        t[k]["wheels"]
            .as_array()
            .expect("wheels")
            .iter()
            .map(|x| x.as_f64().expect("n"))
            .collect()
    };
    let (left, right, half) = (w(0), w(1), w(2));
    assert_eq!(
        left,
        vec![right[1], right[0], right[3], right[2]],
        "a right turn mirrors a left one"
    );
    let total: f64 = left.iter().sum();
    assert!((total - 1400.0 * 9.80665).abs() < 1e-6, "{total}");
    // the transfer is linear in ay
    let dw = |k: usize| t[k]["transfer"][0].as_f64().expect("dw");
    assert!((dw(0) - 2.0 * dw(2)).abs() < 1e-9 * dw(0));
    assert!(half[1] > half[0]);
    // the transfer by mechanism adds up, and the overhung roll exceeds Milliken's
    let p = &t[0]["parts"][0];
    let part = |k: &str| p[k].as_f64().expect(k);
    assert!((part("elastic") + part("geometric") + part("unsprung") - dw(0)).abs() < 1e-9 * dw(0));
    assert!(part("elastic_overhung") > part("elastic"));
    assert!(t[0]["roll_overhung"].as_f64().expect("roll") > t[0]["roll"].as_f64().expect("roll"));
    // at 1 g the level-ground transfer is the summary's transfer_1g
    assert!((dw(0) - v["transfer_1g"][0].as_f64().expect("1g")).abs() < 1e-9 * dw(0));
    // a 20 deg bank at its neutral speed for 100 m: no side force, no transfer
    let kph = (9.80665f64 * 100.0 * 20f64.to_radians().tan()).sqrt() * 3.6;
    let b = json_of(&[
        "steer",
        &car,
        "--bank-deg",
        "20",
        "--turn-radius-m",
        "100",
        "--turn-speed-kph",
        &kph.to_string(),
        "--json",
    ]);
    let bt = &b["banked"];
    assert!(bt["turn"]["ay"].as_f64().expect("ay").abs() < 1e-9, "{bt}");
    assert!((bt["neutral_speed"].as_f64().expect("v0") * 3.6 - kph).abs() < 1e-9);
    let o = kingpin().args(["steer", &car, "--bank-deg", "20"]).assert().code(2);
    assert!(String::from_utf8_lossy(&o.get_output().stderr).contains("--turn-radius-m"));
}

/// The linear tyre's friction caps the lateral acceleration: where the map asks for more, it
/// says so with the numbers (not a silently flattened map).
#[test]
fn an_eps_map_held_at_the_friction_limit_is_a_warning() {
    let car = root().join("examples/vehicles/passenger.toml").display().to_string();
    let v = json_of(&["eps", &car, "--speeds-kph", "20,100", "--json"]);
    let w: Vec<&str> = v["warnings"]
        .as_array()
        .expect("warnings")
        .iter()
        .filter_map(|x| x.as_str())
        .collect();
    let held: Vec<&&str> = w.iter().filter(|x| x.contains("the map is held at")).collect();
    assert_eq!(held.len(), 1, "{w:?}");
    assert!(
        held[0].starts_with("at 100 km/h") && held[0].contains("(0.38 g, up to 3.11 g asked)"),
        "{}",
        held[0]
    );
    let map = v["map"].as_array().expect("map");
    let over = map
        .iter()
        .filter(|p| p["ay_asked"].as_f64().expect("asked").abs() > p["ay"].as_f64().expect("ay").abs() + 1e-9)
        .count();
    // asked Ay grows linearly to 3.11 g at 90 deg: 0.375 g is passed at 10.9 deg, so every
    // angle of 11 deg and more either way (2 x 80 of the 181) is held
    assert_eq!(over, 160);
    // with friction to spare, no warning
    let g = json_of(&["eps", &car, "--speeds-kph", "20", "--json"]);
    assert!(g["warnings"]
        .as_array()
        .expect("w")
        .iter()
        .all(|x| !x.as_str().unwrap_or("").contains("held at")));
}

/// EPS motor sizing: the assist's share of the largest parking rack force, lock to lock in a
/// given time, through the column's worm gear or the rack's ball screw.
#[test]
fn eps_motor_sizing_balances_power() {
    let car = root().join("examples/vehicles/passenger.toml").display().to_string();
    let v = json_of(&["eps", &car, "--lock-to-lock-s", "1.2", "--json"]);
    let m = &v["motor_sizing"];
    let (f, d) = (m["assist_rack_force_n"].as_f64().expect("force"), &m["duty"]);
    let num = |k: &str| d[k].as_f64().expect(k);
    // the passenger car's rack: 70 mm each way, so 2 x 0.07 / 1.2 m/s
    assert!((num("rack_speed") - 0.14 / 1.2).abs() < 1e-12);
    assert!((num("rack_power") - f * num("rack_speed")).abs() < 1e-9 * num("rack_power"));
    assert!((num("shaft_power") - num("rack_power") / 0.9).abs() < 1e-9 * num("shaft_power"));
    assert!((num("electrical_power") - num("shaft_power") / 0.85).abs() < 1e-9 * num("shaft_power"));
    assert!((num("motor_torque") * num("motor_speed") - num("shaft_power")).abs() < 1e-9 * num("shaft_power"));
    // the assist's share of the parking rack force
    let p = &v["parking"];
    let share = p["assist_torque_nm"].as_f64().expect("a") / p["wheel_torque_nm"].as_f64().expect("w");
    let peak = p["points"]
        .as_array()
        .expect("points")
        .iter()
        .map(|x| x["rack_force"].as_f64().expect("f").abs())
        .fold(0.0, f64::max);
    assert!((f - share.abs() * peak).abs() < 1e-9 * f);
    // a ball screw of 5 mm lead: 2 pi v / L
    let r = json_of(&["eps", &car, "--lock-to-lock-s", "1.2", "--screw-lead-mm", "5", "--json"]);
    let w = r["motor_sizing"]["duty"]["motor_speed"].as_f64().expect("speed");
    assert!((w - 2.0 * std::f64::consts::PI * (0.14 / 1.2) / 0.005).abs() < 1e-9 * w);
    assert!(json_of(&["eps", &car, "--json"])["motor_sizing"].is_null());
    let o = kingpin().args(["eps", &car, "--lock-to-lock-s", "0"]).assert().code(2);
    assert!(String::from_utf8_lossy(&o.get_output().stderr).contains("--lock-to-lock-s 0"));
}

/// Reference case S5 through the CLI: the vector kingpin moment of F = (-1000, 2000, 3000) N
/// and Mz = -0.020 m x Fy at the S1 corner, -213.70 N m = Fy -144.58 + Fx 47.49 + Fz -78.72 +
/// Mz -37.89 (shared/reference/cases/steering.md).
#[test]
fn the_kingpin_moment_of_a_given_wrench_is_case_s5() {
    let car = root().join("examples/vehicles/passenger.toml").display().to_string();
    let v = json_of(&["steer", &car, "--wrench=-1000,2000,3000,0,0,-40", "--json"]);
    let k = &v["wrench"]["kingpin"];
    let r2 = |key: &str| (k[key].as_f64().expect(key) * 100.0).round() / 100.0;
    assert_eq!(
        (r2("total"), r2("fy"), r2("fx"), r2("fz"), r2("mz")),
        (-213.70, -144.58, 47.49, -78.72, -37.89)
    );
    // steered 20 deg the parts move; the total stays their sum
    let s = json_of(&["steer", &car, "--wrench=-1000,2000,3000", "--wrench-steer-deg", "20", "--json"]);
    assert!((s["wrench"]["steer"].as_f64().expect("steer").to_degrees() - 20.0).abs() < 1e-6);
    let k = &s["wrench"]["kingpin"];
    let sum: f64 = ["fx", "fy", "fz", "mx", "my", "mz"]
        .iter()
        .map(|p| k[p].as_f64().expect("part"))
        .sum();
    assert!((k["total"].as_f64().expect("total") - sum).abs() < 1e-9);
    let o = kingpin().args(["steer", &car, "--wrench", "1,2"]).assert().code(2);
    assert!(String::from_utf8_lossy(&o.get_output().stderr).contains("give Fx,Fy,Fz"));
}

/// Swamy et al.'s (2020) chain through the CLI: each formula against the printed number; the
/// three places the paper slips are named.
#[test]
fn the_swamy_chain_reports_where_the_paper_disagrees() {
    let car = root().join("examples/vehicles/fsae.toml").display().to_string();
    let v = json_of(&["steer", &car, "--swamy-chain", "--json"]);
    let checks = v["swamy_chain"].as_array().expect("checks");
    assert_eq!(checks.len(), 10);
    let off: Vec<usize> = checks
        .iter()
        .enumerate()
        .filter(|(_, c)| c["agrees"] == false)
        .map(|(i, _)| i)
        .collect();
    assert_eq!(off, vec![4, 5, 6], "totals outer and inner, the outer tie rod");
    assert!((checks[9]["stepwise"].as_f64().expect("col") - 24.0386).abs() < 1e-4);
    // the outer tie rod as printed: (22.64 + 50.796) / 0.05531
    assert!(((22.64 + 50.796) / 0.05531 - checks[6]["published"].as_f64().expect("p")).abs() < 0.01);
    assert_eq!(v["swamy_chain_notes"].as_array().expect("notes").len(), 3);
}

/// Torque steer and brake pull: unequal front Fx pulls the rack straight ahead, equal cancels.
#[test]
fn unequal_front_forces_pull_the_steering() {
    let car = root().join("examples/vehicles/passenger.toml").display().to_string();
    let straight = |args: &[&str]| -> f64 {
        let mut a = vec!["eps", car.as_str(), "--speeds-kph", "20", "--json"];
        a.extend_from_slice(args);
        let v = json_of(&a);
        let p = v["map"]
            .as_array()
            .expect("map")
            .iter()
            .find(|p| p["steering_wheel"].as_f64() == Some(0.0))
            .expect("0 deg")
            .clone();
        p["rack_parts"][0].as_f64().expect("fx part")
    };
    assert!(straight(&[]).abs() < 1e-6);
    assert!(straight(&["--fx-left-n", "2000", "--fx-right-n", "2000"]).abs() < 1e-6);
    let pull = straight(&["--fx-left-n", "2000", "--fx-right-n", "500"]);
    let brake = straight(&["--fx-left-n=-2000", "--fx-right-n=-500"]);
    assert!(pull.abs() > 100.0 && (pull + brake).abs() < 1e-6 * pull.abs(), "{pull} {brake}");
}

/// A rack against a steering box of a given ratio: turns, the rack of the same ratio, and the
/// parking peak at the wheel through each.
#[test]
fn a_rack_against_a_steering_box() {
    let car = root().join("examples/vehicles/passenger.toml").display().to_string();
    let v = json_of(&["steer", &car, "--box-ratio", "18", "--box-efficiency", "0.8", "--loads", "--json"]);
    let b = &v["steering_box"];
    let n = |k: &str| b[k].as_f64().expect(k);
    // turns lock to lock: N x the road wheel's lock-to-lock angle / 2 pi
    assert!((n("box_turns") - 18.0 * n("road_wheel_lock_to_lock") / (2.0 * std::f64::consts::PI)).abs() < 1e-12);
    // the passenger rack: 70 mm each way at 50 mm a turn is 2.8 turns
    assert!((n("rack_turns") - 2.8).abs() < 1e-12);
    assert_eq!(n("rack_ratio"), v["steering_ratio"].as_f64().expect("ratio"));
    // c = 2 pi a / N
    assert!((n("equivalent_rack_per_turn") - 2.0 * std::f64::consts::PI * n("steering_arm") / 18.0).abs() < 1e-15);
    let t = b["parking_wheel_torque"].as_array().expect("with --loads");
    assert!(t[0].as_f64().expect("box") > 0.0 && t[1].as_f64().expect("rack") > 0.0);
    let o = kingpin().args(["steer", &car, "--box-ratio", "0.5"]).assert().code(2);
    assert!(String::from_utf8_lossy(&o.get_output().stderr).contains("--box-ratio 0.5"));
}

/// Swamy et al.'s (2020) Table 3 overlaid on the FSAE linkage's toe difference: every row read,
/// the linkage interpolated inside its radius range, the report's toe chart with the table.
#[test]
fn a_toe_table_overlays_the_linkage() {
    let car = root().join("examples/vehicles/fsae.toml").display().to_string();
    let table = root().join("examples/fsae/swamy2020_table3_toe.csv").display().to_string();
    let dir = tmp("overlay");
    let rep = dir.join("rep");
    let v = json_of(&[
        "steer",
        &car,
        "--toe-overlay",
        &table,
        "--json",
        "--report",
        rep.to_str().expect("rep"),
    ]);
    let rows = v["toe_overlay"]["rows"].as_array().expect("rows");
    assert_eq!(rows.len(), 9);
    assert!((rows[0]["difference"].as_f64().expect("d").to_degrees() - 4.85).abs() < 1e-9);
    let inside: Vec<&serde_json::Value> = rows.iter().filter(|r| !r["linkage"].is_null()).collect();
    assert!(inside.len() >= 8, "{}", inside.len());
    let html = std::fs::read_to_string(rep.join("index.html")).expect("report");
    assert!(html.contains("given: swamy2020_table3_toe.csv"));
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "radius_m,outer_deg\n8,1\n").expect("write");
    let o = kingpin()
        .args(["steer", &car, "--toe-overlay", bad.to_str().expect("bad")])
        .assert()
        .code(2);
    assert!(String::from_utf8_lossy(&o.get_output().stderr).contains("bad.csv:2: give radius_m"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// The optional analyses reach the HTML reports too.
#[test]
fn the_new_quantities_are_in_the_reports() {
    let car = root().join("examples/vehicles/passenger.toml").display().to_string();
    let dir = tmp("extras");
    let (s, e) = (dir.join("steer"), dir.join("eps"));
    kingpin()
        .args([
            "steer",
            &car,
            "--transfer-at-g",
            "1",
            "--bank-deg",
            "10",
            "--turn-radius-m",
            "100",
            "--turn-speed-kph",
            "80",
        ])
        .args([
            "--loads",
            "--parking-at-deg",
            "30",
            "--wrench=-1000,2000,3000",
            "--box-ratio",
            "18",
            "--swamy-chain",
        ])
        .args(["--report", s.to_str().expect("s")])
        .assert()
        .success();
    let html = std::fs::read_to_string(s.join("index.html")).expect("steer report");
    for want in [
        "Further analyses asked for",
        "Banked left turn",
        "Barton &amp; Fieldhouse",
        "Swamy et al. (2020), Tables 4-7",
        "steering box of ratio 18",
    ] {
        assert!(
            html.contains(want) || html.contains(&want.replace("steering box", "Against a steering box")),
            "{want}"
        );
    }
    kingpin()
        .args([
            "eps",
            &car,
            "--lock-to-lock-s",
            "1.2",
            "--fx-left-n",
            "2000",
            "--report",
            e.to_str().expect("e"),
        ])
        .assert()
        .success();
    let html = std::fs::read_to_string(e.join("index.html")).expect("eps report");
    for want in ["Assist motor sizing", "textbook scalar forms", "Driving (+)", "the map is held at"] {
        assert!(html.contains(want), "{want}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A geometry-only vehicle file (no [mass], [roll], [tyre]): the static geometry and steer
/// kinematics, equal to the complete file's; what needs the rest refuses, naming it.
#[test]
fn a_geometry_only_vehicle_file() {
    let dir = tmp("geometry");
    std::fs::create_dir_all(&dir).expect("dir");
    let full = std::fs::read_to_string(root().join("examples/vehicles/passenger.toml")).expect("vehicle");
    let mut keep = Vec::new();
    let mut skip = false;
    for line in full.lines() {
        if line.starts_with('[') {
            skip = matches!(line.split_whitespace().next(), Some("[mass]" | "[roll]" | "[tyre]"));
        }
        if !skip {
            keep.push(line);
        }
    }
    let geo = dir.join("geometry.toml");
    std::fs::write(&geo, keep.join("\n")).expect("write");
    let g = json_of(&["steer", geo.to_str().expect("g"), "--json"]);
    assert_eq!(g["geometry_only"], serde_json::json!(["[mass]", "[roll]", "[tyre]"]));
    assert!(g.get("peak_ay").is_none() && g.get("toe").is_none());
    let car = root().join("examples/vehicles/passenger.toml").display().to_string();
    let f = json_of(&["steer", &car, "--json"]);
    for k in ["static_left", "static_toe", "bump", "roll", "ackermann", "steering_ratio"] {
        assert_eq!(g[k], f[k], "{k}");
    }
    // the linkage-only options still run; the report too
    let w = json_of(&["steer", geo.to_str().expect("g"), "--wrench=-1000,2000,3000,0,0,-40", "--json"]);
    assert!((w["wrench"]["kingpin"]["total"].as_f64().expect("total") + 213.70).abs() < 5e-3);
    let rep = dir.join("rep");
    kingpin()
        .args(["steer", geo.to_str().expect("g"), "--report", rep.to_str().expect("rep")])
        .assert()
        .success();
    assert!(std::fs::read_to_string(rep.join("index.html"))
        .expect("report")
        .contains("Ackermann"));
    for args in [vec!["steer", "--loads"], vec!["steer", "--transfer-at-g", "1"], vec!["eps"]] {
        let mut a = args.clone();
        a.insert(1, geo.to_str().expect("g"));
        let o = kingpin().args(&a).assert().code(2);
        assert!(
            String::from_utf8_lossy(&o.get_output().stderr).contains("which this geometry-only file leaves out"),
            "{args:?}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The steer reference as an option: with the lower arm held (Rill and most textbooks) the
/// S1 corner's full-lock angles fall by about 2 deg (its bump steer over the 12 mm the wheel
/// centre rises), with the contact point on the ground by a fraction; the JSON names it.
#[test]
fn the_steer_reference_is_an_option() {
    let car = root().join("examples/vehicles/passenger.toml").display().to_string();
    let at = |r: &str| -> (f64, f64, serde_json::Value) {
        let v = json_of(&["steer", &car, "--steer-reference", r, "--json"]);
        let last = v["ackermann"].as_array().expect("ack").last().expect("full").clone();
        (
            last["inner"].as_f64().expect("i").to_degrees(),
            last["outer"].as_f64().expect("o").to_degrees(),
            v["steer_reference"].clone(),
        )
    };
    let (ci, co, cr) = at("wheel-centre");
    let (ai, ao, ar) = at("lower-arm");
    let (pi, po, pr) = at("contact-patch");
    assert_eq!(
        (cr.as_str(), ar.as_str(), pr.as_str()),
        (Some("wheel-centre"), Some("lower-arm"), Some("contact-patch"))
    );
    assert!((ci - 36.99).abs() < 0.01 && (co - 34.90).abs() < 0.01, "{ci} {co}");
    assert!((ao - 32.91).abs() < 0.01 && (ai - 33.96).abs() < 0.01, "{ai} {ao}");
    assert!(
        (pi - ci).abs() < 1.5 && (po - co).abs() < 1.5 && (pi - ci).abs() > 1e-3,
        "{pi} {po}"
    );
}

/// `kingpin eval` reads what `kingpin convert` writes (TTC channel names, a units row).
#[test]
fn eval_reads_what_convert_writes() {
    let dir = tmp("convert-eval");
    std::fs::create_dir_all(&dir).expect("dir");
    let (csv, out) = (dir.join("run.csv"), dir.join("out.csv"));
    let dat = root().join("tests/fixtures/ttc/synthetic_cornering_subset.dat");
    kingpin().arg("convert").arg(&dat).arg("-o").arg(&csv).assert().success();
    let tir = root().join("tests/fixtures/ttc/truth_fsae_10in.tir");
    kingpin()
        .arg("eval")
        .arg(&tir)
        .arg("-i")
        .arg(&csv)
        .arg("-o")
        .arg(&out)
        .args(["--columns", "Fz,alpha"])
        .assert()
        .success();
    let text = std::fs::read_to_string(&out).expect("out");
    let input = std::fs::read_to_string(&csv).expect("csv");
    let header: Vec<&str> = input.lines().next().expect("header").split(',').collect();
    let (ifz, isa) = (
        header.iter().position(|h| *h == "FZ").expect("FZ"),
        header.iter().position(|h| *h == "SA").expect("SA"),
    );
    let rows: Vec<&str> = input.lines().skip(2).collect();
    assert_eq!(text.lines().count() - 1, rows.len());
    for (o, i) in text.lines().skip(1).zip(rows) {
        let (o, i): (Vec<f64>, Vec<&str>) = (o.split(',').map(|x| x.parse().expect("n")).collect(), i.split(',').collect());
        let (fz, sa): (f64, f64) = (i[ifz].parse().expect("fz"), i[isa].parse().expect("sa"));
        assert_eq!(o[0], fz.max(0.0), "the load passes through");
        assert!(
            (o[1] - sa).abs() <= 1e-12 || o[1].abs() < sa.abs(),
            "alpha as given (or limited): {} {sa}",
            o[1]
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `kingpin doe` on measured responses: Swamy et al. (2020) Table 2 as shipped, in --json (the
/// optimum at 0 deg, 10-11 psi; the best run the paper's first) and as a report.
#[test]
fn doe_from_measured_responses() {
    let csv = root().join("examples/doe/swamy2020_table2.csv").display().to_string();
    let v = json_of(&["doe", &csv, "--json"]);
    let x: Vec<f64> = v["objective"]["optimum"]
        .as_array()
        .expect("x")
        .iter()
        .map(|x| x.as_f64().expect("n"))
        .collect();
    assert_eq!(x[0], 0.0);
    assert!(x[1] > 10.0 && x[1] < 11.0, "{x:?}");
    assert_eq!(v["objective"]["best_run"], 1);
    assert_eq!(v["response"]["unit"], "N");
    assert_eq!(v["factors"][1]["unit"], "psi");
    let dir = std::env::temp_dir().join(format!("kingpin-doe-measured-report-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    kingpin().args(["doe", &csv, "--report"]).arg(&dir).assert().success();
    let html = std::fs::read_to_string(dir.join("index.html")).expect("report");
    assert!(html.contains("Design of experiments on measured peak Fy") && html.contains("pressure [psi]"));
    let _ = std::fs::remove_dir_all(&dir);
    // --goal min finds the other corner
    let v = json_of(&["doe", &csv, "--goal", "min", "--json"]);
    assert_eq!(v["objective"]["optimum"][0], 4.0);
    assert_eq!(v["objective"]["optimum"][1], 14.0);
}
