"""Bad input raises vjsynth.InputError with the CLI's exit-2 messages and field paths (issue 14)."""
import json
import math

import pytest

import vjsynth
from conftest import cli_errors

BAD_GEOMETRIES = {
    "angle and lists": {"theta_deg": 95, "walls": [], "contacts": [{"name": "a", "center": [0, 0], "radius": -1}]},
    "missing everything": {},
    "unknown field": {"theta_deg": 60, "walls": [{"points": [[0, 0], [1, 0]]}], "contacts": [{"name": "a", "center": [0, 1], "radius": 0.1}],
                      "colour": "red"},
    "wrong types": {"theta_deg": "60", "walls": [{"points": [[0, "x"]]}], "contacts": [{"name": 3, "center": [0], "radius": 0.1}]},
    "huge coordinate": {"theta_deg": 60, "walls": [{"points": [[0, 0], [1e12, 0]]}], "contacts": [{"name": "a", "center": [0, 1], "radius": 0.1}]},
}


@pytest.mark.parametrize("name", sorted(BAD_GEOMETRIES))
def test_geometry_errors_are_the_cli_errors(name, tmp_path):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(BAD_GEOMETRIES[name]))
    expected = cli_errors("eval", path)
    with pytest.raises(vjsynth.InputError) as file_error:
        vjsynth.Geometry.from_file(str(path))
    assert file_error.value.problems == expected
    assert str(file_error.value) == "\n".join(expected)
    assert isinstance(file_error.value, ValueError)
    # from a dict: the same problems, the source named instead of the file
    with pytest.raises(vjsynth.InputError) as dict_error:
        vjsynth.Geometry.from_dict(BAD_GEOMETRIES[name], source=str(path))
    assert dict_error.value.problems == expected


def test_spec_errors_are_the_cli_errors(tmp_path, default_spec_path):
    spec = json.loads(default_spec_path.read_text())
    spec["theta_deg"] = 120
    spec["types"] = ["P1P1", "P9P9"]
    spec["channels"]["ch1"]["min"] = -3
    spec["optimizer"]["algorithm"] = "simplex"
    del spec["thickness"]
    path = tmp_path / "bad_spec.json"
    path.write_text(json.dumps(spec))
    expected = cli_errors("synth", path)
    assert len(expected) >= 5
    with pytest.raises(vjsynth.InputError) as e:
        vjsynth.Spec.from_file(str(path))
    assert e.value.problems == expected
    with pytest.raises(vjsynth.InputError) as e:
        vjsynth.Spec.from_dict(spec, source=str(path))
    assert e.value.problems == expected


def cli_to_python(problems):
    """The CLI's messages with the option spelled as the keyword: --psi-limit-deg -> psi_limit_deg."""
    out = []
    for p in problems:
        field, rest = p.split(": ", 1)
        field = {"--theta": "theta_deg", "TYPE": "type"}.get(field, field.lstrip("-").replace("-", "_"))
        out.append(field + ": " + rest)
    return out


def test_evaluate_keywords_get_the_eval_options_messages(tmp_path):
    g = vjsynth.Geometry.from_family("P2P2")
    g.save(str(tmp_path / "a2.json"))
    expected = cli_errors("eval", tmp_path / "a2.json", "--psi-limit-deg", 200, "--samples", 1, "--reach-tol-deg", -1,
                          "--reach-max-work", 5)
    assert len(expected) == 4
    with pytest.raises(vjsynth.InputError) as e:
        vjsynth.evaluate(g, psi_limit_deg=200, samples=1, reach_tol_deg=-1, reach_max_work=5)
    assert e.value.problems == cli_to_python(expected)
    with pytest.raises(vjsynth.InputError, match=r"window: expected LO < HI"):
        vjsynth.evaluate(g, window=(1.0, -1.0))
    with pytest.raises(vjsynth.InputError, match=r"window: expected LO < HI, both within \+-1e9"):
        vjsynth.evaluate(g, window=(0.0, math.inf))


