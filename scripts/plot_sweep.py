#!/usr/bin/env python3
"""Draws the uncertainty sweep in the style of the paper's Fig. 4a: the
success rate (the paper's: target in the pre-grasp region, nothing dropped)
and the share held, against the noise as a multiple of the low level's, for
each planner and each setting, with 95% Wilson intervals.

    /usr/bin/python3 scripts/plot_sweep.py OUT.png LABEL=STUDY.csv [LABEL=STUDY.csv ...]

Levels none, low, medium, high and xM are drawn against M (0, 1, 2, 3, M);
other levels (pMeN, var-...) are left out of the figure and printed in the
table on standard output, as every level is.
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PAPERS_LEVELS = {"none": 0.0, "low": 1.0, "medium": 2.0, "high": 3.0}


def multiplier(level):
    """M for none/low/medium/high and xM; None for the other levels."""
    if level in PAPERS_LEVELS:
        return PAPERS_LEVELS[level]
    if level.startswith("x"):
        return float(level[1:])
    return None


def wilson(successes, n, z=1.96):
    """The 95% Wilson interval of a proportion, as (low, high) in %."""
    if n == 0:
        return float("nan"), float("nan")
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return 100 * (centre - half), 100 * (centre + half)


def cells(studies):
    """(label, planner, level) -> (runs, successes, held, drops)."""
    out = {}
    for label, path in studies:
        for r in csv.DictReader(open(path)):
            key = (label, r["planner"], r["level"])
            runs, ok, held, drops = out.get(key, (0, 0, 0, 0))
            out[key] = (runs + 1, ok + (r["success"] == "1"), held + (r["grasped"] == "1"),
                        drops + (r["outcome"] == "object_dropped"))
    return out


def main(out, studies):
    table = cells(studies)
    print("| setting | planner | level | runs | success | 95% interval | held | dropped |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for (label, planner, level), (n, ok, held, drops) in sorted(
            table.items(), key=lambda kv: (kv[0][0], kv[0][1], multiplier(kv[0][2]) or 99, kv[0][2])):
        low, high = wilson(ok, n)
        print(f"| {label} | {planner} | {level} | {n} | {100 * ok / n:.0f}% | {low:.0f}–{high:.0f}% | "
              f"{100 * held / n:.0f}% | {drops} |")
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for axis, (title, index) in zip(axes, [("(a) success rate [%]", 1), ("held when closed [% of runs]", 2)]):
        for label in sorted({k[0] for k in table}):
            for planner in ("OR", "NR"):
                points = sorted((multiplier(level), v) for (l, p, level), v in table.items()
                                if l == label and p == planner and multiplier(level) is not None)
                if not points:
                    continue
                xs = [m for m, _ in points]
                ys = [100 * v[index] / v[0] for _, v in points]
                bounds = [wilson(v[index], v[0]) for _, v in points]
                errs = [[y - b[0] for y, b in zip(ys, bounds)], [b[1] - y for y, b in zip(ys, bounds)]]
                style = "-" if planner == "OR" else "--"
                axis.errorbar(xs, ys, yerr=errs, marker="o", linestyle=style, capsize=3,
                              label=f"{planner}, {label}")
        axis.set_title(title)
        axis.set_xlabel("noise, times the low level's (both worlds)")
        axis.set_ylim(-5, 105)
        axis.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=100)


if __name__ == "__main__":
    if len(sys.argv) < 3 or any("=" not in a for a in sys.argv[2:]):
        sys.exit(__doc__)
    main(sys.argv[1], [tuple(a.split("=", 1)) for a in sys.argv[2:]])
