"""Unit tests of analysis/kernel_recheck.py's verdicts on synthetic pairs (run by ctest)."""
import os
import sys
import unittest

here = os.path.dirname(__file__)
sys.path.insert(0, os.path.join(here, "..", "..", "analysis"))
import kernel_recheck as kr  # noqa: E402


def cells(text, condition, label):
    row = next(r for r in text.splitlines() if r.startswith(f"| {condition} | {label} |"))
    return [c.strip() for c in row.strip("|").split("|")]


class Verdicts(unittest.TestCase):
    def test_identical_within_and_moved(self):
        table = []
        for i, g in enumerate((0.02, 0.04, 0.06)):  # committed G: mean 0.04, SE 0.0115
            table.append(("voided", i, "G01", g, g))                # bit-identical
            table.append(("passive", i, "G01", g, g + 1e-4))        # shifted far below the SE
            table.append(("active", i, "G01", g, g + 0.05))         # shifted by four SE
        text = kr.report(table, "loop_cut/1xR4.77-solid", "test")
        self.assertEqual(cells(text, "voided", "G(0.01)")[-1], "identical")
        passive = cells(text, "passive", "G(0.01)")
        self.assertEqual(passive[-1], "within SE")
        self.assertEqual(passive[2], "3")
        self.assertEqual(cells(text, "active", "G(0.01)")[-1], "moved")
        self.assertEqual(float(passive[-2]), 0.005)  # largest relative difference: 1e-4 / 0.02


if __name__ == "__main__":
    unittest.main()
