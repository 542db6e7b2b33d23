#!/usr/bin/env python3
"""Why a study's runs backed off, from their traces (experiment --trace DIR).

    scripts/back_off_reasons.py TRACE_DIR [--planner OR] [--levels medium,high] [--window 20]

Per level and outcome: the runs, their back-offs by the rule that made
them (the trace's "back_offs": clutter, stuck, unsafe, not_held), and of
the clutter back-offs after a run's first, how many met the clutter
within --window degrees of a heading at which the same run had already
met it (the failed-side memory, approach.avoid_failed_deg, is 20).
"""
import argparse
import collections
import glob
import json
import math
import os


def clutter_repeats(trace, window):
    """(clutter back-offs after the first, of them within `window` of an earlier one)."""
    states = [trace["initial_state"]] + [s["observed"] for s in trace["steps"]]
    headings, later, repeats = [], 0, 0
    for b in trace["back_offs"]:
        if b["reason"] != "clutter":
            continue
        heading = states[b["at_action"]]["robot"][2]
        if headings:
            later += 1
            repeats += min(abs(math.remainder(heading - h, 2 * math.pi)) for h in headings) < window
        headings.append(heading)
    return later, repeats


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trace_dir")
    parser.add_argument("--planner", default="OR")
    parser.add_argument("--levels", default="none,low,medium,high")
    parser.add_argument("--window", type=float, default=20.0, help="degrees")
    args = parser.parse_args()
    window = math.radians(args.window)
    rows = collections.defaultdict(lambda: {"runs": 0, "reasons": collections.Counter(), "later": 0, "repeats": 0})
    for path in sorted(glob.glob(os.path.join(args.trace_dir, "*_%s.json" % args.planner))):
        with open(path) as f:
            trace = json.load(f)
        if trace["level"] not in args.levels.split(","):
            continue
        if "back_offs" not in trace:
            raise SystemExit("%s has no back_offs: traced by a build before they were recorded" % path)
        row = rows[(trace["level"], trace["outcome"])]
        row["runs"] += 1
        row["reasons"].update(b["reason"] for b in trace["back_offs"])
        later, repeats = clutter_repeats(trace, window)
        row["later"] += later
        row["repeats"] += repeats
    print("| level | outcome | runs | clutter | stuck | unsafe | not held | clutter again within %g° |" % args.window)
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for (level, outcome), row in sorted(rows.items()):
        r = row["reasons"]
        print("| %s | %s | %d | %d | %d | %d | %d | %d of %d |" % (
            level, outcome, row["runs"], r["clutter"], r["stuck"], r["unsafe"], r["not_held"], row["repeats"],
            row["later"]))


if __name__ == "__main__":
    main()
