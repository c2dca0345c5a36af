"""A plane-strain incompressible neo-Hookean layer on a rigid base (docs/theory.md section 3.5).

Finite elements of scikit-fem on a mesh of the reference layer ``[-L, L] x [-h, 0]``
(lengths in ``a``, stresses in ``E``, so the shear modulus is ``E/3 = 1/3`` (E1)):

* mixed displacement-pressure, Taylor-Hood P2-P1, stable for incompressibility;
* total Lagrangian: ``W = mu/2 (I1 - 3) - p (J - 1)``, first Piola-Kirchhoff stress
  ``P = mu F - p J F^-T``, the weak form (S1) and its consistent tangent (S2);
* the surface load on the top, either dead (per reference length) or a follower load:
  a normal and a tangential traction per deformed length, along the deformed surface's
  normal and tangent (S3), as the DFT's stress acts on the deformed solid;
* the base and the sides held (displacement given there, zero by default), the top free;
* a tensor mesh graded towards the contact line (the origin) and the surface, from
  ``tip_size`` by a constant ``growth`` (:func:`layer_mesh`), or a quality mesh whose top
  vertices are the coupled solver's solid nodes, graded from them (:func:`surface_mesh`).

At ``u = 0`` the tangent is the incompressible linear layer of section 3, whose
Green's functions :mod:`wetsim.kernels.layer` writes in closed form: the tests compare the
two.  :class:`NeoHookeanSurface` is the layer seen from the solid nodes, as the coupled
solver sees an elastic response (docs/theory.md (S4)-(S6)): the displacement that nodal
tractions give, and its derivative, the tangent surface compliance.
"""

from dataclasses import dataclass

import numpy as np
import scipy.sparse.linalg
import skfem
import triangle
from skfem.helpers import ddot, det, eye, inv, mul, transpose

#: The shear modulus of the incompressible solid, mu = E/3, in units of E.
SHEAR_MODULUS = 1.0 / 3.0
#: Gauss orders of the element integrals and of the surface load.
INTERIOR_ORDER = 4
SURFACE_ORDER = 8
#: :func:`surface_mesh` at refinement r: every segment between solid nodes cut into 2^r
#: edges, the elements' size growing as ``spacing + (GROWTH - 1) d / 2^r`` with the distance
#: d from the line (``spacing`` the edges' at the line), at most ``MAX_SIZE_IN_H / 2^r``
#: thicknesses; the layer reaches ``MARGIN_IN_H`` thicknesses beyond the last solid node,
#: where its sides are held; no angle below ``MIN_ANGLE`` degrees.  REFINEMENT is the
#: coupled solver's (docs/theory.md (S5): its surface compliance within 2e-4 of the kernel).
GROWTH = 1.5
MAX_SIZE_IN_H = 0.25
MARGIN_IN_H = 2.0
MIN_ANGLE = 30.0
REFINEMENT = 1
MESH_PASSES = 20
#: Beyond NEAR_IN_H thicknesses from the line the layer is a tensor mesh whose columns are at
#: most FAR_ASPECT times wider than its rows.
NEAR_IN_H = 2.0
FAR_ASPECT = 4.0
#: :class:`NeoHookeanSurface`: Newton on the layer stops when its step of the displacement
#: is below TOLERANCE of the largest displacement, or below ROUND_OFF of it and no longer
#: halving (the assembly's round-off: on elements of 100 a the forces cancel to about
#: 1e-12 of the displacement); a stale tangent is refreshed when a step is not half the
#: last; the solve gives up after MAX_ITERATIONS steps or where two steps on a fresh tangent
#: grow, and then goes through the tractions halfway from the last state's, at most
#: BISECTIONS times.
TOLERANCE = 1e-12
ROUND_OFF = 1e-10
MAX_ITERATIONS = 40
BISECTIONS = 2


