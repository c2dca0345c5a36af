"""Capillary stress on the solid surface from the sharp-kink DFT (docs/theory.md section 2.5).

Normal transmission, supplement eq. (hap), in units of gamma/a with
``beta = (1 + cos theta_Y)/2`` and ``wet = 1`` under the liquid:

    sigma_s = -beta I_L - gamma_SV I_S + (8/3) gamma_SV + wet * p_L,
    p_L     = -8/3 + dp + beta I_S + I_L          (contact pressure of the liquid),

and the traction on the solid is ``t = -sigma_s n`` (n the outward normal
of the solid).  On a surface ``z(x)``, ``n ds = (-z', 1) dx``, so the
vertical force per unit undeformed length is exactly ``-sigma_s``
(docs/theory.md section 4, (T1)).
"""

import numpy as np

from wetsim.kernels.domain import domain_integral
from wetsim.kernels.potentials import beta as liquid_solid_ratio
from wetsim.numerics.assembly import Equation

FLAT_BOUNDARY_POTENTIAL = 8.0 / 3.0
_GL_X, _GL_W = np.polynomial.legendre.leggauss(6)


def stress_coefficients(theta_Y, gamma_SV, wet, dp=0.0):
    """``sigma_s = c_L I_L + c_S I_S + c_0`` (eq. hap): the coefficients, per point.

    Dry: ``c_L = -beta``, ``c_S = -gamma_SV``, ``c_0 = (8/3) gamma_SV``; wet
    adds the contact pressure ``p_L``: ``c_L += 1``, ``c_S += beta``,
    ``c_0 += dp - 8/3``.
    """
    beta = liquid_solid_ratio(theta_Y)
    wet = np.asarray(wet, dtype=float)
    c_L = -beta + wet
    c_S = -gamma_SV + beta * wet
    c_0 = FLAT_BOUNDARY_POTENTIAL * gamma_SV + wet * (dp - FLAT_BOUNDARY_POTENTIAL)
    return c_L, c_S, c_0


def stress_equation(theta_Y, gamma_SV, wet, on, first, dp=0.0):
    """``sigma_s = 0`` on the nodes ``first..`` of the free interface ``on``
    (:class:`wetsim.numerics.assembly.Equation`): the surface of a substrate that carries no
    stress, the liquid lens's (L1) (dry: ``-p_S = 0``) and (L2) (wet: ``p_L - p_S = 0``)."""
    c_L, c_S, c_0 = stress_coefficients(theta_Y, gamma_SV, wet, dp)
    return Equation(on, first, (("liquid", float(c_L)), ("solid", float(c_S))), float(c_0))


def normal_stress(theta_Y, gamma_SV, liquid, solid, points, wet, dp=0.0):
    """``sigma_s`` (gamma/a) at solid-surface ``points`` (M, 2); ``wet`` (M,) bool, eq. (hap)."""
    c_L, c_S, c_0 = stress_coefficients(theta_Y, gamma_SV, wet, dp)
    return c_L * domain_integral(liquid, points) + c_S * domain_integral(solid, points) + c_0


def face_points(nodes, far_direction, arclengths):
    """Gauss points along a solid face (polyline from the contact line, then its ray).

    Returns ``points`` (M, 2), ``normals`` (M, 2) (outward normals of the
    solid, given that the solid lies on the left of a face walked from the
    contact line: the wet face) and ``weights`` (M,) (arclength, a).  Panels
    run between the face nodes and, along the ray, between ``arclengths``.
    """
    steps = np.diff(nodes, axis=0)
    walked = np.concatenate([[0.0], np.cumsum(np.hypot(steps[:, 0], steps[:, 1]))])
    ray_s = arclengths[arclengths > walked[-1]] - walked[-1]
    ray = nodes[-1] + ray_s[:, None] * far_direction[None, :]
    corners = np.concatenate([nodes, ray])
    starts, ends = corners[:-1], corners[1:]
    lengths = np.hypot(*(ends - starts).T)
    tangents = (ends - starts) / lengths[:, None]
    u = 0.5 * (_GL_X + 1.0)
    points = starts[:, None, :] + (ends - starts)[:, None, :] * u[None, :, None]
    weights = 0.5 * lengths[:, None] * _GL_W[None, :]
    normals = np.repeat(np.column_stack([tangents[:, 1], -tangents[:, 0]]), len(u), axis=0)
    return points.reshape(-1, 2), normals, weights.ravel()


def surface_force(theta_Y, gamma_SV, solid, liquid, arclengths, dp=0.0):
    """Net traction ``int t ds = -int sigma_s n ds`` on the solid, (F_x, F_z) in gamma.

    Integrated along the wet and the dry face of ``solid`` (an
    :class:`wetsim.physics.interface.SolidShape`) out to the last of
    ``arclengths``; ``liquid`` is the liquid's boundary.  On a flat rigid
    solid F_z = gamma sin theta_Y (docs/theory.md section 2.6).
    """
    total = np.zeros(2)
    for nodes, far, wet, side in ((solid.wet, solid.wet_direction, True, 1.0),
                                  (solid.dry, solid.dry_direction, False, -1.0)):
        points, normals, weights = face_points(nodes, far, arclengths)
        sigma = normal_stress(theta_Y, gamma_SV, liquid, solid.boundary(), points,
                              np.full(len(points), wet), dp)
        total += np.sum(-sigma[:, None] * side * normals * weights[:, None], axis=0)
    return total[0], total[1]
