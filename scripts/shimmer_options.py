#!/usr/bin/env python3
"""The shimmer options table of docs/results/shimmer.md: for each run DIR/PATH-OPTION/ (one
`tmtechs bench --path PATH` of POM and steep parallax with one option), each technique's temporal
residual beside the same path's run without options (`as-is`).

Usage: scripts/shimmer_options.py DIR OPTION...   (OPTION names in the table's order, `as-is` first)
"""
import csv
import sys
from pathlib import Path


def rows(path):
    with open(path, newline="") as f:
        return {r["technique"]: r for r in csv.DictReader(f)}


def main():
    root, options = Path(sys.argv[1]), sys.argv[2:]
    paths = sorted({d.name.split("-", 1)[0] for d in root.iterdir()}, key=["orbit", "strafe", "dolly"].index)
    techniques = ["pom", "steep-parallax"]
    head = ["path", "option"]
    for t in techniques:
        head += [f"{t} residual mean", f"{t} p99", f"{t} visible", f"{t} RMSE"]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for path in paths:
        base = rows(root / f"{path}-{options[0]}" / "temporal.csv")
        for option in options:
            run = rows(root / f"{path}-{option}" / "temporal.csv")
            cells = [path, option]
            for t in techniques:
                r, b = run[t], base[t]
                mean, base_mean = float(r["residual_mean"]), float(b["residual_mean"])
                change = "" if option == options[0] else f" ({100 * (mean / base_mean - 1):+.1f}%)"
                cells += [
                    f"{mean:.5f}{change}",
                    f"{float(r['residual_p99']):.4f}",
                    f"{100 * float(r['residual_visible']):.2f}%",
                    f"{float(r['rmse']):.4f}",
                ]
            print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
