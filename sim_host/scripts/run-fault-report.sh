#!/usr/bin/env bash
# The product under a real camera's and robot's faults (results/fault-report.md,
# docs/reliability.md): each fault on each controller, with MPPI's prediction
# on and off (--no-prediction, the ablation), one JSON-line file per
# (fault, controller, variant) under $OUT, then the report. Resumable.
# Variants: on (the default), off (--no-prediction: MPPI stops as the
# classical laws do), model (--model-lag: the rollouts model the robot's lag). Controllers
# (rows of sim_host/data/campaign/tests-default.csv, --profile default):
#   mppi-board  MPPI-IBVS at the board's size (row 29)    mppi  MPPI-IBVS, 2000 x 175 (row 1)
#   mppi-pbvs   MPPI-PBVS eq. 18 (row 28)                 c-ibvs  C-IBVS (row 6, the stop policy)
# Usage: bash sim_host/scripts/run-fault-report.sh [CONTROLLERS] [FAULTS]
#   POSES=all|1-40 POSES_FILE=... POSES_TEXT="..." OUT=results/faults REPORT=results/fault-report.md
#   JOBS=2 VARIANTS=on,off (defaults: the 120 campaign poses, every variant that applies). The rows
#   of issue 37's report at 2000 x 175 take hours (about 27 s an episode on a 2-core EPYC).
set -euo pipefail
cd "$(dirname "$0")/../.."
campaign=build/host-release/sim_host/mppi_vs_campaign
tests=sim_host/data/campaign/tests-default.csv
out=${OUT:-results/faults}
poses_file=${POSES_FILE:-sim_host/data/campaign/poses.csv}
poses=${POSES:-all}
jobs=${JOBS:-$(nproc)}
controllers=${1:-mppi-board,c-ibvs,mppi-pbvs,mppi}
faults=${2:-none,latency3,latency7,drop10,drop30,hide1s,hide3s,hide3s-early,hide2pts1s,burst5px,lag50,lag100,combined}
declare -A flags=(
  [none]=""
  [latency3]="--latency 3"
  [latency7]="--latency 7"
  [drop10]="--drop-rate 0.1"
  [drop30]="--drop-rate 0.3"
  [hide1s]="--occlude 1 5 1"
  [hide3s]="--occlude 1 5 3"
  [hide3s-early]="--occlude 1 1 3"
  [hide2pts1s]="--occlude 12 5 1"
  [burst5px]="--noise-burst 5 2 5"
  [lag50]="--actuator-lag 0.05"
  [lag100]="--actuator-lag 0.1"
  [combined]="--latency 3 --drop-rate 0.1 --noise --actuator-lag 0.1"
)
declare -A row=([mppi-board]=29 [mppi]=1 [mppi-pbvs]=28 [c-ibvs]=6)
mkdir -p "$out"
for f in ${faults//,/ }; do
  for c in ${controllers//,/ }; do
    variants=(on)
    if [ "$c" != c-ibvs ]; then
      case $f in
        none) ;;
        lag50 | lag100) variants=(on model) ;;
        combined) variants=(on off model) ;;
        *) variants=(on off) ;;
      esac
    fi
    [ -n "${VARIANTS:-}" ] && read -r -a variants <<< "${VARIANTS//,/ }"
    lag=$(sed -n 's/.*--actuator-lag \([0-9.]*\).*/\1/p' <<< "${flags[$f]}")
    for v in "${variants[@]}"; do
      extra="--profile default ${flags[$f]}"
      [ "$v" = off ] && extra="$extra --no-prediction"
      [ "$v" = model ] && extra="$extra --model-lag $lag"
      "$campaign" --tests-file "$tests" --tests "${row[$c]}" --poses-file "$poses_file" --poses "$poses" \
        --extra "$extra" --jobs "$jobs" --out "$out/$f-$c-$v.jsonl" --quiet
    done
  done
  echo "$(date -u +%FT%TZ) fault $f done"
done
python3 sim_host/scripts/fault_report.py "$out" "${POSES_TEXT:-the 120 campaign poses}" \
  > "${REPORT:-results/fault-report.md}"
