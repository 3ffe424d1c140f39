#!/usr/bin/env python3
"""What the maps' reads cost each row, from bench runs with and without them (standard library only).

    scripts/shading_share.py OUT [OUT...]
    scripts/shading_share.py WITH [WITH...] -- WITHOUT [WITHOUT...]

Each OUT is the folder of a `tmtechs bench --without-maps` run (its results.json), whose rows hold
both times: with the maps, and without them (`settings.map_reads` false, which draws every
technique with its own search and uv but without reading the colour, normal, specular and AO maps),
timed in the same interleaved rounds. Or, from separate runs: each WITH a run at the scene's
defaults, each WITHOUT the same command with `--set settings.map_reads=false`, given in pairs run
one after the other (the i-th of each list is a pair). Every figure is the median over the runs (or
pairs) of the figure within one, since on a noisy machine one run's times can stand 10 to 40% from
another's.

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


def times(report, field):
    """Row key -> the median GPU ms in `field` (gpu_ms or gpu_ms_without_maps)."""
    out = {}
    for r in report["results"]:
        cfg = (r["technique"], tuple(sorted(r["settings"].items())))
        if r.get(field) is not None:
            out[(r["textures"], r["view_deg"], cfg)] = r[field]["median"]
    return out


def label(cfg):
    technique, settings = cfg
    if not settings:
        return technique
    return technique + " " + " ".join(f"{k}={v:g}" for k, v in settings)


POM_8_32 = ("pom", (("max_layers", 32.0), ("min_layers", 8.0)))
NORMAL = ("normal", ())


def pairs_of(argv):
    """(with, without) time tables, one per run or pair of runs."""
    if not argv or argv[0] in ("-h", "--help"):
        sys.exit(__doc__)
    if "--" not in argv:
        pairs = []
        for folder in argv:
            report = load(folder)
            without = times(report, "gpu_ms_without_maps")
            if not report["map_reads"] or not without:
                sys.exit(f"{folder}: not a --without-maps run (give WITH... -- WITHOUT... for two)")
            pairs.append((times(report, "gpu_ms"), without))
        return pairs
    cut = argv.index("--")
    with_maps, without = argv[:cut], argv[cut + 1:]
    if not with_maps or len(with_maps) != len(without):
        sys.exit("give as many WITHOUT runs as WITH runs, in pairs")
    pairs = []
    for a, b in zip(with_maps, without):
        ra, rb = load(a), load(b)
        if not ra["map_reads"] or rb["map_reads"]:
            sys.exit(f"{a} must be a run with the maps and {b} one without (settings.map_reads)")
        pairs.append((times(ra, "gpu_ms"), times(rb, "gpu_ms")))
    return pairs


def main(argv):
    pairs = pairs_of(argv)
    keys = sorted(set.intersection(*(set(a) & set(b) for a, b in pairs)))

    def ms(table, key):
        return table[key]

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
