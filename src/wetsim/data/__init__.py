"""Data that wetsim ships: the accuracy-cost table the presets and the target errors are
chosen from (``accuracy_cost.csv``, read by :mod:`wetsim.cases.resolution`)."""
