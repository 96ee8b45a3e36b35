"""The paper's headline laws with bootstrap 95 % intervals over realisations (issue 22).

Realisation i of the voided, passive and active conditions of a geometry shares its network, so
every law is evaluated on the realisation indices its conditions share, and a bootstrap resample
draws indices (with replacement) and takes every condition's values at the same indices: pairs
stay together, and G - G_pass is a mean of per-realisation differences. The interval is the
2.5-97.5 percentile range of BOOTSTRAP resamples with a fixed seed (reproducible). A fit is made
only when it has at least as many resolved points as parameters (a point is resolved when its
paired mean is more than two standard errors from zero); otherwise the law reads "not enough points".

Laws: G - G_pass = C_pre |sigma|^alpha (solid-like, per scan and pooled; two parameters on the
paired differences), |sigma| = A phi^beta and E_sigma(N) over the number scan, the constrained
turnover fit ln(dG / |sigma|^alpha) = a - lambda chi_L (alpha ours and 1.4), and ratios of means
(the 8x / 1x stiffening, the R = 6 jump of |sigma| / phi^(2/3), the R = 6 solid/fluid contrast), and
whether G - G_pass peaks at the intermediate activity of Fig. 3 (the fluid-like non-monotonic relation),
Fig. S14's slow contraction protocols against the standard one, and Fig. S3's toy control, floppy
against rigid inclusions (ratios of paired means).
"""
import numpy as np

import fits
import paper_values as paper

BOOTSTRAP, SEED = 2000, 22
GAMMA_M = 0.01
# Realisations per condition: issue 22's for Figs. 3-5; Fig. S14's slow protocols as its studies (8).
# Fig. S3's toy control: 8, as the studies (the issue names no M for it).
TARGET_M = {"Fig. 3": 30, "Fig. 4": 16, "Fig. 5": 16, "Fig. S14": 8, "Fig. S3": 8}
MIN_M = 8  # below this a bootstrap over realisations has too few distinct resamples to mean anything

PRESTRESS = [f"1xR4.77{tag}" for tag in ("", "-aim0.1", "-aim0.02")]  # the active levels share one passive control
RADII = ["1xR3", "1xR3.78", "1xR4.77", "1xR6"]
NUMBERS = ["1xR3", "2xR3", "4xR3", "8xR3"]


def pairs(state, geometries, passive_of=lambda g: g.split("-")[0]):
    return [(f"{state}-active-{g}", f"{state}-passive-{passive_of(g)}") for g in geometries]


SCANS = {"prestress (Fig. 3)": ("Fig. 3", pairs("solid", PRESTRESS)),
         "radius (Fig. 4)": ("Fig. 4", pairs("solid", RADII)),
         "number (Fig. 5)": ("Fig. 5", pairs("solid", NUMBERS))}


class Paired:
    """G(gamma_m), |sigma(0)| (and signed, "sigma0"), chi_L, F_L and E_FB at gamma_m of several
    conditions on their shared realisations (only those in `keep`, when given), and each step
    column at each strain of `strains` ((column, gamma) pairs, the quantity named by the pair)."""

    def __init__(self, conditions, names, keep=None, strains=()):
        names = list(dict.fromkeys(names))
        present = [conditions[n] for n in names if n in conditions and len(conditions[n])]
        self.missing = [n for n in names if n not in [c.name for c in present]]
        shared = set.intersection(*(set(c.indices) for c in present)) if present and not self.missing else set()
        self.indices = sorted(shared if keep is None else shared & set(keep))
        self.values = {}
        for c in present:
            rows = [c.indices.index(i) for i in self.indices]
            self.values[c.name, "sigma0"] = c.sigma0()[rows]
            self.values[c.name, "sigma"] = np.abs(self.values[c.name, "sigma0"])
            at_gamma_m = [(q, column, GAMMA_M) for q, column in (("G", "G"), ("chi", "chi_L"), ("F_L", "F_L"), ("E_FB", "E_FB"))]
            for q, column, gamma in at_gamma_m + [(pair, *pair) for pair in strains]:
                self.values[c.name, q] = c.at(column, gamma)[rows] if c.has_column(column) else np.full(len(rows), np.nan)

    @property
    def m(self):
        return len(self.indices)

    def resolved(self, values):
        """Whether a paired per-realisation quantity is more than two standard errors from zero."""
        mean, se = fits.mean_se(values)
        return self.m >= 2 and abs(mean) > 2 * se

    def gain(self, active, passive):
        """Per-realisation G_act - G_pass."""
        return self.values[active, "G"] - self.values[passive, "G"]

    def evaluate(self, statistic, picks=None):
        """statistic(mean) as a vector, mean(name, q) being the mean over the realisations at
        positions `picks` (all of them when None)."""
        rows = slice(None) if picks is None else picks
        return np.atleast_1d(np.asarray(statistic(lambda n, q: self.values[n, q][rows].mean()), dtype=float))

    def resamples(self, rng):
        """BOOTSTRAP draws of m positions with replacement (m = the shared realisations)."""
        return rng.integers(0, self.m, size=(BOOTSTRAP, self.m))

    def bootstrap(self, statistic):
        """statistic(mean) -> vector, where mean(name, q) is the mean over the drawn realisations.
        Returns the full-sample estimate, the 95 % interval and the fraction of draws without a value."""
        estimate = self.evaluate(statistic)
        draws = np.array([self.evaluate(statistic, p) for p in self.resamples(np.random.default_rng(SEED))], dtype=float)
        return (estimate,) + interval(draws, len(estimate))


