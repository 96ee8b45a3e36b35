#!/usr/bin/python3
"""Solid-fluid crossover of the periodic bulk vertex-model tissue (jobs/tissue-crossover.sh).

usage: analysis/tissue_crossover.py RUN_DIR [PLOT.png]
Prints a Markdown table (mean ± SE over seeds at each s0) and the crossover estimates; writes
PLOT.png and PLOT.pdf (default docs/figures/tissue-crossover.png).

At zero temperature a rigid (solid-like) tissue stays frustrated: its cells cannot reach the
target shape index, the mean shape index stops at a plateau s* above s0 and the energy per cell
stays finite, e ≈ K_A (s* − s0)². A floppy (fluid-like) tissue relaxes to e = 0 with mean shape
index s0. Two estimates of the crossover s0*: the plateau s* of the solid-side runs, and the
zero of a straight-line fit of sqrt(e) against s0 on the solid side.
"""
import glob
import os
import re
import sys

import h5py
import matplotlib
import numpy as np

from fits import mean_se

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SOLID_SIDE = 5.3  # s0 at or below this: frustrated in every run, used for both estimates
FLUID_ENERGY = 1e-4  # energy per cell below this at the end: relaxed to zero (fluid-like)


def load(path):
    with h5py.File(path, "r") as f:
        s = f["series"]
        cells = int(f.attrs["cells"])
        run = {k: s[k][()] for k in ("time", "energy", "mean_shape_index", "neighbour_changes", "i_to_h", "h_to_i", "reversals")}
        run["s0"] = float(f.attrs["s0"])
        run["cells"] = cells
        run["seed"] = int(f.attrs["seed"])
        run["steps_ms"] = 1e3 * float(f.attrs["step_seconds"])
    return run


def late_rate(run, key):
    """Events per cell per t0 over the second half of the run."""
    t = run["time"]
    half = np.searchsorted(t, 0.5 * t[-1])
    return (run[key][-1] - run[key][half]) / (t[-1] - t[half]) / run["cells"]


def summarise(runs):
    rows = []
    for s0 in sorted({r["s0"] for r in runs}):
        rs = [r for r in runs if r["s0"] == s0]
        rows.append({"s0": s0, "n": len(rs), "cells": rs[0]["cells"], "T": rs[0]["time"][-1],
                     "e": mean_se([r["energy"][-1] / r["cells"] for r in rs]),
                     "s": mean_se([r["mean_shape_index"][-1] for r in rs]),
                     "nbr": mean_se([late_rate(r, "neighbour_changes") for r in rs]),
                     "reconnections": mean_se([late_rate(r, "i_to_h") + late_rate(r, "h_to_i") for r in rs]),
                     "fluid": sum(r["energy"][-1] / r["cells"] < FLUID_ENERGY for r in rs)})
    return rows


def estimates(runs):
    """(plateau s* mean, SE), (fit s0*, SE over seeds) from the solid-side runs."""
    solid = [r for r in runs if r["s0"] <= SOLID_SIDE + 1e-12]
    plateau = mean_se([r["mean_shape_index"][-1] for r in solid])
    per_seed = []
    for seed in sorted({r["seed"] for r in solid}):
        rs = sorted((r for r in solid if r["seed"] == seed), key=lambda r: r["s0"])
        if len(rs) < 2:
            continue
        x = np.array([r["s0"] for r in rs])
        y = np.sqrt(np.array([r["energy"][-1] / r["cells"] for r in rs]))
        slope, intercept = np.polyfit(x, y, 1)
        per_seed.append(-intercept / slope)
    return plateau, mean_se(per_seed), len(solid)


def plot(runs, rows, png):
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
    s0 = np.array([r["s0"] for r in rows])
    e = np.array([r["e"][0] for r in rows])
    ax[0].errorbar(s0, np.maximum(e, 1e-9), yerr=np.nan_to_num([r["e"][1] for r in rows]), fmt="o-")
    ax[0].set_yscale("log")
    ax[0].set_xlabel("$s_0$")
    ax[0].set_ylabel("energy per cell at the end")
    ax[0].axvline(5.39, color="grey", ls=":", label="published $s_0^*$ = 5.39")
    ax[0].legend()
    ax[1].errorbar(s0, [r["s"][0] for r in rows], yerr=np.nan_to_num([r["s"][1] for r in rows]), fmt="o", label="mean shape index")
    ax[1].plot(s0, s0, "k--", lw=0.8, label="$\\bar s = s_0$")
    ax[1].axvline(5.39, color="grey", ls=":")
    ax[1].set_xlabel("$s_0$")
    ax[1].set_ylabel("$\\bar s$ at the end")
    ax[1].legend()
    cmap = plt.get_cmap("viridis")
    values = sorted({r["s0"] for r in runs})
    for r in runs:
        if r["seed"] == 1:
            c = cmap(values.index(r["s0"]) / max(1, len(values) - 1))
            ax[2].plot(r["time"][1:], r["energy"][1:] / r["cells"], color=c, label=f"{r['s0']:g}")
    ax[2].set_yscale("log")
    ax[2].set_xlabel("t / t0")
    ax[2].set_ylabel("energy per cell (seed 1)")
    ax[2].legend(fontsize=6, ncol=2, title="$s_0$", title_fontsize=7)
    fig.tight_layout()
    fig.savefig(png, dpi=130)
    fig.savefig(os.path.splitext(png)[0] + ".pdf")


def main():
    run_dir = sys.argv[1]
    png = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "..", "docs", "figures", "tissue-crossover.png")
    paths = sorted(p for p in glob.glob(os.path.join(run_dir, "s*-seed*.h5")) if re.search(r"s[0-9.]+-seed\d+\.h5$", p))
    runs = [load(p) for p in paths]
    if not runs:
        sys.exit(f"no runs in {run_dir}")
    rows = summarise(runs)
    print(f"Periodic bulk tissue, {rows[0]['cells']} cells, T = {rows[0]['T']:g} t0, seeds per s0: {rows[0]['n']}; mean ± SE over seeds.\n")
    print("| s0 | runs | energy per cell | mean shape index | s̄ − s0 | relaxed to e < 1e-4 | neighbour changes per cell per t0 (2nd half) | reconnections per cell per t0 (2nd half) |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['s0']:g} | {r['n']} | {r['e'][0]:.3g} ± {r['e'][1]:.1g} | {r['s'][0]:.4f} ± {r['s'][1]:.1g} | {r['s'][0] - r['s0']:+.4f} | "
              f"{r['fluid']}/{r['n']} | {r['nbr'][0]:.2g} ± {r['nbr'][1]:.1g} | {r['reconnections'][0]:.2g} ± {r['reconnections'][1]:.1g} |")
    plateau, fit, n = estimates(runs)
    print(f"\nCrossover from the {n} runs with s0 ≤ {SOLID_SIDE:g}: plateau of the mean shape index s* = {plateau[0]:.4f} ± {plateau[1]:.4f}; "
          f"zero of the linear fit of sqrt(e) against s0 (per seed) s0* = {fit[0]:.4f} ± {fit[1]:.4f}. Published: 5.39 ± 0.01.")
    plot(runs, rows, png)


if __name__ == "__main__":
    main()
