#!/usr/bin/python3
"""One realisation's summary: what every figure and law needs from a run file, a few kB of JSON
that outlives it (issue 22: the machine and its run files can be lost, the summaries are committed).

usage: analysis/realisation_summary.py --runs DIR --store DIR --conditions NAME...
Summarises every complete run file DIR/NAME/*.h5 into STORE/NAME/rNNNN.json (NNNN: the
realisation index, which pairs the voided, passive and active runs of one network).

A summary records the run's options without the run-specific ones (output path, realisation
count, the pretreated file it started from, the snapshot strains) and their hash: a store holds
one option set per condition, and a summary of other options is refused (OptionsMismatch) rather
than merged. The figures and the report read the store only, so they give the same numbers
whether the run files are still there or not.
"""
import argparse
import glob
import hashlib
import json
import os
import re
import sys

import h5py
import numpy as np

import fits
from fiber_fields import FiberState, tension_profile, translation

SCHEMA = 3  # 2: a pretreatment started from another run's file is not counted again; 3: the ropes
RUN_SPECIFIC = ("-output", "-realizations", "-skip_realizations", "-pretreated_from", "-snapshot_strains")
# The step columns the figures use (G is derived from E_FB, so it is not stored).
COLUMNS = ("gamma", "E_FB", "sigma", "F_L", "A_L", "N_new", "chi_L", "N_LS", "T_FB", "U_NA",
           "E_stretch", "E_bend", "wall_seconds", "reason")
MAP_BIN = 2.0  # yz bins of the field maps: the lattice repeats every 2 in y and z
MAP_DIGITS = 4  # the maps are pictures: four significant digits keep a summary small
TRANSLATION_GAMMA = (0.03, 0.01)  # Fig. S1 at 3 % strain, or 1 % in runs that stop earlier


class OptionsMismatch(RuntimeError):
    pass


def run_options(options):
    """{name: value} of an options string, without the run-specific options."""
    words = str(options).split()
    out, k = {}, 0
    while k < len(words):
        name = words[k]
        value = words[k + 1] if k + 1 < len(words) and not re.match(r"^-[A-Za-z_]", words[k + 1]) else ""
        if name not in RUN_SPECIFIC:
            out[name.lstrip("-")] = value
        k += 2 if value else 1
    return dict(sorted(out.items()))


def text_attribute(run, name, default=""):
    """A string attribute of an open run file (the program writes bytes, h5py a str)."""
    value = run.attrs.get(name, default)
    return value.decode() if isinstance(value, bytes) else str(value)


def options_string(run):
    """The options an open run file was run with, as one string (run-specific ones included)."""
    return text_attribute(run, "options")


def options_of(run):
    """The run options of an open run file."""
    return run_options(options_string(run))


def options_hash(options):
    return hashlib.sha256(json.dumps(options, sort_keys=True).encode()).hexdigest()[:12]


def differing_options(a, b):
    """The names of the options two {name: value} sets give different values (or only one gives)."""
    return sorted(k for k in set(a) | set(b) if a.get(k) != b.get(k))


def rounded(values, digits=MAP_DIGITS):
    """Nested lists of finite values to `digits` significant digits, NaN as None."""
    a = np.asarray(values, dtype=float)
    return [rounded(v, digits) for v in a] if a.ndim else (float(f"{a:.{digits}g}") if np.isfinite(a) else None)