def interval(draws, width):
    """The 2.5-97.5 percentile range of (draws x width) values over the finite draws, and the
    fraction of draws without a value."""
    ok = np.all(np.isfinite(draws), axis=1)
    ci = np.percentile(draws[ok], [2.5, 97.5], axis=0) if ok.any() else np.full((2, width), np.nan)
    return ci, 1.0 - ok.mean()


def independent_ratio(numerator, denominator):
    """statistic_a / statistic_b of two ensembles with different networks (no pairing between
    them), each given as (Paired, statistic): the estimate and the 95 % interval of resampling each
    ensemble's realisations on its own (same seed, reproducible)."""
    (num, f), (den, g) = numerator, denominator
    rng = np.random.default_rng(SEED)
    draws = [num.evaluate(f, p)[0] / den.evaluate(g, q)[0] for p, q in zip(num.resamples(rng), den.resamples(rng))]
    ci, failed = interval(np.array(draws, dtype=float).reshape(-1, 1), 1)
    return float(num.evaluate(f)[0] / den.evaluate(g)[0]), [float(ci[0][0]), float(ci[1][0])], failed


def ratio_of_means(numerator, denominator):
    """mean(numerator) / mean(denominator) column by column, for (realisations x points) arrays
    paired row by row, and its 95 % bootstrap interval (rows resampled together)."""
    num, den = np.asarray(numerator, dtype=float), np.asarray(denominator, dtype=float)
    picks = np.random.default_rng(SEED).integers(0, len(num), size=(BOOTSTRAP, len(num)))
    draws = num[picks].mean(axis=1) / den[picks].mean(axis=1)
    return num.mean(axis=0) / den.mean(axis=0), np.percentile(draws, [2.5, 97.5], axis=0)


def law(name, figure, unit_paper, alternative, paired, statistic=None, points=None, parameters=0, note=""):
    """One row of the laws table: the estimate and interval of `statistic` (a scalar), or the
    reason there is none."""
    row = {"law": name, "figure": figure, "paper": unit_paper, "alternative": alternative, "M": paired.m,
           "target_M": TARGET_M[figure], "points": points, "parameters": parameters, "note": note,
           "estimate": None, "ci": None, "failed_draws": None}
    if paired.missing:
        row["status"] = f"not measured: no summary of {paired.missing[0]}" + (f" and {len(paired.missing) - 1} more" if len(paired.missing) > 1 else "")
    elif paired.m < 2:
        row["status"] = "not measured (fewer than two paired realisations)"
    elif points is not None and points < max(parameters, 1):
        row["status"] = f"not enough points ({points} resolved for {parameters} parameters)"
    else:
        estimate, ci, failed = paired.bootstrap(statistic)
        if np.isfinite(estimate[0]):
            row.update(estimate=float(estimate[0]), ci=[float(ci[0][0]), float(ci[1][0])], failed_draws=float(failed), status="measured")
        else:
            row["status"] = "not measured: no value (a quantity the runs do not record, or a fit without a solution)"
    row["verdict"] = verdict(row)
    return row


