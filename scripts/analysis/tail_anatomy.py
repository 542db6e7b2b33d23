#!/usr/bin/env python3
"""Where OR's extra actions go, from a study's traces (experiment --trace DIR).

    scripts/analysis/tail_anatomy.py STUDY.csv TRACE_DIR [--levels medium,high] [--top N]

For every scene and level that both planners succeeded in, each traced
run's executed actions are split into back-offs (straight back along the
gripper's heading, no turn: backAlongHeading in replanning.cpp), the way
back after each run of back-offs (the actions until the palm is again as
near the target as before it) and the rest. Prints, per level, the sums
over the paired scenes for OR and NR, and the N scenes in which OR took
the most actions more than NR.
"""
import argparse
import csv
import json
import math
import os


def is_backoff(u, before):
    speed = math.hypot(u[0], u[1])
    if speed < 1e-9 or abs(u[2]) > 1e-9:
        return False
    heading = before["robot"][2]
    return (u[0] * math.cos(heading) + u[1] * math.sin(heading)) / speed < -0.999


def palm_to_target(state):
    r, t = state["robot"], state["objects"][0]
    return math.hypot(t[0] - r[0], t[1] - r[1])


def anatomy(trace):
    states = [trace["initial_state"]] + [s["observed"] for s in trace["steps"]]
    n = len(trace["steps"])
    backoff = [is_backoff(trace["steps"][i]["control"], states[i]) for i in range(n)]
    way_back = [False] * n
    i = 0
    while i < n:
        if not backoff[i]:
            i += 1
            continue
        start = palm_to_target(states[i])
        while i < n and backoff[i]:
            i += 1
        while i < n and not backoff[i] and palm_to_target(states[i]) > start + 1e-3:
            way_back[i] = True
            i += 1
    b, w = sum(backoff), sum(way_back)
    return {"actions": n, "backoff": b, "way_back": w, "rest": n - b - w, "episodes": sum(
        1 for i in range(n) if backoff[i] and (i == 0 or not backoff[i - 1]))}


def main():
    p = argparse.ArgumentParser()
    p.add_argument("study")
    p.add_argument("traces")
    p.add_argument("--levels", default="medium,high")
    p.add_argument("--top", type=int, default=10)
    a = p.parse_args()
    rows = {}
    with open(a.study) as f:
        for r in csv.DictReader(f):
            rows[(r["scene_seed"], r["level"], r["planner"])] = r
    for level in a.levels.split(","):
        sums = {"OR": {}, "NR": {}}
        paired = []
        for (scene, lvl, planner), r in rows.items():
            if lvl != level or planner != "OR":
                continue
            nr = rows.get((scene, level, "NR"))
            if not nr or r["success"] != "1" or nr["success"] != "1":
                continue
            got = {}
            for name in ("OR", "NR"):
                path = os.path.join(a.traces, "%s_%s_%s.json" % (scene, level, name))
                with open(path) as f:
                    got[name] = anatomy(json.load(f))
                for k, v in got[name].items():
                    sums[name][k] = sums[name].get(k, 0) + v
            paired.append((got["OR"]["actions"] - got["NR"]["actions"], scene, got))
        print("## %s: %d scenes both succeed in" % (level, len(paired)))
        print()
        print("| planner | actions | back-offs | back-off episodes | way back | rest |")
        print("| --- | --- | --- | --- | --- | --- |")
        for name in ("OR", "NR"):
            s = sums[name]
            print("| %s | %d | %d | %d | %d | %d |" % (name, s.get("actions", 0), s.get("backoff", 0),
                                                     s.get("episodes", 0), s.get("way_back", 0), s.get("rest", 0)))
        print()
        print("| scene | OR actions | NR actions | OR back-offs (episodes) | OR way back | OR rest | NR back-offs | NR rest |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- |")
        for diff, scene, got in sorted(paired, reverse=True)[: a.top]:
            o, n = got["OR"], got["NR"]
            print("| %s | %d | %d | %d (%d) | %d | %d | %d | %d |" % (scene, o["actions"], n["actions"], o["backoff"],
                                                                  o["episodes"], o["way_back"], o["rest"],
                                                                  n["backoff"], n["rest"]))
        print()


if __name__ == "__main__":
    main()
