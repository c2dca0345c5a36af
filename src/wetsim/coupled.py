"""Self-consistent liquid interface and elastic solid (paper Figs. 1 and 4).

The capillary effect (:mod:`wetsim.interface`: the liquid-vapour
equilibrium on a given solid shape), the capillary stress on the solid
(:mod:`wetsim.stress`) and the elastic response (:mod:`wetsim.elastic`)
are solved together by Newton's method:

    R_L = I_L + beta I_S - 8/3 = 0          at the liquid-vapour nodes,
    R_S = u / softness - G t(u, interface)  at the solid nodes,

``u = (u_x, u_z)`` the surface displacement on fixed material nodes ``x``
(the contact line is the material point x = 0), ``G`` the influence
matrix of the layer (or half-space) for unit softness, ``t`` the traction
per unit undeformed length (docs/theory.md section 4, (T1)): ``t = -sigma_s (-Z', X')``
for the surface ``(X, Z)``.  By default the surface is the height profile
``(x, u_z)`` of the paper (``delta h(x)``, both traction components acting
through the kernel); ``horizontal_displacement`` also moves it by ``u_x``
(with vectorial transmission that folds the surface near the line for
softness above a few: the line force gamma (1 + cos theta_Y) displaces it
by many a, far outside linear elasticity).

``sigma_s`` is the DFT stress (eq. hap) where the solid nodes resolve the
cut-off (``|x| <= dft_extent``, spacing <= a/4).  Beyond, where a polyline
node would act as a corner at scale a and add a spurious tension, eq. (hap)
is split exactly into the solid's self term, which takes its continuum
form ``gamma_SV kappa`` (dry) or ``gamma_SL kappa`` (wet; supplement eqs.
laplaceSVll, laplaceSLll), and the interaction with the distant liquid
(dry) or vapour (wet), kept exact out to ``NEAR_FIELD_EXTENT``.  Vectorial
transmission adds ``-d(F t)/dx`` (:mod:`wetsim.transmission`).

The Jacobian is exact for the DFT blocks and the far-ray angle
(boundary-motion derivatives of :mod:`wetsim.domain`), local finite
differences for the continuum stress and the normals.
:mod:`wetsim.continuation` follows the solution from the rigid state.
"""

import math
from dataclasses import dataclass, field

import numpy as np

from wetsim import geometry
from wetsim.assembly import Domain, InterfaceSystem
from wetsim.domain import (domain_integral, ray_turn_derivative, vertex_deficit,
                            vertex_derivatives)
from wetsim.elastic import influence_matrix
from wetsim.interface import (FLAT_BOUNDARY_POTENTIAL, FreeInterface, LiquidInterface,
                              SolidShape, liquid_vapour)
from wetsim.potentials import beta as liquid_solid_ratio
from wetsim.stress import stress_coefficients
from wetsim.transmission import depth_integral, depth_rule, surface_frames, vectorial_traction

#: Solid nodes extend to this many layer thicknesses (the layer response
#: decays like exp(-0.74 |x|/h)), and at least to the interface extent.
SOLID_EXTENT_IN_H = 12.0
#: Half-space: solid extent in units of the interface extent (gauge point).
HALF_SPACE_EXTENT = 10.0
#: DFT stress where the solid nodes resolve a: within ``resolution.dft_extent``
#: of the line (6 a by default) and where the node spacing is at most
#: DFT_MAX_SPACING (a); the continuum Laplace stress elsewhere.
DFT_MAX_SPACING = 0.25
#: Beyond the DFT region only the solid's self-interaction (its curvature
#: term) takes the continuum form; the interaction with the distant liquid
#: (dry side) or vapour (wet side) stays exact out to this distance, a.
NEAR_FIELD_EXTENT = 50.0
#: Vectorial transmission: F by its depth integral out to this distance (a),
#: its flat limits beyond (F differs from them by about beta a^2/(4 x^2));
#: 12 a and 50 a give the same angles to 1e-5 rad at softness 10.
DEPTH_EXTENT = 12.0
#: Finite-difference step for the local (continuum, normal) derivatives, a.
LOCAL_STEP = 1e-7
#: Depth quadrature of F in the coupled solver (52 nodes); the angles agree
#: to 1e-5 rad with the 81-node rule (order 4, 8 panels on [0, 1]).
DEPTH_RULE = depth_rule(order=3, near_panels=6, cut_doublings=6)
#: Solid nodes per block when the depth-line derivatives are contracted.
DEPTH_CHUNK = 16

