#!/usr/bin/env bash
# Quick start, command 1: install dependencies, build, render the default scene (Aachen)
# to out/aachen-overview.png. Extra arguments go to `polis render`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh release polis
mkdir -p out
build/release/apps/polis render --view overview --out out/aachen-overview.png --timings "$@"
echo "wrote out/aachen-overview.png"
