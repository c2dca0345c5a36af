"""Case files: their contract, their variables' metadata, and the writer (netCDF4, no
xarray: a case's job imports what it writes with, not the datasets' library).

Contract of a case file (later solvers extend it, never break it):

* the case parameters are length-1 dimension coordinates: ``model``,
  ``transmission``, ``theta_Y``, ``gamma_SV``, ``softness``, ``h_over_a``,
  ``substrate_angle``;
* scalar results live on those dimensions: ``theta_L``, ``theta_S``,
  ``theta_SL``, ``theta_SV`` (rad), forces, and the diagnostics
  ``converged`` (0/1), ``status`` (a CF flag: converged or why not),
  ``residual``, ``iterations``, ``wall_time`` (s); the results of a case
  that did not converge are NaN, and its ``reason`` attribute says why;
* DFT cases add the microscopic angle, forces, resolution numbers and a
  Richardson estimate ``theta_L_error``; elastic DFT cases add the angles
  at the corner scale (``theta_L_at_corner``, ``theta_S_at_corner``,
  ``theta_SL_at_corner``, ``theta_SV_at_corner`` on the faces' chords
  between arclengths ``corner_distance``/2 and ``corner_distance``, with
  error estimates for the first two) beside
  those at ``measure_distance``; profiles have their own
  dimensions and are not part of the study dataset: the three interfaces
  as polylines from the contact line (``lv_x, lv_z`` on ``lv``, ``wet_x,
  wet_z`` on ``wet``, ``dry_x, dry_z`` on ``dry``) and, on an elastic
  solid, ``x_solid``, ``u_x``, ``u_z``, ``t_x``, ``t_z`` on ``solid``; a coupled wedge
  adds the continuum ridge of its tensions and net force ``u_z_continuum`` on ``solid``
  and its distance to it, ``continuum_mismatch_10a`` and ``_50a`` (docs/theory.md 4.7);
  a case on the neo-Hookean layer adds its largest principal stretch ``max_stretch``;
* a continuum case (``model`` continuum) has the faces' tilts and the angles on chords
  of ``measure_distance``, the ridge height with their Richardson estimates, the pull's
  angle ``pull_angle``, the bulk force, and ``x_solid``, ``u_x``, ``u_z`` on ``solid``;
* global attributes: ``Conventions``, ``source`` (with the wetsim version),
  ``history``, ``case`` (the case's identity as JSON), ``resolution``,
  ``status``, ``reason`` (empty when converged), ``warning`` (e.g. outside
  linear elasticity; empty if none), the numba environment, and the
  provenance (:mod:`wetsim.io.provenance`): ``wetsim_version``, ``git_commit``,
  ``git_dirty``, the libraries' versions, ``case_hash`` (of the identity),
  ``solver`` and ``code_hash`` (of that solver's source);
* every variable has ``units`` and ``long_name``;
* files are written to a temporary name and renamed, so a killed job never
  leaves a file that looks complete.

The files are what :mod:`wetsim.io.netcdf` opens and combines (xarray): a float
variable has ``_FillValue`` NaN, a count none, a coordinate none (CF 2.5.1), the text
coordinates are strings.
"""

import json
import os
import tempfile
from pathlib import Path

import netCDF4
import numpy as np

import wetsim
from wetsim.cases.solver import DFT_ORDER, MIN_ORDER, MISMATCH_DISTANCES, solver_name
from wetsim.cases.status import STATUSES
from wetsim.io.provenance import case_hash, code_hash, provenance
from wetsim.kernels.jit import numba_environment

CONVENTIONS = "CF-1.11"
SOURCE = f"wetsim {wetsim.__version__}"
PARAMETER_DIMS = ("model", "transmission", "theta_Y", "gamma_SV", "softness", "h_over_a",
                  "substrate_angle", "half_width")