def graded_positions(extent, tip_size, growth, max_size):
    """``0 = s_0 < s_1 < ... = extent``: steps from ``tip_size`` growing by ``growth`` up to
    ``max_size`` (the last step shortened to end at ``extent``)."""
    positions = [0.0]
    step = tip_size
    while positions[-1] + step < extent * (1.0 - 1e-12):
        positions.append(positions[-1] + step)
        step = min(step * growth, max_size)
    if extent - positions[-1] < 0.5 * step and len(positions) > 1:
        positions[-1] = extent
    else:
        positions.append(extent)
    return np.array(positions)


def layer_mesh(thickness, half_width, tip_size, growth=1.25, max_size=None):
    """A triangle mesh of ``[-half_width, half_width] x [-thickness, 0]`` graded to the line.

    A tensor mesh: columns graded from ``tip_size`` at ``x = 0`` and rows from ``tip_size``
    at the surface, each step ``growth`` times the last up to ``max_size`` (a quarter of
    the thickness by default), each rectangle cut into two triangles.  Near the line every
    element is about ``growth - 1`` times its distance from it.
    """
    max_size = 0.25 * thickness if max_size is None else max_size
    if not (thickness > 0 and half_width > 0 and 0 < tip_size <= max_size and growth > 1):
        raise ValueError("thickness, half_width > 0, 0 < tip_size <= max_size and growth > 1")
    x = graded_positions(half_width, tip_size, growth, max_size)
    z = graded_positions(thickness, tip_size, growth, max_size)
    return skfem.MeshTri.init_tensor(np.concatenate([-x[:0:-1], x]), -z[::-1])


def surface_mesh(x_nodes, thickness, refinement=REFINEMENT, margin=None):
    """A triangle mesh of the layer ``[-L, L] x [-thickness, 0]`` whose top vertices include
    the solid nodes ``x_nodes`` (increasing, the line at 0), graded from them.

    At ``refinement`` r the top holds 2^r edges between consecutive nodes, none longer than
    the largest element ``MAX_SIZE_IN_H / 2^r`` thicknesses near the line.  Within
    ``NEAR_IN_H`` thicknesses of it a quality mesh by Shewchuk's Triangle (constrained
    Delaunay refinement, no boundary vertex added), each element's area at most that of
    the equilateral triangle of side ``spacing + (GROWTH - 1) d / 2^r`` (``spacing`` the
    top's least edge, ``d`` the distance from the line), capped at the largest element.
    Beyond, where the field varies along the layer on the scale of the nodes' spacing, a
    tensor mesh: columns at the top's vertices (edges at most ``FAR_ASPECT`` times the
    largest element), rows of the largest element's height, each rectangle cut in two.
    ``L`` is the last node's distance plus ``margin`` (``MARGIN_IN_H`` thicknesses).
    """
    x_nodes = np.asarray(x_nodes, dtype=float)
    division = 2 ** int(refinement)
    growth = 1.0 + (GROWTH - 1.0) / division
    largest = MAX_SIZE_IN_H * thickness / division
    margin = MARGIN_IN_H * thickness if margin is None else margin
    if not (thickness > 0 and refinement >= 0 and margin > 0
            and np.all(np.diff(x_nodes) > 0)):
        raise ValueError("thickness, margin > 0, refinement >= 0, increasing nodes")
    half_width = float(np.max(np.abs(x_nodes))) + margin
    shares = np.arange(division) / division
    top = np.concatenate([[-half_width],
                          (x_nodes[:-1, None] + shares * np.diff(x_nodes)[:, None]).ravel(),
                          x_nodes[-1:], [half_width]])
    near = NEAR_IN_H * thickness
    right = top[min(np.searchsorted(top, near), len(top) - 1)]
    left = top[max(np.searchsorted(top, -near, side="right") - 1, 0)]
    rows = -np.linspace(0.0, thickness, int(np.ceil(thickness / largest)) + 1)
    points, triangles, sides = _near_mesh(_cut(top[(top >= left) & (top <= right)], largest),
                                          rows, largest, growth)
    for far, side in ((_cut(top[top >= right], FAR_ASPECT * largest), sides[0]),
                      (_cut(top[top <= left][::-1], FAR_ASPECT * largest), sides[1])):
        points, triangles = _tensor_mesh(far, rows, side, points, triangles)
    return skfem.MeshTri(np.ascontiguousarray(points.T), np.ascontiguousarray(triangles.T))


