"""The continuum elastocapillary ridge: a linear-elastic layer whose surface has tension,
pulled by the liquid's line force (docs/theory.md section 4.7, (R1)-(R6)); the pull the
ridge's own tip balances (R7); a finite drop, two lines and its Laplace pressure (R8).

No DFT: the liquid acts only through its line force, the pull ``gamma (-cos theta_L,
sin theta_L)`` of its liquid-vapour interface at the angle ``theta_L`` to the undeformed
surface (the liquid on x < 0), concentrated on the line or spread over a Lorentzian of
half-width ``spread`` (a).  The solid's surface is a membrane of tension ``Gamma_wet``
(x < 0) and ``Gamma_dry`` (T8); the tension's jump at the line is the horizontal force
the surface passes to the bulk beside the liquid's (R2).  The solid is linear-elastic and
answers the tractions through the same influence matrix (E7) as the coupled DFT solver's
(:mod:`wetsim.kernels.layer`).  The membrane (:class:`Membrane`) is linear in its
slopes, its traction ``d/dx (Gamma du_z/dx)`` (R1, the theory experiments fit), or keeps
their inclination (R1a), the coupled solver's continuum stress, solved by Newton.

Units: lengths in a, tensions and forces in gamma, softness gamma/(E a); the results
hold on any scale through the elastocapillary length ``3 softness Gamma / 2`` (R3).
"""

import math
from dataclasses import dataclass

import numpy as np

from wetsim.kernels.layer import influence_matrix, node_weights
from wetsim.physics.wedge import liquid_angle

#: Half-space: the nodes reach this many elastocapillary lengths (R6); ten times more moves
#: the profile below the tip by a few 1e-7 of its depth.
HALF_SPACE_REACH = 1000.0
#: Layer: the nodes reach this many decay lengths of the ridge (R6), where the layer's
#: response has fallen to exp(-0.74 REACH).
REACH = 12.0
#: Layer: the profile is given out to this many thicknesses at least (beyond REACH decay
#: lengths its nodes grow apart again: the surface there is flat to 1e-4 of the height).
PROFILE_REACH_IN_H = 100.0
#: Layer: the largest node spacing, in thicknesses h (R6).
LAYER_SPACING = 0.25
#: The exact membrane (R1a): Newton, its steps halved while they do not lower the
#: residual, stops at this residual relative to the height (well above the round-off of
#: the influence matrix times the softness), or gives up after MAX_NEWTON iterations.
NEWTON_TOLERANCE = 1e-9
MAX_NEWTON = 50
#: Halvings of a Newton step that does not lower the residual; where none does, a residual
#: below ROUND_OFF_FLOOR of the height is the floor of round-off (the softness times the
#: influence matrix times the tractions of nodes 1e-6 a apart), and is accepted.
MAX_HALVINGS = 30
ROUND_OFF_FLOOR = 1e-6


