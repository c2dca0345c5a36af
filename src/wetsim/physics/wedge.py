"""Analytic wedge model of the contact angles (paper eqs. 3-8).

The liquid and the solid near the contact line are taken as perfect wedges
of angles ``theta_L`` and ``theta_S``.  Eq. 3 gives the liquid angle that a
rigid solid wedge selects, eqs. 5-6 the force of the liquid on the solid
corner, eq. 7 (normal transmission) or eq. 8 (vectorial transmission) its
vertical component ``f_z``, and eq. 4, evaluated with the Flamant solution
at distance ``a`` from the line, closes the problem:

    tan((pi - theta_S)/2) = k * softness * f_z,      k = 3/(2 pi) by default.

Units: tensions in gamma (the liquid-vapour tension), forces per unit length
of contact line in gamma, angles in radians, softness = gamma/(E a).

The solid ridge is symmetric, ``theta_SL = theta_SV = (pi - theta_S)/2``: a
tangential line force gives no normal displacement of an incompressible
half-space, so only ``f_z`` tilts the two faces.  This is the paper's model;
the corner's own soft limit, with the tilts split by the faces' tensions, is
:mod:`wetsim.physics.corner` (docs/theory.md section 4.4).
"""

import math
from dataclasses import dataclass

import numpy as np

TRANSMISSIONS = ("normal", "vectorial")

#: Flamant: u_z = -(3/(2 pi)) (f/E) ln|x| for a line force f on an
#: incompressible half-plane, so the slope at x = a is (3/(2 pi)) f/(E a).
FLAMANT_K = 3.0 / (2.0 * math.pi)

#: Relative tolerance of the bracketed root of the closure on (pi - theta_S)/2
#: (the absolute tolerance is negligible, so tiny tilts at tiny softness keep
#: full relative precision).
CLOSURE_RTOL = 4 * np.finfo(float).eps
CLOSURE_XTOL = 1e-300


def liquid_angle(theta_S, theta_Y):
    """Liquid angle selected by a rigid solid wedge, paper eq. 3.

    cos theta_L = [cos theta_Y (1 - cos theta_S)
                   - sin theta_S sqrt(2/(1 - cos theta_S) - cos^2 theta_Y)] / 2,

    written with half angles, which is exact and stays finite as
    theta_S -> 0:  cos theta_L = c s^2 - C sqrt(1 - c^2 s^2), with
    c = cos theta_Y, s = sin(theta_S/2), C = cos(theta_S/2).
    ``theta_S = pi`` gives Young's law, ``theta_L = theta_Y``.
    """
    c = np.cos(theta_Y)
    s = np.sin(0.5 * np.asarray(theta_S, dtype=float))
    C = np.cos(0.5 * np.asarray(theta_S, dtype=float))
    cos_L = c * s * s - C * np.sqrt(1.0 - (c * s) ** 2)
    return np.arccos(np.clip(cos_L, -1.0, 1.0))


def liquid_on_solid_force(theta_L, theta_S, theta_Y):
    """Tangential and normal force of the liquid on the solid corner, eqs. 5-6.

    Returns ``(f_t, f_n)`` in units of gamma:

        f_t = (1 + cos theta_Y) cos(theta_L/2) sin(theta_S/2) / sin((theta_L + theta_S)/2)
        f_n = (1 + cos theta_Y)/2 [sin theta_S + cos theta_S / tan((theta_L + theta_S)/2)]
              + (1 - cos theta_Y)/2 cot(theta_L/2)

    On a flat solid (theta_S = pi, theta_L = theta_Y): f_t = 1 + cos theta_Y
    and f_n = sin theta_Y.
    """
    c = np.cos(theta_Y)
    half_sum = 0.5 * (theta_L + theta_S)
    f_t = (1.0 + c) * np.cos(0.5 * theta_L) * np.sin(0.5 * theta_S) / np.sin(half_sum)
    f_n = 0.5 * (1.0 + c) * (
        np.sin(theta_S) + np.cos(theta_S) * np.cos(half_sum) / np.sin(half_sum)
    ) + 0.5 * (1.0 - c) / np.tan(0.5 * theta_L)
    return f_t, f_n


