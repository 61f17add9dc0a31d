"""synthesize / compare / Spec against the CLI on the default spec (issue 14)."""
import pytest

import vjsynth
from conftest import read_json, run_cli, without_timings


@pytest.fixture(scope="module")
def cli_compare(tmp_path_factory, default_spec_path):
    """`vjsynth compare specs/default.json`, once: its folder of outputs."""
    out = tmp_path_factory.mktemp("compare")
    run_cli("compare", default_spec_path, "-o", out, "-q")
    return out


@pytest.fixture(scope="module")
def spec(default_spec_path):
    return vjsynth.Spec.from_file(str(default_spec_path))


def test_spec_reads_as_the_cli_reads_it(spec):
    assert spec.name == "default" and spec.types == ["P1P1", "P1P2", "P2P2"]
    assert spec.theta_deg == pytest.approx(60.0, rel=1e-15)
    assert spec.optimizer == {"algorithm": "auto", "max_evaluations": 240, "tolerance": 1e-4, "seed": 7}
    assert vjsynth.Spec.from_dict(spec.to_dict()).to_dict() == spec.to_dict()


def test_synthesize_equals_the_clis_summary_and_geometry(spec, cli_compare):
    lines = []
    result = vjsynth.synthesize(spec, "P2P2", progress=lines.append)
    assert without_timings(result.to_dict()) == without_timings(read_json(cli_compare / "P2P2" / "summary.json"))
    assert result.geometry.to_json() == (cli_compare / "P2P2" / "geometry.json").read_text()
    assert result.ok and result.status_words in ("ok", "budget used")
    assert result.objective_deg == pytest.approx(result.objective_rad * 57.29577951308232, rel=1e-15)
    assert set(result.design) == set(result.to_dict()["design"])
    assert lines and all(isinstance(line, str) for line in lines)
    # the result's evaluation is the design's: evaluating its geometry again gives the same slice
    again = vjsynth.evaluate(result.geometry, reachable=False)
    assert again.max_undesired_rotation_rad == result.evaluation.max_undesired_rotation_rad


def test_compare_equals_the_clis_comparison(spec, cli_compare):
    c = vjsynth.compare(spec)
    assert c.rows == read_json(cli_compare / "comparison.json")
    assert c.markdown() == (cli_compare / "comparison.md").read_text()
    assert [r.type for r in c.results] == spec.types
    assert c.recommended == next(r["type"] for r in c.rows if r["recommended"])
    # a type that breaks a constraint has no objective, as summary.json has null
    for r in c.results:
        assert (r.objective_rad is None) == (not r.ok)


def test_an_exception_in_progress_is_raised_after_the_run(spec):
    calls = []

    def progress(line):
        calls.append(line)
        raise RuntimeError("stop here")

    small = vjsynth.Spec.from_dict({**spec.to_dict(), "optimizer": {"max_evaluations": 20}})
    with pytest.raises(RuntimeError, match="stop here"):
        vjsynth.synthesize(small, "P2P2", progress=progress)
    assert len(calls) == 1  # later lines are not passed on once it has raised
