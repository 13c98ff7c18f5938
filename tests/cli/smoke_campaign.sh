#!/bin/sh
# Smoke campaign, end to end: a few tests x poses at a small K and a short
# duration, run once whole and once as two shards under GNU parallel; the
# merged report must equal the single run's (its Timing section aside).
#   smoke_campaign.sh MPPI_VS_CAMPAIGN WORKDIR
set -eu
campaign=$1
work=$2
rm -rf "$work" && mkdir -p "$work"
set -- --tests 1,6,19,24,26 --poses 1-3,113 --extra "--samples 32 --horizon 20 --duration 3" --hold 1
"$campaign" "$@" --jobs 2 --out "$work/all.jsonl" --report "$work/all.md" --quiet
parallel -q --halt now,fail=1 "$campaign" "$@" --jobs 1 --quiet --shard {}/2 --out "$work/shard{}.jsonl" ::: 1 2
"$campaign" --merge --tests 1,6,19,24,26 --poses 1-3,113 --report "$work/merged.md" "$work/shard1.jsonl" "$work/shard2.jsonl"
test "$(wc -l < "$work/all.jsonl")" -eq 20
test "$(cat "$work/shard1.jsonl" "$work/shard2.jsonl" | wc -l)" -eq 20
test "$(wc -l < "$work/shard1.jsonl")" -eq 10
grep -q '^20 episodes over 5 tests' "$work/all.md"
grep -q '^| 26 | MPPI-PBVS, eq. 17 | 4 |' "$work/all.md"
sed '/^## Timing/,$d' "$work/all.md" > "$work/all.outcomes.md"
sed '/^## Timing/,$d' "$work/merged.md" > "$work/merged.outcomes.md"
diff "$work/all.outcomes.md" "$work/merged.outcomes.md"
# A second run of the same plan resumes: nothing left to do, nothing appended.
"$campaign" "$@" --jobs 2 --out "$work/all.jsonl" --quiet
test "$(wc -l < "$work/all.jsonl")" -eq 20
# The flags travel with the episodes: every line names them, the report too,
# and resuming the same file with other flags is refused, appending nothing.
test "$(grep -c '"extra":"--samples 32 --horizon 20 --duration 3"' "$work/all.jsonl")" -eq 20
grep -q '^- Test 26: `--samples 32 --horizon 20 --duration 3`' "$work/all.md"
if "$campaign" --tests 6 --poses 1 --extra "--samples 32 --horizon 20 --duration 2" --out "$work/all.jsonl" --quiet \
  2>"$work/mixed.err"; then exit 1; fi
grep -q 'holds episodes run with --extra' "$work/mixed.err"
test "$(wc -l < "$work/all.jsonl")" -eq 20
# Blanks around the flags do not make another variant (a script's "$a $b"
# with an empty $b); a backtick is refused (it would break the report).
"$campaign" --tests 1,6,19,24,26 --poses 1-3,113 --extra " --samples 32 --horizon 20 --duration 3 " --hold 1 \
  --out "$work/all.jsonl" --quiet
test "$(wc -l < "$work/all.jsonl")" -eq 20
if "$campaign" --tests 6 --extra '--duration `3`' --out "$work/tick.jsonl" 2>/dev/null; then exit 1; fi
echo "smoke campaign: merged report equals the single run"