class MembraneNotConverged(ValueError):
    """The exact membrane's Newton did not reach its tolerance: ``status`` says how it
    stopped (``max_iterations`` or ``stagnation``, the names of
    :data:`wetsim.cases.status.STATUSES`), ``residual`` where (a), after ``iterations``."""

    def __init__(self, message, status, residual, iterations):
        super().__init__(message)
        self.status, self.residual, self.iterations = status, residual, iterations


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
    resolve the layer's response to the tension), and on, growing again, to
    ``PROFILE_REACH_IN_H`` thicknesses.  Returns ``(x, c)``."""
    if math.isinf(h_over_a):
        extent = max(resolution.extent,
                     HALF_SPACE_REACH * elastocapillary_length(softness, tension))
        s = resolution.arclengths(resolution.solid_growth_ratio, extent)
    else:
        decay = max(h_over_a, (softness * tension * h_over_a ** 3) ** 0.25)
        s = resolution.arclengths(resolution.solid_growth_ratio,
                                  max(REACH * decay, PROFILE_REACH_IN_H * h_over_a),
                                  capped_until=REACH * decay, cap=LAYER_SPACING * h_over_a)
    return np.concatenate([-s[:0:-1], s]), len(s) - 1


@dataclass(frozen=True)
class ContinuumRidge:
    """The surface displacement ``(u_x, u_z)`` (a) at the material nodes ``x`` (a), the
    line at node ``c``; the membrane that carries the tensions and the bulk force that
    raised it; the Newton iterations of an exact membrane (0 for the linear one) and the
    largest residual of (R1) or (R1a) at the solution (a)."""

    x: np.ndarray
    c: int
    u_x: np.ndarray
    u_z: np.ndarray
    membrane: "Membrane"
    force: tuple        # (F_x, F_z), the net force on the bulk (R2), gamma
    iterations: int = 0
    residual: float = 0.0

    @property
    def height(self):
        """The tip's height above the undeformed surface (a); on the half-space it is
        measured in the gauge of the solve (:func:`solve_ridge`), so compare profiles."""
        return float(self.u_z[self.c])

    def profile(self):
        """``u_z(x) - u_z(0)``: the ridge below its tip (a), in every gauge."""
        return self.u_z - self.u_z[self.c]

    def tip(self, distance):
        """``(theta_SL, theta_SV)``: the faces' tilt angles on chords of ``distance`` from
        the tip (:meth:`slopes`)."""
        return tuple(math.atan(tilt) for tilt in self.slopes(distance))

    def slopes(self, distance):
        """``(wet, dry)`` tilts of the two faces: the chords from the tip to the surface at
        ``-distance`` and ``+distance`` (linear between nodes), positive when the surface
        falls away from the tip (the tilts of (C5))."""
        tip = self.x[self.c]
        wet, dry = np.interp([tip - distance, tip + distance], self.x, self.u_z)
        return (self.height - wet) / distance, (self.height - dry) / distance

    def tension_force(self):
        """The net force ``(F_x, F_z)`` of the membrane's tension on the bulk, ``sum_j w_j
        t_j``: zero (R4) by the weak form of the tension; a check of the solve."""
        return tuple(float(node_weights(self.x) @ t) for t in self.membrane.traction(self.u_z))


class Membrane:
    """The solid's surface as a membrane of tension ``Gamma_wet`` (x < 0, or on the segments
    ``wet``) and ``Gamma_dry`` on the nodes ``x`` (line at node ``c``), and the traction it
    passes to the bulk (R1): per hat ``phi_i`` the weak form ``-int phi_i' Gamma e dx`` over its
    integral ``w_i``, ``e`` the segment's direction less the flat one.  ``exact``: ``e =
    (cos phi - 1, sin phi)`` of the segment's inclination ``phi`` (R1a), the traction of
    the coupled solver's continuum stress (T1); otherwise its small-slope form ``(0,
    u_z')``.  Summed with the weights ``w`` every traction vanishes: the tension passes no
    net force (R4)."""

    def __init__(self, x, c, gamma_wet, gamma_dry, exact=False, wet=None):
        if not (gamma_wet > 0 and gamma_dry > 0):
            raise ValueError(f"the membrane's tensions must be positive, got "
                             f"Gamma_wet = {gamma_wet!r}, Gamma_dry = {gamma_dry!r}")
        self.x, self.c, self.exact = x, c, exact
        self.gamma_wet, self.gamma_dry = gamma_wet, gamma_dry
        n = len(x)
        wet = np.arange(n - 1) < c if wet is None else wet
        self.gamma = np.where(wet, gamma_wet, gamma_dry)
        self.steps, self.weights = np.diff(x), node_weights(x)
        self.linear = self.flux_operator(self.gamma)          # T of (R1)

    def slopes(self, u_z):
        """The segments' slopes ``u_z'``."""
        return np.diff(u_z) / self.steps

    def divergence(self, flux):
        """The hat loads of segment fluxes: ``-int phi_i' flux dx / w_i``."""
        return (np.append(flux, 0.0) - np.insert(flux, 0, 0.0)) / self.weights

    def flux_operator(self, coefficients):
        """The :class:`Tridiagonal` operator ``u_z -> divergence(coefficients u_z')``."""
        a = coefficients / self.steps
        main = -(np.append(a, 0.0) + np.insert(a, 0, 0.0)) / self.weights
        return Tridiagonal(a / self.weights[1:], main, a / self.weights[:-1])

    def traction(self, u_z):
        """``(t_x, t_z)`` (gamma/a) at the nodes for the heights ``u_z``."""
        if not self.exact:
            return np.zeros(len(u_z)), self.linear @ u_z
        slope = self.slopes(u_z)
        secant = np.sqrt(1.0 + slope ** 2)
        return (self.divergence(self.gamma * (1.0 / secant - 1.0)),
                self.divergence(self.gamma * slope / secant))

    def derivatives(self, u_z):
        """``(dt_x/du_z, dt_z/du_z)`` of :meth:`traction`, each :class:`Tridiagonal`."""
        if not self.exact:
            return self.flux_operator(np.zeros(len(self.steps))), self.linear
        slope = self.slopes(u_z)
        cubed = (1.0 + slope ** 2) ** 1.5
        return (self.flux_operator(-self.gamma * slope / cubed),
                self.flux_operator(self.gamma / cubed))


