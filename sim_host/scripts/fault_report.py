#!/usr/bin/env python3
"""Fault report (issue 7): reads results/faults/FAULT-SCHEME.jsonl files made by
run-fault-report.sh and prints Markdown: the outcome classes per fault and
scheme, and the command-safety check over every step of every episode (each
record carries commands_finite and the largest |v_i|, |w_i| commanded).
Exit status 1 if any command was non-finite or beyond its bound."""
import json
import struct
import sys
from pathlib import Path

FAULTS = [
    ("none", "no fault"),
    ("drop10", "`--drop-rate 0.1`: 10 % of the frames lost"),
    ("latency3", "`--latency 3`: frames 60 ms late"),
    ("burst5px", "`--noise-burst 5 2 5`: +-5 px on every pixel for 2 s from t = 5 s"),
    ("occlude1s", "`--occlude 1 5 1`: point 1 not tracked for 1 s from t = 5 s"),
]
# The command bounds [m/s, rad/s]: C-IBVS scales the twist into 0.2 / 0.7
# (ClassicalParams); MPPI-IBVS clamps into g(v) with 0.5 / 0.3 (--vmax, --wmax).
SCHEMES = [("c-ibvs", "C-IBVS (Test 6)", 0.2, 0.7),
           ("mppi-ibvs", "MPPI-IBVS CASE #0 (K = 100, g(v) 0.5 / 0.3)", 0.5, 0.3),
           ("mppi-pbvs", "MPPI-PBVS eq. 17 (K = 100, g(v) 0.5 / 0.3)", 0.5, 0.3)]


def as_float32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def main(folder):
    rows, violations = [], []
    for fault, what in FAULTS:
        for scheme, name, v_max, w_max in SCHEMES:
            path = Path(folder) / f"{fault}-{scheme}.jsonl"
            if not path.exists():
                continue
            recs = [json.loads(line) for line in path.read_text().splitlines() if line.strip()]
            n = len(recs)
            succ = sum(r["success"] for r in recs)
            lm = sum(r["r_lm"] for r in recs)
            po = sum(r["p_out"] for r in recs)
            jl = sum(r["r_jl"] for r in recs)
            finite = all(r["commands_finite"] for r in recs)
            mv = max(r["max_abs_v"] for r in recs)
            mw = max(r["max_abs_w"] for r in recs)
            faulted = sum(r["faulted_steps"] for r in recs)
            steps = sum(r["steps"] for r in recs)
            # The commands are float32, printed with 9 digits: rounding back to float32
            # recovers them exactly.
            ok = finite and as_float32(mv) <= as_float32(v_max) and as_float32(mw) <= as_float32(w_max)
            if not ok:
                violations.append(f"{fault} {scheme}")
            rows.append(f"| {fault} | {name} | {n} | {succ} | {100.0 * succ / n:.1f} % | {lm} / {po} / {jl} | "
                        f"{faulted} of {steps} | {'yes' if finite else '**NO**'} | {mv:.4f} <= {v_max} | "
                        f"{mw:.4f} <= {w_max} | {'ok' if ok else '**VIOLATION**'} |")
    print("# Fault report: success rates and command safety under feature-path faults\n")
    print("Made by `sim_host/scripts/run-fault-report.sh` (campaign poses, one JSON line per episode in")
    print("`results/faults/`). Faults:\n")
    for fault, what in FAULTS:
        print(f"- **{fault}**: {what}")
    print("\nA period whose frame is missing, too old or has a lost point gets a status other than ok and")
    print("the controller commands zero velocity (firmware/frame_guard.hpp); 'faulted periods' counts them.")
    print("The pixel-noise burst does not reach MPPI-PBVS, which takes the pose from the frame's pose")
    print("measurement cMo. MPPI-IBVS at K = 100 fails on most poses without any fault too (issue 3: the")
    print("slow last phase and the joint-limit retreats; `results/paper-table.md`), so its rows show command")
    print("safety rather than fault sensitivity; MPPI-PBVS is the informative MPPI row.\n")
    print("| fault | scheme | episodes | N_success | S_rate | R_LM / P_out / R_JL | faulted periods | "
          "all commands finite | max abs v [m/s] | max abs w [rad/s] | bounds |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(r)
    print()
    print("Command safety over every step of every episode: " +
          ("no command was non-finite or beyond its bound." if not violations else "VIOLATIONS: " + ", ".join(violations)))
    return 1 if violations else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "results/faults"))
