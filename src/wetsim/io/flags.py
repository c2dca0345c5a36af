"""The CF flags of a case file or a study dataset read as words, from the file alone.

A file's ``status`` is a CF flag variable (``flag_values``, ``flag_meanings``): this
module reads it without the solver, so that a reader of results (the outputs, a user's
script) needs nothing but the file and imports no physics.
"""

import numpy as np


def status_names(ds):
    """The status of every case of a case file or dataset, as text: the meaning of its CF
    flag (``flag_values``, ``flag_meanings`` of the variable ``status``)."""
    attrs = ds.status.attrs
    meanings = dict(zip(attrs["flag_values"].tolist(), attrs["flag_meanings"].split()))
    return np.vectorize(meanings.__getitem__, otypes=[object])(ds.status.values)
