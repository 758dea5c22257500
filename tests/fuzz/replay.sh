#!/usr/bin/env bash
# Replays a committed corpus once through a libFuzzer binary of the sanitize build (ASan + UBSan
# abort on the first finding) and checks the coverage it reaches against the target's floor.
# usage: replay.sh BINARY CORPUS_DIR TARGET FLOORS_FILE
set -euo pipefail
bin=$1 corpus=$2 name=$3 floors=$4
floor=$(awk -v n="$name" '$1 == n { print $2 }' "$floors")
if [ -z "$floor" ]; then
  echo "replay: no coverage floor for $name in $floors" >&2
  exit 1
fi
if ! out=$("$bin" -runs=0 "$corpus" 2>&1); then
  echo "$out" | tail -60
  echo "replay: $name failed on its corpus" >&2
  exit 1
fi
cov=$(printf '%s\n' "$out" | sed -n 's/.*INITED cov: \([0-9]*\).*/\1/p' | tail -1)
echo "replay: $name covers ${cov:-0} edges over $(ls "$corpus" | wc -l) inputs (floor $floor)"
if [ "${cov:-0}" -lt "$floor" ]; then
  echo "replay: $name is below its coverage floor" >&2
  exit 1
fi