#: name -> (units, long_name) of every coordinate and variable wetsim writes.  Lengths are
#: in units of the molecular cut-off a: their units are "1" and their long name ends in
#: "/ a" (the UDUNITS symbol "a" is the year).
METADATA = {
    "model": ("1", "model: analytic wedge model (eqs. 3-8), dft (sharp-kink DFT numerics) or "
                   "continuum (the elastocapillary ridge under the line force)"),
    "pull_angle": ("rad", "continuum: angle of the liquid's pull on the line to the "
                          "undeformed surface, measured in the liquid"),
    "elastocapillary_length": ("1", "continuum: 3 softness Gamma / 2 of the more tense face "
                                    "/ a"),
    "transmission": ("1", "force transmission in the solid surface layer (none: rigid)"),
    "theta_Y": ("rad", "Young's angle"),
    "gamma_SV": ("1", "solid-vapour tension / liquid-vapour tension"),
    "softness": ("1", "elasto-capillary number gamma/(E a)"),
    "h_over_a": ("1", "elastic layer thickness / a (inf: half-space)"),
    "substrate_angle": ("rad", "opening angle of the undeformed solid (pi: flat)"),
    "half_width": ("1", "half-width of a finite drop / a (inf: the semi-infinite wedge)"),
    "theta_macro": ("rad", "drop: apparent angle of the circle fitted to the cap beyond "
                    "10 a and 10 % of the half-width from the line, against the surface"),
    "theta_macro_error": ("rad", "estimated discretisation error of theta_macro (Richardson "
                          "from 2 and 4 times the spacing)"),
    "macro_radius": ("1", "drop: radius of the circle fitted to the cap / a"),
    "laplace_pressure": ("1", "drop: Laplace pressure, the liquid's above the vapour's / "
                         "(gamma/a)"),
    "laplace_pressure_error": ("1", "estimated discretisation error of laplace_pressure / "
                               "(gamma/a) (Richardson from 2 and 4 times the spacing)"),
    "apex_height": ("1", "drop: height of the apex above the undeformed surface / a"),
    "dimple_depth": ("1", "drop: depth of the solid surface on the axis below the undeformed "
                     "surface / a"),
    "drop_area": ("1", "drop: area of the liquid / a^2"),
    "theta_L": ("rad", "liquid angle, far-field liquid-vapour direction to the wet solid"),
    "theta_S": ("rad", "solid angle between the wet and the dry solid faces"),
    "theta_SL": ("rad", "inclination of the wet solid face against the undeformed surface"),
    "theta_SV": ("rad", "inclination of the dry solid face against the undeformed surface"),
    "f_z": ("1", "net vertical capillary force on the solid / gamma (analytic: eq. 7 or 8; "
            "a drop: on the whole solid, zero in equilibrium)"),
    "f_x": ("1", "net horizontal capillary force on the solid / gamma (dft)"),
    "theta_micro": ("rad", "microscopic liquid angle at the contact line "
                           "(first interface segment, against the solid's chord of its length)"),
    "theta_L_far": ("rad", "liquid lens: liquid angle between the far rays of the "
                    "liquid-vapour and the substrate-liquid interfaces"),
    "theta_S_far": ("rad", "liquid lens: substrate angle between the far rays of the "
                    "substrate-liquid and the substrate-vapour interfaces"),
    "theta_L_far_error": ("rad", "estimated discretisation error of theta_L_far (Richardson "
                          "from 2 and 4 times the spacing)"),
    "theta_S_far_error": ("rad", "estimated discretisation error of theta_S_far (Richardson "
                          "from 2 and 4 times the spacing)"),
    "theta_micro_substrate": ("rad", "liquid lens: microscopic substrate angle at the contact "
                              "line (first segments of the two substrate interfaces)"),
    "theta_micro_vapour": ("rad", "liquid lens: microscopic vapour angle at the contact line "
                           "(first segments of the liquid-vapour and substrate-vapour "
                           "interfaces)"),
    "lv_curved_length": ("1", "liquid lens: arclength beyond which the liquid-vapour "
                         "interface turns less than 1e-3 rad from its far ray / a"),
    "wet_curved_length": ("1", "liquid lens: arclength beyond which the substrate-liquid "
                          "interface turns less than 1e-3 rad from its far ray / a"),
    "dry_curved_length": ("1", "liquid lens: arclength beyond which the substrate-vapour "
                          "interface turns less than 1e-3 rad from its far ray / a"),
    "theta_L_error": ("rad", "estimated discretisation error of theta_L (Richardson from "
                      "2 and 4 times the spacing; on an elastic wedge with the "
                      "truncation of its DFT region, docs/theory.md (M4b))"),
    "theta_L_order": ("1", "order of convergence of theta_L that its error estimate uses "
                      f"(observed, kept in [{MIN_ORDER:g}, {DFT_ORDER:g}])"),
    "theta_S_error": ("rad", "estimated discretisation error of theta_S (Richardson from "
                      "2 and 4 times the spacing; on an elastic wedge with the "
                      "truncation of its DFT region, docs/theory.md (M4b))"),
    "ridge_height_error": ("1", "estimated discretisation error of the ridge height / a "
                           "(Richardson from 2 and 4 times the spacing; on an elastic "
                           "wedge with the truncation of its DFT region, docs/theory.md "
                           "(M4b))"),
    "softness_reached": ("1", "last softness of the continuation's branch (the target if "
                         "converged)"),
    "measure_distance": ("1", "arclength of the chords that define the angles / a"),
    "n_nodes": ("1", "nodes of the liquid-vapour interface"),
    "spacing_at_line": ("1", "node spacing at the contact line / a"),
    "growth_ratio": ("1", "ratio of consecutive node spacings beyond the core"),
    "extent": ("1", "arclength of the last node of each interface / a"),
    "tolerance": ("1", "residual tolerance of Newton's method"),
    "theta_S_at_h": ("rad", "solid angle between chords of arclength h (finite layer): the "
                     "solid angle at the scale of the layer, paper Fig. 1c"),
    "theta_L_at_corner": ("rad", "liquid angle at the corner scale, beyond the solid's nose: "
                          "far-field liquid-vapour direction to the wet face's chord "
                          "between arclengths corner_distance/2 and corner_distance"),
    "theta_S_at_corner": ("rad", "solid angle at the corner scale, between the faces' chords "
                          "from arclength corner_distance/2 to corner_distance"),
    "theta_SL_at_corner": ("rad", "inclination of the wet face's chord from arclength "
                           "corner_distance/2 to corner_distance"),
    "theta_SV_at_corner": ("rad", "inclination of the dry face's chord from arclength "
                           "corner_distance/2 to corner_distance"),
    "corner_distance": ("1", "outer arclength of the chords of the angles at the corner "
                        "scale (the chords start at half of it) / a"),
    "theta_L_at_corner_error": ("rad", "estimated discretisation error of theta_L_at_corner "
                                "(Richardson from 2 and 4 times the spacing; on an elastic "
                                "wedge with the truncation of its DFT region, "
                                "docs/theory.md (M4b))"),
    "theta_S_at_corner_error": ("rad", "estimated discretisation error of theta_S_at_corner "
                                "(Richardson from 2 and 4 times the spacing; on an elastic "
                                "wedge with the truncation of its DFT region, "
                                "docs/theory.md (M4b))"),
    "max_displacement_gradient": ("1", "largest |du_x/dx|, |du_z/dx| on the surface: linear "
                                  "elasticity assumes it small"),
    "max_stretch": ("1", "neo-Hookean solid: largest principal stretch in the layer at the "
                         "finite elements' quadrature points (docs/theory.md 3.5)"),
    **{f"continuum_mismatch_{d:g}a": (
        "1", f"dft wedge: largest |u_z - u_z of the continuum ridge| at least {d:g} a from "
             f"the line, the continuum ridge of the same tensions and net force on the same "
             f"nodes (docs/theory.md 4.7) / a") for d in MISMATCH_DISTANCES},
    "ridge_height": ("1", "height of the solid at the contact line above the undeformed "
                          "surface / a (on the half-space in its gauge, docs/theory.md 3.4: "
                          "a point force moves the surface at 10 interface extents by "
                          "nothing; below 0 where the tension spreads the load beyond)"),
    "continuation_steps": ("1", "steps of the continuation in softness (at 4 times the "
                                "spacing where it ran there, docs/theory.md (N6))"),
    "continuation_folds": ("1", "turning points of the solution branch passed by the "
                           "continuation (> 0: several solutions at some softness on the way)"),
    "solid_regrids": ("1", "times the solid's nodes were re-placed along the solved deformed "
                      "surface before they followed it (docs/theory.md (M3e))"),
    "x_solid": ("1", "material (undeformed) position of the solid surface nodes / a"),
    "u_x": ("1", "horizontal displacement of the solid surface / a"),
    "u_z": ("1", "vertical displacement of the solid surface / a"),
    "u_z_continuum": ("1", "dft wedge: vertical displacement of the continuum ridge of the same "
                           "tensions and net force on the same nodes (docs/theory.md 4.7) / a"),
    "t_x": ("1", "horizontal traction on the solid per unit undeformed length / (gamma/a)"),
    "t_z": ("1", "vertical traction on the solid per unit undeformed length / (gamma/a)"),
    "lv_x": ("1", "liquid-vapour interface from the contact line, x / a"),
    "lv_z": ("1", "liquid-vapour interface from the contact line, z / a"),
    "wet_x": ("1", "wet solid surface from the contact line, x / a"),
    "wet_z": ("1", "wet solid surface from the contact line, z / a"),
    "dry_x": ("1", "dry solid surface from the contact line, x / a"),
    "dry_z": ("1", "dry solid surface from the contact line, z / a"),
    "f_t": ("1", "tangential force of the liquid on the solid corner / gamma (eq. 5)"),
    "f_n": ("1", "normal force of the liquid on the solid corner / gamma (eq. 6)"),
    "closure_k": ("1", "prefactor k of the closure eq. 4"),
    "converged": ("1", "1 if the solver met its tolerance, else 0"),
    "status": ("1", "how the solve ended: converged, or why it did not (flag_meanings)"),
    "residual": ("1", "final residual of the solver"),
    "iterations": ("1", "solver iterations"),
    "wall_time": ("s", "wall time of the solve"),
}
DIAGNOSTICS = ("converged", "status", "residual", "iterations", "wall_time")
INTEGERS = ("converged", "status", "iterations", "n_nodes", "continuation_steps",
            "continuation_folds", "solid_regrids")


