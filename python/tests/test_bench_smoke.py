"""The overhead benchmark runs (its ratios are read, not asserted: speed is measured, not tested)."""
import re
import subprocess
import sys

from conftest import ROOT


def test_the_overhead_benchmark_prints_its_ratios():
    p = subprocess.run([sys.executable, str(ROOT / "bench" / "python_overhead.py"), "--calls", "3"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    assert len([l for l in lines if re.search(r"overhead +-?\d+\.\d+ % of the evaluation", l)]) == 3, p.stdout
    assert re.search(r"threads: 16 evaluations serial [\d.]+ s, on 2 threads [\d.]+ s: [\d.]+x", lines[-1]), p.stdout
