#!/usr/bin/env python3
"""scripts/mocap_optitrack_config.py: one rigid body per scene object, the
base and the table, each publishing <name>/pose in the parent frame, and a
child_frame_id that cannot be a rigid body's bare name or the stack's gic/
frames; bad IDs are errors that name them."""
import os
import subprocess
import sys
import unittest

import yaml

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
SCRIPT = os.path.join(ROOT, "scripts", "mocap_optitrack_config.py")
SCENE = os.path.join(ROOT, "models", "scenes", "two_objects.yaml")


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, SCENE] + list(args), capture_output=True, text=True)


class MocapOptitrackConfig(unittest.TestCase):
    def test_every_body_with_its_topic_and_a_frame_apart_from_its_name(self):
        out = run("--ids", "ridgeback=1,table=2,target=3,object_1=4")
        self.assertEqual(out.returncode, 0, out.stderr)
        bodies = yaml.safe_load(out.stdout)["rigid_bodies"]
        names = {b["pose"].split("/")[0] for b in bodies.values()}
        self.assertEqual(names, {"ridgeback", "table", "target", "object_1"})
        for body in bodies.values():
            name = body["pose"].split("/")[0]
            self.assertEqual(body["parent_frame_id"], "world")
            self.assertEqual(body["child_frame_id"], "mocap/" + name)
            self.assertNotIn("tf", body)  # mocap_optitrack >= 0.1.1 broadcasts no tf without it

    def test_a_missing_id_is_named(self):
        out = run("--ids", "ridgeback=1,table=2,target=3")
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("object_1", out.stderr)

    def test_a_shared_id_is_an_error(self):
        out = run("--ids", "ridgeback=1,table=2,target=3,object_1=3")
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("share", out.stderr)


if __name__ == "__main__":
    unittest.main()
