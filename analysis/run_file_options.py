"""The numeric options a run file was made with, read from its `options` attribute (the merged
options spherofiber-run ran with), and the program's defaults for a file that does not name them."""
import re

# lib/scene/scene_spec.hpp: the defaults of -network_p, -network_ks and -network_kb
DEFAULTS = {"network_p": 0.91, "network_ks": 10.0, "network_kb": 0.001}


def numeric_option(f, name):
    """Option -NAME of the open h5py run file f, as a float; DEFAULTS[NAME] when it is not there."""
    text = f.attrs.get("options", b"")
    text = text.decode() if isinstance(text, bytes) else str(text)
    found = re.search(rf"(?:^|\s)-{name}\s+(\S+)", text)
    return float(found.group(1)) if found else DEFAULTS[name]
