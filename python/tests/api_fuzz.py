#!/usr/bin/env python3
"""A seeded fuzzer of the vjsynth Python module's API (issue 21, items 2 and 7).

    python3 -X faulthandler python/tests/api_fuzz.py [--seed S] [--calls N]

Every public function, method and property is called with arguments drawn from a pool of the
module's own objects (whole, and made by __new__ alone), None, NaN, infinities, huge and negative
numbers, huge strings and lists, wrong types, paths to devices, FIFOs, directories and links. A
call may return or raise InputError, TypeError, ValueError, OverflowError or (for what the system
refuses, as a directory that cannot be made) RuntimeError or OSError. Anything else fails the run:
a crash of the interpreter (the test that runs this sees the signal), MemoryError, SystemError, or
another exception, which is printed with the call that raised it. Where a differential rule exists
it is checked too: a Geometry that from_json, from_dict or pickle makes from another's output
evaluates to the same rotation, exactly.

Big valid work is kept out of the pool by construction (huge lists always hold a NaN, sample
counts beyond the limit only), so the run stays within seconds; it runs in a private temporary
directory, so no path it makes up can land anywhere else.
"""
import argparse
import math
import os
import pickle
import random
import sys
import tempfile

import vjsynth

ALLOWED = (vjsynth.InputError, TypeError, ValueError, OverflowError, RuntimeError, OSError)
FORBIDDEN = (MemoryError, SystemError)


def half_made(cls):
    """An instance made by the base class's __new__ alone (pybind11's), never initialised."""
    return cls.__mro__[1].__new__(cls)


def build_pool(tmp):
    g = vjsynth.Geometry.from_family("P2P2")
    ev = vjsynth.evaluate(g, samples=8)
    spec_dict = vjsynth.Spec.from_file(os.path.join(os.environ.get("VJSYNTH_SPECS", "specs"), "default.json")).to_dict()
    spec_dict["types"] = ["P2P2"]
    spec_dict["optimizer"] = {"max_evaluations": 10}
    spec = vjsynth.Spec.from_dict(spec_dict)
    result = vjsynth.synthesize(spec, "P2P2")
    comparison = vjsynth.compare(spec)
    sw = vjsynth.sweep(spec, {"radius": [0.6, 0.7]}, threads=2)
    os.mkfifo(os.path.join(tmp, "fifo"))
    os.mkdir(os.path.join(tmp, "dir"))
    os.symlink(os.path.join(tmp, "mine.txt"), os.path.join(tmp, "link"))
    with open(os.path.join(tmp, "mine.txt"), "w") as f:
        f.write("the user's own\n")
    with open(os.path.join(tmp, "big.json"), "wb") as f:
        f.write(b" " * (17 << 20))  # over the 16 MiB limit of a JSON input
    nan_list = [0.5] * 20000 + [math.nan]
    objects = [g, ev, ev.reachable, spec, result, comparison, sw]
    halves = [half_made(c) for c in (vjsynth.Geometry, vjsynth.Evaluation, vjsynth.Reach, vjsynth.Spec, vjsynth.Result,
                                     vjsynth.Comparison, vjsynth.Sweep)]
    values = [None, True, 0, 1, 2, 3, -1, 2**31, 2**63, -2**63, 10**6, 10**100, 0.0, -0.0, 0.5, 1e-320, 1e300, -1e300,
              math.nan, math.inf, -math.inf, "", "x", "P2P2", "P1P1", "P9", "radius=0.5:0.6:2", "radius=0:1:100000",
              "theta=1e300:1e301:2", "x" * 100000, "\0", "\udcff", b"bytes", [], [math.nan], nan_list, (0.0, 1.0),
              (-1e300, 1e300), (math.nan, 1.0), (1.0, 0.0), {}, {"radius": [0.6]}, {"radius": nan_list},
              {"theta": [95.0]}, {"bogus": [1.0]}, {"radius": "x"}, object(), lambda *a: None, print, g.to_dict(),
              spec_dict, "/dev/zero", "/dev/null", "/proc/self/mem", os.path.join(tmp, "fifo"), os.path.join(tmp, "dir"),
              os.path.join(tmp, "link"), os.path.join(tmp, "big.json"), os.path.join(tmp, "missing", "x.json"),
              os.path.join(tmp, "new.json")]
    return objects, halves, values + objects + halves