@dataclass(frozen=True)
class Tridiagonal:
    """A tridiagonal ``n x n`` operator by its diagonals (``lower[i]`` at ``(i+1, i)``,
    ``upper[i]`` at ``(i, i+1)``): the membrane's operators, applied in O(n) and multiplied
    from the left by a dense matrix in O(n^2)."""

    lower: np.ndarray
    main: np.ndarray
    upper: np.ndarray

    def __matmul__(self, u):
        result = self.main * u
        result[:-1] += self.upper * u[1:]
        result[1:] += self.lower * u[:-1]
        return result

    def left_product(self, matrix):
        """``matrix @ self`` for a dense ``matrix``."""
        product = matrix * self.main
        product[:, 1:] += matrix[:, :-1] * self.upper
        product[:, :-1] += matrix[:, 1:] * self.lower
        return product

    def toarray(self):
        return np.diag(self.main) + np.diag(self.upper, 1) + np.diag(self.lower, -1)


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
                matrix=None, exact=False):
    """The continuum ridge (R1) on the nodes ``x`` (line at node ``c``) under the bulk force
    ``force = (F_x, F_z)`` (gamma; (R2), :func:`bulk_force`) spread by :func:`line_load`:
    ``u = softness M (t_load + t_membrane(u_z))`` with the :class:`Membrane`'s traction and
    ``M`` the influence matrix (E7) at unit softness on ``x``, ``matrix`` if given (a
    coupled solver's own), else the layer's of thickness ``h_over_a`` (``inf``: the
    half-space, gauged at the last node).  The linear membrane takes one linear solve for
    ``u_z``; the ``exact`` one (R1a) Newton's method from it, to ``NEWTON_TOLERANCE`` of
    the height (:class:`MembraneNotConverged` if it does not get there).  Then ``u_x``."""
    membrane = Membrane(x, c, gamma_wet, gamma_dry, exact)
    if matrix is None:
        matrix = layer_matrix(x, h_over_a)
    F_x, F_z = force
    load = (line_load(x, c, F_x, spread), line_load(x, c, F_z, spread))
    u_x, u_z, iterations, residual = solve_surface(softness * matrix, membrane, load)
    return ContinuumRidge(x, c, u_x, u_z, membrane, (F_x, F_z), iterations, residual)


def layer_matrix(x, h_over_a):
    """The influence matrix (E7) at unit softness on ``x`` (the half-space gauged at the
    last node)."""
    return influence_matrix(x, h_over_a, 1.0, ref_length=float(x[-1]))


