#!/usr/bin/python3
"""Standalone spheroid dynamics (jobs/spheroid-standalone.sh): table and figure.

usage: analysis/spheroid_standalone.py RUN_DIR [PLOT.png]
Prints a Markdown table, one row per run (s<s0>-seed<k>.h5), and writes PLOT.png / PLOT.pdf
(default docs/figures/spheroid-standalone.png): the cells' elastic energy (E_VM without the
surface-tension part), the mean shape index and the distinct neighbour changes against time.
Rates are per t0 over the second half of the run ("late"), after the initial relaxation.
"""
import glob
import os
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    with h5py.File(path, "r") as f:
        s = f["series"]
        run = {k: s[k][()] for k in ("time", "energy", "tension_energy", "mean_shape_index", "i_to_h", "h_to_i", "reversals", "neighbour_changes", "rejected", "dissolved")}
        for k in ("s0", "gamma", "max_energy_increase", "step_seconds", "sweep_seconds", "evaluation_seconds"):
            run[k] = float(f.attrs[k])
        for k in ("seed", "cells", "steps"):
            run[k] = int(f.attrs[k])
    return run


def at(run, key, t):
    """The sample at time t, or the last one in a shorter run."""
    return run[key][min(np.searchsorted(run["time"], t), len(run["time"]) - 1)]


def late(run, key):
    t = run["time"]
    h = np.searchsorted(t, 0.5 * t[-1])
    return (run[key][-1] - run[key][h]) / (t[-1] - t[h])


def main():
    run_dir = sys.argv[1]
    png = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "..", "docs", "figures", "spheroid-standalone.png")
    runs = sorted((load(p) for p in glob.glob(os.path.join(run_dir, "s*-seed*.h5"))), key=lambda r: (r["s0"], r["seed"]))
    if not runs:
        sys.exit(f"no runs in {run_dir}")
    print("| s0 | seed | cells | T (t0) | E_VM(0) | E_VM(10) | E_VM(T) | of it Γ·A_ext | cells' elastic part (T) | s(T) | I→H | H→I | reversals | distinct neighbour changes | late reconnections /t0 | late reversals /t0 | late neighbour changes /t0 | max E rise in a step | ms per step (stepping) | ms per step (sweeps) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in runs:
        T = r["time"][-1]
        print(f"| {r['s0']:g} | {r['seed']} | {r['cells']} | {T:g} | {r['energy'][0]:.1f} | {at(r, 'energy', 10):.2f} | {r['energy'][-1]:.3f} | {r['tension_energy'][-1]:.3f} | {r['energy'][-1] - r['tension_energy'][-1]:.3f} | "
              f"{r['mean_shape_index'][-1]:.4f} | {r['i_to_h'][-1]} | {r['h_to_i'][-1]} | {r['reversals'][-1]} | {r['neighbour_changes'][-1]} | "
              f"{late(r, 'i_to_h') + late(r, 'h_to_i'):.1f} | {late(r, 'reversals'):.1f} | {late(r, 'neighbour_changes'):.2f} | "
              f"{r['max_energy_increase']:.2g} | {1e3 * r['step_seconds']:.3f} | {1e3 * r['sweep_seconds'] / r['steps']:.3f} |")
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
    colour = {5.0: "tab:blue", 5.8: "tab:red"}
    for r in runs:
        c = colour.get(r["s0"], "k")
        label = f"s0 = {r['s0']:g}" if r["seed"] == min(q["seed"] for q in runs if q["s0"] == r["s0"]) else None
        ax[0].plot(r["time"], r["energy"] - r["tension_energy"], color=c, lw=0.8, label=label)
        ax[1].plot(r["time"], r["mean_shape_index"], color=c, lw=0.8, label=label)
        ax[2].plot(r["time"], r["neighbour_changes"], color=c, lw=0.8, label=label)
    ax[0].set_yscale("log")
    ax[0].set_ylabel("$E_{VM} - \\Gamma A_{ext}$ (cells' elastic energy)")
    ax[1].set_ylabel("mean shape index")
    ax[1].set_ylim(5.5, 6.1)
    ax[2].set_ylabel("distinct neighbour changes (cumulative)")
    for a in ax:
        a.set_xlabel("t / t0")
        a.legend()
    fig.suptitle(f"standalone R = 4.77 spheroids ({len(runs)} runs)")
    fig.tight_layout()
    fig.savefig(png, dpi=130)
    fig.savefig(os.path.splitext(png)[0] + ".pdf")


if __name__ == "__main__":
    main()
