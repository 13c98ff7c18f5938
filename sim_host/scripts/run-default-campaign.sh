#!/usr/bin/env bash
# The default profile on the campaign's 120 poses (results/default-table.md):
# the rows of sim_host/data/campaign/tests-default.csv with --profile default,
# one JSON-line file per test under results/campaign-default/ (resumable),
# Test 1 also on the fresh 60 poses (poses-fresh60.csv), then the table beside
# C-IBVS (results/campaign/test06.jsonl, test13.jsonl) and the paper. Needs the
# host-release build; hours on 2 cores for the K = 2000 rows. Usage:
#   nice bash sim_host/scripts/run-default-campaign.sh [TEST_IDS]   (default: all)
set -euo pipefail
cd "$(dirname "$0")/../.."
campaign=build/host-release/sim_host/mppi_vs_campaign
tests=sim_host/data/campaign/tests-default.csv
out=results/campaign-default
mkdir -p "$out"
ids=${1:-1,10,29,12,18,30,19,21,28}
for id in ${ids//,/ }; do
  case $id in
    29) file=board.jsonl ;;
    30) file=test30-c-ibvs.jsonl ;;
    6 | 13 | 20 | 22 | 24) continue ;;  # the classical laws at their defaults: Table II's files
    *) file=$(printf 'test%02d.jsonl' "$id") ;;
  esac
  "$campaign" --tests-file "$tests" --tests "$id" --extra "--profile default" --out "$out/$file" --quiet
done
"$campaign" --tests-file "$tests" --tests 1 --poses-file sim_host/data/campaign/poses-fresh60.csv \
  --extra "--profile default" --out "$out/fresh60-test01.jsonl" --quiet
bash sim_host/scripts/make-default-table.sh
