"""One assembly for every geometry of free interfaces (docs/theory.md section 6.5).

A geometry *declares* its parts; this module turns the declaration into a
residual, its exact Jacobian and Newton's method:

* **polylines** hung from the contact line (a fixed point): free interfaces
  (:class:`wetsim.interface.FreeInterface`, the directions of their segments
  and far rays are the unknowns) and fixed ones (:class:`Fixed`, e.g. the
  faces of a rigid solid);
* **domains** (:class:`Domain`): each bounded by two polylines meeting at the
  line, one walked from infinity to the line (``entry``), one from the line
  to infinity (``exit``), the domain on the left (:class:`wetsim.domain.Boundary`);
* **equations** (:class:`Equation`): on the nodes of a free interface, a sum
  of the domains' potentials (D3) with constant coefficients plus a constant,
  the form of every sharp-kink DFT condition (docs/theory.md (D10), (D13), (L1)-(L3));
* a **gauge**: far rays whose directions are held fixed (a rotation that no
  equation sees).

The Jacobian is exact: boundary-motion derivatives (D8)-(D9) with respect to
every point (:func:`point_derivatives`), the chain rule of (D12) to the
angles (:meth:`wetsim.interface.FreeInterface.angle_derivatives`) and the
ray columns (D9a), a ray turning about its last node.  The rigid-solid
interface (:class:`wetsim.interface.LiquidInterface`) and the liquid lens
(:mod:`wetsim.lens`) are two declarations; the coupled elastic solver
(:mod:`wetsim.coupled`) uses :func:`point_derivatives` for its DFT blocks.
"""

from dataclasses import dataclass

import numpy as np

from wetsim.domain import (Boundary, domain_gradient, domain_integral, ray_turn_derivative,
                           vertex_derivatives)
from wetsim.newton import newton

#: Largest change of an angle in one Newton step, rad.
ANGLE_STEP_LIMIT = 0.3


@dataclass(frozen=True, eq=False)
class Fixed:
    """A polyline that does not move: ``nodes`` (N, 2) from the contact line, then the
    ray of unit ``direction``."""

    nodes: np.ndarray
    direction: np.ndarray


@dataclass(frozen=True)
class Domain:
    """A phase bounded by ``entry`` (walked from its far end to the line, its ray the
    incoming one) and ``exit`` (from the line outwards), the phase on the left."""

    name: str
    entry: str
    exit: str


@dataclass(frozen=True)
class Equation:
    """``sum_D coefficients[D] I_D + constant = 0`` on the nodes ``first..`` of the free
    interface ``on`` (0: the contact line included)."""

    on: str
    first: int
    coefficients: tuple      # ((domain name, coefficient), ...)
    constant: float


def point_derivatives(boundary, targets, vertex_points, target_points, n_points):
    """``d I_D(targets) / d(points)``, x and z parts, (M, n_points) each.

    ``vertex_points[k]`` is the point that the boundary's vertex k is,
    ``target_points[m]`` the point that target m is: a vertex moves its two
    edges (D9), a target moves through the field (D8), whose gradient is minus
    the sum of the vertex derivatives (moving everything moves nothing).
    """
    d_dx = np.zeros((len(targets), n_points))
    d_dz = np.zeros((len(targets), n_points))
    vx, vz = vertex_derivatives(boundary, targets)
    d_dx[:, vertex_points], d_dz[:, vertex_points] = vx, vz
    rows = np.arange(len(targets))
    d_dx[rows, target_points] -= vx.sum(axis=1)
    d_dz[rows, target_points] -= vz.sum(axis=1)
    return d_dx, d_dz


def incoming_ray_turn_derivative(boundary, targets):
    """``dI_D/dphi`` when the *incoming* ray turns counter-clockwise about its vertex:
    ``I_D = 16/3 - I_(complement)`` and the complement leaves along that ray."""
    return -ray_turn_derivative(boundary.complement(), targets)


