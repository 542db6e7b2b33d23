#!/usr/bin/env python3
"""Writes mocap_optitrack's rigid-body config for a scene: one rigid body per
object of the scene file, one for the base and one for the table, each with
its Motive (Trackable) ID, publishing /mocap_node/<name>/pose in
parent_frame_id as the state estimator expects (config/mocap.yaml names the
base's and the table's bodies). Each body's child_frame_id is mocap/<name>:
mocap_optitrack broadcasts it on tf (0.1.0 always, from 0.1.1 only with a
`tf` key, which this leaves out), and the bare name may be a frame already.

    scripts/mocap_optitrack_config.py SCENE.yaml --ids ridgeback=1,table=2,target=3,object_1=4 \
        [--base ridgeback] [--table table] [--parent-frame world] > mocap_optitrack.yaml

Then: roslaunch mocap_optitrack mocap.launch mocap_config_file:=mocap_optitrack.yaml.
--table "" leaves the table out (config/mocap.yaml's table_in_mocap then
gives its pose). A body without an ID, an ID given twice, or a name that is
neither in the scene nor the base or the table is an error that names it.
"""
import argparse
import sys

import yaml


def parse_ids(text):
    ids = {}
    for item in filter(None, text.split(",")):
        name, _, number = item.partition("=")
        if not name or not number.isdigit() or int(number) < 1:
            sys.exit("mocap_optitrack_config: --ids: '%s' is not name=ID with a positive whole ID" % item)
        if name in ids:
            sys.exit("mocap_optitrack_config: --ids: %s is given twice" % name)
        ids[name] = int(number)
    return ids


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scene")
    p.add_argument("--ids", required=True, help="name=ID,... for every object and the base")
    p.add_argument("--base", default="ridgeback", help="the base's rigid body (config/mocap.yaml's robot_body)")
    p.add_argument("--table", default="table", help="the table's rigid body (config/mocap.yaml's table_body); '' for none")
    p.add_argument("--parent-frame", default="world", help="mocap_optitrack's parent_frame_id")
    args = p.parse_args()
    with open(args.scene) as f:
        scene = yaml.safe_load(f)
    bodies = [args.base] + ([args.table] if args.table else []) + [o["name"] for o in scene.get("objects", [])]
    ids = parse_ids(args.ids)
    missing = [b for b in bodies if b not in ids]
    if missing:
        sys.exit("mocap_optitrack_config: no Motive ID for %s" % ", ".join(missing))
    unknown = [n for n in ids if n not in bodies]
    if unknown:
        sys.exit("mocap_optitrack_config: %s not in %s (nor the base or the table)" % (", ".join(unknown), args.scene))
    if len(set(ids.values())) != len(ids):
        sys.exit("mocap_optitrack_config: two bodies share a Motive ID")
    config = {"rigid_bodies": {str(ids[b]): {"pose": b + "/pose", "child_frame_id": "mocap/" + b,
                                             "parent_frame_id": args.parent_frame} for b in bodies},
              "optitrack_config": {"multicast_address": "239.255.42.99", "command_port": 1510,
                                   "data_port": 1511, "enable_optitrack": True}}
    sys.stdout.write("# mocap_optitrack rigid bodies for %s (scripts/mocap_optitrack_config.py)\n" % args.scene)
    yaml.safe_dump(config, sys.stdout, sort_keys=False)


if __name__ == "__main__":
    main()
