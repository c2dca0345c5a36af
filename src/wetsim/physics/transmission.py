"""Vectorial force transmission and the continuum (Laplace) limit of the surface stress.

docs/theory.md sections 4 and 5; supplement, "Vectorial force transmission
model".  Units: lengths in the cut-off ``a``, tensions in ``gamma``,
stresses and tractions per unit length in ``gamma/a``.

**Vectorial transmission.**  The supplement's surface stress is
``sigma_s = t . grad[F t] + sigma_s^normal n``, with the traction on the
solid ``-sigma_s`` (:mod:`wetsim.physics.stress`: ``t = -sigma_s n``).  So the
polymer chains pass on to the bulk, besides the normal-transmission part, a
traction per unit arclength ``-d(F t)/ds = -(dF/ds) t - F dt/ds``, and per
unit length of any parameter ``x`` of the surface (the undeformed abscissa)
``-d(F t)/dx``, where ``t`` is the unit tangent and

    F(s) = int_0^inf Phi_LS(r(s) - z n(s)) dz = -beta int_0^inf I_L(r(s) - z n(s)) dz,

``n`` the outward normal of the solid, ``beta = (1 + cos theta_Y)/2``
(``Phi_LS = -beta I_L``, docs/theory.md section 2, (D3)).  Below a flat wet surface
``I_L = h(z)`` and ``int_0^inf h = 2``, so ``F = -(1 + cos theta_Y)`` on
the wet side far from the line and ``F -> 0`` on the dry side: the net
tangential force on the solid is ``gamma (1 + cos theta_Y)`` towards the
liquid.

**Continuum limit** (supplement eqs. laplace, laplaceSVll, laplaceSLll).
On a surface of small curvature ``kappa`` the normal-transmission stress is
``gamma_SV kappa`` (dry) and ``gamma_SL kappa`` (wet).  With
``dt/ds = -kappa n`` the vectorial term adds ``-F dt/ds = F kappa n`` to the
traction, i.e. ``-F kappa`` to ``sigma``: nothing where dry (``F -> 0``),
``(1 + cos theta_Y) kappa`` where wet, so that ``gamma_SL + 1 + cos theta_Y
= gamma_SV + gamma``.  The ``(gamma_SV + gamma) kappa`` of the supplement
("in the dry region") belongs to the wet region, as docs/theory.md section 4
(T8) says; the tests check it against :func:`depth_integral` on a submerged
circular solid.

**Orientation.**  A solid surface is a polyline of nodes ``(N, 2)`` walked
with the solid on the RIGHT (for a surface ``z(x)`` above the solid: ``x``
increasing).  The unit tangent points along the walk and the outward normal
of the solid is the tangent turned counter-clockwise, ``n = (-t_z, t_x)``.
The curvature ``kappa`` is positive where the solid is convex (a ridge top)
and so is ``sigma = gamma_eff kappa``: the traction ``-sigma n`` pulls a
ridge back in, with the sign of :func:`wetsim.physics.stress.normal_stress`.
"""

import numpy as np

from wetsim.kernels.domain import domain_integral, menger_curvature
from wetsim.kernels.potentials import beta as liquid_solid_ratio


