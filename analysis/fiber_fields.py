"""Bond- and node-resolved fiber fields of one realisation (paper, Methods "Mechanical and
structural observables"; Figs. 3c, 4e, 5e, S1, S2, S6, S9).

Bond tension T = K_S (l - l0) > 0 when stretched, with l0 the bond's length in the initial
lattice (/network/positions) and bond vectors by the minimum image in x and y. Distances to a
spheroid use the cavities (x, y, z, R): the distance of a point from the nearest spheroid
surface is min_c |p - c| - R_c (minimum image in x, y). A bond is buckled where the angle of
its triplet at the middle node is below 150 degrees (straight = 180); R_b uses the centres of
the marked bonds, both bonds of such a triplet.
"""
import h5py
import numpy as np

from run_file_options import numeric_option

BUCKLED_DEGREES = 150.0


def minimum_image(d, box):
    d = np.array(d, dtype=float)
    d[..., :2] -= box * np.round(d[..., :2] / box)
    return d


class FiberState:
    """Fiber nodes of one realisation at one recorded step (a snapshot)."""

    def __init__(self, realisation, step):
        self.realisation = realisation
        with h5py.File(realisation.path, "r") as f:
            net = f["network"]
            self.n_fiber = int(net.attrs["N_n"])
            self.lattice = net["positions"][()]
            self.bonds = net["bonds"][()]
            self.triplets = net["triplets"][()]
            self.fixed = net["fixed"][()].astype(bool)
            group = f[f"snapshots/step_{step:04d}"]
            self.all_positions = group["positions"][()]
            self.k_s = numeric_option(f, "network_ks")
        self.positions = self.all_positions[: self.n_fiber]
        self.box = realisation.box
        self.cavities = realisation.cavities

    def bond_vectors(self, x):
        return minimum_image(x[self.bonds[:, 1]] - x[self.bonds[:, 0]], self.box)

    def tension(self):
        l0 = np.linalg.norm(self.bond_vectors(self.lattice), axis=1)
        return self.k_s * (np.linalg.norm(self.bond_vectors(self.positions), axis=1) - l0)

    def bond_midpoints(self):
        x = self.positions
        return x[self.bonds[:, 0]] + 0.5 * self.bond_vectors(x)

    def distance_to_surface(self, points):
        """Distance of each point from the nearest spheroid surface (inf without cavities)."""
        if len(self.cavities) == 0:
            return np.full(len(points), np.inf)
        d = [np.linalg.norm(minimum_image(points - c[:3], self.box), axis=1) - c[3] for c in self.cavities]
        return np.min(d, axis=0)

    def distance_to_centre(self, points):
        d = [np.linalg.norm(minimum_image(points - c[:3], self.box), axis=1) for c in self.cavities]
        return np.min(d, axis=0)

    def triplet_angles(self):
        x = self.positions
        a = minimum_image(x[self.triplets[:, 0]] - x[self.triplets[:, 1]], self.box)
        b = minimum_image(x[self.triplets[:, 2]] - x[self.triplets[:, 1]], self.box)
        cos = np.sum(a * b, axis=1) / (np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1))
        return np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))

    def buckled_sites(self):
        """Positions of the middle nodes of buckled triplets."""
        return self.positions[self.triplets[self.triplet_angles() < BUCKLED_DEGREES, 1]]

    def marked_bond_centres(self):
        """Centres of the marked bonds (paper, Methods: both bonds of every triplet whose angle is
        below 150 degrees), each bond once."""
        index = {tuple(sorted(b)): k for k, b in enumerate(self.bonds.tolist())}
        buckled = self.triplets[self.triplet_angles() < BUCKLED_DEGREES]
        marked = sorted({index[tuple(sorted(pair))] for t in buckled.tolist() for pair in ((t[0], t[1]), (t[1], t[2]))})
        return self.bond_midpoints()[np.array(marked, dtype=int)]


def tension_profile(state, bin_width=1.0, max_distance=None):
    """Mean bond tension in shells of distance from the nearest spheroid surface: (edges, mean)."""
    d = state.distance_to_surface(state.bond_midpoints())
    top = max_distance if max_distance is not None else state.realisation.height / 2
    edges = np.arange(0.0, top + bin_width, bin_width)
    t = state.tension()
    which = np.digitize(d, edges) - 1
    mean = np.array([t[which == k].mean() if np.any(which == k) else np.nan for k in range(len(edges) - 1)])
    return edges, mean


def translation(realisation, step):
    """Reference positions and the total displacement x(gamma) - x(0) of the fiber nodes between
    the snapshots at step 0 and `step` (paper, Methods: the translation maps show total, not
    affine-subtracted, displacements)."""
    start, end = FiberState(realisation, 0), FiberState(realisation, step)
    return start.positions, end.positions - start.positions
