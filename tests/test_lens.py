"""The liquid lens (docs/theory.md section 4.5): flat interfaces, Neumann's law, the exchange
of the two liquids, the exact Jacobian, the coupled solver's soft end, bad input."""

import csv
import math

import numpy as np
import pytest
from pipeline import copy_pipeline, snakemake

from wetsim.cases.case import case_from_mapping
from wetsim.cases.resolution import PRESETS
from wetsim.cases.solver import solve_case, solver_name
from wetsim.cases.validation import ParameterError
from wetsim.kernels.domain import Boundary, domain_integral
from wetsim.kernels.potentials import beta as liquid_solid_ratio
from wetsim.numerics.geometry import direction
from wetsim.physics import wedge
from wetsim.physics.lens import LensProblem
from wetsim.physics.stress import stress_equation

THETA_Y = 0.96
#: gamma_SV > (1 + cos theta_Y)/2 = 0.787 has a Neumann triangle; 1 is the symmetric lens.
TENSIONS = (0.9, 1.5, 3.0)


def value(equation, boundaries, points):
    """The left-hand side of an :class:`wetsim.numerics.assembly.Equation` at ``points``."""
    return equation.constant + sum(c * domain_integral(boundaries[name], points)
                                   for name, c in equation.coefficients)


@pytest.mark.parametrize("tilt", [0.0, 0.7])
@pytest.mark.parametrize("gamma_SV", [0.9, 3.0])
def test_flat_substrate_vapour_and_substrate_liquid_interfaces_are_in_equilibrium(tilt, gamma_SV):
    """(L1) on a flat substrate alone and (L2) on a flat interface between the two liquids
    (two half-planes) vanish at every point of the interface, for any tensions and any
    tilt: their constants are the flat limits (I = 8/3 on a straight boundary, 0 beyond
    the cut-off on the vapour side).  On the flat SL interface both repulsive pressures
    are 8 beta / 3, whatever gamma_SV."""
    along = direction(tilt)
    normal = np.array([-along[1], along[0]])          # from the substrate into the liquid
    points = np.outer([-30.0, -0.3, 0.0, 0.4, 25.0], along)
    substrate = Boundary(np.zeros((1, 2)), along, -along)
    liquid = substrate.complement()
    nothing = Boundary(1e6 * normal[None, :], -along, along)     # no liquid within 1e6 a
    dry = stress_equation(THETA_Y, gamma_SV, wet=False, on="dry", first=0)
    wet = stress_equation(THETA_Y, gamma_SV, wet=True, on="wet", first=1)
    assert np.max(np.abs(value(dry, {"solid": substrate, "liquid": nothing}, points))) < 1e-12
    assert np.max(np.abs(value(wet, {"solid": substrate, "liquid": liquid}, points))) < 1e-12
    beta = liquid_solid_ratio(THETA_Y)
    I_L, I_S = domain_integral(liquid, points), domain_integral(substrate, points)
    p_L = I_L + beta * I_S - 8 / 3
    p_S = gamma_SV * I_S + beta * I_L - 8 / 3 * gamma_SV
    assert np.max(np.abs(p_L - 8 * beta / 3)) < 1e-12
    assert np.max(np.abs(p_S - 8 * beta / 3)) < 1e-12


@pytest.fixture(scope="module")
def lenses():
    """The lens of each tension set on the fast preset."""
    out = {}
    for gamma_SV in (*TENSIONS, 1.0):
        problem = LensProblem(THETA_Y, gamma_SV, PRESETS["fast"])
        out[gamma_SV] = problem, problem.solve()
    return out


@pytest.mark.parametrize("gamma_SV", TENSIONS)
def test_far_field_angles_are_neumanns(lenses, gamma_SV):
    """Thermodynamics fixes the far rays: Neumann's triangle (supplement eq. explicitneumann,
    (W11)), to 1e-3 rad on the fast preset."""
    _, solution = lenses[gamma_SV]
    assert solution.converged
    far = solution.far_angles()
    assert far == pytest.approx(wedge.neumann_angles(THETA_Y, gamma_SV), abs=1e-3)


def test_far_field_angles_converge_to_neumanns_at_second_order():
    """Halving the spacings divides the distance to Neumann's angles by about 4."""
    exact = wedge.neumann_angles(THETA_Y, 3.0)
    errors = []
    for factor in (0.5, 1.0, 2.0):
        solution = LensProblem(THETA_Y, 3.0, PRESETS["default"].refined(factor)).solve()
        assert solution.converged
        errors.append(max(abs(a - b) for a, b in zip(solution.far_angles(), exact)))
    orders = [math.log2(errors[i] / errors[i + 1]) for i in range(2)]
    assert all(1.6 < order < 2.4 for order in orders), (errors, orders)


