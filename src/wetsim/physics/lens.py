"""The liquid lens: a liquid on a liquid substrate, every interface free (docs/theory.md
section 4.5).

Phase S is an incompressible liquid with the interactions of the solid (D2).
Each of its interfaces obeys the equilibrium of the phases that meet there:

    LV:  p_L = I_L + beta I_S - 8/3                          = 0   (D10)
    SV:  p_S = gamma_SV I_S + beta I_L - (8/3) gamma_SV       = 0   (L1)
    SL:  p_L - p_S = (1 - beta) I_L + (beta - gamma_SV) I_S
                     + (8/3)(gamma_SV - 1)                    = 0   (L2)

(units gamma/a).  (L1) and (L2) are the solid's surface stress (D13) on its
dry and wet faces, ``sigma_s = -p_S`` and ``sigma_s = p_L - p_S``: the lens is
the normal-transmission solid with no elasticity, ``sigma_s = 0``
(:func:`wetsim.physics.stress.stress_equation`).  At the contact line (L2) is
(D10) minus (L1), so the line carries (D10) and (L1) only.

The geometry is a declaration of :mod:`wetsim.numerics.assembly`: three free
interfaces hung from the line (``wet`` = SL, ``dry`` = SV, ``lv``), each with a
far ray of free direction, except the substrate's dry ray, held horizontal
(the gauge: a rigid rotation changes no equation).  Newton starts from
straight rays at Neumann's angles (W11).
"""

import math
import time
from dataclasses import dataclass, field

import numpy as np

from wetsim.kernels.potentials import beta as liquid_solid_ratio
from wetsim.numerics import geometry
from wetsim.numerics.assembly import Domain, InterfaceSystem
from wetsim.physics import wedge
from wetsim.physics.interface import FreeInterface, liquid_vapour
from wetsim.physics.stress import stress_equation

#: Direction of the substrate's far dry ray (the gauge), rad: the bath far from the lens.
DRY_RAY_ANGLE = 0.0
#: An interface counts as curved where its local direction differs from its far ray's
#: by more than this (rad).
CURVED_ANGLE = 1e-3
#: The three interfaces, in the order of the unknowns.
INTERFACES = ("wet", "dry", "lv")


@dataclass
class LensSolution:
    """The three interfaces in equilibrium and the numbers that say how far to trust them."""

    angles: dict                 # {interface: segment directions, then the far ray}, rad
    nodes: dict                  # {interface: nodes from the line}, a
    residual: float
    iterations: int
    converged: bool
    wall_time: float
    stop: str = "converged"      # why Newton stopped (wetsim.cases.status.STATUSES)
    history: list = field(default_factory=list)
    z: np.ndarray = None         # the unknowns

    def direction(self, name):
        return geometry.direction(self.angles[name][-1])

    def far_angles(self):
        """``(theta_L, theta_S)`` between the far rays (the wedges' opening angles)."""
        wet, dry, lv = (self.angles[name][-1] for name in INTERFACES)
        return (wet - lv) % (2 * math.pi), (dry - wet) % (2 * math.pi)

    def micro_angles(self):
        """``(liquid, substrate, vapour)`` angles between the first segments at the line."""
        wet, dry, lv = (self.angles[name][0] for name in INTERFACES)
        liquid, substrate = (wet - lv) % (2 * math.pi), (dry - wet) % (2 * math.pi)
        return liquid, substrate, 2 * math.pi - liquid - substrate

    def chord_angles(self, ell, start=0.0):
        """``theta_L, theta_S, theta_SL, theta_SV`` on the chords between arclengths ``start``
        and ``ell`` (:func:`wetsim.numerics.geometry.contact_angles`)."""
        return geometry.contact_angles(self.nodes["wet"], self.direction("wet"),
                                       self.nodes["dry"], self.direction("dry"),
                                       self.direction("lv"), ell, start)

    def curved_length(self, name, steps):
        """Arclength from the line beyond which the interface ``name`` turns less than
        :data:`CURVED_ANGLE` from its far ray (the end of its last segment that does not)."""
        angles = self.angles[name]
        turn = np.abs((angles[:-1] - angles[-1] + math.pi) % (2 * math.pi) - math.pi)
        curved = np.flatnonzero(turn > CURVED_ANGLE)
        return float(np.sum(steps[:curved[-1] + 1])) if len(curved) else 0.0


class LensProblem:
    """The liquid lens at one resolution: three free interfaces, (D10), (L1), (L2)."""

    def __init__(self, theta_Y, gamma_SV, resolution):
        self.theta_Y = theta_Y
        self.gamma_SV = gamma_SV
        self.beta = float(liquid_solid_ratio(theta_Y))
        self.resolution = resolution
        self.steps = np.diff(resolution.arclengths())
        self.system = InterfaceSystem(
            np.zeros(2), {name: FreeInterface(self.steps) for name in INTERFACES}, {},
            (Domain("liquid", "wet", "lv"), Domain("solid", "dry", "wet")),
            (stress_equation(theta_Y, gamma_SV, wet=True, on="wet", first=1),
             stress_equation(theta_Y, gamma_SV, wet=False, on="dry", first=0),
             liquid_vapour(self.beta)),
            gauge={"dry": DRY_RAY_ANGLE})

    def straight(self, theta_L, theta_S):
        """Straight rays with wedge angles ``theta_L`` (liquid) and ``theta_S`` (substrate),
        the dry ray at :data:`DRY_RAY_ANGLE`."""
        wet = DRY_RAY_ANGLE - theta_S
        free = self.system.free
        return self.system.join({"dry": free["dry"].straight(DRY_RAY_ANGLE),
                                 "wet": free["wet"].straight(wet),
                                 "lv": free["lv"].straight(wet - theta_L)})

    def neumann_start(self):
        """Straight rays at Neumann's angles (W11)."""
        return self.straight(*wedge.neumann_angles(self.theta_Y, self.gamma_SV))

    def sampled(self, other, z):
        """The state of this problem nearest to the state ``z`` of ``other`` (another
        resolution): every interface resampled on this one's arclengths."""
        theirs = other.system.angles(z)
        return self.system.join({name: self.system.free[name].sampled(
            theirs[name], other.system.free[name]) for name in INTERFACES})

    def solve(self, z0=None, deadline=None):
        """Newton from ``z0`` (Neumann's straight rays by default); never raises."""
        start = time.perf_counter()
        z0 = self.neumann_start() if z0 is None else z0
        z, norm, iterations, history, stop = self.system.solve(
            z0, self.resolution.tolerance, self.resolution.max_iterations, deadline)
        lines = self.system.polylines(z)
        return LensSolution(self.system.angles(z), {name: lines[name][0] for name in INTERFACES},
                            norm, iterations, stop == "converged", time.perf_counter() - start,
                            stop, history, z)
