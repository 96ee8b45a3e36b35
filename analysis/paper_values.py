"""The paper's reference values (Wang, Schwarz & Zhang; docs: /work/shared/spec/paper.tex), as data
for the report's comparisons and the figures' overlays. Condition names as in jobs/lib/ensemble.sh."""

# Table I: (row label, condition, sigma at gamma = 0). The "low" level is the standard l_aim = 0.2.
TABLE1 = [
    ("prestress scan, solid, active high", "solid-active-1xR4.77-aim0.02", -3.12e-3),
    ("prestress scan, solid, active intermediate", "solid-active-1xR4.77-aim0.1", -2.74e-3),
    ("prestress scan, solid, active low", "solid-active-1xR4.77", -2.11e-3),
    ("prestress scan, solid, passive", "solid-passive-1xR4.77", -3.30e-5),
    ("prestress scan, fluid, active high", "fluid-active-1xR4.77-aim0.02", -2.36e-3),
    ("prestress scan, fluid, active intermediate", "fluid-active-1xR4.77-aim0.1", -2.29e-3),
    ("prestress scan, fluid, active low", "fluid-active-1xR4.77", -1.34e-3),
    ("prestress scan, fluid, passive", "fluid-passive-1xR4.77", -3.33e-5),
    ("radius scan, solid, R = 3", "solid-active-1xR3", -8.34e-4),
    ("radius scan, solid, R = 3.78", "solid-active-1xR3.78", -1.67e-3),
    ("radius scan, solid, R = 4.77", "solid-active-1xR4.77", -2.11e-3),
    ("radius scan, solid, R = 6", "solid-active-1xR6", -1.13e-2),
    ("radius scan, fluid, R = 3", "fluid-active-1xR3", -4.94e-4),
    ("radius scan, fluid, R = 3.78", "fluid-active-1xR3.78", -1.29e-3),
    ("radius scan, fluid, R = 4.77", "fluid-active-1xR4.77", -1.34e-3),
    ("radius scan, fluid, R = 6", "fluid-active-1xR6", -1.24e-2),
    ("number scan, solid, 1 spheroid", "solid-active-1xR3", -1.01e-3),
    ("number scan, solid, 2 spheroids", "solid-active-2xR3", -2.01e-3),
    ("number scan, solid, 4 spheroids", "solid-active-4xR3", -3.77e-3),
    ("number scan, solid, 8 spheroids", "solid-active-8xR3", -7.14e-3),
    ("number scan, fluid, 1 spheroid", "fluid-active-1xR3", -8.78e-4),
    ("number scan, fluid, 2 spheroids", "fluid-active-2xR3", -1.47e-3),
    ("number scan, fluid, 4 spheroids", "fluid-active-4xR3", -2.39e-3),
    ("number scan, fluid, 8 spheroids", "fluid-active-8xR3", -4.66e-3),
]


def table1_sigma(scan):
    """{condition: sigma} of one Table I block ("prestress", "radius" or "number")."""
    return {name: s for label, name, s in TABLE1 if label.startswith(scan)}


# R_b (Figs. S2, S6 captions): the radius holding 75 % of the buckled bonds.
R_B = {"solid-passive-1xR4.77": 0.0, "solid-active-1xR4.77": 10.5, "solid-active-1xR4.77-aim0.1": 12.0,
       "solid-active-1xR4.77-aim0.02": 12.5,
       "solid-active-1xR3": 4.0, "solid-active-1xR3.78": 8.7, "solid-active-1xR6": 15.0,
       "fluid-active-1xR3": 3.4, "fluid-active-1xR3.78": 9.0, "fluid-active-1xR4.77": 10.7, "fluid-active-1xR6": 14.2}
# G(0.01) of the number scan (Results, Fig. 5a): one and eight solid-like R = 3 spheroids.
G_M = {"solid-active-1xR3": 0.049, "solid-active-8xR3": 0.142}
ALPHA = 1.4          # Figs. 3b, 4c, 5c
BETA = {"solid": 0.94, "fluid": 0.79}       # Fig. 5d
E_SIGMA_8 = {"solid": 0.88, "fluid": 0.66}  # Fig. 5d inset
LAMBDA = {"solid": 0.0, "fluid": 32.7}      # Fig. 3d, with alpha = 1.4
