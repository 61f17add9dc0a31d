"""Geometry.with_walls_from_dxf: the stationary link from a CAD drawing, as `vjsynth eval --walls-dxf`
reads it, with the drawing's unit converted to the geometry's (issue 26, item 2)."""
import math

import pytest
import vjsynth
from conftest import run_cli


def _export(tmp_path, units):
    g = vjsynth.Geometry.from_family("P2P2", theta_deg=60, ch1=12, ch2=15, radius=1.2)
    src = tmp_path / "g.json"
    g.save(str(src))
    dxf = tmp_path / f"j_{units}.dxf"
    assert run_cli("export", src, "--dxf", dxf, "--units", units)[0] == 0
    return g, dxf


def test_a_drawing_in_inches_reads_into_a_mm_geometry(tmp_path):
    g, dxf_mm = _export(tmp_path, "mm")
    mm = vjsynth.Geometry.from_dict({**g.to_dict(), "units": {"length": "mm"}})
    # The same joint exported in inches: every length divided by 25.4 in the file.
    inch_src = tmp_path / "g_mm.json"
    mm.save(str(inch_src))
    dxf_in = tmp_path / "j_in.dxf"
    assert run_cli("export", inch_src, "--dxf", dxf_in, "--units", "in")[0] == 0
    a, ra = mm.with_walls_from_dxf(str(dxf_mm), strict=True)
    b, rb = mm.with_walls_from_dxf(str(dxf_in), strict=True)
    assert ra["factor"] == 1.0 and rb["factor"] == 25.4
    assert any("converted from in" in n for n in rb["notes"])
    assert b.length_unit == "mm"
    for wa, wb in zip(a.walls, b.walls):
        assert wa["points"].shape == wb["points"].shape
        assert abs(wa["points"] - wb["points"]).max() < 1e-9
    ea = vjsynth.evaluate(a, reachable=False)
    eb = vjsynth.evaluate(b, reachable=False)
    assert math.isclose(ea.max_undesired_rotation_rad, eb.max_undesired_rotation_rad, abs_tol=1e-7)
    assert rb["deviation"] == 0.0 and rb["warnings"] == []


def test_what_is_not_read_is_reported_and_strict_refuses(tmp_path):
    g, dxf = _export(tmp_path, "mm")
    text = dxf.read_text()
    at = text.index("  0\nENDSEC", text.index("ENTITIES"))
    marked = tmp_path / "marked.dxf"
    marked.write_text(text[:at] + "0\nPOINT\n5\nF00\n8\nSTATIONARY_LINK\n10\n30\n20\n30\n" + text[at:])
    _, report = g.with_walls_from_dxf(str(marked))
    assert any("1 POINT (handle F00)" in w for w in report["warnings"])
    with pytest.raises(vjsynth.InputError, match="1 POINT"):
        g.with_walls_from_dxf(str(marked), strict=True)
    with pytest.raises(vjsynth.InputError, match="--chord-tol"):
        g.with_walls_from_dxf(str(dxf), chord_tol=0.0)
