"""Physics: the models of a liquid on a solid, one module per model or effect.

The analytic wedge model, eqs. 3-8 of the paper (``wedge``), and the force balance at
the corner scale (``corner``); the sharp-kink DFT problems: the liquid on a rigid wedge
(``rigid_wedge``), on the elastic layer (``elastic``), the liquid lens (``lens``) and
the finite drop, rigid (``drop``) and on the layer (``elastic_drop``); the continuum
ridge without DFT, a membrane of tension on the layer pulled by the line
(``continuum``); the layer at finite strain, a neo-Hookean solid by finite elements
(``finite_strain``, not yet coupled); the pieces they
share: the free interface (``interface``), the capillary stress on the solid
(``stress``) and its transmission to the solid (``transmission``).  Physics takes
numbers and a resolution object and returns solutions; it knows no files, figures or
workflow (docs/architecture.md).

May import: :mod:`wetsim.numerics`, :mod:`wetsim.kernels`, numpy, scipy and scikit-fem.
"""
