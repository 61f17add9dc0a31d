"""python/README.md's example runs as written, and the install it describes gives an importable module."""
import os
import pathlib
import re
import subprocess
import sys

from conftest import ROOT, run_cli

README = ROOT / "python" / "README.md"
BUILD = pathlib.Path(os.environ.get("VJSYNTH_BUILD", ROOT / "build"))


def test_the_readme_example_runs_as_written(tmp_path):
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), re.S)
    assert len(blocks) == 1
    (tmp_path / "specs").symlink_to(ROOT / "specs")
    p = subprocess.run([sys.executable, "-c", blocks[0]], cwd=tmp_path, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert re.search(r"^2\.7622 deg, reachable <= 2\.763\d deg$", p.stdout, re.M), p.stdout  # A.2: docs/evaluator.md
    status, out, _ = run_cli("eval", tmp_path / "p2p2.json")
    assert status == 0


def test_cmake_install_puts_an_importable_package_in_site_packages(tmp_path):
    p = subprocess.run(["cmake", "--install", str(BUILD), "--component", "python"], capture_output=True, text=True,
                       env={**os.environ, "DESTDIR": str(tmp_path)})
    assert p.returncode == 0, p.stderr
    inits = list(tmp_path.rglob("vjsynth/__init__.py"))
    assert len(inits) == 1 and (inits[0].parent / "__init__.pyi").exists() and (inits[0].parent / "py.typed").exists()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(inits[0].parent.parent)
    q = subprocess.run([sys.executable, "-c", "import vjsynth; print(vjsynth.__file__, vjsynth.evaluate(vjsynth.Geometry.from_family('P2P2')).max_undesired_rotation_deg)"],
                       capture_output=True, text=True, env=env, cwd=tmp_path)
    assert q.returncode == 0, q.stderr
    assert q.stdout.startswith(str(tmp_path)) and q.stdout.split()[1].startswith("2.7621")
