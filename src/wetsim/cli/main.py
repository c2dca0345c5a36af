"""Command line: ``wetsim angles`` (analytic model), ``solve`` (a case file), ``plan`` (scenes).

    wetsim angles --theta-y 0.96 --gamma-sv 1.0 --softness 1.0 --transmission normal \
        [--k K] [--json]
    wetsim angles --theta-y 0.96 --softness inf --transmission vectorial --limit corner
    wetsim solve CASE.yaml -o CASE.nc     (a coupled case reports every continuation step)
    wetsim plan SCENE.yaml [SCENE.yaml ...]

Out-of-range input exits with status 2 and a message naming the parameter
and its allowed range.
"""

import argparse
import json
import math
import sys

import yaml

from wetsim import __version__
from wetsim.cases.case import ParameterError, case_from_mapping, check_number
from wetsim.physics.wedge import FLAMANT_K, TRANSMISSIONS

ANGLE_KEYS = ("theta_L", "theta_S", "theta_SL", "theta_SV", "f_z", "f_t", "f_n")
#: What ``wetsim angles --limit`` prints, in words (the first line of its output, and the
#: ``model`` of its JSON).
LIMITS = {
    "paper": "paper eqs. 3-8 closed by eq. 4 (symmetric ridge theta_SL = theta_SV)",
    "corner": "corner soft limit, docs/theory.md (C4)-(C5): V_z = 0 (normal: Neumann's "
              "triangle), tan theta_SV / tan theta_SL = sqrt(Gamma_wet/Gamma_dry), "
              "vectorial theta_L by eq. 3 at the corner",
}


def _number(text):
    """A float that also reads 'inf' (the soft limit)."""
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None


def _parser():
    parser = argparse.ArgumentParser(prog="wetsim", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"wetsim {__version__}")
    commands = parser.add_subparsers(dest="command", required=True)

    angles = commands.add_parser(
        "angles", help="contact angles of the analytic wedge model (paper eqs. 3-8)")
    angles.add_argument("--theta-y", type=_number, required=True,
                        help="Young's angle, rad, in (0, pi)")
    angles.add_argument("--gamma-sv", type=_number, default=1.0,
                        help="solid-vapour tension / gamma, > 0, with gamma_SV > "
                             "cos(theta_Y) (default 1)")
    angles.add_argument("--softness", type=_number, required=True,
                        help="gamma/(E a) in [0, inf]; 'inf' gives the soft limit")
    angles.add_argument("--transmission", choices=TRANSMISSIONS, default="normal",
                        help="force transmission model (default normal)")
    angles.add_argument("--k", type=_number, default=FLAMANT_K,
                        help=f"closure prefactor of eq. 4 (default 3/(2 pi) = {FLAMANT_K:.6f})")
    angles.add_argument("--limit", choices=tuple(LIMITS), default="paper",
                        help="soft limit (with --softness inf): 'paper', the root of eq. 7 or 8 "
                             "with a symmetric ridge (default); 'corner', the corner balance "
                             "V_z = 0 with the tilts split as sqrt(Gamma_wet/Gamma_dry) "
                             "(docs/theory.md section 4.4)")
    angles.add_argument("--json", action="store_true", help="print one JSON object")

    solve = commands.add_parser("solve", help="solve one case file (YAML) and write its netCDF")
    solve.add_argument("case", help="case file (YAML), see wetsim.cases.case")
    solve.add_argument("-o", "--output", required=True, help="netCDF file to write")

    plan = commands.add_parser(
        "plan", help="print the cases of scene files, the effects each needs and why, and the "
                     "expected time (nothing is computed or written)")
    plan.add_argument("scenes", nargs="+", metavar="SCENE",
                      help="scene file (YAML), see wetsim.studies.scenes")
    return parser


class StepPrinter:
    """Reports the continuation steps of a coupled solve on ``stream``.

    In a terminal, a bar redrawn in place per continuation (the solve, then
    the error-estimate solves); otherwise one line per step, e.g.
    ``solve: step 3: softness 0.25 of 10, 4 Newton iterations, residual
    3.1e-11, 2.0 s`` (what a pipeline job writes to its log).
    """

    BAR = 24

    def __init__(self, stream):
        self.stream = stream
        self.terminal = stream.isatty()
        self.label = None

    def __call__(self, label, step):
        if not self.terminal:
            print(f"{label}: {step.line()}", file=self.stream, flush=True)
            return
        if self.label not in (None, label):
            self.stream.write("\n")
        self.label = label
        filled = round(self.BAR * step.fraction)
        self.stream.write(f"\r{label}: [{'#' * filled}{'.' * (self.BAR - filled)}] "
                          f"{step.line()}\033[K")
        self.stream.flush()

    def close(self):
        """End the bar's line (in a terminal)."""
        if self.terminal and self.label is not None:
            self.stream.write("\n")
            self.stream.flush()


