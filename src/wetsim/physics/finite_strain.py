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
  ``tip_size`` by a constant ``growth`` (:func:`layer_mesh`).

At ``u = 0`` the tangent is the incompressible linear layer of section 3, whose
Green's functions :mod:`wetsim.kernels.layer` writes in closed form: the tests compare the
two.  The coupled solver does not use this module yet (issue 27).
"""

from dataclasses import dataclass

import numpy as np
import skfem
from skfem.helpers import ddot, det, eye, inv, mul, transpose

#: The shear modulus of the incompressible solid, mu = E/3, in units of E.
SHEAR_MODULUS = 1.0 / 3.0
#: Gauss orders of the element integrals and of the surface load.
INTERIOR_ORDER = 4
SURFACE_ORDER = 8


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

    def residual(self, state, load, follower=False):
        """(S1) minus the surface load, at every unknown."""
        w = self.fields(state)
        surface = self.top.interpolate(state)[0]
        with np.errstate(under="ignore"):     # basis functions far from their support
            return (_internal_forces(self.mu).assemble(self.basis, **w)
                    - _surface_load(load, follower).assemble(self.top, u=surface))

    def jacobian(self, state, load, follower=False):
        """(S2), minus the follower load's derivative if the load follows the surface."""
        with np.errstate(under="ignore"):
            K = _tangent(self.mu).assemble(self.basis, **self.fields(state))
            if follower:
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
