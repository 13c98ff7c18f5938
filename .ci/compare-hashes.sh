#!/usr/bin/env bash
# After the host, aarch64 and m7 test runs: the command hashes printed by each
# target must be the same for each configuration (CASE #0 four ways, the
# board's under faults, and each model of the scheme sweep). Prints them side by side.
set -euo pipefail
cd "$(dirname "$0")/.."
filter='Scenario.*Configuration*:Scenario.EverySchemeMatchesHostHash'
# A target that fails or prints nothing leaves its hashes empty: the comparison
# below then reports DIFFERENT, after printing what the others gave.
host=$(build/host-release/tests/test_platform --gtest_filter="$filter" | grep '^hash ' || true)
a64=$(qemu-aarch64 -L /usr/aarch64-linux-gnu build/aarch64/tests/test_platform --gtest_filter="$filter" |
  grep '^hash ' || true)
qemu_m7() {
  timeout 120 qemu-system-arm -M mps2-an500 -nographic -semihosting-config enable=on,target=native \
    -icount shift=0,align=off,sleep=off -kernel "build/m7/platform/board/mppi_vs_image_$1.elf" 2>&1
}
m7=""
for img in embedded paper joint_term default k100; do
  run=$(qemu_m7 "$img" || true)
  h=$(sed -n 's/^hash=\([0-9a-f]*\) .*/\1/p' <<< "$run")
  m7+="hash $img=$h"$'\n'
  # The default image also replays the scenario under faults.
  [ "$img" = default ] && m7+="$(sed -n 's/^hash \(default_faults\)=\([0-9a-f]*\) .*/hash \1=\2/p' <<< "$run")"$'\n'
done
# The scheme sweep image prints one "hash NAME=H expected=..." line per model.
m7+=$(qemu_m7 sweep | sed -n 's/^hash \([a-z0-9_]*\)=\([0-9a-f]*\) .*/hash \1=\2/p' || true)$'\n'
echo "x86-64:";  echo "$host"
echo "aarch64:"; echo "$a64"
echo "cortex-m7:"; printf '%s' "$m7"
status=0
for cfg in embedded paper joint_term default default_faults k100 ibvs_case1 ibvs_case2 ibvs_case3 3dvs pbvs_none pbvs_eq17 pbvs_eq18; do
  a=$(echo "$host" | sed -n "s/^hash $cfg=//p"); b=$(echo "$a64" | sed -n "s/^hash $cfg=//p")
  c=$(printf '%s' "$m7" | sed -n "s/^hash $cfg=//p")
  if [ -n "$a" ] && [ "$a" = "$b" ] && [ "$a" = "$c" ]; then echo "$cfg: identical ($a)"; else echo "$cfg: DIFFERENT"; status=1; fi
done
exit $status
