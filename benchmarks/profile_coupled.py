"""Where the time of a coupled DFT-elasticity case goes: a profile of ``wetsim.cases.solver.solve_case``.

    python -m benchmarks.profile_coupled [--quick] [--output-dir DIR]   # 3 cases, default resolution

Cases: theta_Y = 0.96, gamma_SV = 1, h/a = 1000, normal transmission at
softness 10 and 1000, vectorial at 1000, each solved by ``solve_case`` (the
continuation from the rigid state and the two error-estimate solves at 2h
and 4h of ``solver.solve_dft_elastic``).  Per case, after one untraced run
for the reference wall time, one run under cProfile and under a tracer
(:mod:`benchmarks.tracing`) that times the solver's functions and the numba entry
points per call path.  Then, at the converged state, the cost of the
``_integral_kernel`` calls of one residual is split into outer pieces,
inner pieces (Gauss-Legendre) and loop (:mod:`benchmarks.kernel_split`).

Last, child processes solve normal 10 (and vectorial 1000) with OpenBLAS on
its default thread count, on one thread, and on one thread with one numba
thread, and with ``OMP_WAIT_POLICY=passive``, alternated, and time the LU of
the corrector's Jacobian back to back and right after the Jacobian's numba
kernels in each (skipped when ``OPENBLAS_NUM_THREADS`` is set).

Writes ``profile_coupled.md`` (tables and the ranked opportunities) and
``profile_coupled.json`` (every number); with ``OPENBLAS_NUM_THREADS=n`` set,
``profile_coupled_openblas<n>.*``; ``--quick``: the 'fast' preset, normal softness 1
only, one child of each of two thread settings, ``profile_coupled_quick.*``.  No numerics of
wetsim are changed; the tracer only wraps functions of this process.
"""

import cProfile
import io
import json
import os
import pstats
import sys
import time

import numpy as np
import scipy

from benchmarks import kernel_split
from benchmarks.harness import (
    ROOT,
    busy_lines,
    cpu_busy_fraction,
    machine,
    machine_line,
    markdown_table,
    parser,
    stem,
    timestamp,
    write_record,
)
from benchmarks.tracing import Tracer
from wetsim.cases import solver
from wetsim.cases.case import case_from_mapping
from wetsim.kernels import domain, layer
from wetsim.numerics import assembly, continuation, newton
from wetsim.physics import elastic
from wetsim.physics.elastic import (
    DEPTH_RULE,
    ElasticProblem,
    ElasticSolid,
    WedgeLiquid,
)
from wetsim.physics.rigid_wedge import RigidWedgeProblem

CASES = [("normal", 10.0), ("normal", 1000.0), ("vectorial", 1000.0)]
KERNELS = ("_integral_kernel", "_gradient_kernel", "_vertex_derivative_kernel",
           "_ray_turn_kernel", "_comoving_kernel", "_solid_angle_kernel")
KERNEL_NAMES = {f"domain.{k}" for k in KERNELS} | {"layer._assemble"}
COUPLED_METHODS = ("residual", "jacobian", "fields", "traction", "depth_field", "vectorial_part",
                   "_vectorial_derivatives", "_depth_derivatives", "rigid_start")
SOLID_METHODS = ("__init__", "stress", "normals", "local_stress_derivatives",
                 "normal_derivatives")
LIQUID_METHODS = ("equilibrium", "ray_column")


def make_case(transmission, softness, resolution):
    return case_from_mapping({
        "model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0,
        "substrate": {"kind": "elastic", "softness": softness, "h_over_a": 1000.0,
                      "transmission": transmission},
        "resolution": resolution})


# -- tracing ---------------------------------------------------------------
def _pairs_targets(start, tangent, s0, s1, *rest):
    """Pairs of a kernel called as (start, tangent, s0, s1, [arc,] targets, ...)."""
    targets = next(a for a in rest if isinstance(a, np.ndarray) and a.ndim == 2)
    return targets.shape[0] * start.shape[0]


def _solid_angle_pairs(start, tangent, s0, s1, vertices, scale, arc, targets, rtol):
    return targets.shape[0] * start.shape[0]


def label_of(stack):
    for name in stack:
        if name.startswith("_elastic_solve["):
            return name[len("_elastic_solve["):-1]
    return None


def install(tracer, captured):
    """Wrap the solver's functions and the numba entry points; fill ``captured`` from returns."""
    for name in KERNELS:
        pairs = _solid_angle_pairs if name == "_solid_angle_kernel" else _pairs_targets
        tracer.wrap(domain, name, f"domain.{name}", pairs=pairs)
    tracer.wrap(layer, "_assemble", "layer._assemble",
                pairs=lambda xt, xn, *rest: len(xt) * len(xn))
    tracer.wrap(solver, "solve_case", "solve_case")

    def keep(token, result):
        captured.setdefault("solves", {})[token] = result

    tracer.wrap(solver, "_elastic_solve", "_elastic_solve",
                label=lambda case, resolution, deadline, progress, label, *_, **__: label,
                before=lambda case, resolution, deadline, progress, label, *_, **__: label,
                after=keep)
    tracer.wrap(solver, "solve_with_continuation", "continuation")
    tracer.wrap(solver, "solve_near", "continuation")

    def corrector_before(*args, **kwargs):
        return tracer.counts["ElasticProblem.jacobian"]

    def corrector_after(jacobians_before, result):
        solution, _ = result
        entry = captured.setdefault("correctors", {}).setdefault(label_of(tracer.stack), [])
        entry.append({"iterations": solution.iterations, "converged": solution.converged,
                      "jacobians": tracer.counts["ElasticProblem.jacobian"] - jacobians_before})

    tracer.wrap(continuation, "corrector", "corrector", before=corrector_before,
                after=corrector_after)
    tracer.wrap(continuation, "newton", "newton")
    tracer.wrap(assembly, "newton", "newton")
    tracer.wrap(assembly, "point_derivatives", "point_derivatives")
    tracer.wrap(newton, "lu_factor", "lu_factor")
    tracer.wrap(newton, "lu_solve", "lu_solve")
    tracer.wrap(continuation, "softness_derivative", "softness_derivative")
    tracer.wrap(continuation, "metric", "metric")
    tracer.wrap(elastic, "influence_matrix", "influence_matrix")
    for method in COUPLED_METHODS:
        tracer.wrap(ElasticProblem, method, f"ElasticProblem.{method}")
    for method in SOLID_METHODS:
        tracer.wrap(ElasticSolid, method, f"ElasticSolid.{method}")
    for method in LIQUID_METHODS:
        tracer.wrap(WedgeLiquid, method, f"WedgeLiquid.{method}")

    def rigid_after(token, result):
        captured.setdefault("rigid_iterations", {}).setdefault(
            label_of(tracer.stack), []).append(result.iterations)

    tracer.wrap(RigidWedgeProblem, "solve", "RigidWedgeProblem.solve", after=rigid_after)
    tracer.wrap(RigidWedgeProblem, "residual", "RigidWedgeProblem.residual")
    tracer.wrap(RigidWedgeProblem, "jacobian", "RigidWedgeProblem.jacobian")


