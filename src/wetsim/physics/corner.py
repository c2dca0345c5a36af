"""Force budget of the solid corner and the soft limits it selects (docs/theory.md section 4.4).

Units: tensions in gamma, lengths in a, angles in rad.  The liquid lies on
the side x < 0; ``theta_SL`` and ``theta_SV`` are the inclinations of the
wet and the dry face below the undeformed surface, ``psi`` the direction
angle of the far liquid-vapour ray (from +x, counter-clockwise).

* **Effective tensions** (T8): far from the line a face of the solid acts
  as a surface of tension ``Gamma``: ``gamma_SV`` dry; wet, ``gamma_SL``
  with normal transmission and ``gamma_SV + gamma`` with vectorial
  transmission.
* **Force on the corner** (C2): the liquid pulls the solid with
  ``gamma (e_LV + e_wet)`` (the liquid's own tension along its two
  boundaries, from the liquid's equilibrium); with the solid's own tension
  the surface layer passes to the bulk, within a window around the line,
  ``V = gamma e_LV + Gamma_wet e_wet + Gamma_dry e_dry``.
* **Soft limit** (C4): in the height model the surface moves only
  vertically and the incompressible half-space does not tilt it under a
  horizontal load, so when elasticity no longer resists (the window well
  inside gamma/E) the vertical part vanishes, ``V_z = 0``.  With normal
  transmission ``V_x = 0`` too (Neumann's triangle).  With vectorial
  transmission a ``V_x`` stays (``-gamma (1 + cos theta_Y)`` on a flat
  solid), carried by the bulk, and ``V_z = 0`` is one equation for the two
  tilts.
* **Split of the tilt** (C5): faces of tensions ``Gamma_wet`` and
  ``Gamma_dry`` on an elastic foundation tilt as
  ``tan theta_SV / tan theta_SL = sqrt(Gamma_wet / Gamma_dry)`` (exact for a
  local foundation; the half-space's membrane problem gives it to 0.2 % at
  3 a from the line with the elastic length 1e3 a, tests/test_corner.py).
"""

import math

import numpy as np

from wetsim.physics import wedge

#: Largest tilt (rad) searched for the soft-limit root: faces steeper than this
#: would close the solid corner below theta_S = pi - 2 * MAX_TILT.
MAX_TILT = 1.5


def effective_tensions(theta_Y, gamma_SV, transmission):
    """``(Gamma_wet, Gamma_dry)``: the far-field tensions of the two faces (T8)."""
    gamma_SL = gamma_SV - math.cos(theta_Y)
    wet = gamma_SV + 1.0 if transmission == "vectorial" else gamma_SL
    return wet, gamma_SV


def corner_force(psi, theta_SL, theta_SV, gamma_wet, gamma_dry):
    """``V = e_LV + Gamma_wet e_wet + Gamma_dry e_dry`` (C2), the unit vectors pointing away
    from the line: ``e_LV`` at direction ``psi``, the faces tilted by ``theta_SL`` (wet, x < 0)
    and ``theta_SV`` (dry) below the undeformed surface."""
    e_lv = np.array([math.cos(psi), math.sin(psi)])
    e_wet = np.array([-math.cos(theta_SL), -math.sin(theta_SL)])
    e_dry = np.array([math.cos(theta_SV), -math.sin(theta_SV)])
    return e_lv + gamma_wet * e_wet + gamma_dry * e_dry


def liquid_direction(theta_L, theta_SL):
    """Direction angle ``psi`` of the far liquid-vapour ray at the liquid angle ``theta_L``
    against a wet face tilted by ``theta_SL``."""
    return math.pi + theta_SL - theta_L


def tilt_ratio(gamma_wet, gamma_dry):
    """``tan theta_SV / tan theta_SL = sqrt(Gamma_wet / Gamma_dry)`` (C5)."""
    return math.sqrt(gamma_wet / gamma_dry)


def dry_tilt(theta_SL, ratio):
    """The dry face's tilt that goes with the wet face's, by (C5)."""
    return math.atan(ratio * math.tan(theta_SL))


