#!/usr/bin/python3
"""The reproduction report: our numbers beside the paper's, from the figure jobs' summaries.

usage: analysis/report.py FIGURES_DIR REPORT.md [--command "the command that ran the jobs"]
Reads FIGURES_DIR/<job>.json (written by analysis/figures.py) and replaces the part of
REPORT.md between the markers <!-- generated:begin --> and <!-- generated:end --> (the rest,
the discussion, is kept); a new file gets the markers. A value deviates when it differs from
the paper's by more than 2 standard errors (or, with no SE, when it is off by more than 20 %).
"""
import argparse
import datetime
import glob
import json
import os

BEGIN, END = "<!-- generated:begin -->", "<!-- generated:end -->"

# Paper, Table I: (row label, condition, sigma).
TABLE1 = [
    ("prestress scan, solid, active high", "solid-active-1xR4.77-aim0.02", -3.12e-3),
    ("prestress scan, solid, active intermediate", "solid-active-1xR4.77-aim0.1", -2.74e-3),
    ("prestress scan, solid, active low", "solid-active-1xR4.77", -2.11e-3),
    ("prestress scan, solid, passive", "solid-passive-1xR4.77", -3.30e-5),
    ("prestress scan, fluid, active high", "fluid-active-1xR4.77-aim0.02", -2.36e-3),
    ("prestress scan, fluid, active intermediate", "fluid-active-1xR4.77-aim0.1", -2.29e-3),
    ("prestress scan, fluid, active low", "fluid-active-1xR4.77", -1.34e-3),
    ("prestress scan, fluid, passive", "fluid-passive-1xR4.77", -3.33e-5),
    ("radius scan, solid, R = 3", "solid-active-1xR3", -8.34e-4),
    ("radius scan, solid, R = 3.78", "solid-active-1xR3.78", -1.67e-3),
    ("radius scan, solid, R = 4.77", "solid-active-1xR4.77", -2.11e-3),
    ("radius scan, solid, R = 6", "solid-active-1xR6", -1.13e-2),
    ("radius scan, fluid, R = 3", "fluid-active-1xR3", -4.94e-4),
    ("radius scan, fluid, R = 3.78", "fluid-active-1xR3.78", -1.29e-3),
    ("radius scan, fluid, R = 4.77", "fluid-active-1xR4.77", -1.34e-3),
    ("radius scan, fluid, R = 6", "fluid-active-1xR6", -1.24e-2),
    ("number scan, solid, 1 spheroid", "solid-active-1xR3", -1.01e-3),
    ("number scan, solid, 2 spheroids", "solid-active-2xR3", -2.01e-3),
    ("number scan, solid, 4 spheroids", "solid-active-4xR3", -3.77e-3),
    ("number scan, solid, 8 spheroids", "solid-active-8xR3", -7.14e-3),
    ("number scan, fluid, 1 spheroid", "fluid-active-1xR3", -8.78e-4),
    ("number scan, fluid, 2 spheroids", "fluid-active-2xR3", -1.47e-3),
    ("number scan, fluid, 4 spheroids", "fluid-active-4xR3", -2.39e-3),
    ("number scan, fluid, 8 spheroids", "fluid-active-8xR3", -4.66e-3),
]
R_B = [("figS2-prestress-snapshots", "solid-passive-1xR4.77", 0.0), ("figS2-prestress-snapshots", "solid-active-1xR4.77", 10.5),
       ("figS2-prestress-snapshots", "solid-active-1xR4.77-aim0.1", 12.0), ("figS2-prestress-snapshots", "solid-active-1xR4.77-aim0.02", 12.5)]
R_B += [("figS6-pretension-single", f"{s}-active-1xR{r}", v) for s, values in (("solid", (4.0, 8.7, 10.5, 15.0)), ("fluid", (3.4, 9.0, 10.7, 14.2)))
        for r, v in zip(("3", "3.78", "4.77", "6"), values)]


def fmt(v, se=None):
    if v is None or v != v:
        return "–"
    text = f"{v:.3g}"
    return text + (f" ± {se:.2g}" if se is not None and se == se else "")


def verdict(ours, se, paper):
    if ours is None or ours != ours:
        return "not measured"
    if se is not None and se == se and se > 0:
        k = abs(ours - paper) / se
        return f"{k:.1f} SE" + (" **deviates**" if k > 2 else "")
    off = abs(ours - paper) / abs(paper) if paper else abs(ours)
    return f"{100 * off:.0f} % (no SE)" + (" **deviates**" if off > 0.2 else "")


def row(label, ours, se, paper, m):
    return f"| {label} | {fmt(ours, se)} | {paper:.3g} | {m} | {verdict(ours, se, paper)} |"


