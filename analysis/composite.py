#!/usr/bin/python3
"""Table of a composite ensemble against its matched controls (jobs/composite.sh).

usage: analysis/composite.py DIR [--strains 0.01,0.05,0.1,0.5]
DIR holds {voided,passive,active}-rNNNN.h5. Prints, as mean +- standard error over the
realisations each condition completed: the prestress sigma at gamma = 0, G(gamma) at the
chosen strains, and for the composites F_L and N_LS at gamma = 0 and chi_L at gamma_m; then
the paired differences G_passive - G_voided and G_active - G_passive (same realisation index =
same network and cavities) and whether G_voided < G_passive < G_active holds.
"""
import argparse
import glob
import os
import re

import h5py
import numpy as np

from modulus_table import load, mean_se

CONDITIONS = ("voided", "passive", "active")


def runs_of(directory, condition):
    """{index: dict of arrays} of the complete runs of one condition."""
    runs = {}
    for path in sorted(glob.glob(os.path.join(directory, f"{condition}-r*.h5"))):
        r = load(path)
        if r is None:
            continue
        gamma, g, sigma, _ = r
        row = {"gamma": gamma, "G": g, "sigma": sigma}
        with h5py.File(path, "r") as f:
            for name in ("F_L", "N_LS", "chi_L", "restarts"):
                if name in f["steps"]:
                    row[name] = f["steps"][name][()]
        runs[int(re.search(r"-r(\d+)\.h5$", path).group(1))] = row
    return runs


def at(row, name, target):
    k = int(np.argmin(np.abs(row["gamma"] - target)))
    return row[name][k] if abs(row["gamma"][k] - target) < 1e-9 else np.nan


def fmt(values):
    values = [v for v in values if np.isfinite(v)]
    if not values:
        return "–"
    m, se = mean_se(values)
    return f"{m:.4g} ± {se:.2g}" if len(values) > 1 else f"{m:.4g}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("directory")
    ap.add_argument("--strains", default="0.01,0.05,0.1,0.5")
    args = ap.parse_args()
    strains = [float(s) for s in args.strains.split(",")]
    runs = {c: runs_of(args.directory, c) for c in CONDITIONS}
    print(f"| condition | n | sigma(0) | " + " | ".join(f"G({s:g})" for s in strains) + " | F_L(0) | N_LS(0) | chi_L(0.01) |")
    print("|---|---|---|" + "---|" * len(strains) + "---|---|---|")
    for c in CONDITIONS:
        rows = list(runs[c].values())
        cells = [fmt([at(r, "sigma", 0.0) for r in rows])] + [fmt([at(r, "G", s) for r in rows]) for s in strains]
        extra = [fmt([at(r, n, t) for r in rows]) if rows and n in rows[0] else "–" for n, t in (("F_L", 0.0), ("N_LS", 0.0), ("chi_L", 0.01))]
        print(f"| {c} | {len(rows)} | " + " | ".join(cells + extra) + " |")
    gm = strains[0]
    for lo, hi in (("voided", "passive"), ("passive", "active")):
        common = sorted(set(runs[lo]) & set(runs[hi]))
        d = [at(runs[hi][i], "G", gm) - at(runs[lo][i], "G", gm) for i in common]
        print(f"G_{hi} - G_{lo} at gamma = {gm:g} (paired, n = {len(common)}): {fmt(d)}")
    means = [np.nanmean([at(r, "G", gm) for r in runs[c].values()]) if runs[c] else np.nan for c in CONDITIONS]
    print(f"G_voided < G_passive < G_active at gamma = {gm:g}: {bool(means[0] < means[1] < means[2])}")


if __name__ == "__main__":
    main()
