"""One assembly for every geometry of free interfaces (docs/theory.md section 6.5).

A geometry *declares* its parts; this module turns the declaration into a
residual, its exact Jacobian and Newton's method:

* **polylines** hung from the contact line: free interfaces
  (:class:`wetsim.physics.interface.FreeInterface`, the directions of their segments
  and far rays are the unknowns), fixed ones (:class:`Fixed`, e.g. the faces
  of a rigid solid) and driven ones, whose nodes the caller gives with each
  state (an elastic solid's faces, moved by the displacement);
* **domains** (:class:`Domain`): each bounded by two polylines meeting at the
  line, one walked from infinity to the line (``entry``), one from the line
  to infinity (``exit``), the domain on the left (:class:`wetsim.kernels.domain.Boundary`),
  or by a chain of pieces, polylines and mirror images of them (:class:`Piece`);
* **equations** (:class:`Equation`): on the nodes of a free interface, a sum
  of the domains' potentials (D3) with constant coefficients plus a constant,
  the form of every sharp-kink DFT condition (docs/theory.md (D10), (D13), (L1), (L2));
* a **gauge**: far rays whose directions are held fixed (a rotation that no
  equation sees).

The Jacobian is exact: boundary-motion derivatives (D8)-(D9) with respect to
every point (:meth:`InterfaceSystem.point_rows`, also for sums of potentials
at other targets, such as the surface stress at the solid's nodes), the chain
rule of (D12) to the angles (:meth:`InterfaceSystem.chain`) and the ray columns
(D9a), a ray turning about its last node.  The points are numbered by a
layout, the caller's if it has unknowns of its own.  The declarations: the
rigid-solid interface (:class:`wetsim.physics.rigid_wedge.RigidWedgeProblem`), the liquid
lens (:mod:`wetsim.physics.lens`), the DFT part of the coupled elastic solver
(:mod:`wetsim.physics.elastic`), which chains the solid's points to the displacement, and
the finite drop (:mod:`wetsim.physics.drop`), whose cap is driven by its own unknowns.
"""

from dataclasses import dataclass

import numpy as np

from wetsim.kernels.domain import (
    Boundary,
    domain_gradient,
    domain_integral,
    ray_turn_derivative,
    vertex_derivatives,
)
from wetsim.numerics.newton import newton

#: Largest change of an angle in one Newton step, rad.
ANGLE_STEP_LIMIT = 0.3


@dataclass(frozen=True, eq=False)
class Fixed:
    """A polyline that does not move: ``nodes`` (N, 2) from the contact line, then the
    ray of unit ``direction``."""

    nodes: np.ndarray
    direction: np.ndarray


@dataclass(frozen=True)
class Piece:
    """A polyline in a domain's boundary: walked from the line out (or ``reverse``: from
    its far end in), as it is or as its mirror image about the system's axis,
    ``x -> 2 axis - x`` (a symmetric drop's far half)."""

    line: str
    reverse: bool = False
    mirror: bool = False


@dataclass(frozen=True)
class Domain:
    """A phase bounded by ``entry`` (walked from its far end to the line, its ray the
    incoming one) and ``exit`` (from the line outwards), the phase on the left; or by a
    ``chain`` of :class:`Piece`, each joined to the next at a shared end node (the line, a
    drop's apex), the first walked in along its ray and the last out along its ray."""

    name: str
    entry: str = None
    exit: str = None
    chain: tuple = ()

    def pieces(self):
        return self.chain or (Piece(self.entry, reverse=True), Piece(self.exit))


@dataclass(frozen=True)
class Equation:
    """``sum_D coefficients[D] I_D + constant = 0`` on the nodes ``first..`` of the free
    interface ``on`` (0: the contact line included)."""

    on: str
    first: int
    coefficients: tuple      # ((domain name, coefficient), ...)
    constant: float