def solve_surface(M, membrane, load, start=None):
    """``(u_x, u_z, iterations, residual)``: the surface under the nodal tractions ``load =
    (t_x, t_z)`` and the membrane's, ``u = M (load + t_membrane(u_z))`` (R1) with ``M`` the
    influence matrix scaled by the softness; Newton's method for the exact membrane (R1a)
    from the heights ``start`` (default: the linear membrane's), each step halved while it
    does not lower the residual."""
    n = len(membrane.x)
    M_xx, M_xz, M_zx, M_zz = M[:n, :n], M[:n, n:], M[n:, :n], M[n:, n:]
    load_x, load_z = load
    if start is None or not membrane.exact:
        u_z = np.linalg.solve(np.eye(n) - membrane.linear.left_product(M_zz),
                              M_zx @ load_x + M_zz @ load_z)
    else:
        u_z = start

    def residual_of(u):
        t_x, t_z = membrane.traction(u)
        return u - M_zx @ (load_x + t_x) - M_zz @ (load_z + t_z)

    iterations = 0
    residual = residual_of(u_z)
    while membrane.exact:
        size = np.max(np.abs(residual))
        if size <= NEWTON_TOLERANCE * max(1.0, np.max(np.abs(u_z))):
            break
        if iterations == MAX_NEWTON:
            raise MembraneNotConverged(f"the exact membrane's Newton did not converge in "
                                       f"{MAX_NEWTON} iterations (residual {size:.3g} a)",
                                       "max_iterations", size, iterations)
        d_x, d_z = membrane.derivatives(u_z)
        step = np.linalg.solve(np.eye(n) - d_x.left_product(M_zx) - d_z.left_product(M_zz),
                               residual)
        for _ in range(MAX_HALVINGS):   # backtracking: the full step first, halved while it
            trial = u_z - step          # does not lower the residual
            trial_residual = residual_of(trial)
            if np.max(np.abs(trial_residual)) < size:
                break
            step = 0.5 * step
        else:                           # no step lowers it: the round-off floor, if small
            if size <= ROUND_OFF_FLOOR * max(1.0, np.max(np.abs(u_z))):
                break
            raise MembraneNotConverged(f"the exact membrane's Newton stalls at the residual "
                                       f"{size:.3g} a", "stagnation", size, iterations)
        u_z, residual = trial, trial_residual
        iterations += 1
    t_x, t_z = membrane.traction(u_z)
    u_x = M_xx @ (load_x + t_x) + M_xz @ (load_z + t_z)
    return u_x, u_z, iterations, float(np.max(np.abs(residual)))


# -- the liquid angle at the tip, and the drop ----------------------------------------

def tip_mismatch(pull, theta_SL, theta_SV, theta_Y):
    """The liquid's angle at the tip, ``pull + theta_SL``, less eq. 3's at the tip's solid
    angle ``pi - theta_SL - theta_SV`` (R7): zero when the liquid leaves the tip at the
    angle the solid's wedge selects."""
    return pull + theta_SL - float(liquid_angle(math.pi - theta_SL - theta_SV, theta_Y))


#: The tip's balance (R7): the bracket of the pull (rad) and its tolerance.
PULL_BRACKET = (0.02, math.pi - 0.02)
PULL_TOLERANCE = 1e-10
#: A drop's Newton starts from the ridge of the nearest pull tried within this many rad
#: (Brent's late steps), else from the linear membrane's.
WARM_START = 0.05


def balanced_pull(ridge_of, theta_Y, distance):
    """``(pull, ridge)``: the pull whose ridge ``ridge_of(pull)`` meets the tip's balance
    (R7) on chords of ``distance``, by Brent's method over :data:`PULL_BRACKET`; a
    ValueError where the bracket holds no root."""
    ridges = {}      # Brent's method returns a pull it has tried: its ridge is kept

    def mismatch(pull):
        ridges[pull] = ridge_of(pull)
        return tip_mismatch(pull, *ridges[pull].tip(distance), theta_Y)

    from scipy.optimize import brentq  # here: a DFT job imports this module for the ridge
                                       # it is compared with, and needs no root finder
    pull = brentq(mismatch, *PULL_BRACKET, xtol=PULL_TOLERANCE)
    return pull, ridges[pull] if pull in ridges else ridge_of(pull)


def drop_nodes(resolution, softness, h_over_a, tension, half_width):
    """Material abscissae of a drop's surface, symmetric about its axis (x = 0), graded by
    the resolution's rule (M3) from both lines at ``+-half_width``: outwards as
    :func:`ridge_nodes` grades a single line's (on to at least four half-widths), towards
    the axis on a layer at most ``LAYER_SPACING`` thicknesses apart.  Returns ``(x, c)``,
    ``c`` the node of the line at ``+half_width``."""
    line, c = ridge_nodes(resolution, softness, h_over_a, tension)
    outer = line[c:]                     # the single line's nodes from the line outwards
    if outer[-1] < 4.0 * half_width:
        outer = np.append(outer, 4.0 * half_width)
    cap = math.inf if math.isinf(h_over_a) else LAYER_SPACING * h_over_a
    inner = resolution.arclengths(resolution.solid_growth_ratio, half_width,
                                  capped_until=half_width, cap=cap)
    inner, outer = half_width - inner, half_width + outer
    right = np.unique(np.concatenate([np.maximum(inner, 0.0), outer]))
    x = np.concatenate([-right[:0:-1], right])
    return x, len(right) - 1 + int(np.searchsorted(right, half_width))


