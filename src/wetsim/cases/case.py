"""What one case asks for: the liquid, the substrate and its effects, the model.

A case is the unit of work of the pipeline and of ``wetsim solve``.  It is
written as a mapping (YAML or JSON)::

    model: analytic            # analytic (paper eqs. 3-8) | dft (sharp-kink DFT)
                               # | continuum (the ridge of docs/theory.md section 4.7)
    theta_Y: 0.96              # Young's angle, rad, in (0, pi)
    gamma_SV: 1.0              # solid-vapour tension / gamma, > 0
    substrate:                 # the effects the scene calls for
      kind: elastic            # rigid | elastic
      softness: 1.0            # gamma/(E a), in [0, inf]; 0 = rigid
      h_over_a: 1000           # layer thickness / a, in (1, inf]; inf = half-space
      transmission: normal     # normal | vectorial
      horizontal_displacement: false  # dft: surface moved by u_x too (default: heights u_z(x))
    drop: {half_width: 1000}   # dft or continuum, flat solid: a finite 2-D drop, contact
                               # lines at +-R (units of a); absent: the semi-infinite wedge
    line_force:                # continuum: the liquid's pull on the line
      liquid_angle: young      # its angle to the undeformed surface: young | neumann (the
                               # corner's soft limit) | wedge (eqs. 3-8) | tip (eq. 3 at the
                               # ridge's own tip, R7; a drop's) | a value, rad
      spread: 0                # half-width of its Lorentzian, a (0: concentrated)
    membrane: linear           # continuum: the surface's tension linear in its slopes (R1, the
                               # theory experiments fit) | exact (R1a, the coupled solver's)
    measure_distance: 1.0      # arclength (units of a) of the chords that define the angles
    closure_k: 0.477           # prefactor of the closure eq. 4 (analytic model)
    resolution: default        # dft: a preset (fast, default, accurate), explicit values,
                               # or {target_error: 1e-4} (rad, the cheapest measured setting)

A rigid substrate is ``{kind: rigid, theta_S: <wedge angle, default pi>}``; a liquid
substrate ``{kind: liquid}`` (the liquid lens, docs/theory.md section 4.5: phase S a
liquid, no softness, thickness or transmission; it needs Neumann's triangle,
gamma_SV > (1 + cos theta_Y)/2).
Every value is checked here, once, with a message that names the key and
its allowed range; the CLI, the pipeline and the solvers share this check.

A case's identity (:meth:`Case.identity`) is every value that changes its
result, and its id (the file name) covers all of it: readable names and
6-digit values, plus a short hash of the identity whenever the readable
part does not pin every value exactly.
"""

import functools
import hashlib
import json
import math
from dataclasses import asdict, dataclass, field

from wetsim.cases.resolution import PRESETS, Resolution, preset_name, resolution_from
from wetsim.cases.validation import (
    ParameterError,
    check_choice,
    check_keys,
    check_number,
    parse_number,
)
from wetsim.physics.wedge import FLAMANT_K, TRANSMISSIONS, neumann_angles

__all__ = ["Case", "Drop", "Elastic", "LineForce", "Liquid", "ParameterError", "Rigid",
           "case_from_mapping"]

MODELS = ("analytic", "dft", "continuum")
#: Where a continuum case takes the angle of the liquid's pull from (docs/theory.md 4.7).
LIQUID_ANGLE_SOURCES = ("young", "neumann", "wedge", "tip")
#: How a continuum case's surface carries its tension (docs/theory.md (R1), (R1a)).
MEMBRANES = ("linear", "exact")
#: The coupled DFT-elasticity solver: largest softness, transmission models.
DFT_MAX_SOFTNESS = 1e5
DFT_TRANSMISSIONS = ("normal", "vectorial")
SUBSTRATES = ("rigid", "elastic", "liquid")
#: The elastic solid's constitutive law: the paper's linear layer, or the incompressible
#: neo-Hookean layer at finite strain (docs/theory.md section 3.5; dft model, finite h).
ELASTICITIES = ("linear", "neo_hookean")
#: Keys that an elastic substrate has and a liquid one has not.
ELASTIC_KEYS = ("softness", "h_over_a", "transmission", "horizontal_displacement",
                "elasticity")


@dataclass(frozen=True)
class Rigid:
    """A rigid solid: a wedge of opening angle theta_S (pi = flat)."""

    theta_S: float = math.pi
    kind: str = field(default="rigid", init=False)


