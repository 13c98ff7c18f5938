#!/usr/bin/env python3
"""Fault report: reads FAULT-CONTROLLER-VARIANT.jsonl files made by
run-fault-report.sh and prints Markdown: per controller, each fault with the
prediction on (the default), off (--no-prediction) and with the robot's lag
in the model (--model-lag); the outcome classes, the convergence time beside
the fault-free run's, the periods by cause, the prediction's counts, the
largest command change between periods and the command-safety check.
Exit status 1 if any command was non-finite or beyond its bound.
Usage: fault_report.py FOLDER [POSES_DESCRIPTION]"""
import json
import statistics
import struct
import sys
from pathlib import Path

FAULTS = [
    ("none", "no fault"),
    ("latency3", "`--latency 3`: frames 60 ms late"),
    ("latency7", "`--latency 7`: frames 140 ms late"),
    ("drop10", "`--drop-rate 0.1`: 10 % of the frames lost"),
    ("drop30", "`--drop-rate 0.3`: 30 % of the frames lost"),
    ("hide1s", "`--occlude 1 5 1`: point 1 hidden for 1 s from t = 5 s"),
    ("hide3s", "`--occlude 1 5 3`: point 1 hidden for 3 s"),
    ("hide3s-early", "`--occlude 1 1 3`: point 1 hidden for 3 s from t = 1 s, during the approach "
     "(MPPI-PBVS converges before 5 s)"),
    ("hide2pts1s", "`--occlude 12 5 1`: points 1 and 2 hidden for 1 s"),
    ("burst5px", "`--noise-burst 5 2 5`: +-5 px on every pixel for 2 s from t = 5 s"),
    ("lag50", "`--actuator-lag 0.05`: the robot follows the command with a 50 ms lag"),
    ("lag100", "`--actuator-lag 0.1`: a 100 ms lag"),
    ("combined", "`--latency 3 --drop-rate 0.1 --noise --actuator-lag 0.1`: all at once, with Test 14's noise"),
]
# name, description, command bounds [m/s, rad/s]: C-IBVS scales its twist into
# 0.2 / 0.7 (ClassicalParams); the default profile's MPPI has no g(v) bound
# (the robot saturates), so its check is that every command is finite.
CONTROLLERS = [
    ("mppi-board", "MPPI-IBVS, default profile, the board's size K = 64, T = 56 (row 29)", None),
    ("mppi", "MPPI-IBVS, default profile, K = 2000, T = 175 (row 1)", None),
    ("mppi-pbvs", "MPPI-PBVS eq. 18, default profile (row 28)", None),
    ("c-ibvs", "C-IBVS, lambda 0.5 (row 6): the stop policy", (0.2, 0.7)),
]
VARIANTS = [("on", "prediction"), ("off", "no prediction"), ("model", "lag in the model")]


def as_float32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def load(path):
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]


def median_time(recs):
    t = [r["convergence_time_s"] for r in recs if r["success"] and r["convergence_time_s"] is not None]
    return statistics.median(t) if t else float("nan")


def counts(recs):
    fp = [r.get("feature_path", {}) for r in recs]
    by = {}
    for x in fp:
        for k, v in x.get("faulted_by_status", {}).items():
            by[k] = by.get(k, 0) + v
    total = lambda key: sum(x.get(key, 0) for x in fp)
    return {"by": by, "bridged": total("bridged_periods"), "late": total("late_frames"),
            "predicted": total("predicted_points"), "gated": total("gated_points"),
            "zero_bridged": total("zero_commands_bridged"),
            "dv": max((x.get("max_dv", 0.0) for x in fp), default=0.0),
            "dw": max((x.get("max_dw", 0.0) for x in fp), default=0.0)}


def pose_ids(folder, ctrl):
    ids = set()
    for path in folder.glob(f"*-{ctrl}-*.jsonl"):
        ids.update(r["pose"] for r in load(path))
    return ids


def describe(ids):
    # "1-40" for a contiguous range, else the count.
    lo, hi = min(ids), max(ids)
    return f"{lo}-{hi}" if len(ids) == hi - lo + 1 else f"{len(ids)} of them"


