#!/usr/bin/python3
"""ParaView-ready snapshots (XDMF 3 + HDF5) of one composite or network realisation: fibers as
line segments with their axial force (tension > 0), cells as fan triangles around each polygon
centre with the cell index, linkers as segments from the fiber node to the polygon centre.
Open <name>.xdmf in ParaView; the arrays live in <name>.h5 next to it.
Bonds that cross the periodic x/y boundary are left out of the picture (positions are unwrapped,
so such a segment would span the box).

usage: analysis/snapshot_xdmf.py RUN.h5 [--step K ...] [--out STEM]
Writes STEM-step_KKKK.xdmf/.h5 for each snapshot step K (default: every snapshot the run kept,
-snapshot_strains; STEM defaults to RUN without .h5) and prints the files written.
"""
import argparse
import os
import sys

import h5py
import numpy as np

from ensemble import RunFile
from fiber_fields import FiberState


def _polygons(tissue):
    offsets, vertices = tissue["polygon_offsets"][()], tissue["polygon_vertices"][()]
    return [vertices[offsets[k]: offsets[k + 1]] for k in range(len(offsets) - 1)]


def _cell_of_polygon(tissue, n_polygons):
    owner = np.full(n_polygons, -1)
    offsets, polys = tissue["cell_offsets"][()], tissue["cell_polygons"][()]
    for c in range(len(offsets) - 1):
        owner[polys[offsets[c]: offsets[c + 1]]] = c
    return owner


def write_snapshot(realisation, step, path_stem):
    """Writes path_stem.xdmf and path_stem.h5 for the snapshot at `step`; returns the xdmf path."""
    state = FiberState(realisation, step)
    x = state.all_positions
    keep = np.linalg.norm(state.bond_vectors(state.positions) - (state.positions[state.bonds[:, 1]] - state.positions[state.bonds[:, 0]]), axis=1) < 1e-9
    blocks = {"fibers": (state.positions, state.bonds[keep], {"axial_force": state.tension()[keep]})}
    with h5py.File(realisation.path, "r") as f:
        group = f"snapshots/step_{step:04d}"
        if f"{group}/tissue" in f:
            tissue = f[f"{group}/tissue"]
            polygons = _polygons(tissue)
            owner = _cell_of_polygon(tissue, len(polygons))
            vertex_x = x[state.n_fiber:]
            centres = np.array([vertex_x[p].mean(axis=0) for p in polygons])
            points = np.vstack([vertex_x, centres])
            tris, cell = [], []
            for k, p in enumerate(polygons):
                for a, b in zip(p, np.roll(p, -1)):
                    tris.append((a, b, len(vertex_x) + k))
                    cell.append(owner[k])
            blocks["cells"] = (points, np.array(tris), {"cell": np.array(cell, dtype=float)})
            nodes, polys = f[f"{group}/linker_nodes"][()], f[f"{group}/linker_polygons"][()]
            ends = np.vstack([state.positions[nodes], centres[polys]])
            segments = np.column_stack([np.arange(len(nodes)), len(nodes) + np.arange(len(nodes))])
            blocks["linkers"] = (ends, segments, {})
    stem = os.path.basename(path_stem)
    grids = []
    with h5py.File(path_stem + ".h5", "w") as out:
        for name, (points, cells, fields) in blocks.items():
            out[f"{name}/points"] = points
            out[f"{name}/cells"] = cells.astype(np.int64)
            kind, per = ("Polyline", 2) if cells.shape[1] == 2 else ("Triangle", 3)
            attributes = ""
            for field, values in fields.items():
                out[f"{name}/{field}"] = values
                attributes += (f'<Attribute Name="{field}" Center="Cell"><DataItem Dimensions="{len(values)}" Format="HDF">'
                               f'{stem}.h5:/{name}/{field}</DataItem></Attribute>')
            grids.append(f'<Grid Name="{name}"><Topology TopologyType="{kind}" NumberOfElements="{len(cells)}" NodesPerElement="{per}">'
                         f'<DataItem Dimensions="{len(cells)} {per}" NumberType="Int" Precision="8" Format="HDF">{stem}.h5:/{name}/cells</DataItem>'
                         f'</Topology><Geometry GeometryType="XYZ"><DataItem Dimensions="{len(points)} 3" Format="HDF">'
                         f'{stem}.h5:/{name}/points</DataItem></Geometry>{attributes}</Grid>')
    with open(path_stem + ".xdmf", "w") as out:
        out.write('<?xml version="1.0"?>\n<Xdmf Version="3.0"><Domain><Grid Name="snapshot" GridType="Collection">'
                  + "".join(grids) + "</Grid></Domain></Xdmf>\n")
    return path_stem + ".xdmf"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", help="a run file with snapshots (-snapshot_strains)")
    ap.add_argument("--step", type=int, nargs="*", help="snapshot steps (default: all)")
    ap.add_argument("--out", help="stem of the files written (default: the run file without .h5)")
    args = ap.parse_args()
    realisation = RunFile(args.run)
    kept = realisation.snapshot_steps()
    steps = args.step if args.step else kept
    missing = [k for k in steps if k not in kept]
    if not kept or missing:
        sys.exit(f"{args.run}: no snapshot at step(s) {missing or 'any'}; it kept {kept} (run with -snapshot_strains)")
    stem = args.out or os.path.splitext(args.run)[0]
    for k in steps:
        print(write_snapshot(realisation, k, f"{stem}-step_{k:04d}"))


if __name__ == "__main__":
    main()
