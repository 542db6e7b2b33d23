#!/usr/bin/env python3
"""Sends one GraspInClutter goal, prints the feedback as it comes and the
result at the end. Exit code 0 when the goal SUCCEEDED.

    rosrun grasp_in_clutter send_goal.py [--target target] [--strategy OR|NR] [--time-limit S]
"""
import argparse
import sys

import actionlib
import rospy
from grasp_in_clutter.msg import GraspInClutterAction, GraspInClutterGoal, GraspInClutterResult

OUTCOMES = {getattr(GraspInClutterResult, n): n for n in
            ["UNKNOWN", "SUCCEEDED", "TIMED_OUT", "OBJECT_DROPPED", "INVALID_GOAL", "NO_STATE", "PREEMPTED",
             "PLANNER_ERROR", "E_STOPPED", "NOT_HELD", "STATE_FAULT"]}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--target", default="target")
    parser.add_argument("--strategy", choices=["OR", "NR"], default="OR")
    parser.add_argument("--time-limit", type=float, default=0.0)
    parser.add_argument("--server-wait", type=float, default=60.0)
    args = parser.parse_args(rospy.myargv()[1:])
    rospy.init_node("send_grasp_goal", anonymous=True)
    client = actionlib.SimpleActionClient("grasp_in_clutter", GraspInClutterAction)
    if not client.wait_for_server(rospy.Duration(args.server_wait)):
        print("no grasp_in_clutter action server within %.0f s" % args.server_wait)
        return 2
    goal = GraspInClutterGoal(target=args.target, time_limit=rospy.Duration(args.time_limit))
    goal.strategy = GraspInClutterGoal.ONLINE_REPLANNING if args.strategy == "OR" else GraspInClutterGoal.NAIVE_REPLANNING

    def feedback(f):
        print("  %-10s actions %3d  re-plans %3d  predicted cost %10.3g  deviation %.3f  last re-plan %.3f s"
              % (f.phase, f.executed_actions, f.replans, f.predicted_cost, f.state_deviation,
                 f.last_replan_time.to_sec()), flush=True)

    client.send_goal(goal, feedback_cb=feedback)
    client.wait_for_result()
    r = client.get_result()
    if r is None:
        print("no result")
        return 1
    print("outcome: %s (%s)\n  grasped: %s (the gripper's own gOBJ: %s), re-plans %d, execution cost %.3g, "
          "elapsed %.1f s, initial plan %.2f s"
          % (OUTCOMES.get(r.outcome, r.outcome), r.message, r.grasped, r.object_detected, r.replans, r.execution_cost,
             r.elapsed.to_sec(), r.initial_planning_time.to_sec()))
    return 0 if r.outcome == GraspInClutterResult.SUCCEEDED else 1


if __name__ == "__main__":
    sys.exit(main())
