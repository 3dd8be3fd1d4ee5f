#!/usr/bin/env bash
# Runs the whole test suite: installs what is missing, builds, runs ctest; then the same suite
# built with AddressSanitizer + UndefinedBehaviorSanitizer (skip with DOODLE_SKIP_SANITIZE=1).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
scripts/setup.sh
(cd build && ctest --output-on-failure -j"$jobs" --timeout 900)
if [ "${DOODLE_SKIP_SANITIZE:-0}" != 1 ]; then
  BUILD_DIR=build-sanitize scripts/setup.sh -DDOODLE_SANITIZE=ON -DDOODLE_BENCHMARKS=OFF
  (cd build-sanitize && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure -j"$jobs" --timeout 1800)
fi