@dataclass(frozen=True)
class Elastic:
    """An incompressible elastic layer of thickness h on a rigid base (h = inf: half-space)."""

    softness: float
    h_over_a: float = math.inf
    transmission: str = "normal"
    horizontal_displacement: bool = False   # dft: move the surface by u_x too (else heights)
    elasticity: str = "linear"              # or neo_hookean (finite strain)
    kind: str = field(default="elastic", init=False)


@dataclass(frozen=True)
class Liquid:
    """A liquid substrate: phase S with the solid's interactions but no rigidity (the lens)."""

    kind: str = field(default="liquid", init=False)


@dataclass(frozen=True)
class Drop:
    """A finite two-dimensional drop of half-width R (a), its contact lines at x = +-R
    (docs/theory.md section 4.6)."""

    half_width: float


@dataclass(frozen=True)
class LineForce:
    """The liquid's pull on the line of a continuum ridge (docs/theory.md (R2), (R5)): its
    angle to the undeformed surface, from a source of :data:`LIQUID_ANGLE_SOURCES` or a
    value (rad), spread over a Lorentzian of half-width ``spread`` (a; 0: concentrated)."""

    liquid_angle: str | float = "young"
    spread: float = 0.0


@dataclass(frozen=True)
class Case:
    """One fully specified, validated case."""

    theta_Y: float
    gamma_SV: float
    substrate: Rigid | Elastic | Liquid
    model: str = "analytic"
    measure_distance: float = 1.0
    closure_k: float = FLAMANT_K
    resolution: Resolution = PRESETS["default"]
    drop: Drop | None = None
    line_force: LineForce | None = None
    membrane: str | None = None     # continuum only: linear | exact

    @property
    def gamma_SL(self):
        """Solid-liquid tension / gamma, from Young's law."""
        return self.gamma_SV - math.cos(self.theta_Y)

    @property
    def softness(self):
        """gamma/(E a): 0 on a rigid solid, inf on a liquid substrate (the soft limit)."""
        if self.substrate.kind == "liquid":
            return math.inf
        return self.substrate.softness if self.substrate.kind == "elastic" else 0.0

    @property
    def h_over_a(self):
        return self.substrate.h_over_a if self.substrate.kind == "elastic" else math.inf

    @property
    def transmission(self):
        return self.substrate.transmission if self.substrate.kind == "elastic" else "none"

    @property
    def kind(self):
        """The family of the accuracy-cost measurements the case belongs to (its presets and
        target errors): ``rigid`` (no elasticity), ``lens``, or the transmission on an elastic
        solid.  Which solver runs it is :func:`wetsim.cases.solver.solver_name`'s."""
        return accuracy_kind(self.substrate)

    @property
    def substrate_angle(self):
        """Opening angle of the undeformed solid (pi: flat)."""
        return self.substrate.theta_S if self.substrate.kind == "rigid" else math.pi

    def coordinates(self):
        """The case-file coordinates (the parameters that a study can sweep)."""
        return {
            "model": self.model,
            "transmission": self.transmission,
            "theta_Y": self.theta_Y,
            "gamma_SV": self.gamma_SV,
            "softness": self.softness,
            "h_over_a": self.h_over_a,
            "substrate_angle": self.substrate_angle,
            "half_width": self.half_width,
        }

    @property
    def half_width(self):
        """The drop's half-width, a (inf: the semi-infinite wedge)."""
        return math.inf if self.drop is None else self.drop.half_width

    def to_mapping(self):
        """Plain mapping that :func:`case_from_mapping` reads back to an equal case."""
        return asdict(self)

    def identity(self):
        """The values that change the result, as a mapping :func:`case_from_mapping` reads.

        The analytic model uses neither the resolution nor the chord length
        (its angles are those of wedges), nor, on a rigid solid, the
        closure; the DFT never uses the closure, the continuum only for the angle of the
        wedge model.
        """
        mapping = self.to_mapping()
        if self.drop is None:
            del mapping["drop"]
        if mapping["substrate"].get("elasticity") == "linear":
            del mapping["substrate"]["elasticity"]      # the paper's, as before it had a name
        if self.line_force is None:
            del mapping["line_force"], mapping["membrane"]
        if self.model == "continuum":
            if self.line_force.liquid_angle != "wedge":
                del mapping["closure_k"]
        elif self.model == "analytic":
            del mapping["resolution"], mapping["measure_distance"]
            if self.substrate.kind == "rigid":
                del mapping["closure_k"]
        else:
            del mapping["closure_k"]
        return mapping

    @functools.cache          # a case is immutable; the workflow asks for it per job
    def digest(self):
        """Short stable hash of :meth:`identity` (8 hex digits of its SHA-256)."""
        text = json.dumps(self.identity(), sort_keys=True, allow_nan=True)
        return hashlib.sha256(text.encode()).hexdigest()[:8]

    @functools.cache
    def case_id(self):
        """Stable, readable file stem that covers every result-changing value.

        E.g. ``dft_tY0.96_gSV1_elastic-normal_s10_h1000_default``; a
        non-default chord length adds ``_m<value>``, a non-default closure
        ``_k<value>``, a continuum case its liquid angle ``_L<source>``, spread
        ``_b<value>`` and an exact membrane ``_exact``; a resolution that is no preset, or
        a value that 6 digits do not give exactly, adds ``_<digest>``.
        """
        numbers = [self.theta_Y, self.gamma_SV]
        if self.substrate.kind == "rigid":
            substrate = f"rigid_tS{format_value(self.substrate_angle)}"
            numbers.append(self.substrate_angle)
        elif self.substrate.kind == "liquid":
            substrate = "liquid"
        else:
            moved = "-ux" if self.substrate.horizontal_displacement else ""
            if self.substrate.elasticity != "linear":
                moved += f"-{self.substrate.elasticity.replace('_', '')}"
            substrate = (f"elastic-{self.transmission}{moved}_s{format_value(self.softness)}"
                         f"_h{format_value(self.h_over_a)}")
            numbers += [self.softness, self.h_over_a]
        parts = [self.model, f"tY{format_value(self.theta_Y)}",
                 f"gSV{format_value(self.gamma_SV)}", substrate]
        if self.drop is not None:
            parts.append(f"R{format_value(self.half_width)}")
            numbers.append(self.half_width)
        if self.line_force is not None:
            angle = self.line_force.liquid_angle
            parts.append(f"L{angle if isinstance(angle, str) else format_value(angle)}")
            numbers += [] if isinstance(angle, str) else [angle]
            if self.line_force.spread:
                parts.append(f"b{format_value(self.line_force.spread)}")
                numbers.append(self.line_force.spread)
            if self.membrane != "linear":
                parts.append(self.membrane)
        identity = self.identity()
        exact = True
        if "resolution" in identity:
            name = preset_name(self.resolution)
            parts.append(name or "res")
            exact = name is not None
        for key, label, default in (("measure_distance", "m", 1.0),
                                    ("closure_k", "k", FLAMANT_K)):
            if key in identity and identity[key] != default:
                parts.append(f"{label}{format_value(identity[key])}")
                numbers.append(identity[key])
        exact = exact and all(format_is_exact(v) for v in numbers)
        return "_".join(parts) + ("" if exact else f"_{self.digest()}")


