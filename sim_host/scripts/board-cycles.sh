#!/usr/bin/env bash
# The board's compute time per period on the Cortex-M7 timing model
# (toolchain/README.md: one cycle per instruction plus the full latency of
# every divide and square root), over one whole board-in-the-loop episode.
# The board's own clock gives each period's instructions (the summary's and
# the trajectory's compute times); QEMU's exec log of the same run, split at
# the image's mppi_vs_period_end() (mppi_vs_m7_cycles --segments-at), gives
# each period's divides and square roots, whose stalls are added to it. The
# wait between periods is polling only, with no divide, so it adds nothing.
# Slow: QEMU logs every block it runs (about 0.5 s of host time a period).
#   bash sim_host/scripts/board-cycles.sh IMAGE OUT_PREFIX MPPI_VS_SIM_FLAGS...
# Writes OUT_PREFIX-periods.csv (period, compute_ms, stall_ms, model_ms) and
# prints the distribution. Needs the m7 and host-release builds.
set -euo pipefail
image=$1 out=$2
shift 2
bin=${MPPI_VS_BIN:-build/host-release/sim_host}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
mkfifo "$dir/log"
"$bin/mppi_vs_m7_cycles" --segments-at mppi_vs_period_end <"$dir/log" >"$dir/segments" &
tool=$!
MPPI_VS_BOARD_QEMU_ARGS="-d in_asm,exec,nochain -D $dir/log" \
  "$bin/mppi_vs_sim" "$@" --board "$image" --trajectory "$dir/trajectory.csv" >"$dir/summary.json"
wait "$tool"
python3 - "$dir/trajectory.csv" "$dir/segments" "$out-periods.csv" <<'PY'
import csv, sys
traj = list(csv.DictReader(open(sys.argv[1])))
# An interrupt inside mppi_vs_period_end() makes a second entry into it: a
# segment of the handler alone. A period is millions of instructions, so a
# segment under 1 M belongs to the one before it.
seg = []
for line in open(sys.argv[2]).read().splitlines()[1:]:
    f = [float(x) for x in line.split()]
    if seg and f[1] < 1e6:
        seg[-1] = [a + b for a, b in zip(seg[-1], f)]
    else:
        seg.append(f)
# Segment k is period k (segment 0 also holds the start-up); after them the
# wait the run was stopped in (merged into the last period if short: no divides).
if len(seg) not in (len(traj), len(traj) + 1):
    sys.exit(f"{len(seg)} segments in the exec log for {len(traj)} periods (and the wait after them)")
rows = []
for k, t in enumerate(traj):
    instr, cycles = seg[k][1], seg[k][5]
    stall_ms = (cycles - instr) / 600e3
    compute_ms = float(t["compute_ms"])
    rows.append((k, compute_ms, stall_ms, compute_ms + stall_ms))
with open(sys.argv[3], "w") as f:
    f.write("period,compute_ms,stall_ms,model_ms\n")
    for r in rows:
        f.write("%d,%.6f,%.6f,%.6f\n" % r)
model = sorted(r[3] for r in rows)
stall = sorted(r[2] for r in rows)
p99 = model[(99 * len(model) + 99) // 100 - 1]
print(f"{len(rows)} periods; stalls per period {stall[0]:.3f} to {stall[-1]:.3f} ms (mean {sum(stall)/len(stall):.3f});")
print(f"model time per period: mean {sum(model)/len(model):.3f} ms, p99 {p99:.3f} ms, max {model[-1]:.3f} ms "
      f"(period {max(rows, key=lambda r: r[3])[0]})")
PY
