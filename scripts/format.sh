#!/usr/bin/env bash
# Formats C and C++ sources with the repository's .clang-format, or with --check says which are
# not formatted (exit 1) without touching them. Only the files in scripts/formatted_files.txt are
# held to it: the tree was written before the .clang-format, and reformatting all of it at once
# would bury its history, so a file joins the list when it is written or reformatted (docs/style.md,
# "Formatting"). Usage: scripts/format.sh [--check] [FILE...]   (no FILE: every listed file)
set -euo pipefail
cd "$(dirname "$0")/.."
check=0
if [ "${1:-}" = "--check" ]; then
  check=1
  shift
fi
clang_format=${CLANG_FORMAT:-clang-format}
if ! command -v "$clang_format" >/dev/null 2>&1; then
  echo "format: $clang_format is not installed (apt-get install clang-format; scripts/setup.sh does)" >&2
  exit 1
fi
files=("$@")
if ((${#files[@]} == 0)); then
  while IFS= read -r line; do
    line=${line%%#*}
    line=${line//[[:space:]]/}
    [ -n "$line" ] && files+=("$line")
  done < scripts/formatted_files.txt
fi
status=0
for file in "${files[@]}"; do
  if [ ! -f "$file" ]; then
    echo "format: $file is listed but does not exist" >&2
    status=1
  elif ((check)); then
    if ! "$clang_format" --dry-run -Werror "$file" 2>/dev/null; then
      echo "format: $file is not formatted (scripts/format.sh $file)" >&2
      status=1
    fi
  else
    "$clang_format" -i "$file"
  fi
done
exit "$status"