def test_from_family_gets_the_geometry_commands_messages():
    expected = cli_errors("geometry", "P2P2", "--ch1", -1, "--theta", 95)
    with pytest.raises(vjsynth.InputError) as e:
        vjsynth.Geometry.from_family("P2P2", ch1=-1, theta_deg=95)
    assert e.value.problems == cli_to_python(expected)
    expected = cli_errors("geometry", "P1P1", "--variation", 7)
    with pytest.raises(vjsynth.InputError) as e:
        vjsynth.Geometry.from_family("P1P1", 7)
    assert e.value.problems == cli_to_python(expected)
    with pytest.raises(vjsynth.InputError, match=r'type: expected one of P1P1, P1P2, P2P1, P2P2, got "P3P3"'):
        vjsynth.Geometry.from_family("P3P3")
    with pytest.raises(vjsynth.InputError, match=r"radii\[1\]: expected a number >= 0 and at most 1e6, got -0.5"):
        vjsynth.Geometry.from_family("P2P2", radii=[0.1, -0.5, 0.1, 0.1])
    with pytest.raises(vjsynth.InputError, match="P2P2: expected 4 radii"):
        vjsynth.Geometry.from_family("P2P2", radii=[0.1, 0.1])


def test_sweep_arguments_get_the_sweep_commands_messages(default_spec_path):
    spec = vjsynth.Spec.from_file(str(default_spec_path))
    expected = cli_errors("sweep", default_spec_path, "--vary", "radius=1:2:3", "--types", "P2P2,P2P2,X", "--shard", "3/2",
                          "-j", 0, "-o", "/nonexistent/never")
    with pytest.raises(vjsynth.InputError) as e:
        vjsynth.sweep(spec, ["radius=1:2:3"], types=["P2P2", "P2P2", "X"], shard=(3, 2), threads=0)
    assert e.value.problems == cli_to_python(expected)
    expected = cli_errors("sweep", default_spec_path, "--vary", "rad=1:2:3")
    with pytest.raises(vjsynth.InputError) as e:
        vjsynth.sweep(spec, "rad=1:2:3")
    assert e.value.problems[0] == cli_to_python(expected)[0]
    with pytest.raises(vjsynth.InputError) as e:
        vjsynth.sweep(spec, {"theta": [30, 95], "radius": [-1], "ch1": ["wide"], "colour": [1]})
    assert e.value.problems == [
        "vary.theta[1]: expected an angle from 1 to 89 degrees (the spec's limits), got 95",
        "vary.radius[0]: expected a radius from 0 to 100000 [mm] (the spec's limit), got -1",
        'vary.ch1: expected a sequence of numbers, got ["wide"]',
        'vary: expected a factor named radius, theta, ch1 or ch2, got "colour"',
    ]


def test_synthesize_refuses_a_type_it_cannot_build(default_spec_path):
    spec = vjsynth.Spec.from_file(str(default_spec_path))
    with pytest.raises(vjsynth.InputError, match=r'type: expected one of P1P1, P1P2, P2P2, got "P2P1"'):
        vjsynth.synthesize(spec, "P2P1")
    with pytest.raises(vjsynth.InputError, match=r'type: expected one of .*got "nope"'):
        vjsynth.synthesize(spec, "nope")


class NotJson:
    pass


def test_hostile_python_values_are_input_errors_not_crashes():
    base = vjsynth.Geometry.from_family("P2P2").to_dict()
    cases = {
        "an object": ({**base, "theta_deg": NotJson()}, "theta_deg: expected a JSON value"),
        "a set": ({**base, "walls": {1, 2}}, "walls: expected a JSON value"),
        "NaN": ({**base, "theta_deg": float("nan")}, "theta_deg: expected a finite number, got nan"),
        "a huge int": ({**base, "theta_deg": 10**30}, "theta_deg: expected an integer that fits in 64 bits"),
        "a non-string key": ({**base, 3: "x"}, "expected string keys"),
    }
    for name, (data, message) in cases.items():
        with pytest.raises(vjsynth.InputError, match=message):
            vjsynth.Geometry.from_dict(data)
    cyclic = dict(base)
    cyclic["generator"] = cyclic
    with pytest.raises(vjsynth.InputError, match="nested at most 64 deep"):
        vjsynth.Geometry.from_dict(cyclic)
    with pytest.raises(TypeError):
        vjsynth.evaluate(vjsynth.Geometry.from_family("P2P2"), samples="many")
