"""The examples run as a user runs them, and give what independent paths give (issue 14)."""
import csv
import importlib.util
import json
import os
import subprocess
import sys

import matplotlib.image
import pytest

from conftest import ROOT, run_cli

EXAMPLES = ROOT / "python" / "examples"


def run_example(name, *args):
    p = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], capture_output=True, text=True,
                       env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    return p.stdout


def test_doe_charts_draw_the_thesis_studies_as_vjsynth_doe_computes_them(tmp_path):
    run_example("doe_charts.py", tmp_path)
    for figure in ("figure_6_5", "figure_6_8"):
        image = matplotlib.image.imread(tmp_path / f"{figure}.png")
        assert image.shape[0] > 300 and image.shape[1] > 800
    effects = json.loads((tmp_path / "main_effects.json").read_text())
    # `vjsynth doe` runs the same studies through its own code (synth/search/doe.cpp)
    for figure, joint in (("figure_6_5", "P1P1"), ("figure_6_8", "P2P2")):
        _, out, _ = run_cli("doe", "--type", joint, "--json")
        doe = {f["factor"]: f["mean_rotation_deg"] for f in json.loads(out)["factors"]}
        names = {"radius": "radius", "theta": "theta_deg", "ch1": "ratio"}
        got = effects[figure]["mean_rotation_deg"]
        assert {names[k] for k in got} == set(doe)
        for k, means in got.items():
            assert means == pytest.approx(doe[names[k]], rel=1e-12), (figure, k)


def load_example(name):
    spec = importlib.util.spec_from_file_location(name, EXAMPLES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_dask_study_on_a_local_cluster_equals_a_serial_run(tmp_path):
    out = run_example("dask_study.py", tmp_path / "study.csv", "--workers", 2)
    assert "20 points on Dask" in out
    study = load_example("dask_study")
    with open(tmp_path / "study.csv") as f:
        rows = list(csv.DictReader(f))
    serial = [study.study_point(t, r) for t, r in study.points()]
    assert len(rows) == len(serial) == 20
    for row, want in zip(rows, serial):
        assert float(row["theta_deg"]) == want["theta_deg"] and float(row["radius"]) == want["radius"]
        for k in ("slice_deg", "reachable_deg", "reachable_upper_deg"):
            assert float(row[k]) == want[k], k  # repr round-trips a double exactly
        assert row["escapes"] == str(want["escapes"])
