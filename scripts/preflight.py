#!/usr/bin/env python3
"""The checks a lab runs before its first goal, with the drivers and
robot.launch up. One line per check, and with each failure what to fix:

  - each driver's topics, types and rates (mocap poses per rigid body, the UR
    driver's /joint_states and modes, the Robotiq driver's status, a base
    driver on /cmd_vel);
  - the frames: every pose in one mocap frame, the estimator's table frame
    in /world_state, and no tf frame with two parents (the drivers' frames
    apart from the stack's gic/ ones);
  - every rigid body the planning scene names, tracked, upright and on the
    table (/world_state);
  - the arm at its hold pose, its program running and not paused, its
    safety mode normal and its robot mode running;
  - the gripper active (gSTA 3, no fault);
  - the e-stop released;
  - real time granted to the planner's command thread.

    rosrun grasp_in_clutter preflight.py [--listen SECONDS]

Exits 0 when every check passes, 1 otherwise.
"""
import argparse
import os
import sys
import threading
import time
import xmlrpc.client

import rosgraph
import rospy
import rostopic
from diagnostic_msgs.msg import DiagnosticArray
from grasp_in_clutter.msg import WorldState
from std_msgs.msg import Bool, Float64, String
from tf2_msgs.msg import TFMessage

# What the drivers publish at the least, from their own documents: Motive
# streams at 120 Hz by default, a CB3 UR5's driver at 125 Hz, the Robotiq
# RTU node about 2.2 Hz (ros-industrial robotiq issue 201).
MIN_RATES = {"mocap": 30.0, "joint_states": 50.0, "robotiq": 1.0}
SAFETY_MODES = {1: "NORMAL", 2: "REDUCED", 3: "PROTECTIVE_STOP", 4: "RECOVERY", 5: "SAFEGUARD_STOP",
                6: "SYSTEM_EMERGENCY_STOP", 7: "ROBOT_EMERGENCY_STOP", 8: "VIOLATION", 9: "FAULT"}
ROBOT_MODES = {-1: "NO_CONTROLLER", 0: "DISCONNECTED", 1: "CONFIRM_SAFETY", 2: "BOOTING", 3: "POWER_OFF",
               4: "POWER_ON", 5: "IDLE", 6: "BACKDRIVE", 7: "RUNNING", 8: "UPDATING_FIRMWARE"}


class Listener:
    """Every message on a topic for a while: how many, the last one."""

    def __init__(self, topic, msg_class=None):
        self.topic, self.count, self.last, self.first_at = topic, 0, None, None
        self.lock = threading.Lock()
        self.type = None
        if msg_class is None:
            try:
                msg_class, _, _ = rostopic.get_topic_class(topic)
            except rostopic.ROSTopicException:  # a type without its Python package here (ur_dashboard_msgs)
                msg_class = rospy.AnyMsg
        if msg_class is not None:
            self.type = None if msg_class is rospy.AnyMsg else msg_class._type
            self.sub = rospy.Subscriber(topic, msg_class, self.on)

    def on(self, msg):
        with self.lock:
            if self.type is None:
                self.type = msg._connection_header.get("type")
            self.count += 1
            self.last = msg
            if self.first_at is None:
                self.first_at = time.monotonic()

    def rate(self, until):
        with self.lock:
            if self.count < 2 or self.first_at is None:
                return 0.0
            return (self.count - 1) / max(1e-3, until - self.first_at)


class Parents:
    """Every parent each tf frame is heard with, on /tf and /tf_static."""

    def __init__(self):
        self.lock = threading.Lock()
        self.of = {}
        self.subs = [rospy.Subscriber(t, TFMessage, self.on) for t in ("/tf", "/tf_static")]

    def on(self, msg):
        with self.lock:
            for t in msg.transforms:
                self.of.setdefault(t.child_frame_id.lstrip("/"), set()).add(t.header.frame_id.lstrip("/"))

    def clashes(self):
        with self.lock:
            return {child: sorted(p) for child, p in self.of.items() if len(p) > 1}


class Report:
    def __init__(self):
        self.failed = 0

    def line(self, ok, what, detail, fix=""):
        print("%-4s %-34s %s%s" % ("ok" if ok else "FAIL", what, detail, "" if ok else "  -> " + fix), flush=True)
        self.failed += not ok


def published_types():
    return dict(rospy.get_published_topics())


def param(name, default):
    return rospy.get_param(name, default)