def verdict(row):
    if row["status"] != "measured":
        return row["status"]
    if row["M"] < MIN_M:
        return f"not resolved: **M = {row['M']} is too small** for a bootstrap interval (issue: M ≥ {row['target_M']})"
    lo, hi = row["ci"]
    words = [f"resolved: the interval excludes {row['alternative']:g}" if not lo <= row["alternative"] <= hi
             else f"not resolved: the interval includes {row['alternative']:g}"]
    if row["paper"] is not None:
        words.append(f"consistent with the paper's {row['paper']:.3g}" if lo <= row["paper"] <= hi
                     else f"differs from the paper's {row['paper']:.3g}")
    if row["M"] < row["target_M"]:
        words.append(f"**M = {row['M']} is below the issue's {row['target_M']}**")
    if row["failed_draws"] and row["failed_draws"] > 0.05:
        words.append(f"{100 * row['failed_draws']:.0f} % of the resamples have no value")
    return "; ".join(words)


def power_fit(xs, ys):
    """(exponent, prefactor) of y = C x^exponent through positive means; NaN when a mean is not positive."""
    xs, ys = np.asarray(xs, dtype=float), np.asarray(ys, dtype=float)
    if np.any(xs <= 0) or np.any(ys <= 0):
        return np.nan, np.nan
    prefactor, exponent = fits.fit_power_law(xs, ys)
    return exponent, prefactor


def stiffening(conditions, scan, figure, scan_pairs):
    """alpha and C_pre of G - G_pass = C_pre |sigma|^alpha over a scan's resolved points."""
    paired = Paired(conditions, [n for pair in scan_pairs for n in pair])
    used = [(a, p) for a, p in scan_pairs if not paired.missing and paired.resolved(paired.gain(a, p))]

    def fit(mean):
        return power_fit([mean(a, "sigma") for a, _ in used], [mean(a, "G") - mean(p, "G") for a, p in used])

    rows = []
    for k, (name, paper_value, alternative) in enumerate(((f"α, {scan}", paper.ALPHA, 1.0), (f"C_pre, {scan}", None, 0.0))):
        rows.append(law(name, figure, paper_value, alternative, paired, lambda mean, k=k: fit(mean)[k],
                        points=len(used), parameters=2, note=f"{len(used)} of {len(scan_pairs)} paired ΔG resolved"))
    return rows


def additivity(conditions, state):
    """beta of |sigma| = A phi^beta, and E_sigma(N) = |sigma(N)| / (N |sigma(1)|), over the number scan."""
    names = [f"{state}-active-{g}" for g in NUMBERS]
    paired = Paired(conditions, names)
    phi = {n: conditions[n].volume_fraction() for n in names if n in conditions and len(conditions[n])}
    used = [n for n in names if not paired.missing and paired.resolved(paired.values[n, "sigma"])]
    rows = [law(f"β ({state}), |σ| ∝ φ^β", "Fig. 5", paper.BETA[state], 1.0, paired,
                lambda mean: power_fit([phi[n] for n in used], [mean(n, "sigma") for n in used])[0], points=len(used), parameters=2)]
    single = f"{state}-active-1xR3"
    for g in NUMBERS[1:]:  # each on the realisations it shares with N = 1, whether or not the others have run
        n, many = int(g.split("x")[0]), f"{state}-active-{g}"
        rows.append(law(f"E_σ({n}) ({state})", "Fig. 5", paper.E_SIGMA_8[state] if n == 8 else None, 1.0, Paired(conditions, [single, many]),
                        lambda mean, many=many, n=n: mean(many, "sigma") / (n * mean(single, "sigma"))))
    return rows


