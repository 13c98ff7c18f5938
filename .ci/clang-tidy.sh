#!/usr/bin/env bash
# clang-tidy (.clang-tidy) over every translation unit of the host build and
# the project headers they include; any finding fails. Needs the host-release
# preset configured (its compile_commands.json). Usage: bash .ci/clang-tidy.sh [JOBS]
set -euo pipefail
cd "$(dirname "$0")/.."
db=build/host-release
[ -f "$db/compile_commands.json" ] || cmake --preset host-release >/dev/null
jobs=${1:-$(nproc)}
# GCC-only warning flags in the database are unknown to clang: not an error here.
files=$(grep '"file":' "$db/compile_commands.json" | sed -E 's/.*"file": *"([^"]+)".*/\1/' | sort -u)
printf '%s\n' $files | xargs -P "$jobs" -n 4 clang-tidy -p "$db" --quiet --extra-arg=-Wno-unknown-warning-option 2>&1 \
  | grep -v -E '^[0-9]+ warnings? (and [0-9]+ errors? )?generated|^Suppressed [0-9]+ warnings|^Use -header-filter|^Error while processing' \
  | tee /tmp/clang-tidy.log
if grep -q -E '(warning|error):' /tmp/clang-tidy.log; then
  echo "clang-tidy: findings above" >&2
  exit 1
fi
echo "clang-tidy: clean ($(printf '%s\n' $files | wc -l) translation units)"
