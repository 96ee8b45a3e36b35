"""Panels shared by the figure jobs: each draws one kind of plot from Conditions (their
realisations' summaries) on an axis and returns the numbers it drew, so that the job summaries
hold exactly what the figures show. Ensemble curves are mean +- SE over realisations; the
paper's values, where it gives numbers, are drawn as red open markers (paper_values.py)."""
import re

import matplotlib.colors
import matplotlib.patches
import numpy as np

import fits
import laws
import paper_values as paper

GAMMA_M = 0.01
PAPER_COLOR = "red"
PAPER_STYLE = {"marker": "s", "mfc": "none", "mec": PAPER_COLOR, "ls": "none", "ms": 6}


def shows_paper_values(fig):
    """Whether any panel carries one of the paper's values (a marker or outline in PAPER_COLOR),
    so that a figure's title names them only where they are drawn."""
    red = matplotlib.colors.to_rgba(PAPER_COLOR)
    for ax in [a for top in fig.get_axes() for a in (top, *top.child_axes)]:  # insets are child axes
        for line in ax.get_lines():
            if matplotlib.colors.to_rgba(line.get_markeredgecolor()) == red and np.isfinite(np.asarray(line.get_ydata(), dtype=float)).any():
                return True
        if any(matplotlib.colors.to_rgba(patch.get_edgecolor()) == red for patch in ax.patches):
            return True
    return False


def label(name):
    """'solid-active-1xR4.77-aim0.1' -> 'solid active 1xR4.77 aim0.1'; 'intact-L20' -> 'intact'."""
    return "intact" if name.startswith("intact") else name.replace("-", " ")


def spheroid_set(name):
    """The cavities and tag a condition's spheroids share ('fluid-active-1xR4.77-aim0.1' ->
    '1xR4.77-aim0.1'), None for a control without spheroids."""
    words = name.split("-")
    return "-".join(words[2:]) if words[0] in ("solid", "fluid") else None


def cavity_set(name):
    """The cavities of a spheroid or voided condition ('voided-4xR3' -> '4xR3'), None for the
    intact network and the toy control."""
    return "-".join(name.split("-")[1:]) if name.startswith("voided-") else spheroid_set(name)


def set_order(key):
    """Spheroid sets by number, radius, box and tag."""
    m = re.match(r"(\d+)xR([\d.]+)(.*)", key)
    return (int(m.group(1)), float(m.group(2)), m.group(3)) if m else (0, 0.0, key)


def curve_style(name, names):
    """How a condition is drawn among the conditions `names`: its colour names its spheroid set,
    the same in every panel of a figure; solid-like full lines and circles, fluid-like dashed lines
    and triangles; passive markers open, active ones filled. Controls are dotted open squares: the
    intact network black, a voided one grey, or its cavities' colour when several are drawn.
    The toy control's inclusions likewise: rigid like solid-like, floppy like fluid-like, each its
    own colour; noncontractile markers open."""
    if name in laws.TOY_CONDITIONS:
        floppy = name.startswith("toy-floppy")
        return {"color": "C0" if floppy else "C1", "ls": "--" if floppy else "-", "marker": "^" if floppy else "o",
                "mfc": "none" if name.endswith("-noncontractile") else None}
    sets = sorted({cavity_set(n) for n in names} - {None}, key=set_order)
    colour = f"C{sets.index(cavity_set(name)) % 10}" if cavity_set(name) else None
    if spheroid_set(name) is None:
        several_voided = sum(n.startswith("voided-") for n in names) > 1
        control = "black" if name.startswith("intact") else colour if colour and several_voided else "grey"
        return {"color": control, "ls": ":", "marker": "s", "mfc": "none"}
    fluid = name.startswith("fluid")
    return {"color": colour, "ls": "--" if fluid else "-", "marker": "^" if fluid else "o",
            "mfc": "none" if "-passive-" in name else None}


