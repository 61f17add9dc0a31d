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


def test_a_spec_gives_contacts_their_own_shapes_and_the_summary_says_what_governs(default_spec_path):
    """A spec's contact_shapes from Python: c1 a capsule whose length synthesis searches, c3 a fixed
    rounded triangle, the others circles; summary's contacts name each shape and which check
    governs its size (docs/model.md section 7), as the CLI writes it."""
    d = json.loads(default_spec_path.read_text())
    d.update(types=["P2P2"], optimizer={"max_evaluations": 30},
             contact_shapes={"c1": {"kind": "capsule", "size": {"min": 0.5, "max": 3}}, "c3": {"kind": "triangle", "size": 1.5}})
    result = vjsynth.synthesize(vjsynth.Spec.from_dict(d), "P2P2")
    assert result.ok
    assert 0.5 <= result.design["shape_size_c1"] <= 3
    contacts = result.to_dict()["contacts"]
    assert [c["shape"] for c in contacts] == ["rounded_polygon", "circle", "rounded_polygon", "circle"]
    for c in contacts:
        assert c["governs"] in ("hertz", "face_pressure", "shear", None)
        assert c["peak_pressure_MPa"] == max(c["peak_hertz_pressure_MPa"], c["peak_face_pressure_MPa"])
    with pytest.raises(vjsynth.InputError) as e:
        vjsynth.Spec.from_dict({**d, "contact_shapes": {"c7": {"kind": "square", "size": 1}}})
    assert "contact_shapes.c7" in str(e.value) and "P2P2 has c1 to c4" in str(e.value)
