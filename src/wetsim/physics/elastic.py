"""Self-consistent liquid interface and elastic solid (paper Figs. 1 and 4).

The capillary effect (:mod:`wetsim.physics.interface`: the liquid-vapour
equilibrium on a given solid shape), the capillary stress on the solid
(:mod:`wetsim.physics.stress`) and the elastic response (:mod:`wetsim.kernels.layer`)
are solved together by Newton's method:

    R_L = I_L + beta I_S - 8/3 = 0          at the liquid-vapour nodes,
    R_S = u / softness - G t(u, interface)  at the solid nodes,

(on a solid at finite strain ``G t`` becomes ``D(softness t) / softness``, the nodes'
displacement under the traction: docs/theory.md (S4)),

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
transmission adds ``-d(F t)/dx`` (:mod:`wetsim.physics.transmission`).

The Jacobian is exact for the DFT blocks and the far-ray angle
(boundary-motion derivatives of :mod:`wetsim.kernels.domain`), local finite
differences for the continuum stress and the normals.
:mod:`wetsim.numerics.continuation` follows the solution from the rigid state.

An :class:`ElasticProblem` is composed of two parts: its solid
(:class:`ElasticSolid`: the material nodes, where the DFT and the continuum
stress act, the layer's influence matrix; open on both sides under a wedge, or
mirror-symmetric about an axis under a drop) and its liquid (the free
liquid-vapour interface of a wedge, :class:`WedgeLiquid`; a drop's cap,
:class:`wetsim.physics.elastic_drop.CapLiquid`), which declares its interfaces and
domains to :mod:`wetsim.numerics.assembly`, evaluates its own equations and their
rows, and says which domains the solid's stress reads.  The problem itself is
the same for both: the surface, the stress, the traction and the elastic rows,
and Newton's residual and Jacobian.
"""

import math
from dataclasses import dataclass, replace

import numpy as np

from wetsim.kernels.depth_line import (
    depth_line_derivatives,
    depth_line_integral,
    depth_line_ray_turn,
)
from wetsim.kernels.domain import (
    domain_integral,
    menger_curvature,
    vertex_deficit,
)
from wetsim.kernels.layer import influence_matrix
from wetsim.kernels.potentials import beta as liquid_solid_ratio
from wetsim.numerics import geometry
from wetsim.numerics.assembly import Domain, InterfaceSystem
from wetsim.physics.continuum import HALF_SPACE_REACH, elastocapillary_length
from wetsim.physics.corner import effective_tensions
from wetsim.physics.interface import (
    FLAT_BOUNDARY_POTENTIAL,
    FreeInterface,
    SolidShape,
    liquid_vapour,
)
from wetsim.physics.rigid_wedge import RigidWedgeProblem
from wetsim.physics.stress import stress_coefficients
from wetsim.physics.transmission import (
    depth_rule,
    surface_frames,
    vectorial_traction,
)

#: Beyond the DFT region only the solid's self-interaction (its curvature
#: term) takes the continuum form; the interaction with the distant liquid
#: (dry side) or vapour (wet side) stays exact out to this distance, a.
NEAR_FIELD_EXTENT = 50.0
#: Vectorial transmission: F by its depth integral out to this distance (a),
#: its flat limits beyond (F differs from them by about beta a^2/(4 x^2));
#: 12 a and 50 a give the same angles to 1e-5 rad at softness 10.
DEPTH_EXTENT = 12.0
#: Vectorial transmission: the solid's spacing at the line, out to the core, in units of
#: the interface's ``spacing_at_line`` (docs/theory.md (M3f)); the tip's grading starts
#: from it.
VECTORIAL_SOLID_SPACING = 0.5
#: Finite-difference step for the local (continuum, normal) derivatives, a.
LOCAL_STEP = 1e-7
#: Depth quadrature of F in the coupled solver (52 nodes), for the segments of the liquid's
#: boundary within a of a depth line (the others in closed form, docs/theory.md (T3a)).
DEPTH_RULE = depth_rule(order=3, near_panels=6, cut_doublings=6)

LEFT = np.array([-1.0, 0.0])
RIGHT = np.array([1.0, 0.0])
MIRROR = np.array([-1.0, 1.0])


