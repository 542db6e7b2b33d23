#!/usr/bin/env python3
"""What the planning world learnt of its objects' sizes in traced runs.

    learnt_sizes.py TRACE.json [TRACE.json ...]

For each trace (experiment --trace DIR), each object whose planning size
changed during the run (replan.size_growth): its size in the truth, in the
planning world at the start and at the end (a box's two sides, a
cylinder's diameter, in cm), and whether it ended nearer the truth. Last,
per trace and over all: how many objects grew, how many of them toward
the truth, and how many ended larger than they are.
"""
import json
import sys


def sides(o):
    if o["shape"] == "cylinder":
        return [2 * o["radius"]]
    return [o["extent_x"], o["extent_y"]]


def error(a, truth):
    return sum(abs(x - y) for x, y in zip(a, truth))


def cm(s):
    return " x ".join("%.1f" % (100 * x) for x in s)


def main(paths):
    total = toward = larger = 0
    for path in sorted(paths):
        with open(path) as f:
            t = json.load(f)
        grew = nearer = over = 0
        for true, first, last in zip(t["objects"], t["planning_objects"], t["planning_objects_learnt"]):
            a, b, truth = sides(first), sides(last), sides(true)
            if a == b:
                continue
            grew += 1
            nearer += error(b, truth) < error(a, truth)
            over += any(x > y for x, y in zip(b, truth))
            print("%s %s: truth %s, planned %s, learnt %s%s" % (
                path.split("/")[-1], true["name"], cm(truth), cm(a), cm(b),
                "" if error(b, truth) < error(a, truth) else "  (further from the truth)"))
        print("%s: %s; %d grew, %d toward the truth, %d larger than it is" % (
            path.split("/")[-1], t["outcome"], grew, nearer, over))
        total, toward, larger = total + grew, toward + nearer, larger + over
    print("all: %d grew, %d toward the truth, %d larger than it is" % (total, toward, larger))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
