#!/usr/bin/python3
"""Draws one figure (or table) of the paper from the conditions a job ran.

usage: analysis/figures.py JOB --store DIR --out DIR --conditions NAME... [--runs DIR]
Draws from the realisations' summaries in the store (analysis/realisation_summary.py): with
--runs, the complete run files there are summarised into the store first, so a figure drawn
after the run files are gone is the same. Writes OUT/JOB.png, OUT/JOB.pdf and OUT/JOB.json (the
numbers drawn, with ensemble sizes), plus ParaView files for the snapshot figures while the run
files exist. Called by jobs/lib/ensemble.sh (`analyse`). Panels are lettered as in the paper.
"""
import argparse
import json
import os
import re
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402

import figure_panels as fp  # noqa: E402
import finite_size  # noqa: E402
import fits  # noqa: E402
import laws  # noqa: E402
import paper_values as paper  # noqa: E402
import sensitivity  # noqa: E402
from ensemble import Condition, RunFile  # noqa: E402
from realisation_summary import OptionsMismatch, SummaryStore, finite  # noqa: E402
from snapshot_xdmf import write_snapshot  # noqa: E402

FIG1_GAMMA = 0.5  # Fig. 1b: the paper's snapshot at 50 % strain


def by_state(conditions, state):
    return [c for c in conditions if c.name.startswith(state + "-")]


def composites(conditions):
    """The spheroid conditions (not intact, voided or toy)."""
    return [c for c in conditions if c.name.startswith(("solid", "fluid"))]