@dataclass(frozen=True)
class Fields:
    """The state of one ``z`` and the fields that the residual and the Jacobian share."""

    angles: np.ndarray      # the liquid's unknowns (a wedge's: segment directions + far ray)
    u: np.ndarray           # (N_s, 2) displacement, a
    local: np.ndarray       # (N_s, 2) solid surface nodes in the line's frame, a
    interface: np.ndarray   # the liquid's interface nodes in the line's frame, a
    boundaries: dict        # the domains the stress reads, by name (the liquid's coefficients)
    r_L: np.ndarray         # the liquid's equations (a wedge's: I_L + beta I_S - 8/3)
    sigma: np.ndarray       # surface stress at the solid nodes, gamma/a
    F: np.ndarray           # depth field (vectorial transmission), else None
    origin: np.ndarray      # (2,) the frame of the boundaries: the line's surface node
    dp: float = 0.0         # Laplace pressure, gamma/a (a drop's; 0 for the wedge)

    @property
    def P(self):
        """(N_s, 2) solid surface nodes, a."""
        return self.local + self.origin

    @property
    def lv(self):
        """The liquid's interface nodes, a."""
        return self.interface + self.origin

    @property
    def liquid(self):
        """The boundary of the liquid's domain (a wedge's; a drop's ``inside``)."""
        return self.boundaries.get("liquid", self.boundaries.get("inside"))


