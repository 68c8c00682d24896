"""Tests of the Python bindings against the `kingpin` command on the repository's fixtures.

The CLI binary is found through $KINGPIN_BIN, else target/release or target/debug of the
workspace (`.ci/run` builds it before running these tests).
"""

import csv
import io
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import kingpin

ROOT = pathlib.Path(__file__).resolve().parents[3]
TIR = ROOT / "tests/fixtures/tir/simscape__MagicFormula61_Paramerters.tir"
TRUTH = ROOT / "tests/fixtures/ttc/truth_fsae_10in.tir"


def cli_bin() -> str:
    env = os.environ.get("KINGPIN_BIN")
    if env:
        return env
    for sub in ("release", "debug"):
        p = ROOT / "target" / sub / "kingpin"
        if p.exists():
            return str(p)
    pytest.fail("the kingpin binary is needed: build it (cargo build -p kingpin-cli) or set KINGPIN_BIN")


def cli(*args, check=True):
    r = subprocess.run([cli_bin(), *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"kingpin {' '.join(map(str, args))}: {r.stderr}")
    return r


@pytest.fixture(scope="module")
def tire():
    return kingpin.Tire.from_tir(TIR)


def test_eval_matches_the_cli_on_the_shipped_sweep(tire):
    sweep = ROOT / "examples/sweep.csv"
    out = cli("eval", TIR, "--input", sweep).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    inp = list(csv.DictReader(open(sweep)))
    cols = {k: np.array([float(r[k]) for r in inp]) for k in inp[0]}
    got = tire.eval(cols["Fz"], cols["kappa"], cols["alpha"], cols["gamma"], cols["phit"], cols["Vx"], cols.get("P"))
    assert set(got) == set(kingpin.OUTPUTS) and len(kingpin.OUTPUTS) == 30
    for name in kingpin.OUTPUTS:
        want = np.array([float(r[name]) for r in rows])
        np.testing.assert_allclose(got[name], want, rtol=1e-14, atol=1e-12, err_msg=name)


def test_use_modes_match_the_cli(tire):
    table = "Fz,kappa,alpha,gamma,phit,Vx\n4000,0.05,0.1,0.02,0,16.6\n6000,-0.1,-0.05,0,0.01,10\n"
    for mode in (111, 121, 212):
        r = subprocess.run([cli_bin(), "eval", str(TIR), "-i", "-", "--use-mode", str(mode), "--json"],
                           input=table, capture_output=True, text=True, check=True)
        want = json.loads(r.stdout)
        got = tire.eval([4000, 6000], [0.05, -0.1], [0.1, -0.05], [0.02, 0.0], [0.0, 0.01], [16.6, 10.0], mode=mode)
        for i, row in enumerate(want):
            for k, v in row.items():
                if v is None:
                    assert np.isnan(got[k][i]), (mode, k)
                else:
                    assert got[k][i] == pytest.approx(v, rel=1e-14, abs=1e-12), (mode, k)


def test_broadcasting_shapes_and_values(tire):
    alpha = np.linspace(-0.2, 0.2, 12).reshape(3, 4)
    loads = np.array([2000.0, 4000.0, 6000.0, 8000.0])  # broadcasts along the last axis
    out = tire.eval(Fz=loads, kappa=0.0, alpha=alpha)
    assert out["Fy"].shape == (3, 4)
    for i in range(3):
        for j in range(4):
            one = tire.eval(Fz=loads[j], kappa=0.0, alpha=alpha[i, j])
            assert one["Fy"].shape == ()
            assert out["Fy"][i, j] == one["Fy"]
    # scalars give 0-d arrays; Vx and P default to LONGVL and the nominal pressure
    s = tire.eval(4000.0, 0.0, 0.05)
    assert s["Vx"] == pytest.approx(tire.param("LONGVL"))
    assert s["P"] == pytest.approx(tire.param("NOMPRES"))
    with pytest.raises(kingpin.KingpinError, match="broadcast"):
        tire.eval(np.ones(3), 0.0, np.ones(4))


def test_dtypes_and_strides(tire):
    a = np.linspace(-0.2, 0.2, 40)
    ref = tire.eval(4000.0, 0.0, a)["Fy"]
    # float32, integers, strided and transposed (non-contiguous) arrays
    assert np.allclose(tire.eval(np.float32(4000.0), 0, a.astype(np.float32))["Fy"], tire.eval(4000.0, 0.0, a.astype(np.float32).astype(np.float64))["Fy"])
    assert np.array_equal(tire.eval(np.int64(4000), np.int32(0), a)["Fy"], ref)
    big = np.linspace(-0.2, 0.2, 79)
    assert np.array_equal(tire.eval(4000.0, 0.0, big[::2])["Fy"], ref)
    m = np.stack([a, a])
    t = tire.eval(4000.0, 0.0, m.T)["Fy"]
    assert t.shape == (40, 2) and np.array_equal(t[:, 1], ref)
    # lists work too; complex and text do not
    assert np.array_equal(tire.eval([4000.0], [0.0], [0.05])["Fy"], tire.eval(4000.0, 0.0, [0.05])["Fy"])
    with pytest.raises(kingpin.KingpinError, match="not numeric"):
        tire.eval("heavy", 0.0, 0.1)
    with pytest.raises((kingpin.KingpinError, TypeError)):
        tire.eval(4000.0 + 1j, 0.0, 0.1)


def test_errors_carry_the_cli_messages(tire, tmp_path):
    # a non-finite input names its row as the CLI does (1-based, flattened)
    with pytest.raises(kingpin.KingpinError) as e:
        tire.eval([4000.0, 4000.0, 4000.0], 0.0, [0.0, 0.1, np.nan])
    table = "Fz,kappa,alpha,gamma,phit,Vx\n4000,0,0,0,0,16.6\n4000,0,0.1,0,0,16.6\n4000,0,NaN,0,0,16.6\n"
    r = subprocess.run([cli_bin(), "eval", str(TIR), "-i", "-"], input=table, capture_output=True, text=True)
    assert r.returncode == 2 and str(e.value) in r.stderr, (str(e.value), r.stderr)
    # a missing file, a bad property file, a bad mode
    with pytest.raises(kingpin.KingpinError) as e:
        kingpin.Tire.from_tir(tmp_path / "nope.tir")
    r = cli("tir", "show", tmp_path / "nope.tir", check=False)
    assert r.returncode == 2 and str(e.value) in r.stderr
    bad = tmp_path / "bad.tir"
    bad.write_text("[MODEL]\nFITTYP = 61\n[VERTICAL]\nFNOMIN = abc\n")
    with pytest.raises(kingpin.KingpinError, match="FNOMIN") as e:
        kingpin.Tire.from_tir(bad)
    assert str(e.value) in cli("tir", "show", bad, check=False).stderr
    with pytest.raises(kingpin.KingpinError, match="useMode"):
        tire.eval(4000.0, 0.0, 0.1, mode=999)
    with pytest.raises(kingpin.KingpinError):
        kingpin.read(tmp_path / "nothing.dat")


def test_to_tir_round_trip(tire, tmp_path):
    p = tmp_path / "out.tir"
    tire.to_tir(p)
    again = kingpin.Tire.from_tir(p)
    a = np.linspace(-0.3, 0.3, 31)
    assert np.array_equal(again.eval(5000.0, 0.02, a)["Fy"], tire.eval(5000.0, 0.02, a)["Fy"])
    assert tire.to_tir() == cli("tir", "convert", TIR, "-o", "-").stdout
    usable, findings = tire.check()
    assert usable and all(len(f) == 2 for f in findings)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    d = tmp_path_factory.mktemp("data")
    p = d / "run.dat"
    cli("synth", TRUTH, "-o", p, "--loads", "300,700,1100", "--pressures-kpa", "83", "--inclinations-deg", "0,2")
    return p


def test_read_matches_inspect(run):
    d = kingpin.read(run)
    info = json.loads(cli("inspect", run, "--json").stdout)
    assert len(d) == info["samples"]
    assert len(d.segments) == len(info["segments"])
    for mine, theirs in zip(d.segments, info["segments"]):
        for k in ("start", "end", "kind", "swept", "load_n", "pressure_pa", "inclination_rad", "speed_mps"):
            assert mine[k] == theirs[k], k
    fy = d.signal("Fy")
    assert fy.dtype == np.float64 and fy.shape == (len(d),)
    # SAE in the file, ISO-W here: the same numbers the CLI converts to
    csv_path = run.with_suffix(".csv")
    cli("convert", run, "-o", csv_path)
    back = kingpin.read(csv_path)
    np.testing.assert_allclose(back.signal("Fy"), fy, rtol=1e-12, atol=1e-9)
    assert d.meta["convention"] == "Sae" and back.meta["convention"] == "IsoW"


def test_fit_gives_the_cli_tyre(run, tmp_path):
    tire, report = kingpin.fit(kingpin.read(run), stages=["fy0", "mz0"], seed=3)
    out = tmp_path / "cli.tir"
    cli("fit", run, "-o", out, "--stages", "fy0,mz0", "--seed", "3")
    assert tire.to_tir() == out.read_text(), "the same inputs and seed give the same file"
    assert report["usable"]
    names = [s["report"]["name"] for s in report["stages"]]
    assert "fy0 nominal" in names and any(n.startswith("mz0") for n in names)
    assert all(s["report"]["quality"]["r2"] > 0.99 for s in report["stages"] if s["family"] == "fy0")
    with pytest.raises(kingpin.KingpinError, match="unknown or not yet supported stage"):
        kingpin.fit(run, stages=["fz9"])
    with pytest.raises(kingpin.KingpinError, match="mf61"):
        kingpin.fit(run, model="mf99")


def test_select_fits_the_selection_as_the_cli(run, tmp_path):
    d = kingpin.read(run)
    n = len(d.segments)
    sel = d.select(loads_n=[700, 1100], inclinations_deg=[0])
    kinds = [s["kind"] for s in sel.segments]
    assert kinds.count("excluded") == n - 2, kinds
    assert all(s["kind"] == "excluded" or (abs(s["inclination_rad"]) < 1e-3 and s["load_n"] > 600) for s in sel.segments)
    assert sel.notes and "leaves out" in sel.notes[0]
    # chained, and excluding by number
    first_kept = next(i for i, k in enumerate(kinds) if k != "excluded") + 1
    one = sel.select(exclude={"sweeps": [first_kept]})
    assert [s["kind"] for s in one.segments].count("excluded") == n - 1
    # the fit of the selection is the CLI's with the same --only
    tire, report = kingpin.fit(sel, stages=["fy0"], seed=1, starts=1)
    out = tmp_path / "sel.tir"
    cli("fit", run, "-o", out, "--stages", "fy0", "--seed", "1", "--starts", "1", "--only", "load-n=700,1100", "--only", "ia-deg=0")
    assert tire.to_tir() == out.read_text()
    whole, _ = kingpin.fit(d, stages=["fy0"], seed=1, starts=1)
    assert whole.to_tir() != tire.to_tir(), "the selection, not the whole file again"
    with pytest.raises(kingpin.KingpinError, match="no sweep of the data is at it"):
        d.select(pressures_kpa=[150])
    with pytest.raises(kingpin.KingpinError, match="unknown key"):
        d.select(exclude={"tread": [1]})


def test_characteristics_match_analyze():
    t = kingpin.Tire.from_tir(TRUTH)
    c = kingpin.characteristics(t, loads=[300.0, 700.0, 1100.0])
    a = json.loads(cli("analyze", TRUTH, "--loads", "300,700,1100", "--json").stdout)
    mine = {round(l["load"]): l for l in c["loads"]}
    assert len(mine) == 3
    theirs = a["tyres"][0]["loads"]
    assert len(theirs) == 3
    for l in theirs:
        m = mine[round(l["load"])]
        for k in ("fy_peak", "alpha_fy_peak", "cornering_stiffness", "mu_y", "mz_peak", "camber_stiffness", "energy_to_peak"):
            assert m[k] == pytest.approx(l[k], rel=1e-12), k
    assert c["load_sensitivity_y"] == a["tyres"][0]["load_sensitivity_y"]


def same(a, b, path="$"):
    """The Python result equals the CLI's JSON (arrays where the JSON has lists of numbers)."""
    if isinstance(a, np.ndarray):
        b = [np.nan if v is None else v for v in b] if isinstance(b, list) and any(v is None for v in b) else b
        np.testing.assert_allclose(a, np.asarray(b, dtype=np.float64), rtol=1e-12, atol=0, err_msg=path)
    elif isinstance(a, dict):
        assert a.keys() == b.keys(), path
        for k in a:
            same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, f"{path}[{i}]")
    elif isinstance(a, float) and isinstance(b, (int, float)):
        assert a == pytest.approx(b, rel=1e-12, abs=0), path
    else:
        assert a == b, path


