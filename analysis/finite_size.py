"""Issue 22's finite-size study (jobs/finite-size-R6.sh): one R = 6 spheroid in the paper's box
(the untagged conditions of Fig. 4) and in larger ones (tag L<n>), solid- and fluid-like.

Per box: |sigma|/phi^(2/3) (phi = 4 pi N_s R^3 / (3 L^3)) and G - G_pass, paired per realisation
with the passive control of the same network, with bootstrap 95 % intervals (laws.Paired). Both are
also given rescaled to the reference box (the untagged one, L_ref and V_norm,ref from its
summaries): sigma and G are normalised by V_norm = H^3, so for an inclusion that does not feel
its periodic images (the fiber virial sum T l and the excess shear energy independent of the box)
|sigma|/phi^(2/3) falls as L^2 / V_norm and G - G_pass as 1 / V_norm with the box alone;

    rescaled |sigma|/phi^(2/3) = |sigma|/phi^(2/3) (V_norm / V_norm,ref) (L_ref / L)^2
    rescaled G - G_pass        = (G - G_pass) (V_norm / V_norm,ref)

stay constant for such an inclusion, and only the interaction with the images changes them. The
boxes have different networks, so a box is compared with the reference by the ratio of the two
ensembles' means, each resampled on its own (laws.independent_ratio). The small-R values are
Fig. 4's R = 3, 3.78 and 4.77 conditions, rescaled to the reference box the same way. The voided
control's own G(gamma_m) per box says whether the medium itself changes with the box (then the
rescaled values are not the periodic images' effect alone), and (G - G_pass)/G_void, paired per
realisation with the voided control of the same network, is the excess in units of that box's
own medium, compared between boxes as it is. The voided control's plate-to-plate ropes (N_+, the
lines the shear must stretch) set a floor under its modulus (spanning_fibers.py); its G(gamma_m)
over that floor says how much of the medium the ropes are.
"""
import re

import numpy as np

import fits
import laws
import spanning_fibers
from interval_text import bound, side, with_ci
from run_file_options import DEFAULTS

GEOMETRY = "1xR6"
SMALL = [g for g in laws.RADII if g != GEOMETRY]
STATES = ("solid", "fluid")
TARGET_M = 8  # issue 22: M >= 8 per condition
QUANTITIES = {"sigma": "|σ|/φ^(2/3)", "gain": "G − G_pass"}
RELATIVE = "(G − G_pass)/G_void"


def names(state, geometry=GEOMETRY, tag=""):
    suffix = f"-{tag}" if tag else ""
    return f"{state}-active-{geometry}{suffix}", f"{state}-passive-{geometry}{suffix}"


def voided_name(geometry=GEOMETRY, tag=""):
    return f"voided-{geometry}" + (f"-{tag}" if tag else "")


def box_conditions(tag):
    """The five conditions of one box: the voided control and each state's active and passive runs."""
    return [voided_name(tag=tag)] + [n for state in STATES for n in names(state, tag=tag)]


def box_tags(conditions):
    """The larger boxes' tags present among the conditions ('L48', ...), by box side."""
    tags = {m.group(1) for n in conditions for m in [re.fullmatch(rf"(?:voided|solid-\w+|fluid-\w+)-{re.escape(GEOMETRY)}-(L\d+)", n)] if m}
    return sorted(tags, key=lambda t: int(t[1:]))


def is_study_condition(name):
    """Whether a condition belongs to the larger boxes of this study (its target M is TARGET_M)."""
    return re.fullmatch(rf"(?:voided|solid-\w+|fluid-\w+)-{re.escape(GEOMETRY)}-L\d+", name) is not None


