"""Fails when a file of lib/ includes a header of a layer above its own (docs: the layer map in
README.md). The layers, lowest first; the three model layers on one level know nothing of each
other: core, energy, solve, {network, tissue, inclusion}, interface, scene, observe, protocol
(app/ sits above them all)."""
import glob
import os
import re
import sys

LEVEL = {"core": 0, "energy": 1, "solve": 2, "network": 3, "tissue": 3, "inclusion": 3, "interface": 4, "scene": 5,
         "observe": 6, "protocol": 7}

top = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "lib")
found = []
for path in sorted(glob.glob(os.path.join(top, "*", "*.[ch]pp"))):
    layer = os.path.basename(os.path.dirname(path))
    if layer not in LEVEL:
        found.append(f"{path}: folder {layer} has no place in the layer order")
        continue
    with open(path) as f:
        for number, line in enumerate(f, 1):
            m = re.match(r'\s*#\s*include\s+"(\w+)/', line)
            if not m or m.group(1) == layer:
                continue
            target = m.group(1)
            if target not in LEVEL or LEVEL[target] >= LEVEL[layer]:
                found.append(f"{os.path.relpath(path, top)}:{number}: {layer} includes {target}, which is not below it")
print("\n".join(found) if found else f"layer order holds in {top}")
sys.exit(1 if found else 0)
