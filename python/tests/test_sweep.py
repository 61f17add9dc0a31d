"""sweep against `vjsynth sweep` and `merge` (issue 14)."""
import numpy as np
import pytest

import vjsynth
from conftest import run_cli


@pytest.fixture(scope="module")
def spec(default_spec_path):
    return vjsynth.Spec.from_file(str(default_spec_path))


def test_sweep_csv_is_the_clis_byte_for_byte(spec, default_spec_path, tmp_path):
    run_cli("sweep", default_spec_path, "--vary", "radius=0.5:2.5:2", "--vary", "theta=50:70:3", "--types", "P1P1,P2P2",
            "-o", tmp_path, "-q")
    s = vjsynth.sweep(spec, ["radius=0.5:2.5:2", "theta=50:70:3"], types=["P1P1", "P2P2"])
    assert s.to_csv() == (tmp_path / "sweep.csv").read_text()
    assert len(s) == 12 and s.index.tolist() == list(range(12))
    assert s.chart_svg("P2P2") == (tmp_path / "P2P2_heatmap.svg").read_text()
    assert s.type == ["P1P1"] * 6 + ["P2P2"] * 6
    assert s.values("radius").tolist()[:4] == [0.5, 0.5, 0.5, 2.5]  # the first factor varies slowest
    np.testing.assert_array_equal(s.factors["theta"], [50.0, 60.0, 70.0])
    assert s.rotation_deg.dtype == np.float64 and s.built.dtype == np.bool_
    with pytest.raises(vjsynth.InputError, match='factor: expected one of radius, theta, got "ch1"'):
        s.values("ch1")


def test_values_given_as_a_dict_make_the_same_sweep(spec):
    as_text = vjsynth.sweep(spec, "radius=1:2:3", types=["P2P2"])
    as_values = vjsynth.sweep(spec, {"radius": np.array([1.0, 1.5, 2.0])}, types=["P2P2"])
    assert as_values.to_csv() == as_text.to_csv()


def test_shards_merged_by_the_cli_are_the_whole_sweep(spec, tmp_path):
    whole = vjsynth.sweep(spec, ["radius=0.5:2.5:5"], types=["P2P2", "P1P2"])
    parts = []
    for i in range(3):
        part = vjsynth.sweep(spec, ["radius=0.5:2.5:5"], types=["P2P2", "P1P2"], shard=(i, 3), threads=1)
        assert part.sweep_id == whole.sweep_id and set(part.index % 3) == {i}
        parts.append(tmp_path / f"part{i}.csv")
        parts[-1].write_text(part.to_csv())
    status, merged, _ = run_cli("merge", *parts)
    assert status == 0 and merged == whole.to_csv()


def test_progress_counts_every_point(spec):
    seen = []
    vjsynth.sweep(spec, "radius=1:2:4", types=["P2P2"], threads=2, progress=lambda done, total: seen.append((done, total)))
    assert sorted(seen) == [(k, 4) for k in range(1, 5)]
