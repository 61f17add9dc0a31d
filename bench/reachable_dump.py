"""The reachable search's regression dump: the reachable_* fields of eval's document for 244 joints
(P2P2 variation 1 and P1P1 variation 3 at theta 60, 70, 80, 85, 88 deg x ch1 0.5, 1, 2 x ch2 0.5,
1, 2, 4 x r 0.05, 0.15, 0.3), for checking that a change to the search is a pure move: run it
before and after, and compare the files without their reachable_seconds lines.

    PYTHONPATH=build/python /usr/bin/python3 bench/reachable_dump.py before.json
"""
import itertools, json, sys
import vjsynth
out = []
for th, c1, c2, r in itertools.product([60, 70, 80, 85, 88], [0.5, 1, 2], [0.5, 1, 2, 4], [0.05, 0.15, 0.3]):
    for fam, var in (("P2P2", 1), ("P1P1", 3)):
        try:
            g = vjsynth.Geometry.from_family(fam, var, theta_deg=th, ch1=c1, ch2=c2, radius=r)
        except vjsynth.InputError:
            continue
        d = vjsynth.evaluate(g, play_probe=0).to_dict()
        out.append({k: v for k, v in d.items() if k.startswith("reachable")} | {"id": [fam, th, c1, c2, r]})
json.dump(out, open(sys.argv[1], "w"), indent=0, sort_keys=True)
print(len(out))
