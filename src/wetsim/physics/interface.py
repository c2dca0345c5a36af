"""Liquid-vapour interface in equilibrium on a given solid shape (sharp-kink DFT).

docs/theory.md section 2.3 (paper eq. 2, supplement eq. pr): with
``Phi_ab = -A_ab I_a`` the repulsive pressure in the liquid is
``p_r = const + I_L + beta I_S`` (units gamma/a), and ``p_r = 0`` on the
liquid-vapour interface, so on every point of it

    R(r) = I_L(r) + beta I_S(r) - 8/3 + dp = 0,       beta = (1 + cos theta_Y)/2,

``dp`` the Laplace pressure (0 for a wedge: no length scale but a).

Discretisation (docs/theory.md section 2.4): the interface is a
polyline from the contact line, with node arclengths from the
:class:`~wetsim.cases.resolution.Resolution`, ending in a straight ray of free
angle.  The unknowns are the directions of the segments and of the ray;
the equations are collocated at the nodes, the contact line included,
where the corner angles of the domains enter exactly through the boundary
form of :mod:`wetsim.kernels.domain`.  Newton's method with the exact Jacobian
(boundary-motion derivatives of :mod:`wetsim.kernels.domain`, the ray column
included) and a backtracking line search.

The solid enters only through its shape (:class:`SolidShape`).
:class:`FreeInterface` is the geometry that every free interface shares (nodes
from segment angles, the chain rule to those angles and to the point it hangs
from) and :func:`liquid_vapour` the DFT equation of the liquid-vapour
interface, declared to :class:`wetsim.numerics.assembly.InterfaceSystem` by the
rigid-wedge (:mod:`wetsim.physics.rigid_wedge`), elastic, lens and drop problems.
"""

import math
from dataclasses import dataclass

import numpy as np

from wetsim.kernels.domain import Boundary
from wetsim.numerics import geometry
from wetsim.numerics.assembly import Equation

#: 8/3 = pi P_inf: I_L on a flat stretch of the liquid boundary.
FLAT_BOUNDARY_POTENTIAL = 8.0 / 3.0


@dataclass(frozen=True, eq=False)
class SolidShape:
    """Solid surface near the contact line, from the line outward on both sides.

    ``wet`` (n_w, 2) and ``dry`` (n_d, 2): polylines in a, both starting at
    the contact line; ``wet_direction`` and ``dry_direction``: unit vectors
    of the straight rays beyond their last nodes.  The liquid lies on the
    wet side (x < 0).
    """

    wet: np.ndarray
    dry: np.ndarray
    wet_direction: np.ndarray
    dry_direction: np.ndarray

    @classmethod
    def wedge(cls, theta_S):
        """Rigid symmetric wedge of opening ``theta_S`` (pi: flat), apex at the origin.

        Faces inclined by ``(pi - theta_S)/2`` below the horizontal, as the
        ridge of paper Fig. 2 (upper inset).
        """
        tilt = 0.5 * (math.pi - theta_S)
        origin = np.zeros((1, 2))
        return cls(origin, origin, geometry.direction(math.pi + tilt), geometry.direction(-tilt))

    @property
    def contact_line(self):
        return self.wet[0]

    def boundary(self):
        """Boundary of the solid domain (in along the dry ray, out along the wet ray)."""
        vertices = np.concatenate([self.dry[::-1], self.wet[1:]])
        return Boundary(vertices, self.dry_direction, self.wet_direction)

    def liquid_boundary(self, lv, lv_direction):
        """Boundary of the liquid: in along the wet solid, out along the interface ``lv``."""
        vertices = np.concatenate([self.wet[::-1], lv[1:]])
        return Boundary(vertices, self.wet_direction, lv_direction)

    def wet_angle(self):
        """Direction angle of the first wet piece at the contact line."""
        first = self.wet[1] - self.wet[0] if len(self.wet) > 1 else self.wet_direction
        return geometry.angle_of(first)


