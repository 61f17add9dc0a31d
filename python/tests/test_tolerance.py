"""The tolerance analysis from Python (docs/tolerance.md): the CLI's document, key for key; shards that
are the whole study; the Dask example equal to a local run; bad requests refused as the CLI refuses them."""
import json
import os
import subprocess
import sys

import pytest

import vjsynth
from conftest import ROOT, run_cli, cli_errors, without_timings

REQUEST = {"bands": {"position": 0.002, "radius": 0.001, "offset": 0.002, "angle_deg": 0.05},
           "samples": 60, "worst_case_evaluations": 20}
STAGES = "seconds_by_stage"


def drop_stage_times(doc):
    return {k: v for k, v in without_timings(doc).items() if k != STAGES}


def geometry():
    return vjsynth.Geometry.from_family("P2P2", clearance=0.005)


def test_analyse_gives_the_document_vjsynth_tolerance_writes(tmp_path):
    g = geometry()
    (tmp_path / "g.json").write_text(g.to_json())
    (tmp_path / "g.tolerances.json").write_text(json.dumps({"tolerances": REQUEST}))
    status, _, err = run_cli("tolerance", tmp_path / "g.json", "-q", "-o", tmp_path / "out")
    assert status == 0, err
    cli = json.loads((tmp_path / "out" / "tolerance.json").read_text())
    py = vjsynth.analyse(g, "tolerance", REQUEST)
    assert drop_stage_times(py) == drop_stage_times(cli)
    assert vjsynth.analyses() == ["tolerance", "drive", "flex"]


def test_shards_of_samples_are_the_whole_studys_parts():
    g = geometry()
    whole = vjsynth.tolerance_samples(g, REQUEST, 0, 30)
    parts = vjsynth.tolerance_samples(g, REQUEST, 0, 12, threads=1) + vjsynth.tolerance_samples(g, REQUEST, 12, 18)
    assert parts == whole and [r["sample"] for r in whole] == list(range(30))
    doc = vjsynth.analyse(g, "tolerance", {**REQUEST, "samples": 30, "worst_case_evaluations": 0})
    assert doc["monte_carlo"]["blocked_fraction"] == sum(r["blocked"] for r in whole) / 30


def test_the_dask_example_equals_a_local_run(tmp_path):
    p = subprocess.run([sys.executable, str(ROOT / "python" / "examples" / "dask_tolerance.py"), str(tmp_path / "t.json"),
                        "--samples", "300", "--shard", "75", "--check"], capture_output=True, text=True, env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    assert "300 parts on Dask in 4 shards" in p.stdout
    assert json.loads((tmp_path / "t.json").read_text())["local_run_equal"] is True, p.stdout


def test_bad_requests_are_refused_as_the_cli_refuses_them(tmp_path):
    g = geometry()
    bad = {**REQUEST, "parameters": {"c9.x": 0.1}}
    with pytest.raises(vjsynth.InputError) as e:
        vjsynth.analyse(g, "tolerance", bad)
    assert "parameters.c9.x: no such parameter in this joint" in str(e.value)
    (tmp_path / "g.json").write_text(g.to_json())
    (tmp_path / "r.json").write_text(json.dumps({"tolerances": bad}))
    errors = cli_errors("tolerance", tmp_path / "g.json", "--request", tmp_path / "r.json", "-o", tmp_path / "o")
    assert any("parameters.c9.x: no such parameter in this joint" in m for m in errors), errors
    assert not (tmp_path / "o").exists()
    with pytest.raises(vjsynth.InputError, match="threads"):
        vjsynth.analyse(g, "tolerance", REQUEST, threads=-1)
    with pytest.raises(vjsynth.InputError, match="analysis: expected one of tolerance, drive, flex"):
        vjsynth.analyse(g, "friction", REQUEST)
    with pytest.raises(vjsynth.InputError, match="count"):
        vjsynth.tolerance_samples(g, REQUEST, 0, -1)