def test_symmetric_lens_has_a_straight_substrate_liquid_interface(lenses):
    """gamma_SV = gamma: the two liquids are mirror images across the SL interface (A_LL =
    A_SS), so theta_L = theta_S at every scale and the SL interface is straight."""
    problem, solution = lenses[1.0]
    assert solution.far_angles()[0] == pytest.approx(solution.far_angles()[1], abs=1e-9)
    micro = solution.micro_angles()
    assert micro[0] == pytest.approx(micro[1], abs=1e-9)
    wet = solution.angles["wet"]
    assert np.max(np.abs(wet - wet[-1])) < 1e-9
    assert solution.curved_length("wet", problem.steps) == 0.0


@pytest.mark.parametrize("gamma_SV", [1.5, 3.0])
def test_exchanging_the_two_liquids_exchanges_their_angles(gamma_SV):
    """Liquid and substrate exchanged (tensions divided by gamma_SV: gamma' = 1, gamma_SV' =
    1/gamma_SV, theta_Y' the substrate's Young angle on the liquid, cos theta_Y' = (gamma -
    gamma_SL)/gamma_SV): the same equations (D10) <-> (L1), so the angles exchange, far and
    at the line, at any resolution; a rotation (the gauge) does not change them."""
    resolution = PRESETS["default"].refined(0.5)
    theta_Y2 = math.acos((1.0 - (gamma_SV - math.cos(THETA_Y))) / gamma_SV)
    one = LensProblem(THETA_Y, gamma_SV, resolution).solve()
    other = LensProblem(theta_Y2, 1.0 / gamma_SV, resolution).solve()
    assert one.converged and other.converged
    assert one.far_angles() == pytest.approx(other.far_angles()[::-1], abs=1e-9)
    assert one.micro_angles()[:2] == pytest.approx(other.micro_angles()[1::-1], abs=1e-9)


def test_jacobian_is_exact():
    """Against central differences at a curved state (the solution, then perturbed)."""
    problem = LensProblem(THETA_Y, 1.5, PRESETS["default"].refined(0.25))
    z = problem.solve().z
    z = z + 0.01 * np.sin(np.arange(len(z)))
    jacobian = problem.system.jacobian(z)
    step = 1e-6
    numeric = np.empty_like(jacobian)
    for k in range(len(z)):
        plus, minus = z.copy(), z.copy()
        plus[k] += step
        minus[k] -= step
        numeric[:, k] = (problem.system.residual(plus) - problem.system.residual(minus)) / (2 * step)
    assert np.max(np.abs(jacobian - numeric)) < 1e-6 * np.max(np.abs(numeric))


def lens_case(**substrate):
    return {"model": "dft", "theta_Y": THETA_Y, "gamma_SV": 1.0,
            "substrate": {"kind": "liquid", **substrate}, "resolution": "fast"}


def test_coupled_normal_solver_approaches_the_lens_as_softness_grows(lenses):
    """The lens is the normal-transmission solid with sigma_s = 0 (section 4.5): the coupled
    solver's angles approach the lens's as the elastic stress at the scale a, about
    1/softness of the capillary one, vanishes: the angles at a and the angle at the line
    (on the first node's length, where the solid's tip, a/softness long, still bends)."""
    lens = solve_case(case_from_mapping(lens_case()))
    assert lens.converged
    at_a, at_line = [], []
    for softness in (1e3, 1e4):
        coupled = solve_case(case_from_mapping({
            **lens_case(), "substrate": {"kind": "elastic", "softness": softness,
                                         "transmission": "normal"}}))
        assert coupled.converged
        at_a.append(max(abs(coupled.values[k] - lens.values[k]) for k in ("theta_L", "theta_S")))
        at_line.append(abs(coupled.values["theta_micro"] - lens.values["theta_micro"]))
    assert at_a[1] < at_a[0] / 4 and at_a[1] < 5e-3, at_a
    assert at_line[1] < at_line[0] / 4 and at_line[1] < 2e-2, at_line


def test_case_file_values_of_a_lens():
    result = solve_case(case_from_mapping({**lens_case(), "gamma_SV": 3.0}))
    assert result.converged and solver_name(result.case) == "dft_lens"
    values = result.values
    assert (values["theta_L_far"], values["theta_S_far"]) == pytest.approx(
        wedge.neumann_angles(THETA_Y, 3.0), abs=1e-3)
    for name in ("theta_L_far", "theta_S_far", "theta_L", "theta_S"):
        assert 0 < values[f"{name}_error"] < 1e-3
    assert sum(values[f"theta_micro{suffix}"] for suffix in ("", "_substrate", "_vapour")) \
        == pytest.approx(2 * math.pi)
    assert {"lv_x", "wet_z", "dry_x"} <= set(result.profiles)
    assert 0 < values["lv_curved_length"] < 100


