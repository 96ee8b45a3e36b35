"""The paper's fitted laws and ensemble statistics (paper, Results; issue 5), for the figure jobs.

Every function takes plain numpy arrays and returns numbers, so the figure scripts and the unit
tests (tests/analysis/test_fits.py) share them:
  apparent_modulus       G(gamma) = dE_FB/dgamma / (V_norm gamma) by numpy.gradient's rule
  mean_se                ensemble mean and standard error
  fit_turnover           ln(dG / |sigma|^alpha) = a - lambda chi_L, lambda >= 0
  fit_power_law          |sigma| = A phi^beta (log-log least squares)
  additivity_ratio       E_sigma(N_s) = |sigma(N_s)| / (N_s |sigma(1)|)
  buckling_radius        R_b: the 75th percentile of the buckled-bond distances
"""
import numpy as np

V_NORM = 27000.0  # (30 l)^3, paper Eq. (mechanical normalisation volume)


def apparent_modulus(gamma, e_fb, v_norm=V_NORM):
    """G at each recorded strain: numpy.gradient's rule on E_FB(gamma) (second-order centred
    inside, first-order one-sided at the ends), divided by V_norm gamma; NaN at gamma = 0 and
    for a run with a single strain (a gamma = 0 run has no slope)."""
    gamma = np.asarray(gamma, dtype=float)
    if len(gamma) < 2:
        return np.full(len(gamma), np.nan)
    slope = np.gradient(np.asarray(e_fb, dtype=float), gamma)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(gamma > 0, slope / (v_norm * gamma), np.nan)


def mean_se(values, axis=0):
    """Mean and standard error (ddof = 1) over realisations; SE is NaN for a single one, both
    are NaN for none."""
    v = np.asarray(values, dtype=float)
    if v.size == 0:
        return float("nan"), float("nan")
    n = v.shape[axis]
    se = v.std(axis=axis, ddof=1) / np.sqrt(n) if n > 1 else np.full(np.mean(v, axis=axis).shape, np.nan)
    return v.mean(axis=axis), se


def fit_turnover(chi, delta_g, sigma_abs, alpha=1.4):
    """The constrained turnover fit y = a - lambda chi with y = ln(dG / |sigma|^alpha) and
    lambda >= 0. The objective is a convex quadratic in (a, lambda), so when the unconstrained
    slope has the wrong sign the optimum lies on the bound: lambda = 0, a = mean(y). Returns dict
    with a, lam, the unconstrained lam_free and mse."""
    chi = np.asarray(chi, dtype=float)
    y = np.log(np.asarray(delta_g, dtype=float) / np.asarray(sigma_abs, dtype=float) ** alpha)
    design = np.column_stack([np.ones_like(chi), -chi])
    a_free, lam_free = np.linalg.lstsq(design, y, rcond=None)[0]
    a, lam = (a_free, lam_free) if lam_free >= 0 else (float(np.mean(y)), 0.0)
    return {"a": a, "lam": lam, "lam_free": lam_free, "mse": float(np.mean((a - lam * chi - y) ** 2))}


def fit_power_law(x, y):
    """y = A x^beta by least squares on log y against log x. Returns (A, beta)."""
    beta, log_a = np.polyfit(np.log(np.asarray(x, dtype=float)), np.log(np.asarray(y, dtype=float)), 1)
    return float(np.exp(log_a)), float(beta)


def additivity_ratio(sigma_n, n_spheroids, sigma_1):
    """E_sigma(N_s) = |sigma(N_s)| / (N_s |sigma(1)|) (paper, prestress additivity ratio)."""
    return np.abs(np.asarray(sigma_n, dtype=float)) / (np.asarray(n_spheroids, dtype=float) * abs(sigma_1))


def buckling_radius(distances):
    """R_b: the radius containing 75 % of the buckled bonds (75th percentile of their centres'
    distances from the spheroid centre; numpy's linear interpolation)."""
    d = np.asarray(distances, dtype=float)
    return float(np.percentile(d, 75.0)) if d.size else 0.0
