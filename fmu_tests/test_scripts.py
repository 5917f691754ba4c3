"""The user scripts tools/sweep.py and tools/paper_study.py.

They run on whatever the FMU declares today: where an output is missing the scripts must say so
and leave the cell empty. The slowest test (a 2 x 2 grid on a 2-worker Dask LocalCluster plus
the 9 quick paper cases) takes about 15 s with the FMU of this build; none is marked slow.
"""
import csv
import itertools
import json
import math
import pathlib
import subprocess
import sys
import types

import pytest
from fmpy import read_model_description, simulate_fmu

TOOLS = pathlib.Path(__file__).resolve().parent.parent / "tools"
sys.path.insert(0, str(TOOLS))
import paper_study  # noqa: E402
import sweep  # noqa: E402

# A reduced route (the parameters this FMU has), so every case is short.
REDUCED = {"curve.tangent_length": 5.0, "curve.transition_length": 10.0, "curve.circle_length": 10.0,
           "track.modes": 4, "track.flexible": False, "wear.passes": 1,
           "contact.sample_spacing": 0.5, "contact.analysis_sample_spacing": 0.05}
STOP = 0.3  # s


def read_sweep_csv(path, fmu):
    """The sweep's rows keyed by variable name; its headers must carry each Real's SI unit."""
    variables = {v.name: v for v in read_model_description(fmu).modelVariables}
    rows = list(csv.DictReader(path.open()))
    out = []
    for w in rows:
        row = {}
        for head, value in w.items():
            name, _, unit = head.partition(" [")
            if name in variables and variables[name].type == "Real":
                assert unit == f"{sweep.unit_of(variables[name])}]", head
            row[name] = value
        out.append(row)
    return out


def run(script, *args, timeout=300):
    return subprocess.run([sys.executable, str(TOOLS / script), *args], capture_output=True,
                          text=True, timeout=timeout)


@pytest.fixture(scope="module")
def reduced(fmu):
    """The REDUCED start values this FMU has."""
    names = {v.name for v in read_model_description(fmu).modelVariables}
    return {n: x for n, x in REDUCED.items() if n in names}


def set_args(values):
    return [a for n, x in values.items() for a in ("--set", f"{n}={x}")]


# ---------------------------------------------------------------- sweep.py through the FMU

def test_sweep_grid_rows_match_direct_fmpy_runs_exactly(fmu, reduced, tmp_path):
    md = read_model_description(fmu)
    fixed = reduced
    speeds, heights = [20.0, 30.0], [0.1, 0.12]
    out = tmp_path / "grid.csv"
    args = ["--fmu", fmu, "--param", "speed=20,30", "--param", "superelevation=0.1,0.12",
            "--stop-time", str(STOP), "--workers", "2", "--out", str(out)] + set_args(fixed)
    r = run("sweep.py", *args)
    assert r.returncode == 0, r.stderr
    rows = read_sweep_csv(out, fmu)
    assert len(rows) == 4
    grid = sorted(itertools.product(speeds, heights))
    assert sorted((float(w["speed"]), float(w["superelevation"])) for w in rows) == grid
    outputs, _ = sweep.choose_outputs({v.name: v for v in md.modelVariables}, [])
    assert "position" in outputs
    for w in rows:
        assert w["error"] == ""
        case = dict(fixed, speed=float(w["speed"]), superelevation=float(w["superelevation"]))
        direct = simulate_fmu(fmu, start_values=case, stop_time=STOP, output=outputs)
        for n in outputs:  # exact: the same FMU, the same calls
            assert float(w[n]) == float(direct[n][-1]), n
        for n, x in fixed.items():  # the --set values are columns too
            assert (w[n] == str(x)) if isinstance(x, bool) else (float(w[n]) == float(x)), (n, w[n])


def test_sweep_on_an_existing_scheduler(fmu, reduced, tmp_path):
    from dask.distributed import LocalCluster
    out = tmp_path / "s.csv"
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None) as cl:
        r = run("sweep.py", "--fmu", fmu, "--scheduler", cl.scheduler_address, "--param", "speed=15,25",
                "--stop-time", "0.2", "--output", "position", "--no-progress", "--out", str(out),
                *set_args(reduced))
    assert r.returncode == 0, r.stderr
    rows = read_sweep_csv(out, fmu)
    assert [(w["speed"], w["error"]) for w in rows] == [("15.0", ""), ("25.0", "")]
    for w in rows:  # the same values as a direct run
        s = float(w["speed"])
        assert float(w["position"]) == simulate_fmu(fmu, start_values=dict(reduced, speed=s), stop_time=0.2,
                                                    output=["position"])["position"][-1]


