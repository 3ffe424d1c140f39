#!/usr/bin/env python3
"""How well the read counts explain a technique's time: fits, per technique, the GPU ms over
normal mapping's at the same set and view to

    extra_ms = a * covered / 10^4 + b * covered * reads / 10^4

by least squares, for reads = the mean per pixel (samples_per_pixel.mean) and the lockstep counts
(lockstep_8, lockstep_32: the most reads in each pixel's 4x2 or 8x4 block), and prints R^2, a (ms
per 10^4 covered pixels: the cost that does not grow with the reads) and b (ms per 10^4 pixel
reads). `covered` is the pixels showing the surface (compared_pixels), so the views' different
coverage is in the model. The run must have `normal` in its --techniques. Standard library only.

usage: scripts/cost_fit.py OUT_DIR   (the folder of a `tmtechs bench` run's results.json)
"""

import json
import sys


def family(r):
    """maxmip's cell walk (maxmip_levels 1, its own permutation) apart from its hierarchy walk."""
    if r["technique"] == "maxmip" and r["settings"].get("maxmip_levels") == 1.0:
        return "maxmip cells"
    return r["technique"]


def fit(rows, count):
    """Least squares of y = a x1 + b x2, no intercept; returns (a, b, r2)."""
    xs = [(r["covered"], r["covered"] * r["cost"][count]) for r in rows]
    ys = [r["extra"] for r in rows]
    s11 = sum(x1 * x1 for x1, _ in xs)
    s12 = sum(x1 * x2 for x1, x2 in xs)
    s22 = sum(x2 * x2 for _, x2 in xs)
    s1y = sum(x1 * y for (x1, _), y in zip(xs, ys))
    s2y = sum(x2 * y for (_, x2), y in zip(xs, ys))
    det = s11 * s22 - s12 * s12
    if det == 0:
        return float("nan"), float("nan"), float("nan")
    a = (s1y * s22 - s2y * s12) / det
    b = (s2y * s11 - s1y * s12) / det
    mean = sum(ys) / len(ys)
    total = sum((y - mean) ** 2 for y in ys)
    residual = sum((y - a * x1 - b * x2) ** 2 for (x1, x2), y in zip(xs, ys))
    return a, b, 1 - residual / total if total > 0 else float("nan")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    results = json.load(open(f"{sys.argv[1]}/results.json"))["results"]
    normal = {
        (r["textures"], r["view_deg"]): r["gpu_ms"]["median"]
        for r in results
        if r["technique"] == "normal"
    }
    if not normal:
        sys.exit("the run has no `normal` rows to subtract: add normal to --techniques")
    rows = {}
    for r in results:
        key = (r["textures"], r["view_deg"])
        if r["technique"] == "normal" or key not in normal or r["compared_pixels"] == 0:
            continue
        rows.setdefault(family(r), []).append(
            {
                "extra": r["gpu_ms"]["median"] - normal[key],
                "covered": r["compared_pixels"] / 1e4,
                "cost": r["samples_per_pixel"],
            }
        )
    print("technique      rows  reads        R^2   a (ms/10^4 px)  b (ms/10^4 reads)")
    for name in sorted(rows):
        for count in ["mean", "lockstep_8", "lockstep_32"]:
            a, b, r2 = fit(rows[name], count)
            print(f"{name:14} {len(rows[name]):4}  {count:11} {r2:5.3f}  {a:14.3f}  {b:17.4f}")


main()
