#!/usr/bin/env bash
# A speed-up as a ratio measured in one run: the bench_mppi binaries given
# (say a build of the previous main and this one) take turns, ROUNDS times,
# each running the benchmarks FILTER matches with 5 repetitions; prints the
# minimum real time [ms] of each benchmark per round and binary. The VM
# drifts by about 20 %, so compare binaries within a round, never across.
#   bash bench/ab-interleaved.sh 'BM_MppiStep<mppi::IbvsModel, 2000, 175>/threads:[12]/' 3 \
#     /path/to/old/bench_mppi build/host-release/bench/bench_mppi
set -euo pipefail
filter=$1
rounds=$2
shift 2
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for r in $(seq 1 "$rounds"); do
  for bin in "$@"; do
    "$bin" --benchmark_filter="$filter" --benchmark_repetitions=5 --benchmark_format=json 2>/dev/null >"$out"
    python3 - "$out" "$r" "$bin" <<'PY'
import collections, json, sys
runs = collections.defaultdict(list)
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("run_type") == "iteration":
        runs[b["run_name"]].append(b["real_time"])
for name, times in runs.items():
    print(f"round {sys.argv[2]}  {sys.argv[3]}  {name}  min {min(times):.2f}")
PY
  done
done
