#!/usr/bin/python3
"""The DXF vjsynth exports opens in ezdxf (Debian's python3-ezdxf) with a clean audit: no errors and
nothing to repair; plates are closed LWPOLYLINEs, pins circles, the link's outline on its layer;
$INSUNITS says millimetres. Usage: dxf_audit.py VJSYNTH"""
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
    xs = [p[0] for e in plates for p in e.get_points()]
    print(f"ezdxf {doc.dxfversion}: clean audit; 2 closed plates spanning {max(xs) - min(xs):.1f} mm, 4 pins, the link's outline")
