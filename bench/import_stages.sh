#!/bin/sh
# Import benchmark (issue §10): time per stage, triangles and instances by kind, GPU and host
# memory, tile streaming timestamps, for Aachen and Monaco with every feature on. Writes
# bench/results/import-<scene>.json (tiled, the default) and import-<scene>-whole.json
# (--tile-size 0: whole file parsed first) and prints the --timings lines.
# Usage: bench/import_stages.sh [BUILD_DIR]   (default build/release)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
polis=$build/apps/polis
out=$root/bench/results
mkdir -p "$out" "$root/out"
for scene in aachen monaco; do
  for mode in tiled whole; do
    suffix=; tile=250
    if [ "$mode" = whole ]; then suffix=-whole; tile=0; fi
    echo "== $scene ($mode, --tile-size $tile)"
    "$polis" render --scene "$root/scenes/$scene.toml" --tile-size "$tile" --quiet --timings \
      --timings-json "$out/import-$scene$suffix.json" --out "$root/out/import-$scene$suffix.png"
  done
done
