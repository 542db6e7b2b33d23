#!/usr/bin/env python3
"""The terms of Eq. (2) over a traced run (experiment --trace DIR).

    cost_terms.py [--config config/planner.yaml] TRACE.json [TRACE.json ...]

One line a run: the weighted running terms summed over the executed actions
(acceleration, disturbance, edge, from the observed states as the study
counts them), c_g weighted at the end of the last executed action (where
the gripper began to close, if it closed last) and c_g after the closing
(the trace's final state). The study's execution_cost is the running terms
plus the first of the two (src/core/planning/execution_tracker.cpp); before
commit 189b3d2 it was plus the second. A run whose gripper re-opened counts
its re-opening as an action, as the study does, but its earlier closings
move objects that this sum (unlike the study) charges to that action.
"""
import argparse
import json
import math
import os

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # scripts/analysis/ -> root


def goal(w, grasp_point, state):
    """w_g c_g (src/core/planning/cost.cpp): grasp point to target, angle seen from the palm."""
    x, y, theta = state["robot"][:3]
    target = state["objects"][0]
    d = math.hypot(target[0] - x - grasp_point * math.cos(theta), target[1] - y - grasp_point * math.sin(theta))
    phi = abs(math.remainder(math.atan2(target[1] - y, target[0] - x) - theta, 2 * math.pi))
    return w["w_g"] * (d * d + w["w_phi"] * phi * phi)


def terms(trace, w):
    half_x = trace["table"]["size_x"] / 2 - w["safe_zone_margin"]
    half_y = trace["table"]["size_y"] / 2 - w["safe_zone_margin"]
    accel = disturbance = edge = 0.0
    previous = [0.0] * 4
    before = trace["initial_state"]
    for step in trace["steps"]:
        u, after = step["control"], step["observed"]
        accel += w["w_a"] * sum((a - b) ** 2 for a, b in zip(u, previous))
        previous = u
        for i, (p, q) in enumerate(zip(before["objects"], after["objects"])):
            if i != 0:  # the target (object 0 in a trace) may move freely
                disturbance += w["w_d"] * sum((a - b) ** 2 for a, b in zip(p[:3], q[:3]))
            if abs(q[0]) > half_x or abs(q[1]) > half_y:
                edge += w["w_e"] * math.expm1(min(w["k"] * math.hypot(q[0] - p[0], q[1] - p[1]), 100.0))
        before = after
    grasp_point = trace["gripper"]["grasp_point"]
    return accel, disturbance, edge, goal(w, grasp_point, before), goal(w, grasp_point, trace["final_state"])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--config", default=os.path.join(ROOT, "config/planner.yaml"))
    parser.add_argument("traces", nargs="+")
    args = parser.parse_args()
    with open(args.config) as f:
        w = yaml.safe_load(f)["cost"]
    print("scene level planner outcome | acceleration disturbance edge | c_g at the last action end | c_g after the closing")
    for path in args.traces:
        with open(path) as f:
            trace = json.load(f)
        a, d, e, g_end, g_closed = terms(trace, w)
        print("%s %s %s %s | %.3g %.3g %.3g | %.3g | %.3g" % (trace["scene_seed"], trace["level"], trace["planner"],
                                                             trace["outcome"], a, d, e, g_end, g_closed))


if __name__ == "__main__":
    main()
