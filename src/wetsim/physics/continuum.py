"""The continuum elastocapillary ridge: a linear-elastic layer whose surface has tension,
pulled by the liquid's line force (docs/theory.md section 4.7, (R1)-(R6)).

No DFT: the liquid acts only through its line force, the pull ``gamma (-cos theta_L,
sin theta_L)`` of its liquid-vapour interface at the angle ``theta_L`` to the undeformed
surface (the liquid on x < 0), concentrated on the line or spread over a Lorentzian of
half-width ``spread`` (a).  The solid's surface is a membrane of tension ``Gamma_wet``
(x < 0) and ``Gamma_dry`` (T8); the tension's jump at the line is the horizontal force
the surface passes to the bulk beside the liquid's (R2).  Linear theory throughout: the
surface's height ``u_z`` and slopes are small, its curvature is ``u_z''`` and the
tension's traction is ``d/dx (Gamma du_z/dx)`` (R1), which the elastic solid answers
through the same influence matrix (E7) as the coupled DFT solver's
(:mod:`wetsim.kernels.layer`).

Units: lengths in a, tensions and forces in gamma, softness gamma/(E a); the results
hold on any scale through the elastocapillary length ``3 softness Gamma / 2`` (R3).
"""

import math
from dataclasses import dataclass

import numpy as np

from wetsim.kernels.layer import influence_matrix, node_weights

#: Half-space: the nodes reach this many elastocapillary lengths (R6); the profile below
#: the tip is then independent of the reach to 1e-7 of the tip's depth.
HALF_SPACE_REACH = 1000.0
#: Layer: the nodes reach this many decay lengths of the ridge (R6), where the layer's
#: response has fallen to exp(-0.74 REACH).
REACH = 12.0
#: Layer: the largest node spacing, in thicknesses h (R6).
LAYER_SPACING = 0.25


def line_force(theta_L):
    """``(f_x, f_z)``: the pull of the liquid-vapour interface on the line, at the angle
    ``theta_L`` to the undeformed surface measured in the liquid (x < 0), in gamma."""
    return -math.cos(theta_L), math.sin(theta_L)


def bulk_force(theta_L, gamma_wet, gamma_dry):
    """``(F_x, F_z)``: the net force the surface passes to the bulk (R2), the liquid's
    pull plus the jump of the membrane's tension at the line, ``Gamma_dry - Gamma_wet``
    towards the dry side: zero horizontally at Young's angle with the tensions of normal
    transmission, ``-(1 + cos theta_Y)`` with those of vectorial transmission (T5)."""
    f_x, f_z = line_force(theta_L)
    return f_x + gamma_dry - gamma_wet, f_z


def elastocapillary_length(softness, tension):
    """``3 softness Gamma / 2`` (a): the length over which a membrane of tension ``Gamma``
    spreads a line force on the incompressible half-space, ``Gamma / (2 mu)`` (R3)."""
    return 1.5 * softness * tension


def ridge_nodes(resolution, softness, h_over_a, tension):
    """Material abscissae of the surface's nodes, symmetric about the line (node ``c``),
    by the resolution's rule (M3) with the solid's growth ratio (R6).  On the half-space
    out to ``HALF_SPACE_REACH`` elastocapillary lengths of the larger ``tension`` (at
    least the interface's extent).  On a layer out to ``REACH`` times the ridge's decay
    length, the larger of ``h`` and the thin layer's ``(softness Gamma h^3)^(1/4)``, the
    spacing at most ``h`` times ``LAYER_SPACING`` (elements longer than ``h`` do not
    resolve the layer's response to the tension).  Returns ``(x, c)``."""
    if math.isinf(h_over_a):
        extent = max(resolution.extent,
                     HALF_SPACE_REACH * elastocapillary_length(softness, tension))
        s = resolution.arclengths(resolution.solid_growth_ratio, extent)
    else:
        decay = max(h_over_a, (softness * tension * h_over_a ** 3) ** 0.25)
        s = resolution.arclengths(resolution.solid_growth_ratio, REACH * decay,
                                  capped_until=REACH * decay, cap=LAYER_SPACING * h_over_a)
    return np.concatenate([-s[:0:-1], s]), len(s) - 1


