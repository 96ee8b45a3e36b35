"""Exit 0 when two spherofiber run files hold bit-identical steps and configurations."""
import sys

import h5py
import numpy as np

a, b = (h5py.File(p, "r") for p in sys.argv[1:3])
skip = {"wall_seconds"}  # timing differs from run to run
for name in sorted(a["steps"]):
    if name in skip:
        continue
    x, y = a["steps"][name][()], b["steps"][name][()]
    if x.shape != y.shape or not np.array_equal(x, y, equal_nan=True):
        print(f"steps/{name} differs: {x} vs {y}")
        sys.exit(1)
compared = ("configuration/latest", "configuration/reference", "network/bonds", "linkers/rest_lengths", "linkers/pairs",
            "linkers/rest_length", "linkers/fiber_node", "linkers/polygon_id", "tissue/polygon_vertices", "tissue/cell_polygons",
            "pretreatment/E_VM", "pretreatment/N_LS", "snapshots/steps", "snapshots/step_0000/positions",
            "snapshots/step_0002/tissue/polygon_vertices", "snapshots/step_0002/linker_nodes", "cells_at_zero/layer",
            "cells_at_zero/tau_max", "cells_at_zero/anisotropy")
for name in compared:
    if (name in a) != (name in b) or (name in a and not np.array_equal(a[name][()], b[name][()])):
        print(f"{name} differs")
        sys.exit(1)