def test_sweep_case_error_is_a_row_not_a_crash(fmu, reduced):
    # speed 500 m/s is outside the FMU's range: run_case (what every Dask task runs) must report
    # the FMU's reason in the error column.
    row = sweep.run_case(fmu, {"speed": 500.0}, ["position", "wheel[1].no_such_output"], 0.1)
    assert "speed" in row["error"] and "range" in row["error"], row
    assert math.isnan(row["position"]) and math.isnan(row["wheel[1].no_such_output"])
    good = sweep.run_case(fmu, dict(reduced, speed=10.0), ["position", "wheel[1].no_such_output"], 0.1)
    assert good["error"] == "" and math.isnan(good["wheel[1].no_such_output"])


def test_sweep_at_position_interpolates_to_the_section(fmu, reduced):
    # position(t) = v t on this route: the value at position S is S (tolerance 1e-9 m, round-off).
    row = sweep.run_case(fmu, dict(reduced, speed=10.0), ["position"], 1.3, at_position=12.345)
    assert row["error"] == ""
    assert abs(row["position"] - 12.345) < 1e-9
    assert abs(row["time"] - 1.2345) < 1e-9


@pytest.mark.parametrize("args, words", [
    (["--param", "no_such_parameter=1"], ["no_such_parameter"]),
    (["--param", "sped=1"], ["sped", "speed"]),
    (["--param", "speed=fast"], ["speed", "fast", "Real"]),
    (["--param", "speed=500"], ["speed", "500", "range"]),
    (["--param", "speed"], ["NAME=VALUE"]),
    (["--param", "position=1"], ["position", "output"]),
    (["--param", "speed=20", "--workers", "0"], ["--workers"]),
    (["--param", "speed=20", "--stop-time", "soon"], ["--stop-time"]),
    ([], ["no cases"]),
])
def test_sweep_bad_arguments_fail_clearly(fmu, tmp_path, args, words):
    r = run("sweep.py", "--fmu", fmu, "--out", str(tmp_path / "x.csv"), *args)
    assert r.returncode == 2, r.stderr
    assert "sweep: error:" in r.stderr and all(w in r.stderr for w in words), r.stderr
    assert not (tmp_path / "x.csv").exists()


def test_sweep_missing_fmu_and_bad_grid_file(fmu, tmp_path):
    r = run("sweep.py", "--fmu", str(tmp_path / "none.fmu"), "--param", "speed=20")
    assert r.returncode == 2 and "none.fmu" in r.stderr and "not found" in r.stderr, r.stderr
    bad = tmp_path / "grid.json"
    bad.write_text('{"speed": [20, 30],\n "superelevation": }')
    r = run("sweep.py", "--fmu", fmu, "--grid", str(bad))
    assert r.returncode == 2 and "grid.json, line 2" in r.stderr, r.stderr


# ---------------------------------------------------------------- sweep.py without the FMU

def fake_variables():
    def var(name, t="Real", causality="parameter", start="1", lo=None, hi=None, unit=None):
        return types.SimpleNamespace(name=name, type=t, causality=causality, start=start, min=lo,
                                     max=hi, declaredType=None, unit=unit)
    vs = [var("speed", lo="0", hi="100"), var("superelevation", lo="0", hi="0.2"),
          var("track.flexible", t="Boolean"), var("track.modes", t="Integer", lo="1", hi="50"),
          var("wheel_profile", t="String"), var("position", causality="output")]
    return {v.name: v for v in vs}


