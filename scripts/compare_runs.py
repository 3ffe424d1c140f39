#!/usr/bin/env python3
"""Compares the rankings of two `tmtechs bench` runs of the same rows (their results.json), as
markdown: per view, every pair of rows (techniques with their settings and texture set) that the
two runs order differently, and whether each run's two intervals of the ratio to the baseline
overlap (an overlap says that run does not tell the pair apart). A pair whose intervals are apart
in both runs and ordered differently is a contradiction between the runs.

Usage: scripts/compare_runs.py FIRST_OUT SECOND_OUT
"""
import itertools
import json
import sys


def rows(out):
    """Each row's (view, name) -> (median, low, high) of its ratio (or milliseconds without one)."""
    with open(f"{out}/results.json") as f:
        run = json.load(f)
    table = {}
    for r in run["results"]:
        stats = r.get("gpu_ratio") or r["gpu_ms"]
        low, high = stats["median_ci95"] or (stats["median"], stats["median"])
        value = lambda v: f"{v:g}" if isinstance(v, float) else str(v)
        settings = "".join(f" {k}={value(v)}" for k, v in sorted(r["settings"].items()))
        name = f"{r['technique']}{settings} ({r['textures']})"
        table[(r["view"], name)] = (stats["median"], low, high)
    return run, table


def apart(a, b):
    return a[2] < b[1] or b[2] < a[1]


def main(first_out, second_out):
    first_run, first = rows(first_out)
    second_run, second = rows(second_out)
    keys = sorted(set(first) & set(second))
    flips = []
    for a, b in itertools.combinations(keys, 2):
        if a[0] != b[0] or (first[a][0] < first[b][0]) == (second[a][0] < second[b][0]):
            continue
        flips.append((a, b, apart(first[a], first[b]), apart(second[a], second[b])))
    pairs = sum(1 for a, b in itertools.combinations(keys, 2) if a[0] == b[0])
    contradictions = [f for f in flips if f[2] and f[3]]
    moved = [k for k in keys if apart(first[k], second[k])]
    for name, run in (("first", first_run), ("second", second_run)):
        r = run["rounds"]
        print(f"- {name}: `{run['command']}`, {r['converged_rows']} of {r['rows']} rows converged "
              f"in {r['rounds']} rounds, {r['seconds']:.1f} s")
    print()
    print(f"{len(keys)} rows in both runs, {pairs} pairs of rows at the same view. "
          f"Ordered differently: {len(flips)} pairs; of those, intervals apart in one run: "
          f"{sum(1 for f in flips if f[2] != f[3])}, in both runs (a contradiction): "
          f"{len(contradictions)}. Rows whose two runs' intervals are apart: {len(moved)}.")
    if flips:
        print()
        print("| view | row | first | second | row | first | second | apart in |")
        print("|---|---|---|---|---|---|---|---|")
        for a, b, in_first, in_second in flips:
            where = ", ".join(n for n, x in (("first", in_first), ("second", in_second)) if x)
            cell = lambda t: f"{t[0]:.3f} [{t[1]:.3f}, {t[2]:.3f}]"
            print(f"| {a[0]} | {a[1]} | {cell(first[a])} | {cell(second[a])} | {b[1]} | "
                  f"{cell(first[b])} | {cell(second[b])} | {where or 'neither'} |")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__.strip().splitlines()[-1])
    main(sys.argv[1], sys.argv[2])