def names_of(path):
    """The path without its continuation label (``_elastic_solve[...]`` -> ``_elastic_solve``)."""
    return tuple("_elastic_solve" if n.startswith("_elastic_solve[") else n for n in path)


RESIDUAL_PARTS = (("ElasticProblem.depth_field", "residual: F by the depth integral (vectorial)"),
                  ("ElasticSolid.stress", "residual: stress at the solid nodes (DFT + Laplace)"),
                  ("WedgeLiquid.equilibrium", "residual: state (nodes, boundaries)"),
                  ("ElasticProblem.vectorial_part", "residual: -d(F t)/dx"),
                  ("ElasticSolid.normals", "residual: normals"))
RAY = "Jacobian: ray-angle column (exact, ray_column)"
JACOBIAN_PARTS = (("WedgeLiquid.ray_column", RAY),
                  ("ElasticProblem._depth_derivatives", "Jacobian: dF/dshape (_depth_derivatives)"),
                  ("ElasticProblem._vectorial_derivatives",
                   "Jacobian: d(-d(F t)/dx)/dP, F frozen (_vectorial_derivatives)"),
                  ("point_derivatives",
                   "Jacobian: DFT boundary derivatives (assembly.point_derivatives)"),
                  ("ElasticSolid.local_stress_derivatives",
                   "Jacobian: local differences (Laplace stress, normals)"),
                  ("ElasticSolid.normal_derivatives",
                   "Jacobian: local differences (Laplace stress, normals)"))
RECOMPUTED = ("ElasticProblem.fields", "WedgeLiquid.equilibrium", "ElasticSolid.stress",
              "ElasticProblem.depth_field", "ElasticSolid.normals")
RECOMPUTE = "Jacobian: state, stress and F not kept from the residual (ElasticProblem.fields)"
JAC_REST = "Jacobian: NumPy assembly (G @ dt, chain rule, loops over nodes)"
RESIDUAL_REST = "residual: interface rows (I_L + beta I_S at lv), G @ t"
CATEGORY_ORDER = [
    "setup: ElasticSolid (nodes, influence matrix)",
    "rigid start (interface Newton on the undeformed solid)",
    *[label for _, label in RESIDUAL_PARTS], RESIDUAL_REST,
    RECOMPUTE, *dict.fromkeys(label for _, label in JACOBIAN_PARTS), JAC_REST,
    "LU factorisation (scipy lu_factor)", "LU solves (scipy lu_solve)",
    "continuation and Newton bookkeeping", "post-processing (angles, forces, profiles)",
]


def category(path):
    names = names_of(path)
    if "ElasticSolid.__init__" in names:
        return CATEGORY_ORDER[0]
    if "ElasticProblem.rigid_start" in names:
        return CATEGORY_ORDER[1]
    if "lu_factor" in names:
        return "LU factorisation (scipy lu_factor)"
    if "lu_solve" in names:
        return "LU solves (scipy lu_solve)"
    if "ElasticProblem.jacobian" in names:
        rest = names[names.index("ElasticProblem.jacobian") + 1:]
        if rest and rest[0] in RECOMPUTED:
            return RECOMPUTE
        for name, label in JACOBIAN_PARTS:
            if name in rest:
                return label
        return JAC_REST
    if "ElasticProblem.residual" in names:
        rest = names[names.index("ElasticProblem.residual") + 1:]
        for name, label in RESIDUAL_PARTS:
            if name in rest:
                return label
        return RESIDUAL_REST
    if {"newton", "corrector", "continuation", "_elastic_solve"} & set(names):
        return "continuation and Newton bookkeeping"
    return "post-processing (angles, forces, profiles)"


def is_kernel(path):
    return path[-1] in KERNEL_NAMES