def accuracy_kind(substrate):
    """``rigid`` for a rigid solid or zero softness, ``lens`` for a liquid substrate, else the
    transmission (normal, vectorial)."""
    if substrate.kind == "liquid":
        return "lens"
    if substrate.kind == "rigid" or substrate.softness == 0:
        return "rigid"
    return substrate.transmission


def format_value(value):
    """Short stable text of a parameter value for case ids (6 significant digits; pi, inf)."""
    if value == math.pi:
        return "pi"
    return "inf" if math.isinf(value) else f"{value:.6g}"


def format_is_exact(value):
    """True when :func:`format_value` gives ``value`` exactly."""
    return value == math.pi or math.isinf(value) or float(f"{value:.6g}") == value


def drop_from_mapping(mapping, where):
    """A :class:`Drop` from ``{half_width: R}``, or None (absent: the wedge)."""
    if mapping is None:
        return None
    check_keys(mapping, {"half_width"}, where)
    if "half_width" not in mapping:
        raise ParameterError(f"{where}.half_width is required (units of a)")
    return Drop(check_number("half_width", mapping["half_width"], f"{where}.half_width"))


def line_force_from_mapping(mapping, where):
    """A continuum case's :class:`LineForce` (absent: concentrated, at Young's angle, or a
    drop's at the tip's balance); None for the other models, which refuse the key."""
    model = mapping.get("model", "analytic")
    force = mapping.get("line_force")
    if model != "continuum":
        if force is not None:
            raise ParameterError(f"{where}: only a continuum case (model: continuum) takes a "
                                 f"line force; the {model} model computes its own")
        return None
    force = {} if force is None else force
    check_keys(force, {"liquid_angle", "spread"}, where)
    angle = force.get("liquid_angle", "tip" if mapping.get("drop") is not None else "young")
    if isinstance(angle, str) and parse_number(angle) is None:
        angle = check_choice(angle, LIQUID_ANGLE_SOURCES, f"{where}.liquid_angle")
    else:
        angle = check_number("liquid_angle", angle, f"{where}.liquid_angle")
    return LineForce(angle, check_number("spread", force.get("spread", 0.0), f"{where}.spread"))


