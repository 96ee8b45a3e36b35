"""The summary -> laws -> report -> figures pipeline (issue 22) on synthetic run files with known
answers (run by ctest): the laws, the sensitivity study's paired differences and the finite-size
study's trends are recovered exactly with exact intervals when the pairs are kept together, the
numbers are the same after the run files are gone, and a summary of other options is refused."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import h5py
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
top = os.path.join(here, "..", "..")
sys.path.insert(0, os.path.join(top, "analysis"))
import finite_size  # noqa: E402
import interval_text  # noqa: E402
import laws  # noqa: E402
import report  # noqa: E402
import sensitivity  # noqa: E402
from ensemble import Condition  # noqa: E402
from realisation_summary import OptionsMismatch, SummaryStore, finite, summarise  # noqa: E402

M, BOX, V_NORM, GAMMA = 10, 32.0, 27000.0, np.array([0.0, 0.005, 0.01, 0.015])
ALPHA, C_PRE, LAMBDA_F, BETA_SHORTFALL = 1.4, 50.0, 20.0, 0.1
# A straight fiber of three nodes along x at z = 2 (one bond bent by 60 degrees at step 0: two
# marked bonds) and a lone bond, as in test_fiber_fields.py.
LATTICE = np.array([[-4.5, 0.0, 2.0], [-3.5, 0.0, 2.0], [4.5, 0.0, 2.0], [0.0, 3.0, 0.0], [0.0, 4.0, 0.0]])
BENT = LATTICE.copy()
BENT[1] = BENT[0] + [0.5, np.sqrt(3) / 2, 0.0]


def network_modulus(i):
    """The passive modulus of realisation i's network: varies strongly between networks (ropes)."""
    return 0.05 + 0.04 * i