def grid(n, width=4.0):
    """n panels: one row up to three, else two rows; lettered (a), (b), ... when drawn."""
    rows = 1 if n <= 3 else 2
    cols = -(-n // rows)
    fig, axes = plt.subplots(rows, cols, figsize=(width * cols, 3.4 * rows), squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    for k, ax in enumerate(axes.flat[:n]):
        ax.text(-0.14, 1.04, f"({chr(ord('a') + k)})", transform=ax.transAxes, fontweight="bold", fontsize=9)
    return fig, list(axes.flat[:n])


def paraview(condition, step, out, stem=None):
    """ParaView files STEM-step_NNNN (STEM: the condition's name) of realisation 0 at `step` while
    its run file exists (the summary has no nodes)."""
    path = condition.first.run_file
    if path is None:
        return None
    return os.path.basename(write_snapshot(RunFile(path), step, os.path.join(out, f"{stem or condition.name}-step_{step:04d}")))


def summaries(conditions):
    return {c.name: c.summary(fp.GAMMA_M) for c in conditions}


def table1(conditions, out):
    fig, (ax,) = grid(1, 6)
    names = [c.name for c in conditions]
    s = summaries(conditions)
    ax.errorbar(range(len(names)), [abs(s[n].get("sigma0", np.nan)) for n in names],
                yerr=[s[n].get("sigma0_se", np.nan) for n in names], fmt="o", label="ours (mean ± SE)")
    reference = {name: abs(sigma) for _, name, sigma in paper.TABLE1}
    ax.plot(range(len(names)), [reference.get(n, np.nan) for n in names], label="paper, Table I", **fp.PAPER_STYLE)
    ax.legend(fontsize=6)
    ax.set_xticks(range(len(names)), [fp.label(n) for n in names], rotation=70, fontsize=6)
    ax.set_yscale("log")
    ax.set_ylabel(r"$|\sigma|$ at $\gamma = 0$")
    return fig, {"conditions": s}


def fig1(conditions, out):
    """(a) gamma = 0 and (b) the snapshot nearest gamma = 0.5 (the paper's; a run that stops
    earlier shows its last strain, and the JSON says so)."""
    (c,) = conditions
    gamma = c.first.steps["gamma"]
    steps = [int(k) for k in c.first.get("pictures", {})]
    last = min(steps, key=lambda k: abs(gamma[k] - FIG1_GAMMA))
    fig, axes = grid(2)
    drawn = [fp.buckling_snapshot(ax, c, step) for ax, step in zip(axes, (0, last))]
    files = [f for f in (paraview(c, step, out, "fig1-deformation") for step in (0, last)) if f]
    return fig, {"snapshots": drawn, "gamma_b": float(gamma[last]), "at_paper_strain": bool(abs(gamma[last] - FIG1_GAMMA) < 1e-9),
                 "paraview": files, "conditions": summaries(conditions)}


def scan_law(conditions, scan):
    """The alpha and C_pre rows of laws.py for the scan, on this job's conditions."""
    figure, scan_pairs = laws.SCANS[scan]
    return laws.stiffening({c.name: c for c in conditions}, scan, figure, scan_pairs)


def fig3(conditions, out):
    fig, axes = grid(4)
    curves = fp.modulus_curves(axes[0], conditions)
    spheroids = composites(conditions)
    points = fp.gain_against_prestress(axes[1], spheroids, scan_law(conditions, "prestress (Fig. 3)"))
    profiles = fp.tension_profiles(axes[2], spheroids)
    turnover = turnover_panel(axes[3], {c.name: c for c in conditions})
    return fig, {"G": curves, "G_vs_sigma": points, "tension_profiles": profiles, "turnover": turnover,
                 "conditions": summaries(conditions)}


def turnover_panel(ax, by_name):
    """Fig. 3d: y = ln(dG / |sigma|^1.4) against chi_L(gamma_m) per active level (paired dG, mean
    +- SE of chi_L), and the constrained fits of laws.py (lambda with its 95 % interval)."""
    ax.set_xlabel(r"$\chi_L(\gamma_m)$")
    ax.set_ylabel(r"$\ln(\Delta G / |\sigma|^{1.4})$")
    drawn = {}
    for state, marker in (("solid", "o"), ("fluid", "^")):
        fit = laws.turnover(by_name, state, own_alpha=False)
        points = {}
        for active, passive in laws.pairs(state, laws.PRESTRESS):
            if active not in by_name or passive not in by_name:
                continue
            gain = fp.paired_gain(by_name[active], by_name[passive])
            chi, chi_se = fits.mean_se(by_name[active].at("chi_L", fp.GAMMA_M))
            dg = float(np.mean(gain))
            y = np.log(dg / np.mean(np.abs(by_name[active].sigma0())) ** paper.ALPHA) if dg > 0 else np.nan
            points[active] = {"chi_L": float(chi), "chi_L_se": float(chi_se), "delta_G": dg, "y": float(y)}
        if points:
            text = fp.law_text(r"$\lambda$", fit)
            ax.errorbar([p["chi_L"] for p in points.values()], [p["y"] for p in points.values()],
                        xerr=[p["chi_L_se"] for p in points.values()], fmt=marker, capsize=2,
                        label=f"{state}: {text} (paper {paper.LAMBDA[state]})")
        drawn[state] = {"points": points, "fit": fit}
    ax.legend(fontsize=5)
    return drawn


def scan_figure(conditions, scan_panel, scan, legend_loc):
    """Figs. 4 and 5: (a, b) G(gamma) of the solid- and fluid-like scans, (c) the paired
    G - G_pass against |sigma| with the alpha fit, (d) the scan's own panel with its legend at
    legend_loc (where it hides no point), (e) the pre-shear tension profile, (f) F_L against gamma."""
    fig, axes = grid(6)
    curves = {s: fp.modulus_curves(ax, by_state(conditions, s)) for ax, s in zip(axes[:2], ("solid", "fluid"))}
    points = fp.gain_against_prestress(axes[2], composites(conditions), scan_law(conditions, scan))
    active = [c for c in composites(conditions) if "-active-" in c.name and len(c)]
    scan = {state: scan_panel(axes[3], state, [c for c in active if c.name.startswith(state)])
            for state in ("solid", "fluid")}
    axes[3].legend(fontsize=5, loc=legend_loc)
    profiles = fp.tension_profiles(axes[4], active)
    force = fp.column_curves(axes[5], conditions, "F_L", r"linker force $F_L$")
    return fig, {"G": curves, "G_vs_sigma": points, "scan": {k: v for k, v in scan.items() if v},
                 "tension_profiles": profiles, "F_L": force, "conditions": summaries(conditions)}


def spacing_panel(ax, state, done):
    """Fig. 4d: |sigma| / phi^(2/3) (mean +- SE) against the periodic spacing xi_p = L - 2R, with
    the paper's values (Table I at L = 32)."""
    ax.set_xlabel(r"$\xi_p = L - 2R$")
    ax.set_ylabel(r"$|\sigma| / \phi^{2/3}$")
    if not done:
        return None
    rows = []
    for c in sorted(done, key=lambda c: c.radius):
        m, se = fits.mean_se(np.abs(c.sigma0()) / c.volume_fraction() ** (2 / 3))
        rows.append((c.first.box - 2 * c.radius, float(m), float(se)))
    ax.errorbar([r[0] for r in rows], [r[1] for r in rows], yerr=[r[2] for r in rows], marker="o" if state == "solid" else "^",
                capsize=2, label=f"{state} (ours)")
    reference = paper.table1_sigma("radius")
    marks = [(32 - 2 * c.radius, abs(reference[c.name]) / (4 / 3 * np.pi * c.radius**3 / 32**3) ** (2 / 3)) for c in done if c.name in reference]
    ax.plot([m[0] for m in marks], [m[1] for m in marks], label=f"paper ({state})", **{**fp.PAPER_STYLE, "marker": "s" if state == "solid" else "D"})
    return {"xi_p": [r[0] for r in rows], "abs_sigma_over_phi23": [r[1] for r in rows], "se": [r[2] for r in rows]}


def additivity_panel(ax, state, done):
    """Fig. 5d: |sigma| against phi (log axes, mean +- SE) with the beta fit, the additive guide
    beta = 1 and the paper's values; inset: E_sigma(N_s) with its 95 % interval (laws.py)."""
    ax.set_xlabel(r"$\phi$")
    ax.set_ylabel(r"$|\sigma|$")
    ax.set_xscale("log")
    ax.set_yscale("log")
    if len(done) < 2:
        return None
    done = sorted(done, key=lambda c: c.count)
    by_name = {c.name: c for c in done}
    rows = laws.additivity(by_name, state)
    beta = rows[0]
    phi = np.array([c.volume_fraction() for c in done])
    sig = [fits.mean_se(np.abs(c.sigma0())) for c in done]
    text = fp.law_text(r"$\beta$", beta)
    ax.errorbar(phi, [s[0] for s in sig], yerr=[s[1] for s in sig], fmt="o" if state == "solid" else "^", capsize=2,
                label=f"{state}: {text} (paper {paper.BETA[state]})")
    if state == "solid":  # one additive guide through the smallest solid-like point
        ax.plot(phi, sig[0][0] * phi / phi[0], "k:", lw=1, label=r"additive, $\beta$ = 1")
    # Ticks at the scan's volume fractions: the log axis's own minor labels overlap here.
    ax.set_xticks(phi, [f"{p:.2g}" for p in phi])
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    reference = paper.table1_sigma("number")
    ax.plot([c.count * 4 / 3 * np.pi * c.radius**3 / 32**3 for c in done], [abs(reference.get(c.name, np.nan)) for c in done],
            label=f"paper ({state}, L = 32)", **{**fp.PAPER_STYLE, "marker": "s" if state == "solid" else "D"})
    inset = ax.inset_axes([0.17, 0.64, 0.3, 0.3]) if state == "solid" else ax.child_axes[0]
    ratios = [r for r in rows[1:] if r["estimate"] is not None]
    if ratios:
        n = [int(r["law"].split("(")[1].split(")")[0]) for r in ratios]
        inset.errorbar(n, [r["estimate"] for r in ratios],
                       yerr=np.abs(np.array([r["ci"] for r in ratios]).T - [r["estimate"] for r in ratios]),
                       fmt="o-" if state == "solid" else "^-", ms=3, capsize=2)
    inset.plot([8], [paper.E_SIGMA_8[state]], **{**fp.PAPER_STYLE, "ms": 4, "marker": "s" if state == "solid" else "D"})
    inset.axhline(1.0, color="k", lw=0.5, ls=":")
    inset.set_xlabel(r"$N_s$", fontsize=6)
    inset.set_ylabel(r"$\mathcal{E}_\sigma$ (95 % CI)", fontsize=6)
    inset.tick_params(labelsize=5)
    return {"N_s": [c.count for c in done], "phi": phi.tolist(), "abs_sigma": [s[0] for s in sig], "abs_sigma_se": [s[1] for s in sig],
            "beta": beta, "E_sigma": rows[1:]}


def fig4(conditions, out):
    return scan_figure(conditions, spacing_panel, "radius (Fig. 4)", "best")


def fig5(conditions, out):
    return scan_figure(conditions, additivity_panel, "number (Fig. 5)", "lower right")


def translation_maps(conditions, out):
    fig, axes = grid(len(conditions))
    maps = {c.name: fp.translation_map(ax, c) for ax, c in zip(axes, conditions)}
    return fig, {"maps": maps, "conditions": summaries(conditions)}


def buckling_snapshots(conditions, out):
    """The pre-shear snapshot panels (realisation 0), with its ParaView files while the run file exists."""
    fig, axes = grid(len(conditions), 4.6)
    radii = {c.name: fp.buckling_snapshot(ax, c) for ax, c in zip(axes, conditions)}
    files = [f for f in (paraview(c, 0, out) for c in conditions) if f]
    return fig, {"R_b": radii, "paraview": files, "conditions": summaries(conditions)}


def lability(conditions, out):
    fig, axes = grid(3)
    force = fp.column_curves(axes[0], conditions, "F_L", r"linker force $F_L$")
    activity = fp.column_curves(axes[1], conditions, "A_L", r"update activity $A_L$")
    cumulative = fp.column_curves(axes[2], conditions, "N_new", r"cumulative new linkers $N_{new}$")
    return fig, {"F_L": force, "A_L": activity, "N_new": cumulative, "conditions": summaries(conditions)}


def cell_layers(conditions, out):
    fig, axes = grid(2)
    return fig, {"layers": fp.cell_layers(axes, conditions), "conditions": summaries(conditions)}


def moduli(conditions, out):
    """One panel: G(gamma) of every condition (Figs. 2, S3, S8)."""
    fig, (ax,) = grid(1, 5)
    return fig, {"G": fp.modulus_curves(ax, conditions), "conditions": summaries(conditions)}


def large_strain_forces(conditions, out):
    fig, axes = grid(2)
    tension = fp.column_curves(axes[0], conditions, "T_FB", r"fiber tension $T_{FB}$")
    force = fp.column_curves(axes[1], composites(conditions), "F_L",
                             r"linker force $F_L$")
    return fig, {"T_FB": tension, "F_L": force, "conditions": summaries(conditions)}


def voided_ratio(conditions, out):
    """Fig. S12: (a) G(gamma) of the voided networks; (b, c) G_spheroid / G_void, the ratio of the
    ensemble means over the realisations both hold, with its 95 % bootstrap interval (pairs kept)."""
    fig, axes = grid(3)
    voided = {c.name: c for c in conditions if c.name.startswith("voided")}
    curves = fp.modulus_curves(axes[0], list(voided.values()))
    ratios = {}
    for ax, state in zip(axes[1:], ("solid", "fluid")):
        for c in by_state(conditions, state):
            ref = voided.get("voided-" + c.name.split("-")[2])
            shared = sorted(set(c.indices) & set(ref.indices)) if ref else []
            if len(shared) < 2:
                continue
            n = min(len(c.gamma()), len(ref.gamma()))
            rows = {cond.name: [cond.indices.index(i) for i in shared] for cond in (c, ref)}
            ratio, ci = laws.ratio_of_means(c.column("G")[rows[c.name], 1:n], ref.column("G")[rows[ref.name], 1:n])
            gamma = c.gamma()[1:n]
            ax.errorbar(gamma, ratio, yerr=np.abs(ci - ratio), marker=".", capsize=2, label=f"{c.name.split('-')[2]} (M = {len(shared)})")
            ratios[c.name] = {"gamma": gamma.tolist(), "ratio": ratio.tolist(), "ci": ci.T.tolist(), "M": len(shared)}
        ax.axhline(1.0, color="k", lw=0.5)
        ax.set_xlabel(r"$\gamma$")
        ax.set_ylabel(rf"$G_{{spheroid}} / G_{{void}}$ ({state}, 95 % CI)")
        ax.legend(fontsize=6)
    return fig, {"G_void": curves, "ratio": ratios, "conditions": summaries(conditions)}


def nonaffinity_energy(conditions, out):
    fig, axes = grid(3)
    drawn = {name: fp.column_curves(ax, conditions, name, ylabel)
             for ax, name, ylabel in zip(axes, ("U_NA", "E_stretch", "E_bend"),
                                         ("nonaffinity $U_{NA}$", "stretching energy", "bending energy"))}
    return fig, {**drawn, "conditions": summaries(conditions)}


def linker_contraction(conditions, out):
    """Fig. S14: (a) G(gamma), (b) the linker force, (c) each slow protocol's G(0.01) and F_L(0.01)
    over the standard one, ratios of paired means with 95 % intervals (laws.slow_contraction)."""
    fig, axes = grid(3)
    curves = fp.modulus_curves(axes[0], conditions)
    force = fp.column_curves(axes[1], composites(conditions), "F_L",
                             r"linker force $F_L$")
    by_name = {c.name: c for c in conditions}
    ratios = [r for state in ("solid", "fluid") for r in laws.slow_contraction(by_name, state) if not r["law"].startswith("|σ")]
    drawn = [(k, r) for k, r in enumerate(ratios) if r["status"] == "measured" and r["M"] >= laws.MIN_M]
    if drawn:
        estimates = np.array([r["estimate"] for _, r in drawn])
        axes[2].errorbar([k for k, _ in drawn], estimates, yerr=np.abs(np.array([r["ci"] for _, r in drawn]).T - estimates), fmt="o", capsize=2)
    else:
        axes[2].text(0.5, 0.5, f"not measured (M < {laws.MIN_M} paired realisations)", transform=axes[2].transAxes, ha="center", fontsize=7)
    axes[2].axhline(1.0, color="k", lw=0.5)
    short = [re.sub(r"^(\S+)\(0\.01\) (\dx) slow / 1× \((\w+), 8 × R3\)$", r"\1 \2\n\3", r["law"]) for r in ratios]  # "G 2x\nsolid"
    axes[2].set_xticks(range(len(ratios)), short, fontsize=6)
    axes[2].set_ylabel("slow / 1× (paired, 95 % CI)")
    return fig, {"G": curves, "F_L": force, "ratios": ratios, "conditions": summaries(conditions)}


def sensitivity_study(conditions, out):
    """Issue 22: (a) G(gamma) of every condition; (b, c, d) the paired differences of G - G_pass,
    sigma(0) and the passive control's E_FB(gamma_m) from ours per variant (95 % intervals), both
    selections (analysis/sensitivity.py)."""
    fig, axes = grid(4)
    curves = fp.modulus_curves(axes[0], conditions)
    rows = sensitivity.evaluate({c.name: c for c in conditions})
    variants = [v for v in sensitivity.VARIANTS if sensitivity.VARIANTS[v][0] != sensitivity.OURS]
    for ax, q, ylabel in ((axes[1], "gain", r"$\Delta(G - G_{pass})$ vs ours"), (axes[2], "sigma0", r"$\Delta\sigma(0)$ vs ours"),
                          (axes[3], "E_pass", r"$\Delta E_{FB,pass}(\gamma_m)$ vs ours")):
        for k, selection in enumerate(sensitivity.SELECTIONS):
            drawn = [(j, r) for j, v in enumerate(variants) for r in rows if r["variant"] == v and r["selection"] == selection and q in r["difference"]]
            if drawn:
                d = [r["difference"][q] for _, r in drawn]
                ax.errorbar([j + 0.15 * k for j, _ in drawn], [x["estimate"] for x in d],
                            yerr=np.abs(np.array([x["ci"] for x in d]).T - [x["estimate"] for x in d]), fmt="os"[k], capsize=2,
                            label=f"{selection} (M = {', '.join(str(r['M']) for _, r in drawn)})")
        ax.axhline(0.0, color="k", lw=0.5)
        ax.set_xlim(-0.5, len(variants) - 0.5)
        ax.set_xticks(range(len(variants)), [v.split(" (")[0] for v in variants], fontsize=6)
        ax.set_ylabel(ylabel + " (95 % CI)")
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=5)
    return fig, {"G": curves, "variants": rows, "conditions": summaries(conditions)}


def box_panel(ax, study, value, ylabel, band=None):
    """Per state, value(row) = (estimate, 95 % interval, M) of each measured box against L, or
    None where a box has none; band the quantity whose small-R range is drawn behind them."""
    for state, marker in zip(finite_size.STATES, "o^"):
        points = [(r["box"], *value(r)) for r in study[state]["rows"] if r["status"] == "measured" and value(r)]
        if points:
            boxes, estimates, cis, ms = zip(*points)
            v = np.array(estimates)
            ax.errorbar(boxes, v, yerr=np.abs(np.array(cis).T - v), fmt=marker + "-", capsize=2,
                        label=f"{state} (M = {', '.join(str(m) for m in ms)})")
        small = study[state]["small_r"]
        if band and small:
            ax.axhspan(*small[band], alpha=0.15, color="C0" if state == "solid" else "C1", label=f"{state}, R = {small['radii'][0]}–{small['radii'][-1]}")
    ax.set_xlabel("box side $L$")
    ax.set_ylabel(ylabel, fontsize=7)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=5)