def legend(ax, entries):
    """A legend above the curves that hides none of them: the y range grows by the height the
    legend takes; one column up to 6 entries, else two compact columns of smaller type."""
    many = entries > 6
    shown = ax.legend(fontsize=5 if many else 6, ncol=2 if many else 1, loc="upper center", handlelength=1.5,
                      columnspacing=0.8, handletextpad=0.4)
    height = shown.get_window_extent(ax.figure.canvas.get_renderer()).transformed(ax.transAxes.inverted()).height
    low, high = ax.get_ylim()
    ax.set_ylim(low, low + (high - low) / max(1 - height - 0.03, 0.3))


def curve_label(condition, curves):
    """A curve's legend entry: the condition, and its sigma(0) while the legend is short enough
    (up to 6 curves) to take it."""
    return label(condition.name) + (sigma_text(condition) if curves <= 6 else "")


def sigma_text(condition):
    if not condition.has_column("sigma") or condition.name.startswith(("intact", "voided")):
        return ""
    return f" ($\\sigma$ = {np.mean(condition.sigma0()):.2e})"


def column_curves(ax, conditions, column, ylabel, skip_zero=False, overlay=None):
    """Ensemble mean +- SE of one step column against gamma, one curve per condition; overlay(ax,
    drawn) draws more labelled marks before the legend and returns how many entries it added."""
    drawn = {}
    names = [c.name for c in conditions]
    shown = [c for c in conditions if len(c) and c.has_column(column)]
    for c in shown:
        gamma, mean, se = c.curve(column)
        k = slice(1, None) if skip_zero else slice(None)
        ax.errorbar(gamma[k], mean[k], yerr=se[k], ms=3, capsize=2, label=curve_label(c, len(shown)), **curve_style(c.name, names))
        drawn[c.name] = {"gamma": gamma.tolist(), "mean": mean.tolist(), "se": se.tolist(), "M": len(c)}
    ax.set_xlabel(r"shear strain $\gamma$")
    ax.set_ylabel(ylabel)
    if drawn:
        legend(ax, len(drawn) + (overlay(ax, drawn) if overlay else 0))
    else:
        ax.text(0.5, 0.5, "no condition of this panel was run", transform=ax.transAxes, ha="center", fontsize=7)
    return drawn


def paper_moduli(ax, drawn):
    """The paper's G(0.01) of the drawn conditions where it gives one (Fig. 5a): one legend entry."""
    marks = [paper.G_M[n] for n in drawn if n in paper.G_M]
    if not marks:
        return 0
    ax.plot([GAMMA_M] * len(marks), marks, label="paper", **PAPER_STYLE)
    return 1


def modulus_curves(ax, conditions):
    """G(gamma) of every condition, with the paper's G(0.01) where it gives one."""
    return column_curves(ax, conditions, "G", r"apparent shear modulus $G$", skip_zero=True, overlay=paper_moduli)


def law_text(symbol, row):
    """A law of laws.py for a legend: the value and its 95 % interval, or why there is none."""
    if row["estimate"] is None:
        return row["status"]
    if row["M"] < laws.MIN_M:
        return f"{symbol} = {row['estimate']:.3g} (M = {row['M']}: no interval)"
    return f"{symbol} = {row['estimate']:.3g} [{row['ci'][0]:.3g}, {row['ci'][1]:.3g}]"


def paired_gain(active, passive):
    """Per-realisation G(gamma_m) - G_pass(gamma_m) on the realisations both conditions hold."""
    shared = sorted(set(active.indices) & set(passive.indices))
    g_a = dict(zip(active.indices, active.at("G", GAMMA_M)))
    g_p = dict(zip(passive.indices, passive.at("G", GAMMA_M)))
    return np.array([g_a[i] - g_p[i] for i in shared])


