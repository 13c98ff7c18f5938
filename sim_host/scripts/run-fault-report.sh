#!/usr/bin/env bash
# Success rates under each feature-path fault on the campaign's 120
# poses for C-IBVS (Test 6's law: lambda_s 0.5, twist bounds 0.2 m/s,
# 0.7 rad/s), MPPI-IBVS (Test 10: K = 100) and MPPI-PBVS with eq. 17 (Test 26
# at K = 100). K = 100 makes 1200 MPPI episodes affordable on a small machine
# (MPPI_K=2000 for the paper's K: hours); both MPPI schemes get Test 11's
# clamp g(v), 0.5 m/s and 0.3 rad/s, so that the bound check means something.
# One JSON-line file per (fault, scheme) under results/faults/, then
# results/fault-report.md. Resumable.
#   bash sim_host/scripts/run-fault-report.sh [JOBS]
set -euo pipefail
campaign=${MPPI_VS_CAMPAIGN:-build/host-release/sim_host/mppi_vs_campaign}
jobs=${1:-$(nproc)}
mppi="--samples ${MPPI_K:-100} --horizon 175 --vmax 0.5 --wmax 0.3"
mkdir -p results/faults
declare -A faults=(
  [none]=""
  [drop10]="--drop-rate 0.1"
  [latency3]="--latency 3"
  [burst5px]="--noise-burst 5 2 5"
  [occlude1s]="--occlude 1 5 1"
)
for f in none drop10 latency3 burst5px occlude1s; do
  extra=()
  [ -n "${faults[$f]}" ] && extra=(--extra "${faults[$f]}")
  "$campaign" --tests 6 "${extra[@]}" --jobs "$jobs" --out "results/faults/$f-c-ibvs.jsonl" --quiet
  "$campaign" --tests 10 --extra "$mppi ${faults[$f]}" --jobs "$jobs" --out "results/faults/$f-mppi-ibvs.jsonl" --quiet
  "$campaign" --tests 26 --extra "$mppi ${faults[$f]}" --jobs "$jobs" --out "results/faults/$f-mppi-pbvs.jsonl" --quiet
  echo "$(date -u +%FT%TZ) fault $f done"
done
python3 sim_host/scripts/fault_report.py results/faults > results/fault-report.md