def callables(objects, halves):
    """(name, callable) pairs: the module's functions, every class's statics, every bound method and
    property getter of every object in the pool."""
    out = [(n, getattr(vjsynth, n)) for n in ("evaluate", "reachable", "synthesize", "compare", "sweep", "joint_types",
                                             "synthesizable_types")]
    for cls in (vjsynth.Geometry, vjsynth.Spec):
        for n in ("from_file", "from_json", "from_dict") + (("from_family",) if cls is vjsynth.Geometry else ()):
            out.append((cls.__name__ + "." + n, getattr(cls, n)))
    for obj in objects + halves:
        cls = type(obj)
        for n in dir(cls):
            if n.startswith("_") and n not in ("__repr__", "__len__", "__reduce__"):
                continue
            attr = getattr(cls, n)
            if isinstance(attr, property):
                out.append((cls.__name__ + "." + n, (lambda o, a: lambda *_, **__: a.fget(o))(obj, attr)))
            elif callable(attr) and n not in ("from_file", "from_json", "from_dict", "from_family"):
                out.append((cls.__name__ + "." + n, getattr(obj, n, None) or (lambda: None)))
    return out


KEYWORDS = ["window", "samples", "psi_limit_deg", "reachable", "reach_tol_deg", "reach_max_work", "play_probe", "slice",
            "progress", "types", "optimize", "shard", "threads", "theta_deg", "ch1", "ch2", "radius", "radii", "offset",
            "start_offset", "variation", "source", "force", "factor", "type", "path", "text", "data"]


def differential(g):
    """A Geometry remade from its own outputs gives the same answer, exactly."""
    want = vjsynth.evaluate(g, samples=8, reachable=False).max_undesired_rotation_rad
    for again in (vjsynth.Geometry.from_json(g.to_json()), vjsynth.Geometry.from_dict(g.to_dict()), pickle.loads(pickle.dumps(g))):
        got = vjsynth.evaluate(again, samples=8, reachable=False).max_undesired_rotation_rad
        if got != want:
            raise AssertionError("differential: %r remade gives %r, expected %r" % (g, got, want))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--calls", type=int, default=2000)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    with tempfile.TemporaryDirectory(prefix="vj_api_fuzz_") as tmp:
        specs = os.path.abspath(os.environ.get("VJSYNTH_SPECS", "specs"))
        os.environ["VJSYNTH_SPECS"] = specs
        os.chdir(tmp)
        objects, halves, pool = build_pool(tmp)
        calls = callables(objects, halves)
        counts = {"returned": 0, "refused": 0}
        for k in range(a.calls):
            name, f = calls[rng.randrange(len(calls))]
            args = [pool[rng.randrange(len(pool))] for _ in range(rng.randrange(4))]
            kwargs = {rng.choice(KEYWORDS): pool[rng.randrange(len(pool))] for _ in range(rng.randrange(3))}
            try:
                out = f(*args, **kwargs)
                counts["returned"] += 1
                if isinstance(out, vjsynth.Geometry) and out.contacts and len(out.walls) < 50:
                    differential(out)
            except FORBIDDEN as e:
                print("FAIL call %d: %s(*%r, **%r) raised %s: %s" % (k, name, args[:3], kwargs, type(e).__name__, e))
                return 1
            except ALLOWED:
                counts["refused"] += 1
            except AssertionError as e:
                print("FAIL call %d: %s: %s" % (k, name, e))
                return 1
            except Exception as e:  # noqa: BLE001 - any other kind is the finding
                print("FAIL call %d: %s(*%r, **%r) raised %s: %s" % (k, name, [repr(x)[:60] for x in args],
                                                                     {kk: repr(v)[:60] for kk, v in kwargs.items()},
                                                                     type(e).__name__, str(e)[:300]))
                return 1
        with open(os.path.join(tmp, "mine.txt")) as f:
            if f.read() != "the user's own\n":
                print("FAIL: a file the fuzzer did not make was changed through a link")
                return 1
        print("api_fuzz: %d calls (seed %d): %d returned, %d refused, 0 failures"
              % (a.calls, a.seed, counts["returned"], counts["refused"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
