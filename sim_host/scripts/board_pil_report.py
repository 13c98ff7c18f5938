#!/usr/bin/env python3
"""The board row from the board (results/board-pil.md): checks that the episodes
run with mppi_vs_campaign --board (BOARD_PIL, JSON lines) are, outcome for
outcome and field for field, the host's of the same test and poses (HOST), all
but the wall time and the board's compute times; then writes the distribution
of the board's compute time per period over the episodes (Markdown, stdout).
Exits with 1, naming the first difference, if they are not identical.

    board_pil_report.py HOST BOARD_PIL [BUDGET_MS]   (budget: 16 ms, 80 % of the 20 ms period)
"""
import json
import sys

UNCOMPARED = {"wall_s", "board"}  # host time, and the board's own compute times


def records(path):
    out = {}
    with open(path) as f:
        for n, line in enumerate(f, 1):
            if line.strip():
                r = json.loads(line)
                key = (r["test"], r["pose"])
                if key in out:
                    sys.exit(f"{path}:{n}: test {key[0]} pose {key[1]} twice")
                out[key] = r
    return out


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    host, board = records(sys.argv[1]), records(sys.argv[2])
    budget = float(sys.argv[3]) if len(sys.argv) == 4 else 16.0
    if set(host) != set(board):
        missing = sorted(set(host) ^ set(board))
        sys.exit(f"MISMATCH: episodes in one file only (test, pose): {missing[:10]}")
    for key in sorted(host):
        h = {k: v for k, v in host[key].items() if k not in UNCOMPARED}
        b = {k: v for k, v in board[key].items() if k not in UNCOMPARED}
        if h != b:
            diff = sorted(k for k in set(h) | set(b) if h.get(k) != b.get(k))
            sys.exit(f"MISMATCH at test {key[0]} pose {key[1]}: " +
                     ", ".join(f"{k}: host {h.get(k)} board {b.get(k)}" for k in diff))
        if "board" not in board[key]:
            sys.exit(f"test {key[0]} pose {key[1]}: no board timing in {sys.argv[2]}")
    eps = [board[k] for k in sorted(board)]
    worst = [r["board"]["compute_max_ms"] for r in eps]
    p99 = [r["board"]["compute_p99_ms"] for r in eps]
    periods = sum(r["board"]["steps"] for r in eps)
    mean = sum(r["board"]["compute_mean_ms"] * r["board"]["steps"] for r in eps) / periods
    over = [r["pose"] for r in eps if r["board"]["compute_max_ms"] > budget]
    successes = sum(r["success"] for r in eps)
    print(f"{len(eps)} episodes ({periods} periods with a step), outcome for outcome and field for field "
          f"identical to the host's (all but {', '.join(sorted(UNCOMPARED))}); {successes} successes.\n")
    print("| board compute time per period [ms at 600 MHz, timing model without the divide stalls] | value |")
    print("|---|---|")
    print(f"| mean over all periods | {mean:.3f} |")
    print(f"| p99 of an episode: lowest / highest | {min(p99):.3f} / {max(p99):.3f} |")
    print(f"| worst period of an episode: lowest / highest | {min(worst):.3f} / {max(worst):.3f} |")
    print(f"| episodes whose worst period exceeds {budget:g} ms | {len(over)} {over if over else ''} |")
    print(f"| overruns (periods past the budget) | {sum(r['board']['overruns'] for r in eps)} |")
    lo, hi = min(worst), max(worst)
    bins = 8
    width = (hi - lo) / bins or 1e-3
    counts = [0] * bins
    for w in worst:
        counts[min(bins - 1, int((w - lo) / width))] += 1
    print("\nWorst period per episode (histogram):\n")
    print("| worst period [ms] | episodes | |")
    print("|---|---|---|")
    scale = max(counts) / 40 if max(counts) > 40 else 1  # bars of at most 40 characters
    for i, c in enumerate(counts):
        print(f"| {lo + i * width:.3f} - {lo + (i + 1) * width:.3f} | {c} | {'#' * round(c / scale)} |")
    slowest = max(eps, key=lambda r: r["board"]["compute_max_ms"])
    print(f"\nThe slowest period: pose {slowest['pose']}, {slowest['board']['compute_max_ms']:.3f} ms.")


if __name__ == "__main__":
    main()