def point_derivatives(boundary, targets, vertex_points, target_points, n_points,
                      mirrored=None):
    """``d I_D(targets) / d(points)``, x and z parts, (M, n_points) each.

    ``vertex_points[k]`` is the point that the boundary's vertex k is (its mirror image
    where ``mirrored[k]``), ``target_points[m]`` the point that target m is: a vertex
    moves its two edges (D9), a target moves through the field (D8), whose gradient is
    minus the sum of the vertex derivatives (moving everything moves nothing).
    """
    d_dx = np.zeros((len(targets), n_points))
    d_dz = np.zeros((len(targets), n_points))
    vx, vz = vertex_derivatives(boundary, targets)
    if mirrored is None:
        d_dx[:, vertex_points], d_dz[:, vertex_points] = vx, vz
    else:          # a point may be two vertices (itself and its mirror image: x -> -x)
        np.add.at(d_dx.T, vertex_points, np.where(mirrored, -vx, vx).T)
        np.add.at(d_dz.T, vertex_points, vz.T)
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

    ``origin``: the contact line (2,), or None when the caller gives it with each state;
    ``free``: ``{name: FreeInterface}`` in the order of the unknowns; ``fixed``:
    ``{name: Fixed}``; ``domains``, ``equations``: sequences of :class:`Domain`,
    :class:`Equation`; ``gauge``: ``{name: angle}`` of free interfaces whose far ray is
    held at ``angle``; ``driven``: ``{name: nodes beyond the line}`` of polylines whose
    nodes the caller gives (:meth:`polylines`); ``layout``: the point numbering
    (``{"origin": index, name: indices of nodes 1..N, "n_points": n}``; default: the
    line, then every polyline's nodes in turn); ``axis``: the mirror's x.  The unknowns
    ``z`` are, interface by interface, the segment directions and then the ray's
    (unless held).
    """

    def __init__(self, origin, free, fixed, domains, equations, gauge=None, driven=None,
                 layout=None, axis=0.0):
        self.origin = None if origin is None else np.asarray(origin, dtype=float)
        self.axis = axis                          # mirror images: x -> 2 axis - x
        self.free = dict(free)
        self.fixed = dict(fixed)
        self.driven = dict(driven or {})          # name -> number of nodes beyond the line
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
        if layout is None:
            layout = {"origin": 0}                # point 0: the contact line
            start = 1
            for name in (*self.free, *self.fixed, *self.driven):
                n = (len(self.free[name].steps) if name in self.free
                     else len(self.fixed[name].nodes) - 1 if name in self.fixed
                     else self.driven[name])
                layout[name] = np.arange(start, start + n)
                start += n
            layout["n_points"] = start
        self.origin_point = layout["origin"]
        self.n_points = layout["n_points"]
        self.points = {name: np.asarray(layout[name])     # polyline -> points of nodes 1..N
                       for name in (*self.free, *self.fixed, *self.driven)}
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

    def polylines(self, z, origin=None, driven=None):
        """``{name: (nodes, ray direction)}`` of every polyline: free (hung from ``origin``,
        the declared one by default), fixed, and ``driven`` (``{name: (nodes, direction)}``,
        given by the caller, e.g. an elastic solid's faces)."""
        origin = self.origin if origin is None else origin
        lines = {name: (line.nodes, line.direction) for name, line in self.fixed.items()}
        lines.update(driven or {})
        for name, angles in self.angles(z).items():
            lines[name] = (self.free[name].nodes(origin, angles),
                           np.array([np.cos(angles[-1]), np.sin(angles[-1])]))
        return lines

    def boundaries(self, lines):
        """``{domain name: Boundary}``: the pieces of each chain joined, the first one's
        ray walked in and the last one's walked out."""
        out = {}
        for domain in self.domains:
            pieces = domain.pieces()
            vertices = [self._walked(lines[piece.line][0], piece) for piece in pieces]
            vertices = np.concatenate([vertices[0]] + [v[1:] for v in vertices[1:]])
            first, last = pieces[0], pieces[-1]
            out[domain.name] = Boundary(vertices, self._turned(lines[first.line][1], first),
                                        self._turned(lines[last.line][1], last))
        return out

    def _walked(self, nodes, piece):
        """Nodes (N, 2) of a polyline as ``piece`` walks it."""
        nodes = np.asarray(nodes, dtype=float)
        if piece.mirror:
            nodes = nodes * np.array([-1.0, 1.0]) + np.array([2.0 * self.axis, 0.0])
        return nodes[::-1] if piece.reverse else nodes

    @staticmethod
    def _turned(direction, piece):
        """The ray direction of a polyline as ``piece`` walks it."""
        return np.asarray(direction, dtype=float) * (np.array([-1.0, 1.0]) if piece.mirror
                                                     else 1.0)

    def _targets(self, lines):
        return np.concatenate([lines[eq.on][0][eq.first:] for eq, _ in self.rows])

    def equation_points(self):
        """The point of every equation row's target node."""
        return np.concatenate([np.concatenate([[self.origin_point], self.points[eq.on]])[eq.first:]
                               for eq, _ in self.rows])

    def vertex_points(self, domain):
        """The point of every vertex of the boundary of ``domain`` (a name), and whether
        that vertex is the point's mirror image (None when no piece is mirrored)."""
        pieces = next(d for d in self.domains if d.name == domain).pieces()
        points, mirrored = [], []
        for k, piece in enumerate(pieces):
            nodes = np.concatenate([[self.origin_point], self.points[piece.line]])
            nodes = nodes[::-1] if piece.reverse else nodes
            nodes = nodes if k == 0 else nodes[1:]
            points.append(nodes)
            mirrored.append(np.full(len(nodes), piece.mirror))
        mirrored = np.concatenate(mirrored)
        return np.concatenate(points), (mirrored if mirrored.any() else None)

    def equation_coefficients(self):
        """``{domain: coefficient per equation row}``, and the constant of every row."""
        coefficients = {domain.name: np.zeros(self.n_equations) for domain in self.domains}
        constant = np.empty(self.n_equations)
        for equation, rows in self.rows:
            constant[rows] = equation.constant
            for name, c in equation.coefficients:
                coefficients[name][rows] = c
        return coefficients, constant

    # -- residual and Jacobian -------------------------------------------
    def equations_at(self, lines, boundaries):
        """The equations' residual for given polylines and their domains' boundaries."""
        coefficients, r = self.equation_coefficients()
        targets = self._targets(lines)
        for domain in self.domains:
            r = r + coefficients[domain.name] * domain_integral(boundaries[domain.name], targets)
        return r

    def residual(self, z):
        lines = self.polylines(z)
        return self.equations_at(lines, self.boundaries(lines))

    def point_rows(self, boundaries, targets, target_points, coefficients):
        """``sum_D c_D I_D`` at ``targets`` (the points ``target_points``) differentiated:
        ``(d/dx, d/dz)`` with respect to every point, (M, n_points) each, and
        ``{free interface: d/d(its ray angle)}``.

        ``coefficients``: ``{domain name: coefficient, scalar or per target}``.
        """
        rows_x = np.zeros((len(targets), self.n_points))
        rows_z = np.zeros_like(rows_x)
        ray = {name: np.zeros(len(targets)) for name in self.free if name not in self.gauge}
        for domain in self.domains:
            if domain.name not in coefficients:
                continue
            boundary = boundaries[domain.name]
            c = np.broadcast_to(np.asarray(coefficients[domain.name], dtype=float),
                                (len(targets),))
            if all(piece.line in self.fixed for piece in domain.pieces()):
                gradient = domain_gradient(boundary, targets)     # only the targets move
                rows_x[np.arange(len(targets)), target_points] += c * gradient[:, 0]
                rows_z[np.arange(len(targets)), target_points] += c * gradient[:, 1]
                continue
            points, mirrored = self.vertex_points(domain.name)
            d_dx, d_dz = point_derivatives(boundary, targets, points, target_points,
                                           self.n_points, mirrored)
            rows_x += c[:, None] * d_dx
            rows_z += c[:, None] * d_dz
            first, last = domain.pieces()[0], domain.pieces()[-1]
            turn = {True: -1.0, False: 1.0}          # a mirror image turns the other way
            if last.line in ray:
                ray[last.line] += turn[last.mirror] * c * ray_turn_derivative(boundary, targets)
            if first.line in ray:
                ray[first.line] += (turn[first.mirror] * c
                                    * incoming_ray_turn_derivative(boundary, targets))
        return rows_x, rows_z, ray

    def chain(self, rows_x, rows_z, z, ray):
        """``d/dz`` of rows differentiated with respect to the points (:meth:`point_rows`):
        the angle columns, by (D12), with the ray columns ``ray``.  Every free interface
        hangs from the contact line: its share is added to the origin's point columns of
        ``rows_x``, ``rows_z`` (in place), for a caller whose line moves."""
        jac = np.zeros((len(rows_x), self.n_unknowns))
        angles = self.angles(z)
        for name, interface in self.free.items():
            columns = self.slices[name]
            points = self.points[name]
            segments, origin_x, origin_z = interface.angle_derivatives(
                rows_x[:, points], rows_z[:, points], angles[name])
            jac[:, columns.start:columns.start + len(points)] = segments
            rows_x[:, self.origin_point] += origin_x
            rows_z[:, self.origin_point] += origin_z
            if name in ray:
                jac[:, columns.stop - 1] = ray[name]
        return jac

    def jacobian(self, z):
        """dR/dz, exact: points first (:meth:`point_rows`), then the chain rule."""
        lines = self.polylines(z)
        boundaries = self.boundaries(lines)
        coefficients, _ = self.equation_coefficients()
        rows_x, rows_z, ray = self.point_rows(boundaries, self._targets(lines),
                                              self.equation_points(), coefficients)
        return self.chain(rows_x, rows_z, z, ray)

    def solve(self, z0, tolerance, max_iterations, deadline=None):
        """Newton with backtracking from ``z0`` (:func:`wetsim.numerics.newton.newton`):
        ``(z, max |residual|, iterations, history, stop)``."""
        return newton(self.residual, self.jacobian, z0, tolerance, max_iterations,
                      (self.n_unknowns, ANGLE_STEP_LIMIT), deadline=deadline)
