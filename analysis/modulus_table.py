#!/usr/bin/python3
"""Ensemble table of the apparent modulus G(gamma) (mean +- standard error over realisations)
and of sigma, from spherofiber run files.

usage: analysis/modulus_table.py [--strains 0.01,0.05,0.1,0.5] LABEL=GLOB [LABEL=GLOB ...]
Example: analysis/modulus_table.py intact='runs/intact-r*.h5' voided='runs/voided-r*.h5'
G is recomputed from E_FB(gamma) with numpy.gradient exactly as the paper does and compared
with the G stored by the run.
"""
import argparse
import glob
import sys

import h5py
import numpy as np

from fits import apparent_modulus, mean_se


def load(path):
    with h5py.File(path, "r") as f:
        if not f.attrs["complete"]:
            return None
        s = f["steps"]
        gamma, efb = s["gamma"][()], s["E_FB"][()]
        v_norm = f["network"].attrs["V_norm"]
        g = apparent_modulus(gamma, efb, v_norm)
        stored = s["G"][()]
        ok = np.isfinite(g)
        assert np.allclose(g[ok], stored[ok], rtol=1e-12, atol=0), f"{path}: stored G differs from numpy.gradient"
        return gamma, g, s["sigma"][()], s["reason"][()]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--strains", default="0.01,0.05,0.1,0.5")
    ap.add_argument("sets", nargs="+", help="LABEL=GLOB")
    args = ap.parse_args()
    strains = [float(x) for x in args.strains.split(",")]
    print("| scene | n | " + " | ".join(f"G({g:g})" for g in strains) + " | unconverged steps |")
    print("|---|---|" + "---|" * len(strains) + "---|")
    for spec in args.sets:
        label, pattern = spec.split("=", 1)
        runs = [r for r in (load(p) for p in sorted(glob.glob(pattern))) if r is not None]
        if not runs:
            print(f"{label}: no complete runs match {pattern}", file=sys.stderr)
            continue
        cells = []
        for target in strains:
            values = []
            for gamma, g, _, _ in runs:
                k = int(np.argmin(np.abs(gamma - target)))
                if abs(gamma[k] - target) < 1e-9:
                    values.append(g[k])
            m, se = mean_se(values) if values else (float("nan"), float("nan"))
            cells.append(f"{m:.4g} ± {se:.2g}")
        bad = sum(int(np.sum(r[3] <= 0)) for r in runs)
        print(f"| {label} | {len(runs)} | " + " | ".join(cells) + f" | {bad} |")


if __name__ == "__main__":
    main()
