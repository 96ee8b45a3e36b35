#!/usr/bin/python3
"""Fig. S13's readings (analysis/backbone_readings.py) on synthetic conditions whose answers are
known by hand: each condition's values are its own profile times a factor of the realisation's
network, common to all conditions, so the relative spread and E_stretch / E_bend of any resample
equal those of the profiles, and only a resampling that keeps the realisations together gives an
interval of zero width."""
import os
import sys
import unittest

import numpy as np

top = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(top, "analysis"))
import backbone_readings as backbone  # noqa: E402
from ensemble import Condition  # noqa: E402

GAMMA = np.round(np.arange(0.0, 0.5001, 0.05), 10)
# per condition: (U_NA, E_FB, E_stretch, E_bend) at gamma = 0.05 and at 0.5
PROFILES = {"solid-active-1xR3": ((0.1, 1.0, 0.9, 0.1), (0.9, 10.0, 9.8, 0.2)),
            "solid-active-8xR3": ((0.3, 3.0, 2.4, 0.6), (1.1, 12.0, 11.7, 0.3))}
NETWORK = [1.0, 1.3, 0.7, 1.1, 0.9, 1.6, 0.8, 1.2]  # the realisations' factors


def condition(name, realisations, last=0.5):
    early, late = PROFILES[name]
    gamma = GAMMA[GAMMA <= last + 1e-12]
    summaries = {}
    for i in range(realisations):
        columns = {}
        for k, column in enumerate(("U_NA", "E_FB", "E_stretch", "E_bend")):
            series = np.full(len(gamma), np.nan)
            series[np.isclose(gamma, 0.05)] = early[k]
            series[np.isclose(gamma, 0.5)] = late[k]
            columns[column] = list(NETWORK[i] * series)
        columns["E_FB"] = list(np.nan_to_num(columns["E_FB"]))  # G(gamma) is taken from it
        summaries[i] = {"realisation": i, "box": 32.0, "height": 30.0, "v_norm": 27000.0, "cavities": [],
                        "steps": {"gamma": list(gamma), "sigma": [0.0] * len(gamma), **columns}}
    return Condition(name, summaries)


def by_hand(values):
    values = np.array(values)
    return values.std() / values.mean()


class BackboneReadings(unittest.TestCase):
    def test_spread_and_partition_against_the_profiles(self):
        large = {n: condition(n, len(NETWORK)) for n in PROFILES}
        group = backbone.evaluate(large)["solid-like"]
        self.assertEqual((group["M"], group["conditions"]), (8, sorted(PROFILES)))
        rows = {r["quantity"]: r for r in group["rows"]}
        early, late = zip(*PROFILES.values())
        expected = {"relative spread of U_NA": (by_hand([e[0] for e in early]), by_hand([e[0] for e in late])),
                    "relative spread of E_FB": (by_hand([e[1] for e in early]), by_hand([e[1] for e in late])),
                    "E_stretch / E_bend": (sum(e[2] for e in early) / sum(e[3] for e in early),
                                           sum(e[2] for e in late) / sum(e[3] for e in late))}
        for name, (first, last) in expected.items():
            row = rows[name]
            self.assertAlmostEqual(row["early"], first, places=12)
            self.assertAlmostEqual(row["late"], last, places=12)
            for v in [row["ratio"]] + row["ratio_ci"]:
                self.assertAlmostEqual(v, last / first, places=9)
        # U_NA: 0.5 -> 0.1; E_FB: 0.5 -> 0.0909; E_stretch / E_bend: 3.3 -> 43: as the paper
        self.assertEqual([rows[n]["verdict"] for n in expected], ["falls (as the paper)"] * 2 + ["rises (as the paper)"])
        self.assertNotIn("fluid-like", backbone.evaluate(large))  # no fluid-like condition

    def test_too_few_realisations_or_strain_is_not_read(self):
        few = {n: condition(n, 5) for n in PROFILES}
        rows = backbone.evaluate(few)["all spheroid-containing"]["rows"]
        self.assertTrue(all(r["verdict"] == "not read: M = 5 is too small" for r in rows), rows)
        short = {n: condition(n, len(NETWORK), last=0.05) for n in PROFILES}
        self.assertEqual(backbone.evaluate(short), {})


if __name__ == "__main__":
    unittest.main()
