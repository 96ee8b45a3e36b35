#!/usr/bin/python3
"""Where the fiber prestress of a relaxed state comes from (docs/composite.md, "Prestress budget").

usage: analysis/prestress_budget.py RUN.h5 [...]

The prestress is sigma = -(1/V_norm) sum_bonds T l (paper, Methods), with T = K_S (l - l0) and
the minimum-image bond vector d. With F_i the stretching force on node i, the bond sum splits
exactly into
  sum_b T l = sum_b d.f_b = -sum_i x_i.F_i (free nodes) - sum_i x_i.F_i (fixed nodes)
              + sum_b (d_b - raw_b).f_b (bonds across the periodic x/y boundaries),
where raw_b is the difference of the stored (unwrapped) positions. At a relaxed free node the
stretching force balances the linker and bending forces, so the free-node part is the dipole of
those forces; the fixed-node part is the reaction of the fixed layers; the periodic part is the
tension the matrix carries through the box. Prints each part in units of sigma.
"""
import re
import sys

import h5py
import numpy as np


def option(f, name, default):
    found = re.search(rf"-{name} (\S+)", f.attrs["options"].decode())
    return float(found.group(1)) if found else default


def budget(path, state="latest"):
    """sigma as recorded for the state and its parts; state: latest (the last step) or
    reference (the relaxed gamma = 0 state)."""
    with h5py.File(path, "r") as f:
        net = f["network"]
        box, v_norm = float(net.attrs["L"]), float(net.attrs["V_norm"])
        ks = option(f, "network_ks", 10.0)
        bonds, x0, fixed = net["bonds"][()], net["positions"][()], net["fixed"][()].astype(bool)
        x = f[f"configuration/{state}"][()][: len(x0)]
        recorded = float(f["steps/sigma"][-1 if state == "latest" else 0])
    def minimum_image(d):
        d = d.copy()
        d[:, :2] -= box * np.round(d[:, :2] / box)
        return d
    raw = x[bonds[:, 1]] - x[bonds[:, 0]]
    d = minimum_image(raw)
    length = np.linalg.norm(d, axis=1)
    rest = np.linalg.norm(minimum_image(x0[bonds[:, 1]] - x0[bonds[:, 0]]), axis=1)
    fb = (ks * (length - rest) / length)[:, None] * d  # on the first node, towards the second
    force = np.zeros_like(x)
    np.add.at(force, bonds[:, 0], fb)
    np.add.at(force, bonds[:, 1], -fb)
    virial = -(x * force).sum(axis=1)
    parts = {"free nodes (linker and bending dipole)": virial[~fixed].sum(),
             "fixed layers (their reactions)": virial[fixed].sum(),
             "bonds across the periodic x/y boundaries": ((d - raw) * fb).sum()}
    return recorded, {k: -v / v_norm for k, v in parts.items()}


def main():
    for path in sys.argv[1:]:
        recorded, parts = budget(path)
        print(f"{path}: sigma = {recorded:.4e} (recorded), {sum(parts.values()):.4e} (sum of the parts)")
        for name, value in parts.items():
            print(f"  {name:45s} {value:+.4e}")


if __name__ == "__main__":
    main()
