#!/usr/bin/env python3
"""The worst inputs vjsynth's documented limits allow (issue 21, item 5), written as files.

    bench/worst_inputs.py OUT_DIR [--points N] [--contacts C] [--loads L] [--evaluations E]

writes into OUT_DIR:
  zigzag.json   Appendix A.2's P2P2 joint whose channel-1 walls, where the contacts run, are a
                zigzag (N wall points in all, the plates' corners counted) (0.002 into the material, the valleys on the original
                line), and C contacts: the four of A.2 and copies of them shifted along their own
                channel by multiples of 0.004 (each rides its wall, so none is left out as idle);
  loads.json    specs/default.json with L load cases (copies of its two, at other points) and
                optimizer.max_evaluations E, one type (P2P2): what synthesis does per load case;
  budget.json   specs/default.json with max_evaluations E and its three types.
Everything is made from `vjsynth geometry P2P2` and specs/default.json, so the inputs follow the
library's own generator.
"""
import argparse
import copy
import json
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def a2_joint(vjsynth):
    text = subprocess.run([vjsynth, "geometry", "P2P2"], check=True, capture_output=True, text=True).stdout
    return json.loads(text)


def zigzag(x0, x1, y, into, n):
    """n points from x0 to x1 along the line y, every other one `into` the material."""
    return [[x0 + (x1 - x0) * k / (n - 1), y + (into if k % 2 else 0.0)] for k in range(n)]


def zigzag_joint(g, points, contacts):
    upper, lower = g["walls"][0]["points"], g["walls"][1]["points"]
    # upper plate: (-61, 0.6) -> (-0.453, 0.6) is channel 1's upper wall; material above it.
    points -= len(upper) + len(lower)  # `points` counts every wall point, the plates' own corners too
    half = points // 2
    up = zigzag(-2.0, upper[1][0] - 0.01, 0.6, 0.002, half)
    g["walls"][0]["points"] = [upper[0]] + up + upper[1:]
    lo = zigzag(-2.0, lower[1][0] - 0.01, -0.6, -0.002, points - half)
    g["walls"][1]["points"] = [lower[0]] + lo + lower[1:]
    base = g["contacts"]
    theta = math.radians(g["theta_deg"])
    out = []
    for k in range(contacts):
        c = copy.deepcopy(base[k % 4])
        shift = 0.004 * (k // 4)
        # c1, c2 ride channel 1 (along x, shifted left); c3, c4 channel 2 (along theta, shifted up).
        if k % 4 in (0, 1):
            c["center"][0] -= shift
        else:
            c["center"][0] += shift * math.cos(theta)
            c["center"][1] += shift * math.sin(theta)
        c["name"] = "c%d" % (k + 1)
        out.append(c)
    g["contacts"] = out
    g.pop("generator", None)
    return g


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--vjsynth", default=os.path.join(ROOT, "build", "vjsynth"))
    ap.add_argument("--points", type=int, default=20000)
    ap.add_argument("--contacts", type=int, default=64)
    ap.add_argument("--loads", type=int, default=64)
    ap.add_argument("--evaluations", type=int, default=240)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    g = zigzag_joint(a2_joint(a.vjsynth), a.points, a.contacts)
    with open(os.path.join(a.out, "zigzag.json"), "w") as f:
        json.dump(g, f)
    with open(os.path.join(ROOT, "specs", "default.json")) as f:
        spec = json.load(f)
    s = copy.deepcopy(spec)
    s["types"] = ["P2P2"]
    s["optimizer"]["max_evaluations"] = a.evaluations
    loads = []
    for k in range(a.loads):
        c = copy.deepcopy(spec["loads"][k % len(spec["loads"])])
        c["name"] = "case %d" % (k + 1)
        c["point"] = [c["point"][0] + 0.1 * (k // 2), c["point"][1]]
        loads.append(c)
    s["loads"] = loads
    with open(os.path.join(a.out, "loads.json"), "w") as f:
        json.dump(s, f, indent=1)
    b = copy.deepcopy(spec)
    b["optimizer"]["max_evaluations"] = a.evaluations
    with open(os.path.join(a.out, "budget.json"), "w") as f:
        json.dump(b, f, indent=1)
    print("wrote %s: zigzag.json (%d wall points beside %d contacts), loads.json (%d load cases), budget.json "
          "(%d evaluations)" % (a.out, a.points, a.contacts, a.loads, a.evaluations))


if __name__ == "__main__":
    sys.exit(main())