@dataclass(frozen=True)
class ContinuumRidge:
    """The surface displacement ``(u_x, u_z)`` (a) at the material nodes ``x`` (a), the
    line at node ``c``; the membrane's tensions and the bulk force that raised it."""

    x: np.ndarray
    c: int
    u_x: np.ndarray
    u_z: np.ndarray
    gamma_wet: float
    gamma_dry: float
    force: tuple        # (F_x, F_z), the net force on the bulk (R2), gamma

    @property
    def height(self):
        """The tip's height above the undeformed surface (a); on the half-space it is
        measured in the gauge of the solve (:func:`solve_ridge`), so compare profiles."""
        return float(self.u_z[self.c])

    def profile(self):
        """``u_z(x) - u_z(0)``: the ridge below its tip (a), in every gauge."""
        return self.u_z - self.u_z[self.c]

    def slopes(self, distance):
        """``(wet, dry)`` tilts of the two faces: the chords from the tip to the surface at
        ``-distance`` and ``+distance`` (linear between nodes), positive when the surface
        falls away from the tip (the tilts of (C5))."""
        wet, dry = np.interp([-distance, distance], self.x, self.u_z)
        return (self.height - wet) / distance, (self.height - dry) / distance

    def tension_force(self):
        """The net vertical force of the membrane's tension on the bulk, ``sum_j w_j (T
        u_z)_j``: zero (R4) by the weak form of the tension; a check of the solve."""
        return float(node_weights(self.x) @ tension_operator(self.x, self.c, self.gamma_wet,
                                                              self.gamma_dry) @ self.u_z)


def tension_operator(x, c, gamma_wet, gamma_dry):
    """``T`` with ``(T u)_i = d/dx (Gamma du/dx)`` at node ``i`` (R1): the weak form
    ``-int phi_i' Gamma u' dx`` of each hat ``phi_i`` over its integral ``w_i`` (the
    traction's lumped nodal value), ``Gamma`` constant on each segment (``Gamma_wet`` left
    of the line ``x_c``).  Its rows weighted by ``w`` sum to zero: the tension passes no
    net force to the bulk."""
    n = len(x)
    per_segment = np.where(np.arange(n - 1) < c, gamma_wet, gamma_dry) / np.diff(x)
    w = node_weights(x)
    T = np.zeros((n, n))
    rows = np.arange(n - 1)
    T[rows, rows] -= per_segment
    T[rows, rows + 1] += per_segment
    T[rows + 1, rows + 1] -= per_segment
    T[rows + 1, rows] += per_segment
    return T / w[:, None]


def line_load(x, c, force, spread):
    """Nodal traction (gamma/a) of a line force ``force`` (gamma) at the line, node
    ``c``: a hat of integral ``force`` when ``spread`` is 0, else the Lorentzian
    ``force (b/pi) / (x^2 + b^2)`` of half-width ``b = spread`` (a), scaled so that the
    nodes carry the whole force (R5)."""
    w = node_weights(x)
    if spread == 0:
        load = np.zeros(len(x))
        load[c] = 1.0 / w[c]
    else:
        load = (spread / math.pi) / (x ** 2 + spread ** 2)
        load /= w @ load
    return force * load


def solve_ridge(softness, h_over_a, gamma_wet, gamma_dry, force, x, c, spread=0.0,
                matrix=None):
    """The continuum ridge (R1) on the nodes ``x`` (line at node ``c``) under the bulk force
    ``force = (F_x, F_z)`` (gamma; (R2), :func:`bulk_force`) spread by :func:`line_load`:
    the displacement ``u = softness M (t_load + (0, T u_z))`` with ``T``
    :func:`tension_operator` and ``M`` the influence matrix (E7) at unit softness on ``x``,
    ``matrix`` if given (a coupled solver's own), else the layer's of thickness
    ``h_over_a`` (``inf``: the half-space, gauged at the last node).  One linear solve for
    ``u_z``, then ``u_x``."""
    if not (gamma_wet > 0 and gamma_dry > 0):
        raise ValueError(f"the membrane's tensions must be positive, got "
                         f"Gamma_wet = {gamma_wet!r}, Gamma_dry = {gamma_dry!r}")
    n = len(x)
    if matrix is None:
        matrix = influence_matrix(x, h_over_a, 1.0, ref_length=float(x[-1]))
    M = softness * matrix
    M_xx, M_xz, M_zx, M_zz = M[:n, :n], M[:n, n:], M[n:, :n], M[n:, n:]
    F_x, F_z = force
    t_x, t_z = line_load(x, c, F_x, spread), line_load(x, c, F_z, spread)
    T = tension_operator(x, c, gamma_wet, gamma_dry)
    u_z = np.linalg.solve(np.eye(n) - M_zz @ T, M_zx @ t_x + M_zz @ t_z)
    u_x = M_xx @ t_x + M_xz @ (t_z + T @ u_z)
    return ContinuumRidge(x, c, u_x, u_z, gamma_wet, gamma_dry, (F_x, F_z))
