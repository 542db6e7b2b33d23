#!/usr/bin/env python3
"""Draws the paper's Fig. 4a-d from a results CSV of the experiment tool:
success rate, the share of runs whose closed gripper held the target (ours), mean re-plans, median execution cost of the successes (log
scale) and mean elapsed time of the successes, per uncertainty level and
planner, with 95% confidence intervals of the means. The elapsed time is
drawn in both accountings: as the study charged planning, and with every
call waited for after the initial plan taken at the paper's mean time (28 s
a plan, 0.4 s an update; the column elapsed_papers_s, in studies from
48351bc on).

    /usr/bin/python3 scripts/plot_results.py docs/results/results.csv docs/results/fig4.png
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PAPERS_LEVELS = {"none": 0.0, "low": 1.0, "medium": 2.0, "high": 3.0}


def level_order(name):
    """Less noise first, as the experiment's summary orders levels
    (uncertainty.h): the reading, then the planning and Eq. 3 multipliers."""
    variance = name.startswith("var-")
    rest = name[4:] if variance else name
    if rest in PAPERS_LEVELS:
        planning = execution = PAPERS_LEVELS[rest]
    elif rest.startswith("x"):
        planning = execution = float(rest[1:])
    else:  # pMeN
        planning, execution = (float(v) for v in rest[1:].split("e"))
    return (variance, planning, execution, name)


def mean_ci(values):
    n = len(values)
    if n == 0:
        return float("nan"), 0.0
    mean = sum(values) / n
    if n == 1:
        return mean, 0.0
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    return mean, 1.96 * sd / math.sqrt(n)


def median(values):
    values = sorted(values)
    return values[len(values) // 2] if values else float("nan")


def main(path, out):
    rows = list(csv.DictReader(open(path)))
    planners = sorted({r["planner"] for r in rows}, reverse=True)  # OR first
    levels = sorted({r["level"] for r in rows}, key=level_order)
    papers = [r for r in rows if r.get("elapsed_papers_s", "nan") not in ("", "nan")]
    panels = [
        ("(a) success rate [%]", lambda rs: ([100.0 * sum(r["success"] == "1" for r in rs) / len(rs)], False)),
        # Ours beside the paper's success: the closed gripper held the target.
        ("(a') grasped: held when closed [% of runs]", lambda rs: ([100.0 * sum(r["grasped"] == "1" for r in rs) / len(rs)], False)),
        ("(b) re-plans", lambda rs: ([float(r["replans"]) for r in rs], True)),
        # The median: the edge term (up to e^100 per step) makes the mean meaningless.
        ("(c) median execution cost (successes)", lambda rs: ([median([float(r["execution_cost"]) for r in rs if r["success"] == "1"])], False)),
        ("(d) elapsed time [s] (successes)", lambda rs: ([float(r["elapsed_s"]) for r in rs if r["success"] == "1"], True)),
    ]
    if papers:
        panels.append(("(d') elapsed, the paper's planning times [s]",
                       lambda rs: ([float(r["elapsed_papers_s"]) for r in rs if r["success"] == "1"], True)))
    fig, axes = plt.subplots(1, len(panels), figsize=(4 * len(panels), 3.6))
    for axis, (title, values_of) in zip(axes, panels):
        for offset, planner in enumerate(planners):
            xs, ys, errs = [], [], []
            for i, level in enumerate(levels):
                rs = [r for r in rows if r["planner"] == planner and r["level"] == level]
                if not rs:
                    continue
                values, with_ci = values_of(rs)
                mean, ci = mean_ci(values) if with_ci else (values[0], 0.0)
                xs.append(i + (offset - 0.5) * 0.1)
                ys.append(mean)
                errs.append(ci)
            axis.errorbar(xs, ys, yerr=errs, marker="o", capsize=3, label=planner)
        axis.set_title(title)
        axis.set_xticks(range(len(levels)))
        axis.set_xticklabels(levels, rotation=30 if len(levels) > 4 else 0)
        if "cost" in title:
            axis.set_yscale("log")
        axis.grid(alpha=0.3)
    axes[0].legend()
    counts = {p: sum(r["planner"] == p for r in rows) for p in planners}
    fig.suptitle("grasp_in_clutter simulation study: " + ", ".join(f"{p} {n} runs" for p, n in counts.items()))
    fig.tight_layout()
    fig.savefig(out, dpi=100)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
