"""Which realisations of a condition an ensemble job still has to run.

usage: spherofiber-run OPTIONS -print_options | analysis/realisation_plan.py --store DIR --condition NAME

A realisation whose summary is stored with the same options is not run again: the summaries are
committed and outlive the run files, so on a new machine a job redoes only what was never
summarised. A realisation that would start from another run's pretreatment (-pretreated_from)
whose file is not there pretreats itself (the same state: tests/cli/composite_resume.sh).

Prints one line per spherofiber-run call to make, `main SKIP` (the options as given) and
`self SKIP` (without -pretreated_from), SKIP being the -skip_realizations list of that call or
`-` for none; a call that would run nothing is left out. A first line `summarised K` counts the
realisations skipped as stored. Exit status 2, before anything runs, when the stored summaries
were made with other options (the summariser would refuse this run's).
"""
import argparse
import os
import sys

from realisation_summary import OptionsMismatch, SummaryStore, differing_options, options_hash, run_options


def option(text, name, default=""):
    words = text.split()
    return words[words.index(name) + 1] if name in words[:-1] else default


def realisation_file(output, index, count, first):
    """The run file of one realisation, as spherofiber-run names it (realization_output)."""
    if count == 1 and first == 0:
        return output
    base, ext = os.path.splitext(output)
    return f"{base}-r{index:04d}{ext}"


def plan(text, stored):
    """(summarised indices, [(call, skip list)]) for the options text of a run and the stored
    summaries {index: summary} of its condition."""
    count, first = int(option(text, "-realizations", "1")), int(option(text, "-first_realization", "0"))
    indices = range(first, first + count)
    options = run_options(text)
    digest = options_hash(options)
    for s in stored.values():
        if s["options_hash"] != digest:
            raise OptionsMismatch(f"its {len(stored)} stored summaries were made with other options ({s['options_hash']}, this run "
                                  f"{digest}), differing in: {', '.join(differing_options(s['options'], options))}. "
                                  "Pass another --out, or remove them.")
    summarised = [i for i in indices if i in stored]
    source = option(text, "-pretreated_from")
    unsourced = [i for i in indices if i not in stored and source and not os.path.exists(realisation_file(source, i, count, first))]
    calls = []
    for call, runs in (("main", [i for i in indices if i not in stored and i not in unsourced]), ("self", unsourced)):
        if runs:
            skip = [i for i in indices if i not in runs]
            calls.append((call, ",".join(map(str, skip)) or "-"))
    return summarised, calls


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--store", required=True)
    p.add_argument("--condition", required=True)
    a = p.parse_args()
    try:
        summarised, calls = plan(sys.stdin.read(), SummaryStore(a.store).load(a.condition))
    except OptionsMismatch as e:
        print(f"realisation_plan: {a.store}/{a.condition}: {e}", file=sys.stderr)
        return 2
    print(f"summarised {len(summarised)}")
    for call, skip in calls:
        print(call, skip)
    return 0


if __name__ == "__main__":
    sys.exit(main())
