"""Unit tests of analysis/figure_panels.py helpers that decide what a figure claims (run by ctest)."""
import os
import sys
import unittest

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "analysis"))
import figure_panels as fp  # noqa: E402


class ShowsPaperValues(unittest.TestCase):
    def figure(self):
        fig, ax = plt.subplots()
        self.addCleanup(plt.close, fig)
        ax.errorbar([0.01, 0.02], [1.0, 2.0], yerr=[0.1, 0.1], marker="o", color="C3")  # ours, even in a reddish colour
        ax.axvspan(0.0, 0.005, alpha=0.2)
        return fig, ax

    def test_our_curves_alone_claim_no_paper_values(self):
        fig, _ = self.figure()
        self.assertFalse(fp.shows_paper_values(fig))

    def test_a_paper_marker_is_seen(self):
        fig, ax = self.figure()
        ax.plot([0.01], [1.5], **fp.PAPER_STYLE)
        self.assertTrue(fp.shows_paper_values(fig))

    def test_a_marker_line_with_no_finite_value_is_not_a_paper_value(self):
        # Table I plots the paper's value of every drawn condition, NaN where it gives none.
        fig, ax = self.figure()
        ax.plot([0, 1], [np.nan, np.nan], **fp.PAPER_STYLE)
        self.assertFalse(fp.shows_paper_values(fig))

    def test_a_paper_outline_is_seen(self):
        # the paper's R_b drawn as a circle on a snapshot
        fig, ax = self.figure()
        ax.add_patch(matplotlib.patches.Circle((0, 0), 3.0, fill=False, color=fp.PAPER_COLOR))
        self.assertTrue(fp.shows_paper_values(fig))

    def test_a_paper_marker_in_an_inset_is_seen(self):
        fig, ax = self.figure()
        ax.inset_axes([0.6, 0.6, 0.3, 0.3]).plot([8], [0.88], **fp.PAPER_STYLE)
        self.assertTrue(fp.shows_paper_values(fig))


if __name__ == "__main__":
    unittest.main()
