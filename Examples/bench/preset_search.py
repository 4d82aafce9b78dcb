#!/usr/bin/env python3
"""Pick Hemisphere/Horizon presets from a `postfx-bench --preset-search` run.

For each method, every (directions, steps) pair of the grid is scored by its mean
RMSE against the ray-traced reference over the training scenes (default, bunny,
horse) and its mean AO time relative to vtkSSAOPass k32 in the same scenes. Each
preset gets a time budget (Low 0.85x, Medium 0.9x, High 0.95x, Ultra 2x k32); the
pair with the lowest training RMSE within the budget wins, and its RMSE on the
held-out scene (human) is reported, beside the presets in force (the run's
presets.csv, written by postfx-bench from the method table). The noise column is
the training mean of noise_rms over k32's, per scene; --max-noise X also rejects
pairs above X there (a noise-aware rule). Usage:
preset_search.py RUN_DIR [--max-noise X]   (prints markdown)
"""
import csv
import math
import sys
from collections import defaultdict

TRAINING = ["default", "bunny", "horse"]
HELD_OUT = "human"
BUDGETS = [("Low", 0.85), ("Medium", 0.9), ("High", 0.95), ("Ultra", 2.0)]


def current_presets(run_dir):
    """{method: [Low, Medium, High, Ultra] presets} from the run's presets.csv."""
    current = defaultdict(dict)
    for r in csv.DictReader(open(f"{run_dir}/presets.csv")):
        current[r["method"]][r["quality"]] = r["preset"]
    return {m: [q[name] for name, _ in BUDGETS] for m, q in current.items()}


def main(run_dir, max_noise=math.inf):
    CURRENT = current_presets(run_dir)
    rows = list(csv.DictReader(open(f"{run_dir}/results.csv")))
    k32 = {r["scene"]: float(r["ao_ms_median"]) for r in rows if r["preset"] == "k32"}
    k32_rmse = {r["scene"]: float(r["rmse"]) for r in rows if r["preset"] == "k32"}
    k32_noise = {r["scene"]: float(r["noise_rms"]) for r in rows if r["preset"] == "k32"}
    score = defaultdict(dict)  # (method, pair) -> scene -> (rmse, time ratio, noise ratio)
    for r in rows:
        if r["method"] in CURRENT:
            score[(r["method"], r["preset"])][r["scene"]] = (
                float(r["rmse"]), float(r["ao_ms_median"]) / k32[r["scene"]],
                float(r["noise_rms"]) / k32_noise[r["scene"]])

    def mean(pair_scores, scenes, index):
        return sum(pair_scores[s][index] for s in scenes) / len(scenes)

    print("| method | preset | budget (x k32 time) | chosen | train RMSE vs k32 | time vs k32 | noise vs k32 | held-out RMSE vs k32 | current preset: train RMSE / time / noise |")
    print("|---|---|---|---|---|---|---|---|---|")
    k32_train = sum(k32_rmse[s] for s in TRAINING) / len(TRAINING)
    for method, current in CURRENT.items():
        pairs = {p: s for (m, p), s in score.items() if m == method and all(x in s for x in TRAINING + [HELD_OUT])}
        for (preset, budget), now in zip(BUDGETS, current):
            within = [p for p in pairs if mean(pairs[p], TRAINING, 1) <= budget and
                      mean(pairs[p], TRAINING, 2) <= max_noise]
            if not within:
                print(f"| {method} | {preset} | {budget} | none within budget | | | | | |")
                continue
            best = min(within, key=lambda p: mean(pairs[p], TRAINING, 0))
            train = mean(pairs[best], TRAINING, 0) / k32_train
            held = pairs[best][HELD_OUT][0] / k32_rmse[HELD_OUT]
            cur = pairs.get(now)
            cur_text = (f"{now}: {mean(cur, TRAINING, 0) / k32_train:.2f}x / {mean(cur, TRAINING, 1):.2f}x"
                        f" / {mean(cur, TRAINING, 2):.2f}x" if cur else f"{now}: not in the grid")
            print(f"| {method} | {preset} | {budget} | {best} | {train:.2f}x | "
                  f"{mean(pairs[best], TRAINING, 1):.2f}x | {mean(pairs[best], TRAINING, 2):.2f}x | "
                  f"{held:.2f}x | {cur_text} |")


if __name__ == "__main__":
    args = sys.argv[1:]
    noise_cap = math.inf
    if "--max-noise" in args:
        at = args.index("--max-noise")
        noise_cap = float(args[at + 1])
        del args[at:at + 2]
    if len(args) != 1:
        sys.exit("usage: preset_search.py RUN_DIR [--max-noise X]")
    main(args[0], noise_cap)