def generated(figures, command):
    summaries = {os.path.basename(path)[:-5]: json.load(open(path))["numbers"]
                 for path in sorted(glob.glob(os.path.join(figures, "*.json")))}

    def load(job):
        return summaries.get(job)

    lines = [f"Generated {datetime.date.today()} from `{os.path.abspath(figures)}` by `{command}`.", ""]
    header = "| quantity | ours (mean ± SE) | paper | M | ours − paper |\n|---|---|---|---|---|"
    t1 = load("table1-prestress")
    lines += ["### Table I: prestress σ at γ = 0", "", header]
    for label, name, paper in TABLE1:
        s = (t1 or {}).get("conditions", {}).get(name, {})
        lines.append(row(label, s.get("sigma0"), s.get("sigma0_se"), paper, s.get("M", 0)))

    lines += ["", "### Moduli and fitted laws", "", header]
    f5 = load("fig5-multiple") or {}
    for name, paper in (("solid-active-1xR3", 0.049), ("solid-active-8xR3", 0.142)):
        s = f5.get("conditions", {}).get(name, {})
        lines.append(row(f"G(0.01), {name}", s.get("G_m"), s.get("G_m_se"), paper, s.get("M", 0)))
    for job in ("fig3-single-spheroid", "fig4-radius", "fig5-multiple"):
        fit = ((load(job) or {}).get("G_vs_sigma") or {}).get("fit")
        lines.append(row(f"α ({job}, solid-like active)", fit["alpha"] if fit else None, None, 1.4,
                         (load(job) or {}).get("G_vs_sigma", {}).get("fit_points", 0)))
    turnover = (load("fig3-single-spheroid") or {}).get("turnover", {})
    for state, paper in (("solid", 0.0), ("fluid", 32.7)):
        fit = turnover.get(state, {}).get("fit")
        lines.append(row(f"λ_{state[0]} (turnover fit)", fit["lam"] if fit else None, None, paper, turnover.get(state, {}).get("points_used", 0)))
    scaling = f5.get("scan", {})
    for state, beta, ratio in (("solid", 0.94, 0.88), ("fluid", 0.79, 0.66)):
        s = scaling.get(state, {})
        lines.append(row(f"β ({state}, \\|σ\\| ∝ φ^β)", s.get("beta"), None, beta, len(s.get("N_s", []))))
        e8 = s.get("E_sigma", [None])[-1] if s.get("N_s", [None])[-1] == 8 else None
        lines.append(row(f"E_σ(8) ({state})", e8, None, ratio, len(s.get("N_s", []))))

    lines += ["", "### Buckling radius R_b (75 % of the buckled bonds)", "", header]
    for job, name, paper in R_B:
        s = ((load(job) or {}).get("R_b") or {}).get(name, {})
        lines.append(row(f"R_b, {name}", s.get("R_b"), s.get("R_b_se"), paper, s.get("M", 0)))

    lines += ["", "### Large strain: G_spheroid / G_void at the largest strain (paper: → 1)", "",
              "| condition | γ | ratio |", "|---|---|---|"]
    for name, r in ((load("figS12-voided-networks") or {}).get("ratio") or {}).items():
        if r["ratio"]:
            lines.append(f"| {name} | {r['gamma'][-1]:.3g} | {r['ratio'][-1]:.3g} |")
    conditions = {}
    for numbers in summaries.values():
        conditions.update(numbers.get("conditions", {}))
    lines += ["", "### Every condition measured (σ at γ = 0, G and F_L at γ_m = 0.01)", "",
              "| condition | M | σ(0) | G(0.01) | F_L(0.01) |", "|---|---|---|---|---|"]
    for name, s in sorted(conditions.items()):
        lines.append(f"| {name} | {s.get('M', 0)} | {fmt(s.get('sigma0'), s.get('sigma0_se'))} | "
                     f"{fmt(s.get('G_m'), s.get('G_m_se'))} | {fmt(s.get('F_L_m'), s.get('F_L_m_se'))} |")
    return "\n".join(lines)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("figures")
    p.add_argument("report")
    p.add_argument("--command", default="jobs/reproduction-report.sh")
    a = p.parse_args()
    text = open(a.report).read() if os.path.exists(a.report) else f"# Reproduction report\n\n{BEGIN}\n{END}\n"
    if BEGIN not in text or END not in text:
        raise SystemExit(f"{a.report}: lacks the markers {BEGIN} and {END}")
    head, rest = text.split(BEGIN, 1)
    tail = rest.split(END, 1)[1]
    with open(a.report + ".tmp", "w") as f:
        f.write(head + BEGIN + "\n" + generated(a.figures, a.command) + "\n" + END + tail)
    os.replace(a.report + ".tmp", a.report)
    print(f"report: wrote {a.report}")


if __name__ == "__main__":
    main()