def write_run(path, i, g, sigma, chi, options="", box=BOX, reason=None, f_l=None, stalled=0.0, ropes=None):
    """A complete run file whose G(gamma) is g at every strain (E_FB = V g gamma^2 / 2: the
    gradient rule is exact for a quadratic inside, and at the ends up to gamma_1 / gamma_n), in a
    box of side `box` (H = box - 2, V_norm = H^3, as the program has it); reason: the stages' TAO
    reasons (default: every stage converged); f_l: the linker force at every strain (default: none);
    stalled: an energy every sheared stage ends above its minimum (a stalled relaxation: G at the
    interior strains keeps g, since the central difference cancels it); ropes: the (N_plus,
    N_minus) the program records for its network (default: none recorded)."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    height = box - 2.0
    v_norm = height**3
    with h5py.File(path, "w") as f:
        f.attrs.update({"complete": 1, "realization": i, "seed": 100 + i,
                        "options": f"-box_side {box:g} -network_ks 10.0 -shear_gamma_max 0.015 -output {path} -realizations {M} {options}"})
        net = f.create_group("network")
        net.attrs.update({"N_n": len(LATTICE), "L": box, "H": height, "V_norm": v_norm})
        if ropes:
            net.attrs.update({"N_plus": ropes[0], "N_minus": ropes[1]})
        net["positions"], net["bonds"], net["triplets"] = LATTICE, np.array([[0, 1], [2, 0], [3, 4]]), np.array([[2, 0, 1]])
        net["fixed"] = np.zeros(len(LATTICE), dtype=np.int64)
        net["cavities"] = np.array([[0.0, 0.0, 0.0, 1.0]])
        steps = f.create_group("steps")
        steps["gamma"], steps["E_FB"] = GAMMA, 0.5 * v_norm * g * GAMMA**2 + np.where(GAMMA > 0, stalled, 0.0)
        steps["sigma"] = np.full(len(GAMMA), -sigma)
        steps["chi_L"] = np.array([0.0, chi / 2, chi, chi])
        steps["wall_seconds"] = np.full(len(GAMMA), 9.0)
        steps["reason"] = np.full(len(GAMMA), 4) if reason is None else np.asarray(reason)
        if f_l is not None:
            steps["F_L"] = np.full(len(GAMMA), f_l)
        f["snapshots/steps"] = np.array([0, 3])
        f["snapshots/step_0000/positions"] = BENT
        f["snapshots/step_0003/positions"] = BENT + [0.0, 0.01, 0.0]


def write_ensemble(runs):
    """Fig. 3 (1 x R4.77, three active levels) and Fig. 5 (1, 2, 4, 8 x R3) conditions in which
    every law holds exactly per realisation:
      G_act,i - G_pass,i = C |sigma|^1.4 exp(-lambda chi) with sigma and chi fixed per level
      (solid: chi = 0; fluid: lambda = 20), G_pass,i = network_modulus(i);
      sigma(N x R3)_i = s_i N^(1 - 0.1) (E_sigma(N) = N^-0.1, beta = 0.9), s_i varying."""
    levels = {"1xR4.77": (2e-3, 0.00), "1xR4.77-aim0.1": (3e-3, 0.05), "1xR4.77-aim0.02": (4e-3, 0.10)}
    for i in range(M):
        g_pass = network_modulus(i)
        write_run(f"{runs}/voided-1xR4.77/run-r{i:04d}.h5", i, g_pass * 0.9, 0.0, 0.0)
        for state, lam in (("solid", 0.0), ("fluid", LAMBDA_F)):
            write_run(f"{runs}/{state}-passive-1xR4.77/run-r{i:04d}.h5", i, g_pass, 3e-5, 0.0)
            for tag, (sigma, chi) in levels.items():
                chi = chi if state == "fluid" else 0.0
                write_run(f"{runs}/{state}-active-{tag}/run-r{i:04d}.h5", i, g_pass + C_PRE * sigma**ALPHA * np.exp(-lam * chi), sigma, chi)
            s_i = 1e-3 * (1 + 0.3 * i)
            for n in (1, 2, 4, 8):
                sigma = s_i * n ** (1 - BETA_SHORTFALL)
                write_run(f"{runs}/{state}-passive-{n}xR3/run-r{i:04d}.h5", i, g_pass, 1e-5, 0.0)
                write_run(f"{runs}/{state}-active-{n}xR3/run-r{i:04d}.h5", i, g_pass + C_PRE * sigma**ALPHA, sigma, 0.0,
                          f_l=linker_force(i) if n == 8 else None)


# The sensitivity study (fluid-like 1 x R4.77 at l_aim = 0.02, write_ensemble's "aim0.02" level):
# the paper's cadence shifts G by CADENCE_SHIFT and sigma by -SIGMA_SHIFT in every realisation, and
# two of its realisations end a stage by the iteration cap; the literal FIRE 2.0 moves G by
# +-FIRE_JITTER alternately (mean zero), its passive control not at all, but that control's sheared
# stages stall FIRE_STALL above their minimum energy.
CADENCE_SHIFT, SIGMA_SHIFT, FIRE_JITTER, FIRE_STALL, CAPPED = 0.01, 1e-4, 1e-3, 0.02, (0, 1)
# The finite-size study: R = 6 with |sigma|/phi^(2/3) and G - G_pass AMPLIFIED times the largest
# small-R value at L = 32; at L = 48 the solid-like values, rescaled to L = 32, are half of that,
# the fluid-like ones the same (what a dilute inclusion gives). The voided network at L = 48 has
# MEDIUM_BIG times the modulus of the one at L = 32, in every realisation.
AMPLIFIED, BIG, MEDIUM_BIG = 5.0, 48.0, 0.6
# Fig. S3's toy control: the rigid inclusion adds TOY_RIGID to the network's modulus, the floppy one
# TOY_FLOPPY_G times that; the active linkers add the excess TOY_EXCESS[inclusion] at the prestress
# TOY_SIGMA[inclusion], in every realisation.
TOY_RIGID, TOY_FLOPPY_G = 0.01, 0.98
TOY_EXCESS, TOY_SIGMA = {"rigid": 0.02, "floppy": 0.019}, {"rigid": 0.030, "floppy": 0.031}
# Fig. S14: the slow protocols scale every realisation's G, F_L and sigma of the standard 8 x R3 run.
SLOW = {"solid": {"slow2x": 0.9, "slow4x": 0.8}, "fluid": {"slow2x": 1.0, "slow4x": 1.0}}


def phi(radius, box):
    return 4 / 3 * np.pi * radius**3 / box**3


def rope_count(i):
    """The voided R = 6 networks' (N_plus, N_minus) of realisation i."""
    return (i % 3 + 1, 2)


def rope_floor(n_plus, box):
    """N_plus G_1(0.01) by hand: the central difference of N_plus E_1 over gamma = 0.005, 0.015
    (the rule G is taken from E_FB with), E_1 = K_S/(2n) (H sqrt((1 + gamma)^2 + 1) - H sqrt(2))^2
    with n = H/2 bonds, K_S = 10, over V_norm gamma."""
    height = box - 2.0
    e_1 = [10.0 / height * (height * np.sqrt((1 + g) ** 2 + 1) - height * np.sqrt(2)) ** 2 for g in (0.005, 0.015)]
    return n_plus * (e_1[1] - e_1[0]) / 0.01 / (height**3 * 0.01)