class ElasticSolid:
    """The elastic solid seen from its surface (docs/theory.md section 5).

    Material nodes ``x`` (the contact line node ``c`` at x = 0, the liquid at x < 0),
    where the DFT (within ``dft_extent`` of the line, on nodes that resolve a) and the
    continuum stress act, their tensions (``gamma_SL`` wet, ``gamma_SV`` dry), the
    influence matrix of the layer at unit softness (E7) and the coefficients of the stress
    (:meth:`field_coefficients`).  ``deficit``: the DFT nodes beyond the line's neighbours
    take the polygon's vertex deficit (D16) out of their stress.  ``symmetric``: the load
    is mirror-symmetric about the axis at node 0 (a drop): the influence matrix folds the
    images onto the nodes, the axis's normal is vertical and its continuum stress comes
    through the mirror image of node 1.  ``response(x, h_over_a)``, if given, builds the
    solid's response to nodal tractions instead of :class:`LinearSurface` of ``G`` (a
    solid at finite strain, docs/theory.md (S4)-(S6)).
    """

    def __init__(self, x, c, theta_Y, gamma_SV, h_over_a, extent, resolution, dft_extent,
                 deficit=False, symmetric=False, response=None):
        self.x, self.c = x, c
        self.n_solid = len(x)
        self.symmetric = symmetric
        self.wet = x < 0.0
        gaps = np.diff(x)
        spacing = np.maximum(np.concatenate([gaps[:1], gaps]), np.concatenate([gaps, gaps[-1:]]))
        self.dft = (np.abs(x) <= dft_extent) & resolution.resolves_dft(spacing)
        gamma_SL = gamma_SV - math.cos(theta_Y)
        self.tension = np.where(self.wet, gamma_SL, gamma_SV)
        self.G = (folded_influence if symmetric else influence)(x, h_over_a, extent)
        self.response = LinearSurface(self.G) if response is None else response(x, h_over_a)
        self.field = np.abs(x) <= max(NEAR_FIELD_EXTENT, dft_extent)
        self.depth = np.abs(x) <= max(DEPTH_EXTENT, dft_extent)
        self.laplace = ~self.dft
        self.laplace[[0, -1]] = False
        nodes = np.arange(self.n_solid)
        self.deficit_nodes = (deficit & self.dft & (np.abs(nodes - c) >= 2)
                              & (nodes >= 1) & (nodes <= self.n_solid - 2))
        self.local = self.laplace | self.deficit_nodes
        self.c_L, self.c_S, self.c_0 = self.field_coefficients(theta_Y, gamma_SV)

    def field_coefficients(self, theta_Y, gamma_SV):
        """``sigma = c_L I_L + c_S I_S + c_0 (+ tension kappa)`` on the field nodes.

        DFT nodes: eq. (hap).  Beyond, eq. (hap) is rewritten exactly as the
        solid's self term ``-gamma_side (I_S - 8/3)`` (which becomes
        ``gamma_side kappa``) plus ``-beta I_L`` (dry) or ``-(1 - beta) I_V``
        with ``I_V = 16/3 - I_L - I_S`` (wet): only the self term changes.
        """
        beta = float(liquid_solid_ratio(theta_Y))
        wet = self.wet[self.field]
        dft = self.dft[self.field]
        c_L, c_S, c_0 = stress_coefficients(theta_Y, gamma_SV, wet)
        vapour = 1.0 - beta
        near_L = np.where(wet, vapour, -beta)
        near_S = np.where(wet, vapour, 0.0)
        near_0 = np.where(wet, -2.0 * vapour * FLAT_BOUNDARY_POTENTIAL, 0.0)  # -(1-beta) 16/3
        return (np.where(dft, c_L, near_L), np.where(dft, c_S, near_S),
                np.where(dft, c_0, near_0))

    def normals(self, P):
        """Outward normal times ds/dx at every node, ``(-Z', X')`` by central differences
        (on the axis of a symmetric solid, vertical)."""
        tangent = np.empty_like(P)
        tangent[1:-1] = (P[2:] - P[:-2]) / (self.x[2:] - self.x[:-2])[:, None]
        tangent[0] = (P[1] - P[0]) / (self.x[1] - self.x[0])
        tangent[-1] = (P[-1] - P[-2]) / (self.x[-1] - self.x[-2])
        normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])
        if self.symmetric:
            normal[0] = (0.0, 1.0)
        return normal

    def normal_derivatives(self, P):
        """d(normal_j)/d(P_{j+offset}) for the central-difference normals: {offset: (d/dx,
        d/dz)} (the axis's normal of a symmetric solid fixed)."""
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
            parts = (zero, weight, -weight, zero)
            if self.symmetric:
                parts = [part.copy() for part in parts]
                for part in parts:
                    part[0] = 0.0
            out[offset] = ((parts[0], parts[1]), (parts[2], parts[3]))
        return out

    def stress(self, P, boundaries, coefficients):
        """``sigma_s`` at every solid node: DFT near the line, Laplace beyond.

        ``boundaries``: the domains of ``coefficients`` (the liquid's) by name."""
        sigma = np.zeros(self.n_solid)
        points = P[self.field]
        potentials = [c * domain_integral(boundaries[name], points)
                      for name, c in coefficients.items()]
        sigma[self.field] = sum(potentials[1:], potentials[0]) + self.c_0
        index = np.flatnonzero(self.local)
        sigma[index] += self.local_stress(P[index - 1], P[index], P[index + 1], index)
        if self.symmetric and not self.dft[0]:
            sigma[0] += self.tension[0] * self.axis_curvature(P)
        return sigma

    def local_stress(self, before, node, after, index):
        """The stress at the nodes ``index`` that depends on their two neighbours: the
        continuum's ``tension kappa`` (D14), and on DFT nodes ``-tension`` times the vertex
        deficit (D16) of the solid's polygon (the self term ``-tension I_S`` at a vertex
        read as on the smooth surface)."""
        kappa = menger_curvature(before, node, after)
        return self.tension[index] * np.where(self.laplace[index], kappa,
                                              -vertex_deficit(before, node, after))

    def axis_curvature(self, P):
        """The surface's curvature on the axis, through the mirror image of node 1."""
        image = P[1:2] * MIRROR + np.array([2.0 * P[0, 0], 0.0])
        return menger_curvature(image, P[0:1], P[1:2])[0]

    def local_stress_derivatives(self, P, dsig_x, dsig_z):
        """:meth:`local_stress` differentiated with respect to P_{j-1}, P_j, P_{j+1} by
        central differences (and the axis's curvature: node 1 moves its mirror image
        too)."""
        j = np.flatnonzero(self.local)
        stencil = [P[j - 1], P[j], P[j + 1]]
        for offset in range(3):
            for coord, target in ((0, dsig_x), (1, dsig_z)):
                plus = [p.copy() for p in stencil]
                minus = [p.copy() for p in stencil]
                plus[offset][:, coord] += LOCAL_STEP
                minus[offset][:, coord] -= LOCAL_STEP
                derivative = (self.local_stress(*plus, j)
                              - self.local_stress(*minus, j)) / (2 * LOCAL_STEP)
                target[j, j + offset - 1] += derivative
        if not self.symmetric or self.dft[0]:
            return
        for node in (0, 1):
            for coord, target in ((0, dsig_x), (1, dsig_z)):
                plus, minus = P.copy(), P.copy()
                plus[node, coord] += LOCAL_STEP
                minus[node, coord] -= LOCAL_STEP
                target[0, node] += self.tension[0] * (
                    self.axis_curvature(plus) - self.axis_curvature(minus)) / (2 * LOCAL_STEP)

    def displacement_gradient(self, u):
        """Largest ``|du_x/dx|``, ``|du_z/dx|`` on the surface: linear elasticity assumes it
        small."""
        return float(np.max(np.abs(np.diff(u, axis=0)) / np.diff(self.x)[:, None]))


def solid_reach(extent, h_over_a, softness, tensions):
    """Distance from the line of the solid's last node (a): the resolution's solid
    ``extent`` on a layer; on the half-space at least ``HALF_SPACE_REACH`` elastocapillary
    lengths of the larger of the faces' ``tensions`` (T8), as the continuum ridge's (R6).
    The membrane's vertical pull at its last node, ``Gamma sin(phi)``, leaves the solid
    (docs/theory.md section 5.1); out there its slope, and so the load it takes from the
    line, is below 1e-3 of the line's.  The half-space's gauge stays at ``extent``."""
    if math.isfinite(h_over_a):
        return extent
    return max(extent, HALF_SPACE_REACH * elastocapillary_length(softness, max(tensions)))