def test_grid_files_json_product_json_list_and_csv(tmp_path):
    v = fake_variables()
    (tmp_path / "p.json").write_text('{"speed": [20, 30], "track.modes": [2, 4, 8]}')
    cases = sweep.build_cases(v, [], str(tmp_path / "p.json"))
    assert cases == [{"speed": s, "track.modes": m} for s in (20.0, 30.0) for m in (2, 4, 8)]
    assert all(isinstance(c["track.modes"], int) for c in cases)
    (tmp_path / "l.json").write_text('[{"speed": 20, "track.flexible": "false"}, {"wheel_profile": "a.prw"}]')
    assert sweep.build_cases(v, [], str(tmp_path / "l.json")) == [
        {"speed": 20.0, "track.flexible": False}, {"wheel_profile": "a.prw"}]
    (tmp_path / "g.csv").write_text("speed,superelevation\n20,0.1\n\n30,0.12\n")
    assert sweep.build_cases(v, ["track.modes=3,5"], str(tmp_path / "g.csv")) == [
        {"speed": 20.0, "superelevation": 0.1, "track.modes": 3},
        {"speed": 20.0, "superelevation": 0.1, "track.modes": 5},
        {"speed": 30.0, "superelevation": 0.12, "track.modes": 3},
        {"speed": 30.0, "superelevation": 0.12, "track.modes": 5}]
    (tmp_path / "short.csv").write_text("speed,superelevation\n20\n")
    with pytest.raises(sweep.UsageError, match="short.csv, line 2"):
        sweep.build_cases(v, [], str(tmp_path / "short.csv"))
    with pytest.raises(sweep.UsageError, match=r"track.modes = 99 outside .*\[1, 50\]"):
        sweep.build_cases(v, ["track.modes=99"], None)


def test_default_outputs_are_the_declared_issue2_names_and_requested_missing_ones_stay():
    v = fake_variables()
    names, msgs = sweep.choose_outputs(v, [])
    assert names == ["position"] and msgs and "left out" in msgs[0]
    names, msgs = sweep.choose_outputs(v, ["wheel[1].normal_load", "position"])
    assert names == ["wheel[1].normal_load", "position"] and "empty columns" in msgs[0]
    assert sweep.analysis_name("wheel[3].max_pressure") == "wheel[3].analysis.max_pressure"
    assert sweep.analysis_name("position") is None


def test_time_at_position_is_linear_between_samples():
    r = {"time": [0.0, 1.0, 2.0], "position": [0.0, 10.0, 30.0]}
    assert sweep.time_at_position(r, 20.0) == 1.5  # exact in binary floating point
    with pytest.raises(ValueError, match="before the section at 31 m"):
        sweep.time_at_position(r, 31.0)


# ---------------------------------------------------------------- paper_study.py

TABLE1_LABELS = ["Normal load", "Lateral creep force", "Longitudinal creep force",
                 "Maximum normal pressure", "Maximum lateral traction", "Maximum longitudinal traction",
                 "Wear volume", "Contact area", "Stick area", "Slip area", "Lateral creepage",
                 "Longitudinal creepage", "Spin creepage", "Wheelset center lateral displacement",
                 "Wheelset attack angle"]


def read_table(path):
    rows = list(csv.reader(path.open()))
    return rows[0], rows[1:]


def test_paper_study_quick_writes_tables_and_plots(fmu, tmp_path):
    out = tmp_path / "study"
    r = run("paper_study.py", "--quick", "--fmu", fmu, "--out", str(out), "--workers", "2")
    assert r.returncode == 0, r.stderr
    head, rows = read_table(out / "table1_speed.csv")
    # Both profile pairs beside the paper's value, per case column.
    who = ("LM/CHN60", "S1002/60E1", "paper")
    assert head == ["quantity", "unit", "wheel/wheelset"] + [
        f"{s} v = {v} km/h" for v in (80, 100, 120) for s in who]
    assert [w[0] for w in rows] == [lab for lab in TABLE1_LABELS
                                    for _ in range(2 if lab.startswith("Wheelset") else 4)]
    by = {(w[0], w[2]): w for w in rows}
    # Published values of Table 1 (Jin et al. 2009), as printed there.
    assert by[("Normal load", "1")][5::3] == ["55.2", "60.4", "66.8"]
    assert by[("Maximum normal pressure", "1")][5::3] == ["882.2", "1459.1", "994.9"]
    assert by[("Wear volume", "4")][5::3] == ["0.000172", "0.000509", "0.00136"]
    assert by[("Wheelset attack angle", "2")][5::3] == ["-0.02", "-0.048", "-0.087"]
    assert by[("Stick area", "1")][5::3] == ["0", "11.2", "9.6"]
    head2, rows2 = read_table(out / "table2_cant.csv")
    assert head2[3:] == [f"{s} cant {c}" for c in ("1/40", "1/30", "1/20") for s in who]
    by2 = {(w[0], w[2]): w for w in rows2}
    assert by2[("Longitudinal creepage", "2")][5::3] == ["0.00337", "0.00342", "0.01103"]
    assert by2[("Wheelset center lateral displacement", "2")][5::3] == ["-6.28", "-5.625", "-5.66"]
    _h3, rows3 = read_table(out / "table_superelevation.csv")
    assert len(rows3) == len(rows) and len(_h3) == 3 + 3 * 6
    md_text = (out / "table1_speed.md").read_text()
    assert "| Normal load | kN | 1 |" in md_text and "Table 1" in md_text and "--quick" in md_text
    # Ours: filled exactly where the FMU declares the output (or its analysis twin).
    names = {v.name for v in read_model_description(fmu).modelVariables}
    for w in rows:
        q = next(x[1] for x in paper_study.ROWS if x[0] == w[0])
        kind = "wheelset" if w[0].startswith("Wheelset") else "wheel"
        name = f"{kind}[{w[2]}].{q}"
        has = name in names or sweep.analysis_name(name) in names
        assert all(c != "" for i, c in enumerate(w[3:]) if i % 3 != 2) == has, (name, w)
    # Each figure exists as a PNG or is listed as not drawn, with the reason, in summary.md.
    # Failed cases (a model error) are reported, each with its reason; at least one case ran.
    summary = (out / "summary.md").read_text()
    cases = list(csv.DictReader((out / "cases.csv").open()))
    failed = [c for c in cases if c["error"]]
    assert len(cases) == 18 and len(failed) < 18
    assert f"18 cases, {len(failed)} failed" in summary
    for c in failed:
        assert f"case {c['case']} failed: {c['error']}" in summary
    if failed:
        print("paper_study --quick: model errors in", [c["case"] for c in failed])
    for fig in ("fig16", "fig17", "fig18", "fig19", "fig20", "fig21", "fig22"):
        pngs = list(out.glob(f"{fig}_*.png"))
        assert pngs or (fig in summary or "figs 16-18" in summary), fig
        for p in pngs:
            assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    if "wheel[1].normal_load" in names:
        assert (out / "fig19_normal_load.png").is_file()


