"""The Python module cannot crash the interpreter, and applies every limit the CLI does (issue 21).

Each check runs the module in a child interpreter under `python3 -X faulthandler`, so a crash is a
signal this test sees, not the end of the test run."""
import os
import pathlib
import signal
import subprocess
import sys
import textwrap

import pytest

from conftest import ROOT, cli_errors

FUZZ = pathlib.Path(__file__).with_name("api_fuzz.py")


def child(code):
    """Runs `code` in a fresh interpreter with faulthandler on; returns (returncode, output)."""
    env = dict(os.environ, VJSYNTH_SPECS=str(ROOT / "specs"))
    p = subprocess.run([sys.executable, "-X", "faulthandler", "-c", textwrap.dedent(code)], capture_output=True, text=True,
                       env=env, cwd=str(ROOT), timeout=300)
    return p.returncode, p.stdout + p.stderr


def test_the_api_fuzzer_finds_nothing():
    env = dict(os.environ, VJSYNTH_SPECS=str(ROOT / "specs"))
    p = subprocess.run([sys.executable, "-X", "faulthandler", str(FUZZ), "--calls", "3000", "--seed", "1"], capture_output=True,
                       text=True, env=env, timeout=300)
    assert p.returncode == 0, f"exit {p.returncode} ({signal.Signals(-p.returncode).name if p.returncode < 0 else ''}):\n{p.stdout}{p.stderr}"
    assert "0 failures" in p.stdout


@pytest.mark.parametrize("cls", ["Geometry", "Spec", "Evaluation", "Reach", "Result", "Comparison", "Sweep"])
def test_no_object_is_half_made(cls):
    status, out = child(f"""
        import vjsynth
        c = vjsynth.{cls}
        try:
            c.__new__(c)
            print("MADE")
        except TypeError as e:
            print("refused:", e)
        x = c.__mro__[1].__new__(c)  # pybind11's base __new__: an instance whose C++ value was never made
        for name in dir(c):
            if name.startswith("_"):
                continue
            try:
                a = getattr(x, name)
                if callable(a):
                    a()
                print("NO ERROR", name)
            except TypeError:
                pass
        for f in (vjsynth.evaluate, vjsynth.reachable, vjsynth.compare):
            try:
                f(x)
                print("NO ERROR", f.__name__)
            except TypeError:
                pass
        print("done")
    """)
    assert status == 0, out
    assert f"refused: vjsynth.{cls} cannot be made directly" in out, out
    assert "NO ERROR" not in out and "MADE" not in out and "done" in out, out


def test_pickle_and_copy_are_whole_or_refused():
    status, out = child("""
        import copy, pickle, vjsynth
        g = vjsynth.Geometry.from_family("P2P2")
        again = pickle.loads(pickle.dumps(g))
        assert again.to_json() == g.to_json() and copy.deepcopy(g).to_json() == g.to_json()
        s = vjsynth.Spec.from_file("specs/default.json")
        assert pickle.loads(pickle.dumps(s)).to_dict() == s.to_dict()
        ev = vjsynth.evaluate(g, samples=8)
        for x in (ev, ev.reachable):
            for f in (pickle.dumps, copy.copy, lambda o: o.__reduce_ex__(0), lambda o: o.__reduce_ex__(1)):
                try:
                    f(x)
                    print("PICKLED", type(x).__name__)
                except TypeError as e:
                    assert "is not pickled" in str(e), e
        print("done")
    """)
    assert status == 0 and "done" in out and "PICKLED" not in out, out


def test_threads_are_bounded(default_spec_path):
    status, out = child(f"""
        import vjsynth
        s = vjsynth.Spec.from_file({str(default_spec_path)!r})
        try:
            vjsynth.sweep(s, {{"radius": [0.5, 1.0]}}, types=["P2P2"], threads=100000)
        except vjsynth.InputError as e:
            print("refused:", e)
        sw = vjsynth.sweep(s, {{"radius": [0.5]}}, types=["P2P2"], threads=64)  # one point: one thread is started
        print("points", len(sw))
    """)
    assert status == 0, out
    assert "refused: threads: expected 1 to 64, got 100000" in out, out
    assert "points 1" in out, out


