"""Panels shared by the figure jobs: each draws one kind of plot from Conditions on an axis and
returns the numbers it drew, so that the job summaries (and the reproduction report) hold
exactly what the figures show."""
import matplotlib.patches
import numpy as np

import fits
from fiber_fields import FiberState, nonaffine_translation, tension_profile

GAMMA_M = 0.01


def label(name):
    """'solid-active-1xR4.77-aim0.1' -> 'solid active 1xR4.77 aim0.1'; 'intact-L20' -> 'intact'."""
    return "intact" if name.startswith("intact") else name.replace("-", " ")


def sigma_text(condition):
    if not condition.has_column("sigma") or condition.name.startswith(("intact", "voided")):
        return ""
    return f" ($\\sigma$ = {np.mean(condition.sigma0()):.2e})"


def column_curves(ax, conditions, column, ylabel, skip_zero=False, logy=False):
    """Ensemble mean +- SE of one step column against gamma, one curve per condition."""
    drawn = {}
    for c in conditions:
        if not len(c) or not c.has_column(column):
            continue
        gamma, mean, se = c.curve(column)
        k = slice(1, None) if skip_zero else slice(None)
        marker = "o" if "passive" in c.name else "."
        ax.errorbar(gamma[k], mean[k], yerr=se[k], marker=marker, ms=3, capsize=2, mfc="none" if marker == "o" else None,
                    label=label(c.name) + sigma_text(c))
        drawn[c.name] = {"gamma": gamma.tolist(), "mean": mean.tolist(), "se": se.tolist(), "M": len(c)}
    ax.set_xlabel(r"shear strain $\gamma$")
    ax.set_ylabel(ylabel)
    if logy:
        ax.set_yscale("log")
    if drawn:
        ax.legend(fontsize=6)
    else:
        ax.text(0.5, 0.5, "no condition of this panel was run", transform=ax.transAxes, ha="center", fontsize=7)
    return drawn


def modulus_curves(ax, conditions):
    return column_curves(ax, conditions, "G", r"apparent shear modulus $G$", skip_zero=True)


def modulus_against_prestress(ax, conditions, fit_to):
    """G(gamma_m) against |sigma(0)| per condition (mean +- SE), and the fit
    G = G_pass + C |sigma|^alpha over the conditions whose name contains `fit_to`."""
    points = {}
    for c in conditions:
        if not len(c):
            continue
        s, s_se = fits.mean_se(np.abs(c.sigma0()))
        g, g_se = fits.mean_se(c.at("G", GAMMA_M))
        ax.errorbar(s, g, xerr=s_se, yerr=g_se, marker="o", ms=4, capsize=2, label=label(c.name))
        points[c.name] = {"abs_sigma": float(s), "abs_sigma_se": float(s_se), "G_m": float(g), "G_m_se": float(g_se), "M": len(c)}
    ax.set_xlabel(r"$|\sigma|$ at $\gamma = 0$")
    ax.set_ylabel(rf"$G(\gamma_m = {GAMMA_M})$")
    fit = None
    chosen = [p for n, p in points.items() if fit_to in n]
    if len(chosen) >= 4:  # three parameters: a fit needs more points than that
        x = np.array([p["abs_sigma"] for p in chosen])
        fit = fits.fit_prestress_stiffening(x, np.array([p["G_m"] for p in chosen]))
        xs = np.linspace(x.min(), x.max(), 100)  # the fitted range only
        ax.plot(xs, fit["g_pass"] + fit["c"] * xs ** fit["alpha"], "k--", lw=1,
                label=rf"fit $\alpha$ = {fit['alpha']:.2f}, MSE {fit['mse']:.1e}")
    ax.legend(fontsize=6)
    return {"points": points, "fit": fit, "fit_points": len(chosen)}


def tension_profiles(ax, conditions, step=0):
    """Mean pre-shear bond tension against distance from the nearest spheroid surface."""
    drawn = {}
    for c in conditions:
        if not len(c):
            continue
        profiles = []
        for r in c.realisations:
            edges, mean = tension_profile(FiberState(r, step))
            profiles.append(mean)
        n = min(len(p) for p in profiles)
        mean, se = fits.mean_se(np.array([p[:n] for p in profiles]), axis=0)
        centres = 0.5 * (edges[:n] + edges[1 : n + 1])
        ax.errorbar(centres, mean, yerr=se, marker=".", capsize=2, label=label(c.name) + sigma_text(c))
        drawn[c.name] = {"distance": centres.tolist(), "tension": mean.tolist(), "se": se.tolist()}
    ax.set_xlabel("distance from the spheroid surface")
    ax.set_ylabel("mean fiber tension before shear")
    ax.legend(fontsize=6)
    return drawn


