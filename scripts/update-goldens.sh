#!/usr/bin/env bash
# Re-renders every golden image in tests/golden/ from the current code. Review the changed PNGs
# (git diff --stat, and look at them) before committing: goldens change only on purpose.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh ci test_image_render
POLIS_UPDATE_GOLDENS=1 POLIS_VALIDATE=1 build/ci/tests/image/test_image_render "$@"
git status --short tests/golden
