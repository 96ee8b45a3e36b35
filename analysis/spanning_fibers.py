#!/usr/bin/python3
"""The plate-to-plate fibers of a run's network and the stretching energy they must carry
(docs/design/network.md, "Spanning fibers").

usage: analysis/spanning_fibers.py RUN.h5 [...]

A fiber is a straight lattice line. A line along (0, s, 1) that survives dilution unbroken from
the fixed layer z = -H/2 to z = +H/2 joins two fixed nodes H apart in z and s*H apart in y. The
yz shear moves its ends apart to s*H + gamma*H in y, whatever the free nodes do, so its n = H/2
bonds (z step 2 each) carry at least the energy of a uniformly stretched chain:
  E_1(gamma) = K_S / (2 n) * (max(0, L(gamma) - L(0)))^2,  L(gamma) = H sqrt((s + gamma)^2 + 1).
For s = +1 the line is stretched (positive gamma); for s = -1 it is shortened and can buckle, so it
adds nothing to the floor. E_FB(gamma) >= N_+ E_1(gamma) is a bound independent of the
relaxation; the script prints it next to the recorded E_FB and the moduli that follow from both
(numpy.gradient, as analysis/modulus.py and the paper).
"""
import sys

import h5py
import numpy as np

import fits
from run_file_options import numeric_option


def plate_to_plate_lines(bonds, x0, fixed, box, height):
    """Number of unbroken (0, +1, 1) and (0, -1, 1) lines from z = -H/2 to z = +H/2."""
    d = x0[bonds[:, 1]] - x0[bonds[:, 0]]
    d[:, :2] -= box * np.round(d[:, :2] / box)
    step = {}
    for (a, b), (dx, dy, dz) in zip(bonds, np.rint(d / 2).astype(int)):
        if dx == 0 and dy != 0 and dz != 0:  # a (0, +-1, +-1) bond; orient it upwards
            up, down = (a, b) if dz > 0 else (b, a)
            step[(up, dy * dz)] = down
    counts = {}
    bottom = np.flatnonzero(fixed & np.isclose(x0[:, 2], -height / 2))
    for s in (1, -1):
        count = 0
        for node in bottom:
            while (node, s) in step:
                node = step[(node, s)]
            count += bool(np.isclose(x0[node, 2], height / 2))
        counts[s] = count
    return counts


def floor_modulus(gamma, stretched, ks, height, v_norm):
    """G(gamma) of the floor N_+ E_1(gamma), by the rule G is taken from E_FB with."""
    return fits.apparent_modulus(gamma, stretched * stretched_line_energy(np.asarray(gamma, dtype=float), ks, height), v_norm)


def stretched_line_energy(gamma, ks, height):
    rest, n = height * np.sqrt(2.0), height / 2.0
    extension = np.maximum(0.0, height * np.sqrt((1.0 + gamma) ** 2 + 1.0) - rest)
    return ks / (2.0 * n) * extension ** 2


def report(path):
    with h5py.File(path, "r") as f:
        net = f["network"]
        box, height, v_norm = (float(net.attrs[k]) for k in ("L", "H", "V_norm"))
        ks = numeric_option(f, "network_ks")
        counts = plate_to_plate_lines(net["bonds"][()], net["positions"][()],
                                      net["fixed"][()].astype(bool), box, height)
        gamma, energy = f["steps/gamma"][()], f["steps/E_FB"][()]
    floor = counts[1] * stretched_line_energy(gamma, ks, height)
    print(f"{path}: plate-to-plate lines (0,+1,1): {counts[1]} (stretched), (0,-1,1): {counts[-1]}")
    print(f"  {'gamma':>7s} {'E_FB':>12s} {'floor':>12s} {'G':>9s} {'G_floor':>9s}")
    moduli = [fits.apparent_modulus(gamma, e, v_norm) for e in (energy, floor)]
    for row in zip(gamma, energy, floor, *moduli):
        print("  {:7.4f} {:12.5e} {:12.5e} {:9.4f} {:9.4f}".format(*row))
    return counts


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for path in sys.argv[1:]:
        report(path)


if __name__ == "__main__":
    main()
