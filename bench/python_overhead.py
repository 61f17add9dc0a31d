"""The Python module's cost over the library's own, as ratios in one run (issue 14).

  overhead: one vjsynth.evaluate(A.2) call, wall time around the call, against the library's
            own time for the same work (Evaluation.seconds + Reach.seconds + the play probe's seconds, timed
            inside C++):
            (call - library) / library, median of N calls. Also with the profile's NumPy
            arrays read and with to_dict() (eval --json's object) built.
  threads:  the same 16 evaluations on 1 thread and on 2 Python threads (the GIL released).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [--calls N]
"""
import argparse
import statistics
import time
from concurrent.futures import ThreadPoolExecutor

import vjsynth


def timed(f):
    t0 = time.perf_counter()
    out = f()
    return time.perf_counter() - t0, out


def overhead(g, calls, then=lambda ev: None):
    ratios, walls, inside = [], [], []
    for _ in range(calls):
        wall, ev = timed(lambda: (lambda e: (then(e), e)[1])(vjsynth.evaluate(g)))
        lib = ev.seconds + ev.reachable.seconds + ev.play_probe["seconds"]  # every evaluation the call makes
        ratios.append((wall - lib) / lib)
        walls.append(wall)
        inside.append(lib)
    return statistics.median(ratios), statistics.median(walls), statistics.median(inside)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--calls", type=int, default=200)
    args = ap.parse_args()
    g = vjsynth.Geometry.from_family("P2P2")  # Appendix A.2's joint
    for _ in range(50):
        vjsynth.evaluate(g)  # warm caches and the clock
    for name, then in (("evaluate", lambda ev: None),
                       ("evaluate + profile arrays", lambda ev: ev.profile),
                       ("evaluate + to_dict()", lambda ev: ev.to_dict())):
        r, wall, lib = overhead(g, args.calls, then)
        print(f"{name:28s} overhead {100 * r:6.2f} % of the evaluation "
              f"(median call {1e3 * wall:.3f} ms, library {1e3 * lib:.3f} ms, {args.calls} calls)")
    gs = [vjsynth.Geometry.from_family("P2P2", theta_deg=t, radius=r) for t in (64, 68, 72, 76) for r in (0.05, 0.08, 0.11, 0.14)]
    serial, _ = timed(lambda: [vjsynth.evaluate(x) for x in gs])
    with ThreadPoolExecutor(max_workers=2) as pool:
        threaded, _ = timed(lambda: list(pool.map(vjsynth.evaluate, gs)))
    print(f"threads: 16 evaluations serial {serial:.3f} s, on 2 threads {threaded:.3f} s: {serial / threaded:.2f}x")


if __name__ == "__main__":
    main()