class LinearSurface:
    """The linear layer seen from its surface nodes: ``u = softness G t`` (E7), so that
    ``D / s = G t`` whatever the softness (the interface of
    :class:`wetsim.physics.finite_strain.NeoHookeanSurface`, docs/theory.md (S4)-(S6))."""

    def __init__(self, G):
        self.G = G

    def displacement(self, t, softness):
        return self.G @ t

    def compliance(self, t, softness):
        return self.G

    def softness_slope(self, t, softness):
        return 0.0


def influence(x, h_over_a, extent):
    """The layer's influence matrix at unit softness on the nodes ``x`` (E7)."""
    return influence_matrix(x, h_over_a, 1.0, ref_length=extent)


def folded_influence(x, h_over_a, extent):
    """The influence matrix of a load symmetric about the axis ``x[0]``: the layer's on
    the nodes and their mirror images, the images' columns folded onto the nodes
    (``t_x`` changes sign in the mirror, ``t_z`` does not)."""
    n = len(x)
    full = np.concatenate([2.0 * x[0] - x[:0:-1], x])
    matrix = influence_matrix(full, h_over_a, 1.0, ref_length=extent)
    rows = np.concatenate([n - 1 + np.arange(n), 2 * n - 1 + n - 1 + np.arange(n)])
    half = matrix[rows]
    folded = np.empty((2 * n, 2 * n))
    for block, sign in ((0, -1.0), (1, 1.0)):           # t_x, t_z columns
        own = half[:, block * (2 * n - 1) + n - 1 + np.arange(n)].copy()
        images = half[:, block * (2 * n - 1) + n - 1 - np.arange(1, n)]
        own[:, 1:] += sign * images
        folded[:, block * n:(block + 1) * n] = own
    return folded


class WedgeLiquid:
    """The liquid of a wedge: one free liquid-vapour interface hung from the contact line,
    its far ray free, (D10) on its nodes; the solid's faces driven by the displacement
    (a declaration of :class:`wetsim.numerics.assembly.InterfaceSystem` whose points are
    the solid nodes, then the interface's).  The stress reads the liquid and the solid."""

    wet_pressure = False            # no Laplace pressure on the wet face

    def __init__(self, theta_Y, resolution, solid):
        self.theta_Y = theta_Y
        self.resolution = resolution
        self.free = FreeInterface(np.diff(resolution.arclengths()))
        self.n_unknowns = self.free.n_unknowns
        ns, nl, c = solid.n_solid, len(self.free.steps), solid.c
        self.system = InterfaceSystem(
            None, {"lv": self.free}, {},
            (Domain("liquid", "wet", "lv"), Domain("solid", "dry", "wet")),
            (liquid_vapour(float(liquid_solid_ratio(theta_Y))),),
            driven={"wet": c, "dry": ns - 1 - c},
            layout={"origin": c, "wet": np.arange(c - 1, -1, -1),
                    "dry": np.arange(c + 1, ns), "lv": ns + np.arange(nl),
                    "n_points": ns + nl})
        self.coefficients = {"liquid": solid.c_L, "solid": solid.c_S}

    def equilibrium(self, angles, local, c):
        """``(interface, boundaries, r_L, dp)`` for the interface ``angles`` on the solid
        surface ``local`` (in the line's frame, the line at node ``c``): the interface
        nodes, the domains, (D10) at the nodes, no Laplace pressure."""
        lines = self.system.polylines(angles, origin=local[c],
                                      driven={"wet": (local[c::-1], LEFT),
                                              "dry": (local[c:], RIGHT)})
        boundaries = self.system.boundaries(lines)
        r_L = self.system.equations_at(lines, boundaries)
        return lines["lv"][0], boundaries, r_L, 0.0

    def rows(self, problem, f):
        """``(d/dx, d/dz, ray)``: the interface equations differentiated with respect to
        every point, and their ray columns
        (:meth:`wetsim.numerics.assembly.InterfaceSystem.point_rows`)."""
        coefficients, _ = self.system.equation_coefficients()
        return self.system.point_rows(f.boundaries, f.interface,
                                      self.system.equation_points(), coefficients)

    def columns(self, problem, f, rows_x, rows_z, ray_interface, ray_sigma):
        """The columns of the interface's unknowns, from the rows differentiated with
        respect to the points (the contact line's share added to its point, in place)."""
        ray = self.ray_column(problem, f, ray_interface["lv"], ray_sigma["lv"])
        return self.system.chain(rows_x, rows_z, f.angles, {"lv": ray})

    def ray_column(self, problem, f, d_lv, d_sigma):
        """dR/d(far-ray angle) at the fields ``f``, exact: the ray turns the liquid's
        outgoing ray only, which moves ``I_L`` at the interface nodes (``d_lv``), the DFT
        stress at the field nodes (``d_sigma``, both from
        :meth:`wetsim.numerics.assembly.InterfaceSystem.point_rows`) and (vectorial) ``F``;
        ``t`` is linear in both."""
        solid, P = problem.solid, f.local
        dsigma = np.zeros(solid.n_solid)
        dsigma[solid.field] = d_sigma
        dF = None
        if problem.transmission == "vectorial":
            dF = np.zeros(solid.n_solid)
            _, normals = surface_frames(P)
            dF[solid.depth] = -liquid_solid_ratio(self.theta_Y) * depth_line_ray_turn(
                f.liquid, P[solid.depth], normals[solid.depth], DEPTH_RULE)
        return np.concatenate([d_lv, problem.elastic_rows(f, dsigma, dF)])

    def rigid_start(self, problem):
        """The equilibrium interface on the undeformed solid (a rigid wedge's solve)."""
        P = problem.surface(np.zeros((problem.n_solid, 2)))
        rigid_problem = RigidWedgeProblem(self.theta_Y, problem.solid_shape(P), self.resolution)
        rigid = rigid_problem.solve(rigid_problem.straight(self.theta_Y))
        return np.concatenate([np.arctan2(*np.diff(rigid.lv, axis=0).T[::-1]),
                               [rigid.far_angle]])

    def sampled(self, other, angles):
        """The interface ``angles`` of ``other`` (another resolution) resampled at this
        one's arclengths (:meth:`wetsim.physics.interface.FreeInterface.sampled`)."""
        return self.free.sampled(angles, other.free)