def _cut(positions, longest):
    """The increasing (or decreasing) ``positions`` with every gap longer than ``longest``
    cut into equal parts no longer than it."""
    parts = np.maximum(np.ceil(np.abs(np.diff(positions)) / longest).astype(int), 1)
    pieces = [start + np.arange(n) / n * (end - start)
              for start, end, n in zip(positions[:-1], positions[1:], parts)]
    return np.concatenate(pieces + [positions[-1:]])


def _near_mesh(top, rows, largest, growth):
    """``(points, triangles, sides)``: Triangle's graded mesh of ``[top[0], top[-1]] x
    [rows[-1], 0]`` with the vertices ``top`` on its top, ``rows`` on its two sides and the
    bottom cut at ``largest``; ``sides`` the indices of the right and the left side's
    vertices, from the top down."""
    m, n = len(top), len(rows)
    bottom = _cut(np.array([top[-1], top[0]]), largest)[1:-1]
    vertices = np.vstack([np.column_stack([top, np.zeros(m)]),
                          np.column_stack([np.full(n - 1, top[-1]), rows[1:]]),
                          np.column_stack([bottom, np.full(len(bottom), rows[-1])]),
                          np.column_stack([np.full(n - 1, top[0]), rows[:0:-1]])])
    count = len(vertices)
    segments = np.column_stack([np.arange(count), (np.arange(count) + 1) % count])
    right = np.concatenate([[m - 1], m + np.arange(n - 1)])
    left = np.concatenate([[0], count - 1 - np.arange(n - 1)])
    spacing = float(np.min(np.abs(np.diff(top))))
    mesh = triangle.triangulate({"vertices": vertices, "segments": segments},
                                f"pYq{MIN_ANGLE:g}a{_equilateral_area(largest):.17g}")
    for _ in range(MESH_PASSES):
        corners = mesh["vertices"][mesh["triangles"]]
        edge_1, edge_2 = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
        area = 0.5 * np.abs(edge_1[:, 0] * edge_2[:, 1] - edge_1[:, 1] * edge_2[:, 0])
        distance = np.hypot(*corners.mean(axis=1).T)
        target = _equilateral_area(np.minimum(spacing + (growth - 1.0) * distance, largest))
        if np.all(area <= target):
            break
        mesh["triangle_max_area"] = np.where(area > target, target, -1.0)
        mesh = triangle.triangulate(mesh, f"rpYq{MIN_ANGLE:g}a")
    else:
        raise RuntimeError(f"the layer's mesh meets its sizes in no {MESH_PASSES} passes")
    return mesh["vertices"], mesh["triangles"].astype(np.int64), (right, left)


def _tensor_mesh(columns, rows, first, points, triangles):
    """``points`` and ``triangles`` with the tensor mesh of ``columns x rows`` added, its
    first column's vertices those of the indices ``first`` (top down) already there."""
    if len(columns) < 2:
        return points, triangles
    n = len(rows)
    grid = np.empty((len(columns), n), dtype=np.int64)
    grid[0] = first
    grid[1:] = len(points) + np.arange((len(columns) - 1) * n).reshape(-1, n)
    added = np.column_stack([np.repeat(columns[1:], n), np.tile(rows, len(columns) - 1)])
    a, b = grid[:-1, :-1].ravel(), grid[1:, :-1].ravel()        # top corners of each cell
    c, d = grid[1:, 1:].ravel(), grid[:-1, 1:].ravel()          # bottom corners
    cells = np.vstack([np.column_stack([a, d, c]), np.column_stack([a, c, b])])
    return np.vstack([points, added]), np.vstack([triangles, cells])


