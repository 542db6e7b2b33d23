#!/usr/bin/env python3
"""OR's mean elapsed time of successes against NR's, with how sure it is.

    scripts/elapsed_gap.py STUDY.csv [STUDY.csv ...] [--or RUNS.csv] [--levels medium,high] [--resamples N] [--bound]

Per level: the issue's measure, the mean elapsed time of each planner's
successes and their difference, with a 95% bootstrap interval (successes
resampled per planner); then the same difference paired on the scenes
both planners succeed in (scenes resampled), its median, and in how many
of them OR is faster or slower by more than 0.1 s. With --or, OR's runs
come from RUNS.csv (a lever's runs of the same scenes) and NR's from
STUDY.csv. Several study files are read as one study (scenes 0-99 and
100-199: their scene seeds differ). With --bound, OR's elapsed time on each
scene both succeed in is taken as the smaller of OR's and NR's: the best
any change to OR's slower runs could do, its faster runs and its own
successes kept. A fixed seed: the same files give the same intervals.
"""
import argparse
import csv
import random
import statistics


def runs(paths, planner, level):
    found = {}
    for path in paths:
        with open(path) as f:
            found.update({r["scene_seed"]: r for r in csv.DictReader(f)
                          if r["planner"] == planner and r["level"] == level})
    return found


def interval(values, rng, resamples):
    """The 2.5th and 97.5th percentiles of the bootstrap means of `values`."""
    means = sorted(statistics.mean(rng.choices(values, k=len(values))) for _ in range(resamples))
    return means[int(0.025 * resamples)], means[int(0.975 * resamples) - 1]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("study", nargs="+")
    p.add_argument("--or", dest="or_runs", help="OR's runs from this file instead")
    p.add_argument("--levels", default="medium,high")
    p.add_argument("--resamples", type=int, default=4000)
    p.add_argument("--bound", action="store_true", help="OR no slower than NR on any scene both succeed in")
    a = p.parse_args()
    rng = random.Random(1)
    print("| level | OR successes | NR successes | OR mean s | NR mean s | OR - NR s (95%) "
          "| both succeed | paired mean s (95%) | paired median s | OR faster | OR slower |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for level in a.levels.split(","):
        orr = runs([a.or_runs] if a.or_runs else a.study, "OR", level)
        nr = runs(a.study, "NR", level)
        ok = lambda rs: {s: float(r["elapsed_s"]) for s, r in rs.items() if r["success"] == "1"}
        o, n = ok(orr), ok(nr)
        if a.bound:
            o = {s: min(t, n[s]) if s in n else t for s, t in o.items()}
        if not o or not n:
            print("| %s | %d | %d | – | – | – | – | – | – | – | – |" % (level, len(o), len(n)))
            continue
        lo_o, hi_o = interval(list(o.values()), rng, a.resamples)
        lo_n, hi_n = interval(list(n.values()), rng, a.resamples)
        # The difference of the two means: resample each planner's successes.
        diffs = sorted(statistics.mean(rng.choices(list(o.values()), k=len(o))) -
                       statistics.mean(rng.choices(list(n.values()), k=len(n))) for _ in range(a.resamples))
        gap = statistics.mean(o.values()) - statistics.mean(n.values())
        both = sorted(set(o) & set(n), key=int)
        paired = [o[s] - n[s] for s in both]
        plo, phi = interval(paired, rng, a.resamples)
        print("| %s | %d | %d | %.2f | %.2f | %+.2f [%+.2f, %+.2f] | %d | %+.2f [%+.2f, %+.2f] | %+.2f | %d | %d |" % (
            level, len(o), len(n), statistics.mean(o.values()), statistics.mean(n.values()), gap,
            diffs[int(0.025 * a.resamples)], diffs[int(0.975 * a.resamples) - 1], len(both),
            statistics.mean(paired), plo, phi, statistics.median(paired),
            sum(d < -0.1 for d in paired), sum(d > 0.1 for d in paired)))


if __name__ == "__main__":
    main()
