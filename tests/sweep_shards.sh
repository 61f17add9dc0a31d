#!/usr/bin/env bash
# A sweep run in three shards under GNU parallel and merged equals the same sweep run whole.
# Usage: sweep_shards.sh VJSYNTH SPECS_DIR
set -euo pipefail
bin=$1 specs=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
vary=(--vary radius=0.5:2.5:4 --vary theta=50:80:3 --types P2P2,P1P1 -q -j 1)
"$bin" sweep "$specs/default.json" "${vary[@]}" -o "$dir/whole" >/dev/null
parallel --will-cite --halt now,fail=1 "$bin" sweep "$specs/default.json" "${vary[@]}" --shard {}/3 -o "$dir/parts" ::: 0 1 2 >/dev/null
"$bin" merge "$dir"/parts/sweep.shard-*-of-3.csv -o "$dir/merged.csv"
if cmp -s "$dir/whole/sweep.csv" "$dir/merged.csv"; then
  echo "sharded sweep merged: identical to the whole sweep ($(($(wc -l < "$dir/merged.csv") - 1)) points)"
else
  echo "sharded sweep differs from the whole one:"; diff "$dir/whole/sweep.csv" "$dir/merged.csv" | head; exit 1
fi
# A part given twice is an error.
if "$bin" merge "$dir"/parts/sweep.shard-0-of-3.csv "$dir"/parts/sweep.shard-0-of-3.csv -o "$dir/bad.csv" 2>/dev/null; then
  echo "merge accepted a repeated part"; exit 1
fi
# A shard left out is an error (it used to merge as if fine).
if "$bin" merge "$dir"/parts/sweep.shard-0-of-3.csv "$dir"/parts/sweep.shard-1-of-3.csv -o "$dir/bad.csv" 2>/dev/null; then
  echo "merge accepted a missing shard"; exit 1
fi
# Shards of another sweep with the same header are an error.
"$bin" sweep "$specs/default.json" --vary radius=0.5:2.5:4 --vary theta=51:80:3 --types P2P2,P1P1 -q -j 1 --shard 2/3 \
  -o "$dir/other" >/dev/null
if "$bin" merge "$dir"/parts/sweep.shard-0-of-3.csv "$dir"/parts/sweep.shard-1-of-3.csv "$dir/other/sweep.shard-2-of-3.csv" -o "$dir/bad.csv" 2>/dev/null; then
  echo "merge accepted a shard of another sweep"; exit 1
fi
[ ! -e "$dir/bad.csv" ] || { echo "a refused merge wrote its output"; exit 1; }