class ElasticProblem:
    """A liquid on the elastic layer at one softness, layer thickness and resolution: its
    ``solid`` (:class:`ElasticSolid`) and its ``liquid`` (:class:`WedgeLiquid`, or a drop's
    cap) solved together.  :meth:`wedge` builds the wedge's; the drop's is
    :func:`wetsim.physics.elastic_drop.elastic_drop`."""

    def __init__(self, theta_Y, gamma_SV, softness, resolution, solid, liquid,
                 transmission="normal", horizontal_displacement=False):
        self.theta_Y = theta_Y
        self.transmission = transmission
        self.horizontal_displacement = horizontal_displacement
        self.gamma_SV = gamma_SV
        self.gamma_SL = gamma_SV - math.cos(theta_Y)
        self.beta = float(liquid_solid_ratio(theta_Y))
        self.softness = softness
        self.resolution = resolution
        self.solid = solid
        self.liquid = liquid
        self.n_solid, self.x, self.c = solid.n_solid, solid.x, solid.c
        self.n_angles = liquid.n_unknowns
        self._fields = None     # (z, Fields) of the last state asked for

    @classmethod
    def wedge(cls, theta_Y, gamma_SV, softness, h_over_a, resolution, transmission="normal",
              horizontal_displacement=False, along=None, response=None):
        """The semi-infinite wedge: solid nodes graded from the line on both sides out to
        the resolution's solid extent (:meth:`wetsim.cases.resolution.Resolution.solid_extent`,
        the half-space's gauge; on the half-space further, :func:`solid_reach`),
        the free interface of :class:`WedgeLiquid`.  ``along``: the nodes follow the rule
        along this deformed surface (:meth:`surface_arclengths` of a solution, docs/theory.md
        (M3e)) instead of the material coordinate.  ``response(x, h_over_a)``, if given,
        builds the solid's response to nodal tractions on its nodes instead of the linear
        layer's (:class:`LinearSurface`; e.g. the neo-Hookean layer of
        :class:`wetsim.physics.finite_strain.NeoHookeanSurface`, whose surface is ``X + u``,
        so it takes ``horizontal_displacement``)."""
        if response is not None and not horizontal_displacement:
            raise ValueError("a solid at finite strain moves its surface by u_x too "
                             "(horizontal_displacement=True)")
        dft_extent = resolution.dft_extent
        extent = resolution.solid_extent(h_over_a)
        reach = solid_reach(extent, h_over_a, softness,
                            effective_tensions(theta_Y, gamma_SV, transmission))
        nodes = (replace(resolution,
                         spacing_at_line=VECTORIAL_SOLID_SPACING * resolution.spacing_at_line)
                 if transmission == "vectorial" else resolution)
        wet, dry = (nodes.solid_arclengths(reach, dft_extent, softness,
                                           along=along and along[face])
                    for face in ("wet", "dry"))
        # the contact line is node c, at x = 0
        solid = ElasticSolid(np.concatenate([-wet[:0:-1], dry]), len(wet) - 1, theta_Y,
                             gamma_SV, h_over_a, extent, resolution, dft_extent,
                             response=response)
        return cls(theta_Y, gamma_SV, softness, resolution, solid,
                   WedgeLiquid(theta_Y, resolution, solid), transmission,
                   horizontal_displacement)

    # -- the state ---------------------------------------------------------
    # z = (the liquid's unknowns, v_x, v_z): the displacement relative to the contact
    # line's, v_j = u_j - u_c, and at the line node c its own, v_c = u_c
    # (docs/theory.md section 7.2.2).
    def relative(self, z):
        """``(angles, u_c, w)``: the liquid's unknowns, the line's displacement (2,) and
        every node's relative to it, ``w = u - u_c`` (N_s, 2; ``w_c = 0``)."""
        v = z[self.n_angles:].reshape(2, self.n_solid).T
        w = v.copy()
        w[self.c] = 0.0
        return z[:self.n_angles], v[self.c].copy(), w

    def split(self, z):
        """``(angles, u)``: the liquid's unknowns and the displacement (N_s, 2)."""
        angles, line, w = self.relative(z)
        return angles, w + line

    def join(self, angles, u):
        """The state of the liquid's unknowns and the displacement ``u`` (N_s, 2)."""
        return self.joined(angles, u[self.c], u - u[self.c])

    def joined(self, angles, line, w):
        """The state of the liquid's unknowns, the line's displacement and the relative
        one (:meth:`relative`)."""
        v = np.array(w, dtype=float)
        v[self.c] = line
        return np.concatenate([angles, v.T.ravel()])

    def surface(self, u):
        """Deformed surface nodes: heights ``u_z`` over the material ``x`` (the paper's
        model), moved by ``u_x`` too when ``horizontal_displacement``."""
        if self.horizontal_displacement:
            return np.column_stack([self.x + u[:, 0], u[:, 1]])
        return np.column_stack([self.x, u[:, 1]])

    def surface_arclengths(self, u):
        """``{"wet": (d, S), "dry": (d, S)}``: on each face, the material distances ``d`` of
        the nodes from the line and their arclengths ``S`` along the deformed surface of
        the displacement ``u`` (the map along which the nodes of docs/theory.md (M3e) are
        placed)."""
        P = self.surface(u)
        out = {}
        for face, nodes in (("wet", slice(self.c, None, -1)), ("dry", slice(self.c, None))):
            segments = np.hypot(*np.diff(P[nodes], axis=0).T)
            out[face] = (np.abs(self.x[nodes] - self.x[self.c]),
                         np.concatenate([[0.0], np.cumsum(segments)]))
        return out

    def line_frame(self, line, w):
        """``(local, origin)``: the surface nodes relative to the line's, from the relative
        displacement ``w`` alone (their digits do not depend on how far the line has
        moved), and the line's surface node, from its displacement ``line``."""
        dx = self.x - self.x[self.c]
        origin = np.array([self.x[self.c], line[1]])
        if self.horizontal_displacement:
            return np.column_stack([dx + w[:, 0], w[:, 1]]), origin + (line[0], 0.0)
        return np.column_stack([dx, w[:, 1]]), origin

    def solid_shape(self, P):
        return SolidShape(P[self.c::-1], P[self.c:], LEFT, RIGHT)

    # -- traction --------------------------------------------------------
    def traction(self, P, sigma, F):
        """Traction per unit undeformed length ``t = -sigma (-Z', X')``, (N_s, 2), from the
        stress ``sigma``; with vectorial transmission plus ``-d(F t)/dx`` for the depth
        field ``F`` (:mod:`wetsim.physics.transmission`)."""
        traction = -sigma[:, None] * self.solid.normals(P)
        if F is not None:
            traction += self.vectorial_part(P, F)
        return traction

    def elastic_rows(self, f, dsigma, dF=None):
        """``-C dt`` for a change ``dsigma`` of the stress (and ``dF`` of the depth field) of
        the state's fields ``f``: how the elastic rows ``u / softness - D / softness`` move
        with it, ``t`` being linear in both (:meth:`compliance`)."""
        dt = -dsigma[:, None] * self.solid.normals(f.local)
        if dF is not None:
            dt += self.vectorial_part(f.local, dF)
        return -self.compliance(f) @ dt.T.ravel()

    def compliance(self, f):
        """``d(D / softness)/dt`` at the traction of the fields ``f``: the influence matrix
        ``G`` of the linear layer, the tangent surface compliance of a finite-strain one
        (docs/theory.md (S5))."""
        t = self.traction(f.local, f.sigma, f.F)
        return self.solid.response.compliance(t.T.ravel(), self.softness)

    def softness_slope(self, z):
        """``softness d(D / softness)/d softness`` at the state ``z``: 0 for the linear
        layer, whose ``D / softness = G t`` (docs/theory.md (S6))."""
        return self.solid.response.softness_slope(self.traction_at(z).T.ravel(),
                                                  self.softness)

    def depth_field(self, P, liquid):
        """``F`` at the solid nodes: the depth integral near the line, its flat limit beyond.

        Beyond ``DEPTH_EXTENT`` F is -(1 + cos theta_Y) under the liquid and 0
        on the dry side; with the normal stress ``gamma_SL kappa`` that makes
        the wet surface tension ``gamma_SV + gamma`` (docs/theory.md (T8), (H4)).
        """
        depth = self.solid.depth
        F = np.where(self.solid.wet, -2.0 * self.beta, 0.0)
        tangents, normals = surface_frames(P)
        F[depth] = -self.beta * depth_line_integral(liquid, P[depth], normals[depth],
                                                    DEPTH_RULE)
        return F

    def vectorial_part(self, P, F):
        """``-d(F t)/dx`` per unit undeformed length for a given ``F``."""
        return vectorial_traction(self.x, F, surface_frames(P)[0])

    # -- residual and Jacobian -------------------------------------------
    def fields(self, z):
        """The state ``z``: the surface, the liquid's nodes, domains and equations
        (:meth:`WedgeLiquid.equilibrium`), the stress ``sigma`` (with a drop's Laplace
        pressure on the wet face) and (vectorial) the depth field ``F``.

        The boundaries are built, and the potentials evaluated, in the frame of the
        line (:meth:`line_frame`; the potentials do not change under translation), so that
        the coordinates near it keep their digits when the line has risen by 1e3 a.
        Kept for the last ``z``: Newton asks for the Jacobian at the state whose
        residual it has just evaluated, and both need these fields.
        """
        if self._fields is not None and np.array_equal(self._fields[0], z):
            return self._fields[1]
        angles, line, w = self.relative(z)
        local, origin = self.line_frame(line, w)
        interface, boundaries, r_L, dp = self.liquid.equilibrium(angles, local, self.c)
        sigma = self.solid.stress(local, boundaries, self.liquid.coefficients)
        if self.liquid.wet_pressure:
            sigma = sigma + dp * self.solid.wet
        F = (self.depth_field(local, boundaries["liquid"])
             if self.transmission == "vectorial" else None)
        fields = Fields(angles, w + line, local, interface, boundaries, r_L, sigma, F, origin,
                        dp)
        self._fields = (np.array(z, dtype=float), fields)
        return fields

    def traction_at(self, z):
        """:meth:`traction` of the state ``z``, from its :meth:`fields`."""
        f = self.fields(z)
        return self.traction(f.local, f.sigma, f.F)

    def residual(self, z):
        f = self.fields(z)
        t = self.traction_at(z)
        r_S = (f.u.T.ravel() / self.softness
               - self.solid.response.displacement(t.T.ravel(), self.softness))
        return np.concatenate([f.r_L, r_S])

    def jacobian(self, z):
        """dR/dz: points (solid nodes, then the liquid's) first, then the chain rule."""
        f = self.fields(z)
        P, liquid, sigma = f.local, f.liquid, f.sigma
        solid, system = self.solid, self.liquid.system
        ns, ni = self.n_solid, len(f.r_L)
        n_points = system.n_points
        field_points = np.flatnonzero(solid.field)

        # the liquid's equations
        rows_x = np.zeros((ni + 2 * ns, n_points))
        rows_z = np.zeros_like(rows_x)
        rows_x[:ni], rows_z[:ni], ray_interface = self.liquid.rows(self, f)

        # traction t = -sigma n: DFT part of sigma exact, local parts by differences
        normal = solid.normals(P)
        dsig_x = np.zeros((ns, n_points))
        dsig_z = np.zeros((ns, n_points))
        dsig_x[field_points], dsig_z[field_points], ray_sigma = system.point_rows(
            f.boundaries, P[field_points], field_points, self.liquid.coefficients)
        solid.local_stress_derivatives(P, dsig_x, dsig_z)
        dn = solid.normal_derivatives(P)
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
            self._depth_derivatives(P, liquid, system.vertex_points("liquid")[0], dt)
        dt = dt.reshape(2 * ns, 2, n_points)
        compliance = self.compliance(f)
        rows_x[ni:] = -compliance @ dt[:, 0]
        rows_z[ni:] = -compliance @ dt[:, 1]

        # chain rule to the unknowns (the liquid hangs on the contact line, node c); the
        # line's own displacement translates the whole picture, which moves nothing but
        # u / softness (translation invariance: its geometric column is zero)
        na, c = self.n_angles, self.c
        jac = np.zeros((ni + 2 * ns, na + 2 * ns))
        jac[:, :na] = self.liquid.columns(self, f, rows_x, rows_z, ray_interface, ray_sigma)
        if self.horizontal_displacement:
            jac[:, na:na + ns] = rows_x[:, :ns]
        jac[:, na + ns:] = rows_z[:, :ns]
        jac[:, [na + c, na + ns + c]] = 0.0
        jac[ni:, na:] += np.eye(2 * ns) / self.softness
        jac[ni:ni + ns, na + c] = 1.0 / self.softness
        jac[ni + ns:, na + ns + c] = 1.0 / self.softness
        return jac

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

        ``F_j = -beta int_0^inf I_L(P_j - z n_j) dz`` (docs/theory.md (T3a)): boundary
        motion of the liquid (vertex derivatives), translation with ``P_j`` and rotation
        of the unit normal ``n_j`` (which depends on ``P_(j-1), P_j, P_(j+1)``: coloured
        central differences).
        """
        ns, n_points = self.n_solid, dt.shape[-1]
        _, normals = surface_frames(P)
        nodes = np.flatnonzero(self.solid.depth)
        dx, dz, moment = depth_line_derivatives(liquid, P[nodes], normals[nodes], DEPTH_RULE)
        dF = np.zeros((ns, 2, n_points))
        dF[nodes[:, None], 0, liquid_points[None, :]] = -self.beta * dx
        dF[nodes[:, None], 1, liquid_points[None, :]] = -self.beta * dz
        # translation of the line: minus the sum of the vertex derivatives
        dF[nodes, :, nodes] += self.beta * np.column_stack([dx.sum(axis=1), dz.sum(axis=1)])
        normal_pull = np.zeros((ns, 2))   # dF_j / d n_j
        normal_pull[nodes] = self.beta * moment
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
                if self.solid.depth[k]:
                    for comp in range(2):
                        dt[comp, j] += sign * tangents[k, comp] * dF[k] / width[j]

    def displacement_gradient(self, u):
        """Largest ``|du_x/dx|``, ``|du_z/dx|`` on the surface (:class:`ElasticSolid`)."""
        return self.solid.displacement_gradient(u)

    def overlap(self, z):
        """Where the state ``z`` has no meaning, in words, or None: the liquid's interface
        crossing a face of the solid, so that the liquid and the solid would overlap
        (docs/theory.md section 7.5); the solid rises through a thin liquid wedge on a thin
        layer under the vectorial pull."""
        f = self.fields(z)
        for face, nodes in (("wet", f.local[self.c::-1]), ("dry", f.local[self.c:])):
            crossing = geometry.first_crossing(f.interface, nodes)
            if crossing is not None:
                segment, point = crossing
                along = np.sum(np.hypot(*np.diff(f.interface[:segment + 1], axis=0).T))
                along += np.hypot(*(point - f.interface[segment]))
                x, z_height = point + f.origin
                return (f"the liquid-vapour interface crosses the {face} solid surface at "
                        f"x = {x:.3g} a, z = {z_height:.3g} a, {along:.3g} a from the line "
                        f"along the interface: the solid rises through the liquid")
        return None

    # -- initial state ----------------------------------------------------
    def sampled(self, other, z):
        """The state of this problem nearest to the state ``z`` of ``other``, the same case
        at another resolution (a starting guess for Newton): the liquid's unknowns resampled
        (its ``sampled``), the displacement linearly at this one's solid nodes."""
        angles, line, w = other.relative(z)
        w_here = np.column_stack([np.interp(self.x, other.x, w[:, k]) for k in range(2)])
        return self.joined(self.liquid.sampled(other.liquid, angles), line, w_here)

    def rigid_start(self):
        """Initial state: the liquid in equilibrium on the undeformed solid, u = 0."""
        return self.join(self.liquid.rigid_start(self), np.zeros((self.n_solid, 2)))


def contact_angles(problem, solution, ell, start=0.0):
    """theta_L, theta_S, theta_SL, theta_SV measured on the faces' chords between
    arclengths ``start`` and ``ell`` (from the line by default)."""
    P = problem.surface(solution.u)
    solid = problem.solid_shape(P)
    return geometry.contact_angles(solid.wet, solid.wet_direction, solid.dry,
                                   solid.dry_direction,
                                   geometry.direction(solution.angles[-1]), ell, start)
