#!/usr/bin/env bash
# The ablation of the default profile (results/ablation.md): MPPI-IBVS CASE #0
# on the campaign's poses 1-40 (90 s episodes, each pose its campaign seed),
# at K = 2000 (Test 1's row) and K = 100 (Test 10's), with each mechanism of
# the default profile turned off in turn, one turned on (the brake group), and
# the paper profile; and MPPI-3DVS (Tests 19, 21) and MPPI-PBVS eq. 18 (Test
# 28) at K = 100 with their own mechanisms off in turn. One JSON-line file per
# variant under results/ablation/ (resumable); then the table, with the
# hand-written reading of results/ablation/reading.md. Needs the host-release
# build. Usage:
#   nice bash sim_host/scripts/run-ablation.sh [K2000|K100|schemes|all]
set -euo pipefail
cd "$(dirname "$0")/../.."
which=${1:-all}
campaign=${CAMPAIGN:-build/host-release/sim_host/mppi_vs_campaign}
out=results/ablation
mkdir -p "$out"
variants=(
  "default|--profile default"
  "no-ancillary|--profile default --ancillary 0"
  "no-ess|--profile default --ess-target 0"
  "no-antithetic|--profile default --no-antithetic"
  "no-nominal|--profile default --no-keep-nominal"
  "no-joint-term|--profile default --no-joint-limit-term"
  "plus-brake|--profile default --brake 0.05"
  "paper|--profile paper"
)
# Poses 1-40 of a campaign file (the same episodes: the same flags and seeds).
first40() { python3 -c 'import json,sys
for l in open(sys.argv[1]):
    if l.strip() and json.loads(l)["pose"] <= 40: sys.stdout.write(l)' "$1" >"$2"; }
for size in K100 K2000; do
  [ "$which" = all ] || [ "$which" = "$size" ] || continue
  test=$([ "$size" = K100 ] && echo 10 || echo 1)
  for v in "${variants[@]}"; do
    name=${v%%|*}
    flags=${v#*|}
    # The default and paper rows are Test 1 / 10's own episodes in the default and Table II campaigns.
    case $name in
      default) first40 "results/campaign-default/test$(printf %02d "$test").jsonl" "$out/$size-$name.jsonl" ;;
      paper) first40 "results/campaign/test$(printf %02d "$test").jsonl" "$out/$size-$name.jsonl" ;;
      *) "$campaign" --tests "$test" --poses 1-40 --extra "$flags" --out "$out/$size-$name.jsonl" --quiet ;;
    esac
  done
done
scheme_variants=(
  "default|--profile default"
  "no-image-term|--profile default --no-image-term"
  "no-joint-term|--profile default --no-joint-limit-term"
  "no-ancillary|--profile default --ancillary 0"
  "paper|--profile paper"
)
if [ "$which" = all ] || [ "$which" = schemes ]; then
  for test in 19 21 28; do
    for v in "${scheme_variants[@]}"; do
      name=${v%%|*}
      "$campaign" --tests "$test" --poses 1-40 --extra "${v#*|} --samples 100 --horizon 175" \
        --out "$out/T$test-K100-$name.jsonl" --quiet
    done
  done
fi
python3 sim_host/scripts/ablation_table.py "$out" > results/ablation.md
