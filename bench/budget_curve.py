"""The budget curve of the README: synthesize one type at several budgets and seeds.

    PYTHONPATH=build/python /usr/bin/python3 bench/budget_curve.py specs/default.json P2P2 120,240,500,1000,2000

Each line: the type, the seed (7, 1, 2), the budget (optimizer.max_evaluations), the objective
(the certified upper bound on the reachable rotation) [deg], whether every constraint holds, and
the wall time; two syntheses run at a time (the library releases the GIL).
"""
import json
import sys
import time
from concurrent.futures import ThreadPoolExecutor

import vjsynth


def main():
    specfile, typ = sys.argv[1], sys.argv[2]
    budgets = [int(b) for b in sys.argv[3].split(",")]
    with open(specfile) as f:
        base = json.load(f)

    def run(args):
        seed, budget = args
        d = dict(base)
        d["optimizer"] = dict(base.get("optimizer", {}), seed=seed, max_evaluations=budget)
        t = time.perf_counter()
        r = vjsynth.synthesize(vjsynth.Spec.from_dict(d), typ)
        return seed, budget, r.objective_deg, r.ok, time.perf_counter() - t

    jobs = [(s, b) for s in (7, 1, 2) for b in budgets]
    with ThreadPoolExecutor(2) as pool:
        for seed, budget, obj, ok, secs in pool.map(run, jobs):
            value = "none" if obj is None else f"{obj:.4f}"
            print(f"{typ} seed {seed} budget {budget}: {value} deg, constraints hold: {ok}, {secs:.1f} s", flush=True)


if __name__ == "__main__":
    main()
