#!/usr/bin/env bash
# Quick start, command 2: install dependencies, build, run every test on lavapipe with
# Vulkan validation layers on (any validation message fails a test), then the sanitizer build:
# the unit tests that need no device and the fuzz corpus replays (with their coverage floors)
# under ASan + UBSan. Arguments go to both ctest runs (e.g. -R Facade); POLIS_SKIP_SANITIZE=1
# runs the first part only.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh ci
export POLIS_VALIDATE=1
ctest --preset ci -j2 "$@"
if [ "${POLIS_SKIP_SANITIZE:-0}" != 1 ]; then
  scripts/build.sh sanitize
  ctest --preset sanitize -j2 "$@"
fi
