"""Unit tests of analysis/fits.py on synthetic data with known answers (run by ctest)."""
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "analysis"))
import fits  # noqa: E402


class ApparentModulus(unittest.TestCase):
    def test_quadratic_energy(self):
        # E = a gamma^2 on gamma = 0, h, ..., 4h: centred differences are exact for a quadratic,
        # so G = 2a / V inside; the last point is one-sided: (E_n - E_n-1)/h = a (2 gamma_n - h).
        a, h, v = 3.0, 0.005, 27000.0
        gamma = h * np.arange(5)
        g = fits.apparent_modulus(gamma, a * gamma**2, v)
        self.assertTrue(np.isnan(g[0]))
        np.testing.assert_allclose(g[1:4], 2 * a / v, rtol=1e-12)
        self.assertAlmostEqual(g[4], a * (2 * gamma[4] - h) / (v * gamma[4]), delta=1e-15)

    def test_single_strain_has_no_modulus(self):
        # A gamma = 0 run (sigma(0) only): one strain, no slope, and no error.
        g = fits.apparent_modulus(np.array([0.0]), np.array([1.5]), 27000.0)
        self.assertEqual(g.shape, (1,))
        self.assertTrue(np.isnan(g[0]))

    def test_mean_se(self):
        mean, se = fits.mean_se([1.0, 2.0, 3.0, 4.0])
        self.assertAlmostEqual(mean, 2.5)
        self.assertAlmostEqual(se, np.sqrt(np.var([1, 2, 3, 4], ddof=1) / 4))
        self.assertTrue(np.isnan(fits.mean_se([5.0])[1]))
        self.assertTrue(all(np.isnan(fits.mean_se([]))))


class Turnover(unittest.TestCase):
    def test_known_lambda(self):
        chi = np.linspace(0.0, 0.1, 8)
        sigma = np.full(8, 2e-3)
        delta_g = 7.0 * np.exp(-32.7 * chi) * sigma**1.4
        fit = fits.fit_turnover(chi, delta_g, sigma)
        self.assertAlmostEqual(fit["lam"], 32.7, delta=1e-8)
        self.assertAlmostEqual(fit["a"], np.log(7.0), delta=1e-10)

    def test_wrong_sign_lands_on_zero(self):
        # dG grows with chi: the unconstrained slope gives lambda < 0; the constrained fit sits on
        # the boundary lambda = 0 with the intercept at the mean of y.
        chi = np.array([0.0, 0.02, 0.05, 0.08, 0.1])
        sigma = np.array([1e-3, 1.5e-3, 2e-3, 2.5e-3, 3e-3])
        delta_g = np.exp(0.5 + 4.0 * chi) * sigma**1.4
        fit = fits.fit_turnover(chi, delta_g, sigma)
        self.assertLess(fit["lam_free"], 0.0)
        self.assertEqual(fit["lam"], 0.0)
        self.assertAlmostEqual(fit["a"], np.mean(0.5 + 4.0 * chi), delta=1e-9)


class PowerLawAndRatios(unittest.TestCase):
    def test_power_law(self):
        phi = np.array([0.004, 0.008, 0.016, 0.032])
        amplitude, beta = fits.fit_power_law(phi, 2.0 * phi**0.94)
        self.assertAlmostEqual(beta, 0.94, delta=1e-12)
        self.assertAlmostEqual(amplitude, 2.0, delta=1e-10)

    def test_additivity_ratio(self):
        np.testing.assert_allclose(fits.additivity_ratio([-2e-3, -3.52e-3], [1, 2], -2e-3), [1.0, 0.88])

    def test_buckling_radius(self):
        # numpy's linear rule: the 75th percentile of 1, 2, 3, 4 lies at index 2.25, i.e. 3.25.
        self.assertAlmostEqual(fits.buckling_radius([4.0, 1.0, 3.0, 2.0]), 3.25)
        self.assertEqual(fits.buckling_radius([]), 0.0)


if __name__ == "__main__":
    unittest.main()
