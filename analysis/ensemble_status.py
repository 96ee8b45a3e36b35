#!/usr/bin/python3
"""Where a runs directory stands: per condition, the finished and unfinished realisations, the
last strain each unfinished one reached, the CPU time spent and the builds (read from the run
files, which the program rewrites whole after every state, so a running job can be read).

usage: analysis/ensemble_status.py [RUNS] [--store STORE]
RUNS defaults to runs/ensemble; with --store (e.g. docs/figures/reproduction/realisations) a
column gives the realisations summarised there. CPU hours count the run files that record their
CPU time ("+" when some do not, "–" when none does).
"""
import argparse
import glob
import math
import os

import h5py

from realisation_summary import text_attribute


def realisation_state(path):
    """(complete, last strain reached or None, CPU seconds or None, builds) of one run file."""
    with h5py.File(path, "r") as f:
        gamma = f["steps/gamma"][()] if "steps/gamma" in f else []
        cpu = float(f.attrs.get("cpu_seconds", math.nan))
        return (bool(f.attrs.get("complete", 0)), float(gamma[-1]) if len(gamma) else None,
                cpu if math.isfinite(cpu) else None, text_attribute(f, "builds", "unrecorded").split(","))


def condition_status(directory, store=None):
    """The status row of one condition directory."""
    states = [realisation_state(p) for p in sorted(glob.glob(os.path.join(directory, "*.h5")))]
    name = os.path.basename(directory)
    unfinished = [gamma for complete, gamma, _, _ in states if not complete]
    cpu = [c for _, _, c, _ in states if c is not None]
    builds = list(dict.fromkeys(b for *_, bs in states for b in bs))
    summarised = len(glob.glob(os.path.join(store, name, "r[0-9][0-9][0-9][0-9].json"))) if store else None
    return {"condition": name, "complete": len(states) - len(unfinished),
            "unfinished": ["pretreating" if g is None else f"γ = {g:g}" for g in unfinished],
            "cpu_hours": sum(cpu) / 3600, "cpu_partial": len(cpu) < len(states), "builds": builds, "summarised": summarised}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs", nargs="?", default="runs/ensemble")
    p.add_argument("--store")
    a = p.parse_args()
    if not os.path.isdir(a.runs):
        raise SystemExit(f"ensemble_status: {a.runs} is not a directory")
    rows = [condition_status(d, a.store) for d in sorted(glob.glob(os.path.join(a.runs, "*"))) if glob.glob(os.path.join(d, "*.h5"))]
    print(f"{'condition':44s} {'done':>4s} {'summarised':>10s} {'CPU h':>8s}  unfinished / builds")
    for r in rows:
        summarised = "–" if r["summarised"] is None else str(r["summarised"])
        cpu = "–" if r["cpu_partial"] and not r["cpu_hours"] else f"{r['cpu_hours']:.2f}{'+' if r['cpu_partial'] else ''}"
        print(f"{r['condition']:44s} {r['complete']:4d} {summarised:>10s} {cpu:>8s}  {', '.join(r['unfinished']) or '–'} / {', '.join(r['builds'])}")
    print(f"{len(rows)} conditions, {sum(r['complete'] for r in rows)} realisations done, "
          f"{sum(len(r['unfinished']) for r in rows)} unfinished, {sum(r['cpu_hours'] for r in rows):.2f} CPU hours recorded")


if __name__ == "__main__":
    main()
