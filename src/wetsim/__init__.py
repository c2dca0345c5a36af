"""wetsim: contact angles of a liquid on a soft elastic solid.

Implements the elasto-capillary model of Marchand, Das, Snoeijer and
Andreotti, "Contact angles on a soft solid: from Young's law to Neumann's
law", Phys. Rev. Lett. 109, 236101 (2012): the analytic wedge model
(eqs. 3-8) and the sharp-kink DFT coupled to linear elasticity.

Units: lengths in the molecular cut-off ``a``, tensions in the
liquid-vapour tension ``gamma``, angles in radians.

The package is built in layers (docs/architecture.md); a module imports from its own
layer and the layers below, never above (checked by import-linter in CI):

    cli        the wetsim command, the warm-up of the kernels
    outputs    figures and tables with their captions
    io         case files, study datasets, provenance
    studies    grids, scenes, accuracy ladders
    cases      the case, its validation and resolution, the solver registry
    physics    the models: analytic wedge, DFT on rigid and elastic solids, lens, drops
    numerics   Newton, continuation, free-interface assembly, geometry
    kernels    compiled potentials, domain integrals, the layer's Green's functions
"""

__version__ = "0.6.0"
