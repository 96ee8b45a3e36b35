#!/usr/bin/python3
"""Where the fiber prestress of a relaxed state comes from (docs/design/composite.md, "Prestress budget").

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

It also prints the linkers' own load on the matrix: the trace of their force dipole on the fiber
nodes, D_L = sum_i r_i.F^L_i, with F^L_i = -(stretching + bending force) at a free node (force
balance) and r_i its minimum-image position from the nearest cavity centre, summed over the free
nodes within LINKER_REACH of a cavity surface (where linkers attach; further out F^L is the
relaxation's residual). The free-node part is -D_L / V_norm up to the bending forces, so a
network that ended in neither walls nor periodic bonds would carry sum_b T l = D_L exactly
(sigma V_norm / D_L = -1, whatever its elasticity); what the ratio adds to that is the load the
fixed layers and the periodic bonds take up: how strongly the matrix amplifies the linkers' load.
"""
import sys

import h5py
import numpy as np

from run_file_options import numeric_option

LINKER_REACH = 2.0  # fiber nodes this far outside a cavity surface hold the linkers


class State:
    """The fiber network of one run file in one stored state, with its stretching and bending
    forces."""

    def __init__(self, path, state):
        with h5py.File(path, "r") as f:
            net = f["network"]
            self.box, self.v_norm = float(net.attrs["L"]), float(net.attrs["V_norm"])
            ks, kb = numeric_option(f, "network_ks"), numeric_option(f, "network_kb")
            self.bonds, x0 = net["bonds"][()], net["positions"][()]
            triplets, self.fixed = net["triplets"][()], net["fixed"][()].astype(bool)
            self.cavities = net["cavities"][()] if "cavities" in net else np.zeros((0, 4))
            self.x = f[f"configuration/{state}"][()][: len(x0)]
            self.sigma = float(f["steps/sigma"][-1 if state == "latest" else 0])
        x, b = self.x, self.bonds
        self.raw = x[b[:, 1]] - x[b[:, 0]]
        self.d = self.minimum_image(self.raw)
        length = np.linalg.norm(self.d, axis=1)
        rest = np.linalg.norm(self.minimum_image(x0[b[:, 1]] - x0[b[:, 0]]), axis=1)
        self.fb = (ks * (length - rest) / length)[:, None] * self.d  # on the first node, towards the second
        self.stretching = np.zeros_like(x)
        np.add.at(self.stretching, b[:, 0], self.fb)
        np.add.at(self.stretching, b[:, 1], -self.fb)
        self.bending = -self.bend_gradient(triplets, kb)

    def minimum_image(self, d):
        d = d.copy()
        d[..., :2] -= self.box * np.round(d[..., :2] / self.box)
        return d

    def bend_gradient(self, t, kb):
        """Gradient of (K_B/2) sum (1 + cos theta)^2, as lib/energy/bend_term.cpp."""
        x = self.x
        a, b = self.minimum_image(x[t[:, 0]] - x[t[:, 1]]), self.minimum_image(x[t[:, 2]] - x[t[:, 1]])
        aa, bb, ab = (a * a).sum(1), (b * b).sum(1), (a * b).sum(1)
        inv = 1 / np.sqrt(aa * bb)
        q = kb * (1 + ab * inv) * inv
        ga = q[:, None] * (b - (ab * bb * inv * inv)[:, None] * a)
        gb = q[:, None] * (a - (ab * aa * inv * inv)[:, None] * b)
        g = np.zeros_like(x)
        np.add.at(g, t[:, 0], ga)
        np.add.at(g, t[:, 2], gb)
        np.add.at(g, t[:, 1], -(ga + gb))
        return g

    def parts(self):
        """The exact split of sigma, each part in units of sigma."""
        virial = -(self.x * self.stretching).sum(axis=1)
        parts = {"free nodes (linker and bending dipole)": virial[~self.fixed].sum(),
                 "fixed layers (their reactions)": virial[self.fixed].sum(),
                 "bonds across the periodic x/y boundaries": ((self.d - self.raw) * self.fb).sum()}
        return {k: -v / self.v_norm for k, v in parts.items()}

    def linker_dipole(self):
        """D_L / V_norm (None without cavities)."""
        if len(self.cavities) == 0:
            return None
        r = self.minimum_image(self.x[:, None, :] - self.cavities[None, :, :3])
        outside = np.linalg.norm(r, axis=2) - self.cavities[None, :, 3]
        nearest = np.argmin(outside, axis=1)
        nodes = np.arange(len(self.x))
        near = (outside[nodes, nearest] < LINKER_REACH) & ~self.fixed
        linker_force = -(self.stretching + self.bending)
        return float((r[nodes, nearest][near] * linker_force[near]).sum()) / self.v_norm


def budget(path, state="latest"):
    """sigma as recorded for the state, its parts, and D_L / V_norm; state: latest (the last step)
    or reference (the relaxed gamma = 0 state)."""
    s = State(path, state)
    return s.sigma, s.parts(), s.linker_dipole()


def main():
    for path in sys.argv[1:]:
        recorded, parts, dipole = budget(path)
        print(f"{path}: sigma = {recorded:.4e} (recorded), {sum(parts.values()):.4e} (sum of the parts)")
        for name, value in parts.items():
            print(f"  {name:45s} {value:+.4e}")
        if dipole is not None:
            print(f"  {'linker dipole D_L / V_norm':45s} {dipole:+.4e}   sigma V_norm / D_L = {recorded / dipole:.3g}")


if __name__ == "__main__":
    main()
