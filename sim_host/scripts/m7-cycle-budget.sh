#!/usr/bin/env bash
# The Cortex-M7 cycle budget of a firmware image (toolchain/README.md, "Timing
# model"): runs the image under qemu-system-arm as the board tests do, with
# QEMU's log of every translated and executed block piped to
# mppi_vs_m7_cycles, which counts the divides and square roots that -icount
# prices as one instruction. Slow: QEMU logs each block it runs (about 5 min
# for the sweep image on a 2-vCPU VM). Needs the m7 and host-release builds.
#   bash sim_host/scripts/m7-cycle-budget.sh build/m7/platform/board/mppi_vs_image_sweep.elf [TOOL FLAGS]
# Flags after the image go to mppi_vs_m7_cycles (m7-profile.sh passes --profile).
set -euo pipefail
elf=$1
shift
tool=${MPPI_VS_M7_CYCLES:-build/host-release/sim_host/mppi_vs_m7_cycles}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
mkfifo "$dir/log"
qemu-system-arm -M mps2-an500 -nographic -semihosting-config enable=on,target=native \
  -icount shift=0,align=off,sleep=off -kernel "$elf" -d in_asm,exec,nochain -D "$dir/log" >"$dir/report" 2>&1 &
qemu=$!
# The image writes through semihosting to stderr, unbuffered, so the report
# is complete when QEMU closes the log at exit.
"$tool" --report "$dir/report" "$@" <"$dir/log"
wait "$qemu"
