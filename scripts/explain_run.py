#!/usr/bin/env python3
"""One line on why a traced run (experiment --trace DIR) ended as it did.

    explain_run.py TRACE.json [TRACE.json ...]

For a drop: which object, how far the gripper's fingers were from it, and
whether the plan being executed predicted the drop (then the planner chose
it) or not (then the prediction was wrong). For a timeout: how far the
target was pushed from its start and how close to the table's edge it
ended, and how many re-plans ran. For a run that reached the pre-grasp
region: whether the closed gripper held the target, and which other object
was between the fingers if not.
"""
import json
import math
import sys


def off_table(p, table):
    return abs(p[0]) > table["size_x"] / 2 or abs(p[1]) > table["size_y"] / 2 or p[2] < -0.02


def edge_distance(p, table):
    return min(table["size_x"] / 2 - abs(p[0]), table["size_y"] / 2 - abs(p[1]))


def local(robot, p):
    c, s = math.cos(robot[2]), math.sin(robot[2])
    dx, dy = p[0] - robot[0], p[1] - robot[1]
    return c * dx + s * dy, -s * dx + c * dy


def backing_off(robot, u):
    """u moves the gripper straight back along its heading, without turning (a back-off)."""
    forward, sideways = local([0.0, 0.0, robot[2]], u[:2])
    return forward < -0.005 and abs(sideways) < 1e-6 and abs(u[2]) < 1e-12


def between_fingers(trace, state):
    """Other objects whose footprint (a bounding disc) reaches between the fingers."""
    robot = state["robot"]
    names = []
    for spec, pose in zip(trace["objects"][1:], state["objects"][1:]):
        r = spec["radius"] if spec["shape"] == "cylinder" else 0.5 * min(spec["extent_x"], spec["extent_y"])
        along, across = local(robot, pose)
        if along + r > 0.01 and along - r < 0.09 and abs(across) - r < robot[3] / 2:
            names.append(spec["name"])
    return names


def explain(trace):
    table, steps, plans = trace["table"], trace["steps"], trace["plans"]
    names = [o["name"] for o in trace["objects"]]
    states = [trace["initial_state"]] + [s["observed"] for s in steps]
    start_target = trace["initial_state"]["objects"][0]
    last = states[-1]
    outcome = trace["outcome"]
    if outcome == "object_dropped":
        final = trace["final_state"] if not steps else states[-1]
        dropped = [i for i, p in enumerate(final["objects"]) if off_table(p, table)]
        if not dropped:
            dropped = [i for i, p in enumerate(trace["final_state"]["objects"]) if off_table(p, table)]
            return "an object left the table while the gripper closed: %s" % ", ".join(names[i] for i in dropped)
        i = dropped[0]
        t = len(steps) - 1
        jump = math.hypot(states[-1]["objects"][i][0] - states[-2]["objects"][i][0],
                          states[-1]["objects"][i][1] - states[-2]["objects"][i][1])
        if jump > 0.3:  # no push moves an object that far in one action (robot <= 0.7 m/s)
            return "%s thrown %.2f m in one action: a contact glitch, not a push" % (names[i], jump)
        # The plan in force: the last one made by then, less one made after
        # the drop (an overlapped plan made during action t starts from its
        # end, the object already off the table).
        plan = None
        for p in plans:
            if p["at_action"] <= t and not (p["states"] and off_table(p["states"][0]["objects"][i], table)):
                plan = p
        predicted = plan is not None and any(off_table(s["objects"][i], table) for s in plan["states"])
        before = states[-2]["objects"][i]
        along, across = local(states[-2]["robot"], before)
        if backing_off(states[-2]["robot"], steps[-1]["control"]):
            return "%s dropped at action %d (%.0f cm from the edge the step before), pushed by a back-off" % (
                names[i], len(steps), 100 * edge_distance(before, table))
        return "%s dropped at action %d (%.0f cm from the edge the step before, %.0f cm from the palm); the plan %s" % (
            names[i], len(steps), 100 * edge_distance(before, table), 100 * math.hypot(along, across),
            "predicted it: the planner chose a dropping plan" if predicted
            else "did not predict it")
    pushed = math.hypot(last["objects"][0][0] - start_target[0], last["objects"][0][1] - start_target[1])
    if outcome == "timed_out":
        return "timed out after %d re-plans; the target pushed %.0f cm from its start, ending %.0f cm from the edge" % (
            trace["replans"], 100 * pushed, 100 * edge_distance(last["objects"][0], table))
    if outcome == "error":
        return "error: %s" % (trace.get("message") or "(no message: a trace written before 2026-12-16)")
    if outcome in ("succeeded", "not_held"):
        if trace["grasped"]:
            return "grasped and held (target pushed %.0f cm)" % (100 * pushed)
        others = between_fingers(trace, last)
        return "reached the pre-grasp region, not held; between the fingers: %s" % (", ".join(others) or "nothing else")
    return outcome


def main():
    for path in sys.argv[1:]:
        with open(path) as f:
            trace = json.load(f)
        print("%s %s %s: %s" % (trace["scene_seed"], trace["level"], trace["planner"], explain(trace)))


if __name__ == "__main__":
    main()