class Box:
    """One state's R = 6 (or small-R) active and passive conditions in one box, paired."""

    def __init__(self, conditions, state, geometry=GEOMETRY, tag=""):
        self.active, self.passive = names(state, geometry, tag)
        self.voided = voided_name(geometry, tag)
        self.paired = laws.Paired(conditions, [self.active, self.passive])
        self.with_void = laws.Paired(conditions, [self.active, self.passive, self.voided])
        self.ok = not self.paired.missing and self.paired.m >= 2
        if self.ok:
            first = conditions[self.active].first
            self.box, self.v_norm, self.height = first.box, first.v_norm, first.height
            self.phi = conditions[self.active].volume_fraction()

    def scale(self, ref):
        """{quantity: factor} to the reference box (1 for the reference itself)."""
        v = self.v_norm / ref.v_norm
        return {"sigma": v * (ref.box / self.box) ** 2, "gain": v}

    def statistic(self, quantity, factor=1.0):
        if quantity == "sigma":
            return lambda mean: factor * mean(self.active, "sigma") / self.phi ** (2 / 3)
        return lambda mean: factor * (mean(self.active, "G") - mean(self.passive, "G"))

    def relative_statistic(self, mean):
        """(G - G_pass) / G_void: the excess in units of the same box's voided network, which
        carries the medium's own box dependence; not rescaled (both moduli are this box's)."""
        return (mean(self.active, "G") - mean(self.passive, "G")) / mean(self.voided, "G")

    @property
    def has_void(self):
        return not self.with_void.missing and self.with_void.m >= 2

    def relative(self):
        """The relative excess with its 95 % interval over the realisations the three share, or
        None without a voided control."""
        if not self.has_void:
            return None
        estimate, ci, _ = self.with_void.bootstrap(self.relative_statistic)
        return {"estimate": float(estimate[0]), "ci": [float(ci[0][0]), float(ci[1][0])], "M": self.with_void.m}

    def measure(self, ref):
        """Literal and rescaled values with their 95 % intervals."""
        out = {}
        for q in QUANTITIES:
            estimate, ci, _ = self.paired.bootstrap(self.statistic(q))
            f = self.scale(ref)[q]
            out[q] = {"literal": float(estimate[0]), "literal_ci": [float(ci[0][0]), float(ci[1][0])],
                      "rescaled": f * float(estimate[0]), "rescaled_ci": [f * float(ci[0][0]), f * float(ci[1][0])]}
        return out


def small_r(conditions, state, ref):
    """{quantity: (lowest, highest)} of the rescaled small-R means, and the radii they come from."""
    boxes = [b for b in (Box(conditions, state, g) for g in SMALL) if b.ok]
    if not boxes:
        return None
    values = {q: [b.scale(ref)[q] * b.paired.evaluate(b.statistic(q))[0] for b in boxes] for q in QUANTITIES}
    relative = [r["estimate"] for r in (b.relative() for b in boxes) if r]
    return {"radii": [b.active.split("xR")[1] for b in boxes], "M": min(b.paired.m for b in boxes),
            **{q: [float(min(v)), float(max(v))] for q, v in values.items()},
            **({"relative": [float(min(relative)), float(max(relative))]} if relative else {})}


def box_ratio(numerator, denominator, head, of):
    """The ratio of two boxes' statistics (independent ensembles, each (Paired, statistic)), its
    interval, and the sentence "HEAD is RATIO [CI] of OF"; not "read" below laws.MIN_M, and the
    sentence says so."""
    ratio, ci, _ = laws.independent_ratio(numerator, denominator)
    m = min(numerator[0].m, denominator[0].m)
    out = {"ratio": ratio, "ci": ci, "read": m >= laws.MIN_M, "verdict": f"{head} is {with_ci(ratio, ci, m, 1.0)} of {of}"}
    if not out["read"]:
        out["verdict"] += f"; not read: **M = {m} is too small** (issue: M ≥ {TARGET_M})"
    return out


def relative_trend(box, ref):
    """The box's (G - G_pass)/G_void over the reference box's (independent ensembles) and the
    sentence saying so; None without the voided controls."""
    if not (box.has_void and ref.has_void):
        return None
    out = box_ratio((box.with_void, box.relative_statistic), (ref.with_void, ref.relative_statistic),
                    f"{RELATIVE} (the same box's voided network as the unit, not rescaled) at L = {box.box:g}",
                    f"its L = {ref.box:g} value")
    if out["read"]:
        out["verdict"] += ": " + {-1: "lower", 1: "higher", 0: "not resolvably different"}[side(out["ci"], 1.0)]
    return out


def trend(box, ref, quantity, reference):
    """The ratio of the box's rescaled mean to the reference box's, and the sentence saying whether
    it falls back towards the small-R values."""
    out = box_ratio((box.paired, box.statistic(quantity, box.scale(ref)[quantity])), (ref.paired, ref.statistic(quantity)),
                    f"{QUANTITIES[quantity]} (rescaled) at L = {box.box:g}", f"its L = {ref.box:g} value")
    if not out["read"]:
        return out
    move = side(out["ci"], 1.0)
    if reference is None:
        out["verdict"] += ": it " + {-1: "falls", 1: "rises", 0: "does not resolvably change"}[move] \
                          + " (no small-R values of Fig. 4 are summarised to compare with)"
        return out
    base = ref.paired.evaluate(ref.statistic(quantity))[0]
    lo, hi = (v / base for v in reference[quantity])
    out["verdict"] += f", the small-R values (R = {', '.join(reference['radii'])}) being {bound(lo)}–{bound(hi)} of it: "
    if lo <= 1 <= hi:
        out["verdict"] += "R = 6 is already within the small-R values at the reference box"
        return out
    towards = -1 if hi < 1 else 1
    word = {towards: "falls back towards them", -towards: "moves away from them", 0: "does not resolvably move towards them"}[move]
    if move == towards and out["ci"][0] <= hi and lo <= out["ci"][1]:
        word += " and reaches their range"
    out["verdict"] += word
    return out


