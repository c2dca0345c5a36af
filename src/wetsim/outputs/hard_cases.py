"""Table ``hard_cases``: the corners of the parameter range (theta_Y near 0 and near pi,
softness 1e-4 and 1e4, a thin layer to the half-space, both transmissions), one row per
case: how each solve ended, its cost, its angles and their distance to Young's or
Neumann's limit.

The table of cases (:mod:`wetsim.outputs.cases`, the same computation and caption) of
the hard-case studies: reads their datasets, writes one row per case.
"""

from wetsim.outputs import cases

table = cases.table
table_caption = cases.table_caption