def depth_rule(order=8, near_panels=32, cut_doublings=10):
    """Nodes ``z`` (a) and weights of ``int_0^inf g(z) dz`` for ``g = I_L`` along a depth line.

    Gauss-Legendre of ``order`` on panels: ``near_panels`` on [0, 1], half as
    many on [1, 2], 2 on [2, 4], then ``cut_doublings`` doubling panels to
    ``Z = 4 * 2^cut_doublings`` (4096 by default); beyond ``Z`` the
    ``z^-3`` law of ``I_L`` far from the liquid (``2/(3 z^3)`` below a
    half-plane, any wedge likewise) gives ``int_Z^inf g = g(Z) Z/2``, one
    node at ``Z`` of weight ``Z/2``.

    ``I_L`` along a depth line is C^1 with jumps of its second derivative
    wherever the unit circle around ``r - z n`` touches the liquid boundary
    or passes one of its vertices; below a nearly flat surface that happens
    for ``z <= 1`` only, hence the dense panels there (error ~ panel
    width^3).  Measured: the half-plane ``int_0^inf h = 2`` to 3e-12; at
    surface points of a flat solid under the equilibrium liquid
    (theta_Y = 0.5, 0.96, 2.0) within 1e-8 of a rule with 6785 nodes; below
    a half-plane from any depth d <= 1.5 along normals tilted by up to 1 rad
    (kink anywhere in [0, 2]) within 4e-8.  The
    cut-off ``Z`` keeps the round-off of ``I_L`` (about 1e-13 absolute, far
    from the boundary) from accumulating over a long depth range.
    """
    edges = np.concatenate([np.linspace(0.0, 1.0, near_panels + 1),
                            np.linspace(1.0, 2.0, near_panels // 2 + 1)[1:], [3.0],
                            4.0 * 2.0 ** np.arange(cut_doublings + 1)])
    x, w = np.polynomial.legendre.leggauss(order)
    half = 0.5 * np.diff(edges)
    mid = 0.5 * (edges[1:] + edges[:-1])
    depth_cut = edges[-1]
    nodes = np.concatenate([(mid[:, None] + half[:, None] * x[None, :]).ravel(), [depth_cut]])
    weights = np.concatenate([(half[:, None] * w[None, :]).ravel(), [0.5 * depth_cut]])
    return nodes, weights


#: Depth quadrature of :func:`depth_integral` (:func:`depth_rule`): 481 nodes, a.
DEPTH_NODES, DEPTH_WEIGHTS = depth_rule()

TRANSMISSIONS = ("normal", "vectorial")


def depth_integral(theta_Y, liquid, points, normals, rule=None):
    """``F = int_0^inf Phi_LS(r - z n) dz = -beta int_0^inf I_L(r - z n) dz`` (gamma); (M,).

    docs/theory.md section 4, (T3) (supplement, vectorial transmission), node by node:
    ``I_L`` at every node of the rule.  ``liquid``: the liquid's
    :class:`wetsim.kernels.domain.Boundary`; ``points`` (M, 2) on the
    solid surface (a); ``normals`` (M, 2) outward unit normals of the
    solid there: the depth line runs straight into the solid along ``-n``.
    Quadrature ``rule = (nodes, weights)``, by default :data:`DEPTH_NODES`,
    :data:`DEPTH_WEIGHTS` (accuracy about 1e-8, :func:`depth_rule`).  Flat wet surface far
    from the line: ``F = -(1 + cos theta_Y)``; dry surface far from the liquid: ``F -> 0``.
    The coupled solver integrates the far part of the boundary in closed form instead
    (:mod:`wetsim.kernels.depth_line`, (T3a)); this is its second method in the tests.
    """
    points = np.asarray(points, dtype=np.float64)
    normals = np.asarray(normals, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 2 or normals.shape != points.shape:
        raise ValueError(f"points and normals must both have shape (M, 2), got "
                         f"{points.shape} and {normals.shape}")
    depths, weights = (DEPTH_NODES, DEPTH_WEIGHTS) if rule is None else rule
    targets = points[:, None, :] - depths[None, :, None] * normals[:, None, :]
    I_L = domain_integral(liquid, targets.reshape(-1, 2)).reshape(len(points), len(depths))
    return -liquid_solid_ratio(theta_Y) * (I_L @ weights)


def surface_frames(nodes):
    """Unit tangents and outward normals of the solid at polyline ``nodes`` (N, 2); each (N, 2).

    Orientation of the module docstring (solid on the right of the walk,
    ``n = (-t_z, t_x)``).  At an inner node, with ``u``, ``v`` the unit
    directions and ``|a|``, ``|b|`` the lengths of the segments before and
    after it, ``t ~ |b| u + |a| v``: the tangent of the circle through the
    node and its two neighbours (exact on a circle, the slope of the
    three-point parabola for any spacing).  End nodes take their segment's
    direction.
    """
    nodes = np.asarray(nodes, dtype=np.float64)
    steps = np.diff(nodes, axis=0)
    lengths = np.hypot(steps[:, 0], steps[:, 1])
    units = steps / lengths[:, None]
    inner = lengths[1:, None] * units[:-1] + lengths[:-1, None] * units[1:]
    tangents = np.concatenate([units[:1], inner, units[-1:]])
    tangents /= np.hypot(tangents[:, 0], tangents[:, 1])[:, None]
    normals = np.column_stack([-tangents[:, 1], tangents[:, 0]])
    return tangents, normals


def vectorial_traction(x, F, tangents):
    """Vectorial-transmission traction ``-d(F t)/dx`` at surface nodes, gamma/a per unit x; (N, 2).

    ``x`` (N,) strictly increasing node parameter (a; the undeformed
    abscissa, or the arclength for a traction per unit arclength), ``F``
    (N,) the depth integral (gamma, :func:`depth_integral`), ``tangents``
    (N, 2) unit tangents pointing towards increasing ``x``.

    With ``G = F t`` piecewise linear between nodes ``0 .. N-1``, the load
    of the hat function of node k is ``int phi_k (-dG/dx) dx = -(G_(k+1) -
    G_(k-1))/2`` inside and ``-(G_1 - G_0)/2``, ``-(G_(N-1) - G_(N-2))/2``
    at the ends; divided by the length the node carries, ``(x_(k+1) -
    x_(k-1))/2`` (a half segment at the ends), it is the nodal value of a
    piecewise-linear traction: the central difference inside, the
    one-sided difference at the ends.  Its trapezoidal integral is exactly
    ``-(G_(N-1) - G_0)``, the net force.  On a flat solid only ``-dF/dx``
    along the surface is left: the tangential body force ``-d Phi_LS/dx``
    of the liquid summed over the depth of the solid.
    """
    x = np.asarray(x, dtype=np.float64)
    G = np.asarray(F, dtype=np.float64)[:, None] * np.asarray(tangents, dtype=np.float64)
    if len(x) < 2 or np.any(np.diff(x) <= 0.0):
        raise ValueError("x must hold at least two strictly increasing values")
    derivative = np.empty_like(G)
    derivative[1:-1] = (G[2:] - G[:-2]) / (x[2:] - x[:-2])[:, None]
    derivative[0] = (G[1] - G[0]) / (x[1] - x[0])
    derivative[-1] = (G[-1] - G[-2]) / (x[-1] - x[-2])
    return -derivative


def curvature(nodes):
    """Signed curvature (1/a) of the solid surface at polyline ``nodes`` (N, 2); (N,).

    Three-point (circumscribed circle) curvature ``kappa = -2 (u x v) /
    |P_(k+1) - P_(k-1)|`` with ``u``, ``v`` the unit directions of the
    segments before and after node k: exact for nodes on a circle at any
    spacing, second order for a smoothly graded spacing.  Positive where the
    solid (on the right of the walk) is convex.  End nodes get 0: the
    surface is taken to go on straight along its end segments (the rays of
    a :class:`wetsim.physics.interface.SolidShape`).
    """
    nodes = np.asarray(nodes, dtype=np.float64)
    kappa = np.zeros(len(nodes))
    kappa[1:-1] = menger_curvature(nodes[:-2], nodes[1:-1], nodes[2:])
    return kappa


def laplace_stress(nodes, wet, theta_Y, gamma_SV, transmission):
    """Continuum normal stress ``sigma = gamma_eff kappa`` (gamma/a) at ``nodes`` (N, 2); (N,).

    The far-field limit of the surface stress (docs/theory.md section 5): where
    the node spacing exceeds about a/4 a polyline node is a corner at the
    scale a and the DFT stress must give way to this form.  ``wet`` (N,)
    bool; ``gamma_eff = gamma_SV`` on dry nodes, ``gamma_SL = gamma_SV -
    cos theta_Y`` on wet nodes with ``normal`` transmission and
    ``gamma_SV + 1`` with ``vectorial`` transmission (module docstring).
    ``kappa`` is :func:`curvature` (positive on a ridge top), and the sign
    is that of :func:`wetsim.physics.stress.normal_stress`: traction ``-sigma n``.
    """
    if transmission not in TRANSMISSIONS:
        raise ValueError(f"transmission must be one of {TRANSMISSIONS}, got {transmission!r}")
    wet_tension = gamma_SV + 1.0 if transmission == "vectorial" else gamma_SV - np.cos(theta_Y)
    return np.where(wet, wet_tension, gamma_SV) * curvature(nodes)
