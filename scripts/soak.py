#!/usr/bin/env python3
"""Soak: N goals in a row on one simulated stack (launch/sim.launch running),
a new random paper scene loaded into the simulator and the planner before
each. Prints each goal's outcome and the nodelet manager's resident memory,
then the growth from the first goal to the last. Exit code 1 if a goal had
no definite outcome or an object was dropped by a fault path.

    /usr/bin/python3 scripts/soak.py [--goals 20] [--level low] [--time-limit 60]
"""
import argparse
import subprocess
import sys

import actionlib
import rospy
from grasp_in_clutter.msg import GraspInClutterAction, GraspInClutterGoal, GraspInClutterResult
from grasp_in_clutter.srv import LoadScene

NAMES = {getattr(GraspInClutterResult, n): n for n in
         ["SUCCEEDED", "TIMED_OUT", "OBJECT_DROPPED", "INVALID_GOAL", "NO_STATE", "PREEMPTED", "PLANNER_ERROR", "E_STOPPED"]}


def manager_rss_mb():
    pid = subprocess.run(["pgrep", "-f", "nodelet manager"], capture_output=True, text=True).stdout.split()
    if not pid:
        return float("nan")
    with open("/proc/%s/status" % pid[0]) as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--goals", type=int, default=20)
    parser.add_argument("--level", default="low")
    parser.add_argument("--time-limit", type=float, default=60.0)
    args = parser.parse_args(rospy.myargv()[1:])
    rospy.init_node("soak", anonymous=True)
    client = actionlib.SimpleActionClient("grasp_in_clutter", GraspInClutterAction)
    client.wait_for_server(rospy.Duration(60))
    sim = rospy.ServiceProxy("sim_world/load_scene", LoadScene)
    planner = rospy.ServiceProxy("planner/load_scene", LoadScene)
    rss, bad = [], 0
    for i in range(args.goals):
        seed = 100 + i
        for service in (sim, planner):
            reply = service(scene_file="", seed=seed, uncertainty=args.level)
            if not reply.success:
                print("goal %d: load_scene failed: %s" % (i, reply.message))
                return 1
        rospy.sleep(0.6)  # the estimator accepts the teleported base once it went stale
        goal = GraspInClutterGoal(target="target", time_limit=rospy.Duration(args.time_limit))
        client.send_goal(goal)
        definite = client.wait_for_result(rospy.Duration(args.time_limit + 30))
        r = client.get_result()
        rss.append(manager_rss_mb())
        outcome = NAMES.get(r.outcome, "?") if definite and r else "NO OUTCOME"
        if not definite or r is None or r.outcome in (GraspInClutterResult.PLANNER_ERROR,):
            bad += 1
        print("goal %2d scene %d: %-14s %-50s manager RSS %.1f MB" % (i, seed, outcome, (r.message if r else "")[:50], rss[-1]),
              flush=True)
    print("RSS after goal 1: %.1f MB, after goal %d: %.1f MB, growth %.1f MB" % (rss[0], len(rss), rss[-1], rss[-1] - rss[0]))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
