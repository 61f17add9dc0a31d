"""Contacts that are not circles from Python (issue 24): Geometry.from_family(shapes=...) is the
CLI's `vjsynth geometry --shape`, key for key; a Geometry's contacts give the shape's polygon and
rounding; a bad shape is an InputError naming shapes[k]; a rounded polygon read from a dict is
evaluated as the CLI evaluates its file."""
import json

import pytest

import vjsynth
from conftest import run_cli


def test_shapes_are_the_clis(tmp_path):
    g = vjsynth.Geometry.from_family("P2P2", theta_deg=60, shapes=["capsule:length=0.1", "c3=square:size=0.04,angle=10"])
    run_cli("geometry", "P2P2", "--theta", "60", "--shape", "capsule:length=0.1", "--shape", "c3=square:size=0.04,angle=10",
            "-o", tmp_path / "g.json")
    assert g.to_dict() == json.loads((tmp_path / "g.json").read_text())
    c1, c3 = g.contacts[0], g.contacts[2]
    assert c1["shape"] == "rounded_polygon" and c1["radius"] == 0.1 and len(c1["polygon"]) == 2
    assert c3["shape"] == "rounded_polygon" and len(c3["polygon"]) == 4
    out = json.loads(run_cli("eval", tmp_path / "g.json", "--json", "--play-probe", "0")[1])
    assert vjsynth.evaluate(g, play_probe=0).max_undesired_rotation_rad == out["max_undesired_rotation_rad"]


@pytest.mark.parametrize("shape, says", [("c9=capsule:length=0.1", 'no contact of the joint is named "c9"'),
                                          ("blob", "expected circle, capsule"),
                                          ("triangle:size=0", "triangle needs size > 0"),
                                          ("polygon:0,0;1,1;1,0;0,1", "not a shape: edges")])
def test_bad_shapes_name_the_field(shape, says):
    with pytest.raises(vjsynth.InputError) as e:
        vjsynth.Geometry.from_family("P2P2", shapes=["circle", shape])
    assert "shapes[1]" in str(e.value) and says in str(e.value)


def test_a_dict_with_a_rounded_polygon_reads_and_round_trips():
    d = vjsynth.Geometry.from_family("P2P2").to_dict()
    d["contacts"][0].update(shape="rounded_polygon", radius=0.05, polygon=[[-0.03, -0.02], [0.03, -0.02], [0.0, 0.03]])
    g = vjsynth.Geometry.from_dict(d)
    assert g.to_dict() == d
    d["contacts"][0]["polygon"] = [[0, 0], [1, 1], [1, 0], [0, 1]]
    with pytest.raises(vjsynth.InputError, match=r"contacts\[0\]\.polygon"):
        vjsynth.Geometry.from_dict(d)
