"""Solid nodes that follow the solved surface (docs/theory.md section 7.2.3, (M3e)): the
rule of the nodes' spacing is measured along the deformed surface, where the DFT stress
needs the solid resolved, rather than in the material coordinate."""

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.special import erf

from wetsim.cases import solver
from wetsim.cases.case import case_from_mapping
from wetsim.cases.resolution import DFT_MAX_SPACING, PRESETS
from wetsim.numerics.continuation import solve_with_continuation
from wetsim.physics.elastic import ElasticProblem, contact_angles

DEFAULT = PRESETS["default"]


def straight_faces(slopes, extent):
    """``along`` of a surface whose faces are straight lines of the given slopes: the
    arclength from the line is the material distance times sqrt(1 + slope^2)."""
    d = np.linspace(0.0, extent, 20001)
    return {face: (d, d * math.hypot(1.0, slope)) for face, slope in slopes.items()}


@pytest.mark.parametrize("slope", [0.0, 0.5, 3.0, 9.0])
def test_on_a_straight_face_the_rule_holds_along_it(slope):
    """On a straight face of slope k the rule's arclengths are the material distances times
    sqrt(1 + k^2): the nodes are the material rule's for an extent, a DFT region and a tip
    all sqrt(1 + k^2) times longer, shrunk back by that factor."""
    stretch = math.hypot(1.0, slope)
    extent, softness = 3000.0, 1e4
    along = straight_faces({"dry": slope}, extent)["dry"]
    nodes = DEFAULT.solid_arclengths(extent, DEFAULT.dft_extent, softness, along=along)
    rule = DEFAULT.solid_arclengths(extent * stretch, DEFAULT.dft_extent * stretch, softness)
    assert len(nodes) == len(rule)
    np.testing.assert_allclose(nodes * stretch, rule, rtol=1e-9, atol=1e-12)
    assert nodes[-1] == extent
    # the DFT region's segments are at most a/4 long along the face, not in x
    inside = nodes[1:] <= DEFAULT.dft_extent
    assert (np.diff(nodes)[inside] * stretch <= DFT_MAX_SPACING * (1 + 1e-9)).all()


def steep_ridge(problem, height=700.0, flank=8.0, at=4.0, width=3.0):
    """A displacement whose wet flank falls at a slope of up to ``flank`` about ``at`` (a),
    within the DFT region, and is flat elsewhere (the shape of the vectorial ridge at
    softness 1e4, docs/theory.md 7.2.3): ``u_z' = -flank exp(-((x - at)/width)^2)``."""
    x = np.clip(problem.x, 0.0, None)
    u = np.zeros((problem.n_solid, 2))
    u[:, 1] = height - 0.5 * flank * width * math.sqrt(math.pi) * (
        erf((x - at) / width) + erf(at / width))
    return u


def test_followed_nodes_resolve_the_dft_along_a_steep_flank():
    """On the material nodes a flank of slope 8 leaves segments of 2 a along the surface
    inside the DFT region; placed along it (M3e), none is longer than a/4 there, and the
    nodes then follow the surface (solver._follows) where the material ones did not."""
    material = ElasticProblem.wedge(0.96, 1.0, 1e4, 1000.0, DEFAULT, transmission="vectorial")
    u = steep_ridge(material)
    along = material.surface_arclengths(u)

    def longest_dft_segment(problem, u):
        P = problem.surface(u)
        lengths = np.hypot(*np.diff(P, axis=0).T)
        inside = np.abs(problem.x[1:]) <= DEFAULT.dft_extent
        return lengths[inside].max()

    followed = ElasticProblem.wedge(0.96, 1.0, 1e4, 1000.0, DEFAULT, transmission="vectorial",
                                    along=along)
    u_followed = np.column_stack([np.interp(followed.x, material.x, u[:, k]) for k in range(2)])
    assert longest_dft_segment(material, u) > 1.5
    assert longest_dft_segment(followed, u_followed) <= DFT_MAX_SPACING * (1 + 1e-6)
    assert not solver._follows(material.x, followed.x, along)
    assert solver._follows(followed.x, followed.x, followed.surface_arclengths(u_followed))
    assert followed.n_solid > material.n_solid


SMALL = {"preset": "default", "extent": 100.0, "tolerance": 1e-10}


def small_case(softness):
    return case_from_mapping({
        "model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0, "resolution": SMALL,
        "substrate": {"kind": "elastic", "softness": softness, "h_over_a": 30.0,
                      "transmission": "normal"}})


def test_a_nearly_flat_solid_keeps_its_material_nodes():
    """Where the surface hardly tilts the material nodes already follow it: no re-gridding,
    the case's angle is the material nodes' solve."""
    case = small_case(0.1)
    result = solver.solve_case(case)
    assert result.status == "converged" and result.values["solid_regrids"] == 0
    problem = ElasticProblem.wedge(0.96, 1.0, 0.1, 30.0, case.resolution)
    direct = solve_with_continuation(problem, 0.1)
    assert result.values["theta_L"] == pytest.approx(contact_angles(problem, direct, 1.0)[0],
                                                     abs=1e-12)


def test_followed_nodes_agree_with_the_material_ones_within_the_error_bar():
    """At softness 1000 (normal transmission, slopes up to about 1) the followed nodes give
    the material nodes' angles to within the case's own error estimates: a second method."""
    case = small_case(1e3)
    result = solver.solve_case(case)
    assert result.status == "converged" and result.values["solid_regrids"] >= 1
    problem = ElasticProblem.wedge(0.96, 1.0, 1e3, 30.0, replace(case.resolution))
    material = contact_angles(problem, solve_with_continuation(problem, 1e3), 1.0)
    for name, value in zip(("theta_L", "theta_S"), material[:2]):
        assert abs(result.values[name] - value) <= 3 * result.values[f"{name}_error"], name