class InterfaceSystem:
    """The residual, exact Jacobian and Newton solve of a declared geometry.

    ``origin``: the contact line (2,); ``free``: ``{name: FreeInterface}`` in the
    order of the unknowns; ``fixed``: ``{name: Fixed}``; ``domains``, ``equations``:
    sequences of :class:`Domain`, :class:`Equation`; ``gauge``: ``{name: angle}``
    of free interfaces whose far ray is held at ``angle``.  The unknowns ``z`` are,
    interface by interface, the segment directions and then the ray's (unless held).
    """

    def __init__(self, origin, free, fixed, domains, equations, gauge=None):
        self.origin = np.asarray(origin, dtype=float)
        self.free = dict(free)
        self.fixed = dict(fixed)
        self.domains = tuple(domains)
        self.equations = tuple(equations)
        self.gauge = dict(gauge or {})
        self.slices = {}
        start = 0
        for name, interface in self.free.items():
            n = interface.n_unknowns - (name in self.gauge)
            self.slices[name] = slice(start, start + n)
            start += n
        self.n_unknowns = start
        self.points = {}                      # polyline -> point indices of its nodes 1..N
        start = 1                             # point 0: the contact line
        for name in (*self.free, *self.fixed):
            n = (len(self.free[name].steps) if name in self.free
                 else len(self.fixed[name].nodes) - 1)
            self.points[name] = np.arange(start, start + n)
            start += n
        self.n_points = start
        self.rows = []                        # (equation, row slice)
        start = 0
        for equation in self.equations:
            n = len(self.points[equation.on]) + 1 - equation.first
            self.rows.append((equation, slice(start, start + n)))
            start += n
        self.n_equations = start
        if self.n_equations != self.n_unknowns:
            raise ValueError(f"{self.n_equations} equations for {self.n_unknowns} unknowns")

    # -- geometry --------------------------------------------------------
    def angles(self, z):
        """``{name: angles}`` of every free interface, held rays filled in."""
        out = {}
        for name, part in self.slices.items():
            angles = z[part]
            if name in self.gauge:
                angles = np.append(angles, self.gauge[name])
            out[name] = angles
        return out

    def join(self, angles):
        """``z`` from ``{name: angles}`` (held rays dropped)."""
        return np.concatenate([angles[name][:self.slices[name].stop - self.slices[name].start]
                               for name in self.free])

    def polylines(self, z):
        """``{name: (nodes, ray direction)}`` of every polyline, free and fixed."""
        lines = {name: (line.nodes, line.direction) for name, line in self.fixed.items()}
        for name, angles in self.angles(z).items():
            lines[name] = (self.free[name].nodes(self.origin, angles),
                           np.array([np.cos(angles[-1]), np.sin(angles[-1])]))
        return lines

    def boundaries(self, lines):
        """``{domain name: Boundary}``: the entry walked in, the exit walked out."""
        return {domain.name: Boundary(np.concatenate([lines[domain.entry][0][::-1],
                                                      lines[domain.exit][0][1:]]),
                                      lines[domain.entry][1], lines[domain.exit][1])
                for domain in self.domains}

    def _targets(self, lines):
        return np.concatenate([lines[eq.on][0][eq.first:] for eq, _ in self.rows])

    def _target_points(self):
        return np.concatenate([np.concatenate([[0], self.points[eq.on]])[eq.first:]
                               for eq, _ in self.rows])

    def _coefficients(self, domain):
        """Per row: the coefficient of ``domain``'s potential; and the constants."""
        c = np.zeros(self.n_equations)
        for equation, rows in self.rows:
            c[rows] = dict(equation.coefficients).get(domain, 0.0)
        return c

    # -- residual and Jacobian -------------------------------------------
    def residual(self, z):
        lines = self.polylines(z)
        boundaries = self.boundaries(lines)
        targets = self._targets(lines)
        r = np.empty(self.n_equations)
        for equation, rows in self.rows:
            r[rows] = equation.constant
        for domain in self.domains:
            c = self._coefficients(domain.name)
            r += c * domain_integral(boundaries[domain.name], targets)
        return r

    def jacobian(self, z):
        """dR/dz, exact: points first (:func:`point_derivatives`), then the chain rule."""
        lines = self.polylines(z)
        boundaries = self.boundaries(lines)
        targets = self._targets(lines)
        target_points = self._target_points()
        rows_x = np.zeros((self.n_equations, self.n_points))
        rows_z = np.zeros_like(rows_x)
        ray = {name: np.zeros(self.n_equations) for name in self.free if name not in self.gauge}
        for domain in self.domains:
            boundary = boundaries[domain.name]
            c = self._coefficients(domain.name)
            if domain.entry in self.fixed and domain.exit in self.fixed:
                gradient = domain_gradient(boundary, targets)     # only the targets move
                rows_x[np.arange(len(targets)), target_points] += c * gradient[:, 0]
                rows_z[np.arange(len(targets)), target_points] += c * gradient[:, 1]
                continue
            vertex_points = np.concatenate([self.points[domain.entry][::-1], [0],
                                            self.points[domain.exit]])
            d_dx, d_dz = point_derivatives(boundary, targets, vertex_points, target_points,
                                           self.n_points)
            rows_x += c[:, None] * d_dx
            rows_z += c[:, None] * d_dz
            if domain.exit in ray:
                ray[domain.exit] += c * ray_turn_derivative(boundary, targets)
            if domain.entry in ray:
                ray[domain.entry] += c * incoming_ray_turn_derivative(boundary, targets)
        jac = np.zeros((self.n_equations, self.n_unknowns))
        for name, interface in self.free.items():
            columns = self.slices[name]
            angles = self.angles(z)[name]
            points = self.points[name]
            segments = interface.angle_derivatives(rows_x[:, points], rows_z[:, points],
                                                   angles)[0]
            jac[:, columns.start:columns.start + len(points)] = segments
            if name in ray:
                jac[:, columns.stop - 1] = ray[name]
        return jac

    def solve(self, z0, tolerance, max_iterations, deadline=None):
        """Newton with backtracking from ``z0`` (:func:`wetsim.newton.newton`):
        ``(z, max |residual|, iterations, history, stop)``."""
        return newton(self.residual, self.jacobian, z0, tolerance, max_iterations,
                      (self.n_unknowns, ANGLE_STEP_LIMIT), deadline=deadline)
