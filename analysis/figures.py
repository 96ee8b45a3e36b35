#!/usr/bin/python3
"""Draws one figure (or table) of the paper from the conditions a job ran.

usage: analysis/figures.py JOB --runs DIR --out DIR --conditions NAME...
Writes OUT/JOB.png, OUT/JOB.pdf and OUT/JOB.json (the numbers drawn, with ensemble sizes),
plus ParaView files for the snapshot figures. Called by jobs/lib/ensemble.sh (`analyse`).
"""
import argparse
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import figure_panels as fp  # noqa: E402
import fits  # noqa: E402
from ensemble import Condition  # noqa: E402
from snapshot_xdmf import write_snapshot  # noqa: E402


def radius_of(name):
    return float(re.search(r"(\d+)xR([\d.]+)", name).group(2))


def count_of(name):
    return int(re.search(r"(\d+)xR", name).group(1))


def by_state(conditions, state):
    return [c for c in conditions if c.name.startswith(state + "-")]


def composites(conditions):
    """The spheroid conditions (not intact, voided or toy)."""
    return [c for c in conditions if c.name.startswith(("solid", "fluid"))]


def volume_fraction(condition):
    """phi = 4 pi N_s R^3 / (3 V_box) of a spheroid condition, V_box = L^3 (paper, Methods)."""
    return count_of(condition.name) * 4 / 3 * np.pi * radius_of(condition.name) ** 3 / condition.first.box**3


