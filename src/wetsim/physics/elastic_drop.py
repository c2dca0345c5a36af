"""A finite two-dimensional drop on the elastic layer (docs/theory.md section 4.6).

The elastic problem (:class:`wetsim.physics.elastic.ElasticProblem`) with the drop's
cap (:class:`wetsim.physics.drop.DropProblem`) as its liquid, hung from the deformed
line, and a solid mirror-symmetric about the drop's axis
(:class:`wetsim.physics.elastic.ElasticSolid` with ``symmetric``), whose nodes run from
the axis (node 0) out and whose load is folded about the axis; normal transmission, the
surface as heights.  The unknowns are the cap's (:meth:`DropProblem.split`), then the
displacement; the residual (P1)-(P3), then ``u / softness - G t`` with the Laplace
pressure pushing on the wet surface.  :mod:`wetsim.numerics.continuation` follows it in
softness from the rigid drop.
"""

import numpy as np

from wetsim.kernels.layer import node_weights
from wetsim.numerics import geometry
from wetsim.numerics.assembly import Domain, InterfaceSystem, Piece
from wetsim.physics.corner import effective_tensions
from wetsim.physics.drop import DropProblem, DropSolution
from wetsim.physics.elastic import ElasticProblem, ElasticSolid, solid_reach

#: The elastic solid under a drop: the DFT stress within at least FORCE_WINDOW of each
#: line, on nodes at the resolution's spacing at the line out to SOLID_CORE, with the
#: vertex deficit (D16) taken out (docs/theory.md section 4.6).  The continuum (D14)
#: leaves out the far field of the solid's corner at the line: with the window at 6, 12
#: and 24 a the net force on the solid is -1.2e-3, -1.8e-4 and 7e-5 gamma at softness 1,
#: 1.2e-3 and 1.9e-4 at 1e3 (R = 100 a, default preset).  Within SOLID_CORE the stress
#: varies on the scale a, and trapezoids on graded nodes miss 7e-4 gamma per line.
FORCE_WINDOW = 24.0
SOLID_CORE = 3.0


class CapLiquid:
    """The liquid of a drop on the layer: the cap of :class:`DropProblem` (its unknowns:
    segment directions, length, Laplace pressure) hung from the deformed line, declared
    with the solid's faces (:mod:`wetsim.numerics.assembly`: the points are the solid
    nodes, then the cap's); the liquid's potential ``I_L = I_W - I_S`` through the domain
    ``inside`` below the outer surface and the solid's domain."""

    wet_pressure = True             # the Laplace pressure pushes on the wet face

    def __init__(self, drop, solid):
        self.drop = drop
        self.half_width = drop.half_width
        n, ns, c = len(drop.cap.steps), solid.n_solid, solid.c
        self.n_unknowns = drop.n_unknowns
        self.cap_points = ns + np.arange(n)
        self.c = c
        self.system = InterfaceSystem(
            None, {}, {},
            (Domain("inside", chain=(Piece("dry", reverse=True), Piece("cap"),
                                     Piece("cap", reverse=True, mirror=True),
                                     Piece("dry", mirror=True))),
             Domain("solid", chain=(Piece("dry", reverse=True), Piece("wet"),
                                    Piece("wet", reverse=True, mirror=True),
                                    Piece("dry", mirror=True)))),
            (), driven={"wet": c, "dry": ns - 1 - c, "cap": n},
            layout={"origin": c, "wet": np.arange(c - 1, -1, -1), "dry": np.arange(c + 1, ns),
                    "cap": self.cap_points, "n_points": ns + n}, axis=-drop.half_width)
        # I_L = I_W - I_S in the stress (D13)
        self.coefficients = {"inside": solid.c_L, "solid": solid.c_S - solid.c_L}

    def equilibrium(self, cap_z, local, c):
        """``(cap, boundaries, r, dp)``: the cap's nodes from the line (node ``c``) of the
        surface ``local`` (both in the line's frame), the domains, (P1)-(P3) and the
        Laplace pressure."""
        angles, length, dp = self.drop.split(cap_z)
        cap = self.drop.cap.nodes(local[c], angles, length)
        lines = {"wet": (local[c::-1], None), "dry": (local[c:], np.array([1.0, 0.0])),
                 "cap": (cap, None)}
        boundaries = self.system.boundaries(lines)
        return cap, boundaries, self.drop.cap_rows(cap, dp, boundaries), dp

    def rows(self, problem, f):
        """(P1)-(P3) differentiated with respect to every point
        (:meth:`DropProblem.cap_point_rows`); no ray."""
        points = np.concatenate([[self.c], self.cap_points])
        rows_x, rows_z = self.drop.cap_point_rows(self.system, f.boundaries, f.interface,
                                                  points)
        return rows_x, rows_z, {}

    def columns(self, problem, f, rows_x, rows_z, ray_interface, ray_sigma):
        """The columns of the cap's unknowns (:meth:`DropProblem.cap_columns`) and of its
        Laplace pressure ``dp R``: 1/R in (P1)-(P2); on the wet surface sigma += dp."""
        columns = np.zeros((len(rows_x), self.n_unknowns))
        columns[:, :-1] = self.drop.cap_columns(f.angles, f.interface, rows_x, rows_z,
                                                self.cap_points, self.c)
        columns[:self.n_unknowns - 1, -1] = 1.0 / self.half_width
        columns[self.n_unknowns:, -1] = problem.elastic_rows(
            f, problem.solid.wet / self.half_width)
        return columns

    def rigid_start(self, problem):
        """The rigid drop (:class:`DropProblem` at this resolution)."""
        return self.drop.solve().z

    def sampled(self, other, cap_z):
        """The cap of ``other`` (another resolution) resampled (:meth:`DropProblem.sampled`)."""
        return self.drop.sampled(other.drop, cap_z)