def vertical_balance_root(theta_L_of_solid_angle, gamma_wet, gamma_dry, ratio):
    """``(theta_L, theta_S, theta_SL, theta_SV)`` with ``V_z = 0`` (C4) and the tilts
    split by ``ratio``; the liquid angle against the corner's wet face is
    ``theta_L_of_solid_angle(theta_S)``."""
    def vertical(theta_SL):
        theta_SV = dry_tilt(theta_SL, ratio)
        theta_L = theta_L_of_solid_angle(math.pi - theta_SL - theta_SV)
        return corner_force(liquid_direction(theta_L, theta_SL), theta_SL, theta_SV,
                            gamma_wet, gamma_dry)[1]

    upper = math.atan(math.tan(MAX_TILT) / max(1.0, ratio))
    from scipy.optimize import brentq  # here: the DFT's jobs need no root finder

    theta_SL = brentq(vertical, 0.0, upper, xtol=1e-15, rtol=4 * np.finfo(float).eps)
    theta_SV = dry_tilt(theta_SL, ratio)
    theta_S = math.pi - theta_SL - theta_SV
    return theta_L_of_solid_angle(theta_S), theta_S, theta_SL, theta_SV


def vectorial_soft_limit(theta_Y, gamma_SV, theta_L=None, split=True):
    """Corner angles of the vectorial model's soft limit: ``V_z = 0`` (C4).

    ``split`` takes the tilts as (C5); ``split=False`` takes them equal, as
    the paper's eq. 8 does.  The liquid angle against the corner's wet face is
    ``theta_L`` if given (a measured or modelled value); otherwise eq. 3 (W1)
    at the corner's solid angle, the paper's assumption that the liquid sees
    one wedge from the scale a to the corner.  Returns ``(theta_L, theta_S,
    theta_SL, theta_SV)``.
    """
    gamma_wet, gamma_dry = effective_tensions(theta_Y, gamma_SV, "vectorial")
    ratio = tilt_ratio(gamma_wet, gamma_dry) if split else 1.0
    if theta_L is None:
        def liquid(theta_S):
            return float(wedge.liquid_angle(theta_S, theta_Y))
    else:
        def liquid(theta_S):
            return theta_L
    return vertical_balance_root(liquid, gamma_wet, gamma_dry, ratio)


def normal_soft_limit(theta_Y, gamma_SV):
    """Corner angles of the normal model's soft limit: Neumann's triangle (W11), ``V = 0``,
    turned so that its tilts split as (C5).  Returns ``(theta_L, theta_S, theta_SL,
    theta_SV)``; the paper's eq. 7 takes the same triangle with equal tilts."""
    theta_L, theta_S = wedge.neumann_angles(theta_Y, gamma_SV)
    ratio = tilt_ratio(*effective_tensions(theta_Y, gamma_SV, "normal"))
    opening = math.pi - theta_S          # theta_SL + theta_SV
    from scipy.optimize import brentq  # here: the DFT's jobs need no root finder

    theta_SL = brentq(lambda t: math.tan(opening - t) - ratio * math.tan(t), 0.0, opening,
                      xtol=1e-15)
    return theta_L, theta_S, theta_SL, opening - theta_SL


def window_sum(x, values, half_width):
    """Trapezoidal integral of nodal ``values`` (N, k), per unit x, over ``|x| <= half_width``."""
    inside = np.abs(x) <= half_width
    xs, vs = x[inside], values[inside]
    return 0.5 * np.sum(np.diff(xs)[:, None] * (vs[1:] + vs[:-1]), axis=0)


def face_tilts(x, surface, distance):
    """``(theta_SL, theta_SV)``: local inclinations below the undeformed surface of the wet
    and the dry face at ``x = -distance`` and ``+distance`` (the slope of the polyline
    ``surface`` (N, 2) on its segment there)."""
    slopes = np.diff(surface[:, 1]) / np.diff(surface[:, 0])
    middle = 0.5 * (x[1:] + x[:-1])
    wet = np.interp(-distance, middle, slopes)
    dry = np.interp(distance, middle, slopes)
    return math.atan(wet), -math.atan(dry)
