"""analysis/run_diff.py on two small synthetic run files: identical ones, a changed value, a
changed shape; NaN equals NaN and timings are ignored; each file's builds are named."""
import os
import sys
import tempfile
import unittest

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "analysis"))
from run_diff import builds, differences  # noqa: E402


def write(path, e_total, positions, seconds):
    with h5py.File(path, "w") as f:
        f["steps/E_total"] = e_total
        f["steps/G"] = np.array([np.nan, 0.05])
        f["steps/wall_seconds"] = seconds
        f["configuration/latest"] = positions


class RunDiff(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        self.a = os.path.join(self.dir, "a.h5")
        write(self.a, np.array([1.0, 2.0]), np.zeros((3, 3)), np.array([0.1, 0.2]))

    def diff(self, **changes):
        b = os.path.join(self.dir, "b.h5")
        args = dict(e_total=np.array([1.0, 2.0]), positions=np.zeros((3, 3)), seconds=np.array([0.3, 0.4]))
        args.update(changes)
        write(b, **args)
        with h5py.File(self.a) as fa, h5py.File(b) as fb:
            return differences(fa, fb)

    def test_identical_apart_from_timings_and_nan(self):
        self.assertEqual(self.diff(), [])

    def test_a_changed_value_names_its_dataset_and_size(self):
        found = self.diff(e_total=np.array([1.0, 2.0 * (1 + 1e-15)]))
        self.assertEqual(len(found), 1)
        self.assertIn("steps/E_total", found[0])
        self.assertIn("relative", found[0])

    def test_builds_are_named(self):
        with h5py.File(self.a, "a") as f:
            self.assertEqual(builds(f), "unrecorded")
            f.attrs["builds"] = np.bytes_("abc123,def456")
            self.assertEqual(builds(f), "abc123,def456")

    def test_a_changed_shape(self):
        found = self.diff(positions=np.zeros((4, 3)))
        self.assertEqual(found, ["configuration/latest: shape (3, 3) against (4, 3)"])


if __name__ == "__main__":
    unittest.main()
