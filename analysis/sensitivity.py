"""Issue 22's sensitivity study (jobs/sensitivity-fluid-protocol.sh): the Fig. 3 fluid-like
condition with the lowest linker aim length (1 x R4.77, active, l_aim = 0.02) relaxed with the
paper's reconnection cadence and with the literal FIRE 2.0, each against ours.

Every variant is compared with ours on the realisation indices both hold (same network, cavity
and pretreatment), so each difference is a mean of per-realisation differences with a bootstrap
95 % interval that keeps the pairs together (laws.Paired). Two selections: every shared
realisation, and those whose stages that G(gamma_m) uses (gamma = 0 to the strain after gamma_m)
all ended by the paper's criterion, in the variant's and in our active run (issue 22: the paper's
cadence "where it converges"; a stage stopped by -stage_max_iterations has reason < 0).
"""
import numpy as np

import fits
import laws

OURS = "fluid-active-1xR4.77-aim0.02"
PASSIVE = "fluid-passive-1xR4.77"
VOIDED = "voided-1xR4.77"
# The same condition of the solid-like state (Fig. 3), for the fluid/solid contrast when summarised.
SOLID = ("solid-active-1xR4.77-aim0.02", "solid-passive-1xR4.77")
# label: (active, its matched passive control). The FIRE reconnection cadence acts only while
# linkers shorten (lib/protocol/composite_run.cpp), never in a passive run: that variant's passive
# control is ours.
VARIANTS = {
    "ours (reconnections every 100 FIRE iterations, per-node power test)": (OURS, PASSIVE),
    "paper's cadence (reconnections every 1000 FIRE iterations)": (OURS + "-reconnect1000", PASSIVE),
    "literal FIRE 2.0 (global power test)": (OURS + "-fire2", PASSIVE + "-fire2"),
}
CONDITIONS = list(dict.fromkeys([VOIDED] + [n for pair in VARIANTS.values() for n in pair]))
VARIANT_CONDITIONS = [n for n in CONDITIONS if n not in (VOIDED, OURS, PASSIVE)]  # this study's own (Fig. 3 runs the others)
TARGET_M = 8  # issue 22: M >= 8 per variant
SELECTIONS = ("every realisation", "stages ended by the criterion")
# G(gamma_m), sigma(0), G - G_pass, and the passive control's E_FB(gamma_m): a variant whose passive
# relaxation stalls ends its stages at a higher fiber energy than ours on the same network.
QUANTITIES = ("G", "sigma0", "gain", "E_pass")


def criterion_ended(condition):
    """{realisation index: whether every stage G(gamma_m) uses ended by the paper's criterion}
    (reason > 0 from gamma = 0 to the first recorded strain above gamma_m)."""
    if not condition.has_column("reason"):
        return {i: False for i in condition.indices}
    gamma = condition.gamma()
    later = gamma[gamma > laws.GAMMA_M + 1e-12]
    last = later[0] if len(later) else gamma[-1]
    reason = condition.column("reason")[:, gamma <= last + 1e-12]
    return {i: bool(np.all(r > 0)) for i, r in zip(condition.indices, reason)}


def statistics(active, passive):
    """statistic(mean) of G(gamma_m), sigma(0), G - G_pass and E_FB,pass(gamma_m) of one variant."""
    return lambda mean: [mean(active, "G"), mean(active, "sigma0"), mean(active, "G") - mean(passive, "G"), mean(passive, "E_FB")]