def test_paper_study_bad_arguments(tmp_path):
    r = run("paper_study.py", "--fmu", str(tmp_path / "none.fmu"), "--out", str(tmp_path / "o"))
    assert r.returncode == 2 and "paper_study: error:" in r.stderr and "none.fmu" in r.stderr, r.stderr
    r = run("paper_study.py", "--workers", "0", "--out", str(tmp_path / "o"))
    assert r.returncode == 2 and "--workers" in r.stderr, r.stderr


def fake_outputs():
    """A model with every table output (SI units) and rows for every study case, as tomorrow's
    FMU will give them: the table and plot code must convert and draw them."""
    v = fake_variables()
    for _l, q, _u, _f, si, kind in paper_study.ROWS:
        for k in range(1, 5 if kind == "wheel" else 3):
            n = f"{kind}[{k}].{q}"
            v[n] = types.SimpleNamespace(name=n, type="Real", causality="output", unit=si[0],
                                         declaredType=None, min=None, max=None, start=None)
    rows = {}
    for cols in paper_study.studies().values():
        for _l, cid, (kmh, h, _ct, cant) in cols:
            row = {f"wheel[{k}].normal_load": 50e3 + 1e3 * k + 100 * kmh + 1e4 * h for k in range(1, 5)}
            row.update({f"wheel[{k}].max_pressure": 1e9 * (1 + cant) for k in range(1, 5)})
            row.update({f"wheel[{k}].wear_volume": 5e-9 * k for k in range(1, 5)})
            row.update({"wheelset[1].attack_angle": math.pi / 180 * 0.085, "error": ""})
            for r, j in itertools.product((1, 2), range(1, 6)):
                row[f"rail[{r}].wear_y[{j}]"] = -0.02 + 0.01 * (j - 1)
                row[f"rail[{r}].wear_depth[{j}]"] = 1e-6 * j * r
            rows[cid] = row
    for r, j in itertools.product((1, 2), range(1, 6)):
        for q in ("wear_y", "wear_depth"):
            n = f"rail[{r}].{q}[{j}]"
            v[n] = types.SimpleNamespace(name=n, type="Real", causality="output", unit="m", declaredType=None)
    return v, rows


