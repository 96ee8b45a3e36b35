"""Unit tests of analysis/spanning_fibers.py on a hand-made lattice whose plate-to-plate lines
and their least stretching energy follow from its geometry (run by ctest)."""
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "analysis"))
from spanning_fibers import plate_to_plate_lines, stretched_line_energy  # noqa: E402

BOX, HEIGHT = 8.0, 6.0  # fixed layers at z = -3 and 3, three bonds of z step 2 per line
# Four lattice lines of four nodes from z = -3 to z = 3: along (0, 1, 1) through the periodic y
# boundary (x = 0), along (0, -1, 1) (x = 2), along (0, 1, 1) with its middle bond diluted
# (x = 4), and along (1, 0, 1), which the yz shear does not stretch at first order.
LINES = {
    "up": [(0, 0, -3), (0, 2, -1), (0, 4, 1), (0, -2, 3)],
    "down": [(2, 0, -3), (2, -2, -1), (2, 4, 1), (2, 2, 3)],
    "broken": [(4, 0, -3), (4, 2, -1), (4, 4, 1), (4, -2, 3)],
    "xz": [(-4, -4, -3), (-2, -4, -1), (0, -4, 1), (2, -4, 3)],
}


def lattice():
    positions, bonds = [], []
    for name, nodes in LINES.items():
        first = len(positions)
        positions += nodes
        for k in range(3):
            if not (name == "broken" and k == 1):
                bonds.append((first + k + 1, first + k) if k % 2 else (first + k, first + k + 1))
    x0 = np.array(positions, dtype=float)
    fixed = np.isclose(np.abs(x0[:, 2]), HEIGHT / 2)
    return np.array(bonds), x0, fixed


class PlateToPlateLines(unittest.TestCase):
    def test_counts_the_unbroken_lines_of_each_direction(self):
        bonds, x0, fixed = lattice()
        self.assertEqual(plate_to_plate_lines(bonds, x0, fixed, BOX, HEIGHT), {1: 1, -1: 1})

    def test_least_energy_is_the_uniformly_stretched_chain(self):
        # gamma = 0.1: the ends move from 6 apart in y to 6.6, at 6 apart in z.
        extension = np.hypot(6.6, 6.0) - np.hypot(6.0, 6.0)
        self.assertAlmostEqual(stretched_line_energy(0.1, 10.0, HEIGHT), 10.0 * extension**2 / (2 * 3), places=12)
        self.assertEqual(stretched_line_energy(-0.1, 10.0, HEIGHT), 0.0)  # shortened: it can buckle


if __name__ == "__main__":
    unittest.main()
