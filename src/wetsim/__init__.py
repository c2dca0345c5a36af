"""wetsim: contact angles of a liquid on a soft elastic solid.

Implements the elasto-capillary model of Marchand, Das, Snoeijer and
Andreotti, "Contact angles on a soft solid: from Young's law to Neumann's
law", Phys. Rev. Lett. 109, 236101 (2012): the analytic wedge model
(eqs. 3-8) and the sharp-kink DFT coupled to linear elasticity.

Units: lengths in the molecular cut-off ``a``, tensions in the
liquid-vapour tension ``gamma``, angles in radians.
"""

__version__ = "0.6.0"
