#!/usr/bin/env bash
# The main job on its embedded default: installs what is missing, builds, and synthesizes every
# joint type for specs/default.json, writing out/default/<type>/{geometry.json, summary.json,
# profile.csv, drawing.svg}.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target vjsynth
./build/vjsynth synth specs/default.json