@dataclass(frozen=True, eq=False)
class FreeInterface:
    """A free interface hung from a point (docs/theory.md section 2.4): segments of fixed
    arclengths ``steps`` whose directions are unknowns, then a straight ray of unknown
    direction.  The unknowns are ``angles``: the segment directions, then the ray's (rad).
    Without ``ray`` the interface ends at its last node (a drop's apex), and its steps
    may be scaled (a cap whose length is an unknown).

    The geometry that every free interface shares, whatever equation it obeys: its nodes,
    and the chain rule from derivatives with respect to its nodes to derivatives with
    respect to its angles and to the point it hangs from.
    """

    steps: np.ndarray
    ray: bool = True

    @property
    def n_unknowns(self):
        return len(self.steps) + self.ray

    def nodes(self, origin, angles, scale=1.0):
        """Nodes from ``origin`` along the segment directions (the first ``len(steps)`` of
        ``angles``), steps times ``scale``."""
        segment_angles = angles[:len(self.steps)]
        steps = (scale * self.steps)[:, None] * np.column_stack([np.cos(segment_angles),
                                                                 np.sin(segment_angles)])
        return origin + np.concatenate([np.zeros((1, 2)), np.cumsum(steps, axis=0)])

    def angle_derivatives(self, d_dx, d_dz, angles, scale=1.0):
        """``(d/d segment angles, d/d origin_x, d/d origin_z)`` of quantities whose
        derivatives with respect to the nodes 1..N are the columns of ``d_dx``, ``d_dz``:
        node j moves with every segment k < j (the columns summed from the far end), and
        the whole interface with its origin."""
        tail_x = np.cumsum(d_dx[:, ::-1], axis=1)[:, ::-1]
        tail_z = np.cumsum(d_dz[:, ::-1], axis=1)[:, ::-1]
        segment_angles = angles[:len(self.steps)]
        return (scale * self.steps * (-np.sin(segment_angles) * tail_x
                                      + np.cos(segment_angles) * tail_z),
                tail_x[:, 0], tail_z[:, 0])

    def straight(self, angle):
        """Angles of a straight interface in the direction ``angle``."""
        return np.full(self.n_unknowns, angle)

    def sampled(self, angles, other):
        """``angles`` of the interface ``other`` (another resolution) resampled on this one's
        arclengths (:func:`sampled_angles`)."""
        return sampled_angles(angles, other.steps, self.steps)


def liquid_vapour(beta, dp=0.0, on="lv", first=0):
    """(D10) on the interface ``on``: ``I_L + beta I_S - 8/3 + dp = 0``, the liquid's
    repulsive pressure (units gamma/a) vanishing against the vapour."""
    return Equation(on, first, (("liquid", 1.0), ("solid", beta)),
                    dp - FLAT_BOUNDARY_POTENTIAL)


def sampled_angles(angles, steps, new_steps):
    """Directions (segments, then the far ray) of the interface ``angles`` on arclength
    ``steps``, resampled on ``new_steps`` (a starting guess at another resolution).

    The nodes are sampled at the new arclengths from the contact line, linearly
    between the old nodes and along the far ray beyond them; each new direction
    is taken on the branch of the old one nearest to it.
    """
    s = np.concatenate([[0.0], np.cumsum(steps)])
    s_new = np.concatenate([[0.0], np.cumsum(new_steps)])
    nodes = np.concatenate([np.zeros((1, 2)), np.cumsum(
        steps[:, None] * np.column_stack([np.cos(angles[:-1]), np.sin(angles[:-1])]), axis=0)])
    beyond = np.maximum(s_new - s[-1], 0.0)
    ray = geometry.direction(angles[-1])
    points = np.column_stack([np.interp(s_new, s, nodes[:, k]) + beyond * ray[k]
                              for k in range(2)])
    chords = np.diff(points, axis=0)
    near = np.interp(0.5 * (s_new[1:] + s_new[:-1]), 0.5 * (s[1:] + s[:-1]), angles[:-1])
    turn = np.arctan2(chords[:, 1], chords[:, 0]) - near
    return np.append(near + (turn + math.pi) % (2 * math.pi) - math.pi, angles[-1])