def analyse(tracer, captured, total_wall):
    """Categories, counts and per-kernel numbers from a traced run."""
    own = tracer.self_times()
    own_cpu = tracer.self_times(cpu=True)
    categories = {}
    for path, seconds in own.items():
        entry = categories.setdefault(category(path), {"seconds": 0.0, "kernel_seconds": 0.0,
                                                       "cpu_seconds": 0.0})
        entry["seconds"] += seconds
        entry["cpu_seconds"] += own_cpu[path]
        if is_kernel(path):
            entry["kernel_seconds"] += seconds
    traced_total = tracer.total(lambda p: p == ("solve_case",))[0]
    traced_cpu = tracer.cpu[("solve_case",)]
    for entry in categories.values():
        entry["share"] = entry["seconds"] / traced_total
        entry["cpu_share"] = entry["cpu_seconds"] / traced_cpu

    def calls(pred):
        return sum(rec[1] for path, rec in tracer.records.items() if pred(names_of(path)))

    def seconds(pred):
        return tracer.total(lambda p: pred(names_of(p)))[0]

    per_label = {}
    for label in captured.get("solves", {}):
        in_label = (lambda lab: lambda p: f"_elastic_solve[{lab}]" in p)(label)
        problem, solution = captured["solves"][label]

        def under(pred, in_label=in_label):
            return lambda p: in_label(p) and pred(names_of(p))

        newton_res = under(lambda n: n[-1] == "ElasticProblem.residual" and n[-2] == "newton")
        jac = under(lambda n: n[-1] == "ElasticProblem.jacobian")
        correctors = captured.get("correctors", {}).get(label, [])
        iterations = sum(c["iterations"] for c in correctors)
        r_newton = sum(tracer.records[p][1] for p in tracer.records if newton_res(p))
        res_pairs = sum(rec[2] for p, rec in tracer.records.items()
                        if in_label(p) and is_kernel(p) and "ElasticProblem.residual" in p
                        and "ElasticProblem.jacobian" not in p and "newton" in p)
        jac_pairs = sum(rec[2] for p, rec in tracer.records.items()
                        if in_label(p) and is_kernel(p) and "ElasticProblem.jacobian" in p)
        n_jac = sum(tracer.records[p][1] for p in tracer.records if jac(p))
        per_label[label] = {
            "wall_s": tracer.total(lambda p, lab=label: p[-1] == f"_elastic_solve[{lab}]")[0],
            "unknowns": problem.n_angles + 2 * problem.n_solid,
            "interface_nodes": problem.n_angles, "solid_nodes": problem.n_solid,
            "field_nodes": int(problem.solid.field.sum()), "depth_nodes": int(problem.solid.depth.sum()),
            "converged": bool(solution.converged),
            "continuation_steps": solution.continuation_steps,
            "correctors": len(correctors),
            "newton_iterations": iterations,
            "residuals_newton": r_newton,
            "line_search_backtracks": r_newton - len(correctors) - iterations,
            "discarded_chord_steps": sum(max(0, c["jacobians"] - 1) for c in correctors),
            "jacobians": n_jac,
            "lu_factor": sum(tracer.records[p][1] for p in tracer.records
                             if under(lambda n: n[-1] == "lu_factor")(p)),
            "lu_solve": sum(tracer.records[p][1] for p in tracer.records
                            if under(lambda n: n[-1] == "lu_solve")(p)),
            "rigid_start_iterations": captured.get("rigid_iterations", {}).get(label, []),
            "pairs_per_residual": res_pairs / max(1, r_newton),
            "pairs_per_jacobian": jac_pairs / max(1, n_jac),
            "seconds_per_residual": tracer.total(newton_res)[0] / max(1, r_newton),
            "seconds_per_jacobian": tracer.total(jac)[0] / max(1, n_jac),
            "seconds_per_lu_factor": tracer.total(under(lambda n: n[-1] == "lu_factor"))[0]
            / max(1, sum(tracer.records[p][1] for p in tracer.records
                         if under(lambda n: n[-1] == "lu_factor")(p))),
        }

    kernels = {}
    for path, (secs, n, pairs) in tracer.records.items():
        if not is_kernel(path):
            continue
        key = (path[-1], category(path))
        entry = kernels.setdefault(key, [0.0, 0, 0])
        entry[0] += own[path]
        entry[1] += n
        entry[2] += pairs
    kernel_rows = sorted(({"kernel": k, "category": c, "seconds": s, "calls": n, "pairs": p,
                           "ns_per_pair": 1e9 * s / p if p else None}
                          for (k, c), (s, n, p) in kernels.items()),
                         key=lambda r: -r["seconds"])
    jac_total = seconds(lambda n: n[-1] == "ElasticProblem.jacobian")
    jac_kernels = sum(own[p] for p in own if is_kernel(p) and "ElasticProblem.jacobian" in p)
    summary = {
        "traced_total_s": traced_total, "traced_cpu_s": traced_cpu,
        "untraced_wall_s": total_wall,
        "kernels_s": sum(own[p] for p in own if is_kernel(p)),
        "integral_kernel_s": sum(own[p] for p in own if p[-1] == "domain._integral_kernel"),
        "residual_newton_s": seconds(lambda n: n[-1] == "ElasticProblem.residual"
                                     and n[-2] == "newton"),
        "jacobian_s": jac_total, "jacobian_kernels_s": jac_kernels,
        "jacobian_numpy_s": jac_total - jac_kernels,
        "lu_factor_s": seconds(lambda n: n[-1] == "lu_factor"
                               and "ElasticProblem.rigid_start" not in n),
        "lu_solve_s": seconds(lambda n: n[-1] == "lu_solve"
                              and "ElasticProblem.rigid_start" not in n),
        "rigid_start_s": seconds(lambda n: n[-1] == "ElasticProblem.rigid_start"),
        "setup_s": seconds(lambda n: n[-1] == "ElasticSolid.__init__"),
        "depth_field_calls": tracer.counts["ElasticProblem.depth_field"],
        "bookkeeping_s": categories.get("continuation and Newton bookkeeping",
                                        {"seconds": 0.0})["seconds"],
    }
    return {"summary": summary, "categories": categories, "per_solve": per_label,
            "kernels": kernel_rows}


def tree_rows(tracer, total, threshold=0.005):
    """The call tree (continuation labels merged), nodes above ``threshold`` of the total."""
    merged = {}
    for path, (secs, n, pairs) in tracer.records.items():
        key = names_of(path)
        entry = merged.setdefault(key, [0.0, 0, 0])
        entry[0] += secs
        entry[1] += n
        entry[2] += pairs
    own = {k: v[0] for k, v in merged.items()}
    for key, value in merged.items():
        if len(key) > 1 and key[:-1] in own:
            own[key[:-1]] -= value[0]
    rows = []
    for key in sorted(merged):
        secs, n, pairs = merged[key]
        if secs < threshold * total:
            continue
        rows.append({"path": list(key), "depth": len(key) - 1, "seconds": secs,
                     "self_seconds": own[key], "calls": n, "pairs": pairs})
    return rows


# -- cProfile --------------------------------------------------------------
def short(filename):
    for marker in ("site-packages/", "src/"):
        if marker in filename:
            return filename.split(marker, 1)[1]
    return filename


def top_functions(profile, key, n):
    stats = pstats.Stats(profile, stream=io.StringIO())
    rows = []
    for (filename, line, func), (cc, nc, tt, ct, _) in stats.stats.items():
        if filename.endswith("tracing.py") or filename.endswith("profile_coupled.py"):
            continue            # the tracer's wrappers
        rows.append({"function": f"{short(filename)}:{line}({func})", "calls": nc,
                     "tottime_s": tt, "cumtime_s": ct})
    rows.sort(key=lambda r: -r[key])
    return rows[:n]