def main(folder, poses):
    folder = Path(folder)
    out, violations, checks = [], [], []
    ids = {ctrl: pose_ids(folder, ctrl) for ctrl, _, _ in CONTROLLERS}
    every = set().union(*ids.values())
    for ctrl, name, bounds in CONTROLLERS:
        base_path = folder / f"none-{ctrl}-on.jsonl"
        if not base_path.exists():
            continue
        base = load(base_path)
        base_t, base_c = median_time(base), counts(base)
        subset = f", poses {describe(ids[ctrl])} only" if ids[ctrl] != every else ""
        out.append(f"## {name}{subset}\n")
        out.append("| fault | variant | n | N_success | R_LM / P_out / R_JL | median conv. [s] (none: "
                   f"{base_t:.2f}) | faulted periods by cause | late / bridged / hidden-point periods | gated points "
                   "| zero commands bridged | max change dv / dw [m/s, rad/s] | all finite, in bounds |")
        out.append("|---|---|---|---|---|---|---|---|---|---|---|---|")
        for fault, _ in FAULTS:
            for var, var_name in VARIANTS:
                path = folder / f"{fault}-{ctrl}-{var}.jsonl"
                if not path.exists():
                    continue
                recs = load(path)
                n = len(recs)
                succ = sum(r["success"] for r in recs)
                lm, po, jl = (sum(r[k] for r in recs) for k in ("r_lm", "p_out", "r_jl"))
                c = counts(recs)
                finite = all(r["commands_finite"] for r in recs)
                mv = max(r["max_abs_v"] for r in recs)
                mw = max(r["max_abs_w"] for r in recs)
                ok = finite and (bounds is None or (as_float32(mv) <= as_float32(bounds[0]) and
                                                    as_float32(mw) <= as_float32(bounds[1])))
                if not ok:
                    violations.append(f"{fault} {ctrl} {var}")
                by = ", ".join(f"{k} {v}" for k, v in sorted(c["by"].items())) or "-"
                if not ctrl.startswith("mppi"):
                    var_name = "stop policy"
                t = median_time(recs)
                out.append(f"| {fault} | {var_name} | {n} | {succ} ({100.0 * succ / n:.1f} %) | {lm} / {po} / {jl} | "
                           f"{t:.2f} ({100.0 * (t / base_t - 1.0):+.0f} %) | {by} | {c['late']} / {c['bridged']} / "
                           f"{c['predicted']} | {c['gated']} | {c['zero_bridged']} | {c['dv']:.3f} / {c['dw']:.3f} | "
                           f"{'yes' if ok else '**NO**'} |")
                if ctrl.startswith("mppi") and var == "on" and fault != "none":
                    need = 114 if fault == "combined" else 118
                    need_n = round(need * n / 120)
                    checks.append(f"- {ctrl}, {fault}: {succ}/{n} succeed (need {need_n}): "
                                  f"{'pass' if succ >= need_n else '**FAIL**'}")
                    if fault == "drop30":
                        dv_ok = c["dv"] <= 2 * base_c["dv"] and c["dw"] <= 2 * base_c["dw"]
                        t_ok = t <= 1.15 * base_t
                        checks.append(f"- {ctrl}, drop30: {c['zero_bridged']} zero commands inside a bridge; largest "
                                      f"change {c['dv']:.3f} / {c['dw']:.3f} against {base_c['dv']:.3f} / "
                                      f"{base_c['dw']:.3f} without faults ({'pass' if dv_ok else '**FAIL**'}: at most "
                                      f"twice); median convergence {t:.2f} s against {base_t:.2f} s "
                                      f"({'pass' if t_ok else '**FAIL**'}: within 15 %)")
        out.append("")
    print("# Fault report: the product under a real camera's and a real robot's faults\n")
    print(f"Made by `sim_host/scripts/run-fault-report.sh` on {poses}; one JSON line per episode in")
    print(f"`{folder}/`, one file per fault, controller and variant. Faults:\n")
    for fault, what in FAULTS:
        print(f"- **{fault}**: {what}")
    print("\nVariants: **prediction**, the default (MPPI servos on its frame predictor, "
          "firmware/frame_predictor.hpp:")
    print("a late frame moved to now, lost frames bridged for up to 0.2 s, one or two hidden points predicted for")
    print("up to 4 s, a point beyond the gate untracked); **no prediction** (`--no-prediction`, the policy before:")
    print("any imperfect frame commands zero, a late one is servoed as it is); **lag in the model**")
    print("(`--model-lag TAU`: the rollouts model the robot's lag). C-IBVS keeps the stop policy. 'faulted periods'")
    print("are the periods whose status was not ok, by status; the periods with no frame before the first one")
    print("arrives (latency) are among them. The largest command change is over every pair of consecutive")
    print("periods of every episode.\n")
    missing = [name for ctrl, name, _ in CONTROLLERS if not (folder / f"none-{ctrl}-on.jsonl").exists()]
    if missing:
        print("Not run yet in this folder (run-fault-report.sh takes them): " + "; ".join(missing) + ".\n")
    for line in out:
        print(line)
    if checks:
        print("## Acceptance checks of issue 37 (single faults at least 118 of 120, combined 114)\n")
        for line in checks:
            print(line)
        print()
    print("Command safety over every period of every episode: " +
          ("no command was non-finite or beyond its bound." if not violations else
           "VIOLATIONS: " + ", ".join(violations)))
    return 1 if violations else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "results/faults",
                  sys.argv[2] if len(sys.argv) > 2 else "the campaign's 120 poses"))