def _equilateral_area(side):
    return np.sqrt(3.0) / 4.0 * np.asarray(side) ** 2


def _kinematics(w):
    """``(F, J, F^-T, p)`` at the quadrature points of the state ``w``."""
    F = eye(np.ones(w["u"].grad.shape[2:]), 2) + w["u"].grad
    return F, det(F), transpose(inv(F)), w["p"]


def _internal_forces(mu):
    """(S1): ``int P : grad v - q (J - 1)``."""
    @skfem.LinearForm
    def forces(v, q, w):
        F, J, FiT, p = _kinematics(w)
        return ddot(mu * F - p * J * FiT, v.grad) - q * (J - 1.0)
    return forces


def _tangent(mu):
    """(S2): the derivative of (S1) in the direction ``(du, dp)``."""
    @skfem.BilinearForm
    def tangent(du, dp, v, q, w):
        F, J, FiT, p = _kinematics(w)
        geometric = (ddot(FiT, du.grad) * ddot(FiT, v.grad)
                     - ddot(mul(FiT, mul(transpose(du.grad), FiT)), v.grad))
        return (mu * ddot(du.grad, v.grad) - p * J * geometric - dp * J * ddot(FiT, v.grad)
                - q * J * ddot(FiT, du.grad))
    return tangent


def _surface_load(load, follower):
    """(S3): ``int t . v`` on the top, ``t = (q, p)`` (dead) or
    ``t = p (-a_z, a_x) + q (a_x, a_z)`` with ``a = e_x + du/dX`` (follower)."""
    @skfem.LinearForm
    def work(v, q, w):
        normal, tangential = load(w.x[0])
        if follower:
            ax = 1.0 + w["u"].grad[0, 0]
            az = w["u"].grad[1, 0]
            tx, tz = -normal * az + tangential * ax, normal * ax + tangential * az
        else:
            tx, tz = tangential, normal
        return tx * v[0] + tz * v[1]
    return work


def _surface_load_tangent(load):
    """The derivative of the follower load of (S3) in the direction ``du``."""
    @skfem.BilinearForm
    def tangent(du, dp, v, q, w):
        normal, tangential = load(w.x[0])
        dax = du.grad[0, 0]
        daz = du.grad[1, 0]
        return ((-normal * daz + tangential * dax) * v[0]
                + (normal * dax + tangential * daz) * v[1])
    return tangent


@dataclass
class LayerSolution:
    """A solved state: the unknowns, Newton's residual norms, and whether it converged."""

    state: np.ndarray
    residuals: list
    converged: bool