# -- kernel split at the converged state -------------------------------------
def kernel_split_at(problem, solution):
    """The ``_integral_kernel`` calls of one residual at the converged state, split."""
    z = solution.z
    f = problem.fields(z)
    P, lv = f.P - f.origin, f.lv - f.origin  # the boundaries are in the line's frame
    liquid, solid = f.boundaries["liquid"], f.boundaries["solid"]
    calls = {"liquid at interface nodes": (liquid, lv), "solid at interface nodes": (solid, lv),
             "liquid at field nodes": (liquid, P[problem.solid.field]),
             "solid at field nodes": (solid, P[problem.solid.field])}
    if problem.transmission == "vectorial":
        _, normals = elastic.surface_frames(P)
        depths = DEPTH_RULE[0]
        targets = (P[problem.solid.depth, None, :] - depths[None, :, None]
                   * normals[problem.solid.depth, None, :]).reshape(-1, 2)
        calls["liquid at depth points (F)"] = (liquid, targets)
    return {name: kernel_split.split(boundary, targets, threads=1)
            for name, (boundary, targets) in calls.items()}


# -- OpenBLAS threads --------------------------------------------------------
BLAS_CHILD = """
import json, statistics, time
import numpy as np
from scipy.linalg import lu_factor
from wetsim.numerics.continuation import softness_derivative
from wetsim.physics.elastic import ElasticProblem
from wetsim.cases.resolution import PRESETS
from wetsim.cases.case import case_from_mapping
from wetsim.cases.solver import solve_case

def case(transmission, softness, resolution):
    return case_from_mapping({{"model": "dft", "theta_Y": 0.96, "gamma_SV": 1.0,
        "substrate": {{"kind": "elastic", "softness": softness, "h_over_a": 1000.0,
                      "transmission": transmission}}, "resolution": resolution}})

solve_case(case("normal", 1.0, "fast"))            # load the numba cache
problem = ElasticProblem.wedge(0.96, 1.0, {softness!r}, 1000.0, PRESETS[{resolution!r}],
                         transmission={transmission!r})
z = problem.rigid_start()

def bordered():
    \"\"\"The corrector's matrix at z: the Jacobian, the softness column, the natural row.\"\"\"
    matrix = np.zeros((len(z) + 1, len(z) + 1))
    matrix[:-1, :-1] = problem.jacobian(z)
    matrix[:-1, -1] = softness_derivative(problem, z)
    matrix[-1, -1] = 1.0
    return matrix

matrix = bordered()
lu, after = [], []
for _ in range(8):                                  # back to back
    start = time.perf_counter()
    lu_factor(matrix)
    lu.append(time.perf_counter() - start)
for _ in range(4):                                  # right after the Jacobian's numba kernels
    fresh = bordered()
    start = time.perf_counter()
    lu_factor(fresh)
    after.append(time.perf_counter() - start)
out = {{"lu_min_s": min(lu[1:]), "lu_median_s": statistics.median(lu[1:]),
        "lu_after_jacobian_s": statistics.median(after), "lu_size": len(matrix)}}
start, cpu = time.perf_counter(), time.process_time()
result = solve_case(case({transmission!r}, {softness!r}, {resolution!r}))
out.update(case_s=time.perf_counter() - start, case_cpu_s=time.process_time() - cpu,
           converged=result.converged)
print(json.dumps(out))
"""
#: Thread settings of the children: name -> environment changes.
THREAD_SETTINGS = {
    "default": {},
    "OPENBLAS_NUM_THREADS=1": {"OPENBLAS_NUM_THREADS": "1"},
    "OPENBLAS_NUM_THREADS=1, NUMBA_NUM_THREADS=1": {"OPENBLAS_NUM_THREADS": "1",
                                                    "NUMBA_NUM_THREADS": "1"},
    "OMP_WAIT_POLICY=passive": {"OMP_WAIT_POLICY": "passive"},
}
#: (transmission, softness, repeats, settings) of the experiment.
THREAD_CASES = (("normal", 10.0, 3, tuple(THREAD_SETTINGS)),
                ("vectorial", 1000.0, 2, ("default", "OPENBLAS_NUM_THREADS=1")))


def blas_threads(transmission, softness, resolution, repeats, settings):
    """``solve_case`` and the LU of the corrector's Jacobian at the rigid start (back to back
    and right after the Jacobian's numba kernels) in child processes with the thread
    ``settings`` (names of :data:`THREAD_SETTINGS`), alternated."""
    import statistics
    import subprocess
    code = BLAS_CHILD.format(transmission=transmission, softness=softness,
                             resolution=resolution)
    base = {k: v for k, v in os.environ.items()
            if k not in ("OPENBLAS_NUM_THREADS", "NUMBA_NUM_THREADS", "OMP_NUM_THREADS",
                         "OMP_WAIT_POLICY")}
    runs = {name: [] for name in settings}
    for _ in range(repeats):
        for name in settings:
            busy, load = cpu_busy_fraction(0.5), os.getloadavg()[0]
            proc = subprocess.run([sys.executable, "-c", code],
                                  env={**base, **THREAD_SETTINGS[name]},
                                  cwd=ROOT, capture_output=True, text=True, check=False)
            if proc.returncode != 0:
                raise RuntimeError(f"thread-settings child failed:\n{proc.stderr}")
            runs[name].append({**json.loads(proc.stdout.strip().splitlines()[-1]),
                               "busy_before": busy, "load_before": load})
    first = runs[settings[0]][0]
    out = {"case": f"{transmission} {softness:g} {resolution}", "transmission": transmission,
           "softness": softness, "lu_size": first["lu_size"], "repeats": repeats,
           "load_average_1min_at_end": os.getloadavg()[0], "settings": {}}
    keys = ["case_s", "case_cpu_s", "lu_min_s", "lu_median_s", "lu_after_jacobian_s"]
    for name, records in runs.items():
        entry = {key: statistics.median(r[key] for r in records) for key in keys}
        entry["samples_case_s"] = [r["case_s"] for r in records]
        entry["samples_busy_before"] = [r["busy_before"] for r in records]
        entry["samples_load_before"] = [r["load_before"] for r in records]
        entry["converged"] = all(r["converged"] for r in records)
        out["settings"][name] = entry
    default, one = out["settings"]["default"], out["settings"]["OPENBLAS_NUM_THREADS=1"]
    out["case_speedup_1_blas_thread"] = default["case_s"] / one["case_s"]
    out["lu_speedup_1_blas_thread"] = default["lu_median_s"] / one["lu_median_s"]
    out["lu_after_jacobian_speedup_1_blas_thread"] = (default["lu_after_jacobian_s"]
                                                      / one["lu_after_jacobian_s"])
    return out


