"""Unit tests of analysis/network_readings.py on synthetic summaries with known answers: the
paired statistics, the bootstrap interval, and that the report keeps realisations whose run
files are gone (run by ctest)."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

here = os.path.dirname(__file__)
sys.path.insert(0, os.path.join(here, "..", "..", "analysis"))
import network_readings as nr  # noqa: E402


def composite_row(sigma, g):
    return {"sigma0": sigma, "G01": g, "budget": {"free": sigma / 4, "fixed": sigma / 4, "periodic": sigma / 2}}


def summary():
    """Three paired realisations of loop_cut 1 x R4.77 solid with active = 100 x passive in each,
    and a fourth active run without its partners (it must not enter the paired table)."""
    runs = {"voided": {}, "passive": {}, "active": {}}
    for i, s in enumerate((-1e-5, -2e-5, -3e-5)):
        runs["voided"][str(i)] = composite_row(0.0, 0.010 + i * 0.01)
        runs["passive"][str(i)] = composite_row(s, 0.011 + i * 0.01)
        runs["active"][str(i)] = composite_row(100 * s, 0.020 + i * 0.01)
    runs["active"]["3"] = composite_row(-1.0, 1.0)
    entry = {f"1xR4.77-solid/{c}": rows for c, rows in runs.items()}
    entry["intact"] = {str(i): {"p": 0.91, "z": 3.43, "z_bulk": 3.58, "N_plus": n, "loops_cut": 170, "G01": 0.0112 * n,
                                "retained_fraction": 0.896} for i, n in enumerate((3, 5))}
    return {"loop_cut": entry}


class Report(unittest.TestCase):
    def test_bootstrap_ratio_of_exactly_proportional_pairs_is_exact(self):
        r, ci = nr.bootstrap_ratio([-1e-3, -2e-3, -3e-3], [-1e-5, -2e-5, -3e-5])
        self.assertAlmostEqual(r, 100.0)
        self.assertAlmostEqual(ci[0], 100.0)
        self.assertAlmostEqual(ci[1], 100.0)

    def test_bootstrap_interval_covers_the_spread_of_the_ratios(self):
        r, ci = nr.bootstrap_ratio([2.0, 4.0, 6.0, 8.0], [1.0, 1.0, 1.0, 1.0])
        self.assertAlmostEqual(r, 5.0)
        self.assertTrue(2.0 <= ci[0] < 5.0 < ci[1] <= 8.0)

    def test_an_interval_does_not_depend_on_the_rows_before_it(self):
        spread = summary()
        spread["loop_cut"]["1xR4.77-solid/active"]["1"]["sigma0"] *= 1.5  # a ratio with a non-trivial interval
        alone = nr.composite_table(spread, "1xR4.77")
        with_literal = nr.composite_table({"literal": spread["loop_cut"], **spread}, "1xR4.77")
        row = next(r for r in alone if r.startswith("| loop cut"))
        self.assertIn(row, with_literal)

    def test_composite_row_is_paired_and_differences_are_per_realisation(self):
        table = nr.composite_table(summary(), "1xR4.77")
        row = next(r for r in table if r.startswith("| loop cut"))
        cells = [c.strip() for c in row.strip("|").split("|")]
        self.assertEqual(cells[2], "3")                       # the unpaired fourth active run is left out
        self.assertTrue(cells[5].startswith("100 [100, 100]"))  # sigma_act / sigma_pass
        self.assertEqual(cells[6], "0.61 , 0.95")  # sigma_pass, sigma_act over the paper's: -2e-5 / -3.3e-5, -2e-3 / -2.11e-3
        for cell, expected in ((cells[10], 0.001), (cells[11], 0.009)):  # the same difference in every pair
            mean, se = (float(v) for v in cell.split("±"))
            self.assertAlmostEqual(mean, expected, places=12)
            self.assertLess(se, 1e-12)

    def test_scorecard_counts_only_what_was_measured(self):
        row = next(r for r in nr.scorecard(summary()) if r.startswith("| loop cut"))
        # p, z (3.58 vs 3.6) and G(0.01) (0.0448 vs 0.05) hold; solid sigma_pass 0.61x and sigma_act
        # 0.95x of the paper's, sigma ratio 100 vs 64 (1.6x): 4 of 6 (the fluid state is not measured).
        self.assertTrue(row.endswith("| 4 of the 6 measured |"), row)

    def test_additivity_is_the_ratio_of_paired_means_over_eight(self):
        s = {"loop_cut": {"1xR3-solid/active": {"0": {"sigma0": -1e-3}, "1": {"sigma0": -2e-3}, "2": {"sigma0": -9.0}},
                          "8xR3-solid/active": {"0": {"sigma0": -8e-3}, "1": {"sigma0": -12e-3}}}}
        row = nr.additivity_table(s)[2]
        self.assertIn("| 2 |", row)          # realisation 2 has no 8 x R3 partner
        self.assertIn("| 0.833 [", row)      # -0.01 / (8 x -0.0015)
        self.assertTrue(row.endswith("| 0.88 |"), row)  # the paper's 7.14e-3 / (8 x 1.01e-3)

    def test_missing_tasks_are_those_the_summary_lacks(self):
        s = summary()
        # Realisations 0-2 are complete; 3 has only its active run, so its pair and voided control run again.
        self.assertEqual(nr.missing_tasks(s, "loop_cut", "1xR4.77-solid", 5), ["pair 3", "voided 3", "pair 4", "voided 4"])
        self.assertEqual(nr.missing_tasks(s, "loop_cut", "1xR4.77-solid", 3), [])
        self.assertEqual(nr.missing_tasks(s, "loop_cut", "tight-1xR4.77-solid", 2), ["tight 0", "tight 1"])
        self.assertEqual(nr.missing_tasks(s, "loop_cut", "intact", 3), ["intact 2"])
        self.assertEqual(nr.missing_tasks(s, "literal", "1xR3-fluid", 1), ["pair 0", "voided 0"])

    def test_intact_row(self):
        row = next(r for r in nr.intact_table(summary()) if r.startswith("| loop cut"))
        self.assertIn("| 4 ± 1 |", row)  # N_plus = 3, 5: mean 4, SE 1

    def test_report_is_rendered_from_the_summary_alone(self):
        with tempfile.TemporaryDirectory() as tmp:
            path, md = os.path.join(tmp, "s.json"), os.path.join(tmp, "r.md")
            with open(path, "w") as f:
                json.dump(summary(), f)
            os.mkdir(os.path.join(tmp, "runs"))  # no run files: the summary's realisations stay
            subprocess.run([sys.executable, os.path.join(here, "..", "..", "analysis", "network_readings.py"), "--runs",
                            os.path.join(tmp, "runs"), "--json", path, "--markdown", md], check=True)
            with open(path) as f:
                self.assertEqual(json.load(f), summary())
            with open(md) as f:
                text = f.read()
            self.assertIn("| loop cut (p = 0.91) | solid | 3 |", text)
            self.assertIn("generated by analysis/network_readings.py", text)


if __name__ == "__main__":
    unittest.main()
