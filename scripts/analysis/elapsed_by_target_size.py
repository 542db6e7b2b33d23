#!/usr/bin/env python3
"""OR and NR by how far the planning world's target is from the true size.

    scripts/analysis/elapsed_by_target_size.py STUDY.csv [STUDY.csv ...] [--levels medium,high]
        [--make-scene build/devel/lib/grasp_in_clutter/make_scene]

For each run's scene and level, `make_scene --seed N --level L` gives the
planning world the planner had, and `--level none` the true one. The
target's half-width (a cylinder's radius, a box's mean half-extent) in the
first minus that in the second is the size error. The runs are binned by
it (under -1 cm, -1 to +1 cm, over +1 cm); per bin and planner: successes,
the mean elapsed time of the successes, and how many took over 30 s.
A later file's row of a run replaces an earlier one's: give a lever's OR
runs after the study they are compared with.
"""
import argparse
import csv
import os
import statistics
import subprocess
import tempfile

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))  # scripts/analysis/ -> root
BINS = (("under -1 cm", lambda e: e < -0.01), ("-1 to +1 cm", lambda e: -0.01 <= e <= 0.01),
        ("over +1 cm", lambda e: e > 0.01))


def half_width(spec):
    return spec["radius"] if spec["shape"] == "cylinder" else 0.25 * (spec["extent_x"] + spec["extent_y"])


def target_half_width(make_scene, tmp, seed, level):
    path = os.path.join(tmp, "%d_%s.yaml" % (seed, level))
    if not os.path.exists(path):
        subprocess.run([make_scene, "--seed", str(seed), "--level", level, "--out", path],
                       check=True, stdout=subprocess.DEVNULL)
    with open(path) as f:
        return half_width(yaml.safe_load(f)["objects"][0])


def main():
    p = argparse.ArgumentParser()
    p.add_argument("studies", nargs="+")
    p.add_argument("--levels", default="medium,high")
    p.add_argument("--make-scene", default=os.path.join(ROOT, "build/devel/lib/grasp_in_clutter/make_scene"))
    a = p.parse_args()
    runs = {}
    for path in a.studies:
        with open(path) as f:
            for r in csv.DictReader(f):
                runs[(int(r["scene_seed"]), r["level"], r["planner"])] = r
    print("| level | target size error | scenes | OR successes | OR mean elapsed s | OR over 30 s "
          "| NR successes | NR mean elapsed s | NR over 30 s |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    with tempfile.TemporaryDirectory() as tmp:
        for level in a.levels.split(","):
            seeds = sorted({s for (s, lv, _) in runs if lv == level})
            error = {s: target_half_width(a.make_scene, tmp, s, level) - target_half_width(a.make_scene, tmp, s, "none")
                     for s in seeds}
            for name, within in BINS:
                binned = [s for s in seeds if within(error[s])]
                cells = []
                for planner in ("OR", "NR"):
                    ok = [runs[(s, level, planner)] for s in binned
                          if (s, level, planner) in runs and runs[(s, level, planner)]["success"] == "1"]
                    elapsed = [float(r["elapsed_s"]) for r in ok]
                    mean = "%.1f" % statistics.mean(elapsed) if elapsed else "–"
                    cells += [str(len(ok)), mean, str(sum(e > 30 for e in elapsed))]
                print("| %s | %s | %d | %s |" % (level, name, len(binned), " | ".join(cells)))


if __name__ == "__main__":
    main()