# -- run -------------------------------------------------------------------
def profile_case(transmission, softness, resolution, reference, top):
    case = make_case(transmission, softness, resolution)
    untraced = None
    if reference:
        start = time.perf_counter()
        result = solver.solve_case(case)
        untraced = time.perf_counter() - start
        assert result.converged, result.reason
    captured = {}
    profile = cProfile.Profile()
    with Tracer() as tracer:
        install(tracer, captured)
        load = os.getloadavg()[0]
        start = time.perf_counter()
        profile.enable()
        result = solver.solve_case(case)
        profile.disable()
        wall = time.perf_counter() - start
    assert result.converged, result.reason
    analysis = analyse(tracer, captured, untraced)
    problem, solution = captured["solves"]["solve"]
    return {
        "transmission": transmission, "softness": softness, "resolution": resolution,
        "load_average_1min_at_start": load,
        "profiled_wall_s": wall, "untraced_wall_s": untraced,
        "result": {"theta_L": result.values["theta_L"], "theta_S": result.values["theta_S"],
                   "iterations": result.iterations, "status": result.status},
        **analysis,
        "tree": tree_rows(tracer, analysis["summary"]["traced_total_s"]),
        "cprofile_cumulative": top_functions(profile, "cumtime_s", top),
        "cprofile_own": top_functions(profile, "tottime_s", top),
        "kernel_split": kernel_split_at(problem, solution),
    }


# -- opportunities ---------------------------------------------------------
def opportunities(run, blas=None):
    """The biggest exact savings of a case, ranked by the share of its time they would save."""
    cat = run["categories"]
    total = run["summary"]["traced_total_s"]
    main = run["per_solve"]["solve"]

    def share(name):
        return cat.get(name, {"seconds": 0.0})["seconds"] / total

    items = []
    lu = share("LU factorisation (scipy lu_factor)")
    n, ns = main["unknowns"] + 1, main["solid_nodes"]
    reduced = 1.0 - ((n - ns) / n) ** 3
    items.append({
        "name": "LU of the full system although u_x is an output",
        "saving": lu * reduced,
        "text": (f"lu_factor takes {lu:.0%} of the case ({main['seconds_per_lu_factor'] * 1e3:.0f} "
                 f"ms per factorisation of {n} unknowns). Without horizontal_displacement the "
                 f"u_x columns hold only I/softness (u_x moves nothing): eliminate them (block "
                 f"triangular; u_x from the other unknowns) and factorise {n - ns} unknowns, "
                 f"{reduced:.0%} less LU work: saves {lu * reduced:.0%}.")})
    if blas:
        same = [e for e in blas if (e["transmission"], e["softness"])
                == (run["transmission"], run["softness"])]
        experiment = (same or blas)[0]
        default = experiment["settings"]["default"]
        one = experiment["settings"]["OPENBLAS_NUM_THREADS=1"]
        saving = max(0.0, 1.0 - 1.0 / experiment["case_speedup_1_blas_thread"])
        text = (f"With OPENBLAS_NUM_THREADS=1 the whole {experiment['case']} case takes "
                f"{one['case_s']:.1f} s instead of {default['case_s']:.1f} s "
                f"({experiment['case_speedup_1_blas_thread']:.2f}x, medians of "
                f"{experiment['repeats']} child processes; CPU time {one['case_cpu_s']:.1f} s "
                f"instead of {default['case_cpu_s']:.1f} s)")
        if not same:
            text += " (measured on that case, not on this one)"
        text += (f". The LU of the corrector's Jacobian ({experiment['lu_size']} unknowns) "
                 f"takes {default['lu_after_jacobian_s'] * 1e3:.0f} ms right after the "
                 f"Jacobian's numba kernels (as in Newton) against "
                 f"{one['lu_after_jacobian_s'] * 1e3:.0f} ms with one BLAS thread, and "
                 f"{default['lu_median_s'] * 1e3:.0f} against {one['lu_median_s'] * 1e3:.0f} ms "
                 f"back to back.")
        passive = experiment["settings"].get("OMP_WAIT_POLICY=passive")
        if passive:
            text += (f" With OMP_WAIT_POLICY=passive (numba's OpenMP workers sleep at once "
                     f"instead of spinning after each parallel region) and OpenBLAS on its "
                     f"default threads the case takes {passive['case_s']:.1f} s (CPU "
                     f"{passive['case_cpu_s']:.1f} s): two thread pools, each as large as the "
                     f"machine, spin and compete for the 2 cores whenever the solver switches "
                     f"between numba kernels and the LU, whose many synchronisations then wait "
                     f"for a descheduled thread.")
        text += (" Limit BLAS to one thread in the solver processes (threadpoolctl "
                 "threadpool_limits(1, 'blas') around the solve, or OPENBLAS_NUM_THREADS=1 "
                 "before numpy is imported, in the CLI and in workflow/scripts/solve_case.py, "
                 "which sets only the numba threads).")
        items.append({"name": "OpenBLAS threads competing with the numba threads",
                      "saving": saving, "text": text, "measured_on": experiment["case"]})
    per_res = main["seconds_per_residual"]
    wasted = sum(s["line_search_backtracks"] + s["discarded_chord_steps"]
                 for s in run["per_solve"].values())
    wasted_s = sum((s["line_search_backtracks"] + s["discarded_chord_steps"])
                   * s["seconds_per_residual"] for s in run["per_solve"].values())
    items.append({
        "name": "residuals that Newton throws away",
        "saving": wasted_s / total,
        "text": (f"{wasted} residuals (line-search halvings and chord steps rejected for a "
                 f"fresh Jacobian) cost {wasted_s / total:.0%} of the case "
                 f"({per_res * 1e3:.0f} ms per residual at the main resolution); an upper "
                 f"bound of what a better step control could save.")})
    split = run["kernel_split"]
    full = sum(v["full_s"] for v in split.values())
    inner = sum(v["inner_only_s"] for v in split.values())
    outer = sum(v["outer_only_s"] for v in split.values())
    kernel_share = run["summary"]["integral_kernel_s"] / total
    items.append({
        "name": "cost per pair of _integral_kernel",
        "saving": None,
        "text": (f"_integral_kernel is {kernel_share:.0%} of the case. In one residual at the "
                 f"converged state its calls take {full * 1e3:.1f} ms for "
                 f"{sum(v['pairs'] for v in split.values()) / 1e6:.2f} M pairs "
                 f"({1e9 * full / sum(v['pairs'] for v in split.values()):.0f} ns per pair "
                 f"on 1 thread); the inner pieces alone (Gauss-Legendre "
                 f"of order {domain.GAUSS_ORDER} on {sum(v['inner_pairs'] for v in split.values())}"
                 f" pairs) {inner * 1e3:.1f} ms ({inner / full:.0%}), the outer pieces alone "
                 f"(angles and tails) {outer * 1e3:.1f} ms ({outer / full:.0%}).")})
    solves = run["per_solve"]
    if len(solves) > 1:
        est = sum(v["wall_s"] for k, v in solves.items() if k != "solve") / total
        coarse = [v for k, v in solves.items() if k != "solve"]
        rows = ", ".join(f"{v['unknowns']} unknowns: residual {v['seconds_per_residual'] * 1e3:.0f}"
                         f" ms, Jacobian {v['seconds_per_jacobian'] * 1e3:.0f} ms, LU "
                         f"{v['seconds_per_lu_factor'] * 1e3:.0f} ms" for v in coarse)
        items.append({
            "name": "error-estimate solves",
            "saving": None,
            "text": (f"The continuations at 2h and 4h take {est:.0%} of the case, "
                     f"{est * total / main['wall_s']:.2f} times the main solve, where a cost "
                     f"~ N^2 per call would give "
                     f"{sum((v['unknowns'] / main['unknowns']) ** 2 for v in coarse):.2f} times: "
                     f"the main solve ({main['unknowns']} unknowns) has residual "
                     f"{main['seconds_per_residual'] * 1e3:.0f} ms, Jacobian "
                     f"{main['seconds_per_jacobian'] * 1e3:.0f} ms, LU "
                     f"{main['seconds_per_lu_factor'] * 1e3:.0f} ms; {rows}."
                     + (" The small problems pay per-call costs that do not shrink with N (the "
                        "LU, parallel regions, Python), with the same numbers of continuation "
                        "steps and Newton iterations."
                        if est * total / main["wall_s"] > 1.5 * sum(
                            (v["unknowns"] / main["unknowns"]) ** 2 for v in coarse)
                        else " About as N^2 predicts."))})
    if "residual: F by the depth integral (vectorial)" in cat:
        f_evals = run["summary"].get("depth_field_calls")
        f_share = sum(v["seconds"] for k, v in cat.items()
                      if k in ("residual: F by the depth integral (vectorial)",
                               "Jacobian: dF/dshape (_depth_derivatives)")) / total
        depth = run["kernel_split"].get("liquid at depth points (F)")
        text = f"F (residual) and dF/dshape (Jacobian) take {f_share:.0%} of the case."
        if depth:
            text += (f" One F is {depth['targets']} depth points x {depth['segments']} segments "
                     f"= {depth['pairs'] / 1e6:.2f} M pairs, {depth['full_s'] * 1e3:.0f} ms on 1 "
                     f"thread ({1e9 * depth['full_s'] / depth['pairs']:.0f} ns per pair), "
                     f"{depth['outer_only_s'] / depth['full_s']:.0%} of it the outer pieces "
                     f"(angles and tails: the depth points are mostly far from the liquid) and "
                     f"{depth['inner_only_s'] / depth['full_s']:.0%} the inner pieces.")
        if f_evals:
            text += (f" F is evaluated {f_evals} times in the case (residuals, Jacobians when "
                     f"not kept from the residual, post-processing).")
        items.append({"name": "F by the depth integral (vectorial)", "saving": None,
                      "text": text})
    ranked = sorted([i for i in items if i["saving"] is not None], key=lambda i: -i["saving"])
    return ranked + [i for i in items if i["saving"] is None]


