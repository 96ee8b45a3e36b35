#!/usr/bin/python3
"""Compare relaxations of the same shear path (same scene and seed) by different solvers.

usage: analysis/solver_crosscheck.py REFERENCE.h5 SECOND.h5 [OTHER.h5 ...]
REFERENCE and SECOND are two Newton-type runs (ideally tightly converged): their E_FB are compared
step by step. Every file is then compared with REFERENCE: relative energy excess, errors in
G(0.01) and sigma at the last step, iterations and wall time per strain step. Prints Markdown.
"""
import os
import sys

import h5py
import numpy as np


def load(path):
    with h5py.File(path, "r") as f:
        s = f["steps"]
        return {
            "name": os.path.splitext(os.path.basename(path))[0],
            "solver": f.attrs["solver"].decode() if isinstance(f.attrs["solver"], bytes) else f.attrs["solver"],
            "gamma": s["gamma"][()], "efb": s["E_FB"][()], "G": s["G"][()], "sigma": s["sigma"][()],
            "its": s["iterations"][()], "wall": s["wall_seconds"][()], "gnorm": s["gnorm"][()],
            "reason": s["reason"][()], "complete": bool(f.attrs["complete"]),
        }


def at(run, gamma):
    k = int(np.argmin(np.abs(run["gamma"] - gamma)))
    return k if abs(run["gamma"][k] - gamma) < 1e-9 else None


def main():
    runs = [load(p) for p in sys.argv[1:]]
    ref, second = runs[0], runs[1]
    n = min(len(ref["gamma"]), len(second["gamma"]))
    print(f"## Two Newton-type runs: {ref['name']} ({ref['solver']}) vs {second['name']} ({second['solver']})\n")
    print("| γ | E_FB " + ref["name"] + " | E_FB " + second["name"] + " | relative difference | ‖∇E‖ " + ref["name"]
          + " | ‖∇E‖ " + second["name"] + " |")
    print("|---|---|---|---|---|---|")
    worst = 0.0
    for k in range(n):
        e1, e2 = ref["efb"][k], second["efb"][k]
        rel = abs(e1 - e2) / abs(e1) if e1 != 0 else abs(e1 - e2)
        if ref["gamma"][k] > 0:
            worst = max(worst, rel)
        print(f"| {ref['gamma'][k]:.3f} | {e1:.12e} | {e2:.12e} | {rel:.2e} | {ref['gnorm'][k]:.1e} | {second['gnorm'][k]:.1e} |")
    print(f"\nLargest relative difference over γ > 0: {worst:.2e}\n")

    print(f"## Every run against {ref['name']}\n")
    print("| run | solver | steps | converged steps | mean relative E_FB excess | max relative E_FB excess "
          "| rel. error G(0.01) | rel. error σ(γ_max) | iterations/step | wall s/step | median ‖∇E‖ |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    k01 = at(ref, 0.01)
    for r in runs:
        m = min(len(r["gamma"]), len(ref["gamma"]))
        sel = [k for k in range(m) if ref["gamma"][k] > 0]
        excess = np.array([(r["efb"][k] - ref["efb"][k]) / ref["efb"][k] for k in sel])
        g_err = abs(r["G"][k01] - ref["G"][k01]) / abs(ref["G"][k01]) if k01 is not None and k01 < m else float("nan")
        s_err = abs(r["sigma"][m - 1] - ref["sigma"][m - 1]) / abs(ref["sigma"][m - 1])
        conv = int(np.sum(r["reason"][:m] > 0))
        steps = sel
        print(f"| {r['name']} | {r['solver']} | {m} | {conv} | {excess.mean():+.2e} | {excess.max():+.2e} | {g_err:.2e} "
              f"| {s_err:.2e} | {np.mean(r['its'][steps]):.0f} | {np.mean(r['wall'][steps]):.2f} "
              f"| {np.median(r['gnorm'][steps]):.1e} |")


if __name__ == "__main__":
    main()