def test_analytic_liquid_substrate_gives_neumann():
    result = solve_case(case_from_mapping({**lens_case(), "model": "analytic", "gamma_SV": 1.5}))
    assert (result.values["theta_L"], result.values["theta_S"]) == pytest.approx(
        wedge.neumann_angles(THETA_Y, 1.5), abs=1e-12)


@pytest.mark.parametrize("key, value", [("softness", 10.0), ("h_over_a", 100.0),
                                        ("transmission", "normal"), ("theta_S", 2.5)])
def test_a_liquid_substrate_refuses_elastic_keys(key, value):
    with pytest.raises(ParameterError, match=rf"case\.substrate\.{key}: a liquid substrate"):
        case_from_mapping(lens_case(**{key: value}))


def test_a_liquid_substrate_needs_a_neumann_triangle():
    """gamma_SV = 0.6 < (1 + cos 0.96)/2 = 0.787: gamma > gamma_SV + gamma_SL."""
    with pytest.raises(ParameterError, match=r"case\.gamma_SV = 0\.6 is outside the allowed "
                                             r"range \(0\.786"):
        case_from_mapping({**lens_case(), "gamma_SV": 0.6})


def test_a_lens_has_no_measured_target_error():
    with pytest.raises(ParameterError, match="resolution.target_error"):
        case_from_mapping({**lens_case(), "resolution": {"target_error": 1e-3}})


LENS_CONFIG = {
    "studies": {
        "lens": {"models": ["analytic", "dft"], "theta_Y": [THETA_Y], "gamma_SV": [1.5, 3.0],
                 "resolution": "fast", "substrate": {"kind": "liquid"}},
        "lens_soft_end": {"models": ["dft"], "theta_Y": [THETA_Y], "gamma_SV": [1.5, 3.0],
                          "resolution": "fast",
                          "substrate": {"kind": "elastic", "softness": [1e3, 1e4],
                                        "h_over_a": [1000], "transmission": ["normal"]}},
    },
    "figures": {"lens_profiles": {"studies": ["lens"]}},
    "tables": {"lens_vs_neumann": {"studies": ["lens", "lens_soft_end"]}},
}


def test_the_pipeline_draws_the_lens_and_tabulates_it_against_neumann(tmp_path):
    """The figure and the table of issue 13 from a small lens study: every tension set's far
    angles against Neumann's, the coupled soft end against the lens."""
    work = copy_pipeline(tmp_path, LENS_CONFIG)
    proc = snakemake(work, "--cores", "2", "results/figures/lens_profiles.png",
                     "results/tables/lens_vs_neumann.csv")
    assert proc.returncode == 0, (proc.stdout + proc.stderr)[-3000:]
    assert (work / "results/figures/lens_profiles.png").stat().st_size > 10_000
    caption = (work / "results/figures/lens_profiles.caption.rst").read_text()
    assert "Neumann" in caption and "4 of 4 cases converged" in caption
    with open(work / "results/tables/lens_vs_neumann.csv") as handle:
        rows = list(csv.DictReader(handle))
    assert [float(row["gamma_SV"]) for row in rows] == [1.5, 3.0]
    for row in rows:
        neumann = wedge.neumann_angles(THETA_Y, float(row["gamma_SV"]))
        assert abs(float(row["theta_L_far"]) - neumann[0]) < 1e-3
        assert abs(float(row["theta_S_far"]) - neumann[1]) < 1e-3
        assert float(row["coupled_softness"]) == 1e4
        assert abs(float(row["coupled_delta_theta_S"])) < 3e-3
        assert row["coupled_distances"].startswith("1000: ")


def test_the_pipeline_refuses_a_softness_on_a_liquid_substrate(tmp_path):
    bad = {**LENS_CONFIG, "studies": {"lens": {
        **LENS_CONFIG["studies"]["lens"], "substrate": {"kind": "liquid", "softness": [10]}}},
        "tables": {}}
    work = copy_pipeline(tmp_path, bad)
    proc = snakemake(work, "--cores", "2", "--dry-run")
    assert proc.returncode != 0
    assert "substrate.softness: a liquid substrate has no softness" in proc.stdout + proc.stderr
    assert not (work / "results").exists()
