"""analysis/ensemble_status.py on a synthetic condition: finished and unfinished run files (one
still pretreating), the CPU time of those that record it, the builds and the summaries stored."""
import os
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "analysis"))
from ensemble_status import condition_status  # noqa: E402


def write(path, complete, gamma, cpu=None, builds=None):
    with h5py.File(path, "w") as f:
        f.attrs["complete"] = int(complete)
        if cpu is not None:
            f.attrs["cpu_seconds"] = cpu
        if builds is not None:
            f.attrs["builds"] = np.bytes_(builds)
        f["steps/gamma"] = np.asarray(gamma, dtype=float)


class EnsembleStatus(unittest.TestCase):
    def test_a_condition_in_progress(self):
        with tempfile.TemporaryDirectory() as top:
            runs, store = os.path.join(top, "runs"), os.path.join(top, "store")
            condition = os.path.join(runs, "solid-active-1xR3")
            os.makedirs(condition)
            os.makedirs(os.path.join(store, "solid-active-1xR3"))
            open(os.path.join(store, "solid-active-1xR3", "r0000.json"), "w").close()
            write(os.path.join(condition, "run-r0000.h5"), True, [0.0, 0.005, 0.01], cpu=1800.0, builds="abc")
            write(os.path.join(condition, "run-r0001.h5"), False, [0.0, 0.005], cpu=900.0, builds="abc,def")
            write(os.path.join(condition, "run-r0002.h5"), False, [])  # pretreating, from before CPU time was recorded
            row = condition_status(condition, store)
            self.assertEqual(row, {"condition": "solid-active-1xR3", "complete": 1, "unfinished": ["γ = 0.005", "pretreating"],
                                   "cpu_hours": 0.75, "cpu_partial": True, "builds": ["abc", "def", "unrecorded"], "summarised": 1})
            out = subprocess.run([sys.executable, os.path.join(here, "..", "..", "analysis", "ensemble_status.py"), runs, "--store", store],
                                 check=True, capture_output=True, text=True).stdout
            self.assertIn("solid-active-1xR3", out)
            self.assertIn("0.75+", out)
            self.assertIn("1 conditions, 1 realisations done, 2 unfinished, 0.75 CPU hours recorded", out)


if __name__ == "__main__":
    unittest.main()