def drop_load(x, c, half_width, theta, gamma_wet, gamma_dry):
    """Nodal tractions ``(t_x, t_z)`` (gamma/a) of a drop of apparent angle ``theta`` (to the
    undeformed surface): at each line the liquid's pull and the tension's jump (R2),
    mirrored, and on the wet surface the Laplace pressure ``sin(theta)/half_width`` (R8),
    pushing down (its horizontal part on the tilted surface, the pressure times the slope,
    is left out as in the linear theory).  The vertical loads add up to zero."""
    w = node_weights(x)
    left = len(x) - 1 - c
    f_x = -math.cos(theta) + gamma_dry - gamma_wet
    load_x, load_z = np.zeros(len(x)), np.zeros(len(x))
    load_x[c], load_x[left] = f_x / w[c], -f_x / w[left]
    load_z[c] = load_z[left] = math.sin(theta) / w[c]
    wet_length = np.where(np.abs(x) < half_width, w, 0.0)    # the wet part of each hat
    wet_length[[c, left]] = 0.5 * (x[c] - x[c - 1])
    load_z -= math.sin(theta) / half_width * wet_length / w
    return load_x, load_z


@dataclass(frozen=True)
class ContinuumDrop:
    """A drop's ridge (the surface ``u_z`` at the nodes ``x``, lines at ``c`` and its
    mirror image) and its apparent angle ``theta`` (the liquid-vapour arc's to the
    undeformed surface), from the tip's balance (R7)."""

    ridge: ContinuumRidge
    half_width: float
    theta: float

    @property
    def laplace_pressure(self):
        """``gamma sin(theta) / R`` (gamma/a): the pressure of the arc through the lines."""
        return math.sin(self.theta) / self.half_width

    @property
    def dimple_depth(self):
        """How far the surface under the axis sinks below the far surface (a; a layer)."""
        return float(-self.ridge.u_z[len(self.ridge.x) // 2])

    def vertical_force(self):
        """The net vertical load on the solid, the lines' pull and the pressure (R8): zero
        to round-off, a check of the loads."""
        membrane = self.ridge.membrane
        load = drop_load(self.ridge.x, self.ridge.c, self.half_width, self.theta,
                         membrane.gamma_wet, membrane.gamma_dry)
        return float(node_weights(self.ridge.x) @ load[1])


def solve_drop(softness, h_over_a, gamma_wet, gamma_dry, theta_Y, half_width, x, c,
               distance, exact=True):
    """The continuum drop (R8): the surface under its two lines and Laplace pressure, its
    apparent angle the one whose tip meets eq. 3 on chords of ``distance`` (R7)."""
    matrix = softness * layer_matrix(x, h_over_a)
    wet = np.abs(0.5 * (x[:-1] + x[1:])) < half_width
    membrane = Membrane(x, c, gamma_wet, gamma_dry, exact, wet=wet)

    last = {}        # the nearest pull's heights: Newton's start within WARM_START rad

    def ridge_of(theta):
        load = drop_load(x, c, half_width, theta, gamma_wet, gamma_dry)
        near = min(last, key=lambda other: abs(other - theta), default=None)
        start = last[near] if near is not None and abs(near - theta) < WARM_START else None
        u_x, u_z, iterations, residual = solve_surface(matrix, membrane, load, start)
        last[theta] = u_z
        force = (load[0][c] * node_weights(x)[c], math.sin(theta))
        return ContinuumRidge(x, c, u_x, u_z, membrane, force, iterations, residual)

    theta, ridge = balanced_pull(ridge_of, theta_Y, distance)
    return ContinuumDrop(ridge, half_width, theta)
