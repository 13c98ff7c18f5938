#!/usr/bin/env bash
# After the host, aarch64 and m7 test runs: the command hashes printed by each
# target must be the same for each configuration. Prints them side by side.
set -euo pipefail
cd "$(dirname "$0")/.."
host=$(build/host-release/tests/test_platform --gtest_filter='Scenario.*Configuration*' | grep '^hash ')
a64=$(qemu-aarch64 -L /usr/aarch64-linux-gnu build/aarch64/tests/test_platform --gtest_filter='Scenario.*Configuration*' | grep '^hash ')
m7=""
for img in embedded paper joint_term; do
  h=$(timeout 120 qemu-system-arm -M mps2-an500 -nographic -semihosting-config enable=on,target=native \
        -icount shift=0,align=off,sleep=off -kernel build/m7/platform/board/mppi_vs_image_$img.elf 2>&1 |
      sed -n 's/^hash=\([0-9a-f]*\) .*/\1/p')
  m7+="hash $img=$h"$'\n'
done
echo "x86-64:";  echo "$host"
echo "aarch64:"; echo "$a64"
echo "cortex-m7:"; printf '%s' "$m7"
status=0
for cfg in embedded paper joint_term; do
  a=$(echo "$host" | sed -n "s/^hash $cfg=//p"); b=$(echo "$a64" | sed -n "s/^hash $cfg=//p")
  c=$(printf '%s' "$m7" | sed -n "s/^hash $cfg=//p")
  if [ -n "$a" ] && [ "$a" = "$b" ] && [ "$a" = "$c" ]; then echo "$cfg: identical ($a)"; else echo "$cfg: DIFFERENT"; status=1; fi
done
exit $status
