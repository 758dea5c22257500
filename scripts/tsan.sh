#!/usr/bin/env bash
# The ThreadSanitizer run: builds the tsan preset (clang, -fsanitize=thread on every library)
# and runs the tests of the loads whose threads hand work to each other
# (tests/unit/scene/threaded_loads.cpp: the tiled load with its parse thread, libosmium's PBF
# decoding pool and the stage threads; the baked-tile reader). Any data race fails the run.
# Not part of CI (a third build); run it after touching a threaded load. Results go to
# bench/tsan/results.md by hand.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -f build/tsan/build.ninja ]; then cmake --preset tsan >/dev/null; fi
cmake --build build/tsan --target test_scene_threaded_loads
# halt_on_error: the first race fails the test with its report; second_deadlock_stack: both
# stacks of a lock-order inversion.
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 ${TSAN_OPTIONS:-}" \
  ctest --preset tsan --output-on-failure -R ThreadedLoads "$@"
