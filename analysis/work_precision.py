#!/usr/bin/python3
"""Work-precision table and plot of jobs/work-precision.sh (one increment gamma 0.005 -> 0.01).

usage: analysis/work_precision.py RUN_DIR PLOT.png      (prints Markdown; also writes PLOT.pdf)
"""
import glob
import os
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

REASONS = {3: "CONVERGED_GATOL", 4: "CONVERGED_GRTOL", 5: "CONVERGED_GTTOL", 6: "CONVERGED_STEPTOL",
           7: "CONVERGED_MINF", 8: "CONVERGED_USER", -2: "DIVERGED_MAXITS", -4: "DIVERGED_NAN",
           -5: "DIVERGED_MAXFCN", -6: "DIVERGED_LS_FAILURE", -7: "DIVERGED_TR_REDUCTION", -8: "DIVERGED_USER"}  # PETSc 3.18


def last(path):
    with h5py.File(path, "r") as f:
        s = f["steps"]
        return {k: s[c][()][-1] for k, c in (("gamma", "gamma"), ("efb", "E_FB"), ("sigma", "sigma"), ("gnorm", "gnorm"),
                                              ("its", "iterations"), ("polish", "polish_iterations"),
                                              ("wall", "wall_seconds"), ("reason", "reason"))}


def main():
    run_dir, plot = sys.argv[1], sys.argv[2]
    scenes = sorted({os.path.basename(p).split("-")[0] for p in glob.glob(os.path.join(run_dir, "*-reference.h5"))})
    fig, axes = plt.subplots(1, len(scenes), figsize=(5.5 * len(scenes), 4.2), squeeze=False)
    print("# Work-precision of one strain increment\n")
    print("Regenerate with `jobs/work-precision.sh`. From one stored state at γ = 0.005 (shifted Newton to "
          "‖∇E‖ ≤ 1e-8, certified minimum), each solver relaxes the increment to γ = 0.01 (seed 1). Errors against "
          "the reference (shifted Newton to 1e-10, or the lowest gradient it reaches). Intact: L = 16; voided: L = 24 "
          "with a centred R = 4.77 cavity; a scene appears once its runs exist. "
          "Wall time of the solve on one core (the other core was busy). A FIRE run at a gradient tolerance that "
          "stops at its cap reports the tolerance it reached.\n")
    for ax, scene in zip(axes[0], scenes):
        ref = last(os.path.join(run_dir, f"{scene}-reference.h5"))
        print(f"## {scene}: reference E_FB(0.01) = {ref['efb']:.12e}, σ = {ref['sigma']:.6e}, ‖∇E‖ = {ref['gnorm']:.1e}\n")
        print("| solver | reason | iterations | wall s | ‖∇E‖ | relative E_FB error | relative σ error |")
        print("|---|---|---|---|---|---|---|")
        for path in sorted(glob.glob(os.path.join(run_dir, f"{scene}-*.h5"))):
            name = os.path.basename(path)[len(scene) + 1:-3]
            if name in ("start",):
                continue
            r = last(path)
            if abs(r["gamma"] - 0.01) > 1e-9:
                continue
            de = (r["efb"] - ref["efb"]) / ref["efb"]
            ds = (r["sigma"] - ref["sigma"]) / ref["sigma"]
            its = int(r["its"] + r["polish"])
            print(f"| {name} | {REASONS.get(int(r['reason']), int(r['reason']))} | {its} | {r['wall']:.2f} | {r['gnorm']:.1e} "
                  f"| {de:+.1e} | {ds:+.1e} |")
            if name != "reference":
                ax.loglog(max(r["wall"], 1e-3), max(abs(de), 1e-12), "o")
                ax.annotate(name, (max(r["wall"], 1e-3), max(abs(de), 1e-12)), fontsize=7)
        print()
        ax.set_xlabel("wall time of the increment (s)")
        ax.set_ylabel("|relative E_FB error| at γ = 0.01")
        ax.set_title(f"{scene}")
    fig.tight_layout()
    fig.savefig(plot, dpi=150)
    fig.savefig(os.path.splitext(plot)[0] + ".pdf")


if __name__ == "__main__":
    main()