def medium(conditions, tag):
    """The voided network's own G(gamma_m) in the box `tag` over the reference box's (independent
    ensembles), and the sentence saying whether the medium itself changed with the box; None when
    either voided control is not summarised."""
    voided = [voided_name(tag=t) for t in (tag, "")]
    ensembles = [laws.Paired(conditions, [name]) for name in voided]
    if any(e.missing or e.m < 2 for e in ensembles):
        return None
    out = box_ratio(*((e, lambda mean, n=n: mean(n, "G")) for e, n in zip(ensembles, voided)),
                    f"the voided network's own G({laws.GAMMA_M:g}) in this box", "the reference box's")
    out["box"] = conditions[voided[0]].first.box
    if out["read"]:
        out["verdict"] += ": " + ("the medium itself changes with the box, so the rescaled values mix the periodic images "
                                  "with a different network" if side(out["ci"], 1.0) else "no resolved change of the medium")
    return out


def ropes(voided):
    """The voided control's plate-to-plate ropes, mean and SE of N_+, and its G(gamma_m) over their
    floor N_+ G_1(gamma_m) (spanning_fibers.floor_modulus), the ratio of means on the same
    realisations; None unless every realisation's summary counts them."""
    held = [r for r in voided.realisations if r.get("ropes")]
    if len(held) < 2 or len(held) < len(voided):
        return None
    k = int(np.argmin(np.abs(voided.gamma() - laws.GAMMA_M)))
    n_plus = np.array([r.get("ropes")["stretched"] for r in held], dtype=float)
    floor = np.array([spanning_fibers.floor_modulus(r.steps["gamma"], n, float(r.get("options").get("network_ks") or DEFAULTS["network_ks"]),
                                                    r.height, r.v_norm)[k] for r, n in zip(held, n_plus)])
    out = {"box": voided.first.box, "N_plus": [float(v) for v in fits.mean_se(n_plus)], "M": len(held)}
    if floor.mean() > 0:
        ratio, ci = laws.ratio_of_means(voided.at("G", laws.GAMMA_M), floor)
        out.update(floor=float(floor.mean()), over_floor=float(ratio), over_floor_ci=[float(v) for v in ci])
    return out


def evaluate(conditions):
    """Per state: the reference box and each larger one (values, M, box, H, V_norm, phi), the
    trends against the reference and the small-R values; None where a box is not summarised."""
    tags = box_tags(conditions)
    out = {}
    for state in STATES:
        ref = Box(conditions, state)
        rows = []
        reference = small_r(conditions, state, ref) if ref.ok else None
        for tag in [""] + tags:
            box = ref if not tag else Box(conditions, state, tag=tag)
            row = {"tag": tag or "reference", "active": box.active, "passive": box.passive, "M": box.paired.m}
            voided = voided_name(tag=tag)
            if voided in conditions and len(conditions[voided]):
                row["G_void"] = [float(v) for v in fits.mean_se(conditions[voided].at("G", laws.GAMMA_M))]
                row["ropes"] = ropes(conditions[voided])
            if tag and (changed := medium(conditions, tag)):  # the medium needs only the voided controls
                row["medium"] = changed
            if not box.ok or not ref.ok:
                missing = box.paired.missing or ref.paired.missing
                row["status"] = f"not measured: no summary of {', '.join(missing)}" if missing else "not measured (fewer than two paired realisations)"
                rows.append(row)
                continue
            row.update(status="measured", box=box.box, height=box.height, v_norm=box.v_norm, phi=box.phi, values=box.measure(ref),
                       relative=box.relative())
            if tag:
                row["trend"] = {q: trend(box, ref, q, reference) for q in QUANTITIES}
                row["relative_trend"] = relative_trend(box, ref)
            rows.append(row)
        out[state] = {"rows": rows, "small_r": reference}
    return out
