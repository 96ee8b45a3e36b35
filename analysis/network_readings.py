#!/usr/bin/python3
"""The network readings side by side (docs/design/network.md, "The readings compared").

usage: analysis/network_readings.py [--runs DIR] --json SUMMARY.json [--markdown REPORT.md] [--insert DOC.md ...]
       analysis/network_readings.py --json SUMMARY.json --missing READING GROUP M

With --runs, every complete run file under DIR/<reading>/ is summarised (a few scalars per
realisation) into SUMMARY.json, merged with what it already holds, so the committed summary keeps
realisations whose run files are gone. The report is then rendered from SUMMARY.json alone:
  DIR/<reading>/intact-rNNNN.h5                      intact network (runs to gamma = 0.015)
  DIR/<reading>/<geometry>-<state>/<cond>-rNNNN.h5   cond = voided, passive, active (paired by NNNN)
  DIR/<reading>/tight-<geometry>-<state>/active-rNNNN.h5
                                                     the same active state under a tight gamma = 0
                                                     stage criterion (jobs/network-readings.sh)
--missing prints the tasks of realisations 0 .. M-1 of GROUP (e.g. 8xR3-fluid,
tight-1xR4.77-solid or intact) that SUMMARY.json lacks, one per line: "pair i" (passive or active
missing) and "voided i", or "tight i", or "intact i"; jobs/network-readings.sh runs only those (jobs/composite.sh, TASKS).
--insert replaces, in each DOC, the text between "<!-- network-readings:intact -->" (or
":composite") and the next "<!-- end -->" by that table. Every comparison gives M, mean +- SE over realisations, and for ratios a bootstrap 95 % interval
over realisations (indices resampled with pairs kept together).
"""
import argparse
import glob
import json
import os
import re

import h5py
import numpy as np

from fits import apparent_modulus, mean_se
from prestress_budget import budget
from run_file_options import numeric_option

READINGS = {"literal": "literal (p = 0.91)", "paper_modulus": "p = 0.80", "loop_cut": "loop cut (p = 0.91)"}
PAPER = {  # Wang, Schwarz & Zhang, Table I and Methods
    ("1xR4.77", "solid"): {"passive": -3.30e-5, "active": -2.11e-3},
    ("1xR4.77", "fluid"): {"passive": -3.33e-5, "active": -1.34e-3},
    ("1xR3", "solid"): {"active": -1.01e-3}, ("1xR3", "fluid"): {"active": -8.78e-4},
    ("8xR3", "solid"): {"active": -7.14e-3}, ("8xR3", "fluid"): {"active": -4.66e-3},
}
PAPER_Z, PAPER_P, PAPER_INTACT_G = 3.6, 0.91, 0.05
BOOTSTRAP = 4000
BOOTSTRAP_SEED = 20261221


def value_at(gamma, values, target):
    k = int(np.argmin(np.abs(gamma - target)))
    return float(values[k]) if abs(gamma[k] - target) < 1e-9 else None


def summarise_run(path):
    """The scalars of one complete run file, or None for an unfinished one."""
    with h5py.File(path, "r") as f:
        if not f.attrs["complete"]:
            return None
        net, steps = f["network"].attrs, f["steps"]
        gamma = steps["gamma"][()]
        # G needs at least two strains (a gamma = 0 run has none).
        g = apparent_modulus(gamma, steps["E_FB"][()], float(net["V_norm"])) if len(gamma) > 1 else None
        row = {"seed": int(f.attrs["seed"]), "sigma0": float(steps["sigma"][0]), "G01": value_at(gamma, g, 0.01) if g is not None else None,
               "z": float(net["z"]), "N_b": int(net["N_b"]), "p": numeric_option(f, "network_p")}
        for name in ("N_plus", "N_minus", "loops_cut", "retained_fraction"):
            if name in net:
                row[name] = float(net[name])
        if "N_LS" in steps:
            row["N_LS0"] = float(steps["N_LS"][0])
        # The paper's z = 2 N_b / N_n counts the fixed layers' nodes, which lack their bonds
        # across the layer; the mean degree of the other nodes is the bulk coordination 4 p_b.
        bonds, fixed = f["network/bonds"][()], f["network/fixed"][()].astype(bool)
        degree = np.bincount(bonds.ravel(), minlength=len(fixed))
        row["z_bulk"] = float(degree[~fixed].mean())
    # The prestress budget of the gamma = 0 state and the linkers' dipole on the matrix
    # (sigma V_norm / D_L: how strongly the matrix amplifies the linkers' load).
    _, parts, dipole = budget(path, "reference")
    row["budget"] = dict(zip(("free", "fixed", "periodic"), (float(v) for v in parts.values())))
    row["budget"]["linker_dipole"] = dipole
    return row