def case_variables(result):
    """``(coordinates, variables, attributes)`` of one solved case (the module contract):
    ``coordinates`` name -> value on its length-1 dimension; ``variables`` name ->
    ``(dims, values, attrs)``; the global ``attributes``."""
    case = result.case
    coordinates = case.coordinates()
    scalars = dict(result.values)
    scalars.update(converged=int(result.converged), status=STATUSES.index(result.status),
                   residual=result.residual, iterations=result.iterations,
                   wall_time=result.wall_time)
    shape = (1,) * len(PARAMETER_DIMS)
    variables = {}
    for name, value in scalars.items():
        dtype = np.int32 if name in INTEGERS else np.float64
        variables[name] = (PARAMETER_DIMS, np.full(shape, value, dtype=dtype), {})
    for name, (dim, values) in result.profiles.items():
        variables[name] = ((dim,), np.asarray(values, dtype=float), {})
    variables["status"][2].update(flag_values=np.arange(len(STATUSES), dtype=np.int32),
                                  flag_meanings=" ".join(STATUSES))
    attributes = {
        "Conventions": CONVENTIONS,
        "title": "wetsim case",
        "source": SOURCE,
        "history": f"{SOURCE}: solved case {case.case_id()}",
        "case_id": case.case_id(),
        "case": json.dumps(case.identity()),
        "resolution": result.resolution,
        "status": result.status,
        "reason": result.reason,
        "warning": result.warning,
        **numba_environment(),
        **provenance(),
        "case_hash": case_hash(case.identity()),
        "solver": solver_name(case),
        "code_hash": code_hash(solver_name(case)),
    }
    return coordinates, variables, attributes


def _metadata(name):
    units, long_name = METADATA[name]
    return {"units": units, "long_name": long_name}


def write_case(result, path):
    """Write one solved case to ``path`` (netCDF4) via a temporary file in the same folder,
    then rename: a killed job never leaves a file that looks complete."""
    coordinates, variables, attributes = case_variables(result)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(handle)
    try:
        with netCDF4.Dataset(tmp, "w", format="NETCDF4") as nc:
            for name, value in coordinates.items():
                nc.createDimension(name, 1)
                text = isinstance(value, str)
                coordinate = nc.createVariable(name, str if text else np.float64, (name,),
                                               fill_value=False)
                coordinate[0] = value
                coordinate.setncatts(_metadata(name))
            for name, (dims, values, attrs) in variables.items():
                for dim, size in zip(dims, values.shape):
                    if dim not in nc.dimensions:
                        nc.createDimension(dim, size)
                fill = np.nan if values.dtype == np.float64 else False
                variable = nc.createVariable(name, values.dtype, dims, fill_value=fill)
                variable[...] = values
                variable.setncatts({**_metadata(name), **attrs})
            nc.setncatts(attributes)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
