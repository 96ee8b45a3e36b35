"""Unit tests of the figure jobs' field analysis (analysis/fiber_fields.py, snapshot_xdmf.py,
ensemble.py) on a hand-made run file whose answers follow from its geometry (run by ctest)."""
import os
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "analysis"))
from ensemble import Condition, RunFile  # noqa: E402
from fiber_fields import FiberState, tension_profile, translation  # noqa: E402
from realisation_summary import SummaryStore  # noqa: E402
from snapshot_xdmf import write_snapshot  # noqa: E402

BOX, K_S = 10.0, 4.0
# Lattice: a straight three-node fiber along x through the periodic boundary (node 2 sits at
# x = 4.5, node 0 at x = -4.5: bond 2-0 has length 1 by the minimum image) and a lone bond.
LATTICE = np.array([[-4.5, 0.0, 2.0], [-3.5, 0.0, 2.0], [4.5, 0.0, 2.0], [0.0, 3.0, 0.0], [0.0, 4.0, 0.0]])
BONDS = np.array([[0, 1], [2, 0], [3, 4]])
TRIPLETS = np.array([[2, 0, 1]])


def write_run(path, positions_at_step, gammas):
    with h5py.File(path, "w") as f:
        f.attrs["complete"] = 1
        f.attrs["realization"] = 0
        f.attrs["options"] = f"-box_side {BOX} -network_ks {K_S}"
        net = f.create_group("network")
        net.attrs.update({"N_n": len(LATTICE), "L": BOX, "H": 8.0, "V_norm": 512.0})
        net["positions"], net["bonds"], net["triplets"] = LATTICE, BONDS, TRIPLETS
        net["fixed"] = np.zeros(len(LATTICE), dtype=np.int64)
        net["cavities"] = np.array([[0.0, 0.0, 0.0, 1.0]])
        steps = f.create_group("steps")
        steps["gamma"] = np.array(gammas)
        steps["E_FB"] = 2.0 * np.array(gammas) ** 2
        steps["sigma"] = np.full(len(gammas), -1e-3)
        f["snapshots/steps"] = np.arange(len(positions_at_step))
        for k, x in enumerate(positions_at_step):
            f[f"snapshots/step_{k:04d}/positions"] = x


class FiberFields(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        bent = LATTICE.copy()
        bent[1] = bent[0] + [np.cos(np.radians(60)), np.sin(np.radians(60)), 0.0]  # 120 degrees at node 0
        bent[4] = [0.0, 4.5, 0.0]  # lone bond stretched by 0.5
        sheared = bent.copy()
        sheared[:, 1] += 0.1 * sheared[:, 2]  # affine shear by gamma = 0.1 ...
        sheared[3] += [0.0, 0.0, 0.3]  # ... plus one nonaffine move
        os.makedirs(os.path.join(self.dir, "c"))
        write_run(os.path.join(self.dir, "c", "run.h5"), [bent, sheared], [0.0, 0.1])
        self.run = RunFile(os.path.join(self.dir, "c", "run.h5"))
        self.condition = Condition.load("c", SummaryStore(os.path.join(self.dir, "store")), runs=self.dir)

    def test_tension_of_a_stretched_bond_and_the_periodic_one(self):
        t = FiberState(self.run, 0).tension()
        np.testing.assert_allclose(t, [0.0, 0.0, K_S * 0.5], atol=1e-12)  # bent bond keeps its length 1

    def test_buckled_site_and_distances(self):
        state = FiberState(self.run, 0)
        np.testing.assert_allclose(state.triplet_angles(), [120.0], atol=1e-9)
        sites = state.buckled_sites()
        np.testing.assert_allclose(sites, [LATTICE[0]])
        # node 0 at (-4.5, 0, 2): distance from the unit cavity at the origin, no wrap needed
        np.testing.assert_allclose(state.distance_to_surface(sites), [np.hypot(4.5, 2.0) - 1.0])
        # a point at x = 4.9 is 0.1 from x = -5 +- 10: the minimum image is used
        np.testing.assert_allclose(state.distance_to_centre(np.array([[4.9, 0.0, 0.0]])), [4.9])

    def test_marked_bonds_are_both_bonds_of_the_buckled_triplet(self):
        state = FiberState(self.run, 0)
        centres = state.marked_bond_centres()
        # bond 0 (0-1) and bond 1 (2-0, across the boundary: its centre is x = 5, i.e. -5)
        bent1 = LATTICE[0] + [np.cos(np.radians(60)), np.sin(np.radians(60)), 0.0]
        np.testing.assert_allclose(centres, [0.5 * (LATTICE[0] + bent1), [5.0, 0.0, 2.0]], atol=1e-12)
        np.testing.assert_allclose(state.distance_to_centre(centres)[1], np.hypot(5.0, 2.0))

    def test_tension_profile_bins_the_stretched_bond(self):
        edges, mean = tension_profile(FiberState(self.run, 0), bin_width=1.0, max_distance=4.0)
        # the lone bond's midpoint (0, 3.75, 0) lies 2.75 from the surface: bin [2, 3)
        self.assertAlmostEqual(mean[2], K_S * 0.5)
        self.assertTrue(np.isnan(mean[0]))

    def test_translation_is_the_total_displacement(self):
        x0, u = translation(self.run, 1)
        expected = np.zeros_like(u)
        expected[:, 1] = 0.1 * x0[:, 2]  # the affine shear is kept (paper, Methods) ...
        expected[3, 2] = 0.3             # ... with the nonaffine move
        np.testing.assert_allclose(u, expected, atol=1e-12)

    def test_condition_modulus_by_the_gradient_rule(self):
        # E = 2 gamma^2 on (0, 0.1): one-sided slope 0.2 at gamma = 0.1, G = 0.2 / (512 * 0.1)
        self.assertAlmostEqual(self.condition.at("G", 0.1)[0], 0.2 / (512 * 0.1))

    def test_paraview_file_is_consistent(self):
        stem = os.path.join(self.dir, "snap")
        write_snapshot(self.run, 0, stem)
        root = ET.parse(stem + ".xdmf").getroot()
        with h5py.File(stem + ".h5", "r") as f:
            for item in root.iter("DataItem"):
                name = item.text.split(":")[1]
                self.assertEqual(list(f[name].shape), [int(d) for d in item.attrib["Dimensions"].split()][: f[name].ndim])
            # the bond across the periodic boundary is left out of the picture: two of three remain
            self.assertEqual(f["fibers/cells"].shape, (2, 2))


if __name__ == "__main__":
    unittest.main()