def membrane_from_mapping(mapping, where):
    """A continuum case's membrane, one of :data:`MEMBRANES` (absent: linear); None for the
    other models, which refuse the key."""
    model = mapping.get("model", "analytic")
    if model != "continuum":
        if mapping.get("membrane") is not None:
            raise ParameterError(f"{where}: only a continuum case (model: continuum) takes a "
                                 f"membrane; the {model} model's surface is its own")
        return None
    return check_choice(mapping.get("membrane", "linear"), MEMBRANES, where)


def check_continuum(case, where):
    """A continuum ridge needs an elastic solid of finite, positive softness and, for the
    soft limit's angle with normal transmission, a Neumann triangle; a continuum drop its
    pull from the tip's balance, concentrated."""
    if case.substrate.kind != "elastic" or not 0.0 < case.softness < math.inf:
        raise ParameterError(
            f"{where}.substrate: the continuum model is an elastic solid of softness in "
            f"(0, inf), got {case.substrate}")
    if case.drop is not None:           # its transmission is check_drop's
        if case.line_force.liquid_angle != "tip" or case.line_force.spread:
            raise ParameterError(
                f"{where}.line_force: a continuum drop's apparent angle comes from its tips' "
                f"balance (liquid_angle: tip, the default), its force concentrated (spread "
                f"0), got {case.line_force}")
    if case.line_force.liquid_angle == "neumann" and case.transmission == "normal":
        try:
            neumann_angles(case.theta_Y, case.gamma_SV)
        except ValueError as error:
            raise ParameterError(f"{where}.line_force.liquid_angle = neumann: {error}") from None


def check_drop(case, where):
    """A drop is solved by the DFT on a flat solid, rigid or elastic, or by the continuum
    on an elastic one (:func:`check_continuum`)."""
    if case.model == "analytic":
        raise ParameterError(f"{where}: a drop needs model dft or continuum (the analytic "
                             f"wedge model has no finite size), got model {case.model!r}")
    if case.substrate.kind == "liquid" or case.substrate_angle != math.pi:
        raise ParameterError(
            f"{where}: a drop sits on a flat solid, rigid or elastic (substrate kind rigid "
            f"with theta_S = pi, or elastic), got {case.substrate}")
    if case.substrate.kind == "elastic" and (case.transmission != "normal"
                                             or case.substrate.horizontal_displacement):
        raise ParameterError(
            f"{where}: a drop on an elastic layer takes normal transmission and heights "
            f"(substrate.transmission: normal, horizontal_displacement: false) so far")


def check_elasticity(case, where):
    """A neo-Hookean solid is the dft model's, on a finite layer under a wedge (so far)."""
    if case.substrate.kind != "elastic" or case.substrate.elasticity == "linear":
        return
    elasticity = f"{where}.substrate.elasticity = {case.substrate.elasticity}"
    if case.model != "dft":
        raise ParameterError(f"{elasticity} needs model dft (the {case.model} model is the "
                             f"linear layer's); use elasticity linear")
    if not math.isfinite(case.h_over_a):
        raise ParameterError(f"{elasticity} needs a finite {where}.substrate.h_over_a in "
                             f"(0, inf) (the finite-element layer has a base)")
    if case.drop is not None:
        raise ParameterError(f"{elasticity}: a drop on a neo-Hookean layer is not built "
                             f"yet; remove {where}.drop or use elasticity linear")


def refuse_solid_keys(mapping, where):
    """A liquid substrate has none of a solid's keys: refuse the first, by name and why."""
    for key in (*ELASTIC_KEYS, "theta_S"):
        if key in mapping:
            raise ParameterError(
                f"{where}.{key}: a liquid substrate has no {key} (it is the soft limit "
                f"itself: no rigidity, no layer, no transmission, no wedge); remove the key")


