#!/usr/bin/python3
"""Table of jobs/bench-pretreatment.sh: error of the final spheroid state against run time.

usage: analysis/pretreatment_integrators.py RUN_DIR     (prints Markdown)
"""
import glob
import os
import sys

import h5py
import numpy as np


def load(path):
    with h5py.File(path, "r") as f:
        return {"x": f["final_positions"][()], "energy": float(f["series/energy"][()][-1]),
                "seconds": float(f.attrs["step_seconds"]) * int(f.attrs["steps"]) + float(f.attrs["sweep_seconds"]),
                "events": int(f["series/i_to_h"][()][-1] + f["series/h_to_i"][()][-1]),
                "rise": float(f.attrs["max_energy_increase"])}


def table(run_dir, topo):
    runs = {os.path.basename(p)[len(topo) + 1:-3]: load(p) for p in sorted(glob.glob(os.path.join(run_dir, topo + "-*.h5")))}
    fine, finer = runs.get("euler-0.0003125"), runs.get("euler-0.00015625")
    if fine is None or finer is None:
        print(f"(no reference runs for {topo})\n")
        return
    if topo == "fixed":
        ref_x, ref_e = 2 * finer["x"] - fine["x"], 2 * finer["energy"] - fine["energy"]
        print("Reference: Richardson extrapolation of forward Euler at dt = 3.125e-4 and 1.5625e-4 "
              f"(their difference: RMS {np.sqrt(np.mean(np.sum((finer['x'] - fine['x'])**2, axis=1))):.1e}).\n")
        print("| integrator | wall s | RMS vertex error | relative energy error | largest energy rise between steps |")
        print("|---|---|---|---|---|")
    else:
        ref_e = finer["energy"]
        print("Reference: forward Euler at dt = 1.5625e-4 (trajectories branch at reconnections).\n")
        print("| integrator | wall s | relative energy difference | reconnections (I→H + H→I) | largest energy rise between steps |")
        print("|---|---|---|---|---|")
    for name, r in runs.items():
        de = abs(r["energy"] - ref_e) / abs(ref_e)
        if topo == "fixed":
            rms = np.sqrt(np.mean(np.sum((r["x"] - ref_x) ** 2, axis=1)))
            print(f"| {name} | {r['seconds']:.2f} | {rms:.1e} | {de:.1e} | {r['rise']:.1e} |")
        else:
            print(f"| {name} | {r['seconds']:.2f} | {de:.1e} | {r['events']} (reference {finer['events']}) | {r['rise']:.1e} |")
    print()


def main():
    run_dir = sys.argv[1]
    print("# Overdamped pretreatment: forward Euler against PETSc TS\n")
    print("Regenerate with `jobs/bench-pretreatment.sh` (standalone R = 3 solid-like spheroid, seed 1, 2 t0 from its "
          "Voronoi cut; wall time of the integration and sweeps, one core; the machine was shared with other runs).\n")
    print("## Fixed topology (no reconnection sweeps)\n")
    table(run_dir, "fixed")
    print("## With reconnections (a sweep every 0.05 t0)\n")
    table(run_dir, "reconnecting")


if __name__ == "__main__":
    main()
