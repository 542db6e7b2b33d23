#!/usr/bin/env python3
"""Sends one GraspInClutter goal, prints the feedback as it comes and the
result at the end. Exit code 0 when the goal SUCCEEDED.

    rosrun grasp_in_clutter send_goal.py [--target target] [--strategy OR|NR] [--time-limit S] [--watch TOPIC]

With --watch (the base's twist topic, e.g. /cmd_vel) it also prints what a
client would see of the command stream between the robot's first move and
the last move: the largest gap between two commands and the number of
zero twists, both outside the closings (feedback phase GRASPING, when the
base stands while the fingers close).
"""
import argparse
import sys
import time

import actionlib
import rospy
from geometry_msgs.msg import Twist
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
    parser.add_argument("--watch", metavar="TOPIC", help="the base's twist topic to watch, e.g. /cmd_vel")
    args = parser.parse_args(rospy.myargv()[1:])
    rospy.init_node("send_grasp_goal", anonymous=True)
    client = actionlib.SimpleActionClient("grasp_in_clutter", GraspInClutterAction)
    if not client.wait_for_server(rospy.Duration(args.server_wait)):
        print("no grasp_in_clutter action server within %.0f s" % args.server_wait)
        return 2
    goal = GraspInClutterGoal(target=args.target, time_limit=rospy.Duration(args.time_limit))
    goal.strategy = GraspInClutterGoal.ONLINE_REPLANNING if args.strategy == "OR" else GraspInClutterGoal.NAIVE_REPLANNING

    watcher = CommandWatcher(args.watch) if args.watch else None

    def feedback(f):
        if watcher:
            watcher.phase = f.phase
        print("  %-10s actions %3d  re-plans %3d  predicted cost %10.3g  deviation %.3f  last re-plan %.3f s"
              % (f.phase, f.executed_actions, f.replans, f.predicted_cost, f.state_deviation,
                 f.last_replan_time.to_sec()), flush=True)

    client.send_goal(goal, feedback_cb=feedback)
    client.wait_for_result()
    if watcher:
        watcher.stop()
    r = client.get_result()
    if r is None:
        print("no result")
        return 1
    # gOBJ only where a gripper reports it (the Robotiq adapter), not in simulation.
    reported = any(t == "/gripper/object_detected" for t, _ in rospy.get_published_topics())
    print("outcome: %s (%s)\n  grasped: %s%s, re-plans %d, execution cost %.3g, elapsed %.1f s, initial plan %.2f s"
          % (OUTCOMES.get(r.outcome, r.outcome), r.message, r.grasped,
             " (the gripper's own gOBJ: %s)" % r.object_detected if reported else "", r.replans, r.execution_cost,
             r.elapsed.to_sec(), r.initial_planning_time.to_sec()))
    if watcher:
        print(watcher.summary())
    return 0 if r.outcome == GraspInClutterResult.SUCCEEDED else 1


class CommandWatcher:
    """The twists on `topic` from the first non-zero one until stop(); summary() leaves out the final stop."""

    def __init__(self, topic):
        self.phase = ""
        self.commands = []  # (monotonic time, zero, phase when it came)
        self.stopped = False
        self.subscriber = rospy.Subscriber(topic, Twist, self.on_twist, queue_size=100)

    def on_twist(self, t):
        if self.stopped:
            return
        zero = t.linear.x == 0.0 and t.linear.y == 0.0 and t.angular.z == 0.0
        if self.commands or not zero:
            self.commands.append((time.monotonic(), zero, self.phase))

    def stop(self):
        self.stopped = True
        self.subscriber.unregister()

    def summary(self):
        c = list(self.commands)
        while c and c[-1][1]:  # the stop at the end of the goal
            c.pop()
        if not c:
            return "command stream: the base never moved"
        gaps = [b[0] - a[0] for a, b in zip(c, c[1:]) if "GRASPING" not in (a[2], b[2])]
        zeros = [(t - c[0][0], phase) for t, zero, phase in c if zero and phase != "GRASPING"]
        first = " (the first %.2f s after the first move, in %s)" % zeros[0] if zeros else ""
        return ("command stream: %d commands over %.1f s, largest gap outside the closings %.3f s, "
                "zero twists outside the closings %d%s"
                % (len(c), c[-1][0] - c[0][0], max(gaps, default=0.0), len(zeros), first))


if __name__ == "__main__":
    sys.exit(main())
