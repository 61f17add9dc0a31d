"""evaluate / reachable / Geometry against the CLI on the same inputs (issue 14)."""
import json

import numpy as np
import pytest

import vjsynth
from conftest import read_json, run_cli, without_timings


@pytest.fixture(scope="module")
def a2_file(tmp_path_factory):
    """Appendix A.2's joint as `vjsynth geometry P2P2` writes it."""
    path = tmp_path_factory.mktemp("a2") / "a2.json"
    run_cli("geometry", "P2P2", "-o", path)
    return path


def test_from_family_writes_the_cli_geometry_byte_for_byte(a2_file):
    assert vjsynth.Geometry.from_family("P2P2").to_json() == a2_file.read_text()
    p1 = vjsynth.Geometry.from_family("P1P2", 2, theta_deg=75, ch1=1.2, ch2=0.8, radius=0.05)
    _, out, _ = run_cli("geometry", "P1P2", "--variation", 2, "--theta", 75, "--ch1", 1.2, "--ch2", 0.8, "--radius", 0.05)
    assert p1.to_json() == out


def test_evaluation_equals_eval_json_key_for_key(a2_file):
    ev = vjsynth.evaluate(vjsynth.Geometry.from_file(str(a2_file)))
    _, out, _ = run_cli("eval", a2_file, "--json")
    assert without_timings(ev.to_dict()) == without_timings(json.loads(out))
    # the attributes are the same numbers as the dict's fields
    d = ev.to_dict()
    assert ev.max_undesired_rotation_rad == d["max_undesired_rotation_rad"]
    assert ev.reachable.rotation_upper_deg == d["reachable_rotation_upper_deg"]
    assert ev.reachable.escapes is False and ev.reachable.tight is True


def test_options_reach_the_library_as_on_the_command_line(a2_file):
    g = vjsynth.Geometry.from_file(str(a2_file))
    ev = vjsynth.evaluate(g, window=(-0.5, 0.3), samples=25, psi_limit_deg=30, reach_tol_deg=0.01)
    _, out, _ = run_cli("eval", a2_file, "--json", "--window=-0.5:0.3", "--samples", 25, "--psi-limit-deg", 30,
                        "--reach-tol-deg", 0.01)
    assert without_timings(ev.to_dict()) == without_timings(json.loads(out))
    slice_only = vjsynth.evaluate(g, reachable=False)
    _, out, _ = run_cli("eval", a2_file, "--json", "--no-reachable")
    assert slice_only.reachable is None
    assert without_timings(slice_only.to_dict()) == without_timings(json.loads(out))
    probed = vjsynth.evaluate(g, reachable=False, play_probe=1e-7)
    _, out, _ = run_cli("eval", a2_file, "--json", "--no-reachable", "--play-probe", 1e-7)
    assert without_timings(probed.to_dict()) == without_timings(json.loads(out))
    assert without_timings(probed.play_probe) == without_timings(json.loads(out)["play_probe"])
    assert probed.play_probe["play_rel"] == 1e-7 and probed.play_probe["degenerate"] is False
    unprobed = vjsynth.evaluate(g, reachable=False, play_probe=0)
    assert unprobed.play_probe is None and "play_probe" not in unprobed.to_dict()


def test_profile_columns_are_read_only_arrays_of_the_profile(a2_file):
    ev = vjsynth.evaluate(vjsynth.Geometry.from_file(str(a2_file)), reachable=False)
    prof, rows = ev.profile, ev.to_dict()["profile"]
    assert set(prof) == {"x", "psi_plus_rad", "psi_minus_rad", "translation", "desired_feasible"}
    for name, column in prof.items():
        assert isinstance(column, np.ndarray) and column.shape == (len(rows),)
        assert column.tolist() == [r[name] for r in rows]
        with pytest.raises(ValueError):
            column[0] = column[0]
    assert np.all(np.diff(prof["x"]) > 0)
    # the peak of the profile is the slice measure (its x refined, so the profile is at most it)
    assert np.max(np.maximum(prof["psi_plus_rad"], -prof["psi_minus_rad"])) <= ev.max_undesired_rotation_rad + 1e-12


def test_reachable_from_a_slice_equals_the_full_evaluation(a2_file):
    g = vjsynth.Geometry.from_file(str(a2_file))
    full = vjsynth.evaluate(g).reachable
    seeded = vjsynth.reachable(g, vjsynth.evaluate(g, reachable=False))
    alone = vjsynth.reachable(g)
    for r in (seeded, alone):
        assert without_timings(r.to_dict()) == without_timings(full.to_dict())
    other = vjsynth.Geometry.from_family("P2P2", radius=0.05)
    with pytest.raises(vjsynth.InputError, match="slice: expected an Evaluation of this Geometry"):
        vjsynth.reachable(other, vjsynth.evaluate(g, reachable=False))