# -- report ----------------------------------------------------------------
def fmt_s(seconds):
    return f"{seconds * 1e3:.1f} ms" if seconds < 1 else f"{seconds:.2f} s"


def case_markdown(run, top):
    s = run["summary"]
    total = s["traced_total_s"]
    title = f"{run['transmission']}, softness {run['softness']:g}, {run['resolution']}"
    lines = [f"## {title}", "",
             f"Wall time: {fmt_s(run['untraced_wall_s']) if run['untraced_wall_s'] else 'n/a'} "
             f"untraced, {fmt_s(run['profiled_wall_s'])} under cProfile and the tracer "
             f"(1-min load average {run['load_average_1min_at_start']:.2f} at its start); "
             f"theta_L = {run['result']['theta_L']:.6f}, theta_S = {run['result']['theta_S']:.6f}"
             f". Shares below are of the profiled run (the tracer and cProfile add a few "
             f"per cent; the gap between the two wall times is mostly other jobs' load).", "",
             "### Where the time goes", ""]
    rows = [["numba kernels (all)", fmt_s(s["kernels_s"]), f"{s['kernels_s'] / total:.0%}"],
            ["  of which domain._integral_kernel", fmt_s(s["integral_kernel_s"]),
             f"{s['integral_kernel_s'] / total:.0%}"],
            ["residual evaluations by Newton (chord steps, line search)",
             fmt_s(s["residual_newton_s"]), f"{s['residual_newton_s'] / total:.0%}"],
            ["Jacobian assembly (all)", fmt_s(s["jacobian_s"]), f"{s['jacobian_s'] / total:.0%}"],
            ["  of which compiled kernels", fmt_s(s["jacobian_kernels_s"]),
             f"{s['jacobian_kernels_s'] / total:.0%}"],
            ["  of which Python / NumPy", fmt_s(s["jacobian_numpy_s"]),
             f"{s['jacobian_numpy_s'] / total:.0%}"],
            ["LU factorisations (coupled)", fmt_s(s["lu_factor_s"]),
             f"{s['lu_factor_s'] / total:.0%}"],
            ["LU solves (coupled)", fmt_s(s["lu_solve_s"]), f"{s['lu_solve_s'] / total:.0%}"],
            ["continuation and Newton bookkeeping", fmt_s(s["bookkeeping_s"]),
             f"{s['bookkeeping_s'] / total:.0%}"],
            ["rigid start (interface solve, all three continuations)", fmt_s(s["rigid_start_s"]),
             f"{s['rigid_start_s'] / total:.0%}"],
            ["setup (nodes, influence matrix)", fmt_s(s["setup_s"]), f"{s['setup_s'] / total:.0%}"]]
    for label, entry in run["per_solve"].items():
        rows.append([f"continuation '{label}' ({entry['unknowns']} unknowns)",
                     fmt_s(entry["wall_s"]), f"{entry['wall_s'] / total:.0%}"])
    lines += markdown_table(["part", "time", "share"], rows)
    lines += ["", "Exclusive categories (they add up to the whole case):", ""]
    lines += markdown_table(
        ["category", "wall time", "share", "of which numba kernels", "CPU time (all threads)",
         "CPU share"],
        [[name, fmt_s(run["categories"][name]["seconds"]),
          f"{run['categories'][name]['share']:.1%}",
          fmt_s(run["categories"][name]["kernel_seconds"]),
          fmt_s(run["categories"][name]["cpu_seconds"]),
          f"{run['categories'][name]['cpu_share']:.1%}"]
         for name in CATEGORY_ORDER if name in run["categories"]])
    lines += ["", "### Counts per continuation", ""]
    keys = [("interface_nodes", "interface unknowns (angles)"), ("solid_nodes", "solid nodes"),
            ("unknowns", "unknowns"), ("continuation_steps", "continuation steps"),
            ("correctors", "Newton solves (correctors, incl. failed steps)"),
            ("newton_iterations", "Newton iterations"),
            ("residuals_newton", "residuals by Newton"),
            ("line_search_backtracks", "  of which line-search halvings"),
            ("discarded_chord_steps", "chord steps rejected (Jacobian refreshed)"),
            ("jacobians", "Jacobians"),
            ("lu_factor", "LU factorisations"), ("lu_solve", "LU solves"),
            ("rigid_start_iterations", "rigid-start Newton iterations"),
            ("pairs_per_residual", "kernel pairs per residual"),
            ("pairs_per_jacobian", "kernel pairs per Jacobian"),
            ("seconds_per_residual", "time per residual"),
            ("seconds_per_jacobian", "time per Jacobian"),
            ("seconds_per_lu_factor", "time per LU factorisation")]
    labels = list(run["per_solve"])

    def cell(key, value):
        if key.startswith("seconds"):
            return fmt_s(value)
        if key.startswith("pairs"):
            return f"{value / 1e6:.2f} M"
        if isinstance(value, list):
            return ", ".join(map(str, value))
        return str(value)

    lines += markdown_table(["", *labels],
                            [[text, *(cell(key, run["per_solve"][lab][key]) for lab in labels)]
                             for key, text in keys])
    lines += ["", "### Compiled kernels (self time, by category of the caller)", ""]
    lines += markdown_table(
        ["kernel", "called in", "calls", "pairs", "time", "ns per pair"],
        [[r["kernel"], r["category"], str(r["calls"]), f"{r['pairs'] / 1e6:.1f} M",
          fmt_s(r["seconds"]), f"{r['ns_per_pair']:.0f}" if r["ns_per_pair"] else ""]
         for r in run["kernels"] if r["seconds"] > 0.002 * total])
    lines += ["", "### _integral_kernel at the converged state: one residual's calls, split", "",
              "Same loops and compiled helpers, doing only the outer pieces (atan2 and the "
              "closed-form tail), only the inner pieces (Gauss-Legendre) or only the loop "
              "(benchmarks/kernel_split.py); 1 numba thread, minimum over interleaved rounds.",
              ""]
    lines += markdown_table(
        ["call", "targets x segments", "pairs with an inner piece", "full", "outer only",
         "inner only", "loop only", "ns per pair"],
        [[name, f"{v['targets']} x {v['segments']}", f"{v['inner_pairs']} "
          f"({v['inner_pairs'] / v['pairs']:.1%})", fmt_s(v["full_s"]), fmt_s(v["outer_only_s"]),
          fmt_s(v["inner_only_s"]), fmt_s(v["loop_only_s"]), f"{1e9 * v['full_s'] / v['pairs']:.0f}"]
         for name, v in run["kernel_split"].items()])
    lines += ["", "### Traced call tree (continuations merged; nodes above 0.5 % of the case)", ""]
    lines += markdown_table(
        ["function", "calls", "inclusive", "share", "self"],
        [["&nbsp;" * 4 * r["depth"] + r["path"][-1], str(r["calls"]), fmt_s(r["seconds"]),
          f"{r['seconds'] / total:.1%}", fmt_s(r["self_seconds"])] for r in run["tree"]])
    for key, label in (("cprofile_cumulative", "cumulative"), ("cprofile_own", "own")):
        lines += ["", f"### cProfile: top {top} by {label} time", ""]
        lines += markdown_table(["function", "calls", "own", "cumulative"],
                                [[f"`{r['function']}`", str(r["calls"]), fmt_s(r["tottime_s"]),
                                  fmt_s(r["cumtime_s"])] for r in run[key]])
    lines += ["", "### Opportunities (ranked by the share of this case they would save)", ""]
    for rank, item in enumerate(run["opportunities"], 1):
        saving = "" if item["saving"] is None else f" (about {item['saving']:.0%})"
        lines.append(f"{rank}. **{item['name']}**{saving}: {item['text']}")
    return lines