def summarise(runs, summary):
    for reading in sorted(os.listdir(runs)):
        base = os.path.join(runs, reading)
        if not os.path.isdir(base):
            continue
        entry = summary.setdefault(reading, {})
        for path in sorted(glob.glob(os.path.join(base, "**", "*-r[0-9][0-9][0-9][0-9].h5"), recursive=True)):
            group = os.path.relpath(os.path.dirname(path), base)
            condition, index = re.match(r"(.*)-r(\d+)\.h5$", os.path.basename(path)).groups()
            row = summarise_run(path)
            if row is not None:
                key = condition if group == "." else f"{group}/{condition}"
                entry.setdefault(key, {})[str(int(index))] = row
    return summary


def bootstrap_ratio(num, den):
    """Ratio of means and its bootstrap 95 % interval, realisations resampled in pairs (each ratio
    with its own generator, so that a row's interval does not depend on the rows before it)."""
    num, den = np.asarray(num), np.asarray(den)
    picks = np.random.default_rng(BOOTSTRAP_SEED).integers(0, len(num), size=(BOOTSTRAP, len(num)))
    ratios = num[picks].mean(axis=1) / den[picks].mean(axis=1)
    return num.mean() / den.mean(), np.percentile(ratios, [2.5, 97.5])


def fmt(values, digits=3):
    values = [v for v in values if v is not None]
    if not values:
        return "–"
    m, se = mean_se(values)
    return f"{m:.{digits}g} ± {se:.2g}" if len(values) > 1 else f"{m:.{digits}g}"


def fmt_ratio(r, ci):
    return f"{r:.3g} [{ci[0]:.3g}, {ci[1]:.3g}]"


def paired(runs, conditions):
    """Realisation indices present in every condition, in order."""
    common = set.intersection(*(set(runs.get(c, {})) for c in conditions)) if conditions else set()
    return sorted(common, key=int)


def intact_table(summary):
    out = ["| reading | M | p | retained fraction | z = 2 N_b / N_n | z away from the fixed layers | N₊ | loops cut | G(0.01) |",
           "|---|---|---|---|---|---|---|---|---|"]
    for reading, label in READINGS.items():
        rows = list(summary.get(reading, {}).get("intact", {}).values())
        if not rows:
            continue
        col = lambda k: [r.get(k) for r in rows]
        out.append(f"| {label} | {len(rows)} | {rows[0]['p']:g} | {fmt(col('retained_fraction'))} | {fmt(col('z'))} | "
                   f"{fmt(col('z_bulk'))} | {fmt(col('N_plus'))} | {fmt(col('loops_cut'))} | {fmt(col('G01'))} |")
    out.append(f"| paper (Methods; implied by Fig. 3) | | {PAPER_P} | | ≃ {PAPER_Z} | | | | ≈ {PAPER_INTACT_G} |")
    return out


