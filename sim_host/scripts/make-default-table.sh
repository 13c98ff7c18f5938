#!/usr/bin/env bash
# results/default-table.md from the JSON lines of results/campaign-default/
# (run-default-campaign.sh) and C-IBVS's rows of Table II.
set -euo pipefail
cd "$(dirname "$0")/../.."
campaign=build/host-release/sim_host/mppi_vs_campaign
tests=sim_host/data/campaign/tests-default.csv
out=results/campaign-default
tmp=$(mktemp)
fresh=$(mktemp)
trap 'rm -f "$tmp" "$fresh"' EXIT
files=$(ls "$out"/test*.jsonl "$out"/board.jsonl 2>/dev/null || true)
"$campaign" --merge --tests-file "$tests" --report "$tmp" $files results/campaign/test06.jsonl results/campaign/test13.jsonl \
  results/campaign/test20.jsonl results/campaign/test22.jsonl results/campaign/test24.jsonl
{
  echo "# The default profile on the campaign's poses"
  echo
  echo "MPPI rows: \`--profile default\` (\`docs/mppi.md\`, \"Profiles\": Table I plus the ancillary proposal"
  echo "of the scheme's classical law, the adaptive temperature, antithetic pairs, noise-free"
  echo "samples, the joint-limit term and, for MPPI-3DVS and MPPI-PBVS eq. 18, the image term),"
  echo "on the 120 poses and seeds of Table II (\`results/paper-table.md\` runs the same rows"
  echo "under \`--profile paper\`). The classical rows 6, 13, 20, 22 and 24 are Table II's own"
  echo "files; rows 29 and 30 have no counterpart in the paper. Made by"
  echo "\`sim_host/scripts/run-default-campaign.sh\`; what each mechanism buys is in"
  echo "\`results/ablation.md\`."
  if [ -n "${PARTIAL_FILES:-}" ]; then
    echo
    echo "The joint-limit term's bound now follows a reading that lies inside the margin (commit"
    echo "709d1e1), which changes an episode only if a joint reading enters the margin. Tests 10,"
    echo "19, 28 and 29 were rerun in full with it: in each, exactly the six episodes of the poses"
    echo "that start inside the margin (23, 33, 71, 80, 92, 100) changed, and the other 114 lines"
    echo "are the same bits. Tests 1 and 12 and the fresh 60 had those episodes rerun first, then"
    echo "were rerun in full: every line came out the same. In ${PARTIAL_FILES} only the episodes of"
    echo "the poses that start inside the margin were rerun; the other lines are the previous"
    echo "build's, to be confirmed by a full rerun."
  fi
  echo
  sed '1,2d' "$tmp"
  if [ -s "$out/fresh60-test01.jsonl" ]; then
    echo
    echo "## Test 1 on 60 fresh poses"
    echo
    echo "\`sim_host/data/campaign/poses-fresh60.csv\`: \`mppi_vs_gen_poses --seed 60613\`, a seed chosen"
    echo "before any run used it, the first 60 poses that are not the paper's pinned tasks."
    echo
    "$campaign" --merge --tests-file "$tests" --tests 1 --report "$fresh" "$out/fresh60-test01.jsonl" >/dev/null
    awk '/^\| # \| test/ { on = 1 } on && !/^\|/ { exit } on' "$fresh"
  fi
} >results/default-table.md
echo "wrote results/default-table.md"
