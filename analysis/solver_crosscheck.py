#!/usr/bin/python3
"""Compare relaxations of the same shear path (same scene and seed) by different solvers.

usage: analysis/solver_crosscheck.py REFERENCE.h5 SECOND.h5 [OTHER.h5 ...]
REFERENCE and SECOND are two Newton-type runs (ideally tightly converged): their E_FB are compared
step by step, with the minimum certificates (curvature_bound: lambda_min(H) > -bound, from
-relax_certify) and, where both runs kept snapshots, the distance between the two states. Every
file is then compared with REFERENCE: relative energy excess, errors in G(0.01) and sigma at the
last step, iterations and wall time per strain step. Prints Markdown.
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
            "bound": s["curvature_bound"][()] if "curvature_bound" in s else np.full(len(s["gamma"]), np.nan),
            "snapshots": {round(float(g.attrs["gamma"]), 9): g["positions"][()].reshape(-1, 3)
                          for g in f["snapshots"].values() if isinstance(g, h5py.Group)} if "snapshots" in f else {},
            "box": float(f["network"].attrs["L"]) if "L" in f["network"].attrs else None,
        }


def distance(a, b, box):
    """RMS and largest node distance between two configurations (minimum image in x and y)."""
    d = a - b
    if box:
        d[:, :2] -= box * np.round(d[:, :2] / box)
    n = np.linalg.norm(d, axis=1)
    return np.sqrt(np.mean(n * n)), n.max()


def at(run, gamma):
    k = int(np.argmin(np.abs(run["gamma"] - gamma)))
    return k if abs(run["gamma"][k] - gamma) < 1e-9 else None


def main():
    runs = [load(p) for p in sys.argv[1:]]
    ref, second = runs[0], runs[1]
    n = min(len(ref["gamma"]), len(second["gamma"]))
    print(f"## Two Newton-type runs: {ref['name']} ({ref['solver']}) vs {second['name']} ({second['solver']})\n")
    print("λ bound: the smallest ε in 1e-10, 1e-9, … with H + εI positive definite (λ_min(H) > −ε); "
          "distance: RMS and largest node distance between the two states.\n")
    print("| γ | E_FB " + ref["name"] + " | E_FB " + second["name"] + " | relative difference | ‖∇E‖ " + ref["name"]
          + " | ‖∇E‖ " + second["name"] + " | λ bound " + ref["name"] + " | λ bound " + second["name"]
          + " | distance RMS / max |")
    print("|---|---|---|---|---|---|---|---|---|")
    worst, apart = 0.0, []
    for k in range(n):
        e1, e2 = ref["efb"][k], second["efb"][k]
        rel = abs(e1 - e2) / abs(e1) if e1 != 0 else abs(e1 - e2)
        g = round(float(ref["gamma"][k]), 9)
        dist = "–"
        if g in ref["snapshots"] and g in second["snapshots"]:
            rms, largest = distance(ref["snapshots"][g], second["snapshots"][g], ref["box"])
            dist = f"{rms:.1e} / {largest:.1e}"
        if ref["gamma"][k] > 0:
            worst = max(worst, rel)
            if rel > 1e-6:
                apart.append((g, rel, ref["bound"][k], second["bound"][k], dist))
        print(f"| {ref['gamma'][k]:.3f} | {e1:.12e} | {e2:.12e} | {rel:.2e} | {ref['gnorm'][k]:.1e} | {second['gnorm'][k]:.1e} "
              f"| {ref['bound'][k]:.0e} | {second['bound'][k]:.0e} | {dist} |")
    conv = [(r["name"], int(np.sum((r["reason"][:n] > 0) & (r["gnorm"][:n] <= 1e-8)))) for r in (ref, second)]
    print(f"\nSteps converged to ‖∇E‖ ≤ 1e-8: " + ", ".join(f"{name} {c}/{n}" for name, c in conv) + ".")
    print(f"Largest relative difference over γ > 0: {worst:.2e}. Steps differing by more than 1e-6: {len(apart)}"
          + (f", all of them certified minima in both runs (λ bound ≤ {max(max(a[2], a[3]) for a in apart):.0e})"
             if apart and all(max(a[2], a[3]) <= 1e-8 for a in apart) else "") + ".\n")

    print(f"## Every run against {ref['name']}\n")
    print("Relative E_FB excess = (E_FB − E_FB of the reference)/E_FB of the reference. At γ = 0.005 every run starts "
          "from the same straight lattice; later steps start from each run's own previous state, so paths may "
          "follow other buckling histories (other minima, which may lie lower). Median λ bound: over γ > 0, as above "
          "(a bound above 1e-10 means the state is not shown to be a minimum: λ_min(H) < −bound/10 is possible).\n")
    print("| run | solver | steps | converged steps | relative E_FB excess at γ = 0.005 | mean relative E_FB excess "
          "| max relative E_FB excess | rel. error G(0.01) | rel. error σ(γ_max) | iterations/step | wall s/step "
          "| median ‖∇E‖ | median λ bound |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    k01 = at(ref, 0.01)
    for r in runs:
        m = min(len(r["gamma"]), len(ref["gamma"]))
        sel = [k for k in range(m) if ref["gamma"][k] > 0]
        excess = np.array([(r["efb"][k] - ref["efb"][k]) / ref["efb"][k] for k in sel])
        g_err = abs(r["G"][k01] - ref["G"][k01]) / abs(ref["G"][k01]) if k01 is not None and k01 < m else float("nan")
        s_err = abs(r["sigma"][m - 1] - ref["sigma"][m - 1]) / abs(ref["sigma"][m - 1])
        conv = int(np.sum(r["reason"][:m] > 0))
        steps = sel
        print(f"| {r['name']} | {r['solver']} | {m} | {conv} | {excess[0]:+.2e} | {excess.mean():+.2e} | {excess.max():+.2e} "
              f"| {g_err:.2e} | {s_err:.2e} | {np.mean(r['its'][steps]):.0f} | {np.mean(r['wall'][steps]):.2f} "
              f"| {np.median(r['gnorm'][steps]):.1e} | {np.median(r['bound'][steps]):.0e} |")


if __name__ == "__main__":
    main()
