#!/usr/bin/env python3
"""The quarter-of-POM table of docs/techniques.md from one or more bench runs (standard library only).

    scripts/pareto_table.py OUT [OUT...]

Each OUT is the folder of a `tmtechs bench --sweep` run (its results.json). For every set and view
it takes POM 8-32 (the thesis' default: min_layers 8, max_layers 32, no secant steps) and, among the
rows of the new techniques (cone, maxmip, and POM with secant steps), those whose
mean texel error is at most a quarter of POM's in every run. Of those it names the one with the
least time, as the median over the runs of its GPU ms divided by POM 8-32's in the same run (a run's
own ratio is what a comparison on a noisy machine can trust; the median of three keeps one slow
stretch from deciding). "met" is that median ratio <= 1. Rows that did not converge count as they
are; the table says how many there were.

Prints a Markdown table: POM's ms, mean reads and lockstep-8 reads and error (first run); the
cheapest configuration, its ratio per run and median, its reads and error.
"""
import json
import os
import statistics
import sys

NEW = {"cone", "maxmip"}


def key(row):
    """A row's configuration, without its set and view."""
    return (row["technique"], tuple(sorted(row["settings"].items())))


def label(cfg):
    technique, settings = cfg
    s = dict(settings)
    if technique == "maxmip":
        levels = int(s.get("maxmip_levels", 16))
        visits = int(s.get("maxmip_iterations", 2048))
        if levels == 1:
            return f"cell walk {visits}"
        if levels >= 16:
            return f"maxmip {visits}"
        return f"maxmip {levels} levels {visits}"
    if technique == "cone":
        text = f"cone {int(s.get('cone_steps', 16))}"
        if s.get("cone_layers", 0) > 0:
            text += f" floored at {int(s['cone_layers'])} layers"
        if s.get("secant_steps", 0) > 0:
            return text + f" + {int(s['secant_steps'])} secant"
        return text + f" + {int(s.get('binary_steps', 5))} binary"
    layers = f"{int(s.get('min_layers', 8))}-{int(s.get('max_layers', 32))}"
    if s.get("layer_texels", 0) > 0:
        layers = f"{s['layer_texels']:g} texels/layer"
    text = f"{technique} {layers}"
    if s.get("secant_steps", 0) > 0:
        text += f" + {int(s['secant_steps'])} secant"
    return text


def is_new(cfg):
    technique, settings = cfg
    return technique in NEW or dict(settings).get("secant_steps", 0) > 0


def is_pom_8_32(cfg):
    technique, settings = cfg
    s = dict(settings)
    return (technique == "pom" and s.get("min_layers") == 8 and s.get("max_layers") == 32
            and s.get("secant_steps", 0) == 0 and s.get("layer_texels", 0) == 0)


def load(folder):
    with open(os.path.join(folder, "results.json")) as f:
        report = json.load(f)
    rows = {}
    for row in report["results"]:
        if row["error"] != "uv_oracle":
            continue
        rows[(row["textures"], row["view"], key(row))] = row
    return rows


def main(folders):
    runs = [load(f) for f in folders]
    places = sorted({(s, v) for s, v, _ in runs[0]},
                    key=lambda p: (p[0], float(p[1].rstrip("deg") or 0)))
    print("| set | view | POM 8-32: ms, reads, lockstep 8, error | cheapest at a quarter of its error "
          "| x POM (each run) | reads, lockstep 8, error | met |")
    print("|---|---|---|---|---|---|---|")
    met = 0
    unconverged = 0
    for textures, view in places:
        poms = []
        for run in runs:
            found = [r for (s, v, c), r in run.items() if s == textures and v == view and is_pom_8_32(c)]
            poms.append(found[0] if found else None)
        if any(p is None for p in poms):
            print(f"| {textures} | {view} | no POM 8-32 in every run | | | | |")
            continue
        best = None
        configs = {c for (s, v, c) in runs[0] if s == textures and v == view and is_new(c)}
        for cfg in configs:
            rows = [run.get((textures, view, cfg)) for run in runs]
            if any(r is None for r in rows):
                continue
            if any(r["uv_error_texels"]["mean"] > p["uv_error_texels"]["mean"] / 4 for r, p in zip(rows, poms)):
                continue
            ratios = [r["gpu_ms"]["median"] / p["gpu_ms"]["median"] for r, p in zip(rows, poms)]
            ratio = statistics.median(ratios)
            if best is None or ratio < best[0]:
                best = (ratio, ratios, cfg, rows[0])
        pom = poms[0]
        pom_text = (f"{pom['gpu_ms']['median']:.3f}, {pom['samples_per_pixel']['mean']:.1f}, "
                    f"{pom['samples_per_pixel']['lockstep_8']:.1f}, {pom['uv_error_texels']['mean']:.4g}")
        if best is None:
            print(f"| {textures} | {view} | {pom_text} | none | | | no |")
            continue
        ratio, ratios, cfg, row = best
        unconverged += sum(1 for run in runs if not run[(textures, view, cfg)]["converged"])
        ok = ratio <= 1.0
        met += ok
        each = ", ".join(f"{r:.2f}" for r in ratios)
        cost = row["samples_per_pixel"]
        print(f"| {textures} | {view} | {pom_text} | {label(cfg)} | x{ratio:.2f} ({each}) "
              f"| {cost['mean']:.1f}, {cost['lockstep_8']:.1f}, {row['uv_error_texels']['mean']:.4g} "
              f"| {'yes' if ok else 'no'} |")
    print(f"\nmet at {met} of {len(places)} set-views; {unconverged} of the chosen rows did not converge "
          f"(over {len(runs)} runs)")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
