"""Unit tests of analysis/run_file_options.py: options read from a run file's `options` attribute,
and its defaults against the program's own (run by ctest)."""
import os
import re
import sys
import tempfile
import unittest

import h5py

TOP = os.path.join(os.path.dirname(__file__), "..", "..")
sys.path.insert(0, os.path.join(TOP, "analysis"))
from run_file_options import DEFAULTS, numeric_option  # noqa: E402


def run_file(directory, options):
    path = os.path.join(directory, "run.h5")
    with h5py.File(path, "w") as f:
        if options is not None:
            f.attrs["options"] = options
    return h5py.File(path, "r")


class NumericOption(unittest.TestCase):
    def test_reads_the_value_after_the_name_as_bytes_or_text(self):
        with tempfile.TemporaryDirectory() as d:
            for text in (b"-network_kb 0.002 -network_ks 7.5", "-network_kb 0.002 -network_ks 7.5"):
                with run_file(d, text) as f:
                    self.assertEqual(numeric_option(f, "network_ks"), 7.5)
                    self.assertEqual(numeric_option(f, "network_kb"), 0.002)

    def test_a_longer_name_with_the_same_start_is_not_taken(self):
        with tempfile.TemporaryDirectory() as d, run_file(d, b"-xnetwork_p 0.5 -network_p_extra 0.7") as f:
            self.assertEqual(numeric_option(f, "network_p"), DEFAULTS["network_p"])

    def test_an_unnamed_option_or_a_file_without_options_gives_the_default(self):
        with tempfile.TemporaryDirectory() as d:
            for text in (b"-network_p 0.8", None):
                with run_file(d, text) as f:
                    self.assertEqual(numeric_option(f, "network_ks"), DEFAULTS["network_ks"])

    def test_defaults_are_the_programs(self):
        with open(os.path.join(TOP, "lib", "scene", "scene_spec.hpp")) as header:
            spec = re.search(r"struct NetworkSpec \{(.*?)\};", header.read(), re.S).group(1)
        for name, value in DEFAULTS.items():
            member = name.removeprefix("network_")
            found = re.search(rf"double {member} = ([0-9.eE+-]+);", spec)
            self.assertIsNotNone(found, member)
            self.assertEqual(float(found.group(1)), value, name)


if __name__ == "__main__":
    unittest.main()
