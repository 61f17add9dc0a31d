#!/usr/bin/env bash
# The main job on its embedded default: installs what is missing, builds, and evaluates the
# thesis's A.2 P2P2 joint, writing out/a2/{geometry.json,evaluation.json,profile.csv}.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target vjsynth
./build/vjsynth demo -o out/a2