def vertical_force(theta_S, theta_Y, gamma_SV, transmission):
    """Vertical force f_z on the solid corner, eq. 7 (normal) or eq. 8 (vectorial).

    With theta_SL = theta_SV = (pi - theta_S)/2 and theta_L from eq. 3:

        normal:    f_z = f_n cos theta_SL + (-f_t + gamma - gamma_SL) sin theta_SL
                         - gamma_SV sin theta_SV
        vectorial: f_z = f_n cos theta_SL + (-f_t - gamma_SV) sin theta_SL
                         - gamma_SV sin theta_SV

    ``gamma_SL = gamma_SV - cos theta_Y``.  ``f_z(theta_S = pi) = sin theta_Y``
    for both models.
    """
    theta_L = liquid_angle(theta_S, theta_Y)
    f_t, f_n = liquid_on_solid_force(theta_L, theta_S, theta_Y)
    tilt = 0.5 * (math.pi - np.asarray(theta_S, dtype=float))
    if transmission == "normal":
        gamma_SL = gamma_SV - np.cos(theta_Y)
        tangential = -f_t + 1.0 - gamma_SL
    elif transmission == "vectorial":
        tangential = -f_t - gamma_SV
    else:
        raise ValueError(f"transmission must be one of {TRANSMISSIONS}, got {transmission!r}")
    return f_n * np.cos(tilt) + tangential * np.sin(tilt) - gamma_SV * np.sin(tilt)


def neumann_angle(theta_Y1, theta_Y2):
    """Neumann's angle of liquid 1 floating on liquid 2, supplement eq. (explicitneumann).

        cos theta_1 = {[2 + (1 - cos theta_Y2) cos theta_Y1] cos theta_Y1 - (1 + cos theta_Y2)}
                      / [2 (1 - cos theta_Y1 cos theta_Y2)]

    with cos theta_Y1 = (gamma_2 - gamma_12)/gamma_1 and
    cos theta_Y2 = (gamma_1 - gamma_12)/gamma_2.  The angle of liquid 2 is
    ``neumann_angle(theta_Y2, theta_Y1)``.
    """
    c1 = np.cos(theta_Y1)
    c2 = np.cos(theta_Y2)
    cos_1 = ((2.0 + (1.0 - c2) * c1) * c1 - (1.0 + c2)) / (2.0 * (1.0 - c1 * c2))
    return np.arccos(np.clip(cos_1, -1.0, 1.0))


def neumann_angles(theta_Y, gamma_SV):
    """Neumann's angles (theta_L, theta_S) of the liquid on a liquid-like solid.

    Phase 1 is the liquid (tension gamma = 1), phase 2 the solid treated as
    a liquid (tension gamma_SV), gamma_12 = gamma_SL = gamma_SV - cos theta_Y.
    The Neumann triangle exists only when each tension is below the sum of
    the two others; otherwise a ValueError names the violated inequality.
    """
    gamma_SL = gamma_SV - math.cos(theta_Y)
    tensions = {"gamma": 1.0, "gamma_SV": gamma_SV, "gamma_SL": gamma_SL}
    for name, value in tensions.items():
        others = sum(v for n, v in tensions.items() if n != name)
        if value >= others:
            raise ValueError(
                f"no Neumann triangle: {name} = {value:g} is not below the sum "
                f"of the two other tensions ({others:g})"
            )
    cos_Y2 = (1.0 - gamma_SL) / gamma_SV
    theta_Y2 = math.acos(cos_Y2)
    return float(neumann_angle(theta_Y, theta_Y2)), float(neumann_angle(theta_Y2, theta_Y))


@dataclass(frozen=True)
class WedgeAngles:
    """Solution of the analytic model for one case (angles in rad, forces in gamma)."""

    theta_L: float
    theta_S: float
    theta_SL: float
    theta_SV: float
    f_z: float
    f_t: float
    f_n: float
    residual: float
    iterations: int

    def as_dict(self):
        return {
            "theta_L": self.theta_L,
            "theta_S": self.theta_S,
            "theta_SL": self.theta_SL,
            "theta_SV": self.theta_SV,
            "f_z": self.f_z,
            "f_t": self.f_t,
            "f_n": self.f_n,
        }


