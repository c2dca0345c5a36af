"""The liquid on a rigid wedge: the liquid-vapour interface in equilibrium on a given
solid shape (sharp-kink DFT, docs/theory.md sections 2.3-2.4).

On every node of the interface, the contact line included, (D10) holds:
``I_L + beta I_S - 8/3 + dp = 0`` (:func:`wetsim.physics.interface.liquid_vapour`), with
the solid's faces fixed polylines (:class:`wetsim.physics.interface.SolidShape`).  This is
the capillary effect "DFT on a given solid"; the elastic problem
(:mod:`wetsim.physics.elastic`) starts from it on the undeformed solid.
"""

import math
import time
from dataclasses import dataclass, field

import numpy as np

from wetsim.kernels.potentials import beta as liquid_solid_ratio
from wetsim.numerics import geometry
from wetsim.numerics.assembly import Domain, Fixed, InterfaceSystem
from wetsim.physics.interface import FreeInterface, liquid_vapour


@dataclass
class InterfaceSolution:
    """Equilibrium interface: nodes from the contact line, far-ray direction, diagnostics."""

    lv: np.ndarray
    lv_direction: np.ndarray
    theta_micro: float
    residual: float
    iterations: int
    converged: bool
    wall_time: float
    residual_history: list = field(default_factory=list)
    stop: str = "converged"        # why Newton stopped (wetsim.cases.status.STATUSES)
    angles: np.ndarray = None      # the unknowns: segment directions, then the far ray, rad

    @property
    def far_angle(self):
        """Direction angle of the far-field ray, rad."""
        return geometry.angle_of(self.lv_direction)


class RigidWedgeProblem:
    """The liquid-vapour equilibrium problem on one solid shape at one resolution.

    A declaration (:mod:`wetsim.numerics.assembly`): the solid's faces are fixed polylines,
    the interface ``lv`` is free, the liquid is bounded by the wet face and ``lv``,
    the solid by its two faces, and (D10) holds on every node of ``lv``.
    """

    def __init__(self, theta_Y, solid, resolution, dp=0.0):
        self.beta = float(liquid_solid_ratio(theta_Y))
        self.solid = solid
        self.resolution = resolution
        self.dp = dp
        self.free = FreeInterface(np.diff(resolution.arclengths()))
        self.solid_boundary = solid.boundary()
        self.system = InterfaceSystem(
            solid.contact_line, {"lv": self.free},
            {"wet": Fixed(solid.wet, solid.wet_direction),
             "dry": Fixed(solid.dry, solid.dry_direction)},
            (Domain("liquid", "wet", "lv"), Domain("solid", "dry", "wet")),
            (liquid_vapour(self.beta, dp),))

    @property
    def steps(self):
        return self.free.steps

    def nodes(self, angles):
        """Interface nodes from segment directions ``angles[:-1]`` (the last entry is the ray)."""
        return self.free.nodes(self.solid.contact_line, angles)

    def liquid(self, angles):
        """Interface nodes and the liquid's boundary for ``angles``."""
        lv = self.nodes(angles)
        return lv, self.solid.liquid_boundary(lv, geometry.direction(angles[-1]))

    def residual(self, angles):
        """``I_L + beta I_S - 8/3 + dp`` at every interface node."""
        return self.system.residual(angles)

    def jacobian(self, angles):
        """d residual / d angles, exact
        (:meth:`wetsim.numerics.assembly.InterfaceSystem.jacobian`)."""
        return self.system.jacobian(angles)

    def straight(self, theta_L):
        """Initial guess: a straight interface at angle ``theta_L`` from the wet solid."""
        return self.free.straight(self.solid.wet_angle() - theta_L)

    def solve(self, initial_angles, deadline=None):
        """Newton with backtracking from ``initial_angles``; never raises on non-convergence.

        ``deadline`` (a ``time.perf_counter()`` value) stops it with ``stop = "time_limit"``.
        """
        start = time.perf_counter()
        angles, norm, iterations, history, stop = self.system.solve(
            initial_angles, self.resolution.tolerance, self.resolution.max_iterations,
            deadline=deadline)
        lv = self.nodes(angles)
        theta_micro = (self.solid.wet_angle() - angles[0]) % (2 * math.pi)
        return InterfaceSolution(lv, geometry.direction(angles[-1]), theta_micro, norm,
                                 iterations, stop == "converged",
                                 time.perf_counter() - start, history, stop, angles)