def markdown(record, top):
    lines = ["# Profile of the coupled solver", "",
             machine_line(record) + f" scipy {record['scipy_version']}. "
             f"`solve_case` of theta_Y = 0.96, gamma_SV = 1, h/a = 1000 (continuation from the "
             f"rigid state and the error-estimate continuations at 2h and 4h), numba cache warm. "
             f"`{record['stem']}.json` has every number.", ""]
    lines += busy_lines(record["busy_fraction_before"], record["busy_fraction_after"])
    summary_rows = []
    for run in record["cases"]:
        s = run["summary"]
        total = s["traced_total_s"]
        cat = run["categories"]
        summary_rows.append([
            f"{run['transmission']} {run['softness']:g}",
            fmt_s(run["untraced_wall_s"]) if run["untraced_wall_s"] else "n/a",
            f"{s['residual_newton_s'] / total:.0%}", f"{s['jacobian_s'] / total:.0%}",
            f"{cat.get(RAY, {'seconds': 0})['seconds'] / total:.0%}",
            f"{s['lu_factor_s'] / total:.0%}", f"{s['kernels_s'] / total:.0%}",
            f"{s['integral_kernel_s'] / total:.0%}",
            " / ".join(f"{v['wall_s'] / total:.0%}" for v in run["per_solve"].values())])
    lines += ["## Summary", ""]
    lines += markdown_table(["case", "wall (untraced)", "residuals by Newton", "Jacobians",
                             "ray column", "LU", "numba kernels", "_integral_kernel",
                             "solve / 2h / 4h"], summary_rows)
    lines += ["", "Savings of the changes found (share of each case's profiled time; details "
              "per case below). The OpenBLAS line is measured on whole cases in child "
              "processes; the others are the shares of the profiled run that the change "
              "removes (estimates; they do not add up exactly, and after the OpenBLAS change "
              "the shares shift: run the profile with OPENBLAS_NUM_THREADS=1 to see them).", ""]
    names = list(dict.fromkeys(i["name"] for run in record["cases"]
                               for i in run["opportunities"] if i["saving"] is not None))
    best = {n: max(i["saving"] for run in record["cases"] for i in run["opportunities"]
                   if i["name"] == n) for n in names}
    names.sort(key=lambda n: -best[n])
    lines += markdown_table(
        ["opportunity", *(f"{run['transmission']} {run['softness']:g}" for run in record["cases"])],
        [[n, *(next((f"{i['saving']:.0%}" for i in run["opportunities"] if i["name"] == n), "")
               for run in record["cases"])] for n in names])
    lines.append("")
    blas = record.get("blas_threads")
    if blas:
        lines += ["## Thread settings (child processes, alternated)", "",
                  f"`OPENBLAS_NUM_THREADS` in this run: "
                  f"{record['machine']['openblas_num_threads_env'] or 'unset (OpenBLAS: one thread per core)'}"
                  f". Children with the settings below time the LU of the corrector's Jacobian at "
                  f"the rigid start right after computing the Jacobian (median of 4) and back to "
                  f"back (median and best of 7), and `solve_case` (median of the samples).", ""]
        for experiment in blas:
            header = ["setting", f"LU of {experiment['lu_size']} right after a Jacobian",
                      "LU back to back (median / best)", "solve_case", "its CPU time",
                      "samples (s) [other jobs' CPU share just before]"]
            rows = []
            for name, v in experiment["settings"].items():
                rows.append([name, fmt_s(v["lu_after_jacobian_s"]),
                             f"{fmt_s(v['lu_median_s'])} / {fmt_s(v['lu_min_s'])}",
                             fmt_s(v["case_s"]), fmt_s(v["case_cpu_s"]),
                             ", ".join(f"{x:.1f} [{b:.0%}]" for x, b in
                                       zip(v["samples_case_s"], v["samples_busy_before"]))])
            lines += [f"**{experiment['case']}**", ""] + markdown_table(header, rows)
            lines += ["", f"Speed-up with one BLAS thread: whole case "
                      f"{experiment['case_speedup_1_blas_thread']:.2f}x, LU right after a "
                      f"Jacobian {experiment['lu_after_jacobian_speedup_1_blas_thread']:.1f}x, "
                      f"LU back to back {experiment['lu_speedup_1_blas_thread']:.2f}x.", ""]
    for run in record["cases"]:
        lines += case_markdown(run, top) + [""]
    return "\n".join(lines) + "\n"