VEHICLE = ROOT / "examples/vehicles/passenger.toml"


def test_steer_matches_the_cli():
    mine = kingpin.steer(VEHICLE, loads=True, speed_kph=40.0)
    theirs = json.loads(cli("steer", VEHICLE, "--loads", "--speed-kph", "40", "--json").stdout)
    same(mine, theirs)
    assert isinstance(mine["bump"], np.ndarray) and mine["bump"].ndim == 2
    # named columns in the text's units: toe-in per heave in deg and mm, as the CLI prints
    t = mine["tables"]
    np.testing.assert_allclose(t["bump"]["heave_mm"], mine["bump"][:, 0] * 1e3)
    np.testing.assert_allclose(t["bump"]["toe_in_deg"], np.degrees(mine["bump"][:, 1]))
    assert t["ackermann"]["inner_deg"].shape == (len(mine["ackermann"]),)
    need = t["toe"]["need_deg"]
    assert isinstance(need, np.ndarray) and need.dtype == np.float64
    text = cli("steer", VEHICLE).stdout
    assert f"{need[0]:.3f}" in text
    # a NaN of the table (the linkage cannot reach the tightest radius) is NaN, not None
    assert isinstance(t["toe"]["linkage_deg"], np.ndarray)
    with pytest.raises(kingpin.KingpinError, match="ay_g|unknown field"):
        kingpin.steer(VEHICLE, ay=1.0)


