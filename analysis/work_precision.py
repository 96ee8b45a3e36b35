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
SCENES = {"intact": "intact network, L = 16; start relaxed by shifted Newton to 1e-8 (certified minimum)",
          "voided": "voided network, one centred R = 4.77 cavity, L = 24; start as intact",
          "solid": "1 × R4.77 solid-like active composite, L = 24; start by the paper's protocol with the literal FIRE 2.0",
          "fluid8": "8 × R3 fluid-like active composite, L = 32; start by the paper's protocol with the literal FIRE 2.0"}
FLOOR = 1e-12  # errors below this are drawn on it
SMOOTH = 1e-6  # a reference gradient norm below this: the increment converges in the gradient


def shortest_cell_edge(f):
    """Length of the shortest cell edge of the final state (NaN without a tissue): an edge that
    has collapsed far below the reconnection threshold is a kink of E."""
    if "tissue" not in f:
        return float("nan")
    t = f["tissue"]
    offsets, loops = t["polygon_offsets"][()], t["polygon_vertices"][()]
    x = f["configuration/latest"][()].reshape(-1, 3)
    vx = x[len(x) - int(t.attrs["vertices"]):]
    a = loops
    b = np.empty_like(loops)  # the next vertex around each polygon
    for p in range(len(offsets) - 1):
        b[offsets[p]:offsets[p + 1]] = np.roll(loops[offsets[p]:offsets[p + 1]], -1)
    return float(np.linalg.norm(vx[b] - vx[a], axis=1).min())


def last(path):
    with h5py.File(path, "r") as f:
        s = f["steps"]
        return {"edge": shortest_cell_edge(f)} | {k: s[c][()][-1] for k, c in (("gamma", "gamma"), ("e", "E_total"), ("efb", "E_FB"), ("sigma", "sigma"),
                                              ("G", "G"), ("gnorm", "gnorm"), ("its", "iterations"),
                                              ("polish", "polish_iterations"), ("wall", "wall_seconds"), ("reason", "reason"))}


def scene_runs(run_dir, scene):
    """The finished increments of a scene by solver name, and the runs that did not finish."""
    runs, ended = {}, {}  # ended: killed at the time limit or failed, with why
    for path in sorted(glob.glob(os.path.join(run_dir, f"{scene}-*.h5"))):
        name = os.path.basename(path)[len(scene) + 1:-3]
        if name != "start":
            r = last(path)
            if abs(r["gamma"] - 0.01) < 1e-9:
                runs[name] = r
    for suffix, prefix in ((".h5.killed", "killed after {} s"), (".h5.failed", "failed: {}")):
        for path in sorted(glob.glob(os.path.join(run_dir, f"{scene}-*{suffix}"))):
            with open(path) as f:
                ended[os.path.basename(path)[len(scene) + 1:-len(suffix)]] = prefix.format(f.read().strip())
    return runs, ended


def reference_run(runs):
    """The most converged run: the smallest gradient where the increment converges in it; where no
    run gets ‖∇E‖ below SMOOTH (a minimum on a kink of E, such as collapsed cell edges), the
    lowest energy."""
    smallest = min(runs, key=lambda n: (runs[n]["gnorm"], n != "reference"))
    if runs[smallest]["gnorm"] < SMOOTH:
        return smallest
    return min(runs, key=lambda n: runs[n]["e"])


def relative(value, reference):
    return (value - reference) / abs(reference) if reference != 0 else float("nan")


def main():
    run_dir, plot = sys.argv[1], sys.argv[2]
    found = {s: scene_runs(run_dir, s) for s in SCENES}  # each file read once
    scenes = [s for s in SCENES if found[s][0]]
    fig, axes = plt.subplots(2, len(scenes), figsize=(5.0 * len(scenes), 8.0), squeeze=False)
    print("# Work-precision of one strain increment\n")
    print("Regenerate with `jobs/work-precision.sh`. From one stored state at γ = 0.005, each solver relaxes the "
          "increment to γ = 0.01 (seed 1). In the composite scenes the objective of the increment is fixed "
          "(no contraction, linker renewal or reconnection), so every solver minimises the same function. Errors "
          "relative to the reference (named): the run with the smallest ‖∇E‖ (the shifted-Newton run to ‖∇E‖ ≤ "
          "1e-10 where it gets there), or, where no run gets below ‖∇E‖ = 1e-6, the run with the lowest energy. E is the whole objective; G(0.01) = (dE_FB/dγ)/(V γ) as in the "
          "paper, with numpy.gradient's rule on the run's states (here a one-sided difference from γ = 0.005). Wall time of the solve on one core (the "
          "other core ran other work). A run killed at the job's time limit is listed as such. A scene appears once "
          "its runs exist.\n")
    for column, scene in enumerate(scenes):
        runs, ended = found[scene]
        ref_name = reference_run(runs)
        ref = runs[ref_name]
        print(f"## {scene}: {SCENES[scene]}\n")
        print(f"Reference `{ref_name}`: E(0.01) = {ref['e']:.12e}, E_FB = {ref['efb']:.12e}, σ = {ref['sigma']:.6e}, "
              f"G(0.01) = {ref['G']:.6e}, ‖∇E‖ = {ref['gnorm']:.1e}.\n")
        tissue = not np.isnan(ref["edge"])
        print("| solver | reason | iterations | wall s | ‖∇E‖ | relative E error | relative E_FB error "
              "| relative σ error | relative G(0.01) error |" + (" shortest cell edge |" if tissue else ""))
        print("|---|---|---|---|---|---|---|---|---|" + ("---|" if tissue else ""))
        for name, r in runs.items():
            de, dfb = relative(r["e"], ref["e"]), relative(r["efb"], ref["efb"])
            ds, dg = relative(r["sigma"], ref["sigma"]), relative(r["G"], ref["G"])
            print(f"| {name} | {REASONS.get(int(r['reason']), int(r['reason']))} | {int(r['its'] + r['polish'])} "
                  f"| {r['wall']:.2f} | {r['gnorm']:.1e} | {de:+.1e} | {dfb:+.1e} | {ds:+.1e} | {dg:+.1e} |"
                  + (f" {r['edge']:.1e} |" if tissue else ""))
            if name == ref_name:
                continue
            t = max(r["wall"], 1e-3)
            for row, err in ((0, de), (1, dg)):
                axes[row][column].loglog(t, max(abs(err), FLOOR), "o")
                axes[row][column].annotate(name, (t, max(abs(err), FLOOR)), fontsize=7)
        for name, why in ended.items():
            print(f"| {name} | {why} | | | | | | | |" + (" |" if tissue else ""))
        print()
        axes[0][column].set_title(scene)
        axes[0][column].set_ylabel("|relative E error| at γ = 0.01")
        axes[1][column].set_ylabel("|relative G(0.01) error|")
        axes[1][column].set_xlabel("wall time of the increment (s)")
    fig.tight_layout()
    fig.savefig(plot, dpi=150)
    fig.savefig(os.path.splitext(plot)[0] + ".pdf")


if __name__ == "__main__":
    main()