def main(argv=None):
    arguments = parser(__doc__)
    arguments.add_argument("--no-reference", action="store_true",
                           help="skip the untraced run of each case")
    arguments.add_argument("--top", type=int, default=20, help="rows of the cProfile tables")
    arguments.add_argument("--no-blas", action="store_true",
                           help="skip the thread-settings experiment (child processes; skipped "
                                "anyway when OPENBLAS_NUM_THREADS is set)")
    args = arguments.parse_args(argv)
    resolution = "fast" if args.quick else "default"
    cases = [("normal", 1.0)] if args.quick else CASES
    thread_cases = THREAD_CASES
    if args.quick:
        thread_cases = (("normal", 1.0, 1, ("default", "OPENBLAS_NUM_THREADS=1")),)

    load_before = list(os.getloadavg())
    solver.solve_case(make_case("normal", 1.0, "fast"))     # load / compile the numba cache
    busy_before = cpu_busy_fraction()
    start = time.perf_counter()
    runs = []
    for transmission, softness in cases:
        run = profile_case(transmission, softness, resolution, not args.no_reference, args.top)
        runs.append(run)
        print(f"{transmission} {softness:g}: {run['profiled_wall_s']:.1f} s profiled "
              f"({time.perf_counter() - start:.0f} s so far)", flush=True)
    blas = []
    if not (args.no_blas or os.environ.get("OPENBLAS_NUM_THREADS")):
        for transmission, softness, repeats, settings in thread_cases:
            if (transmission, softness) not in [(r["transmission"], r["softness"]) for r in runs]:
                continue
            blas.append(blas_threads(transmission, softness, resolution, repeats, settings))
            print(f"thread settings, {transmission} {softness:g}, done "
                  f"({time.perf_counter() - start:.0f} s so far)", flush=True)
    for run in runs:
        run["opportunities"] = opportunities(run, blas)
    busy_after = cpu_busy_fraction()
    name = stem("profile_coupled", args.quick)
    record = {"benchmark": "profile_coupled", "timestamp": timestamp(), "stem": name,
              "machine": machine(), "load_average_at_start": load_before,
              "scipy_version": scipy.__version__,
              "blas_threads": blas,
              "busy_fraction_before": busy_before, "busy_fraction_after": busy_after,
              "cases": runs, "total_run_s": time.perf_counter() - start}
    write_record(args.output_dir, name, record, markdown(record, args.top))


if __name__ == "__main__":
    main()
