#!/usr/bin/env python3
"""The exact searches against POM 8-32 per set and view, from one `tmtechs bench --without-maps`
run over several sets (a folder per set, each with its results.csv).

Usage: scripts/exact_table.py RUN [TECHNIQUE]   (TECHNIQUE: packed-maxmip unless given)

Per set and view: POM's and maxmip's and TECHNIQUE's GPU ms (the median) and its ratio to POM's,
the same without the maps' reads, the mean height reads per pixel, and TECHNIQUE's texel error
(mean, and the share of pixels over one texel) against the exact oracle; then how many set-views
meet each of the exact search's targets: exact (mean at most 0.02 texel, at most 0.05% of pixels
over one texel), GPU time at most POM's (and at most 1.2 times it), without the maps at most
POM's, mean reads at most POM's. The maps' columns say what reading the colour and normal maps at
each technique's hits costs, and the count after the targets how many set-views even a search that
cost nothing would leave above POM's time (the paragraph after the table says how). The error here
is against the exact hit of each pixel's ray; tests/maxmip.rs holds the exact searches to the
target against the exact search from their own start (docs/techniques.md, maxmip).
"""
import csv
import glob
import os
import sys


def main():
    run = sys.argv[1]
    technique = sys.argv[2] if len(sys.argv) > 2 else "packed-maxmip"
    rows = {}
    for path in sorted(glob.glob(os.path.join(run, "*", "results.csv"))):
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                rows[(r["textures"], float(r["view_deg"]), r["technique"])] = r
    sets = sorted({k[0] for k in rows})
    views = sorted({k[1] for k in rows})
    num = lambda r, k: float(r[k]) if r and r.get(k) not in (None, "") else float("nan")
    print(f"| set | view | POM ms | maxmip ms | {technique} ms | x POM | without maps: POM ms | "
          f"maxmip ms | {technique} ms | x POM | maps: POM ms | maxmip ms | {technique} ms | "
          f"free search x POM | reads: POM | maxmip | {technique} | texel error mean | > 1 texel |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    count = {"n": 0, "exact": 0, "time": 0, "time12": 0, "bare": 0, "reads": 0, "floor": 0}
    maps = lambda r: num(r, "gpu_ms_median") - num(r, "gpu_ms_without_maps_median")
    for s in sets:
        for v in views:
            pom, mm, new, normal = (rows.get((s, v, t)) for t in
                                    ("pom", "maxmip", technique, "normal"))
            if not (pom and new):
                continue
            ratio = num(new, "gpu_ms_median") / num(pom, "gpu_ms_median")
            bare = num(new, "gpu_ms_without_maps_median") / num(pom, "gpu_ms_without_maps_median")
            floor = (num(normal, "gpu_ms_without_maps_median") + maps(new)) / num(pom, "gpu_ms_median")
            error, over = num(new, "texel_error_mean"), num(new, "over_1_texel")
            count["n"] += 1
            count["floor"] += floor > 1.0
            count["exact"] += error <= 0.02 and over <= 0.0005
            count["time"] += ratio <= 1.0
            count["time12"] += ratio <= 1.2
            count["bare"] += bare <= 1.0
            count["reads"] += num(new, "samples_mean") <= num(pom, "samples_mean")
            print(f"| {s} | {v:g} | {num(pom, 'gpu_ms_median'):.3f} | {num(mm, 'gpu_ms_median'):.3f} | "
                  f"{num(new, 'gpu_ms_median'):.3f} | {ratio:.2f} | "
                  f"{num(pom, 'gpu_ms_without_maps_median'):.3f} | "
                  f"{num(mm, 'gpu_ms_without_maps_median'):.3f} | "
                  f"{num(new, 'gpu_ms_without_maps_median'):.3f} | {bare:.2f} | "
                  f"{maps(pom):.3f} | {maps(mm):.3f} | {maps(new):.3f} | {floor:.2f} | "
                  f"{num(pom, 'samples_mean'):.1f} | {num(mm, 'samples_mean'):.1f} | "
                  f"{num(new, 'samples_mean'):.1f} | {error:.4f} | {100 * over:.3f}% |")
    n = count["n"]
    print()
    print(f"Of {n} set-views, {technique}: exact against the exact hit at {count['exact']}; "
          f"GPU time at most POM's at {count['time']} (at most 1.2 times at {count['time12']}); "
          f"without the maps at most POM's at {count['bare']}; mean height reads at most POM's at "
          f"{count['reads']}. A search that cost nothing would leave it above POM's time at "
          f"{count['floor']}: there its maps' reads alone cost more than POM's "
          f"whole frame less normal mapping's without the maps.")
    print()
    print(f"A maps column is a technique's GPU ms with the colour and normal maps' reads less its ms "
          f"without them, from the same rounds (maxmip's hits are {technique}'s, found by another "
          f"walk). Free search is normal mapping's ms without the maps plus {technique}'s maps' "
          f"reads, over POM's ms: {technique}'s time with a search that cost nothing; above 1, no "
          f"search reaching its hits meets POM's time there.")


if __name__ == "__main__":
    main()
