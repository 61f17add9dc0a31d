#!/usr/bin/env bash
# The main job on its embedded default: installs what is missing, builds, synthesizes every joint
# type for specs/default.json and compares them: out/default/comparison.{md,json} with the
# recommendation, out/default/report.html (drawings, profiles, CGAL slices; opens offline), each
# valid type's files under out/default/<type>/ and the recommended joint's joint.dxf.
# (`vjsynth synth` alone writes out/default/<type>/ and exits 1 when a type has no valid design;
# `compare` reports such a type as invalid in its table.)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target vjsynth
./build/vjsynth compare specs/default.json
