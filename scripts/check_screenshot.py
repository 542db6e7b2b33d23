#!/usr/bin/env python3
"""Does an rviz screenshot show the scene? It must hold at least MIN pixels of
the target's red marker (0.9, 0.1, 0.1 in src/ros/planner_nodelet.cpp) and of
the table's colour (0.8, 0.7, 0.55), each within a tolerance for shading.

    check_screenshot.py SHOT.png [MIN]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import numpy as np  # noqa: E402

COLOURS = {"target red": (0.9, 0.1, 0.1), "table": (0.8, 0.7, 0.55)}


def count(image, rgb, tolerance=0.12):
    close = np.all(np.abs(image[:, :, :3] - np.array(rgb)) <= tolerance, axis=2)
    return int(close.sum())


def main():
    path = sys.argv[1]
    least = int(sys.argv[2]) if len(sys.argv) > 2 else 200
    image = mpimg.imread(path)
    if image.dtype.kind in "ui":
        image = image / 255.0
    if image.ndim == 2:  # grey
        image = np.stack([image] * 3, axis=2)
    found = {name: count(image, rgb) for name, rgb in COLOURS.items()}
    print("%s: %s" % (path, ", ".join("%d px of %s" % (n, name) for name, n in found.items())))
    return 0 if all(n >= least for n in found.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
