#!/usr/bin/env python3
"""Compare configurations over several `postfx-bench --methods ...` runs of the
same configurations: per scene, each configuration's RMSE (from the first run;
it does not depend on timing) and the median over runs of its AO time divided
by the baseline's in the same run (with the spread), at the error size
(512x384) and at every other timed size. Prints a Markdown table; with
--chart PNG also draws RMSE against the time ratio, one panel per scene (needs
matplotlib; docs tooling only, nothing in the build uses it). Usage:

compare_runs.py RUN_DIR... [--baseline "Horizon High"] [--chart PNG]
"""
import csv
import math
import statistics
import sys


def load(directory):
    rows = {}
    for r in csv.DictReader(open(f"{directory}/results.csv")):
        name = f"{r['method']} {r['preset']}"
        rmse = float(r["rmse"]) if r["rmse"] not in ("", "nan") else math.nan
        limit = float(r["screen_limit_rmse"]) if r["screen_limit_rmse"] not in ("", "nan") else math.nan
        rows[(r["scene"], name, int(r["width"]), int(r["height"]))] = (
            float(r["ao_ms_median"]), rmse, limit)
    return rows


def main(argv):
    baseline, chart, runs = "Horizon High", None, []
    i = 0
    while i < len(argv):
        if argv[i] == "--baseline" and i + 1 < len(argv):
            baseline = argv[i + 1]
            i += 2
        elif argv[i] == "--chart" and i + 1 < len(argv):
            chart = argv[i + 1]
            i += 2
        else:
            runs.append(argv[i])
            i += 1
    if not runs:
        print(__doc__)
        return 2
    data = [load(run) for run in runs]
    keys = [k for k in data[0] if all(k in d for d in data)]
    order = ["default", "bunny", "horse", "human", "boxes"]
    scenes = sorted({k[0] for k in keys}, key=lambda s: order.index(s) if s in order else 99)
    names = list(dict.fromkeys(k[1] for k in keys))
    print(f"| scene | size | configuration | RMSE | screen_limit_rmse | AO ms (median) | "
          f"time / {baseline} (median, min-max of {len(runs)} runs) |")
    print("|---|---|---|---|---|---|---|")
    points = {}
    for scene in scenes:
        sizes = sorted({(k[2], k[3]) for k in keys if k[0] == scene})
        for size in sizes:
            base = (scene, baseline) + size
            if base not in data[0]:
                continue
            for name in names:
                key = (scene, name) + size
                if key not in data[0]:
                    continue
                ratios = [d[key][0] / d[base][0] for d in data]
                ms = statistics.median(d[key][0] for d in data)
                rmse, limit = data[0][key][1], data[0][key][2]
                rmse_text = "" if math.isnan(rmse) else f"{rmse:.4f}"
                limit_text = "" if math.isnan(limit) else f"{limit:.4f}"
                print(f"| {scene} | {size[0]}x{size[1]} | {name} | {rmse_text} | {limit_text} | "
                      f"{ms:.1f} | {statistics.median(ratios):.2f}x "
                      f"({min(ratios):.2f}-{max(ratios):.2f}) |")
                if not math.isnan(rmse):
                    points.setdefault(scene, []).append((name, statistics.median(ratios), rmse))
    if chart:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, len(points), figsize=(4 * len(points), 3.8), squeeze=False)
        for ax, (scene, items) in zip(axes[0], points.items()):
            for name, ratio, rmse in items:
                ax.plot(ratio, rmse, "o", label=name)
                ax.annotate(name.replace("Horizon ", ""), (ratio, rmse), fontsize=7,
                            xytext=(4, 3), textcoords="offset points")
            ax.set_title(f"{scene} (512x384)")
            ax.set_xlabel(f"AO time / {baseline}")
            ax.set_ylabel("RMSE vs ray-traced reference")
            ax.grid(True, alpha=0.3)
        fig.tight_layout()
        fig.savefig(chart, dpi=100)
        print(f"\nwrote {chart}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
