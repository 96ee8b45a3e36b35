"""analysis/realisation_plan.py: which realisations a job runs, on synthetic stores whose answers
are known: stored ones are skipped, the rest run, those without their pretreatment source file
pretreat themselves, and a store made with other options is refused before anything runs."""
import os
import subprocess
import sys
import tempfile
import unittest

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "analysis"))
from realisation_plan import plan, realisation_file  # noqa: E402
from realisation_summary import OptionsMismatch, SummaryStore, options_hash, run_options  # noqa: E402

OPTIONS = "-box_side 32 -cavity_count 1 -seed 1 -shear_gamma_max 0.05 -scene_name solid-active-1xR3"


def text(count, extra=""):
    return f"{OPTIONS} -output runs/c/run.h5 -realizations {count} -snapshot_strains 0,0.05 {extra}"


def stored(indices, options=OPTIONS):
    digest = options_hash(run_options(options))
    return {i: {"realisation": i, "options_hash": digest, "options": run_options(options)} for i in indices}


class RealisationPlan(unittest.TestCase):
    def test_stored_realisations_are_skipped(self):
        summarised, calls = plan(text(5), stored([0, 3]))
        self.assertEqual(summarised, [0, 3])
        self.assertEqual(calls, [("main", "0,3")])

    def test_run_specific_options_do_not_count(self):
        # -output, -realizations, -snapshot_strains and -skip_realizations do not change the model.
        summarised, calls = plan(text(2, "-skip_realizations 1"), stored([0, 1]))
        self.assertEqual((summarised, calls), ([0, 1], []))

    def test_nothing_stored_runs_everything(self):
        self.assertEqual(plan(text(3), {}), ([], [("main", "-")]))

    def test_everything_stored_runs_nothing(self):
        self.assertEqual(plan(text(2), stored([0, 1, 2])), ([0, 1], []))

    def test_missing_pretreatment_source_pretreats_itself(self):
        with tempfile.TemporaryDirectory() as top:
            source = os.path.join(top, "passive", "run.h5")
            os.makedirs(os.path.dirname(source))
            open(realisation_file(source, 1, 4, 0), "w").close()
            summarised, calls = plan(text(4, f"-pretreated_from {source}"), stored([0]))
            # 1 starts from its source file; 2 and 3 have none and pretreat themselves.
            self.assertEqual(summarised, [0])
            self.assertEqual(calls, [("main", "0,2,3"), ("self", "0,1")])

    def test_file_names_follow_the_program(self):
        self.assertEqual(realisation_file("a/run.h5", 0, 1, 0), "a/run.h5")
        self.assertEqual(realisation_file("a/run.h5", 7, 16, 0), "a/run-r0007.h5")
        self.assertEqual(realisation_file("a/run.h5", 1, 1, 1), "a/run-r0001.h5")

    def test_other_options_are_refused(self):
        with self.assertRaises(OptionsMismatch) as refused:
            plan(text(2), stored([0], OPTIONS.replace("0.05", "0.5")))
        self.assertIn("shear_gamma_max", str(refused.exception))

    def test_command_line(self):
        with tempfile.TemporaryDirectory() as store:
            for summary in stored([1]).values():
                summary["condition"] = "solid-active-1xR3"
                SummaryStore(store).put(summary)
            script = os.path.join(here, "..", "..", "analysis", "realisation_plan.py")
            done = subprocess.run([sys.executable, script, "--store", store, "--condition", "solid-active-1xR3"], input=text(3),
                                  capture_output=True, text=True, check=True)
            self.assertEqual(done.stdout, "summarised 1\nmain 1\n")
            other = subprocess.run([sys.executable, script, "--store", store, "--condition", "solid-active-1xR3"],
                                   input=text(3).replace("-seed 1", "-seed 2"), capture_output=True, text=True)
            self.assertEqual(other.returncode, 2)
            self.assertIn("differing in: seed", other.stderr)


if __name__ == "__main__":
    unittest.main()