def buckling_snapshot(ax, condition, step=0):
    """yz projection of realisation 0 at `step`: bonds coloured by tension (left half, x < 0)
    and the centres of the marked bonds (right half), the circle holding 75 % of them; returns
    R_b as mean +- SE over the realisations."""
    radii = []
    for r in condition.realisations:
        state = FiberState(r, step)
        sites = state.marked_bond_centres()
        radii.append(fits.buckling_radius(state.distance_to_centre(sites)) if len(sites) else 0.0)
    state = FiberState(condition.first, step)
    mid = state.bond_midpoints()
    t = state.tension()
    left = mid[:, 0] < 0
    scale = max(np.abs(t).max(), 1e-12)
    ax.scatter(mid[left, 1], mid[left, 2], c=t[left], s=2, cmap="coolwarm", vmin=-scale, vmax=scale)
    sites = state.marked_bond_centres()
    right = sites[:, 0] >= 0
    ax.scatter(sites[right, 1], sites[right, 2], s=2, c="k")
    r_b, r_b_se = fits.mean_se(radii)
    for cav in state.cavities:
        ax.add_patch(matplotlib.patches.Circle((cav[1], cav[2]), cav[3], fill=False, ls=":", color="grey"))
        ax.add_patch(matplotlib.patches.Circle((cav[1], cav[2]), radii[0], fill=False, color="k"))
    ax.set_aspect("equal")
    ax.set_title(label(condition.name) + sigma_text(condition) + f"\n$R_b$ = {r_b:.1f}", fontsize=7)
    ax.set_xlabel("y")
    ax.set_ylabel("z")
    return {"R_b": float(r_b), "R_b_se": float(r_b_se), "M": len(radii), "marked_bonds_r0": int(len(sites))}


def translation_map(ax, condition, gamma_target):
    """Mean nonaffine translation |u| of the fiber nodes in yz bins (averaged over x and the
    realisations) between gamma = 0 and the snapshot nearest gamma_target."""
    r0 = condition.first
    steps = [s for s in r0.snapshot_steps() if s > 0]
    step = min(steps, key=lambda s: abs(r0.steps["gamma"][s] - gamma_target))
    gamma = float(r0.steps["gamma"][step])
    edges = np.arange(-r0.box / 2, r0.box / 2 + 1e-9, 2.0)  # the lattice repeats every 2 in y and z
    total = np.zeros((len(edges) - 1, len(edges) - 1))
    count = np.zeros_like(total)
    for r in condition.realisations:
        x, u = nonaffine_translation(r, step, gamma)
        mag = np.linalg.norm(u, axis=1)
        total += np.histogram2d(x[:, 1], x[:, 2], bins=[edges, edges], weights=mag)[0]
        count += np.histogram2d(x[:, 1], x[:, 2], bins=[edges, edges])[0]
    mean = np.where(count > 0, total / np.maximum(count, 1), np.nan)
    image = ax.imshow(mean.T, origin="lower", extent=[edges[0], edges[-1], edges[0], edges[-1]], cmap="viridis")
    ax.set_title(label(condition.name) + sigma_text(condition) + f", $\\gamma$ = {gamma:.3f}", fontsize=7)
    ax.set_xlabel("y")
    ax.set_ylabel("z")
    return image, {"gamma": gamma, "mean_translation": float(np.nanmean(mean)), "max_translation": float(np.nanmax(mean))}


def cell_layers(axes, conditions):
    """tau_max and Delta by cell layer at gamma = 0 (mean +- SE over the realisations' layer means)."""
    drawn = {}
    for c in conditions:
        if not len(c) or not c.first.has("cells_at_zero"):
            continue
        per_run = {"tau_max": [], "anisotropy": []}
        for r in c.realisations:
            layer = r.read("cells_at_zero/layer")
            top = int(layer.max())
            for key in per_run:
                v = r.read(f"cells_at_zero/{key}")
                per_run[key].append([v[layer == k].mean() for k in range(1, top + 1)])
        out = {}
        for ax, key, name in zip(axes, per_run, (r"$\tau_{max}$", r"$\Delta$")):
            n = min(len(p) for p in per_run[key])
            mean, se = fits.mean_se(np.array([p[:n] for p in per_run[key]]), axis=0)
            ax.errorbar(np.arange(1, n + 1), mean, yerr=se, marker="o", capsize=2, label=label(c.name) + sigma_text(c))
            ax.set_xlabel("cell layer (1 = outermost)")
            ax.set_ylabel(name)
            ax.legend(fontsize=6)
            out[key] = mean.tolist()
        drawn[c.name] = out
    return drawn
