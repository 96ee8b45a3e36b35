#!/usr/bin/python3
"""The reproduction report, written whole from the realisations' summaries (issue 22).

usage: analysis/report.py FIGURES_DIR REPORT.md [--command "the command that regenerates it"]
Reads the summaries in FIGURES_DIR/realisations (the small-strain ensembles) and, when present,
FIGURES_DIR/large-strain/realisations (the runs to the paper's gamma = 0.5), and writes REPORT.md
entirely: what was run (ensemble sizes, option sets, commands, wall times), the laws with their
bootstrap 95 % intervals (analysis/laws.py), and our numbers beside the paper's
(analysis/paper_values.py) with M and SE on every row. No text of the file is kept. The laws with
their intervals and the ensemble sizes go to FIGURES_DIR/laws.json as well.
"""
import argparse
import json
import os

import numpy as np

import backbone_readings as backbone
import finite_size
import fits
import laws
import paper_values as paper
import sensitivity
from ensemble import Condition
from interval_text import with_ci
from realisation_summary import SummaryStore, finite



def target_m(name):
    """The issue's ensemble size for a condition: 30 for Fig. 3's, 16 for Fig. 4's and 5's, 8 for
    the sensitivity and finite-size studies' own conditions, Fig. S3's toy control and Fig. S14's
    slow protocols, else None."""
    if name in laws.TOY_CONDITIONS:
        return laws.TARGET_M["Fig. S3"]
    if name in laws.SLOW_CONDITIONS:
        return laws.TARGET_M["Fig. S14"]
    if name in sensitivity.VARIANT_CONDITIONS:
        return sensitivity.TARGET_M
    if finite_size.is_study_condition(name):
        return finite_size.TARGET_M
    geometry = name.split("-", 2)[-1] if name.startswith(("solid", "fluid")) else name.split("-", 1)[-1]
    if name.startswith(("solid", "fluid", "voided")) and geometry in laws.PRESTRESS:
        return 30
    if name.startswith(("solid", "fluid", "voided")) and geometry in laws.RADII + laws.NUMBERS:
        return 16
    return None


LARGE_STRAIN_TARGET_M = 8  # Fig. 2 to gamma = 0.5


def cell(text):
    """Markdown table cell text: a literal | (as in |σ|) must not end the cell."""
    return str(text).replace("|", "\\|")


def fmt(v, se=None, digits=3):
    if v is None or v != v:
        return "–"
    text = f"{v:.{digits}g}"
    return text + (f" ± {se:.2g}" if se is not None and se == se else "")


def load(store_dir):
    store = SummaryStore(store_dir)
    names = sorted(d for d in os.listdir(store_dir) if os.path.isdir(os.path.join(store_dir, d))) if os.path.isdir(store_dir) else []
    return {n: Condition(n, store.load(n)) for n in names}


def commands(store_dir):
    path = os.path.join(store_dir, "commands")
    return open(path).read().split("\n")[:-1] if os.path.exists(path) else []


def reading(condition):
    """The option values that name the reading and the protocol of a condition's runs."""
    o = condition.first.get("options", {})
    return f"{o.get('network_construction', 'loop_cut')}, p = {o.get('network_p', '0.91')}, L = {condition.first.box:g}, γ ≤ {o.get('shear_gamma_max', '0.5')}"


def wall_mark(by_wall, m):
    """' (wall)' when every realisation of a condition is counted by wall time, ' (k wall)' when k are."""
    return "" if by_wall == 0 else " (wall)" if by_wall == m else f" ({by_wall} wall)"


