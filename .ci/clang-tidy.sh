#!/usr/bin/env bash
# clang-tidy (.clang-tidy) over every translation unit of the host build and
# the project headers they include; any finding fails. Needs the host-release
# preset configured (its compile_commands.json).
#   bash .ci/clang-tidy.sh [JOBS] [FILES...]   (default: all files, nproc jobs)
set -euo pipefail
cd "$(dirname "$0")/.."
db=build/host-release
[ -f "$db/compile_commands.json" ] || cmake --preset host-release >/dev/null
jobs=${1:-$(nproc)}
shift || true
files=("$@")
if [ ${#files[@]} -eq 0 ]; then
  mapfile -t files < <(grep '"file":' "$db/compile_commands.json" | sed -E 's/.*"file": *"([^"]+)".*/\1/' | sort -u)
fi
raw=$(mktemp)
trap 'rm -f "$raw"' EXIT
# The database is GCC's. Its GCC-only warning flags are unknown to clang (not
# an error here), and clang's -Wconversion implies -Wsign-conversion, which
# GCC's does not: -Wno-sign-conversion keeps the warning set GCC's, as the
# clang builds do (cmake/ProjectOptions.cmake). Without it, a file checked
# without the static analyzer (tests/, bench/) fails on int indices into
# std::array: with -Werror they are errors, always reported. (With any
# analyzer check on, clang-tidy 14 reports them as warnings instead, which the
# Checks filter hides; that is why the whole-analyzer configuration passed.)
status=0
printf '%s\n' "${files[@]}" | xargs -P "$jobs" -n 1 clang-tidy -p "$db" --quiet \
  --extra-arg=-Wno-unknown-warning-option --extra-arg=-Wno-sign-conversion >"$raw" 2>&1 || status=$?
# Drop clang-tidy's own chatter; what is left are findings.
grep -v -E '^[0-9]+ warnings? (and [0-9]+ errors? )?generated|^Suppressed [0-9]+ warnings|^Use -header-filter' \
  "$raw" || true
if [ "$status" -ne 0 ] || grep -q -E '(warning|error):' "$raw"; then
  echo "clang-tidy: findings above (exit status $status)" >&2
  exit 1
fi
echo "clang-tidy: clean (${#files[@]} translation units)"
