#!/usr/bin/env python3
"""A lever measured on whole study levels: a study's runs (BASE.csv, e.g.
docs/results/results.csv) beside runs of the same scenes with one
lever changed (docs/results/levers/*.csv), as a markdown table.

    scripts/analysis/compare_levers.py BASE.csv NAME=RUNS.csv [NAME=...] [--planner OR] [--levels none,low,medium,high]

Only the runs of the planner that every file has are compared, level by
level; every column counts runs. Success is the paper's; held: the closed
gripper holds the target; "changed": the outcome or held differs from the
first file's; "turned": the run turned before a closing
(a lever removed after 9d9770b; "–" when a file has no such column).
"""
import argparse
import csv
import statistics


def rows(path, planner):
    with open(path) as f:
        return {(r["scene_seed"], r["level"]): r for r in csv.DictReader(f) if r["planner"] == planner}


def cell(rs, base):
    ok = [r for r in rs if r["success"] == "1"]
    def outcome(name):
        return str(sum(r["outcome"] == name for r in rs))
    turned = str(sum(int(r["closing_turns"]) > 0 for r in rs)) if "closing_turns" in rs[0] else "–"
    changed = sum((r["outcome"], r["grasped"]) != (b["outcome"], b["grasped"]) for r, b in zip(rs, base))
    return [str(len(rs)), str(len(ok)), str(sum(r["grasped"] == "1" for r in ok)), outcome("object_dropped"),
            outcome("timed_out"), outcome("error"), outcome("not_held"),
            "%g" % statistics.median(int(r["rollout_actions"]) for r in rs), turned, str(changed)]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("base")
    p.add_argument("variants", nargs="+", help="NAME=FILE")
    p.add_argument("--planner", default="OR")
    p.add_argument("--levels", default="none,low,medium,high")
    a = p.parse_args()
    variants = [("the study", rows(a.base, a.planner))]  # BASE
    for spec in a.variants:
        name, path = spec.split("=", 1)
        variants.append((name, rows(path, a.planner)))
    print("| level | %s | runs | success | held | drops | timeouts | errors | not held | "
          "rollout actions per run p50 | turned | changed |" % a.planner)
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for level in a.levels.split(","):
        keys = sorted(set.intersection(*[{k for k in v if k[1] == level} for _, v in variants]))
        if not keys:
            continue
        base = [variants[0][1][k] for k in keys]
        for name, v in variants:
            print("| %s | %s | %s |" % (level, name, " | ".join(cell([v[k] for k in keys], base))))


if __name__ == "__main__":
    main()
