#!/usr/bin/env python3
"""Merges the CSVs of a study's shards (experiment --shard i/N) into one:
one header, every run once, in the order scene, level, planner.

    scripts/merge_shards.py OUT.csv SHARD.csv [SHARD.csv ...]

Exits 1, naming the file, if the shards' headers differ or one run has two
different rows. The experiment tool reads the result as any study
(--summary-only; scripts/plot_results.py).
"""
import csv
import sys


def main(out, shards):
    header, runs = None, {}
    for path in shards:
        with open(path, newline="") as f:
            reader = csv.reader(f)
            this = next(reader, None)
            if this is None:
                continue  # a shard with no run yet
            if header is None:
                header = this
            elif this != header:
                sys.exit(f"merge_shards.py: {path}: its header differs from the first shard's")
            for row in reader:
                if not row or row == header:
                    continue
                if len(row) != len(header):
                    continue  # cut off by a stop mid-write; the experiment runs it again
                key = tuple(row[:3])
                if key in runs and runs[key] != row:
                    sys.exit(f"merge_shards.py: {path}: run {','.join(key)} has two different rows")
                runs[key] = row
    if header is None:
        sys.exit("merge_shards.py: no shard has a header")
    with open(out, "w", newline="") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(header)
        for key in sorted(runs, key=lambda k: (int(k[0]), k[1], k[2])):
            writer.writerow(runs[key])
    print(f"merge_shards.py: {len(runs)} runs from {len(shards)} shards into {out}")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2:])
