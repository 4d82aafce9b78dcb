#!/usr/bin/env python3
"""Turn postfx-bench's results.csv and effects.csv (and progressive.csv, from
--progressive-only) into the Markdown tables of docs/benchmarks/*.md:
python3 Examples/bench/summarize.py DIR"""
import csv
import math
import os
import sys


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def progressive(directory):
    rows = list(csv.DictReader(open(f"{directory}/progressive.csv")))
    scenes = sorted({r["scene"] for r in rows}, key=lambda s: (s != "default", s))
    frames = max(int(r["frame"]) for r in rows)
    shown = sorted({f for f in (1, 4, 16, frames) if f <= frames})
    print("### Progressive mode: error against frames averaged\n")
    print("| scene | method | blur | RMSE at " + " / ".join(str(f) for f in shown) +
          " frames | 16 vs 1 | 16 vs 1 frame with blur | noise at 1 / 16 | noise 16 vs 1 |")
    print("|---|---|---|---|---|---|---|---|")
    for scene in scenes:
        configs = []
        for r in rows:
            key = (r["method"], r["preset"], r["blur"])
            if r["scene"] == scene and key not in configs:
                configs.append(key)
        for method, preset, blur in configs:
            curve = {int(r["frame"]): r for r in rows if r["scene"] == scene and
                     (r["method"], r["preset"], r["blur"]) == (method, preset, blur)}
            blurred = {int(r["frame"]): r for r in rows if r["scene"] == scene and
                       (r["method"], r["preset"], r["blur"]) == (method, preset, "1")}
            last = min(16, frames)
            rmse = [number(curve[f]["rmse"]) for f in shown]
            noise = (number(curve[1]["noise"]), number(curve[last]["noise"]))
            print(f"| {scene} | {method} {preset} | {'on' if blur == '1' else 'off'} | " +
                  " / ".join(f"{v:.4f}" for v in rmse) +
                  f" | {number(curve[last]['rmse']) / rmse[0]:.2f}x"
                  f" | {number(curve[last]['rmse']) / number(blurred[1]['rmse']):.2f}x"
                  f" | {noise[0]:.4f} / {noise[1]:.4f} | {noise[1] / noise[0]:.2f}x |")


def main(directory):
    if os.path.exists(f"{directory}/progressive.csv"):
        progressive(directory)
    if not os.path.exists(f"{directory}/results.csv"):
        return
    rows = list(csv.DictReader(open(f"{directory}/results.csv")))
    error_rows = [r for r in rows if r["rmse"] not in ("nan", "")]
    scenes = sorted({r["scene"] for r in error_rows}, key=lambda s: (s != "default", s))
    width = error_rows[0]["width"]
    height = error_rows[0]["height"]
    yard = {s: next(r for r in error_rows if r["scene"] == s and r["preset"] == "k32") for s in scenes}

    print(f"### Time and error per scene ({width}x{height}; time = fenced median, ms)\n")
    print("| method | preset | " + " | ".join(f"{s}: ms / RMSE / SSIM" for s in scenes) +
          " | mean RMSE vs k32 | mean time vs k32 |")
    print("|---|---|" + "---|" * len(scenes) + "---|---|")
    configs = []
    for r in error_rows:
        key = (r["method"], r["preset"], r["params"])
        if key not in configs:
            configs.append(key)
    for method, preset, params in configs:
        cells, rmse_ratio, time_ratio = [], [], []
        for s in scenes:
            r = next((x for x in error_rows if x["scene"] == s and
                      (x["method"], x["preset"], x["params"]) == (method, preset, params)), None)
            if r is None:
                cells.append("-")
                continue
            t, e, q = number(r["ao_ms_median"]), number(r["rmse"]), number(r["ssim"])
            cells.append(f"{t:.1f} / {e:.3f} / {q:.2f}")
            rmse_ratio.append(e / number(yard[s]["rmse"]))
            time_ratio.append(t / number(yard[s]["ao_ms_median"]))
        label = preset + (" no blur" if "blur=0" in params else "")
        mean = lambda v: sum(v) / len(v) if v else math.nan
        print(f"| {method} | {label} | " + " | ".join(cells) +
              f" | {mean(rmse_ratio):.2f}x | {mean(time_ratio):.2f}x |")

    print("\n### AO time against resolution (scene 'default', fenced median, ms)\n")
    sizes = sorted({(int(r["width"]), int(r["height"])) for r in rows if r["scene"] == "default"})
    print("| method | preset | " + " | ".join(f"{w}x{h}" for w, h in sizes) + " |")
    print("|---|---|" + "---|" * len(sizes))
    for method, preset, params in configs + [("GBufferReadFloor", "-", "reads color+depth+normal once")]:
        cells = []
        for w, h in sizes:
            r = next((x for x in rows if x["scene"] == "default" and int(x["width"]) == w and
                      (x["method"], x["preset"], x["params"]) == (method, preset, params)), None)
            cells.append("-" if r is None else f"{number(r['ao_ms_median']):.1f}")
        label = preset + (" no blur" if "blur=0" in params else "")
        print(f"| {method} | {label} | " + " | ".join(cells) + " |")

    tri = [r for r in rows if r["scene"].startswith("sphere-")]
    if tri:
        print("\n### AO time against triangle count (fenced median, ms)\n")
        counts = sorted({int(r["triangles"]) for r in tri})
        names = []
        for r in tri:
            if (r["method"], r["preset"]) not in names:
                names.append((r["method"], r["preset"]))
        print("| method | preset | " + " | ".join(f"{c:,}" for c in counts) + " |")
        print("|---|---|" + "---|" * len(counts))
        for method, preset in names:
            cells = []
            for c in counts:
                r = next((x for x in tri if int(x["triangles"]) == c and x["method"] == method and
                          x["preset"] == preset), None)
                cells.append("-" if r is None else f"{number(r['ao_ms_median']):.1f}")
            print(f"| {method} | {preset} | " + " | ".join(cells) + " |")

    if not os.path.exists(f"{directory}/effects.csv"):
        return
    effects = list(csv.DictReader(open(f"{directory}/effects.csv")))
    print("\n### Effects and skipping (fenced median, ms)\n")
    print("| measure | configuration | ms | baseline | baseline ms | ratio | extra |")
    print("|---|---|---|---|---|---|---|")
    for e in effects:
        extra = "" if e["extra"] == "nan" else f"{e['extra_name']} = {number(e['extra']):.6g}"
        print(f"| {e['measure']} | {e['config']} | {number(e['ms_median']):.1f} | {e['baseline']} | "
              f"{number(e['baseline_ms_median']):.1f} | {number(e['ratio']):.3f} | {extra} |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