def test_reads_are_bounded(tmp_path):
    big = tmp_path / "big.json"
    big.write_bytes(b" " * ((16 << 20) + 1))
    status, out = child(f"""
        import vjsynth
        for path in ("/dev/zero", "/proc/self/mem", {str(big)!r}, {str(tmp_path)!r}):
            for reader in (vjsynth.Geometry.from_file, vjsynth.Spec.from_file):
                try:
                    reader(path)
                    print("READ", path)
                except vjsynth.InputError as e:
                    print("refused:", e)
    """)
    assert status == 0 and "READ" not in out, out
    assert "/dev/zero: is a character device; expected a regular file to read" in out, out
    assert "big.json: 16777217 bytes; expected at most 16 MiB" in out, out
    assert "/proc/self/mem: cannot read it" in out, out


def test_every_limit_has_the_same_message_at_both_edges(tmp_path, default_spec_path):
    g = tmp_path / "a2.json"
    subprocess.run([os.environ.get("VJSYNTH_CLI", str(ROOT / "build" / "vjsynth")), "geometry", "P2P2", "-o", str(g)], check=True)
    cases = [
        (cli_errors("eval", g, "--window=-1e300:1e300"), f"vjsynth.evaluate(vjsynth.Geometry.from_file({str(g)!r}), window=(-1e300, 1e300))",
         "window: expected LO < HI, both within +-1e9"),
        (cli_errors("geometry", "P2P2", "--ch1", "1e300"), "vjsynth.Geometry.from_family('P2P2', ch1=1e300)",
         "ch1: expected a number > 0 and at most 1e6, got 1e+300"),
        (cli_errors("geometry", "P2P2", "--radius", "1e12"), "vjsynth.Geometry.from_family('P2P2', radius=1e12)",
         "radius: expected a number >= 0 and at most 1e6, got 1e+12"),
        (cli_errors("sweep", default_spec_path, "--vary", "radius=1e300:1e300:1", "-o", tmp_path / "s"),
         f"vjsynth.sweep(vjsynth.Spec.from_file({str(default_spec_path)!r}), 'radius=1e300:1e300:1')",
         "radius[0]: expected a radius from 0 to 100000 [mm]"),
    ]
    for cli, call, words in cases:
        assert any(words in line for line in cli), (words, cli)
        status, out = child(f"""
            import vjsynth
            try:
                {call}
                print("ACCEPTED")
            except vjsynth.InputError as e:
                print("\\n".join(e.problems))
        """)
        assert status == 0 and "ACCEPTED" not in out, out
        assert words in out, (words, out)
    assert not (tmp_path / "s").exists()


def test_save_writes_only_regular_files(tmp_path):
    (tmp_path / "mine.txt").write_text("mine\n")
    (tmp_path / "link").symlink_to(tmp_path / "mine.txt")
    os.mkfifo(tmp_path / "fifo")
    status, out = child(f"""
        import vjsynth
        g = vjsynth.Geometry.from_family("P2P2")
        for p in ({str(tmp_path / 'link')!r}, {str(tmp_path / 'fifo')!r}):
            try:
                g.save(p)
                print("SAVED", p)
            except vjsynth.InputError as e:
                print("refused:", e)
        g.save({str(tmp_path / 'link')!r}, force=True)
        print("forced")
    """)
    assert status == 0 and "SAVED" not in out and "forced" in out, out
    assert "link is a symbolic link; expected a regular file or a new name" in out, out
    assert "fifo is a FIFO" in out, out
    assert (tmp_path / "link").is_symlink() and '"theta_deg"' in (tmp_path / "mine.txt").read_text()
