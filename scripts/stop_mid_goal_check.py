#!/usr/bin/env python3
"""Stops robot.launch mid-goal, over the emulated drivers, in each of the
ways a lab stops it, and checks that every node of robot.launch then exits
within a few seconds (orphaned: or idles) and never spins:

  alone        Ctrl-C to robot.launch
  both         Ctrl-C to both launches at once
  driver_gone  the drivers killed (SIGKILL) mid-goal, then Ctrl-C to robot.launch
  orphaned     Ctrl-C to both, then both roslaunch and the master killed
               (SIGKILL) 3 s later, so that no roslaunch escalates

While the goal runs it also counts the SCHED_FIFO threads of robot.launch's
nodes: the planner's command thread alone (when real time is granted).

    scripts/stop_mid_goal_check.py [--modes alone,both,...] [--exit-within S] [--idle-cpu PCT]

Needs the package's devel space sourced, with the Robotiq adapter built
(make test's workspace). Prints one line per mode; exits 1 if any failed.
"""
import argparse
import os
import signal
import socket
import subprocess
import sys
import time

MODES = ["alone", "both", "driver_gone", "orphaned"]
TICK = os.sysconf("SC_CLK_TCK")


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def children(pid):
    """The processes whose parent is pid (roslaunch's nodes)."""
    out = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as f:
                fields = f.read().rsplit(")", 1)[1].split()
            if int(fields[1]) == pid:
                out.append(int(entry))
        except (OSError, IndexError, ValueError):
            pass
    return out


def alive(pid):
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def cpu_seconds(pid):
    try:
        with open("/proc/%d/stat" % pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / TICK
    except OSError:
        return 0.0


def name(pid):
    try:
        with open("/proc/%d/cmdline" % pid) as f:
            args = f.read().split("\0")
        named = [a for a in args if a.startswith("__name:=")]
        return named[0][len("__name:="):] if named else os.path.basename(args[0])
    except OSError:
        return str(pid)


def fifo_threads(pids):
    count = 0
    for pid in pids:
        try:
            for tid in os.listdir("/proc/%d/task" % pid):
                if os.sched_getscheduler(int(tid)) == os.SCHED_FIFO:
                    count += 1
        except OSError:
            pass
    return count


def kill_all(pids, sig=signal.SIGKILL):
    for pid in pids:
        try:
            os.kill(pid, sig)
        except OSError:
            pass


def wait_for_twist(env, timeout):
    """True once /cmd_vel carries a non-zero twist: the goal is under way."""
    probe = ("import rospy, sys\n"
             "from geometry_msgs.msg import Twist\n"
             "rospy.init_node('stop_check_probe', anonymous=True)\n"
             "end = rospy.get_time() + %f\n"
             "while not rospy.is_shutdown() and rospy.get_time() < end:\n"
             "    try:\n"
             "        t = rospy.wait_for_message('/cmd_vel', Twist, timeout=1.0)\n"
             "    except rospy.ROSException:\n"
             "        continue\n"
             "    if abs(t.linear.x) + abs(t.linear.y) + abs(t.angular.z) > 0: sys.exit(0)\n"
             "sys.exit(1)\n" % timeout)
    return subprocess.run(["/usr/bin/python3", "-c", probe], env=env, stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL).returncode == 0


def run(mode, args, root):
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % free_port())
    env.pop("ROS_HOSTNAME", None)
    logs = open("/tmp/stop_mid_goal_%s.log" % mode, "w")
    start = lambda cmd: subprocess.Popen(cmd, env=env, stdout=logs, stderr=subprocess.STDOUT,
                                         start_new_session=True)
    port = env["ROS_MASTER_URI"].rsplit(":", 1)[1]
    master = start(["roscore", "-p", port])
    time.sleep(3)
    drivers = start(["roslaunch", "grasp_in_clutter", "emulated_drivers.launch", "seed:=3", "uncertainty:=low"])
    stack = start(["roslaunch", "grasp_in_clutter", "robot.launch",
                   "scene:=%s/test/data/planning_scene_3_low.yaml" % root])
    goal = start(["rosrun", "grasp_in_clutter", "send_goal.py", "--server-wait", "90"])
    verdict, detail = "FAILED", ""
    nodes, driver_nodes = [], []
    try:
        if not wait_for_twist(env, args.goal_wait):
            return "FAILED", "no goal under way within %.0f s (see %s)" % (args.goal_wait, logs.name)
        time.sleep(2.0)  # well into the goal
        nodes, driver_nodes = children(stack.pid), children(drivers.pid)
        fifo = fifo_threads(nodes)
        gone_at = {}

        def watch(t0, until):  # records when each node is gone, up to `until` s after t0
            while time.monotonic() - t0 < until and len(gone_at) < len(nodes):
                for pid in nodes:
                    if pid not in gone_at and not alive(pid):
                        gone_at[pid] = time.monotonic() - t0
                time.sleep(0.05)

        if mode == "driver_gone":
            kill_all(driver_nodes + [drivers.pid])
            time.sleep(2.0)
        t0 = time.monotonic()
        stack.send_signal(signal.SIGINT)
        if mode in ("both", "orphaned"):
            drivers.send_signal(signal.SIGINT)
        if mode == "orphaned":
            watch(t0, 3.0)
            kill_all([stack.pid, drivers.pid, master.pid])
        watch(t0, args.exit_within)
        left = [pid for pid in nodes if pid not in gone_at]
        before = {pid: cpu_seconds(pid) for pid in left}
        time.sleep(2.0)
        usage = {pid: 100 * (cpu_seconds(pid) - before[pid]) / 2.0 for pid in left if alive(pid)}
        spinning = ["%s %.0f %%" % (name(pid), u) for pid, u in usage.items() if u > args.idle_cpu]
        idle = ["%s %.0f %%" % (name(pid), u) for pid, u in usage.items() if u <= args.idle_cpu]
        last = max(gone_at.values()) if gone_at else 0.0
        detail = "%d nodes, %d gone, the last after %.1f s; %d SCHED_FIFO threads while the goal ran" % (
            len(nodes), len(gone_at), last, fifo)
        if idle:
            detail += "; still there after %.0f s, idle: %s" % (args.exit_within, ", ".join(idle))
        if spinning:
            detail += "; SPINNING: %s" % ", ".join(spinning)
        # Orphaned, a node may stay if it idles; otherwise each must exit.
        ok = not spinning and (mode == "orphaned" or not idle) and len(nodes) > 0 and fifo <= args.max_fifo
        verdict = "passed" if ok else "FAILED"
        return verdict, detail
    finally:
        for p in (goal, stack, drivers, master):
            if p.poll() is None:
                p.send_signal(signal.SIGINT)
        time.sleep(1.0)
        kill_all(nodes + driver_nodes + children(master.pid) + [goal.pid, stack.pid, drivers.pid, master.pid])
        for p in (goal, stack, drivers, master):
            p.wait()
        logs.close()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--modes", default=",".join(MODES))
    parser.add_argument("--exit-within", type=float, default=5.0, help="s a node may take to exit")
    parser.add_argument("--idle-cpu", type=float, default=5.0, help="%% of a core a node left after that may use")
    parser.add_argument("--max-fifo", type=int, default=1, help="SCHED_FIFO threads allowed in robot.launch's nodes")
    parser.add_argument("--goal-wait", type=float, default=120.0)
    args = parser.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    failed = 0
    for mode in args.modes.split(","):
        verdict, detail = run(mode, args, root)
        print("%-12s %s: %s" % (mode, verdict, detail), flush=True)
        failed += verdict != "passed"
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