def _angles(args):
    for name, flag in (("theta_Y", "--theta-y"), ("gamma_SV", "--gamma-sv"),
                       ("softness", "--softness"), ("closure_k", "--k")):
        check_number(name, getattr(args, flag[2:].replace("-", "_")), flag)
    case = case_from_mapping({
        "model": "analytic", "theta_Y": args.theta_y, "gamma_SV": args.gamma_sv,
        "substrate": {"kind": "elastic", "softness": args.softness,
                      "transmission": args.transmission},
        "closure_k": args.k,
    }, where="wetsim angles")
    if args.limit == "corner":
        values = _corner_limit(case)
    else:
        from wetsim.physics.wedge import solve

        values = solve(case.theta_Y, case.gamma_SV, case.softness, case.transmission,
                       case.closure_k).as_dict()
    if args.json:
        print(json.dumps({"model": LIMITS[args.limit], **{key: values[key] for key in ANGLE_KEYS}}))
    else:
        print(f"# {LIMITS[args.limit]}")
        for key in ANGLE_KEYS:
            unit = "rad" if key.startswith("theta") else "gamma"
            print(f"{key:9s} {values[key]: .10f} {unit}")


def _corner_limit(case):
    """The corner soft limit (docs/theory.md section 4.4) of an analytic case at softness inf:
    Neumann's angles (normal) or (C4)-(C5) (vectorial); the liquid's force on the corner
    ``gamma (e_LV + e_wet)`` (C1) in the wet face's frame."""
    from wetsim.physics import corner

    if not math.isinf(case.softness):
        raise ParameterError(f"--limit corner is the soft limit: it needs --softness inf, not "
                             f"{case.softness:g}")
    gamma_wet, gamma_dry = corner.effective_tensions(case.theta_Y, case.gamma_SV,
                                                     case.transmission)
    if case.transmission == "vectorial":
        theta_L, theta_S, theta_SL, theta_SV = corner.vectorial_soft_limit(case.theta_Y,
                                                                           case.gamma_SV)
    else:
        theta_L, theta_S, theta_SL, theta_SV = corner.normal_soft_limit(case.theta_Y,
                                                                        case.gamma_SV)
    f_z = corner.corner_force(corner.liquid_direction(theta_L, theta_SL), theta_SL, theta_SV,
                              gamma_wet, gamma_dry)[1]
    return {"theta_L": theta_L, "theta_S": theta_S, "theta_SL": theta_SL,
            "theta_SV": theta_SV, "f_z": float(f_z), "f_t": 1.0 + math.cos(theta_L),
            "f_n": math.sin(theta_L)}


def _solve(args):
    from wetsim.cases import solver
    from wetsim.io import netcdf

    try:
        with open(args.case) as handle:
            mapping = yaml.safe_load(handle)
    except (OSError, yaml.YAMLError) as error:
        raise ParameterError(f"cannot read case file {args.case}: {error}") from None
    case = case_from_mapping(mapping if mapping is not None else {}, where=args.case)
    printer = StepPrinter(sys.stderr)
    result = solver.solve_case(case, progress=printer)
    printer.close()
    netcdf.write_case(result, args.output)
    status = "converged" if result.converged else "NOT CONVERGED"
    print(f"{case.case_id()}: {status}, residual {result.residual:.3g}, "
          f"{result.iterations} iterations, {result.wall_time:.3g} s -> {args.output}")
    return 0 if result.converged else 1


def _plan(args):
    from wetsim.studies.scenes import combined_text, load_scene

    plans = [load_scene(path).plan() for path in args.scenes]
    texts = [plan.text() for plan in plans]
    if len(plans) > 1:
        texts.append(combined_text(plans))
    print("\n\n".join(texts))
    return 0


def main(argv=None):
    args = _parser().parse_args(argv)
    try:
        if args.command == "angles":
            return _angles(args) or 0
        if args.command == "plan":
            return _plan(args)
        return _solve(args)
    except ParameterError as error:
        print(f"wetsim: error: {error}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