def gain_against_prestress(ax, conditions, fit):
    """Fig. 3b / 4c / 5c: the paired excess G - G_pass at gamma_m against |sigma(0)| (mean +- SE),
    and the law G - G_pass = C_pre |sigma|^alpha fitted to the solid-like points (laws.py)."""
    by_name = {c.name: c for c in conditions}
    names = list(by_name)
    points = {}
    for c in conditions:
        passive = by_name.get(c.name.replace("-active-", "-passive-").split("-aim")[0])
        if "-active-" not in c.name or passive is None or not len(c) or not len(passive):
            continue
        gain = paired_gain(c, passive)
        s, s_se = fits.mean_se(np.abs(c.sigma0()))
        g, g_se = fits.mean_se(gain)
        ax.errorbar(s, g, xerr=s_se, yerr=g_se, ms=4, capsize=2, label=label(c.name),
                    **{**curve_style(c.name, names), "ls": "none"})
        points[c.name] = {"abs_sigma": float(s), "abs_sigma_se": float(s_se), "delta_G": float(g), "delta_G_se": float(g_se), "M": len(gain)}
    alpha, c_pre = fit
    if alpha["estimate"] is not None and c_pre["estimate"] is not None:
        x = np.array([p["abs_sigma"] for n, p in points.items() if n.startswith("solid")])
        xs = np.linspace(x.min(), x.max(), 50)  # the fitted range only
        ax.plot(xs, c_pre["estimate"] * xs ** alpha["estimate"], "k--", lw=1, label="fit " + law_text(r"$\alpha$", alpha) + " (paper 1.4)")
    else:
        ax.text(0.5, 0.05, f"α: {alpha['verdict']}", transform=ax.transAxes, ha="center", fontsize=6, wrap=True)
    ax.axhline(0.0, color="grey", lw=0.5)
    ax.set_xlabel(r"$|\sigma|$ at $\gamma = 0$")
    ax.set_ylabel(rf"$G - G_{{pass}}$ at $\gamma_m$ = {GAMMA_M} (paired)")
    if points:
        ax.legend(fontsize=5)
    return {"points": points, "alpha": alpha, "C_pre": c_pre}


def tension_profiles(ax, conditions):
    """Mean pre-shear bond tension against distance from the nearest spheroid surface."""
    drawn = {}
    names = [c.name for c in conditions]
    shown = [(c, [r.get("tension_profile") for r in c.realisations if r.get("tension_profile")]) for c in conditions]
    shown = [(c, profiles) for c, profiles in shown if profiles]
    for c, profiles in shown:
        n = min(len(p["tension"]) for p in profiles)
        values = np.array([[np.nan if v is None else v for v in p["tension"][:n]] for p in profiles], dtype=float)
        mean, se = fits.mean_se(values, axis=0)
        centres = np.array(profiles[0]["distance"][:n])
        ax.errorbar(centres, mean, yerr=se, ms=3, capsize=2, label=curve_label(c, len(shown)), **curve_style(c.name, names))
        drawn[c.name] = {"distance": centres.tolist(), "tension": mean.tolist(), "se": se.tolist(), "M": len(profiles)}
    ax.set_xlabel("distance from the spheroid surface")
    ax.set_ylabel("mean fiber tension before shear")
    legend(ax, len(drawn))
    return drawn


def field_image(ax, field, extent, cmap, label_text, vmin=None, vmax=None):
    """A yz field (rows y, columns z) with its colourbar."""
    image = ax.imshow(np.array(field, dtype=float).T, origin="lower", extent=extent, cmap=cmap, vmin=vmin, vmax=vmax)
    bar = ax.figure.colorbar(image, ax=ax, shrink=0.7, pad=0.02)
    bar.set_label(label_text, fontsize=6)
    bar.ax.tick_params(labelsize=5)
    return image


