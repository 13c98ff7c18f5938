#!/usr/bin/env bash
# Where a Cortex-M7 firmware image spends its cycles, by source file and
# line, on the timing model of m7-cycle-budget.sh (one cycle per instruction
# plus the divides' and square roots' latencies): the same QEMU run, with
# mppi_vs_m7_cycles --profile counting each guest instruction address, then
# arm-none-eabi-addr2line for the lines. Inlined code counts at the line it
# was inlined from. The image needs line information, which -g adds without
# changing the code:
#   cmake --preset m7 -B build/m7g -DCMAKE_CXX_FLAGS_RELEASE="-O3 -DNDEBUG -g"
#   cmake --build build/m7g --target mppi_vs_image_k100
#   bash sim_host/scripts/m7-profile.sh build/m7g/platform/board/mppi_vs_image_k100.elf [LINES]
# Prints the budget table, then the files and the LINES (default 30) hottest
# lines with their share of the cycles. Needs the host-release build.
set -euo pipefail
elf=$1
top=${2:-30}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
status=0  # the image's own verdict (its hash check), reported at the end
bash "$(dirname "$0")/m7-cycle-budget.sh" "$elf" --profile "$dir/profile" || status=$?
cut -d' ' -f1 "$dir/profile" | sed 's/^/0x/' | arm-none-eabi-addr2line -e "$elf" >"$dir/lines"
# "ADDRESS INSTRUCTIONS CYCLES /path/file.hpp:123 (discriminator 2)" -> file.hpp:123
paste -d' ' "$dir/profile" "$dir/lines" | awk '{ n = split($4, p, "/"); print $3, p[n] }' >"$dir/cycles"
share() {  # $1: awk expression of the key from "file:line"
  awk -v top="$top" '{ key = '"$1"'; c[key] += $1; total += $1 }
    END { for (k in c) printf "%6.1f %% %14.0f  %s\n", 100 * c[k] / total, c[k], k }' "$dir/cycles" |
    sort -rn | awk -v n="$top" 'NR <= n'  # not head: sort would die of SIGPIPE under pipefail
}
printf '\n%% of cycles, cycles, source file:\n'
share 'substr($2, 1, index($2 ":", ":") - 1)'
printf '\n%% of cycles, cycles, source line:\n'
share '$2'
exit "$status"