def test_eps_matches_the_cli_and_gives_columns():
    mine = kingpin.eps(VEHICLE, speeds_kph=[30.0], steer_max_deg=30.0, model="tyre")
    theirs = json.loads(cli("eps", VEHICLE, "--speeds-kph", "30", "--steer-max-deg", "30", "--model", "tyre", "--json").stdout)
    same(mine, theirs)
    cols = kingpin.columns(mine["map"])
    assert cols["wheel_torque"].shape == (61,)  # -30 to 30 deg in 1 deg steps
    coarse = kingpin.eps(VEHICLE, speeds_kph=[30.0], steer_max_deg=30.0, step_deg=5.0)
    assert kingpin.columns(coarse["map"])["wheel_torque"].shape == (13,)
    np.testing.assert_array_equal(cols["rack_parts_0"], [p["rack_parts"][0] for p in theirs["map"]])
    # named columns in the text's units
    t = mine["tables"]["map"]
    np.testing.assert_allclose(t["steering_wheel_deg"], np.degrees(cols["steering_wheel"]))
    np.testing.assert_allclose(t["rack_from_fy_mz_n"], cols["rack_parts_1"])
    assert t["speed_kph"][0] == pytest.approx(30.0)
    with pytest.raises(kingpin.KingpinError, match="--friction"):
        kingpin.eps(VEHICLE, friction=-1.0)


