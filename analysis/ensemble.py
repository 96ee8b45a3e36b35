"""The realisations of one condition of a figure job (jobs/lib/ensemble.sh), as numpy arrays.

A condition directory holds run.h5 (one realisation) or run-rNNNN.h5 files. Only complete
files enter the statistics; `Condition.incomplete` counts the others. Per-realisation G(gamma)
is recomputed from E_FB by numpy.gradient's rule (fits.apparent_modulus) with the file's V_norm.
"""
import glob
import os
import re

import h5py
import numpy as np

from fits import apparent_modulus, mean_se


class Realisation:
    def __init__(self, path):
        self.path = path
        with h5py.File(path, "r") as f:
            self.complete = bool(f.attrs.get("complete", 0))
            self.index = int(f.attrs.get("realization", 0))
            self.steps = {k: f["steps"][k][()] for k in f["steps"]} if "steps" in f else {}
            net = f["network"]
            self.v_norm = float(net.attrs["V_norm"])
            self.box = float(net.attrs["L"])
            self.height = float(net.attrs["H"])
            self.cavities = net["cavities"][()].reshape(-1, 4) if "cavities" in net else np.zeros((0, 4))
        if len(self.steps.get("gamma", ())) >= 2:  # a run still at gamma = 0 has no modulus yet
            self.steps["G"] = apparent_modulus(self.steps["gamma"], self.steps["E_FB"], self.v_norm)

    def snapshot_steps(self):
        with h5py.File(self.path, "r") as f:
            return [int(s) for s in f["snapshots/steps"][()]] if "snapshots/steps" in f else []

    def read(self, name):
        """Any dataset of the file, by its HDF5 path."""
        with h5py.File(self.path, "r") as f:
            return f[name][()]

    def has(self, name):
        with h5py.File(self.path, "r") as f:
            return name in f


class Condition:
    def __init__(self, directory):
        self.name = os.path.basename(os.path.normpath(directory))
        paths = sorted(glob.glob(os.path.join(directory, "*.h5")),
                       key=lambda p: int(m.group(1)) if (m := re.search(r"-r(\d+)\.h5$", p)) else 0)
        runs = [Realisation(p) for p in paths]
        self.realisations = [r for r in runs if r.complete]
        self.incomplete = len(runs) - len(self.realisations)

    def __len__(self):
        return len(self.realisations)

    @property
    def first(self):
        if not self.realisations:
            raise RuntimeError(f"condition {self.name}: no complete realisation")
        return self.realisations[0]

    def has_column(self, name):
        return bool(self.realisations) and name in self.first.steps

    def column(self, name):
        """(realisations x steps) array of one step column, cut to the shortest run."""
        if not self.realisations:
            return np.zeros((0, 0))
        n = min(len(r.steps[name]) for r in self.realisations)
        return np.array([r.steps[name][:n] for r in self.realisations], dtype=float)

    def gamma(self):
        return self.column("gamma")[0] if self.realisations else np.zeros(0)

    def curve(self, name):
        """gamma, ensemble mean and standard error of one step column."""
        mean, se = mean_se(self.column(name), axis=0)
        return self.gamma(), mean, se

    def at(self, name, gamma):
        """Per-realisation values of a column at the recorded strain closest to gamma."""
        k = int(np.argmin(np.abs(self.gamma() - gamma)))
        return self.column(name)[:, k]

    def sigma0(self):
        return self.at("sigma", 0.0)

    def summary(self, gamma_m=0.01):
        """The condition's headline numbers as mean, SE and ensemble size (for the report)."""
        out = {"M": len(self), "incomplete": self.incomplete}
        if not self.realisations:
            return out
        m, s = mean_se(self.sigma0())
        out["sigma0"], out["sigma0_se"] = float(m), float(s)
        out["gamma_m"] = float(self.gamma()[int(np.argmin(np.abs(self.gamma() - gamma_m)))])
        for name in ("G", "F_L", "chi_L"):
            if self.has_column(name):
                m, s = mean_se(self.at(name, gamma_m))
                out[name + "_m"], out[name + "_m_se"] = float(m), float(s)
        return out
