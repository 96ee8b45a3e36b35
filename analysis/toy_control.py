#!/usr/bin/python3
"""Summary and figure of the fixed-topology spring-network control (paper, supplementary
figure "prestress-mediated stiffening in the toy model").

usage: analysis/toy_control.py DIR [--strains 0.005,0.01,0.05,0.1]
DIR holds the run files of jobs/toy-control.sh: toy-{floppy,rigid}-{noncontractile,active}-rNNNN.h5.
Prints, as mean +- standard error over paired realisations (same index = same network,
inclusion sites and linker endpoints): z_I, the pre-shear prestress sigma, G(gamma) of each
condition, the active excess G_active - G_noncontractile of each inclusion type, and the
paired floppy - rigid differences. Writes DIR/toy-control.png.
"""
import argparse
import glob
import os
import re

import h5py
import numpy as np

from modulus_table import load, mean_se

CONDITIONS = [(t, c) for t in ("floppy", "rigid") for c in ("noncontractile", "active")]


def runs_of(directory, inclusion, condition):
    """{realisation index: (gamma, G, sigma, z_I)} of the complete runs of one condition."""
    runs = {}
    for path in sorted(glob.glob(os.path.join(directory, f"toy-{inclusion}-{condition}-r*.h5"))):
        r = load(path)
        if r is None:
            continue
        gamma, g, sigma, _ = r
        with h5py.File(path, "r") as f:
            z = f["inclusion"].attrs["z_I"]
        runs[int(re.search(r"-r(\d+)\.h5$", path).group(1))] = (gamma, g, sigma, z)
    return runs


def at(run, target):
    gamma, g = run[0], run[1]
    k = int(np.argmin(np.abs(gamma - target)))
    return g[k] if abs(gamma[k] - target) < 1e-9 else np.nan


def fmt(values, spec=".4f"):
    m, se = mean_se(values)
    return f"{m:{spec}} ± {se:{spec}}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("directory")
    ap.add_argument("--strains", default="0.005,0.01,0.05,0.1")
    args = ap.parse_args()
    strains = [float(x) for x in args.strains.split(",")]
    data = {key: runs_of(args.directory, *key) for key in CONDITIONS}
    paired = sorted(set.intersection(*(set(r) for r in data.values())))
    if not paired:
        raise SystemExit(f"{args.directory}: no realisation is complete in all four conditions")
    print(f"paired realisations: {len(paired)} (indices {paired})\n")

    print("| condition | z_I | sigma(gamma=0) | " + " | ".join(f"G({g:g})" for g in strains) + " |")
    print("|---|---|---|" + "---|" * len(strains))
    for key in CONDITIONS:
        runs = [data[key][i] for i in paired]
        cells = [fmt([at(r, s) for r in runs]) for s in strains]
        print(f"| {key[0]} {key[1]} | {runs[0][3]:.3f} | {fmt([r[2][0] for r in runs], '.3e')} | " + " | ".join(cells) + " |")

    def excess(inclusion, s):
        return np.array([at(data[(inclusion, "active")][i], s) - at(data[(inclusion, "noncontractile")][i], s) for i in paired])

    print("\n| paired difference | " + " | ".join(f"gamma = {g:g}" for g in strains) + " |")
    print("|---|" + "---|" * len(strains))
    for inclusion in ("floppy", "rigid"):
        print(f"| active excess, {inclusion} | " + " | ".join(fmt(excess(inclusion, s)) for s in strains) + " |")
    print("| noncontractile G, floppy - rigid | " + " | ".join(
        fmt([at(data[("floppy", "noncontractile")][i], s) - at(data[("rigid", "noncontractile")][i], s) for i in paired])
        for s in strains) + " |")
    print("| active excess, floppy - rigid | " + " | ".join(fmt(excess("floppy", s) - excess("rigid", s)) for s in strains) + " |")
    sig = {t: np.array([data[(t, "active")][i][2][0] for i in paired]) for t in ("floppy", "rigid")}
    print(f"\nactive prestress, floppy - rigid (paired): {fmt(sig['floppy'] - sig['rigid'], '.3e')}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5.5, 4))
    styles = {"floppy": "o", "rigid": "s"}
    colors = {"noncontractile": "tab:blue", "active": "tab:red"}
    for key in CONDITIONS:
        runs = [data[key][i] for i in paired]
        gamma = runs[0][0][1:]
        g = np.array([r[1][1:] for r in runs])
        se = g.std(axis=0, ddof=1) / np.sqrt(len(runs)) if len(runs) > 1 else np.zeros(g.shape[1])
        sigma = np.mean([r[2][0] for r in runs])
        ax.errorbar(gamma, g.mean(axis=0), yerr=se, marker=styles[key[0]], ms=4, capsize=2, color=colors[key[1]],
                    mfc="white" if key[0] == "floppy" else colors[key[1]],
                    label=f"z≈{runs[0][3]:.1f} {key[1]}, σ={sigma:.2e}")
    ax.set_xlabel("shear strain γ")
    ax.set_ylabel("apparent modulus G")
    ax.set_title(f"toy control, mean ± SE over {len(paired)} paired realisations", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    out = os.path.join(args.directory, "toy-control.png")
    fig.savefig(out, dpi=150)
    print(f"\nfigure: {out}")


if __name__ == "__main__":
    main()
