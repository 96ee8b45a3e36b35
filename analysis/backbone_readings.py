"""Fig. S13's two readings of the large-strain crossover (jobs/figS13-nonaffinity-energy.sh). The
paper: from small to large strain the differences in nonaffinity and elastic energy among the
spheroid-containing systems progressively diminish, while the stretching energy grows much more
strongly than the bending energy (the residual fiber backbone takes over).

Read between the end of the small-strain protocol (gamma = 0.05) and the last strain (0.5), per
group of the figure's spheroid-containing conditions (1, 2, 4, 8 x R3; all, solid-like, fluid-like):
- the relative spread of U_NA and of E_FB among the group's conditions: the standard deviation of
  the conditions' means over their mean (relative, since the energies grow a thousandfold); the
  paper's "diminish" is a late/early ratio below 1;
- E_stretch / E_bend, each summed over the group's conditions; the paper's "grows much more
  strongly" is a late/early ratio above 1.
Realisation i of every condition shares network i, so the conditions are read on the realisations
they all hold and resampled together (laws.Paired: bootstrap 95 % intervals, pairs kept).
"""
import numpy as np

import laws
from interval_text import side

EARLY, LATE = 0.05, 0.5
# Fig. S13's spheroid-containing systems: 1, 2, 4 and 8 x R3 with the standard protocol
GROUPS = {group: [f"{state}-active-{g}" for state in states for g in laws.NUMBERS]
          for group, states in (("all spheroid-containing", ("solid", "fluid")), ("solid-like", ("solid",)), ("fluid-like", ("fluid",)))}
SPREADS = {"U_NA": "relative spread of U_NA", "E_FB": "relative spread of E_FB"}
PARTITION = "E_stretch / E_bend"
COLUMNS = list(SPREADS) + ["E_stretch", "E_bend"]


def spread(mean, names, column, gamma):
    values = np.array([mean(n, (column, gamma)) for n in names])
    return values.std() / values.mean()


def partition(mean, names, gamma):
    return sum(mean(n, ("E_stretch", gamma)) for n in names) / sum(mean(n, ("E_bend", gamma)) for n in names)


def early_late(value):
    """A statistic giving [value at EARLY, value at LATE, their ratio] from value(mean, gamma)."""
    def statistic(mean):
        early, late = value(mean, EARLY), value(mean, LATE)
        return [early, late, late / early]
    return statistic


def reading(paired, name, statistic, expected):
    """One row: the early and late values and their ratio with intervals, and the sentence;
    `expected` is the side of 1 the paper's claim puts the ratio on."""
    estimate, ci, _ = paired.bootstrap(statistic)
    row = {"quantity": name, "M": paired.m, "early": float(estimate[0]), "late": float(estimate[1]), "ratio": float(estimate[2]),
           "early_ci": [float(ci[0][0]), float(ci[1][0])], "late_ci": [float(ci[0][1]), float(ci[1][1])],
           "ratio_ci": [float(ci[0][2]), float(ci[1][2])]}
    if paired.m < laws.MIN_M:
        row["verdict"] = f"not read: M = {paired.m} is too small"
        return row
    found = side(row["ratio_ci"], 1.0)
    words = {-1: "falls", 1: "rises", 0: "not resolved"}
    row["verdict"] = words[found] + (" (as the paper)" if found == expected else " (paper: " + words[expected] + ")" if found else "")
    return row


def evaluate(large):
    """Per group with at least two summarised conditions at the last strain: its rows, or why
    there are none."""
    out = {}
    for group, members in GROUPS.items():
        names = sorted(n for n in members if n in large and len(large[n]) and large[n].gamma()[-1] >= LATE)
        if len(names) < 2:
            continue
        paired = laws.Paired(large, names, strains=[(column, g) for column in COLUMNS for g in (EARLY, LATE)])
        if paired.m < 2:
            out[group] = {"conditions": names, "M": paired.m, "rows": []}
            continue
        rows = [reading(paired, text, early_late(lambda mean, g, c=column: spread(mean, names, c, g)), -1)
                for column, text in SPREADS.items()]
        rows.append(reading(paired, PARTITION, early_late(lambda mean, g: partition(mean, names, g)), 1))
        out[group] = {"conditions": names, "M": paired.m, "rows": rows}
    return out