def test_doe_matches_the_cli():
    f = ROOT / "examples/doe/fsae_camber_pressure.toml"
    same(kingpin.doe(f), json.loads(cli("doe", f, "--json").stdout))


def test_rig_matches_the_cli(tmp_path):
    truck = ROOT / "examples/truck_315_80R22.5.toml"
    for test in ("footprint", "stiffness"):
        same(kingpin.rig(truck, test), json.loads(cli("rig", truck, "--test", test, "--json").stdout))
    with pytest.raises(kingpin.KingpinError, match="output"):
        kingpin.rig(truck, "protocol")


def test_study_matches_the_cli(tmp_path):
    f = ROOT / "examples/fsae/study.toml"
    mine = kingpin.study(f, report=tmp_path / "py")
    theirs = json.loads(cli("study", f, "--report", tmp_path / "cli", "--json").stdout)
    assert mine["report"].endswith("index.html") and pathlib.Path(mine["report"]).exists()
    mine.pop("report"), theirs.pop("report")
    same(mine, theirs)


def test_lap_and_gg_match_the_cli():
    car = ROOT / "examples/laptime/gp2_openlapsim.toml"
    track = ROOT / "examples/laptime/openlapsim_track.txt"
    mine = kingpin.lap(car, track)
    theirs = json.loads(cli("lap", car, track, "--json").stdout)
    same(mine, theirs)
    assert isinstance(mine["speed_m_s"], np.ndarray) and mine["speed_m_s"].shape == (6951,)
    assert abs(mine["time_s"] / 121.054 - 1) < 0.02
    fs = ROOT / "examples/laptime/fs_car.toml"
    sk = kingpin.lap(fs, "skidpad")
    assert sk["start"] == "flying lap"
    g = kingpin.gg(fs, speeds_kph=[60.0], points=5)
    assert g["slices"][0]["ay"].shape == (5,)
    with pytest.raises(kingpin.KingpinError, match="step"):
        kingpin.lap(fs, "skidpad", step_m=-1.0)


def test_ymd_matches_the_cli():
    mine = kingpin.ymd(VEHICLE, speed_kph=80.0, grid=7)
    theirs = json.loads(cli("ymd", VEHICLE, "--speed-kph", "80", "--grid", "7", "--json").stdout)
    same(mine, theirs)
    a = kingpin.ymd_arrays(mine["diagram"])
    assert a["cn"].shape == (7, 7) and a["ay"].dtype == np.float64
    np.testing.assert_allclose(a["steer"][:, 0], mine["diagram"]["steers"])