def medium_panel(ax, study):
    boxes = {r["ropes"]["box"]: r for s in study.values() for r in s["rows"] if r.get("ropes") and "floor" in r["ropes"]}
    if not boxes:
        ax.text(0.5, 0.5, "no voided control counts its ropes", transform=ax.transAxes, ha="center", fontsize=7)
        return
    sides = sorted(boxes)
    ax.errorbar(sides, [boxes[b]["G_void"][0] for b in sides], yerr=[boxes[b]["G_void"][1] for b in sides], fmt="s:", color="grey",
                mfc="none", capsize=2, label="voided, mean ± SE (M = " + ", ".join(str(boxes[b]["ropes"]["M"]) for b in sides) + ")")
    ax.plot(sides, [boxes[b]["ropes"]["floor"] for b in sides], "k_", ms=12, ls="none", label="rope floor $N_+ G_1$ (mean)")
    ax.set_xlabel("box side $L$")
    ax.set_ylabel(f"$G_{{void}}({laws.GAMMA_M:g})$", fontsize=7)
    ax.legend(fontsize=5)


def finite_size_study(conditions, out):
    """Issue 22: the rescaled |sigma|/phi^(2/3) and G - G_pass at R = 6 against the box side L,
    per state with 95 % intervals, and the band of the small-R values where Fig. 4's conditions are
    summarised (analysis/finite_size.py); (c) (G - G_pass)/G_void per state as it is; (d) the
    voided network's own G(gamma_m) per box beside the floor its plate-to-plate ropes set."""
    fig, axes = grid(4)
    study = finite_size.evaluate({c.name: c for c in conditions})
    for ax, q in zip(axes, finite_size.QUANTITIES):
        box_panel(ax, study, lambda r, q=q: (r["values"][q]["rescaled"], r["values"][q]["rescaled_ci"], r["M"]),
                  f"{finite_size.QUANTITIES[q]}, rescaled to the reference box (95 % CI)", band=q)
    box_panel(axes[2], study, lambda r: (r["relative"]["estimate"], r["relative"]["ci"], r["relative"]["M"]) if r["relative"] else None,
              f"{finite_size.RELATIVE} (95 % CI)")
    medium_panel(axes[3], study)
    return fig, {"study": study, "conditions": summaries(conditions)}


