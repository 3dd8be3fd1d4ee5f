#!/usr/bin/env bash
# The main job: installs and builds, then opens the editor when there is a display; without one
# it shows the bundled example's skeleton and recognized motions and renders it to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
example=examples/walk_and_flip.json
doodle=build/bin/doodle
if [ -n "${DISPLAY:-}" ] && "$doodle" --help | grep -q "^  edit"; then
  exec "$doodle" edit "$example"
fi
echo "== skeleton of $example"
"$doodle" character "$example"
echo "== motions recognized in $example"
"$doodle" recognize "$example"
if "$doodle" --help | grep -q "^  render"; then
  mkdir -p out
  "$doodle" render "$example" -o out/walk_and_flip.mp4
  echo "== rendered out/walk_and_flip.mp4"
fi
