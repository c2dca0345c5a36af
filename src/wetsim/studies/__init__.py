"""Studies: many cases at once.

The grid of a study from the configuration (``grid``), scenes in physical units and
their plan of cases (``scenes``), the accuracy-cost ladders (``accuracy``) and the
expected cost of a case (``costs``).

May import: :mod:`wetsim.cases` and the layers below, yaml.
"""
