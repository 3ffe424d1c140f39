#!/usr/bin/env python3
"""Compares the choices of two tuning files of the same material (`tmtechs tune` twice), as
markdown: per band, what each run chose under the budget, and where they differ, whether each
run's 95% intervals of the two choices' times overlap (an overlap says that run's timing does not
tell them apart). A differing band whose intervals are apart in both runs is a contradiction.

Usage: scripts/compare_tunings.py FIRST.json SECOND.json BUDGET_TEXELS
"""
import json
import sys


def name(config):
    t = config["technique"]
    if t in ("steep-parallax", "relief", "pom"):
        return f"{t} {config['min_layers']}-{config['max_layers']} +{config['steps']}"
    return t


def choose(tuning, band, budget):
    """The choice rule of `Tuning::choose` (src/model/tuning.rs) for a mean-texel budget."""
    tie = 0.05
    meeting = [c for c in tuning["candidates"]
               if c["bands"][band]["pixels"] > 0 and c["bands"][band]["mean_texels"] <= budget]
    if not meeting:
        return None
    meeting.sort(key=lambda c: c["bands"][band]["gpu_ms"])
    high = meeting[0]["bands"][band]["gpu_ms"] * (1 + tie)
    tied = [c for c in meeting if c["bands"][band]["gpu_ms"] <= high]
    return min(tied, key=lambda c: c["bands"][band]["mean_texels"])


def measure(tuning, config, band):
    for c in tuning["candidates"]:
        if c["config"] == config:
            return c["bands"][band]
    return None


def apart(a, b):
    if not (a and b and a.get("gpu_ms_ci95") and b.get("gpu_ms_ci95")):
        return False
    (al, ah), (bl, bh) = a["gpu_ms_ci95"], b["gpu_ms_ci95"]
    return ah < bl or bh < al


def main(first_path, second_path, budget):
    first = json.load(open(first_path))["tunings"][0]
    second = json.load(open(second_path))["tunings"][0]
    print(f"Budget {budget:g} texel mean, {first['bands']} bands of {first['band_deg']:g} degrees.")
    print()
    print("| band | first chose | second chose | apart in |")
    print("|---|---|---|---|")
    differ = contradictions = 0
    for band in range(first["bands"]):
        a, b = choose(first, band, budget), choose(second, band, budget)
        if a is None or b is None:
            print(f"| {band} | {a and name(a['config'])} | {b and name(b['config'])} | |")
            continue
        where = ""
        if a["config"] != b["config"]:
            differ += 1
            in_first = apart(measure(first, a["config"], band), measure(first, b["config"], band))
            in_second = apart(measure(second, a["config"], band), measure(second, b["config"], band))
            contradictions += in_first and in_second
            where = ", ".join(n for n, x in (("first", in_first), ("second", in_second)) if x) or "neither"
        lo = band * first["band_deg"]
        print(f"| {lo:.0f}-{lo + first['band_deg']:.0f} deg | {name(a['config'])} | {name(b['config'])} | {where} |")
    print()
    print(f"Bands chosen differently: {differ} of {first['bands']}; of those, the two choices' "
          f"intervals apart in both runs (a contradiction): {contradictions}.")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__.strip().splitlines()[-1])
    main(sys.argv[1], sys.argv[2], float(sys.argv[3]))
