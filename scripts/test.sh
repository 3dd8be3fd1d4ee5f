#!/usr/bin/env bash
# Runs the whole test suite: installs what is missing, builds, runs ctest.
# With --sanitize it runs the same suite built with AddressSanitizer + UndefinedBehaviorSanitizer
# (in build-sanitize/).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
# setup.sh installs ffmpeg, Mesa's EGL, gltf-validator and three.js: tests needing them must run.
export DOODLE_REQUIRE_TOOLS=${DOODLE_REQUIRE_TOOLS:-1}
if [ "${1:-}" = "--sanitize" ]; then
  BUILD_DIR=build-sanitize scripts/setup.sh -DDOODLE_SANITIZE=ON -DDOODLE_BENCHMARKS=OFF -DDOODLE_WERROR=ON
  cd build-sanitize
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j"$jobs" --timeout 1800
  exit
fi
# Warnings are errors here (and so in CI): a new warning fails the tests, not a later reader.
scripts/setup.sh -DDOODLE_WERROR=ON
cd build
ctest --output-on-failure -j"$jobs" --timeout 900