def realtime_threads(node):
    """SCHED_FIFO threads of a node's process, if it runs on this machine; None if not here."""
    try:
        uri = rosgraph.Master("/preflight").lookupNode(node)
        code, _, pid = xmlrpc.client.ServerProxy(uri).getPid("/preflight")
        if code != 1 or not os.path.isdir("/proc/%d/task" % pid):
            return None
        return sum(1 for t in os.listdir("/proc/%d/task" % pid) if os.sched_getscheduler(int(t)) == os.SCHED_FIFO)
    except (OSError, rosgraph.MasterException, xmlrpc.client.Error):
        return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--listen", type=float, default=3.0, help="s to listen to each topic")
    args = parser.parse_args(rospy.myargv()[1:])
    rospy.init_node("preflight", anonymous=True)
    report = Report()
    types = published_types()

    world = Listener("/world_state", WorldState)
    estop = Listener("/e_stop", Bool)
    estop_reason = Listener("/e_stop_reason", String)
    statuses = {}  # the latest diagnostic status of each name, from every node's arrays
    rospy.Subscriber("/diagnostics", DiagnosticArray,
                     lambda m: statuses.update({s.name: s for s in m.status}))
    pose_format = param("/state_estimator/pose_topic", "mocap_node/{body}/pose")
    robot_body = param("/state_estimator/robot_body", "ridgeback")
    table_body = param("/state_estimator/table_body", "table")
    renamed = param("/state_estimator/rigid_bodies", {}) or {}
    joints = Listener("/joint_states")
    modes = {name: Listener("/ur_hardware_interface/" + name) for name in
             ("robot_program_running", "safety_mode", "robot_mode")}
    tf_parents = Parents()
    speed_scaling = Listener("/speed_scaling_factor", Float64)
    robotiq = Listener("/Robotiq2FGripperRobotInput") if "/Robotiq2FGripperRobotInput" in types else None

    # The bodies the planning scene names come with the first world state.
    deadline = time.monotonic() + max(args.listen, 5.0)
    while world.last is None and time.monotonic() < deadline and not rospy.is_shutdown():
        time.sleep(0.05)
    names = [o.name for o in world.last.objects] if world.last else []
    bodies = [robot_body] + ([table_body] if table_body else []) + [renamed.get(n, n) for n in names]
    poses = {b: Listener("/" + pose_format.replace("{body}", b).lstrip("/")) for b in bodies}
    time.sleep(args.listen)
    until = time.monotonic()

    # Drivers: topics, types, rates.
    for body, l in poses.items():
        rate = l.rate(until)
        report.line(l.type == "geometry_msgs/PoseStamped" and rate >= MIN_RATES["mocap"], "mocap body '%s'" % body,
                    "%s, %.0f Hz" % (l.topic, rate) if l.type else "%s not published" % l.topic,
                    "track the rigid body in Motive under that name (or map it in config/mocap.yaml rigid_bodies), "
                    "and start the mocap driver (README, On the real robot)")
    rate = joints.rate(until)
    report.line(joints.type == "sensor_msgs/JointState" and rate >= MIN_RATES["joint_states"], "UR driver joint states",
                "/joint_states, %.0f Hz" % rate, "start ur_robot_driver with the external control program")
    if robotiq:
        rate = robotiq.rate(until)
        report.line(rate >= MIN_RATES["robotiq"], "Robotiq driver status",
                    "/Robotiq2FGripperRobotInput, %.1f Hz" % rate, "start Robotiq2FGripperRtuNode.py on the gripper's port")
    else:
        report.line("/gripper/opening" in types, "gripper driver", "no Robotiq driver; /gripper/opening %s" %
                    ("published" if "/gripper/opening" in types else "not published"),
                    "start the Robotiq driver (Robotiq2FGripperRtuNode.py), or a driver that speaks metres")
    base_subscribers = [s for t, subs in rosgraph.Master("/preflight").getSystemState()[1] if t == "/cmd_vel"
                        for s in subs if s not in ("/robot_manager", "/base_controller")]
    report.line(bool(base_subscribers), "base driver on /cmd_vel",
                ", ".join(base_subscribers) if base_subscribers else "nothing subscribes",
                "start the Ridgeback's base driver")

    # Frames.
    frames = {l.last.header.frame_id for l in poses.values() if l.last is not None}
    report.line(len(frames) == 1 and "" not in frames, "mocap frame",
                "poses in %s" % (", ".join(sorted(frames)) or "nothing"),
                "every rigid body in one frame, the driver's parent_frame_id (README, On the real robot)")
    table_frame = world.last.header.frame_id if world.last else ""
    report.line(bool(table_frame), "world state frame", "/world_state in '%s'" % table_frame if table_frame else
                "no /world_state", "start robot.launch (the state estimator)")

    clashes = tf_parents.clashes()
    report.line(not clashes, "tf frames", "; ".join("'%s' has parents %s" % (c, ", ".join("'%s'" % p for p in ps))
                                                    for c, ps in sorted(clashes.items())) or "one parent each",
                "two nodes publish that frame: rename the driver's (mocap_optitrack's child_frame_id), or give "
                "robot.launch another frame_prefix:= (README, On the real robot)")

    # Bodies: tracked, upright, on the table.
    state = world.last
    if state is None:
        report.line(False, "rigid bodies", "no /world_state", "start robot.launch")
    else:
        report.line(not state.fault, "bodies upright", state.fault or "all upright",
                    "stand the object up, or check Motive's up axis (README)")
        report.line(not state.robot_stale, "robot tracked", "'%s' %s" % (robot_body, "stale" if state.robot_stale
                                                                         else "tracked"),
                    "make the base's rigid body visible to the cameras")
        stale = [o.name for o in state.objects if o.stale]
        off = [o.name for o in state.objects if o.off_table]
        report.line(not stale, "objects tracked", "%d of %d" % (len(state.objects) - len(stale), len(state.objects))
                    + (" (stale: %s)" % ", ".join(stale) if stale else ""),
                    "make each rigid body visible, or name it in config/mocap.yaml")
        report.line(not off, "objects on the table", "all on it" if not off else "off: " + ", ".join(off),
                    "put them back on the table")

    # The arm.
    running = modes["robot_program_running"].last
    report.line(running is not None and running.data, "UR program", "running" if running is not None and running.data
                else "not running" if running is not None else "no robot_program_running",
                "start the External Control program on the teach pendant")
    for name, table, good in (("safety_mode", SAFETY_MODES, (1, 2)), ("robot_mode", ROBOT_MODES, (7,))):
        l = modes[name]
        mode = None
        if l.last is not None and hasattr(l.last, "_buff") and len(l.last._buff) == 1:  # ur_dashboard_msgs: one byte
            mode = int.from_bytes(l.last._buff, "little", signed=name == "robot_mode")
        elif l.last is not None:
            mode = l.last.mode
        report.line(mode in good, "UR %s" % name.replace("_", " "),
                    "%s (%s)" % (table.get(mode, "unknown"), mode) if mode is not None else "not published",
                    "clear the stop on the pendant (unlock the protective stop, release the e-stop), power on and "
                    "brake-release the arm")
    speed = speed_scaling.last
    report.line(speed is not None and speed.data > 1e-3, "UR program not paused",
                "speed_scaling_factor %.2f" % speed.data if speed is not None else "no /speed_scaling_factor",
                "press play on the teach pendant, and the speed slider above 0" if speed is not None else
                "start ur_robot_driver with its default controllers (speed_scaling_state_controller)")
    arm_status = next((s for name, s in list(statuses.items()) if name.endswith("arm hold")), None)
    report.line(arm_status is not None and arm_status.level == 0, "arm at its hold pose",
                arm_status.message if arm_status else "no arm monitor diagnostics",
                "move the arm to arm_hold/positions of config/robot.yaml")

    # The gripper: Robotiq2FGripper_robot_input, eight bytes from gACT on, read
    # raw where its Python package is not on this machine.
    if robotiq and robotiq.last is not None:
        s = robotiq.last
        if hasattr(s, "_buff"):
            gACT, _, gSTA, _, gFLT = (s._buff + bytes(8))[:5]
        else:
            gACT, gSTA, gFLT = s.gACT, s.gSTA, s.gFLT
        report.line(gSTA == 3 and gFLT == 0, "gripper active", "gACT %d, gSTA %d, gFLT 0x%02X" % (gACT, gSTA, gFLT),
                    "wait for the adapter's activation, or reset the gripper's fault")

    # The e-stop.
    pressed = estop.last is not None and estop.last.data
    report.line(not pressed, "e-stop", "pressed: " + (estop_reason.last.data if estop_reason.last else "")
                if pressed else "released", "clear the cause, then rostopic pub -1 /e_stop std_msgs/Bool false")

    # Real time.
    fifo = realtime_threads("/planner")
    if fifo is None:
        report.line(True, "real time", "the planner is not on this machine: not checked")
    else:
        report.line(fifo >= 1, "real time", "%d SCHED_FIFO thread(s) in the planner" % fifo,
                    "run as root or give the user an rtprio limit of 10 (ulimit -r, /etc/security/limits.conf)")

    print("%d checks failed" % report.failed if report.failed else "all checks passed")
    return 1 if report.failed else 0


if __name__ == "__main__":
    sys.exit(main())
