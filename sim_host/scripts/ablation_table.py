#!/usr/bin/env python3
"""The ablation table (results/ablation.md) from results/ablation/SIZE-VARIANT.jsonl
and TTEST-K100-VARIANT.jsonl, followed by the hand-written results/ablation/reading.md."""
import json
import statistics
import sys
from pathlib import Path

ORDER = ["default", "no-ancillary", "no-ess", "no-antithetic", "no-nominal", "no-joint-term", "plus-brake", "paper"]
WHAT = {
    "default": "the default profile (all of the below)",
    "no-ancillary": "without the C-IBVS ancillary proposal (`--ancillary 0`)",
    "no-ess": "without the adaptive temperature (`--ess-target 0`: lambda = 100)",
    "no-antithetic": "without antithetic pairs (`--no-antithetic`)",
    "no-nominal": "without the noise-free samples (`--no-keep-nominal`)",
    "no-joint-term": "without the joint-limit term (`--no-joint-limit-term`)",
    "plus-brake": "with a brake group as well (`--brake 0.05`)",
    "paper": "the paper profile (`--profile paper`: none of them)",
}
SCHEME_ORDER = ["default", "no-image-term", "no-joint-term", "no-ancillary", "paper"]
SCHEME_WHAT = {
    "default": "the default profile",
    "no-image-term": "without the image term (`--no-image-term`)",
    "no-joint-term": "without the joint-limit term (`--no-joint-limit-term`)",
    "no-ancillary": "without the classical ancillary proposal (`--ancillary 0`)",
    "paper": "the paper profile (`--profile paper`)",
}
SCHEMES = {19: "MPPI-3DVS, Pc1* (Test 19)", 21: "MPPI-3DVS, Pc2* (Test 21)", 28: "MPPI-PBVS eq. 18 (Test 28)"}


def row(path):
    lines = [json.loads(l) for l in path.read_text().splitlines() if l.strip()]
    if len(lines) < 40:
        return f"{len(lines)} (incomplete: rerun run-ablation.sh, it resumes) | - | - | - | - | -"
    ok = [l for l in lines if l["success"]]
    times = [l["convergence_time_s"] for l in ok if l["convergence_time_s"] is not None]
    count = {k: sum(1 for l in lines if l["failure"] == k) for k in ("r_lm", "p_out", "r_jl")}
    med = f"{statistics.median(times):.2f}" if times else "-"
    return f"{len(lines)} | {len(ok)} | {count['r_lm']} | {count['p_out']} | {count['r_jl']} | {med}"


def main():
    d = Path(sys.argv[1])
    print("# Ablation of the default profile\n")
    print("MPPI-IBVS CASE #0, campaign poses 1-40, 90 s episodes, each pose its campaign seed;")
    print("K = 2000 is Test 1's row, K = 100 Test 10's (T = 175 for both). Each row turns one")
    print("mechanism of the default profile off (or one on). Made by")
    print("`sim_host/scripts/run-ablation.sh`; the JSON lines are in `results/ablation/`.\n")
    for size in ("K2000", "K100"):
        print(f"## {size[0]} = {size[1:]}\n")
        print("| variant | n | successes | R_LM | P_out | R_JL | median conv. time [s] |")
        print("|---|---|---|---|---|---|---|")
        for v in ORDER:
            p = d / f"{size}-{v}.jsonl"
            print(f"| {WHAT[v]} | {row(p) if p.exists() else 'not run | - | - | - | - | -'} |")
        print()
    print("## MPPI-3DVS and MPPI-PBVS at K = 100\n")
    print("The same poses, K = 100, T = 175 (`--samples 100`), with the mechanisms these schemes")
    print("use off in turn.\n")
    print("| scheme | variant | n | successes | R_LM | P_out | R_JL | median conv. time [s] |")
    print("|---|---|---|---|---|---|---|---|")
    for test, scheme in SCHEMES.items():
        for v in SCHEME_ORDER:
            p = d / f"T{test}-K100-{v}.jsonl"
            print(f"| {scheme} | {SCHEME_WHAT[v]} | {row(p) if p.exists() else 'not run | - | - | - | - | -'} |")
    print()
    reading = d / "reading.md"
    if reading.exists():
        print(reading.read_text().rstrip())


if __name__ == "__main__":
    main()