def grid(n, width=4.0):
    """n panels: one row up to three, else two rows."""
    rows = 1 if n <= 3 else 2
    cols = -(-n // rows)
    fig, axes = plt.subplots(rows, cols, figsize=(width * cols, 3.4 * rows), squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, list(axes.flat[:n])


def summaries(conditions):
    return {c.name: c.summary(fp.GAMMA_M) for c in conditions}


def table1(conditions, out):
    fig, (ax,) = grid(1, 6)
    names = [c.name for c in conditions]
    s = summaries(conditions)
    ax.errorbar(range(len(names)), [abs(s[n].get("sigma0", np.nan)) for n in names],
                yerr=[s[n].get("sigma0_se", np.nan) for n in names], fmt="o")
    ax.set_xticks(range(len(names)), [fp.label(n) for n in names], rotation=70, fontsize=6)
    ax.set_yscale("log")
    ax.set_ylabel(r"$|\sigma|$ at $\gamma = 0$")
    return fig, {"conditions": s}


def fig1(conditions, out):
    (c,) = conditions
    r = c.first
    fig, axes = grid(2)
    files = []
    for ax, step in zip(axes, (0, r.snapshot_steps()[-1])):
        files.append(write_snapshot(r, step, os.path.join(out, f"fig1-deformation-step_{step:04d}")))
        fp.buckling_snapshot(ax, c, step)
        ax.set_title(f"{fp.label(c.name)}, $\\gamma$ = {r.steps['gamma'][step]:.3f}", fontsize=7)
    return fig, {"paraview": [os.path.basename(f) for f in files], "conditions": summaries(conditions)}


def fig3(conditions, out):
    fig, axes = grid(4)
    curves = fp.modulus_curves(axes[0], conditions)
    spheroids = composites(conditions)
    points = fp.modulus_against_prestress(axes[1], spheroids, fit_to="solid-")  # passive anchors G_pass
    profiles = fp.tension_profiles(axes[2], spheroids)
    axes[3].set_xlabel(r"$\chi_L(\gamma_m)$")
    axes[3].set_ylabel(r"$\ln(\Delta G / |\sigma|^{1.4})$")
    turnover = {}
    for state in ("solid", "fluid"):
        passive = [c for c in spheroids if c.name.startswith(state + "-passive")]
        active = [c for c in spheroids if c.name.startswith(state + "-active")]
        if not passive or not len(passive[0]) or not active:
            continue
        g_pass = np.mean(passive[0].at("G", fp.GAMMA_M))
        chi = np.array([np.mean(c.at("chi_L", fp.GAMMA_M)) for c in active])
        dg = np.array([np.mean(c.at("G", fp.GAMMA_M)) - g_pass for c in active])
        sig = np.array([abs(np.mean(c.sigma0())) for c in active])
        ok = dg > 0  # the logarithm needs a stiffening
        entry = {"chi_L": chi.tolist(), "delta_G": dg.tolist(), "abs_sigma": sig.tolist(), "points_used": int(ok.sum())}
        if ok.sum() >= 2:
            fit = fits.fit_turnover(chi[ok], dg[ok], sig[ok])
            entry["fit"] = fit
            axes[3].plot(chi[ok], np.log(dg[ok] / sig[ok] ** 1.4), "o", label=f"{state}: $\\lambda$ = {fit['lam']:.1f}")
        turnover[state] = entry
    axes[3].legend(fontsize=6)
    return fig, {"G": curves, "G_vs_sigma": points, "tension_profiles": profiles, "turnover": turnover,
                 "conditions": summaries(conditions)}


def scan_figure(conditions, scan_panel):
    """Figs. 4 and 5: (a, b) G(gamma) of the solid- and fluid-like scans, (c) G(0.01) against
    |sigma| with the alpha fit, (d) the scan's own panel, (e) the pre-shear tension profile,
    (f) F_L against gamma."""
    fig, axes = grid(6)
    curves = {s: fp.modulus_curves(ax, by_state(conditions, s)) for ax, s in zip(axes[:2], ("solid", "fluid"))}
    points = fp.modulus_against_prestress(axes[2], conditions, fit_to="solid-active")
    scan = {state: scan_panel(axes[3], state, [c for c in by_state(conditions, state) if len(c)])
            for state in ("solid", "fluid")}
    axes[3].legend(fontsize=6)
    profiles = fp.tension_profiles(axes[4], conditions)
    force = fp.column_curves(axes[5], conditions, "F_L", r"linker force $F_L$")
    return fig, {"G": curves, "G_vs_sigma": points, "scan": {k: v for k, v in scan.items() if v},
                 "tension_profiles": profiles, "F_L": force, "conditions": summaries(conditions)}


def spacing_panel(ax, state, done):
    """Fig. 4d: |sigma| / phi^(2/3) against the periodic spacing xi_p = L - 2R."""
    ax.set_xlabel(r"$\xi_p = L - 2R$")
    ax.set_ylabel(r"$|\sigma| / \phi^{2/3}$")
    if not done:
        return None
    points = sorted((c.first.box - 2 * radius_of(c.name), abs(np.mean(c.sigma0())) / volume_fraction(c) ** (2 / 3)) for c in done)
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    ax.plot(xs, ys, "o-", label=state)
    return {"xi_p": xs, "abs_sigma_over_phi23": ys}


def additivity_panel(ax, state, done):
    """Fig. 5d: |sigma| against phi with the beta fit, and E_sigma(N_s)."""
    ax.set_xlabel(r"$\phi$")
    ax.set_ylabel(r"$|\sigma|$")
    if len(done) < 2:
        return None
    n = np.array([count_of(c.name) for c in done])
    phi = np.array([volume_fraction(c) for c in done])
    sig = np.array([abs(np.mean(c.sigma0())) for c in done])
    _, beta = fits.fit_power_law(phi, sig)
    ratio = fits.additivity_ratio(sig, n, sig[n == 1][0] if np.any(n == 1) else np.nan)
    ax.loglog(phi, sig, "o", label=rf"{state}: $\beta$ = {beta:.2f}")
    return {"N_s": n.tolist(), "phi": phi.tolist(), "abs_sigma": sig.tolist(), "beta": beta, "E_sigma": ratio.tolist()}


def fig4(conditions, out):
    return scan_figure(conditions, spacing_panel)


def fig5(conditions, out):
    return scan_figure(conditions, additivity_panel)


def translation_maps(conditions, out):
    fig, axes = grid(len(conditions))
    gamma = 0.03 if max(conditions[0].gamma()) >= 0.03 else 0.01
    maps = {}
    for ax, c in zip(axes, conditions):
        image, maps[c.name] = fp.translation_map(ax, c, gamma)
        fig.colorbar(image, ax=ax, shrink=0.8, label="mean nonaffine translation")
    return fig, {"maps": maps, "conditions": summaries(conditions)}


def buckling_snapshots(conditions, out):
    """The pre-shear snapshot panels, with each condition's realisation 0 also as ParaView files."""
    fig, axes = grid(len(conditions), 3.2)
    radii = {c.name: fp.buckling_snapshot(ax, c) for ax, c in zip(axes, conditions)}
    files = [os.path.basename(write_snapshot(c.first, 0, os.path.join(out, f"{c.name}-step_0000"))) for c in conditions]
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
    fig, axes = grid(3)
    voided = [c for c in conditions if c.name.startswith("voided")]
    curves = fp.modulus_curves(axes[0], voided)
    ratios = {}
    for ax, state in zip(axes[1:], ("solid", "fluid")):
        for c in by_state(conditions, state):
            geometry = c.name.split("-")[2]
            ref = [v for v in voided if v.name == f"voided-{geometry}"]
            if not len(c) or not ref or not len(ref[0]):
                continue
            gamma, g, _ = c.curve("G")
            _, g_void, _ = ref[0].curve("G")
            n = min(len(g), len(g_void))
            ratio = g[1:n] / g_void[1:n]
            ax.plot(gamma[1:n], ratio, ".-", label=geometry)
            ratios[c.name] = {"gamma": gamma[1:n].tolist(), "ratio": ratio.tolist()}
        ax.axhline(1.0, color="k", lw=0.5)
        ax.set_xlabel(r"$\gamma$")
        ax.set_ylabel(rf"$G_{{spheroid}} / G_{{void}}$ ({state})")
        ax.legend(fontsize=6)
    return fig, {"G_void": curves, "ratio": ratios, "conditions": summaries(conditions)}


def nonaffinity_energy(conditions, out):
    fig, axes = grid(3)
    drawn = {name: fp.column_curves(ax, conditions, name, ylabel)
             for ax, name, ylabel in zip(axes, ("U_NA", "E_stretch", "E_bend"),
                                         ("nonaffinity $U_{NA}$", "stretching energy", "bending energy"))}
    return fig, {**drawn, "conditions": summaries(conditions)}


def linker_contraction(conditions, out):
    fig, axes = grid(2)
    curves = fp.modulus_curves(axes[0], conditions)
    force = fp.column_curves(axes[1], composites(conditions), "F_L",
                             r"linker force $F_L$")
    return fig, {"G": curves, "F_L": force, "conditions": summaries(conditions)}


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
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("job", choices=sorted(FIGURES))
    parser.add_argument("--runs", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--conditions", nargs="+", required=True)
    a = parser.parse_args()
    os.makedirs(a.out, exist_ok=True)
    conditions = [Condition(os.path.join(a.runs, name)) for name in dict.fromkeys(a.conditions)]
    empty = [c.name for c in conditions if not len(c)]
    if empty:
        print(f"{a.job}: no complete realisation yet in {', '.join(empty)}; drawing the others", file=sys.stderr)
    fig, numbers = FIGURES[a.job]([c for c in conditions if len(c)], a.out)
    fig.suptitle(f"{a.job}: M = {min(len(c) for c in conditions)} realisation(s) per condition", fontsize=8)
    fig.tight_layout()
    for ext in ("png", "pdf"):
        fig.savefig(os.path.join(a.out, f"{a.job}.{ext}"), dpi=150)
    with open(os.path.join(a.out, f"{a.job}.json"), "w") as f:
        json.dump({"job": a.job, "runs": os.path.abspath(a.runs), "numbers": numbers}, f, indent=1, default=float)
    print(f"{a.job}: wrote {a.out}/{a.job}.png, .pdf, .json")
    return 1 if empty else 0


if __name__ == "__main__":
    sys.exit(main())