def elastic_drop(theta_Y, gamma_SV, half_width, softness, h_over_a, resolution, along=None):
    """The :class:`~wetsim.physics.elastic.ElasticProblem` of a drop of half-width ``R``:
    solid nodes from the axis, graded from the line on both sides (at the line's spacing
    out to SOLID_CORE, the DFT within FORCE_WINDOW, the vertex deficit taken out), the
    cap of :class:`DropProblem` as its liquid.  ``along``: the nodes follow the rule along
    this deformed surface (docs/theory.md (M3e), as for the wedge)."""
    drop = DropProblem(theta_Y, gamma_SV, half_width, resolution)
    extent = resolution.solid_extent(h_over_a, load_width=half_width)
    reach = solid_reach(extent, h_over_a, softness,
                        effective_tensions(theta_Y, gamma_SV, "normal"))
    dft_extent = max(resolution.dft_extent, FORCE_WINDOW)
    core = max(resolution.core, SOLID_CORE)
    wet, dry = (resolution.solid_arclengths(end, dft_extent, softness, core,
                                            along=along and along[face])
                for face, end in (("wet", half_width), ("dry", reach)))
    solid = ElasticSolid(np.concatenate([-wet[::-1], dry[1:]]), len(wet) - 1, theta_Y,
                         gamma_SV, h_over_a, extent, resolution, dft_extent, deficit=True,
                         symmetric=True)
    return ElasticProblem(theta_Y, gamma_SV, softness, resolution, solid,
                          CapLiquid(drop, solid))


def cap_solution(problem, solution):
    """The cap of an elastic drop's solution as a :class:`DropSolution` (for the
    measurements of :class:`DropProblem`)."""
    z = solution.z
    f = problem.fields(z)
    return DropSolution(solution.angles, f.lv, float(f.dp), solution.residual,
                        solution.iterations, solution.converged, solution.wall_time,
                        solution.stop)


def angles_at(problem, solution, ell, start=0.0):
    """``theta_L, theta_S, theta_SL, theta_SV`` on the chords between arclengths ``start``
    and ``ell`` of the cap and the two solid faces
    (:func:`wetsim.numerics.geometry.contact_angles`, the cap's chord for the far ray)."""
    P = problem.surface(solution.u)
    c = problem.c
    cap = problem.fields(solution.z).lv
    lv = geometry.direction(geometry.chord_angle(cap, None, ell, start))
    return geometry.contact_angles(P[c::-1], None, P[c:], np.array([1.0, 0.0]), lv, ell,
                                   start)


def solid_force(problem, solution):
    """``(F_x, F_z)``, gamma: the load that the right half of the layer carries and the
    whole of it (the halves' F_x cancel): the nodal tractions integrated as the influence
    matrix reads them, piecewise linear (D15)."""
    traction = problem.traction_at(solution.z)
    total = node_weights(problem.x) @ traction
    return float(total[0]), float(2.0 * total[1])
