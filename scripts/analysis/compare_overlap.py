#!/usr/bin/env python3
"""Issue 10's measurement: OR blocking (the study, docs/results/results.csv)
against OR overlapped (docs/results/overlap/*.csv) on the same scenes, as a
markdown table.

    scripts/analysis/compare_overlap.py BLOCKING.csv NAME=OVERLAPPED.csv [NAME=...] [--levels medium,high]

Only the OR runs of each level that every file has are compared. Success is
the paper's; held is of the successes; re-plans per run are means; elapsed
is over successes (robot time plus the planning the robot waited for), the
mean with its 95% half-width and the median.
"""
import argparse
import csv
import math
import statistics


def rows(path):
    with open(path) as f:
        return {(r["scene_seed"], r["level"]): r for r in csv.DictReader(f) if r["planner"] == "OR"}


def cell(rs):
    ok = [r for r in rs if r["success"] == "1"]
    elapsed = [float(r["elapsed_s"]) for r in ok]
    half = 1.96 * statistics.stdev(elapsed) / math.sqrt(len(elapsed)) if len(elapsed) > 1 else 0.0
    def count(key):  # "–": the file predates the column
        return str(sum(int(r[key]) for r in rs)) if key in rs[0] else "–"
    return [str(len(rs)), str(len(ok)), str(sum(r["grasped"] == "1" for r in ok)),
            "%.1f" % (sum(int(r["replans"]) for r in rs) / len(rs)), count("late_replans"),
            count("fallback_replans"),
            "%.2f ± %.2f" % (statistics.mean(elapsed), half) if elapsed else "–",
            "%.2f" % statistics.median(elapsed) if elapsed else "–",
            "%.1f" % statistics.mean(int(r["executed_actions"]) for r in ok) if ok else "–"]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("blocking")
    p.add_argument("overlapped", nargs="+", help="NAME=FILE")
    p.add_argument("--levels", default="medium,high")
    a = p.parse_args()
    variants = [("blocking (Alg. 2)", rows(a.blocking))]
    for spec in a.overlapped:
        name, path = spec.split("=", 1)
        variants.append((name, rows(path)))
    print("| level | OR | runs | success | held | re-plans per run | late re-plans | fallbacks | "
          "elapsed s, mean (successes) | elapsed s, median | actions, mean (successes) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for level in a.levels.split(","):
        keys = set.intersection(*[{k for k in v if k[1] == level} for _, v in variants])
        if not keys:
            continue
        for name, v in variants:
            print("| %s | %s | %s |" % (level, name, " | ".join(cell([v[k] for k in sorted(keys)]))))


if __name__ == "__main__":
    main()