def finite(value):
    """Numbers as strict JSON: numpy scalars as Python numbers, NaN and infinities as null."""
    if isinstance(value, dict):
        return {k: finite(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [finite(v) for v in value]
    if isinstance(value, (float, np.floating)):
        return float(value) if np.isfinite(value) else None
    return value.item() if isinstance(value, np.generic) else value


def exact(values):
    """A list of floats as JSON keeps them exactly (repr round-trips), NaN as None."""
    return [float(v) if np.isfinite(v) else None for v in np.asarray(values, dtype=float)]


def yz_map(points, weights, box, mean):
    """Mean (or, with mean False, sum) of weights in MAP_BIN x MAP_BIN bins of the yz plane."""
    edges = np.arange(-box / 2, box / 2 + 1e-9, MAP_BIN)
    total = np.histogram2d(points[:, 1], points[:, 2], bins=[edges, edges], weights=weights)[0]
    if not mean:
        return total
    count = np.histogram2d(points[:, 1], points[:, 2], bins=[edges, edges])[0]
    return np.where(count > 0, total / np.maximum(count, 1), np.nan)


def buckling(state):
    """R_b (the 75th percentile of the marked bonds' centre distances from the nearest spheroid
    centre, 0 when nothing buckles) and the number of marked bonds."""
    centres = state.marked_bond_centres()
    r_b = fits.buckling_radius(state.distance_to_centre(centres)) if len(centres) else 0.0
    return r_b, len(centres)


def picture(state):
    """Fig. 1 / S2 / S6 / S9 snapshot as yz maps (projected along x): the mean bond tension and
    the number of marked bonds per bin (the figure shows one on each half, as the paper does)."""
    marked = state.marked_bond_centres()
    return {"tension": rounded(yz_map(state.bond_midpoints(), state.tension(), state.box, True)),
            "marked": rounded(yz_map(marked, np.ones(len(marked)), state.box, False))}


def translation_map(realisation, step):
    """Mean total displacement |x(gamma) - x(0)| of the fiber nodes by reference yz bin (Fig. S1)."""
    reference, u = translation(realisation, step)
    return rounded(yz_map(reference, np.linalg.norm(u, axis=1), realisation.box, True))


def cell_layers(realisation):
    """Per layer (1 = outermost): cell count, and sum and sum of squares of tau_max and Delta
    (the figure pools the cells of all realisations: mean and sample SD, paper Methods)."""
    if not realisation.has("cells_at_zero"):
        return None
    layer = realisation.read("cells_at_zero/layer")
    out = {"count": [int(np.sum(layer == k)) for k in range(1, int(layer.max()) + 1)]}
    for key in ("tau_max", "anisotropy"):
        v = realisation.read(f"cells_at_zero/{key}")
        out[key] = {"sum": [float(v[layer == k].sum()) for k in range(1, len(out["count"]) + 1)],
                    "sumsq": [float((v[layer == k] ** 2).sum()) for k in range(1, len(out["count"]) + 1)]}
    return out


def own_pretreatment_seconds(run):
    """The set-up and pretreatment seconds this run spent itself: a run started from another run's
    pretreated state (-pretreated_from) carries that run's pretreatment timers, which the other
    run's summary already counts, so only its own set-up is counted."""
    if "pretreatment" not in run:
        return 0.0
    timers = run["pretreatment"].attrs
    shared = "-pretreated_from" in options_string(run).split()
    return float(timers.get("setup_seconds", 0.0)) if shared else sum(float(v) for k, v in timers.items() if k.endswith("_seconds"))


def summarise(path):
    """The summary of one complete run file (None for an unfinished one)."""
    from ensemble import RunFile  # the run-file reader lives with the ensemble statistics

    r = RunFile(path)
    if not r.complete:
        return None
    with h5py.File(path, "r") as f:
        options = options_of(f)
        seed = int(f.attrs.get("seed", 0))
        builds = text_attribute(f, "builds", "unrecorded")
        cpu = float(f.attrs.get("cpu_seconds", np.nan))
        pretreatment = own_pretreatment_seconds(f)
    summary = {
        "schema": SCHEMA, "condition": os.path.basename(os.path.dirname(os.path.abspath(path))),
        "realisation": r.index, "seed": seed, "options_hash": options_hash(options), "options": options,
        "builds": builds,
        "box": r.box, "height": r.height, "v_norm": r.v_norm, "cavities": r.cavities.tolist(), **({"ropes": r.ropes} if r.ropes else {}),
        "pretreatment_seconds": pretreatment, "cpu_seconds": cpu if np.isfinite(cpu) else None,
        "steps": {k: exact(r.steps[k]) for k in COLUMNS if k in r.steps},
    }
    snapshots = r.snapshot_steps()
    if snapshots:
        state = FiberState(r, 0)
        if len(r.cavities):
            distance, tension = tension_profile(state)
            summary["tension_profile"] = {"distance": exact(0.5 * (distance[:-1] + distance[1:])), "tension": exact(tension)}
            summary["R_b"], summary["marked_bonds"] = buckling(state)
        gamma = r.steps["gamma"]
        later = [s for s in snapshots if s > 0]
        if later:
            target = TRANSLATION_GAMMA[0] if gamma.max() >= TRANSLATION_GAMMA[0] - 1e-12 else TRANSLATION_GAMMA[1]
            step = min(later, key=lambda s: abs(gamma[s] - target))
            summary["translation"] = {"gamma": float(gamma[step]), "map": translation_map(r, step)}
        if r.index == 0:  # the snapshot panels show realisation 0, as the paper shows one snapshot
            summary["pictures"] = {str(s): {"gamma": float(gamma[s]), **picture(FiberState(r, s))} for s in snapshots}
    layers = cell_layers(r)
    if layers:
        summary["cell_layers"] = layers
    return summary


def dumps(summary):
    """One top-level entry a line (steps: one column a line), so a changed number is a small diff."""
    def entry(key, value, indent):
        if isinstance(value, dict) and key in ("steps", "options"):
            inner = ",\n".join(f"{indent}  {json.dumps(k)}: {json.dumps(v)}" for k, v in value.items())
            return f"{indent}{json.dumps(key)}: {{\n{inner}\n{indent}}}"
        return f"{indent}{json.dumps(key)}: {json.dumps(value, allow_nan=False)}"
    return "{\n" + ",\n".join(entry(k, v, " ") for k, v in summary.items()) + "\n}\n"


class SummaryStore:
    """STORE/<condition>/rNNNN.json: every summarised realisation of every condition."""

    def __init__(self, root):
        self.root = root

    def path(self, condition, index):
        return os.path.join(self.root, condition, f"r{index:04d}.json")

    def load(self, condition):
        """{realisation index: summary} of one condition, in index order."""
        found = {}
        for path in sorted(glob.glob(os.path.join(self.root, condition, "r[0-9][0-9][0-9][0-9].json"))):
            with open(path) as f:
                s = json.load(f)
            found[s["realisation"]] = s
        hashes = {s["options_hash"] for s in found.values()}
        if len(hashes) > 1:
            raise OptionsMismatch(f"{self.root}/{condition}: summaries of {len(hashes)} option sets ({', '.join(sorted(hashes))})")
        return dict(sorted(found.items()))

    def put(self, summary):
        """Stores a summary; refuses one whose options differ from the condition's stored ones."""
        condition = summary["condition"]
        stored = self.load(condition)
        for s in stored.values():
            if s["options_hash"] != summary["options_hash"]:
                differ = differing_options(s["options"], summary["options"])
                raise OptionsMismatch(
                    f"{condition} realisation {summary['realisation']}: its options ({summary['options_hash']}) differ from the "
                    f"{len(stored)} stored in {self.root}/{condition} ({s['options_hash']}) in: {', '.join(differ)}. "
                    "Summarise it into another store (--out) or remove the stored ones.")
            break
        path = self.path(condition, summary["realisation"])
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path + ".tmp", "w") as f:
            f.write(dumps(summary))
        os.replace(path + ".tmp", path)


def unchanged(path, stored):
    """Whether a stored summary is already that of this run file (same options, same energies):
    the fiber fields need not be recomputed."""
    if stored is None or stored.get("schema") != SCHEMA:
        return False
    with h5py.File(path, "r") as f:
        if not f.attrs.get("complete", 0):
            return False
        return (options_hash(options_of(f)) == stored["options_hash"]
                and exact(f["steps/E_FB"][()]) == stored["steps"]["E_FB"] and exact(f["steps/sigma"][()]) == stored["steps"]["sigma"])


def update(runs, store, condition):
    """Summarises the complete run files of one condition into the store; returns the number of
    run files that are not complete."""
    stored = store.load(condition)
    incomplete = 0
    for path in sorted(glob.glob(os.path.join(runs, condition, "*.h5"))):
        with h5py.File(path, "r") as f:
            index, complete = int(f.attrs.get("realization", 0)), bool(f.attrs.get("complete", 0))
        if not complete:
            incomplete += 1
        elif not unchanged(path, stored.get(index)):
            store.put(summarise(path))
    return incomplete


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", required=True)
    p.add_argument("--store", required=True)
    p.add_argument("--conditions", nargs="+", required=True)
    a = p.parse_args()
    store = SummaryStore(a.store)
    try:
        for name in a.conditions:
            update(a.runs, store, name)
            print(f"{name}: {len(store.load(name))} realisation(s) summarised in {a.store}/{name}")
    except OptionsMismatch as e:
        print(f"realisation_summary: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