def test_paper_tables_and_plots_from_full_outputs(tmp_path):
    v, rows = fake_outputs()
    paper_study.write_tables(v, rows, tmp_path, quick=False)
    _h, t1 = read_table(tmp_path / "table1_speed.csv")
    by = {(w[0], w[2]): w for w in t1}
    # 50e3 + 1e3 + 100 * 80 + 1e4 * 0.1 N = 60 kN; unit conversions to the paper's units exact.
    assert by[("Normal load", "1")][3] == "60"
    assert by[("Maximum normal pressure", "2")][3] == "1025"       # 1e9 * (1 + 1/40) Pa in MPa
    assert by[("Wear volume", "3")][3] == "0.015"                  # 1.5e-8 m3/m in mm3/mm
    assert by[("Wheelset attack angle", "1")][3] == "0.085"        # rad -> deg
    assert by[("Lateral creep force", "1")][3] == ""               # not in the row: empty
    made, notes = paper_study.plot_trends(v, rows, tmp_path)
    assert made == ["fig19_normal_load.png", "fig20_max_pressure.png", "fig21_wear_volume.png"], notes
    made, notes = paper_study.plot_rail_wear(v, rows, tmp_path)
    assert made == ["fig22_rail_wear.png"] and notes == []
    for p in tmp_path.glob("fig*.png"):
        assert p.stat().st_size > 1000 and p.read_bytes()[:4] == b"\x89PNG"


def test_fields_files_csv_and_json_are_read(tmp_path):
    (tmp_path / "f.csv").write_text("# wheel 1\nx,y,pressure,slip\n0.001,0.002,5e8,1\n0.002,0.002,6e8,0\n")
    f = paper_study.read_fields(tmp_path / "f.csv")
    assert f["x"] == [0.001, 0.002] and f["pressure"] == [5e8, 6e8]
    (tmp_path / "f.json").write_text('[{"x": 1, "y": 2, "p": 3}, {"x": 4, "y": 5, "p": 6}]')
    f = paper_study.read_fields(tmp_path / "f.json")
    assert paper_study.pick(f, "pressure", "p") == [3, 6]
    assert paper_study.read_fields(tmp_path / "absent.csv") is None
    (tmp_path / "bad.csv").write_text("x,y\n1,oops\n")
    assert paper_study.read_fields(tmp_path / "bad.csv") is None


def test_sweep_parquet_output_or_a_clear_error_without_an_engine(fmu, reduced, tmp_path):
    import importlib.util
    out = tmp_path / "r.parquet"
    r = run("sweep.py", "--fmu", fmu, "--param", "speed=20,25", "--stop-time", "0.2",
            "--workers", "1", "--no-progress", "--out", str(out), *set_args(reduced))
    if not any(importlib.util.find_spec(m) for m in ("pyarrow", "fastparquet")):
        assert r.returncode == 2 and "Parquet needs pyarrow" in r.stderr, r.stderr
        return
    import pandas as pd
    assert r.returncode == 0, r.stderr
    df = pd.read_parquet(out)
    assert list(df["speed"]) == [20.0, 25.0] and list(df["error"]) == ["", ""]
    assert list(df["position"]) == [float(x) for x in
                                    (simulate_fmu(fmu, start_values=dict(reduced, speed=s), stop_time=0.2,
                                                  output=["position"])["position"][-1] for s in (20.0, 25.0))]


def test_fields_file_of_the_fmu_json_layout_and_plots(tmp_path):
    # The layout the FMU's ContactFields writes as JSON: x [nx], y_rail [ny], fields [j * nx + i].
    (tmp_path / "f.json").write_text(json.dumps({"wheel": 1, "s": 270.0, "nx": 2, "ny": 2,
                                                 "x": [0.1, 0.2], "y_rail": [1.0, 2.0],
                                                 "pressure": [1, 2, 3, 4], "state": [0, 1, 2, 2]}))
    f = paper_study.read_fields(tmp_path / "f.json")
    assert f["x"] == [0.1, 0.2, 0.1, 0.2] and f["y_rail"] == [1.0, 1.0, 2.0, 2.0]
    v = {"fields_file": None}
    (tmp_path / "fields").mkdir()
    for _l, cid, _s in paper_study.studies()["speed"]:
        pathlib.Path(paper_study.fields_path(tmp_path, cid)).write_text(
            "# wheel 1 at s = 270 m\ni,j,x_m,y_rail_m,pressure_pa,traction_long_pa,traction_lat_pa,state\n"
            "0,0,-1e-3,0,0,0,0,0\n1,0,0,0,9e8,2e8,1e7,1\n0,1,-1e-3,1e-3,8e8,2.4e8,1e7,2\n1,1,0,1e-3,7e8,2e8,1e7,2\n")
    made, notes = paper_study.plot_fields(v, tmp_path)
    assert made == ["fig16_pressure.png", "fig17_longitudinal_traction.png", "fig18_stick_slip.png"], notes


