#!/usr/bin/env bash
# Runs the whole test suite: installs what is missing, builds, runs ctest.
# With --sanitize it runs the same suite built with AddressSanitizer + UndefinedBehaviorSanitizer
# (in build-sanitize/), which CI runs after the plain suite (docs/style.md, "What CI runs"); arguments after --sanitize go to ctest
# (`--sanitize -L unit` runs only the stages' unit tests, `-L unit-render` one stage's).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
# setup.sh installs ffmpeg, Mesa's EGL, gltf-validator and three.js: tests needing them must run.
export DOODLE_REQUIRE_TOOLS=${DOODLE_REQUIRE_TOOLS:-1}
if [ "${1:-}" = "--sanitize" ]; then
  shift
  BUILD_DIR=build-sanitize scripts/setup.sh -DDOODLE_SANITIZE=ON -DDOODLE_BENCHMARKS=OFF -DDOODLE_WERROR=ON
  cd build-sanitize
  # A report stops the process that made it (-fno-sanitize-recover, halt_on_error). ASan's and
  # LSan's are written to sanitizer-reports/, so that one fails this run even where it was in a
  # child process whose failure a test expected (a `doodle` run that must exit 1) or whose stderr
  # a test kept to itself. UBSan's go to stderr only (the combined runtime ignores log_path for
  # them), so it exits with 86, a status no doodle command has
  # (docs/contract.md, "Exit status and errors": 0, 1 or 2), which a test of an error then sees.
  reports=$PWD/sanitizer-reports
  rm -rf "$reports"
  mkdir -p "$reports"
  export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:check_initialization_order=1:strict_init_order=1:log_exe_name=1:log_path=$reports/asan"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=86"
  status=0
  ctest --output-on-failure -j"$jobs" --timeout 1800 "$@" || status=$?
  # LeakSanitizer's own failure to run its check (its tracer thread crashing, "LeakSanitizer has
  # encountered a fatal error" with no ERROR line) finds nothing: it is shown, and does not fail
  # the run. Any report of a finding does.
  findings=0
  for report in "$reports"/*; do
    [ -e "$report" ] || continue
    echo "== sanitizer report $report" >&2
    cat "$report" >&2
    if grep -q "LeakSanitizer has encountered a fatal error" "$report" && ! grep -q "ERROR:" "$report"; then
      echo "test: (LeakSanitizer could not run its check in that process: no finding)" >&2
    else
      findings=1
    fi
  done
  if [ "$findings" = 1 ]; then
    echo "test: the sanitizers reported (above, and kept in $reports)" >&2
    status=1
  fi
  exit "$status"
fi
# Warnings are errors here (and so in CI): a new warning fails the tests, not a later reader.
scripts/setup.sh -DDOODLE_WERROR=ON
cd build
ctest --output-on-failure -j"$jobs" --timeout 900
