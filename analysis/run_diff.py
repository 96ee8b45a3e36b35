#!/usr/bin/python3
"""How two run files differ, dataset by dataset (e.g. the same options and seed on two builds).

usage: analysis/run_diff.py A.h5 B.h5

Prints the builds that computed each file (the `builds` attribute), then every numeric dataset
whose shape or values differ, with the largest absolute and relative difference (NaN equal to
NaN), and "identical" when none does. Timings (datasets and attributes named *seconds*) are left
out: they differ from run to run. Exit status 0 when identical, 1 otherwise.
"""
import sys

import h5py
import numpy as np

from realisation_summary import text_attribute


def differences(a, b):
    found = []

    def visit(name, obj):
        if not isinstance(obj, h5py.Dataset) or "seconds" in name:
            return
        if name not in b:
            found.append(f"{name}: only in the first file")
            return
        x, y = obj[()], b[name][()]
        if x.shape != y.shape:
            found.append(f"{name}: shape {x.shape} against {y.shape}")
        elif x.dtype.kind in "fiu" and not np.array_equal(x, y, equal_nan=x.dtype.kind == "f"):
            x, y = x.astype(float), y.astype(float)
            d = np.abs(x - y)
            d[np.isnan(x) & np.isnan(y)] = 0
            rel = d / np.maximum(np.abs(x), np.finfo(float).tiny)
            found.append(f"{name}: largest difference {np.nanmax(d):.3g} absolute, {np.nanmax(rel):.3g} relative")

    a.visititems(visit)
    b.visititems(lambda name, obj: found.append(f"{name}: only in the second file")
                 if isinstance(obj, h5py.Dataset) and name not in a and "seconds" not in name else None)
    return found


def builds(f):
    """The builds a run file names, or "unrecorded" (a file from before they were recorded)."""
    return text_attribute(f, "builds", "unrecorded")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with h5py.File(sys.argv[1], "r") as a, h5py.File(sys.argv[2], "r") as b:
        print(f"builds: {builds(a)} | {builds(b)}")
        found = differences(a, b)
    print("\n".join(found) if found else "identical")
    sys.exit(1 if found else 0)


if __name__ == "__main__":
    main()