def buckling_snapshot(ax, condition, step=0):
    """Realisation 0 at `step`, yz maps (summed over x): bond tension on the left half (y < 0),
    the number of marked bonds on the right half (y >= 0), the cavities (dotted), the ensemble
    R_b (solid circle) and the paper's (dashed). Returns R_b as mean +- SE over the realisations."""
    radii = list(condition.values("R_b").values())
    r_b, r_b_se = fits.mean_se(radii)
    first = condition.first
    pictures = first.get("pictures", {})
    shown = pictures.get(str(step))
    half = first.box / 2
    if shown:
        tension, marked = np.array(shown["tension"], dtype=float), np.array(shown["marked"], dtype=float)
        n = tension.shape[0] // 2
        scale = max(np.nanmax(np.abs(tension)), 1e-12)
        field_image(ax, tension[:n], [-half, 0, -half, half], "coolwarm", "mean bond tension", -scale, scale)
        field_image(ax, marked[n:], [0, half, -half, half], "Greys", "marked bonds per bin")
    for cav in first.cavities:
        ax.add_patch(matplotlib.patches.Circle((cav[1], cav[2]), cav[3], fill=False, ls=":", color="grey"))
        if len(radii) and condition.name.startswith(("solid", "fluid")):
            ax.add_patch(matplotlib.patches.Circle((cav[1], cav[2]), r_b, fill=False, color="k"))
        if condition.name in paper.R_B and paper.R_B[condition.name] > 0:
            ax.add_patch(matplotlib.patches.Circle((cav[1], cav[2]), paper.R_B[condition.name], fill=False, ls="--", color=PAPER_COLOR))
    ax.set_xlim(-half, half)
    ax.set_ylim(-half, half)
    ax.set_aspect("equal")
    gamma = shown["gamma"] if shown else float("nan")
    paper_text = f" (paper {paper.R_B[condition.name]})" if condition.name in paper.R_B else ""
    ax.set_title(label(condition.name) + sigma_text(condition) + f"\n$\\gamma$ = {gamma:.3g}, $R_b$ = {r_b:.1f}{paper_text}", fontsize=7)
    ax.set_xlabel("y")
    ax.set_ylabel("z")
    return {"R_b": float(r_b), "R_b_se": float(r_b_se), "M": len(radii), "gamma": gamma,
            "marked_bonds_r0": first.get("marked_bonds")}


def translation_map(ax, condition):
    """Fig. S1: mean total fiber translation by reference yz bin, averaged over the realisations."""
    maps = [r.get("translation") for r in condition.realisations if r.get("translation")]
    mean = np.nanmean(np.array([[[np.nan if v is None else v for v in row] for row in m["map"]] for m in maps], dtype=float), axis=0)
    half = condition.first.box / 2
    field_image(ax, mean, [-half, half, -half, half], "viridis", "mean fiber translation")
    gamma = maps[0]["gamma"]
    ax.set_title(label(condition.name) + sigma_text(condition) + f", $\\gamma$ = {gamma:.3f}", fontsize=7)
    ax.set_xlabel("y")
    ax.set_ylabel("z")
    return {"gamma": gamma, "M": len(maps), "mean_translation": float(np.nanmean(mean)), "max_translation": float(np.nanmax(mean))}


def cell_layers(axes, conditions):
    """tau_max and Delta by cell layer at gamma = 0: mean and sample SD over the cells of all
    realisations (paper, Methods: layer profiles report the SD, not the SE)."""
    drawn = {}
    for c in conditions:
        layers = [r.get("cell_layers") for r in c.realisations if r.get("cell_layers")]
        if not layers:
            continue
        n = min(len(lay["count"]) for lay in layers)
        count = np.sum([lay["count"][:n] for lay in layers], axis=0)
        out = {"cells": count.tolist(), "M": len(layers)}
        for ax, key, name in zip(axes, ("tau_max", "anisotropy"), (r"$\tau_{max}$", r"$\Delta$")):
            total = np.sum([lay[key]["sum"][:n] for lay in layers], axis=0)
            squares = np.sum([lay[key]["sumsq"][:n] for lay in layers], axis=0)
            mean = total / count
            sd = np.sqrt(np.maximum(squares - count * mean**2, 0.0) / np.maximum(count - 1, 1))
            ax.errorbar(np.arange(1, n + 1), mean, yerr=sd, marker="o", capsize=2, label=label(c.name) + sigma_text(c))
            ax.set_xlabel("cell layer (1 = outermost)")
            ax.set_ylabel(name + " (mean ± SD over cells)")
            ax.legend(fontsize=6)
            out[key] = {"mean": mean.tolist(), "sd": sd.tolist()}
        drawn[c.name] = out
    return drawn
