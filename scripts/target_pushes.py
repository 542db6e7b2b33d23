#!/usr/bin/env python3
"""When a traced run's target first left the safe zone, and whether the plan in
force predicted it.

    target_pushes.py TRACE.json [TRACE.json ...]

One line per trace (experiment --trace DIR): the target's distance from the
table's edge at the start, its least and at the end; the action after which
it was first outside the safe zone (the table shrunk by the trace's
safe_zone_margin), if it ever was; and then, for the plan in force during
that action, the target's distance from the edge the plan predicted against
the one observed. A plan that predicted the target to stay where it was,
while it was pushed out, is a prediction the planning world got wrong.
Last, the run's outcome (scripts/explain_run.py gives the reason).
"""
import json
import sys


def edge_distance(p, table):
    return min(table["size_x"] / 2 - abs(p[0]), table["size_y"] / 2 - abs(p[1]))


def main(paths):
    for path in sorted(paths):
        with open(path) as f:
            t = json.load(f)
        table = t["table"]
        # states[a]: the state observed after a actions.
        states = [t["initial_state"]] + [s["observed"] for s in t["steps"]]
        edge = [edge_distance(s["objects"][0], table) for s in states]
        line = (f"{t['scene_seed']} {t['level']} {t['planner']}: target {edge[0]:.3f} m from the edge, "
                f"least {min(edge):.3f}, end {edge[-1]:.3f}")
        out = next((a for a, e in enumerate(edge) if e < table["safe_zone_margin"]), None)
        if out is not None:
            line += f"; out of the safe zone after action {out}"
            plans = [p for p in t["plans"] if p["at_action"] <= out - 1]
            if plans:
                plan = plans[-1]
                k = out - plan["at_action"]
                if k < len(plan["states"]):
                    predicted = edge_distance(plan["states"][k]["objects"][0], table)
                    line += (f" (plan of action {plan['at_action']}: predicted {predicted:.3f}, "
                             f"observed {edge[out]:.3f}, before {edge[out - 1]:.3f})")
        print(f"{line}; {t['outcome']}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
