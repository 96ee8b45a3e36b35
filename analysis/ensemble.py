"""The realisations of one condition of a figure job (jobs/lib/ensemble.sh), as numpy arrays.

A condition directory holds run.h5 (one realisation) or run-rNNNN.h5 files (`RunFile`). The
statistics are taken from the realisations' summaries (analysis/realisation_summary.py): the
complete run files are summarised into the store first, and realisations whose run files are
gone keep their stored summaries, so the numbers are the same either way. Per-realisation G(gamma)
is recomputed from E_FB by numpy.gradient's rule (fits.apparent_modulus) with the run's V_norm.
"""
import os
import re

import h5py
import numpy as np

from fits import apparent_modulus, mean_se


class RunFile:
    """One realisation's run file (HDF5), for the fiber fields and the ParaView snapshots."""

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
            # the plate-to-plate lines the program counted (lib/network/spanning_fibers.hpp)
            self.ropes = {"stretched": int(net.attrs["N_plus"]), "shortened": int(net.attrs["N_minus"])} if "N_plus" in net.attrs else None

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


class Realisation:
    """One realisation as its summary holds it; `steps` has G(gamma) added."""

    def __init__(self, summary, run_file=None):
        self.summary = summary
        self.index = summary["realisation"]
        self.box, self.height, self.v_norm = summary["box"], summary["height"], summary["v_norm"]
        self.cavities = np.array(summary["cavities"], dtype=float).reshape(-1, 4)
        self.steps = {k: np.array(v, dtype=float) for k, v in summary["steps"].items()}
        self.run_file = run_file  # the run file's path while it exists (ParaView snapshots)
        if len(self.steps.get("gamma", ())) >= 2:  # a run still at gamma = 0 has no modulus yet
            self.steps["G"] = apparent_modulus(self.steps["gamma"], self.steps["E_FB"], self.v_norm)

    def get(self, name, default=None):
        return self.summary.get(name, default)


class Condition:
    def __init__(self, name, summaries, incomplete=0, runs=None):
        self.name = name
        self.realisations = [Realisation(s, self._run_file(runs, name, i)) for i, s in sorted(summaries.items())]
        self.incomplete = incomplete

    @staticmethod
    def _run_file(runs, name, index):
        """The run file of realisation `index` while it exists (run.h5 holds a lone realisation 0)."""
        if runs is None:
            return None
        names = [f"run-r{index:04d}.h5"] + (["run.h5"] if index == 0 else [])
        return next((p for p in (os.path.join(runs, name, n) for n in names) if os.path.exists(p)), None)

    @classmethod
    def load(cls, name, store, runs=None):
        """The condition from the store, after summarising the complete run files of runs/name."""
        from realisation_summary import update  # imported here: the summariser itself reads RunFile

        incomplete = update(runs, store, name) if runs and os.path.isdir(os.path.join(runs, name)) else 0
        return cls(name, store.load(name), incomplete, runs)

    def __len__(self):
        return len(self.realisations)

    @property
    def count(self):
        """N_s of a spheroid or voided condition ('solid-active-8xR3' -> 8)."""
        return int(re.search(r"(\d+)xR", self.name).group(1))

    @property
    def radius(self):
        return float(re.search(r"\d+xR([\d.]+)", self.name).group(1))

    def volume_fraction(self):
        """phi = 4 pi N_s R^3 / (3 V_box), V_box = L^3 (paper, Methods; not V_norm)."""
        return self.count * 4 / 3 * np.pi * self.radius**3 / self.first.box**3

    @property
    def first(self):
        if not self.realisations:
            raise RuntimeError(f"condition {self.name}: no complete realisation")
        return self.realisations[0]

    def builds(self):
        """The builds that computed the realisations (run files' `builds`), in order of first use;
        "unrecorded" for runs made before run files recorded it."""
        seen = [b for r in self.realisations for b in r.get("builds", "unrecorded").split(",")]
        return list(dict.fromkeys(seen))

    @property
    def indices(self):
        return [r.index for r in self.realisations]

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

    def values(self, name):
        """{realisation index: a scalar of the summaries} (R_b, marked_bonds, ...)."""
        return {r.index: r.get(name) for r in self.realisations if r.get(name) is not None}

    def core_seconds(self):
        """(core-seconds, realisations counted by wall time): each realisation's CPU time where its
        run file records it, its wall time (an upper bound on a shared machine) where not."""
        cpu = [r.get("cpu_seconds") for r in self.realisations]
        wall = [np.sum(r.steps.get("wall_seconds", 0.0)) + r.get("pretreatment_seconds", 0.0) for r in self.realisations]
        return float(sum(w if c is None else c for c, w in zip(cpu, wall))), sum(c is None for c in cpu)

    def unconverged(self):
        """The realisations with a stage that did not end by the paper's criterion (a TAO reason
        <= 0: stopped at its iteration cap, or diverged), from their recorded stages."""
        return [r.index for r in self.realisations if np.any(np.asarray(r.steps.get("reason", []), dtype=float) <= 0)]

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