def test_contact_patches_are_counted_on_the_whole_grid():
    # A 5 x 7 grid with two patches in rows 0-1 and 5-6 (rows 2-4 out of contact): two, the
    # larger first; rows 0-1 alone touch, so one.
    x = [0.1 * (e % 5) for e in range(35)]
    y = [0.1 * (e // 5) for e in range(35)]
    inside = [e for e in range(35) if e // 5 in (0, 1) or (e // 5 in (5, 6) and e % 5 < 2)]
    groups = paper_study.patches(x, y, inside)
    assert [len(g) for g in groups] == [10, 4]
    assert len(paper_study.patches(x, y, [e for e in inside if e < 10])) == 1


# ---------------------------------------------------------------- paper_study.py --irregularity

@pytest.mark.parametrize("args,words", [
    (["--irregularity", "fra7"], ["--irregularity fra7", "german_low"]),
    (["--irregularity", "fra4", "--seeds", "0"], ["--seeds 0", "1 or more"]),
    (["--seeds", "3"], ["--seeds", "only with --irregularity"]),
])
def test_paper_study_irregularity_arguments_are_checked(args, words):
    with pytest.raises(sweep.UsageError) as e:
        paper_study.arguments(args)
    for w in words:
        assert w in str(e.value), str(e.value)
    a = paper_study.arguments(["--irregularity", "german_high"])
    assert (a.irregularity, a.seeds) == ("german_high", 5)
    a = paper_study.arguments([])
    assert (a.irregularity, a.seeds) == (None, None), "the default: the ideal track"


def test_paper_study_means_and_spreads_over_seeds():
    rows = {("c1", 1): {"wheel[1].normal_load": 50e3, "error": None, "wall_time_s": 1.0},
            ("c1", 2): {"wheel[1].normal_load": 54e3, "error": None, "wall_time_s": 2.0},
            ("c1", 3): {"wheel[1].normal_load": 1e9, "error": "lost contact", "wall_time_s": 0.5},
            ("c2", 1): {"wheel[1].normal_load": 40e3, "error": None, "wall_time_s": 1.0},
            ("c3", 1): {"error": "diverged", "wall_time_s": 1.0}}
    mean, spread = paper_study.over_seeds(rows)
    assert mean["c1"]["wheel[1].normal_load"] == 52e3 and mean["c1"]["seeds"] == 2
    assert spread["c1"]["wheel[1].normal_load"] == pytest.approx(math.sqrt(8e6), rel=1e-12)
    assert mean["c1"]["error"] is None and mean["c1"]["wall_time_s"] == 3.5
    assert math.isnan(spread["c2"]["wheel[1].normal_load"]), "one seed: no spread"
    assert mean["c3"]["seeds"] == 0 and "seed 1: diverged" in mean["c3"]["error"]


def test_paper_study_irregularity_runs_one_seed_per_job(fmu, tmp_path, monkeypatch):
    """The jobs of --irregularity: every case once per seed with the spectrum and the seed set,
    the fields of seed 1 only; one tiny case really run through the FMU (a 1 s stop on the quick
    route) differs from the ideal track's. (german_low: with fra4 at full scale, down to 1 m
    wavelengths, the quick case's rigid track lets wheelset 1 lose contact within the second.)"""
    variables, _md = sweep.read_variables(fmu)
    jobs = []
    monkeypatch.setattr(sweep, "run_case", lambda *job: jobs.append(job) or {"error": "", "wall_time_s": 0.0})
    rows = paper_study.run_all(pathlib.Path(fmu), variables, tmp_path, True, 1, ("en",), ("german_low", 2))
    cases = {cid for _l, cid, _s in sum(paper_study.studies("en").values(), [])}
    assert set(rows) == {(c, k) for c in cases for k in (1, 2)}
    assert len(jobs) == 2 * len(cases)
    for job in jobs:
        sv = job[1]
        assert sv["track.irregularity_spectrum"] == "german_low" and sv["track.irregularity_seed"] in (1, 2)
        assert "fields_file" not in sv or sv["track.irregularity_seed"] == 1
    monkeypatch.undo()
    sv = dict(jobs[0][1], **{"fields_file": ""})
    names = ["wheel[1].normal_load"]
    rough = sweep.run_case(fmu, sv, names, 1.0, False, None, None)
    ideal = sweep.run_case(fmu, dict(sv, **{"track.irregularity_spectrum": "none"}), names, 1.0, False,
                           None, None)
    assert not rough["error"] and not ideal["error"], (rough["error"], ideal["error"])
    assert rough["wheel[1].normal_load"] != ideal["wheel[1].normal_load"]