def substrate_from_mapping(mapping, where):
    check_keys(mapping, {"kind", "theta_S", *ELASTIC_KEYS}, where)
    kind = check_choice(mapping.get("kind"), SUBSTRATES, f"{where}.kind")
    if kind == "liquid":
        refuse_solid_keys(mapping, where)
        check_keys(mapping, {"kind"}, where)
        return Liquid()
    if kind == "rigid":
        check_keys(mapping, {"kind", "theta_S"}, where)
        return Rigid(check_number("theta_S", mapping.get("theta_S", math.pi), f"{where}.theta_S"))
    check_keys(mapping, {"kind", *ELASTIC_KEYS}, where)
    elasticity = check_choice(mapping.get("elasticity", "linear"), ELASTICITIES,
                              f"{where}.elasticity")
    finite_strain = elasticity != "linear"
    horizontal = mapping.get("horizontal_displacement", finite_strain)
    if not isinstance(horizontal, bool):
        raise ParameterError(f"{where}.horizontal_displacement: expected true or false, "
                             f"got {horizontal!r}")
    if finite_strain and not horizontal:
        raise ParameterError(
            f"{where}.horizontal_displacement: false is not allowed with elasticity "
            f"{elasticity} (a solid at finite strain moves its surface to X + u; true, "
            f"the default, or elasticity linear)")
    if "softness" not in mapping:
        raise ParameterError(f"{where}.softness is required for an elastic substrate")
    return Elastic(
        softness=check_number("softness", mapping["softness"], f"{where}.softness"),
        h_over_a=check_number("h_over_a", mapping.get("h_over_a", math.inf), f"{where}.h_over_a"),
        transmission=check_choice(mapping.get("transmission", "normal"), TRANSMISSIONS,
                                  f"{where}.transmission"),
        horizontal_displacement=horizontal,
        elasticity=elasticity,
    )


def case_from_mapping(mapping, where="case"):
    """Validate a case mapping and return a :class:`Case`.

    Raises ParameterError with the key path (``where.key``) and the allowed
    range for any missing, unknown or out-of-range value, and when
    gamma_SL = gamma_SV - cos theta_Y is not positive.
    """
    check_keys(mapping, {"model", "theta_Y", "gamma_SV", "substrate", "measure_distance",
                         "closure_k", "resolution", "drop", "line_force", "membrane"}, where)
    for key in ("theta_Y", "gamma_SV", "substrate"):
        if key not in mapping:
            raise ParameterError(f"{where}.{key} is required")
    substrate = substrate_from_mapping(mapping["substrate"], f"{where}.substrate")
    kind = accuracy_kind(substrate)
    case = Case(
        theta_Y=check_number("theta_Y", mapping["theta_Y"], f"{where}.theta_Y"),
        gamma_SV=check_number("gamma_SV", mapping["gamma_SV"], f"{where}.gamma_SV"),
        substrate=substrate,
        model=check_choice(mapping.get("model", "analytic"), MODELS, f"{where}.model"),
        measure_distance=check_number("measure_distance", mapping.get("measure_distance", 1.0),
                                      f"{where}.measure_distance"),
        closure_k=check_number("closure_k", mapping.get("closure_k", FLAMANT_K),
                               f"{where}.closure_k"),
        resolution=resolution_from(mapping.get("resolution"), f"{where}.resolution", kind,
                                   substrate.softness if substrate.kind == "elastic" else 0.0),
        drop=drop_from_mapping(mapping.get("drop"), f"{where}.drop"),
        line_force=line_force_from_mapping(mapping, f"{where}.line_force"),
        membrane=membrane_from_mapping(mapping, f"{where}.membrane"),
    )
    check_elasticity(case, where)
    if case.drop is not None:
        check_drop(case, f"{where}.drop")
    if case.model == "continuum":
        check_continuum(case, where)
    if case.model == "dft" and case.substrate.kind == "elastic":
        if not case.softness <= DFT_MAX_SOFTNESS:
            raise ParameterError(
                f"{where}.substrate.softness = {case.softness:g} is outside the range of the "
                f"dft model [0, {DFT_MAX_SOFTNESS:g}] (the soft limit is the analytic model's)")
        if case.transmission not in DFT_TRANSMISSIONS:
            raise ParameterError(
                f"{where}.substrate.transmission = {case.transmission!r}: the dft model "
                f"supports {', '.join(DFT_TRANSMISSIONS)} so far")
    if case.gamma_SL <= 0.0:
        raise ParameterError(
            f"{where}: gamma_SL = gamma_SV - cos(theta_Y) = {case.gamma_SL:g} must be > 0 "
            f"(raise {where}.gamma_SV above cos(theta_Y) = {math.cos(case.theta_Y):g})"
        )
    spreading = 0.5 * (1.0 + math.cos(case.theta_Y))
    if case.substrate.kind == "liquid" and not case.gamma_SV > spreading:
        raise ParameterError(
            f"{where}.gamma_SV = {case.gamma_SV:g} is outside the allowed range "
            f"({spreading:.6g}, inf) of a liquid substrate at theta_Y = {case.theta_Y:g}: "
            f"below (1 + cos theta_Y)/2 gamma = gamma_SV + gamma_SL, there is no Neumann "
            f"triangle (the substrate spreads over the liquid)")
    return case