FIGURES = {
    "table1-prestress": table1, "fig1-deformation": fig1, "fig2-large-strain": moduli, "fig3-single-spheroid": fig3,
    "fig4-radius": fig4, "fig5-multiple": fig5, "figS1-translation-maps": translation_maps,
    "figS2-prestress-snapshots": buckling_snapshots, "figS3-toy-model": moduli,
    "figS4-linker-lability-sigma": lability, "figS5-cell-layers": cell_layers,
    "figS6-pretension-single": buckling_snapshots, "figS7-lability-radius": lability,
    "figS8-aggregated-dispersed": moduli, "figS9-pretension-multiple": buckling_snapshots,
    "figS10-lability-number": lability, "figS11-large-strain-forces": large_strain_forces,
    "figS12-voided-networks": voided_ratio, "figS13-nonaffinity-energy": nonaffinity_energy,
    "figS14-linker-contraction": linker_contraction,
    "sensitivity-fluid-protocol": sensitivity_study, "finite-size-R6": finite_size_study,
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("job", choices=sorted(FIGURES))
    parser.add_argument("--store", required=True, help="the realisations' summaries (STORE/<condition>/rNNNN.json)")
    parser.add_argument("--runs", help="run files to summarise into the store first")
    parser.add_argument("--out", required=True)
    parser.add_argument("--conditions", nargs="+", required=True)
    parser.add_argument("--also", nargs="*", default=[], help="conditions of other jobs drawn too where the store holds them")
    a = parser.parse_args()
    os.makedirs(a.out, exist_ok=True)
    store = SummaryStore(a.store)
    try:
        conditions = [Condition.load(name, store, a.runs) for name in dict.fromkeys(a.conditions)]
        also = [c for c in (Condition.load(name, store) for name in dict.fromkeys(a.also) if name not in a.conditions) if len(c)]
    except OptionsMismatch as e:
        print(f"{a.job}: {e}", file=sys.stderr)
        return 2
    empty = [c.name for c in conditions if not len(c)]
    if len(empty) == len(conditions):  # leaves an earlier figure in place rather than an empty one
        print(f"{a.job}: no condition has a summarised realisation in {a.store}; nothing drawn", file=sys.stderr)
        return 1
    if empty:
        print(f"{a.job}: no complete realisation yet in {', '.join(empty)}; drawing the others", file=sys.stderr)
    drawn = [c for c in conditions if len(c)] + also
    fig, numbers = FIGURES[a.job](drawn, a.out)
    sizes = sorted({len(c) for c in drawn})
    m = f"{sizes[0]}" if len(sizes) == 1 else f"{sizes[0]}–{sizes[-1]}"
    paper_note = "; paper's values red" if fp.shows_paper_values(fig) else ""
    title = f"{a.job}: M = {m} realisation(s) per condition drawn (mean ± SE{paper_note})"
    fig.suptitle("\n".join(textwrap.wrap(title, int(15 * fig.get_figwidth()))), fontsize=8)  # a one-panel figure takes two lines
    fig.tight_layout()
    for ext in ("png", "pdf"):  # no creation date: a redraw of the same summaries gives the same bytes
        fig.savefig(os.path.join(a.out, f"{a.job}.{ext}"), dpi=150, metadata={"CreationDate": None} if ext == "pdf" else None)
    with open(os.path.join(a.out, f"{a.job}.json"), "w") as f:
        json.dump(finite({"job": a.job, "store": os.path.relpath(a.store, a.out), "numbers": numbers}), f, indent=1, allow_nan=False)
    print(f"{a.job}: wrote {a.out}/{a.job}.png, .pdf, .json")
    return 1 if empty else 0


if __name__ == "__main__":
    sys.exit(main())
