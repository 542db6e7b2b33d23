#!/usr/bin/env python3
"""The lever ablation of issue 9: OR on scenes 0-39 at medium and high
uncertainty with the paper's PBSTO (config/planner_paper.yaml), each lever
switched on alone, and all on (config/planner.yaml).

  scripts/run_ablation.py OUT_DIR [--threads T] [--variants a,b]   # run (resumes)
  scripts/run_ablation.py OUT_DIR --table                           # markdown table

Each variant writes OUT_DIR/<variant>.yaml (the paper config with the lever's
keys set) and OUT_DIR/<variant>.csv; `experiment` skips rows already in a CSV,
so a stopped ablation resumes. Outcomes do not depend on wall time (planning is
charged per rollout action), so it may run on a busy machine.
"""
import argparse
import csv
import os
import statistics
import subprocess
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXPERIMENT = os.path.join(ROOT, "build/devel/lib/grasp_in_clutter/experiment")

# variant -> (what it is, the keys it sets over the paper's config). The
# levers that were off and measured no better have left the code; their
# variants' CSVs stay in docs/results/ablation/ (docs/notebook/levers.md).
VARIANTS = [
    ("paper", "the paper's PBSTO, every lever off", {}),
    # the levers that are on by default, each alone
    ("feasibility", "unsafe rollouts never chosen; back off when none is safe",
     {"feasibility.reject_unsafe": True}),
    ("weighted", "cost-weighted mean update", {"pbsto.update": "weighted"}),
    ("w_clear", "planning term: clutter between the fingers", {"cost.w_clear": 1.0e5}),
    ("sizes", "planning sizes grown from the actions", {"replan.size_growth": 0.02}),
    ("attempts", "2 grasp attempts", {"replan.grasp_attempts": 2}),
    ("approach", "approach paths from 4 other sides beside the straight line",
     {"approach.angles_deg": [-30, 30, -60, 60]}),
    ("stuck", "back off after 10 re-plans short of the goal", {"feasibility.stuck_replans": 10}),
    ("fresh_line", "re-plans also roll out a fresh straight line", {"replan.fresh_line": True}),
    ("backoff_clear", "back-offs go on past the objects between the fingers (15 cm at most)",
     {"feasibility.backoff_clear_distance": 0.15}),
    ("clear_before", "back off from clutter before the target", {"feasibility.clear_before_target": True}),
    ("all_on", "the defaults (config/planner.yaml)", None),
]


def variant_config(out_dir, name, keys, paper_config):
    if keys is None:
        return os.path.join(ROOT, "config/planner.yaml")
    with open(paper_config) as f:
        config = yaml.safe_load(f)
    for dotted, value in keys.items():
        section, key = dotted.split(".")
        if section not in config or key not in config[section]:
            sys.exit(f"run_ablation: {dotted} is not a lever that {paper_config} switches off")
        config[section][key] = value
    path = os.path.join(out_dir, name + ".yaml")
    with open(path, "w") as f:
        yaml.safe_dump(config, f, sort_keys=False)
    return path


def run(out_dir, threads, chosen, experiment, paper_config):
    for name, _, keys in VARIANTS:
        if chosen and name not in chosen:
            continue
        config = variant_config(out_dir, name, keys, paper_config)
        cmd = [experiment, "--scenes", "40", "--seed", "0", "--levels", "medium,high",
               "--planners", "OR", "--time-limit", "120", "--planner-config", config,
               "--out", os.path.join(out_dir, name + ".csv"), "--threads", str(threads)]
        print("run_ablation:", name, flush=True)
        with open(os.path.join(out_dir, name + ".log"), "a") as log:
            subprocess.run(cmd, check=True, stdout=log, stderr=subprocess.STDOUT)


def table(out_dir):
    print("| variant | level | runs | success | held (of successes) | drops | timeouts | errors |"
          " re-plans per run p50 | re-plan s p50 (wall) | rollout actions per run p50 |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for name, what, _ in VARIANTS:
        path = os.path.join(out_dir, name + ".csv")
        if not os.path.exists(path):
            continue
        rows = list(csv.DictReader(open(path)))
        for level in ("medium", "high"):
            r = [x for x in rows if x["level"] == level]
            if not r:
                continue
            ok = [x for x in r if x["success"] == "1"]
            held = sum(x["grasped"] == "1" for x in ok)
            count = lambda outcome: sum(x["outcome"] == outcome for x in r)
            replans = statistics.median(int(x["replans"]) for x in r)
            actions = statistics.median(int(x["rollout_actions"]) for x in r)
            # the runs' mean re-plan wall times, of the runs that re-planned
            walls = [float(x["mean_replan_s"]) for x in r if int(x["replans"]) > 0]
            wall = "%.3f" % statistics.median(walls) if walls else "–"
            print(f"| {name}: {what} | {level} | {len(r)} | {len(ok)} | {held} | "
                  f"{count('object_dropped')} | {count('timed_out')} | {count('error')} | "
                  f"{replans:g} | {wall} | {actions:g} |")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("out_dir")
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--variants", default="")
    p.add_argument("--table", action="store_true")
    p.add_argument("--experiment", default=EXPERIMENT,
                   help="the binary (a copy keeps a long ablation on one build)")
    p.add_argument("--paper-config", default=os.path.join(ROOT, "config/planner_paper.yaml"),
                   help="the config the levers are switched on in (one the binary reads)")
    a = p.parse_args()
    os.makedirs(a.out_dir, exist_ok=True)
    if a.table:
        table(a.out_dir)
    else:
        run(a.out_dir, a.threads, set(v for v in a.variants.split(",") if v), a.experiment, a.paper_config)


if __name__ == "__main__":
    main()
