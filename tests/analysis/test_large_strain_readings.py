#!/usr/bin/python3
"""The large-strain readings of the report (Figs. S12-S14: analysis/backbone_readings.py and
report.large_strain_section) on synthetic conditions whose answers are known by hand. Each
condition's series are its own profile times a factor of the realisation's network, common to all
conditions, so every ratio and relative spread of any resample equals that of the profiles, and
only a resampling that keeps the realisations together gives an interval of zero width."""
import os
import sys
import unittest

import numpy as np

top = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(top, "analysis"))
import backbone_readings as backbone  # noqa: E402
import report  # noqa: E402
from ensemble import Condition  # noqa: E402

GAMMA = np.round(np.arange(0.0, 0.5001, 0.005), 10)
V_NORM = 27000.0
NETWORK = [1.0, 1.3, 0.7, 1.1, 0.9, 1.6, 0.8, 1.2]  # the realisations' factors
# per condition: (U_NA, E_FB, E_stretch, E_bend) at gamma = 0.05 and at 0.5, linear in between
PROFILES = {"solid-active-1xR3": ((0.1, 1.0, 0.9, 0.1), (0.9, 10.0, 9.8, 0.2)),
            "solid-active-8xR3": ((0.3, 3.0, 2.4, 0.6), (1.1, 12.0, 11.7, 0.3))}
# G(gamma) = c for E_FB = c V_norm gamma^2 / 2 (numpy.gradient's rule is exact on it inside the
# range; at the last strain both conditions of a ratio carry the same one-sided error)
MODULI = {"solid-active-8xR3": 2.0, "solid-active-8xR3-slow2x": 1.5, "voided-8xR3": 0.5}


def condition(name, series, realisations=len(NETWORK), last=0.5):
    """The condition `name` with realisation i's columns NETWORK[i] * series[column](gamma)."""
    gamma = GAMMA[GAMMA <= last + 1e-12]
    summaries = {i: {"realisation": i, "box": 32.0, "height": 30.0, "v_norm": V_NORM, "cavities": [],
                     "steps": {"gamma": list(gamma), "sigma": [0.0] * len(gamma),
                               **{column: list(NETWORK[i] * f(gamma)) for column, f in series.items()}}}
                 for i in range(realisations)}
    return Condition(name, summaries)


def profiled(name, **kw):
    early, late = PROFILES[name]
    columns = ("U_NA", "E_FB", "E_stretch", "E_bend")
    return condition(name, {c: (lambda g, k=k: np.interp(g, [0.0, 0.05, 0.5], [0.0, early[k], late[k]]))
                            for k, c in enumerate(columns)}, **kw)


def quadratic(name):
    return condition(name, {"E_FB": lambda g: MODULI[name] * V_NORM * g**2 / 2})


def by_hand(values):
    values = np.array(values)
    return values.std() / values.mean()


class BackboneReadings(unittest.TestCase):
    def test_spread_and_partition_against_the_profiles(self):
        large = {n: profiled(n) for n in PROFILES}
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
        # Fig. S14's slow protocols are not among the figure's systems
        large["solid-active-8xR3-slow2x"] = condition("solid-active-8xR3-slow2x", {"U_NA": lambda g: 5.0 * g, "E_FB": lambda g: g**2})
        self.assertEqual(backbone.evaluate(large)["solid-like"]["conditions"], sorted(PROFILES))

    def test_too_few_realisations_or_strain_is_not_read(self):
        few = {n: profiled(n, realisations=5) for n in PROFILES}
        rows = backbone.evaluate(few)["all spheroid-containing"]["rows"]
        self.assertTrue(all(r["verdict"] == "not read: M = 5 is too small" for r in rows), rows)
        short = {n: profiled(n, last=0.05) for n in PROFILES}
        self.assertEqual(backbone.evaluate(short), {})


class ModulusRatios(unittest.TestCase):
    def test_spheroid_over_voided_and_slow_over_standard(self):
        large = {n: quadratic(n) for n in MODULI}
        lines = report.large_strain_section(large)
        void = next(line for line in lines if line.startswith("| solid-active-8xR3 |"))
        self.assertEqual(void, "| solid-active-8xR3 | 0.5 | 8 | 4 [4, 4] |")  # 2.0 / 0.5
        slow = next(line for line in lines if line.startswith("| solid-active-8xR3-slow2x |"))
        self.assertEqual(slow, "| solid-active-8xR3-slow2x | 8 | 0.75 [0.75, 0.75] | 0.75 [0.75, 0.75] | 0.5 |")  # 1.5 / 2.0
        # without the standard protocol's runs there is no slow-protocol table
        del large["solid-active-8xR3"]
        self.assertFalse(any("slow" in line for line in report.large_strain_section(large)))


if __name__ == "__main__":
    unittest.main()
