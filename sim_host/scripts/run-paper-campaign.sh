#!/usr/bin/env bash
# Runs the paper's whole campaign (28 tests x 120 poses) one test at a time,
# one JSON-line file per test under results/campaign/, then writes
# results/paper-table.md. Resumable: episodes already in a file are skipped,
# so after an interruption run it again. Usage (from the repository root,
# after building the host-release preset):
#   nice bash sim_host/scripts/run-paper-campaign.sh [JOBS] [TEST IDS...]
set -euo pipefail
# MPPI_VS_CAMPAIGN: a copy of the binary, so that rebuilding during a long run is safe.
campaign=${MPPI_VS_CAMPAIGN:-build/host-release/sim_host/mppi_vs_campaign}
jobs=${1:-$(nproc)}
shift || true
# The cheap classical tests first, then the MPPI tests by what they say most about.
tests=("$@")
[ ${#tests[@]} -gt 0 ] || tests=(6 7 13 20 22 24 25 1 4 2 3 26 23 28 19 5 10 11 12 14 15 16 17 18 8 9 21 27)
mkdir -p results/campaign
for t in "${tests[@]}"; do
  "$campaign" --tests "$t" --jobs "$jobs" --out "results/campaign/test$(printf %02d "$t").jsonl" --quiet
  echo "$(date -u +%FT%TZ) test $t done: $(wc -l < "results/campaign/test$(printf %02d "$t").jsonl") episodes"
done
"$campaign" --merge --report results/paper-table.md results/campaign/test*.jsonl
# The machine, and the discussion written by whoever ran it.
{ echo; echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')."; } >> results/paper-table.md
[ -f results/campaign/discussion.md ] && cat results/campaign/discussion.md >> results/paper-table.md || true