def _closure(tilt, theta_Y, gamma_SV, transmission, weight):
    """Closure eq. 4 in the bounded form  w sin(tilt) - (1 - w) f_z cos(tilt).

    ``w = 1/(1 + k softness)``, so w = 1 is the rigid solid (tilt = 0) and
    w = 0 the soft limit (f_z = 0).  Multiplying tan(tilt) = k s f_z by
    w cos(tilt) keeps every softness in [0, inf] finite.
    """
    f_z = vertical_force(math.pi - 2.0 * tilt, theta_Y, gamma_SV, transmission)
    return weight * math.sin(tilt) - (1.0 - weight) * float(f_z) * math.cos(tilt)


def _solve_one(theta_Y, gamma_SV, softness, transmission, k):
    if softness == 0.0:
        tilt, iterations, residual = 0.0, 0, 0.0
    else:
        weight = 0.0 if math.isinf(softness) else 1.0 / (1.0 + k * softness)
        args = (theta_Y, gamma_SV, transmission, weight)
        # The closure is negative at tilt = 0 (f_z = sin theta_Y > 0) and, for
        # finite softness, positive (= w) at tilt = pi/2.  Walk from the rigid
        # solution towards theta_S -> 0 and bracket the first sign change: the
        # root reached by continuation in softness.
        tilt = None
        left = 0.0
        for right in np.linspace(0.0, 0.5 * math.pi, 181)[1:-1]:
            if _closure(right, *args) >= 0.0:
                break
            left = right
        else:
            right = 0.5 * math.pi
            if weight == 0.0:
                # Soft limit without an interior root of f_z: no Neumann
                # triangle exists (gamma >= gamma_SV + gamma_SL), and the
                # finite-softness roots tend to a cusp, theta_S -> 0.
                tilt, iterations, residual = right, 0, 0.0
        if tilt is None:
            from scipy.optimize import brentq  # here: the DFT's jobs need no root finder

            tilt, info = brentq(_closure, left, right, args=args, xtol=CLOSURE_XTOL,
                                rtol=CLOSURE_RTOL, full_output=True)
            iterations = info.iterations
            residual = abs(_closure(tilt, *args))
    theta_S = math.pi - 2.0 * tilt
    theta_L = float(liquid_angle(theta_S, theta_Y))
    f_t, f_n = liquid_on_solid_force(theta_L, theta_S, theta_Y)
    f_z = float(vertical_force(theta_S, theta_Y, gamma_SV, transmission))
    return WedgeAngles(theta_L, theta_S, tilt, tilt, f_z, float(f_t), float(f_n),
                       residual, iterations)


def solve(theta_Y, gamma_SV, softness, transmission, k=FLAMANT_K):
    """Contact angles of the analytic model, eqs. 3-8 closed by eq. 4.

    Solves ``tan((pi - theta_S)/2) = k softness f_z(theta_S)`` by a bracketed
    root (Brent) for any softness in [0, inf]; ``softness = inf`` is the soft
    limit ``f_z = 0`` (Neumann's angles for normal transmission).  Inputs
    are scalars; see :func:`solve_grid` for arrays.
    """
    return _solve_one(float(theta_Y), float(gamma_SV), float(softness), transmission, float(k))


def solve_grid(theta_Y, gamma_SV, softness, transmission, k=FLAMANT_K):
    """:func:`solve` broadcast over arrays; returns a dict of arrays of the angles and forces."""
    theta_Y, gamma_SV, softness = np.broadcast_arrays(
        np.asarray(theta_Y, float), np.asarray(gamma_SV, float), np.asarray(softness, float)
    )
    out = {key: np.empty(theta_Y.shape) for key in WedgeAngles.__dataclass_fields__
           if key not in ("residual", "iterations")}
    for index in np.ndindex(theta_Y.shape):
        angles = solve(theta_Y[index], gamma_SV[index], softness[index], transmission, k)
        for key, value in angles.as_dict().items():
            out[key][index] = value
    return out
