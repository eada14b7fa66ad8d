#!/usr/bin/python3
"""Plots the speed benchmark: ms per F + grad F evaluation against triangles, log-log, for each clipping path.

usage: /usr/bin/python3 tools/plot_performance.py BENCH.json [-o docs/performance.png]

BENCH.json is written by `graphcvt-bench-speed --json BENCH.json`. Prints, per path, the growth exponent: the
least-squares slope of log(ms) against log(triangles), time ~ triangles^slope. The scale series (one character
subdivided 2 to 5 times, same skeleton and samples) gives the exponent proper; the slope over all cases, which
mixes characters and skeletons, is printed beside it.
"""
import argparse
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

# (JSON field, legend, marker, colour)
PATHS = (("reference_ms", "reference (whole-soup clipping, paper 4.2)", "o", "tab:red"),
         ("pipeline_ms", "per-triangle pipeline", "^", "tab:green"),
         ("local_ms", "local (cells touch only nearby triangles)", "D", "tab:purple"),
         ("fast_ms", "fast (library default)", "s", "tab:blue"))


def growth_exponent(triangles, ms):
    """Slope and intercept of log10(ms) = slope log10(triangles) + intercept, least squares."""
    slope, intercept = np.polyfit(np.log10(triangles), np.log10(ms), 1)
    return slope, intercept


def points(rows, key):
    """(triangles, ms) arrays of the rows where `key` was measured."""
    pairs = [(row["triangles"], row[key]) for row in rows if row.get(key) is not None]
    return tuple(np.array(values, dtype=float) for values in zip(*pairs)) if pairs else (np.array([]), np.array([]))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bench_json")
    parser.add_argument("-o", "--output", default=os.path.join(here, "..", "docs", "performance.png"))
    args = parser.parse_args()

    with open(args.bench_json) as f:
        document = json.load(f)
    rows = sorted(document["rows"], key=lambda row: row["triangles"])
    scale = [row for row in rows if row.get("group") == "scale"]
    table5 = [row for row in rows if row.get("group") != "scale"]

    fig, ax = plt.subplots(figsize=(8, 6.5), dpi=110)
    for key, label, marker, colour in PATHS:
        all_t, all_ms = points(rows, key)
        if not len(all_t):
            continue
        scale_t, scale_ms = points(scale, key)
        table_t, table_ms = points(table5, key)
        exponent = ""
        if len(scale_t) >= 2:
            slope, intercept = growth_exponent(scale_t, scale_ms)
            exponent = f", scale series ~ T^{slope:.2f}"
            line = np.geomspace(scale_t.min(), scale_t.max(), 20)
            ax.plot(line, 10 ** (intercept + slope * np.log10(line)), ":", color=colour, linewidth=1)
            print(f"{key[:-3]}: growth exponent {slope:.3f} on the scale series "
                  f"({len(scale_t)} cases, {int(scale_t.min())}-{int(scale_t.max())} triangles)")
        if len(all_t) >= 2:
            slope_all, _ = growth_exponent(all_t, all_ms)
            print(f"{key[:-3]}: slope {slope_all:.3f} over all {len(all_t)} cases "
                  f"({int(all_t.min())}-{int(all_t.max())} triangles)")
        ax.plot(scale_t, scale_ms, marker + "-", color=colour, label=label + exponent)
        ax.plot(table_t, table_ms, marker, color=colour, markerfacecolor="none",
                label=(label.split(" (")[0] + ": Table 5 sizes") if len(table_t) else None)

    for row in rows:
        if row.get("fast_ms") is not None:
            ax.annotate(row["case"], (row["triangles"], row["fast_ms"]), textcoords="offset points",
                        xytext=(4, -11), fontsize=6.5, color="tab:blue")
    ax.plot([16000], [5], "k*", markersize=9, label="target: 5 ms at 16k triangles (100 samples)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("triangles")
    ax.set_ylabel("ms per F + grad F evaluation (median, 1 thread)")
    machine = document.get("machine", {})
    ax.set_title(f"graphcvt clipping cost, {machine.get('cpu', '?')} ({machine.get('hardware_threads', '?')} vCPU), "
                 "single thread", fontsize=9)
    ax.grid(True, which="both", linewidth=0.3)
    fig.legend(*ax.get_legend_handles_labels(), loc="lower center", ncol=2, fontsize=7, frameon=False)
    fig.tight_layout(rect=(0, 0.14, 1, 1))
    fig.savefig(args.output)
    print(f"wrote {os.path.normpath(args.output)}")


if __name__ == "__main__":
    main()