def test_a_dict_round_trip_keeps_the_geometry(a2_file):
    g = vjsynth.Geometry.from_file(str(a2_file))
    again = vjsynth.Geometry.from_dict(g.to_dict())
    assert again.to_json() == g.to_json()
    assert g.theta_deg == pytest.approx(76.0, abs=0) and g.length_unit is None
    assert [c["name"] for c in g.contacts] == ["c1", "c2", "c3", "c4"]
    assert all(w["points"].shape[1] == 2 and w["closed"] for w in g.walls)
    assert g.generator["type"] == "P2P2"


def test_save_writes_what_the_cli_reads(tmp_path):
    g = vjsynth.Geometry.from_family("P1P1", 3, theta_deg=60, radius=0.08)
    g.save(str(tmp_path / "p1p1.json"))
    status, out, _ = run_cli("eval", tmp_path / "p1p1.json", "--json", "--no-reachable")
    assert status == 0
    assert json.loads(out)["max_undesired_rotation_rad"] == vjsynth.evaluate(g, reachable=False).max_undesired_rotation_rad


def test_synthesized_geometry_keeps_its_unit(tmp_path):
    d = vjsynth.Geometry.from_family("P2P2").to_dict()
    d["units"] = {"length": "mm"}
    g = vjsynth.Geometry.from_dict(d)
    assert g.length_unit == "mm" and vjsynth.evaluate(g, reachable=False).length_unit == "mm"


def test_the_library_lists_its_families():
    assert vjsynth.joint_types() == ["P1P1", "P1P2", "P2P1", "P2P2"]
    assert vjsynth.synthesizable_types() == ["P1P1", "P1P2", "P2P2"]
    assert vjsynth.__version__ == run_cli("--version")[1].split()[-1]


def test_geometry_and_spec_pickle_as_their_json(default_spec_path):
    import pickle
    g = vjsynth.Geometry.from_family("P1P1", 3, theta_deg=55, radius=0.07)
    assert pickle.loads(pickle.dumps(g)).to_json() == g.to_json()
    s = vjsynth.Spec.from_file(str(default_spec_path))
    back = pickle.loads(pickle.dumps(s))
    assert back.to_dict() == s.to_dict() and back.optimizer == s.optimizer


def test_clearance_opens_play_and_a_negative_one_is_refused():
    """from_family(clearance=c): the walls placed as for radius + c (issue 22, item 1)."""
    a2 = vjsynth.evaluate(vjsynth.Geometry.from_family("P2P2"), reachable=False).max_undesired_rotation_rad
    loose = vjsynth.Geometry.from_family("P2P2", clearance=0.01)
    assert loose.generator["parameters"]["clearance"] == 0.01
    assert all(c["radius"] == 0.1 for c in loose.contacts)
    assert vjsynth.evaluate(loose, reachable=False).max_undesired_rotation_rad > a2
    with pytest.raises(vjsynth.InputError, match="clearance: expected a play per side >= 0"):
        vjsynth.Geometry.from_family("P2P2", clearance=-0.01)


def test_a_wall_with_arcs_reads_back_and_evaluates_as_the_cli_does(tmp_path):
    """A dome: a half-circle arc (bulge 1) over two pins on a floor (tests/test_arc_walls.cpp has its
    closed form); Python's walls carry the bulges, and its evaluation is eval --json's."""
    d = {"theta_deg": 45,
         "walls": [{"points": [[-6.3, -5], [6.3, -5], [6.3, 0], [-6.3, 0]], "closed": True},
                   {"points": [[1.3, 0], [-1.3, 0], [-6.3, 0], [-6.3, 6.3], [6.3, 6.3], [6.3, 0]], "closed": True,
                    "bulges": [1, 0, 0, 0, 0, 0]}],
         "contacts": [{"name": "A", "center": [-0.5, 0.1], "radius": 0.1}, {"name": "B", "center": [0.5, 0.1], "radius": 0.1}],
         "window": [-0.1, 0]}
    g = vjsynth.Geometry.from_dict(d)
    assert g.walls[1]["bulges"] == [1, 0, 0, 0, 0, 0]
    assert g.walls[0]["bulges"] == [0, 0, 0, 0]
    path = tmp_path / "dome.json"
    g.save(str(path))
    assert vjsynth.Geometry.from_file(str(path)).walls[1]["bulges"] == [1, 0, 0, 0, 0, 0]
    ev = vjsynth.evaluate(g)
    _, out, _ = run_cli("eval", path, "--json")
    assert without_timings(ev.to_dict()) == without_timings(json.loads(out))
    assert 0.0 < ev.to_dict()["max_undesired_rotation_rad"] < 1.0
    with pytest.raises(vjsynth.InputError, match=r"walls\[1\]\.bulges\[0\]"):
        vjsynth.Geometry.from_dict({**d, "walls": [d["walls"][0], {**d["walls"][1], "bulges": [2, 0, 0, 0, 0, 0]}]})