def compare(conditions, label, selection):
    """One row: the variant's G(gamma_m), sigma(0), G - G_pass, E_FB,pass(gamma_m) (mean +- SE)
    and, for a variant other than ours, their paired differences from ours with 95 % intervals."""
    active, passive = VARIANTS[label]
    ours_active, ours_passive = VARIANTS[next(iter(VARIANTS))]
    names = [active, passive, ours_active, ours_passive]
    keep = None
    if selection == SELECTIONS[1]:
        ended = [criterion_ended(conditions[n]) for n in (active, ours_active) if n in conditions and len(conditions[n])]
        keep = [i for i in ended[0] if all(e.get(i, False) for e in ended)] if len(ended) == 2 else []
    paired = laws.Paired(conditions, names, keep)
    row = {"variant": label, "selection": selection, "active": active, "passive": passive, "M": paired.m,
           "shared": len(laws.Paired(conditions, names).indices), "values": {}, "difference": {}, "estimate": None}
    if paired.missing:
        row["status"] = f"not measured: no summary of {', '.join(paired.missing)}"
        return row
    if paired.m < 2:
        row["status"] = f"not measured: {paired.m} of {row['shared']} paired realisations selected"
        return row
    own = statistics(active, passive)
    for k, q in enumerate(QUANTITIES):
        per_realisation = [paired.values[active, "G"], paired.values[active, "sigma0"], paired.gain(active, passive),
                           paired.values[passive, "E_FB"]][k]
        row["values"][q] = [float(v) for v in fits.mean_se(per_realisation)]
    row["chi_L"] = [float(v) for v in fits.mean_se(paired.values[active, "chi"])]
    row["status"] = "measured"
    row["fluid_over_solid"] = fluid_over_solid(conditions, active, passive, keep)
    if active == ours_active:
        return row
    ours = statistics(ours_active, ours_passive)
    estimate, ci, failed = paired.bootstrap(lambda mean: np.subtract(own(mean), ours(mean)))
    for k, q in enumerate(QUANTITIES):
        if q == "E_pass" and passive == ours_passive:
            continue  # the same passive runs: the difference is zero by construction, not measured
        row["difference"][q] = {"estimate": float(estimate[k]), "ci": [float(ci[0][k]), float(ci[1][k])]}
    row["ours_gain"] = float(paired.evaluate(ours)[2])
    row["failed_draws"] = float(failed)
    return row


def fluid_over_solid(conditions, active, passive, keep):
    """(G - G_pass)_fluid / (G - G_pass)_solid at the same l_aim, ratio of paired means with its
    interval, when the solid-like conditions are summarised (None otherwise)."""
    paired = laws.Paired(conditions, [active, passive, *SOLID], keep)
    if paired.missing or paired.m < 2:
        return None
    estimate, ci, _ = paired.bootstrap(lambda mean: (mean(active, "G") - mean(passive, "G")) / (mean(SOLID[0], "G") - mean(SOLID[1], "G")))
    return {"estimate": float(estimate[0]), "ci": [float(ci[0][0]), float(ci[1][0])], "M": paired.m}


def excludes_zero(d):
    return not d["ci"][0] <= 0.0 <= d["ci"][1]


def verdict(row):
    """The row's one sentence: whether the variant changes the fluid-like phenomenology (G - G_pass
    or sigma(0) moved, the interval of the paired difference excluding zero)."""
    if row["status"] != "measured":
        return row["status"]
    ratio = row.get("fluid_over_solid")
    contrast = ""
    if ratio:
        side = "below" if ratio["ci"][1] < 1 else "above" if ratio["ci"][0] > 1 else "not resolved from"
        contrast = f"; its G − G_pass is {ratio['estimate']:.3g} [{ratio['ci'][0]:.3g}, {ratio['ci'][1]:.3g}] of the solid-like one ({side} 1)"
    if row["M"] < laws.MIN_M:
        return f"not read: **M = {row['M']} is too small** for an interval (issue: M ≥ {TARGET_M})"
    if not row["difference"]:
        return "the reference" + contrast
    d = row["difference"]
    moved = [name for q, name in (("gain", "G − G_pass"), ("sigma0", "σ(0)")) if excludes_zero(d[q])]
    share = d["gain"]["estimate"] / row["ours_gain"] if row["ours_gain"] else float("nan")
    text = (f"{'changes' if moved else 'does not resolvably change'} the fluid-like phenomenology"
            + (f" ({' and '.join(moved)} moved)" if moved else "")
            + f": Δ(G − G_pass) = {d['gain']['estimate']:.3g} [{d['gain']['ci'][0]:.3g}, {d['gain']['ci'][1]:.3g}]"
            + f" ({100 * share:+.0f} % of ours), Δσ(0) = {d['sigma0']['estimate']:.3g} [{d['sigma0']['ci'][0]:.3g}, {d['sigma0']['ci'][1]:.3g}]")
    if "E_pass" in d and excludes_zero(d["E_pass"]):
        e = d["E_pass"]
        text += (f"; its passive control ends at a {'higher' if e['estimate'] > 0 else 'lower'} fiber energy than ours on the same networks, "
                 f"ΔE_FB,pass({laws.GAMMA_M:g}) = {e['estimate']:.3g} [{e['ci'][0]:.3g}, {e['ci'][1]:.3g}]: the two passive controls are not the same state")
    return text + contrast


def evaluate(conditions):
    """Every row of the study, ours first, each selection; each with its verdict."""
    rows = [compare(conditions, label, selection) for selection in SELECTIONS for label in VARIANTS]
    for row in rows:
        row["verdict"] = verdict(row)
    return rows
