#!/usr/bin/env bash
# Regenerates the drawings of docs/joints.md (docs/img/*.svg) from the joint library.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/vjsynth
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
draw() {  # name type variation radius [extra draw options]
  local name=$1 type=$2 var=$3 r=$4; shift 4
  $bin geometry "$type" --variation "$var" --theta 60 --radius "$r" -o "$tmp/$name.json"
  $bin draw "$tmp/$name.json" "$@" -o "docs/img/$name.svg"
}
draw p1p1_v1_point P1P1 1 0
draw p1p1_v2_point P1P1 2 0
draw p1p1_v3_point P1P1 3 0
draw p1p1_v3_circular P1P1 3 0.1 --show-peak
draw p1p2_v1_point P1P2 1 0
draw p1p2_v2_point P1P2 2 0
draw p1p2_v2_circular P1P2 2 0.1 --show-peak
draw p2p1_v2_circular P2P1 2 0.1 --show-peak
draw p2p2_point P2P2 1 0
draw p2p2_circular P2P2 1 0.1 --show-peak
# Configuration-space slices of the P2P2 joint (thesis figures 3.5 to 3.8): at no rotation and at
# its peak rotation, 1.719 deg (docs/joints.md's table).
$bin geometry P2P2 --theta 60 --radius 0.1 -o "$tmp/p2p2.json"
$bin draw "$tmp/p2p2.json" --slice-deg 0 --zoom 0.5 -o docs/img/p2p2_slice_0.svg
$bin draw "$tmp/p2p2.json" --slice-deg 1.719 --zoom 0.5 -o docs/img/p2p2_slice_peak.svg
# The thesis's question (section 8.2): P2P2 at 75 deg synthesized with circular and with rounded
# square pins, specs/default.json's loads and limits (docs/joints.md, "Synthesized with a shape").
$bin compare specs/square_pins_75.json --shapes circle,square -q -o "$tmp/shapes"
cp "$tmp/shapes/circle/P2P2/drawing.svg" docs/img/p2p2_75_circle_pins.svg
cp "$tmp/shapes/square/P2P2/drawing.svg" docs/img/p2p2_75_square_pins.svg
echo "wrote docs/img/*.svg"
