"""A finite two-dimensional drop, on a rigid flat solid or on the elastic layer
(docs/theory.md section 4.6).

The drop is symmetric about its axis; the right contact line sits at the origin (so that
the numbers near it keep their digits) and the axis at ``x = -R`` (``R`` the
half-width).  The cap is a free interface from the right line to the apex on the axis,
its mirror image the left half.  The liquid is bounded (the drop), so its potential is
written with two unbounded domains, ``I_L = I_W - I_S``: ``W`` lies below the outer
surface (the dry solid, the cap, the mirrored cap, the mirrored dry solid), ``S`` is the
solid.  The cap obeys the liquid-vapour condition (D10) with the Laplace pressure
``dp`` (units gamma/a), an unknown:

    DFT, within CAP_DFT_EXTENT of the line:  I_W - (1 - beta) I_S - 8/3 + dp = 0   (P1)
    beyond (continuum):                      dp - kappa - (1 - beta) I_S      = 0   (P2)

and in (P1) the vertex deficit ``+kappa h^2 / 6`` (D16) beyond the line's two nodes;
``kappa`` the cap's curvature (three nodes; the apex's neighbour is its mirror image):
``I_W -> 8/3 - kappa`` on a gently curved boundary far from the line (D14), and
``I_S`` stays exact.  The cap's nodes sit at fixed fractions of its arclength ``L``,
an unknown with ``dp``: with the apex on the axis, ``x_apex = -R`` (P3), the unknowns
(segment directions, ``L``, ``dp``; the last two scaled to order 1) and the equations
balance.  The geometry is a declaration of :mod:`wetsim.numerics.assembly` (the cap driven by
this module's unknowns, the domains chains with mirror images).
:class:`DropProblem` solves it on a rigid solid from the circle at Young's angle; on
the layer its cap is the liquid of an elastic problem
(:mod:`wetsim.physics.elastic_drop`).
"""

import math
import time
from dataclasses import dataclass, field

import numpy as np

from wetsim.kernels.domain import domain_integral, menger_curvature, vertex_deficit
from wetsim.kernels.potentials import beta as liquid_solid_ratio
from wetsim.numerics import geometry
from wetsim.numerics.assembly import Domain, Fixed, InterfaceSystem, Piece
from wetsim.numerics.newton import newton
from wetsim.physics.interface import FLAT_BOUNDARY_POTENTIAL, FreeInterface, sampled_angles
from wetsim.physics.stress import face_points, stress_coefficients

#: The cap obeys the DFT condition (P1) within this arclength of the line (a), where its
#: nodes are at most DFT_SPACING times the resolution's spacing at the line apart; the
#: continuum (P2) beyond.
CAP_DFT_EXTENT = 50.0
DFT_SPACING = 2.0
#: Finite-difference step of the curvature's derivatives, a.
LOCAL_STEP = 1e-7
#: The apparent angle's circle is fitted to the cap beyond this distance from the line
#: (a) and beyond this fraction of the half-width.
MACRO_DISTANCE = 10.0
MACRO_FRACTION = 0.1

MIRROR = np.array([-1.0, 1.0])


def circle_fit(points):
    """``(z_c, R_c)`` of the circle centred on the axis ``x = 0``,
    ``x^2 + (z - z_c)^2 = R_c^2``, that fits ``points`` (M, 2) best (linear least squares
    in ``z_c`` and ``R_c^2 - z_c^2``)."""
    x, z = points.T
    matrix = np.column_stack([2.0 * z, np.ones_like(z)])
    (z_c, c), *_ = np.linalg.lstsq(matrix, x ** 2 + z ** 2, rcond=None)
    return float(z_c), float(math.sqrt(c + z_c ** 2))


def face_force(theta_Y, gamma_SV, dp, inside, solid, wet, dry):
    """``-int sigma_s n ds`` (D15), gamma, along the solid's ``wet`` and ``dry`` faces
    (polylines from the line), the stress (D13) by the DFT at Gauss points of their
    segments, with ``I_L = I_W - I_S`` (``inside``, ``solid``: the domains' boundaries)."""
    total = np.zeros(2)
    for nodes, is_wet, side in ((wet, True, 1.0), (dry, False, -1.0)):
        points, normals, weights = face_points(nodes, np.zeros(2), np.zeros(1))  # no ray
        c_L, c_S, c_0 = stress_coefficients(theta_Y, gamma_SV, is_wet, dp)
        sigma = (c_L * domain_integral(inside, points)
                 + (c_S - c_L) * domain_integral(solid, points) + c_0)
        total += np.sum(-sigma[:, None] * side * normals * weights[:, None], axis=0)
    return total


