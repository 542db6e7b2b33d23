#!/usr/bin/env python3
"""scripts/preflight.py against robot.launch over the emulated drivers
(preflight.test): every check passes when all is well, and each fault
injected through the emulator fails the check that names it."""
import os
import subprocess
import sys
import threading
import time
import unittest

# catkin's run_tests target runs this with the PYTHONPATH cached at configure
# time, which lacks the devel spaces' own message packages: put every prefix's
# on the path, here and for the preflight it starts.
_paths = [os.path.join(p, "lib", "python3", "dist-packages") for p in os.environ.get("CMAKE_PREFIX_PATH", "").split(":")
          if p]
sys.path[1:1] = _paths
os.environ["PYTHONPATH"] = ":".join(_paths + [os.environ.get("PYTHONPATH", "")])

import rospy  # noqa: E402
import rostest  # noqa: E402
from grasp_in_clutter.msg import WorldState  # noqa: E402
from geometry_msgs.msg import TransformStamped  # noqa: E402
from std_msgs.msg import Bool, Float64, Int8, String, UInt8  # noqa: E402
from tf2_msgs.msg import TFMessage  # noqa: E402

PREFLIGHT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts", "preflight.py")


def preflight():
    """Its lines by check name: 'ok' or 'FAIL', and the exit code."""
    out = subprocess.run([sys.executable, PREFLIGHT, "--listen", "2"], stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True, timeout=60)
    lines = {}
    for line in out.stdout.splitlines():
        verdict, _, rest = line.partition(" ")
        if verdict in ("ok", "FAIL"):
            lines[rest.strip()[:34].strip()] = (verdict, line)
    return lines, out.returncode, out.stdout


def wait_for(condition, timeout):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if condition():
            return True
        time.sleep(0.1)
    return False


class Preflight(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_preflight", anonymous=True)
        cls.estop = rospy.Publisher("/e_stop", Bool, queue_size=1, latch=True)
        # The stack is up once its world state has the robot tracked.
        assert wait_for(lambda: not rospy.wait_for_message("/world_state", WorldState, 5.0).robot_stale, 60.0)

    def expect_failed(self, check, inject, undo):
        inject()
        try:
            self.assertTrue(wait_for(lambda: preflight()[0].get(check, ("?",))[0] == "FAIL", 30.0),
                            "'%s' did not fail:\n%s" % (check, preflight()[2]))
        finally:
            undo()
            time.sleep(1.0)
            self.estop.publish(Bool(False))

    def test_0_all_checks_pass_when_all_is_well(self):
        # The gripper activates a few seconds after start-up.
        ok = wait_for(lambda: preflight()[1] == 0, 60.0)
        self.assertTrue(ok, preflight()[2])

    def test_a_protective_stop(self):
        pub = rospy.Publisher("/emulator/safety_mode", Int8, queue_size=1, latch=True)
        self.expect_failed("UR safety mode", lambda: pub.publish(Int8(3)), lambda: pub.publish(Int8(1)))

    def test_a_paused_program(self):
        pub = rospy.Publisher("/emulator/program_paused", Bool, queue_size=1, latch=True)
        self.expect_failed("UR program not paused", lambda: pub.publish(Bool(True)), lambda: pub.publish(Bool(False)))

    def test_a_gripper_fault(self):
        pub = rospy.Publisher("/emulator/robotiq_fault", UInt8, queue_size=1, latch=True)
        self.expect_failed("gripper active", lambda: pub.publish(UInt8(0x0E)), lambda: pub.publish(UInt8(0)))

    def test_an_occluded_body(self):
        pub = rospy.Publisher("/sim_world/occlude", String, queue_size=1, latch=True)
        self.expect_failed("mocap body 'object_3'", lambda: pub.publish(String("object_3")),
                           lambda: pub.publish(String("")))

    def test_an_arm_off_its_hold_pose(self):
        pub = rospy.Publisher("/emulator/arm_drift", Float64, queue_size=1, latch=True)
        self.expect_failed("arm at its hold pose", lambda: pub.publish(Float64(0.05)), lambda: pub.publish(Float64(0.0)))

    def test_a_frame_with_a_second_parent(self):
        # Another node broadcasting the stack's gic/target under world.
        pub = rospy.Publisher("/tf", TFMessage, queue_size=10)
        stop = threading.Event()

        def broadcast():
            while not stop.wait(0.05):
                t = TransformStamped()
                t.header.stamp = rospy.Time.now()
                t.header.frame_id, t.child_frame_id = "world", "gic/target"
                t.transform.rotation.w = 1.0
                pub.publish(TFMessage([t]))

        thread = threading.Thread(target=broadcast)
        self.expect_failed("tf frames", thread.start, lambda: (stop.set(), thread.join()))

    def test_the_estop_pressed(self):
        self.expect_failed("e-stop", lambda: self.estop.publish(Bool(True)), lambda: None)


if __name__ == "__main__":
    rostest.rosrun("grasp_in_clutter", "preflight", Preflight)