def small_r_largest():
    """The largest small-R |sigma|/phi^(2/3) and G - G_pass (mean over realisations) of write_ensemble."""
    s_mean = np.mean([1e-3 * (1 + 0.3 * i) for i in range(M)])
    sigma = max(s_mean / phi(3, BOX) ** (2 / 3), 2e-3 / phi(4.77, BOX) ** (2 / 3))
    gain = max(np.mean([C_PRE * (1e-3 * (1 + 0.3 * i)) ** ALPHA for i in range(M)]), C_PRE * 2e-3**ALPHA)
    return sigma, gain


def linker_force(i):
    """F_L of realisation i's standard 8 x R3 runs."""
    return 0.1 + 0.01 * i


def write_studies(runs):
    for i in range(M):
        s_i = 1e-3 * (1 + 0.3 * i) * 8 ** (1 - BETA_SHORTFALL)  # write_ensemble's 8 x R3 sigma
        for state in ("solid", "fluid"):
            for tag, k in SLOW[state].items():  # G, F_L and sigma of each realisation scaled by k
                write_run(f"{runs}/{state}-active-8xR3-{tag}/run-r{i:04d}.h5", i, k * (network_modulus(i) + C_PRE * s_i**ALPHA),
                          k * s_i, 0.0, f"-linker_q {1 - 0.01 / int(tag[4])}", f_l=k * linker_force(i))
        g_pass, sigma, chi = network_modulus(i), 4e-3, 0.10
        ours = g_pass + C_PRE * sigma**ALPHA * np.exp(-LAMBDA_F * chi)
        reason = [4, -2, 4, 4] if i in CAPPED else None
        write_run(f"{runs}/{sensitivity.OURS}-reconnect1000/run-r{i:04d}.h5", i, ours + CADENCE_SHIFT, sigma + SIGMA_SHIFT, chi,
                  "-fire_reconnect_interval 1000", reason=reason)
        write_run(f"{runs}/{sensitivity.PASSIVE}-fire2/run-r{i:04d}.h5", i, g_pass, 3e-5, 0.0, "-relax_fire_local_power false",
                  stalled=FIRE_STALL)
        write_run(f"{runs}/{sensitivity.OURS}-fire2/run-r{i:04d}.h5", i, ours + FIRE_JITTER * (-1) ** i, sigma, chi,
                  "-relax_fire_local_power false")
    x_sigma, x_gain = small_r_largest()
    for box, tag in ((BOX, ""), (BIG, "-L48")):
        v_ratio = (box - 2) ** 3 / (BOX - 2) ** 3
        for state in ("solid", "fluid"):
            fall = 0.5 if (state == "solid" and tag) else 1.0  # the rescaled value against L = 32
            sigma = fall * AMPLIFIED * x_sigma / v_ratio * (box / BOX) ** 2 * phi(6, box) ** (2 / 3)
            gain = fall * AMPLIFIED * x_gain / v_ratio
            for i in range(M):
                g_pass = network_modulus(i)
                write_run(f"{runs}/{state}-passive-1xR6{tag}/run-r{i:04d}.h5", i, g_pass, 1e-5, 0.0, box=box)
                write_run(f"{runs}/{state}-active-1xR6{tag}/run-r{i:04d}.h5", i, g_pass + gain, sigma, 0.0, box=box)
        for i in range(M):
            write_run(f"{runs}/voided-1xR6{tag}/run-r{i:04d}.h5", i, 0.9 * network_modulus(i) * (MEDIUM_BIG if tag else 1.0), 0.0, 0.0, box=box,
                      ropes=rope_count(i))
    for i in range(M):  # the intact network: the passive controls' modulus
        write_run(f"{runs}/intact/run-r{i:04d}.h5", i, network_modulus(i), 0.0, 0.0)
    for i in range(M):
        for inclusion in laws.TOY_INCLUSIONS:
            g_nonc = toy_noncontractile(i, inclusion)
            write_run(f"{runs}/toy-{inclusion}-noncontractile/run-r{i:04d}.h5", i, g_nonc, 0.0, 0.0, f"-inclusion_type {inclusion}")
            write_run(f"{runs}/toy-{inclusion}-active/run-r{i:04d}.h5", i, g_nonc + TOY_EXCESS[inclusion], TOY_SIGMA[inclusion], 0.0,
                      f"-inclusion_type {inclusion} -linker_active true")


def toy_noncontractile(i, inclusion):
    """G of realisation i's toy inclusion with noncontractile linkers."""
    rigid = network_modulus(i) + TOY_RIGID
    return rigid * (TOY_FLOPPY_G if inclusion == "floppy" else 1.0)