class NeoHookeanLayer:
    """The layer of :func:`layer_mesh`'s ``mesh``: Taylor-Hood elements, the base and the
    sides held, loads on the top surface (``z = 0``)."""

    def __init__(self, mesh, shear_modulus=SHEAR_MODULUS):
        self.mesh = mesh
        self.mu = float(shear_modulus)
        element = skfem.ElementVector(skfem.ElementTriP2()) * skfem.ElementTriP1()
        self.basis = skfem.Basis(mesh, element, intorder=INTERIOR_ORDER)
        self.top = skfem.FacetBasis(mesh, element, facets=mesh.facets_satisfying(
            lambda x: np.isclose(x[1], 0.0)), intorder=SURFACE_ORDER)
        bottom = mesh.p[1].min()
        side = np.abs(mesh.p[0]).max()
        held = self.basis.get_dofs(lambda x: np.isclose(x[1], bottom)
                                   | np.isclose(np.abs(x[0]), side))
        self.held = np.concatenate([held.nodal[f"u^{k}^1"] for k in (1, 2)]
                                   + [held.facet[f"u^{k}^1"] for k in (1, 2)])
        self.free = np.setdiff1d(np.arange(self.basis.N), self.held)
        self.displacement_basis = self.basis.split_bases()[0]
        self.displacement_dofs = self.basis.split_indices()[0]

    def fields(self, state):
        """The state's displacement and pressure at the quadrature points."""
        u, p = self.basis.interpolate(state)
        return {"u": u, "p": p}

    def internal_forces(self, state):
        """The internal part of (S1), at every unknown."""
        with np.errstate(under="ignore"):     # basis functions far from their support
            return _internal_forces(self.mu).assemble(self.basis, **self.fields(state))

    def tangent(self, state):
        """(S2) at ``state``: the derivative of :meth:`internal_forces`."""
        with np.errstate(under="ignore"):
            return _tangent(self.mu).assemble(self.basis, **self.fields(state))

    def residual(self, state, load, follower=False):
        """(S1) minus the surface load, at every unknown."""
        surface = self.top.interpolate(state)[0]
        with np.errstate(under="ignore"):
            return (self.internal_forces(state)
                    - _surface_load(load, follower).assemble(self.top, u=surface))

    def jacobian(self, state, load, follower=False):
        """(S2), minus the follower load's derivative if the load follows the surface."""
        K = self.tangent(state)
        if follower:
            with np.errstate(under="ignore"):
                K = K - _surface_load_tangent(load).assemble(self.top)
        return K

    def rest_state(self, boundary_displacement=None):
        """The stress-free state: ``u = 0`` (but on the held boundary, where
        ``boundary_displacement(x) -> (u_x, u_z)`` if given) and ``p = mu``, so that
        ``P = mu F - p J F^-T = 0`` at ``F = I``."""
        state = np.zeros(self.basis.N)
        state[self.basis.split_indices()[1]] = self.mu
        if boundary_displacement is not None:
            values = np.zeros(self.basis.N)
            values[self.displacement_dofs] = self.displacement_basis.project(
                lambda x: np.stack(boundary_displacement(x)))
            state[self.held] = values[self.held]
        return state

    def solve(self, load, follower=False, boundary_displacement=None, steps=1,
              tolerance=1e-10, max_iterations=25):
        """Newton on (S1)-(S3) in ``steps`` equal increments of the load (and of the held
        boundary's displacement); ``load(x) -> (normal, tangential)`` tractions on the top
        (per reference length, or per deformed length if ``follower``)."""
        target = self.rest_state(boundary_displacement)
        state = self.rest_state()
        residuals = []
        for step in range(1, steps + 1):
            share = step / steps

            def scaled(x, share=share):
                normal, tangential = load(x)
                return share * normal, share * tangential

            state[self.held] = share * target[self.held]
            for _ in range(max_iterations):
                r = self.residual(state, scaled, follower)[self.free]
                residuals.append(float(np.max(np.abs(r))))
                if residuals[-1] <= tolerance:
                    break
                K = self.jacobian(state, scaled, follower)
                state[self.free] -= skfem.solve(K[self.free][:, self.free], r)
            else:
                return LayerSolution(state, residuals, False)
        return LayerSolution(state, residuals, True)

    def linear_solve(self, load):
        """The linear layer (the tangent at the rest state) under a dead ``load``."""
        state = self.rest_state()
        r = self.residual(state, load)[self.free]
        state[self.free] = -skfem.solve(self.jacobian(state, load)[self.free][:, self.free], r)
        return state

    def surface_displacement(self, state, x):
        """``(u_x, u_z)`` at the surface points ``(x, 0)``; (N, 2)."""
        points = np.vstack([np.asarray(x, dtype=float), np.zeros(len(x))])
        (ux, bx), (uz, bz) = self.displacement_basis.split(state[self.displacement_dofs])
        return np.column_stack([bx.probes(points) @ ux, bz.probes(points) @ uz])

    def pressure(self, state, points):
        """The pressure ``p`` at ``points`` (2, N)."""
        (_, _), (p, bp) = self.basis.split(state)
        return bp.probes(np.asarray(points, dtype=float)) @ p


