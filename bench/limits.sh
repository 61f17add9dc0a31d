#!/usr/bin/env bash
# The worst a single command can take under vjsynth's limits (issue 21, item 5; README, "Limits").
#
#   bench/limits.sh [BUILD_DIR] [OUT_DIR]
#
# Builds the worst inputs the documented limits allow (bench/worst_inputs.py) and runs each
# command on them as a user would, one at a time, printing for each: its exit status, user and
# wall seconds, and the work it spent (VJSYNTH_WORK_REPORT): a command that reaches the command
# work limit stops there with exit 1 and writes nothing, so its time is the worst that limit allows.
# Every case ends, by construction; the whole run takes about half an hour on 2 cores.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../build}"
out="${2:-$(mktemp -d /tmp/vj_limits.XXXXXX)}"
bin="$build/vjsynth"
spec="$here/../specs/default.json"
mkdir -p "$out"

python3 "$here/worst_inputs.py" "$out/zig64" --vjsynth "$bin" --points 20000 --contacts 64 >/dev/null
python3 "$here/worst_inputs.py" "$out/zig4" --vjsynth "$bin" --points 20000 --contacts 4 >/dev/null
python3 "$here/worst_inputs.py" "$out/syn" --vjsynth "$bin" --points 100 --contacts 4 --loads 64 --evaluations 20000 >/dev/null
"$bin" geometry P2P2 -o "$out/a2.json"
"$bin" geometry P2P2 --theta 80 --radius 0.25 --ch2 1.5 -o "$out/steep.json"  # the reachable search's known stall

printf '%-58s %6s %10s %10s %16s\n' "case" "exit" "user [s]" "wall [s]" "work"
run() {
  local name="$1"; shift
  local t0 t1 status work
  t0=$(date +%s.%N)
  VJSYNTH_WORK_REPORT=1 /usr/bin/time -f "%U" -o "$out/time.txt" "$@" >"$out/stdout.txt" 2>"$out/stderr.txt"
  status=$?
  t1=$(date +%s.%N)
  work=$(grep -o 'work: [0-9]*' "$out/stderr.txt" | tail -1 | cut -d' ' -f2)
  printf '%-58s %6s %10s %10.1f %16s\n' "$name" "$status" "$(tail -1 "$out/time.txt")" "$(echo "$t1 - $t0" | bc)" "${work:--}"
  if grep -q "work limit" "$out/stderr.txt"; then echo "    (stopped at the work limit)"; fi
}

run "eval: 20,000 wall points (zigzag) beside 64 contacts" "$bin" eval "$out/zig64/zigzag.json"
run "eval: 20,000 wall points (zigzag) beside 4 contacts" "$bin" eval "$out/zig4/zigzag.json"
run "eval A.2: --samples 100000" "$bin" eval "$out/a2.json" --samples 100000
run "eval steep P2P2: --reach-max-work 1e7" "$bin" eval "$out/steep.json" --reach-max-work 10000000
run "eval A.2: --method grid 100000x100000x100000" "$bin" eval "$out/a2.json" --method grid --grid-size 100000x100000x100000
run "synth: 64 load cases, max_evaluations 20,000 (P2P2)" "$bin" synth "$out/syn/loads.json" -q -o "$out/o1"
run "compare: max_evaluations 20,000, three types" "$bin" compare "$out/syn/budget.json" -q -o "$out/o2"
run "sweep: 10,000 points in one run (P2P2)" "$bin" sweep "$spec" --vary radius=0.5:2.5:10000 --types P2P2 -q -o "$out/o3"
run "sweep --optimize: 10,000 points in one run (P2P2)" "$bin" sweep "$spec" --vary radius=0.5:2.5:10000 --types P2P2 --optimize -q -o "$out/o4"
echo "inputs and outputs in $out"