def turnover(conditions, state, own_alpha):
    """lambda of the constrained fit ln(dG / |sigma|^alpha) = a - lambda chi_L over the state's
    prestress scan (Fig. 3d), with alpha = 1.4 or our own Fig. 3 alpha (re-fitted in every resample)."""
    scan = pairs(state, PRESTRESS)
    alpha_pairs = SCANS["prestress (Fig. 3)"][1]
    paired = Paired(conditions, [n for pair in scan + (alpha_pairs if own_alpha else []) for n in pair])
    used = [(a, p) for a, p in scan if not paired.missing and paired.resolved(paired.gain(a, p))]
    alpha_used = [(a, p) for a, p in alpha_pairs if own_alpha and not paired.missing and paired.resolved(paired.gain(a, p))]
    chi = [paired.values[a, "chi"].mean() for a, _ in used]
    distinct = len(np.unique(np.round(chi, 12))) if used else 0

    def fit(mean):
        alpha = power_fit([mean(a, "sigma") for a, _ in alpha_used], [mean(a, "G") - mean(p, "G") for a, p in alpha_used])[0] \
            if own_alpha else paper.ALPHA
        gains = np.array([mean(a, "G") - mean(p, "G") for a, p in used])
        if not np.isfinite(alpha) or np.any(gains <= 0):
            return np.nan
        return fits.fit_turnover([mean(a, "chi") for a, _ in used], gains, [mean(a, "sigma") for a, _ in used], alpha)["lam"]

    which = "α ours (Fig. 3)" if own_alpha else "α = 1.4"
    points = min(distinct, len(alpha_used)) if own_alpha else distinct
    return law(f"λ_{state[0]}, {which}", "Fig. 3", paper.LAMBDA[state] if not own_alpha else None, 0.0, paired, fit,
               points=points, parameters=2, note=f"{len(used)} resolved ΔG, {distinct} distinct χ_L")


def peak(conditions, state):
    """Whether G - G_pass peaks at the intermediate activity of the Fig. 3 scan: the statistic
    dG(intermediate) - max(dG(low), dG(high)) is positive for a peak (a non-monotonic modulus-
    prestress relation; the paper: fluid-like non-monotonic, solid-like monotonic)."""
    (low, passive), (middle, _), (high, _) = pairs(state, PRESTRESS)
    paired = Paired(conditions, [low, middle, high, passive])

    def margin(mean):
        gain = {n: mean(n, "G") - mean(passive, "G") for n in (low, middle, high)}
        return gain[middle] - max(gain[low], gain[high])

    row = law(f"ΔG(intermediate) − max(ΔG(low), ΔG(high)) ({state})", "Fig. 3", None, 0.0, paired, margin,
              note="> 0: G − G_pass peaks at the intermediate activity (non-monotonic in |σ|)")
    if row["status"] == "measured" and row["M"] >= MIN_M:
        lo, hi = row["ci"]
        shape = "peaks at the intermediate activity: non-monotonic" if lo > 0 else "no peak at the intermediate activity" if hi < 0 \
            else "a peak is not resolved"
        row["verdict"] += f"; {shape} (paper: {'non-monotonic' if state == 'fluid' else 'monotonic'})"
    return row


SLOW_PROTOCOLS = ("slow2x", "slow4x")  # Fig. S14: the rest-length decrement per FIRE iteration halved and quartered
SLOW_CONDITIONS = [f"{state}-active-8xR3-{tag}" for state in ("solid", "fluid") for tag in SLOW_PROTOCOLS]
SLOW_QUANTITIES = (("G", "G(0.01)"), ("F_L", "F_L(0.01)"), ("sigma", "|σ(0)|"))


def slow_contraction(conditions, state):
    """Fig. S14: each quantity of the slow protocols over the standard one, as ratios of paired means
    on 8 x R3 (the paper: slower contraction lowers G and F_L of solid-like systems at a similar
    |sigma|; fluid-like ones show no systematic dependence)."""
    standard = f"{state}-active-8xR3"
    expected = {"solid": {"G": "lower", "F_L": "lower", "sigma": "a modest change"},
                "fluid": {"G": "no systematic change", "F_L": "no systematic change"}}[state]
    rows = []
    for tag in SLOW_PROTOCOLS:
        for quantity, label in SLOW_QUANTITIES:
            row = ratio(conditions, f"{label} {tag[4:]} slow / 1× ({state}, 8 × R3)", "Fig. S14", f"{standard}-{tag}", standard, quantity)
            if row["status"] == "measured" and row["M"] >= MIN_M:
                lo, hi = row["ci"]
                row["verdict"] += "; " + ("lower" if hi < 1 else "higher" if lo > 1 else "no resolved change")
            rows.append(expecting(row, expected[quantity]) if quantity in expected else row)
    return rows


TOY_INCLUSIONS = ("floppy", "rigid")
TOY_CONDITIONS = [f"toy-{inclusion}-{linkers}" for inclusion in TOY_INCLUSIONS for linkers in ("noncontractile", "active")]