def runs_section(conditions, large, store_dirs):
    everything = {**conditions, **{f"{n} (γ = 0.5)": c for n, c in large.items()}}
    core = {n: c.core_seconds() for n, c in everything.items()}
    total, by_wall = sum(t for t, _ in core.values()), sum(w for _, w in core.values())
    realisations = sum(len(c) for c in everything.values())
    readings = sorted({reading(c).split(", L =")[0] + ", γ ≤" + reading(c).split("γ ≤")[1] for c in everything.values() if len(c)})
    lines = ["## What was run", "",
             f"{realisations} realisations of {len(everything)} conditions are summarised "
             f"({', '.join(f'`{d}`' for d in store_dirs) or 'no summary store yet'}) in the network reading(s) {'; '.join(readings) or '–'}; "
             f"they cost {total / 3600:.2f} core-hours (each run's own set-up, pretreatment and shear protocol; a pretreatment that "
             "several conditions start from is counted once): the CPU time each run file records, or, for the "
             f"{by_wall} realisations run before run files recorded it, their wall time, which overstates the cost when the "
             "machine was shared (marked *wall* in the table).", "",
             "Commands that made the summaries:", ""]
    lines += [f"    {c}" for d in store_dirs for c in commands(d)] or ["    (none recorded)"]
    lines += ["", "Builds: the source revisions (`git describe`) that computed each condition's realisations, as their run files "
              "record them; *unrecorded* for runs made before run files recorded it.", "",
              "| condition | M | issue's M | reading | options hash | builds | core-hours |", "|---|---|---|---|---|---|---|"]
    for name, c in everything.items():
        target = LARGE_STRAIN_TARGET_M if name.endswith("(γ = 0.5)") else target_m(name)
        short = " (**too small**)" if target and len(c) < target else ""
        lines.append(f"| {name} | {len(c)}{short} | {target or '–'} | {reading(c) if len(c) else '–'} | "
                     f"{c.first.get('options_hash') if len(c) else '–'} | {', '.join(c.builds()) or '–'} | {core[name][0] / 3600:.3f}{wall_mark(core[name][1], len(c))} |")
    return lines


def laws_section(rows):
    lines = ["## The laws", "",
             f"Bootstrap 95 % intervals over realisations ({laws.BOOTSTRAP} resamples of the realisation indices the "
             f"law's conditions share, seed {laws.SEED}; voided, passive and active runs of one index stay together). "
             "A law is *resolved* when its interval excludes the alternative named; fits need as many resolved points "
             f"(paired mean beyond 2 SE) as parameters; with fewer than {laws.MIN_M} realisations no interval is read.", "",
             "| law | ours [95 % CI] | paper | alternative | M | points / parameters | verdict |", "|---|---|---|---|---|---|---|"]
    for row in rows:
        ours = with_ci(row["estimate"], row["ci"], row["M"], row["alternative"])
        points = f"{row['points']} / {row['parameters']}" if row["points"] is not None else "–"
        lines.append(f"| {cell(row['law'])} | {ours} | {fmt(row['paper'])} | {row['alternative']:g} | {row['M']} | {points} | {cell(row['verdict'])} |")
    return lines


