#!/usr/bin/env python3
"""Draws one run's trace (experiment --trace DIR) as a strip of top-down
snapshots, like Fig. 3 of Agboh & Dogar (2018).

    plot_run.py TRACE.json [TRACE.json ...] OUT.png [--frames N]

One row per trace (e.g. NR above OR on the same scene).

Each panel: the table and its safe zone (dashed), the objects (the target in
red, a dropped one crossed out), the gripper with its fingers, the grasp
point's path executed so far (solid blue), and the plan in force at that
moment: its predicted path (dashed orange) and its predicted end state
(object outlines in orange). The last panel is the state after closing.
"""
import argparse
import json
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches as mpatches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

PALM_HALF = (0.01, 0.08)       # models/robot.xml: palm box half-sizes (along, across)
FINGER = (0.01, 0.09, 0.005)   # finger from x=0.01 to 0.09 in the palm frame, 1 cm thick


def rotate(points, x, y, yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    return [(x + c * px - s * py, y + s * px + c * py) for px, py in points]


def object_patch(spec, pose, **style):
    x, y, _, yaw, _ = pose
    if spec["shape"] == "cylinder":
        return mpatches.Circle((x, y), spec["radius"], **style)
    hx, hy = spec["extent_x"] / 2, spec["extent_y"] / 2
    return mpatches.Polygon(rotate([(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)], x, y, yaw), closed=True, **style)


def draw_gripper(ax, robot, gripper, **style):
    x, y, th, opening = robot
    palm = [(-PALM_HALF[0], -PALM_HALF[1]), (PALM_HALF[0], -PALM_HALF[1]),
            (PALM_HALF[0], PALM_HALF[1]), (-PALM_HALF[0], PALM_HALF[1])]
    ax.add_patch(mpatches.Polygon(rotate(palm, x, y, th), closed=True, **style))
    for side in (1, -1):
        inner = side * opening / 2
        outer = inner + side * 2 * FINGER[2]
        finger = [(FINGER[0], inner), (FINGER[1], inner), (FINGER[1], outer), (FINGER[0], outer)]
        ax.add_patch(mpatches.Polygon(rotate(finger, x, y, th), closed=True, **style))
    # the pre-grasp region around the grasp point
    gp, hl, hw = gripper["grasp_point"], gripper["pregrasp_half_length"], gripper["pregrasp_half_width"]
    region = [(gp - hl, -hw), (gp + hl, -hw), (gp + hl, hw), (gp - hl, hw)]
    ax.add_patch(mpatches.Polygon(rotate(region, x, y, th), closed=True, fill=False, ec="green", lw=0.6))


def grasp_point(robot, reach):
    return robot[0] + reach * math.cos(robot[2]), robot[1] + reach * math.sin(robot[2])


def off_table(pose, table):
    return abs(pose[0]) > table["size_x"] / 2 or abs(pose[1]) > table["size_y"] / 2 or pose[2] < -0.02


def panel(ax, trace, state, path, plan, title):
    table, objects, reach = trace["table"], trace["objects"], trace["gripper"]["grasp_point"]
    hx, hy, m = table["size_x"] / 2, table["size_y"] / 2, table["safe_zone_margin"]
    ax.add_patch(mpatches.Rectangle((-hx, -hy), 2 * hx, 2 * hy, fc="#f3ead9", ec="#8a6d3b", lw=1.2))
    ax.add_patch(mpatches.Rectangle((-hx + m, -hy + m), 2 * (hx - m), 2 * (hy - m), fill=False,
                                    ec="#8a6d3b", ls="--", lw=0.7))
    if plan is not None:
        end = plan["states"][-1]
        for spec, pose in zip(objects, end["objects"]):
            ax.add_patch(object_patch(spec, pose, fill=False, ec="orange", lw=0.7, ls="-"))
        pts = [grasp_point(s["robot"], reach) for s in plan["states"]]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "--", color="orange", lw=1.2)
        draw_gripper(ax, end["robot"], trace["gripper"], fill=False, ec="orange", lw=0.7)
    for i, (spec, pose) in enumerate(zip(objects, state["objects"])):
        target = spec["name"] == "target"
        ax.add_patch(object_patch(spec, pose, fc="#d62728" if target else "#9ecae1",
                                  ec="black", lw=0.6, alpha=0.9))
        if off_table(pose, table):
            ax.plot(pose[0], pose[1], "kx", ms=10, mew=2)
    draw_gripper(ax, state["robot"], trace["gripper"], fc="#444444", ec="black", lw=0.5, alpha=0.85)
    if path:
        ax.plot([p[0] for p in path], [p[1] for p in path], "-", color="#1f77b4", lw=1.5)
    ax.set_xlim(-hx - 0.08, hx + 0.08)
    ax.set_ylim(-hy - 0.12, hy + 0.08)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    ax.set_title(title, fontsize=8)


def draw_row(axes, trace, frames_wanted):
    reach = trace["gripper"]["grasp_point"]
    states = [trace["initial_state"]] + [s["observed"] for s in trace["steps"]]
    plans = trace["plans"]
    n = len(states) - 1
    frames = sorted({round(i * n / max(1, frames_wanted - 1)) for i in range(frames_wanted)}) if n else [0]
    frames = (frames + [frames[-1]] * frames_wanted)[:frames_wanted]
    for ax, t in zip(axes, frames):
        # the plan in force after t actions: the last one made at or before t
        plan = None
        for p in plans:
            if p["at_action"] <= t and p["states"]:
                plan = p
        path = [grasp_point(s["robot"], reach) for s in states[: t + 1]]
        panel(ax, trace, states[t], path, plan, "after %d actions" % t)
    path = [grasp_point(s["robot"], reach) for s in states]
    panel(axes[-1], trace, trace["final_state"], path, None,
          "%s, %s" % (trace["outcome"], "held" if trace["grasped"] else "not held"))
    axes[0].set_ylabel("scene %d, %s, %s:\n%d re-plans" % (
        trace["scene_seed"], trace["level"], trace["planner"], trace["replans"]), fontsize=8)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("paths", nargs="+", help="TRACE.json ... OUT.png")
    parser.add_argument("--frames", type=int, default=5, help="snapshots before the final one")
    args = parser.parse_args()
    if len(args.paths) < 2:
        parser.error("give at least one trace and the output file")
    traces = []
    for path in args.paths[:-1]:
        with open(path) as f:
            traces.append(json.load(f))
    cols = args.frames + 1
    fig, axes = plt.subplots(len(traces), cols, figsize=(2.6 * cols, 3.0 * len(traces)), squeeze=False)
    for row, trace in zip(axes, traces):
        draw_row(row, trace, args.frames)
    fig.tight_layout()
    fig.savefig(args.paths[-1], dpi=110)


if __name__ == "__main__":
    main()
