#!/usr/bin/env python3
"""What the maps' reads cost each row, from bench runs with and without them (standard library only).

    scripts/shading_share.py WITH [WITH...] -- WITHOUT [WITHOUT...]

Each WITH is the folder of a `tmtechs bench` run (its results.json) at the scene's defaults, each
WITHOUT the same command with `--set settings.map_reads=false`, which draws every technique with
its own search and uv but without reading the colour, normal, specular and AO maps. Give them in
pairs run one after the other (WITH 1, WITHOUT 1, WITH 2, ...): the i-th of each list is a pair, and
every figure is the median over the pairs of the figure within one pair, since on a noisy machine
one run's times can stand 10 to 40% from another's.

For every set, view and technique (configuration) found in all the runs it prints the GPU ms with
the maps and without (medians), the maps' part (with minus without) and its share of the frame.
Where the runs hold normal mapping and POM 8-32 (min_layers 8, max_layers 32, no secant steps), it
adds `free search`: normal mapping's ms without the maps plus this row's maps' part, over POM's ms
with them. That is the frame of a technique whose final uv is this row's and whose search costs
nothing, as a share of POM 8-32's frame: where it is over 1, no search that gives this row's uv can
be as fast as POM on this device, whatever it costs itself (docs/techniques.md, "What a frame
costs").
"""
import json
import os
import statistics
import sys


def load(folder):
    with open(os.path.join(folder, "results.json")) as f:
        report = json.load(f)
    if "map_reads" not in report:
        sys.exit(f"{folder}: results.json has no map_reads field (a bench from before it)")
    return report


def rows(report):
    out = {}
    for r in report["results"]:
        cfg = (r["technique"], tuple(sorted(r["settings"].items())))
        out[(r["textures"], r["view_deg"], cfg)] = r
    return out


def label(cfg):
    technique, settings = cfg
    if not settings:
        return technique
    return technique + " " + " ".join(f"{k}={v:g}" for k, v in settings)


POM_8_32 = ("pom", (("max_layers", 32.0), ("min_layers", 8.0)))
NORMAL = ("normal", ())


def main(argv):
    if "--" not in argv:
        sys.exit(__doc__)
    cut = argv.index("--")
    with_maps, without = argv[:cut], argv[cut + 1:]
    if not with_maps or len(with_maps) != len(without):
        sys.exit("give as many WITHOUT runs as WITH runs, in pairs")
    pairs = []
    for a, b in zip(with_maps, without):
        ra, rb = load(a), load(b)
        if not ra["map_reads"] or rb["map_reads"]:
            sys.exit(f"{a} must be a run with the maps and {b} one without (settings.map_reads)")
        pairs.append((rows(ra), rows(rb)))
    keys = sorted(set.intersection(*(set(a) & set(b) for a, b in pairs)))

    def ms(table, key):
        return table[key]["gpu_ms"]["median"]

    print("| set | view | technique | ms with the maps | without | the maps' part | share | free search / POM 8-32 |")
    print("|---|---|---|---|---|---|---|---|")
    for key in keys:
        textures, view, cfg = key
        with_ms = [ms(a, key) for a, _ in pairs]
        without_ms = [ms(b, key) for _, b in pairs]
        part = [x - y for x, y in zip(with_ms, without_ms)]
        share = [p / x for p, x in zip(part, with_ms)]
        normal, pom = (textures, view, NORMAL), (textures, view, POM_8_32)
        free = "-"
        if all(normal in b and pom in a for a, b in pairs):
            ratios = [(ms(b, normal) + p) / ms(a, pom) for (a, b), p in zip(pairs, part)]
            each = ", ".join(f"{x:.2f}" for x in ratios)
            free = f"x{statistics.median(ratios):.2f} ({each})"
        print(
            f"| {textures} | {view:g} | {label(cfg)} | {statistics.median(with_ms):.3f} | "
            f"{statistics.median(without_ms):.3f} | {statistics.median(part):.3f} | "
            f"{statistics.median(share):.0%} | {free} |"
        )


if __name__ == "__main__":
    main(sys.argv[1:])