def toy_control(conditions):
    """Fig. S3: the fixed-topology inclusions, whose four runs of one realisation share the network,
    the inclusion sites and the linker endpoints. The active linkers stiffen either inclusion, and
    the floppy inclusion against the rigid one (the paper: similar noncontractile moduli and similar
    active excess moduli at closely matched prestress), as ratios of paired means."""
    f_n, f_a, r_n, r_a = TOY_CONDITIONS
    rows = [expecting(ratio(conditions, f"G(0.01) active / noncontractile ({inclusion} toy)", "Fig. S3", f"toy-{inclusion}-active",
                            f"toy-{inclusion}-noncontractile", "G"), "prestress-mediated stiffening") for inclusion in TOY_INCLUSIONS]
    rows.append(expecting(ratio(conditions, "G(0.01) floppy / rigid, noncontractile (toy)", "Fig. S3", f_n, r_n, "G"),
                          "similar noncontractile moduli"))
    excess = law("(G_act − G_nonc)(0.01) floppy / rigid (toy)", "Fig. S3", None, 1.0, Paired(conditions, TOY_CONDITIONS),
                 lambda mean: (mean(f_a, "G") - mean(f_n, "G")) / (mean(r_a, "G") - mean(r_n, "G")))
    rows.append(expecting(excess, "similar active excess moduli"))
    rows.append(expecting(ratio(conditions, "|σ(0)| floppy / rigid, active (toy)", "Fig. S3", f_a, r_a, "sigma"),
                          "closely matched prestress"))
    return rows


def ratio(conditions, name, figure, numerator, denominator, quantity, scale=1.0, paper_value=None):
    """A ratio of paired means, scale x mean(numerator) / mean(denominator)."""
    paired = Paired(conditions, [numerator, denominator])
    return law(name, figure, paper_value, 1.0, paired, lambda mean: scale * mean(numerator, quantity) / mean(denominator, quantity))


def evaluate(conditions):
    """Every law, in the report's order, from {name: Condition}."""
    rows = []
    for scan, (figure, scan_pairs) in SCANS.items():
        rows += stiffening(conditions, scan, figure, scan_pairs)
    pooled = list(dict.fromkeys(p for _, scan_pairs in SCANS.values() for p in scan_pairs))
    rows += stiffening(conditions, "pooled", "Fig. 4", pooled)
    for state in ("solid", "fluid"):
        rows += additivity(conditions, state)
    for state in ("solid", "fluid"):
        rows += [turnover(conditions, state, own) for own in (True, False)]
    rows += [peak(conditions, state) for state in ("solid", "fluid")]
    for state in ("solid", "fluid"):
        rows += slow_contraction(conditions, state)
    rows.append(ratio(conditions, "G(0.01) 8 × R3 / 1 × R3 (solid)", "Fig. 5", "solid-active-8xR3", "solid-active-1xR3", "G",
                      paper_value=paper.G_M["solid-active-8xR3"] / paper.G_M["solid-active-1xR3"]))
    rows.append(expecting(ratio(conditions, "G(0.01) 8 × R3 / 1 × R3 (fluid)", "Fig. 5", "fluid-active-8xR3", "fluid-active-1xR3", "G"),
                          "a weak, non-monotonic dependence on N_s"))
    sigma_r = paper.table1_sigma("radius")
    for state in ("solid", "fluid"):
        big, small = f"{state}-active-1xR6", f"{state}-active-1xR4.77"
        phi = [conditions[n].volume_fraction() if n in conditions and len(conditions[n]) else np.nan for n in (big, small)]
        rows.append(ratio(conditions, f"|σ|/φ^(2/3), R = 6 / R = 4.77 ({state})", "Fig. 4", big, small, "sigma",
                          (phi[1] / phi[0]) ** (2 / 3), (4.77 / 6.0) ** 2 * sigma_r[big] / sigma_r[small]))  # the paper's: both at L = 32
    rows.append(expecting(ratio(conditions, "G(0.01) R = 6, solid / fluid", "Fig. 4", "solid-active-1xR6", "fluid-active-1xR6", "G"),
                          "solid-like stiffer"))
    for state, expectation in (("solid", "pronounced stiffening"), ("fluid", "close to the intact network")):
        rows.append(expecting(ratio(conditions, f"G(0.01) R = 6 / intact ({state})", "Fig. 4", f"{state}-active-1xR6", "intact", "G"),
                              expectation))
    return rows + toy_control(conditions)


def expecting(row, expectation):
    """A ratio row with what the paper says of it, where the paper gives no number."""
    row["verdict"] += f" (paper: {expectation})"
    return row
