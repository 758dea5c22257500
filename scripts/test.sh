#!/usr/bin/env bash
# Quick start, command 2: install dependencies, build, run every test on lavapipe with
# Vulkan validation layers on (any validation message fails a test).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh ci
export POLIS_VALIDATE=1
ctest --preset ci -j2 "$@"
