#!/usr/bin/python3
"""Table of the stability runs of jobs/stability.sh (one .h5, .log and .status per run).

usage: analysis/stability.py RUN_DIR TIMEOUT_SECONDS     (prints Markdown)
"""
import glob
import os
import sys

import h5py
import numpy as np

REASONS = {3: "CONVERGED_GATOL", 4: "CONVERGED_GRTOL", 5: "CONVERGED_GTTOL", 6: "CONVERGED_STEPTOL",
           7: "CONVERGED_MINF", 8: "CONVERGED_USER", -2: "DIVERGED_MAXITS", -4: "DIVERGED_NAN",
           -5: "DIVERGED_MAXFCN", -6: "DIVERGED_LS_FAILURE", -7: "DIVERGED_TR_REDUCTION", -8: "DIVERGED_USER"}  # PETSc 3.18


def diagnosis(run_dir, name, status, timeout, done, conv):
    """Why a run ended early: timeout, the error message of the log, or nothing."""
    if status == 137:
        if done and conv == done:
            return f"stopped by the job's {timeout} s limit after {done} states, every one converged"
        return f"stopped by the job's {timeout} s limit after {done} states ({conv} converged)"
    if status == 0:
        return ""
    with open(os.path.join(run_dir, name + ".log"), errors="replace") as f:
        lines = [l.strip() for l in f]
    # The most specific message first: a non-finite value (names term and context), our own
    # error line, then PETSc's message line.
    for key in ("non-finite", "spherofiber-run: error", "ERROR: "):
        found = [l for l in lines if key in l and "------" not in l and "#" not in l and "See https" not in l]
        if found:
            return found[0].replace("[0]PETSC ERROR: ", "")[:200]
    return f"exit status {status}"


def row(run_dir, name, timeout):
    with open(os.path.join(run_dir, name + ".status")) as f:
        status = int(f.read().strip() or 1)
    path = os.path.join(run_dir, name + ".h5")
    steps = done = conv = its = 0
    wall, gmax, reasons = 0.0, float("nan"), set()
    if os.path.exists(path):
        with h5py.File(path, "r") as f:
            s = f["steps"]
            gamma = s["gamma"][()]
            sel = gamma >= 0  # every relaxed state, gamma = 0 included (the composites' contraction)
            done = int(sel.sum())
            conv = int((s["reason"][()][sel] > 0).sum())
            its = int(s["iterations"][()][sel].sum())
            wall = float(s["wall_seconds"][()][sel].sum())
            gmax = float(np.max(s["gnorm"][()][sel])) if done else float("nan")
            reasons = {REASONS.get(int(r), str(int(r))) for r in s["reason"][()][sel] if r <= 0}
            opts = f.attrs["options"]
            opts = opts.decode() if isinstance(opts, bytes) else opts
            dg = float(opts.split("-shear_dgamma")[1].split()[0]) if "-shear_dgamma" in opts else 0.005
            gmx = [float(t.split()[0]) for t in opts.split("-shear_gamma_max")[1:]][-1]
            steps = int(round(gmx / dg)) + 1
    verdict = "converged" if status == 0 and steps and conv == done == steps else "not converged"
    why = diagnosis(run_dir, name, status, timeout, done, conv)
    if not why and reasons:
        why = "steps ended with " + ", ".join(sorted(reasons))
    return (f"| {name} | {verdict} | {done}/{steps} | {conv} | {its} | {wall:.1f} | {gmax:.1e} | {why or '–'} |")


def main():
    run_dir, timeout = sys.argv[1], sys.argv[2]
    names = sorted(os.path.basename(p)[:-7] for p in glob.glob(os.path.join(run_dir, "*.status")))
    print("# Stability on stiff and extreme network cases\n")
    print(f"Regenerate with `jobs/stability.sh`. FIRE at the paper's criterion and the shifted-Newton preset "
          f"(gatol 1e-8). Network cases: intact network L = 16, seed 1, γ to 0.05 unless the case says otherwise, "
          f"at most 2000 Newton iterations per increment. Composite cases: 1 × R4.77 solid-like active unless the case "
          f"says otherwise, 10 t0 of pre-relaxation and pretreatment, γ to 0.01, at most 20 Newton iterations per "
          f"solve and 1e5 FIRE iterations per stage. Every run killed after {timeout} s at the latest. States: relaxed states including γ = 0.\n")
    print("| case-solver | result | states done | converged | iterations | solve s | largest final ‖∇E‖ | diagnosis |")
    print("|---|---|---|---|---|---|---|---|")
    for n in names:
        print(row(run_dir, n, timeout))


if __name__ == "__main__":
    main()