def by_law(rows):
    return {r["law"]: r for r in rows}


class Pipeline(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp()
        cls.runs, cls.out = os.path.join(cls.dir, "runs"), os.path.join(cls.dir, "figures")
        write_ensemble(cls.runs)
        write_studies(cls.runs)
        cls.store = SummaryStore(os.path.join(cls.out, "realisations"))
        names = sorted(os.listdir(cls.runs))
        cls.conditions = {n: Condition.load(n, cls.store, cls.runs) for n in names}
        cls.laws = by_law(laws.evaluate(cls.conditions))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir)

    def assertExact(self, row, value, places=9):
        self.assertEqual(row["status"], "measured", row["verdict"])
        self.assertAlmostEqual(row["estimate"], value, places=places)
        for end in row["ci"]:  # every resample keeps the pairs, so every resample gives the law itself
            self.assertAlmostEqual(end, value, places=places)

    def test_alpha_and_c_pre_of_exact_paired_gains(self):
        # G_pass varies fivefold between networks; only paired differences give an exact law.
        self.assertExact(self.laws["α, prestress (Fig. 3)"], ALPHA)
        self.assertAlmostEqual(self.laws["C_pre, prestress (Fig. 3)"]["estimate"] / C_PRE, 1.0, places=9)
        self.assertExact(self.laws["α, number (Fig. 5)"], ALPHA)
        self.assertIn("resolved: the interval excludes 1", self.laws["α, prestress (Fig. 3)"]["verdict"])
        self.assertIn("consistent with the paper's 1.4", self.laws["α, prestress (Fig. 3)"]["verdict"])

    def test_additivity_ratio_and_beta(self):
        for n in (2, 4, 8):
            self.assertExact(self.laws[f"E_σ({n}) (solid)"], n ** -BETA_SHORTFALL)
        self.assertExact(self.laws["β (fluid), |σ| ∝ φ^β"], 1 - BETA_SHORTFALL)

    def test_turnover_fit(self):
        self.assertExact(self.laws["λ_f, α = 1.4"], LAMBDA_F, places=6)
        self.assertExact(self.laws["λ_f, α ours (Fig. 3)"], LAMBDA_F, places=6)  # our alpha is 1.4 here
        # chi_L = 0 at every solid-like level: one distinct point for two parameters.
        self.assertTrue(self.laws["λ_s, α = 1.4"]["status"].startswith("not enough points"))

    def test_peak_at_the_intermediate_activity(self):
        # write_ensemble's levels: sigma 2, 3, 4 (x 1e-3), chi 0, 0.05, 0.1 (fluid-like, lambda_f = 20;
        # solid-like chi = 0): the solid-like gain rises with |sigma|, the fluid-like one falls.
        gain = {state: [C_PRE * s**ALPHA * np.exp(-lam * chi) for s, chi in ((2e-3, 0.0), (3e-3, 0.05), (4e-3, 0.10))]
                for state, lam in (("solid", 0.0), ("fluid", LAMBDA_F))}
        for state, (low, middle, high) in gain.items():
            row = self.laws[f"ΔG(intermediate) − max(ΔG(low), ΔG(high)) ({state})"]
            self.assertExact(row, middle - max(low, high))
            self.assertIn("no peak at the intermediate activity", row["verdict"])

    def test_slow_contraction_ratios(self):
        for state, factors in SLOW.items():
            for tag, k in factors.items():
                for label in ("G(0.01)", "F_L(0.01)", "|σ(0)|"):
                    row = self.laws[f"{label} {tag[4:]} slow / 1× ({state}, 8 × R3)"]
                    self.assertExact(row, k)
                    self.assertIn("lower" if k < 1 else "not resolved: the interval includes 1", row["verdict"])

    def test_stages_not_ended_by_the_criterion_are_named(self):
        self.assertEqual(self.conditions[f"{sensitivity.OURS}-reconnect1000"].unconverged(), list(CAPPED))
        self.assertEqual(self.conditions[sensitivity.OURS].unconverged(), [])

    def test_ratio_of_means_and_missing_conditions(self):
        expected = np.mean([network_modulus(i) + C_PRE * (1e-3 * (1 + 0.3 * i) * 8**0.9) ** ALPHA for i in range(M)]) / \
            np.mean([network_modulus(i) + C_PRE * (1e-3 * (1 + 0.3 * i)) ** ALPHA for i in range(M)])
        self.assertAlmostEqual(self.laws["G(0.01) 8 × R3 / 1 × R3 (solid)"]["estimate"], expected, places=12)
        self.assertTrue(self.laws["α, radius (Fig. 4)"]["status"].startswith("not measured"))

    def test_r6_against_the_intact_network_and_between_states(self):
        # write_studies: at L = 32 both states' R = 6 gains are AMPLIFIED x the largest small-R gain.
        gain = AMPLIFIED * small_r_largest()[1]
        expected = np.mean([network_modulus(i) + gain for i in range(M)]) / np.mean([network_modulus(i) for i in range(M)])
        for state, paper_says in (("solid", "pronounced stiffening"), ("fluid", "close to the intact network")):
            row = self.laws[f"G(0.01) R = 6 / intact ({state})"]
            self.assertAlmostEqual(row["estimate"], expected, places=12)
            self.assertIn("resolved: the interval excludes 1", row["verdict"])
            self.assertTrue(row["verdict"].endswith(f"(paper: {paper_says})"), row["verdict"])
        self.assertExact(self.laws["G(0.01) R = 6, solid / fluid"], 1.0)
        self.assertTrue(self.laws["G(0.01) 8 × R3 / 1 × R3 (fluid)"]["verdict"].endswith("(paper: a weak, non-monotonic dependence on N_s)"))

    def test_toy_control_floppy_against_rigid(self):
        self.assertExact(self.laws["G(0.01) floppy / rigid, noncontractile (toy)"], TOY_FLOPPY_G)
        self.assertExact(self.laws["(G_act − G_nonc)(0.01) floppy / rigid (toy)"], TOY_EXCESS["floppy"] / TOY_EXCESS["rigid"])
        row = self.laws["|σ(0)| floppy / rigid, active (toy)"]
        self.assertExact(row, TOY_SIGMA["floppy"] / TOY_SIGMA["rigid"])
        self.assertTrue(row["verdict"].endswith("(paper: closely matched prestress)"), row["verdict"])
        for inclusion in laws.TOY_INCLUSIONS:
            nonc = np.mean([toy_noncontractile(i, inclusion) for i in range(M)])
            row = self.laws[f"G(0.01) active / noncontractile ({inclusion} toy)"]
            self.assertAlmostEqual(row["estimate"], (nonc + TOY_EXCESS[inclusion]) / nonc, places=12)
            self.assertIn("resolved: the interval excludes 1", row["verdict"])

    def test_bootstrap_interval_of_a_spread_covers_it(self):
        paired = laws.Paired(self.conditions, ["solid-active-1xR3"])
        _, ci, failed = paired.bootstrap(lambda mean: mean("solid-active-1xR3", "sigma"))
        sigma = np.abs(self.conditions["solid-active-1xR3"].sigma0())
        self.assertEqual(failed, 0.0)
        self.assertTrue(sigma.min() < ci[0][0] < sigma.mean() < ci[1][0] < sigma.max())

    def test_too_few_realisations_are_not_read(self):
        few = {n: Condition(n, dict(list(self.store.load(n).items())[:2])) for n in self.conditions}
        row = by_law(laws.evaluate(few))["α, prestress (Fig. 3)"]
        self.assertIn("too small", row["verdict"])
        self.assertTrue(row["verdict"].startswith("not resolved"))

    def test_sensitivity_paired_differences(self):
        rows = {(r["variant"].split(" (")[0], r["selection"]): r for r in sensitivity.evaluate(self.conditions)}
        every, ended = sensitivity.SELECTIONS
        cadence = rows["paper's cadence", every]
        self.assertEqual(cadence["M"], M)
        for q, shift in (("G", CADENCE_SHIFT), ("sigma0", -SIGMA_SHIFT), ("gain", CADENCE_SHIFT)):
            d = cadence["difference"][q]
            for v in [d["estimate"]] + d["ci"]:  # every resample keeps the pairs: the shift itself
                self.assertAlmostEqual(v, shift, places=12)
        self.assertTrue(cadence["verdict"].startswith("changes the fluid-like phenomenology (G − G_pass and σ(0) moved)"), cadence["verdict"])
        solid_gain = C_PRE * 4e-3**ALPHA
        self.assertAlmostEqual(cadence["fluid_over_solid"]["estimate"], np.exp(-LAMBDA_F * 0.1) + CADENCE_SHIFT / solid_gain, places=9)
        self.assertEqual(rows["paper's cadence", ended]["M"], M - len(CAPPED))  # the capped realisations are left out
        self.assertAlmostEqual(rows["paper's cadence", ended]["difference"]["gain"]["estimate"], CADENCE_SHIFT, places=12)
        fire = rows["literal FIRE 2.0", every]
        self.assertAlmostEqual(fire["difference"]["gain"]["estimate"], 0.0, places=12)
        lo, hi = fire["difference"]["gain"]["ci"]
        self.assertTrue(lo < 0 < hi)
        self.assertTrue(fire["verdict"].startswith("does not resolvably change"), fire["verdict"])
        # The stalled passive control: its E_FB(gamma_m) is FIRE_STALL above ours in every realisation.
        for v in [fire["difference"]["E_pass"]["estimate"]] + fire["difference"]["E_pass"]["ci"]:
            self.assertAlmostEqual(v, FIRE_STALL, places=12)
        self.assertIn("its passive control ends at a higher fiber energy than ours on the same networks", fire["verdict"])
        self.assertNotIn("E_pass", cadence["difference"])  # its passive control is ours: nothing to compare
        self.assertNotIn("passive control ends", cadence["verdict"])
        self.assertTrue(rows["ours", every]["verdict"].startswith("the reference; its G − G_pass is 0.135 [0.135, 0.135] of the solid-like one (below 1)"))

    def test_finite_size_trends(self):
        study = finite_size.evaluate(self.conditions)
        x_sigma, x_gain = small_r_largest()
        for state, fall in (("solid", 0.5), ("fluid", 1.0)):
            ref, big = study[state]["rows"]
            self.assertEqual((ref["box"], big["box"], big["height"], big["v_norm"]), (BOX, BIG, BIG - 2, (BIG - 2) ** 3))
            self.assertAlmostEqual(ref["values"]["sigma"]["literal"] / (AMPLIFIED * x_sigma), 1.0, places=9)
            self.assertAlmostEqual(ref["values"]["gain"]["rescaled"] / (AMPLIFIED * x_gain), 1.0, places=9)
            for q in finite_size.QUANTITIES:
                self.assertAlmostEqual(big["values"][q]["rescaled"] / ref["values"][q]["rescaled"], fall, places=9)
                t = big["trend"][q]
                for v in [t["ratio"]] + t["ci"]:
                    self.assertAlmostEqual(v, fall, places=9)
                expected = "falls back towards them" if fall < 1 else "does not resolvably move towards them"
                self.assertTrue(t["verdict"].endswith(expected), t["verdict"])
            self.assertAlmostEqual(study[state]["small_r"]["sigma"][1], x_sigma, places=9)
            self.assertNotIn("medium", ref)
            # the boxes' networks differ, so their ensembles are resampled each on its own: the
            # interval is wide, but it excludes 1 here
            lo, hi = big["medium"]["ci"]
            self.assertAlmostEqual(big["medium"]["ratio"], MEDIUM_BIG, places=9)
            self.assertTrue(lo < MEDIUM_BIG < hi < 1, big["medium"])
            self.assertIn("the medium itself changes with the box", big["medium"]["verdict"])
            # (G - G_pass)/G_void: the excess over the same box's voided network (0.9 network_modulus,
            # times MEDIUM_BIG at L = 48), as it is
            g_void = 0.9 * np.mean([network_modulus(i) for i in range(M)])
            v_ratio = ((BIG - 2) / (BOX - 2)) ** 3
            self.assertAlmostEqual(ref["relative"]["estimate"], AMPLIFIED * x_gain / g_void, places=9)
            self.assertAlmostEqual(big["relative"]["estimate"], fall * AMPLIFIED * x_gain / (v_ratio * MEDIUM_BIG * g_void), places=9)
            self.assertAlmostEqual(big["relative_trend"]["ratio"], fall / (v_ratio * MEDIUM_BIG), places=9)
            # the voided networks' ropes: N_+ and G_void over their floor, a ratio of means
            for row, box, medium in ((ref, BOX, 1.0), (big, BIG, MEDIUM_BIG)):
                ropes = row["ropes"]
                self.assertEqual((ropes["box"], ropes["M"]), (box, M))
                self.assertAlmostEqual(ropes["N_plus"][0], np.mean([rope_count(i)[0] for i in range(M)]), places=12)
                floor = np.mean([rope_floor(rope_count(i)[0], box) for i in range(M)])
                self.assertAlmostEqual(ropes["floor"] / floor, 1.0, places=9)
                self.assertAlmostEqual(ropes["over_floor"], medium * g_void / floor, places=9)
        # the medium needs only the voided controls: read while the box's composites are not summarised
        voided_only = {n: c for n, c in self.conditions.items() if not n.endswith("xR6-L48") or n.startswith("voided")}
        waiting = finite_size.evaluate(voided_only)["solid"]["rows"][1]
        self.assertTrue(waiting["status"].startswith("not measured"), waiting["status"])
        self.assertEqual((waiting["medium"]["box"], waiting["medium"]["ratio"]), (BIG, study["solid"]["rows"][1]["medium"]["ratio"]))
        # the literal |sigma|/phi^(2/3) falls with the box alone: L^2 / V_norm
        fluid = study["fluid"]["rows"]
        self.assertAlmostEqual(fluid[1]["values"]["sigma"]["literal"] / fluid[0]["values"]["sigma"]["literal"],
                               (BIG / BOX) ** 2 * ((BOX - 2) / (BIG - 2)) ** 3, places=9)

    def test_a_shared_pretreatment_is_counted_once(self):
        timers = {"setup_seconds": 2.0, "step_seconds": 40.0, "sweep_seconds": 1.5}
        own = {}
        for name, options in (("passive", ""), ("active", "-pretreated_from elsewhere/run.h5")):
            path = os.path.join(self.dir, "timers", name, "run-r0000.h5")
            write_run(path, 0, 0.1, 1e-3, 0.0, options=options)
            with h5py.File(path, "a") as f:
                f.create_group("pretreatment").attrs.update(timers | ({"setup_seconds": 0.25} if options else {}))
            own[name] = summarise(path)["pretreatment_seconds"]
        self.assertEqual(own, {"passive": 43.5, "active": 0.25})

    def test_the_builds_and_cpu_time_of_each_run_reach_the_condition(self):
        store = SummaryStore(os.path.join(self.dir, "builds", "store"))
        # None: a file from before run files recorded builds and CPU time
        for i, (builds, cpu) in enumerate((("abc123", 100.0), ("abc123,def456", 50.0), (None, None))):
            path = os.path.join(self.dir, "builds", "runs", "solid-active-1xR3", f"run-r{i:04d}.h5")
            write_run(path, i, 0.1, 1e-3, 0.0)
            if builds:
                with h5py.File(path, "a") as f:
                    f.attrs["builds"] = np.bytes_(builds)  # as the program writes it: a fixed-length string
                    f.attrs["cpu_seconds"] = cpu
            store.put(summarise(path))
        condition = Condition("solid-active-1xR3", store.load("solid-active-1xR3"))
        self.assertEqual([r.get("builds") for r in condition.realisations], ["abc123", "abc123,def456", "unrecorded"])
        self.assertEqual(condition.builds(), ["abc123", "def456", "unrecorded"])
        # the two CPU times, and the third run's wall time: its four steps of 9 s (write_run)
        self.assertEqual(condition.core_seconds(), (100.0 + 50.0 + 4 * 9.0, 1))

    def test_the_issue_ensemble_size_of_each_study(self):
        names = ["fluid-active-1xR4.77-aim0.02", "voided-8xR3", "solid-passive-1xR6-L48", "toy-rigid-active",
                 "fluid-active-8xR3-slow4x", f"{sensitivity.OURS}-fire2", "intact"]
        self.assertEqual([report.target_m(n) for n in names], [30, 16, 8, 8, 8, 8, None])

    def test_a_larger_box_with_any_summary_expects_all_five_conditions(self):
        present = ["voided-1xR6-L64", "solid-passive-1xR6-L64"] + finite_size.box_conditions("L48")
        head = "Not summarised at all: "
        line = next(line for line in report.small_m_section({n: [0] * 8 for n in present}, {}) if line.startswith(head))
        missing = line[len(head):].rstrip(".").split(", ")
        for name in ("solid-active-1xR6-L64", "fluid-active-1xR6-L64", "fluid-passive-1xR6-L64"):
            self.assertIn(name, missing)
        self.assertFalse(set(present) & set(missing))

    def test_an_interval_end_never_prints_as_the_alternative_it_excludes(self):
        self.assertEqual([interval_text.bound(v, 1.0) for v in (1.0004, 0.99996, 1.4, 1.0)], ["1.0004", "0.99996", "1.4", "1"])
        self.assertEqual(interval_text.with_ci(1.16, [1.0031, 1.42], 8, 1.0), "1.16 [1.003, 1.42]")
        self.assertEqual(interval_text.with_ci(1.16, [1.0031, 1.42], 7, 1.0), "1.16 (no interval)")
        self.assertEqual([interval_text.side(ci, 1.0) for ci in ([0.5, 0.99], [0.99, 1.01], [1.0004, 2.0])], [-1, 0, 1])

    def test_summary_of_other_options_is_refused(self):
        path = os.path.join(self.dir, "other", "solid-active-1xR3", "run-r0000.h5")
        write_run(path, 0, 0.1, 1e-3, 0.0, options="-network_p 0.80")
        with self.assertRaises(OptionsMismatch):
            self.store.put(summarise(path))

    def test_the_finite_size_figure_draws_what_the_report_reads(self):
        # the job's own conditions (R = 6) and, drawn with them, Fig. 4's small-R ones (--also)
        own = [n for n in self.conditions if "xR6" in n]
        small = [n for n in self.conditions if any(n.endswith("-" + g) for g in finite_size.SMALL)]
        cmd = [sys.executable, os.path.join(top, "analysis", "figures.py"), "finite-size-R6", "--store", self.store.root,
               "--out", self.out, "--conditions", *own, "--also", *small, "not-a-condition"]
        subprocess.run(cmd, check=True, capture_output=True)
        with open(os.path.join(self.out, "finite-size-R6.json")) as f:
            drawn = json.load(f)["numbers"]["study"]
        expected = json.loads(json.dumps(finite(finite_size.evaluate(self.conditions))))
        self.assertEqual(drawn, expected)
        self.assertIsNotNone(drawn["solid"]["small_r"])

    def test_the_report_and_figures_are_the_same_without_the_run_files(self):
        def redraw(runs):
            out = {}
            jobs = {"fig3-single-spheroid": lambda n: "R4.77" in n and not n.endswith(("-reconnect1000", "-fire2")),
                    "fig5-multiple": lambda n: "xR3" in n and "slow" not in n, "sensitivity-fluid-protocol": lambda n: n in sensitivity.CONDITIONS,
                    "finite-size-R6": lambda n: "xR6" in n, "figS14-linker-contraction": lambda n: "active-8xR3" in n}
            for job, wanted in jobs.items():
                names = [n for n in self.conditions if wanted(n)]
                cmd = [sys.executable, os.path.join(top, "analysis", "figures.py"), job, "--store", self.store.root,
                       "--out", self.out, "--conditions", *names] + (["--runs", runs] if runs else [])
                subprocess.run(cmd, check=True, capture_output=True)
                with open(os.path.join(self.out, f"{job}.json")) as f:
                    out[job] = json.load(f)["numbers"]
            report = os.path.join(self.dir, "report.md")
            subprocess.run([sys.executable, os.path.join(top, "analysis", "report.py"), self.out, report], check=True, capture_output=True)
            with open(os.path.join(self.out, "laws.json")) as f:
                out["laws.json"] = json.load(f)
            with open(report) as f:
                return out, f.read()

        with_runs = redraw(self.runs)
        moved = self.runs + "-gone"
        os.rename(self.runs, moved)
        try:
            without = redraw(None)
        finally:
            os.rename(moved, self.runs)
        self.assertEqual(with_runs, without)
        self.assertIn("| α, prestress (Fig. 3) | 1.4 [1.4, 1.4] |", without[1])
        self.assertRegex(without[1], r"\| fluid-active-1xR4.77-aim0.02-reconnect1000 \|[^\n]* \| realisation\(s\) 0, 1 \|")
        self.assertRegex(without[1], r"\| solid-active-1xR3 \|[^\n]* \| unrecorded \| 0.100 \(wall\) \|")
        self.assertIn(f"| solid | 48 | 46 | 97336 | {M} |", without[1])
        self.assertIn("- paper's cadence (reconnections every 1000 FIRE iterations), every realisation: changes", without[1])
        self.assertEqual(len(without[0]["finite-size-R6"]["study"]["solid"]["rows"]), 2)
        self.assertEqual(without[0]["fig5-multiple"]["scan"]["solid"]["N_s"], [1, 2, 4, 8])
        s14 = {r["law"]: r["estimate"] for r in without[0]["figS14-linker-contraction"]["ratios"]}
        self.assertAlmostEqual(s14["G(0.01) 4x slow / 1× (solid, 8 × R3)"], SLOW["solid"]["slow4x"], places=9)
        self.assertEqual(len(s14), 8)  # G and F_L, two protocols, two states
        numbers = without[0]["laws.json"]  # the report's laws and ensemble sizes, machine-readable
        alpha = next(r for r in numbers["laws"] if r["law"] == "α, prestress (Fig. 3)")
        self.assertAlmostEqual(alpha["estimate"], ALPHA, places=9)
        self.assertEqual(len(numbers["laws"]), len(laws.evaluate(self.conditions)))
        self.assertEqual(numbers["conditions"]["solid-active-1xR3"], {"M": M, "target_M": 16, "builds": ["unrecorded"],
                                                                     "core_hours": M * 4 * 9.0 / 3600, "counted_by_wall": M})


if __name__ == "__main__":
    unittest.main()
