"""The seed table of docs/synthesis.md: each seed's design at the spec's budget, against the best
design found with a larger budget (several seeds, every strategy named).

    PYTHONPATH=build/python /usr/bin/python3 bench/seed_table.py specs/default.json P1P1,P2P2 \
        [--seeds 1-10] [--reference 12000] [--reference-seeds 1,2,3] [--set theta_deg=80 ...]

Each line: spec, type, seed, budget, the objective (the certified upper bound on the reachable
rotation) [deg] or "none" (no valid design), the gap to the reference [deg], the status and the
wall time. Two syntheses run at a time (the library releases the GIL), so a line's time is on a
loaded machine. --set changes a top-level field of the spec (a JSON value), to derive specs.
"""
import argparse
import json
import time
from concurrent.futures import ThreadPoolExecutor

import vjsynth


def seeds_of(text):
    if "-" in text:
        a, b = text.split("-")
        return list(range(int(a), int(b) + 1))
    return [int(s) for s in text.split(",")]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("spec")
    ap.add_argument("types")
    ap.add_argument("--seeds", default="1-10")
    ap.add_argument("--reference", type=int, default=0, help="budget of the reference runs (0: none)")
    ap.add_argument("--reference-seeds", default="1,2,3")
    ap.add_argument("--set", action="append", default=[], help="FIELD=JSON, a top-level field of the spec")
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    with open(a.spec) as f:
        base = json.load(f)
    for s in a.set:
        k, v = s.split("=", 1)
        base[k] = json.loads(v)
    budget = base.get("optimizer", {}).get("max_evaluations", 300)

    def run(args):
        typ, seed, evals = args
        d = dict(base)
        d["optimizer"] = dict(base.get("optimizer", {}), seed=seed, max_evaluations=evals)
        t = time.perf_counter()
        r = vjsynth.synthesize(vjsynth.Spec.from_dict(d), typ)
        return typ, seed, evals, r.objective_deg if r.ok else None, r.status, time.perf_counter() - t

    types = a.types.split(",")
    with ThreadPoolExecutor(a.threads) as pool:
        best = {}
        if a.reference:
            jobs = [(t, s, a.reference) for t in types for s in seeds_of(a.reference_seeds)]
            for typ, seed, evals, obj, status, secs in pool.map(run, jobs):
                print(f"reference {typ} seed {seed} budget {evals}: {obj} deg ({status}), {secs:.1f} s", flush=True)
                if obj is not None:
                    best[typ] = min(best.get(typ, obj), obj)
        jobs = [(t, s, budget) for t in types for s in seeds_of(a.seeds)]
        for typ, seed, evals, obj, status, secs in pool.map(run, jobs):
            value = "none" if obj is None else f"{obj:.4f}"
            gap = "" if obj is None or typ not in best else f" gap {obj - best[typ]:+.4f}"
            print(f"{a.spec} {typ} seed {seed} budget {evals}: {value} deg{gap} ({status}), {secs:.1f} s", flush=True)


if __name__ == "__main__":
    main()