LEFT = np.array([-1.0, 0.0])
RIGHT = np.array([1.0, 0.0])


@dataclass(frozen=True)
class Fields:
    """The state of one ``z`` and the fields that the residual and the Jacobian share."""

    angles: np.ndarray      # interface segment directions + far ray, rad
    u: np.ndarray           # (N_s, 2) displacement, a
    P: np.ndarray           # (N_s, 2) solid surface nodes, a
    lv: np.ndarray          # interface nodes, a
    liquid: object          # the liquid's Boundary
    solid: object           # the solid's Boundary
    r_L: np.ndarray         # interface residual I_L + beta I_S - 8/3
    sigma: np.ndarray       # surface stress at the solid nodes, gamma/a
    F: np.ndarray           # depth field (vectorial transmission), else None
    origin: np.ndarray      # (2,) the frame of the boundaries: (0, height of the line)
    dp: float = 0.0         # Laplace pressure, gamma/a (a drop's; 0 for the wedge)


@dataclass
class CoupledSolution:
    """State of the coupled problem and its diagnostics."""

    angles: np.ndarray          # interface segment directions + far ray, rad
    u: np.ndarray               # (N_s, 2) displacement of the solid nodes, a
    residual: float
    iterations: int
    converged: bool
    wall_time: float
    history: list = field(default_factory=list)
    continuation_steps: int = 0     # steps of the continuation in softness
    folds: int = 0                  # turning points of the branch passed on the way
    stop: str = "converged"         # why it stopped (wetsim.status.STATUSES, continuation_stalled)
    softness_reached: float = 0.0   # last softness of the branch solved on the way


