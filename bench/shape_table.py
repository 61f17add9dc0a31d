#!/usr/bin/env python3
"""The thesis's question (section 8.2), measured: which contact shape turns least, per joint type and
translation angle, within specs/default.json's size limit, loads and materials (issue 24, item 6).

For each angle, `vjsynth compare` runs once per shape (circle, capsule, triangle, square, crescent,
and a free quadrilateral: one vertex per quadrant, each coordinate within 3 mm of the center, searched
by synthesis), family sizes 0.5 to 6 mm, the spec's budget; prints one markdown table of the
objective [deg] (the reachable rotation's certified upper bound), the size found in brackets.

  bench/shape_table.py VJSYNTH OUT_DIR [ANGLES, default 45,60,75,85] [MAX_EVALUATIONS] [SHAPES, default all]
"""
import json
import os
import subprocess
import sys

SHAPES = ["circle", "capsule", "triangle", "square", "crescent", "polygon"]
HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    vj, out = sys.argv[1], sys.argv[2]
    angles = [float(a) for a in (sys.argv[3] if len(sys.argv) > 3 else "45,60,75,85").split(",")]
    budget = int(sys.argv[4]) if len(sys.argv) > 4 and sys.argv[4] else None
    shapes = sys.argv[5].split(",") if len(sys.argv) > 5 else SHAPES
    os.makedirs(out, exist_ok=True)
    spec = json.load(open(os.path.join(HERE, "..", "specs", "default.json")))
    quadrant = lambda sx, sy: [{"min": min(0, 3 * sx), "max": max(0, 3 * sx)}, {"min": min(0, 3 * sy), "max": max(0, 3 * sy)}]
    spec["contact_shape"] = {"kind": "polygon", "vertices": [quadrant(-1, -1), quadrant(1, -1), quadrant(1, 1), quadrant(-1, 1)]}
    if budget:
        spec.setdefault("optimizer", {})["max_evaluations"] = budget
    rows = {}
    for a in angles:
        spec["theta_deg"] = a
        path = os.path.join(out, "spec_%g.json" % a)
        json.dump(spec, open(path, "w"), indent=1)
        d = os.path.join(out, "theta_%g" % a)
        subprocess.run([vj, "compare", path, "--shapes", ",".join(shapes), "--shape-size", "0.5:6", "-o", d, "-q", "--force"],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        doc = json.load(open(os.path.join(d, "shapes.json")))
        for r in doc["rows"]:
            rows.setdefault((r["type"], a), {})[r["shape"]] = r
    print("| type, theta | " + " | ".join(shapes) + " |")
    print("|---" * (len(shapes) + 1) + "|")
    for (t, a) in sorted(rows):
        cells = []
        best = min((r["objective_deg"] for r in rows[(t, a)].values() if r.get("objective_deg") is not None), default=None)
        for s in shapes:
            r = rows[(t, a)].get(s)
            if not r or r.get("objective_deg") is None:
                cells.append(r["outcome"] if r else "-")
                continue
            v = "%.3f" % r["objective_deg"]
            if r["objective_deg"] == best:
                v = "**" + v + "**"
            if r.get("shape_size_mm") is not None:
                v += " (%.2f)" % r["shape_size_mm"]
            cells.append(v)
        print("| %s, %g | %s |" % (t, a, " | ".join(cells)))


if __name__ == "__main__":
    main()