@skfem.BilinearForm
def _hat_work(u, v, q, w):
    """The work of a traction ``u`` (piecewise linear on the top) on a test pair ``(v, q)``."""
    return u[0] * v[0] + u[1] * v[1]


class NeoHookeanSurface:
    """The neo-Hookean layer seen from the solid nodes ``x`` of the coupled solver, as it sees
    an elastic response (docs/theory.md (S4)-(S6)).

    Tractions ``t`` (gamma/a per reference length) at the nodes, piecewise linear between
    them and zero beyond the last, as the linear kernel's hats (E7), ordered ``(t_x...,
    t_z...)`` as the influence matrix takes them.  At softness ``s`` the layer (stresses in
    E, lengths in a) carries ``T = s t`` (S4); :meth:`displacement` is the nodes'
    displacement ``D`` over ``s``, which for the linear layer is ``G t``; :meth:`compliance`
    its derivative with respect to ``t``, ``dD/dT`` (S5), the tangent surface compliance
    that takes the influence matrix's place; :meth:`softness_slope` ``s d(D/s)/ds`` (S6).

    Each state is solved by Newton from the last one, on the tangent of the last
    compliance while it converges fast, and kept for the tractions it was solved for.
    """

    def __init__(self, x, h_over_a, refinement=REFINEMENT):
        x = np.asarray(x, dtype=float)
        mesh = surface_mesh(x, h_over_a, refinement)
        self.layer = layer = NeoHookeanLayer(mesh)
        on_top = np.flatnonzero(mesh.p[1] == 0.0)
        on_top = on_top[np.argsort(mesh.p[0, on_top])]
        top_x = mesh.p[0, on_top]
        vertex = on_top[np.searchsorted(top_x, x)]       # the mesh's vertex of each node
        if not np.array_equal(mesh.p[0, vertex], x):
            raise RuntimeError("the layer's mesh lost a solid node from its surface")
        hats = skfem.FacetBasis(mesh, skfem.ElementVector(skfem.ElementTriP1()),
                                facets=mesh.facets_satisfying(lambda p: p[1] == 0.0),
                                intorder=SURFACE_ORDER)
        with np.errstate(under="ignore"):
            work = _hat_work.assemble(hats, layer.top).tocsc()
        # the nodes' hats at the mesh's top vertices (zero beyond the last node)
        values = np.column_stack([np.interp(top_x, x, column, left=0.0, right=0.0)
                                  for column in np.eye(len(x))])
        free = layer.free
        self.load = np.hstack([(work[:, hats.nodal_dofs[comp, on_top]] @ values)[free]
                               for comp in (0, 1)])          # (free dofs, 2 N)
        position = np.full(layer.basis.N, -1)
        position[free] = np.arange(len(free))
        self.read = np.concatenate([position[layer.basis.nodal_dofs[comp, vertex]]
                                    for comp in (0, 1)])      # the nodes' u_x, u_z
        if np.any(self.read < 0):
            raise RuntimeError("a solid node is held by the layer's boundary")
        self.moves = position[np.intersect1d(layer.displacement_dofs, free)]  # u among free
        self.n_dofs = layer.basis.N
        self._state = layer.rest_state()
        self._T = np.zeros(2 * len(x))     # the tractions of the last state
        self._factor = None            # (state, LU) of a tangent
        self._compliance = None        # (key, matrix)

    def _refresh(self, state):
        """The LU factors of the tangent (S2) at ``state``, on the free unknowns."""
        free = self.layer.free
        matrix = self.layer.tangent(state)[free][:, free].tocsc()
        self._factor = (state.copy(), scipy.sparse.linalg.splu(matrix))

    def _solved(self, T, depth=0):
        """The layer's state under the nodal tractions ``T`` (units of E), or None where
        Newton does not converge (a state that the coupled solver backtracks from).  From
        the last state; where Newton fails from there, through the tractions halfway, at
        most ``BISECTIONS`` times."""
        if np.array_equal(T, self._T):
            return self._state
        state = self._newton(self._state.copy(), self.load @ T)
        if state is None:
            self._factor = None          # a tangent of a diverging iterate
        if state is None and depth < BISECTIONS:
            if self._solved(0.5 * (self._T + T), depth + 1) is None:
                return None
            return self._solved(T, depth + 1)
        if state is not None:
            self._state, self._T = state, T.copy()
        return state

    def _newton(self, state, force):
        """Newton on (S1) under the nodal ``force`` from ``state`` (changed in place): the
        solved state, or None where it does not converge or twice takes a step on a fresh
        tangent that is larger than the last."""
        free = self.layer.free
        last = np.inf
        growing = 0
        for _ in range(MAX_ITERATIONS):
            fresh = self._factor is None
            if fresh:
                self._refresh(state)
            step = self._factor[1].solve(self.layer.internal_forces(state)[free] - force)
            if not np.all(np.isfinite(step)):
                return None
            state[free] -= step
            size = float(np.max(np.abs(step[self.moves])))
            scale = max(float(np.max(np.abs(state[free][self.moves]))), 1e-300)
            if size <= TOLERANCE * scale or (size <= ROUND_OFF * scale and size > 0.5 * last):
                return state
            growing += fresh and size > last
            if growing >= 2:
                return None
            if size > 0.5 * last:
                self._factor = None      # converging slowly on a stale tangent
            last = size
        return None

    def displacement(self, t, softness):
        """``D / s`` (2 N,): the nodes' displacement (a) under ``t`` at softness ``s``, over
        ``s``; NaN where the layer has no state near the last."""
        state = self._solved(softness * np.asarray(t, dtype=float))
        if state is None:
            return np.full(len(self.read), np.nan)
        return state[self.layer.free][self.read] / softness

    def compliance(self, t, softness):
        """``dD/dT`` (2 N, 2 N) at ``T = s t`` (S5): the tangent at the solved state,
        condensed onto the nodes (one solve per traction component of a node)."""
        T = softness * np.asarray(t, dtype=float)
        key = T.tobytes()
        if self._compliance is not None and self._compliance[0] == key:
            return self._compliance[1]
        state = self._solved(T)
        if state is None:
            return np.full((len(self.read), len(self.read)), np.nan)
        if self._factor is None or not np.array_equal(self._factor[0], state):
            self._refresh(state)
        matrix = self._factor[1].solve(self.load)[self.read]
        self._compliance = (key, matrix)
        return matrix

    def softness_slope(self, t, softness):
        """``s d(D/s)/ds = (dD/dT) t - D/s`` at ``T = s t`` (S6); 0 for a linear layer."""
        t = np.asarray(t, dtype=float)
        return self.compliance(t, softness) @ t - self.displacement(t, softness)

    def largest_stretch(self, t, softness):
        """The largest principal stretch in the layer under ``t`` at softness ``s`` (at the
        quadrature points: the square root of the larger eigenvalue of ``F^T F``)."""
        state = self._solved(softness * np.asarray(t, dtype=float))
        if state is None:
            raise RuntimeError("the layer has no state under these tractions")
        F = _kinematics(self.layer.fields(state))[0]
        c11 = F[0, 0] ** 2 + F[1, 0] ** 2
        c22 = F[0, 1] ** 2 + F[1, 1] ** 2
        c12 = F[0, 0] * F[0, 1] + F[1, 0] * F[1, 1]
        largest = 0.5 * (c11 + c22) + np.sqrt(0.25 * (c11 - c22) ** 2 + c12 ** 2)
        return float(np.sqrt(np.max(largest)))