def sensitivity_section(conditions):
    lines = ["## Sensitivity of the fluid-like low-ℓ_aim condition (issue 22)", "",
             f"`{sensitivity.OURS}` (Fig. 3's fluid-like 1 × R4.77 at the lowest aim length, ℓ_aim = 0.02) with the paper's "
             "reconnection cadence (`-fire_reconnect_interval 1000`) and with the literal FIRE 2.0 (`-relax_fire_local_power false`), "
             "against ours; each variant's G − G_pass uses its matched passive control (the cadence acts only while linkers "
             f"shorten, so the cadence variant's is ours, `{sensitivity.PASSIVE}`). Differences from ours are means of "
             "per-realisation differences on the realisations both hold, with bootstrap 95 % intervals (pairs kept; "
             f"with fewer than {laws.MIN_M} realisations no interval is read). The second selection keeps the realisations whose "
             f"stages up to the strain after γ_m = {laws.GAMMA_M:g} all ended by the paper's criterion, in the variant and in ours. "
             f"Values at γ_m = {laws.GAMMA_M:g} (G, χ_L, and E_FB,pass: the fiber energy the passive control's stage ends at) and γ = 0 (σ); mean ± SE.", "",
             "| variant | selection | M (shared) | G(0.01) | σ(0) | G − G_pass | E_FB,pass(0.01) | χ_L(0.01) | ΔG(0.01) | Δσ(0) | Δ(G − G_pass) | ΔE_FB,pass(0.01) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    rows = sensitivity.evaluate(conditions)
    for r in rows:
        v = r["values"]
        cells = [fmt(*v[q]) if q in v else "–" for q in sensitivity.QUANTITIES] + [fmt(*r["chi_L"]) if "chi_L" in r else "–"]
        cells += [with_ci(r["difference"][q]["estimate"], r["difference"][q]["ci"], r["M"]) if q in r["difference"] else "–"
                  for q in sensitivity.QUANTITIES]
        lines.append(f"| {cell(r['variant'])} | {r['selection']} | {r['M']} ({r['shared']}) | " + " | ".join(cell(c) for c in cells) + " |")
    lines.append("")
    lines += [f"- {r['variant']}, {r['selection']}: {r['verdict']}." for r in rows]
    voided = conditions.get(sensitivity.VOIDED)
    if voided is not None and len(voided):
        lines += ["", f"Voided control `{sensitivity.VOIDED}`: G(0.01) = {fmt(*fits.mean_se(voided.at('G', laws.GAMMA_M)))} (M = {len(voided)})."]
    return lines


def rope_cells(row):
    """G_void(gamma_m), N_+ and G_void over the ropes' floor of a finite-size row's box."""
    ropes = row.get("ropes") or {}
    over = with_ci(ropes["over_floor"], ropes["over_floor_ci"], ropes["M"], 1.0) if "over_floor" in ropes else "–"
    return " | ".join([fmt(*row["G_void"]) if "G_void" in row else "–", fmt(*ropes["N_plus"]) if ropes else "–", over])


def finite_size_section(conditions):
    lines = ["## Finite size at R = 6 (issue 22, beyond the paper)", "",
             "One R = 6 spheroid in the paper's box (Fig. 4's conditions) and in larger ones (`jobs/finite-size-R6.sh`, "
             "`options/box-L<L>.opts`). The code derives everything from the box side L: the fixed layers are the outermost FCC "
             "site layers at z = ±(L/2 − 1), so H = L − 2, and V_norm = H³ (the columns H and V_norm below are the runs' own). "
             "G − G_pass is paired per realisation with the passive control of the same network; the boxes have different networks, "
             "so a box is compared with the reference box by the ratio of the two ensembles' means, each resampled on its own. "
             "*Rescaled* values are referred to the reference box: |σ|/φ^(2/3) × (V_norm/V_norm,ref)(L_ref/L)² and "
             "(G − G_pass) × V_norm/V_norm,ref, which stay constant for an inclusion that does not feel its periodic images "
             "(the literal values fall with the box alone, as L²/V_norm and 1/V_norm). φ = 4πN_sR³/(3L³). Bootstrap 95 % intervals.", "",
             f"| state | L | H | V_norm | M | φ | \|σ\|/φ^(2/3) | rescaled | G − G_pass | rescaled | G_void(0.01) | N₊ | G_void / rope floor | {finite_size.RELATIVE} |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    study = finite_size.evaluate(conditions)
    sentences, media, floors = [], {}, {}
    for state, s in study.items():
        for r in s["rows"]:
            medium = rope_cells(r)
            if r.get("ropes") and "over_floor" in r["ropes"]:
                floors[r["ropes"]["box"]] = r["ropes"]
            if r.get("medium"):
                media[r["medium"]["box"]] = r["medium"]["verdict"]
            if r["status"] != "measured":
                side = r["tag"][1:] if r["tag"].startswith("L") else r["tag"]
                lines.append(f"| {state} | {side} | – | – | {r['M']} | – | {cell(r['status'])} | – | – | – | {medium} | – |")
                continue
            v = r["values"]
            cells = [with_ci(v[q][k], v[q][k + "_ci"], r["M"]) for q in finite_size.QUANTITIES for k in ("literal", "rescaled")]
            relative = with_ci(r["relative"]["estimate"], r["relative"]["ci"], r["relative"]["M"]) if r["relative"] else "–"
            lines.append(f"| {state} | {r['box']:g} | {r['height']:g} | {r['v_norm']:g} | {r['M']} | {r['phi']:.3g} | " + " | ".join(cells)
                         + f" | {medium} | {relative} |")
            sentences += [f"- {state}-like: {t['verdict']}." for t in r.get("trend", {}).values()]
            if r.get("relative_trend"):
                sentences.append(f"- {state}-like: {r['relative_trend']['verdict']}.")
        small = s["small_r"]
        if small:
            sentences.append(f"- {state}-like small-R values (R = {', '.join(small['radii'])}, rescaled to the reference box, M ≥ {small['M']}): "
                             + "; ".join(f"{finite_size.QUANTITIES[q]} {small[q][0]:.3g}–{small[q][1]:.3g}" for q in finite_size.QUANTITIES)
                             + (f"; {finite_size.RELATIVE} {small['relative'][0]:.3g}–{small['relative'][1]:.3g} (as it is)" if "relative" in small else "") + ".")
    sentences += [f"- L = {box:g}: {verdict}." for box, verdict in media.items()]
    sentences += [f"- L = {box:g}: the voided network's G({laws.GAMMA_M:g}) is {with_ci(f['over_floor'], f['over_floor_ci'], f['M'], 1.0)} "
                  f"of the floor its N₊ = {fmt(*f['N_plus'])} plate-to-plate ropes set (N₊ G₁, the uniformly stretched lines; "
                  f"M = {f['M']})." for box, f in sorted(floors.items())]
    if not finite_size.box_tags(conditions):
        sentences.append("- No larger box is summarised yet (`jobs/finite-size-R6.sh`).")
    return lines + [""] + sentences


def compare_row(label, values, reference):
    mean, se = fits.mean_se(values) if len(values) else (None, None)
    if mean is None:
        return f"| {label} | – | {reference:.3g} | 0 | not measured |"
    off = f"{abs(mean - reference) / se:.1f} SE" if se == se and se > 0 else "no SE"
    return f"| {label} | {fmt(mean, se)} | {reference:.3g} | {len(values)} | {off} |"


def comparison_section(conditions):
    header = "| quantity | ours (mean ± SE) | paper | M | \\|ours − paper\\| |\n|---|---|---|---|---|"
    values = lambda name, get: get(conditions[name]) if name in conditions and len(conditions[name]) else []  # noqa: E731
    lines = ["## Table I: prestress σ at γ = 0", "", header]
    lines += [compare_row(label, values(name, lambda c: c.sigma0()), sigma) for label, name, sigma in paper.TABLE1]
    lines += ["", "## G(γ_m = 0.01) where the paper gives it (Fig. 5a)", "", header]
    lines += [compare_row(name, values(name, lambda c: c.at("G", laws.GAMMA_M)), g) for name, g in paper.G_M.items()]
    lines += ["", "## Buckling radius R_b (75th percentile of the marked-bond centres' distances, Figs. S2, S6)", "", header]
    lines += [compare_row(name, values(name, lambda c: np.array(list(c.values("R_b").values()))), r) for name, r in paper.R_B.items()]
    return lines


def paired_g_ratio(c, ref, gamma):
    """G of c over G of ref at gamma, the ratio of means on the realisations both hold: (M, the
    ratio, its 95 % interval), None below two shared realisations."""
    shared = sorted(set(c.indices) & set(ref.indices)) if ref else []
    if len(shared) < 2:
        return None
    pick = lambda cond: cond.at("G", gamma)[[cond.indices.index(i) for i in shared]]  # noqa: E731
    return (len(shared), *laws.ratio_of_means(pick(c), pick(ref)))


def large_strain_section(large):
    lines = ["## Large strain: G_spheroid / G_void at the last strain (paper: → 1, Figs. 2, S12)", ""]
    voided = {n: c for n, c in large.items() if n.startswith("voided") and len(c)}
    rows = []
    for name, c in large.items():
        ref = voided.get("voided-" + name.split("-")[-1]) if name.startswith(("solid-active", "fluid-active")) else None
        if (r := paired_g_ratio(c, ref, c.gamma()[-1] if len(c) else 0.0)):
            rows.append(f"| {name} | {c.gamma()[-1]:.3g} | {r[0]} | {with_ci(r[1], r[2], r[0], 1.0)} |")
    if not rows:
        return lines + ["No paired large-strain runs are summarised yet (`jobs/reproduction-report.sh` runs them into `large-strain/`)."]
    slow = slow_large_strain(large)
    return lines + ["| condition | γ | M | ratio of means [95 % CI] |", "|---|---|---|---|"] + rows + ([""] + slow if slow else [])


def slow_large_strain(large):
    """Fig. S14 (a) to the last strain: each slow protocol's G over the standard one's at gamma_m and
    at the last strain (the paper: the differences diminish at larger strains)."""
    rows = []
    for name, c in large.items():
        standard = large.get(name.rsplit("-", 1)[0]) if name in laws.SLOW_CONDITIONS else None
        if not standard or not len(c):
            continue
        cells = [paired_g_ratio(c, standard, g) for g in (laws.GAMMA_M, c.gamma()[-1])]
        if None in cells:
            continue
        rows.append(f"| {name} | {cells[1][0]} | " + " | ".join(with_ci(r[1], r[2], r[0], 1.0) for r in cells) + f" | {c.gamma()[-1]:.3g} |")
    if not rows:
        return []
    return ["Fig. S14 (a) to the last strain: each slow contraction protocol's G over the standard protocol's on the same networks "
            "(the paper: slower contraction lowers the solid-like modulus at small strain, and the differences diminish at larger "
            "strains); ratios of paired means.", "",
            f"| condition | M | G_slow / G_1× at γ = {laws.GAMMA_M:g} [95 % CI] | at the last strain [95 % CI] | last strain |",
            "|---|---|---|---|---|"] + rows


def backbone_section(groups):
    lines = [f"## Large strain: nonaffinity and energy partition (Fig. S13), γ = {backbone.EARLY:g} against {backbone.LATE:g}", "",
             "The paper: the differences in nonaffinity and elastic energy among the spheroid-containing systems progressively "
             "diminish, while the stretching energy grows much more strongly than the bending energy. Relative spread: the standard "
             "deviation of the group's condition means over their mean; E_stretch / E_bend: each summed over the group. On the "
             "realisations all of the group's conditions hold (one network each), bootstrap 95 % intervals with the realisations "
             "resampled together.", ""]
    rows = [f"| {group} | {row['quantity']} | {row['M']} | {with_ci(row['early'], row['early_ci'], row['M'])} | "
            f"{with_ci(row['late'], row['late_ci'], row['M'])} | {with_ci(row['ratio'], row['ratio_ci'], row['M'], 1.0)} | {row['verdict']} |"
            for group, g in groups.items() for row in g["rows"]]
    if not rows:
        return lines + ["No group of spheroid-containing conditions run to γ = 0.5 on shared realisations is summarised yet."]
    return lines + [f"| group | quantity | M | γ = {backbone.EARLY:g} | γ = {backbone.LATE:g} | ratio [95 % CI] | reading |",
                    "|---|---|---|---|---|---|---|"] + rows


def conditions_section(conditions):
    lines = ["## Every condition (σ at γ = 0; G, F_L, χ_L at γ_m = 0.01; mean ± SE)", "",
             "The last column names the realisations with a stage that did not end by the paper's criterion (a solver "
             "reason ≤ 0, such as a stage stopped at its iteration cap); they are kept in the means.", "",
             "| condition | M | σ(0) | G(0.01) | F_L(0.01) | χ_L(0.01) | stages not ended by the criterion |", "|---|---|---|---|---|---|---|"]
    for name, c in conditions.items():
        s = c.summary(laws.GAMMA_M)
        stopped = ", ".join(str(i) for i in c.unconverged())
        lines.append(f"| {name} | {s['M']} | {fmt(s.get('sigma0'), s.get('sigma0_se'))} | {fmt(s.get('G_m'), s.get('G_m_se'))} | "
                     f"{fmt(s.get('F_L_m'), s.get('F_L_m_se'))} | {fmt(s.get('chi_L_m'), s.get('chi_L_m_se'))} | "
                     f"{'realisation(s) ' + stopped if stopped else '–'} |")
    return lines


def small_m_section(conditions, large):
    short = [f"{n} ({len(c)} of {target_m(n)})" for n, c in conditions.items() if target_m(n) and len(c) < target_m(n)]
    short += [f"{n}, γ = 0.5 ({len(c)} of {LARGE_STRAIN_TARGET_M})" for n, c in large.items() if len(c) < LARGE_STRAIN_TARGET_M]
    expected = [f"{s}-{kind}-{g}" for s in ("solid", "fluid") for kind in ("passive", "active") for g in laws.RADII + laws.NUMBERS]
    expected += [f"{s}-active-{g}" for s in ("solid", "fluid") for g in laws.PRESTRESS[1:]]
    expected += [f"voided-{g}" for g in dict.fromkeys(laws.RADII + laws.NUMBERS)] + sensitivity.CONDITIONS + laws.TOY_CONDITIONS
    # a larger box of the finite-size study, once any of its conditions is summarised, expects all five
    expected += [n for tag in finite_size.box_tags(conditions) for n in finite_size.box_conditions(tag)]
    missing = [n for n in dict.fromkeys(expected) if n not in conditions]
    lines = ["## Where M is too small", ""]
    if not short and not missing:
        return lines + ["Every condition has the issue's ensemble size."]
    if short:
        lines.append("Below the issue's ensemble size (M of the target): " + ", ".join(short) + ". Their intervals are not yet a test of the paper.")
    if missing:
        lines.append("Not summarised at all: " + ", ".join(missing) + ".")
    return lines


def ensemble_sizes(conditions, large):
    """{condition: M, the issue's M, builds, core-hours and how many realisations count by wall time}."""
    everything = {**conditions, **{f"{n} (γ = 0.5)": c for n, c in large.items()}}
    out = {}
    for name, c in everything.items():
        seconds, by_wall = c.core_seconds()
        out[name] = {"M": len(c), "target_M": LARGE_STRAIN_TARGET_M if name.endswith("(γ = 0.5)") else target_m(name),
                     "builds": c.builds(), "core_hours": seconds / 3600, "counted_by_wall": by_wall}
    return out


def generate(figures, command):
    """The report's text and its numbers (the laws with their intervals, the ensemble sizes)."""
    main_store, large_store = os.path.join(figures, "realisations"), os.path.join(figures, "large-strain", "realisations")
    conditions, large = load(main_store), load(large_store)
    law_rows, backbone_rows = laws.evaluate(conditions), backbone.evaluate(large)
    stores = [d for d in (main_store, large_store) if os.path.isdir(d)]
    lines = ["<!-- generated by analysis/report.py from the committed realisation summaries; do not edit -->",
             "# Reproduction report", "",
             f"Our numbers beside the paper's, written whole by `{command}` from the realisations' summaries in "
             f"`{figures}/realisations` (and `large-strain/realisations`), so it regenerates without the run files. "
             "Ensemble values are mean ± SE over realisations; the figures are in the same directory.", ""]
    for section in (runs_section(conditions, large, stores), laws_section(law_rows), comparison_section(conditions),
                    large_strain_section(large), backbone_section(backbone_rows), sensitivity_section(conditions), finite_size_section(conditions),
                    conditions_section(conditions), small_m_section(conditions, large)):
        lines += section + [""]
    return "\n".join(lines), {"laws": law_rows, "backbone": backbone_rows, "conditions": ensemble_sizes(conditions, large)}


def write_whole(path, text):
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("figures")
    p.add_argument("report")
    p.add_argument("--command", default="jobs/reproduction-report.sh --redraw")
    a = p.parse_args()
    text, numbers = generate(a.figures, a.command)
    write_whole(a.report, text)
    write_whole(os.path.join(a.figures, "laws.json"), json.dumps(finite(numbers), indent=1, allow_nan=False) + "\n")
    print(f"report: wrote {a.report} and {os.path.join(a.figures, 'laws.json')}")


if __name__ == "__main__":
    main()