class CoupledProblem:
    """Liquid interface and elastic solid at one softness, layer thickness and resolution."""

    def __init__(self, theta_Y, gamma_SV, softness, h_over_a, resolution,
                 transmission="normal", horizontal_displacement=False):
        self._set_model(theta_Y, gamma_SV, softness, resolution, transmission,
                        horizontal_displacement)
        dft_extent = resolution.dft_extent
        self.free = FreeInterface(np.diff(resolution.arclengths()))
        if math.isinf(h_over_a):
            extent = HALF_SPACE_EXTENT * resolution.extent
        else:
            extent = max(resolution.extent, SOLID_EXTENT_IN_H * h_over_a)
        s = resolution.arclengths(resolution.solid_growth_ratio, extent, capped_until=dft_extent,
                                  cap=DFT_MAX_SPACING)
        # the contact line is node c, at x = 0
        self._elastic_surface(np.concatenate([-s[:0:-1], s]), len(s) - 1, h_over_a, extent,
                              dft_extent)
        self.n_angles = self.free.n_unknowns
        ns, nl = self.n_solid, len(self.free.steps)
        # the DFT part, a declaration (wetsim.assembly): the solid's faces are driven by
        # the displacement, the points are the solid nodes, then the interface's
        self.system = InterfaceSystem(
            None, {"lv": self.free}, {},
            (Domain("liquid", "wet", "lv"), Domain("solid", "dry", "wet")),
            (liquid_vapour(self.beta),), driven={"wet": self.c, "dry": ns - 1 - self.c},
            layout={"origin": self.c, "wet": np.arange(self.c - 1, -1, -1),
                    "dry": np.arange(self.c + 1, ns), "lv": ns + np.arange(nl),
                    "n_points": ns + nl})
        self.potential_coefficients = {"liquid": self.c_L, "solid": self.c_S}
        self._fields = None     # (z, Fields) of the last state asked for

    def _set_model(self, theta_Y, gamma_SV, softness, resolution, transmission,
                   horizontal_displacement):
        """The physical parameters, the tensions that follow from them and the resolution."""
        self.theta_Y = theta_Y
        self.transmission = transmission
        self.horizontal_displacement = horizontal_displacement
        self.gamma_SV = gamma_SV
        self.gamma_SL = gamma_SV - math.cos(theta_Y)
        self.beta = float(liquid_solid_ratio(theta_Y))
        self.softness = softness
        self.resolution = resolution

    def _elastic_surface(self, x, c, h_over_a, extent, dft_extent, deficit=False):
        """The solid's material nodes ``x`` (the contact line node ``c`` at x = 0, the
        liquid at x < 0), where the DFT (within ``dft_extent`` of the line) and the
        continuum stress act, their tensions, the influence matrix and the coefficients of
        the stress (docs/theory.md section 5).  ``deficit``: the DFT nodes beyond
        the line's neighbours take the polygon's vertex deficit (D16) out of their stress."""
        self.x, self.c = x, c
        self.n_solid = len(x)
        self.wet = x < 0.0
        gaps = np.diff(x)
        spacing = np.maximum(np.concatenate([gaps[:1], gaps]), np.concatenate([gaps, gaps[-1:]]))
        self.dft = (np.abs(x) <= dft_extent) & (spacing <= DFT_MAX_SPACING * (1.0 + 1e-9))
        self.tension = np.where(self.wet, self.gamma_SL, self.gamma_SV)
        self.G = self.influence(x, h_over_a, extent)
        self.field = np.abs(x) <= max(NEAR_FIELD_EXTENT, dft_extent)
        self.depth = np.abs(x) <= max(DEPTH_EXTENT, dft_extent)
        self.laplace = ~self.dft
        self.laplace[[0, -1]] = False
        nodes = np.arange(self.n_solid)
        self.deficit_nodes = (deficit & self.dft & (np.abs(nodes - c) >= 2)
                              & (nodes >= 1) & (nodes <= self.n_solid - 2))
        self.local = self.laplace | self.deficit_nodes
        self.c_L, self.c_S, self.c_0 = self._field_coefficients()

    def influence(self, x, h_over_a, extent):
        """The layer's influence matrix at unit softness on the nodes ``x`` (E7)."""
        return influence_matrix(x, h_over_a, 1.0, ref_length=extent)

    # -- geometry --------------------------------------------------------
    def split(self, z):
        return z[:self.n_angles], z[self.n_angles:].reshape(2, self.n_solid).T

    def join(self, angles, u):
        return np.concatenate([angles, u.T.ravel()])

    def surface(self, u):
        """Deformed surface nodes: heights ``u_z`` over the material ``x`` (the paper's
        model), moved by ``u_x`` too when ``horizontal_displacement``."""
        if self.horizontal_displacement:
            return np.column_stack([self.x + u[:, 0], u[:, 1]])
        return np.column_stack([self.x, u[:, 1]])

    def solid_shape(self, P):
        return SolidShape(P[self.c::-1], P[self.c:], LEFT, RIGHT)

    def interface(self, P):
        """The liquid-vapour problem on the current solid shape."""
        return LiquidInterface(self.theta_Y, self.solid_shape(P), self.resolution)

    def _field_coefficients(self):
        """``sigma = c_L I_L + c_S I_S + c_0 (+ tension kappa)`` on the field nodes.

        DFT nodes: eq. (hap).  Beyond, eq. (hap) is rewritten exactly as the
        solid's self term ``-gamma_side (I_S - 8/3)`` (which becomes
        ``gamma_side kappa``) plus ``-beta I_L`` (dry) or ``-(1 - beta) I_V``
        with ``I_V = 16/3 - I_L - I_S`` (wet): only the self term changes.
        """
        wet = self.wet[self.field]
        dft = self.dft[self.field]
        c_L, c_S, c_0 = stress_coefficients(self.theta_Y, self.gamma_SV, wet)
        vapour = 1.0 - self.beta
        near_L = np.where(wet, vapour, -self.beta)
        near_S = np.where(wet, vapour, 0.0)
        near_0 = np.where(wet, -2.0 * vapour * FLAT_BOUNDARY_POTENTIAL, 0.0)  # -(1-beta) 16/3
        return (np.where(dft, c_L, near_L), np.where(dft, c_S, near_S),
                np.where(dft, c_0, near_0))

    # -- traction --------------------------------------------------------
    def normals(self, P):
        """Outward normal times ds/dx at every node, ``(-Z', X')`` by central differences."""
        tangent = np.empty_like(P)
        tangent[1:-1] = (P[2:] - P[:-2]) / (self.x[2:] - self.x[:-2])[:, None]
        tangent[0] = (P[1] - P[0]) / (self.x[1] - self.x[0])
        tangent[-1] = (P[-1] - P[-2]) / (self.x[-1] - self.x[-2])
        return np.column_stack([-tangent[:, 1], tangent[:, 0]])

    def stress(self, P, boundaries):
        """``sigma_s`` at every solid node: DFT near the line, Laplace beyond.

        ``boundaries``: the domains of :attr:`potential_coefficients` by name."""
        sigma = np.zeros(self.n_solid)
        points = P[self.field]
        potentials = [c * domain_integral(boundaries[name], points)
                      for name, c in self.potential_coefficients.items()]
        sigma[self.field] = sum(potentials[1:], potentials[0]) + self.c_0
        index = np.flatnonzero(self.local)
        sigma[index] += self._local_stress(P[index - 1], P[index], P[index + 1], index)
        return sigma

    def _local_stress(self, before, node, after, index):
        """The stress at the nodes ``index`` that depends on their two neighbours: the
        continuum's ``tension kappa`` (D14), and on DFT nodes ``-tension`` times the vertex
        deficit (D16) of the solid's polygon (the self term ``-tension I_S`` at a vertex
        read as on the smooth surface)."""
        kappa = geometry.menger_curvature(before, node, after)
        return self.tension[index] * np.where(self.laplace[index], kappa,
                                              -vertex_deficit(before, node, after))

    def traction(self, P, liquid, solid):
        """Traction per unit undeformed length ``t = -sigma (-Z', X')``, (N_s, 2).

        With vectorial transmission plus ``-d(F t)/dx`` (:mod:`wetsim.transmission`).
        """
        F = self.depth_field(P, liquid) if self.transmission == "vectorial" else None
        return self._traction(P, self.stress(P, {"liquid": liquid, "solid": solid}), F)

    def _traction(self, P, sigma, F):
        """:meth:`traction` from the stress ``sigma`` and (vectorial) the depth field ``F``."""
        traction = -sigma[:, None] * self.normals(P)
        if F is not None:
            traction += self.vectorial_part(P, F)
        return traction

    def depth_field(self, P, liquid):
        """``F`` at the solid nodes: the depth integral near the line, its flat limit beyond.

        Beyond ``DEPTH_EXTENT`` F is -(1 + cos theta_Y) under the liquid and 0
        on the dry side; with the normal stress ``gamma_SL kappa`` that makes
        the wet surface tension ``gamma_SV + gamma`` (docs/theory.md (T8), (H4)).
        """
        F = np.where(self.wet, -2.0 * self.beta, 0.0)
        tangents, normals = surface_frames(P)
        F[self.depth] = depth_integral(self.theta_Y, liquid, P[self.depth], normals[self.depth],
                                       DEPTH_RULE)
        return F

    def vectorial_part(self, P, F):
        """``-d(F t)/dx`` per unit undeformed length for a given ``F``."""
        return vectorial_traction(self.x, F, surface_frames(P)[0])

    # -- residual and Jacobian -------------------------------------------
    def frame(self, P):
        """``(0, height of the contact line)``: the boundaries are built, and the potentials
        evaluated, in the frame of the line (the potentials do not change under
        translation), so that the coordinates near it keep their digits when the line has
        risen by 1e3 a (:meth:`state`)."""
        return np.array([0.0, P[self.c, 1]])

    def state(self, z):
        """``angles, u, P`` (solid nodes), ``lv`` (interface nodes), the two boundaries (in
        the line's :meth:`frame`) and the frame's origin."""
        angles, u = self.split(z)
        P = self.surface(u)
        origin = self.frame(P)
        local = P - origin
        lines = self.system.polylines(angles, origin=local[self.c],
                                      driven={"wet": (local[self.c::-1], LEFT),
                                              "dry": (local[self.c:], RIGHT)})
        boundaries = self.system.boundaries(lines)
        return (angles, u, P, lines["lv"][0] + origin, boundaries["liquid"],
                boundaries["solid"], origin)

    def fields(self, z):
        """:meth:`state` of ``z`` with ``R_L``, the stress ``sigma`` and (vectorial) ``F``.

        Kept for the last ``z``: Newton asks for the Jacobian at the state whose
        residual it has just evaluated, and both need these fields.
        """
        if self._fields is not None and np.array_equal(self._fields[0], z):
            return self._fields[1]
        angles, u, P, lv, liquid, solid, origin = self.state(z)
        r_L = self.system.equations_at({"lv": (lv - origin, None)},
                                       {"liquid": liquid, "solid": solid})
        sigma = self.stress(P - origin, {"liquid": liquid, "solid": solid})
        F = self.depth_field(P - origin, liquid) if self.transmission == "vectorial" else None
        fields = Fields(angles, u, P, lv, liquid, solid, r_L, sigma, F, origin)
        self._fields = (np.array(z, dtype=float), fields)
        return fields

    def traction_at(self, z):
        """:meth:`traction` of the state ``z``, from its :meth:`fields`."""
        f = self.fields(z)
        return self._traction(f.P, f.sigma, f.F)

    def residual(self, z):
        f = self.fields(z)
        t = self.traction_at(z)
        r_S = f.u.T.ravel() / self.softness - self.G @ t.T.ravel()
        return np.concatenate([f.r_L, r_S])

    def boundaries_of(self, f):
        """The domains of the state ``f`` by name (:attr:`potential_coefficients`)."""
        return {"liquid": f.liquid, "solid": f.solid}

    def interface_rows(self, f):
        """``(d/dx, d/dz, ray)``: the interface equations differentiated with respect to
        every point, and their ray columns (:meth:`wetsim.assembly.InterfaceSystem.point_rows`)."""
        coefficients, _ = self.system.equation_coefficients()
        return self.system.point_rows(self.boundaries_of(f), f.lv - f.origin,
                                      self.system.equation_points(), coefficients)

    def jacobian(self, z):
        """dR/dz: points (solid nodes, then interface nodes 1..N) first, then the chain rule."""
        f = self.fields(z)
        P, liquid, sigma = f.P, f.liquid, f.sigma
        ns, ni = self.n_solid, len(f.r_L)
        n_points = self.system.n_points
        field_points = np.flatnonzero(self.field)

        # interface equations
        rows_x = np.zeros((ni + 2 * ns, n_points))
        rows_z = np.zeros_like(rows_x)
        rows_x[:ni], rows_z[:ni], ray_interface = self.interface_rows(f)

        # traction t = -sigma n: DFT part of sigma exact, local parts by differences
        normal = self.normals(P)
        dsig_x = np.zeros((ns, n_points))
        dsig_z = np.zeros((ns, n_points))
        dsig_x[field_points], dsig_z[field_points], ray_sigma = self.system.point_rows(
            self.boundaries_of(f), P[field_points] - f.origin, field_points,
            self.potential_coefficients)
        self._local_stress_derivatives(P, dsig_x, dsig_z)
        dn = self._normal_derivatives(P)
        dt = np.zeros((2, ns, 2, n_points))       # component, node, coordinate, point
        for comp in range(2):
            dt[comp, :, 0] = -normal[:, comp, None] * dsig_x
            dt[comp, :, 1] = -normal[:, comp, None] * dsig_z
            for offset, (dnx, dnz) in dn.items():
                nodes = np.arange(max(0, -offset), min(ns, ns - offset))
                dt[comp, nodes, 0, nodes + offset] -= sigma[nodes] * dnx[comp][nodes]
                dt[comp, nodes, 1, nodes + offset] -= sigma[nodes] * dnz[comp][nodes]
        if self.transmission == "vectorial":
            self._vectorial_derivatives(P, f.F, dt)
            self._depth_derivatives(P - f.origin, liquid, self.system.vertex_points("liquid")[0],
                                    dt)
        dt = dt.reshape(2 * ns, 2, n_points)
        rows_x[ni:] = -self.G @ dt[:, 0]
        rows_z[ni:] = -self.G @ dt[:, 1]

        # chain rule to the unknowns (the interface hangs on the contact line, node c)
        jac = np.zeros((ni + 2 * ns, self.n_angles + 2 * ns))
        jac[:, :self.n_angles] = self.interface_columns(f, rows_x, rows_z, ray_interface,
                                                        ray_sigma)
        if self.horizontal_displacement:
            jac[:, self.n_angles:self.n_angles + ns] = rows_x[:, :ns]
        jac[:, self.n_angles + ns:] = rows_z[:, :ns]
        jac[ni:, self.n_angles:] += np.eye(2 * ns) / self.softness
        return jac

    def interface_columns(self, f, rows_x, rows_z, ray_interface, ray_sigma):
        """The columns of the interface's unknowns, from the rows differentiated with
        respect to the points (the contact line's share added to its point, in place)."""
        ray = self._ray_column(f.P - f.origin, f.liquid, ray_interface["lv"], ray_sigma["lv"])
        return self.system.chain(rows_x, rows_z, f.angles, {"lv": ray})

    def _ray_column(self, P, liquid, d_lv, d_sigma):
        """dR/d(far-ray angle), exact: the ray turns the liquid's outgoing ray only, which
        moves ``I_L`` at the interface nodes (``d_lv``), the DFT stress at the field nodes
        (``d_sigma``, both from :meth:`wetsim.assembly.InterfaceSystem.point_rows`) and
        (vectorial) ``F``; ``t`` is linear in both."""
        dsigma = np.zeros(self.n_solid)
        dsigma[self.field] = d_sigma
        dF = None
        if self.transmission == "vectorial":
            dF = np.zeros(self.n_solid)
            _, normals = surface_frames(P)
            dF[self.depth] = depth_integral(self.theta_Y, liquid, P[self.depth],
                                            normals[self.depth], DEPTH_RULE,
                                            potential=ray_turn_derivative)
        dt = -dsigma[:, None] * self.normals(P)
        if dF is not None:
            dt += self.vectorial_part(P, dF)
        return np.concatenate([d_lv, -self.G @ dt.T.ravel()])

    def _local_stress_derivatives(self, P, dsig_x, dsig_z):
        """:meth:`_local_stress` differentiated with respect to P_{j-1}, P_j, P_{j+1} by
        central differences."""
        j = np.flatnonzero(self.local)
        stencil = [P[j - 1], P[j], P[j + 1]]
        for offset in range(3):
            for coord, target in ((0, dsig_x), (1, dsig_z)):
                plus = [p.copy() for p in stencil]
                minus = [p.copy() for p in stencil]
                plus[offset][:, coord] += LOCAL_STEP
                minus[offset][:, coord] -= LOCAL_STEP
                derivative = (self._local_stress(*plus, j)
                              - self._local_stress(*minus, j)) / (2 * LOCAL_STEP)
                target[j, j + offset - 1] += derivative

    def _vectorial_derivatives(self, P, F, dt):
        """Add d(-d(F t)/dx)/dP with F frozen (tangents only), by coloured central differences.

        A node's tangent depends on its two neighbours, and the traction on
        the neighbours' tangents: perturbing every fifth node at once keeps
        the columns apart.  The dependence of F on the shape is left out of
        the Jacobian (an inexact Newton; the residual is exact).
        """
        ns = self.n_solid
        nodes = np.arange(ns)
        for owner, coord, change in self._coloured_changes(
                P, 5, lambda moved: self.vectorial_part(moved, F)):
            rows = np.flatnonzero(np.abs(nodes - owner) <= 2)
            for comp in range(2):
                dt[comp, rows, coord, owner[rows]] += change[rows, comp]

    def _coloured_changes(self, P, stride, function):
        """Central differences of ``function(P)`` (one row per node), moving every
        ``stride``-th node at once; yields ``(owner, coord, change)``, ``owner[j]``
        the moved node nearest to node j (the one its row responds to, for
        functions whose rows depend on fewer than ``stride`` neighbours)."""
        ns = self.n_solid
        for colour in range(stride):
            moved = np.arange(colour, ns, stride)
            nearest = np.clip(np.round((np.arange(ns) - colour) / stride).astype(int), 0,
                              len(moved) - 1)
            for coord in range(2):
                plus, minus = P.copy(), P.copy()
                plus[moved, coord] += LOCAL_STEP
                minus[moved, coord] -= LOCAL_STEP
                yield moved[nearest], coord, (function(plus) - function(minus)) / (2 * LOCAL_STEP)

    def _depth_derivatives(self, P, liquid, liquid_points, dt):
        """Add the part of d(-d(F t)/dx)/dY that comes from F's dependence on the shapes.

        ``F_j = -beta sum_q w_q I_L(P_j - z_q n_j)``: boundary motion of the
        liquid (vertex derivatives at the depth points), translation with
        ``P_j`` and rotation of the unit normal ``n_j`` (which depends on
        ``P_(j-1), P_j, P_(j+1)``: coloured central differences).
        """
        ns, n_points = self.n_solid, dt.shape[-1]
        depths, weights = DEPTH_RULE
        _, normals = surface_frames(P)
        nodes = np.flatnonzero(self.depth)
        dF = np.zeros((ns, 2, n_points))
        normal_pull = np.zeros((ns, 2))   # dF_j / d n_j
        for chunk in np.array_split(nodes, max(1, len(nodes) // DEPTH_CHUNK)):
            targets = (P[chunk, None, :] - depths[None, :, None] * normals[chunk, None, :])
            targets = targets.reshape(-1, 2)
            vx, vz = vertex_derivatives(liquid, targets)
            shape = (len(chunk), len(depths), -1)
            dF[chunk[:, None], 0, liquid_points[None, :]] = -self.beta * np.einsum(
                "cqv,q->cv", vx.reshape(shape), weights)
            dF[chunk[:, None], 1, liquid_points[None, :]] = -self.beta * np.einsum(
                "cqv,q->cv", vz.reshape(shape), weights)
            gradient = -np.stack([vx.sum(axis=1), vz.sum(axis=1)], axis=1).reshape(
                len(chunk), len(depths), 2)     # grad I_L = -sum of vertex derivatives
            dF[chunk, :, chunk] += -self.beta * np.einsum("cqk,q->ck", gradient, weights)
            normal_pull[chunk] = self.beta * np.einsum("cqk,q->ck", gradient, weights * depths)
        for owner, coord, change in self._coloured_changes(
                P, 3, lambda moved: surface_frames(moved)[1]):
            near = nodes[np.abs(nodes - owner[nodes]) <= 1]
            dF[near, coord, owner[near]] += np.einsum("jk,jk->j", normal_pull[near], change[near])
        # -d(F t)/dx by central differences: node j feels F at j-1 and j+1
        tangents = surface_frames(P)[0]
        width = np.empty(ns)
        width[1:-1] = self.x[2:] - self.x[:-2]
        for j in range(1, ns - 1):
            for k, sign in ((j + 1, -1.0), (j - 1, 1.0)):
                if self.depth[k]:
                    for comp in range(2):
                        dt[comp, j] += sign * tangents[k, comp] * dF[k] / width[j]

    def _normal_derivatives(self, P):
        """d(normal_j)/d(P_{j+offset}) for the central-difference normals: {offset: (d/dx, d/dz)}."""
        ns = self.n_solid
        width = np.empty(ns)
        width[1:-1] = self.x[2:] - self.x[:-2]
        width[0] = self.x[1] - self.x[0]
        width[-1] = self.x[-1] - self.x[-2]
        inv = 1.0 / width
        zero = np.zeros(ns)
        # normal = (-T_z, T_x); T = (P_{j+1} - P_{j-1}) / width (one-sided at the ends)
        plus = inv.copy()
        minus = -inv.copy()
        own = np.zeros(ns)
        own[0], own[-1] = -inv[0], inv[-1]
        plus[-1], minus[0] = 0.0, 0.0
        out = {}
        for offset, weight in ((1, plus), (-1, minus), (0, own)):
            # d normal / d x_p = (0, weight); d normal / d z_p = (-weight, 0)
            out[offset] = ((zero, weight), (-weight, zero))
        return out

    def displacement_gradient(self, u):
        """Largest ``|du_x/dx|``, ``|du_z/dx|`` on the surface: linear elasticity assumes it small."""
        return float(np.max(np.abs(np.diff(u, axis=0)) / np.diff(self.x)[:, None]))

    # -- initial state ----------------------------------------------------
    def sampled(self, other, z):
        """The state of this problem nearest to the state ``z`` of ``other``, the same case
        at another resolution (a starting guess for Newton): the interface resampled at
        this problem's arclengths (:meth:`wetsim.interface.FreeInterface.sampled`), the
        displacement linearly at its solid nodes."""
        angles, u = other.split(z)
        u_here = np.column_stack([np.interp(self.x, other.x, u[:, k]) for k in range(2)])
        return self.join(self.free.sampled(angles, other.free), u_here)

    def rigid_start(self):
        """Initial state: the equilibrium interface on the undeformed solid, u = 0."""
        u = np.zeros((self.n_solid, 2))
        problem = self.interface(self.surface(u))
        rigid = problem.solve(problem.straight(self.theta_Y))
        angles = np.concatenate([np.arctan2(*np.diff(rigid.lv, axis=0).T[::-1]),
                                 [rigid.far_angle]])
        return self.join(angles, u)


def contact_angles(problem, solution, ell, start=0.0):
    """theta_L, theta_S, theta_SL, theta_SV measured on the faces' chords between
    arclengths ``start`` and ``ell`` (from the line by default)."""
    P = problem.surface(solution.u)
    solid = problem.solid_shape(P)
    return geometry.contact_angles(solid.wet, solid.wet_direction, solid.dry,
                                   solid.dry_direction,
                                   geometry.direction(solution.angles[-1]), ell, start)
