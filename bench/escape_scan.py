"""Which P2P2 joints the reachable search leaves undecided at the default work (docs/evaluator.md,
"Limits, said plainly"): 144 joints, theta 70, 80, 85, 88 deg x ch1 0.5, 1, 2 x ch2 0.5, 1, 2, 4 x
r 0.05, 0.15, 0.3. Prints each undecided one (may_escape: the upper bound at the limit, no escape
path found) or one slower than 0.5 s, with its proved rotation, and the count.

    PYTHONPATH=build/python /usr/bin/python3 bench/escape_scan.py
"""
import itertools
import time

import vjsynth


def main():
    undecided = built = 0
    for th, c1, c2, r in itertools.product([70, 80, 85, 88], [0.5, 1, 2], [0.5, 1, 2, 4], [0.05, 0.15, 0.3]):
        try:
            g = vjsynth.Geometry.from_family("P2P2", 1, theta_deg=th, ch1=c1, ch2=c2, radius=r)
        except vjsynth.InputError:
            continue  # the generator refuses it (no room for a contact)
        built += 1
        t = time.perf_counter()
        e = vjsynth.evaluate(g, play_probe=0)
        dt = time.perf_counter() - t
        R = e.reachable
        if R is None:
            continue
        undecided += R.may_escape
        if dt > 0.5 or R.may_escape:
            print(f"theta {th} ch1 {c1} ch2 {c2} r {r}: escapes {R.escapes}, may_escape {R.may_escape}, "
                  f"proved {R.rotation_deg:.3f} deg, bound {R.rotation_upper_deg}, {dt:.2f} s, stopped by {R.stopped_by}")
    print(f"{undecided} undecided of {built} joints")


if __name__ == "__main__":
    main()
