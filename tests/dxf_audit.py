#!/usr/bin/python3
"""The DXF vjsynth exports opens in ezdxf (Debian's python3-ezdxf) with a clean audit: no errors and
nothing to repair; plates are closed LWPOLYLINEs, pins circles, the link's outline on its layer;
$INSUNITS says millimetres; plates in colour 7 (drawn in the background's opposite colour); the
link's body outline with arcs (bulges); the pins' diameters and the channels' widths as DIMENSION
entities that ezdxf measures to their closed forms; and the file read back as the stationary link
gives the geometry's own rotation. Usage: dxf_audit.py VJSYNTH"""
import json
import math
import os
import subprocess
import sys
import tempfile

from ezdxf import recover

vjsynth = sys.argv[1]
with tempfile.TemporaryDirectory() as d:
    g, dxf = os.path.join(d, "g.json"), os.path.join(d, "j.dxf")
    subprocess.run([vjsynth, "geometry", "P2P2", "--theta", "60", "--ch1", "12", "--ch2", "15", "--radius", "1.2",
                    "-o", g], check=True)
    subprocess.run([vjsynth, "export", g, "--dxf", dxf, "--units", "mm"], check=True, stdout=subprocess.DEVNULL)
    # with the optional poses layer too: also a clean audit, three poses of four pins and an outline
    posed = os.path.join(d, "poses.dxf")
    subprocess.run([vjsynth, "export", g, "--dxf", posed, "--units", "mm", "--poses=-10,0,10"], check=True, stdout=subprocess.DEVNULL)
    pdoc, paud = recover.readfile(posed)
    if paud.errors or paud.fixes:
        sys.exit("ezdxf audit, with poses: " + "; ".join([e.message for e in paud.errors] + [f.message for f in paud.fixes]))
    along = [e.dxftype() for e in pdoc.modelspace() if e.dxf.layer == "MOVING_LINK_POSES"]
    if sorted(along) != ["CIRCLE"] * 12 + ["LWPOLYLINE"] * 3:
        sys.exit(f"expected 12 circles and 3 outlines on MOVING_LINK_POSES, got {sorted(along)}")
    doc, auditor = recover.readfile(dxf)
    problems = [e.message for e in auditor.errors] + [f.message for f in auditor.fixes]
    if problems:
        sys.exit("ezdxf audit: " + "; ".join(problems))
    msp = doc.modelspace()
    plates = [e for e in msp.query("LWPOLYLINE") if e.dxf.layer == "STATIONARY_LINK"]
    pins = [e for e in msp.query("CIRCLE") if e.dxf.layer == "MOVING_LINK_PINS"]
    link = [e for e in msp.query("LWPOLYLINE") if e.dxf.layer == "MOVING_LINK"]
    if len(plates) != 2 or not all(p.closed for p in plates):
        sys.exit(f"expected 2 closed plates, got {[(p.closed, len(p)) for p in plates]}")
    if len(pins) != 4 or len(link) != 1 or not link[0].closed:
        sys.exit(f"expected 4 pins and one closed outline, got {len(pins)} and {len(link)}")
    if doc.header["$INSUNITS"] != 4:
        sys.exit(f"expected $INSUNITS 4 (mm), got {doc.header['$INSUNITS']}")
    if doc.layers.get("STATIONARY_LINK").color != 7:
        sys.exit(f"expected the plates' layer in colour 7, got {doc.layers.get('STATIONARY_LINK').color}")
    if not any(b != 0.0 for (_x, _y, _s, _e, b) in link[0].get_points()):
        sys.exit("expected the link's body outline with arcs (bulges), got straight edges only")
    # P2P2, theta 60, ch1 12, ch2 15, r 1.2: four pins of diameter 2.4; channels ch1 + 2 r and
    # ch2 sin(theta) + 2 r wide.
    got = sorted(round(d.get_measurement(), 9) for d in msp.query("DIMENSION") if d.dxf.layer == "DIMENSIONS")
    want = sorted([2.4] * 4 + [12 + 2.4, round(15 * math.sin(math.radians(60)) + 2.4, 9)])
    if got != want:
        sys.exit(f"expected dimensions {want}, ezdxf measures {got}")
    if any(d.get_geometry_block() is None for d in msp.query("DIMENSION")):
        sys.exit("a DIMENSION without the block that draws it")
    # The round trip: the exported plates read back as the stationary link give the same rotation.
    def rotation(*extra):
        out = subprocess.run([vjsynth, "eval", g, "--json", *extra], check=True, capture_output=True, text=True).stdout
        return json.loads(out)["max_undesired_rotation_rad"]
    native, read_back = rotation(), rotation("--walls-dxf", dxf, "--strict")
    if abs(native - read_back) > 1e-7:
        sys.exit(f"round trip: {native} rad native, {read_back} rad read from the DXF")
    xs = [p[0] for e in plates for p in e.get_points()]
    print(f"ezdxf {doc.dxfversion}: clean audit; 2 closed plates spanning {max(xs) - min(xs):.1f} mm, 4 pins, the link's body with arcs, "
          f"dimensions {got}; round trip {native:.12g} = {read_back:.12g} rad")

    # Contacts that are not circles (issue 24): each pin a closed LWPOLYLINE on the pins' layer,
    # its arcs as bulges; every point of it (each bulge's exact arc by ezdxf.math.bulge_to_arc,
    # sampled, and each straight edge) lies at the rounding radius from the polygon turned into
    # place (the outline of polygon (+) disk), for two capsules, a rounded triangle and a rounded
    # square; a clean audit.
    from ezdxf.math import bulge_to_arc
    shaped = json.load(open(g))
    shapes = [[[-1.0, 0.0], [1.0, 0.0]], [[-0.6, -0.4], [0.6, -0.4], [0.0, 0.6]], [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]],
              [[-0.8, 0.0], [0.8, 0.0]]]
    for c, poly in zip(shaped["contacts"], shapes):
        c["shape"], c["polygon"], c["radius"] = "rounded_polygon", poly, 0.5
    sg, sdxf = os.path.join(d, "shaped.json"), os.path.join(d, "shaped.dxf")
    json.dump(shaped, open(sg, "w"))
    subprocess.run([vjsynth, "export", sg, "--dxf", sdxf, "--units", "mm"], check=True, stdout=subprocess.DEVNULL)
    sdoc, saud = recover.readfile(sdxf)
    if saud.errors or saud.fixes:
        sys.exit("ezdxf audit, shaped pins: " + "; ".join([e.message for e in saud.errors] + [f.message for f in saud.fixes]))
    outlines = [e for e in sdoc.modelspace() if e.dxf.layer == "MOVING_LINK_PINS"]
    if len(outlines) != 4 or any(e.dxftype() != "LWPOLYLINE" or not e.closed for e in outlines):
        sys.exit(f"expected 4 closed LWPOLYLINE pins, got {[(e.dxftype(), getattr(e, 'closed', None)) for e in outlines]}")

    def seg_dist(p, a, b):
        ax, ay, bx, by = a[0], a[1], b[0], b[1]
        dx, dy = bx - ax, by - ay
        t = 0.0 if dx == dy == 0 else max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / (dx * dx + dy * dy)))
        return math.hypot(p[0] - ax - t * dx, p[1] - ay - t * dy)

    worst = 0.0
    for e, c, poly in zip(outlines, shaped["contacts"], shapes):
        world = [(c["center"][0] + x, c["center"][1] + y) for x, y in poly]
        edges = [(world[k], world[(k + 1) % len(world)]) for k in range(len(world) if len(world) > 2 else 1)]
        verts = e.get_points("xyb")
        pts = []
        for k, (x0, y0, bulge) in enumerate(verts):
            x1, y1, _ = verts[(k + 1) % len(verts)]
            if bulge == 0.0:
                pts += [(x0 + t * (x1 - x0), y0 + t * (y1 - y0)) for t in (0.0, 0.25, 0.5, 0.75)]
                continue
            center, a0, a1, radius = bulge_to_arc((x0, y0), (x1, y1), bulge)
            if a1 < a0:
                a1 += 2 * math.pi
            pts += [(center[0] + radius * math.cos(a0 + t * (a1 - a0)), center[1] + radius * math.sin(a0 + t * (a1 - a0)))
                    for t in (i / 16 for i in range(17))]
        for p in pts:
            worst = max(worst, abs(min(seg_dist(p, a, b) for a, b in edges) - 0.5))
    if worst > 1e-9:
        sys.exit(f"shaped pins: a point of the outline {worst} off the rounding radius")
    print(f"; shaped pins: 4 closed outlines with bulges, every point within {worst:.1e} mm of the rounding radius", end="")

    # The round trip with shaped pins: A.2's family with a capsule and a rounded triangle, exported,
    # its plates read back as the stationary link (the pins from the geometry file), the same rotation.
    rg, rdxf = os.path.join(d, "shaped_a2.json"), os.path.join(d, "shaped_a2.dxf")
    subprocess.run([vjsynth, "geometry", "P2P2", "--ch1", "1", "--ch2", "1", "--theta", "60", "--radius", "0.1",
                    "--shape", "capsule:length=0.05", "--shape", "c3=triangle:size=0.05", "-o", rg], check=True, stdout=subprocess.DEVNULL)
    subprocess.run([vjsynth, "export", rg, "--dxf", rdxf], check=True, stdout=subprocess.DEVNULL)

    def shaped_rotation(*extra):
        out = subprocess.run([vjsynth, "eval", rg, "--json", *extra], check=True, capture_output=True, text=True).stdout
        return json.loads(out)["max_undesired_rotation_rad"]
    s_native, s_back = shaped_rotation(), shaped_rotation("--walls-dxf", rdxf, "--strict")
    if not s_native > 0 or abs(s_native - s_back) > 1e-7:
        sys.exit(f"round trip, shaped pins: {s_native} rad native, {s_back} rad read from the DXF")
    print(f"; shaped round trip {s_native:.12g} = {s_back:.12g} rad")