@dataclass
class DropSolution:
    """The cap in equilibrium and the numbers that say how far to trust it."""

    z: np.ndarray                # unknowns: segment directions, L / L_0, dp R
    cap: np.ndarray              # nodes from the right line to the apex, a
    laplace_pressure: float      # dp, gamma/a
    residual: float
    iterations: int
    converged: bool
    wall_time: float
    stop: str = "converged"
    history: list = field(default_factory=list)


class DropProblem:
    """A drop of half-width ``R`` (a) on a rigid flat solid at one resolution."""

    def __init__(self, theta_Y, gamma_SV, half_width, resolution):
        self.theta_Y = theta_Y
        self.gamma_SV = gamma_SV
        self.beta = float(liquid_solid_ratio(theta_Y))
        self.half_width = half_width
        self.resolution = resolution
        self.line = np.zeros(2)
        self.nominal_length = half_width * theta_Y / math.sin(theta_Y)  # Young's circle
        s = resolution.arclengths(extent=self.nominal_length,
                                  capped_until=min(CAP_DFT_EXTENT, self.nominal_length),
                                  cap=DFT_SPACING * resolution.spacing_at_line)
        self.fractions = s / s[-1]
        self.cap = FreeInterface(np.diff(self.fractions), ray=False)
        n = len(self.cap.steps)
        self.dft = s <= CAP_DFT_EXTENT               # cap nodes 0..n under (P1)
        # rows with a three-node part: (P2), and (P1) beyond the line's two nodes
        self.local_rows = np.flatnonzero(~self.dft | (np.arange(n + 1) >= 2))
        self.system = InterfaceSystem(
            self.line, {}, {"dry": Fixed(self.line[None, :], np.array([1.0, 0.0]))},
            (Domain("inside", chain=(Piece("dry", reverse=True), Piece("cap"),
                                     Piece("cap", reverse=True, mirror=True),
                                     Piece("dry", mirror=True))),
             Domain("solid", chain=(Piece("dry", reverse=True), Piece("dry", mirror=True)))),
            (), driven={"cap": n}, axis=-half_width)
        self.n_unknowns = n + 2

    # -- geometry --------------------------------------------------------
    def split(self, z):
        """``(segment directions, cap length L, dp)`` from the unknowns, whose last two are
        dimensionless, ``L / L_0`` (Young's circle's arclength) and ``dp R``."""
        n = len(self.cap.steps)
        return z[:n], z[n] * self.nominal_length, z[n + 1] / self.half_width

    def join(self, angles, length, dp):
        return np.concatenate([angles, [length / self.nominal_length, dp * self.half_width]])

    def nodes(self, z):
        angles, length, _ = self.split(z)
        return self.cap.nodes(self.line, angles, length)

    def mirrored(self, points):
        """Mirror images ``x -> -2 R - x`` about the axis."""
        return points * MIRROR - np.array([2.0 * self.half_width, 0.0])

    def boundaries(self, nodes):
        lines = {"dry": (self.line[None, :], np.array([1.0, 0.0])), "cap": (nodes, None)}
        return self.system.boundaries(lines)

    def local_terms(self, nodes):
        """The rows' parts that depend on three neighbouring nodes, at :attr:`local_rows`:
        ``-kappa`` in (P2), the vertex deficit ``kappa h^2 / 6`` of (D16) in (P1) away from
        the line (kappa > 0 for the convex cap; the apex's far neighbour is the mirror
        image of its near one)."""
        extended = np.concatenate([nodes, self.mirrored(nodes[-2:-1])])
        j = self.local_rows
        before, node, after = extended[j + 1], extended[j], extended[j - 1]  # towards +x
        continuum = ~self.dft[j]
        return np.where(continuum, -menger_curvature(before, node, after),
                        vertex_deficit(before, node, after))

    # -- residual and Jacobian -------------------------------------------
    def cap_rows(self, nodes, dp, boundaries):
        """(P1)-(P3) at the cap's ``nodes`` for the domains ``boundaries`` (inside, solid)."""
        solid_term = (self.beta - 1.0) * domain_integral(boundaries["solid"], nodes)
        r = np.empty(self.n_unknowns)
        r[:-1] = dp + solid_term
        dft = np.flatnonzero(self.dft)
        r[dft] += domain_integral(boundaries["inside"], nodes[dft]) - FLAT_BOUNDARY_POTENTIAL
        r[self.local_rows] += self.local_terms(nodes)
        r[-1] = nodes[-1, 0] + self.half_width         # (P3): the apex on the axis
        return r

    def cap_point_rows(self, system, boundaries, nodes, points):
        """(P1)-(P3) differentiated with respect to every point of ``system``, the cap's
        nodes being its ``points``: exact for the potentials
        (:meth:`wetsim.numerics.assembly.InterfaceSystem.point_rows`), central differences for the
        curvature."""
        rows_x = np.zeros((self.n_unknowns, system.n_points))
        rows_z = np.zeros_like(rows_x)
        rows = np.arange(len(nodes))
        rows_x[rows], rows_z[rows], _ = system.point_rows(boundaries, nodes, points,
                                                          {"solid": self.beta - 1.0})
        dft = np.flatnonzero(self.dft)
        inside_x, inside_z, _ = system.point_rows(boundaries, nodes[dft], points[dft],
                                                  {"inside": 1.0})
        rows_x[dft] += inside_x
        rows_z[dft] += inside_z
        self._local_derivatives(nodes, points, rows_x, rows_z)
        rows_x[-1, points[-1]] = 1.0
        return rows_x, rows_z

    def cap_columns(self, z, nodes, rows_x, rows_z, cap_points, origin_point):
        """d/d(segment directions, L / L_0) of rows differentiated with respect to the
        points (the cap's nodes 1..n are ``cap_points``); the line's share is added to the
        origin's point columns in place (the line of an elastic solid moves)."""
        angles, length, _ = self.split(z)
        columns = np.zeros((len(rows_x), len(angles) + 1))
        columns[:, :-1], origin_x, origin_z = self.cap.angle_derivatives(
            rows_x[:, cap_points], rows_z[:, cap_points], angles, length)
        columns[:, -1] = (rows_x[:, cap_points] @ (nodes[1:, 0] - nodes[0, 0])
                          + rows_z[:, cap_points] @ (nodes[1:, 1] - nodes[0, 1])
                          ) * self.nominal_length / length
        rows_x[:, origin_point] += origin_x
        rows_z[:, origin_point] += origin_z
        return columns

    def residual(self, z):
        nodes = self.nodes(z)
        return self.cap_rows(nodes, self.split(z)[2], self.boundaries(nodes))

    def jacobian(self, z):
        """The cap's rows by :meth:`cap_point_rows`, then the chain rule to the unknowns
        (the line is fixed)."""
        nodes = self.nodes(z)
        points = np.concatenate([[0], self.system.points["cap"]])   # of the cap's nodes
        rows_x, rows_z = self.cap_point_rows(self.system, self.boundaries(nodes), nodes, points)
        jac = np.zeros((self.n_unknowns, self.n_unknowns))
        jac[:, :-1] = self.cap_columns(z, nodes, rows_x, rows_z, points[1:], 0)
        jac[:-1, -1] = 1.0 / self.half_width
        return jac

    def _local_derivatives(self, nodes, points, rows_x, rows_z):
        """:meth:`local_terms` differentiated with respect to nodes j-1, j, j+1 into their
        rows, by central differences moving every third node at once (a row feels its
        three nodes only; the apex's mirrored neighbour moves with node n-1, its x
        mirrored)."""
        last = len(nodes) - 1
        rows = self.local_rows
        for colour in range(3):
            moved = np.arange(1 + (colour - 1) % 3, last + 1, 3)    # nodes k = colour mod 3
            owner = rows + (colour - rows + 1) % 3 - 1              # the row's moved node
            real = (owner >= 1) & (owner <= last)
            for coord, target in ((0, rows_x), (1, rows_z)):
                plus, minus = nodes.copy(), nodes.copy()
                plus[moved, coord] += LOCAL_STEP
                minus[moved, coord] -= LOCAL_STEP
                change = (self.local_terms(plus) - self.local_terms(minus)) / (2 * LOCAL_STEP)
                target[rows[real], points[owner[real]]] += change[real]

    # -- start and solve --------------------------------------------------
    def circle_start(self, theta=None):
        """The circular cap of contact angle ``theta`` (Young's by default) through the
        lines: segment directions of its chords, its arclength, dp = 1/R_c."""
        theta = self.theta_Y if theta is None else theta
        radius = self.half_width / math.sin(theta)
        s = self.fractions * radius * theta
        angles = math.pi - theta + 0.5 * (s[1:] + s[:-1]) / radius
        chord = 2.0 * radius * np.sin(0.5 * np.diff(s) / radius)
        return self.join(angles, chord.sum(), 1.0 / radius)

    def solve(self, z0=None, deadline=None):
        """Newton from ``z0`` (Young's circle by default); never raises."""
        start = time.perf_counter()
        z0 = self.circle_start() if z0 is None else z0
        z, norm, iterations, history, stop = newton(
            self.residual, self.jacobian, z0, self.resolution.tolerance,
            self.resolution.max_iterations, (len(self.cap.steps), 0.3), deadline=deadline)
        return DropSolution(z, self.nodes(z), float(self.split(z)[2]), norm, iterations,
                            stop == "converged", time.perf_counter() - start, stop, history)

    def sampled(self, other, z):
        """The state of this problem nearest to the state ``z`` of ``other`` (another
        resolution): the cap's directions resampled at this one's arclengths
        (:func:`wetsim.physics.interface.sampled_angles`), its length and dp kept."""
        angles, length, dp = other.split(z)
        resampled = sampled_angles(np.append(angles, math.pi), length * other.cap.steps,
                                   length * self.cap.steps)[:-1]
        return self.join(resampled, length, dp)

    # -- measurements -----------------------------------------------------
    def solid_force(self, solution):
        """``(F_x, F_z)``, gamma: the capillary force on the right half of the solid and on
        the whole of it (the halves' F_x cancel), :func:`face_force` on panels graded from
        the line, across the wet surface to the axis and the dry one to the resolution's
        extent.  The drop is in equilibrium and the vapour pulls on nothing: F_z = 0."""
        boundaries = self.boundaries(solution.cap)
        faces = [np.column_stack([direction * s, np.zeros_like(s)])
                 for direction, s in ((-1.0, self.resolution.arclengths(extent=self.half_width)),
                                      (1.0, self.resolution.arclengths()))]
        force = face_force(self.theta_Y, self.gamma_SV, solution.laplace_pressure,
                           boundaries["inside"], boundaries["solid"], *faces)
        return float(force[0]), float(2.0 * force[1])

    def area(self, solution):
        """The drop's area (a^2): twice the area under the cap (trapezoids)."""
        x, z = solution.cap.T
        return float(np.sum(0.5 * (z[1:] + z[:-1]) * (x[:-1] - x[1:])) * 2.0)

    def arclengths(self, solution):
        return self.fractions * self.split(solution.z)[1]

    def macro(self, solution):
        """``(theta_macro, R_c)``: the circle fitted to the cap beyond MACRO_DISTANCE and
        MACRO_FRACTION of the half-width from the line, and its angle with the horizontal
        (the undeformed surface) at the height of the line (on a rigid solid: where it
        meets the surface; on a soft one the drop may sink below it)."""
        s = self.arclengths(solution)
        far = s >= max(MACRO_DISTANCE, MACRO_FRACTION * self.half_width)
        z_c, radius = circle_fit(solution.cap[far] + np.array([self.half_width, 0.0]))
        return math.acos(float(np.clip((solution.cap[0, 1] - z_c) / radius, -1.0, 1.0))), radius

    def local_angle(self, solution, ell):
        """The cap's angle with the surface on its chord from the line to arclength ``ell``."""
        direction = geometry.chord_angle(solution.cap, None, ell)
        return math.pi - direction

    def micro_angle(self, solution):
        """The angle of the first cap segment with the surface."""
        return math.pi - self.split(solution.z)[0][0]