def composite_table(summary, geometry):
    out = ["| reading | state | M | σ_pass(0) | σ_act(0) | σ_act/σ_pass [95 % CI] | σ_pass, σ_act / paper's | G_void(0.01) | "
           "G_pass(0.01) | G_act(0.01) | G_pass − G_void | G_act − G_pass |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for state in ("solid", "fluid"):
        for reading, label in READINGS.items():
            runs = {c: summary.get(reading, {}).get(f"{geometry}-{state}/{c}", {}) for c in ("voided", "passive", "active")}
            idx = paired(runs, ["voided", "passive", "active"])
            if not idx:
                continue
            get = lambda c, k: [runs[c][i][k] for i in idx]
            ratio = bootstrap_ratio(get("active", "sigma0"), get("passive", "sigma0"))
            diff = lambda a, b: [x - y for x, y in zip(get(a, "G01"), get(b, "G01"))]
            paper = PAPER.get((geometry, state), {})
            factors = " , ".join(f"{np.mean(get(c, 'sigma0')) / paper[c]:.2g}" for c in ("passive", "active") if c in paper)
            out.append(f"| {label} | {state} | {len(idx)} | {fmt(get('passive', 'sigma0'))} | {fmt(get('active', 'sigma0'))} | "
                       f"{fmt_ratio(*ratio)} | {factors} | {fmt(get('voided', 'G01'))} | {fmt(get('passive', 'G01'))} | "
                       f"{fmt(get('active', 'G01'))} | {fmt(diff('passive', 'voided'), 2)} | {fmt(diff('active', 'passive'), 2)} |")
        paper = PAPER.get((geometry, state), {})
        if "passive" in paper:
            out.append(f"| paper (Table I) | {state} | | {paper['passive']:.3g} | {paper['active']:.3g} | "
                       f"{paper['active'] / paper['passive']:.3g} | 1 , 1 | | | | | |")
    return out


def budget_table(summary, geometry):
    out = ["| reading | state | linkers | γ = 0 criterion | M | σ(0) | free nodes (linker + bending dipole) | fixed layers | "
           "periodic x/y bonds | linker dipole D_L / V_norm | σ V_norm / D_L |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    conditions = (("passive", "paper's", "{g}-{s}/passive"), ("active", "paper's", "{g}-{s}/active"),
                  ("active", "tight", "tight-{g}-{s}/active"))
    for state in ("solid", "fluid"):
        for reading, label in READINGS.items():
            for linkers, criterion, key in conditions:
                rows = list(summary.get(reading, {}).get(key.format(g=geometry, s=state), {}).values())
                if not rows:
                    continue
                part = lambda k: [r["budget"].get(k) for r in rows]
                dipoles = [d for d in part("linker_dipole") if d]
                amp = [r["sigma0"] / r["budget"]["linker_dipole"] for r in rows if r["budget"].get("linker_dipole")]
                m, se = mean_se(dipoles) if len(dipoles) > 1 else (0, 0)
                amp_text = "not resolved (D_L within 2 SE of 0)" if abs(m) < 2 * se else fmt(amp)
                out.append(f"| {label} | {state} | {linkers} | {criterion} | {len(rows)} | {fmt([r['sigma0'] for r in rows])} | "
                           f"{fmt(part('free'))} | {fmt(part('fixed'))} | {fmt(part('periodic'))} | {fmt(part('linker_dipole'))} | "
                           f"{amp_text} |")
    return out


def paired_sigma(summary, reading, base, other):
    """sigma(0) of two conditions over the realisations both hold, in index order."""
    a, b = (summary.get(reading, {}).get(key, {}) for key in (base, other))
    idx = paired({"a": a, "b": b}, ["a", "b"])
    return [a[i]["sigma0"] for i in idx], [b[i]["sigma0"] for i in idx]


def ratio_table(summary, header, base, other, paper=None, scale=1.0):
    """One row per state and reading: sigma(0) of `base` and `other` (keys formatted with the
    state), paired, and scale x their ratio other / base with its bootstrap interval."""
    out = [header, "|" + "---|" * (header.count("|") - 1)]
    for state in ("solid", "fluid"):
        for reading, label in READINGS.items():
            a, b = paired_sigma(summary, reading, base.format(state=state), other.format(state=state))
            if not a:
                continue
            r, ci = bootstrap_ratio(b, a)
            row = f"| {label} | {state} | {len(a)} | {fmt(a)} | {fmt(b)} | {fmt_ratio(scale * r, scale * ci)} |"
            out.append(row + (f" {paper(state):.2f} |" if paper else ""))
    return out


def additivity_table(summary):
    return ratio_table(summary, "| reading | state | M | σ_act(0) 1 × R3 | σ_act(0) 8 × R3 | E_σ(8) [95 % CI] | paper E_σ(8) |",
                       "1xR3-{state}/active", "8xR3-{state}/active", scale=1 / 8,
                       paper=lambda state: PAPER[("8xR3", state)]["active"] / (8 * PAPER[("1xR3", state)]["active"]))


def criterion_table(summary, geometry):
    return ratio_table(summary, "| reading | state | M | σ_act(0), paper's criterion | σ_act(0), tight criterion | tight / paper [95 % CI] |",
                       f"{geometry}-{{state}}/active", f"tight-{geometry}-{{state}}/active")


def order_table(summary):
    runs = {o: summary.get("loop_cut", {}).get(f"voided-1xR4.77-{o}/voided", {}) for o in ("lattice_first", "cavities_first")}
    idx = paired(runs, list(runs))
    if not idx:
        return []
    g = {o: [runs[o][i]["G01"] for i in idx] for o in runs}
    bonds = {o: [runs[o][i]["N_b"] for i in idx] for o in runs}
    diff = [b - a for a, b in zip(g["lattice_first"], g["cavities_first"])]
    extra = [b - a for a, b in zip(bonds["lattice_first"], bonds["cavities_first"])]
    ropes = {o: [runs[o][i].get("N_plus") for i in idx] for o in runs}
    return ["| order | M | N_b | N₊ | G_void(0.01) |", "|---|---|---|---|---|",
            f"| lattice first (default) | {len(idx)} | {fmt(bonds['lattice_first'], 5)} | {fmt(ropes['lattice_first'])} | "
            f"{fmt(g['lattice_first'])} |",
            f"| cavities first (the authors' generator) | {len(idx)} | {fmt(bonds['cavities_first'], 5)} | "
            f"{fmt(ropes['cavities_first'])} | {fmt(g['cavities_first'])} |",
            f"| paired difference (cavities first − lattice first) | {len(idx)} | {fmt(extra)} | | {fmt(diff, 2)} |"]


def scorecard(summary):
    """Which of the paper's stated numbers each reading reproduces: p and z as stated, the rest
    within a factor 1.5 (ours / paper's, means over the realisations measured)."""
    def within(ours, paper):  # None: not measured in this reading
        return None if ours is None else 1 / 1.5 <= ours / paper <= 1.5

    out = ["| reading | M intact; composites solid, fluid | p = 0.91 | z ≃ 3.6 (bulk) | intact G(0.01) ≈ 0.05 | σ_pass solid, fluid | "
           "σ_act solid, fluid | σ_act / σ_pass solid, fluid | reproduced |", "|---|---|---|---|---|---|---|---|---|"]
    for reading, label in READINGS.items():
        entry = summary.get(reading, {})
        intact = list(entry.get("intact", {}).values())
        if not intact:
            continue
        mean = lambda rows, k: float(np.mean([r[k] for r in rows])) if rows else None
        checks = [abs(intact[0]["p"] - PAPER_P) < 1e-9, abs(mean(intact, "z_bulk") - PAPER_Z) < 0.05,
                  within(mean(intact, "G01"), PAPER_INTACT_G)]
        sizes = [len(paired({c: entry.get(f"1xR4.77-{state}/{c}", {}) for c in ("passive", "active")}, ["passive", "active"]))
                 for state in ("solid", "fluid")]
        cells = [f"{len(intact)}; {sizes[0]}, {sizes[1]}", f"{intact[0]['p']:g}", f"{mean(intact, 'z_bulk'):.2f}", f"{mean(intact, 'G01'):.3g}"]
        for kind in ("passive", "active", "ratio"):
            parts = []
            for state in ("solid", "fluid"):
                paper = PAPER[("1xR4.77", state)]
                conditions = {c: entry.get(f"1xR4.77-{state}/{c}", {}) for c in ("passive", "active")}
                idx = paired(conditions, list(conditions))
                runs = {c: [rows[i] for i in idx] for c, rows in conditions.items()}
                if kind == "ratio":
                    ours = (mean(runs["active"], "sigma0") / mean(runs["passive"], "sigma0")
                            if runs["active"] and runs["passive"] else None)
                    target = paper["active"] / paper["passive"]
                else:
                    ours, target = mean(runs[kind], "sigma0"), paper[kind]
                checks.append(within(ours, target))
                parts.append("–" if ours is None else f"{ours / target:.2g}×")
            cells.append(", ".join(parts))
        measured = [c for c in checks if c is not None]
        out.append(f"| {label} | " + " | ".join(cells) + f" | {sum(measured)} of the {len(measured)} measured |")
    return out


def report(summary):
    sections = [
        ("Which of the paper's numbers each reading reproduces (p and z as stated; the others within a factor 1.5, "
         "shown as ours / paper's)", scorecard(summary)),
        ("Intact network, L = 32 (G(0.01) by the paper's centred rule; N₊ the unbroken (0, 1, 1) plate-to-plate lines)",
         intact_table(summary)),
        ("1 × R4.77, paired realisations (the voided, passive and active runs of one index share the network); "
         "σ at γ = 0, G at γ = 0.01", composite_table(summary, "1xR4.77")),
        ("Prestress budget of the γ = 0 state, 1 × R4.77 (analysis/prestress_budget.py; the parts add up to σ; D_L the trace of "
         "the linkers' force dipole on the fiber nodes, so σ V_norm / D_L = −1 for a network without walls or periodic bonds)",
         budget_table(summary, "1xR4.77")),
        ("Additivity: eight R = 3 spheroids against one (E_σ(8) = σ(8) / (8 σ(1)), paired by realisation)",
         additivity_table(summary)),
        ("The γ = 0 stage criterion: the paper's against a tight one, 1 × R4.77 active (paired by realisation)",
         criterion_table(summary, "1xR4.77")),
        ("Loop cut: the order against the cavity, voided 1 × R4.77 (paired by realisation; jobs/loop-cut-order.sh)",
         order_table(summary)),
    ]
    lines = ["<!-- generated by analysis/network_readings.py from docs/reports/network-readings.json; do not edit -->",
             "# The network readings compared", "",
             "Mean ± SE over M realisations (seed 1, realisation i for every reading and condition); ratios with a "
             "bootstrap 95 % interval over realisations. Runs: `jobs/network-readings.sh`; tables: "
             "`analysis/network_readings.py --runs runs/readings --json docs/reports/network-readings.json "
             "--markdown docs/reports/network-readings.md --insert docs/design/network.md`. The reading is named in every row.", ""]
    for title, table in sections:
        if len(table) > 2 and not all(r.startswith("| paper") for r in table[2:]):
            lines += [f"## {title}", ""] + table + [""]
    return "\n".join(lines)


def insert_tables(path, tables):
    with open(path) as f:
        text = f.read()
    for name, table in tables.items():
        begin = f"<!-- network-readings:{name} -->"
        if begin not in text:
            continue
        head, rest = text.split(begin, 1)
        _, tail = rest.split("<!-- end -->", 1)
        text = head + begin + "\n" + "\n".join(table) + "\n<!-- end -->" + tail
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def missing_tasks(summary, reading, group, m):
    """The task lines of realisations 0 .. m-1 of `group` that the summary lacks."""
    entry = summary.get(reading, {})
    have = lambda condition, i: str(i) in entry.get(f"{group}/{condition}", {})
    if group == "intact":
        return [f"intact {i}" for i in range(m) if str(i) not in entry.get("intact", {})]
    if group.startswith("tight-"):
        return [f"tight {i}" for i in range(m) if not have("active", i)]
    tasks = []
    for i in range(m):
        if not (have("passive", i) and have("active", i)):
            tasks.append(f"pair {i}")
        if not have("voided", i):
            tasks.append(f"voided {i}")
    return tasks


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", help="directory of run files to summarise into --json")
    ap.add_argument("--json", required=True, help="summary file (read, merged with --runs, written)")
    ap.add_argument("--markdown", help="write the report here")
    ap.add_argument("--insert", nargs="*", default=[], help="documents whose marked tables to replace")
    ap.add_argument("--missing", nargs=3, metavar=("READING", "GROUP", "M"), help="print the tasks the summary lacks")
    args = ap.parse_args()
    summary = {}
    if os.path.exists(args.json):
        with open(args.json) as f:
            summary = json.load(f)
    if args.missing:
        reading, group, m = args.missing
        print("\n".join(missing_tasks(summary, reading, group, int(m))))
        return
    if args.runs:
        summary = summarise(args.runs, summary)
        tmp = args.json + ".tmp"
        with open(tmp, "w") as f:
            json.dump(summary, f, indent=1, sort_keys=True)
        os.replace(tmp, args.json)
    text = report(summary)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text + "\n")
    else:
        print(text)
    for doc in args.insert:
        insert_tables(doc, {"scorecard": scorecard(summary), "intact": intact_table(summary),
                            "composite": composite_table(summary, "1xR4.77")})


if __name__ == "__main__":
    main()
